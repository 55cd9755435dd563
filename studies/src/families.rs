//! The derived controllers on whole arm families, in process: each arm of
//! `arm_families` (or any robot file) with the `[defaults]` that
//! `cargo xtask bundle --robot` writes ([`flexjoint_control::RobotDesign`],
//! read back through the controller archive's own parameter table,
//! `fmu_controller::ControllerFile`), its plant ([`SpatialPlantBlock`], the
//! plant FMU's RK4 in sub-steps of `max_step`) and the `_Sensors` archive's
//! default sensors (2^18 counts, noise) in a master's order
//! ([`crate::cosim::run`]).

use crate::cosim::{run, Loop, Orchestration, PlantBlock, Run, SpatialPlantBlock};
use arm_families::{Arm, PlanarChain};
use flexjoint_control::{
    Controller, ControllerParams, DefaultValue, Defaults, NominalArm, RobotDesign,
};
use flexjoint_dynamics::spatial::{Payload, SpatialRobot};
use flexjoint_dynamics::Robot;
use flexjoint_dynamics::RobotFile;
use flexjoint_sensors::SensorParams;
use fmu_controller::ControllerFile;

/// Which derived controller.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// `ID_RnnDsc` (the singular-perturbation RNN-DSC by default).
    RnnDsc,
    /// `ID_Composite`.
    Composite,
}

impl Kind {
    /// The archive's `law` in `controller.toml`.
    pub fn law(self) -> &'static str {
        match self {
            Kind::RnnDsc => "rnn-dsc",
            Kind::Composite => "composite",
        }
    }

    pub fn label(self) -> &'static str {
        match self {
            Kind::RnnDsc => "RNN-DSC",
            Kind::Composite => "composite",
        }
    }
}

/// A robot as the plant runs it and as the rule sees it.
pub struct Subject {
    pub id: String,
    pub design: RobotDesign,
    pub plant: PlantKind,
    /// The controllers as a preset's (`RnnDscController2`,
    /// `CompositeController2`): the rule's gains and nominal model with the
    /// law's own built-in reference, not a robot-file build's.
    pub preset: bool,
}

/// The link side of a subject's plant.
#[derive(Clone)]
pub enum PlantKind {
    Planar(Robot),
    Spatial(SpatialRobot, Vec<f64>),
}

/// A spatial arm as a robot file gives it: the arm, its start angles `q0`
/// and its torque limits when every joint has one.
type SpatialFile = (SpatialRobot, Vec<f64>, Option<Vec<f64>>);

/// `(robot, q0, torque limits)` of a spatial robot file, checked by the plant's reader.
fn spatial_of(text: &str, urdf: &str) -> Result<SpatialFile, String> {
    let parsed = RobotFile::parse(text)?;
    let robot = parsed.spatial(urdf)?;
    robot.validate().map_err(|e| e.to_string())?;
    let u_max = parsed.joint.iter().map(|j| j.u_max).collect();
    Ok((robot, parsed.start_angles(), u_max))
}

impl Subject {
    /// A generated arm, as `cargo xtask bundle --robot` reads its files.
    pub fn of_arm(arm: &Arm) -> Result<Subject, String> {
        let (robot, q0, u_max) =
            spatial_of(&arm.robot_toml, &arm.urdf).map_err(|e| format!("{}: {e}", arm.id))?;
        Ok(Subject {
            id: arm.id.clone(),
            design: RobotDesign::spatial(&robot, &q0, u_max),
            plant: PlantKind::Spatial(robot, q0),
            preset: false,
        })
    }

    /// A robot file (planar or with its URDF beside it).
    pub fn of_file(path: &std::path::Path) -> Result<Subject, String> {
        let at = |e: String| format!("{}: {e}", path.display());
        let text = std::fs::read_to_string(path).map_err(|e| at(e.to_string()))?;
        let parsed = RobotFile::parse(&text).map_err(at)?;
        let id = path
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_default();
        if let Some(u) = &parsed.urdf {
            let urdf_path = path.parent().unwrap_or(std::path::Path::new(".")).join(u);
            let urdf = std::fs::read_to_string(&urdf_path).map_err(|e| at(e.to_string()))?;
            let (robot, q0, u_max) = spatial_of(&text, &urdf).map_err(at)?;
            Ok(Subject {
                id,
                design: RobotDesign::spatial(&robot, &q0, u_max),
                plant: PlantKind::Spatial(robot, q0),
                preset: false,
            })
        } else {
            Self::planar(id, &parsed).map_err(at)
        }
    }

    /// A generated planar chain, as `cargo xtask bundle --robot` reads its file.
    pub fn of_chain(chain: &PlanarChain) -> Result<Subject, String> {
        let at = |e: String| format!("{}: {e}", chain.id);
        let parsed = RobotFile::parse(&chain.robot_toml).map_err(at)?;
        Self::planar(chain.id.clone(), &parsed).map_err(at)
    }

    fn planar(id: String, parsed: &RobotFile) -> Result<Subject, String> {
        let robot = parsed.robot();
        robot.validate().map_err(|e| e.to_string())?;
        Ok(Subject {
            id,
            design: RobotDesign::planar(&robot),
            plant: PlantKind::Planar(robot),
            preset: false,
        })
    }

    pub fn n(&self) -> usize {
        self.design.joints.len()
    }

    /// The controller of `kind` as the subject's archive builds it: its
    /// `[defaults]` and its nominal arm, then `overrides` set as a user
    /// sets parameters ([`controller_params`]).
    pub fn controller(
        &self,
        kind: Kind,
        overrides: &[(String, DefaultValue)],
    ) -> Result<ControllerParams, String> {
        controller_params(
            kind,
            self.n(),
            &self.defaults(kind),
            Some(self.arm()),
            overrides,
        )
    }

    /// The nominal arm the subject's controllers carry (the robot file's
    /// links, as `cargo xtask bundle` puts the file into the archives).
    pub fn arm(&self) -> NominalArm {
        let robot = match &self.plant {
            PlantKind::Spatial(r, _) => r.clone(),
            PlantKind::Planar(r) => SpatialRobot::from_planar(r),
        };
        NominalArm::new(robot).expect("the subject's robot was checked")
    }

    /// The `[defaults]` the bundler writes into the archive of `kind`
    /// (a robot-file build's or, for [`Subject::preset`], the preset's).
    pub fn defaults(&self, kind: Kind) -> Defaults {
        match (kind, self.preset) {
            (Kind::RnnDsc, false) => self.design.rnn_dsc_defaults(),
            (Kind::Composite, false) => self.design.composite_defaults(),
            (Kind::RnnDsc, true) => self.design.preset_defaults(self.design.rnn_dsc_gains()),
            (Kind::Composite, true) => self.design.preset_defaults(self.design.composite_gains()),
        }
    }
}

/// The controller an archive with `defaults` and the nominal arm `arm`
/// builds (its parameter table applies them as at instantiation), then
/// `overrides` set as a user sets parameters.
pub fn controller_params(
    kind: Kind,
    n: usize,
    defaults: &Defaults,
    arm: Option<NominalArm>,
    overrides: &[(String, DefaultValue)],
) -> Result<ControllerParams, String> {
    let mut all = defaults.clone();
    let mut table = to_toml(&all);
    for (k, v) in overrides {
        all.retain(|(name, _)| name != k);
        table.insert(k.clone(), value_toml(v, n));
    }
    let file = ControllerFile {
        model_identifier: "Study".into(),
        law: kind.law().into(),
        n,
        robot: None,
        defaults: Some(table),
    };
    file.settings(arm).map(|(_, _, s)| s)
}

fn value_toml(v: &DefaultValue, n: usize) -> toml::Value {
    let floats = |x: &[f64]| toml::Value::Array(x.iter().map(|x| (*x).into()).collect());
    match v {
        DefaultValue::Real(x) => toml::Value::Float(*x),
        DefaultValue::PerJoint(x) if x.len() == 1 && n > 1 => floats(&vec![x[0]; n]),
        DefaultValue::PerJoint(x) => floats(x),
        DefaultValue::Bool(b) => toml::Value::Boolean(*b),
        DefaultValue::Integer(i) => toml::Value::Integer(*i),
    }
}

/// `[defaults]` as the archive's TOML.
pub fn to_toml(d: &Defaults) -> toml::Table {
    d.iter()
        .map(|(k, v)| (k.to_string(), value_toml(v, 0)))
        .collect()
}

/// What is changed in the plant the controller does not know of.
#[derive(Debug, Clone, Default)]
pub struct Unknown {
    /// A point mass at the flange (kg; spatial arms: at the payload point
    /// the robot file's `[payload]` would use, `flange`).
    pub payload: f64,
    /// Where the payload goes, in the last link's frame.
    pub flange: [f64; 3],
    /// Coulomb friction per joint (N m); `None`: the file's.
    pub coulomb: Option<Vec<f64>>,
}

/// How the family is run.
#[derive(Debug, Clone)]
pub struct Scenario {
    pub h: f64,
    pub t_end: f64,
    pub order: Orchestration,
    /// The sensors (`None`: the plant's states directly).
    pub sensors: bool,
    /// Whether the sensors' `t_meas` is wired to the controller.
    pub stamp: bool,
    pub unknown: Unknown,
}

impl Scenario {
    /// The acceptance run: h = 1e-3, 10 s, behind the default sensors.
    pub fn acceptance(order: Orchestration) -> Scenario {
        Scenario {
            h: 1e-3,
            t_end: 10.0,
            order,
            sensors: true,
            stamp: true,
            unknown: Unknown::default(),
        }
    }
}

/// One closed-loop result.
#[derive(Debug, Clone)]
pub struct Outcome {
    pub run: Run,
    /// The torque limit in force per joint.
    pub u_max: Vec<f64>,
}

/// The steady-state window of the acceptance (s).
pub const STEADY: (f64, f64) = (2.0, 10.0);

impl Outcome {
    /// Whether the run went to its end.
    pub fn completed(&self) -> bool {
        self.run.stopped.is_none()
    }

    /// The worst joint's MSE over [`STEADY`] (INF if the run stopped).
    pub fn worst_mse(&self) -> f64 {
        if self.completed() {
            self.run.worst_mse(STEADY.0, STEADY.1)
        } else {
            f64::INFINITY
        }
    }

    /// MSE per joint over [`STEADY`].
    pub fn mse(&self) -> Vec<f64> {
        (0..self.run.n)
            .map(|i| self.run.mse(i, STEADY.0, STEADY.1))
            .collect()
    }

    /// max over the run of |u_i| / u_max_i (<= 1: within the limit).
    pub fn u_ratio(&self) -> f64 {
        let n = self.run.n;
        self.run
            .u
            .chunks(n)
            .flat_map(|u| u.iter().zip(&self.u_max).map(|(u, m)| u.abs() / m))
            .fold(0.0, f64::max)
    }

    /// The largest |u| per joint.
    pub fn max_u(&self) -> Vec<f64> {
        let n = self.run.n;
        let mut m = vec![0.0f64; n];
        for u in self.run.u.chunks(n) {
            for (m, u) in m.iter_mut().zip(u) {
                *m = m.max(u.abs());
            }
        }
        m
    }
}

/// Runs `kind` with `params` on the subject's plant (changed by `unknown`).
pub fn run_subject(s: &Subject, params: ControllerParams, sc: &Scenario) -> Outcome {
    let n = s.n();
    let u_max = params.u_max.clone();
    let mut ctl = Controller::new(params, 0.0).expect("derived parameters build");
    let spec = Loop {
        sensors: sc.sensors.then(|| SensorParams::reference(n)),
        stamp: sc.stamp,
        order: sc.order,
        h: sc.h,
        t_end: sc.t_end,
    };
    let run = match &s.plant {
        PlantKind::Spatial(robot, q0) => {
            let mut robot = robot.clone();
            if sc.unknown.payload > 0.0 {
                robot.payload = Payload {
                    m: robot.payload.m + sc.unknown.payload,
                    com: sc.unknown.flange,
                };
            }
            if let Some(fc) = &sc.unknown.coulomb {
                for (d, &f) in robot.drives.iter_mut().zip(fc.iter().cycle()) {
                    d.fc = f;
                }
                robot.coulomb_velocity = arm_families::COULOMB_VELOCITY;
            }
            let mut p = SpatialPlantBlock::new(robot, q0);
            run(&mut p, &mut ctl, &spec, |_, _| {})
        }
        PlantKind::Planar(robot) => {
            let mut robot = robot.clone();
            if let Some(fc) = &sc.unknown.coulomb {
                for (l, &f) in robot.links.iter_mut().zip(fc.iter().cycle()) {
                    l.fc = f;
                }
                robot.coulomb_velocity = arm_families::COULOMB_VELOCITY;
            }
            if sc.unknown.payload > 0.0 {
                let last = robot.links.last_mut().expect("a joint");
                // A point mass at the tip: the centre of mass and the inertia
                // about the centre move.
                let (m0, m1) = (last.m, sc.unknown.payload);
                let c = (m0 * last.lc + m1 * last.l) / (m0 + m1);
                last.inertia += m0 * (last.lc - c).powi(2) + m1 * (last.l - c).powi(2);
                last.m = m0 + m1;
                last.lc = c;
            }
            let mut p = PlantBlock::new(robot);
            run(&mut p, &mut ctl, &spec, |_, _| {})
        }
    };
    Outcome { run, u_max }
}

/// Coulomb friction of FlexJointArm7's joints in the friction scenario (N m;
/// its robot file has `Fc = 0`): half the swing `A/2` of the sigmoid
/// friction Gaz et al. identify on the Franka Emika Panda (`phi_1` =
/// 0.546, 0.872, 0.641, 1.279, 0.839, 0.303, 0.565 N m; "Dynamic
/// Identification of the Franka Emika Panda Robot With Retrieval of
/// Feasible Parameters Using Penalty-Based Optimization", IEEE RA-L 4(4),
/// 2019), smoothed over `arm_families::COULOMB_VELOCITY`.
pub const FLEXJOINTARM7_COULOMB: [f64; 7] = [0.273, 0.436, 0.320, 0.640, 0.420, 0.152, 0.282];

impl Subject {
    /// Coulomb friction per joint of the friction scenario for a robot
    /// file: the file's own `Fc`, FlexJointArm7's published values
    /// ([`FLEXJOINTARM7_COULOMB`]) where every `Fc` is 0 on a 7-joint arm.
    pub fn file_coulomb(&self) -> Vec<f64> {
        let own: Vec<f64> = match &self.plant {
            PlantKind::Planar(r) => r.links.iter().map(|l| l.fc).collect(),
            PlantKind::Spatial(r, _) => r.drives.iter().map(|d| d.fc).collect(),
        };
        if own.len() == 7 && own.iter().all(|f| *f == 0.0) {
            FLEXJOINTARM7_COULOMB.to_vec()
        } else {
            own
        }
    }
}

/// The flange point of an arm: the `[payload]` com its robot file would get.
pub fn flange_of(arm: &Arm) -> [f64; 3] {
    let with = arm_families::generate_named(&arm.id, arm.seed, 1.0);
    let file = RobotFile::parse(&with.robot_toml).expect("generated files parse");
    file.payload.expect("a payload").com
}
