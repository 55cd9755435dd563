//! The C side of FMI 2.0, declared once for the whole workspace: the types
//! of `fmi2TypesPlatform.h` and `fmi2FunctionTypes.h` (Co-Simulation and
//! Model Exchange), the function types a master resolves from a binary and
//! an exporter's functions must have, and the few helpers every side needs
//! (a typed status, a Rust-defined logger passed as the variadic
//! `fmi2CallbackLogger`, libc's allocator as the memory callbacks).
//!
//! No dependency, no build script: the export layer (`fmi-export`), the
//! native master (`flexjoint-cosim`) and the conformance harness use it
//! without pulling in each other's machinery. (`fmi-sys` of the rust-fmi
//! family generates the same declarations with bindgen, which needs a
//! system libclang at build time; this crate is written by hand from the
//! headers instead.)
//!
//! Names follow the headers; struct fields are the headers' names in
//! snake case.

#![allow(non_camel_case_types, non_upper_case_globals)]

use std::ffi::{c_char, c_int, c_uint, c_void, CStr};

// ---- fmi2TypesPlatform.h ----------------------------------------------------

pub type fmi2Component = *mut c_void;
pub type fmi2ComponentEnvironment = *mut c_void;
pub type fmi2FMUstate = *mut c_void;
pub type fmi2ValueReference = c_uint;
pub type fmi2Real = f64;
pub type fmi2Integer = c_int;
pub type fmi2Boolean = c_int;
pub type fmi2Char = c_char;
pub type fmi2String = *const fmi2Char;
pub type fmi2Byte = c_char;

pub const fmi2True: fmi2Boolean = 1;
pub const fmi2False: fmi2Boolean = 0;

/// `fmi2TypesPlatform` of the default platform.
pub const fmi2TypesPlatform: &std::ffi::CStr = c"default";
/// `fmi2Version`.
pub const fmi2Version: &std::ffi::CStr = c"2.0";

// ---- fmi2FunctionTypes.h: enums ---------------------------------------------

/// `fmi2Status` as it crosses the boundary: a C enum is an `int`, and a
/// master must not assume the value is one of the six (a foreign binary
/// may return anything), so the raw type is the integer; [`Status`] is the
/// checked view.
pub type fmi2Status = c_int;
pub const fmi2OK: fmi2Status = 0;
pub const fmi2Warning: fmi2Status = 1;
pub const fmi2Discard: fmi2Status = 2;
pub const fmi2Error: fmi2Status = 3;
pub const fmi2Fatal: fmi2Status = 4;
pub const fmi2Pending: fmi2Status = 5;

/// `fmi2Type`.
pub type fmi2Type = c_int;
pub const fmi2ModelExchange: fmi2Type = 0;
pub const fmi2CoSimulation: fmi2Type = 1;

/// `fmi2StatusKind`.
pub type fmi2StatusKind = c_int;
pub const fmi2DoStepStatus: fmi2StatusKind = 0;
pub const fmi2PendingStatus: fmi2StatusKind = 1;
pub const fmi2LastSuccessfulTime: fmi2StatusKind = 2;
pub const fmi2Terminated: fmi2StatusKind = 3;

/// `fmi2Status` as a Rust enum, ordered by severity.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Status {
    Ok = 0,
    Warning = 1,
    Discard = 2,
    Error = 3,
    Fatal = 4,
    Pending = 5,
}

impl Status {
    /// The status of a raw value; a value outside the enum counts as
    /// fmi2Fatal (the binary's state is unknown).
    pub fn from_raw(s: fmi2Status) -> Status {
        match s {
            fmi2OK => Status::Ok,
            fmi2Warning => Status::Warning,
            fmi2Discard => Status::Discard,
            fmi2Error => Status::Error,
            fmi2Pending => Status::Pending,
            _ => Status::Fatal,
        }
    }

    /// The value passed across the boundary.
    pub fn raw(self) -> fmi2Status {
        self as fmi2Status
    }

    /// fmi2OK or fmi2Warning.
    pub fn is_ok(self) -> bool {
        self <= Status::Warning
    }
}

/// `fmi2Type` as a Rust enum.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FmuType {
    ModelExchange,
    CoSimulation,
}

impl FmuType {
    /// `None` for a value that is neither interface.
    pub fn from_raw(t: fmi2Type) -> Option<FmuType> {
        match t {
            fmi2ModelExchange => Some(FmuType::ModelExchange),
            fmi2CoSimulation => Some(FmuType::CoSimulation),
            _ => None,
        }
    }

    pub fn raw(self) -> fmi2Type {
        match self {
            FmuType::ModelExchange => fmi2ModelExchange,
            FmuType::CoSimulation => fmi2CoSimulation,
        }
    }
}

// ---- fmi2FunctionTypes.h: callbacks -----------------------------------------

/// `fmi2CallbackLogger`: printf-style, variadic.
pub type fmi2CallbackLogger = unsafe extern "C" fn(
    fmi2ComponentEnvironment,
    fmi2String,
    fmi2Status,
    fmi2String,
    fmi2String,
    ...
);
pub type fmi2CallbackAllocateMemory = unsafe extern "C" fn(usize, usize) -> *mut c_void;
pub type fmi2CallbackFreeMemory = unsafe extern "C" fn(*mut c_void);
pub type fmi2StepFinished = unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2Status);

/// `fmi2CallbackFunctions`.
#[repr(C)]
pub struct fmi2CallbackFunctions {
    pub logger: Option<fmi2CallbackLogger>,
    pub allocate_memory: Option<fmi2CallbackAllocateMemory>,
    pub free_memory: Option<fmi2CallbackFreeMemory>,
    pub step_finished: Option<fmi2StepFinished>,
    pub component_environment: fmi2ComponentEnvironment,
}

/// `fmi2EventInfo`.
#[repr(C)]
#[derive(Debug, Default, Clone, Copy)]
pub struct fmi2EventInfo {
    pub new_discrete_states_needed: fmi2Boolean,
    pub terminate_simulation: fmi2Boolean,
    pub nominals_of_continuous_states_changed: fmi2Boolean,
    pub values_of_continuous_states_changed: fmi2Boolean,
    pub next_event_time_defined: fmi2Boolean,
    pub next_event_time: fmi2Real,
}

/// A logger a master can define in stable Rust: `fmi2CallbackLogger`
/// without the variadic part.
pub type FixedArgumentLogger =
    unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String);

/// `f` as the variadic `fmi2CallbackLogger` of the callbacks.
///
/// Stable Rust cannot define a variadic function. On the targets this
/// compiles for (x86-64 System V and Windows, AArch64 AAPCS64 and Apple) the
/// fixed arguments of a variadic call are passed exactly as the arguments
/// of a call to the same function without the `...` (the x86-64 System V
/// caller only sets `%al` in addition, which a non-variadic callee
/// ignores), so a callee that never reads variadic arguments may be called
/// through the variadic type. The loggers of this workspace never read
/// them: the project's FMUs escape every '%' of a message, and a foreign
/// FMU's arguments are simply not shown.
pub fn variadic_logger(f: FixedArgumentLogger) -> fmi2CallbackLogger {
    #[cfg(not(any(target_arch = "x86_64", target_arch = "aarch64")))]
    compile_error!("fmi2-sys: the fixed-argument logger is argued for x86-64 and AArch64 only");
    // SAFETY: same size (function pointers); calling convention argued above.
    unsafe { std::mem::transmute::<FixedArgumentLogger, fmi2CallbackLogger>(f) }
}

/// A string argument of a [`FixedArgumentLogger`] call (the instance name,
/// the category, the message): its text, invalid UTF-8 replaced; `None`
/// for NULL.
///
/// # Safety
/// `p` is NULL or a NUL-terminated string valid for the call.
pub unsafe fn logged_text(p: fmi2String) -> Option<String> {
    if p.is_null() {
        None
    } else {
        Some(CStr::from_ptr(p).to_string_lossy().into_owned())
    }
}

extern "C" {
    fn calloc(n: usize, size: usize) -> *mut c_void;
    fn free(p: *mut c_void);
}

/// libc's `calloc`, as `fmi2CallbackAllocateMemory`.
///
/// # Safety
/// As `calloc`.
pub unsafe extern "C" fn libc_calloc(n: usize, size: usize) -> *mut c_void {
    calloc(n, size)
}

/// libc's `free`, as `fmi2CallbackFreeMemory`.
///
/// # Safety
/// As `free`: NULL or a pointer from [`libc_calloc`], freed once.
pub unsafe extern "C" fn libc_free(p: *mut c_void) {
    free(p)
}

/// The `file://` URI of a local absolute path, as a master hands
/// `fmuResourceLocation` to fmi2Instantiate: every byte but the unreserved
/// ones (ASCII letters and digits, `/-._~`) percent-encoded.
pub fn file_uri(path: &std::path::Path) -> String {
    let mut s = String::from("file://");
    for b in path.to_string_lossy().bytes() {
        if b.is_ascii_alphanumeric() || b"/-._~".contains(&b) {
            s.push(b as char);
        } else {
            s.push_str(&format!("%{b:02X}"));
        }
    }
    s
}

// ---- fmi2FunctionTypes.h: the functions -------------------------------------

type C = fmi2Component;
type Vr = fmi2ValueReference;

/// Calls the macro `$m` (a path) with the list of every fmi2 function of
/// FMI 2.0 as `Name: Type,` (the names a binary exports), so that a master
/// builds its table of function pointers, and an exporter checks its
/// functions, from one list.
#[macro_export]
macro_rules! for_each_fmi2_function {
    ($($m:tt)+) => {
        $($m)+! {
            fmi2GetTypesPlatform: fmi2GetTypesPlatformTYPE,
            fmi2GetVersion: fmi2GetVersionTYPE,
            fmi2SetDebugLogging: fmi2SetDebugLoggingTYPE,
            fmi2Instantiate: fmi2InstantiateTYPE,
            fmi2FreeInstance: fmi2FreeInstanceTYPE,
            fmi2SetupExperiment: fmi2SetupExperimentTYPE,
            fmi2EnterInitializationMode: fmi2EnterInitializationModeTYPE,
            fmi2ExitInitializationMode: fmi2ExitInitializationModeTYPE,
            fmi2Terminate: fmi2TerminateTYPE,
            fmi2Reset: fmi2ResetTYPE,
            fmi2GetReal: fmi2GetRealTYPE,
            fmi2GetInteger: fmi2GetIntegerTYPE,
            fmi2GetBoolean: fmi2GetBooleanTYPE,
            fmi2GetString: fmi2GetStringTYPE,
            fmi2SetReal: fmi2SetRealTYPE,
            fmi2SetInteger: fmi2SetIntegerTYPE,
            fmi2SetBoolean: fmi2SetBooleanTYPE,
            fmi2SetString: fmi2SetStringTYPE,
            fmi2GetFMUstate: fmi2GetFMUstateTYPE,
            fmi2SetFMUstate: fmi2SetFMUstateTYPE,
            fmi2FreeFMUstate: fmi2FreeFMUstateTYPE,
            fmi2SerializedFMUstateSize: fmi2SerializedFMUstateSizeTYPE,
            fmi2SerializeFMUstate: fmi2SerializeFMUstateTYPE,
            fmi2DeSerializeFMUstate: fmi2DeSerializeFMUstateTYPE,
            fmi2GetDirectionalDerivative: fmi2GetDirectionalDerivativeTYPE,
            fmi2EnterEventMode: fmi2EnterEventModeTYPE,
            fmi2NewDiscreteStates: fmi2NewDiscreteStatesTYPE,
            fmi2EnterContinuousTimeMode: fmi2EnterContinuousTimeModeTYPE,
            fmi2CompletedIntegratorStep: fmi2CompletedIntegratorStepTYPE,
            fmi2SetTime: fmi2SetTimeTYPE,
            fmi2SetContinuousStates: fmi2SetContinuousStatesTYPE,
            fmi2GetDerivatives: fmi2GetDerivativesTYPE,
            fmi2GetEventIndicators: fmi2GetEventIndicatorsTYPE,
            fmi2GetContinuousStates: fmi2GetContinuousStatesTYPE,
            fmi2GetNominalsOfContinuousStates: fmi2GetNominalsOfContinuousStatesTYPE,
            fmi2SetRealInputDerivatives: fmi2SetRealInputDerivativesTYPE,
            fmi2GetRealOutputDerivatives: fmi2GetRealOutputDerivativesTYPE,
            fmi2DoStep: fmi2DoStepTYPE,
            fmi2CancelStep: fmi2CancelStepTYPE,
            fmi2GetStatus: fmi2GetStatusTYPE,
            fmi2GetRealStatus: fmi2GetRealStatusTYPE,
            fmi2GetIntegerStatus: fmi2GetIntegerStatusTYPE,
            fmi2GetBooleanStatus: fmi2GetBooleanStatusTYPE,
            fmi2GetStringStatus: fmi2GetStringStatusTYPE,
        }
    };
}

/// For [`for_each_fmi2_function!`]: asserts at compile time that the
/// functions of these names in scope have the header's types.
#[macro_export]
macro_rules! assert_fmi2_function_types {
    ($($name:ident: $ty:ident,)*) => {
        $(const _: $crate::$ty = $name;)*
    };
}

// Common functions.
pub type fmi2GetTypesPlatformTYPE = unsafe extern "C" fn() -> *const c_char;
pub type fmi2GetVersionTYPE = unsafe extern "C" fn() -> *const c_char;
pub type fmi2SetDebugLoggingTYPE =
    unsafe extern "C" fn(C, fmi2Boolean, usize, *const fmi2String) -> fmi2Status;
pub type fmi2InstantiateTYPE = unsafe extern "C" fn(
    fmi2String,
    fmi2Type,
    fmi2String,
    fmi2String,
    *const fmi2CallbackFunctions,
    fmi2Boolean,
    fmi2Boolean,
) -> C;
pub type fmi2FreeInstanceTYPE = unsafe extern "C" fn(C);
pub type fmi2SetupExperimentTYPE =
    unsafe extern "C" fn(C, fmi2Boolean, fmi2Real, fmi2Real, fmi2Boolean, fmi2Real) -> fmi2Status;
pub type fmi2EnterInitializationModeTYPE = unsafe extern "C" fn(C) -> fmi2Status;
pub type fmi2ExitInitializationModeTYPE = unsafe extern "C" fn(C) -> fmi2Status;
pub type fmi2TerminateTYPE = unsafe extern "C" fn(C) -> fmi2Status;
pub type fmi2ResetTYPE = unsafe extern "C" fn(C) -> fmi2Status;
pub type fmi2GetRealTYPE = unsafe extern "C" fn(C, *const Vr, usize, *mut fmi2Real) -> fmi2Status;
pub type fmi2GetIntegerTYPE =
    unsafe extern "C" fn(C, *const Vr, usize, *mut fmi2Integer) -> fmi2Status;
pub type fmi2GetBooleanTYPE =
    unsafe extern "C" fn(C, *const Vr, usize, *mut fmi2Boolean) -> fmi2Status;
pub type fmi2GetStringTYPE =
    unsafe extern "C" fn(C, *const Vr, usize, *mut fmi2String) -> fmi2Status;
pub type fmi2SetRealTYPE = unsafe extern "C" fn(C, *const Vr, usize, *const fmi2Real) -> fmi2Status;
pub type fmi2SetIntegerTYPE =
    unsafe extern "C" fn(C, *const Vr, usize, *const fmi2Integer) -> fmi2Status;
pub type fmi2SetBooleanTYPE =
    unsafe extern "C" fn(C, *const Vr, usize, *const fmi2Boolean) -> fmi2Status;
pub type fmi2SetStringTYPE =
    unsafe extern "C" fn(C, *const Vr, usize, *const fmi2String) -> fmi2Status;
pub type fmi2GetFMUstateTYPE = unsafe extern "C" fn(C, *mut fmi2FMUstate) -> fmi2Status;
pub type fmi2SetFMUstateTYPE = unsafe extern "C" fn(C, fmi2FMUstate) -> fmi2Status;
pub type fmi2FreeFMUstateTYPE = unsafe extern "C" fn(C, *mut fmi2FMUstate) -> fmi2Status;
pub type fmi2SerializedFMUstateSizeTYPE =
    unsafe extern "C" fn(C, fmi2FMUstate, *mut usize) -> fmi2Status;
pub type fmi2SerializeFMUstateTYPE =
    unsafe extern "C" fn(C, fmi2FMUstate, *mut fmi2Byte, usize) -> fmi2Status;
pub type fmi2DeSerializeFMUstateTYPE =
    unsafe extern "C" fn(C, *const fmi2Byte, usize, *mut fmi2FMUstate) -> fmi2Status;
/// (c, vUnknown_ref, nUnknown, vKnown_ref, nKnown, dvKnown, dvUnknown).
pub type fmi2GetDirectionalDerivativeTYPE = unsafe extern "C" fn(
    C,
    *const Vr,
    usize,
    *const Vr,
    usize,
    *const fmi2Real,
    *mut fmi2Real,
) -> fmi2Status;

// Model Exchange.
pub type fmi2EnterEventModeTYPE = unsafe extern "C" fn(C) -> fmi2Status;
pub type fmi2NewDiscreteStatesTYPE = unsafe extern "C" fn(C, *mut fmi2EventInfo) -> fmi2Status;
pub type fmi2EnterContinuousTimeModeTYPE = unsafe extern "C" fn(C) -> fmi2Status;
pub type fmi2CompletedIntegratorStepTYPE =
    unsafe extern "C" fn(C, fmi2Boolean, *mut fmi2Boolean, *mut fmi2Boolean) -> fmi2Status;
pub type fmi2SetTimeTYPE = unsafe extern "C" fn(C, fmi2Real) -> fmi2Status;
pub type fmi2SetContinuousStatesTYPE =
    unsafe extern "C" fn(C, *const fmi2Real, usize) -> fmi2Status;
pub type fmi2GetDerivativesTYPE = unsafe extern "C" fn(C, *mut fmi2Real, usize) -> fmi2Status;
pub type fmi2GetEventIndicatorsTYPE = unsafe extern "C" fn(C, *mut fmi2Real, usize) -> fmi2Status;
pub type fmi2GetContinuousStatesTYPE = unsafe extern "C" fn(C, *mut fmi2Real, usize) -> fmi2Status;
pub type fmi2GetNominalsOfContinuousStatesTYPE =
    unsafe extern "C" fn(C, *mut fmi2Real, usize) -> fmi2Status;

// Co-Simulation.
pub type fmi2SetRealInputDerivativesTYPE =
    unsafe extern "C" fn(C, *const Vr, usize, *const fmi2Integer, *const fmi2Real) -> fmi2Status;
pub type fmi2GetRealOutputDerivativesTYPE =
    unsafe extern "C" fn(C, *const Vr, usize, *const fmi2Integer, *mut fmi2Real) -> fmi2Status;
pub type fmi2DoStepTYPE = unsafe extern "C" fn(C, fmi2Real, fmi2Real, fmi2Boolean) -> fmi2Status;
pub type fmi2CancelStepTYPE = unsafe extern "C" fn(C) -> fmi2Status;
pub type fmi2GetStatusTYPE = unsafe extern "C" fn(C, fmi2StatusKind, *mut fmi2Status) -> fmi2Status;
pub type fmi2GetRealStatusTYPE =
    unsafe extern "C" fn(C, fmi2StatusKind, *mut fmi2Real) -> fmi2Status;
pub type fmi2GetIntegerStatusTYPE =
    unsafe extern "C" fn(C, fmi2StatusKind, *mut fmi2Integer) -> fmi2Status;
pub type fmi2GetBooleanStatusTYPE =
    unsafe extern "C" fn(C, fmi2StatusKind, *mut fmi2Boolean) -> fmi2Status;
pub type fmi2GetStringStatusTYPE =
    unsafe extern "C" fn(C, fmi2StatusKind, *mut fmi2String) -> fmi2Status;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn file_uri_percent_encodes_all_but_the_unreserved_bytes() {
        let path = std::path::Path::new("/tmp/a b/%/Ü-._~");
        assert_eq!(file_uri(path), "file:///tmp/a%20b/%25/%C3%9C-._~");
    }

    #[test]
    fn status_round_trips_and_unknown_values_are_fatal() {
        for s in [
            Status::Ok,
            Status::Warning,
            Status::Discard,
            Status::Error,
            Status::Fatal,
            Status::Pending,
        ] {
            assert_eq!(Status::from_raw(s.raw()), s);
        }
        assert_eq!(Status::from_raw(6), Status::Fatal);
        assert_eq!(Status::from_raw(-1), Status::Fatal);
        assert!(Status::Warning.is_ok() && !Status::Discard.is_ok());
        assert_eq!(FmuType::from_raw(2), None);
        assert_eq!(FmuType::from_raw(1), Some(FmuType::CoSimulation));
    }

    /// The layout of the structs as the C headers give it on LP64.
    #[test]
    fn struct_layout_matches_the_headers() {
        assert_eq!(std::mem::size_of::<fmi2CallbackFunctions>(), 5 * 8);
        assert_eq!(std::mem::size_of::<fmi2EventInfo>(), 5 * 4 + 4 + 8);
        assert_eq!(std::mem::offset_of!(fmi2EventInfo, next_event_time), 24);
    }
}
