//! The logic of the project's fuzz targets, one function per input surface
//! a user or a master hands us, each driving the real entry point: FMU
//! states (fmi2DeSerializeFMUstate + fmi2SetFMUstate), the resource files
//! read at fmi2Instantiate, URDF robot files, SSP archives and their
//! `.ssd` / `.ssv` files, `modelDescription.xml`.
//!
//! The libFuzzer binaries in `fuzz/` (outside the workspace, built by
//! `cargo xtask fuzz`) call these functions; the tests of this crate
//! replay the committed corpora and every input that ever crashed through
//! the same functions on the stable toolchain ([`replay`]). A target
//! returns for an input that is refused with a message or accepted and
//! used; it panics on a finding.
//!
//! The FMU targets call the C functions of one adapter linked into the
//! binary ([`in_process!`]); each binary links one adapter, since all
//! three export the same names. This crate depends on none of them.

pub mod alloc_bound;
pub mod archives;
pub mod fmi;
pub mod readers;
pub mod resource;
pub mod seeds;
pub mod state;

use archives::Adapter;
use fmi::Functions;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

/// Every fuzz target: its name (the binary in `fuzz/fuzz_targets/`, the
/// folders `fuzz/corpus/<name>/` and `fuzz/regressions/<name>/`).
pub const TARGETS: [&str; 11] = [
    "fmu_state_plant",
    "fmu_state_controller",
    "fmu_state_sensors",
    "resource_plant",
    "resource_controller",
    "resource_sensors",
    "urdf",
    "ssp_archive",
    "ssd",
    "ssv",
    "model_description",
];

/// The two targets every adapter has: its serialized FMU states
/// ([`state`]) and its resource file ([`resource`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AdapterTarget {
    FmuState,
    Resource,
}

impl AdapterTarget {
    /// The target's name for `adapter`, one of [`TARGETS`].
    pub fn name(self, adapter: Adapter) -> String {
        let surface = match self {
            AdapterTarget::FmuState => "fmu_state",
            AdapterTarget::Resource => "resource",
        };
        format!("{surface}_{}", adapter.name())
    }

    /// Runs one input through `fns`, the fmi2 functions of `adapter`.
    pub fn run(self, fns: Functions, adapter: Adapter, data: &[u8]) {
        match self {
            AdapterTarget::FmuState => state::run(fns, adapter, data),
            AdapterTarget::Resource => resource::run(fns, adapter, data),
        }
    }

    /// Replays the committed inputs of the target through `fns`, with the
    /// checks of [`replay_checked`].
    pub fn replay(self, fns: Functions, adapter: Adapter) {
        replay_checked(&self.name(adapter), |d| self.run(fns, adapter, d));
    }
}

/// The libFuzzer entry point of an adapter's target:
/// `adapter_fuzz_target!(FmuState, fmu_controller, Controller)` runs each
/// input through [`AdapterTarget::FmuState`] with the fmi2 functions of the
/// adapter crate `fmu_controller` linked into the binary. The calling
/// crate depends on `libfuzzer-sys` (this one does not).
#[macro_export]
macro_rules! adapter_fuzz_target {
    ($target:ident, $krate:ident, $adapter:ident) => {
        ::libfuzzer_sys::fuzz_target!(|data: &[u8]| {
            $crate::AdapterTarget::$target.run(
                $crate::in_process!($krate),
                $crate::archives::Adapter::$adapter,
                data,
            );
        });
    };
}

/// The replay tests of an adapter's two targets, `$state_test` and
/// `$resource_test` (named as the targets), through the fmi2 functions of
/// the adapter crate `$krate` linked into the test binary.
#[macro_export]
macro_rules! adapter_replay_tests {
    ($krate:ident, $adapter:ident, $state_test:ident, $resource_test:ident) => {
        #[test]
        fn $state_test() {
            $crate::AdapterTarget::FmuState.replay(
                $crate::in_process!($krate),
                $crate::archives::Adapter::$adapter,
            );
        }

        #[test]
        fn $resource_test() {
            $crate::AdapterTarget::Resource.replay(
                $crate::in_process!($krate),
                $crate::archives::Adapter::$adapter,
            );
        }
    };
}

/// `fuzz/` of the workspace.
pub fn fuzz_dir() -> PathBuf {
    archives::workspace_root().join("fuzz")
}

/// The files of `fuzz/corpus/<target>/` and `fuzz/regressions/<target>/`,
/// sorted (the replay order is fixed).
pub fn replay_inputs(target: &str) -> Vec<PathBuf> {
    let mut files = Vec::new();
    for sub in ["corpus", "regressions"] {
        let dir = fuzz_dir().join(sub).join(target);
        if let Ok(rd) = std::fs::read_dir(&dir) {
            for e in rd.flatten() {
                let p = e.path();
                if p.is_file() && !is_note(&p) {
                    files.push(p);
                }
            }
        }
    }
    files.sort();
    files
}

/// A README beside the inputs is no input.
fn is_note(p: &Path) -> bool {
    p.file_name().is_some_and(|n| n == "README.md")
}

/// The longest one input may take in the replay: 1 s in an optimized
/// build, as libFuzzer's `-timeout=1` in the campaigns; 10 s in the debug
/// build of `cargo test` (unoptimized code is 10 to 30 times slower), a
/// guard against a hang rather than a measure.
pub const PER_INPUT_SECONDS: f64 = if cfg!(debug_assertions) { 10.0 } else { 1.0 };

/// What a replay of one target took.
#[derive(Debug, Clone)]
pub struct Replayed {
    pub inputs: usize,
    pub total: Duration,
    /// The slowest input and its time.
    pub slowest: Option<(PathBuf, Duration)>,
    /// The largest single allocation request (bytes) during the replay, as
    /// [`alloc_bound`] saw it (0 if the binary does not install it).
    pub largest_allocation: usize,
}

/// Runs `target` on every committed input of `name`, in a fixed order; a
/// panic names the input. Fails if there is no input at all (a corpus that
/// went missing is not a pass).
pub fn replay(name: &str, target: impl Fn(&[u8])) -> Replayed {
    let files = replay_inputs(name);
    assert!(
        !files.is_empty(),
        "no committed inputs for {name} under {}",
        fuzz_dir().display()
    );
    let started = Instant::now();
    let mut slowest: Option<(PathBuf, Duration)> = None;
    alloc_bound::reset_largest();
    for f in &files {
        let data = std::fs::read(f).unwrap_or_else(|e| panic!("{}: {e}", f.display()));
        let t0 = Instant::now();
        let r = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| target(&data)));
        let dt = t0.elapsed();
        if let Err(p) = r {
            let msg = p
                .downcast_ref::<String>()
                .cloned()
                .or_else(|| p.downcast_ref::<&str>().map(|s| s.to_string()))
                .unwrap_or_default();
            panic!("{name}: input {} fails: {msg}", f.display());
        }
        if slowest.as_ref().is_none_or(|(_, d)| dt > *d) {
            slowest = Some((f.clone(), dt));
        }
    }
    Replayed {
        inputs: files.len(),
        total: started.elapsed(),
        slowest,
        largest_allocation: alloc_bound::largest(),
    }
}

/// [`replay`] with the checks of the replay tests: every input runs to its
/// end, no single allocation went over [`alloc_bound::LIMIT`] (the test
/// binary installs [`alloc_bound::BoundedAlloc`]), no input took longer
/// than [`PER_INPUT_SECONDS`].
pub fn replay_checked(name: &str, target: impl Fn(&[u8])) {
    let r = replay(name, target);
    eprintln!(
        "{name}: {} inputs in {:?}, slowest {:?}, largest allocation {} bytes",
        r.inputs, r.total, r.slowest, r.largest_allocation
    );
    assert!(r.largest_allocation <= alloc_bound::LIMIT);
    let (file, t) = r.slowest.expect("at least one input");
    assert!(
        t.as_secs_f64() < PER_INPUT_SECONDS,
        "{}: {t:?}",
        file.display()
    );
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_adapter_target_is_a_target() {
        for adapter in [Adapter::Plant, Adapter::Controller, Adapter::Sensors] {
            for target in [AdapterTarget::FmuState, AdapterTarget::Resource] {
                let name = target.name(adapter);
                assert!(TARGETS.contains(&name.as_str()), "{name}");
            }
        }
    }
}
