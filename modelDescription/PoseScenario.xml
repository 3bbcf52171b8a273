<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="PoseScenario" guid="{db48ffcd-3bc3-54b3-bbce-14949a0baa86}" description="The Panda's pose experiment as a source (docs/results.md): a goal pose that circles while its orientation swings, dips onto a table and jumps up at runtime; the stiffness and inertia's time-varying parts; a null-space posture that moves; a push on the flange; and the wrist sensor's reading, the push plus the table's force" author="The tank-impedance developers" version="0.1.0" copyright="Copyright (c) 2026 The tank-impedance developers" license="MIT OR Apache-2.0" generationTool="tank-impedance 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="PoseScenario" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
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
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="N.m/rad">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Calls that return fmi2Error or fmi2Fatal, and why"/>
    <Category name="logStatusWarning" description="Calls that return fmi2Warning or fmi2Discard, and why"/>
    <Category name="logEvents" description="Lifecycle: instantiation, initialization, reset, state save and restore"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="10.0" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="circle.radius" valueReference="0" description="Radius of the goal's circle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="1000000000000000.0" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="circle.omega" valueReference="1" description="Angular rate of the goal's circle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="-1000000000000000.0" max="1000000000000000.0" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="circle.ramp" valueReference="2" description="The circle and the swing are reached over this from rest (a quintic blend)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-6" max="1000000000000000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="swing.amplitude" valueReference="3" description="Amplitude of the goal orientation's swing about a vertical axis tilted toward x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="swing.omega" valueReference="4" description="Angular frequency of the swing" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="-1000000000000000.0" max="1000000000000000.0" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="K_v.translation.amplitude" valueReference="5" description="Amplitude of the translational stiffness' variable part K_v = amplitude sin(omega t) on each axis" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-1000000000000000.0" max="1000000000000000.0" start="500.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v.translation.omega" valueReference="6" description="Angular frequency of the translational stiffness' variable part K_v = amplitude sin(omega t) on each axis" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="-1000000000000000.0" max="1000000000000000.0" start="5.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v.rotation.amplitude" valueReference="7" description="Amplitude of the rotational stiffness' variable part on each axis" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="-1000000000000000.0" max="1000000000000000.0" start="25.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v.rotation.omega" valueReference="8" description="Angular frequency of the rotational stiffness' variable part on each axis" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="-1000000000000000.0" max="1000000000000000.0" start="5.0"/>
    </ScalarVariable>
    <ScalarVariable name="inertia.mass" valueReference="9" description="Translational part of Lambda_c (the controller's), which Lambda_v swings" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.0" max="1000000000000000.0" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="inertia.rotational" valueReference="10" description="Rotational part of Lambda_c" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.0" max="1000000000000000.0" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="inertia.swing" valueReference="11" description="Lambda_v = Lambda_c swing sin(omega t)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" max="0.99" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="inertia.omega" valueReference="12" description="Angular frequency of Lambda_v" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="-1000000000000000.0" max="1000000000000000.0" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="push.force" valueReference="13" description="A push on the flange along x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-1000000000000000.0" max="1000000000000000.0" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="push.time" valueReference="14" description="When the push starts" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="-1000000000000000.0" max="1000000000000000.0" start="4.7"/>
    </ScalarVariable>
    <ScalarVariable name="push.duration" valueReference="15" description="How long it lasts" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" max="1000000000000000.0" start="3.2"/>
    </ScalarVariable>
    <ScalarVariable name="press.time" valueReference="16" description="When the goal starts down onto the table" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="-1000000000000000.0" max="1000000000000000.0" start="1.95"/>
    </ScalarVariable>
    <ScalarVariable name="press.ramp" valueReference="17" description="Down and up each take this" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-6" max="1000000000000000.0" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="press.hold" valueReference="18" description="From the press's start to its way up" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" max="1000000000000000.0" start="0.88"/>
    </ScalarVariable>
    <ScalarVariable name="press.depth" valueReference="19" description="How far the goal goes down" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000000000000.0" max="1000000000000000.0" start="0.04"/>
    </ScalarVariable>
    <ScalarVariable name="goal.offset" valueReference="20" description="A new goal this much higher (a jump)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000000000000.0" max="1000000000000000.0" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="goal.time" valueReference="21" description="When the new goal comes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="-1000000000000000.0" max="1000000000000000.0" start="8.5"/>
    </ScalarVariable>
    <ScalarVariable name="posture.shift" valueReference="22" description="Joint 1's posture moves by this, over 1 s" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="posture.time" valueReference="23" description="When the posture starts to move" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="-1000000000000000.0" max="1000000000000000.0" start="5.0"/>
    </ScalarVariable>
    <ScalarVariable name="p0[1]" valueReference="24" description="The flange's start position (the ready pose's) (axis 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000000000000.0" max="1000000000000000.0" start="0.30689056659294117"/>
    </ScalarVariable>
    <ScalarVariable name="p0[2]" valueReference="25" description="The flange's start position (the ready pose's) (axis 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000000000000.0" max="1000000000000000.0" start="-6.530056065906727e-17"/>
    </ScalarVariable>
    <ScalarVariable name="p0[3]" valueReference="26" description="The flange's start position (the ready pose's) (axis 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000000000000.0" max="1000000000000000.0" start="0.5902820523028393"/>
    </ScalarVariable>
    <ScalarVariable name="R0[1,1]" valueReference="27" description="The flange's start orientation, a rotation matrix (row 1, column 1)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="0.7071067811865475"/>
    </ScalarVariable>
    <ScalarVariable name="R0[1,2]" valueReference="28" description="The flange's start orientation, a rotation matrix (row 1, column 2)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="-0.7071067811865476"/>
    </ScalarVariable>
    <ScalarVariable name="R0[1,3]" valueReference="29" description="The flange's start orientation, a rotation matrix (row 1, column 3)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="-6.123233995736766e-17"/>
    </ScalarVariable>
    <ScalarVariable name="R0[2,1]" valueReference="30" description="The flange's start orientation, a rotation matrix (row 2, column 1)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="-0.7071067811865476"/>
    </ScalarVariable>
    <ScalarVariable name="R0[2,2]" valueReference="31" description="The flange's start orientation, a rotation matrix (row 2, column 2)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="-0.7071067811865475"/>
    </ScalarVariable>
    <ScalarVariable name="R0[2,3]" valueReference="32" description="The flange's start orientation, a rotation matrix (row 2, column 3)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="-8.659560562354933e-17"/>
    </ScalarVariable>
    <ScalarVariable name="R0[3,1]" valueReference="33" description="The flange's start orientation, a rotation matrix (row 3, column 1)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="1.793453714559299e-17"/>
    </ScalarVariable>
    <ScalarVariable name="R0[3,2]" valueReference="34" description="The flange's start orientation, a rotation matrix (row 3, column 2)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="1.0453014276914234e-16"/>
    </ScalarVariable>
    <ScalarVariable name="R0[3,3]" valueReference="35" description="The flange's start orientation, a rotation matrix (row 3, column 3)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000000.0" max="1000000000000000.0" start="-1.0"/>
    </ScalarVariable>
    <ScalarVariable name="q0[1]" valueReference="36" description="The posture before it moves (the ready pose) (axis 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="q0[2]" valueReference="37" description="The posture before it moves (the ready pose) (axis 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="-0.7853981633974483"/>
    </ScalarVariable>
    <ScalarVariable name="q0[3]" valueReference="38" description="The posture before it moves (the ready pose) (axis 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="q0[4]" valueReference="39" description="The posture before it moves (the ready pose) (axis 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="-2.356194490192345"/>
    </ScalarVariable>
    <ScalarVariable name="q0[5]" valueReference="40" description="The posture before it moves (the ready pose) (axis 5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="q0[6]" valueReference="41" description="The posture before it moves (the ready pose) (axis 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="q0[7]" valueReference="42" description="The posture before it moves (the ready pose) (axis 7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000000.0" max="1000000000000000.0" start="0.7853981633974483"/>
    </ScalarVariable>
    <ScalarVariable name="F_contact[1]" valueReference="43" description="The table's force on the flange (PandaJoints' F_contact): added to the push in F_ext (axis 1)" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_contact[2]" valueReference="44" description="The table's force on the flange (PandaJoints' F_contact): added to the push in F_ext (axis 2)" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_contact[3]" valueReference="45" description="The table's force on the flange (PandaJoints' F_contact): added to the push in F_ext (axis 3)" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000000000.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_d[1]" valueReference="46" description="Goal position (axis 1)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="p_d[2]" valueReference="47" description="Goal position (axis 2)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="p_d[3]" valueReference="48" description="Goal position (axis 3)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="R_d[1,1]" valueReference="49" description="Goal orientation, a rotation matrix (row 1, column 1)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="R_d[1,2]" valueReference="50" description="Goal orientation, a rotation matrix (row 1, column 2)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="R_d[1,3]" valueReference="51" description="Goal orientation, a rotation matrix (row 1, column 3)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="R_d[2,1]" valueReference="52" description="Goal orientation, a rotation matrix (row 2, column 1)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="R_d[2,2]" valueReference="53" description="Goal orientation, a rotation matrix (row 2, column 2)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="R_d[2,3]" valueReference="54" description="Goal orientation, a rotation matrix (row 2, column 3)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="R_d[3,1]" valueReference="55" description="Goal orientation, a rotation matrix (row 3, column 1)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="R_d[3,2]" valueReference="56" description="Goal orientation, a rotation matrix (row 3, column 2)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="R_d[3,3]" valueReference="57" description="Goal orientation, a rotation matrix (row 3, column 3)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="v_d[1]" valueReference="58" description="Goal twist (m/s, rad/s) (axis 1)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="v_d[2]" valueReference="59" description="Goal twist (m/s, rad/s) (axis 2)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="v_d[3]" valueReference="60" description="Goal twist (m/s, rad/s) (axis 3)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="v_d[4]" valueReference="61" description="Goal twist (m/s, rad/s) (axis 4)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="v_d[5]" valueReference="62" description="Goal twist (m/s, rad/s) (axis 5)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="v_d[6]" valueReference="63" description="Goal twist (m/s, rad/s) (axis 6)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="a_d[1]" valueReference="64" description="Goal twist rate (m/s2, rad/s2) (axis 1)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="a_d[2]" valueReference="65" description="Goal twist rate (m/s2, rad/s2) (axis 2)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="a_d[3]" valueReference="66" description="Goal twist rate (m/s2, rad/s2) (axis 3)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="a_d[4]" valueReference="67" description="Goal twist rate (m/s2, rad/s2) (axis 4)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="a_d[5]" valueReference="68" description="Goal twist rate (m/s2, rad/s2) (axis 5)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="a_d[6]" valueReference="69" description="Goal twist rate (m/s2, rad/s2) (axis 6)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[1,1]" valueReference="70" description="Time-varying part of the desired inertia (row 1, column 1)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[1,2]" valueReference="71" description="Time-varying part of the desired inertia (row 1, column 2)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[1,3]" valueReference="72" description="Time-varying part of the desired inertia (row 1, column 3)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[1,4]" valueReference="73" description="Time-varying part of the desired inertia (row 1, column 4)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[1,5]" valueReference="74" description="Time-varying part of the desired inertia (row 1, column 5)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[1,6]" valueReference="75" description="Time-varying part of the desired inertia (row 1, column 6)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[2,1]" valueReference="76" description="Time-varying part of the desired inertia (row 2, column 1)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[2,2]" valueReference="77" description="Time-varying part of the desired inertia (row 2, column 2)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[2,3]" valueReference="78" description="Time-varying part of the desired inertia (row 2, column 3)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[2,4]" valueReference="79" description="Time-varying part of the desired inertia (row 2, column 4)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[2,5]" valueReference="80" description="Time-varying part of the desired inertia (row 2, column 5)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[2,6]" valueReference="81" description="Time-varying part of the desired inertia (row 2, column 6)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[3,1]" valueReference="82" description="Time-varying part of the desired inertia (row 3, column 1)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[3,2]" valueReference="83" description="Time-varying part of the desired inertia (row 3, column 2)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[3,3]" valueReference="84" description="Time-varying part of the desired inertia (row 3, column 3)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[3,4]" valueReference="85" description="Time-varying part of the desired inertia (row 3, column 4)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[3,5]" valueReference="86" description="Time-varying part of the desired inertia (row 3, column 5)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[3,6]" valueReference="87" description="Time-varying part of the desired inertia (row 3, column 6)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[4,1]" valueReference="88" description="Time-varying part of the desired inertia (row 4, column 1)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[4,2]" valueReference="89" description="Time-varying part of the desired inertia (row 4, column 2)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[4,3]" valueReference="90" description="Time-varying part of the desired inertia (row 4, column 3)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[4,4]" valueReference="91" description="Time-varying part of the desired inertia (row 4, column 4)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[4,5]" valueReference="92" description="Time-varying part of the desired inertia (row 4, column 5)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[4,6]" valueReference="93" description="Time-varying part of the desired inertia (row 4, column 6)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[5,1]" valueReference="94" description="Time-varying part of the desired inertia (row 5, column 1)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[5,2]" valueReference="95" description="Time-varying part of the desired inertia (row 5, column 2)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[5,3]" valueReference="96" description="Time-varying part of the desired inertia (row 5, column 3)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[5,4]" valueReference="97" description="Time-varying part of the desired inertia (row 5, column 4)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[5,5]" valueReference="98" description="Time-varying part of the desired inertia (row 5, column 5)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[5,6]" valueReference="99" description="Time-varying part of the desired inertia (row 5, column 6)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[6,1]" valueReference="100" description="Time-varying part of the desired inertia (row 6, column 1)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[6,2]" valueReference="101" description="Time-varying part of the desired inertia (row 6, column 2)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[6,3]" valueReference="102" description="Time-varying part of the desired inertia (row 6, column 3)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[6,4]" valueReference="103" description="Time-varying part of the desired inertia (row 6, column 4)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[6,5]" valueReference="104" description="Time-varying part of the desired inertia (row 6, column 5)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_v[6,6]" valueReference="105" description="Time-varying part of the desired inertia (row 6, column 6)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="D_v[1,1]" valueReference="106" description="Time-varying part of the desired damping (0) (row 1, column 1)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="D_v[1,2]" valueReference="107" description="Time-varying part of the desired damping (0) (row 1, column 2)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="D_v[1,3]" valueReference="108" description="Time-varying part of the desired damping (0) (row 1, column 3)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="D_v[1,4]" valueReference="109" description="Time-varying part of the desired damping (0) (row 1, column 4)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="D_v[1,5]" valueReference="110" description="Time-varying part of the desired damping (0) (row 1, column 5)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="D_v[1,6]" valueReference="111" description="Time-varying part of the desired damping (0) (row 1, column 6)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="D_v[2,1]" valueReference="112" description="Time-varying part of the desired damping (0) (row 2, column 1)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="D_v[2,2]" valueReference="113" description="Time-varying part of the desired damping (0) (row 2, column 2)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="D_v[2,3]" valueReference="114" description="Time-varying part of the desired damping (0) (row 2, column 3)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="D_v[2,4]" valueReference="115" description="Time-varying part of the desired damping (0) (row 2, column 4)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="D_v[2,5]" valueReference="116" description="Time-varying part of the desired damping (0) (row 2, column 5)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="D_v[2,6]" valueReference="117" description="Time-varying part of the desired damping (0) (row 2, column 6)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="D_v[3,1]" valueReference="118" description="Time-varying part of the desired damping (0) (row 3, column 1)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="D_v[3,2]" valueReference="119" description="Time-varying part of the desired damping (0) (row 3, column 2)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="D_v[3,3]" valueReference="120" description="Time-varying part of the desired damping (0) (row 3, column 3)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="D_v[3,4]" valueReference="121" description="Time-varying part of the desired damping (0) (row 3, column 4)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="D_v[3,5]" valueReference="122" description="Time-varying part of the desired damping (0) (row 3, column 5)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="D_v[3,6]" valueReference="123" description="Time-varying part of the desired damping (0) (row 3, column 6)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="D_v[4,1]" valueReference="124" description="Time-varying part of the desired damping (0) (row 4, column 1)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="D_v[4,2]" valueReference="125" description="Time-varying part of the desired damping (0) (row 4, column 2)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="D_v[4,3]" valueReference="126" description="Time-varying part of the desired damping (0) (row 4, column 3)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="D_v[4,4]" valueReference="127" description="Time-varying part of the desired damping (0) (row 4, column 4)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="D_v[4,5]" valueReference="128" description="Time-varying part of the desired damping (0) (row 4, column 5)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="D_v[4,6]" valueReference="129" description="Time-varying part of the desired damping (0) (row 4, column 6)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="D_v[5,1]" valueReference="130" description="Time-varying part of the desired damping (0) (row 5, column 1)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="D_v[5,2]" valueReference="131" description="Time-varying part of the desired damping (0) (row 5, column 2)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="D_v[5,3]" valueReference="132" description="Time-varying part of the desired damping (0) (row 5, column 3)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="D_v[5,4]" valueReference="133" description="Time-varying part of the desired damping (0) (row 5, column 4)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="D_v[5,5]" valueReference="134" description="Time-varying part of the desired damping (0) (row 5, column 5)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="D_v[5,6]" valueReference="135" description="Time-varying part of the desired damping (0) (row 5, column 6)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="D_v[6,1]" valueReference="136" description="Time-varying part of the desired damping (0) (row 6, column 1)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="D_v[6,2]" valueReference="137" description="Time-varying part of the desired damping (0) (row 6, column 2)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="D_v[6,3]" valueReference="138" description="Time-varying part of the desired damping (0) (row 6, column 3)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="D_v[6,4]" valueReference="139" description="Time-varying part of the desired damping (0) (row 6, column 4)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="D_v[6,5]" valueReference="140" description="Time-varying part of the desired damping (0) (row 6, column 5)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="D_v[6,6]" valueReference="141" description="Time-varying part of the desired damping (0) (row 6, column 6)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K_v[1,1]" valueReference="142" description="Time-varying part of the desired stiffness (row 1, column 1)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K_v[1,2]" valueReference="143" description="Time-varying part of the desired stiffness (row 1, column 2)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K_v[1,3]" valueReference="144" description="Time-varying part of the desired stiffness (row 1, column 3)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K_v[1,4]" valueReference="145" description="Time-varying part of the desired stiffness (row 1, column 4)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K_v[1,5]" valueReference="146" description="Time-varying part of the desired stiffness (row 1, column 5)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K_v[1,6]" valueReference="147" description="Time-varying part of the desired stiffness (row 1, column 6)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K_v[2,1]" valueReference="148" description="Time-varying part of the desired stiffness (row 2, column 1)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K_v[2,2]" valueReference="149" description="Time-varying part of the desired stiffness (row 2, column 2)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K_v[2,3]" valueReference="150" description="Time-varying part of the desired stiffness (row 2, column 3)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K_v[2,4]" valueReference="151" description="Time-varying part of the desired stiffness (row 2, column 4)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K_v[2,5]" valueReference="152" description="Time-varying part of the desired stiffness (row 2, column 5)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K_v[2,6]" valueReference="153" description="Time-varying part of the desired stiffness (row 2, column 6)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K_v[3,1]" valueReference="154" description="Time-varying part of the desired stiffness (row 3, column 1)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K_v[3,2]" valueReference="155" description="Time-varying part of the desired stiffness (row 3, column 2)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K_v[3,3]" valueReference="156" description="Time-varying part of the desired stiffness (row 3, column 3)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K_v[3,4]" valueReference="157" description="Time-varying part of the desired stiffness (row 3, column 4)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K_v[3,5]" valueReference="158" description="Time-varying part of the desired stiffness (row 3, column 5)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K_v[3,6]" valueReference="159" description="Time-varying part of the desired stiffness (row 3, column 6)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K_v[4,1]" valueReference="160" description="Time-varying part of the desired stiffness (row 4, column 1)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K_v[4,2]" valueReference="161" description="Time-varying part of the desired stiffness (row 4, column 2)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K_v[4,3]" valueReference="162" description="Time-varying part of the desired stiffness (row 4, column 3)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K_v[4,4]" valueReference="163" description="Time-varying part of the desired stiffness (row 4, column 4)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K_v[4,5]" valueReference="164" description="Time-varying part of the desired stiffness (row 4, column 5)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K_v[4,6]" valueReference="165" description="Time-varying part of the desired stiffness (row 4, column 6)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K_v[5,1]" valueReference="166" description="Time-varying part of the desired stiffness (row 5, column 1)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K_v[5,2]" valueReference="167" description="Time-varying part of the desired stiffness (row 5, column 2)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K_v[5,3]" valueReference="168" description="Time-varying part of the desired stiffness (row 5, column 3)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K_v[5,4]" valueReference="169" description="Time-varying part of the desired stiffness (row 5, column 4)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K_v[5,5]" valueReference="170" description="Time-varying part of the desired stiffness (row 5, column 5)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K_v[5,6]" valueReference="171" description="Time-varying part of the desired stiffness (row 5, column 6)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K_v[6,1]" valueReference="172" description="Time-varying part of the desired stiffness (row 6, column 1)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K_v[6,2]" valueReference="173" description="Time-varying part of the desired stiffness (row 6, column 2)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K_v[6,3]" valueReference="174" description="Time-varying part of the desired stiffness (row 6, column 3)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K_v[6,4]" valueReference="175" description="Time-varying part of the desired stiffness (row 6, column 4)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K_v[6,5]" valueReference="176" description="Time-varying part of the desired stiffness (row 6, column 5)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K_v[6,6]" valueReference="177" description="Time-varying part of the desired stiffness (row 6, column 6)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="q_ns[1]" valueReference="178" description="The null space's posture (axis 1)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q_ns[2]" valueReference="179" description="The null space's posture (axis 2)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q_ns[3]" valueReference="180" description="The null space's posture (axis 3)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q_ns[4]" valueReference="181" description="The null space's posture (axis 4)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q_ns[5]" valueReference="182" description="The null space's posture (axis 5)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q_ns[6]" valueReference="183" description="The null space's posture (axis 6)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q_ns[7]" valueReference="184" description="The null space's posture (axis 7)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="F_ext[1]" valueReference="185" description="What a wrist sensor reads: the push plus the table's force (to the pose controller's F_ext) (axis 1)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="F_ext[2]" valueReference="186" description="What a wrist sensor reads: the push plus the table's force (to the pose controller's F_ext) (axis 2)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="F_ext[3]" valueReference="187" description="What a wrist sensor reads: the push plus the table's force (to the pose controller's F_ext) (axis 3)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="F_ext[4]" valueReference="188" description="What a wrist sensor reads: the push plus the table's force (to the pose controller's F_ext) (axis 4)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="F_ext[5]" valueReference="189" description="What a wrist sensor reads: the push plus the table's force (to the pose controller's F_ext) (axis 5)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="F_ext[6]" valueReference="190" description="What a wrist sensor reads: the push plus the table's force (to the pose controller's F_ext) (axis 6)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="F_push[1]" valueReference="191" description="The push on the flange, [force; torque] (to PandaJoints' F_flange) (axis 1)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="F_push[2]" valueReference="192" description="The push on the flange, [force; torque] (to PandaJoints' F_flange) (axis 2)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="F_push[3]" valueReference="193" description="The push on the flange, [force; torque] (to PandaJoints' F_flange) (axis 3)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="F_push[4]" valueReference="194" description="The push on the flange, [force; torque] (to PandaJoints' F_flange) (axis 4)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="F_push[5]" valueReference="195" description="The push on the flange, [force; torque] (to PandaJoints' F_flange) (axis 5)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="F_push[6]" valueReference="196" description="The push on the flange, [force; torque] (to PandaJoints' F_flange) (axis 6)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
    </Outputs>
    <InitialUnknowns>
      <Unknown index="47" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="48" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="49" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="50" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="51" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="52" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="53" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="54" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="55" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="56" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="57" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="58" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="59" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="60" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="61" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="62" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="63" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="64" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="65" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="66" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="67" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="68" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="69" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="70" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="71" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="72" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="73" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="74" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="75" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="76" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="77" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="78" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="79" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="80" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="81" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="82" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="83" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="84" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="85" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="86" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="87" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="88" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="89" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="90" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="91" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="92" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="93" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="94" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="95" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="96" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="97" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="98" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="99" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="100" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="101" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="102" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="103" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="104" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="105" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="106" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="107" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="108" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="109" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="110" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="111" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="112" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="113" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="114" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="115" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="116" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="117" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="118" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="119" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="120" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="121" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="122" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="123" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="124" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="125" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="126" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="127" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="128" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="129" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="130" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="131" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="132" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="133" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="134" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="135" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="136" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="137" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="138" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="139" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="140" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="141" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="142" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="143" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="144" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="145" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="146" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="147" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="148" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="149" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="150" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="151" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="152" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="153" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="154" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="155" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="156" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="157" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="158" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="159" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="160" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="161" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="162" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="163" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="164" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="165" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="166" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="167" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="168" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="169" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="170" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="171" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="172" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="173" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="174" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="175" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="176" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="177" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="178" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="179" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="180" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="181" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="182" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="183" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="184" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="185" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="186" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="187" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="188" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="189" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="190" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="191" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="192" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="193" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="194" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="195" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="196" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="197" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
