<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="ImpedanceScenario7" instantiationToken="{4664ef3a-8855-510c-a74c-8dbc52f3e1ee}" description="The paper's section 5 as a source (7 DOF): desired trajectory, time-varying desired impedance and external force, each a function of time (parameters named like the scenario file's keys)" author="The tank-impedance developers" version="0.1.0" copyright="Copyright (c) 2026 The tank-impedance developers" license="MIT OR Apache-2.0" generationTool="tank-impedance 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="ImpedanceScenario7" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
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
    <Float64Type name="Time" unit="s"/>
    <Float64Type name="Frequency" unit="Hz"/>
    <Float64Type name="AngularVelocity" unit="rad/s"/>
    <Float64Type name="Angle" unit="rad"/>
    <Float64Type name="AngularAcceleration" unit="rad/s2"/>
    <Float64Type name="Torque" unit="N.m"/>
    <Float64Type name="Inertia" unit="kg.m2"/>
    <Float64Type name="RotationalDamping" unit="N.m.s/rad"/>
    <Float64Type name="RotationalStiffness" unit="N.m/rad"/>
    <EnumerationType name="ForceKind" description="External force profile">
      <Item name="none" value="1" description="No external force (free motion)"/>
      <Item name="step" value="2" description="force.magnitude from force.time on"/>
      <Item name="random" value="3" description="Band-limited random force, RMS force.magnitude, up to force.bandwidth"/>
    </EnumerationType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Calls that return fmi3Error or fmi3Fatal, and why"/>
    <Category name="logStatusWarning" description="Calls that return fmi3Warning or fmi3Discard, and why"/>
    <Category name="logEvents" description="Lifecycle: instantiation, initialization, reset, state save and restore"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="100.0" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous" declaredType="Time"/>
    <Float64 name="trajectory.amplitude" valueReference="1" description="x_d = amplitude sin(omega t)" causality="parameter" variability="fixed" initial="exact" declaredType="Angle" min="-1000000000000000.0" max="1000000000000000.0" start="10.0"/>
    <Float64 name="trajectory.omega" valueReference="2" description="x_d = amplitude sin(omega t)" causality="parameter" variability="fixed" initial="exact" declaredType="AngularVelocity" min="-1000000000000000.0" max="1000000000000000.0" start="0.1"/>
    <Float64 name="impedance.Lambda.constant" valueReference="3" description="Lambda_d(t) = constant + amplitude sin(omega t), every diagonal entry: constant part (eq. 22)" causality="parameter" variability="fixed" initial="exact" declaredType="Inertia" min="-1000000000000000.0" max="1000000000000000.0" start="10.0"/>
    <Float64 name="impedance.Lambda.amplitude" valueReference="4" description="Lambda_d(t) = constant + amplitude sin(omega t), every diagonal entry: amplitude" causality="parameter" variability="fixed" initial="exact" declaredType="Inertia" min="-1000000000000000.0" max="1000000000000000.0" start="10.0"/>
    <Float64 name="impedance.Lambda.omega" valueReference="5" description="Lambda_d(t) = constant + amplitude sin(omega t), every diagonal entry: angular frequency" causality="parameter" variability="fixed" initial="exact" declaredType="AngularVelocity" min="-1000000000000000.0" max="1000000000000000.0" start="0.1"/>
    <Float64 name="impedance.D.constant" valueReference="6" description="D_d(t) = constant + amplitude sin(omega t), every diagonal entry: constant part (eq. 22)" causality="parameter" variability="fixed" initial="exact" declaredType="RotationalDamping" min="0.0" max="1000000000000000.0" start="1.0"/>
    <Float64 name="impedance.D.amplitude" valueReference="7" description="D_d(t) = constant + amplitude sin(omega t), every diagonal entry: amplitude" causality="parameter" variability="fixed" initial="exact" declaredType="RotationalDamping" min="-1000000000000000.0" max="1000000000000000.0" start="0.6"/>
    <Float64 name="impedance.D.omega" valueReference="8" description="D_d(t) = constant + amplitude sin(omega t), every diagonal entry: angular frequency" causality="parameter" variability="fixed" initial="exact" declaredType="AngularVelocity" min="-1000000000000000.0" max="1000000000000000.0" start="1.0"/>
    <Float64 name="impedance.K.constant" valueReference="9" description="K_d(t) = constant + amplitude sin(omega t), every diagonal entry: constant part (eq. 22)" causality="parameter" variability="fixed" initial="exact" declaredType="RotationalStiffness" min="0.0" max="1000000000000000.0" start="12.0"/>
    <Float64 name="impedance.K.amplitude" valueReference="10" description="K_d(t) = constant + amplitude sin(omega t), every diagonal entry: amplitude" causality="parameter" variability="fixed" initial="exact" declaredType="RotationalStiffness" min="-1000000000000000.0" max="1000000000000000.0" start="10.0"/>
    <Float64 name="impedance.K.omega" valueReference="11" description="K_d(t) = constant + amplitude sin(omega t), every diagonal entry: angular frequency" causality="parameter" variability="fixed" initial="exact" declaredType="AngularVelocity" min="-1000000000000000.0" max="1000000000000000.0" start="1.0"/>
    <Enumeration name="force.kind" valueReference="12" description="External force profile: none, step or random" causality="parameter" variability="fixed" initial="exact" declaredType="ForceKind" start="2"/>
    <Float64 name="force.magnitude" valueReference="13" description="Step height, or RMS of the random force" causality="parameter" variability="fixed" initial="exact" declaredType="Torque" min="0.0" max="1000000000000000.0" start="5.0"/>
    <Float64 name="force.time" valueReference="14" description="Step time" causality="parameter" variability="fixed" initial="exact" declaredType="Time" min="0.0" max="1000000000000000.0" start="20.0"/>
    <Float64 name="force.bandwidth" valueReference="15" description="Upper band edge of the random force" causality="parameter" variability="fixed" initial="exact" declaredType="Frequency" min="-1000000000000000.0" max="1000000000000000.0" start="1.0"/>
    <Int32 name="force.seed" valueReference="16" description="Seed of the random force (reproducible bit for bit)" causality="parameter" variability="fixed" initial="exact" min="0" start="0"/>
    <Int32 name="force.components" valueReference="17" description="Number of sinusoids per axis in the random force" causality="parameter" variability="fixed" initial="exact" min="1" start="64"/>
    <Float64 name="x_d" valueReference="18" description="Desired position" causality="output" variability="continuous" declaredType="Angle">
      <Dimension start="7"/>
    </Float64>
    <Float64 name="v_d" valueReference="19" description="Desired velocity" causality="output" variability="continuous" declaredType="AngularVelocity">
      <Dimension start="7"/>
    </Float64>
    <Float64 name="a_d" valueReference="20" description="Desired acceleration" causality="output" variability="continuous" declaredType="AngularAcceleration">
      <Dimension start="7"/>
    </Float64>
    <Float64 name="Lambda_d" valueReference="21" description="Desired inertia Lambda_c + Lambda_v, for plots" causality="output" variability="continuous" declaredType="Inertia">
      <Dimension start="7"/>
      <Dimension start="7"/>
    </Float64>
    <Float64 name="D_d" valueReference="22" description="Desired damping D_c + D_v, for plots" causality="output" variability="continuous" declaredType="RotationalDamping">
      <Dimension start="7"/>
      <Dimension start="7"/>
    </Float64>
    <Float64 name="K_d" valueReference="23" description="Desired stiffness K_c + K_v, for plots" causality="output" variability="continuous" declaredType="RotationalStiffness">
      <Dimension start="7"/>
      <Dimension start="7"/>
    </Float64>
    <Float64 name="F_ext" valueReference="24" description="External force" causality="output" variability="continuous" declaredType="Torque">
      <Dimension start="7"/>
    </Float64>
    <Float64 name="Lambda_v" valueReference="25" description="Time-varying part of the desired inertia (connect to the controller's Lambda_v)" causality="output" variability="continuous" declaredType="Inertia">
      <Dimension start="7"/>
      <Dimension start="7"/>
    </Float64>
    <Float64 name="D_v" valueReference="26" description="Time-varying part of the desired damping (connect to the controller's D_v)" causality="output" variability="continuous" declaredType="RotationalDamping">
      <Dimension start="7"/>
      <Dimension start="7"/>
    </Float64>
    <Float64 name="K_v" valueReference="27" description="Time-varying part of the desired stiffness (connect to the controller's K_v)" causality="output" variability="continuous" declaredType="RotationalStiffness">
      <Dimension start="7"/>
      <Dimension start="7"/>
    </Float64>
    <Int32 name="force.kind_code" valueReference="28" description="External force profile as an Integer, for importers without Enumerations: 1 = none, 2 = step, 3 = random; 0 uses force.kind" causality="parameter" variability="fixed" initial="exact" min="0" max="3" start="0"/>
    <Float64 name="trajectory.goal_offset" valueReference="29" description="A new goal at runtime: from trajectory.goal_time on, x_d is offset by this (a jump of the reference)" causality="parameter" variability="fixed" initial="exact" declaredType="Angle" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    <Float64 name="trajectory.goal_time" valueReference="30" description="When x_d jumps by trajectory.goal_offset" causality="parameter" variability="fixed" initial="exact" declaredType="Time" min="0.0" max="1000000000000000.0" start="0.0"/>
    <Float64 name="trajectory.offset" valueReference="31" description="Centre of axis i's sinusoid (a joint's pose, a circle's centre)" causality="parameter" variability="fixed" initial="exact" declaredType="Angle" min="-1000000000000000.0" max="1000000000000000.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="7"/>
    </Float64>
    <Float64 name="trajectory.scale" valueReference="32" description="Axis i's amplitude as a fraction of trajectory.amplitude (0: no sinusoid)" causality="parameter" variability="fixed" initial="exact" min="-1000000000000000.0" max="1000000000000000.0" start="1.0 1.0 1.0 1.0 1.0 1.0 1.0">
      <Dimension start="7"/>
    </Float64>
    <Float64 name="trajectory.phase" valueReference="33" description="Phase of axis i's sinusoid: amplitude sin(omega_i t + phase_i)" causality="parameter" variability="fixed" initial="exact" declaredType="Angle" min="-1000000000000000.0" max="1000000000000000.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="7"/>
    </Float64>
    <Float64 name="trajectory.omega_step" valueReference="34" description="Axis i (from 0) runs at omega_i = trajectory.omega + i trajectory.omega_step" causality="parameter" variability="fixed" initial="exact" declaredType="AngularVelocity" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    <Float64 name="trajectory.shift" valueReference="35" description="A smooth move of axis i's centre by this, over trajectory.shift_duration from trajectory.shift_time (a quintic blend: no jump)" causality="parameter" variability="fixed" initial="exact" declaredType="Angle" min="-1000000000000000.0" max="1000000000000000.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="7"/>
    </Float64>
    <Float64 name="trajectory.shift_time" valueReference="36" description="When the move by trajectory.shift starts" causality="parameter" variability="fixed" initial="exact" declaredType="Time" min="0.0" max="1000000000000000.0" start="0.0"/>
    <Float64 name="trajectory.shift_duration" valueReference="37" description="How long the move by trajectory.shift takes" causality="parameter" variability="fixed" initial="exact" declaredType="Time" min="1e-6" max="1000000000000000.0" start="1.0"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="18" dependencies=""/>
    <Output valueReference="19" dependencies=""/>
    <Output valueReference="20" dependencies=""/>
    <Output valueReference="21" dependencies=""/>
    <Output valueReference="22" dependencies=""/>
    <Output valueReference="23" dependencies=""/>
    <Output valueReference="24" dependencies=""/>
    <Output valueReference="25" dependencies=""/>
    <Output valueReference="26" dependencies=""/>
    <Output valueReference="27" dependencies=""/>
    <InitialUnknown valueReference="18" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 28 29 30 31 32 33 34 35 36 37"/>
    <InitialUnknown valueReference="19" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 28 29 30 31 32 33 34 35 36 37"/>
    <InitialUnknown valueReference="20" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 28 29 30 31 32 33 34 35 36 37"/>
    <InitialUnknown valueReference="21" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 28 29 30 31 32 33 34 35 36 37"/>
    <InitialUnknown valueReference="22" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 28 29 30 31 32 33 34 35 36 37"/>
    <InitialUnknown valueReference="23" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 28 29 30 31 32 33 34 35 36 37"/>
    <InitialUnknown valueReference="24" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 28 29 30 31 32 33 34 35 36 37"/>
    <InitialUnknown valueReference="25" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 28 29 30 31 32 33 34 35 36 37"/>
    <InitialUnknown valueReference="26" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 28 29 30 31 32 33 34 35 36 37"/>
    <InitialUnknown valueReference="27" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 28 29 30 31 32 33 34 35 36 37"/>
  </ModelStructure>
</fmiModelDescription>
