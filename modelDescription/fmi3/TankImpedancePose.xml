<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="TankImpedancePose" instantiationToken="{f690b18a-bcd1-5895-aaa6-43cd54b1d8ad}" description="Pose (position and orientation) impedance with an energy tank for a 7-joint torque-controlled arm: from q, dq, the flange's pose p, R and Jacobian J, and M, C, g (PandaJoints' outputs), the joint torques tau that make the flange behave like Lambda_d(t) dv' + D_d(t) dv + g(xi; K_d(t)) = F_ext on SE(3) while the tank keeps the loop passive; the redundant joints follow a posture in the null space; tau within the arm's bounds and rate" author="The tank-impedance developers" version="0.1.0" copyright="Copyright (c) 2026 The tank-impedance developers" license="MIT OR Apache-2.0" generationTool="tank-impedance 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="TankImpedancePose" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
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
    <Unit name="N.m/s">
      <BaseUnit kg="1" m="2" s="-3"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="Position" unit="m"/>
    <Float64Type name="Energy" unit="J"/>
    <Float64Type name="Time" unit="s"/>
    <Float64Type name="AngularVelocity" unit="rad/s"/>
    <Float64Type name="Angle" unit="rad"/>
    <Float64Type name="Torque" unit="N.m"/>
    <Float64Type name="Inertia" unit="kg.m2"/>
    <Float64Type name="RotationalDamping" unit="N.m.s/rad"/>
    <Float64Type name="RotationalStiffness" unit="N.m/rad"/>
    <Float64Type name="TorqueRate" unit="N.m/s"/>
    <EnumerationType name="ControllerKind" description="Which controller computes F_tau">
      <Item name="conventional" value="1" description="The desired impedance (18) applied directly, no tank (unprotected baseline)"/>
      <Item name="quadratic" value="2" description="Energy tank with T = x_t^2/2 (eqs. 36-37)"/>
      <Item name="exponential" value="3" description="Energy tank with T = exp(x_t) (eqs. 25-29)"/>
    </EnumerationType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Calls that return fmi3Error or fmi3Fatal, and why"/>
    <Category name="logStatusWarning" description="Calls that return fmi3Warning or fmi3Discard, and why"/>
    <Category name="logEvents" description="Lifecycle: instantiation, initialization, reset, state save and restore"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="10.0" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous" declaredType="Time"/>
    <Enumeration name="controller" valueReference="1" description="Controller: conventional (no tank), quadratic or exponential tank (the same forces under exact books)" causality="parameter" variability="fixed" initial="exact" declaredType="ControllerKind" start="3"/>
    <Int32 name="controller_code" valueReference="2" description="Which controller computes F_tau as an Integer, for importers without Enumerations: 1 = conventional, 2 = quadratic, 3 = exponential; 0 uses controller" causality="parameter" variability="fixed" initial="exact" min="0" max="3" start="0"/>
    <Float64 name="Lambda_c" valueReference="3" description="Constant part of the desired inertia (eq. 22), 6 x 6 SPD: kg on the translation, kg.m2 on the rotation" causality="parameter" variability="fixed" initial="exact" min="-1000000000000000.0" max="1000000000000000.0" start="2.0 0.0 0.0 0.0 0.0 0.0 0.0 2.0 0.0 0.0 0.0 0.0 0.0 0.0 2.0 0.0 0.0 0.0 0.0 0.0 0.0 0.05 0.0 0.0 0.0 0.0 0.0 0.0 0.05 0.0 0.0 0.0 0.0 0.0 0.0 0.05">
      <Dimension start="6"/>
      <Dimension start="6"/>
    </Float64>
    <Float64 name="D_c" valueReference="4" description="Constant part of the desired damping, PSD: its dissipation fills the tank" causality="parameter" variability="fixed" initial="exact" min="-1000000000000000.0" max="1000000000000000.0" start="20.784609690826528 0.0 0.0 0.0 0.0 0.0 0.0 20.784609690826528 0.0 0.0 0.0 0.0 0.0 0.0 20.784609690826528 0.0 0.0 0.0 0.0 0.0 0.0 0.7348469228349533 0.0 0.0 0.0 0.0 0.0 0.0 0.7348469228349533 0.0 0.0 0.0 0.0 0.0 0.0 0.7348469228349533">
      <Dimension start="6"/>
      <Dimension start="6"/>
    </Float64>
    <Float64 name="K_c" valueReference="5" description="Constant part of the desired stiffness of the pose spring 1/2 xi^T K xi, xi = [p - p_d; 2 eps], PSD: N/m, N.m/rad" causality="parameter" variability="fixed" initial="exact" min="-1000000000000000.0" max="1000000000000000.0" start="600.0 0.0 0.0 0.0 0.0 0.0 0.0 600.0 0.0 0.0 0.0 0.0 0.0 0.0 600.0 0.0 0.0 0.0 0.0 0.0 0.0 30.0 0.0 0.0 0.0 0.0 0.0 0.0 30.0 0.0 0.0 0.0 0.0 0.0 0.0 30.0">
      <Dimension start="6"/>
      <Dimension start="6"/>
    </Float64>
    <Float64 name="T_max" valueReference="6" description="Tank capacity" causality="parameter" variability="fixed" initial="exact" declaredType="Energy" min="0.0" max="1000000000000000.0" start="20.0"/>
    <Float64 name="T_min" valueReference="7" description="Tank reserve: the valve plans each step to keep T &gt;= T_min" causality="parameter" variability="fixed" initial="exact" declaredType="Energy" min="0.0" max="1000000000000000.0" start="0.1"/>
    <Float64 name="T_0" valueReference="8" description="Initial tank energy, in [0, T_max]" causality="parameter" variability="fixed" initial="exact" declaredType="Energy" min="0.0" max="1000000000000000.0" start="1.0"/>
    <Float64 name="K_ns" valueReference="9" description="Posture stiffness toward q_ns, in the null space of the flange's pose" causality="parameter" variability="fixed" initial="exact" declaredType="RotationalStiffness" min="0.0" max="1000000000000000.0" start="10.0"/>
    <Float64 name="D_ns" valueReference="10" description="Joint damping in the null space of the flange's pose" causality="parameter" variability="fixed" initial="exact" declaredType="RotationalDamping" min="0.0" max="1000000000000000.0" start="2.0"/>
    <Float64 name="inertia_floor" valueReference="11" description="Smallest realised eigenvalue of Lambda_d, as a fraction of Lambda_c's smallest" causality="parameter" variability="fixed" initial="exact" min="0.0" max="1.0" start="0.1"/>
    <Float64 name="tau_max" valueReference="12" description="Joint torque bound (the URDF's effort limit)" causality="parameter" variability="fixed" initial="exact" declaredType="Torque" min="0.0" max="1000000000000000.0" start="87.0 87.0 87.0 87.0 12.0 12.0 12.0">
      <Dimension start="7"/>
    </Float64>
    <Float64 name="tau_rate" valueReference="13" description="Largest rate of change of each joint torque (libfranka's kMaxTorqueRate)" causality="parameter" variability="fixed" initial="exact" declaredType="TorqueRate" min="0.0" max="1000000000000000.0" start="1000.0"/>
    <Float64 name="q_min" valueReference="14" description="Lower joint limit" causality="parameter" variability="fixed" initial="exact" declaredType="Angle" min="-1000000000000000.0" max="1000000000000000.0" start="-2.8973 -1.7628 -2.8973 -3.0718 -2.8973 -0.0175 -2.8973">
      <Dimension start="7"/>
    </Float64>
    <Float64 name="q_max" valueReference="15" description="Upper joint limit" causality="parameter" variability="fixed" initial="exact" declaredType="Angle" min="-1000000000000000.0" max="1000000000000000.0" start="2.8973 1.7628 2.8973 -0.0698 2.8973 3.7525 2.8973">
      <Dimension start="7"/>
    </Float64>
    <Float64 name="limit_margin" valueReference="16" description="A joint-limit spring pushes a joint back within this of its limit" causality="parameter" variability="fixed" initial="exact" declaredType="Angle" min="0.0" max="1000000000000000.0" start="0.1"/>
    <Float64 name="limit_stiffness" valueReference="17" description="Stiffness of the joint-limit spring (0: none)" causality="parameter" variability="fixed" initial="exact" declaredType="RotationalStiffness" min="0.0" max="1000000000000000.0" start="20.0"/>
    <Float64 name="step_size_hint" valueReference="18" description="Communication step the first step is planned for; later steps plan for the previous step's size" causality="parameter" variability="fixed" initial="exact" declaredType="Time" min="0.0" max="1000000000000000.0" start="0.001"/>
    <Float64 name="q" valueReference="19" description="Joint angle" causality="input" variability="continuous" declaredType="Angle" min="-1000000000000000.0" max="1000000000000000.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="7"/>
    </Float64>
    <Float64 name="dq" valueReference="20" description="Joint velocity" causality="input" variability="continuous" declaredType="AngularVelocity" min="-1000000000000000.0" max="1000000000000000.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="7"/>
    </Float64>
    <Float64 name="p" valueReference="21" description="Flange position, base frame" causality="input" variability="continuous" declaredType="Position" min="-1000000000000000.0" max="1000000000000000.0" start="0.0 0.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="R" valueReference="22" description="Flange orientation, a rotation matrix (base frame)" causality="input" variability="continuous" min="-1000000000000000.0" max="1000000000000000.0" start="1.0 0.0 0.0 0.0 1.0 0.0 0.0 0.0 1.0">
      <Dimension start="3"/>
      <Dimension start="3"/>
    </Float64>
    <Float64 name="J" valueReference="23" description="The flange's Jacobian in the base frame's axes: rows 1-3 linear, 4-6 angular velocity" causality="input" variability="continuous" min="-1000000000000000.0" max="1000000000000000.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="6"/>
      <Dimension start="7"/>
    </Float64>
    <Float64 name="M" valueReference="24" description="Joint-space inertia M(q), SPD (all zeros: no arm yet, tau holds g)" causality="input" variability="continuous" declaredType="Inertia" min="-1000000000000000.0" max="1000000000000000.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="7"/>
      <Dimension start="7"/>
    </Float64>
    <Float64 name="C" valueReference="25" description="Coriolis matrix C(q, dq)" causality="input" variability="continuous" declaredType="RotationalDamping" min="-1000000000000000.0" max="1000000000000000.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="7"/>
      <Dimension start="7"/>
    </Float64>
    <Float64 name="g" valueReference="26" description="Gravity torque g(q)" causality="input" variability="continuous" declaredType="Torque" min="-1000000000000000.0" max="1000000000000000.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="7"/>
    </Float64>
    <Float64 name="F_ext" valueReference="27" description="Sensed external wrench on the flange, base frame: force (N), then torque (N.m)" causality="input" variability="continuous" min="-1000000000000000.0" max="1000000000000000.0" start="0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="p_d" valueReference="28" description="Goal position, base frame" causality="input" variability="continuous" declaredType="Position" min="-1000000000000000.0" max="1000000000000000.0" start="0.0 0.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="R_d" valueReference="29" description="Goal orientation, a rotation matrix" causality="input" variability="continuous" min="-1000000000000000.0" max="1000000000000000.0" start="1.0 0.0 0.0 0.0 1.0 0.0 0.0 0.0 1.0">
      <Dimension start="3"/>
      <Dimension start="3"/>
    </Float64>
    <Float64 name="v_d" valueReference="30" description="Goal twist: velocity (m/s), angular velocity (rad/s), base frame" causality="input" variability="continuous" min="-1000000000000000.0" max="1000000000000000.0" start="0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="a_d" valueReference="31" description="Goal twist rate (m/s2, rad/s2)" causality="input" variability="continuous" min="-1000000000000000.0" max="1000000000000000.0" start="0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="Lambda_v" valueReference="32" description="Time-varying part of the desired inertia: Lambda_d(t) = Lambda_c + Lambda_v(t)" causality="input" variability="continuous" min="-1000000000000000.0" max="1000000000000000.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="6"/>
      <Dimension start="6"/>
    </Float64>
    <Float64 name="D_v" valueReference="33" description="Time-varying part of the desired damping" causality="input" variability="continuous" min="-1000000000000000.0" max="1000000000000000.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="6"/>
      <Dimension start="6"/>
    </Float64>
    <Float64 name="K_v" valueReference="34" description="Time-varying part of the desired stiffness" causality="input" variability="continuous" min="-1000000000000000.0" max="1000000000000000.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="6"/>
      <Dimension start="6"/>
    </Float64>
    <Float64 name="q_ns" valueReference="35" description="Posture the null space follows, as fast as the tank can pay for moving it" causality="input" variability="continuous" declaredType="Angle" min="-1000000000000000.0" max="1000000000000000.0" start="0.0 -0.7853981633974483 0.0 -2.356194490192345 0.0 1.5707963267948966 0.7853981633974483">
      <Dimension start="7"/>
    </Float64>
    <Float64 name="tau" valueReference="36" description="Joint torque, held over the next step" causality="output" variability="continuous" declaredType="Torque">
      <Dimension start="7"/>
    </Float64>
    <Float64 name="F" valueReference="37" description="The task wrench on the flange before the null space and the clamps" causality="output" variability="continuous">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="xi" valueReference="38" description="The pose error [p - p_d; 2 eps] (m, and about rad for small angles)" causality="output" variability="continuous">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="T" valueReference="39" description="Tank energy (0 without a tank)" causality="output" variability="continuous" declaredType="Energy"/>
    <Float64 name="valve" valueReference="40" description="Fraction of the time-varying impedance the tank lets through" causality="output" variability="continuous"/>
    <Float64 name="passivity_margin" valueReference="41" description="The port's work less the storage's increase since the start; &gt;= 0 while passive" causality="output" variability="continuous" declaredType="Energy"/>
    <Float64 name="clamped" valueReference="42" description="1 if a torque bound or the rate limit clamped tau" causality="output" variability="continuous"/>
    <Float64 name="reference_energy" valueReference="43" description="Energy the goal's jumps added to the storage (&lt; 0: took), summed since the start: booked here, not charged to the tank; passivity_margin counts it as supplied" causality="output" variability="continuous" declaredType="Energy"/>
    <Float64 name="posture_energy" valueReference="44" description="Energy the posture's moves put into its null-space spring (&lt; 0: returned), summed since the start: paid by the tank, which lets q_ns move only as fast as it can pay" causality="output" variability="continuous" declaredType="Energy"/>
    <Float64 name="q_ns_applied" valueReference="45" description="The posture the null space pulls toward: q_ns, or as far toward it as the tank could pay" causality="output" variability="continuous" declaredType="Angle">
      <Dimension start="7"/>
    </Float64>
    <Float64 name="goal_filter" valueReference="46" description="The goal used follows p_d, R_d as a critically damped second-order filter of this frequency, with v_d and a_d fed forward: a smooth goal passes unchanged, a jump (a new goal) is approached smoothly (0: off; a jump is then booked as reference_energy)" causality="parameter" variability="fixed" initial="exact" declaredType="AngularVelocity" min="0.0" max="1000000000000000.0" start="10.0"/>
    <Float64 name="impedance_filter" valueReference="47" description="Time constant of a first-order filter on K_d and D_d (0: off)" causality="parameter" variability="fixed" initial="exact" declaredType="Time" min="0.0" max="1000000000000000.0" start="0.02"/>
    <Float64 name="model_error_gain" valueReference="48" description="Gain of the model-error observer: the flange's twist rate is measured against what M, C, g, J predicted under the applied torque, and the estimate is cancelled in the next wrench (0: off; 0.5 with a robot in the loop; off by default, since an importer that replays recorded q, dq would wind it up)" causality="parameter" variability="fixed" initial="exact" min="0.0" max="1.0" start="0.0"/>
    <Float64 name="model_error" valueReference="49" description="The model error's estimate: the flange's twist rate beyond the model's prediction (m/s2, rad/s2; 0 without the observer)" causality="output" variability="continuous">
      <Dimension start="6"/>
    </Float64>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="36" dependencies="19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35"/>
    <Output valueReference="37" dependencies="19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35"/>
    <Output valueReference="38" dependencies="19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35"/>
    <Output valueReference="39" dependencies="19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35"/>
    <Output valueReference="40" dependencies="19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35"/>
    <Output valueReference="41" dependencies="19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35"/>
    <Output valueReference="42" dependencies="19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35"/>
    <Output valueReference="43" dependencies="19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35"/>
    <Output valueReference="44" dependencies="19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35"/>
    <Output valueReference="45" dependencies="19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35"/>
    <Output valueReference="49" dependencies="19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35"/>
    <InitialUnknown valueReference="36" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 46 47 48"/>
    <InitialUnknown valueReference="37" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 46 47 48"/>
    <InitialUnknown valueReference="38" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 46 47 48"/>
    <InitialUnknown valueReference="39" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 46 47 48"/>
    <InitialUnknown valueReference="40" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 46 47 48"/>
    <InitialUnknown valueReference="41" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 46 47 48"/>
    <InitialUnknown valueReference="42" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 46 47 48"/>
    <InitialUnknown valueReference="43" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 46 47 48"/>
    <InitialUnknown valueReference="44" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 46 47 48"/>
    <InitialUnknown valueReference="45" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 46 47 48"/>
    <InitialUnknown valueReference="49" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 46 47 48"/>
  </ModelStructure>
</fmiModelDescription>
