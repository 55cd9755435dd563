//! Controller updates timed in episodes, written once for the benches of
//! the control crate and of the runner and included by path
//! (`#[path = ".../bench-support/episodes.rs"]`).

use std::time::{Duration, Instant};

/// The controller is rebuilt every this many updates (10 s of the paper's
/// run at 1e-4 s), outside the timing, so that long benchmark runs stay in
/// the regime of a real run.
pub const EPISODE: usize = 100_000;

/// Times `iters` calls of `update(ctl, j)` (j counts the updates of the
/// episode) and returns the time spent in them only. `k` is how far the
/// current episode is, kept between calls; when an episode is full,
/// `restart(ctl)` runs untimed and a new one begins.
pub fn timed_in_episodes<C>(
    iters: u64,
    ctl: &mut C,
    k: &mut usize,
    mut restart: impl FnMut(&mut C),
    mut update: impl FnMut(&mut C, usize),
) -> Duration {
    let mut total = Duration::ZERO;
    let mut left = iters as usize;
    while left > 0 {
        if *k >= EPISODE {
            restart(ctl);
            *k = 0;
        }
        let batch = left.min(EPISODE - *k);
        let start = Instant::now();
        for j in *k..*k + batch {
            update(ctl, j);
        }
        total += start.elapsed();
        *k += batch;
        left -= batch;
    }
    total
}
