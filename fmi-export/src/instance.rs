//! One FMU instance: the model, its variable table, the state machine and
//! the logger. Every fmi2 function's logic is a method here, on safe Rust
//! slices; `abi` only turns C pointers into those slices.

use crate::fsm::{Allowed, State};
use crate::logging::{Category, Log};
use crate::state_io::{StateReader, StateWriter};
use crate::types::{EventInfo, FmuType, Status, FMI2_FALSE};
use crate::{Model, StepOutcome, Table};
use model_description::{BaseType, Causality, Initial, ScalarVariable, Variability};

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

/// Serialized state header and format version.
const SERIAL_MAGIC: &[u8; 4] = b"FJFS";
/// 2: start and stop time of the experiment added.
const SERIAL_VERSION: u32 = 2;

/// An FMU state taken by fmi2GetFMUstate or made by
/// fmi2DeSerializeFMUstate. It is owned by the instance that made it (see
/// `Instance::states`); the master holds only its address.
pub struct Snapshot<M> {
    /// The interface the state was taken from: a Model Exchange state
    /// cannot be continued by a Co-Simulation instance or vice versa.
    fmu_type: FmuType,
    model: M,
    state: State,
    start_time: f64,
    stop_time: Option<f64>,
    time: f64,
    earliest_time: f64,
}

/// One instance created by fmi2Instantiate.
#[repr(C)]
pub struct Instance<M: Model> {
    pub(crate) magic: u64,
    pub(crate) log: Log,
    pub(crate) fatal: bool,
    /// Test hook (`fmiexport_debug_inject_panic`): the next call of this
    /// function panics inside the layer's panic containment.
    pub(crate) inject_panic: Option<String>,
    /// The FMU states this instance handed out, not yet freed. A state
    /// pointer from the master is looked up here, never dereferenced
    /// blindly; fmi2FreeInstance frees what the master did not (FMI 2.0,
    /// 2.1.5: it "frees all the allocated memory").
    states: Vec<Box<Snapshot<M>>>,
    fmu_type: FmuType,
    state: State,
    model: M,
    /// The model as loaded, for fmi2Reset.
    initial: M,
    table: Table<M::Tag>,
    /// One [`Access`] per value reference, from `table`.
    access: Vec<Access>,
    guid: String,
    start_time: f64,
    /// fmi2SetupExperiment's stopTime, if defined: computing past it is an
    /// error (FMI 2.0, 2.1.6).
    stop_time: Option<f64>,
    time: f64,
    /// fmi2SetTime may not go before this (last completed integrator step,
    /// or the last event).
    earliest_time: f64,
}

/// The message for an FMU state pointer that is not one of this instance's.
pub(crate) fn not_a_state(p: *const std::ffi::c_void) -> String {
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
/// value may be infinite (parameters, e.g. an unlimited bound).
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
struct Access(u16);

impl Access {
    const TYPE_SHIFT: u16 = 8;
    const MAY_BE_INFINITE: u16 = 1 << 10;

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

    fn is(self, t: BaseType) -> bool {
        (self.0 >> Self::TYPE_SHIFT) & 3 == Self::type_code(t)
    }

    fn settable_in(self, state: State) -> bool {
        self.0 & state.bit() != 0
    }

    /// NaN never; infinity only where the variable allows it.
    fn admits(self, x: f64) -> bool {
        !x.is_nan() && (x.is_finite() || self.0 & Self::MAY_BE_INFINITE != 0)
    }
}

impl<M: Model> Instance<M> {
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
            state: State::Instantiated,
            initial: model.clone(),
            model,
            access: table.description.variables.iter().map(Access::of).collect(),
            table,
            guid,
            start_time: 0.0,
            stop_time: None,
            time: 0.0,
            earliest_time: 0.0,
        }
    }

    pub fn state(&self) -> State {
        self.state
    }

    pub fn model(&self) -> &M {
        &self.model
    }

    pub fn time(&self) -> f64 {
        self.time
    }

    /// Logs an error for `func`, enters the Error state, returns fmi2Error.
    pub(crate) fn fail(&mut self, func: &str, msg: impl AsRef<str>) -> Status {
        self.log.log(
            Status::Error,
            Category::Error,
            &format!("{func}: {}", msg.as_ref()),
        );
        self.state = State::Error;
        Status::Error
    }

    pub(crate) fn event(&self, msg: &str) {
        self.log.log(Status::Ok, Category::Events, msg);
    }

    /// Checks that `func` may be called now.
    pub(crate) fn guard(&mut self, func: &str, allowed: Allowed) -> Result<(), Status> {
        if allowed.contains(self.state) {
            Ok(())
        } else {
            let state = self.state;
            Err(self.fail(func, format!("not allowed in state {state}")))
        }
    }

    fn require(&mut self, func: &str, fmu_type: FmuType) -> Result<(), Status> {
        if self.fmu_type == fmu_type {
            Ok(())
        } else {
            let (t, state) = (self.fmu_type, self.state);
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
        if self.access[vr as usize].settable_in(self.state) {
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
            v.name, v.causality, v.variability, self.state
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
        if let Err(s) = self.guard(F, Allowed::SET_DEBUG_LOGGING) {
            return s;
        }
        match self.log.set(on, categories) {
            Ok(()) => Status::Ok,
            Err(e) => self.fail(F, e),
        }
    }

    pub fn setup_experiment(&mut self, start_time: f64, stop_time: Option<f64>) -> Status {
        const F: &str = "fmi2SetupExperiment";
        if let Err(s) = self.guard(F, Allowed::SETUP_EXPERIMENT) {
            return s;
        }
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
        self.start_time = start_time;
        self.stop_time = stop_time;
        self.time = start_time;
        self.earliest_time = start_time;
        Status::Ok
    }

    /// `Err(message)` when `t` is past the defined stopTime (with a
    /// tolerance for the rounding of accumulated communication points).
    fn check_stop_time(&self, t: f64, slack: f64) -> Result<(), String> {
        match self.stop_time {
            Some(stop) if t > stop + 1e-9 * (1.0 + stop.abs()) + slack => Err(format!(
                "t = {t} is past the stopTime {stop} given to fmi2SetupExperiment"
            )),
            _ => Ok(()),
        }
    }

    pub fn enter_initialization_mode(&mut self) -> Status {
        const F: &str = "fmi2EnterInitializationMode";
        if let Err(s) = self.guard(F, Allowed::ENTER_INITIALIZATION_MODE) {
            return s;
        }
        self.time = self.start_time;
        self.model.set_time(self.time);
        self.state = State::InitializationMode;
        Status::Ok
    }

    pub fn exit_initialization_mode(&mut self) -> Status {
        const F: &str = "fmi2ExitInitializationMode";
        if let Err(s) = self.guard(F, Allowed::EXIT_INITIALIZATION_MODE) {
            return s;
        }
        if let Err(e) = self.model.exit_initialization(self.start_time) {
            return self.fail(F, e);
        }
        self.state = match self.fmu_type {
            FmuType::ModelExchange => State::EventMode,
            FmuType::CoSimulation => State::StepComplete,
        };
        self.event("initialization done");
        Status::Ok
    }

    pub fn terminate(&mut self) -> Status {
        const F: &str = "fmi2Terminate";
        if let Err(s) = self.guard(F, Allowed::TERMINATE) {
            return s;
        }
        self.state = State::Terminated;
        Status::Ok
    }

    pub fn reset(&mut self) -> Status {
        const F: &str = "fmi2Reset";
        if let Err(s) = self.guard(F, Allowed::RESET) {
            return s;
        }
        self.model = self.initial.clone();
        self.state = State::Instantiated;
        self.start_time = 0.0;
        self.stop_time = None;
        self.time = 0.0;
        self.earliest_time = 0.0;
        self.event("reset to the instantiated state");
        Status::Ok
    }

    pub fn get_real(&mut self, vr: &[u32], out: &mut [f64]) -> Status {
        const F: &str = "fmi2GetReal";
        if let Err(s) = self.guard(F, Allowed::GET_VALUES) {
            return s;
        }
        for (r, o) in vr.iter().zip(out.iter_mut()) {
            let tag = match self.variable(F, *r, BaseType::Real) {
                Ok(tag) => tag,
                Err(s) => return s,
            };
            let x = self.model.get_real(tag);
            // Never a silently wrong number: a value the model could not
            // compute (only parameters may be infinite) is an error.
            if !self.admits(*r, x) {
                let v = &self.table.description.variables[*r as usize];
                let msg = format!(
                    "{} = {x} is non-finite: the model cannot compute it for the current \
                     inputs and state (t = {})",
                    v.name, self.time
                );
                return self.fail(F, msg);
            }
            *o = x;
        }
        Status::Ok
    }

    pub fn get_integer(&mut self, vr: &[u32], out: &mut [i32]) -> Status {
        const F: &str = "fmi2GetInteger";
        if let Err(s) = self.guard(F, Allowed::GET_VALUES) {
            return s;
        }
        for (r, o) in vr.iter().zip(out.iter_mut()) {
            match self.variable(F, *r, BaseType::Integer) {
                Ok(tag) => *o = self.model.get_integer(tag),
                Err(s) => return s,
            }
        }
        Status::Ok
    }

    /// Values as `fmi2Boolean` (no copy through a temporary, whatever nvr
    /// the master passes).
    pub fn get_boolean(&mut self, vr: &[u32], out: &mut [i32]) -> Status {
        const F: &str = "fmi2GetBoolean";
        if let Err(s) = self.guard(F, Allowed::GET_VALUES) {
            return s;
        }
        for (r, o) in vr.iter().zip(out.iter_mut()) {
            match self.variable(F, *r, BaseType::Boolean) {
                Ok(tag) => *o = self.model.get_boolean(tag) as i32,
                Err(s) => return s,
            }
        }
        Status::Ok
    }

    /// The project's FMUs have no String variables: any value reference is
    /// an error (unknown, or of another type).
    pub fn get_or_set_string(&mut self, func: &str, vr: &[u32], allowed: Allowed) -> Status {
        if let Err(s) = self.guard(func, allowed) {
            return s;
        }
        if let Some(&r) = vr.first() {
            return match self.variable(func, r, BaseType::String) {
                Ok(_) => unreachable!("no String variables"),
                Err(s) => s,
            };
        }
        Status::Ok
    }

    pub fn set_real(&mut self, vr: &[u32], values: &[f64]) -> Status {
        const F: &str = "fmi2SetReal";
        if let Err(s) = self.guard(F, Allowed::SET_VALUES) {
            return s;
        }
        for (r, &x) in vr.iter().zip(values) {
            let tag = match self.variable(F, *r, BaseType::Real) {
                Ok(t) => t,
                Err(s) => return s,
            };
            if let Err(s) = self.check_settable(F, *r) {
                return s;
            }
            // NaN is never a value; an infinite value only for parameters,
            // whose range the model checks (e.g. an unlimited torque bound).
            if !self.admits(*r, x) {
                let name = self.table.description.variables[*r as usize].name.clone();
                return self.fail(F, format!("{name} = {x} is not finite"));
            }
            self.model.set_real(tag, x);
        }
        Status::Ok
    }

    pub fn set_integer(&mut self, vr: &[u32], values: &[i32]) -> Status {
        const F: &str = "fmi2SetInteger";
        if let Err(s) = self.guard(F, Allowed::SET_DISCRETE_VALUES) {
            return s;
        }
        for (r, &x) in vr.iter().zip(values) {
            let tag = match self.variable(F, *r, BaseType::Integer) {
                Ok(t) => t,
                Err(s) => return s,
            };
            if let Err(s) = self.check_settable(F, *r) {
                return s;
            }
            self.model.set_integer(tag, x);
        }
        Status::Ok
    }

    /// Values as `fmi2Boolean`: any non-zero value is true.
    pub fn set_boolean(&mut self, vr: &[u32], values: &[i32]) -> Status {
        const F: &str = "fmi2SetBoolean";
        if let Err(s) = self.guard(F, Allowed::SET_DISCRETE_VALUES) {
            return s;
        }
        for (r, &x) in vr.iter().zip(values) {
            let tag = match self.variable(F, *r, BaseType::Boolean) {
                Ok(t) => t,
                Err(s) => return s,
            };
            if let Err(s) = self.check_settable(F, *r) {
                return s;
            }
            self.model.set_boolean(tag, x != 0);
        }
        Status::Ok
    }

    // ---- FMU state ----------------------------------------------------------

    fn snapshot(&self) -> Snapshot<M> {
        Snapshot {
            fmu_type: self.fmu_type,
            model: self.model.clone(),
            state: self.state,
            start_time: self.start_time,
            stop_time: self.stop_time,
            time: self.time,
            earliest_time: self.earliest_time,
        }
    }

    /// Takes ownership of a state and returns the address handed to the
    /// master.
    pub(crate) fn adopt_state(&mut self, s: Snapshot<M>) -> *mut Snapshot<M> {
        let mut b = Box::new(s);
        let p: *mut Snapshot<M> = &mut *b;
        self.states.push(b);
        p
    }

    /// fmi2GetFMUstate with *FMUstate = NULL: a new state.
    pub(crate) fn new_state(&mut self) -> *mut Snapshot<M> {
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
    pub(crate) fn serialize_at(&self, p: *const std::ffi::c_void) -> Result<Vec<u8>, String> {
        let i = self.find_state(p).ok_or_else(|| not_a_state(p))?;
        Ok(self.serialize(&self.states[i]))
    }

    /// fmi2DeSerializeFMUstate into an existing state of this instance;
    /// false if `p` is not one (the caller then adopts a new one).
    pub(crate) fn replace_state(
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
    pub(crate) fn free_state(&mut self, p: *const std::ffi::c_void) -> bool {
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
    pub(crate) fn snapshot_into(&mut self, p: *const std::ffi::c_void) -> bool {
        let Some(i) = self.find_state(p) else {
            return false;
        };
        let s = &mut self.states[i];
        s.fmu_type = self.fmu_type;
        s.model.clone_from(&self.model);
        s.state = self.state;
        s.start_time = self.start_time;
        s.stop_time = self.stop_time;
        s.time = self.time;
        s.earliest_time = self.earliest_time;
        true
    }

    /// fmi2SetFMUstate with the state at `p`; refuses a pointer that is not
    /// a live state of this instance and a state of the other interface.
    pub(crate) fn restore_from(&mut self, p: *const std::ffi::c_void) -> Result<(), String> {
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
        self.state = s.state;
        self.start_time = s.start_time;
        self.stop_time = s.stop_time;
        self.time = s.time;
        self.earliest_time = s.earliest_time;
        Ok(())
    }

    fn serialize(&self, s: &Snapshot<M>) -> Vec<u8> {
        let mut w = StateWriter::default();
        w.bytes.extend_from_slice(SERIAL_MAGIC);
        w.u32(SERIAL_VERSION);
        w.bytes(self.guid.as_bytes());
        w.u8(s.fmu_type as u8);
        w.u8(s.state as u8);
        w.f64(s.start_time);
        w.bool(s.stop_time.is_some());
        w.f64(s.stop_time.unwrap_or(0.0));
        w.f64(s.time);
        w.f64(s.earliest_time);
        let mut body = StateWriter::default();
        s.model.save(&mut body);
        w.bytes(&body.bytes);
        w.bytes
    }

    pub(crate) fn deserialize(&self, data: &[u8]) -> Result<Snapshot<M>, String> {
        let mut r = StateReader::new(data);
        let mut magic = [0u8; 4];
        for b in magic.iter_mut() {
            *b = r.u8()?;
        }
        if &magic != SERIAL_MAGIC {
            return Err("not a serialized FMU state of this project (bad magic)".into());
        }
        let version = r.u32()?;
        if version != SERIAL_VERSION {
            return Err(format!(
                "serialized state format version {version}, this binary reads {SERIAL_VERSION}"
            ));
        }
        let guid = r.bytes()?;
        if guid != self.guid.as_bytes() {
            return Err(format!(
                "serialized state belongs to FMU {}, not {}",
                String::from_utf8_lossy(guid),
                self.guid
            ));
        }
        let fmu_type = match r.u8()? {
            0 => FmuType::ModelExchange,
            1 => FmuType::CoSimulation,
            b => return Err(format!("serialized state: invalid interface byte {b}")),
        };
        if fmu_type != self.fmu_type {
            return Err(format!(
                "the serialized state was taken from a {fmu_type:?} instance, this one is {:?}",
                self.fmu_type
            ));
        }
        let state = State::from_u8(r.u8()?).ok_or("serialized state: invalid machine state")?;
        let start_time = r.f64()?;
        let stop_defined = r.bool()?;
        let stop = r.f64()?;
        let stop_time = stop_defined.then_some(stop);
        let time = r.f64()?;
        let earliest_time = r.f64()?;
        let body = r.bytes()?;
        if !r.is_empty() {
            return Err("serialized state has trailing bytes".into());
        }
        let mut model = self.initial.clone();
        let mut br = StateReader::new(body);
        model.restore(&mut br)?;
        if !br.is_empty() {
            return Err("serialized model state has trailing bytes".into());
        }
        Ok(Snapshot {
            fmu_type,
            model,
            state,
            start_time,
            stop_time,
            time,
            earliest_time,
        })
    }

    // ---- Model Exchange -----------------------------------------------------

    pub fn enter_event_mode(&mut self) -> Status {
        const F: &str = "fmi2EnterEventMode";
        if let Err(s) = self
            .require(F, FmuType::ModelExchange)
            .and_then(|_| self.guard(F, Allowed::ENTER_EVENT_MODE))
        {
            return s;
        }
        if let Err(e) = self.check_stop_time(self.time, 0.0) {
            return self.fail(F, e);
        }
        self.state = State::EventMode;
        self.earliest_time = self.time;
        Status::Ok
    }

    pub fn new_discrete_states(&mut self, info: &mut EventInfo) -> Status {
        const F: &str = "fmi2NewDiscreteStates";
        if let Err(s) = self
            .require(F, FmuType::ModelExchange)
            .and_then(|_| self.guard(F, Allowed::NEW_DISCRETE_STATES))
        {
            return s;
        }
        info.new_discrete_states_needed = FMI2_FALSE;
        info.terminate_simulation = FMI2_FALSE;
        info.nominals_of_continuous_states_changed = FMI2_FALSE;
        info.values_of_continuous_states_changed = FMI2_FALSE;
        info.next_event_time_defined = FMI2_FALSE;
        info.next_event_time = 0.0;
        Status::Ok
    }

    pub fn enter_continuous_time_mode(&mut self) -> Status {
        const F: &str = "fmi2EnterContinuousTimeMode";
        if let Err(s) = self
            .require(F, FmuType::ModelExchange)
            .and_then(|_| self.guard(F, Allowed::ENTER_CONTINUOUS_TIME_MODE))
        {
            return s;
        }
        self.state = State::ContinuousTimeMode;
        Status::Ok
    }

    pub fn completed_integrator_step(&mut self) -> Status {
        const F: &str = "fmi2CompletedIntegratorStep";
        if let Err(s) = self
            .require(F, FmuType::ModelExchange)
            .and_then(|_| self.guard(F, Allowed::COMPLETED_INTEGRATOR_STEP))
        {
            return s;
        }
        // An integrator may evaluate the derivatives past stopTime (CVODE
        // does); completing a step there is computing past it.
        if let Err(e) = self.check_stop_time(self.time, 0.0) {
            return self.fail(F, e);
        }
        self.earliest_time = self.time;
        Status::Ok
    }

    pub fn set_time(&mut self, t: f64) -> Status {
        const F: &str = "fmi2SetTime";
        if let Err(s) = self
            .require(F, FmuType::ModelExchange)
            .and_then(|_| self.guard(F, Allowed::SET_TIME))
        {
            return s;
        }
        if !t.is_finite() {
            return self.fail(F, format!("time {t} is not finite"));
        }
        if t < self.earliest_time {
            let e = self.earliest_time;
            return self.fail(
                F,
                format!("time {t} is before the last completed integrator step or event at {e}"),
            );
        }
        self.time = t;
        self.model.set_time(t);
        Status::Ok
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
        if let Err(s) = self
            .require(F, FmuType::ModelExchange)
            .and_then(|_| self.guard(F, Allowed::SET_CONTINUOUS_STATES))
            .and_then(|_| self.check_nx(F, x.len()))
        {
            return s;
        }
        if let Some(i) = x.iter().position(|v| !v.is_finite()) {
            return self.fail(F, format!("state {} = {} is not finite", i + 1, x[i]));
        }
        self.model.set_states(x);
        Status::Ok
    }

    pub fn get_continuous_states(&mut self, x: &mut [f64]) -> Status {
        const F: &str = "fmi2GetContinuousStates";
        if let Err(s) = self
            .require(F, FmuType::ModelExchange)
            .and_then(|_| self.guard(F, Allowed::GET_ME_VALUES))
            .and_then(|_| self.check_nx(F, x.len()))
        {
            return s;
        }
        self.model.get_states(x);
        Status::Ok
    }

    pub fn get_derivatives(&mut self, dx: &mut [f64]) -> Status {
        const F: &str = "fmi2GetDerivatives";
        if let Err(s) = self
            .require(F, FmuType::ModelExchange)
            .and_then(|_| self.guard(F, Allowed::GET_ME_VALUES))
            .and_then(|_| self.check_nx(F, dx.len()))
        {
            return s;
        }
        match self.model.get_derivatives(dx) {
            Ok(()) => Status::Ok,
            Err(e) => self.fail(F, e),
        }
    }

    pub fn get_nominals(&mut self, x: &mut [f64]) -> Status {
        const F: &str = "fmi2GetNominalsOfContinuousStates";
        if let Err(s) = self
            .require(F, FmuType::ModelExchange)
            .and_then(|_| self.guard(F, Allowed::GET_NOMINALS))
            .and_then(|_| self.check_nx(F, x.len()))
        {
            return s;
        }
        x.fill(1.0);
        Status::Ok
    }

    pub fn get_event_indicators(&mut self, n: usize) -> Status {
        const F: &str = "fmi2GetEventIndicators";
        if let Err(s) = self
            .require(F, FmuType::ModelExchange)
            .and_then(|_| self.guard(F, Allowed::GET_ME_VALUES))
        {
            return s;
        }
        if n != 0 {
            return self.fail(F, format!("ni = {n}, the model has no event indicators"));
        }
        Status::Ok
    }

    // ---- Co-Simulation ------------------------------------------------------

    pub fn do_step(&mut self, t: f64, h: f64) -> Status {
        const F: &str = "fmi2DoStep";
        if let Err(s) = self
            .require(F, FmuType::CoSimulation)
            .and_then(|_| self.guard(F, Allowed::DO_STEP))
        {
            return s;
        }
        if !(h.is_finite() && h > 0.0) {
            return self.fail(
                F,
                format!("communicationStepSize {h} must be positive and finite"),
            );
        }
        if !t.is_finite() {
            return self.fail(F, format!("currentCommunicationPoint {t} is not finite"));
        }
        let tol = 1e-9 * (1.0 + self.time.abs()) + 1e-3 * h;
        if (t - self.time).abs() > tol {
            let now = self.time;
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
                self.time = t + h;
                Status::Ok
            }
            StepOutcome::Discard(msg) => {
                self.log.log(
                    Status::Discard,
                    Category::Discard,
                    &format!("{F}: step from t = {t} discarded: {msg}"),
                );
                self.state = State::StepFailed;
                Status::Discard
            }
            StepOutcome::Error(msg) => self.fail(F, msg),
        }
    }

    /// The interface check (if `interface` is given), then the state check.
    pub(crate) fn guard_for(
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

    pub fn guard_cs(&mut self, func: &str, allowed: Allowed) -> Result<(), Status> {
        self.require(func, FmuType::CoSimulation)?;
        self.guard(func, allowed)
    }

    /// fmi2GetRealStatus(fmi2LastSuccessfulTime).
    pub fn last_successful_time(&self) -> f64 {
        self.time
    }

    /// fmi2GetBooleanStatus(fmi2Terminated): a discarded step cannot be
    /// retried from the same point with the same inputs.
    pub fn terminated_status(&self) -> bool {
        self.state == State::StepFailed
    }

    pub fn last_step_status(&self) -> Status {
        if self.state == State::StepFailed {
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
        for c in [
            Parameter,
            CalculatedParameter,
            Input,
            Output,
            Local,
            Independent,
        ] {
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
