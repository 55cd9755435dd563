<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="FlexJointArm7_Sensors" guid="{10bfdc0c-c70b-d384-ca80-13521849b7da}" description="Joint sensors for 7 flexible joint(s): encoder quantization, white noise, bias and a delay of whole communication steps on q, dq, qf, dqf; velocities measured or differenced from the encoder positions" generationTool="flexjoint-fmu fmi-export 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="FlexJointArm7_Sensors" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
  <DefaultExperiment startTime="0.0" stopTime="10.0" stepSize="0.0001"/>
  <ModelVariables>
    <ScalarVariable name="q[1]" valueReference="0" description="true link angle of joint 1 (the plant's output)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[2]" valueReference="1" description="true link angle of joint 2 (the plant's output)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[3]" valueReference="2" description="true link angle of joint 3 (the plant's output)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[4]" valueReference="3" description="true link angle of joint 4 (the plant's output)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[5]" valueReference="4" description="true link angle of joint 5 (the plant's output)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[6]" valueReference="5" description="true link angle of joint 6 (the plant's output)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[7]" valueReference="6" description="true link angle of joint 7 (the plant's output)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dq[1]" valueReference="7" description="true link velocity of joint 1 (the plant's output)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dq[2]" valueReference="8" description="true link velocity of joint 2 (the plant's output)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dq[3]" valueReference="9" description="true link velocity of joint 3 (the plant's output)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dq[4]" valueReference="10" description="true link velocity of joint 4 (the plant's output)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dq[5]" valueReference="11" description="true link velocity of joint 5 (the plant's output)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dq[6]" valueReference="12" description="true link velocity of joint 6 (the plant's output)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dq[7]" valueReference="13" description="true link velocity of joint 7 (the plant's output)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="qf[1]" valueReference="14" description="true motor angle (link side) of joint 1 (the plant's output)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="qf[2]" valueReference="15" description="true motor angle (link side) of joint 2 (the plant's output)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="qf[3]" valueReference="16" description="true motor angle (link side) of joint 3 (the plant's output)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="qf[4]" valueReference="17" description="true motor angle (link side) of joint 4 (the plant's output)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="qf[5]" valueReference="18" description="true motor angle (link side) of joint 5 (the plant's output)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="qf[6]" valueReference="19" description="true motor angle (link side) of joint 6 (the plant's output)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="qf[7]" valueReference="20" description="true motor angle (link side) of joint 7 (the plant's output)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dqf[1]" valueReference="21" description="true motor velocity of joint 1 (the plant's output)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dqf[2]" valueReference="22" description="true motor velocity of joint 2 (the plant's output)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dqf[3]" valueReference="23" description="true motor velocity of joint 3 (the plant's output)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dqf[4]" valueReference="24" description="true motor velocity of joint 4 (the plant's output)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dqf[5]" valueReference="25" description="true motor velocity of joint 5 (the plant's output)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dqf[6]" valueReference="26" description="true motor velocity of joint 6 (the plant's output)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dqf[7]" valueReference="27" description="true motor velocity of joint 7 (the plant's output)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="q_meas[1]" valueReference="28" description="measured link angle of joint 1: encoder count (quantized, noisy, biased), delayed by delay_samples" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="q_meas[2]" valueReference="29" description="measured link angle of joint 2: encoder count (quantized, noisy, biased), delayed by delay_samples" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="q_meas[3]" valueReference="30" description="measured link angle of joint 3: encoder count (quantized, noisy, biased), delayed by delay_samples" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="q_meas[4]" valueReference="31" description="measured link angle of joint 4: encoder count (quantized, noisy, biased), delayed by delay_samples" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="q_meas[5]" valueReference="32" description="measured link angle of joint 5: encoder count (quantized, noisy, biased), delayed by delay_samples" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="q_meas[6]" valueReference="33" description="measured link angle of joint 6: encoder count (quantized, noisy, biased), delayed by delay_samples" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="q_meas[7]" valueReference="34" description="measured link angle of joint 7: encoder count (quantized, noisy, biased), delayed by delay_samples" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="dq_meas[1]" valueReference="35" description="measured link velocity of joint 1: velocity_source 1: the input with bias and noise; 2: the difference of the measured positions over the last communication step; delayed by delay_samples" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="dq_meas[2]" valueReference="36" description="measured link velocity of joint 2: velocity_source 1: the input with bias and noise; 2: the difference of the measured positions over the last communication step; delayed by delay_samples" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="dq_meas[3]" valueReference="37" description="measured link velocity of joint 3: velocity_source 1: the input with bias and noise; 2: the difference of the measured positions over the last communication step; delayed by delay_samples" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="dq_meas[4]" valueReference="38" description="measured link velocity of joint 4: velocity_source 1: the input with bias and noise; 2: the difference of the measured positions over the last communication step; delayed by delay_samples" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="dq_meas[5]" valueReference="39" description="measured link velocity of joint 5: velocity_source 1: the input with bias and noise; 2: the difference of the measured positions over the last communication step; delayed by delay_samples" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="dq_meas[6]" valueReference="40" description="measured link velocity of joint 6: velocity_source 1: the input with bias and noise; 2: the difference of the measured positions over the last communication step; delayed by delay_samples" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="dq_meas[7]" valueReference="41" description="measured link velocity of joint 7: velocity_source 1: the input with bias and noise; 2: the difference of the measured positions over the last communication step; delayed by delay_samples" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="qf_meas[1]" valueReference="42" description="measured motor angle (link side) of joint 1: encoder count (quantized, noisy, biased), delayed by delay_samples" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="qf_meas[2]" valueReference="43" description="measured motor angle (link side) of joint 2: encoder count (quantized, noisy, biased), delayed by delay_samples" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="qf_meas[3]" valueReference="44" description="measured motor angle (link side) of joint 3: encoder count (quantized, noisy, biased), delayed by delay_samples" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="qf_meas[4]" valueReference="45" description="measured motor angle (link side) of joint 4: encoder count (quantized, noisy, biased), delayed by delay_samples" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="qf_meas[5]" valueReference="46" description="measured motor angle (link side) of joint 5: encoder count (quantized, noisy, biased), delayed by delay_samples" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="qf_meas[6]" valueReference="47" description="measured motor angle (link side) of joint 6: encoder count (quantized, noisy, biased), delayed by delay_samples" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="qf_meas[7]" valueReference="48" description="measured motor angle (link side) of joint 7: encoder count (quantized, noisy, biased), delayed by delay_samples" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="dqf_meas[1]" valueReference="49" description="measured motor velocity of joint 1: velocity_source 1: the input with bias and noise; 2: the difference of the measured positions over the last communication step; delayed by delay_samples" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="dqf_meas[2]" valueReference="50" description="measured motor velocity of joint 2: velocity_source 1: the input with bias and noise; 2: the difference of the measured positions over the last communication step; delayed by delay_samples" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="dqf_meas[3]" valueReference="51" description="measured motor velocity of joint 3: velocity_source 1: the input with bias and noise; 2: the difference of the measured positions over the last communication step; delayed by delay_samples" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="dqf_meas[4]" valueReference="52" description="measured motor velocity of joint 4: velocity_source 1: the input with bias and noise; 2: the difference of the measured positions over the last communication step; delayed by delay_samples" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="dqf_meas[5]" valueReference="53" description="measured motor velocity of joint 5: velocity_source 1: the input with bias and noise; 2: the difference of the measured positions over the last communication step; delayed by delay_samples" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="dqf_meas[6]" valueReference="54" description="measured motor velocity of joint 6: velocity_source 1: the input with bias and noise; 2: the difference of the measured positions over the last communication step; delayed by delay_samples" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="dqf_meas[7]" valueReference="55" description="measured motor velocity of joint 7: velocity_source 1: the input with bias and noise; 2: the difference of the measured positions over the last communication step; delayed by delay_samples" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="t_meas" valueReference="56" description="time the measured outputs were taken: the communication point at which the inputs they measure were set (with delay_samples = d, those of d steps before); wire it to the controller's t_meas, which then knows the measurement's age in any master's orchestration" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="counts_q[1]" valueReference="57" description="encoder resolution of q[1] in counts per revolution (a whole number; 0: no quantization); step 2 pi / counts" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="262144.0"/>
    </ScalarVariable>
    <ScalarVariable name="counts_q[2]" valueReference="58" description="encoder resolution of q[2] in counts per revolution (a whole number; 0: no quantization); step 2 pi / counts" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="262144.0"/>
    </ScalarVariable>
    <ScalarVariable name="counts_q[3]" valueReference="59" description="encoder resolution of q[3] in counts per revolution (a whole number; 0: no quantization); step 2 pi / counts" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="262144.0"/>
    </ScalarVariable>
    <ScalarVariable name="counts_q[4]" valueReference="60" description="encoder resolution of q[4] in counts per revolution (a whole number; 0: no quantization); step 2 pi / counts" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="262144.0"/>
    </ScalarVariable>
    <ScalarVariable name="counts_q[5]" valueReference="61" description="encoder resolution of q[5] in counts per revolution (a whole number; 0: no quantization); step 2 pi / counts" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="262144.0"/>
    </ScalarVariable>
    <ScalarVariable name="counts_q[6]" valueReference="62" description="encoder resolution of q[6] in counts per revolution (a whole number; 0: no quantization); step 2 pi / counts" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="262144.0"/>
    </ScalarVariable>
    <ScalarVariable name="counts_q[7]" valueReference="63" description="encoder resolution of q[7] in counts per revolution (a whole number; 0: no quantization); step 2 pi / counts" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="262144.0"/>
    </ScalarVariable>
    <ScalarVariable name="counts_qf[1]" valueReference="64" description="encoder resolution of qf[1] in counts per revolution (a whole number; 0: no quantization); step 2 pi / counts" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="262144.0"/>
    </ScalarVariable>
    <ScalarVariable name="counts_qf[2]" valueReference="65" description="encoder resolution of qf[2] in counts per revolution (a whole number; 0: no quantization); step 2 pi / counts" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="262144.0"/>
    </ScalarVariable>
    <ScalarVariable name="counts_qf[3]" valueReference="66" description="encoder resolution of qf[3] in counts per revolution (a whole number; 0: no quantization); step 2 pi / counts" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="262144.0"/>
    </ScalarVariable>
    <ScalarVariable name="counts_qf[4]" valueReference="67" description="encoder resolution of qf[4] in counts per revolution (a whole number; 0: no quantization); step 2 pi / counts" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="262144.0"/>
    </ScalarVariable>
    <ScalarVariable name="counts_qf[5]" valueReference="68" description="encoder resolution of qf[5] in counts per revolution (a whole number; 0: no quantization); step 2 pi / counts" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="262144.0"/>
    </ScalarVariable>
    <ScalarVariable name="counts_qf[6]" valueReference="69" description="encoder resolution of qf[6] in counts per revolution (a whole number; 0: no quantization); step 2 pi / counts" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="262144.0"/>
    </ScalarVariable>
    <ScalarVariable name="counts_qf[7]" valueReference="70" description="encoder resolution of qf[7] in counts per revolution (a whole number; 0: no quantization); step 2 pi / counts" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="262144.0"/>
    </ScalarVariable>
    <ScalarVariable name="sigma_q[1]" valueReference="71" description="standard deviation of the white noise on q[1]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.0" start="1e-5"/>
    </ScalarVariable>
    <ScalarVariable name="sigma_q[2]" valueReference="72" description="standard deviation of the white noise on q[2]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.0" start="1e-5"/>
    </ScalarVariable>
    <ScalarVariable name="sigma_q[3]" valueReference="73" description="standard deviation of the white noise on q[3]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.0" start="1e-5"/>
    </ScalarVariable>
    <ScalarVariable name="sigma_q[4]" valueReference="74" description="standard deviation of the white noise on q[4]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.0" start="1e-5"/>
    </ScalarVariable>
    <ScalarVariable name="sigma_q[5]" valueReference="75" description="standard deviation of the white noise on q[5]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.0" start="1e-5"/>
    </ScalarVariable>
    <ScalarVariable name="sigma_q[6]" valueReference="76" description="standard deviation of the white noise on q[6]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.0" start="1e-5"/>
    </ScalarVariable>
    <ScalarVariable name="sigma_q[7]" valueReference="77" description="standard deviation of the white noise on q[7]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.0" start="1e-5"/>
    </ScalarVariable>
    <ScalarVariable name="sigma_dq[1]" valueReference="78" description="standard deviation of the white noise on dq[1] (used when velocity_source = 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" min="0.0" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="sigma_dq[2]" valueReference="79" description="standard deviation of the white noise on dq[2] (used when velocity_source = 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" min="0.0" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="sigma_dq[3]" valueReference="80" description="standard deviation of the white noise on dq[3] (used when velocity_source = 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" min="0.0" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="sigma_dq[4]" valueReference="81" description="standard deviation of the white noise on dq[4] (used when velocity_source = 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" min="0.0" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="sigma_dq[5]" valueReference="82" description="standard deviation of the white noise on dq[5] (used when velocity_source = 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" min="0.0" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="sigma_dq[6]" valueReference="83" description="standard deviation of the white noise on dq[6] (used when velocity_source = 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" min="0.0" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="sigma_dq[7]" valueReference="84" description="standard deviation of the white noise on dq[7] (used when velocity_source = 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" min="0.0" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="sigma_qf[1]" valueReference="85" description="standard deviation of the white noise on qf[1]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.0" start="1e-5"/>
    </ScalarVariable>
    <ScalarVariable name="sigma_qf[2]" valueReference="86" description="standard deviation of the white noise on qf[2]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.0" start="1e-5"/>
    </ScalarVariable>
    <ScalarVariable name="sigma_qf[3]" valueReference="87" description="standard deviation of the white noise on qf[3]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.0" start="1e-5"/>
    </ScalarVariable>
    <ScalarVariable name="sigma_qf[4]" valueReference="88" description="standard deviation of the white noise on qf[4]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.0" start="1e-5"/>
    </ScalarVariable>
    <ScalarVariable name="sigma_qf[5]" valueReference="89" description="standard deviation of the white noise on qf[5]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.0" start="1e-5"/>
    </ScalarVariable>
    <ScalarVariable name="sigma_qf[6]" valueReference="90" description="standard deviation of the white noise on qf[6]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.0" start="1e-5"/>
    </ScalarVariable>
    <ScalarVariable name="sigma_qf[7]" valueReference="91" description="standard deviation of the white noise on qf[7]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.0" start="1e-5"/>
    </ScalarVariable>
    <ScalarVariable name="sigma_dqf[1]" valueReference="92" description="standard deviation of the white noise on dqf[1] (used when velocity_source = 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" min="0.0" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="sigma_dqf[2]" valueReference="93" description="standard deviation of the white noise on dqf[2] (used when velocity_source = 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" min="0.0" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="sigma_dqf[3]" valueReference="94" description="standard deviation of the white noise on dqf[3] (used when velocity_source = 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" min="0.0" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="sigma_dqf[4]" valueReference="95" description="standard deviation of the white noise on dqf[4] (used when velocity_source = 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" min="0.0" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="sigma_dqf[5]" valueReference="96" description="standard deviation of the white noise on dqf[5] (used when velocity_source = 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" min="0.0" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="sigma_dqf[6]" valueReference="97" description="standard deviation of the white noise on dqf[6] (used when velocity_source = 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" min="0.0" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="sigma_dqf[7]" valueReference="98" description="standard deviation of the white noise on dqf[7] (used when velocity_source = 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" min="0.0" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="bias_q[1]" valueReference="99" description="constant bias on q[1] (encoder zero offset, added before quantization)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="bias_q[2]" valueReference="100" description="constant bias on q[2] (encoder zero offset, added before quantization)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="bias_q[3]" valueReference="101" description="constant bias on q[3] (encoder zero offset, added before quantization)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="bias_q[4]" valueReference="102" description="constant bias on q[4] (encoder zero offset, added before quantization)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="bias_q[5]" valueReference="103" description="constant bias on q[5] (encoder zero offset, added before quantization)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="bias_q[6]" valueReference="104" description="constant bias on q[6] (encoder zero offset, added before quantization)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="bias_q[7]" valueReference="105" description="constant bias on q[7] (encoder zero offset, added before quantization)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="bias_dq[1]" valueReference="106" description="constant bias on dq[1] (used when velocity_source = 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="bias_dq[2]" valueReference="107" description="constant bias on dq[2] (used when velocity_source = 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="bias_dq[3]" valueReference="108" description="constant bias on dq[3] (used when velocity_source = 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="bias_dq[4]" valueReference="109" description="constant bias on dq[4] (used when velocity_source = 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="bias_dq[5]" valueReference="110" description="constant bias on dq[5] (used when velocity_source = 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="bias_dq[6]" valueReference="111" description="constant bias on dq[6] (used when velocity_source = 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="bias_dq[7]" valueReference="112" description="constant bias on dq[7] (used when velocity_source = 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="bias_qf[1]" valueReference="113" description="constant bias on qf[1] (encoder zero offset, added before quantization)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="bias_qf[2]" valueReference="114" description="constant bias on qf[2] (encoder zero offset, added before quantization)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="bias_qf[3]" valueReference="115" description="constant bias on qf[3] (encoder zero offset, added before quantization)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="bias_qf[4]" valueReference="116" description="constant bias on qf[4] (encoder zero offset, added before quantization)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="bias_qf[5]" valueReference="117" description="constant bias on qf[5] (encoder zero offset, added before quantization)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="bias_qf[6]" valueReference="118" description="constant bias on qf[6] (encoder zero offset, added before quantization)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="bias_qf[7]" valueReference="119" description="constant bias on qf[7] (encoder zero offset, added before quantization)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="bias_dqf[1]" valueReference="120" description="constant bias on dqf[1] (used when velocity_source = 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="bias_dqf[2]" valueReference="121" description="constant bias on dqf[2] (used when velocity_source = 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="bias_dqf[3]" valueReference="122" description="constant bias on dqf[3] (used when velocity_source = 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="bias_dqf[4]" valueReference="123" description="constant bias on dqf[4] (used when velocity_source = 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="bias_dqf[5]" valueReference="124" description="constant bias on dqf[5] (used when velocity_source = 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="bias_dqf[6]" valueReference="125" description="constant bias on dqf[6] (used when velocity_source = 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="bias_dqf[7]" valueReference="126" description="constant bias on dqf[7] (used when velocity_source = 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="delay_samples" valueReference="127" description="delay d in communication steps: the outputs at t_k are the measurement of the inputs at t_(k-d); the first d outputs hold the measurement of the inputs at initialization (0 ..= 10000)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="10000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed" valueReference="128" description="seed of the noise (counter-based: the noise of a sample depends only on the seed, the sample index and the signal)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
    <ScalarVariable name="velocity_source" valueReference="129" description="1: the velocity inputs with bias and noise; 2: the difference of the measured positions over the last communication step (0 at the first step)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="29" dependencies="1"/>
      <Unknown index="30" dependencies="2"/>
      <Unknown index="31" dependencies="3"/>
      <Unknown index="32" dependencies="4"/>
      <Unknown index="33" dependencies="5"/>
      <Unknown index="34" dependencies="6"/>
      <Unknown index="35" dependencies="7"/>
      <Unknown index="36" dependencies="1 8"/>
      <Unknown index="37" dependencies="2 9"/>
      <Unknown index="38" dependencies="3 10"/>
      <Unknown index="39" dependencies="4 11"/>
      <Unknown index="40" dependencies="5 12"/>
      <Unknown index="41" dependencies="6 13"/>
      <Unknown index="42" dependencies="7 14"/>
      <Unknown index="43" dependencies="15"/>
      <Unknown index="44" dependencies="16"/>
      <Unknown index="45" dependencies="17"/>
      <Unknown index="46" dependencies="18"/>
      <Unknown index="47" dependencies="19"/>
      <Unknown index="48" dependencies="20"/>
      <Unknown index="49" dependencies="21"/>
      <Unknown index="50" dependencies="15 22"/>
      <Unknown index="51" dependencies="16 23"/>
      <Unknown index="52" dependencies="17 24"/>
      <Unknown index="53" dependencies="18 25"/>
      <Unknown index="54" dependencies="19 26"/>
      <Unknown index="55" dependencies="20 27"/>
      <Unknown index="56" dependencies="21 28"/>
      <Unknown index="57" dependencies=""/>
    </Outputs>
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
      <Unknown index="57"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
