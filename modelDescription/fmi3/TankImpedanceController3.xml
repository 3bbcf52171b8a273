<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="TankImpedanceController3" instantiationToken="{b37933e6-ef80-5c59-bec5-ce7a243dc076}" description="Time-varying impedance controller with an energy tank (3 DOF): computes the robot force F_tau that makes the robot behave like Lambda_d(t) e'' + D_d(t) e' + K_d(t) e = F_ext while the tank keeps the loop passive" author="The tank-impedance developers" version="0.1.0" copyright="Copyright (c) 2026 The tank-impedance developers" license="MIT OR Apache-2.0" generationTool="tank-impedance 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="TankImpedanceController3" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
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
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="W">
      <BaseUnit kg="1" m="2" s="-3"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="Position" unit="m"/>
    <Float64Type name="Velocity" unit="m/s"/>
    <Float64Type name="Acceleration" unit="m/s2"/>
    <Float64Type name="Mass" unit="kg"/>
    <Float64Type name="Force" unit="N"/>
    <Float64Type name="Damping" unit="N.s/m"/>
    <Float64Type name="Stiffness" unit="N/m"/>
    <Float64Type name="Energy" unit="J"/>
    <Float64Type name="Power" unit="W"/>
    <Float64Type name="Time" unit="s"/>
    <EnumerationType name="ControllerKind" description="Which controller computes F_tau">
      <Item name="conventional" value="1" description="The desired impedance (18) applied directly, no tank (unprotected baseline)"/>
      <Item name="quadratic" value="2" description="Energy tank with T = x_t^2/2 (eqs. 36-37)"/>
      <Item name="exponential" value="3" description="Energy tank with T = exp(x_t) (eqs. 25-29)"/>
    </EnumerationType>
    <EnumerationType name="TankUpdate" description="How the tank is updated between communication points">
      <Item name="exact" value="1" description="Discrete-time energy bookkeeping: passive at any step size"/>
      <Item name="paper" value="2" description="The paper's ODE (25)/(36), forward Euler: for testing the paper's claims"/>
    </EnumerationType>
    <EnumerationType name="ForceSensing" description="What the measured external force does within a step">
      <Item name="held" value="1" description="F_ext is held by the plant over each step (the paper's experiment)"/>
      <Item name="continuous" value="2" description="F_ext is a contact force sampled while it changes: its work is booked by the trapezoid"/>
    </EnumerationType>
    <EnumerationType name="RobotModelSource" description="Where the controller takes its robot model from">
      <Item name="parameters" value="1" description="The constant parameters Lambda and mu"/>
      <Item name="inputs" value="2" description="The inputs Lambda_m and mu_m, read every step: a robot whose dynamics change with its configuration"/>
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
    <Enumeration name="controller" valueReference="1" description="Controller: conventional, quadratic or exponential tank" causality="parameter" variability="fixed" initial="exact" declaredType="ControllerKind" start="3"/>
    <Enumeration name="tank_update" valueReference="2" description="Tank update: exact bookkeeping or the paper's ODE" causality="parameter" variability="fixed" initial="exact" declaredType="TankUpdate" start="1"/>
    <Float64 name="Lambda_c" valueReference="3" description="Constant part of the desired inertia (eq. 22), SPD" causality="parameter" variability="fixed" initial="exact" declaredType="Mass" min="-1000000000000000.0" max="1000000000000000.0" start="10.0 0.0 0.0 0.0 10.0 0.0 0.0 0.0 10.0">
      <Dimension start="3"/>
      <Dimension start="3"/>
    </Float64>
    <Float64 name="D_c" valueReference="4" description="Constant part of the desired damping (eq. 22), PSD; its dissipation fills the tank" causality="parameter" variability="fixed" initial="exact" declaredType="Damping" min="-1000000000000000.0" max="1000000000000000.0" start="1.0 0.0 0.0 0.0 1.0 0.0 0.0 0.0 1.0">
      <Dimension start="3"/>
      <Dimension start="3"/>
    </Float64>
    <Float64 name="K_c" valueReference="5" description="Constant part of the desired stiffness (eq. 22), PSD" causality="parameter" variability="fixed" initial="exact" declaredType="Stiffness" min="-1000000000000000.0" max="1000000000000000.0" start="12.0 0.0 0.0 0.0 12.0 0.0 0.0 0.0 12.0">
      <Dimension start="3"/>
      <Dimension start="3"/>
    </Float64>
    <Float64 name="T_max" valueReference="6" description="Tank capacity: energy beyond it is dissipated (eq. 8)" causality="parameter" variability="fixed" initial="exact" declaredType="Energy" min="0.0" max="1000000000000000.0" start="20.0"/>
    <Float64 name="T_min" valueReference="7" description="Tank reserve (eq. 26): the valve plans each step to keep T &gt;= T_min; with an exact robot model T undershoots it by at most 25 % of T_min (docs/controller.md 6), and under model error or actuator saturation T can go lower, even negative" causality="parameter" variability="fixed" initial="exact" declaredType="Energy" min="0.0" max="1000000000000000.0" start="0.1"/>
    <Float64 name="T_0" valueReference="8" description="Initial tank energy, in [0, T_max]; below T_min the valve stays closed until the damper has refilled the tank" causality="parameter" variability="fixed" initial="exact" declaredType="Energy" min="0.0" max="1000000000000000.0" start="1.0"/>
    <Float64 name="Lambda" valueReference="9" description="Robot inertia used for compensation (eq. 29), SPD" causality="parameter" variability="fixed" initial="exact" declaredType="Mass" min="-1000000000000000.0" max="1000000000000000.0" start="10.0 0.0 0.0 0.0 10.0 0.0 0.0 0.0 10.0">
      <Dimension start="3"/>
      <Dimension start="3"/>
    </Float64>
    <Float64 name="mu" valueReference="10" description="Robot damping/Coriolis matrix used for compensation (eq. 29)" causality="parameter" variability="fixed" initial="exact" declaredType="Damping" min="-1000000000000000.0" max="1000000000000000.0" start="0.05 0.0 0.0 0.0 0.05 0.0 0.0 0.0 0.05">
      <Dimension start="3"/>
      <Dimension start="3"/>
    </Float64>
    <Float64 name="F_max" valueReference="11" description="Actuator limit per component of F_tau (1e300 or more, the default, or INF: unlimited)" causality="parameter" variability="fixed" initial="exact" declaredType="Force" min="0.0" start="1e300"/>
    <Float64 name="inertia_floor" valueReference="12" description="Smallest realised desired inertia, as a fraction of the smallest eigenvalue of Lambda_c (tank controllers)" causality="parameter" variability="fixed" initial="exact" min="0.0" max="1.0" start="0.1"/>
    <Float64 name="step_size_hint" valueReference="13" description="Communication step the tank plans its first step for; later steps plan for the previous step's size" causality="parameter" variability="fixed" initial="exact" declaredType="Time" min="0.0" max="1000000000000000.0" start="0.001"/>
    <Float64 name="x" valueReference="14" description="Measured robot position" causality="input" variability="continuous" declaredType="Position" min="-1000000000000000.0" max="1000000000000000.0" start="0.0 0.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="v" valueReference="15" description="Measured robot velocity" causality="input" variability="continuous" declaredType="Velocity" min="-1000000000000000.0" max="1000000000000000.0" start="0.0 0.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="F_ext" valueReference="16" description="Measured external force" causality="input" variability="continuous" declaredType="Force" min="-1000000000000000.0" max="1000000000000000.0" start="0.0 0.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="x_d" valueReference="17" description="Desired position" causality="input" variability="continuous" declaredType="Position" min="-1000000000000000.0" max="1000000000000000.0" start="0.0 0.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="v_d" valueReference="18" description="Desired velocity" causality="input" variability="continuous" declaredType="Velocity" min="-1000000000000000.0" max="1000000000000000.0" start="0.0 0.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="a_d" valueReference="19" description="Desired acceleration" causality="input" variability="continuous" declaredType="Acceleration" min="-1000000000000000.0" max="1000000000000000.0" start="0.0 0.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="Lambda_v" valueReference="20" description="Time-varying part of the desired inertia (eq. 22): Lambda_d(t) = Lambda_c + Lambda_v(t)" causality="input" variability="continuous" declaredType="Mass" min="-1000000000000000.0" max="1000000000000000.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="3"/>
      <Dimension start="3"/>
    </Float64>
    <Float64 name="D_v" valueReference="21" description="Time-varying part of the desired damping (eq. 22): D_d(t) = D_c + D_v(t)" causality="input" variability="continuous" declaredType="Damping" min="-1000000000000000.0" max="1000000000000000.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="3"/>
      <Dimension start="3"/>
    </Float64>
    <Float64 name="K_v" valueReference="22" description="Time-varying part of the desired stiffness (eq. 22): K_d(t) = K_c + K_v(t)" causality="input" variability="continuous" declaredType="Stiffness" min="-1000000000000000.0" max="1000000000000000.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="3"/>
      <Dimension start="3"/>
    </Float64>
    <Float64 name="F_g" valueReference="23" description="Gravity compensation force" causality="input" variability="continuous" declaredType="Force" min="-1000000000000000.0" max="1000000000000000.0" start="0.0 0.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="F_tau" valueReference="24" description="Control force, held over the next step" causality="output" variability="continuous" declaredType="Force">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="e" valueReference="25" description="Tracking error x - x_d" causality="output" variability="continuous" declaredType="Position">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="T" valueReference="26" description="Tank energy at this communication point (0 without a tank)" causality="output" variability="continuous" declaredType="Energy"/>
    <Float64 name="x_t" valueReference="27" description="Tank state: ln T or sqrt(2 T) (0 without a tank)" causality="output" variability="continuous"/>
    <Float64 name="sigma" valueReference="28" description="1 if the step that ended stored all its energy, 0 if the full tank refused some (paper update: eq. 8)" causality="output" variability="continuous"/>
    <Float64 name="valve" valueReference="29" description="Fraction of the time-varying impedance the tank lets through, in [0, 1]" causality="output" variability="continuous"/>
    <Float64 name="P_tank" valueReference="30" description="Power drawn from the tank over the step that ended" causality="output" variability="continuous" declaredType="Power"/>
    <Float64 name="passivity_margin" valueReference="31" description="Integral of e'.F_ext minus the storage increase W(t) - W(0); &gt;= 0 while passive" causality="output" variability="continuous" declaredType="Energy"/>
    <Float64 name="h_max" valueReference="32" description="Longest communication step the master will take (tank controllers): each step is planned for max(previous step, h_max). A master that varies its step must set it; 0 plans for the previous step, exact only for constant steps" causality="parameter" variability="fixed" initial="exact" declaredType="Time" min="0.0" max="1000000000000000.0" start="0.0"/>
    <Float64 name="model_error_gain" valueReference="33" description="Rate at which the tank controllers' estimate of the robot-model error follows each step's measurement; the estimate is cancelled over the next step. 0 (default) trusts the model, as the paper does; 0.5 is recommended when a robot (real or simulated) is in the loop, never when x and v are signals the force does not move (the estimate would wind up)" causality="parameter" variability="fixed" initial="exact" min="0.0" max="1.0" start="0.0"/>
    <Float64 name="model_error_energy" valueReference="34" description="Tank energy the plant took (&lt; 0) or gave beyond what the valve predicted, summed since the start: the cost of model error and of steps longer than planned (about 1e-12 J with an exact model)" causality="output" variability="continuous" declaredType="Energy"/>
    <Float64 name="F_model_error" valueReference="35" description="Force by which the robot model was wrong over the step that ended, Lambda (x''_measured - x''_model); 0 while exact to 1e-6" causality="output" variability="continuous" declaredType="Force">
      <Dimension start="3"/>
    </Float64>
    <Enumeration name="force_sensing" valueReference="36" description="F_ext: held by the plant over each step (the paper's experiment), or a contact force sampled while it changes (its work booked by the trapezoid)" causality="parameter" variability="fixed" initial="exact" declaredType="ForceSensing" start="1"/>
    <Int32 name="controller_code" valueReference="37" description="Which controller computes F_tau as an Integer, for importers without Enumerations: 1 = conventional, 2 = quadratic, 3 = exponential; 0 uses controller" causality="parameter" variability="fixed" initial="exact" min="0" max="3" start="0"/>
    <Int32 name="tank_update_code" valueReference="38" description="How the tank is updated between communication points as an Integer, for importers without Enumerations: 1 = exact, 2 = paper; 0 uses tank_update" causality="parameter" variability="fixed" initial="exact" min="0" max="2" start="0"/>
    <Int32 name="force_sensing_code" valueReference="39" description="What the measured external force does within a step as an Integer, for importers without Enumerations: 1 = held, 2 = continuous; 0 uses force_sensing" causality="parameter" variability="fixed" initial="exact" min="0" max="2" start="0"/>
    <Float64 name="reference_energy" valueReference="40" description="Energy the reference's jumps added to the error's storage (&lt; 0: took), summed since the start: a new goal, a jump of v_d or a master's first step. Booked here, not charged to the tank; passivity_margin counts it as supplied (docs/controller.md 14)" causality="output" variability="continuous" declaredType="Energy"/>
    <Enumeration name="robot_model" valueReference="41" description="Robot model used for compensation: the constant parameters Lambda and mu, or the inputs Lambda_m and mu_m read every step (a robot whose dynamics change with its configuration, eq. 11)" causality="parameter" variability="fixed" initial="exact" declaredType="RobotModelSource" start="1"/>
    <Int32 name="robot_model_code" valueReference="42" description="Where the controller takes its robot model from as an Integer, for importers without Enumerations: 1 = parameters, 2 = inputs; 0 uses robot_model" causality="parameter" variability="fixed" initial="exact" min="0" max="2" start="0"/>
    <Float64 name="Lambda_m" valueReference="43" description="Robot inertia Lambda(x) at this step, read when robot_model = inputs (eq. 11): symmetric to 1e-9 relative, positive definite" causality="input" variability="continuous" declaredType="Mass" min="-1000000000000000.0" max="1000000000000000.0" start="10.0 0.0 0.0 0.0 10.0 0.0 0.0 0.0 10.0">
      <Dimension start="3"/>
      <Dimension start="3"/>
    </Float64>
    <Float64 name="mu_m" valueReference="44" description="Robot Coriolis/damping matrix mu(x, x') at this step, read when robot_model = inputs (eq. 11)" causality="input" variability="continuous" declaredType="Damping" min="-1000000000000000.0" max="1000000000000000.0" start="0.05 0.0 0.0 0.0 0.05 0.0 0.0 0.0 0.05">
      <Dimension start="3"/>
      <Dimension start="3"/>
    </Float64>
    <Int32 name="actuation_delay" valueReference="45" description="Samples by which the plant holds F_tau late beyond the master's call order (a robot's cycle between reading the state and applying the torque): the tank controllers plan each force for the state at which it acts. A master that passes F_tau on from before it set the inputs (a Jacobi master: fmpy's SSP loop, libcosim) is detected and adds 1. At most 4 in all" causality="parameter" variability="fixed" initial="exact" min="0" max="3" start="0"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="24" dependencies="14 15 16 17 18 19 20 21 22 23 43 44"/>
    <Output valueReference="25" dependencies="14 17"/>
    <Output valueReference="26" dependencies="14 15 16 17 18 19 20 22"/>
    <Output valueReference="27" dependencies="14 15 16 17 18 19 20 22"/>
    <Output valueReference="28" dependencies="14 15 16 17 18 19 20 22"/>
    <Output valueReference="29" dependencies="14 15 16 17 18 19 20 21 22 23 43 44"/>
    <Output valueReference="30" dependencies="14 15 16 17 18 19 20 22"/>
    <Output valueReference="31" dependencies="14 15 16 17 18 19 20 22"/>
    <Output valueReference="34" dependencies="14 15 16 17 18 19 20 22"/>
    <Output valueReference="35" dependencies="14 15 16 17 18 19 20 22 43 44"/>
    <Output valueReference="40" dependencies="14 15 16 17 18 19 20 22"/>
    <InitialUnknown valueReference="24" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 32 33 36 37 38 39 41 42 43 44 45"/>
    <InitialUnknown valueReference="25" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 17 32 33 36 37 38 39 41 42 45"/>
    <InitialUnknown valueReference="26" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 32 33 36 37 38 39 41 42 45"/>
    <InitialUnknown valueReference="27" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 32 33 36 37 38 39 41 42 45"/>
    <InitialUnknown valueReference="28" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 32 33 36 37 38 39 41 42 45"/>
    <InitialUnknown valueReference="29" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 32 33 36 37 38 39 41 42 43 44 45"/>
    <InitialUnknown valueReference="30" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 32 33 36 37 38 39 41 42 45"/>
    <InitialUnknown valueReference="31" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 32 33 36 37 38 39 41 42 45"/>
    <InitialUnknown valueReference="34" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 32 33 36 37 38 39 41 42 45"/>
    <InitialUnknown valueReference="35" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 32 33 36 37 38 39 41 42 43 44 45"/>
    <InitialUnknown valueReference="40" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 32 33 36 37 38 39 41 42 45"/>
  </ModelStructure>
</fmiModelDescription>
