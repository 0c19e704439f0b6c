<?xml version="1.0" encoding="UTF-8"?>
<!-- The single source of truth of the FMU's variable interface. build.rs derives the value
     references, names, causalities, variabilities, types and start values from it, and checks that
     the guid is the FNV-1a-128 hash of the text from the ModelVariables start tag to the ModelStructure end tag
     (so the guid changes whenever the interface does; the build error gives the new guid). -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="SpineEjection"
  guid="{45dac24b-fbb5-99ea-eac2-2571c7a35e1e}"
  description="Lumped-mass model of the human spine under aircraft seat ejection (Unnikrishnan and Shankar): head, 24 vertebrae and pelvis joined by 25 axial spring-damper discs, driven by the seat acceleration"
  version="0.1.0"
  license="MIT OR Apache-2.0"
  generationTool="spine-ejection modelDescription generator"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">
  <CoSimulation
    modelIdentifier="SpineEjection"
    needsExecutionTool="false"
    canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="true"
    maxOutputDerivativeOrder="0"
    canRunAsynchronuously="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
      <DisplayUnit name="kN" factor="0.001"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
      <DisplayUnit name="g" factor="0.10197162129779283"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
      <DisplayUnit name="N/mm" factor="0.001"/>
      <DisplayUnit name="kN/m" factor="0.001"/>
      <DisplayUnit name="MN/m" factor="1e-06"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
      <DisplayUnit name="kN.s/m" factor="0.001"/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="Acceleration">
      <Real quantity="Acceleration" unit="m/s2" displayUnit="g"/>
    </SimpleType>
    <SimpleType name="Compression">
      <Real quantity="Length" unit="m" displayUnit="mm"/>
    </SimpleType>
    <SimpleType name="Damping">
      <Real quantity="TranslationalDampingConstant" unit="N.s/m" displayUnit="kN.s/m"/>
    </SimpleType>
    <SimpleType name="Force">
      <Real quantity="Force" unit="N" displayUnit="kN"/>
    </SimpleType>
    <SimpleType name="Mass">
      <Real quantity="Mass" unit="kg"/>
    </SimpleType>
    <SimpleType name="MassDampingCoefficient">
      <Real quantity="DampingCoefficient" unit="1/s"/>
    </SimpleType>
    <SimpleType name="Solver">
      <Enumeration>
        <Item name="exact" value="1" description="Matrix exponential of the augmented system, exact for a piecewise-linear input"/>
        <Item name="newmark" value="2" description="Newmark-beta (the paper's method), sub-stepped to newmark.step"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="Stiffness">
      <Real quantity="TranslationalSpringConstant" unit="N/m" displayUnit="MN/m"/>
    </SimpleType>
    <SimpleType name="StiffnessDampingCoefficient">
      <Real quantity="Time" unit="s" displayUnit="ms"/>
    </SimpleType>
    <SimpleType name="Time">
      <Real quantity="Time" unit="s" displayUnit="ms"/>
    </SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Mode changes of the instance: instantiation, initialization, reset, termination"/>
    <Category name="logStatusWarning" description="Calls that returned fmi2Warning"/>
    <Category name="logStatusError" description="Calls that returned fmi2Error, with the reason (always logged)"/>
    <Category name="logAll" description="Everything above"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="0.5" stepSize="0.001"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="seat_acceleration" valueReference="0" description="Vertical acceleration of the seat, positive up (+Gz, eyeballs down), m/s2; the occupant is strapped to it. With gravity &gt; 0 it is the acceleration on top of the 1 g static state." causality="input" variability="continuous">
      <Real declaredType="Acceleration" unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="Head_C1.compression" valueReference="1" description="Compression of the disc between Head and C1, positive when the disc shortens (m)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Compression" unit="m"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="C1_C2.compression" valueReference="2" description="Compression of the disc between C1 and C2, positive when the disc shortens (m)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Compression" unit="m"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="C2_C3.compression" valueReference="3" description="Compression of the disc between C2 and C3, positive when the disc shortens (m)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Compression" unit="m"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="C3_C4.compression" valueReference="4" description="Compression of the disc between C3 and C4, positive when the disc shortens (m)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Compression" unit="m"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="C4_C5.compression" valueReference="5" description="Compression of the disc between C4 and C5, positive when the disc shortens (m)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Compression" unit="m"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="C5_C6.compression" valueReference="6" description="Compression of the disc between C5 and C6, positive when the disc shortens (m)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Compression" unit="m"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="C6_C7.compression" valueReference="7" description="Compression of the disc between C6 and C7, positive when the disc shortens (m)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Compression" unit="m"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="C7_T1.compression" valueReference="8" description="Compression of the disc between C7 and T1, positive when the disc shortens (m)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Compression" unit="m"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="T1_T2.compression" valueReference="9" description="Compression of the disc between T1 and T2, positive when the disc shortens (m)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Compression" unit="m"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="T2_T3.compression" valueReference="10" description="Compression of the disc between T2 and T3, positive when the disc shortens (m)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Compression" unit="m"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="T3_T4.compression" valueReference="11" description="Compression of the disc between T3 and T4, positive when the disc shortens (m)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Compression" unit="m"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="T4_T5.compression" valueReference="12" description="Compression of the disc between T4 and T5, positive when the disc shortens (m)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Compression" unit="m"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="T5_T6.compression" valueReference="13" description="Compression of the disc between T5 and T6, positive when the disc shortens (m)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Compression" unit="m"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="T6_T7.compression" valueReference="14" description="Compression of the disc between T6 and T7, positive when the disc shortens (m)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Compression" unit="m"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="T7_T8.compression" valueReference="15" description="Compression of the disc between T7 and T8, positive when the disc shortens (m)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Compression" unit="m"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="T8_T9.compression" valueReference="16" description="Compression of the disc between T8 and T9, positive when the disc shortens (m)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Compression" unit="m"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="T9_T10.compression" valueReference="17" description="Compression of the disc between T9 and T10, positive when the disc shortens (m)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Compression" unit="m"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="T10_T11.compression" valueReference="18" description="Compression of the disc between T10 and T11, positive when the disc shortens (m)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Compression" unit="m"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="T11_T12.compression" valueReference="19" description="Compression of the disc between T11 and T12, positive when the disc shortens (m)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Compression" unit="m"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="T12_L1.compression" valueReference="20" description="Compression of the disc between T12 and L1, positive when the disc shortens (m)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Compression" unit="m"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="L1_L2.compression" valueReference="21" description="Compression of the disc between L1 and L2, positive when the disc shortens (m)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Compression" unit="m"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="L2_L3.compression" valueReference="22" description="Compression of the disc between L2 and L3, positive when the disc shortens (m)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Compression" unit="m"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="L3_L4.compression" valueReference="23" description="Compression of the disc between L3 and L4, positive when the disc shortens (m)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Compression" unit="m"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="L4_L5.compression" valueReference="24" description="Compression of the disc between L4 and L5, positive when the disc shortens (m)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Compression" unit="m"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="L5_S1.compression" valueReference="25" description="Compression of the disc between L5 and S1 (pelvis), positive when the disc shortens (m)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Compression" unit="m"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="Head_C1.force" valueReference="26" description="Axial force in the disc between Head and C1, k*(compression + beta*rate), positive in compression (N)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="C1_C2.force" valueReference="27" description="Axial force in the disc between C1 and C2, k*(compression + beta*rate), positive in compression (N)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="C2_C3.force" valueReference="28" description="Axial force in the disc between C2 and C3, k*(compression + beta*rate), positive in compression (N)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="C3_C4.force" valueReference="29" description="Axial force in the disc between C3 and C4, k*(compression + beta*rate), positive in compression (N)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="C4_C5.force" valueReference="30" description="Axial force in the disc between C4 and C5, k*(compression + beta*rate), positive in compression (N)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="C5_C6.force" valueReference="31" description="Axial force in the disc between C5 and C6, k*(compression + beta*rate), positive in compression (N)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="C6_C7.force" valueReference="32" description="Axial force in the disc between C6 and C7, k*(compression + beta*rate), positive in compression (N)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="C7_T1.force" valueReference="33" description="Axial force in the disc between C7 and T1, k*(compression + beta*rate), positive in compression (N)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="T1_T2.force" valueReference="34" description="Axial force in the disc between T1 and T2, k*(compression + beta*rate), positive in compression (N)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="T2_T3.force" valueReference="35" description="Axial force in the disc between T2 and T3, k*(compression + beta*rate), positive in compression (N)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="T3_T4.force" valueReference="36" description="Axial force in the disc between T3 and T4, k*(compression + beta*rate), positive in compression (N)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="T4_T5.force" valueReference="37" description="Axial force in the disc between T4 and T5, k*(compression + beta*rate), positive in compression (N)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="T5_T6.force" valueReference="38" description="Axial force in the disc between T5 and T6, k*(compression + beta*rate), positive in compression (N)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="T6_T7.force" valueReference="39" description="Axial force in the disc between T6 and T7, k*(compression + beta*rate), positive in compression (N)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="T7_T8.force" valueReference="40" description="Axial force in the disc between T7 and T8, k*(compression + beta*rate), positive in compression (N)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="T8_T9.force" valueReference="41" description="Axial force in the disc between T8 and T9, k*(compression + beta*rate), positive in compression (N)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="T9_T10.force" valueReference="42" description="Axial force in the disc between T9 and T10, k*(compression + beta*rate), positive in compression (N)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="T10_T11.force" valueReference="43" description="Axial force in the disc between T10 and T11, k*(compression + beta*rate), positive in compression (N)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="T11_T12.force" valueReference="44" description="Axial force in the disc between T11 and T12, k*(compression + beta*rate), positive in compression (N)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="T12_L1.force" valueReference="45" description="Axial force in the disc between T12 and L1, k*(compression + beta*rate), positive in compression (N)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="L1_L2.force" valueReference="46" description="Axial force in the disc between L1 and L2, k*(compression + beta*rate), positive in compression (N)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="L2_L3.force" valueReference="47" description="Axial force in the disc between L2 and L3, k*(compression + beta*rate), positive in compression (N)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="L3_L4.force" valueReference="48" description="Axial force in the disc between L3 and L4, k*(compression + beta*rate), positive in compression (N)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="L4_L5.force" valueReference="49" description="Axial force in the disc between L4 and L5, k*(compression + beta*rate), positive in compression (N)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="L5_S1.force" valueReference="50" description="Axial force in the disc between L5 and S1 (pelvis), k*(compression + beta*rate), positive in compression (N)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="Head.force" valueReference="51" description="Net vertical force on Head, m*(absolute acceleration), positive up (N)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="C1.force" valueReference="52" description="Net vertical force on C1, m*(absolute acceleration), positive up (N)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="C2.force" valueReference="53" description="Net vertical force on C2, m*(absolute acceleration), positive up (N)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="C3.force" valueReference="54" description="Net vertical force on C3, m*(absolute acceleration), positive up (N)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="C4.force" valueReference="55" description="Net vertical force on C4, m*(absolute acceleration), positive up (N)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="C5.force" valueReference="56" description="Net vertical force on C5, m*(absolute acceleration), positive up (N)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="C6.force" valueReference="57" description="Net vertical force on C6, m*(absolute acceleration), positive up (N)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="C7.force" valueReference="58" description="Net vertical force on C7, m*(absolute acceleration), positive up (N)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="T1.force" valueReference="59" description="Net vertical force on T1, m*(absolute acceleration), positive up (N)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="T2.force" valueReference="60" description="Net vertical force on T2, m*(absolute acceleration), positive up (N)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="T3.force" valueReference="61" description="Net vertical force on T3, m*(absolute acceleration), positive up (N)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="T4.force" valueReference="62" description="Net vertical force on T4, m*(absolute acceleration), positive up (N)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="T5.force" valueReference="63" description="Net vertical force on T5, m*(absolute acceleration), positive up (N)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="T6.force" valueReference="64" description="Net vertical force on T6, m*(absolute acceleration), positive up (N)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="T7.force" valueReference="65" description="Net vertical force on T7, m*(absolute acceleration), positive up (N)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="T8.force" valueReference="66" description="Net vertical force on T8, m*(absolute acceleration), positive up (N)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="T9.force" valueReference="67" description="Net vertical force on T9, m*(absolute acceleration), positive up (N)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="T10.force" valueReference="68" description="Net vertical force on T10, m*(absolute acceleration), positive up (N)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="T11.force" valueReference="69" description="Net vertical force on T11, m*(absolute acceleration), positive up (N)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="T12.force" valueReference="70" description="Net vertical force on T12, m*(absolute acceleration), positive up (N)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="L1.force" valueReference="71" description="Net vertical force on L1, m*(absolute acceleration), positive up (N)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="L2.force" valueReference="72" description="Net vertical force on L2, m*(absolute acceleration), positive up (N)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="L3.force" valueReference="73" description="Net vertical force on L3, m*(absolute acceleration), positive up (N)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="L4.force" valueReference="74" description="Net vertical force on L4, m*(absolute acceleration), positive up (N)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="L5.force" valueReference="75" description="Net vertical force on L5, m*(absolute acceleration), positive up (N)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="Pelvis.force" valueReference="76" description="Net vertical force on Pelvis, m*(absolute acceleration), positive up (N) (m_Pelvis * seat_acceleration with a rigid seat)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="seat_force" valueReference="77" description="Force of the seat on the occupant, positive up: the rate of change of the occupant's momentum, plus the weight when gravity &gt; 0 (N)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="head_acceleration" valueReference="78" description="Absolute vertical acceleration of the head, positive up (m/s2)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Acceleration" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="DRI" valueReference="79" description="Dynamic Response Index of the seat acceleration: omega_n^2*delta/g of the standard SDOF model (omega_n = 52.9 rad/s, zeta = 0.224)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="DRI_max" valueReference="80" description="Running maximum of DRI since the start; ejection-seat standards set DRI &lt;= 18" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="cushion.compression" valueReference="81" description="Compression of the seat cushion, positive when it shortens (m); 0 when cushion = false" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Compression" unit="m"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="Head_C1.k" valueReference="82" description="Axial stiffness of the disc between Head and C1 (N/m); paper Table II" causality="parameter" variability="fixed">
      <Real declaredType="Stiffness" unit="N/m" start="550000.0"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="C1_C2.k" valueReference="83" description="Axial stiffness of the disc between C1 and C2 (N/m); paper Table II" causality="parameter" variability="fixed">
      <Real declaredType="Stiffness" unit="N/m" start="330000.0"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="C2_C3.k" valueReference="84" description="Axial stiffness of the disc between C2 and C3 (N/m); paper Table II" causality="parameter" variability="fixed">
      <Real declaredType="Stiffness" unit="N/m" start="700000.0"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="C3_C4.k" valueReference="85" description="Axial stiffness of the disc between C3 and C4 (N/m); paper Table II" causality="parameter" variability="fixed">
      <Real declaredType="Stiffness" unit="N/m" start="760000.0"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="C4_C5.k" valueReference="86" description="Axial stiffness of the disc between C4 and C5 (N/m); paper Table II" causality="parameter" variability="fixed">
      <Real declaredType="Stiffness" unit="N/m" start="794000.0"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="C5_C6.k" valueReference="87" description="Axial stiffness of the disc between C5 and C6 (N/m); paper Table II" causality="parameter" variability="fixed">
      <Real declaredType="Stiffness" unit="N/m" start="967000.0"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="C6_C7.k" valueReference="88" description="Axial stiffness of the disc between C6 and C7 (N/m); paper Table II" causality="parameter" variability="fixed">
      <Real declaredType="Stiffness" unit="N/m" start="1014000.0"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="C7_T1.k" valueReference="89" description="Axial stiffness of the disc between C7 and T1 (N/m); paper Table II" causality="parameter" variability="fixed">
      <Real declaredType="Stiffness" unit="N/m" start="1334000.0"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="T1_T2.k" valueReference="90" description="Axial stiffness of the disc between T1 and T2 (N/m); paper Table II" causality="parameter" variability="fixed">
      <Real declaredType="Stiffness" unit="N/m" start="700000.0"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="T2_T3.k" valueReference="91" description="Axial stiffness of the disc between T2 and T3 (N/m); paper Table II" causality="parameter" variability="fixed">
      <Real declaredType="Stiffness" unit="N/m" start="1200000.0"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="T3_T4.k" valueReference="92" description="Axial stiffness of the disc between T3 and T4 (N/m); paper Table II" causality="parameter" variability="fixed">
      <Real declaredType="Stiffness" unit="N/m" start="1500000.0"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="T4_T5.k" valueReference="93" description="Axial stiffness of the disc between T4 and T5 (N/m); paper Table II" causality="parameter" variability="fixed">
      <Real declaredType="Stiffness" unit="N/m" start="2100000.0"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="T5_T6.k" valueReference="94" description="Axial stiffness of the disc between T5 and T6 (N/m); paper Table II" causality="parameter" variability="fixed">
      <Real declaredType="Stiffness" unit="N/m" start="1900000.0"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="T6_T7.k" valueReference="95" description="Axial stiffness of the disc between T6 and T7 (N/m); paper Table II" causality="parameter" variability="fixed">
      <Real declaredType="Stiffness" unit="N/m" start="1800000.0"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="T7_T8.k" valueReference="96" description="Axial stiffness of the disc between T7 and T8 (N/m); paper Table II" causality="parameter" variability="fixed">
      <Real declaredType="Stiffness" unit="N/m" start="1500000.0"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="T8_T9.k" valueReference="97" description="Axial stiffness of the disc between T8 and T9 (N/m); paper Table II" causality="parameter" variability="fixed">
      <Real declaredType="Stiffness" unit="N/m" start="1500000.0"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="T9_T10.k" valueReference="98" description="Axial stiffness of the disc between T9 and T10 (N/m); paper Table II" causality="parameter" variability="fixed">
      <Real declaredType="Stiffness" unit="N/m" start="1500000.0"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="T10_T11.k" valueReference="99" description="Axial stiffness of the disc between T10 and T11 (N/m); paper Table II" causality="parameter" variability="fixed">
      <Real declaredType="Stiffness" unit="N/m" start="1500000.0"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="T11_T12.k" valueReference="100" description="Axial stiffness of the disc between T11 and T12 (N/m); paper Table II" causality="parameter" variability="fixed">
      <Real declaredType="Stiffness" unit="N/m" start="1500000.0"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="T12_L1.k" valueReference="101" description="Axial stiffness of the disc between T12 and L1 (N/m); paper Table II" causality="parameter" variability="fixed">
      <Real declaredType="Stiffness" unit="N/m" start="1800000.0"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="L1_L2.k" valueReference="102" description="Axial stiffness of the disc between L1 and L2 (N/m); paper Table II" causality="parameter" variability="fixed">
      <Real declaredType="Stiffness" unit="N/m" start="2130000.0"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="L2_L3.k" valueReference="103" description="Axial stiffness of the disc between L2 and L3 (N/m); paper Table II" causality="parameter" variability="fixed">
      <Real declaredType="Stiffness" unit="N/m" start="2000000.0"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="L3_L4.k" valueReference="104" description="Axial stiffness of the disc between L3 and L4 (N/m); paper Table II" causality="parameter" variability="fixed">
      <Real declaredType="Stiffness" unit="N/m" start="2000000.0"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="L4_L5.k" valueReference="105" description="Axial stiffness of the disc between L4 and L5 (N/m); paper Table II" causality="parameter" variability="fixed">
      <Real declaredType="Stiffness" unit="N/m" start="1870000.0"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="L5_S1.k" valueReference="106" description="Axial stiffness of the disc between L5 and S1 (pelvis) (N/m); paper Table II" causality="parameter" variability="fixed">
      <Real declaredType="Stiffness" unit="N/m" start="1470000.0"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="Head.m" valueReference="107" description="Mass of Head (kg); paper Table I, translational" causality="parameter" variability="fixed">
      <Real declaredType="Mass" unit="kg" start="4.5"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="C1.m" valueReference="108" description="Mass of C1 (kg); paper Table I, translational" causality="parameter" variability="fixed">
      <Real declaredType="Mass" unit="kg" start="0.815"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="C2.m" valueReference="109" description="Mass of C2 (kg); paper Table I, translational" causality="parameter" variability="fixed">
      <Real declaredType="Mass" unit="kg" start="0.815"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="C3.m" valueReference="110" description="Mass of C3 (kg); paper Table I, translational" causality="parameter" variability="fixed">
      <Real declaredType="Mass" unit="kg" start="0.815"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="C4.m" valueReference="111" description="Mass of C4 (kg); paper Table I, translational" causality="parameter" variability="fixed">
      <Real declaredType="Mass" unit="kg" start="0.815"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="C5.m" valueReference="112" description="Mass of C5 (kg); paper Table I, translational" causality="parameter" variability="fixed">
      <Real declaredType="Mass" unit="kg" start="0.815"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="C6.m" valueReference="113" description="Mass of C6 (kg); paper Table I, translational" causality="parameter" variability="fixed">
      <Real declaredType="Mass" unit="kg" start="0.9"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="C7.m" valueReference="114" description="Mass of C7 (kg); paper Table I, translational" causality="parameter" variability="fixed">
      <Real declaredType="Mass" unit="kg" start="1.2"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="T1.m" valueReference="115" description="Mass of T1 (kg); paper Table I, translational" causality="parameter" variability="fixed">
      <Real declaredType="Mass" unit="kg" start="2.114"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="T2.m" valueReference="116" description="Mass of T2 (kg); paper Table I, translational" causality="parameter" variability="fixed">
      <Real declaredType="Mass" unit="kg" start="1.829"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="T3.m" valueReference="117" description="Mass of T3 (kg); paper Table I, translational" causality="parameter" variability="fixed">
      <Real declaredType="Mass" unit="kg" start="1.915"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="T4.m" valueReference="118" description="Mass of T4 (kg); paper Table I, translational" causality="parameter" variability="fixed">
      <Real declaredType="Mass" unit="kg" start="1.819"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="T5.m" valueReference="119" description="Mass of T5 (kg); paper Table I, translational" causality="parameter" variability="fixed">
      <Real declaredType="Mass" unit="kg" start="1.93"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="T6.m" valueReference="120" description="Mass of T6 (kg); paper Table I, translational" causality="parameter" variability="fixed">
      <Real declaredType="Mass" unit="kg" start="1.948"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="T7.m" valueReference="121" description="Mass of T7 (kg); paper Table I, translational" causality="parameter" variability="fixed">
      <Real declaredType="Mass" unit="kg" start="1.308"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="T8.m" valueReference="122" description="Mass of T8 (kg); paper Table I, translational" causality="parameter" variability="fixed">
      <Real declaredType="Mass" unit="kg" start="1.326"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="T9.m" valueReference="123" description="Mass of T9 (kg); paper Table I, translational" causality="parameter" variability="fixed">
      <Real declaredType="Mass" unit="kg" start="1.417"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="T10.m" valueReference="124" description="Mass of T10 (kg); paper Table I, translational" causality="parameter" variability="fixed">
      <Real declaredType="Mass" unit="kg" start="1.352"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="T11.m" valueReference="125" description="Mass of T11 (kg); paper Table I, translational" causality="parameter" variability="fixed">
      <Real declaredType="Mass" unit="kg" start="0.3184"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="T12.m" valueReference="126" description="Mass of T12 (kg); paper Table I, translational" causality="parameter" variability="fixed">
      <Real declaredType="Mass" unit="kg" start="0.3329"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="L1.m" valueReference="127" description="Mass of L1 (kg); paper Table I, translational" causality="parameter" variability="fixed">
      <Real declaredType="Mass" unit="kg" start="0.2842"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="L2.m" valueReference="128" description="Mass of L2 (kg); paper Table I, translational" causality="parameter" variability="fixed">
      <Real declaredType="Mass" unit="kg" start="0.342"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="L3.m" valueReference="129" description="Mass of L3 (kg); paper Table I, translational" causality="parameter" variability="fixed">
      <Real declaredType="Mass" unit="kg" start="0.4325"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="L4.m" valueReference="130" description="Mass of L4 (kg); paper Table I, translational" causality="parameter" variability="fixed">
      <Real declaredType="Mass" unit="kg" start="0.5621"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="L5.m" valueReference="131" description="Mass of L5 (kg); paper Table I, translational" causality="parameter" variability="fixed">
      <Real declaredType="Mass" unit="kg" start="0.4659"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="Pelvis.m" valueReference="132" description="Mass of Pelvis (kg); paper Table I, translational" causality="parameter" variability="fixed">
      <Real declaredType="Mass" unit="kg" start="16.877"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="alpha" valueReference="133" description="Mass-proportional Rayleigh damping coefficient, C = alpha*M + beta*K (1/s)" causality="parameter" variability="fixed">
      <Real declaredType="MassDampingCoefficient" unit="1/s" start="19.475"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="beta" valueReference="134" description="Stiffness-proportional Rayleigh damping coefficient, C = alpha*M + beta*K (s)" causality="parameter" variability="fixed">
      <Real declaredType="StiffnessDampingCoefficient" unit="s" start="0.00265"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="solver" valueReference="135" description="Integrator of the spine equations: exact (matrix exponential, exact for a piecewise-linear input) or newmark (Newmark-beta, sub-stepped to newmark.step)" causality="parameter" variability="fixed">
      <Enumeration declaredType="Solver" start="1"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="newmark.step" valueReference="136" description="Largest internal step of the Newmark integrator (s); each communication step is split evenly" causality="parameter" variability="fixed">
      <Real declaredType="Time" unit="s" start="0.0001"/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="newmark.gamma" valueReference="137" description="Newmark gamma (0.5 with beta 0.25: average acceleration, unconditionally stable)" causality="parameter" variability="fixed">
      <Real start="0.5"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="newmark.beta" valueReference="138" description="Newmark beta, 0 &lt; beta &lt;= 0.5" causality="parameter" variability="fixed">
      <Real start="0.25"/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="cushion" valueReference="139" description="Seat cushion option: a spring-damper between seat and pelvis, making the pelvis a moving body" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 141 -->
    <ScalarVariable name="cushion.k" valueReference="140" description="Cushion (buttock tissue) stiffness, used when cushion = true (N/m); Van Toen et al. 2012 mean" causality="parameter" variability="fixed">
      <Real declaredType="Stiffness" unit="N/m" start="180500.0"/>
    </ScalarVariable>
    <!-- index 142 -->
    <ScalarVariable name="cushion.c" valueReference="141" description="Cushion (buttock tissue) damping, used when cushion = true (N.s/m); Van Toen et al. 2012 mean" causality="parameter" variability="fixed">
      <Real declaredType="Damping" unit="N.s/m" start="3130.0"/>
    </ScalarVariable>
    <!-- index 143 -->
    <ScalarVariable name="gravity" valueReference="142" description="Gravity along the spine (m/s2), &gt;= 0: 0 as in the paper, 9.80665 for a pilot seated in 1 g; the model starts from the static equilibrium under it" causality="parameter" variability="fixed">
      <Real declaredType="Acceleration" unit="m/s2" start="0.0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <!-- Output dependencies on the input are the true ones, not "all feedthrough": the absolute
         accelerations x_i" + a of the moving bodies do not contain a, since x" = -M^-1 (K x + C v) - (a + g);
         so disc compressions and forces, the forces on the moving bodies, head_acceleration and DRI depend
         on the states only. Pelvis.force (m_Pelvis * a with a rigid seat) and seat_force (which contains
         m_Pelvis * (a + g)) depend on seat_acceleration directly; with cushion = true they do not, and the
         declared dependency is then a permitted superset. tests/fmi_interface.rs checks this numerically. -->
    <Outputs>
      <Unknown index="2" dependencies=""/>
      <Unknown index="3" dependencies=""/>
      <Unknown index="4" dependencies=""/>
      <Unknown index="5" dependencies=""/>
      <Unknown index="6" dependencies=""/>
      <Unknown index="7" dependencies=""/>
      <Unknown index="8" dependencies=""/>
      <Unknown index="9" dependencies=""/>
      <Unknown index="10" dependencies=""/>
      <Unknown index="11" dependencies=""/>
      <Unknown index="12" dependencies=""/>
      <Unknown index="13" dependencies=""/>
      <Unknown index="14" dependencies=""/>
      <Unknown index="15" dependencies=""/>
      <Unknown index="16" dependencies=""/>
      <Unknown index="17" dependencies=""/>
      <Unknown index="18" dependencies=""/>
      <Unknown index="19" dependencies=""/>
      <Unknown index="20" dependencies=""/>
      <Unknown index="21" dependencies=""/>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies=""/>
      <Unknown index="28" dependencies=""/>
      <Unknown index="29" dependencies=""/>
      <Unknown index="30" dependencies=""/>
      <Unknown index="31" dependencies=""/>
      <Unknown index="32" dependencies=""/>
      <Unknown index="33" dependencies=""/>
      <Unknown index="34" dependencies=""/>
      <Unknown index="35" dependencies=""/>
      <Unknown index="36" dependencies=""/>
      <Unknown index="37" dependencies=""/>
      <Unknown index="38" dependencies=""/>
      <Unknown index="39" dependencies=""/>
      <Unknown index="40" dependencies=""/>
      <Unknown index="41" dependencies=""/>
      <Unknown index="42" dependencies=""/>
      <Unknown index="43" dependencies=""/>
      <Unknown index="44" dependencies=""/>
      <Unknown index="45" dependencies=""/>
      <Unknown index="46" dependencies=""/>
      <Unknown index="47" dependencies=""/>
      <Unknown index="48" dependencies=""/>
      <Unknown index="49" dependencies=""/>
      <Unknown index="50" dependencies=""/>
      <Unknown index="51" dependencies=""/>
      <Unknown index="52" dependencies=""/>
      <Unknown index="53" dependencies=""/>
      <Unknown index="54" dependencies=""/>
      <Unknown index="55" dependencies=""/>
      <Unknown index="56" dependencies=""/>
      <Unknown index="57" dependencies=""/>
      <Unknown index="58" dependencies=""/>
      <Unknown index="59" dependencies=""/>
      <Unknown index="60" dependencies=""/>
      <Unknown index="61" dependencies=""/>
      <Unknown index="62" dependencies=""/>
      <Unknown index="63" dependencies=""/>
      <Unknown index="64" dependencies=""/>
      <Unknown index="65" dependencies=""/>
      <Unknown index="66" dependencies=""/>
      <Unknown index="67" dependencies=""/>
      <Unknown index="68" dependencies=""/>
      <Unknown index="69" dependencies=""/>
      <Unknown index="70" dependencies=""/>
      <Unknown index="71" dependencies=""/>
      <Unknown index="72" dependencies=""/>
      <Unknown index="73" dependencies=""/>
      <Unknown index="74" dependencies=""/>
      <Unknown index="75" dependencies=""/>
      <Unknown index="76" dependencies=""/>
      <Unknown index="77" dependencies="1"/>
      <Unknown index="78" dependencies="1"/>
      <Unknown index="79" dependencies=""/>
      <Unknown index="80" dependencies=""/>
      <Unknown index="81" dependencies=""/>
      <Unknown index="82" dependencies=""/>
    </Outputs>
    <!-- At initialization the outputs depend on the physical parameters (a superset: the static
         state under gravity involves every mass and stiffness); DRI and DRI_max start at 0. -->
    <InitialUnknowns>
      <Unknown index="2" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 140 141 142 143"/>
      <Unknown index="3" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 140 141 142 143"/>
      <Unknown index="4" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 140 141 142 143"/>
      <Unknown index="5" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 140 141 142 143"/>
      <Unknown index="6" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 140 141 142 143"/>
      <Unknown index="7" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 140 141 142 143"/>
      <Unknown index="8" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 140 141 142 143"/>
      <Unknown index="9" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 140 141 142 143"/>
      <Unknown index="10" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 140 141 142 143"/>
      <Unknown index="11" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 140 141 142 143"/>
      <Unknown index="12" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 140 141 142 143"/>
      <Unknown index="13" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 140 141 142 143"/>
      <Unknown index="14" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 140 141 142 143"/>
      <Unknown index="15" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 140 141 142 143"/>
      <Unknown index="16" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 140 141 142 143"/>
      <Unknown index="17" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 140 141 142 143"/>
      <Unknown index="18" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 140 141 142 143"/>
      <Unknown index="19" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 140 141 142 143"/>
      <Unknown index="20" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 140 141 142 143"/>
      <Unknown index="21" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 140 141 142 143"/>
      <Unknown index="22" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 140 141 142 143"/>
      <Unknown index="23" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 140 141 142 143"/>
      <Unknown index="24" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 140 141 142 143"/>
      <Unknown index="25" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 140 141 142 143"/>
      <Unknown index="26" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 140 141 142 143"/>
      <Unknown index="27" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 140 141 142 143"/>
      <Unknown index="28" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 140 141 142 143"/>
      <Unknown index="29" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 140 141 142 143"/>
      <Unknown index="30" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 140 141 142 143"/>
      <Unknown index="31" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 140 141 142 143"/>
      <Unknown index="32" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 140 141 142 143"/>
      <Unknown index="33" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 140 141 142 143"/>
      <Unknown index="34" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 140 141 142 143"/>
      <Unknown index="35" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 140 141 142 143"/>
      <Unknown index="36" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 140 141 142 143"/>
      <Unknown index="37" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 140 141 142 143"/>
      <Unknown index="38" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 140 141 142 143"/>
      <Unknown index="39" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 140 141 142 143"/>
      <Unknown index="40" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 140 141 142 143"/>
      <Unknown index="41" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 140 141 142 143"/>
      <Unknown index="42" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 140 141 142 143"/>
      <Unknown index="43" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 140 141 142 143"/>
      <Unknown index="44" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 140 141 142 143"/>
      <Unknown index="45" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 140 141 142 143"/>
      <Unknown index="46" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 140 141 142 143"/>
      <Unknown index="47" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 140 141 142 143"/>
      <Unknown index="48" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 140 141 142 143"/>
      <Unknown index="49" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 140 141 142 143"/>
      <Unknown index="50" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 140 141 142 143"/>
      <Unknown index="51" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 140 141 142 143"/>
      <Unknown index="52" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 140 141 142 143"/>
      <Unknown index="53" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 140 141 142 143"/>
      <Unknown index="54" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 140 141 142 143"/>
      <Unknown index="55" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 140 141 142 143"/>
      <Unknown index="56" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 140 141 142 143"/>
      <Unknown index="57" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 140 141 142 143"/>
      <Unknown index="58" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 140 141 142 143"/>
      <Unknown index="59" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 140 141 142 143"/>
      <Unknown index="60" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 140 141 142 143"/>
      <Unknown index="61" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 140 141 142 143"/>
      <Unknown index="62" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 140 141 142 143"/>
      <Unknown index="63" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 140 141 142 143"/>
      <Unknown index="64" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 140 141 142 143"/>
      <Unknown index="65" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 140 141 142 143"/>
      <Unknown index="66" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 140 141 142 143"/>
      <Unknown index="67" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 140 141 142 143"/>
      <Unknown index="68" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 140 141 142 143"/>
      <Unknown index="69" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 140 141 142 143"/>
      <Unknown index="70" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 140 141 142 143"/>
      <Unknown index="71" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 140 141 142 143"/>
      <Unknown index="72" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 140 141 142 143"/>
      <Unknown index="73" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 140 141 142 143"/>
      <Unknown index="74" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 140 141 142 143"/>
      <Unknown index="75" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 140 141 142 143"/>
      <Unknown index="76" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 140 141 142 143"/>
      <Unknown index="77" dependencies="1 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 140 141 142 143"/>
      <Unknown index="78" dependencies="1 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 140 141 142 143"/>
      <Unknown index="79" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 140 141 142 143"/>
      <Unknown index="80" dependencies=""/>
      <Unknown index="81" dependencies=""/>
      <Unknown index="82" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 140 141 142 143"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
