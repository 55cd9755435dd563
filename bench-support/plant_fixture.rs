//! The plant inputs and states that the dynamics benchmarks, timing
//! examples and allocation test drive `derivatives` with, written once and
//! included by path (`#[path = ".../bench-support/plant_fixture.rs"]`).

#![allow(dead_code)] // each target uses what it needs

use flexjoint_dynamics::Inputs;

/// The same motor torque `u` on every joint and no link load or motor-side
/// disturbance torque.
pub struct ConstantTorque {
    u: Vec<f64>,
    zero: Vec<f64>,
}

impl ConstantTorque {
    /// Torque `u` (N m) on each of `n` joints.
    pub fn new(n: usize, u: f64) -> Self {
        Self {
            u: vec![u; n],
            zero: vec![0.0; n],
        }
    }

    /// The inputs as `derivatives` and `Rk4::step` take them.
    pub fn inputs(&self) -> Inputs<'_> {
        Inputs {
            u: &self.u,
            tau_l: &self.zero,
            tau_e: &self.zero,
        }
    }
}

/// A state of `n` joints away from rest (all terms of the right-hand side
/// non-zero).
pub fn state_away_from_rest(n: usize) -> Vec<f64> {
    (0..4 * n).map(|i| 0.1 + 0.013 * i as f64).collect()
}
