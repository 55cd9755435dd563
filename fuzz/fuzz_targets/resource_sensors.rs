//! The sensors's resource file as read by fmi2Instantiate (fuzz_support::resource).
#![no_main]

fuzz_support::adapter_fuzz_target!(Resource, fmu_sensors, Sensors);
