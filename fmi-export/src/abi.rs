//! The fmi2 C functions. [`export_fmu_functions!`] writes each of them
//! once, with its C name and the signature `fmi2-sys` declares (checked at
//! compile time against the header's function types): it checks the
//! pointers, turns C arrays into slices, runs the instance's method inside
//! `catch_unwind` (a panic becomes fmi2Fatal with a message; it never
//! unwinds into the master) and returns the status. This module holds the
//! pieces those bodies share.

use crate::instance::{owner_tag, Instance};
use crate::types::*;
use crate::Model;
use std::any::Any;
use std::panic::{catch_unwind, AssertUnwindSafe};

#[doc(hidden)]
pub use crate::fsm::Allowed;
#[doc(hidden)]
pub use crate::instance::not_a_state;
#[doc(hidden)]
pub use crate::logging::{Category, Log};

/// The text of a panic payload.
#[doc(hidden)]
pub fn panic_text(p: &(dyn Any + Send)) -> String {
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
/// `c` must be NULL or a pointer returned by this FMU's fmi2Instantiate.
#[doc(hidden)]
pub unsafe fn with<M: Model>(
    c: fmi2Component,
    func: &str,
    f: impl FnOnce(&mut Instance<M>) -> Status,
) -> Status {
    let Some(inst) = live::<M>(c) else {
        // NULL, freed, or an instance of another FMU: nothing to log through.
        return Status::Error;
    };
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

/// [`with`], the function first refused (fmi2Error, the instance in the
/// Error state) where the state machine does not allow it.
///
/// # Safety
/// As [`with`].
#[doc(hidden)]
pub unsafe fn with_allowed<M: Model>(
    c: fmi2Component,
    func: &str,
    allowed: Allowed,
    f: impl FnOnce(&mut Instance<M>) -> Status,
) -> Status {
    with::<M>(c, func, |inst| match inst.guard(func, allowed) {
        Ok(()) => f(inst),
        Err(s) => s,
    })
}

/// The live instance of `M` behind `c`: `None` for NULL, a freed
/// instance or one of another FMU (best effort: the standard makes such
/// calls undefined; nothing can be logged for them).
///
/// # Safety
/// `c` must be NULL or a pointer returned by this FMU's fmi2Instantiate.
#[doc(hidden)]
pub unsafe fn live<'a, M: Model>(c: fmi2Component) -> Option<&'a mut Instance<M>> {
    if c.is_null() {
        return None;
    }
    let inst = &mut *(c as *mut Instance<M>);
    (inst.magic == owner_tag::<M>()).then_some(inst)
}

/// The instance behind `c`, taken back from the master for fmi2FreeInstance
/// (marked freed first, so that a second free is ignored).
///
/// # Safety
/// As [`live`].
#[doc(hidden)]
pub unsafe fn take<M: Model>(c: fmi2Component) -> Option<Box<Instance<M>>> {
    let inst = live::<M>(c)?;
    inst.magic = 0;
    Some(Box::from_raw(inst))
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
///
/// # Safety
/// A non-NULL `p` must point to `n` values.
#[doc(hidden)]
pub unsafe fn slice<'a, T>(p: *const T, n: usize, what: &str) -> Result<&'a [T], String> {
    check_array(p, n, what)?;
    if n == 0 {
        Ok(&[])
    } else {
        Ok(std::slice::from_raw_parts(p, n))
    }
}

/// A mutable slice from a C array, or an error naming the bad argument.
///
/// # Safety
/// A non-NULL `p` must point to `n` writable values.
#[doc(hidden)]
pub unsafe fn slice_mut<'a, T>(p: *mut T, n: usize, what: &str) -> Result<&'a mut [T], String> {
    check_array(p, n, what)?;
    if n == 0 {
        Ok(&mut [])
    } else {
        Ok(std::slice::from_raw_parts_mut(p, n))
    }
}

/// The `fmi2FMUstate*` argument of the FMU-state functions, or an error if
/// it is NULL.
///
/// # Safety
/// A non-NULL `p` must point to a writable `fmi2FMUstate`.
#[doc(hidden)]
pub unsafe fn state_arg<'a>(p: *mut fmi2FMUstate) -> Result<&'a mut fmi2FMUstate, String> {
    p.as_mut()
        .ok_or_else(|| "the FMUstate argument (fmi2FMUstate*) is NULL".to_string())
}

/// `Ok` value, or fail the call with the error's message.
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi2_try {
    ($inst:expr, $func:expr, $e:expr) => {
        match $e {
            Ok(v) => v,
            Err(msg) => return $inst.fail($func, msg),
        }
    };
}

/// For [`export_fmu_functions!`]: an fmi2 function that turns C arrays
/// into slices (each checked, an error naming the argument) and calls one
/// method of the instance with them.
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi2_array_function {
    (
        $name:ident($($param:ident: $pty:ty),+)
        { $($arg:ident = $to_slice:ident($ptr:ident, $len:ident, $what:literal);)+ }
        -> $method:ident
    ) => {
        #[no_mangle]
        pub unsafe extern "C" fn $name(c: fmi2Component, $($param: $pty),+) -> fmi2Status {
            const F: &str = stringify!($name);
            with::<M>(c, F, |inst| {
                $(let $arg = try_arg!(inst, F, $to_slice($ptr, $len, $what));)+
                inst.$method($($arg),+)
            })
            .raw()
        }
    };
}

/// For [`export_fmu_functions!`]: an fmi2 function that hands its
/// arguments, as they are, to one method of the instance.
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi2_method_function {
    ($name:ident($($param:ident: $pty:ty),*) -> $method:ident($($arg:expr),*)) => {
        #[no_mangle]
        pub unsafe extern "C" fn $name(c: fmi2Component, $($param: $pty),*) -> fmi2Status {
            with::<M>(c, stringify!($name), |inst| inst.$method($($arg),*)).raw()
        }
    };
}

/// For [`export_fmu_functions!`]: the fmi2GetXXX and fmi2SetXXX functions
/// of each variable type, `(vr, n, value)` into the instance's methods.
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi2_get_set_functions {
    ($($get:ident, $set:ident: $ty:ty => $get_method:ident, $set_method:ident;)+) => {
        $(
            $crate::__fmi2_array_function!($get(vr: *const fmi2ValueReference, n: usize, value: *mut $ty) {
                vr = slice(vr, n, "vr");
                value = slice_mut(value, n, "value");
            } -> $get_method);

            $crate::__fmi2_array_function!($set(vr: *const fmi2ValueReference, n: usize, value: *const $ty) {
                vr = slice(vr, n, "vr");
                value = slice(value, n, "value");
            } -> $set_method);
        )+
    };
}

/// For [`export_fmu_functions!`]: an fmi2Get*Status function; with a
/// `kind => value` the one kind of status this type reports and how to
/// read it, without it none (fmi2Discard after the checks).
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi2_status_function {
    ($name:ident($vty:ty), $kind:ident => $value:expr) => {
        #[no_mangle]
        pub unsafe extern "C" fn $name(
            c: fmi2Component,
            kind: fmi2StatusKind,
            value: *mut $vty,
        ) -> fmi2Status {
            const F: &str = stringify!($name);
            with::<M>(c, F, |inst| {
                let s = inst.status_query(F, value.is_null(), kind == $kind);
                if s == Status::Ok {
                    *value = ($value)(&*inst);
                }
                s
            })
            .raw()
        }
    };
    ($name:ident($vty:ty)) => {
        #[no_mangle]
        pub unsafe extern "C" fn $name(
            c: fmi2Component,
            _kind: fmi2StatusKind,
            value: *mut $vty,
        ) -> fmi2Status {
            const F: &str = stringify!($name);
            with::<M>(c, F, |inst| inst.status_query(F, value.is_null(), false)).raw()
        }
    };
}

/// For [`export_fmu_functions!`]: a function of a capability the FMUs do
/// not have (see `Instance::unsupported`).
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi2_unsupported_function {
    ($name:ident($($param:ident: $pty:ty),*), $interface:expr, $allowed:expr, $why:literal) => {
        #[no_mangle]
        pub unsafe extern "C" fn $name(c: fmi2Component, $($param: $pty),*) -> fmi2Status {
            const F: &str = stringify!($name);
            with::<M>(c, F, |inst| inst.unsupported(F, $interface, $allowed, $why)).raw()
        }
    };
}

/// Defines every fmi2 function of FMI 2.0 (Model Exchange and
/// Co-Simulation) for the model `$m`, each written here once, with its C
/// name, plus the layer's own exports (`fmiexport_model_description`,
/// `fmiexport_free_string`, `fmiexport_debug_inject_panic`). They live in
/// the module `fmi2_functions` of the invoking crate.
#[macro_export]
macro_rules! export_fmu_functions {
    ($m:ty) => {
        /// The FMU's C functions (exported unmangled).
        #[doc(hidden)]
        #[allow(non_snake_case, unused_imports, clippy::missing_safety_doc)]
        pub mod fmi2_functions {
            use super::*;
            use $crate::abi::{self, slice, slice_mut, state_arg, with, with_allowed, Allowed};
            use $crate::types::*;
            use $crate::__fmi2_try as try_arg;
            use ::std::ffi::{c_char, CStr, CString};

            type M = $m;

            // Every function has the type fmi2FunctionTypes.h gives it.
            $crate::types::for_each_fmi2_function!($crate::types::assert_fmi2_function_types);

            /// Not part of FMI: the XML the binary serves for a resources
            /// folder (used by `cargo xtask bundle`, so that the archive
            /// holds exactly the binary's own table); an error comes back as
            /// text starting with "error: ". Free it with
            /// `fmiexport_free_string`.
            #[no_mangle]
            pub unsafe extern "C" fn fmiexport_model_description(
                resources: *const c_char,
            ) -> *mut c_char {
                let text = ::std::panic::catch_unwind(|| {
                    if resources.is_null() {
                        return "error: resources path is NULL".to_string();
                    }
                    let path = CStr::from_ptr(resources).to_string_lossy().into_owned();
                    match <M as $crate::Model>::load(::std::path::Path::new(&path)) {
                        Ok((_, table)) => match table.description.check() {
                            Ok(()) => $crate::model_description::to_xml(&table.description),
                            Err(e) => format!("error: inconsistent variable table: {e}"),
                        },
                        Err(e) => format!("error: {e}"),
                    }
                })
                .unwrap_or_else(|p| format!("error: panic: {}", abi::panic_text(&*p)));
                CString::new(text.replace('\0', " "))
                    .unwrap_or_default()
                    .into_raw()
            }

            /// Not part of FMI: frees a string of `fmiexport_model_description`.
            #[no_mangle]
            pub unsafe extern "C" fn fmiexport_free_string(s: *mut c_char) {
                if !s.is_null() {
                    drop(CString::from_raw(s));
                }
            }

            /// Not part of FMI, a test hook: the next call of the fmi2
            /// function named `func` on instance `c` panics inside the
            /// layer's panic containment, so that a master-side test can
            /// check that every exported function turns a panic into
            /// fmi2Fatal and that the process survives. Returns 0 when armed,
            /// -1 for a NULL or unknown instance or name.
            #[no_mangle]
            pub unsafe extern "C" fn fmiexport_debug_inject_panic(
                c: fmi2Component,
                func: *const c_char,
            ) -> i32 {
                match abi::live::<M>(c) {
                    Some(inst) if !func.is_null() => {
                        inst.inject_panic = Some(CStr::from_ptr(func).to_string_lossy().into_owned());
                        0
                    }
                    _ => -1,
                }
            }

            #[no_mangle]
            pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
                fmi2TypesPlatform.as_ptr()
            }

            #[no_mangle]
            pub extern "C" fn fmi2GetVersion() -> *const c_char {
                fmi2Version.as_ptr()
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetDebugLogging(
                c: fmi2Component,
                on: fmi2Boolean,
                n: usize,
                categories: *const fmi2String,
            ) -> fmi2Status {
                const F: &str = "fmi2SetDebugLogging";
                with::<M>(c, F, |inst| {
                    let cats = try_arg!(inst, F, slice(categories, n, "categories"));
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
                .raw()
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2Instantiate(
                instance_name: fmi2String,
                fmu_type: fmi2Type,
                guid: fmi2String,
                resource_location: fmi2String,
                functions: *const fmi2CallbackFunctions,
                _visible: fmi2Boolean,
                logging_on: fmi2Boolean,
            ) -> fmi2Component {
                use $crate::abi::{panic_text, Category, Log};
                use ::std::panic::{catch_unwind, AssertUnwindSafe};
                let (logger, env) = if functions.is_null() {
                    (None, ::std::ptr::null_mut())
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
                        ::std::ptr::null_mut()
                    };
                    if functions.is_null() {
                        return ::std::ptr::null_mut();
                    }
                    if logger.is_none() {
                        // Nothing can be reported without a logger; the
                        // standard requires one.
                        return ::std::ptr::null_mut();
                    }
                    if instance_name.is_null() || CStr::from_ptr(instance_name).to_bytes().is_empty() {
                        return fail("instanceName is NULL or empty".into());
                    }
                    let Some(fmu_type) = FmuType::from_raw(fmu_type) else {
                        return fail(format!(
                            "fmuType {fmu_type} is neither fmi2ModelExchange nor fmi2CoSimulation"
                        ));
                    };
                    if guid.is_null() {
                        return fail("fmuGUID is NULL".into());
                    }
                    if resource_location.is_null() {
                        return fail(
                            "fmuResourceLocation is NULL; this FMU reads its configuration from \
                             resources/"
                                .into(),
                        );
                    }
                    let location = CStr::from_ptr(resource_location).to_string_lossy();
                    let guid = CStr::from_ptr(guid).to_string_lossy();
                    match $crate::Instance::<M>::create(log, fmu_type, &guid, &location) {
                        Ok(inst) => {
                            inst.event("instantiated");
                            Box::into_raw(Box::new(inst)) as fmi2Component
                        }
                        Err((log, e)) => {
                            log.log(
                                Status::Error,
                                Category::Error,
                                &format!("fmi2Instantiate: {e}"),
                            );
                            ::std::ptr::null_mut()
                        }
                    }
                }));
                match result {
                    Ok(c) => c,
                    Err(p) => {
                        if logger.is_some() && !instance_name.is_null() {
                            let name = catch_unwind(|| CStr::from_ptr(instance_name).to_owned())
                                .unwrap_or_default();
                            Log::new(logger, env, name, false).log(
                                Status::Fatal,
                                Category::Fatal,
                                &format!(
                                    "fmi2Instantiate: internal error (panic): {}",
                                    panic_text(&*p)
                                ),
                            );
                        }
                        ::std::ptr::null_mut()
                    }
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
                if let Some(inst) = abi::take::<M>(c) {
                    // Dropping the instance frees the FMU states the master
                    // did not free.
                    let _ = ::std::panic::catch_unwind(::std::panic::AssertUnwindSafe(|| drop(inst)));
                }
            }

            $crate::__fmi2_method_function!(fmi2SetupExperiment(
                _tolerance_defined: fmi2Boolean,
                _tolerance: fmi2Real,
                start_time: fmi2Real,
                stop_time_defined: fmi2Boolean,
                stop_time: fmi2Real
            ) -> setup_experiment(start_time, (stop_time_defined != 0).then_some(stop_time)));

            $crate::__fmi2_method_function!(fmi2EnterInitializationMode() -> enter_initialization_mode());

            $crate::__fmi2_method_function!(fmi2ExitInitializationMode() -> exit_initialization_mode());

            $crate::__fmi2_method_function!(fmi2Terminate() -> terminate());

            $crate::__fmi2_method_function!(fmi2Reset() -> reset());

            $crate::__fmi2_get_set_functions! {
                fmi2GetReal, fmi2SetReal: fmi2Real => get_real, set_real;
                fmi2GetInteger, fmi2SetInteger: fmi2Integer => get_integer, set_integer;
                fmi2GetBoolean, fmi2SetBoolean: fmi2Boolean => get_boolean, set_boolean;
                fmi2GetString, fmi2SetString: fmi2String => get_string, set_string;
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetFMUstate(
                c: fmi2Component,
                state: *mut fmi2FMUstate,
            ) -> fmi2Status {
                const F: &str = "fmi2GetFMUstate";
                with_allowed::<M>(c, F, Allowed::FMU_STATE, |inst| {
                    let state = try_arg!(inst, F, state_arg(state));
                    if (*state).is_null() {
                        *state = inst.new_state() as fmi2FMUstate;
                    } else if !inst.snapshot_into(*state) {
                        let msg = abi::not_a_state(*state);
                        return inst.fail(F, format!("*FMUstate to overwrite: {msg}"));
                    }
                    Status::Ok
                })
                .raw()
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetFMUstate(
                c: fmi2Component,
                state: fmi2FMUstate,
            ) -> fmi2Status {
                const F: &str = "fmi2SetFMUstate";
                with_allowed::<M>(c, F, Allowed::FMU_STATE, |inst| {
                    match inst.restore_from(state) {
                        Ok(()) => Status::Ok,
                        Err(e) => inst.fail(F, e),
                    }
                })
                .raw()
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeFMUstate(
                c: fmi2Component,
                state: *mut fmi2FMUstate,
            ) -> fmi2Status {
                const F: &str = "fmi2FreeFMUstate";
                with_allowed::<M>(c, F, Allowed::FMU_STATE, |inst| {
                    let state = try_arg!(inst, F, state_arg(state));
                    if (*state).is_null() {
                        return Status::Ok;
                    }
                    if inst.free_state(*state) {
                        *state = ::std::ptr::null_mut();
                        Status::Ok
                    } else {
                        let msg = abi::not_a_state(*state);
                        inst.fail(F, msg)
                    }
                })
                .raw()
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
                c: fmi2Component,
                state: fmi2FMUstate,
                size: *mut usize,
            ) -> fmi2Status {
                const F: &str = "fmi2SerializedFMUstateSize";
                with_allowed::<M>(c, F, Allowed::FMU_STATE, |inst| {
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
                .raw()
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializeFMUstate(
                c: fmi2Component,
                state: fmi2FMUstate,
                bytes: *mut fmi2Byte,
                size: usize,
            ) -> fmi2Status {
                const F: &str = "fmi2SerializeFMUstate";
                with_allowed::<M>(c, F, Allowed::FMU_STATE, |inst| {
                    let data = try_arg!(inst, F, inst.serialize_at(state));
                    if size < data.len() {
                        return inst.fail(
                            F,
                            format!("buffer of {size} bytes, the state needs {}", data.len()),
                        );
                    }
                    let out = try_arg!(
                        inst,
                        F,
                        slice_mut(bytes as *mut u8, data.len(), "serializedState")
                    );
                    out.copy_from_slice(&data);
                    Status::Ok
                })
                .raw()
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
                c: fmi2Component,
                bytes: *const fmi2Byte,
                size: usize,
                state: *mut fmi2FMUstate,
            ) -> fmi2Status {
                const F: &str = "fmi2DeSerializeFMUstate";
                with_allowed::<M>(c, F, Allowed::FMU_STATE, |inst| {
                    let state = try_arg!(inst, F, state_arg(state));
                    let data = try_arg!(inst, F, slice(bytes as *const u8, size, "serializedState"));
                    let snap = try_arg!(inst, F, inst.deserialize(data));
                    // Into the given state if it is one of ours, else a new
                    // one (a foreign or stale *FMUstate is left alone, not
                    // freed).
                    if let Err(snap) = inst.replace_state(*state, snap) {
                        *state = inst.adopt_state(snap) as fmi2FMUstate;
                    }
                    Status::Ok
                })
                .raw()
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
                c: fmi2Component,
                unknown_refs: *const fmi2ValueReference,
                n_unknown: usize,
                known_refs: *const fmi2ValueReference,
                n_known: usize,
                dv_known: *const fmi2Real,
                dv_unknown: *mut fmi2Real,
            ) -> fmi2Status {
                const F: &str = "fmi2GetDirectionalDerivative";
                with_allowed::<M>(c, F, Allowed::DIRECTIONAL_DERIVATIVE, |inst| {
                    if !inst.provides_directional_derivative() {
                        return inst
                            .fail(F, "not supported (providesDirectionalDerivative=\"false\")");
                    }
                    let unknowns = try_arg!(inst, F, slice(unknown_refs, n_unknown, "vUnknown_ref"));
                    let knowns = try_arg!(inst, F, slice(known_refs, n_known, "vKnown_ref"));
                    let seed = try_arg!(inst, F, slice(dv_known, n_known, "dvKnown"));
                    let out = try_arg!(inst, F, slice_mut(dv_unknown, n_unknown, "dvUnknown"));
                    inst.get_directional_derivative(unknowns, knowns, seed, out)
                })
                .raw()
            }

            $crate::__fmi2_method_function!(fmi2EnterEventMode() -> enter_event_mode());

            #[no_mangle]
            pub unsafe extern "C" fn fmi2NewDiscreteStates(
                c: fmi2Component,
                info: *mut fmi2EventInfo,
            ) -> fmi2Status {
                const F: &str = "fmi2NewDiscreteStates";
                with::<M>(c, F, |inst| {
                    if info.is_null() {
                        return inst.fail(F, "eventInfo is NULL");
                    }
                    inst.new_discrete_states(&mut *info)
                })
                .raw()
            }

            $crate::__fmi2_method_function!(fmi2EnterContinuousTimeMode() -> enter_continuous_time_mode());

            #[no_mangle]
            pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
                c: fmi2Component,
                _no_set_prior: fmi2Boolean,
                enter_event_mode: *mut fmi2Boolean,
                terminate_simulation: *mut fmi2Boolean,
            ) -> fmi2Status {
                const F: &str = "fmi2CompletedIntegratorStep";
                with::<M>(c, F, |inst| {
                    if enter_event_mode.is_null() || terminate_simulation.is_null() {
                        return inst.fail(F, "enterEventMode or terminateSimulation is NULL");
                    }
                    let s = inst.completed_integrator_step();
                    if s == Status::Ok {
                        *enter_event_mode = fmi2False;
                        *terminate_simulation = fmi2False;
                    }
                    s
                })
                .raw()
            }

            $crate::__fmi2_method_function!(fmi2SetTime(t: fmi2Real) -> set_time(t));

            $crate::__fmi2_array_function!(fmi2SetContinuousStates(x: *const fmi2Real, nx: usize) {
                x = slice(x, nx, "x");
            } -> set_continuous_states);

            $crate::__fmi2_array_function!(fmi2GetDerivatives(dx: *mut fmi2Real, nx: usize) {
                dx = slice_mut(dx, nx, "derivatives");
            } -> get_derivatives);

            $crate::__fmi2_method_function!(fmi2GetEventIndicators(_z: *mut fmi2Real, ni: usize) -> get_event_indicators(ni));

            $crate::__fmi2_array_function!(fmi2GetContinuousStates(x: *mut fmi2Real, nx: usize) {
                x = slice_mut(x, nx, "x");
            } -> get_continuous_states);

            $crate::__fmi2_array_function!(fmi2GetNominalsOfContinuousStates(x: *mut fmi2Real, nx: usize) {
                x = slice_mut(x, nx, "x_nominal");
            } -> get_nominals);

            $crate::__fmi2_unsupported_function!(
                fmi2SetRealInputDerivatives(_vr: *const fmi2ValueReference, _n: usize, _order: *const fmi2Integer, _value: *const fmi2Real),
                Some(FmuType::CoSimulation),
                Allowed::SET_REAL_INPUT_DERIVATIVES,
                "not supported (canInterpolateInputs=\"false\")"
            );

            $crate::__fmi2_unsupported_function!(
                fmi2GetRealOutputDerivatives(_vr: *const fmi2ValueReference, _n: usize, _order: *const fmi2Integer, _value: *mut fmi2Real),
                Some(FmuType::CoSimulation),
                Allowed::GET_REAL_OUTPUT_DERIVATIVES,
                "not supported (maxOutputDerivativeOrder=\"0\")"
            );

            $crate::__fmi2_method_function!(fmi2DoStep(t: fmi2Real, h: fmi2Real, _no_set_prior: fmi2Boolean) -> do_step(t, h));

            $crate::__fmi2_unsupported_function!(
                fmi2CancelStep(),
                Some(FmuType::CoSimulation),
                Allowed::CANCEL_STEP,
                "no asynchronous step to cancel"
            );

            $crate::__fmi2_status_function!(fmi2GetStatus(fmi2Status),
                fmi2DoStepStatus => |i: &$crate::Instance<M>| i.last_step_status().raw());
            $crate::__fmi2_status_function!(fmi2GetRealStatus(fmi2Real),
                fmi2LastSuccessfulTime => |i: &$crate::Instance<M>| i.last_successful_time());
            $crate::__fmi2_status_function!(fmi2GetIntegerStatus(fmi2Integer));
            $crate::__fmi2_status_function!(fmi2GetBooleanStatus(fmi2Boolean),
                fmi2Terminated => |i: &$crate::Instance<M>| i.terminated_status() as fmi2Boolean);
            $crate::__fmi2_status_function!(fmi2GetStringStatus(fmi2String));
        }
    };
}
