//! `cargo xtask`: build and package the FMUs, run the tests, reproduce
//! the paper.
//!
//!   cargo xtask bundle [--robot FILE.toml --name ID [--plant-only]]
//!   cargo xtask families [--quick] [--jobs N]
//!   cargo xtask interface [--check]
//!   cargo xtask test [--quick | --full]
//!   cargo xtask reproduce [--quick] [--update-docs]
//!   cargo xtask demo
//!   cargo xtask cosim --controller FMU --plant FMU [--set NAME=VALUE ...]
//!   cargo xtask sweep SPEC.toml [--workers N] [--scheduler tcp://HOST:PORT] [--out DIR]
//!   cargo xtask bench [--quick] [--no-criterion] [--no-fmpy] [--no-callgrind] [--no-wall]
//!   cargo xtask fuzz [TARGET] [--time S] | --seed-corpus | --list

mod bundle;
mod families;
mod fuzz;
mod interface;
mod systems;
mod tiers;
mod verify;

use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("xtask lives in the workspace")
        .to_path_buf()
}

/// Runs a command in the workspace root, failing with its name.
fn run(cmd: &mut Command) -> Result<(), String> {
    let shown = format!("{cmd:?}");
    eprintln!("xtask: {shown}");
    let status = cmd
        .current_dir(root())
        .status()
        .map_err(|e| format!("{shown}: {e}"))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!("{shown} failed with {status}"))
    }
}

fn cargo() -> Command {
    Command::new(std::env::var("CARGO").unwrap_or_else(|_| "cargo".into()))
}

fn venv_python() -> Result<PathBuf, String> {
    run(Command::new("bash").arg("scripts/setup-venv.sh"))?;
    Ok(root().join(".venv/bin/python"))
}

fn usage() -> String {
    "usage: cargo xtask <bundle [--robot FILE.toml --name ID [--plant-only]] | families [--quick] [--jobs N] | interface [--check] | test [--quick | --full] | reproduce [--quick] [--update-docs] | demo \
     | cosim ARGS (see cargo xtask cosim --help) \
     | sweep SPEC.toml [--workers N] [--scheduler tcp://HOST:PORT] [--out DIR] \
     | bench [--quick] [--no-criterion] [--no-fmpy] [--no-callgrind] [--no-wall] \
     | fuzz [TARGET] [--time S] | fuzz --seed-corpus | fuzz --list>"
        .into()
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.first().map(String::as_str) {
        Some("bundle") => bundle::bundle_cli(&args[1..]).map(|_| ()),
        Some("interface") => interface::interface_cli(&args[1..]),
        Some("families") => families::families_cli(&args[1..]),
        Some("test") => tiers::test(&args[1..]),
        Some("demo") => demo(),
        Some("reproduce") => reproduce(&args[1..]),
        Some("cosim") => cosim(&args[1..]),
        Some("bench") => bench(&args[1..]),
        Some("sweep") => sweep(&args[1..]),
        Some("fuzz") => fuzz::fuzz_cli(&args[1..]),
        _ => Err(usage()),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("xtask: error: {e}");
            ExitCode::FAILURE
        }
    }
}

/// Builds the FMUs and runs the plant demo in fmpy.
fn demo() -> Result<(), String> {
    bundle::bundle_cli(&[])?;
    let py = venv_python()?;
    run(Command::new(py).arg("python/examples/plant_demo.py"))
}

/// Builds the FMUs and reproduces the paper's single-link runs through
/// fmpy: target/repro/ (results.json, CSV, PNG, the generated tables in
/// reproduction.md, wall times in timings.txt), every case a second time
/// through the native runner; then checks the reproduction's acceptance on
/// the results it has just written (python/reproduction/acceptance.py; not
/// after --quick, whose fewer seeds it does not accept). docs/reproduction.md
/// and docs/figures/ are written only with --update-docs, where they differ.
fn reproduce(args: &[String]) -> Result<(), String> {
    bundle::bundle_cli(&[])?;
    let py = venv_python()?;
    // The same cases a second time through the native runner.
    let native = build_runner()?;
    let mut cmd = Command::new(&py);
    cmd.arg("python/reproduction/reproduce.py")
        .args(args)
        .arg("--native")
        .arg(native);
    run(&mut cmd)?;
    if args.iter().any(|a| a == "--quick") {
        eprintln!(
            "xtask: --quick: the reproduction's acceptance is not checked (it asks for every seed)"
        );
        return Ok(());
    }
    run(Command::new(&py).args([
        "-m",
        "pytest",
        "-q",
        "-p",
        "no:cacheprovider",
        "python/reproduction/acceptance.py",
    ]))
}

/// Builds the native co-simulation runner; returns its path.
fn build_runner() -> Result<PathBuf, String> {
    run(cargo().args(["build", "--release", "--quiet", "-p", "flexjoint-cosim"]))?;
    Ok(root().join("target/release/flexjoint-cosim"))
}

/// The native closed loop of two archives of target/fmu/ (names or paths).
fn cosim(args: &[String]) -> Result<(), String> {
    let bin = build_runner()?;
    let fmu_dir = root().join("target/fmu");
    let mut cmd = Command::new(bin);
    cmd.arg("--fmu-dir").arg(fmu_dir).args(args);
    // Relative paths (--csv, archives) are the caller's.
    let status = cmd.status().map_err(|e| format!("flexjoint-cosim: {e}"))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!("flexjoint-cosim failed with {status}"))
    }
}

/// A parameter study on Dask (`python -m flexjoint_fmu.sweep`, docs/sweeps.md): the
/// archives and the release runner first; SPEC and --out are the caller's
/// paths.
fn sweep(args: &[String]) -> Result<(), String> {
    let here = std::env::current_dir().map_err(|e| e.to_string())?;
    let mut it = args.iter();
    let mut pass: Vec<std::ffi::OsString> = Vec::new();
    let mut spec = None;
    while let Some(a) = it.next() {
        match a.as_str() {
            "--workers" | "--scheduler" => {
                let v = it.next().ok_or(format!("{a} needs a value"))?;
                pass.extend([a.into(), v.into()]);
            }
            "--out" => {
                let v = it.next().ok_or("--out needs a folder")?;
                pass.extend(["--out".into(), here.join(v).into_os_string()]);
            }
            s if !s.starts_with('-') && spec.is_none() => spec = Some(here.join(s)),
            other => return Err(format!("sweep: unknown argument {other}\n{}", usage())),
        }
    }
    let spec = spec.ok_or_else(|| format!("sweep: SPEC.toml is required\n{}", usage()))?;
    bundle::bundle_cli(&[])?;
    let runner = build_runner()?;
    let py = venv_python()?;
    run(Command::new(py)
        .args(["-m", "flexjoint_fmu.sweep"])
        .arg(spec)
        .arg("--runner")
        .arg(runner)
        .args(pass))
}

/// Every benchmark of docs/performance.md: criterion (math, FMI calls,
/// closed loops), the fmpy closed loop and per-call costs, callgrind
/// instruction counts; the summary goes to target/bench/summary.md.
fn bench(args: &[String]) -> Result<(), String> {
    let has = |f: &str| args.iter().any(|a| a == f);
    for a in args {
        if ![
            "--quick",
            "--no-criterion",
            "--no-fmpy",
            "--no-callgrind",
            "--no-wall",
        ]
        .contains(&a.as_str())
        {
            return Err(format!("bench: unknown argument {a}"));
        }
    }
    bundle::bundle_cli(&[])?;
    build_runner()?;
    if !has("--no-criterion") {
        let mut cmd = cargo();
        cmd.args([
            "bench",
            "-p",
            "flexjoint-dynamics",
            "-p",
            "flexjoint-control",
            "-p",
            "flexjoint-cosim",
        ]);
        if has("--quick") {
            cmd.env("FLEXJOINT_BENCH_QUICK", "1");
        }
        run(&mut cmd)?;
    }
    let py = venv_python()?;
    let quick: &[&str] = if has("--quick") { &["--quick"] } else { &[] };
    if !has("--no-fmpy") {
        run(Command::new(&py)
            .arg("flexjoint-cosim/benches/fmpy_loop.py")
            .args(quick))?;
    }
    if !has("--no-callgrind") || !has("--no-wall") {
        run(cargo().args([
            "build",
            "--release",
            "--quiet",
            "-p",
            "flexjoint-cosim",
            "--example",
            "steps",
        ]))?;
    }
    if !has("--no-callgrind") {
        run(Command::new(&py)
            .arg("flexjoint-cosim/benches/callgrind.py")
            .args(quick))?;
    }
    if !has("--no-wall") {
        run(Command::new(&py)
            .arg("flexjoint-cosim/benches/wall_runs.py")
            .args(quick))?;
    }
    run(Command::new(&py).arg("flexjoint-cosim/benches/summary.py"))
}
