//! `FlexJointPlant*`, `FlexJointArm*`: the n-joint flexible-joint robot of
//! the paper's equations (1)-(2), a planar chain or a spatial URDF arm, as an
//! FMI 2.0 FMU (Model Exchange and Co-Simulation in one binary). This file is
//! the thin adapter: the equations live in `flexjoint-dynamics`, the FMI
//! plumbing in `fmi-export`.

pub mod params;
pub mod variables;

use flexjoint_dynamics::spatial::{
    spatial_derivatives, spatial_jacobian, DerivativeWorkspace, SpatialRobot, SpatialWorkspace,
    StateJacobian,
};
use flexjoint_dynamics::{derivatives, Inputs, Rk4, Robot, RobotFile, Workspace};
use fmi_export::{Model, ParamTable, StateReader, StateWriter, StepOutcome, Table, Value};
use params::Stepping;
use std::path::Path;
use variables::PlantVar;

/// Name of the robot file inside the archive's `resources/` (the file of
/// `cargo xtask bundle --robot`, with the model identifier added; a spatial
/// arm's URDF beside it, by its file name).
pub const RESOURCE_FILE: &str = "robot.toml";

/// The link-side model: a planar chain or a spatial arm, with its parameter
/// table and workspace.
#[derive(Clone)]
// One instance holds one of them for its lifetime; boxing the larger one
// would add an indirection on the step path for nothing.
#[allow(clippy::large_enum_variant)]
pub enum Dynamics {
    Planar(Robot, ParamTable<Robot>, Workspace, PlanarTangent),
    Spatial(SpatialRobot, ParamTable<SpatialRobot>, SpatialWorkspace),
}

/// The planar chain's directional derivative goes through its spatial
/// equivalent ([`SpatialRobot::from_planar`]: the analytical derivatives of
/// the articulated-body algorithm are spatial). Built at instantiation and
/// again only after a parameter changed: at fmi2ExitInitializationMode, at
/// fmi2SetFMUstate, or at the first directional derivative after a
/// parameter was set in Initialization Mode. After initialization
/// fmi2GetDirectionalDerivative therefore does not allocate.
#[derive(Clone)]
pub struct PlanarTangent {
    equivalent: SpatialRobot,
    /// A parameter of the planar chain changed since `equivalent` was built.
    stale: bool,
}

impl PlanarTangent {
    fn of(robot: &Robot) -> PlanarTangent {
        PlanarTangent {
            equivalent: SpatialRobot::from_planar(robot),
            stale: false,
        }
    }

    /// The spatial equivalent of `robot`, rebuilt if a parameter changed.
    fn of_current(&mut self, robot: &Robot) -> &SpatialRobot {
        if self.stale {
            self.equivalent = SpatialRobot::from_planar(robot);
            self.stale = false;
        }
        &self.equivalent
    }
}

impl Dynamics {
    fn planar(robot: Robot) -> Dynamics {
        let n = robot.n();
        let (ws, tangent) = (Workspace::new(n), PlanarTangent::of(&robot));
        Dynamics::Planar(robot, params::planar(n), ws, tangent)
    }

    fn spatial(robot: SpatialRobot) -> Dynamics {
        let n = robot.n();
        Dynamics::Spatial(robot, params::spatial(n), SpatialWorkspace::new(n))
    }

    fn n(&self) -> usize {
        match self {
            Dynamics::Planar(r, ..) => r.n(),
            Dynamics::Spatial(r, ..) => r.n(),
        }
    }

    fn derivatives(&mut self, x: &[f64], inp: &Inputs, dx: &mut [f64]) {
        match self {
            Dynamics::Planar(r, _, ws, _) => derivatives(r, ws, x, inp, dx),
            Dynamics::Spatial(r, _, ws) => spatial_derivatives(r, ws, x, inp, dx),
        }
    }

    /// `substeps` RK4 steps of `hs` with the inputs held; the model is
    /// chosen once, outside the integration loop, so that each loop calls
    /// its right-hand side directly.
    fn integrate(&mut self, rk4: &mut Rk4, x: &mut [f64], inp: &Inputs, hs: f64, substeps: u64) {
        match self {
            Dynamics::Planar(r, _, ws, _) => {
                for _ in 0..substeps {
                    rk4.step(r, ws, x, inp, hs);
                }
            }
            Dynamics::Spatial(r, _, ws) => {
                for _ in 0..substeps {
                    rk4.step_with(x, hs, |x, dx| spatial_derivatives(r, ws, x, inp, dx));
                }
            }
        }
    }

    /// The spatial arm whose analytical derivatives give the directional
    /// derivative: the arm itself, or the planar chain's equivalent
    /// (rebuilt here only if a parameter changed since).
    fn tangent_model(&mut self) -> &SpatialRobot {
        match self {
            Dynamics::Spatial(r, ..) => r,
            Dynamics::Planar(r, _, _, t) => t.of_current(r),
        }
    }

    /// Marks the planar chain's spatial equivalent out of date (a parameter
    /// was written).
    fn parameters_changed(&mut self) {
        if let Dynamics::Planar(_, _, _, t) = self {
            t.stale = true;
        }
    }

    /// Rebuilds the planar chain's spatial equivalent if a parameter changed.
    fn refresh(&mut self) {
        if let Dynamics::Planar(r, _, _, t) = self {
            t.of_current(r);
        }
    }

    /// Parameter `slot` of the robot's table.
    fn param(&self, slot: usize) -> f64 {
        match self {
            Dynamics::Planar(r, t, ..) => t.get(r, slot),
            Dynamics::Spatial(r, t, _) => t.get(r, slot),
        }
        .as_f64()
    }

    fn set_param(&mut self, slot: usize, v: f64) {
        // A Real takes any value here; the robot's validation checks it.
        let _ = match self {
            Dynamics::Planar(r, t, ..) => t.set(r, slot, Value::Real(v)),
            Dynamics::Spatial(r, t, _) => t.set(r, slot, Value::Real(v)),
        };
        self.parameters_changed();
    }

    /// The slot of the robot's parameter variable `name[i]` (1-based) or `name`.
    fn slot(&self, fmu_name: &str) -> Option<usize> {
        match self {
            Dynamics::Planar(_, t, ..) => t.slot_of(fmu_name),
            Dynamics::Spatial(_, t, _) => t.slot_of(fmu_name),
        }
    }

    /// The robot's parameters in variable order (the FMU state's layout).
    fn param_values(&self) -> Vec<f64> {
        match self {
            Dynamics::Planar(r, t, ..) => t.values(r),
            Dynamics::Spatial(r, t, _) => t.values(r),
        }
    }

    fn set_param_values(&mut self, v: &[f64]) -> Result<(), String> {
        let r = match self {
            Dynamics::Planar(r, t, ..) => t.set_values(r, v),
            Dynamics::Spatial(r, t, _) => t.set_values(r, v),
        };
        self.parameters_changed();
        r
    }

    fn validate(&self) -> Result<(), String> {
        match self {
            Dynamics::Planar(r, ..) => r.validate(),
            Dynamics::Spatial(r, ..) => r.validate(),
        }
        .map_err(|e| e.to_string())
    }
}

/// One plant instance.
#[derive(Clone)]
pub struct Plant {
    dynamics: Dynamics,
    rk4: Rk4,
    /// [q, dq, qf, dqf].
    x: Vec<f64>,
    u: Vec<f64>,
    tau_l: Vec<f64>,
    tau_e: Vec<f64>,
    dx: Vec<f64>,
    /// Whether `dx` belongs to the current x and inputs.
    dx_valid: bool,
    stepping: Stepping,
    stepping_params: ParamTable<Stepping>,
    time: f64,
    /// x at the start of a Co-Simulation step, to roll back a failed one.
    backup: Vec<f64>,
    /// Buffers of fmi2GetDirectionalDerivative.
    seeds: Seeds,
    /// The Jacobian at the current state, inputs and parameters.
    linearization: Linearization,
}

/// The Jacobian of the state derivatives at one point (states, inputs,
/// parameters), computed analytically at the first directional derivative
/// there, so that the 4n + 3n columns a master asks for at one state cost
/// one evaluation of the derivatives' partials and an O(n) product each.
/// Not part of the FMU state: every write of a state, an input or a
/// parameter, a step and a restore mark it out of date (`valid = false`).
/// A copy taken by fmi2GetFMUstate travels with the values it was computed
/// at, so restoring it is consistent too.
#[derive(Clone)]
struct Linearization {
    ws: DerivativeWorkspace,
    jac: StateJacobian,
    /// Whether `jac` belongs to the instance's current x, inputs and parameters.
    valid: bool,
}

impl Linearization {
    fn new(n: usize) -> Linearization {
        Linearization {
            ws: DerivativeWorkspace::new(n),
            jac: StateJacobian::new(n),
            valid: false,
        }
    }
}

/// The seeds of a directional derivative's states (the CS outputs' rows)
/// and its result (the tangent), allocated with the instance.
#[derive(Clone)]
struct Seeds {
    x: Vec<f64>,
    tangent: Vec<f64>,
}

impl Seeds {
    fn new(n: usize) -> Seeds {
        Seeds {
            x: vec![0.0; 4 * n],
            tangent: vec![0.0; 4 * n],
        }
    }
}

impl Plant {
    pub fn new(robot: Robot) -> Plant {
        Plant::with(Dynamics::planar(robot))
    }

    pub fn spatial(robot: SpatialRobot, q0: &[f64]) -> Plant {
        let n = robot.n();
        let mut p = Plant::with(Dynamics::spatial(robot));
        p.x[..n].copy_from_slice(q0);
        p.x[2 * n..3 * n].copy_from_slice(q0);
        p
    }

    fn with(dynamics: Dynamics) -> Plant {
        let n = dynamics.n();
        Plant {
            rk4: Rk4::new(4 * n),
            x: vec![0.0; 4 * n],
            u: vec![0.0; n],
            tau_l: vec![0.0; n],
            tau_e: vec![0.0; n],
            dx: vec![0.0; 4 * n],
            dx_valid: false,
            stepping: Stepping::default(),
            stepping_params: params::stepping(),
            time: 0.0,
            backup: vec![0.0; 4 * n],
            seeds: Seeds::new(n),
            linearization: Linearization::new(n),
            dynamics,
        }
    }

    fn n(&self) -> usize {
        self.dynamics.n()
    }

    /// The tag of parameter variable `fmu_name` (`"K[2]"`, `"g"`, `"max_step"`).
    pub fn parameter(&self, fmu_name: &str) -> Option<PlantVar> {
        let robot = self.dynamics.slot(fmu_name).map(PlantVar::Robot);
        robot.or_else(|| {
            self.stepping_params
                .slot_of(fmu_name)
                .map(PlantVar::Stepping)
        })
    }

    /// The state, an input or a parameter changed: the derivatives and the
    /// Jacobian held for the previous values are out of date.
    fn changed(&mut self) {
        self.dx_valid = false;
        self.linearization.valid = false;
    }

    fn update_derivatives(&mut self) {
        if !self.dx_valid {
            let inp = Inputs {
                u: &self.u,
                tau_l: &self.tau_l,
                tau_e: &self.tau_e,
            };
            self.dynamics.derivatives(&self.x, &inp, &mut self.dx);
            self.dx_valid = true;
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

    /// The first velocity state (dq, then dqf) beyond max_velocity.
    fn first_too_fast(&self) -> Option<usize> {
        let n = self.x.len() / 4;
        let lim = self.stepping.max_velocity;
        (n..2 * n)
            .chain(3 * n..4 * n)
            .find(|&k| self.x[k].abs() > lim)
    }
}

impl Model for Plant {
    type Tag = PlantVar;

    fn load(resources: &Path) -> Result<(Self, Table<PlantVar>), String> {
        let (path, file) = fmi_export::parse_resource(resources, RESOURCE_FILE, RobotFile::parse)?;
        match &file.urdf {
            None => {
                let table = variables::table(&file);
                Ok((Plant::new(file.robot()), table))
            }
            Some(urdf) => {
                // The archive carries the URDF beside robot.toml, by its file name.
                let utext = fmi_export::read_named_resource(
                    resources,
                    urdf,
                    flexjoint_dynamics::spatial::MAX_URDF_BYTES as u64,
                )
                .map_err(|e| format!("{}: urdf = {urdf:?}: {e}", path.display()))?;
                let robot = file
                    .spatial(&utext)
                    .map_err(|e| format!("{}: {e}", path.display()))?;
                robot
                    .validate()
                    .map_err(|e| format!("{}: {e}", path.display()))?;
                let table = variables::spatial_table(&file, &robot);
                Ok((Plant::spatial(robot, &file.start_angles()), table))
            }
        }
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
            PlantVar::Robot(slot) => self.dynamics.param(slot),
            PlantVar::Stepping(slot) => self.stepping_params.get(&self.stepping, slot).as_f64(),
        }
    }

    fn set_real(&mut self, tag: PlantVar, v: f64) {
        self.changed();
        match tag {
            PlantVar::State(k) => self.x[k] = v,
            PlantVar::Derivative(_) => unreachable!("derivatives are not settable"),
            PlantVar::U(i) => self.u[i] = v,
            PlantVar::TauL(i) => self.tau_l[i] = v,
            PlantVar::TauE(i) => self.tau_e[i] = v,
            PlantVar::Robot(slot) => self.dynamics.set_param(slot, v),
            PlantVar::Stepping(slot) => {
                // Checked when initialization ends.
                let _ = self
                    .stepping_params
                    .set(&mut self.stepping, slot, Value::Real(v));
            }
        }
    }

    fn exit_initialization(&mut self, start_time: f64) -> Result<(), String> {
        self.dynamics.validate()?;
        self.dynamics.refresh();
        self.stepping_params.validate(&self.stepping)?;
        self.time = start_time;
        self.changed();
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
        self.changed();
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

    /// `J v` from the Jacobian at the current point ([`Linearization`]:
    /// the analytical derivatives of the arm's articulated-body algorithm,
    /// [`Dynamics::tangent_model`]), computed at the first call there and
    /// reused by the next ones, in the instance's buffers. Outputs are the
    /// states themselves, so their row of `J` is the seed of the same state
    /// (0 for inputs: no direct feedthrough).
    fn directional_derivative(
        &mut self,
        unknowns: &[PlantVar],
        knowns: &[PlantVar],
        dv_known: &[f64],
        dv_unknown: &mut [f64],
    ) -> Result<(), String> {
        let n = self.n();
        let wants_derivatives = unknowns
            .iter()
            .any(|u| matches!(u, PlantVar::Derivative(_)));
        let lin = &mut self.linearization;
        if wants_derivatives && !lin.valid {
            let inp = Inputs {
                u: &self.u,
                tau_l: &self.tau_l,
                tau_e: &self.tau_e,
            };
            let robot = self.dynamics.tangent_model();
            spatial_jacobian(robot, &mut lin.ws, &self.x, &inp, &mut lin.jac);
            lin.valid = true;
        }
        let s = &mut self.seeds;
        s.x.fill(0.0);
        s.tangent.fill(0.0);
        for (&k, &v) in knowns.iter().zip(dv_known) {
            // The known's column of the Jacobian, in [x, u, tau_L, tau_E].
            let column = match k {
                PlantVar::State(j) => {
                    s.x[j] += v;
                    j
                }
                PlantVar::U(i) => 4 * n + i,
                PlantVar::TauL(i) => 5 * n + i,
                PlantVar::TauE(i) => 6 * n + i,
                other => return Err(format!("{other:?} is not a state or an input")),
            };
            if wants_derivatives {
                lin.jac.add_column(column, v, &mut s.tangent);
            }
        }
        for (out, &u) in dv_unknown.iter_mut().zip(unknowns) {
            *out = match u {
                PlantVar::Derivative(k) => s.tangent[k],
                PlantVar::State(k) => s.x[k],
                other => return Err(format!("{other:?} is not a derivative or an output")),
            };
        }
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64) -> StepOutcome {
        // ceil(h / max_step), at least 1; a step within max_step (the usual
        // case) needs no call of `ceil` (a libm call on the baseline target).
        let ratio = h / self.stepping.max_step;
        let substeps = if ratio > 1.0 { ratio.ceil() } else { 1.0 };
        if substeps > 1e9 {
            return StepOutcome::Error(format!(
                "communication step {h} s would need {substeps} internal steps of max_step = {} s",
                self.stepping.max_step
            ));
        }
        let hs = h / substeps;
        self.backup.copy_from_slice(&self.x);
        let inp = Inputs {
            u: &self.u,
            tau_l: &self.tau_l,
            tau_e: &self.tau_e,
        };
        self.dynamics
            .integrate(&mut self.rk4, &mut self.x, &inp, hs, substeps as u64);
        self.changed();
        if let Some(k) = Self::first_non_finite(&self.x) {
            let name = self.state_name(k);
            self.x.copy_from_slice(&self.backup);
            return StepOutcome::Discard(format!(
                "{name} became non-finite during [{t}, {}]; the state is left at t = {t}",
                t + h
            ));
        }
        if let Some(k) = self.first_too_fast() {
            let (name, v) = (self.state_name(k), self.x[k]);
            self.x.copy_from_slice(&self.backup);
            return StepOutcome::Discard(format!(
                "{name} = {v:.4e} rad/s at t = {} exceeds max_velocity = {} rad/s; the state is left at t = {t}",
                t + h,
                self.stepping.max_velocity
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
        w.f64s(&self.dynamics.param_values());
        w.f64s(&self.stepping_params.values(&self.stepping));
        w.f64(self.time);
    }

    fn restore(&mut self, r: &mut StateReader) -> Result<(), String> {
        r.f64s_into(&mut self.x)?;
        r.f64s_into(&mut self.u)?;
        r.f64s_into(&mut self.tau_l)?;
        r.f64s_into(&mut self.tau_e)?;
        self.dynamics.set_param_values(&r.f64_vec()?)?;
        self.dynamics.refresh();
        let stepping = r.f64_vec()?;
        self.stepping_params
            .set_values(&mut self.stepping, &stepping)?;
        self.time = r.f64()?;
        self.changed();
        Ok(())
    }
}

fmi_export::export_fmu!(Plant);

#[cfg(test)]
mod tests;
