<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="FlexJointArm7" guid="{b0ce8c07-f076-e24b-25f9-de54b53ebb3f}" description="Franka Emika Panda (kinematics from Franka's DH table, inertias from Gaz et al. 2019) with flexible harmonic-drive joints" generationTool="flexjoint-fmu fmi-export 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="FlexJointArm7" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="FlexJointArm7" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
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
    <ScalarVariable name="q[1]" valueReference="0" description="joint angle (0: the URDF's zero position), joint 1" causality="output" variability="continuous" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[2]" valueReference="1" description="joint angle (0: the URDF's zero position), joint 2" causality="output" variability="continuous" initial="exact">
      <Real unit="rad" displayUnit="deg" start="-0.7853981633974483"/>
    </ScalarVariable>
    <ScalarVariable name="q[3]" valueReference="2" description="joint angle (0: the URDF's zero position), joint 3" causality="output" variability="continuous" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[4]" valueReference="3" description="joint angle (0: the URDF's zero position), joint 4" causality="output" variability="continuous" initial="exact">
      <Real unit="rad" displayUnit="deg" start="-2.356194490192345"/>
    </ScalarVariable>
    <ScalarVariable name="q[5]" valueReference="4" description="joint angle (0: the URDF's zero position), joint 5" causality="output" variability="continuous" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[6]" valueReference="5" description="joint angle (0: the URDF's zero position), joint 6" causality="output" variability="continuous" initial="exact">
      <Real unit="rad" displayUnit="deg" start="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="q[7]" valueReference="6" description="joint angle (0: the URDF's zero position), joint 7" causality="output" variability="continuous" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.7853981633974483"/>
    </ScalarVariable>
    <ScalarVariable name="dq[1]" valueReference="7" description="link velocity, joint 1" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dq[2]" valueReference="8" description="link velocity, joint 2" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dq[3]" valueReference="9" description="link velocity, joint 3" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dq[4]" valueReference="10" description="link velocity, joint 4" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dq[5]" valueReference="11" description="link velocity, joint 5" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dq[6]" valueReference="12" description="link velocity, joint 6" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dq[7]" valueReference="13" description="link velocity, joint 7" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="qf[1]" valueReference="14" description="motor angle reflected to the link side, joint 1" causality="output" variability="continuous" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="qf[2]" valueReference="15" description="motor angle reflected to the link side, joint 2" causality="output" variability="continuous" initial="exact">
      <Real unit="rad" displayUnit="deg" start="-0.7853981633974483"/>
    </ScalarVariable>
    <ScalarVariable name="qf[3]" valueReference="16" description="motor angle reflected to the link side, joint 3" causality="output" variability="continuous" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="qf[4]" valueReference="17" description="motor angle reflected to the link side, joint 4" causality="output" variability="continuous" initial="exact">
      <Real unit="rad" displayUnit="deg" start="-2.356194490192345"/>
    </ScalarVariable>
    <ScalarVariable name="qf[5]" valueReference="18" description="motor angle reflected to the link side, joint 5" causality="output" variability="continuous" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="qf[6]" valueReference="19" description="motor angle reflected to the link side, joint 6" causality="output" variability="continuous" initial="exact">
      <Real unit="rad" displayUnit="deg" start="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="qf[7]" valueReference="20" description="motor angle reflected to the link side, joint 7" causality="output" variability="continuous" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.7853981633974483"/>
    </ScalarVariable>
    <ScalarVariable name="dqf[1]" valueReference="21" description="motor velocity, joint 1" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dqf[2]" valueReference="22" description="motor velocity, joint 2" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dqf[3]" valueReference="23" description="motor velocity, joint 3" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dqf[4]" valueReference="24" description="motor velocity, joint 4" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dqf[5]" valueReference="25" description="motor velocity, joint 5" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dqf[6]" valueReference="26" description="motor velocity, joint 6" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dqf[7]" valueReference="27" description="motor velocity, joint 7" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="der(q[1])" valueReference="28" description="time derivative of the joint angle (0: the URDF's zero position), joint 1" causality="local" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" derivative="1"/>
    </ScalarVariable>
    <ScalarVariable name="der(q[2])" valueReference="29" description="time derivative of the joint angle (0: the URDF's zero position), joint 2" causality="local" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" derivative="2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q[3])" valueReference="30" description="time derivative of the joint angle (0: the URDF's zero position), joint 3" causality="local" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" derivative="3"/>
    </ScalarVariable>
    <ScalarVariable name="der(q[4])" valueReference="31" description="time derivative of the joint angle (0: the URDF's zero position), joint 4" causality="local" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" derivative="4"/>
    </ScalarVariable>
    <ScalarVariable name="der(q[5])" valueReference="32" description="time derivative of the joint angle (0: the URDF's zero position), joint 5" causality="local" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" derivative="5"/>
    </ScalarVariable>
    <ScalarVariable name="der(q[6])" valueReference="33" description="time derivative of the joint angle (0: the URDF's zero position), joint 6" causality="local" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" derivative="6"/>
    </ScalarVariable>
    <ScalarVariable name="der(q[7])" valueReference="34" description="time derivative of the joint angle (0: the URDF's zero position), joint 7" causality="local" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" derivative="7"/>
    </ScalarVariable>
    <ScalarVariable name="der(dq[1])" valueReference="35" description="time derivative of the link velocity, joint 1" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="8"/>
    </ScalarVariable>
    <ScalarVariable name="der(dq[2])" valueReference="36" description="time derivative of the link velocity, joint 2" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="9"/>
    </ScalarVariable>
    <ScalarVariable name="der(dq[3])" valueReference="37" description="time derivative of the link velocity, joint 3" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="10"/>
    </ScalarVariable>
    <ScalarVariable name="der(dq[4])" valueReference="38" description="time derivative of the link velocity, joint 4" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="11"/>
    </ScalarVariable>
    <ScalarVariable name="der(dq[5])" valueReference="39" description="time derivative of the link velocity, joint 5" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="12"/>
    </ScalarVariable>
    <ScalarVariable name="der(dq[6])" valueReference="40" description="time derivative of the link velocity, joint 6" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="13"/>
    </ScalarVariable>
    <ScalarVariable name="der(dq[7])" valueReference="41" description="time derivative of the link velocity, joint 7" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="14"/>
    </ScalarVariable>
    <ScalarVariable name="der(qf[1])" valueReference="42" description="time derivative of the motor angle reflected to the link side, joint 1" causality="local" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" derivative="15"/>
    </ScalarVariable>
    <ScalarVariable name="der(qf[2])" valueReference="43" description="time derivative of the motor angle reflected to the link side, joint 2" causality="local" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" derivative="16"/>
    </ScalarVariable>
    <ScalarVariable name="der(qf[3])" valueReference="44" description="time derivative of the motor angle reflected to the link side, joint 3" causality="local" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" derivative="17"/>
    </ScalarVariable>
    <ScalarVariable name="der(qf[4])" valueReference="45" description="time derivative of the motor angle reflected to the link side, joint 4" causality="local" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" derivative="18"/>
    </ScalarVariable>
    <ScalarVariable name="der(qf[5])" valueReference="46" description="time derivative of the motor angle reflected to the link side, joint 5" causality="local" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" derivative="19"/>
    </ScalarVariable>
    <ScalarVariable name="der(qf[6])" valueReference="47" description="time derivative of the motor angle reflected to the link side, joint 6" causality="local" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" derivative="20"/>
    </ScalarVariable>
    <ScalarVariable name="der(qf[7])" valueReference="48" description="time derivative of the motor angle reflected to the link side, joint 7" causality="local" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" derivative="21"/>
    </ScalarVariable>
    <ScalarVariable name="der(dqf[1])" valueReference="49" description="time derivative of the motor velocity, joint 1" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="22"/>
    </ScalarVariable>
    <ScalarVariable name="der(dqf[2])" valueReference="50" description="time derivative of the motor velocity, joint 2" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="23"/>
    </ScalarVariable>
    <ScalarVariable name="der(dqf[3])" valueReference="51" description="time derivative of the motor velocity, joint 3" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="24"/>
    </ScalarVariable>
    <ScalarVariable name="der(dqf[4])" valueReference="52" description="time derivative of the motor velocity, joint 4" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="25"/>
    </ScalarVariable>
    <ScalarVariable name="der(dqf[5])" valueReference="53" description="time derivative of the motor velocity, joint 5" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="26"/>
    </ScalarVariable>
    <ScalarVariable name="der(dqf[6])" valueReference="54" description="time derivative of the motor velocity, joint 6" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="27"/>
    </ScalarVariable>
    <ScalarVariable name="der(dqf[7])" valueReference="55" description="time derivative of the motor velocity, joint 7" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="28"/>
    </ScalarVariable>
    <ScalarVariable name="u[1]" valueReference="56" description="motor torque, joint 1" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="u[2]" valueReference="57" description="motor torque, joint 2" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="u[3]" valueReference="58" description="motor torque, joint 3" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="u[4]" valueReference="59" description="motor torque, joint 4" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="u[5]" valueReference="60" description="motor torque, joint 5" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="u[6]" valueReference="61" description="motor torque, joint 6" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="u[7]" valueReference="62" description="motor torque, joint 7" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_L[1]" valueReference="63" description="link-side disturbance torque, joint 1" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_L[2]" valueReference="64" description="link-side disturbance torque, joint 2" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_L[3]" valueReference="65" description="link-side disturbance torque, joint 3" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_L[4]" valueReference="66" description="link-side disturbance torque, joint 4" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_L[5]" valueReference="67" description="link-side disturbance torque, joint 5" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_L[6]" valueReference="68" description="link-side disturbance torque, joint 6" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_L[7]" valueReference="69" description="link-side disturbance torque, joint 7" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_E[1]" valueReference="70" description="motor-side disturbance torque, joint 1" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_E[2]" valueReference="71" description="motor-side disturbance torque, joint 2" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_E[3]" valueReference="72" description="motor-side disturbance torque, joint 3" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_E[4]" valueReference="73" description="motor-side disturbance torque, joint 4" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_E[5]" valueReference="74" description="motor-side disturbance torque, joint 5" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_E[6]" valueReference="75" description="motor-side disturbance torque, joint 6" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_E[7]" valueReference="76" description="motor-side disturbance torque, joint 7" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K[1]" valueReference="77" description="joint stiffness, joint 1 (panda_joint1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" start="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="K[2]" valueReference="78" description="joint stiffness, joint 2 (panda_joint2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" start="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="K[3]" valueReference="79" description="joint stiffness, joint 3 (panda_joint3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" start="8000.0"/>
    </ScalarVariable>
    <ScalarVariable name="K[4]" valueReference="80" description="joint stiffness, joint 4 (panda_joint4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" start="8000.0"/>
    </ScalarVariable>
    <ScalarVariable name="K[5]" valueReference="81" description="joint stiffness, joint 5 (panda_joint5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" start="3000.0"/>
    </ScalarVariable>
    <ScalarVariable name="K[6]" valueReference="82" description="joint stiffness, joint 6 (panda_joint6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" start="3000.0"/>
    </ScalarVariable>
    <ScalarVariable name="K[7]" valueReference="83" description="joint stiffness, joint 7 (panda_joint7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" start="3000.0"/>
    </ScalarVariable>
    <ScalarVariable name="J[1]" valueReference="84" description="motor inertia (link side), joint 1 (panda_joint1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="J[2]" valueReference="85" description="motor inertia (link side), joint 2 (panda_joint2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="J[3]" valueReference="86" description="motor inertia (link side), joint 3 (panda_joint3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.4"/>
    </ScalarVariable>
    <ScalarVariable name="J[4]" valueReference="87" description="motor inertia (link side), joint 4 (panda_joint4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.4"/>
    </ScalarVariable>
    <ScalarVariable name="J[5]" valueReference="88" description="motor inertia (link side), joint 5 (panda_joint5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.15"/>
    </ScalarVariable>
    <ScalarVariable name="J[6]" valueReference="89" description="motor inertia (link side), joint 6 (panda_joint6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.15"/>
    </ScalarVariable>
    <ScalarVariable name="J[7]" valueReference="90" description="motor inertia (link side), joint 7 (panda_joint7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.15"/>
    </ScalarVariable>
    <ScalarVariable name="B[1]" valueReference="91" description="motor-side viscous damping, joint 1 (panda_joint1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="B[2]" valueReference="92" description="motor-side viscous damping, joint 2 (panda_joint2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="B[3]" valueReference="93" description="motor-side viscous damping, joint 3 (panda_joint3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="B[4]" valueReference="94" description="motor-side viscous damping, joint 4 (panda_joint4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="B[5]" valueReference="95" description="motor-side viscous damping, joint 5 (panda_joint5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="B[6]" valueReference="96" description="motor-side viscous damping, joint 6 (panda_joint6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="B[7]" valueReference="97" description="motor-side viscous damping, joint 7 (panda_joint7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="Fv[1]" valueReference="98" description="link-side viscous friction, joint 1 (panda_joint1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="Fv[2]" valueReference="99" description="link-side viscous friction, joint 2 (panda_joint2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="Fv[3]" valueReference="100" description="link-side viscous friction, joint 3 (panda_joint3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="Fv[4]" valueReference="101" description="link-side viscous friction, joint 4 (panda_joint4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="Fv[5]" valueReference="102" description="link-side viscous friction, joint 5 (panda_joint5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="Fv[6]" valueReference="103" description="link-side viscous friction, joint 6 (panda_joint6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="Fv[7]" valueReference="104" description="link-side viscous friction, joint 7 (panda_joint7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="Fc[1]" valueReference="105" description="link-side Coulomb friction (smoothed by tanh(dq/coulomb_velocity)), joint 1 (panda_joint1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Fc[2]" valueReference="106" description="link-side Coulomb friction (smoothed by tanh(dq/coulomb_velocity)), joint 2 (panda_joint2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Fc[3]" valueReference="107" description="link-side Coulomb friction (smoothed by tanh(dq/coulomb_velocity)), joint 3 (panda_joint3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Fc[4]" valueReference="108" description="link-side Coulomb friction (smoothed by tanh(dq/coulomb_velocity)), joint 4 (panda_joint4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Fc[5]" valueReference="109" description="link-side Coulomb friction (smoothed by tanh(dq/coulomb_velocity)), joint 5 (panda_joint5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Fc[6]" valueReference="110" description="link-side Coulomb friction (smoothed by tanh(dq/coulomb_velocity)), joint 6 (panda_joint6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Fc[7]" valueReference="111" description="link-side Coulomb friction (smoothed by tanh(dq/coulomb_velocity)), joint 7 (panda_joint7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="m[1]" valueReference="112" description="link mass, link 1 (panda_link1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="4.970684"/>
    </ScalarVariable>
    <ScalarVariable name="m[2]" valueReference="113" description="link mass, link 2 (panda_link2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="0.646926"/>
    </ScalarVariable>
    <ScalarVariable name="m[3]" valueReference="114" description="link mass, link 3 (panda_link3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="3.228604"/>
    </ScalarVariable>
    <ScalarVariable name="m[4]" valueReference="115" description="link mass, link 4 (panda_link4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="3.587895"/>
    </ScalarVariable>
    <ScalarVariable name="m[5]" valueReference="116" description="link mass, link 5 (panda_link5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="1.225946"/>
    </ScalarVariable>
    <ScalarVariable name="m[6]" valueReference="117" description="link mass, link 6 (panda_link6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="1.666555"/>
    </ScalarVariable>
    <ScalarVariable name="m[7]" valueReference="118" description="link mass, link 7 (panda_link7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="0.735522"/>
    </ScalarVariable>
    <ScalarVariable name="com_x[1]" valueReference="119" description="centre of mass, x in the link frame, link 1 (panda_link1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.003875"/>
    </ScalarVariable>
    <ScalarVariable name="com_x[2]" valueReference="120" description="centre of mass, x in the link frame, link 2 (panda_link2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-0.003141"/>
    </ScalarVariable>
    <ScalarVariable name="com_x[3]" valueReference="121" description="centre of mass, x in the link frame, link 3 (panda_link3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.027518"/>
    </ScalarVariable>
    <ScalarVariable name="com_x[4]" valueReference="122" description="centre of mass, x in the link frame, link 4 (panda_link4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-0.05317"/>
    </ScalarVariable>
    <ScalarVariable name="com_x[5]" valueReference="123" description="centre of mass, x in the link frame, link 5 (panda_link5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-0.011953"/>
    </ScalarVariable>
    <ScalarVariable name="com_x[6]" valueReference="124" description="centre of mass, x in the link frame, link 6 (panda_link6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.060149"/>
    </ScalarVariable>
    <ScalarVariable name="com_x[7]" valueReference="125" description="centre of mass, x in the link frame, link 7 (panda_link7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.010517"/>
    </ScalarVariable>
    <ScalarVariable name="com_y[1]" valueReference="126" description="centre of mass, y in the link frame, link 1 (panda_link1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.002081"/>
    </ScalarVariable>
    <ScalarVariable name="com_y[2]" valueReference="127" description="centre of mass, y in the link frame, link 2 (panda_link2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-0.028719999999999996"/>
    </ScalarVariable>
    <ScalarVariable name="com_y[3]" valueReference="128" description="centre of mass, y in the link frame, link 3 (panda_link3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.03925200000000001"/>
    </ScalarVariable>
    <ScalarVariable name="com_y[4]" valueReference="129" description="centre of mass, y in the link frame, link 4 (panda_link4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.104419"/>
    </ScalarVariable>
    <ScalarVariable name="com_y[5]" valueReference="130" description="centre of mass, y in the link frame, link 5 (panda_link5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.041065"/>
    </ScalarVariable>
    <ScalarVariable name="com_y[6]" valueReference="131" description="centre of mass, y in the link frame, link 6 (panda_link6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-0.014117"/>
    </ScalarVariable>
    <ScalarVariable name="com_y[7]" valueReference="132" description="centre of mass, y in the link frame, link 7 (panda_link7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-0.004252"/>
    </ScalarVariable>
    <ScalarVariable name="com_z[1]" valueReference="133" description="centre of mass, z in the link frame, link 1 (panda_link1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="com_z[2]" valueReference="134" description="centre of mass, z in the link frame, link 2 (panda_link2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0034949999999999994"/>
    </ScalarVariable>
    <ScalarVariable name="com_z[3]" valueReference="135" description="centre of mass, z in the link frame, link 3 (panda_link3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-0.066502"/>
    </ScalarVariable>
    <ScalarVariable name="com_z[4]" valueReference="136" description="centre of mass, z in the link frame, link 4 (panda_link4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.027454"/>
    </ScalarVariable>
    <ScalarVariable name="com_z[5]" valueReference="137" description="centre of mass, z in the link frame, link 5 (panda_link5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-0.038437"/>
    </ScalarVariable>
    <ScalarVariable name="com_z[6]" valueReference="138" description="centre of mass, z in the link frame, link 6 (panda_link6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-0.010517000000000002"/>
    </ScalarVariable>
    <ScalarVariable name="com_z[7]" valueReference="139" description="centre of mass, z in the link frame, link 7 (panda_link7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.06159699999999999"/>
    </ScalarVariable>
    <ScalarVariable name="Ixx[1]" valueReference="140" description="inertia about the centre of mass, xx (link-frame axes), link 1 (panda_link1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.70337"/>
    </ScalarVariable>
    <ScalarVariable name="Ixx[2]" valueReference="141" description="inertia about the centre of mass, xx (link-frame axes), link 2 (panda_link2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.007962"/>
    </ScalarVariable>
    <ScalarVariable name="Ixx[3]" valueReference="142" description="inertia about the centre of mass, xx (link-frame axes), link 3 (panda_link3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.037242"/>
    </ScalarVariable>
    <ScalarVariable name="Ixx[4]" valueReference="143" description="inertia about the centre of mass, xx (link-frame axes), link 4 (panda_link4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.025853"/>
    </ScalarVariable>
    <ScalarVariable name="Ixx[5]" valueReference="144" description="inertia about the centre of mass, xx (link-frame axes), link 5 (panda_link5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.035549"/>
    </ScalarVariable>
    <ScalarVariable name="Ixx[6]" valueReference="145" description="inertia about the centre of mass, xx (link-frame axes), link 6 (panda_link6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.001964"/>
    </ScalarVariable>
    <ScalarVariable name="Ixx[7]" valueReference="146" description="inertia about the centre of mass, xx (link-frame axes), link 7 (panda_link7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.012516"/>
    </ScalarVariable>
    <ScalarVariable name="Ixy[1]" valueReference="147" description="inertia about the centre of mass, xy (link-frame axes), link 1 (panda_link1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="-0.000139"/>
    </ScalarVariable>
    <ScalarVariable name="Ixy[2]" valueReference="148" description="inertia about the centre of mass, xy (link-frame axes), link 2 (panda_link2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="-0.003925"/>
    </ScalarVariable>
    <ScalarVariable name="Ixy[3]" valueReference="149" description="inertia about the centre of mass, xy (link-frame axes), link 3 (panda_link3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="-0.004761"/>
    </ScalarVariable>
    <ScalarVariable name="Ixy[4]" valueReference="150" description="inertia about the centre of mass, xy (link-frame axes), link 4 (panda_link4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.007796"/>
    </ScalarVariable>
    <ScalarVariable name="Ixy[5]" valueReference="151" description="inertia about the centre of mass, xy (link-frame axes), link 5 (panda_link5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="-0.002117"/>
    </ScalarVariable>
    <ScalarVariable name="Ixy[6]" valueReference="152" description="inertia about the centre of mass, xy (link-frame axes), link 6 (panda_link6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.000109"/>
    </ScalarVariable>
    <ScalarVariable name="Ixy[7]" valueReference="153" description="inertia about the centre of mass, xy (link-frame axes), link 7 (panda_link7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="-0.000428"/>
    </ScalarVariable>
    <ScalarVariable name="Ixz[1]" valueReference="154" description="inertia about the centre of mass, xz (link-frame axes), link 1 (panda_link1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.006772"/>
    </ScalarVariable>
    <ScalarVariable name="Ixz[2]" valueReference="155" description="inertia about the centre of mass, xz (link-frame axes), link 2 (panda_link2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.010254"/>
    </ScalarVariable>
    <ScalarVariable name="Ixz[3]" valueReference="156" description="inertia about the centre of mass, xz (link-frame axes), link 3 (panda_link3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="-0.011396"/>
    </ScalarVariable>
    <ScalarVariable name="Ixz[4]" valueReference="157" description="inertia about the centre of mass, xz (link-frame axes), link 4 (panda_link4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="-0.001332"/>
    </ScalarVariable>
    <ScalarVariable name="Ixz[5]" valueReference="158" description="inertia about the centre of mass, xz (link-frame axes), link 5 (panda_link5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="-0.004037"/>
    </ScalarVariable>
    <ScalarVariable name="Ixz[6]" valueReference="159" description="inertia about the centre of mass, xz (link-frame axes), link 6 (panda_link6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="-0.001158"/>
    </ScalarVariable>
    <ScalarVariable name="Ixz[7]" valueReference="160" description="inertia about the centre of mass, xz (link-frame axes), link 7 (panda_link7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="-0.001196"/>
    </ScalarVariable>
    <ScalarVariable name="Iyy[1]" valueReference="161" description="inertia about the centre of mass, yy (link-frame axes), link 1 (panda_link1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.70661"/>
    </ScalarVariable>
    <ScalarVariable name="Iyy[2]" valueReference="162" description="inertia about the centre of mass, yy (link-frame axes), link 2 (panda_link2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.02811"/>
    </ScalarVariable>
    <ScalarVariable name="Iyy[3]" valueReference="163" description="inertia about the centre of mass, yy (link-frame axes), link 3 (panda_link3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.036155"/>
    </ScalarVariable>
    <ScalarVariable name="Iyy[4]" valueReference="164" description="inertia about the centre of mass, yy (link-frame axes), link 4 (panda_link4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.019552"/>
    </ScalarVariable>
    <ScalarVariable name="Iyy[5]" valueReference="165" description="inertia about the centre of mass, yy (link-frame axes), link 5 (panda_link5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.029474"/>
    </ScalarVariable>
    <ScalarVariable name="Iyy[6]" valueReference="166" description="inertia about the centre of mass, yy (link-frame axes), link 6 (panda_link6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.004354"/>
    </ScalarVariable>
    <ScalarVariable name="Iyy[7]" valueReference="167" description="inertia about the centre of mass, yy (link-frame axes), link 7 (panda_link7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.010027"/>
    </ScalarVariable>
    <ScalarVariable name="Iyz[1]" valueReference="168" description="inertia about the centre of mass, yz (link-frame axes), link 1 (panda_link1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.019169"/>
    </ScalarVariable>
    <ScalarVariable name="Iyz[2]" valueReference="169" description="inertia about the centre of mass, yz (link-frame axes), link 2 (panda_link2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.000704"/>
    </ScalarVariable>
    <ScalarVariable name="Iyz[3]" valueReference="170" description="inertia about the centre of mass, yz (link-frame axes), link 3 (panda_link3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="-0.012805"/>
    </ScalarVariable>
    <ScalarVariable name="Iyz[4]" valueReference="171" description="inertia about the centre of mass, yz (link-frame axes), link 4 (panda_link4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.008641"/>
    </ScalarVariable>
    <ScalarVariable name="Iyz[5]" valueReference="172" description="inertia about the centre of mass, yz (link-frame axes), link 5 (panda_link5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.000229"/>
    </ScalarVariable>
    <ScalarVariable name="Iyz[6]" valueReference="173" description="inertia about the centre of mass, yz (link-frame axes), link 6 (panda_link6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.000341"/>
    </ScalarVariable>
    <ScalarVariable name="Iyz[7]" valueReference="174" description="inertia about the centre of mass, yz (link-frame axes), link 7 (panda_link7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="-0.000741"/>
    </ScalarVariable>
    <ScalarVariable name="Izz[1]" valueReference="175" description="inertia about the centre of mass, zz (link-frame axes), link 1 (panda_link1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.009117"/>
    </ScalarVariable>
    <ScalarVariable name="Izz[2]" valueReference="176" description="inertia about the centre of mass, zz (link-frame axes), link 2 (panda_link2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.025995"/>
    </ScalarVariable>
    <ScalarVariable name="Izz[3]" valueReference="177" description="inertia about the centre of mass, zz (link-frame axes), link 3 (panda_link3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.01083"/>
    </ScalarVariable>
    <ScalarVariable name="Izz[4]" valueReference="178" description="inertia about the centre of mass, zz (link-frame axes), link 4 (panda_link4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.028323"/>
    </ScalarVariable>
    <ScalarVariable name="Izz[5]" valueReference="179" description="inertia about the centre of mass, zz (link-frame axes), link 5 (panda_link5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.008627"/>
    </ScalarVariable>
    <ScalarVariable name="Izz[6]" valueReference="180" description="inertia about the centre of mass, zz (link-frame axes), link 6 (panda_link6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.005433"/>
    </ScalarVariable>
    <ScalarVariable name="Izz[7]" valueReference="181" description="inertia about the centre of mass, zz (link-frame axes), link 7 (panda_link7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.004815"/>
    </ScalarVariable>
    <ScalarVariable name="payload_m" valueReference="182" description="tool payload mass (a point mass on the last link)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="payload_com_x" valueReference="183" description="tool payload position, x in the last link's frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="payload_com_y" valueReference="184" description="tool payload position, y in the last link's frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="payload_com_z" valueReference="185" description="tool payload position, z in the last link's frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="g" valueReference="186" description="gravity (along -z of the URDF base frame)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="9.81"/>
    </ScalarVariable>
    <ScalarVariable name="coulomb_velocity" valueReference="187" description="velocity scale of the Coulomb friction smoothing Fc tanh(dq/coulomb_velocity)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="max_step" valueReference="188" description="Co-Simulation: largest internal RK4 step; a communication step h is split into ceil(h/max_step) equal steps" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.0001"/>
    </ScalarVariable>
    <ScalarVariable name="max_velocity" valueReference="189" description="Co-Simulation: the declared physical bound of the state: a step after which some |dq[i]| or |dqf[i]| exceeds it returns fmi2Discard naming it, the state left at the start of the step" causality="parameter" variability="fixed" initial="exact">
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
      <Unknown index="13" dependencies="13"/>
      <Unknown index="14" dependencies="14"/>
      <Unknown index="15" dependencies="15"/>
      <Unknown index="16" dependencies="16"/>
      <Unknown index="17" dependencies="17"/>
      <Unknown index="18" dependencies="18"/>
      <Unknown index="19" dependencies="19"/>
      <Unknown index="20" dependencies="20"/>
      <Unknown index="21" dependencies="21"/>
      <Unknown index="22" dependencies="22"/>
      <Unknown index="23" dependencies="23"/>
      <Unknown index="24" dependencies="24"/>
      <Unknown index="25" dependencies="25"/>
      <Unknown index="26" dependencies="26"/>
      <Unknown index="27" dependencies="27"/>
      <Unknown index="28" dependencies="28"/>
    </Outputs>
    <Derivatives>
      <Unknown index="29" dependencies="8"/>
      <Unknown index="30" dependencies="9"/>
      <Unknown index="31" dependencies="10"/>
      <Unknown index="32" dependencies="11"/>
      <Unknown index="33" dependencies="12"/>
      <Unknown index="34" dependencies="13"/>
      <Unknown index="35" dependencies="14"/>
      <Unknown index="36" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 64 65 66 67 68 69 70"/>
      <Unknown index="37" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 64 65 66 67 68 69 70"/>
      <Unknown index="38" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 64 65 66 67 68 69 70"/>
      <Unknown index="39" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 64 65 66 67 68 69 70"/>
      <Unknown index="40" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 64 65 66 67 68 69 70"/>
      <Unknown index="41" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 64 65 66 67 68 69 70"/>
      <Unknown index="42" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 64 65 66 67 68 69 70"/>
      <Unknown index="43" dependencies="22"/>
      <Unknown index="44" dependencies="23"/>
      <Unknown index="45" dependencies="24"/>
      <Unknown index="46" dependencies="25"/>
      <Unknown index="47" dependencies="26"/>
      <Unknown index="48" dependencies="27"/>
      <Unknown index="49" dependencies="28"/>
      <Unknown index="50" dependencies="1 15 22 57 71"/>
      <Unknown index="51" dependencies="2 16 23 58 72"/>
      <Unknown index="52" dependencies="3 17 24 59 73"/>
      <Unknown index="53" dependencies="4 18 25 60 74"/>
      <Unknown index="54" dependencies="5 19 26 61 75"/>
      <Unknown index="55" dependencies="6 20 27 62 76"/>
      <Unknown index="56" dependencies="7 21 28 63 77"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
