//! The adapter through the export layer's `Model` trait: the variable table,
//! `resources/controller.toml` and its `[defaults]`, parameters and their
//! refusals, dropouts, the two timings, FMU state; the parameter table of
//! `params.rs`.

use super::*;
use flexjoint_control::{LawKind, OutputTiming};
use model_description::to_xml;

/// Loads a controller from `text` as its `resources/controller.toml`, in a
/// folder of its own (tests run on parallel threads; two loads of the same
/// text must not share one).
fn load(text: &str) -> Result<(ControllerFmu, Table<CtrlVar>), String> {
    static LOADS: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
    let k = LOADS.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let dir = std::env::temp_dir().join(format!("fmu-controller-{}-{k}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join(RESOURCE_FILE), text).unwrap();
    let r = ControllerFmu::load(&dir);
    let _ = std::fs::remove_dir_all(&dir);
    r
}

fn archive(law: &str, n: usize) -> (ControllerFmu, Table<CtrlVar>) {
    load(&format!(
        "model_identifier = \"X\"\nlaw = \"{law}\"\nn = {n}\n"
    ))
    .unwrap()
}

/// The tag of variable `name` in `t`.
fn tag(t: &Table<CtrlVar>, name: &str) -> CtrlVar {
    let i = t
        .description
        .variables
        .iter()
        .position(|v| v.name == name)
        .unwrap_or_else(|| panic!("no variable {name}"));
    t.tags[i]
}

/// The model description of `archive(law, n)`, checked, as XML.
fn checked_xml(law: &str, n: usize) -> String {
    let (_, t) = archive(law, n);
    t.description.check().unwrap();
    to_xml(&t.description)
}

fn assert_declares(xml: &str, names: &[&str]) {
    for name in names {
        assert!(xml.contains(&format!("name=\"{name}\"")), "missing {name}");
    }
}

#[test]
fn the_tables_declare_the_contracts_names_and_are_consistent() {
    let xml = checked_xml("rnn-dsc", 2);
    assert_declares(
        &xml,
        &[
            "q[2]",
            "dq[1]",
            "qf[2]",
            "dqf[1]",
            "q_ref[1]",
            "dq_ref[2]",
            "ddq_ref[1]",
            "t_meas",
            "u[1]",
            "u[2]",
            "q_d[1]",
            "e[2]",
            "q_cmd[1]",
            "dropouts",
            "law",
            "seed",
            "u_max[1]",
            "e_max",
            "dropout_policy",
            "dropout_limit",
            "output_timing",
            "sp.gamma",
            "sp.k1[2]",
            "sp.K_v[1]",
            "sp.Gamma",
            "sp.hidden",
            "paper.gamma",
            "paper.tau2",
            "paper.Gamma1",
            "paper.hidden",
            "paper.K_nom[2]",
            "paper.gain_s2[1]",
            "nom_I[2]",
            "start_shaping",
        ],
    );
    for gone in ["command_filtered", "cf_law", "cf_omega", "tau2", "sp_k1[1]"] {
        assert!(
            !xml.contains(&format!("name=\"{gone}\"")),
            "still declares {gone}"
        );
    }
    let xml = checked_xml("composite", 1);
    assert_declares(
        &xml,
        &[
            "slow_law",
            "inertia[1]",
            "mgl[1]",
            "damping[1]",
            "omega_n[1]",
            "zeta[1]",
            "K_v[1]",
            "K_i[1]",
            "T_t[1]",
            "start_feedforward",
            "t_meas",
        ],
    );
    assert!(!xml.contains("name=\"sp.k1[1]\"") && !xml.contains("name=\"law\""));
    for n in 1..=3 {
        for law in ["rnn-dsc", "composite"] {
            archive(law, n).1.description.check().unwrap();
        }
    }
}

#[test]
fn the_defaults_are_the_math_crates_and_the_start_values_say_them() {
    let (c, t) = archive("rnn-dsc", 1);
    assert_eq!(c.settings, ControllerParams::rnn_dsc(1));
    let xml = to_xml(&t.description);
    let var = |name: &str| {
        let at = xml.find(&format!("name=\"{name}\"")).unwrap();
        xml[at..at + xml[at..].find("</ScalarVariable>").unwrap()].to_string()
    };
    assert!(
        var("u_max[1]").contains("start=\"50.0\""),
        "{}",
        var("u_max[1]")
    );
    assert!(var("law").contains("start=\"1\""), "{}", var("law"));
    assert!(
        var("t_meas").contains("start=\"-INF\""),
        "{}",
        var("t_meas")
    );
    let (c, _) = archive("composite", 2);
    assert_eq!(c.settings, ControllerParams::composite(2));
}

const COMPOSITE3: &str = r#"
model_identifier = "X_Composite"
law = "composite"
n = 3
[defaults]
inertia = [1.6, 0.44, 0.1067]
mgl = [20.6, 4.9, 0.49]
damping = [2.5, 1.9, 1.2]
omega_n = [10.2, 16.7, 46.4]
K_v = [10.2, 10, 9]
ref_amplitude = [0.5, 0.5, 0.5]
"#;

#[test]
fn defaults_of_the_resource_file_are_applied() {
    let (c, t) = load(COMPOSITE3).unwrap();
    let s = &c.settings;
    assert_eq!(s.composite.slow.inertia, [1.6, 0.44, 0.1067]);
    assert_eq!(s.composite.k_v, [10.2, 10.0, 9.0]); // integers accepted for Reals
    assert_eq!(s.refs[2].amplitude, 0.5);
    // Untouched parameters keep the math crate's defaults.
    assert_eq!(s.composite.zeta, [1.0; 3]);
    let xml = to_xml(&t.description);
    let at = xml.find("name=\"inertia[3]\"").unwrap();
    assert!(xml[at..at + 400].contains("start=\"0.1067\""));
    let f: ControllerFile = toml::from_str(COMPOSITE3).unwrap();
    let back: ControllerFile = toml::from_str(&toml::to_string(&f).unwrap()).unwrap();
    assert_eq!(f, back);
    let (c, _) = load(
        "model_identifier = \"X\"\nlaw = \"rnn-dsc\"\nn = 2\n[defaults]\n\"sp.gamma\" = 0.3\n\"sp.hidden\" = 12\nlaw = 2\n\"paper.K_nom\" = [90.0, 150.0]\n",
    )
    .unwrap();
    let s = &c.settings;
    assert_eq!((s.sp.gamma, s.sp.hidden), (0.3, 12));
    assert_eq!(
        (s.law, s.paper.k_nom.clone()),
        (LawKind::Paper, vec![90.0, 150.0])
    );
}

#[test]
fn invalid_defaults_name_the_key() {
    let err = |defaults: &str| {
        let text = format!(
            "model_identifier = \"X\"\nlaw = \"composite\"\nn = 3\n[defaults]\n{defaults}\n"
        );
        match load(&text) {
            Ok(_) => panic!("accepted: {defaults}"),
            Err(e) => e,
        }
    };
    let cases: [(&str, &[&str]); 9] = [
        ("inertia = [1.0, 2.0]", &["defaults.inertia", "3 values"]),
        ("inertia = 1.0", &["defaults.inertia", "array"]),
        (
            "inertia = [1.0, \"x\", 2.0]",
            &["defaults.inertia[2]", "number"],
        ),
        (
            "\"sp.gamma\" = 0.2",
            &["defaults.sp.gamma", "not a parameter"],
        ),
        ("slow_law = 1.5", &["defaults.slow_law", "whole number"]),
        (
            "external_reference = 1",
            &["defaults.external_reference", "true or false"],
        ),
        ("mgl = [1.0, nan, 1.0]", &["defaults.mgl"]),
        ("inertia = [1.0, -2.0, 1.0]", &["[defaults]", "inertia[2]"]),
        ("ref_amplitude = [0.5, inf, 0.5]", &["ref_amplitude[2]"]),
    ];
    for (entry, said) in cases {
        let e = err(entry);
        assert!(said.iter().all(|s| e.contains(s)), "{entry}: {e}");
    }
    let Err(e) = load("model_identifier = \"X\"\nlaw = \"composite\"\nn = 1\ndefault = 1\n") else {
        panic!("accepted an unknown key")
    };
    assert!(e.contains("default"), "{e}");
    let Err(e) = load("model_identifier = \"X\"\nlaw = \"rnn\"\nn = 1\n") else {
        panic!("accepted an unknown law")
    };
    assert!(e.contains("'rnn'"), "{e}");
}

#[test]
fn invalid_parameters_name_the_fmu_variable() {
    let (mut c, t) = archive("rnn-dsc", 2);
    c.set_real(tag(&t, "sp.k1[2]"), -1.0);
    let e = c.exit_initialization(0.0).unwrap_err();
    assert!(e.contains("sp.k1[2]") && !e.contains("sp.k1[1]"), "{e}");
    let (mut c, t) = archive("rnn-dsc", 2);
    c.set_real(tag(&t, "u_max[2]"), 0.0);
    assert!(c.exit_initialization(0.0).unwrap_err().contains("u_max[2]"));
    let (mut c, t) = archive("rnn-dsc", 1);
    let e = c.set_integer(tag(&t, "law"), 3).unwrap_err();
    assert!(
        e.contains("law") && e.contains("1 (the real-loop RNN-DSC) or 2"),
        "{e}"
    );
    let e = c.set_integer(tag(&t, "dropout_limit"), 0).unwrap_err();
    assert!(e.contains("dropout_limit"), "{e}");
    let (mut c, t) = archive("composite", 1);
    assert!(c
        .set_integer(tag(&t, "slow_law"), 7)
        .unwrap_err()
        .contains("slow_law"));
}

/// Runs `steps` of 1 ms on the paper's link (semi-implicit Euler: enough to
/// exercise the adapter), reading u `reads` times per step; returns the u's.
fn closed_loop(
    c: &mut ControllerFmu,
    t0: usize,
    steps: usize,
    reads: usize,
    x: &mut [f64; 4],
) -> Vec<f64> {
    let h = 1e-3;
    let mut us = Vec::new();
    for k in t0..t0 + steps {
        for (j, v) in x.iter().enumerate() {
            c.set_real(CtrlVar::Input(j), *v);
        }
        let mut u = f64::NAN;
        for _ in 0..reads {
            u = c.get_real(CtrlVar::U(0));
        }
        us.push(u);
        assert!(matches!(c.do_step(k as f64 * h, h), StepOutcome::Ok));
        let ddq = (100.0 * (x[2] - x[0]) - 0.98 * x[0].sin() - x[1]) / 0.1;
        let ddqf = u - x[3] - 100.0 * (x[2] - x[0]);
        x[1] += h * ddq;
        x[3] += h * ddqf;
        x[0] += h * x[1];
        x[2] += h * x[3];
    }
    us
}

#[test]
fn reading_u_twice_and_saving_the_state_change_nothing() {
    for law in [1, 2] {
        let (mut a, t) = archive("rnn-dsc", 1);
        a.set_integer(tag(&t, "law"), law).unwrap();
        a.exit_initialization(0.0).unwrap();
        let mut b = a.clone();
        let (mut xa, mut xb) = ([0.0; 4], [0.0; 4]);
        let once = closed_loop(&mut a, 0, 200, 1, &mut xa);
        let twice = closed_loop(&mut b, 0, 200, 2, &mut xb);
        assert!(
            once.iter()
                .zip(&twice)
                .all(|(x, y)| x.to_bits() == y.to_bits()),
            "law {law}"
        );
        assert!(once.iter().any(|u| u.abs() > 1.0));
        // Save, restore into a fresh instance, continue: the same torques.
        let mut w = StateWriter::default();
        a.save(&mut w);
        let (mut r, _) = archive("rnn-dsc", 1);
        r.restore(&mut StateReader::new(&w.bytes)).unwrap();
        let mut xr = xa;
        let next_a = closed_loop(&mut a, 200, 50, 1, &mut xa);
        let next_r = closed_loop(&mut r, 200, 50, 1, &mut xr);
        assert!(
            next_a
                .iter()
                .zip(&next_r)
                .all(|(x, y)| x.to_bits() == y.to_bits()),
            "law {law}"
        );
    }
}

#[test]
fn the_default_law_is_sampled_and_the_papers_follows_its_inputs() {
    let (mut c, t) = archive("rnn-dsc", 1);
    c.exit_initialization(0.0).unwrap();
    assert!(matches!(c.do_step(0.0, 1e-3), StepOutcome::Ok));
    let u = c.get_real(CtrlVar::U(0));
    c.set_real(CtrlVar::Input(0), 0.05);
    assert_eq!(c.get_real(CtrlVar::U(0)).to_bits(), u.to_bits());
    let (mut c, _) = archive("rnn-dsc", 1);
    c.set_integer(tag(&t, "law"), 2).unwrap();
    c.set_real(tag(&t, "u_max[1]"), f64::INFINITY);
    c.exit_initialization(0.0).unwrap();
    assert!(matches!(c.do_step(0.0, 1e-4), StepOutcome::Ok));
    let u = c.get_real(CtrlVar::U(0));
    c.set_real(CtrlVar::Input(0), 0.05);
    assert_ne!(c.get_real(CtrlVar::U(0)), u);
}

#[test]
fn a_dropout_is_held_warned_and_counted() {
    let (mut c, t) = archive("rnn-dsc", 1);
    c.exit_initialization(0.0).unwrap();
    assert!(matches!(c.do_step(0.0, 1e-3), StepOutcome::Ok));
    c.set_real(CtrlVar::Input(0), f64::NAN);
    match c.do_step(1e-3, 1e-3) {
        StepOutcome::Warning(w) => assert!(w.contains("q[1] = NaN"), "{w}"),
        other => panic!("{other:?}"),
    }
    assert_eq!(c.get_integer(tag(&t, "dropouts")), 1);
    assert!(c.get_real(CtrlVar::U(0)).is_finite());
    assert!(
        c.get_real(CtrlVar::E(0)).is_finite(),
        "e uses the held value"
    );
}

#[test]
fn a_step_outside_the_domain_is_an_error_naming_it() {
    let (mut c, _) = archive("rnn-dsc", 1);
    c.exit_initialization(0.0).unwrap();
    match c.do_step(0.0, 0.05) {
        StepOutcome::Error(m) => assert!(m.contains("0.05") && m.contains("step domain"), "{m}"),
        other => panic!("{other:?}"),
    }
}

// The parameter table (params.rs).
#[test]
fn every_name_is_declared_once_per_archive() {
    for kind in [ArchiveKind::RnnDsc, ArchiveKind::Composite] {
        let t = kind.table(3, false);
        let names: Vec<String> = (0..t.len()).map(|k| t.fmu_name(k)).collect();
        let mut sorted = names.clone();
        sorted.sort();
        sorted.dedup();
        assert_eq!(sorted.len(), names.len(), "{kind:?}: a name twice");
    }
}

#[test]
fn the_defaults_pass_the_range_checks_and_round_trip() {
    for kind in [ArchiveKind::RnnDsc, ArchiveKind::Composite] {
        for n in [1, 2, 7] {
            let t = kind.table(n, false);
            let s = kind.defaults(n);
            t.validate(&s).unwrap();
            let mut r = kind.defaults(n);
            r.e_max = 99.0;
            t.set_values(&mut r, &t.values(&s)).unwrap();
            assert_eq!(r, s, "{kind:?} n = {n}");
        }
    }
}

#[test]
fn integers_map_to_the_math_crates_values() {
    let t = ArchiveKind::RnnDsc.table(1, false);
    let mut s = ArchiveKind::RnnDsc.defaults(1);
    let slot = |name| t.slot(name, 0).unwrap();
    assert_eq!(s.law, LawKind::Sp);
    t.set(&mut s, slot("law"), fmi_export::Value::Integer(2))
        .unwrap();
    assert_eq!(s.law, LawKind::Paper);
    t.set(&mut s, slot("seed"), fmi_export::Value::Integer(-3))
        .unwrap();
    assert_eq!(t.get(&s, slot("seed")), fmi_export::Value::Integer(-3));
    t.set(&mut s, slot("output_timing"), fmi_export::Value::Integer(2))
        .unwrap();
    assert_eq!(s.timing, Some(OutputTiming::Feedthrough));
    let e = t
        .set(&mut s, slot("sp.hidden"), fmi_export::Value::Integer(-1))
        .unwrap_err();
    assert!(e.contains("sp.hidden") && e.contains("0..=1000"), "{e}");
    let e = t
        .set(
            &mut s,
            slot("dropout_policy"),
            fmi_export::Value::Integer(3),
        )
        .unwrap_err();
    assert!(e.contains("1 (hold) or 2 (error)"), "{e}");
}

/// A controller whose `controller.toml` names a robot file carries its links
/// as the nominal arm (and declares `coupled_feedforward` last); a missing
/// file, a robot of another joint count and a bad robot are refused at load
/// with the file and the cause named.
#[test]
fn a_robot_file_in_the_resources_is_the_nominal_arm() {
    let two_link = std::fs::read_to_string(
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../robots/two-link.toml"),
    )
    .unwrap();
    let with_robot = |n: usize, robot: Option<&str>| {
        static LOADS: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
        let k = LOADS.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        let dir =
            std::env::temp_dir().join(format!("fmu-controller-arm-{}-{k}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let text = format!(
            "model_identifier = \"X\"\nlaw = \"rnn-dsc\"\nn = {n}\nrobot = \"robot.toml\"\n"
        );
        std::fs::write(dir.join(RESOURCE_FILE), text).unwrap();
        if let Some(r) = robot {
            std::fs::write(dir.join("robot.toml"), r).unwrap();
        }
        let r = ControllerFmu::load(&dir);
        let _ = std::fs::remove_dir_all(&dir);
        r
    };
    let (fmu, table) = with_robot(2, Some(&two_link)).unwrap();
    let arm = fmu.settings.arm.as_ref().expect("the nominal arm");
    assert_eq!(arm.n(), 2);
    assert_eq!(arm.robot().links[1].m, 0.85);
    let last = table.description.variables.last().unwrap();
    assert_eq!(last.name, "coupled_feedforward");
    let (plain, plain_table) = archive("rnn-dsc", 2);
    assert!(plain.settings.arm.is_none());
    assert!(plain_table
        .description
        .variables
        .iter()
        .all(|v| v.name != "coupled_feedforward"));

    let missing = with_robot(2, None).err().unwrap();
    assert!(missing.contains("robot.toml"), "{missing}");
    let wrong_n = with_robot(3, Some(&two_link)).err().unwrap();
    assert!(
        wrong_n.contains("2 joints") && wrong_n.contains("n = 3"),
        "{wrong_n}"
    );
    let bad = with_robot(2, Some(&two_link.replacen("m = 2.0", "m = -2.0", 1)))
        .err()
        .unwrap();
    assert!(bad.contains("robot.toml") && bad.contains("m[1]"), "{bad}");
}
