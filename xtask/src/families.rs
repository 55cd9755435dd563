//! `cargo xtask families [--quick] [--jobs N]` (N threads, default 1): the derived controllers on the whole arm
//! families and planar families (arm-families/families.toml) and the presets, behind the
//! `_Sensors` archives' default sensors at h = 1e-3 in both orchestrations,
//! nominal, with a payload the controllers do not know, with payloads
//! written into the robot files and with Coulomb friction on every joint:
//! the distributions of the worst joint's steady-state MSE (2-10 s) as a
//! markdown table in `target/families/report.md` (the table of
//! docs/robots.md, "The design rule"), the per-arm lines beside it. The
//! runs are `studies`' `families` binary (in process, checked against the
//! archives by `studies/tests/families.rs`).

use crate::{cargo, root, run};
use std::fs;
use std::process::Command;

/// An unknown a row group is run with: the label, the binary's extra
/// arguments and its `--limit-factor`.
type Unknown = (&'static str, &'static [&'static str], f64);

/// The unknowns the spatial families and the presets are run with.
const UNKNOWNS: [Unknown; 3] = [
    ("nominal", &[], 1.0),
    ("2 kg unknown", &["--payload", "2"], 3.0),
    ("Coulomb", &["--coulomb"], 1.0),
];

/// The unknowns the planar families (soft joints, light links, 50 N m) are
/// run with: 0.5 kg at the tip, as the rule's planar class was chosen with.
const PLANAR_UNKNOWNS: [Unknown; 3] = [
    ("nominal", &[], 1.0),
    ("0.5 kg unknown", &["--payload", "0.5"], 3.0),
    ("Coulomb", &["--coulomb"], 1.0),
];

/// The rows of the group `name` in the orchestration `order`, its arms
/// given by `source` (`--family F`, `--planar-family F` or `--files LIST`):
/// the `unknowns`, then with `known_payloads` the payloads written into the
/// robot files.
fn rows(
    v: &mut Vec<(String, Vec<String>, f64)>,
    name: &str,
    source: [&str; 2],
    order: &str,
    unknowns: &[Unknown],
    known_payloads: bool,
) {
    let args = |extra: &[&str]| -> Vec<String> {
        source
            .iter()
            .chain(&["--order", order])
            .chain(extra)
            .map(|s| s.to_string())
            .collect()
    };
    let o = if order == "gs" {
        "Gauss-Seidel"
    } else {
        "Jacobi"
    };
    for &(label, extra, factor) in unknowns {
        v.push((format!("{name}, {o}, {label}"), args(extra), factor));
    }
    if known_payloads {
        for kg in ["0.5", "1", "2"] {
            v.push((
                format!("{name}, {o}, {kg} kg in the file"),
                args(&["--payload-known", kg]),
                3.0,
            ));
        }
    }
}

/// The report's rows: a label, the binary's arguments and its
/// `--limit-factor`.
fn scenarios(quick: bool) -> Vec<(String, Vec<String>, f64)> {
    let presets = "robots/paper-single-link.toml,robots/two-link.toml,robots/three-link-coulomb.toml,robots/arm7.toml";
    let mut v = Vec::new();
    let families: &[&str] = if quick {
        &["validation"]
    } else {
        &["tuning", "validation"]
    };
    for family in families {
        for order in ["gs", "jacobi"] {
            let known_payloads = !quick || order == "gs";
            rows(
                &mut v,
                family,
                ["--family", family],
                order,
                &UNKNOWNS,
                known_payloads,
            );
        }
    }
    for family in families {
        for order in ["gs", "jacobi"] {
            let name = format!("planar {family}");
            let source = ["--planar-family", family];
            rows(&mut v, &name, source, order, &PLANAR_UNKNOWNS, false);
        }
    }
    for order in ["gs", "jacobi"] {
        rows(
            &mut v,
            "presets",
            ["--files", presets],
            order,
            &UNKNOWNS,
            false,
        );
    }
    v
}

/// Runs the report (module documentation).
pub fn families_cli(args: &[String]) -> Result<(), String> {
    let mut quick = false;
    let mut jobs = "1".to_string();
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--quick" => quick = true,
            "--jobs" => jobs = it.next().ok_or("families: --jobs needs a value")?.clone(),
            _ => return Err(format!("families: unknown argument {a}")),
        }
    }
    run(cargo().args(["build", "--release", "-p", "studies", "--bin", "families"]))?;
    let bin = root().join("target/release/families");
    let out = root().join("target/families");
    fs::create_dir_all(&out).map_err(|e| format!("{}: {e}", out.display()))?;
    let mut table = String::from(
        "| scenario | controller | arms | bundle refuses / warns | lost | \\|u\\| > u_max | median | 90 % | 95 % | max | bound | within |\n\
         |---|---|---|---|---|---|---|---|---|---|---|---|\n",
    );
    let mut lines = String::new();
    for (label, mut a, factor) in scenarios(quick) {
        a.extend([
            "--jobs".into(),
            jobs.clone(),
            "--limit-factor".into(),
            factor.to_string(),
        ]);
        a.extend(["--md".into(), label.clone()]);
        eprintln!("xtask: families: {label}");
        let o = Command::new(&bin)
            .args(&a)
            .current_dir(root())
            .output()
            .map_err(|e| format!("{}: {e}", bin.display()))?;
        if !o.status.success() {
            return Err(format!(
                "families {a:?} failed: {}",
                String::from_utf8_lossy(&o.stderr)
            ));
        }
        let text = String::from_utf8_lossy(&o.stdout);
        for l in text.lines() {
            if l.starts_with('|') {
                table.push_str(l);
                table.push('\n');
            } else {
                lines.push_str(&format!("{label}: {l}\n"));
            }
        }
    }
    let report = out.join("report.md");
    fs::write(&report, &table).map_err(|e| format!("{}: {e}", report.display()))?;
    let per_arm = out.join("arms.txt");
    fs::write(&per_arm, &lines).map_err(|e| format!("{}: {e}", per_arm.display()))?;
    print!("{table}");
    eprintln!(
        "xtask: wrote {} and {}",
        report.display(),
        per_arm.display()
    );
    Ok(())
}
