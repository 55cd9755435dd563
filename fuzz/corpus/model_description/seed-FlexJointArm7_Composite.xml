<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="FlexJointArm7_Composite" guid="{1072b474-f8de-85e9-c128-9521873b5ed1}" description="Composite (singular-perturbation) controller u = u_s + K_v (dq - dqf) for 7 flexible joint(s), slow law PD + gravity or computed torque" generationTool="flexjoint-fmu fmi-export 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="FlexJointArm7_Composite" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <ScalarVariable name="q[1]" valueReference="0" description="measured link angle, joint 1; NaN or INF: a dropout (dropout_policy)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[2]" valueReference="1" description="measured link angle, joint 2; NaN or INF: a dropout (dropout_policy)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[3]" valueReference="2" description="measured link angle, joint 3; NaN or INF: a dropout (dropout_policy)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[4]" valueReference="3" description="measured link angle, joint 4; NaN or INF: a dropout (dropout_policy)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[5]" valueReference="4" description="measured link angle, joint 5; NaN or INF: a dropout (dropout_policy)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[6]" valueReference="5" description="measured link angle, joint 6; NaN or INF: a dropout (dropout_policy)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[7]" valueReference="6" description="measured link angle, joint 7; NaN or INF: a dropout (dropout_policy)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dq[1]" valueReference="7" description="measured link velocity, joint 1; NaN or INF: a dropout (dropout_policy)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dq[2]" valueReference="8" description="measured link velocity, joint 2; NaN or INF: a dropout (dropout_policy)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dq[3]" valueReference="9" description="measured link velocity, joint 3; NaN or INF: a dropout (dropout_policy)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dq[4]" valueReference="10" description="measured link velocity, joint 4; NaN or INF: a dropout (dropout_policy)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dq[5]" valueReference="11" description="measured link velocity, joint 5; NaN or INF: a dropout (dropout_policy)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dq[6]" valueReference="12" description="measured link velocity, joint 6; NaN or INF: a dropout (dropout_policy)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dq[7]" valueReference="13" description="measured link velocity, joint 7; NaN or INF: a dropout (dropout_policy)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="qf[1]" valueReference="14" description="measured motor angle (link side), joint 1; NaN or INF: a dropout (dropout_policy)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="qf[2]" valueReference="15" description="measured motor angle (link side), joint 2; NaN or INF: a dropout (dropout_policy)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="qf[3]" valueReference="16" description="measured motor angle (link side), joint 3; NaN or INF: a dropout (dropout_policy)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="qf[4]" valueReference="17" description="measured motor angle (link side), joint 4; NaN or INF: a dropout (dropout_policy)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="qf[5]" valueReference="18" description="measured motor angle (link side), joint 5; NaN or INF: a dropout (dropout_policy)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="qf[6]" valueReference="19" description="measured motor angle (link side), joint 6; NaN or INF: a dropout (dropout_policy)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="qf[7]" valueReference="20" description="measured motor angle (link side), joint 7; NaN or INF: a dropout (dropout_policy)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dqf[1]" valueReference="21" description="measured motor velocity, joint 1; NaN or INF: a dropout (dropout_policy)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dqf[2]" valueReference="22" description="measured motor velocity, joint 2; NaN or INF: a dropout (dropout_policy)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dqf[3]" valueReference="23" description="measured motor velocity, joint 3; NaN or INF: a dropout (dropout_policy)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dqf[4]" valueReference="24" description="measured motor velocity, joint 4; NaN or INF: a dropout (dropout_policy)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dqf[5]" valueReference="25" description="measured motor velocity, joint 5; NaN or INF: a dropout (dropout_policy)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dqf[6]" valueReference="26" description="measured motor velocity, joint 6; NaN or INF: a dropout (dropout_policy)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dqf[7]" valueReference="27" description="measured motor velocity, joint 7; NaN or INF: a dropout (dropout_policy)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="q_ref[1]" valueReference="28" description="external reference angle (used when external_reference), joint 1; NaN or INF: a dropout (dropout_policy)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="q_ref[2]" valueReference="29" description="external reference angle (used when external_reference), joint 2; NaN or INF: a dropout (dropout_policy)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="q_ref[3]" valueReference="30" description="external reference angle (used when external_reference), joint 3; NaN or INF: a dropout (dropout_policy)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="q_ref[4]" valueReference="31" description="external reference angle (used when external_reference), joint 4; NaN or INF: a dropout (dropout_policy)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="q_ref[5]" valueReference="32" description="external reference angle (used when external_reference), joint 5; NaN or INF: a dropout (dropout_policy)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="q_ref[6]" valueReference="33" description="external reference angle (used when external_reference), joint 6; NaN or INF: a dropout (dropout_policy)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="q_ref[7]" valueReference="34" description="external reference angle (used when external_reference), joint 7; NaN or INF: a dropout (dropout_policy)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dq_ref[1]" valueReference="35" description="external reference velocity (used when external_reference), joint 1; NaN or INF: a dropout (dropout_policy)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dq_ref[2]" valueReference="36" description="external reference velocity (used when external_reference), joint 2; NaN or INF: a dropout (dropout_policy)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dq_ref[3]" valueReference="37" description="external reference velocity (used when external_reference), joint 3; NaN or INF: a dropout (dropout_policy)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dq_ref[4]" valueReference="38" description="external reference velocity (used when external_reference), joint 4; NaN or INF: a dropout (dropout_policy)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dq_ref[5]" valueReference="39" description="external reference velocity (used when external_reference), joint 5; NaN or INF: a dropout (dropout_policy)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dq_ref[6]" valueReference="40" description="external reference velocity (used when external_reference), joint 6; NaN or INF: a dropout (dropout_policy)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dq_ref[7]" valueReference="41" description="external reference velocity (used when external_reference), joint 7; NaN or INF: a dropout (dropout_policy)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ddq_ref[1]" valueReference="42" description="external reference acceleration (used when external_reference), joint 1; NaN or INF: a dropout (dropout_policy)" causality="input" variability="continuous">
      <Real unit="rad/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ddq_ref[2]" valueReference="43" description="external reference acceleration (used when external_reference), joint 2; NaN or INF: a dropout (dropout_policy)" causality="input" variability="continuous">
      <Real unit="rad/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ddq_ref[3]" valueReference="44" description="external reference acceleration (used when external_reference), joint 3; NaN or INF: a dropout (dropout_policy)" causality="input" variability="continuous">
      <Real unit="rad/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ddq_ref[4]" valueReference="45" description="external reference acceleration (used when external_reference), joint 4; NaN or INF: a dropout (dropout_policy)" causality="input" variability="continuous">
      <Real unit="rad/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ddq_ref[5]" valueReference="46" description="external reference acceleration (used when external_reference), joint 5; NaN or INF: a dropout (dropout_policy)" causality="input" variability="continuous">
      <Real unit="rad/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ddq_ref[6]" valueReference="47" description="external reference acceleration (used when external_reference), joint 6; NaN or INF: a dropout (dropout_policy)" causality="input" variability="continuous">
      <Real unit="rad/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ddq_ref[7]" valueReference="48" description="external reference acceleration (used when external_reference), joint 7; NaN or INF: a dropout (dropout_policy)" causality="input" variability="continuous">
      <Real unit="rad/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="t_meas" valueReference="49" description="time the measured inputs were taken (JointSensors' t_meas): the prediction starts there; a value outside the last 32 communication steps (the default -INF, an unconnected input) means taken at the communication point they are set at" causality="input" variability="continuous">
      <Real unit="s" start="-INF"/>
    </ScalarVariable>
    <ScalarVariable name="u[1]" valueReference="50" description="motor torque command until the next communication point (output_timing: sampled, from the inputs set before the last step; feedthrough, from the inputs set at this point), joint 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="u[2]" valueReference="51" description="motor torque command until the next communication point (output_timing: sampled, from the inputs set before the last step; feedthrough, from the inputs set at this point), joint 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="u[3]" valueReference="52" description="motor torque command until the next communication point (output_timing: sampled, from the inputs set before the last step; feedthrough, from the inputs set at this point), joint 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="u[4]" valueReference="53" description="motor torque command until the next communication point (output_timing: sampled, from the inputs set before the last step; feedthrough, from the inputs set at this point), joint 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="u[5]" valueReference="54" description="motor torque command until the next communication point (output_timing: sampled, from the inputs set before the last step; feedthrough, from the inputs set at this point), joint 5" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="u[6]" valueReference="55" description="motor torque command until the next communication point (output_timing: sampled, from the inputs set before the last step; feedthrough, from the inputs set at this point), joint 6" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="u[7]" valueReference="56" description="motor torque command until the next communication point (output_timing: sampled, from the inputs set before the last step; feedthrough, from the inputs set at this point), joint 7" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="q_d[1]" valueReference="57" description="reference in use, joint 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="q_d[2]" valueReference="58" description="reference in use, joint 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="q_d[3]" valueReference="59" description="reference in use, joint 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="q_d[4]" valueReference="60" description="reference in use, joint 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="q_d[5]" valueReference="61" description="reference in use, joint 5" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="q_d[6]" valueReference="62" description="reference in use, joint 6" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="q_d[7]" valueReference="63" description="reference in use, joint 7" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="e[1]" valueReference="64" description="tracking error q - q_d, joint 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="e[2]" valueReference="65" description="tracking error q - q_d, joint 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="e[3]" valueReference="66" description="tracking error q - q_d, joint 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="e[4]" valueReference="67" description="tracking error q - q_d, joint 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="e[5]" valueReference="68" description="tracking error q - q_d, joint 5" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="e[6]" valueReference="69" description="tracking error q - q_d, joint 6" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="e[7]" valueReference="70" description="tracking error q - q_d, joint 7" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="q_cmd[1]" valueReference="71" description="reference the law tracks: the shaped start (start_shaping), else q_d, joint 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="q_cmd[2]" valueReference="72" description="reference the law tracks: the shaped start (start_shaping), else q_d, joint 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="q_cmd[3]" valueReference="73" description="reference the law tracks: the shaped start (start_shaping), else q_d, joint 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="q_cmd[4]" valueReference="74" description="reference the law tracks: the shaped start (start_shaping), else q_d, joint 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="q_cmd[5]" valueReference="75" description="reference the law tracks: the shaped start (start_shaping), else q_d, joint 5" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="q_cmd[6]" valueReference="76" description="reference the law tracks: the shaped start (start_shaping), else q_d, joint 6" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="q_cmd[7]" valueReference="77" description="reference the law tracks: the shaped start (start_shaping), else q_d, joint 7" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="dropouts" valueReference="78" description="communication points so far at which a measured input was not finite and its last valid value was used" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="external_reference" valueReference="79" description="false: built-in q_d = ref_offset + ref_amplitude sin(ref_omega t + ref_phase) + ref_amplitude2 sin(ref_omega2 t + ref_phase2); true: the q_ref, dq_ref, ddq_ref inputs" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="ref_amplitude[1]" valueReference="80" description="amplitude of the built-in reference" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="ref_amplitude[2]" valueReference="81" description="amplitude of the built-in reference" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="ref_amplitude[3]" valueReference="82" description="amplitude of the built-in reference" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="ref_amplitude[4]" valueReference="83" description="amplitude of the built-in reference" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="ref_amplitude[5]" valueReference="84" description="amplitude of the built-in reference" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="ref_amplitude[6]" valueReference="85" description="amplitude of the built-in reference" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="ref_amplitude[7]" valueReference="86" description="amplitude of the built-in reference" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="ref_omega[1]" valueReference="87" description="angular frequency of the built-in reference" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="ref_omega[2]" valueReference="88" description="angular frequency of the built-in reference" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="ref_omega[3]" valueReference="89" description="angular frequency of the built-in reference" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="ref_omega[4]" valueReference="90" description="angular frequency of the built-in reference" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="ref_omega[5]" valueReference="91" description="angular frequency of the built-in reference" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="ref_omega[6]" valueReference="92" description="angular frequency of the built-in reference" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="ref_omega[7]" valueReference="93" description="angular frequency of the built-in reference" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="ref_phase[1]" valueReference="94" description="phase of the built-in reference" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ref_phase[2]" valueReference="95" description="phase of the built-in reference" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ref_phase[3]" valueReference="96" description="phase of the built-in reference" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ref_phase[4]" valueReference="97" description="phase of the built-in reference" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ref_phase[5]" valueReference="98" description="phase of the built-in reference" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ref_phase[6]" valueReference="99" description="phase of the built-in reference" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ref_phase[7]" valueReference="100" description="phase of the built-in reference" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ref_offset[1]" valueReference="101" description="offset of the built-in reference" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ref_offset[2]" valueReference="102" description="offset of the built-in reference" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="-0.7853981633974483"/>
    </ScalarVariable>
    <ScalarVariable name="ref_offset[3]" valueReference="103" description="offset of the built-in reference" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ref_offset[4]" valueReference="104" description="offset of the built-in reference" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="-2.356194490192345"/>
    </ScalarVariable>
    <ScalarVariable name="ref_offset[5]" valueReference="105" description="offset of the built-in reference" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ref_offset[6]" valueReference="106" description="offset of the built-in reference" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="ref_offset[7]" valueReference="107" description="offset of the built-in reference" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.7853981633974483"/>
    </ScalarVariable>
    <ScalarVariable name="ref_amplitude2[1]" valueReference="108" description="amplitude of the built-in reference's second sine (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ref_amplitude2[2]" valueReference="109" description="amplitude of the built-in reference's second sine (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ref_amplitude2[3]" valueReference="110" description="amplitude of the built-in reference's second sine (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ref_amplitude2[4]" valueReference="111" description="amplitude of the built-in reference's second sine (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ref_amplitude2[5]" valueReference="112" description="amplitude of the built-in reference's second sine (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ref_amplitude2[6]" valueReference="113" description="amplitude of the built-in reference's second sine (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ref_amplitude2[7]" valueReference="114" description="amplitude of the built-in reference's second sine (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ref_omega2[1]" valueReference="115" description="angular frequency of the built-in reference's second sine" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ref_omega2[2]" valueReference="116" description="angular frequency of the built-in reference's second sine" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ref_omega2[3]" valueReference="117" description="angular frequency of the built-in reference's second sine" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ref_omega2[4]" valueReference="118" description="angular frequency of the built-in reference's second sine" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ref_omega2[5]" valueReference="119" description="angular frequency of the built-in reference's second sine" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ref_omega2[6]" valueReference="120" description="angular frequency of the built-in reference's second sine" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ref_omega2[7]" valueReference="121" description="angular frequency of the built-in reference's second sine" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ref_phase2[1]" valueReference="122" description="phase of the built-in reference's second sine" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ref_phase2[2]" valueReference="123" description="phase of the built-in reference's second sine" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ref_phase2[3]" valueReference="124" description="phase of the built-in reference's second sine" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ref_phase2[4]" valueReference="125" description="phase of the built-in reference's second sine" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ref_phase2[5]" valueReference="126" description="phase of the built-in reference's second sine" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ref_phase2[6]" valueReference="127" description="phase of the built-in reference's second sine" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ref_phase2[7]" valueReference="128" description="phase of the built-in reference's second sine" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="u_max[1]" valueReference="129" description="torque limit: |u| &lt;= u_max at every instant (INF: no limit)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="87.0"/>
    </ScalarVariable>
    <ScalarVariable name="u_max[2]" valueReference="130" description="torque limit: |u| &lt;= u_max at every instant (INF: no limit)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="87.0"/>
    </ScalarVariable>
    <ScalarVariable name="u_max[3]" valueReference="131" description="torque limit: |u| &lt;= u_max at every instant (INF: no limit)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="87.0"/>
    </ScalarVariable>
    <ScalarVariable name="u_max[4]" valueReference="132" description="torque limit: |u| &lt;= u_max at every instant (INF: no limit)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="87.0"/>
    </ScalarVariable>
    <ScalarVariable name="u_max[5]" valueReference="133" description="torque limit: |u| &lt;= u_max at every instant (INF: no limit)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="12.0"/>
    </ScalarVariable>
    <ScalarVariable name="u_max[6]" valueReference="134" description="torque limit: |u| &lt;= u_max at every instant (INF: no limit)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="12.0"/>
    </ScalarVariable>
    <ScalarVariable name="u_max[7]" valueReference="135" description="torque limit: |u| &lt;= u_max at every instant (INF: no limit)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="12.0"/>
    </ScalarVariable>
    <ScalarVariable name="e_max" valueReference="136" description="the loop is lost when a measured |q - q_cmd| grows more than e_max above the smallest it has been since the start (a start far from the command is not a lost loop): fmi2DoStep returns fmi2Discard naming the joint (INF: never)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="start_shaping" valueReference="137" description="shaped start, used when every u_max is finite and the built-in reference is in use: the law tracks q_cmd, the nominal model's best start from the measured state at the first sample under |u| &lt;= start_margin u_max, joined to q_d by t0 + 1.2 start_time; q_d and e stay the requested trajectory" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="start_time" valueReference="138" description="time after the first sample within which the planned start joins q_d (then a quintic fade of the small residual over start_time / 5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="start_margin" valueReference="139" description="fraction of u_max the start plan may use on the nominal model (0 &lt; start_margin &lt;= 1)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.9"/>
    </ScalarVariable>
    <ScalarVariable name="start_piece" valueReference="140" description="length of the start plan's constant-torque pieces (start_time / start_piece a whole number &lt;= 200)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.005"/>
    </ScalarVariable>
    <ScalarVariable name="start_smoothing" valueReference="141" description="weight rho of the torque rate in the plan's cost int (q - q_d)^2 dt + rho int (du/dt)^2 dt, in rad2.s2/(N.m)2 (0: the bang-bang bounded least-squares optimum)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1e-11"/>
    </ScalarVariable>
    <ScalarVariable name="nom_I[1]" valueReference="142" description="nominal model: link inertia about the joint (start plan, prediction; the RNN-DSC laws' slow inertia nom_I + nom_J and loop gains, law 2's where paper.loop_inertia is 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.34891530239275503"/>
    </ScalarVariable>
    <ScalarVariable name="nom_I[2]" valueReference="143" description="nominal model: link inertia about the joint (start plan, prediction; the RNN-DSC laws' slow inertia nom_I + nom_J and loop gains, law 2's where paper.loop_inertia is 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.7474957372833209"/>
    </ScalarVariable>
    <ScalarVariable name="nom_I[3]" valueReference="144" description="nominal model: link inertia about the joint (start plan, prediction; the RNN-DSC laws' slow inertia nom_I + nom_J and loop gains, law 2's where paper.loop_inertia is 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.37090823790683725"/>
    </ScalarVariable>
    <ScalarVariable name="nom_I[4]" valueReference="145" description="nominal model: link inertia about the joint (start plan, prediction; the RNN-DSC laws' slow inertia nom_I + nom_J and loop gains, law 2's where paper.loop_inertia is 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.5955218844725602"/>
    </ScalarVariable>
    <ScalarVariable name="nom_I[5]" valueReference="146" description="nominal model: link inertia about the joint (start plan, prediction; the RNN-DSC laws' slow inertia nom_I + nom_J and loop gains, law 2's where paper.loop_inertia is 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.023079130798919573"/>
    </ScalarVariable>
    <ScalarVariable name="nom_I[6]" valueReference="147" description="nominal model: link inertia about the joint (start plan, prediction; the RNN-DSC laws' slow inertia nom_I + nom_J and loop gains, law 2's where paper.loop_inertia is 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.027657558033380075"/>
    </ScalarVariable>
    <ScalarVariable name="nom_I[7]" valueReference="148" description="nominal model: link inertia about the joint (start plan, prediction; the RNN-DSC laws' slow inertia nom_I + nom_J and loop gains, law 2's where paper.loop_inertia is 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.004850713028748177"/>
    </ScalarVariable>
    <ScalarVariable name="nom_J[1]" valueReference="149" description="nominal model: motor inertia" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="nom_J[2]" valueReference="150" description="nominal model: motor inertia" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="nom_J[3]" valueReference="151" description="nominal model: motor inertia" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.4"/>
    </ScalarVariable>
    <ScalarVariable name="nom_J[4]" valueReference="152" description="nominal model: motor inertia" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.4"/>
    </ScalarVariable>
    <ScalarVariable name="nom_J[5]" valueReference="153" description="nominal model: motor inertia" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.15"/>
    </ScalarVariable>
    <ScalarVariable name="nom_J[6]" valueReference="154" description="nominal model: motor inertia" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.15"/>
    </ScalarVariable>
    <ScalarVariable name="nom_J[7]" valueReference="155" description="nominal model: motor inertia" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.15"/>
    </ScalarVariable>
    <ScalarVariable name="nom_K[1]" valueReference="156" description="nominal model: joint stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" start="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="nom_K[2]" valueReference="157" description="nominal model: joint stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" start="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="nom_K[3]" valueReference="158" description="nominal model: joint stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" start="8000.0"/>
    </ScalarVariable>
    <ScalarVariable name="nom_K[4]" valueReference="159" description="nominal model: joint stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" start="8000.0"/>
    </ScalarVariable>
    <ScalarVariable name="nom_K[5]" valueReference="160" description="nominal model: joint stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" start="3000.0"/>
    </ScalarVariable>
    <ScalarVariable name="nom_K[6]" valueReference="161" description="nominal model: joint stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" start="3000.0"/>
    </ScalarVariable>
    <ScalarVariable name="nom_K[7]" valueReference="162" description="nominal model: joint stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" start="3000.0"/>
    </ScalarVariable>
    <ScalarVariable name="nom_Mgl[1]" valueReference="163" description="nominal model: gravity coefficient m g lc (the plan linearises it at the start angle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="nom_Mgl[2]" valueReference="164" description="nominal model: gravity coefficient m g lc (the plan linearises it at the start angle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="nom_Mgl[3]" valueReference="165" description="nominal model: gravity coefficient m g lc (the plan linearises it at the start angle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="nom_Mgl[4]" valueReference="166" description="nominal model: gravity coefficient m g lc (the plan linearises it at the start angle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="nom_Mgl[5]" valueReference="167" description="nominal model: gravity coefficient m g lc (the plan linearises it at the start angle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="nom_Mgl[6]" valueReference="168" description="nominal model: gravity coefficient m g lc (the plan linearises it at the start angle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="nom_Mgl[7]" valueReference="169" description="nominal model: gravity coefficient m g lc (the plan linearises it at the start angle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="nom_Fv[1]" valueReference="170" description="nominal model: link-side viscous friction" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="nom_Fv[2]" valueReference="171" description="nominal model: link-side viscous friction" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="nom_Fv[3]" valueReference="172" description="nominal model: link-side viscous friction" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="nom_Fv[4]" valueReference="173" description="nominal model: link-side viscous friction" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="nom_Fv[5]" valueReference="174" description="nominal model: link-side viscous friction" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="nom_Fv[6]" valueReference="175" description="nominal model: link-side viscous friction" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="nom_Fv[7]" valueReference="176" description="nominal model: link-side viscous friction" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="nom_B[1]" valueReference="177" description="nominal model: motor-side viscous damping" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="nom_B[2]" valueReference="178" description="nominal model: motor-side viscous damping" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="nom_B[3]" valueReference="179" description="nominal model: motor-side viscous damping" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="nom_B[4]" valueReference="180" description="nominal model: motor-side viscous damping" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="nom_B[5]" valueReference="181" description="nominal model: motor-side viscous damping" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="nom_B[6]" valueReference="182" description="nominal model: motor-side viscous damping" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="nom_B[7]" valueReference="183" description="nominal model: motor-side viscous damping" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="velocity_estimation" valueReference="184" description="false: the law uses the dq, dqf inputs; true: they are ignored and the controller estimates the velocities from q, qf (an alpha-beta filter per channel with both poles at exp(-velocity_bandwidth h), each prediction over the step actually taken)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="velocity_bandwidth" valueReference="185" description="bandwidth of the velocity estimator (velocity_estimation = true); with the paper's law it runs at least at 6 / h at step h" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="200.0"/>
    </ScalarVariable>
    <ScalarVariable name="dropout_policy" valueReference="186" description="a non-finite measured input (q, dq, qf, dqf, with external_reference q_ref, dq_ref, ddq_ref): 1 = hold its last valid value, log a warning (fmi2DoStep returns fmi2Warning) and count it in dropouts; 2 = fmi2DoStep returns fmi2Error naming it" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="dropout_limit" valueReference="187" description="with dropout_policy = 1: more consecutive samples with a held value than this end the step with fmi2Discard naming the count" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="1000000" start="10"/>
    </ScalarVariable>
    <ScalarVariable name="output_timing" valueReference="188" description="when u is computed: 1 = sampled, u at t_k is fixed by the step that ends at t_k from the inputs set before it, carried forward to t_k on the nominal model (no direct feedthrough: every master's orchestration gives the same loop); 2 = direct feedthrough, u at t_k from the inputs set at t_k; 0 = the law's own (the real-loop law sampled, the paper's law and the composite feedthrough)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="slow_law" valueReference="189" description="the composite's slow law: 1 = PD plus gravity compensation, 2 = computed torque" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="inertia[1]" valueReference="190" description="nominal rigid inertia I + J of the slow model" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.848915302392755"/>
    </ScalarVariable>
    <ScalarVariable name="inertia[2]" valueReference="191" description="nominal rigid inertia I + J of the slow model" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="1.2474957372833209"/>
    </ScalarVariable>
    <ScalarVariable name="inertia[3]" valueReference="192" description="nominal rigid inertia I + J of the slow model" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.7709082379068373"/>
    </ScalarVariable>
    <ScalarVariable name="inertia[4]" valueReference="193" description="nominal rigid inertia I + J of the slow model" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.9955218844725602"/>
    </ScalarVariable>
    <ScalarVariable name="inertia[5]" valueReference="194" description="nominal rigid inertia I + J of the slow model" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.17307913079891957"/>
    </ScalarVariable>
    <ScalarVariable name="inertia[6]" valueReference="195" description="nominal rigid inertia I + J of the slow model" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.17765755803338007"/>
    </ScalarVariable>
    <ScalarVariable name="inertia[7]" valueReference="196" description="nominal rigid inertia I + J of the slow model" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.15485071302874817"/>
    </ScalarVariable>
    <ScalarVariable name="mgl[1]" valueReference="197" description="nominal gravity coefficient Mgl of the slow model" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mgl[2]" valueReference="198" description="nominal gravity coefficient Mgl of the slow model" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mgl[3]" valueReference="199" description="nominal gravity coefficient Mgl of the slow model" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mgl[4]" valueReference="200" description="nominal gravity coefficient Mgl of the slow model" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mgl[5]" valueReference="201" description="nominal gravity coefficient Mgl of the slow model" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mgl[6]" valueReference="202" description="nominal gravity coefficient Mgl of the slow model" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mgl[7]" valueReference="203" description="nominal gravity coefficient Mgl of the slow model" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="damping[1]" valueReference="204" description="nominal viscous damping Fv + B of the slow model" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="2.1"/>
    </ScalarVariable>
    <ScalarVariable name="damping[2]" valueReference="205" description="nominal viscous damping Fv + B of the slow model" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="2.1"/>
    </ScalarVariable>
    <ScalarVariable name="damping[3]" valueReference="206" description="nominal viscous damping Fv + B of the slow model" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="1.6"/>
    </ScalarVariable>
    <ScalarVariable name="damping[4]" valueReference="207" description="nominal viscous damping Fv + B of the slow model" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="1.6"/>
    </ScalarVariable>
    <ScalarVariable name="damping[5]" valueReference="208" description="nominal viscous damping Fv + B of the slow model" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="0.6"/>
    </ScalarVariable>
    <ScalarVariable name="damping[6]" valueReference="209" description="nominal viscous damping Fv + B of the slow model" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="0.6"/>
    </ScalarVariable>
    <ScalarVariable name="damping[7]" valueReference="210" description="nominal viscous damping Fv + B of the slow model" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="0.6"/>
    </ScalarVariable>
    <ScalarVariable name="omega_n[1]" valueReference="211" description="slow-loop natural frequency" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="33.08860284438767"/>
    </ScalarVariable>
    <ScalarVariable name="omega_n[2]" valueReference="212" description="slow-loop natural frequency" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="27.404471551234117"/>
    </ScalarVariable>
    <ScalarVariable name="omega_n[3]" valueReference="213" description="slow-loop natural frequency" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="30.582596909191672"/>
    </ScalarVariable>
    <ScalarVariable name="omega_n[4]" valueReference="214" description="slow-loop natural frequency" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="27.42728376438569"/>
    </ScalarVariable>
    <ScalarVariable name="omega_n[5]" valueReference="215" description="slow-loop natural frequency" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="58.09234199104928"/>
    </ScalarVariable>
    <ScalarVariable name="omega_n[6]" valueReference="216" description="slow-loop natural frequency" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="53.76395202138387"/>
    </ScalarVariable>
    <ScalarVariable name="omega_n[7]" valueReference="217" description="slow-loop natural frequency" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="zeta[1]" valueReference="218" description="slow-loop damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="zeta[2]" valueReference="219" description="slow-loop damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="zeta[3]" valueReference="220" description="slow-loop damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="zeta[4]" valueReference="221" description="slow-loop damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="zeta[5]" valueReference="222" description="slow-loop damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="zeta[6]" valueReference="223" description="slow-loop damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="zeta[7]" valueReference="224" description="slow-loop damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[1]" valueReference="225" description="fast-loop gain of u = u_s + K_v (dq - dqf)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="66.17720568877535"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[2]" valueReference="226" description="fast-loop gain of u = u_s + K_v (dq - dqf)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="54.808943102468234"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[3]" valueReference="227" description="fast-loop gain of u = u_s + K_v (dq - dqf)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="48.932155054706676"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[4]" valueReference="228" description="fast-loop gain of u = u_s + K_v (dq - dqf)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="43.88365402301711"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[5]" valueReference="229" description="fast-loop gain of u = u_s + K_v (dq - dqf)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="34.85540519462957"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[6]" valueReference="230" description="fast-loop gain of u = u_s + K_v (dq - dqf)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="32.258371212830326"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[7]" valueReference="231" description="fast-loop gain of u = u_s + K_v (dq - dqf)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="37.5"/>
    </ScalarVariable>
    <ScalarVariable name="K_i[1]" valueReference="232" description="integral gain of the slow loop, u_I' = inertia K_i e + (u - u_unsat) / T_t (0: no integrator, the law is static)" causality="parameter" variability="fixed" initial="exact">
      <Real start="10868.173015238188"/>
    </ScalarVariable>
    <ScalarVariable name="K_i[2]" valueReference="233" description="integral gain of the slow loop, u_I' = inertia K_i e + (u - u_unsat) / T_t (0: no integrator, the law is static)" causality="parameter" variability="fixed" initial="exact">
      <Real start="6174.269048721934"/>
    </ScalarVariable>
    <ScalarVariable name="K_i[3]" valueReference="234" description="integral gain of the slow loop, u_I' = inertia K_i e + (u - u_unsat) / T_t (0: no integrator, the law is static)" causality="parameter" variability="fixed" initial="exact">
      <Real start="8581.12713709326"/>
    </ScalarVariable>
    <ScalarVariable name="K_i[4]" valueReference="235" description="integral gain of the slow loop, u_I' = inertia K_i e + (u - u_unsat) / T_t (0: no integrator, the law is static)" causality="parameter" variability="fixed" initial="exact">
      <Real start="6189.700766145907"/>
    </ScalarVariable>
    <ScalarVariable name="K_i[5]" valueReference="236" description="integral gain of the slow loop, u_I' = inertia K_i e + (u - u_unsat) / T_t (0: no integrator, the law is static)" causality="parameter" variability="fixed" initial="exact">
      <Real start="58813.619959982876"/>
    </ScalarVariable>
    <ScalarVariable name="K_i[6]" valueReference="237" description="integral gain of the slow loop, u_I' = inertia K_i e + (u - u_unsat) / T_t (0: no integrator, the law is static)" causality="parameter" variability="fixed" initial="exact">
      <Real start="46622.41966554049"/>
    </ScalarVariable>
    <ScalarVariable name="K_i[7]" valueReference="238" description="integral gain of the slow loop, u_I' = inertia K_i e + (u - u_unsat) / T_t (0: no integrator, the law is static)" causality="parameter" variability="fixed" initial="exact">
      <Real start="300000.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_t[1]" valueReference="239" description="back-calculation (anti-windup) time constant of the integral term" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="T_t[2]" valueReference="240" description="back-calculation (anti-windup) time constant of the integral term" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="T_t[3]" valueReference="241" description="back-calculation (anti-windup) time constant of the integral term" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="T_t[4]" valueReference="242" description="back-calculation (anti-windup) time constant of the integral term" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="T_t[5]" valueReference="243" description="back-calculation (anti-windup) time constant of the integral term" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="T_t[6]" valueReference="244" description="back-calculation (anti-windup) time constant of the integral term" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="T_t[7]" valueReference="245" description="back-calculation (anti-windup) time constant of the integral term" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="reference_feedforward" valueReference="246" description="true: outside the planned start the built-in reference's flat point replaces the rigid-model feedforward as start_feedforward's plan does: u = u_ref + u_I + inertia (omega_n^2 e + 2 zeta omega_n de) + K_v ((dq - dqf) - (dq_d - dqf_ref)), with the nominal elastic joint's input u_ref and motor rate dqf_ref along q_d (qf_ref = q_d + (nom_I q_d'' + nom_Mgl sin q_d + nom_Fv q_d') / nom_K, u_ref = nom_J qf_ref'' + nom_B qf_ref' + nom_K (qf_ref - q_d)); false: the slow law's own feedforward; not with external_reference" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="start_feedforward" valueReference="247" description="with start_shaping = true (needed): while the planned start lasts (t0 &lt;= t &lt; t0 + start_time) the plan's torque replaces the rigid-model feedforward, u = u_plan + u_I + inertia (omega_n^2 e + 2 zeta omega_n de) + K_v ((dq - dqf) - (dq_plan - dqf_plan)), e against q_cmd; false: the law tracks q_cmd with its own feedforward" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="51" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50"/>
      <Unknown index="52" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50"/>
      <Unknown index="53" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50"/>
      <Unknown index="54" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50"/>
      <Unknown index="55" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50"/>
      <Unknown index="56" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50"/>
      <Unknown index="57" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50"/>
      <Unknown index="58" dependencies="29"/>
      <Unknown index="59" dependencies="30"/>
      <Unknown index="60" dependencies="31"/>
      <Unknown index="61" dependencies="32"/>
      <Unknown index="62" dependencies="33"/>
      <Unknown index="63" dependencies="34"/>
      <Unknown index="64" dependencies="35"/>
      <Unknown index="65" dependencies="1 29"/>
      <Unknown index="66" dependencies="2 30"/>
      <Unknown index="67" dependencies="3 31"/>
      <Unknown index="68" dependencies="4 32"/>
      <Unknown index="69" dependencies="5 33"/>
      <Unknown index="70" dependencies="6 34"/>
      <Unknown index="71" dependencies="7 35"/>
      <Unknown index="72" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50"/>
      <Unknown index="73" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50"/>
      <Unknown index="74" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50"/>
      <Unknown index="75" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50"/>
      <Unknown index="76" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50"/>
      <Unknown index="77" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50"/>
      <Unknown index="78" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50"/>
      <Unknown index="79" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
