<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="ImpedancePlant3" instantiationToken="{285ffdd5-5178-5db8-8644-b26f651d98c6}" description="Robot of eq. (11), 3 DOF: Lambda x'' + mu x' + F_g = F_tau + F_ext with constant Lambda, mu; inputs held over each communication step and integrated exactly (matrix exponential); optionally with Coulomb friction and a wall whose contact force F_env is an output (then RK4 sub-steps)" author="The tank-impedance developers" version="0.1.0" copyright="Copyright (c) 2026 The tank-impedance developers" license="MIT OR Apache-2.0" generationTool="tank-impedance 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="ImpedancePlant3" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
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
    <Float64Type name="Time" unit="s"/>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Calls that return fmi3Error or fmi3Fatal, and why"/>
    <Category name="logStatusWarning" description="Calls that return fmi3Warning or fmi3Discard, and why"/>
    <Category name="logEvents" description="Lifecycle: instantiation, initialization, reset, state save and restore"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="100.0" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous" declaredType="Time"/>
    <Float64 name="Lambda" valueReference="1" description="Inertia, SPD" causality="parameter" variability="fixed" initial="exact" declaredType="Mass" min="-1000000000000000.0" max="1000000000000000.0" start="10.0 0.0 0.0 0.0 10.0 0.0 0.0 0.0 10.0">
      <Dimension start="3"/>
      <Dimension start="3"/>
    </Float64>
    <Float64 name="mu" valueReference="2" description="Damping / Coriolis matrix" causality="parameter" variability="fixed" initial="exact" declaredType="Damping" min="-1000000000000000.0" max="1000000000000000.0" start="0.05 0.0 0.0 0.0 0.05 0.0 0.0 0.0 0.05">
      <Dimension start="3"/>
      <Dimension start="3"/>
    </Float64>
    <Float64 name="x0" valueReference="3" description="Initial position" causality="parameter" variability="fixed" initial="exact" declaredType="Position" min="-1000000000000000.0" max="1000000000000000.0" start="0.0 0.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="v0" valueReference="4" description="Initial velocity" causality="parameter" variability="fixed" initial="exact" declaredType="Velocity" min="-1000000000000000.0" max="1000000000000000.0" start="0.0 0.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="F_tau" valueReference="5" description="Actuator force" causality="input" variability="continuous" declaredType="Force" min="-1000000000000000.0" max="1000000000000000.0" start="0.0 0.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="F_ext" valueReference="6" description="External force" causality="input" variability="continuous" declaredType="Force" min="-1000000000000000.0" max="1000000000000000.0" start="0.0 0.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="F_g" valueReference="7" description="Gravity force" causality="input" variability="continuous" declaredType="Force" min="-1000000000000000.0" max="1000000000000000.0" start="0.0 0.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="x" valueReference="8" description="Position" causality="output" variability="continuous" declaredType="Position">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="v" valueReference="9" description="Velocity" causality="output" variability="continuous" declaredType="Velocity">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="a" valueReference="10" description="Acceleration under the current inputs" causality="output" variability="continuous" declaredType="Acceleration">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="F_c" valueReference="11" description="Coulomb friction F_c tanh(v / v_s) on every axis (0: none); with it or a wall the plant is integrated by RK4 sub-steps of at most 0.1 ms" causality="parameter" variability="fixed" initial="exact" declaredType="Force" min="0.0" max="1000000000000000.0" start="0.0"/>
    <Float64 name="v_s" valueReference="12" description="Velocity below which the Coulomb friction is smoothed" causality="parameter" variability="fixed" initial="exact" declaredType="Velocity" min="1e-9" max="1000000000000000.0" start="0.001"/>
    <Float64 name="wall_x" valueReference="13" description="Position of a one-sided wall on every axis: in contact while x &gt; wall_x" causality="parameter" variability="fixed" initial="exact" declaredType="Position" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    <Float64 name="wall_K" valueReference="14" description="Wall stiffness (0: no wall); the wall pushes with max(0, wall_K (x - wall_x) + wall_D v) and never pulls" causality="parameter" variability="fixed" initial="exact" declaredType="Stiffness" min="0.0" max="1000000000000000.0" start="0.0"/>
    <Float64 name="wall_D" valueReference="15" description="Wall damping" causality="parameter" variability="fixed" initial="exact" declaredType="Damping" min="0.0" max="1000000000000000.0" start="0.0"/>
    <Float64 name="F_env" valueReference="16" description="Contact force of the wall on the robot" causality="output" variability="continuous" declaredType="Force">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="F_sensed" valueReference="17" description="What a force sensor measures, F_ext + F_env: connect it to the controller's F_ext (with force_sensing = continuous when there is a wall)" causality="output" variability="continuous" declaredType="Force">
      <Dimension start="3"/>
    </Float64>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="8" dependencies=""/>
    <Output valueReference="9" dependencies=""/>
    <Output valueReference="10" dependencies="5 6 7"/>
    <Output valueReference="16" dependencies=""/>
    <Output valueReference="17" dependencies="6"/>
    <InitialUnknown valueReference="8" dependencies="1 2 3 4 11 12 13 14 15"/>
    <InitialUnknown valueReference="9" dependencies="1 2 3 4 11 12 13 14 15"/>
    <InitialUnknown valueReference="10" dependencies="1 2 3 4 5 6 7 11 12 13 14 15"/>
    <InitialUnknown valueReference="16" dependencies="1 2 3 4 11 12 13 14 15"/>
    <InitialUnknown valueReference="17" dependencies="1 2 3 4 6 11 12 13 14 15"/>
  </ModelStructure>
</fmiModelDescription>
