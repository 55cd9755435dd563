//! `cargo xtask test [--quick | --full]`: the tests in tiers, the leak
//! check under valgrind, and the runs that go side by side.

use crate::{bundle, cargo, interface, root, run, usage, venv_python};
use std::path::PathBuf;
use std::process::Command;

/// The tiers of `cargo xtask test`.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum Tier {
    /// `--quick`, the edit loop: rustfmt, clippy, the archives, the unit
    /// tests, pytest without the cases marked `slow`.
    Quick,
    /// The default, what CI runs: every test; valgrind with
    /// [`LEAK_CYCLES`] cycles per FMU and interface in one process, the
    /// first [`STANDARD_SEQUENCES`] random call sequences per FMU.
    Standard,
    /// `--full`: the default tier with valgrind's [`FULL_LEAK_CYCLES`] in a
    /// process per FMU and the conformance test's 5000 sequences per FMU.
    Full,
}

/// Cycles per FMU and interface of the default tier's leak check. A cycle's
/// path depends on its index modulo 10 (logging on, the error paths, a
/// failed instantiation, the panic path, a plain terminate), so 20 cycles
/// take every path twice: a block lost on any path, the first time or on
/// reuse, shows as definitely lost.
const LEAK_CYCLES: usize = 20;
/// Cycles of `cargo xtask test --full` (a leak that only piles up shows in
/// the byte counts of the logs).
const FULL_LEAK_CYCLES: usize = 1000;
/// Random call sequences per FMU of the default tier's conformance test
/// (`CONFORMANCE_SEQUENCES`); `--full` runs the test's own 5000.
const STANDARD_SEQUENCES: usize = 1000;

/// The CPU seconds (user and system) of this process's finished and
/// waited-for children (Linux: /proc/self/stat's cutime and cstime, in
/// clock ticks of 1/100 s); 0 where it cannot be read.
fn children_cpu_s() -> f64 {
    let stat = std::fs::read_to_string("/proc/self/stat").unwrap_or_default();
    let after_name = stat.rsplit_once(')').map_or("", |(_, rest)| rest);
    let fields: Vec<&str> = after_name.split_whitespace().collect();
    let ticks = |i: usize| {
        fields
            .get(i)
            .and_then(|f| f.parse::<f64>().ok())
            .unwrap_or(0.0)
    };
    // Fields 16 and 17 of the line; the list starts at field 3.
    (ticks(13) + ticks(14)) / 100.0
}

/// The wall time and the children's CPU time of each part of a run,
/// printed at its end: on a shared machine the CPU time says what a part
/// costs, the wall time what it took beside the other load.
#[derive(Default)]
struct Parts(Vec<(String, f64, f64)>);

impl Parts {
    fn time<T>(&mut self, what: &str, f: impl FnOnce() -> Result<T, String>) -> Result<T, String> {
        let (t0, c0) = (std::time::Instant::now(), children_cpu_s());
        let out = f();
        let (wall, cpu) = (t0.elapsed().as_secs_f64(), children_cpu_s() - c0);
        self.0.push((what.to_string(), wall, cpu));
        out
    }

    fn print(&self, total: std::time::Duration) {
        let parts: Vec<String> = self
            .0
            .iter()
            .map(|(w, wall, cpu)| format!("{w} {wall:.0} s ({cpu:.0} s CPU)"))
            .collect();
        eprintln!(
            "xtask: test took {:.0} s ({:.0} s CPU): {}",
            total.as_secs_f64(),
            children_cpu_s(),
            parts.join(", ")
        );
    }
}

/// `cargo xtask test [--quick | --full]`: the tests in tiers (README). The
/// default tier runs every test: rustfmt, clippy, the archives, `cargo test
/// --workspace` (the FMI conformance harness included), valgrind's leak
/// check on the archives' release binaries, pytest with fmpy. The venv is
/// made (network, unpacking) while the Rust builds run; once the tests are
/// built, the Rust tests and the leak check run beside pytest. The paper's
/// full reproduction is `cargo xtask reproduce`'s.
pub fn test(args: &[String]) -> Result<(), String> {
    let tier = match args {
        [] => Tier::Standard,
        [a] if a == "--quick" => Tier::Quick,
        [a] if a == "--full" => Tier::Full,
        _ => return Err(format!("test: unknown arguments {args:?}\n{}", usage())),
    };
    let started = std::time::Instant::now();
    let mut parts = Parts::default();
    let venv = std::thread::spawn(|| {
        let t0 = std::time::Instant::now();
        venv_python().map(|py| (py, t0.elapsed().as_secs_f64()))
    });
    let result = test_tier(tier, venv, &mut parts);
    parts.print(started.elapsed());
    result
}

fn test_tier(
    tier: Tier,
    venv: std::thread::JoinHandle<Result<(PathBuf, f64), String>>,
    parts: &mut Parts,
) -> Result<(), String> {
    parts.time("rustfmt", || {
        run(cargo().args(["fmt", "--all", "--", "--check"]))
    })?;
    // Clippy checks the dev profile's build directory, the archives are
    // release builds: the two run side by side (clippy alone keeps about
    // one core busy), and both are waited for before either's failure counts.
    let mut clippy = cargo();
    clippy.args([
        "clippy",
        "--workspace",
        "--all-targets",
        "--",
        "-D",
        "warnings",
    ]);
    let clippy = parts.time("clippy start", || Background::start(clippy, "clippy"))?;
    // The archives before the tests: the conformance harness
    // (fmi-conformance/) and the other integration tests load
    // target/fmu/*.fmu as a master would.
    let bundled = parts.time("bundle", || bundle::bundle_cli(&[]));
    let linted = parts.time("clippy rest", || clippy.finish());
    bundled?;
    linted?;
    // The users' interface reference is what the archives say.
    parts.time("interface", || {
        interface::interface_cli(&["--check".to_string()])
    })?;
    if tier == Tier::Quick {
        parts.time("unit tests", || {
            run(cargo().args(["test", "--workspace", "--lib", "--bins"]))
        })?;
    } else {
        parts.time("test build", || {
            run(cargo().args(["test", "--workspace", "--no-run"]))
        })?;
    }
    // The binaries pytest drives (below): the runner (built by the
    // integration tests in the default tier, not by the unit tests) and the
    // family generator (built by neither); with the workspace's features, so
    // no dependency is compiled again.
    parts.time("runner and arm-families", || {
        run(cargo().args([
            "build",
            "--workspace",
            "--bin",
            "flexjoint-cosim",
            "--bin",
            "arm-families",
        ]))
    })?;
    let (py, venv_s) = venv
        .join()
        .map_err(|_| "the venv set-up panicked".to_string())??;
    // Its CPU time counts in the parts it ran beside.
    parts
        .0
        .push(("venv (beside the builds)".into(), venv_s, 0.0));
    let mut pytest = Command::new(&py);
    pytest.args(["-m", "pytest", "-q", "--durations=15", "tests/python"]);
    // A worker per core (pytest-xdist), each test file on one worker so that
    // a module's fixtures (the SSP masters' runs, the sweeps' scheduler) are
    // made once.
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    pytest.args(["-n", &cores.to_string(), "--dist", "loadfile"]);
    // The runner the pytest cases compare with fmpy and drive SSP systems
    // and sweeps with: the debug build made above (by `cargo test
    // --workspace` for its integration tests in the default tier; the FMUs
    // do the work, so it runs those cases about as fast as a release build,
    // without a fourth build of the workspace; its numbers are the same to
    // the bit).
    pytest.env(
        "FLEXJOINT_RUNNER",
        root().join("target/debug/flexjoint-cosim"),
    );
    // The family generator, likewise the debug build above: a release
    // build of its own would compile its dependencies again with its own
    // features.
    pytest.env(
        "FLEXJOINT_ARM_FAMILIES",
        root().join("target/debug/arm-families"),
    );
    if tier == Tier::Quick {
        pytest.args(["-m", "not slow"]);
        return parts.time("pytest", || run(&mut pytest));
    }
    // The three runs share nothing but the archives they read, and none of
    // them keeps both cores busy alone: the leak check is one process, pytest
    // mostly one, the test binaries run one after the other. Side by side
    // they fill the machine.
    let leaks = parts.time("valgrind start", || {
        if tier == Tier::Full {
            start_leak_check(FULL_LEAK_CYCLES, true)
        } else {
            start_leak_check(LEAK_CYCLES, false)
        }
    })?;
    let mut test = cargo();
    test.args(["test", "--workspace"]);
    if tier == Tier::Standard {
        // The first STANDARD_SEQUENCES of each FMU's seeded random call
        // sequences (the same seed, so a prefix of --full's).
        test.env("CONFORMANCE_SEQUENCES", STANDARD_SEQUENCES.to_string());
    }
    let cargo_tests = parts.time("cargo test start", || Background::start(test, "cargo-test"))?;
    let tested = parts.time("pytest", || run(&mut pytest));
    let cargo_tested = parts.time("cargo test rest", || cargo_tests.finish());
    let checked = parts.time("valgrind rest", || finish_leak_check(leaks));
    tested.and(cargo_tested).and(checked)
}

/// A command run beside others with its output in a log
/// (`target/test-logs/NAME.log`), shown when it ends: the summary lines of a
/// test run that passed, the whole log of one that failed.
struct Background {
    shown: String,
    log: PathBuf,
    child: std::process::Child,
}

impl Background {
    fn start(mut cmd: Command, name: &str) -> Result<Self, String> {
        let dir = root().join("target/test-logs");
        std::fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
        let log = dir.join(format!("{name}.log"));
        let shown = format!("{cmd:?}");
        let child = spawn_logged(&mut cmd, &log)?;
        Ok(Self { shown, log, child })
    }

    fn finish(mut self) -> Result<(), String> {
        let status = self.child.wait().map_err(|e| e.to_string())?;
        let text = std::fs::read_to_string(&self.log).unwrap_or_default();
        if status.success() {
            for line in text.lines().filter(|l| {
                let l = l.trim_start();
                l.starts_with("Running")
                    || l.starts_with("Doc-tests")
                    || l.starts_with("test result")
            }) {
                eprintln!("{line}");
            }
            eprintln!("xtask: {} passed (log: {})", self.shown, self.log.display());
            Ok(())
        } else {
            eprintln!("{text}");
            Err(format!(
                "{} failed with {status} (log: {})",
                self.shown,
                self.log.display()
            ))
        }
    }
}

/// Starts `cmd` in the workspace root with its standard output and error
/// in the file `log`, in the background.
fn spawn_logged(cmd: &mut Command, log: &std::path::Path) -> Result<std::process::Child, String> {
    let file = std::fs::File::create(log).map_err(|e| format!("{}: {e}", log.display()))?;
    let err = file.try_clone().map_err(|e| e.to_string())?;
    eprintln!("xtask: {cmd:?} > {}", log.display());
    cmd.current_dir(root())
        .stdout(file)
        .stderr(err)
        .spawn()
        .map_err(|e| format!("{cmd:?}: {e}"))
}

/// The valgrind processes of a leak check with their logs.
struct LeakCheck {
    children: Vec<(String, PathBuf, std::process::Child)>,
    started: std::time::Instant,
    logs: PathBuf,
}

/// Starts the leak check: `cycles` instantiate / initialize / step /
/// FMU-state / free cycles per FMU and interface under valgrind memcheck,
/// on the archives' release binaries, in the background: with `per_fmu`
/// one valgrind process per FMU, all at once (a log per FMU), else one
/// process for every FMU, which starts valgrind once (a leak's stack names
/// the FMU's library) and keeps to one core beside the other tests. Installs
/// valgrind (Debian's package) when it is missing and the user is root.
fn start_leak_check(cycles: usize, per_fmu: bool) -> Result<LeakCheck, String> {
    let has_valgrind = Command::new("valgrind")
        .arg("--version")
        .output()
        .is_ok_and(|o| o.status.success());
    if !has_valgrind {
        let is_root = Command::new("id")
            .arg("-u")
            .output()
            .is_ok_and(|o| String::from_utf8_lossy(&o.stdout).trim() == "0");
        if !is_root {
            return Err(
                "valgrind is missing: install it (Debian: apt-get install valgrind)".into(),
            );
        }
        run(Command::new("apt-get").arg("update"))?;
        run(Command::new("apt-get")
            .args(["install", "-y", "--no-install-recommends", "valgrind"])
            .env("DEBIAN_FRONTEND", "noninteractive"))?;
    }
    // `cargo test --workspace` has just built it (cargo builds a package's
    // binaries for its integration tests); building it again alone would
    // resolve its dependencies' features anew and compile them again.
    let leak_bin = root().join("target/debug/leak_cycles");
    if !leak_bin.is_file() {
        run(cargo().args([
            "build",
            "--quiet",
            "-p",
            "fmi-conformance",
            "--bin",
            "leak_cycles",
        ]))?;
    }
    let listed = Command::new(&leak_bin)
        .arg("--list")
        .output()
        .map_err(|e| format!("{}: {e}", leak_bin.display()))?;
    let logs = root().join("target/conformance/valgrind");
    std::fs::create_dir_all(&logs).map_err(|e| format!("{}: {e}", logs.display()))?;
    let started = std::time::Instant::now();
    let mut children = Vec::new();
    let ids: Vec<String> = if per_fmu {
        String::from_utf8_lossy(&listed.stdout)
            .lines()
            .map(str::to_string)
            .collect()
    } else {
        vec!["all".to_string()]
    };
    for id in &ids {
        let log = logs.join(format!("{id}.log"));
        let mut cmd = Command::new("valgrind");
        cmd.args([
            "--leak-check=full",
            "--show-leak-kinds=definite",
            "--errors-for-leak-kinds=definite",
            "--error-exitcode=1",
        ])
        .arg(&leak_bin)
        .args(["--cycles", &cycles.to_string()]);
        if per_fmu {
            cmd.args(["--fmu", id]);
        }
        let child = spawn_logged(&mut cmd, &log)?;
        children.push((id.to_string(), log, child));
    }
    Ok(LeakCheck {
        children,
        started,
        logs,
    })
}

/// Waits for the leak check's processes; fails with the FMUs that lost
/// memory or made memory errors.
fn finish_leak_check(check: LeakCheck) -> Result<(), String> {
    let mut failed = Vec::new();
    for (id, log, mut child) in check.children {
        let status = child.wait().map_err(|e| e.to_string())?;
        let text = std::fs::read_to_string(&log).unwrap_or_default();
        let line = |key: &str| {
            text.lines()
                .find(|l| l.contains(key))
                .map(|l| l.trim().to_string())
                .unwrap_or_default()
        };
        eprintln!(
            "xtask: valgrind {id}: {} | {} | {}",
            line("leak_cycles:"),
            line("definitely lost:"),
            line("ERROR SUMMARY:")
        );
        if !status.success() {
            eprintln!("{text}");
            failed.push(id);
        }
    }
    eprintln!(
        "xtask: valgrind leak check took {:.0} s",
        check.started.elapsed().as_secs_f64()
    );
    if !failed.is_empty() {
        return Err(format!(
            "valgrind: definitely-lost bytes or memory errors in {failed:?} (logs in {}; in \
             all.log the stacks name the FMU's library, and cargo xtask test --full runs a \
             process per FMU)",
            check.logs.display()
        ));
    }
    Ok(())
}
