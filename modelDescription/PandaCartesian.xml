<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="PandaCartesian" guid="{4afc4d52-1a17-5799-80f8-03c65c5021e5}" description="The Franka Emika Panda seen from its flange (translation, N = 3): a Cartesian force F at the flange is applied as tau = J^T F plus null-space joint damping and the null-space part of gravity, through the dynamically consistent projector I - J^T J_bar^T. Outputs Khatib's operational-space quantities of the arm without the payload, Lambda_p = (J M^-1 J^T)^-1, mu_p, F_g_p, to connect to a Cartesian controller's Lambda_m, mu_m, F_g. RK4 sub-steps of at most `substep` (0.5 ms by default)" author="The tank-impedance developers" version="0.1.0" copyright="Copyright (c) 2026 The tank-impedance developers" license="MIT OR Apache-2.0" generationTool="tank-impedance 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="PandaCartesian" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit/>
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
    <ScalarVariable name="friction[1]" valueReference="14" description="Viscous joint friction: a torque -friction q' that the outputs Lambda_p, mu_p and F_g_p do not know (axis 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="friction[2]" valueReference="15" description="Viscous joint friction: a torque -friction q' that the outputs Lambda_p, mu_p and F_g_p do not know (axis 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="friction[3]" valueReference="16" description="Viscous joint friction: a torque -friction q' that the outputs Lambda_p, mu_p and F_g_p do not know (axis 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="friction[4]" valueReference="17" description="Viscous joint friction: a torque -friction q' that the outputs Lambda_p, mu_p and F_g_p do not know (axis 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="friction[5]" valueReference="18" description="Viscous joint friction: a torque -friction q' that the outputs Lambda_p, mu_p and F_g_p do not know (axis 5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="friction[6]" valueReference="19" description="Viscous joint friction: a torque -friction q' that the outputs Lambda_p, mu_p and F_g_p do not know (axis 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="friction[7]" valueReference="20" description="Viscous joint friction: a torque -friction q' that the outputs Lambda_p, mu_p and F_g_p do not know (axis 7)" causality="parameter" variability="fixed" initial="exact">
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
    <ScalarVariable name="payload" valueReference="24" description="A point mass at the flange that the outputs Lambda_p, mu_p and F_g_p do not know: it changes the arm, not what a controller is told" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_ns" valueReference="25" description="Null-space joint damping: -D_ns q' projected into the null space of the flange's translation, so that the redundant joints come to rest without a force at the flange" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0.0" max="1000000000000000.0" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="F[1]" valueReference="26" description="Cartesian force at the flange, base frame (a controller's F_tau) (axis 1)" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F[2]" valueReference="27" description="Cartesian force at the flange, base frame (a controller's F_tau) (axis 2)" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F[3]" valueReference="28" description="Cartesian force at the flange, base frame (a controller's F_tau) (axis 3)" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_ext[1]" valueReference="29" description="External force at the flange, base frame (as a wrist sensor measures it: connect it to the controller's F_ext too) (axis 1)" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_ext[2]" valueReference="30" description="External force at the flange, base frame (as a wrist sensor measures it: connect it to the controller's F_ext too) (axis 2)" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_ext[3]" valueReference="31" description="External force at the flange, base frame (as a wrist sensor measures it: connect it to the controller's F_ext too) (axis 3)" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p[1]" valueReference="32" description="Flange (panda_link8) position in the base frame (to the controller's x) (axis 1)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="p[2]" valueReference="33" description="Flange (panda_link8) position in the base frame (to the controller's x) (axis 2)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="p[3]" valueReference="34" description="Flange (panda_link8) position in the base frame (to the controller's x) (axis 3)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="dp[1]" valueReference="35" description="Flange velocity (to the controller's v) (axis 1)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="dp[2]" valueReference="36" description="Flange velocity (to the controller's v) (axis 2)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="dp[3]" valueReference="37" description="Flange velocity (to the controller's v) (axis 3)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_p[1,1]" valueReference="38" description="Operational-space inertia (J M^-1 J^T)^-1 (to the controller's Lambda_m) (row 1, column 1)" causality="output" variability="continuous">
      <Real unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_p[1,2]" valueReference="39" description="Operational-space inertia (J M^-1 J^T)^-1 (to the controller's Lambda_m) (row 1, column 2)" causality="output" variability="continuous">
      <Real unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_p[1,3]" valueReference="40" description="Operational-space inertia (J M^-1 J^T)^-1 (to the controller's Lambda_m) (row 1, column 3)" causality="output" variability="continuous">
      <Real unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_p[2,1]" valueReference="41" description="Operational-space inertia (J M^-1 J^T)^-1 (to the controller's Lambda_m) (row 2, column 1)" causality="output" variability="continuous">
      <Real unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_p[2,2]" valueReference="42" description="Operational-space inertia (J M^-1 J^T)^-1 (to the controller's Lambda_m) (row 2, column 2)" causality="output" variability="continuous">
      <Real unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_p[2,3]" valueReference="43" description="Operational-space inertia (J M^-1 J^T)^-1 (to the controller's Lambda_m) (row 2, column 3)" causality="output" variability="continuous">
      <Real unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_p[3,1]" valueReference="44" description="Operational-space inertia (J M^-1 J^T)^-1 (to the controller's Lambda_m) (row 3, column 1)" causality="output" variability="continuous">
      <Real unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_p[3,2]" valueReference="45" description="Operational-space inertia (J M^-1 J^T)^-1 (to the controller's Lambda_m) (row 3, column 2)" causality="output" variability="continuous">
      <Real unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_p[3,3]" valueReference="46" description="Operational-space inertia (J M^-1 J^T)^-1 (to the controller's Lambda_m) (row 3, column 3)" causality="output" variability="continuous">
      <Real unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="mu_p[1,1]" valueReference="47" description="Operational-space Coriolis matrix J_bar^T C J_bar - Lambda_p J' J_bar (to the controller's mu_m) (row 1, column 1)" causality="output" variability="continuous">
      <Real unit="N.s/m"/>
    </ScalarVariable>
    <ScalarVariable name="mu_p[1,2]" valueReference="48" description="Operational-space Coriolis matrix J_bar^T C J_bar - Lambda_p J' J_bar (to the controller's mu_m) (row 1, column 2)" causality="output" variability="continuous">
      <Real unit="N.s/m"/>
    </ScalarVariable>
    <ScalarVariable name="mu_p[1,3]" valueReference="49" description="Operational-space Coriolis matrix J_bar^T C J_bar - Lambda_p J' J_bar (to the controller's mu_m) (row 1, column 3)" causality="output" variability="continuous">
      <Real unit="N.s/m"/>
    </ScalarVariable>
    <ScalarVariable name="mu_p[2,1]" valueReference="50" description="Operational-space Coriolis matrix J_bar^T C J_bar - Lambda_p J' J_bar (to the controller's mu_m) (row 2, column 1)" causality="output" variability="continuous">
      <Real unit="N.s/m"/>
    </ScalarVariable>
    <ScalarVariable name="mu_p[2,2]" valueReference="51" description="Operational-space Coriolis matrix J_bar^T C J_bar - Lambda_p J' J_bar (to the controller's mu_m) (row 2, column 2)" causality="output" variability="continuous">
      <Real unit="N.s/m"/>
    </ScalarVariable>
    <ScalarVariable name="mu_p[2,3]" valueReference="52" description="Operational-space Coriolis matrix J_bar^T C J_bar - Lambda_p J' J_bar (to the controller's mu_m) (row 2, column 3)" causality="output" variability="continuous">
      <Real unit="N.s/m"/>
    </ScalarVariable>
    <ScalarVariable name="mu_p[3,1]" valueReference="53" description="Operational-space Coriolis matrix J_bar^T C J_bar - Lambda_p J' J_bar (to the controller's mu_m) (row 3, column 1)" causality="output" variability="continuous">
      <Real unit="N.s/m"/>
    </ScalarVariable>
    <ScalarVariable name="mu_p[3,2]" valueReference="54" description="Operational-space Coriolis matrix J_bar^T C J_bar - Lambda_p J' J_bar (to the controller's mu_m) (row 3, column 2)" causality="output" variability="continuous">
      <Real unit="N.s/m"/>
    </ScalarVariable>
    <ScalarVariable name="mu_p[3,3]" valueReference="55" description="Operational-space Coriolis matrix J_bar^T C J_bar - Lambda_p J' J_bar (to the controller's mu_m) (row 3, column 3)" causality="output" variability="continuous">
      <Real unit="N.s/m"/>
    </ScalarVariable>
    <ScalarVariable name="F_g_p[1]" valueReference="56" description="Operational-space gravity J_bar^T g (to the controller's F_g) (axis 1)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F_g_p[2]" valueReference="57" description="Operational-space gravity J_bar^T g (to the controller's F_g) (axis 2)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F_g_p[3]" valueReference="58" description="Operational-space gravity J_bar^T g (to the controller's F_g) (axis 3)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="q[1]" valueReference="59" description="Joint angle (axis 1)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q[2]" valueReference="60" description="Joint angle (axis 2)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q[3]" valueReference="61" description="Joint angle (axis 3)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q[4]" valueReference="62" description="Joint angle (axis 4)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q[5]" valueReference="63" description="Joint angle (axis 5)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q[6]" valueReference="64" description="Joint angle (axis 6)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q[7]" valueReference="65" description="Joint angle (axis 7)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="dq[1]" valueReference="66" description="Joint velocity (axis 1)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="dq[2]" valueReference="67" description="Joint velocity (axis 2)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="dq[3]" valueReference="68" description="Joint velocity (axis 3)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="dq[4]" valueReference="69" description="Joint velocity (axis 4)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="dq[5]" valueReference="70" description="Joint velocity (axis 5)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="dq[6]" valueReference="71" description="Joint velocity (axis 6)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="dq[7]" valueReference="72" description="Joint velocity (axis 7)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="E" valueReference="73" description="Kinetic plus potential energy of the arm (with its payload)" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="W_port" valueReference="74" description="Work of the joint torques (J^T (F + F_ext), the null-space damping and gravity compensation) since the start" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="E_friction" valueReference="75" description="Energy the joint friction took since the start" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy_residual" valueReference="76" description="E - E(0) - W_port + E_friction: the integration's energy error (under 1e-6 J over 10 s at the default substep; docs/panda.md)" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="table.height" valueReference="77" description="Height of a frictionless table under the flange, base frame: it pushes the flange up with table.stiffness (table.height - p[3]) while p[3] &lt; table.height" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="table.stiffness" valueReference="78" description="Stiffness of the table's contact (0: no table; a table under a compliant tool is 1e3-1e4 N/m, at most 1e6). Its force acts inside every RK4 sub-step" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_contact[1]" valueReference="79" description="The table's force on the flange, base frame (what a wrist sensor measures: connect it to the controller's F_ext) (axis 1)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F_contact[2]" valueReference="80" description="The table's force on the flange, base frame (what a wrist sensor measures: connect it to the controller's F_ext) (axis 2)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F_contact[3]" valueReference="81" description="The table's force on the flange, base frame (what a wrist sensor measures: connect it to the controller's F_ext) (axis 3)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="substep" valueReference="82" description="Longest RK4 sub-step of the arm's integration: each step is cut into equal sub-steps of at most this, shorter near a stiff table (0.0001 s: the reference integrator; docs/panda.md gives the error per sub-step)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-5" max="0.001" start="0.0005"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="33" dependencies=""/>
      <Unknown index="34" dependencies=""/>
      <Unknown index="35" dependencies=""/>
      <Unknown index="36" dependencies=""/>
      <Unknown index="37" dependencies=""/>
      <Unknown index="38" dependencies=""/>
      <Unknown index="39" dependencies=""/>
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
      <Unknown index="80" dependencies=""/>
      <Unknown index="81" dependencies=""/>
      <Unknown index="82" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="33" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 78 79 83"/>
      <Unknown index="34" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 78 79 83"/>
      <Unknown index="35" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 78 79 83"/>
      <Unknown index="36" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 78 79 83"/>
      <Unknown index="37" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 78 79 83"/>
      <Unknown index="38" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 78 79 83"/>
      <Unknown index="39" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 78 79 83"/>
      <Unknown index="40" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 78 79 83"/>
      <Unknown index="41" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 78 79 83"/>
      <Unknown index="42" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 78 79 83"/>
      <Unknown index="43" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 78 79 83"/>
      <Unknown index="44" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 78 79 83"/>
      <Unknown index="45" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 78 79 83"/>
      <Unknown index="46" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 78 79 83"/>
      <Unknown index="47" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 78 79 83"/>
      <Unknown index="48" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 78 79 83"/>
      <Unknown index="49" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 78 79 83"/>
      <Unknown index="50" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 78 79 83"/>
      <Unknown index="51" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 78 79 83"/>
      <Unknown index="52" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 78 79 83"/>
      <Unknown index="53" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 78 79 83"/>
      <Unknown index="54" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 78 79 83"/>
      <Unknown index="55" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 78 79 83"/>
      <Unknown index="56" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 78 79 83"/>
      <Unknown index="57" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 78 79 83"/>
      <Unknown index="58" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 78 79 83"/>
      <Unknown index="59" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 78 79 83"/>
      <Unknown index="60" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 78 79 83"/>
      <Unknown index="61" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 78 79 83"/>
      <Unknown index="62" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 78 79 83"/>
      <Unknown index="63" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 78 79 83"/>
      <Unknown index="64" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 78 79 83"/>
      <Unknown index="65" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 78 79 83"/>
      <Unknown index="66" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 78 79 83"/>
      <Unknown index="67" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 78 79 83"/>
      <Unknown index="68" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 78 79 83"/>
      <Unknown index="69" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 78 79 83"/>
      <Unknown index="70" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 78 79 83"/>
      <Unknown index="71" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 78 79 83"/>
      <Unknown index="72" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 78 79 83"/>
      <Unknown index="73" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 78 79 83"/>
      <Unknown index="74" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 78 79 83"/>
      <Unknown index="75" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 78 79 83"/>
      <Unknown index="76" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 78 79 83"/>
      <Unknown index="77" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 78 79 83"/>
      <Unknown index="80" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 78 79 83"/>
      <Unknown index="81" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 78 79 83"/>
      <Unknown index="82" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 78 79 83"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
