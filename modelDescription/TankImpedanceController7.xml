<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="TankImpedanceController7" guid="{9587af15-96e6-51cd-b372-22c3d0d7336a}" description="Time-varying impedance controller with an energy tank (7 DOF): computes the robot force F_tau that makes the robot behave like Lambda_d(t) e'' + D_d(t) e' + K_d(t) e = F_ext while the tank keeps the loop passive" author="The tank-impedance developers" version="0.1.0" copyright="Copyright (c) 2026 The tank-impedance developers" license="MIT OR Apache-2.0" generationTool="tank-impedance 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="TankImpedanceController7" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="W">
      <BaseUnit kg="1" m="2" s="-3"/>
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
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[1,2]" valueReference="3" description="Constant part of the desired inertia (eq. 22), SPD (row 1, column 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[1,3]" valueReference="4" description="Constant part of the desired inertia (eq. 22), SPD (row 1, column 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[1,4]" valueReference="5" description="Constant part of the desired inertia (eq. 22), SPD (row 1, column 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[1,5]" valueReference="6" description="Constant part of the desired inertia (eq. 22), SPD (row 1, column 5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[1,6]" valueReference="7" description="Constant part of the desired inertia (eq. 22), SPD (row 1, column 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[1,7]" valueReference="8" description="Constant part of the desired inertia (eq. 22), SPD (row 1, column 7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[2,1]" valueReference="9" description="Constant part of the desired inertia (eq. 22), SPD (row 2, column 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[2,2]" valueReference="10" description="Constant part of the desired inertia (eq. 22), SPD (row 2, column 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[2,3]" valueReference="11" description="Constant part of the desired inertia (eq. 22), SPD (row 2, column 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[2,4]" valueReference="12" description="Constant part of the desired inertia (eq. 22), SPD (row 2, column 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[2,5]" valueReference="13" description="Constant part of the desired inertia (eq. 22), SPD (row 2, column 5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[2,6]" valueReference="14" description="Constant part of the desired inertia (eq. 22), SPD (row 2, column 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[2,7]" valueReference="15" description="Constant part of the desired inertia (eq. 22), SPD (row 2, column 7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[3,1]" valueReference="16" description="Constant part of the desired inertia (eq. 22), SPD (row 3, column 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[3,2]" valueReference="17" description="Constant part of the desired inertia (eq. 22), SPD (row 3, column 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[3,3]" valueReference="18" description="Constant part of the desired inertia (eq. 22), SPD (row 3, column 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[3,4]" valueReference="19" description="Constant part of the desired inertia (eq. 22), SPD (row 3, column 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[3,5]" valueReference="20" description="Constant part of the desired inertia (eq. 22), SPD (row 3, column 5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[3,6]" valueReference="21" description="Constant part of the desired inertia (eq. 22), SPD (row 3, column 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[3,7]" valueReference="22" description="Constant part of the desired inertia (eq. 22), SPD (row 3, column 7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[4,1]" valueReference="23" description="Constant part of the desired inertia (eq. 22), SPD (row 4, column 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[4,2]" valueReference="24" description="Constant part of the desired inertia (eq. 22), SPD (row 4, column 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[4,3]" valueReference="25" description="Constant part of the desired inertia (eq. 22), SPD (row 4, column 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[4,4]" valueReference="26" description="Constant part of the desired inertia (eq. 22), SPD (row 4, column 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[4,5]" valueReference="27" description="Constant part of the desired inertia (eq. 22), SPD (row 4, column 5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[4,6]" valueReference="28" description="Constant part of the desired inertia (eq. 22), SPD (row 4, column 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[4,7]" valueReference="29" description="Constant part of the desired inertia (eq. 22), SPD (row 4, column 7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[5,1]" valueReference="30" description="Constant part of the desired inertia (eq. 22), SPD (row 5, column 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[5,2]" valueReference="31" description="Constant part of the desired inertia (eq. 22), SPD (row 5, column 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[5,3]" valueReference="32" description="Constant part of the desired inertia (eq. 22), SPD (row 5, column 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[5,4]" valueReference="33" description="Constant part of the desired inertia (eq. 22), SPD (row 5, column 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[5,5]" valueReference="34" description="Constant part of the desired inertia (eq. 22), SPD (row 5, column 5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[5,6]" valueReference="35" description="Constant part of the desired inertia (eq. 22), SPD (row 5, column 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[5,7]" valueReference="36" description="Constant part of the desired inertia (eq. 22), SPD (row 5, column 7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[6,1]" valueReference="37" description="Constant part of the desired inertia (eq. 22), SPD (row 6, column 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[6,2]" valueReference="38" description="Constant part of the desired inertia (eq. 22), SPD (row 6, column 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[6,3]" valueReference="39" description="Constant part of the desired inertia (eq. 22), SPD (row 6, column 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[6,4]" valueReference="40" description="Constant part of the desired inertia (eq. 22), SPD (row 6, column 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[6,5]" valueReference="41" description="Constant part of the desired inertia (eq. 22), SPD (row 6, column 5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[6,6]" valueReference="42" description="Constant part of the desired inertia (eq. 22), SPD (row 6, column 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[6,7]" valueReference="43" description="Constant part of the desired inertia (eq. 22), SPD (row 6, column 7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[7,1]" valueReference="44" description="Constant part of the desired inertia (eq. 22), SPD (row 7, column 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[7,2]" valueReference="45" description="Constant part of the desired inertia (eq. 22), SPD (row 7, column 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[7,3]" valueReference="46" description="Constant part of the desired inertia (eq. 22), SPD (row 7, column 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[7,4]" valueReference="47" description="Constant part of the desired inertia (eq. 22), SPD (row 7, column 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[7,5]" valueReference="48" description="Constant part of the desired inertia (eq. 22), SPD (row 7, column 5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[7,6]" valueReference="49" description="Constant part of the desired inertia (eq. 22), SPD (row 7, column 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[7,7]" valueReference="50" description="Constant part of the desired inertia (eq. 22), SPD (row 7, column 7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[1,1]" valueReference="51" description="Constant part of the desired damping (eq. 22), PSD; its dissipation fills the tank (row 1, column 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[1,2]" valueReference="52" description="Constant part of the desired damping (eq. 22), PSD; its dissipation fills the tank (row 1, column 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[1,3]" valueReference="53" description="Constant part of the desired damping (eq. 22), PSD; its dissipation fills the tank (row 1, column 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[1,4]" valueReference="54" description="Constant part of the desired damping (eq. 22), PSD; its dissipation fills the tank (row 1, column 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[1,5]" valueReference="55" description="Constant part of the desired damping (eq. 22), PSD; its dissipation fills the tank (row 1, column 5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[1,6]" valueReference="56" description="Constant part of the desired damping (eq. 22), PSD; its dissipation fills the tank (row 1, column 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[1,7]" valueReference="57" description="Constant part of the desired damping (eq. 22), PSD; its dissipation fills the tank (row 1, column 7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[2,1]" valueReference="58" description="Constant part of the desired damping (eq. 22), PSD; its dissipation fills the tank (row 2, column 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[2,2]" valueReference="59" description="Constant part of the desired damping (eq. 22), PSD; its dissipation fills the tank (row 2, column 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[2,3]" valueReference="60" description="Constant part of the desired damping (eq. 22), PSD; its dissipation fills the tank (row 2, column 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[2,4]" valueReference="61" description="Constant part of the desired damping (eq. 22), PSD; its dissipation fills the tank (row 2, column 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[2,5]" valueReference="62" description="Constant part of the desired damping (eq. 22), PSD; its dissipation fills the tank (row 2, column 5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[2,6]" valueReference="63" description="Constant part of the desired damping (eq. 22), PSD; its dissipation fills the tank (row 2, column 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[2,7]" valueReference="64" description="Constant part of the desired damping (eq. 22), PSD; its dissipation fills the tank (row 2, column 7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[3,1]" valueReference="65" description="Constant part of the desired damping (eq. 22), PSD; its dissipation fills the tank (row 3, column 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[3,2]" valueReference="66" description="Constant part of the desired damping (eq. 22), PSD; its dissipation fills the tank (row 3, column 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[3,3]" valueReference="67" description="Constant part of the desired damping (eq. 22), PSD; its dissipation fills the tank (row 3, column 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[3,4]" valueReference="68" description="Constant part of the desired damping (eq. 22), PSD; its dissipation fills the tank (row 3, column 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[3,5]" valueReference="69" description="Constant part of the desired damping (eq. 22), PSD; its dissipation fills the tank (row 3, column 5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[3,6]" valueReference="70" description="Constant part of the desired damping (eq. 22), PSD; its dissipation fills the tank (row 3, column 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[3,7]" valueReference="71" description="Constant part of the desired damping (eq. 22), PSD; its dissipation fills the tank (row 3, column 7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[4,1]" valueReference="72" description="Constant part of the desired damping (eq. 22), PSD; its dissipation fills the tank (row 4, column 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[4,2]" valueReference="73" description="Constant part of the desired damping (eq. 22), PSD; its dissipation fills the tank (row 4, column 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[4,3]" valueReference="74" description="Constant part of the desired damping (eq. 22), PSD; its dissipation fills the tank (row 4, column 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[4,4]" valueReference="75" description="Constant part of the desired damping (eq. 22), PSD; its dissipation fills the tank (row 4, column 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[4,5]" valueReference="76" description="Constant part of the desired damping (eq. 22), PSD; its dissipation fills the tank (row 4, column 5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[4,6]" valueReference="77" description="Constant part of the desired damping (eq. 22), PSD; its dissipation fills the tank (row 4, column 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[4,7]" valueReference="78" description="Constant part of the desired damping (eq. 22), PSD; its dissipation fills the tank (row 4, column 7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[5,1]" valueReference="79" description="Constant part of the desired damping (eq. 22), PSD; its dissipation fills the tank (row 5, column 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[5,2]" valueReference="80" description="Constant part of the desired damping (eq. 22), PSD; its dissipation fills the tank (row 5, column 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[5,3]" valueReference="81" description="Constant part of the desired damping (eq. 22), PSD; its dissipation fills the tank (row 5, column 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[5,4]" valueReference="82" description="Constant part of the desired damping (eq. 22), PSD; its dissipation fills the tank (row 5, column 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[5,5]" valueReference="83" description="Constant part of the desired damping (eq. 22), PSD; its dissipation fills the tank (row 5, column 5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[5,6]" valueReference="84" description="Constant part of the desired damping (eq. 22), PSD; its dissipation fills the tank (row 5, column 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[5,7]" valueReference="85" description="Constant part of the desired damping (eq. 22), PSD; its dissipation fills the tank (row 5, column 7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[6,1]" valueReference="86" description="Constant part of the desired damping (eq. 22), PSD; its dissipation fills the tank (row 6, column 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[6,2]" valueReference="87" description="Constant part of the desired damping (eq. 22), PSD; its dissipation fills the tank (row 6, column 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[6,3]" valueReference="88" description="Constant part of the desired damping (eq. 22), PSD; its dissipation fills the tank (row 6, column 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[6,4]" valueReference="89" description="Constant part of the desired damping (eq. 22), PSD; its dissipation fills the tank (row 6, column 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[6,5]" valueReference="90" description="Constant part of the desired damping (eq. 22), PSD; its dissipation fills the tank (row 6, column 5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[6,6]" valueReference="91" description="Constant part of the desired damping (eq. 22), PSD; its dissipation fills the tank (row 6, column 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[6,7]" valueReference="92" description="Constant part of the desired damping (eq. 22), PSD; its dissipation fills the tank (row 6, column 7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[7,1]" valueReference="93" description="Constant part of the desired damping (eq. 22), PSD; its dissipation fills the tank (row 7, column 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[7,2]" valueReference="94" description="Constant part of the desired damping (eq. 22), PSD; its dissipation fills the tank (row 7, column 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[7,3]" valueReference="95" description="Constant part of the desired damping (eq. 22), PSD; its dissipation fills the tank (row 7, column 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[7,4]" valueReference="96" description="Constant part of the desired damping (eq. 22), PSD; its dissipation fills the tank (row 7, column 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[7,5]" valueReference="97" description="Constant part of the desired damping (eq. 22), PSD; its dissipation fills the tank (row 7, column 5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[7,6]" valueReference="98" description="Constant part of the desired damping (eq. 22), PSD; its dissipation fills the tank (row 7, column 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[7,7]" valueReference="99" description="Constant part of the desired damping (eq. 22), PSD; its dissipation fills the tank (row 7, column 7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[1,1]" valueReference="100" description="Constant part of the desired stiffness (eq. 22), PSD (row 1, column 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="12.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[1,2]" valueReference="101" description="Constant part of the desired stiffness (eq. 22), PSD (row 1, column 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[1,3]" valueReference="102" description="Constant part of the desired stiffness (eq. 22), PSD (row 1, column 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[1,4]" valueReference="103" description="Constant part of the desired stiffness (eq. 22), PSD (row 1, column 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[1,5]" valueReference="104" description="Constant part of the desired stiffness (eq. 22), PSD (row 1, column 5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[1,6]" valueReference="105" description="Constant part of the desired stiffness (eq. 22), PSD (row 1, column 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[1,7]" valueReference="106" description="Constant part of the desired stiffness (eq. 22), PSD (row 1, column 7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[2,1]" valueReference="107" description="Constant part of the desired stiffness (eq. 22), PSD (row 2, column 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[2,2]" valueReference="108" description="Constant part of the desired stiffness (eq. 22), PSD (row 2, column 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="12.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[2,3]" valueReference="109" description="Constant part of the desired stiffness (eq. 22), PSD (row 2, column 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[2,4]" valueReference="110" description="Constant part of the desired stiffness (eq. 22), PSD (row 2, column 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[2,5]" valueReference="111" description="Constant part of the desired stiffness (eq. 22), PSD (row 2, column 5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[2,6]" valueReference="112" description="Constant part of the desired stiffness (eq. 22), PSD (row 2, column 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[2,7]" valueReference="113" description="Constant part of the desired stiffness (eq. 22), PSD (row 2, column 7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[3,1]" valueReference="114" description="Constant part of the desired stiffness (eq. 22), PSD (row 3, column 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[3,2]" valueReference="115" description="Constant part of the desired stiffness (eq. 22), PSD (row 3, column 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[3,3]" valueReference="116" description="Constant part of the desired stiffness (eq. 22), PSD (row 3, column 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="12.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[3,4]" valueReference="117" description="Constant part of the desired stiffness (eq. 22), PSD (row 3, column 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[3,5]" valueReference="118" description="Constant part of the desired stiffness (eq. 22), PSD (row 3, column 5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[3,6]" valueReference="119" description="Constant part of the desired stiffness (eq. 22), PSD (row 3, column 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[3,7]" valueReference="120" description="Constant part of the desired stiffness (eq. 22), PSD (row 3, column 7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[4,1]" valueReference="121" description="Constant part of the desired stiffness (eq. 22), PSD (row 4, column 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[4,2]" valueReference="122" description="Constant part of the desired stiffness (eq. 22), PSD (row 4, column 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[4,3]" valueReference="123" description="Constant part of the desired stiffness (eq. 22), PSD (row 4, column 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[4,4]" valueReference="124" description="Constant part of the desired stiffness (eq. 22), PSD (row 4, column 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="12.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[4,5]" valueReference="125" description="Constant part of the desired stiffness (eq. 22), PSD (row 4, column 5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[4,6]" valueReference="126" description="Constant part of the desired stiffness (eq. 22), PSD (row 4, column 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[4,7]" valueReference="127" description="Constant part of the desired stiffness (eq. 22), PSD (row 4, column 7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[5,1]" valueReference="128" description="Constant part of the desired stiffness (eq. 22), PSD (row 5, column 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[5,2]" valueReference="129" description="Constant part of the desired stiffness (eq. 22), PSD (row 5, column 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[5,3]" valueReference="130" description="Constant part of the desired stiffness (eq. 22), PSD (row 5, column 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[5,4]" valueReference="131" description="Constant part of the desired stiffness (eq. 22), PSD (row 5, column 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[5,5]" valueReference="132" description="Constant part of the desired stiffness (eq. 22), PSD (row 5, column 5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="12.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[5,6]" valueReference="133" description="Constant part of the desired stiffness (eq. 22), PSD (row 5, column 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[5,7]" valueReference="134" description="Constant part of the desired stiffness (eq. 22), PSD (row 5, column 7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[6,1]" valueReference="135" description="Constant part of the desired stiffness (eq. 22), PSD (row 6, column 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[6,2]" valueReference="136" description="Constant part of the desired stiffness (eq. 22), PSD (row 6, column 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[6,3]" valueReference="137" description="Constant part of the desired stiffness (eq. 22), PSD (row 6, column 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[6,4]" valueReference="138" description="Constant part of the desired stiffness (eq. 22), PSD (row 6, column 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[6,5]" valueReference="139" description="Constant part of the desired stiffness (eq. 22), PSD (row 6, column 5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[6,6]" valueReference="140" description="Constant part of the desired stiffness (eq. 22), PSD (row 6, column 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="12.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[6,7]" valueReference="141" description="Constant part of the desired stiffness (eq. 22), PSD (row 6, column 7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[7,1]" valueReference="142" description="Constant part of the desired stiffness (eq. 22), PSD (row 7, column 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[7,2]" valueReference="143" description="Constant part of the desired stiffness (eq. 22), PSD (row 7, column 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[7,3]" valueReference="144" description="Constant part of the desired stiffness (eq. 22), PSD (row 7, column 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[7,4]" valueReference="145" description="Constant part of the desired stiffness (eq. 22), PSD (row 7, column 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[7,5]" valueReference="146" description="Constant part of the desired stiffness (eq. 22), PSD (row 7, column 5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[7,6]" valueReference="147" description="Constant part of the desired stiffness (eq. 22), PSD (row 7, column 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[7,7]" valueReference="148" description="Constant part of the desired stiffness (eq. 22), PSD (row 7, column 7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="12.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_max" valueReference="149" description="Tank capacity: energy beyond it is dissipated (eq. 8)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="J" min="0.0" max="1000000000000000.0" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_min" valueReference="150" description="Tank reserve (eq. 26): the valve plans each step to keep T &gt;= T_min; with an exact robot model T undershoots it by at most 25 % of T_min (docs/controller.md 6), and under model error or actuator saturation T can go lower, even negative" causality="parameter" variability="fixed" initial="exact">
      <Real unit="J" min="0.0" max="1000000000000000.0" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="T_0" valueReference="151" description="Initial tank energy, in [0, T_max]; below T_min the valve stays closed until the damper has refilled the tank" causality="parameter" variability="fixed" initial="exact">
      <Real unit="J" min="0.0" max="1000000000000000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[1,1]" valueReference="152" description="Robot inertia used for compensation (eq. 29), SPD (row 1, column 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[1,2]" valueReference="153" description="Robot inertia used for compensation (eq. 29), SPD (row 1, column 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[1,3]" valueReference="154" description="Robot inertia used for compensation (eq. 29), SPD (row 1, column 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[1,4]" valueReference="155" description="Robot inertia used for compensation (eq. 29), SPD (row 1, column 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[1,5]" valueReference="156" description="Robot inertia used for compensation (eq. 29), SPD (row 1, column 5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[1,6]" valueReference="157" description="Robot inertia used for compensation (eq. 29), SPD (row 1, column 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[1,7]" valueReference="158" description="Robot inertia used for compensation (eq. 29), SPD (row 1, column 7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[2,1]" valueReference="159" description="Robot inertia used for compensation (eq. 29), SPD (row 2, column 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[2,2]" valueReference="160" description="Robot inertia used for compensation (eq. 29), SPD (row 2, column 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[2,3]" valueReference="161" description="Robot inertia used for compensation (eq. 29), SPD (row 2, column 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[2,4]" valueReference="162" description="Robot inertia used for compensation (eq. 29), SPD (row 2, column 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[2,5]" valueReference="163" description="Robot inertia used for compensation (eq. 29), SPD (row 2, column 5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[2,6]" valueReference="164" description="Robot inertia used for compensation (eq. 29), SPD (row 2, column 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[2,7]" valueReference="165" description="Robot inertia used for compensation (eq. 29), SPD (row 2, column 7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[3,1]" valueReference="166" description="Robot inertia used for compensation (eq. 29), SPD (row 3, column 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[3,2]" valueReference="167" description="Robot inertia used for compensation (eq. 29), SPD (row 3, column 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[3,3]" valueReference="168" description="Robot inertia used for compensation (eq. 29), SPD (row 3, column 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[3,4]" valueReference="169" description="Robot inertia used for compensation (eq. 29), SPD (row 3, column 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[3,5]" valueReference="170" description="Robot inertia used for compensation (eq. 29), SPD (row 3, column 5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[3,6]" valueReference="171" description="Robot inertia used for compensation (eq. 29), SPD (row 3, column 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[3,7]" valueReference="172" description="Robot inertia used for compensation (eq. 29), SPD (row 3, column 7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[4,1]" valueReference="173" description="Robot inertia used for compensation (eq. 29), SPD (row 4, column 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[4,2]" valueReference="174" description="Robot inertia used for compensation (eq. 29), SPD (row 4, column 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[4,3]" valueReference="175" description="Robot inertia used for compensation (eq. 29), SPD (row 4, column 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[4,4]" valueReference="176" description="Robot inertia used for compensation (eq. 29), SPD (row 4, column 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[4,5]" valueReference="177" description="Robot inertia used for compensation (eq. 29), SPD (row 4, column 5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[4,6]" valueReference="178" description="Robot inertia used for compensation (eq. 29), SPD (row 4, column 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[4,7]" valueReference="179" description="Robot inertia used for compensation (eq. 29), SPD (row 4, column 7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[5,1]" valueReference="180" description="Robot inertia used for compensation (eq. 29), SPD (row 5, column 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[5,2]" valueReference="181" description="Robot inertia used for compensation (eq. 29), SPD (row 5, column 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[5,3]" valueReference="182" description="Robot inertia used for compensation (eq. 29), SPD (row 5, column 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[5,4]" valueReference="183" description="Robot inertia used for compensation (eq. 29), SPD (row 5, column 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[5,5]" valueReference="184" description="Robot inertia used for compensation (eq. 29), SPD (row 5, column 5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[5,6]" valueReference="185" description="Robot inertia used for compensation (eq. 29), SPD (row 5, column 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[5,7]" valueReference="186" description="Robot inertia used for compensation (eq. 29), SPD (row 5, column 7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[6,1]" valueReference="187" description="Robot inertia used for compensation (eq. 29), SPD (row 6, column 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[6,2]" valueReference="188" description="Robot inertia used for compensation (eq. 29), SPD (row 6, column 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[6,3]" valueReference="189" description="Robot inertia used for compensation (eq. 29), SPD (row 6, column 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[6,4]" valueReference="190" description="Robot inertia used for compensation (eq. 29), SPD (row 6, column 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[6,5]" valueReference="191" description="Robot inertia used for compensation (eq. 29), SPD (row 6, column 5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[6,6]" valueReference="192" description="Robot inertia used for compensation (eq. 29), SPD (row 6, column 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[6,7]" valueReference="193" description="Robot inertia used for compensation (eq. 29), SPD (row 6, column 7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[7,1]" valueReference="194" description="Robot inertia used for compensation (eq. 29), SPD (row 7, column 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[7,2]" valueReference="195" description="Robot inertia used for compensation (eq. 29), SPD (row 7, column 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[7,3]" valueReference="196" description="Robot inertia used for compensation (eq. 29), SPD (row 7, column 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[7,4]" valueReference="197" description="Robot inertia used for compensation (eq. 29), SPD (row 7, column 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[7,5]" valueReference="198" description="Robot inertia used for compensation (eq. 29), SPD (row 7, column 5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[7,6]" valueReference="199" description="Robot inertia used for compensation (eq. 29), SPD (row 7, column 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[7,7]" valueReference="200" description="Robot inertia used for compensation (eq. 29), SPD (row 7, column 7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu[1,1]" valueReference="201" description="Robot damping/Coriolis matrix used for compensation (eq. 29) (row 1, column 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="mu[1,2]" valueReference="202" description="Robot damping/Coriolis matrix used for compensation (eq. 29) (row 1, column 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu[1,3]" valueReference="203" description="Robot damping/Coriolis matrix used for compensation (eq. 29) (row 1, column 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu[1,4]" valueReference="204" description="Robot damping/Coriolis matrix used for compensation (eq. 29) (row 1, column 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu[1,5]" valueReference="205" description="Robot damping/Coriolis matrix used for compensation (eq. 29) (row 1, column 5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu[1,6]" valueReference="206" description="Robot damping/Coriolis matrix used for compensation (eq. 29) (row 1, column 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu[1,7]" valueReference="207" description="Robot damping/Coriolis matrix used for compensation (eq. 29) (row 1, column 7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu[2,1]" valueReference="208" description="Robot damping/Coriolis matrix used for compensation (eq. 29) (row 2, column 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu[2,2]" valueReference="209" description="Robot damping/Coriolis matrix used for compensation (eq. 29) (row 2, column 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="mu[2,3]" valueReference="210" description="Robot damping/Coriolis matrix used for compensation (eq. 29) (row 2, column 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu[2,4]" valueReference="211" description="Robot damping/Coriolis matrix used for compensation (eq. 29) (row 2, column 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu[2,5]" valueReference="212" description="Robot damping/Coriolis matrix used for compensation (eq. 29) (row 2, column 5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu[2,6]" valueReference="213" description="Robot damping/Coriolis matrix used for compensation (eq. 29) (row 2, column 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu[2,7]" valueReference="214" description="Robot damping/Coriolis matrix used for compensation (eq. 29) (row 2, column 7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu[3,1]" valueReference="215" description="Robot damping/Coriolis matrix used for compensation (eq. 29) (row 3, column 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu[3,2]" valueReference="216" description="Robot damping/Coriolis matrix used for compensation (eq. 29) (row 3, column 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu[3,3]" valueReference="217" description="Robot damping/Coriolis matrix used for compensation (eq. 29) (row 3, column 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="mu[3,4]" valueReference="218" description="Robot damping/Coriolis matrix used for compensation (eq. 29) (row 3, column 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu[3,5]" valueReference="219" description="Robot damping/Coriolis matrix used for compensation (eq. 29) (row 3, column 5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu[3,6]" valueReference="220" description="Robot damping/Coriolis matrix used for compensation (eq. 29) (row 3, column 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu[3,7]" valueReference="221" description="Robot damping/Coriolis matrix used for compensation (eq. 29) (row 3, column 7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu[4,1]" valueReference="222" description="Robot damping/Coriolis matrix used for compensation (eq. 29) (row 4, column 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu[4,2]" valueReference="223" description="Robot damping/Coriolis matrix used for compensation (eq. 29) (row 4, column 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu[4,3]" valueReference="224" description="Robot damping/Coriolis matrix used for compensation (eq. 29) (row 4, column 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu[4,4]" valueReference="225" description="Robot damping/Coriolis matrix used for compensation (eq. 29) (row 4, column 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="mu[4,5]" valueReference="226" description="Robot damping/Coriolis matrix used for compensation (eq. 29) (row 4, column 5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu[4,6]" valueReference="227" description="Robot damping/Coriolis matrix used for compensation (eq. 29) (row 4, column 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu[4,7]" valueReference="228" description="Robot damping/Coriolis matrix used for compensation (eq. 29) (row 4, column 7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu[5,1]" valueReference="229" description="Robot damping/Coriolis matrix used for compensation (eq. 29) (row 5, column 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu[5,2]" valueReference="230" description="Robot damping/Coriolis matrix used for compensation (eq. 29) (row 5, column 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu[5,3]" valueReference="231" description="Robot damping/Coriolis matrix used for compensation (eq. 29) (row 5, column 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu[5,4]" valueReference="232" description="Robot damping/Coriolis matrix used for compensation (eq. 29) (row 5, column 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu[5,5]" valueReference="233" description="Robot damping/Coriolis matrix used for compensation (eq. 29) (row 5, column 5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="mu[5,6]" valueReference="234" description="Robot damping/Coriolis matrix used for compensation (eq. 29) (row 5, column 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu[5,7]" valueReference="235" description="Robot damping/Coriolis matrix used for compensation (eq. 29) (row 5, column 7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu[6,1]" valueReference="236" description="Robot damping/Coriolis matrix used for compensation (eq. 29) (row 6, column 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu[6,2]" valueReference="237" description="Robot damping/Coriolis matrix used for compensation (eq. 29) (row 6, column 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu[6,3]" valueReference="238" description="Robot damping/Coriolis matrix used for compensation (eq. 29) (row 6, column 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu[6,4]" valueReference="239" description="Robot damping/Coriolis matrix used for compensation (eq. 29) (row 6, column 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu[6,5]" valueReference="240" description="Robot damping/Coriolis matrix used for compensation (eq. 29) (row 6, column 5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu[6,6]" valueReference="241" description="Robot damping/Coriolis matrix used for compensation (eq. 29) (row 6, column 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="mu[6,7]" valueReference="242" description="Robot damping/Coriolis matrix used for compensation (eq. 29) (row 6, column 7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu[7,1]" valueReference="243" description="Robot damping/Coriolis matrix used for compensation (eq. 29) (row 7, column 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu[7,2]" valueReference="244" description="Robot damping/Coriolis matrix used for compensation (eq. 29) (row 7, column 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu[7,3]" valueReference="245" description="Robot damping/Coriolis matrix used for compensation (eq. 29) (row 7, column 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu[7,4]" valueReference="246" description="Robot damping/Coriolis matrix used for compensation (eq. 29) (row 7, column 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu[7,5]" valueReference="247" description="Robot damping/Coriolis matrix used for compensation (eq. 29) (row 7, column 5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu[7,6]" valueReference="248" description="Robot damping/Coriolis matrix used for compensation (eq. 29) (row 7, column 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu[7,7]" valueReference="249" description="Robot damping/Coriolis matrix used for compensation (eq. 29) (row 7, column 7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="F_max" valueReference="250" description="Actuator limit per component of F_tau (1e300 or more, the default, or INF: unlimited)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0.0" start="1e300"/>
    </ScalarVariable>
    <ScalarVariable name="inertia_floor" valueReference="251" description="Smallest realised desired inertia, as a fraction of the smallest eigenvalue of Lambda_c (tank controllers)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" max="1.0" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="step_size_hint" valueReference="252" description="Communication step the tank plans its first step for; later steps plan for the previous step's size" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" max="1000000000000000.0" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="x[1]" valueReference="253" description="Measured robot position (axis 1)" causality="input" variability="continuous">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="x[2]" valueReference="254" description="Measured robot position (axis 2)" causality="input" variability="continuous">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="x[3]" valueReference="255" description="Measured robot position (axis 3)" causality="input" variability="continuous">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="x[4]" valueReference="256" description="Measured robot position (axis 4)" causality="input" variability="continuous">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="x[5]" valueReference="257" description="Measured robot position (axis 5)" causality="input" variability="continuous">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="x[6]" valueReference="258" description="Measured robot position (axis 6)" causality="input" variability="continuous">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="x[7]" valueReference="259" description="Measured robot position (axis 7)" causality="input" variability="continuous">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="v[1]" valueReference="260" description="Measured robot velocity (axis 1)" causality="input" variability="continuous">
      <Real unit="rad/s" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="v[2]" valueReference="261" description="Measured robot velocity (axis 2)" causality="input" variability="continuous">
      <Real unit="rad/s" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="v[3]" valueReference="262" description="Measured robot velocity (axis 3)" causality="input" variability="continuous">
      <Real unit="rad/s" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="v[4]" valueReference="263" description="Measured robot velocity (axis 4)" causality="input" variability="continuous">
      <Real unit="rad/s" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="v[5]" valueReference="264" description="Measured robot velocity (axis 5)" causality="input" variability="continuous">
      <Real unit="rad/s" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="v[6]" valueReference="265" description="Measured robot velocity (axis 6)" causality="input" variability="continuous">
      <Real unit="rad/s" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="v[7]" valueReference="266" description="Measured robot velocity (axis 7)" causality="input" variability="continuous">
      <Real unit="rad/s" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_ext[1]" valueReference="267" description="Measured external force (axis 1)" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_ext[2]" valueReference="268" description="Measured external force (axis 2)" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_ext[3]" valueReference="269" description="Measured external force (axis 3)" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_ext[4]" valueReference="270" description="Measured external force (axis 4)" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_ext[5]" valueReference="271" description="Measured external force (axis 5)" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_ext[6]" valueReference="272" description="Measured external force (axis 6)" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_ext[7]" valueReference="273" description="Measured external force (axis 7)" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="x_d[1]" valueReference="274" description="Desired position (axis 1)" causality="input" variability="continuous">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="x_d[2]" valueReference="275" description="Desired position (axis 2)" causality="input" variability="continuous">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="x_d[3]" valueReference="276" description="Desired position (axis 3)" causality="input" variability="continuous">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="x_d[4]" valueReference="277" description="Desired position (axis 4)" causality="input" variability="continuous">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="x_d[5]" valueReference="278" description="Desired position (axis 5)" causality="input" variability="continuous">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="x_d[6]" valueReference="279" description="Desired position (axis 6)" causality="input" variability="continuous">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="x_d[7]" valueReference="280" description="Desired position (axis 7)" causality="input" variability="continuous">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="v_d[1]" valueReference="281" description="Desired velocity (axis 1)" causality="input" variability="continuous">
      <Real unit="rad/s" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="v_d[2]" valueReference="282" description="Desired velocity (axis 2)" causality="input" variability="continuous">
      <Real unit="rad/s" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="v_d[3]" valueReference="283" description="Desired velocity (axis 3)" causality="input" variability="continuous">
      <Real unit="rad/s" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="v_d[4]" valueReference="284" description="Desired velocity (axis 4)" causality="input" variability="continuous">
      <Real unit="rad/s" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="v_d[5]" valueReference="285" description="Desired velocity (axis 5)" causality="input" variability="continuous">
      <Real unit="rad/s" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="v_d[6]" valueReference="286" description="Desired velocity (axis 6)" causality="input" variability="continuous">
      <Real unit="rad/s" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="v_d[7]" valueReference="287" description="Desired velocity (axis 7)" causality="input" variability="continuous">
      <Real unit="rad/s" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="a_d[1]" valueReference="288" description="Desired acceleration (axis 1)" causality="input" variability="continuous">
      <Real unit="rad/s2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="a_d[2]" valueReference="289" description="Desired acceleration (axis 2)" causality="input" variability="continuous">
      <Real unit="rad/s2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="a_d[3]" valueReference="290" description="Desired acceleration (axis 3)" causality="input" variability="continuous">
      <Real unit="rad/s2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="a_d[4]" valueReference="291" description="Desired acceleration (axis 4)" causality="input" variability="continuous">
      <Real unit="rad/s2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="a_d[5]" valueReference="292" description="Desired acceleration (axis 5)" causality="input" variability="continuous">
      <Real unit="rad/s2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="a_d[6]" valueReference="293" description="Desired acceleration (axis 6)" causality="input" variability="continuous">
      <Real unit="rad/s2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="a_d[7]" valueReference="294" description="Desired acceleration (axis 7)" causality="input" variability="continuous">
      <Real unit="rad/s2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[1,1]" valueReference="295" description="Time-varying part of the desired inertia (eq. 22): Lambda_d(t) = Lambda_c + Lambda_v(t) (row 1, column 1)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[1,2]" valueReference="296" description="Time-varying part of the desired inertia (eq. 22): Lambda_d(t) = Lambda_c + Lambda_v(t) (row 1, column 2)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[1,3]" valueReference="297" description="Time-varying part of the desired inertia (eq. 22): Lambda_d(t) = Lambda_c + Lambda_v(t) (row 1, column 3)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[1,4]" valueReference="298" description="Time-varying part of the desired inertia (eq. 22): Lambda_d(t) = Lambda_c + Lambda_v(t) (row 1, column 4)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[1,5]" valueReference="299" description="Time-varying part of the desired inertia (eq. 22): Lambda_d(t) = Lambda_c + Lambda_v(t) (row 1, column 5)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[1,6]" valueReference="300" description="Time-varying part of the desired inertia (eq. 22): Lambda_d(t) = Lambda_c + Lambda_v(t) (row 1, column 6)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[1,7]" valueReference="301" description="Time-varying part of the desired inertia (eq. 22): Lambda_d(t) = Lambda_c + Lambda_v(t) (row 1, column 7)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[2,1]" valueReference="302" description="Time-varying part of the desired inertia (eq. 22): Lambda_d(t) = Lambda_c + Lambda_v(t) (row 2, column 1)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[2,2]" valueReference="303" description="Time-varying part of the desired inertia (eq. 22): Lambda_d(t) = Lambda_c + Lambda_v(t) (row 2, column 2)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[2,3]" valueReference="304" description="Time-varying part of the desired inertia (eq. 22): Lambda_d(t) = Lambda_c + Lambda_v(t) (row 2, column 3)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[2,4]" valueReference="305" description="Time-varying part of the desired inertia (eq. 22): Lambda_d(t) = Lambda_c + Lambda_v(t) (row 2, column 4)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[2,5]" valueReference="306" description="Time-varying part of the desired inertia (eq. 22): Lambda_d(t) = Lambda_c + Lambda_v(t) (row 2, column 5)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[2,6]" valueReference="307" description="Time-varying part of the desired inertia (eq. 22): Lambda_d(t) = Lambda_c + Lambda_v(t) (row 2, column 6)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[2,7]" valueReference="308" description="Time-varying part of the desired inertia (eq. 22): Lambda_d(t) = Lambda_c + Lambda_v(t) (row 2, column 7)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[3,1]" valueReference="309" description="Time-varying part of the desired inertia (eq. 22): Lambda_d(t) = Lambda_c + Lambda_v(t) (row 3, column 1)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[3,2]" valueReference="310" description="Time-varying part of the desired inertia (eq. 22): Lambda_d(t) = Lambda_c + Lambda_v(t) (row 3, column 2)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[3,3]" valueReference="311" description="Time-varying part of the desired inertia (eq. 22): Lambda_d(t) = Lambda_c + Lambda_v(t) (row 3, column 3)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[3,4]" valueReference="312" description="Time-varying part of the desired inertia (eq. 22): Lambda_d(t) = Lambda_c + Lambda_v(t) (row 3, column 4)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[3,5]" valueReference="313" description="Time-varying part of the desired inertia (eq. 22): Lambda_d(t) = Lambda_c + Lambda_v(t) (row 3, column 5)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[3,6]" valueReference="314" description="Time-varying part of the desired inertia (eq. 22): Lambda_d(t) = Lambda_c + Lambda_v(t) (row 3, column 6)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[3,7]" valueReference="315" description="Time-varying part of the desired inertia (eq. 22): Lambda_d(t) = Lambda_c + Lambda_v(t) (row 3, column 7)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[4,1]" valueReference="316" description="Time-varying part of the desired inertia (eq. 22): Lambda_d(t) = Lambda_c + Lambda_v(t) (row 4, column 1)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[4,2]" valueReference="317" description="Time-varying part of the desired inertia (eq. 22): Lambda_d(t) = Lambda_c + Lambda_v(t) (row 4, column 2)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[4,3]" valueReference="318" description="Time-varying part of the desired inertia (eq. 22): Lambda_d(t) = Lambda_c + Lambda_v(t) (row 4, column 3)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[4,4]" valueReference="319" description="Time-varying part of the desired inertia (eq. 22): Lambda_d(t) = Lambda_c + Lambda_v(t) (row 4, column 4)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[4,5]" valueReference="320" description="Time-varying part of the desired inertia (eq. 22): Lambda_d(t) = Lambda_c + Lambda_v(t) (row 4, column 5)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[4,6]" valueReference="321" description="Time-varying part of the desired inertia (eq. 22): Lambda_d(t) = Lambda_c + Lambda_v(t) (row 4, column 6)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[4,7]" valueReference="322" description="Time-varying part of the desired inertia (eq. 22): Lambda_d(t) = Lambda_c + Lambda_v(t) (row 4, column 7)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[5,1]" valueReference="323" description="Time-varying part of the desired inertia (eq. 22): Lambda_d(t) = Lambda_c + Lambda_v(t) (row 5, column 1)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[5,2]" valueReference="324" description="Time-varying part of the desired inertia (eq. 22): Lambda_d(t) = Lambda_c + Lambda_v(t) (row 5, column 2)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[5,3]" valueReference="325" description="Time-varying part of the desired inertia (eq. 22): Lambda_d(t) = Lambda_c + Lambda_v(t) (row 5, column 3)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[5,4]" valueReference="326" description="Time-varying part of the desired inertia (eq. 22): Lambda_d(t) = Lambda_c + Lambda_v(t) (row 5, column 4)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[5,5]" valueReference="327" description="Time-varying part of the desired inertia (eq. 22): Lambda_d(t) = Lambda_c + Lambda_v(t) (row 5, column 5)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[5,6]" valueReference="328" description="Time-varying part of the desired inertia (eq. 22): Lambda_d(t) = Lambda_c + Lambda_v(t) (row 5, column 6)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[5,7]" valueReference="329" description="Time-varying part of the desired inertia (eq. 22): Lambda_d(t) = Lambda_c + Lambda_v(t) (row 5, column 7)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[6,1]" valueReference="330" description="Time-varying part of the desired inertia (eq. 22): Lambda_d(t) = Lambda_c + Lambda_v(t) (row 6, column 1)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[6,2]" valueReference="331" description="Time-varying part of the desired inertia (eq. 22): Lambda_d(t) = Lambda_c + Lambda_v(t) (row 6, column 2)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[6,3]" valueReference="332" description="Time-varying part of the desired inertia (eq. 22): Lambda_d(t) = Lambda_c + Lambda_v(t) (row 6, column 3)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[6,4]" valueReference="333" description="Time-varying part of the desired inertia (eq. 22): Lambda_d(t) = Lambda_c + Lambda_v(t) (row 6, column 4)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[6,5]" valueReference="334" description="Time-varying part of the desired inertia (eq. 22): Lambda_d(t) = Lambda_c + Lambda_v(t) (row 6, column 5)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[6,6]" valueReference="335" description="Time-varying part of the desired inertia (eq. 22): Lambda_d(t) = Lambda_c + Lambda_v(t) (row 6, column 6)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[6,7]" valueReference="336" description="Time-varying part of the desired inertia (eq. 22): Lambda_d(t) = Lambda_c + Lambda_v(t) (row 6, column 7)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[7,1]" valueReference="337" description="Time-varying part of the desired inertia (eq. 22): Lambda_d(t) = Lambda_c + Lambda_v(t) (row 7, column 1)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[7,2]" valueReference="338" description="Time-varying part of the desired inertia (eq. 22): Lambda_d(t) = Lambda_c + Lambda_v(t) (row 7, column 2)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[7,3]" valueReference="339" description="Time-varying part of the desired inertia (eq. 22): Lambda_d(t) = Lambda_c + Lambda_v(t) (row 7, column 3)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[7,4]" valueReference="340" description="Time-varying part of the desired inertia (eq. 22): Lambda_d(t) = Lambda_c + Lambda_v(t) (row 7, column 4)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[7,5]" valueReference="341" description="Time-varying part of the desired inertia (eq. 22): Lambda_d(t) = Lambda_c + Lambda_v(t) (row 7, column 5)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[7,6]" valueReference="342" description="Time-varying part of the desired inertia (eq. 22): Lambda_d(t) = Lambda_c + Lambda_v(t) (row 7, column 6)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[7,7]" valueReference="343" description="Time-varying part of the desired inertia (eq. 22): Lambda_d(t) = Lambda_c + Lambda_v(t) (row 7, column 7)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[1,1]" valueReference="344" description="Time-varying part of the desired damping (eq. 22): D_d(t) = D_c + D_v(t) (row 1, column 1)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[1,2]" valueReference="345" description="Time-varying part of the desired damping (eq. 22): D_d(t) = D_c + D_v(t) (row 1, column 2)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[1,3]" valueReference="346" description="Time-varying part of the desired damping (eq. 22): D_d(t) = D_c + D_v(t) (row 1, column 3)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[1,4]" valueReference="347" description="Time-varying part of the desired damping (eq. 22): D_d(t) = D_c + D_v(t) (row 1, column 4)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[1,5]" valueReference="348" description="Time-varying part of the desired damping (eq. 22): D_d(t) = D_c + D_v(t) (row 1, column 5)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[1,6]" valueReference="349" description="Time-varying part of the desired damping (eq. 22): D_d(t) = D_c + D_v(t) (row 1, column 6)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[1,7]" valueReference="350" description="Time-varying part of the desired damping (eq. 22): D_d(t) = D_c + D_v(t) (row 1, column 7)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[2,1]" valueReference="351" description="Time-varying part of the desired damping (eq. 22): D_d(t) = D_c + D_v(t) (row 2, column 1)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[2,2]" valueReference="352" description="Time-varying part of the desired damping (eq. 22): D_d(t) = D_c + D_v(t) (row 2, column 2)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[2,3]" valueReference="353" description="Time-varying part of the desired damping (eq. 22): D_d(t) = D_c + D_v(t) (row 2, column 3)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[2,4]" valueReference="354" description="Time-varying part of the desired damping (eq. 22): D_d(t) = D_c + D_v(t) (row 2, column 4)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[2,5]" valueReference="355" description="Time-varying part of the desired damping (eq. 22): D_d(t) = D_c + D_v(t) (row 2, column 5)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[2,6]" valueReference="356" description="Time-varying part of the desired damping (eq. 22): D_d(t) = D_c + D_v(t) (row 2, column 6)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[2,7]" valueReference="357" description="Time-varying part of the desired damping (eq. 22): D_d(t) = D_c + D_v(t) (row 2, column 7)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[3,1]" valueReference="358" description="Time-varying part of the desired damping (eq. 22): D_d(t) = D_c + D_v(t) (row 3, column 1)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[3,2]" valueReference="359" description="Time-varying part of the desired damping (eq. 22): D_d(t) = D_c + D_v(t) (row 3, column 2)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[3,3]" valueReference="360" description="Time-varying part of the desired damping (eq. 22): D_d(t) = D_c + D_v(t) (row 3, column 3)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[3,4]" valueReference="361" description="Time-varying part of the desired damping (eq. 22): D_d(t) = D_c + D_v(t) (row 3, column 4)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[3,5]" valueReference="362" description="Time-varying part of the desired damping (eq. 22): D_d(t) = D_c + D_v(t) (row 3, column 5)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[3,6]" valueReference="363" description="Time-varying part of the desired damping (eq. 22): D_d(t) = D_c + D_v(t) (row 3, column 6)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[3,7]" valueReference="364" description="Time-varying part of the desired damping (eq. 22): D_d(t) = D_c + D_v(t) (row 3, column 7)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[4,1]" valueReference="365" description="Time-varying part of the desired damping (eq. 22): D_d(t) = D_c + D_v(t) (row 4, column 1)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[4,2]" valueReference="366" description="Time-varying part of the desired damping (eq. 22): D_d(t) = D_c + D_v(t) (row 4, column 2)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[4,3]" valueReference="367" description="Time-varying part of the desired damping (eq. 22): D_d(t) = D_c + D_v(t) (row 4, column 3)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[4,4]" valueReference="368" description="Time-varying part of the desired damping (eq. 22): D_d(t) = D_c + D_v(t) (row 4, column 4)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[4,5]" valueReference="369" description="Time-varying part of the desired damping (eq. 22): D_d(t) = D_c + D_v(t) (row 4, column 5)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[4,6]" valueReference="370" description="Time-varying part of the desired damping (eq. 22): D_d(t) = D_c + D_v(t) (row 4, column 6)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[4,7]" valueReference="371" description="Time-varying part of the desired damping (eq. 22): D_d(t) = D_c + D_v(t) (row 4, column 7)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[5,1]" valueReference="372" description="Time-varying part of the desired damping (eq. 22): D_d(t) = D_c + D_v(t) (row 5, column 1)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[5,2]" valueReference="373" description="Time-varying part of the desired damping (eq. 22): D_d(t) = D_c + D_v(t) (row 5, column 2)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[5,3]" valueReference="374" description="Time-varying part of the desired damping (eq. 22): D_d(t) = D_c + D_v(t) (row 5, column 3)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[5,4]" valueReference="375" description="Time-varying part of the desired damping (eq. 22): D_d(t) = D_c + D_v(t) (row 5, column 4)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[5,5]" valueReference="376" description="Time-varying part of the desired damping (eq. 22): D_d(t) = D_c + D_v(t) (row 5, column 5)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[5,6]" valueReference="377" description="Time-varying part of the desired damping (eq. 22): D_d(t) = D_c + D_v(t) (row 5, column 6)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[5,7]" valueReference="378" description="Time-varying part of the desired damping (eq. 22): D_d(t) = D_c + D_v(t) (row 5, column 7)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[6,1]" valueReference="379" description="Time-varying part of the desired damping (eq. 22): D_d(t) = D_c + D_v(t) (row 6, column 1)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[6,2]" valueReference="380" description="Time-varying part of the desired damping (eq. 22): D_d(t) = D_c + D_v(t) (row 6, column 2)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[6,3]" valueReference="381" description="Time-varying part of the desired damping (eq. 22): D_d(t) = D_c + D_v(t) (row 6, column 3)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[6,4]" valueReference="382" description="Time-varying part of the desired damping (eq. 22): D_d(t) = D_c + D_v(t) (row 6, column 4)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[6,5]" valueReference="383" description="Time-varying part of the desired damping (eq. 22): D_d(t) = D_c + D_v(t) (row 6, column 5)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[6,6]" valueReference="384" description="Time-varying part of the desired damping (eq. 22): D_d(t) = D_c + D_v(t) (row 6, column 6)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[6,7]" valueReference="385" description="Time-varying part of the desired damping (eq. 22): D_d(t) = D_c + D_v(t) (row 6, column 7)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[7,1]" valueReference="386" description="Time-varying part of the desired damping (eq. 22): D_d(t) = D_c + D_v(t) (row 7, column 1)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[7,2]" valueReference="387" description="Time-varying part of the desired damping (eq. 22): D_d(t) = D_c + D_v(t) (row 7, column 2)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[7,3]" valueReference="388" description="Time-varying part of the desired damping (eq. 22): D_d(t) = D_c + D_v(t) (row 7, column 3)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[7,4]" valueReference="389" description="Time-varying part of the desired damping (eq. 22): D_d(t) = D_c + D_v(t) (row 7, column 4)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[7,5]" valueReference="390" description="Time-varying part of the desired damping (eq. 22): D_d(t) = D_c + D_v(t) (row 7, column 5)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[7,6]" valueReference="391" description="Time-varying part of the desired damping (eq. 22): D_d(t) = D_c + D_v(t) (row 7, column 6)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[7,7]" valueReference="392" description="Time-varying part of the desired damping (eq. 22): D_d(t) = D_c + D_v(t) (row 7, column 7)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[1,1]" valueReference="393" description="Time-varying part of the desired stiffness (eq. 22): K_d(t) = K_c + K_v(t) (row 1, column 1)" causality="input" variability="continuous">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[1,2]" valueReference="394" description="Time-varying part of the desired stiffness (eq. 22): K_d(t) = K_c + K_v(t) (row 1, column 2)" causality="input" variability="continuous">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[1,3]" valueReference="395" description="Time-varying part of the desired stiffness (eq. 22): K_d(t) = K_c + K_v(t) (row 1, column 3)" causality="input" variability="continuous">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[1,4]" valueReference="396" description="Time-varying part of the desired stiffness (eq. 22): K_d(t) = K_c + K_v(t) (row 1, column 4)" causality="input" variability="continuous">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[1,5]" valueReference="397" description="Time-varying part of the desired stiffness (eq. 22): K_d(t) = K_c + K_v(t) (row 1, column 5)" causality="input" variability="continuous">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[1,6]" valueReference="398" description="Time-varying part of the desired stiffness (eq. 22): K_d(t) = K_c + K_v(t) (row 1, column 6)" causality="input" variability="continuous">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[1,7]" valueReference="399" description="Time-varying part of the desired stiffness (eq. 22): K_d(t) = K_c + K_v(t) (row 1, column 7)" causality="input" variability="continuous">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[2,1]" valueReference="400" description="Time-varying part of the desired stiffness (eq. 22): K_d(t) = K_c + K_v(t) (row 2, column 1)" causality="input" variability="continuous">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[2,2]" valueReference="401" description="Time-varying part of the desired stiffness (eq. 22): K_d(t) = K_c + K_v(t) (row 2, column 2)" causality="input" variability="continuous">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[2,3]" valueReference="402" description="Time-varying part of the desired stiffness (eq. 22): K_d(t) = K_c + K_v(t) (row 2, column 3)" causality="input" variability="continuous">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[2,4]" valueReference="403" description="Time-varying part of the desired stiffness (eq. 22): K_d(t) = K_c + K_v(t) (row 2, column 4)" causality="input" variability="continuous">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[2,5]" valueReference="404" description="Time-varying part of the desired stiffness (eq. 22): K_d(t) = K_c + K_v(t) (row 2, column 5)" causality="input" variability="continuous">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[2,6]" valueReference="405" description="Time-varying part of the desired stiffness (eq. 22): K_d(t) = K_c + K_v(t) (row 2, column 6)" causality="input" variability="continuous">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[2,7]" valueReference="406" description="Time-varying part of the desired stiffness (eq. 22): K_d(t) = K_c + K_v(t) (row 2, column 7)" causality="input" variability="continuous">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[3,1]" valueReference="407" description="Time-varying part of the desired stiffness (eq. 22): K_d(t) = K_c + K_v(t) (row 3, column 1)" causality="input" variability="continuous">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[3,2]" valueReference="408" description="Time-varying part of the desired stiffness (eq. 22): K_d(t) = K_c + K_v(t) (row 3, column 2)" causality="input" variability="continuous">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[3,3]" valueReference="409" description="Time-varying part of the desired stiffness (eq. 22): K_d(t) = K_c + K_v(t) (row 3, column 3)" causality="input" variability="continuous">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[3,4]" valueReference="410" description="Time-varying part of the desired stiffness (eq. 22): K_d(t) = K_c + K_v(t) (row 3, column 4)" causality="input" variability="continuous">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[3,5]" valueReference="411" description="Time-varying part of the desired stiffness (eq. 22): K_d(t) = K_c + K_v(t) (row 3, column 5)" causality="input" variability="continuous">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[3,6]" valueReference="412" description="Time-varying part of the desired stiffness (eq. 22): K_d(t) = K_c + K_v(t) (row 3, column 6)" causality="input" variability="continuous">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[3,7]" valueReference="413" description="Time-varying part of the desired stiffness (eq. 22): K_d(t) = K_c + K_v(t) (row 3, column 7)" causality="input" variability="continuous">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[4,1]" valueReference="414" description="Time-varying part of the desired stiffness (eq. 22): K_d(t) = K_c + K_v(t) (row 4, column 1)" causality="input" variability="continuous">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[4,2]" valueReference="415" description="Time-varying part of the desired stiffness (eq. 22): K_d(t) = K_c + K_v(t) (row 4, column 2)" causality="input" variability="continuous">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[4,3]" valueReference="416" description="Time-varying part of the desired stiffness (eq. 22): K_d(t) = K_c + K_v(t) (row 4, column 3)" causality="input" variability="continuous">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[4,4]" valueReference="417" description="Time-varying part of the desired stiffness (eq. 22): K_d(t) = K_c + K_v(t) (row 4, column 4)" causality="input" variability="continuous">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[4,5]" valueReference="418" description="Time-varying part of the desired stiffness (eq. 22): K_d(t) = K_c + K_v(t) (row 4, column 5)" causality="input" variability="continuous">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[4,6]" valueReference="419" description="Time-varying part of the desired stiffness (eq. 22): K_d(t) = K_c + K_v(t) (row 4, column 6)" causality="input" variability="continuous">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[4,7]" valueReference="420" description="Time-varying part of the desired stiffness (eq. 22): K_d(t) = K_c + K_v(t) (row 4, column 7)" causality="input" variability="continuous">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[5,1]" valueReference="421" description="Time-varying part of the desired stiffness (eq. 22): K_d(t) = K_c + K_v(t) (row 5, column 1)" causality="input" variability="continuous">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[5,2]" valueReference="422" description="Time-varying part of the desired stiffness (eq. 22): K_d(t) = K_c + K_v(t) (row 5, column 2)" causality="input" variability="continuous">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[5,3]" valueReference="423" description="Time-varying part of the desired stiffness (eq. 22): K_d(t) = K_c + K_v(t) (row 5, column 3)" causality="input" variability="continuous">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[5,4]" valueReference="424" description="Time-varying part of the desired stiffness (eq. 22): K_d(t) = K_c + K_v(t) (row 5, column 4)" causality="input" variability="continuous">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[5,5]" valueReference="425" description="Time-varying part of the desired stiffness (eq. 22): K_d(t) = K_c + K_v(t) (row 5, column 5)" causality="input" variability="continuous">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[5,6]" valueReference="426" description="Time-varying part of the desired stiffness (eq. 22): K_d(t) = K_c + K_v(t) (row 5, column 6)" causality="input" variability="continuous">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[5,7]" valueReference="427" description="Time-varying part of the desired stiffness (eq. 22): K_d(t) = K_c + K_v(t) (row 5, column 7)" causality="input" variability="continuous">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[6,1]" valueReference="428" description="Time-varying part of the desired stiffness (eq. 22): K_d(t) = K_c + K_v(t) (row 6, column 1)" causality="input" variability="continuous">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[6,2]" valueReference="429" description="Time-varying part of the desired stiffness (eq. 22): K_d(t) = K_c + K_v(t) (row 6, column 2)" causality="input" variability="continuous">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[6,3]" valueReference="430" description="Time-varying part of the desired stiffness (eq. 22): K_d(t) = K_c + K_v(t) (row 6, column 3)" causality="input" variability="continuous">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[6,4]" valueReference="431" description="Time-varying part of the desired stiffness (eq. 22): K_d(t) = K_c + K_v(t) (row 6, column 4)" causality="input" variability="continuous">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[6,5]" valueReference="432" description="Time-varying part of the desired stiffness (eq. 22): K_d(t) = K_c + K_v(t) (row 6, column 5)" causality="input" variability="continuous">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[6,6]" valueReference="433" description="Time-varying part of the desired stiffness (eq. 22): K_d(t) = K_c + K_v(t) (row 6, column 6)" causality="input" variability="continuous">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[6,7]" valueReference="434" description="Time-varying part of the desired stiffness (eq. 22): K_d(t) = K_c + K_v(t) (row 6, column 7)" causality="input" variability="continuous">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[7,1]" valueReference="435" description="Time-varying part of the desired stiffness (eq. 22): K_d(t) = K_c + K_v(t) (row 7, column 1)" causality="input" variability="continuous">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[7,2]" valueReference="436" description="Time-varying part of the desired stiffness (eq. 22): K_d(t) = K_c + K_v(t) (row 7, column 2)" causality="input" variability="continuous">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[7,3]" valueReference="437" description="Time-varying part of the desired stiffness (eq. 22): K_d(t) = K_c + K_v(t) (row 7, column 3)" causality="input" variability="continuous">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[7,4]" valueReference="438" description="Time-varying part of the desired stiffness (eq. 22): K_d(t) = K_c + K_v(t) (row 7, column 4)" causality="input" variability="continuous">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[7,5]" valueReference="439" description="Time-varying part of the desired stiffness (eq. 22): K_d(t) = K_c + K_v(t) (row 7, column 5)" causality="input" variability="continuous">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[7,6]" valueReference="440" description="Time-varying part of the desired stiffness (eq. 22): K_d(t) = K_c + K_v(t) (row 7, column 6)" causality="input" variability="continuous">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[7,7]" valueReference="441" description="Time-varying part of the desired stiffness (eq. 22): K_d(t) = K_c + K_v(t) (row 7, column 7)" causality="input" variability="continuous">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_g[1]" valueReference="442" description="Gravity compensation force (axis 1)" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_g[2]" valueReference="443" description="Gravity compensation force (axis 2)" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_g[3]" valueReference="444" description="Gravity compensation force (axis 3)" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_g[4]" valueReference="445" description="Gravity compensation force (axis 4)" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_g[5]" valueReference="446" description="Gravity compensation force (axis 5)" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_g[6]" valueReference="447" description="Gravity compensation force (axis 6)" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_g[7]" valueReference="448" description="Gravity compensation force (axis 7)" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_tau[1]" valueReference="449" description="Control force, held over the next step (axis 1)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="F_tau[2]" valueReference="450" description="Control force, held over the next step (axis 2)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="F_tau[3]" valueReference="451" description="Control force, held over the next step (axis 3)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="F_tau[4]" valueReference="452" description="Control force, held over the next step (axis 4)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="F_tau[5]" valueReference="453" description="Control force, held over the next step (axis 5)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="F_tau[6]" valueReference="454" description="Control force, held over the next step (axis 6)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="F_tau[7]" valueReference="455" description="Control force, held over the next step (axis 7)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="e[1]" valueReference="456" description="Tracking error x - x_d (axis 1)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="e[2]" valueReference="457" description="Tracking error x - x_d (axis 2)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="e[3]" valueReference="458" description="Tracking error x - x_d (axis 3)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="e[4]" valueReference="459" description="Tracking error x - x_d (axis 4)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="e[5]" valueReference="460" description="Tracking error x - x_d (axis 5)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="e[6]" valueReference="461" description="Tracking error x - x_d (axis 6)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="e[7]" valueReference="462" description="Tracking error x - x_d (axis 7)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="T" valueReference="463" description="Tank energy at this communication point (0 without a tank)" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="x_t" valueReference="464" description="Tank state: ln T or sqrt(2 T) (0 without a tank)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="sigma" valueReference="465" description="1 if the step that ended stored all its energy, 0 if the full tank refused some (paper update: eq. 8)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="valve" valueReference="466" description="Fraction of the time-varying impedance the tank lets through, in [0, 1]" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="P_tank" valueReference="467" description="Power drawn from the tank over the step that ended" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="passivity_margin" valueReference="468" description="Integral of e'.F_ext minus the storage increase W(t) - W(0); &gt;= 0 while passive" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="h_max" valueReference="469" description="Longest communication step the master will take (tank controllers): each step is planned for max(previous step, h_max). A master that varies its step must set it; 0 plans for the previous step, exact only for constant steps" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="model_error_gain" valueReference="470" description="Rate at which the tank controllers' estimate of the robot-model error follows each step's measurement; the estimate is cancelled over the next step. 0 (default) trusts the model, as the paper does; 0.5 is recommended when a robot (real or simulated) is in the loop, never when x and v are signals the force does not move (the estimate would wind up)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="model_error_energy" valueReference="471" description="Tank energy the plant took (&lt; 0) or gave beyond what the valve predicted, summed since the start: the cost of model error and of steps longer than planned (about 1e-12 J with an exact model)" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="F_model_error[1]" valueReference="472" description="Force by which the robot model was wrong over the step that ended, Lambda (x''_measured - x''_model); 0 while exact to 1e-6 (axis 1)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="F_model_error[2]" valueReference="473" description="Force by which the robot model was wrong over the step that ended, Lambda (x''_measured - x''_model); 0 while exact to 1e-6 (axis 2)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="F_model_error[3]" valueReference="474" description="Force by which the robot model was wrong over the step that ended, Lambda (x''_measured - x''_model); 0 while exact to 1e-6 (axis 3)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="F_model_error[4]" valueReference="475" description="Force by which the robot model was wrong over the step that ended, Lambda (x''_measured - x''_model); 0 while exact to 1e-6 (axis 4)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="F_model_error[5]" valueReference="476" description="Force by which the robot model was wrong over the step that ended, Lambda (x''_measured - x''_model); 0 while exact to 1e-6 (axis 5)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="F_model_error[6]" valueReference="477" description="Force by which the robot model was wrong over the step that ended, Lambda (x''_measured - x''_model); 0 while exact to 1e-6 (axis 6)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="F_model_error[7]" valueReference="478" description="Force by which the robot model was wrong over the step that ended, Lambda (x''_measured - x''_model); 0 while exact to 1e-6 (axis 7)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="force_sensing" valueReference="479" description="F_ext: held by the plant over each step (the paper's experiment), or a contact force sampled while it changes (its work booked by the trapezoid)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="ForceSensing" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="controller_code" valueReference="480" description="Which controller computes F_tau as an Integer, for importers without Enumerations: 1 = conventional, 2 = quadratic, 3 = exponential; 0 uses controller" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="3" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tank_update_code" valueReference="481" description="How the tank is updated between communication points as an Integer, for importers without Enumerations: 1 = exact, 2 = paper; 0 uses tank_update" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="force_sensing_code" valueReference="482" description="What the measured external force does within a step as an Integer, for importers without Enumerations: 1 = held, 2 = continuous; 0 uses force_sensing" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="reference_energy" valueReference="483" description="Energy the reference's jumps added to the error's storage (&lt; 0: took), summed since the start: a new goal, a jump of v_d or a master's first step. Booked here, not charged to the tank; passivity_margin counts it as supplied (docs/controller.md 14)" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="robot_model" valueReference="484" description="Robot model used for compensation: the constant parameters Lambda and mu, or the inputs Lambda_m and mu_m read every step (a robot whose dynamics change with its configuration, eq. 11)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="RobotModelSource" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="robot_model_code" valueReference="485" description="Where the controller takes its robot model from as an Integer, for importers without Enumerations: 1 = parameters, 2 = inputs; 0 uses robot_model" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_m[1,1]" valueReference="486" description="Robot inertia Lambda(x) at this step, read when robot_model = inputs (eq. 11): symmetric to 1e-9 relative, positive definite (row 1, column 1)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_m[1,2]" valueReference="487" description="Robot inertia Lambda(x) at this step, read when robot_model = inputs (eq. 11): symmetric to 1e-9 relative, positive definite (row 1, column 2)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_m[1,3]" valueReference="488" description="Robot inertia Lambda(x) at this step, read when robot_model = inputs (eq. 11): symmetric to 1e-9 relative, positive definite (row 1, column 3)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_m[1,4]" valueReference="489" description="Robot inertia Lambda(x) at this step, read when robot_model = inputs (eq. 11): symmetric to 1e-9 relative, positive definite (row 1, column 4)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_m[1,5]" valueReference="490" description="Robot inertia Lambda(x) at this step, read when robot_model = inputs (eq. 11): symmetric to 1e-9 relative, positive definite (row 1, column 5)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_m[1,6]" valueReference="491" description="Robot inertia Lambda(x) at this step, read when robot_model = inputs (eq. 11): symmetric to 1e-9 relative, positive definite (row 1, column 6)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_m[1,7]" valueReference="492" description="Robot inertia Lambda(x) at this step, read when robot_model = inputs (eq. 11): symmetric to 1e-9 relative, positive definite (row 1, column 7)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_m[2,1]" valueReference="493" description="Robot inertia Lambda(x) at this step, read when robot_model = inputs (eq. 11): symmetric to 1e-9 relative, positive definite (row 2, column 1)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_m[2,2]" valueReference="494" description="Robot inertia Lambda(x) at this step, read when robot_model = inputs (eq. 11): symmetric to 1e-9 relative, positive definite (row 2, column 2)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_m[2,3]" valueReference="495" description="Robot inertia Lambda(x) at this step, read when robot_model = inputs (eq. 11): symmetric to 1e-9 relative, positive definite (row 2, column 3)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_m[2,4]" valueReference="496" description="Robot inertia Lambda(x) at this step, read when robot_model = inputs (eq. 11): symmetric to 1e-9 relative, positive definite (row 2, column 4)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_m[2,5]" valueReference="497" description="Robot inertia Lambda(x) at this step, read when robot_model = inputs (eq. 11): symmetric to 1e-9 relative, positive definite (row 2, column 5)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_m[2,6]" valueReference="498" description="Robot inertia Lambda(x) at this step, read when robot_model = inputs (eq. 11): symmetric to 1e-9 relative, positive definite (row 2, column 6)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_m[2,7]" valueReference="499" description="Robot inertia Lambda(x) at this step, read when robot_model = inputs (eq. 11): symmetric to 1e-9 relative, positive definite (row 2, column 7)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_m[3,1]" valueReference="500" description="Robot inertia Lambda(x) at this step, read when robot_model = inputs (eq. 11): symmetric to 1e-9 relative, positive definite (row 3, column 1)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_m[3,2]" valueReference="501" description="Robot inertia Lambda(x) at this step, read when robot_model = inputs (eq. 11): symmetric to 1e-9 relative, positive definite (row 3, column 2)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_m[3,3]" valueReference="502" description="Robot inertia Lambda(x) at this step, read when robot_model = inputs (eq. 11): symmetric to 1e-9 relative, positive definite (row 3, column 3)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_m[3,4]" valueReference="503" description="Robot inertia Lambda(x) at this step, read when robot_model = inputs (eq. 11): symmetric to 1e-9 relative, positive definite (row 3, column 4)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_m[3,5]" valueReference="504" description="Robot inertia Lambda(x) at this step, read when robot_model = inputs (eq. 11): symmetric to 1e-9 relative, positive definite (row 3, column 5)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_m[3,6]" valueReference="505" description="Robot inertia Lambda(x) at this step, read when robot_model = inputs (eq. 11): symmetric to 1e-9 relative, positive definite (row 3, column 6)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_m[3,7]" valueReference="506" description="Robot inertia Lambda(x) at this step, read when robot_model = inputs (eq. 11): symmetric to 1e-9 relative, positive definite (row 3, column 7)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_m[4,1]" valueReference="507" description="Robot inertia Lambda(x) at this step, read when robot_model = inputs (eq. 11): symmetric to 1e-9 relative, positive definite (row 4, column 1)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_m[4,2]" valueReference="508" description="Robot inertia Lambda(x) at this step, read when robot_model = inputs (eq. 11): symmetric to 1e-9 relative, positive definite (row 4, column 2)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_m[4,3]" valueReference="509" description="Robot inertia Lambda(x) at this step, read when robot_model = inputs (eq. 11): symmetric to 1e-9 relative, positive definite (row 4, column 3)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_m[4,4]" valueReference="510" description="Robot inertia Lambda(x) at this step, read when robot_model = inputs (eq. 11): symmetric to 1e-9 relative, positive definite (row 4, column 4)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_m[4,5]" valueReference="511" description="Robot inertia Lambda(x) at this step, read when robot_model = inputs (eq. 11): symmetric to 1e-9 relative, positive definite (row 4, column 5)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_m[4,6]" valueReference="512" description="Robot inertia Lambda(x) at this step, read when robot_model = inputs (eq. 11): symmetric to 1e-9 relative, positive definite (row 4, column 6)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_m[4,7]" valueReference="513" description="Robot inertia Lambda(x) at this step, read when robot_model = inputs (eq. 11): symmetric to 1e-9 relative, positive definite (row 4, column 7)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_m[5,1]" valueReference="514" description="Robot inertia Lambda(x) at this step, read when robot_model = inputs (eq. 11): symmetric to 1e-9 relative, positive definite (row 5, column 1)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_m[5,2]" valueReference="515" description="Robot inertia Lambda(x) at this step, read when robot_model = inputs (eq. 11): symmetric to 1e-9 relative, positive definite (row 5, column 2)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_m[5,3]" valueReference="516" description="Robot inertia Lambda(x) at this step, read when robot_model = inputs (eq. 11): symmetric to 1e-9 relative, positive definite (row 5, column 3)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_m[5,4]" valueReference="517" description="Robot inertia Lambda(x) at this step, read when robot_model = inputs (eq. 11): symmetric to 1e-9 relative, positive definite (row 5, column 4)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_m[5,5]" valueReference="518" description="Robot inertia Lambda(x) at this step, read when robot_model = inputs (eq. 11): symmetric to 1e-9 relative, positive definite (row 5, column 5)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_m[5,6]" valueReference="519" description="Robot inertia Lambda(x) at this step, read when robot_model = inputs (eq. 11): symmetric to 1e-9 relative, positive definite (row 5, column 6)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_m[5,7]" valueReference="520" description="Robot inertia Lambda(x) at this step, read when robot_model = inputs (eq. 11): symmetric to 1e-9 relative, positive definite (row 5, column 7)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_m[6,1]" valueReference="521" description="Robot inertia Lambda(x) at this step, read when robot_model = inputs (eq. 11): symmetric to 1e-9 relative, positive definite (row 6, column 1)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_m[6,2]" valueReference="522" description="Robot inertia Lambda(x) at this step, read when robot_model = inputs (eq. 11): symmetric to 1e-9 relative, positive definite (row 6, column 2)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_m[6,3]" valueReference="523" description="Robot inertia Lambda(x) at this step, read when robot_model = inputs (eq. 11): symmetric to 1e-9 relative, positive definite (row 6, column 3)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_m[6,4]" valueReference="524" description="Robot inertia Lambda(x) at this step, read when robot_model = inputs (eq. 11): symmetric to 1e-9 relative, positive definite (row 6, column 4)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_m[6,5]" valueReference="525" description="Robot inertia Lambda(x) at this step, read when robot_model = inputs (eq. 11): symmetric to 1e-9 relative, positive definite (row 6, column 5)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_m[6,6]" valueReference="526" description="Robot inertia Lambda(x) at this step, read when robot_model = inputs (eq. 11): symmetric to 1e-9 relative, positive definite (row 6, column 6)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_m[6,7]" valueReference="527" description="Robot inertia Lambda(x) at this step, read when robot_model = inputs (eq. 11): symmetric to 1e-9 relative, positive definite (row 6, column 7)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_m[7,1]" valueReference="528" description="Robot inertia Lambda(x) at this step, read when robot_model = inputs (eq. 11): symmetric to 1e-9 relative, positive definite (row 7, column 1)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_m[7,2]" valueReference="529" description="Robot inertia Lambda(x) at this step, read when robot_model = inputs (eq. 11): symmetric to 1e-9 relative, positive definite (row 7, column 2)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_m[7,3]" valueReference="530" description="Robot inertia Lambda(x) at this step, read when robot_model = inputs (eq. 11): symmetric to 1e-9 relative, positive definite (row 7, column 3)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_m[7,4]" valueReference="531" description="Robot inertia Lambda(x) at this step, read when robot_model = inputs (eq. 11): symmetric to 1e-9 relative, positive definite (row 7, column 4)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_m[7,5]" valueReference="532" description="Robot inertia Lambda(x) at this step, read when robot_model = inputs (eq. 11): symmetric to 1e-9 relative, positive definite (row 7, column 5)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_m[7,6]" valueReference="533" description="Robot inertia Lambda(x) at this step, read when robot_model = inputs (eq. 11): symmetric to 1e-9 relative, positive definite (row 7, column 6)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_m[7,7]" valueReference="534" description="Robot inertia Lambda(x) at this step, read when robot_model = inputs (eq. 11): symmetric to 1e-9 relative, positive definite (row 7, column 7)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_m[1,1]" valueReference="535" description="Robot Coriolis/damping matrix mu(x, x') at this step, read when robot_model = inputs (eq. 11) (row 1, column 1)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="mu_m[1,2]" valueReference="536" description="Robot Coriolis/damping matrix mu(x, x') at this step, read when robot_model = inputs (eq. 11) (row 1, column 2)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_m[1,3]" valueReference="537" description="Robot Coriolis/damping matrix mu(x, x') at this step, read when robot_model = inputs (eq. 11) (row 1, column 3)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_m[1,4]" valueReference="538" description="Robot Coriolis/damping matrix mu(x, x') at this step, read when robot_model = inputs (eq. 11) (row 1, column 4)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_m[1,5]" valueReference="539" description="Robot Coriolis/damping matrix mu(x, x') at this step, read when robot_model = inputs (eq. 11) (row 1, column 5)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_m[1,6]" valueReference="540" description="Robot Coriolis/damping matrix mu(x, x') at this step, read when robot_model = inputs (eq. 11) (row 1, column 6)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_m[1,7]" valueReference="541" description="Robot Coriolis/damping matrix mu(x, x') at this step, read when robot_model = inputs (eq. 11) (row 1, column 7)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_m[2,1]" valueReference="542" description="Robot Coriolis/damping matrix mu(x, x') at this step, read when robot_model = inputs (eq. 11) (row 2, column 1)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_m[2,2]" valueReference="543" description="Robot Coriolis/damping matrix mu(x, x') at this step, read when robot_model = inputs (eq. 11) (row 2, column 2)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="mu_m[2,3]" valueReference="544" description="Robot Coriolis/damping matrix mu(x, x') at this step, read when robot_model = inputs (eq. 11) (row 2, column 3)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_m[2,4]" valueReference="545" description="Robot Coriolis/damping matrix mu(x, x') at this step, read when robot_model = inputs (eq. 11) (row 2, column 4)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_m[2,5]" valueReference="546" description="Robot Coriolis/damping matrix mu(x, x') at this step, read when robot_model = inputs (eq. 11) (row 2, column 5)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_m[2,6]" valueReference="547" description="Robot Coriolis/damping matrix mu(x, x') at this step, read when robot_model = inputs (eq. 11) (row 2, column 6)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_m[2,7]" valueReference="548" description="Robot Coriolis/damping matrix mu(x, x') at this step, read when robot_model = inputs (eq. 11) (row 2, column 7)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_m[3,1]" valueReference="549" description="Robot Coriolis/damping matrix mu(x, x') at this step, read when robot_model = inputs (eq. 11) (row 3, column 1)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_m[3,2]" valueReference="550" description="Robot Coriolis/damping matrix mu(x, x') at this step, read when robot_model = inputs (eq. 11) (row 3, column 2)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_m[3,3]" valueReference="551" description="Robot Coriolis/damping matrix mu(x, x') at this step, read when robot_model = inputs (eq. 11) (row 3, column 3)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="mu_m[3,4]" valueReference="552" description="Robot Coriolis/damping matrix mu(x, x') at this step, read when robot_model = inputs (eq. 11) (row 3, column 4)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_m[3,5]" valueReference="553" description="Robot Coriolis/damping matrix mu(x, x') at this step, read when robot_model = inputs (eq. 11) (row 3, column 5)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_m[3,6]" valueReference="554" description="Robot Coriolis/damping matrix mu(x, x') at this step, read when robot_model = inputs (eq. 11) (row 3, column 6)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_m[3,7]" valueReference="555" description="Robot Coriolis/damping matrix mu(x, x') at this step, read when robot_model = inputs (eq. 11) (row 3, column 7)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_m[4,1]" valueReference="556" description="Robot Coriolis/damping matrix mu(x, x') at this step, read when robot_model = inputs (eq. 11) (row 4, column 1)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_m[4,2]" valueReference="557" description="Robot Coriolis/damping matrix mu(x, x') at this step, read when robot_model = inputs (eq. 11) (row 4, column 2)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_m[4,3]" valueReference="558" description="Robot Coriolis/damping matrix mu(x, x') at this step, read when robot_model = inputs (eq. 11) (row 4, column 3)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_m[4,4]" valueReference="559" description="Robot Coriolis/damping matrix mu(x, x') at this step, read when robot_model = inputs (eq. 11) (row 4, column 4)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="mu_m[4,5]" valueReference="560" description="Robot Coriolis/damping matrix mu(x, x') at this step, read when robot_model = inputs (eq. 11) (row 4, column 5)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_m[4,6]" valueReference="561" description="Robot Coriolis/damping matrix mu(x, x') at this step, read when robot_model = inputs (eq. 11) (row 4, column 6)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_m[4,7]" valueReference="562" description="Robot Coriolis/damping matrix mu(x, x') at this step, read when robot_model = inputs (eq. 11) (row 4, column 7)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_m[5,1]" valueReference="563" description="Robot Coriolis/damping matrix mu(x, x') at this step, read when robot_model = inputs (eq. 11) (row 5, column 1)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_m[5,2]" valueReference="564" description="Robot Coriolis/damping matrix mu(x, x') at this step, read when robot_model = inputs (eq. 11) (row 5, column 2)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_m[5,3]" valueReference="565" description="Robot Coriolis/damping matrix mu(x, x') at this step, read when robot_model = inputs (eq. 11) (row 5, column 3)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_m[5,4]" valueReference="566" description="Robot Coriolis/damping matrix mu(x, x') at this step, read when robot_model = inputs (eq. 11) (row 5, column 4)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_m[5,5]" valueReference="567" description="Robot Coriolis/damping matrix mu(x, x') at this step, read when robot_model = inputs (eq. 11) (row 5, column 5)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="mu_m[5,6]" valueReference="568" description="Robot Coriolis/damping matrix mu(x, x') at this step, read when robot_model = inputs (eq. 11) (row 5, column 6)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_m[5,7]" valueReference="569" description="Robot Coriolis/damping matrix mu(x, x') at this step, read when robot_model = inputs (eq. 11) (row 5, column 7)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_m[6,1]" valueReference="570" description="Robot Coriolis/damping matrix mu(x, x') at this step, read when robot_model = inputs (eq. 11) (row 6, column 1)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_m[6,2]" valueReference="571" description="Robot Coriolis/damping matrix mu(x, x') at this step, read when robot_model = inputs (eq. 11) (row 6, column 2)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_m[6,3]" valueReference="572" description="Robot Coriolis/damping matrix mu(x, x') at this step, read when robot_model = inputs (eq. 11) (row 6, column 3)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_m[6,4]" valueReference="573" description="Robot Coriolis/damping matrix mu(x, x') at this step, read when robot_model = inputs (eq. 11) (row 6, column 4)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_m[6,5]" valueReference="574" description="Robot Coriolis/damping matrix mu(x, x') at this step, read when robot_model = inputs (eq. 11) (row 6, column 5)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_m[6,6]" valueReference="575" description="Robot Coriolis/damping matrix mu(x, x') at this step, read when robot_model = inputs (eq. 11) (row 6, column 6)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="mu_m[6,7]" valueReference="576" description="Robot Coriolis/damping matrix mu(x, x') at this step, read when robot_model = inputs (eq. 11) (row 6, column 7)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_m[7,1]" valueReference="577" description="Robot Coriolis/damping matrix mu(x, x') at this step, read when robot_model = inputs (eq. 11) (row 7, column 1)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_m[7,2]" valueReference="578" description="Robot Coriolis/damping matrix mu(x, x') at this step, read when robot_model = inputs (eq. 11) (row 7, column 2)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_m[7,3]" valueReference="579" description="Robot Coriolis/damping matrix mu(x, x') at this step, read when robot_model = inputs (eq. 11) (row 7, column 3)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_m[7,4]" valueReference="580" description="Robot Coriolis/damping matrix mu(x, x') at this step, read when robot_model = inputs (eq. 11) (row 7, column 4)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_m[7,5]" valueReference="581" description="Robot Coriolis/damping matrix mu(x, x') at this step, read when robot_model = inputs (eq. 11) (row 7, column 5)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_m[7,6]" valueReference="582" description="Robot Coriolis/damping matrix mu(x, x') at this step, read when robot_model = inputs (eq. 11) (row 7, column 6)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_m[7,7]" valueReference="583" description="Robot Coriolis/damping matrix mu(x, x') at this step, read when robot_model = inputs (eq. 11) (row 7, column 7)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="actuation_delay" valueReference="584" description="Samples by which the plant holds F_tau late beyond the master's call order (a robot's cycle between reading the state and applying the torque): the tank controllers plan each force for the state at which it acts. A master that passes F_tau on from before it set the inputs (a Jacobi master: fmpy's SSP loop, libcosim) is detected and adds 1. At most 4 in all" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="3" start="0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="450" dependencies="254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 443 444 445 446 447 448 449 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584"/>
      <Unknown index="451" dependencies="254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 443 444 445 446 447 448 449 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584"/>
      <Unknown index="452" dependencies="254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 443 444 445 446 447 448 449 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584"/>
      <Unknown index="453" dependencies="254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 443 444 445 446 447 448 449 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584"/>
      <Unknown index="454" dependencies="254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 443 444 445 446 447 448 449 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584"/>
      <Unknown index="455" dependencies="254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 443 444 445 446 447 448 449 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584"/>
      <Unknown index="456" dependencies="254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 443 444 445 446 447 448 449 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584"/>
      <Unknown index="457" dependencies="254 255 256 257 258 259 260 275 276 277 278 279 280 281"/>
      <Unknown index="458" dependencies="254 255 256 257 258 259 260 275 276 277 278 279 280 281"/>
      <Unknown index="459" dependencies="254 255 256 257 258 259 260 275 276 277 278 279 280 281"/>
      <Unknown index="460" dependencies="254 255 256 257 258 259 260 275 276 277 278 279 280 281"/>
      <Unknown index="461" dependencies="254 255 256 257 258 259 260 275 276 277 278 279 280 281"/>
      <Unknown index="462" dependencies="254 255 256 257 258 259 260 275 276 277 278 279 280 281"/>
      <Unknown index="463" dependencies="254 255 256 257 258 259 260 275 276 277 278 279 280 281"/>
      <Unknown index="464" dependencies="254 255 256 257 258 259 260 261 262 263 264 265 266 267 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 268 269 270 271 272 273 274 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442"/>
      <Unknown index="465" dependencies="254 255 256 257 258 259 260 261 262 263 264 265 266 267 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 268 269 270 271 272 273 274 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442"/>
      <Unknown index="466" dependencies="254 255 256 257 258 259 260 261 262 263 264 265 266 267 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 268 269 270 271 272 273 274 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442"/>
      <Unknown index="467" dependencies="254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 443 444 445 446 447 448 449 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584"/>
      <Unknown index="468" dependencies="254 255 256 257 258 259 260 261 262 263 264 265 266 267 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 268 269 270 271 272 273 274 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442"/>
      <Unknown index="469" dependencies="254 255 256 257 258 259 260 261 262 263 264 265 266 267 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 268 269 270 271 272 273 274 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442"/>
      <Unknown index="472" dependencies="254 255 256 257 258 259 260 261 262 263 264 265 266 267 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 268 269 270 271 272 273 274 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442"/>
      <Unknown index="473" dependencies="254 255 256 257 258 259 260 261 262 263 264 265 266 267 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 268 269 270 271 272 273 274 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584"/>
      <Unknown index="474" dependencies="254 255 256 257 258 259 260 261 262 263 264 265 266 267 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 268 269 270 271 272 273 274 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584"/>
      <Unknown index="475" dependencies="254 255 256 257 258 259 260 261 262 263 264 265 266 267 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 268 269 270 271 272 273 274 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584"/>
      <Unknown index="476" dependencies="254 255 256 257 258 259 260 261 262 263 264 265 266 267 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 268 269 270 271 272 273 274 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584"/>
      <Unknown index="477" dependencies="254 255 256 257 258 259 260 261 262 263 264 265 266 267 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 268 269 270 271 272 273 274 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584"/>
      <Unknown index="478" dependencies="254 255 256 257 258 259 260 261 262 263 264 265 266 267 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 268 269 270 271 272 273 274 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584"/>
      <Unknown index="479" dependencies="254 255 256 257 258 259 260 261 262 263 264 265 266 267 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 268 269 270 271 272 273 274 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584"/>
      <Unknown index="484" dependencies="254 255 256 257 258 259 260 261 262 263 264 265 266 267 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 268 269 270 271 272 273 274 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="450" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 470 471 480 481 482 483 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585"/>
      <Unknown index="451" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 470 471 480 481 482 483 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585"/>
      <Unknown index="452" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 470 471 480 481 482 483 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585"/>
      <Unknown index="453" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 470 471 480 481 482 483 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585"/>
      <Unknown index="454" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 470 471 480 481 482 483 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585"/>
      <Unknown index="455" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 470 471 480 481 482 483 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585"/>
      <Unknown index="456" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 470 471 480 481 482 483 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585"/>
      <Unknown index="457" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 275 276 277 278 279 280 281 470 471 480 481 482 483 485 486 585"/>
      <Unknown index="458" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 275 276 277 278 279 280 281 470 471 480 481 482 483 485 486 585"/>
      <Unknown index="459" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 275 276 277 278 279 280 281 470 471 480 481 482 483 485 486 585"/>
      <Unknown index="460" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 275 276 277 278 279 280 281 470 471 480 481 482 483 485 486 585"/>
      <Unknown index="461" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 275 276 277 278 279 280 281 470 471 480 481 482 483 485 486 585"/>
      <Unknown index="462" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 275 276 277 278 279 280 281 470 471 480 481 482 483 485 486 585"/>
      <Unknown index="463" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 275 276 277 278 279 280 281 470 471 480 481 482 483 485 486 585"/>
      <Unknown index="464" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 470 471 480 481 482 483 485 486 585"/>
      <Unknown index="465" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 470 471 480 481 482 483 485 486 585"/>
      <Unknown index="466" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 470 471 480 481 482 483 485 486 585"/>
      <Unknown index="467" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 470 471 480 481 482 483 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585"/>
      <Unknown index="468" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 470 471 480 481 482 483 485 486 585"/>
      <Unknown index="469" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 470 471 480 481 482 483 485 486 585"/>
      <Unknown index="472" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 470 471 480 481 482 483 485 486 585"/>
      <Unknown index="473" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 470 471 480 481 482 483 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585"/>
      <Unknown index="474" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 470 471 480 481 482 483 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585"/>
      <Unknown index="475" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 470 471 480 481 482 483 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585"/>
      <Unknown index="476" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 470 471 480 481 482 483 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585"/>
      <Unknown index="477" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 470 471 480 481 482 483 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585"/>
      <Unknown index="478" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 470 471 480 481 482 483 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585"/>
      <Unknown index="479" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 470 471 480 481 482 483 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585"/>
      <Unknown index="484" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 470 471 480 481 482 483 485 486 585"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
