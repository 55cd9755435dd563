//! Leak test: N cycles per FMU and interface of
//! instantiate / initialize / step / get, serialize, deserialize, set and
//! free FMU states / terminate / free instance (every tenth cycle also an
//! error path, a failed instantiation, a panic; logging on in every
//! tenth),
//! on the release binaries of `target/fmu/`. Run under valgrind by
//! `cargo xtask test` (20 cycles: every path of `cycle` twice) and
//! `cargo xtask test --full` (1000), one process per FMU:
//!
//!   valgrind --leak-check=full --errors-for-leak-kinds=definite \
//!       --error-exitcode=1 target/debug/leak_cycles --cycles 1000 --fmu ID
//!
//! Every cycle leaves one FMU state for fmi2FreeInstance to free (the
//! standard: it frees all memory the FMU allocated).

use fmi_conformance::archive::BaseType;
use fmi_conformance::fmi::{ERROR, FATAL, OK};
use fmi_conformance::*;
use std::process::ExitCode;

fn check(what: &str, got: i32, want: i32) -> Result<(), String> {
    if got == want {
        Ok(())
    } else {
        Err(format!("{what}: status {got}, expected {want}"))
    }
}

/// One cycle on a new instance; a failure carries what the FMU logged.
fn cycle(fmu: &'static Fmu, kind: Kind, i: usize) -> Result<(), String> {
    let inst = Instance::with_logging(fmu, kind, &format!("leak{i}"), i.is_multiple_of(10));
    let result = cycle_on(&inst, i);
    let log = inst.log.text();
    drop(inst); // fmi2FreeInstance
    result.map_err(|e| {
        if log.is_empty() {
            e
        } else {
            format!("{e}; the FMU logged:\n{log}")
        }
    })
}

/// The calls of a cycle on `inst`, which is freed by the caller.
fn cycle_on(inst: &Instance, i: usize) -> Result<(), String> {
    let (fmu, kind) = (inst.fmu, inst.kind);
    let md = &fmu.md;
    let inputs = archive::reals(md, "input");
    let outputs = archive::reals(md, "output");
    let integer_outputs: Vec<u32> = md
        .variables
        .iter()
        .filter(|v| v.causality == "output" && v.var_type == BaseType::Integer)
        .map(|v| v.value_reference)
        .collect();
    let param = md
        .variables
        .iter()
        .find(|v| v.causality == "parameter" && v.var_type == BaseType::Real)
        .unwrap();
    check("fmi2SetupExperiment", inst.setup(0.0, Some(1.0)), OK)?;
    check(
        "fmi2SetReal parameter",
        inst.set_real(&[param.value_reference], &[param.start_f64().unwrap()]),
        OK,
    )?;
    check("fmi2EnterInitializationMode", inst.enter_init(), OK)?;
    check("fmi2ExitInitializationMode", inst.exit_init(), OK)?;
    let n = md.n_states();
    let u: Vec<f64> = inputs.iter().map(|_| 0.1).collect();
    if kind == Kind::ModelExchange {
        let mut info = fmi::EventInfo::default();
        check(
            "fmi2NewDiscreteStates",
            unsafe { (inst.api().fmi2NewDiscreteStates)(inst.c, &mut info) },
            OK,
        )?;
        check(
            "fmi2EnterContinuousTimeMode",
            unsafe { (inst.api().fmi2EnterContinuousTimeMode)(inst.c) },
            OK,
        )?;
    }
    for k in 0..5 {
        let t = k as f64 * 1e-3;
        check("fmi2SetReal inputs", inst.set_real(&inputs, &u), OK)?;
        match kind {
            Kind::CoSimulation => check("fmi2DoStep", inst.do_step(t, 1e-3), OK)?,
            Kind::ModelExchange => {
                let (s, mut x) = inst.get_states(n);
                check("fmi2GetContinuousStates", s, OK)?;
                let (s, dx) = inst.get_derivatives(n);
                check("fmi2GetDerivatives", s, OK)?;
                for (a, b) in x.iter_mut().zip(dx) {
                    *a += 1e-3 * b;
                }
                check("fmi2SetTime", inst.set_time(t + 1e-3), OK)?;
                check("fmi2SetContinuousStates", inst.set_states(&x), OK)?;
                check(
                    "fmi2CompletedIntegratorStep",
                    inst.completed_integrator_step(),
                    OK,
                )?;
            }
        }
        check("fmi2GetReal", inst.get_real(&outputs).0, OK)?;
        check("fmi2GetInteger", inst.get_integer(&integer_outputs).0, OK)?;
    }
    // FMU states: get, serialize, deserialize, set, free both.
    let (s, mut a) = inst.get_fmu_state();
    check("fmi2GetFMUstate", s, OK)?;
    let (s, blob) = inst.serialize(a);
    check("fmi2SerializeFMUstate", s, OK)?;
    let (s, mut b) = inst.deserialize(&blob);
    check("fmi2DeSerializeFMUstate", s, OK)?;
    check("fmi2SetFMUstate", inst.set_fmu_state(b), OK)?;
    check(
        "fmi2GetFMUstate (overwrite)",
        unsafe { (inst.api().fmi2GetFMUstate)(inst.c, &mut a) },
        OK,
    )?;
    check("fmi2FreeFMUstate", inst.free_fmu_state(&mut a), OK)?;
    check("fmi2FreeFMUstate", inst.free_fmu_state(&mut b), OK)?;
    // One state left for fmi2FreeInstance.
    check("fmi2GetFMUstate (kept)", inst.get_fmu_state().0, OK)?;
    match i % 10 {
        // Error paths: messages, corrupt blobs, refused calls, reset.
        3 => {
            check(
                "fmi2GetReal unknown vr",
                inst.get_real(&[u32::MAX]).0,
                ERROR,
            )?;
            check(
                "fmi2DeSerializeFMUstate corrupt",
                inst.deserialize(&blob[..blob.len() / 2]).0,
                ERROR,
            )?;
            check(
                "fmi2SetDebugLogging unknown",
                inst.set_debug_logging(true, &["%s nothing"]),
                ERROR,
            )?;
            check("fmi2Reset", inst.reset(), OK)?;
            check(
                "fmi2DoStep before initialization",
                inst.do_step(0.0, 1e-3),
                ERROR,
            )?;
            check("fmi2Reset", inst.reset(), OK)?;
        }
        // A failed instantiation (GUID mismatch) allocates and frees.
        4 => {
            let sink = instance::LogSink::default();
            let cb = instance::callbacks(&sink);
            let c = instance::instantiate(fmu, kind, "bad", "{not-the-guid}", &cb, true);
            if !c.is_null() {
                return Err("fmi2Instantiate accepted a wrong GUID".into());
            }
        }
        // The panic path.
        5 => {
            inst.inject_panic("fmi2GetReal");
            check(
                "fmi2GetReal (injected panic)",
                inst.get_real(&outputs).0,
                FATAL,
            )?;
        }
        _ => check("fmi2Terminate", inst.terminate(), OK)?,
    }
    Ok(())
}

fn main() -> ExitCode {
    let mut cycles = 1000usize;
    let mut only: Option<String> = None;
    let args: Vec<String> = std::env::args().skip(1).collect();
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--cycles" => cycles = it.next().and_then(|s| s.parse().ok()).unwrap_or(cycles),
            "--fmu" => only = it.next().cloned(),
            "--list" => {
                for id in ARCHIVES {
                    println!("{id}");
                }
                return ExitCode::SUCCESS;
            }
            other => {
                eprintln!("leak_cycles: unknown argument {other} (--cycles N, --fmu ID, --list)");
                return ExitCode::FAILURE;
            }
        }
    }
    let ids: Vec<&str> = ARCHIVES
        .into_iter()
        .filter(|id| only.as_deref().is_none_or(|o| o == *id))
        .collect();
    if ids.is_empty() {
        eprintln!("leak_cycles: --fmu {only:?} is none of {ARCHIVES:?}");
        return ExitCode::FAILURE;
    }
    let mut targets = Vec::new();
    for id in &ids {
        if let Err(e) = archive::archive_path(id) {
            eprintln!("leak_cycles: {e}");
            return ExitCode::FAILURE;
        }
        let fmu = Fmu::get(id);
        if fmu.has_me() {
            targets.push((fmu, Kind::ModelExchange));
        }
        if fmu.has_cs() {
            targets.push((fmu, Kind::CoSimulation));
        }
    }
    let start = std::time::Instant::now();
    for (fmu, kind) in &targets {
        for i in 0..cycles {
            if let Err(e) = cycle(fmu, *kind, i) {
                eprintln!("leak_cycles: {} {} cycle {i}: {e}", fmu.id, kind.short());
                return ExitCode::FAILURE;
            }
        }
    }
    let total = cycles * targets.len();
    let name = match &only {
        Some(id) => format!("leak_cycles_{id}"),
        None => "leak_cycles".to_string(),
    };
    record_count(
        &name,
        total,
        &format!("{cycles} cycles x {} interfaces", targets.len()),
    );
    println!(
        "leak_cycles: {total} cycles of {} ({cycles} per interface) in {:.1} s",
        ids.join(", "),
        start.elapsed().as_secs_f64()
    );
    ExitCode::SUCCESS
}
