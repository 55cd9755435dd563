//! The robot description file: the plant's parameters (start values) as
//! TOML. `cargo xtask bundle --robot FILE.toml` reads one; the archive
//! carries it as `resources/robot.toml` with the model identifier added,
//! and the binary rebuilds its variable table from it at instantiation.

use flexjoint_dynamics::{Link, Robot, DEFAULT_COULOMB_VELOCITY};
use serde::{Deserialize, Serialize};

/// Name of the description inside the archive's `resources/`.
pub const RESOURCE_FILE: &str = "robot.toml";

/// One `[[link]]` table, in the contract's parameter names.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
#[allow(non_snake_case)]
pub struct LinkFile {
    pub m: f64,
    pub l: f64,
    pub lc: f64,
    pub I: f64,
    pub K: f64,
    pub J: f64,
    pub B: f64,
    pub Fv: f64,
    #[serde(default)]
    pub Fc: f64,
}

/// A robot file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RobotFile {
    /// The FMU's modelIdentifier (set by `cargo xtask bundle --name`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub model_identifier: Option<String>,
    /// One line saying what robot this is.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub description: Option<String>,
    pub g: f64,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub coulomb_velocity: Option<f64>,
    pub link: Vec<LinkFile>,
}

impl RobotFile {
    pub fn parse(text: &str) -> Result<RobotFile, String> {
        let f: RobotFile = toml::from_str(text).map_err(|e| e.to_string())?;
        if f.link.is_empty() {
            return Err("the robot file has no [[link]] table".into());
        }
        Ok(f)
    }

    pub fn to_toml(&self) -> String {
        toml::to_string(self).expect("a robot file is always serializable")
    }

    pub fn robot(&self) -> Robot {
        Robot {
            links: self
                .link
                .iter()
                .map(|l| Link {
                    m: l.m,
                    l: l.l,
                    lc: l.lc,
                    inertia: l.I,
                    k: l.K,
                    j: l.J,
                    b: l.B,
                    fv: l.Fv,
                    fc: l.Fc,
                })
                .collect(),
            g: self.g,
            coulomb_velocity: self.coulomb_velocity.unwrap_or(DEFAULT_COULOMB_VELOCITY),
        }
    }

    pub fn from_robot(robot: &Robot, model_identifier: &str, description: &str) -> RobotFile {
        RobotFile {
            model_identifier: Some(model_identifier.to_string()),
            description: Some(description.to_string()),
            g: robot.g,
            coulomb_velocity: Some(robot.coulomb_velocity),
            link: robot
                .links
                .iter()
                .map(|l| LinkFile {
                    m: l.m,
                    l: l.l,
                    lc: l.lc,
                    I: l.inertia,
                    K: l.k,
                    J: l.j,
                    B: l.b,
                    Fv: l.fv,
                    Fc: l.fc,
                })
                .collect(),
        }
    }
}
