//! Robust dynamic surface control of flexible-joint robots with recurrent
//! neural networks (RNN-DSC), plus a singular-perturbation composite baseline.
//!
//! [`Controller`] is the controller every FMU, study and bench runs: the
//! reference, the start plan, the velocity estimator, the dropout guard, the
//! prediction over the age of a measurement and the law, driven by held
//! inputs and a step ([`ControllerParams`] builds it).
//!
//! The laws implement [`ControlLaw`]: [`SpRnnDsc`], the RNN-DSC on the
//! singular-perturbation slow model with the composite's fast term, the
//! nominal model as feedforward and the network on the residual (the law for a
//! real loop: noisy, quantized measurements, steps of 1e-4 to 1e-2 s, a torque
//! limit); [`RnnDsc`], the paper's law as published; [`CompositeController`],
//! the composite baseline with saturation and back-calculation anti-windup.
//! At a communication point `t_k` a law's `output` computes `u_k` from its
//! internal state and [`ControllerInputs`] without changing the persistent
//! state; `advance(h)` then integrates the internal states from `t_k` to
//! `t_k + h` with the inputs held at their `t_k` values.
//!
//! Features: `study-hooks` makes [`RnnDsc`]'s exact-model variant public
//! (`HOracle`, `RnnDsc::output_with_oracle`), which the studies use to compare
//! the networks with the true nonlinearities; the FMUs do not use it.

// Index loops over several per-joint arrays read more clearly than zipped iterators.
#![allow(clippy::needless_range_loop)]

mod arm;
mod composite;
mod controller;
mod design;
mod dsc;
mod dsc_parts;
mod estimator;
mod filter;
mod hinf;
mod law;
mod reference;
mod rng;
mod rnn;
mod slow;
mod sp_dsc;
mod start;
mod state;

pub use arm::NominalArm;
pub use composite::{CompositeController, CompositeLimits, CompositeParams, SlowLaw};
pub use controller::{
    Controller, ControllerParams, DropoutParams, DropoutPolicy, LawKind, MeasurementGuard,
    NominalPredictor, OutputTiming, Sample, StepError, StepNote, DEFAULT_E_MAX, DEFAULT_U_MAX,
    DEFAULT_VELOCITY_BANDWIDTH, MAX_AGE_STEPS, MAX_RESTARTS, N_SIGNALS, SIGNALS,
    START_CHECK_WINDOW, START_JUMP,
};
pub use design::{
    DefaultValue, Defaults, Finding, JointModel, PathRange, RobotClass, RobotDesign, Rule,
    Severity, ValidatedRegion, PLANAR_COMPOSITE_INTEGRAL_RATIO, PLANAR_SLOW_BANDWIDTH,
    PLANAR_SP_GAMMA, PRESET_REF_AMPLITUDE, ROBOT_REF_AMPLITUDE, SPATIAL_COMPOSITE_INTEGRAL_RATIO,
    SPATIAL_SLOW_BANDWIDTH, SPATIAL_SP_GAMMA, VALIDATED,
};
#[cfg(feature = "study-hooks")]
pub use dsc::HOracle;
pub use dsc::{DscSignals, FilterInit, RnnDsc, RnnDscParams};
pub use estimator::{alpha_beta_gains, changing_step, VelocityEstimator};
pub use filter::FirstOrderFilter;
pub use hinf::HInfinityTerm;
pub use law::{CloneLaw, ControlLaw, PlanPoint};
pub use reference::SineReference;
pub use rng::SplitMix64;
pub use rnn::{InitScales, RecurrentNet};
pub use slow::SlowModel;
pub use sp_dsc::{SpPlant, SpRnnDsc, SpRnnDscParams};
pub use start::{NominalJoint, StartParams, StartPlan};

use std::fmt;

/// Measured plant state and reference at one communication point, `n` joints each.
#[derive(Debug, Clone, Copy)]
pub struct ControllerInputs<'a> {
    /// Time of the communication point (s).
    pub t: f64,
    /// Link positions q (rad).
    pub q: &'a [f64],
    /// Link velocities q' (rad/s).
    pub dq: &'a [f64],
    /// Motor (actuator) positions q_f (rad).
    pub qf: &'a [f64],
    /// Motor velocities q_f' (rad/s).
    pub dqf: &'a [f64],
    /// Desired link position q_d (rad).
    pub q_d: &'a [f64],
    /// Desired link velocity q_d' (rad/s).
    pub dq_d: &'a [f64],
    /// Desired link acceleration q_d'' (rad/s^2).
    pub ddq_d: &'a [f64],
}

impl<'a> ControllerInputs<'a> {
    /// The inputs from a plant state stacked as the plant FMU's states are,
    /// `x = [q, q', q_f, q_f']` (n joints each, n = `q_d.len()`), and the
    /// reference.
    pub fn from_state(
        t: f64,
        x: &'a [f64],
        q_d: &'a [f64],
        dq_d: &'a [f64],
        ddq_d: &'a [f64],
    ) -> Self {
        let n = q_d.len();
        assert_eq!(x.len(), 4 * n, "x must hold [q, dq, qf, dqf] of {n} joints");
        Self {
            t,
            q: &x[0..n],
            dq: &x[n..2 * n],
            qf: &x[2 * n..3 * n],
            dqf: &x[3 * n..4 * n],
            q_d,
            dq_d,
            ddq_d,
        }
    }

    /// The inputs from seven stacked n-blocks,
    /// `v = [q, q', q_f, q_f', q_d, q_d', q_d'']` (`v.len() = 7 n`).
    #[inline]
    pub fn from_stacked(t: f64, v: &'a [f64], n: usize) -> Self {
        debug_assert_eq!(v.len(), 7 * n, "v must hold seven blocks of {n}");
        let block = |k: usize| &v[k * n..(k + 1) * n];
        Self {
            t,
            q: block(0),
            dq: block(1),
            qf: block(2),
            dqf: block(3),
            q_d: block(4),
            dq_d: block(5),
            ddq_d: block(6),
        }
    }
}

pub use flexjoint_error::ParamError;

/// A non-finite (NaN or infinite) value was detected; the controller state is
/// left as it was before the failing call.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NonFinite {
    /// Which quantity became non-finite (e.g. `"u"`, `"theta1"`, `"input q"`).
    pub quantity: &'static str,
    /// Index inside that quantity.
    pub index: usize,
    /// Time of the communication point at which it was detected.
    pub t: f64,
}

impl fmt::Display for NonFinite {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "non-finite value in {}[{}] at t = {}",
            self.quantity, self.index, self.t
        )
    }
}

impl std::error::Error for NonFinite {}

/// Returns the first non-finite entry of `x` as an error.
pub(crate) fn check_finite(x: &[f64], quantity: &'static str, t: f64) -> Result<(), NonFinite> {
    match x.iter().position(|v| !v.is_finite()) {
        Some(index) => Err(NonFinite { quantity, index, t }),
        None => Ok(()),
    }
}

/// Checks the step size of `advance`: finite and `>= 0`.
pub(crate) fn check_step(h: f64, t: f64) -> Result<(), NonFinite> {
    if h.is_finite() && h >= 0.0 {
        Ok(())
    } else {
        Err(NonFinite {
            quantity: "h",
            index: 0,
            t,
        })
    }
}

/// Validates a finite, strictly positive scalar parameter.
pub(crate) fn positive(name: &'static str, v: f64) -> Result<(), ParamError> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(ParamError::new(
            name,
            format!("must be finite and > 0, got {v}"),
        ))
    }
}

/// Validates a scalar parameter that is `> 0` or `+inf` (no bound).
pub(crate) fn positive_or_infinite(name: &'static str, v: f64) -> Result<(), ParamError> {
    if v.is_nan() || v <= 0.0 {
        Err(ParamError::new(
            name,
            format!("must be > 0 (or +inf), got {v}"),
        ))
    } else {
        Ok(())
    }
}

/// Validates a finite, non-negative scalar parameter.
pub(crate) fn non_negative(name: &'static str, v: f64) -> Result<(), ParamError> {
    if v.is_finite() && v >= 0.0 {
        Ok(())
    } else {
        Err(ParamError::new(
            name,
            format!("must be finite and >= 0, got {v}"),
        ))
    }
}

/// Validates a per-joint vector: length `n`, each entry checked by `f`.
pub(crate) fn per_joint(
    name: &'static str,
    v: &[f64],
    n: usize,
    f: fn(&'static str, f64) -> Result<(), ParamError>,
) -> Result<(), ParamError> {
    if v.len() != n {
        return Err(ParamError::new(
            name,
            format!("needs {n} entries (one per joint), got {}", v.len()),
        ));
    }
    for (i, &x) in v.iter().enumerate() {
        f(name, x).map_err(|e| e.at_joint(i))?;
    }
    Ok(())
}

/// Checks that every slice of the inputs has length `n` and finite entries.
pub(crate) fn check_inputs(inp: &ControllerInputs, n: usize) -> Result<(), NonFinite> {
    let fields: [(&[f64], &'static str); 7] = [
        (inp.q, "input q"),
        (inp.dq, "input dq"),
        (inp.qf, "input qf"),
        (inp.dqf, "input dqf"),
        (inp.q_d, "input q_d"),
        (inp.dq_d, "input dq_d"),
        (inp.ddq_d, "input ddq_d"),
    ];
    for (x, name) in fields {
        assert_eq!(x.len(), n, "{name} must have one entry per joint");
        check_finite(x, name, inp.t)?;
    }
    if !inp.t.is_finite() {
        return Err(NonFinite {
            quantity: "input t",
            index: 0,
            t: inp.t,
        });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::ControllerInputs;

    #[test]
    fn inputs_from_a_stacked_state_take_the_plants_layout() {
        let x = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0];
        let (qd, dqd, ddqd) = ([0.1, 0.2], [0.3, 0.4], [0.5, 0.6]);
        let i = ControllerInputs::from_state(2.5, &x, &qd, &dqd, &ddqd);
        assert_eq!(i.t, 2.5);
        assert_eq!(
            (i.q, i.dq, i.qf, i.dqf),
            (&x[0..2], &x[2..4], &x[4..6], &x[6..8])
        );
        assert_eq!((i.q_d, i.dq_d, i.ddq_d), (&qd[..], &dqd[..], &ddqd[..]));
    }

    #[test]
    #[should_panic(expected = "x must hold [q, dq, qf, dqf] of 2 joints")]
    fn a_state_of_the_wrong_length_is_refused() {
        let z = [0.0; 2];
        ControllerInputs::from_state(0.0, &[0.0; 6], &z, &z, &z);
    }
}
