//! A serialized FMU state of a controller archive (one selector byte, then the state) through fmi2DeSerializeFMUstate and fmi2SetFMUstate (fuzz_support::state).
#![no_main]

fuzz_support::adapter_fuzz_target!(FmuState, fmu_controller, Controller);
