//! The contract's closed loop of a controller and a plant FMU.
//!
//! At each communication point t_k = k h: read the plant outputs
//! q, dq, qf, dqf -> set them as the controller's inputs -> read the
//! controller's u and q_d -> set the plant's u -> fmi2DoStep(t_k, h) on
//! the controller, then on the plant. The metrics are computed exactly as
//! `scripts/cosim.py` computes them (same operations in the same order),
//! so the two masters give bit-identical numbers for the same binaries.

use crate::fmi::{Fmu, Instance, Status, Value};
use std::io::Write;
use std::path::PathBuf;
use std::time::Instant;

/// Where a `--set NAME=VALUE` goes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Target {
    Controller,
    Plant,
    /// Whichever FMU has the variable (an error if both have it).
    Either,
}

/// One closed-loop run.
#[derive(Debug, Clone)]
pub struct Config {
    pub controller: PathBuf,
    pub plant: PathBuf,
    /// Communication step (s).
    pub h: f64,
    /// Stop time (s): round(t_end / h) samples.
    pub t_end: f64,
    /// Start and parameter values, set in this order before initialization.
    pub settings: Vec<(Target, String, Value)>,
    /// |e| beyond this (rad) counts as diverged (`lost_at`).
    pub e_limit: f64,
    /// Keep t, q, q_d, u of every sample in the result.
    pub record: bool,
    /// Print the FMUs' log messages to stderr.
    pub echo_log: bool,
    /// A load torque step on the plant's `tau_L` inputs (as `scripts/cosim.py`'s `tau_l`).
    pub load_step: Option<LoadStep>,
}

/// The external load torque `tau_L[i] = tau_l` on every joint from `t` on
/// (0 before), set at every communication point after `u` (the orchestration
/// of `scripts/reproduce_limits.py`'s load-step cases).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LoadStep {
    /// Time of the step (s); the sample at t_k >= t - 1e-12 already carries it.
    pub t: f64,
    /// Torque on each joint (N.m).
    pub tau_l: f64,
}

impl LoadStep {
    /// The load at sample time `t`.
    pub fn at(&self, t: f64) -> f64 {
        if t >= self.t - 1e-12 {
            self.tau_l
        } else {
            0.0
        }
    }
}

impl Config {
    /// The paper's run: h = 1e-4 s, 10 s, e_limit 10 rad, no recording.
    pub fn new(controller: impl Into<PathBuf>, plant: impl Into<PathBuf>) -> Config {
        Config {
            controller: controller.into(),
            plant: plant.into(),
            h: 1e-4,
            t_end: 10.0,
            settings: Vec::new(),
            e_limit: 10.0,
            record: false,
            echo_log: false,
            load_step: None,
        }
    }

    /// Adds a setting (builder style).
    pub fn set(mut self, target: Target, name: &str, value: Value) -> Config {
        self.settings.push((target, name.to_string(), value));
        self
    }
}

/// Samples of a recorded run, n columns each (row-major, one row per sample).
#[derive(Debug, Clone, Default)]
pub struct Series {
    pub n: usize,
    pub t: Vec<f64>,
    pub q: Vec<f64>,
    pub q_d: Vec<f64>,
    pub u: Vec<f64>,
}

impl Series {
    /// Writes `t, q[i].., q_d[i].., e[i].., u[i]..` every `every` samples
    /// (values in Rust's shortest round-trip form).
    pub fn write_csv(&self, w: &mut impl Write, every: usize) -> std::io::Result<()> {
        let n = self.n;
        let mut head = vec!["t".to_string()];
        for s in ["q", "q_d", "e", "u"] {
            for i in 1..=n {
                head.push(format!("{s}[{i}]"));
            }
        }
        writeln!(w, "{}", head.join(","))?;
        for k in (0..self.t.len()).step_by(every.max(1)) {
            write!(w, "{}", self.t[k])?;
            let row = k * n..(k + 1) * n;
            for x in &self.q[row.clone()] {
                write!(w, ",{x}")?;
            }
            for x in &self.q_d[row.clone()] {
                write!(w, ",{x}")?;
            }
            for (a, b) in self.q[row.clone()].iter().zip(&self.q_d[row.clone()]) {
                write!(w, ",{}", a - b)?;
            }
            for x in &self.u[row] {
                write!(w, ",{x}")?;
            }
            writeln!(w)?;
        }
        Ok(())
    }
}

/// What a run gives; the fields of `scripts/cosim.py`'s result.
#[derive(Debug, Clone, Default)]
pub struct Outcome {
    pub samples: usize,
    pub dt: f64,
    pub n: usize,
    /// An FMU refused a step (or a get/set failed).
    pub discarded: bool,
    /// Discarded, or |e| > e_limit at some sample.
    pub diverged: bool,
    pub diverged_at: Option<f64>,
    pub lost_at: Option<f64>,
    pub discarded_at: Option<f64>,
    pub message: String,
    /// Mean of e^2 over all samples and joints (None if discarded).
    pub mse: Option<f64>,
    pub max_abs_e: f64,
    pub max_abs_u: f64,
    pub max_abs_u_after_0_5s: Option<f64>,
    /// Max |u| from t = 1 s on (None if the run stopped before).
    pub max_abs_u_after_1s: Option<f64>,
    /// Max |u| from t = 6 s on (None if the run stopped before).
    pub max_abs_u_after_6s: Option<f64>,
    /// Whole run: unpacking, loading, instantiation, loop, freeing.
    pub wall_s: f64,
    /// The stepping loop alone.
    pub loop_s: f64,
    pub series: Option<Series>,
}

fn setting_target(
    ctrl: &Instance,
    plant: &Instance,
    target: Target,
    name: &str,
) -> Result<bool, String> {
    // true: the controller.
    match target {
        Target::Controller => Ok(true),
        Target::Plant => Ok(false),
        Target::Either => match (
            ctrl.md.variable(name).is_some(),
            plant.md.variable(name).is_some(),
        ) {
            (true, false) => Ok(true),
            (false, true) => Ok(false),
            (true, true) => Err(format!(
                "{name} is a variable of both FMUs: write controller.{name} or plant.{name}"
            )),
            (false, false) => Err(format!(
                "{name} is a variable of neither {} nor {}",
                ctrl.md.model_name, plant.md.model_name
            )),
        },
    }
}

/// Instantiates an FMU for the loop: setup, settings, initialization.
fn prepare(inst: &mut Instance, settings: &[(String, Value)]) -> Result<(), String> {
    inst.setup_experiment(0.0).map_err(|e| e.to_string())?;
    for (name, value) in settings {
        inst.set_by_name(name, value)?;
    }
    inst.enter_initialization_mode()
        .map_err(|e| e.to_string())?;
    inst.exit_initialization_mode().map_err(|e| e.to_string())
}

/// Loads both archives and runs the closed loop. An `Err` is a set-up
/// problem (missing archive, unknown variable, invalid parameter); a run
/// whose FMU refuses a step returns `Ok` with `discarded`.
pub fn run(cfg: &Config) -> Result<Outcome, String> {
    let t0 = Instant::now();
    let cf = Fmu::load(&cfg.controller)?;
    let pf = Fmu::load(&cfg.plant)?;
    let mut out = run_with(&cf, &pf, cfg)?;
    drop(cf);
    drop(pf);
    out.wall_s = t0.elapsed().as_secs_f64();
    Ok(out)
}

/// Like [`run`] with archives already loaded (`cfg.controller` and
/// `cfg.plant` are not read): instantiation, settings, initialization,
/// the loop, freeing; `wall_s` covers these.
pub fn run_with(cf: &Fmu, pf: &Fmu, cfg: &Config) -> Result<Outcome, String> {
    let t0 = Instant::now();
    let mut ctrl = cf.instantiate("controller", cfg.echo_log)?;
    let mut plant = pf.instantiate("plant", cfg.echo_log)?;
    let mut cs = Vec::new();
    let mut ps = Vec::new();
    for (target, name, value) in &cfg.settings {
        let (name, target) = match name.split_once('.') {
            Some(("controller", rest)) => (rest, Target::Controller),
            Some(("plant", rest)) => (rest, Target::Plant),
            _ => (name.as_str(), *target),
        };
        if setting_target(&ctrl, &plant, target, name)? {
            cs.push((name.to_string(), value.clone()));
        } else {
            ps.push((name.to_string(), value.clone()));
        }
    }
    prepare(&mut ctrl, &cs)?;
    prepare(&mut plant, &ps)?;
    let mut out = run_loop(&mut ctrl, &mut plant, cfg)?;
    let _ = ctrl.terminate();
    let _ = plant.terminate();
    drop(ctrl);
    drop(plant);
    out.wall_s = t0.elapsed().as_secs_f64();
    Ok(out)
}

/// The loop on two initialized instances.
pub fn run_loop(
    ctrl: &mut Instance,
    plant: &mut Instance,
    cfg: &Config,
) -> Result<Outcome, String> {
    let n = plant.md.count_indexed("u");
    if n == 0 {
        return Err(format!("{}: no inputs u[1..]", plant.md.model_name));
    }
    let states: Vec<String> = ["q", "dq", "qf", "dqf"]
        .iter()
        .flat_map(|s| (1..=n).map(move |i| format!("{s}[{i}]")))
        .collect();
    let vr_plant_x = plant.vrs(&states)?;
    let vr_ctrl_x = ctrl.vrs(&states)?;
    let outs: Vec<String> = (1..=n)
        .map(|i| format!("u[{i}]"))
        .chain((1..=n).map(|i| format!("q_d[{i}]")))
        .collect();
    let vr_ctrl_out = ctrl.vrs(&outs)?;
    let vr_plant_u = plant.vrs(&outs[..n])?;
    let mut load = match cfg.load_step {
        None => None,
        Some(ls) => {
            if !ls.t.is_finite() || !ls.tau_l.is_finite() {
                return Err(format!("load step {ls:?} must be finite"));
            }
            let names: Vec<String> = (1..=n).map(|i| format!("tau_L[{i}]")).collect();
            Some((ls, plant.vrs(&names)?, vec![0.0; n]))
        }
    };
    let h = cfg.h;
    if !(h.is_finite() && h > 0.0 && cfg.t_end.is_finite() && cfg.t_end > 0.0) {
        return Err(format!("step {h} and stop time {} must be > 0", cfg.t_end));
    }
    let steps = (cfg.t_end / h).round() as usize;
    let mut x = vec![0.0; 4 * n];
    let mut y = vec![0.0; 2 * n];
    let mut series = cfg.record.then(|| Series {
        n,
        t: Vec::with_capacity(steps),
        q: Vec::with_capacity(steps * n),
        q_d: Vec::with_capacity(steps * n),
        u: Vec::with_capacity(steps * n),
    });
    let mut sum_e2 = 0.0;
    let mut max_u: f64 = 0.0;
    let mut max_u_late: f64 = 0.0;
    let (mut max_u_1s, mut max_u_6s): (f64, f64) = (0.0, 0.0);
    let mut max_e: f64 = 0.0;
    let mut lost_at = None;
    let late = (0.5 / h - 1e-9).ceil() as usize;
    let late_1s = (1.0 / h - 1e-9).ceil() as usize;
    let late_6s = (6.0 / h - 1e-9).ceil() as usize;
    let mut diverged_at = None;
    let mut message = String::new();
    let t_loop = Instant::now();
    for k in 0..steps {
        let t = k as f64 * h;
        if !plant.get_real_raw(&vr_plant_x, &mut x).is_ok() {
            (diverged_at, message) = (Some(t), "plant fmi2GetReal failed".into());
            break;
        }
        if !ctrl.set_real_raw(&vr_ctrl_x, &x).is_ok() {
            (diverged_at, message) = (Some(t), "controller fmi2SetReal failed".into());
            break;
        }
        if !ctrl.get_real_raw(&vr_ctrl_out, &mut y).is_ok() {
            (diverged_at, message) = (Some(t), "controller fmi2GetReal failed".into());
            break;
        }
        if !plant.set_real_raw(&vr_plant_u, &y[..n]).is_ok() {
            (diverged_at, message) = (Some(t), "plant fmi2SetReal(u) failed".into());
            break;
        }
        if let Some((ls, vr, tl)) = load.as_mut() {
            tl.fill(ls.at(t));
            if !plant.set_real_raw(vr, tl).is_ok() {
                (diverged_at, message) = (Some(t), "plant fmi2SetReal(tau_L) failed".into());
                break;
            }
        }
        for i in 0..n {
            let e = x[i] - y[n + i];
            sum_e2 += e * e;
            if e.abs() > max_e {
                max_e = e.abs();
                if max_e > cfg.e_limit && lost_at.is_none() {
                    lost_at = Some(t);
                }
            }
            let a = y[i].abs();
            if a > max_u {
                max_u = a;
            }
            if k >= late && a > max_u_late {
                max_u_late = a;
            }
            if k >= late_1s && a > max_u_1s {
                max_u_1s = a;
            }
            if k >= late_6s && a > max_u_6s {
                max_u_6s = a;
            }
        }
        if let Some(s) = series.as_mut() {
            s.t.push(t);
            s.q.extend_from_slice(&x[..n]);
            s.q_d.extend_from_slice(&y[n..]);
            s.u.extend_from_slice(&y[..n]);
        }
        let sc = ctrl.do_step_raw(t, h);
        let sp = plant.do_step_raw(t, h);
        if sc > Status::Warning || sp > Status::Warning {
            diverged_at = Some(t);
            // As cosim.py: the last message of the controller's log
            // followed by the plant's.
            message = plant
                .last_message()
                .or_else(|| ctrl.last_message())
                .unwrap_or_else(|| format!("fmi2DoStep status {}/{}", sc as i32, sp as i32));
            break;
        }
    }
    let loop_s = t_loop.elapsed().as_secs_f64();
    let done = match diverged_at {
        None => steps,
        Some(t) => (t / h).round() as usize + 1,
    };
    let discarded = diverged_at.is_some();
    if !discarded {
        if let Some(t) = lost_at {
            message = format!("|e| exceeded {:?} rad at t = {t:.4} s", cfg.e_limit);
        }
    }
    if let Some(s) = series.as_mut() {
        s.t.truncate(done);
        s.q.truncate(done * n);
        s.q_d.truncate(done * n);
        s.u.truncate(done * n);
    }
    Ok(Outcome {
        samples: steps,
        dt: h,
        n,
        discarded,
        diverged: discarded || lost_at.is_some(),
        diverged_at: lost_at.or(diverged_at),
        lost_at,
        discarded_at: diverged_at,
        message,
        mse: (!discarded).then(|| sum_e2 / (steps * n) as f64),
        max_abs_e: max_e,
        max_abs_u: max_u,
        max_abs_u_after_0_5s: (done > late).then_some(max_u_late),
        max_abs_u_after_1s: (done > late_1s).then_some(max_u_1s),
        max_abs_u_after_6s: (done > late_6s).then_some(max_u_6s),
        wall_s: 0.0,
        loop_s,
        series,
    })
}
