//! Controller updates timed in episodes, and the measured states they are
//! driven with, for the benches of the control crate and of the runner.

use flexjoint_control::SineReference;
use std::time::{Duration, Instant};

/// A measured state near a tracked `q_d = sin(2t)` at time `t`, into `x`
/// (4n values: q, dq, qf, dqf): `q = q_d + 0.01 sin(3t + i)`,
/// `dq = dq_d + 0.03 cos(3t + i)`, the motor side 0.001 ahead. Returns
/// `(q_d, dq_d, ddq_d)` at `t`.
pub fn tracked_state(t: f64, x: &mut [f64]) -> (f64, f64, f64) {
    let n = x.len() / 4;
    let (qd, dqd, ddqd) = SineReference::default().eval(t);
    for i in 0..n {
        let p = 3.0 * t + i as f64;
        x[i] = qd + 0.01 * p.sin();
        x[n + i] = dqd + 0.03 * p.cos();
        x[2 * n + i] = x[i] + 0.001;
        x[3 * n + i] = x[n + i];
    }
    (qd, dqd, ddqd)
}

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

/// [`timed_in_episodes`] with each episode starting from a copy of `fresh`.
pub fn timed_from_fresh<C: Clone>(
    iters: u64,
    fresh: &C,
    ctl: &mut C,
    k: &mut usize,
    update: impl FnMut(&mut C, usize),
) -> Duration {
    timed_in_episodes(iters, ctl, k, |ctl| ctl.clone_from(fresh), update)
}
