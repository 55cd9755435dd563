//! `RnnDscController*` and `CompositeController*`: the controller pipeline of
//! `flexjoint-control` ([`flexjoint_control::Controller`]) as FMI 2.0
//! Co-Simulation FMUs. One binary serves both; `resources/controller.toml`
//! says which archive and how many joints. The FMI plumbing is `fmi-export`'s;
//! this adapter binds the variables to the pipeline.

pub mod params;
mod variables;

use flexjoint_control::{Controller, ControllerParams, NominalArm, StepError, StepNote, N_SIGNALS};
use flexjoint_dynamics::RobotFile;
use fmi_export::{Model, ParamTable, StateReader, StateWriter, StepOutcome, Table, Value};
use params::ArchiveKind;
use serde::{Deserialize, Serialize};
use std::path::Path;
pub use variables::CtrlVar;

/// Name of the configuration inside the archive's `resources/`.
pub const RESOURCE_FILE: &str = "controller.toml";

/// `resources/controller.toml`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ControllerFile {
    pub model_identifier: String,
    /// "rnn-dsc" or "composite".
    pub law: String,
    /// Number of joints.
    pub n: usize,
    /// The robot file under `resources/` (with its URDF beside it, if it
    /// names one) whose links the controller carries as its nominal arm
    /// ([`NominalArm`]: the coupled reference feedforward); none: each
    /// joint's own nominal model.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub robot: Option<String>,
    /// `[defaults]`: start values of parameters, replacing the math crate's
    /// defaults (`cargo xtask bundle --robot` derives them from the robot
    /// file). Keys are the archive's parameter names; per-joint parameters take
    /// an array of n numbers, others a number (Integer: a whole number,
    /// Boolean: true/false).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub defaults: Option<toml::Table>,
}

impl ControllerFile {
    /// The archive kind of `law`.
    pub fn kind(&self) -> Result<ArchiveKind, String> {
        match self.law.as_str() {
            "rnn-dsc" => Ok(ArchiveKind::RnnDsc),
            "composite" => Ok(ArchiveKind::Composite),
            other => Err(format!(
                "law = '{other}': expected 'rnn-dsc' or 'composite'"
            )),
        }
    }

    /// The nominal arm of `robot`, read from the `resources` folder.
    pub fn arm(&self, resources: &Path) -> Result<Option<NominalArm>, String> {
        let Some(name) = &self.robot else {
            return Ok(None);
        };
        let (path, file) = fmi_export::parse_resource(resources, name, RobotFile::parse)?;
        let at = |e: String| format!("{}: {e}", path.display());
        let urdf = match &file.urdf {
            Some(u) => Some(
                fmi_export::read_named_resource(
                    resources,
                    u,
                    flexjoint_dynamics::spatial::MAX_URDF_BYTES as u64,
                )
                .map_err(|e| at(format!("urdf = {u:?}: {e}")))?,
            ),
            None => None,
        };
        let robot = file.spatial_chain(urdf.as_deref()).map_err(at)?;
        if robot.n() != self.n {
            return Err(at(format!(
                "the robot has {} joints, the controller n = {}",
                robot.n(),
                self.n
            )));
        }
        NominalArm::new(robot)
            .map(Some)
            .map_err(|e| at(e.to_string()))
    }

    /// The archive's parameter table and settings: the math crate's defaults
    /// with the nominal arm `arm`, then `[defaults]` (checked as at
    /// initialization, the key named).
    pub fn settings(
        &self,
        arm: Option<NominalArm>,
    ) -> Result<(ArchiveKind, ParamTable<ControllerParams>, ControllerParams), String> {
        let kind = self.kind()?;
        let table = kind.table(self.n, arm.is_some());
        let mut s = kind.defaults(self.n);
        s.arm = arm;
        if let Some(d) = &self.defaults {
            table.apply_defaults(&mut s, d)?;
            let checked = table.validate(&s).and_then(|()| {
                Controller::new(s.clone(), 0.0)
                    .map(drop)
                    .map_err(String::from)
            });
            checked.map_err(|e| format!("[defaults] gives an invalid parameter set: {e}"))?;
        }
        Ok((kind, table, s))
    }
}

/// One controller instance: the settings until initialization ends, then the
/// pipeline built from them.
#[derive(Clone)]
pub struct ControllerFmu {
    params: ParamTable<ControllerParams>,
    settings: ControllerParams,
    ctl: Option<Controller>,
    /// The inputs and `t_meas` as set before the pipeline exists.
    inputs: Vec<f64>,
    stamp: f64,
    /// The start time (the built-in reference before initialization ends).
    start_time: f64,
}

impl ControllerFmu {
    fn n(&self) -> usize {
        self.settings.n
    }

    /// `q_d` of joint `i` before the pipeline exists.
    fn reference_before_start(&self, i: usize) -> f64 {
        let q_ref = self.inputs[4 * self.n() + i];
        self.settings
            .reference_before_start(i, self.start_time, q_ref)
    }

    fn param(&self, slot: usize) -> Value {
        self.params.get(&self.settings, slot)
    }
}

impl Model for ControllerFmu {
    type Tag = CtrlVar;

    fn load(resources: &Path) -> Result<(Self, Table<CtrlVar>), String> {
        let (path, file): (_, ControllerFile) =
            fmi_export::parse_resource(resources, RESOURCE_FILE, toml::from_str)?;
        fmi_export::check_joint_count(&path, file.n)?;
        let arm = file.arm(resources)?;
        let (kind, params, settings) = file
            .settings(arm)
            .map_err(|e| format!("{}: {e}", path.display()))?;
        let table = variables::table(&file.model_identifier, kind, &params, &settings);
        let n = file.n;
        Ok((
            ControllerFmu {
                params,
                settings,
                ctl: None,
                inputs: vec![0.0; N_SIGNALS * n],
                stamp: f64::NEG_INFINITY,
                start_time: 0.0,
            },
            table,
        ))
    }

    fn get_real(&mut self, tag: CtrlVar) -> f64 {
        let n = self.n();
        match (tag, &mut self.ctl) {
            (CtrlVar::Input(k), Some(c)) => c.input(k),
            (CtrlVar::Input(k), None) => self.inputs[k],
            (CtrlVar::Stamp, Some(c)) => c.stamp(),
            (CtrlVar::Stamp, None) => self.stamp,
            (CtrlVar::U(i), Some(c)) => c.u()[i],
            (CtrlVar::QD(i), Some(c)) => c.q_d()[i],
            (CtrlVar::QCmd(i), Some(c)) => c.q_cmd()[i],
            (CtrlVar::E(i), Some(c)) => c.e(i),
            (CtrlVar::U(_), None) => 0.0,
            (CtrlVar::QD(i) | CtrlVar::QCmd(i), None) => self.reference_before_start(i),
            (CtrlVar::E(i), None) => self.inputs[i] - self.reference_before_start(i.min(n - 1)),
            (CtrlVar::Param(s), _) => self.param(s).as_f64(),
            (CtrlVar::Dropouts, _) => unreachable!("an Integer"),
        }
    }

    fn set_real(&mut self, tag: CtrlVar, v: f64) {
        match (tag, &mut self.ctl) {
            (CtrlVar::Input(k), Some(c)) => c.set_input(k, v),
            (CtrlVar::Input(k), None) => self.inputs[k] = v,
            (CtrlVar::Stamp, Some(c)) => c.set_stamp(v),
            (CtrlVar::Stamp, None) => self.stamp = v,
            (CtrlVar::Param(s), _) => {
                // A Real parameter takes any value here; its range is checked
                // when initialization ends.
                let _ = self.params.set(&mut self.settings, s, Value::Real(v));
            }
            _ => unreachable!("outputs are not settable"),
        }
    }

    fn get_integer(&mut self, tag: CtrlVar) -> i32 {
        match tag {
            CtrlVar::Dropouts => self
                .ctl
                .as_ref()
                .map_or(0, |c| c.dropouts().min(i32::MAX as u64) as i32),
            CtrlVar::Param(s) => self.param(s).as_f64() as i32,
            _ => unreachable!("not an Integer"),
        }
    }

    fn set_integer(&mut self, tag: CtrlVar, v: i32) -> Result<(), String> {
        match tag {
            CtrlVar::Param(s) => self.params.set(&mut self.settings, s, Value::Integer(v)),
            _ => unreachable!("only parameters are settable Integers"),
        }
    }

    fn get_boolean(&mut self, tag: CtrlVar) -> bool {
        match tag {
            CtrlVar::Param(s) => self.param(s).as_f64() != 0.0,
            _ => unreachable!("only parameters are Booleans"),
        }
    }

    fn set_boolean(&mut self, tag: CtrlVar, v: bool) {
        match tag {
            CtrlVar::Param(s) => {
                let _ = self.params.set(&mut self.settings, s, Value::Boolean(v));
            }
            _ => unreachable!("only parameters are Booleans"),
        }
    }

    fn exit_initialization(&mut self, start_time: f64) -> Result<(), String> {
        self.params.validate(&self.settings)?;
        let mut c = Controller::new(self.settings.clone(), start_time)?;
        c.set_inputs(&self.inputs);
        c.set_stamp(self.stamp);
        self.ctl = Some(c);
        self.start_time = start_time;
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64) -> StepOutcome {
        let Some(c) = &mut self.ctl else {
            return StepOutcome::Error("fmi2DoStep before initialization".into());
        };
        match c.step(t, h) {
            Ok(StepNote::None) => StepOutcome::Ok,
            Ok(StepNote::Warning(w)) => StepOutcome::Warning(w),
            Ok(StepNote::Event(w)) => StepOutcome::Event(w),
            Err(StepError::Refused(m)) => StepOutcome::Error(m),
            Err(StepError::Discard(m)) => StepOutcome::Discard(m),
        }
    }

    fn save(&self, w: &mut StateWriter) {
        w.f64s(&self.params.values(&self.settings));
        w.f64s(&self.inputs);
        w.f64(self.stamp);
        w.f64(self.start_time);
        let mut state = Vec::new();
        if let Some(c) = &self.ctl {
            c.write_state(&mut state);
        }
        w.u8(u8::from(self.ctl.is_some()));
        w.f64s(&state);
    }

    fn restore(&mut self, r: &mut StateReader) -> Result<(), String> {
        let values = r.f64_vec()?;
        let mut settings = self.settings.clone();
        self.params.set_values(&mut settings, &values)?;
        let mut inputs = vec![0.0; self.inputs.len()];
        r.f64s_into(&mut inputs)?;
        let stamp = r.f64()?;
        let start_time = r.f64()?;
        let built = r.u8()?;
        let state = r.f64_vec()?;
        let ctl = match built {
            0 if state.is_empty() => None,
            1 => {
                self.params.validate(&settings)?;
                let mut c = Controller::new(settings.clone(), start_time)?;
                c.read_state(&state)?;
                Some(c)
            }
            _ => return Err("serialized controller state does not match its flag".into()),
        };
        self.settings = settings;
        self.inputs = inputs;
        self.stamp = stamp;
        self.start_time = start_time;
        self.ctl = ctl;
        Ok(())
    }
}

fmi_export::export_fmu!(ControllerFmu);

#[cfg(test)]
mod tests;
