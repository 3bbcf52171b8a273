<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="ImpedancePlant" guid="{d3652cd8-cc69-5c65-8f83-34e45fbb1a47}" description="Robot of eq. (11), 1 DOF: Lambda x'' + mu x' + F_g = F_tau + F_ext with constant Lambda, mu; inputs held over each communication step and integrated exactly (matrix exponential); optionally with Coulomb friction and a wall whose contact force F_env is an output (then RK4 sub-steps)" author="The tank-impedance developers" version="0.1.0" copyright="Copyright (c) 2026 The tank-impedance developers" license="MIT OR Apache-2.0" generationTool="tank-impedance 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="ImpedancePlant" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Calls that return fmi2Error or fmi2Fatal, and why"/>
    <Category name="logStatusWarning" description="Calls that return fmi2Warning or fmi2Discard, and why"/>
    <Category name="logEvents" description="Lifecycle: instantiation, initialization, reset, state save and restore"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="100.0" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="Lambda" valueReference="0" description="Inertia, SPD" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="-1000000000000000.0" max="1000000000000000.0" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu" valueReference="1" description="Damping / Coriolis matrix" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="-1000000000000000.0" max="1000000000000000.0" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="x0" valueReference="2" description="Initial position" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="v0" valueReference="3" description="Initial velocity" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_tau" valueReference="4" description="Actuator force" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_ext" valueReference="5" description="External force" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_g" valueReference="6" description="Gravity force" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="x" valueReference="7" description="Position" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="v" valueReference="8" description="Velocity" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="a" valueReference="9" description="Acceleration under the current inputs" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="F_c" valueReference="10" description="Coulomb friction F_c tanh(v / v_s) on every axis (0: none); with it or a wall the plant is integrated by RK4 sub-steps of at most 0.1 ms" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="v_s" valueReference="11" description="Velocity below which the Coulomb friction is smoothed" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="1e-9" max="1000000000000000.0" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="wall_x" valueReference="12" description="Position of a one-sided wall on every axis: in contact while x &gt; wall_x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wall_K" valueReference="13" description="Wall stiffness (0: no wall); the wall pushes with max(0, wall_K (x - wall_x) + wall_D v) and never pulls" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wall_D" valueReference="14" description="Wall damping" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_env" valueReference="15" description="Contact force of the wall on the robot" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F_sensed" valueReference="16" description="What a force sensor measures, F_ext + F_env: connect it to the controller's F_ext (with force_sensing = continuous when there is a wall)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="8" dependencies=""/>
      <Unknown index="9" dependencies=""/>
      <Unknown index="10" dependencies="5 6 7"/>
      <Unknown index="16" dependencies=""/>
      <Unknown index="17" dependencies="6"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="8" dependencies="1 2 3 4 11 12 13 14 15"/>
      <Unknown index="9" dependencies="1 2 3 4 11 12 13 14 15"/>
      <Unknown index="10" dependencies="1 2 3 4 5 6 7 11 12 13 14 15"/>
      <Unknown index="16" dependencies="1 2 3 4 11 12 13 14 15"/>
      <Unknown index="17" dependencies="1 2 3 4 6 11 12 13 14 15"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
