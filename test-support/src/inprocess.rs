//! The closed loop in process, without FMI: the controller pipeline of
//! `flexjoint-control` (the type the controller FMU runs) and the robot of
//! `flexjoint-dynamics` called directly, with the same data flow as the
//! contract's order (plant state -> controller inputs -> u -> RK4 step), the
//! parameters of the archives and the metrics of the runner. An independent
//! check of the FMI path and the baseline of its cost.

use flexjoint_control::{Controller, ControllerParams, DefaultValue, LawKind};
use flexjoint_dynamics::{Inputs, Rk4, Robot, Workspace};

/// What the loop gives (the runner's names).
#[derive(Debug, Clone, Copy)]
pub struct InProcess {
    pub mse: f64,
    pub max_abs_e: f64,
    pub max_abs_u: f64,
    pub max_abs_u_after_0_5s: f64,
}

/// The robot of `FlexJointPlant.fmu` (n = 1) or `FlexJointPlant2.fmu` (n = 2).
pub fn robot(n: usize) -> Robot {
    match n {
        1 => Robot::paper_single_link(),
        2 => Robot::two_link_preset(),
        _ => panic!("no preset for n = {n}"),
    }
}

/// The paper's law as `RnnDscController*.fmu` runs it with `law = 2`,
/// `u_max = INF` (the paper's runs), `paper.gamma` and `seed`.
pub fn controller(n: usize, gamma: f64, seed: u64) -> Controller {
    let mut p = ControllerParams::rnn_dsc(n);
    if n == 2 {
        // RnnDscController2's `paper.K_nom`, `paper.gain_s2`: the design
        // rule's on the two-link preset (`cargo xtask bundle`).
        let design = flexjoint_control::RobotDesign::planar(&robot(2));
        for (name, v) in design.rnn_dsc_gains() {
            if let flexjoint_control::DefaultValue::PerJoint(v) = v {
                match name {
                    "paper.K_nom" => p.paper.k_nom = v,
                    "paper.gain_s2" => p.paper.gain_s2 = v,
                    _ => {}
                }
            }
        }
    }
    p.law = LawKind::Paper;
    p.u_max = vec![f64::INFINITY; n];
    p.paper.gamma = gamma;
    p.seed = seed;
    Controller::new(p, 0.0).expect("valid parameters")
}

/// `RnnDscController*.fmu` with its defaults and `seed`: the law's own for
/// n = 1; for n = 2 the `[defaults]` `cargo xtask bundle` writes into
/// RnnDscController2 (the design rule's on the two-link preset), applied
/// by the controller archive's own parameter table, with the preset's arm.
pub fn default_controller(n: usize, seed: u64) -> Controller {
    let mut p = if n == 2 {
        let design = flexjoint_control::RobotDesign::planar(&robot(2));
        let defaults = design.preset_defaults(design.rnn_dsc_gains());
        let table: toml::Table = defaults
            .iter()
            .map(|(k, v)| {
                let v = match v {
                    DefaultValue::Real(x) => toml::Value::Float(*x),
                    DefaultValue::PerJoint(x) => {
                        toml::Value::Array(x.iter().map(|x| toml::Value::Float(*x)).collect())
                    }
                    DefaultValue::Bool(b) => toml::Value::Boolean(*b),
                    DefaultValue::Integer(i) => toml::Value::Integer(*i),
                };
                (k.to_string(), v)
            })
            .collect();
        // The archive carries the preset's robot file: its links are the
        // controller's nominal arm.
        let arm = flexjoint_control::NominalArm::new(
            flexjoint_dynamics::spatial::SpatialRobot::from_planar(&robot(2)),
        )
        .expect("the preset is valid");
        fmu_controller::ControllerFile {
            model_identifier: "RnnDscController2".into(),
            law: "rnn-dsc".into(),
            n,
            robot: Some("robot.toml".into()),
            defaults: Some(table),
        }
        .settings(Some(arm))
        .expect("the rule's defaults apply")
        .2
    } else {
        ControllerParams::rnn_dsc(n)
    };
    p.seed = seed;
    Controller::new(p, 0.0).expect("valid parameters")
}

/// Runs `steps` samples of step `h` from rest.
pub fn run(robot: &Robot, ctl: &mut Controller, h: f64, steps: usize) -> InProcess {
    run_with_load(robot, ctl, h, steps, None)
}

/// [`run`] with an external load `tau_L = tau` on every joint from sample
/// time `t_step` on (`load = Some((t_step, tau))`), held over each step.
pub fn run_with_load(
    robot: &Robot,
    ctl: &mut Controller,
    h: f64,
    steps: usize,
    load: Option<(f64, f64)>,
) -> InProcess {
    let n = robot.n();
    let mut tau_l = vec![0.0; n];
    let mut ws = Workspace::new(n);
    let mut rk4 = Rk4::new(4 * n);
    let mut x = vec![0.0; 4 * n];
    let mut inputs = vec![0.0; 7 * n];
    let mut u = vec![0.0; n];
    let mut qd = vec![0.0; n];
    let zero = vec![0.0; n];
    let (mut sum_e2, mut max_e, mut max_u, mut max_u_late) = (0.0, 0.0f64, 0.0f64, 0.0f64);
    let late = (0.5 / h - 1e-9).ceil() as usize;
    // The plant FMU's internal step: ceil(h / max_step) RK4 steps.
    let sub = (h / 1e-4 - 1e-9).ceil().max(1.0) as usize;
    for k in 0..steps {
        let t = k as f64 * h;
        inputs[..4 * n].copy_from_slice(&x);
        ctl.set_inputs(&inputs);
        u.copy_from_slice(ctl.u());
        qd.copy_from_slice(ctl.q_d());
        for i in 0..n {
            let e = x[i] - qd[i];
            sum_e2 += e * e;
            max_e = max_e.max(e.abs());
            let a = u[i].abs();
            max_u = max_u.max(a);
            if k >= late {
                max_u_late = max_u_late.max(a);
            }
        }
        ctl.step(t, h).expect("a completed step");
        if let Some((t_step, tau)) = load {
            tau_l.fill(if t >= t_step - 1e-12 { tau } else { 0.0 });
        }
        let plant_inputs = Inputs {
            u: &u,
            tau_l: &tau_l,
            tau_e: &zero,
        };
        for _ in 0..sub {
            rk4.step(robot, &mut ws, &mut x, &plant_inputs, h / sub as f64);
        }
    }
    InProcess {
        mse: sum_e2 / (steps * n) as f64,
        max_abs_e: max_e,
        max_abs_u: max_u,
        max_abs_u_after_0_5s: max_u_late,
    }
}
