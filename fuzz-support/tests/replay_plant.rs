//! Replays the committed corpora and regressions of the plant's FMU-state
//! and resource-file targets through the plant adapter linked in process
//! (`fmu_plant`'s own fmi2 functions), under the allocation bound.

use fuzz_support::alloc_bound::BoundedAlloc;

#[global_allocator]
static ALLOC: BoundedAlloc = BoundedAlloc;

fuzz_support::adapter_replay_tests!(fmu_plant, Plant, fmu_state_plant, resource_plant);
