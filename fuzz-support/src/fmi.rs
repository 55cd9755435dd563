//! The fmi2 C functions of one adapter, called as a master calls them.
//!
//! [`Functions`] holds the function pointers; [`in_process!`] fills it from
//! an adapter crate linked into the binary (its `#[no_mangle]` exports are
//! the functions a master loads from the `.so`). One binary links one
//! adapter: the three adapters export the same C names.

use fmi2_sys::*;
use std::ffi::{c_char, c_void, CString};
use std::sync::Mutex;

/// The fmi2 functions the targets call.
#[derive(Clone, Copy)]
pub struct Functions {
    pub instantiate: fmi2InstantiateTYPE,
    pub free_instance: fmi2FreeInstanceTYPE,
    pub setup_experiment: fmi2SetupExperimentTYPE,
    pub enter_initialization_mode: fmi2EnterInitializationModeTYPE,
    pub exit_initialization_mode: fmi2ExitInitializationModeTYPE,
    pub reset: fmi2ResetTYPE,
    pub get_real: fmi2GetRealTYPE,
    pub set_real: fmi2SetRealTYPE,
    pub set_integer: fmi2SetIntegerTYPE,
    pub set_boolean: fmi2SetBooleanTYPE,
    pub get_fmu_state: fmi2GetFMUstateTYPE,
    pub set_fmu_state: fmi2SetFMUstateTYPE,
    pub free_fmu_state: fmi2FreeFMUstateTYPE,
    pub serialized_size: fmi2SerializedFMUstateSizeTYPE,
    pub serialize: fmi2SerializeFMUstateTYPE,
    pub deserialize: fmi2DeSerializeFMUstateTYPE,
    pub do_step: fmi2DoStepTYPE,
    pub get_real_status: fmi2GetRealStatusTYPE,
    pub get_derivatives: fmi2GetDerivativesTYPE,
    pub get_continuous_states: fmi2GetContinuousStatesTYPE,
}

/// [`Functions`] of the adapter crate `$krate` linked into this binary.
#[macro_export]
macro_rules! in_process {
    ($krate:ident) => {
        $crate::fmi::Functions {
            instantiate: $krate::fmi2_functions::fmi2Instantiate,
            free_instance: $krate::fmi2_functions::fmi2FreeInstance,
            setup_experiment: $krate::fmi2_functions::fmi2SetupExperiment,
            enter_initialization_mode: $krate::fmi2_functions::fmi2EnterInitializationMode,
            exit_initialization_mode: $krate::fmi2_functions::fmi2ExitInitializationMode,
            reset: $krate::fmi2_functions::fmi2Reset,
            get_real: $krate::fmi2_functions::fmi2GetReal,
            set_real: $krate::fmi2_functions::fmi2SetReal,
            set_integer: $krate::fmi2_functions::fmi2SetInteger,
            set_boolean: $krate::fmi2_functions::fmi2SetBoolean,
            get_fmu_state: $krate::fmi2_functions::fmi2GetFMUstate,
            set_fmu_state: $krate::fmi2_functions::fmi2SetFMUstate,
            free_fmu_state: $krate::fmi2_functions::fmi2FreeFMUstate,
            serialized_size: $krate::fmi2_functions::fmi2SerializedFMUstateSize,
            serialize: $krate::fmi2_functions::fmi2SerializeFMUstate,
            deserialize: $krate::fmi2_functions::fmi2DeSerializeFMUstate,
            do_step: $krate::fmi2_functions::fmi2DoStep,
            get_real_status: $krate::fmi2_functions::fmi2GetRealStatus,
            get_derivatives: $krate::fmi2_functions::fmi2GetDerivatives,
            get_continuous_states: $krate::fmi2_functions::fmi2GetContinuousStates,
        }
    };
}

/// What the FMU logged: (status, category, message).
pub type Messages = Mutex<Vec<(Status, String, String)>>;

/// The logger: keeps every message in the [`Messages`] behind `env`.
unsafe extern "C" fn keep_message(
    env: *mut c_void,
    _name: *const c_char,
    status: fmi2Status,
    category: *const c_char,
    message: *const c_char,
) {
    if env.is_null() {
        return;
    }
    let text = |p: *const c_char| {
        logged_text(p)
            .map(|t| t.replace("%%", "%"))
            .unwrap_or_default()
    };
    let sink = &*(env as *const Messages);
    if let Ok(mut m) = sink.lock() {
        // The last messages are what a finding needs; a flood is bounded.
        if m.len() >= 64 {
            m.remove(0);
        }
        m.push((Status::from_raw(status), text(category), text(message)));
    }
}

/// An FMU state of a [`Component`], as its fmi2 functions handed it out
/// (the FMU looks a state up among its own, it never follows the pointer
/// blindly).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct FmuState(pub fmi2FMUstate);

/// One instance of an FMU, with its logger's messages; freed on drop.
pub struct Component {
    pub fns: Functions,
    pub c: fmi2Component,
    /// Boxed: the logger's environment pointer must not move.
    pub messages: Box<Messages>,
    _callbacks: Box<fmi2CallbackFunctions>,
}

/// A new logger sink and the callbacks that write into it.
fn callbacks() -> (Box<Messages>, Box<fmi2CallbackFunctions>) {
    let messages: Box<Messages> = Box::new(Mutex::new(Vec::new()));
    let callbacks = Box::new(fmi2CallbackFunctions {
        logger: Some(variadic_logger(keep_message)),
        allocate_memory: Some(libc_calloc),
        free_memory: Some(libc_free),
        step_finished: None,
        component_environment: &*messages as *const Messages as *mut c_void,
    });
    (messages, callbacks)
}

/// fmi2Instantiate; `Err` with the logged messages when it returns NULL.
pub fn instantiate(
    fns: Functions,
    fmu_type: FmuType,
    guid: &str,
    resource_uri: &str,
) -> Result<Component, String> {
    let (messages, callbacks) = callbacks();
    let name = CString::new("fuzz").unwrap();
    let guid = CString::new(guid).map_err(|e| e.to_string())?;
    let uri = CString::new(resource_uri).map_err(|e| e.to_string())?;
    // SAFETY: every pointer is valid for the call; the callbacks and the
    // sink outlive the instance (both are kept in the Component).
    let c = unsafe {
        (fns.instantiate)(
            name.as_ptr(),
            fmu_type.raw(),
            guid.as_ptr(),
            uri.as_ptr(),
            &*callbacks,
            fmi2False,
            fmi2False,
        )
    };
    if c.is_null() {
        let m = messages.lock().map(|m| m.clone()).unwrap_or_default();
        check_no_fatal(&m, "fmi2Instantiate");
        return Err(m
            .iter()
            .map(|(_, _, t)| t.as_str())
            .collect::<Vec<_>>()
            .join("; "));
    }
    Ok(Component {
        fns,
        c,
        messages,
        _callbacks: callbacks,
    })
}

/// Panics (a finding) if a message says the FMU had a fatal error: a panic
/// contained at the C boundary is still a bug.
pub fn check_no_fatal(messages: &[(Status, String, String)], during: &str) {
    if let Some((_, cat, msg)) = messages.iter().find(|(s, _, _)| *s == Status::Fatal) {
        panic!("{during}: the FMU had a fatal error ({cat}): {msg}");
    }
}

impl Component {
    /// Panics on fmi2Fatal (with the messages), else the status.
    pub fn status(&self, raw: fmi2Status, during: &str) -> Status {
        let s = Status::from_raw(raw);
        let m = self.messages.lock().map(|m| m.clone()).unwrap_or_default();
        check_no_fatal(&m, during);
        if s == Status::Fatal {
            panic!("{during}: fmi2Fatal without a message");
        }
        s
    }

    /// Panics (a finding) unless `s` is fmi2OK: `what` went wrong, and the
    /// last message logged says how.
    pub fn assert_ok(&self, s: Status, what: &str) {
        assert_eq!(s, Status::Ok, "{what}: {}", self.last_message());
    }

    /// Forgets the messages logged so far.
    pub fn clear_messages(&self) {
        if let Ok(mut m) = self.messages.lock() {
            m.clear();
        }
    }

    /// The last message logged, for assertions on refusals.
    pub fn last_message(&self) -> String {
        self.messages
            .lock()
            .ok()
            .and_then(|m| m.last().map(|(_, _, t)| t.clone()))
            .unwrap_or_default()
    }

    /// fmi2Reset.
    pub fn reset(&self) -> Status {
        self.status(unsafe { (self.fns.reset)(self.c) }, "fmi2Reset")
    }

    /// fmi2SetupExperiment(start 0, no tolerance, no stop time),
    /// fmi2EnterInitializationMode, fmi2ExitInitializationMode.
    pub fn initialize(&self) -> Status {
        let f = &self.fns;
        let s = self.status(
            unsafe { (f.setup_experiment)(self.c, fmi2False, 0.0, 0.0, fmi2False, 0.0) },
            "fmi2SetupExperiment",
        );
        if s != Status::Ok {
            return s;
        }
        let s = self.status(
            unsafe { (f.enter_initialization_mode)(self.c) },
            "fmi2EnterInitializationMode",
        );
        if s != Status::Ok {
            return s;
        }
        self.status(
            unsafe { (f.exit_initialization_mode)(self.c) },
            "fmi2ExitInitializationMode",
        )
    }

    /// fmi2GetReal of one variable.
    pub fn get_real(&self, vr: u32) -> (Status, f64) {
        let mut v = 0.0;
        let s = unsafe { (self.fns.get_real)(self.c, &vr, 1, &mut v) };
        (self.status(s, "fmi2GetReal"), v)
    }

    /// fmi2SetReal of one variable.
    pub fn set_real(&self, vr: u32, v: f64) -> Status {
        let s = unsafe { (self.fns.set_real)(self.c, &vr, 1, &v) };
        self.status(s, "fmi2SetReal")
    }

    /// fmi2SetInteger of one variable.
    pub fn set_integer(&self, vr: u32, v: i32) -> Status {
        let s = unsafe { (self.fns.set_integer)(self.c, &vr, 1, &v) };
        self.status(s, "fmi2SetInteger")
    }

    /// fmi2SetBoolean of one variable.
    pub fn set_boolean(&self, vr: u32, v: bool) -> Status {
        let b = if v { fmi2True } else { fmi2False };
        let s = unsafe { (self.fns.set_boolean)(self.c, &vr, 1, &b) };
        self.status(s, "fmi2SetBoolean")
    }

    /// fmi2GetFMUstate into a new state.
    pub fn get_state(&self) -> (Status, FmuState) {
        let mut st: fmi2FMUstate = std::ptr::null_mut();
        let s = unsafe { (self.fns.get_fmu_state)(self.c, &mut st) };
        (self.status(s, "fmi2GetFMUstate"), FmuState(st))
    }

    /// fmi2SetFMUstate.
    pub fn set_state(&self, st: FmuState) -> Status {
        let s = unsafe { (self.fns.set_fmu_state)(self.c, st.0) };
        self.status(s, "fmi2SetFMUstate")
    }

    /// fmi2FreeFMUstate.
    pub fn free_state(&self, st: FmuState) -> Status {
        let mut p = st.0;
        let s = unsafe { (self.fns.free_fmu_state)(self.c, &mut p) };
        self.status(s, "fmi2FreeFMUstate")
    }

    /// fmi2SerializedFMUstateSize + fmi2SerializeFMUstate.
    pub fn serialize(&self, st: FmuState) -> Result<Vec<u8>, Status> {
        let st = st.0;
        let mut size = 0usize;
        let s = self.status(
            unsafe { (self.fns.serialized_size)(self.c, st, &mut size) },
            "fmi2SerializedFMUstateSize",
        );
        if s != Status::Ok {
            return Err(s);
        }
        let mut buf = vec![0u8; size];
        let s = self.status(
            unsafe { (self.fns.serialize)(self.c, st, buf.as_mut_ptr() as *mut fmi2Byte, size) },
            "fmi2SerializeFMUstate",
        );
        if s != Status::Ok {
            return Err(s);
        }
        Ok(buf)
    }

    /// fmi2DeSerializeFMUstate into a new state.
    pub fn deserialize(&self, data: &[u8]) -> (Status, FmuState) {
        let mut st: fmi2FMUstate = std::ptr::null_mut();
        let s = unsafe {
            (self.fns.deserialize)(
                self.c,
                data.as_ptr() as *const fmi2Byte,
                data.len(),
                &mut st,
            )
        };
        (self.status(s, "fmi2DeSerializeFMUstate"), FmuState(st))
    }

    /// fmi2DoStep.
    pub fn do_step(&self, t: f64, h: f64) -> Status {
        let s = unsafe { (self.fns.do_step)(self.c, t, h, fmi2True) };
        self.status(s, "fmi2DoStep")
    }

    /// fmi2GetRealStatus(fmi2LastSuccessfulTime).
    pub fn last_successful_time(&self) -> (Status, f64) {
        let mut t = 0.0;
        let s = unsafe { (self.fns.get_real_status)(self.c, fmi2LastSuccessfulTime, &mut t) };
        (self.status(s, "fmi2GetRealStatus"), t)
    }

    /// fmi2GetContinuousStates and fmi2GetDerivatives of `nx` states.
    pub fn states_and_derivatives(&self, nx: usize) -> Status {
        let mut x = vec![0.0; nx];
        let s = self.status(
            unsafe { (self.fns.get_continuous_states)(self.c, x.as_mut_ptr(), nx) },
            "fmi2GetContinuousStates",
        );
        if s != Status::Ok {
            return s;
        }
        self.status(
            unsafe { (self.fns.get_derivatives)(self.c, x.as_mut_ptr(), nx) },
            "fmi2GetDerivatives",
        )
    }
}

impl Drop for Component {
    fn drop(&mut self) {
        // SAFETY: `c` came from fmi2Instantiate and is freed once.
        unsafe { (self.fns.free_instance)(self.c) };
    }
}

/// A loaded FMU binary: its [`Functions`], the library kept open.
pub struct Loaded {
    pub fns: Functions,
    _lib: libloading::Library,
}

impl Loaded {
    /// Opens the shared library at `path` and resolves the functions, as
    /// a master does (the seed corpora are made this way, from the built
    /// archives).
    pub fn open(path: &std::path::Path) -> Result<Loaded, String> {
        // SAFETY: an FMU binary is trusted code by the nature of FMI; the
        // symbols are resolved with the header's types.
        unsafe {
            let lib =
                libloading::Library::new(path).map_err(|e| format!("{}: {e}", path.display()))?;
            macro_rules! sym {
                ($name:literal) => {
                    *lib.get($name)
                        .map_err(|e| format!("{}: {e}", path.display()))?
                };
            }
            let fns = Functions {
                instantiate: sym!(b"fmi2Instantiate"),
                free_instance: sym!(b"fmi2FreeInstance"),
                setup_experiment: sym!(b"fmi2SetupExperiment"),
                enter_initialization_mode: sym!(b"fmi2EnterInitializationMode"),
                exit_initialization_mode: sym!(b"fmi2ExitInitializationMode"),
                reset: sym!(b"fmi2Reset"),
                get_real: sym!(b"fmi2GetReal"),
                set_real: sym!(b"fmi2SetReal"),
                set_integer: sym!(b"fmi2SetInteger"),
                set_boolean: sym!(b"fmi2SetBoolean"),
                get_fmu_state: sym!(b"fmi2GetFMUstate"),
                set_fmu_state: sym!(b"fmi2SetFMUstate"),
                free_fmu_state: sym!(b"fmi2FreeFMUstate"),
                serialized_size: sym!(b"fmi2SerializedFMUstateSize"),
                serialize: sym!(b"fmi2SerializeFMUstate"),
                deserialize: sym!(b"fmi2DeSerializeFMUstate"),
                do_step: sym!(b"fmi2DoStep"),
                get_real_status: sym!(b"fmi2GetRealStatus"),
                get_derivatives: sym!(b"fmi2GetDerivatives"),
                get_continuous_states: sym!(b"fmi2GetContinuousStates"),
            };
            Ok(Loaded { fns, _lib: lib })
        }
    }
}
