<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="PandaJoints" guid="{c25eca35-f821-598a-9882-75a837021cd9}" description="The Franka Emika Panda (7 revolute joints; kinematics and inertias of example-robot-data 6.0.0's panda.urdf, the hand and fingers on link 7) in joint space: M(q) q'' + C(q, q') q' + g(q) = tau + tau_ext - friction q'. Inputs held over each communication step, integrated by RK4 in sub-steps of at most `substep` (0.5 ms by default). Outputs: the state, the flange's position and velocity, and M, C, g of the arm without the payload, to connect to a controller's Lambda_m, mu_m and F_g; the flange's pose and Jacobian for a pose controller. Optionally a table under the flange (its force the output F_contact) and a wrench F_flange on it" author="The tank-impedance developers" version="0.1.0" copyright="Copyright (c) 2026 The tank-impedance developers" license="MIT OR Apache-2.0" generationTool="tank-impedance 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="PandaJoints" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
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
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Calls that return fmi2Error or fmi2Fatal, and why"/>
    <Category name="logStatusWarning" description="Calls that return fmi2Warning or fmi2Discard, and why"/>
    <Category name="logEvents" description="Lifecycle: instantiation, initialization, reset, state save and restore"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="10.0" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="q0[1]" valueReference="0" description="Initial joint angle (default: the ready pose) (axis 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="q0[2]" valueReference="1" description="Initial joint angle (default: the ready pose) (axis 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="-0.7853981633974483"/>
    </ScalarVariable>
    <ScalarVariable name="q0[3]" valueReference="2" description="Initial joint angle (default: the ready pose) (axis 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="q0[4]" valueReference="3" description="Initial joint angle (default: the ready pose) (axis 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="-2.356194490192345"/>
    </ScalarVariable>
    <ScalarVariable name="q0[5]" valueReference="4" description="Initial joint angle (default: the ready pose) (axis 5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="q0[6]" valueReference="5" description="Initial joint angle (default: the ready pose) (axis 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="q0[7]" valueReference="6" description="Initial joint angle (default: the ready pose) (axis 7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.7853981633974483"/>
    </ScalarVariable>
    <ScalarVariable name="dq0[1]" valueReference="7" description="Initial joint velocity (axis 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dq0[2]" valueReference="8" description="Initial joint velocity (axis 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dq0[3]" valueReference="9" description="Initial joint velocity (axis 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dq0[4]" valueReference="10" description="Initial joint velocity (axis 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dq0[5]" valueReference="11" description="Initial joint velocity (axis 5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dq0[6]" valueReference="12" description="Initial joint velocity (axis 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dq0[7]" valueReference="13" description="Initial joint velocity (axis 7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="friction[1]" valueReference="14" description="Viscous joint friction: a torque -friction q' that the outputs M, C and g do not know (axis 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="friction[2]" valueReference="15" description="Viscous joint friction: a torque -friction q' that the outputs M, C and g do not know (axis 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="friction[3]" valueReference="16" description="Viscous joint friction: a torque -friction q' that the outputs M, C and g do not know (axis 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="friction[4]" valueReference="17" description="Viscous joint friction: a torque -friction q' that the outputs M, C and g do not know (axis 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="friction[5]" valueReference="18" description="Viscous joint friction: a torque -friction q' that the outputs M, C and g do not know (axis 5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="friction[6]" valueReference="19" description="Viscous joint friction: a torque -friction q' that the outputs M, C and g do not know (axis 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="friction[7]" valueReference="20" description="Viscous joint friction: a torque -friction q' that the outputs M, C and g do not know (axis 7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="gravity[1]" valueReference="21" description="Gravity in the base frame (axis 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="gravity[2]" valueReference="22" description="Gravity in the base frame (axis 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="gravity[3]" valueReference="23" description="Gravity in the base frame (axis 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="-1000000000000000.0" max="1000000000000000.0" start="-9.81"/>
    </ScalarVariable>
    <ScalarVariable name="payload" valueReference="24" description="A point mass at the flange that the outputs M, C and g do not know: it changes the arm, not what a controller is told" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau[1]" valueReference="25" description="Joint torque commanded (a controller's F_tau) (axis 1)" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau[2]" valueReference="26" description="Joint torque commanded (a controller's F_tau) (axis 2)" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau[3]" valueReference="27" description="Joint torque commanded (a controller's F_tau) (axis 3)" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau[4]" valueReference="28" description="Joint torque commanded (a controller's F_tau) (axis 4)" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau[5]" valueReference="29" description="Joint torque commanded (a controller's F_tau) (axis 5)" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau[6]" valueReference="30" description="Joint torque commanded (a controller's F_tau) (axis 6)" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau[7]" valueReference="31" description="Joint torque commanded (a controller's F_tau) (axis 7)" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_ext[1]" valueReference="32" description="External joint torque (as a joint torque sensor measures it: connect it to the controller's F_ext too) (axis 1)" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_ext[2]" valueReference="33" description="External joint torque (as a joint torque sensor measures it: connect it to the controller's F_ext too) (axis 2)" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_ext[3]" valueReference="34" description="External joint torque (as a joint torque sensor measures it: connect it to the controller's F_ext too) (axis 3)" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_ext[4]" valueReference="35" description="External joint torque (as a joint torque sensor measures it: connect it to the controller's F_ext too) (axis 4)" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_ext[5]" valueReference="36" description="External joint torque (as a joint torque sensor measures it: connect it to the controller's F_ext too) (axis 5)" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_ext[6]" valueReference="37" description="External joint torque (as a joint torque sensor measures it: connect it to the controller's F_ext too) (axis 6)" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_ext[7]" valueReference="38" description="External joint torque (as a joint torque sensor measures it: connect it to the controller's F_ext too) (axis 7)" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[1]" valueReference="39" description="Joint angle (axis 1)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q[2]" valueReference="40" description="Joint angle (axis 2)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q[3]" valueReference="41" description="Joint angle (axis 3)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q[4]" valueReference="42" description="Joint angle (axis 4)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q[5]" valueReference="43" description="Joint angle (axis 5)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q[6]" valueReference="44" description="Joint angle (axis 6)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q[7]" valueReference="45" description="Joint angle (axis 7)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="dq[1]" valueReference="46" description="Joint velocity (axis 1)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="dq[2]" valueReference="47" description="Joint velocity (axis 2)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="dq[3]" valueReference="48" description="Joint velocity (axis 3)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="dq[4]" valueReference="49" description="Joint velocity (axis 4)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="dq[5]" valueReference="50" description="Joint velocity (axis 5)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="dq[6]" valueReference="51" description="Joint velocity (axis 6)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="dq[7]" valueReference="52" description="Joint velocity (axis 7)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="M[1,1]" valueReference="53" description="Joint-space inertia M(q) (to the controller's Lambda_m) (row 1, column 1)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[1,2]" valueReference="54" description="Joint-space inertia M(q) (to the controller's Lambda_m) (row 1, column 2)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[1,3]" valueReference="55" description="Joint-space inertia M(q) (to the controller's Lambda_m) (row 1, column 3)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[1,4]" valueReference="56" description="Joint-space inertia M(q) (to the controller's Lambda_m) (row 1, column 4)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[1,5]" valueReference="57" description="Joint-space inertia M(q) (to the controller's Lambda_m) (row 1, column 5)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[1,6]" valueReference="58" description="Joint-space inertia M(q) (to the controller's Lambda_m) (row 1, column 6)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[1,7]" valueReference="59" description="Joint-space inertia M(q) (to the controller's Lambda_m) (row 1, column 7)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[2,1]" valueReference="60" description="Joint-space inertia M(q) (to the controller's Lambda_m) (row 2, column 1)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[2,2]" valueReference="61" description="Joint-space inertia M(q) (to the controller's Lambda_m) (row 2, column 2)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[2,3]" valueReference="62" description="Joint-space inertia M(q) (to the controller's Lambda_m) (row 2, column 3)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[2,4]" valueReference="63" description="Joint-space inertia M(q) (to the controller's Lambda_m) (row 2, column 4)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[2,5]" valueReference="64" description="Joint-space inertia M(q) (to the controller's Lambda_m) (row 2, column 5)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[2,6]" valueReference="65" description="Joint-space inertia M(q) (to the controller's Lambda_m) (row 2, column 6)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[2,7]" valueReference="66" description="Joint-space inertia M(q) (to the controller's Lambda_m) (row 2, column 7)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[3,1]" valueReference="67" description="Joint-space inertia M(q) (to the controller's Lambda_m) (row 3, column 1)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[3,2]" valueReference="68" description="Joint-space inertia M(q) (to the controller's Lambda_m) (row 3, column 2)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[3,3]" valueReference="69" description="Joint-space inertia M(q) (to the controller's Lambda_m) (row 3, column 3)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[3,4]" valueReference="70" description="Joint-space inertia M(q) (to the controller's Lambda_m) (row 3, column 4)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[3,5]" valueReference="71" description="Joint-space inertia M(q) (to the controller's Lambda_m) (row 3, column 5)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[3,6]" valueReference="72" description="Joint-space inertia M(q) (to the controller's Lambda_m) (row 3, column 6)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[3,7]" valueReference="73" description="Joint-space inertia M(q) (to the controller's Lambda_m) (row 3, column 7)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[4,1]" valueReference="74" description="Joint-space inertia M(q) (to the controller's Lambda_m) (row 4, column 1)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[4,2]" valueReference="75" description="Joint-space inertia M(q) (to the controller's Lambda_m) (row 4, column 2)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[4,3]" valueReference="76" description="Joint-space inertia M(q) (to the controller's Lambda_m) (row 4, column 3)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[4,4]" valueReference="77" description="Joint-space inertia M(q) (to the controller's Lambda_m) (row 4, column 4)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[4,5]" valueReference="78" description="Joint-space inertia M(q) (to the controller's Lambda_m) (row 4, column 5)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[4,6]" valueReference="79" description="Joint-space inertia M(q) (to the controller's Lambda_m) (row 4, column 6)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[4,7]" valueReference="80" description="Joint-space inertia M(q) (to the controller's Lambda_m) (row 4, column 7)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[5,1]" valueReference="81" description="Joint-space inertia M(q) (to the controller's Lambda_m) (row 5, column 1)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[5,2]" valueReference="82" description="Joint-space inertia M(q) (to the controller's Lambda_m) (row 5, column 2)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[5,3]" valueReference="83" description="Joint-space inertia M(q) (to the controller's Lambda_m) (row 5, column 3)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[5,4]" valueReference="84" description="Joint-space inertia M(q) (to the controller's Lambda_m) (row 5, column 4)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[5,5]" valueReference="85" description="Joint-space inertia M(q) (to the controller's Lambda_m) (row 5, column 5)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[5,6]" valueReference="86" description="Joint-space inertia M(q) (to the controller's Lambda_m) (row 5, column 6)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[5,7]" valueReference="87" description="Joint-space inertia M(q) (to the controller's Lambda_m) (row 5, column 7)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[6,1]" valueReference="88" description="Joint-space inertia M(q) (to the controller's Lambda_m) (row 6, column 1)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[6,2]" valueReference="89" description="Joint-space inertia M(q) (to the controller's Lambda_m) (row 6, column 2)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[6,3]" valueReference="90" description="Joint-space inertia M(q) (to the controller's Lambda_m) (row 6, column 3)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[6,4]" valueReference="91" description="Joint-space inertia M(q) (to the controller's Lambda_m) (row 6, column 4)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[6,5]" valueReference="92" description="Joint-space inertia M(q) (to the controller's Lambda_m) (row 6, column 5)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[6,6]" valueReference="93" description="Joint-space inertia M(q) (to the controller's Lambda_m) (row 6, column 6)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[6,7]" valueReference="94" description="Joint-space inertia M(q) (to the controller's Lambda_m) (row 6, column 7)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[7,1]" valueReference="95" description="Joint-space inertia M(q) (to the controller's Lambda_m) (row 7, column 1)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[7,2]" valueReference="96" description="Joint-space inertia M(q) (to the controller's Lambda_m) (row 7, column 2)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[7,3]" valueReference="97" description="Joint-space inertia M(q) (to the controller's Lambda_m) (row 7, column 3)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[7,4]" valueReference="98" description="Joint-space inertia M(q) (to the controller's Lambda_m) (row 7, column 4)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[7,5]" valueReference="99" description="Joint-space inertia M(q) (to the controller's Lambda_m) (row 7, column 5)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[7,6]" valueReference="100" description="Joint-space inertia M(q) (to the controller's Lambda_m) (row 7, column 6)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[7,7]" valueReference="101" description="Joint-space inertia M(q) (to the controller's Lambda_m) (row 7, column 7)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="C[1,1]" valueReference="102" description="Coriolis/centrifugal matrix C(q, q'), M' - 2C skew-symmetric (to the controller's mu_m) (row 1, column 1)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="C[1,2]" valueReference="103" description="Coriolis/centrifugal matrix C(q, q'), M' - 2C skew-symmetric (to the controller's mu_m) (row 1, column 2)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="C[1,3]" valueReference="104" description="Coriolis/centrifugal matrix C(q, q'), M' - 2C skew-symmetric (to the controller's mu_m) (row 1, column 3)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="C[1,4]" valueReference="105" description="Coriolis/centrifugal matrix C(q, q'), M' - 2C skew-symmetric (to the controller's mu_m) (row 1, column 4)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="C[1,5]" valueReference="106" description="Coriolis/centrifugal matrix C(q, q'), M' - 2C skew-symmetric (to the controller's mu_m) (row 1, column 5)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="C[1,6]" valueReference="107" description="Coriolis/centrifugal matrix C(q, q'), M' - 2C skew-symmetric (to the controller's mu_m) (row 1, column 6)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="C[1,7]" valueReference="108" description="Coriolis/centrifugal matrix C(q, q'), M' - 2C skew-symmetric (to the controller's mu_m) (row 1, column 7)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="C[2,1]" valueReference="109" description="Coriolis/centrifugal matrix C(q, q'), M' - 2C skew-symmetric (to the controller's mu_m) (row 2, column 1)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="C[2,2]" valueReference="110" description="Coriolis/centrifugal matrix C(q, q'), M' - 2C skew-symmetric (to the controller's mu_m) (row 2, column 2)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="C[2,3]" valueReference="111" description="Coriolis/centrifugal matrix C(q, q'), M' - 2C skew-symmetric (to the controller's mu_m) (row 2, column 3)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="C[2,4]" valueReference="112" description="Coriolis/centrifugal matrix C(q, q'), M' - 2C skew-symmetric (to the controller's mu_m) (row 2, column 4)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="C[2,5]" valueReference="113" description="Coriolis/centrifugal matrix C(q, q'), M' - 2C skew-symmetric (to the controller's mu_m) (row 2, column 5)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="C[2,6]" valueReference="114" description="Coriolis/centrifugal matrix C(q, q'), M' - 2C skew-symmetric (to the controller's mu_m) (row 2, column 6)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="C[2,7]" valueReference="115" description="Coriolis/centrifugal matrix C(q, q'), M' - 2C skew-symmetric (to the controller's mu_m) (row 2, column 7)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="C[3,1]" valueReference="116" description="Coriolis/centrifugal matrix C(q, q'), M' - 2C skew-symmetric (to the controller's mu_m) (row 3, column 1)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="C[3,2]" valueReference="117" description="Coriolis/centrifugal matrix C(q, q'), M' - 2C skew-symmetric (to the controller's mu_m) (row 3, column 2)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="C[3,3]" valueReference="118" description="Coriolis/centrifugal matrix C(q, q'), M' - 2C skew-symmetric (to the controller's mu_m) (row 3, column 3)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="C[3,4]" valueReference="119" description="Coriolis/centrifugal matrix C(q, q'), M' - 2C skew-symmetric (to the controller's mu_m) (row 3, column 4)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="C[3,5]" valueReference="120" description="Coriolis/centrifugal matrix C(q, q'), M' - 2C skew-symmetric (to the controller's mu_m) (row 3, column 5)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="C[3,6]" valueReference="121" description="Coriolis/centrifugal matrix C(q, q'), M' - 2C skew-symmetric (to the controller's mu_m) (row 3, column 6)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="C[3,7]" valueReference="122" description="Coriolis/centrifugal matrix C(q, q'), M' - 2C skew-symmetric (to the controller's mu_m) (row 3, column 7)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="C[4,1]" valueReference="123" description="Coriolis/centrifugal matrix C(q, q'), M' - 2C skew-symmetric (to the controller's mu_m) (row 4, column 1)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="C[4,2]" valueReference="124" description="Coriolis/centrifugal matrix C(q, q'), M' - 2C skew-symmetric (to the controller's mu_m) (row 4, column 2)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="C[4,3]" valueReference="125" description="Coriolis/centrifugal matrix C(q, q'), M' - 2C skew-symmetric (to the controller's mu_m) (row 4, column 3)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="C[4,4]" valueReference="126" description="Coriolis/centrifugal matrix C(q, q'), M' - 2C skew-symmetric (to the controller's mu_m) (row 4, column 4)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="C[4,5]" valueReference="127" description="Coriolis/centrifugal matrix C(q, q'), M' - 2C skew-symmetric (to the controller's mu_m) (row 4, column 5)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="C[4,6]" valueReference="128" description="Coriolis/centrifugal matrix C(q, q'), M' - 2C skew-symmetric (to the controller's mu_m) (row 4, column 6)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="C[4,7]" valueReference="129" description="Coriolis/centrifugal matrix C(q, q'), M' - 2C skew-symmetric (to the controller's mu_m) (row 4, column 7)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="C[5,1]" valueReference="130" description="Coriolis/centrifugal matrix C(q, q'), M' - 2C skew-symmetric (to the controller's mu_m) (row 5, column 1)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="C[5,2]" valueReference="131" description="Coriolis/centrifugal matrix C(q, q'), M' - 2C skew-symmetric (to the controller's mu_m) (row 5, column 2)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="C[5,3]" valueReference="132" description="Coriolis/centrifugal matrix C(q, q'), M' - 2C skew-symmetric (to the controller's mu_m) (row 5, column 3)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="C[5,4]" valueReference="133" description="Coriolis/centrifugal matrix C(q, q'), M' - 2C skew-symmetric (to the controller's mu_m) (row 5, column 4)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="C[5,5]" valueReference="134" description="Coriolis/centrifugal matrix C(q, q'), M' - 2C skew-symmetric (to the controller's mu_m) (row 5, column 5)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="C[5,6]" valueReference="135" description="Coriolis/centrifugal matrix C(q, q'), M' - 2C skew-symmetric (to the controller's mu_m) (row 5, column 6)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="C[5,7]" valueReference="136" description="Coriolis/centrifugal matrix C(q, q'), M' - 2C skew-symmetric (to the controller's mu_m) (row 5, column 7)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="C[6,1]" valueReference="137" description="Coriolis/centrifugal matrix C(q, q'), M' - 2C skew-symmetric (to the controller's mu_m) (row 6, column 1)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="C[6,2]" valueReference="138" description="Coriolis/centrifugal matrix C(q, q'), M' - 2C skew-symmetric (to the controller's mu_m) (row 6, column 2)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="C[6,3]" valueReference="139" description="Coriolis/centrifugal matrix C(q, q'), M' - 2C skew-symmetric (to the controller's mu_m) (row 6, column 3)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="C[6,4]" valueReference="140" description="Coriolis/centrifugal matrix C(q, q'), M' - 2C skew-symmetric (to the controller's mu_m) (row 6, column 4)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="C[6,5]" valueReference="141" description="Coriolis/centrifugal matrix C(q, q'), M' - 2C skew-symmetric (to the controller's mu_m) (row 6, column 5)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="C[6,6]" valueReference="142" description="Coriolis/centrifugal matrix C(q, q'), M' - 2C skew-symmetric (to the controller's mu_m) (row 6, column 6)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="C[6,7]" valueReference="143" description="Coriolis/centrifugal matrix C(q, q'), M' - 2C skew-symmetric (to the controller's mu_m) (row 6, column 7)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="C[7,1]" valueReference="144" description="Coriolis/centrifugal matrix C(q, q'), M' - 2C skew-symmetric (to the controller's mu_m) (row 7, column 1)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="C[7,2]" valueReference="145" description="Coriolis/centrifugal matrix C(q, q'), M' - 2C skew-symmetric (to the controller's mu_m) (row 7, column 2)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="C[7,3]" valueReference="146" description="Coriolis/centrifugal matrix C(q, q'), M' - 2C skew-symmetric (to the controller's mu_m) (row 7, column 3)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="C[7,4]" valueReference="147" description="Coriolis/centrifugal matrix C(q, q'), M' - 2C skew-symmetric (to the controller's mu_m) (row 7, column 4)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="C[7,5]" valueReference="148" description="Coriolis/centrifugal matrix C(q, q'), M' - 2C skew-symmetric (to the controller's mu_m) (row 7, column 5)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="C[7,6]" valueReference="149" description="Coriolis/centrifugal matrix C(q, q'), M' - 2C skew-symmetric (to the controller's mu_m) (row 7, column 6)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="C[7,7]" valueReference="150" description="Coriolis/centrifugal matrix C(q, q'), M' - 2C skew-symmetric (to the controller's mu_m) (row 7, column 7)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="g[1]" valueReference="151" description="Gravity torque g(q) (to the controller's F_g) (axis 1)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="g[2]" valueReference="152" description="Gravity torque g(q) (to the controller's F_g) (axis 2)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="g[3]" valueReference="153" description="Gravity torque g(q) (to the controller's F_g) (axis 3)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="g[4]" valueReference="154" description="Gravity torque g(q) (to the controller's F_g) (axis 4)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="g[5]" valueReference="155" description="Gravity torque g(q) (to the controller's F_g) (axis 5)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="g[6]" valueReference="156" description="Gravity torque g(q) (to the controller's F_g) (axis 6)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="g[7]" valueReference="157" description="Gravity torque g(q) (to the controller's F_g) (axis 7)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="p[1]" valueReference="158" description="Flange (panda_link8) position in the base frame (axis 1)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="p[2]" valueReference="159" description="Flange (panda_link8) position in the base frame (axis 2)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="p[3]" valueReference="160" description="Flange (panda_link8) position in the base frame (axis 3)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="dp[1]" valueReference="161" description="Flange velocity in the base frame (axis 1)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="dp[2]" valueReference="162" description="Flange velocity in the base frame (axis 2)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="dp[3]" valueReference="163" description="Flange velocity in the base frame (axis 3)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="E" valueReference="164" description="Kinetic plus potential energy of the arm (with its payload)" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="W_port" valueReference="165" description="Work of tau + tau_ext, J^T F_flange and the table's force on the joints since the start" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="E_friction" valueReference="166" description="Energy the joint friction took since the start" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy_residual" valueReference="167" description="E - E(0) - W_port + E_friction: the integration's energy error (under 1e-6 J over 10 s at the default substep; docs/panda.md)" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="R[1,1]" valueReference="168" description="Flange (panda_link8) orientation in the base frame, a rotation matrix (with p, the flange's pose) (row 1, column 1)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="R[1,2]" valueReference="169" description="Flange (panda_link8) orientation in the base frame, a rotation matrix (with p, the flange's pose) (row 1, column 2)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="R[1,3]" valueReference="170" description="Flange (panda_link8) orientation in the base frame, a rotation matrix (with p, the flange's pose) (row 1, column 3)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="R[2,1]" valueReference="171" description="Flange (panda_link8) orientation in the base frame, a rotation matrix (with p, the flange's pose) (row 2, column 1)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="R[2,2]" valueReference="172" description="Flange (panda_link8) orientation in the base frame, a rotation matrix (with p, the flange's pose) (row 2, column 2)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="R[2,3]" valueReference="173" description="Flange (panda_link8) orientation in the base frame, a rotation matrix (with p, the flange's pose) (row 2, column 3)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="R[3,1]" valueReference="174" description="Flange (panda_link8) orientation in the base frame, a rotation matrix (with p, the flange's pose) (row 3, column 1)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="R[3,2]" valueReference="175" description="Flange (panda_link8) orientation in the base frame, a rotation matrix (with p, the flange's pose) (row 3, column 2)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="R[3,3]" valueReference="176" description="Flange (panda_link8) orientation in the base frame, a rotation matrix (with p, the flange's pose) (row 3, column 3)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="J[1,1]" valueReference="177" description="The flange's Jacobian at its origin in the base frame's axes: rows 1-3 its linear velocity, rows 4-6 its angular velocity (Pinocchio's LOCAL_WORLD_ALIGNED) (row 1, column 1)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="J[1,2]" valueReference="178" description="The flange's Jacobian at its origin in the base frame's axes: rows 1-3 its linear velocity, rows 4-6 its angular velocity (Pinocchio's LOCAL_WORLD_ALIGNED) (row 1, column 2)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="J[1,3]" valueReference="179" description="The flange's Jacobian at its origin in the base frame's axes: rows 1-3 its linear velocity, rows 4-6 its angular velocity (Pinocchio's LOCAL_WORLD_ALIGNED) (row 1, column 3)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="J[1,4]" valueReference="180" description="The flange's Jacobian at its origin in the base frame's axes: rows 1-3 its linear velocity, rows 4-6 its angular velocity (Pinocchio's LOCAL_WORLD_ALIGNED) (row 1, column 4)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="J[1,5]" valueReference="181" description="The flange's Jacobian at its origin in the base frame's axes: rows 1-3 its linear velocity, rows 4-6 its angular velocity (Pinocchio's LOCAL_WORLD_ALIGNED) (row 1, column 5)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="J[1,6]" valueReference="182" description="The flange's Jacobian at its origin in the base frame's axes: rows 1-3 its linear velocity, rows 4-6 its angular velocity (Pinocchio's LOCAL_WORLD_ALIGNED) (row 1, column 6)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="J[1,7]" valueReference="183" description="The flange's Jacobian at its origin in the base frame's axes: rows 1-3 its linear velocity, rows 4-6 its angular velocity (Pinocchio's LOCAL_WORLD_ALIGNED) (row 1, column 7)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="J[2,1]" valueReference="184" description="The flange's Jacobian at its origin in the base frame's axes: rows 1-3 its linear velocity, rows 4-6 its angular velocity (Pinocchio's LOCAL_WORLD_ALIGNED) (row 2, column 1)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="J[2,2]" valueReference="185" description="The flange's Jacobian at its origin in the base frame's axes: rows 1-3 its linear velocity, rows 4-6 its angular velocity (Pinocchio's LOCAL_WORLD_ALIGNED) (row 2, column 2)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="J[2,3]" valueReference="186" description="The flange's Jacobian at its origin in the base frame's axes: rows 1-3 its linear velocity, rows 4-6 its angular velocity (Pinocchio's LOCAL_WORLD_ALIGNED) (row 2, column 3)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="J[2,4]" valueReference="187" description="The flange's Jacobian at its origin in the base frame's axes: rows 1-3 its linear velocity, rows 4-6 its angular velocity (Pinocchio's LOCAL_WORLD_ALIGNED) (row 2, column 4)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="J[2,5]" valueReference="188" description="The flange's Jacobian at its origin in the base frame's axes: rows 1-3 its linear velocity, rows 4-6 its angular velocity (Pinocchio's LOCAL_WORLD_ALIGNED) (row 2, column 5)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="J[2,6]" valueReference="189" description="The flange's Jacobian at its origin in the base frame's axes: rows 1-3 its linear velocity, rows 4-6 its angular velocity (Pinocchio's LOCAL_WORLD_ALIGNED) (row 2, column 6)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="J[2,7]" valueReference="190" description="The flange's Jacobian at its origin in the base frame's axes: rows 1-3 its linear velocity, rows 4-6 its angular velocity (Pinocchio's LOCAL_WORLD_ALIGNED) (row 2, column 7)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="J[3,1]" valueReference="191" description="The flange's Jacobian at its origin in the base frame's axes: rows 1-3 its linear velocity, rows 4-6 its angular velocity (Pinocchio's LOCAL_WORLD_ALIGNED) (row 3, column 1)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="J[3,2]" valueReference="192" description="The flange's Jacobian at its origin in the base frame's axes: rows 1-3 its linear velocity, rows 4-6 its angular velocity (Pinocchio's LOCAL_WORLD_ALIGNED) (row 3, column 2)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="J[3,3]" valueReference="193" description="The flange's Jacobian at its origin in the base frame's axes: rows 1-3 its linear velocity, rows 4-6 its angular velocity (Pinocchio's LOCAL_WORLD_ALIGNED) (row 3, column 3)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="J[3,4]" valueReference="194" description="The flange's Jacobian at its origin in the base frame's axes: rows 1-3 its linear velocity, rows 4-6 its angular velocity (Pinocchio's LOCAL_WORLD_ALIGNED) (row 3, column 4)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="J[3,5]" valueReference="195" description="The flange's Jacobian at its origin in the base frame's axes: rows 1-3 its linear velocity, rows 4-6 its angular velocity (Pinocchio's LOCAL_WORLD_ALIGNED) (row 3, column 5)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="J[3,6]" valueReference="196" description="The flange's Jacobian at its origin in the base frame's axes: rows 1-3 its linear velocity, rows 4-6 its angular velocity (Pinocchio's LOCAL_WORLD_ALIGNED) (row 3, column 6)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="J[3,7]" valueReference="197" description="The flange's Jacobian at its origin in the base frame's axes: rows 1-3 its linear velocity, rows 4-6 its angular velocity (Pinocchio's LOCAL_WORLD_ALIGNED) (row 3, column 7)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="J[4,1]" valueReference="198" description="The flange's Jacobian at its origin in the base frame's axes: rows 1-3 its linear velocity, rows 4-6 its angular velocity (Pinocchio's LOCAL_WORLD_ALIGNED) (row 4, column 1)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="J[4,2]" valueReference="199" description="The flange's Jacobian at its origin in the base frame's axes: rows 1-3 its linear velocity, rows 4-6 its angular velocity (Pinocchio's LOCAL_WORLD_ALIGNED) (row 4, column 2)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="J[4,3]" valueReference="200" description="The flange's Jacobian at its origin in the base frame's axes: rows 1-3 its linear velocity, rows 4-6 its angular velocity (Pinocchio's LOCAL_WORLD_ALIGNED) (row 4, column 3)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="J[4,4]" valueReference="201" description="The flange's Jacobian at its origin in the base frame's axes: rows 1-3 its linear velocity, rows 4-6 its angular velocity (Pinocchio's LOCAL_WORLD_ALIGNED) (row 4, column 4)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="J[4,5]" valueReference="202" description="The flange's Jacobian at its origin in the base frame's axes: rows 1-3 its linear velocity, rows 4-6 its angular velocity (Pinocchio's LOCAL_WORLD_ALIGNED) (row 4, column 5)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="J[4,6]" valueReference="203" description="The flange's Jacobian at its origin in the base frame's axes: rows 1-3 its linear velocity, rows 4-6 its angular velocity (Pinocchio's LOCAL_WORLD_ALIGNED) (row 4, column 6)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="J[4,7]" valueReference="204" description="The flange's Jacobian at its origin in the base frame's axes: rows 1-3 its linear velocity, rows 4-6 its angular velocity (Pinocchio's LOCAL_WORLD_ALIGNED) (row 4, column 7)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="J[5,1]" valueReference="205" description="The flange's Jacobian at its origin in the base frame's axes: rows 1-3 its linear velocity, rows 4-6 its angular velocity (Pinocchio's LOCAL_WORLD_ALIGNED) (row 5, column 1)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="J[5,2]" valueReference="206" description="The flange's Jacobian at its origin in the base frame's axes: rows 1-3 its linear velocity, rows 4-6 its angular velocity (Pinocchio's LOCAL_WORLD_ALIGNED) (row 5, column 2)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="J[5,3]" valueReference="207" description="The flange's Jacobian at its origin in the base frame's axes: rows 1-3 its linear velocity, rows 4-6 its angular velocity (Pinocchio's LOCAL_WORLD_ALIGNED) (row 5, column 3)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="J[5,4]" valueReference="208" description="The flange's Jacobian at its origin in the base frame's axes: rows 1-3 its linear velocity, rows 4-6 its angular velocity (Pinocchio's LOCAL_WORLD_ALIGNED) (row 5, column 4)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="J[5,5]" valueReference="209" description="The flange's Jacobian at its origin in the base frame's axes: rows 1-3 its linear velocity, rows 4-6 its angular velocity (Pinocchio's LOCAL_WORLD_ALIGNED) (row 5, column 5)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="J[5,6]" valueReference="210" description="The flange's Jacobian at its origin in the base frame's axes: rows 1-3 its linear velocity, rows 4-6 its angular velocity (Pinocchio's LOCAL_WORLD_ALIGNED) (row 5, column 6)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="J[5,7]" valueReference="211" description="The flange's Jacobian at its origin in the base frame's axes: rows 1-3 its linear velocity, rows 4-6 its angular velocity (Pinocchio's LOCAL_WORLD_ALIGNED) (row 5, column 7)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="J[6,1]" valueReference="212" description="The flange's Jacobian at its origin in the base frame's axes: rows 1-3 its linear velocity, rows 4-6 its angular velocity (Pinocchio's LOCAL_WORLD_ALIGNED) (row 6, column 1)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="J[6,2]" valueReference="213" description="The flange's Jacobian at its origin in the base frame's axes: rows 1-3 its linear velocity, rows 4-6 its angular velocity (Pinocchio's LOCAL_WORLD_ALIGNED) (row 6, column 2)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="J[6,3]" valueReference="214" description="The flange's Jacobian at its origin in the base frame's axes: rows 1-3 its linear velocity, rows 4-6 its angular velocity (Pinocchio's LOCAL_WORLD_ALIGNED) (row 6, column 3)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="J[6,4]" valueReference="215" description="The flange's Jacobian at its origin in the base frame's axes: rows 1-3 its linear velocity, rows 4-6 its angular velocity (Pinocchio's LOCAL_WORLD_ALIGNED) (row 6, column 4)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="J[6,5]" valueReference="216" description="The flange's Jacobian at its origin in the base frame's axes: rows 1-3 its linear velocity, rows 4-6 its angular velocity (Pinocchio's LOCAL_WORLD_ALIGNED) (row 6, column 5)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="J[6,6]" valueReference="217" description="The flange's Jacobian at its origin in the base frame's axes: rows 1-3 its linear velocity, rows 4-6 its angular velocity (Pinocchio's LOCAL_WORLD_ALIGNED) (row 6, column 6)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="J[6,7]" valueReference="218" description="The flange's Jacobian at its origin in the base frame's axes: rows 1-3 its linear velocity, rows 4-6 its angular velocity (Pinocchio's LOCAL_WORLD_ALIGNED) (row 6, column 7)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="table.height" valueReference="219" description="Height of a frictionless table under the flange, base frame: it pushes the flange up with table.stiffness (table.height - p[3]) while p[3] &lt; table.height" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="table.stiffness" valueReference="220" description="Stiffness of the table's contact (0: no table; a table under a compliant tool is 1e3-1e4 N/m, at most 1e6). Its force acts inside every RK4 sub-step" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_flange[1]" valueReference="221" description="External wrench on the flange, base frame: force (N), then torque (N.m); it acts on the joints as J^T F_flange, J at the step's start, held over the step (axis 1)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_flange[2]" valueReference="222" description="External wrench on the flange, base frame: force (N), then torque (N.m); it acts on the joints as J^T F_flange, J at the step's start, held over the step (axis 2)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_flange[3]" valueReference="223" description="External wrench on the flange, base frame: force (N), then torque (N.m); it acts on the joints as J^T F_flange, J at the step's start, held over the step (axis 3)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_flange[4]" valueReference="224" description="External wrench on the flange, base frame: force (N), then torque (N.m); it acts on the joints as J^T F_flange, J at the step's start, held over the step (axis 4)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_flange[5]" valueReference="225" description="External wrench on the flange, base frame: force (N), then torque (N.m); it acts on the joints as J^T F_flange, J at the step's start, held over the step (axis 5)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_flange[6]" valueReference="226" description="External wrench on the flange, base frame: force (N), then torque (N.m); it acts on the joints as J^T F_flange, J at the step's start, held over the step (axis 6)" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_contact[1]" valueReference="227" description="The table's force on the flange, base frame (with F_flange, what a wrist sensor measures) (axis 1)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F_contact[2]" valueReference="228" description="The table's force on the flange, base frame (with F_flange, what a wrist sensor measures) (axis 2)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F_contact[3]" valueReference="229" description="The table's force on the flange, base frame (with F_flange, what a wrist sensor measures) (axis 3)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="substep" valueReference="230" description="Longest RK4 sub-step of the arm's integration: each step is cut into equal sub-steps of at most this, shorter near a stiff table (0.0001 s: the reference integrator; docs/panda.md gives the error per sub-step)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-5" max="0.001" start="0.0005"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
      <Unknown index="84" dependencies=""/>
      <Unknown index="85" dependencies=""/>
      <Unknown index="86" dependencies=""/>
      <Unknown index="87" dependencies=""/>
      <Unknown index="88" dependencies=""/>
      <Unknown index="89" dependencies=""/>
      <Unknown index="90" dependencies=""/>
      <Unknown index="91" dependencies=""/>
      <Unknown index="92" dependencies=""/>
      <Unknown index="93" dependencies=""/>
      <Unknown index="94" dependencies=""/>
      <Unknown index="95" dependencies=""/>
      <Unknown index="96" dependencies=""/>
      <Unknown index="97" dependencies=""/>
      <Unknown index="98" dependencies=""/>
      <Unknown index="99" dependencies=""/>
      <Unknown index="100" dependencies=""/>
      <Unknown index="101" dependencies=""/>
      <Unknown index="102" dependencies=""/>
      <Unknown index="103" dependencies=""/>
      <Unknown index="104" dependencies=""/>
      <Unknown index="105" dependencies=""/>
      <Unknown index="106" dependencies=""/>
      <Unknown index="107" dependencies=""/>
      <Unknown index="108" dependencies=""/>
      <Unknown index="109" dependencies=""/>
      <Unknown index="110" dependencies=""/>
      <Unknown index="111" dependencies=""/>
      <Unknown index="112" dependencies=""/>
      <Unknown index="113" dependencies=""/>
      <Unknown index="114" dependencies=""/>
      <Unknown index="115" dependencies=""/>
      <Unknown index="116" dependencies=""/>
      <Unknown index="117" dependencies=""/>
      <Unknown index="118" dependencies=""/>
      <Unknown index="119" dependencies=""/>
      <Unknown index="120" dependencies=""/>
      <Unknown index="121" dependencies=""/>
      <Unknown index="122" dependencies=""/>
      <Unknown index="123" dependencies=""/>
      <Unknown index="124" dependencies=""/>
      <Unknown index="125" dependencies=""/>
      <Unknown index="126" dependencies=""/>
      <Unknown index="127" dependencies=""/>
      <Unknown index="128" dependencies=""/>
      <Unknown index="129" dependencies=""/>
      <Unknown index="130" dependencies=""/>
      <Unknown index="131" dependencies=""/>
      <Unknown index="132" dependencies=""/>
      <Unknown index="133" dependencies=""/>
      <Unknown index="134" dependencies=""/>
      <Unknown index="135" dependencies=""/>
      <Unknown index="136" dependencies=""/>
      <Unknown index="137" dependencies=""/>
      <Unknown index="138" dependencies=""/>
      <Unknown index="139" dependencies=""/>
      <Unknown index="140" dependencies=""/>
      <Unknown index="141" dependencies=""/>
      <Unknown index="142" dependencies=""/>
      <Unknown index="143" dependencies=""/>
      <Unknown index="144" dependencies=""/>
      <Unknown index="145" dependencies=""/>
      <Unknown index="146" dependencies=""/>
      <Unknown index="147" dependencies=""/>
      <Unknown index="148" dependencies=""/>
      <Unknown index="149" dependencies=""/>
      <Unknown index="150" dependencies=""/>
      <Unknown index="151" dependencies=""/>
      <Unknown index="152" dependencies=""/>
      <Unknown index="153" dependencies=""/>
      <Unknown index="154" dependencies=""/>
      <Unknown index="155" dependencies=""/>
      <Unknown index="156" dependencies=""/>
      <Unknown index="157" dependencies=""/>
      <Unknown index="158" dependencies=""/>
      <Unknown index="159" dependencies=""/>
      <Unknown index="160" dependencies=""/>
      <Unknown index="161" dependencies=""/>
      <Unknown index="162" dependencies=""/>
      <Unknown index="163" dependencies=""/>
      <Unknown index="164" dependencies=""/>
      <Unknown index="165" dependencies=""/>
      <Unknown index="166" dependencies=""/>
      <Unknown index="167" dependencies=""/>
      <Unknown index="168" dependencies=""/>
      <Unknown index="169" dependencies=""/>
      <Unknown index="170" dependencies=""/>
      <Unknown index="171" dependencies=""/>
      <Unknown index="172" dependencies=""/>
      <Unknown index="173" dependencies=""/>
      <Unknown index="174" dependencies=""/>
      <Unknown index="175" dependencies=""/>
      <Unknown index="176" dependencies=""/>
      <Unknown index="177" dependencies=""/>
      <Unknown index="178" dependencies=""/>
      <Unknown index="179" dependencies=""/>
      <Unknown index="180" dependencies=""/>
      <Unknown index="181" dependencies=""/>
      <Unknown index="182" dependencies=""/>
      <Unknown index="183" dependencies=""/>
      <Unknown index="184" dependencies=""/>
      <Unknown index="185" dependencies=""/>
      <Unknown index="186" dependencies=""/>
      <Unknown index="187" dependencies=""/>
      <Unknown index="188" dependencies=""/>
      <Unknown index="189" dependencies=""/>
      <Unknown index="190" dependencies=""/>
      <Unknown index="191" dependencies=""/>
      <Unknown index="192" dependencies=""/>
      <Unknown index="193" dependencies=""/>
      <Unknown index="194" dependencies=""/>
      <Unknown index="195" dependencies=""/>
      <Unknown index="196" dependencies=""/>
      <Unknown index="197" dependencies=""/>
      <Unknown index="198" dependencies=""/>
      <Unknown index="199" dependencies=""/>
      <Unknown index="200" dependencies=""/>
      <Unknown index="201" dependencies=""/>
      <Unknown index="202" dependencies=""/>
      <Unknown index="203" dependencies=""/>
      <Unknown index="204" dependencies=""/>
      <Unknown index="205" dependencies=""/>
      <Unknown index="206" dependencies=""/>
      <Unknown index="207" dependencies=""/>
      <Unknown index="208" dependencies=""/>
      <Unknown index="209" dependencies=""/>
      <Unknown index="210" dependencies=""/>
      <Unknown index="211" dependencies=""/>
      <Unknown index="212" dependencies=""/>
      <Unknown index="213" dependencies=""/>
      <Unknown index="214" dependencies=""/>
      <Unknown index="215" dependencies=""/>
      <Unknown index="216" dependencies=""/>
      <Unknown index="217" dependencies=""/>
      <Unknown index="218" dependencies=""/>
      <Unknown index="219" dependencies=""/>
      <Unknown index="228" dependencies=""/>
      <Unknown index="229" dependencies=""/>
      <Unknown index="230" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="40" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="41" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="42" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="43" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="44" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="45" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="46" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="47" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="48" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="49" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="50" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="51" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="52" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="53" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="54" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="55" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="56" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="57" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="58" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="59" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="60" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="61" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="62" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="63" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="64" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="65" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="66" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="67" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="68" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="69" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="70" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="71" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="72" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="73" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="74" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="75" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="76" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="77" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="78" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="79" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="80" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="81" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="82" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="83" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="84" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="85" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="86" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="87" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="88" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="89" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="90" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="91" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="92" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="93" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="94" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="95" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="96" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="97" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="98" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="99" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="100" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="101" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="102" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="103" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="104" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="105" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="106" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="107" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="108" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="109" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="110" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="111" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="112" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="113" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="114" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="115" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="116" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="117" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="118" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="119" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="120" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="121" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="122" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="123" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="124" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="125" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="126" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="127" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="128" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="129" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="130" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="131" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="132" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="133" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="134" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="135" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="136" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="137" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="138" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="139" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="140" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="141" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="142" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="143" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="144" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="145" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="146" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="147" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="148" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="149" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="150" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="151" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="152" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="153" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="154" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="155" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="156" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="157" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="158" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="159" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="160" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="161" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="162" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="163" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="164" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="165" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="166" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="167" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="168" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="169" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="170" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="171" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="172" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="173" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="174" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="175" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="176" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="177" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="178" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="179" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="180" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="181" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="182" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="183" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="184" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="185" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="186" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="187" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="188" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="189" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="190" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="191" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="192" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="193" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="194" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="195" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="196" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="197" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="198" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="199" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="200" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="201" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="202" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="203" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="204" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="205" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="206" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="207" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="208" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="209" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="210" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="211" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="212" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="213" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="214" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="215" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="216" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="217" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="218" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="219" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="228" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="229" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
      <Unknown index="230" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 220 221 231"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
