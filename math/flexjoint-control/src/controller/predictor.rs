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
//! size. The joints are predicted one by one.
//!
//! On an arm ([`NominalPredictor::with_arm`]) the prediction is the coupled
//! model instead: the arm's links (the articulated-body algorithm,
//! [`spatial_derivatives`]) on the controller's nominal drives (`K`, `J`,
//! `B`, `Fv`), by classical RK4 in sub-steps of at most
//! [`ARM_SUBSTEP_PHASE`] / `w_max` (`w_max` the fastest joint's elastic
//! frequency `sqrt(K (1/I + 1/J))` at the design pose). The gravity-only
//! joint model leaves out the links' inertial coupling and the other
//! joints' gravity, an error a Jacobi master's extra sample of prediction
//! doubles.

use crate::start::{expm, M6};
use crate::{NominalArm, NominalJoint};
use flexjoint_dynamics::spatial::{spatial_derivatives, SpatialRobot, SpatialWorkspace};
use flexjoint_dynamics::{Inputs, Rk4};
use nalgebra::Vector6;

/// The longest RK4 sub-step of the coupled prediction, in radians of the
/// fastest elastic mode: RK4's relative error per sub-step is then near
/// 0.5^5 / 120 = 2.6e-4 of that mode's part of the state.
pub const ARM_SUBSTEP_PHASE: f64 = 0.5;

/// The coupled model of an arm and its scratch.
#[derive(Debug, Clone)]
struct ArmModel {
    /// The nominal arm with the controller's nominal drives (no Coulomb term).
    robot: SpatialRobot,
    ws: SpatialWorkspace,
    /// Zero load torques (n).
    zeros: Vec<f64>,
    /// The longest RK4 sub-step (s) and the integrator's stages.
    dt_max: f64,
    rk4: Rk4,
}

impl ArmModel {
    fn new(arm: &NominalArm, joints: &[NominalJoint]) -> Self {
        let mut robot = arm.robot().clone();
        for (d, j) in robot.drives.iter_mut().zip(joints) {
            d.k = j.k;
            d.j = j.j;
            d.b = j.b;
            d.fv = j.fv;
            d.fc = 0.0;
        }
        let n = joints.len();
        let w_max = joints
            .iter()
            .map(|j| (j.k * (1.0 / j.inertia + 1.0 / j.j)).sqrt())
            .fold(0.0, f64::max);
        Self {
            robot,
            ws: SpatialWorkspace::new(n),
            zeros: vec![0.0; n],
            dt_max: ARM_SUBSTEP_PHASE / w_max,
            rk4: Rk4::new(4 * n),
        }
    }

    /// `x` (4n) over `dt` under the held torques `u`: classical RK4 in
    /// sub-steps of at most `dt_max`.
    fn advance(&mut self, x: &mut [f64], u: &[f64], dt: f64) {
        let steps = (dt / self.dt_max).ceil().max(1.0);
        let h = dt / steps;
        let ArmModel {
            robot,
            ws,
            zeros,
            rk4,
            ..
        } = self;
        let inp = Inputs {
            u,
            tau_l: zeros,
            tau_e: zeros,
        };
        for _ in 0..steps as usize {
            rk4.step_with(x, h, |x, dx| spatial_derivatives(robot, ws, x, &inp, dx));
        }
    }
}

/// One joint's transition over one step of the size it was derived for.
#[derive(Debug, Clone)]
struct JointStep {
    joint: NominalJoint,
    /// Rows 0..4 of `exp(A h)` (the held torques stay constant).
    phi: M6,
}

/// The nominal predictor: joint by joint, or on the arm's coupled model.
#[derive(Debug, Clone)]
pub struct NominalPredictor {
    joints: Vec<JointStep>,
    /// The step `phi` is derived for (NaN: none yet).
    h: f64,
    /// The arm's coupled model ([`Self::advance_all`]; `None`: joint by joint).
    arm: Option<ArmModel>,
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
            arm: None,
        }
    }

    /// The predictor on `arm`'s coupled links with the drives of `joints`
    /// ([`Self::advance_all`]; [`Self::advance`] stays per joint).
    pub fn with_arm(joints: &[NominalJoint], arm: &NominalArm) -> Self {
        Self {
            arm: Some(ArmModel::new(arm, joints)),
            ..Self::new(joints)
        }
    }

    /// Advances the state `x` (4n: blocks of q, q', qf, qf') over `dt` under
    /// the held motor torques `u` (n): on the arm's coupled model when the
    /// predictor has one, else joint by joint ([`Self::advance`]).
    pub fn advance_all(&mut self, x: &mut [f64], u: &[f64], dt: f64) {
        if let Some(arm) = &mut self.arm {
            arm.advance(x, u, dt);
            return;
        }
        let n = self.joints.len();
        for (i, &ui) in u.iter().enumerate() {
            let mut xi = [0.0; 4];
            for m in 0..4 {
                xi[m] = x[m * n + i];
            }
            self.advance(i, &mut xi, ui, dt);
            for m in 0..4 {
                x[m * n + i] = xi[m];
            }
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

    /// On the two-link arm the coupled prediction is the planar plant's own
    /// closed-form equations (`flexjoint_dynamics::derivatives`, integrated
    /// here by 5 000 RK4 steps), more than 100x closer than the per-joint one.
    #[test]
    fn on_an_arm_the_coupled_prediction_is_the_planar_two_link_plants() {
        use flexjoint_dynamics::spatial::spatial_mass_matrix;
        use flexjoint_dynamics::Robot;
        let planar = Robot::two_link_preset();
        let arm = NominalArm::new(SpatialRobot::from_planar(&planar)).unwrap();
        let m = spatial_mass_matrix(arm.robot(), &[0.0, 0.0]);
        let joints: Vec<NominalJoint> = (planar.links.iter().enumerate())
            .map(|(i, l)| NominalJoint::on_drive_of(l, m[(i, i)]))
            .collect();
        // Moving, the springs carrying a few N m.
        let x0 = [0.4, -0.3, 1.2, -0.8, 0.42, -0.31, 1.21, -0.82];
        let u = [3.0, -1.5];
        let mut ws = flexjoint_dynamics::Workspace::new(2);
        let zero = [0.0; 2];
        let inp = Inputs {
            u: &u,
            tau_l: &zero,
            tau_e: &zero,
        };
        let mut rate = |x: &[f64; 8]| {
            let mut dx = [0.0; 8];
            flexjoint_dynamics::derivatives(&planar, &mut ws, x, &inp, &mut dx);
            dx
        };
        for dt in [1e-3, 2e-3, 5e-3] {
            let steps = 5_000;
            let h = dt / steps as f64;
            let mut want = x0;
            for _ in 0..steps {
                let k1 = rate(&want);
                let k2 = rate(&std::array::from_fn(|m| want[m] + h / 2.0 * k1[m]));
                let k3 = rate(&std::array::from_fn(|m| want[m] + h / 2.0 * k2[m]));
                let k4 = rate(&std::array::from_fn(|m| want[m] + h * k3[m]));
                for m in 0..8 {
                    want[m] += h / 6.0 * (k1[m] + 2.0 * k2[m] + 2.0 * k3[m] + k4[m]);
                }
            }
            // The largest error of the angles (q, qf) and of the rates.
            let error = |p: &mut NominalPredictor| {
                let mut x = x0;
                p.advance_all(&mut x, &u, dt);
                let e = |blocks: [usize; 2]| {
                    (blocks.iter().flat_map(|b| [2 * b, 2 * b + 1]))
                        .map(|m| (x[m] - want[m]).abs())
                        .fold(0.0, f64::max)
                };
                (e([0, 2]), e([1, 3]))
            };
            let coupled = error(&mut NominalPredictor::with_arm(&joints, &arm));
            let mut per_joint = NominalPredictor::new(&joints);
            per_joint.set_step(dt);
            let per_joint = error(&mut per_joint);
            assert!(
                coupled.0 < 1e-6 && coupled.1 < 1e-4,
                "dt = {dt}: coupled {coupled:?}"
            );
            assert!(
                per_joint.0 > 100.0 * coupled.0 && per_joint.1 > 100.0 * coupled.1,
                "dt = {dt}: per joint {per_joint:?}, coupled {coupled:?}"
            );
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
