use super::*;
use model_description::to_xml;

fn table_for(law: Law, n: usize) -> Table<CtrlVar> {
    let c = Controller::new(law, n);
    variables::table("X", &c.params)
}

#[test]
fn contract_names_are_present() {
    let xml = to_xml(&table_for(Law::RnnDsc, 2).description);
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
            "external_reference",
            "ref_amplitude[1]",
            "ref_omega[2]",
            "ref_phase[1]",
            "ref_offset[2]",
            "u[1]",
            "u[2]",
            "q_d[1]",
            "e[2]",
            "gamma",
            "tau2",
            "tau3",
            "tau4",
            "Gamma1",
            "Gamma2",
            "hidden",
            "seed",
            "K_nom[2]",
            "u_max[1]",
            "command_filtered",
        ],
    );
    let xml = to_xml(&table_for(Law::Composite, 1).description);
    assert_declares(
        &xml,
        &[
            "law",
            "inertia[1]",
            "mgl[1]",
            "damping[1]",
            "omega_n[1]",
            "zeta[1]",
            "K_v[1]",
        ],
    );
}

#[test]
fn tables_are_consistent() {
    for law in [Law::RnnDsc, Law::Composite] {
        for n in [1, 2, 3] {
            table_for(law, n).description.check().unwrap();
        }
    }
}

/// One semi-implicit Euler step of the paper's single link (K = 100,
/// Mgl = 0.98, I = 0.1, J = B = Fv = 1), state `[q, dq, qf, dqf]`, `u` held.
pub(crate) fn paper_link_euler(x: &mut [f64; 4], u: f64, h: f64) {
    let ddq = (100.0 * (x[2] - x[0]) - 0.98 * x[0].sin() - x[1]) / 0.1;
    let ddqf = u - x[3] - 100.0 * (x[2] - x[0]);
    x[1] += h * ddq;
    x[3] += h * ddqf;
    x[0] += h * x[1];
    x[2] += h * x[3];
}

/// Asserts that `xml` declares a variable of each name.
fn assert_declares(xml: &str, names: &[&str]) {
    for name in names {
        assert!(xml.contains(&format!("name=\"{name}\"")), "missing {name}");
    }
}

/// A closed loop on the paper's single link written here (semi-implicit
/// Euler is enough to check the adapter's sequencing); `reads` is how many
/// times u is read per step (at least once).
fn closed_loop(c: &mut Controller, steps: usize, reads: usize) -> Vec<f64> {
    let h = 1e-4;
    let mut x = [0.0f64; 4];
    let mut us = Vec::new();
    for k in 0..steps {
        let t = k as f64 * h;
        for (j, v) in x.iter().enumerate() {
            c.set_real(CtrlVar::Input(j), *v);
        }
        let mut u = f64::NAN;
        for _ in 0..reads {
            u = c.get_real(CtrlVar::U(0));
        }
        us.push(u);
        assert_eq!(c.do_step(t, h), StepOutcome::Ok);
        paper_link_euler(&mut x, u, h);
    }
    us
}

#[test]
fn reading_u_twice_does_not_change_the_run() {
    let mut a = Controller::new(Law::RnnDsc, 1);
    a.exit_initialization(0.0).unwrap();
    let mut b = a.clone();
    let once = closed_loop(&mut a, 200, 1);
    let twice = closed_loop(&mut b, 200, 2);
    assert_eq!(once.len(), twice.len());
    for (x, y) in once.iter().zip(&twice) {
        assert_eq!(x.to_bits(), y.to_bits());
    }
    assert!(once.iter().any(|u| u.abs() > 1.0));
}

#[test]
fn save_restore_replays_bit_for_bit() {
    let mut a = Controller::new(Law::RnnDsc, 1);
    a.exit_initialization(0.0).unwrap();
    closed_loop(&mut a, 50, 1);
    let mut b = restored(&a, Law::RnnDsc);
    let mut a2 = a.clone();
    for c in [&mut a2, &mut b] {
        c.set_real(CtrlVar::Input(0), 0.01);
    }
    assert_same_u(&mut a2, &mut b);
    assert_eq!(a2.do_step(50e-4, 1e-4), StepOutcome::Ok);
    assert_eq!(b.do_step(50e-4, 1e-4), StepOutcome::Ok);
    assert_same_u(&mut a2, &mut b);
}

/// A controller of `law` restored from `c`'s saved FMU state.
pub(crate) fn restored(c: &Controller, law: Law) -> Controller {
    let mut w = StateWriter::default();
    c.save(&mut w);
    let mut d = Controller::new(law, 1);
    d.restore(&mut StateReader::new(&w.bytes)).unwrap();
    d
}

/// Asserts that two controllers give the same u[1] to the bit.
pub(crate) fn assert_same_u(a: &mut Controller, b: &mut Controller) {
    assert_eq!(
        a.get_real(CtrlVar::U(0)).to_bits(),
        b.get_real(CtrlVar::U(0)).to_bits()
    );
}

#[test]
fn u_is_clipped_to_u_max() {
    let mut c = Controller::new(Law::Composite, 1);
    let s = c.params.slot("u_max", 0);
    c.set_real(CtrlVar::Param(s), 0.5);
    c.exit_initialization(0.0).unwrap();
    c.set_real(CtrlVar::Input(0), -1.0);
    assert_eq!(c.get_real(CtrlVar::U(0)), 0.5);
    c.set_real(CtrlVar::Input(0), 1.0);
    assert_eq!(c.get_real(CtrlVar::U(0)), -0.5);
}

#[test]
fn built_in_reference_and_error() {
    let mut c = Controller::new(Law::Composite, 1);
    c.exit_initialization(0.0).unwrap();
    assert_eq!(c.do_step(0.0, 0.25), StepOutcome::Ok);
    c.set_real(CtrlVar::Input(0), 0.1);
    let qd = c.get_real(CtrlVar::QD(0));
    assert_eq!(qd, (2.0f64 * 0.25).sin());
    assert_eq!(c.get_real(CtrlVar::E(0)), 0.1 - qd);
}

#[test]
fn invalid_parameters_name_the_variable() {
    let mut c = Controller::new(Law::RnnDsc, 1);
    let s = c.params.slot("tau3", 0);
    c.set_real(CtrlVar::Param(s), -1.0);
    assert!(c.exit_initialization(0.0).unwrap_err().contains("tau3"));
    let mut c = Controller::new(Law::RnnDsc, 2);
    let s = c.params.slot("u_max", 1);
    c.set_real(CtrlVar::Param(s), 0.0);
    assert!(c.exit_initialization(0.0).unwrap_err().contains("u_max[2]"));
    let mut c = Controller::new(Law::Composite, 1);
    let s = c.params.slot("law", 0);
    c.set_integer(CtrlVar::Param(s), 7);
    assert!(c.exit_initialization(0.0).unwrap_err().contains("law"));
}

#[test]
fn command_filtered_law_with_a_limit_and_the_shaped_start() {
    // cf_law 1 (default): the singular-perturbation RNN-DSC; 2: the command-filtered
    // backstepping variant.
    for (cf_law, kind) in [(1, LawKind::SpRnnDsc), (2, LawKind::CfRnnDsc)] {
        let mut c = Controller::new(Law::RnnDsc, 1);
        for (name, v) in [("u_max", 50.0), ("command_filtered", 1.0)] {
            let s = c.params.slot(name, 0);
            c.set_real(CtrlVar::Param(s), v);
        }
        let s = c.params.slot("cf_law", 0);
        c.set_integer(CtrlVar::Param(s), cf_law);
        c.exit_initialization(0.0).unwrap();
        assert_eq!(c.kind, Some(kind));
        let us = closed_loop(&mut c, 3000, 1);
        assert!(us.iter().all(|u| u.abs() <= 50.0));
        // The plan uses up to start_margin u_max = 45 N.m.
        assert!(us.iter().any(|u| u.abs() >= 44.0), "cf_law {cf_law}");
        // At 0.3 s the law tracks the plan, the outputs report the requested sine.
        let qd = c.get_real(CtrlVar::QD(0));
        let qc = c.get_real(CtrlVar::QCmd(0));
        assert_eq!(qd, (2.0f64 * 0.3).sin());
        assert!(
            (qc - qd).abs() > 1e-6 && (qc - qd).abs() < 0.05,
            "{qc} vs {qd}"
        );
        // Save/restore rebuilds the plan from its start state.
        let mut d = restored(&c, Law::RnnDsc);
        assert_eq!(d.get_real(CtrlVar::QCmd(0)).to_bits(), qc.to_bits());
        assert_same_u(&mut d, &mut c);
    }
}

#[test]
fn singular_perturbation_law_rederives_on_a_changed_step() {
    let mut c = Controller::new(Law::RnnDsc, 1);
    for (name, v) in [("u_max", 50.0), ("command_filtered", 1.0)] {
        let s = c.params.slot(name, 0);
        c.set_real(CtrlVar::Param(s), v);
    }
    c.exit_initialization(0.0).unwrap();
    assert!(matches!(c.do_step(0.0, 1e-3), StepOutcome::Ok));
    // canHandleVariableCommunicationStepSize: a changed step is accepted (the law
    // derives its step-dependent gains again), in both directions.
    assert!(matches!(c.do_step(1e-3, 2e-3), StepOutcome::Ok));
    assert!(matches!(c.do_step(3e-3, 5e-4), StepOutcome::Ok));
    assert!(c.get_real(CtrlVar::U(0)).is_finite());
    // An invalid sp_ parameter is named at initialization.
    let mut c = Controller::new(Law::RnnDsc, 1);
    let s = c.params.slot("command_filtered", 0);
    c.set_real(CtrlVar::Param(s), 1.0);
    let s = c.params.slot("sp_k1", 0);
    c.set_real(CtrlVar::Param(s), -1.0);
    let e = c.exit_initialization(0.0).unwrap_err();
    assert!(e.contains("sp_k1[1]"), "{e}");
}

#[test]
fn start_shaping_defaults_and_inactive_cases() {
    let flag = |law, n| Controller::new(law, n).params.flag("start_shaping");
    assert!(flag(Law::RnnDsc, 1));
    assert!(!flag(Law::RnnDsc, 2));
    assert!(!flag(Law::Composite, 1));
    // Defaults (u_max = INF) or the paper's DSC: q_cmd is q_d.
    for cf in [0.0, 1.0] {
        let mut c = Controller::new(Law::RnnDsc, 1);
        let s = c.params.slot("command_filtered", 0);
        c.set_real(CtrlVar::Param(s), cf);
        c.exit_initialization(0.0).unwrap();
        c.set_real(CtrlVar::Input(0), 0.2);
        assert_eq!(c.get_real(CtrlVar::QCmd(0)), c.get_real(CtrlVar::QD(0)));
    }
    let xml = to_xml(&table_for(Law::RnnDsc, 1).description);
    assert_declares(
        &xml,
        &[
            "q_cmd[1]",
            "cf_omega",
            "cf_zeta",
            "cf_kappa",
            "cf_Gamma1",
            "cf_Gamma2",
            "start_shaping",
            "start_time",
            "start_margin",
            "nom_I[1]",
        ],
    );
    let xml = to_xml(&table_for(Law::Composite, 1).description);
    assert_declares(&xml, &["K_i[1]", "T_t[1]", "q_cmd[1]"]);
}
