<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="FlexJointPlant3_Composite" guid="{edeb8ead-91e9-e279-72e0-7223b6cdf45c}" description="Composite (singular-perturbation) controller u = u_s + K_v (dq - dqf) for 3 flexible joint(s), slow law PD + gravity or computed torque" generationTool="flexjoint-fmu fmi-export 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="FlexJointPlant3_Composite" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <ScalarVariable name="dq[1]" valueReference="3" description="measured link velocity, joint 1; NaN or INF: a dropout (dropout_policy)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dq[2]" valueReference="4" description="measured link velocity, joint 2; NaN or INF: a dropout (dropout_policy)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dq[3]" valueReference="5" description="measured link velocity, joint 3; NaN or INF: a dropout (dropout_policy)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="qf[1]" valueReference="6" description="measured motor angle (link side), joint 1; NaN or INF: a dropout (dropout_policy)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="qf[2]" valueReference="7" description="measured motor angle (link side), joint 2; NaN or INF: a dropout (dropout_policy)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="qf[3]" valueReference="8" description="measured motor angle (link side), joint 3; NaN or INF: a dropout (dropout_policy)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dqf[1]" valueReference="9" description="measured motor velocity, joint 1; NaN or INF: a dropout (dropout_policy)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dqf[2]" valueReference="10" description="measured motor velocity, joint 2; NaN or INF: a dropout (dropout_policy)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dqf[3]" valueReference="11" description="measured motor velocity, joint 3; NaN or INF: a dropout (dropout_policy)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="q_ref[1]" valueReference="12" description="external reference angle (used when external_reference), joint 1; NaN or INF: a dropout (dropout_policy)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="q_ref[2]" valueReference="13" description="external reference angle (used when external_reference), joint 2; NaN or INF: a dropout (dropout_policy)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="q_ref[3]" valueReference="14" description="external reference angle (used when external_reference), joint 3; NaN or INF: a dropout (dropout_policy)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dq_ref[1]" valueReference="15" description="external reference velocity (used when external_reference), joint 1; NaN or INF: a dropout (dropout_policy)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dq_ref[2]" valueReference="16" description="external reference velocity (used when external_reference), joint 2; NaN or INF: a dropout (dropout_policy)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dq_ref[3]" valueReference="17" description="external reference velocity (used when external_reference), joint 3; NaN or INF: a dropout (dropout_policy)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ddq_ref[1]" valueReference="18" description="external reference acceleration (used when external_reference), joint 1; NaN or INF: a dropout (dropout_policy)" causality="input" variability="continuous">
      <Real unit="rad/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ddq_ref[2]" valueReference="19" description="external reference acceleration (used when external_reference), joint 2; NaN or INF: a dropout (dropout_policy)" causality="input" variability="continuous">
      <Real unit="rad/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ddq_ref[3]" valueReference="20" description="external reference acceleration (used when external_reference), joint 3; NaN or INF: a dropout (dropout_policy)" causality="input" variability="continuous">
      <Real unit="rad/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="t_meas" valueReference="21" description="time the measured inputs were taken (JointSensors' t_meas): the prediction starts there; a value outside the last 32 communication steps (the default -INF, an unconnected input) means taken at the communication point they are set at" causality="input" variability="continuous">
      <Real unit="s" start="-INF"/>
    </ScalarVariable>
    <ScalarVariable name="u[1]" valueReference="22" description="motor torque command until the next communication point (output_timing: sampled, from the inputs set before the last step; feedthrough, from the inputs set at this point), joint 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="u[2]" valueReference="23" description="motor torque command until the next communication point (output_timing: sampled, from the inputs set before the last step; feedthrough, from the inputs set at this point), joint 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="u[3]" valueReference="24" description="motor torque command until the next communication point (output_timing: sampled, from the inputs set before the last step; feedthrough, from the inputs set at this point), joint 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="q_d[1]" valueReference="25" description="reference in use, joint 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="q_d[2]" valueReference="26" description="reference in use, joint 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="q_d[3]" valueReference="27" description="reference in use, joint 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="e[1]" valueReference="28" description="tracking error q - q_d, joint 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="e[2]" valueReference="29" description="tracking error q - q_d, joint 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="e[3]" valueReference="30" description="tracking error q - q_d, joint 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="q_cmd[1]" valueReference="31" description="reference the law tracks: the shaped start (start_shaping), else q_d, joint 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="q_cmd[2]" valueReference="32" description="reference the law tracks: the shaped start (start_shaping), else q_d, joint 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="q_cmd[3]" valueReference="33" description="reference the law tracks: the shaped start (start_shaping), else q_d, joint 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="dropouts" valueReference="34" description="communication points so far at which a measured input was not finite and its last valid value was used" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="external_reference" valueReference="35" description="false: built-in q_d = ref_offset + ref_amplitude sin(ref_omega t + ref_phase) + ref_amplitude2 sin(ref_omega2 t + ref_phase2); true: the q_ref, dq_ref, ddq_ref inputs" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="ref_amplitude[1]" valueReference="36" description="amplitude of the built-in reference" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="ref_amplitude[2]" valueReference="37" description="amplitude of the built-in reference" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="ref_amplitude[3]" valueReference="38" description="amplitude of the built-in reference" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="ref_omega[1]" valueReference="39" description="angular frequency of the built-in reference" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="ref_omega[2]" valueReference="40" description="angular frequency of the built-in reference" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="ref_omega[3]" valueReference="41" description="angular frequency of the built-in reference" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="ref_phase[1]" valueReference="42" description="phase of the built-in reference" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ref_phase[2]" valueReference="43" description="phase of the built-in reference" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ref_phase[3]" valueReference="44" description="phase of the built-in reference" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ref_offset[1]" valueReference="45" description="offset of the built-in reference" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ref_offset[2]" valueReference="46" description="offset of the built-in reference" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ref_offset[3]" valueReference="47" description="offset of the built-in reference" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ref_amplitude2[1]" valueReference="48" description="amplitude of the built-in reference's second sine (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ref_amplitude2[2]" valueReference="49" description="amplitude of the built-in reference's second sine (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ref_amplitude2[3]" valueReference="50" description="amplitude of the built-in reference's second sine (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ref_omega2[1]" valueReference="51" description="angular frequency of the built-in reference's second sine" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ref_omega2[2]" valueReference="52" description="angular frequency of the built-in reference's second sine" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ref_omega2[3]" valueReference="53" description="angular frequency of the built-in reference's second sine" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ref_phase2[1]" valueReference="54" description="phase of the built-in reference's second sine" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ref_phase2[2]" valueReference="55" description="phase of the built-in reference's second sine" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ref_phase2[3]" valueReference="56" description="phase of the built-in reference's second sine" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="u_max[1]" valueReference="57" description="torque limit: |u| &lt;= u_max at every instant (INF: no limit)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="INF"/>
    </ScalarVariable>
    <ScalarVariable name="u_max[2]" valueReference="58" description="torque limit: |u| &lt;= u_max at every instant (INF: no limit)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="INF"/>
    </ScalarVariable>
    <ScalarVariable name="u_max[3]" valueReference="59" description="torque limit: |u| &lt;= u_max at every instant (INF: no limit)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="INF"/>
    </ScalarVariable>
    <ScalarVariable name="e_max" valueReference="60" description="the loop is lost when a measured |q - q_cmd| grows more than e_max above the smallest it has been since the start (a start far from the command is not a lost loop): fmi2DoStep returns fmi2Discard naming the joint (INF: never)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="start_shaping" valueReference="61" description="shaped start, used when every u_max is finite and the built-in reference is in use: the law tracks q_cmd, the nominal model's best start from the measured state at the first sample under |u| &lt;= start_margin u_max, joined to q_d by t0 + 1.2 start_time; q_d and e stay the requested trajectory" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="start_time" valueReference="62" description="time after the first sample within which the planned start joins q_d (then a quintic fade of the small residual over start_time / 5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="start_margin" valueReference="63" description="fraction of u_max the start plan may use on the nominal model (0 &lt; start_margin &lt;= 1)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.9"/>
    </ScalarVariable>
    <ScalarVariable name="start_piece" valueReference="64" description="length of the start plan's constant-torque pieces (start_time / start_piece a whole number &lt;= 200)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.005"/>
    </ScalarVariable>
    <ScalarVariable name="start_smoothing" valueReference="65" description="weight rho of the torque rate in the plan's cost int (q - q_d)^2 dt + rho int (du/dt)^2 dt, in rad2.s2/(N.m)2 (0: the bang-bang bounded least-squares optimum)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1e-11"/>
    </ScalarVariable>
    <ScalarVariable name="nom_I[1]" valueReference="66" description="nominal model: link inertia about the joint (start plan, prediction; the RNN-DSC laws' slow inertia nom_I + nom_J and loop gains, law 2's where paper.loop_inertia is 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.8096736435128189"/>
    </ScalarVariable>
    <ScalarVariable name="nom_I[2]" valueReference="67" description="nominal model: link inertia about the joint (start plan, prediction; the RNN-DSC laws' slow inertia nom_I + nom_J and loop gains, law 2's where paper.loop_inertia is 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.09642148003603451"/>
    </ScalarVariable>
    <ScalarVariable name="nom_I[3]" valueReference="68" description="nominal model: link inertia about the joint (start plan, prediction; the RNN-DSC laws' slow inertia nom_I + nom_J and loop gains, law 2's where paper.loop_inertia is 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.005932151631115157"/>
    </ScalarVariable>
    <ScalarVariable name="nom_J[1]" valueReference="69" description="nominal model: motor inertia" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="nom_J[2]" valueReference="70" description="nominal model: motor inertia" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="nom_J[3]" valueReference="71" description="nominal model: motor inertia" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="nom_K[1]" valueReference="72" description="nominal model: joint stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" start="400.0"/>
    </ScalarVariable>
    <ScalarVariable name="nom_K[2]" valueReference="73" description="nominal model: joint stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" start="300.0"/>
    </ScalarVariable>
    <ScalarVariable name="nom_K[3]" valueReference="74" description="nominal model: joint stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" start="150.0"/>
    </ScalarVariable>
    <ScalarVariable name="nom_Mgl[1]" valueReference="75" description="nominal model: gravity coefficient m g lc (the plan linearises it at the start angle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="20.601000000000003"/>
    </ScalarVariable>
    <ScalarVariable name="nom_Mgl[2]" valueReference="76" description="nominal model: gravity coefficient m g lc (the plan linearises it at the start angle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="4.905"/>
    </ScalarVariable>
    <ScalarVariable name="nom_Mgl[3]" valueReference="77" description="nominal model: gravity coefficient m g lc (the plan linearises it at the start angle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="0.49050000000000005"/>
    </ScalarVariable>
    <ScalarVariable name="nom_Fv[1]" valueReference="78" description="nominal model: link-side viscous friction" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="nom_Fv[2]" valueReference="79" description="nominal model: link-side viscous friction" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="0.4"/>
    </ScalarVariable>
    <ScalarVariable name="nom_Fv[3]" valueReference="80" description="nominal model: link-side viscous friction" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="nom_B[1]" valueReference="81" description="nominal model: motor-side viscous damping" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="nom_B[2]" valueReference="82" description="nominal model: motor-side viscous damping" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="nom_B[3]" valueReference="83" description="nominal model: motor-side viscous damping" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="velocity_estimation" valueReference="84" description="false: the law uses the dq, dqf inputs; true: they are ignored and the controller estimates the velocities from q, qf (an alpha-beta filter per channel with both poles at exp(-velocity_bandwidth h), each prediction over the step actually taken)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="velocity_bandwidth" valueReference="85" description="bandwidth of the velocity estimator (velocity_estimation = true); with the paper's law it runs at least at 6 / h at step h" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="200.0"/>
    </ScalarVariable>
    <ScalarVariable name="dropout_policy" valueReference="86" description="a non-finite measured input (q, dq, qf, dqf, with external_reference q_ref, dq_ref, ddq_ref): 1 = hold its last valid value, log a warning (fmi2DoStep returns fmi2Warning) and count it in dropouts; 2 = fmi2DoStep returns fmi2Error naming it" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="dropout_limit" valueReference="87" description="with dropout_policy = 1: more consecutive samples with a held value than this end the step with fmi2Discard naming the count" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="1000000" start="10"/>
    </ScalarVariable>
    <ScalarVariable name="output_timing" valueReference="88" description="when u is computed: 1 = sampled, u at t_k is fixed by the step that ends at t_k from the inputs set before it, carried forward to t_k on the nominal model (no direct feedthrough: every master's orchestration gives the same loop); 2 = direct feedthrough, u at t_k from the inputs set at t_k; 0 = the law's own (the real-loop law sampled, the paper's law and the composite feedthrough)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="slow_law" valueReference="89" description="the composite's slow law: 1 = PD plus gravity compensation, 2 = computed torque" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="inertia[1]" valueReference="90" description="nominal rigid inertia I + J of the slow model" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="1.309673643512819"/>
    </ScalarVariable>
    <ScalarVariable name="inertia[2]" valueReference="91" description="nominal rigid inertia I + J of the slow model" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.3964214800360345"/>
    </ScalarVariable>
    <ScalarVariable name="inertia[3]" valueReference="92" description="nominal rigid inertia I + J of the slow model" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.10593215163111516"/>
    </ScalarVariable>
    <ScalarVariable name="mgl[1]" valueReference="93" description="nominal gravity coefficient Mgl of the slow model" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="20.601000000000003"/>
    </ScalarVariable>
    <ScalarVariable name="mgl[2]" valueReference="94" description="nominal gravity coefficient Mgl of the slow model" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="4.905"/>
    </ScalarVariable>
    <ScalarVariable name="mgl[3]" valueReference="95" description="nominal gravity coefficient Mgl of the slow model" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="0.49050000000000005"/>
    </ScalarVariable>
    <ScalarVariable name="damping[1]" valueReference="96" description="nominal viscous damping Fv + B of the slow model" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="2.5"/>
    </ScalarVariable>
    <ScalarVariable name="damping[2]" valueReference="97" description="nominal viscous damping Fv + B of the slow model" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="1.9"/>
    </ScalarVariable>
    <ScalarVariable name="damping[3]" valueReference="98" description="nominal viscous damping Fv + B of the slow model" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="1.2"/>
    </ScalarVariable>
    <ScalarVariable name="omega_n[1]" valueReference="99" description="slow-loop natural frequency" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="10.791772733882304"/>
    </ScalarVariable>
    <ScalarVariable name="omega_n[2]" valueReference="100" description="slow-loop natural frequency" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="19.235919339017233"/>
    </ScalarVariable>
    <ScalarVariable name="omega_n[3]" valueReference="101" description="slow-loop natural frequency" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="49.09922750499276"/>
    </ScalarVariable>
    <ScalarVariable name="zeta[1]" valueReference="102" description="slow-loop damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="zeta[2]" valueReference="103" description="slow-loop damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="zeta[3]" valueReference="104" description="slow-loop damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[1]" valueReference="105" description="fast-loop gain of u = u_s + K_v (dq - dqf)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="10.791772733882304"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[2]" valueReference="106" description="fast-loop gain of u = u_s + K_v (dq - dqf)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="11.54155160341034"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[3]" valueReference="107" description="fast-loop gain of u = u_s + K_v (dq - dqf)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="9.819845500998552"/>
    </ScalarVariable>
    <ScalarVariable name="K_i[1]" valueReference="108" description="integral gain of the slow loop, u_I' = inertia K_i e + (u - u_unsat) / T_t (0: no integrator, the law is static)" causality="parameter" variability="fixed" initial="exact">
      <Real start="377.05059227142635"/>
    </ScalarVariable>
    <ScalarVariable name="K_i[2]" valueReference="109" description="integral gain of the slow loop, u_I' = inertia K_i e + (u - u_unsat) / T_t (0: no integrator, the law is static)" causality="parameter" variability="fixed" initial="exact">
      <Real start="2135.305883161968"/>
    </ScalarVariable>
    <ScalarVariable name="K_i[3]" valueReference="110" description="integral gain of the slow loop, u_I' = inertia K_i e + (u - u_unsat) / T_t (0: no integrator, the law is static)" causality="parameter" variability="fixed" initial="exact">
      <Real start="35509.55522155062"/>
    </ScalarVariable>
    <ScalarVariable name="T_t[1]" valueReference="111" description="back-calculation (anti-windup) time constant of the integral term" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="T_t[2]" valueReference="112" description="back-calculation (anti-windup) time constant of the integral term" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="T_t[3]" valueReference="113" description="back-calculation (anti-windup) time constant of the integral term" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="reference_feedforward" valueReference="114" description="true: outside the planned start the built-in reference's flat point replaces the rigid-model feedforward as start_feedforward's plan does: u = u_ref + u_I + inertia (omega_n^2 e + 2 zeta omega_n de) + K_v ((dq - dqf) - (dq_d - dqf_ref)), with the nominal elastic joint's input u_ref and motor rate dqf_ref along q_d (qf_ref = q_d + (nom_I q_d'' + nom_Mgl sin q_d + nom_Fv q_d') / nom_K, u_ref = nom_J qf_ref'' + nom_B qf_ref' + nom_K (qf_ref - q_d)); false: the slow law's own feedforward; not with external_reference" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="start_feedforward" valueReference="115" description="with start_shaping = true (needed): while the planned start lasts (t0 &lt;= t &lt; t0 + start_time) the plan's torque replaces the rigid-model feedforward, u = u_plan + u_I + inertia (omega_n^2 e + 2 zeta omega_n de) + K_v ((dq - dqf) - (dq_plan - dqf_plan)), e against q_cmd; false: the law tracks q_cmd with its own feedforward" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="23" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22"/>
      <Unknown index="24" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22"/>
      <Unknown index="25" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22"/>
      <Unknown index="26" dependencies="13"/>
      <Unknown index="27" dependencies="14"/>
      <Unknown index="28" dependencies="15"/>
      <Unknown index="29" dependencies="1 13"/>
      <Unknown index="30" dependencies="2 14"/>
      <Unknown index="31" dependencies="3 15"/>
      <Unknown index="32" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22"/>
      <Unknown index="33" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22"/>
      <Unknown index="34" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22"/>
      <Unknown index="35" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
