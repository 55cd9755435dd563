//! `SpRnnDsc::output` and `advance` (and the plan feedforward) must not allocate
//! after construction (test_support::counting_alloc counts the allocations).

use flexjoint_control::{
    ControlLaw, Controller, ControllerInputs, ControllerParams, PlanPoint, SlowModel, SpPlant,
    SpRnnDsc, SpRnnDscParams,
};
use test_support::counting_alloc::{self, allocations_during};

/// Counts this binary's allocations (`allocations_during`).
#[global_allocator]
static ALLOC: counting_alloc::Counting = counting_alloc::Counting;

#[test]
fn singular_perturbation_law_does_not_allocate_on_the_step_path() {
    for n in [1usize, 2, 7] {
        let plant = SpPlant {
            slow: SlowModel::from_nominal(&vec![(1.1, 0.98, 2.0); n]),
            motor_inertia: vec![1.0; n],
            u_max: vec![50.0; n],
        };
        let mut p = SpRnnDscParams::for_joints(n);
        p.gamma_adapt = 20.0; // adapt on every n (the n >= 2 default does not)
        let mut law: Box<dyn ControlLaw> = Box::new(SpRnnDsc::new(p, plant, 0).unwrap());
        let x: Vec<f64> = (0..4 * n).map(|i| 0.01 * i as f64).collect();
        let r: Vec<f64> = (0..3 * n).map(|i| 0.02 * i as f64).collect();
        let mut u = vec![0.0; n];
        let (plan_u, plan_x, plan_ddq) = (vec![1.0; n], x.clone(), vec![0.5; n]);
        let allocations = allocations_during(|| {
            for k in 0..100 {
                let t = k as f64 * 1e-3;
                law.set_planned_start(Some(PlanPoint {
                    u: &plan_u,
                    x: &plan_x,
                    ddq: &plan_ddq,
                    reference: false,
                }));
                let inp = ControllerInputs::from_state(t, &x, &r[..n], &r[n..2 * n], &r[2 * n..]);
                law.set_step(1e-3).unwrap();
                law.output(&inp, &mut u).unwrap();
                law.advance(1e-3).unwrap();
            }
        });
        assert_eq!(allocations, 0, "n = {n}: {allocations} allocations");
    }
}

/// The controller's step path (guard, estimator, prediction, start check,
/// law) does not allocate once its torque history is full, in either timing.
#[test]
fn controller_step_does_not_allocate_after_the_start() {
    for (n, feedthrough) in [(1usize, false), (2, false), (7, false), (1, true)] {
        let mut p = ControllerParams::rnn_dsc(n);
        p.velocity_estimation = true;
        if feedthrough {
            p.timing = Some(flexjoint_control::OutputTiming::Feedthrough);
        }
        let mut c = Controller::new(p, 0.0).unwrap();
        let h = 1e-3;
        let mut x = vec![0.0; 7 * n];
        let mut k = 0usize;
        let mut step = |c: &mut Controller, k: &mut usize| {
            let t = *k as f64 * h;
            for i in 0..n {
                x[i] = 0.3 * (2.0 * t).sin();
                x[2 * n + i] = x[i];
            }
            c.set_inputs(&x);
            let _ = c.u()[0];
            c.step(t, h).unwrap();
            *k += 1;
        };
        for _ in 0..(0.6 / h) as usize {
            step(&mut c, &mut k);
        }
        let allocations = allocations_during(|| {
            for _ in 0..100 {
                step(&mut c, &mut k);
            }
        });
        assert_eq!(
            allocations, 0,
            "n = {n}, feedthrough {feedthrough}: {allocations} allocations"
        );
    }
}
