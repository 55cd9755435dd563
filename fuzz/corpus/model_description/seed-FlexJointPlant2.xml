<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="FlexJointPlant2" guid="{0b99366f-ce38-3e0d-9bb2-89ff07915aa9}" description="Two-link planar flexible-joint arm in a vertical plane (link data after Ge, Lee &amp; Harris 1998)" generationTool="flexjoint-fmu fmi-export 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="FlexJointPlant2" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="FlexJointPlant2" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <UnitDefinitions>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
      <DisplayUnit name="deg/s2" factor="57.29577951308232"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N.m/rad">
      <BaseUnit kg="1" m="2" s="-2" rad="-1"/>
    </Unit>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Log events"/>
    <Category name="logStatusWarning" description="Log messages with status fmi2Warning"/>
    <Category name="logStatusDiscard" description="Log messages with status fmi2Discard"/>
    <Category name="logStatusError" description="Log messages with status fmi2Error"/>
    <Category name="logStatusFatal" description="Log messages with status fmi2Fatal"/>
    <Category name="logAll" description="Log all messages"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="10.0" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="q[1]" valueReference="0" description="link angle (q = 0: hanging straight down), joint 1" causality="output" variability="continuous" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[2]" valueReference="1" description="link angle (q = 0: hanging straight down), joint 2" causality="output" variability="continuous" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dq[1]" valueReference="2" description="link velocity, joint 1" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dq[2]" valueReference="3" description="link velocity, joint 2" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="qf[1]" valueReference="4" description="motor angle reflected to the link side, joint 1" causality="output" variability="continuous" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="qf[2]" valueReference="5" description="motor angle reflected to the link side, joint 2" causality="output" variability="continuous" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dqf[1]" valueReference="6" description="motor velocity, joint 1" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dqf[2]" valueReference="7" description="motor velocity, joint 2" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="der(q[1])" valueReference="8" description="time derivative of the link angle (q = 0: hanging straight down), joint 1" causality="local" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" derivative="1"/>
    </ScalarVariable>
    <ScalarVariable name="der(q[2])" valueReference="9" description="time derivative of the link angle (q = 0: hanging straight down), joint 2" causality="local" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" derivative="2"/>
    </ScalarVariable>
    <ScalarVariable name="der(dq[1])" valueReference="10" description="time derivative of the link velocity, joint 1" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="3"/>
    </ScalarVariable>
    <ScalarVariable name="der(dq[2])" valueReference="11" description="time derivative of the link velocity, joint 2" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="4"/>
    </ScalarVariable>
    <ScalarVariable name="der(qf[1])" valueReference="12" description="time derivative of the motor angle reflected to the link side, joint 1" causality="local" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" derivative="5"/>
    </ScalarVariable>
    <ScalarVariable name="der(qf[2])" valueReference="13" description="time derivative of the motor angle reflected to the link side, joint 2" causality="local" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" derivative="6"/>
    </ScalarVariable>
    <ScalarVariable name="der(dqf[1])" valueReference="14" description="time derivative of the motor velocity, joint 1" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="7"/>
    </ScalarVariable>
    <ScalarVariable name="der(dqf[2])" valueReference="15" description="time derivative of the motor velocity, joint 2" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="8"/>
    </ScalarVariable>
    <ScalarVariable name="u[1]" valueReference="16" description="motor torque, joint 1" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="u[2]" valueReference="17" description="motor torque, joint 2" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_L[1]" valueReference="18" description="link-side disturbance torque, joint 1" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_L[2]" valueReference="19" description="link-side disturbance torque, joint 2" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_E[1]" valueReference="20" description="motor-side disturbance torque, joint 1" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_E[2]" valueReference="21" description="motor-side disturbance torque, joint 2" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="m[1]" valueReference="22" description="link mass, link 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="m[2]" valueReference="23" description="link mass, link 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="0.85"/>
    </ScalarVariable>
    <ScalarVariable name="l[1]" valueReference="24" description="link length, joint i to joint i+1, link 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.35"/>
    </ScalarVariable>
    <ScalarVariable name="l[2]" valueReference="25" description="link length, joint i to joint i+1, link 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.31"/>
    </ScalarVariable>
    <ScalarVariable name="lc[1]" valueReference="26" description="joint i to the link's centre of mass, link 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.175"/>
    </ScalarVariable>
    <ScalarVariable name="lc[2]" valueReference="27" description="joint i to the link's centre of mass, link 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.155"/>
    </ScalarVariable>
    <ScalarVariable name="I[1]" valueReference="28" description="link inertia about its centre of mass, link 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.020416666666666666"/>
    </ScalarVariable>
    <ScalarVariable name="I[2]" valueReference="29" description="link inertia about its centre of mass, link 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.006807083333333333"/>
    </ScalarVariable>
    <ScalarVariable name="K[1]" valueReference="30" description="joint stiffness, link 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" start="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="K[2]" valueReference="31" description="joint stiffness, link 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" start="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="J[1]" valueReference="32" description="motor inertia (link side), link 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="J[2]" valueReference="33" description="motor inertia (link side), link 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="B[1]" valueReference="34" description="motor-side viscous damping, link 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="B[2]" valueReference="35" description="motor-side viscous damping, link 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="Fv[1]" valueReference="36" description="link-side viscous friction, link 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="Fv[2]" valueReference="37" description="link-side viscous friction, link 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="Fc[1]" valueReference="38" description="link-side Coulomb friction (smoothed by tanh(dq/coulomb_velocity)), link 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Fc[2]" valueReference="39" description="link-side Coulomb friction (smoothed by tanh(dq/coulomb_velocity)), link 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="g" valueReference="40" description="gravity (along -y)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="9.8"/>
    </ScalarVariable>
    <ScalarVariable name="coulomb_velocity" valueReference="41" description="velocity scale of the Coulomb friction smoothing Fc tanh(dq/coulomb_velocity)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="max_step" valueReference="42" description="Co-Simulation: largest internal RK4 step; a communication step h is split into ceil(h/max_step) equal steps" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.0001"/>
    </ScalarVariable>
    <ScalarVariable name="max_velocity" valueReference="43" description="Co-Simulation: the declared physical bound of the state: a step after which some |dq[i]| or |dqf[i]| exceeds it returns fmi2Discard naming it, the state left at the start of the step" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="1000.0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="1" dependencies="1"/>
      <Unknown index="2" dependencies="2"/>
      <Unknown index="3" dependencies="3"/>
      <Unknown index="4" dependencies="4"/>
      <Unknown index="5" dependencies="5"/>
      <Unknown index="6" dependencies="6"/>
      <Unknown index="7" dependencies="7"/>
      <Unknown index="8" dependencies="8"/>
    </Outputs>
    <Derivatives>
      <Unknown index="9" dependencies="3"/>
      <Unknown index="10" dependencies="4"/>
      <Unknown index="11" dependencies="1 2 3 4 5 6 19 20"/>
      <Unknown index="12" dependencies="1 2 3 4 5 6 19 20"/>
      <Unknown index="13" dependencies="7"/>
      <Unknown index="14" dependencies="8"/>
      <Unknown index="15" dependencies="1 5 7 17 21"/>
      <Unknown index="16" dependencies="2 6 8 18 22"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="9"/>
      <Unknown index="10"/>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
      <Unknown index="14"/>
      <Unknown index="15"/>
      <Unknown index="16"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
