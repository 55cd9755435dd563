<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="FlexJointPlant3" guid="{e0100c20-985a-fa53-8eb4-edcab0d4e56f}" description="Three-link planar flexible-joint arm with Coulomb friction (example robot file)" generationTool="flexjoint-fmu fmi-export 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="FlexJointPlant3" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="FlexJointPlant3" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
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
    <ScalarVariable name="q[3]" valueReference="2" description="link angle (q = 0: hanging straight down), joint 3" causality="output" variability="continuous" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dq[1]" valueReference="3" description="link velocity, joint 1" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dq[2]" valueReference="4" description="link velocity, joint 2" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dq[3]" valueReference="5" description="link velocity, joint 3" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="qf[1]" valueReference="6" description="motor angle reflected to the link side, joint 1" causality="output" variability="continuous" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="qf[2]" valueReference="7" description="motor angle reflected to the link side, joint 2" causality="output" variability="continuous" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="qf[3]" valueReference="8" description="motor angle reflected to the link side, joint 3" causality="output" variability="continuous" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dqf[1]" valueReference="9" description="motor velocity, joint 1" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dqf[2]" valueReference="10" description="motor velocity, joint 2" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dqf[3]" valueReference="11" description="motor velocity, joint 3" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="der(q[1])" valueReference="12" description="time derivative of the link angle (q = 0: hanging straight down), joint 1" causality="local" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" derivative="1"/>
    </ScalarVariable>
    <ScalarVariable name="der(q[2])" valueReference="13" description="time derivative of the link angle (q = 0: hanging straight down), joint 2" causality="local" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" derivative="2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q[3])" valueReference="14" description="time derivative of the link angle (q = 0: hanging straight down), joint 3" causality="local" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" derivative="3"/>
    </ScalarVariable>
    <ScalarVariable name="der(dq[1])" valueReference="15" description="time derivative of the link velocity, joint 1" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="4"/>
    </ScalarVariable>
    <ScalarVariable name="der(dq[2])" valueReference="16" description="time derivative of the link velocity, joint 2" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="5"/>
    </ScalarVariable>
    <ScalarVariable name="der(dq[3])" valueReference="17" description="time derivative of the link velocity, joint 3" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="6"/>
    </ScalarVariable>
    <ScalarVariable name="der(qf[1])" valueReference="18" description="time derivative of the motor angle reflected to the link side, joint 1" causality="local" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" derivative="7"/>
    </ScalarVariable>
    <ScalarVariable name="der(qf[2])" valueReference="19" description="time derivative of the motor angle reflected to the link side, joint 2" causality="local" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" derivative="8"/>
    </ScalarVariable>
    <ScalarVariable name="der(qf[3])" valueReference="20" description="time derivative of the motor angle reflected to the link side, joint 3" causality="local" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" derivative="9"/>
    </ScalarVariable>
    <ScalarVariable name="der(dqf[1])" valueReference="21" description="time derivative of the motor velocity, joint 1" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="10"/>
    </ScalarVariable>
    <ScalarVariable name="der(dqf[2])" valueReference="22" description="time derivative of the motor velocity, joint 2" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="11"/>
    </ScalarVariable>
    <ScalarVariable name="der(dqf[3])" valueReference="23" description="time derivative of the motor velocity, joint 3" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="12"/>
    </ScalarVariable>
    <ScalarVariable name="u[1]" valueReference="24" description="motor torque, joint 1" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="u[2]" valueReference="25" description="motor torque, joint 2" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="u[3]" valueReference="26" description="motor torque, joint 3" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_L[1]" valueReference="27" description="link-side disturbance torque, joint 1" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_L[2]" valueReference="28" description="link-side disturbance torque, joint 2" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_L[3]" valueReference="29" description="link-side disturbance torque, joint 3" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_E[1]" valueReference="30" description="motor-side disturbance torque, joint 1" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_E[2]" valueReference="31" description="motor-side disturbance torque, joint 2" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_E[3]" valueReference="32" description="motor-side disturbance torque, joint 3" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="m[1]" valueReference="33" description="link mass, link 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="3.0"/>
    </ScalarVariable>
    <ScalarVariable name="m[2]" valueReference="34" description="link mass, link 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="m[3]" valueReference="35" description="link mass, link 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="l[1]" valueReference="36" description="link length, joint i to joint i+1, link 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.4"/>
    </ScalarVariable>
    <ScalarVariable name="l[2]" valueReference="37" description="link length, joint i to joint i+1, link 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="l[3]" valueReference="38" description="link length, joint i to joint i+1, link 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="lc[1]" valueReference="39" description="joint i to the link's centre of mass, link 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="lc[2]" valueReference="40" description="joint i to the link's centre of mass, link 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.15"/>
    </ScalarVariable>
    <ScalarVariable name="lc[3]" valueReference="41" description="joint i to the link's centre of mass, link 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="I[1]" valueReference="42" description="link inertia about its centre of mass, link 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.04"/>
    </ScalarVariable>
    <ScalarVariable name="I[2]" valueReference="43" description="link inertia about its centre of mass, link 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.015"/>
    </ScalarVariable>
    <ScalarVariable name="I[3]" valueReference="44" description="link inertia about its centre of mass, link 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.0017"/>
    </ScalarVariable>
    <ScalarVariable name="K[1]" valueReference="45" description="joint stiffness, link 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" start="400.0"/>
    </ScalarVariable>
    <ScalarVariable name="K[2]" valueReference="46" description="joint stiffness, link 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" start="300.0"/>
    </ScalarVariable>
    <ScalarVariable name="K[3]" valueReference="47" description="joint stiffness, link 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" start="150.0"/>
    </ScalarVariable>
    <ScalarVariable name="J[1]" valueReference="48" description="motor inertia (link side), link 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="J[2]" valueReference="49" description="motor inertia (link side), link 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="J[3]" valueReference="50" description="motor inertia (link side), link 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="B[1]" valueReference="51" description="motor-side viscous damping, link 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="B[2]" valueReference="52" description="motor-side viscous damping, link 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="B[3]" valueReference="53" description="motor-side viscous damping, link 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="Fv[1]" valueReference="54" description="link-side viscous friction, link 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="Fv[2]" valueReference="55" description="link-side viscous friction, link 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="0.4"/>
    </ScalarVariable>
    <ScalarVariable name="Fv[3]" valueReference="56" description="link-side viscous friction, link 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="Fc[1]" valueReference="57" description="link-side Coulomb friction (smoothed by tanh(dq/coulomb_velocity)), link 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="Fc[2]" valueReference="58" description="link-side Coulomb friction (smoothed by tanh(dq/coulomb_velocity)), link 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="Fc[3]" valueReference="59" description="link-side Coulomb friction (smoothed by tanh(dq/coulomb_velocity)), link 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="g" valueReference="60" description="gravity (along -y)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="9.81"/>
    </ScalarVariable>
    <ScalarVariable name="coulomb_velocity" valueReference="61" description="velocity scale of the Coulomb friction smoothing Fc tanh(dq/coulomb_velocity)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="max_step" valueReference="62" description="Co-Simulation: largest internal RK4 step; a communication step h is split into ceil(h/max_step) equal steps" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.0001"/>
    </ScalarVariable>
    <ScalarVariable name="max_velocity" valueReference="63" description="Co-Simulation: the declared physical bound of the state: a step after which some |dq[i]| or |dqf[i]| exceeds it returns fmi2Discard naming it, the state left at the start of the step" causality="parameter" variability="fixed" initial="exact">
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
      <Unknown index="9" dependencies="9"/>
      <Unknown index="10" dependencies="10"/>
      <Unknown index="11" dependencies="11"/>
      <Unknown index="12" dependencies="12"/>
    </Outputs>
    <Derivatives>
      <Unknown index="13" dependencies="4"/>
      <Unknown index="14" dependencies="5"/>
      <Unknown index="15" dependencies="6"/>
      <Unknown index="16" dependencies="1 2 3 4 5 6 7 8 9 28 29 30"/>
      <Unknown index="17" dependencies="1 2 3 4 5 6 7 8 9 28 29 30"/>
      <Unknown index="18" dependencies="1 2 3 4 5 6 7 8 9 28 29 30"/>
      <Unknown index="19" dependencies="10"/>
      <Unknown index="20" dependencies="11"/>
      <Unknown index="21" dependencies="12"/>
      <Unknown index="22" dependencies="1 7 10 25 31"/>
      <Unknown index="23" dependencies="2 8 11 26 32"/>
      <Unknown index="24" dependencies="3 9 12 27 33"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="13"/>
      <Unknown index="14"/>
      <Unknown index="15"/>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="18"/>
      <Unknown index="19"/>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
