<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="NullModel" guid="{26448210-e01d-5abe-a9aa-ae010f09525e}" description="Does nothing: 16 inputs, 16 outputs held at 0 (a baseline for measuring a master's own cost per step)" author="The tank-impedance developers" version="0.1.0" copyright="Copyright (c) 2026 The tank-impedance developers" license="MIT OR Apache-2.0" generationTool="tank-impedance 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="NullModel" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <LogCategories>
    <Category name="logStatusError" description="Calls that return fmi2Error or fmi2Fatal, and why"/>
    <Category name="logStatusWarning" description="Calls that return fmi2Warning or fmi2Discard, and why"/>
    <Category name="logEvents" description="Lifecycle: instantiation, initialization, reset, state save and restore"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="1.0" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="u[1]" valueReference="0" description="Ignored input" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="u[2]" valueReference="1" description="Ignored input" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="u[3]" valueReference="2" description="Ignored input" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="u[4]" valueReference="3" description="Ignored input" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="u[5]" valueReference="4" description="Ignored input" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="u[6]" valueReference="5" description="Ignored input" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="u[7]" valueReference="6" description="Ignored input" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="u[8]" valueReference="7" description="Ignored input" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="u[9]" valueReference="8" description="Ignored input" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="u[10]" valueReference="9" description="Ignored input" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="u[11]" valueReference="10" description="Ignored input" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="u[12]" valueReference="11" description="Ignored input" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="u[13]" valueReference="12" description="Ignored input" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="u[14]" valueReference="13" description="Ignored input" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="u[15]" valueReference="14" description="Ignored input" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="u[16]" valueReference="15" description="Ignored input" causality="input" variability="continuous">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="y[1]" valueReference="16" description="Always 0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="y[2]" valueReference="17" description="Always 0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="y[3]" valueReference="18" description="Always 0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="y[4]" valueReference="19" description="Always 0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="y[5]" valueReference="20" description="Always 0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="y[6]" valueReference="21" description="Always 0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="y[7]" valueReference="22" description="Always 0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="y[8]" valueReference="23" description="Always 0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="y[9]" valueReference="24" description="Always 0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="y[10]" valueReference="25" description="Always 0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="y[11]" valueReference="26" description="Always 0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="y[12]" valueReference="27" description="Always 0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="y[13]" valueReference="28" description="Always 0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="y[14]" valueReference="29" description="Always 0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="y[15]" valueReference="30" description="Always 0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="y[16]" valueReference="31" description="Always 0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="17" dependencies=""/>
      <Unknown index="18" dependencies=""/>
      <Unknown index="19" dependencies=""/>
      <Unknown index="20" dependencies=""/>
      <Unknown index="21" dependencies=""/>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies=""/>
      <Unknown index="28" dependencies=""/>
      <Unknown index="29" dependencies=""/>
      <Unknown index="30" dependencies=""/>
      <Unknown index="31" dependencies=""/>
      <Unknown index="32" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="17" dependencies=""/>
      <Unknown index="18" dependencies=""/>
      <Unknown index="19" dependencies=""/>
      <Unknown index="20" dependencies=""/>
      <Unknown index="21" dependencies=""/>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies=""/>
      <Unknown index="28" dependencies=""/>
      <Unknown index="29" dependencies=""/>
      <Unknown index="30" dependencies=""/>
      <Unknown index="31" dependencies=""/>
      <Unknown index="32" dependencies=""/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
