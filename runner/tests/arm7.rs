//! The 7-joint URDF arm (FlexJointArm7, built by `cargo xtask bundle` from
//! robots/arm7.toml) tracks with its derived composite controller's
//! defaults through the native runner: 5 s at h = 1e-4, the built-in
//! reference 0.5 sin(2t) on every joint around the start pose q0 of the
//! file. Measured (docs/robots.md): MSE 8.8e-5 over all joints, worst
//! joint 4 with 5.1e-4; the bound 1e-3 is the acceptance. With
//! the planar chains' rule (omega_n = 0.3 w_e) the same loop saturates and
//! holds MSE 2.2e-2 even without reference motion. The derived RnnDsc does
//! not track this arm (lost at 2.96 s; docs/robots.md, "The derived RnnDsc
//! on FlexJointArm7", `cargo run --release -p studies --bin arm7`), so it
//! has no tracking test here.

#[path = "common/archives.rs"]
mod archives;

use archives::archive;
use flexjoint_cosim::{run, Config};

#[test]
fn derived_composite_tracks_the_seven_joint_arm_with_its_defaults() {
    let mut cfg = Config::new(archive("FlexJointArm7_Composite"), archive("FlexJointArm7"));
    cfg.t_end = 5.0;
    cfg.h = 1e-4;
    let o = run(&cfg).unwrap_or_else(|e| panic!("{e}"));
    assert!(!o.diverged, "diverged at {:?}: {}", o.lost_at, o.message);
    assert_eq!((o.n, o.samples), (7, 50_000));
    let mse = o.mse.expect("not discarded");
    eprintln!("FlexJointArm7_Composite: MSE {mse:.3e}");
    assert!(mse.is_finite() && mse > 0.0 && mse <= 1e-3, "MSE {mse:.3e}");
}
