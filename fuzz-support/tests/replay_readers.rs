//! Replays the committed corpora and regressions of the reader targets
//! (URDF, SSP archive, .ssd, .ssv, modelDescription.xml) under the
//! allocation bound.

use fuzz_support::alloc_bound::BoundedAlloc;
use fuzz_support::{readers, replay_checked};

#[global_allocator]
static ALLOC: BoundedAlloc = BoundedAlloc;

/// One replay test per reader target, named as the target and its
/// function in [`readers`].
macro_rules! reader_replay_tests {
    ($($target:ident),+) => {$(
        #[test]
        fn $target() {
            replay_checked(stringify!($target), readers::$target);
        }
    )+};
}

reader_replay_tests!(urdf, ssp_archive, ssd, ssv, model_description);
