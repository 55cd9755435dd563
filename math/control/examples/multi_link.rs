//! STUDY.md, section I: the controllers' defaults on robot files with n >= 3.
//!
//! `cargo run --release -p rnn-dsc --example multi_link` prints every table of section I
//! (the three-link arm of `robots/three-link-coulomb.toml`, seeds 0..4, about a minute).
//! `cargo run --release -p rnn-dsc --example multi_link -- explore key=value ...` runs one
//! configuration on seeds 0..4 and prints it per seed; keys:
//! `robot=FILE` (default robots/three-link-coulomb.toml; `two-link`, `single` for the presets),
//! `law=rnn|composite`, `defaults=old|new`, `seeds=N`, `t_end=S`,
//! `amp=A[,A2,..]`, `omega=W[,..]`, `phase=P[,..]` (the reference of every joint, or per joint),
//! RnnDsc: `gamma`, `tau` (all three), `tau2..tau4`, `Gamma1`, `Gamma2`, `hidden`, `K_nom=k[,..]`;
//! composite: `wn`, `zeta`, `kv` (scalars or per joint), `nominal=paper|diag|eff`, `cl=PD|CT`.
//!
//! Plant: `flexjoint-dynamics` (the FMU's model: articulated-body dynamics, Coulomb friction
//! smoothed by tanh), one RK4 step per h = 1e-4 s with u held (zero-order hold), zero initial
//! state, 10 s. At every t_k = k h the controller's `output` gets the measured state and
//! q_d(t_k), then `advance(h)`, then the plant step: the data flow of the FMU co-simulation.
//! MSE per joint = mean of (q_i - q_d,i)^2 over k = 0..99999, taken before the step.
//! "lost" = the first t at which the controller reports a non-finite value, the state is
//! non-finite, |u| > 1e7 N m or |e| > 10 rad (the runner's `--e-limit`); the run stops there.

use flexjoint_dynamics::{gravity_vector, mass_matrix, Inputs, Link, Rk4, Robot, Workspace};
use rnn_dsc::{
    CompositeController, CompositeParams, ControllerInputs, NonFinite, RnnDsc, RnnDscParams,
    SineReference, SlowLaw,
};
use std::collections::BTreeMap;
use std::path::PathBuf;

const H: f64 = 1e-4;

// ---------------------------------------------------------------------------------------
// Robot files (the subset of TOML they use: `key = number`, `[[link]]`, comments).

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn parse_robot(text: &str, what: &str) -> Robot {
    let mut global: BTreeMap<String, f64> = BTreeMap::new();
    let mut links: Vec<BTreeMap<String, f64>> = Vec::new();
    for line in text.lines() {
        let line = line.split('#').next().unwrap().trim();
        if line.is_empty() {
            continue;
        }
        if line == "[[link]]" {
            links.push(BTreeMap::new());
            continue;
        }
        let Some((k, v)) = line.split_once('=') else {
            panic!("{what}: cannot read {line:?}")
        };
        let Ok(v) = v.trim().parse::<f64>() else {
            continue; // description = "..."
        };
        match links.last_mut() {
            Some(l) => l.insert(k.trim().to_string(), v),
            None => global.insert(k.trim().to_string(), v),
        };
    }
    let get = |t: &BTreeMap<String, f64>, k: &str, d: Option<f64>| {
        t.get(k)
            .copied()
            .or(d)
            .unwrap_or_else(|| panic!("{what}: {k} missing"))
    };
    let links = links
        .iter()
        .map(|t| Link {
            m: get(t, "m", None),
            l: get(t, "l", None),
            lc: get(t, "lc", None),
            inertia: get(t, "I", None),
            k: get(t, "K", None),
            j: get(t, "J", None),
            b: get(t, "B", Some(0.0)),
            fv: get(t, "Fv", Some(0.0)),
            fc: get(t, "Fc", Some(0.0)),
        })
        .collect();
    let mut r = Robot::new(links, get(&global, "g", Some(9.81)));
    if let Some(v) = global.get("coulomb_velocity") {
        r.coulomb_velocity = *v;
    }
    r.validate().unwrap_or_else(|e| panic!("{what}: {e}"));
    r
}

fn load_robot(spec: &str) -> Robot {
    match spec {
        "single" => Robot::paper_single_link(),
        "two-link" => Robot::two_link_preset(),
        f => {
            let p = if PathBuf::from(f).is_absolute() {
                PathBuf::from(f)
            } else {
                root().join(f)
            };
            let text =
                std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
            parse_robot(&text, f)
        }
    }
}

// ---------------------------------------------------------------------------------------
// Per-joint nominal model at q = 0, from the links alone.

/// What `xtask bundle` writes into a --robot build's controller.toml (same formulas):
/// with d_ij = l_i + ... + l_(j-1) + lc_j the distance from joint i to the centre of mass
/// of link j when the arm hangs straight down (q = 0),
/// `M_ii(0) = sum_(j >= i) (I_j + m_j d_ij^2)` and `Mgl_i = g sum_(j >= i) m_j d_ij`
/// (the gravity stiffness dG_i/dq_i at q = 0).
#[derive(Debug, Clone)]
struct Nominal {
    /// Diagonal of M(0).
    m_diag: Vec<f64>,
    /// 1 / (M(0)^-1)_ii: the inertia joint i sees with the other joints free.
    m_eff: Vec<f64>,
    mgl: Vec<f64>,
}

fn nominal(robot: &Robot) -> Nominal {
    let n = robot.n();
    let l = &robot.links;
    let d = |i: usize, j: usize| l[i..j].iter().map(|x| x.l).sum::<f64>() + l[j].lc;
    let m_diag: Vec<f64> = (0..n)
        .map(|i| {
            (i..n)
                .map(|j| l[j].inertia + l[j].m * d(i, j).powi(2))
                .sum()
        })
        .collect();
    let mgl: Vec<f64> = (0..n)
        .map(|i| robot.g * (i..n).map(|j| l[j].m * d(i, j)).sum::<f64>())
        .collect();
    // Cross-check against the dynamics crate: CRBA mass matrix, RNEA gravity.
    let z = vec![0.0; n];
    let m0 = mass_matrix(robot, &z);
    for i in 0..n {
        assert!((m0[(i, i)] - m_diag[i]).abs() < 1e-12 * m_diag[i], "M_ii");
        let mut qp = z.clone();
        let eps = 1e-6;
        qp[i] = eps;
        let mut qm = z.clone();
        qm[i] = -eps;
        let fd = (gravity_vector(robot, &qp)[i] - gravity_vector(robot, &qm)[i]) / (2.0 * eps);
        assert!(
            (fd - mgl[i]).abs() < 1e-6 * mgl[i].abs().max(1.0),
            "Mgl {fd} {}",
            mgl[i]
        );
    }
    let inv = m0.try_inverse().expect("M(0) invertible");
    let m_eff = (0..n).map(|i| 1.0 / inv[(i, i)]).collect();
    Nominal { m_diag, m_eff, mgl }
}

// ---------------------------------------------------------------------------------------
// Closed loop.

enum Ctl {
    Rnn(Box<RnnDsc>),
    Comp(Box<CompositeController>),
}

impl Ctl {
    fn out(&mut self, inp: &ControllerInputs, u: &mut [f64]) -> Result<(), NonFinite> {
        match self {
            Ctl::Rnn(c) => c.output(inp, u),
            Ctl::Comp(c) => c.output(inp, u),
        }
    }
    fn adv(&mut self, h: f64) -> Result<(), NonFinite> {
        match self {
            Ctl::Rnn(c) => c.advance(h),
            Ctl::Comp(c) => c.advance(h),
        }
    }
}

#[derive(Debug, Clone)]
struct Run {
    /// MSE per joint (over the samples run; NaN if lost).
    mse: Vec<f64>,
    peak: f64,
    /// max |u| after 0.5 s.
    late: f64,
    lost: Option<f64>,
}

impl Run {
    fn mse_all(&self) -> f64 {
        self.mse.iter().sum::<f64>() / self.mse.len() as f64
    }
}

fn run(robot: &Robot, refs: &[SineReference], ctl: &mut Ctl, t_end: f64) -> Run {
    let n = robot.n();
    let steps = (t_end / H).round() as usize;
    let mut ws = Workspace::new(n);
    let mut rk4 = Rk4::new(4 * n);
    let mut x: Vec<f64> = vec![0.0; 4 * n];
    let mut u = vec![0.0; n];
    let zero = vec![0.0; n];
    let (mut qd, mut dqd, mut ddqd) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    let mut se = vec![0.0; n];
    let (mut peak, mut late) = (0.0f64, 0.0f64);
    let late_k = (0.5 / H - 1e-9).ceil() as usize;
    let mut lost = None;
    for k in 0..steps {
        let t = k as f64 * H;
        SineReference::eval_all(refs, t, &mut qd, &mut dqd, &mut ddqd);
        let mut bad = x.iter().any(|v| !v.is_finite());
        for i in 0..n {
            let e = x[i] - qd[i];
            se[i] += e * e;
            bad |= e.abs() > 10.0;
        }
        if !bad {
            let inp = ControllerInputs::from_state(t, &x, &qd, &dqd, &ddqd);
            bad = ctl.out(&inp, &mut u).is_err() || ctl.adv(H).is_err();
        }
        let umax = u.iter().fold(0.0f64, |a, v| a.max(v.abs()));
        if bad || umax > 1e7 {
            lost = Some(t);
            break;
        }
        peak = peak.max(umax);
        if k >= late_k {
            late = late.max(umax);
        }
        let inputs = Inputs {
            u: &u,
            tau_l: &zero,
            tau_e: &zero,
        };
        rk4.step(robot, &mut ws, &mut x, &inputs, H);
    }
    let mse = match lost {
        Some(_) => vec![f64::NAN; n],
        None => se.iter().map(|s| s / steps as f64).collect(),
    };
    Run {
        mse,
        peak,
        late,
        lost,
    }
}

// ---------------------------------------------------------------------------------------
// Configurations.

/// One configuration: the law with its parameters and the reference.
#[derive(Debug, Clone)]
enum Law {
    Rnn(RnnDscParams),
    Comp(CompositeParams),
}

#[derive(Debug, Clone)]
struct Config {
    law: Law,
    refs: Vec<SineReference>,
}

impl Config {
    fn build(&self, seed: u64) -> Ctl {
        match &self.law {
            Law::Rnn(p) => Ctl::Rnn(Box::new(
                RnnDsc::new(RnnDscParams { seed, ..p.clone() }).expect("valid RnnDsc parameters"),
            )),
            Law::Comp(p) => Ctl::Comp(Box::new(
                CompositeController::new(p.clone()).expect("valid composite parameters"),
            )),
        }
    }
}

/// Elastic-mode frequency per joint, sqrt(K_i (1/M_ii(0) + 1/J_i)).
fn elastic(robot: &Robot) -> Vec<f64> {
    let nom = nominal(robot);
    robot
        .links
        .iter()
        .zip(&nom.m_diag)
        .map(|(l, m)| (l.k * (1.0 / m + 1.0 / l.j)).sqrt())
        .collect()
}

fn k_of(robot: &Robot) -> Vec<f64> {
    robot.links.iter().map(|l| l.k).collect()
}

/// The FMU reference default: sin 2t on every joint.
fn paper_refs(n: usize) -> Vec<SineReference> {
    vec![SineReference::default(); n]
}

/// What a --robot build's RnnDsc archive had before this study: `for_joints(n, 100)` with
/// `K_nom` from the file (for n >= 2: tau 2.5e-4, Gamma1 300), reference sin 2t.
fn rnn_old(robot: &Robot) -> Config {
    let n = robot.n();
    Config {
        law: Law::Rnn(RnnDscParams {
            k_nom: k_of(robot),
            ..old_for_joints(n)
        }),
        refs: paper_refs(n),
    }
}

/// `RnnDscParams::for_joints(n, 100)` as it was before section I (the n = 1, 2 values are
/// unchanged; n >= 3 used the n = 2 values).
fn old_for_joints(n: usize) -> RnnDscParams {
    let mut p = RnnDscParams::for_joints(n.min(2), 100.0);
    p.n = n;
    p.k_nom = vec![100.0; n];
    p
}

/// The composite a --robot build had: the single-link paper robot's nominal model
/// (1.1, 0.98, 2.0) on every joint, wn 10, zeta 1, K_v 20.
fn comp_old(robot: &Robot) -> Config {
    let n = robot.n();
    let s = CompositeParams::single_link(SlowLaw::ComputedTorque);
    let v = |x: &[f64]| vec![x[0]; n];
    Config {
        law: Law::Comp(CompositeParams {
            n,
            law: s.law,
            inertia: v(&s.inertia),
            mgl: v(&s.mgl),
            damping: v(&s.damping),
            omega_n: v(&s.omega_n),
            zeta: v(&s.zeta),
            k_v: v(&s.k_v),
        }),
        refs: paper_refs(n),
    }
}

/// The composite's nominal model from the robot file: inertia M_ii(0) + J_i,
/// mgl = dG_i/dq_i(0), damping Fv_i + B_i; gains of the single link.
fn comp_from_robot(robot: &Robot, which: &str) -> CompositeParams {
    let n = robot.n();
    let nom = nominal(robot);
    let base = match which {
        "diag" => nom.m_diag.clone(),
        "eff" => nom.m_eff.clone(),
        other => panic!("nominal={other}: paper, diag or eff"),
    };
    let s = CompositeParams::single_link(SlowLaw::ComputedTorque);
    CompositeParams {
        n,
        law: s.law,
        inertia: base
            .iter()
            .zip(&robot.links)
            .map(|(m, l)| m + l.j)
            .collect(),
        mgl: nom.mgl.clone(),
        damping: robot.links.iter().map(|l| l.fv + l.b).collect(),
        omega_n: vec![s.omega_n[0]; n],
        zeta: vec![s.zeta[0]; n],
        k_v: vec![s.k_v[0]; n],
    }
}

// ---------------------------------------------------------------------------------------
// Reporting.

fn fmt_mse(v: f64) -> String {
    if v.is_nan() {
        "-".into()
    } else {
        format!("{v:.2e}")
    }
}

/// Runs `cfg` on `seeds` seeds (the composite is deterministic: one run) and returns them.
fn seeds_run(robot: &Robot, cfg: &Config, seeds: u64, t_end: f64) -> Vec<Run> {
    let k = match cfg.law {
        Law::Rnn(_) => seeds,
        Law::Comp(_) => 1,
    };
    (0..k)
        .map(|s| run(robot, &cfg.refs, &mut cfg.build(s), t_end))
        .collect()
}

/// One line: worst MSE per joint over the seeds, peak |u|, late |u|, lost.
fn summary(runs: &[Run]) -> String {
    let n = runs[0].mse.len();
    let lost: Vec<String> = runs
        .iter()
        .filter_map(|r| r.lost.map(|t| format!("{t:.3}")))
        .collect();
    let stable = runs.len() - lost.len();
    let ok: Vec<&Run> = runs.iter().filter(|r| r.lost.is_none()).collect();
    let mut s = format!("stable {stable}/{}", runs.len());
    if !ok.is_empty() {
        let worst: Vec<String> = (0..n)
            .map(|i| fmt_mse(ok.iter().map(|r| r.mse[i]).fold(0.0, f64::max)))
            .collect();
        let best: Vec<String> = (0..n)
            .map(|i| fmt_mse(ok.iter().map(|r| r.mse[i]).fold(f64::INFINITY, f64::min)))
            .collect();
        let peak = ok.iter().map(|r| r.peak).fold(0.0, f64::max);
        let late = ok.iter().map(|r| r.late).fold(0.0, f64::max);
        s += &format!(
            " | MSE per joint best {} worst {} | peak|u| {peak:.3e} | max|u| t>0.5 {late:.1}",
            best.join(" "),
            worst.join(" ")
        );
    }
    if !lost.is_empty() {
        s += &format!(" | lost at {} s", lost.join(", "));
    }
    s
}

fn per_seed(runs: &[Run]) {
    for (s, r) in runs.iter().enumerate() {
        let m: Vec<String> = r.mse.iter().map(|v| fmt_mse(*v)).collect();
        println!(
            "    seed {s}: MSE {} (all {}) peak|u| {:.3e} max|u| t>0.5 {:.2}{}",
            m.join(" "),
            fmt_mse(r.mse_all()),
            r.peak,
            r.late,
            r.lost
                .map(|t| format!(" LOST at {t:.4} s"))
                .unwrap_or_default()
        );
    }
}

// ---------------------------------------------------------------------------------------
// explore key=value ...

fn list(v: &str, n: usize) -> Vec<f64> {
    let x: Vec<f64> = v.split(',').map(|s| s.parse().expect("number")).collect();
    match x.len() {
        1 => vec![x[0]; n],
        k if k == n => x,
        k => panic!("{v}: 1 or {n} values, got {k}"),
    }
}

fn configure(robot: &Robot, kv: &BTreeMap<String, String>) -> Config {
    let n = robot.n();
    let get = |k: &str| kv.get(k).map(String::as_str);
    let new = get("defaults") != Some("old");
    let mut cfg = match get("law").unwrap_or("rnn") {
        "rnn" if new => proposed_rnn(robot),
        "rnn" => rnn_old(robot),
        "composite" if new => proposed_comp(robot),
        "composite" => comp_old(robot),
        other => panic!("law={other}: rnn or composite"),
    };
    for (i, r) in cfg.refs.iter_mut().enumerate() {
        if let Some(v) = get("amp") {
            r.amplitude = list(v, n)[i];
        }
        if let Some(v) = get("omega") {
            r.omega = list(v, n)[i];
        }
        if let Some(v) = get("phase") {
            r.phase = list(v, n)[i];
        }
    }
    match &mut cfg.law {
        Law::Rnn(p) => {
            for (k, v) in kv {
                let x = || v.parse::<f64>().expect("number");
                match k.as_str() {
                    "gamma" => p.gamma = x(),
                    "tau" => (p.tau2, p.tau3, p.tau4) = (x(), x(), x()),
                    "tau2" => p.tau2 = x(),
                    "tau3" => p.tau3 = x(),
                    "tau4" => p.tau4 = x(),
                    "Gamma1" => p.gamma1 = x(),
                    "Gamma2" => p.gamma2 = x(),
                    "hidden" => p.hidden = x() as usize,
                    "K_nom" => p.k_nom = list(v, n),
                    // K_nom_i = sqrt(r J_i K_i / m_eff,i): G2 / G1 = r with G1 = K_i / (m_eff,i K_nom_i), G2 = K_nom_i / J_i.
                    "K_nom_ratio" => {
                        let r = x();
                        let nom = nominal(robot);
                        p.k_nom = robot
                            .links
                            .iter()
                            .zip(&nom.m_eff)
                            .map(|(l, m)| (r * l.j * l.k / m).sqrt())
                            .collect();
                    }
                    _ => {}
                }
            }
        }
        Law::Comp(p) => {
            if let Some(w) = get("nominal") {
                if w == "paper" {
                    let o = comp_old(robot);
                    let Law::Comp(o) = o.law else { unreachable!() };
                    (p.inertia, p.mgl, p.damping) = (o.inertia, o.mgl, o.damping);
                } else {
                    let o = comp_from_robot(robot, w);
                    (p.inertia, p.mgl, p.damping) = (o.inertia, o.mgl, o.damping);
                }
            }
            for (k, v) in kv {
                match k.as_str() {
                    "wn" => p.omega_n = list(v, n),
                    "zeta" => p.zeta = list(v, n),
                    "kv" => p.k_v = list(v, n),
                    // K_v_i = 2 z J_i w_e,i, w_e,i = sqrt(K_i (1/M_ii(0) + 1/J_i)) (elastic mode).
                    "kv_rel" => {
                        let z: f64 = v.parse().expect("number");
                        p.k_v = elastic(robot)
                            .iter()
                            .zip(&robot.links)
                            .map(|(w, l)| 2.0 * z * l.j * w)
                            .collect();
                    }
                    "wn_rel" => {
                        let r: f64 = v.parse().expect("number");
                        p.omega_n = elastic(robot).iter().map(|w| r * w).collect();
                    }
                    "cl" => {
                        p.law = match v.as_str() {
                            "PD" => SlowLaw::PdGravity,
                            _ => SlowLaw::ComputedTorque,
                        }
                    }
                    _ => {}
                }
            }
        }
    }
    cfg
}

fn explore(args: &[String]) {
    let kv: BTreeMap<String, String> = args
        .iter()
        .map(|a| {
            let (k, v) = a.split_once('=').expect("key=value");
            (k.to_string(), v.to_string())
        })
        .collect();
    let robot = load_robot(
        kv.get("robot")
            .map(String::as_str)
            .unwrap_or("robots/three-link-coulomb.toml"),
    );
    let seeds = kv.get("seeds").map_or(5, |v| v.parse().unwrap());
    let t_end = kv.get("t_end").map_or(10.0, |v| v.parse().unwrap());
    let cfg = configure(&robot, &kv);
    println!("{cfg:?}");
    let runs = seeds_run(&robot, &cfg, seeds, t_end);
    per_seed(&runs);
    println!("  {}", summary(&runs));
}

// ---------------------------------------------------------------------------------------
// The proposal (what the --robot archives carry by default).

/// The reference of a --robot build: 0.5 sin 2t on every joint (the two-link's amplitude).
fn robot_refs(n: usize) -> Vec<SineReference> {
    vec![
        SineReference {
            amplitude: ROBOT_REF_AMPLITUDE,
            ..SineReference::default()
        };
        n
    ]
}

/// `ref_amplitude` of a --robot build (xtask bundle writes it into controller.toml).
const ROBOT_REF_AMPLITUDE: f64 = 0.5;

/// K_nom_i = min(K_i, sqrt(10 J_i K_i / m_eff,i)): the s2 and s4 loop gains
/// G1 = K_i / (m_eff,i K_nom_i) and G2 = K_nom_i / J_i in the paper robot's ratio G2 / G1 = 10
/// (which gives K_nom = K = 100 there), never above the file's K.
fn proposed_k_nom(robot: &Robot) -> Vec<f64> {
    let nom = nominal(robot);
    robot
        .links
        .iter()
        .zip(&nom.m_eff)
        .map(|(l, m)| (10.0 * l.j * l.k / m).sqrt().min(l.k))
        .collect()
}

fn proposed_rnn(robot: &Robot) -> Config {
    let n = robot.n();
    Config {
        law: Law::Rnn(RnnDscParams {
            k_nom: proposed_k_nom(robot),
            ..RnnDscParams::for_joints(n, 100.0)
        }),
        refs: robot_refs(n),
    }
}

/// The composite of a --robot build: nominal model from the file (M_ii(0) + J_i, Mgl_i,
/// Fv_i + B_i) and the single link's gains rescaled to each joint's elastic mode
/// w_e,i = sqrt(K_i (1/M_ii(0) + 1/J_i)): wn_i = 0.3 w_e,i, K_v,i = 0.6 J_i w_e,i, zeta 1.
/// On the paper robot (w_e = 33.2 rad/s) that is wn = 9.95, K_v = 19.9: the single-link tuning.
fn proposed_comp(robot: &Robot) -> Config {
    let mut p = comp_from_robot(robot, "diag");
    let we = elastic(robot);
    p.omega_n = we.iter().map(|w| 0.3 * w).collect();
    p.k_v = we
        .iter()
        .zip(&robot.links)
        .map(|(w, l)| 0.6 * l.j * w)
        .collect();
    Config {
        law: Law::Comp(p),
        refs: robot_refs(robot.n()),
    }
}

/// The plant with one parameter of every link scaled (`K`, `J`, `m` or `Fc`): the
/// controller keeps the nominal file's defaults.
fn scaled(robot: &Robot, what: &str, f: f64) -> Robot {
    let mut r = robot.clone();
    for l in &mut r.links {
        match what {
            "K" => l.k *= f,
            "J" => l.j *= f,
            "m" => {
                l.m *= f;
                l.inertia *= f;
            }
            "Fc" => l.fc *= f,
            _ => panic!("{what}"),
        }
    }
    r
}

fn kv(s: &str) -> BTreeMap<String, String> {
    s.split_whitespace()
        .map(|a| {
            let (k, v) = a.split_once('=').expect("key=value");
            (k.to_string(), v.to_string())
        })
        .collect()
}

/// Every table of section I.
fn all() {
    let file = "robots/three-link-coulomb.toml";
    let robot = load_robot(file);
    let nom = nominal(&robot);
    println!("## I. {file}, seeds 0..4, h = 1e-4 s, 10 s");
    println!(
        "M_ii(0) {:.4?}  m_eff {:.4?}  Mgl {:.4?}  w_e {:.1?}",
        nom.m_diag,
        nom.m_eff,
        nom.mgl,
        elastic(&robot)
    );
    println!("proposed K_nom {:.1?}", proposed_k_nom(&robot));
    let rows: &[(&str, &str)] = &[
        (
            "RnnDsc previous defaults (sin 2t, gamma 0.2, tau 2.5e-4, Gamma1 300, K_nom = K)",
            "law=rnn defaults=old",
        ),
        ("  same, 0.5 sin 2t", "law=rnn defaults=old amp=0.5"),
        ("  same, gamma 0.25", "law=rnn defaults=old gamma=0.25"),
        (
            "  same, gamma 0.25, 0.5 sin 2t",
            "law=rnn defaults=old gamma=0.25 amp=0.5",
        ),
        (
            "RnnDsc proposal (0.5 sin 2t, gamma 0.25, tau 1e-4, Gamma1 300, K_nom rule)",
            "law=rnn",
        ),
        (
            "  proposal, K_nom = K of the file",
            "law=rnn K_nom=400,300,150",
        ),
        ("  proposal, sin 2t", "law=rnn amp=1"),
        ("  proposal, gamma 0.2", "law=rnn gamma=0.2"),
        ("  proposal, tau 2.5e-4", "law=rnn tau=2.5e-4"),
        ("  proposal, Gamma1 1000", "law=rnn Gamma1=1000"),
        (
            "  proposal, Gamma1 1000, sin 2t",
            "law=rnn Gamma1=1000 amp=1",
        ),
        (
            "Composite previous defaults (paper nominal 1.1/0.98/2.0, wn 10, K_v 20, sin 2t)",
            "law=composite defaults=old",
        ),
        ("  same, 0.5 sin 2t", "law=composite defaults=old amp=0.5"),
        (
            "  file nominal, wn 10, K_v 20 (single-link gains), sin 2t",
            "law=composite wn=10 kv=20 amp=1",
        ),
        (
            "  file nominal, wn 10, K_v 20, 0.5 sin 2t",
            "law=composite wn=10 kv=20",
        ),
        (
            "Composite proposal (file nominal, wn = 0.3 w_e, K_v = 0.6 J w_e, 0.5 sin 2t)",
            "law=composite",
        ),
        ("  proposal, sin 2t", "law=composite amp=1"),
        (
            "  proposal, nominal 1/(M^-1)_ii instead of M_ii",
            "law=composite nominal=eff",
        ),
        ("  proposal, wn = 0.4 w_e", "law=composite wn_rel=0.4"),
        ("  proposal, K_v = 0.2 J w_e", "law=composite kv_rel=0.1"),
    ];
    for (name, args) in rows {
        let cfg = configure(&robot, &kv(args));
        println!("{name}\n    {}", summary(&seeds_run(&robot, &cfg, 5, 10.0)));
    }
    println!("\n## I. Plant mismatch (controllers keep the nominal file's defaults; seeds 0..4)");
    for (what, f) in [
        ("K", 0.8),
        ("K", 1.25),
        ("J", 0.8),
        ("J", 1.25),
        ("m", 0.8),
        ("m", 1.25),
        ("Fc", 0.0),
        ("Fc", 2.0),
    ] {
        let plant = scaled(&robot, what, f);
        for law in ["rnn", "composite"] {
            let cfg = configure(&robot, &kv(&format!("law={law}")));
            println!(
                "{what} x{f} {law:9}: {}",
                summary(&seeds_run(&plant, &cfg, 5, 10.0))
            );
        }
    }
    println!(
        "\n## I. Two-link arm (FlexJointPlant2 + RnnDscController2 defaults, gamma 0.25, seed 0)"
    );
    let two = load_robot("two-link");
    for (name, args) in [
        (
            "0.5 sin 2t, 0.5 sin(2t + 1) (the reproduction's)",
            "phase=0,1",
        ),
        ("phases swapped: 0.5 sin(2t + 1), 0.5 sin 2t", "phase=1,0"),
        ("both 0.5 sin 2t", "phase=0,0"),
        (
            "0.5 sin 2t, 0.5 sin(2t + 1), tau 1e-4",
            "phase=0,1 tau=1e-4",
        ),
        (
            "0.5 sin 2t, 0.5 sin(2t + 1), Gamma1 1000",
            "phase=0,1 Gamma1=1000",
        ),
    ] {
        let cfg = configure(
            &two,
            &kv(&format!("law=rnn defaults=old amp=0.5 gamma=0.25 {args}")),
        );
        let r = seeds_run(&two, &cfg, 1, 10.0);
        let first = run_split(&two, &cfg);
        println!(
            "{name}\n    {} | MSE share of t < 0.5 s per joint {first:.2?}",
            summary(&r)
        );
    }
}

/// Share of each joint's MSE (seed 0) that comes from t < 0.5 s.
fn run_split(robot: &Robot, cfg: &Config) -> Vec<f64> {
    let head = run(robot, &cfg.refs, &mut cfg.build(0), 0.5);
    let full = run(robot, &cfg.refs, &mut cfg.build(0), 10.0);
    head.mse
        .iter()
        .zip(&full.mse)
        .map(|(h, f)| h * 0.5 / (f * 10.0))
        .collect()
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match args.first().map(String::as_str) {
        Some("explore") => explore(&args[1..]),
        None => all(),
        Some(other) => panic!("unknown mode {other}: explore or nothing"),
    }
}
