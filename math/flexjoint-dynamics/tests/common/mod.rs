//! Shared helpers for the integration tests: the workspace's deterministic
//! generator, random robots / states and an RK4 run.
#![allow(dead_code)]

use flexjoint_dynamics::spatial::algebra::Transform;
use flexjoint_dynamics::spatial::{
    spatial_derivatives, Drive, Inertial, InputSeeds, Payload, SpatialJoint, SpatialRobot,
    SpatialWorkspace,
};
use flexjoint_dynamics::{Inputs, Link, Rk4, Robot, Workspace};
use nalgebra::{DMatrix, DVector, Rotation3, Vector3};

/// SplitMix64 of `flexjoint-rng` (the workspace's one generator):
/// deterministic, good enough for test sampling (`range`, `vec`).
pub use flexjoint_rng::SplitMix64 as Rng;

/// A random valid robot with n links (all parameters non-trivial, Coulomb on).
pub fn random_robot(rng: &mut Rng, n: usize) -> Robot {
    let links = (0..n)
        .map(|_| {
            let l = rng.range(0.1, 0.6);
            let m = rng.range(0.3, 3.0);
            Link {
                m,
                l,
                lc: rng.range(0.0, 1.0) * l,
                inertia: m * l * l * rng.range(0.02, 0.2),
                k: rng.range(20.0, 300.0),
                j: rng.range(0.1, 2.0),
                b: rng.range(0.1, 2.0),
                fv: rng.range(0.1, 2.0),
                fc: rng.range(0.0, 0.5),
            }
        })
        .collect();
    Robot {
        links,
        g: rng.range(5.0, 12.0),
        coulomb_velocity: rng.range(0.01, 0.5),
    }
}

/// A random state x = [q, dq, qf, dqf] of length 4n (qf near q, as springs are stiff).
pub fn random_state(rng: &mut Rng, n: usize) -> Vec<f64> {
    let q = rng.vec(n, -3.0, 3.0);
    let dq = rng.vec(n, -2.0, 2.0);
    let qf: Vec<f64> = q.iter().map(|v| v + rng.range(-0.3, 0.3)).collect();
    let dqf = rng.vec(n, -2.0, 2.0);
    [q, dq, qf, dqf].concat()
}

/// Random inputs (u, tau_L, tau_E), each of length n.
pub fn random_inputs(rng: &mut Rng, n: usize) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    (
        rng.vec(n, -5.0, 5.0),
        rng.vec(n, -1.0, 1.0),
        rng.vec(n, -1.0, 1.0),
    )
}

/// A random direction of the states and the inputs, every entry in
/// [-1, 1]: (x of length 4n, then u, tau_L, tau_E of length n).
pub fn random_direction(rng: &mut Rng, n: usize) -> (Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>) {
    (
        rng.vec(4 * n, -1.0, 1.0),
        rng.vec(n, -1.0, 1.0),
        rng.vec(n, -1.0, 1.0),
        rng.vec(n, -1.0, 1.0),
    )
}

/// The central difference `(f(h) - f(-h)) / 2h` of a vector-valued `f`,
/// entry by entry.
pub fn central_difference(h: f64, f: impl Fn(f64) -> Vec<f64>) -> Vec<f64> {
    let (p, m) = (f(h), f(-h));
    p.iter().zip(&m).map(|(a, b)| (a - b) / (2.0 * h)).collect()
}

/// The spatial model's right-hand side at `x + t sx` with the inputs moved
/// to `inp + t seed`: what the directional derivative along `(sx; seed)`
/// is checked against by differences in `t`.
pub fn spatial_derivatives_along(
    robot: &SpatialRobot,
    ws: &mut SpatialWorkspace,
    x: &[f64],
    sx: &[f64],
    inp: &Inputs,
    seed: &InputSeeds,
    t: f64,
) -> Vec<f64> {
    let shift =
        |v: &[f64], s: &[f64]| -> Vec<f64> { v.iter().zip(s).map(|(a, b)| a + t * b).collect() };
    let xs = shift(x, sx);
    let (u, tau_l, tau_e) = (
        shift(inp.u, seed.u),
        shift(inp.tau_l, seed.tau_l),
        shift(inp.tau_e, seed.tau_e),
    );
    let shifted = Inputs {
        u: &u,
        tau_l: &tau_l,
        tau_e: &tau_e,
    };
    let mut dx = vec![0.0; x.len()];
    spatial_derivatives(robot, ws, &xs, &shifted, &mut dx);
    dx
}

/// Max |a - b| / max(1, |b|) over entries.
pub fn rel_err(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len());
    let scale = b.iter().fold(1.0f64, |s, v| s.max(v.abs()));
    a.iter()
        .zip(b)
        .fold(0.0f64, |e, (x, y)| e.max((x - y).abs()))
        / scale
}

pub fn mat_rel_err(a: &DMatrix<f64>, b: &DMatrix<f64>) -> f64 {
    rel_err(a.as_slice(), b.as_slice())
}

pub fn dv(v: &[f64]) -> DVector<f64> {
    DVector::from_column_slice(v)
}

/// `steps` RK4 steps of `h` from `x0` with the motor torques `u` and no
/// external torques; `each` sees the state after every step. Returns the last state.
pub fn integrate(
    robot: &Robot,
    x0: &[f64],
    u: &[f64],
    h: f64,
    steps: usize,
    mut each: impl FnMut(&[f64]),
) -> Vec<f64> {
    let n = robot.n();
    let mut ws = Workspace::new(n);
    let mut rk = Rk4::new(4 * n);
    let z = vec![0.0; n];
    let inp = Inputs {
        u,
        tau_l: &z,
        tau_e: &z,
    };
    let mut x = x0.to_vec();
    for _ in 0..steps {
        rk.step(robot, &mut ws, &mut x, &inp, h);
        each(&x);
    }
    x
}

/// A random rotation matrix (row-major).
pub fn rotation(rng: &mut Rng) -> [[f64; 3]; 3] {
    let r = Rotation3::from_euler_angles(
        rng.range(-3.0, 3.0),
        rng.range(-1.5, 1.5),
        rng.range(-3.0, 3.0),
    );
    let m = r.matrix();
    [
        [m[(0, 0)], m[(0, 1)], m[(0, 2)]],
        [m[(1, 0)], m[(1, 1)], m[(1, 2)]],
        [m[(2, 0)], m[(2, 1)], m[(2, 2)]],
    ]
}

/// A random arm: random joint frames (rotation and offset), unit axes in
/// random directions, random masses, centres of mass and full inertia
/// tensors (principal moments satisfying the triangle inequality, rotated).
pub fn random_arm(rng: &mut Rng, n: usize) -> SpatialRobot {
    let mut joints = Vec::new();
    let mut links = Vec::new();
    let mut drives = Vec::new();
    for i in 0..n {
        let a = Vector3::new(
            rng.range(-1.0, 1.0),
            rng.range(-1.0, 1.0),
            rng.range(-1.0, 1.0),
        )
        .normalize();
        joints.push(SpatialJoint {
            name: format!("j{i}"),
            link: format!("l{i}"),
            tree: Transform {
                e: rotation(rng),
                r: [
                    rng.range(-0.3, 0.3),
                    rng.range(-0.3, 0.3),
                    rng.range(-0.3, 0.3),
                ],
            },
            axis: [a[0], a[1], a[2]],
        });
        let p = [rng.range(0.01, 0.1), rng.range(0.01, 0.1)];
        let p3 = rng.range((p[0] - p[1]).abs(), p[0] + p[1]);
        let r = nalgebra::Matrix3::from_row_slice(&rotation(rng).concat());
        let t = r * nalgebra::Matrix3::from_diagonal(&Vector3::new(p[0], p[1], p3)) * r.transpose();
        links.push(Inertial {
            m: rng.range(0.5, 4.0),
            com: [
                rng.range(-0.2, 0.2),
                rng.range(-0.2, 0.2),
                rng.range(-0.2, 0.2),
            ],
            inertia: [
                t[(0, 0)],
                t[(0, 1)],
                t[(0, 2)],
                t[(1, 1)],
                t[(1, 2)],
                t[(2, 2)],
            ],
        });
        drives.push(Drive {
            k: rng.range(100.0, 5000.0),
            j: rng.range(0.1, 2.0),
            b: rng.range(0.0, 5.0),
            fv: rng.range(0.0, 2.0),
            fc: rng.range(0.0, 1.0),
        });
    }
    SpatialRobot {
        joints,
        links,
        drives,
        payload: Payload {
            m: rng.range(0.0, 2.0),
            com: [rng.range(-0.1, 0.1), 0.0, rng.range(0.0, 0.2)],
        },
        g: 9.81,
        coulomb_velocity: 0.05,
    }
}
