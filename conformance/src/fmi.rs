//! The FMI 2.0 C API of one loaded FMU binary, as a master sees it:
//! `fmi2Functions.h` types and every function resolved from the `.so`.
//! Statuses stay plain integers: a value outside the enum is reported, not
//! undefined behaviour.

#![allow(non_snake_case)]

use crate::archive::{self, ModelDescription};
use libloading::Library;
use std::collections::HashMap;
use std::ffi::{c_char, c_int, c_uint, c_void};
use std::path::PathBuf;
use std::sync::{Mutex, OnceLock};

pub type Component = *mut c_void;
pub type FmuState = *mut c_void;
pub type Vr = c_uint;
pub type Status = c_int;
pub type Boolean = c_int;

pub const OK: Status = 0;
pub const WARNING: Status = 1;
pub const DISCARD: Status = 2;
pub const ERROR: Status = 3;
pub const FATAL: Status = 4;
pub const PENDING: Status = 5;

pub fn status_name(s: Status) -> &'static str {
    match s {
        OK => "fmi2OK",
        WARNING => "fmi2Warning",
        DISCARD => "fmi2Discard",
        ERROR => "fmi2Error",
        FATAL => "fmi2Fatal",
        PENDING => "fmi2Pending",
        _ => "(not an fmi2Status)",
    }
}

pub const DO_STEP_STATUS: c_int = 0;
pub const PENDING_STATUS: c_int = 1;
pub const LAST_SUCCESSFUL_TIME: c_int = 2;
pub const TERMINATED: c_int = 3;

/// `fmi2CallbackLogger`. The C type is variadic; the harness's logger
/// ignores the variadic part, which on x86_64 SysV (and aarch64) makes it
/// callable as a function of the five fixed arguments.
pub type Logger =
    unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char);

#[repr(C)]
pub struct CallbackFunctions {
    pub logger: Option<Logger>,
    pub allocate_memory: Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>,
    pub free_memory: Option<unsafe extern "C" fn(*mut c_void)>,
    pub step_finished: Option<unsafe extern "C" fn(*mut c_void, Status)>,
    pub component_environment: *mut c_void,
}

#[repr(C)]
#[derive(Debug, Default, Clone, Copy)]
pub struct EventInfo {
    pub new_discrete_states_needed: Boolean,
    pub terminate_simulation: Boolean,
    pub nominals_of_continuous_states_changed: Boolean,
    pub values_of_continuous_states_changed: Boolean,
    pub next_event_time_defined: Boolean,
    pub next_event_time: f64,
}

type C = Component;

/// Every fmi2 function, plus the layer's test hook.
#[derive(Clone, Copy)]
pub struct Api {
    pub fmi2GetTypesPlatform: unsafe extern "C" fn() -> *const c_char,
    pub fmi2GetVersion: unsafe extern "C" fn() -> *const c_char,
    pub fmi2SetDebugLogging:
        unsafe extern "C" fn(C, Boolean, usize, *const *const c_char) -> Status,
    pub fmi2Instantiate: unsafe extern "C" fn(
        *const c_char,
        c_int,
        *const c_char,
        *const c_char,
        *const CallbackFunctions,
        Boolean,
        Boolean,
    ) -> C,
    pub fmi2FreeInstance: unsafe extern "C" fn(C),
    pub fmi2SetupExperiment: unsafe extern "C" fn(C, Boolean, f64, f64, Boolean, f64) -> Status,
    pub fmi2EnterInitializationMode: unsafe extern "C" fn(C) -> Status,
    pub fmi2ExitInitializationMode: unsafe extern "C" fn(C) -> Status,
    pub fmi2Terminate: unsafe extern "C" fn(C) -> Status,
    pub fmi2Reset: unsafe extern "C" fn(C) -> Status,
    pub fmi2GetReal: unsafe extern "C" fn(C, *const Vr, usize, *mut f64) -> Status,
    pub fmi2GetInteger: unsafe extern "C" fn(C, *const Vr, usize, *mut c_int) -> Status,
    pub fmi2GetBoolean: unsafe extern "C" fn(C, *const Vr, usize, *mut Boolean) -> Status,
    pub fmi2GetString: unsafe extern "C" fn(C, *const Vr, usize, *mut *const c_char) -> Status,
    pub fmi2SetReal: unsafe extern "C" fn(C, *const Vr, usize, *const f64) -> Status,
    pub fmi2SetInteger: unsafe extern "C" fn(C, *const Vr, usize, *const c_int) -> Status,
    pub fmi2SetBoolean: unsafe extern "C" fn(C, *const Vr, usize, *const Boolean) -> Status,
    pub fmi2SetString: unsafe extern "C" fn(C, *const Vr, usize, *const *const c_char) -> Status,
    pub fmi2GetFMUstate: unsafe extern "C" fn(C, *mut FmuState) -> Status,
    pub fmi2SetFMUstate: unsafe extern "C" fn(C, FmuState) -> Status,
    pub fmi2FreeFMUstate: unsafe extern "C" fn(C, *mut FmuState) -> Status,
    pub fmi2SerializedFMUstateSize: unsafe extern "C" fn(C, FmuState, *mut usize) -> Status,
    pub fmi2SerializeFMUstate: unsafe extern "C" fn(C, FmuState, *mut c_char, usize) -> Status,
    pub fmi2DeSerializeFMUstate:
        unsafe extern "C" fn(C, *const c_char, usize, *mut FmuState) -> Status,
    pub fmi2GetDirectionalDerivative:
        unsafe extern "C" fn(C, *const Vr, usize, *const Vr, usize, *const f64, *mut f64) -> Status,
    pub fmi2EnterEventMode: unsafe extern "C" fn(C) -> Status,
    pub fmi2NewDiscreteStates: unsafe extern "C" fn(C, *mut EventInfo) -> Status,
    pub fmi2EnterContinuousTimeMode: unsafe extern "C" fn(C) -> Status,
    pub fmi2CompletedIntegratorStep:
        unsafe extern "C" fn(C, Boolean, *mut Boolean, *mut Boolean) -> Status,
    pub fmi2SetTime: unsafe extern "C" fn(C, f64) -> Status,
    pub fmi2SetContinuousStates: unsafe extern "C" fn(C, *const f64, usize) -> Status,
    pub fmi2GetDerivatives: unsafe extern "C" fn(C, *mut f64, usize) -> Status,
    pub fmi2GetEventIndicators: unsafe extern "C" fn(C, *mut f64, usize) -> Status,
    pub fmi2GetContinuousStates: unsafe extern "C" fn(C, *mut f64, usize) -> Status,
    pub fmi2GetNominalsOfContinuousStates: unsafe extern "C" fn(C, *mut f64, usize) -> Status,
    pub fmi2SetRealInputDerivatives:
        unsafe extern "C" fn(C, *const Vr, usize, *const c_int, *const f64) -> Status,
    pub fmi2GetRealOutputDerivatives:
        unsafe extern "C" fn(C, *const Vr, usize, *const c_int, *mut f64) -> Status,
    pub fmi2DoStep: unsafe extern "C" fn(C, f64, f64, Boolean) -> Status,
    pub fmi2CancelStep: unsafe extern "C" fn(C) -> Status,
    pub fmi2GetStatus: unsafe extern "C" fn(C, c_int, *mut Status) -> Status,
    pub fmi2GetRealStatus: unsafe extern "C" fn(C, c_int, *mut f64) -> Status,
    pub fmi2GetIntegerStatus: unsafe extern "C" fn(C, c_int, *mut c_int) -> Status,
    pub fmi2GetBooleanStatus: unsafe extern "C" fn(C, c_int, *mut Boolean) -> Status,
    pub fmi2GetStringStatus: unsafe extern "C" fn(C, c_int, *mut *const c_char) -> Status,
    /// Not FMI: `fmiexport_debug_inject_panic` (the next call of the named
    /// function panics inside the layer).
    pub inject_panic: unsafe extern "C" fn(C, *const c_char) -> c_int,
}

/// One FMU: its extracted archive, its description and its loaded binary.
/// Loaded once per process and never unloaded (unloading a Rust cdylib
/// while threads with thread-local destructors live is unsound).
pub struct Fmu {
    pub id: String,
    /// The extracted archive.
    pub dir: PathBuf,
    pub md: ModelDescription,
    pub api: Api,
    _lib: Library,
}

impl Fmu {
    pub fn resources(&self) -> PathBuf {
        self.dir.join("resources")
    }

    pub fn resource_uri(&self) -> String {
        archive::file_uri(&self.resources())
    }

    /// Extracts `target/fmu/<id>.fmu` into `dest` and loads its binary.
    pub fn load_into(id: &str, dest: &std::path::Path) -> Result<Fmu, String> {
        let path = archive::archive_path(id)?;
        archive::extract(&path, dest)?;
        let xml = std::fs::read_to_string(dest.join("modelDescription.xml"))
            .map_err(|e| format!("{id}: modelDescription.xml: {e}"))?;
        let md = ModelDescription::parse(&xml)?;
        let mi = md
            .co_simulation
            .clone()
            .or_else(|| md.model_exchange.clone())
            .ok_or_else(|| format!("{id}: neither ModelExchange nor CoSimulation"))?;
        let so = dest.join("binaries/linux64").join(format!("{mi}.so"));
        // SAFETY: loading the FMU binary runs no initialisers of concern
        // (a Rust cdylib); the symbols are checked by name and signature
        // as the header fmi2Functions.h declares them.
        unsafe {
            let lib = Library::new(&so).map_err(|e| format!("{}: {e}", so.display()))?;
            macro_rules! sym {
                ($name:ident) => {
                    *lib.get(concat!(stringify!($name), "\0").as_bytes())
                        .map_err(|e| format!("{id}: {}: {e}", stringify!($name)))?
                };
            }
            let api = Api {
                fmi2GetTypesPlatform: sym!(fmi2GetTypesPlatform),
                fmi2GetVersion: sym!(fmi2GetVersion),
                fmi2SetDebugLogging: sym!(fmi2SetDebugLogging),
                fmi2Instantiate: sym!(fmi2Instantiate),
                fmi2FreeInstance: sym!(fmi2FreeInstance),
                fmi2SetupExperiment: sym!(fmi2SetupExperiment),
                fmi2EnterInitializationMode: sym!(fmi2EnterInitializationMode),
                fmi2ExitInitializationMode: sym!(fmi2ExitInitializationMode),
                fmi2Terminate: sym!(fmi2Terminate),
                fmi2Reset: sym!(fmi2Reset),
                fmi2GetReal: sym!(fmi2GetReal),
                fmi2GetInteger: sym!(fmi2GetInteger),
                fmi2GetBoolean: sym!(fmi2GetBoolean),
                fmi2GetString: sym!(fmi2GetString),
                fmi2SetReal: sym!(fmi2SetReal),
                fmi2SetInteger: sym!(fmi2SetInteger),
                fmi2SetBoolean: sym!(fmi2SetBoolean),
                fmi2SetString: sym!(fmi2SetString),
                fmi2GetFMUstate: sym!(fmi2GetFMUstate),
                fmi2SetFMUstate: sym!(fmi2SetFMUstate),
                fmi2FreeFMUstate: sym!(fmi2FreeFMUstate),
                fmi2SerializedFMUstateSize: sym!(fmi2SerializedFMUstateSize),
                fmi2SerializeFMUstate: sym!(fmi2SerializeFMUstate),
                fmi2DeSerializeFMUstate: sym!(fmi2DeSerializeFMUstate),
                fmi2GetDirectionalDerivative: sym!(fmi2GetDirectionalDerivative),
                fmi2EnterEventMode: sym!(fmi2EnterEventMode),
                fmi2NewDiscreteStates: sym!(fmi2NewDiscreteStates),
                fmi2EnterContinuousTimeMode: sym!(fmi2EnterContinuousTimeMode),
                fmi2CompletedIntegratorStep: sym!(fmi2CompletedIntegratorStep),
                fmi2SetTime: sym!(fmi2SetTime),
                fmi2SetContinuousStates: sym!(fmi2SetContinuousStates),
                fmi2GetDerivatives: sym!(fmi2GetDerivatives),
                fmi2GetEventIndicators: sym!(fmi2GetEventIndicators),
                fmi2GetContinuousStates: sym!(fmi2GetContinuousStates),
                fmi2GetNominalsOfContinuousStates: sym!(fmi2GetNominalsOfContinuousStates),
                fmi2SetRealInputDerivatives: sym!(fmi2SetRealInputDerivatives),
                fmi2GetRealOutputDerivatives: sym!(fmi2GetRealOutputDerivatives),
                fmi2DoStep: sym!(fmi2DoStep),
                fmi2CancelStep: sym!(fmi2CancelStep),
                fmi2GetStatus: sym!(fmi2GetStatus),
                fmi2GetRealStatus: sym!(fmi2GetRealStatus),
                fmi2GetIntegerStatus: sym!(fmi2GetIntegerStatus),
                fmi2GetBooleanStatus: sym!(fmi2GetBooleanStatus),
                fmi2GetStringStatus: sym!(fmi2GetStringStatus),
                inject_panic: sym!(fmiexport_debug_inject_panic),
            };
            Ok(Fmu {
                id: id.to_string(),
                dir: dest.to_path_buf(),
                md,
                api,
                _lib: lib,
            })
        }
    }

    /// The FMU `id`, extracted and loaded once per process under
    /// `target/conformance/<test binary>/<id>`.
    pub fn get(id: &str) -> &'static Fmu {
        static LOADED: OnceLock<Mutex<HashMap<String, &'static Fmu>>> = OnceLock::new();
        let map = LOADED.get_or_init(Default::default);
        let mut map = map.lock().unwrap_or_else(|e| e.into_inner());
        if let Some(f) = map.get(id) {
            return f;
        }
        let dest = archive::work_dir().join(process_tag()).join(id);
        let fmu = Fmu::load_into(id, &dest).unwrap_or_else(|e| panic!("{e}"));
        let fmu: &'static Fmu = Box::leak(Box::new(fmu));
        map.insert(id.to_string(), fmu);
        fmu
    }

    pub fn has_me(&self) -> bool {
        self.md.model_exchange.is_some()
    }

    pub fn has_cs(&self) -> bool {
        self.md.co_simulation.is_some()
    }
}

/// The running executable's name without cargo's hash suffix (a test
/// binary's name), so that test binaries do not extract over each other
/// and rebuilt ones reuse their folder.
fn process_tag() -> String {
    let stem = std::env::current_exe()
        .ok()
        .and_then(|p| p.file_stem().map(|s| s.to_string_lossy().into_owned()))
        .unwrap_or_else(|| format!("pid{}", std::process::id()));
    match stem.rsplit_once('-') {
        Some((name, hash)) if hash.len() == 16 && hash.bytes().all(|b| b.is_ascii_hexdigit()) => {
            name.to_string()
        }
        _ => stem,
    }
}
