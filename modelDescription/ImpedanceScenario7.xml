<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="ImpedanceScenario7" guid="{95627d83-1b26-5cdc-a026-4ac12f131e51}" description="The paper's section 5 as a source (7 DOF): desired trajectory, time-varying desired impedance and external force, each a function of time (parameters named like the scenario file's keys)" author="The tank-impedance developers" version="0.1.0" copyright="Copyright (c) 2026 The tank-impedance developers" license="MIT OR Apache-2.0" generationTool="tank-impedance 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="ImpedanceScenario7" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1"/>
    </Unit>
    <Unit name="N.m/rad">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="ForceKind" description="External force profile">
      <Enumeration>
        <Item name="none" value="1" description="No external force (free motion)"/>
        <Item name="step" value="2" description="force.magnitude from force.time on"/>
        <Item name="random" value="3" description="Band-limited random force, RMS force.magnitude, up to force.bandwidth"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Calls that return fmi2Error or fmi2Fatal, and why"/>
    <Category name="logStatusWarning" description="Calls that return fmi2Warning or fmi2Discard, and why"/>
    <Category name="logEvents" description="Lifecycle: instantiation, initialization, reset, state save and restore"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="100.0" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="trajectory.amplitude" valueReference="0" description="x_d = amplitude sin(omega t)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.omega" valueReference="1" description="x_d = amplitude sin(omega t)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="-1000000000000000.0" max="1000000000000000.0" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="impedance.Lambda.constant" valueReference="2" description="Lambda_d(t) = constant + amplitude sin(omega t), every diagonal entry: constant part (eq. 22)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="impedance.Lambda.amplitude" valueReference="3" description="Lambda_d(t) = constant + amplitude sin(omega t), every diagonal entry: amplitude" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="impedance.Lambda.omega" valueReference="4" description="Lambda_d(t) = constant + amplitude sin(omega t), every diagonal entry: angular frequency" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="-1000000000000000.0" max="1000000000000000.0" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="impedance.D.constant" valueReference="5" description="D_d(t) = constant + amplitude sin(omega t), every diagonal entry: constant part (eq. 22)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0.0" max="1000000000000000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="impedance.D.amplitude" valueReference="6" description="D_d(t) = constant + amplitude sin(omega t), every diagonal entry: amplitude" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.6"/>
    </ScalarVariable>
    <ScalarVariable name="impedance.D.omega" valueReference="7" description="D_d(t) = constant + amplitude sin(omega t), every diagonal entry: angular frequency" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="-1000000000000000.0" max="1000000000000000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="impedance.K.constant" valueReference="8" description="K_d(t) = constant + amplitude sin(omega t), every diagonal entry: constant part (eq. 22)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="0.0" max="1000000000000000.0" start="12.0"/>
    </ScalarVariable>
    <ScalarVariable name="impedance.K.amplitude" valueReference="9" description="K_d(t) = constant + amplitude sin(omega t), every diagonal entry: amplitude" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="impedance.K.omega" valueReference="10" description="K_d(t) = constant + amplitude sin(omega t), every diagonal entry: angular frequency" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="-1000000000000000.0" max="1000000000000000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="force.kind" valueReference="11" description="External force profile: none, step or random" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="ForceKind" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="force.magnitude" valueReference="12" description="Step height, or RMS of the random force" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0.0" max="1000000000000000.0" start="5.0"/>
    </ScalarVariable>
    <ScalarVariable name="force.time" valueReference="13" description="Step time" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" max="1000000000000000.0" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="force.bandwidth" valueReference="14" description="Upper band edge of the random force" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" min="-1000000000000000.0" max="1000000000000000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="force.seed" valueReference="15" description="Seed of the random force (reproducible bit for bit)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="force.components" valueReference="16" description="Number of sinusoids per axis in the random force" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" start="64"/>
    </ScalarVariable>
    <ScalarVariable name="x_d[1]" valueReference="17" description="Desired position (axis 1)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="x_d[2]" valueReference="18" description="Desired position (axis 2)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="x_d[3]" valueReference="19" description="Desired position (axis 3)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="x_d[4]" valueReference="20" description="Desired position (axis 4)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="x_d[5]" valueReference="21" description="Desired position (axis 5)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="x_d[6]" valueReference="22" description="Desired position (axis 6)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="x_d[7]" valueReference="23" description="Desired position (axis 7)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="v_d[1]" valueReference="24" description="Desired velocity (axis 1)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_d[2]" valueReference="25" description="Desired velocity (axis 2)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_d[3]" valueReference="26" description="Desired velocity (axis 3)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_d[4]" valueReference="27" description="Desired velocity (axis 4)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_d[5]" valueReference="28" description="Desired velocity (axis 5)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_d[6]" valueReference="29" description="Desired velocity (axis 6)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_d[7]" valueReference="30" description="Desired velocity (axis 7)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="a_d[1]" valueReference="31" description="Desired acceleration (axis 1)" causality="output" variability="continuous">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="a_d[2]" valueReference="32" description="Desired acceleration (axis 2)" causality="output" variability="continuous">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="a_d[3]" valueReference="33" description="Desired acceleration (axis 3)" causality="output" variability="continuous">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="a_d[4]" valueReference="34" description="Desired acceleration (axis 4)" causality="output" variability="continuous">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="a_d[5]" valueReference="35" description="Desired acceleration (axis 5)" causality="output" variability="continuous">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="a_d[6]" valueReference="36" description="Desired acceleration (axis 6)" causality="output" variability="continuous">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="a_d[7]" valueReference="37" description="Desired acceleration (axis 7)" causality="output" variability="continuous">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_d[1,1]" valueReference="38" description="Desired inertia Lambda_c + Lambda_v, for plots (row 1, column 1)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_d[1,2]" valueReference="39" description="Desired inertia Lambda_c + Lambda_v, for plots (row 1, column 2)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_d[1,3]" valueReference="40" description="Desired inertia Lambda_c + Lambda_v, for plots (row 1, column 3)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_d[1,4]" valueReference="41" description="Desired inertia Lambda_c + Lambda_v, for plots (row 1, column 4)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_d[1,5]" valueReference="42" description="Desired inertia Lambda_c + Lambda_v, for plots (row 1, column 5)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_d[1,6]" valueReference="43" description="Desired inertia Lambda_c + Lambda_v, for plots (row 1, column 6)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_d[1,7]" valueReference="44" description="Desired inertia Lambda_c + Lambda_v, for plots (row 1, column 7)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_d[2,1]" valueReference="45" description="Desired inertia Lambda_c + Lambda_v, for plots (row 2, column 1)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_d[2,2]" valueReference="46" description="Desired inertia Lambda_c + Lambda_v, for plots (row 2, column 2)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_d[2,3]" valueReference="47" description="Desired inertia Lambda_c + Lambda_v, for plots (row 2, column 3)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_d[2,4]" valueReference="48" description="Desired inertia Lambda_c + Lambda_v, for plots (row 2, column 4)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_d[2,5]" valueReference="49" description="Desired inertia Lambda_c + Lambda_v, for plots (row 2, column 5)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_d[2,6]" valueReference="50" description="Desired inertia Lambda_c + Lambda_v, for plots (row 2, column 6)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_d[2,7]" valueReference="51" description="Desired inertia Lambda_c + Lambda_v, for plots (row 2, column 7)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_d[3,1]" valueReference="52" description="Desired inertia Lambda_c + Lambda_v, for plots (row 3, column 1)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_d[3,2]" valueReference="53" description="Desired inertia Lambda_c + Lambda_v, for plots (row 3, column 2)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_d[3,3]" valueReference="54" description="Desired inertia Lambda_c + Lambda_v, for plots (row 3, column 3)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_d[3,4]" valueReference="55" description="Desired inertia Lambda_c + Lambda_v, for plots (row 3, column 4)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_d[3,5]" valueReference="56" description="Desired inertia Lambda_c + Lambda_v, for plots (row 3, column 5)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_d[3,6]" valueReference="57" description="Desired inertia Lambda_c + Lambda_v, for plots (row 3, column 6)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_d[3,7]" valueReference="58" description="Desired inertia Lambda_c + Lambda_v, for plots (row 3, column 7)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_d[4,1]" valueReference="59" description="Desired inertia Lambda_c + Lambda_v, for plots (row 4, column 1)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_d[4,2]" valueReference="60" description="Desired inertia Lambda_c + Lambda_v, for plots (row 4, column 2)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_d[4,3]" valueReference="61" description="Desired inertia Lambda_c + Lambda_v, for plots (row 4, column 3)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_d[4,4]" valueReference="62" description="Desired inertia Lambda_c + Lambda_v, for plots (row 4, column 4)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_d[4,5]" valueReference="63" description="Desired inertia Lambda_c + Lambda_v, for plots (row 4, column 5)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_d[4,6]" valueReference="64" description="Desired inertia Lambda_c + Lambda_v, for plots (row 4, column 6)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_d[4,7]" valueReference="65" description="Desired inertia Lambda_c + Lambda_v, for plots (row 4, column 7)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_d[5,1]" valueReference="66" description="Desired inertia Lambda_c + Lambda_v, for plots (row 5, column 1)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_d[5,2]" valueReference="67" description="Desired inertia Lambda_c + Lambda_v, for plots (row 5, column 2)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_d[5,3]" valueReference="68" description="Desired inertia Lambda_c + Lambda_v, for plots (row 5, column 3)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_d[5,4]" valueReference="69" description="Desired inertia Lambda_c + Lambda_v, for plots (row 5, column 4)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_d[5,5]" valueReference="70" description="Desired inertia Lambda_c + Lambda_v, for plots (row 5, column 5)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_d[5,6]" valueReference="71" description="Desired inertia Lambda_c + Lambda_v, for plots (row 5, column 6)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_d[5,7]" valueReference="72" description="Desired inertia Lambda_c + Lambda_v, for plots (row 5, column 7)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_d[6,1]" valueReference="73" description="Desired inertia Lambda_c + Lambda_v, for plots (row 6, column 1)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_d[6,2]" valueReference="74" description="Desired inertia Lambda_c + Lambda_v, for plots (row 6, column 2)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_d[6,3]" valueReference="75" description="Desired inertia Lambda_c + Lambda_v, for plots (row 6, column 3)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_d[6,4]" valueReference="76" description="Desired inertia Lambda_c + Lambda_v, for plots (row 6, column 4)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_d[6,5]" valueReference="77" description="Desired inertia Lambda_c + Lambda_v, for plots (row 6, column 5)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_d[6,6]" valueReference="78" description="Desired inertia Lambda_c + Lambda_v, for plots (row 6, column 6)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_d[6,7]" valueReference="79" description="Desired inertia Lambda_c + Lambda_v, for plots (row 6, column 7)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_d[7,1]" valueReference="80" description="Desired inertia Lambda_c + Lambda_v, for plots (row 7, column 1)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_d[7,2]" valueReference="81" description="Desired inertia Lambda_c + Lambda_v, for plots (row 7, column 2)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_d[7,3]" valueReference="82" description="Desired inertia Lambda_c + Lambda_v, for plots (row 7, column 3)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_d[7,4]" valueReference="83" description="Desired inertia Lambda_c + Lambda_v, for plots (row 7, column 4)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_d[7,5]" valueReference="84" description="Desired inertia Lambda_c + Lambda_v, for plots (row 7, column 5)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_d[7,6]" valueReference="85" description="Desired inertia Lambda_c + Lambda_v, for plots (row 7, column 6)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_d[7,7]" valueReference="86" description="Desired inertia Lambda_c + Lambda_v, for plots (row 7, column 7)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="D_d[1,1]" valueReference="87" description="Desired damping D_c + D_v, for plots (row 1, column 1)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_d[1,2]" valueReference="88" description="Desired damping D_c + D_v, for plots (row 1, column 2)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_d[1,3]" valueReference="89" description="Desired damping D_c + D_v, for plots (row 1, column 3)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_d[1,4]" valueReference="90" description="Desired damping D_c + D_v, for plots (row 1, column 4)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_d[1,5]" valueReference="91" description="Desired damping D_c + D_v, for plots (row 1, column 5)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_d[1,6]" valueReference="92" description="Desired damping D_c + D_v, for plots (row 1, column 6)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_d[1,7]" valueReference="93" description="Desired damping D_c + D_v, for plots (row 1, column 7)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_d[2,1]" valueReference="94" description="Desired damping D_c + D_v, for plots (row 2, column 1)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_d[2,2]" valueReference="95" description="Desired damping D_c + D_v, for plots (row 2, column 2)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_d[2,3]" valueReference="96" description="Desired damping D_c + D_v, for plots (row 2, column 3)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_d[2,4]" valueReference="97" description="Desired damping D_c + D_v, for plots (row 2, column 4)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_d[2,5]" valueReference="98" description="Desired damping D_c + D_v, for plots (row 2, column 5)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_d[2,6]" valueReference="99" description="Desired damping D_c + D_v, for plots (row 2, column 6)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_d[2,7]" valueReference="100" description="Desired damping D_c + D_v, for plots (row 2, column 7)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_d[3,1]" valueReference="101" description="Desired damping D_c + D_v, for plots (row 3, column 1)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_d[3,2]" valueReference="102" description="Desired damping D_c + D_v, for plots (row 3, column 2)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_d[3,3]" valueReference="103" description="Desired damping D_c + D_v, for plots (row 3, column 3)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_d[3,4]" valueReference="104" description="Desired damping D_c + D_v, for plots (row 3, column 4)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_d[3,5]" valueReference="105" description="Desired damping D_c + D_v, for plots (row 3, column 5)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_d[3,6]" valueReference="106" description="Desired damping D_c + D_v, for plots (row 3, column 6)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_d[3,7]" valueReference="107" description="Desired damping D_c + D_v, for plots (row 3, column 7)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_d[4,1]" valueReference="108" description="Desired damping D_c + D_v, for plots (row 4, column 1)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_d[4,2]" valueReference="109" description="Desired damping D_c + D_v, for plots (row 4, column 2)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_d[4,3]" valueReference="110" description="Desired damping D_c + D_v, for plots (row 4, column 3)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_d[4,4]" valueReference="111" description="Desired damping D_c + D_v, for plots (row 4, column 4)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_d[4,5]" valueReference="112" description="Desired damping D_c + D_v, for plots (row 4, column 5)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_d[4,6]" valueReference="113" description="Desired damping D_c + D_v, for plots (row 4, column 6)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_d[4,7]" valueReference="114" description="Desired damping D_c + D_v, for plots (row 4, column 7)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_d[5,1]" valueReference="115" description="Desired damping D_c + D_v, for plots (row 5, column 1)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_d[5,2]" valueReference="116" description="Desired damping D_c + D_v, for plots (row 5, column 2)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_d[5,3]" valueReference="117" description="Desired damping D_c + D_v, for plots (row 5, column 3)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_d[5,4]" valueReference="118" description="Desired damping D_c + D_v, for plots (row 5, column 4)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_d[5,5]" valueReference="119" description="Desired damping D_c + D_v, for plots (row 5, column 5)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_d[5,6]" valueReference="120" description="Desired damping D_c + D_v, for plots (row 5, column 6)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_d[5,7]" valueReference="121" description="Desired damping D_c + D_v, for plots (row 5, column 7)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_d[6,1]" valueReference="122" description="Desired damping D_c + D_v, for plots (row 6, column 1)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_d[6,2]" valueReference="123" description="Desired damping D_c + D_v, for plots (row 6, column 2)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_d[6,3]" valueReference="124" description="Desired damping D_c + D_v, for plots (row 6, column 3)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_d[6,4]" valueReference="125" description="Desired damping D_c + D_v, for plots (row 6, column 4)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_d[6,5]" valueReference="126" description="Desired damping D_c + D_v, for plots (row 6, column 5)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_d[6,6]" valueReference="127" description="Desired damping D_c + D_v, for plots (row 6, column 6)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_d[6,7]" valueReference="128" description="Desired damping D_c + D_v, for plots (row 6, column 7)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_d[7,1]" valueReference="129" description="Desired damping D_c + D_v, for plots (row 7, column 1)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_d[7,2]" valueReference="130" description="Desired damping D_c + D_v, for plots (row 7, column 2)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_d[7,3]" valueReference="131" description="Desired damping D_c + D_v, for plots (row 7, column 3)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_d[7,4]" valueReference="132" description="Desired damping D_c + D_v, for plots (row 7, column 4)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_d[7,5]" valueReference="133" description="Desired damping D_c + D_v, for plots (row 7, column 5)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_d[7,6]" valueReference="134" description="Desired damping D_c + D_v, for plots (row 7, column 6)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_d[7,7]" valueReference="135" description="Desired damping D_c + D_v, for plots (row 7, column 7)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_d[1,1]" valueReference="136" description="Desired stiffness K_c + K_v, for plots (row 1, column 1)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_d[1,2]" valueReference="137" description="Desired stiffness K_c + K_v, for plots (row 1, column 2)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_d[1,3]" valueReference="138" description="Desired stiffness K_c + K_v, for plots (row 1, column 3)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_d[1,4]" valueReference="139" description="Desired stiffness K_c + K_v, for plots (row 1, column 4)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_d[1,5]" valueReference="140" description="Desired stiffness K_c + K_v, for plots (row 1, column 5)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_d[1,6]" valueReference="141" description="Desired stiffness K_c + K_v, for plots (row 1, column 6)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_d[1,7]" valueReference="142" description="Desired stiffness K_c + K_v, for plots (row 1, column 7)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_d[2,1]" valueReference="143" description="Desired stiffness K_c + K_v, for plots (row 2, column 1)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_d[2,2]" valueReference="144" description="Desired stiffness K_c + K_v, for plots (row 2, column 2)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_d[2,3]" valueReference="145" description="Desired stiffness K_c + K_v, for plots (row 2, column 3)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_d[2,4]" valueReference="146" description="Desired stiffness K_c + K_v, for plots (row 2, column 4)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_d[2,5]" valueReference="147" description="Desired stiffness K_c + K_v, for plots (row 2, column 5)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_d[2,6]" valueReference="148" description="Desired stiffness K_c + K_v, for plots (row 2, column 6)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_d[2,7]" valueReference="149" description="Desired stiffness K_c + K_v, for plots (row 2, column 7)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_d[3,1]" valueReference="150" description="Desired stiffness K_c + K_v, for plots (row 3, column 1)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_d[3,2]" valueReference="151" description="Desired stiffness K_c + K_v, for plots (row 3, column 2)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_d[3,3]" valueReference="152" description="Desired stiffness K_c + K_v, for plots (row 3, column 3)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_d[3,4]" valueReference="153" description="Desired stiffness K_c + K_v, for plots (row 3, column 4)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_d[3,5]" valueReference="154" description="Desired stiffness K_c + K_v, for plots (row 3, column 5)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_d[3,6]" valueReference="155" description="Desired stiffness K_c + K_v, for plots (row 3, column 6)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_d[3,7]" valueReference="156" description="Desired stiffness K_c + K_v, for plots (row 3, column 7)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_d[4,1]" valueReference="157" description="Desired stiffness K_c + K_v, for plots (row 4, column 1)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_d[4,2]" valueReference="158" description="Desired stiffness K_c + K_v, for plots (row 4, column 2)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_d[4,3]" valueReference="159" description="Desired stiffness K_c + K_v, for plots (row 4, column 3)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_d[4,4]" valueReference="160" description="Desired stiffness K_c + K_v, for plots (row 4, column 4)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_d[4,5]" valueReference="161" description="Desired stiffness K_c + K_v, for plots (row 4, column 5)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_d[4,6]" valueReference="162" description="Desired stiffness K_c + K_v, for plots (row 4, column 6)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_d[4,7]" valueReference="163" description="Desired stiffness K_c + K_v, for plots (row 4, column 7)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_d[5,1]" valueReference="164" description="Desired stiffness K_c + K_v, for plots (row 5, column 1)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_d[5,2]" valueReference="165" description="Desired stiffness K_c + K_v, for plots (row 5, column 2)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_d[5,3]" valueReference="166" description="Desired stiffness K_c + K_v, for plots (row 5, column 3)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_d[5,4]" valueReference="167" description="Desired stiffness K_c + K_v, for plots (row 5, column 4)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_d[5,5]" valueReference="168" description="Desired stiffness K_c + K_v, for plots (row 5, column 5)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_d[5,6]" valueReference="169" description="Desired stiffness K_c + K_v, for plots (row 5, column 6)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_d[5,7]" valueReference="170" description="Desired stiffness K_c + K_v, for plots (row 5, column 7)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_d[6,1]" valueReference="171" description="Desired stiffness K_c + K_v, for plots (row 6, column 1)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_d[6,2]" valueReference="172" description="Desired stiffness K_c + K_v, for plots (row 6, column 2)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_d[6,3]" valueReference="173" description="Desired stiffness K_c + K_v, for plots (row 6, column 3)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_d[6,4]" valueReference="174" description="Desired stiffness K_c + K_v, for plots (row 6, column 4)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_d[6,5]" valueReference="175" description="Desired stiffness K_c + K_v, for plots (row 6, column 5)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_d[6,6]" valueReference="176" description="Desired stiffness K_c + K_v, for plots (row 6, column 6)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_d[6,7]" valueReference="177" description="Desired stiffness K_c + K_v, for plots (row 6, column 7)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_d[7,1]" valueReference="178" description="Desired stiffness K_c + K_v, for plots (row 7, column 1)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_d[7,2]" valueReference="179" description="Desired stiffness K_c + K_v, for plots (row 7, column 2)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_d[7,3]" valueReference="180" description="Desired stiffness K_c + K_v, for plots (row 7, column 3)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_d[7,4]" valueReference="181" description="Desired stiffness K_c + K_v, for plots (row 7, column 4)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_d[7,5]" valueReference="182" description="Desired stiffness K_c + K_v, for plots (row 7, column 5)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_d[7,6]" valueReference="183" description="Desired stiffness K_c + K_v, for plots (row 7, column 6)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_d[7,7]" valueReference="184" description="Desired stiffness K_c + K_v, for plots (row 7, column 7)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="F_ext[1]" valueReference="185" description="External force (axis 1)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="F_ext[2]" valueReference="186" description="External force (axis 2)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="F_ext[3]" valueReference="187" description="External force (axis 3)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="F_ext[4]" valueReference="188" description="External force (axis 4)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="F_ext[5]" valueReference="189" description="External force (axis 5)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="F_ext[6]" valueReference="190" description="External force (axis 6)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="F_ext[7]" valueReference="191" description="External force (axis 7)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[1,1]" valueReference="192" description="Time-varying part of the desired inertia (connect to the controller's Lambda_v) (row 1, column 1)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[1,2]" valueReference="193" description="Time-varying part of the desired inertia (connect to the controller's Lambda_v) (row 1, column 2)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[1,3]" valueReference="194" description="Time-varying part of the desired inertia (connect to the controller's Lambda_v) (row 1, column 3)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[1,4]" valueReference="195" description="Time-varying part of the desired inertia (connect to the controller's Lambda_v) (row 1, column 4)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[1,5]" valueReference="196" description="Time-varying part of the desired inertia (connect to the controller's Lambda_v) (row 1, column 5)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[1,6]" valueReference="197" description="Time-varying part of the desired inertia (connect to the controller's Lambda_v) (row 1, column 6)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[1,7]" valueReference="198" description="Time-varying part of the desired inertia (connect to the controller's Lambda_v) (row 1, column 7)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[2,1]" valueReference="199" description="Time-varying part of the desired inertia (connect to the controller's Lambda_v) (row 2, column 1)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[2,2]" valueReference="200" description="Time-varying part of the desired inertia (connect to the controller's Lambda_v) (row 2, column 2)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[2,3]" valueReference="201" description="Time-varying part of the desired inertia (connect to the controller's Lambda_v) (row 2, column 3)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[2,4]" valueReference="202" description="Time-varying part of the desired inertia (connect to the controller's Lambda_v) (row 2, column 4)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[2,5]" valueReference="203" description="Time-varying part of the desired inertia (connect to the controller's Lambda_v) (row 2, column 5)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[2,6]" valueReference="204" description="Time-varying part of the desired inertia (connect to the controller's Lambda_v) (row 2, column 6)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[2,7]" valueReference="205" description="Time-varying part of the desired inertia (connect to the controller's Lambda_v) (row 2, column 7)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[3,1]" valueReference="206" description="Time-varying part of the desired inertia (connect to the controller's Lambda_v) (row 3, column 1)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[3,2]" valueReference="207" description="Time-varying part of the desired inertia (connect to the controller's Lambda_v) (row 3, column 2)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[3,3]" valueReference="208" description="Time-varying part of the desired inertia (connect to the controller's Lambda_v) (row 3, column 3)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[3,4]" valueReference="209" description="Time-varying part of the desired inertia (connect to the controller's Lambda_v) (row 3, column 4)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[3,5]" valueReference="210" description="Time-varying part of the desired inertia (connect to the controller's Lambda_v) (row 3, column 5)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[3,6]" valueReference="211" description="Time-varying part of the desired inertia (connect to the controller's Lambda_v) (row 3, column 6)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[3,7]" valueReference="212" description="Time-varying part of the desired inertia (connect to the controller's Lambda_v) (row 3, column 7)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[4,1]" valueReference="213" description="Time-varying part of the desired inertia (connect to the controller's Lambda_v) (row 4, column 1)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[4,2]" valueReference="214" description="Time-varying part of the desired inertia (connect to the controller's Lambda_v) (row 4, column 2)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[4,3]" valueReference="215" description="Time-varying part of the desired inertia (connect to the controller's Lambda_v) (row 4, column 3)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[4,4]" valueReference="216" description="Time-varying part of the desired inertia (connect to the controller's Lambda_v) (row 4, column 4)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[4,5]" valueReference="217" description="Time-varying part of the desired inertia (connect to the controller's Lambda_v) (row 4, column 5)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[4,6]" valueReference="218" description="Time-varying part of the desired inertia (connect to the controller's Lambda_v) (row 4, column 6)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[4,7]" valueReference="219" description="Time-varying part of the desired inertia (connect to the controller's Lambda_v) (row 4, column 7)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[5,1]" valueReference="220" description="Time-varying part of the desired inertia (connect to the controller's Lambda_v) (row 5, column 1)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[5,2]" valueReference="221" description="Time-varying part of the desired inertia (connect to the controller's Lambda_v) (row 5, column 2)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[5,3]" valueReference="222" description="Time-varying part of the desired inertia (connect to the controller's Lambda_v) (row 5, column 3)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[5,4]" valueReference="223" description="Time-varying part of the desired inertia (connect to the controller's Lambda_v) (row 5, column 4)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[5,5]" valueReference="224" description="Time-varying part of the desired inertia (connect to the controller's Lambda_v) (row 5, column 5)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[5,6]" valueReference="225" description="Time-varying part of the desired inertia (connect to the controller's Lambda_v) (row 5, column 6)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[5,7]" valueReference="226" description="Time-varying part of the desired inertia (connect to the controller's Lambda_v) (row 5, column 7)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[6,1]" valueReference="227" description="Time-varying part of the desired inertia (connect to the controller's Lambda_v) (row 6, column 1)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[6,2]" valueReference="228" description="Time-varying part of the desired inertia (connect to the controller's Lambda_v) (row 6, column 2)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[6,3]" valueReference="229" description="Time-varying part of the desired inertia (connect to the controller's Lambda_v) (row 6, column 3)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[6,4]" valueReference="230" description="Time-varying part of the desired inertia (connect to the controller's Lambda_v) (row 6, column 4)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[6,5]" valueReference="231" description="Time-varying part of the desired inertia (connect to the controller's Lambda_v) (row 6, column 5)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[6,6]" valueReference="232" description="Time-varying part of the desired inertia (connect to the controller's Lambda_v) (row 6, column 6)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[6,7]" valueReference="233" description="Time-varying part of the desired inertia (connect to the controller's Lambda_v) (row 6, column 7)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[7,1]" valueReference="234" description="Time-varying part of the desired inertia (connect to the controller's Lambda_v) (row 7, column 1)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[7,2]" valueReference="235" description="Time-varying part of the desired inertia (connect to the controller's Lambda_v) (row 7, column 2)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[7,3]" valueReference="236" description="Time-varying part of the desired inertia (connect to the controller's Lambda_v) (row 7, column 3)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[7,4]" valueReference="237" description="Time-varying part of the desired inertia (connect to the controller's Lambda_v) (row 7, column 4)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[7,5]" valueReference="238" description="Time-varying part of the desired inertia (connect to the controller's Lambda_v) (row 7, column 5)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[7,6]" valueReference="239" description="Time-varying part of the desired inertia (connect to the controller's Lambda_v) (row 7, column 6)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[7,7]" valueReference="240" description="Time-varying part of the desired inertia (connect to the controller's Lambda_v) (row 7, column 7)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[1,1]" valueReference="241" description="Time-varying part of the desired damping (connect to the controller's D_v) (row 1, column 1)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[1,2]" valueReference="242" description="Time-varying part of the desired damping (connect to the controller's D_v) (row 1, column 2)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[1,3]" valueReference="243" description="Time-varying part of the desired damping (connect to the controller's D_v) (row 1, column 3)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[1,4]" valueReference="244" description="Time-varying part of the desired damping (connect to the controller's D_v) (row 1, column 4)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[1,5]" valueReference="245" description="Time-varying part of the desired damping (connect to the controller's D_v) (row 1, column 5)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[1,6]" valueReference="246" description="Time-varying part of the desired damping (connect to the controller's D_v) (row 1, column 6)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[1,7]" valueReference="247" description="Time-varying part of the desired damping (connect to the controller's D_v) (row 1, column 7)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[2,1]" valueReference="248" description="Time-varying part of the desired damping (connect to the controller's D_v) (row 2, column 1)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[2,2]" valueReference="249" description="Time-varying part of the desired damping (connect to the controller's D_v) (row 2, column 2)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[2,3]" valueReference="250" description="Time-varying part of the desired damping (connect to the controller's D_v) (row 2, column 3)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[2,4]" valueReference="251" description="Time-varying part of the desired damping (connect to the controller's D_v) (row 2, column 4)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[2,5]" valueReference="252" description="Time-varying part of the desired damping (connect to the controller's D_v) (row 2, column 5)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[2,6]" valueReference="253" description="Time-varying part of the desired damping (connect to the controller's D_v) (row 2, column 6)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[2,7]" valueReference="254" description="Time-varying part of the desired damping (connect to the controller's D_v) (row 2, column 7)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[3,1]" valueReference="255" description="Time-varying part of the desired damping (connect to the controller's D_v) (row 3, column 1)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[3,2]" valueReference="256" description="Time-varying part of the desired damping (connect to the controller's D_v) (row 3, column 2)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[3,3]" valueReference="257" description="Time-varying part of the desired damping (connect to the controller's D_v) (row 3, column 3)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[3,4]" valueReference="258" description="Time-varying part of the desired damping (connect to the controller's D_v) (row 3, column 4)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[3,5]" valueReference="259" description="Time-varying part of the desired damping (connect to the controller's D_v) (row 3, column 5)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[3,6]" valueReference="260" description="Time-varying part of the desired damping (connect to the controller's D_v) (row 3, column 6)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[3,7]" valueReference="261" description="Time-varying part of the desired damping (connect to the controller's D_v) (row 3, column 7)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[4,1]" valueReference="262" description="Time-varying part of the desired damping (connect to the controller's D_v) (row 4, column 1)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[4,2]" valueReference="263" description="Time-varying part of the desired damping (connect to the controller's D_v) (row 4, column 2)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[4,3]" valueReference="264" description="Time-varying part of the desired damping (connect to the controller's D_v) (row 4, column 3)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[4,4]" valueReference="265" description="Time-varying part of the desired damping (connect to the controller's D_v) (row 4, column 4)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[4,5]" valueReference="266" description="Time-varying part of the desired damping (connect to the controller's D_v) (row 4, column 5)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[4,6]" valueReference="267" description="Time-varying part of the desired damping (connect to the controller's D_v) (row 4, column 6)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[4,7]" valueReference="268" description="Time-varying part of the desired damping (connect to the controller's D_v) (row 4, column 7)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[5,1]" valueReference="269" description="Time-varying part of the desired damping (connect to the controller's D_v) (row 5, column 1)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[5,2]" valueReference="270" description="Time-varying part of the desired damping (connect to the controller's D_v) (row 5, column 2)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[5,3]" valueReference="271" description="Time-varying part of the desired damping (connect to the controller's D_v) (row 5, column 3)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[5,4]" valueReference="272" description="Time-varying part of the desired damping (connect to the controller's D_v) (row 5, column 4)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[5,5]" valueReference="273" description="Time-varying part of the desired damping (connect to the controller's D_v) (row 5, column 5)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[5,6]" valueReference="274" description="Time-varying part of the desired damping (connect to the controller's D_v) (row 5, column 6)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[5,7]" valueReference="275" description="Time-varying part of the desired damping (connect to the controller's D_v) (row 5, column 7)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[6,1]" valueReference="276" description="Time-varying part of the desired damping (connect to the controller's D_v) (row 6, column 1)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[6,2]" valueReference="277" description="Time-varying part of the desired damping (connect to the controller's D_v) (row 6, column 2)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[6,3]" valueReference="278" description="Time-varying part of the desired damping (connect to the controller's D_v) (row 6, column 3)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[6,4]" valueReference="279" description="Time-varying part of the desired damping (connect to the controller's D_v) (row 6, column 4)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[6,5]" valueReference="280" description="Time-varying part of the desired damping (connect to the controller's D_v) (row 6, column 5)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[6,6]" valueReference="281" description="Time-varying part of the desired damping (connect to the controller's D_v) (row 6, column 6)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[6,7]" valueReference="282" description="Time-varying part of the desired damping (connect to the controller's D_v) (row 6, column 7)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[7,1]" valueReference="283" description="Time-varying part of the desired damping (connect to the controller's D_v) (row 7, column 1)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[7,2]" valueReference="284" description="Time-varying part of the desired damping (connect to the controller's D_v) (row 7, column 2)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[7,3]" valueReference="285" description="Time-varying part of the desired damping (connect to the controller's D_v) (row 7, column 3)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[7,4]" valueReference="286" description="Time-varying part of the desired damping (connect to the controller's D_v) (row 7, column 4)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[7,5]" valueReference="287" description="Time-varying part of the desired damping (connect to the controller's D_v) (row 7, column 5)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[7,6]" valueReference="288" description="Time-varying part of the desired damping (connect to the controller's D_v) (row 7, column 6)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[7,7]" valueReference="289" description="Time-varying part of the desired damping (connect to the controller's D_v) (row 7, column 7)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[1,1]" valueReference="290" description="Time-varying part of the desired stiffness (connect to the controller's K_v) (row 1, column 1)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[1,2]" valueReference="291" description="Time-varying part of the desired stiffness (connect to the controller's K_v) (row 1, column 2)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[1,3]" valueReference="292" description="Time-varying part of the desired stiffness (connect to the controller's K_v) (row 1, column 3)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[1,4]" valueReference="293" description="Time-varying part of the desired stiffness (connect to the controller's K_v) (row 1, column 4)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[1,5]" valueReference="294" description="Time-varying part of the desired stiffness (connect to the controller's K_v) (row 1, column 5)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[1,6]" valueReference="295" description="Time-varying part of the desired stiffness (connect to the controller's K_v) (row 1, column 6)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[1,7]" valueReference="296" description="Time-varying part of the desired stiffness (connect to the controller's K_v) (row 1, column 7)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[2,1]" valueReference="297" description="Time-varying part of the desired stiffness (connect to the controller's K_v) (row 2, column 1)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[2,2]" valueReference="298" description="Time-varying part of the desired stiffness (connect to the controller's K_v) (row 2, column 2)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[2,3]" valueReference="299" description="Time-varying part of the desired stiffness (connect to the controller's K_v) (row 2, column 3)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[2,4]" valueReference="300" description="Time-varying part of the desired stiffness (connect to the controller's K_v) (row 2, column 4)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[2,5]" valueReference="301" description="Time-varying part of the desired stiffness (connect to the controller's K_v) (row 2, column 5)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[2,6]" valueReference="302" description="Time-varying part of the desired stiffness (connect to the controller's K_v) (row 2, column 6)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[2,7]" valueReference="303" description="Time-varying part of the desired stiffness (connect to the controller's K_v) (row 2, column 7)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[3,1]" valueReference="304" description="Time-varying part of the desired stiffness (connect to the controller's K_v) (row 3, column 1)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[3,2]" valueReference="305" description="Time-varying part of the desired stiffness (connect to the controller's K_v) (row 3, column 2)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[3,3]" valueReference="306" description="Time-varying part of the desired stiffness (connect to the controller's K_v) (row 3, column 3)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[3,4]" valueReference="307" description="Time-varying part of the desired stiffness (connect to the controller's K_v) (row 3, column 4)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[3,5]" valueReference="308" description="Time-varying part of the desired stiffness (connect to the controller's K_v) (row 3, column 5)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[3,6]" valueReference="309" description="Time-varying part of the desired stiffness (connect to the controller's K_v) (row 3, column 6)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[3,7]" valueReference="310" description="Time-varying part of the desired stiffness (connect to the controller's K_v) (row 3, column 7)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[4,1]" valueReference="311" description="Time-varying part of the desired stiffness (connect to the controller's K_v) (row 4, column 1)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[4,2]" valueReference="312" description="Time-varying part of the desired stiffness (connect to the controller's K_v) (row 4, column 2)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[4,3]" valueReference="313" description="Time-varying part of the desired stiffness (connect to the controller's K_v) (row 4, column 3)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[4,4]" valueReference="314" description="Time-varying part of the desired stiffness (connect to the controller's K_v) (row 4, column 4)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[4,5]" valueReference="315" description="Time-varying part of the desired stiffness (connect to the controller's K_v) (row 4, column 5)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[4,6]" valueReference="316" description="Time-varying part of the desired stiffness (connect to the controller's K_v) (row 4, column 6)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[4,7]" valueReference="317" description="Time-varying part of the desired stiffness (connect to the controller's K_v) (row 4, column 7)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[5,1]" valueReference="318" description="Time-varying part of the desired stiffness (connect to the controller's K_v) (row 5, column 1)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[5,2]" valueReference="319" description="Time-varying part of the desired stiffness (connect to the controller's K_v) (row 5, column 2)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[5,3]" valueReference="320" description="Time-varying part of the desired stiffness (connect to the controller's K_v) (row 5, column 3)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[5,4]" valueReference="321" description="Time-varying part of the desired stiffness (connect to the controller's K_v) (row 5, column 4)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[5,5]" valueReference="322" description="Time-varying part of the desired stiffness (connect to the controller's K_v) (row 5, column 5)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[5,6]" valueReference="323" description="Time-varying part of the desired stiffness (connect to the controller's K_v) (row 5, column 6)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[5,7]" valueReference="324" description="Time-varying part of the desired stiffness (connect to the controller's K_v) (row 5, column 7)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[6,1]" valueReference="325" description="Time-varying part of the desired stiffness (connect to the controller's K_v) (row 6, column 1)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[6,2]" valueReference="326" description="Time-varying part of the desired stiffness (connect to the controller's K_v) (row 6, column 2)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[6,3]" valueReference="327" description="Time-varying part of the desired stiffness (connect to the controller's K_v) (row 6, column 3)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[6,4]" valueReference="328" description="Time-varying part of the desired stiffness (connect to the controller's K_v) (row 6, column 4)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[6,5]" valueReference="329" description="Time-varying part of the desired stiffness (connect to the controller's K_v) (row 6, column 5)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[6,6]" valueReference="330" description="Time-varying part of the desired stiffness (connect to the controller's K_v) (row 6, column 6)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[6,7]" valueReference="331" description="Time-varying part of the desired stiffness (connect to the controller's K_v) (row 6, column 7)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[7,1]" valueReference="332" description="Time-varying part of the desired stiffness (connect to the controller's K_v) (row 7, column 1)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[7,2]" valueReference="333" description="Time-varying part of the desired stiffness (connect to the controller's K_v) (row 7, column 2)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[7,3]" valueReference="334" description="Time-varying part of the desired stiffness (connect to the controller's K_v) (row 7, column 3)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[7,4]" valueReference="335" description="Time-varying part of the desired stiffness (connect to the controller's K_v) (row 7, column 4)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[7,5]" valueReference="336" description="Time-varying part of the desired stiffness (connect to the controller's K_v) (row 7, column 5)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[7,6]" valueReference="337" description="Time-varying part of the desired stiffness (connect to the controller's K_v) (row 7, column 6)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[7,7]" valueReference="338" description="Time-varying part of the desired stiffness (connect to the controller's K_v) (row 7, column 7)" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="force.kind_code" valueReference="339" description="External force profile as an Integer, for importers without Enumerations: 1 = none, 2 = step, 3 = random; 0 uses force.kind" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="3" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.goal_offset" valueReference="340" description="A new goal at runtime: from trajectory.goal_time on, x_d is offset by this (a jump of the reference)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.goal_time" valueReference="341" description="When x_d jumps by trajectory.goal_offset" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.offset[1]" valueReference="342" description="Centre of axis i's sinusoid (a joint's pose, a circle's centre) (axis 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.offset[2]" valueReference="343" description="Centre of axis i's sinusoid (a joint's pose, a circle's centre) (axis 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.offset[3]" valueReference="344" description="Centre of axis i's sinusoid (a joint's pose, a circle's centre) (axis 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.offset[4]" valueReference="345" description="Centre of axis i's sinusoid (a joint's pose, a circle's centre) (axis 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.offset[5]" valueReference="346" description="Centre of axis i's sinusoid (a joint's pose, a circle's centre) (axis 5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.offset[6]" valueReference="347" description="Centre of axis i's sinusoid (a joint's pose, a circle's centre) (axis 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.offset[7]" valueReference="348" description="Centre of axis i's sinusoid (a joint's pose, a circle's centre) (axis 7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.scale[1]" valueReference="349" description="Axis i's amplitude as a fraction of trajectory.amplitude (0: no sinusoid) (axis 1)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.scale[2]" valueReference="350" description="Axis i's amplitude as a fraction of trajectory.amplitude (0: no sinusoid) (axis 2)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.scale[3]" valueReference="351" description="Axis i's amplitude as a fraction of trajectory.amplitude (0: no sinusoid) (axis 3)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.scale[4]" valueReference="352" description="Axis i's amplitude as a fraction of trajectory.amplitude (0: no sinusoid) (axis 4)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.scale[5]" valueReference="353" description="Axis i's amplitude as a fraction of trajectory.amplitude (0: no sinusoid) (axis 5)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.scale[6]" valueReference="354" description="Axis i's amplitude as a fraction of trajectory.amplitude (0: no sinusoid) (axis 6)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.scale[7]" valueReference="355" description="Axis i's amplitude as a fraction of trajectory.amplitude (0: no sinusoid) (axis 7)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.phase[1]" valueReference="356" description="Phase of axis i's sinusoid: amplitude sin(omega_i t + phase_i) (axis 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.phase[2]" valueReference="357" description="Phase of axis i's sinusoid: amplitude sin(omega_i t + phase_i) (axis 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.phase[3]" valueReference="358" description="Phase of axis i's sinusoid: amplitude sin(omega_i t + phase_i) (axis 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.phase[4]" valueReference="359" description="Phase of axis i's sinusoid: amplitude sin(omega_i t + phase_i) (axis 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.phase[5]" valueReference="360" description="Phase of axis i's sinusoid: amplitude sin(omega_i t + phase_i) (axis 5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.phase[6]" valueReference="361" description="Phase of axis i's sinusoid: amplitude sin(omega_i t + phase_i) (axis 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.phase[7]" valueReference="362" description="Phase of axis i's sinusoid: amplitude sin(omega_i t + phase_i) (axis 7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.omega_step" valueReference="363" description="Axis i (from 0) runs at omega_i = trajectory.omega + i trajectory.omega_step" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.shift[1]" valueReference="364" description="A smooth move of axis i's centre by this, over trajectory.shift_duration from trajectory.shift_time (a quintic blend: no jump) (axis 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.shift[2]" valueReference="365" description="A smooth move of axis i's centre by this, over trajectory.shift_duration from trajectory.shift_time (a quintic blend: no jump) (axis 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.shift[3]" valueReference="366" description="A smooth move of axis i's centre by this, over trajectory.shift_duration from trajectory.shift_time (a quintic blend: no jump) (axis 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.shift[4]" valueReference="367" description="A smooth move of axis i's centre by this, over trajectory.shift_duration from trajectory.shift_time (a quintic blend: no jump) (axis 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.shift[5]" valueReference="368" description="A smooth move of axis i's centre by this, over trajectory.shift_duration from trajectory.shift_time (a quintic blend: no jump) (axis 5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.shift[6]" valueReference="369" description="A smooth move of axis i's centre by this, over trajectory.shift_duration from trajectory.shift_time (a quintic blend: no jump) (axis 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.shift[7]" valueReference="370" description="A smooth move of axis i's centre by this, over trajectory.shift_duration from trajectory.shift_time (a quintic blend: no jump) (axis 7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.shift_time" valueReference="371" description="When the move by trajectory.shift starts" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.shift_duration" valueReference="372" description="How long the move by trajectory.shift takes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-6" max="1000000000000000.0" start="1.0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
      <Unknown index="77" dependencies=""/>
      <Unknown index="78" dependencies=""/>
      <Unknown index="79" dependencies=""/>
      <Unknown index="80" dependencies=""/>
      <Unknown index="81" dependencies=""/>
      <Unknown index="82" dependencies=""/>
      <Unknown index="83" dependencies=""/>
      <Unknown index="84" dependencies=""/>
      <Unknown index="85" dependencies=""/>
      <Unknown index="86" dependencies=""/>
      <Unknown index="87" dependencies=""/>
      <Unknown index="88" dependencies=""/>
      <Unknown index="89" dependencies=""/>
      <Unknown index="90" dependencies=""/>
      <Unknown index="91" dependencies=""/>
      <Unknown index="92" dependencies=""/>
      <Unknown index="93" dependencies=""/>
      <Unknown index="94" dependencies=""/>
      <Unknown index="95" dependencies=""/>
      <Unknown index="96" dependencies=""/>
      <Unknown index="97" dependencies=""/>
      <Unknown index="98" dependencies=""/>
      <Unknown index="99" dependencies=""/>
      <Unknown index="100" dependencies=""/>
      <Unknown index="101" dependencies=""/>
      <Unknown index="102" dependencies=""/>
      <Unknown index="103" dependencies=""/>
      <Unknown index="104" dependencies=""/>
      <Unknown index="105" dependencies=""/>
      <Unknown index="106" dependencies=""/>
      <Unknown index="107" dependencies=""/>
      <Unknown index="108" dependencies=""/>
      <Unknown index="109" dependencies=""/>
      <Unknown index="110" dependencies=""/>
      <Unknown index="111" dependencies=""/>
      <Unknown index="112" dependencies=""/>
      <Unknown index="113" dependencies=""/>
      <Unknown index="114" dependencies=""/>
      <Unknown index="115" dependencies=""/>
      <Unknown index="116" dependencies=""/>
      <Unknown index="117" dependencies=""/>
      <Unknown index="118" dependencies=""/>
      <Unknown index="119" dependencies=""/>
      <Unknown index="120" dependencies=""/>
      <Unknown index="121" dependencies=""/>
      <Unknown index="122" dependencies=""/>
      <Unknown index="123" dependencies=""/>
      <Unknown index="124" dependencies=""/>
      <Unknown index="125" dependencies=""/>
      <Unknown index="126" dependencies=""/>
      <Unknown index="127" dependencies=""/>
      <Unknown index="128" dependencies=""/>
      <Unknown index="129" dependencies=""/>
      <Unknown index="130" dependencies=""/>
      <Unknown index="131" dependencies=""/>
      <Unknown index="132" dependencies=""/>
      <Unknown index="133" dependencies=""/>
      <Unknown index="134" dependencies=""/>
      <Unknown index="135" dependencies=""/>
      <Unknown index="136" dependencies=""/>
      <Unknown index="137" dependencies=""/>
      <Unknown index="138" dependencies=""/>
      <Unknown index="139" dependencies=""/>
      <Unknown index="140" dependencies=""/>
      <Unknown index="141" dependencies=""/>
      <Unknown index="142" dependencies=""/>
      <Unknown index="143" dependencies=""/>
      <Unknown index="144" dependencies=""/>
      <Unknown index="145" dependencies=""/>
      <Unknown index="146" dependencies=""/>
      <Unknown index="147" dependencies=""/>
      <Unknown index="148" dependencies=""/>
      <Unknown index="149" dependencies=""/>
      <Unknown index="150" dependencies=""/>
      <Unknown index="151" dependencies=""/>
      <Unknown index="152" dependencies=""/>
      <Unknown index="153" dependencies=""/>
      <Unknown index="154" dependencies=""/>
      <Unknown index="155" dependencies=""/>
      <Unknown index="156" dependencies=""/>
      <Unknown index="157" dependencies=""/>
      <Unknown index="158" dependencies=""/>
      <Unknown index="159" dependencies=""/>
      <Unknown index="160" dependencies=""/>
      <Unknown index="161" dependencies=""/>
      <Unknown index="162" dependencies=""/>
      <Unknown index="163" dependencies=""/>
      <Unknown index="164" dependencies=""/>
      <Unknown index="165" dependencies=""/>
      <Unknown index="166" dependencies=""/>
      <Unknown index="167" dependencies=""/>
      <Unknown index="168" dependencies=""/>
      <Unknown index="169" dependencies=""/>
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
      <Unknown index="224" dependencies=""/>
      <Unknown index="225" dependencies=""/>
      <Unknown index="226" dependencies=""/>
      <Unknown index="227" dependencies=""/>
      <Unknown index="228" dependencies=""/>
      <Unknown index="229" dependencies=""/>
      <Unknown index="230" dependencies=""/>
      <Unknown index="231" dependencies=""/>
      <Unknown index="232" dependencies=""/>
      <Unknown index="233" dependencies=""/>
      <Unknown index="234" dependencies=""/>
      <Unknown index="235" dependencies=""/>
      <Unknown index="236" dependencies=""/>
      <Unknown index="237" dependencies=""/>
      <Unknown index="238" dependencies=""/>
      <Unknown index="239" dependencies=""/>
      <Unknown index="240" dependencies=""/>
      <Unknown index="241" dependencies=""/>
      <Unknown index="242" dependencies=""/>
      <Unknown index="243" dependencies=""/>
      <Unknown index="244" dependencies=""/>
      <Unknown index="245" dependencies=""/>
      <Unknown index="246" dependencies=""/>
      <Unknown index="247" dependencies=""/>
      <Unknown index="248" dependencies=""/>
      <Unknown index="249" dependencies=""/>
      <Unknown index="250" dependencies=""/>
      <Unknown index="251" dependencies=""/>
      <Unknown index="252" dependencies=""/>
      <Unknown index="253" dependencies=""/>
      <Unknown index="254" dependencies=""/>
      <Unknown index="255" dependencies=""/>
      <Unknown index="256" dependencies=""/>
      <Unknown index="257" dependencies=""/>
      <Unknown index="258" dependencies=""/>
      <Unknown index="259" dependencies=""/>
      <Unknown index="260" dependencies=""/>
      <Unknown index="261" dependencies=""/>
      <Unknown index="262" dependencies=""/>
      <Unknown index="263" dependencies=""/>
      <Unknown index="264" dependencies=""/>
      <Unknown index="265" dependencies=""/>
      <Unknown index="266" dependencies=""/>
      <Unknown index="267" dependencies=""/>
      <Unknown index="268" dependencies=""/>
      <Unknown index="269" dependencies=""/>
      <Unknown index="270" dependencies=""/>
      <Unknown index="271" dependencies=""/>
      <Unknown index="272" dependencies=""/>
      <Unknown index="273" dependencies=""/>
      <Unknown index="274" dependencies=""/>
      <Unknown index="275" dependencies=""/>
      <Unknown index="276" dependencies=""/>
      <Unknown index="277" dependencies=""/>
      <Unknown index="278" dependencies=""/>
      <Unknown index="279" dependencies=""/>
      <Unknown index="280" dependencies=""/>
      <Unknown index="281" dependencies=""/>
      <Unknown index="282" dependencies=""/>
      <Unknown index="283" dependencies=""/>
      <Unknown index="284" dependencies=""/>
      <Unknown index="285" dependencies=""/>
      <Unknown index="286" dependencies=""/>
      <Unknown index="287" dependencies=""/>
      <Unknown index="288" dependencies=""/>
      <Unknown index="289" dependencies=""/>
      <Unknown index="290" dependencies=""/>
      <Unknown index="291" dependencies=""/>
      <Unknown index="292" dependencies=""/>
      <Unknown index="293" dependencies=""/>
      <Unknown index="294" dependencies=""/>
      <Unknown index="295" dependencies=""/>
      <Unknown index="296" dependencies=""/>
      <Unknown index="297" dependencies=""/>
      <Unknown index="298" dependencies=""/>
      <Unknown index="299" dependencies=""/>
      <Unknown index="300" dependencies=""/>
      <Unknown index="301" dependencies=""/>
      <Unknown index="302" dependencies=""/>
      <Unknown index="303" dependencies=""/>
      <Unknown index="304" dependencies=""/>
      <Unknown index="305" dependencies=""/>
      <Unknown index="306" dependencies=""/>
      <Unknown index="307" dependencies=""/>
      <Unknown index="308" dependencies=""/>
      <Unknown index="309" dependencies=""/>
      <Unknown index="310" dependencies=""/>
      <Unknown index="311" dependencies=""/>
      <Unknown index="312" dependencies=""/>
      <Unknown index="313" dependencies=""/>
      <Unknown index="314" dependencies=""/>
      <Unknown index="315" dependencies=""/>
      <Unknown index="316" dependencies=""/>
      <Unknown index="317" dependencies=""/>
      <Unknown index="318" dependencies=""/>
      <Unknown index="319" dependencies=""/>
      <Unknown index="320" dependencies=""/>
      <Unknown index="321" dependencies=""/>
      <Unknown index="322" dependencies=""/>
      <Unknown index="323" dependencies=""/>
      <Unknown index="324" dependencies=""/>
      <Unknown index="325" dependencies=""/>
      <Unknown index="326" dependencies=""/>
      <Unknown index="327" dependencies=""/>
      <Unknown index="328" dependencies=""/>
      <Unknown index="329" dependencies=""/>
      <Unknown index="330" dependencies=""/>
      <Unknown index="331" dependencies=""/>
      <Unknown index="332" dependencies=""/>
      <Unknown index="333" dependencies=""/>
      <Unknown index="334" dependencies=""/>
      <Unknown index="335" dependencies=""/>
      <Unknown index="336" dependencies=""/>
      <Unknown index="337" dependencies=""/>
      <Unknown index="338" dependencies=""/>
      <Unknown index="339" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="18" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="19" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="20" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="21" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="22" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="23" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="24" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="25" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="26" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="27" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="28" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="29" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="30" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="31" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="32" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="33" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="34" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="35" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="36" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="37" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="38" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="39" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="40" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="41" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="42" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="43" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="44" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="45" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="46" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="47" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="48" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="49" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="50" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="51" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="52" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="53" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="54" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="55" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="56" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="57" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="58" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="59" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="60" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="61" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="62" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="63" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="64" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="65" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="66" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="67" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="68" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="69" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="70" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="71" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="72" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="73" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="74" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="75" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="76" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="77" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="78" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="79" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="80" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="81" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="82" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="83" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="84" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="85" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="86" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="87" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="88" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="89" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="90" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="91" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="92" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="93" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="94" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="95" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="96" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="97" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="98" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="99" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="100" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="101" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="102" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="103" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="104" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="105" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="106" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="107" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="108" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="109" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="110" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="111" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="112" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="113" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="114" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="115" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="116" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="117" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="118" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="119" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="120" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="121" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="122" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="123" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="124" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="125" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="126" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="127" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="128" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="129" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="130" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="131" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="132" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="133" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="134" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="135" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="136" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="137" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="138" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="139" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="140" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="141" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="142" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="143" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="144" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="145" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="146" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="147" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="148" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="149" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="150" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="151" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="152" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="153" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="154" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="155" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="156" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="157" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="158" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="159" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="160" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="161" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="162" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="163" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="164" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="165" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="166" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="167" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="168" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="169" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="170" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="171" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="172" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="173" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="174" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="175" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="176" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="177" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="178" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="179" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="180" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="181" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="182" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="183" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="184" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="185" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="186" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="187" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="188" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="189" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="190" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="191" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="192" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="193" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="194" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="195" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="196" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="197" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="198" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="199" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="200" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="201" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="202" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="203" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="204" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="205" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="206" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="207" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="208" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="209" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="210" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="211" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="212" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="213" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="214" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="215" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="216" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="217" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="218" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="219" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="220" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="221" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="222" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="223" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="224" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="225" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="226" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="227" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="228" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="229" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="230" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="231" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="232" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="233" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="234" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="235" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="236" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="237" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="238" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="239" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="240" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="241" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="242" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="243" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="244" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="245" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="246" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="247" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="248" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="249" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="250" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="251" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="252" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="253" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="254" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="255" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="256" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="257" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="258" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="259" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="260" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="261" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="262" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="263" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="264" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="265" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="266" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="267" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="268" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="269" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="270" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="271" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="272" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="273" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="274" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="275" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="276" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="277" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="278" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="279" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="280" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="281" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="282" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="283" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="284" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="285" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="286" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="287" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="288" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="289" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="290" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="291" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="292" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="293" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="294" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="295" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="296" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="297" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="298" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="299" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="300" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="301" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="302" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="303" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="304" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="305" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="306" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="307" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="308" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="309" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="310" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="311" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="312" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="313" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="314" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="315" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="316" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="317" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="318" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="319" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="320" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="321" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="322" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="323" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="324" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="325" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="326" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="327" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="328" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="329" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="330" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="331" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="332" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="333" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="334" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="335" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="336" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="337" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="338" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
      <Unknown index="339" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
