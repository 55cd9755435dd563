<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="JointSensors2" guid="{55d4cd61-4846-6657-8ee1-1f178e59948d}" description="Joint sensors for 2 flexible joint(s): encoder quantization, white noise, bias and a delay of whole communication steps on q, dq, qf, dqf; velocities measured or differenced from the encoder positions" generationTool="flexjoint-fmu fmi-export 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="JointSensors2" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <ScalarVariable name="dq[1]" valueReference="2" description="true link velocity of joint 1 (the plant's output)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dq[2]" valueReference="3" description="true link velocity of joint 2 (the plant's output)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="qf[1]" valueReference="4" description="true motor angle (link side) of joint 1 (the plant's output)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="qf[2]" valueReference="5" description="true motor angle (link side) of joint 2 (the plant's output)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dqf[1]" valueReference="6" description="true motor velocity of joint 1 (the plant's output)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dqf[2]" valueReference="7" description="true motor velocity of joint 2 (the plant's output)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="q_meas[1]" valueReference="8" description="measured link angle of joint 1: encoder count (quantized, noisy, biased), delayed by delay_samples" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="q_meas[2]" valueReference="9" description="measured link angle of joint 2: encoder count (quantized, noisy, biased), delayed by delay_samples" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="dq_meas[1]" valueReference="10" description="measured link velocity of joint 1: velocity_source 1: the input with bias and noise; 2: the difference of the measured positions over the last communication step; delayed by delay_samples" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="dq_meas[2]" valueReference="11" description="measured link velocity of joint 2: velocity_source 1: the input with bias and noise; 2: the difference of the measured positions over the last communication step; delayed by delay_samples" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="qf_meas[1]" valueReference="12" description="measured motor angle (link side) of joint 1: encoder count (quantized, noisy, biased), delayed by delay_samples" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="qf_meas[2]" valueReference="13" description="measured motor angle (link side) of joint 2: encoder count (quantized, noisy, biased), delayed by delay_samples" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="dqf_meas[1]" valueReference="14" description="measured motor velocity of joint 1: velocity_source 1: the input with bias and noise; 2: the difference of the measured positions over the last communication step; delayed by delay_samples" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="dqf_meas[2]" valueReference="15" description="measured motor velocity of joint 2: velocity_source 1: the input with bias and noise; 2: the difference of the measured positions over the last communication step; delayed by delay_samples" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="t_meas" valueReference="16" description="time the measured outputs were taken: the communication point at which the inputs they measure were set (with delay_samples = d, those of d steps before); wire it to the controller's t_meas, which then knows the measurement's age in any master's orchestration" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="counts_q[1]" valueReference="17" description="encoder resolution of q[1] in counts per revolution (a whole number; 0: no quantization); step 2 pi / counts" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="262144.0"/>
    </ScalarVariable>
    <ScalarVariable name="counts_q[2]" valueReference="18" description="encoder resolution of q[2] in counts per revolution (a whole number; 0: no quantization); step 2 pi / counts" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="262144.0"/>
    </ScalarVariable>
    <ScalarVariable name="counts_qf[1]" valueReference="19" description="encoder resolution of qf[1] in counts per revolution (a whole number; 0: no quantization); step 2 pi / counts" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="262144.0"/>
    </ScalarVariable>
    <ScalarVariable name="counts_qf[2]" valueReference="20" description="encoder resolution of qf[2] in counts per revolution (a whole number; 0: no quantization); step 2 pi / counts" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="262144.0"/>
    </ScalarVariable>
    <ScalarVariable name="sigma_q[1]" valueReference="21" description="standard deviation of the white noise on q[1]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.0" start="1e-5"/>
    </ScalarVariable>
    <ScalarVariable name="sigma_q[2]" valueReference="22" description="standard deviation of the white noise on q[2]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.0" start="1e-5"/>
    </ScalarVariable>
    <ScalarVariable name="sigma_dq[1]" valueReference="23" description="standard deviation of the white noise on dq[1] (used when velocity_source = 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" min="0.0" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="sigma_dq[2]" valueReference="24" description="standard deviation of the white noise on dq[2] (used when velocity_source = 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" min="0.0" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="sigma_qf[1]" valueReference="25" description="standard deviation of the white noise on qf[1]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.0" start="1e-5"/>
    </ScalarVariable>
    <ScalarVariable name="sigma_qf[2]" valueReference="26" description="standard deviation of the white noise on qf[2]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.0" start="1e-5"/>
    </ScalarVariable>
    <ScalarVariable name="sigma_dqf[1]" valueReference="27" description="standard deviation of the white noise on dqf[1] (used when velocity_source = 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" min="0.0" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="sigma_dqf[2]" valueReference="28" description="standard deviation of the white noise on dqf[2] (used when velocity_source = 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" min="0.0" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="bias_q[1]" valueReference="29" description="constant bias on q[1] (encoder zero offset, added before quantization)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="bias_q[2]" valueReference="30" description="constant bias on q[2] (encoder zero offset, added before quantization)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="bias_dq[1]" valueReference="31" description="constant bias on dq[1] (used when velocity_source = 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="bias_dq[2]" valueReference="32" description="constant bias on dq[2] (used when velocity_source = 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="bias_qf[1]" valueReference="33" description="constant bias on qf[1] (encoder zero offset, added before quantization)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="bias_qf[2]" valueReference="34" description="constant bias on qf[2] (encoder zero offset, added before quantization)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="bias_dqf[1]" valueReference="35" description="constant bias on dqf[1] (used when velocity_source = 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="bias_dqf[2]" valueReference="36" description="constant bias on dqf[2] (used when velocity_source = 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="delay_samples" valueReference="37" description="delay d in communication steps: the outputs at t_k are the measurement of the inputs at t_(k-d); the first d outputs hold the measurement of the inputs at initialization (0 ..= 10000)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="10000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed" valueReference="38" description="seed of the noise (counter-based: the noise of a sample depends only on the seed, the sample index and the signal)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
    <ScalarVariable name="velocity_source" valueReference="39" description="1: the velocity inputs with bias and noise; 2: the difference of the measured positions over the last communication step (0 at the first step)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="9" dependencies="1"/>
      <Unknown index="10" dependencies="2"/>
      <Unknown index="11" dependencies="1 3"/>
      <Unknown index="12" dependencies="2 4"/>
      <Unknown index="13" dependencies="5"/>
      <Unknown index="14" dependencies="6"/>
      <Unknown index="15" dependencies="5 7"/>
      <Unknown index="16" dependencies="6 8"/>
      <Unknown index="17" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="9"/>
      <Unknown index="10"/>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
      <Unknown index="14"/>
      <Unknown index="15"/>
      <Unknown index="16"/>
      <Unknown index="17"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
