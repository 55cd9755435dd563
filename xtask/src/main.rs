//! `cargo xtask`: build and package the FMUs, run the tests, reproduce
//! the paper.
//!
//!   cargo xtask bundle [--robot FILE.toml --name ID]
//!   cargo xtask test
//!   cargo xtask reproduce [--quick]
//!   cargo xtask demo

mod bundle;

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
    "usage: cargo xtask <bundle [--robot FILE.toml --name ID] | test | reproduce [--quick] | demo>"
        .into()
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.first().map(String::as_str) {
        Some("bundle") => bundle::bundle_cli(&args[1..]).map(|_| ()),
        Some("test") => test(),
        Some("demo") => demo(),
        Some("reproduce") => reproduce(&args[1..]),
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

/// Every test: Rust (unit, integration), lints, the FMUs, pytest with fmpy.
fn test() -> Result<(), String> {
    run(cargo().args(["fmt", "--all", "--", "--check"]))?;
    run(cargo().args([
        "clippy",
        "--workspace",
        "--all-targets",
        "--",
        "-D",
        "warnings",
    ]))?;
    run(cargo().args(["test", "--workspace"]))?;
    bundle::bundle_cli(&[])?;
    let py = venv_python()?;
    // The reproduction's acceptance tests read the results of a fresh run.
    run(Command::new(&py).args(["scripts/reproduce.py", "--no-report"]))?;
    run(Command::new(py).args(["-m", "pytest", "-q", "tests/python"]))
}

/// Builds the FMUs and runs the plant demo in fmpy.
fn demo() -> Result<(), String> {
    bundle::bundle_cli(&[])?;
    let py = venv_python()?;
    run(Command::new(py).arg("scripts/plant_demo.py"))
}

/// Builds the FMUs and reproduces the paper's single-link runs through
/// fmpy: target/repro/ (results.json, CSV, PNG) and docs/reproduction.md.
fn reproduce(args: &[String]) -> Result<(), String> {
    bundle::bundle_cli(&[])?;
    let py = venv_python()?;
    let mut cmd = Command::new(py);
    cmd.arg("scripts/reproduce.py").args(args);
    run(&mut cmd)
}
