<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="TankImpedanceController3" guid="{b7a05d81-fd34-5492-98f4-eed56508303f}" description="Time-varying impedance controller with an energy tank (3 DOF): computes the robot force F_tau that makes the robot behave like Lambda_d(t) e'' + D_d(t) e' + K_d(t) e = F_ext while the tank keeps the loop passive" author="The tank-impedance developers" version="0.1.0" copyright="Copyright (c) 2026 The tank-impedance developers" license="MIT OR Apache-2.0" generationTool="tank-impedance 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="TankImpedanceController3" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <ScalarVariable name="Lambda_c[1,1]" valueReference="2" description="Constant part of the desired inertia (eq. 22), SPD (row 1, column 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="-1000000000000000.0" max="1000000000000000.0" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[1,2]" valueReference="3" description="Constant part of the desired inertia (eq. 22), SPD (row 1, column 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[1,3]" valueReference="4" description="Constant part of the desired inertia (eq. 22), SPD (row 1, column 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[2,1]" valueReference="5" description="Constant part of the desired inertia (eq. 22), SPD (row 2, column 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[2,2]" valueReference="6" description="Constant part of the desired inertia (eq. 22), SPD (row 2, column 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="-1000000000000000.0" max="1000000000000000.0" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[2,3]" valueReference="7" description="Constant part of the desired inertia (eq. 22), SPD (row 2, column 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[3,1]" valueReference="8" description="Constant part of the desired inertia (eq. 22), SPD (row 3, column 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[3,2]" valueReference="9" description="Constant part of the desired inertia (eq. 22), SPD (row 3, column 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[3,3]" valueReference="10" description="Constant part of the desired inertia (eq. 22), SPD (row 3, column 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="-1000000000000000.0" max="1000000000000000.0" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[1,1]" valueReference="11" description="Constant part of the desired damping (eq. 22), PSD; its dissipation fills the tank (row 1, column 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="-1000000000000000.0" max="1000000000000000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[1,2]" valueReference="12" description="Constant part of the desired damping (eq. 22), PSD; its dissipation fills the tank (row 1, column 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[1,3]" valueReference="13" description="Constant part of the desired damping (eq. 22), PSD; its dissipation fills the tank (row 1, column 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[2,1]" valueReference="14" description="Constant part of the desired damping (eq. 22), PSD; its dissipation fills the tank (row 2, column 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[2,2]" valueReference="15" description="Constant part of the desired damping (eq. 22), PSD; its dissipation fills the tank (row 2, column 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="-1000000000000000.0" max="1000000000000000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[2,3]" valueReference="16" description="Constant part of the desired damping (eq. 22), PSD; its dissipation fills the tank (row 2, column 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[3,1]" valueReference="17" description="Constant part of the desired damping (eq. 22), PSD; its dissipation fills the tank (row 3, column 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[3,2]" valueReference="18" description="Constant part of the desired damping (eq. 22), PSD; its dissipation fills the tank (row 3, column 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[3,3]" valueReference="19" description="Constant part of the desired damping (eq. 22), PSD; its dissipation fills the tank (row 3, column 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="-1000000000000000.0" max="1000000000000000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[1,1]" valueReference="20" description="Constant part of the desired stiffness (eq. 22), PSD (row 1, column 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-1000000000000000.0" max="1000000000000000.0" start="12.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[1,2]" valueReference="21" description="Constant part of the desired stiffness (eq. 22), PSD (row 1, column 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[1,3]" valueReference="22" description="Constant part of the desired stiffness (eq. 22), PSD (row 1, column 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[2,1]" valueReference="23" description="Constant part of the desired stiffness (eq. 22), PSD (row 2, column 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[2,2]" valueReference="24" description="Constant part of the desired stiffness (eq. 22), PSD (row 2, column 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-1000000000000000.0" max="1000000000000000.0" start="12.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[2,3]" valueReference="25" description="Constant part of the desired stiffness (eq. 22), PSD (row 2, column 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[3,1]" valueReference="26" description="Constant part of the desired stiffness (eq. 22), PSD (row 3, column 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[3,2]" valueReference="27" description="Constant part of the desired stiffness (eq. 22), PSD (row 3, column 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[3,3]" valueReference="28" description="Constant part of the desired stiffness (eq. 22), PSD (row 3, column 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-1000000000000000.0" max="1000000000000000.0" start="12.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_max" valueReference="29" description="Tank capacity: energy beyond it is dissipated (eq. 8)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="J" min="0.0" max="1000000000000000.0" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_min" valueReference="30" description="Tank reserve (eq. 26): the valve plans each step to keep T &gt;= T_min; with an exact robot model T undershoots it by at most 25 % of T_min (docs/controller.md 6), and under model error or actuator saturation T can go lower, even negative" causality="parameter" variability="fixed" initial="exact">
      <Real unit="J" min="0.0" max="1000000000000000.0" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="T_0" valueReference="31" description="Initial tank energy, in [0, T_max]; below T_min the valve stays closed until the damper has refilled the tank" causality="parameter" variability="fixed" initial="exact">
      <Real unit="J" min="0.0" max="1000000000000000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[1,1]" valueReference="32" description="Robot inertia used for compensation (eq. 29), SPD (row 1, column 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="-1000000000000000.0" max="1000000000000000.0" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[1,2]" valueReference="33" description="Robot inertia used for compensation (eq. 29), SPD (row 1, column 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[1,3]" valueReference="34" description="Robot inertia used for compensation (eq. 29), SPD (row 1, column 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[2,1]" valueReference="35" description="Robot inertia used for compensation (eq. 29), SPD (row 2, column 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[2,2]" valueReference="36" description="Robot inertia used for compensation (eq. 29), SPD (row 2, column 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="-1000000000000000.0" max="1000000000000000.0" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[2,3]" valueReference="37" description="Robot inertia used for compensation (eq. 29), SPD (row 2, column 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[3,1]" valueReference="38" description="Robot inertia used for compensation (eq. 29), SPD (row 3, column 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[3,2]" valueReference="39" description="Robot inertia used for compensation (eq. 29), SPD (row 3, column 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[3,3]" valueReference="40" description="Robot inertia used for compensation (eq. 29), SPD (row 3, column 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="-1000000000000000.0" max="1000000000000000.0" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu[1,1]" valueReference="41" description="Robot damping/Coriolis matrix used for compensation (eq. 29) (row 1, column 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="-1000000000000000.0" max="1000000000000000.0" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="mu[1,2]" valueReference="42" description="Robot damping/Coriolis matrix used for compensation (eq. 29) (row 1, column 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu[1,3]" valueReference="43" description="Robot damping/Coriolis matrix used for compensation (eq. 29) (row 1, column 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu[2,1]" valueReference="44" description="Robot damping/Coriolis matrix used for compensation (eq. 29) (row 2, column 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu[2,2]" valueReference="45" description="Robot damping/Coriolis matrix used for compensation (eq. 29) (row 2, column 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="-1000000000000000.0" max="1000000000000000.0" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="mu[2,3]" valueReference="46" description="Robot damping/Coriolis matrix used for compensation (eq. 29) (row 2, column 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu[3,1]" valueReference="47" description="Robot damping/Coriolis matrix used for compensation (eq. 29) (row 3, column 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu[3,2]" valueReference="48" description="Robot damping/Coriolis matrix used for compensation (eq. 29) (row 3, column 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu[3,3]" valueReference="49" description="Robot damping/Coriolis matrix used for compensation (eq. 29) (row 3, column 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="-1000000000000000.0" max="1000000000000000.0" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="F_max" valueReference="50" description="Actuator limit per component of F_tau (1e300 or more, the default, or INF: unlimited)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.0" start="1e300"/>
    </ScalarVariable>
    <ScalarVariable name="inertia_floor" valueReference="51" description="Smallest realised desired inertia, as a fraction of the smallest eigenvalue of Lambda_c (tank controllers)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" max="1.0" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="step_size_hint" valueReference="52" description="Communication step the tank plans its first step for; later steps plan for the previous step's size" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" max="1000000000000000.0" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="x[1]" valueReference="53" description="Measured robot position (axis 1)" causality="input" variability="continuous">
      <Real unit="m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="x[2]" valueReference="54" description="Measured robot position (axis 2)" causality="input" variability="continuous">
      <Real unit="m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="x[3]" valueReference="55" description="Measured robot position (axis 3)" causality="input" variability="continuous">
      <Real unit="m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="v[1]" valueReference="56" description="Measured robot velocity (axis 1)" causality="input" variability="continuous">
      <Real unit="m/s" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="v[2]" valueReference="57" description="Measured robot velocity (axis 2)" causality="input" variability="continuous">
      <Real unit="m/s" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="v[3]" valueReference="58" description="Measured robot velocity (axis 3)" causality="input" variability="continuous">
      <Real unit="m/s" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_ext[1]" valueReference="59" description="Measured external force (axis 1)" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_ext[2]" valueReference="60" description="Measured external force (axis 2)" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_ext[3]" valueReference="61" description="Measured external force (axis 3)" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="x_d[1]" valueReference="62" description="Desired position (axis 1)" causality="input" variability="continuous">
      <Real unit="m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="x_d[2]" valueReference="63" description="Desired position (axis 2)" causality="input" variability="continuous">
      <Real unit="m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="x_d[3]" valueReference="64" description="Desired position (axis 3)" causality="input" variability="continuous">
      <Real unit="m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="v_d[1]" valueReference="65" description="Desired velocity (axis 1)" causality="input" variability="continuous">
      <Real unit="m/s" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="v_d[2]" valueReference="66" description="Desired velocity (axis 2)" causality="input" variability="continuous">
      <Real unit="m/s" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="v_d[3]" valueReference="67" description="Desired velocity (axis 3)" causality="input" variability="continuous">
      <Real unit="m/s" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="a_d[1]" valueReference="68" description="Desired acceleration (axis 1)" causality="input" variability="continuous">
      <Real unit="m/s2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="a_d[2]" valueReference="69" description="Desired acceleration (axis 2)" causality="input" variability="continuous">
      <Real unit="m/s2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="a_d[3]" valueReference="70" description="Desired acceleration (axis 3)" causality="input" variability="continuous">
      <Real unit="m/s2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[1,1]" valueReference="71" description="Time-varying part of the desired inertia (eq. 22): Lambda_d(t) = Lambda_c + Lambda_v(t) (row 1, column 1)" causality="input" variability="continuous">
      <Real unit="kg" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[1,2]" valueReference="72" description="Time-varying part of the desired inertia (eq. 22): Lambda_d(t) = Lambda_c + Lambda_v(t) (row 1, column 2)" causality="input" variability="continuous">
      <Real unit="kg" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[1,3]" valueReference="73" description="Time-varying part of the desired inertia (eq. 22): Lambda_d(t) = Lambda_c + Lambda_v(t) (row 1, column 3)" causality="input" variability="continuous">
      <Real unit="kg" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[2,1]" valueReference="74" description="Time-varying part of the desired inertia (eq. 22): Lambda_d(t) = Lambda_c + Lambda_v(t) (row 2, column 1)" causality="input" variability="continuous">
      <Real unit="kg" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[2,2]" valueReference="75" description="Time-varying part of the desired inertia (eq. 22): Lambda_d(t) = Lambda_c + Lambda_v(t) (row 2, column 2)" causality="input" variability="continuous">
      <Real unit="kg" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[2,3]" valueReference="76" description="Time-varying part of the desired inertia (eq. 22): Lambda_d(t) = Lambda_c + Lambda_v(t) (row 2, column 3)" causality="input" variability="continuous">
      <Real unit="kg" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[3,1]" valueReference="77" description="Time-varying part of the desired inertia (eq. 22): Lambda_d(t) = Lambda_c + Lambda_v(t) (row 3, column 1)" causality="input" variability="continuous">
      <Real unit="kg" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[3,2]" valueReference="78" description="Time-varying part of the desired inertia (eq. 22): Lambda_d(t) = Lambda_c + Lambda_v(t) (row 3, column 2)" causality="input" variability="continuous">
      <Real unit="kg" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[3,3]" valueReference="79" description="Time-varying part of the desired inertia (eq. 22): Lambda_d(t) = Lambda_c + Lambda_v(t) (row 3, column 3)" causality="input" variability="continuous">
      <Real unit="kg" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[1,1]" valueReference="80" description="Time-varying part of the desired damping (eq. 22): D_d(t) = D_c + D_v(t) (row 1, column 1)" causality="input" variability="continuous">
      <Real unit="N.s/m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[1,2]" valueReference="81" description="Time-varying part of the desired damping (eq. 22): D_d(t) = D_c + D_v(t) (row 1, column 2)" causality="input" variability="continuous">
      <Real unit="N.s/m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[1,3]" valueReference="82" description="Time-varying part of the desired damping (eq. 22): D_d(t) = D_c + D_v(t) (row 1, column 3)" causality="input" variability="continuous">
      <Real unit="N.s/m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[2,1]" valueReference="83" description="Time-varying part of the desired damping (eq. 22): D_d(t) = D_c + D_v(t) (row 2, column 1)" causality="input" variability="continuous">
      <Real unit="N.s/m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[2,2]" valueReference="84" description="Time-varying part of the desired damping (eq. 22): D_d(t) = D_c + D_v(t) (row 2, column 2)" causality="input" variability="continuous">
      <Real unit="N.s/m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[2,3]" valueReference="85" description="Time-varying part of the desired damping (eq. 22): D_d(t) = D_c + D_v(t) (row 2, column 3)" causality="input" variability="continuous">
      <Real unit="N.s/m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[3,1]" valueReference="86" description="Time-varying part of the desired damping (eq. 22): D_d(t) = D_c + D_v(t) (row 3, column 1)" causality="input" variability="continuous">
      <Real unit="N.s/m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[3,2]" valueReference="87" description="Time-varying part of the desired damping (eq. 22): D_d(t) = D_c + D_v(t) (row 3, column 2)" causality="input" variability="continuous">
      <Real unit="N.s/m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[3,3]" valueReference="88" description="Time-varying part of the desired damping (eq. 22): D_d(t) = D_c + D_v(t) (row 3, column 3)" causality="input" variability="continuous">
      <Real unit="N.s/m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[1,1]" valueReference="89" description="Time-varying part of the desired stiffness (eq. 22): K_d(t) = K_c + K_v(t) (row 1, column 1)" causality="input" variability="continuous">
      <Real unit="N/m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[1,2]" valueReference="90" description="Time-varying part of the desired stiffness (eq. 22): K_d(t) = K_c + K_v(t) (row 1, column 2)" causality="input" variability="continuous">
      <Real unit="N/m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[1,3]" valueReference="91" description="Time-varying part of the desired stiffness (eq. 22): K_d(t) = K_c + K_v(t) (row 1, column 3)" causality="input" variability="continuous">
      <Real unit="N/m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[2,1]" valueReference="92" description="Time-varying part of the desired stiffness (eq. 22): K_d(t) = K_c + K_v(t) (row 2, column 1)" causality="input" variability="continuous">
      <Real unit="N/m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[2,2]" valueReference="93" description="Time-varying part of the desired stiffness (eq. 22): K_d(t) = K_c + K_v(t) (row 2, column 2)" causality="input" variability="continuous">
      <Real unit="N/m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[2,3]" valueReference="94" description="Time-varying part of the desired stiffness (eq. 22): K_d(t) = K_c + K_v(t) (row 2, column 3)" causality="input" variability="continuous">
      <Real unit="N/m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[3,1]" valueReference="95" description="Time-varying part of the desired stiffness (eq. 22): K_d(t) = K_c + K_v(t) (row 3, column 1)" causality="input" variability="continuous">
      <Real unit="N/m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[3,2]" valueReference="96" description="Time-varying part of the desired stiffness (eq. 22): K_d(t) = K_c + K_v(t) (row 3, column 2)" causality="input" variability="continuous">
      <Real unit="N/m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[3,3]" valueReference="97" description="Time-varying part of the desired stiffness (eq. 22): K_d(t) = K_c + K_v(t) (row 3, column 3)" causality="input" variability="continuous">
      <Real unit="N/m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_g[1]" valueReference="98" description="Gravity compensation force (axis 1)" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_g[2]" valueReference="99" description="Gravity compensation force (axis 2)" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_g[3]" valueReference="100" description="Gravity compensation force (axis 3)" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_tau[1]" valueReference="101" description="Control force, held over the next step (axis 1)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F_tau[2]" valueReference="102" description="Control force, held over the next step (axis 2)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F_tau[3]" valueReference="103" description="Control force, held over the next step (axis 3)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="e[1]" valueReference="104" description="Tracking error x - x_d (axis 1)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="e[2]" valueReference="105" description="Tracking error x - x_d (axis 2)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="e[3]" valueReference="106" description="Tracking error x - x_d (axis 3)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="T" valueReference="107" description="Tank energy at this communication point (0 without a tank)" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="x_t" valueReference="108" description="Tank state: ln T or sqrt(2 T) (0 without a tank)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="sigma" valueReference="109" description="1 if the step that ended stored all its energy, 0 if the full tank refused some (paper update: eq. 8)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="valve" valueReference="110" description="Fraction of the time-varying impedance the tank lets through, in [0, 1]" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="P_tank" valueReference="111" description="Power drawn from the tank over the step that ended" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="passivity_margin" valueReference="112" description="Integral of e'.F_ext minus the storage increase W(t) - W(0); &gt;= 0 while passive" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="h_max" valueReference="113" description="Longest communication step the master will take (tank controllers): each step is planned for max(previous step, h_max). A master that varies its step must set it; 0 plans for the previous step, exact only for constant steps" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="model_error_gain" valueReference="114" description="Rate at which the tank controllers' estimate of the robot-model error follows each step's measurement; the estimate is cancelled over the next step. 0 (default) trusts the model, as the paper does; 0.5 is recommended when a robot (real or simulated) is in the loop, never when x and v are signals the force does not move (the estimate would wind up)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="model_error_energy" valueReference="115" description="Tank energy the plant took (&lt; 0) or gave beyond what the valve predicted, summed since the start: the cost of model error and of steps longer than planned (about 1e-12 J with an exact model)" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="F_model_error[1]" valueReference="116" description="Force by which the robot model was wrong over the step that ended, Lambda (x''_measured - x''_model); 0 while exact to 1e-6 (axis 1)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F_model_error[2]" valueReference="117" description="Force by which the robot model was wrong over the step that ended, Lambda (x''_measured - x''_model); 0 while exact to 1e-6 (axis 2)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F_model_error[3]" valueReference="118" description="Force by which the robot model was wrong over the step that ended, Lambda (x''_measured - x''_model); 0 while exact to 1e-6 (axis 3)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="force_sensing" valueReference="119" description="F_ext: held by the plant over each step (the paper's experiment), or a contact force sampled while it changes (its work booked by the trapezoid)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="ForceSensing" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="controller_code" valueReference="120" description="Which controller computes F_tau as an Integer, for importers without Enumerations: 1 = conventional, 2 = quadratic, 3 = exponential; 0 uses controller" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="3" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tank_update_code" valueReference="121" description="How the tank is updated between communication points as an Integer, for importers without Enumerations: 1 = exact, 2 = paper; 0 uses tank_update" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="force_sensing_code" valueReference="122" description="What the measured external force does within a step as an Integer, for importers without Enumerations: 1 = held, 2 = continuous; 0 uses force_sensing" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="reference_energy" valueReference="123" description="Energy the reference's jumps added to the error's storage (&lt; 0: took), summed since the start: a new goal, a jump of v_d or a master's first step. Booked here, not charged to the tank; passivity_margin counts it as supplied (docs/controller.md 14)" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="robot_model" valueReference="124" description="Robot model used for compensation: the constant parameters Lambda and mu, or the inputs Lambda_m and mu_m read every step (a robot whose dynamics change with its configuration, eq. 11)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="RobotModelSource" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="robot_model_code" valueReference="125" description="Where the controller takes its robot model from as an Integer, for importers without Enumerations: 1 = parameters, 2 = inputs; 0 uses robot_model" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_m[1,1]" valueReference="126" description="Robot inertia Lambda(x) at this step, read when robot_model = inputs (eq. 11): symmetric to 1e-9 relative, positive definite (row 1, column 1)" causality="input" variability="continuous">
      <Real unit="kg" min="-1000000000000000.0" max="1000000000000000.0" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_m[1,2]" valueReference="127" description="Robot inertia Lambda(x) at this step, read when robot_model = inputs (eq. 11): symmetric to 1e-9 relative, positive definite (row 1, column 2)" causality="input" variability="continuous">
      <Real unit="kg" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_m[1,3]" valueReference="128" description="Robot inertia Lambda(x) at this step, read when robot_model = inputs (eq. 11): symmetric to 1e-9 relative, positive definite (row 1, column 3)" causality="input" variability="continuous">
      <Real unit="kg" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_m[2,1]" valueReference="129" description="Robot inertia Lambda(x) at this step, read when robot_model = inputs (eq. 11): symmetric to 1e-9 relative, positive definite (row 2, column 1)" causality="input" variability="continuous">
      <Real unit="kg" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_m[2,2]" valueReference="130" description="Robot inertia Lambda(x) at this step, read when robot_model = inputs (eq. 11): symmetric to 1e-9 relative, positive definite (row 2, column 2)" causality="input" variability="continuous">
      <Real unit="kg" min="-1000000000000000.0" max="1000000000000000.0" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_m[2,3]" valueReference="131" description="Robot inertia Lambda(x) at this step, read when robot_model = inputs (eq. 11): symmetric to 1e-9 relative, positive definite (row 2, column 3)" causality="input" variability="continuous">
      <Real unit="kg" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_m[3,1]" valueReference="132" description="Robot inertia Lambda(x) at this step, read when robot_model = inputs (eq. 11): symmetric to 1e-9 relative, positive definite (row 3, column 1)" causality="input" variability="continuous">
      <Real unit="kg" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_m[3,2]" valueReference="133" description="Robot inertia Lambda(x) at this step, read when robot_model = inputs (eq. 11): symmetric to 1e-9 relative, positive definite (row 3, column 2)" causality="input" variability="continuous">
      <Real unit="kg" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_m[3,3]" valueReference="134" description="Robot inertia Lambda(x) at this step, read when robot_model = inputs (eq. 11): symmetric to 1e-9 relative, positive definite (row 3, column 3)" causality="input" variability="continuous">
      <Real unit="kg" min="-1000000000000000.0" max="1000000000000000.0" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_m[1,1]" valueReference="135" description="Robot Coriolis/damping matrix mu(x, x') at this step, read when robot_model = inputs (eq. 11) (row 1, column 1)" causality="input" variability="continuous">
      <Real unit="N.s/m" min="-1000000000000000.0" max="1000000000000000.0" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="mu_m[1,2]" valueReference="136" description="Robot Coriolis/damping matrix mu(x, x') at this step, read when robot_model = inputs (eq. 11) (row 1, column 2)" causality="input" variability="continuous">
      <Real unit="N.s/m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_m[1,3]" valueReference="137" description="Robot Coriolis/damping matrix mu(x, x') at this step, read when robot_model = inputs (eq. 11) (row 1, column 3)" causality="input" variability="continuous">
      <Real unit="N.s/m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_m[2,1]" valueReference="138" description="Robot Coriolis/damping matrix mu(x, x') at this step, read when robot_model = inputs (eq. 11) (row 2, column 1)" causality="input" variability="continuous">
      <Real unit="N.s/m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_m[2,2]" valueReference="139" description="Robot Coriolis/damping matrix mu(x, x') at this step, read when robot_model = inputs (eq. 11) (row 2, column 2)" causality="input" variability="continuous">
      <Real unit="N.s/m" min="-1000000000000000.0" max="1000000000000000.0" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="mu_m[2,3]" valueReference="140" description="Robot Coriolis/damping matrix mu(x, x') at this step, read when robot_model = inputs (eq. 11) (row 2, column 3)" causality="input" variability="continuous">
      <Real unit="N.s/m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_m[3,1]" valueReference="141" description="Robot Coriolis/damping matrix mu(x, x') at this step, read when robot_model = inputs (eq. 11) (row 3, column 1)" causality="input" variability="continuous">
      <Real unit="N.s/m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_m[3,2]" valueReference="142" description="Robot Coriolis/damping matrix mu(x, x') at this step, read when robot_model = inputs (eq. 11) (row 3, column 2)" causality="input" variability="continuous">
      <Real unit="N.s/m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_m[3,3]" valueReference="143" description="Robot Coriolis/damping matrix mu(x, x') at this step, read when robot_model = inputs (eq. 11) (row 3, column 3)" causality="input" variability="continuous">
      <Real unit="N.s/m" min="-1000000000000000.0" max="1000000000000000.0" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="actuation_delay" valueReference="144" description="Samples by which the plant holds F_tau late beyond the master's call order (a robot's cycle between reading the state and applying the torque): the tank controllers plan each force for the state at which it acts. A master that passes F_tau on from before it set the inputs (a Jacobi master: fmpy's SSP loop, libcosim) is detected and adds 1. At most 4 in all" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="3" start="0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="102" dependencies="54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 99 100 101 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144"/>
      <Unknown index="103" dependencies="54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 99 100 101 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144"/>
      <Unknown index="104" dependencies="54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 99 100 101 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144"/>
      <Unknown index="105" dependencies="54 55 56 63 64 65"/>
      <Unknown index="106" dependencies="54 55 56 63 64 65"/>
      <Unknown index="107" dependencies="54 55 56 63 64 65"/>
      <Unknown index="108" dependencies="54 55 56 57 58 59 63 64 65 66 67 68 69 70 71 60 61 62 72 73 74 75 76 77 78 79 80 90 91 92 93 94 95 96 97 98"/>
      <Unknown index="109" dependencies="54 55 56 57 58 59 63 64 65 66 67 68 69 70 71 60 61 62 72 73 74 75 76 77 78 79 80 90 91 92 93 94 95 96 97 98"/>
      <Unknown index="110" dependencies="54 55 56 57 58 59 63 64 65 66 67 68 69 70 71 60 61 62 72 73 74 75 76 77 78 79 80 90 91 92 93 94 95 96 97 98"/>
      <Unknown index="111" dependencies="54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 99 100 101 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144"/>
      <Unknown index="112" dependencies="54 55 56 57 58 59 63 64 65 66 67 68 69 70 71 60 61 62 72 73 74 75 76 77 78 79 80 90 91 92 93 94 95 96 97 98"/>
      <Unknown index="113" dependencies="54 55 56 57 58 59 63 64 65 66 67 68 69 70 71 60 61 62 72 73 74 75 76 77 78 79 80 90 91 92 93 94 95 96 97 98"/>
      <Unknown index="116" dependencies="54 55 56 57 58 59 63 64 65 66 67 68 69 70 71 60 61 62 72 73 74 75 76 77 78 79 80 90 91 92 93 94 95 96 97 98"/>
      <Unknown index="117" dependencies="54 55 56 57 58 59 63 64 65 66 67 68 69 70 71 60 61 62 72 73 74 75 76 77 78 79 80 90 91 92 93 94 95 96 97 98 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144"/>
      <Unknown index="118" dependencies="54 55 56 57 58 59 63 64 65 66 67 68 69 70 71 60 61 62 72 73 74 75 76 77 78 79 80 90 91 92 93 94 95 96 97 98 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144"/>
      <Unknown index="119" dependencies="54 55 56 57 58 59 63 64 65 66 67 68 69 70 71 60 61 62 72 73 74 75 76 77 78 79 80 90 91 92 93 94 95 96 97 98 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144"/>
      <Unknown index="124" dependencies="54 55 56 57 58 59 63 64 65 66 67 68 69 70 71 60 61 62 72 73 74 75 76 77 78 79 80 90 91 92 93 94 95 96 97 98"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="102" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 114 115 120 121 122 123 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145"/>
      <Unknown index="103" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 114 115 120 121 122 123 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145"/>
      <Unknown index="104" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 114 115 120 121 122 123 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145"/>
      <Unknown index="105" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 63 64 65 114 115 120 121 122 123 125 126 145"/>
      <Unknown index="106" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 63 64 65 114 115 120 121 122 123 125 126 145"/>
      <Unknown index="107" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 63 64 65 114 115 120 121 122 123 125 126 145"/>
      <Unknown index="108" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 90 91 92 93 94 95 96 97 98 114 115 120 121 122 123 125 126 145"/>
      <Unknown index="109" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 90 91 92 93 94 95 96 97 98 114 115 120 121 122 123 125 126 145"/>
      <Unknown index="110" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 90 91 92 93 94 95 96 97 98 114 115 120 121 122 123 125 126 145"/>
      <Unknown index="111" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 114 115 120 121 122 123 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145"/>
      <Unknown index="112" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 90 91 92 93 94 95 96 97 98 114 115 120 121 122 123 125 126 145"/>
      <Unknown index="113" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 90 91 92 93 94 95 96 97 98 114 115 120 121 122 123 125 126 145"/>
      <Unknown index="116" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 90 91 92 93 94 95 96 97 98 114 115 120 121 122 123 125 126 145"/>
      <Unknown index="117" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 90 91 92 93 94 95 96 97 98 114 115 120 121 122 123 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145"/>
      <Unknown index="118" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 90 91 92 93 94 95 96 97 98 114 115 120 121 122 123 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145"/>
      <Unknown index="119" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 90 91 92 93 94 95 96 97 98 114 115 120 121 122 123 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145"/>
      <Unknown index="124" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 90 91 92 93 94 95 96 97 98 114 115 120 121 122 123 125 126 145"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
