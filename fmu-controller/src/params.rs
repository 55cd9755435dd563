//! The controllers' parameters as FMU variables, each declared once over the
//! math crate's [`ControllerParams`]: [`COMMON`] for every controller,
//! [`RNN_DSC`] for the RnnDsc archives (the law selector, the real-loop law's
//! `sp.*` and the paper's law's `paper.*`), [`COMPOSITE`] for the composite
//! archives. The defaults are the math crate's ([`ControllerParams::rnn_dsc`],
//! [`ControllerParams::composite`]).

use flexjoint_control::{
    ControllerParams, DropoutPolicy, FilterInit, LawKind, OutputTiming, SlowLaw,
};
use fmi_export::units::{KGM2, NM, NMRAD, NMS, PER_S, RAD, RAD_S, RAD_S2, SEC};
use fmi_export::{boolean_param, integer_param, joint_param, real_param, ParamDef, ParamTable};

/// Which controller an archive is (`law` in `controller.toml`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ArchiveKind {
    /// `RnnDscController*`, `*_RnnDsc`: the real-loop law by default, the
    /// paper's one parameter away.
    RnnDsc,
    /// `CompositeController*`, `*_Composite`.
    Composite,
}

impl ArchiveKind {
    /// The parameter lists of the archive, in table order; `arm`: the
    /// archive carries a robot model ([`ARM`] last).
    pub fn groups(self, arm: bool) -> &'static [&'static [ParamDef<ControllerParams>]] {
        match (self, arm) {
            (ArchiveKind::RnnDsc, false) => &[COMMON, RNN_DSC],
            (ArchiveKind::RnnDsc, true) => &[COMMON, RNN_DSC, ARM],
            (ArchiveKind::Composite, false) => &[COMMON, COMPOSITE],
            (ArchiveKind::Composite, true) => &[COMMON, COMPOSITE, ARM],
        }
    }

    /// The math crate's defaults of `n` joints.
    pub fn defaults(self, n: usize) -> ControllerParams {
        match self {
            ArchiveKind::RnnDsc => ControllerParams::rnn_dsc(n),
            ArchiveKind::Composite => ControllerParams::composite(n),
        }
    }

    /// The parameter table of `n` joints (`arm`: with a robot model).
    pub fn table(self, n: usize, arm: bool) -> ParamTable<ControllerParams> {
        ParamTable::new(n, self.groups(arm))
    }
}

/// Parameters of a controller that carries a robot model (`robot` in
/// `controller.toml`).
pub const ARM: &[ParamDef<ControllerParams>] = &[
    boolean_param!("coupled_feedforward", coupled_feedforward, "true: the reference's flat point fed forward (sp.reference_feedforward, reference_feedforward) is the whole arm's, from the archive's robot model (resources/robot.toml): the links' coupled torques tau = M(q_d) q_d'' + C(q_d, q_d') q_d' + G(q_d) + nom_Fv q_d' by recursive Newton-Euler with their first two time derivatives, qf = q_d + tau / nom_K, u = nom_J qf'' + nom_B qf' + tau; false: each joint's nominal model alone (nom_I, nom_Mgl)"),
];

/// Parameters every controller has: the reference, the limit, the start plan,
/// the nominal model, the velocity estimator, dropouts, timing.
pub const COMMON: &[ParamDef<ControllerParams>] = &[
    boolean_param!("external_reference", external_reference, "false: built-in q_d = ref_offset + ref_amplitude sin(ref_omega t + ref_phase) + ref_amplitude2 sin(ref_omega2 t + ref_phase2); true: the q_ref, dq_ref, ddq_ref inputs"),
    joint_param!("ref_amplitude", RAD, Finite, refs[].amplitude, "amplitude of the built-in reference"),
    joint_param!("ref_omega", RAD_S, Finite, refs[].omega, "angular frequency of the built-in reference"),
    joint_param!("ref_phase", RAD, Finite, refs[].phase, "phase of the built-in reference"),
    joint_param!("ref_offset", RAD, Finite, refs[].offset, "offset of the built-in reference"),
    joint_param!("ref_amplitude2", RAD, Finite, refs[].amplitude2, "amplitude of the built-in reference's second sine (0: none)"),
    joint_param!("ref_omega2", RAD_S, Finite, refs[].omega2, "angular frequency of the built-in reference's second sine"),
    joint_param!("ref_phase2", RAD, Finite, refs[].phase2, "phase of the built-in reference's second sine"),
    joint_param!("u_max", NM, PositiveOrInf, u_max[], "torque limit: |u| <= u_max at every instant (INF: no limit)"),
    real_param!("e_max", RAD, PositiveOrInf, e_max, "the loop is lost when a measured |q - q_cmd| grows more than e_max above the smallest it has been since the start (a start far from the command is not a lost loop): fmi2DoStep returns fmi2Discard naming the joint (INF: never)"),
    boolean_param!("start_shaping", start_shaping, "shaped start, used when every u_max is finite and the built-in reference is in use: the law tracks q_cmd, the nominal model's best start from the measured state at the first sample under |u| <= start_margin u_max, joined to q_d by t0 + 1.2 start_time; q_d and e stay the requested trajectory"),
    real_param!("start_time", SEC, Positive, start.time, "time after the first sample within which the planned start joins q_d (then a quintic fade of the small residual over start_time / 5)"),
    real_param!("start_margin", None, Fraction, start.margin, "fraction of u_max the start plan may use on the nominal model (0 < start_margin <= 1)"),
    real_param!("start_piece", SEC, Positive, start.piece, "length of the start plan's constant-torque pieces (start_time / start_piece a whole number <= 200)"),
    real_param!("start_smoothing", None, NonNegative, start.smoothing, "weight rho of the torque rate in the plan's cost int (q - q_d)^2 dt + rho int (du/dt)^2 dt, in rad2.s2/(N.m)2 (0: the bang-bang bounded least-squares optimum)"),
    joint_param!("nom_I", KGM2, Positive, nominal[].inertia, "nominal model: link inertia about the joint (start plan, prediction; the RNN-DSC laws' slow inertia nom_I + nom_J and loop gains, law 2's where paper.loop_inertia is 0)"),
    joint_param!("nom_J", KGM2, Positive, nominal[].j, "nominal model: motor inertia"),
    joint_param!("nom_K", NMRAD, Positive, nominal[].k, "nominal model: joint stiffness"),
    joint_param!("nom_Mgl", NM, NonNegative, nominal[].mgl, "nominal model: gravity coefficient m g lc (the plan linearises it at the start angle)"),
    joint_param!("nom_Fv", NMS, NonNegative, nominal[].fv, "nominal model: link-side viscous friction"),
    joint_param!("nom_B", NMS, NonNegative, nominal[].b, "nominal model: motor-side viscous damping"),
    boolean_param!("velocity_estimation", velocity_estimation, "false: the law uses the dq, dqf inputs; true: they are ignored and the controller estimates the velocities from q, qf (an alpha-beta filter per channel with both poles at exp(-velocity_bandwidth h), each prediction over the step actually taken)"),
    real_param!("velocity_bandwidth", RAD_S, Positive, velocity_bandwidth, "bandwidth of the velocity estimator (velocity_estimation = true); with the paper's law it runs at least at 6 / h at step h"),
    integer_param!("dropout_policy", Some((1, 2)), "1 (hold) or 2 (error)", |s| s.dropouts.policy.code(), |s, v| s.dropouts.policy = if v == 2 { DropoutPolicy::Error } else { DropoutPolicy::Hold }, "a non-finite measured input (q, dq, qf, dqf, with external_reference q_ref, dq_ref, ddq_ref): 1 = hold its last valid value, log a warning (fmi2DoStep returns fmi2Warning) and count it in dropouts; 2 = fmi2DoStep returns fmi2Error naming it"),
    integer_param!("dropout_limit", Some((1, 1_000_000)), "", |s| s.dropouts.limit as i32, |s, v| s.dropouts.limit = v as u32, "with dropout_policy = 1: more consecutive samples with a held value than this end the step with fmi2Discard naming the count"),
    integer_param!("output_timing", Some((0, 2)), "0 (the law's own), 1 (sampled) or 2 (feedthrough)", |s| match s.timing { None => 0, Some(OutputTiming::Sampled) => 1, Some(OutputTiming::Feedthrough) => 2 }, |s, v| s.timing = match v { 1 => Some(OutputTiming::Sampled), 2 => Some(OutputTiming::Feedthrough), _ => None }, "when u is computed: 1 = sampled, u at t_k is fixed by the step that ends at t_k from the inputs set before it, carried forward to t_k on the nominal model (no direct feedthrough: every master's orchestration gives the same loop); 2 = direct feedthrough, u at t_k from the inputs set at t_k; 0 = the law's own (the real-loop law and the composite sampled, the paper's law feedthrough)"),
];

/// The RnnDsc archives: the law selector and the two laws' own parameters.
pub const RNN_DSC: &[ParamDef<ControllerParams>] = &[
    integer_param!("law", Some((1, 2)), "1 (the real-loop RNN-DSC) or 2 (the paper's RNN-DSC)", |s| if s.law == LawKind::Paper { 2 } else { 1 }, |s, v| s.law = if v == 2 { LawKind::Paper } else { LawKind::Sp }, "the control law: 1 = the singular-perturbation RNN-DSC for a real loop (the paper's DSC steps, H-infinity term and recurrent network on the slow model of each joint, a fast term on the elastic mode, the nominal model as feedforward; parameters sp.*); 2 = the paper's RNN-DSC as published (two networks, three first-order DSC filters; parameters paper.*; for the paper's runs also u_max = INF)"),
    integer_param!("seed", Some((i32::MIN, i32::MAX)), "", |s| s.seed as i64 as i32, |s, v| s.seed = i64::from(v) as u64, "seed of the random initial network weights (SplitMix64), either law"),
    boolean_param!("sp.reference_feedforward", reference_feedforward, "law 1: true: outside the planned start the law is fed forward the nominal elastic joint's input along the built-in reference, whose link angle is the joint's flat output (qf = q_d + (nom_I q_d'' + nom_Mgl sin q_d + nom_Fv q_d') / nom_K, u = nom_J qf'' + nom_B qf' + nom_K (qf - q_d), from q_d's derivatives up to the fourth), as the planned start's input is along the plan; false: the slow (rigid) model's feedforward alone; not with external_reference (its inputs end at ddq_ref)"),
    real_param!("sp.gamma", None, Positive, sp.gamma, "law 1: H-infinity attenuation level; c = 1/2 + 1/(2 gamma^2) on z2"),
    joint_param!("sp.k1", PER_S, Positive, sp.k1[], "law 1: gain of the first surface, a1 = dq_cmd - sp.k1 (q - q_cmd)"),
    joint_param!("sp.k2", PER_S, Positive, sp.k2[], "law 1: gain of the second surface z2 = dq - x2c in u_s = M (x2c' - sp.k2 z2 - z1) - c z2 + ..."),
    joint_param!("sp.K_v", NMS, NonNegative, sp.k_v[], "law 1: fast-loop (elastic-mode) damping gain of u = u_s + sp.K_v (dq - dqf)"),
    joint_param!("sp.K_i", None, NonNegative, sp.k_i[], "law 1: integral gain (1/s3), u_I' = -(nom_I + nom_J) sp.K_i (q - q_cmd) + (u - u_unsat) / sp.T_t (0: none)"),
    joint_param!("sp.T_t", SEC, Positive, sp.t_t[], "law 1: back-calculation (anti-windup) time constant of the integral term"),
    real_param!("sp.motor_loop_gain_max", None, PositiveOrInf, sp.motor_loop_gain_max, "law 1, step rule: the largest sampled motor-loop gain h sp.K_v / nom_J; past it the fast gain used is sp.motor_loop_gain_max nom_J / h"),
    real_param!("sp.velocity_filter", RAD_S, PositiveOrInf, sp.velocity_filter, "law 1: bandwidth of the first-order low-pass inside the law on dq, dqf, along the reference (sp.reference_feedforward) on their deviation from the flat point's rates, which then enter unfiltered (pole exp(-sp.velocity_filter h) per step h; INF: none)"),
    real_param!("sp.tau", SEC, Positive, sp.tau, "law 1: time constant of the first-order DSC filter x2c (the one used is max(sp.tau, sp.tau_per_step h))"),
    real_param!("sp.tau_per_step", None, NonNegative, sp.tau_per_step, "law 1: the DSC filter's smallest time constant in communication steps"),
    integer_param!("sp.hidden", Some((0, 1000)), "", |s| s.sp.hidden as i32, |s, v| s.sp.hidden = v as usize, "law 1: hidden neurons of each joint's network (0: no network)"),
    real_param!("sp.Gamma", None, NonNegative, sp.gamma_adapt, "law 1: adaptation gain of the output weights, omega' = -Gamma (O2 dz(z2) + sp.sigma omega); used as Gamma / (1 + Gamma sp.hidden h / M) at step h (0: the network does not adapt)"),
    real_param!("sp.sigma", PER_S, NonNegative, sp.sigma, "law 1: sigma-modification of the adaptation"),
    real_param!("sp.dead_zone", RAD_S, NonNegative, sp.dead_zone, "law 1: dead zone on z2 for the adaptation (no adaptation while |z2| <= sp.dead_zone)"),
    real_param!("sp.omega_max", NM, Positive, sp.omega_max, "law 1: projection radius of each joint's output-weight vector"),
    real_param!("sp.init_vartheta", None, NonNegative, sp.init.vartheta, "law 1: initial input-to-hidden weights uniform in [-sp.init_vartheta, sp.init_vartheta] (fixed: random features)"),
    real_param!("sp.init_alpha", None, NonNegative, sp.init.alpha, "law 1: initial self-feedback weights uniform in [-sp.init_alpha, sp.init_alpha] (fixed)"),
    real_param!("sp.chi_q", RAD, Positive, sp.chi_q, "law 1: scale of the network input q (chi_1 = q / sp.chi_q)"),
    real_param!("sp.chi_dq", RAD_S, Positive, sp.chi_dq, "law 1: scale of the network input dq (chi_2 = dq / sp.chi_dq)"),
    real_param!("sp.chi_ddq", RAD_S2, Positive, sp.chi_ddq, "law 1: scale of the network input ddq_cmd (chi_3 = ddq_cmd / sp.chi_ddq)"),
    real_param!("paper.gamma", None, Positive, paper.gamma, "law 2: H-infinity attenuation level; v = -(1/2 + 1/(2 gamma^2) + Lambda) s, eq. (39)"),
    real_param!("paper.tau2", SEC, Positive, paper.tau2, "law 2: time constant of the first DSC filter, eq. (24)"),
    real_param!("paper.tau3", SEC, Positive, paper.tau3, "law 2: time constant of the second DSC filter, eq. (28)"),
    real_param!("paper.tau4", SEC, Positive, paper.tau4, "law 2: time constant of the third DSC filter, eq. (31)"),
    real_param!("paper.Gamma1", None, NonNegative, paper.gamma1, "law 2: adaptation gain of network 1, eq. (37)"),
    real_param!("paper.Gamma2", None, NonNegative, paper.gamma2, "law 2: adaptation gain of network 2, eq. (38)"),
    real_param!("paper.gain_omega", None, NonNegative, paper.gain_omega, "law 2: multiplier of Gamma_i on the output-layer weights omega (1 = as printed)"),
    real_param!("paper.gain_vartheta", None, NonNegative, paper.gain_vartheta, "law 2: multiplier of Gamma_i on the input-to-hidden weights vartheta (1 = as printed)"),
    real_param!("paper.gain_alpha", None, NonNegative, paper.gain_alpha, "law 2: multiplier of Gamma_i on the self-feedback weights alpha (1 = as printed)"),
    real_param!("paper.alpha_max", None, PositiveOrInf, paper.alpha_max, "law 2: projection bound |alpha_j| <= paper.alpha_max on the self-feedback weights (INF: none)"),
    real_param!("paper.omega_max", None, PositiveOrInf, paper.omega_max, "law 2: projection bound on the norm of each output's weight vector (INF: none)"),
    real_param!("paper.init_omega", None, NonNegative, paper.init.omega, "law 2: initial output weights uniform in [-paper.init_omega, paper.init_omega]"),
    real_param!("paper.init_vartheta", None, NonNegative, paper.init.vartheta, "law 2: initial input-to-hidden weights uniform in [-paper.init_vartheta, paper.init_vartheta]"),
    real_param!("paper.init_alpha", None, NonNegative, paper.init.alpha, "law 2: initial self-feedback weights uniform in [-paper.init_alpha, paper.init_alpha]"),
    integer_param!("paper.hidden", Some((1, 1000)), "", |s| s.paper.hidden as i32, |s, v| s.paper.hidden = v as usize, "law 2: hidden neurons per network (n2)"),
    integer_param!("paper.filter_init", Some((1, 2)), "1 (paper) or 2 (measured)", |s| s.paper.filter_init.code(), |s, v| s.paper.filter_init = if v == 2 { FilterInit::Measured } else { FilterInit::Paper }, "law 2: DSC filter start: 1 = x_id(0) = x_bar_i(0) as in the paper, 2 = the measured state"),
    real_param!("paper.tau_steps_min", None, NonNegative, paper.tau_steps_min, "law 2, step rule: the law is the continuous one while every tau2, tau3, tau4 spans at least paper.tau_steps_min communication steps and the sampled loop and adaptation gains are within the limits below; past them it is derived for the step"),
    real_param!("paper.link_loop_gain_max", None, PositiveOrInf, paper.link_loop_gain_max, "law 2, step rule: the largest sampled gain h c gain_s2 G1 of the s2 (link) loop; past it gain_s2 is scaled down (INF: no limit)"),
    real_param!("paper.motor_loop_gain_max", None, PositiveOrInf, paper.motor_loop_gain_max, "law 2, step rule: the largest sampled gain h c G2 of the s4 (motor) loop; past it the s4 gain is scaled down (INF: no limit)"),
    real_param!("paper.adaptation_gain_max", None, PositiveOrInf, paper.adaptation_gain_max, "law 2, step rule: the largest sampled adaptation gain h Gamma_k max G_k of network k; past it Gamma_k is scaled down (INF: no limit)"),
    joint_param!("paper.K_nom", NMRAD, Positive, paper.k_nom[], "law 2: nominal joint stiffness of the state map x3 = K_nom qf, x4 = K_nom dqf"),
    joint_param!("paper.gain_s2", None, Positive, paper.gain_s2[], "law 2: multiplier of the H-infinity gain c on the s2 surface of this joint, v2 = -c gain_s2 s2 - s1 (1 = the paper's law; robot-file builds lower it where G2/G1 < 10)"),
    joint_param!("paper.loop_inertia", KGM2, NonNegative, paper.loop_inertia[], "law 2, step rule: link inertia M of the s2 loop gain G1 = nom_K / (paper.K_nom M) the step rule limits: the smallest the joint sees, 1/(M^-1)_ii, as paper.K_nom is derived with (0: nom_I)"),
];

/// The composite archives: the composite baseline's parameters.
pub const COMPOSITE: &[ParamDef<ControllerParams>] = &[
    integer_param!("slow_law", Some((1, 2)), "1 (PD + gravity) or 2 (computed torque)", |s| s.composite.law.code(), |s, v| s.composite.law = if v == 1 { SlowLaw::PdGravity } else { SlowLaw::ComputedTorque }, "the composite's slow law: 1 = PD plus gravity compensation, 2 = computed torque"),
    joint_param!("inertia", KGM2, Positive, composite.slow.inertia[], "nominal rigid inertia I + J of the slow model"),
    joint_param!("mgl", NM, NonNegative, composite.slow.mgl[], "nominal gravity coefficient Mgl of the slow model"),
    joint_param!("damping", NMS, NonNegative, composite.slow.damping[], "nominal viscous damping Fv + B of the slow model"),
    joint_param!("omega_n", PER_S, Positive, composite.omega_n[], "slow-loop natural frequency"),
    joint_param!("zeta", None, Positive, composite.zeta[], "slow-loop damping ratio"),
    joint_param!("K_v", NMS, NonNegative, composite.k_v[], "fast-loop gain of u = u_s + K_v (dq - dqf)"),
    joint_param!("K_i", None, NonNegative, composite_limits.k_i[], "integral gain of the slow loop, u_I' = inertia K_i e + (u - u_unsat) / T_t (0: no integrator, the law is static)"),
    joint_param!("T_t", SEC, Positive, composite_limits.t_t[], "back-calculation (anti-windup) time constant of the integral term"),
    boolean_param!("reference_feedforward", reference_feedforward, "true: outside the planned start the built-in reference's flat point replaces the rigid-model feedforward as start_feedforward's plan does: u = u_ref + u_I + inertia (omega_n^2 e + 2 zeta omega_n de) + K_v ((dq - dqf) - (dq_d - dqf_ref)), with the nominal elastic joint's input u_ref and motor rate dqf_ref along q_d (qf_ref = q_d + (nom_I q_d'' + nom_Mgl sin q_d + nom_Fv q_d') / nom_K, u_ref = nom_J qf_ref'' + nom_B qf_ref' + nom_K (qf_ref - q_d)); false: the slow law's own feedforward; not with external_reference"),
    boolean_param!("start_feedforward", plan_feedforward, "with start_shaping = true (needed): while the planned start lasts (t0 <= t < t0 + start_time) the plan's torque replaces the rigid-model feedforward, u = u_plan + u_I + inertia (omega_n^2 e + 2 zeta omega_n de) + K_v ((dq - dqf) - (dq_plan - dqf_plan)), e against q_cmd; false: the law tracks q_cmd with its own feedforward"),
];
