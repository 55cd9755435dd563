//! `cargo xtask fuzz`: coverage-guided fuzzing campaigns of the inputs a
//! user or a master hands us (docs/robustness.md, "Fuzzing").
//!
//! The Rust targets are libFuzzer binaries built by cargo-fuzz
//! (`fuzz/`, their logic in `fuzz-support/`) on the stable toolchain, with
//! `RUSTC_BOOTSTRAP=1` for the sanitizer flag cargo-fuzz passes
//! (AddressSanitizer); the spec reader of the sweeps (Python) is fuzzed by
//! atheris in a venv of its own (`fuzz/requirements.txt`). Each campaign
//! runs at the lowest priority, one at a time, with an input timeout of
//! 1 s ([`TIMEOUT_S`]) and libFuzzer's allocation limits; new inputs go to
//! `fuzz/corpus/<target>/`, and an input that crashed, hung or allocated
//! over the limit is copied to `fuzz/regressions/<target>/`, which the
//! replay tests (`cargo test -p fuzz-support`) then run.

use crate::{bundle, cargo, root, run};
use std::path::{Path, PathBuf};
use std::process::Command;

/// The Python target: `flexjoint_fmu.sweep`'s spec reader.
const SWEEP_TARGET: &str = "sweep_spec";

/// Default length of one target's campaign (s).
const DEFAULT_TIME: u64 = 1800;

/// libFuzzer's options of every campaign: no single allocation over
/// 256 MiB (fuzz-support's `alloc_bound::LIMIT`, which the replay tests
/// enforce too), no more than 2 GiB resident.
const LIBFUZZER_OPTIONS: [&str; 3] = [
    "-malloc_limit_mb=256",
    "-rss_limit_mb=2048",
    "-print_final_stats=1",
];

/// libFuzzer's per-input timeout (s): an input that takes longer is a hang
/// (every target, the controller states included since the start plan's
/// work is bounded: docs/robustness.md, "Findings", 5).
const TIMEOUT_S: u32 = 1;

fn usage() -> String {
    "usage: cargo xtask fuzz [TARGET] [--time S] [--runs N]   (every target in turn without \
     TARGET; S seconds each, default 1800; at most N inputs each, whichever ends first)\n       cargo xtask fuzz --seed-corpus   (the seed corpora \
     from the built archives)\n       cargo xtask fuzz --list"
        .into()
}

pub fn fuzz_cli(args: &[String]) -> Result<(), String> {
    let mut target = None;
    let mut time = DEFAULT_TIME;
    let mut runs = None;
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--time" => time = whole_number(it.next(), "--time", "seconds")?,
            "--runs" => runs = Some(whole_number(it.next(), "--runs", "inputs")?),
            "--seed-corpus" => return seed_corpus(),
            "--list" => {
                for t in targets()? {
                    println!("{t}");
                }
                return Ok(());
            }
            "-h" | "--help" => return Err(usage()),
            s if !s.starts_with('-') && target.is_none() => target = Some(s.to_string()),
            other => return Err(format!("fuzz: unknown argument {other}\n{}", usage())),
        }
    }
    let all = targets()?;
    let chosen = match target {
        Some(t) if all.contains(&t) => vec![t],
        Some(t) => return Err(format!("fuzz: no target {t} (targets: {})", all.join(", "))),
        None => all,
    };
    bundle::bundle_cli(&[])?;
    let mut failed = Vec::new();
    for t in &chosen {
        if let Err(e) = campaign(t, time, runs) {
            eprintln!("xtask: fuzz {t}: {e}");
            failed.push(t.clone());
        }
    }
    if failed.is_empty() {
        Ok(())
    } else {
        Err(format!(
            "fuzz: findings in {failed:?}: the inputs are in fuzz/regressions/<target>/ (replayed by \
             cargo test -p fuzz-support)"
        ))
    }
}

/// The whole number that follows `flag` on the command line.
fn whole_number(value: Option<&String>, flag: &str, unit: &str) -> Result<u64, String> {
    let v = value.ok_or_else(|| format!("{flag} needs a number of {unit}"))?;
    v.parse()
        .map_err(|_| format!("{flag} {v}: not a whole number of {unit}"))
}

fn fuzz_dir() -> PathBuf {
    root().join("fuzz")
}

/// The Rust targets (the binaries of `fuzz/fuzz_targets/`) and the Python one.
fn targets() -> Result<Vec<String>, String> {
    let dir = fuzz_dir().join("fuzz_targets");
    let mut v: Vec<String> = std::fs::read_dir(&dir)
        .map_err(|e| format!("{}: {e}", dir.display()))?
        .flatten()
        .filter_map(|e| {
            let p = e.path();
            let stem = p.file_stem()?.to_string_lossy().into_owned();
            (p.extension()? == "rs").then_some(stem)
        })
        .collect();
    v.sort();
    v.push(SWEEP_TARGET.into());
    Ok(v)
}

/// cargo-fuzz, installed from crates.io when it is missing.
fn ensure_cargo_fuzz() -> Result<(), String> {
    let has = cargo()
        .args(["fuzz", "--version"])
        .output()
        .is_ok_and(|o| o.status.success());
    if has {
        return Ok(());
    }
    run(cargo().args(["install", "cargo-fuzz", "--locked"]))
}

/// A command at the lowest CPU priority (the campaigns share the machine).
fn niced(program: &Path) -> Command {
    let mut c = Command::new("nice");
    c.args(["-n", "19"]).arg(program);
    c
}

/// The venv of the Python target: `.venv-fuzz/` with `fuzz/requirements.txt`.
fn fuzz_python() -> Result<PathBuf, String> {
    let venv = root().join(".venv-fuzz");
    let req = fuzz_dir().join("requirements.txt");
    let stamp = venv.join(".requirements");
    let want = std::fs::read_to_string(&req).map_err(|e| format!("{}: {e}", req.display()))?;
    let py = venv.join("bin/python");
    if py.exists() && std::fs::read_to_string(&stamp).ok().as_deref() == Some(want.as_str()) {
        return Ok(py);
    }
    run(Command::new("python3").args(["-m", "venv"]).arg(&venv))?;
    run(Command::new(&py)
        .args([
            "-m",
            "pip",
            "install",
            "--quiet",
            "--disable-pip-version-check",
            "-r",
        ])
        .arg(&req))?;
    std::fs::write(&stamp, want).map_err(|e| format!("{}: {e}", stamp.display()))?;
    Ok(py)
}

/// One campaign of `time` seconds, or of `runs` inputs if that ends it
/// first (libFuzzer's and atheris's `-runs`); its output in `fuzz/logs/<target>.log`
/// and the fuzzer's final statistics on stderr. An input the fuzzer saved
/// as a finding is copied to `fuzz/regressions/<target>/` and fails it.
fn campaign(target: &str, time: u64, runs: Option<u64>) -> Result<(), String> {
    let corpus = fuzz_dir().join("corpus").join(target);
    let artifacts = fuzz_dir().join("artifacts").join(target);
    let logs = fuzz_dir().join("logs");
    for d in [&corpus, &artifacts, &logs] {
        std::fs::create_dir_all(d).map_err(|e| format!("{}: {e}", d.display()))?;
    }
    let log = logs.join(format!("{target}.log"));
    let out = std::fs::File::create(&log).map_err(|e| format!("{}: {e}", log.display()))?;
    let err = out.try_clone().map_err(|e| e.to_string())?;
    let mut options: Vec<String> = LIBFUZZER_OPTIONS.iter().map(|s| s.to_string()).collect();
    options.push(format!("-timeout={TIMEOUT_S}"));
    options.push(format!("-max_total_time={time}"));
    if let Some(n) = runs {
        options.push(format!("-runs={n}"));
    }
    options.push(format!("-artifact_prefix={}/", artifacts.display()));
    let mut cmd = if target == SWEEP_TARGET {
        let py = fuzz_python()?;
        let mut c = niced(&py);
        c.arg(fuzz_dir().join("sweep_spec.py")).arg(&corpus);
        c
    } else {
        ensure_cargo_fuzz()?;
        let cargo_bin = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
        let mut c = niced(Path::new(&cargo_bin));
        c.args(["fuzz", "run", "-O", target])
            .arg(&corpus)
            .arg("--")
            .env("RUSTC_BOOTSTRAP", "1");
        c
    };
    cmd.args(&options)
        .current_dir(fuzz_dir())
        .stdout(out)
        .stderr(err);
    eprintln!("xtask: {cmd:?} > {}", log.display());
    let status = cmd.status().map_err(|e| format!("{e}"))?;
    let text = std::fs::read_to_string(&log).unwrap_or_default();
    eprintln!("xtask: fuzz {target}: {}", summary(&text));
    let found = keep_findings(target, &artifacts)?;
    if !found.is_empty() {
        return Err(format!(
            "{} finding(s): {} (log {})",
            found.len(),
            found.join(", "),
            log.display()
        ));
    }
    if !status.success() {
        return Err(format!(
            "the fuzzer failed with {status} (log {})",
            log.display()
        ));
    }
    minimize(target, &corpus)
}

/// Shrinks `corpus` to a set of inputs that covers the same features
/// (libFuzzer's set-cover merge), keeping the seeds, so that the committed
/// corpus and its replay stay small. The atheris corpus is left as it is
/// (its merge re-runs the script as a program, outside its venv; it stays
/// small).
fn minimize(target: &str, corpus: &Path) -> Result<(), String> {
    if target == SWEEP_TARGET {
        return Ok(());
    }
    let merged = fuzz_dir().join("target").join(format!("merge-{target}"));
    let _ = std::fs::remove_dir_all(&merged);
    std::fs::create_dir_all(&merged).map_err(|e| format!("{}: {e}", merged.display()))?;
    let cargo_bin = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let mut cmd = niced(Path::new(&cargo_bin));
    cmd.args(["fuzz", "run", "-O", target])
        .arg(&merged)
        .arg(corpus)
        .args(["--", "-set_cover_merge=1"])
        .env("RUSTC_BOOTSTRAP", "1");
    let out = cmd
        .current_dir(fuzz_dir())
        .output()
        .map_err(|e| format!("merge: {e}"))?;
    let merged_any = std::fs::read_dir(&merged).is_ok_and(|mut d| d.next().is_some());
    if !out.status.success() || !merged_any {
        // The corpus is kept whole rather than lost.
        return Err(format!(
            "merge of {} failed, the corpus is left as it was: {}",
            corpus.display(),
            String::from_utf8_lossy(&out.stderr)
        ));
    }
    for e in std::fs::read_dir(corpus)
        .map_err(|e| format!("{}: {e}", corpus.display()))?
        .flatten()
    {
        if !e.file_name().to_string_lossy().starts_with("seed-") {
            let _ = std::fs::remove_file(e.path());
        }
    }
    let mut kept = 0;
    for e in std::fs::read_dir(&merged)
        .map_err(|e| format!("{}: {e}", merged.display()))?
        .flatten()
    {
        let to = corpus.join(e.file_name());
        if !to.exists() {
            std::fs::rename(e.path(), &to).map_err(|e| format!("{}: {e}", to.display()))?;
            kept += 1;
        }
    }
    eprintln!("xtask: fuzz {target}: corpus minimized to {kept} inputs besides the seeds");
    Ok(())
}

/// The fuzzer's own numbers: executions, rate, coverage, corpus, memory.
fn summary(log: &str) -> String {
    let stat = |key: &str| {
        log.lines()
            .find_map(|l| l.strip_prefix(&format!("stat::{key}:")))
            .map(|v| v.trim().to_string())
            .unwrap_or_else(|| "?".into())
    };
    // The last status line: "#N ... cov: E ft: F corp: C/S ...".
    let last = log
        .lines()
        .rev()
        .find(|l| l.starts_with('#') && l.contains("cov:"))
        .unwrap_or("")
        .trim();
    format!(
        "{} executions ({} /s), peak RSS {} MB; last status: {last}",
        stat("number_of_executed_units"),
        stat("average_exec_per_sec"),
        stat("peak_rss_mb"),
    )
}

/// Copies the fuzzer's findings (crash-, timeout-, oom-, leak-, slow-unit-
/// files) into `fuzz/regressions/<target>/`; their names.
fn keep_findings(target: &str, artifacts: &Path) -> Result<Vec<String>, String> {
    let keep = fuzz_dir().join("regressions").join(target);
    let mut found = Vec::new();
    for e in std::fs::read_dir(artifacts)
        .map_err(|e| format!("{}: {e}", artifacts.display()))?
        .flatten()
    {
        let name = e.file_name().to_string_lossy().into_owned();
        std::fs::create_dir_all(&keep).map_err(|e| format!("{}: {e}", keep.display()))?;
        std::fs::rename(e.path(), keep.join(&name))
            .or_else(|_| std::fs::copy(e.path(), keep.join(&name)).map(|_| ()))
            .map_err(|e| format!("{}: {e}", keep.display()))?;
        found.push(name);
    }
    Ok(found)
}

/// The seed corpora of every target from the built archives
/// (`fuzz-support`'s `fuzz-seed`), and the sweep specs of `scripts/sweeps/`.
fn seed_corpus() -> Result<(), String> {
    bundle::bundle_cli(&[])?;
    run(cargo().args(["run", "--quiet", "-p", "fuzz-support", "--bin", "fuzz-seed"]))?;
    let dir = fuzz_dir().join("corpus").join(SWEEP_TARGET);
    std::fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let specs = root().join("scripts/sweeps");
    for e in std::fs::read_dir(&specs)
        .map_err(|e| format!("{}: {e}", specs.display()))?
        .flatten()
    {
        let name = e.file_name().to_string_lossy().into_owned();
        if name.ends_with(".toml") {
            let to = dir.join(format!("seed-{name}"));
            std::fs::copy(e.path(), &to).map_err(|e| format!("{}: {e}", to.display()))?;
        }
    }
    eprintln!(
        "xtask: fuzz: seed corpora written under {}",
        fuzz_dir().join("corpus").display()
    );
    Ok(())
}
