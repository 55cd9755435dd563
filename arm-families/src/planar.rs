//! Seeded random planar chains with soft joints: the families the planar
//! class of the controller-design rule is chosen and judged on.
//!
//! A chain is a function of its seed alone ([`generate_planar_named`]): 2 to
//! 4 links in a vertical plane, each a uniform rod (`lc = l / 2`,
//! `I = m l^2 / 12`) of length [`LINK_LENGTH`] and mass [`LINK_MASS`], the
//! masses scaled down where the chain held straight out would need more than
//! [`GRAVITY_SHARE`] of the torque limit at its first joint. Each joint's
//! drive is drawn from the soft-joint ranges below, which span the planar
//! robots the project ships: the paper's robot (K = 100 N m/rad, J = 1
//! kg m^2, B = 1), its two-link arm (robots/two-link.toml) and the
//! three-link example (robots/three-link-coulomb.toml: K 150..400, J
//! 0.1..0.5). These are not catalogue drives; the spatial families'
//! harmonic drives are ([`crate::CATALOGUE`]).

use crate::{Rng, G};
use serde::Deserialize;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// Link length range (m): Ge, Lee & Harris's two-link arm has 0.35 and 0.31.
pub const LINK_LENGTH: (f64, f64) = (0.15, 0.5);

/// Link mass range (kg) before the gravity scaling: Ge, Lee & Harris's
/// two-link arm has 2.0 and 0.85.
pub const LINK_MASS: (f64, f64) = (0.3, 3.0);

/// Joint stiffness range (N m/rad), drawn log-uniform.
pub const STIFFNESS: (f64, f64) = (80.0, 600.0);

/// Motor inertia range (kg m^2), drawn log-uniform.
pub const MOTOR_INERTIA: (f64, f64) = (0.1, 1.2);

/// Motor-side viscous damping range (N m s/rad).
pub const MOTOR_DAMPING: (f64, f64) = (0.5, 2.0);

/// Link-side viscous friction range (N m s/rad).
pub const LINK_FRICTION: (f64, f64) = (0.2, 1.0);

/// The torque limit a planar robot-file build's controllers use (N m): the
/// laws' default `u_max`, the file has none.
pub const PLANAR_U_MAX: f64 = 50.0;

/// The largest static gravity torque at the first joint (the chain held
/// straight out) as a share of [`PLANAR_U_MAX`].
pub const GRAVITY_SHARE: f64 = 0.5;

/// Coulomb friction of every joint in the friction scenario of a study (the
/// chains themselves have `Fc = 0`): [`crate::COULOMB_FRACTION`] of the
/// torque limit, as the spatial families take it of the drive's limit.
pub fn planar_coulomb() -> f64 {
    crate::COULOMB_FRACTION * PLANAR_U_MAX
}

/// A generated planar chain: its identifier, seed and robot file.
#[derive(Debug, Clone, PartialEq)]
pub struct PlanarChain {
    /// Archive identifier (a C identifier), e.g. `PlanV007`.
    pub id: String,
    pub seed: u64,
    /// Number of links (joints).
    pub n: usize,
    /// The robot file (`[[link]]` tables), as `cargo xtask bundle --robot` reads it.
    pub robot_toml: String,
}

impl PlanarChain {
    /// The chain as the plant's robot-file reader sees it.
    pub fn check(&self) -> Result<flexjoint_dynamics::Robot, String> {
        let file = flexjoint_dynamics::RobotFile::parse(&self.robot_toml)
            .map_err(|e| format!("{}: {e}", self.id))?;
        let robot = file.robot();
        robot.validate().map_err(|e| format!("{}: {e}", self.id))?;
        Ok(robot)
    }

    /// Writes `dir/<id>.toml`; returns its path.
    pub fn write(&self, dir: &Path) -> Result<PathBuf, String> {
        let at = |p: &Path, e: std::io::Error| format!("{}: {e}", p.display());
        std::fs::create_dir_all(dir).map_err(|e| at(dir, e))?;
        let toml = dir.join(format!("{}.toml", self.id));
        std::fs::write(&toml, &self.robot_toml).map_err(|e| at(&toml, e))?;
        Ok(toml)
    }
}

fn log_uniform(rng: &mut Rng, (lo, hi): (f64, f64)) -> f64 {
    rng.range(lo.ln(), hi.ln()).exp()
}

/// The static gravity torque at the first joint with the chain held
/// straight out: `g sum_k m_k (l_1 + .. + l_(k-1) + lc_k)`.
fn straight_out_torque(lengths: &[f64], masses: &[f64]) -> f64 {
    let mut reach = 0.0;
    let mut tau = 0.0;
    for (l, m) in lengths.iter().zip(masses) {
        tau += G * m * (reach + l / 2.0);
        reach += l;
    }
    tau
}

/// The planar chain of `seed` named `id`.
///
/// # Panics
/// If `id` is not a C identifier.
pub fn generate_planar_named(id: &str, seed: u64) -> PlanarChain {
    crate::assert_c_identifier(id);
    // A stream of its own, apart from the spatial arms' of the same seed.
    let mut rng = Rng(seed ^ 0x504C_414E_4152_0000);
    let n = 2 + (rng.next_u64() % 3) as usize;
    let lengths: Vec<f64> = (0..n)
        .map(|_| rng.range(LINK_LENGTH.0, LINK_LENGTH.1))
        .collect();
    let mut masses: Vec<f64> = (0..n)
        .map(|_| rng.range(LINK_MASS.0, LINK_MASS.1))
        .collect();
    let limit = GRAVITY_SHARE * PLANAR_U_MAX;
    let tau = straight_out_torque(&lengths, &masses);
    if tau > limit {
        masses.iter_mut().for_each(|m| *m *= limit / tau);
    }
    let mut toml = String::new();
    let _ = writeln!(
        toml,
        "# Generated planar chain {id} (seed {seed}): arm-families/src/planar.rs."
    );
    let _ = writeln!(
        toml,
        "description = \"Generated {n}-link planar flexible-joint chain {id} (seed {seed})\""
    );
    let _ = writeln!(toml, "g = {G}");
    for (l, m) in lengths.iter().zip(&masses) {
        let k = log_uniform(&mut rng, STIFFNESS);
        let j = log_uniform(&mut rng, MOTOR_INERTIA);
        let b = rng.range(MOTOR_DAMPING.0, MOTOR_DAMPING.1);
        let fv = rng.range(LINK_FRICTION.0, LINK_FRICTION.1);
        let _ = writeln!(toml, "\n[[link]]");
        let _ = writeln!(
            toml,
            "m = {m}\nl = {l}\nlc = {}\nI = {}",
            l / 2.0,
            m * l * l / 12.0
        );
        let _ = writeln!(toml, "K = {k}\nJ = {j}\nB = {b}\nFv = {fv}\nFc = 0.0");
    }
    PlanarChain {
        id: id.to_string(),
        seed,
        n,
        robot_toml: toml,
    }
}

/// The two declared planar families.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PlanarFamily {
    /// Chains the planar rule may be tuned on.
    Tuning,
    /// Chains the planar rule is judged on, never tuned on.
    Validation,
}

#[derive(Deserialize)]
struct Declarations {
    planar_tuning: crate::Declaration,
    planar_validation: crate::Declaration,
}

impl PlanarFamily {
    /// Parses a family name: `tuning` or `validation`.
    pub fn parse(name: &str) -> Result<PlanarFamily, String> {
        match name {
            "tuning" => Ok(PlanarFamily::Tuning),
            "validation" => Ok(PlanarFamily::Validation),
            other => Err(format!(
                "unknown planar family {other:?}: tuning or validation"
            )),
        }
    }

    /// This family's declaration in `families.toml`.
    pub fn declaration(self) -> crate::Declaration {
        let all: Declarations = toml::from_str(crate::DECLARATION).expect("families.toml is valid");
        match self {
            PlanarFamily::Tuning => all.planar_tuning,
            PlanarFamily::Validation => all.planar_validation,
        }
    }

    /// The family's chains.
    pub fn chains(self) -> Vec<PlanarChain> {
        let d = self.declaration();
        (0..d.count)
            .map(|k| {
                let id = format!("{}{:03}", d.id_prefix, k + 1);
                generate_planar_named(&id, d.first_seed + k)
            })
            .collect()
    }
}
