//! The family harness (`studies::families`) against the archives, and the
//! derived controllers on a seeded handful of arms of both families.
//!
//! The first test needs `cargo xtask bundle` (FlexJointArm7's
//! `_Loop_Sensors.ssp` and `_Loop_Composite_Sensors.ssp` under `target/ssp/`).
//! The seeded handful at the acceptance's length is `#[ignore]`d (minutes in
//! a debug build): `cargo test -p studies --test families -- --ignored`.

use arm_families::Family;
use flexjoint_cosim::ssp_file::SspArchive;
use flexjoint_cosim::{run_system, Config, Orchestration as Master};
use std::path::{Path, PathBuf};
use studies::cosim::Orchestration;
use studies::families::{
    flange_of, run_subject, Kind, Outcome, Scenario, Subject, Unknown, STEADY,
};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("studies/ is inside the workspace")
        .to_path_buf()
}

/// The run went to its end with every |u_i| within u_max_i; `what` names
/// it in a failure.
fn assert_completed_within_u_max(o: &Outcome, what: &str) {
    assert!(o.completed(), "{what}: {:?}", o.run.stopped);
    assert!(
        o.u_ratio() <= 1.0 + 1e-12,
        "{what}: |u| / u_max {}",
        o.u_ratio()
    );
}

fn ssp(name: &str) -> PathBuf {
    let p = root().join(format!("target/ssp/{name}.ssp"));
    assert!(
        p.exists(),
        "{} is missing: run cargo xtask bundle first",
        p.display()
    );
    p
}

/// The in-process loop (the spatial plant block, the sensors' model, the
/// controller from the defaults the rule derives) gives the numbers of the
/// bundled archives run by the native master through FlexJointArm7's SSP
/// systems (plant, `_Sensors`, controller), for both controllers in the
/// contract's order: the same q at every sample within 1e-9 rad over 1 s at
/// h = 1e-3. A difference in the plant's integration, the sensors, the
/// timing or a single default would show far above that.
#[test]
fn the_family_harness_agrees_with_the_archives() {
    let subject = Subject::of_file(&root().join("robots/arm7.toml")).unwrap();
    let n = subject.n();
    for (kind, system) in [
        (Kind::RnnDsc, "FlexJointArm7_Loop_Sensors"),
        (Kind::Composite, "FlexJointArm7_Loop_Composite_Sensors"),
    ] {
        // Gauss-Seidel only: the native master's Jacobi reads the outputs
        // of the initialized instances at the first point, where the
        // harness's Jacobi is fmpy's (connections start at 0), so the two
        // Jacobi runs differ by their first points (4.7e-3 rad on
        // FlexJointArm7, whose start pose is not 0).
        {
            let (order, master) = (Orchestration::GaussSeidel, Master::GaussSeidel);
            let a = SspArchive::load(ssp(system)).unwrap();
            let sys = a.system().unwrap();
            let mut cfg = Config::new(&a.path, &a.path);
            cfg.t_end = 1.0;
            cfg.h = 1e-3;
            cfg.record = true;
            cfg.orchestration = master;
            cfg.settings = a.parameters.clone();
            let fmu = run_system(&sys, &cfg).unwrap();
            assert!(!fmu.discarded(), "{system}: {}", fmu.message);
            let series = fmu.series.expect("recorded");
            let params = subject.controller(kind, &[]).unwrap();
            let sc = Scenario {
                t_end: 1.0,
                ..Scenario::acceptance(order)
            };
            let ours = run_subject(&subject, params, &sc);
            assert!(ours.completed(), "{:?}", ours.run.stopped);
            assert_eq!(series.q.len(), ours.run.q.len(), "{system} {order:?}");
            let worst = series
                .q
                .iter()
                .zip(&ours.run.q)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max);
            assert!(
                worst < 1e-9,
                "{system} {order:?}: q differs by {worst:.3e} rad"
            );
            // And the loop moved: the reference is tracked, not sitting still.
            let moved = ours
                .run
                .q
                .chunks(n)
                .map(|q| (q[0] - ours.run.q[0]).abs())
                .fold(0.0, f64::max);
            assert!(moved > 0.3, "{system}: joint 1 moved {moved} rad");
        }
    }
}

/// A seeded handful of arms of each family (the first `count` of a fixed
/// shuffle), behind the default sensors at h = 1e-3 in both orchestrations:
/// both derived controllers complete 10 s within u_max with the acceptance's
/// steady-state bounds (RNN-DSC 1e-5, composite 1e-4, worst joint over
/// 2-10 s). A rule that loses an arm or degrades the tracking tenfold fails.
#[test]
#[ignore = "minutes in a debug build; the cheap check is two_validation_arms_track_behind_sensors"]
fn a_seeded_handful_of_family_arms_tracks_behind_sensors() {
    for (family, pick) in [
        (Family::Tuning, [3usize, 17]),
        (Family::Validation, [5, 30]),
    ] {
        let arms = family.arms(0.0);
        for &k in &pick {
            let subject = Subject::of_arm(&arms[k]).unwrap();
            for order in [Orchestration::GaussSeidel, Orchestration::Jacobi] {
                for (kind, bound) in [(Kind::RnnDsc, 1e-5), (Kind::Composite, 1e-4)] {
                    let p = subject.controller(kind, &[]).unwrap();
                    let o = run_subject(&subject, p, &Scenario::acceptance(order));
                    let id = &subject.id;
                    assert_completed_within_u_max(&o, &format!("{id} {kind:?} {order:?}"));
                    let m = o.worst_mse();
                    assert!(
                        m <= bound,
                        "{id} {kind:?} {order:?}: worst-joint MSE {m:.3e} over {STEADY:?} s, bound {bound:.0e}"
                    );
                }
            }
        }
    }
}

/// Two small arms of the validation family (ArmV007, 3 joints; ArmV014,
/// 2 joints) behind the default sensors at h = 1e-3, Gauss-Seidel, 5 s:
/// both derived controllers nominal, and the RNN-DSC with a 2 kg payload at
/// the flange and with Coulomb friction on every joint, neither of which it
/// knows. Each worst joint's MSE over 2-5 s stays within the acceptance's
/// bound (x3 for the unknowns) and within 10x of the value measured with
/// the rule as committed, within u_max: a wrong rule constant, a
/// mis-derived gain or a lost loop fails here in a `cargo test`.
#[test]
fn two_validation_arms_track_behind_sensors() {
    let arms = Family::Validation.arms(0.0);
    // (arm, kind, unknown, measured worst-joint MSE over 2-5 s, bound)
    let cases: [(&str, Kind, &str, f64, f64); 8] = [
        ("ArmV007", Kind::RnnDsc, "nominal", 1.2e-8, 1e-5),
        ("ArmV007", Kind::Composite, "nominal", 1.3e-8, 1e-4),
        ("ArmV014", Kind::RnnDsc, "nominal", 1.9e-7, 1e-5),
        ("ArmV014", Kind::Composite, "nominal", 3.4e-7, 1e-4),
        ("ArmV007", Kind::RnnDsc, "payload", 9.7e-8, 3e-5),
        ("ArmV014", Kind::RnnDsc, "payload", 1.1e-6, 3e-5),
        ("ArmV007", Kind::RnnDsc, "coulomb", 1.6e-8, 1e-5),
        ("ArmV014", Kind::RnnDsc, "coulomb", 2.0e-7, 1e-5),
    ];
    let mut measured = Vec::new();
    for (id, kind, unknown, recorded, bound) in cases {
        let arm = arms.iter().find(|a| a.id == id).expect("in the family");
        let subject = Subject::of_arm(arm).unwrap();
        let mut sc = Scenario {
            t_end: 5.0,
            ..Scenario::acceptance(Orchestration::GaussSeidel)
        };
        sc.unknown = match unknown {
            "payload" => Unknown {
                payload: 2.0,
                flange: flange_of(arm),
                coulomb: None,
            },
            "coulomb" => Unknown {
                coulomb: Some(
                    arm.drives
                        .iter()
                        .map(arm_families::coulomb_friction)
                        .collect(),
                ),
                ..Unknown::default()
            },
            _ => Unknown::default(),
        };
        let p = subject.controller(kind, &[]).unwrap();
        let o = run_subject(&subject, p, &sc);
        assert_completed_within_u_max(&o, &format!("{id} {kind:?} {unknown}"));
        let m = o.run.worst_mse(2.0, 5.0);
        measured.push(format!("{id} {kind:?} {unknown}: {m:.2e}"));
        assert!(
            m <= bound.min(10.0 * recorded),
            "{id} {kind:?} {unknown}: worst-joint MSE {m:.3e} over 2-5 s, bound {bound:.0e}, recorded {recorded:.1e}"
        );
    }
    eprintln!("{}", measured.join("\n"));
}
