<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="JointSensors" guid="{5252ae1a-7242-7afb-428c-8b952bc0448c}" description="Joint sensors for 1 flexible joint(s): encoder quantization, white noise, bias and a delay of whole communication steps on q, dq, qf, dqf; velocities measured or differenced from the encoder positions" generationTool="flexjoint-fmu fmi-export 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="JointSensors" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <ScalarVariable name="dq[1]" valueReference="1" description="true link velocity of joint 1 (the plant's output)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="qf[1]" valueReference="2" description="true motor angle (link side) of joint 1 (the plant's output)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dqf[1]" valueReference="3" description="true motor velocity of joint 1 (the plant's output)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="q_meas[1]" valueReference="4" description="measured link angle of joint 1: encoder count (quantized, noisy, biased), delayed by delay_samples" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="dq_meas[1]" valueReference="5" description="measured link velocity of joint 1: velocity_source 1: the input with bias and noise; 2: the difference of the measured positions over the last communication step; delayed by delay_samples" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="qf_meas[1]" valueReference="6" description="measured motor angle (link side) of joint 1: encoder count (quantized, noisy, biased), delayed by delay_samples" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="dqf_meas[1]" valueReference="7" description="measured motor velocity of joint 1: velocity_source 1: the input with bias and noise; 2: the difference of the measured positions over the last communication step; delayed by delay_samples" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="t_meas" valueReference="8" description="time the measured outputs were taken: the communication point at which the inputs they measure were set (with delay_samples = d, those of d steps before); wire it to the controller's t_meas, which then knows the measurement's age in any master's orchestration" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="counts_q[1]" valueReference="9" description="encoder resolution of q[1] in counts per revolution (a whole number; 0: no quantization); step 2 pi / counts" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="262144.0"/>
    </ScalarVariable>
    <ScalarVariable name="counts_qf[1]" valueReference="10" description="encoder resolution of qf[1] in counts per revolution (a whole number; 0: no quantization); step 2 pi / counts" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="262144.0"/>
    </ScalarVariable>
    <ScalarVariable name="sigma_q[1]" valueReference="11" description="standard deviation of the white noise on q[1]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.0" start="1e-5"/>
    </ScalarVariable>
    <ScalarVariable name="sigma_dq[1]" valueReference="12" description="standard deviation of the white noise on dq[1] (used when velocity_source = 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" min="0.0" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="sigma_qf[1]" valueReference="13" description="standard deviation of the white noise on qf[1]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.0" start="1e-5"/>
    </ScalarVariable>
    <ScalarVariable name="sigma_dqf[1]" valueReference="14" description="standard deviation of the white noise on dqf[1] (used when velocity_source = 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" min="0.0" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="bias_q[1]" valueReference="15" description="constant bias on q[1] (encoder zero offset, added before quantization)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="bias_dq[1]" valueReference="16" description="constant bias on dq[1] (used when velocity_source = 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="bias_qf[1]" valueReference="17" description="constant bias on qf[1] (encoder zero offset, added before quantization)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="bias_dqf[1]" valueReference="18" description="constant bias on dqf[1] (used when velocity_source = 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="delay_samples" valueReference="19" description="delay d in communication steps: the outputs at t_k are the measurement of the inputs at t_(k-d); the first d outputs hold the measurement of the inputs at initialization (0 ..= 10000)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="10000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed" valueReference="20" description="seed of the noise (counter-based: the noise of a sample depends only on the seed, the sample index and the signal)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
    <ScalarVariable name="velocity_source" valueReference="21" description="1: the velocity inputs with bias and noise; 2: the difference of the measured positions over the last communication step (0 at the first step)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="5" dependencies="1"/>
      <Unknown index="6" dependencies="1 2"/>
      <Unknown index="7" dependencies="3"/>
      <Unknown index="8" dependencies="3 4"/>
      <Unknown index="9" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="5"/>
      <Unknown index="6"/>
      <Unknown index="7"/>
      <Unknown index="8"/>
      <Unknown index="9"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
