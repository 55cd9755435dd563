//! The derived controllers on an arm family (`studies::families`): every arm
//! of the family with the defaults `cargo xtask bundle --robot` derives, in
//! closed loop behind the `_Sensors` archive's default sensors, and the
//! distribution of the worst joint's steady-state MSE (2-10 s).
//!
//!   cargo run --release -p studies --bin families -- --family tuning|validation
//!       [--planar-family tuning|validation]  the planar chains (arm_families::PlanarFamily)
//!       [--order gs|jacobi] [--h H] [--t-end T] [--kind rnn|composite|both]
//!       [--payload KG]        a point mass at the flange the controllers do not know
//!       [--payload-known KG]  the same written into the robot file (drives sized for it)
//!       [--coulomb]           Coulomb friction on every joint the controllers do not know
//!                             (files: their own Fc; FlexJointArm7 Gaz et al.'s values)
//!       [--arms K] [--only ID,ID] [--files A.toml,B.toml] [--jobs N] [--joints]
//!       [--preset-files A.toml]  planar files as presets (RnnDscController2's defaults)
//!       [--set rnn:NAME=V] [--set composite:NAME=V] [--scale rnn:NAME=F]
//!       [--rule NAME=V]       a constant of flexjoint_control::Rule
//!       [--early]             also the worst joint's MSE over 1-2 s to ten digits (where
//!                             another master's run of the same loop is still the same to
//!                             rounding: an encoder level flipped by a last-bit difference
//!                             parts two runs later)

use arm_families::{Family, PlanarFamily};
use flexjoint_control::{DefaultValue, Severity};
use studies::cosim::Orchestration;
use studies::families::{flange_of, run_subject, Kind, Outcome, Scenario, Subject, Unknown};

struct Args {
    family: Option<Family>,
    planar_family: Option<PlanarFamily>,
    files: Vec<String>,
    preset_files: Vec<String>,
    scenario: Scenario,
    kinds: Vec<Kind>,
    payload_known: f64,
    coulomb: bool,
    arms: Option<usize>,
    only: Vec<String>,
    jobs: usize,
    joints: bool,
    design: bool,
    trace: bool,
    early: bool,
    survey: bool,
    md: Option<String>,
    limit_factor: f64,
    sets: Vec<(Kind, String, DefaultValue)>,
    rule: Vec<(String, f64)>,
}

fn parse() -> Result<Args, String> {
    let mut a = Args {
        family: None,
        planar_family: None,
        files: vec![],
        preset_files: vec![],
        scenario: Scenario::acceptance(Orchestration::GaussSeidel),
        kinds: vec![Kind::RnnDsc, Kind::Composite],
        payload_known: 0.0,
        coulomb: false,
        arms: None,
        only: vec![],
        jobs: 1,
        joints: false,
        design: false,
        trace: false,
        early: false,
        survey: false,
        md: None,
        limit_factor: 1.0,
        sets: vec![],
        rule: vec![],
    };
    let args: Vec<String> = std::env::args().skip(1).collect();
    let mut it = args.iter();
    while let Some(k) = it.next() {
        let mut v = || it.next().cloned().ok_or(format!("{k} needs a value"));
        let num = |s: String| s.parse::<f64>().map_err(|e| format!("{s}: {e}"));
        match k.as_str() {
            "--family" => a.family = Some(Family::parse(&v()?)?),
            "--planar-family" => a.planar_family = Some(PlanarFamily::parse(&v()?)?),
            "--files" => a.files = v()?.split(',').map(String::from).collect(),
            "--preset-files" => a.preset_files = v()?.split(',').map(String::from).collect(),
            "--order" => {
                a.scenario.order = match v()?.as_str() {
                    "gs" | "gauss-seidel" => Orchestration::GaussSeidel,
                    "jacobi" => Orchestration::Jacobi,
                    o => return Err(format!("--order {o}")),
                }
            }
            "--h" => a.scenario.h = num(v()?)?,
            "--t-end" => a.scenario.t_end = num(v()?)?,
            "--no-sensors" => a.scenario.sensors = false,
            "--no-stamp" => a.scenario.stamp = false,
            "--kind" => {
                a.kinds = match v()?.as_str() {
                    "rnn" => vec![Kind::RnnDsc],
                    "composite" => vec![Kind::Composite],
                    "both" => vec![Kind::RnnDsc, Kind::Composite],
                    o => return Err(format!("--kind {o}")),
                }
            }
            "--payload" => a.scenario.unknown.payload = num(v()?)?,
            "--payload-known" => a.payload_known = num(v()?)?,
            "--coulomb" => a.coulomb = true,
            "--arms" => a.arms = Some(num(v()?)? as usize),
            "--only" => a.only = v()?.split(',').map(String::from).collect(),
            "--jobs" => a.jobs = num(v()?)? as usize,
            "--joints" => a.joints = true,
            "--rule" => {
                let s = v()?;
                let (name, val) = s.split_once('=').ok_or(format!("--rule {s}"))?;
                a.rule.push((name.into(), num(val.into())?));
            }
            "--design" => a.design = true,
            "--trace" => a.trace = true,
            "--early" => a.early = true,
            "--survey" => a.survey = true,
            "--md" => a.md = Some(v()?),
            "--limit-factor" => a.limit_factor = num(v()?)?,
            "--set" | "--scale" => {
                let scale = k == "--scale";
                let s = v()?;
                let (who, rest) = s.split_once(':').ok_or(format!("--set {s}"))?;
                let (name, val) = rest.split_once('=').ok_or(format!("--set {s}"))?;
                let kind = match who {
                    "rnn" => Kind::RnnDsc,
                    "composite" => Kind::Composite,
                    o => return Err(format!("--set {o}:")),
                };
                let val = match val {
                    "true" => DefaultValue::Bool(true),
                    "false" => DefaultValue::Bool(false),
                    x if x.contains(',') => {
                        DefaultValue::PerJoint(x.split(',').map(|y| y.parse().unwrap()).collect())
                    }
                    x if !scale && x.parse::<i64>().is_ok() => {
                        DefaultValue::Integer(x.parse().unwrap())
                    }
                    x => DefaultValue::Real(num(x.into())?),
                };
                let name = if scale {
                    format!("*{name}")
                } else {
                    name.into()
                };
                a.sets.push((kind, name, val));
            }
            o => return Err(format!("unknown argument {o}")),
        }
    }
    Ok(a)
}

/// Per-arm record.
struct Row {
    id: String,
    n: usize,
    results: Vec<Result<Outcome, String>>,
}

/// The quantile `p` of sorted `v`.
fn quantile(v: &[f64], p: f64) -> f64 {
    if v.is_empty() {
        return f64::NAN;
    }
    let k = ((v.len() - 1) as f64 * p).round() as usize;
    v[k]
}

fn main() {
    let a = match parse() {
        Ok(a) => a,
        Err(e) => {
            eprintln!("families: {e}");
            std::process::exit(2);
        }
    };
    // The subjects: the family's arms (payload written into the file if asked),
    // the planar family's chains, files; each with the rule's constants set.
    let mut subjects: Vec<(Subject, [f64; 3], Vec<f64>)> = Vec::new();
    let taken = |id: &str, k: usize| {
        k < a.arms.unwrap_or(usize::MAX) && (a.only.is_empty() || a.only.iter().any(|o| o == id))
    };
    let mut add = |mut s: Subject, flange: [f64; 3], fc: Vec<f64>| {
        for (k, v) in &a.rule {
            s.design.rule.set(k, *v).unwrap();
        }
        subjects.push((s, flange, fc));
    };
    if let Some(f) = a.family {
        for (k, arm) in f.arms(a.payload_known).iter().enumerate() {
            if taken(&arm.id, k) {
                let fc = arm
                    .drives
                    .iter()
                    .map(arm_families::coulomb_friction)
                    .collect();
                add(
                    Subject::of_arm(arm).expect("family arms are valid"),
                    flange_of(arm),
                    fc,
                );
            }
        }
    }
    if let Some(f) = a.planar_family {
        for (k, chain) in f.chains().iter().enumerate() {
            if taken(&chain.id, k) {
                let fc = vec![arm_families::planar_coulomb(); chain.n];
                add(
                    Subject::of_chain(chain).expect("family chains are valid"),
                    [0.0; 3],
                    fc,
                );
            }
        }
    }
    for (f, preset) in a
        .files
        .iter()
        .map(|f| (f, false))
        .chain(a.preset_files.iter().map(|f| (f, true)))
    {
        let mut s = Subject::of_file(std::path::Path::new(f)).expect("a valid robot file");
        s.preset = preset;
        let fc = s.file_coulomb();
        add(s, [0.0; 3], fc);
    }
    if a.survey {
        // The quantities the bundle's findings check, over the subjects.
        let (mut es, mut cp, mut sw, mut gs) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
        let mut ws = f64::INFINITY;
        for (s, ..) in &subjects {
            let d = &s.design;
            for j in d.design_joints() {
                ws = ws.min(d.rule.slow_frequency(&j));
            }
            for (i, (j, p)) in d.joints.iter().zip(&d.path).enumerate() {
                es = es.max(d.rule.design_step * j.elastic_frequency());
                cp = cp.max(j.m_diag / j.m_eff);
                sw = sw.max((p.m_diag.1 + j.j) / (p.m_diag.0 + j.j));
                if let Some(u) = &d.u_max {
                    gs = gs.max(p.gravity / u[i]);
                }
            }
            let jm = d.joints.iter().map(|j| j.j / j.m_diag).fold(0.0, f64::max);
            println!("{}: n {} largest J / M_ii {jm:.2}", s.id, d.joints.len());
            for f in d.findings() {
                println!("{}: {:?} {f}", s.id, f.severity);
            }
        }
        println!("largest: h w_e {es:.2}, coupling {cp:.1}, inertia swing {sw:.2}, gravity / u_max {gs:.2}, smallest w_s {ws:.1} rad/s");
        return;
    }
    let run_one = |(s, flange, fc): &(Subject, [f64; 3], Vec<f64>)| -> Row {
        let mut sc = a.scenario.clone();
        sc.unknown = Unknown {
            flange: *flange,
            coulomb: a.coulomb.then(|| fc.clone()),
            ..sc.unknown
        };
        let results = a
            .kinds
            .iter()
            .map(|&k| {
                let defaults = s.defaults(k);
                let sets: Vec<(String, DefaultValue)> = a
                    .sets
                    .iter()
                    .filter(|(kk, ..)| *kk == k)
                    .map(|(_, n, v)| match (n.strip_prefix('*'), v) {
                        (Some(name), DefaultValue::Real(f)) => {
                            let d = defaults
                                .iter()
                                .find(|(k, _)| *k == name)
                                .unwrap_or_else(|| panic!("--scale {name}: no such default"));
                            let v = match &d.1 {
                                DefaultValue::Real(x) => DefaultValue::Real(x * f),
                                DefaultValue::PerJoint(x) => {
                                    DefaultValue::PerJoint(x.iter().map(|x| x * f).collect())
                                }
                                b => b.clone(),
                            };
                            (name.to_string(), v)
                        }
                        _ => (n.clone(), v.clone()),
                    })
                    .collect();
                let p = s.controller(k, &sets)?;
                Ok(run_subject(s, p, &sc))
            })
            .collect();
        Row {
            id: s.id.clone(),
            n: s.n(),
            results,
        }
    };
    let jobs = a.jobs.max(1);
    let mut rows: Vec<Row> = Vec::new();
    for chunk in subjects.chunks(jobs) {
        let got: Vec<Row> = std::thread::scope(|sc| {
            let hs: Vec<_> = chunk.iter().map(|s| sc.spawn(|| run_one(s))).collect();
            hs.into_iter().map(|h| h.join().unwrap()).collect()
        });
        for r in got {
            let mut line = format!("{:10} n={}", r.id, r.n);
            for (k, res) in a.kinds.iter().zip(&r.results) {
                match res {
                    Err(e) => line += &format!(" | {}: ERROR {e}", k.label()),
                    Ok(o) => {
                        line += &format!(
                            " | {}: {:.2e} u/umax {:.2} ripple {:.2}",
                            k.label(),
                            o.worst_mse(),
                            o.u_ratio(),
                            o.run.ripple(0.02, 1.0)
                        );
                        if a.early && o.completed() {
                            line += &format!(" early {:.9e}", o.run.worst_mse(1.0, 2.0));
                        }
                        if let Some((t, m)) = &o.run.stopped {
                            line += &format!(" LOST at {t:.3}: {}", &m[..m.len().min(90)]);
                        }
                        if a.joints {
                            let per: Vec<String> =
                                o.mse().iter().map(|m| format!("{m:.1e}")).collect();
                            line += &format!(" [{}]", per.join(" "));
                        }
                    }
                }
            }
            println!("{line}");
            if a.trace {
                for (k, res) in a.kinds.iter().zip(&r.results) {
                    let Ok(o) = res else { continue };
                    let run = &o.run;
                    let n = run.n;
                    let per = (0.5 / run.h).round() as usize;
                    for w in 0..run.samples().div_ceil(per) {
                        let (lo, hi) = (w * per, ((w + 1) * per).min(run.samples()));
                        let mut e = vec![0.0f64; n];
                        let mut u = vec![0.0f64; n];
                        for s in lo..hi {
                            for i in 0..n {
                                e[i] = e[i].max((run.q[s * n + i] - run.q_d[s * n + i]).abs());
                                u[i] = u[i].max(run.u[s * n + i].abs() / o.u_max[i]);
                            }
                        }
                        let f = |v: &[f64]| {
                            v.iter()
                                .map(|x| format!("{x:.1e}"))
                                .collect::<Vec<_>>()
                                .join(" ")
                        };
                        println!(
                            "    {} t {:4.1}: max|e| [{}] |u|/umax [{}]",
                            k.label(),
                            lo as f64 * run.h,
                            f(&e),
                            f(&u)
                        );
                    }
                }
            }
            if a.design {
                let s = subjects.iter().find(|s| s.0.id == r.id).unwrap();
                for (i, j) in s.0.design.joints.iter().enumerate() {
                    println!(
                        "    joint {}: M_ii {:.4} (path {:.4} .. {:.4}, slow free min {:.4}) m_eff {:.4} J {:.3} K {:.0} w_e {:.0} J/M {:.1} M/m_eff {:.2}",
                        i + 1,
                        j.m_diag,
                        s.0.design.path[i].m_diag.0,
                        s.0.design.path[i].m_diag.1,
                        s.0.design.path[i].slow_free,
                        j.m_eff,
                        j.j,
                        j.k,
                        j.elastic_frequency(),
                        j.j / j.m_diag,
                        j.m_diag / j.m_eff
                    );
                }
            }
            rows.push(r);
        }
    }
    // What `cargo xtask bundle --robot` says of the subjects' designs.
    let (mut refused, mut warned) = (0usize, 0usize);
    for (s, ..) in &subjects {
        let f = s.design.findings();
        if f.iter().any(|f| f.severity == Severity::Refuse) {
            refused += 1;
        } else if !f.is_empty() {
            warned += 1;
        }
    }
    for (j, k) in a.kinds.iter().enumerate() {
        let limit = a.limit_factor
            * match k {
                Kind::RnnDsc => 1e-5,
                Kind::Composite => 1e-4,
            };
        let mut v: Vec<f64> = rows
            .iter()
            .filter_map(|r| r.results[j].as_ref().ok().map(Outcome::worst_mse))
            .collect();
        v.sort_by(f64::total_cmp);
        let lost = v.iter().filter(|m| !m.is_finite()).count();
        let within = v.iter().filter(|m| **m <= limit).count();
        let over_u = rows
            .iter()
            .filter_map(|r| r.results[j].as_ref().ok())
            .filter(|o| o.u_ratio() > 1.0 + 1e-12)
            .count();
        let (kind, arms) = (k.label(), v.len());
        let (median, p90, p95) = (quantile(&v, 0.5), quantile(&v, 0.9), quantile(&v, 0.95));
        let max = v.last().copied().unwrap_or(f64::NAN);
        let within_percent = 100.0 * within as f64 / arms.max(1) as f64;
        if let Some(label) = &a.md {
            println!(
                "| {label} | {kind} | {arms} | {refused} / {warned} | {lost} | {over_u} | {median:.1e} | {p90:.1e} | {p95:.1e} | {max:.1e} | {limit:.0e} | {within_percent:.1} % |"
            );
            continue;
        }
        println!(
            "{kind}: {arms} arms, bundle refuses {refused} and warns on {warned}, lost {lost}, |u| > u_max on {over_u}, worst-joint MSE median {median:.2e}, 90% {p90:.2e}, 95% {p95:.2e}, max {max:.2e}; <= {limit:.0e} on {within} ({within_percent:.1} %)"
        );
    }
}
