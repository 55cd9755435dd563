use super::*;
use model_description::{to_xml, Causality};

/// The robot files `cargo xtask bundle` builds the two preset archives from.
fn presets() -> Vec<RobotFile> {
    [
        include_str!("../../robots/paper-single-link.toml"),
        include_str!("../../robots/two-link.toml"),
    ]
    .iter()
    .map(|t| RobotFile::parse(t).unwrap())
    .collect()
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-15 * a.abs().max(b.abs())
}

#[test]
fn robot_files_are_the_contract_presets() {
    for (file, preset) in presets()
        .iter()
        .zip([Robot::paper_single_link(), Robot::two_link_preset()])
    {
        let r = file.robot();
        assert_eq!(r.n(), preset.n());
        assert!(close(r.g, preset.g) && close(r.coulomb_velocity, preset.coulomb_velocity));
        for (a, b) in r.links.iter().zip(&preset.links) {
            for (x, y) in [
                (a.m, b.m),
                (a.l, b.l),
                (a.lc, b.lc),
                (a.inertia, b.inertia),
                (a.k, b.k),
                (a.j, b.j),
                (a.b, b.b),
                (a.fv, b.fv),
                (a.fc, b.fc),
            ] {
                assert!(close(x, y), "{x} vs {y}");
            }
        }
    }
}

#[test]
fn tables_of_the_presets_are_consistent() {
    for file in presets() {
        let t = variables::table(&file);
        t.description.check().unwrap();
        let n = file.link.len();
        // 4n states + 4n derivatives + 3n inputs + 9n link parameters + g,
        // coulomb_velocity, max_step, max_velocity.
        assert_eq!(t.description.variables.len(), 20 * n + 4);
        assert_eq!(t.description.structure.derivatives.len(), 4 * n);
        let outputs = t
            .description
            .variables
            .iter()
            .filter(|v| v.causality == Causality::Output)
            .count();
        assert_eq!(outputs, 4 * n);
    }
}

#[test]
fn contract_names_are_present() {
    let t = variables::table(&presets()[1]);
    let xml = to_xml(&t.description);
    for name in [
        "q[2]",
        "dq[1]",
        "qf[2]",
        "dqf[1]",
        "u[2]",
        "tau_L[1]",
        "tau_E[2]",
        "m[1]",
        "l[2]",
        "lc[1]",
        "I[2]",
        "K[1]",
        "J[2]",
        "B[1]",
        "Fv[2]",
        "Fc[1]",
        "g",
        "der(dqf[2])",
    ] {
        assert!(xml.contains(&format!("name=\"{name}\"")), "missing {name}");
    }
}

#[test]
fn start_values_come_from_the_robot_file() {
    let file = &presets()[0];
    let t = variables::table(file);
    let i = t.description.index_of("I[1]").unwrap() - 1;
    match t.description.variables[i].kind {
        model_description::VarType::Real { start, .. } => assert_eq!(start, Some(0.09)),
        _ => panic!("I[1] is not Real"),
    }
}

#[test]
fn guid_differs_between_presets_and_follows_parameters() {
    let p = presets();
    let g1 = variables::table(&p[0]).description.guid();
    let g2 = variables::table(&p[1]).description.guid();
    assert_ne!(g1, g2);
    let mut changed = p[0].clone();
    changed.link[0].k = 200.0;
    assert_ne!(variables::table(&changed).description.guid(), g1);
}

#[test]
fn robot_file_round_trips_and_rejects_unknown_keys() {
    let f = &presets()[1];
    let back = RobotFile::parse(&f.to_toml()).unwrap();
    assert_eq!(&back, f);
    let three = RobotFile::parse(include_str!("../../robots/three-link-coulomb.toml")).unwrap();
    three.robot().validate().unwrap();
    assert!(RobotFile::parse("g = 9.8\nlink = []\n").is_err());
    let typo = f.to_toml().replacen("Fv", "Fvv", 1);
    assert!(RobotFile::parse(&typo).unwrap_err().contains("Fvv"));
}

/// The paper's single link after initialization at t = 0, its motor torque
/// set to `u`.
fn driven_single_link(u: f64) -> Plant {
    let mut p = Plant::new(Robot::paper_single_link());
    p.exit_initialization(0.0).unwrap();
    p.set_real(PlantVar::U(0), u);
    p
}

#[test]
fn step_rolls_back_a_non_finite_state() {
    let mut p = driven_single_link(1e308);
    let before = p.x.clone();
    match p.do_step(0.0, 1.0) {
        StepOutcome::Discard(msg) => assert!(msg.contains("non-finite"), "{msg}"),
        other => panic!("expected Discard, got {other:?}"),
    }
    assert_eq!(p.x, before);
}

/// A torque the drive cannot have (1e300 N.m) makes the motor velocity leave
/// the declared bound within the step: Discard naming it, the state kept; a
/// run-away that stays finite does not integrate on. Under the bound the
/// same step is taken.
#[test]
fn step_discards_a_state_past_the_velocity_bound() {
    let mut p = driven_single_link(1e300);
    let before = p.x.clone();
    match p.do_step(0.0, 1e-3) {
        StepOutcome::Discard(msg) => {
            assert!(
                msg.contains("dq") && msg.contains("max_velocity = 1000"),
                "{msg}"
            )
        }
        other => panic!("expected Discard, got {other:?}"),
    }
    assert_eq!(p.x, before);
    // 1 N.m for 1 ms: far under the bound.
    let mut p = driven_single_link(1.0);
    assert_eq!(p.do_step(0.0, 1e-3), StepOutcome::Ok);
    // A lower bound applies: 1 N.m reaches 1e-4 rad/s of motor velocity within 1 ms.
    let mut p = Plant::new(Robot::paper_single_link());
    p.set_real(p.parameter("max_velocity").unwrap(), 1e-5);
    p.exit_initialization(0.0).unwrap();
    p.set_real(PlantVar::U(0), 1.0);
    assert!(matches!(p.do_step(0.0, 1e-3), StepOutcome::Discard(_)));
    let mut p = Plant::new(Robot::paper_single_link());
    p.set_real(p.parameter("max_velocity").unwrap(), 0.0);
    assert!(p
        .exit_initialization(0.0)
        .unwrap_err()
        .contains("max_velocity"));
}

#[test]
fn invalid_parameters_name_the_variable() {
    let mut p = Plant::new(Robot::two_link_preset());
    p.set_real(p.parameter("lc[2]").unwrap(), 1.0);
    let e = p.exit_initialization(0.0).unwrap_err();
    assert!(e.contains("lc[2]"), "{e}");
    let mut p = Plant::new(Robot::paper_single_link());
    p.set_real(p.parameter("max_step").unwrap(), 0.0);
    assert!(p.exit_initialization(0.0).unwrap_err().contains("max_step"));
}

/// A resources folder with the arm7 preset, `edit` applied to its URDF and
/// `edit_toml` to its robot file.
fn arm7_resources(
    tag: &str,
    edit: impl Fn(&str) -> String,
    edit_toml: impl Fn(&str) -> String,
) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("fmu-plant-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let urdf = include_str!("../../robots/arm7.urdf");
    let toml = include_str!("../../robots/arm7.toml");
    std::fs::write(dir.join("arm7.urdf"), edit(urdf)).unwrap();
    std::fs::write(dir.join(RESOURCE_FILE), edit_toml(toml)).unwrap();
    dir
}

#[test]
fn the_arm7_resources_load_as_a_seven_joint_arm_starting_at_q0() {
    let dir = arm7_resources("ok", |s| s.to_string(), |s| s.to_string());
    let (mut p, t) = Plant::load(&dir).unwrap();
    t.description.check().unwrap();
    assert_eq!(p.n(), 7);
    assert_eq!(p.get_real(PlantVar::State(3)), -2.356194490192345);
    assert_eq!(p.get_real(PlantVar::State(14 + 3)), -2.356194490192345);
    for name in [
        "Ixz[3]",
        "com_y[4]",
        "payload_m",
        "payload_com_z",
        "K[7]",
        "m[1]",
    ] {
        assert!(t.description.index_of(name).is_some(), "missing {name}");
    }
    p.exit_initialization(0.0).unwrap();
    // A non-physical inertia set as a parameter is refused with its name.
    let (mut p, _) = Plant::load(&dir).unwrap();
    p.set_real(p.parameter("Izz[3]").unwrap(), 10.0); // breaks the triangle inequality
    let e = p.exit_initialization(0.0).unwrap_err();
    assert!(
        e.contains("Ixx[3]") && e.contains("panda_link3") && e.contains("triangle"),
        "{e}"
    );
    // A non-finite component is named itself, not as the tensor's Ixx.
    let (mut p, _) = Plant::load(&dir).unwrap();
    p.set_real(p.parameter("Ixy[3]").unwrap(), f64::INFINITY);
    let e = p.exit_initialization(0.0).unwrap_err();
    assert!(
        e.contains("invalid parameter Ixy[3]") && e.contains("finite"),
        "{e}"
    );
    let (mut p, _) = Plant::load(&dir).unwrap();
    p.set_real(p.parameter("Iyy[3]").unwrap(), -1.0);
    let e = p.exit_initialization(0.0).unwrap_err();
    assert!(
        e.contains("invalid parameter Iyy[3]") && e.contains("> 0"),
        "{e}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// An edit of a text.
type Edit = Box<dyn Fn(&str) -> String>;

/// An edited resource is refused at instantiation with the cause named.
#[test]
fn edited_arm_resources_are_refused_with_the_cause() {
    let cases: [(&str, Edit, Edit, &[&str]); 4] = [
        (
            "prismatic",
            Box::new(|s: &str| {
                s.replacen(
                    "name=\"panda_joint3\" type=\"revolute\"",
                    "name=\"panda_joint3\" type=\"prismatic\"",
                    1,
                )
            }),
            Box::new(|s: &str| s.to_string()),
            &["panda_joint3", "prismatic"],
        ),
        (
            "count",
            Box::new(|s: &str| s.to_string()),
            Box::new(|s: &str| {
                let cut = s.rfind("[[joint]]").unwrap();
                s[..cut].to_string()
            }),
            &["7 movable joints", "6 [[joint]]"],
        ),
        (
            "inertia",
            Box::new(|s: &str| s.replacen("izz=\"0.01083\"", "izz=\"-0.01083\"", 1)),
            Box::new(|s: &str| s.to_string()),
            &["panda_link3", "positive definite"],
        ),
        (
            "missing",
            Box::new(|s: &str| s.to_string()),
            Box::new(|s: &str| s.replace("arm7.urdf", "nothere.urdf")),
            &["nothere.urdf"],
        ),
    ];
    for (tag, edit, edit_toml, words) in cases {
        let dir = arm7_resources(tag, edit, edit_toml);
        let e = Plant::load(&dir).err().expect("refused");
        for w in words {
            assert!(e.contains(w), "{tag}: {e}");
        }
        let _ = std::fs::remove_dir_all(&dir);
    }
}

/// A URDF or a robot file over its bound is refused from its length at
/// fmi2Instantiate's load, naming the bound; a robot file of more joints
/// than an FMU takes is refused naming the count.
#[test]
fn oversized_resources_are_refused_naming_the_bound() {
    let dir = arm7_resources("huge", |s| s.to_string(), |s| s.to_string());
    std::fs::File::create(dir.join("arm7.urdf"))
        .unwrap()
        .set_len(10_000_000)
        .unwrap();
    let t0 = std::time::Instant::now();
    let e = Plant::load(&dir).err().expect("refused");
    assert!(t0.elapsed().as_secs_f64() < 1.0);
    assert!(
        e.ends_with("arm7.urdf of 10000000 bytes exceeds the bound of 4194304 bytes"),
        "{e}"
    );
    std::fs::File::create(dir.join(RESOURCE_FILE))
        .unwrap()
        .set_len(2 << 20)
        .unwrap();
    let e = Plant::load(&dir).err().expect("refused");
    assert!(
        e.ends_with("of 2097152 bytes exceeds the bound of 1048576 bytes"),
        "{e}"
    );
    let link =
        "[[link]]\nm = 1.0\nl = 0.1\nlc = 0.05\nI = 0.01\nK = 100.0\nJ = 1.0\nB = 1.0\nFv = 1.0\n";
    std::fs::write(
        dir.join(RESOURCE_FILE),
        format!("g = 9.8\n{}", link.repeat(65)),
    )
    .unwrap();
    let e = Plant::load(&dir).err().expect("refused");
    assert!(
        e.contains("65 [[link]] tables; at most 64 joints are supported"),
        "{e}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}
