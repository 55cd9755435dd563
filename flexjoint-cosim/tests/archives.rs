//! The runner on the archives of `target/fmu/`, as a user has them: every
//! archive in a closed loop, parameter overrides, CSV output, and agreement
//! with an independent in-process loop.

use flexjoint_cosim::{run, Config, Fmu, Target, Value};
use std::path::{Path, PathBuf};
use std::process::Command;
use test_support::archives::{archive, fmu_dir, paper};
use test_support::inprocess;

/// The archives `cargo xtask bundle` builds by default, plants and
/// controllers (the conformance harness's list, without the sensor models).
fn default_set() -> Vec<&'static str> {
    fmi_conformance::ARCHIVES
        .into_iter()
        .filter(|id| !is_sensors(Path::new(id)))
        .collect()
}

fn stem(p: &Path) -> &str {
    p.file_stem().and_then(|s| s.to_str()).unwrap_or("")
}

fn all_archives() -> Vec<PathBuf> {
    // The default set must be there; robot-file builds come on top.
    for name in default_set() {
        archive(name);
    }
    let mut v: Vec<PathBuf> = std::fs::read_dir(fmu_dir())
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "fmu"))
        // The sensor models (JointSensors*, ID_Sensors) are neither plant nor
        // controller: they sit between the two, in three-FMU loops.
        .filter(|p| !is_sensors(p))
        .collect();
    v.sort();
    v
}

fn is_sensors(p: &Path) -> bool {
    let s = stem(p);
    s.starts_with("JointSensors") || s.ends_with("_Sensors")
}

fn short(controller: &Path, plant: &Path, t_end: f64) -> Config {
    let mut c = Config::new(controller, plant);
    c.t_end = t_end;
    c
}

/// Every archive, plant or controller, runs in a closed loop with every
/// partner of the same number of joints.
#[test]
fn runs_every_archive_in_target_fmu() {
    let mut plants = Vec::new();
    let mut controllers = Vec::new();
    for p in all_archives() {
        let fmu = Fmu::load(&p).unwrap_or_else(|e| panic!("{e}"));
        let md = &fmu.md;
        assert!(md.co_simulation().is_some(), "{}: no CS", p.display());
        if md.variable("der(q[1])").is_some() {
            plants.push((p.clone(), md.count_indexed("u")));
        } else {
            assert!(md.variable("u[1]").is_some(), "{}: no u[1]", p.display());
            controllers.push((p.clone(), md.count_indexed("u")));
        }
    }
    assert!(plants.len() >= 2 && controllers.len() >= 3);
    let mut used = std::collections::BTreeSet::new();
    for (c, nc) in &controllers {
        for (p, np) in &plants {
            if nc != np {
                continue;
            }
            let o = run(&short(c, p, 0.2)).unwrap_or_else(|e| panic!("{e}"));
            let what = format!("{} + {}", c.display(), p.display());
            assert_eq!(o.samples, 2000, "{what}");
            assert_eq!(o.n, *np, "{what}");
            let default_pair = default_set().contains(&stem(c)) && default_set().contains(&stem(p));
            if default_pair {
                assert!(!o.diverged(), "{what}: {}", o.message);
            } else if o.diverged() {
                // Other robot-file builds (`--robot`) derive their defaults
                // from the file, which is no guarantee for every robot: the
                // runner must report the run, not fail.
                eprintln!(
                    "note: {what} diverges with default parameters: {}",
                    o.message
                );
                assert!(!o.message.is_empty(), "{what}");
            }
            if let Some(mse) = o.mse {
                assert!(mse > 0.0 && !mse.is_nan(), "{what}: mse {mse}");
            } else {
                assert!(o.discarded() && o.discarded_at.is_some(), "{what}");
            }
            assert!(o.max_abs_u > 0.0 && o.max_abs_u.is_finite(), "{what}");
            assert!(o.loop_s > 0.0 && o.wall_s >= o.loop_s, "{what}");
            used.insert(c.clone());
            used.insert(p.clone());
        }
    }
    for p in all_archives() {
        assert!(used.contains(&p), "{} found no partner", p.display());
    }
}

#[test]
fn parameter_overrides_reach_the_fmus() {
    let (c, p) = (archive("RnnDscController"), archive("FlexJointPlant"));
    let base =
        run(&short(&c, &p, 0.5).set(Target::Either, "sp.gamma", Value::Number(0.2))).unwrap();
    // A Real parameter of the controller, as text (the CLI's form).
    let g25 = run(&short(&c, &p, 0.5).set(Target::Either, "sp.gamma", Value::Text("0.25".into())))
        .unwrap();
    assert_ne!(base.mse, g25.mse);
    // An Integer parameter.
    let s3 = run(&short(&c, &p, 0.5).set(Target::Either, "seed", Value::Text("3".into()))).unwrap();
    assert_ne!(base.mse, s3.mse);
    // A plant start value (q[1] is also a controller input: prefix needed).
    let mut cfg = short(&c, &p, 0.01).set(Target::Either, "plant.q[1]", Value::Text("0.3".into()));
    cfg.record = true;
    let o = run(&cfg).unwrap();
    let s = o.series.unwrap();
    assert_eq!(s.q[0], 0.3);
    // A Boolean parameter: the external reference (inputs q_ref = 0).
    let mut cfg = short(&c, &p, 0.01).set(
        Target::Either,
        "external_reference",
        Value::Text("true".into()),
    );
    cfg.record = true;
    let s = run(&cfg).unwrap().series.unwrap();
    assert!(s.q_d.iter().all(|&q| q == 0.0));
    // Infinity for a parameter that allows it.
    run(&short(&c, &p, 0.01).set(Target::Controller, "u_max[1]", Value::Text("inf".into())))
        .unwrap();
    // A torque limit is honoured.
    let lim = run(&short(&c, &p, 0.5).set(Target::Either, "u_max[1]", Value::Number(5.0))).unwrap();
    assert!(lim.max_abs_u <= 5.0 && base.max_abs_u > 5.0);
    // An Integer out of its range is refused when set, with the variable named.
    let e =
        run(&short(&c, &p, 0.01).set(Target::Controller, "law", Value::Number(3.0))).unwrap_err();
    assert!(e.contains("law"), "{e}");
}

#[test]
fn setting_errors_name_the_variable() {
    let (c, p) = (archive("RnnDscController"), archive("FlexJointPlant"));
    let e = run(&short(&c, &p, 0.01).set(Target::Either, "q[1]", Value::Number(0.1))).unwrap_err();
    assert!(e.contains("both FMUs") && e.contains("plant.q[1]"), "{e}");
    let e =
        run(&short(&c, &p, 0.01).set(Target::Either, "nonsense", Value::Number(1.0))).unwrap_err();
    assert!(e.contains("nonsense"), "{e}");
    let e =
        run(&short(&c, &p, 0.01).set(Target::Either, "seed", Value::Text("x".into()))).unwrap_err();
    assert!(e.contains("seed"), "{e}");
    // An invalid value is refused by the FMU at initialization, with its message.
    let e = run(&short(&c, &p, 0.01).set(Target::Plant, "m[1]", Value::Number(-1.0))).unwrap_err();
    assert!(e.contains("m[1]"), "{e}");
    let e = run(&short(&c, &fmu_dir().join("missing.fmu"), 0.01)).unwrap_err();
    assert!(e.contains("missing.fmu"), "{e}");
}

#[test]
fn a_refused_step_is_reported_not_an_error() {
    // The paper's printed configuration diverges before 10 s for seed 0.
    let (c, p) = (archive("RnnDscController"), archive("FlexJointPlant"));
    let mut cfg = paper(Config::new(&c, &p), 1);
    for (k, v) in [
        ("paper.tau2", 0.05),
        ("paper.tau3", 0.05),
        ("paper.tau4", 0.05),
        ("paper.Gamma1", 1000.0),
        ("paper.Gamma2", 1000.0),
        ("paper.gain_vartheta", 1.0),
        ("paper.gain_alpha", 1.0),
        ("paper.alpha_max", f64::INFINITY),
        ("paper.init_omega", 1.0),
        ("paper.init_vartheta", 1.0),
        ("paper.init_alpha", 1.0),
        ("paper.gamma", 0.25),
    ] {
        cfg = cfg.set(Target::Controller, k, Value::Number(v));
    }
    let o = run(&cfg).unwrap();
    assert!(o.diverged(), "{o:?}");
    if o.discarded() {
        assert!(o.mse.is_none() && !o.message.is_empty());
        assert!(o.discarded_at.unwrap() < 10.0);
    }
}

#[test]
fn csv_and_json_output_of_the_binary() {
    let dir = std::env::temp_dir().join(format!("flexjoint-cosim-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let csv = dir.join("run.csv");
    let bin = env!("CARGO_BIN_EXE_flexjoint-cosim");
    let out = Command::new(bin)
        .args(["--fmu-dir", fmu_dir().to_str().unwrap()])
        .args([
            "--controller",
            "RnnDscController2",
            "--plant",
            "FlexJointPlant2",
        ])
        .args([
            "--t-end",
            "0.05",
            "--set",
            "sp.gamma=0.25",
            "--set",
            "plant.q[2]=0.1",
        ])
        .arg("--csv")
        .arg(&csv)
        .args(["--csv-every", "10", "--json"])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    assert_eq!(
        lines.next().unwrap(),
        "t,q[1],q[2],q_d[1],q_d[2],e[1],e[2],u[1],u[2]"
    );
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    assert_eq!(rows.len(), 50);
    assert_eq!(rows[0][0], 0.0);
    assert_eq!(rows[0][2], 0.1);
    assert!((rows[1][0] - 10.0 * 1e-4).abs() < 1e-15);
    for r in &rows {
        assert_eq!(r.len(), 9);
        assert_eq!(r[5], r[1] - r[3]);
        assert_eq!(r[6], r[2] - r[4]);
    }
    // The JSON result is the library's, for the same run.
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let cfg = Config::new(archive("RnnDscController2"), archive("FlexJointPlant2"))
        .set(Target::Either, "sp.gamma", Value::Text("0.25".into()))
        .set(Target::Either, "plant.q[2]", Value::Text("0.1".into()));
    let o = run(&Config { t_end: 0.05, ..cfg }).unwrap();
    assert_eq!(json["samples"], 500);
    assert_eq!(json["mse"].as_f64(), o.mse);
    assert_eq!(json["max_abs_u"].as_f64(), Some(o.max_abs_u));
    // A bad argument fails with a message.
    let bad = Command::new(bin)
        .args(["--controller", "nope", "--plant", "nope"])
        .output()
        .unwrap();
    assert!(!bad.status.success());
    assert!(String::from_utf8_lossy(&bad.stderr).contains("cargo xtask bundle"));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn native_batch_mode() {
    let c = archive("RnnDscController");
    let p = archive("FlexJointPlant");
    let doc = serde_json::json!({"cases": [
        {"name": "a", "controller": c, "plant": p, "t_end": 0.05,
         "controller_parameters": {"law": 2, "u_max[1]": "inf", "paper.gamma": 0.2, "paper.alpha_max": "inf", "seed": 2}},
        {"name": "b", "controller": c, "plant": p, "t_end": 0.05,
         "controller_parameters": {"no_such": 1}},
    ]});
    let out = flexjoint_cosim::native::run_batch(&doc.to_string()).unwrap();
    let r = out["results"].as_array().unwrap();
    assert_eq!(r.len(), 2);
    assert_eq!(r[0]["name"], "a");
    assert_eq!(r[0]["samples"], 500);
    assert!(r[0]["mse"].as_f64().unwrap() > 0.0);
    assert!(r[1]["error"].as_str().unwrap().contains("no_such"));
}

/// The FMI path gives exactly what the math gives when called directly:
/// the paper's full 10 s run (n = 1), 1 s of the two-link arm, and the
/// default law at 1e-3 s.
#[test]
fn agrees_with_an_independent_in_process_loop() {
    for (n, c, p, t_end, gamma, seed) in [
        (1, "RnnDscController", "FlexJointPlant", 10.0, 0.2, 0),
        (1, "RnnDscController", "FlexJointPlant", 1.0, 0.25, 4),
        (2, "RnnDscController2", "FlexJointPlant2", 1.0, 0.2, 0),
    ] {
        let cfg = paper(Config::new(archive(c), archive(p)), n)
            .set(Target::Controller, "paper.gamma", Value::Number(gamma))
            .set(Target::Controller, "seed", Value::Number(seed as f64));
        let fmi = run(&Config { t_end, ..cfg }).unwrap();
        let robot = inprocess::robot(n);
        let mut ctl = inprocess::controller(n, gamma, seed);
        let steps = (t_end / 1e-4).round() as usize;
        let direct = inprocess::run(&robot, &mut ctl, 1e-4, steps);
        let mse = fmi.mse.unwrap();
        let rel = (mse - direct.mse).abs() / direct.mse;
        eprintln!(
            "{c} gamma {gamma} seed {seed}: FMI mse {mse:e}, in process {:e}, rel {rel:e}",
            direct.mse
        );
        assert!(
            rel <= 1e-12,
            "{c}: FMI mse {mse:e}, in process {:e} (rel {rel:e})",
            direct.mse
        );
        assert!((fmi.max_abs_u - direct.max_abs_u).abs() <= 1e-9 * direct.max_abs_u);
        assert!((fmi.max_abs_e - direct.max_abs_e).abs() <= 1e-9 * direct.max_abs_e);
        let late = fmi.max_abs_u_after_0_5s.unwrap();
        assert!((late - direct.max_abs_u_after_0_5s).abs() <= 1e-9 * late);
    }
    for (n, c, p, seed) in [
        (1, "RnnDscController", "FlexJointPlant", 3),
        (2, "RnnDscController2", "FlexJointPlant2", 0),
    ] {
        let h = 1e-3;
        let cfg = Config::new(archive(c), archive(p)).set(
            Target::Controller,
            "seed",
            Value::Number(seed as f64),
        );
        let fmi = run(&Config {
            h,
            t_end: 2.0,
            ..cfg
        })
        .unwrap();
        let mut ctl = inprocess::default_controller(n, seed);
        let direct = inprocess::run(&inprocess::robot(n), &mut ctl, h, 2000);
        let mse = fmi.mse.unwrap();
        assert!(
            (mse - direct.mse).abs() <= 1e-12 * direct.mse,
            "{c}: {mse:e} {:e}",
            direct.mse
        );
        assert_eq!(fmi.max_abs_u, direct.max_abs_u, "{c}");
    }
}

/// A load step (`--load-step`, the batch's `load_step`) reaches the plant's
/// tau_L inputs at the right sample: the FMI loop agrees with the in-process
/// loop that adds the same torque to the plant model directly, and the load
/// changes the run.
#[test]
fn a_load_step_reaches_the_plant() {
    use flexjoint_cosim::LoadStep;
    let (t_end, gamma) = (6.0, 0.2);
    let steps = (t_end / 1e-4_f64).round() as usize;
    let base = paper(
        Config::new(archive("RnnDscController"), archive("FlexJointPlant")),
        1,
    )
    .set(Target::Controller, "paper.gamma", Value::Number(gamma));
    let loaded = Config {
        t_end,
        load_step: Some(LoadStep { t: 2.0, tau_l: 5.0 }),
        ..base.clone()
    };
    let fmi = run(&loaded).unwrap();
    let mut ctl = inprocess::controller(1, gamma, 0);
    let direct = inprocess::run_with_load(
        &inprocess::robot(1),
        &mut ctl,
        1e-4,
        steps,
        Some((2.0, 5.0)),
    );
    let mse = fmi.mse.unwrap();
    assert!(
        (mse - direct.mse).abs() <= 1e-12 * direct.mse,
        "{mse:e} vs {:e}",
        direct.mse
    );
    assert!((fmi.max_abs_u - direct.max_abs_u).abs() <= 1e-9 * direct.max_abs_u);
    let unloaded = run(&Config { t_end, ..base }).unwrap();
    let free = unloaded.mse.unwrap();
    // The start transient dominates both MSEs; the load moves it by ~1.5 %.
    assert!(
        (mse - free).abs() > 1e-3 * free,
        "the load must show in the error: {mse:e} vs {free:e}"
    );
    // Holding 5 N.m against the link needs |u| near Mgl + 5 after the step.
    let late = fmi.max_abs_u_after_1s.unwrap();
    assert!(
        late > 5.0 && late > unloaded.max_abs_u_after_1s.unwrap(),
        "{late}"
    );
    // 60 000 samples end at t = 5.9999 s: nothing from 6 s on.
    assert_eq!(fmi.max_abs_u_after_6s, None);
    // A bad load step is a set-up error naming it, not a run.
    let bad = Config {
        load_step: Some(LoadStep {
            t: f64::NAN,
            tau_l: 1.0,
        }),
        ..loaded
    };
    assert!(run(&bad).unwrap_err().contains("load step"));
}
