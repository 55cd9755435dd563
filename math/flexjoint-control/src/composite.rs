//! Singular-perturbation composite controller (baseline of the paper's section 5).

use crate::law::{back_calculated, check_torque_limit, control_law_by_inherent_methods, PlanPoint};
use crate::state::{write_tag, StateSlice};
use crate::{
    check_finite, check_inputs, check_step, per_joint, positive, ControllerInputs, NonFinite,
    ParamError, SlowModel,
};

/// Slow (rigid-model) control law of the composite controller.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SlowLaw {
    /// `u_s = Mgl sin q + (I+J) (wn^2 e + 2 zeta wn e')`, `e = q_d - q` (no feedforward).
    PdGravity,
    /// `u_s = (I+J) (q_d'' + 2 zeta wn e' + wn^2 e) + Mgl sin q + (Fv+B) q'`.
    ComputedTorque,
}

impl SlowLaw {
    /// FMU integer code: 1 = PD + gravity, 2 = computed torque.
    pub fn code(self) -> i32 {
        match self {
            SlowLaw::PdGravity => 1,
            SlowLaw::ComputedTorque => 2,
        }
    }

    /// Inverse of [`SlowLaw::code`].
    pub fn from_code(c: i32) -> Result<Self, ParamError> {
        match c {
            1 => Ok(SlowLaw::PdGravity),
            2 => Ok(SlowLaw::ComputedTorque),
            _ => Err(ParamError::new(
                "law",
                format!("must be 1 (PD+gravity) or 2 (computed torque), got {c}"),
            )),
        }
    }
}

/// Parameters of [`CompositeController`]; all vectors have one entry per joint.
#[derive(Debug, Clone, PartialEq)]
pub struct CompositeParams {
    /// Number of joints n.
    pub n: usize,
    /// Slow control law.
    pub law: SlowLaw,
    /// The nominal slow model the law compensates.
    pub slow: SlowModel,
    /// Slow-loop natural frequency wn (rad/s).
    pub omega_n: Vec<f64>,
    /// Slow-loop damping ratio zeta.
    pub zeta: Vec<f64>,
    /// Fast (elastic) damping gain K_v (N m s/rad) in `u = u_s + K_v (q' - q_f')`.
    pub k_v: Vec<f64>,
}

impl Default for CompositeParams {
    /// Computed torque, tuned on the paper's single-link robot (docs/STUDY.md).
    fn default() -> Self {
        Self::single_link(SlowLaw::ComputedTorque)
    }
}

impl CompositeParams {
    /// Single-link defaults for either law, nominal model of the paper's robot
    /// (I+J = 1.1, Mgl = 0.98, Fv+B = 2); gains tuned in docs/STUDY.md.
    pub fn single_link(law: SlowLaw) -> Self {
        let (wn, zeta, kv) = match law {
            SlowLaw::PdGravity => (10.0, 1.0, 20.0),
            SlowLaw::ComputedTorque => (10.0, 1.0, 20.0),
        };
        Self {
            n: 1,
            law,
            slow: SlowModel::from_nominal(&[(1.1, 0.98, 2.0)]),
            omega_n: vec![wn],
            zeta: vec![zeta],
            k_v: vec![kv],
        }
    }

    /// The first joint's model and gains on each of `n` joints.
    pub fn for_joints(&self, n: usize) -> Self {
        let each = |v: &[f64]| vec![v[0]; n];
        Self {
            n,
            law: self.law,
            slow: self.slow.repeated(n),
            omega_n: each(&self.omega_n),
            zeta: each(&self.zeta),
            k_v: each(&self.k_v),
        }
    }

    /// Checks sizes and signs; the error names the FMU variable.
    pub fn validate(&self) -> Result<(), ParamError> {
        if self.n == 0 {
            return Err(ParamError::new("n", "must be >= 1"));
        }
        let nn = crate::non_negative;
        self.slow.validate(self.n)?;
        per_joint("omega_n", &self.omega_n, self.n, positive)?;
        per_joint("zeta", &self.zeta, self.n, positive)?;
        per_joint("K_v", &self.k_v, self.n, nn)?;
        Ok(())
    }
}

const COMPOSITE_STATE_TAG: f64 = 2_024_002.0;

/// Torque limit and anti-windup of [`CompositeController`]; one entry per joint.
///
/// With `k_i > 0` the slow law gets an integral term `u_I`,
/// `u_I' = inertia k_i e + (u - u_unsat) / t_t` (back-calculation anti-windup,
/// Astrom & Hagglund), where `u = sat_{u_max}(u_unsat)`. With `k_i = 0` there is
/// no integrator and the law is static (the limit is then a plain clip).
#[derive(Debug, Clone, PartialEq)]
pub struct CompositeLimits {
    /// Torque limit (N m); `f64::INFINITY` = none [`u_max[i]`].
    pub u_max: Vec<f64>,
    /// Integral gain of the slow loop (1/s^3, scaled by `inertia`) [`K_i[i]`].
    pub k_i: Vec<f64>,
    /// Back-calculation (tracking) time constant (s) [`T_t[i]`].
    pub t_t: Vec<f64>,
}

impl CompositeLimits {
    /// No limit, no integrator: the law of [`CompositeController::new`].
    pub fn none(n: usize) -> Self {
        Self {
            u_max: vec![f64::INFINITY; n],
            k_i: vec![0.0; n],
            t_t: vec![0.01; n],
        }
    }

    /// Checks sizes and signs; the error names the FMU variable.
    pub fn validate(&self, n: usize) -> Result<(), ParamError> {
        per_joint("K_i", &self.k_i, n, crate::non_negative)?;
        per_joint("T_t", &self.t_t, n, positive)?;
        check_torque_limit(&self.u_max, n)?;
        Ok(())
    }
}

/// Composite controller `u = sat(u_s + u_I + K_v (q' - q_f'))` with a rigid-model slow law.
///
/// Without an integrator (`k_i = 0`, the default of [`CompositeController::new`])
/// it is static in the plant state; with one, `u_I` is its only state, advanced
/// by `advance` with the back-calculation anti-windup of [`CompositeLimits`].
///
/// Along a planned start ([`CompositeController::set_planned_start`], e.g. a
/// [`crate::StartPlan`]) the rigid-model part of `u_s` is replaced by the plan's
/// torque and the fast term acts on the deflection rate about the plan's:
/// `u = sat(u_plan + u_I + (I+J) (wn^2 e + 2 zeta wn e') + K_v ((q' - q_f') - (q_p' - q_fp')))`,
/// with `e = q_d - q` against the reference passed in the inputs (the plan's q_p there).
#[derive(Debug, Clone)]
pub struct CompositeController {
    p: CompositeParams,
    lim: CompositeLimits,
    /// Integral term u_I per joint.
    u_i: Vec<f64>,
    /// Held at the last output: e, u, u_unsat.
    held: Vec<f64>,
    t_in: f64,
    /// The planned start at the current sample: torque u_plan (n) and the planned
    /// deflection rate q_p' - q_fp' (n); `None` outside a plan. An input, not state.
    planned: Option<Vec<f64>>,
    /// Whether the law takes a planned start's torque as feedforward at the
    /// co-simulation interface ([`crate::ControlLaw::uses_plan_feedforward`]).
    plan_feedforward: bool,
    /// The motor inertias J (kg m^2) the fast term acts on, when known: the
    /// step domain then also holds the sampled fast loop stable.
    motor_inertia: Option<Vec<f64>>,
}

impl CompositeController {
    /// The widest communication steps the law works at (s); the paper's robot
    /// tracks at 0.05 s. [`CompositeController::step_domain`] narrows the
    /// upper end by the slow loop's frequency.
    pub const STEP_DOMAIN: (f64, f64) = (1e-5, 0.1);

    /// The largest sampled fast-loop gain `h K_v / J` the step domain admits:
    /// the motor-velocity loop `J dqf' = -K_v dqf` held over a step has the
    /// pole `1 - h K_v / J`, unstable past 2.
    pub const FAST_LOOP_GAIN_MAX: f64 = 2.0;

    /// The communication steps the law works at with its gains:
    /// [`Self::STEP_DOMAIN`], the upper end at most 1 / max(omega_n) (the
    /// three-link example, omega_n up to 46 1/s, tracks at 0.02 s and runs
    /// away at 0.05 s; FlexJointArm7's wrist, 119 1/s, tracks at 5e-3 s)
    /// and, with the motor inertias known ([`Self::with_motor_inertia`]),
    /// below `FAST_LOOP_GAIN_MAX J / K_v` on every joint.
    pub fn step_domain(&self) -> (f64, f64) {
        let w = self.p.omega_n.iter().copied().fold(0.0, f64::max);
        let (lo, hi) = Self::STEP_DOMAIN;
        let fast = self.motor_inertia.as_ref().map_or(f64::INFINITY, |j| {
            j.iter()
                .zip(&self.p.k_v)
                .filter(|(_, &kv)| kv > 0.0)
                .map(|(&j, &kv)| Self::FAST_LOOP_GAIN_MAX * j / kv)
                .fold(f64::INFINITY, f64::min)
        });
        (lo, hi.min(1.0 / w).min(fast))
    }

    /// The controller whose step domain also bounds the fast loop by the
    /// motor inertias `j` (one per joint, > 0).
    pub fn with_motor_inertia(mut self, j: Vec<f64>) -> Result<Self, ParamError> {
        per_joint("nom_J", &j, self.p.n, positive)?;
        self.motor_inertia = Some(j);
        Ok(self)
    }

    /// Validates `params` and builds the controller (no limit, no integrator).
    pub fn new(params: CompositeParams) -> Result<Self, ParamError> {
        let n = params.n;
        Self::with_limits(params, CompositeLimits::none(n))
    }

    /// The controller with a torque limit and the integral term with anti-windup.
    pub fn with_limits(
        params: CompositeParams,
        limits: CompositeLimits,
    ) -> Result<Self, ParamError> {
        params.validate()?;
        limits.validate(params.n)?;
        let n = params.n;
        Ok(Self {
            p: params,
            lim: limits,
            u_i: vec![0.0; n],
            held: vec![0.0; 3 * n],
            t_in: 0.0,
            planned: None,
            plan_feedforward: false,
            motor_inertia: None,
        })
    }

    /// The controller that asks for the planned start's torque as feedforward
    /// ([`crate::ControlLaw::uses_plan_feedforward`]) when `on`; off by default, where
    /// the law tracks a planned start with its own rigid-model feedforward.
    pub fn with_plan_feedforward(mut self, on: bool) -> Self {
        self.plan_feedforward = on;
        self
    }

    /// The planned start's feedforward for the following [`CompositeController::output`]
    /// calls: the plan's nominal torque `u_plan` (n) and state `x_plan = [q, q', qf, qf']`
    /// (4n) at the current sample, or `None` (no plan, or past its end: the law of
    /// [`CompositeController::new`]). It is an input like [`ControllerInputs`], held until
    /// replaced, and not part of the serialised state.
    pub fn set_planned_start(&mut self, plan: Option<(&[f64], &[f64])>) {
        let n = self.p.n;
        self.planned = plan.map(|(u, x)| {
            assert!(
                u.len() == n && x.len() == 4 * n,
                "planned start of {n} joints"
            );
            let mut v = u.to_vec();
            v.extend((0..n).map(|i| x[n + i] - x[3 * n + i]));
            v
        });
    }

    /// Parameters.
    pub fn params(&self) -> &CompositeParams {
        &self.p
    }

    /// Limit and anti-windup settings.
    pub fn limits(&self) -> &CompositeLimits {
        &self.lim
    }

    /// Integral terms u_I.
    pub fn integral(&self) -> &[f64] {
        &self.u_i
    }

    /// Number of joints.
    pub fn n(&self) -> usize {
        self.p.n
    }

    /// Back to the initial state (integral terms zero).
    pub fn reset(&mut self) {
        self.u_i.fill(0.0);
        self.held.fill(0.0);
        self.t_in = 0.0;
        self.planned = None;
    }

    /// Computes `u` from the current inputs (direct feedthrough).
    pub fn output(&mut self, inp: &ControllerInputs, u: &mut [f64]) -> Result<(), NonFinite> {
        check_inputs(inp, self.p.n)?;
        let p = &self.p;
        let n = p.n;
        for i in 0..n {
            let e = inp.q_d[i] - inp.q[i];
            let de = inp.dq_d[i] - inp.dq[i];
            let wn = p.omega_n[i];
            let kp = wn * wn;
            let kd = 2.0 * p.zeta[i] * wn;
            let mut deflection_rate = inp.dq[i] - inp.dqf[i];
            let mut us = match &self.planned {
                Some(plan) => {
                    deflection_rate -= plan[n + i];
                    plan[i] + p.slow.inertia[i] * (kp * e + kd * de)
                }
                None => match p.law {
                    SlowLaw::PdGravity => {
                        p.slow.gravity(i, inp.q[i]) + p.slow.inertia[i] * (kp * e + kd * de)
                    }
                    SlowLaw::ComputedTorque => {
                        let ddq = inp.ddq_d[i] + kd * de + kp * e;
                        p.slow.inverse_dynamics(i, inp.q[i], inp.dq[i], ddq)
                    }
                },
            };
            if self.lim.k_i[i] > 0.0 {
                us += self.u_i[i];
            }
            let unsat = us + p.k_v[i] * deflection_rate;
            let lim = self.lim.u_max[i];
            u[i] = unsat.clamp(-lim, lim);
            self.held[i] = e;
            self.held[n + i] = u[i];
            self.held[2 * n + i] = unsat;
        }
        self.t_in = inp.t;
        check_finite(&u[..n], "u", inp.t)
    }

    /// Advances the integral terms over `h` (exactly while saturated, where the
    /// back-calculation makes u_I a first-order lag; by Euler otherwise).
    pub fn advance(&mut self, h: f64) -> Result<(), NonFinite> {
        check_step(h, f64::NAN)?;
        let n = self.p.n;
        let mut next = self.u_i.clone();
        for i in 0..n {
            let ki = self.lim.k_i[i];
            if ki <= 0.0 {
                continue;
            }
            let (e, u, unsat) = (self.held[i], self.held[n + i], self.held[2 * n + i]);
            let drive = self.p.slow.inertia[i] * ki * e;
            next[i] = back_calculated(self.u_i[i], drive, u, unsat, self.lim.t_t[i], h);
        }
        check_finite(&next, "u_I", self.t_in)?;
        self.u_i = next;
        Ok(())
    }

    /// Serialises the state (header and integral terms).
    pub fn write_state(&self, out: &mut Vec<f64>) {
        write_tag(out, COMPOSITE_STATE_TAG, &[("n", self.p.n)]);
        out.extend_from_slice(&self.u_i);
        out.extend_from_slice(&self.held);
        out.push(self.t_in);
    }

    /// Restores a state written by [`CompositeController::write_state`].
    pub fn read_state(&mut self, s: &[f64]) -> Result<(), String> {
        let n = self.p.n;
        let mut r = StateSlice::open(
            s,
            COMPOSITE_STATE_TAG,
            &[("n", n)],
            3 + 4 * n,
            "a CompositeController",
        )?;
        self.u_i.copy_from_slice(r.take(n));
        self.held.copy_from_slice(r.take(3 * n));
        self.t_in = r.next();
        Ok(())
    }
}

control_law_by_inherent_methods!(CompositeController, {
    fn step_domain(&self) -> (f64, f64) {
        CompositeController::step_domain(self)
    }
    fn name(&self) -> &'static str {
        "composite controller"
    }
    fn uses_plan_feedforward(&self) -> bool {
        self.plan_feedforward
    }
    fn set_planned_start(&mut self, plan: Option<PlanPoint<'_>>) {
        CompositeController::set_planned_start(self, plan.map(|p| (p.u, p.x)))
    }
});

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ControlLaw;

    fn inputs<'a>(v: &'a [[f64; 1]; 7]) -> ControllerInputs<'a> {
        ControllerInputs::from_stacked(0.0, v.as_flattened(), 1)
    }

    fn params(law: SlowLaw) -> CompositeParams {
        CompositeParams {
            zeta: vec![0.5],
            ..CompositeParams::single_link(law)
        }
    }

    const V: [[f64; 1]; 7] = [[0.2], [0.5], [0.25], [0.4], [0.3], [1.0], [-2.0]];

    #[test]
    fn pd_gravity_hand_value() {
        let mut c = CompositeController::new(params(SlowLaw::PdGravity)).unwrap();
        let mut u = [0.0];
        c.output(&inputs(&V), &mut u).unwrap();
        // e = 0.1, e' = 0.5, kp = 100, kd = 10: u_s = 0.98 sin 0.2 + 1.1 (10 + 5)
        // fast: 20 (0.5 - 0.4) = 2
        let want = 0.98 * 0.2f64.sin() + 1.1 * 15.0 + 2.0;
        assert!((u[0] - want).abs() < 1e-13, "{} vs {want}", u[0]);
    }

    #[test]
    fn computed_torque_hand_value() {
        let mut c = CompositeController::new(params(SlowLaw::ComputedTorque)).unwrap();
        let mut u = [0.0];
        c.output(&inputs(&V), &mut u).unwrap();
        // 1.1 (-2 + 5 + 10) + 0.98 sin 0.2 + 2 * 0.5 + 20 * 0.1
        let want = 1.1 * 13.0 + 0.98 * 0.2f64.sin() + 1.0 + 2.0;
        assert!((u[0] - want).abs() < 1e-13, "{} vs {want}", u[0]);
    }

    /// The paper's single link under the composite with a fast gain of 60
    /// (J = 1), its torque held over steps of `h` (the project's RK4,
    /// `rk4_array_step`, 50 sub-steps), from
    /// 0.1 rad onto q_d = 0: the largest |q| + |qf| over the last second of 5 s.
    fn held_loop(h: f64) -> f64 {
        let (i, j, k, b, fv, mgl) = (0.1, 1.0, 100.0, 1.0, 1.0, 0.98);
        let mut p = params(SlowLaw::PdGravity);
        p.k_v = vec![60.0];
        let mut c = CompositeController::new(p).unwrap();
        let f = |x: &[f64; 4], u: f64| {
            [
                x[1],
                (k * (x[2] - x[0]) - fv * x[1] - mgl * x[0].sin()) / i,
                x[3],
                (u - b * x[3] - k * (x[2] - x[0])) / j,
            ]
        };
        let mut x = [0.1, 0.0, 0.1, 0.0];
        let steps = (5.0 / h).round() as usize;
        let mut worst: f64 = 0.0;
        for n in 0..steps {
            let v = [[x[0]], [x[1]], [x[2]], [x[3]], [0.0], [0.0], [0.0]];
            let mut u = [0.0];
            if c.output(&inputs(&v), &mut u).is_err() {
                return f64::INFINITY;
            }
            c.advance(h).unwrap();
            for _ in 0..50 {
                flexjoint_dynamics::rk4_array_step(&mut x, h / 50.0, |x| f(x, u[0]));
            }
            if (n + 1) as f64 * h > 4.0 {
                worst = worst.max(x[0].abs() + x[2].abs());
            }
        }
        if worst.is_finite() {
            worst
        } else {
            f64::INFINITY
        }
    }

    /// With the motor inertias known the step domain ends at `2 J / K_v`
    /// (here 1/30 s, inside the slow loop's 1 / omega_n = 0.1 s), and that is
    /// where the held loop on the plant turns unstable: 10 % inside it
    /// settles, 10 % past it grows.
    #[test]
    fn the_step_domain_holds_the_sampled_fast_loop_stable() {
        let mut p = params(SlowLaw::PdGravity);
        p.k_v = vec![60.0];
        let c = CompositeController::new(p.clone()).unwrap();
        assert_eq!(c.step_domain().1, 0.1);
        let c = c.with_motor_inertia(vec![1.0]).unwrap();
        assert!((c.step_domain().1 - 2.0 / 60.0).abs() < 1e-15);
        let bound = c.step_domain().1;
        let inside = held_loop(0.9 * bound);
        let past = held_loop(1.1 * bound);
        assert!(inside < 1e-3, "{inside}");
        assert!(past > 1.0, "{past}");
        let e = CompositeController::new(p)
            .unwrap()
            .with_motor_inertia(vec![0.0])
            .unwrap_err();
        assert_eq!(e.variable, "nom_J");
    }

    #[test]
    fn validation_names_the_variable() {
        let mut p = params(SlowLaw::PdGravity);
        p.k_v = vec![-1.0];
        let e = CompositeController::new(p).unwrap_err();
        assert_eq!((e.variable, e.joint), ("K_v", Some(0)));
        let mut p = params(SlowLaw::PdGravity);
        p.slow.inertia = vec![1.0, 2.0];
        assert_eq!(CompositeController::new(p).unwrap_err().variable, "inertia");
        assert_eq!(SlowLaw::from_code(3).unwrap_err().variable, "law");
    }

    #[test]
    fn limit_clips_and_back_calculation_unwinds_the_integrator() {
        let mut lim = CompositeLimits::none(1);
        lim.u_max = vec![5.0];
        lim.k_i = vec![100.0];
        lim.t_t = vec![0.02];
        let mut c = CompositeController::with_limits(params(SlowLaw::PdGravity), lim).unwrap();
        let mut u = [0.0];
        // Far from the reference: saturated. Without anti-windup u_I would grow like
        // inertia k_i e t; with it, u_I settles at t_t drive + u - rest.
        let mut v = V;
        v[4][0] = 3.0; // q_d = 3, e = 2.8
        for _ in 0..20_000 {
            c.output(&inputs(&v), &mut u).unwrap();
            assert_eq!(u[0], 5.0);
            c.advance(1e-4).unwrap();
        }
        c.output(&inputs(&v), &mut u).unwrap();
        let rest = c.held[2] - c.integral()[0];
        let want = 0.02 * 1.1 * 100.0 * 2.8 + 5.0 - rest;
        assert!(
            (c.integral()[0] - want).abs() < 1e-9,
            "{} vs {want}",
            c.integral()[0]
        );
        // Unsaturated: pure integration.
        let mut c = CompositeController::with_limits(
            params(SlowLaw::PdGravity),
            CompositeLimits {
                u_max: vec![f64::INFINITY],
                k_i: vec![10.0],
                t_t: vec![0.02],
            },
        )
        .unwrap();
        c.output(&inputs(&V), &mut u).unwrap();
        c.advance(1e-3).unwrap();
        assert!((c.integral()[0] - 1e-3 * 1.1 * 10.0 * 0.1).abs() < 1e-15);
        let mut s = Vec::new();
        c.write_state(&mut s);
        let mut d = c.clone();
        d.reset();
        d.read_state(&s).unwrap();
        assert_eq!(d.integral(), c.integral());
    }

    #[test]
    fn without_integrator_the_limit_is_a_clip_of_the_unlimited_law() {
        let mut a = CompositeController::new(params(SlowLaw::ComputedTorque)).unwrap();
        let mut lim = CompositeLimits::none(1);
        lim.u_max = vec![1.0];
        let mut b = CompositeController::with_limits(params(SlowLaw::ComputedTorque), lim).unwrap();
        let (mut ua, mut ub) = ([0.0], [0.0]);
        a.output(&inputs(&V), &mut ua).unwrap();
        b.output(&inputs(&V), &mut ub).unwrap();
        assert!(ua[0] > 1.0);
        assert_eq!(ub[0], 1.0);
    }

    #[test]
    fn non_finite_input_is_an_error() {
        let mut c = CompositeController::new(params(SlowLaw::ComputedTorque)).unwrap();
        let mut v = V;
        v[1][0] = f64::NAN;
        let mut u = [0.0];
        let e = c.output(&inputs(&v), &mut u).unwrap_err();
        assert_eq!(e.quantity, "input dq");
    }

    #[test]
    fn planned_start_replaces_the_rigid_feedforward_by_the_plans_torque() {
        for law in [SlowLaw::PdGravity, SlowLaw::ComputedTorque] {
            let mut c = CompositeController::new(params(law)).unwrap();
            let mut plain = [0.0];
            c.output(&inputs(&V), &mut plain).unwrap();
            // x_plan = [q, q', qf, qf']: planned deflection rate 1.5 - 0.25 = 1.25
            let (u_plan, x_plan) = ([7.0], [0.3, 1.5, 0.1, 0.25]);
            c.set_planned_start(Some((&u_plan, &x_plan)));
            let mut u = [0.0];
            c.output(&inputs(&V), &mut u).unwrap();
            // e = 0.1, e' = 0.5: 7 + 1.1 (100 0.1 + 10 0.5) + 20 ((0.5 - 0.4) - 1.25)
            let want = 7.0 + 1.1 * 15.0 + 20.0 * (0.1 - 1.25);
            assert!((u[0] - want).abs() < 1e-13, "{law:?}: {} vs {want}", u[0]);
            // past the plan: the law of `new`, bit for bit
            c.set_planned_start(None);
            c.output(&inputs(&V), &mut u).unwrap();
            assert_eq!(u[0], plain[0]);
        }
    }

    #[test]
    fn the_composite_asks_for_the_plans_torque_only_when_built_to() {
        let c = CompositeController::new(params(SlowLaw::ComputedTorque)).unwrap();
        let boxed: Box<dyn ControlLaw> = Box::new(c.clone());
        assert!(!boxed.uses_plan_feedforward());
        let boxed: Box<dyn ControlLaw> = Box::new(c.with_plan_feedforward(true));
        assert!(boxed.uses_plan_feedforward());
    }

    /// `x' = A x + b u` of the nominal linearised single link (at q = 0), by RK4.
    fn linear_link_step(x: &mut [f64; 4], u: f64, h: f64) {
        let nom = crate::NominalJoint::paper();
        let f = |x: &[f64; 4]| {
            let spring = nom.k * (x[2] - x[0]);
            [
                x[1],
                (spring - nom.mgl * x[0] - nom.fv * x[1]) / nom.inertia,
                x[3],
                (u - nom.b * x[3] - spring) / nom.j,
            ]
        };
        flexjoint_dynamics::rk4_array_step(x, h, f);
    }

    /// Runs the tuned composite at 50 N m from rest on the nominal linear link for 0.6 s,
    /// tracking the start plan (with or without its torque as feedforward); returns the
    /// mean square of q - q_cmd and the largest |u - u_plan|, both over the plan (0.5 s).
    fn along_the_plan(feedforward: bool, reference: crate::SineReference) -> (f64, f64) {
        let p = CompositeParams {
            omega_n: vec![15.0],
            k_v: vec![30.0],
            ..CompositeParams::default()
        };
        let lim = CompositeLimits {
            u_max: vec![50.0],
            k_i: vec![300.0],
            t_t: vec![0.1],
        };
        let mut c = CompositeController::with_limits(p, lim).unwrap();
        let mut plan = crate::StartPlan::from_rest(reference, 50.0).unwrap();
        let h = 1e-4;
        let mut x = [0.0; 4];
        let (mut se, mut dev, mut k, mut samples) = (0.0, 0.0f64, 0, 0);
        let (mut xp, mut up) = ([0.0; 4], [0.0]);
        while (k as f64) * h < 0.6 {
            let t = k as f64 * h;
            let (mut qc, mut dqc, mut ddqc) = ([0.0], [0.0], [0.0]);
            plan.eval(t, &mut qc, &mut dqc, &mut ddqc);
            let active = plan.planned(t, &mut xp, &mut up);
            c.set_planned_start((feedforward && active).then_some((&up[..], &xp[..])));
            let inp = ControllerInputs::from_state(t, &x, &qc, &dqc, &ddqc);
            let mut u = [0.0];
            c.output(&inp, &mut u).unwrap();
            c.advance(h).unwrap();
            if active {
                se += (x[0] - qc[0]).powi(2);
                samples += 1;
                assert!((xp[0] - qc[0]).abs() < 1e-12 && (xp[1] - dqc[0]).abs() < 1e-10);
                dev = dev.max((u[0] - up[0]).abs());
            }
            for _ in 0..10 {
                linear_link_step(&mut x, u[0], h / 10.0);
            }
            k += 1;
        }
        (se / samples as f64, dev)
    }

    #[test]
    fn on_the_nominal_model_the_plans_torque_makes_the_composite_follow_the_plan() {
        for reference in [
            crate::SineReference::default(),
            crate::SineReference::two_sines(),
        ] {
            // The plan is the nominal model's exact response to its torque: with it as
            // feedforward the errors stay at rounding level and u is the plan's torque.
            let (mse, dev) = along_the_plan(true, reference);
            assert!(mse < 1e-16 && dev < 1e-6, "{reference:?}: {mse:e} {dev:e}");
            // Without it the rigid-model feedforward lags the plan (docs/STUDY.md H4).
            let (mse, dev) = along_the_plan(false, reference);
            assert!(mse > 1e-6 && dev > 10.0, "{reference:?}: {mse:e} {dev:e}");
        }
    }
}
