<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="NullModel" instantiationToken="{1014c452-9055-5cf4-af26-502b64067cb7}" description="Does nothing: 16 inputs, 16 outputs held at 0 (a baseline for measuring a master's own cost per step)" author="The tank-impedance developers" version="0.1.0" copyright="Copyright (c) 2026 The tank-impedance developers" license="MIT OR Apache-2.0" generationTool="tank-impedance 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="NullModel" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="Time" unit="s"/>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Calls that return fmi3Error or fmi3Fatal, and why"/>
    <Category name="logStatusWarning" description="Calls that return fmi3Warning or fmi3Discard, and why"/>
    <Category name="logEvents" description="Lifecycle: instantiation, initialization, reset, state save and restore"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="1.0" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous" declaredType="Time"/>
    <Float64 name="u" valueReference="1" description="Ignored input" causality="input" variability="continuous" min="-1000000000000000.0" max="1000000000000000.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="16"/>
    </Float64>
    <Float64 name="y" valueReference="2" description="Always 0" causality="output" variability="continuous">
      <Dimension start="16"/>
    </Float64>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="2" dependencies=""/>
    <InitialUnknown valueReference="2" dependencies=""/>
  </ModelStructure>
</fmiModelDescription>
