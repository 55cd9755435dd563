//! A fixed amount of one kind of work, for instruction counting under
//! callgrind (`flexjoint-cosim/benches/callgrind.py` runs it twice with different
//! step counts and takes the difference, which removes loading and set-up):
//!
//!   steps inprocess STEPS      the paper's closed loop without FMI
//!   steps native STEPS         the same loop through FMI (the runner)
//!   steps native-default STEPS the loop of the default controller through FMI
//!   steps native-sensors STEPS the three-FMU loop plant -> JointSensors -> controller
//!                              (target/ssp/FlexJointLoopSensors.ssp, the sensors' defaults)
//!   steps ctrl-abi STEPS       default controller updates through the C ABI (set x, get u, do step)
//!   steps ctrl-abi-paper STEPS the same with the paper's law
//!   steps ctrl-abi-arm7 STEPS  FlexJointArm7_RnnDsc's updates through the C ABI (n = 7, 1e-3 s)
//!   steps ctrl-abi-arm7-composite STEPS  the same of FlexJointArm7_Composite
//!   steps ctrl-inproc STEPS    the default controller's updates in process (the pipeline)
//!   steps plant-abi STEPS      plant fmi2DoStep of 1e-4 s (n = 1)
//!   steps plant-inproc STEPS   one RK4 step of 1e-4 s in process (n = 1)
//!   steps sensors-abi STEPS    JointSensors through the C ABI (set q, dq, qf, dqf; get the
//!                              four measurements; fmi2DoStep), the archive's defaults
//!   steps sensors-inproc STEPS the same samples in process (`Sensors::output`, `advance`)
//!   steps deriv N STEPS        plant right-hand side for an N-link chain
//!
//! Archives are read from target/fmu/ (FLEXJOINT_FMU_DIR overrides).

use test_support::archives;
use test_support::inprocess;
use test_support::plant_fixture;

use archives::{archive, init};
use plant_fixture::{state_away_from_rest, ConstantTorque};

use flexjoint_control::SineReference;
use flexjoint_cosim::ssp_file::SspArchive;
use flexjoint_cosim::{run_loop, run_system, Config, Fmu, Target, Value};
use flexjoint_dynamics::{derivatives, Inputs, Rk4, Robot, Workspace};
use flexjoint_sensors::{SensorParams, Sensors};
use std::hint::black_box;

const H: f64 = 1e-4;

fn state_row(t: f64) -> [f64; 4] {
    let (qd, dqd, _) = SineReference::default().eval(t);
    let p = 3.0 * t;
    let q = qd + 0.01 * p.sin();
    let dq = dqd + 0.03 * p.cos();
    [q, dq, q + 0.001, dq]
}

/// `steps` samples of the archive `name` (n = 1, its defaults) through the C
/// ABI: set q, dq, qf, dqf from [`state_row`], get `outputs`, fmi2DoStep.
fn abi_samples(
    name: &str,
    instance: &str,
    settings: &[(&str, f64)],
    outputs: &[&str],
    steps: usize,
) -> Vec<f64> {
    let fmu = Fmu::load(archive(name)).unwrap();
    let mut c = fmu.instantiate(instance, false).unwrap();
    init(&mut c, settings);
    let vr_in = c.vrs(&["q[1]", "dq[1]", "qf[1]", "dqf[1]"]).unwrap();
    let vr_out = c.vrs(outputs).unwrap();
    let mut y = vec![0.0; outputs.len()];
    for k in 0..steps {
        let t = k as f64 * H;
        c.set_real_raw(&vr_in, &state_row(t));
        c.get_real_raw(&vr_out, &mut y);
        assert!(c.do_step_raw(t, H).is_ok());
    }
    y
}

/// `steps` updates of the FlexJointArm7 controller `name` (its defaults, n =
/// 7) through the C ABI at its design step 1e-3 s: each sample is the controller's last
/// reference plus a small offset (motors 1 mrad ahead, velocities from the
/// reference's differences), so the loop stays tracked and the law, the
/// arm's coupled prediction and the flat point run as in a real loop.
fn arm7_samples(name: &str, steps: usize) -> Vec<f64> {
    const N: usize = 7;
    let h = 1e-3;
    let fmu = Fmu::load(archive(name)).unwrap();
    let mut c = fmu.instantiate("controller", false).unwrap();
    init(&mut c, &[]);
    let names = |stem: &str| -> Vec<String> { (1..=N).map(|i| format!("{stem}[{i}]")).collect() };
    let inputs: Vec<String> = ["q", "dq", "qf", "dqf"]
        .iter()
        .flat_map(|s| names(s))
        .collect();
    let outputs: Vec<String> = ["u", "q_d"].iter().flat_map(|s| names(s)).collect();
    let vr_in = c.vrs(&inputs).unwrap();
    let vr_out = c.vrs(&outputs).unwrap();
    let mut y = vec![0.0; 2 * N];
    assert!(c.get_real_raw(&vr_out, &mut y).is_ok());
    let mut qd_prev: Vec<f64> = y[N..].to_vec();
    let mut x = vec![0.0; 4 * N];
    for k in 0..steps {
        let t = k as f64 * h;
        for i in 0..N {
            let q = y[N + i] + 1e-4 * (3.0 * t + i as f64).sin();
            let dq = (y[N + i] - qd_prev[i]) / h;
            x[i] = q;
            x[N + i] = dq;
            x[2 * N + i] = q + 1e-3;
            x[3 * N + i] = dq;
        }
        qd_prev.copy_from_slice(&y[N..]);
        c.set_real_raw(&vr_in, &x);
        assert!(c.get_real_raw(&vr_out, &mut y).is_ok());
        assert!(c.do_step_raw(t, h).is_ok(), "step {k}");
    }
    y
}

/// `steps` steps of the closed loop RnnDscController -> FlexJointPlant
/// through FMI (the runner), the controller with `settings`.
fn native_loop(settings: &[(&str, f64)], steps: usize) {
    let (cp, pp) = (archive("RnnDscController"), archive("FlexJointPlant"));
    let (cf, pf) = (Fmu::load(&cp).unwrap(), Fmu::load(&pp).unwrap());
    let mut c = cf.instantiate("controller", false).unwrap();
    let mut p = pf.instantiate("plant", false).unwrap();
    init(&mut c, settings);
    init(&mut p, &[]);
    let mut cfg = Config::new(&cp, &pp);
    cfg.t_end = steps as f64 * H;
    black_box(run_loop(&mut c, &mut p, &cfg).unwrap());
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let mode = args.first().map(String::as_str).unwrap_or("");
    let num = |i: usize| -> usize {
        args.get(i).and_then(|s| s.parse().ok()).unwrap_or_else(|| {
            eprintln!("usage: steps MODE [N] STEPS (see the source)");
            std::process::exit(2)
        })
    };
    match mode {
        "inprocess" => {
            let steps = num(1);
            let robot = inprocess::robot(1);
            let mut ctl = inprocess::controller(1, 0.2, 0);
            black_box(inprocess::run(&robot, &mut ctl, H, steps));
        }
        "native" => native_loop(
            &[
                ("law", 2.0),
                ("u_max[1]", f64::INFINITY),
                ("paper.gamma", 0.2),
            ],
            num(1),
        ),
        "native-default" => native_loop(&[], num(1)),
        "native-sensors" => {
            let steps = num(1);
            let ssp = archives::fmu_dir()
                .parent()
                .expect("target/fmu has a parent")
                .join("ssp/FlexJointLoopSensors.ssp");
            let a = SspArchive::load(&ssp).unwrap();
            let mut cfg = Config::new(&a.path, &a.path);
            cfg.t_end = steps as f64 * H;
            cfg.settings = a.parameters.clone();
            cfg.settings.push((
                Target::Either,
                "controller.sp.gamma".into(),
                Value::Number(0.2),
            ));
            black_box(run_system(&a.system().unwrap(), &cfg).unwrap());
        }
        "ctrl-abi" => {
            let outputs = ["u[1]", "q_d[1]"];
            black_box(abi_samples(
                "RnnDscController",
                "controller",
                &[],
                &outputs,
                num(1),
            ));
        }
        "ctrl-abi-arm7" => {
            black_box(arm7_samples("FlexJointArm7_RnnDsc", num(1)));
        }
        "ctrl-abi-arm7-composite" => {
            black_box(arm7_samples("FlexJointArm7_Composite", num(1)));
        }
        "ctrl-abi-paper" => {
            let outputs = ["u[1]", "q_d[1]"];
            let paper = [
                ("law", 2.0),
                ("u_max[1]", f64::INFINITY),
                ("paper.gamma", 0.2),
            ];
            black_box(abi_samples(
                "RnnDscController",
                "controller",
                &paper,
                &outputs,
                num(1),
            ));
        }
        "ctrl-inproc" => {
            let steps = num(1);
            let mut ctl = inprocess::default_controller(1, 0);
            let mut inputs = [0.0; 7];
            let mut u = 0.0;
            for k in 0..steps {
                let t = k as f64 * H;
                inputs[..4].copy_from_slice(&state_row(t));
                ctl.set_inputs(black_box(&inputs));
                u = ctl.u()[0];
                ctl.step(t, H).unwrap();
            }
            black_box(u);
        }
        "plant-abi" => {
            let steps = num(1);
            let pf = Fmu::load(archive("FlexJointPlant")).unwrap();
            let mut p = pf.instantiate("plant", false).unwrap();
            init(&mut p, &[("u[1]", 0.1)]);
            for k in 0..steps {
                assert!(p.do_step_raw(k as f64 * H, H).is_ok());
            }
        }
        "plant-inproc" => {
            let steps = num(1);
            let robot = Robot::paper_single_link();
            let mut ws = Workspace::new(1);
            let mut rk = Rk4::new(4);
            let mut x = [0.0; 4];
            let (u, z) = ([0.1], [0.0]);
            let inp = Inputs {
                u: &u,
                tau_l: &z,
                tau_e: &z,
            };
            for _ in 0..steps {
                rk.step(&robot, &mut ws, black_box(&mut x), &inp, H);
            }
            black_box(x);
        }
        "sensors-abi" => {
            let outputs = ["q_meas[1]", "dq_meas[1]", "qf_meas[1]", "dqf_meas[1]"];
            black_box(abi_samples(
                "JointSensors",
                "sensors",
                &[],
                &outputs,
                num(1),
            ));
        }
        "sensors-inproc" => {
            let steps = num(1);
            let mut s = Sensors::new(SensorParams::reference(1)).unwrap();
            s.start(&state_row(0.0)).unwrap();
            let mut y = [0.0; 4];
            for k in 0..steps {
                let x = state_row(k as f64 * H);
                s.output(black_box(&x), &mut y).unwrap();
                s.advance(&x, H).unwrap();
            }
            black_box(y);
        }
        "deriv" => {
            let n = num(1);
            let steps = num(2);
            let robot = Robot::benchmark_chain(n);
            let mut ws = Workspace::new(n);
            let x = state_away_from_rest(n);
            let mut dx = vec![0.0; 4 * n];
            let torque = ConstantTorque::new(n, 0.1);
            let inp = torque.inputs();
            for _ in 0..steps {
                derivatives(&robot, &mut ws, black_box(&x), black_box(&inp), &mut dx);
                black_box(&dx);
            }
        }
        _ => {
            eprintln!("usage: steps MODE [N] STEPS (see the source)");
            std::process::exit(2)
        }
    }
}
