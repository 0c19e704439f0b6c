<?xml version="1.0" encoding="UTF-8"?>
<!-- Written by the packaging step from src/interface/description.rs, with the
     dependencies that src/interface/structure.rs computes from the model. Do not edit:
     rewrite it with the packaging argument model-description (a comment cannot hold the command
     line's double hyphen). The instantiationToken is the FNV-1a-128 hash of the FMI 2.0 text from the
     ModelVariables start tag to the ModelStructure end tag. -->
<fmiModelDescription
  fmiVersion="3.0"
  modelName="SpineEjection"
  instantiationToken="{9a4d72a9-6b95-6b26-a31b-0fc5d5d7f242}"
  description="Lumped-mass model of the human spine under aircraft seat ejection (Unnikrishnan and Shankar): head, 24 vertebrae and pelvis joined by 25 axial spring-damper discs, driven by the seat acceleration"
  version="0.1.0"
  license="MIT OR Apache-2.0"
  generationTool="spine-ejection packaging (src/interface/description.rs)"
  variableNamingConvention="structured">
  <ModelExchange
    modelIdentifier="SpineEjection"
    canGetAndSetFMUState="true"
    canSerializeFMUState="true"
    providesDirectionalDerivatives="true"
    providesAdjointDerivatives="true"
    needsCompletedIntegratorStep="true"
    providesEvaluateDiscreteStates="false"/>
  <CoSimulation
    modelIdentifier="SpineEjection"
    needsExecutionTool="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canGetAndSetFMUState="true"
    canSerializeFMUState="true"
    providesDirectionalDerivatives="true"
    providesAdjointDerivatives="true"
    canHandleVariableCommunicationStepSize="true"
    maxOutputDerivativeOrder="1"
    providesIntermediateUpdate="false"
    canReturnEarlyAfterIntermediateUpdate="false"
    hasEventMode="false"
    providesEvaluateDiscreteStates="false"/>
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
    <Float64Type name="Acceleration" quantity="Acceleration" unit="m/s2" displayUnit="g"/>
    <Float64Type name="Compression" quantity="Length" unit="m" displayUnit="mm"/>
    <Float64Type name="Damping" quantity="TranslationalDampingConstant" unit="N.s/m" displayUnit="kN.s/m"/>
    <Float64Type name="Displacement" quantity="Length" unit="m" displayUnit="mm" nominal="0.01"/>
    <Float64Type name="Force" quantity="Force" unit="N" displayUnit="kN"/>
    <Float64Type name="Mass" quantity="Mass" unit="kg"/>
    <Float64Type name="MassDampingCoefficient" quantity="DampingCoefficient" unit="1/s"/>
    <Float64Type name="Stiffness" quantity="TranslationalSpringConstant" unit="N/m" displayUnit="MN/m"/>
    <Float64Type name="StiffnessDampingCoefficient" quantity="Time" unit="s" displayUnit="ms"/>
    <Float64Type name="Time" quantity="Time" unit="s" displayUnit="ms"/>
    <Float64Type name="Velocity" quantity="Velocity" unit="m/s" nominal="0.1"/>
    <EnumerationType name="Solver">
      <Item name="exact" value="1" description="Matrix exponential of the augmented system, exact for a piecewise-linear input"/>
      <Item name="newmark" value="2" description="Newmark-beta (the paper's method), sub-stepped to newmark.step"/>
    </EnumerationType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Mode changes of the instance: instantiation, initialization, reset, termination"/>
    <Category name="logStatusWarning" description="Calls that returned Warning"/>
    <Category name="logStatusError" description="Calls that returned Error, with the reason (always logged)"/>
    <Category name="logAll" description="Everything above"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="0.5" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="251" description="Simulation time" causality="independent" variability="continuous"/>
    <Float64 name="seat_acceleration" valueReference="0" description="Vertical acceleration of the seat, positive up (+Gz, eyeballs down), m/s2; the occupant is strapped to it. With gravity &gt; 0 it is the acceleration on top of the 1 g static state." causality="input" variability="continuous" declaredType="Acceleration" min="-4903.325" max="4903.325" start="0.0"/>
    <Float64 name="Head_C1.compression" valueReference="1" description="Compression of the disc between Head and C1, positive when the disc shortens (m)" causality="output" variability="continuous" initial="calculated" declaredType="Compression"/>
    <Float64 name="C1_C2.compression" valueReference="2" description="Compression of the disc between C1 and C2, positive when the disc shortens (m)" causality="output" variability="continuous" initial="calculated" declaredType="Compression"/>
    <Float64 name="C2_C3.compression" valueReference="3" description="Compression of the disc between C2 and C3, positive when the disc shortens (m)" causality="output" variability="continuous" initial="calculated" declaredType="Compression"/>
    <Float64 name="C3_C4.compression" valueReference="4" description="Compression of the disc between C3 and C4, positive when the disc shortens (m)" causality="output" variability="continuous" initial="calculated" declaredType="Compression"/>
    <Float64 name="C4_C5.compression" valueReference="5" description="Compression of the disc between C4 and C5, positive when the disc shortens (m)" causality="output" variability="continuous" initial="calculated" declaredType="Compression"/>
    <Float64 name="C5_C6.compression" valueReference="6" description="Compression of the disc between C5 and C6, positive when the disc shortens (m)" causality="output" variability="continuous" initial="calculated" declaredType="Compression"/>
    <Float64 name="C6_C7.compression" valueReference="7" description="Compression of the disc between C6 and C7, positive when the disc shortens (m)" causality="output" variability="continuous" initial="calculated" declaredType="Compression"/>
    <Float64 name="C7_T1.compression" valueReference="8" description="Compression of the disc between C7 and T1, positive when the disc shortens (m)" causality="output" variability="continuous" initial="calculated" declaredType="Compression"/>
    <Float64 name="T1_T2.compression" valueReference="9" description="Compression of the disc between T1 and T2, positive when the disc shortens (m)" causality="output" variability="continuous" initial="calculated" declaredType="Compression"/>
    <Float64 name="T2_T3.compression" valueReference="10" description="Compression of the disc between T2 and T3, positive when the disc shortens (m)" causality="output" variability="continuous" initial="calculated" declaredType="Compression"/>
    <Float64 name="T3_T4.compression" valueReference="11" description="Compression of the disc between T3 and T4, positive when the disc shortens (m)" causality="output" variability="continuous" initial="calculated" declaredType="Compression"/>
    <Float64 name="T4_T5.compression" valueReference="12" description="Compression of the disc between T4 and T5, positive when the disc shortens (m)" causality="output" variability="continuous" initial="calculated" declaredType="Compression"/>
    <Float64 name="T5_T6.compression" valueReference="13" description="Compression of the disc between T5 and T6, positive when the disc shortens (m)" causality="output" variability="continuous" initial="calculated" declaredType="Compression"/>
    <Float64 name="T6_T7.compression" valueReference="14" description="Compression of the disc between T6 and T7, positive when the disc shortens (m)" causality="output" variability="continuous" initial="calculated" declaredType="Compression"/>
    <Float64 name="T7_T8.compression" valueReference="15" description="Compression of the disc between T7 and T8, positive when the disc shortens (m)" causality="output" variability="continuous" initial="calculated" declaredType="Compression"/>
    <Float64 name="T8_T9.compression" valueReference="16" description="Compression of the disc between T8 and T9, positive when the disc shortens (m)" causality="output" variability="continuous" initial="calculated" declaredType="Compression"/>
    <Float64 name="T9_T10.compression" valueReference="17" description="Compression of the disc between T9 and T10, positive when the disc shortens (m)" causality="output" variability="continuous" initial="calculated" declaredType="Compression"/>
    <Float64 name="T10_T11.compression" valueReference="18" description="Compression of the disc between T10 and T11, positive when the disc shortens (m)" causality="output" variability="continuous" initial="calculated" declaredType="Compression"/>
    <Float64 name="T11_T12.compression" valueReference="19" description="Compression of the disc between T11 and T12, positive when the disc shortens (m)" causality="output" variability="continuous" initial="calculated" declaredType="Compression"/>
    <Float64 name="T12_L1.compression" valueReference="20" description="Compression of the disc between T12 and L1, positive when the disc shortens (m)" causality="output" variability="continuous" initial="calculated" declaredType="Compression"/>
    <Float64 name="L1_L2.compression" valueReference="21" description="Compression of the disc between L1 and L2, positive when the disc shortens (m)" causality="output" variability="continuous" initial="calculated" declaredType="Compression"/>
    <Float64 name="L2_L3.compression" valueReference="22" description="Compression of the disc between L2 and L3, positive when the disc shortens (m)" causality="output" variability="continuous" initial="calculated" declaredType="Compression"/>
    <Float64 name="L3_L4.compression" valueReference="23" description="Compression of the disc between L3 and L4, positive when the disc shortens (m)" causality="output" variability="continuous" initial="calculated" declaredType="Compression"/>
    <Float64 name="L4_L5.compression" valueReference="24" description="Compression of the disc between L4 and L5, positive when the disc shortens (m)" causality="output" variability="continuous" initial="calculated" declaredType="Compression"/>
    <Float64 name="L5_S1.compression" valueReference="25" description="Compression of the disc between L5 and S1 (pelvis), positive when the disc shortens (m)" causality="output" variability="continuous" initial="calculated" declaredType="Compression"/>
    <Float64 name="Head_C1.force" valueReference="26" description="Axial force in the disc between Head and C1, k*(compression + beta*rate), positive in compression (N)" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="C1_C2.force" valueReference="27" description="Axial force in the disc between C1 and C2, k*(compression + beta*rate), positive in compression (N)" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="C2_C3.force" valueReference="28" description="Axial force in the disc between C2 and C3, k*(compression + beta*rate), positive in compression (N)" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="C3_C4.force" valueReference="29" description="Axial force in the disc between C3 and C4, k*(compression + beta*rate), positive in compression (N)" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="C4_C5.force" valueReference="30" description="Axial force in the disc between C4 and C5, k*(compression + beta*rate), positive in compression (N)" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="C5_C6.force" valueReference="31" description="Axial force in the disc between C5 and C6, k*(compression + beta*rate), positive in compression (N)" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="C6_C7.force" valueReference="32" description="Axial force in the disc between C6 and C7, k*(compression + beta*rate), positive in compression (N)" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="C7_T1.force" valueReference="33" description="Axial force in the disc between C7 and T1, k*(compression + beta*rate), positive in compression (N)" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="T1_T2.force" valueReference="34" description="Axial force in the disc between T1 and T2, k*(compression + beta*rate), positive in compression (N)" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="T2_T3.force" valueReference="35" description="Axial force in the disc between T2 and T3, k*(compression + beta*rate), positive in compression (N)" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="T3_T4.force" valueReference="36" description="Axial force in the disc between T3 and T4, k*(compression + beta*rate), positive in compression (N)" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="T4_T5.force" valueReference="37" description="Axial force in the disc between T4 and T5, k*(compression + beta*rate), positive in compression (N)" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="T5_T6.force" valueReference="38" description="Axial force in the disc between T5 and T6, k*(compression + beta*rate), positive in compression (N)" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="T6_T7.force" valueReference="39" description="Axial force in the disc between T6 and T7, k*(compression + beta*rate), positive in compression (N)" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="T7_T8.force" valueReference="40" description="Axial force in the disc between T7 and T8, k*(compression + beta*rate), positive in compression (N)" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="T8_T9.force" valueReference="41" description="Axial force in the disc between T8 and T9, k*(compression + beta*rate), positive in compression (N)" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="T9_T10.force" valueReference="42" description="Axial force in the disc between T9 and T10, k*(compression + beta*rate), positive in compression (N)" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="T10_T11.force" valueReference="43" description="Axial force in the disc between T10 and T11, k*(compression + beta*rate), positive in compression (N)" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="T11_T12.force" valueReference="44" description="Axial force in the disc between T11 and T12, k*(compression + beta*rate), positive in compression (N)" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="T12_L1.force" valueReference="45" description="Axial force in the disc between T12 and L1, k*(compression + beta*rate), positive in compression (N)" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="L1_L2.force" valueReference="46" description="Axial force in the disc between L1 and L2, k*(compression + beta*rate), positive in compression (N)" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="L2_L3.force" valueReference="47" description="Axial force in the disc between L2 and L3, k*(compression + beta*rate), positive in compression (N)" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="L3_L4.force" valueReference="48" description="Axial force in the disc between L3 and L4, k*(compression + beta*rate), positive in compression (N)" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="L4_L5.force" valueReference="49" description="Axial force in the disc between L4 and L5, k*(compression + beta*rate), positive in compression (N)" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="L5_S1.force" valueReference="50" description="Axial force in the disc between L5 and S1 (pelvis), k*(compression + beta*rate), positive in compression (N)" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="Head.force" valueReference="51" description="Net vertical force on Head, m*(absolute acceleration), positive up (N)" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="C1.force" valueReference="52" description="Net vertical force on C1, m*(absolute acceleration), positive up (N)" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="C2.force" valueReference="53" description="Net vertical force on C2, m*(absolute acceleration), positive up (N)" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="C3.force" valueReference="54" description="Net vertical force on C3, m*(absolute acceleration), positive up (N)" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="C4.force" valueReference="55" description="Net vertical force on C4, m*(absolute acceleration), positive up (N)" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="C5.force" valueReference="56" description="Net vertical force on C5, m*(absolute acceleration), positive up (N)" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="C6.force" valueReference="57" description="Net vertical force on C6, m*(absolute acceleration), positive up (N)" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="C7.force" valueReference="58" description="Net vertical force on C7, m*(absolute acceleration), positive up (N)" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="T1.force" valueReference="59" description="Net vertical force on T1, m*(absolute acceleration), positive up (N)" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="T2.force" valueReference="60" description="Net vertical force on T2, m*(absolute acceleration), positive up (N)" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="T3.force" valueReference="61" description="Net vertical force on T3, m*(absolute acceleration), positive up (N)" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="T4.force" valueReference="62" description="Net vertical force on T4, m*(absolute acceleration), positive up (N)" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="T5.force" valueReference="63" description="Net vertical force on T5, m*(absolute acceleration), positive up (N)" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="T6.force" valueReference="64" description="Net vertical force on T6, m*(absolute acceleration), positive up (N)" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="T7.force" valueReference="65" description="Net vertical force on T7, m*(absolute acceleration), positive up (N)" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="T8.force" valueReference="66" description="Net vertical force on T8, m*(absolute acceleration), positive up (N)" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="T9.force" valueReference="67" description="Net vertical force on T9, m*(absolute acceleration), positive up (N)" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="T10.force" valueReference="68" description="Net vertical force on T10, m*(absolute acceleration), positive up (N)" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="T11.force" valueReference="69" description="Net vertical force on T11, m*(absolute acceleration), positive up (N)" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="T12.force" valueReference="70" description="Net vertical force on T12, m*(absolute acceleration), positive up (N)" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="L1.force" valueReference="71" description="Net vertical force on L1, m*(absolute acceleration), positive up (N)" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="L2.force" valueReference="72" description="Net vertical force on L2, m*(absolute acceleration), positive up (N)" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="L3.force" valueReference="73" description="Net vertical force on L3, m*(absolute acceleration), positive up (N)" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="L4.force" valueReference="74" description="Net vertical force on L4, m*(absolute acceleration), positive up (N)" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="L5.force" valueReference="75" description="Net vertical force on L5, m*(absolute acceleration), positive up (N)" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="Pelvis.force" valueReference="76" description="Net vertical force on Pelvis, m*(absolute acceleration), positive up (N) (m_Pelvis * seat_acceleration with a rigid seat)" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="seat_force" valueReference="77" description="Force of the seat on the occupant, positive up: the rate of change of the occupant's momentum, plus the weight when gravity &gt; 0 (N)" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="head_acceleration" valueReference="78" description="Absolute vertical acceleration of the head, positive up (m/s2)" causality="output" variability="continuous" initial="calculated" declaredType="Acceleration"/>
    <Float64 name="DRI" valueReference="79" description="Dynamic Response Index of the seat acceleration: omega_n^2*delta/g of the standard SDOF model (omega_n = 52.9 rad/s, zeta = 0.224)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="DRI_max" valueReference="80" description="Running maximum of DRI since the start; ejection-seat standards set DRI &lt;= 18. Co-Simulation: the exact continuous-time maximum, found inside every step. Model Exchange: the largest of the current DRI and the maxima, over every accepted integrator step (CompletedIntegratorStep, event mode), of the cubic Hermite interpolant of the DRI states between the step's ends, so as accurate as the importer's solver" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="cushion.compression" valueReference="81" description="Compression of the seat cushion, positive when it shortens (m); 0 when cushion = false" causality="output" variability="continuous" initial="calculated" declaredType="Compression"/>
    <Float64 name="Head_C1.k" valueReference="82" description="Axial stiffness of the disc between Head and C1 (N/m); paper Table II; the reference value occupant.mass scales (by lambda)" causality="parameter" variability="fixed" declaredType="Stiffness" min="10000.0" max="100000000.0" start="550000.0"/>
    <Float64 name="C1_C2.k" valueReference="83" description="Axial stiffness of the disc between C1 and C2 (N/m); paper Table II; the reference value occupant.mass scales (by lambda)" causality="parameter" variability="fixed" declaredType="Stiffness" min="10000.0" max="100000000.0" start="330000.0"/>
    <Float64 name="C2_C3.k" valueReference="84" description="Axial stiffness of the disc between C2 and C3 (N/m); paper Table II; the reference value occupant.mass scales (by lambda)" causality="parameter" variability="fixed" declaredType="Stiffness" min="10000.0" max="100000000.0" start="700000.0"/>
    <Float64 name="C3_C4.k" valueReference="85" description="Axial stiffness of the disc between C3 and C4 (N/m); paper Table II; the reference value occupant.mass scales (by lambda)" causality="parameter" variability="fixed" declaredType="Stiffness" min="10000.0" max="100000000.0" start="760000.0"/>
    <Float64 name="C4_C5.k" valueReference="86" description="Axial stiffness of the disc between C4 and C5 (N/m); paper Table II; the reference value occupant.mass scales (by lambda)" causality="parameter" variability="fixed" declaredType="Stiffness" min="10000.0" max="100000000.0" start="794000.0"/>
    <Float64 name="C5_C6.k" valueReference="87" description="Axial stiffness of the disc between C5 and C6 (N/m); paper Table II; the reference value occupant.mass scales (by lambda)" causality="parameter" variability="fixed" declaredType="Stiffness" min="10000.0" max="100000000.0" start="967000.0"/>
    <Float64 name="C6_C7.k" valueReference="88" description="Axial stiffness of the disc between C6 and C7 (N/m); paper Table II; the reference value occupant.mass scales (by lambda)" causality="parameter" variability="fixed" declaredType="Stiffness" min="10000.0" max="100000000.0" start="1014000.0"/>
    <Float64 name="C7_T1.k" valueReference="89" description="Axial stiffness of the disc between C7 and T1 (N/m); paper Table II; the reference value occupant.mass scales (by lambda)" causality="parameter" variability="fixed" declaredType="Stiffness" min="10000.0" max="100000000.0" start="1334000.0"/>
    <Float64 name="T1_T2.k" valueReference="90" description="Axial stiffness of the disc between T1 and T2 (N/m); paper Table II; the reference value occupant.mass scales (by lambda)" causality="parameter" variability="fixed" declaredType="Stiffness" min="10000.0" max="100000000.0" start="700000.0"/>
    <Float64 name="T2_T3.k" valueReference="91" description="Axial stiffness of the disc between T2 and T3 (N/m); paper Table II; the reference value occupant.mass scales (by lambda)" causality="parameter" variability="fixed" declaredType="Stiffness" min="10000.0" max="100000000.0" start="1200000.0"/>
    <Float64 name="T3_T4.k" valueReference="92" description="Axial stiffness of the disc between T3 and T4 (N/m); paper Table II; the reference value occupant.mass scales (by lambda)" causality="parameter" variability="fixed" declaredType="Stiffness" min="10000.0" max="100000000.0" start="1500000.0"/>
    <Float64 name="T4_T5.k" valueReference="93" description="Axial stiffness of the disc between T4 and T5 (N/m); paper Table II; the reference value occupant.mass scales (by lambda)" causality="parameter" variability="fixed" declaredType="Stiffness" min="10000.0" max="100000000.0" start="2100000.0"/>
    <Float64 name="T5_T6.k" valueReference="94" description="Axial stiffness of the disc between T5 and T6 (N/m); paper Table II; the reference value occupant.mass scales (by lambda)" causality="parameter" variability="fixed" declaredType="Stiffness" min="10000.0" max="100000000.0" start="1900000.0"/>
    <Float64 name="T6_T7.k" valueReference="95" description="Axial stiffness of the disc between T6 and T7 (N/m); paper Table II; the reference value occupant.mass scales (by lambda)" causality="parameter" variability="fixed" declaredType="Stiffness" min="10000.0" max="100000000.0" start="1800000.0"/>
    <Float64 name="T7_T8.k" valueReference="96" description="Axial stiffness of the disc between T7 and T8 (N/m); paper Table II; the reference value occupant.mass scales (by lambda)" causality="parameter" variability="fixed" declaredType="Stiffness" min="10000.0" max="100000000.0" start="1500000.0"/>
    <Float64 name="T8_T9.k" valueReference="97" description="Axial stiffness of the disc between T8 and T9 (N/m); paper Table II; the reference value occupant.mass scales (by lambda)" causality="parameter" variability="fixed" declaredType="Stiffness" min="10000.0" max="100000000.0" start="1500000.0"/>
    <Float64 name="T9_T10.k" valueReference="98" description="Axial stiffness of the disc between T9 and T10 (N/m); paper Table II; the reference value occupant.mass scales (by lambda)" causality="parameter" variability="fixed" declaredType="Stiffness" min="10000.0" max="100000000.0" start="1500000.0"/>
    <Float64 name="T10_T11.k" valueReference="99" description="Axial stiffness of the disc between T10 and T11 (N/m); paper Table II; the reference value occupant.mass scales (by lambda)" causality="parameter" variability="fixed" declaredType="Stiffness" min="10000.0" max="100000000.0" start="1500000.0"/>
    <Float64 name="T11_T12.k" valueReference="100" description="Axial stiffness of the disc between T11 and T12 (N/m); paper Table II; the reference value occupant.mass scales (by lambda)" causality="parameter" variability="fixed" declaredType="Stiffness" min="10000.0" max="100000000.0" start="1500000.0"/>
    <Float64 name="T12_L1.k" valueReference="101" description="Axial stiffness of the disc between T12 and L1 (N/m); paper Table II; the reference value occupant.mass scales (by lambda)" causality="parameter" variability="fixed" declaredType="Stiffness" min="10000.0" max="100000000.0" start="1800000.0"/>
    <Float64 name="L1_L2.k" valueReference="102" description="Axial stiffness of the disc between L1 and L2 (N/m); paper Table II; the reference value occupant.mass scales (by lambda)" causality="parameter" variability="fixed" declaredType="Stiffness" min="10000.0" max="100000000.0" start="2130000.0"/>
    <Float64 name="L2_L3.k" valueReference="103" description="Axial stiffness of the disc between L2 and L3 (N/m); paper Table II; the reference value occupant.mass scales (by lambda)" causality="parameter" variability="fixed" declaredType="Stiffness" min="10000.0" max="100000000.0" start="2000000.0"/>
    <Float64 name="L3_L4.k" valueReference="104" description="Axial stiffness of the disc between L3 and L4 (N/m); paper Table II; the reference value occupant.mass scales (by lambda)" causality="parameter" variability="fixed" declaredType="Stiffness" min="10000.0" max="100000000.0" start="2000000.0"/>
    <Float64 name="L4_L5.k" valueReference="105" description="Axial stiffness of the disc between L4 and L5 (N/m); paper Table II; the reference value occupant.mass scales (by lambda)" causality="parameter" variability="fixed" declaredType="Stiffness" min="10000.0" max="100000000.0" start="1870000.0"/>
    <Float64 name="L5_S1.k" valueReference="106" description="Axial stiffness of the disc between L5 and S1 (pelvis) (N/m); paper Table II; the reference value occupant.mass scales (by lambda)" causality="parameter" variability="fixed" declaredType="Stiffness" min="10000.0" max="100000000.0" start="1470000.0"/>
    <Float64 name="Head.m" valueReference="107" description="Mass of Head (kg); paper Table I, translational; the reference value occupant.mass scales (by lambda^3)" causality="parameter" variability="fixed" declaredType="Mass" min="0.05" max="50.0" start="4.5"/>
    <Float64 name="C1.m" valueReference="108" description="Mass of C1 (kg); paper Table I, translational; the reference value occupant.mass scales (by lambda^3)" causality="parameter" variability="fixed" declaredType="Mass" min="0.05" max="50.0" start="0.815"/>
    <Float64 name="C2.m" valueReference="109" description="Mass of C2 (kg); paper Table I, translational; the reference value occupant.mass scales (by lambda^3)" causality="parameter" variability="fixed" declaredType="Mass" min="0.05" max="50.0" start="0.815"/>
    <Float64 name="C3.m" valueReference="110" description="Mass of C3 (kg); paper Table I, translational; the reference value occupant.mass scales (by lambda^3)" causality="parameter" variability="fixed" declaredType="Mass" min="0.05" max="50.0" start="0.815"/>
    <Float64 name="C4.m" valueReference="111" description="Mass of C4 (kg); paper Table I, translational; the reference value occupant.mass scales (by lambda^3)" causality="parameter" variability="fixed" declaredType="Mass" min="0.05" max="50.0" start="0.815"/>
    <Float64 name="C5.m" valueReference="112" description="Mass of C5 (kg); paper Table I, translational; the reference value occupant.mass scales (by lambda^3)" causality="parameter" variability="fixed" declaredType="Mass" min="0.05" max="50.0" start="0.815"/>
    <Float64 name="C6.m" valueReference="113" description="Mass of C6 (kg); paper Table I, translational; the reference value occupant.mass scales (by lambda^3)" causality="parameter" variability="fixed" declaredType="Mass" min="0.05" max="50.0" start="0.9"/>
    <Float64 name="C7.m" valueReference="114" description="Mass of C7 (kg); paper Table I, translational; the reference value occupant.mass scales (by lambda^3)" causality="parameter" variability="fixed" declaredType="Mass" min="0.05" max="50.0" start="1.2"/>
    <Float64 name="T1.m" valueReference="115" description="Mass of T1 (kg); paper Table I, translational; the reference value occupant.mass scales (by lambda^3)" causality="parameter" variability="fixed" declaredType="Mass" min="0.05" max="50.0" start="2.114"/>
    <Float64 name="T2.m" valueReference="116" description="Mass of T2 (kg); paper Table I, translational; the reference value occupant.mass scales (by lambda^3)" causality="parameter" variability="fixed" declaredType="Mass" min="0.05" max="50.0" start="1.829"/>
    <Float64 name="T3.m" valueReference="117" description="Mass of T3 (kg); paper Table I, translational; the reference value occupant.mass scales (by lambda^3)" causality="parameter" variability="fixed" declaredType="Mass" min="0.05" max="50.0" start="1.915"/>
    <Float64 name="T4.m" valueReference="118" description="Mass of T4 (kg); paper Table I, translational; the reference value occupant.mass scales (by lambda^3)" causality="parameter" variability="fixed" declaredType="Mass" min="0.05" max="50.0" start="1.819"/>
    <Float64 name="T5.m" valueReference="119" description="Mass of T5 (kg); paper Table I, translational; the reference value occupant.mass scales (by lambda^3)" causality="parameter" variability="fixed" declaredType="Mass" min="0.05" max="50.0" start="1.93"/>
    <Float64 name="T6.m" valueReference="120" description="Mass of T6 (kg); paper Table I, translational; the reference value occupant.mass scales (by lambda^3)" causality="parameter" variability="fixed" declaredType="Mass" min="0.05" max="50.0" start="1.948"/>
    <Float64 name="T7.m" valueReference="121" description="Mass of T7 (kg); paper Table I, translational; the reference value occupant.mass scales (by lambda^3)" causality="parameter" variability="fixed" declaredType="Mass" min="0.05" max="50.0" start="1.308"/>
    <Float64 name="T8.m" valueReference="122" description="Mass of T8 (kg); paper Table I, translational; the reference value occupant.mass scales (by lambda^3)" causality="parameter" variability="fixed" declaredType="Mass" min="0.05" max="50.0" start="1.326"/>
    <Float64 name="T9.m" valueReference="123" description="Mass of T9 (kg); paper Table I, translational; the reference value occupant.mass scales (by lambda^3)" causality="parameter" variability="fixed" declaredType="Mass" min="0.05" max="50.0" start="1.417"/>
    <Float64 name="T10.m" valueReference="124" description="Mass of T10 (kg); paper Table I, translational; the reference value occupant.mass scales (by lambda^3)" causality="parameter" variability="fixed" declaredType="Mass" min="0.05" max="50.0" start="1.352"/>
    <Float64 name="T11.m" valueReference="125" description="Mass of T11 (kg); paper Table I, translational; the reference value occupant.mass scales (by lambda^3)" causality="parameter" variability="fixed" declaredType="Mass" min="0.05" max="50.0" start="0.3184"/>
    <Float64 name="T12.m" valueReference="126" description="Mass of T12 (kg); paper Table I, translational; the reference value occupant.mass scales (by lambda^3)" causality="parameter" variability="fixed" declaredType="Mass" min="0.05" max="50.0" start="0.3329"/>
    <Float64 name="L1.m" valueReference="127" description="Mass of L1 (kg); paper Table I, translational; the reference value occupant.mass scales (by lambda^3)" causality="parameter" variability="fixed" declaredType="Mass" min="0.05" max="50.0" start="0.2842"/>
    <Float64 name="L2.m" valueReference="128" description="Mass of L2 (kg); paper Table I, translational; the reference value occupant.mass scales (by lambda^3)" causality="parameter" variability="fixed" declaredType="Mass" min="0.05" max="50.0" start="0.342"/>
    <Float64 name="L3.m" valueReference="129" description="Mass of L3 (kg); paper Table I, translational; the reference value occupant.mass scales (by lambda^3)" causality="parameter" variability="fixed" declaredType="Mass" min="0.05" max="50.0" start="0.4325"/>
    <Float64 name="L4.m" valueReference="130" description="Mass of L4 (kg); paper Table I, translational; the reference value occupant.mass scales (by lambda^3)" causality="parameter" variability="fixed" declaredType="Mass" min="0.05" max="50.0" start="0.5621"/>
    <Float64 name="L5.m" valueReference="131" description="Mass of L5 (kg); paper Table I, translational; the reference value occupant.mass scales (by lambda^3)" causality="parameter" variability="fixed" declaredType="Mass" min="0.05" max="50.0" start="0.4659"/>
    <Float64 name="Pelvis.m" valueReference="132" description="Mass of Pelvis (kg); paper Table I, translational; the reference value occupant.mass scales (by lambda^3)" causality="parameter" variability="fixed" declaredType="Mass" min="0.05" max="50.0" start="16.877"/>
    <Float64 name="alpha" valueReference="133" description="Mass-proportional Rayleigh damping coefficient, C = alpha*M + beta*K (1/s); the reference value occupant.mass scales (by 1/lambda)" causality="parameter" variability="fixed" declaredType="MassDampingCoefficient" min="0.0" max="1000.0" start="19.475"/>
    <Float64 name="beta" valueReference="134" description="Stiffness-proportional Rayleigh damping coefficient, C = alpha*M + beta*K (s); the reference value occupant.mass scales (by lambda)" causality="parameter" variability="fixed" declaredType="StiffnessDampingCoefficient" min="0.0" max="0.05" start="0.00265"/>
    <Enumeration name="solver" valueReference="135" description="Integrator of the spine equations: exact (matrix exponential, exact for a piecewise-linear input) or newmark (Newmark-beta, sub-stepped to newmark.step). Co-Simulation only: in Model Exchange the importer's integrator advances the states, so it has no effect there" causality="parameter" variability="fixed" declaredType="Solver" start="1"/>
    <Float64 name="newmark.step" valueReference="136" description="Largest internal step of the Newmark integrator (s); each communication step is split evenly" causality="parameter" variability="fixed" declaredType="Time" min="1e-6" max="0.01" start="0.0002"/>
    <Float64 name="newmark.gamma" valueReference="137" description="Newmark gamma (0.5 with beta 0.25: average acceleration, unconditionally stable)" causality="parameter" variability="fixed" min="0.5" max="1.0" start="0.5"/>
    <Float64 name="newmark.beta" valueReference="138" description="Newmark beta, 0 &lt; beta &lt;= 0.5" causality="parameter" variability="fixed" min="0.25" max="0.5" start="0.25"/>
    <Boolean name="cushion" valueReference="139" description="Seat cushion option: a spring-damper between seat and pelvis, making the pelvis a moving body" causality="parameter" variability="fixed" start="false"/>
    <Float64 name="cushion.k" valueReference="140" description="Cushion (buttock tissue) stiffness, used when cushion = true (N/m); Van Toen et al. 2012 mean" causality="parameter" variability="fixed" declaredType="Stiffness" min="1000.0" max="100000000.0" start="180500.0"/>
    <Float64 name="cushion.c" valueReference="141" description="Cushion (buttock tissue) damping, used when cushion = true (N.s/m); Van Toen et al. 2012 mean" causality="parameter" variability="fixed" declaredType="Damping" min="0.0" max="100000.0" start="3130.0"/>
    <Float64 name="gravity" valueReference="142" description="Gravity along the spine (m/s2), &gt;= 0: 0 as in the paper, 9.80665 for a pilot seated in 1 g; the model starts from the static equilibrium under it" causality="parameter" variability="fixed" declaredType="Acceleration" min="0.0" max="100.0" start="0.0"/>
    <Float64 name="Head.x" valueReference="143" description="Displacement of Head relative to the seat, positive up (m); continuous state." causality="local" variability="continuous" initial="calculated" declaredType="Displacement"/>
    <Float64 name="C1.x" valueReference="144" description="Displacement of C1 relative to the seat, positive up (m); continuous state." causality="local" variability="continuous" initial="calculated" declaredType="Displacement"/>
    <Float64 name="C2.x" valueReference="145" description="Displacement of C2 relative to the seat, positive up (m); continuous state." causality="local" variability="continuous" initial="calculated" declaredType="Displacement"/>
    <Float64 name="C3.x" valueReference="146" description="Displacement of C3 relative to the seat, positive up (m); continuous state." causality="local" variability="continuous" initial="calculated" declaredType="Displacement"/>
    <Float64 name="C4.x" valueReference="147" description="Displacement of C4 relative to the seat, positive up (m); continuous state." causality="local" variability="continuous" initial="calculated" declaredType="Displacement"/>
    <Float64 name="C5.x" valueReference="148" description="Displacement of C5 relative to the seat, positive up (m); continuous state." causality="local" variability="continuous" initial="calculated" declaredType="Displacement"/>
    <Float64 name="C6.x" valueReference="149" description="Displacement of C6 relative to the seat, positive up (m); continuous state." causality="local" variability="continuous" initial="calculated" declaredType="Displacement"/>
    <Float64 name="C7.x" valueReference="150" description="Displacement of C7 relative to the seat, positive up (m); continuous state." causality="local" variability="continuous" initial="calculated" declaredType="Displacement"/>
    <Float64 name="T1.x" valueReference="151" description="Displacement of T1 relative to the seat, positive up (m); continuous state." causality="local" variability="continuous" initial="calculated" declaredType="Displacement"/>
    <Float64 name="T2.x" valueReference="152" description="Displacement of T2 relative to the seat, positive up (m); continuous state." causality="local" variability="continuous" initial="calculated" declaredType="Displacement"/>
    <Float64 name="T3.x" valueReference="153" description="Displacement of T3 relative to the seat, positive up (m); continuous state." causality="local" variability="continuous" initial="calculated" declaredType="Displacement"/>
    <Float64 name="T4.x" valueReference="154" description="Displacement of T4 relative to the seat, positive up (m); continuous state." causality="local" variability="continuous" initial="calculated" declaredType="Displacement"/>
    <Float64 name="T5.x" valueReference="155" description="Displacement of T5 relative to the seat, positive up (m); continuous state." causality="local" variability="continuous" initial="calculated" declaredType="Displacement"/>
    <Float64 name="T6.x" valueReference="156" description="Displacement of T6 relative to the seat, positive up (m); continuous state." causality="local" variability="continuous" initial="calculated" declaredType="Displacement"/>
    <Float64 name="T7.x" valueReference="157" description="Displacement of T7 relative to the seat, positive up (m); continuous state." causality="local" variability="continuous" initial="calculated" declaredType="Displacement"/>
    <Float64 name="T8.x" valueReference="158" description="Displacement of T8 relative to the seat, positive up (m); continuous state." causality="local" variability="continuous" initial="calculated" declaredType="Displacement"/>
    <Float64 name="T9.x" valueReference="159" description="Displacement of T9 relative to the seat, positive up (m); continuous state." causality="local" variability="continuous" initial="calculated" declaredType="Displacement"/>
    <Float64 name="T10.x" valueReference="160" description="Displacement of T10 relative to the seat, positive up (m); continuous state." causality="local" variability="continuous" initial="calculated" declaredType="Displacement"/>
    <Float64 name="T11.x" valueReference="161" description="Displacement of T11 relative to the seat, positive up (m); continuous state." causality="local" variability="continuous" initial="calculated" declaredType="Displacement"/>
    <Float64 name="T12.x" valueReference="162" description="Displacement of T12 relative to the seat, positive up (m); continuous state." causality="local" variability="continuous" initial="calculated" declaredType="Displacement"/>
    <Float64 name="L1.x" valueReference="163" description="Displacement of L1 relative to the seat, positive up (m); continuous state." causality="local" variability="continuous" initial="calculated" declaredType="Displacement"/>
    <Float64 name="L2.x" valueReference="164" description="Displacement of L2 relative to the seat, positive up (m); continuous state." causality="local" variability="continuous" initial="calculated" declaredType="Displacement"/>
    <Float64 name="L3.x" valueReference="165" description="Displacement of L3 relative to the seat, positive up (m); continuous state." causality="local" variability="continuous" initial="calculated" declaredType="Displacement"/>
    <Float64 name="L4.x" valueReference="166" description="Displacement of L4 relative to the seat, positive up (m); continuous state." causality="local" variability="continuous" initial="calculated" declaredType="Displacement"/>
    <Float64 name="L5.x" valueReference="167" description="Displacement of L5 relative to the seat, positive up (m); continuous state." causality="local" variability="continuous" initial="calculated" declaredType="Displacement"/>
    <Float64 name="Pelvis.x" valueReference="168" description="Displacement of Pelvis relative to the seat, positive up (m); continuous state. With the rigid seat (cushion = false) the pelvis is strapped to the seat and this state is identically 0 (its derivative is 0 and a value set for it is ignored); it moves with cushion = true." causality="local" variability="continuous" initial="calculated" declaredType="Displacement"/>
    <Float64 name="Head.v" valueReference="169" description="Velocity of Head relative to the seat, positive up (m/s); continuous state." causality="local" variability="continuous" initial="calculated" declaredType="Velocity"/>
    <Float64 name="C1.v" valueReference="170" description="Velocity of C1 relative to the seat, positive up (m/s); continuous state." causality="local" variability="continuous" initial="calculated" declaredType="Velocity"/>
    <Float64 name="C2.v" valueReference="171" description="Velocity of C2 relative to the seat, positive up (m/s); continuous state." causality="local" variability="continuous" initial="calculated" declaredType="Velocity"/>
    <Float64 name="C3.v" valueReference="172" description="Velocity of C3 relative to the seat, positive up (m/s); continuous state." causality="local" variability="continuous" initial="calculated" declaredType="Velocity"/>
    <Float64 name="C4.v" valueReference="173" description="Velocity of C4 relative to the seat, positive up (m/s); continuous state." causality="local" variability="continuous" initial="calculated" declaredType="Velocity"/>
    <Float64 name="C5.v" valueReference="174" description="Velocity of C5 relative to the seat, positive up (m/s); continuous state." causality="local" variability="continuous" initial="calculated" declaredType="Velocity"/>
    <Float64 name="C6.v" valueReference="175" description="Velocity of C6 relative to the seat, positive up (m/s); continuous state." causality="local" variability="continuous" initial="calculated" declaredType="Velocity"/>
    <Float64 name="C7.v" valueReference="176" description="Velocity of C7 relative to the seat, positive up (m/s); continuous state." causality="local" variability="continuous" initial="calculated" declaredType="Velocity"/>
    <Float64 name="T1.v" valueReference="177" description="Velocity of T1 relative to the seat, positive up (m/s); continuous state." causality="local" variability="continuous" initial="calculated" declaredType="Velocity"/>
    <Float64 name="T2.v" valueReference="178" description="Velocity of T2 relative to the seat, positive up (m/s); continuous state." causality="local" variability="continuous" initial="calculated" declaredType="Velocity"/>
    <Float64 name="T3.v" valueReference="179" description="Velocity of T3 relative to the seat, positive up (m/s); continuous state." causality="local" variability="continuous" initial="calculated" declaredType="Velocity"/>
    <Float64 name="T4.v" valueReference="180" description="Velocity of T4 relative to the seat, positive up (m/s); continuous state." causality="local" variability="continuous" initial="calculated" declaredType="Velocity"/>
    <Float64 name="T5.v" valueReference="181" description="Velocity of T5 relative to the seat, positive up (m/s); continuous state." causality="local" variability="continuous" initial="calculated" declaredType="Velocity"/>
    <Float64 name="T6.v" valueReference="182" description="Velocity of T6 relative to the seat, positive up (m/s); continuous state." causality="local" variability="continuous" initial="calculated" declaredType="Velocity"/>
    <Float64 name="T7.v" valueReference="183" description="Velocity of T7 relative to the seat, positive up (m/s); continuous state." causality="local" variability="continuous" initial="calculated" declaredType="Velocity"/>
    <Float64 name="T8.v" valueReference="184" description="Velocity of T8 relative to the seat, positive up (m/s); continuous state." causality="local" variability="continuous" initial="calculated" declaredType="Velocity"/>
    <Float64 name="T9.v" valueReference="185" description="Velocity of T9 relative to the seat, positive up (m/s); continuous state." causality="local" variability="continuous" initial="calculated" declaredType="Velocity"/>
    <Float64 name="T10.v" valueReference="186" description="Velocity of T10 relative to the seat, positive up (m/s); continuous state." causality="local" variability="continuous" initial="calculated" declaredType="Velocity"/>
    <Float64 name="T11.v" valueReference="187" description="Velocity of T11 relative to the seat, positive up (m/s); continuous state." causality="local" variability="continuous" initial="calculated" declaredType="Velocity"/>
    <Float64 name="T12.v" valueReference="188" description="Velocity of T12 relative to the seat, positive up (m/s); continuous state." causality="local" variability="continuous" initial="calculated" declaredType="Velocity"/>
    <Float64 name="L1.v" valueReference="189" description="Velocity of L1 relative to the seat, positive up (m/s); continuous state." causality="local" variability="continuous" initial="calculated" declaredType="Velocity"/>
    <Float64 name="L2.v" valueReference="190" description="Velocity of L2 relative to the seat, positive up (m/s); continuous state." causality="local" variability="continuous" initial="calculated" declaredType="Velocity"/>
    <Float64 name="L3.v" valueReference="191" description="Velocity of L3 relative to the seat, positive up (m/s); continuous state." causality="local" variability="continuous" initial="calculated" declaredType="Velocity"/>
    <Float64 name="L4.v" valueReference="192" description="Velocity of L4 relative to the seat, positive up (m/s); continuous state." causality="local" variability="continuous" initial="calculated" declaredType="Velocity"/>
    <Float64 name="L5.v" valueReference="193" description="Velocity of L5 relative to the seat, positive up (m/s); continuous state." causality="local" variability="continuous" initial="calculated" declaredType="Velocity"/>
    <Float64 name="Pelvis.v" valueReference="194" description="Velocity of Pelvis relative to the seat, positive up (m/s); continuous state. Identically 0 with the rigid seat (cushion = false); it moves with cushion = true." causality="local" variability="continuous" initial="calculated" declaredType="Velocity"/>
    <Float64 name="DRI.x" valueReference="195" description="Deflection delta of the DRI model (m), positive in compression; continuous state; DRI = omega_n^2*delta/g" causality="local" variability="continuous" initial="calculated" declaredType="Displacement"/>
    <Float64 name="DRI.v" valueReference="196" description="Deflection rate of the DRI model (m/s); continuous state" causality="local" variability="continuous" initial="calculated" declaredType="Velocity"/>
    <Float64 name="der(Head.x)" valueReference="197" description="Time derivative of Head.x" causality="local" variability="continuous" initial="calculated" declaredType="Velocity" derivative="143"/>
    <Float64 name="der(C1.x)" valueReference="198" description="Time derivative of C1.x" causality="local" variability="continuous" initial="calculated" declaredType="Velocity" derivative="144"/>
    <Float64 name="der(C2.x)" valueReference="199" description="Time derivative of C2.x" causality="local" variability="continuous" initial="calculated" declaredType="Velocity" derivative="145"/>
    <Float64 name="der(C3.x)" valueReference="200" description="Time derivative of C3.x" causality="local" variability="continuous" initial="calculated" declaredType="Velocity" derivative="146"/>
    <Float64 name="der(C4.x)" valueReference="201" description="Time derivative of C4.x" causality="local" variability="continuous" initial="calculated" declaredType="Velocity" derivative="147"/>
    <Float64 name="der(C5.x)" valueReference="202" description="Time derivative of C5.x" causality="local" variability="continuous" initial="calculated" declaredType="Velocity" derivative="148"/>
    <Float64 name="der(C6.x)" valueReference="203" description="Time derivative of C6.x" causality="local" variability="continuous" initial="calculated" declaredType="Velocity" derivative="149"/>
    <Float64 name="der(C7.x)" valueReference="204" description="Time derivative of C7.x" causality="local" variability="continuous" initial="calculated" declaredType="Velocity" derivative="150"/>
    <Float64 name="der(T1.x)" valueReference="205" description="Time derivative of T1.x" causality="local" variability="continuous" initial="calculated" declaredType="Velocity" derivative="151"/>
    <Float64 name="der(T2.x)" valueReference="206" description="Time derivative of T2.x" causality="local" variability="continuous" initial="calculated" declaredType="Velocity" derivative="152"/>
    <Float64 name="der(T3.x)" valueReference="207" description="Time derivative of T3.x" causality="local" variability="continuous" initial="calculated" declaredType="Velocity" derivative="153"/>
    <Float64 name="der(T4.x)" valueReference="208" description="Time derivative of T4.x" causality="local" variability="continuous" initial="calculated" declaredType="Velocity" derivative="154"/>
    <Float64 name="der(T5.x)" valueReference="209" description="Time derivative of T5.x" causality="local" variability="continuous" initial="calculated" declaredType="Velocity" derivative="155"/>
    <Float64 name="der(T6.x)" valueReference="210" description="Time derivative of T6.x" causality="local" variability="continuous" initial="calculated" declaredType="Velocity" derivative="156"/>
    <Float64 name="der(T7.x)" valueReference="211" description="Time derivative of T7.x" causality="local" variability="continuous" initial="calculated" declaredType="Velocity" derivative="157"/>
    <Float64 name="der(T8.x)" valueReference="212" description="Time derivative of T8.x" causality="local" variability="continuous" initial="calculated" declaredType="Velocity" derivative="158"/>
    <Float64 name="der(T9.x)" valueReference="213" description="Time derivative of T9.x" causality="local" variability="continuous" initial="calculated" declaredType="Velocity" derivative="159"/>
    <Float64 name="der(T10.x)" valueReference="214" description="Time derivative of T10.x" causality="local" variability="continuous" initial="calculated" declaredType="Velocity" derivative="160"/>
    <Float64 name="der(T11.x)" valueReference="215" description="Time derivative of T11.x" causality="local" variability="continuous" initial="calculated" declaredType="Velocity" derivative="161"/>
    <Float64 name="der(T12.x)" valueReference="216" description="Time derivative of T12.x" causality="local" variability="continuous" initial="calculated" declaredType="Velocity" derivative="162"/>
    <Float64 name="der(L1.x)" valueReference="217" description="Time derivative of L1.x" causality="local" variability="continuous" initial="calculated" declaredType="Velocity" derivative="163"/>
    <Float64 name="der(L2.x)" valueReference="218" description="Time derivative of L2.x" causality="local" variability="continuous" initial="calculated" declaredType="Velocity" derivative="164"/>
    <Float64 name="der(L3.x)" valueReference="219" description="Time derivative of L3.x" causality="local" variability="continuous" initial="calculated" declaredType="Velocity" derivative="165"/>
    <Float64 name="der(L4.x)" valueReference="220" description="Time derivative of L4.x" causality="local" variability="continuous" initial="calculated" declaredType="Velocity" derivative="166"/>
    <Float64 name="der(L5.x)" valueReference="221" description="Time derivative of L5.x" causality="local" variability="continuous" initial="calculated" declaredType="Velocity" derivative="167"/>
    <Float64 name="der(Pelvis.x)" valueReference="222" description="Time derivative of Pelvis.x" causality="local" variability="continuous" initial="calculated" declaredType="Velocity" derivative="168"/>
    <Float64 name="der(Head.v)" valueReference="223" description="Time derivative of Head.v" causality="local" variability="continuous" initial="calculated" declaredType="Acceleration" derivative="169"/>
    <Float64 name="der(C1.v)" valueReference="224" description="Time derivative of C1.v" causality="local" variability="continuous" initial="calculated" declaredType="Acceleration" derivative="170"/>
    <Float64 name="der(C2.v)" valueReference="225" description="Time derivative of C2.v" causality="local" variability="continuous" initial="calculated" declaredType="Acceleration" derivative="171"/>
    <Float64 name="der(C3.v)" valueReference="226" description="Time derivative of C3.v" causality="local" variability="continuous" initial="calculated" declaredType="Acceleration" derivative="172"/>
    <Float64 name="der(C4.v)" valueReference="227" description="Time derivative of C4.v" causality="local" variability="continuous" initial="calculated" declaredType="Acceleration" derivative="173"/>
    <Float64 name="der(C5.v)" valueReference="228" description="Time derivative of C5.v" causality="local" variability="continuous" initial="calculated" declaredType="Acceleration" derivative="174"/>
    <Float64 name="der(C6.v)" valueReference="229" description="Time derivative of C6.v" causality="local" variability="continuous" initial="calculated" declaredType="Acceleration" derivative="175"/>
    <Float64 name="der(C7.v)" valueReference="230" description="Time derivative of C7.v" causality="local" variability="continuous" initial="calculated" declaredType="Acceleration" derivative="176"/>
    <Float64 name="der(T1.v)" valueReference="231" description="Time derivative of T1.v" causality="local" variability="continuous" initial="calculated" declaredType="Acceleration" derivative="177"/>
    <Float64 name="der(T2.v)" valueReference="232" description="Time derivative of T2.v" causality="local" variability="continuous" initial="calculated" declaredType="Acceleration" derivative="178"/>
    <Float64 name="der(T3.v)" valueReference="233" description="Time derivative of T3.v" causality="local" variability="continuous" initial="calculated" declaredType="Acceleration" derivative="179"/>
    <Float64 name="der(T4.v)" valueReference="234" description="Time derivative of T4.v" causality="local" variability="continuous" initial="calculated" declaredType="Acceleration" derivative="180"/>
    <Float64 name="der(T5.v)" valueReference="235" description="Time derivative of T5.v" causality="local" variability="continuous" initial="calculated" declaredType="Acceleration" derivative="181"/>
    <Float64 name="der(T6.v)" valueReference="236" description="Time derivative of T6.v" causality="local" variability="continuous" initial="calculated" declaredType="Acceleration" derivative="182"/>
    <Float64 name="der(T7.v)" valueReference="237" description="Time derivative of T7.v" causality="local" variability="continuous" initial="calculated" declaredType="Acceleration" derivative="183"/>
    <Float64 name="der(T8.v)" valueReference="238" description="Time derivative of T8.v" causality="local" variability="continuous" initial="calculated" declaredType="Acceleration" derivative="184"/>
    <Float64 name="der(T9.v)" valueReference="239" description="Time derivative of T9.v" causality="local" variability="continuous" initial="calculated" declaredType="Acceleration" derivative="185"/>
    <Float64 name="der(T10.v)" valueReference="240" description="Time derivative of T10.v" causality="local" variability="continuous" initial="calculated" declaredType="Acceleration" derivative="186"/>
    <Float64 name="der(T11.v)" valueReference="241" description="Time derivative of T11.v" causality="local" variability="continuous" initial="calculated" declaredType="Acceleration" derivative="187"/>
    <Float64 name="der(T12.v)" valueReference="242" description="Time derivative of T12.v" causality="local" variability="continuous" initial="calculated" declaredType="Acceleration" derivative="188"/>
    <Float64 name="der(L1.v)" valueReference="243" description="Time derivative of L1.v" causality="local" variability="continuous" initial="calculated" declaredType="Acceleration" derivative="189"/>
    <Float64 name="der(L2.v)" valueReference="244" description="Time derivative of L2.v" causality="local" variability="continuous" initial="calculated" declaredType="Acceleration" derivative="190"/>
    <Float64 name="der(L3.v)" valueReference="245" description="Time derivative of L3.v" causality="local" variability="continuous" initial="calculated" declaredType="Acceleration" derivative="191"/>
    <Float64 name="der(L4.v)" valueReference="246" description="Time derivative of L4.v" causality="local" variability="continuous" initial="calculated" declaredType="Acceleration" derivative="192"/>
    <Float64 name="der(L5.v)" valueReference="247" description="Time derivative of L5.v" causality="local" variability="continuous" initial="calculated" declaredType="Acceleration" derivative="193"/>
    <Float64 name="der(Pelvis.v)" valueReference="248" description="Time derivative of Pelvis.v" causality="local" variability="continuous" initial="calculated" declaredType="Acceleration" derivative="194"/>
    <Float64 name="der(DRI.x)" valueReference="249" description="Time derivative of DRI.x" causality="local" variability="continuous" initial="calculated" declaredType="Velocity" derivative="195"/>
    <Float64 name="der(DRI.v)" valueReference="250" description="Time derivative of DRI.v" causality="local" variability="continuous" initial="calculated" declaredType="Acceleration" derivative="196"/>
    <Float64 name="occupant.mass" valueReference="252" description="Whole-body mass of the occupant (kg); at initialization the reference subject (&lt;body&gt;.m, &lt;disc&gt;.k, alpha, beta: a person of 77.7 kg, the paper's subject as a 50th-percentile male) is scaled to it with lambda = (occupant.mass/77.7)^(1/3): masses by lambda^3, stiffnesses and beta by lambda, alpha by 1/lambda (Hybrid III scaling; 49.1 kg is the 5th-percentile female, 101.3 kg the 95th-percentile male). The start value leaves the reference values unchanged." causality="parameter" variability="fixed" declaredType="Mass" min="40.0" max="150.0" start="77.7"/>
    <Boolean name="cushion.separation" valueReference="253" description="Cushion contact: the cushion only pushes, so the occupant leaves it when its force k*delta + c*delta_dot would pull, and lands again (used with cushion = true; Co-Simulation locates lift-off and landing inside the step, Model Exchange reports them as state events; the Newmark solver refuses it)" causality="parameter" variability="fixed" start="false"/>
    <Boolean name="cushion.bottoming" valueReference="254" description="Cushion bottoming: past a compression of cushion.bottom_out the stiffness cushion.k_bottom is added (used with cushion = true; Co-Simulation locates bottoming inside the step, Model Exchange reports it as a state event; the Newmark solver refuses it)" causality="parameter" variability="fixed" start="false"/>
    <Float64 name="cushion.bottom_out" valueReference="255" description="Cushion compression past which it bottoms out (m), used with cushion.bottoming" causality="parameter" variability="fixed" declaredType="Compression" min="0.001" max="0.2" start="0.03"/>
    <Float64 name="cushion.k_bottom" valueReference="256" description="Stiffness added to the cushion past cushion.bottom_out (N/m), used with cushion.bottoming" causality="parameter" variability="fixed" declaredType="Stiffness" min="1000.0" max="1000000000.0" start="1000000.0"/>
    <Float64 name="cushion.force" valueReference="257" description="Force of the seat cushion on the pelvis, positive pushing up (N): k*delta + c*rate [+ k_bottom*(delta - bottom_out) beyond bottom_out], 0 once the pelvis leaves the cushion with cushion.separation; 0 when cushion = false" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="Head_C1.risk" valueReference="258" description="Fracture risk of the level between Head and C1: the compressive disc force over the compressive strength of the weaker adjacent vertebral body (scaled with the occupant as an area), 0 in tension; 1 where the force reaches that strength" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="C1_C2.risk" valueReference="259" description="Fracture risk of the level between C1 and C2: the compressive disc force over the compressive strength of the weaker adjacent vertebral body (scaled with the occupant as an area), 0 in tension; 1 where the force reaches that strength" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="C2_C3.risk" valueReference="260" description="Fracture risk of the level between C2 and C3: the compressive disc force over the compressive strength of the weaker adjacent vertebral body (scaled with the occupant as an area), 0 in tension; 1 where the force reaches that strength" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="C3_C4.risk" valueReference="261" description="Fracture risk of the level between C3 and C4: the compressive disc force over the compressive strength of the weaker adjacent vertebral body (scaled with the occupant as an area), 0 in tension; 1 where the force reaches that strength" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="C4_C5.risk" valueReference="262" description="Fracture risk of the level between C4 and C5: the compressive disc force over the compressive strength of the weaker adjacent vertebral body (scaled with the occupant as an area), 0 in tension; 1 where the force reaches that strength" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="C5_C6.risk" valueReference="263" description="Fracture risk of the level between C5 and C6: the compressive disc force over the compressive strength of the weaker adjacent vertebral body (scaled with the occupant as an area), 0 in tension; 1 where the force reaches that strength" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="C6_C7.risk" valueReference="264" description="Fracture risk of the level between C6 and C7: the compressive disc force over the compressive strength of the weaker adjacent vertebral body (scaled with the occupant as an area), 0 in tension; 1 where the force reaches that strength" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="C7_T1.risk" valueReference="265" description="Fracture risk of the level between C7 and T1: the compressive disc force over the compressive strength of the weaker adjacent vertebral body (scaled with the occupant as an area), 0 in tension; 1 where the force reaches that strength" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="T1_T2.risk" valueReference="266" description="Fracture risk of the level between T1 and T2: the compressive disc force over the compressive strength of the weaker adjacent vertebral body (scaled with the occupant as an area), 0 in tension; 1 where the force reaches that strength" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="T2_T3.risk" valueReference="267" description="Fracture risk of the level between T2 and T3: the compressive disc force over the compressive strength of the weaker adjacent vertebral body (scaled with the occupant as an area), 0 in tension; 1 where the force reaches that strength" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="T3_T4.risk" valueReference="268" description="Fracture risk of the level between T3 and T4: the compressive disc force over the compressive strength of the weaker adjacent vertebral body (scaled with the occupant as an area), 0 in tension; 1 where the force reaches that strength" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="T4_T5.risk" valueReference="269" description="Fracture risk of the level between T4 and T5: the compressive disc force over the compressive strength of the weaker adjacent vertebral body (scaled with the occupant as an area), 0 in tension; 1 where the force reaches that strength" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="T5_T6.risk" valueReference="270" description="Fracture risk of the level between T5 and T6: the compressive disc force over the compressive strength of the weaker adjacent vertebral body (scaled with the occupant as an area), 0 in tension; 1 where the force reaches that strength" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="T6_T7.risk" valueReference="271" description="Fracture risk of the level between T6 and T7: the compressive disc force over the compressive strength of the weaker adjacent vertebral body (scaled with the occupant as an area), 0 in tension; 1 where the force reaches that strength" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="T7_T8.risk" valueReference="272" description="Fracture risk of the level between T7 and T8: the compressive disc force over the compressive strength of the weaker adjacent vertebral body (scaled with the occupant as an area), 0 in tension; 1 where the force reaches that strength" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="T8_T9.risk" valueReference="273" description="Fracture risk of the level between T8 and T9: the compressive disc force over the compressive strength of the weaker adjacent vertebral body (scaled with the occupant as an area), 0 in tension; 1 where the force reaches that strength" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="T9_T10.risk" valueReference="274" description="Fracture risk of the level between T9 and T10: the compressive disc force over the compressive strength of the weaker adjacent vertebral body (scaled with the occupant as an area), 0 in tension; 1 where the force reaches that strength" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="T10_T11.risk" valueReference="275" description="Fracture risk of the level between T10 and T11: the compressive disc force over the compressive strength of the weaker adjacent vertebral body (scaled with the occupant as an area), 0 in tension; 1 where the force reaches that strength" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="T11_T12.risk" valueReference="276" description="Fracture risk of the level between T11 and T12: the compressive disc force over the compressive strength of the weaker adjacent vertebral body (scaled with the occupant as an area), 0 in tension; 1 where the force reaches that strength" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="T12_L1.risk" valueReference="277" description="Fracture risk of the level between T12 and L1: the compressive disc force over the compressive strength of the weaker adjacent vertebral body (scaled with the occupant as an area), 0 in tension; 1 where the force reaches that strength" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="L1_L2.risk" valueReference="278" description="Fracture risk of the level between L1 and L2: the compressive disc force over the compressive strength of the weaker adjacent vertebral body (scaled with the occupant as an area), 0 in tension; 1 where the force reaches that strength" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="L2_L3.risk" valueReference="279" description="Fracture risk of the level between L2 and L3: the compressive disc force over the compressive strength of the weaker adjacent vertebral body (scaled with the occupant as an area), 0 in tension; 1 where the force reaches that strength" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="L3_L4.risk" valueReference="280" description="Fracture risk of the level between L3 and L4: the compressive disc force over the compressive strength of the weaker adjacent vertebral body (scaled with the occupant as an area), 0 in tension; 1 where the force reaches that strength" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="L4_L5.risk" valueReference="281" description="Fracture risk of the level between L4 and L5: the compressive disc force over the compressive strength of the weaker adjacent vertebral body (scaled with the occupant as an area), 0 in tension; 1 where the force reaches that strength" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="L5_S1.risk" valueReference="282" description="Fracture risk of the level between L5 and S1 (pelvis): the compressive disc force over the compressive strength of the weaker adjacent vertebral body (scaled with the occupant as an area), 0 in tension; 1 where the force reaches that strength" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="risk_max" valueReference="283" description="Running maximum of the levels' fracture risks over the levels and time. Co-Simulation: located inside every step, as DRI_max. Model Exchange: over the accepted integrator steps' end points" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="risk_level" valueReference="284" description="Index (0 = Head_C1 ... 24 = L5_S1) of the level that set risk_max, as a floating-point whole number; -1 while no level has been in compression" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="DRI_injury_probability" valueReference="285" description="Probability of spinal injury at DRI_max, the log-normal risk curve through 5 % at DRI = 18 that the studies use" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="cushion.indicator_contact" valueReference="286" description="Event indicator of the cushion with cushion.separation: its compression (m), zero where the pelvis lands or leaves it; 1 when separation is off" causality="local" variability="continuous" initial="calculated" declaredType="Compression"/>
    <Float64 name="cushion.indicator_force" valueReference="287" description="Event indicator of the cushion with cushion.separation: its force before the clamp at zero, k*delta + c*rate [+ k_bottom*max(0, delta - bottom_out)] (N), zero where it stops pushing; 1 when separation is off" causality="local" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="cushion.indicator_bottom_out" valueReference="288" description="Event indicator of the cushion with cushion.bottoming: compression minus cushion.bottom_out (m), zero where it bottoms out; 1 when bottoming is off" causality="local" variability="continuous" initial="calculated" declaredType="Compression"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="1" dependencies="143 144"/>
    <Output valueReference="2" dependencies="144 145"/>
    <Output valueReference="3" dependencies="145 146"/>
    <Output valueReference="4" dependencies="146 147"/>
    <Output valueReference="5" dependencies="147 148"/>
    <Output valueReference="6" dependencies="148 149"/>
    <Output valueReference="7" dependencies="149 150"/>
    <Output valueReference="8" dependencies="150 151"/>
    <Output valueReference="9" dependencies="151 152"/>
    <Output valueReference="10" dependencies="152 153"/>
    <Output valueReference="11" dependencies="153 154"/>
    <Output valueReference="12" dependencies="154 155"/>
    <Output valueReference="13" dependencies="155 156"/>
    <Output valueReference="14" dependencies="156 157"/>
    <Output valueReference="15" dependencies="157 158"/>
    <Output valueReference="16" dependencies="158 159"/>
    <Output valueReference="17" dependencies="159 160"/>
    <Output valueReference="18" dependencies="160 161"/>
    <Output valueReference="19" dependencies="161 162"/>
    <Output valueReference="20" dependencies="162 163"/>
    <Output valueReference="21" dependencies="163 164"/>
    <Output valueReference="22" dependencies="164 165"/>
    <Output valueReference="23" dependencies="165 166"/>
    <Output valueReference="24" dependencies="166 167"/>
    <Output valueReference="25" dependencies="167 168"/>
    <Output valueReference="26" dependencies="143 144 169 170"/>
    <Output valueReference="27" dependencies="144 145 170 171"/>
    <Output valueReference="28" dependencies="145 146 171 172"/>
    <Output valueReference="29" dependencies="146 147 172 173"/>
    <Output valueReference="30" dependencies="147 148 173 174"/>
    <Output valueReference="31" dependencies="148 149 174 175"/>
    <Output valueReference="32" dependencies="149 150 175 176"/>
    <Output valueReference="33" dependencies="150 151 176 177"/>
    <Output valueReference="34" dependencies="151 152 177 178"/>
    <Output valueReference="35" dependencies="152 153 178 179"/>
    <Output valueReference="36" dependencies="153 154 179 180"/>
    <Output valueReference="37" dependencies="154 155 180 181"/>
    <Output valueReference="38" dependencies="155 156 181 182"/>
    <Output valueReference="39" dependencies="156 157 182 183"/>
    <Output valueReference="40" dependencies="157 158 183 184"/>
    <Output valueReference="41" dependencies="158 159 184 185"/>
    <Output valueReference="42" dependencies="159 160 185 186"/>
    <Output valueReference="43" dependencies="160 161 186 187"/>
    <Output valueReference="44" dependencies="161 162 187 188"/>
    <Output valueReference="45" dependencies="162 163 188 189"/>
    <Output valueReference="46" dependencies="163 164 189 190"/>
    <Output valueReference="47" dependencies="164 165 190 191"/>
    <Output valueReference="48" dependencies="165 166 191 192"/>
    <Output valueReference="49" dependencies="166 167 192 193"/>
    <Output valueReference="50" dependencies="167 168 193 194"/>
    <Output valueReference="51" dependencies="143 144 169 170"/>
    <Output valueReference="52" dependencies="143 144 145 169 170 171"/>
    <Output valueReference="53" dependencies="144 145 146 170 171 172"/>
    <Output valueReference="54" dependencies="145 146 147 171 172 173"/>
    <Output valueReference="55" dependencies="146 147 148 172 173 174"/>
    <Output valueReference="56" dependencies="147 148 149 173 174 175"/>
    <Output valueReference="57" dependencies="148 149 150 174 175 176"/>
    <Output valueReference="58" dependencies="149 150 151 175 176 177"/>
    <Output valueReference="59" dependencies="150 151 152 176 177 178"/>
    <Output valueReference="60" dependencies="151 152 153 177 178 179"/>
    <Output valueReference="61" dependencies="152 153 154 178 179 180"/>
    <Output valueReference="62" dependencies="153 154 155 179 180 181"/>
    <Output valueReference="63" dependencies="154 155 156 180 181 182"/>
    <Output valueReference="64" dependencies="155 156 157 181 182 183"/>
    <Output valueReference="65" dependencies="156 157 158 182 183 184"/>
    <Output valueReference="66" dependencies="157 158 159 183 184 185"/>
    <Output valueReference="67" dependencies="158 159 160 184 185 186"/>
    <Output valueReference="68" dependencies="159 160 161 185 186 187"/>
    <Output valueReference="69" dependencies="160 161 162 186 187 188"/>
    <Output valueReference="70" dependencies="161 162 163 187 188 189"/>
    <Output valueReference="71" dependencies="162 163 164 188 189 190"/>
    <Output valueReference="72" dependencies="163 164 165 189 190 191"/>
    <Output valueReference="73" dependencies="164 165 166 190 191 192"/>
    <Output valueReference="74" dependencies="165 166 167 191 192 193"/>
    <Output valueReference="75" dependencies="166 167 168 192 193 194"/>
    <Output valueReference="76" dependencies="0 167 168 193 194"/>
    <Output valueReference="77" dependencies="0 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194"/>
    <Output valueReference="78" dependencies="143 144 169 170"/>
    <Output valueReference="79" dependencies="195"/>
    <Output valueReference="80" dependencies="195"/>
    <Output valueReference="81" dependencies="168"/>
    <Output valueReference="257" dependencies="168 194"/>
    <Output valueReference="258" dependencies="143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194"/>
    <Output valueReference="259" dependencies="143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194"/>
    <Output valueReference="260" dependencies="143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194"/>
    <Output valueReference="261" dependencies="143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194"/>
    <Output valueReference="262" dependencies="143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194"/>
    <Output valueReference="263" dependencies="143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194"/>
    <Output valueReference="264" dependencies="143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194"/>
    <Output valueReference="265" dependencies="143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194"/>
    <Output valueReference="266" dependencies="143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194"/>
    <Output valueReference="267" dependencies="143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194"/>
    <Output valueReference="268" dependencies="143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194"/>
    <Output valueReference="269" dependencies="143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194"/>
    <Output valueReference="270" dependencies="143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194"/>
    <Output valueReference="271" dependencies="143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194"/>
    <Output valueReference="272" dependencies="143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194"/>
    <Output valueReference="273" dependencies="143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194"/>
    <Output valueReference="274" dependencies="143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194"/>
    <Output valueReference="275" dependencies="143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194"/>
    <Output valueReference="276" dependencies="143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194"/>
    <Output valueReference="277" dependencies="143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194"/>
    <Output valueReference="278" dependencies="143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194"/>
    <Output valueReference="279" dependencies="143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194"/>
    <Output valueReference="280" dependencies="143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194"/>
    <Output valueReference="281" dependencies="143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194"/>
    <Output valueReference="282" dependencies="143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194"/>
    <Output valueReference="283" dependencies="143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194"/>
    <Output valueReference="284" dependencies="143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194"/>
    <Output valueReference="285" dependencies="195"/>
    <ContinuousStateDerivative valueReference="197" dependencies="169"/>
    <ContinuousStateDerivative valueReference="198" dependencies="170"/>
    <ContinuousStateDerivative valueReference="199" dependencies="171"/>
    <ContinuousStateDerivative valueReference="200" dependencies="172"/>
    <ContinuousStateDerivative valueReference="201" dependencies="173"/>
    <ContinuousStateDerivative valueReference="202" dependencies="174"/>
    <ContinuousStateDerivative valueReference="203" dependencies="175"/>
    <ContinuousStateDerivative valueReference="204" dependencies="176"/>
    <ContinuousStateDerivative valueReference="205" dependencies="177"/>
    <ContinuousStateDerivative valueReference="206" dependencies="178"/>
    <ContinuousStateDerivative valueReference="207" dependencies="179"/>
    <ContinuousStateDerivative valueReference="208" dependencies="180"/>
    <ContinuousStateDerivative valueReference="209" dependencies="181"/>
    <ContinuousStateDerivative valueReference="210" dependencies="182"/>
    <ContinuousStateDerivative valueReference="211" dependencies="183"/>
    <ContinuousStateDerivative valueReference="212" dependencies="184"/>
    <ContinuousStateDerivative valueReference="213" dependencies="185"/>
    <ContinuousStateDerivative valueReference="214" dependencies="186"/>
    <ContinuousStateDerivative valueReference="215" dependencies="187"/>
    <ContinuousStateDerivative valueReference="216" dependencies="188"/>
    <ContinuousStateDerivative valueReference="217" dependencies="189"/>
    <ContinuousStateDerivative valueReference="218" dependencies="190"/>
    <ContinuousStateDerivative valueReference="219" dependencies="191"/>
    <ContinuousStateDerivative valueReference="220" dependencies="192"/>
    <ContinuousStateDerivative valueReference="221" dependencies="193"/>
    <ContinuousStateDerivative valueReference="222" dependencies="194"/>
    <ContinuousStateDerivative valueReference="223" dependencies="0 143 144 169 170"/>
    <ContinuousStateDerivative valueReference="224" dependencies="0 143 144 145 169 170 171"/>
    <ContinuousStateDerivative valueReference="225" dependencies="0 144 145 146 170 171 172"/>
    <ContinuousStateDerivative valueReference="226" dependencies="0 145 146 147 171 172 173"/>
    <ContinuousStateDerivative valueReference="227" dependencies="0 146 147 148 172 173 174"/>
    <ContinuousStateDerivative valueReference="228" dependencies="0 147 148 149 173 174 175"/>
    <ContinuousStateDerivative valueReference="229" dependencies="0 148 149 150 174 175 176"/>
    <ContinuousStateDerivative valueReference="230" dependencies="0 149 150 151 175 176 177"/>
    <ContinuousStateDerivative valueReference="231" dependencies="0 150 151 152 176 177 178"/>
    <ContinuousStateDerivative valueReference="232" dependencies="0 151 152 153 177 178 179"/>
    <ContinuousStateDerivative valueReference="233" dependencies="0 152 153 154 178 179 180"/>
    <ContinuousStateDerivative valueReference="234" dependencies="0 153 154 155 179 180 181"/>
    <ContinuousStateDerivative valueReference="235" dependencies="0 154 155 156 180 181 182"/>
    <ContinuousStateDerivative valueReference="236" dependencies="0 155 156 157 181 182 183"/>
    <ContinuousStateDerivative valueReference="237" dependencies="0 156 157 158 182 183 184"/>
    <ContinuousStateDerivative valueReference="238" dependencies="0 157 158 159 183 184 185"/>
    <ContinuousStateDerivative valueReference="239" dependencies="0 158 159 160 184 185 186"/>
    <ContinuousStateDerivative valueReference="240" dependencies="0 159 160 161 185 186 187"/>
    <ContinuousStateDerivative valueReference="241" dependencies="0 160 161 162 186 187 188"/>
    <ContinuousStateDerivative valueReference="242" dependencies="0 161 162 163 187 188 189"/>
    <ContinuousStateDerivative valueReference="243" dependencies="0 162 163 164 188 189 190"/>
    <ContinuousStateDerivative valueReference="244" dependencies="0 163 164 165 189 190 191"/>
    <ContinuousStateDerivative valueReference="245" dependencies="0 164 165 166 190 191 192"/>
    <ContinuousStateDerivative valueReference="246" dependencies="0 165 166 167 191 192 193"/>
    <ContinuousStateDerivative valueReference="247" dependencies="0 166 167 168 192 193 194"/>
    <ContinuousStateDerivative valueReference="248" dependencies="0 167 168 193 194"/>
    <ContinuousStateDerivative valueReference="249" dependencies="196"/>
    <ContinuousStateDerivative valueReference="250" dependencies="0 195 196"/>
    <InitialUnknown valueReference="1" dependencies="82 107 142 252"/>
    <InitialUnknown valueReference="2" dependencies="83 107 108 142 252"/>
    <InitialUnknown valueReference="3" dependencies="84 107 108 109 142 252"/>
    <InitialUnknown valueReference="4" dependencies="85 107 108 109 110 142 252"/>
    <InitialUnknown valueReference="5" dependencies="86 107 108 109 110 111 142 252"/>
    <InitialUnknown valueReference="6" dependencies="87 107 108 109 110 111 112 142 252"/>
    <InitialUnknown valueReference="7" dependencies="88 107 108 109 110 111 112 113 142 252"/>
    <InitialUnknown valueReference="8" dependencies="89 107 108 109 110 111 112 113 114 142 252"/>
    <InitialUnknown valueReference="9" dependencies="90 107 108 109 110 111 112 113 114 115 142 252"/>
    <InitialUnknown valueReference="10" dependencies="91 107 108 109 110 111 112 113 114 115 116 142 252"/>
    <InitialUnknown valueReference="11" dependencies="92 107 108 109 110 111 112 113 114 115 116 117 142 252"/>
    <InitialUnknown valueReference="12" dependencies="93 107 108 109 110 111 112 113 114 115 116 117 118 142 252"/>
    <InitialUnknown valueReference="13" dependencies="94 107 108 109 110 111 112 113 114 115 116 117 118 119 142 252"/>
    <InitialUnknown valueReference="14" dependencies="95 107 108 109 110 111 112 113 114 115 116 117 118 119 120 142 252"/>
    <InitialUnknown valueReference="15" dependencies="96 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 142 252"/>
    <InitialUnknown valueReference="16" dependencies="97 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 142 252"/>
    <InitialUnknown valueReference="17" dependencies="98 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 142 252"/>
    <InitialUnknown valueReference="18" dependencies="99 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 142 252"/>
    <InitialUnknown valueReference="19" dependencies="100 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 142 252"/>
    <InitialUnknown valueReference="20" dependencies="101 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 142 252"/>
    <InitialUnknown valueReference="21" dependencies="102 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 142 252"/>
    <InitialUnknown valueReference="22" dependencies="103 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 142 252"/>
    <InitialUnknown valueReference="23" dependencies="104 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 142 252"/>
    <InitialUnknown valueReference="24" dependencies="105 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 142 252"/>
    <InitialUnknown valueReference="25" dependencies="106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 142 252"/>
    <InitialUnknown valueReference="26" dependencies="107 142 252"/>
    <InitialUnknown valueReference="27" dependencies="107 108 142 252"/>
    <InitialUnknown valueReference="28" dependencies="107 108 109 142 252"/>
    <InitialUnknown valueReference="29" dependencies="107 108 109 110 142 252"/>
    <InitialUnknown valueReference="30" dependencies="107 108 109 110 111 142 252"/>
    <InitialUnknown valueReference="31" dependencies="107 108 109 110 111 112 142 252"/>
    <InitialUnknown valueReference="32" dependencies="107 108 109 110 111 112 113 142 252"/>
    <InitialUnknown valueReference="33" dependencies="107 108 109 110 111 112 113 114 142 252"/>
    <InitialUnknown valueReference="34" dependencies="107 108 109 110 111 112 113 114 115 142 252"/>
    <InitialUnknown valueReference="35" dependencies="107 108 109 110 111 112 113 114 115 116 142 252"/>
    <InitialUnknown valueReference="36" dependencies="107 108 109 110 111 112 113 114 115 116 117 142 252"/>
    <InitialUnknown valueReference="37" dependencies="107 108 109 110 111 112 113 114 115 116 117 118 142 252"/>
    <InitialUnknown valueReference="38" dependencies="107 108 109 110 111 112 113 114 115 116 117 118 119 142 252"/>
    <InitialUnknown valueReference="39" dependencies="107 108 109 110 111 112 113 114 115 116 117 118 119 120 142 252"/>
    <InitialUnknown valueReference="40" dependencies="107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 142 252"/>
    <InitialUnknown valueReference="41" dependencies="107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 142 252"/>
    <InitialUnknown valueReference="42" dependencies="107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 142 252"/>
    <InitialUnknown valueReference="43" dependencies="107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 142 252"/>
    <InitialUnknown valueReference="44" dependencies="107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 142 252"/>
    <InitialUnknown valueReference="45" dependencies="107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 142 252"/>
    <InitialUnknown valueReference="46" dependencies="107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 142 252"/>
    <InitialUnknown valueReference="47" dependencies="107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 142 252"/>
    <InitialUnknown valueReference="48" dependencies="107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 142 252"/>
    <InitialUnknown valueReference="49" dependencies="107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 142 252"/>
    <InitialUnknown valueReference="50" dependencies="107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 142 252"/>
    <InitialUnknown valueReference="51" dependencies=""/>
    <InitialUnknown valueReference="52" dependencies=""/>
    <InitialUnknown valueReference="53" dependencies=""/>
    <InitialUnknown valueReference="54" dependencies=""/>
    <InitialUnknown valueReference="55" dependencies=""/>
    <InitialUnknown valueReference="56" dependencies=""/>
    <InitialUnknown valueReference="57" dependencies=""/>
    <InitialUnknown valueReference="58" dependencies=""/>
    <InitialUnknown valueReference="59" dependencies=""/>
    <InitialUnknown valueReference="60" dependencies=""/>
    <InitialUnknown valueReference="61" dependencies=""/>
    <InitialUnknown valueReference="62" dependencies=""/>
    <InitialUnknown valueReference="63" dependencies=""/>
    <InitialUnknown valueReference="64" dependencies=""/>
    <InitialUnknown valueReference="65" dependencies=""/>
    <InitialUnknown valueReference="66" dependencies=""/>
    <InitialUnknown valueReference="67" dependencies=""/>
    <InitialUnknown valueReference="68" dependencies=""/>
    <InitialUnknown valueReference="69" dependencies=""/>
    <InitialUnknown valueReference="70" dependencies=""/>
    <InitialUnknown valueReference="71" dependencies=""/>
    <InitialUnknown valueReference="72" dependencies=""/>
    <InitialUnknown valueReference="73" dependencies=""/>
    <InitialUnknown valueReference="74" dependencies=""/>
    <InitialUnknown valueReference="75" dependencies=""/>
    <InitialUnknown valueReference="76" dependencies="0 132 139 252"/>
    <InitialUnknown valueReference="77" dependencies="0 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 139 142 252"/>
    <InitialUnknown valueReference="78" dependencies=""/>
    <InitialUnknown valueReference="79" dependencies=""/>
    <InitialUnknown valueReference="80" dependencies=""/>
    <InitialUnknown valueReference="81" dependencies="107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 139 140 142 252"/>
    <InitialUnknown valueReference="143" dependencies="82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 139 140 142 252"/>
    <InitialUnknown valueReference="144" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 139 140 142 252"/>
    <InitialUnknown valueReference="145" dependencies="84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 139 140 142 252"/>
    <InitialUnknown valueReference="146" dependencies="85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 139 140 142 252"/>
    <InitialUnknown valueReference="147" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 139 140 142 252"/>
    <InitialUnknown valueReference="148" dependencies="87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 139 140 142 252"/>
    <InitialUnknown valueReference="149" dependencies="88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 139 140 142 252"/>
    <InitialUnknown valueReference="150" dependencies="89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 139 140 142 252"/>
    <InitialUnknown valueReference="151" dependencies="90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 139 140 142 252"/>
    <InitialUnknown valueReference="152" dependencies="91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 139 140 142 252"/>
    <InitialUnknown valueReference="153" dependencies="92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 139 140 142 252"/>
    <InitialUnknown valueReference="154" dependencies="93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 139 140 142 252"/>
    <InitialUnknown valueReference="155" dependencies="94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 139 140 142 252"/>
    <InitialUnknown valueReference="156" dependencies="95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 139 140 142 252"/>
    <InitialUnknown valueReference="157" dependencies="96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 139 140 142 252"/>
    <InitialUnknown valueReference="158" dependencies="97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 139 140 142 252"/>
    <InitialUnknown valueReference="159" dependencies="98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 139 140 142 252"/>
    <InitialUnknown valueReference="160" dependencies="99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 139 140 142 252"/>
    <InitialUnknown valueReference="161" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 139 140 142 252"/>
    <InitialUnknown valueReference="162" dependencies="101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 139 140 142 252"/>
    <InitialUnknown valueReference="163" dependencies="102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 139 140 142 252"/>
    <InitialUnknown valueReference="164" dependencies="103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 139 140 142 252"/>
    <InitialUnknown valueReference="165" dependencies="104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 139 140 142 252"/>
    <InitialUnknown valueReference="166" dependencies="105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 139 140 142 252"/>
    <InitialUnknown valueReference="167" dependencies="106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 139 140 142 252"/>
    <InitialUnknown valueReference="168" dependencies="107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 139 140 142 252"/>
    <InitialUnknown valueReference="169" dependencies=""/>
    <InitialUnknown valueReference="170" dependencies=""/>
    <InitialUnknown valueReference="171" dependencies=""/>
    <InitialUnknown valueReference="172" dependencies=""/>
    <InitialUnknown valueReference="173" dependencies=""/>
    <InitialUnknown valueReference="174" dependencies=""/>
    <InitialUnknown valueReference="175" dependencies=""/>
    <InitialUnknown valueReference="176" dependencies=""/>
    <InitialUnknown valueReference="177" dependencies=""/>
    <InitialUnknown valueReference="178" dependencies=""/>
    <InitialUnknown valueReference="179" dependencies=""/>
    <InitialUnknown valueReference="180" dependencies=""/>
    <InitialUnknown valueReference="181" dependencies=""/>
    <InitialUnknown valueReference="182" dependencies=""/>
    <InitialUnknown valueReference="183" dependencies=""/>
    <InitialUnknown valueReference="184" dependencies=""/>
    <InitialUnknown valueReference="185" dependencies=""/>
    <InitialUnknown valueReference="186" dependencies=""/>
    <InitialUnknown valueReference="187" dependencies=""/>
    <InitialUnknown valueReference="188" dependencies=""/>
    <InitialUnknown valueReference="189" dependencies=""/>
    <InitialUnknown valueReference="190" dependencies=""/>
    <InitialUnknown valueReference="191" dependencies=""/>
    <InitialUnknown valueReference="192" dependencies=""/>
    <InitialUnknown valueReference="193" dependencies=""/>
    <InitialUnknown valueReference="194" dependencies=""/>
    <InitialUnknown valueReference="195" dependencies=""/>
    <InitialUnknown valueReference="196" dependencies=""/>
    <InitialUnknown valueReference="197" dependencies=""/>
    <InitialUnknown valueReference="198" dependencies=""/>
    <InitialUnknown valueReference="199" dependencies=""/>
    <InitialUnknown valueReference="200" dependencies=""/>
    <InitialUnknown valueReference="201" dependencies=""/>
    <InitialUnknown valueReference="202" dependencies=""/>
    <InitialUnknown valueReference="203" dependencies=""/>
    <InitialUnknown valueReference="204" dependencies=""/>
    <InitialUnknown valueReference="205" dependencies=""/>
    <InitialUnknown valueReference="206" dependencies=""/>
    <InitialUnknown valueReference="207" dependencies=""/>
    <InitialUnknown valueReference="208" dependencies=""/>
    <InitialUnknown valueReference="209" dependencies=""/>
    <InitialUnknown valueReference="210" dependencies=""/>
    <InitialUnknown valueReference="211" dependencies=""/>
    <InitialUnknown valueReference="212" dependencies=""/>
    <InitialUnknown valueReference="213" dependencies=""/>
    <InitialUnknown valueReference="214" dependencies=""/>
    <InitialUnknown valueReference="215" dependencies=""/>
    <InitialUnknown valueReference="216" dependencies=""/>
    <InitialUnknown valueReference="217" dependencies=""/>
    <InitialUnknown valueReference="218" dependencies=""/>
    <InitialUnknown valueReference="219" dependencies=""/>
    <InitialUnknown valueReference="220" dependencies=""/>
    <InitialUnknown valueReference="221" dependencies=""/>
    <InitialUnknown valueReference="222" dependencies=""/>
    <InitialUnknown valueReference="223" dependencies="0"/>
    <InitialUnknown valueReference="224" dependencies="0"/>
    <InitialUnknown valueReference="225" dependencies="0"/>
    <InitialUnknown valueReference="226" dependencies="0"/>
    <InitialUnknown valueReference="227" dependencies="0"/>
    <InitialUnknown valueReference="228" dependencies="0"/>
    <InitialUnknown valueReference="229" dependencies="0"/>
    <InitialUnknown valueReference="230" dependencies="0"/>
    <InitialUnknown valueReference="231" dependencies="0"/>
    <InitialUnknown valueReference="232" dependencies="0"/>
    <InitialUnknown valueReference="233" dependencies="0"/>
    <InitialUnknown valueReference="234" dependencies="0"/>
    <InitialUnknown valueReference="235" dependencies="0"/>
    <InitialUnknown valueReference="236" dependencies="0"/>
    <InitialUnknown valueReference="237" dependencies="0"/>
    <InitialUnknown valueReference="238" dependencies="0"/>
    <InitialUnknown valueReference="239" dependencies="0"/>
    <InitialUnknown valueReference="240" dependencies="0"/>
    <InitialUnknown valueReference="241" dependencies="0"/>
    <InitialUnknown valueReference="242" dependencies="0"/>
    <InitialUnknown valueReference="243" dependencies="0"/>
    <InitialUnknown valueReference="244" dependencies="0"/>
    <InitialUnknown valueReference="245" dependencies="0"/>
    <InitialUnknown valueReference="246" dependencies="0"/>
    <InitialUnknown valueReference="247" dependencies="0"/>
    <InitialUnknown valueReference="248" dependencies="0 139"/>
    <InitialUnknown valueReference="249" dependencies=""/>
    <InitialUnknown valueReference="250" dependencies="0"/>
    <InitialUnknown valueReference="257" dependencies="107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 139 142 252"/>
    <InitialUnknown valueReference="258" dependencies="107 142 252"/>
    <InitialUnknown valueReference="259" dependencies="107 108 142 252"/>
    <InitialUnknown valueReference="260" dependencies="107 108 109 142 252"/>
    <InitialUnknown valueReference="261" dependencies="107 108 109 110 142 252"/>
    <InitialUnknown valueReference="262" dependencies="107 108 109 110 111 142 252"/>
    <InitialUnknown valueReference="263" dependencies="107 108 109 110 111 112 142 252"/>
    <InitialUnknown valueReference="264" dependencies="107 108 109 110 111 112 113 142 252"/>
    <InitialUnknown valueReference="265" dependencies="107 108 109 110 111 112 113 114 142 252"/>
    <InitialUnknown valueReference="266" dependencies="107 108 109 110 111 112 113 114 115 142 252"/>
    <InitialUnknown valueReference="267" dependencies="107 108 109 110 111 112 113 114 115 116 142 252"/>
    <InitialUnknown valueReference="268" dependencies="107 108 109 110 111 112 113 114 115 116 117 142 252"/>
    <InitialUnknown valueReference="269" dependencies="107 108 109 110 111 112 113 114 115 116 117 118 142 252"/>
    <InitialUnknown valueReference="270" dependencies="107 108 109 110 111 112 113 114 115 116 117 118 119 142 252"/>
    <InitialUnknown valueReference="271" dependencies="107 108 109 110 111 112 113 114 115 116 117 118 119 120 142 252"/>
    <InitialUnknown valueReference="272" dependencies="107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 142 252"/>
    <InitialUnknown valueReference="273" dependencies="107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 142 252"/>
    <InitialUnknown valueReference="274" dependencies="107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 142 252"/>
    <InitialUnknown valueReference="275" dependencies="107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 142 252"/>
    <InitialUnknown valueReference="276" dependencies="107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 142 252"/>
    <InitialUnknown valueReference="277" dependencies="107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 142 252"/>
    <InitialUnknown valueReference="278" dependencies="107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 142 252"/>
    <InitialUnknown valueReference="279" dependencies="107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 142 252"/>
    <InitialUnknown valueReference="280" dependencies="107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 142 252"/>
    <InitialUnknown valueReference="281" dependencies="107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 142 252"/>
    <InitialUnknown valueReference="282" dependencies="107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 142 252"/>
    <InitialUnknown valueReference="283" dependencies="107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 142 252"/>
    <InitialUnknown valueReference="284" dependencies="142"/>
    <InitialUnknown valueReference="285" dependencies=""/>
    <EventIndicator valueReference="286"/>
    <EventIndicator valueReference="287"/>
    <EventIndicator valueReference="288"/>
  </ModelStructure>
</fmiModelDescription>
