//! Seeded random sequences of legal and illegal calls, checked against
//! the standard's state machine ([`crate::oracle`]) call by call.
//!
//! The harness keeps its own model of the instance: machine state, time,
//! the last completed step or event (fmi2SetTime may not go before it),
//! start and stop time, which log categories are on, the FMU states the
//! master holds and their serializations, and an armed panic. For every
//! call it predicts the status (and the machine state after it) from the
//! tables and the argument rules, then compares. Values are drawn so that
//! the model itself stays well inside its domain (inputs in [-1, 1],
//! parameters at their start values, short steps): what is tested is the
//! layer, and a step may still be discarded (fmi2Discard), which the model
//! follows.

use crate::archive::{BaseType, Variable, VariableExt};
use crate::fmi::*;
use crate::instance::{Instance, Kind, Record};
use crate::oracle::{settable, St, F, STANDARD_LOG_CATEGORIES};
use crate::rng::Rng;
use std::ffi::{c_char, c_int, CString};
use std::ptr::{null, null_mut};

const CATEGORIES: [&str; 6] = STANDARD_LOG_CATEGORIES;
const EVENTS: usize = 0;
const ERROR_CAT: usize = 3;
const FATAL_CAT: usize = 4;
const ALL: usize = 5;

/// What an FMU state remembers.
#[derive(Debug, Clone, Copy)]
struct Snap {
    st: St,
    wild: bool,
    time: f64,
    earliest: f64,
    start: f64,
    stop: Option<f64>,
}

/// The harness's model of one instance.
pub struct Model {
    kind: Kind,
    st: St,
    time: f64,
    earliest: f64,
    start: f64,
    stop: Option<f64>,
    /// Inputs were set so large that the model cannot compute its outputs
    /// (see [`diverge`]): fmi2GetReal may then be fmi2Error ("non-finite").
    wild: bool,
    log: [bool; 6],
    handles: Vec<(FmuState, Snap)>,
    /// Addresses of freed states (possibly reused by the allocator).
    stale: Vec<FmuState>,
    blobs: Vec<(Vec<u8>, Snap)>,
    armed: Option<F>,
}

impl Model {
    pub fn new(kind: Kind, logging_on: bool) -> Model {
        Model {
            kind,
            st: St::Instantiated,
            time: 0.0,
            earliest: 0.0,
            start: 0.0,
            stop: None,
            wild: false,
            log: [logging_on, true, true, true, true, logging_on],
            handles: Vec::new(),
            stale: Vec::new(),
            blobs: Vec::new(),
            armed: None,
        }
    }

    fn snap(&self) -> Snap {
        Snap {
            st: self.st,
            wild: self.wild,
            time: self.time,
            earliest: self.earliest,
            start: self.start,
            stop: self.stop,
        }
    }

    fn restore(&mut self, s: Snap) {
        self.st = s.st;
        self.wild = s.wild;
        self.time = s.time;
        self.earliest = s.earliest;
        self.start = s.start;
        self.stop = s.stop;
    }

    fn logs(&self, cat: usize) -> bool {
        self.log[cat] || self.log[ALL]
    }

    fn past_stop(&self, t: f64, slack: f64) -> bool {
        self.stop
            .is_some_and(|stop| t > stop + 1e-9 * (1.0 + stop.abs()) + slack)
    }

    fn live(&self, p: FmuState) -> Option<usize> {
        self.handles.iter().position(|(h, _)| *h == p)
    }

    /// What a successful fmi2Reset does to the model.
    pub fn reset_applied(&mut self) {
        self.st = St::Instantiated;
        self.wild = false;
        self.start = 0.0;
        self.stop = None;
        self.time = 0.0;
        self.earliest = 0.0;
    }

    /// What the instance holds: live FMU states.
    pub fn live_states(&self) -> usize {
        self.handles.len()
    }

    pub fn state(&self) -> St {
        self.st
    }

    pub fn armed(&self) -> Option<F> {
        self.armed
    }
}

/// What a legal call does to the model once its status is known.
type Apply = dyn FnMut(&mut Model, Status, &Instance);

/// Statistics of a run.
#[derive(Debug, Default, Clone)]
pub struct Stats {
    pub sequences: usize,
    pub calls: usize,
    pub legal: usize,
    pub refused: usize,
    pub fatal: usize,
    pub discards: usize,
    pub references: usize,
    /// Calls made in each state (index: `St::ALL`).
    pub in_state: [usize; 9],
}

/// One call's expectation: the statuses the standard allows and what the
/// model becomes for each.
enum Outcome {
    /// fmi2Error; the instance enters the Error state.
    Refused,
    /// The call is legal; `ok` is applied on fmi2OK (or the listed
    /// statuses).
    Legal(&'static [Status]),
}

/// The variables of an FMU, sorted by what the generator does with them.
pub struct Vars {
    all: Vec<Variable>,
    nvars: u32,
    nx: usize,
}

impl Vars {
    pub fn new(inst: &Instance) -> Vars {
        Vars {
            all: inst.fmu.md.variables.clone(),
            nvars: inst.fmu.md.variables.len() as u32,
            nx: inst.fmu.md.n_states(),
        }
    }
    fn of(&self, ty: BaseType) -> Vec<&Variable> {
        self.all.iter().filter(|v| v.var_type == ty).collect()
    }

    /// A variable of another type than `ty`, or an unknown value reference
    /// if the FMU has only this type.
    fn of_another_type(&self, ty: BaseType, rng: &mut Rng) -> Vr {
        let other: Vec<&Variable> = self.all.iter().filter(|v| v.var_type != ty).collect();
        if other.is_empty() {
            self.nvars
        } else {
            rng.pick(&other).value_reference
        }
    }
}

/// The base type fmi2Get{Real,Integer,Boolean,String} / fmi2Set... read or
/// write.
fn value_type(f: F) -> BaseType {
    match f {
        F::GetReal | F::SetReal => BaseType::Real,
        F::GetInteger | F::SetInteger => BaseType::Integer,
        F::GetBoolean | F::SetBoolean => BaseType::Boolean,
        _ => BaseType::String,
    }
}

/// Checks that a message of `status` (fmi2Fatal or fmi2Error) naming `f`
/// was logged exactly when its category (`logStatusFatal` /
/// `logStatusError`) is `on`.
fn logged_iff_on(
    records: &[Record],
    status: Status,
    on: bool,
    f: F,
    trace: &str,
) -> Result<(), String> {
    let said = records
        .iter()
        .any(|r| r.status == status && r.message.contains(&f.c_name()));
    if on == said {
        return Ok(());
    }
    let (what, category) = if status == FATAL {
        ("fatal", "logStatusFatal")
    } else {
        ("error", "logStatusError")
    };
    Err(format!(
        "{trace}: {what} message logged: {said}, {category} on: {on}"
    ))
}

/// A value the model accepts for `v` (inputs in [-1, 1], parameters at
/// their start value, start values of states small).
fn value_for(v: &Variable, rng: &mut Rng) -> f64 {
    match v.causality.as_str() {
        "input" => rng.range(-1.0, 1.0),
        "parameter" => v.start_f64().unwrap_or(0.0),
        _ if v.start.is_some() => rng.range(-0.3, 0.3),
        _ => 0.0,
    }
}

/// Runs one call chosen by `rng` on `inst`, checks it against `m`, and
/// updates `m`. Returns a description of the call for the trace, or an
/// error describing the mismatch.
pub fn random_call(
    inst: &Instance,
    vars: &Vars,
    m: &mut Model,
    rng: &mut Rng,
    stats: &mut Stats,
) -> Result<String, String> {
    let api = *inst.api();
    let c = inst.c;
    let kind = m.kind;
    // Pick the function: the lifecycle ones of the interface more often.
    const SETUP: [F; 3] = [
        F::SetupExperiment,
        F::EnterInitializationMode,
        F::ExitInitializationMode,
    ];
    // The calls of both interfaces after their own stepping ones.
    const BOTH: [F; 6] = [
        F::SetReal,
        F::GetReal,
        F::Terminate,
        F::Reset,
        F::GetFMUstate,
        F::SetFMUstate,
    ];
    let life: Vec<F> = match kind {
        Kind::CoSimulation => [
            &SETUP[..],
            &[F::DoStep, F::DoStep, F::DoStep, F::SetReal],
            &BOTH,
            &[F::GetRealStatus],
        ]
        .concat(),
        Kind::ModelExchange => [
            &SETUP[..],
            &[
                F::NewDiscreteStates,
                F::EnterContinuousTimeMode,
                F::SetTime,
                F::SetTime,
                F::SetContinuousStates,
                F::GetDerivatives,
                F::CompletedIntegratorStep,
                F::EnterEventMode,
            ],
            &BOTH,
        ]
        .concat(),
    };
    // Mostly calls the state allows (so that every state is visited
    // often), the lifecycle ones preferred; otherwise any function.
    let allowed_here: Vec<F> = F::ALL
        .into_iter()
        .filter(|f| f.allowed(m.kind, m.st))
        .collect();
    let life_here: Vec<F> = life
        .iter()
        .copied()
        .filter(|f| f.allowed(m.kind, m.st))
        .collect();
    // The next step of a normal run, to get deep into the machine.
    let progress: &[F] = match (m.kind, m.st) {
        (_, St::Instantiated) => &[
            F::SetupExperiment,
            F::EnterInitializationMode,
            F::EnterInitializationMode,
        ],
        (_, St::InitializationMode) => &[F::ExitInitializationMode],
        (Kind::ModelExchange, St::EventMode) => &[F::NewDiscreteStates, F::EnterContinuousTimeMode],
        (Kind::ModelExchange, St::ContinuousTimeMode) => &[
            F::SetTime,
            F::SetContinuousStates,
            F::GetDerivatives,
            F::CompletedIntegratorStep,
        ],
        (Kind::CoSimulation, St::StepComplete) => &[F::DoStep, F::DoStep, F::SetReal, F::GetReal],
        _ => &[],
    };
    let f = if !progress.is_empty() && rng.chance(0.35) {
        *rng.pick(progress)
    } else if m.st == St::Error && rng.chance(0.4) {
        // Recover as a master would: fmi2Reset or a saved FMU state.
        *rng.pick(&[F::Reset, F::SetFMUstate])
    } else if rng.chance(0.75) && !allowed_here.is_empty() {
        if !life_here.is_empty() && rng.chance(0.6) {
            *rng.pick(&life_here)
        } else {
            *rng.pick(&allowed_here)
        }
    } else {
        *rng.pick(&F::ALL)
    };

    // Rare special actions: a NULL instance, arming a panic.
    if rng.chance(0.02) {
        // Any function with a NULL instance: fmi2Error, nothing changes.
        let mut ctx = crate::calls::Ctx {
            handle: null_mut(),
            blob: Vec::new(),
            time: m.time,
        };
        let before = inst.log.all().len();
        let s = crate::calls::call_with(&api, null_mut(), inst, f, &mut ctx);
        stats.calls += 1;
        if s != ERROR || inst.log.all().len() != before {
            return Err(format!(
                "{} with a NULL instance returned {} (logged: {})",
                f.c_name(),
                status_name(s),
                inst.log.all().len() != before
            ));
        }
        return Ok(format!("{}(NULL)", f.c_name()));
    }
    if kind == Kind::CoSimulation
        && m.st == St::StepComplete
        && m.armed.is_none()
        && rng.chance(0.04)
    {
        return diverge(inst, m, stats);
    }
    if m.st != St::Fatal && m.armed.is_none() && rng.chance(0.003) {
        let target = *rng.pick(&F::ALL);
        if inst.inject_panic(&target.c_name()) != 0 {
            return Err("the panic hook refused a live instance".into());
        }
        m.armed = Some(target);
        return Ok(format!("arm panic in {}", target.c_name()));
    }

    let allowed = f.allowed(kind, m.st);
    // Arguments: valid (per the standard and the FMU's declarations) or
    // not, and the call's closure.
    let mut valid = true;
    let mut legal_statuses: &'static [Status] = &[OK];
    let mut desc = f.c_name();
    let mut apply: Box<Apply> = Box::new(|_, _, _| {});
    let status: Status;
    let st = m.st;
    unsafe {
        match f {
            F::SetupExperiment => {
                let start = if rng.chance(0.5) {
                    0.0
                } else {
                    rng.range(0.0, 2.0)
                };
                let (defined, stop) = match rng.below(20) {
                    0..=13 => (false, 0.0),
                    14..=18 => (true, start + rng.range(0.002, 0.05)),
                    _ => (true, start - 1.0),
                };
                valid = !defined || stop >= start;
                desc = format!(
                    "{desc}(start {start}, stop {})",
                    if defined {
                        stop.to_string()
                    } else {
                        "-".into()
                    }
                );
                status = (api.fmi2SetupExperiment)(c, 0, 0.0, start, defined as c_int, stop);
                apply = Box::new(move |m, _, _| {
                    m.start = start;
                    m.stop = defined.then_some(stop);
                    m.time = start;
                    m.earliest = start;
                });
            }
            F::EnterInitializationMode => {
                status = (api.fmi2EnterInitializationMode)(c);
                apply = Box::new(|m, _, _| m.time = m.start);
            }
            F::ExitInitializationMode => status = (api.fmi2ExitInitializationMode)(c),
            F::Terminate => status = (api.fmi2Terminate)(c),
            F::Reset => {
                status = (api.fmi2Reset)(c);
                apply = Box::new(|m, _, _| {
                    m.start = 0.0;
                    m.stop = None;
                    m.time = 0.0;
                    m.earliest = 0.0;
                    m.wild = false;
                });
            }
            F::SetDebugLogging => {
                let on = rng.chance(0.5);
                let mut names: Vec<&str> = match rng.below(3) {
                    0 => Vec::new(),
                    _ => (0..1 + rng.below(3))
                        .map(|_| *rng.pick(&CATEGORIES))
                        .collect(),
                };
                if rng.chance(0.15) {
                    names.push("%s%n_not_a_category");
                    valid = false;
                }
                desc = format!("{desc}({on}, {names:?})");
                status = inst.set_debug_logging(on, &names);
                let idx: Vec<usize> = names
                    .iter()
                    .filter_map(|n| CATEGORIES.iter().position(|c| c == n))
                    .collect();
                let all = names.is_empty();
                apply = Box::new(move |m, _, _| {
                    if all {
                        m.log = [on; 6];
                    } else {
                        for &i in &idx {
                            m.log[i] = on;
                        }
                    }
                });
            }
            F::GetReal | F::GetInteger | F::GetBoolean | F::GetString => {
                let ty = value_type(f);
                let pool = vars.of(ty);
                let mut vr: Vec<Vr> = (0..rng.below(4))
                    .filter(|_| !pool.is_empty())
                    .map(|_| rng.pick(&pool).value_reference)
                    .collect();
                let mut null_value = false;
                match rng.below(10) {
                    0 => {
                        vr.push(vars.nvars + rng.below(5) as u32);
                        valid = false;
                    }
                    1 => {
                        vr.push(vars.of_another_type(ty, rng));
                        valid = false;
                    }
                    2 if !vr.is_empty() => {
                        null_value = true;
                        valid = false;
                    }
                    _ => {}
                }
                desc = format!("{desc}({vr:?}{})", if null_value { ", NULL" } else { "" });
                let n = vr.len();
                let mut r = vec![0.0f64; n.max(1)];
                let mut i = vec![0 as c_int; n.max(1)];
                let mut s = vec![null::<c_char>(); n.max(1)];
                status = match f {
                    F::GetReal => (api.fmi2GetReal)(c, vr.as_ptr(), n, out_ptr(null_value, &mut r)),
                    F::GetInteger => {
                        (api.fmi2GetInteger)(c, vr.as_ptr(), n, out_ptr(null_value, &mut i))
                    }
                    F::GetBoolean => {
                        (api.fmi2GetBoolean)(c, vr.as_ptr(), n, out_ptr(null_value, &mut i))
                    }
                    _ => (api.fmi2GetString)(c, vr.as_ptr(), n, out_ptr(null_value, &mut s)),
                };
                if f == F::GetReal && m.wild {
                    // The model may not be able to compute an output now.
                    legal_statuses = &[OK, ERROR];
                    let said = inst
                        .log
                        .all()
                        .iter()
                        .any(|r| r.message.contains("non-finite"));
                    if status == ERROR && allowed && valid && !said && m.logs(ERROR_CAT) {
                        return Err(format!("{desc}: fmi2Error without a non-finite message"));
                    }
                }
                if status == OK && f == F::GetReal {
                    for (k, &v) in vr.iter().zip(&r) {
                        let var = &vars.all[*k as usize];
                        // A parameter or an input may be infinite: its
                        // declared start (`u_max = INF`, `t_meas = -INF`,
                        // no stamp yet) or what the master set.
                        let may_be_infinite =
                            matches!(var.causality.as_str(), "parameter" | "input");
                        // A controller's measured input reads back the
                        // dropout (NaN) it was set to.
                        let may_be_nan = var.causality == "input"
                            && crate::archive::takes_dropouts(&inst.fmu.id);
                        if (v.is_nan() && !may_be_nan) || (v.is_infinite() && !may_be_infinite) {
                            return Err(format!("{desc}: {} = {v} returned with fmi2OK", var.name));
                        }
                    }
                }
            }
            F::SetReal | F::SetInteger | F::SetBoolean | F::SetString => {
                let ty = value_type(f);
                let pool = vars.of(ty);
                let ok_here: Vec<&Variable> =
                    pool.iter().copied().filter(|v| settable(v, st)).collect();
                let k = rng.below(4);
                let mut chosen: Vec<&Variable> = Vec::new();
                for _ in 0..k {
                    if !ok_here.is_empty() && rng.chance(0.85) {
                        chosen.push(*rng.pick(&ok_here));
                    } else if !pool.is_empty() {
                        chosen.push(*rng.pick(&pool));
                    }
                }
                let mut vr: Vec<Vr> = chosen.iter().map(|v| v.value_reference).collect();
                let mut x: Vec<f64> = chosen.iter().map(|v| value_for(v, rng)).collect();
                // Per the tables a variable is settable only in some states;
                // the layer checks only once the state allows the function.
                if chosen.iter().any(|v| !settable(v, st)) {
                    valid = false;
                }
                let mut null_vr = false;
                match rng.below(12) {
                    0 => {
                        vr.push(vars.nvars + rng.below(3) as u32);
                        x.push(0.0);
                        valid = false;
                    }
                    1 if ty == BaseType::Real && !x.is_empty() => {
                        let j = rng.below(x.len());
                        x[j] = f64::NAN;
                        // A controller's measured input takes a NaN as a
                        // dropout (held); anywhere else it is refused.
                        let dropout = crate::archive::takes_dropouts(&inst.fmu.id)
                            && chosen[j].causality == "input";
                        if !dropout {
                            valid = false;
                        }
                    }
                    2 => {
                        vr.push(vars.of_another_type(ty, rng));
                        x.push(0.0);
                        valid = false;
                    }
                    3 if !vr.is_empty() => {
                        null_vr = true;
                        valid = false;
                    }
                    _ => {}
                }
                desc = format!(
                    "{desc}({vr:?} = {x:?}{})",
                    if null_vr { ", vr NULL" } else { "" }
                );
                let n = vr.len();
                let vp = if null_vr { null() } else { vr.as_ptr() };
                status = match f {
                    F::SetReal => (api.fmi2SetReal)(c, vp, n, x.as_ptr()),
                    F::SetInteger => {
                        let v: Vec<c_int> = x.iter().map(|&v| v as c_int).collect();
                        (api.fmi2SetInteger)(c, vp, n, v.as_ptr())
                    }
                    F::SetBoolean => {
                        let v: Vec<c_int> = x.iter().map(|&v| (v != 0.0) as c_int).collect();
                        (api.fmi2SetBoolean)(c, vp, n, v.as_ptr())
                    }
                    _ => {
                        let s = CString::new("x").unwrap();
                        let v: Vec<*const c_char> = (0..n).map(|_| s.as_ptr()).collect();
                        (api.fmi2SetString)(c, vp, n, v.as_ptr())
                    }
                };
            }
            F::GetFMUstate => {
                let mut p: FmuState = null_mut();
                let variant = rng.below(10);
                let overwrite = variant < 3 && !m.handles.is_empty();
                if overwrite {
                    p = m.handles[rng.below(m.handles.len())].0;
                }
                if variant == 9 {
                    desc = format!("{desc}(NULL)");
                    valid = false;
                    status = (api.fmi2GetFMUstate)(c, null_mut());
                } else {
                    desc = format!("{desc}({})", if overwrite { "overwrite" } else { "new" });
                    status = (api.fmi2GetFMUstate)(c, &mut p);
                    apply = Box::new(move |m, _, _| {
                        let s = m.snap();
                        match m.live(p) {
                            Some(i) => m.handles[i].1 = s,
                            None => {
                                m.stale.retain(|q| *q != p);
                                m.handles.push((p, s));
                            }
                        }
                    });
                }
            }
            F::SetFMUstate => {
                let p = pick_state(m, rng);
                valid = m.live(p).is_some();
                desc = format!(
                    "{desc}({})",
                    if valid { "live" } else { "not a live state" }
                );
                status = (api.fmi2SetFMUstate)(c, p);
                apply = Box::new(move |m, _, _| {
                    let i = m.live(p).expect("checked");
                    let s = m.handles[i].1;
                    m.restore(s);
                });
            }
            F::FreeFMUstate => {
                let mut p = pick_state(m, rng);
                let freed = p;
                let null_arg = rng.chance(0.05);
                valid = !null_arg && (p.is_null() || m.live(p).is_some());
                desc = format!(
                    "{desc}({})",
                    if null_arg {
                        "NULL"
                    } else if p.is_null() {
                        "&NULL"
                    } else if valid {
                        "live"
                    } else {
                        "not live"
                    }
                );
                status = if null_arg {
                    (api.fmi2FreeFMUstate)(c, null_mut())
                } else {
                    (api.fmi2FreeFMUstate)(c, &mut p)
                };
                if status == OK && !p.is_null() {
                    return Err(format!(
                        "{desc}: fmi2FreeFMUstate left the pointer non-NULL"
                    ));
                }
                apply = Box::new(move |m, _, _| {
                    if let Some(i) = m.live(freed) {
                        m.handles.swap_remove(i);
                        m.stale.push(freed);
                    }
                });
            }
            F::SerializedFMUstateSize => {
                let p = pick_state(m, rng);
                valid = m.live(p).is_some();
                desc = format!("{desc}({})", if valid { "live" } else { "not live" });
                let mut n = 0usize;
                status = (api.fmi2SerializedFMUstateSize)(c, p, &mut n);
            }
            F::SerializeFMUstate => {
                let p = pick_state(m, rng);
                valid = m.live(p).is_some();
                desc = format!("{desc}({})", if valid { "live" } else { "not live" });
                // The size first where the call should succeed (as a
                // master does), a large buffer otherwise.
                let mut n = 1 << 16;
                let known = valid
                    && allowed
                    && m.st != St::Fatal
                    && m.armed != Some(F::SerializedFMUstateSize)
                    && m.armed != Some(F::SerializeFMUstate);
                if known {
                    let s0 = (api.fmi2SerializedFMUstateSize)(c, p, &mut n);
                    inst.log.clear();
                    if s0 != OK {
                        return Err(format!(
                            "{desc}: fmi2SerializedFMUstateSize {}",
                            status_name(s0)
                        ));
                    }
                }
                let mut buf = vec![0u8; n];
                status = (api.fmi2SerializeFMUstate)(c, p, buf.as_mut_ptr() as *mut c_char, n);
                if status == OK && known {
                    if let Some(i) = m.live(p) {
                        let snap = m.handles[i].1;
                        if m.blobs.len() > 6 {
                            m.blobs.remove(0);
                        }
                        m.blobs.push((buf, snap));
                    }
                }
            }
            F::DeSerializeFMUstate => {
                let corrupt = m.blobs.is_empty() || rng.chance(0.2);
                let (bytes, snap) = if m.blobs.is_empty() {
                    (vec![0u8; 40], m.snap())
                } else {
                    let (b, s) = &m.blobs[rng.below(m.blobs.len())];
                    (b.clone(), *s)
                };
                let bytes = if corrupt && !bytes.is_empty() {
                    bytes[..bytes.len() - 1 - rng.below(bytes.len().min(30))].to_vec()
                } else {
                    bytes
                };
                valid = !corrupt;
                desc = format!("{desc}({})", if corrupt { "corrupt" } else { "valid" });
                let mut p: FmuState = null_mut();
                status = (api.fmi2DeSerializeFMUstate)(
                    c,
                    bytes.as_ptr() as *const c_char,
                    bytes.len(),
                    &mut p,
                );
                apply = Box::new(move |m, _, _| {
                    m.stale.retain(|q| *q != p);
                    m.handles.push((p, snap));
                });
            }
            F::DoStep => {
                let h = *rng.pick(&[1e-4, 5e-4, 1e-3, 3e-3]);
                let (t, h) = match rng.below(16) {
                    0 => (m.time + 0.5, h),
                    1 => (m.time, -h),
                    2 => (m.time, 0.0),
                    3 => (m.time, f64::NAN),
                    _ => (m.time, h),
                };
                valid = h.is_finite() && h > 0.0 && t == m.time && !m.past_stop(t + h, 1e-3 * h);
                desc = format!("{desc}({t}, {h})");
                status = (api.fmi2DoStep)(c, t, h, 1);
                // A controller's step may warn: a held dropout, or a restart
                // from a sample inconsistent with its model.
                legal_statuses = if crate::archive::takes_dropouts(&inst.fmu.id) {
                    &[OK, WARNING, DISCARD]
                } else {
                    &[OK, DISCARD]
                };
                apply = Box::new(move |m, s, _| {
                    if s == OK || s == WARNING {
                        m.time = t + h;
                    } else {
                        m.st = St::StepFailed;
                    }
                });
            }
            F::SetTime => {
                let t = match rng.below(12) {
                    0 => f64::NAN,
                    1 => m.earliest - rng.range(1e-4, 1e-2),
                    _ => m.time + rng.range(-3e-3, 1e-2),
                };
                valid = t.is_finite() && t >= m.earliest;
                desc = format!("{desc}({t})");
                status = (api.fmi2SetTime)(c, t);
                apply = Box::new(move |m, _, _| m.time = t);
            }
            F::EnterEventMode => {
                valid = !m.past_stop(m.time, 0.0);
                status = (api.fmi2EnterEventMode)(c);
                apply = Box::new(|m, _, _| m.earliest = m.time);
            }
            F::CompletedIntegratorStep => {
                valid = !m.past_stop(m.time, 0.0);
                let (mut e, mut t) = (0, 0);
                status = if rng.chance(0.05) {
                    valid = false;
                    (api.fmi2CompletedIntegratorStep)(c, 1, null_mut(), &mut t)
                } else {
                    (api.fmi2CompletedIntegratorStep)(c, 1, &mut e, &mut t)
                };
                apply = Box::new(|m, _, _| m.earliest = m.time);
            }
            F::NewDiscreteStates => {
                let mut info = EventInfo::default();
                status = if rng.chance(0.05) {
                    valid = false;
                    (api.fmi2NewDiscreteStates)(c, null_mut())
                } else {
                    (api.fmi2NewDiscreteStates)(c, &mut info)
                };
            }
            F::EnterContinuousTimeMode => status = (api.fmi2EnterContinuousTimeMode)(c),
            F::SetContinuousStates
            | F::GetDerivatives
            | F::GetContinuousStates
            | F::GetNominalsOfContinuousStates => {
                let n = if rng.chance(0.08) {
                    valid = false;
                    vars.nx + 1 + rng.below(2)
                } else {
                    vars.nx
                };
                let mut x: Vec<f64> = (0..n).map(|_| rng.range(-0.5, 0.5)).collect();
                if f == F::SetContinuousStates && rng.chance(0.05) && n > 0 {
                    x[0] = f64::NAN;
                    valid = false;
                }
                desc = format!("{desc}(nx {n})");
                status = match f {
                    F::SetContinuousStates => (api.fmi2SetContinuousStates)(c, x.as_ptr(), n),
                    F::GetDerivatives => (api.fmi2GetDerivatives)(c, x.as_mut_ptr(), n),
                    F::GetContinuousStates => (api.fmi2GetContinuousStates)(c, x.as_mut_ptr(), n),
                    _ => (api.fmi2GetNominalsOfContinuousStates)(c, x.as_mut_ptr(), n),
                };
                if status == OK && f != F::SetContinuousStates && x.iter().any(|v| !v.is_finite()) {
                    return Err(format!("{desc}: non-finite values with fmi2OK: {x:?}"));
                }
            }
            F::GetEventIndicators => {
                let ni = if rng.chance(0.2) { 1 } else { 0 };
                valid = ni == 0;
                let mut z = [0.0f64; 1];
                status = (api.fmi2GetEventIndicators)(c, z.as_mut_ptr(), ni);
            }
            F::GetStatus
            | F::GetRealStatus
            | F::GetIntegerStatus
            | F::GetBooleanStatus
            | F::GetStringStatus => {
                let right = match f {
                    F::GetStatus => DO_STEP_STATUS,
                    F::GetRealStatus => LAST_SUCCESSFUL_TIME,
                    F::GetBooleanStatus => TERMINATED,
                    _ => -1, // no kind applies
                };
                let k = if rng.chance(0.75) && right >= 0 {
                    right
                } else {
                    rng.below(5) as c_int
                };
                let null_value = rng.chance(0.05);
                valid = !null_value;
                legal_statuses = if k == right { &[OK] } else { &[DISCARD] };
                desc = format!("{desc}(kind {k}{})", if null_value { ", NULL" } else { "" });
                let mut i: c_int = 0;
                let mut d = f64::NAN;
                let mut s: *const c_char = null();
                status = match f {
                    F::GetStatus => {
                        (api.fmi2GetStatus)(c, k, if null_value { null_mut() } else { &mut i })
                    }
                    F::GetRealStatus => {
                        (api.fmi2GetRealStatus)(c, k, if null_value { null_mut() } else { &mut d })
                    }
                    F::GetIntegerStatus => (api.fmi2GetIntegerStatus)(
                        c,
                        k,
                        if null_value { null_mut() } else { &mut i },
                    ),
                    F::GetBooleanStatus => (api.fmi2GetBooleanStatus)(
                        c,
                        k,
                        if null_value { null_mut() } else { &mut i },
                    ),
                    _ => (api.fmi2GetStringStatus)(
                        c,
                        k,
                        if null_value { null_mut() } else { &mut s },
                    ),
                };
                if f == F::GetRealStatus && status == OK && d != m.time {
                    return Err(format!(
                        "{desc}: fmi2LastSuccessfulTime {d}, expected {}",
                        m.time
                    ));
                }
            }
            F::GetDirectionalDerivative
            | F::SetRealInputDerivatives
            | F::GetRealOutputDerivatives
            | F::CancelStep => {
                let mut ctx = crate::calls::Ctx {
                    handle: null_mut(),
                    blob: Vec::new(),
                    time: m.time,
                };
                status = crate::calls::call_with(&api, c, inst, f, &mut ctx);
                legal_statuses = crate::calls::expected_when_allowed(f, &inst.fmu.md);
            }
        }
    }
    stats.calls += 1;
    stats.in_state[St::ALL.iter().position(|&x| x == m.st).unwrap()] += 1;

    // The standard's verdict.
    let records = inst.log.take();
    let outcome = if m.st == St::Fatal || m.armed == Some(f) {
        None
    } else if !allowed || !valid {
        Some(Outcome::Refused)
    } else {
        Some(Outcome::Legal(legal_statuses))
    };
    let trace = format!("{desc} in {:?} -> {}", m.st, status_name(status));
    match outcome {
        None => {
            if status != FATAL {
                return Err(format!(
                    "{trace}: expected fmi2Fatal{}",
                    if m.armed == Some(f) {
                        " (panic armed)"
                    } else {
                        ""
                    }
                ));
            }
            logged_iff_on(&records, FATAL, m.logs(FATAL_CAT), f, &trace)?;
            if m.armed == Some(f) {
                m.armed = None;
                stats.fatal += 1;
            }
            m.st = St::Fatal;
        }
        Some(Outcome::Refused) => {
            if status != ERROR {
                return Err(format!(
                    "{trace}: expected fmi2Error ({})",
                    if allowed {
                        "invalid arguments"
                    } else {
                        "not allowed in this state"
                    }
                ));
            }
            stats.refused += 1;
            m.st = St::Error;
        }
        Some(Outcome::Legal(want)) => {
            if !want.contains(&status) {
                return Err(format!(
                    "{trace}: expected {:?}; log: {:?}",
                    want.iter().map(|&s| status_name(s)).collect::<Vec<_>>(),
                    records.iter().map(|r| &r.message).collect::<Vec<_>>()
                ));
            }
            stats.legal += 1;
            if status == ERROR {
                // An unsupported capability: fmi2Error is the answer.
                m.st = St::Error;
            } else {
                if status == DISCARD && f == F::DoStep {
                    stats.discards += 1;
                }
                m.st = f.next_state(kind, m.st);
                apply(m, status, inst);
            }
        }
    }
    if status == ERROR {
        logged_iff_on(&records, ERROR, m.logs(ERROR_CAT), f, &trace)?;
    } else if records.iter().any(|r| r.status >= ERROR && status < ERROR) {
        return Err(format!(
            "{trace}: an error was logged for a successful call: {records:?}"
        ));
    }
    if !m.logs(EVENTS) && records.iter().any(|r| r.category == "logEvents") {
        return Err(format!("{trace}: logEvents is off but events were logged"));
    }
    if let Some(p) = crate::check_records(inst.fmu, &records).first() {
        return Err(format!("{trace}: {p}"));
    }
    Ok(trace)
}

/// A state pointer to use: a live one mostly, else a freed one, a fake
/// one or NULL.
fn pick_state(m: &Model, rng: &mut Rng) -> FmuState {
    static FAKE: [u64; 8] = [0x5a5a_5a5a_5a5a_5a5a; 8];
    match rng.below(10) {
        0 if !m.stale.is_empty() => m.stale[rng.below(m.stale.len())],
        1 => FAKE.as_ptr() as FmuState,
        2 => null_mut(),
        _ if !m.handles.is_empty() => m.handles[rng.below(m.handles.len())].0,
        _ => null_mut(),
    }
}

/// A step that the model cannot complete, as a hostile or unlucky master
/// causes it: every Real input at 1e308 (legal: inputs are settable in
/// StepComplete), then a 1 ms step (within every law's step domain), which
/// must end in fmi2Discard (or, if the model copes, fmi2OK or fmi2Warning);
/// past the stop time it is fmi2Error.
fn diverge(inst: &Instance, m: &mut Model, stats: &mut Stats) -> Result<String, String> {
    let inputs = crate::archive::reals(&inst.fmu.md, "input");
    stats.calls += 2;
    let s = inst.set_real(&inputs, &vec![1e308; inputs.len()]);
    if s != OK {
        return Err(format!(
            "diverge: fmi2SetReal(inputs = 1e308) in StepComplete -> {}",
            status_name(s)
        ));
    }
    m.wild = true;
    let (t, h) = (m.time, 1e-3);
    let s = inst.do_step(t, h);
    let records = inst.log.take();
    let trace = format!(
        "diverge: inputs 1e308, fmi2DoStep({t}, {h}) -> {}",
        status_name(s)
    );
    if m.past_stop(t + h, 1e-3 * h) {
        if s != ERROR {
            return Err(format!("{trace}: expected fmi2Error (past stopTime)"));
        }
        stats.refused += 1;
        m.st = St::Error;
        return Ok(trace);
    }
    match s {
        OK | WARNING => m.time = t + h,
        DISCARD => {
            stats.discards += 1;
            m.st = St::StepFailed;
            let said = records
                .iter()
                .any(|r| r.status == DISCARD && r.category == "logStatusDiscard");
            if m.logs(2) != said {
                return Err(format!("{trace}: discard message logged: {said}"));
            }
        }
        _ => return Err(format!("{trace}: expected fmi2OK or fmi2Discard")),
    }
    stats.legal += 2;
    Ok(trace)
}

/// The output buffer a call gets: NULL where the case passes a null
/// pointer, else the buffer's start.
fn out_ptr<T>(null_value: bool, buffer: &mut [T]) -> *mut T {
    if null_value {
        null_mut()
    } else {
        buffer.as_mut_ptr()
    }
}
