//! The plant adapter keeps the Jacobian of one point (state, inputs,
//! parameters) for every fmi2GetDirectionalDerivative there. Checked here:
//! the columns a master asks for one at a time equal the forward-mode
//! dual-number derivative of the same arm; and the kept Jacobian never
//! answers for a point it was not computed at, whatever changed (a state
//! through fmi2SetReal or fmi2SetContinuousStates, each input, a
//! parameter, a Co-Simulation step, a restored or a copied FMU state):
//! after each change the answer equals a fresh instance's at the new point.

use flexjoint_dynamics::spatial::{
    spatial_directional_derivative, InputSeeds, SpatialRobot, SpatialWorkspace,
};
use flexjoint_dynamics::RobotFile;
use flexjoint_dynamics::{Inputs, Robot};
use fmi_export::{Model, StateReader, StateWriter, StepOutcome};
use fmu_plant::variables::PlantVar;
use fmu_plant::Plant;

fn arm7() -> (SpatialRobot, Vec<f64>) {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../robots");
    let file = RobotFile::parse(&std::fs::read_to_string(root.join("arm7.toml")).unwrap()).unwrap();
    let urdf = std::fs::read_to_string(root.join("arm7.urdf")).unwrap();
    (file.spatial(&urdf).unwrap(), file.start_angles())
}

/// A point (states then inputs, 7n values) away from rest, deterministic.
fn point(n: usize, phase: f64) -> Vec<f64> {
    let mut v: Vec<f64> = (0..7 * n).map(|k| (0.7 * k as f64 + phase).sin()).collect();
    for i in 0..n {
        v[2 * n + i] = v[i] + 1e-3 * (i as f64 + phase).cos();
    }
    v
}

fn set_point(p: &mut Plant, v: &[f64]) {
    let n = v.len() / 7;
    for (tag, &x) in PlantVar::knowns(n).iter().zip(v) {
        p.set_real(*tag, x);
    }
}

/// The full Jacobian (4n x 7n, by columns) as a master asks for it: one
/// call per known, all 4n derivatives each.
fn columns(p: &mut Plant, n: usize) -> Vec<Vec<f64>> {
    let unknowns = PlantVar::derivatives(n);
    PlantVar::knowns(n)
        .into_iter()
        .map(|k| {
            let mut out = vec![0.0; 4 * n];
            p.directional_derivative(&unknowns, &[k], &[1.0], &mut out)
                .unwrap();
            out
        })
        .collect()
}

fn initialized_arm() -> Plant {
    let (robot, q0) = arm7();
    let mut p = Plant::spatial(robot, &q0);
    p.exit_initialization(0.0).unwrap();
    p
}

fn initialized_planar() -> Plant {
    let mut robot = Robot::benchmark_chain(4);
    robot.links[1].fc = 0.2;
    let mut p = Plant::new(robot);
    p.exit_initialization(0.0).unwrap();
    p
}

fn max_rel(a: &[Vec<f64>], b: &[Vec<f64>]) -> f64 {
    let scale = b.iter().flatten().fold(1.0f64, |s, x| s.max(x.abs()));
    a.iter()
        .flatten()
        .zip(b.iter().flatten())
        .fold(0.0f64, |e, (x, y)| e.max((x - y).abs()))
        / scale
}

#[test]
fn one_column_per_call_equals_the_dual_number_derivative() {
    let (robot, q0) = arm7();
    let n = robot.n();
    let mut p = Plant::spatial(robot.clone(), &q0);
    p.exit_initialization(0.0).unwrap();
    let v = point(n, 0.3);
    set_point(&mut p, &v);
    let got = columns(&mut p, n);
    let (x, w) = v.split_at(4 * n);
    let inp = Inputs {
        u: &w[..n],
        tau_l: &w[n..2 * n],
        tau_e: &w[2 * n..],
    };
    let mut ws = SpatialWorkspace::new(n);
    let want: Vec<Vec<f64>> = (0..7 * n)
        .map(|k| {
            let mut unit = vec![0.0; 7 * n];
            unit[k] = 1.0;
            let (sx, sw) = unit.split_at(4 * n);
            let seed = InputSeeds {
                u: &sw[..n],
                tau_l: &sw[n..2 * n],
                tau_e: &sw[2 * n..],
            };
            let (mut val, mut tan) = (vec![0.0; 4 * n], vec![0.0; 4 * n]);
            spatial_directional_derivative(&robot, &mut ws, x, sx, &inp, &seed, &mut val, &mut tan);
            tan
        })
        .collect();
    let e = max_rel(&got, &want);
    assert!(e < 1e-11, "FlexJointArm7: columns vs dual numbers {e:.3e}");
}

/// A way the point can change, applied to `p` (which holds the Jacobian of
/// the point before), with a name and whether the Jacobian depends on it
/// (the model is linear in qf', u and tau_E: their Jacobian is the same at
/// every value, so a kept one would be right by chance there).
type Change = (&'static str, fn(&mut Plant, usize), bool);

fn changes() -> Vec<Change> {
    vec![
        (
            "fmi2SetReal of q[1]",
            |p, _| p.set_real(PlantVar::State(0), 0.4),
            true,
        ),
        (
            "fmi2SetReal of dqf[n]",
            |p, n| p.set_real(PlantVar::State(4 * n - 1), -0.9),
            false,
        ),
        (
            "fmi2SetContinuousStates",
            |p, n| {
                let mut x = vec![0.0; 4 * n];
                p.get_states(&mut x);
                x[n] += 0.25;
                p.set_states(&x);
            },
            true,
        ),
        (
            "fmi2SetReal of u[1]",
            |p, _| p.set_real(PlantVar::U(0), 3.0),
            false,
        ),
        (
            "fmi2SetReal of tau_L[2]",
            |p, _| p.set_real(PlantVar::TauL(1), -2.0),
            true,
        ),
        (
            "fmi2SetReal of tau_E[1]",
            |p, _| p.set_real(PlantVar::TauE(0), 1.5),
            false,
        ),
        (
            "fmi2SetReal of g",
            |p, _| p.set_real(p.parameter("g").unwrap(), 3.7),
            true,
        ),
        (
            "fmi2SetReal of coulomb_velocity",
            |p, _| p.set_real(p.parameter("coulomb_velocity").unwrap(), 0.05),
            false,
        ),
        (
            "fmi2DoStep",
            |p, _| {
                assert!(matches!(p.do_step(0.0, 1e-3), StepOutcome::Ok));
            },
            true,
        ),
    ]
}

/// The parameter changes of the model's own kind, each moving the
/// Jacobian, as (name, new value): K[1] and the mass of link 2 of a planar
/// chain, or those and the payload of a spatial arm.
fn parameter_changes(spatial: bool) -> &'static [(&'static str, f64)] {
    if spatial {
        &[("K[1]", 2500.0), ("m[2]", 4.0), ("payload_m", 1.5)]
    } else {
        &[("K[1]", 250.0), ("m[2]", 2.5)]
    }
}

/// The instance's current point, copied into a fresh instance of the same
/// model through its serialized state (so the copy has no Jacobian yet).
fn fresh_copy(p: &Plant, make: fn() -> Plant) -> Plant {
    let mut w = StateWriter::default();
    p.save(&mut w);
    let mut fresh = make();
    fresh.restore(&mut StateReader::new(&w.bytes)).unwrap();
    fresh
}

fn check_never_stale(make: fn() -> Plant, spatial: bool) {
    let mut p = make();
    for (what, change, moves) in changes() {
        check_change(&mut p, make, what, change, moves);
    }
    for &(name, value) in parameter_changes(spatial) {
        let what = format!("fmi2SetReal of {name}");
        let change = |p: &mut Plant, _| p.set_real(p.parameter(name).unwrap(), value);
        check_change(&mut p, make, &what, change, true);
    }
}

/// Applies `change` to `p` at a set point and checks that the Jacobian
/// answered after it is a fresh instance's (and, if the change `moves` it,
/// differs from the one before).
fn check_change(
    p: &mut Plant,
    make: fn() -> Plant,
    what: &str,
    change: impl FnOnce(&mut Plant, usize),
    moves: bool,
) {
    let n = p.n_states() / 4;
    set_point(p, &point(n, 0.1));
    let before = columns(p, n);
    change(p, n);
    let after = columns(p, n);
    let want = columns(&mut fresh_copy(p, make), n);
    assert_eq!(after, want, "{what}: a kept Jacobian answered");
    if moves {
        assert!(
            max_rel(&after, &before) > 1e-9,
            "{what} did not change the Jacobian: the check would not see a stale one"
        );
    }
}

#[test]
fn the_kept_jacobian_is_never_stale_on_a_spatial_arm() {
    check_never_stale(initialized_arm, true);
}

#[test]
fn the_kept_jacobian_is_never_stale_on_a_planar_chain() {
    check_never_stale(initialized_planar, false);
}

/// fmi2SetFMUstate (a copy taken by fmi2GetFMUstate, restored with
/// clone_from as the export layer does) and fmi2DeSerializeFMUstate
/// (restore) bring back the Jacobian of the restored point.
#[test]
fn restored_states_answer_for_their_own_point() {
    for make in [initialized_arm as fn() -> Plant, initialized_planar] {
        let mut p = make();
        let n = p.n_states() / 4;
        set_point(&mut p, &point(n, 0.2));
        let at_a = columns(&mut p, n);
        let snapshot = p.clone();
        let mut w = StateWriter::default();
        p.save(&mut w);
        set_point(&mut p, &point(n, 1.1));
        let at_b = columns(&mut p, n);
        assert!(max_rel(&at_a, &at_b) > 1e-6);
        p.clone_from(&snapshot);
        assert_eq!(columns(&mut p, n), at_a, "fmi2SetFMUstate");
        set_point(&mut p, &point(n, 1.1));
        assert_eq!(columns(&mut p, n), at_b);
        p.restore(&mut StateReader::new(&w.bytes)).unwrap();
        assert_eq!(columns(&mut p, n), at_a, "fmi2DeSerializeFMUstate");
    }
}
