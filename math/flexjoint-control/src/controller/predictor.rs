//! The measured state carried forward in time on the nominal model: what the
//! controller uses to act at `t_{k+1}` on a measurement taken at or before
//! `t_k` (its own step of computation plus the age of the measurement).
//!
//! Per joint, the nominal flexible joint of the start plan with its gravity
//! torque held over each step at its value at the step's start,
//!
//! ```text
//! I q''  = K (qf - q) - Fv q' - Mgl sin q(t_j)
//! J qf'' = u_j - B qf' - K (qf - q)
//! ```
//!
//! is linear in `x = [q, q', qf, qf']` and the two held torques, so one step
//! of `h` is exact: `z+ = Phi(h) z`, `z = [x, -Mgl sin q(t_j), u_j]`, with
//! `Phi(h) = exp(A h)` of the augmented 6 x 6 system, derived once per step
//! size. The joints are predicted one by one (the coupling of an arm is a
//! disturbance of order `h^2` per step to the prediction).

use crate::start::{expm, M6};
use crate::NominalJoint;
use nalgebra::Vector6;

/// One joint's transition over one step of the size it was derived for.
#[derive(Debug, Clone)]
struct JointStep {
    joint: NominalJoint,
    /// Rows 0..4 of `exp(A h)` (the held torques stay constant).
    phi: M6,
}

/// The per-joint nominal predictor.
#[derive(Debug, Clone)]
pub struct NominalPredictor {
    joints: Vec<JointStep>,
    /// The step `phi` is derived for (NaN: none yet).
    h: f64,
}

impl NominalPredictor {
    /// A predictor for the nominal joints `joints` (validated by the caller).
    pub fn new(joints: &[NominalJoint]) -> Self {
        Self {
            joints: joints
                .iter()
                .map(|&joint| JointStep {
                    joint,
                    phi: M6::identity(),
                })
                .collect(),
            h: f64::NAN,
        }
    }

    /// Number of joints.
    pub fn n(&self) -> usize {
        self.joints.len()
    }

    /// The step the transitions are derived for (NaN before the first).
    pub fn step(&self) -> f64 {
        self.h
    }

    /// Derives the one-step transitions for step `h` (`h > 0`, finite) unless
    /// they are those of `h` already (to a relative 1e-9).
    pub fn set_step(&mut self, h: f64) {
        if !self.h.is_nan() && (h - self.h).abs() <= 1e-9 * self.h {
            return;
        }
        self.h = h;
        for js in &mut self.joints {
            js.phi = expm(&augmented(&js.joint), h);
        }
    }

    /// Advances joint `i`'s state `x = [q, q', qf, qf']` over `dt` under the
    /// motor torque `u`: one step of the derived size when `dt` is it, else an
    /// exact transition computed for `dt` (a master that changes its step).
    pub fn advance(&self, i: usize, x: &mut [f64; 4], u: f64, dt: f64) {
        let js = &self.joints[i];
        let z = Vector6::new(x[0], x[1], x[2], x[3], -js.joint.mgl * x[0].sin(), u);
        let z = if (dt - self.h).abs() <= 1e-9 * self.h {
            js.phi * z
        } else {
            expm(&augmented(&js.joint), dt) * z
        };
        x.copy_from_slice(&z.as_slice()[..4]);
    }
}

/// `A` of `z' = A z` for `z = [q, q', qf, qf', tau_g, u]` (the last two held).
fn augmented(nom: &NominalJoint) -> M6 {
    let (i, j, k) = (nom.inertia, nom.j, nom.k);
    let mut m = M6::zeros();
    m[(0, 1)] = 1.0;
    m[(1, 0)] = -k / i;
    m[(1, 1)] = -nom.fv / i;
    m[(1, 2)] = k / i;
    m[(1, 4)] = 1.0 / i;
    m[(2, 3)] = 1.0;
    m[(3, 0)] = k / j;
    m[(3, 2)] = -k / j;
    m[(3, 3)] = -nom.b / j;
    m[(3, 5)] = 1.0 / j;
    m
}

#[cfg(test)]
mod tests {
    use super::super::test_helpers::{assert_state_near, rk4_steps};
    use super::*;

    /// The nominal joint integrated by RK4 with many small steps, gravity held
    /// at the start value as the predictor holds it.
    fn rk4_reference(nom: &NominalJoint, x0: [f64; 4], u: f64, dt: f64) -> [f64; 4] {
        let tau_g = -nom.mgl * x0[0].sin();
        let f = |x: [f64; 4]| {
            [
                x[1],
                (nom.k * (x[2] - x[0]) - nom.fv * x[1] + tau_g) / nom.inertia,
                x[3],
                (u - nom.b * x[3] - nom.k * (x[2] - x[0])) / nom.j,
            ]
        };
        let steps = 20_000;
        rk4_steps(f, x0, dt / steps as f64, steps)
    }

    #[test]
    fn one_step_equals_an_independent_integration_of_the_nominal_joint() {
        let nom = NominalJoint::paper();
        let mut p = NominalPredictor::new(&[nom]);
        for h in [1e-4, 1e-3, 1e-2] {
            p.set_step(h);
            let x0 = [0.3, -1.2, 0.35, 0.4];
            let mut x = x0;
            p.advance(0, &mut x, 7.5, h);
            let want = rk4_reference(&nom, x0, 7.5, h);
            assert_state_near(&x, &want, 1e-12, &format!("h = {h}"));
            // A step of another size is exact too (computed for it).
            let mut y = x0;
            p.advance(0, &mut y, 7.5, 2.5 * h);
            let want = rk4_reference(&nom, x0, 7.5, 2.5 * h);
            assert!((y[0] - want[0]).abs() < 1e-12 && (y[3] - want[3]).abs() < 1e-10);
        }
    }

    #[test]
    fn at_rest_in_equilibrium_it_stays() {
        // u balances gravity through the spring: q = 0.2, qf = q + Mgl sin q / K.
        let nom = NominalJoint::paper();
        let q = 0.2;
        let tau = nom.mgl * f64::sin(q);
        let mut x = [q, 0.0, q + tau / nom.k, 0.0];
        let mut p = NominalPredictor::new(&[nom]);
        p.set_step(1e-3);
        for _ in 0..10 {
            p.advance(0, &mut x, tau, 1e-3);
        }
        assert!((x[0] - q).abs() < 1e-12 && x[1].abs() < 1e-11, "{x:?}");
    }
}
