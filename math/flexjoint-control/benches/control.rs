//! Controller cost: one recurrent-network iteration (forward pass +
//! Jacobian-transpose product + weight update + commit) and one full
//! controller update (`RnnDsc::output` + `advance`, what one fmi2DoStep of
//! the controller FMU does) for n = 1, 2, 7 joints and 10, 32 hidden neurons;
//! the singular-perturbation RNN-DSC (n = 1, 7), the composite and the
//! velocity estimator (n = 1); the start plan of one joint (what a
//! controller with `start_shaping` solves at its first step, per joint).
//!
//!   cargo bench -p flexjoint-control        (FLEXJOINT_BENCH_QUICK=1: shorter)

use test_support::criterion_config;
use test_support::episodes;

use criterion::{black_box, criterion_group, criterion_main, BenchmarkId, Criterion};
use criterion_config::config;
use episodes::{timed_from_fresh, tracked_state};
use flexjoint_control::{
    CompositeController, CompositeParams, ControllerInputs, InitScales, RecurrentNet, RnnDsc,
    RnnDscParams, SineReference, SlowLaw, SlowModel, SpPlant, SpRnnDsc, SpRnnDscParams, SplitMix64,
    StartPlan, VelocityEstimator,
};
use std::time::Duration;

const H: f64 = 1e-4;
/// Distinct input rows replayed (cyclically).
const ROWS: usize = 10_000;

/// Measured-state and reference rows near a tracked sin(2t): q = q_d +
/// 0.01 sin(3t + i), motor side slightly ahead; `7n` values per row in the
/// order q, dq, qf, dqf, q_d, dq_d, ddq_d.
fn rows(n: usize) -> Vec<f64> {
    let mut v = Vec::with_capacity(ROWS * 7 * n);
    for k in 0..ROWS {
        let t = k as f64 * H;
        let mut row = vec![0.0; 7 * n];
        let (qd, dqd, ddqd) = tracked_state(t, &mut row[..4 * n]);
        for i in 0..n {
            row[4 * n + i] = qd;
            row[5 * n + i] = dqd;
            row[6 * n + i] = ddqd;
        }
        v.extend_from_slice(&row);
    }
    v
}

fn inputs(row: &[f64], n: usize, t: f64) -> ControllerInputs<'_> {
    ControllerInputs::from_stacked(t, row, n)
}

/// `iters` controller updates driven by the replayed rows; returns the
/// time spent in the updates only.
fn updates(
    iters: u64,
    n: usize,
    data: &[f64],
    fresh: &RnnDsc,
    ctl: &mut RnnDsc,
    k: &mut usize,
) -> Duration {
    let mut u = vec![0.0; n];
    let total = timed_from_fresh(iters, fresh, ctl, k, |ctl, j| {
        let r = (j % ROWS) * 7 * n;
        let inp = inputs(&data[r..r + 7 * n], n, j as f64 * H);
        ctl.output(black_box(&inp), &mut u).unwrap();
        ctl.advance(H).unwrap();
    });
    black_box(&u);
    total
}

fn control(c: &mut Criterion) {
    // One network iteration, both shapes of the controller's networks:
    // net1 has 3n inputs, net2 5n, both n outputs.
    let mut g = c.benchmark_group("rnn_iteration");
    for n in [1usize, 2, 7] {
        for hidden in [10usize, 32] {
            for (label, n_in) in [("net1", 3 * n), ("net2", 5 * n)] {
                let mut net = RecurrentNet::new(n_in, hidden, n);
                net.init_random(&mut SplitMix64::new(1), InitScales::uniform(0.1));
                let rate = vec![500.0; net.n_params()];
                let mut next = vec![0.0; net.n_params()];
                let chi: Vec<f64> = (0..n_in).map(|i| 0.1 * i as f64 - 0.3).collect();
                let s: Vec<f64> = (0..n).map(|i| 0.01 * (i as f64 + 1.0)).collect();
                let mut y = vec![0.0; n];
                let id = BenchmarkId::new(label, format!("n{n}_h{hidden}"));
                g.bench_function(id, |b| {
                    b.iter(|| {
                        net.forward(black_box(&chi), &mut y);
                        assert!(net.adapted_into(black_box(&s), H, &rate, &mut next));
                        net.swap_theta(&mut next);
                        net.commit();
                        black_box(&y);
                    })
                });
            }
        }
    }
    g.finish();

    let mut g = c.benchmark_group("controller_update");
    for n in [1usize, 2, 7] {
        for hidden in [10usize, 32] {
            let data = rows(n);
            let fresh = RnnDsc::new(RnnDscParams {
                hidden,
                ..RnnDscParams::for_joints(n, 100.0)
            })
            .unwrap();
            let mut ctl = fresh.clone();
            let mut k = 0usize;
            g.bench_function(
                BenchmarkId::new("rnn_dsc", format!("n{n}_h{hidden}")),
                |b| b.iter_custom(|iters| updates(iters, n, &data, &fresh, &mut ctl, &mut k)),
            );
        }
    }
    // The composite baseline (n = 1), for scale.
    let data = rows(1);
    let mut comp =
        CompositeController::new(CompositeParams::single_link(SlowLaw::ComputedTorque)).unwrap();
    let mut u = [0.0];
    let mut j = 0usize;
    g.bench_function(BenchmarkId::new("composite", "n1"), |b| {
        b.iter(|| {
            let r = (j % ROWS) * 7;
            let inp = inputs(&data[r..r + 7], 1, j as f64 * H);
            comp.output(black_box(&inp), &mut u).unwrap();
            comp.advance(H).unwrap();
            j += 1;
            black_box(&u);
        })
    });
    // The singular-perturbation RNN-DSC (law = 1), n = 1
    // with its network (10 hidden) and n = 7 with the network adapting too.
    for n in [1usize, 7] {
        let data = rows(n);
        let plant = SpPlant {
            slow: SlowModel::from_nominal(&vec![(1.1, 0.98, 2.0); n]),
            motor_inertia: vec![1.0; n],
            u_max: vec![50.0; n],
        };
        let mut p = SpRnnDscParams::for_joints(n);
        p.gamma_adapt = 20.0;
        let mut sp = SpRnnDsc::new(p, plant, 0).unwrap();
        sp.set_step(H).unwrap();
        let mut u = vec![0.0; n];
        let mut j = 0usize;
        g.bench_function(BenchmarkId::new("sp_rnn_dsc", format!("n{n}_h10")), |b| {
            b.iter(|| {
                let r = (j % ROWS) * 7 * n;
                let inp = inputs(&data[r..r + 7 * n], n, j as f64 * H);
                sp.output(black_box(&inp), &mut u).unwrap();
                sp.advance(H).unwrap();
                j += 1;
                black_box(&u);
            })
        });
    }
    // The velocity estimator (velocity_estimation) for n = 1: q and qf, two channels.
    let mut est = VelocityEstimator::new(2, 200.0).unwrap();
    let (mut p, mut v) = ([0.0; 2], [0.0; 2]);
    let mut j = 0usize;
    g.bench_function(BenchmarkId::new("velocity_estimator", "n1"), |b| {
        b.iter(|| {
            let r = (j % ROWS) * 7;
            est.estimate(black_box(&[data[r], data[r + 2]]), &mut p, &mut v);
            est.commit(H).unwrap();
            j += 1;
            black_box(&v);
        })
    });
    g.finish();
    // The start plan of the paper's joint from rest under 50 N m (100 pieces).
    let mut g = c.benchmark_group("start_plan");
    g.bench_function(BenchmarkId::new("paper_joint", "n1"), |b| {
        b.iter(|| StartPlan::from_rest(black_box(SineReference::default()), 50.0).unwrap())
    });
    g.finish();
}

criterion_group! {
    name = benches;
    config = config();
    targets = control
}
criterion_main!(benches);
