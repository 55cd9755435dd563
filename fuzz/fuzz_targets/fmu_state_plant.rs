//! A serialized FMU state of a plant archive (one selector byte, then the state) through fmi2DeSerializeFMUstate and fmi2SetFMUstate (fuzz_support::state).
#![no_main]

fuzz_support::adapter_fuzz_target!(FmuState, fmu_plant, Plant);
