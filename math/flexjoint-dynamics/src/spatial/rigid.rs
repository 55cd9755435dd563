//! The separate terms of the spatial arm's link-side equation: the
//! composite-rigid-body algorithm for `M(q)`, recursive Newton-Euler for
//! `M q'' + C q' + G`, and the stored energy from world-frame kinematics.
//! They allocate and serve as cross-checks and for controller design.

use super::algebra::{add3, mat_t_vec3, Force, Motion, Scalar, Transform};
use super::model::{joint_transform, SpatialRobot};
use crate::scalar::Jet2;
use nalgebra::{DMatrix, DVector};

fn transforms(robot: &SpatialRobot, q: &[f64]) -> Vec<Transform<f64>> {
    assert_eq!(q.len(), robot.n(), "q must have length n");
    robot
        .joints
        .iter()
        .zip(q)
        .map(|(j, &qi)| joint_transform(j, qi))
        .collect()
}

fn axis(robot: &SpatialRobot, i: usize) -> Motion<f64> {
    Motion {
        w: robot.joints[i].axis,
        v: [0.0; 3],
    }
}

/// Link-side mass matrix `M(q)` by the composite-rigid-body algorithm.
pub fn spatial_mass_matrix(robot: &SpatialRobot, q: &[f64]) -> DMatrix<f64> {
    let n = robot.n();
    let xup = transforms(robot, q);
    // Composite inertias I^c_i = I_i + sum of the children's, tip to base.
    let mut ic: Vec<_> = (0..n).map(|i| robot.body_inertia::<f64>(i)).collect();
    for i in (1..n).rev() {
        let to_parent = ic[i].transform_to_parent(&xup[i]);
        ic[i - 1] = ic[i - 1].add(&to_parent);
    }
    let mut h = DMatrix::zeros(n, n);
    for i in 0..n {
        // F = I^c_i S_i, carried to each ancestor j: H_ij = S_j^T F.
        let mut f = ic[i].mul_motion(&axis(robot, i));
        h[(i, i)] = axis(robot, i).dot(&f);
        for j in (0..i).rev() {
            f = xup[j + 1].transpose_force(&f);
            let hij = axis(robot, j).dot(&f);
            h[(i, j)] = hij;
            h[(j, i)] = hij;
        }
    }
    h
}

/// Rigid-body inverse dynamics `M(q) q'' + C(q,q') q' + G(q)` by recursive
/// Newton-Euler (no friction, no springs).
pub fn spatial_rnea(robot: &SpatialRobot, q: &[f64], dq: &[f64], ddq: &[f64]) -> DVector<f64> {
    let n = robot.n();
    assert!(
        q.len() == n && dq.len() == n && ddq.len() == n,
        "q, dq, ddq must have length n"
    );
    DVector::from_vec(rnea(robot, q, dq, ddq))
}

/// The link torques `tau = M(q) q'' + C(q,q') q' + G(q)` along a path and
/// their first two time derivatives, exact: `path[i]` is joint i's
/// `[q, q', q'', q''', q'''']`, `tau[i]` receives `[tau_i, tau_i', tau_i'']`.
/// Recursive Newton-Euler run on second-order Taylor series (the angles as
/// `[q, q', q'']`, the rates as `[q', q'', q''']`, the accelerations as
/// `[q'', q''', q'''']`): what the flat point of a flexible-joint arm needs
/// (`qf = q + K^-1 tau` and its first two rates).
pub fn spatial_rnea_along_path(robot: &SpatialRobot, path: &[[f64; 5]], tau: &mut [[f64; 3]]) {
    let n = robot.n();
    assert!(
        path.len() == n && tau.len() == n,
        "path and tau must have length n"
    );
    let jet = |k: usize| -> Vec<Jet2> {
        path.iter()
            .map(|d| Jet2([d[k], d[k + 1], d[k + 2]]))
            .collect()
    };
    let out = rnea(robot, &jet(0), &jet(1), &jet(2));
    for (t, o) in tau.iter_mut().zip(out) {
        *t = o.0;
    }
}

/// Recursive Newton-Euler on any scalar: forward pass of link velocities
/// `v_i = X_i v_{i-1} + S_i q_i'` and accelerations (gravity as the base's
/// upward acceleration), body forces `f_i = I_i a_i + v_i x* I_i v_i`, then
/// the backward pass `tau_i = S_i . f_i`, `f_{i-1} += X_i^T f_i`.
fn rnea<T: Scalar>(robot: &SpatialRobot, q: &[T], dq: &[T], ddq: &[T]) -> Vec<T> {
    let n = robot.n();
    let zero = T::cst(0.0);
    let axis = |i: usize| Motion {
        w: robot.joints[i].axis.map(T::cst),
        v: [zero; 3],
    };
    let mut v = Motion::<T>::zero();
    let mut a = Motion {
        w: [zero; 3],
        v: [zero, zero, T::cst(robot.g)],
    };
    let mut xup = Vec::with_capacity(n);
    let mut f: Vec<Force<T>> = Vec::with_capacity(n);
    for (i, joint) in robot.joints.iter().enumerate() {
        let x = joint_transform(joint, q[i]);
        let s = axis(i);
        v = x.apply_motion(&v).add(&s.scale(dq[i]));
        a = x
            .apply_motion(&a)
            .add(&s.scale(ddq[i]))
            .add(&v.crm(&s.scale(dq[i])));
        let inertia = robot.body_inertia::<T>(i);
        f.push(inertia.mul_motion(&a).add(&v.crf(&inertia.mul_motion(&v))));
        xup.push(x);
    }
    let mut tau = vec![zero; n];
    for i in (0..n).rev() {
        tau[i] = axis(i).dot(&f[i]);
        if i > 0 {
            let fp = xup[i].transpose_force(&f[i]);
            f[i - 1] = f[i - 1].add(&fp);
        }
    }
    tau
}

/// Gravity torques `G(q)`.
pub fn spatial_gravity(robot: &SpatialRobot, q: &[f64]) -> DVector<f64> {
    let z = vec![0.0; robot.n()];
    spatial_rnea(robot, q, &z, &z)
}

/// Energy of state `x = [q, q', qf, qf']`: link kinetic `sum 1/2 v_i . I_i v_i`,
/// motor kinetic, spring, and the gravity potential `sum m g z_com` of the
/// links' centres of mass in the base frame (payload included).
pub fn spatial_energy(robot: &SpatialRobot, x: &[f64]) -> crate::Energy {
    let n = robot.n();
    assert_eq!(x.len(), 4 * n, "x must have length 4n");
    let (q, rest) = x.split_at(n);
    let (dq, rest) = rest.split_at(n);
    let (qf, dqf) = rest.split_at(n);
    let xup = transforms(robot, q);
    let mut e = crate::Energy {
        link_kinetic: 0.0,
        motor_kinetic: 0.0,
        spring: 0.0,
        gravity: 0.0,
    };
    let mut v = Motion::zero();
    let mut x0 = Transform::identity();
    for i in 0..n {
        v = xup[i].apply_motion(&v).add(&axis(robot, i).scale(dq[i]));
        let inertia = robot.body_inertia::<f64>(i);
        e.link_kinetic += 0.5 * v.dot(&inertia.mul_motion(&v));
        x0 = xup[i].compose(&x0);
        // A point p of link i (link coordinates) is at x0.r + E^T p in the base.
        let height = |p: [f64; 3]| add3(x0.r, mat_t_vec3(&x0.e, p))[2];
        let l = &robot.links[i];
        e.gravity += l.m * robot.g * height(l.com);
        if i + 1 == n {
            e.gravity += robot.payload.m * robot.g * height(robot.payload.com);
        }
        let d = &robot.drives[i];
        e.motor_kinetic += 0.5 * d.j * dqf[i] * dqf[i];
        e.spring += 0.5 * d.k * (qf[i] - q[i]) * (qf[i] - q[i]);
    }
    e
}
