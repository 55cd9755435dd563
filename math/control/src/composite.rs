//! Singular-perturbation composite controller (baseline of the paper's section 5).

use crate::{
    check_finite, check_inputs, per_joint, positive, ControllerInputs, NonFinite, ParamError,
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
    /// Nominal rigid inertia I + J (kg m^2).
    pub inertia: Vec<f64>,
    /// Nominal gravity coefficient Mgl (N m).
    pub mgl: Vec<f64>,
    /// Nominal viscous damping Fv + B (N m s/rad).
    pub damping: Vec<f64>,
    /// Slow-loop natural frequency wn (rad/s).
    pub omega_n: Vec<f64>,
    /// Slow-loop damping ratio zeta.
    pub zeta: Vec<f64>,
    /// Fast (elastic) damping gain K_v (N m s/rad) in `u = u_s + K_v (q' - q_f')`.
    pub k_v: Vec<f64>,
}

impl Default for CompositeParams {
    /// Computed torque, tuned on the paper's single-link robot (see STUDY.md).
    fn default() -> Self {
        Self::single_link(SlowLaw::ComputedTorque)
    }
}

impl CompositeParams {
    /// Single-link defaults for either law, nominal model of the paper's robot
    /// (I+J = 1.1, Mgl = 0.98, Fv+B = 2); gains from STUDY.md.
    pub fn single_link(law: SlowLaw) -> Self {
        let (wn, zeta, kv) = match law {
            SlowLaw::PdGravity => (10.0, 1.0, 20.0),
            SlowLaw::ComputedTorque => (10.0, 1.0, 20.0),
        };
        Self {
            n: 1,
            law,
            inertia: vec![1.1],
            mgl: vec![0.98],
            damping: vec![2.0],
            omega_n: vec![wn],
            zeta: vec![zeta],
            k_v: vec![kv],
        }
    }

    /// Checks sizes and signs; the error names the FMU variable.
    pub fn validate(&self) -> Result<(), ParamError> {
        if self.n == 0 {
            return Err(ParamError::new("n", "must be >= 1"));
        }
        let nn = |name: &str, v: f64| crate::non_negative(name, v);
        per_joint("inertia", &self.inertia, self.n, positive)?;
        per_joint("mgl", &self.mgl, self.n, nn)?;
        per_joint("damping", &self.damping, self.n, nn)?;
        per_joint("omega_n", &self.omega_n, self.n, positive)?;
        per_joint("zeta", &self.zeta, self.n, positive)?;
        per_joint("K_v", &self.k_v, self.n, nn)?;
        Ok(())
    }
}

const COMPOSITE_STATE_TAG: f64 = 2_024_002.0;

/// Composite controller `u = u_s + K_v (q' - q_f')` with a rigid-model slow law.
///
/// Static in the plant state: it has no internal dynamics, so `advance` only
/// checks the step and the state vector holds just a header.
#[derive(Debug, Clone)]
pub struct CompositeController {
    p: CompositeParams,
}

impl CompositeController {
    /// Validates `params` and builds the controller.
    pub fn new(params: CompositeParams) -> Result<Self, ParamError> {
        params.validate()?;
        Ok(Self { p: params })
    }

    /// Parameters.
    pub fn params(&self) -> &CompositeParams {
        &self.p
    }

    /// Number of joints.
    pub fn n(&self) -> usize {
        self.p.n
    }

    /// Back to the initial state (nothing to do: the law is static).
    pub fn reset(&mut self) {}

    /// Computes `u` from the current inputs (direct feedthrough).
    pub fn output(&mut self, inp: &ControllerInputs, u: &mut [f64]) -> Result<(), NonFinite> {
        check_inputs(inp, self.p.n)?;
        let p = &self.p;
        for i in 0..p.n {
            let e = inp.q_d[i] - inp.q[i];
            let de = inp.dq_d[i] - inp.dq[i];
            let wn = p.omega_n[i];
            let kp = wn * wn;
            let kd = 2.0 * p.zeta[i] * wn;
            let grav = p.mgl[i] * inp.q[i].sin();
            let us = match p.law {
                SlowLaw::PdGravity => grav + p.inertia[i] * (kp * e + kd * de),
                SlowLaw::ComputedTorque => {
                    p.inertia[i] * (inp.ddq_d[i] + kd * de + kp * e)
                        + grav
                        + p.damping[i] * inp.dq[i]
                }
            };
            u[i] = us + p.k_v[i] * (inp.dq[i] - inp.dqf[i]);
        }
        check_finite(&u[..p.n], "u", inp.t)
    }

    /// Advances over `h` (no internal state; rejects a non-finite or negative `h`).
    pub fn advance(&mut self, h: f64) -> Result<(), NonFinite> {
        if !(h.is_finite() && h >= 0.0) {
            return Err(NonFinite {
                quantity: "h",
                index: 0,
                t: f64::NAN,
            });
        }
        Ok(())
    }

    /// Serialises the (trivial) state.
    pub fn write_state(&self, out: &mut Vec<f64>) {
        out.clear();
        out.push(COMPOSITE_STATE_TAG);
        out.push(self.p.n as f64);
    }

    /// Restores a state written by [`CompositeController::write_state`].
    pub fn read_state(&mut self, s: &[f64]) -> Result<(), String> {
        if s.len() != 2 || s[0] != COMPOSITE_STATE_TAG || s[1] != self.p.n as f64 {
            return Err(format!(
                "not a CompositeController state for n = {} (len {})",
                self.p.n,
                s.len()
            ));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn inputs<'a>(v: &'a [[f64; 1]; 7]) -> ControllerInputs<'a> {
        ControllerInputs {
            t: 0.0,
            q: &v[0],
            dq: &v[1],
            qf: &v[2],
            dqf: &v[3],
            q_d: &v[4],
            dq_d: &v[5],
            ddq_d: &v[6],
        }
    }

    fn params(law: SlowLaw) -> CompositeParams {
        CompositeParams {
            n: 1,
            law,
            inertia: vec![1.1],
            mgl: vec![0.98],
            damping: vec![2.0],
            omega_n: vec![10.0],
            zeta: vec![0.5],
            k_v: vec![20.0],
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

    #[test]
    fn validation_names_the_variable() {
        let mut p = params(SlowLaw::PdGravity);
        p.k_v = vec![-1.0];
        assert_eq!(CompositeController::new(p).unwrap_err().variable, "K_v[0]");
        let mut p = params(SlowLaw::PdGravity);
        p.inertia = vec![1.0, 2.0];
        assert_eq!(CompositeController::new(p).unwrap_err().variable, "inertia");
        assert_eq!(SlowLaw::from_code(3).unwrap_err().variable, "law");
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
}
