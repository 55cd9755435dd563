//! RNN-based dynamic surface controller (section 4, eqs. 22-39).

use crate::dsc_parts::{
    filter_start, head_len, read_head, write_head, zeros, AdaptiveNets, HeldInputs,
};
use crate::filter::FirstOrderFilter;
use crate::hinf::HInfinityTerm;
use crate::law::{apply_torque_limit, check_torque_limit, control_law_by_inherent_methods};
use crate::rnn::{InitScales, RecurrentNet};
use crate::{
    check_finite, check_inputs, check_step, non_negative, positive, ControllerInputs, NonFinite,
    ParamError,
};

/// Initial condition of the three DSC filters.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FilterInit {
    /// The paper's `x_id(0) = x_bar_i(0)` (eqs. 24, 28, 31).
    Paper,
    /// `x_id(0) = x_i(0)` (measured state), i.e. `s2 = s3 = s4 = 0` at the start.
    Measured,
}

impl FilterInit {
    /// FMU integer code: 1 = paper, 2 = measured.
    pub fn code(self) -> i32 {
        match self {
            FilterInit::Paper => 1,
            FilterInit::Measured => 2,
        }
    }

    /// Inverse of [`FilterInit::code`].
    pub fn from_code(c: i32) -> Result<Self, ParamError> {
        match c {
            1 => Ok(FilterInit::Paper),
            2 => Ok(FilterInit::Measured),
            _ => Err(ParamError::new(
                "paper.filter_init",
                format!("must be 1 (paper) or 2 (measured), got {c}"),
            )),
        }
    }
}

/// Parameters of [`RnnDsc`]. FMU variable names are given in brackets.
#[derive(Debug, Clone, PartialEq)]
pub struct RnnDscParams {
    /// Number of joints n [`n`].
    pub n: usize,
    /// Nominal joint stiffness per joint for the state map `x3 = K_nom q_f`, `x4 = K_nom q_f'` [`K_nom[i]`].
    pub k_nom: Vec<f64>,
    /// H-infinity attenuation level gamma; gain `c = 1/2 + 1/(2 gamma^2)` [`gamma`].
    pub gamma: f64,
    /// Filter time constant of step 1, eq. (24) [`tau2`].
    pub tau2: f64,
    /// Filter time constant of step 2, eq. (28) [`tau3`].
    pub tau3: f64,
    /// Filter time constant of step 3, eq. (31) [`tau4`].
    pub tau4: f64,
    /// Hidden neurons per network n2 [`hidden`].
    pub hidden: usize,
    /// Adaptation gain Gamma1 of network 1, eq. (37) [`Gamma1`].
    pub gamma1: f64,
    /// Adaptation gain Gamma2 of network 2, eq. (38) [`Gamma2`].
    pub gamma2: f64,
    /// Multiplier of Gamma_i on the output weights omega [`gain_omega`] (1 = as printed).
    pub gain_omega: f64,
    /// Multiplier of Gamma_i on the input-to-hidden weights vartheta [`gain_vartheta`] (1 = as printed).
    pub gain_vartheta: f64,
    /// Multiplier of Gamma_i on the self-feedback weights alpha [`gain_alpha`] (1 = as printed).
    pub gain_alpha: f64,
    /// Projection bound `|alpha_j| <= alpha_max` after each step; `f64::INFINITY` = none [`alpha_max`].
    pub alpha_max: f64,
    /// Projection bound on each output's weight vector, `||omega_k|| <= omega_max`
    /// (scaled back onto the ball after each step); `f64::INFINITY` = none [`omega_max`].
    pub omega_max: f64,
    /// Half-widths of the uniform initial weights [`init_omega`, `init_vartheta`, `init_alpha`].
    pub init: InitScales,
    /// Seed of the weight initialisation (SplitMix64) [`seed`].
    pub seed: u64,
    /// Initial condition of the DSC filters [`filter_init`].
    pub filter_init: FilterInit,
    /// Per-joint multiplier of the H-infinity gain c on the s2 surface (step 2):
    /// `v2_i = -c gain_s2_i s2_i - s1_i` [`gain_s2[i]`]. Empty = 1 on every joint,
    /// the paper's law. Robot-file builds lower it on joints whose loop gains
    /// `G1 = K / (m_eff K_nom)`, `G2 = K_nom / J` have `G2 / G1 < 10`, which keeps
    /// `c4 G2 / (c2 G1)` at the paper robot's 10.
    pub gain_s2: Vec<f64>,
    /// Link inertia `M` per joint of the s2 loop's gain `G1 = K / (K_nom M)`
    /// in the step rule: the smallest the joint sees on an arm, `1 / (M^-1)_ii`,
    /// the inertia `K_nom`'s design rule is derived with (the s2 loop is
    /// fastest there) [`paper.loop_inertia[i]`]. Empty, or 0 on a joint: the
    /// controller's nominal link inertia `nom_I`.
    pub loop_inertia: Vec<f64>,
    /// Nominal loop gains per joint `[G1, G2] = [K / (K_nom M), K_nom / J]` of
    /// the s2 and s4 loops (M the link inertia about the joint, J the motor
    /// inertia), for the step rule; empty = not known (no gain caps).
    pub loop_gains: Vec<[f64; 2]>,
    /// Step rule: the law stays the continuous one while every filter time
    /// constant spans at least `tau_steps_min` steps and every sampled loop
    /// gain `h c G` is at most `loop_gain_max` [`tau_steps_min`].
    pub tau_steps_min: f64,
    /// Step rule: the largest sampled loop gain `h c G2` of the s4 (motor)
    /// loop; past it the surface's gain is scaled down to it [`motor_loop_gain_max`].
    pub motor_loop_gain_max: f64,
    /// Step rule: the largest sampled loop gain `h c gain_s2 G1` of the s2
    /// (link) loop, which the motor loop and the filters lag; past it `gain_s2`
    /// is scaled down to it [`link_loop_gain_max`].
    pub link_loop_gain_max: f64,
    /// Step rule: the largest sampled adaptation gain `h Gamma_k max_i G_k,i`
    /// of network k (`G1` for network 1, `G2` for network 2); past it Gamma_k is
    /// scaled down to it [`adaptation_gain_max`].
    pub adaptation_gain_max: f64,
}

impl Default for RnnDscParams {
    /// The project's recommended single-link configuration (docs/STUDY.md).
    fn default() -> Self {
        Self {
            n: 1,
            k_nom: vec![100.0],
            gamma: 0.2,
            tau2: 1e-3,
            tau3: 1e-3,
            tau4: 1e-3,
            hidden: 10,
            gamma1: 500.0,
            gamma2: 100.0,
            gain_omega: 1.0,
            gain_vartheta: 1e-3,
            gain_alpha: 1e-3,
            alpha_max: 1.0,
            omega_max: f64::INFINITY,
            init: InitScales::uniform(0.1),
            seed: 0,
            filter_init: FilterInit::Paper,
            gain_s2: Vec::new(),
            loop_inertia: Vec::new(),
            loop_gains: Vec::new(),
            tau_steps_min: 2.0,
            motor_loop_gain_max: 1.5,
            link_loop_gain_max: 0.3,
            adaptation_gain_max: 20.0,
        }
    }
}

impl RnnDscParams {
    /// The paper's printed configuration (section 5): tau = 0.05, Gamma1 = Gamma2 = 1000,
    /// 10 hidden neurons, all weights random in [-1, 1], no per-layer gains, no projection.
    /// The single joint, `K_nom`, network size, filter start and step rule are
    /// those of [`RnnDscParams::default`].
    pub fn paper(gamma: f64, seed: u64) -> Self {
        Self {
            gamma,
            tau2: 0.05,
            tau3: 0.05,
            tau4: 0.05,
            gamma1: 1000.0,
            gamma2: 1000.0,
            gain_omega: 1.0,
            gain_vartheta: 1.0,
            gain_alpha: 1.0,
            alpha_max: f64::INFINITY,
            omega_max: f64::INFINITY,
            init: InitScales::uniform(1.0),
            seed,
            ..Self::default()
        }
    }

    /// Recommended defaults for `n` joints with nominal stiffness `k_nom` on each.
    ///
    /// `n = 1` is [`RnnDscParams::default`] (with `K_nom = k_nom`). For `n >= 2` the
    /// filters are faster (`tau = 2.5e-4`) and `Gamma1 = 300`: the light distal link
    /// of the study's 2R arm makes `G1 = M^-1` about ten times larger than the
    /// single link's `1/I`, and with `tau = 1e-3` the arm diverges.
    /// For `n >= 3` also `gamma = 0.25` and `tau = 1e-4`: on the
    /// three-link example the motor loop's gain `c K_nom / J` (c = 13 at gamma 0.2)
    /// reaches the stability limit of the 1e-4 s sampling, and every setting at
    /// gamma 0.2 diverges within 0.05 s. These values assume a per-joint `K_nom`
    /// chosen for the robot (`cargo xtask bundle --robot` writes one into the archive).
    pub fn for_joints(n: usize, k_nom: f64) -> Self {
        let mut p = Self {
            n,
            k_nom: vec![k_nom; n],
            ..Self::default()
        };
        if n >= 2 {
            (p.tau2, p.tau3, p.tau4) = (2.5e-4, 2.5e-4, 2.5e-4);
            p.gamma1 = 300.0;
        }
        if n >= 3 {
            (p.tau2, p.tau3, p.tau4) = (1e-4, 1e-4, 1e-4);
            p.gamma = 0.25;
        }
        p
    }

    /// Checks every parameter; the error names the FMU variable.
    pub fn validate(&self) -> Result<(), ParamError> {
        if self.n == 0 {
            return Err(ParamError::new("n", "must be >= 1"));
        }
        crate::per_joint("paper.K_nom", &self.k_nom, self.n, positive)?;
        positive("paper.gamma", self.gamma)?;
        positive("paper.tau2", self.tau2)?;
        positive("paper.tau3", self.tau3)?;
        positive("paper.tau4", self.tau4)?;
        if self.hidden == 0 {
            return Err(ParamError::new("paper.hidden", "must be >= 1"));
        }
        non_negative("paper.Gamma1", self.gamma1)?;
        non_negative("paper.Gamma2", self.gamma2)?;
        non_negative("paper.gain_omega", self.gain_omega)?;
        non_negative("paper.gain_vartheta", self.gain_vartheta)?;
        non_negative("paper.gain_alpha", self.gain_alpha)?;
        crate::positive_or_infinite("paper.alpha_max", self.alpha_max)?;
        crate::positive_or_infinite("paper.omega_max", self.omega_max)?;
        non_negative("paper.init_omega", self.init.omega)?;
        non_negative("paper.init_vartheta", self.init.vartheta)?;
        non_negative("paper.init_alpha", self.init.alpha)?;
        if !self.gain_s2.is_empty() {
            crate::per_joint("paper.gain_s2", &self.gain_s2, self.n, positive)?;
        }
        if !self.loop_inertia.is_empty() {
            crate::per_joint(
                "paper.loop_inertia",
                &self.loop_inertia,
                self.n,
                non_negative,
            )?;
        }
        if !self.loop_gains.is_empty() {
            let g1: Vec<f64> = self.loop_gains.iter().map(|g| g[0]).collect();
            let g2: Vec<f64> = self.loop_gains.iter().map(|g| g[1]).collect();
            crate::per_joint("G1", &g1, self.n, positive)?;
            crate::per_joint("G2", &g2, self.n, positive)?;
        }
        non_negative("paper.tau_steps_min", self.tau_steps_min)?;
        crate::positive_or_infinite("paper.motor_loop_gain_max", self.motor_loop_gain_max)?;
        crate::positive_or_infinite("paper.link_loop_gain_max", self.link_loop_gain_max)?;
        crate::positive_or_infinite("paper.adaptation_gain_max", self.adaptation_gain_max)?;
        Ok(())
    }
}

/// Intermediate DSC signals of the last `output` call (each an n-vector).
#[derive(Debug, Clone)]
pub struct DscSignals {
    /// Error surfaces s1..s4.
    pub s: [Vec<f64>; 4],
    /// Robust terms v1..v4 (eq. 39).
    pub v: [Vec<f64>; 4],
    /// Virtual controls x2bar, x3bar, x4bar (eqs. 23, 27, 30).
    pub x_bar: [Vec<f64>; 3],
    /// Filter outputs x2d, x3d, x4d used at this point (after initialisation).
    pub x_d: [Vec<f64>; 3],
    /// Filter derivatives x2d', x3d', x4d'.
    pub x_d_dot: [Vec<f64>; 3],
    /// Network outputs H1hat, H2hat.
    pub h_hat: [Vec<f64>; 2],
}

impl DscSignals {
    fn new(n: usize) -> Self {
        Self {
            s: zeros(n),
            v: zeros(n),
            x_bar: zeros(n),
            x_d: zeros(n),
            x_d_dot: zeros(n),
            h_hat: zeros(n),
        }
    }

    /// Filter stage `m` (x2d, x3d, x4d) at this point, from the virtual
    /// control `x_bar[m]`: its output `x_d[m]` (the stored state once the law
    /// has run, at the first sample the start of `init`, from `x_bar[m]` or
    /// from `measured`) and its derivative `x_d_dot[m]`.
    fn filter(
        &mut self,
        m: usize,
        filter: &FirstOrderFilter,
        initialized: bool,
        init: FilterInit,
        measured: impl Fn(usize) -> f64,
    ) {
        for (i, x_d) in self.x_d[m].iter_mut().enumerate() {
            *x_d = filter_start(
                initialized,
                init,
                filter.state()[i],
                self.x_bar[m][i],
                measured(i),
            );
        }
        filter.derivative_at(&self.x_d[m], &self.x_bar[m], &mut self.x_d_dot[m]);
    }
}

/// `H1hat` (`m = 0`) or `H2hat` (`m = 1`) into `sig.h_hat[m]`: the oracle's
/// value if one is given, else the networks'.
#[inline]
fn network_term<'o>(
    nets: &mut AdaptiveNets,
    oracle: Option<&mut (dyn HOracle + 'o)>,
    m: usize,
    inp: &ControllerInputs,
    sig: &mut DscSignals,
) {
    match oracle {
        Some(o) => {
            let mut h = std::mem::take(&mut sig.h_hat[m]);
            if m == 0 {
                o.h1(inp, sig, &mut h);
            } else {
                o.h2(inp, sig, &mut h);
            }
            sig.h_hat[m] = h;
        }
        None if m == 0 => nets.h1(inp, &mut sig.h_hat[0]),
        None => nets.h2(inp, &mut sig.h_hat[1]),
    }
}

/// Replaces the two networks by known functions (studies with an exact model;
/// public with the `study-hooks` feature).
///
/// `h1` is called after `s2` and `x2d'` are known, `h2` after `x4d'`.
#[cfg_attr(not(feature = "study-hooks"), allow(dead_code))]
pub trait HOracle {
    /// `H1(chi1)` of eq. (25).
    fn h1(&mut self, inp: &ControllerInputs, sig: &DscSignals, out: &mut [f64]);
    /// `H2(chi2)` of eq. (32).
    fn h2(&mut self, inp: &ControllerInputs, sig: &DscSignals, out: &mut [f64]);
}

const RNN_DSC_STATE_TAG: f64 = 2_024_001.0;

/// The RNN-based robust dynamic surface controller.
///
/// State map `x1 = q, x2 = q', x3 = K_nom q_f, x4 = K_nom q_f'`. Per joint vector:
/// ```text
/// s1 = x1 - q_d,  x2bar = v1 + q_d',         tau2 x2d' + x2d = x2bar
/// s2 = x2 - x2d,  x3bar = v2 - H1hat(chi1),  tau3 x3d' + x3d = x3bar
/// s3 = x3 - x3d,  x4bar = v3 + x3d',         tau4 x4d' + x4d = x4bar
/// s4 = x4 - x4d,  u     = v4 - H2hat(chi2)
/// ```
/// with `v` from [`HInfinityTerm`], `chi1 = [q; q'; q_d]`, `chi2 = [q; q'; q_f; q_f'; q_d]`
/// (joint vectors stacked), and the adaptive laws `theta1' = Gamma1 (dH1/dtheta1)^T s2`,
/// `theta2' = Gamma2 (dH2/dtheta2)^T s4` (eqs. 37-38).
///
/// `advance(h)` integrates from the values computed by the last `output`: the
/// filters exactly (zero-order hold), the weights by one forward-Euler step
/// (then the alpha projection), and the networks' hidden states by one
/// recurrent iteration (`O2(N-1) <- O2(N)`, so one iteration per communication step).
///
/// The law itself has no torque limit; [`RnnDsc::with_limit`] clips its output.
#[derive(Debug, Clone)]
pub struct RnnDsc {
    p: RnnDscParams,
    hinf: HInfinityTerm,
    f2: FirstOrderFilter,
    f3: FirstOrderFilter,
    f4: FirstOrderFilter,
    nets: AdaptiveNets,
    /// Torque limit per joint (`+inf`: none), applied to the output.
    u_max: Vec<f64>,
    /// What the step rule derived from the communication step.
    rule: StepRule,
    initialized: bool,
    held: HeldInputs,
    // --- cache of the last output() ---
    cache_valid: bool,
    cache_oracle: bool,
    sig: DscSignals,
    /// The law's torque before the limit.
    u: Vec<f64>,
    // --- scratch for advance() ---
    new_xd: [Vec<f64>; 3],
}

impl RnnDsc {
    /// The least bandwidth (times 1/h) of a velocity estimate this law is
    /// given: both poles of the estimate at most exp(-6) per step. The law's
    /// motor loop (c K_nom / nom_J = 1300 rad/s at the single-link defaults)
    /// does not tolerate an estimate lagging by more than about a step
    /// (docs/reproduction.md, "In a real loop").
    pub const ESTIMATE_BANDWIDTH_PER_STEP: f64 = 6.0;

    /// The communication steps the law works at (s): the paper's runs are at
    /// 1e-4 s and its step rule holds the paper's robot to 2e-3 s; at 5e-3 s
    /// its loops run away.
    pub const STEP_DOMAIN: (f64, f64) = (1e-5, 2e-3);

    /// Validates `params` and builds the controller in its initial state.
    pub fn new(params: RnnDscParams) -> Result<Self, ParamError> {
        let n = params.n;
        Self::with_limit(params, vec![f64::INFINITY; n])
    }

    /// The controller with its output clipped to `|u_i| <= u_max[i]`
    /// (`+inf`: no limit on that joint).
    pub fn with_limit(params: RnnDscParams, u_max: Vec<f64>) -> Result<Self, ParamError> {
        params.validate()?;
        let n = params.n;
        check_torque_limit(&u_max, n)?;
        let mut c = Self {
            hinf: HInfinityTerm::new(params.gamma),
            f2: FirstOrderFilter::new(n, params.tau2),
            f3: FirstOrderFilter::new(n, params.tau3),
            f4: FirstOrderFilter::new(n, params.tau4),
            nets: AdaptiveNets::new(&params),
            u_max,
            rule: StepRule::continuous(&params),
            initialized: false,
            held: HeldInputs::new(n),
            cache_valid: false,
            cache_oracle: false,
            sig: DscSignals::new(n),
            u: vec![0.0; n],
            new_xd: zeros(n),
            p: params,
        };
        c.reset();
        Ok(c)
    }

    /// Parameters.
    pub fn params(&self) -> &RnnDscParams {
        &self.p
    }

    /// Number of joints.
    pub fn n(&self) -> usize {
        self.p.n
    }

    /// Network 1 (approximates H1).
    pub fn net1(&self) -> &RecurrentNet {
        &self.nets.net1
    }

    /// Network 2 (approximates H2).
    pub fn net2(&self) -> &RecurrentNet {
        &self.nets.net2
    }

    /// Signals of the last `output` call.
    pub fn signals(&self) -> &DscSignals {
        &self.sig
    }

    /// Back to the initial state: weights redrawn from `seed`, filters uninitialised, inputs zero.
    pub fn reset(&mut self) {
        self.nets.reset();
        self.f2.state_mut().fill(0.0);
        self.f3.state_mut().fill(0.0);
        self.f4.state_mut().fill(0.0);
        self.clear_step();
        self.initialized = false;
        self.held.clear();
        self.cache_valid = false;
    }

    /// Back to no derived step: the continuous law.
    fn clear_step(&mut self) {
        self.rule.clear(&self.p);
        self.apply_step_rule();
    }

    /// Gives the filters and the networks' adaptation what the step rule says.
    fn apply_step_rule(&mut self) {
        let mean_slope = self.rule.sampled.then_some(self.rule.h);
        for f in [&mut self.f2, &mut self.f3, &mut self.f4] {
            f.use_mean_slope(mean_slope);
        }
        let [g1, g2] = self.rule.gammas;
        self.nets.set_gains(&self.p, g1, g2);
    }

    /// Computes `u` at the current communication point (direct feedthrough).
    ///
    /// The inputs are stored (held for `advance`); the persistent state is not changed,
    /// so calling `output` again with other inputs before `advance` is allowed.
    pub fn output(&mut self, inp: &ControllerInputs, u: &mut [f64]) -> Result<(), NonFinite> {
        self.output_impl(inp, None, u)
    }

    /// Like [`RnnDsc::output`] but with `H1`, `H2` supplied by `oracle` instead of the
    /// networks; the following `advance` then does not adapt the weights.
    #[cfg(feature = "study-hooks")]
    pub fn output_with_oracle(
        &mut self,
        inp: &ControllerInputs,
        oracle: &mut dyn HOracle,
        u: &mut [f64],
    ) -> Result<(), NonFinite> {
        self.output_impl(inp, Some(oracle), u)
    }

    fn output_impl(
        &mut self,
        inp: &ControllerInputs,
        oracle: Option<&mut dyn HOracle>,
        u: &mut [f64],
    ) -> Result<(), NonFinite> {
        let n = self.p.n;
        assert_eq!(u.len(), n, "u must have one entry per joint");
        check_inputs(inp, n)?;
        self.held.store(inp);
        self.compute(inp, oracle);
        u.copy_from_slice(&self.u);
        let finite = check_finite(u, "u", inp.t);
        apply_torque_limit(&self.u_max, u);
        finite
    }

    /// Evaluates the four DSC steps into the cache.
    fn compute(&mut self, inp: &ControllerInputs, mut oracle: Option<&mut dyn HOracle>) {
        let n = self.p.n;
        let init = self.initialized;
        let start = self.p.filter_init;
        let sig = &mut self.sig;
        let k = &self.p.k_nom;
        let hinf = self.hinf;

        // Step 1: s1, v1, x2bar, x2d.
        for i in 0..n {
            sig.s[0][i] = inp.q[i] - inp.q_d[i];
        }
        hinf.stage(&sig.s[0], None, &mut sig.v[0]);
        for i in 0..n {
            sig.x_bar[0][i] = sig.v[0][i] + inp.dq_d[i];
        }
        sig.filter(0, &self.f2, init, start, |i| inp.dq[i]);

        // Step 2: s2, v2, H1hat, x3bar, x3d.
        for i in 0..n {
            sig.s[1][i] = inp.dq[i] - sig.x_d[0][i];
        }
        {
            let (a, b) = sig.s.split_at(1);
            hinf.stage_scaled(&b[0], Some(&a[0]), &self.rule.gain_s2, &mut sig.v[1]);
        }
        network_term(&mut self.nets, oracle.as_deref_mut(), 0, inp, sig);
        for i in 0..n {
            sig.x_bar[1][i] = sig.v[1][i] - sig.h_hat[0][i];
        }
        sig.filter(1, &self.f3, init, start, |i| k[i] * inp.qf[i]);

        // Step 3: s3, v3, x4bar, x4d.
        for i in 0..n {
            sig.s[2][i] = k[i] * inp.qf[i] - sig.x_d[1][i];
        }
        {
            let (a, b) = sig.s.split_at(2);
            hinf.stage(&b[0], Some(&a[1]), &mut sig.v[2]);
        }
        for i in 0..n {
            sig.x_bar[2][i] = sig.v[2][i] + sig.x_d_dot[1][i];
        }
        sig.filter(2, &self.f4, init, start, |i| k[i] * inp.dqf[i]);

        // Step 4: s4, v4, H2hat, u.
        for i in 0..n {
            sig.s[3][i] = k[i] * inp.dqf[i] - sig.x_d[2][i];
        }
        {
            let (a, b) = sig.s.split_at(3);
            if self.rule.gain_s4.is_empty() {
                hinf.stage(&b[0], Some(&a[2]), &mut sig.v[3]);
            } else {
                hinf.stage_scaled(&b[0], Some(&a[2]), &self.rule.gain_s4, &mut sig.v[3]);
            }
        }
        let oracle_used = oracle.is_some();
        network_term(&mut self.nets, oracle, 1, inp, sig);
        for i in 0..n {
            self.u[i] = sig.v[3][i] - sig.h_hat[1][i];
        }
        self.cache_valid = true;
        self.cache_oracle = oracle_used;
    }

    /// The s2 and s4 gain scales per joint in use (empty: 1 on every joint).
    pub fn surface_gains(&self) -> (&[f64], &[f64]) {
        (&self.rule.gain_s2, &self.rule.gain_s4)
    }

    /// Sets the communication step and derives the step rule for it (at the
    /// first call and again when the step changes; filter outputs and weights
    /// carry over). The law is the continuous one while it is slow against the
    /// step: every `tau_i >= tau_steps_min h` and every sampled loop gain
    /// `h c gain_s2 G1`, `h c G2` at most `loop_gain_max`. Past that it is the
    /// sampled law: the filter derivatives that feed the next surface are the
    /// filters' mean slopes over the step (the exact zero-order-hold filter
    /// moves by that much, the continuous derivative overstates it by
    /// `(h/tau) / (1 - exp(-h/tau))`), and the s2 and s4 gains are scaled so that
    /// no sampled loop gain exceeds `loop_gain_max`.
    pub fn set_step(&mut self, h: f64) -> Result<(), String> {
        if !(h.is_finite() && h > 0.0) {
            return Err(format!(
                "communication step must be finite and > 0, got {h}"
            ));
        }
        if !self.rule.h.is_nan() && (h - self.rule.h).abs() <= 1e-9 * self.rule.h {
            return Ok(());
        }
        self.rule.derive(&self.p, self.hinf.gain(), h);
        self.apply_step_rule();
        if self.rule.sampled {
            self.cache_valid = false;
        }
        Ok(())
    }

    /// Gamma1, Gamma2 in use (capped by the step rule where it applies).
    pub fn adaptation_gains(&self) -> [f64; 2] {
        self.rule.gammas
    }

    /// Whether the step rule runs the sampled law (see [`Self::set_step`]).
    pub fn is_sampled(&self) -> bool {
        self.rule.sampled
    }

    /// Integrates the internal state from the last communication point over `h`.
    ///
    /// Uses the values of the last `output` (recomputed from the held inputs if none
    /// since the last `advance` or `read_state`). On a non-finite result nothing is
    /// changed and the offending quantity is returned.
    pub fn advance(&mut self, h: f64) -> Result<(), NonFinite> {
        let t = self.held.t();
        check_step(h, t)?;
        if h == 0.0 {
            return Ok(());
        }
        if !self.cache_valid {
            let held = std::mem::take(&mut self.held);
            self.compute(&held.inputs(), None);
            self.held = held;
        }
        check_finite(&self.u, "u", t)?;
        // Filters: exact ZOH step from the (initialised) filter values.
        let filters = [&mut self.f2, &mut self.f3, &mut self.f4];
        for (m, f) in filters.into_iter().enumerate() {
            f.step_from(&self.sig.x_d[m], &self.sig.x_bar[m], h, &mut self.new_xd[m]);
        }
        check_finite(&self.new_xd[0], "x2d", t)?;
        check_finite(&self.new_xd[1], "x3d", t)?;
        check_finite(&self.new_xd[2], "x4d", t)?;
        let adapt = !self.cache_oracle;
        if adapt {
            self.nets.adapt(&self.sig.s[1], &self.sig.s[3], h, t)?;
        }
        // Commit.
        self.f2.state_mut().copy_from_slice(&self.new_xd[0]);
        self.f3.state_mut().copy_from_slice(&self.new_xd[1]);
        self.f4.state_mut().copy_from_slice(&self.new_xd[2]);
        if adapt {
            self.nets.commit();
        }
        self.initialized = true;
        self.cache_valid = false;
        Ok(())
    }

    fn state_len(&self) -> usize {
        head_len(self.p.n) + 3 * self.p.n + self.nets.state_len() + 1
    }

    /// Serialises the complete internal state (header, held inputs, filters,
    /// weights, hidden states, the step the step rules were derived for).
    pub fn write_state(&self, out: &mut Vec<f64>) {
        out.clear();
        out.reserve(self.state_len());
        write_head(
            out,
            RNN_DSC_STATE_TAG,
            self.p.hidden,
            self.initialized,
            &self.held,
        );
        out.extend_from_slice(self.f2.state());
        out.extend_from_slice(self.f3.state());
        out.extend_from_slice(self.f4.state());
        self.nets.write(out);
        // The step of the step rule; 0 = none derived yet.
        out.push(if self.rule.h.is_nan() {
            0.0
        } else {
            self.rule.h
        });
    }

    /// Restores a state written by [`RnnDsc::write_state`] for the same dimensions.
    pub fn read_state(&mut self, s: &[f64]) -> Result<(), String> {
        let n = self.p.n;
        let mut r = read_head(
            s,
            RNN_DSC_STATE_TAG,
            "an RnnDsc",
            self.p.hidden,
            self.state_len(),
            &mut self.initialized,
            &mut self.held,
        )?;
        self.f2.state_mut().copy_from_slice(r.take(n));
        self.f3.state_mut().copy_from_slice(r.take(n));
        self.f4.state_mut().copy_from_slice(r.take(n));
        self.nets.read(&mut r);
        let h = r.take(1)[0];
        self.clear_step();
        if h != 0.0 {
            self.set_step(h)?;
        }
        self.cache_valid = false;
        Ok(())
    }
}

/// What [`RnnDsc::set_step`] derives from the communication step: whether
/// the law runs sampled, and the gains it runs with.
#[derive(Debug, Clone)]
struct StepRule {
    /// The step the rule was derived for (NaN: none yet).
    h: f64,
    /// Whether the law runs sampled (the filters feed their mean slopes forward).
    sampled: bool,
    /// Per-joint scale of c on the s2 surface: `gain_s2`, capped by the
    /// rule (empty: 1 on every joint).
    gain_s2: Vec<f64>,
    /// Per-joint scale of c on the s4 surface (empty: 1 on every joint).
    gain_s4: Vec<f64>,
    /// Gamma1, Gamma2 in use (the printed ones, or capped by the rule).
    gammas: [f64; 2],
}

impl StepRule {
    /// No step derived: the continuous law with the printed gains.
    fn continuous(p: &RnnDscParams) -> Self {
        StepRule {
            h: f64::NAN,
            sampled: false,
            gain_s2: p.gain_s2.clone(),
            gain_s4: Vec::new(),
            gammas: [p.gamma1, p.gamma2],
        }
    }

    /// Back to [`Self::continuous`], keeping the vectors' storage.
    fn clear(&mut self, p: &RnnDscParams) {
        self.h = f64::NAN;
        self.sampled = false;
        self.gain_s2.clone_from(&p.gain_s2);
        self.gain_s4.clear();
        self.gammas = [p.gamma1, p.gamma2];
    }

    /// The rule for the step `h` with the H-infinity gain `c` (see
    /// [`RnnDsc::set_step`]).
    fn derive(&mut self, p: &RnnDscParams, c: f64, h: f64) {
        self.clear(p);
        self.h = h;
        let n = p.n;
        let (lim1, lim2) = (p.link_loop_gain_max, p.motor_loop_gain_max);
        let s2 = |i: usize| p.gain_s2.get(i).copied().unwrap_or(1.0);
        let slow_filters = [p.tau2, p.tau3, p.tau4]
            .iter()
            .all(|&tau| tau >= p.tau_steps_min * h);
        let slow_loops = p
            .loop_gains
            .iter()
            .enumerate()
            .all(|(i, g)| h * c * s2(i) * g[0] <= lim1 && h * c * g[1] <= lim2);
        let g_max = |k: usize| p.loop_gains.iter().map(|g| g[k]).fold(0.0, f64::max);
        let adapt_max = p.adaptation_gain_max;
        let gamma = [p.gamma1, p.gamma2];
        let slow_adaptation = (0..2).all(|k| h * gamma[k] * g_max(k) <= adapt_max);
        if slow_filters && slow_loops && slow_adaptation {
            return;
        }
        self.sampled = true;
        if !p.loop_gains.is_empty() {
            self.gain_s2 = (0..n)
                .map(|i| s2(i).min(lim1 / (h * c * p.loop_gains[i][0])))
                .collect();
            self.gain_s4 = (0..n)
                .map(|i| (lim2 / (h * c * p.loop_gains[i][1])).min(1.0))
                .collect();
            self.gammas = [0, 1].map(|k| gamma[k].min(adapt_max / (h * g_max(k))));
        }
    }
}

control_law_by_inherent_methods!(RnnDsc, {
    fn set_step(&mut self, h: f64) -> Result<(), String> {
        RnnDsc::set_step(self, h)
    }
    fn velocity_estimate_bandwidth_per_step(&self) -> f64 {
        RnnDsc::ESTIMATE_BANDWIDTH_PER_STEP
    }
    fn step_domain(&self) -> (f64, f64) {
        RnnDsc::STEP_DOMAIN
    }
    fn name(&self) -> &'static str {
        "paper's RNN-DSC (law = 2)"
    }
});

#[cfg(test)]
mod tests {
    use super::*;

    /// Single-link flexible joint (paper eqs. 50-51), semi-implicit Euler, for tests only.
    fn plant_step(x: &mut [f64; 4], u: f64, h: f64) {
        let (i, j, mgl, k, b1, b2) = (0.1, 1.0, 0.98, 100.0, 1.0, 1.0);
        let ddq = (k * (x[2] - x[0]) - mgl * x[0].sin() - b1 * x[1]) / i;
        let ddqf = (u - b2 * x[3] - k * (x[2] - x[0])) / j;
        x[1] += h * ddq;
        x[3] += h * ddqf;
        x[0] += h * x[1];
        x[2] += h * x[3];
    }

    /// Runs `steps` closed-loop steps from `x`, returning the torques.
    fn run(c: &mut RnnDsc, x: &mut [f64; 4], t0: f64, steps: usize) -> Vec<f64> {
        let h = 1e-4;
        let mut us = Vec::new();
        for k in 0..steps {
            let t = t0 + k as f64 * h;
            let (qd, dqd, ddqd) = (
                (2.0 * t).sin(),
                2.0 * (2.0 * t).cos(),
                -4.0 * (2.0 * t).sin(),
            );
            let r3 = ([qd], [dqd], [ddqd]);
            let inp = ControllerInputs::from_state(t, &x[..], &r3.0, &r3.1, &r3.2);
            let mut u = [0.0];
            c.output(&inp, &mut u).unwrap();
            c.advance(h).unwrap();
            plant_step(x, u[0], h);
            us.push(u[0]);
        }
        us
    }

    /// The paper link's loop gains `[G1, G2] = [K / (K_nom I), K_nom / J]`.
    const PAPER_LOOP_GAINS: [f64; 2] = [100.0 / (100.0 * 0.1), 100.0 / 1.0];

    /// Closed loop on the paper link at communication step `h` (the plant in 20
    /// substeps); the mean squared error over 1 s..t_end and max |u| after 1 s,
    /// or `None` if the law fails (a non-finite value) or |q| exceeds 100 rad.
    fn tracking_at(c: &mut RnnDsc, h: f64, t_end: f64) -> Option<(f64, f64)> {
        c.set_step(h).unwrap();
        let mut x = [0.0; 4];
        let (mut se, mut count, mut peak) = (0.0, 0usize, 0.0f64);
        let steps = (t_end / h).round() as usize;
        for k in 0..steps {
            let t = k as f64 * h;
            let r = (
                [(2.0 * t).sin()],
                [2.0 * (2.0 * t).cos()],
                [-4.0 * (2.0 * t).sin()],
            );
            let inp = ControllerInputs::from_state(t, &x, &r.0, &r.1, &r.2);
            let mut u = [0.0];
            c.output(&inp, &mut u).ok()?;
            c.advance(h).ok()?;
            if x[0].is_nan() || x[0].abs() > 100.0 {
                return None;
            }
            if t >= 1.0 {
                se += (x[0] - r.0[0]).powi(2);
                count += 1;
                peak = peak.max(u[0].abs());
            }
            for _ in 0..20 {
                plant_step(&mut x, u[0], h / 20.0);
            }
        }
        Some((se / count as f64, peak))
    }

    #[test]
    fn the_step_rule_keeps_the_paper_law_tracking_at_2_ms() {
        let with_rule = RnnDscParams {
            loop_gains: vec![PAPER_LOOP_GAINS],
            ..RnnDscParams::default()
        };
        let (mse, peak) = tracking_at(&mut RnnDsc::new(with_rule.clone()).unwrap(), 2e-3, 4.0)
            .expect("the sampled law tracks at 2 ms");
        let (mse_ref, peak_ref) =
            tracking_at(&mut RnnDsc::new(with_rule.clone()).unwrap(), 1e-4, 4.0).unwrap();
        // As at the paper's 1e-4 s (where the rule leaves the law as printed).
        assert!(mse < 1.2 * mse_ref, "mse {mse} vs {mse_ref} at 1e-4 s");
        assert!(peak < 1.5 * peak_ref, "peak {peak} vs {peak_ref} at 1e-4 s");
        // The continuous law at the same step diverges.
        let without = RnnDscParams {
            tau_steps_min: 0.0,
            link_loop_gain_max: f64::INFINITY,
            motor_loop_gain_max: f64::INFINITY,
            adaptation_gain_max: f64::INFINITY,
            ..with_rule
        };
        let mut c = RnnDsc::new(without).unwrap();
        let lost = tracking_at(&mut c, 2e-3, 4.0);
        assert!(lost.is_none_or(|(_, peak)| peak > 1e3), "{lost:?}");
        assert!(!c.is_sampled());
    }

    #[test]
    fn the_step_rule_derives_its_quantities_from_the_step() {
        let p = RnnDscParams {
            loop_gains: vec![PAPER_LOOP_GAINS],
            ..RnnDscParams::default()
        };
        let c_inf = 0.5 + 0.5 / (p.gamma * p.gamma);
        // At the paper's 1e-4 s every loop is slow: the continuous law, bit for bit.
        let mut a = RnnDsc::new(p.clone()).unwrap();
        let mut b = RnnDsc::new(p.clone()).unwrap();
        a.set_step(1e-4).unwrap();
        assert!(!a.is_sampled());
        let mut x = [0.0; 4];
        assert_eq!(
            run(&mut a, &mut x, 0.0, 300),
            run(&mut b, &mut [0.0; 4], 0.0, 300)
        );
        // At 2 ms: tau = 1e-3 < 2 h, h c G2 = 2.6 > 1.5, h Gamma2 G2 = 20 (at the
        // limit: unchanged), h Gamma1 G1 = 10.
        let h = 2e-3;
        a.set_step(h).unwrap();
        assert!(a.is_sampled());
        let (s2, s4) = a.surface_gains();
        assert_eq!(s2, [1.0], "h c G1 = 0.26 <= 0.3");
        assert!((s4[0] - 1.5 / (h * c_inf * 100.0)).abs() < 1e-12, "{s4:?}");
        let [g1, g2] = a.adaptation_gains();
        assert_eq!(g1, 500.0, "h Gamma1 G1 = 10 <= 20");
        assert_eq!(g2, 100.0, "h Gamma2 G2 = 20 <= 20");
        // A light link (G1 = 104, the two-link preset's distal joint): the s2 gain
        // and Gamma1 are capped at their sampled limits.
        let mut light = RnnDsc::new(RnnDscParams {
            loop_gains: vec![[104.0, 100.0]],
            ..p.clone()
        })
        .unwrap();
        light.set_step(h).unwrap();
        let want_s2 = 0.3 / (h * c_inf * 104.0);
        assert!((light.surface_gains().0[0] - want_s2).abs() < 1e-12);
        let want_g1 = 20.0 / (h * 104.0);
        assert!((light.adaptation_gains()[0] - want_g1).abs() < 1e-9);
        // The filter derivatives fed forward are the mean slopes over the step.
        let v = [0.1, 0.2, 0.5, 0.03, 0.0, 2.0, 0.0];
        let mut u = [0.0];
        a.output(&zero_inputs(0.03, &v), &mut u).unwrap();
        let sig = a.signals();
        for m in 0..3 {
            let want = (sig.x_bar[m][0] - sig.x_d[m][0]) * (1.0 - (-h / 1e-3f64).exp()) / h;
            assert!((sig.x_d_dot[m][0] - want).abs() <= 1e-9 * want.abs().max(1.0));
        }
        // A state written at 2 ms restores the derived step; back at 1e-4 s the
        // continuous law again.
        let mut saved = Vec::new();
        a.write_state(&mut saved);
        let mut r = RnnDsc::new(p).unwrap();
        r.read_state(&saved).unwrap();
        assert!(r.is_sampled());
        assert_eq!(r.surface_gains(), a.surface_gains());
        a.set_step(1e-4).unwrap();
        assert!(!a.is_sampled());
        assert_eq!(a.adaptation_gains(), [500.0, 100.0]);
        assert!(a.surface_gains().1.is_empty());
    }

    /// One joint's inputs `v = [q, q', q_f, q_f', q_d, q_d', q_d'']`.
    fn zero_inputs(t: f64, v: &[f64; 7]) -> ControllerInputs<'_> {
        ControllerInputs::from_state(t, &v[0..4], &v[4..5], &v[5..6], &v[6..7])
    }

    #[test]
    fn first_output_matches_hand_computation_paper_init() {
        // Zero weights, so H1hat = H2hat = 0; gamma = 1 gives c = 1.
        let p = RnnDscParams {
            gamma: 1.0,
            init: InitScales::uniform(0.0),
            ..RnnDscParams::default()
        };
        let mut c = RnnDsc::new(p).unwrap();
        // q = 0.1, dq = 0.2, qf = 0.01, dqf = 0.03, q_d = 0, dq_d = 2
        let v = [0.1, 0.2, 0.01, 0.03, 0.0, 2.0, 0.0];
        let mut u = [0.0];
        c.output(&zero_inputs(0.0, &v), &mut u).unwrap();
        let s1 = 0.1;
        let x2bar = -s1 + 2.0; // x2d(0) = x2bar(0)
        let s2 = 0.2 - x2bar;
        let x3bar = -s2 - s1; // x3d(0) = x3bar(0), x3d' = 0
        let s3 = 100.0 * 0.01 - x3bar;
        let x4bar = -s3 - s2; // x4d(0) = x4bar(0)
        let s4 = 100.0 * 0.03 - x4bar;
        let want = -s4 - s3;
        assert!((u[0] - want).abs() < 1e-12, "{} vs {want}", u[0]);
        assert_eq!(c.signals().x_d_dot[1][0], 0.0);
    }

    /// gain_s2 scales c on the s2 surface only: the hand computation above
    /// with v2 = -0.5 c s2 - s1; an empty vector and 1 give the same bits.
    #[test]
    fn gain_s2_scales_the_second_surface_only() {
        let p = RnnDscParams {
            gamma: 1.0,
            init: InitScales::uniform(0.0),
            gain_s2: vec![0.5],
            ..RnnDscParams::default()
        };
        let mut c = RnnDsc::new(p.clone()).unwrap();
        let v = [0.1, 0.2, 0.01, 0.03, 0.0, 2.0, 0.0];
        let mut u = [0.0];
        c.output(&zero_inputs(0.0, &v), &mut u).unwrap();
        let s1 = 0.1;
        let x2bar = -s1 + 2.0;
        let s2 = 0.2 - x2bar;
        let x3bar = -0.5 * s2 - s1;
        let s3 = 100.0 * 0.01 - x3bar;
        let x4bar = -s3 - s2;
        let s4 = 100.0 * 0.03 - x4bar;
        let want = -s4 - s3;
        assert!((u[0] - want).abs() < 1e-12, "{} vs {want}", u[0]);
        let run = |g: Vec<f64>| {
            let mut c = RnnDsc::new(RnnDscParams {
                gain_s2: g,
                ..RnnDscParams::default()
            })
            .unwrap();
            let mut u = [0.0];
            let mut out = Vec::new();
            for k in 0..200 {
                let t = k as f64 * 1e-4;
                let x = [
                    0.1 * t.sin(),
                    0.1 * t.cos(),
                    0.01,
                    0.02,
                    t.sin(),
                    t.cos(),
                    -t.sin(),
                ];
                c.output(&zero_inputs(t, &x), &mut u).unwrap();
                c.advance(1e-4).unwrap();
                out.push(u[0].to_bits());
            }
            out
        };
        assert_eq!(run(Vec::new()), run(vec![1.0]));
        assert_ne!(run(Vec::new()), run(vec![0.9]));
        // Validation names the parameter.
        for bad in [vec![0.0], vec![f64::NAN], vec![1.0, 1.0]] {
            let e = RnnDscParams {
                gain_s2: bad.clone(),
                ..RnnDscParams::default()
            }
            .validate()
            .unwrap_err();
            assert!(e.variable.starts_with("paper.gain_s2"), "{bad:?}: {e:?}");
        }
    }

    #[test]
    fn measured_filter_init_zeroes_the_upper_surfaces() {
        let p = RnnDscParams {
            filter_init: FilterInit::Measured,
            ..RnnDscParams::default()
        };
        let mut c = RnnDsc::new(p).unwrap();
        let v = [0.1, 0.2, 0.01, 0.03, 0.0, 2.0, 0.0];
        let mut u = [0.0];
        c.output(&zero_inputs(0.0, &v), &mut u).unwrap();
        for m in 1..4 {
            assert!(c.signals().s[m][0].abs() < 1e-15);
        }
    }

    #[test]
    fn output_is_repeatable_and_does_not_change_state() {
        let (mut c, x, before) = after_steps(100);
        let v = [x[0], x[1], x[2], x[3], 0.5, 1.0, 0.0];
        let (mut u1, mut u2) = ([0.0], [0.0]);
        c.output(
            &zero_inputs(0.01, &[9.0, 9.0, 9.0, 9.0, 9.0, 9.0, 9.0]),
            &mut u2,
        )
        .unwrap();
        c.output(&zero_inputs(0.01, &v), &mut u1).unwrap();
        c.output(&zero_inputs(0.01, &v), &mut u2).unwrap();
        assert_eq!(u1, u2);
        let mut after = Vec::new();
        c.write_state(&mut after);
        // only the held inputs differ
        assert_eq!(before[..4], after[..4]);
        assert_eq!(before[5 + 7..], after[5 + 7..]);
    }

    /// The default law after `steps` steps of the loop from rest, the plant's
    /// state and the law's written state.
    fn after_steps(steps: usize) -> (RnnDsc, [f64; 4], Vec<f64>) {
        let mut c = RnnDsc::new(RnnDscParams::default()).unwrap();
        let mut x = [0.0; 4];
        run(&mut c, &mut x, 0.0, steps);
        let mut state = Vec::new();
        c.write_state(&mut state);
        (c, x, state)
    }

    #[test]
    fn save_restore_replays_bit_for_bit() {
        let (mut c, mut x, saved) = after_steps(3000);
        let x_saved = x;
        let us_a = run(&mut c, &mut x, 0.3, 2000);
        let x_a = x;
        // restore into a fresh controller with another seed: everything must come from the state
        let mut d = RnnDsc::new(RnnDscParams {
            seed: 99,
            ..RnnDscParams::default()
        })
        .unwrap();
        d.read_state(&saved).unwrap();
        let mut x = x_saved;
        let us_b = run(&mut d, &mut x, 0.3, 2000);
        assert_eq!(us_a.len(), us_b.len());
        for (a, b) in us_a.iter().zip(&us_b) {
            assert_eq!(a.to_bits(), b.to_bits());
        }
        assert_eq!(x_a, x);
        // and restoring into the original also replays
        c.read_state(&saved).unwrap();
        let mut x = x_saved;
        let us_c = run(&mut c, &mut x, 0.3, 2000);
        assert_eq!(us_a, us_c);
    }

    #[test]
    fn restore_between_output_and_advance_replays() {
        let mut c = RnnDsc::new(RnnDscParams::default()).unwrap();
        let mut x = [0.0; 4];
        run(&mut c, &mut x, 0.0, 500);
        let v = [x[0], x[1], x[2], x[3], 0.1, 1.9, -0.4];
        let mut u = [0.0];
        c.output(&zero_inputs(0.05, &v), &mut u).unwrap();
        let mut saved = Vec::new();
        c.write_state(&mut saved);
        c.advance(1e-4).unwrap();
        let mut s1 = Vec::new();
        c.write_state(&mut s1);
        c.read_state(&saved).unwrap();
        c.advance(1e-4).unwrap(); // no output in between: uses the held inputs
        let mut s2 = Vec::new();
        c.write_state(&mut s2);
        assert_eq!(s1, s2);
    }

    #[test]
    fn read_state_rejects_wrong_shape() {
        let mut c = RnnDsc::new(RnnDscParams::default()).unwrap();
        let mut s = Vec::new();
        c.write_state(&mut s);
        assert!(c.read_state(&s[1..]).is_err());
        let mut d = RnnDsc::new(RnnDscParams {
            hidden: 4,
            ..RnnDscParams::default()
        })
        .unwrap();
        assert!(d.read_state(&s).is_err());
    }

    #[test]
    fn init_is_reproducible_from_seed() {
        let a = RnnDsc::new(RnnDscParams::default()).unwrap();
        let b = RnnDsc::new(RnnDscParams::default()).unwrap();
        let c = RnnDsc::new(RnnDscParams {
            seed: 1,
            ..RnnDscParams::default()
        })
        .unwrap();
        assert_eq!(a.net1().theta(), b.net1().theta());
        assert_eq!(a.net2().theta(), b.net2().theta());
        assert_ne!(a.net1().theta(), c.net1().theta());
        assert_ne!(a.net2().theta(), c.net2().theta());
        assert_ne!(a.net1().theta()[..10], a.net2().theta()[..10]);
        // reset redraws the same weights
        let mut d = a.clone();
        let mut x = [0.0; 4];
        run(&mut d, &mut x, 0.0, 100);
        assert_ne!(d.net1().theta(), a.net1().theta());
        d.reset();
        assert_eq!(d.net1().theta(), a.net1().theta());
        assert!(d.net1().hidden_state().iter().all(|&h| h == 0.0));
    }

    #[test]
    fn alpha_projection_is_enforced() {
        let p = RnnDscParams {
            init: InitScales::uniform(3.0),
            alpha_max: 0.5,
            ..RnnDscParams::default()
        };
        let c = RnnDsc::new(p).unwrap();
        let r = c.net1().alpha_range();
        assert!(c.net1().theta()[r].iter().all(|a| a.abs() <= 0.5));
        assert!(c.net1().theta()[c.net1().omega_range()]
            .iter()
            .any(|a| a.abs() > 0.5));
    }

    #[test]
    fn adaptation_follows_the_gradient_law() {
        // One step: theta1 change = h Gamma1 gain (dH1/dtheta1)^T s2.
        let mut c = RnnDsc::new(RnnDscParams::default()).unwrap();
        let v = [0.1, 0.2, 0.01, 0.03, 0.0, 2.0, 0.0];
        let mut u = [0.0];
        c.output(&zero_inputs(0.0, &v), &mut u).unwrap();
        let th0 = c.net1().theta().to_vec();
        let mut g = vec![0.0; th0.len()];
        c.net1().jacobian_transpose_mul(&c.signals().s[1], &mut g);
        let p = c.params().clone();
        let o2 = c.net1().hidden_output().to_vec();
        c.advance(1e-4).unwrap();
        let th1 = c.net1().theta();
        for i in c.net1().omega_range() {
            let want = th0[i] + 1e-4 * p.gamma1 * p.gain_omega * g[i];
            assert!((th1[i] - want).abs() < 1e-15);
        }
        for i in c.net1().vartheta_range() {
            let want = th0[i] + 1e-4 * p.gamma1 * p.gain_vartheta * g[i];
            assert!((th1[i] - want).abs() < 1e-15);
        }
        assert!(g.iter().any(|x| x.abs() > 1e-3));
        assert_eq!(c.net1().hidden_state(), &o2[..]);
    }

    #[test]
    fn params_validation_names_the_variable() {
        let bad = |f: fn(&mut RnnDscParams)| {
            let mut p = RnnDscParams::default();
            f(&mut p);
            RnnDsc::new(p).unwrap_err().variable
        };
        assert_eq!(bad(|p| p.gamma = 0.0), "paper.gamma");
        assert_eq!(bad(|p| p.tau2 = -1.0), "paper.tau2");
        assert_eq!(bad(|p| p.tau3 = f64::NAN), "paper.tau3");
        assert_eq!(bad(|p| p.tau4 = 0.0), "paper.tau4");
        assert_eq!(bad(|p| p.hidden = 0), "paper.hidden");
        assert_eq!(bad(|p| p.gamma1 = -1.0), "paper.Gamma1");
        assert_eq!(bad(|p| p.gamma2 = f64::INFINITY), "paper.Gamma2");
        assert_eq!(bad(|p| p.alpha_max = 0.0), "paper.alpha_max");
        assert_eq!(bad(|p| p.gain_vartheta = -0.1), "paper.gain_vartheta");
        assert_eq!(bad(|p| p.init.omega = -1.0), "paper.init_omega");
        assert_eq!(bad(|p| p.n = 0), "n");
        let p = RnnDscParams {
            n: 2,
            k_nom: vec![100.0, -3.0],
            ..RnnDscParams::default()
        };
        let e = RnnDsc::new(p).unwrap_err();
        assert_eq!((e.variable, e.joint), ("paper.K_nom", Some(1)));
        assert_eq!(bad(|p| p.n = 2), "paper.K_nom");
        assert!(RnnDsc::new(RnnDscParams::paper(0.25, 0)).is_ok());
        assert!(RnnDsc::new(RnnDscParams::for_joints(3, 50.0)).is_ok());
        assert_eq!(RnnDscParams::for_joints(1, 100.0), RnnDscParams::default());
        assert_eq!(RnnDscParams::for_joints(2, 100.0).tau3, 2.5e-4);
    }

    #[test]
    fn non_finite_is_detected_and_state_untouched() {
        // Non-finite input.
        let mut c = RnnDsc::new(RnnDscParams::default()).unwrap();
        let mut v = [0.0, 0.0, 0.0, f64::NAN, 0.0, 2.0, 0.0];
        let mut u = [0.0];
        assert_eq!(
            c.output(&zero_inputs(0.0, &v), &mut u)
                .unwrap_err()
                .quantity,
            "input dqf"
        );
        // Finite inputs and output, but the weight update overflows: advance must fail
        // and leave the state as it was (no NaN/inf stored).
        let mut c = RnnDsc::new(RnnDscParams {
            gamma1: 1e300,
            ..RnnDscParams::default()
        })
        .unwrap();
        v = [1e15, 0.0, 0.0, 0.0, 0.0, 2.0, 0.0];
        let mut before = Vec::new();
        c.write_state(&mut before);
        c.output(&zero_inputs(0.0, &v), &mut u).unwrap();
        assert!(u[0].is_finite());
        let e = c.advance(1e-4).unwrap_err();
        assert_eq!(e.quantity, "theta1");
        let mut after = Vec::new();
        c.write_state(&mut after);
        assert_eq!(before[5 + 7..], after[5 + 7..]);
        assert!(after.iter().all(|x| x.is_finite()));
        // Overflowing output is reported by output itself.
        v = [1e307, 1e307, 0.0, 0.0, -1e307, 0.0, 0.0];
        assert!(c.output(&zero_inputs(0.0, &v), &mut u).is_err());
        // bad step
        assert_eq!(c.advance(f64::NAN).unwrap_err().quantity, "h");
        assert_eq!(c.advance(-1.0).unwrap_err().quantity, "h");
    }
}
