//! The SSP archives of `cargo xtask bundle` run by the general master:
//! the same numbers as the contract's two-FMU loop, parameter bindings and
//! `--set`s applied, bad systems refused with the cause named.

mod common;

use common::archives::{archive, fmu_dir};
use flexjoint_cosim::ssp_file::SspArchive;
use flexjoint_cosim::{run, run_system, Config, Target, Value};

fn ssp(name: &str) -> std::path::PathBuf {
    let p = fmu_dir()
        .parent()
        .expect("target/fmu has a parent")
        .join(format!("ssp/{name}.ssp"));
    assert!(p.exists(), "{}: run cargo xtask bundle first", p.display());
    p
}

fn same(a: &flexjoint_cosim::Outcome, b: &flexjoint_cosim::Outcome) {
    assert_eq!(a.mse.map(f64::to_bits), b.mse.map(f64::to_bits));
    assert_eq!(a.max_abs_u.to_bits(), b.max_abs_u.to_bits());
    assert_eq!(a.max_abs_e.to_bits(), b.max_abs_e.to_bits());
    assert_eq!((a.samples, a.n, a.diverged), (b.samples, b.n, b.diverged));
    assert_eq!(a.message, b.message);
}

#[test]
fn the_loops_as_ssp_give_the_two_fmu_loops_numbers_to_the_bit() {
    for (system, controller, plant) in [
        ("FlexJointLoop", "RnnDscController", "FlexJointPlant"),
        (
            "FlexJointLoopComposite",
            "CompositeController",
            "FlexJointPlant",
        ),
        ("FlexJointLoop2", "RnnDscController2", "FlexJointPlant2"),
    ] {
        let a = SspArchive::load(ssp(system)).unwrap();
        assert_eq!(a.duration(), Some(10.0));
        let mut cfg = Config::new(archive(controller), archive(plant));
        cfg.t_end = 2.0;
        cfg.settings = vec![(Target::Either, "plant.K[1]".into(), Value::Number(80.0))];
        let direct = run(&cfg).unwrap();
        let mut sc = cfg.clone();
        sc.settings.splice(0..0, a.parameters.clone());
        let via_ssp = run_system(&a.system().unwrap(), &sc).unwrap();
        same(&direct, &via_ssp);
        assert!(direct.mse.unwrap() > 0.0);
    }
}

#[test]
fn settings_name_the_component_and_unknown_names_are_refused() {
    let a = SspArchive::load(ssp("FlexJointLoop")).unwrap();
    let sys = a.system().unwrap();
    let mut cfg = Config::new(&a.path, &a.path);
    cfg.t_end = 0.01;
    cfg.settings = vec![(Target::Either, "nope".into(), Value::Number(1.0))];
    let e = run_system(&sys, &cfg).err().unwrap();
    assert!(e.contains("nope") && e.contains("neither"), "{e}");
    cfg.settings = vec![(Target::Either, "u_max[1]".into(), Value::Number(1.0))];
    let limited = run_system(&sys, &cfg).unwrap();
    assert!(limited.max_abs_u <= 1.0, "{}", limited.max_abs_u);
    cfg.settings = vec![(Target::Either, "sensors.x".into(), Value::Number(1.0))];
    let e = run_system(&sys, &cfg).err().unwrap();
    assert!(e.contains("sensors.x"), "{e}");
}
