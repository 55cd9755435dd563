//! Hostile arguments, checked once in the
//! shared layer. Every case must give a clear status (fmi2Error, or NULL
//! from fmi2Instantiate) and a message naming the function, never a crash;
//! the valid spellings next to them must keep working.

use fmi_conformance::archive::BaseType;
use fmi_conformance::calls::{call_with, Ctx};
use fmi_conformance::cases::Cases;
use fmi_conformance::drive::drive;
use fmi_conformance::drive::running;
use fmi_conformance::fmi::*;
use fmi_conformance::instance::{callbacks, LogSink};
use fmi_conformance::*;
use std::ffi::{c_char, CString};
use std::fmt::Display;
use std::ptr::{null, null_mut};

fn vars(fmu: &Fmu, f: impl Fn(&Variable) -> bool) -> Vec<Variable> {
    fmu.md.variables.iter().filter(|v| f(v)).cloned().collect()
}

#[test]
fn null_and_foreign_instances() {
    let mut cases = Cases::default();
    for (fmu, kind) in targets() {
        let (inst, t) = drive(fmu, kind, running(kind), "null").unwrap();
        // Every function with a NULL instance: fmi2Error, no crash.
        for f in F::ALL {
            let mut ctx = Ctx::take(&inst, t);
            let s = call_with(inst.api(), null_mut(), &inst, f, &mut ctx);
            cases.check(
                &format!("{} {} {} NULL instance", fmu.id, kind.short(), f.c_name()),
                s == ERROR,
                || format!("returned {}", status_name(s)),
            );
        }
        unsafe { (inst.api().fmi2FreeInstance)(null_mut()) };
        cases.check(
            &format!("{} fmi2FreeInstance(NULL)", fmu.id),
            true,
            String::new,
        );
        // The instance itself is untouched by all that.
        let st = inst.probe_state().and_then(St::from_layer_byte);
        cases.check(
            &format!("{} {} after NULL calls", fmu.id, kind.short()),
            st == Some(running(kind)),
            || format!("state {st:?}"),
        );
    }
    // An instance of one FMU handed to another FMU's functions (even one
    // built from the same code): refused, and the instance is unharmed.
    let pairs = [
        ("FlexJointPlant", "FlexJointPlant2"),
        ("FlexJointPlant2", "FlexJointPlant"),
        ("FlexJointPlant", "RnnDscController"),
        ("RnnDscController", "RnnDscController2"),
        ("RnnDscController", "CompositeController"),
    ];
    for (a, b) in pairs {
        let (fa, fb) = (Fmu::get(a), Fmu::get(b));
        let (inst, t) = drive(fa, Kind::CoSimulation, St::StepComplete, "foreign").unwrap();
        for f in F::ALL {
            let mut ctx = Ctx::take(&inst, t);
            let s = call_with(&fb.api, inst.c, &inst, f, &mut ctx);
            cases.check(
                &format!("{a} instance to {b}'s {}", f.c_name()),
                s == ERROR,
                || format!("returned {}", status_name(s)),
            );
        }
        unsafe { (fb.api.fmi2FreeInstance)(inst.c) };
        let st = inst.probe_state().and_then(St::from_layer_byte);
        cases.check(
            &format!("{a} instance after {b}'s calls"),
            st == Some(St::StepComplete),
            || format!("state {st:?}"),
        );
    }
    cases.finish(
        "arguments_null_foreign_instance",
        "NULL instance to every function; another FMU's instance",
    );
}

/// One (FMU, interface) under test, with the cases it adds to.
struct Target<'a> {
    fmu: &'static Fmu,
    kind: Kind,
    /// "<FMU id> <ME|CS>", the prefix of every case name.
    id: String,
    cases: &'a mut Cases,
    /// The name of the instances the calls are made on.
    name: &'static str,
    /// Whether the messages of driving an instance to its state are
    /// cleared before the call, so that only the call's are checked.
    clear_log: bool,
}

/// Runs `body` on every target, its calls made on instances named `name`;
/// returns the cases for [`Cases::finish`].
fn each_target(name: &'static str, clear_log: bool, mut body: impl FnMut(&mut Target)) -> Cases {
    let mut cases = Cases::default();
    for (fmu, kind) in targets() {
        body(&mut Target {
            fmu,
            kind,
            id: format!("{} {}", fmu.id, kind.short()),
            cases: &mut cases,
            name,
            clear_log,
        });
    }
    cases
}

impl Target<'_> {
    /// One case, named "<id>: `what`".
    fn check(&mut self, what: &str, ok: bool, detail: impl FnOnce() -> String) {
        self.cases
            .check(&format!("{}: {what}", self.id), ok, detail);
    }

    /// One case that `status` from `inst` is the error [`Cases::error`]
    /// wants, named "<id>: `what`".
    fn error(&mut self, what: &str, inst: &Instance, func: &str, status: Status) {
        self.cases
            .error(&format!("{}: {what}", self.id), inst, func, status);
    }

    /// `call` (given the instance and its time) on a new instance driven to
    /// `state` must be refused as [`Cases::error`] wants; the case is named
    /// "<id>: `func` `what`".
    fn refuses(
        &mut self,
        state: St,
        func: &str,
        what: impl Display,
        call: impl FnOnce(&Instance, f64) -> Status,
    ) {
        let (inst, t) = drive(self.fmu, self.kind, state, self.name).unwrap();
        if self.clear_log {
            inst.log.clear();
        }
        let s = call(&inst, t);
        self.error(&format!("{func} {what}"), &inst, func, s);
    }

    /// `call` on a new instance driven to `state` (named "<name>-ok") must
    /// return `want`; the case is named "<id>: `func` `what`".
    fn returns(
        &mut self,
        state: St,
        func: &str,
        what: impl Display,
        want: Status,
        call: impl FnOnce(&Instance, f64) -> Status,
    ) {
        let (inst, t) = drive(self.fmu, self.kind, state, &format!("{}-ok", self.name)).unwrap();
        let s = call(&inst, t);
        self.check(&format!("{func} {what}"), s == want, || {
            format!(
                "returned {}, expected {}: {}",
                status_name(s),
                status_name(want),
                inst.log.text()
            )
        });
    }
}

/// `refuse! {target; state, what, fmi2X(args); ...}`: one case a row, that
/// fmi2X called with the component and `args` on an instance driven to
/// `state` is refused ([`Target::refuses`]); named "fmi2X `what`".
macro_rules! refuse {
    ($target:expr; $($state:expr, $what:expr, $func:ident($($arg:expr),* $(,)?);)*) => {
        $(
            $target.refuses($state, stringify!($func), $what, |i, _| unsafe {
                (i.api().$func)(i.c, $($arg),*)
            });
        )*
    };
}

/// `returns! {target; state, what, fmi2X(args) => want; ...}`: one case a
/// row, that fmi2X called with the component and `args` on an instance
/// driven to `state` returns `want` ([`Target::returns`]); named
/// "fmi2X `what`".
macro_rules! returns {
    ($target:expr;
     $($state:expr, $what:expr, $func:ident($($arg:expr),* $(,)?) => $want:expr;)*) => {
        $(
            $target.returns($state, stringify!($func), $what, $want, |i, _| unsafe {
                (i.api().$func)(i.c, $($arg),*)
            });
        )*
    };
}

#[test]
fn arrays_value_references_types_and_causality() {
    let cases = each_target("args", true, |c| {
        let (fmu, kind) = (c.fmu, c.kind);
        // The calls are made while running, setters also just instantiated.
        let (run, new) = (running(kind), St::Instantiated);
        let nvars = fmu.md.variables.len() as u32;
        let real = vars(fmu, |v| v.var_type == BaseType::Real);
        let input = vars(fmu, |v| v.causality == "input")[0].value_reference;
        let vr1 = [input];
        let mut out = [0.0f64; 4];
        let mut iout = [0i32; 4];
        let mut sout: [*const c_char; 4] = [null(); 4];
        // NULL arrays with non-zero counts, and impossible counts.
        refuse! {c;
            run, "vr NULL", fmi2GetReal(null(), 1, out.as_mut_ptr());
            run, "value NULL", fmi2GetReal(vr1.as_ptr(), 1, null_mut());
            run, "nvr = SIZE_MAX", fmi2GetReal(vr1.as_ptr(), usize::MAX, out.as_mut_ptr());
            run, "vr NULL", fmi2GetInteger(null(), 2, iout.as_mut_ptr());
            run, "value NULL", fmi2GetInteger(vr1.as_ptr(), 1, null_mut());
            run, "vr NULL", fmi2GetBoolean(null(), 3, iout.as_mut_ptr());
            run, "nvr = SIZE_MAX/4",
                fmi2GetBoolean(vr1.as_ptr(), usize::MAX / 4, iout.as_mut_ptr());
            run, "value NULL", fmi2GetString(vr1.as_ptr(), 1, null_mut());
            new, "vr NULL", fmi2SetReal(null(), 1, [0.0].as_ptr());
            new, "value NULL", fmi2SetReal(vr1.as_ptr(), 1, null());
            new, "nvr = SIZE_MAX", fmi2SetReal(vr1.as_ptr(), usize::MAX, [0.0].as_ptr());
            new, "value NULL", fmi2SetInteger(vr1.as_ptr(), 1, null());
            new, "vr NULL", fmi2SetBoolean(null(), 1, [1].as_ptr());
            new, "value NULL", fmi2SetString(vr1.as_ptr(), 1, null());
            run, "categories NULL", fmi2SetDebugLogging(1, 2, null());
            run, "category NULL", fmi2SetDebugLogging(1, 1, [null()].as_ptr());
            run, "FMUstate NULL", fmi2GetFMUstate(null_mut());
            run, "FMUstate NULL", fmi2FreeFMUstate(null_mut());
            run, "NULL", fmi2SetFMUstate(null_mut());
            run, "bytes NULL", fmi2DeSerializeFMUstate(null(), 64, &mut null_mut());
            run, "FMUstate NULL", fmi2DeSerializeFMUstate([0; 8].as_ptr(), 8, null_mut());
        }
        c.refuses(run, "fmi2SerializedFMUstateSize", "size NULL", |i, _| {
            let (_, s) = i.get_fmu_state();
            unsafe { (i.api().fmi2SerializedFMUstateSize)(i.c, s, null_mut()) }
        });
        c.refuses(run, "fmi2SerializeFMUstate", "buffer NULL", |i, _| {
            let (_, s) = i.get_fmu_state();
            unsafe { (i.api().fmi2SerializeFMUstate)(i.c, s, null_mut(), 1 << 20) }
        });
        // Unknown value references, every type, getters and setters.
        for bad in [nvars, nvars + 7, u32::MAX] {
            let b = [bad];
            let vr = format!("vr {bad}");
            refuse! {c;
                run, &vr, fmi2GetReal(b.as_ptr(), 1, out.as_mut_ptr());
                run, &vr, fmi2GetInteger(b.as_ptr(), 1, iout.as_mut_ptr());
                run, &vr, fmi2GetBoolean(b.as_ptr(), 1, iout.as_mut_ptr());
                run, &vr, fmi2GetString(b.as_ptr(), 1, sout.as_mut_ptr());
                new, &vr, fmi2SetReal(b.as_ptr(), 1, [0.0].as_ptr());
                new, &vr, fmi2SetInteger(b.as_ptr(), 1, [0].as_ptr());
                new, &vr, fmi2SetBoolean(b.as_ptr(), 1, [0].as_ptr());
                new, &vr, fmi2SetString(b.as_ptr(), 1, [c"x".as_ptr()].as_ptr());
            }
            // A bad reference after good ones.
            let mixed = [input, input, bad];
            refuse! {c;
                run, format!("[ok, ok, {bad}]"), fmi2GetReal(mixed.as_ptr(), 3, out.as_mut_ptr());
            }
        }
        // A value reference of another type.
        let r = [real[0].value_reference];
        let on_real = "on a Real";
        refuse! {c;
            run, on_real, fmi2GetInteger(r.as_ptr(), 1, iout.as_mut_ptr());
            run, on_real, fmi2GetBoolean(r.as_ptr(), 1, iout.as_mut_ptr());
            run, on_real, fmi2GetString(r.as_ptr(), 1, sout.as_mut_ptr());
            new, on_real, fmi2SetInteger(r.as_ptr(), 1, [1].as_ptr());
            new, on_real, fmi2SetBoolean(r.as_ptr(), 1, [1].as_ptr());
        }
        for v in vars(fmu, |v| v.var_type != BaseType::Real) {
            let b = [v.value_reference];
            let what = format!("on {:?} {}", v.var_type, v.name);
            refuse! {c;
                run, &what, fmi2GetReal(b.as_ptr(), 1, out.as_mut_ptr());
                new, &what, fmi2SetReal(b.as_ptr(), 1, [1.0].as_ptr());
            }
        }
        // Causality and variability: what may not be set in a state.
        for v in &fmu.md.variables {
            for st in St::of(kind) {
                if matches!(st, St::Error | St::Fatal | St::StepFailed | St::Terminated) {
                    continue;
                }
                if oracle::settable(v, st) {
                    continue;
                }
                let b = [v.value_reference];
                let (func, label) = match v.var_type {
                    BaseType::Real => ("fmi2SetReal", "Real"),
                    BaseType::Integer => ("fmi2SetInteger", "Integer"),
                    _ => ("fmi2SetBoolean", "Boolean"),
                };
                let what = format!(
                    "{} ({} {}) in {st:?} [{label}]",
                    v.name, v.causality, v.variability
                );
                let start = v.start_f64().unwrap_or(0.0);
                c.refuses(st, func, what, |i, _| unsafe {
                    let (api, vr) = (i.api(), b.as_ptr());
                    match v.var_type {
                        BaseType::Real => (api.fmi2SetReal)(i.c, vr, 1, [start].as_ptr()),
                        BaseType::Integer => {
                            (api.fmi2SetInteger)(i.c, vr, 1, [start as i32].as_ptr())
                        }
                        _ => (api.fmi2SetBoolean)(i.c, vr, 1, [start as i32].as_ptr()),
                    }
                });
            }
        }
        // Non-finite values: NaN never, infinity only for parameters; a
        // controller's measured input takes them as a dropout, held, and the
        // next step says so with fmi2Warning.
        for (what, x) in [
            ("NaN", f64::NAN),
            ("+inf", f64::INFINITY),
            ("-inf", f64::NEG_INFINITY),
        ] {
            if fmi_conformance::archive::takes_dropouts(&fmu.id) && kind == Kind::CoSimulation {
                let (inst, t) = drive(fmu, kind, St::StepComplete, "dropout").unwrap();
                let set =
                    unsafe { (inst.api().fmi2SetReal)(inst.c, vr1.as_ptr(), 1, [x].as_ptr()) };
                let step = inst.do_step(t, 1e-3);
                let warned = inst
                    .log
                    .take()
                    .iter()
                    .any(|r| r.status == WARNING && r.category == "logStatusWarning");
                c.check(
                    &format!("input = {what} held as a dropout"),
                    set == OK && step == WARNING && warned,
                    || {
                        format!(
                            "set {}, step {}, warning logged {warned}",
                            status_name(set),
                            status_name(step)
                        )
                    },
                );
            } else {
                refuse! {c; run, format!("input = {what}"), fmi2SetReal(vr1.as_ptr(), 1, [x].as_ptr());}
            }
        }
        let param = vars(fmu, |v| {
            v.causality == "parameter" && v.var_type == BaseType::Real
        })[0]
            .value_reference;
        refuse! {c;
            new, "parameter = NaN", fmi2SetReal([param].as_ptr(), 1, [f64::NAN].as_ptr());
            // fmi2SetupExperiment.
            new, "startTime NaN", fmi2SetupExperiment(0, 0.0, f64::NAN, 0, 0.0);
            new, "startTime inf", fmi2SetupExperiment(0, 0.0, f64::INFINITY, 0, 0.0);
            new, "stopTime < startTime", fmi2SetupExperiment(0, 0.0, 1.0, 1, 0.5);
            new, "stopTime NaN", fmi2SetupExperiment(0, 0.0, 0.0, 1, f64::NAN);
            // fmi2SetDebugLogging with a category the FMU does not declare.
            run, "unknown category",
                fmi2SetDebugLogging(1, 1, [c"logEverything".as_ptr()].as_ptr());
        }
    });
    cases.finish(
        "arguments_arrays_vr_types_causality",
        "NULL arrays, impossible counts, unknown and mistyped value references, causality/variability per state, non-finite values, setup and logging arguments",
    );
}

#[test]
fn step_sizes_times_and_model_exchange_arguments() {
    let cases = each_target("time", true, |c| {
        let (fmu, kind) = (c.fmu, c.kind);
        let nx = fmu.md.n_states();
        match kind {
            Kind::CoSimulation => {
                let (sc, step) = (St::StepComplete, "fmi2DoStep");
                for (what, h) in [
                    ("0", 0.0),
                    ("-1e-3", -1e-3),
                    ("NaN", f64::NAN),
                    ("+inf", f64::INFINITY),
                    ("-0", -0.0),
                ] {
                    c.refuses(sc, step, format!("h = {what}"), |i, t| i.do_step(t, h));
                }
                c.refuses(sc, step, "t = NaN", |i, t| i.do_step(f64::NAN + t, 1e-3));
                c.refuses(sc, step, "t ahead of the FMU", |i, t| {
                    i.do_step(t + 1.0, 1e-3)
                });
                c.refuses(sc, step, "t behind the FMU", |i, t| {
                    i.do_step(t - 1e-3, 1e-3)
                });
                let before = "before initialization";
                c.refuses(St::Instantiated, step, before, |i, _| i.do_step(0.0, 1e-3));
                c.returns(sc, step, "t off by rounding", OK, |i, t| {
                    i.do_step(t + 1e-15, 1e-3)
                });
                let no_prior = "noSetFMUStatePriorToCurrentPoint = false";
                c.returns(sc, step, no_prior, OK, |i, t| unsafe {
                    (i.api().fmi2DoStep)(i.c, t, 1e-3, 0)
                });
                // Past the stop time given to fmi2SetupExperiment.
                let stop_case = |h_last: f64| {
                    let inst = Instance::new(fmu, kind, "stop");
                    inst.setup(0.0, Some(0.01));
                    inst.enter_init();
                    inst.exit_init();
                    let mut t = 0.0;
                    for _ in 0..9 {
                        inst.do_step(t, 1e-3);
                        t += 1e-3;
                    }
                    inst.log.clear();
                    let s = inst.do_step(t, h_last);
                    (inst, s)
                };
                let (inst, s) = stop_case(1e-3); // ends at the stop time (rounded)
                c.check("fmi2DoStep ending at stopTime", s == OK, || inst.log.text());
                let (inst, s) = stop_case(2e-3);
                c.error("fmi2DoStep ending past stopTime", &inst, "fmi2DoStep", s);
                // Status queries: NULL outputs are errors, kinds that do
                // not apply are fmi2Discard.
                refuse! {c;
                    sc, "value NULL", fmi2GetStatus(DO_STEP_STATUS, null_mut());
                    sc, "value NULL", fmi2GetRealStatus(LAST_SUCCESSFUL_TIME, null_mut());
                    sc, "value NULL", fmi2GetIntegerStatus(DO_STEP_STATUS, null_mut());
                    sc, "value NULL", fmi2GetBooleanStatus(TERMINATED, null_mut());
                    sc, "value NULL", fmi2GetStringStatus(PENDING_STATUS, null_mut());
                }
                for k in [PENDING_STATUS, LAST_SUCCESSFUL_TIME, TERMINATED, 99, -1] {
                    returns! {c;
                        sc, format!("kind {k}"), fmi2GetStatus(k, &mut 0) => DISCARD;
                    }
                }
                for k in [DO_STEP_STATUS, PENDING_STATUS, TERMINATED, 99] {
                    returns! {c;
                        sc, format!("kind {k}"), fmi2GetRealStatus(k, &mut 0.0) => DISCARD;
                    }
                }
                for k in [DO_STEP_STATUS, LAST_SUCCESSFUL_TIME, 99] {
                    returns! {c;
                        sc, format!("kind {k}"), fmi2GetBooleanStatus(k, &mut 0) => DISCARD;
                    }
                }
                // After a discarded step the time is the last successful one.
                let (inst, t) = drive(fmu, kind, St::StepFailed, "discard").unwrap();
                let mut last = f64::NAN;
                let s = unsafe {
                    (inst.api().fmi2GetRealStatus)(inst.c, LAST_SUCCESSFUL_TIME, &mut last)
                };
                c.check(
                    "fmi2LastSuccessfulTime after fmi2Discard",
                    s == OK && last == t,
                    || format!("{} {last} vs {t}", status_name(s)),
                );
                let outs: Vec<Vr> = fmi_conformance::archive::reals(&fmu.md, "output");
                // Each Real output is finite, or fmi2Error says it cannot be
                // computed: never a silently wrong number.
                for &vr in &outs {
                    inst.log.clear();
                    let (s, y) = inst.get_real(&[vr]);
                    let named = inst
                        .log
                        .all()
                        .iter()
                        .any(|r| r.message.contains("non-finite"));
                    c.check(
                        &format!("output {vr} after fmi2Discard"),
                        (s == OK && y[0].is_finite()) || (s == ERROR && named),
                        || format!("{} {y:?}: {}", status_name(s), inst.log.text()),
                    );
                    if s == ERROR {
                        // Recovery the FMI way: restore an FMU state.
                        break;
                    }
                }
            }
            Kind::ModelExchange => {
                let ct = St::ContinuousTimeMode;
                let set_time = "fmi2SetTime";
                c.refuses(ct, set_time, "NaN", |i, _| i.set_time(f64::NAN));
                c.refuses(ct, set_time, "+inf", |i, _| i.set_time(f64::INFINITY));
                c.refuses(ct, set_time, "before the start", |i, _| i.set_time(-1e-3));
                c.refuses(ct, set_time, "before the last completed step", |i, _| {
                    i.set_time(0.02);
                    i.completed_integrator_step();
                    i.set_time(0.01)
                });
                c.refuses(ct, set_time, "before the last event", |i, _| {
                    i.set_time(0.02);
                    unsafe { (i.api().fmi2EnterEventMode)(i.c) };
                    i.set_time(0.015)
                });
                c.returns(ct, set_time, "back within the current step", OK, |i, _| {
                    i.set_time(0.02);
                    i.completed_integrator_step();
                    i.set_time(0.03);
                    i.set_time(0.025)
                });
                let stop_case = |t_end: f64| {
                    let inst = Instance::new(fmu, kind, "stop");
                    inst.setup(0.0, Some(0.01));
                    inst.enter_init();
                    inst.exit_init();
                    let mut info = EventInfo::default();
                    unsafe {
                        (inst.api().fmi2NewDiscreteStates)(inst.c, &mut info);
                        (inst.api().fmi2EnterContinuousTimeMode)(inst.c);
                    }
                    // An integrator may evaluate past the stop time ...
                    inst.set_time(0.05);
                    let (s1, _) = inst.get_derivatives(nx);
                    inst.set_time(t_end);
                    inst.log.clear();
                    // ... but not complete a step there.
                    let s = inst.completed_integrator_step();
                    (inst, s1, s)
                };
                let (inst, s1, s) = stop_case(0.01);
                c.check(
                    "derivatives past stopTime, step completed at it",
                    s1 == OK && s == OK,
                    || inst.log.text(),
                );
                let (inst, _, s) = stop_case(0.02);
                c.error(
                    "fmi2CompletedIntegratorStep past stopTime",
                    &inst,
                    "fmi2CompletedIntegratorStep",
                    s,
                );
                for wrong in [0, nx - 1, nx + 1, 1000] {
                    let x = vec![0.0; wrong.max(1)];
                    let mut y = vec![0.0; wrong.max(1)];
                    let what = format!("nx = {wrong}");
                    refuse! {c;
                        ct, &what, fmi2SetContinuousStates(x.as_ptr(), wrong);
                        ct, &what, fmi2GetContinuousStates(y.as_mut_ptr(), wrong);
                        ct, &what, fmi2GetDerivatives(y.as_mut_ptr(), wrong);
                        ct, &what, fmi2GetNominalsOfContinuousStates(y.as_mut_ptr(), wrong);
                    }
                }
                refuse! {c;
                    ct, "x NULL", fmi2SetContinuousStates(null(), nx);
                    ct, "x NULL", fmi2GetContinuousStates(null_mut(), nx);
                    ct, "NULL", fmi2GetDerivatives(null_mut(), nx);
                    ct, "NULL", fmi2GetNominalsOfContinuousStates(null_mut(), nx);
                }
                for (what, v) in [("NaN", f64::NAN), ("inf", f64::INFINITY)] {
                    let mut x = vec![0.0; nx];
                    x[nx - 1] = v;
                    let what = format!("x[last] = {what}");
                    c.refuses(ct, "fmi2SetContinuousStates", what, |i, _| i.set_states(&x));
                }
                refuse! {c;
                    ct, "ni = 1", fmi2GetEventIndicators([0.0].as_mut_ptr(), 1);
                    ct, "z NULL, ni = 3", fmi2GetEventIndicators(null_mut(), 3);
                }
                let em = St::EventMode;
                refuse! {c;
                    em, "eventInfo NULL", fmi2NewDiscreteStates(null_mut());
                    ct, "outputs NULL", fmi2CompletedIntegratorStep(1, null_mut(), null_mut());
                }
                // Derivatives that overflow are an error, never inf/NaN.
                let big = vec![1e308; nx];
                c.refuses(ct, "fmi2GetDerivatives", "overflowing", |i, _| {
                    i.set_states(&big);
                    i.get_derivatives(nx).0
                });
            }
        }
    });
    cases.finish("arguments_steps_times_me", "fmi2DoStep sizes and points, stopTime, status queries, fmi2SetTime, nx, NULL outputs, non-finite states");
}

#[test]
fn fmu_state_arguments() {
    let blob_of = |id: &str| {
        let (i, _) = drive(Fmu::get(id), Kind::CoSimulation, St::StepComplete, "blob").unwrap();
        let (_, s) = i.get_fmu_state();
        i.serialize(s).1
    };
    let cases = each_target("state", false, |c| {
        let (fmu, kind) = (c.fmu, c.kind);
        let run = running(kind);
        // A pointer that is no state: never dereferenced (the bytes stay).
        let mut fake = [0x5au8; 256];
        let fake_ptr = fake.as_mut_ptr() as FmuState;
        let no_state = "with a pointer that is no state";
        c.refuses(run, "fmi2SetFMUstate", no_state, |i, _| {
            i.set_fmu_state(fake_ptr)
        });
        c.refuses(run, "fmi2FreeFMUstate", no_state, |i, _| {
            let mut p = fake_ptr;
            i.free_fmu_state(&mut p)
        });
        let mut n = 0usize;
        refuse! {c;
            run, "of no state", fmi2SerializedFMUstateSize(fake_ptr, &mut n);
        }
        let mut p = fake_ptr;
        refuse! {c;
            run, "overwriting no state", fmi2GetFMUstate(&mut p);
        }
        c.check(
            "foreign pointers never written",
            fake.iter().all(|&b| b == 0x5a),
            || "bytes changed".into(),
        );
        c.refuses(run, "fmi2FreeFMUstate", "twice", |i, _| {
            let (_, mut s) = i.get_fmu_state();
            let mut copy = s;
            i.free_fmu_state(&mut s);
            i.free_fmu_state(&mut copy)
        });
        c.refuses(run, "fmi2SetFMUstate", "after fmi2FreeFMUstate", |i, _| {
            let (_, mut s) = i.get_fmu_state();
            let copy = s;
            i.free_fmu_state(&mut s);
            i.set_fmu_state(copy)
        });
        c.refuses(
            run,
            "fmi2SetFMUstate",
            "with another instance's state",
            |i, _| {
                let (other, _) = drive(fmu, kind, run, "other").unwrap();
                let (_, s) = other.get_fmu_state();
                i.set_fmu_state(s)
            },
        );
        c.refuses(run, "fmi2SerializeFMUstate", "buffer too small", |i, _| {
            let (_, s) = i.get_fmu_state();
            let mut buf = [0 as c_char; 8];
            unsafe { (i.api().fmi2SerializeFMUstate)(i.c, s, buf.as_mut_ptr(), buf.len()) }
        });
        let blob = {
            let (i, _) = drive(fmu, kind, run, "blob").unwrap();
            let (_, s) = i.get_fmu_state();
            i.serialize(s).1
        };
        let mut corrupt: Vec<(String, Vec<u8>)> = vec![
            ("empty".into(), Vec::new()),
            ("truncated by 1".into(), blob[..blob.len() - 1].to_vec()),
            ("truncated to half".into(), blob[..blob.len() / 2].to_vec()),
            ("one byte more".into(), [blob.clone(), vec![0]].concat()),
            (
                "garbage".into(),
                (0..=255u8).cycle().take(blob.len()).collect(),
            ),
            (
                "of another FMU".into(),
                blob_of(if fmu.id == "RnnDscController" {
                    "CompositeController"
                } else {
                    "RnnDscController"
                }),
            ),
        ];
        let mut bad_version = blob.clone();
        bad_version[4] ^= 0xff;
        corrupt.push(("with another format version".into(), bad_version));
        let mut bad_magic = blob.clone();
        bad_magic[0] = b'X';
        corrupt.push(("with a bad magic".into(), bad_magic));
        let mut huge_len = blob.clone();
        huge_len[8..16].copy_from_slice(&u64::MAX.to_le_bytes());
        corrupt.push(("with a length field of 2^64-1".into(), huge_len));
        if fmu.has_me() && fmu.has_cs() {
            let other = match kind {
                Kind::ModelExchange => Kind::CoSimulation,
                Kind::CoSimulation => Kind::ModelExchange,
            };
            let (i, _) = drive(fmu, other, running(other), "blob2").unwrap();
            let (_, s) = i.get_fmu_state();
            corrupt.push((
                format!("of the {} interface", other.short()),
                i.serialize(s).1,
            ));
        }
        if fmu.id == "FlexJointPlant" {
            let (i, _) = drive(Fmu::get("FlexJointPlant2"), kind, run, "blob3").unwrap();
            let (_, s) = i.get_fmu_state();
            corrupt.push(("of FlexJointPlant2".into(), i.serialize(s).1));
        }
        for (what, bytes) in &corrupt {
            c.refuses(run, "fmi2DeSerializeFMUstate", what, |i, _| {
                i.deserialize(bytes).0
            });
        }
        // Valid uses next to them.
        let (i, _) = drive(fmu, kind, run, "valid").unwrap();
        let (s0, mut a) = i.get_fmu_state();
        let again = unsafe { (i.api().fmi2GetFMUstate)(i.c, &mut a) }; // overwrite in place
        let (s1, bytes) = i.serialize(a);
        let mut b = a;
        let s2 = i.deserialize_into(&bytes, &mut b);
        let s3 = i.set_fmu_state(b);
        let mut null_state: FmuState = null_mut();
        let s4 = i.free_fmu_state(&mut null_state);
        let a0 = a;
        let s5 = i.free_fmu_state(&mut a);
        c.check(
            "get, overwrite, serialize, deserialize in place, set, free(NULL), free",
            [s0, again, s1, s2, s3, s4, s5] == [OK; 7] && b == a0,
            || format!("{:?} a {a0:?} b {b:?}", [s0, again, s1, s2, s3, s4, s5]),
        );
        c.check(
            "fmi2FreeFMUstate sets the pointer to NULL",
            a.is_null(),
            || format!("{a:?}"),
        );
    });
    cases.finish("arguments_fmu_state", "foreign, freed and other instances' state pointers, small buffers, corrupt and foreign serialized states");
}

/// What fmi2Instantiate is given as its callback functions.
#[derive(Clone, Copy, PartialEq)]
enum Callbacks {
    /// The logger and the memory functions.
    All,
    /// `logger` NULL.
    NoLogger,
    /// `allocateMemory` and `freeMemory` NULL.
    NoMemory,
    /// `functions` NULL.
    Null,
}

/// The arguments of an fmi2Instantiate call (`None`: NULL).
#[derive(Clone, Copy)]
struct Args<'a> {
    name: Option<&'a str>,
    fmu_type: i32,
    guid: Option<&'a str>,
    resources: Option<&'a str>,
    callbacks: Callbacks,
}

/// fmi2Instantiate with `args`; returns whether it gave a component (then
/// freed) and what was logged.
fn instantiate(fmu: &Fmu, args: Args) -> (bool, Vec<Record>) {
    let sink = Box::<LogSink>::default();
    let mut cb = callbacks(&sink);
    match args.callbacks {
        Callbacks::NoLogger => cb.logger = None,
        Callbacks::NoMemory => {
            cb.allocate_memory = None;
            cb.free_memory = None;
        }
        Callbacks::All | Callbacks::Null => {}
    }
    let cname = args.name.map(|s| CString::new(s).unwrap());
    let cguid = args.guid.map(|s| CString::new(s).unwrap());
    let cres = args.resources.map(|s| CString::new(s).unwrap());
    let p = |c: &Option<CString>| c.as_ref().map_or(null(), |c| c.as_ptr());
    let cbp: *const CallbackFunctions = if args.callbacks == Callbacks::Null {
        null()
    } else {
        &cb
    };
    let (name, ty, guid, res) = (p(&cname), args.fmu_type, p(&cguid), p(&cres));
    let c = unsafe { (fmu.api.fmi2Instantiate)(name, ty, guid, res, cbp, 0, 0) };
    let ok = !c.is_null();
    if ok {
        unsafe { (fmu.api.fmi2FreeInstance)(c) };
    }
    (ok, sink.take())
}

#[test]
fn instantiate_arguments() {
    let mut cases = Cases::default();
    let base = archive::work_dir().join("instantiate-cases");
    let _ = std::fs::remove_dir_all(&base);
    std::fs::create_dir_all(&base).unwrap();
    for id in ARCHIVES {
        let fmu = Fmu::get(id);
        let kind = if fmu.has_cs() {
            Kind::CoSimulation
        } else {
            Kind::ModelExchange
        };
        let guid = fmu.md.doc.guid.as_ref();
        let res = fmu.resource_uri();
        let file = std::fs::read_dir(fmu.resources())
            .unwrap()
            .next()
            .unwrap()
            .unwrap()
            .file_name();
        let valid = Args {
            name: Some("i"),
            fmu_type: kind.fmi_type(),
            guid: Some(guid),
            resources: Some(&res),
            callbacks: Callbacks::All,
        };
        // `args` must give no component and log an error naming
        // fmi2Instantiate and `needle` (with a logger to log to).
        let mut refuse = |what: &str, args: Args, needle: &str| {
            let (ok, records) = instantiate(fmu, args);
            let logged = matches!(args.callbacks, Callbacks::NoLogger | Callbacks::Null)
                || records.iter().any(|r| {
                    r.status == ERROR
                        && r.message.contains("fmi2Instantiate")
                        && r.message.contains(needle)
                });
            cases.check(
                &format!("{id}: fmi2Instantiate {what}"),
                !ok && logged,
                || {
                    format!(
                        "instance returned: {ok}; log: {:?}",
                        records.iter().map(|r| &r.message).collect::<Vec<_>>()
                    )
                },
            );
        };
        // GUID.
        let other = if id == "FlexJointPlant" {
            "FlexJointPlant2"
        } else {
            "FlexJointPlant"
        };
        let og = Fmu::get(other).md.doc.guid.to_string();
        let of_other = format!("GUID of {other}");
        let one_changed = guid.replacen('-', "_", 1);
        for (what, guid) in [
            (
                "GUID of zeros",
                Some("{00000000-0000-0000-0000-000000000000}"),
            ),
            (&of_other, Some(&og)),
            ("GUID empty", Some("")),
            ("GUID NULL", None),
            ("GUID with one character changed", Some(&one_changed)),
        ] {
            refuse(what, Args { guid, ..valid }, "GUID");
        }
        // fmuType.
        if !fmu.has_me() {
            let what = "fmi2ModelExchange for a CS-only binary";
            refuse(
                what,
                Args {
                    fmu_type: 0,
                    ..valid
                },
                "ModelExchange",
            );
        }
        for fmu_type in [2, -1] {
            refuse(
                &format!("fmuType {fmu_type}"),
                Args { fmu_type, ..valid },
                "fmuType",
            );
        }
        // Resource location.
        let missing = archive::file_uri(&base.join("does-not-exist"));
        let empty = base.join(format!("{id}-empty"));
        std::fs::create_dir_all(&empty).unwrap();
        let dir_as_file = base.join(format!("{id}-dir"));
        std::fs::create_dir_all(dir_as_file.join(&file)).unwrap();
        let garbage = base.join(format!("{id}-garbage"));
        std::fs::create_dir_all(&garbage).unwrap();
        std::fs::write(garbage.join(&file), b"\xff\xfe not = [toml").unwrap();
        let (empty, dir_as_file, garbage) = (
            archive::file_uri(&empty),
            archive::file_uri(&dir_as_file),
            archive::file_uri(&garbage),
        );
        for (what, resources, needle) in [
            ("location NULL", None::<&str>, "fmuResourceLocation"),
            ("folder missing", Some(&missing), "cannot"),
            ("folder without the file", Some(&empty), "cannot"),
            ("file unreadable (a folder)", Some(&dir_as_file), "cannot"),
            ("file garbage", Some(&garbage), "cannot"),
            (
                "location http://",
                Some("http://example.org/resources"),
                "not a file URI",
            ),
            (
                "location on a remote host",
                Some("file://server/share/resources"),
                "remote",
            ),
            (
                "location with a bad escape",
                Some("file:///tmp/%zz"),
                "escape",
            ),
            ("location empty", Some(""), "empty"),
        ] {
            refuse(
                &format!("resource {what}"),
                Args { resources, ..valid },
                needle,
            );
        }
        // Callbacks and name.
        for (what, callbacks) in [
            ("callbacks NULL", Callbacks::Null),
            ("logger NULL", Callbacks::NoLogger),
        ] {
            refuse(what, Args { callbacks, ..valid }, "");
        }
        for (what, name) in [
            ("instanceName NULL", None),
            ("instanceName empty", Some("")),
        ] {
            refuse(what, Args { name, ..valid }, "instanceName");
        }
        // Valid spellings.
        let plain = fmu.resources().to_string_lossy().into_owned();
        let short = format!("file:{plain}");
        let localhost = format!("file://localhost{plain}");
        let spaced = base.join(format!("{id} with space %"));
        std::fs::create_dir_all(&spaced).unwrap();
        // Every resource (a URDF arm has its URDF beside robot.toml).
        for entry in std::fs::read_dir(fmu.resources()).unwrap() {
            let name = entry.unwrap().file_name();
            std::fs::copy(fmu.resources().join(&name), spaced.join(&name)).unwrap();
        }
        let spaced_uri = archive::file_uri(&spaced);
        let all = Callbacks::All;
        for (what, r, callbacks) in [
            ("file:///", res.as_str(), all),
            ("file:/", short.as_str(), all),
            ("file://localhost/", localhost.as_str(), all),
            ("a plain path", plain.as_str(), all),
            (
                "a percent-encoded path with a space and %",
                spaced_uri.as_str(),
                all,
            ),
            (
                "no memory callbacks (canNotUseMemoryManagementFunctions)",
                res.as_str(),
                Callbacks::NoMemory,
            ),
        ] {
            let args = Args {
                name: Some("ok"),
                resources: Some(r),
                callbacks,
                ..valid
            };
            let (ok, records) = instantiate(fmu, args);
            cases.check(&format!("{id}: fmi2Instantiate accepts {what}"), ok, || {
                format!("{records:?}")
            });
        }
        let (v, p) = unsafe {
            (
                std::ffi::CStr::from_ptr((fmu.api.fmi2GetVersion)())
                    .to_string_lossy()
                    .into_owned(),
                std::ffi::CStr::from_ptr((fmu.api.fmi2GetTypesPlatform)())
                    .to_string_lossy()
                    .into_owned(),
            )
        };
        cases.check(
            &format!("{id}: fmi2GetVersion / fmi2GetTypesPlatform"),
            v == "2.0" && p == "default",
            || format!("{v} {p}"),
        );
    }
    cases.finish("arguments_instantiate", "GUID mismatch, fmuType, resource location, callbacks, logger, instance name; valid URI spellings");
}
