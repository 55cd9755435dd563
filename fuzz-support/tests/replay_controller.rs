//! Replays the committed corpora and regressions of the controller's FMU-state
//! and resource-file targets through the controller adapter linked in process
//! (`fmu_controller`'s own fmi2 functions), under the allocation bound.

use fuzz_support::alloc_bound::BoundedAlloc;

#[global_allocator]
static ALLOC: BoundedAlloc = BoundedAlloc;

fuzz_support::adapter_replay_tests!(
    fmu_controller,
    Controller,
    fmu_state_controller,
    resource_controller
);
