<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="ImpedanceScenario3" guid="{cec13fae-4860-55be-a64e-cf99a3533c0e}" description="The paper's section 5 as a source (3 DOF): desired trajectory, time-varying desired impedance and external force, each a function of time (parameters named like the scenario file's keys)" author="The tank-impedance developers" version="0.1.0" copyright="Copyright (c) 2026 The tank-impedance developers" license="MIT OR Apache-2.0" generationTool="tank-impedance 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="ImpedanceScenario3" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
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
      <Real unit="m" min="-1000000000000000.0" max="1000000000000000.0" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.omega" valueReference="1" description="x_d = amplitude sin(omega t)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="-1000000000000000.0" max="1000000000000000.0" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="impedance.Lambda.constant" valueReference="2" description="Lambda_d(t) = constant + amplitude sin(omega t), every diagonal entry: constant part (eq. 22)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="-1000000000000000.0" max="1000000000000000.0" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="impedance.Lambda.amplitude" valueReference="3" description="Lambda_d(t) = constant + amplitude sin(omega t), every diagonal entry: amplitude" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="-1000000000000000.0" max="1000000000000000.0" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="impedance.Lambda.omega" valueReference="4" description="Lambda_d(t) = constant + amplitude sin(omega t), every diagonal entry: angular frequency" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="-1000000000000000.0" max="1000000000000000.0" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="impedance.D.constant" valueReference="5" description="D_d(t) = constant + amplitude sin(omega t), every diagonal entry: constant part (eq. 22)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000000000000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="impedance.D.amplitude" valueReference="6" description="D_d(t) = constant + amplitude sin(omega t), every diagonal entry: amplitude" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="-1000000000000000.0" max="1000000000000000.0" start="0.6"/>
    </ScalarVariable>
    <ScalarVariable name="impedance.D.omega" valueReference="7" description="D_d(t) = constant + amplitude sin(omega t), every diagonal entry: angular frequency" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="-1000000000000000.0" max="1000000000000000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="impedance.K.constant" valueReference="8" description="K_d(t) = constant + amplitude sin(omega t), every diagonal entry: constant part (eq. 22)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0.0" max="1000000000000000.0" start="12.0"/>
    </ScalarVariable>
    <ScalarVariable name="impedance.K.amplitude" valueReference="9" description="K_d(t) = constant + amplitude sin(omega t), every diagonal entry: amplitude" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-1000000000000000.0" max="1000000000000000.0" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="impedance.K.omega" valueReference="10" description="K_d(t) = constant + amplitude sin(omega t), every diagonal entry: angular frequency" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="-1000000000000000.0" max="1000000000000000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="force.kind" valueReference="11" description="External force profile: none, step or random" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="ForceKind" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="force.magnitude" valueReference="12" description="Step height, or RMS of the random force" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.0" max="1000000000000000.0" start="5.0"/>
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
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="x_d[2]" valueReference="18" description="Desired position (axis 2)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="x_d[3]" valueReference="19" description="Desired position (axis 3)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="v_d[1]" valueReference="20" description="Desired velocity (axis 1)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_d[2]" valueReference="21" description="Desired velocity (axis 2)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_d[3]" valueReference="22" description="Desired velocity (axis 3)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="a_d[1]" valueReference="23" description="Desired acceleration (axis 1)" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="a_d[2]" valueReference="24" description="Desired acceleration (axis 2)" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="a_d[3]" valueReference="25" description="Desired acceleration (axis 3)" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_d[1,1]" valueReference="26" description="Desired inertia Lambda_c + Lambda_v, for plots (row 1, column 1)" causality="output" variability="continuous">
      <Real unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_d[1,2]" valueReference="27" description="Desired inertia Lambda_c + Lambda_v, for plots (row 1, column 2)" causality="output" variability="continuous">
      <Real unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_d[1,3]" valueReference="28" description="Desired inertia Lambda_c + Lambda_v, for plots (row 1, column 3)" causality="output" variability="continuous">
      <Real unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_d[2,1]" valueReference="29" description="Desired inertia Lambda_c + Lambda_v, for plots (row 2, column 1)" causality="output" variability="continuous">
      <Real unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_d[2,2]" valueReference="30" description="Desired inertia Lambda_c + Lambda_v, for plots (row 2, column 2)" causality="output" variability="continuous">
      <Real unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_d[2,3]" valueReference="31" description="Desired inertia Lambda_c + Lambda_v, for plots (row 2, column 3)" causality="output" variability="continuous">
      <Real unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_d[3,1]" valueReference="32" description="Desired inertia Lambda_c + Lambda_v, for plots (row 3, column 1)" causality="output" variability="continuous">
      <Real unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_d[3,2]" valueReference="33" description="Desired inertia Lambda_c + Lambda_v, for plots (row 3, column 2)" causality="output" variability="continuous">
      <Real unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_d[3,3]" valueReference="34" description="Desired inertia Lambda_c + Lambda_v, for plots (row 3, column 3)" causality="output" variability="continuous">
      <Real unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="D_d[1,1]" valueReference="35" description="Desired damping D_c + D_v, for plots (row 1, column 1)" causality="output" variability="continuous">
      <Real unit="N.s/m"/>
    </ScalarVariable>
    <ScalarVariable name="D_d[1,2]" valueReference="36" description="Desired damping D_c + D_v, for plots (row 1, column 2)" causality="output" variability="continuous">
      <Real unit="N.s/m"/>
    </ScalarVariable>
    <ScalarVariable name="D_d[1,3]" valueReference="37" description="Desired damping D_c + D_v, for plots (row 1, column 3)" causality="output" variability="continuous">
      <Real unit="N.s/m"/>
    </ScalarVariable>
    <ScalarVariable name="D_d[2,1]" valueReference="38" description="Desired damping D_c + D_v, for plots (row 2, column 1)" causality="output" variability="continuous">
      <Real unit="N.s/m"/>
    </ScalarVariable>
    <ScalarVariable name="D_d[2,2]" valueReference="39" description="Desired damping D_c + D_v, for plots (row 2, column 2)" causality="output" variability="continuous">
      <Real unit="N.s/m"/>
    </ScalarVariable>
    <ScalarVariable name="D_d[2,3]" valueReference="40" description="Desired damping D_c + D_v, for plots (row 2, column 3)" causality="output" variability="continuous">
      <Real unit="N.s/m"/>
    </ScalarVariable>
    <ScalarVariable name="D_d[3,1]" valueReference="41" description="Desired damping D_c + D_v, for plots (row 3, column 1)" causality="output" variability="continuous">
      <Real unit="N.s/m"/>
    </ScalarVariable>
    <ScalarVariable name="D_d[3,2]" valueReference="42" description="Desired damping D_c + D_v, for plots (row 3, column 2)" causality="output" variability="continuous">
      <Real unit="N.s/m"/>
    </ScalarVariable>
    <ScalarVariable name="D_d[3,3]" valueReference="43" description="Desired damping D_c + D_v, for plots (row 3, column 3)" causality="output" variability="continuous">
      <Real unit="N.s/m"/>
    </ScalarVariable>
    <ScalarVariable name="K_d[1,1]" valueReference="44" description="Desired stiffness K_c + K_v, for plots (row 1, column 1)" causality="output" variability="continuous">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="K_d[1,2]" valueReference="45" description="Desired stiffness K_c + K_v, for plots (row 1, column 2)" causality="output" variability="continuous">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="K_d[1,3]" valueReference="46" description="Desired stiffness K_c + K_v, for plots (row 1, column 3)" causality="output" variability="continuous">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="K_d[2,1]" valueReference="47" description="Desired stiffness K_c + K_v, for plots (row 2, column 1)" causality="output" variability="continuous">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="K_d[2,2]" valueReference="48" description="Desired stiffness K_c + K_v, for plots (row 2, column 2)" causality="output" variability="continuous">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="K_d[2,3]" valueReference="49" description="Desired stiffness K_c + K_v, for plots (row 2, column 3)" causality="output" variability="continuous">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="K_d[3,1]" valueReference="50" description="Desired stiffness K_c + K_v, for plots (row 3, column 1)" causality="output" variability="continuous">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="K_d[3,2]" valueReference="51" description="Desired stiffness K_c + K_v, for plots (row 3, column 2)" causality="output" variability="continuous">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="K_d[3,3]" valueReference="52" description="Desired stiffness K_c + K_v, for plots (row 3, column 3)" causality="output" variability="continuous">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="F_ext[1]" valueReference="53" description="External force (axis 1)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F_ext[2]" valueReference="54" description="External force (axis 2)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F_ext[3]" valueReference="55" description="External force (axis 3)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[1,1]" valueReference="56" description="Time-varying part of the desired inertia (connect to the controller's Lambda_v) (row 1, column 1)" causality="output" variability="continuous">
      <Real unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[1,2]" valueReference="57" description="Time-varying part of the desired inertia (connect to the controller's Lambda_v) (row 1, column 2)" causality="output" variability="continuous">
      <Real unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[1,3]" valueReference="58" description="Time-varying part of the desired inertia (connect to the controller's Lambda_v) (row 1, column 3)" causality="output" variability="continuous">
      <Real unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[2,1]" valueReference="59" description="Time-varying part of the desired inertia (connect to the controller's Lambda_v) (row 2, column 1)" causality="output" variability="continuous">
      <Real unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[2,2]" valueReference="60" description="Time-varying part of the desired inertia (connect to the controller's Lambda_v) (row 2, column 2)" causality="output" variability="continuous">
      <Real unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[2,3]" valueReference="61" description="Time-varying part of the desired inertia (connect to the controller's Lambda_v) (row 2, column 3)" causality="output" variability="continuous">
      <Real unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[3,1]" valueReference="62" description="Time-varying part of the desired inertia (connect to the controller's Lambda_v) (row 3, column 1)" causality="output" variability="continuous">
      <Real unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[3,2]" valueReference="63" description="Time-varying part of the desired inertia (connect to the controller's Lambda_v) (row 3, column 2)" causality="output" variability="continuous">
      <Real unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[3,3]" valueReference="64" description="Time-varying part of the desired inertia (connect to the controller's Lambda_v) (row 3, column 3)" causality="output" variability="continuous">
      <Real unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[1,1]" valueReference="65" description="Time-varying part of the desired damping (connect to the controller's D_v) (row 1, column 1)" causality="output" variability="continuous">
      <Real unit="N.s/m"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[1,2]" valueReference="66" description="Time-varying part of the desired damping (connect to the controller's D_v) (row 1, column 2)" causality="output" variability="continuous">
      <Real unit="N.s/m"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[1,3]" valueReference="67" description="Time-varying part of the desired damping (connect to the controller's D_v) (row 1, column 3)" causality="output" variability="continuous">
      <Real unit="N.s/m"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[2,1]" valueReference="68" description="Time-varying part of the desired damping (connect to the controller's D_v) (row 2, column 1)" causality="output" variability="continuous">
      <Real unit="N.s/m"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[2,2]" valueReference="69" description="Time-varying part of the desired damping (connect to the controller's D_v) (row 2, column 2)" causality="output" variability="continuous">
      <Real unit="N.s/m"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[2,3]" valueReference="70" description="Time-varying part of the desired damping (connect to the controller's D_v) (row 2, column 3)" causality="output" variability="continuous">
      <Real unit="N.s/m"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[3,1]" valueReference="71" description="Time-varying part of the desired damping (connect to the controller's D_v) (row 3, column 1)" causality="output" variability="continuous">
      <Real unit="N.s/m"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[3,2]" valueReference="72" description="Time-varying part of the desired damping (connect to the controller's D_v) (row 3, column 2)" causality="output" variability="continuous">
      <Real unit="N.s/m"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[3,3]" valueReference="73" description="Time-varying part of the desired damping (connect to the controller's D_v) (row 3, column 3)" causality="output" variability="continuous">
      <Real unit="N.s/m"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[1,1]" valueReference="74" description="Time-varying part of the desired stiffness (connect to the controller's K_v) (row 1, column 1)" causality="output" variability="continuous">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[1,2]" valueReference="75" description="Time-varying part of the desired stiffness (connect to the controller's K_v) (row 1, column 2)" causality="output" variability="continuous">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[1,3]" valueReference="76" description="Time-varying part of the desired stiffness (connect to the controller's K_v) (row 1, column 3)" causality="output" variability="continuous">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[2,1]" valueReference="77" description="Time-varying part of the desired stiffness (connect to the controller's K_v) (row 2, column 1)" causality="output" variability="continuous">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[2,2]" valueReference="78" description="Time-varying part of the desired stiffness (connect to the controller's K_v) (row 2, column 2)" causality="output" variability="continuous">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[2,3]" valueReference="79" description="Time-varying part of the desired stiffness (connect to the controller's K_v) (row 2, column 3)" causality="output" variability="continuous">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[3,1]" valueReference="80" description="Time-varying part of the desired stiffness (connect to the controller's K_v) (row 3, column 1)" causality="output" variability="continuous">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[3,2]" valueReference="81" description="Time-varying part of the desired stiffness (connect to the controller's K_v) (row 3, column 2)" causality="output" variability="continuous">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[3,3]" valueReference="82" description="Time-varying part of the desired stiffness (connect to the controller's K_v) (row 3, column 3)" causality="output" variability="continuous">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="force.kind_code" valueReference="83" description="External force profile as an Integer, for importers without Enumerations: 1 = none, 2 = step, 3 = random; 0 uses force.kind" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="3" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.goal_offset" valueReference="84" description="A new goal at runtime: from trajectory.goal_time on, x_d is offset by this (a jump of the reference)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.goal_time" valueReference="85" description="When x_d jumps by trajectory.goal_offset" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.offset[1]" valueReference="86" description="Centre of axis i's sinusoid (a joint's pose, a circle's centre) (axis 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.offset[2]" valueReference="87" description="Centre of axis i's sinusoid (a joint's pose, a circle's centre) (axis 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.offset[3]" valueReference="88" description="Centre of axis i's sinusoid (a joint's pose, a circle's centre) (axis 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.scale[1]" valueReference="89" description="Axis i's amplitude as a fraction of trajectory.amplitude (0: no sinusoid) (axis 1)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.scale[2]" valueReference="90" description="Axis i's amplitude as a fraction of trajectory.amplitude (0: no sinusoid) (axis 2)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.scale[3]" valueReference="91" description="Axis i's amplitude as a fraction of trajectory.amplitude (0: no sinusoid) (axis 3)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.phase[1]" valueReference="92" description="Phase of axis i's sinusoid: amplitude sin(omega_i t + phase_i) (axis 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.phase[2]" valueReference="93" description="Phase of axis i's sinusoid: amplitude sin(omega_i t + phase_i) (axis 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.phase[3]" valueReference="94" description="Phase of axis i's sinusoid: amplitude sin(omega_i t + phase_i) (axis 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.omega_step" valueReference="95" description="Axis i (from 0) runs at omega_i = trajectory.omega + i trajectory.omega_step" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.shift[1]" valueReference="96" description="A smooth move of axis i's centre by this, over trajectory.shift_duration from trajectory.shift_time (a quintic blend: no jump) (axis 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.shift[2]" valueReference="97" description="A smooth move of axis i's centre by this, over trajectory.shift_duration from trajectory.shift_time (a quintic blend: no jump) (axis 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.shift[3]" valueReference="98" description="A smooth move of axis i's centre by this, over trajectory.shift_duration from trajectory.shift_time (a quintic blend: no jump) (axis 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.shift_time" valueReference="99" description="When the move by trajectory.shift starts" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.shift_duration" valueReference="100" description="How long the move by trajectory.shift takes" causality="parameter" variability="fixed" initial="exact">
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
    </Outputs>
    <InitialUnknowns>
      <Unknown index="18" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
      <Unknown index="19" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
      <Unknown index="20" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
      <Unknown index="21" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
      <Unknown index="22" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
      <Unknown index="23" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
      <Unknown index="24" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
      <Unknown index="25" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
      <Unknown index="26" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
      <Unknown index="27" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
      <Unknown index="28" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
      <Unknown index="29" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
      <Unknown index="30" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
      <Unknown index="31" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
      <Unknown index="32" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
      <Unknown index="33" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
      <Unknown index="34" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
      <Unknown index="35" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
      <Unknown index="36" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
      <Unknown index="37" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
      <Unknown index="38" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
      <Unknown index="39" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
      <Unknown index="40" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
      <Unknown index="41" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
      <Unknown index="42" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
      <Unknown index="43" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
      <Unknown index="44" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
      <Unknown index="45" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
      <Unknown index="46" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
      <Unknown index="47" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
      <Unknown index="48" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
      <Unknown index="49" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
      <Unknown index="50" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
      <Unknown index="51" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
      <Unknown index="52" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
      <Unknown index="53" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
      <Unknown index="54" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
      <Unknown index="55" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
      <Unknown index="56" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
      <Unknown index="57" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
      <Unknown index="58" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
      <Unknown index="59" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
      <Unknown index="60" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
      <Unknown index="61" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
      <Unknown index="62" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
      <Unknown index="63" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
      <Unknown index="64" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
      <Unknown index="65" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
      <Unknown index="66" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
      <Unknown index="67" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
      <Unknown index="68" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
      <Unknown index="69" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
      <Unknown index="70" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
      <Unknown index="71" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
      <Unknown index="72" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
      <Unknown index="73" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
      <Unknown index="74" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
      <Unknown index="75" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
      <Unknown index="76" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
      <Unknown index="77" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
      <Unknown index="78" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
      <Unknown index="79" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
      <Unknown index="80" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
      <Unknown index="81" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
      <Unknown index="82" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
      <Unknown index="83" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
