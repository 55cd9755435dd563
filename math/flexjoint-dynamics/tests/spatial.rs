//! The spatial articulated-body algorithm against independent derivations:
//! CRBA + Cholesky, RNEA, energy conservation, the planar chain as a special
//! case, central differences for the directional derivative; and the URDF
//! loader's merging and refusals.

mod common;

use common::{random_arm, Rng};
use flexjoint_dynamics::spatial::{
    arm_from_urdf, spatial_derivatives, spatial_directional_derivative, spatial_energy,
    spatial_mass_matrix, spatial_rnea, spatial_rnea_along_path, InputSeeds, SpatialRobot,
    SpatialWorkspace,
};
use flexjoint_dynamics::{derivatives, Inputs, Robot, Workspace};
use nalgebra::DVector;

fn random_state(rng: &mut Rng, n: usize) -> (Vec<f64>, [Vec<f64>; 3]) {
    let x = rng.vec(4 * n, -2.0, 2.0);
    let inp = [
        rng.vec(n, -20.0, 20.0),
        rng.vec(n, -5.0, 5.0),
        rng.vec(n, -5.0, 5.0),
    ];
    (x, inp)
}

fn rel(a: f64, b: f64, scale: f64) -> f64 {
    (a - b).abs() / scale.max(1.0)
}

/// q'' of ABA solves M(q) q'' = tau - C q' - G with M from CRBA (Cholesky),
/// C q' + G from RNEA; and RNEA(q, q', q'') gives the joint torque back.
#[test]
fn aba_matches_crba_cholesky_and_rnea_on_random_arms() {
    let mut rng = Rng::new(11);
    for trial in 0..40 {
        let n = 1 + trial % 9;
        let robot = random_arm(&mut rng, n);
        robot.validate().unwrap();
        let mut ws = SpatialWorkspace::new(n);
        let (x, [u, tl, te]) = random_state(&mut rng, n);
        let inp = Inputs {
            u: &u,
            tau_l: &tl,
            tau_e: &te,
        };
        let mut dx = vec![0.0; 4 * n];
        spatial_derivatives(&robot, &mut ws, &x, &inp, &mut dx);
        let (q, dq, qf) = (&x[..n], &x[n..2 * n], &x[2 * n..3 * n]);
        let tau: Vec<f64> = (0..n)
            .map(|i| {
                let d = &robot.drives[i];
                d.k * (qf[i] - q[i])
                    - d.fv * dq[i]
                    - d.fc * (dq[i] / robot.coulomb_velocity).tanh()
                    - tl[i]
            })
            .collect();
        let m = spatial_mass_matrix(&robot, q);
        let bias = spatial_rnea(&robot, q, dq, &vec![0.0; n]);
        let rhs = DVector::from_vec(tau.clone()) - bias;
        let qdd = m.cholesky().expect("M(q) positive definite").solve(&rhs);
        let scale = qdd.amax();
        for i in 0..n {
            assert!(
                rel(dx[n + i], qdd[i], scale) < 1e-10,
                "trial {trial} joint {i}: ABA {} vs CRBA {}",
                dx[n + i],
                qdd[i]
            );
        }
        let back = spatial_rnea(&robot, q, dq, &dx[n..2 * n]);
        for i in 0..n {
            assert!(rel(back[i], tau[i], tau[i].abs()) < 1e-9, "trial {trial}");
        }
        // The motor side and the kinematic rows.
        for i in 0..n {
            let d = &robot.drives[i];
            let want = (u[i] - d.b * x[3 * n + i] - d.k * (qf[i] - q[i]) - te[i]) / d.j;
            assert_eq!(dx[3 * n + i], want);
            assert_eq!(dx[i], dq[i]);
            assert_eq!(dx[2 * n + i], x[3 * n + i]);
        }
    }
}

/// M(q) from CRBA is symmetric positive definite and equals the Jacobian of
/// RNEA w.r.t. q'' (columns RNEA(q, 0, e_k) - G(q)).
#[test]
fn crba_is_the_inertia_rnea_sees() {
    let mut rng = Rng::new(5);
    let robot = random_arm(&mut rng, 7);
    let q = rng.vec(7, -3.0, 3.0);
    let m = spatial_mass_matrix(&robot, &q);
    let z = vec![0.0; 7];
    let g = spatial_rnea(&robot, &q, &z, &z);
    for k in 0..7 {
        let mut e = z.clone();
        e[k] = 1.0;
        let col = spatial_rnea(&robot, &q, &z, &e) - &g;
        for i in 0..7 {
            assert!((col[i] - m[(i, k)]).abs() < 1e-12 * m.amax(), "{i} {k}");
            assert_eq!(m[(i, k)], m[(k, i)]);
        }
    }
    assert!(m.cholesky().is_some());
}

/// The link torques' time derivatives along a path (Taylor arithmetic
/// through RNEA) equal central differences in time of RNEA evaluated on the
/// path itself, `q_i(t) = a_i sin(w_i t + p_i)`, on random 7-joint arms.
#[test]
fn rnea_along_a_path_has_the_time_derivatives_of_rnea() {
    let mut rng = Rng::new(11);
    for _ in 0..5 {
        let robot = random_arm(&mut rng, 7);
        let a = rng.vec(7, 0.2, 1.5);
        let w = rng.vec(7, 0.5, 4.0);
        let p = rng.vec(7, -3.0, 3.0);
        let t0 = rng.vec(1, 0.0, 5.0)[0];
        // d^k/dt^k of a sin(w t + p) is a w^k sin(w t + p + k pi/2).
        let derivative = |i: usize, k: usize, t: f64| {
            a[i] * w[i].powi(k as i32)
                * (w[i] * t + p[i] + k as f64 * std::f64::consts::FRAC_PI_2).sin()
        };
        let tau_at = |t: f64| {
            let q: Vec<f64> = (0..7).map(|i| derivative(i, 0, t)).collect();
            let dq: Vec<f64> = (0..7).map(|i| derivative(i, 1, t)).collect();
            let ddq: Vec<f64> = (0..7).map(|i| derivative(i, 2, t)).collect();
            spatial_rnea(&robot, &q, &dq, &ddq)
        };
        let path: Vec<[f64; 5]> = (0..7)
            .map(|i| std::array::from_fn(|k| derivative(i, k, t0)))
            .collect();
        let mut jet = vec![[0.0; 3]; 7];
        spatial_rnea_along_path(&robot, &path, &mut jet);
        // Central differences: truncation h^2/6 of the third and h^2/12 of the
        // fourth derivative, of order 1e-9 of the derivatives' size at
        // h = 1e-4; rounding eps |tau| / h^2, of order 1e-7 of it.
        let h = 1e-4;
        let (lo, mid, hi) = (tau_at(t0 - h), tau_at(t0), tau_at(t0 + h));
        let d1: Vec<f64> = (0..7).map(|i| (hi[i] - lo[i]) / (2.0 * h)).collect();
        let d2: Vec<f64> = (0..7)
            .map(|i| (hi[i] - 2.0 * mid[i] + lo[i]) / (h * h))
            .collect();
        let size = |v: &[f64]| v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        let (s1, s2) = (size(&d1), size(&d2));
        for i in 0..7 {
            assert_eq!(jet[i][0], mid[i], "tau[{i}]");
            let (e1, e2) = ((jet[i][1] - d1[i]).abs(), (jet[i][2] - d2[i]).abs());
            assert!(e1 < 1e-6 * s1, "tau'[{i}]: {} vs {}", jet[i][1], d1[i]);
            assert!(e2 < 1e-5 * s2, "tau''[{i}]: {} vs {}", jet[i][2], d2[i]);
        }
    }
}

/// Without damping, friction and inputs the total energy (link and motor
/// kinetic, springs, gravity from world-frame centres of mass) is conserved
/// by the flow: RK4 at a small step keeps it to 1e-9 relative over 1 s.
#[test]
fn energy_is_conserved_without_damping() {
    let mut rng = Rng::new(3);
    for n in [1, 3, 7] {
        let mut robot = random_arm(&mut rng, n);
        for d in robot.drives.iter_mut() {
            d.b = 0.0;
            d.fv = 0.0;
            d.fc = 0.0;
            d.k = 200.0;
        }
        let mut ws = SpatialWorkspace::new(n);
        let mut x = rng.vec(4 * n, -1.0, 1.0);
        let z = vec![0.0; n];
        let inp = Inputs {
            u: &z,
            tau_l: &z,
            tau_e: &z,
        };
        let e0 = spatial_energy(&robot, &x).total();
        let scale = spatial_energy(&robot, &x);
        let scale = scale.link_kinetic + scale.motor_kinetic + scale.spring + scale.gravity.abs();
        let mut rk4 = flexjoint_dynamics::Rk4::new(4 * n);
        let h = 1e-4;
        for _ in 0..10_000 {
            rk4.step_with(&mut x, h, |x, dx| {
                spatial_derivatives(&robot, &mut ws, x, &inp, dx)
            });
        }
        let e1 = spatial_energy(&robot, &x).total();
        assert!(
            (e1 - e0).abs() < 1e-9 * scale,
            "n = {n}: energy {e0} -> {e1} (scale {scale})"
        );
    }
}

/// The planar chain (joints about z, offsets l along x, gravity in the
/// plane) as a spatial arm gives the planar ABA's derivatives.
#[test]
fn the_planar_chain_is_a_special_case() {
    let mut rng = Rng::new(8);
    for n in 1..=6 {
        let planar = Robot::benchmark_chain(n);
        let spatial = SpatialRobot::from_planar(&planar);
        let (x, [u, tl, te]) = random_state(&mut rng, n);
        let inp = Inputs {
            u: &u,
            tau_l: &tl,
            tau_e: &te,
        };
        let (mut a, mut b) = (vec![0.0; 4 * n], vec![0.0; 4 * n]);
        derivatives(&planar, &mut Workspace::new(n), &x, &inp, &mut a);
        spatial_derivatives(&spatial, &mut SpatialWorkspace::new(n), &x, &inp, &mut b);
        let scale = a.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        for k in 0..4 * n {
            assert!(
                rel(a[k], b[k], scale) < 1e-12,
                "n = {n}, state {k}: {} vs {}",
                a[k],
                b[k]
            );
        }
        let ep = flexjoint_dynamics::energy(&planar, &x).total();
        let es = spatial_energy(&spatial, &x).total();
        assert!((ep - es).abs() < 1e-12 * ep.abs().max(1.0), "{ep} {es}");
    }
}

/// The forward-mode directional derivative equals central differences of
/// the derivatives along random directions of states and inputs.
#[test]
fn directional_derivative_matches_central_differences() {
    let mut rng = Rng::new(21);
    for n in [1, 2, 7] {
        let robot = random_arm(&mut rng, n);
        let mut ws = SpatialWorkspace::new(n);
        let (x, [u, tl, te]) = random_state(&mut rng, n);
        let (sx, su, sl, se) = common::random_direction(&mut rng, n);
        let inp = Inputs {
            u: &u,
            tau_l: &tl,
            tau_e: &te,
        };
        let seed = InputSeeds {
            u: &su,
            tau_l: &sl,
            tau_e: &se,
        };
        let (mut val, mut tan) = (vec![0.0; 4 * n], vec![0.0; 4 * n]);
        spatial_directional_derivative(&robot, &mut ws, &x, &sx, &inp, &seed, &mut val, &mut tan);
        let eval = |t: f64, ws: &mut SpatialWorkspace| {
            common::spatial_derivatives_along(&robot, ws, &x, &sx, &inp, &seed, t)
        };
        let h = 1e-6;
        let (p, m) = (eval(h, &mut ws), eval(-h, &mut ws));
        let f0 = eval(0.0, &mut ws);
        let scale = tan.iter().fold(0.0f64, |a, v| a.max(v.abs()));
        for k in 0..4 * n {
            assert_eq!(val[k], f0[k]);
            let fd = (p[k] - m[k]) / (2.0 * h);
            assert!(
                (fd - tan[k]).abs() < 1e-6 * scale.max(1.0),
                "n = {n}, state {k}: AD {} vs FD {fd}",
                tan[k]
            );
        }
    }
}

const CHAIN: &str = r#"<robot name="t">
  <link name="base"/>
  <link name="a"><inertial><origin xyz="0 0 0.1" rpy="0.3 0 0"/><mass value="2"/>
    <inertia ixx="0.02" ixy="0" ixz="0" iyy="0.03" iyz="0" izz="0.04"/></inertial></link>
  <link name="b"><inertial><origin xyz="0.1 0 0" rpy="0 0 0"/><mass value="1"/>
    <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <link name="flange"><inertial><origin xyz="0 0 0.02" rpy="0 0 0"/><mass value="0.5"/>
    <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial></link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="a"/>
    <origin xyz="0 0 0.3" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-2" upper="2" effort="10" velocity="1"/></joint>
  <joint name="j2" type="continuous"><parent link="a"/><child link="b"/>
    <origin xyz="0 0.1 0.2" rpy="1.5707963267948966 0 0"/><axis xyz="0 0 1"/></joint>
  <joint name="j3" type="fixed"><parent link="b"/><child link="flange"/>
    <origin xyz="0.2 0 0" rpy="0 0.4 0"/></joint>
</robot>"#;

#[test]
fn urdf_chain_merges_fixed_links_into_their_parent() {
    let arm = arm_from_urdf(CHAIN).unwrap();
    assert_eq!(arm.joints.len(), 2);
    assert_eq!(arm.base, "base");
    assert_eq!(arm.joints[1].name, "j2");
    // Link b with the flange merged: mass 1.5, COM between (0.1, 0, 0) and
    // the flange's COM at (0.2, 0, 0) + Ry(0.4) (0, 0, 0.02).
    let b = arm.links[1];
    assert!((b.m - 1.5).abs() < 1e-15);
    let fc = [0.2 + 0.4f64.sin() * 0.02, 0.0, 0.4f64.cos() * 0.02];
    for k in 0..3 {
        let want = ([0.1, 0.0, 0.0][k] * 1.0 + fc[k] * 0.5) / 1.5;
        assert!((b.com[k] - want).abs() < 1e-15, "{k}");
    }
    // Link a's inertia rotated by roll 0.3 about x: Iyy, Izz mix, Ixx stays.
    let a = arm.links[0];
    assert!((a.inertia[0] - 0.02).abs() < 1e-15);
    let (s, c) = 0.3f64.sin_cos();
    assert!((a.inertia[3] - (0.03 * c * c + 0.04 * s * s)).abs() < 1e-15);
    assert!((a.inertia[4] - (0.03 - 0.04) * s * c).abs() < 1e-15);
    // Joint 2's frame: rotated by roll pi/2, at (0, 0.1, 0.2) in a's frame.
    assert_eq!(arm.joints[1].tree.r, [0.0, 0.1, 0.2]);
}

fn refused(text: &str, words: &[&str]) {
    let e = arm_from_urdf(text).expect_err("must be refused");
    for w in words {
        assert!(e.contains(w), "{e:?} lacks {w:?}");
    }
}

#[test]
fn urdf_refusals_name_the_joint_or_link() {
    refused(
        &CHAIN.replace(
            "name=\"j2\" type=\"continuous\"",
            "name=\"j2\" type=\"prismatic\"",
        ),
        &["j2", "prismatic"],
    );
    refused(
        &CHAIN.replace(
            "name=\"j1\" type=\"revolute\"",
            "name=\"j1\" type=\"floating\"",
        ),
        &["j1", "floating"],
    );
    refused(
        &CHAIN.replace("name=\"j3\" type=\"fixed\"", "name=\"j3\" type=\"planar\""),
        &["j3", "planar"],
    );
    // A second child of link a: a branching tree.
    let branch = CHAIN.replace(
        "</robot>",
        r#"<link name="c"/><joint name="j4" type="fixed"><parent link="a"/><child link="c"/></joint></robot>"#,
    );
    refused(&branch, &["link a", "j2", "j4", "serial"]);
    // Not positive definite; triangle inequality violated; massless.
    refused(
        &CHAIN.replace("izz=\"0.04\"", "izz=\"-0.04\""),
        &["link a", "positive definite"],
    );
    refused(
        &CHAIN.replace("izz=\"0.04\"", "izz=\"0.09\""),
        &["link a", "triangle"],
    );
    let massless = CHAIN.replace(
        r#"<inertial><origin xyz="0.1 0 0" rpy="0 0 0"/><mass value="1"/>
    <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>"#,
        "",
    );
    assert_ne!(massless, CHAIN);
    let massless = massless.replace(
        r#"<inertial><origin xyz="0 0 0.02" rpy="0 0 0"/><mass value="0.5"/>
    <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>"#,
        "",
    );
    refused(&massless, &["link b", "j2", "inertial"]);
    refused("<robot name=\"x\"><link name=", &["URDF"]);
    // An attribute in a namespace without a prefix: urdf-rs's XML writer
    // panics on it; the reader refuses it, naming it.
    refused(
        &CHAIN.replace("<limit", "<limit :joint=\"1\" xmlns=\"u\""),
        &[
            "not a valid URDF",
            "attribute joint of <limit>",
            "no prefix declared",
        ],
    );
    // Nesting deep enough to overflow a recursive reader's stack: refused
    // from a scan, before any parse.
    refused(
        &CHAIN.replace("</robot>", &"<a>".repeat(300_000)),
        &["not a valid URDF", "300001 deep", "bound of 100"],
    );
    refused(
        &CHAIN.replace("axis xyz=\"0 0 1\"/><limit", "axis xyz=\"0 0 0\"/><limit"),
        &["j1", "axis"],
    );
}

/// Payload and validation names.
#[test]
fn validation_names_the_fmu_variable() {
    let mut rng = Rng::new(1);
    let mut robot = random_arm(&mut rng, 3);
    robot.links[1].inertia[5] = 10.0;
    let e = robot.validate().unwrap_err();
    assert_eq!(e.fmu_variable(), "Ixx[2]");
    assert!(
        e.reason.contains("l1") && e.reason.contains("triangle"),
        "{}",
        e.reason
    );
    let mut robot = random_arm(&mut rng, 3);
    robot.drives[2].k = 0.0;
    assert_eq!(robot.validate().unwrap_err().fmu_variable(), "K[3]");
    let mut robot = random_arm(&mut rng, 3);
    robot.payload.m = -1.0;
    assert_eq!(robot.validate().unwrap_err().fmu_variable(), "payload_m");
    let mut robot = random_arm(&mut rng, 3);
    robot.links[0].m = f64::NAN;
    assert_eq!(robot.validate().unwrap_err().fmu_variable(), "m[1]");
}
