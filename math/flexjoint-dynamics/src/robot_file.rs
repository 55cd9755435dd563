//! The robot file: a robot's parameters (the plant's start values) as TOML,
//! read by the plant FMU, `cargo xtask bundle --robot FILE.toml`, the studies
//! and the arm families.
//!
//! A planar chain lists `[[link]]` tables (a [`Link`] each, in the FMU's
//! parameter names). A spatial arm says `urdf = "arm.urdf"` (relative to the
//! TOML) and lists one `[[joint]]` table per movable joint of the URDF, in
//! chain order; its kinematics and inertias come from the URDF
//! ([`arm_from_urdf`]).

use crate::spatial::{arm_from_urdf, Drive, Payload, SpatialRobot};
use crate::{Link, Robot, DEFAULT_COULOMB_VELOCITY};
use serde::{Deserialize, Serialize};

/// One `[[joint]]` table of a spatial arm: the drive of a movable joint.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
#[allow(non_snake_case)]
pub struct JointFile {
    pub K: f64,
    pub J: f64,
    pub B: f64,
    pub Fv: f64,
    #[serde(default)]
    pub Fc: f64,
    /// Torque limit of the derived controllers (N m); the file's own use.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub u_max: Option<f64>,
    /// Start angle (rad) of the link and motor, and the centre of the
    /// derived controllers' reference; 0 if absent.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub q0: Option<f64>,
}

/// The `[payload]` table: a point mass on the last link.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PayloadFile {
    pub m: f64,
    /// Position in the last link's frame (m).
    pub com: [f64; 3],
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
    /// The planar chain's links.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub link: Vec<Link>,
    /// A spatial arm's URDF, relative to this file.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub urdf: Option<String>,
    /// A spatial arm's joint drives, one per movable URDF joint.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub joint: Vec<JointFile>,
    /// A spatial arm's tool payload.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub payload: Option<PayloadFile>,
}

impl RobotFile {
    /// Reads a robot file: a planar chain or a spatial arm, not both.
    pub fn parse(text: &str) -> Result<RobotFile, String> {
        let f: RobotFile = toml::from_str(text).map_err(|e| e.to_string())?;
        for (what, k) in [("[[link]]", f.link.len()), ("[[joint]]", f.joint.len())] {
            if k > flexjoint_error::MAX_JOINTS {
                return Err(format!(
                    "the robot file has {k} {what} tables; at most {} joints are supported",
                    flexjoint_error::MAX_JOINTS
                ));
            }
        }
        match &f.urdf {
            None if f.link.is_empty() => {
                Err("the robot file has no [[link]] table (and no urdf = \"...\")".into())
            }
            None if !f.joint.is_empty() || f.payload.is_some() => Err(
                "[[joint]] and [payload] belong to a spatial arm (urdf = \"...\"); a planar chain lists [[link]] tables".into(),
            ),
            Some(_) if !f.link.is_empty() => Err(
                "a robot file with urdf = \"...\" takes its links from the URDF: no [[link]] tables".into(),
            ),
            Some(_) if f.joint.is_empty() => {
                Err("a robot file with urdf = \"...\" needs one [[joint]] table per movable joint".into())
            }
            _ => Ok(f),
        }
    }

    /// Whether this file describes a spatial (URDF) arm.
    pub fn is_spatial(&self) -> bool {
        self.urdf.is_some()
    }

    /// The spatial arm of this file with its URDF's text: kinematics and
    /// inertias from the URDF, drives from the `[[joint]]` tables.
    pub fn spatial(&self, urdf_text: &str) -> Result<SpatialRobot, String> {
        let name = self.urdf.as_deref().unwrap_or("the URDF");
        let arm = arm_from_urdf(urdf_text).map_err(|e| format!("{name}: {e}"))?;
        if arm.joints.len() != self.joint.len() {
            let names: Vec<&str> = arm.joints.iter().map(|j| j.name.as_str()).collect();
            return Err(format!(
                "{name} has {} movable joints ({}) but the robot file lists {} [[joint]] tables",
                arm.joints.len(),
                names.join(", "),
                self.joint.len()
            ));
        }
        Ok(SpatialRobot {
            joints: arm.joints,
            links: arm.links,
            drives: self
                .joint
                .iter()
                .map(|j| Drive {
                    k: j.K,
                    j: j.J,
                    b: j.B,
                    fv: j.Fv,
                    fc: j.Fc,
                })
                .collect(),
            payload: self
                .payload
                .as_ref()
                .map(|p| Payload { m: p.m, com: p.com })
                .unwrap_or_default(),
            g: self.g,
            coulomb_velocity: self.coulomb_velocity.unwrap_or(DEFAULT_COULOMB_VELOCITY),
        })
    }

    /// The robot of this file as a spatial chain: the URDF arm
    /// ([`RobotFile::spatial`], with the URDF's text) or the planar chain
    /// placed in space ([`SpatialRobot::from_planar`]); checked as the plant
    /// checks it, the error naming the variable.
    pub fn spatial_chain(&self, urdf_text: Option<&str>) -> Result<SpatialRobot, String> {
        let robot = match (self.is_spatial(), urdf_text) {
            (true, Some(text)) => self.spatial(text)?,
            (true, None) => return Err("the URDF the file names was not given".into()),
            (false, _) => SpatialRobot::from_planar(&self.robot()),
        };
        robot.validate().map_err(|e| e.to_string())?;
        Ok(robot)
    }

    /// Start angles of the joints (the `q0` of each `[[joint]]`, else 0).
    pub fn start_angles(&self) -> Vec<f64> {
        if self.is_spatial() {
            self.joint.iter().map(|j| j.q0.unwrap_or(0.0)).collect()
        } else {
            vec![0.0; self.link.len()]
        }
    }

    /// The file as TOML.
    pub fn to_toml(&self) -> String {
        toml::to_string(self).expect("a robot file is always serializable")
    }

    /// The planar chain of this file.
    pub fn robot(&self) -> Robot {
        Robot {
            links: self.link.clone(),
            g: self.g,
            coulomb_velocity: self.coulomb_velocity.unwrap_or(DEFAULT_COULOMB_VELOCITY),
        }
    }

    /// The file of a planar chain, with the archive's model identifier and description.
    pub fn from_robot(robot: &Robot, model_identifier: &str, description: &str) -> RobotFile {
        RobotFile {
            model_identifier: Some(model_identifier.to_string()),
            description: Some(description.to_string()),
            g: robot.g,
            coulomb_velocity: Some(robot.coulomb_velocity),
            urdf: None,
            joint: Vec::new(),
            payload: None,
            link: robot.links.clone(),
        }
    }
}
