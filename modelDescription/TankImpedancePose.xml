<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="TankImpedancePose" guid="{5459b87f-0fac-5dd7-9957-25fda714448c}" description="Pose (position and orientation) impedance with an energy tank for a 7-joint torque-controlled arm: from q, dq, the flange's pose p, R and Jacobian J, and M, C, g (PandaJoints' outputs), the joint torques tau that make the flange behave like Lambda_d(t) dv' + D_d(t) dv + g(xi; K_d(t)) = F_ext on SE(3) while the tank keeps the loop passive; the redundant joints follow a posture in the null space; tau within the arm's bounds and rate" author="The tank-impedance developers" version="0.1.0" copyright="Copyright (c) 2026 The tank-impedance developers" license="MIT OR Apache-2.0" generationTool="tank-impedance 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="TankImpedancePose" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <SimpleType name="ControllerKind" description="Which controller computes F_tau">
      <Enumeration>
        <Item name="conventional" value="1" description="The desired impedance (18) applied directly, no tank (unprotected baseline)"/>
        <Item name="quadratic" value="2" description="Energy tank with T = x_t^2/2 (eqs. 36-37)"/>
        <Item name="exponential" value="3" description="Energy tank with T = exp(x_t) (eqs. 25-29)"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Calls that return fmi2Error or fmi2Fatal, and why"/>
    <Category name="logStatusWarning" description="Calls that return fmi2Warning or fmi2Discard, and why"/>
    <Category name="logEvents" description="Lifecycle: instantiation, initialization, reset, state save and restore"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="10.0" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="controller" valueReference="0" description="Controller: conventional (no tank), quadratic or exponential tank (the same forces under exact books)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="ControllerKind" start="3"/>
    </ScalarVariable>
    <ScalarVariable name="controller_code" valueReference="1" description="Which controller computes F_tau as an Integer, for importers without Enumerations: 1 = conventional, 2 = quadratic, 3 = exponential; 0 uses controller" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="3" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[1,1]" valueReference="2" description="Constant part of the desired inertia (eq. 22), 6 x 6 SPD: kg on the translation, kg.m2 on the rotation (row 1, column 1)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[1,2]" valueReference="3" description="Constant part of the desired inertia (eq. 22), 6 x 6 SPD: kg on the translation, kg.m2 on the rotation (row 1, column 2)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[1,3]" valueReference="4" description="Constant part of the desired inertia (eq. 22), 6 x 6 SPD: kg on the translation, kg.m2 on the rotation (row 1, column 3)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[1,4]" valueReference="5" description="Constant part of the desired inertia (eq. 22), 6 x 6 SPD: kg on the translation, kg.m2 on the rotation (row 1, column 4)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[1,5]" valueReference="6" description="Constant part of the desired inertia (eq. 22), 6 x 6 SPD: kg on the translation, kg.m2 on the rotation (row 1, column 5)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[1,6]" valueReference="7" description="Constant part of the desired inertia (eq. 22), 6 x 6 SPD: kg on the translation, kg.m2 on the rotation (row 1, column 6)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[2,1]" valueReference="8" description="Constant part of the desired inertia (eq. 22), 6 x 6 SPD: kg on the translation, kg.m2 on the rotation (row 2, column 1)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[2,2]" valueReference="9" description="Constant part of the desired inertia (eq. 22), 6 x 6 SPD: kg on the translation, kg.m2 on the rotation (row 2, column 2)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[2,3]" valueReference="10" description="Constant part of the desired inertia (eq. 22), 6 x 6 SPD: kg on the translation, kg.m2 on the rotation (row 2, column 3)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[2,4]" valueReference="11" description="Constant part of the desired inertia (eq. 22), 6 x 6 SPD: kg on the translation, kg.m2 on the rotation (row 2, column 4)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[2,5]" valueReference="12" description="Constant part of the desired inertia (eq. 22), 6 x 6 SPD: kg on the translation, kg.m2 on the rotation (row 2, column 5)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[2,6]" valueReference="13" description="Constant part of the desired inertia (eq. 22), 6 x 6 SPD: kg on the translation, kg.m2 on the rotation (row 2, column 6)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[3,1]" valueReference="14" description="Constant part of the desired inertia (eq. 22), 6 x 6 SPD: kg on the translation, kg.m2 on the rotation (row 3, column 1)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[3,2]" valueReference="15" description="Constant part of the desired inertia (eq. 22), 6 x 6 SPD: kg on the translation, kg.m2 on the rotation (row 3, column 2)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[3,3]" valueReference="16" description="Constant part of the desired inertia (eq. 22), 6 x 6 SPD: kg on the translation, kg.m2 on the rotation (row 3, column 3)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[3,4]" valueReference="17" description="Constant part of the desired inertia (eq. 22), 6 x 6 SPD: kg on the translation, kg.m2 on the rotation (row 3, column 4)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[3,5]" valueReference="18" description="Constant part of the desired inertia (eq. 22), 6 x 6 SPD: kg on the translation, kg.m2 on the rotation (row 3, column 5)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[3,6]" valueReference="19" description="Constant part of the desired inertia (eq. 22), 6 x 6 SPD: kg on the translation, kg.m2 on the rotation (row 3, column 6)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[4,1]" valueReference="20" description="Constant part of the desired inertia (eq. 22), 6 x 6 SPD: kg on the translation, kg.m2 on the rotation (row 4, column 1)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[4,2]" valueReference="21" description="Constant part of the desired inertia (eq. 22), 6 x 6 SPD: kg on the translation, kg.m2 on the rotation (row 4, column 2)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[4,3]" valueReference="22" description="Constant part of the desired inertia (eq. 22), 6 x 6 SPD: kg on the translation, kg.m2 on the rotation (row 4, column 3)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[4,4]" valueReference="23" description="Constant part of the desired inertia (eq. 22), 6 x 6 SPD: kg on the translation, kg.m2 on the rotation (row 4, column 4)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[4,5]" valueReference="24" description="Constant part of the desired inertia (eq. 22), 6 x 6 SPD: kg on the translation, kg.m2 on the rotation (row 4, column 5)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[4,6]" valueReference="25" description="Constant part of the desired inertia (eq. 22), 6 x 6 SPD: kg on the translation, kg.m2 on the rotation (row 4, column 6)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[5,1]" valueReference="26" description="Constant part of the desired inertia (eq. 22), 6 x 6 SPD: kg on the translation, kg.m2 on the rotation (row 5, column 1)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[5,2]" valueReference="27" description="Constant part of the desired inertia (eq. 22), 6 x 6 SPD: kg on the translation, kg.m2 on the rotation (row 5, column 2)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[5,3]" valueReference="28" description="Constant part of the desired inertia (eq. 22), 6 x 6 SPD: kg on the translation, kg.m2 on the rotation (row 5, column 3)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[5,4]" valueReference="29" description="Constant part of the desired inertia (eq. 22), 6 x 6 SPD: kg on the translation, kg.m2 on the rotation (row 5, column 4)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[5,5]" valueReference="30" description="Constant part of the desired inertia (eq. 22), 6 x 6 SPD: kg on the translation, kg.m2 on the rotation (row 5, column 5)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[5,6]" valueReference="31" description="Constant part of the desired inertia (eq. 22), 6 x 6 SPD: kg on the translation, kg.m2 on the rotation (row 5, column 6)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[6,1]" valueReference="32" description="Constant part of the desired inertia (eq. 22), 6 x 6 SPD: kg on the translation, kg.m2 on the rotation (row 6, column 1)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[6,2]" valueReference="33" description="Constant part of the desired inertia (eq. 22), 6 x 6 SPD: kg on the translation, kg.m2 on the rotation (row 6, column 2)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[6,3]" valueReference="34" description="Constant part of the desired inertia (eq. 22), 6 x 6 SPD: kg on the translation, kg.m2 on the rotation (row 6, column 3)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[6,4]" valueReference="35" description="Constant part of the desired inertia (eq. 22), 6 x 6 SPD: kg on the translation, kg.m2 on the rotation (row 6, column 4)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[6,5]" valueReference="36" description="Constant part of the desired inertia (eq. 22), 6 x 6 SPD: kg on the translation, kg.m2 on the rotation (row 6, column 5)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_c[6,6]" valueReference="37" description="Constant part of the desired inertia (eq. 22), 6 x 6 SPD: kg on the translation, kg.m2 on the rotation (row 6, column 6)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[1,1]" valueReference="38" description="Constant part of the desired damping, PSD: its dissipation fills the tank (row 1, column 1)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="20.784609690826528"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[1,2]" valueReference="39" description="Constant part of the desired damping, PSD: its dissipation fills the tank (row 1, column 2)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[1,3]" valueReference="40" description="Constant part of the desired damping, PSD: its dissipation fills the tank (row 1, column 3)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[1,4]" valueReference="41" description="Constant part of the desired damping, PSD: its dissipation fills the tank (row 1, column 4)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[1,5]" valueReference="42" description="Constant part of the desired damping, PSD: its dissipation fills the tank (row 1, column 5)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[1,6]" valueReference="43" description="Constant part of the desired damping, PSD: its dissipation fills the tank (row 1, column 6)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[2,1]" valueReference="44" description="Constant part of the desired damping, PSD: its dissipation fills the tank (row 2, column 1)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[2,2]" valueReference="45" description="Constant part of the desired damping, PSD: its dissipation fills the tank (row 2, column 2)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="20.784609690826528"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[2,3]" valueReference="46" description="Constant part of the desired damping, PSD: its dissipation fills the tank (row 2, column 3)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[2,4]" valueReference="47" description="Constant part of the desired damping, PSD: its dissipation fills the tank (row 2, column 4)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[2,5]" valueReference="48" description="Constant part of the desired damping, PSD: its dissipation fills the tank (row 2, column 5)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[2,6]" valueReference="49" description="Constant part of the desired damping, PSD: its dissipation fills the tank (row 2, column 6)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[3,1]" valueReference="50" description="Constant part of the desired damping, PSD: its dissipation fills the tank (row 3, column 1)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[3,2]" valueReference="51" description="Constant part of the desired damping, PSD: its dissipation fills the tank (row 3, column 2)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[3,3]" valueReference="52" description="Constant part of the desired damping, PSD: its dissipation fills the tank (row 3, column 3)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="20.784609690826528"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[3,4]" valueReference="53" description="Constant part of the desired damping, PSD: its dissipation fills the tank (row 3, column 4)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[3,5]" valueReference="54" description="Constant part of the desired damping, PSD: its dissipation fills the tank (row 3, column 5)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[3,6]" valueReference="55" description="Constant part of the desired damping, PSD: its dissipation fills the tank (row 3, column 6)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[4,1]" valueReference="56" description="Constant part of the desired damping, PSD: its dissipation fills the tank (row 4, column 1)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[4,2]" valueReference="57" description="Constant part of the desired damping, PSD: its dissipation fills the tank (row 4, column 2)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[4,3]" valueReference="58" description="Constant part of the desired damping, PSD: its dissipation fills the tank (row 4, column 3)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[4,4]" valueReference="59" description="Constant part of the desired damping, PSD: its dissipation fills the tank (row 4, column 4)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.7348469228349533"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[4,5]" valueReference="60" description="Constant part of the desired damping, PSD: its dissipation fills the tank (row 4, column 5)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[4,6]" valueReference="61" description="Constant part of the desired damping, PSD: its dissipation fills the tank (row 4, column 6)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[5,1]" valueReference="62" description="Constant part of the desired damping, PSD: its dissipation fills the tank (row 5, column 1)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[5,2]" valueReference="63" description="Constant part of the desired damping, PSD: its dissipation fills the tank (row 5, column 2)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[5,3]" valueReference="64" description="Constant part of the desired damping, PSD: its dissipation fills the tank (row 5, column 3)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[5,4]" valueReference="65" description="Constant part of the desired damping, PSD: its dissipation fills the tank (row 5, column 4)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[5,5]" valueReference="66" description="Constant part of the desired damping, PSD: its dissipation fills the tank (row 5, column 5)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.7348469228349533"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[5,6]" valueReference="67" description="Constant part of the desired damping, PSD: its dissipation fills the tank (row 5, column 6)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[6,1]" valueReference="68" description="Constant part of the desired damping, PSD: its dissipation fills the tank (row 6, column 1)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[6,2]" valueReference="69" description="Constant part of the desired damping, PSD: its dissipation fills the tank (row 6, column 2)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[6,3]" valueReference="70" description="Constant part of the desired damping, PSD: its dissipation fills the tank (row 6, column 3)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[6,4]" valueReference="71" description="Constant part of the desired damping, PSD: its dissipation fills the tank (row 6, column 4)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[6,5]" valueReference="72" description="Constant part of the desired damping, PSD: its dissipation fills the tank (row 6, column 5)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_c[6,6]" valueReference="73" description="Constant part of the desired damping, PSD: its dissipation fills the tank (row 6, column 6)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.7348469228349533"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[1,1]" valueReference="74" description="Constant part of the desired stiffness of the pose spring 1/2 xi^T K xi, xi = [p - p_d; 2 eps], PSD: N/m, N.m/rad (row 1, column 1)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="600.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[1,2]" valueReference="75" description="Constant part of the desired stiffness of the pose spring 1/2 xi^T K xi, xi = [p - p_d; 2 eps], PSD: N/m, N.m/rad (row 1, column 2)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[1,3]" valueReference="76" description="Constant part of the desired stiffness of the pose spring 1/2 xi^T K xi, xi = [p - p_d; 2 eps], PSD: N/m, N.m/rad (row 1, column 3)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[1,4]" valueReference="77" description="Constant part of the desired stiffness of the pose spring 1/2 xi^T K xi, xi = [p - p_d; 2 eps], PSD: N/m, N.m/rad (row 1, column 4)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[1,5]" valueReference="78" description="Constant part of the desired stiffness of the pose spring 1/2 xi^T K xi, xi = [p - p_d; 2 eps], PSD: N/m, N.m/rad (row 1, column 5)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[1,6]" valueReference="79" description="Constant part of the desired stiffness of the pose spring 1/2 xi^T K xi, xi = [p - p_d; 2 eps], PSD: N/m, N.m/rad (row 1, column 6)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[2,1]" valueReference="80" description="Constant part of the desired stiffness of the pose spring 1/2 xi^T K xi, xi = [p - p_d; 2 eps], PSD: N/m, N.m/rad (row 2, column 1)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[2,2]" valueReference="81" description="Constant part of the desired stiffness of the pose spring 1/2 xi^T K xi, xi = [p - p_d; 2 eps], PSD: N/m, N.m/rad (row 2, column 2)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="600.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[2,3]" valueReference="82" description="Constant part of the desired stiffness of the pose spring 1/2 xi^T K xi, xi = [p - p_d; 2 eps], PSD: N/m, N.m/rad (row 2, column 3)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[2,4]" valueReference="83" description="Constant part of the desired stiffness of the pose spring 1/2 xi^T K xi, xi = [p - p_d; 2 eps], PSD: N/m, N.m/rad (row 2, column 4)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[2,5]" valueReference="84" description="Constant part of the desired stiffness of the pose spring 1/2 xi^T K xi, xi = [p - p_d; 2 eps], PSD: N/m, N.m/rad (row 2, column 5)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[2,6]" valueReference="85" description="Constant part of the desired stiffness of the pose spring 1/2 xi^T K xi, xi = [p - p_d; 2 eps], PSD: N/m, N.m/rad (row 2, column 6)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[3,1]" valueReference="86" description="Constant part of the desired stiffness of the pose spring 1/2 xi^T K xi, xi = [p - p_d; 2 eps], PSD: N/m, N.m/rad (row 3, column 1)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[3,2]" valueReference="87" description="Constant part of the desired stiffness of the pose spring 1/2 xi^T K xi, xi = [p - p_d; 2 eps], PSD: N/m, N.m/rad (row 3, column 2)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[3,3]" valueReference="88" description="Constant part of the desired stiffness of the pose spring 1/2 xi^T K xi, xi = [p - p_d; 2 eps], PSD: N/m, N.m/rad (row 3, column 3)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="600.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[3,4]" valueReference="89" description="Constant part of the desired stiffness of the pose spring 1/2 xi^T K xi, xi = [p - p_d; 2 eps], PSD: N/m, N.m/rad (row 3, column 4)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[3,5]" valueReference="90" description="Constant part of the desired stiffness of the pose spring 1/2 xi^T K xi, xi = [p - p_d; 2 eps], PSD: N/m, N.m/rad (row 3, column 5)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[3,6]" valueReference="91" description="Constant part of the desired stiffness of the pose spring 1/2 xi^T K xi, xi = [p - p_d; 2 eps], PSD: N/m, N.m/rad (row 3, column 6)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[4,1]" valueReference="92" description="Constant part of the desired stiffness of the pose spring 1/2 xi^T K xi, xi = [p - p_d; 2 eps], PSD: N/m, N.m/rad (row 4, column 1)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[4,2]" valueReference="93" description="Constant part of the desired stiffness of the pose spring 1/2 xi^T K xi, xi = [p - p_d; 2 eps], PSD: N/m, N.m/rad (row 4, column 2)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[4,3]" valueReference="94" description="Constant part of the desired stiffness of the pose spring 1/2 xi^T K xi, xi = [p - p_d; 2 eps], PSD: N/m, N.m/rad (row 4, column 3)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[4,4]" valueReference="95" description="Constant part of the desired stiffness of the pose spring 1/2 xi^T K xi, xi = [p - p_d; 2 eps], PSD: N/m, N.m/rad (row 4, column 4)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="30.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[4,5]" valueReference="96" description="Constant part of the desired stiffness of the pose spring 1/2 xi^T K xi, xi = [p - p_d; 2 eps], PSD: N/m, N.m/rad (row 4, column 5)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[4,6]" valueReference="97" description="Constant part of the desired stiffness of the pose spring 1/2 xi^T K xi, xi = [p - p_d; 2 eps], PSD: N/m, N.m/rad (row 4, column 6)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[5,1]" valueReference="98" description="Constant part of the desired stiffness of the pose spring 1/2 xi^T K xi, xi = [p - p_d; 2 eps], PSD: N/m, N.m/rad (row 5, column 1)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[5,2]" valueReference="99" description="Constant part of the desired stiffness of the pose spring 1/2 xi^T K xi, xi = [p - p_d; 2 eps], PSD: N/m, N.m/rad (row 5, column 2)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[5,3]" valueReference="100" description="Constant part of the desired stiffness of the pose spring 1/2 xi^T K xi, xi = [p - p_d; 2 eps], PSD: N/m, N.m/rad (row 5, column 3)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[5,4]" valueReference="101" description="Constant part of the desired stiffness of the pose spring 1/2 xi^T K xi, xi = [p - p_d; 2 eps], PSD: N/m, N.m/rad (row 5, column 4)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[5,5]" valueReference="102" description="Constant part of the desired stiffness of the pose spring 1/2 xi^T K xi, xi = [p - p_d; 2 eps], PSD: N/m, N.m/rad (row 5, column 5)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="30.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[5,6]" valueReference="103" description="Constant part of the desired stiffness of the pose spring 1/2 xi^T K xi, xi = [p - p_d; 2 eps], PSD: N/m, N.m/rad (row 5, column 6)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[6,1]" valueReference="104" description="Constant part of the desired stiffness of the pose spring 1/2 xi^T K xi, xi = [p - p_d; 2 eps], PSD: N/m, N.m/rad (row 6, column 1)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[6,2]" valueReference="105" description="Constant part of the desired stiffness of the pose spring 1/2 xi^T K xi, xi = [p - p_d; 2 eps], PSD: N/m, N.m/rad (row 6, column 2)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[6,3]" valueReference="106" description="Constant part of the desired stiffness of the pose spring 1/2 xi^T K xi, xi = [p - p_d; 2 eps], PSD: N/m, N.m/rad (row 6, column 3)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[6,4]" valueReference="107" description="Constant part of the desired stiffness of the pose spring 1/2 xi^T K xi, xi = [p - p_d; 2 eps], PSD: N/m, N.m/rad (row 6, column 4)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[6,5]" valueReference="108" description="Constant part of the desired stiffness of the pose spring 1/2 xi^T K xi, xi = [p - p_d; 2 eps], PSD: N/m, N.m/rad (row 6, column 5)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_c[6,6]" valueReference="109" description="Constant part of the desired stiffness of the pose spring 1/2 xi^T K xi, xi = [p - p_d; 2 eps], PSD: N/m, N.m/rad (row 6, column 6)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="30.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_max" valueReference="110" description="Tank capacity" causality="parameter" variability="fixed" initial="exact">
      <Real unit="J" min="0.0" max="1000000000000000.0" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_min" valueReference="111" description="Tank reserve: the valve plans each step to keep T &gt;= T_min" causality="parameter" variability="fixed" initial="exact">
      <Real unit="J" min="0.0" max="1000000000000000.0" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="T_0" valueReference="112" description="Initial tank energy, in [0, T_max]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="J" min="0.0" max="1000000000000000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_ns" valueReference="113" description="Posture stiffness toward q_ns, in the null space of the flange's pose" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="0.0" max="1000000000000000.0" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_ns" valueReference="114" description="Joint damping in the null space of the flange's pose" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0.0" max="1000000000000000.0" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="inertia_floor" valueReference="115" description="Smallest realised eigenvalue of Lambda_d, as a fraction of Lambda_c's smallest" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" max="1.0" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="tau_max[1]" valueReference="116" description="Joint torque bound (the URDF's effort limit) (axis 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0.0" max="1000000000000000.0" start="87.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_max[2]" valueReference="117" description="Joint torque bound (the URDF's effort limit) (axis 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0.0" max="1000000000000000.0" start="87.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_max[3]" valueReference="118" description="Joint torque bound (the URDF's effort limit) (axis 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0.0" max="1000000000000000.0" start="87.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_max[4]" valueReference="119" description="Joint torque bound (the URDF's effort limit) (axis 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0.0" max="1000000000000000.0" start="87.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_max[5]" valueReference="120" description="Joint torque bound (the URDF's effort limit) (axis 5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0.0" max="1000000000000000.0" start="12.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_max[6]" valueReference="121" description="Joint torque bound (the URDF's effort limit) (axis 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0.0" max="1000000000000000.0" start="12.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_max[7]" valueReference="122" description="Joint torque bound (the URDF's effort limit) (axis 7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0.0" max="1000000000000000.0" start="12.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_rate" valueReference="123" description="Largest rate of change of each joint torque (libfranka's kMaxTorqueRate)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/s" min="0.0" max="1000000000000000.0" start="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q_min[1]" valueReference="124" description="Lower joint limit (axis 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="-2.8973"/>
    </ScalarVariable>
    <ScalarVariable name="q_min[2]" valueReference="125" description="Lower joint limit (axis 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="-1.7628"/>
    </ScalarVariable>
    <ScalarVariable name="q_min[3]" valueReference="126" description="Lower joint limit (axis 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="-2.8973"/>
    </ScalarVariable>
    <ScalarVariable name="q_min[4]" valueReference="127" description="Lower joint limit (axis 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="-3.0718"/>
    </ScalarVariable>
    <ScalarVariable name="q_min[5]" valueReference="128" description="Lower joint limit (axis 5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="-2.8973"/>
    </ScalarVariable>
    <ScalarVariable name="q_min[6]" valueReference="129" description="Lower joint limit (axis 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="-0.0175"/>
    </ScalarVariable>
    <ScalarVariable name="q_min[7]" valueReference="130" description="Lower joint limit (axis 7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="-2.8973"/>
    </ScalarVariable>
    <ScalarVariable name="q_max[1]" valueReference="131" description="Upper joint limit (axis 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="2.8973"/>
    </ScalarVariable>
    <ScalarVariable name="q_max[2]" valueReference="132" description="Upper joint limit (axis 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="1.7628"/>
    </ScalarVariable>
    <ScalarVariable name="q_max[3]" valueReference="133" description="Upper joint limit (axis 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="2.8973"/>
    </ScalarVariable>
    <ScalarVariable name="q_max[4]" valueReference="134" description="Upper joint limit (axis 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="-0.0698"/>
    </ScalarVariable>
    <ScalarVariable name="q_max[5]" valueReference="135" description="Upper joint limit (axis 5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="2.8973"/>
    </ScalarVariable>
    <ScalarVariable name="q_max[6]" valueReference="136" description="Upper joint limit (axis 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="3.7525"/>
    </ScalarVariable>
    <ScalarVariable name="q_max[7]" valueReference="137" description="Upper joint limit (axis 7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="2.8973"/>
    </ScalarVariable>
    <ScalarVariable name="limit_margin" valueReference="138" description="A joint-limit spring pushes a joint back within this of its limit" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0.0" max="1000000000000000.0" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="limit_stiffness" valueReference="139" description="Stiffness of the joint-limit spring (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="0.0" max="1000000000000000.0" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="step_size_hint" valueReference="140" description="Communication step the first step is planned for; later steps plan for the previous step's size" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" max="1000000000000000.0" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q[1]" valueReference="141" description="Joint angle (axis 1)" causality="input" variability="continuous">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[2]" valueReference="142" description="Joint angle (axis 2)" causality="input" variability="continuous">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[3]" valueReference="143" description="Joint angle (axis 3)" causality="input" variability="continuous">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[4]" valueReference="144" description="Joint angle (axis 4)" causality="input" variability="continuous">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[5]" valueReference="145" description="Joint angle (axis 5)" causality="input" variability="continuous">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[6]" valueReference="146" description="Joint angle (axis 6)" causality="input" variability="continuous">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[7]" valueReference="147" description="Joint angle (axis 7)" causality="input" variability="continuous">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dq[1]" valueReference="148" description="Joint velocity (axis 1)" causality="input" variability="continuous">
      <Real unit="rad/s" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dq[2]" valueReference="149" description="Joint velocity (axis 2)" causality="input" variability="continuous">
      <Real unit="rad/s" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dq[3]" valueReference="150" description="Joint velocity (axis 3)" causality="input" variability="continuous">
      <Real unit="rad/s" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dq[4]" valueReference="151" description="Joint velocity (axis 4)" causality="input" variability="continuous">
      <Real unit="rad/s" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dq[5]" valueReference="152" description="Joint velocity (axis 5)" causality="input" variability="continuous">
      <Real unit="rad/s" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dq[6]" valueReference="153" description="Joint velocity (axis 6)" causality="input" variability="continuous">
      <Real unit="rad/s" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dq[7]" valueReference="154" description="Joint velocity (axis 7)" causality="input" variability="continuous">
      <Real unit="rad/s" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p[1]" valueReference="155" description="Flange position, base frame (axis 1)" causality="input" variability="continuous">
      <Real unit="m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p[2]" valueReference="156" description="Flange position, base frame (axis 2)" causality="input" variability="continuous">
      <Real unit="m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p[3]" valueReference="157" description="Flange position, base frame (axis 3)" causality="input" variability="continuous">
      <Real unit="m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="R[1,1]" valueReference="158" description="Flange orientation, a rotation matrix (base frame) (row 1, column 1)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="R[1,2]" valueReference="159" description="Flange orientation, a rotation matrix (base frame) (row 1, column 2)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="R[1,3]" valueReference="160" description="Flange orientation, a rotation matrix (base frame) (row 1, column 3)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="R[2,1]" valueReference="161" description="Flange orientation, a rotation matrix (base frame) (row 2, column 1)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="R[2,2]" valueReference="162" description="Flange orientation, a rotation matrix (base frame) (row 2, column 2)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="R[2,3]" valueReference="163" description="Flange orientation, a rotation matrix (base frame) (row 2, column 3)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="R[3,1]" valueReference="164" description="Flange orientation, a rotation matrix (base frame) (row 3, column 1)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="R[3,2]" valueReference="165" description="Flange orientation, a rotation matrix (base frame) (row 3, column 2)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="R[3,3]" valueReference="166" description="Flange orientation, a rotation matrix (base frame) (row 3, column 3)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="J[1,1]" valueReference="167" description="The flange's Jacobian in the base frame's axes: rows 1-3 linear, 4-6 angular velocity (row 1, column 1)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="J[1,2]" valueReference="168" description="The flange's Jacobian in the base frame's axes: rows 1-3 linear, 4-6 angular velocity (row 1, column 2)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="J[1,3]" valueReference="169" description="The flange's Jacobian in the base frame's axes: rows 1-3 linear, 4-6 angular velocity (row 1, column 3)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="J[1,4]" valueReference="170" description="The flange's Jacobian in the base frame's axes: rows 1-3 linear, 4-6 angular velocity (row 1, column 4)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="J[1,5]" valueReference="171" description="The flange's Jacobian in the base frame's axes: rows 1-3 linear, 4-6 angular velocity (row 1, column 5)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="J[1,6]" valueReference="172" description="The flange's Jacobian in the base frame's axes: rows 1-3 linear, 4-6 angular velocity (row 1, column 6)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="J[1,7]" valueReference="173" description="The flange's Jacobian in the base frame's axes: rows 1-3 linear, 4-6 angular velocity (row 1, column 7)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="J[2,1]" valueReference="174" description="The flange's Jacobian in the base frame's axes: rows 1-3 linear, 4-6 angular velocity (row 2, column 1)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="J[2,2]" valueReference="175" description="The flange's Jacobian in the base frame's axes: rows 1-3 linear, 4-6 angular velocity (row 2, column 2)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="J[2,3]" valueReference="176" description="The flange's Jacobian in the base frame's axes: rows 1-3 linear, 4-6 angular velocity (row 2, column 3)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="J[2,4]" valueReference="177" description="The flange's Jacobian in the base frame's axes: rows 1-3 linear, 4-6 angular velocity (row 2, column 4)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="J[2,5]" valueReference="178" description="The flange's Jacobian in the base frame's axes: rows 1-3 linear, 4-6 angular velocity (row 2, column 5)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="J[2,6]" valueReference="179" description="The flange's Jacobian in the base frame's axes: rows 1-3 linear, 4-6 angular velocity (row 2, column 6)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="J[2,7]" valueReference="180" description="The flange's Jacobian in the base frame's axes: rows 1-3 linear, 4-6 angular velocity (row 2, column 7)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="J[3,1]" valueReference="181" description="The flange's Jacobian in the base frame's axes: rows 1-3 linear, 4-6 angular velocity (row 3, column 1)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="J[3,2]" valueReference="182" description="The flange's Jacobian in the base frame's axes: rows 1-3 linear, 4-6 angular velocity (row 3, column 2)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="J[3,3]" valueReference="183" description="The flange's Jacobian in the base frame's axes: rows 1-3 linear, 4-6 angular velocity (row 3, column 3)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="J[3,4]" valueReference="184" description="The flange's Jacobian in the base frame's axes: rows 1-3 linear, 4-6 angular velocity (row 3, column 4)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="J[3,5]" valueReference="185" description="The flange's Jacobian in the base frame's axes: rows 1-3 linear, 4-6 angular velocity (row 3, column 5)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="J[3,6]" valueReference="186" description="The flange's Jacobian in the base frame's axes: rows 1-3 linear, 4-6 angular velocity (row 3, column 6)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="J[3,7]" valueReference="187" description="The flange's Jacobian in the base frame's axes: rows 1-3 linear, 4-6 angular velocity (row 3, column 7)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="J[4,1]" valueReference="188" description="The flange's Jacobian in the base frame's axes: rows 1-3 linear, 4-6 angular velocity (row 4, column 1)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="J[4,2]" valueReference="189" description="The flange's Jacobian in the base frame's axes: rows 1-3 linear, 4-6 angular velocity (row 4, column 2)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="J[4,3]" valueReference="190" description="The flange's Jacobian in the base frame's axes: rows 1-3 linear, 4-6 angular velocity (row 4, column 3)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="J[4,4]" valueReference="191" description="The flange's Jacobian in the base frame's axes: rows 1-3 linear, 4-6 angular velocity (row 4, column 4)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="J[4,5]" valueReference="192" description="The flange's Jacobian in the base frame's axes: rows 1-3 linear, 4-6 angular velocity (row 4, column 5)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="J[4,6]" valueReference="193" description="The flange's Jacobian in the base frame's axes: rows 1-3 linear, 4-6 angular velocity (row 4, column 6)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="J[4,7]" valueReference="194" description="The flange's Jacobian in the base frame's axes: rows 1-3 linear, 4-6 angular velocity (row 4, column 7)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="J[5,1]" valueReference="195" description="The flange's Jacobian in the base frame's axes: rows 1-3 linear, 4-6 angular velocity (row 5, column 1)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="J[5,2]" valueReference="196" description="The flange's Jacobian in the base frame's axes: rows 1-3 linear, 4-6 angular velocity (row 5, column 2)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="J[5,3]" valueReference="197" description="The flange's Jacobian in the base frame's axes: rows 1-3 linear, 4-6 angular velocity (row 5, column 3)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="J[5,4]" valueReference="198" description="The flange's Jacobian in the base frame's axes: rows 1-3 linear, 4-6 angular velocity (row 5, column 4)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="J[5,5]" valueReference="199" description="The flange's Jacobian in the base frame's axes: rows 1-3 linear, 4-6 angular velocity (row 5, column 5)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="J[5,6]" valueReference="200" description="The flange's Jacobian in the base frame's axes: rows 1-3 linear, 4-6 angular velocity (row 5, column 6)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="J[5,7]" valueReference="201" description="The flange's Jacobian in the base frame's axes: rows 1-3 linear, 4-6 angular velocity (row 5, column 7)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="J[6,1]" valueReference="202" description="The flange's Jacobian in the base frame's axes: rows 1-3 linear, 4-6 angular velocity (row 6, column 1)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="J[6,2]" valueReference="203" description="The flange's Jacobian in the base frame's axes: rows 1-3 linear, 4-6 angular velocity (row 6, column 2)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="J[6,3]" valueReference="204" description="The flange's Jacobian in the base frame's axes: rows 1-3 linear, 4-6 angular velocity (row 6, column 3)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="J[6,4]" valueReference="205" description="The flange's Jacobian in the base frame's axes: rows 1-3 linear, 4-6 angular velocity (row 6, column 4)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="J[6,5]" valueReference="206" description="The flange's Jacobian in the base frame's axes: rows 1-3 linear, 4-6 angular velocity (row 6, column 5)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="J[6,6]" valueReference="207" description="The flange's Jacobian in the base frame's axes: rows 1-3 linear, 4-6 angular velocity (row 6, column 6)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="J[6,7]" valueReference="208" description="The flange's Jacobian in the base frame's axes: rows 1-3 linear, 4-6 angular velocity (row 6, column 7)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M[1,1]" valueReference="209" description="Joint-space inertia M(q), SPD (all zeros: no arm yet, tau holds g) (row 1, column 1)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M[1,2]" valueReference="210" description="Joint-space inertia M(q), SPD (all zeros: no arm yet, tau holds g) (row 1, column 2)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M[1,3]" valueReference="211" description="Joint-space inertia M(q), SPD (all zeros: no arm yet, tau holds g) (row 1, column 3)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M[1,4]" valueReference="212" description="Joint-space inertia M(q), SPD (all zeros: no arm yet, tau holds g) (row 1, column 4)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M[1,5]" valueReference="213" description="Joint-space inertia M(q), SPD (all zeros: no arm yet, tau holds g) (row 1, column 5)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M[1,6]" valueReference="214" description="Joint-space inertia M(q), SPD (all zeros: no arm yet, tau holds g) (row 1, column 6)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M[1,7]" valueReference="215" description="Joint-space inertia M(q), SPD (all zeros: no arm yet, tau holds g) (row 1, column 7)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M[2,1]" valueReference="216" description="Joint-space inertia M(q), SPD (all zeros: no arm yet, tau holds g) (row 2, column 1)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M[2,2]" valueReference="217" description="Joint-space inertia M(q), SPD (all zeros: no arm yet, tau holds g) (row 2, column 2)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M[2,3]" valueReference="218" description="Joint-space inertia M(q), SPD (all zeros: no arm yet, tau holds g) (row 2, column 3)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M[2,4]" valueReference="219" description="Joint-space inertia M(q), SPD (all zeros: no arm yet, tau holds g) (row 2, column 4)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M[2,5]" valueReference="220" description="Joint-space inertia M(q), SPD (all zeros: no arm yet, tau holds g) (row 2, column 5)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M[2,6]" valueReference="221" description="Joint-space inertia M(q), SPD (all zeros: no arm yet, tau holds g) (row 2, column 6)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M[2,7]" valueReference="222" description="Joint-space inertia M(q), SPD (all zeros: no arm yet, tau holds g) (row 2, column 7)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M[3,1]" valueReference="223" description="Joint-space inertia M(q), SPD (all zeros: no arm yet, tau holds g) (row 3, column 1)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M[3,2]" valueReference="224" description="Joint-space inertia M(q), SPD (all zeros: no arm yet, tau holds g) (row 3, column 2)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M[3,3]" valueReference="225" description="Joint-space inertia M(q), SPD (all zeros: no arm yet, tau holds g) (row 3, column 3)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M[3,4]" valueReference="226" description="Joint-space inertia M(q), SPD (all zeros: no arm yet, tau holds g) (row 3, column 4)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M[3,5]" valueReference="227" description="Joint-space inertia M(q), SPD (all zeros: no arm yet, tau holds g) (row 3, column 5)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M[3,6]" valueReference="228" description="Joint-space inertia M(q), SPD (all zeros: no arm yet, tau holds g) (row 3, column 6)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M[3,7]" valueReference="229" description="Joint-space inertia M(q), SPD (all zeros: no arm yet, tau holds g) (row 3, column 7)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M[4,1]" valueReference="230" description="Joint-space inertia M(q), SPD (all zeros: no arm yet, tau holds g) (row 4, column 1)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M[4,2]" valueReference="231" description="Joint-space inertia M(q), SPD (all zeros: no arm yet, tau holds g) (row 4, column 2)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M[4,3]" valueReference="232" description="Joint-space inertia M(q), SPD (all zeros: no arm yet, tau holds g) (row 4, column 3)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M[4,4]" valueReference="233" description="Joint-space inertia M(q), SPD (all zeros: no arm yet, tau holds g) (row 4, column 4)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M[4,5]" valueReference="234" description="Joint-space inertia M(q), SPD (all zeros: no arm yet, tau holds g) (row 4, column 5)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M[4,6]" valueReference="235" description="Joint-space inertia M(q), SPD (all zeros: no arm yet, tau holds g) (row 4, column 6)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M[4,7]" valueReference="236" description="Joint-space inertia M(q), SPD (all zeros: no arm yet, tau holds g) (row 4, column 7)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M[5,1]" valueReference="237" description="Joint-space inertia M(q), SPD (all zeros: no arm yet, tau holds g) (row 5, column 1)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M[5,2]" valueReference="238" description="Joint-space inertia M(q), SPD (all zeros: no arm yet, tau holds g) (row 5, column 2)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M[5,3]" valueReference="239" description="Joint-space inertia M(q), SPD (all zeros: no arm yet, tau holds g) (row 5, column 3)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M[5,4]" valueReference="240" description="Joint-space inertia M(q), SPD (all zeros: no arm yet, tau holds g) (row 5, column 4)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M[5,5]" valueReference="241" description="Joint-space inertia M(q), SPD (all zeros: no arm yet, tau holds g) (row 5, column 5)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M[5,6]" valueReference="242" description="Joint-space inertia M(q), SPD (all zeros: no arm yet, tau holds g) (row 5, column 6)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M[5,7]" valueReference="243" description="Joint-space inertia M(q), SPD (all zeros: no arm yet, tau holds g) (row 5, column 7)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M[6,1]" valueReference="244" description="Joint-space inertia M(q), SPD (all zeros: no arm yet, tau holds g) (row 6, column 1)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M[6,2]" valueReference="245" description="Joint-space inertia M(q), SPD (all zeros: no arm yet, tau holds g) (row 6, column 2)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M[6,3]" valueReference="246" description="Joint-space inertia M(q), SPD (all zeros: no arm yet, tau holds g) (row 6, column 3)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M[6,4]" valueReference="247" description="Joint-space inertia M(q), SPD (all zeros: no arm yet, tau holds g) (row 6, column 4)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M[6,5]" valueReference="248" description="Joint-space inertia M(q), SPD (all zeros: no arm yet, tau holds g) (row 6, column 5)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M[6,6]" valueReference="249" description="Joint-space inertia M(q), SPD (all zeros: no arm yet, tau holds g) (row 6, column 6)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M[6,7]" valueReference="250" description="Joint-space inertia M(q), SPD (all zeros: no arm yet, tau holds g) (row 6, column 7)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M[7,1]" valueReference="251" description="Joint-space inertia M(q), SPD (all zeros: no arm yet, tau holds g) (row 7, column 1)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M[7,2]" valueReference="252" description="Joint-space inertia M(q), SPD (all zeros: no arm yet, tau holds g) (row 7, column 2)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M[7,3]" valueReference="253" description="Joint-space inertia M(q), SPD (all zeros: no arm yet, tau holds g) (row 7, column 3)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M[7,4]" valueReference="254" description="Joint-space inertia M(q), SPD (all zeros: no arm yet, tau holds g) (row 7, column 4)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M[7,5]" valueReference="255" description="Joint-space inertia M(q), SPD (all zeros: no arm yet, tau holds g) (row 7, column 5)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M[7,6]" valueReference="256" description="Joint-space inertia M(q), SPD (all zeros: no arm yet, tau holds g) (row 7, column 6)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M[7,7]" valueReference="257" description="Joint-space inertia M(q), SPD (all zeros: no arm yet, tau holds g) (row 7, column 7)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="C[1,1]" valueReference="258" description="Coriolis matrix C(q, dq) (row 1, column 1)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="C[1,2]" valueReference="259" description="Coriolis matrix C(q, dq) (row 1, column 2)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="C[1,3]" valueReference="260" description="Coriolis matrix C(q, dq) (row 1, column 3)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="C[1,4]" valueReference="261" description="Coriolis matrix C(q, dq) (row 1, column 4)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="C[1,5]" valueReference="262" description="Coriolis matrix C(q, dq) (row 1, column 5)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="C[1,6]" valueReference="263" description="Coriolis matrix C(q, dq) (row 1, column 6)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="C[1,7]" valueReference="264" description="Coriolis matrix C(q, dq) (row 1, column 7)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="C[2,1]" valueReference="265" description="Coriolis matrix C(q, dq) (row 2, column 1)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="C[2,2]" valueReference="266" description="Coriolis matrix C(q, dq) (row 2, column 2)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="C[2,3]" valueReference="267" description="Coriolis matrix C(q, dq) (row 2, column 3)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="C[2,4]" valueReference="268" description="Coriolis matrix C(q, dq) (row 2, column 4)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="C[2,5]" valueReference="269" description="Coriolis matrix C(q, dq) (row 2, column 5)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="C[2,6]" valueReference="270" description="Coriolis matrix C(q, dq) (row 2, column 6)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="C[2,7]" valueReference="271" description="Coriolis matrix C(q, dq) (row 2, column 7)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="C[3,1]" valueReference="272" description="Coriolis matrix C(q, dq) (row 3, column 1)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="C[3,2]" valueReference="273" description="Coriolis matrix C(q, dq) (row 3, column 2)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="C[3,3]" valueReference="274" description="Coriolis matrix C(q, dq) (row 3, column 3)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="C[3,4]" valueReference="275" description="Coriolis matrix C(q, dq) (row 3, column 4)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="C[3,5]" valueReference="276" description="Coriolis matrix C(q, dq) (row 3, column 5)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="C[3,6]" valueReference="277" description="Coriolis matrix C(q, dq) (row 3, column 6)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="C[3,7]" valueReference="278" description="Coriolis matrix C(q, dq) (row 3, column 7)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="C[4,1]" valueReference="279" description="Coriolis matrix C(q, dq) (row 4, column 1)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="C[4,2]" valueReference="280" description="Coriolis matrix C(q, dq) (row 4, column 2)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="C[4,3]" valueReference="281" description="Coriolis matrix C(q, dq) (row 4, column 3)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="C[4,4]" valueReference="282" description="Coriolis matrix C(q, dq) (row 4, column 4)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="C[4,5]" valueReference="283" description="Coriolis matrix C(q, dq) (row 4, column 5)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="C[4,6]" valueReference="284" description="Coriolis matrix C(q, dq) (row 4, column 6)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="C[4,7]" valueReference="285" description="Coriolis matrix C(q, dq) (row 4, column 7)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="C[5,1]" valueReference="286" description="Coriolis matrix C(q, dq) (row 5, column 1)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="C[5,2]" valueReference="287" description="Coriolis matrix C(q, dq) (row 5, column 2)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="C[5,3]" valueReference="288" description="Coriolis matrix C(q, dq) (row 5, column 3)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="C[5,4]" valueReference="289" description="Coriolis matrix C(q, dq) (row 5, column 4)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="C[5,5]" valueReference="290" description="Coriolis matrix C(q, dq) (row 5, column 5)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="C[5,6]" valueReference="291" description="Coriolis matrix C(q, dq) (row 5, column 6)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="C[5,7]" valueReference="292" description="Coriolis matrix C(q, dq) (row 5, column 7)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="C[6,1]" valueReference="293" description="Coriolis matrix C(q, dq) (row 6, column 1)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="C[6,2]" valueReference="294" description="Coriolis matrix C(q, dq) (row 6, column 2)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="C[6,3]" valueReference="295" description="Coriolis matrix C(q, dq) (row 6, column 3)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="C[6,4]" valueReference="296" description="Coriolis matrix C(q, dq) (row 6, column 4)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="C[6,5]" valueReference="297" description="Coriolis matrix C(q, dq) (row 6, column 5)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="C[6,6]" valueReference="298" description="Coriolis matrix C(q, dq) (row 6, column 6)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="C[6,7]" valueReference="299" description="Coriolis matrix C(q, dq) (row 6, column 7)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="C[7,1]" valueReference="300" description="Coriolis matrix C(q, dq) (row 7, column 1)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="C[7,2]" valueReference="301" description="Coriolis matrix C(q, dq) (row 7, column 2)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="C[7,3]" valueReference="302" description="Coriolis matrix C(q, dq) (row 7, column 3)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="C[7,4]" valueReference="303" description="Coriolis matrix C(q, dq) (row 7, column 4)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="C[7,5]" valueReference="304" description="Coriolis matrix C(q, dq) (row 7, column 5)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="C[7,6]" valueReference="305" description="Coriolis matrix C(q, dq) (row 7, column 6)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="C[7,7]" valueReference="306" description="Coriolis matrix C(q, dq) (row 7, column 7)" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="g[1]" valueReference="307" description="Gravity torque g(q) (axis 1)" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="g[2]" valueReference="308" description="Gravity torque g(q) (axis 2)" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="g[3]" valueReference="309" description="Gravity torque g(q) (axis 3)" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="g[4]" valueReference="310" description="Gravity torque g(q) (axis 4)" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="g[5]" valueReference="311" description="Gravity torque g(q) (axis 5)" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="g[6]" valueReference="312" description="Gravity torque g(q) (axis 6)" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="g[7]" valueReference="313" description="Gravity torque g(q) (axis 7)" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_ext[1]" valueReference="314" description="Sensed external wrench on the flange, base frame: force (N), then torque (N.m) (axis 1)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_ext[2]" valueReference="315" description="Sensed external wrench on the flange, base frame: force (N), then torque (N.m) (axis 2)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_ext[3]" valueReference="316" description="Sensed external wrench on the flange, base frame: force (N), then torque (N.m) (axis 3)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_ext[4]" valueReference="317" description="Sensed external wrench on the flange, base frame: force (N), then torque (N.m) (axis 4)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_ext[5]" valueReference="318" description="Sensed external wrench on the flange, base frame: force (N), then torque (N.m) (axis 5)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_ext[6]" valueReference="319" description="Sensed external wrench on the flange, base frame: force (N), then torque (N.m) (axis 6)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_d[1]" valueReference="320" description="Goal position, base frame (axis 1)" causality="input" variability="continuous">
      <Real unit="m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_d[2]" valueReference="321" description="Goal position, base frame (axis 2)" causality="input" variability="continuous">
      <Real unit="m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_d[3]" valueReference="322" description="Goal position, base frame (axis 3)" causality="input" variability="continuous">
      <Real unit="m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="R_d[1,1]" valueReference="323" description="Goal orientation, a rotation matrix (row 1, column 1)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="R_d[1,2]" valueReference="324" description="Goal orientation, a rotation matrix (row 1, column 2)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="R_d[1,3]" valueReference="325" description="Goal orientation, a rotation matrix (row 1, column 3)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="R_d[2,1]" valueReference="326" description="Goal orientation, a rotation matrix (row 2, column 1)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="R_d[2,2]" valueReference="327" description="Goal orientation, a rotation matrix (row 2, column 2)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="R_d[2,3]" valueReference="328" description="Goal orientation, a rotation matrix (row 2, column 3)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="R_d[3,1]" valueReference="329" description="Goal orientation, a rotation matrix (row 3, column 1)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="R_d[3,2]" valueReference="330" description="Goal orientation, a rotation matrix (row 3, column 2)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="R_d[3,3]" valueReference="331" description="Goal orientation, a rotation matrix (row 3, column 3)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="v_d[1]" valueReference="332" description="Goal twist: velocity (m/s), angular velocity (rad/s), base frame (axis 1)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="v_d[2]" valueReference="333" description="Goal twist: velocity (m/s), angular velocity (rad/s), base frame (axis 2)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="v_d[3]" valueReference="334" description="Goal twist: velocity (m/s), angular velocity (rad/s), base frame (axis 3)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="v_d[4]" valueReference="335" description="Goal twist: velocity (m/s), angular velocity (rad/s), base frame (axis 4)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="v_d[5]" valueReference="336" description="Goal twist: velocity (m/s), angular velocity (rad/s), base frame (axis 5)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="v_d[6]" valueReference="337" description="Goal twist: velocity (m/s), angular velocity (rad/s), base frame (axis 6)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="a_d[1]" valueReference="338" description="Goal twist rate (m/s2, rad/s2) (axis 1)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="a_d[2]" valueReference="339" description="Goal twist rate (m/s2, rad/s2) (axis 2)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="a_d[3]" valueReference="340" description="Goal twist rate (m/s2, rad/s2) (axis 3)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="a_d[4]" valueReference="341" description="Goal twist rate (m/s2, rad/s2) (axis 4)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="a_d[5]" valueReference="342" description="Goal twist rate (m/s2, rad/s2) (axis 5)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="a_d[6]" valueReference="343" description="Goal twist rate (m/s2, rad/s2) (axis 6)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[1,1]" valueReference="344" description="Time-varying part of the desired inertia: Lambda_d(t) = Lambda_c + Lambda_v(t) (row 1, column 1)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[1,2]" valueReference="345" description="Time-varying part of the desired inertia: Lambda_d(t) = Lambda_c + Lambda_v(t) (row 1, column 2)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[1,3]" valueReference="346" description="Time-varying part of the desired inertia: Lambda_d(t) = Lambda_c + Lambda_v(t) (row 1, column 3)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[1,4]" valueReference="347" description="Time-varying part of the desired inertia: Lambda_d(t) = Lambda_c + Lambda_v(t) (row 1, column 4)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[1,5]" valueReference="348" description="Time-varying part of the desired inertia: Lambda_d(t) = Lambda_c + Lambda_v(t) (row 1, column 5)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[1,6]" valueReference="349" description="Time-varying part of the desired inertia: Lambda_d(t) = Lambda_c + Lambda_v(t) (row 1, column 6)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[2,1]" valueReference="350" description="Time-varying part of the desired inertia: Lambda_d(t) = Lambda_c + Lambda_v(t) (row 2, column 1)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[2,2]" valueReference="351" description="Time-varying part of the desired inertia: Lambda_d(t) = Lambda_c + Lambda_v(t) (row 2, column 2)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[2,3]" valueReference="352" description="Time-varying part of the desired inertia: Lambda_d(t) = Lambda_c + Lambda_v(t) (row 2, column 3)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[2,4]" valueReference="353" description="Time-varying part of the desired inertia: Lambda_d(t) = Lambda_c + Lambda_v(t) (row 2, column 4)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[2,5]" valueReference="354" description="Time-varying part of the desired inertia: Lambda_d(t) = Lambda_c + Lambda_v(t) (row 2, column 5)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[2,6]" valueReference="355" description="Time-varying part of the desired inertia: Lambda_d(t) = Lambda_c + Lambda_v(t) (row 2, column 6)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[3,1]" valueReference="356" description="Time-varying part of the desired inertia: Lambda_d(t) = Lambda_c + Lambda_v(t) (row 3, column 1)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[3,2]" valueReference="357" description="Time-varying part of the desired inertia: Lambda_d(t) = Lambda_c + Lambda_v(t) (row 3, column 2)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[3,3]" valueReference="358" description="Time-varying part of the desired inertia: Lambda_d(t) = Lambda_c + Lambda_v(t) (row 3, column 3)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[3,4]" valueReference="359" description="Time-varying part of the desired inertia: Lambda_d(t) = Lambda_c + Lambda_v(t) (row 3, column 4)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[3,5]" valueReference="360" description="Time-varying part of the desired inertia: Lambda_d(t) = Lambda_c + Lambda_v(t) (row 3, column 5)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[3,6]" valueReference="361" description="Time-varying part of the desired inertia: Lambda_d(t) = Lambda_c + Lambda_v(t) (row 3, column 6)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[4,1]" valueReference="362" description="Time-varying part of the desired inertia: Lambda_d(t) = Lambda_c + Lambda_v(t) (row 4, column 1)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[4,2]" valueReference="363" description="Time-varying part of the desired inertia: Lambda_d(t) = Lambda_c + Lambda_v(t) (row 4, column 2)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[4,3]" valueReference="364" description="Time-varying part of the desired inertia: Lambda_d(t) = Lambda_c + Lambda_v(t) (row 4, column 3)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[4,4]" valueReference="365" description="Time-varying part of the desired inertia: Lambda_d(t) = Lambda_c + Lambda_v(t) (row 4, column 4)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[4,5]" valueReference="366" description="Time-varying part of the desired inertia: Lambda_d(t) = Lambda_c + Lambda_v(t) (row 4, column 5)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[4,6]" valueReference="367" description="Time-varying part of the desired inertia: Lambda_d(t) = Lambda_c + Lambda_v(t) (row 4, column 6)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[5,1]" valueReference="368" description="Time-varying part of the desired inertia: Lambda_d(t) = Lambda_c + Lambda_v(t) (row 5, column 1)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[5,2]" valueReference="369" description="Time-varying part of the desired inertia: Lambda_d(t) = Lambda_c + Lambda_v(t) (row 5, column 2)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[5,3]" valueReference="370" description="Time-varying part of the desired inertia: Lambda_d(t) = Lambda_c + Lambda_v(t) (row 5, column 3)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[5,4]" valueReference="371" description="Time-varying part of the desired inertia: Lambda_d(t) = Lambda_c + Lambda_v(t) (row 5, column 4)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[5,5]" valueReference="372" description="Time-varying part of the desired inertia: Lambda_d(t) = Lambda_c + Lambda_v(t) (row 5, column 5)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[5,6]" valueReference="373" description="Time-varying part of the desired inertia: Lambda_d(t) = Lambda_c + Lambda_v(t) (row 5, column 6)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[6,1]" valueReference="374" description="Time-varying part of the desired inertia: Lambda_d(t) = Lambda_c + Lambda_v(t) (row 6, column 1)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[6,2]" valueReference="375" description="Time-varying part of the desired inertia: Lambda_d(t) = Lambda_c + Lambda_v(t) (row 6, column 2)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[6,3]" valueReference="376" description="Time-varying part of the desired inertia: Lambda_d(t) = Lambda_c + Lambda_v(t) (row 6, column 3)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[6,4]" valueReference="377" description="Time-varying part of the desired inertia: Lambda_d(t) = Lambda_c + Lambda_v(t) (row 6, column 4)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[6,5]" valueReference="378" description="Time-varying part of the desired inertia: Lambda_d(t) = Lambda_c + Lambda_v(t) (row 6, column 5)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[6,6]" valueReference="379" description="Time-varying part of the desired inertia: Lambda_d(t) = Lambda_c + Lambda_v(t) (row 6, column 6)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[1,1]" valueReference="380" description="Time-varying part of the desired damping (row 1, column 1)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[1,2]" valueReference="381" description="Time-varying part of the desired damping (row 1, column 2)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[1,3]" valueReference="382" description="Time-varying part of the desired damping (row 1, column 3)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[1,4]" valueReference="383" description="Time-varying part of the desired damping (row 1, column 4)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[1,5]" valueReference="384" description="Time-varying part of the desired damping (row 1, column 5)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[1,6]" valueReference="385" description="Time-varying part of the desired damping (row 1, column 6)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[2,1]" valueReference="386" description="Time-varying part of the desired damping (row 2, column 1)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[2,2]" valueReference="387" description="Time-varying part of the desired damping (row 2, column 2)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[2,3]" valueReference="388" description="Time-varying part of the desired damping (row 2, column 3)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[2,4]" valueReference="389" description="Time-varying part of the desired damping (row 2, column 4)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[2,5]" valueReference="390" description="Time-varying part of the desired damping (row 2, column 5)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[2,6]" valueReference="391" description="Time-varying part of the desired damping (row 2, column 6)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[3,1]" valueReference="392" description="Time-varying part of the desired damping (row 3, column 1)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[3,2]" valueReference="393" description="Time-varying part of the desired damping (row 3, column 2)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[3,3]" valueReference="394" description="Time-varying part of the desired damping (row 3, column 3)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[3,4]" valueReference="395" description="Time-varying part of the desired damping (row 3, column 4)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[3,5]" valueReference="396" description="Time-varying part of the desired damping (row 3, column 5)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[3,6]" valueReference="397" description="Time-varying part of the desired damping (row 3, column 6)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[4,1]" valueReference="398" description="Time-varying part of the desired damping (row 4, column 1)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[4,2]" valueReference="399" description="Time-varying part of the desired damping (row 4, column 2)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[4,3]" valueReference="400" description="Time-varying part of the desired damping (row 4, column 3)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[4,4]" valueReference="401" description="Time-varying part of the desired damping (row 4, column 4)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[4,5]" valueReference="402" description="Time-varying part of the desired damping (row 4, column 5)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[4,6]" valueReference="403" description="Time-varying part of the desired damping (row 4, column 6)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[5,1]" valueReference="404" description="Time-varying part of the desired damping (row 5, column 1)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[5,2]" valueReference="405" description="Time-varying part of the desired damping (row 5, column 2)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[5,3]" valueReference="406" description="Time-varying part of the desired damping (row 5, column 3)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[5,4]" valueReference="407" description="Time-varying part of the desired damping (row 5, column 4)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[5,5]" valueReference="408" description="Time-varying part of the desired damping (row 5, column 5)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[5,6]" valueReference="409" description="Time-varying part of the desired damping (row 5, column 6)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[6,1]" valueReference="410" description="Time-varying part of the desired damping (row 6, column 1)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[6,2]" valueReference="411" description="Time-varying part of the desired damping (row 6, column 2)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[6,3]" valueReference="412" description="Time-varying part of the desired damping (row 6, column 3)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[6,4]" valueReference="413" description="Time-varying part of the desired damping (row 6, column 4)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[6,5]" valueReference="414" description="Time-varying part of the desired damping (row 6, column 5)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_v[6,6]" valueReference="415" description="Time-varying part of the desired damping (row 6, column 6)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[1,1]" valueReference="416" description="Time-varying part of the desired stiffness (row 1, column 1)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[1,2]" valueReference="417" description="Time-varying part of the desired stiffness (row 1, column 2)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[1,3]" valueReference="418" description="Time-varying part of the desired stiffness (row 1, column 3)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[1,4]" valueReference="419" description="Time-varying part of the desired stiffness (row 1, column 4)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[1,5]" valueReference="420" description="Time-varying part of the desired stiffness (row 1, column 5)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[1,6]" valueReference="421" description="Time-varying part of the desired stiffness (row 1, column 6)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[2,1]" valueReference="422" description="Time-varying part of the desired stiffness (row 2, column 1)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[2,2]" valueReference="423" description="Time-varying part of the desired stiffness (row 2, column 2)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[2,3]" valueReference="424" description="Time-varying part of the desired stiffness (row 2, column 3)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[2,4]" valueReference="425" description="Time-varying part of the desired stiffness (row 2, column 4)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[2,5]" valueReference="426" description="Time-varying part of the desired stiffness (row 2, column 5)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[2,6]" valueReference="427" description="Time-varying part of the desired stiffness (row 2, column 6)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[3,1]" valueReference="428" description="Time-varying part of the desired stiffness (row 3, column 1)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[3,2]" valueReference="429" description="Time-varying part of the desired stiffness (row 3, column 2)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[3,3]" valueReference="430" description="Time-varying part of the desired stiffness (row 3, column 3)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[3,4]" valueReference="431" description="Time-varying part of the desired stiffness (row 3, column 4)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[3,5]" valueReference="432" description="Time-varying part of the desired stiffness (row 3, column 5)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[3,6]" valueReference="433" description="Time-varying part of the desired stiffness (row 3, column 6)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[4,1]" valueReference="434" description="Time-varying part of the desired stiffness (row 4, column 1)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[4,2]" valueReference="435" description="Time-varying part of the desired stiffness (row 4, column 2)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[4,3]" valueReference="436" description="Time-varying part of the desired stiffness (row 4, column 3)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[4,4]" valueReference="437" description="Time-varying part of the desired stiffness (row 4, column 4)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[4,5]" valueReference="438" description="Time-varying part of the desired stiffness (row 4, column 5)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[4,6]" valueReference="439" description="Time-varying part of the desired stiffness (row 4, column 6)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[5,1]" valueReference="440" description="Time-varying part of the desired stiffness (row 5, column 1)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[5,2]" valueReference="441" description="Time-varying part of the desired stiffness (row 5, column 2)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[5,3]" valueReference="442" description="Time-varying part of the desired stiffness (row 5, column 3)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[5,4]" valueReference="443" description="Time-varying part of the desired stiffness (row 5, column 4)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[5,5]" valueReference="444" description="Time-varying part of the desired stiffness (row 5, column 5)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[5,6]" valueReference="445" description="Time-varying part of the desired stiffness (row 5, column 6)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[6,1]" valueReference="446" description="Time-varying part of the desired stiffness (row 6, column 1)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[6,2]" valueReference="447" description="Time-varying part of the desired stiffness (row 6, column 2)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[6,3]" valueReference="448" description="Time-varying part of the desired stiffness (row 6, column 3)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[6,4]" valueReference="449" description="Time-varying part of the desired stiffness (row 6, column 4)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[6,5]" valueReference="450" description="Time-varying part of the desired stiffness (row 6, column 5)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[6,6]" valueReference="451" description="Time-varying part of the desired stiffness (row 6, column 6)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="q_ns[1]" valueReference="452" description="Posture the null space follows, as fast as the tank can pay for moving it (axis 1)" causality="input" variability="continuous">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="q_ns[2]" valueReference="453" description="Posture the null space follows, as fast as the tank can pay for moving it (axis 2)" causality="input" variability="continuous">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="-0.7853981633974483"/>
    </ScalarVariable>
    <ScalarVariable name="q_ns[3]" valueReference="454" description="Posture the null space follows, as fast as the tank can pay for moving it (axis 3)" causality="input" variability="continuous">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="q_ns[4]" valueReference="455" description="Posture the null space follows, as fast as the tank can pay for moving it (axis 4)" causality="input" variability="continuous">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="-2.356194490192345"/>
    </ScalarVariable>
    <ScalarVariable name="q_ns[5]" valueReference="456" description="Posture the null space follows, as fast as the tank can pay for moving it (axis 5)" causality="input" variability="continuous">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="q_ns[6]" valueReference="457" description="Posture the null space follows, as fast as the tank can pay for moving it (axis 6)" causality="input" variability="continuous">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="q_ns[7]" valueReference="458" description="Posture the null space follows, as fast as the tank can pay for moving it (axis 7)" causality="input" variability="continuous">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.7853981633974483"/>
    </ScalarVariable>
    <ScalarVariable name="tau[1]" valueReference="459" description="Joint torque, held over the next step (axis 1)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau[2]" valueReference="460" description="Joint torque, held over the next step (axis 2)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau[3]" valueReference="461" description="Joint torque, held over the next step (axis 3)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau[4]" valueReference="462" description="Joint torque, held over the next step (axis 4)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau[5]" valueReference="463" description="Joint torque, held over the next step (axis 5)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau[6]" valueReference="464" description="Joint torque, held over the next step (axis 6)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau[7]" valueReference="465" description="Joint torque, held over the next step (axis 7)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="F[1]" valueReference="466" description="The task wrench on the flange before the null space and the clamps (axis 1)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="F[2]" valueReference="467" description="The task wrench on the flange before the null space and the clamps (axis 2)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="F[3]" valueReference="468" description="The task wrench on the flange before the null space and the clamps (axis 3)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="F[4]" valueReference="469" description="The task wrench on the flange before the null space and the clamps (axis 4)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="F[5]" valueReference="470" description="The task wrench on the flange before the null space and the clamps (axis 5)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="F[6]" valueReference="471" description="The task wrench on the flange before the null space and the clamps (axis 6)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="xi[1]" valueReference="472" description="The pose error [p - p_d; 2 eps] (m, and about rad for small angles) (axis 1)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="xi[2]" valueReference="473" description="The pose error [p - p_d; 2 eps] (m, and about rad for small angles) (axis 2)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="xi[3]" valueReference="474" description="The pose error [p - p_d; 2 eps] (m, and about rad for small angles) (axis 3)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="xi[4]" valueReference="475" description="The pose error [p - p_d; 2 eps] (m, and about rad for small angles) (axis 4)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="xi[5]" valueReference="476" description="The pose error [p - p_d; 2 eps] (m, and about rad for small angles) (axis 5)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="xi[6]" valueReference="477" description="The pose error [p - p_d; 2 eps] (m, and about rad for small angles) (axis 6)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="T" valueReference="478" description="Tank energy (0 without a tank)" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="valve" valueReference="479" description="Fraction of the time-varying impedance the tank lets through" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="passivity_margin" valueReference="480" description="The port's work less the storage's increase since the start; &gt;= 0 while passive" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="clamped" valueReference="481" description="1 if a torque bound or the rate limit clamped tau" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="reference_energy" valueReference="482" description="Energy the goal's jumps added to the storage (&lt; 0: took), summed since the start: booked here, not charged to the tank; passivity_margin counts it as supplied" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="posture_energy" valueReference="483" description="Energy the posture's moves put into its null-space spring (&lt; 0: returned), summed since the start: paid by the tank, which lets q_ns move only as fast as it can pay" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="q_ns_applied[1]" valueReference="484" description="The posture the null space pulls toward: q_ns, or as far toward it as the tank could pay (axis 1)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q_ns_applied[2]" valueReference="485" description="The posture the null space pulls toward: q_ns, or as far toward it as the tank could pay (axis 2)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q_ns_applied[3]" valueReference="486" description="The posture the null space pulls toward: q_ns, or as far toward it as the tank could pay (axis 3)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q_ns_applied[4]" valueReference="487" description="The posture the null space pulls toward: q_ns, or as far toward it as the tank could pay (axis 4)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q_ns_applied[5]" valueReference="488" description="The posture the null space pulls toward: q_ns, or as far toward it as the tank could pay (axis 5)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q_ns_applied[6]" valueReference="489" description="The posture the null space pulls toward: q_ns, or as far toward it as the tank could pay (axis 6)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q_ns_applied[7]" valueReference="490" description="The posture the null space pulls toward: q_ns, or as far toward it as the tank could pay (axis 7)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="goal_filter" valueReference="491" description="The goal used follows p_d, R_d as a critically damped second-order filter of this frequency, with v_d and a_d fed forward: a smooth goal passes unchanged, a jump (a new goal) is approached smoothly (0: off; a jump is then booked as reference_energy)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.0" max="1000000000000000.0" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="impedance_filter" valueReference="492" description="Time constant of a first-order filter on K_d and D_d (0: off)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" max="1000000000000000.0" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="model_error_gain" valueReference="493" description="Gain of the model-error observer: the flange's twist rate is measured against what M, C, g, J predicted under the applied torque, and the estimate is cancelled in the next wrench (0: off; 0.5 with a robot in the loop; off by default, since an importer that replays recorded q, dq would wind it up)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="model_error[1]" valueReference="494" description="The model error's estimate: the flange's twist rate beyond the model's prediction (m/s2, rad/s2; 0 without the observer) (axis 1)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="model_error[2]" valueReference="495" description="The model error's estimate: the flange's twist rate beyond the model's prediction (m/s2, rad/s2; 0 without the observer) (axis 2)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="model_error[3]" valueReference="496" description="The model error's estimate: the flange's twist rate beyond the model's prediction (m/s2, rad/s2; 0 without the observer) (axis 3)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="model_error[4]" valueReference="497" description="The model error's estimate: the flange's twist rate beyond the model's prediction (m/s2, rad/s2; 0 without the observer) (axis 4)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="model_error[5]" valueReference="498" description="The model error's estimate: the flange's twist rate beyond the model's prediction (m/s2, rad/s2; 0 without the observer) (axis 5)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="model_error[6]" valueReference="499" description="The model error's estimate: the flange's twist rate beyond the model's prediction (m/s2, rad/s2; 0 without the observer) (axis 6)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="460" dependencies="142 143 144 145 146 147 148 149 150 151 152 153 154 155 308 309 310 311 312 313 314 453 454 455 456 457 458 459 156 157 158 321 322 323 159 160 161 162 163 164 165 166 167 324 325 326 327 328 329 330 331 332 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 315 316 317 318 319 320 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452"/>
      <Unknown index="461" dependencies="142 143 144 145 146 147 148 149 150 151 152 153 154 155 308 309 310 311 312 313 314 453 454 455 456 457 458 459 156 157 158 321 322 323 159 160 161 162 163 164 165 166 167 324 325 326 327 328 329 330 331 332 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 315 316 317 318 319 320 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452"/>
      <Unknown index="462" dependencies="142 143 144 145 146 147 148 149 150 151 152 153 154 155 308 309 310 311 312 313 314 453 454 455 456 457 458 459 156 157 158 321 322 323 159 160 161 162 163 164 165 166 167 324 325 326 327 328 329 330 331 332 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 315 316 317 318 319 320 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452"/>
      <Unknown index="463" dependencies="142 143 144 145 146 147 148 149 150 151 152 153 154 155 308 309 310 311 312 313 314 453 454 455 456 457 458 459 156 157 158 321 322 323 159 160 161 162 163 164 165 166 167 324 325 326 327 328 329 330 331 332 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 315 316 317 318 319 320 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452"/>
      <Unknown index="464" dependencies="142 143 144 145 146 147 148 149 150 151 152 153 154 155 308 309 310 311 312 313 314 453 454 455 456 457 458 459 156 157 158 321 322 323 159 160 161 162 163 164 165 166 167 324 325 326 327 328 329 330 331 332 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 315 316 317 318 319 320 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452"/>
      <Unknown index="465" dependencies="142 143 144 145 146 147 148 149 150 151 152 153 154 155 308 309 310 311 312 313 314 453 454 455 456 457 458 459 156 157 158 321 322 323 159 160 161 162 163 164 165 166 167 324 325 326 327 328 329 330 331 332 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 315 316 317 318 319 320 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452"/>
      <Unknown index="466" dependencies="142 143 144 145 146 147 148 149 150 151 152 153 154 155 308 309 310 311 312 313 314 453 454 455 456 457 458 459 156 157 158 321 322 323 159 160 161 162 163 164 165 166 167 324 325 326 327 328 329 330 331 332 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 315 316 317 318 319 320 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452"/>
      <Unknown index="467" dependencies="142 143 144 145 146 147 148 149 150 151 152 153 154 155 308 309 310 311 312 313 314 453 454 455 456 457 458 459 156 157 158 321 322 323 159 160 161 162 163 164 165 166 167 324 325 326 327 328 329 330 331 332 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 315 316 317 318 319 320 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452"/>
      <Unknown index="468" dependencies="142 143 144 145 146 147 148 149 150 151 152 153 154 155 308 309 310 311 312 313 314 453 454 455 456 457 458 459 156 157 158 321 322 323 159 160 161 162 163 164 165 166 167 324 325 326 327 328 329 330 331 332 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 315 316 317 318 319 320 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452"/>
      <Unknown index="469" dependencies="142 143 144 145 146 147 148 149 150 151 152 153 154 155 308 309 310 311 312 313 314 453 454 455 456 457 458 459 156 157 158 321 322 323 159 160 161 162 163 164 165 166 167 324 325 326 327 328 329 330 331 332 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 315 316 317 318 319 320 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452"/>
      <Unknown index="470" dependencies="142 143 144 145 146 147 148 149 150 151 152 153 154 155 308 309 310 311 312 313 314 453 454 455 456 457 458 459 156 157 158 321 322 323 159 160 161 162 163 164 165 166 167 324 325 326 327 328 329 330 331 332 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 315 316 317 318 319 320 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452"/>
      <Unknown index="471" dependencies="142 143 144 145 146 147 148 149 150 151 152 153 154 155 308 309 310 311 312 313 314 453 454 455 456 457 458 459 156 157 158 321 322 323 159 160 161 162 163 164 165 166 167 324 325 326 327 328 329 330 331 332 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 315 316 317 318 319 320 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452"/>
      <Unknown index="472" dependencies="142 143 144 145 146 147 148 149 150 151 152 153 154 155 308 309 310 311 312 313 314 453 454 455 456 457 458 459 156 157 158 321 322 323 159 160 161 162 163 164 165 166 167 324 325 326 327 328 329 330 331 332 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 315 316 317 318 319 320 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452"/>
      <Unknown index="473" dependencies="142 143 144 145 146 147 148 149 150 151 152 153 154 155 308 309 310 311 312 313 314 453 454 455 456 457 458 459 156 157 158 321 322 323 159 160 161 162 163 164 165 166 167 324 325 326 327 328 329 330 331 332 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 315 316 317 318 319 320 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452"/>
      <Unknown index="474" dependencies="142 143 144 145 146 147 148 149 150 151 152 153 154 155 308 309 310 311 312 313 314 453 454 455 456 457 458 459 156 157 158 321 322 323 159 160 161 162 163 164 165 166 167 324 325 326 327 328 329 330 331 332 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 315 316 317 318 319 320 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452"/>
      <Unknown index="475" dependencies="142 143 144 145 146 147 148 149 150 151 152 153 154 155 308 309 310 311 312 313 314 453 454 455 456 457 458 459 156 157 158 321 322 323 159 160 161 162 163 164 165 166 167 324 325 326 327 328 329 330 331 332 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 315 316 317 318 319 320 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452"/>
      <Unknown index="476" dependencies="142 143 144 145 146 147 148 149 150 151 152 153 154 155 308 309 310 311 312 313 314 453 454 455 456 457 458 459 156 157 158 321 322 323 159 160 161 162 163 164 165 166 167 324 325 326 327 328 329 330 331 332 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 315 316 317 318 319 320 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452"/>
      <Unknown index="477" dependencies="142 143 144 145 146 147 148 149 150 151 152 153 154 155 308 309 310 311 312 313 314 453 454 455 456 457 458 459 156 157 158 321 322 323 159 160 161 162 163 164 165 166 167 324 325 326 327 328 329 330 331 332 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 315 316 317 318 319 320 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452"/>
      <Unknown index="478" dependencies="142 143 144 145 146 147 148 149 150 151 152 153 154 155 308 309 310 311 312 313 314 453 454 455 456 457 458 459 156 157 158 321 322 323 159 160 161 162 163 164 165 166 167 324 325 326 327 328 329 330 331 332 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 315 316 317 318 319 320 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452"/>
      <Unknown index="479" dependencies="142 143 144 145 146 147 148 149 150 151 152 153 154 155 308 309 310 311 312 313 314 453 454 455 456 457 458 459 156 157 158 321 322 323 159 160 161 162 163 164 165 166 167 324 325 326 327 328 329 330 331 332 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 315 316 317 318 319 320 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452"/>
      <Unknown index="480" dependencies="142 143 144 145 146 147 148 149 150 151 152 153 154 155 308 309 310 311 312 313 314 453 454 455 456 457 458 459 156 157 158 321 322 323 159 160 161 162 163 164 165 166 167 324 325 326 327 328 329 330 331 332 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 315 316 317 318 319 320 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452"/>
      <Unknown index="481" dependencies="142 143 144 145 146 147 148 149 150 151 152 153 154 155 308 309 310 311 312 313 314 453 454 455 456 457 458 459 156 157 158 321 322 323 159 160 161 162 163 164 165 166 167 324 325 326 327 328 329 330 331 332 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 315 316 317 318 319 320 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452"/>
      <Unknown index="482" dependencies="142 143 144 145 146 147 148 149 150 151 152 153 154 155 308 309 310 311 312 313 314 453 454 455 456 457 458 459 156 157 158 321 322 323 159 160 161 162 163 164 165 166 167 324 325 326 327 328 329 330 331 332 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 315 316 317 318 319 320 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452"/>
      <Unknown index="483" dependencies="142 143 144 145 146 147 148 149 150 151 152 153 154 155 308 309 310 311 312 313 314 453 454 455 456 457 458 459 156 157 158 321 322 323 159 160 161 162 163 164 165 166 167 324 325 326 327 328 329 330 331 332 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 315 316 317 318 319 320 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452"/>
      <Unknown index="484" dependencies="142 143 144 145 146 147 148 149 150 151 152 153 154 155 308 309 310 311 312 313 314 453 454 455 456 457 458 459 156 157 158 321 322 323 159 160 161 162 163 164 165 166 167 324 325 326 327 328 329 330 331 332 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 315 316 317 318 319 320 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452"/>
      <Unknown index="485" dependencies="142 143 144 145 146 147 148 149 150 151 152 153 154 155 308 309 310 311 312 313 314 453 454 455 456 457 458 459 156 157 158 321 322 323 159 160 161 162 163 164 165 166 167 324 325 326 327 328 329 330 331 332 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 315 316 317 318 319 320 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452"/>
      <Unknown index="486" dependencies="142 143 144 145 146 147 148 149 150 151 152 153 154 155 308 309 310 311 312 313 314 453 454 455 456 457 458 459 156 157 158 321 322 323 159 160 161 162 163 164 165 166 167 324 325 326 327 328 329 330 331 332 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 315 316 317 318 319 320 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452"/>
      <Unknown index="487" dependencies="142 143 144 145 146 147 148 149 150 151 152 153 154 155 308 309 310 311 312 313 314 453 454 455 456 457 458 459 156 157 158 321 322 323 159 160 161 162 163 164 165 166 167 324 325 326 327 328 329 330 331 332 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 315 316 317 318 319 320 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452"/>
      <Unknown index="488" dependencies="142 143 144 145 146 147 148 149 150 151 152 153 154 155 308 309 310 311 312 313 314 453 454 455 456 457 458 459 156 157 158 321 322 323 159 160 161 162 163 164 165 166 167 324 325 326 327 328 329 330 331 332 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 315 316 317 318 319 320 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452"/>
      <Unknown index="489" dependencies="142 143 144 145 146 147 148 149 150 151 152 153 154 155 308 309 310 311 312 313 314 453 454 455 456 457 458 459 156 157 158 321 322 323 159 160 161 162 163 164 165 166 167 324 325 326 327 328 329 330 331 332 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 315 316 317 318 319 320 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452"/>
      <Unknown index="490" dependencies="142 143 144 145 146 147 148 149 150 151 152 153 154 155 308 309 310 311 312 313 314 453 454 455 456 457 458 459 156 157 158 321 322 323 159 160 161 162 163 164 165 166 167 324 325 326 327 328 329 330 331 332 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 315 316 317 318 319 320 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452"/>
      <Unknown index="491" dependencies="142 143 144 145 146 147 148 149 150 151 152 153 154 155 308 309 310 311 312 313 314 453 454 455 456 457 458 459 156 157 158 321 322 323 159 160 161 162 163 164 165 166 167 324 325 326 327 328 329 330 331 332 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 315 316 317 318 319 320 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452"/>
      <Unknown index="495" dependencies="142 143 144 145 146 147 148 149 150 151 152 153 154 155 308 309 310 311 312 313 314 453 454 455 456 457 458 459 156 157 158 321 322 323 159 160 161 162 163 164 165 166 167 324 325 326 327 328 329 330 331 332 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 315 316 317 318 319 320 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452"/>
      <Unknown index="496" dependencies="142 143 144 145 146 147 148 149 150 151 152 153 154 155 308 309 310 311 312 313 314 453 454 455 456 457 458 459 156 157 158 321 322 323 159 160 161 162 163 164 165 166 167 324 325 326 327 328 329 330 331 332 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 315 316 317 318 319 320 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452"/>
      <Unknown index="497" dependencies="142 143 144 145 146 147 148 149 150 151 152 153 154 155 308 309 310 311 312 313 314 453 454 455 456 457 458 459 156 157 158 321 322 323 159 160 161 162 163 164 165 166 167 324 325 326 327 328 329 330 331 332 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 315 316 317 318 319 320 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452"/>
      <Unknown index="498" dependencies="142 143 144 145 146 147 148 149 150 151 152 153 154 155 308 309 310 311 312 313 314 453 454 455 456 457 458 459 156 157 158 321 322 323 159 160 161 162 163 164 165 166 167 324 325 326 327 328 329 330 331 332 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 315 316 317 318 319 320 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452"/>
      <Unknown index="499" dependencies="142 143 144 145 146 147 148 149 150 151 152 153 154 155 308 309 310 311 312 313 314 453 454 455 456 457 458 459 156 157 158 321 322 323 159 160 161 162 163 164 165 166 167 324 325 326 327 328 329 330 331 332 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 315 316 317 318 319 320 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452"/>
      <Unknown index="500" dependencies="142 143 144 145 146 147 148 149 150 151 152 153 154 155 308 309 310 311 312 313 314 453 454 455 456 457 458 459 156 157 158 321 322 323 159 160 161 162 163 164 165 166 167 324 325 326 327 328 329 330 331 332 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 315 316 317 318 319 320 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="460" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 492 493 494"/>
      <Unknown index="461" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 492 493 494"/>
      <Unknown index="462" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 492 493 494"/>
      <Unknown index="463" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 492 493 494"/>
      <Unknown index="464" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 492 493 494"/>
      <Unknown index="465" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 492 493 494"/>
      <Unknown index="466" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 492 493 494"/>
      <Unknown index="467" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 492 493 494"/>
      <Unknown index="468" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 492 493 494"/>
      <Unknown index="469" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 492 493 494"/>
      <Unknown index="470" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 492 493 494"/>
      <Unknown index="471" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 492 493 494"/>
      <Unknown index="472" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 492 493 494"/>
      <Unknown index="473" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 492 493 494"/>
      <Unknown index="474" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 492 493 494"/>
      <Unknown index="475" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 492 493 494"/>
      <Unknown index="476" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 492 493 494"/>
      <Unknown index="477" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 492 493 494"/>
      <Unknown index="478" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 492 493 494"/>
      <Unknown index="479" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 492 493 494"/>
      <Unknown index="480" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 492 493 494"/>
      <Unknown index="481" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 492 493 494"/>
      <Unknown index="482" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 492 493 494"/>
      <Unknown index="483" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 492 493 494"/>
      <Unknown index="484" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 492 493 494"/>
      <Unknown index="485" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 492 493 494"/>
      <Unknown index="486" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 492 493 494"/>
      <Unknown index="487" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 492 493 494"/>
      <Unknown index="488" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 492 493 494"/>
      <Unknown index="489" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 492 493 494"/>
      <Unknown index="490" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 492 493 494"/>
      <Unknown index="491" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 492 493 494"/>
      <Unknown index="495" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 492 493 494"/>
      <Unknown index="496" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 492 493 494"/>
      <Unknown index="497" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 492 493 494"/>
      <Unknown index="498" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 492 493 494"/>
      <Unknown index="499" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 492 493 494"/>
      <Unknown index="500" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 492 493 494"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
