<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="PoseScenario" instantiationToken="{553f2e7f-8cb2-5ddc-82c7-d7379b337315}" description="The Panda's pose experiment as a source (docs/results.md): a goal pose that circles while its orientation swings, dips onto a table and jumps up at runtime; the stiffness and inertia's time-varying parts; a null-space posture that moves; a push on the flange; and the wrist sensor's reading, the push plus the table's force" author="The tank-impedance developers" version="0.1.0" copyright="Copyright (c) 2026 The tank-impedance developers" license="MIT OR Apache-2.0" generationTool="tank-impedance 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="PoseScenario" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="N.m/rad">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="Position" unit="m"/>
    <Float64Type name="Mass" unit="kg"/>
    <Float64Type name="Force" unit="N"/>
    <Float64Type name="Stiffness" unit="N/m"/>
    <Float64Type name="Time" unit="s"/>
    <Float64Type name="AngularVelocity" unit="rad/s"/>
    <Float64Type name="Angle" unit="rad"/>
    <Float64Type name="Inertia" unit="kg.m2"/>
    <Float64Type name="RotationalStiffness" unit="N.m/rad"/>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Calls that return fmi3Error or fmi3Fatal, and why"/>
    <Category name="logStatusWarning" description="Calls that return fmi3Warning or fmi3Discard, and why"/>
    <Category name="logEvents" description="Lifecycle: instantiation, initialization, reset, state save and restore"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="10.0" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous" declaredType="Time"/>
    <Float64 name="circle.radius" valueReference="1" description="Radius of the goal's circle" causality="parameter" variability="fixed" initial="exact" declaredType="Position" min="0.0" max="1000000000000000.0" start="0.1"/>
    <Float64 name="circle.omega" valueReference="2" description="Angular rate of the goal's circle" causality="parameter" variability="fixed" initial="exact" declaredType="AngularVelocity" min="-1000000000000000.0" max="1000000000000000.0" start="2.0"/>
    <Float64 name="circle.ramp" valueReference="3" description="The circle and the swing are reached over this from rest (a quintic blend)" causality="parameter" variability="fixed" initial="exact" declaredType="Time" min="1e-6" max="1000000000000000.0" start="1.0"/>
    <Float64 name="swing.amplitude" valueReference="4" description="Amplitude of the goal orientation's swing about a vertical axis tilted toward x" causality="parameter" variability="fixed" initial="exact" declaredType="Angle" min="-1000000000000000.0" max="1000000000000000.0" start="0.3"/>
    <Float64 name="swing.omega" valueReference="5" description="Angular frequency of the swing" causality="parameter" variability="fixed" initial="exact" declaredType="AngularVelocity" min="-1000000000000000.0" max="1000000000000000.0" start="1.5"/>
    <Float64 name="K_v.translation.amplitude" valueReference="6" description="Amplitude of the translational stiffness' variable part K_v = amplitude sin(omega t) on each axis" causality="parameter" variability="fixed" initial="exact" declaredType="Stiffness" min="-1000000000000000.0" max="1000000000000000.0" start="500.0"/>
    <Float64 name="K_v.translation.omega" valueReference="7" description="Angular frequency of the translational stiffness' variable part K_v = amplitude sin(omega t) on each axis" causality="parameter" variability="fixed" initial="exact" declaredType="AngularVelocity" min="-1000000000000000.0" max="1000000000000000.0" start="5.0"/>
    <Float64 name="K_v.rotation.amplitude" valueReference="8" description="Amplitude of the rotational stiffness' variable part on each axis" causality="parameter" variability="fixed" initial="exact" declaredType="RotationalStiffness" min="-1000000000000000.0" max="1000000000000000.0" start="25.0"/>
    <Float64 name="K_v.rotation.omega" valueReference="9" description="Angular frequency of the rotational stiffness' variable part on each axis" causality="parameter" variability="fixed" initial="exact" declaredType="AngularVelocity" min="-1000000000000000.0" max="1000000000000000.0" start="5.0"/>
    <Float64 name="inertia.mass" valueReference="10" description="Translational part of Lambda_c (the controller's), which Lambda_v swings" causality="parameter" variability="fixed" initial="exact" declaredType="Mass" min="0.0" max="1000000000000000.0" start="2.0"/>
    <Float64 name="inertia.rotational" valueReference="11" description="Rotational part of Lambda_c" causality="parameter" variability="fixed" initial="exact" declaredType="Inertia" min="0.0" max="1000000000000000.0" start="0.05"/>
    <Float64 name="inertia.swing" valueReference="12" description="Lambda_v = Lambda_c swing sin(omega t)" causality="parameter" variability="fixed" initial="exact" min="0.0" max="0.99" start="0.5"/>
    <Float64 name="inertia.omega" valueReference="13" description="Angular frequency of Lambda_v" causality="parameter" variability="fixed" initial="exact" declaredType="AngularVelocity" min="-1000000000000000.0" max="1000000000000000.0" start="0.5"/>
    <Float64 name="push.force" valueReference="14" description="A push on the flange along x" causality="parameter" variability="fixed" initial="exact" declaredType="Force" min="-1000000000000000.0" max="1000000000000000.0" start="10.0"/>
    <Float64 name="push.time" valueReference="15" description="When the push starts" causality="parameter" variability="fixed" initial="exact" declaredType="Time" min="-1000000000000000.0" max="1000000000000000.0" start="4.7"/>
    <Float64 name="push.duration" valueReference="16" description="How long it lasts" causality="parameter" variability="fixed" initial="exact" declaredType="Time" min="0.0" max="1000000000000000.0" start="3.2"/>
    <Float64 name="press.time" valueReference="17" description="When the goal starts down onto the table" causality="parameter" variability="fixed" initial="exact" declaredType="Time" min="-1000000000000000.0" max="1000000000000000.0" start="1.95"/>
    <Float64 name="press.ramp" valueReference="18" description="Down and up each take this" causality="parameter" variability="fixed" initial="exact" declaredType="Time" min="1e-6" max="1000000000000000.0" start="0.5"/>
    <Float64 name="press.hold" valueReference="19" description="From the press's start to its way up" causality="parameter" variability="fixed" initial="exact" declaredType="Time" min="0.0" max="1000000000000000.0" start="0.88"/>
    <Float64 name="press.depth" valueReference="20" description="How far the goal goes down" causality="parameter" variability="fixed" initial="exact" declaredType="Position" min="-1000000000000000.0" max="1000000000000000.0" start="0.04"/>
    <Float64 name="goal.offset" valueReference="21" description="A new goal this much higher (a jump)" causality="parameter" variability="fixed" initial="exact" declaredType="Position" min="-1000000000000000.0" max="1000000000000000.0" start="0.05"/>
    <Float64 name="goal.time" valueReference="22" description="When the new goal comes" causality="parameter" variability="fixed" initial="exact" declaredType="Time" min="-1000000000000000.0" max="1000000000000000.0" start="8.5"/>
    <Float64 name="posture.shift" valueReference="23" description="Joint 1's posture moves by this, over 1 s" causality="parameter" variability="fixed" initial="exact" declaredType="Angle" min="-1000000000000000.0" max="1000000000000000.0" start="0.3"/>
    <Float64 name="posture.time" valueReference="24" description="When the posture starts to move" causality="parameter" variability="fixed" initial="exact" declaredType="Time" min="-1000000000000000.0" max="1000000000000000.0" start="5.0"/>
    <Float64 name="p0" valueReference="25" description="The flange's start position (the ready pose's)" causality="parameter" variability="fixed" initial="exact" declaredType="Position" min="-1000000000000000.0" max="1000000000000000.0" start="0.30689056659294117 -6.530056065906727e-17 0.5902820523028393">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="R0" valueReference="26" description="The flange's start orientation, a rotation matrix" causality="parameter" variability="fixed" initial="exact" min="-1000000000000000.0" max="1000000000000000.0" start="0.7071067811865475 -0.7071067811865476 -6.123233995736766e-17 -0.7071067811865476 -0.7071067811865475 -8.659560562354933e-17 1.793453714559299e-17 1.0453014276914234e-16 -1.0">
      <Dimension start="3"/>
      <Dimension start="3"/>
    </Float64>
    <Float64 name="q0" valueReference="27" description="The posture before it moves (the ready pose)" causality="parameter" variability="fixed" initial="exact" declaredType="Angle" min="-1000000000000000.0" max="1000000000000000.0" start="0.0 -0.7853981633974483 0.0 -2.356194490192345 0.0 1.5707963267948966 0.7853981633974483">
      <Dimension start="7"/>
    </Float64>
    <Float64 name="F_contact" valueReference="28" description="The table's force on the flange (PandaJoints' F_contact): added to the push in F_ext" causality="input" variability="continuous" declaredType="Force" min="-1000000000000000.0" max="1000000000000000.0" start="0.0 0.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="p_d" valueReference="29" description="Goal position" causality="output" variability="continuous" declaredType="Position">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="R_d" valueReference="30" description="Goal orientation, a rotation matrix" causality="output" variability="continuous">
      <Dimension start="3"/>
      <Dimension start="3"/>
    </Float64>
    <Float64 name="v_d" valueReference="31" description="Goal twist (m/s, rad/s)" causality="output" variability="continuous">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="a_d" valueReference="32" description="Goal twist rate (m/s2, rad/s2)" causality="output" variability="continuous">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="Lambda_v" valueReference="33" description="Time-varying part of the desired inertia" causality="output" variability="continuous">
      <Dimension start="6"/>
      <Dimension start="6"/>
    </Float64>
    <Float64 name="D_v" valueReference="34" description="Time-varying part of the desired damping (0)" causality="output" variability="continuous">
      <Dimension start="6"/>
      <Dimension start="6"/>
    </Float64>
    <Float64 name="K_v" valueReference="35" description="Time-varying part of the desired stiffness" causality="output" variability="continuous">
      <Dimension start="6"/>
      <Dimension start="6"/>
    </Float64>
    <Float64 name="q_ns" valueReference="36" description="The null space's posture" causality="output" variability="continuous" declaredType="Angle">
      <Dimension start="7"/>
    </Float64>
    <Float64 name="F_ext" valueReference="37" description="What a wrist sensor reads: the push plus the table's force (to the pose controller's F_ext)" causality="output" variability="continuous">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="F_push" valueReference="38" description="The push on the flange, [force; torque] (to PandaJoints' F_flange)" causality="output" variability="continuous">
      <Dimension start="6"/>
    </Float64>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="29" dependencies=""/>
    <Output valueReference="30" dependencies=""/>
    <Output valueReference="31" dependencies=""/>
    <Output valueReference="32" dependencies=""/>
    <Output valueReference="33" dependencies=""/>
    <Output valueReference="34" dependencies=""/>
    <Output valueReference="35" dependencies=""/>
    <Output valueReference="36" dependencies=""/>
    <Output valueReference="37" dependencies=""/>
    <Output valueReference="38" dependencies=""/>
    <InitialUnknown valueReference="29" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27"/>
    <InitialUnknown valueReference="30" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27"/>
    <InitialUnknown valueReference="31" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27"/>
    <InitialUnknown valueReference="32" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27"/>
    <InitialUnknown valueReference="33" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27"/>
    <InitialUnknown valueReference="34" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27"/>
    <InitialUnknown valueReference="35" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27"/>
    <InitialUnknown valueReference="36" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27"/>
    <InitialUnknown valueReference="37" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27"/>
    <InitialUnknown valueReference="38" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27"/>
  </ModelStructure>
</fmiModelDescription>
