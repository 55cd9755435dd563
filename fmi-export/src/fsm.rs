//! The FMI 2.0 state machine (sections 3.2.3 and 4.2.4 of the standard):
//! the states an instance can be in and, per function, the states in which
//! it may be called.

use std::fmt;

/// A state of the FMI 2.0 state machines for Model Exchange and
/// Co-Simulation, one bit each so that allowed sets are masks.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[repr(u8)]
pub enum State {
    Instantiated = 1 << 0,
    InitializationMode = 1 << 1,
    EventMode = 1 << 2,
    ContinuousTimeMode = 1 << 3,
    StepComplete = 1 << 4,
    StepFailed = 1 << 5,
    Terminated = 1 << 6,
    Error = 1 << 7,
}

impl State {
    /// Every state, in the order of their bits.
    pub const ALL: [State; 8] = [
        State::Instantiated,
        State::InitializationMode,
        State::EventMode,
        State::ContinuousTimeMode,
        State::StepComplete,
        State::StepFailed,
        State::Terminated,
        State::Error,
    ];

    pub fn bit(self) -> u16 {
        self as u16
    }

    pub fn from_u8(b: u8) -> Option<State> {
        State::ALL.into_iter().find(|s| *s as u8 == b)
    }
}

impl fmt::Display for State {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let name = match self {
            State::Instantiated => "Instantiated",
            State::InitializationMode => "InitializationMode",
            State::EventMode => "EventMode",
            State::ContinuousTimeMode => "ContinuousTimeMode",
            State::StepComplete => "StepComplete",
            State::StepFailed => "StepFailed",
            State::Terminated => "Terminated",
            State::Error => "Error",
        };
        f.write_str(name)
    }
}

/// A set of states. `Fatal` is not a state an instance can be called in:
/// after fmi2Fatal only fmi2FreeInstance is accepted.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Allowed(pub u16);

const INST: u16 = State::Instantiated as u16;
const INIT: u16 = State::InitializationMode as u16;
const EVENT: u16 = State::EventMode as u16;
const CONT: u16 = State::ContinuousTimeMode as u16;
const STEP_OK: u16 = State::StepComplete as u16;
const STEP_FAILED: u16 = State::StepFailed as u16;
const TERM: u16 = State::Terminated as u16;
const ERR: u16 = State::Error as u16;

impl Allowed {
    pub fn contains(self, s: State) -> bool {
        self.0 & s.bit() != 0
    }

    pub const SET_DEBUG_LOGGING: Allowed =
        Allowed(INST | INIT | EVENT | CONT | STEP_OK | STEP_FAILED | TERM | ERR);
    pub const SETUP_EXPERIMENT: Allowed = Allowed(INST);
    pub const ENTER_INITIALIZATION_MODE: Allowed = Allowed(INST);
    pub const EXIT_INITIALIZATION_MODE: Allowed = Allowed(INIT);
    pub const TERMINATE: Allowed = Allowed(EVENT | CONT | STEP_OK | STEP_FAILED);
    pub const RESET: Allowed =
        Allowed(INST | INIT | EVENT | CONT | STEP_OK | STEP_FAILED | TERM | ERR);
    pub const GET_VALUES: Allowed =
        Allowed(INIT | EVENT | CONT | STEP_OK | STEP_FAILED | TERM | ERR);
    /// fmi2SetReal: continuous-time mode only for continuous inputs (the
    /// per-variable rule is `settable_in` in instance.rs).
    pub const SET_VALUES: Allowed = Allowed(INST | INIT | EVENT | CONT | STEP_OK);
    /// fmi2SetInteger/Boolean/String: no continuous-time mode (only Real
    /// variables can be continuous).
    pub const SET_DISCRETE_VALUES: Allowed = Allowed(INST | INIT | EVENT | STEP_OK);
    pub const FMU_STATE: Allowed =
        Allowed(INST | INIT | EVENT | CONT | STEP_OK | STEP_FAILED | TERM | ERR);
    /// ME: initialization, event, continuous-time, terminated, error; CS
    /// adds stepComplete and stepFailed (the CS table of 4.2.4).
    pub const DIRECTIONAL_DERIVATIVE: Allowed =
        Allowed(INIT | EVENT | CONT | STEP_OK | STEP_FAILED | TERM | ERR);
    // Model Exchange
    pub const ENTER_EVENT_MODE: Allowed = Allowed(EVENT | CONT);
    pub const NEW_DISCRETE_STATES: Allowed = Allowed(EVENT);
    pub const ENTER_CONTINUOUS_TIME_MODE: Allowed = Allowed(EVENT);
    pub const COMPLETED_INTEGRATOR_STEP: Allowed = Allowed(CONT);
    pub const SET_TIME: Allowed = Allowed(EVENT | CONT);
    pub const SET_CONTINUOUS_STATES: Allowed = Allowed(CONT);
    pub const GET_ME_VALUES: Allowed = Allowed(INIT | EVENT | CONT | TERM | ERR);
    /// Instantiated as in FMI 2.0; initialization mode added by 2.0.3.
    pub const GET_NOMINALS: Allowed = Allowed(INST | INIT | EVENT | CONT | TERM | ERR);
    // Co-Simulation
    pub const SET_REAL_INPUT_DERIVATIVES: Allowed = Allowed(INST | INIT | STEP_OK);
    pub const GET_REAL_OUTPUT_DERIVATIVES: Allowed = Allowed(STEP_OK | STEP_FAILED | TERM | ERR);
    pub const DO_STEP: Allowed = Allowed(STEP_OK);
    pub const CANCEL_STEP: Allowed = Allowed(0);
    pub const GET_STATUS: Allowed = Allowed(STEP_OK | STEP_FAILED | TERM);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn from_u8_inverts_the_discriminant() {
        for (i, s) in State::ALL.into_iter().enumerate() {
            assert_eq!(s as u8, 1 << i);
            assert_eq!(State::from_u8(s as u8), Some(s));
        }
        assert_eq!(State::from_u8(3), None);
    }

    #[test]
    fn do_step_only_after_initialization() {
        assert!(Allowed::DO_STEP.contains(State::StepComplete));
        for s in [
            State::Instantiated,
            State::InitializationMode,
            State::StepFailed,
            State::Terminated,
            State::Error,
        ] {
            assert!(!Allowed::DO_STEP.contains(s), "{s}");
        }
    }
}
