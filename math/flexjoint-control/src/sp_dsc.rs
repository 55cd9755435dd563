//! Singular-perturbation RNN-DSC: the paper's dynamic surface control with its
//! H-infinity term and recurrent network on the slow (rigid) model of each
//! joint, the composite baseline's fast term for the elastic mode, the nominal
//! model as feedforward and the network learning only the residual.
//!
//! Per joint, the slow model (the flexible joint with the elastic mode at its
//! quasi-steady state) is `M q'' = u_s - H(q, q', t)`, `M = I + J` nominal,
//! `H = H_nom + Delta` with the known part `H_nom = Mgl sin q + D q'`
//! (`D = Fv + B`) and `Delta` unknown (payload, friction, inertia, load). With
//! the command `q_c` (the reference or the planned start) and
//! `c = 1/2 + 1/(2 gamma^2)`:
//!
//! ```text
//! z1 = q - q_c,                 a1 = q_c' - k1 z1
//! tau w' + w = -k1 z1           (first-order DSC filter on a1's feedback part)
//! x2c = q_c' + w,  x2c' = q_c'' + w'
//! z2 = q' - x2c
//! u_s = M (x2c' - k2 z2 - z1) - c z2 + H_nom(q, q') + Dhat(chi) + u_I
//! u   = sat_{u_max}(u_s + K_v (q' - q_f'))
//! Dhat = omega^T O2(chi),   chi = [q / s_q, q' / s_v, q_c'' / s_a]
//! omega' = -Gamma (O2 dz(z2) + sigma omega),  |omega| <= omega_max (projection)
//! u_I'  = -M k_i z1 + (u - u_unsat) / T_t        (back-calculation anti-windup)
//! ```
//!
//! The command's rates `q_c'`, `q_c''` are known (the reference's, or the
//! planned start's), so only the feedback part of `a1` is filtered: a filter
//! on the whole of `a1` lags the command by `tau` (plus half a step when
//! sampled) and leaves a tracking error in phase with `q_c''` that grows
//! with the step (on FlexJointPlant2, h = 1e-3 s, exact measurements, the
//! steady MSE of joint 1 was 9.7e-5 against 1.9e-5 this way, with the
//! velocity low-pass below).
//!
//! Likewise, along the reference, the velocity low-pass (`velocity_filter`,
//! against the sensors' noise) acts on the measured rates' deviation from
//! the reference's flat point's `q_p'`, `qf_p'`, which enter unfiltered: a
//! low-pass on the rates themselves lags the motion and leaves a torque
//! error in phase with `q_c''` on an exact trajectory. With both, the law's
//! torque on the nominal plant following the reference is the flat point's
//! input (the paper's single link, exact measurements, h = 1e-3 s, no
//! network: steady MSE 1.0e-8 against 8.7e-7 with the rates filtered and the
//! whole of `a1` in the DSC filter). During the planned start, whose rates
//! are the nominal model's open-loop optimum and not what a different plant
//! does, the low-pass acts on the measured rates themselves (the start of
//! the half-stiffness plant under the 50 N.m limit: 3.3x the floor this way,
//! 4.4x with the deviation from the plan's rates).
//!
//! `dz` is a dead zone of half-width `dead_zone` (the adaptation stops while
//! `|z2|` is within the noise). With `y = x2c - a1` and
//! `V = z1^2/2 + M z2^2/2 + (omega - omega*)^T (omega - omega*) / (2 Gamma)`,
//! `V' = -k1 z1^2 + z1 y - (M k2 + c) z2^2 + z2 eps - sigma (...)`, `eps` the
//! residual the network does not represent: the H-infinity bound of the paper's
//! eq. (42) on the slow subsystem. The fast term damps the elastic mode as in
//! the composite: the gain from the measured motor velocity to the torque is
//! `K_v` (default 40 N m s/rad), not the command-filtered law's `c K_nom` (~1300).
//!
//! Step size: the filter and the integrator are advanced exactly over the
//! communication step (`exp(-h/tau)`), the adaptation by forward Euler; the
//! filter time constant used is `max(tau, tau_per_step h)` and the adaptation
//! gain `Gamma / (1 + Gamma n2 h / M)` (so the per-step correction
//! `Gamma |O2|^2 h / M <= 1` for any step, `|O2|^2 <= n2`), and the fast gain in
//! use `min(K_v, motor_loop_gain_max J / h)` (at the default limit 1 the sampled
//! motor-velocity loop has no oscillating pole); all are derived from the first step ([`SpRnnDsc::set_step`]) and
//! derived again when the step changes.

use crate::hinf::HInfinityTerm;
use crate::law::{back_calculated, check_torque_limit, control_law_by_inherent_methods, PlanPoint};
use crate::rng::SplitMix64;
use crate::rnn::{InitScales, RecurrentNet};
use crate::state::{write_tag, StateSlice};
use crate::{
    check_finite, check_inputs, check_step, non_negative, per_joint, positive, ControllerInputs,
    NominalJoint, NonFinite, ParamError, SlowModel,
};

/// The singular-perturbation RNN-DSC's own parameters (the FMU's `sp.*`);
/// vectors have one entry per joint. FMU variable names in brackets. What the
/// law knows of the robot is [`SpPlant`].
#[derive(Debug, Clone, PartialEq)]
pub struct SpRnnDscParams {
    /// H-infinity attenuation level gamma (`c = 1/2 + 1/(2 gamma^2)`) [`sp.gamma`].
    pub gamma: f64,
    /// Gain of the first surface (1/s) [`sp.k1`].
    pub k1: Vec<f64>,
    /// Gain of the second surface (1/s) [`sp.k2`].
    pub k2: Vec<f64>,
    /// Fast (elastic) damping gain K_v (N m s/rad) [`sp.K_v`].
    pub k_v: Vec<f64>,
    /// Integral gain (1/s^3, scaled by the slow inertia); 0 = none [`sp.K_i`].
    pub k_i: Vec<f64>,
    /// Back-calculation time constant of the integrator (s) [`sp.T_t`].
    pub t_t: Vec<f64>,
    /// Step rule: the largest sampled motor-loop gain `h K_v / J`; past it the
    /// K_v in use is `motor_loop_gain_max J / h` (the sampled motor-velocity loop
    /// `J qf'' = -K_v qf' + ...` has its pole at `1 - h K_v / J`: at 1 deadbeat,
    /// past it oscillating, past 2 unstable) [`sp.motor_loop_gain_max`].
    pub motor_loop_gain_max: f64,
    /// Bandwidth of the law's first-order low-pass on the measured velocities
    /// (along the reference, on their deviation from the flat point's)
    /// (rad/s); `+inf` = none [`sp.velocity_filter`].
    pub velocity_filter: f64,
    /// Time constant of the DSC filter (s), the smallest used [`sp.tau`].
    pub tau: f64,
    /// The filter's time constant in steps: `tau_used = max(tau, tau_per_step h)`
    /// [`sp.tau_per_step`].
    pub tau_per_step: f64,
    /// Hidden neurons per joint's network (0 = no network) [`sp.hidden`].
    pub hidden: usize,
    /// Adaptation gain Gamma of the output weights (N m/rad: N m/s of the
    /// weights per rad/s of z2) [`sp.Gamma`].
    pub gamma_adapt: f64,
    /// sigma-modification (1/s) [`sp.sigma`].
    pub sigma: f64,
    /// Dead zone on z2 for the adaptation (rad/s) [`sp.dead_zone`].
    pub dead_zone: f64,
    /// Projection radius of each joint's output weights (N m) [`sp.omega_max`].
    pub omega_max: f64,
    /// Input scale of chi_1 = q / chi_q (rad) [`sp.chi_q`].
    pub chi_q: f64,
    /// Input scale of chi_2 = q' / chi_dq (rad/s) [`sp.chi_dq`].
    pub chi_dq: f64,
    /// Input scale of chi_3 = q_c'' / chi_ddq (rad/s^2) [`sp.chi_ddq`].
    pub chi_ddq: f64,
    /// Initial weights: output, input-to-hidden, self-feedback half-widths
    /// [`sp.init_vartheta`], [`sp.init_alpha`] (the output weights start at 0).
    pub init: InitScales,
}

impl SpRnnDscParams {
    /// The defaults for `n` joints (the single link's tuning; for `n >= 2`
    /// the network does not adapt, `gamma_adapt = 0`; for `n >= 3`
    /// `gamma = 0.25`: the H-infinity term `c z2` is not scaled by the joint's
    /// inertia, and on the light third joint of the three-link example
    /// (`M = 0.107`) `c / M` at gamma 0.2 (122 rad/s against 80 at 0.25)
    /// loses the loop within 1 s at 1e-3 s).
    pub fn for_joints(n: usize) -> Self {
        Self {
            motor_loop_gain_max: 1.0,
            gamma: if n >= 3 { 0.25 } else { 0.2 },
            k1: vec![10.0; n],
            k2: vec![8.0; n],
            k_v: vec![40.0; n],
            k_i: vec![300.0; n],
            t_t: vec![0.1; n],
            velocity_filter: 100.0,
            tau: 2e-3,
            tau_per_step: 2.0,
            hidden: 10,
            // On the two-link preset the adapting network (Gamma 1..20) raised the
            // MSE 1.1-50x over the integrator alone (coupling torques it chases
            // with lag): off by default for n >= 2.
            gamma_adapt: if n >= 2 { 0.0 } else { 20.0 },
            sigma: 0.01,
            dead_zone: 0.0,
            omega_max: 50.0,
            chi_q: 0.3,
            chi_dq: 0.6,
            chi_ddq: 1.2,
            init: InitScales {
                omega: 0.0,
                vartheta: 2.0,
                alpha: 0.5,
            },
        }
    }

    /// Checks sizes (`n` joints), signs and ranges; the error names the FMU variable.
    pub fn validate(&self, n: usize) -> Result<(), ParamError> {
        positive("sp.gamma", self.gamma)?;
        per_joint("sp.k1", &self.k1, n, positive)?;
        per_joint("sp.k2", &self.k2, n, positive)?;
        per_joint("sp.K_v", &self.k_v, n, non_negative)?;
        per_joint("sp.K_i", &self.k_i, n, non_negative)?;
        per_joint("sp.T_t", &self.t_t, n, positive)?;
        crate::positive_or_infinite("sp.motor_loop_gain_max", self.motor_loop_gain_max)?;
        crate::positive_or_infinite("sp.velocity_filter", self.velocity_filter)?;
        positive("sp.tau", self.tau)?;
        non_negative("sp.tau_per_step", self.tau_per_step)?;
        non_negative("sp.Gamma", self.gamma_adapt)?;
        non_negative("sp.sigma", self.sigma)?;
        non_negative("sp.dead_zone", self.dead_zone)?;
        positive("sp.omega_max", self.omega_max)?;
        positive("sp.chi_q", self.chi_q)?;
        positive("sp.chi_dq", self.chi_dq)?;
        positive("sp.chi_ddq", self.chi_ddq)?;
        non_negative("sp.init_omega", self.init.omega)?;
        non_negative("sp.init_vartheta", self.init.vartheta)?;
        non_negative("sp.init_alpha", self.init.alpha)?;
        if self.hidden > 1000 {
            return Err(ParamError::new(
                "sp.hidden",
                format!("must be in 0..=1000, got {}", self.hidden),
            ));
        }
        Ok(())
    }
}

/// What the singular-perturbation RNN-DSC knows of the robot: the slow model
/// per joint (`M`, the feedforward `H_nom`, the integrator's scale), the motor
/// inertias the fast term acts on, and the torque limit.
#[derive(Debug, Clone, PartialEq)]
pub struct SpPlant {
    pub slow: SlowModel,
    /// Nominal motor inertia J per joint (kg m^2) [`nom_J`].
    pub motor_inertia: Vec<f64>,
    /// Torque limit (N m), `+inf` = none [`u_max`].
    pub u_max: Vec<f64>,
}

impl SpPlant {
    /// Nominal flexible joints: the slow model `I + J`, `Mgl`, `Fv + B` and the
    /// motor inertias `J`, with the limit `u_max` per joint.
    pub fn of_joints(joints: &[NominalJoint], u_max: &[f64]) -> Self {
        Self {
            slow: SlowModel::of_joints(joints),
            motor_inertia: joints.iter().map(|j| j.j).collect(),
            u_max: u_max.to_vec(),
        }
    }

    /// The paper's single link with the limit `u_max`.
    pub fn single_link(u_max: f64) -> Self {
        Self::of_joints(&[NominalJoint::paper()], &[u_max])
    }

    /// Number of joints.
    pub fn n(&self) -> usize {
        self.motor_inertia.len()
    }

    /// Checks `n` joints each; the error names the FMU variable.
    pub fn validate(&self, n: usize) -> Result<(), ParamError> {
        if n == 0 {
            return Err(ParamError::new("n", "must be >= 1"));
        }
        self.slow.validate(n)?;
        per_joint("nom_J", &self.motor_inertia, n, positive)?;
        check_torque_limit(&self.u_max, n)
    }
}

const SP_STATE_TAG: f64 = 2_024_005.0;

/// Values of the last `output` the step integrates from, per joint.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
struct Held {
    z1: f64,
    z2: f64,
    /// The DSC filter's input, the feedback part `-k1 z1` of `a1`.
    fb: f64,
    u: f64,
    unsat: f64,
}

/// The singular-perturbation RNN-DSC (module documentation).
#[derive(Debug, Clone)]
pub struct SpRnnDsc {
    p: SpRnnDscParams,
    plant: SpPlant,
    n: usize,
    seed: u64,
    c: f64,
    /// One network per joint (3 inputs, 1 output).
    nets: Vec<RecurrentNet>,
    /// Adaptation scratch: the next theta of each network.
    next: Vec<Vec<f64>>,
    /// Per-parameter rates (negative on omega, 0 on the frozen hidden layers).
    rates: Vec<Vec<f64>>,
    /// Low-passed velocities q' (n), qf' (n) of the last committed step.
    vel: Vec<f64>,
    /// The filtered velocities of the last output (committed by `advance`).
    vel_out: Vec<f64>,
    /// Pole of the velocity low-pass over one step, `exp(-velocity_filter h)`.
    vel_pole: f64,
    /// K_v in use per joint (the step rule's, [`SpRnnDscParams::motor_loop_gain_max`]).
    k_v: Vec<f64>,
    /// DSC filter state: the filtered feedback part `w` of `x2c = q_c' + w`.
    x2c: Vec<f64>,
    /// Integral term u_I.
    u_i: Vec<f64>,
    /// Scratch of `advance`: the next u_I.
    u_i_next: Vec<f64>,
    /// Plan feedforward of the next outputs ([`SpRnnDsc::set_plan_point`]).
    ff: Vec<f64>,
    /// The reference's flat point's link and motor rates `[q_p', qf_p']`
    /// per joint (0 without one): the velocity low-pass filters the measured
    /// rates' deviation from them.
    nominal_rates: Vec<[f64; 2]>,
    held: Vec<Held>,
    /// Whether the filter has been started at its input (first output).
    started: bool,
    /// The communication step the law was derived for (NaN before the first).
    h: f64,
    /// Derived from h: filter time constant and adaptation gain.
    tau: f64,
    rate: f64,
    t_in: f64,
}

impl SpRnnDsc {
    /// The widest communication steps the law works at (s): validated from
    /// 1e-4 to 1e-2 s on the paper's robot; below, the continuous design only
    /// gets closer (checked at 1e-5 s). [`SpRnnDsc::step_domain`] narrows the
    /// upper end by the gains.
    pub const STEP_DOMAIN: (f64, f64) = (1e-5, 1e-2);

    /// The largest `h max(k1, k2)` the law works at: FlexJointArm7's wrist
    /// joint (k1 = 119 1/s) tracks at 5e-3 s (0.60) and is lost at 1e-2 s (1.19).
    pub const MAX_STEP_GAIN: f64 = 0.6;

    /// The communication steps the law works at with its gains:
    /// [`Self::STEP_DOMAIN`], the upper end at most
    /// [`Self::MAX_STEP_GAIN`] / max(k1, k2).
    pub fn step_domain(&self) -> (f64, f64) {
        let k = self
            .p
            .k1
            .iter()
            .chain(&self.p.k2)
            .copied()
            .fold(0.0, f64::max);
        let (lo, hi) = Self::STEP_DOMAIN;
        (lo, hi.min(Self::MAX_STEP_GAIN / k))
    }

    /// Validates `params` and `plant` and builds the law (weights drawn from `seed`).
    pub fn new(params: SpRnnDscParams, plant: SpPlant, seed: u64) -> Result<Self, ParamError> {
        let n = plant.n();
        plant.validate(n)?;
        params.validate(n)?;
        let nets: Vec<RecurrentNet> = (0..n)
            .map(|_| RecurrentNet::new(3, params.hidden, 1))
            .collect();
        let np = nets[0].n_params();
        let mut law = Self {
            c: HInfinityTerm::new(params.gamma).gain(),
            nets,
            next: vec![vec![0.0; np]; n],
            rates: vec![vec![0.0; np]; n],
            vel: vec![0.0; 2 * n],
            vel_out: vec![0.0; 2 * n],
            vel_pole: 0.0,
            k_v: params.k_v.clone(),
            x2c: vec![0.0; n],
            u_i: vec![0.0; n],
            u_i_next: vec![0.0; n],
            ff: vec![0.0; n],
            nominal_rates: vec![[0.0; 2]; n],
            held: vec![Held::default(); n],
            started: false,
            h: f64::NAN,
            tau: params.tau,
            rate: params.gamma_adapt,
            t_in: 0.0,
            p: params,
            plant,
            n,
            seed,
        };
        law.reset();
        Ok(law)
    }

    /// Parameters.
    pub fn params(&self) -> &SpRnnDscParams {
        &self.p
    }

    /// What the law knows of the robot.
    pub fn plant(&self) -> &SpPlant {
        &self.plant
    }

    /// Number of joints.
    pub fn n(&self) -> usize {
        self.n
    }

    /// The H-infinity gain c.
    pub fn c(&self) -> f64 {
        self.c
    }

    /// The network of joint `i`.
    pub fn net(&self, i: usize) -> &RecurrentNet {
        &self.nets[i]
    }

    /// Integral terms u_I.
    pub fn integral(&self) -> &[f64] {
        &self.u_i
    }

    /// The filter time constant and the adaptation gain in use (derived from the step).
    pub fn derived(&self) -> (f64, f64) {
        (self.tau, self.rate)
    }

    /// The fast gains K_v in use per joint (derived from the step).
    pub fn fast_gains(&self) -> &[f64] {
        &self.k_v
    }

    /// Sets the communication step: derives the filter time constant
    /// `max(tau, tau_per_step h)`, the velocity low-pass pole, the fast gain
    /// `min(K_v, motor_loop_gain_max J / h)` and the adaptation gain
    /// `Gamma / (1 + Gamma n2 h / M_min)` at the first call, and again when
    /// the step changes (the filter, low-pass, integrator and weights carry over:
    /// they are states of the continuous design, advanced exactly over each step).
    pub fn set_step(&mut self, h: f64) -> Result<(), String> {
        if !(h.is_finite() && h > 0.0) {
            return Err(format!(
                "communication step must be finite and > 0, got {h}"
            ));
        }
        if self.h.is_nan() || (h - self.h).abs() > 1e-9 * self.h {
            self.derive(h);
        }
        Ok(())
    }

    /// The step-dependent quantities for step `h`.
    fn derive(&mut self, h: f64) {
        self.h = h;
        self.tau = self.p.tau.max(self.p.tau_per_step * h);
        self.vel_pole = (-self.p.velocity_filter * h).exp();
        let gain_max = self.p.motor_loop_gain_max;
        for ((k_v, &k), &j) in self
            .k_v
            .iter_mut()
            .zip(&self.p.k_v)
            .zip(&self.plant.motor_inertia)
        {
            *k_v = k.min(gain_max * j / h);
        }
        let m_min = self
            .plant
            .slow
            .inertia
            .iter()
            .copied()
            .fold(f64::INFINITY, f64::min);
        let n2 = self.p.hidden.max(1) as f64;
        self.rate = self.p.gamma_adapt / (1.0 + self.p.gamma_adapt * n2 * h / m_min);
        self.set_rates();
    }

    /// The step-dependent quantities before a step is known: the parameters' own
    /// values, no velocity low-pass.
    fn underive(&mut self) {
        self.tau = self.p.tau;
        self.vel_pole = 0.0;
        self.k_v.copy_from_slice(&self.p.k_v);
        self.rate = self.p.gamma_adapt;
        self.set_rates();
    }

    fn set_rates(&mut self) {
        for (net, r) in self.nets.iter().zip(self.rates.iter_mut()) {
            r.fill(0.0);
            r[net.omega_range()].fill(-self.rate);
        }
    }

    /// Back to the state after construction (weights redrawn from the seed, step forgotten).
    pub fn reset(&mut self) {
        let mut rng = SplitMix64::new(self.seed);
        for net in &mut self.nets {
            net.init_random(&mut rng, self.p.init);
        }
        self.x2c.fill(0.0);
        self.vel.fill(0.0);
        self.vel_out.fill(0.0);
        self.u_i.fill(0.0);
        self.ff.fill(0.0);
        self.nominal_rates.fill([0.0; 2]);
        self.held.fill(Held::default());
        self.started = false;
        self.h = f64::NAN;
        self.underive();
        self.t_in = 0.0;
    }

    /// The planned start's point for joint `i` at the next output: the nominal
    /// model's input `u_p` and state `x_p = [q, q', qf, qf']` with `q_p''`
    /// (`None` after the plan). The law adds
    /// `u_p - (M q_p'' + H_nom(q_p, q_p') + K_v (q_p' - qf_p'))`, so on the nominal
    /// plant following the plan exactly its torque is the plan's `u_p`.
    pub fn set_plan_point(&mut self, i: usize, point: Option<(f64, [f64; 4], f64)>) {
        self.ff[i] = match point {
            None => 0.0,
            Some((u_p, x, ddq)) => {
                u_p - (self.plant.slow.inverse_dynamics(i, x[0], x[1], ddq)
                    + self.k_v[i] * (x[1] - x[3]))
            }
        };
    }

    /// Computes `u` from the inputs (direct feedthrough); the state is unchanged
    /// (the filter is started at its input on the first call after construction).
    pub fn output(&mut self, inp: &ControllerInputs, u: &mut [f64]) -> Result<(), NonFinite> {
        check_inputs(inp, self.n)?;
        let p = &self.p;
        let n = self.n;
        if !self.started {
            for i in 0..n {
                self.x2c[i] = -p.k1[i] * (inp.q[i] - inp.q_d[i]);
                let [dq_n, dqf_n] = self.nominal_rates[i];
                self.vel[i] = inp.dq[i] - dq_n;
                self.vel[n + i] = inp.dqf[i] - dqf_n;
            }
        }
        let a = self.vel_pole;
        for i in 0..n {
            let [dq_n, dqf_n] = self.nominal_rates[i];
            self.vel_out[i] = a * self.vel[i] + (1.0 - a) * (inp.dq[i] - dq_n);
            self.vel_out[n + i] = a * self.vel[n + i] + (1.0 - a) * (inp.dqf[i] - dqf_n);
        }
        for i in 0..n {
            let [dq_n, dqf_n] = self.nominal_rates[i];
            let (dq, dqf) = (dq_n + self.vel_out[i], dqf_n + self.vel_out[n + i]);
            let m = self.plant.slow.inertia[i];
            let z1 = inp.q[i] - inp.q_d[i];
            // The filter carries the feedback part of a1 only; the command's
            // own rates are known and enter unfiltered.
            let fb = -p.k1[i] * z1;
            let dx2c = inp.ddq_d[i] + (fb - self.x2c[i]) / self.tau;
            let z2 = dq - inp.dq_d[i] - self.x2c[i];
            let chi = [inp.q[i] / p.chi_q, dq / p.chi_dq, inp.ddq_d[i] / p.chi_ddq];
            let mut dhat = [0.0];
            if p.hidden > 0 {
                self.nets[i].forward(&chi, &mut dhat);
            }
            let h_nom = self.plant.slow.torque(i, inp.q[i], dq);
            let u_s = m * (dx2c - p.k2[i] * z2 - z1) - self.c * z2 + h_nom + dhat[0] + self.u_i[i];
            let unsat = u_s + self.k_v[i] * (dq - dqf) + self.ff[i];
            let lim = self.plant.u_max[i];
            u[i] = unsat.clamp(-lim, lim);
            self.held[i] = Held {
                z1,
                z2,
                fb,
                u: u[i],
                unsat,
            };
        }
        self.t_in = inp.t;
        check_finite(&u[..self.n], "u", inp.t)
    }

    /// Integrates the filter, the integrator and the adaptation over `h` from
    /// the held values, with the quantities derived for `h` ([`Self::set_step`];
    /// a step that is not finite and positive is a [`NonFinite`] on `h`).
    pub fn advance(&mut self, h: f64) -> Result<(), NonFinite> {
        check_step(h, self.t_in)?;
        if h == 0.0 {
            return Ok(());
        }
        if self.set_step(h).is_err() {
            return Err(NonFinite {
                quantity: "h",
                index: 0,
                t: self.t_in,
            });
        }
        let p = &self.p;
        let n = self.n;
        let decay = (-h / self.tau).exp();
        // Adaptation first (into scratch), so a non-finite result changes nothing.
        if p.hidden > 0 {
            for i in 0..n {
                let z2 = self.held[i].z2;
                let s = if z2 > p.dead_zone {
                    z2 - p.dead_zone
                } else if z2 < -p.dead_zone {
                    z2 + p.dead_zone
                } else {
                    0.0
                };
                let net = &self.nets[i];
                if !net.adapted_into(&[s], h, &self.rates[i], &mut self.next[i]) {
                    return Err(NonFinite {
                        quantity: "theta",
                        index: i,
                        t: self.t_in,
                    });
                }
                let leak = h * self.rate * p.sigma;
                let th = net.theta();
                for k in net.omega_range() {
                    self.next[i][k] -= leak * th[k];
                }
            }
        }
        for i in 0..n {
            let hd = self.held[i];
            let ki = p.k_i[i];
            self.u_i_next[i] = if ki <= 0.0 {
                0.0
            } else {
                let drive = -self.plant.slow.inertia[i] * ki * hd.z1;
                back_calculated(self.u_i[i], drive, hd.u, hd.unsat, p.t_t[i], h)
            };
        }
        check_finite(&self.u_i_next, "u_I", self.t_in)?;
        // Commit.
        self.u_i.copy_from_slice(&self.u_i_next);
        for i in 0..n {
            let hd = self.held[i];
            self.x2c[i] = hd.fb + (self.x2c[i] - hd.fb) * decay;
            if p.hidden > 0 {
                let net = &mut self.nets[i];
                net.swap_theta(&mut self.next[i]);
                net.commit();
                net.project(1.0, p.omega_max);
            }
        }
        self.vel.copy_from_slice(&self.vel_out);
        self.started = true;
        Ok(())
    }

    /// Serialises the state.
    pub fn write_state(&self, out: &mut Vec<f64>) {
        write_tag(
            out,
            SP_STATE_TAG,
            &[("n", self.n), ("hidden", self.p.hidden)],
        );
        out.push(if self.started { 1.0 } else { 0.0 });
        out.push(self.h);
        out.push(self.t_in);
        out.extend_from_slice(&self.x2c);
        out.extend_from_slice(&self.u_i);
        out.extend_from_slice(&self.vel);
        out.extend_from_slice(&self.vel_out);
        for h in &self.held {
            out.extend_from_slice(&[h.z1, h.z2, h.fb, h.u, h.unsat]);
        }
        for net in &self.nets {
            out.extend_from_slice(net.theta());
            out.extend_from_slice(net.hidden_state());
        }
    }

    fn state_len(&self) -> usize {
        let n = self.n;
        let per_net = self.nets[0].n_params() + self.p.hidden;
        6 + 6 * n + 5 * n + n * per_net
    }

    /// Restores a state written by [`Self::write_state`].
    pub fn read_state(&mut self, s: &[f64]) -> Result<(), String> {
        let n = self.n;
        let mut r = StateSlice::open(
            s,
            SP_STATE_TAG,
            &[("n", n), ("hidden", self.p.hidden)],
            self.state_len(),
            "a singular-perturbation RNN-DSC",
        )?;
        let started = r.next() != 0.0;
        let h = r.next();
        if !h.is_nan() {
            if !(h.is_finite() && h > 0.0) {
                return Err(format!(
                    "communication step in the state must be > 0, got {h}"
                ));
            }
            self.derive(h);
        } else {
            self.underive();
        }
        self.h = h;
        self.started = started;
        self.t_in = r.next();
        self.x2c.copy_from_slice(r.take(n));
        self.u_i.copy_from_slice(r.take(n));
        self.vel.copy_from_slice(r.take(2 * n));
        self.vel_out.copy_from_slice(r.take(2 * n));
        for hd in &mut self.held {
            let v = r.take(5);
            *hd = Held {
                z1: v[0],
                z2: v[1],
                fb: v[2],
                u: v[3],
                unsat: v[4],
            };
        }
        for net in &mut self.nets {
            let np = net.n_params();
            net.theta_mut().copy_from_slice(r.take(np));
            let nh = net.n_hidden();
            net.hidden_state_mut().copy_from_slice(r.take(nh));
        }
        Ok(())
    }
}

control_law_by_inherent_methods!(SpRnnDsc, {
    fn set_step(&mut self, h: f64) -> Result<(), String> {
        SpRnnDsc::set_step(self, h)
    }
    fn step_domain(&self) -> (f64, f64) {
        SpRnnDsc::step_domain(self)
    }
    fn name(&self) -> &'static str {
        "singular-perturbation RNN-DSC (law = 1)"
    }
    fn uses_plan_feedforward(&self) -> bool {
        true
    }
    fn set_planned_start(&mut self, plan: Option<PlanPoint<'_>>) {
        let n = self.n;
        for i in 0..n {
            let point = plan.map(|p| {
                (
                    p.u[i],
                    [p.x[i], p.x[n + i], p.x[2 * n + i], p.x[3 * n + i]],
                    p.ddq[i],
                )
            });
            self.set_plan_point(i, point);
            self.nominal_rates[i] = match plan {
                Some(p) if p.reference => [p.x[n + i], p.x[3 * n + i]],
                _ => [0.0, 0.0],
            };
        }
    }
});

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ControlLaw;

    fn inputs<'a>(v: &'a [[f64; 1]; 7], t: f64) -> ControllerInputs<'a> {
        ControllerInputs::from_stacked(t, v.as_flattened(), 1)
    }

    fn plain(gamma: f64) -> SpRnnDscParams {
        SpRnnDscParams {
            gamma,
            hidden: 0,
            k_i: vec![0.0],
            velocity_filter: f64::INFINITY,
            ..SpRnnDscParams::for_joints(1)
        }
    }

    /// The law on the paper's single link with the limit `u_max`.
    fn single_link(p: SpRnnDscParams, u_max: f64) -> SpRnnDsc {
        SpRnnDsc::new(p, SpPlant::single_link(u_max), 0).unwrap()
    }

    #[test]
    fn first_output_is_the_formula() {
        let p = plain(0.2);
        let mut law = single_link(p.clone(), f64::INFINITY);
        let v = [[0.2], [0.5], [0.25], [0.4], [0.3], [1.0], [-2.0]];
        let mut u = [0.0];
        law.output(&inputs(&v, 0.0), &mut u).unwrap();
        // Filter started at its input -k1 z1: w' = 0, x2c = a1, x2c' = q_d''.
        let c = 0.5 + 0.5 / 0.04;
        let z1 = 0.2 - 0.3;
        let a1 = 1.0 - 10.0 * z1;
        let z2 = 0.5 - a1;
        let want = 1.1 * (-2.0 - 8.0 * z2 - z1) - c * z2
            + 0.98 * 0.2f64.sin()
            + 2.0 * 0.5
            + 40.0 * (0.5 - 0.4);
        assert!((u[0] - want).abs() < 1e-12, "{} vs {want}", u[0]);
        assert!((law.c() - c).abs() < 1e-12);
    }

    /// On the nominal rigid slow model `M q'' = u - Mgl sin q - D q'` (integrated here
    /// by RK4, independently of the law) the Lyapunov function `V = z1^2/2 + M z2^2/2`
    /// changes at the rate of the module documentation,
    /// `V' = -k1 z1^2 + z1 y - (M k2 + c) z2^2` with `y = x2c - a1`: the integral of
    /// that rate along the run matches the change of V, and V decays.
    #[test]
    fn lyapunov_rate_matches_the_derivation_on_the_nominal_slow_model() {
        for gamma in [0.25, 0.2] {
            let mut p = plain(gamma);
            p.k_v = vec![0.0];
            let mut law = single_link(p.clone(), f64::INFINITY);
            let c = law.c();
            let (m, mgl, d, k1, k2) = (1.1, 0.98, 2.0, p.k1[0], p.k2[0]);
            let f = |x: [f64; 2], u: f64| [x[1], (u - mgl * x[0].sin() - d * x[1]) / m];
            let mut x = [0.4, -0.3];
            let h = 1e-5;
            let reference = |t: f64| {
                [
                    (2.0 * t).sin(),
                    2.0 * (2.0 * t).cos(),
                    -4.0 * (2.0 * t).sin(),
                ]
            };
            let (mut v0, mut v_end, mut integral, mut rate_prev) = (f64::NAN, 0.0, 0.0, 0.0);
            let mut c_part = 0.0;
            for k in 0..=100_000 {
                let t = k as f64 * h;
                let r = reference(t);
                let vals = [[x[0]], [x[1]], [x[0]], [x[1]], [r[0]], [r[1]], [r[2]]];
                let mut u = [0.0];
                law.output(&inputs(&vals, t), &mut u).unwrap();
                let z1 = x[0] - r[0];
                let a1 = r[1] - k1 * z1;
                let x2c = r[1] + law.x2c[0];
                let y = x2c - a1;
                let z2 = x[1] - x2c;
                let v = 0.5 * z1 * z1 + 0.5 * m * z2 * z2;
                let rate = -k1 * z1 * z1 + z1 * y - (m * k2 + c) * z2 * z2;
                if k == 0 {
                    v0 = v;
                } else {
                    integral += 0.5 * h * (rate + rate_prev);
                    c_part += h * c * z2 * z2;
                }
                rate_prev = rate;
                v_end = v;
                law.advance(h).unwrap();
                let k1 = f(x, u[0]);
                let k2 = f([x[0] + 0.5 * h * k1[0], x[1] + 0.5 * h * k1[1]], u[0]);
                let k3 = f([x[0] + 0.5 * h * k2[0], x[1] + 0.5 * h * k2[1]], u[0]);
                let k4 = f([x[0] + h * k3[0], x[1] + h * k3[1]], u[0]);
                for i in 0..2 {
                    x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
                }
            }
            let change = v_end - v0;
            // The law holds u over each step (zero-order hold): O(h) from the
            // continuous derivation (0.14 % at h = 1e-5 s), well below the part
            // of the H-infinity term c z2^2 (checked).
            assert!(
                (change - integral).abs() < 3e-3 * change.abs(),
                "gamma {gamma}: V changed by {change}, the derived rate integrates to {integral}"
            );
            assert!(c_part > 0.03 * change.abs(), "c part {c_part} of {change}");
            assert!(
                v_end < 1e-4 * v0,
                "gamma {gamma}: V(1 s) = {v_end}, V(0) = {v0}"
            );
        }
    }

    #[test]
    fn the_fast_gain_is_held_to_the_sampled_motor_loop_limit() {
        // K_v 40 on J = 1: h K_v / J = 0.04 at 1e-3 s, 2 at 0.05 s.
        let p = SpRnnDscParams::for_joints(1);
        let plant = SpPlant::single_link(f64::INFINITY);
        assert_eq!(
            (p.k_v[0], plant.motor_inertia[0], p.motor_loop_gain_max),
            (40.0, 1.0, 1.0)
        );
        let mut law = single_link(p.clone(), f64::INFINITY);
        assert_eq!(law.fast_gains(), &[40.0], "no step yet: the parameter");
        law.set_step(1e-3).unwrap();
        assert_eq!(
            law.fast_gains()[0].to_bits(),
            40.0f64.to_bits(),
            "below the limit: unchanged"
        );
        law.set_step(0.05).unwrap();
        assert_eq!(law.fast_gains(), &[1.0 * 1.0 / 0.05]);
        // The torque's fast term uses it: u moves by (K_v - 20) (dq - dqf) against
        // a law without the rule.
        let mut v = [[0.0]; 7];
        v[1] = [0.3]; // dq
        v[3] = [-0.2]; // dqf
        let mut unlimited = single_link(
            SpRnnDscParams {
                motor_loop_gain_max: f64::INFINITY,
                ..p.clone()
            },
            f64::INFINITY,
        );
        unlimited.set_step(0.05).unwrap();
        assert_eq!(unlimited.fast_gains(), &[40.0]);
        let (mut u, mut w) = ([0.0], [0.0]);
        law.output(&inputs(&v, 0.0), &mut u).unwrap();
        unlimited.output(&inputs(&v, 0.0), &mut w).unwrap();
        assert!(
            (w[0] - u[0] - 20.0 * 0.5).abs() < 1e-12,
            "{} {}",
            w[0],
            u[0]
        );
        // A restored state carries the step, so the gain is derived again; reset forgets it.
        law.advance(0.05).unwrap();
        let mut state = Vec::new();
        law.write_state(&mut state);
        let mut restored = single_link(p.clone(), f64::INFINITY);
        restored.read_state(&state).unwrap();
        assert_eq!(restored.fast_gains(), &[20.0]);
        law.reset();
        assert_eq!(law.fast_gains(), &[40.0]);
        // A motor inertia per joint is required and positive.
        let bad = SpPlant {
            motor_inertia: vec![0.0],
            ..plant
        };
        assert_eq!(bad.validate(1).unwrap_err().variable, "nom_J");
        assert_eq!(SpRnnDsc::new(p, bad, 0).unwrap_err().variable, "nom_J");
    }

    #[test]
    fn step_rule_and_a_changed_step_is_rederived() {
        let p = SpRnnDscParams::for_joints(1);
        let mut law = single_link(p.clone(), 50.0);
        law.set_step(1e-4).unwrap();
        let (tau, rate) = law.derived();
        assert_eq!(tau, p.tau.max(p.tau_per_step * 1e-4));
        assert_eq!(
            rate,
            p.gamma_adapt / (1.0 + p.gamma_adapt * 10.0 * 1e-4 / 1.1)
        );
        law.set_step(1e-4).unwrap();
        // A changed step: the quantities of a law that started with it, the state kept.
        let v = [[0.1]; 7];
        let mut u = [0.0];
        law.output(&inputs(&v, 0.0), &mut u).unwrap();
        law.advance(1e-4).unwrap();
        let mut before = Vec::new();
        law.write_state(&mut before);
        law.set_step(2e-3).unwrap();
        let mut fresh = single_link(p.clone(), 50.0);
        fresh.set_step(2e-3).unwrap();
        assert_eq!(law.derived(), fresh.derived());
        assert_eq!(law.vel_pole, fresh.vel_pole);
        let mut after = Vec::new();
        law.write_state(&mut after);
        assert_eq!(before.len(), after.len());
        assert_eq!(after[4], 2e-3, "the step in the state");
        for (k, (a, b)) in before.iter().zip(&after).enumerate() {
            if k != 4 {
                assert_eq!(a.to_bits(), b.to_bits(), "state entry {k} kept");
            }
        }
        assert!(law.set_step(-1.0).is_err() && law.set_step(f64::NAN).is_err());
        let mut law = single_link(p.clone(), 50.0);
        law.set_step(1e-4).unwrap();
        let v = [[0.0]; 7];
        let mut u = [0.0];
        law.output(&inputs(&v, 0.0), &mut u).unwrap();
        // advance derives them for its own step too.
        law.advance(1e-3).unwrap();
        let mut fresh = single_link(p.clone(), 50.0);
        fresh.set_step(1e-3).unwrap();
        assert_eq!(law.derived(), fresh.derived());
        let mut law = single_link(p.clone(), 50.0);
        law.set_step(2e-3).unwrap();
        assert_eq!(law.derived().0, 4e-3);
        // The per-step correction of the adaptation stays below 1 at any step.
        let rate = law.derived().1;
        assert!(rate * 10.0 * 2e-3 / 1.1 < 1.0);
    }

    #[test]
    fn plan_point_gives_the_plan_input_on_the_plan() {
        let p = SpRnnDscParams {
            hidden: 0,
            ..SpRnnDscParams::for_joints(1)
        };
        let mut law = single_link(p, f64::INFINITY);
        // The plant is exactly at the plan's state, the filter at its input 0.
        let x = [0.1, 0.7, 0.2, 1.5];
        let ddq = 3.0;
        law.set_plan_point(0, Some((12.5, x, ddq)));
        let v = [[x[0]], [x[1]], [x[2]], [x[3]], [x[0]], [x[1]], [ddq]];
        let mut u = [0.0];
        law.output(&inputs(&v, 0.0), &mut u).unwrap();
        // z1 = z2 = 0 and x2c' = q_p'': the law's own slow term is the slow
        // model's inverse dynamics, and the plan's point makes it the plan's u.
        assert!((u[0] - 12.5).abs() < 1e-12, "{}", u[0]);
        law.set_plan_point(0, None);
        law.output(&inputs(&v, 0.0), &mut u).unwrap();
        let free = 1.1 * ddq + 0.98 * 0.1f64.sin() + 2.0 * 0.7 + 40.0 * (0.7 - 1.5);
        assert!((u[0] - free).abs() < 1e-12);
    }

    /// Noisy measurements on the rigid slow model over 60 s with the gravity term
    /// left to the network (nominal Mgl = 0): the output weights stay within the
    /// projection and far below it (sigma-modification), and the network lowers
    /// the late tracking error of the same law without it by more than a
    /// quarter (4.3e-3 against 6.3e-3 rad; the law without the network is the
    /// closer for its DSC filter carrying only the feedback part of `a1`). Returns the largest
    /// |omega| and the largest |q - q_d| over 50-60 s.
    fn noisy_rigid_run(hidden: usize) -> (f64, f64) {
        let mut p = SpRnnDscParams::for_joints(1);
        p.hidden = hidden;
        let mut plant = SpPlant::single_link(50.0);
        plant.slow.mgl = vec![0.0];
        let mut law = SpRnnDsc::new(p.clone(), plant, 0).unwrap();
        let mut rng = SplitMix64::new(7);
        let (m, mgl, d) = (1.1, 0.98, 2.0);
        let mut x = [0.0f64, 0.0];
        let h = 1e-3;
        let (mut worst, mut late): (f64, f64) = (0.0, 0.0);
        for k in 0..60_000 {
            let t = k as f64 * h;
            let r = [
                (2.0 * t).sin(),
                2.0 * (2.0 * t).cos(),
                -4.0 * (2.0 * t).sin(),
            ];
            let nq = 1e-5 * rng.symmetric(1.7);
            let nv = 1e-2 * rng.symmetric(1.7);
            let vals = [
                [x[0] + nq],
                [x[1] + nv],
                [x[0]],
                [x[1]],
                [r[0]],
                [r[1]],
                [r[2]],
            ];
            let mut u = [0.0];
            law.output(&inputs(&vals, t), &mut u).unwrap();
            law.advance(h).unwrap();
            // Explicit midpoint on the rigid model.
            let a = (u[0] - mgl * x[0].sin() - d * x[1]) / m;
            let xm = [x[0] + 0.5 * h * x[1], x[1] + 0.5 * h * a];
            let am = (u[0] - mgl * xm[0].sin() - d * xm[1]) / m;
            x = [x[0] + h * xm[1], x[1] + h * am];
            if hidden > 0 {
                let net = law.net(0);
                let w = net.theta()[net.omega_range()]
                    .iter()
                    .map(|w| w * w)
                    .sum::<f64>()
                    .sqrt();
                worst = worst.max(w);
            }
            if t > 50.0 {
                late = late.max((x[0] - r[0]).abs());
            }
        }
        assert!(worst < 0.5 * p.omega_max, "|omega| reached {worst}");
        (worst, late)
    }

    #[test]
    fn weights_stay_bounded_under_noise_and_the_network_helps() {
        let (w, with_net) = noisy_rigid_run(10);
        let (_, without) = noisy_rigid_run(0);
        assert!(w > 0.1, "the network adapted ({w})");
        assert!(
            with_net < 0.75 * without,
            "late error with the network {with_net}, without {without}"
        );
    }

    #[test]
    fn state_round_trip_and_validation_names() {
        let p = SpRnnDscParams::for_joints(1);
        let mut a = single_link(p.clone(), 50.0);
        let v = [[0.2], [0.5], [0.25], [0.4], [0.3], [1.0], [-2.0]];
        let mut u = [0.0];
        for _ in 0..5 {
            a.output(&inputs(&v, 0.0), &mut u).unwrap();
            a.advance(1e-3).unwrap();
        }
        let mut s = Vec::new();
        a.write_state(&mut s);
        let mut b = single_link(p.clone(), 50.0);
        b.read_state(&s).unwrap();
        let (mut ua, mut ub) = ([0.0], [0.0]);
        a.output(&inputs(&v, 0.0), &mut ua).unwrap();
        b.output(&inputs(&v, 0.0), &mut ub).unwrap();
        assert_eq!(ua, ub);
        a.advance(1e-3).unwrap();
        b.advance(1e-3).unwrap();
        let (mut sa, mut sb) = (Vec::new(), Vec::new());
        a.write_state(&mut sa);
        b.write_state(&mut sb);
        assert_eq!(sa, sb);
        assert!(b.read_state(&s[1..]).is_err());
        let plant = || SpPlant::single_link(50.0);
        let mut bad = p.clone();
        bad.k1 = vec![-1.0];
        let e = SpRnnDsc::new(bad, plant(), 0).unwrap_err();
        assert_eq!((e.variable, e.joint), ("sp.k1", Some(0)));
        let mut bad = p;
        bad.dead_zone = f64::NAN;
        assert_eq!(
            SpRnnDsc::new(bad, plant(), 0).unwrap_err().variable,
            "sp.dead_zone"
        );
        let boxed: Box<dyn ControlLaw> = Box::new(a);
        assert!(boxed.uses_plan_feedforward());
    }
}
