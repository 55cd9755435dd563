<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="RnnDscController2" guid="{bed8791f-f555-d82c-8a45-61a745b2af97}" description="RNN-based dynamic surface controller with embedded H-infinity term for 2 flexible joint(s): law 1 (default) the singular-perturbation RNN-DSC for a real loop, law 2 the paper's (two recurrent networks, DSC steps (22)-(34), robust term (39), adaptive laws (37)-(38))" generationTool="flexjoint-fmu fmi-export 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="RnnDscController2" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <ScalarVariable name="dq[1]" valueReference="2" description="measured link velocity, joint 1; NaN or INF: a dropout (dropout_policy)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dq[2]" valueReference="3" description="measured link velocity, joint 2; NaN or INF: a dropout (dropout_policy)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="qf[1]" valueReference="4" description="measured motor angle (link side), joint 1; NaN or INF: a dropout (dropout_policy)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="qf[2]" valueReference="5" description="measured motor angle (link side), joint 2; NaN or INF: a dropout (dropout_policy)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dqf[1]" valueReference="6" description="measured motor velocity, joint 1; NaN or INF: a dropout (dropout_policy)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dqf[2]" valueReference="7" description="measured motor velocity, joint 2; NaN or INF: a dropout (dropout_policy)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="q_ref[1]" valueReference="8" description="external reference angle (used when external_reference), joint 1; NaN or INF: a dropout (dropout_policy)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="q_ref[2]" valueReference="9" description="external reference angle (used when external_reference), joint 2; NaN or INF: a dropout (dropout_policy)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dq_ref[1]" valueReference="10" description="external reference velocity (used when external_reference), joint 1; NaN or INF: a dropout (dropout_policy)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dq_ref[2]" valueReference="11" description="external reference velocity (used when external_reference), joint 2; NaN or INF: a dropout (dropout_policy)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ddq_ref[1]" valueReference="12" description="external reference acceleration (used when external_reference), joint 1; NaN or INF: a dropout (dropout_policy)" causality="input" variability="continuous">
      <Real unit="rad/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ddq_ref[2]" valueReference="13" description="external reference acceleration (used when external_reference), joint 2; NaN or INF: a dropout (dropout_policy)" causality="input" variability="continuous">
      <Real unit="rad/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="t_meas" valueReference="14" description="time the measured inputs were taken (JointSensors' t_meas): the prediction starts there; a value outside the last 32 communication steps (the default -INF, an unconnected input) means taken at the communication point they are set at" causality="input" variability="continuous">
      <Real unit="s" start="-INF"/>
    </ScalarVariable>
    <ScalarVariable name="u[1]" valueReference="15" description="motor torque command until the next communication point (output_timing: sampled, from the inputs set before the last step; feedthrough, from the inputs set at this point), joint 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="u[2]" valueReference="16" description="motor torque command until the next communication point (output_timing: sampled, from the inputs set before the last step; feedthrough, from the inputs set at this point), joint 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="q_d[1]" valueReference="17" description="reference in use, joint 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="q_d[2]" valueReference="18" description="reference in use, joint 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="e[1]" valueReference="19" description="tracking error q - q_d, joint 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="e[2]" valueReference="20" description="tracking error q - q_d, joint 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="q_cmd[1]" valueReference="21" description="reference the law tracks: the shaped start (start_shaping), else q_d, joint 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="q_cmd[2]" valueReference="22" description="reference the law tracks: the shaped start (start_shaping), else q_d, joint 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="dropouts" valueReference="23" description="communication points so far at which a measured input was not finite and its last valid value was used" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="external_reference" valueReference="24" description="false: built-in q_d = ref_offset + ref_amplitude sin(ref_omega t + ref_phase) + ref_amplitude2 sin(ref_omega2 t + ref_phase2); true: the q_ref, dq_ref, ddq_ref inputs" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="ref_amplitude[1]" valueReference="25" description="amplitude of the built-in reference" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="ref_amplitude[2]" valueReference="26" description="amplitude of the built-in reference" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="ref_omega[1]" valueReference="27" description="angular frequency of the built-in reference" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="ref_omega[2]" valueReference="28" description="angular frequency of the built-in reference" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="ref_phase[1]" valueReference="29" description="phase of the built-in reference" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ref_phase[2]" valueReference="30" description="phase of the built-in reference" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ref_offset[1]" valueReference="31" description="offset of the built-in reference" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ref_offset[2]" valueReference="32" description="offset of the built-in reference" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ref_amplitude2[1]" valueReference="33" description="amplitude of the built-in reference's second sine (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ref_amplitude2[2]" valueReference="34" description="amplitude of the built-in reference's second sine (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ref_omega2[1]" valueReference="35" description="angular frequency of the built-in reference's second sine" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ref_omega2[2]" valueReference="36" description="angular frequency of the built-in reference's second sine" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ref_phase2[1]" valueReference="37" description="phase of the built-in reference's second sine" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ref_phase2[2]" valueReference="38" description="phase of the built-in reference's second sine" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="u_max[1]" valueReference="39" description="torque limit: |u| &lt;= u_max at every instant (INF: no limit)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="u_max[2]" valueReference="40" description="torque limit: |u| &lt;= u_max at every instant (INF: no limit)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="e_max" valueReference="41" description="the loop is lost when a measured |q - q_cmd| grows more than e_max above the smallest it has been since the start (a start far from the command is not a lost loop): fmi2DoStep returns fmi2Discard naming the joint (INF: never)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="start_shaping" valueReference="42" description="shaped start, used when every u_max is finite and the built-in reference is in use: the law tracks q_cmd, the nominal model's best start from the measured state at the first sample under |u| &lt;= start_margin u_max, joined to q_d by t0 + 1.2 start_time; q_d and e stay the requested trajectory" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="start_time" valueReference="43" description="time after the first sample within which the planned start joins q_d (then a quintic fade of the small residual over start_time / 5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="start_margin" valueReference="44" description="fraction of u_max the start plan may use on the nominal model (0 &lt; start_margin &lt;= 1)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.9"/>
    </ScalarVariable>
    <ScalarVariable name="start_piece" valueReference="45" description="length of the start plan's constant-torque pieces (start_time / start_piece a whole number &lt;= 200)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.005"/>
    </ScalarVariable>
    <ScalarVariable name="start_smoothing" valueReference="46" description="weight rho of the torque rate in the plan's cost int (q - q_d)^2 dt + rho int (du/dt)^2 dt, in rad2.s2/(N.m)2 (0: the bang-bang bounded least-squares optimum)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1e-11"/>
    </ScalarVariable>
    <ScalarVariable name="nom_I[1]" valueReference="47" description="nominal model: link inertia about the joint (start plan, prediction; the RNN-DSC laws' slow inertia nom_I + nom_J and loop gains, law 2's where paper.loop_inertia is 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.2615252728784019"/>
    </ScalarVariable>
    <ScalarVariable name="nom_I[2]" valueReference="48" description="nominal model: link inertia about the joint (start plan, prediction; the RNN-DSC laws' slow inertia nom_I + nom_J and loop gains, law 2's where paper.loop_inertia is 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.025165776746064017"/>
    </ScalarVariable>
    <ScalarVariable name="nom_J[1]" valueReference="49" description="nominal model: motor inertia" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="nom_J[2]" valueReference="50" description="nominal model: motor inertia" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="nom_K[1]" valueReference="51" description="nominal model: joint stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" start="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="nom_K[2]" valueReference="52" description="nominal model: joint stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" start="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="nom_Mgl[1]" valueReference="53" description="nominal model: gravity coefficient m g lc (the plan linearises it at the start angle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="7.63665"/>
    </ScalarVariable>
    <ScalarVariable name="nom_Mgl[2]" valueReference="54" description="nominal model: gravity coefficient m g lc (the plan linearises it at the start angle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="1.2911500000000002"/>
    </ScalarVariable>
    <ScalarVariable name="nom_Fv[1]" valueReference="55" description="nominal model: link-side viscous friction" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="nom_Fv[2]" valueReference="56" description="nominal model: link-side viscous friction" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="nom_B[1]" valueReference="57" description="nominal model: motor-side viscous damping" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="nom_B[2]" valueReference="58" description="nominal model: motor-side viscous damping" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="velocity_estimation" valueReference="59" description="false: the law uses the dq, dqf inputs; true: they are ignored and the controller estimates the velocities from q, qf (an alpha-beta filter per channel with both poles at exp(-velocity_bandwidth h), each prediction over the step actually taken)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="velocity_bandwidth" valueReference="60" description="bandwidth of the velocity estimator (velocity_estimation = true); with the paper's law it runs at least at 6 / h at step h" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="200.0"/>
    </ScalarVariable>
    <ScalarVariable name="dropout_policy" valueReference="61" description="a non-finite measured input (q, dq, qf, dqf, with external_reference q_ref, dq_ref, ddq_ref): 1 = hold its last valid value, log a warning (fmi2DoStep returns fmi2Warning) and count it in dropouts; 2 = fmi2DoStep returns fmi2Error naming it" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="dropout_limit" valueReference="62" description="with dropout_policy = 1: more consecutive samples with a held value than this end the step with fmi2Discard naming the count" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="1000000" start="10"/>
    </ScalarVariable>
    <ScalarVariable name="output_timing" valueReference="63" description="when u is computed: 1 = sampled, u at t_k is fixed by the step that ends at t_k from the inputs set before it, carried forward to t_k on the nominal model (no direct feedthrough: every master's orchestration gives the same loop); 2 = direct feedthrough, u at t_k from the inputs set at t_k; 0 = the law's own (the real-loop law sampled, the paper's law and the composite feedthrough)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="law" valueReference="64" description="the control law: 1 = the singular-perturbation RNN-DSC for a real loop (the paper's DSC steps, H-infinity term and recurrent network on the slow model of each joint, a fast term on the elastic mode, the nominal model as feedforward; parameters sp.*); 2 = the paper's RNN-DSC as published (two networks, three first-order DSC filters; parameters paper.*; for the paper's runs also u_max = INF)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="seed" valueReference="65" description="seed of the random initial network weights (SplitMix64), either law" causality="parameter" variability="fixed" initial="exact">
      <Integer min="-2147483648" max="2147483647" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="sp.reference_feedforward" valueReference="66" description="law 1: true: outside the planned start the law is fed forward the nominal elastic joint's input along the built-in reference, whose link angle is the joint's flat output (qf = q_d + (nom_I q_d'' + nom_Mgl sin q_d + nom_Fv q_d') / nom_K, u = nom_J qf'' + nom_B qf' + nom_K (qf - q_d), from q_d's derivatives up to the fourth), as the planned start's input is along the plan; false: the slow (rigid) model's feedforward alone; not with external_reference (its inputs end at ddq_ref)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="sp.gamma" valueReference="67" description="law 1: H-infinity attenuation level; c = 1/2 + 1/(2 gamma^2) on z2" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="sp.k1[1]" valueReference="68" description="law 1: gain of the first surface, a1 = dq_cmd - sp.k1 (q - q_cmd)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="6.588892174209088"/>
    </ScalarVariable>
    <ScalarVariable name="sp.k1[2]" valueReference="69" description="law 1: gain of the first surface, a1 = dq_cmd - sp.k1 (q - q_cmd)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="19.147546583633726"/>
    </ScalarVariable>
    <ScalarVariable name="sp.k2[1]" valueReference="70" description="law 1: gain of the second surface z2 = dq - x2c in u_s = M (x2c' - sp.k2 z2 - z1) - c z2 + ..." causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="5.27111373936727"/>
    </ScalarVariable>
    <ScalarVariable name="sp.k2[2]" valueReference="71" description="law 1: gain of the second surface z2 = dq - x2c in u_s = M (x2c' - sp.k2 z2 - z1) - c z2 + ..." causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="15.318037266906982"/>
    </ScalarVariable>
    <ScalarVariable name="sp.K_v[1]" valueReference="72" description="law 1: fast-loop (elastic-mode) damping gain of u = u_s + sp.K_v (dq - dqf)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="26.35556869683635"/>
    </ScalarVariable>
    <ScalarVariable name="sp.K_v[2]" valueReference="73" description="law 1: fast-loop (elastic-mode) damping gain of u = u_s + sp.K_v (dq - dqf)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="76.5901863345349"/>
    </ScalarVariable>
    <ScalarVariable name="sp.K_i[1]" valueReference="74" description="law 1: integral gain (1/s3), u_I' = -(nom_I + nom_J) sp.K_i (q - q_cmd) + (u - u_unsat) / sp.T_t (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real start="85.81406128627054"/>
    </ScalarVariable>
    <ScalarVariable name="sp.K_i[2]" valueReference="75" description="law 1: integral gain (1/s3), u_I' = -(nom_I + nom_J) sp.K_i (q - q_cmd) + (u - u_unsat) / sp.T_t (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real start="2106.0111155523327"/>
    </ScalarVariable>
    <ScalarVariable name="sp.T_t[1]" valueReference="76" description="law 1: back-calculation (anti-windup) time constant of the integral term" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="sp.T_t[2]" valueReference="77" description="law 1: back-calculation (anti-windup) time constant of the integral term" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="sp.motor_loop_gain_max" valueReference="78" description="law 1, step rule: the largest sampled motor-loop gain h sp.K_v / nom_J; past it the fast gain used is sp.motor_loop_gain_max nom_J / h" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.25"/>
    </ScalarVariable>
    <ScalarVariable name="sp.velocity_filter" valueReference="79" description="law 1: bandwidth of the first-order low-pass inside the law on dq, dqf, along the reference (sp.reference_feedforward) on their deviation from the flat point's rates, which then enter unfiltered (pole exp(-sp.velocity_filter h) per step h; INF: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="191.47546583633726"/>
    </ScalarVariable>
    <ScalarVariable name="sp.tau" valueReference="80" description="law 1: time constant of the first-order DSC filter x2c (the one used is max(sp.tau, sp.tau_per_step h))" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.002"/>
    </ScalarVariable>
    <ScalarVariable name="sp.tau_per_step" valueReference="81" description="law 1: the DSC filter's smallest time constant in communication steps" causality="parameter" variability="fixed" initial="exact">
      <Real start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="sp.hidden" valueReference="82" description="law 1: hidden neurons of each joint's network (0: no network)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1000" start="10"/>
    </ScalarVariable>
    <ScalarVariable name="sp.Gamma" valueReference="83" description="law 1: adaptation gain of the output weights, omega' = -Gamma (O2 dz(z2) + sp.sigma omega); used as Gamma / (1 + Gamma sp.hidden h / M) at step h (0: the network does not adapt)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="sp.sigma" valueReference="84" description="law 1: sigma-modification of the adaptation" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="sp.dead_zone" valueReference="85" description="law 1: dead zone on z2 for the adaptation (no adaptation while |z2| &lt;= sp.dead_zone)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="sp.omega_max" valueReference="86" description="law 1: projection radius of each joint's output-weight vector" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="sp.init_vartheta" valueReference="87" description="law 1: initial input-to-hidden weights uniform in [-sp.init_vartheta, sp.init_vartheta] (fixed: random features)" causality="parameter" variability="fixed" initial="exact">
      <Real start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="sp.init_alpha" valueReference="88" description="law 1: initial self-feedback weights uniform in [-sp.init_alpha, sp.init_alpha] (fixed)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="sp.chi_q" valueReference="89" description="law 1: scale of the network input q (chi_1 = q / sp.chi_q)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="sp.chi_dq" valueReference="90" description="law 1: scale of the network input dq (chi_2 = dq / sp.chi_dq)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0.6"/>
    </ScalarVariable>
    <ScalarVariable name="sp.chi_ddq" valueReference="91" description="law 1: scale of the network input ddq_cmd (chi_3 = ddq_cmd / sp.chi_ddq)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" start="1.2"/>
    </ScalarVariable>
    <ScalarVariable name="paper.gamma" valueReference="92" description="law 2: H-infinity attenuation level; v = -(1/2 + 1/(2 gamma^2) + Lambda) s, eq. (39)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="paper.tau2" valueReference="93" description="law 2: time constant of the first DSC filter, eq. (24)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.00025"/>
    </ScalarVariable>
    <ScalarVariable name="paper.tau3" valueReference="94" description="law 2: time constant of the second DSC filter, eq. (28)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.00025"/>
    </ScalarVariable>
    <ScalarVariable name="paper.tau4" valueReference="95" description="law 2: time constant of the third DSC filter, eq. (31)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.00025"/>
    </ScalarVariable>
    <ScalarVariable name="paper.Gamma1" valueReference="96" description="law 2: adaptation gain of network 1, eq. (37)" causality="parameter" variability="fixed" initial="exact">
      <Real start="300.0"/>
    </ScalarVariable>
    <ScalarVariable name="paper.Gamma2" valueReference="97" description="law 2: adaptation gain of network 2, eq. (38)" causality="parameter" variability="fixed" initial="exact">
      <Real start="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="paper.gain_omega" valueReference="98" description="law 2: multiplier of Gamma_i on the output-layer weights omega (1 = as printed)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="paper.gain_vartheta" valueReference="99" description="law 2: multiplier of Gamma_i on the input-to-hidden weights vartheta (1 = as printed)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="paper.gain_alpha" valueReference="100" description="law 2: multiplier of Gamma_i on the self-feedback weights alpha (1 = as printed)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="paper.alpha_max" valueReference="101" description="law 2: projection bound |alpha_j| &lt;= paper.alpha_max on the self-feedback weights (INF: none)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="paper.omega_max" valueReference="102" description="law 2: projection bound on the norm of each output's weight vector (INF: none)" causality="parameter" variability="fixed" initial="exact">
      <Real start="INF"/>
    </ScalarVariable>
    <ScalarVariable name="paper.init_omega" valueReference="103" description="law 2: initial output weights uniform in [-paper.init_omega, paper.init_omega]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="paper.init_vartheta" valueReference="104" description="law 2: initial input-to-hidden weights uniform in [-paper.init_vartheta, paper.init_vartheta]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="paper.init_alpha" valueReference="105" description="law 2: initial self-feedback weights uniform in [-paper.init_alpha, paper.init_alpha]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="paper.hidden" valueReference="106" description="law 2: hidden neurons per network (n2)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="1000" start="10"/>
    </ScalarVariable>
    <ScalarVariable name="paper.filter_init" valueReference="107" description="law 2: DSC filter start: 1 = x_id(0) = x_bar_i(0) as in the paper, 2 = the measured state" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="paper.tau_steps_min" valueReference="108" description="law 2, step rule: the law is the continuous one while every tau2, tau3, tau4 spans at least paper.tau_steps_min communication steps and the sampled loop and adaptation gains are within the limits below; past them it is derived for the step" causality="parameter" variability="fixed" initial="exact">
      <Real start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="paper.link_loop_gain_max" valueReference="109" description="law 2, step rule: the largest sampled gain h c gain_s2 G1 of the s2 (link) loop; past it gain_s2 is scaled down (INF: no limit)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="paper.motor_loop_gain_max" valueReference="110" description="law 2, step rule: the largest sampled gain h c G2 of the s4 (motor) loop; past it the s4 gain is scaled down (INF: no limit)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="paper.adaptation_gain_max" valueReference="111" description="law 2, step rule: the largest sampled adaptation gain h Gamma_k max G_k of network k; past it Gamma_k is scaled down (INF: no limit)" causality="parameter" variability="fixed" initial="exact">
      <Real start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="paper.K_nom[1]" valueReference="112" description="law 2: nominal joint stiffness of the state map x3 = K_nom qf, x4 = K_nom dqf" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" start="96.35990182617304"/>
    </ScalarVariable>
    <ScalarVariable name="paper.K_nom[2]" valueReference="113" description="law 2: nominal joint stiffness of the state map x3 = K_nom qf, x4 = K_nom dqf" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" start="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="paper.gain_s2[1]" valueReference="114" description="law 2: multiplier of the H-infinity gain c on the s2 surface of this joint, v2 = -c gain_s2 s2 - s1 (1 = the paper's law; robot-file builds lower it where G2/G1 &lt; 10)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="paper.gain_s2[2]" valueReference="115" description="law 2: multiplier of the H-infinity gain c on the s2 surface of this joint, v2 = -c gain_s2 s2 - s1 (1 = the paper's law; robot-file builds lower it where G2/G1 &lt; 10)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.09606823287213732"/>
    </ScalarVariable>
    <ScalarVariable name="paper.loop_inertia[1]" valueReference="116" description="law 2, step rule: link inertia M of the s2 loop gain G1 = nom_K / (paper.K_nom M) the step rule limits: the smallest the joint sees, 1/(M^-1)_ii, as paper.K_nom is derived with (0: nom_I)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.10769791666666664"/>
    </ScalarVariable>
    <ScalarVariable name="paper.loop_inertia[2]" valueReference="117" description="law 2, step rule: link inertia M of the s2 loop gain G1 = nom_K / (paper.K_nom M) the step rule limits: the smallest the joint sees, 1/(M^-1)_ii, as paper.K_nom is derived with (0: nom_I)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.009606823287213732"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="16" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15"/>
      <Unknown index="17" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15"/>
      <Unknown index="18" dependencies="9"/>
      <Unknown index="19" dependencies="10"/>
      <Unknown index="20" dependencies="1 9"/>
      <Unknown index="21" dependencies="2 10"/>
      <Unknown index="22" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15"/>
      <Unknown index="23" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15"/>
      <Unknown index="24" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14"/>
    </Outputs>
    <InitialUnknowns>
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
