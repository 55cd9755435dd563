//! One FMU instance: the model, its variable table, the state machine and
//! the logger. Every fmi2 function's logic is a method here, on safe Rust
//! slices; `abi` only turns C pointers into those slices.

use crate::fsm::{Allowed, State};
use crate::logging::{Category, Log};
use crate::state_io::Snapshot;
use crate::types::{fmi2False, fmi2String, EventInfo, FmuType, Status};
use crate::{resource_path, Model, StepOutcome, Table};
use model_description::{BaseType, Causality, Initial, ScalarVariable, VarType, Variability};

/// Returns the refusal's status from the enclosing function when a guard
/// (`Result<(), Status>`) refuses the call.
macro_rules! try_status {
    ($guard:expr) => {
        if let Err(s) = $guard {
            return s;
        }
    };
}

/// Marks live instances, so that a stale or foreign pointer is reported
/// instead of used (best effort: the standard makes such calls undefined).
/// The value stored is this constant XOR an address unique to the model
/// type in this binary ([`owner_tag`]), so that an instance of another FMU
/// loaded in the same process (even one built from the same code) is
/// refused too.
pub(crate) const INSTANCE_MAGIC: u64 = 0x464a_5249_4e53_5431; // "FJRINST1"

/// An address unique to the model type `M` in this loaded binary.
pub(crate) fn owner_tag<M: Model>() -> u64 {
    INSTANCE_MAGIC ^ (owner_tag::<M> as *const () as usize as u64)
}

/// Where one run of an instance is: the machine state, the experiment
/// fmi2SetupExperiment set up, and the times. An FMU state saves and
/// restores it whole (with the model).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Run {
    pub state: State,
    pub start_time: f64,
    /// fmi2SetupExperiment's stopTime, if defined: computing past it is an
    /// error (FMI 2.0, 2.1.6).
    pub stop_time: Option<f64>,
    pub time: f64,
    /// fmi2SetTime may not go before this (last completed integrator step,
    /// or the last event).
    pub earliest_time: f64,
}

impl Run {
    /// As fmi2Instantiate and fmi2Reset leave it.
    pub const INSTANTIATED: Run = Run {
        state: State::Instantiated,
        start_time: 0.0,
        stop_time: None,
        time: 0.0,
        earliest_time: 0.0,
    };
}

/// One instance created by fmi2Instantiate.
#[repr(C)]
pub struct Instance<M: Model> {
    pub(crate) magic: u64,
    pub(crate) log: Log,
    pub(crate) fatal: bool,
    /// Test hook (`fmiexport_debug_inject_panic`): the next call of this
    /// function panics inside the layer's panic containment.
    #[doc(hidden)]
    pub inject_panic: Option<String>,
    /// The FMU states this instance handed out, not yet freed. A state
    /// pointer from the master is looked up here, never dereferenced
    /// blindly; fmi2FreeInstance frees what the master did not (FMI 2.0,
    /// 2.1.5: it "frees all the allocated memory").
    states: Vec<Box<Snapshot<M>>>,
    fmu_type: FmuType,
    run: Run,
    model: M,
    /// The model as loaded, for fmi2Reset.
    initial: M,
    table: Table<M::Tag>,
    /// One [`Access`] per value reference, from `table`.
    access: Vec<Access>,
    guid: String,
    /// fmi2GetDirectionalDerivative's buffers, kept between calls: a
    /// master asks for a Jacobian one column per call, each call with the
    /// same unknowns.
    jacobian: JacobianRefs<M::Tag>,
}

/// The unknowns of the last fmi2GetDirectionalDerivative whose references
/// all passed the checks, with their tags (a call with the same unknowns
/// reuses them: the table never changes), and the knowns' tags.
struct JacobianRefs<T> {
    unknown_refs: Vec<u32>,
    unknown_tags: Vec<T>,
    known_tags: Vec<T>,
}

impl<T> JacobianRefs<T> {
    fn new() -> Self {
        JacobianRefs {
            unknown_refs: Vec::new(),
            unknown_tags: Vec::new(),
            known_tags: Vec::new(),
        }
    }
}

/// The message for an FMU state pointer that is not one of this instance's.
pub fn not_a_state(p: *const std::ffi::c_void) -> String {
    if p.is_null() {
        "FMUstate is NULL".to_string()
    } else {
        format!(
            "FMUstate {p:p} is not a live state of this instance (freed, or from another \
             instance: move states between instances with fmi2SerializeFMUstate and \
             fmi2DeSerializeFMUstate)"
        )
    }
}

fn effective_initial(v: &ScalarVariable) -> Option<Initial> {
    v.initial.or(match v.causality {
        Causality::Parameter => Some(Initial::Exact),
        Causality::Output | Causality::Local | Causality::CalculatedParameter => {
            if v.variability == Variability::Constant {
                Some(Initial::Exact)
            } else {
                Some(Initial::Calculated)
            }
        }
        Causality::Input | Causality::Independent => None,
    })
}

/// Whether `v` may be set by fmi2SetXXX in `state` (FMI 2.0, section
/// 2.2.7, the table of fmi2SetXXX per state).
fn settable_in(v: &ScalarVariable, state: State) -> bool {
    if v.variability == Variability::Constant {
        return false;
    }
    let input = v.causality == Causality::Input;
    let tunable_parameter =
        v.causality == Causality::Parameter && v.variability == Variability::Tunable;
    let initial = effective_initial(v);
    match state {
        State::Instantiated => input || matches!(initial, Some(Initial::Exact | Initial::Approx)),
        State::InitializationMode => input || initial == Some(Initial::Exact),
        State::EventMode | State::StepComplete => input || tunable_parameter,
        State::ContinuousTimeMode => input && v.variability == Variability::Continuous,
        _ => false,
    }
}

/// What fmi2GetXXX/fmi2SetXXX check per value, for one variable, in one
/// word computed at instantiation, so that the per-value checks of the step
/// path are a load and two tests instead of a walk through the
/// `ScalarVariable` (whose strings and enums are only read to word an error).
/// Bits 0-7: the [`State`]s in which the variable may be set ([`settable_in`],
/// same bit per state as `State`); bits 8-9: the base type; bit 10: the
/// value may be infinite (parameters, e.g. an unlimited bound); bits 11-12:
/// may be an unknown / a known of a directional derivative; bit 13: any
/// value, NaN included (inputs the model rides over when they drop out).
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
struct Access(u16);

impl Access {
    const TYPE_SHIFT: u16 = 8;
    const MAY_BE_INFINITE: u16 = 1 << 10;
    const UNKNOWN: u16 = 1 << 11;
    const KNOWN: u16 = 1 << 12;
    const ANY_VALUE: u16 = 1 << 13;

    fn of(v: &ScalarVariable) -> Access {
        let states = State::ALL
            .iter()
            .filter(|&&s| settable_in(v, s))
            .fold(0, |m, s| m | s.bit());
        let infinite = if v.causality == Causality::Parameter {
            Self::MAY_BE_INFINITE
        } else {
            0
        };
        Access(states | (Self::type_code(v.kind.base_type()) << Self::TYPE_SHIFT) | infinite)
    }

    fn type_code(t: BaseType) -> u16 {
        match t {
            BaseType::Real => 0,
            BaseType::Integer => 1,
            BaseType::Boolean => 2,
            BaseType::String => 3,
        }
    }

    /// One word per variable of `variables`, with the roles of
    /// fmi2GetDirectionalDerivative (FMI 2.0, 2.1.9): a Real state derivative
    /// or output may be an unknown, a continuous state (a variable some
    /// derivative names) or a Real input a known.
    fn table(variables: &[ScalarVariable], non_finite_inputs: &[u32]) -> Vec<Access> {
        let mut words: Vec<Access> = variables.iter().map(Access::of).collect();
        for &r in non_finite_inputs {
            words[r as usize].0 |= Self::ANY_VALUE;
        }
        for (i, v) in variables.iter().enumerate() {
            let real = v.kind.base_type() == BaseType::Real;
            if let VarType::Real {
                derivative: Some(d),
                ..
            } = v.kind
            {
                words[i].0 |= Self::UNKNOWN;
                if let Some(state) = d.checked_sub(1).and_then(|s| words.get_mut(s)) {
                    state.0 |= Self::KNOWN;
                }
            }
            if real && v.causality == Causality::Output {
                words[i].0 |= Self::UNKNOWN;
            }
            if real && v.causality == Causality::Input {
                words[i].0 |= Self::KNOWN;
            }
        }
        words
    }

    fn may_be_unknown(self) -> bool {
        self.0 & Self::UNKNOWN != 0
    }

    fn may_be_known(self) -> bool {
        self.0 & Self::KNOWN != 0
    }

    fn is(self, t: BaseType) -> bool {
        (self.0 >> Self::TYPE_SHIFT) & 3 == Self::type_code(t)
    }

    fn settable_in(self, state: State) -> bool {
        self.0 & state.bit() != 0
    }

    /// NaN and infinity only where the variable allows them.
    fn admits(self, x: f64) -> bool {
        self.0 & Self::ANY_VALUE != 0
            || (!x.is_nan() && (x.is_finite() || self.0 & Self::MAY_BE_INFINITE != 0))
    }
}

impl<M: Model> Instance<M> {
    /// fmi2Instantiate once the C strings are read: loads the model from
    /// the resource location and checks that it is the FMU the master
    /// means (GUID) and has the interface asked for. On error the logger
    /// comes back with the message, for fmi2Instantiate to log.
    #[doc(hidden)]
    pub fn create(
        log: Log,
        fmu_type: FmuType,
        guid: &str,
        resource_location: &str,
    ) -> Result<Self, (Log, String)> {
        let path = match resource_path(resource_location) {
            Ok(p) => p,
            Err(e) => return Err((log, e)),
        };
        let (model, table) = match M::load(&path) {
            Ok(x) => x,
            Err(e) => {
                let msg = format!("cannot load the model from '{}': {e}", path.display());
                return Err((log, msg));
            }
        };
        let expected = table.description.guid();
        if guid != expected {
            let msg = format!(
                "GUID mismatch: the master gave {guid}, this FMU's interface is {expected} \
                 (modelDescription.xml and binary are from different builds?)"
            );
            return Err((log, msg));
        }
        let caps = &table.description.capabilities;
        let supported = match fmu_type {
            FmuType::ModelExchange => caps.model_exchange,
            FmuType::CoSimulation => caps.co_simulation,
        };
        if !supported {
            return Err((log, format!("this FMU does not implement {fmu_type:?}")));
        }
        Ok(Instance::new(log, fmu_type, model, table, expected))
    }

    pub(crate) fn new(
        log: Log,
        fmu_type: FmuType,
        model: M,
        table: Table<M::Tag>,
        guid: String,
    ) -> Self {
        Instance {
            magic: owner_tag::<M>(),
            log,
            fatal: false,
            inject_panic: None,
            states: Vec::new(),
            fmu_type,
            run: Run::INSTANTIATED,
            initial: model.clone(),
            model,
            access: Access::table(&table.description.variables, &table.non_finite_inputs),
            table,
            guid,
            jacobian: JacobianRefs::new(),
        }
    }

    pub fn state(&self) -> State {
        self.run.state
    }

    pub fn model(&self) -> &M {
        &self.model
    }

    pub fn time(&self) -> f64 {
        self.run.time
    }

    /// Logs an error for `func`, enters the Error state, returns fmi2Error.
    #[doc(hidden)]
    pub fn fail(&mut self, func: &str, msg: impl AsRef<str>) -> Status {
        self.log.log(
            Status::Error,
            Category::Error,
            &format!("{func}: {}", msg.as_ref()),
        );
        self.run.state = State::Error;
        Status::Error
    }

    #[doc(hidden)]
    pub fn event(&self, msg: &str) {
        self.log.log(Status::Ok, Category::Events, msg);
    }

    /// Checks that `func` may be called now.
    #[doc(hidden)]
    pub fn guard(&mut self, func: &str, allowed: Allowed) -> Result<(), Status> {
        if allowed.contains(self.run.state) {
            Ok(())
        } else {
            let state = self.run.state;
            Err(self.fail(func, format!("not allowed in state {state}")))
        }
    }

    fn require(&mut self, func: &str, fmu_type: FmuType) -> Result<(), Status> {
        if self.fmu_type == fmu_type {
            Ok(())
        } else {
            let (t, state) = (self.fmu_type, self.run.state);
            Err(self.fail(
                func,
                format!("not available: the instance was created for {t:?} (state {state})"),
            ))
        }
    }

    /// The tag of `vr` if it is a `ty` variable; otherwise logs why.
    #[inline]
    fn variable(&mut self, func: &str, vr: u32, ty: BaseType) -> Result<M::Tag, Status> {
        match self.access.get(vr as usize) {
            Some(a) if a.is(ty) => Ok(self.table.tags[vr as usize]),
            _ => Err(self.wrong_variable(func, vr, ty)),
        }
    }

    #[cold]
    fn wrong_variable(&mut self, func: &str, vr: u32, ty: BaseType) -> Status {
        let Some(v) = self.table.description.variables.get(vr as usize) else {
            return self.fail(func, format!("unknown value reference {vr}"));
        };
        let (actual, name) = (v.kind.base_type(), v.name.clone());
        self.fail(
            func,
            format!("value reference {vr} ({name}) is a {actual:?} variable, not {ty:?}"),
        )
    }

    /// `vr` (already checked by `variable`) may be set in the current state.
    #[inline]
    fn check_settable(&mut self, func: &str, vr: u32) -> Result<(), Status> {
        if self.access[vr as usize].settable_in(self.run.state) {
            Ok(())
        } else {
            Err(self.not_settable(func, vr))
        }
    }

    #[cold]
    fn not_settable(&mut self, func: &str, vr: u32) -> Status {
        let v = &self.table.description.variables[vr as usize];
        let msg = format!(
            "{} (causality {:?}, variability {:?}) cannot be set in state {}",
            v.name, v.causality, v.variability, self.run.state
        );
        self.fail(func, msg)
    }

    /// `x` is an acceptable value of `vr`: never NaN, infinite only for
    /// parameters (whose range the model checks).
    #[inline]
    fn admits(&self, vr: u32, x: f64) -> bool {
        self.access[vr as usize].admits(x)
    }

    // ---- common functions -------------------------------------------------

    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> Status {
        const F: &str = "fmi2SetDebugLogging";
        try_status!(self.guard(F, Allowed::SET_DEBUG_LOGGING));
        match self.log.set(on, categories) {
            Ok(()) => Status::Ok,
            Err(e) => self.fail(F, e),
        }
    }

    pub fn setup_experiment(&mut self, start_time: f64, stop_time: Option<f64>) -> Status {
        const F: &str = "fmi2SetupExperiment";
        try_status!(self.guard(F, Allowed::SETUP_EXPERIMENT));
        if !start_time.is_finite() {
            return self.fail(F, format!("startTime {start_time} is not finite"));
        }
        if let Some(stop) = stop_time {
            if stop.is_nan() || stop < start_time {
                return self.fail(
                    F,
                    format!("stopTime {stop} is before startTime {start_time}"),
                );
            }
        }
        self.run = Run {
            start_time,
            stop_time,
            time: start_time,
            earliest_time: start_time,
            ..self.run
        };
        Status::Ok
    }

    /// `Err(message)` when `t` is past the defined stopTime (with a
    /// tolerance for the rounding of accumulated communication points).
    fn check_stop_time(&self, t: f64, slack: f64) -> Result<(), String> {
        match self.run.stop_time {
            Some(stop) if t > stop + 1e-9 * (1.0 + stop.abs()) + slack => Err(format!(
                "t = {t} is past the stopTime {stop} given to fmi2SetupExperiment"
            )),
            _ => Ok(()),
        }
    }

    pub fn enter_initialization_mode(&mut self) -> Status {
        const F: &str = "fmi2EnterInitializationMode";
        try_status!(self.guard(F, Allowed::ENTER_INITIALIZATION_MODE));
        self.run.time = self.run.start_time;
        self.model.set_time(self.run.time);
        self.run.state = State::InitializationMode;
        Status::Ok
    }

    pub fn exit_initialization_mode(&mut self) -> Status {
        const F: &str = "fmi2ExitInitializationMode";
        try_status!(self.guard(F, Allowed::EXIT_INITIALIZATION_MODE));
        if let Err(e) = self.model.exit_initialization(self.run.start_time) {
            return self.fail(F, e);
        }
        self.run.state = match self.fmu_type {
            FmuType::ModelExchange => State::EventMode,
            FmuType::CoSimulation => State::StepComplete,
        };
        self.event("initialization done");
        Status::Ok
    }

    pub fn terminate(&mut self) -> Status {
        const F: &str = "fmi2Terminate";
        try_status!(self.guard(F, Allowed::TERMINATE));
        self.run.state = State::Terminated;
        Status::Ok
    }

    pub fn reset(&mut self) -> Status {
        const F: &str = "fmi2Reset";
        try_status!(self.guard(F, Allowed::RESET));
        self.model = self.initial.clone();
        self.run = Run::INSTANTIATED;
        self.event("reset to the instantiated state");
        Status::Ok
    }

    /// The common walk of fmi2Get*: the state guard, then for each value
    /// reference its type, then `get` (which may refuse).
    fn get_each<T>(
        &mut self,
        func: &str,
        ty: BaseType,
        vr: &[u32],
        out: &mut [T],
        mut get: impl FnMut(&mut Self, u32, M::Tag) -> Result<T, Status>,
    ) -> Status {
        try_status!(self.guard(func, Allowed::GET_VALUES));
        for (&r, o) in vr.iter().zip(out.iter_mut()) {
            match self.variable(func, r, ty).and_then(|tag| get(self, r, tag)) {
                Ok(x) => *o = x,
                Err(s) => return s,
            }
        }
        Status::Ok
    }

    pub fn get_real(&mut self, vr: &[u32], out: &mut [f64]) -> Status {
        const F: &str = "fmi2GetReal";
        self.get_each(F, BaseType::Real, vr, out, |inst, r, tag| {
            let x = inst.model.get_real(tag);
            // Never a silently wrong number: a value the model could not
            // compute (only parameters may be infinite) is an error.
            if !inst.admits(r, x) {
                let v = &inst.table.description.variables[r as usize];
                let msg = format!(
                    "{} = {x} is non-finite: the model cannot compute it for the current \
                     inputs and state (t = {})",
                    v.name, inst.run.time
                );
                return Err(inst.fail(F, msg));
            }
            Ok(x)
        })
    }

    pub fn get_integer(&mut self, vr: &[u32], out: &mut [i32]) -> Status {
        self.get_each(
            "fmi2GetInteger",
            BaseType::Integer,
            vr,
            out,
            |inst, _, tag| Ok(inst.model.get_integer(tag)),
        )
    }

    /// Values as `fmi2Boolean` (no copy through a temporary, whatever nvr
    /// the master passes).
    pub fn get_boolean(&mut self, vr: &[u32], out: &mut [i32]) -> Status {
        self.get_each(
            "fmi2GetBoolean",
            BaseType::Boolean,
            vr,
            out,
            |inst, _, tag| Ok(inst.model.get_boolean(tag) as i32),
        )
    }

    /// fmi2GetString: see [`Self::get_or_set_string`].
    pub fn get_string(&mut self, vr: &[u32], _value: &mut [fmi2String]) -> Status {
        self.get_or_set_string("fmi2GetString", vr, Allowed::GET_VALUES)
    }

    /// fmi2SetString: see [`Self::get_or_set_string`].
    pub fn set_string(&mut self, vr: &[u32], _value: &[fmi2String]) -> Status {
        self.get_or_set_string("fmi2SetString", vr, Allowed::SET_DISCRETE_VALUES)
    }

    /// The project's FMUs have no String variables: any value reference is
    /// an error (unknown, or of another type).
    fn get_or_set_string(&mut self, func: &str, vr: &[u32], allowed: Allowed) -> Status {
        try_status!(self.guard(func, allowed));
        if let Some(&r) = vr.first() {
            return match self.variable(func, r, BaseType::String) {
                Ok(_) => unreachable!("no String variables"),
                Err(s) => s,
            };
        }
        Status::Ok
    }

    /// The common walk of fmi2Set*: the state guard, then for each value
    /// reference its type and whether it may be set now, then `set` (which
    /// may refuse).
    fn set_each<T: Copy>(
        &mut self,
        func: &str,
        allowed: Allowed,
        ty: BaseType,
        vr: &[u32],
        values: &[T],
        mut set: impl FnMut(&mut Self, u32, M::Tag, T) -> Result<(), Status>,
    ) -> Status {
        try_status!(self.guard(func, allowed));
        for (&r, &x) in vr.iter().zip(values) {
            let tag = match self.variable(func, r, ty) {
                Ok(t) => t,
                Err(s) => return s,
            };
            try_status!(self
                .check_settable(func, r)
                .and_then(|()| set(self, r, tag, x)));
        }
        Status::Ok
    }

    pub fn set_real(&mut self, vr: &[u32], values: &[f64]) -> Status {
        const F: &str = "fmi2SetReal";
        self.set_each(
            F,
            Allowed::SET_VALUES,
            BaseType::Real,
            vr,
            values,
            |inst, r, tag, x| {
                // NaN is a value only of the inputs the model declares so; an
                // infinite value of those and of parameters, whose range the
                // model checks (e.g. an unlimited torque bound).
                if !inst.admits(r, x) {
                    let name = inst.table.description.variables[r as usize].name.clone();
                    return Err(inst.fail(F, format!("{name} = {x} is not finite")));
                }
                inst.model.set_real(tag, x);
                Ok(())
            },
        )
    }

    pub fn set_integer(&mut self, vr: &[u32], values: &[i32]) -> Status {
        let (f, allowed) = ("fmi2SetInteger", Allowed::SET_DISCRETE_VALUES);
        self.set_each(
            f,
            allowed,
            BaseType::Integer,
            vr,
            values,
            |inst, _, tag, x| {
                inst.model
                    .set_integer(tag, x)
                    .map_err(|msg| inst.fail(f, msg))
            },
        )
    }

    /// Values as `fmi2Boolean`: any non-zero value is true.
    pub fn set_boolean(&mut self, vr: &[u32], values: &[i32]) -> Status {
        let (f, allowed) = ("fmi2SetBoolean", Allowed::SET_DISCRETE_VALUES);
        self.set_each(
            f,
            allowed,
            BaseType::Boolean,
            vr,
            values,
            |inst, _, tag, x| {
                inst.model.set_boolean(tag, x != 0);
                Ok(())
            },
        )
    }

    // ---- FMU state ----------------------------------------------------------

    fn snapshot(&self) -> Snapshot<M> {
        Snapshot {
            fmu_type: self.fmu_type,
            model: self.model.clone(),
            run: self.run,
        }
    }

    /// Takes ownership of a state and returns the address handed to the
    /// master.
    #[doc(hidden)]
    pub fn adopt_state(&mut self, s: Snapshot<M>) -> *mut Snapshot<M> {
        let mut b = Box::new(s);
        let p: *mut Snapshot<M> = &mut *b;
        self.states.push(b);
        p
    }

    /// fmi2GetFMUstate with *FMUstate = NULL: a new state.
    #[doc(hidden)]
    pub fn new_state(&mut self) -> *mut Snapshot<M> {
        let s = self.snapshot();
        self.adopt_state(s)
    }

    /// Where the state behind a master's pointer is in `states`, if this
    /// instance handed it out and it was not freed. Only addresses are
    /// compared: a stale or foreign pointer is never dereferenced.
    fn find_state(&self, p: *const std::ffi::c_void) -> Option<usize> {
        self.states
            .iter()
            .position(|b| std::ptr::eq(&**b as *const Snapshot<M> as *const std::ffi::c_void, p))
    }

    /// fmi2SerializeFMUstate / fmi2SerializedFMUstateSize of the state at `p`.
    #[doc(hidden)]
    pub fn serialize_at(&self, p: *const std::ffi::c_void) -> Result<Vec<u8>, String> {
        let i = self.find_state(p).ok_or_else(|| not_a_state(p))?;
        Ok(self.states[i].serialize(&self.guid))
    }

    /// fmi2DeSerializeFMUstate: a state of this FMU and interface from its
    /// bytes.
    #[doc(hidden)]
    pub fn deserialize(&self, data: &[u8]) -> Result<Snapshot<M>, String> {
        Snapshot::deserialize(data, &self.guid, self.fmu_type, &self.initial)
    }

    /// fmi2DeSerializeFMUstate into an existing state of this instance;
    /// false if `p` is not one (the caller then adopts a new one).
    #[doc(hidden)]
    pub fn replace_state(
        &mut self,
        p: *const std::ffi::c_void,
        s: Snapshot<M>,
    ) -> Result<(), Snapshot<M>> {
        match self.find_state(p) {
            Some(i) => {
                *self.states[i] = s;
                Ok(())
            }
            None => Err(s),
        }
    }

    /// fmi2FreeFMUstate: false if the pointer is not a live state of this
    /// instance.
    #[doc(hidden)]
    pub fn free_state(&mut self, p: *const std::ffi::c_void) -> bool {
        match self.find_state(p) {
            Some(i) => {
                drop(self.states.swap_remove(i));
                true
            }
            None => false,
        }
    }

    /// How many FMU states the master holds (for tests).
    pub fn live_states(&self) -> usize {
        self.states.len()
    }

    /// Overwrites an existing state in place (fmi2GetFMUstate with a
    /// non-NULL state reuses it).
    #[doc(hidden)]
    pub fn snapshot_into(&mut self, p: *const std::ffi::c_void) -> bool {
        let Some(i) = self.find_state(p) else {
            return false;
        };
        let s = &mut self.states[i];
        s.fmu_type = self.fmu_type;
        s.model.clone_from(&self.model);
        s.run = self.run;
        true
    }

    /// fmi2SetFMUstate with the state at `p`; refuses a pointer that is not
    /// a live state of this instance and a state of the other interface.
    #[doc(hidden)]
    pub fn restore_from(&mut self, p: *const std::ffi::c_void) -> Result<(), String> {
        let Some(i) = self.find_state(p) else {
            return Err(not_a_state(p));
        };
        let s = &self.states[i];
        if s.fmu_type != self.fmu_type {
            return Err(format!(
                "the state was taken from a {:?} instance, this one is {:?}",
                s.fmu_type, self.fmu_type
            ));
        }
        self.model.clone_from(&s.model);
        self.run = s.run;
        Ok(())
    }

    // ---- directional derivatives -------------------------------------------

    /// Whether the table declares providesDirectionalDerivative.
    pub fn provides_directional_derivative(&self) -> bool {
        self.table
            .description
            .capabilities
            .provides_directional_derivative
    }

    /// fmi2GetDirectionalDerivative once the arrays are slices (the state
    /// and the capability are checked by the caller): every unknown must be
    /// a state derivative or an output, every known a continuous state or
    /// an input (FMI 2.0, 2.1.9), the seed finite; the model gets their
    /// tags, and a result it cannot compute is an error, never a number.
    pub fn get_directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        dv_known: &[f64],
        dv_unknown: &mut [f64],
    ) -> Status {
        const F: &str = "fmi2GetDirectionalDerivative";
        let mut refs = std::mem::replace(&mut self.jacobian, JacobianRefs::new());
        let outcome =
            self.directional_derivative_with(&mut refs, unknowns, knowns, dv_known, dv_unknown);
        self.jacobian = refs;
        if let Err(s) = outcome {
            return s;
        }
        if let Some(i) = dv_unknown.iter().position(|x| !x.is_finite()) {
            let v = &self.table.description.variables[unknowns[i] as usize];
            let msg = format!(
                "the derivative of {} = {} is non-finite: the model cannot compute it for the \
                 current inputs and state (t = {})",
                v.name, dv_unknown[i], self.run.time
            );
            return self.fail(F, msg);
        }
        Status::Ok
    }

    /// The checks and the model's call of [`Self::get_directional_derivative`],
    /// the value references' tags collected into `refs`.
    fn directional_derivative_with(
        &mut self,
        refs: &mut JacobianRefs<M::Tag>,
        unknowns: &[u32],
        knowns: &[u32],
        dv_known: &[f64],
        dv_unknown: &mut [f64],
    ) -> Result<(), Status> {
        const F: &str = "fmi2GetDirectionalDerivative";
        let JacobianRefs {
            unknown_refs,
            unknown_tags,
            known_tags,
        } = refs;
        if unknown_refs.as_slice() != unknowns {
            unknown_refs.clear();
            unknown_tags.clear();
            for &r in unknowns {
                match self.jacobian_tag(F, r, "vUnknown_ref", Access::may_be_unknown) {
                    Ok(t) => unknown_tags.push(t),
                    Err(s) => {
                        // Nothing kept: the next call checks its unknowns again.
                        unknown_tags.clear();
                        return Err(s);
                    }
                }
            }
            unknown_refs.extend_from_slice(unknowns);
        }
        known_tags.clear();
        for &r in knowns {
            known_tags.push(self.jacobian_tag(F, r, "vKnown_ref", Access::may_be_known)?);
        }
        if let Some(i) = dv_known.iter().position(|x| !x.is_finite()) {
            return Err(self.fail(F, format!("dvKnown[{i}] = {} is not finite", dv_known[i])));
        }
        self.model
            .directional_derivative(unknown_tags, known_tags, dv_known, dv_unknown)
            .map_err(|e| self.fail(F, e))
    }

    /// The tag of `vr` if it may take the role `allowed` tests; otherwise
    /// logs why not (unknown reference, or the variable and its role).
    #[inline]
    fn jacobian_tag(
        &mut self,
        func: &str,
        vr: u32,
        argument: &str,
        allowed: fn(Access) -> bool,
    ) -> Result<M::Tag, Status> {
        match self.access.get(vr as usize) {
            Some(&a) if allowed(a) => Ok(self.table.tags[vr as usize]),
            Some(_) => {
                let v = &self.table.description.variables[vr as usize];
                let role = if argument == "vUnknown_ref" {
                    "a state derivative or an output"
                } else {
                    "a continuous state or an input"
                };
                let msg = format!(
                    "{argument}: value reference {vr} ({}, causality {:?}) is not {role}",
                    v.name, v.causality
                );
                Err(self.fail(func, msg))
            }
            None => Err(self.fail(func, format!("{argument}: unknown value reference {vr}"))),
        }
    }

    // ---- Model Exchange -----------------------------------------------------

    pub fn enter_event_mode(&mut self) -> Status {
        const F: &str = "fmi2EnterEventMode";
        try_status!(self.guard_me(F, Allowed::ENTER_EVENT_MODE));
        if let Err(e) = self.check_stop_time(self.run.time, 0.0) {
            return self.fail(F, e);
        }
        self.run.state = State::EventMode;
        self.run.earliest_time = self.run.time;
        Status::Ok
    }

    pub fn new_discrete_states(&mut self, info: &mut EventInfo) -> Status {
        const F: &str = "fmi2NewDiscreteStates";
        try_status!(self.guard_me(F, Allowed::NEW_DISCRETE_STATES));
        info.new_discrete_states_needed = fmi2False;
        info.terminate_simulation = fmi2False;
        info.nominals_of_continuous_states_changed = fmi2False;
        info.values_of_continuous_states_changed = fmi2False;
        info.next_event_time_defined = fmi2False;
        info.next_event_time = 0.0;
        Status::Ok
    }

    pub fn enter_continuous_time_mode(&mut self) -> Status {
        const F: &str = "fmi2EnterContinuousTimeMode";
        try_status!(self.guard_me(F, Allowed::ENTER_CONTINUOUS_TIME_MODE));
        self.run.state = State::ContinuousTimeMode;
        Status::Ok
    }

    pub fn completed_integrator_step(&mut self) -> Status {
        const F: &str = "fmi2CompletedIntegratorStep";
        try_status!(self.guard_me(F, Allowed::COMPLETED_INTEGRATOR_STEP));
        // An integrator may evaluate the derivatives past stopTime (CVODE
        // does); completing a step there is computing past it.
        if let Err(e) = self.check_stop_time(self.run.time, 0.0) {
            return self.fail(F, e);
        }
        self.run.earliest_time = self.run.time;
        Status::Ok
    }

    pub fn set_time(&mut self, t: f64) -> Status {
        const F: &str = "fmi2SetTime";
        try_status!(self.guard_me(F, Allowed::SET_TIME));
        if !t.is_finite() {
            return self.fail(F, format!("time {t} is not finite"));
        }
        if t < self.run.earliest_time {
            let e = self.run.earliest_time;
            return self.fail(
                F,
                format!("time {t} is before the last completed integrator step or event at {e}"),
            );
        }
        self.run.time = t;
        self.model.set_time(t);
        Status::Ok
    }

    /// [`guard_me`](Self::guard_me), then a state vector's length `nx`
    /// checked against the model's number of states.
    fn guard_me_states(&mut self, func: &str, allowed: Allowed, nx: usize) -> Result<(), Status> {
        self.guard_me(func, allowed)?;
        self.check_nx(func, nx)
    }

    fn check_nx(&mut self, func: &str, nx: usize) -> Result<(), Status> {
        let n = self.model.n_states();
        if nx == n {
            Ok(())
        } else {
            Err(self.fail(
                func,
                format!("nx = {nx}, the model has {n} continuous states"),
            ))
        }
    }

    pub fn set_continuous_states(&mut self, x: &[f64]) -> Status {
        const F: &str = "fmi2SetContinuousStates";
        try_status!(self.guard_me_states(F, Allowed::SET_CONTINUOUS_STATES, x.len()));
        if let Some(i) = x.iter().position(|v| !v.is_finite()) {
            return self.fail(F, format!("state {} = {} is not finite", i + 1, x[i]));
        }
        self.model.set_states(x);
        Status::Ok
    }

    pub fn get_continuous_states(&mut self, x: &mut [f64]) -> Status {
        const F: &str = "fmi2GetContinuousStates";
        try_status!(self.guard_me_states(F, Allowed::GET_ME_VALUES, x.len()));
        self.model.get_states(x);
        Status::Ok
    }

    pub fn get_derivatives(&mut self, dx: &mut [f64]) -> Status {
        const F: &str = "fmi2GetDerivatives";
        try_status!(self.guard_me_states(F, Allowed::GET_ME_VALUES, dx.len()));
        match self.model.get_derivatives(dx) {
            Ok(()) => Status::Ok,
            Err(e) => self.fail(F, e),
        }
    }

    pub fn get_nominals(&mut self, x: &mut [f64]) -> Status {
        const F: &str = "fmi2GetNominalsOfContinuousStates";
        try_status!(self.guard_me_states(F, Allowed::GET_NOMINALS, x.len()));
        x.fill(1.0);
        Status::Ok
    }

    pub fn get_event_indicators(&mut self, n: usize) -> Status {
        const F: &str = "fmi2GetEventIndicators";
        try_status!(self.guard_me(F, Allowed::GET_ME_VALUES));
        if n != 0 {
            return self.fail(F, format!("ni = {n}, the model has no event indicators"));
        }
        Status::Ok
    }

    // ---- Co-Simulation ------------------------------------------------------

    pub fn do_step(&mut self, t: f64, h: f64) -> Status {
        const F: &str = "fmi2DoStep";
        try_status!(self.guard_cs(F, Allowed::DO_STEP));
        if !(h.is_finite() && h > 0.0) {
            return self.fail(
                F,
                format!("communicationStepSize {h} must be positive and finite"),
            );
        }
        if !t.is_finite() {
            return self.fail(F, format!("currentCommunicationPoint {t} is not finite"));
        }
        let tol = 1e-9 * (1.0 + self.run.time.abs()) + 1e-3 * h;
        if (t - self.run.time).abs() > tol {
            let now = self.run.time;
            return self.fail(
                F,
                format!("currentCommunicationPoint {t} does not match the FMU's time {now}"),
            );
        }
        if let Err(e) = self.check_stop_time(t + h, 1e-3 * h) {
            return self.fail(
                F,
                format!("the step [{t}, {}] ends past stopTime: {e}", t + h),
            );
        }
        match self.model.do_step(t, h) {
            StepOutcome::Ok => {
                self.run.time = t + h;
                Status::Ok
            }
            StepOutcome::Event(msg) => {
                self.run.time = t + h;
                self.event(&format!("{F}: step from t = {t}: {msg}"));
                Status::Ok
            }
            StepOutcome::Warning(msg) => {
                self.run.time = t + h;
                self.log.log(
                    Status::Warning,
                    Category::Warning,
                    &format!("{F}: step from t = {t}: {msg}"),
                );
                Status::Warning
            }
            StepOutcome::Discard(msg) => {
                self.log.log(
                    Status::Discard,
                    Category::Discard,
                    &format!("{F}: step from t = {t} discarded: {msg}"),
                );
                self.run.state = State::StepFailed;
                Status::Discard
            }
            StepOutcome::Error(msg) => self.fail(F, msg),
        }
    }

    /// The interface check (if `interface` is given), then the state check.
    #[doc(hidden)]
    pub fn guard_for(
        &mut self,
        func: &str,
        interface: Option<FmuType>,
        allowed: Allowed,
    ) -> Result<(), Status> {
        if let Some(t) = interface {
            self.require(func, t)?;
        }
        self.guard(func, allowed)
    }

    /// [`guard`](Self::guard) for a Model Exchange function: refused on a
    /// Co-Simulation instance.
    pub fn guard_me(&mut self, func: &str, allowed: Allowed) -> Result<(), Status> {
        self.require(func, FmuType::ModelExchange)?;
        self.guard(func, allowed)
    }

    /// [`guard`](Self::guard) for a Co-Simulation function: refused on a
    /// Model Exchange instance.
    pub fn guard_cs(&mut self, func: &str, allowed: Allowed) -> Result<(), Status> {
        self.require(func, FmuType::CoSimulation)?;
        self.guard(func, allowed)
    }

    /// A function of a capability the FMUs do not have: fmi2Error with `why`
    /// where the standard allows the call, the usual interface and state
    /// errors elsewhere.
    pub fn unsupported(
        &mut self,
        func: &str,
        interface: Option<FmuType>,
        allowed: Allowed,
        why: &str,
    ) -> Status {
        try_status!(self.guard_for(func, interface, allowed));
        self.fail(func, why)
    }

    /// The checks of the fmi2Get*Status functions: Co-Simulation, a state
    /// with a status, a value pointer; then fmi2OK when the kind asked is
    /// the one this type reports (`known_kind`; the caller writes the
    /// value), fmi2Discard for the others (no asynchronous step, so no
    /// pending status, and no Integer or String status at all).
    pub fn status_query(&mut self, func: &str, value_is_null: bool, known_kind: bool) -> Status {
        try_status!(self.guard_cs(func, Allowed::GET_STATUS));
        if value_is_null {
            return self.fail(func, "value is NULL");
        }
        if known_kind {
            Status::Ok
        } else {
            Status::Discard
        }
    }

    /// fmi2GetRealStatus(fmi2LastSuccessfulTime).
    pub fn last_successful_time(&self) -> f64 {
        self.run.time
    }

    /// fmi2GetBooleanStatus(fmi2Terminated): a discarded step cannot be
    /// retried from the same point with the same inputs.
    pub fn terminated_status(&self) -> bool {
        self.run.state == State::StepFailed
    }

    pub fn last_step_status(&self) -> Status {
        if self.run.state == State::StepFailed {
            Status::Discard
        } else {
            Status::Ok
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use model_description::VarType;

    fn var(
        causality: Causality,
        variability: Variability,
        initial: Option<Initial>,
        kind: VarType,
    ) -> ScalarVariable {
        ScalarVariable {
            name: "v".into(),
            value_reference: 0,
            description: String::new(),
            causality,
            variability,
            initial,
            kind,
        }
    }

    /// The word computed at instantiation answers every question exactly as
    /// the rule on the `ScalarVariable` does, for every combination the
    /// description can hold.
    #[test]
    fn access_word_agrees_with_the_variable() {
        use Causality::*;
        use Variability::*;
        let kinds = [
            VarType::real(None, Some(0.0)),
            VarType::Integer {
                start: Some(0),
                min: None,
                max: None,
            },
            VarType::Boolean { start: Some(false) },
        ];
        let types = [
            BaseType::Real,
            BaseType::Integer,
            BaseType::Boolean,
            BaseType::String,
        ];
        let mut cases = 0;
        for c in Causality::ALL {
            for va in [Constant, Fixed, Tunable, Discrete, Continuous] {
                for init in [
                    None,
                    Some(Initial::Exact),
                    Some(Initial::Approx),
                    Some(Initial::Calculated),
                ] {
                    for kind in &kinds {
                        let v = var(c, va, init, kind.clone());
                        let a = Access::of(&v);
                        for t in types {
                            assert_eq!(a.is(t), t == v.kind.base_type(), "{v:?} {t:?}");
                        }
                        for s in State::ALL {
                            assert_eq!(a.settable_in(s), settable_in(&v, s), "{v:?} in {s}");
                        }
                        assert_eq!(a.admits(f64::INFINITY), c == Parameter);
                        assert_eq!(a.admits(f64::NEG_INFINITY), c == Parameter);
                        assert!(!a.admits(f64::NAN) && a.admits(-1.5) && a.admits(0.0));
                        cases += 1;
                    }
                }
            }
        }
        assert_eq!(cases, 6 * 5 * 4 * 3);
    }

    /// A few rows of the standard's fmi2SetXXX table (FMI 2.0, 2.2.7 and
    /// 3.2.3), written out by hand.
    #[test]
    fn access_word_follows_the_standard_table() {
        use State::*;
        let set_in = |v: &ScalarVariable| -> Vec<State> {
            State::ALL
                .into_iter()
                .filter(|&s| Access::of(v).settable_in(s))
                .collect()
        };
        let r = || VarType::real(None, Some(0.0));
        // A continuous input: everywhere values may be set at all.
        let u = var(Causality::Input, Variability::Continuous, None, r());
        assert_eq!(
            set_in(&u),
            [
                Instantiated,
                InitializationMode,
                EventMode,
                ContinuousTimeMode,
                StepComplete
            ]
        );
        // A fixed parameter: before initialization ends only.
        let p = var(
            Causality::Parameter,
            Variability::Fixed,
            Some(Initial::Exact),
            r(),
        );
        assert_eq!(set_in(&p), [Instantiated, InitializationMode]);
        // A tunable parameter: also between steps and in event mode.
        let t = var(
            Causality::Parameter,
            Variability::Tunable,
            Some(Initial::Exact),
            r(),
        );
        assert_eq!(
            set_in(&t),
            [Instantiated, InitializationMode, EventMode, StepComplete]
        );
        // An output (initial calculated) and a constant: never.
        assert!(set_in(&var(Causality::Output, Variability::Continuous, None, r())).is_empty());
        assert!(set_in(&var(
            Causality::Parameter,
            Variability::Constant,
            Some(Initial::Exact),
            r()
        ))
        .is_empty());
        // A state with initial = exact (e.g. q[1]): its start value only.
        let x = var(
            Causality::Local,
            Variability::Continuous,
            Some(Initial::Exact),
            r(),
        );
        assert_eq!(set_in(&x), [Instantiated, InitializationMode]);
    }
}
