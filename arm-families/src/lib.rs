//! Families of random serial arms for tuning and validating controller
//! design rules: each arm a URDF plus a robot file (`urdf = ...` and one
//! `[[joint]]` drive table per joint, docs/robots.md) that
//! `cargo xtask bundle --robot FILE --name ID` builds.
//!
//! An arm is a function of its seed alone ([`generate`]): 2 to 7 revolute
//! joints with random frames (URDF `<origin>` xyz + rpy) and axes (half of
//! them a random unit vector, half a coordinate axis of the joint frame, as
//! real URDFs mostly have), links modelled as solid cuboids between
//! consecutive joints (so masses, centres of mass and inertia tensors are
//! physical by construction), a massless flange frame at the end of the last
//! link and, as an option, a point payload there. Each joint's drive is the
//! smallest entry of [`CATALOGUE`] whose limit torque holds the worst-case
//! static gravity torque of the links (and payload) it carries.
//!
//! The two families ([`Family::Tuning`], [`Family::Validation`]) are
//! declared in `families.toml` beside this crate: seed ranges, disjoint.
//! The planar chains of soft joints ([`PlanarFamily`], `planar.rs`) are
//! declared there too.
//!
//! ```
//! let arm = arm_families::generate(7, 1.0);
//! assert!((2..=7).contains(&arm.n));
//! arm.check().unwrap();
//! ```

use flexjoint_dynamics::spatial::SpatialRobot;
use flexjoint_dynamics::RobotFile;
use serde::Deserialize;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// One harmonic-drive size of the catalogue: stiffness and limit torques
/// from Harmonic Drive LLC, "CSF & CSG Series, Cup Type Component Sets &
/// Housed Units" catalogue, Engineering data, "Torsional stiffness", table
/// 42 (ratio 1/50): `K1` for output torques 0..T1, `K2` for T1..T2. The
/// drive's stiffness in the model is `K1` (the softest linearization, the
/// region an arm moving freely works in). The motor inertia reflected to
/// the link side and the motor damping are not catalogue values: they are
/// chosen in the range reported for harmonic-drive lightweight-robot joints
/// (reflected rotor inertias 0.1..1 kg m^2, DLR LWR-III: Albu-Schaeffer,
/// Ott, Hirzinger, IJRR 26(1), 2007, as robots/arm7.toml), growing with the
/// size.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HarmonicDrive {
    /// Catalogue designation (series, size, ratio).
    pub name: &'static str,
    /// Torsional stiffness K1 (N m/rad), torques 0..T1.
    pub k1: f64,
    /// Torsional stiffness K2 (N m/rad), torques T1..T2.
    pub k2: f64,
    /// Limit torque T1 (N m).
    pub t1: f64,
    /// Limit torque T2 (N m): the top of the K2 region, the sizing limit.
    pub t2: f64,
    /// Limit for repeated peak torque (N m), the CSF rating table's
    /// (ratio 1/50): the torque limit `u_max` of the arm's robot file, the
    /// largest torque the derived controllers may command.
    pub peak: f64,
    /// Motor inertia reflected to the link side (kg m^2).
    pub j: f64,
    /// Motor viscous damping, link side (N m s/rad).
    pub b: f64,
}

/// The drive catalogue, smallest first (sizes 14 to 40 at ratio 1/50).
pub const CATALOGUE: [HarmonicDrive; 6] = [
    HarmonicDrive {
        name: "CSF-14-50",
        k1: 0.34e4,
        k2: 0.47e4,
        t1: 2.0,
        t2: 6.9,
        peak: 18.0,
        j: 0.1,
        b: 0.3,
    },
    HarmonicDrive {
        name: "CSF-17-50",
        k1: 0.81e4,
        k2: 1.1e4,
        t1: 3.9,
        t2: 12.0,
        peak: 34.0,
        j: 0.15,
        b: 0.5,
    },
    HarmonicDrive {
        name: "CSF-20-50",
        k1: 1.3e4,
        k2: 1.8e4,
        t1: 7.0,
        t2: 25.0,
        peak: 56.0,
        j: 0.25,
        b: 0.8,
    },
    HarmonicDrive {
        name: "CSF-25-50",
        k1: 2.5e4,
        k2: 3.4e4,
        t1: 14.0,
        t2: 48.0,
        peak: 98.0,
        j: 0.4,
        b: 1.2,
    },
    HarmonicDrive {
        name: "CSF-32-50",
        k1: 5.4e4,
        k2: 7.8e4,
        t1: 29.0,
        t2: 108.0,
        peak: 216.0,
        j: 0.7,
        b: 2.0,
    },
    HarmonicDrive {
        name: "CSF-40-50",
        k1: 10.0e4,
        k2: 14.0e4,
        t1: 54.0,
        t2: 196.0,
        peak: 392.0,
        j: 1.0,
        b: 3.0,
    },
];

/// Link-side viscous friction range (N m s/rad): the values Gaz et al.
/// identify for the Panda's joints, 0.04..0.23 ("Dynamic Identification of
/// the Franka Emika Panda Robot With Retrieval of Feasible Parameters Using
/// Penalty-Based Optimization", IEEE RA-L 4(4), 2019).
pub const VISCOUS_FRICTION: (f64, f64) = (0.04, 0.23);

/// Coulomb friction of a joint in the friction scenario of a study (the arms
/// themselves have `Fc = 0`): `COULOMB_FRACTION` of the drive's limit torque
/// T2, 0.14 N m (CSF-14) .. 3.9 N m (CSF-40). Gaz et al. (RA-L 4(4), 2019)
/// identify on the Panda a sigmoid friction whose Coulomb level (half its
/// swing A/2) is 0.27 .. 0.64 N m on the 87 N m joints and 0.15 .. 0.42 N m
/// on the 12 N m wrist joints, 0.6 .. 3.5 % of the T2 of a comparable size.
pub const COULOMB_FRACTION: f64 = 0.02;

/// The Coulomb smoothing velocity of the friction scenario (rad/s): Gaz et
/// al.'s sigmoid `A / (1 + exp(-alpha dq))` is `A/2 (1 + tanh(alpha dq / 2))`,
/// a smoothing of `2 / alpha` = 0.12 .. 0.39 rad/s on the Panda's joints.
pub const COULOMB_VELOCITY: f64 = 0.1;

/// Coulomb friction (N m) of a joint with drive `d` in the friction scenario.
pub fn coulomb_friction(d: &HarmonicDrive) -> f64 {
    COULOMB_FRACTION * d.t2
}

/// The standard payloads at the flange (kg) a study runs a family with.
pub const PAYLOADS: [f64; 3] = [0.5, 1.0, 2.0];

/// Gravity of every generated arm (m/s^2).
pub const G: f64 = 9.81;

/// SplitMix64: a small, seedable, portable generator (same arms everywhere).
struct Rng(u64);

impl Rng {
    fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// Uniform in [lo, hi).
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * ((self.next_u64() >> 11) as f64 / (1u64 << 53) as f64)
    }
    /// Uniform on the unit sphere (rejection from the cube).
    fn unit_vector(&mut self) -> [f64; 3] {
        loop {
            let v = [
                self.range(-1.0, 1.0),
                self.range(-1.0, 1.0),
                self.range(-1.0, 1.0),
            ];
            let r = norm(v);
            if (0.1..=1.0).contains(&r) {
                return v.map(|x| x / r);
            }
        }
    }
}

fn norm(v: [f64; 3]) -> f64 {
    (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt()
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// One generated link: its length vector to the next joint (link frame),
/// mass, centre of mass and inertia tensor about it (link frame).
struct Link {
    to_next: [f64; 3],
    m: f64,
    com: [f64; 3],
    inertia: [[f64; 3]; 3],
}

/// A solid cuboid of `length` x `w` x `h` along the unit vector `d`, its
/// cross-section turned by `roll` about `d`: the tensor about its centre,
/// `R diag(...) R^T` with R's columns the box's axes.
fn cuboid_tensor(m: f64, length: f64, w: f64, h: f64, d: [f64; 3], roll: f64) -> [[f64; 3]; 3] {
    let helper = if d[0].abs() < 0.9 {
        [1.0, 0.0, 0.0]
    } else {
        [0.0, 1.0, 0.0]
    };
    let u = cross(d, helper);
    let u = u.map(|x| x / norm(u));
    let v = cross(d, u);
    let (s, c) = roll.sin_cos();
    let e2: [f64; 3] = std::array::from_fn(|k| c * u[k] + s * v[k]);
    let e3 = cross(d, e2);
    let p = [
        m * (w * w + h * h) / 12.0,
        m * (length * length + h * h) / 12.0,
        m * (length * length + w * w) / 12.0,
    ];
    let axes = [d, e2, e3];
    std::array::from_fn(|r| {
        std::array::from_fn(|c| (0..3).map(|k| p[k] * axes[k][r] * axes[k][c]).sum())
    })
}

fn fmt3(v: [f64; 3]) -> String {
    format!("{} {} {}", v[0], v[1], v[2])
}

/// A generated arm: its identifier, seed, the URDF and the robot file.
#[derive(Debug, Clone, PartialEq)]
pub struct Arm {
    /// Archive identifier (a C identifier), e.g. `ArmV007`.
    pub id: String,
    pub seed: u64,
    /// Number of revolute joints, 2..=7.
    pub n: usize,
    /// The drive of each joint, base first.
    pub drives: Vec<HarmonicDrive>,
    /// Payload at the flange (kg), 0 for none.
    pub payload: f64,
    /// The URDF document (`<id>.urdf`).
    pub urdf: String,
    /// The robot file (`<id>.toml`, `urdf = "<id>.urdf"`).
    pub robot_toml: String,
}

impl Arm {
    /// The URDF's file name, as the robot file names it.
    pub fn urdf_name(&self) -> String {
        format!("{}.urdf", self.id)
    }

    /// The arm as the plant reads it: parsed and checked by the plant's
    /// own robot-file reader (what `cargo xtask bundle --robot` and the FMU
    /// at instantiation do).
    pub fn check(&self) -> Result<SpatialRobot, String> {
        let file = RobotFile::parse(&self.robot_toml).map_err(|e| format!("{}: {e}", self.id))?;
        let robot = file
            .spatial(&self.urdf)
            .map_err(|e| format!("{}: {e}", self.id))?;
        robot.validate().map_err(|e| format!("{}: {e}", self.id))?;
        Ok(robot)
    }

    /// The start angles `q0` of the joints (the plant's initial q and qf,
    /// and the centre of the derived controllers' reference).
    pub fn start_angles(&self) -> Vec<f64> {
        RobotFile::parse(&self.robot_toml)
            .expect("a generated robot file parses")
            .start_angles()
    }

    /// Writes `<id>.urdf` and `<id>.toml` into `dir`; returns the robot
    /// file's path.
    pub fn write(&self, dir: &Path) -> Result<PathBuf, String> {
        let at = |p: &Path, e: std::io::Error| format!("{}: {e}", p.display());
        std::fs::create_dir_all(dir).map_err(|e| at(dir, e))?;
        let urdf = dir.join(self.urdf_name());
        std::fs::write(&urdf, &self.urdf).map_err(|e| at(&urdf, e))?;
        let toml = dir.join(format!("{}.toml", self.id));
        std::fs::write(&toml, &self.robot_toml).map_err(|e| at(&toml, e))?;
        Ok(toml)
    }
}

/// Panics unless `id` is a C identifier (an archive's modelIdentifier).
fn assert_c_identifier(id: &str) {
    assert!(
        id.chars().next().is_some_and(|c| c.is_ascii_alphabetic())
            && id.chars().all(|c| c.is_ascii_alphanumeric() || c == '_'),
        "{id} is not a C identifier"
    );
}

/// The arm of `seed` named `id`, with a point payload of `payload` kg at
/// the flange (0: none).
///
/// # Panics
/// If `payload` is negative or not finite, or `id` is not a C identifier.
pub fn generate_named(id: &str, seed: u64, payload: f64) -> Arm {
    assert!(
        payload.is_finite() && payload >= 0.0,
        "payload must be finite and >= 0 (got {payload})"
    );
    assert_c_identifier(id);
    let mut rng = Rng(seed ^ 0x5EED_A4A5_0000_0000);
    let n = 2 + (rng.next_u64() % 6) as usize;
    let base_height = rng.range(0.1, 0.35);
    let links: Vec<Link> = (0..n)
        .map(|_| {
            let length = rng.range(0.08, 0.35);
            let (w, h) = (rng.range(0.04, 0.1), rng.range(0.04, 0.1));
            // Effective density of a hollow link with its motor (kg/m^3).
            let m = rng.range(800.0, 1600.0) * length * w * h;
            let d = rng.unit_vector();
            let roll = rng.range(-std::f64::consts::PI, std::f64::consts::PI);
            let offset = [(); 3].map(|_| rng.range(-0.01, 0.01));
            Link {
                to_next: d.map(|x| x * length),
                m,
                com: std::array::from_fn(|k| 0.5 * length * d[k] + offset[k]),
                inertia: cuboid_tensor(m, length, w, h, d, roll),
            }
        })
        .collect();
    // Drive sizing: the worst-case static gravity torque joint i holds is
    // at most g sum_j m_j r_ij, r_ij the path length from joint i to link
    // j's centre of mass (payload at the flange likewise).
    let drives: Vec<HarmonicDrive> = (0..n)
        .map(|i| {
            let mut reach = 0.0;
            let mut torque = 0.0;
            for l in &links[i..] {
                torque += G * l.m * (reach + norm(l.com));
                reach += norm(l.to_next);
            }
            torque += G * payload * reach;
            *CATALOGUE
                .iter()
                .find(|d| d.t2 >= torque)
                .unwrap_or(&CATALOGUE[CATALOGUE.len() - 1])
        })
        .collect();

    let mut urdf = format!("<robot name=\"{id}\">\n  <link name=\"base\"/>\n");
    let pi = std::f64::consts::PI;
    for (i, l) in links.iter().enumerate() {
        let (parent, origin) = if i == 0 {
            ("base".to_string(), [0.0, 0.0, base_height])
        } else {
            (format!("link{i}"), links[i - 1].to_next)
        };
        let rpy = [(); 3].map(|_| rng.range(-pi, pi));
        let axis = if rng.range(0.0, 1.0) < 0.5 {
            rng.unit_vector()
        } else {
            let mut a = [0.0; 3];
            a[(rng.next_u64() % 3) as usize] = if rng.range(0.0, 1.0) < 0.5 { 1.0 } else { -1.0 };
            a
        };
        let kind = if rng.range(0.0, 1.0) < 0.3 {
            "continuous"
        } else {
            "revolute"
        };
        let limit = if kind == "revolute" {
            format!(
                "\n    <limit lower=\"-2.9\" upper=\"2.9\" effort=\"{}\" velocity=\"2.5\"/>",
                drives[i].t2
            )
        } else {
            String::new()
        };
        let t = &l.inertia;
        let _ = write!(
            urdf,
            "  <joint name=\"joint{j}\" type=\"{kind}\">\n    <parent link=\"{parent}\"/>\n    \
             <child link=\"link{j}\"/>\n    <origin xyz=\"{}\" rpy=\"{}\"/>\n    <axis xyz=\"{}\"/>{limit}\n  \
             </joint>\n  <link name=\"link{j}\">\n    <inertial>\n      <origin xyz=\"{}\" rpy=\"0 0 0\"/>\n      \
             <mass value=\"{}\"/>\n      <inertia ixx=\"{}\" ixy=\"{}\" ixz=\"{}\" iyy=\"{}\" iyz=\"{}\" izz=\"{}\"/>\n    \
             </inertial>\n  </link>\n",
            fmt3(origin),
            fmt3(rpy),
            fmt3(axis),
            fmt3(l.com),
            l.m,
            t[0][0],
            t[0][1],
            t[0][2],
            t[1][1],
            t[1][2],
            t[2][2],
            j = i + 1,
        );
    }
    let flange = links[n - 1].to_next;
    let _ = write!(
        urdf,
        "  <joint name=\"flange_joint\" type=\"fixed\">\n    <parent link=\"link{n}\"/>\n    \
         <child link=\"flange\"/>\n    <origin xyz=\"{}\" rpy=\"0 0 0\"/>\n  </joint>\n  \
         <link name=\"flange\"/>\n</robot>\n",
        fmt3(flange)
    );

    let mut toml = format!(
        "# Generated by arm-families (seed {seed}); drives from the catalogue in\n\
         # arm-families/src/lib.rs (Harmonic Drive LLC CSF/CSG catalogue, table 42).\n\
         description = \"random {n}-joint arm, seed {seed}, payload {payload} kg\"\n\
         urdf = \"{id}.urdf\"\ng = {G}\n"
    );
    if payload > 0.0 {
        let _ = write!(
            toml,
            "\n[payload]\nm = {payload:?}\ncom = [{:?}, {:?}, {:?}]\n",
            flange[0], flange[1], flange[2]
        );
    }
    for d in &drives {
        let fv = rng.range(VISCOUS_FRICTION.0, VISCOUS_FRICTION.1);
        let q0 = (rng.range(-1.0, 1.0) * 1000.0).round() / 1000.0;
        let _ = write!(
            toml,
            "\n[[joint]]  # {}\nK = {:?}\nJ = {:?}\nB = {:?}\nFv = {fv:?}\nu_max = {:?}\nq0 = {q0:?}\n",
            d.name, d.k1, d.j, d.b, d.peak
        );
    }
    Arm {
        id: id.to_string(),
        seed,
        n,
        drives,
        payload,
        urdf,
        robot_toml: toml,
    }
}

/// The arm of `seed` named `Arm<seed>`; see [`generate_named`].
pub fn generate(seed: u64, payload: f64) -> Arm {
    generate_named(&format!("Arm{seed}"), seed, payload)
}

/// The two declared families.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Family {
    /// Arms a design rule may be tuned on.
    Tuning,
    /// Arms a design rule is judged on, never tuned on.
    Validation,
}

/// One family's declaration in `families.toml`.
#[derive(Debug, Clone, Deserialize, PartialEq)]
pub struct Declaration {
    pub first_seed: u64,
    pub count: u64,
    /// The arms' identifiers are this prefix and the 1-based index, 3 digits.
    pub id_prefix: String,
}

#[derive(Deserialize)]
struct Declarations {
    tuning: Declaration,
    validation: Declaration,
}

/// The text of `families.toml`, the declaration of both families.
pub const DECLARATION: &str = include_str!("../families.toml");

impl Family {
    /// Parses a family name: `tuning` or `validation`.
    pub fn parse(name: &str) -> Result<Family, String> {
        match name {
            "tuning" => Ok(Family::Tuning),
            "validation" => Ok(Family::Validation),
            other => Err(format!("unknown family {other:?}: tuning or validation")),
        }
    }

    /// This family's declaration.
    pub fn declaration(self) -> Declaration {
        let all: Declarations = toml::from_str(DECLARATION).expect("families.toml is valid");
        match self {
            Family::Tuning => all.tuning,
            Family::Validation => all.validation,
        }
    }

    /// The family's arms, each with `payload` kg at its flange.
    pub fn arms(self, payload: f64) -> Vec<Arm> {
        let d = self.declaration();
        (0..d.count)
            .map(|k| {
                let id = format!("{}{:03}", d.id_prefix, k + 1);
                generate_named(&id, d.first_seed + k, payload)
            })
            .collect()
    }
}

mod planar;
pub use planar::*;

#[cfg(test)]
mod tests;
