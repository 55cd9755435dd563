use super::test_helpers::{assert_state_near, rk4_steps};
use super::*;

/// The paper's single link, RK4 with 100 sub-steps of `h` (the gravity
/// torque evaluated at each sub-step: independent of the predictor, which
/// holds it over a step).
fn plant_step(x: &mut [f64; 4], u: f64, h: f64) {
    joint_step(&NominalJoint::paper(), x, u, h)
}

fn joint_step(nom: &NominalJoint, x: &mut [f64; 4], u: f64, h: f64) {
    let f = |x: [f64; 4]| {
        [
            x[1],
            (nom.k * (x[2] - x[0]) - nom.fv * x[1] - nom.mgl * x[0].sin()) / nom.inertia,
            x[3],
            (u - nom.b * x[3] - nom.k * (x[2] - x[0])) / nom.j,
        ]
    };
    let sub = 100;
    *x = rk4_steps(f, *x, h / sub as f64, sub);
}

fn inputs_of(x: &[f64; 4]) -> [f64; 7] {
    [x[0], x[1], x[2], x[3], 0.0, 0.0, 0.0]
}

fn controller(p: ControllerParams) -> Controller {
    Controller::new(p, 0.0).unwrap()
}

#[test]
fn sampled_u_does_not_follow_inputs_set_after_the_step() {
    let mut c = controller(ControllerParams::rnn_dsc(1));
    assert_eq!(c.timing(), OutputTiming::Sampled);
    c.set_inputs(&[0.0; 7]);
    let u0 = c.u()[0];
    c.step(0.0, 1e-3).unwrap();
    let u1 = c.u()[0];
    c.set_inputs(&[0.2, 1.0, 0.2, 1.0, 0.0, 0.0, 0.0]);
    assert_eq!(c.u()[0].to_bits(), u1.to_bits(), "fixed by the step");
    assert!(u0.is_finite() && u1.is_finite());
    // Feedthrough: u follows the inputs at once.
    let mut p = ControllerParams::rnn_dsc(1);
    p.timing = Some(OutputTiming::Feedthrough);
    let mut f = controller(p);
    f.set_inputs(&[0.0; 7]);
    f.step(0.0, 1e-3).unwrap();
    let a = f.u()[0];
    f.set_inputs(&[0.01, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]);
    assert_ne!(f.u()[0], a);
}

/// Directly wired to the plant, a sampled controller gives the same torques
/// in the contract's order (set the inputs, read u, step) and in a Jacobi
/// master's (set the inputs, step, read u after the step), bit for bit.
#[test]
fn sampled_timing_gives_the_same_loop_in_both_orchestrations() {
    let h = 1e-3;
    let steps = 2000;
    // Gauss-Seidel.
    let mut c = controller(ControllerParams::rnn_dsc(1));
    let mut x = [0.0; 4];
    let mut gs = Vec::new();
    c.set_inputs(&inputs_of(&x));
    for k in 0..steps {
        let t = k as f64 * h;
        c.set_inputs(&inputs_of(&x));
        let u = c.u()[0];
        gs.push(u);
        c.step(t, h).unwrap();
        plant_step(&mut x, u, h);
    }
    // Jacobi: the plant steps on the u the controller published after its
    // previous step; the controller on the state the plant published.
    let mut c = controller(ControllerParams::rnn_dsc(1));
    let mut x = [0.0; 4];
    let mut u_conn = c.u()[0];
    let mut x_conn = x;
    let mut jac = Vec::new();
    for k in 0..steps {
        let t = k as f64 * h;
        jac.push(u_conn);
        let u = u_conn;
        plant_step(&mut x, u, h);
        c.set_inputs(&inputs_of(&x_conn));
        c.step(t, h).unwrap();
        u_conn = c.u()[0];
        x_conn = x;
    }
    for (k, (a, b)) in gs.iter().zip(&jac).enumerate() {
        assert_eq!(a.to_bits(), b.to_bits(), "sample {k}: {a} against {b}");
    }
    assert!(
        gs.iter().any(|u| u.abs() > 10.0),
        "the start plan drives the joint"
    );
}

/// On the nominal model the prediction carries a measurement to the time the
/// torque acts at: the state the law acts on equals the plant's true state
/// there, for a fresh measurement and for one two steps old (stamped).
#[test]
fn the_prediction_reaches_the_true_state_on_the_nominal_plant() {
    let h = 1e-3;
    // Without gravity the nominal joint is linear and the prediction exact.
    let nom = NominalJoint {
        mgl: 0.0,
        ..NominalJoint::paper()
    };
    for age in [0usize, 2] {
        let mut p = ControllerParams::rnn_dsc(1);
        p.nominal = vec![nom];
        let mut c = controller(p);
        let mut x = [0.0; 4];
        let mut history = vec![x];
        for k in 0..400 {
            let t = k as f64 * h;
            let sampled = history[history.len().saturating_sub(1 + age)];
            c.set_inputs(&inputs_of(&sampled));
            c.set_stamp(t - (age.min(k) as f64) * h);
            let u = c.u()[0];
            c.step(t, h).unwrap();
            joint_step(&nom, &mut x, u, h);
            history.push(x);
            if k > age {
                assert_state_near(c.state(), &x, 1e-9, &format!("age {age}, step {k}"));
            }
        }
    }
}

#[test]
fn an_inconsistent_first_sample_restarts_the_controller_once() {
    // The robot is at q = qf = 0.3; the master's connections start at 0.
    let h = 1e-3;
    let mut c = controller(ControllerParams::rnn_dsc(1));
    let q0: f64 = 0.3;
    let x = [q0, 0.0, q0 + 0.98 * q0.sin() / 100.0, 0.0];
    c.set_inputs(&[0.0; 7]);
    assert_eq!(c.step(0.0, h).unwrap(), StepNote::None);
    c.set_inputs(&inputs_of(&x));
    match c.step(h, h).unwrap() {
        StepNote::Warning(w) => assert!(w.contains("restarted"), "{w}"),
        other => panic!("no restart: {other:?}"),
    }
    assert_eq!(c.restarts(), 1);
    // The plan now starts from the robot: q_cmd at the restart is q0.
    let q_cmd = c.q_cmd()[0];
    assert!((q_cmd - q0).abs() < 0.01, "q_cmd {q_cmd}");
    // A consistent start does not restart.
    let mut c = controller(ControllerParams::rnn_dsc(1));
    c.set_inputs(&inputs_of(&x));
    for k in 0..50 {
        c.set_inputs(&inputs_of(&x));
        c.step(k as f64 * h, h).unwrap();
    }
    assert_eq!(c.restarts(), 0);
}

/// A joint whose reference moves about `q0` from there (`q_d = q0 + 0.5 sin 2t`).
fn controller_from(q0: f64, law: LawKind) -> Controller {
    controller(params_from(q0, law))
}

fn params_from(q0: f64, law: LawKind) -> ControllerParams {
    let mut p = match law {
        LawKind::Composite => ControllerParams::composite(1),
        _ => ControllerParams::rnn_dsc(1),
    };
    p.law = law;
    p.refs[0] = SineReference {
        amplitude: 0.5,
        omega: 2.0,
        offset: q0,
        ..SineReference::default()
    };
    p
}

#[test]
fn a_masters_unset_first_samples_are_replaced_by_the_robot_at_its_start() {
    // The robot starts at rest at its pose, its motor where its link is; the
    // master's connections start at 0 (fmpy's simulate_ssp).
    let h = 1e-3;
    for law in [LawKind::Sp, LawKind::Composite] {
        let x0 = [0.3, 0.0, 0.3, 0.0];
        let mut unset = controller_from(0.3, law);
        let mut given = controller_from(0.3, law);
        // In the contract's order; `unset` gets the master's zeros at t = 0.
        let mut x = x0;
        for k in 0..200 {
            let t = k as f64 * h;
            unset.set_inputs(&if k == 0 { [0.0; 7] } else { inputs_of(&x) });
            given.set_inputs(&inputs_of(&x));
            let u = given.u()[0];
            assert_eq!(unset.u()[0].to_bits(), u.to_bits(), "{law:?} at step {k}");
            match (k, unset.step(t, h).unwrap()) {
                (0, StepNote::Event(w)) => assert!(w.contains("unset"), "{w}"),
                (0, other) => panic!("{law:?}: no note of the unset sample: {other:?}"),
                (_, note) => assert_eq!(note, StepNote::None, "{law:?} at step {k}"),
            }
            given.step(t, h).unwrap();
            plant_step(&mut x, u, h);
        }
        assert_eq!(unset.restarts(), 0);
    }
}

/// A Jacobi loop (each side steps on the other's outputs of the step
/// before) of the single link from rest at 0.3 rad, 0.6 s. `unset`: its
/// connections start at 0, so the controller's first sample is zeros (else
/// the robot's). `first` is the torque the plant gets in its first step
/// (None: the controller's, as a master that sets it before the plant
/// steps; Some(v): v, as fmpy's 0). The controller's torque after each step.
fn zero_start_loop(law: LawKind, unset: bool, first: Option<f64>) -> Vec<f64> {
    let h = 1e-3;
    let mut c = controller_from(0.3, law);
    let mut x = [0.3, 0.0, 0.3, 0.0];
    let mut us = Vec::new();
    let mut u_plant = 0.0;
    for k in 0..600 {
        let t = k as f64 * h;
        c.set_inputs(&if k == 0 && unset {
            [0.0; 7]
        } else {
            inputs_of(&x)
        });
        if k == 0 {
            u_plant = first.unwrap_or(c.u()[0]);
        }
        c.step(t, h).unwrap();
        plant_step(&mut x, u_plant, h);
        u_plant = c.u()[0];
        us.push(u_plant);
    }
    us
}

#[test]
fn a_first_step_the_robot_went_without_torque_is_returned_in_the_next() {
    for law in [LawKind::Sp, LawKind::Composite] {
        let u0 = controller_from(0.3, law).u()[0];
        assert!(u0.abs() > 1.0, "{law:?}: a start that needs torque: {u0}");
        let given = zero_start_loop(law, true, None);
        let lost = zero_start_loop(law, true, Some(0.0));
        // Delivered: nothing returned, the loop of a first sample that was the robot's.
        let measured = zero_start_loop(law, false, None);
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&given), bits(&measured), "{law:?}");
        // Lost: the first step's impulse (u0 h) comes back within 0.1 s,
        // all at once where the limit leaves room (the composite), else as
        // the plan leaves the limit (the real-loop law's planned start is
        // at u_max); besides it, the law's own answer to the motor's missing
        // momentum is a few per cent.
        let returned: f64 = (1..=100).map(|k| lost[k] - given[k]).sum();
        assert!(
            (returned - u0).abs() < 0.05 * u0.abs(),
            "{law:?}: returned {returned}, lost {u0}"
        );
        assert!(lost.iter().all(|u| u.abs() <= 50.0), "{law:?}: past u_max");
    }
}

#[test]
fn a_robot_that_does_stand_at_zero_away_from_its_reference_restarts_the_controller() {
    // Taken for unset connections for its first samples, then restarted from.
    let h = 1e-3;
    let mut c = controller_from(0.3, LawKind::Sp);
    for k in 0..UNSET_SAMPLES_MAX {
        c.set_inputs(&[0.0; 7]);
        assert!(
            matches!(c.step(k as f64 * h, h).unwrap(), StepNote::Event(w) if w.contains("unset"))
        );
    }
    c.set_inputs(&[0.0; 7]);
    match c.step(UNSET_SAMPLES_MAX as f64 * h, h).unwrap() {
        StepNote::Warning(w) => assert!(w.contains("restarted"), "{w}"),
        other => panic!("no restart: {other:?}"),
    }
    assert_eq!(c.restarts(), 1);
    // The plan starts from the robot where it is: q_cmd at 0.
    assert!(c.q_cmd()[0].abs() < 0.01, "q_cmd {}", c.q_cmd()[0]);
    // A measurement is never taken for unset connections again.
    for k in UNSET_SAMPLES_MAX + 1..20 {
        c.set_inputs(&[0.0; 7]);
        assert_eq!(c.step(k as f64 * h, h).unwrap(), StepNote::None);
    }
}

#[test]
fn a_robot_at_zero_whose_reference_starts_elsewhere_is_measured_as_it_is() {
    // The paper's two-link run: the arm at 0, the reference 0.5 sin(2t + 1)
    // about 0; the first sample is the robot's, not a master's zeros.
    let h = 1e-3;
    let mut p = ControllerParams::rnn_dsc(1);
    p.refs[0] = SineReference {
        amplitude: 0.5,
        phase: 1.0,
        ..SineReference::default()
    };
    let mut c = controller(p);
    let mut x = [0.0; 4];
    for k in 0..100 {
        c.set_inputs(&inputs_of(&x));
        let u = c.u()[0];
        assert_eq!(c.step(k as f64 * h, h).unwrap(), StepNote::None, "step {k}");
        plant_step(&mut x, u, h);
    }
    assert_eq!(c.restarts(), 0);
}

#[test]
fn a_step_outside_the_laws_domain_is_refused_with_the_domain_named() {
    let mut c = controller(ControllerParams::rnn_dsc(1));
    match c.step(0.0, 0.05) {
        Err(StepError::Refused(m)) => {
            assert!(m.contains("0.05") && m.contains("1.00e-2"), "{m}");
            assert!(
                m.contains("real-loop") || m.contains("singular-perturbation"),
                "{m}"
            );
        }
        other => panic!("{other:?}"),
    }
    let mut p = ControllerParams::rnn_dsc(1);
    p.law = LawKind::Paper;
    let mut c = controller(p);
    assert!(matches!(c.step(0.0, 5e-3), Err(StepError::Refused(_))));
    let mut c = controller(ControllerParams::composite(1));
    assert!(c.step(0.0, 0.05).is_ok(), "the composite works at 20 Hz");
}

#[test]
fn a_lost_loop_is_discarded_with_the_joint_named() {
    let mut c = controller(ControllerParams::rnn_dsc(1));
    c.set_inputs(&[0.0; 7]);
    c.step(0.0, 1e-3).unwrap();
    // A measurement the loop cannot be in: 2 rad off (a jump would restart
    // within the start window, so past it).
    let mut t = 1e-3;
    for _ in 0..600 {
        c.set_inputs(&[0.0; 7]);
        c.step(t, 1e-3).unwrap();
        t += 1e-3;
    }
    c.set_inputs(&[2.0, 0.0, 2.0, 0.0, 0.0, 0.0, 0.0]);
    match c.step(t, 1e-3) {
        Err(StepError::Discard(m)) => assert!(m.contains("q[1]") && m.contains("e_max"), "{m}"),
        other => panic!("{other:?}"),
    }
}

#[test]
fn dropouts_are_held_counted_and_a_long_run_is_discarded() {
    let h = 1e-3;
    let mut c = controller(ControllerParams::rnn_dsc(1));
    let mut t = 0.0;
    let mut step = |c: &mut Controller, q: f64| {
        c.set_inputs(&[q, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]);
        let r = c.step(t, h);
        t += h;
        r
    };
    step(&mut c, 0.0).unwrap();
    for k in 1..=10 {
        match step(&mut c, f64::NAN) {
            Ok(StepNote::Warning(w)) => assert!(
                w.contains("q[1] = NaN") && w.contains(&format!("{k} in a row")),
                "{w}"
            ),
            other => panic!("{other:?}"),
        }
    }
    assert_eq!(c.dropouts(), 10);
    match step(&mut c, f64::NAN) {
        Err(StepError::Discard(m)) => assert!(
            m.contains("11 consecutive") && m.contains("dropout_limit = 10"),
            "{m}"
        ),
        other => panic!("{other:?}"),
    }
    // After a valid sample the run starts again from 0.
    let mut c = controller(ControllerParams::rnn_dsc(1));
    step(&mut c, 0.0).unwrap();
    for _ in 0..5 {
        step(&mut c, f64::NAN).unwrap();
    }
    assert_eq!(step(&mut c, 0.0).unwrap(), StepNote::None);
    assert!(matches!(
        step(&mut c, f64::INFINITY),
        Ok(StepNote::Warning(_))
    ));
    // The error policy refuses at once.
    let mut p = ControllerParams::rnn_dsc(1);
    p.dropouts.policy = DropoutPolicy::Error;
    let mut c = controller(p);
    step(&mut c, 0.0).unwrap();
    match step(&mut c, f64::NAN) {
        Err(StepError::Refused(m)) => assert!(
            m.contains("q[1] = NaN") && m.contains("dropout_policy"),
            "{m}"
        ),
        other => panic!("{other:?}"),
    }
}

/// A saved state continues bit for bit, in both timings.
#[test]
fn state_round_trip_continues_bit_for_bit() {
    for timing in [OutputTiming::Sampled, OutputTiming::Feedthrough] {
        let mut p = ControllerParams::rnn_dsc(1);
        p.timing = Some(timing);
        p.velocity_estimation = true;
        let mut a = controller(p.clone());
        let h = 1e-3;
        let mut x = [0.0; 4];
        for k in 0..300 {
            a.set_inputs(&inputs_of(&x));
            a.set_stamp(k as f64 * h);
            let u = a.u()[0];
            a.step(k as f64 * h, h).unwrap();
            plant_step(&mut x, u, h);
        }
        let mut s = Vec::new();
        a.write_state(&mut s);
        let mut b = controller(p.clone());
        b.read_state(&s).unwrap();
        for k in 300..400 {
            for c in [&mut a, &mut b] {
                c.set_inputs(&inputs_of(&x));
                c.set_stamp(k as f64 * h);
            }
            let (ua, ub) = (a.u()[0], b.u()[0]);
            assert_eq!(ua.to_bits(), ub.to_bits(), "{timing:?} step {k}");
            a.step(k as f64 * h, h).unwrap();
            b.step(k as f64 * h, h).unwrap();
            plant_step(&mut x, ua, h);
        }
        // Refusals name what is wrong.
        let mut c = controller(p.clone());
        assert!(c.read_state(&s[..s.len() - 1]).is_err());
        assert!(c
            .read_state(&[1.0, 2.0])
            .unwrap_err()
            .contains("not a controller state"));
        let mut longer = s.clone();
        longer.push(0.0);
        assert!(c.read_state(&longer).unwrap_err().contains("after its end"));
    }
}

/// The paper's law's step rule takes its s2 loop gain with
/// `paper.loop_inertia` where it is set, else with `nom_I`: 0 and `nom_I`
/// itself give the same torques bit for bit; at 2e-3 s the paper's joint
/// has `h c G1` = 0.26 at M = `nom_I` = 0.1, under the cap of 0.3, and a
/// quarter of that inertia (1.04) is capped, which changes the torque.
#[test]
fn the_paper_laws_loop_inertia_is_nom_i_unless_set() {
    let run = |loop_inertia: f64, h: f64| {
        let mut p = ControllerParams::rnn_dsc(1);
        p.law = LawKind::Paper;
        p.u_max = vec![f64::INFINITY];
        p.paper.loop_inertia = vec![loop_inertia];
        let mut c = controller(p);
        let mut x = [0.0; 4];
        let mut us = Vec::new();
        for k in 0..300 {
            c.set_inputs(&inputs_of(&x));
            let u = c.u()[0];
            us.push(u.to_bits());
            c.step(k as f64 * h, h).unwrap();
            plant_step(&mut x, u, h);
        }
        us
    };
    let nom_i = NominalJoint::paper().inertia;
    for h in [1e-4, 2e-3] {
        assert_eq!(run(0.0, h), run(nom_i, h), "h = {h}");
    }
    assert_ne!(run(0.0, 2e-3), run(0.25 * nom_i, 2e-3));
}

/// The reference's flat point is the nominal joint's exact inverse: fed its
/// input (held over steps of 1e-5 s) from its state, the joint, integrated
/// here by RK4 independently of the point's formula, keeps its link on the
/// reference (two sines, so every derivative up to the fourth is in play)
/// and its motor on the point's motor angle.
#[test]
fn the_flat_point_holds_the_nominal_joint_on_its_path() {
    let nom = NominalJoint::for_joints(2)[0];
    let r = SineReference::two_sines();
    let h = 1e-5;
    let (_, x0) = nom.flat_point(&r.derivatives(0.0));
    let mut x = x0;
    let (mut worst_q, mut worst_qf) = (0.0f64, 0.0f64);
    for k in 0..100_000 {
        let t = k as f64 * h;
        let (_, xp) = nom.flat_point(&r.derivatives(t));
        worst_q = worst_q.max((x[0] - xp[0]).abs());
        worst_qf = worst_qf.max((x[2] - xp[2]).abs());
        // The input held over the step is the point's at its middle.
        let (u_mid, _) = nom.flat_point(&r.derivatives(t + 0.5 * h));
        joint_step(&nom, &mut x, u_mid, h);
    }
    assert!(
        worst_q < 1e-6 && worst_qf < 1e-6,
        "q {worst_q:e}, qf {worst_qf:e}"
    );
}

/// On the nominal plant with exact measurements the real-loop law, network
/// off and no planned start, tracks the built-in reference with the flat
/// point fed forward to within a tenth of a milliradian RMS over 3-5 s
/// (3.9e-5; its torque is then the point's input), and without it (the slow
/// model's feedforward alone, the elastic deflection left to the feedback)
/// an order of magnitude worse (2.6e-3).
#[test]
fn the_reference_feedforward_makes_the_nominal_loop_exact() {
    let rms_late = |feedforward: bool| {
        let mut p = ControllerParams::rnn_dsc(1);
        p.sp.gamma_adapt = 0.0;
        p.start_shaping = false;
        p.u_max = vec![f64::INFINITY];
        p.reference_feedforward = feedforward;
        let mut c = controller(p);
        let h = 1e-3;
        let mut x = [0.0; 4];
        let mut sum = 0.0;
        let mut count = 0;
        for k in 0..5000 {
            let t = k as f64 * h;
            c.set_inputs(&inputs_of(&x));
            let u = c.u()[0];
            if t >= 3.0 {
                sum += (x[0] - c.q_d()[0]).powi(2);
                count += 1;
            }
            c.step(t, h).unwrap();
            plant_step(&mut x, u, h);
        }
        (sum / count as f64).sqrt()
    };
    let (with, without) = (rms_late(true), rms_late(false));
    assert!(with < 1e-4, "with the flat point: {with:e} rad RMS");
    assert!(
        without > 10.0 * with,
        "without: {without:e}, with: {with:e}"
    );
}
