//! The analytical derivatives of the articulated-body algorithm
//! (`spatial::derivatives`), each step on its own: `M^-1` against CRBA,
//! the RNEA derivatives against central differences of `spatial_rnea`, the
//! ABA derivatives and the flexible-joint model's Jacobian against the
//! forward-mode dual-number derivative (`spatial_directional_derivative`)
//! and central differences, on random arms, the planar chain's spatial
//! equivalent, and without allocation.

mod common;

use common::{random_arm, Rng};
use flexjoint_dynamics::spatial::{
    aba_derivatives, mass_matrix_inverse, rnea_derivatives, spatial_derivatives,
    spatial_directional_derivative, spatial_jacobian, spatial_mass_matrix, spatial_rnea,
    AbaDerivatives, DerivativeWorkspace, InputSeeds, SpatialRobot, SpatialWorkspace, StateJacobian,
};
use flexjoint_dynamics::{derivatives, Inputs, Robot, Workspace};

use test_support::counting_alloc::{self, allocations_during};

/// Counts this binary's allocations (`allocations_during`).
#[global_allocator]
static ALLOC: counting_alloc::Counting = counting_alloc::Counting;

const SIZES: [usize; 6] = [1, 2, 3, 5, 7, 9];

/// Max |a - b| / max(1, max |b|).
fn rel(a: &[f64], b: &[f64]) -> f64 {
    common::rel_err(a, b)
}

fn zeros(n: usize) -> Vec<f64> {
    vec![0.0; n]
}

/// Column k of the column-major n x n matrix `m`.
fn col(m: &[f64], n: usize, k: usize) -> &[f64] {
    &m[n * k..n * (k + 1)]
}

/// `M^-1 M = 1` with M from the composite-rigid-body algorithm.
#[test]
fn minverse_inverts_the_crba_mass_matrix() {
    let mut rng = Rng::new(31);
    for n in SIZES {
        for _ in 0..4 {
            let robot = random_arm(&mut rng, n);
            let q = rng.vec(n, -3.0, 3.0);
            let mut ws = DerivativeWorkspace::new(n);
            let mut minv = zeros(n * n);
            mass_matrix_inverse(&robot, &mut ws, &q, &mut minv);
            let m = spatial_mass_matrix(&robot, &q);
            let minv_m = nalgebra::DMatrix::from_column_slice(n, n, &minv) * &m;
            let id = nalgebra::DMatrix::<f64>::identity(n, n);
            let err = common::mat_rel_err(&minv_m, &id);
            assert!(err < 1e-11, "n = {n}: |M^-1 M - 1| = {err:.3e}");
            // Symmetric by construction; the upper and lower triangles
            // come from different recursions' entries.
            for r in 0..n {
                for c in 0..n {
                    assert_eq!(minv[r + n * c], minv[c + n * r]);
                }
            }
        }
    }
}

/// `d tau / d q` and `d tau / d q'` equal central differences of RNEA with
/// `q''` held.
#[test]
fn rnea_derivatives_match_central_differences() {
    let mut rng = Rng::new(32);
    for n in SIZES {
        for _ in 0..3 {
            let robot = random_arm(&mut rng, n);
            let (q, dq, ddq) = (
                rng.vec(n, -3.0, 3.0),
                rng.vec(n, -2.0, 2.0),
                rng.vec(n, -5.0, 5.0),
            );
            let mut ws = DerivativeWorkspace::new(n);
            let (mut dtq, mut dtv) = (zeros(n * n), zeros(n * n));
            rnea_derivatives(&robot, &mut ws, &q, &dq, &ddq, &mut dtq, &mut dtv);
            let h = 1e-6;
            for k in 0..n {
                let shifted = |v: &[f64], s: f64| {
                    let mut w = v.to_vec();
                    w[k] += s;
                    w
                };
                let fd = |p: nalgebra::DVector<f64>, m: nalgebra::DVector<f64>| -> Vec<f64> {
                    ((p - m) / (2.0 * h)).as_slice().to_vec()
                };
                let by_q = fd(
                    spatial_rnea(&robot, &shifted(&q, h), &dq, &ddq),
                    spatial_rnea(&robot, &shifted(&q, -h), &dq, &ddq),
                );
                let by_v = fd(
                    spatial_rnea(&robot, &q, &shifted(&dq, h), &ddq),
                    spatial_rnea(&robot, &q, &shifted(&dq, -h), &ddq),
                );
                let (eq, ev) = (rel(col(&dtq, n, k), &by_q), rel(col(&dtv, n, k), &by_v));
                assert!(eq < 1e-7, "n = {n}, d tau/d q_{k}: {eq:.3e}");
                assert!(ev < 1e-7, "n = {n}, d tau/d q'_{k}: {ev:.3e}");
            }
        }
    }
}

/// Joint torques and seeds of the flexible-joint model that isolate the
/// link side: with `Fv = Fc = 0`, seeding `q_k` and `qf_k` together keeps
/// the spring torque, so the dual-number tangent of `q''` is `d q''/d q_k`;
/// seeding `q'_k` gives `d q''/d q'_k`; seeding `tau_L,k` gives `-M^-1 e_k`.
#[test]
fn aba_derivatives_match_the_dual_number_derivative() {
    let mut rng = Rng::new(33);
    for n in SIZES {
        for _ in 0..3 {
            let mut robot = random_arm(&mut rng, n);
            for d in robot.drives.iter_mut() {
                d.fv = 0.0;
                d.fc = 0.0;
            }
            let x = rng.vec(4 * n, -2.0, 2.0);
            let (u, tl, te) = (rng.vec(n, -9.0, 9.0), rng.vec(n, -3.0, 3.0), zeros(n));
            let inp = Inputs {
                u: &u,
                tau_l: &tl,
                tau_e: &te,
            };
            let (q, dq, qf) = (&x[..n], &x[n..2 * n], &x[2 * n..3 * n]);
            let tau: Vec<f64> = (0..n)
                .map(|i| robot.drives[i].k * (qf[i] - q[i]) - tl[i])
                .collect();
            let mut ws = DerivativeWorkspace::new(n);
            let mut d = AbaDerivatives::new(n);
            aba_derivatives(&robot, &mut ws, q, dq, &tau, &mut d);

            let mut sws = SpatialWorkspace::new(n);
            let mut f = zeros(4 * n);
            spatial_derivatives(&robot, &mut sws, &x, &inp, &mut f);
            let e = rel(&d.ddq, &f[n..2 * n]);
            assert!(e < 1e-12, "n = {n}: q'' {e:.3e}");

            let z = zeros(n);
            for k in 0..n {
                let tangent = |sx: &[f64], sl: &[f64], sws: &mut SpatialWorkspace| {
                    let seed = InputSeeds {
                        u: &z,
                        tau_l: sl,
                        tau_e: &z,
                    };
                    let (mut v, mut t) = (zeros(4 * n), zeros(4 * n));
                    spatial_directional_derivative(
                        &robot, sws, &x, sx, &inp, &seed, &mut v, &mut t,
                    );
                    t[n..2 * n].to_vec()
                };
                let mut sx = zeros(4 * n);
                sx[k] = 1.0;
                sx[2 * n + k] = 1.0;
                let by_q = tangent(&sx, &z, &mut sws);
                let mut sx = zeros(4 * n);
                sx[n + k] = 1.0;
                let by_v = tangent(&sx, &z, &mut sws);
                let mut sl = zeros(n);
                sl[k] = -1.0;
                let by_tau = tangent(&zeros(4 * n), &sl, &mut sws);
                let eq = rel(col(&d.ddq_dq, n, k), &by_q);
                let ev = rel(col(&d.ddq_dv, n, k), &by_v);
                let et = rel(col(&d.minv, n, k), &by_tau);
                assert!(eq < 1e-11, "n = {n}: d q''/d q_{k} {eq:.3e}");
                assert!(ev < 1e-11, "n = {n}: d q''/d q'_{k} {ev:.3e}");
                assert!(et < 1e-11, "n = {n}: M^-1 e_{k} {et:.3e}");
            }
        }
    }
}

/// The directional derivative of the dual numbers along `(sx; s)`.
#[allow(clippy::too_many_arguments)]
fn dual_tangent(
    robot: &SpatialRobot,
    x: &[f64],
    inp: &Inputs,
    sx: &[f64],
    s: &InputSeeds,
) -> Vec<f64> {
    let n = robot.n();
    let (mut v, mut t) = (zeros(4 * n), zeros(4 * n));
    let mut ws = SpatialWorkspace::new(n);
    spatial_directional_derivative(robot, &mut ws, x, sx, inp, s, &mut v, &mut t);
    t
}

/// The whole model's Jacobian (friction, Coulomb smoothing, springs, motor
/// side, payload) along dense random directions and along every unit
/// direction of the 4n states and 3n inputs, against the dual numbers; and
/// along a random direction against central differences.
#[test]
fn state_jacobian_matches_dual_numbers_and_central_differences() {
    let mut rng = Rng::new(34);
    for n in SIZES {
        for _ in 0..3 {
            let robot = random_arm(&mut rng, n);
            let mut x = rng.vec(4 * n, -2.0, 2.0);
            // Some velocities inside the Coulomb smoothing band.
            x[n] = 0.3 * robot.coulomb_velocity;
            let (u, tl, te) = (
                rng.vec(n, -9.0, 9.0),
                rng.vec(n, -3.0, 3.0),
                rng.vec(n, -3.0, 3.0),
            );
            let inp = Inputs {
                u: &u,
                tau_l: &tl,
                tau_e: &te,
            };
            let mut ws = DerivativeWorkspace::new(n);
            let mut jac = StateJacobian::new(n);
            spatial_jacobian(&robot, &mut ws, &x, &inp, &mut jac);
            let mut got = zeros(4 * n);
            let mut check = |sx: &[f64], su: &[f64], sl: &[f64], se: &[f64], what: &str| {
                let s = InputSeeds {
                    u: su,
                    tau_l: sl,
                    tau_e: se,
                };
                jac.apply(sx, &s, &mut got);
                let want = dual_tangent(&robot, &x, &inp, sx, &s);
                let e = rel(&got, &want);
                assert!(e < 1e-11, "n = {n}, {what}: {e:.3e}\n{got:?}\n{want:?}");
                got.clone()
            };
            let (sx, su, sl, se) = common::random_direction(&mut rng, n);
            let dense = check(&sx, &su, &sl, &se, "dense seed");
            for k in 0..7 * n {
                let mut unit = zeros(7 * n);
                unit[k] = 1.0;
                let (a, rest) = unit.split_at(4 * n);
                let (b, rest) = rest.split_at(n);
                let (c, d) = rest.split_at(n);
                check(a, b, c, d, &format!("unit seed {k}"));
            }
            // Central differences of the plant's right-hand side.
            let seed = InputSeeds {
                u: &su,
                tau_l: &sl,
                tau_e: &se,
            };
            let fd = common::central_difference(1e-6, |t| {
                let mut ws = SpatialWorkspace::new(n);
                common::spatial_derivatives_along(&robot, &mut ws, &x, &sx, &inp, &seed, t)
            });
            let e = rel(&dense, &fd);
            assert!(e < 1e-6, "n = {n}: against central differences {e:.3e}");
        }
    }
}

/// The planar chain's spatial equivalent: the Jacobian equals central
/// differences of the planar plant's own `derivatives`.
#[test]
fn the_planar_chains_jacobian_matches_its_own_central_differences() {
    let mut rng = Rng::new(35);
    for n in 1..=6 {
        let mut planar = Robot::benchmark_chain(n);
        planar.links[0].fc = 0.2;
        let spatial = SpatialRobot::from_planar(&planar);
        let x = rng.vec(4 * n, -1.5, 1.5);
        let (u, tl, te) = common::random_inputs(&mut rng, n);
        let inp = Inputs {
            u: &u,
            tau_l: &tl,
            tau_e: &te,
        };
        let mut jac = StateJacobian::new(n);
        spatial_jacobian(
            &spatial,
            &mut DerivativeWorkspace::new(n),
            &x,
            &inp,
            &mut jac,
        );
        for k in 0..4 * n {
            let mut sx = zeros(4 * n);
            sx[k] = 1.0;
            let z = zeros(n);
            let s = InputSeeds {
                u: &z,
                tau_l: &z,
                tau_e: &z,
            };
            let mut got = zeros(4 * n);
            jac.apply(&sx, &s, &mut got);
            let fd = common::central_difference(1e-6, |t| {
                let mut xs = x.clone();
                xs[k] += t;
                let mut dx = zeros(4 * n);
                derivatives(&planar, &mut Workspace::new(n), &xs, &inp, &mut dx);
                dx
            });
            let e = rel(&got, &fd);
            assert!(e < 1e-6, "n = {n}, state {k}: {e:.3e}\n{got:?}\n{fd:?}");
        }
    }
}

#[test]
fn the_jacobian_and_its_application_do_not_allocate() {
    let mut rng = Rng::new(36);
    for n in [1, 7, 32] {
        let robot = random_arm(&mut rng, n);
        let x = rng.vec(4 * n, -1.0, 1.0);
        let (u, z) = (rng.vec(n, -1.0, 1.0), zeros(n));
        let inp = Inputs {
            u: &u,
            tau_l: &z,
            tau_e: &z,
        };
        let seed = InputSeeds {
            u: &u,
            tau_l: &u,
            tau_e: &u,
        };
        let mut ws = DerivativeWorkspace::new(n);
        let mut jac = StateJacobian::new(n);
        let mut t = zeros(4 * n);
        let allocated = allocations_during(|| {
            for _ in 0..10 {
                spatial_jacobian(&robot, &mut ws, &x, &inp, &mut jac);
                jac.apply(&x, &seed, &mut t);
            }
        });
        assert_eq!(allocated, 0, "n = {n}: allocated");
        assert!(t.iter().all(|v| v.is_finite()));
    }
}
