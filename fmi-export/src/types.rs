//! The C types the layer speaks: those of `fmi2-sys` (the workspace's one
//! declaration of `fmi2TypesPlatform.h` and `fmi2FunctionTypes.h`), under
//! the short names the layer's code uses.

pub use fmi2_sys::*;

pub type CallbackFunctions = fmi2CallbackFunctions;
pub type EventInfo = fmi2EventInfo;
pub type Logger = fmi2CallbackLogger;
