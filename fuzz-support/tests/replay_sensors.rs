//! Replays the committed corpora and regressions of the sensors's FMU-state
//! and resource-file targets through the sensors adapter linked in process
//! (`fmu_sensors`'s own fmi2 functions), under the allocation bound.

use fuzz_support::alloc_bound::BoundedAlloc;

#[global_allocator]
static ALLOC: BoundedAlloc = BoundedAlloc;

fuzz_support::adapter_replay_tests!(fmu_sensors, Sensors, fmu_state_sensors, resource_sensors);
