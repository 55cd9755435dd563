<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="FlexJointPlant3_Sensors" guid="{abe10d28-7bb3-d8fd-e6ae-355594a545db}" description="Joint sensors for 3 flexible joint(s): encoder quantization, white noise, bias and a delay of whole communication steps on q, dq, qf, dqf; velocities measured or differenced from the encoder positions" generationTool="flexjoint-fmu fmi-export 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="FlexJointPlant3_Sensors" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <ScalarVariable name="dq[1]" valueReference="3" description="true link velocity of joint 1 (the plant's output)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dq[2]" valueReference="4" description="true link velocity of joint 2 (the plant's output)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dq[3]" valueReference="5" description="true link velocity of joint 3 (the plant's output)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="qf[1]" valueReference="6" description="true motor angle (link side) of joint 1 (the plant's output)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="qf[2]" valueReference="7" description="true motor angle (link side) of joint 2 (the plant's output)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="qf[3]" valueReference="8" description="true motor angle (link side) of joint 3 (the plant's output)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dqf[1]" valueReference="9" description="true motor velocity of joint 1 (the plant's output)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dqf[2]" valueReference="10" description="true motor velocity of joint 2 (the plant's output)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dqf[3]" valueReference="11" description="true motor velocity of joint 3 (the plant's output)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="q_meas[1]" valueReference="12" description="measured link angle of joint 1: encoder count (quantized, noisy, biased), delayed by delay_samples" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="q_meas[2]" valueReference="13" description="measured link angle of joint 2: encoder count (quantized, noisy, biased), delayed by delay_samples" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="q_meas[3]" valueReference="14" description="measured link angle of joint 3: encoder count (quantized, noisy, biased), delayed by delay_samples" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="dq_meas[1]" valueReference="15" description="measured link velocity of joint 1: velocity_source 1: the input with bias and noise; 2: the difference of the measured positions over the last communication step; delayed by delay_samples" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="dq_meas[2]" valueReference="16" description="measured link velocity of joint 2: velocity_source 1: the input with bias and noise; 2: the difference of the measured positions over the last communication step; delayed by delay_samples" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="dq_meas[3]" valueReference="17" description="measured link velocity of joint 3: velocity_source 1: the input with bias and noise; 2: the difference of the measured positions over the last communication step; delayed by delay_samples" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="qf_meas[1]" valueReference="18" description="measured motor angle (link side) of joint 1: encoder count (quantized, noisy, biased), delayed by delay_samples" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="qf_meas[2]" valueReference="19" description="measured motor angle (link side) of joint 2: encoder count (quantized, noisy, biased), delayed by delay_samples" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="qf_meas[3]" valueReference="20" description="measured motor angle (link side) of joint 3: encoder count (quantized, noisy, biased), delayed by delay_samples" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="dqf_meas[1]" valueReference="21" description="measured motor velocity of joint 1: velocity_source 1: the input with bias and noise; 2: the difference of the measured positions over the last communication step; delayed by delay_samples" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="dqf_meas[2]" valueReference="22" description="measured motor velocity of joint 2: velocity_source 1: the input with bias and noise; 2: the difference of the measured positions over the last communication step; delayed by delay_samples" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="dqf_meas[3]" valueReference="23" description="measured motor velocity of joint 3: velocity_source 1: the input with bias and noise; 2: the difference of the measured positions over the last communication step; delayed by delay_samples" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="t_meas" valueReference="24" description="time the measured outputs were taken: the communication point at which the inputs they measure were set (with delay_samples = d, those of d steps before); wire it to the controller's t_meas, which then knows the measurement's age in any master's orchestration" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="counts_q[1]" valueReference="25" description="encoder resolution of q[1] in counts per revolution (a whole number; 0: no quantization); step 2 pi / counts" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="262144.0"/>
    </ScalarVariable>
    <ScalarVariable name="counts_q[2]" valueReference="26" description="encoder resolution of q[2] in counts per revolution (a whole number; 0: no quantization); step 2 pi / counts" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="262144.0"/>
    </ScalarVariable>
    <ScalarVariable name="counts_q[3]" valueReference="27" description="encoder resolution of q[3] in counts per revolution (a whole number; 0: no quantization); step 2 pi / counts" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="262144.0"/>
    </ScalarVariable>
    <ScalarVariable name="counts_qf[1]" valueReference="28" description="encoder resolution of qf[1] in counts per revolution (a whole number; 0: no quantization); step 2 pi / counts" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="262144.0"/>
    </ScalarVariable>
    <ScalarVariable name="counts_qf[2]" valueReference="29" description="encoder resolution of qf[2] in counts per revolution (a whole number; 0: no quantization); step 2 pi / counts" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="262144.0"/>
    </ScalarVariable>
    <ScalarVariable name="counts_qf[3]" valueReference="30" description="encoder resolution of qf[3] in counts per revolution (a whole number; 0: no quantization); step 2 pi / counts" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="262144.0"/>
    </ScalarVariable>
    <ScalarVariable name="sigma_q[1]" valueReference="31" description="standard deviation of the white noise on q[1]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.0" start="1e-5"/>
    </ScalarVariable>
    <ScalarVariable name="sigma_q[2]" valueReference="32" description="standard deviation of the white noise on q[2]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.0" start="1e-5"/>
    </ScalarVariable>
    <ScalarVariable name="sigma_q[3]" valueReference="33" description="standard deviation of the white noise on q[3]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.0" start="1e-5"/>
    </ScalarVariable>
    <ScalarVariable name="sigma_dq[1]" valueReference="34" description="standard deviation of the white noise on dq[1] (used when velocity_source = 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" min="0.0" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="sigma_dq[2]" valueReference="35" description="standard deviation of the white noise on dq[2] (used when velocity_source = 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" min="0.0" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="sigma_dq[3]" valueReference="36" description="standard deviation of the white noise on dq[3] (used when velocity_source = 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" min="0.0" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="sigma_qf[1]" valueReference="37" description="standard deviation of the white noise on qf[1]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.0" start="1e-5"/>
    </ScalarVariable>
    <ScalarVariable name="sigma_qf[2]" valueReference="38" description="standard deviation of the white noise on qf[2]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.0" start="1e-5"/>
    </ScalarVariable>
    <ScalarVariable name="sigma_qf[3]" valueReference="39" description="standard deviation of the white noise on qf[3]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.0" start="1e-5"/>
    </ScalarVariable>
    <ScalarVariable name="sigma_dqf[1]" valueReference="40" description="standard deviation of the white noise on dqf[1] (used when velocity_source = 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" min="0.0" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="sigma_dqf[2]" valueReference="41" description="standard deviation of the white noise on dqf[2] (used when velocity_source = 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" min="0.0" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="sigma_dqf[3]" valueReference="42" description="standard deviation of the white noise on dqf[3] (used when velocity_source = 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" min="0.0" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="bias_q[1]" valueReference="43" description="constant bias on q[1] (encoder zero offset, added before quantization)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="bias_q[2]" valueReference="44" description="constant bias on q[2] (encoder zero offset, added before quantization)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="bias_q[3]" valueReference="45" description="constant bias on q[3] (encoder zero offset, added before quantization)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="bias_dq[1]" valueReference="46" description="constant bias on dq[1] (used when velocity_source = 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="bias_dq[2]" valueReference="47" description="constant bias on dq[2] (used when velocity_source = 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="bias_dq[3]" valueReference="48" description="constant bias on dq[3] (used when velocity_source = 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="bias_qf[1]" valueReference="49" description="constant bias on qf[1] (encoder zero offset, added before quantization)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="bias_qf[2]" valueReference="50" description="constant bias on qf[2] (encoder zero offset, added before quantization)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="bias_qf[3]" valueReference="51" description="constant bias on qf[3] (encoder zero offset, added before quantization)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="bias_dqf[1]" valueReference="52" description="constant bias on dqf[1] (used when velocity_source = 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="bias_dqf[2]" valueReference="53" description="constant bias on dqf[2] (used when velocity_source = 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="bias_dqf[3]" valueReference="54" description="constant bias on dqf[3] (used when velocity_source = 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="delay_samples" valueReference="55" description="delay d in communication steps: the outputs at t_k are the measurement of the inputs at t_(k-d); the first d outputs hold the measurement of the inputs at initialization (0 ..= 10000)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="10000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed" valueReference="56" description="seed of the noise (counter-based: the noise of a sample depends only on the seed, the sample index and the signal)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
    <ScalarVariable name="velocity_source" valueReference="57" description="1: the velocity inputs with bias and noise; 2: the difference of the measured positions over the last communication step (0 at the first step)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="13" dependencies="1"/>
      <Unknown index="14" dependencies="2"/>
      <Unknown index="15" dependencies="3"/>
      <Unknown index="16" dependencies="1 4"/>
      <Unknown index="17" dependencies="2 5"/>
      <Unknown index="18" dependencies="3 6"/>
      <Unknown index="19" dependencies="7"/>
      <Unknown index="20" dependencies="8"/>
      <Unknown index="21" dependencies="9"/>
      <Unknown index="22" dependencies="7 10"/>
      <Unknown index="23" dependencies="8 11"/>
      <Unknown index="24" dependencies="9 12"/>
      <Unknown index="25" dependencies=""/>
    </Outputs>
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
      <Unknown index="25"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
