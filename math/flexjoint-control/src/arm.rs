//! The nominal arm: the coupled rigid-body model of the links a controller
//! may carry (the robot file's links, joints and payload), for the reference
//! feedforward of a multi-joint robot.
//!
//! Each joint's [`NominalJoint`] sees its link alone (an inertia and a
//! gravity stiffness at the design pose); on an arm the links push on each
//! other, and the per-joint flat point leaves those torques to the feedback.
//! The arm's flat point carries them: along the reference `q_d(t)` the springs
//! carry the link torques `tau = M(q_d) q_d'' + C(q_d, q_d') q_d' + G(q_d) +
//! Fv q_d'`, so the motor angles are `qf = q_d + K^-1 tau` and the motors'
//! inputs `u = J qf'' + B qf' + tau`, with `tau`'s first two rates exact
//! (recursive Newton-Euler on second-order Taylor series,
//! [`spatial_rnea_along_path`]). The drives (`K`, `J`, `B`, `Fv`) are the
//! controller's nominal joints', so the feedforward and the law's own slow and
//! fast models agree.

use crate::start::NominalJoint;
use crate::ParamError;
use flexjoint_dynamics::spatial::{spatial_rnea_along_path, SpatialRobot};

/// The links of the arm a controller is designed for (constants only).
#[derive(Debug, Clone, PartialEq)]
pub struct NominalArm {
    robot: SpatialRobot,
}

impl NominalArm {
    /// The arm of `robot` (its links, joints, payload and gravity; its drives
    /// are not used), checked as the plant checks it.
    pub fn new(robot: SpatialRobot) -> Result<Self, ParamError> {
        robot.validate()?;
        Ok(Self { robot })
    }

    /// Number of joints.
    pub fn n(&self) -> usize {
        self.robot.n()
    }

    /// The rigid-body model.
    pub fn robot(&self) -> &SpatialRobot {
        &self.robot
    }

    /// The inputs `u` and states `x = [q, q', qf, qf']` (joint-major blocks of
    /// n) that keep the arm's links exactly on a path whose joint i has
    /// derivatives `path[i] = [q, q', q'', q''', q'''']`, with the drives of
    /// `joints`; `tau` is scratch for the link torques and their rates.
    pub fn flat_point(
        &self,
        joints: &[NominalJoint],
        path: &[[f64; 5]],
        tau: &mut [[f64; 3]],
        u: &mut [f64],
        x: &mut [f64],
    ) {
        let n = self.n();
        spatial_rnea_along_path(&self.robot, path, tau);
        for (i, (joint, d)) in joints.iter().zip(path).enumerate() {
            let [q, dq, ddq, d3q, _] = *d;
            let [t0, t1, t2] = tau[i];
            let tau_l = t0 + joint.fv * dq;
            let dtau_l = t1 + joint.fv * ddq;
            let ddtau_l = t2 + joint.fv * d3q;
            let dqf = dq + dtau_l / joint.k;
            let ddqf = ddq + ddtau_l / joint.k;
            u[i] = joint.j * ddqf + joint.b * dqf + tau_l;
            x[i] = q;
            x[n + i] = dq;
            x[2 * n + i] = q + tau_l / joint.k;
            x[3 * n + i] = dqf;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use flexjoint_dynamics::spatial::spatial_mass_matrix;
    use flexjoint_dynamics::Robot;

    /// On a single planar link the arm's flat point is the nominal joint's
    /// (`I = I_c + m lc^2`, `Mgl = m g lc` about the joint).
    #[test]
    fn one_link_arm_is_the_nominal_joint() {
        let mut planar = Robot::two_link_preset();
        planar.links.truncate(1);
        let link = planar.links[0];
        let arm = NominalArm::new(SpatialRobot::from_planar(&planar)).unwrap();
        let joint = NominalJoint {
            inertia: link.inertia + link.m * link.lc * link.lc,
            j: 1.3,
            k: 250.0,
            mgl: link.m * planar.g * link.lc,
            fv: 0.7,
            b: 0.4,
        };
        let path = [[0.4, -1.1, 2.3, 0.8, -5.0]];
        let (mut u, mut x, mut tau) = ([0.0], [0.0; 4], [[0.0; 3]]);
        arm.flat_point(&[joint], &path, &mut tau, &mut u, &mut x);
        let (u1, x1) = joint.flat_point(&path[0]);
        assert!(
            (u[0] - u1).abs() < 1e-12 * u1.abs().max(1.0),
            "{} vs {u1}",
            u[0]
        );
        for k in 0..4 {
            assert!(
                (x[k] - x1[k]).abs() < 1e-12,
                "x[{k}]: {} vs {}",
                x[k],
                x1[k]
            );
        }
    }

    /// Integrating the two-link flexible arm (the plant's own equations,
    /// `flexjoint_dynamics::derivatives`, RK4) from the flat point under its
    /// input keeps the links on the path: the flat point is the exact inverse
    /// of the coupled plant, where each joint's own point is not.
    #[test]
    fn the_arm_flat_point_holds_the_two_link_arm_on_its_path() {
        let planar = Robot::two_link_preset();
        let arm = NominalArm::new(SpatialRobot::from_planar(&planar)).unwrap();
        let joints: Vec<NominalJoint> = planar
            .links
            .iter()
            .map(|l| NominalJoint::on_drive_of(l, 0.1))
            .collect();
        let (a, w): ([f64; 2], [f64; 2]) = ([0.5, 0.3], [1.0, 2.0]);
        let path_at = |t: f64| -> Vec<[f64; 5]> {
            (0..2)
                .map(|i| {
                    std::array::from_fn(|k| {
                        a[i] * w[i].powi(k as i32)
                            * (w[i] * t + k as f64 * std::f64::consts::FRAC_PI_2).sin()
                    })
                })
                .collect()
        };
        let (mut u, mut x, mut tau) = ([0.0; 2], [0.0; 8], [[0.0; 3]; 2]);
        arm.flat_point(&joints, &path_at(0.0), &mut tau, &mut u, &mut x);
        let mut ws = flexjoint_dynamics::Workspace::new(2);
        let mut state = x;
        let h = 1e-4;
        let mut worst = 0.0f64;
        let input = |t: f64, u: &mut [f64; 2], x: &mut [f64; 8], tau: &mut [[f64; 3]; 2]| {
            arm.flat_point(&joints, &path_at(t), tau, u, x);
        };
        let mut rate = |s: &[f64; 8], u: &[f64; 2]| {
            let zero = [0.0; 2];
            let inp = flexjoint_dynamics::Inputs {
                u,
                tau_l: &zero,
                tau_e: &zero,
            };
            let mut dx = [0.0; 8];
            flexjoint_dynamics::derivatives(&planar, &mut ws, s, &inp, &mut dx);
            dx
        };
        for k in 0..10_000 {
            let t = k as f64 * h;
            // RK4 with the input of each stage's time.
            let (mut u0, mut u1, mut u2) = ([0.0; 2], [0.0; 2], [0.0; 2]);
            let mut scratch = [0.0; 8];
            input(t, &mut u0, &mut scratch, &mut tau);
            input(t + h / 2.0, &mut u1, &mut scratch, &mut tau);
            input(t + h, &mut u2, &mut scratch, &mut tau);
            let k1 = rate(&state, &u0);
            let s2: [f64; 8] = std::array::from_fn(|m| state[m] + h / 2.0 * k1[m]);
            let k2 = rate(&s2, &u1);
            let s3: [f64; 8] = std::array::from_fn(|m| state[m] + h / 2.0 * k2[m]);
            let k3 = rate(&s3, &u1);
            let s4: [f64; 8] = std::array::from_fn(|m| state[m] + h * k3[m]);
            let k4 = rate(&s4, &u2);
            for m in 0..8 {
                state[m] += h / 6.0 * (k1[m] + 2.0 * k2[m] + 2.0 * k3[m] + k4[m]);
            }
            let p = path_at(t + h);
            worst = worst.max((state[0] - p[0][0]).abs().max((state[1] - p[1][0]).abs()));
        }
        assert!(worst < 1e-6, "the arm left the path by {worst:.2e} rad");
        // The coupling is not small: M's off-diagonal term against M_22.
        let m = spatial_mass_matrix(arm.robot(), &[0.0, 0.0]);
        assert!(m[(0, 1)] > 0.5 * m[(1, 1)]);
    }
}
