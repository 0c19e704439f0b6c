<?xml version="1.0" encoding="UTF-8"?>
<!-- Written by the packaging step from src/interface/description.rs, with the
     dependencies that src/interface/structure.rs computes from the model. Do not edit:
     rewrite it with the packaging argument model-description (a comment cannot hold the command
     line's double hyphen). The guid is the FNV-1a-128 hash of the FMI 2.0 text from the
     ModelVariables start tag to the ModelStructure end tag. -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="SpineEjection"
  guid="{9a4d72a9-6b95-6b26-a31b-0fc5d5d7f242}"
  description="Lumped-mass model of the human spine under aircraft seat ejection (Unnikrishnan and Shankar): head, 24 vertebrae and pelvis joined by 25 axial spring-damper discs, driven by the seat acceleration"
  version="0.1.0"
  license="MIT OR Apache-2.0"
  generationTool="spine-ejection packaging (src/interface/description.rs)"
  variableNamingConvention="structured"
  numberOfEventIndicators="3">
  <ModelExchange
    modelIdentifier="SpineEjection"
    needsExecutionTool="false"
    completedIntegratorStepNotNeeded="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="true"/>
  <CoSimulation
    modelIdentifier="SpineEjection"
    needsExecutionTool="false"
    canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="true"
    maxOutputDerivativeOrder="1"
    canRunAsynchronuously="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="true"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000.0"/>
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
      <DisplayUnit name="ms" factor="1000.0"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
      <DisplayUnit name="N/mm" factor="0.001"/>
      <DisplayUnit name="kN/m" factor="0.001"/>
      <DisplayUnit name="MN/m" factor="1e-6"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
      <DisplayUnit name="kN.s/m" factor="0.001"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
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
    <SimpleType name="Displacement">
      <Real quantity="Length" unit="m" displayUnit="mm" nominal="0.01"/>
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
    <SimpleType name="Stiffness">
      <Real quantity="TranslationalSpringConstant" unit="N/m" displayUnit="MN/m"/>
    </SimpleType>
    <SimpleType name="StiffnessDampingCoefficient">
      <Real quantity="Time" unit="s" displayUnit="ms"/>
    </SimpleType>
    <SimpleType name="Time">
      <Real quantity="Time" unit="s" displayUnit="ms"/>
    </SimpleType>
    <SimpleType name="Velocity">
      <Real quantity="Velocity" unit="m/s" nominal="0.1"/>
    </SimpleType>
    <SimpleType name="Solver">
      <Enumeration>
        <Item name="exact" value="1" description="Matrix exponential of the augmented system, exact for a piecewise-linear input"/>
        <Item name="newmark" value="2" description="Newmark-beta (the paper's method), sub-stepped to newmark.step"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Mode changes of the instance: instantiation, initialization, reset, termination"/>
    <Category name="logStatusWarning" description="Calls that returned Warning"/>
    <Category name="logStatusError" description="Calls that returned Error, with the reason (always logged)"/>
    <Category name="logAll" description="Everything above"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="0.5" stepSize="0.001"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="seat_acceleration" valueReference="0" description="Vertical acceleration of the seat, positive up (+Gz, eyeballs down), m/s2; the occupant is strapped to it. With gravity &gt; 0 it is the acceleration on top of the 1 g static state." causality="input" variability="continuous">
      <Real declaredType="Acceleration" unit="m/s2" min="-4903.325" max="4903.325" start="0.0"/>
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
    <ScalarVariable name="DRI_max" valueReference="80" description="Running maximum of DRI since the start; ejection-seat standards set DRI &lt;= 18. Co-Simulation: the exact continuous-time maximum, found inside every step. Model Exchange: the largest of the current DRI and the maxima, over every accepted integrator step (CompletedIntegratorStep, event mode), of the cubic Hermite interpolant of the DRI states between the step's ends, so as accurate as the importer's solver" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="cushion.compression" valueReference="81" description="Compression of the seat cushion, positive when it shortens (m); 0 when cushion = false" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Compression" unit="m"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="Head_C1.k" valueReference="82" description="Axial stiffness of the disc between Head and C1 (N/m); paper Table II; the reference value occupant.mass scales (by lambda)" causality="parameter" variability="fixed">
      <Real declaredType="Stiffness" unit="N/m" min="10000.0" max="100000000.0" start="550000.0"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="C1_C2.k" valueReference="83" description="Axial stiffness of the disc between C1 and C2 (N/m); paper Table II; the reference value occupant.mass scales (by lambda)" causality="parameter" variability="fixed">
      <Real declaredType="Stiffness" unit="N/m" min="10000.0" max="100000000.0" start="330000.0"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="C2_C3.k" valueReference="84" description="Axial stiffness of the disc between C2 and C3 (N/m); paper Table II; the reference value occupant.mass scales (by lambda)" causality="parameter" variability="fixed">
      <Real declaredType="Stiffness" unit="N/m" min="10000.0" max="100000000.0" start="700000.0"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="C3_C4.k" valueReference="85" description="Axial stiffness of the disc between C3 and C4 (N/m); paper Table II; the reference value occupant.mass scales (by lambda)" causality="parameter" variability="fixed">
      <Real declaredType="Stiffness" unit="N/m" min="10000.0" max="100000000.0" start="760000.0"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="C4_C5.k" valueReference="86" description="Axial stiffness of the disc between C4 and C5 (N/m); paper Table II; the reference value occupant.mass scales (by lambda)" causality="parameter" variability="fixed">
      <Real declaredType="Stiffness" unit="N/m" min="10000.0" max="100000000.0" start="794000.0"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="C5_C6.k" valueReference="87" description="Axial stiffness of the disc between C5 and C6 (N/m); paper Table II; the reference value occupant.mass scales (by lambda)" causality="parameter" variability="fixed">
      <Real declaredType="Stiffness" unit="N/m" min="10000.0" max="100000000.0" start="967000.0"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="C6_C7.k" valueReference="88" description="Axial stiffness of the disc between C6 and C7 (N/m); paper Table II; the reference value occupant.mass scales (by lambda)" causality="parameter" variability="fixed">
      <Real declaredType="Stiffness" unit="N/m" min="10000.0" max="100000000.0" start="1014000.0"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="C7_T1.k" valueReference="89" description="Axial stiffness of the disc between C7 and T1 (N/m); paper Table II; the reference value occupant.mass scales (by lambda)" causality="parameter" variability="fixed">
      <Real declaredType="Stiffness" unit="N/m" min="10000.0" max="100000000.0" start="1334000.0"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="T1_T2.k" valueReference="90" description="Axial stiffness of the disc between T1 and T2 (N/m); paper Table II; the reference value occupant.mass scales (by lambda)" causality="parameter" variability="fixed">
      <Real declaredType="Stiffness" unit="N/m" min="10000.0" max="100000000.0" start="700000.0"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="T2_T3.k" valueReference="91" description="Axial stiffness of the disc between T2 and T3 (N/m); paper Table II; the reference value occupant.mass scales (by lambda)" causality="parameter" variability="fixed">
      <Real declaredType="Stiffness" unit="N/m" min="10000.0" max="100000000.0" start="1200000.0"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="T3_T4.k" valueReference="92" description="Axial stiffness of the disc between T3 and T4 (N/m); paper Table II; the reference value occupant.mass scales (by lambda)" causality="parameter" variability="fixed">
      <Real declaredType="Stiffness" unit="N/m" min="10000.0" max="100000000.0" start="1500000.0"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="T4_T5.k" valueReference="93" description="Axial stiffness of the disc between T4 and T5 (N/m); paper Table II; the reference value occupant.mass scales (by lambda)" causality="parameter" variability="fixed">
      <Real declaredType="Stiffness" unit="N/m" min="10000.0" max="100000000.0" start="2100000.0"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="T5_T6.k" valueReference="94" description="Axial stiffness of the disc between T5 and T6 (N/m); paper Table II; the reference value occupant.mass scales (by lambda)" causality="parameter" variability="fixed">
      <Real declaredType="Stiffness" unit="N/m" min="10000.0" max="100000000.0" start="1900000.0"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="T6_T7.k" valueReference="95" description="Axial stiffness of the disc between T6 and T7 (N/m); paper Table II; the reference value occupant.mass scales (by lambda)" causality="parameter" variability="fixed">
      <Real declaredType="Stiffness" unit="N/m" min="10000.0" max="100000000.0" start="1800000.0"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="T7_T8.k" valueReference="96" description="Axial stiffness of the disc between T7 and T8 (N/m); paper Table II; the reference value occupant.mass scales (by lambda)" causality="parameter" variability="fixed">
      <Real declaredType="Stiffness" unit="N/m" min="10000.0" max="100000000.0" start="1500000.0"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="T8_T9.k" valueReference="97" description="Axial stiffness of the disc between T8 and T9 (N/m); paper Table II; the reference value occupant.mass scales (by lambda)" causality="parameter" variability="fixed">
      <Real declaredType="Stiffness" unit="N/m" min="10000.0" max="100000000.0" start="1500000.0"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="T9_T10.k" valueReference="98" description="Axial stiffness of the disc between T9 and T10 (N/m); paper Table II; the reference value occupant.mass scales (by lambda)" causality="parameter" variability="fixed">
      <Real declaredType="Stiffness" unit="N/m" min="10000.0" max="100000000.0" start="1500000.0"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="T10_T11.k" valueReference="99" description="Axial stiffness of the disc between T10 and T11 (N/m); paper Table II; the reference value occupant.mass scales (by lambda)" causality="parameter" variability="fixed">
      <Real declaredType="Stiffness" unit="N/m" min="10000.0" max="100000000.0" start="1500000.0"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="T11_T12.k" valueReference="100" description="Axial stiffness of the disc between T11 and T12 (N/m); paper Table II; the reference value occupant.mass scales (by lambda)" causality="parameter" variability="fixed">
      <Real declaredType="Stiffness" unit="N/m" min="10000.0" max="100000000.0" start="1500000.0"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="T12_L1.k" valueReference="101" description="Axial stiffness of the disc between T12 and L1 (N/m); paper Table II; the reference value occupant.mass scales (by lambda)" causality="parameter" variability="fixed">
      <Real declaredType="Stiffness" unit="N/m" min="10000.0" max="100000000.0" start="1800000.0"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="L1_L2.k" valueReference="102" description="Axial stiffness of the disc between L1 and L2 (N/m); paper Table II; the reference value occupant.mass scales (by lambda)" causality="parameter" variability="fixed">
      <Real declaredType="Stiffness" unit="N/m" min="10000.0" max="100000000.0" start="2130000.0"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="L2_L3.k" valueReference="103" description="Axial stiffness of the disc between L2 and L3 (N/m); paper Table II; the reference value occupant.mass scales (by lambda)" causality="parameter" variability="fixed">
      <Real declaredType="Stiffness" unit="N/m" min="10000.0" max="100000000.0" start="2000000.0"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="L3_L4.k" valueReference="104" description="Axial stiffness of the disc between L3 and L4 (N/m); paper Table II; the reference value occupant.mass scales (by lambda)" causality="parameter" variability="fixed">
      <Real declaredType="Stiffness" unit="N/m" min="10000.0" max="100000000.0" start="2000000.0"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="L4_L5.k" valueReference="105" description="Axial stiffness of the disc between L4 and L5 (N/m); paper Table II; the reference value occupant.mass scales (by lambda)" causality="parameter" variability="fixed">
      <Real declaredType="Stiffness" unit="N/m" min="10000.0" max="100000000.0" start="1870000.0"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="L5_S1.k" valueReference="106" description="Axial stiffness of the disc between L5 and S1 (pelvis) (N/m); paper Table II; the reference value occupant.mass scales (by lambda)" causality="parameter" variability="fixed">
      <Real declaredType="Stiffness" unit="N/m" min="10000.0" max="100000000.0" start="1470000.0"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="Head.m" valueReference="107" description="Mass of Head (kg); paper Table I, translational; the reference value occupant.mass scales (by lambda^3)" causality="parameter" variability="fixed">
      <Real declaredType="Mass" unit="kg" min="0.05" max="50.0" start="4.5"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="C1.m" valueReference="108" description="Mass of C1 (kg); paper Table I, translational; the reference value occupant.mass scales (by lambda^3)" causality="parameter" variability="fixed">
      <Real declaredType="Mass" unit="kg" min="0.05" max="50.0" start="0.815"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="C2.m" valueReference="109" description="Mass of C2 (kg); paper Table I, translational; the reference value occupant.mass scales (by lambda^3)" causality="parameter" variability="fixed">
      <Real declaredType="Mass" unit="kg" min="0.05" max="50.0" start="0.815"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="C3.m" valueReference="110" description="Mass of C3 (kg); paper Table I, translational; the reference value occupant.mass scales (by lambda^3)" causality="parameter" variability="fixed">
      <Real declaredType="Mass" unit="kg" min="0.05" max="50.0" start="0.815"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="C4.m" valueReference="111" description="Mass of C4 (kg); paper Table I, translational; the reference value occupant.mass scales (by lambda^3)" causality="parameter" variability="fixed">
      <Real declaredType="Mass" unit="kg" min="0.05" max="50.0" start="0.815"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="C5.m" valueReference="112" description="Mass of C5 (kg); paper Table I, translational; the reference value occupant.mass scales (by lambda^3)" causality="parameter" variability="fixed">
      <Real declaredType="Mass" unit="kg" min="0.05" max="50.0" start="0.815"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="C6.m" valueReference="113" description="Mass of C6 (kg); paper Table I, translational; the reference value occupant.mass scales (by lambda^3)" causality="parameter" variability="fixed">
      <Real declaredType="Mass" unit="kg" min="0.05" max="50.0" start="0.9"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="C7.m" valueReference="114" description="Mass of C7 (kg); paper Table I, translational; the reference value occupant.mass scales (by lambda^3)" causality="parameter" variability="fixed">
      <Real declaredType="Mass" unit="kg" min="0.05" max="50.0" start="1.2"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="T1.m" valueReference="115" description="Mass of T1 (kg); paper Table I, translational; the reference value occupant.mass scales (by lambda^3)" causality="parameter" variability="fixed">
      <Real declaredType="Mass" unit="kg" min="0.05" max="50.0" start="2.114"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="T2.m" valueReference="116" description="Mass of T2 (kg); paper Table I, translational; the reference value occupant.mass scales (by lambda^3)" causality="parameter" variability="fixed">
      <Real declaredType="Mass" unit="kg" min="0.05" max="50.0" start="1.829"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="T3.m" valueReference="117" description="Mass of T3 (kg); paper Table I, translational; the reference value occupant.mass scales (by lambda^3)" causality="parameter" variability="fixed">
      <Real declaredType="Mass" unit="kg" min="0.05" max="50.0" start="1.915"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="T4.m" valueReference="118" description="Mass of T4 (kg); paper Table I, translational; the reference value occupant.mass scales (by lambda^3)" causality="parameter" variability="fixed">
      <Real declaredType="Mass" unit="kg" min="0.05" max="50.0" start="1.819"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="T5.m" valueReference="119" description="Mass of T5 (kg); paper Table I, translational; the reference value occupant.mass scales (by lambda^3)" causality="parameter" variability="fixed">
      <Real declaredType="Mass" unit="kg" min="0.05" max="50.0" start="1.93"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="T6.m" valueReference="120" description="Mass of T6 (kg); paper Table I, translational; the reference value occupant.mass scales (by lambda^3)" causality="parameter" variability="fixed">
      <Real declaredType="Mass" unit="kg" min="0.05" max="50.0" start="1.948"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="T7.m" valueReference="121" description="Mass of T7 (kg); paper Table I, translational; the reference value occupant.mass scales (by lambda^3)" causality="parameter" variability="fixed">
      <Real declaredType="Mass" unit="kg" min="0.05" max="50.0" start="1.308"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="T8.m" valueReference="122" description="Mass of T8 (kg); paper Table I, translational; the reference value occupant.mass scales (by lambda^3)" causality="parameter" variability="fixed">
      <Real declaredType="Mass" unit="kg" min="0.05" max="50.0" start="1.326"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="T9.m" valueReference="123" description="Mass of T9 (kg); paper Table I, translational; the reference value occupant.mass scales (by lambda^3)" causality="parameter" variability="fixed">
      <Real declaredType="Mass" unit="kg" min="0.05" max="50.0" start="1.417"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="T10.m" valueReference="124" description="Mass of T10 (kg); paper Table I, translational; the reference value occupant.mass scales (by lambda^3)" causality="parameter" variability="fixed">
      <Real declaredType="Mass" unit="kg" min="0.05" max="50.0" start="1.352"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="T11.m" valueReference="125" description="Mass of T11 (kg); paper Table I, translational; the reference value occupant.mass scales (by lambda^3)" causality="parameter" variability="fixed">
      <Real declaredType="Mass" unit="kg" min="0.05" max="50.0" start="0.3184"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="T12.m" valueReference="126" description="Mass of T12 (kg); paper Table I, translational; the reference value occupant.mass scales (by lambda^3)" causality="parameter" variability="fixed">
      <Real declaredType="Mass" unit="kg" min="0.05" max="50.0" start="0.3329"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="L1.m" valueReference="127" description="Mass of L1 (kg); paper Table I, translational; the reference value occupant.mass scales (by lambda^3)" causality="parameter" variability="fixed">
      <Real declaredType="Mass" unit="kg" min="0.05" max="50.0" start="0.2842"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="L2.m" valueReference="128" description="Mass of L2 (kg); paper Table I, translational; the reference value occupant.mass scales (by lambda^3)" causality="parameter" variability="fixed">
      <Real declaredType="Mass" unit="kg" min="0.05" max="50.0" start="0.342"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="L3.m" valueReference="129" description="Mass of L3 (kg); paper Table I, translational; the reference value occupant.mass scales (by lambda^3)" causality="parameter" variability="fixed">
      <Real declaredType="Mass" unit="kg" min="0.05" max="50.0" start="0.4325"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="L4.m" valueReference="130" description="Mass of L4 (kg); paper Table I, translational; the reference value occupant.mass scales (by lambda^3)" causality="parameter" variability="fixed">
      <Real declaredType="Mass" unit="kg" min="0.05" max="50.0" start="0.5621"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="L5.m" valueReference="131" description="Mass of L5 (kg); paper Table I, translational; the reference value occupant.mass scales (by lambda^3)" causality="parameter" variability="fixed">
      <Real declaredType="Mass" unit="kg" min="0.05" max="50.0" start="0.4659"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="Pelvis.m" valueReference="132" description="Mass of Pelvis (kg); paper Table I, translational; the reference value occupant.mass scales (by lambda^3)" causality="parameter" variability="fixed">
      <Real declaredType="Mass" unit="kg" min="0.05" max="50.0" start="16.877"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="alpha" valueReference="133" description="Mass-proportional Rayleigh damping coefficient, C = alpha*M + beta*K (1/s); the reference value occupant.mass scales (by 1/lambda)" causality="parameter" variability="fixed">
      <Real declaredType="MassDampingCoefficient" unit="1/s" min="0.0" max="1000.0" start="19.475"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="beta" valueReference="134" description="Stiffness-proportional Rayleigh damping coefficient, C = alpha*M + beta*K (s); the reference value occupant.mass scales (by lambda)" causality="parameter" variability="fixed">
      <Real declaredType="StiffnessDampingCoefficient" unit="s" min="0.0" max="0.05" start="0.00265"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="solver" valueReference="135" description="Integrator of the spine equations: exact (matrix exponential, exact for a piecewise-linear input) or newmark (Newmark-beta, sub-stepped to newmark.step). Co-Simulation only: in Model Exchange the importer's integrator advances the states, so it has no effect there" causality="parameter" variability="fixed">
      <Enumeration declaredType="Solver" start="1"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="newmark.step" valueReference="136" description="Largest internal step of the Newmark integrator (s); each communication step is split evenly" causality="parameter" variability="fixed">
      <Real declaredType="Time" unit="s" min="1e-6" max="0.01" start="0.0002"/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="newmark.gamma" valueReference="137" description="Newmark gamma (0.5 with beta 0.25: average acceleration, unconditionally stable)" causality="parameter" variability="fixed">
      <Real min="0.5" max="1.0" start="0.5"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="newmark.beta" valueReference="138" description="Newmark beta, 0 &lt; beta &lt;= 0.5" causality="parameter" variability="fixed">
      <Real min="0.25" max="0.5" start="0.25"/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="cushion" valueReference="139" description="Seat cushion option: a spring-damper between seat and pelvis, making the pelvis a moving body" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 141 -->
    <ScalarVariable name="cushion.k" valueReference="140" description="Cushion (buttock tissue) stiffness, used when cushion = true (N/m); Van Toen et al. 2012 mean" causality="parameter" variability="fixed">
      <Real declaredType="Stiffness" unit="N/m" min="1000.0" max="100000000.0" start="180500.0"/>
    </ScalarVariable>
    <!-- index 142 -->
    <ScalarVariable name="cushion.c" valueReference="141" description="Cushion (buttock tissue) damping, used when cushion = true (N.s/m); Van Toen et al. 2012 mean" causality="parameter" variability="fixed">
      <Real declaredType="Damping" unit="N.s/m" min="0.0" max="100000.0" start="3130.0"/>
    </ScalarVariable>
    <!-- index 143 -->
    <ScalarVariable name="gravity" valueReference="142" description="Gravity along the spine (m/s2), &gt;= 0: 0 as in the paper, 9.80665 for a pilot seated in 1 g; the model starts from the static equilibrium under it" causality="parameter" variability="fixed">
      <Real declaredType="Acceleration" unit="m/s2" min="0.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 144 -->
    <ScalarVariable name="Head.x" valueReference="143" description="Displacement of Head relative to the seat, positive up (m); continuous state." causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Displacement" unit="m"/>
    </ScalarVariable>
    <!-- index 145 -->
    <ScalarVariable name="C1.x" valueReference="144" description="Displacement of C1 relative to the seat, positive up (m); continuous state." causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Displacement" unit="m"/>
    </ScalarVariable>
    <!-- index 146 -->
    <ScalarVariable name="C2.x" valueReference="145" description="Displacement of C2 relative to the seat, positive up (m); continuous state." causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Displacement" unit="m"/>
    </ScalarVariable>
    <!-- index 147 -->
    <ScalarVariable name="C3.x" valueReference="146" description="Displacement of C3 relative to the seat, positive up (m); continuous state." causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Displacement" unit="m"/>
    </ScalarVariable>
    <!-- index 148 -->
    <ScalarVariable name="C4.x" valueReference="147" description="Displacement of C4 relative to the seat, positive up (m); continuous state." causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Displacement" unit="m"/>
    </ScalarVariable>
    <!-- index 149 -->
    <ScalarVariable name="C5.x" valueReference="148" description="Displacement of C5 relative to the seat, positive up (m); continuous state." causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Displacement" unit="m"/>
    </ScalarVariable>
    <!-- index 150 -->
    <ScalarVariable name="C6.x" valueReference="149" description="Displacement of C6 relative to the seat, positive up (m); continuous state." causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Displacement" unit="m"/>
    </ScalarVariable>
    <!-- index 151 -->
    <ScalarVariable name="C7.x" valueReference="150" description="Displacement of C7 relative to the seat, positive up (m); continuous state." causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Displacement" unit="m"/>
    </ScalarVariable>
    <!-- index 152 -->
    <ScalarVariable name="T1.x" valueReference="151" description="Displacement of T1 relative to the seat, positive up (m); continuous state." causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Displacement" unit="m"/>
    </ScalarVariable>
    <!-- index 153 -->
    <ScalarVariable name="T2.x" valueReference="152" description="Displacement of T2 relative to the seat, positive up (m); continuous state." causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Displacement" unit="m"/>
    </ScalarVariable>
    <!-- index 154 -->
    <ScalarVariable name="T3.x" valueReference="153" description="Displacement of T3 relative to the seat, positive up (m); continuous state." causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Displacement" unit="m"/>
    </ScalarVariable>
    <!-- index 155 -->
    <ScalarVariable name="T4.x" valueReference="154" description="Displacement of T4 relative to the seat, positive up (m); continuous state." causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Displacement" unit="m"/>
    </ScalarVariable>
    <!-- index 156 -->
    <ScalarVariable name="T5.x" valueReference="155" description="Displacement of T5 relative to the seat, positive up (m); continuous state." causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Displacement" unit="m"/>
    </ScalarVariable>
    <!-- index 157 -->
    <ScalarVariable name="T6.x" valueReference="156" description="Displacement of T6 relative to the seat, positive up (m); continuous state." causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Displacement" unit="m"/>
    </ScalarVariable>
    <!-- index 158 -->
    <ScalarVariable name="T7.x" valueReference="157" description="Displacement of T7 relative to the seat, positive up (m); continuous state." causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Displacement" unit="m"/>
    </ScalarVariable>
    <!-- index 159 -->
    <ScalarVariable name="T8.x" valueReference="158" description="Displacement of T8 relative to the seat, positive up (m); continuous state." causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Displacement" unit="m"/>
    </ScalarVariable>
    <!-- index 160 -->
    <ScalarVariable name="T9.x" valueReference="159" description="Displacement of T9 relative to the seat, positive up (m); continuous state." causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Displacement" unit="m"/>
    </ScalarVariable>
    <!-- index 161 -->
    <ScalarVariable name="T10.x" valueReference="160" description="Displacement of T10 relative to the seat, positive up (m); continuous state." causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Displacement" unit="m"/>
    </ScalarVariable>
    <!-- index 162 -->
    <ScalarVariable name="T11.x" valueReference="161" description="Displacement of T11 relative to the seat, positive up (m); continuous state." causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Displacement" unit="m"/>
    </ScalarVariable>
    <!-- index 163 -->
    <ScalarVariable name="T12.x" valueReference="162" description="Displacement of T12 relative to the seat, positive up (m); continuous state." causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Displacement" unit="m"/>
    </ScalarVariable>
    <!-- index 164 -->
    <ScalarVariable name="L1.x" valueReference="163" description="Displacement of L1 relative to the seat, positive up (m); continuous state." causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Displacement" unit="m"/>
    </ScalarVariable>
    <!-- index 165 -->
    <ScalarVariable name="L2.x" valueReference="164" description="Displacement of L2 relative to the seat, positive up (m); continuous state." causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Displacement" unit="m"/>
    </ScalarVariable>
    <!-- index 166 -->
    <ScalarVariable name="L3.x" valueReference="165" description="Displacement of L3 relative to the seat, positive up (m); continuous state." causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Displacement" unit="m"/>
    </ScalarVariable>
    <!-- index 167 -->
    <ScalarVariable name="L4.x" valueReference="166" description="Displacement of L4 relative to the seat, positive up (m); continuous state." causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Displacement" unit="m"/>
    </ScalarVariable>
    <!-- index 168 -->
    <ScalarVariable name="L5.x" valueReference="167" description="Displacement of L5 relative to the seat, positive up (m); continuous state." causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Displacement" unit="m"/>
    </ScalarVariable>
    <!-- index 169 -->
    <ScalarVariable name="Pelvis.x" valueReference="168" description="Displacement of Pelvis relative to the seat, positive up (m); continuous state. With the rigid seat (cushion = false) the pelvis is strapped to the seat and this state is identically 0 (its derivative is 0 and a value set for it is ignored); it moves with cushion = true." causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Displacement" unit="m"/>
    </ScalarVariable>
    <!-- index 170 -->
    <ScalarVariable name="Head.v" valueReference="169" description="Velocity of Head relative to the seat, positive up (m/s); continuous state." causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Velocity" unit="m/s"/>
    </ScalarVariable>
    <!-- index 171 -->
    <ScalarVariable name="C1.v" valueReference="170" description="Velocity of C1 relative to the seat, positive up (m/s); continuous state." causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Velocity" unit="m/s"/>
    </ScalarVariable>
    <!-- index 172 -->
    <ScalarVariable name="C2.v" valueReference="171" description="Velocity of C2 relative to the seat, positive up (m/s); continuous state." causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Velocity" unit="m/s"/>
    </ScalarVariable>
    <!-- index 173 -->
    <ScalarVariable name="C3.v" valueReference="172" description="Velocity of C3 relative to the seat, positive up (m/s); continuous state." causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Velocity" unit="m/s"/>
    </ScalarVariable>
    <!-- index 174 -->
    <ScalarVariable name="C4.v" valueReference="173" description="Velocity of C4 relative to the seat, positive up (m/s); continuous state." causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Velocity" unit="m/s"/>
    </ScalarVariable>
    <!-- index 175 -->
    <ScalarVariable name="C5.v" valueReference="174" description="Velocity of C5 relative to the seat, positive up (m/s); continuous state." causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Velocity" unit="m/s"/>
    </ScalarVariable>
    <!-- index 176 -->
    <ScalarVariable name="C6.v" valueReference="175" description="Velocity of C6 relative to the seat, positive up (m/s); continuous state." causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Velocity" unit="m/s"/>
    </ScalarVariable>
    <!-- index 177 -->
    <ScalarVariable name="C7.v" valueReference="176" description="Velocity of C7 relative to the seat, positive up (m/s); continuous state." causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Velocity" unit="m/s"/>
    </ScalarVariable>
    <!-- index 178 -->
    <ScalarVariable name="T1.v" valueReference="177" description="Velocity of T1 relative to the seat, positive up (m/s); continuous state." causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Velocity" unit="m/s"/>
    </ScalarVariable>
    <!-- index 179 -->
    <ScalarVariable name="T2.v" valueReference="178" description="Velocity of T2 relative to the seat, positive up (m/s); continuous state." causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Velocity" unit="m/s"/>
    </ScalarVariable>
    <!-- index 180 -->
    <ScalarVariable name="T3.v" valueReference="179" description="Velocity of T3 relative to the seat, positive up (m/s); continuous state." causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Velocity" unit="m/s"/>
    </ScalarVariable>
    <!-- index 181 -->
    <ScalarVariable name="T4.v" valueReference="180" description="Velocity of T4 relative to the seat, positive up (m/s); continuous state." causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Velocity" unit="m/s"/>
    </ScalarVariable>
    <!-- index 182 -->
    <ScalarVariable name="T5.v" valueReference="181" description="Velocity of T5 relative to the seat, positive up (m/s); continuous state." causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Velocity" unit="m/s"/>
    </ScalarVariable>
    <!-- index 183 -->
    <ScalarVariable name="T6.v" valueReference="182" description="Velocity of T6 relative to the seat, positive up (m/s); continuous state." causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Velocity" unit="m/s"/>
    </ScalarVariable>
    <!-- index 184 -->
    <ScalarVariable name="T7.v" valueReference="183" description="Velocity of T7 relative to the seat, positive up (m/s); continuous state." causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Velocity" unit="m/s"/>
    </ScalarVariable>
    <!-- index 185 -->
    <ScalarVariable name="T8.v" valueReference="184" description="Velocity of T8 relative to the seat, positive up (m/s); continuous state." causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Velocity" unit="m/s"/>
    </ScalarVariable>
    <!-- index 186 -->
    <ScalarVariable name="T9.v" valueReference="185" description="Velocity of T9 relative to the seat, positive up (m/s); continuous state." causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Velocity" unit="m/s"/>
    </ScalarVariable>
    <!-- index 187 -->
    <ScalarVariable name="T10.v" valueReference="186" description="Velocity of T10 relative to the seat, positive up (m/s); continuous state." causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Velocity" unit="m/s"/>
    </ScalarVariable>
    <!-- index 188 -->
    <ScalarVariable name="T11.v" valueReference="187" description="Velocity of T11 relative to the seat, positive up (m/s); continuous state." causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Velocity" unit="m/s"/>
    </ScalarVariable>
    <!-- index 189 -->
    <ScalarVariable name="T12.v" valueReference="188" description="Velocity of T12 relative to the seat, positive up (m/s); continuous state." causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Velocity" unit="m/s"/>
    </ScalarVariable>
    <!-- index 190 -->
    <ScalarVariable name="L1.v" valueReference="189" description="Velocity of L1 relative to the seat, positive up (m/s); continuous state." causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Velocity" unit="m/s"/>
    </ScalarVariable>
    <!-- index 191 -->
    <ScalarVariable name="L2.v" valueReference="190" description="Velocity of L2 relative to the seat, positive up (m/s); continuous state." causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Velocity" unit="m/s"/>
    </ScalarVariable>
    <!-- index 192 -->
    <ScalarVariable name="L3.v" valueReference="191" description="Velocity of L3 relative to the seat, positive up (m/s); continuous state." causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Velocity" unit="m/s"/>
    </ScalarVariable>
    <!-- index 193 -->
    <ScalarVariable name="L4.v" valueReference="192" description="Velocity of L4 relative to the seat, positive up (m/s); continuous state." causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Velocity" unit="m/s"/>
    </ScalarVariable>
    <!-- index 194 -->
    <ScalarVariable name="L5.v" valueReference="193" description="Velocity of L5 relative to the seat, positive up (m/s); continuous state." causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Velocity" unit="m/s"/>
    </ScalarVariable>
    <!-- index 195 -->
    <ScalarVariable name="Pelvis.v" valueReference="194" description="Velocity of Pelvis relative to the seat, positive up (m/s); continuous state. Identically 0 with the rigid seat (cushion = false); it moves with cushion = true." causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Velocity" unit="m/s"/>
    </ScalarVariable>
    <!-- index 196 -->
    <ScalarVariable name="DRI.x" valueReference="195" description="Deflection delta of the DRI model (m), positive in compression; continuous state; DRI = omega_n^2*delta/g" causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Displacement" unit="m"/>
    </ScalarVariable>
    <!-- index 197 -->
    <ScalarVariable name="DRI.v" valueReference="196" description="Deflection rate of the DRI model (m/s); continuous state" causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Velocity" unit="m/s"/>
    </ScalarVariable>
    <!-- index 198 -->
    <ScalarVariable name="der(Head.x)" valueReference="197" description="Time derivative of Head.x" causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Velocity" unit="m/s" derivative="144"/>
    </ScalarVariable>
    <!-- index 199 -->
    <ScalarVariable name="der(C1.x)" valueReference="198" description="Time derivative of C1.x" causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Velocity" unit="m/s" derivative="145"/>
    </ScalarVariable>
    <!-- index 200 -->
    <ScalarVariable name="der(C2.x)" valueReference="199" description="Time derivative of C2.x" causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Velocity" unit="m/s" derivative="146"/>
    </ScalarVariable>
    <!-- index 201 -->
    <ScalarVariable name="der(C3.x)" valueReference="200" description="Time derivative of C3.x" causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Velocity" unit="m/s" derivative="147"/>
    </ScalarVariable>
    <!-- index 202 -->
    <ScalarVariable name="der(C4.x)" valueReference="201" description="Time derivative of C4.x" causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Velocity" unit="m/s" derivative="148"/>
    </ScalarVariable>
    <!-- index 203 -->
    <ScalarVariable name="der(C5.x)" valueReference="202" description="Time derivative of C5.x" causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Velocity" unit="m/s" derivative="149"/>
    </ScalarVariable>
    <!-- index 204 -->
    <ScalarVariable name="der(C6.x)" valueReference="203" description="Time derivative of C6.x" causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Velocity" unit="m/s" derivative="150"/>
    </ScalarVariable>
    <!-- index 205 -->
    <ScalarVariable name="der(C7.x)" valueReference="204" description="Time derivative of C7.x" causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Velocity" unit="m/s" derivative="151"/>
    </ScalarVariable>
    <!-- index 206 -->
    <ScalarVariable name="der(T1.x)" valueReference="205" description="Time derivative of T1.x" causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Velocity" unit="m/s" derivative="152"/>
    </ScalarVariable>
    <!-- index 207 -->
    <ScalarVariable name="der(T2.x)" valueReference="206" description="Time derivative of T2.x" causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Velocity" unit="m/s" derivative="153"/>
    </ScalarVariable>
    <!-- index 208 -->
    <ScalarVariable name="der(T3.x)" valueReference="207" description="Time derivative of T3.x" causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Velocity" unit="m/s" derivative="154"/>
    </ScalarVariable>
    <!-- index 209 -->
    <ScalarVariable name="der(T4.x)" valueReference="208" description="Time derivative of T4.x" causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Velocity" unit="m/s" derivative="155"/>
    </ScalarVariable>
    <!-- index 210 -->
    <ScalarVariable name="der(T5.x)" valueReference="209" description="Time derivative of T5.x" causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Velocity" unit="m/s" derivative="156"/>
    </ScalarVariable>
    <!-- index 211 -->
    <ScalarVariable name="der(T6.x)" valueReference="210" description="Time derivative of T6.x" causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Velocity" unit="m/s" derivative="157"/>
    </ScalarVariable>
    <!-- index 212 -->
    <ScalarVariable name="der(T7.x)" valueReference="211" description="Time derivative of T7.x" causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Velocity" unit="m/s" derivative="158"/>
    </ScalarVariable>
    <!-- index 213 -->
    <ScalarVariable name="der(T8.x)" valueReference="212" description="Time derivative of T8.x" causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Velocity" unit="m/s" derivative="159"/>
    </ScalarVariable>
    <!-- index 214 -->
    <ScalarVariable name="der(T9.x)" valueReference="213" description="Time derivative of T9.x" causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Velocity" unit="m/s" derivative="160"/>
    </ScalarVariable>
    <!-- index 215 -->
    <ScalarVariable name="der(T10.x)" valueReference="214" description="Time derivative of T10.x" causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Velocity" unit="m/s" derivative="161"/>
    </ScalarVariable>
    <!-- index 216 -->
    <ScalarVariable name="der(T11.x)" valueReference="215" description="Time derivative of T11.x" causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Velocity" unit="m/s" derivative="162"/>
    </ScalarVariable>
    <!-- index 217 -->
    <ScalarVariable name="der(T12.x)" valueReference="216" description="Time derivative of T12.x" causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Velocity" unit="m/s" derivative="163"/>
    </ScalarVariable>
    <!-- index 218 -->
    <ScalarVariable name="der(L1.x)" valueReference="217" description="Time derivative of L1.x" causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Velocity" unit="m/s" derivative="164"/>
    </ScalarVariable>
    <!-- index 219 -->
    <ScalarVariable name="der(L2.x)" valueReference="218" description="Time derivative of L2.x" causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Velocity" unit="m/s" derivative="165"/>
    </ScalarVariable>
    <!-- index 220 -->
    <ScalarVariable name="der(L3.x)" valueReference="219" description="Time derivative of L3.x" causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Velocity" unit="m/s" derivative="166"/>
    </ScalarVariable>
    <!-- index 221 -->
    <ScalarVariable name="der(L4.x)" valueReference="220" description="Time derivative of L4.x" causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Velocity" unit="m/s" derivative="167"/>
    </ScalarVariable>
    <!-- index 222 -->
    <ScalarVariable name="der(L5.x)" valueReference="221" description="Time derivative of L5.x" causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Velocity" unit="m/s" derivative="168"/>
    </ScalarVariable>
    <!-- index 223 -->
    <ScalarVariable name="der(Pelvis.x)" valueReference="222" description="Time derivative of Pelvis.x" causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Velocity" unit="m/s" derivative="169"/>
    </ScalarVariable>
    <!-- index 224 -->
    <ScalarVariable name="der(Head.v)" valueReference="223" description="Time derivative of Head.v" causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Acceleration" unit="m/s2" derivative="170"/>
    </ScalarVariable>
    <!-- index 225 -->
    <ScalarVariable name="der(C1.v)" valueReference="224" description="Time derivative of C1.v" causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Acceleration" unit="m/s2" derivative="171"/>
    </ScalarVariable>
    <!-- index 226 -->
    <ScalarVariable name="der(C2.v)" valueReference="225" description="Time derivative of C2.v" causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Acceleration" unit="m/s2" derivative="172"/>
    </ScalarVariable>
    <!-- index 227 -->
    <ScalarVariable name="der(C3.v)" valueReference="226" description="Time derivative of C3.v" causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Acceleration" unit="m/s2" derivative="173"/>
    </ScalarVariable>
    <!-- index 228 -->
    <ScalarVariable name="der(C4.v)" valueReference="227" description="Time derivative of C4.v" causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Acceleration" unit="m/s2" derivative="174"/>
    </ScalarVariable>
    <!-- index 229 -->
    <ScalarVariable name="der(C5.v)" valueReference="228" description="Time derivative of C5.v" causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Acceleration" unit="m/s2" derivative="175"/>
    </ScalarVariable>
    <!-- index 230 -->
    <ScalarVariable name="der(C6.v)" valueReference="229" description="Time derivative of C6.v" causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Acceleration" unit="m/s2" derivative="176"/>
    </ScalarVariable>
    <!-- index 231 -->
    <ScalarVariable name="der(C7.v)" valueReference="230" description="Time derivative of C7.v" causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Acceleration" unit="m/s2" derivative="177"/>
    </ScalarVariable>
    <!-- index 232 -->
    <ScalarVariable name="der(T1.v)" valueReference="231" description="Time derivative of T1.v" causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Acceleration" unit="m/s2" derivative="178"/>
    </ScalarVariable>
    <!-- index 233 -->
    <ScalarVariable name="der(T2.v)" valueReference="232" description="Time derivative of T2.v" causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Acceleration" unit="m/s2" derivative="179"/>
    </ScalarVariable>
    <!-- index 234 -->
    <ScalarVariable name="der(T3.v)" valueReference="233" description="Time derivative of T3.v" causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Acceleration" unit="m/s2" derivative="180"/>
    </ScalarVariable>
    <!-- index 235 -->
    <ScalarVariable name="der(T4.v)" valueReference="234" description="Time derivative of T4.v" causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Acceleration" unit="m/s2" derivative="181"/>
    </ScalarVariable>
    <!-- index 236 -->
    <ScalarVariable name="der(T5.v)" valueReference="235" description="Time derivative of T5.v" causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Acceleration" unit="m/s2" derivative="182"/>
    </ScalarVariable>
    <!-- index 237 -->
    <ScalarVariable name="der(T6.v)" valueReference="236" description="Time derivative of T6.v" causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Acceleration" unit="m/s2" derivative="183"/>
    </ScalarVariable>
    <!-- index 238 -->
    <ScalarVariable name="der(T7.v)" valueReference="237" description="Time derivative of T7.v" causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Acceleration" unit="m/s2" derivative="184"/>
    </ScalarVariable>
    <!-- index 239 -->
    <ScalarVariable name="der(T8.v)" valueReference="238" description="Time derivative of T8.v" causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Acceleration" unit="m/s2" derivative="185"/>
    </ScalarVariable>
    <!-- index 240 -->
    <ScalarVariable name="der(T9.v)" valueReference="239" description="Time derivative of T9.v" causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Acceleration" unit="m/s2" derivative="186"/>
    </ScalarVariable>
    <!-- index 241 -->
    <ScalarVariable name="der(T10.v)" valueReference="240" description="Time derivative of T10.v" causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Acceleration" unit="m/s2" derivative="187"/>
    </ScalarVariable>
    <!-- index 242 -->
    <ScalarVariable name="der(T11.v)" valueReference="241" description="Time derivative of T11.v" causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Acceleration" unit="m/s2" derivative="188"/>
    </ScalarVariable>
    <!-- index 243 -->
    <ScalarVariable name="der(T12.v)" valueReference="242" description="Time derivative of T12.v" causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Acceleration" unit="m/s2" derivative="189"/>
    </ScalarVariable>
    <!-- index 244 -->
    <ScalarVariable name="der(L1.v)" valueReference="243" description="Time derivative of L1.v" causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Acceleration" unit="m/s2" derivative="190"/>
    </ScalarVariable>
    <!-- index 245 -->
    <ScalarVariable name="der(L2.v)" valueReference="244" description="Time derivative of L2.v" causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Acceleration" unit="m/s2" derivative="191"/>
    </ScalarVariable>
    <!-- index 246 -->
    <ScalarVariable name="der(L3.v)" valueReference="245" description="Time derivative of L3.v" causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Acceleration" unit="m/s2" derivative="192"/>
    </ScalarVariable>
    <!-- index 247 -->
    <ScalarVariable name="der(L4.v)" valueReference="246" description="Time derivative of L4.v" causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Acceleration" unit="m/s2" derivative="193"/>
    </ScalarVariable>
    <!-- index 248 -->
    <ScalarVariable name="der(L5.v)" valueReference="247" description="Time derivative of L5.v" causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Acceleration" unit="m/s2" derivative="194"/>
    </ScalarVariable>
    <!-- index 249 -->
    <ScalarVariable name="der(Pelvis.v)" valueReference="248" description="Time derivative of Pelvis.v" causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Acceleration" unit="m/s2" derivative="195"/>
    </ScalarVariable>
    <!-- index 250 -->
    <ScalarVariable name="der(DRI.x)" valueReference="249" description="Time derivative of DRI.x" causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Velocity" unit="m/s" derivative="196"/>
    </ScalarVariable>
    <!-- index 251 -->
    <ScalarVariable name="der(DRI.v)" valueReference="250" description="Time derivative of DRI.v" causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Acceleration" unit="m/s2" derivative="197"/>
    </ScalarVariable>
    <!-- index 252 -->
    <ScalarVariable name="occupant.mass" valueReference="252" description="Whole-body mass of the occupant (kg); at initialization the reference subject (&lt;body&gt;.m, &lt;disc&gt;.k, alpha, beta: a person of 77.7 kg, the paper's subject as a 50th-percentile male) is scaled to it with lambda = (occupant.mass/77.7)^(1/3): masses by lambda^3, stiffnesses and beta by lambda, alpha by 1/lambda (Hybrid III scaling; 49.1 kg is the 5th-percentile female, 101.3 kg the 95th-percentile male). The start value leaves the reference values unchanged." causality="parameter" variability="fixed">
      <Real declaredType="Mass" unit="kg" min="40.0" max="150.0" start="77.7"/>
    </ScalarVariable>
    <!-- index 253 -->
    <ScalarVariable name="cushion.separation" valueReference="253" description="Cushion contact: the cushion only pushes, so the occupant leaves it when its force k*delta + c*delta_dot would pull, and lands again (used with cushion = true; Co-Simulation locates lift-off and landing inside the step, Model Exchange reports them as state events; the Newmark solver refuses it)" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 254 -->
    <ScalarVariable name="cushion.bottoming" valueReference="254" description="Cushion bottoming: past a compression of cushion.bottom_out the stiffness cushion.k_bottom is added (used with cushion = true; Co-Simulation locates bottoming inside the step, Model Exchange reports it as a state event; the Newmark solver refuses it)" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 255 -->
    <ScalarVariable name="cushion.bottom_out" valueReference="255" description="Cushion compression past which it bottoms out (m), used with cushion.bottoming" causality="parameter" variability="fixed">
      <Real declaredType="Compression" unit="m" min="0.001" max="0.2" start="0.03"/>
    </ScalarVariable>
    <!-- index 256 -->
    <ScalarVariable name="cushion.k_bottom" valueReference="256" description="Stiffness added to the cushion past cushion.bottom_out (N/m), used with cushion.bottoming" causality="parameter" variability="fixed">
      <Real declaredType="Stiffness" unit="N/m" min="1000.0" max="1000000000.0" start="1000000.0"/>
    </ScalarVariable>
    <!-- index 257 -->
    <ScalarVariable name="cushion.force" valueReference="257" description="Force of the seat cushion on the pelvis, positive pushing up (N): k*delta + c*rate [+ k_bottom*(delta - bottom_out) beyond bottom_out], 0 once the pelvis leaves the cushion with cushion.separation; 0 when cushion = false" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 258 -->
    <ScalarVariable name="Head_C1.risk" valueReference="258" description="Fracture risk of the level between Head and C1: the compressive disc force over the compressive strength of the weaker adjacent vertebral body (scaled with the occupant as an area), 0 in tension; 1 where the force reaches that strength" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 259 -->
    <ScalarVariable name="C1_C2.risk" valueReference="259" description="Fracture risk of the level between C1 and C2: the compressive disc force over the compressive strength of the weaker adjacent vertebral body (scaled with the occupant as an area), 0 in tension; 1 where the force reaches that strength" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 260 -->
    <ScalarVariable name="C2_C3.risk" valueReference="260" description="Fracture risk of the level between C2 and C3: the compressive disc force over the compressive strength of the weaker adjacent vertebral body (scaled with the occupant as an area), 0 in tension; 1 where the force reaches that strength" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 261 -->
    <ScalarVariable name="C3_C4.risk" valueReference="261" description="Fracture risk of the level between C3 and C4: the compressive disc force over the compressive strength of the weaker adjacent vertebral body (scaled with the occupant as an area), 0 in tension; 1 where the force reaches that strength" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 262 -->
    <ScalarVariable name="C4_C5.risk" valueReference="262" description="Fracture risk of the level between C4 and C5: the compressive disc force over the compressive strength of the weaker adjacent vertebral body (scaled with the occupant as an area), 0 in tension; 1 where the force reaches that strength" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 263 -->
    <ScalarVariable name="C5_C6.risk" valueReference="263" description="Fracture risk of the level between C5 and C6: the compressive disc force over the compressive strength of the weaker adjacent vertebral body (scaled with the occupant as an area), 0 in tension; 1 where the force reaches that strength" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 264 -->
    <ScalarVariable name="C6_C7.risk" valueReference="264" description="Fracture risk of the level between C6 and C7: the compressive disc force over the compressive strength of the weaker adjacent vertebral body (scaled with the occupant as an area), 0 in tension; 1 where the force reaches that strength" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 265 -->
    <ScalarVariable name="C7_T1.risk" valueReference="265" description="Fracture risk of the level between C7 and T1: the compressive disc force over the compressive strength of the weaker adjacent vertebral body (scaled with the occupant as an area), 0 in tension; 1 where the force reaches that strength" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 266 -->
    <ScalarVariable name="T1_T2.risk" valueReference="266" description="Fracture risk of the level between T1 and T2: the compressive disc force over the compressive strength of the weaker adjacent vertebral body (scaled with the occupant as an area), 0 in tension; 1 where the force reaches that strength" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 267 -->
    <ScalarVariable name="T2_T3.risk" valueReference="267" description="Fracture risk of the level between T2 and T3: the compressive disc force over the compressive strength of the weaker adjacent vertebral body (scaled with the occupant as an area), 0 in tension; 1 where the force reaches that strength" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 268 -->
    <ScalarVariable name="T3_T4.risk" valueReference="268" description="Fracture risk of the level between T3 and T4: the compressive disc force over the compressive strength of the weaker adjacent vertebral body (scaled with the occupant as an area), 0 in tension; 1 where the force reaches that strength" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 269 -->
    <ScalarVariable name="T4_T5.risk" valueReference="269" description="Fracture risk of the level between T4 and T5: the compressive disc force over the compressive strength of the weaker adjacent vertebral body (scaled with the occupant as an area), 0 in tension; 1 where the force reaches that strength" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 270 -->
    <ScalarVariable name="T5_T6.risk" valueReference="270" description="Fracture risk of the level between T5 and T6: the compressive disc force over the compressive strength of the weaker adjacent vertebral body (scaled with the occupant as an area), 0 in tension; 1 where the force reaches that strength" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 271 -->
    <ScalarVariable name="T6_T7.risk" valueReference="271" description="Fracture risk of the level between T6 and T7: the compressive disc force over the compressive strength of the weaker adjacent vertebral body (scaled with the occupant as an area), 0 in tension; 1 where the force reaches that strength" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 272 -->
    <ScalarVariable name="T7_T8.risk" valueReference="272" description="Fracture risk of the level between T7 and T8: the compressive disc force over the compressive strength of the weaker adjacent vertebral body (scaled with the occupant as an area), 0 in tension; 1 where the force reaches that strength" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 273 -->
    <ScalarVariable name="T8_T9.risk" valueReference="273" description="Fracture risk of the level between T8 and T9: the compressive disc force over the compressive strength of the weaker adjacent vertebral body (scaled with the occupant as an area), 0 in tension; 1 where the force reaches that strength" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 274 -->
    <ScalarVariable name="T9_T10.risk" valueReference="274" description="Fracture risk of the level between T9 and T10: the compressive disc force over the compressive strength of the weaker adjacent vertebral body (scaled with the occupant as an area), 0 in tension; 1 where the force reaches that strength" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 275 -->
    <ScalarVariable name="T10_T11.risk" valueReference="275" description="Fracture risk of the level between T10 and T11: the compressive disc force over the compressive strength of the weaker adjacent vertebral body (scaled with the occupant as an area), 0 in tension; 1 where the force reaches that strength" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 276 -->
    <ScalarVariable name="T11_T12.risk" valueReference="276" description="Fracture risk of the level between T11 and T12: the compressive disc force over the compressive strength of the weaker adjacent vertebral body (scaled with the occupant as an area), 0 in tension; 1 where the force reaches that strength" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 277 -->
    <ScalarVariable name="T12_L1.risk" valueReference="277" description="Fracture risk of the level between T12 and L1: the compressive disc force over the compressive strength of the weaker adjacent vertebral body (scaled with the occupant as an area), 0 in tension; 1 where the force reaches that strength" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 278 -->
    <ScalarVariable name="L1_L2.risk" valueReference="278" description="Fracture risk of the level between L1 and L2: the compressive disc force over the compressive strength of the weaker adjacent vertebral body (scaled with the occupant as an area), 0 in tension; 1 where the force reaches that strength" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 279 -->
    <ScalarVariable name="L2_L3.risk" valueReference="279" description="Fracture risk of the level between L2 and L3: the compressive disc force over the compressive strength of the weaker adjacent vertebral body (scaled with the occupant as an area), 0 in tension; 1 where the force reaches that strength" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 280 -->
    <ScalarVariable name="L3_L4.risk" valueReference="280" description="Fracture risk of the level between L3 and L4: the compressive disc force over the compressive strength of the weaker adjacent vertebral body (scaled with the occupant as an area), 0 in tension; 1 where the force reaches that strength" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 281 -->
    <ScalarVariable name="L4_L5.risk" valueReference="281" description="Fracture risk of the level between L4 and L5: the compressive disc force over the compressive strength of the weaker adjacent vertebral body (scaled with the occupant as an area), 0 in tension; 1 where the force reaches that strength" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 282 -->
    <ScalarVariable name="L5_S1.risk" valueReference="282" description="Fracture risk of the level between L5 and S1 (pelvis): the compressive disc force over the compressive strength of the weaker adjacent vertebral body (scaled with the occupant as an area), 0 in tension; 1 where the force reaches that strength" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 283 -->
    <ScalarVariable name="risk_max" valueReference="283" description="Running maximum of the levels' fracture risks over the levels and time. Co-Simulation: located inside every step, as DRI_max. Model Exchange: over the accepted integrator steps' end points" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 284 -->
    <ScalarVariable name="risk_level" valueReference="284" description="Index (0 = Head_C1 ... 24 = L5_S1) of the level that set risk_max, as a floating-point whole number; -1 while no level has been in compression" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 285 -->
    <ScalarVariable name="DRI_injury_probability" valueReference="285" description="Probability of spinal injury at DRI_max, the log-normal risk curve through 5 % at DRI = 18 that the studies use" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 286 -->
    <ScalarVariable name="cushion.indicator_contact" valueReference="286" description="Event indicator of the cushion with cushion.separation: its compression (m), zero where the pelvis lands or leaves it; 1 when separation is off" causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Compression" unit="m"/>
    </ScalarVariable>
    <!-- index 287 -->
    <ScalarVariable name="cushion.indicator_force" valueReference="287" description="Event indicator of the cushion with cushion.separation: its force before the clamp at zero, k*delta + c*rate [+ k_bottom*max(0, delta - bottom_out)] (N), zero where it stops pushing; 1 when separation is off" causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 288 -->
    <ScalarVariable name="cushion.indicator_bottom_out" valueReference="288" description="Event indicator of the cushion with cushion.bottoming: compression minus cushion.bottom_out (m), zero where it bottoms out; 1 when bottoming is off" causality="local" variability="continuous" initial="calculated">
      <Real declaredType="Compression" unit="m"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="2" dependencies="144 145"/>
      <Unknown index="3" dependencies="145 146"/>
      <Unknown index="4" dependencies="146 147"/>
      <Unknown index="5" dependencies="147 148"/>
      <Unknown index="6" dependencies="148 149"/>
      <Unknown index="7" dependencies="149 150"/>
      <Unknown index="8" dependencies="150 151"/>
      <Unknown index="9" dependencies="151 152"/>
      <Unknown index="10" dependencies="152 153"/>
      <Unknown index="11" dependencies="153 154"/>
      <Unknown index="12" dependencies="154 155"/>
      <Unknown index="13" dependencies="155 156"/>
      <Unknown index="14" dependencies="156 157"/>
      <Unknown index="15" dependencies="157 158"/>
      <Unknown index="16" dependencies="158 159"/>
      <Unknown index="17" dependencies="159 160"/>
      <Unknown index="18" dependencies="160 161"/>
      <Unknown index="19" dependencies="161 162"/>
      <Unknown index="20" dependencies="162 163"/>
      <Unknown index="21" dependencies="163 164"/>
      <Unknown index="22" dependencies="164 165"/>
      <Unknown index="23" dependencies="165 166"/>
      <Unknown index="24" dependencies="166 167"/>
      <Unknown index="25" dependencies="167 168"/>
      <Unknown index="26" dependencies="168 169"/>
      <Unknown index="27" dependencies="144 145 170 171"/>
      <Unknown index="28" dependencies="145 146 171 172"/>
      <Unknown index="29" dependencies="146 147 172 173"/>
      <Unknown index="30" dependencies="147 148 173 174"/>
      <Unknown index="31" dependencies="148 149 174 175"/>
      <Unknown index="32" dependencies="149 150 175 176"/>
      <Unknown index="33" dependencies="150 151 176 177"/>
      <Unknown index="34" dependencies="151 152 177 178"/>
      <Unknown index="35" dependencies="152 153 178 179"/>
      <Unknown index="36" dependencies="153 154 179 180"/>
      <Unknown index="37" dependencies="154 155 180 181"/>
      <Unknown index="38" dependencies="155 156 181 182"/>
      <Unknown index="39" dependencies="156 157 182 183"/>
      <Unknown index="40" dependencies="157 158 183 184"/>
      <Unknown index="41" dependencies="158 159 184 185"/>
      <Unknown index="42" dependencies="159 160 185 186"/>
      <Unknown index="43" dependencies="160 161 186 187"/>
      <Unknown index="44" dependencies="161 162 187 188"/>
      <Unknown index="45" dependencies="162 163 188 189"/>
      <Unknown index="46" dependencies="163 164 189 190"/>
      <Unknown index="47" dependencies="164 165 190 191"/>
      <Unknown index="48" dependencies="165 166 191 192"/>
      <Unknown index="49" dependencies="166 167 192 193"/>
      <Unknown index="50" dependencies="167 168 193 194"/>
      <Unknown index="51" dependencies="168 169 194 195"/>
      <Unknown index="52" dependencies="144 145 170 171"/>
      <Unknown index="53" dependencies="144 145 146 170 171 172"/>
      <Unknown index="54" dependencies="145 146 147 171 172 173"/>
      <Unknown index="55" dependencies="146 147 148 172 173 174"/>
      <Unknown index="56" dependencies="147 148 149 173 174 175"/>
      <Unknown index="57" dependencies="148 149 150 174 175 176"/>
      <Unknown index="58" dependencies="149 150 151 175 176 177"/>
      <Unknown index="59" dependencies="150 151 152 176 177 178"/>
      <Unknown index="60" dependencies="151 152 153 177 178 179"/>
      <Unknown index="61" dependencies="152 153 154 178 179 180"/>
      <Unknown index="62" dependencies="153 154 155 179 180 181"/>
      <Unknown index="63" dependencies="154 155 156 180 181 182"/>
      <Unknown index="64" dependencies="155 156 157 181 182 183"/>
      <Unknown index="65" dependencies="156 157 158 182 183 184"/>
      <Unknown index="66" dependencies="157 158 159 183 184 185"/>
      <Unknown index="67" dependencies="158 159 160 184 185 186"/>
      <Unknown index="68" dependencies="159 160 161 185 186 187"/>
      <Unknown index="69" dependencies="160 161 162 186 187 188"/>
      <Unknown index="70" dependencies="161 162 163 187 188 189"/>
      <Unknown index="71" dependencies="162 163 164 188 189 190"/>
      <Unknown index="72" dependencies="163 164 165 189 190 191"/>
      <Unknown index="73" dependencies="164 165 166 190 191 192"/>
      <Unknown index="74" dependencies="165 166 167 191 192 193"/>
      <Unknown index="75" dependencies="166 167 168 192 193 194"/>
      <Unknown index="76" dependencies="167 168 169 193 194 195"/>
      <Unknown index="77" dependencies="1 168 169 194 195"/>
      <Unknown index="78" dependencies="1 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195"/>
      <Unknown index="79" dependencies="144 145 170 171"/>
      <Unknown index="80" dependencies="196"/>
      <Unknown index="81" dependencies="196"/>
      <Unknown index="82" dependencies="169"/>
      <Unknown index="257" dependencies="169 195"/>
      <Unknown index="258" dependencies="144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195"/>
      <Unknown index="259" dependencies="144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195"/>
      <Unknown index="260" dependencies="144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195"/>
      <Unknown index="261" dependencies="144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195"/>
      <Unknown index="262" dependencies="144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195"/>
      <Unknown index="263" dependencies="144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195"/>
      <Unknown index="264" dependencies="144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195"/>
      <Unknown index="265" dependencies="144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195"/>
      <Unknown index="266" dependencies="144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195"/>
      <Unknown index="267" dependencies="144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195"/>
      <Unknown index="268" dependencies="144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195"/>
      <Unknown index="269" dependencies="144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195"/>
      <Unknown index="270" dependencies="144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195"/>
      <Unknown index="271" dependencies="144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195"/>
      <Unknown index="272" dependencies="144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195"/>
      <Unknown index="273" dependencies="144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195"/>
      <Unknown index="274" dependencies="144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195"/>
      <Unknown index="275" dependencies="144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195"/>
      <Unknown index="276" dependencies="144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195"/>
      <Unknown index="277" dependencies="144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195"/>
      <Unknown index="278" dependencies="144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195"/>
      <Unknown index="279" dependencies="144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195"/>
      <Unknown index="280" dependencies="144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195"/>
      <Unknown index="281" dependencies="144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195"/>
      <Unknown index="282" dependencies="144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195"/>
      <Unknown index="283" dependencies="144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195"/>
      <Unknown index="284" dependencies="144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195"/>
      <Unknown index="285" dependencies="196"/>
    </Outputs>
    <Derivatives>
      <Unknown index="198" dependencies="170"/>
      <Unknown index="199" dependencies="171"/>
      <Unknown index="200" dependencies="172"/>
      <Unknown index="201" dependencies="173"/>
      <Unknown index="202" dependencies="174"/>
      <Unknown index="203" dependencies="175"/>
      <Unknown index="204" dependencies="176"/>
      <Unknown index="205" dependencies="177"/>
      <Unknown index="206" dependencies="178"/>
      <Unknown index="207" dependencies="179"/>
      <Unknown index="208" dependencies="180"/>
      <Unknown index="209" dependencies="181"/>
      <Unknown index="210" dependencies="182"/>
      <Unknown index="211" dependencies="183"/>
      <Unknown index="212" dependencies="184"/>
      <Unknown index="213" dependencies="185"/>
      <Unknown index="214" dependencies="186"/>
      <Unknown index="215" dependencies="187"/>
      <Unknown index="216" dependencies="188"/>
      <Unknown index="217" dependencies="189"/>
      <Unknown index="218" dependencies="190"/>
      <Unknown index="219" dependencies="191"/>
      <Unknown index="220" dependencies="192"/>
      <Unknown index="221" dependencies="193"/>
      <Unknown index="222" dependencies="194"/>
      <Unknown index="223" dependencies="195"/>
      <Unknown index="224" dependencies="1 144 145 170 171"/>
      <Unknown index="225" dependencies="1 144 145 146 170 171 172"/>
      <Unknown index="226" dependencies="1 145 146 147 171 172 173"/>
      <Unknown index="227" dependencies="1 146 147 148 172 173 174"/>
      <Unknown index="228" dependencies="1 147 148 149 173 174 175"/>
      <Unknown index="229" dependencies="1 148 149 150 174 175 176"/>
      <Unknown index="230" dependencies="1 149 150 151 175 176 177"/>
      <Unknown index="231" dependencies="1 150 151 152 176 177 178"/>
      <Unknown index="232" dependencies="1 151 152 153 177 178 179"/>
      <Unknown index="233" dependencies="1 152 153 154 178 179 180"/>
      <Unknown index="234" dependencies="1 153 154 155 179 180 181"/>
      <Unknown index="235" dependencies="1 154 155 156 180 181 182"/>
      <Unknown index="236" dependencies="1 155 156 157 181 182 183"/>
      <Unknown index="237" dependencies="1 156 157 158 182 183 184"/>
      <Unknown index="238" dependencies="1 157 158 159 183 184 185"/>
      <Unknown index="239" dependencies="1 158 159 160 184 185 186"/>
      <Unknown index="240" dependencies="1 159 160 161 185 186 187"/>
      <Unknown index="241" dependencies="1 160 161 162 186 187 188"/>
      <Unknown index="242" dependencies="1 161 162 163 187 188 189"/>
      <Unknown index="243" dependencies="1 162 163 164 188 189 190"/>
      <Unknown index="244" dependencies="1 163 164 165 189 190 191"/>
      <Unknown index="245" dependencies="1 164 165 166 190 191 192"/>
      <Unknown index="246" dependencies="1 165 166 167 191 192 193"/>
      <Unknown index="247" dependencies="1 166 167 168 192 193 194"/>
      <Unknown index="248" dependencies="1 167 168 169 193 194 195"/>
      <Unknown index="249" dependencies="1 168 169 194 195"/>
      <Unknown index="250" dependencies="197"/>
      <Unknown index="251" dependencies="1 196 197"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="2" dependencies="83 108 143 252"/>
      <Unknown index="3" dependencies="84 108 109 143 252"/>
      <Unknown index="4" dependencies="85 108 109 110 143 252"/>
      <Unknown index="5" dependencies="86 108 109 110 111 143 252"/>
      <Unknown index="6" dependencies="87 108 109 110 111 112 143 252"/>
      <Unknown index="7" dependencies="88 108 109 110 111 112 113 143 252"/>
      <Unknown index="8" dependencies="89 108 109 110 111 112 113 114 143 252"/>
      <Unknown index="9" dependencies="90 108 109 110 111 112 113 114 115 143 252"/>
      <Unknown index="10" dependencies="91 108 109 110 111 112 113 114 115 116 143 252"/>
      <Unknown index="11" dependencies="92 108 109 110 111 112 113 114 115 116 117 143 252"/>
      <Unknown index="12" dependencies="93 108 109 110 111 112 113 114 115 116 117 118 143 252"/>
      <Unknown index="13" dependencies="94 108 109 110 111 112 113 114 115 116 117 118 119 143 252"/>
      <Unknown index="14" dependencies="95 108 109 110 111 112 113 114 115 116 117 118 119 120 143 252"/>
      <Unknown index="15" dependencies="96 108 109 110 111 112 113 114 115 116 117 118 119 120 121 143 252"/>
      <Unknown index="16" dependencies="97 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 143 252"/>
      <Unknown index="17" dependencies="98 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 143 252"/>
      <Unknown index="18" dependencies="99 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 143 252"/>
      <Unknown index="19" dependencies="100 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 143 252"/>
      <Unknown index="20" dependencies="101 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 143 252"/>
      <Unknown index="21" dependencies="102 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 143 252"/>
      <Unknown index="22" dependencies="103 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 143 252"/>
      <Unknown index="23" dependencies="104 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 143 252"/>
      <Unknown index="24" dependencies="105 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 143 252"/>
      <Unknown index="25" dependencies="106 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 143 252"/>
      <Unknown index="26" dependencies="107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 143 252"/>
      <Unknown index="27" dependencies="108 143 252"/>
      <Unknown index="28" dependencies="108 109 143 252"/>
      <Unknown index="29" dependencies="108 109 110 143 252"/>
      <Unknown index="30" dependencies="108 109 110 111 143 252"/>
      <Unknown index="31" dependencies="108 109 110 111 112 143 252"/>
      <Unknown index="32" dependencies="108 109 110 111 112 113 143 252"/>
      <Unknown index="33" dependencies="108 109 110 111 112 113 114 143 252"/>
      <Unknown index="34" dependencies="108 109 110 111 112 113 114 115 143 252"/>
      <Unknown index="35" dependencies="108 109 110 111 112 113 114 115 116 143 252"/>
      <Unknown index="36" dependencies="108 109 110 111 112 113 114 115 116 117 143 252"/>
      <Unknown index="37" dependencies="108 109 110 111 112 113 114 115 116 117 118 143 252"/>
      <Unknown index="38" dependencies="108 109 110 111 112 113 114 115 116 117 118 119 143 252"/>
      <Unknown index="39" dependencies="108 109 110 111 112 113 114 115 116 117 118 119 120 143 252"/>
      <Unknown index="40" dependencies="108 109 110 111 112 113 114 115 116 117 118 119 120 121 143 252"/>
      <Unknown index="41" dependencies="108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 143 252"/>
      <Unknown index="42" dependencies="108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 143 252"/>
      <Unknown index="43" dependencies="108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 143 252"/>
      <Unknown index="44" dependencies="108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 143 252"/>
      <Unknown index="45" dependencies="108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 143 252"/>
      <Unknown index="46" dependencies="108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 143 252"/>
      <Unknown index="47" dependencies="108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 143 252"/>
      <Unknown index="48" dependencies="108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 143 252"/>
      <Unknown index="49" dependencies="108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 143 252"/>
      <Unknown index="50" dependencies="108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 143 252"/>
      <Unknown index="51" dependencies="108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 143 252"/>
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
      <Unknown index="77" dependencies="1 133 140 252"/>
      <Unknown index="78" dependencies="1 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 140 143 252"/>
      <Unknown index="79" dependencies=""/>
      <Unknown index="80" dependencies=""/>
      <Unknown index="81" dependencies=""/>
      <Unknown index="82" dependencies="108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 140 141 143 252"/>
      <Unknown index="144" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 140 141 143 252"/>
      <Unknown index="145" dependencies="84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 140 141 143 252"/>
      <Unknown index="146" dependencies="85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 140 141 143 252"/>
      <Unknown index="147" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 140 141 143 252"/>
      <Unknown index="148" dependencies="87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 140 141 143 252"/>
      <Unknown index="149" dependencies="88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 140 141 143 252"/>
      <Unknown index="150" dependencies="89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 140 141 143 252"/>
      <Unknown index="151" dependencies="90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 140 141 143 252"/>
      <Unknown index="152" dependencies="91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 140 141 143 252"/>
      <Unknown index="153" dependencies="92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 140 141 143 252"/>
      <Unknown index="154" dependencies="93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 140 141 143 252"/>
      <Unknown index="155" dependencies="94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 140 141 143 252"/>
      <Unknown index="156" dependencies="95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 140 141 143 252"/>
      <Unknown index="157" dependencies="96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 140 141 143 252"/>
      <Unknown index="158" dependencies="97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 140 141 143 252"/>
      <Unknown index="159" dependencies="98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 140 141 143 252"/>
      <Unknown index="160" dependencies="99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 140 141 143 252"/>
      <Unknown index="161" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 140 141 143 252"/>
      <Unknown index="162" dependencies="101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 140 141 143 252"/>
      <Unknown index="163" dependencies="102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 140 141 143 252"/>
      <Unknown index="164" dependencies="103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 140 141 143 252"/>
      <Unknown index="165" dependencies="104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 140 141 143 252"/>
      <Unknown index="166" dependencies="105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 140 141 143 252"/>
      <Unknown index="167" dependencies="106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 140 141 143 252"/>
      <Unknown index="168" dependencies="107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 140 141 143 252"/>
      <Unknown index="169" dependencies="108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 140 141 143 252"/>
      <Unknown index="170" dependencies=""/>
      <Unknown index="171" dependencies=""/>
      <Unknown index="172" dependencies=""/>
      <Unknown index="173" dependencies=""/>
      <Unknown index="174" dependencies=""/>
      <Unknown index="175" dependencies=""/>
      <Unknown index="176" dependencies=""/>
      <Unknown index="177" dependencies=""/>
      <Unknown index="178" dependencies=""/>
      <Unknown index="179" dependencies=""/>
      <Unknown index="180" dependencies=""/>
      <Unknown index="181" dependencies=""/>
      <Unknown index="182" dependencies=""/>
      <Unknown index="183" dependencies=""/>
      <Unknown index="184" dependencies=""/>
      <Unknown index="185" dependencies=""/>
      <Unknown index="186" dependencies=""/>
      <Unknown index="187" dependencies=""/>
      <Unknown index="188" dependencies=""/>
      <Unknown index="189" dependencies=""/>
      <Unknown index="190" dependencies=""/>
      <Unknown index="191" dependencies=""/>
      <Unknown index="192" dependencies=""/>
      <Unknown index="193" dependencies=""/>
      <Unknown index="194" dependencies=""/>
      <Unknown index="195" dependencies=""/>
      <Unknown index="196" dependencies=""/>
      <Unknown index="197" dependencies=""/>
      <Unknown index="198" dependencies=""/>
      <Unknown index="199" dependencies=""/>
      <Unknown index="200" dependencies=""/>
      <Unknown index="201" dependencies=""/>
      <Unknown index="202" dependencies=""/>
      <Unknown index="203" dependencies=""/>
      <Unknown index="204" dependencies=""/>
      <Unknown index="205" dependencies=""/>
      <Unknown index="206" dependencies=""/>
      <Unknown index="207" dependencies=""/>
      <Unknown index="208" dependencies=""/>
      <Unknown index="209" dependencies=""/>
      <Unknown index="210" dependencies=""/>
      <Unknown index="211" dependencies=""/>
      <Unknown index="212" dependencies=""/>
      <Unknown index="213" dependencies=""/>
      <Unknown index="214" dependencies=""/>
      <Unknown index="215" dependencies=""/>
      <Unknown index="216" dependencies=""/>
      <Unknown index="217" dependencies=""/>
      <Unknown index="218" dependencies=""/>
      <Unknown index="219" dependencies=""/>
      <Unknown index="220" dependencies=""/>
      <Unknown index="221" dependencies=""/>
      <Unknown index="222" dependencies=""/>
      <Unknown index="223" dependencies=""/>
      <Unknown index="224" dependencies="1"/>
      <Unknown index="225" dependencies="1"/>
      <Unknown index="226" dependencies="1"/>
      <Unknown index="227" dependencies="1"/>
      <Unknown index="228" dependencies="1"/>
      <Unknown index="229" dependencies="1"/>
      <Unknown index="230" dependencies="1"/>
      <Unknown index="231" dependencies="1"/>
      <Unknown index="232" dependencies="1"/>
      <Unknown index="233" dependencies="1"/>
      <Unknown index="234" dependencies="1"/>
      <Unknown index="235" dependencies="1"/>
      <Unknown index="236" dependencies="1"/>
      <Unknown index="237" dependencies="1"/>
      <Unknown index="238" dependencies="1"/>
      <Unknown index="239" dependencies="1"/>
      <Unknown index="240" dependencies="1"/>
      <Unknown index="241" dependencies="1"/>
      <Unknown index="242" dependencies="1"/>
      <Unknown index="243" dependencies="1"/>
      <Unknown index="244" dependencies="1"/>
      <Unknown index="245" dependencies="1"/>
      <Unknown index="246" dependencies="1"/>
      <Unknown index="247" dependencies="1"/>
      <Unknown index="248" dependencies="1"/>
      <Unknown index="249" dependencies="1 140"/>
      <Unknown index="250" dependencies=""/>
      <Unknown index="251" dependencies="1"/>
      <Unknown index="257" dependencies="108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 140 143 252"/>
      <Unknown index="258" dependencies="108 143 252"/>
      <Unknown index="259" dependencies="108 109 143 252"/>
      <Unknown index="260" dependencies="108 109 110 143 252"/>
      <Unknown index="261" dependencies="108 109 110 111 143 252"/>
      <Unknown index="262" dependencies="108 109 110 111 112 143 252"/>
      <Unknown index="263" dependencies="108 109 110 111 112 113 143 252"/>
      <Unknown index="264" dependencies="108 109 110 111 112 113 114 143 252"/>
      <Unknown index="265" dependencies="108 109 110 111 112 113 114 115 143 252"/>
      <Unknown index="266" dependencies="108 109 110 111 112 113 114 115 116 143 252"/>
      <Unknown index="267" dependencies="108 109 110 111 112 113 114 115 116 117 143 252"/>
      <Unknown index="268" dependencies="108 109 110 111 112 113 114 115 116 117 118 143 252"/>
      <Unknown index="269" dependencies="108 109 110 111 112 113 114 115 116 117 118 119 143 252"/>
      <Unknown index="270" dependencies="108 109 110 111 112 113 114 115 116 117 118 119 120 143 252"/>
      <Unknown index="271" dependencies="108 109 110 111 112 113 114 115 116 117 118 119 120 121 143 252"/>
      <Unknown index="272" dependencies="108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 143 252"/>
      <Unknown index="273" dependencies="108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 143 252"/>
      <Unknown index="274" dependencies="108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 143 252"/>
      <Unknown index="275" dependencies="108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 143 252"/>
      <Unknown index="276" dependencies="108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 143 252"/>
      <Unknown index="277" dependencies="108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 143 252"/>
      <Unknown index="278" dependencies="108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 143 252"/>
      <Unknown index="279" dependencies="108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 143 252"/>
      <Unknown index="280" dependencies="108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 143 252"/>
      <Unknown index="281" dependencies="108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 143 252"/>
      <Unknown index="282" dependencies="108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 143 252"/>
      <Unknown index="283" dependencies="108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 143 252"/>
      <Unknown index="284" dependencies="143"/>
      <Unknown index="285" dependencies=""/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
