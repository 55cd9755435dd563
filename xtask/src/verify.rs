//! The closed-loop check of the archives `bundle` writes: each controller
//! with its archive's defaults on its plant, through the native runner's
//! loop (`flexjoint_cosim::run`), as a user drops them in. The rule's
//! findings ([`crate::bundle::check_design`]) bound quantities of the
//! design; this runs the loop itself, so that no archive that loses its own
//! robot leaves `bundle`.
//!
//! The run: the nominal plant of the archive (the robot file as written),
//! exact measurements, h = [`CHECK_STEP`], [`CHECK_END`] s, the contract's
//! Gauss-Seidel order, the controller's built-in reference. A loop that is
//! lost (the runner's loss bound, [`flexjoint_cosim::cosim::lost_bound`]) or
//! discarded by an FMU refuses the build and removes its archives; a
//! steady-state error above what the rule was validated for
//! ([`STEADY_MSE_RNN_DSC`], [`STEADY_MSE_COMPOSITE`]) is a warning.

use flexjoint_cosim::{run, Config};
use std::path::Path;

/// The communication step of the check (s): the rule's design step.
pub const CHECK_STEP: f64 = 1e-3;
/// The length of the check run (s).
pub const CHECK_END: f64 = 10.0;
/// The window of the steady-state error (s).
pub const STEADY: (f64, f64) = (2.0, 10.0);
/// The worst joint's steady-state MSE the RNN-DSC's rule was validated for
/// (rad^2): docs/robots.md, "The design rule".
pub const STEADY_MSE_RNN_DSC: f64 = 1e-5;
/// The same for the composite (rad^2).
pub const STEADY_MSE_COMPOSITE: f64 = 1e-4;

/// A controller archive and the plant archive it is checked on (ids in
/// `target/fmu/`), with the steady-state bound of its law.
pub struct Loop {
    pub controller: String,
    pub plant: String,
    pub steady_bound: f64,
}

impl Loop {
    /// The RNN-DSC and composite archives `rnn`, `composite` on `plant`.
    pub fn pair(plant: &str, rnn: &str, composite: &str) -> [Loop; 2] {
        [
            Loop {
                controller: rnn.into(),
                plant: plant.into(),
                steady_bound: STEADY_MSE_RNN_DSC,
            },
            Loop {
                controller: composite.into(),
                plant: plant.into(),
                steady_bound: STEADY_MSE_COMPOSITE,
            },
        ]
    }

    /// A robot-file build's `ID_RnnDsc` and `ID_Composite` on `ID`.
    pub fn of_robot(id: &str) -> [Loop; 2] {
        Loop::pair(id, &format!("{id}_RnnDsc"), &format!("{id}_Composite"))
    }
}

/// The worst joint's MSE over [`STEADY`] of a recorded run.
fn steady_mse(s: &flexjoint_cosim::Series) -> f64 {
    let n = s.n;
    let mut sum = vec![0.0; n];
    let mut count = 0usize;
    for (k, &t) in s.t.iter().enumerate() {
        if t < STEADY.0 - 1e-9 || t > STEADY.1 + 1e-9 {
            continue;
        }
        for (i, acc) in sum.iter_mut().enumerate() {
            let e = s.q[k * n + i] - s.q_d[k * n + i];
            *acc += e * e;
        }
        count += 1;
    }
    sum.iter()
        .map(|a| a / count.max(1) as f64)
        .fold(0.0, f64::max)
}

/// Runs the check of each loop on the archives `ID.fmu` in `dir`. `Err`
/// names the first lost loop (when and why, in the runner's words); `Ok`
/// gives the warnings, each printed.
pub fn check_loops(loops: &[Loop], dir: &Path) -> Result<Vec<String>, String> {
    let archive = |id: &str| dir.join(format!("{id}.fmu"));
    let mut warnings = Vec::new();
    for l in loops {
        let mut cfg = Config::new(archive(&l.controller), archive(&l.plant));
        cfg.h = CHECK_STEP;
        cfg.t_end = CHECK_END;
        cfg.record = true;
        let out = run(&cfg).map_err(|e| format!("{} on {}: {e}", l.controller, l.plant))?;
        if let Some(t) = out.diverged_at() {
            return Err(format!(
                "{} with its defaults on {} (the nominal plant, exact measurements, h = {CHECK_STEP} s, Gauss-Seidel) loses the loop at t = {t} s: {}; the derived controller does not hold this robot",
                l.controller, l.plant, out.message
            ));
        }
        let series = out.series.as_ref().expect("recorded");
        let mse = steady_mse(series);
        if mse > l.steady_bound {
            let w = format!(
                "{} with its defaults on {} (the nominal plant, exact measurements, h = {CHECK_STEP} s): the worst joint's MSE over {}-{} s is {mse:.2e}, above the {:.0e} the rule was validated for",
                l.controller, l.plant, STEADY.0, STEADY.1, l.steady_bound
            );
            eprintln!("warning: {w}");
            warnings.push(w);
        }
    }
    Ok(warnings)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::bundle::{robot_archives, write_archives};

    /// A robot file whose derived composite loses its own arm (the tuning
    /// family's ArmT028 with 2 kg at the flange written into the file: every
    /// joint at u_max from the start) is refused by the check naming the
    /// archive and the joint, though the rule's findings pass it; the same
    /// arm without the payload passes. Builds into a folder of its own from
    /// the release libraries `cargo xtask bundle` leaves in target/release.
    #[test]
    fn a_build_whose_controller_loses_its_robot_is_refused_by_the_loop_check() {
        let dir = std::env::temp_dir().join(format!("xtask-verify-{}", std::process::id()));
        let arm = |kg: f64| {
            arm_families::Family::parse("tuning")
                .unwrap()
                .arms(kg)
                .swap_remove(27)
        };
        for (kg, lost) in [(2.0, true), (0.0, false)] {
            let a = arm(kg);
            assert_eq!(a.id, "ArmT028");
            let file = a.write(&dir.join(format!("{kg}"))).unwrap();
            let archives = robot_archives(&file, &a.id).expect("the findings pass it");
            let out = dir.join(format!("fmu-{kg}"));
            write_archives(&archives, &out).expect("run cargo xtask bundle first");
            let r = check_loops(&Loop::of_robot(&a.id), &out);
            if lost {
                let e = r.expect_err("refused");
                assert!(
                    e.contains("ArmT028_Composite")
                        && e.contains("loses the loop")
                        && e.contains("|q["),
                    "{e}"
                );
            } else {
                r.expect("the arm without the payload holds");
            }
        }
        let _ = std::fs::remove_dir_all(&dir);
    }
}
