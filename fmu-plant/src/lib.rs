//! `FlexJointPlant*`: the n-link flexible-joint robot of the paper's
//! equations (1)-(2) as an FMI 2.0 FMU (Model Exchange and Co-Simulation in
//! one binary). This file is the thin adapter: the equations live in
//! `flexjoint-dynamics`, the FMI plumbing in `fmi-export`.

pub mod config;
pub mod variables;

use config::{RobotFile, RESOURCE_FILE};
use flexjoint_dynamics::{derivatives, Inputs, Rk4, Robot, Workspace};
use fmi_export::{Model, StateReader, StateWriter, StepOutcome, Table};
use std::path::Path;
use variables::{LinkParam, PlantVar, DEFAULT_MAX_STEP};

/// One plant instance.
#[derive(Clone)]
pub struct Plant {
    robot: Robot,
    ws: Workspace,
    rk4: Rk4,
    /// [q, dq, qf, dqf].
    x: Vec<f64>,
    u: Vec<f64>,
    tau_l: Vec<f64>,
    tau_e: Vec<f64>,
    dx: Vec<f64>,
    /// Whether `dx` belongs to the current x and inputs.
    dx_valid: bool,
    max_step: f64,
    time: f64,
    /// x at the start of a Co-Simulation step, to roll back a failed one.
    backup: Vec<f64>,
}

impl Plant {
    pub fn new(robot: Robot) -> Plant {
        let n = robot.n();
        Plant {
            ws: Workspace::new(n),
            rk4: Rk4::new(4 * n),
            x: vec![0.0; 4 * n],
            u: vec![0.0; n],
            tau_l: vec![0.0; n],
            tau_e: vec![0.0; n],
            dx: vec![0.0; 4 * n],
            dx_valid: false,
            max_step: DEFAULT_MAX_STEP,
            time: 0.0,
            backup: vec![0.0; 4 * n],
            robot,
        }
    }

    fn n(&self) -> usize {
        self.robot.n()
    }

    fn update_derivatives(&mut self) {
        if !self.dx_valid {
            let inp = Inputs {
                u: &self.u,
                tau_l: &self.tau_l,
                tau_e: &self.tau_e,
            };
            derivatives(&self.robot, &mut self.ws, &self.x, &inp, &mut self.dx);
            self.dx_valid = true;
        }
    }

    fn link_mut(&mut self, p: LinkParam, i: usize) -> &mut f64 {
        let l = &mut self.robot.links[i];
        match p {
            LinkParam::M => &mut l.m,
            LinkParam::L => &mut l.l,
            LinkParam::Lc => &mut l.lc,
            LinkParam::I => &mut l.inertia,
            LinkParam::K => &mut l.k,
            LinkParam::J => &mut l.j,
            LinkParam::B => &mut l.b,
            LinkParam::Fv => &mut l.fv,
            LinkParam::Fc => &mut l.fc,
        }
    }

    /// The name of state `k` of x = [q, dq, qf, dqf] (for messages).
    fn state_name(&self, k: usize) -> String {
        let n = self.n();
        let block = ["q", "dq", "qf", "dqf"][k / n];
        format!("{block}[{}]", k % n + 1)
    }

    fn first_non_finite(v: &[f64]) -> Option<usize> {
        v.iter().position(|x| !x.is_finite())
    }
}

impl Model for Plant {
    type Tag = PlantVar;

    fn load(resources: &Path) -> Result<(Self, Table<PlantVar>), String> {
        let path = resources.join(RESOURCE_FILE);
        let text = std::fs::read_to_string(&path)
            .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
        let file = RobotFile::parse(&text).map_err(|e| format!("{}: {e}", path.display()))?;
        let table = variables::table(&file);
        Ok((Plant::new(file.robot()), table))
    }

    fn get_real(&mut self, tag: PlantVar) -> f64 {
        match tag {
            PlantVar::State(k) => self.x[k],
            PlantVar::Derivative(k) => {
                self.update_derivatives();
                self.dx[k]
            }
            PlantVar::U(i) => self.u[i],
            PlantVar::TauL(i) => self.tau_l[i],
            PlantVar::TauE(i) => self.tau_e[i],
            PlantVar::Link(p, i) => *self.link_mut(p, i),
            PlantVar::G => self.robot.g,
            PlantVar::CoulombVelocity => self.robot.coulomb_velocity,
            PlantVar::MaxStep => self.max_step,
        }
    }

    fn set_real(&mut self, tag: PlantVar, v: f64) {
        self.dx_valid = false;
        match tag {
            PlantVar::State(k) => self.x[k] = v,
            PlantVar::Derivative(_) => unreachable!("derivatives are not settable"),
            PlantVar::U(i) => self.u[i] = v,
            PlantVar::TauL(i) => self.tau_l[i] = v,
            PlantVar::TauE(i) => self.tau_e[i] = v,
            PlantVar::Link(p, i) => *self.link_mut(p, i) = v,
            PlantVar::G => self.robot.g = v,
            PlantVar::CoulombVelocity => self.robot.coulomb_velocity = v,
            PlantVar::MaxStep => self.max_step = v,
        }
    }

    fn exit_initialization(&mut self, start_time: f64) -> Result<(), String> {
        self.robot.validate().map_err(|e| e.to_string())?;
        if !(self.max_step.is_finite() && self.max_step > 0.0) {
            return Err(format!(
                "invalid parameter max_step: must be finite and > 0 (got {})",
                self.max_step
            ));
        }
        self.time = start_time;
        self.dx_valid = false;
        Ok(())
    }

    fn n_states(&self) -> usize {
        self.x.len()
    }

    fn get_states(&self, x: &mut [f64]) {
        x.copy_from_slice(&self.x);
    }

    fn set_states(&mut self, x: &[f64]) {
        self.x.copy_from_slice(x);
        self.dx_valid = false;
    }

    fn set_time(&mut self, t: f64) {
        // The plant is autonomous: time only matters for bookkeeping.
        self.time = t;
    }

    fn get_derivatives(&mut self, dx: &mut [f64]) -> Result<(), String> {
        self.update_derivatives();
        if let Some(k) = Self::first_non_finite(&self.dx) {
            let name = self.state_name(k);
            return Err(format!(
                "der({name}) = {} is not finite at t = {}",
                self.dx[k], self.time
            ));
        }
        dx.copy_from_slice(&self.dx);
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64) -> StepOutcome {
        let substeps = (h / self.max_step).ceil().max(1.0);
        if substeps > 1e9 {
            return StepOutcome::Error(format!(
                "communication step {h} s would need {substeps} internal steps of max_step = {} s",
                self.max_step
            ));
        }
        let hs = h / substeps;
        self.backup.copy_from_slice(&self.x);
        let inp = Inputs {
            u: &self.u,
            tau_l: &self.tau_l,
            tau_e: &self.tau_e,
        };
        for _ in 0..substeps as u64 {
            self.rk4
                .step(&self.robot, &mut self.ws, &mut self.x, &inp, hs);
        }
        self.dx_valid = false;
        if let Some(k) = Self::first_non_finite(&self.x) {
            let name = self.state_name(k);
            self.x.copy_from_slice(&self.backup);
            return StepOutcome::Discard(format!(
                "{name} became non-finite during [{t}, {}]; the state is left at t = {t}",
                t + h
            ));
        }
        self.time = t + h;
        StepOutcome::Ok
    }

    fn save(&self, w: &mut StateWriter) {
        w.f64s(&self.x);
        w.f64s(&self.u);
        w.f64s(&self.tau_l);
        w.f64s(&self.tau_e);
        for l in &self.robot.links {
            w.f64s(&[l.m, l.l, l.lc, l.inertia, l.k, l.j, l.b, l.fv, l.fc]);
        }
        w.f64(self.robot.g);
        w.f64(self.robot.coulomb_velocity);
        w.f64(self.max_step);
        w.f64(self.time);
    }

    fn restore(&mut self, r: &mut StateReader) -> Result<(), String> {
        r.f64s_into(&mut self.x)?;
        r.f64s_into(&mut self.u)?;
        r.f64s_into(&mut self.tau_l)?;
        r.f64s_into(&mut self.tau_e)?;
        for l in self.robot.links.iter_mut() {
            let mut p = [0.0; 9];
            r.f64s_into(&mut p)?;
            [l.m, l.l, l.lc, l.inertia, l.k, l.j, l.b, l.fv, l.fc] = p;
        }
        self.robot.g = r.f64()?;
        self.robot.coulomb_velocity = r.f64()?;
        self.max_step = r.f64()?;
        self.time = r.f64()?;
        self.dx_valid = false;
        Ok(())
    }
}

fmi_export::export_fmu!(Plant);

#[cfg(test)]
mod tests;
