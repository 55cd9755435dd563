//! The project's one FMI 2.0 export layer.
//!
//! An FMU adapter implements [`Model`] (its equations and a variable table)
//! and invokes [`export_fmu!`]; everything else — the C ABI, the standard's
//! state machine, argument and value-reference checks, logging, FMU state
//! save/restore and serialization, panic containment — lives here, once, for
//! every FMU of the project.

pub mod abi;
pub mod fsm;
mod instance;
mod logging;
pub mod params;
pub mod state_io;
mod table;
pub mod types;
mod uri;

pub use fmi2_sys;
pub use instance::{Instance, Run};
pub use model_description;
pub use params::{units, Access, Check, ParamDef, ParamTable, Value};
pub use state_io::{StateReader, StateWriter, MAX_STATE_BYTES};
pub use table::{ModelInfo, TableBuilder};
pub use uri::{
    check_joint_count, parse_resource, read_named_resource, read_resource, resource_path,
    MAX_JOINTS, MAX_RESOURCE_BYTES,
};

use model_description::ModelDescription;
use std::path::Path;

/// A model's variable table: the model description (names, value
/// references, causality, ...) plus, for each variable, the adapter's tag
/// that says which field of the model it is. Value reference `vr` is
/// `description.variables[vr]` and `tags[vr]`.
#[derive(Debug, Clone)]
pub struct Table<T> {
    pub description: ModelDescription,
    pub tags: Vec<T>,
    /// Value references of the inputs that take any value, NaN and infinity
    /// included (measurements a model rides over when they drop out).
    pub non_finite_inputs: Vec<u32>,
}

/// Result of a Co-Simulation step.
#[derive(Debug, Clone, PartialEq)]
pub enum StepOutcome {
    Ok,
    /// The step completed as it should; the master may like to know why it
    /// went as it did (logged under `logEvents`, fmi2DoStep returns fmi2OK).
    Event(String),
    /// The step completed; the master hears of something (logged under
    /// `logStatusWarning`, fmi2DoStep returns fmi2Warning).
    Warning(String),
    /// The step could not be completed (e.g. the state became non-finite);
    /// the model is left at the communication point it started from.
    Discard(String),
    Error(String),
}

/// One FMU's equations, as the export layer sees them. Values are checked
/// for type, causality, variability and state by the layer before these
/// methods are called; the model only checks what is physical (e.g.
/// positive masses) and reports it with the variable's name.
pub trait Model: Clone + Send + 'static {
    /// Which model quantity a value reference designates.
    type Tag: Copy + Send + std::fmt::Debug + 'static;

    /// Builds the model and its variable table from the FMU's `resources/`
    /// folder (the same configuration `cargo xtask bundle` used for the XML).
    fn load(resources: &Path) -> Result<(Self, Table<Self::Tag>), String>;

    fn get_real(&mut self, tag: Self::Tag) -> f64;
    fn set_real(&mut self, tag: Self::Tag, value: f64);
    fn get_integer(&mut self, _tag: Self::Tag) -> i32 {
        unreachable!("the variable table has no Integer variables")
    }
    /// Sets an Integer; `Err` refuses a value outside the variable's range
    /// (the message names the variable and the range).
    fn set_integer(&mut self, _tag: Self::Tag, _value: i32) -> Result<(), String> {
        unreachable!("the variable table has no Integer variables")
    }
    fn get_boolean(&mut self, _tag: Self::Tag) -> bool {
        unreachable!("the variable table has no Boolean variables")
    }
    fn set_boolean(&mut self, _tag: Self::Tag, _value: bool) {
        unreachable!("the variable table has no Boolean variables")
    }

    /// Called by fmi2ExitInitializationMode: validates the parameters (the
    /// error names the offending variable) and prepares the run.
    fn exit_initialization(&mut self, start_time: f64) -> Result<(), String>;

    /// Model Exchange: the number of continuous states (0 for CS-only models).
    fn n_states(&self) -> usize {
        0
    }
    fn get_states(&self, _x: &mut [f64]) {}
    fn set_states(&mut self, _x: &[f64]) {}
    fn set_time(&mut self, _t: f64) {}
    /// The state derivatives at the current time, states and inputs;
    /// `Err` when they are not finite.
    fn get_derivatives(&mut self, _dx: &mut [f64]) -> Result<(), String> {
        Ok(())
    }

    /// fmi2GetDirectionalDerivative (FMI 2.0, section 2.1.9): writes
    /// `dv_unknown = J * dv_known`, where `J[i][j]` is the partial
    /// derivative of the unknown `unknowns[i]` (a state derivative or an
    /// output) with respect to the known `knowns[j]` (a continuous state or
    /// an input) at the current time, states and inputs, all other knowns
    /// held. The layer calls it only when the table's capabilities declare
    /// `provides_directional_derivative` (which writes
    /// providesDirectionalDerivative="true" on both interfaces), in a state
    /// the standard allows, with the tags of checked value references, a
    /// finite seed and `dv_unknown.len() == unknowns.len()`,
    /// `dv_known.len() == knowns.len()`; it refuses a non-finite result.
    /// `Err` says why the derivative cannot be computed. The default: not
    /// provided.
    fn directional_derivative(
        &mut self,
        _unknowns: &[Self::Tag],
        _knowns: &[Self::Tag],
        _dv_known: &[f64],
        _dv_unknown: &mut [f64],
    ) -> Result<(), String> {
        Err("this model does not provide directional derivatives".into())
    }

    /// Co-Simulation: advances from communication point `t` by `h` with the
    /// inputs held.
    fn do_step(&mut self, t: f64, h: f64) -> StepOutcome;

    /// Writes the complete mutable state (everything `load` does not
    /// reproduce) in an explicit format.
    fn save(&self, w: &mut StateWriter);
    /// Reads what `save` wrote.
    fn restore(&mut self, r: &mut StateReader) -> Result<(), String>;
}

/// `generationTool` of every FMU of the project.
pub const GENERATION_TOOL: &str = concat!("flexjoint-fmu fmi-export ", env!("CARGO_PKG_VERSION"));

/// Exports the fmi2 C functions for one [`Model`] type. Call once, in the
/// adapter's cdylib crate.
#[macro_export]
macro_rules! export_fmu {
    ($model:ty) => {
        $crate::export_fmu_functions!($model);
    };
}

#[cfg(test)]
mod tests;
