//! The controller as a sampled system: what every controller FMU, the studies
//! and the benches run.
//!
//! ```text
//! measured inputs --(dropout guard)--> sample --(velocity estimator)--> state at the sample
//!   --(prediction over the sample's age and the step of computation)--> state the law acts on
//! reference (built-in or external) --(start plan)--> command q_cmd
//! law(state, command) --(torque limit inside the law)--> u
//! ```
//!
//! **Timing** ([`OutputTiming`]). With [`OutputTiming::Feedthrough`] (the
//! paper's law) `u` at a communication point `t_k` is computed from the
//! inputs set at `t_k`: a master must set them before it reads `u`, and a
//! Jacobi master, which reads every output before it sets any input, gives
//! the loop one sample of delay. With [`OutputTiming::Sampled`] (the
//! real-loop law, the composite) `u` at `t_k` is fixed by the step that ends
//! at `t_k`: the step from `t_{k-1}` computes it from the inputs set at
//! `t_{k-1}`, carried forward to `t_k` on the nominal model
//! ([`NominalPredictor`]) under the torques the controller itself commanded,
//! as a digital controller that computes during the sample period and
//! applies its output at the next sample. `u` then does not depend on the inputs set at the same point, so
//! every orchestration gives the controller the same information. Before the
//! first step `u` is computed from the inputs as they are (those set during
//! initialization, or at the start time before the first step).
//!
//! **The age of a measurement.** A sensor between plant and controller with
//! direct feedthrough gives its measurement of `t_k` at `t_k` in the
//! contract's order but at `t_{k+1}` in a Jacobi master; a sensor with a delay
//! line gives older ones. The optional input `t_meas`, the time the
//! measurement was taken (an output of `JointSensors`), tells the controller:
//! a stamp within [`MAX_AGE_STEPS`] steps before the communication point is
//! the time the prediction starts from, in either timing (with feedthrough
//! the sample is carried forward to the point `u` is computed at); anything
//! else (the default `-INF`, an unconnected input, a stamp in the future)
//! means "taken at the point it is set at".
//!
//! **An inconsistent start.** A master that starts its connections at 0
//! (fmpy's `simulate_ssp`) gives the first sample(s) a state the robot is not
//! in. Before the first measurement, a sample with every `q` and `qf` within
//! [`START_JUMP`] of 0 while the built-in reference's offset (the pose it
//! moves about: a robot file's `q0`) is more than [`UNSET_START_DISTANCE`]
//! away on some joint is taken for unset connections (at most
//! [`UNSET_SAMPLES_MAX`] of them): the controller acts on the robot at rest at
//! that pose (motors where the links are, as a plant started from a pose is),
//! carried forward under its own torques, so that its law, estimator and plan
//! begin as from the robot's own first sample. (A robot at 0 whose reference
//! merely starts elsewhere, offset 0, is measured as it is.) Then, while the
//! start window is open ([`START_CHECK_WINDOW`] after the first sample, at
//! most [`MAX_RESTARTS`] times), a sample whose positions differ by more than
//! [`START_JUMP`] from the prediction of the previous sample restarts the
//! controller from it: the law's state, the estimator and the start plan
//! begin again there, as at a first sample.
//!
//! **Refusals.** A step outside the law's step domain
//! ([`ControlLaw::step_domain`]) is refused with [`StepError::Refused`] naming
//! the step and the domain; a law whose torque or state is not finite, a
//! tracking error `|q - q_cmd|` grown by more than `e_max` above its smallest
//! since the start, or more than
//! `dropouts.limit` consecutive samples with a held value end the step with
//! [`StepError::Discard`] naming the cause.

mod guard;
mod predictor;
#[cfg(test)]
mod test_helpers;
#[cfg(test)]
mod tests;

pub use guard::{DropoutParams, DropoutPolicy, MeasurementGuard, Sample};
pub use predictor::NominalPredictor;

use crate::{
    CompositeController, CompositeLimits, CompositeParams, ControlLaw, ControllerInputs,
    NominalArm, NominalJoint, ParamError, PlanPoint, RnnDsc, RnnDscParams, SineReference, SpPlant,
    SpRnnDsc, SpRnnDscParams, StartParams, StartPlan, VelocityEstimator,
};

/// Measured-state and reference inputs, in this order, n each: q, dq, qf, dqf,
/// q_ref, dq_ref, ddq_ref.
pub const N_SIGNALS: usize = 7;

/// The input blocks of [`Controller::set_inputs`] in their order: name, unit
/// and what each is (the external reference used when
/// [`ControllerParams::external_reference`]).
pub const SIGNALS: [(&str, &str, &str); N_SIGNALS] = [
    ("q", "rad", "measured link angle"),
    ("dq", "rad/s", "measured link velocity"),
    ("qf", "rad", "measured motor angle (link side)"),
    ("dqf", "rad/s", "measured motor velocity"),
    (
        "q_ref",
        "rad",
        "external reference angle (used when external_reference)",
    ),
    (
        "dq_ref",
        "rad/s",
        "external reference velocity (used when external_reference)",
    ),
    (
        "ddq_ref",
        "rad/s2",
        "external reference acceleration (used when external_reference)",
    ),
];

/// The oldest measurement the prediction carries forward, in steps.
pub const MAX_AGE_STEPS: usize = 32;

/// The window after the first sample in which an inconsistent sample restarts
/// the controller (s).
pub const START_CHECK_WINDOW: f64 = 0.5;

/// How far a sample's positions may be from the prediction of the previous
/// sample before the start is taken as inconsistent (rad): far above encoder
/// noise and a step's prediction error, far below a start pose.
pub const START_JUMP: f64 = 0.01;

/// How far the built-in reference's offset (the pose it moves about, where a
/// robot-file build's robot starts) must be from a sample at 0, on some
/// joint, for the sample to be taken for a master's unset connections (rad).
pub const UNSET_START_DISTANCE: f64 = 0.1;

/// Samples taken for a master's unset connections at most: the zeros reach
/// the controller through at most this many FMUs with direct feedthrough
/// (each adds a sample in a Jacobi master); a robot that does stand at 0 is
/// then restarted from.
pub const UNSET_SAMPLES_MAX: usize = 3;

/// Restarts at most in a run (a sensor that keeps jumping is not a start).
pub const MAX_RESTARTS: u32 = 3;

/// When `u` is computed relative to the inputs (module documentation).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum OutputTiming {
    /// `u` at `t_k` from the step that ends at `t_k`, on the inputs of `t_{k-1}`
    /// carried forward (no direct feedthrough).
    Sampled,
    /// `u` at `t_k` from the inputs set at `t_k` (direct feedthrough).
    Feedthrough,
}

/// Which law a controller runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LawKind {
    /// The singular-perturbation RNN-DSC ([`SpRnnDsc`]: the FMU's `law = 1`,
    /// parameters `sp.*`), the law for a real loop.
    Sp,
    /// The paper's RNN-DSC ([`RnnDsc`]: `law = 2`, parameters `paper.*`).
    Paper,
    /// The composite baseline.
    Composite,
}

impl LawKind {
    /// The timing the law is designed for.
    pub fn own_timing(self) -> OutputTiming {
        match self {
            LawKind::Sp | LawKind::Composite => OutputTiming::Sampled,
            LawKind::Paper => OutputTiming::Feedthrough,
        }
    }
}

/// The default torque limit of an RNN-DSC controller (N m): the paper
/// robot's actuator range used throughout the real-loop studies.
pub const DEFAULT_U_MAX: f64 = 50.0;

/// The default bound on the tracking error `|q - q_cmd|` (rad).
pub const DEFAULT_E_MAX: f64 = 1.0;

/// Default bandwidth of the velocity estimator (rad/s).
pub const DEFAULT_VELOCITY_BANDWIDTH: f64 = 200.0;

/// Everything a controller is built from: the controller's own settings and
/// each law's parameters (those of the laws not selected are kept, unused).
#[derive(Debug, Clone, PartialEq)]
pub struct ControllerParams {
    /// Number of joints.
    pub n: usize,
    pub law: LawKind,
    /// The singular-perturbation RNN-DSC's own parameters (`sp.*`).
    pub sp: SpRnnDscParams,
    /// The paper's RNN-DSC; its `n`, `seed` and loop gains are the
    /// controller's (`n`, `seed`, the nominal model), set when it is built.
    pub paper: RnnDscParams,
    /// The composite baseline, its integrator (the limit is `u_max`) and
    /// whether the planned start's torque replaces its rigid feedforward.
    pub composite: CompositeParams,
    pub composite_limits: CompositeLimits,
    pub plan_feedforward: bool,
    /// Seed of the initial network weights (either RNN-DSC law).
    pub seed: u64,
    /// The reference: the q_ref, dq_ref, ddq_ref inputs, else the built-in sines.
    pub external_reference: bool,
    pub refs: Vec<SineReference>,
    /// Torque limit per joint (N m; `+inf`: none).
    pub u_max: Vec<f64>,
    /// The nominal model per joint: the start plan, the prediction, the RNN-DSC
    /// laws' loop gains and slow models.
    pub nominal: Vec<NominalJoint>,
    /// Whether the law tracks a planned start (with `start`), used when every
    /// `u_max` is finite and the reference is the built-in one.
    pub start_shaping: bool,
    /// Whether the law is given the built-in reference's flat point as
    /// feedforward outside the planned start ([`NominalJoint::flat_point`]:
    /// the nominal elastic joint's input and motor state along the
    /// reference): the singular-perturbation RNN-DSC by default, the
    /// composite when asked (it then takes it as its plan feedforward).
    pub reference_feedforward: bool,
    /// The links' coupled rigid-body model (the robot file's), if the
    /// controller carries one: with `coupled_feedforward` (the default) the
    /// flat point fed forward is the whole arm's ([`NominalArm::flat_point`]),
    /// else each joint's own. Chosen on the tuning family (Gauss-Seidel,
    /// behind the sensors, the RNN-DSC's worst joint over 2-10 s): median
    /// 1.6e-8 against 1.0e-7 per joint, largest 7.7e-8 against 1.9e-6; with
    /// 2 kg unknown 39 of 40 arms within 1e-5 against 38.
    pub arm: Option<NominalArm>,
    pub coupled_feedforward: bool,
    pub start: StartParams,
    /// Velocities estimated from the positions (with `velocity_bandwidth`)
    /// instead of the measured ones.
    pub velocity_estimation: bool,
    pub velocity_bandwidth: f64,
    pub dropouts: DropoutParams,
    /// `None`: the law's own ([`LawKind::own_timing`]).
    pub timing: Option<OutputTiming>,
    /// The tracking error `|q - q_cmd|` past which the loop is lost (rad).
    pub e_max: f64,
}

impl ControllerParams {
    /// The defaults of an RNN-DSC controller of `n` joints: the real-loop law,
    /// `u_max` = [`DEFAULT_U_MAX`], the nominal model of
    /// [`NominalJoint::for_joints`], the built-in reference, the shaped start
    /// on a single joint (a robot-file build's design turns it on for any
    /// number: `RobotDesign::rnn_dsc_gains`).
    pub fn rnn_dsc(n: usize) -> Self {
        let slow = CompositeParams::single_link(crate::SlowLaw::ComputedTorque);
        Self {
            n,
            law: LawKind::Sp,
            sp: SpRnnDscParams::for_joints(n),
            paper: RnnDscParams {
                gain_s2: vec![1.0; n],
                loop_inertia: vec![0.0; n],
                ..RnnDscParams::for_joints(n, 100.0)
            },
            composite: slow.for_joints(n),
            composite_limits: CompositeLimits::none(n),
            plan_feedforward: false,
            seed: 0,
            external_reference: false,
            refs: vec![SineReference::default(); n],
            u_max: vec![DEFAULT_U_MAX; n],
            nominal: NominalJoint::for_joints(n),
            start_shaping: n == 1,
            reference_feedforward: true,
            arm: None,
            coupled_feedforward: true,
            start: StartParams::default(),
            velocity_estimation: false,
            velocity_bandwidth: DEFAULT_VELOCITY_BANDWIDTH,
            dropouts: DropoutParams::default(),
            timing: None,
            e_max: DEFAULT_E_MAX,
        }
    }

    /// The defaults of a composite controller of `n` joints: computed torque
    /// on the paper's slow model, no limit, no integrator, no shaped start.
    pub fn composite(n: usize) -> Self {
        Self {
            law: LawKind::Composite,
            u_max: vec![f64::INFINITY; n],
            start_shaping: false,
            reference_feedforward: false,
            ..Self::rnn_dsc(n)
        }
    }

    /// The timing in force.
    pub fn timing(&self) -> OutputTiming {
        self.timing.unwrap_or_else(|| self.law.own_timing())
    }

    /// Whether the law tracks a planned start: `start_shaping`, every `u_max`
    /// finite and the built-in reference.
    pub fn shapes_the_start(&self) -> bool {
        self.start_shaping && !self.external_reference && self.u_max.iter().all(|u| u.is_finite())
    }

    /// Builds the law (validating its parameters against `n`, the nominal
    /// model and the limit).
    pub fn build_law(&self) -> Result<Box<dyn ControlLaw>, ParamError> {
        let n = self.n;
        Ok(match self.law {
            LawKind::Sp => {
                let plant = SpPlant::of_joints(&self.nominal, &self.u_max);
                Box::new(SpRnnDsc::new(self.sp.clone(), plant, self.seed)?)
            }
            LawKind::Paper => {
                let loop_gains = self
                    .nominal
                    .iter()
                    .zip(&self.paper.k_nom)
                    .enumerate()
                    .map(|(i, (j, k))| {
                        let m = match self.paper.loop_inertia.get(i) {
                            Some(&m) if m > 0.0 => m,
                            _ => j.inertia,
                        };
                        [j.k / (k * m), k / j.j]
                    })
                    .collect();
                let p = RnnDscParams {
                    n,
                    seed: self.seed,
                    loop_gains,
                    ..self.paper.clone()
                };
                Box::new(RnnDsc::with_limit(p, self.u_max.clone())?)
            }
            LawKind::Composite => {
                if self.plan_feedforward && !self.start_shaping {
                    return Err(ParamError::new(
                        "start_feedforward",
                        "needs start_shaping = true (the plan whose torque it feeds forward)",
                    ));
                }
                let limits = CompositeLimits {
                    u_max: self.u_max.clone(),
                    ..self.composite_limits.clone()
                };
                let law = CompositeController::with_limits(self.composite.clone(), limits)?
                    .with_motor_inertia(self.nominal.iter().map(|j| j.j).collect())?;
                Box::new(law.with_plan_feedforward(
                    (self.plan_feedforward && self.shapes_the_start())
                        || self.reference_feedforward,
                ))
            }
        })
    }

    /// `q_d` of joint `i` at `t` before a pipeline runs (its first sample):
    /// the external reference angle `q_ref` as set, else the built-in sine.
    pub fn reference_before_start(&self, i: usize, t: f64, q_ref: f64) -> f64 {
        if self.external_reference {
            q_ref
        } else {
            self.refs[i].eval(t).0
        }
    }

    /// Checks the controller-level settings; the error names the FMU variable.
    pub fn validate(&self) -> Result<(), ParamError> {
        let n = self.n;
        if n == 0 {
            return Err(ParamError::new("n", "must be >= 1"));
        }
        crate::per_joint("u_max", &self.u_max, n, crate::positive_or_infinite)?;
        if self.nominal.len() != n || self.refs.len() != n {
            return Err(ParamError::new(
                "n",
                format!("the nominal model and the reference need {n} joints"),
            ));
        }
        for (i, j) in self.nominal.iter().enumerate() {
            j.validate(i)?;
        }
        if let Some(arm) = &self.arm {
            if arm.n() != n {
                return Err(ParamError::new(
                    "n",
                    format!("the controller has {n} joints, its robot model {}", arm.n()),
                ));
            }
        }
        if self.velocity_estimation {
            crate::positive("velocity_bandwidth", self.velocity_bandwidth)?;
        }
        crate::positive_or_infinite("e_max", self.e_max)?;
        if self.dropouts.limit == 0 {
            return Err(ParamError::new("dropout_limit", "must be >= 1"));
        }
        self.start.validate()
    }
}

/// Why a step did not complete.
#[derive(Debug, Clone, PartialEq)]
pub enum StepError {
    /// The step cannot be taken at all (a step size outside the law's domain,
    /// a dropout with the `error` policy): the run cannot go on.
    Refused(String),
    /// The step was taken and its result is not usable (the loop is lost, a
    /// value is not finite, too many dropouts in a row).
    Discard(String),
}

/// The outcome of a completed step that the master should hear of.
#[derive(Debug, Clone, PartialEq)]
pub enum StepNote {
    /// Nothing to report.
    None,
    /// A measured value was held or the controller restarted (the text says which).
    Warning(String),
    /// The step went as it should, for a reason worth a log line: the
    /// sample was a master's unset connections, stood in for.
    Event(String),
}

/// A torque commanded over `[t, t + dt)`.
#[derive(Debug, Clone)]
struct Applied {
    t: f64,
    dt: f64,
    u: Vec<f64>,
}

/// The controller (module documentation).
#[derive(Clone)]
pub struct Controller {
    p: ControllerParams,
    timing: OutputTiming,
    shaping: bool,
    law: Box<dyn ControlLaw>,
    estimator: Option<VelocityEstimator>,
    predictor: NominalPredictor,
    guard: MeasurementGuard,
    /// The last communication step and the law's step domain (checked when it changes).
    h: f64,
    /// Raw inputs as set: q, dq, qf, dqf, q_ref, dq_ref, ddq_ref (n each).
    inputs: Vec<f64>,
    /// `t_meas` as set.
    stamp: f64,
    /// The inputs after the dropout guard, and what the guard found.
    valid: Vec<f64>,
    sample: Sample,
    /// The state at the sample's time (velocities estimated when on): q, dq, qf, dqf.
    sampled: Vec<f64>,
    /// The time the sample was taken.
    sampled_at: f64,
    /// The previous committed sample and its time (NaN: none), for the start check.
    previous: Vec<f64>,
    previous_at: f64,
    /// The state the law acts on (the sample, or its prediction).
    state: Vec<f64>,
    /// q_d, dq_d, ddq_d and the command q_cmd, dq_cmd, ddq_cmd at `time`.
    reference: Vec<f64>,
    command: Vec<f64>,
    plan: Option<StartPlan>,
    plan_fixed: bool,
    /// The nominal point fed forward to a law that takes one: the state
    /// `x` (4n), the input `u` (n) and `q''` (n) of the planned start, or of
    /// the reference's flat point ([`NominalJoint::flat_point`]).
    plan_buf: (Vec<f64>, Vec<f64>, Vec<f64>),
    /// The built-in reference's derivatives `[q, q', q'', q''', q'''']` per
    /// joint at `time`, and the arm's link torques with their rates there.
    path: Vec<[f64; 5]>,
    arm_tau: Vec<[f64; 3]>,
    /// The torques commanded, oldest first, at most MAX_AGE_STEPS + 1.
    applied: std::collections::VecDeque<Applied>,
    u: Vec<f64>,
    /// Whether `u`, `reference` and `command` belong to `time` (and, with
    /// feedthrough, to the current inputs).
    outputs_valid: bool,
    /// Sampled timing: `u` was fixed by the last step (no longer follows the inputs).
    u_fixed: bool,
    time: f64,
    /// Time of the first sample (NaN before it) and the restarts so far.
    first_at: f64,
    restarts: u32,
    /// Whether a sample has been consistent with its predecessor since the
    /// start (or the last restart): the tracking check applies from then on.
    consistent: bool,
    /// Whether a measured sample has arrived; until one does, a sample of a
    /// master's unset connections is replaced by the expected state
    /// ([`Controller::stand_in_for_unset`]), and whether the current one was.
    measured: bool,
    stand_in: bool,
    stand_ins: usize,
    /// Whether the first measured sample after stand-ins has been checked
    /// for a first step the robot went without torque in
    /// ([`Controller::check_zero_start`]); what is left to return of that
    /// step's impulse per joint (N m s), and what `u` adds of it (N m).
    zero_start_checked: bool,
    lost_impulse: Vec<f64>,
    impulse_pending: bool,
    impulse_in_u: bool,
    impulse_added: Vec<f64>,
    /// The smallest |q - q_cmd| per joint since then (INF before).
    best_error: Vec<f64>,
    /// Scratch of the estimator and of the start check.
    est: [Vec<f64>; 3],
    scratch: Vec<f64>,
    /// The communication point the inputs were sampled at (the external
    /// reference is carried from there to the point the law acts at).
    sample_point: f64,
}

impl Controller {
    /// Builds the controller at `start_time` (the parameters validated, the
    /// start plan's settings checked on the nominal model).
    pub fn new(p: ControllerParams, start_time: f64) -> Result<Self, ParamError> {
        p.validate()?;
        let n = p.n;
        let law = p.build_law()?;
        let estimator = if p.velocity_estimation {
            Some(
                VelocityEstimator::new(2 * n, p.velocity_bandwidth)?
                    .with_bandwidth_per_step(law.velocity_estimate_bandwidth_per_step()),
            )
        } else {
            None
        };
        let shaping = p.shapes_the_start();
        if shaping {
            StartPlan::check(&p.nominal, &p.u_max, p.start, &vec![0.0; n])?;
        }
        let mut c = Controller {
            timing: p.timing(),
            shaping,
            law,
            estimator,
            predictor: match &p.arm {
                // The real-loop law on its arm's coupled model; the composite
                // (which lost arms of the tuning family on it) and the paper's
                // law joint by joint.
                Some(arm) if p.law == LawKind::Sp => NominalPredictor::with_arm(&p.nominal, arm),
                _ => NominalPredictor::new(&p.nominal),
            },
            guard: MeasurementGuard::new(&vec![0.0; N_SIGNALS * n]),
            h: f64::NAN,
            inputs: vec![0.0; N_SIGNALS * n],
            stamp: f64::NEG_INFINITY,
            valid: vec![0.0; N_SIGNALS * n],
            sample: Sample::Clean,
            sampled: vec![0.0; 4 * n],
            sampled_at: start_time,
            previous: vec![0.0; 4 * n],
            previous_at: f64::NAN,
            state: vec![0.0; 4 * n],
            reference: vec![0.0; 3 * n],
            command: vec![0.0; 3 * n],
            plan: None,
            plan_fixed: false,
            plan_buf: (vec![0.0; 4 * n], vec![0.0; n], vec![0.0; n]),
            path: vec![[0.0; 5]; n],
            arm_tau: vec![[0.0; 3]; n],
            applied: std::collections::VecDeque::with_capacity(MAX_AGE_STEPS + 2),
            u: vec![0.0; n],
            outputs_valid: false,
            u_fixed: false,
            time: start_time,
            first_at: f64::NAN,
            restarts: 0,
            consistent: false,
            measured: false,
            stand_in: false,
            stand_ins: 0,
            zero_start_checked: false,
            lost_impulse: vec![0.0; n],
            impulse_pending: false,
            impulse_in_u: false,
            impulse_added: vec![0.0; n],
            best_error: vec![f64::INFINITY; n],
            est: [vec![0.0; 2 * n], vec![0.0; 2 * n], vec![0.0; 2 * n]],
            scratch: vec![0.0; 4 * n],
            sample_point: start_time,
            p,
        };
        c.reference_at(start_time);
        Ok(c)
    }

    /// Parameters.
    pub fn params(&self) -> &ControllerParams {
        &self.p
    }

    /// Number of joints.
    pub fn n(&self) -> usize {
        self.p.n
    }

    /// The timing in force.
    pub fn timing(&self) -> OutputTiming {
        self.timing
    }

    /// The law.
    pub fn law(&self) -> &dyn ControlLaw {
        self.law.as_ref()
    }

    /// Current time (the communication point the outputs belong to).
    pub fn time(&self) -> f64 {
        self.time
    }

    /// Input `k` (layout of [`N_SIGNALS`]) as set.
    pub fn input(&self, k: usize) -> f64 {
        self.inputs[k]
    }

    /// Sets input `k` (any value: a non-finite one is a dropout).
    pub fn set_input(&mut self, k: usize, v: f64) {
        self.inputs[k] = v;
        if !self.u_fixed {
            self.outputs_valid = false;
        }
    }

    /// Sets all `7 n` inputs at once.
    pub fn set_inputs(&mut self, v: &[f64]) {
        self.inputs.copy_from_slice(v);
        if !self.u_fixed {
            self.outputs_valid = false;
        }
    }

    /// The time stamp of the measured inputs as set (`t_meas`).
    pub fn stamp(&self) -> f64 {
        self.stamp
    }

    /// Sets the time stamp of the measured inputs (`t_meas`; anything outside
    /// the last [`MAX_AGE_STEPS`] steps means none).
    pub fn set_stamp(&mut self, t: f64) {
        self.stamp = t;
        if !self.u_fixed {
            self.outputs_valid = false;
        }
    }

    /// The state the law acted on at the last output: the sample, or with the
    /// sampled timing its prediction to the time the torque acts at
    /// (`[q, dq, qf, dqf]`, n each).
    pub fn state(&self) -> &[f64] {
        &self.state
    }

    /// Samples with a held measured value since the start.
    pub fn dropouts(&self) -> u64 {
        self.guard.total()
    }

    /// Restarts after an inconsistent start so far.
    pub fn restarts(&self) -> u32 {
        self.restarts
    }

    /// `u` at the current time (the torque to apply until the next point).
    /// With feedthrough timing, and before the first step, it follows the
    /// inputs as set; a non-finite law output leaves the last one and is
    /// reported by the next step.
    pub fn u(&mut self) -> &[f64] {
        let _ = self.update_outputs();
        &self.u
    }

    /// The reference q_d at the current time (n).
    pub fn q_d(&mut self) -> &[f64] {
        let _ = self.update_outputs();
        &self.reference[..self.p.n]
    }

    /// The command the law tracks at the current time (n): the planned start, else q_d.
    pub fn q_cmd(&mut self) -> &[f64] {
        let _ = self.update_outputs();
        &self.command[..self.p.n]
    }

    /// The tracking error q - q_d of joint `i` at the current time (the
    /// measured q as set, a dropout held).
    pub fn e(&mut self, i: usize) -> f64 {
        let _ = self.update_outputs();
        let q = if self.inputs[i].is_finite() {
            self.inputs[i]
        } else {
            self.valid[i]
        };
        q - self.reference[i]
    }

    /// The age of the measurement at `t` from the stamp (0: none usable).
    fn age(&self, t: f64) -> f64 {
        let a = t - self.stamp;
        let window = MAX_AGE_STEPS as f64 * if self.h.is_nan() { 0.0 } else { self.h };
        if a.is_finite() && a >= 0.0 && a <= window * (1.0 + 1e-9) {
            a
        } else {
            0.0
        }
    }

    /// The reference at `t` (built-in, or the external inputs after the guard).
    fn reference_at(&mut self, t: f64) {
        let n = self.p.n;
        if self.p.external_reference {
            // Carried from the point it was set at to t on its own derivatives.
            let dt = t - self.sample_point;
            for i in 0..n {
                let (q, dq, ddq) = (
                    self.valid[4 * n + i],
                    self.valid[5 * n + i],
                    self.valid[6 * n + i],
                );
                self.reference[i] = q + dt * dq + 0.5 * dt * dt * ddq;
                self.reference[n + i] = dq + dt * ddq;
                self.reference[2 * n + i] = ddq;
            }
        } else {
            for (i, (d, r)) in self.path.iter_mut().zip(&self.p.refs).enumerate() {
                *d = r.derivatives(t);
                for k in 0..3 {
                    self.reference[k * n + i] = d[k];
                }
            }
        }
    }

    /// Filters the inputs, estimates the velocities and stamps the sample.
    fn take_sample(&mut self) {
        let n = self.p.n;
        let p_ext = self.p.external_reference;
        self.sample = self
            .guard
            .filter(&self.inputs, |k| k < 4 * n || p_ext, &mut self.valid);
        self.sampled_at = self.time - self.age(self.time);
        self.stand_in = !self.measured && self.stand_in_for_unset();
        self.measured |= !self.stand_in;
        self.sampled.copy_from_slice(&self.valid[..4 * n]);
        if let Some(e) = &mut self.estimator {
            let [y, pos, vel] = &mut self.est;
            y[..n].copy_from_slice(&self.valid[..n]);
            y[n..].copy_from_slice(&self.valid[2 * n..3 * n]);
            e.estimate(y, pos, vel);
            self.sampled[n..2 * n].copy_from_slice(&vel[..n]);
            self.sampled[3 * n..].copy_from_slice(&vel[n..]);
        }
        self.sample_point = self.time;
    }

    /// Before the first measurement: whether the sample is a master's unset
    /// connections (every `q` and `qf` within [`START_JUMP`] of 0 while the
    /// built-in reference's offset is more than [`UNSET_START_DISTANCE`] from
    /// there on some joint); if so, its state is replaced by the expected one
    /// ([`Self::expected_state`]), so that the law, the estimator and the
    /// start plan begin as they would from the robot's own first sample. A
    /// robot that does stand at 0 is restarted from after
    /// [`UNSET_SAMPLES_MAX`] samples.
    fn stand_in_for_unset(&mut self) -> bool {
        let n = self.p.n;
        if self.p.external_reference || self.stand_ins >= UNSET_SAMPLES_MAX {
            return false;
        }
        let v = &self.valid;
        let at_zero = (0..n).all(|i| v[i].abs() <= START_JUMP && v[2 * n + i].abs() <= START_JUMP);
        let posed = self
            .p
            .refs
            .iter()
            .any(|r| r.offset.abs() > UNSET_START_DISTANCE);
        if !(at_zero && posed) {
            return false;
        }
        let mut x = std::mem::take(&mut self.scratch);
        self.expected_state(&mut x);
        self.valid[..4 * n].copy_from_slice(&x);
        self.scratch = x;
        true
    }

    /// The state `x` (4n) the robot is expected in at the sample's time
    /// before any measurement: the previous (stand-in) sample carried forward
    /// under the commanded torques; at the first, at rest at the built-in
    /// reference's offset with its motors where its links are, as a plant
    /// started from a pose is.
    fn expected_state(&mut self, x: &mut [f64]) {
        if !self.previous_at.is_nan() {
            x.copy_from_slice(&self.previous);
            self.predict(x, self.previous_at, self.sampled_at);
            return;
        }
        self.start_pose(x);
    }

    /// At rest at the built-in reference's offset with the motors where the
    /// links are, as a plant started from a pose is.
    fn start_pose(&self, x: &mut [f64]) {
        let n = self.p.n;
        x.fill(0.0);
        for (i, r) in self.p.refs.iter().enumerate() {
            x[i] = r.offset;
            x[2 * n + i] = r.offset;
        }
    }

    /// At the first measured sample after stand-ins for a master's unset
    /// connections: whether the robot went without torque in the first
    /// step. A master that starts every connection at 0 (fmpy's
    /// `simulate_ssp`) hands the plant 0 for its first step as it hands the
    /// controller zeros; a master that sets the controller's output before
    /// the plant steps does not. The measured motor velocities decide: they
    /// are compared with the prediction from the start pose under the
    /// torques commanded and with the same but the first step's at 0 (the
    /// two differ by that step's impulse over the motor inertias). If the
    /// robot went without, the history takes the 0 (later predictions start
    /// from what the robot got) and the impulse is returned over the next
    /// steps ([`Self::return_impulse`]). Not with estimated velocities (a
    /// loop that estimates them may not measure them).
    fn check_zero_start(&mut self) {
        self.zero_start_checked = true;
        let n = self.p.n;
        let first_step = matches!(self.applied.front(), Some(a) if a.t == self.first_at);
        if self.estimator.is_some() || !first_step {
            return;
        }
        let mut commanded = vec![0.0; 4 * n];
        self.start_pose(&mut commanded);
        let mut without = commanded.clone();
        self.predict(&mut commanded, self.first_at, self.sampled_at);
        let u0 = std::mem::replace(&mut self.applied[0].u, vec![0.0; n]);
        self.predict(&mut without, self.first_at, self.sampled_at);
        let miss = |x: &[f64]| -> f64 {
            (3 * n..4 * n)
                .map(|k| (self.sampled[k] - x[k]).powi(2))
                .sum()
        };
        if miss(&without) < miss(&commanded) {
            let dt = self.applied[0].dt;
            for (l, u) in self.lost_impulse.iter_mut().zip(&u0) {
                *l = u * dt;
            }
            self.impulse_pending = true;
        } else {
            self.applied[0].u = u0;
        }
    }

    /// Adds what is left of the impulse a first step lost
    /// ([`Self::check_zero_start`]) to `u`, all of it over this step where
    /// the torque limit leaves room, else up to the limit (the rest in the
    /// steps after, until [`START_CHECK_WINDOW`] after the first sample).
    fn return_impulse(&mut self) {
        self.impulse_in_u = self.impulse_pending && self.h > 0.0;
        if !self.impulse_in_u {
            return;
        }
        for (((u, l), m), a) in self
            .u
            .iter_mut()
            .zip(&self.lost_impulse)
            .zip(&self.p.u_max)
            .zip(&mut self.impulse_added)
        {
            let with = (*u + l / self.h).clamp(-m, *m);
            *a = with - *u;
            *u = with;
        }
    }

    /// Takes what the torque just recorded returned off the impulse left
    /// ([`Self::return_impulse`]).
    fn impulse_returned(&mut self, h: f64) {
        self.impulse_in_u = false;
        let mut left = false;
        for (l, a) in self.lost_impulse.iter_mut().zip(&self.impulse_added) {
            // All of it when the whole was added.
            *l = if (a * h - *l).abs() <= 1e-12 * l.abs() {
                0.0
            } else {
                *l - a * h
            };
            left |= *l != 0.0;
        }
        if !left || self.time - self.first_at > START_CHECK_WINDOW {
            self.impulse_pending = false;
            self.lost_impulse.fill(0.0);
        }
    }

    /// Carries the state `x` (4n, at `from`) forward to `to` under the
    /// commanded torques (those before the oldest kept are the oldest's).
    fn predict(&mut self, x: &mut [f64], from: f64, to: f64) {
        // The history is in time order: the segments that end by `from`
        // (all but the last one or two of a full history) contribute nothing.
        let first = self
            .applied
            .iter()
            .rposition(|seg| seg.t + seg.dt <= from)
            .map_or(0, |k| k + 1);
        let mut s = from;
        for seg in self.applied.range(first..) {
            let end = (seg.t + seg.dt).min(to);
            let dt = end - s.max(seg.t).max(s);
            if end <= s + 1e-12 * seg.dt || dt <= 0.0 {
                continue;
            }
            self.predictor.advance_all(x, &seg.u, dt);
            s = end;
        }
    }

    /// The start check: whether the sample jumped from the prediction of the
    /// previous one (inconsistent first samples); `None` without a previous
    /// sample. Past the start window, or after the last restart allowed, every
    /// sample counts as consistent.
    fn jumped(&mut self) -> Option<bool> {
        let n = self.p.n;
        if self.previous_at.is_nan() {
            return None;
        }
        if self.restarts >= MAX_RESTARTS || self.time - self.first_at > START_CHECK_WINDOW {
            return Some(false);
        }
        let mut x = std::mem::take(&mut self.scratch);
        x.copy_from_slice(&self.previous);
        self.predict(&mut x, self.previous_at, self.sampled_at);
        let jumped = (0..n).any(|i| {
            (self.sampled[i] - x[i]).abs() > START_JUMP
                || (self.sampled[2 * n + i] - x[2 * n + i]).abs() > START_JUMP
        });
        self.scratch = x;
        Some(jumped)
    }

    /// Begins again from the current sample as from a first one.
    fn restart(&mut self) {
        self.law.reset();
        self.h = f64::NAN;
        if let Some(e) = &mut self.estimator {
            e.reset();
        }
        self.plan = None;
        self.plan_fixed = false;
        self.applied.clear();
        self.previous_at = f64::NAN;
        self.first_at = self.time;
        self.restarts += 1;
        self.consistent = false;
        self.best_error.fill(f64::INFINITY);
        self.impulse_pending = false;
        self.take_sample();
    }

    /// The command at the current time: the planned start (made from the
    /// sample until the first step fixes it), else the reference; and, for a
    /// law that takes a nominal point as feedforward, the plan's while it
    /// lasts, else (with `reference_feedforward` and the built-in reference)
    /// the reference's flat point.
    fn command_at(&mut self) {
        let n = self.p.n;
        let time = self.time;
        let mut planned = false;
        if self.shaping {
            // Until the first step fixes it, the plan follows the sample; a
            // plan from this very sample and time (outputs read again before
            // the step) is kept rather than solved again.
            if !self.plan_fixed
                && !matches!(&self.plan, Some(p) if p.made_from(time, &self.sampled))
            {
                let x = &self.sampled;
                let plan = StartPlan::new(
                    &self.p.nominal,
                    &self.p.refs,
                    &self.p.u_max,
                    self.p.start,
                    self.time,
                    &x[..n],
                    &x[n..2 * n],
                    &x[2 * n..3 * n],
                    &x[3 * n..],
                );
                // The settings were checked at construction; only a non-finite
                // sample can fail, and the guard passes none.
                self.plan = plan.ok();
            }
            match &mut self.plan {
                Some(plan) => {
                    let (q, rest) = self.command.split_at_mut(n);
                    let (dq, ddq) = rest.split_at_mut(n);
                    plan.eval(time, q, dq, ddq);
                }
                None => self.command.copy_from_slice(&self.reference),
            }
        } else {
            self.command.copy_from_slice(&self.reference);
        }
        if !self.law.uses_plan_feedforward() {
            return;
        }
        let (x, u, ddq) = &mut self.plan_buf;
        if let Some(plan) = self.plan.as_mut() {
            planned = plan.planned(time, x, u);
            ddq.copy_from_slice(&self.command[2 * n..3 * n]);
        }
        let flat = !planned && self.p.reference_feedforward && !self.p.external_reference;
        if flat {
            // `path` is the reference's at `time` (reference_at ran first).
            for (d, a) in ddq.iter_mut().zip(&self.path) {
                *d = a[2];
            }
            match &self.p.arm {
                Some(arm) if self.p.coupled_feedforward => {
                    arm.flat_point(&self.p.nominal, &self.path, &mut self.arm_tau, u, x)
                }
                _ => {
                    for (i, (nom, d)) in self.p.nominal.iter().zip(&self.path).enumerate() {
                        let (ui, xi) = nom.flat_point(d);
                        u[i] = ui;
                        for (m, v) in xi.into_iter().enumerate() {
                            x[m * n + i] = v;
                        }
                    }
                }
            }
        }
        self.law
            .set_planned_start((planned || flat).then_some(PlanPoint {
                u,
                x,
                ddq,
                reference: flat,
            }));
    }

    /// `u` from the law for the state `self.state` at the current time.
    fn law_output(&mut self) -> Result<(), crate::NonFinite> {
        let n = self.p.n;
        self.reference_at(self.time);
        self.command_at();
        let c = &self.command;
        let inp = ControllerInputs::from_state(
            self.time,
            &self.state,
            &c[..n],
            &c[n..2 * n],
            &c[2 * n..],
        );
        self.law.output(&inp, &mut self.u)?;
        self.return_impulse();
        Ok(())
    }

    /// `u`, the reference and the command for the inputs as set (feedthrough,
    /// or sampled before the first step).
    fn update_outputs(&mut self) -> Result<(), crate::NonFinite> {
        if self.outputs_valid {
            return Ok(());
        }
        self.take_sample();
        let mut x = std::mem::take(&mut self.state);
        x.copy_from_slice(&self.sampled);
        if self.sampled_at < self.time {
            self.predict(&mut x, self.sampled_at, self.time);
        }
        self.state = x;
        let r = self.law_output();
        self.outputs_valid = r.is_ok();
        r
    }

    /// Refuses a step outside the law's domain (when the step changes).
    fn check_step(&mut self, h: f64) -> Result<(), StepError> {
        if h.to_bits() == self.h.to_bits() {
            return Ok(());
        }
        let (lo, hi) = self.law.step_domain();
        if !(h >= lo * (1.0 - 1e-9) && h <= hi * (1.0 + 1e-9)) {
            return Err(StepError::Refused(format!(
                "communication step {h} s is outside the step domain of the {} with these parameters ({lo:.2e} s to {hi:.2e} s)",
                self.law.name()
            )));
        }
        self.law.set_step(h).map_err(StepError::Refused)?;
        self.predictor.set_step(h);
        self.h = h;
        Ok(())
    }

    /// The loop-lost check on the sample: `|q - q_cmd|` at most `e_max`
    /// above the smallest it has been since the start check passed (a start
    /// far from the command is not a lost loop; an error that grows by
    /// `e_max` is). Updates the smallest errors.
    fn check_tracking(&mut self) -> Result<(), StepError> {
        let n = self.p.n;
        for i in 0..n {
            let e = (self.sampled[i] - self.command[i]).abs();
            let best = self.best_error[i].min(e);
            if e.is_nan() || e > best + self.p.e_max {
                return Err(StepError::Discard(format!(
                    "the loop is lost: |q[{j}] - q_cmd[{j}]| = {e:.3} rad, more than e_max = {} rad above its smallest since the start ({best:.3} rad), at t = {}",
                    self.p.e_max,
                    self.time,
                    j = i + 1
                )));
            }
        }
        for i in 0..n {
            let e = (self.sampled[i] - self.command[i]).abs();
            self.best_error[i] = self.best_error[i].min(e);
        }
        Ok(())
    }

    /// The dropout checks of the current sample; the note of a held value.
    fn check_dropouts(&self) -> Result<StepNote, StepError> {
        let Sample::Held { first } = self.sample else {
            return Ok(StepNote::None);
        };
        let n = self.p.n;
        let name = format!(
            "{}[{}]",
            ["q", "dq", "qf", "dqf", "q_ref", "dq_ref", "ddq_ref"][first / n],
            first % n + 1
        );
        let raw = self.inputs[first];
        match self.p.dropouts.policy {
            DropoutPolicy::Error => Err(StepError::Refused(format!(
                "{name} = {raw} is not finite at t = {} (dropout_policy = error)",
                self.time
            ))),
            DropoutPolicy::Hold => {
                let run = self.guard.run_after(self.sample);
                if run > self.p.dropouts.limit {
                    Err(StepError::Discard(format!(
                        "{run} consecutive samples with a non-finite measurement (the last: {name} = {raw} at t = {}), more than dropout_limit = {}",
                        self.time, self.p.dropouts.limit
                    )))
                } else {
                    Ok(StepNote::Warning(format!(
                        "{name} = {raw} at t = {}: held at its last valid value ({run} in a row, {} in the run)",
                        self.time,
                        self.guard.total() + 1
                    )))
                }
            }
        }
    }

    /// One communication step from `t` to `t + h` with the inputs as set.
    pub fn step(&mut self, t: f64, h: f64) -> Result<StepNote, StepError> {
        self.check_step(h)?;
        self.time = t;
        if self.u_fixed {
            // u, the reference and the command are those of t, fixed by the
            // last step; the sample is the inputs set since.
            self.take_sample();
        } else {
            self.update_outputs().map_err(discard_non_finite)?;
        }
        if self.first_at.is_nan() {
            self.first_at = t;
        }
        let mut note = self.check_dropouts()?;
        if self.stand_in {
            self.stand_ins += 1;
            if matches!(note, StepNote::None) {
                note = StepNote::Event(format!(
                    "the measured state at t = {t} is a master's unset connections (every q within {START_JUMP} rad of 0, the reference's offset elsewhere): the controller acts on the robot at rest at that pose until a measurement arrives"
                ));
            }
        } else if self.stand_ins > 0 && !self.zero_start_checked {
            self.check_zero_start();
        }
        let jumped = self.jumped();
        if jumped == Some(false) {
            self.consistent = true;
        }
        if jumped == Some(true) {
            self.restart();
            self.check_step(h)?;
            self.state.copy_from_slice(&self.sampled);
            self.law_output().map_err(discard_non_finite)?;
            note = StepNote::Warning(format!(
                "the measured state at t = {t} is more than {START_JUMP} rad from where the previous sample had the robot: restarted from it (a master that starts its connections at 0 does this)"
            ));
        }
        // The loop-lost check from the first sample consistent with its
        // predecessor on (a master's zeros are not a lost loop).
        if self.consistent {
            self.check_tracking()?;
        }
        self.law.advance(h).map_err(discard_non_finite)?;
        if let Some(e) = &mut self.estimator {
            e.commit(h).map_err(StepError::Refused)?;
        }
        self.guard.commit(&self.valid, self.sample);
        if self.plan.is_some() {
            self.plan_fixed = true;
        }
        self.record_applied(t, h);
        if self.impulse_in_u {
            self.impulse_returned(h);
        }
        self.previous.copy_from_slice(&self.sampled);
        self.previous_at = self.sampled_at;
        self.time = t + h;
        match self.timing {
            OutputTiming::Feedthrough => {
                self.outputs_valid = false;
            }
            OutputTiming::Sampled => {
                let mut x = std::mem::take(&mut self.state);
                x.copy_from_slice(&self.sampled);
                self.predict(&mut x, self.sampled_at, self.time);
                self.state = x;
                self.law_output().map_err(discard_non_finite)?;
                self.u_fixed = true;
                self.outputs_valid = true;
            }
        }
        Ok(note)
    }

    /// The torque `u` commanded over `[t, t + h)` joins the history the
    /// prediction uses (the oldest entry is reused once it is full).
    fn record_applied(&mut self, t: f64, h: f64) {
        let mut seg = if self.applied.len() > MAX_AGE_STEPS {
            self.applied.pop_front().expect("full")
        } else {
            Applied {
                t,
                dt: h,
                u: vec![0.0; self.p.n],
            }
        };
        seg.t = t;
        seg.dt = h;
        seg.u.copy_from_slice(&self.u);
        self.applied.push_back(seg);
    }
}

fn discard_non_finite(e: crate::NonFinite) -> StepError {
    StepError::Discard(format!("the control law diverged: {e}"))
}

/// Tag of a serialized controller state.
const CONTROLLER_STATE_TAG: f64 = 2_024_102.0;

/// Reads the sections of a serialized controller state, refusing short input.
struct Sections<'a> {
    s: &'a [f64],
    pos: usize,
}

impl<'a> Sections<'a> {
    fn take(&mut self, len: usize) -> Result<&'a [f64], String> {
        let end = self.pos.checked_add(len).filter(|&e| e <= self.s.len());
        let Some(end) = end else {
            return Err(format!(
                "controller state ends after {} values (needs {} more)",
                self.s.len(),
                self.pos + len - self.s.len()
            ));
        };
        let r = &self.s[self.pos..end];
        self.pos = end;
        Ok(r)
    }

    fn next(&mut self) -> Result<f64, String> {
        Ok(self.take(1)?[0])
    }

    /// A section written with its length first.
    fn counted(&mut self, what: &str, max: usize) -> Result<&'a [f64], String> {
        let len = self.next()?;
        if !(len >= 0.0 && len.fract() == 0.0 && len <= max as f64) {
            return Err(format!("controller state: {what} has a length of {len}"));
        }
        self.take(len as usize)
    }
}

impl Controller {
    /// The complete mutable state as numbers (replaces `out`'s content):
    /// what [`Controller::new`] with the same parameters does not rebuild.
    pub fn write_state(&self, out: &mut Vec<f64>) {
        let n = self.p.n;
        out.clear();
        out.extend_from_slice(&[CONTROLLER_STATE_TAG, n as f64]);
        let flag = |b: bool| if b { 1.0 } else { 0.0 };
        let held = match self.sample {
            Sample::Clean => -1.0,
            Sample::Held { first } => first as f64,
        };
        out.extend_from_slice(&[
            self.time,
            self.h,
            self.stamp,
            self.sampled_at,
            self.previous_at,
            self.sample_point,
            self.first_at,
            f64::from(self.restarts),
            flag(self.u_fixed),
            flag(self.plan_fixed),
            held,
            flag(self.consistent),
            flag(self.measured),
            flag(self.stand_in),
            self.stand_ins as f64,
            flag(self.zero_start_checked),
            flag(self.impulse_pending),
            flag(self.impulse_in_u),
        ]);
        for v in [
            &self.inputs,
            &self.valid,
            &self.sampled,
            &self.previous,
            &self.state,
            &self.u,
            &self.reference,
            &self.command,
            &self.best_error,
            &self.lost_impulse,
            &self.impulse_added,
        ] {
            out.extend_from_slice(v);
        }
        match (&self.plan, self.plan_fixed) {
            (Some(p), true) => {
                out.extend_from_slice(&[1.0, p.t0()]);
                out.extend_from_slice(p.start_state());
            }
            _ => out.extend_from_slice(&[0.0, 0.0]),
        }
        out.push(self.applied.len() as f64);
        for a in &self.applied {
            out.extend_from_slice(&[a.t, a.dt]);
            out.extend_from_slice(&a.u);
        }
        let mut part = Vec::new();
        self.guard.write_state(&mut part);
        out.push(part.len() as f64);
        out.extend_from_slice(&part);
        part.clear();
        if let Some(e) = &self.estimator {
            e.write_state(&mut part);
        }
        out.push(part.len() as f64);
        out.extend_from_slice(&part);
        part.clear();
        self.law.write_state(&mut part);
        out.push(part.len() as f64);
        out.extend_from_slice(&part);
    }

    /// Restores a state written by [`Self::write_state`] of a controller
    /// built from the same parameters; anything else is refused with a message.
    pub fn read_state(&mut self, s: &[f64]) -> Result<(), String> {
        let n = self.p.n;
        let mut r = Sections { s, pos: 0 };
        let head = r.take(2)?;
        if head != [CONTROLLER_STATE_TAG, n as f64] {
            return Err(format!(
                "not a controller state for n = {n} (it starts {:?})",
                head
            ));
        }
        let sc = r.take(18)?;
        let whole = |x: f64, max: f64| x >= 0.0 && x.fract() == 0.0 && x <= max;
        if !whole(sc[14], UNSET_SAMPLES_MAX as f64) {
            return Err(format!("controller state: {} unset samples", sc[14]));
        }
        if !whole(sc[7], f64::from(MAX_RESTARTS)) {
            return Err(format!("controller state: {} restarts", sc[7]));
        }
        if !(sc[10] == -1.0 || whole(sc[10], (N_SIGNALS * n - 1) as f64)) {
            return Err(format!("controller state: held signal {}", sc[10]));
        }
        let time = sc[0];
        if !time.is_finite() {
            return Err(format!("controller state: time {time}"));
        }
        let h = sc[1];
        if !(h.is_nan() || (h.is_finite() && h > 0.0)) {
            return Err(format!("controller state: communication step {h}"));
        }
        let sizes = [
            N_SIGNALS * n,
            N_SIGNALS * n,
            4 * n,
            4 * n,
            4 * n,
            n,
            3 * n,
            3 * n,
            n,
            n,
            n,
        ];
        let mut parts = Vec::with_capacity(sizes.len());
        for len in sizes {
            parts.push(r.take(len)?);
        }
        let plan = r.take(2)?;
        let plan_state = if plan[0] == 1.0 {
            Some((plan[1], r.take(4 * n)?))
        } else {
            None
        };
        let count = r.next()?;
        if !whole(count, (MAX_AGE_STEPS + 1) as f64) {
            return Err(format!("controller state: {count} commanded torques"));
        }
        let mut applied = std::collections::VecDeque::new();
        for _ in 0..count as usize {
            let a = r.take(2 + n)?;
            if !(a.iter().all(|x| x.is_finite()) && a[1] > 0.0) {
                return Err("controller state: a commanded torque is not finite".into());
            }
            applied.push_back(Applied {
                t: a[0],
                dt: a[1],
                u: a[2..].to_vec(),
            });
        }
        let guard = r.counted("the dropout state", 2 + N_SIGNALS * n)?;
        let est = r.counted("the estimator state", 2 + 4 * n)?;
        let law = r.counted("the law state", s.len())?;
        if r.pos != s.len() {
            return Err(format!(
                "controller state has {} values after its end",
                s.len() - r.pos
            ));
        }
        // Everything read: check the parts, then commit.
        let mut c = self.clone();
        c.law.read_state(law)?;
        c.guard.read_state(guard)?;
        match (&mut c.estimator, est.is_empty()) {
            (Some(e), false) => e.read_state(est)?,
            (None, true) => {}
            _ => return Err("controller state does not match velocity_estimation".into()),
        }
        c.time = time;
        c.h = f64::NAN;
        if !h.is_nan() {
            c.check_step(h).map_err(|e| match e {
                StepError::Refused(m) | StepError::Discard(m) => m,
            })?;
        }
        c.stamp = sc[2];
        c.sampled_at = sc[3];
        c.previous_at = sc[4];
        c.sample_point = sc[5];
        c.first_at = sc[6];
        c.restarts = sc[7] as u32;
        c.u_fixed = sc[8] != 0.0;
        c.plan_fixed = sc[9] != 0.0;
        c.consistent = sc[11] != 0.0;
        c.measured = sc[12] != 0.0;
        c.stand_in = sc[13] != 0.0;
        c.stand_ins = sc[14] as usize;
        c.zero_start_checked = sc[15] != 0.0;
        c.impulse_pending = sc[16] != 0.0;
        c.impulse_in_u = sc[17] != 0.0;
        c.sample = if sc[10] < 0.0 {
            Sample::Clean
        } else {
            Sample::Held {
                first: sc[10] as usize,
            }
        };
        for (dst, src) in [
            &mut c.inputs,
            &mut c.valid,
            &mut c.sampled,
            &mut c.previous,
            &mut c.state,
            &mut c.u,
            &mut c.reference,
            &mut c.command,
            &mut c.best_error,
            &mut c.lost_impulse,
            &mut c.impulse_added,
        ]
        .into_iter()
        .zip(parts)
        {
            dst.copy_from_slice(src);
        }
        if !c
            .lost_impulse
            .iter()
            .chain(&c.impulse_added)
            .all(|x| x.is_finite())
        {
            return Err("controller state: the impulse to return is not finite".into());
        }
        c.plan = match plan_state {
            Some((t0, x)) if c.shaping => Some(
                StartPlan::new(
                    &c.p.nominal,
                    &c.p.refs,
                    &c.p.u_max,
                    c.p.start,
                    t0,
                    &x[..n],
                    &x[n..2 * n],
                    &x[2 * n..3 * n],
                    &x[3 * n..],
                )
                .map_err(|e| format!("controller state: the start plan: {e}"))?,
            ),
            Some(_) => return Err("controller state has a start plan, the controller none".into()),
            None => None,
        };
        if c.plan.is_none() {
            c.plan_fixed = false;
        }
        c.applied = applied;
        c.outputs_valid = c.u_fixed;
        if c.u_fixed {
            // The law's held values and its networks' last forward pass are
            // those of the output that fixed u: computed again from the same
            // state and command (the same u, bit for bit).
            // A law whose saved state cannot give a finite output again
            // keeps the saved u (the outputs as they were read).
            let saved = c.u.clone();
            if c.law_output().is_err() {
                c.u.copy_from_slice(&saved);
            }
        }
        *self = c;
        Ok(())
    }
}
