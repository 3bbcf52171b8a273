<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="PandaCartesian" instantiationToken="{f40572b9-fb08-5aad-bea2-7886fbd689c6}" description="The Franka Emika Panda seen from its flange (translation, N = 3): a Cartesian force F at the flange is applied as tau = J^T F plus null-space joint damping and the null-space part of gravity, through the dynamically consistent projector I - J^T J_bar^T. Outputs Khatib's operational-space quantities of the arm without the payload, Lambda_p = (J M^-1 J^T)^-1, mu_p, F_g_p, to connect to a Cartesian controller's Lambda_m, mu_m, F_g. RK4 sub-steps of at most `substep` (0.5 ms by default)" author="The tank-impedance developers" version="0.1.0" copyright="Copyright (c) 2026 The tank-impedance developers" license="MIT OR Apache-2.0" generationTool="tank-impedance 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="PandaCartesian" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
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
  <TypeDefinitions>
    <Float64Type name="Position" unit="m"/>
    <Float64Type name="Velocity" unit="m/s"/>
    <Float64Type name="Acceleration" unit="m/s2"/>
    <Float64Type name="Mass" unit="kg"/>
    <Float64Type name="Force" unit="N"/>
    <Float64Type name="Damping" unit="N.s/m"/>
    <Float64Type name="Stiffness" unit="N/m"/>
    <Float64Type name="Energy" unit="J"/>
    <Float64Type name="Time" unit="s"/>
    <Float64Type name="AngularVelocity" unit="rad/s"/>
    <Float64Type name="Angle" unit="rad"/>
    <Float64Type name="RotationalDamping" unit="N.m.s/rad"/>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Calls that return fmi3Error or fmi3Fatal, and why"/>
    <Category name="logStatusWarning" description="Calls that return fmi3Warning or fmi3Discard, and why"/>
    <Category name="logEvents" description="Lifecycle: instantiation, initialization, reset, state save and restore"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="10.0" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous" declaredType="Time"/>
    <Float64 name="q0" valueReference="1" description="Initial joint angle (default: the ready pose)" causality="parameter" variability="fixed" initial="exact" declaredType="Angle" min="-1000000000000000.0" max="1000000000000000.0" start="0.0 -0.7853981633974483 0.0 -2.356194490192345 0.0 1.5707963267948966 0.7853981633974483">
      <Dimension start="7"/>
    </Float64>
    <Float64 name="dq0" valueReference="2" description="Initial joint velocity" causality="parameter" variability="fixed" initial="exact" declaredType="AngularVelocity" min="-1000000000000000.0" max="1000000000000000.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="7"/>
    </Float64>
    <Float64 name="friction" valueReference="3" description="Viscous joint friction: a torque -friction q' that the outputs Lambda_p, mu_p and F_g_p do not know" causality="parameter" variability="fixed" initial="exact" declaredType="RotationalDamping" min="0.0" max="1000000000000000.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="7"/>
    </Float64>
    <Float64 name="gravity" valueReference="4" description="Gravity in the base frame" causality="parameter" variability="fixed" initial="exact" declaredType="Acceleration" min="-1000000000000000.0" max="1000000000000000.0" start="0.0 0.0 -9.81">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="payload" valueReference="5" description="A point mass at the flange that the outputs Lambda_p, mu_p and F_g_p do not know: it changes the arm, not what a controller is told" causality="parameter" variability="fixed" initial="exact" declaredType="Mass" min="0.0" max="1000000000000000.0" start="0.0"/>
    <Float64 name="D_ns" valueReference="6" description="Null-space joint damping: -D_ns q' projected into the null space of the flange's translation, so that the redundant joints come to rest without a force at the flange" causality="parameter" variability="fixed" initial="exact" declaredType="RotationalDamping" min="0.0" max="1000000000000000.0" start="2.0"/>
    <Float64 name="F" valueReference="7" description="Cartesian force at the flange, base frame (a controller's F_tau)" causality="input" variability="continuous" declaredType="Force" min="-1000000000000000.0" max="1000000000000000.0" start="0.0 0.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="F_ext" valueReference="8" description="External force at the flange, base frame (as a wrist sensor measures it: connect it to the controller's F_ext too)" causality="input" variability="continuous" declaredType="Force" min="-1000000000000000.0" max="1000000000000000.0" start="0.0 0.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="p" valueReference="9" description="Flange (panda_link8) position in the base frame (to the controller's x)" causality="output" variability="continuous" declaredType="Position">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="dp" valueReference="10" description="Flange velocity (to the controller's v)" causality="output" variability="continuous" declaredType="Velocity">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="Lambda_p" valueReference="11" description="Operational-space inertia (J M^-1 J^T)^-1 (to the controller's Lambda_m)" causality="output" variability="continuous" declaredType="Mass">
      <Dimension start="3"/>
      <Dimension start="3"/>
    </Float64>
    <Float64 name="mu_p" valueReference="12" description="Operational-space Coriolis matrix J_bar^T C J_bar - Lambda_p J' J_bar (to the controller's mu_m)" causality="output" variability="continuous" declaredType="Damping">
      <Dimension start="3"/>
      <Dimension start="3"/>
    </Float64>
    <Float64 name="F_g_p" valueReference="13" description="Operational-space gravity J_bar^T g (to the controller's F_g)" causality="output" variability="continuous" declaredType="Force">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="q" valueReference="14" description="Joint angle" causality="output" variability="continuous" declaredType="Angle">
      <Dimension start="7"/>
    </Float64>
    <Float64 name="dq" valueReference="15" description="Joint velocity" causality="output" variability="continuous" declaredType="AngularVelocity">
      <Dimension start="7"/>
    </Float64>
    <Float64 name="E" valueReference="16" description="Kinetic plus potential energy of the arm (with its payload)" causality="output" variability="continuous" declaredType="Energy"/>
    <Float64 name="W_port" valueReference="17" description="Work of the joint torques (J^T (F + F_ext), the null-space damping and gravity compensation) since the start" causality="output" variability="continuous" declaredType="Energy"/>
    <Float64 name="E_friction" valueReference="18" description="Energy the joint friction took since the start" causality="output" variability="continuous" declaredType="Energy"/>
    <Float64 name="energy_residual" valueReference="19" description="E - E(0) - W_port + E_friction: the integration's energy error (under 1e-6 J over 10 s at the default substep; docs/panda.md)" causality="output" variability="continuous" declaredType="Energy"/>
    <Float64 name="table.height" valueReference="20" description="Height of a frictionless table under the flange, base frame: it pushes the flange up with table.stiffness (table.height - p[3]) while p[3] &lt; table.height" causality="parameter" variability="fixed" initial="exact" declaredType="Position" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    <Float64 name="table.stiffness" valueReference="21" description="Stiffness of the table's contact (0: no table; a table under a compliant tool is 1e3-1e4 N/m, at most 1e6). Its force acts inside every RK4 sub-step" causality="parameter" variability="fixed" initial="exact" declaredType="Stiffness" min="0.0" max="1000000.0" start="0.0"/>
    <Float64 name="F_contact" valueReference="22" description="The table's force on the flange, base frame (what a wrist sensor measures: connect it to the controller's F_ext)" causality="output" variability="continuous" declaredType="Force">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="substep" valueReference="23" description="Longest RK4 sub-step of the arm's integration: each step is cut into equal sub-steps of at most this, shorter near a stiff table (0.0001 s: the reference integrator; docs/panda.md gives the error per sub-step)" causality="parameter" variability="fixed" initial="exact" declaredType="Time" min="1e-5" max="0.001" start="0.0005"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="9" dependencies=""/>
    <Output valueReference="10" dependencies=""/>
    <Output valueReference="11" dependencies=""/>
    <Output valueReference="12" dependencies=""/>
    <Output valueReference="13" dependencies=""/>
    <Output valueReference="14" dependencies=""/>
    <Output valueReference="15" dependencies=""/>
    <Output valueReference="16" dependencies=""/>
    <Output valueReference="17" dependencies=""/>
    <Output valueReference="18" dependencies=""/>
    <Output valueReference="19" dependencies=""/>
    <Output valueReference="22" dependencies=""/>
    <InitialUnknown valueReference="9" dependencies="1 2 3 4 5 6 20 21 23"/>
    <InitialUnknown valueReference="10" dependencies="1 2 3 4 5 6 20 21 23"/>
    <InitialUnknown valueReference="11" dependencies="1 2 3 4 5 6 20 21 23"/>
    <InitialUnknown valueReference="12" dependencies="1 2 3 4 5 6 20 21 23"/>
    <InitialUnknown valueReference="13" dependencies="1 2 3 4 5 6 20 21 23"/>
    <InitialUnknown valueReference="14" dependencies="1 2 3 4 5 6 20 21 23"/>
    <InitialUnknown valueReference="15" dependencies="1 2 3 4 5 6 20 21 23"/>
    <InitialUnknown valueReference="16" dependencies="1 2 3 4 5 6 20 21 23"/>
    <InitialUnknown valueReference="17" dependencies="1 2 3 4 5 6 20 21 23"/>
    <InitialUnknown valueReference="18" dependencies="1 2 3 4 5 6 20 21 23"/>
    <InitialUnknown valueReference="19" dependencies="1 2 3 4 5 6 20 21 23"/>
    <InitialUnknown valueReference="22" dependencies="1 2 3 4 5 6 20 21 23"/>
  </ModelStructure>
</fmiModelDescription>
