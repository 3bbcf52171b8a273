<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="TankImpedanceController" guid="{6ff753a5-e6b1-5a0d-afb3-282cdff01bb6}" description="Time-varying impedance controller with an energy tank (1 DOF): computes the robot force F_tau that makes the robot behave like Lambda_d(t) e'' + D_d(t) e' + K_d(t) e = F_ext while the tank keeps the loop passive" author="The tank-impedance developers" version="0.1.0" copyright="Copyright (c) 2026 The tank-impedance developers" license="MIT OR Apache-2.0" generationTool="tank-impedance 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="TankImpedanceController" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <SimpleType name="ControllerKind" description="Which controller computes F_tau">
      <Enumeration>
        <Item name="conventional" value="1" description="The desired impedance (18) applied directly, no tank (unprotected baseline)"/>
        <Item name="quadratic" value="2" description="Energy tank with T = x_t^2/2 (eqs. 36-37)"/>
        <Item name="exponential" value="3" description="Energy tank with T = exp(x_t) (eqs. 25-29)"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="TankUpdate" description="How the tank is updated between communication points">
      <Enumeration>
        <Item name="exact" value="1" description="Discrete-time energy bookkeeping: passive at any step size"/>
        <Item name="paper" value="2" description="The paper's ODE (25)/(36), forward Euler: for testing the paper's claims"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="ForceSensing" description="What the measured external force does within a step">
      <Enumeration>
        <Item name="held" value="1" description="F_ext is held by the plant over each step (the paper's experiment)"/>
        <Item name="continuous" value="2" description="F_ext is a contact force sampled while it changes: its work is booked by the trapezoid"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="RobotModelSource" description="Where the controller takes its robot model from">
      <Enumeration>
        <Item name="parameters" value="1" description="The constant parameters Lambda and mu"/>
        <Item name="inputs" value="2" description="The inputs Lambda_m and mu_m, read every step: a robot whose dynamics change with its configuration"/>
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
    <ScalarVariable name="controller" valueReference="0" description="Controller: conventional, quadratic or exponential tank" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="ControllerKind" start="3"/>
    </ScalarVariable>
    <ScalarVariable name="tank_update" valueReference="1" description="Tank update: exact bookkeeping or the paper's ODE" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="TankUpdate" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c" valueReference="2" description="Constant part of the desired inertia (eq. 22), SPD" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="-1000000000000000.0" max="1000000000000000.0" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c" valueReference="3" description="Constant part of the desired damping (eq. 22), PSD; its dissipation fills the tank" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="-1000000000000000.0" max="1000000000000000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c" valueReference="4" description="Constant part of the desired stiffness (eq. 22), PSD" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-1000000000000000.0" max="1000000000000000.0" start="12.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_max" valueReference="5" description="Tank capacity: energy beyond it is dissipated (eq. 8)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="J" min="0.0" max="1000000000000000.0" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_min" valueReference="6" description="Tank reserve (eq. 26): the valve plans each step to keep T &gt;= T_min; with an exact robot model T undershoots it by at most 25 % of T_min (docs/controller.md 6), and under model error or actuator saturation T can go lower, even negative" causality="parameter" variability="fixed" initial="exact">
      <Real unit="J" min="0.0" max="1000000000000000.0" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="T_0" valueReference="7" description="Initial tank energy, in [0, T_max]; below T_min the valve stays closed until the damper has refilled the tank" causality="parameter" variability="fixed" initial="exact">
      <Real unit="J" min="0.0" max="1000000000000000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda" valueReference="8" description="Robot inertia used for compensation (eq. 29), SPD" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="-1000000000000000.0" max="1000000000000000.0" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu" valueReference="9" description="Robot damping/Coriolis matrix used for compensation (eq. 29)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="-1000000000000000.0" max="1000000000000000.0" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="F_max" valueReference="10" description="Actuator limit per component of F_tau (1e300 or more, the default, or INF: unlimited)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.0" start="1e300"/>
    </ScalarVariable>
    <ScalarVariable name="inertia_floor" valueReference="11" description="Smallest realised desired inertia, as a fraction of the smallest eigenvalue of Lambda_c (tank controllers)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" max="1.0" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="step_size_hint" valueReference="12" description="Communication step the tank plans its first step for; later steps plan for the previous step's size" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" max="1000000000000000.0" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="x" valueReference="13" description="Measured robot position" causality="input" variability="continuous">
      <Real unit="m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="v" valueReference="14" description="Measured robot velocity" causality="input" variability="continuous">
      <Real unit="m/s" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_ext" valueReference="15" description="Measured external force" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="x_d" valueReference="16" description="Desired position" causality="input" variability="continuous">
      <Real unit="m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="v_d" valueReference="17" description="Desired velocity" causality="input" variability="continuous">
      <Real unit="m/s" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="a_d" valueReference="18" description="Desired acceleration" causality="input" variability="continuous">
      <Real unit="m/s2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v" valueReference="19" description="Time-varying part of the desired inertia (eq. 22): Lambda_d(t) = Lambda_c + Lambda_v(t)" causality="input" variability="continuous">
      <Real unit="kg" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v" valueReference="20" description="Time-varying part of the desired damping (eq. 22): D_d(t) = D_c + D_v(t)" causality="input" variability="continuous">
      <Real unit="N.s/m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v" valueReference="21" description="Time-varying part of the desired stiffness (eq. 22): K_d(t) = K_c + K_v(t)" causality="input" variability="continuous">
      <Real unit="N/m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_g" valueReference="22" description="Gravity compensation force" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_tau" valueReference="23" description="Control force, held over the next step" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="e" valueReference="24" description="Tracking error x - x_d" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="T" valueReference="25" description="Tank energy at this communication point (0 without a tank)" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="x_t" valueReference="26" description="Tank state: ln T or sqrt(2 T) (0 without a tank)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="sigma" valueReference="27" description="1 if the step that ended stored all its energy, 0 if the full tank refused some (paper update: eq. 8)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="valve" valueReference="28" description="Fraction of the time-varying impedance the tank lets through, in [0, 1]" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="P_tank" valueReference="29" description="Power drawn from the tank over the step that ended" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="passivity_margin" valueReference="30" description="Integral of e'.F_ext minus the storage increase W(t) - W(0); &gt;= 0 while passive" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="h_max" valueReference="31" description="Longest communication step the master will take (tank controllers): each step is planned for max(previous step, h_max). A master that varies its step must set it; 0 plans for the previous step, exact only for constant steps" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="model_error_gain" valueReference="32" description="Rate at which the tank controllers' estimate of the robot-model error follows each step's measurement; the estimate is cancelled over the next step. 0 (default) trusts the model, as the paper does; 0.5 is recommended when a robot (real or simulated) is in the loop, never when x and v are signals the force does not move (the estimate would wind up)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="model_error_energy" valueReference="33" description="Tank energy the plant took (&lt; 0) or gave beyond what the valve predicted, summed since the start: the cost of model error and of steps longer than planned (about 1e-12 J with an exact model)" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="F_model_error" valueReference="34" description="Force by which the robot model was wrong over the step that ended, Lambda (x''_measured - x''_model); 0 while exact to 1e-6" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="force_sensing" valueReference="35" description="F_ext: held by the plant over each step (the paper's experiment), or a contact force sampled while it changes (its work booked by the trapezoid)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="ForceSensing" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="controller_code" valueReference="36" description="Which controller computes F_tau as an Integer, for importers without Enumerations: 1 = conventional, 2 = quadratic, 3 = exponential; 0 uses controller" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="3" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tank_update_code" valueReference="37" description="How the tank is updated between communication points as an Integer, for importers without Enumerations: 1 = exact, 2 = paper; 0 uses tank_update" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="force_sensing_code" valueReference="38" description="What the measured external force does within a step as an Integer, for importers without Enumerations: 1 = held, 2 = continuous; 0 uses force_sensing" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="reference_energy" valueReference="39" description="Energy the reference's jumps added to the error's storage (&lt; 0: took), summed since the start: a new goal, a jump of v_d or a master's first step. Booked here, not charged to the tank; passivity_margin counts it as supplied (docs/controller.md 14)" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="robot_model" valueReference="40" description="Robot model used for compensation: the constant parameters Lambda and mu, or the inputs Lambda_m and mu_m read every step (a robot whose dynamics change with its configuration, eq. 11)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="RobotModelSource" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="robot_model_code" valueReference="41" description="Where the controller takes its robot model from as an Integer, for importers without Enumerations: 1 = parameters, 2 = inputs; 0 uses robot_model" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_m" valueReference="42" description="Robot inertia Lambda(x) at this step, read when robot_model = inputs (eq. 11): symmetric to 1e-9 relative, positive definite" causality="input" variability="continuous">
      <Real unit="kg" min="-1000000000000000.0" max="1000000000000000.0" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_m" valueReference="43" description="Robot Coriolis/damping matrix mu(x, x') at this step, read when robot_model = inputs (eq. 11)" causality="input" variability="continuous">
      <Real unit="N.s/m" min="-1000000000000000.0" max="1000000000000000.0" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="actuation_delay" valueReference="44" description="Samples by which the plant holds F_tau late beyond the master's call order (a robot's cycle between reading the state and applying the torque): the tank controllers plan each force for the state at which it acts. A master that passes F_tau on from before it set the inputs (a Jacobi master: fmpy's SSP loop, libcosim) is detected and adds 1. At most 4 in all" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="3" start="0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="24" dependencies="14 15 16 17 18 19 23 20 21 22 43 44"/>
      <Unknown index="25" dependencies="14 17"/>
      <Unknown index="26" dependencies="14 15 17 18 19 16 20 22"/>
      <Unknown index="27" dependencies="14 15 17 18 19 16 20 22"/>
      <Unknown index="28" dependencies="14 15 17 18 19 16 20 22"/>
      <Unknown index="29" dependencies="14 15 16 17 18 19 23 20 21 22 43 44"/>
      <Unknown index="30" dependencies="14 15 17 18 19 16 20 22"/>
      <Unknown index="31" dependencies="14 15 17 18 19 16 20 22"/>
      <Unknown index="34" dependencies="14 15 17 18 19 16 20 22"/>
      <Unknown index="35" dependencies="14 15 17 18 19 16 20 22 43 44"/>
      <Unknown index="40" dependencies="14 15 17 18 19 16 20 22"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="24" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 32 33 36 37 38 39 41 42 43 44 45"/>
      <Unknown index="25" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 17 32 33 36 37 38 39 41 42 45"/>
      <Unknown index="26" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 32 33 36 37 38 39 41 42 45"/>
      <Unknown index="27" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 32 33 36 37 38 39 41 42 45"/>
      <Unknown index="28" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 32 33 36 37 38 39 41 42 45"/>
      <Unknown index="29" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 32 33 36 37 38 39 41 42 43 44 45"/>
      <Unknown index="30" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 32 33 36 37 38 39 41 42 45"/>
      <Unknown index="31" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 32 33 36 37 38 39 41 42 45"/>
      <Unknown index="34" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 32 33 36 37 38 39 41 42 45"/>
      <Unknown index="35" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 32 33 36 37 38 39 41 42 43 44 45"/>
      <Unknown index="40" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 32 33 36 37 38 39 41 42 45"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
