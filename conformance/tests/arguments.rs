//! Item 2 of the robustness issue: hostile arguments, checked once in the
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
use std::ptr::{null, null_mut};

fn vars(fmu: &Fmu, f: impl Fn(&Variable) -> bool) -> Vec<Variable> {
    fmu.md.filter(f).cloned().collect()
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

#[test]
fn arrays_value_references_types_and_causality() {
    let mut cases = Cases::default();
    for (fmu, kind) in targets() {
        let id = format!("{} {}", fmu.id, kind.short());
        let run = running(kind);
        let nvars = fmu.md.variables.len() as u32;
        let real = vars(fmu, |v| v.var_type == BaseType::Real);
        let input = vars(fmu, |v| v.causality == "input")[0].value_reference;
        let vr1 = [input];
        let mut out = [0.0f64; 4];
        let mut iout = [0i32; 4];
        let mut sout: [*const c_char; 4] = [null(); 4];
        macro_rules! err {
            ($state:expr, $name:expr, $func:expr, |$i:ident| $call:expr) => {{
                let ($i, _t) = drive(fmu, kind, $state, "args").unwrap();
                $i.log.clear();
                #[allow(unused_unsafe)]
                let s = unsafe { $call };
                cases.error(&format!("{id}: {}", $name), &$i, $func, s);
            }};
        }
        // NULL arrays with non-zero counts, and impossible counts.
        err!(run, "fmi2GetReal vr NULL", "fmi2GetReal", |i| (i
            .api()
            .fmi2GetReal)(
            i.c,
            null(),
            1,
            out.as_mut_ptr()
        ));
        err!(run, "fmi2GetReal value NULL", "fmi2GetReal", |i| (i
            .api()
            .fmi2GetReal)(
            i.c,
            vr1.as_ptr(),
            1,
            null_mut()
        ));
        err!(run, "fmi2GetReal nvr = SIZE_MAX", "fmi2GetReal", |i| (i
            .api()
            .fmi2GetReal)(
            i.c,
            vr1.as_ptr(),
            usize::MAX,
            out.as_mut_ptr()
        ));
        err!(run, "fmi2GetInteger vr NULL", "fmi2GetInteger", |i| (i
            .api()
            .fmi2GetInteger)(
            i.c,
            null(),
            2,
            iout.as_mut_ptr()
        ));
        err!(run, "fmi2GetInteger value NULL", "fmi2GetInteger", |i| (i
            .api()
            .fmi2GetInteger)(
            i.c,
            vr1.as_ptr(),
            1,
            null_mut()
        ));
        err!(run, "fmi2GetBoolean vr NULL", "fmi2GetBoolean", |i| (i
            .api()
            .fmi2GetBoolean)(
            i.c,
            null(),
            3,
            iout.as_mut_ptr()
        ));
        err!(
            run,
            "fmi2GetBoolean nvr = SIZE_MAX/4",
            "fmi2GetBoolean",
            |i| (i.api().fmi2GetBoolean)(i.c, vr1.as_ptr(), usize::MAX / 4, iout.as_mut_ptr())
        );
        err!(run, "fmi2GetString value NULL", "fmi2GetString", |i| (i
            .api()
            .fmi2GetString)(
            i.c,
            vr1.as_ptr(),
            1,
            null_mut()
        ));
        err!(
            St::Instantiated,
            "fmi2SetReal vr NULL",
            "fmi2SetReal",
            |i| (i.api().fmi2SetReal)(i.c, null(), 1, [0.0].as_ptr())
        );
        err!(
            St::Instantiated,
            "fmi2SetReal value NULL",
            "fmi2SetReal",
            |i| (i.api().fmi2SetReal)(i.c, vr1.as_ptr(), 1, null())
        );
        err!(
            St::Instantiated,
            "fmi2SetReal nvr = SIZE_MAX",
            "fmi2SetReal",
            |i| (i.api().fmi2SetReal)(i.c, vr1.as_ptr(), usize::MAX, [0.0].as_ptr())
        );
        err!(
            St::Instantiated,
            "fmi2SetInteger value NULL",
            "fmi2SetInteger",
            |i| (i.api().fmi2SetInteger)(i.c, vr1.as_ptr(), 1, null())
        );
        err!(
            St::Instantiated,
            "fmi2SetBoolean vr NULL",
            "fmi2SetBoolean",
            |i| (i.api().fmi2SetBoolean)(i.c, null(), 1, [1].as_ptr())
        );
        err!(
            St::Instantiated,
            "fmi2SetString value NULL",
            "fmi2SetString",
            |i| (i.api().fmi2SetString)(i.c, vr1.as_ptr(), 1, null())
        );
        err!(
            run,
            "fmi2SetDebugLogging categories NULL",
            "fmi2SetDebugLogging",
            |i| (i.api().fmi2SetDebugLogging)(i.c, 1, 2, null())
        );
        err!(
            run,
            "fmi2SetDebugLogging category NULL",
            "fmi2SetDebugLogging",
            |i| (i.api().fmi2SetDebugLogging)(i.c, 1, 1, [null()].as_ptr())
        );
        err!(
            run,
            "fmi2GetFMUstate FMUstate NULL",
            "fmi2GetFMUstate",
            |i| (i.api().fmi2GetFMUstate)(i.c, null_mut())
        );
        err!(
            run,
            "fmi2FreeFMUstate FMUstate NULL",
            "fmi2FreeFMUstate",
            |i| (i.api().fmi2FreeFMUstate)(i.c, null_mut())
        );
        err!(run, "fmi2SetFMUstate NULL", "fmi2SetFMUstate", |i| (i
            .api()
            .fmi2SetFMUstate)(
            i.c,
            null_mut()
        ));
        err!(
            run,
            "fmi2DeSerializeFMUstate bytes NULL",
            "fmi2DeSerializeFMUstate",
            |i| {
                let mut s = null_mut();
                (i.api().fmi2DeSerializeFMUstate)(i.c, null(), 64, &mut s)
            }
        );
        err!(
            run,
            "fmi2DeSerializeFMUstate FMUstate NULL",
            "fmi2DeSerializeFMUstate",
            |i| {
                (i.api().fmi2DeSerializeFMUstate)(i.c, [0 as c_char; 8].as_ptr(), 8, null_mut())
            }
        );
        err!(
            run,
            "fmi2SerializedFMUstateSize size NULL",
            "fmi2SerializedFMUstateSize",
            |i| {
                let (_, s) = i.get_fmu_state();
                (i.api().fmi2SerializedFMUstateSize)(i.c, s, null_mut())
            }
        );
        err!(
            run,
            "fmi2SerializeFMUstate buffer NULL",
            "fmi2SerializeFMUstate",
            |i| {
                let (_, s) = i.get_fmu_state();
                (i.api().fmi2SerializeFMUstate)(i.c, s, null_mut(), 1 << 20)
            }
        );
        // Unknown value references, every type, getters and setters.
        for bad in [nvars, nvars + 7, u32::MAX] {
            let b = [bad];
            err!(run, format!("fmi2GetReal vr {bad}"), "fmi2GetReal", |i| (i
                .api()
                .fmi2GetReal)(
                i.c,
                b.as_ptr(),
                1,
                out.as_mut_ptr()
            ));
            err!(
                run,
                format!("fmi2GetInteger vr {bad}"),
                "fmi2GetInteger",
                |i| (i.api().fmi2GetInteger)(i.c, b.as_ptr(), 1, iout.as_mut_ptr())
            );
            err!(
                run,
                format!("fmi2GetBoolean vr {bad}"),
                "fmi2GetBoolean",
                |i| (i.api().fmi2GetBoolean)(i.c, b.as_ptr(), 1, iout.as_mut_ptr())
            );
            err!(
                run,
                format!("fmi2GetString vr {bad}"),
                "fmi2GetString",
                |i| (i.api().fmi2GetString)(i.c, b.as_ptr(), 1, sout.as_mut_ptr())
            );
            err!(
                St::Instantiated,
                format!("fmi2SetReal vr {bad}"),
                "fmi2SetReal",
                |i| (i.api().fmi2SetReal)(i.c, b.as_ptr(), 1, [0.0].as_ptr())
            );
            err!(
                St::Instantiated,
                format!("fmi2SetInteger vr {bad}"),
                "fmi2SetInteger",
                |i| (i.api().fmi2SetInteger)(i.c, b.as_ptr(), 1, [0].as_ptr())
            );
            err!(
                St::Instantiated,
                format!("fmi2SetBoolean vr {bad}"),
                "fmi2SetBoolean",
                |i| (i.api().fmi2SetBoolean)(i.c, b.as_ptr(), 1, [0].as_ptr())
            );
            err!(
                St::Instantiated,
                format!("fmi2SetString vr {bad}"),
                "fmi2SetString",
                |i| (i.api().fmi2SetString)(i.c, b.as_ptr(), 1, [c"x".as_ptr()].as_ptr())
            );
            // A bad reference after good ones.
            let mixed = [input, input, bad];
            err!(
                run,
                format!("fmi2GetReal [ok, ok, {bad}]"),
                "fmi2GetReal",
                |i| (i.api().fmi2GetReal)(i.c, mixed.as_ptr(), 3, out.as_mut_ptr())
            );
        }
        // A value reference of another type.
        let r = [real[0].value_reference];
        err!(run, "fmi2GetInteger on a Real", "fmi2GetInteger", |i| (i
            .api()
            .fmi2GetInteger)(
            i.c,
            r.as_ptr(),
            1,
            iout.as_mut_ptr()
        ));
        err!(run, "fmi2GetBoolean on a Real", "fmi2GetBoolean", |i| (i
            .api()
            .fmi2GetBoolean)(
            i.c,
            r.as_ptr(),
            1,
            iout.as_mut_ptr()
        ));
        err!(run, "fmi2GetString on a Real", "fmi2GetString", |i| (i
            .api()
            .fmi2GetString)(
            i.c,
            r.as_ptr(),
            1,
            sout.as_mut_ptr()
        ));
        err!(
            St::Instantiated,
            "fmi2SetInteger on a Real",
            "fmi2SetInteger",
            |i| (i.api().fmi2SetInteger)(i.c, r.as_ptr(), 1, [1].as_ptr())
        );
        err!(
            St::Instantiated,
            "fmi2SetBoolean on a Real",
            "fmi2SetBoolean",
            |i| (i.api().fmi2SetBoolean)(i.c, r.as_ptr(), 1, [1].as_ptr())
        );
        for v in vars(fmu, |v| v.var_type != BaseType::Real) {
            let b = [v.value_reference];
            err!(
                run,
                format!("fmi2GetReal on {:?} {}", v.var_type, v.name),
                "fmi2GetReal",
                |i| (i.api().fmi2GetReal)(i.c, b.as_ptr(), 1, out.as_mut_ptr())
            );
            err!(
                St::Instantiated,
                format!("fmi2SetReal on {:?} {}", v.var_type, v.name),
                "fmi2SetReal",
                |i| (i.api().fmi2SetReal)(i.c, b.as_ptr(), 1, [1.0].as_ptr())
            );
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
                let name = format!(
                    "{func} {} ({} {}) in {st:?} [{label}]",
                    v.name, v.causality, v.variability
                );
                err!(st, name, func, |i| match v.var_type {
                    BaseType::Real => (i.api().fmi2SetReal)(
                        i.c,
                        b.as_ptr(),
                        1,
                        [v.start_f64().unwrap_or(0.0)].as_ptr()
                    ),
                    BaseType::Integer => (i.api().fmi2SetInteger)(
                        i.c,
                        b.as_ptr(),
                        1,
                        [v.start_f64().unwrap_or(0.0) as i32].as_ptr()
                    ),
                    _ => (i.api().fmi2SetBoolean)(
                        i.c,
                        b.as_ptr(),
                        1,
                        [v.start_f64().unwrap_or(0.0) as i32].as_ptr()
                    ),
                });
            }
        }
        // Non-finite values: NaN never, infinity only for parameters.
        for (what, x) in [
            ("NaN", f64::NAN),
            ("+inf", f64::INFINITY),
            ("-inf", f64::NEG_INFINITY),
        ] {
            err!(
                run,
                format!("fmi2SetReal input = {what}"),
                "fmi2SetReal",
                |i| (i.api().fmi2SetReal)(i.c, vr1.as_ptr(), 1, [x].as_ptr())
            );
        }
        let param = vars(fmu, |v| {
            v.causality == "parameter" && v.var_type == BaseType::Real
        })[0]
            .value_reference;
        err!(
            St::Instantiated,
            "fmi2SetReal parameter = NaN",
            "fmi2SetReal",
            |i| (i.api().fmi2SetReal)(i.c, [param].as_ptr(), 1, [f64::NAN].as_ptr())
        );
        // fmi2SetupExperiment.
        err!(
            St::Instantiated,
            "fmi2SetupExperiment startTime NaN",
            "fmi2SetupExperiment",
            |i| (i.api().fmi2SetupExperiment)(i.c, 0, 0.0, f64::NAN, 0, 0.0)
        );
        err!(
            St::Instantiated,
            "fmi2SetupExperiment startTime inf",
            "fmi2SetupExperiment",
            |i| (i.api().fmi2SetupExperiment)(i.c, 0, 0.0, f64::INFINITY, 0, 0.0)
        );
        err!(
            St::Instantiated,
            "fmi2SetupExperiment stopTime < startTime",
            "fmi2SetupExperiment",
            |i| (i.api().fmi2SetupExperiment)(i.c, 0, 0.0, 1.0, 1, 0.5)
        );
        err!(
            St::Instantiated,
            "fmi2SetupExperiment stopTime NaN",
            "fmi2SetupExperiment",
            |i| (i.api().fmi2SetupExperiment)(i.c, 0, 0.0, 0.0, 1, f64::NAN)
        );
        // fmi2SetDebugLogging with a category the FMU does not declare.
        err!(
            run,
            "fmi2SetDebugLogging unknown category",
            "fmi2SetDebugLogging",
            |i| (i.api().fmi2SetDebugLogging)(i.c, 1, 1, [c"logEverything".as_ptr()].as_ptr())
        );
    }
    cases.finish(
        "arguments_arrays_vr_types_causality",
        "NULL arrays, impossible counts, unknown and mistyped value references, causality/variability per state, non-finite values, setup and logging arguments",
    );
}

#[test]
fn step_sizes_times_and_model_exchange_arguments() {
    let mut cases = Cases::default();
    for (fmu, kind) in targets() {
        let id = format!("{} {}", fmu.id, kind.short());
        let nx = fmu.md.n_states;
        macro_rules! err {
            ($state:expr, $name:expr, $func:expr, |$i:ident, $t:ident| $call:expr) => {{
                let ($i, $t) = drive(fmu, kind, $state, "time").unwrap();
                $i.log.clear();
                #[allow(unused_unsafe)]
                let s = unsafe { $call };
                cases.error(&format!("{id}: {}", $name), &$i, $func, s);
            }};
        }
        macro_rules! ok {
            ($state:expr, $name:expr, $want:expr, |$i:ident, $t:ident| $call:expr) => {{
                let ($i, $t) = drive(fmu, kind, $state, "time-ok").unwrap();
                #[allow(unused_unsafe)]
                let s = unsafe { $call };
                let want: Status = $want;
                cases.check(&format!("{id}: {}", $name), s == want, || {
                    format!(
                        "returned {}, expected {}: {}",
                        status_name(s),
                        status_name(want),
                        $i.log.text()
                    )
                });
            }};
        }
        match kind {
            Kind::CoSimulation => {
                let sc = St::StepComplete;
                for (what, h) in [
                    ("0", 0.0),
                    ("-1e-3", -1e-3),
                    ("NaN", f64::NAN),
                    ("+inf", f64::INFINITY),
                    ("-0", -0.0),
                ] {
                    err!(
                        sc,
                        format!("fmi2DoStep h = {what}"),
                        "fmi2DoStep",
                        |i, t| i.do_step(t, h)
                    );
                }
                err!(sc, "fmi2DoStep t = NaN", "fmi2DoStep", |i, t| i
                    .do_step(f64::NAN + t, 1e-3));
                err!(sc, "fmi2DoStep t ahead of the FMU", "fmi2DoStep", |i, t| i
                    .do_step(t + 1.0, 1e-3));
                err!(sc, "fmi2DoStep t behind the FMU", "fmi2DoStep", |i, t| i
                    .do_step(t - 1e-3, 1e-3));
                err!(
                    St::Instantiated,
                    "fmi2DoStep before initialization",
                    "fmi2DoStep",
                    |i, _t| i.do_step(0.0, 1e-3)
                );
                ok!(sc, "fmi2DoStep t off by rounding", OK, |i, t| i
                    .do_step(t + 1e-15, 1e-3));
                ok!(
                    sc,
                    "fmi2DoStep noSetFMUStatePriorToCurrentPoint = false",
                    OK,
                    |i, t| (i.api().fmi2DoStep)(i.c, t, 1e-3, 0)
                );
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
                cases.check(
                    &format!("{id}: fmi2DoStep ending at stopTime"),
                    s == OK,
                    || inst.log.text(),
                );
                let (inst, s) = stop_case(2e-3);
                cases.error(
                    &format!("{id}: fmi2DoStep ending past stopTime"),
                    &inst,
                    "fmi2DoStep",
                    s,
                );
                // Status queries: NULL outputs are errors, kinds that do
                // not apply are fmi2Discard.
                err!(sc, "fmi2GetStatus value NULL", "fmi2GetStatus", |i, _t| (i
                    .api()
                    .fmi2GetStatus)(
                    i.c,
                    DO_STEP_STATUS,
                    null_mut()
                ));
                err!(
                    sc,
                    "fmi2GetRealStatus value NULL",
                    "fmi2GetRealStatus",
                    |i, _t| (i.api().fmi2GetRealStatus)(i.c, LAST_SUCCESSFUL_TIME, null_mut())
                );
                err!(
                    sc,
                    "fmi2GetIntegerStatus value NULL",
                    "fmi2GetIntegerStatus",
                    |i, _t| (i.api().fmi2GetIntegerStatus)(i.c, DO_STEP_STATUS, null_mut())
                );
                err!(
                    sc,
                    "fmi2GetBooleanStatus value NULL",
                    "fmi2GetBooleanStatus",
                    |i, _t| (i.api().fmi2GetBooleanStatus)(i.c, TERMINATED, null_mut())
                );
                err!(
                    sc,
                    "fmi2GetStringStatus value NULL",
                    "fmi2GetStringStatus",
                    |i, _t| (i.api().fmi2GetStringStatus)(i.c, PENDING_STATUS, null_mut())
                );
                for kind_arg in [PENDING_STATUS, LAST_SUCCESSFUL_TIME, TERMINATED, 99, -1] {
                    let mut v = 0;
                    ok!(
                        sc,
                        format!("fmi2GetStatus kind {kind_arg}"),
                        DISCARD,
                        |i, _t| (i.api().fmi2GetStatus)(i.c, kind_arg, &mut v)
                    );
                }
                for kind_arg in [DO_STEP_STATUS, PENDING_STATUS, TERMINATED, 99] {
                    let mut v = 0.0;
                    ok!(
                        sc,
                        format!("fmi2GetRealStatus kind {kind_arg}"),
                        DISCARD,
                        |i, _t| (i.api().fmi2GetRealStatus)(i.c, kind_arg, &mut v)
                    );
                }
                for kind_arg in [DO_STEP_STATUS, LAST_SUCCESSFUL_TIME, 99] {
                    let mut v = 0;
                    ok!(
                        sc,
                        format!("fmi2GetBooleanStatus kind {kind_arg}"),
                        DISCARD,
                        |i, _t| (i.api().fmi2GetBooleanStatus)(i.c, kind_arg, &mut v)
                    );
                }
                // After a discarded step the time is the last successful one.
                let (inst, t) = drive(fmu, kind, St::StepFailed, "discard").unwrap();
                let mut last = f64::NAN;
                let s = unsafe {
                    (inst.api().fmi2GetRealStatus)(inst.c, LAST_SUCCESSFUL_TIME, &mut last)
                };
                cases.check(
                    &format!("{id}: fmi2LastSuccessfulTime after fmi2Discard"),
                    s == OK && last == t,
                    || format!("{} {last} vs {t}", status_name(s)),
                );
                let outs: Vec<Vr> = fmu
                    .md
                    .filter(|v| v.causality == "output")
                    .map(|v| v.value_reference)
                    .collect();
                // Each output is finite, or fmi2Error says it cannot be
                // computed: never a silently wrong number.
                for &vr in &outs {
                    inst.log.clear();
                    let (s, y) = inst.get_real(&[vr]);
                    let named = inst
                        .log
                        .all()
                        .iter()
                        .any(|r| r.message.contains("non-finite"));
                    cases.check(
                        &format!("{id}: output {vr} after fmi2Discard"),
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
                err!(ct, "fmi2SetTime NaN", "fmi2SetTime", |i, _t| i
                    .set_time(f64::NAN));
                err!(ct, "fmi2SetTime +inf", "fmi2SetTime", |i, _t| i
                    .set_time(f64::INFINITY));
                err!(
                    ct,
                    "fmi2SetTime before the start",
                    "fmi2SetTime",
                    |i, _t| i.set_time(-1e-3)
                );
                err!(
                    ct,
                    "fmi2SetTime before the last completed step",
                    "fmi2SetTime",
                    |i, _t| {
                        i.set_time(0.02);
                        i.completed_integrator_step();
                        i.set_time(0.01)
                    }
                );
                err!(
                    ct,
                    "fmi2SetTime before the last event",
                    "fmi2SetTime",
                    |i, _t| {
                        i.set_time(0.02);
                        (i.api().fmi2EnterEventMode)(i.c);
                        i.set_time(0.015)
                    }
                );
                ok!(
                    ct,
                    "fmi2SetTime back within the current step",
                    OK,
                    |i, _t| {
                        i.set_time(0.02);
                        i.completed_integrator_step();
                        i.set_time(0.03);
                        i.set_time(0.025)
                    }
                );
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
                cases.check(
                    &format!("{id}: derivatives past stopTime, step completed at it"),
                    s1 == OK && s == OK,
                    || inst.log.text(),
                );
                let (inst, _, s) = stop_case(0.02);
                cases.error(
                    &format!("{id}: fmi2CompletedIntegratorStep past stopTime"),
                    &inst,
                    "fmi2CompletedIntegratorStep",
                    s,
                );
                for wrong in [0, nx - 1, nx + 1, 1000] {
                    let x = vec![0.0; wrong.max(1)];
                    let mut y = vec![0.0; wrong.max(1)];
                    err!(
                        ct,
                        format!("fmi2SetContinuousStates nx = {wrong}"),
                        "fmi2SetContinuousStates",
                        |i, _t| (i.api().fmi2SetContinuousStates)(i.c, x.as_ptr(), wrong)
                    );
                    err!(
                        ct,
                        format!("fmi2GetContinuousStates nx = {wrong}"),
                        "fmi2GetContinuousStates",
                        |i, _t| (i.api().fmi2GetContinuousStates)(i.c, y.as_mut_ptr(), wrong)
                    );
                    err!(
                        ct,
                        format!("fmi2GetDerivatives nx = {wrong}"),
                        "fmi2GetDerivatives",
                        |i, _t| (i.api().fmi2GetDerivatives)(i.c, y.as_mut_ptr(), wrong)
                    );
                    err!(
                        ct,
                        format!("fmi2GetNominalsOfContinuousStates nx = {wrong}"),
                        "fmi2GetNominalsOfContinuousStates",
                        |i, _t| (i.api().fmi2GetNominalsOfContinuousStates)(
                            i.c,
                            y.as_mut_ptr(),
                            wrong
                        )
                    );
                }
                err!(
                    ct,
                    "fmi2SetContinuousStates x NULL",
                    "fmi2SetContinuousStates",
                    |i, _t| (i.api().fmi2SetContinuousStates)(i.c, null(), nx)
                );
                err!(
                    ct,
                    "fmi2GetContinuousStates x NULL",
                    "fmi2GetContinuousStates",
                    |i, _t| (i.api().fmi2GetContinuousStates)(i.c, null_mut(), nx)
                );
                err!(
                    ct,
                    "fmi2GetDerivatives NULL",
                    "fmi2GetDerivatives",
                    |i, _t| (i.api().fmi2GetDerivatives)(i.c, null_mut(), nx)
                );
                err!(
                    ct,
                    "fmi2GetNominalsOfContinuousStates NULL",
                    "fmi2GetNominalsOfContinuousStates",
                    |i, _t| (i.api().fmi2GetNominalsOfContinuousStates)(i.c, null_mut(), nx)
                );
                for (what, v) in [("NaN", f64::NAN), ("inf", f64::INFINITY)] {
                    let mut x = vec![0.0; nx];
                    x[nx - 1] = v;
                    err!(
                        ct,
                        format!("fmi2SetContinuousStates x[last] = {what}"),
                        "fmi2SetContinuousStates",
                        |i, _t| i.set_states(&x)
                    );
                }
                err!(
                    ct,
                    "fmi2GetEventIndicators ni = 1",
                    "fmi2GetEventIndicators",
                    |i, _t| (i.api().fmi2GetEventIndicators)(i.c, [0.0].as_mut_ptr(), 1)
                );
                err!(
                    ct,
                    "fmi2GetEventIndicators z NULL, ni = 3",
                    "fmi2GetEventIndicators",
                    |i, _t| (i.api().fmi2GetEventIndicators)(i.c, null_mut(), 3)
                );
                err!(
                    St::EventMode,
                    "fmi2NewDiscreteStates eventInfo NULL",
                    "fmi2NewDiscreteStates",
                    |i, _t| (i.api().fmi2NewDiscreteStates)(i.c, null_mut())
                );
                err!(
                    ct,
                    "fmi2CompletedIntegratorStep outputs NULL",
                    "fmi2CompletedIntegratorStep",
                    |i, _t| (i.api().fmi2CompletedIntegratorStep)(i.c, 1, null_mut(), null_mut())
                );
                // Derivatives that overflow are an error, never inf/NaN.
                let big = vec![1e308; nx];
                err!(
                    ct,
                    "fmi2GetDerivatives overflowing",
                    "fmi2GetDerivatives",
                    |i, _t| {
                        i.set_states(&big);
                        i.get_derivatives(nx).0
                    }
                );
            }
        }
    }
    cases.finish("arguments_steps_times_me", "fmi2DoStep sizes and points, stopTime, status queries, fmi2SetTime, nx, NULL outputs, non-finite states");
}

#[test]
fn fmu_state_arguments() {
    let mut cases = Cases::default();
    let blob_of = |id: &str| {
        let (i, _) = drive(Fmu::get(id), Kind::CoSimulation, St::StepComplete, "blob").unwrap();
        let (_, s) = i.get_fmu_state();
        i.serialize(s).1
    };
    for (fmu, kind) in targets() {
        let id = format!("{} {}", fmu.id, kind.short());
        let run = running(kind);
        macro_rules! err {
            ($name:expr, $func:expr, |$i:ident| $call:expr) => {{
                let ($i, _t) = drive(fmu, kind, run, "state").unwrap();
                #[allow(unused_unsafe)]
                let s = unsafe { $call };
                cases.error(&format!("{id}: {}", $name), &$i, $func, s);
            }};
        }
        // A pointer that is no state: never dereferenced (the bytes stay).
        let mut fake = [0x5au8; 256];
        let fake_ptr = fake.as_mut_ptr() as FmuState;
        err!(
            "fmi2SetFMUstate with a pointer that is no state",
            "fmi2SetFMUstate",
            |i| i.set_fmu_state(fake_ptr)
        );
        err!(
            "fmi2FreeFMUstate with a pointer that is no state",
            "fmi2FreeFMUstate",
            |i| {
                let mut p = fake_ptr;
                i.free_fmu_state(&mut p)
            }
        );
        err!(
            "fmi2SerializedFMUstateSize of no state",
            "fmi2SerializedFMUstateSize",
            |i| {
                let mut n = 0;
                (i.api().fmi2SerializedFMUstateSize)(i.c, fake_ptr, &mut n)
            }
        );
        err!(
            "fmi2GetFMUstate overwriting no state",
            "fmi2GetFMUstate",
            |i| {
                let mut p = fake_ptr;
                (i.api().fmi2GetFMUstate)(i.c, &mut p)
            }
        );
        cases.check(
            &format!("{id}: foreign pointers never written"),
            fake.iter().all(|&b| b == 0x5a),
            || "bytes changed".into(),
        );
        err!("fmi2FreeFMUstate twice", "fmi2FreeFMUstate", |i| {
            let (_, mut s) = i.get_fmu_state();
            let mut copy = s;
            i.free_fmu_state(&mut s);
            i.free_fmu_state(&mut copy)
        });
        err!(
            "fmi2SetFMUstate after fmi2FreeFMUstate",
            "fmi2SetFMUstate",
            |i| {
                let (_, mut s) = i.get_fmu_state();
                let copy = s;
                i.free_fmu_state(&mut s);
                i.set_fmu_state(copy)
            }
        );
        err!(
            "fmi2SetFMUstate with another instance's state",
            "fmi2SetFMUstate",
            |i| {
                let (other, _) = drive(fmu, kind, run, "other").unwrap();
                let (_, s) = other.get_fmu_state();
                i.set_fmu_state(s)
            }
        );
        err!(
            "fmi2SerializeFMUstate buffer too small",
            "fmi2SerializeFMUstate",
            |i| {
                let (_, s) = i.get_fmu_state();
                let mut buf = [0 as c_char; 8];
                (i.api().fmi2SerializeFMUstate)(i.c, s, buf.as_mut_ptr(), buf.len())
            }
        );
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
            err!(
                format!("fmi2DeSerializeFMUstate {what}"),
                "fmi2DeSerializeFMUstate",
                |i| i.deserialize(bytes).0
            );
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
        cases.check(
            &format!(
                "{id}: get, overwrite, serialize, deserialize in place, set, free(NULL), free"
            ),
            [s0, again, s1, s2, s3, s4, s5] == [OK; 7] && b == a0,
            || format!("{:?} a {a0:?} b {b:?}", [s0, again, s1, s2, s3, s4, s5]),
        );
        cases.check(
            &format!("{id}: fmi2FreeFMUstate sets the pointer to NULL"),
            a.is_null(),
            || format!("{a:?}"),
        );
    }
    cases.finish("arguments_fmu_state", "foreign, freed and other instances' state pointers, small buffers, corrupt and foreign serialized states");
}

/// fmi2Instantiate with the given arguments; returns the component (freed)
/// and what was logged.
#[allow(clippy::too_many_arguments)]
fn instantiate(
    fmu: &Fmu,
    name: Option<&str>,
    fmu_type: i32,
    guid: Option<&str>,
    resources: Option<&str>,
    callbacks_mode: u8,
) -> (bool, Vec<Record>) {
    let sink = Box::<LogSink>::default();
    let mut cb = callbacks(&sink);
    match callbacks_mode {
        1 => cb.logger = None,
        2 => {
            cb.allocate_memory = None;
            cb.free_memory = None;
        }
        _ => {}
    }
    let cname = name.map(|s| CString::new(s).unwrap());
    let cguid = guid.map(|s| CString::new(s).unwrap());
    let cres = resources.map(|s| CString::new(s).unwrap());
    let p = |c: &Option<CString>| c.as_ref().map_or(null(), |c| c.as_ptr());
    let cbp: *const CallbackFunctions = if callbacks_mode == 3 { null() } else { &cb };
    let c =
        unsafe { (fmu.api.fmi2Instantiate)(p(&cname), fmu_type, p(&cguid), p(&cres), cbp, 0, 0) };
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
        let t = kind.fmi_type();
        let guid = fmu.md.guid.as_str();
        let res = fmu.resource_uri();
        let file = std::fs::read_dir(fmu.resources())
            .unwrap()
            .next()
            .unwrap()
            .unwrap()
            .file_name();
        let mut refuse = |what: &str,
                          name: Option<&str>,
                          ty: i32,
                          g: Option<&str>,
                          r: Option<&str>,
                          mode: u8,
                          needle: &str| {
            let (ok, records) = instantiate(fmu, name, ty, g, r, mode);
            let logged = mode == 1
                || mode == 3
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
        refuse(
            "GUID of zeros",
            Some("i"),
            t,
            Some("{00000000-0000-0000-0000-000000000000}"),
            Some(&res),
            0,
            "GUID",
        );
        let other = if id == "FlexJointPlant" {
            "FlexJointPlant2"
        } else {
            "FlexJointPlant"
        };
        let og = Fmu::get(other).md.guid.clone();
        refuse(
            &format!("GUID of {other}"),
            Some("i"),
            t,
            Some(&og),
            Some(&res),
            0,
            "GUID",
        );
        refuse("GUID empty", Some("i"), t, Some(""), Some(&res), 0, "GUID");
        refuse("GUID NULL", Some("i"), t, None, Some(&res), 0, "GUID");
        refuse(
            "GUID with one character changed",
            Some("i"),
            t,
            Some(&guid.replacen('-', "_", 1)),
            Some(&res),
            0,
            "GUID",
        );
        // fmuType.
        if !fmu.has_me() {
            refuse(
                "fmi2ModelExchange for a CS-only binary",
                Some("i"),
                0,
                Some(guid),
                Some(&res),
                0,
                "ModelExchange",
            );
        }
        refuse(
            "fmuType 2",
            Some("i"),
            2,
            Some(guid),
            Some(&res),
            0,
            "fmuType",
        );
        refuse(
            "fmuType -1",
            Some("i"),
            -1,
            Some(guid),
            Some(&res),
            0,
            "fmuType",
        );
        // Resource location.
        refuse(
            "resource location NULL",
            Some("i"),
            t,
            Some(guid),
            None,
            0,
            "fmuResourceLocation",
        );
        let missing = archive::file_uri(&base.join("does-not-exist"));
        refuse(
            "resource folder missing",
            Some("i"),
            t,
            Some(guid),
            Some(&missing),
            0,
            "cannot",
        );
        let empty = base.join(format!("{id}-empty"));
        std::fs::create_dir_all(&empty).unwrap();
        refuse(
            "resource folder without the file",
            Some("i"),
            t,
            Some(guid),
            Some(&archive::file_uri(&empty)),
            0,
            "cannot",
        );
        let dir_as_file = base.join(format!("{id}-dir"));
        std::fs::create_dir_all(dir_as_file.join(&file)).unwrap();
        refuse(
            "resource file unreadable (a folder)",
            Some("i"),
            t,
            Some(guid),
            Some(&archive::file_uri(&dir_as_file)),
            0,
            "cannot",
        );
        let garbage = base.join(format!("{id}-garbage"));
        std::fs::create_dir_all(&garbage).unwrap();
        std::fs::write(garbage.join(&file), b"\xff\xfe not = [toml").unwrap();
        refuse(
            "resource file garbage",
            Some("i"),
            t,
            Some(guid),
            Some(&archive::file_uri(&garbage)),
            0,
            "cannot",
        );
        refuse(
            "resource location http://",
            Some("i"),
            t,
            Some(guid),
            Some("http://example.org/resources"),
            0,
            "not a file URI",
        );
        refuse(
            "resource location on a remote host",
            Some("i"),
            t,
            Some(guid),
            Some("file://server/share/resources"),
            0,
            "remote",
        );
        refuse(
            "resource location with a bad escape",
            Some("i"),
            t,
            Some(guid),
            Some("file:///tmp/%zz"),
            0,
            "escape",
        );
        refuse(
            "resource location empty",
            Some("i"),
            t,
            Some(guid),
            Some(""),
            0,
            "empty",
        );
        // Callbacks and name.
        refuse(
            "callbacks NULL",
            Some("i"),
            t,
            Some(guid),
            Some(&res),
            3,
            "",
        );
        refuse("logger NULL", Some("i"), t, Some(guid), Some(&res), 1, "");
        refuse(
            "instanceName NULL",
            None,
            t,
            Some(guid),
            Some(&res),
            0,
            "instanceName",
        );
        refuse(
            "instanceName empty",
            Some(""),
            t,
            Some(guid),
            Some(&res),
            0,
            "instanceName",
        );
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
        for (what, r, mode) in [
            ("file:///", res.as_str(), 0),
            ("file:/", short.as_str(), 0),
            ("file://localhost/", localhost.as_str(), 0),
            ("a plain path", plain.as_str(), 0),
            (
                "a percent-encoded path with a space and %",
                spaced_uri.as_str(),
                0,
            ),
            (
                "no memory callbacks (canNotUseMemoryManagementFunctions)",
                res.as_str(),
                2,
            ),
        ] {
            let (ok, records) = instantiate(fmu, Some("ok"), t, Some(guid), Some(r), mode);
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
