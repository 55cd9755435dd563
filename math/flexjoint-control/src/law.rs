//! What the co-simulation loop needs from a control law, and the torque limit.

use crate::{ControllerInputs, NonFinite, ParamError};

/// A control law at the co-simulation interface.
///
/// At a communication point `t_k` the loop calls [`ControlLaw::output`] with
/// the measured state and the reference: the law computes `u_k` from its
/// internal state and these inputs (direct feedthrough) and holds the inputs,
/// without changing its persistent state, so `output` may be called again with
/// other inputs. [`ControlLaw::advance`] then integrates the internal state from
/// `t_k` to `t_k + h` with the inputs held at their `t_k` values. A law that
/// has a torque limit applies it itself: `u` from `output` is the torque to apply.
pub trait ControlLaw: CloneLaw + Send {
    /// Number of joints.
    fn n(&self) -> usize;

    /// `u` (one entry per joint) for `inp`; the inputs are held for `advance`.
    fn output(&mut self, inp: &ControllerInputs, u: &mut [f64]) -> Result<(), NonFinite>;

    /// Integrates the internal state over `h` from the held inputs; on a
    /// non-finite result nothing changes.
    fn advance(&mut self, h: f64) -> Result<(), NonFinite>;

    /// Back to the state after construction.
    fn reset(&mut self);

    /// The complete internal state as numbers (replaces `out`'s content).
    fn write_state(&self, out: &mut Vec<f64>);

    /// Restores a state written by `write_state` of a law of the same kind
    /// and dimensions; anything else is refused with a message.
    fn read_state(&mut self, s: &[f64]) -> Result<(), String>;

    /// The communication step `advance` will be called with. A law whose
    /// filters or gains depend on the step derives them at the first call and
    /// again only when the step changes (the same step again costs a
    /// comparison); an invalid step is refused with a message. The default
    /// accepts any.
    fn set_step(&mut self, h: f64) -> Result<(), String> {
        let _ = h;
        Ok(())
    }

    /// The communication steps `(smallest, largest)` the law works at (s); the
    /// controller refuses a step outside. The default: any.
    fn step_domain(&self) -> (f64, f64) {
        (0.0, f64::INFINITY)
    }

    /// What the law is, in the words of a message to the user.
    fn name(&self) -> &'static str {
        "control law"
    }

    /// The least bandwidth, in units of 1/h at step h, of a velocity estimate
    /// that replaces the measured velocities this law is given: a law that
    /// tolerates no more than about a step of lag in its velocity inputs says
    /// so here; the default 0 sets no floor.
    fn velocity_estimate_bandwidth_per_step(&self) -> f64 {
        0.0
    }

    /// Whether the law takes the planned start as feedforward whenever it
    /// follows one: by design (the singular-perturbation RNN-DSC) or as built
    /// (`CompositeController::with_plan_feedforward`); the default, no.
    fn uses_plan_feedforward(&self) -> bool {
        false
    }

    /// The planned start at the current sample as feedforward for the
    /// following `output` calls, or `None` (no plan, or past its end). Held
    /// until replaced, not part of the state. Laws without such a feedforward
    /// ignore it (this default).
    fn set_planned_start(&mut self, plan: Option<PlanPoint<'_>>) {
        let _ = plan;
    }
}

/// A planned start's point at one sample: the nominal input `u` (n), the
/// nominal state `x = [q, q', qf, qf']` (4n, grouped by quantity) and the
/// planned `q''` (n).
#[derive(Debug, Clone, Copy)]
pub struct PlanPoint<'a> {
    pub u: &'a [f64],
    pub x: &'a [f64],
    pub ddq: &'a [f64],
    /// Whether the point is the reference's flat point (else the planned start's).
    pub reference: bool,
}

/// A boxed copy of a control law (for `Box<dyn ControlLaw>: Clone`).
pub trait CloneLaw {
    /// A copy of `self` in a box.
    fn clone_law(&self) -> Box<dyn ControlLaw>;
}

impl<T: ControlLaw + Clone + 'static> CloneLaw for T {
    fn clone_law(&self) -> Box<dyn ControlLaw> {
        Box::new(self.clone())
    }
}

impl Clone for Box<dyn ControlLaw> {
    fn clone(&self) -> Self {
        self.clone_law()
    }
}

/// Implements [`ControlLaw`] by the law's inherent methods of the same names;
/// the trait's provided methods the law overrides follow in braces.
macro_rules! control_law_by_inherent_methods {
    ($law:ty $(, { $($more:tt)* })?) => {
        impl $crate::ControlLaw for $law {
            fn n(&self) -> usize {
                <$law>::n(self)
            }
            fn output(
                &mut self,
                inp: &$crate::ControllerInputs,
                u: &mut [f64],
            ) -> Result<(), $crate::NonFinite> {
                <$law>::output(self, inp, u)
            }
            fn advance(&mut self, h: f64) -> Result<(), $crate::NonFinite> {
                <$law>::advance(self, h)
            }
            fn reset(&mut self) {
                <$law>::reset(self)
            }
            fn write_state(&self, out: &mut Vec<f64>) {
                <$law>::write_state(self, out)
            }
            fn read_state(&mut self, s: &[f64]) -> Result<(), String> {
                <$law>::read_state(self, s)
            }
            $($($more)*)?
        }
    };
}
pub(crate) use control_law_by_inherent_methods;

/// Checks a per-joint torque limit: `n` entries, each `> 0` or `+inf` (no limit).
pub(crate) fn check_torque_limit(u_max: &[f64], n: usize) -> Result<(), ParamError> {
    crate::per_joint("u_max", u_max, n, crate::positive_or_infinite)
}

/// `|u_i| <= u_max_i` by clipping.
#[inline]
pub(crate) fn apply_torque_limit(u_max: &[f64], u: &mut [f64]) {
    for (u, &lim) in u.iter_mut().zip(u_max) {
        *u = u.clamp(-lim, lim);
    }
}

/// The integral term `u_I` after `h` under `u_I' = drive + (u - u_unsat) / t_t`
/// with `u`, `u_unsat` held (back-calculation anti-windup): exact while
/// saturated (`u != u_unsat`, where `u_unsat - u_I` is held and `u_I` is a
/// first-order lag towards `t_t drive + u - (u_unsat - u_I)`), by Euler otherwise.
#[inline]
pub(crate) fn back_calculated(u_i: f64, drive: f64, u: f64, unsat: f64, t_t: f64, h: f64) -> f64 {
    if u != unsat {
        let rest = unsat - u_i;
        let target = t_t * drive + u - rest;
        let a = (-h / t_t).exp();
        u_i * a + target * (1.0 - a)
    } else {
        u_i + h * drive
    }
}
