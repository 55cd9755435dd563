//! The real loop in process: the plant, the joint sensors and the controller
//! pipeline (`flexjoint_control::Controller`) coupled as a master couples the
//! three FMUs, in the contract's order (Gauss-Seidel: plant -> sensors ->
//! controller -> plant at every point) or as a Jacobi master does (fmpy's
//! `simulate_ssp`: every component steps on the inputs of the previous point,
//! the connections starting at 0).
//!
//! The blocks keep the FMUs' semantics: the plant integrates a communication
//! step by RK4 in sub-steps of at most `max_step` with `u` and the loads held;
//! the sensors measure the inputs set at the current point (direct
//! feedthrough) or those of `delay_samples` points before, and stamp their
//! outputs with the time those inputs were set (`t_meas`); the controller is
//! the pipeline the controller FMU runs.

use flexjoint_control::{Controller, StepError, StepNote};
use flexjoint_dynamics::spatial::{spatial_derivatives, SpatialRobot, SpatialWorkspace};
use flexjoint_dynamics::{derivatives, Inputs, Rk4, Robot, Workspace};
use flexjoint_sensors::{SensorParams, Sensors, Stamps};

/// How the master orders the calls.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Orchestration {
    /// The contract's order: outputs read and inputs set along the chain
    /// plant -> sensors -> controller -> plant at every point, then all step.
    GaussSeidel,
    /// Every component sets its inputs from the connections, steps and
    /// publishes its outputs; the connections are copied after all have
    /// stepped and start at 0 (fmpy's `simulate_ssp`).
    Jacobi,
}

/// A plant block as the loop sees it: its state `[q, dq, qf, dqf]` and one
/// communication step with `u` held (the plant FMU's Co-Simulation step).
pub trait Plant {
    /// Number of joints.
    fn n(&self) -> usize;
    /// State `[q, dq, qf, dqf]` at the current point.
    fn state(&self) -> &[f64];
    /// One communication step from `t` with `u` held.
    fn step(&mut self, t: f64, u: &[f64], h: f64);
}

/// The plant of the plant FMU: a planar robot, RK4 in sub-steps.
#[derive(Debug, Clone)]
pub struct PlantBlock {
    pub robot: Robot,
    /// State `[q, dq, qf, dqf]`.
    pub x: Vec<f64>,
    /// Largest internal step (s), the FMU's `max_step`.
    pub max_step: f64,
    /// Link-side load torque per joint from `load_from` on (N m).
    pub load: Vec<f64>,
    pub load_from: f64,
    ws: Workspace,
    rk4: Rk4,
    zero: Vec<f64>,
}

impl PlantBlock {
    /// At rest at `q = qf = 0`.
    pub fn new(robot: Robot) -> Self {
        let n = robot.n();
        Self {
            x: vec![0.0; 4 * n],
            max_step: 1e-4,
            load: vec![0.0; n],
            load_from: f64::INFINITY,
            ws: Workspace::new(n),
            rk4: Rk4::new(4 * n),
            zero: vec![0.0; n],
            robot,
        }
    }

    /// Number of joints.
    pub fn n(&self) -> usize {
        self.robot.n()
    }

    /// One communication step from `t` with `u` held.
    pub fn step(&mut self, t: f64, u: &[f64], h: f64) {
        let sub = (h / self.max_step).ceil().max(1.0) as usize;
        let dt = h / sub as f64;
        let tau_l = if t >= self.load_from {
            &self.load
        } else {
            &self.zero
        };
        let inputs = Inputs {
            u,
            tau_l,
            tau_e: &self.zero,
        };
        let (robot, ws, x) = (&self.robot, &mut self.ws, &mut self.x);
        for _ in 0..sub {
            self.rk4
                .step_with(x, dt, |x, dx| derivatives(robot, ws, x, &inputs, dx));
        }
    }
}

impl Plant for PlantBlock {
    fn n(&self) -> usize {
        PlantBlock::n(self)
    }
    fn state(&self) -> &[f64] {
        &self.x
    }
    fn step(&mut self, t: f64, u: &[f64], h: f64) {
        PlantBlock::step(self, t, u, h)
    }
}

/// The plant of a spatial (URDF) arm's plant FMU: the articulated-body
/// algorithm of `flexjoint_dynamics::spatial`, RK4 in `ceil(h / max_step)`
/// equal sub-steps with `u` held, as `fmu-plant` integrates it.
#[derive(Debug, Clone)]
pub struct SpatialPlantBlock {
    pub robot: SpatialRobot,
    /// State `[q, dq, qf, dqf]`.
    pub x: Vec<f64>,
    /// Largest internal step (s), the FMU's `max_step`.
    pub max_step: f64,
    ws: SpatialWorkspace,
    rk4: Rk4,
    zero: Vec<f64>,
}

impl SpatialPlantBlock {
    /// At rest at `q = qf = q0` (the plant FMU's start values of a robot file).
    pub fn new(robot: SpatialRobot, q0: &[f64]) -> Self {
        let n = robot.n();
        assert_eq!(q0.len(), n, "start angles of {n} joints");
        let mut x = vec![0.0; 4 * n];
        x[..n].copy_from_slice(q0);
        x[2 * n..3 * n].copy_from_slice(q0);
        Self {
            x,
            max_step: 1e-4,
            ws: SpatialWorkspace::new(n),
            rk4: Rk4::new(4 * n),
            zero: vec![0.0; n],
            robot,
        }
    }
}

impl Plant for SpatialPlantBlock {
    fn n(&self) -> usize {
        self.robot.n()
    }
    fn state(&self) -> &[f64] {
        &self.x
    }
    fn step(&mut self, _t: f64, u: &[f64], h: f64) {
        let ratio = h / self.max_step;
        let sub = if ratio > 1.0 { ratio.ceil() } else { 1.0 } as usize;
        let dt = h / sub as f64;
        let inputs = Inputs {
            u,
            tau_l: &self.zero,
            tau_e: &self.zero,
        };
        let (robot, ws, x) = (&self.robot, &mut self.ws, &mut self.x);
        for _ in 0..sub {
            self.rk4.step_with(x, dt, |x, dx| {
                spatial_derivatives(robot, ws, x, &inputs, dx)
            });
        }
    }
}

/// The sensor FMU's semantics around the measurement model.
pub struct SensorBlock {
    sensors: Sensors,
    /// The inputs as set.
    x: Vec<f64>,
    stamps: Stamps,
}

impl SensorBlock {
    /// Sensors `p` started (delay line filled) with the inputs `x0` set at `t0`.
    pub fn new(p: SensorParams, x0: &[f64], t0: f64) -> Self {
        let stamps = Stamps::new(p.delay_samples, t0);
        let mut sensors = Sensors::new(p).expect("valid sensor parameters");
        sensors.start(x0).expect("finite start");
        Self {
            sensors,
            x: x0.to_vec(),
            stamps,
        }
    }

    /// Sets the inputs (the plant's state) at time `t`.
    pub fn set(&mut self, x: &[f64], t: f64) {
        self.x.copy_from_slice(x);
        self.stamps.set(t);
    }

    /// The outputs and their stamp `t_meas`.
    pub fn output(&self, y: &mut [f64]) -> f64 {
        self.sensors.output(&self.x, y).expect("finite measurement");
        self.stamps.output()
    }

    /// One communication step of `h`.
    pub fn step(&mut self, h: f64) {
        self.sensors
            .advance(&self.x, h)
            .expect("finite measurement");
        self.stamps.advance();
    }
}

/// What a run reports.
#[derive(Debug, Clone, Default)]
pub struct Run {
    pub h: f64,
    /// Per sample `t_k = k h`: the true q (n each), q_d (n each) and u (n each)
    /// that acts over `[t_k, t_k+1)`.
    pub q: Vec<f64>,
    pub q_d: Vec<f64>,
    pub u: Vec<f64>,
    /// The controller's message and the time of a refused or discarded step.
    pub stopped: Option<(f64, String)>,
    /// Warnings the controller gave.
    pub warnings: Vec<String>,
    pub n: usize,
}

impl Run {
    /// Samples recorded.
    pub fn samples(&self) -> usize {
        self.q.len() / self.n.max(1)
    }

    /// MSE of q - q_d of joint `i` over the samples with `from <= t < to`.
    pub fn mse(&self, i: usize, from: f64, to: f64) -> f64 {
        let n = self.n;
        let (mut s, mut c) = (0.0, 0usize);
        for k in 0..self.samples() {
            let t = k as f64 * self.h;
            if t >= from - 1e-12 && t < to - 1e-12 {
                let e = self.q[k * n + i] - self.q_d[k * n + i];
                s += e * e;
                c += 1;
            }
        }
        s / c.max(1) as f64
    }

    /// The largest MSE over the joints.
    pub fn worst_mse(&self, from: f64, to: f64) -> f64 {
        (0..self.n)
            .map(|i| self.mse(i, from, to))
            .fold(0.0, f64::max)
    }

    /// Largest |u| of any joint.
    pub fn max_abs_u(&self, from: f64) -> f64 {
        let k0 = (from / self.h).round() as usize * self.n;
        self.u[k0.min(self.u.len())..]
            .iter()
            .fold(0.0, |a, v| a.max(v.abs()))
    }

    /// RMS of u minus its centred moving average over `window` seconds, from
    /// `from` on, worst joint (the torque ripple).
    pub fn ripple(&self, window: f64, from: f64) -> f64 {
        let n = self.n;
        let w = ((window / self.h).round() as usize).max(1);
        let k_max = self.samples();
        let k0 = ((from / self.h).round() as usize).max(w / 2);
        let mut worst: f64 = 0.0;
        for i in 0..n {
            let (mut s, mut c) = (0.0, 0usize);
            for k in k0..k_max.saturating_sub(w / 2 + 1) {
                let lo = k - w / 2;
                let avg = (lo..lo + w).map(|j| self.u[j * n + i]).sum::<f64>() / w as f64;
                let d = self.u[k * n + i] - avg;
                s += d * d;
                c += 1;
            }
            worst = worst.max((s / c.max(1) as f64).sqrt());
        }
        worst
    }
}

/// How a loop is run.
#[derive(Debug, Clone)]
pub struct Loop {
    /// The sensor block's parameters (None: the controller reads the plant directly).
    pub sensors: Option<SensorParams>,
    /// Whether the sensors' `t_meas` is wired to the controller.
    pub stamp: bool,
    pub order: Orchestration,
    /// Communication step and stop time (s).
    pub h: f64,
    pub t_end: f64,
}

impl Loop {
    /// Behind `sensors` with `t_meas` wired, in `order`.
    pub fn behind(sensors: SensorParams, order: Orchestration, h: f64, t_end: f64) -> Self {
        Self {
            sensors: Some(sensors),
            stamp: true,
            order,
            h,
            t_end,
        }
    }

    /// The controller on the plant's outputs, in the contract's order.
    pub fn direct(h: f64, t_end: f64) -> Self {
        Self {
            sensors: None,
            stamp: false,
            order: Orchestration::GaussSeidel,
            h,
            t_end,
        }
    }
}

/// Runs `t_end / h` steps of the loop `spec` from `t = 0` with the plant at
/// its present state; `corrupt(k, y)` may change the controller's inputs of
/// sample `k` (dropouts).
pub fn run<P: Plant>(
    plant: &mut P,
    ctl: &mut Controller,
    spec: &Loop,
    mut corrupt: impl FnMut(usize, &mut [f64]),
) -> Run {
    let (stamp, order, h, t_end) = (spec.stamp, spec.order, spec.h, spec.t_end);
    let sensors = spec.sensors.clone();
    let n = plant.n();
    let steps = (t_end / h).round() as usize;
    let mut run = Run {
        h,
        n,
        ..Run::default()
    };
    let mut y = vec![0.0; 4 * n];
    let mut inputs = vec![0.0; 7 * n];
    // The master's start: the native runner passes the plant's start values on
    // through the chain during initialization; fmpy's connections start at 0.
    let x0 = match order {
        Orchestration::GaussSeidel => plant.state().to_vec(),
        Orchestration::Jacobi => vec![0.0; 4 * n],
    };
    let mut sens = sensors.map(|p| SensorBlock::new(p, &x0, 0.0));
    let mut u_conn = vec![0.0; n];
    let mut y_conn = vec![0.0; 4 * n];
    let mut x_conn = x0.clone();
    let mut stamp_conn = 0.0;
    {
        inputs[..4 * n].copy_from_slice(&x0);
        ctl.set_inputs(&inputs);
    }
    let note = |r: Result<StepNote, StepError>, t: f64, run: &mut Run| -> bool {
        match r {
            Ok(StepNote::None | StepNote::Event(_)) => true,
            Ok(StepNote::Warning(w)) => {
                run.warnings.push(w);
                true
            }
            Err(StepError::Refused(m) | StepError::Discard(m)) => {
                run.stopped = Some((t, m));
                false
            }
        }
    };
    for k in 0..steps {
        let t = k as f64 * h;
        let mut qd = vec![0.0; n];
        match order {
            Orchestration::GaussSeidel => {
                let x = plant.state().to_vec();
                let t_meas = match &mut sens {
                    Some(s) => {
                        s.set(&x, t);
                        s.output(&mut y)
                    }
                    None => {
                        y.copy_from_slice(&x);
                        t
                    }
                };
                inputs[..4 * n].copy_from_slice(&y);
                corrupt(k, &mut inputs);
                ctl.set_inputs(&inputs);
                if stamp && sens.is_some() {
                    ctl.set_stamp(t_meas);
                }
                let u = ctl.u().to_vec();
                qd.copy_from_slice(ctl.q_d());
                run.q.extend_from_slice(&x[..n]);
                run.q_d.extend_from_slice(&qd);
                run.u.extend_from_slice(&u);
                plant.step(t, &u, h);
                if let Some(s) = &mut sens {
                    s.step(h);
                }
                let r = ctl.step(t, h);
                if !note(r, t, &mut run) {
                    break;
                }
            }
            Orchestration::Jacobi => {
                // The true state and the torque acting over [t, t + h).
                run.q.extend_from_slice(&plant.state()[..n]);
                run.u.extend_from_slice(&u_conn);
                let u = u_conn.clone();
                plant.step(t, &u, h);
                let x_out = plant.state().to_vec();
                let (y_out, t_out) = match &mut sens {
                    Some(s) => {
                        s.set(&x_conn, t);
                        s.step(h);
                        let mut yo = vec![0.0; 4 * n];
                        let tm = s.output(&mut yo);
                        (yo, tm)
                    }
                    None => (x_conn.clone(), t),
                };
                inputs[..4 * n].copy_from_slice(if sens.is_some() { &y_conn } else { &x_conn });
                corrupt(k, &mut inputs);
                ctl.set_inputs(&inputs);
                if stamp && sens.is_some() {
                    ctl.set_stamp(stamp_conn);
                }
                qd.copy_from_slice(ctl.q_d());
                run.q_d.extend_from_slice(&qd);
                let r = ctl.step(t, h);
                if !note(r, t, &mut run) {
                    break;
                }
                u_conn.copy_from_slice(ctl.u());
                x_conn = x_out;
                y_conn = y_out;
                stamp_conn = t_out;
            }
        }
    }
    run
}
