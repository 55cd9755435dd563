//! The cost of the FMI layer: single fmi2GetReal / fmi2SetReal /
//! fmi2DoStep calls through the C ABI of the archives in target/fmu/, and
//! one controller update (set inputs, get u, do step) and one sample of
//! the sensor model (set the true state, get the measurements, do step)
//! through the ABI, each next to the same work called in process.
//!
//!   cargo xtask bundle && cargo bench -p flexjoint-cosim --bench fmi

use test_support::archives;
use test_support::inprocess;

use test_support::criterion_config;
use test_support::episodes;

use archives::{archive, init};
use criterion_config::config;
use episodes::{timed_from_fresh, timed_in_episodes, tracked_state};

use criterion::{black_box, criterion_group, criterion_main, BenchmarkId, Criterion};
use flexjoint_control::Controller;
use flexjoint_cosim::{Fmu, Instance};
use flexjoint_dynamics::{Inputs, Rk4, Workspace};
use flexjoint_sensors::{SensorParams, Sensors};
use std::time::Duration;

const H: f64 = 1e-4;
/// One row per update of an episode, so the measurements follow the
/// reference the controller tracks (a loop that jumps back is lost).
const ROWS: usize = episodes::EPISODE;

fn names(prefixes: &[&str], n: usize) -> Vec<String> {
    prefixes
        .iter()
        .flat_map(|s| (1..=n).map(move |i| format!("{s}[{i}]")))
        .collect()
}

/// Measured states near a tracked sin(2t), 4n per row (q, dq, qf, dqf).
fn rows(n: usize) -> Vec<f64> {
    let mut v = Vec::with_capacity(ROWS * 4 * n);
    for k in 0..ROWS {
        let mut row = vec![0.0; 4 * n];
        tracked_state(k as f64 * H, &mut row);
        v.extend_from_slice(&row);
    }
    v
}

fn calls(c: &mut Criterion) {
    let mut g = c.benchmark_group("fmi_call");
    for (plant, n) in [("FlexJointPlant", 1usize), ("FlexJointPlant2", 2)] {
        let fmu = Fmu::load(archive(plant)).unwrap();
        let mut p = fmu.instantiate("plant", false).unwrap();
        init(&mut p, &[]);
        let vr_x = p.vrs(&names(&["q", "dq", "qf", "dqf"], n)).unwrap();
        let vr_u = p.vrs(&names(&["u"], n)).unwrap();
        let mut x = vec![0.0; 4 * n];
        let u = vec![0.1; n];
        p.set_real(&vr_u, &u).unwrap();
        g.bench_function(BenchmarkId::new("plant_GetReal_x", n), |b| {
            b.iter(|| {
                let s = p.get_real_raw(black_box(&vr_x), &mut x);
                black_box((s, &x));
            })
        });
        g.bench_function(BenchmarkId::new("plant_SetReal_u", n), |b| {
            b.iter(|| black_box(p.set_real_raw(black_box(&vr_u), black_box(&u))))
        });
        let mut t = 0.0;
        g.bench_function(BenchmarkId::new("plant_DoStep", n), |b| {
            b.iter(|| {
                let s = p.do_step_raw(t, H);
                t += H;
                black_box(s);
            })
        });
        // The same work in process: a copy of the state, a store of u,
        // one RK4 step.
        let robot = inprocess::robot(n);
        let mut ws = Workspace::new(n);
        let mut rk = Rk4::new(4 * n);
        let mut xs = vec![0.0; 4 * n];
        let mut us = vec![0.0; n];
        let z = vec![0.0; n];
        g.bench_function(BenchmarkId::new("inprocess_copy_x", n), |b| {
            b.iter(|| {
                x.copy_from_slice(black_box(&xs));
                black_box(&x);
            })
        });
        g.bench_function(BenchmarkId::new("inprocess_store_u", n), |b| {
            b.iter(|| {
                us.copy_from_slice(black_box(&u));
                black_box(&us);
            })
        });
        g.bench_function(BenchmarkId::new("inprocess_rk4_step", n), |b| {
            b.iter(|| {
                let inp = Inputs {
                    u: &u,
                    tau_l: &z,
                    tau_e: &z,
                };
                rk.step(&robot, &mut ws, black_box(&mut xs), black_box(&inp), H);
            })
        });
    }
    // Controller: set the measured state, read u and q_d (the first read
    // after a set computes the law; a second read is served from cache).
    let fmu = Fmu::load(archive("RnnDscController")).unwrap();
    let mut ctl = fmu.instantiate("controller", false).unwrap();
    init(&mut ctl, &[]);
    let vr_in = ctl.vrs(&names(&["q", "dq", "qf", "dqf"], 1)).unwrap();
    let vr_out = ctl.vrs(&names(&["u", "q_d"], 1)).unwrap();
    let x = [0.01, 0.02, 0.011, 0.02];
    let mut y = [0.0; 2];
    g.bench_function(BenchmarkId::new("controller_SetReal_x", 1), |b| {
        b.iter(|| black_box(ctl.set_real_raw(black_box(&vr_in), black_box(&x))))
    });
    ctl.get_real_raw(&vr_out, &mut y);
    g.bench_function(BenchmarkId::new("controller_GetReal_u_cached", 1), |b| {
        b.iter(|| {
            let s = ctl.get_real_raw(black_box(&vr_out), &mut y);
            black_box((s, &y));
        })
    });
    g.finish();
}

/// `iters` controller updates through the ABI; re-initialized every EPISODE
/// updates outside the timing.
fn abi_updates(iters: u64, n: usize, data: &[f64], st: &mut AbiState) -> Duration {
    let mut y = vec![0.0; 2 * n];
    let (settings, vr_in, vr_out) = (&st.settings, &st.vr_in, &st.vr_out);
    let total = timed_in_episodes(
        iters,
        &mut st.ctl,
        &mut st.k,
        |ctl| {
            ctl.reset().unwrap();
            init(ctl, settings);
        },
        |ctl, j| {
            let r = (j % ROWS) * 4 * n;
            ctl.set_real_raw(vr_in, &data[r..r + 4 * n]);
            ctl.get_real_raw(vr_out, &mut y);
            let s = ctl.do_step_raw(j as f64 * H, H);
            debug_assert!(s.is_ok());
        },
    );
    black_box(&y);
    total
}

struct AbiState {
    ctl: Instance,
    settings: Vec<(&'static str, f64)>,
    vr_in: Vec<u32>,
    vr_out: Vec<u32>,
    k: usize,
}

/// The same updates in process, through the pipeline the FMU runs
/// (`flexjoint_control::Controller`: set the inputs, read u, step).
fn inproc_updates(
    iters: u64,
    n: usize,
    data: &[f64],
    fresh: &Controller,
    ctl: &mut Controller,
    k: &mut usize,
) -> Duration {
    let mut inputs = vec![0.0; 7 * n];
    let mut u = 0.0;
    let total = timed_from_fresh(iters, fresh, ctl, k, |ctl, j| {
        let r = (j % ROWS) * 4 * n;
        inputs[..4 * n].copy_from_slice(&data[r..r + 4 * n]);
        ctl.set_inputs(black_box(&inputs));
        u = ctl.u()[0];
        ctl.step(j as f64 * H, H).unwrap();
    });
    black_box(u);
    total
}

/// One controller update (set q, dq, qf, dqf; get u, q_d; fmi2DoStep) of the
/// default law (`law = 1`) and, side by side in the same run, the paper's
/// (`law = 2`, `u_max = INF`), through the C ABI and in process.
fn controller_update(c: &mut Criterion) {
    let mut g = c.benchmark_group("controller_update_fmi");
    for (name, n) in [("RnnDscController", 1usize), ("RnnDscController2", 2)] {
        for law in ["default", "paper"] {
            let label = format!("{law}_n{n}");
            let data = rows(n);
            let fmu = Fmu::load(archive(name)).unwrap();
            let settings: Vec<(&'static str, f64)> = match law {
                "paper" if n == 1 => vec![("law", 2.0), ("u_max[1]", f64::INFINITY)],
                "paper" => vec![
                    ("law", 2.0),
                    ("u_max[1]", f64::INFINITY),
                    ("u_max[2]", f64::INFINITY),
                ],
                _ => vec![],
            };
            let mut ctl = fmu.instantiate("controller", false).unwrap();
            init(&mut ctl, &settings);
            let mut st = AbiState {
                vr_in: ctl.vrs(&names(&["q", "dq", "qf", "dqf"], n)).unwrap(),
                vr_out: ctl.vrs(&names(&["u", "q_d"], n)).unwrap(),
                ctl,
                settings,
                k: 0,
            };
            g.bench_function(BenchmarkId::new("abi", &label), |b| {
                b.iter_custom(|iters| abi_updates(iters, n, &data, &mut st))
            });
            let fresh = if law == "paper" {
                inprocess::controller(n, 0.2, 0)
            } else {
                inprocess::default_controller(n, 0)
            };
            let mut ctl = fresh.clone();
            let mut k = 0;
            g.bench_function(BenchmarkId::new("inprocess", &label), |b| {
                b.iter_custom(|iters| inproc_updates(iters, n, &data, &fresh, &mut ctl, &mut k))
            });
        }
    }
    g.finish();
}

/// One sample of JointSensors (n = 1, the archive's defaults: 2^18-count
/// encoders, white noise): through the ABI fmi2SetReal of the true
/// q, dq, qf, dqf, fmi2GetReal of the four measurements, fmi2DoStep; in
/// process the same calls of the sensor model (`output`, `advance`).
fn sensors_sample(c: &mut Criterion) {
    let mut g = c.benchmark_group("sensors_sample");
    let data = rows(1);
    let fmu = Fmu::load(archive("JointSensors")).unwrap();
    let mut s = fmu.instantiate("sensors", false).unwrap();
    init(&mut s, &[]);
    let vr_in = s.vrs(&names(&["q", "dq", "qf", "dqf"], 1)).unwrap();
    let vr_out = s
        .vrs(&names(&["q_meas", "dq_meas", "qf_meas", "dqf_meas"], 1))
        .unwrap();
    let mut y = [0.0; 4];
    let mut k = 0usize;
    g.bench_function(BenchmarkId::new("abi", 1), |b| {
        b.iter(|| {
            let r = (k % ROWS) * 4;
            s.set_real_raw(&vr_in, black_box(&data[r..r + 4]));
            s.get_real_raw(&vr_out, &mut y);
            let st = s.do_step_raw(k as f64 * H, H);
            k += 1;
            black_box((st, &y));
        })
    });
    let mut m = Sensors::new(SensorParams::reference(1)).unwrap();
    m.start(&data[..4]).unwrap();
    let mut k = 0usize;
    g.bench_function(BenchmarkId::new("inprocess", 1), |b| {
        b.iter(|| {
            let r = (k % ROWS) * 4;
            let x = black_box(&data[r..r + 4]);
            m.output(x, &mut y).unwrap();
            m.advance(x, H).unwrap();
            k += 1;
            black_box(&y);
        })
    });
    g.finish();
}

/// The machine's scalar floating-point throughput, for the arithmetic
/// floor of docs/performance.md: 12 independent chains of x = x a + b
/// (a multiply and an add, no FMA: what rustc emits for the x86-64
/// baseline), 2400 flops per iteration; one exp and one sin_cos
/// (glibc's libm, as the FMUs call them).
fn machine(c: &mut Criterion) {
    let mut g = c.benchmark_group("machine");
    // Scalar instructions written out (the compiler packs an array of
    // chains into SSE2 pairs): 12 chains, 100 rounds of mulsd + addsd.
    #[cfg(target_arch = "x86_64")]
    g.bench_function("scalar_mul_add_2400_flops", |bch| {
        bch.iter(|| {
            let (a, b) = (black_box(0.999_999_9f64), black_box(1e-7f64));
            let mut x = [
                1.0f64, 1.1, 1.2, 1.3, 1.4, 1.5, 1.6, 1.7, 1.8, 1.9, 2.0, 2.1,
            ];
            unsafe {
                std::arch::asm!(
                    "mov {n}, 100",
                    "2:",
                    "mulsd {x0}, {a}", "mulsd {x1}, {a}", "mulsd {x2}, {a}", "mulsd {x3}, {a}",
                    "mulsd {x4}, {a}", "mulsd {x5}, {a}", "mulsd {x6}, {a}", "mulsd {x7}, {a}",
                    "mulsd {x8}, {a}", "mulsd {x9}, {a}", "mulsd {x10}, {a}", "mulsd {x11}, {a}",
                    "addsd {x0}, {b}", "addsd {x1}, {b}", "addsd {x2}, {b}", "addsd {x3}, {b}",
                    "addsd {x4}, {b}", "addsd {x5}, {b}", "addsd {x6}, {b}", "addsd {x7}, {b}",
                    "addsd {x8}, {b}", "addsd {x9}, {b}", "addsd {x10}, {b}", "addsd {x11}, {b}",
                    "dec {n}",
                    "jnz 2b",
                    n = out(reg) _,
                    a = in(xmm_reg) a,
                    b = in(xmm_reg) b,
                    x0 = inout(xmm_reg) x[0], x1 = inout(xmm_reg) x[1],
                    x2 = inout(xmm_reg) x[2], x3 = inout(xmm_reg) x[3],
                    x4 = inout(xmm_reg) x[4], x5 = inout(xmm_reg) x[5],
                    x6 = inout(xmm_reg) x[6], x7 = inout(xmm_reg) x[7],
                    x8 = inout(xmm_reg) x[8], x9 = inout(xmm_reg) x[9],
                    x10 = inout(xmm_reg) x[10], x11 = inout(xmm_reg) x[11],
                    options(nomem, nostack),
                );
            }
            black_box(x)
        })
    });
    let mut t = 0.1f64;
    g.bench_function("exp", |bch| {
        bch.iter(|| {
            t += 1e-9;
            black_box(black_box(-t).exp())
        })
    });
    g.bench_function("sin_cos", |bch| {
        bch.iter(|| {
            t += 1e-9;
            black_box(black_box(t).sin_cos())
        })
    });
    g.finish();
}

criterion_group! {
    name = benches;
    config = config();
    targets = calls, controller_update, sensors_sample, machine
}
criterion_main!(benches);
