<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="ImpedanceScenario" guid="{d90d20fb-26f4-594b-8bcc-dbc63466f796}" description="The paper's section 5 as a source (1 DOF): desired trajectory, time-varying desired impedance and external force, each a function of time (parameters named like the scenario file's keys)" author="The tank-impedance developers" version="0.1.0" copyright="Copyright (c) 2026 The tank-impedance developers" license="MIT OR Apache-2.0" generationTool="tank-impedance 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="ImpedanceScenario" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <ScalarVariable name="x_d" valueReference="17" description="Desired position" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="v_d" valueReference="18" description="Desired velocity" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="a_d" valueReference="19" description="Desired acceleration" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_d" valueReference="20" description="Desired inertia Lambda_c + Lambda_v, for plots" causality="output" variability="continuous">
      <Real unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="D_d" valueReference="21" description="Desired damping D_c + D_v, for plots" causality="output" variability="continuous">
      <Real unit="N.s/m"/>
    </ScalarVariable>
    <ScalarVariable name="K_d" valueReference="22" description="Desired stiffness K_c + K_v, for plots" causality="output" variability="continuous">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="F_ext" valueReference="23" description="External force" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v" valueReference="24" description="Time-varying part of the desired inertia (connect to the controller's Lambda_v)" causality="output" variability="continuous">
      <Real unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="D_v" valueReference="25" description="Time-varying part of the desired damping (connect to the controller's D_v)" causality="output" variability="continuous">
      <Real unit="N.s/m"/>
    </ScalarVariable>
    <ScalarVariable name="K_v" valueReference="26" description="Time-varying part of the desired stiffness (connect to the controller's K_v)" causality="output" variability="continuous">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="force.kind_code" valueReference="27" description="External force profile as an Integer, for importers without Enumerations: 1 = none, 2 = step, 3 = random; 0 uses force.kind" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="3" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.goal_offset" valueReference="28" description="A new goal at runtime: from trajectory.goal_time on, x_d is offset by this (a jump of the reference)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.goal_time" valueReference="29" description="When x_d jumps by trajectory.goal_offset" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.offset" valueReference="30" description="Centre of axis i's sinusoid (a joint's pose, a circle's centre)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.scale" valueReference="31" description="Axis i's amplitude as a fraction of trajectory.amplitude (0: no sinusoid)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.phase" valueReference="32" description="Phase of axis i's sinusoid: amplitude sin(omega_i t + phase_i)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.omega_step" valueReference="33" description="Axis i (from 0) runs at omega_i = trajectory.omega + i trajectory.omega_step" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.shift" valueReference="34" description="A smooth move of axis i's centre by this, over trajectory.shift_duration from trajectory.shift_time (a quintic blend: no jump)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.shift_time" valueReference="35" description="When the move by trajectory.shift starts" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.shift_duration" valueReference="36" description="How long the move by trajectory.shift takes" causality="parameter" variability="fixed" initial="exact">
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
    </Outputs>
    <InitialUnknowns>
      <Unknown index="18" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="19" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="20" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="21" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="22" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="23" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="24" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="25" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="26" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="27" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 28 29 30 31 32 33 34 35 36 37"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
