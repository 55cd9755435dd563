//! The fmi2 C functions, generic over the [`Model`]. Each checks its
//! pointers, runs the instance method inside `catch_unwind` (a panic
//! becomes fmi2Fatal with a message; it never unwinds into the master)
//! and returns the status. [`export_fmu_functions!`] gives them their
//! C names.

use crate::fsm::Allowed;
use crate::instance::{not_a_state, owner_tag, Instance};
use crate::logging::{Category, Log};
use crate::types::*;
use crate::{resource_path, Model};
use std::any::Any;
use std::ffi::{c_char, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};

fn panic_text(p: &(dyn Any + Send)) -> String {
    if let Some(s) = p.downcast_ref::<&str>() {
        s.to_string()
    } else if let Some(s) = p.downcast_ref::<String>() {
        s.clone()
    } else {
        "unknown panic".to_string()
    }
}

/// Runs `f` on the instance behind `c`, containing panics.
///
/// # Safety
/// `c` must be NULL or a pointer returned by `instantiate::<M>`.
unsafe fn with<M: Model>(
    c: fmi2Component,
    func: &str,
    f: impl FnOnce(&mut Instance<M>) -> Status,
) -> Status {
    if c.is_null() {
        return Status::Error;
    }
    let inst = &mut *(c as *mut Instance<M>);
    if inst.magic != owner_tag::<M>() {
        // Freed, or an instance of another FMU: nothing to log through.
        return Status::Error;
    }
    if inst.fatal {
        inst.log.log(
            Status::Fatal,
            Category::Fatal,
            &format!("{func}: the instance had a fatal error; only fmi2FreeInstance is possible"),
        );
        return Status::Fatal;
    }
    match catch_unwind(AssertUnwindSafe(|| {
        if inst.inject_panic.as_deref() == Some(func) {
            inst.inject_panic = None;
            // Unwinds exactly like a panic, without the panic hook's report
            // on stderr (tests inject thousands).
            std::panic::resume_unwind(Box::new(format!(
                "{func}: panic injected by fmiexport_debug_inject_panic (test hook)"
            )));
        }
        f(&mut *inst)
    })) {
        Ok(s) => s,
        Err(p) => {
            inst.fatal = true;
            inst.log.log(
                Status::Fatal,
                Category::Fatal,
                &format!("{func}: internal error (panic): {}", panic_text(&*p)),
            );
            Status::Fatal
        }
    }
}

/// Checks a C array's pointer and length: NULL with a non-zero length, or
/// a length no array can have (more than isize::MAX bytes), is an error
/// naming the argument.
fn check_array<T>(p: *const T, n: usize, what: &str) -> Result<(), String> {
    if n > 0 && p.is_null() {
        Err(format!("{what} is NULL but its length is {n}"))
    } else if n > isize::MAX as usize / std::mem::size_of::<T>().max(1) {
        Err(format!("{what} has an impossible length {n}"))
    } else {
        Ok(())
    }
}

/// A slice from a C array, or an error naming the bad argument.
unsafe fn slice<'a, T>(p: *const T, n: usize, what: &str) -> Result<&'a [T], String> {
    check_array(p, n, what)?;
    if n == 0 {
        Ok(&[])
    } else {
        Ok(std::slice::from_raw_parts(p, n))
    }
}

unsafe fn slice_mut<'a, T>(p: *mut T, n: usize, what: &str) -> Result<&'a mut [T], String> {
    check_array(p, n, what)?;
    if n == 0 {
        Ok(&mut [])
    } else {
        Ok(std::slice::from_raw_parts_mut(p, n))
    }
}

macro_rules! try_status {
    ($inst:expr, $func:expr, $e:expr) => {
        match $e {
            Ok(v) => v,
            Err(msg) => return $inst.fail($func, msg),
        }
    };
}

pub extern "C" fn get_types_platform() -> *const c_char {
    c"default".as_ptr()
}

pub extern "C" fn get_version() -> *const c_char {
    c"2.0".as_ptr()
}

/// # Safety
/// Arguments as fmi2Instantiate's.
pub unsafe fn instantiate<M: Model>(
    instance_name: fmi2String,
    fmu_type: i32,
    guid: fmi2String,
    resource_location: fmi2String,
    functions: *const CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    let (logger, env) = if functions.is_null() {
        (None, std::ptr::null_mut())
    } else {
        ((*functions).logger, (*functions).component_environment)
    };
    let result = catch_unwind(AssertUnwindSafe(|| {
        let name = if instance_name.is_null() {
            CString::new("?").unwrap()
        } else {
            CStr::from_ptr(instance_name).to_owned()
        };
        let log = Log::new(logger, env, name, logging_on != 0);
        let fail = |msg: String| {
            log.log(
                Status::Error,
                Category::Error,
                &format!("fmi2Instantiate: {msg}"),
            );
            std::ptr::null_mut()
        };
        if functions.is_null() {
            return std::ptr::null_mut();
        }
        if logger.is_none() {
            // Nothing can be reported without a logger; the standard
            // requires one.
            return std::ptr::null_mut();
        }
        if instance_name.is_null() || CStr::from_ptr(instance_name).to_bytes().is_empty() {
            return fail("instanceName is NULL or empty".into());
        }
        let fmu_type = match fmu_type {
            0 => FmuType::ModelExchange,
            1 => FmuType::CoSimulation,
            t => {
                return fail(format!(
                    "fmuType {t} is neither fmi2ModelExchange nor fmi2CoSimulation"
                ))
            }
        };
        if guid.is_null() {
            return fail("fmuGUID is NULL".into());
        }
        if resource_location.is_null() {
            return fail(
                "fmuResourceLocation is NULL; this FMU reads its configuration from resources/"
                    .into(),
            );
        }
        let location = CStr::from_ptr(resource_location)
            .to_string_lossy()
            .into_owned();
        let path = match resource_path(&location) {
            Ok(p) => p,
            Err(e) => return fail(e),
        };
        let (model, table) = match M::load(&path) {
            Ok(x) => x,
            Err(e) => {
                return fail(format!(
                    "cannot load the model from '{}': {e}",
                    path.display()
                ))
            }
        };
        let expected = table.description.guid();
        let given = CStr::from_ptr(guid).to_string_lossy();
        if given != expected {
            return fail(format!(
                "GUID mismatch: the master gave {given}, this FMU's interface is {expected} \
                 (modelDescription.xml and binary are from different builds?)"
            ));
        }
        let caps = &table.description.capabilities;
        let supported = match fmu_type {
            FmuType::ModelExchange => caps.model_exchange,
            FmuType::CoSimulation => caps.co_simulation,
        };
        if !supported {
            return fail(format!("this FMU does not implement {fmu_type:?}"));
        }
        let inst = Instance::new(log, fmu_type, model, table, expected);
        inst.event("instantiated");
        Box::into_raw(Box::new(inst)) as fmi2Component
    }));
    match result {
        Ok(c) => c,
        Err(p) => {
            if logger.is_some() && !instance_name.is_null() {
                let name =
                    catch_unwind(|| CStr::from_ptr(instance_name).to_owned()).unwrap_or_default();
                Log::new(logger, env, name, false).log(
                    Status::Fatal,
                    Category::Fatal,
                    &format!(
                        "fmi2Instantiate: internal error (panic): {}",
                        panic_text(&*p)
                    ),
                );
            }
            std::ptr::null_mut()
        }
    }
}

/// # Safety
/// `c` must be NULL or a live instance of `M`.
pub unsafe fn free_instance<M: Model>(c: fmi2Component) {
    if c.is_null() {
        return;
    }
    let inst = c as *mut Instance<M>;
    if (*inst).magic != owner_tag::<M>() {
        return;
    }
    (*inst).magic = 0;
    // Dropping the instance frees the FMU states the master did not free.
    let _ = catch_unwind(AssertUnwindSafe(|| drop(Box::from_raw(inst))));
}

/// # Safety
/// Arguments as fmi2SetDebugLogging's.
pub unsafe fn set_debug_logging<M: Model>(
    c: fmi2Component,
    on: fmi2Boolean,
    n: usize,
    categories: *const fmi2String,
) -> Status {
    const F: &str = "fmi2SetDebugLogging";
    with::<M>(c, F, |inst| {
        let cats = try_status!(inst, F, slice(categories, n, "categories"));
        let mut names = Vec::new();
        for &p in cats {
            if p.is_null() {
                return inst.fail(F, "a category name is NULL");
            }
            names.push(CStr::from_ptr(p).to_string_lossy().into_owned());
        }
        let refs: Vec<&str> = names.iter().map(String::as_str).collect();
        inst.set_debug_logging(on != 0, &refs)
    })
}

/// # Safety
/// Arguments as fmi2SetupExperiment's.
pub unsafe fn setup_experiment<M: Model>(
    c: fmi2Component,
    _tolerance_defined: fmi2Boolean,
    _tolerance: f64,
    start_time: f64,
    stop_time_defined: fmi2Boolean,
    stop_time: f64,
) -> Status {
    with::<M>(c, "fmi2SetupExperiment", |inst| {
        inst.setup_experiment(start_time, (stop_time_defined != 0).then_some(stop_time))
    })
}

/// # Safety
/// `c` must be NULL or a live instance of `M`.
pub unsafe fn enter_initialization_mode<M: Model>(c: fmi2Component) -> Status {
    with::<M>(c, "fmi2EnterInitializationMode", |i| {
        i.enter_initialization_mode()
    })
}

/// # Safety
/// `c` must be NULL or a live instance of `M`.
pub unsafe fn exit_initialization_mode<M: Model>(c: fmi2Component) -> Status {
    with::<M>(c, "fmi2ExitInitializationMode", |i| {
        i.exit_initialization_mode()
    })
}

/// # Safety
/// `c` must be NULL or a live instance of `M`.
pub unsafe fn terminate<M: Model>(c: fmi2Component) -> Status {
    with::<M>(c, "fmi2Terminate", |i| i.terminate())
}

/// # Safety
/// `c` must be NULL or a live instance of `M`.
pub unsafe fn reset<M: Model>(c: fmi2Component) -> Status {
    with::<M>(c, "fmi2Reset", |i| i.reset())
}

/// # Safety
/// Arguments as fmi2GetReal's.
pub unsafe fn get_real<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut f64,
) -> Status {
    const F: &str = "fmi2GetReal";
    with::<M>(c, F, |inst| {
        let vr = try_status!(inst, F, slice(vr, n, "vr"));
        let out = try_status!(inst, F, slice_mut(value, n, "value"));
        inst.get_real(vr, out)
    })
}

/// # Safety
/// Arguments as fmi2GetInteger's.
pub unsafe fn get_integer<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2Integer,
) -> Status {
    const F: &str = "fmi2GetInteger";
    with::<M>(c, F, |inst| {
        let vr = try_status!(inst, F, slice(vr, n, "vr"));
        let out = try_status!(inst, F, slice_mut(value, n, "value"));
        inst.get_integer(vr, out)
    })
}

/// # Safety
/// Arguments as fmi2GetBoolean's.
pub unsafe fn get_boolean<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2Boolean,
) -> Status {
    const F: &str = "fmi2GetBoolean";
    with::<M>(c, F, |inst| {
        let vr = try_status!(inst, F, slice(vr, n, "vr"));
        let out = try_status!(inst, F, slice_mut(value, n, "value"));
        inst.get_boolean(vr, out)
    })
}

/// # Safety
/// Arguments as fmi2GetString's.
pub unsafe fn get_string<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2String,
) -> Status {
    const F: &str = "fmi2GetString";
    with::<M>(c, F, |inst| {
        let vr = try_status!(inst, F, slice(vr, n, "vr"));
        let _ = try_status!(inst, F, slice_mut(value, n, "value"));
        inst.get_or_set_string(F, vr, Allowed::GET_VALUES)
    })
}

/// # Safety
/// Arguments as fmi2SetReal's.
pub unsafe fn set_real<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const f64,
) -> Status {
    const F: &str = "fmi2SetReal";
    with::<M>(c, F, |inst| {
        let vr = try_status!(inst, F, slice(vr, n, "vr"));
        let v = try_status!(inst, F, slice(value, n, "value"));
        inst.set_real(vr, v)
    })
}

/// # Safety
/// Arguments as fmi2SetInteger's.
pub unsafe fn set_integer<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2Integer,
) -> Status {
    const F: &str = "fmi2SetInteger";
    with::<M>(c, F, |inst| {
        let vr = try_status!(inst, F, slice(vr, n, "vr"));
        let v = try_status!(inst, F, slice(value, n, "value"));
        inst.set_integer(vr, v)
    })
}

/// # Safety
/// Arguments as fmi2SetBoolean's.
pub unsafe fn set_boolean<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2Boolean,
) -> Status {
    const F: &str = "fmi2SetBoolean";
    with::<M>(c, F, |inst| {
        let vr = try_status!(inst, F, slice(vr, n, "vr"));
        let v = try_status!(inst, F, slice(value, n, "value"));
        inst.set_boolean(vr, v)
    })
}

/// # Safety
/// Arguments as fmi2SetString's.
pub unsafe fn set_string<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2String,
) -> Status {
    const F: &str = "fmi2SetString";
    with::<M>(c, F, |inst| {
        let vr = try_status!(inst, F, slice(vr, n, "vr"));
        let _ = try_status!(inst, F, slice(value, n, "value"));
        inst.get_or_set_string(F, vr, Allowed::SET_DISCRETE_VALUES)
    })
}

/// # Safety
/// Arguments as fmi2GetFMUstate's.
pub unsafe fn get_fmu_state<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> Status {
    const F: &str = "fmi2GetFMUstate";
    with::<M>(c, F, |inst| {
        if let Err(s) = inst.guard(F, Allowed::FMU_STATE) {
            return s;
        }
        if state.is_null() {
            return inst.fail(F, "the FMUstate argument (fmi2FMUstate*) is NULL");
        }
        if (*state).is_null() {
            *state = inst.new_state() as fmi2FMUstate;
        } else if !inst.snapshot_into(*state) {
            let msg = not_a_state(*state);
            return inst.fail(F, format!("*FMUstate to overwrite: {msg}"));
        }
        Status::Ok
    })
}

/// # Safety
/// Arguments as fmi2SetFMUstate's.
pub unsafe fn set_fmu_state<M: Model>(c: fmi2Component, state: fmi2FMUstate) -> Status {
    const F: &str = "fmi2SetFMUstate";
    with::<M>(c, F, |inst| {
        if let Err(s) = inst.guard(F, Allowed::FMU_STATE) {
            return s;
        }
        match inst.restore_from(state) {
            Ok(()) => Status::Ok,
            Err(e) => inst.fail(F, e),
        }
    })
}

/// # Safety
/// Arguments as fmi2FreeFMUstate's.
pub unsafe fn free_fmu_state<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> Status {
    const F: &str = "fmi2FreeFMUstate";
    with::<M>(c, F, |inst| {
        if let Err(s) = inst.guard(F, Allowed::FMU_STATE) {
            return s;
        }
        if state.is_null() {
            return inst.fail(F, "the FMUstate argument (fmi2FMUstate*) is NULL");
        }
        if (*state).is_null() {
            return Status::Ok;
        }
        if inst.free_state(*state) {
            *state = std::ptr::null_mut();
            Status::Ok
        } else {
            let msg = not_a_state(*state);
            inst.fail(F, msg)
        }
    })
}

/// # Safety
/// Arguments as fmi2SerializedFMUstateSize's.
pub unsafe fn serialized_fmu_state_size<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> Status {
    const F: &str = "fmi2SerializedFMUstateSize";
    with::<M>(c, F, |inst| {
        if let Err(s) = inst.guard(F, Allowed::FMU_STATE) {
            return s;
        }
        if size.is_null() {
            return inst.fail(F, "size is NULL");
        }
        match inst.serialize_at(state) {
            Ok(data) => {
                *size = data.len();
                Status::Ok
            }
            Err(e) => inst.fail(F, e),
        }
    })
}

/// # Safety
/// Arguments as fmi2SerializeFMUstate's.
pub unsafe fn serialize_fmu_state<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    bytes: *mut fmi2Byte,
    size: usize,
) -> Status {
    const F: &str = "fmi2SerializeFMUstate";
    with::<M>(c, F, |inst| {
        if let Err(s) = inst.guard(F, Allowed::FMU_STATE) {
            return s;
        }
        let data = try_status!(inst, F, inst.serialize_at(state));
        if size < data.len() {
            return inst.fail(
                F,
                format!("buffer of {size} bytes, the state needs {}", data.len()),
            );
        }
        let out = try_status!(
            inst,
            F,
            slice_mut(bytes as *mut u8, data.len(), "serializedState")
        );
        out.copy_from_slice(&data);
        Status::Ok
    })
}

/// # Safety
/// Arguments as fmi2DeSerializeFMUstate's.
pub unsafe fn deserialize_fmu_state<M: Model>(
    c: fmi2Component,
    bytes: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> Status {
    const F: &str = "fmi2DeSerializeFMUstate";
    with::<M>(c, F, |inst| {
        if let Err(s) = inst.guard(F, Allowed::FMU_STATE) {
            return s;
        }
        if state.is_null() {
            return inst.fail(F, "the FMUstate argument (fmi2FMUstate*) is NULL");
        }
        let data = try_status!(inst, F, slice(bytes as *const u8, size, "serializedState"));
        let snap = try_status!(inst, F, inst.deserialize(data));
        // Into the given state if it is one of ours, else a new one (a
        // foreign or stale *FMUstate is left alone, not freed).
        if let Err(snap) = inst.replace_state(*state, snap) {
            *state = inst.adopt_state(snap) as fmi2FMUstate;
        }
        Status::Ok
    })
}

/// Test hook, not part of FMI: the next call of the fmi2 function named
/// `func` on instance `c` panics inside the layer's panic containment, so
/// that a master-side test can check that every exported function turns a
/// panic into fmi2Fatal and that the process survives. Returns 0 when
/// armed, -1 for a NULL or unknown instance or name.
///
/// # Safety
/// `c` must be NULL or a live instance of `M`; `func` NULL or a C string.
pub unsafe fn debug_inject_panic<M: Model>(c: fmi2Component, func: *const c_char) -> i32 {
    if c.is_null() || func.is_null() {
        return -1;
    }
    let inst = &mut *(c as *mut Instance<M>);
    if inst.magic != owner_tag::<M>() {
        return -1;
    }
    inst.inject_panic = Some(CStr::from_ptr(func).to_string_lossy().into_owned());
    0
}

/// A function of a capability the FMUs do not have: fmi2Error with `why`
/// where the standard allows the call, the usual interface and state
/// errors elsewhere.
///
/// # Safety
/// `c` must be NULL or a live instance of `M`.
pub unsafe fn unsupported<M: Model>(
    c: fmi2Component,
    func: &str,
    interface: Option<FmuType>,
    allowed: Allowed,
    why: &str,
) -> Status {
    with::<M>(c, func, |inst| {
        if let Err(s) = inst.guard_for(func, interface, allowed) {
            return s;
        }
        inst.fail(func, why)
    })
}

// ---- Model Exchange ---------------------------------------------------------

/// # Safety
/// `c` must be NULL or a live instance of `M`.
pub unsafe fn enter_event_mode<M: Model>(c: fmi2Component) -> Status {
    with::<M>(c, "fmi2EnterEventMode", |i| i.enter_event_mode())
}

/// # Safety
/// Arguments as fmi2NewDiscreteStates's.
pub unsafe fn new_discrete_states<M: Model>(c: fmi2Component, info: *mut EventInfo) -> Status {
    const F: &str = "fmi2NewDiscreteStates";
    with::<M>(c, F, |inst| {
        if info.is_null() {
            return inst.fail(F, "eventInfo is NULL");
        }
        inst.new_discrete_states(&mut *info)
    })
}

/// # Safety
/// `c` must be NULL or a live instance of `M`.
pub unsafe fn enter_continuous_time_mode<M: Model>(c: fmi2Component) -> Status {
    with::<M>(c, "fmi2EnterContinuousTimeMode", |i| {
        i.enter_continuous_time_mode()
    })
}

/// # Safety
/// Arguments as fmi2CompletedIntegratorStep's.
pub unsafe fn completed_integrator_step<M: Model>(
    c: fmi2Component,
    _no_set_prior: fmi2Boolean,
    enter_event_mode: *mut fmi2Boolean,
    terminate_simulation: *mut fmi2Boolean,
) -> Status {
    const F: &str = "fmi2CompletedIntegratorStep";
    with::<M>(c, F, |inst| {
        if enter_event_mode.is_null() || terminate_simulation.is_null() {
            return inst.fail(F, "enterEventMode or terminateSimulation is NULL");
        }
        let s = inst.completed_integrator_step();
        if s == Status::Ok {
            *enter_event_mode = FMI2_FALSE;
            *terminate_simulation = FMI2_FALSE;
        }
        s
    })
}

/// # Safety
/// `c` must be NULL or a live instance of `M`.
pub unsafe fn set_time<M: Model>(c: fmi2Component, t: f64) -> Status {
    with::<M>(c, "fmi2SetTime", |i| i.set_time(t))
}

/// # Safety
/// Arguments as fmi2SetContinuousStates's.
pub unsafe fn set_continuous_states<M: Model>(
    c: fmi2Component,
    x: *const f64,
    nx: usize,
) -> Status {
    const F: &str = "fmi2SetContinuousStates";
    with::<M>(c, F, |inst| {
        let x = try_status!(inst, F, slice(x, nx, "x"));
        inst.set_continuous_states(x)
    })
}

/// # Safety
/// Arguments as fmi2GetContinuousStates's.
pub unsafe fn get_continuous_states<M: Model>(c: fmi2Component, x: *mut f64, nx: usize) -> Status {
    const F: &str = "fmi2GetContinuousStates";
    with::<M>(c, F, |inst| {
        let x = try_status!(inst, F, slice_mut(x, nx, "x"));
        inst.get_continuous_states(x)
    })
}

/// # Safety
/// Arguments as fmi2GetDerivatives's.
pub unsafe fn get_derivatives<M: Model>(c: fmi2Component, dx: *mut f64, nx: usize) -> Status {
    const F: &str = "fmi2GetDerivatives";
    with::<M>(c, F, |inst| {
        let dx = try_status!(inst, F, slice_mut(dx, nx, "derivatives"));
        inst.get_derivatives(dx)
    })
}

/// # Safety
/// Arguments as fmi2GetNominalsOfContinuousStates's.
pub unsafe fn get_nominals<M: Model>(c: fmi2Component, x: *mut f64, nx: usize) -> Status {
    const F: &str = "fmi2GetNominalsOfContinuousStates";
    with::<M>(c, F, |inst| {
        let x = try_status!(inst, F, slice_mut(x, nx, "x_nominal"));
        inst.get_nominals(x)
    })
}

/// # Safety
/// Arguments as fmi2GetEventIndicators's.
pub unsafe fn get_event_indicators<M: Model>(c: fmi2Component, _z: *mut f64, ni: usize) -> Status {
    with::<M>(c, "fmi2GetEventIndicators", |i| i.get_event_indicators(ni))
}

// ---- Co-Simulation ----------------------------------------------------------

/// # Safety
/// `c` must be NULL or a live instance of `M`.
pub unsafe fn do_step<M: Model>(
    c: fmi2Component,
    t: f64,
    h: f64,
    _no_set_prior: fmi2Boolean,
) -> Status {
    with::<M>(c, "fmi2DoStep", |i| i.do_step(t, h))
}

/// # Safety
/// Arguments as fmi2GetStatus's.
pub unsafe fn get_status<M: Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut i32,
) -> Status {
    const F: &str = "fmi2GetStatus";
    with::<M>(c, F, |inst| {
        if let Err(s) = inst.guard_cs(F, Allowed::GET_STATUS) {
            return s;
        }
        if value.is_null() {
            return inst.fail(F, "value is NULL");
        }
        if kind != FMI2_DO_STEP_STATUS {
            return Status::Discard;
        }
        *value = inst.last_step_status() as i32;
        Status::Ok
    })
}

/// # Safety
/// Arguments as fmi2GetRealStatus's.
pub unsafe fn get_real_status<M: Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut f64,
) -> Status {
    const F: &str = "fmi2GetRealStatus";
    with::<M>(c, F, |inst| {
        if let Err(s) = inst.guard_cs(F, Allowed::GET_STATUS) {
            return s;
        }
        if value.is_null() {
            return inst.fail(F, "value is NULL");
        }
        if kind != FMI2_LAST_SUCCESSFUL_TIME {
            return Status::Discard;
        }
        *value = inst.last_successful_time();
        Status::Ok
    })
}

/// # Safety
/// Arguments as fmi2GetBooleanStatus's.
pub unsafe fn get_boolean_status<M: Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> Status {
    const F: &str = "fmi2GetBooleanStatus";
    with::<M>(c, F, |inst| {
        if let Err(s) = inst.guard_cs(F, Allowed::GET_STATUS) {
            return s;
        }
        if value.is_null() {
            return inst.fail(F, "value is NULL");
        }
        if kind != FMI2_TERMINATED {
            return Status::Discard;
        }
        *value = inst.terminated_status() as fmi2Boolean;
        Status::Ok
    })
}

/// # Safety
/// Arguments as fmi2GetIntegerStatus's / fmi2GetStringStatus's.
pub unsafe fn get_other_status<M: Model>(
    c: fmi2Component,
    func: &str,
    value_is_null: bool,
) -> Status {
    with::<M>(c, func, |inst| {
        if let Err(s) = inst.guard_cs(func, Allowed::GET_STATUS) {
            return s;
        }
        if value_is_null {
            return inst.fail(func, "value is NULL");
        }
        // No status of these kinds exists for a synchronous FMU.
        Status::Discard
    })
}

/// The `modelDescription.xml` the binary would serve for the resources
/// folder `resources`, so that `cargo xtask bundle` writes exactly the
/// binary's own table. Returns a string to free with
/// [`free_string`]; an error comes back as text starting with "error: ".
///
/// # Safety
/// `resources` must be NULL or a NUL-terminated path.
pub unsafe fn model_description_xml<M: Model>(resources: *const c_char) -> *mut c_char {
    let text = catch_unwind(|| {
        if resources.is_null() {
            return "error: resources path is NULL".to_string();
        }
        let path = CStr::from_ptr(resources).to_string_lossy().into_owned();
        match M::load(std::path::Path::new(&path)) {
            Ok((_, table)) => match table.description.check() {
                Ok(()) => model_description::to_xml(&table.description),
                Err(e) => format!("error: inconsistent variable table: {e}"),
            },
            Err(e) => format!("error: {e}"),
        }
    })
    .unwrap_or_else(|p| format!("error: panic: {}", panic_text(&*p)));
    CString::new(text.replace('\0', " "))
        .unwrap_or_default()
        .into_raw()
}

/// Frees a string from [`model_description_xml`].
///
/// # Safety
/// `s` must come from `model_description_xml` and be freed once.
pub unsafe fn free_string(s: *mut c_char) {
    if !s.is_null() {
        drop(CString::from_raw(s));
    }
}

/// Defines every fmi2 function of FMI 2.0 (Model Exchange and
/// Co-Simulation) with its C name, forwarding to [`crate::abi`].
#[macro_export]
macro_rules! export_fmu_functions {
    ($m:ty) => {
        const _: () = {
            use ::std::ffi::c_char;
            use $crate::abi;
            use $crate::fsm::Allowed;
            use $crate::types::*;

            /// Not part of FMI: the XML for a resources folder (used by `cargo xtask bundle`).
            #[no_mangle]
            pub unsafe extern "C" fn fmiexport_model_description(
                resources: *const c_char,
            ) -> *mut c_char {
                abi::model_description_xml::<$m>(resources)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmiexport_free_string(s: *mut c_char) {
                abi::free_string(s)
            }
            /// Not part of FMI: test hook, see [`abi::debug_inject_panic`].
            #[no_mangle]
            pub unsafe extern "C" fn fmiexport_debug_inject_panic(
                c: fmi2Component,
                func: *const c_char,
            ) -> i32 {
                abi::debug_inject_panic::<$m>(c, func)
            }
            #[no_mangle]
            pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
                abi::get_types_platform()
            }
            #[no_mangle]
            pub extern "C" fn fmi2GetVersion() -> *const c_char {
                abi::get_version()
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetDebugLogging(
                c: fmi2Component,
                on: fmi2Boolean,
                n: usize,
                cats: *const fmi2String,
            ) -> Status {
                abi::set_debug_logging::<$m>(c, on, n, cats)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Instantiate(
                name: fmi2String,
                t: i32,
                guid: fmi2String,
                res: fmi2String,
                f: *const CallbackFunctions,
                visible: fmi2Boolean,
                logging: fmi2Boolean,
            ) -> fmi2Component {
                abi::instantiate::<$m>(name, t, guid, res, f, visible, logging)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
                abi::free_instance::<$m>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetupExperiment(
                c: fmi2Component,
                td: fmi2Boolean,
                tol: f64,
                t0: f64,
                sd: fmi2Boolean,
                t1: f64,
            ) -> Status {
                abi::setup_experiment::<$m>(c, td, tol, t0, sd, t1)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> Status {
                abi::enter_initialization_mode::<$m>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> Status {
                abi::exit_initialization_mode::<$m>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> Status {
                abi::terminate::<$m>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> Status {
                abi::reset::<$m>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetReal(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *mut f64,
            ) -> Status {
                abi::get_real::<$m>(c, vr, n, v)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetInteger(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *mut fmi2Integer,
            ) -> Status {
                abi::get_integer::<$m>(c, vr, n, v)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBoolean(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *mut fmi2Boolean,
            ) -> Status {
                abi::get_boolean::<$m>(c, vr, n, v)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetString(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *mut fmi2String,
            ) -> Status {
                abi::get_string::<$m>(c, vr, n, v)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetReal(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *const f64,
            ) -> Status {
                abi::set_real::<$m>(c, vr, n, v)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetInteger(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *const fmi2Integer,
            ) -> Status {
                abi::set_integer::<$m>(c, vr, n, v)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetBoolean(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *const fmi2Boolean,
            ) -> Status {
                abi::set_boolean::<$m>(c, vr, n, v)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetString(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *const fmi2String,
            ) -> Status {
                abi::set_string::<$m>(c, vr, n, v)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetFMUstate(
                c: fmi2Component,
                s: *mut fmi2FMUstate,
            ) -> Status {
                abi::get_fmu_state::<$m>(c, s)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, s: fmi2FMUstate) -> Status {
                abi::set_fmu_state::<$m>(c, s)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeFMUstate(
                c: fmi2Component,
                s: *mut fmi2FMUstate,
            ) -> Status {
                abi::free_fmu_state::<$m>(c, s)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
                c: fmi2Component,
                s: fmi2FMUstate,
                size: *mut usize,
            ) -> Status {
                abi::serialized_fmu_state_size::<$m>(c, s, size)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializeFMUstate(
                c: fmi2Component,
                s: fmi2FMUstate,
                b: *mut fmi2Byte,
                size: usize,
            ) -> Status {
                abi::serialize_fmu_state::<$m>(c, s, b, size)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
                c: fmi2Component,
                b: *const fmi2Byte,
                size: usize,
                s: *mut fmi2FMUstate,
            ) -> Status {
                abi::deserialize_fmu_state::<$m>(c, b, size, s)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
                c: fmi2Component,
                _u: *const fmi2ValueReference,
                _nu: usize,
                _k: *const fmi2ValueReference,
                _nk: usize,
                _dk: *const f64,
                _du: *mut f64,
            ) -> Status {
                abi::unsupported::<$m>(
                    c,
                    "fmi2GetDirectionalDerivative",
                    None,
                    Allowed::DIRECTIONAL_DERIVATIVE,
                    "not supported (providesDirectionalDerivative=\"false\")",
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterEventMode(c: fmi2Component) -> Status {
                abi::enter_event_mode::<$m>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2NewDiscreteStates(
                c: fmi2Component,
                info: *mut EventInfo,
            ) -> Status {
                abi::new_discrete_states::<$m>(c, info)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: fmi2Component) -> Status {
                abi::enter_continuous_time_mode::<$m>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
                c: fmi2Component,
                p: fmi2Boolean,
                e: *mut fmi2Boolean,
                t: *mut fmi2Boolean,
            ) -> Status {
                abi::completed_integrator_step::<$m>(c, p, e, t)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetTime(c: fmi2Component, t: f64) -> Status {
                abi::set_time::<$m>(c, t)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetContinuousStates(
                c: fmi2Component,
                x: *const f64,
                nx: usize,
            ) -> Status {
                abi::set_continuous_states::<$m>(c, x, nx)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetDerivatives(
                c: fmi2Component,
                dx: *mut f64,
                nx: usize,
            ) -> Status {
                abi::get_derivatives::<$m>(c, dx, nx)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetEventIndicators(
                c: fmi2Component,
                z: *mut f64,
                ni: usize,
            ) -> Status {
                abi::get_event_indicators::<$m>(c, z, ni)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetContinuousStates(
                c: fmi2Component,
                x: *mut f64,
                nx: usize,
            ) -> Status {
                abi::get_continuous_states::<$m>(c, x, nx)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(
                c: fmi2Component,
                x: *mut f64,
                nx: usize,
            ) -> Status {
                abi::get_nominals::<$m>(c, x, nx)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
                c: fmi2Component,
                _vr: *const fmi2ValueReference,
                _n: usize,
                _o: *const fmi2Integer,
                _v: *const f64,
            ) -> Status {
                abi::unsupported::<$m>(
                    c,
                    "fmi2SetRealInputDerivatives",
                    Some(FmuType::CoSimulation),
                    Allowed::SET_REAL_INPUT_DERIVATIVES,
                    "not supported (canInterpolateInputs=\"false\")",
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
                c: fmi2Component,
                _vr: *const fmi2ValueReference,
                _n: usize,
                _o: *const fmi2Integer,
                _v: *mut f64,
            ) -> Status {
                abi::unsupported::<$m>(
                    c,
                    "fmi2GetRealOutputDerivatives",
                    Some(FmuType::CoSimulation),
                    Allowed::GET_REAL_OUTPUT_DERIVATIVES,
                    "not supported (maxOutputDerivativeOrder=\"0\")",
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2DoStep(
                c: fmi2Component,
                t: f64,
                h: f64,
                p: fmi2Boolean,
            ) -> Status {
                abi::do_step::<$m>(c, t, h, p)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> Status {
                abi::unsupported::<$m>(
                    c,
                    "fmi2CancelStep",
                    Some(FmuType::CoSimulation),
                    Allowed::CANCEL_STEP,
                    "no asynchronous step to cancel",
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStatus(
                c: fmi2Component,
                k: fmi2StatusKind,
                v: *mut i32,
            ) -> Status {
                abi::get_status::<$m>(c, k, v)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealStatus(
                c: fmi2Component,
                k: fmi2StatusKind,
                v: *mut f64,
            ) -> Status {
                abi::get_real_status::<$m>(c, k, v)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetIntegerStatus(
                c: fmi2Component,
                _k: fmi2StatusKind,
                v: *mut fmi2Integer,
            ) -> Status {
                abi::get_other_status::<$m>(c, "fmi2GetIntegerStatus", v.is_null())
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBooleanStatus(
                c: fmi2Component,
                k: fmi2StatusKind,
                v: *mut fmi2Boolean,
            ) -> Status {
                abi::get_boolean_status::<$m>(c, k, v)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStringStatus(
                c: fmi2Component,
                _k: fmi2StatusKind,
                v: *mut fmi2String,
            ) -> Status {
                abi::get_other_status::<$m>(c, "fmi2GetStringStatus", v.is_null())
            }
        };
    };
}
