//! Controller defaults designed from a robot's nominal per-joint model.
//!
//! A robot gives each joint a [`JointModel`] ([`JointModel::of_robot`]): the
//! link side at rest ([`JointNominals`]) and the joint's drive (K, J, B, Fv).
//! The rules below turn it into the RNN-DSC's `K_nom` and `gain_s2`, the
//! singular-perturbation RNN-DSC's `sp_*` gains (spatial arms' archives) and the
//! composite baseline's nominal model and gains; the paper's single link is
//! the fixed point (`K_nom = K = 100`, `gain_s2 = 1`, `omega_n = 9.95`, `K_v = 19.9`).

use flexjoint_dynamics::spatial::{Drive, SpatialRobot};
use flexjoint_dynamics::{JointNominals, Robot};

use crate::hinf::HInfinityTerm;
use crate::SlowModel;

/// The smallest `sp.k2` of the rule as a fraction of `w_s`, where the
/// H-infinity term alone gives the z2 loop more than its designed gain
/// ([`Rule::sp_k2`]).
pub const K2_FLOOR: f64 = 0.1;

/// The composite's slow-loop frequency as a fraction of each joint's elastic
/// mode on a planar chain: the single link's tuning (`omega_n = 9.95` at
/// `w_e = 33.2 rad/s`).
pub const PLANAR_SLOW_BANDWIDTH: f64 = 0.3;

/// The same on a spatial arm. The decentralized law sees the arm's coupling
/// as a disturbance: on FlexJointArm7 at `0.3 w_e` the loop saturates `u_max`
/// and keeps errors up to 0.45 rad (MSE 2.2e-2 holding the start pose); at
/// `0.15 w_e` it tracks the 0.5 rad reference with MSE 8.8e-5 over 5 s
/// (docs/robots.md).
pub const SPATIAL_SLOW_BANDWIDTH: f64 = 0.15;

/// One joint as a per-joint controller design sees it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JointModel {
    /// `M_ii(0)`: link-side inertia with the other joints locked (kg m^2).
    pub m_diag: f64,
    /// `1 / (M(0)^-1)_ii`: link-side inertia with the other joints free (kg m^2).
    pub m_eff: f64,
    /// Gravity stiffness `dG_i/dq_i` at rest (N m/rad).
    pub mgl: f64,
    /// Joint stiffness K (N m/rad).
    pub k: f64,
    /// Motor inertia J (kg m^2).
    pub j: f64,
    /// Motor-side viscous damping B (N m s/rad).
    pub b: f64,
    /// Link-side viscous friction Fv (N m s/rad).
    pub fv: f64,
    /// The composite's slow-loop frequency as a fraction of the elastic mode
    /// ([`PLANAR_SLOW_BANDWIDTH`], [`SPATIAL_SLOW_BANDWIDTH`]).
    pub slow_bandwidth: f64,
}

impl JointModel {
    /// Every joint of `robot` (validated): the dynamics crate's nominal
    /// quantities at rest and the link's drive parameters.
    pub fn of_robot(robot: &Robot) -> Vec<JointModel> {
        Self::of_nominals(&JointNominals::at_rest(robot), robot)
    }

    /// The joints of `robot` with its nominal quantities `nom` already computed.
    pub fn of_nominals(nom: &JointNominals, robot: &Robot) -> Vec<JointModel> {
        let drives = robot.links.iter().map(|l| (l.k, l.j, l.b, l.fv));
        Self::of_parts(nom, drives, PLANAR_SLOW_BANDWIDTH)
    }

    /// Every joint of a validated spatial arm, its link side at a configuration
    /// ([`JointNominals::spatial_at`]).
    pub fn of_spatial(nom: &JointNominals, robot: &SpatialRobot) -> Vec<JointModel> {
        let drives = robot.drives.iter().map(|d: &Drive| (d.k, d.j, d.b, d.fv));
        Self::of_parts(nom, drives, SPATIAL_SLOW_BANDWIDTH)
    }

    fn of_parts(
        nom: &JointNominals,
        drives: impl Iterator<Item = (f64, f64, f64, f64)>,
        slow_bandwidth: f64,
    ) -> Vec<JointModel> {
        drives
            .enumerate()
            .map(|(i, (k, j, b, fv))| JointModel {
                m_diag: nom.m_diag[i],
                m_eff: nom.m_eff[i],
                mgl: nom.mgl[i],
                k,
                j,
                b,
                fv,
                slow_bandwidth,
            })
            .collect()
    }

    /// `K_nom = min(K, sqrt(10 J K / m_eff))`: the loop gains `G1 = K / (m_eff K_nom)`
    /// (s2) and `G2 = K_nom / J` (s4) in the paper robot's ratio `G2 / G1 = 10`,
    /// never above the joint's K.
    pub fn k_nom(&self) -> f64 {
        (10.0 * self.j * self.k / self.m_eff).sqrt().min(self.k)
    }

    /// `gain_s2` for `k_nom`: where the cap at K leaves `G2 / G1 < 10`, the s2
    /// gain is lowered to `min(1, G2 / (10 G1)) = min(1, K m_eff / (10 J))`
    /// (then `K_nom = K`), which keeps `c4 G2 / (c2 G1)` at 10; else 1.
    pub fn gain_s2(&self, k_nom: f64) -> f64 {
        if k_nom < self.k {
            1.0
        } else {
            (self.k * self.m_eff / (10.0 * self.j)).min(1.0)
        }
    }

    /// `h c G2 = h c K_nom / J`: the RNN-DSC's s4 loop (gain `c G2`) sampled every
    /// `h`, for the H-infinity gain `c`. At 2 a sampled first-order loop is at its
    /// stability limit; the paper's robot has 0.13 (h = 1e-4, c = 13). On
    /// FlexJointArm7 the rule of [`JointModel::k_nom`] gives 2.4, 2.7, 5.5 on
    /// joints 5-7, and the linearised closed loop there is unstable (spectral
    /// radius 1.40, 1.69, 4.54; studies/src/bin/arm7.rs, docs/robots.md).
    pub fn sampled_motor_loop(&self, k_nom: f64, c: f64, h: f64) -> f64 {
        h * c * k_nom / self.j
    }

    /// Frequency of the joint's elastic mode, `w_e = sqrt(K (1/M_ii(0) + 1/J))` (rad/s).
    pub fn elastic_frequency(&self) -> f64 {
        (self.k * (1.0 / self.m_diag + 1.0 / self.j)).sqrt()
    }

    /// The composite's slow-model inertia `M_ii(0) + J`.
    pub fn composite_inertia(&self) -> f64 {
        self.m_diag + self.j
    }

    /// The composite's slow-model damping `Fv + B`.
    pub fn composite_damping(&self) -> f64 {
        self.fv + self.b
    }

    /// The slow model of `joints` (the composite's and the singular-perturbation
    /// RNN-DSC's): inertia `M_ii(0) + J`, `Mgl`, damping `Fv + B` per joint.
    pub fn slow_model(joints: &[JointModel]) -> SlowModel {
        SlowModel {
            inertia: joints.iter().map(JointModel::composite_inertia).collect(),
            mgl: joints.iter().map(|j| j.mgl).collect(),
            damping: joints.iter().map(JointModel::composite_damping).collect(),
        }
    }

    /// The composite's slow-loop frequency, the elastic mode scaled:
    /// `omega_n = slow_bandwidth w_e` (0.3 w_e on a planar chain).
    pub fn composite_omega_n(&self) -> f64 {
        self.slow_bandwidth * self.elastic_frequency()
    }

    /// The composite's fast-loop gain `K_v = 0.6 J w_e`.
    pub fn composite_k_v(&self) -> f64 {
        0.6 * self.j * self.elastic_frequency()
    }

    /// The singular-perturbation RNN-DSC's slow-loop frequency `w_s`: the
    /// composite's, `slow_bandwidth w_e` (0.15 w_e on a spatial arm).
    pub fn sp_slow_frequency(&self) -> f64 {
        self.composite_omega_n()
    }

    /// `sp_k1 = w_s`.
    pub fn sp_k1(&self) -> f64 {
        self.sp_slow_frequency()
    }

    /// `sp_k2 = 0.8 w_s`: the law's own single-link tuning; the design rule's
    /// [`Rule::sp_k2`] counts a share of the H-infinity gain in it on a
    /// planar chain.
    pub fn sp_k2(&self) -> f64 {
        0.8 * self.sp_slow_frequency()
    }

    /// `sp_K_v = 1.2 J w_e` (twice the composite's fast gain).
    pub fn sp_k_v(&self) -> f64 {
        2.0 * self.composite_k_v()
    }

    /// `sp_K_i = 0.3 w_s^3`.
    pub fn sp_k_i(&self) -> f64 {
        0.3 * self.sp_slow_frequency().powi(3)
    }

    /// `sp_velocity_filter = 10 max_i w_s,i` over the joints (one value for the law).
    pub fn sp_velocity_filter(joints: &[JointModel]) -> f64 {
        10.0 * joints
            .iter()
            .map(JointModel::sp_slow_frequency)
            .fold(0.0, f64::max)
    }
}

/// The kind of chain a design is for: the law's view of gravity and the
/// slow bandwidth differ ([`PLANAR_SLOW_BANDWIDTH`], [`SPATIAL_SLOW_BANDWIDTH`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RobotClass {
    /// A planar chain in a vertical plane (`[[link]]` robot files).
    Planar,
    /// A spatial arm from URDF.
    Spatial,
}

/// A start value of a controller parameter, by the archive's parameter name.
#[derive(Debug, Clone, PartialEq)]
pub enum DefaultValue {
    Real(f64),
    PerJoint(Vec<f64>),
    Bool(bool),
    Integer(i64),
}

/// A controller's `[defaults]`: parameter names and values, in the order set.
pub type Defaults = Vec<(&'static str, DefaultValue)>;

/// Everything the design rule reads of a robot: its joints' nominal models,
/// the start pose (the reference's centre) and the drives' torque limits.
#[derive(Debug, Clone, PartialEq)]
pub struct RobotDesign {
    pub class: RobotClass,
    pub joints: Vec<JointModel>,
    /// Start angles (rad), the centre of the built-in reference; zeros for a
    /// planar chain.
    pub q0: Vec<f64>,
    /// The file's torque limit per joint, when every joint has one.
    pub u_max: Option<Vec<f64>>,
    /// The rule's constants.
    pub rule: Rule,
    /// The joints along the built-in reference's path.
    pub path: Vec<PathRange>,
}

/// What a joint meets along the built-in reference's path `q0 + s`,
/// `|s| <= ref_amplitude` (every joint moves by the same sine).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PathRange {
    /// The smallest and largest `M_ii(q)` (kg m^2).
    pub m_diag: (f64, f64),
    /// The largest `|G_i(q)|`, the gravity torque the joint holds (N m).
    pub gravity: f64,
    /// The smallest slow inertia the joint sees with the other joints free,
    /// `1 / ((M(q) + diag J)^-1)_ii` (kg m^2): the rigid arm with its motors.
    pub slow_free: f64,
}

/// Points of the reference's path the survey evaluates.
const PATH_POINTS: usize = 21;

/// The survey of the path `q0 + s`, `|s| <= amplitude`, from the mass matrix
/// and gravity torque functions of a robot.
fn survey(
    q0: &[f64],
    j: &[f64],
    amplitude: f64,
    mass: impl Fn(&[f64]) -> nalgebra::DMatrix<f64>,
    gravity: impl Fn(&[f64]) -> nalgebra::DVector<f64>,
) -> Vec<PathRange> {
    let n = q0.len();
    let mut r = vec![
        PathRange {
            m_diag: (f64::INFINITY, 0.0),
            gravity: 0.0,
            slow_free: f64::INFINITY,
        };
        n
    ];
    for k in 0..PATH_POINTS {
        let s = amplitude * (2.0 * k as f64 / (PATH_POINTS - 1) as f64 - 1.0);
        let q: Vec<f64> = q0.iter().map(|q| q + s).collect();
        let m = mass(&q);
        let g = gravity(&q);
        let mut slow = m.clone();
        for (i, j) in j.iter().enumerate() {
            slow[(i, i)] += j;
        }
        let inv = slow
            .cholesky()
            .expect("M(q) + J is positive definite")
            .inverse();
        for (i, p) in r.iter_mut().enumerate() {
            p.m_diag = (p.m_diag.0.min(m[(i, i)]), p.m_diag.1.max(m[(i, i)]));
            p.gravity = p.gravity.max(g[i].abs());
            p.slow_free = p.slow_free.min(1.0 / inv[(i, i)]);
        }
    }
    r
}

/// The region the rule was validated on (the arm families' range, with
/// [`RobotDesign::findings`]'s checks).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ValidatedRegion {
    /// `h w_e`: the elastic mode per design step.
    pub elastic_step: f64,
    /// `M_ii / (1 / (M^-1)_ii)` at the start pose.
    pub coupling: f64,
    /// The largest ratio of `M_ii + J` along the reference's path.
    pub inertia_swing: f64,
    /// The share of `u_max` the gravity torque may take along the path.
    pub gravity_share: f64,
    /// The smallest slow-loop frequency `w_s` (rad/s): 36.4 rad/s on the
    /// families, 27.4 on FlexJointArm7 (within the acceptance's bounds);
    /// the planar presets' 6.6-10.8 rad/s track 10-30x worse.
    pub slow_frequency: f64,
}

/// The validated region.
pub const VALIDATED: ValidatedRegion = ValidatedRegion {
    elastic_step: 3.0,
    coupling: 80.0,
    inertia_swing: 3.0,
    gravity_share: 0.9,
    slow_frequency: 25.0,
};

/// How serious a finding of [`RobotDesign::findings`] is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Severity {
    /// The derived controllers cannot do it: the build is refused.
    Refuse,
    /// Outside the region the rule was validated on: the build says so.
    Warn,
}

/// A quantity of the derived design outside the region the rule holds on.
#[derive(Debug, Clone, PartialEq)]
pub struct Finding {
    pub severity: Severity,
    /// The joint (0-based), `None` for the robot as a whole.
    pub joint: Option<usize>,
    /// What, with the value and the bound.
    pub message: String,
}

impl std::fmt::Display for Finding {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self.joint {
            Some(i) => write!(f, "joint {}: {}", i + 1, self.message),
            None => write!(f, "{}", self.message),
        }
    }
}

/// Amplitude of the built-in reference of a robot-file build, on every
/// joint (rad).
pub const ROBOT_REF_AMPLITUDE: f64 = 0.5;

/// Amplitude of a preset's (and a planar chain's survey) built-in reference,
/// the controllers' default `ref_amplitude` (rad).
pub const PRESET_REF_AMPLITUDE: f64 = 1.0;

/// `sp_Gamma` of a spatial arm's RnnDsc: the network adapts. Chosen on the
/// tuning family: against `sp.Gamma = 0` the worst joint's steady MSE is
/// lower on 30 of its 40 arms (95th percentile 6.0e-7 against 6.8e-7,
/// largest 1.8e-6 against 2.6e-6) and with a 2 kg payload it does not know
/// on 22 (95th percentile 5.3e-6 against 9.4e-6; docs/robots.md).
pub const SPATIAL_SP_GAMMA: f64 = 20.0;

/// The composite's integral ratio on a spatial arm, `K_i = 0.15 w_s^3`.
/// Chosen on the tuning family among 0.1, 0.15, 0.2 and 0.3 (the arms within
/// the acceptance's bound summed over its eight scenarios, nominal, 2 kg
/// unknown, 2 kg in the file and Coulomb in both orders, then the fewest
/// lost): with a 2 kg payload it does not know the composite stays within
/// 1e-4 on 40 of 40 arms in both orders (0.3: 37 and 37, largest 5.6e-3 and
/// 7.0e-3), at a nominal median of 8.5e-9 against 6.2e-9 (docs/robots.md).
pub const SPATIAL_COMPOSITE_INTEGRAL_RATIO: f64 = 0.15;

/// The composite's integral ratio on a planar chain, `K_i = 0.3 w_s^3` (the
/// single link's tuning), kept on the planar tuning family (`PlanT001` ..
/// `PlanT024`, arm_families::PlanarFamily) with the fast damping ratio 0.3:
/// by the chains within the acceptance's bound (1e-4, x3 with a payload;
/// torque ripple at most 0.5 N m) summed over nominal in both orders, 0.5 kg
/// unknown and Coulomb unknown, then the fewest lost, 0.15 gives 48 against
/// 51. The family's best, 0.15 with the fast damping 0.45 (56, none lost,
/// where 0.3 / 0.3 loses 14 of 96 runs), is not taken: on the two-link
/// preset it puts the torque ripple at 0.59 N m, above the acceptance's 0.5
/// (and its sampled fast loop at a 50 ms step at `h K_v / J = 2.9`, past the
/// stability limit 2, which the composite's step domain now refuses;
/// docs/robots.md).
pub const PLANAR_COMPOSITE_INTEGRAL_RATIO: f64 = 0.3;

/// How much of the H-infinity gain the RNN-DSC's second surface counts on a
/// planar chain ([`Rule::surface_hinf`]). At the planar slow bandwidth
/// (`w_s = 0.3 w_e`) the z2 loop's gain beyond the designed `M 0.8 w_s`
/// takes damping from the elastic mode (the two-link preset's first joint,
/// linearised with the law: the elastic mode decays at 1.6 /s with `k2 =
/// 0.8 w_s` beside `c = 13`). Chosen on the planar tuning family among 0,
/// 0.35, 0.5, 0.75 and 1 (chains within the bound, 1e-5, x3 with 0.5 kg
/// unknown, torque ripple at most 0.5 N m, summed over nominal in both
/// orders, 0.5 kg unknown and Coulomb unknown; then the fewest lost): 45
/// and none lost at 0.5, against 35 and 3 lost at 0, 44 at 0.35, 41 at 1.
pub const PLANAR_SURFACE_HINF: f64 = 0.5;

/// The same on a spatial arm: 0 (`k2 = 0.8 w_s` beside the H-infinity
/// term). On the tuning family with a 2 kg payload it does not know, 0.5
/// loses one arm in either order and 1 loses 4 (Gauss-Seidel), where 0
/// keeps 38 of 40 within the bound and loses none.
pub const SPATIAL_SURFACE_HINF: f64 = 0.0;

/// `sp_Gamma` of a planar chain of two or more joints' RnnDsc: the network
/// does not adapt (a single link keeps the law's 20). Chosen on the planar
/// tuning family: with `sp.Gamma = 20` the four scenarios' count within the
/// MSE bound falls from 47 to 34 and 3 runs are lost, and it is lower at
/// every other surface share and slow bandwidth tried (docs/robots.md).
pub const PLANAR_SP_GAMMA: f64 = 0.0;

/// The design rule's constants: how each joint's gains follow from its
/// elastic mode, the step and the sensors (docs/robots.md, "The design
/// rule", gives the evidence for each value).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rule {
    /// The communication step the gains are designed for (s); the laws'
    /// step domains refuse steps the gains do not hold at.
    pub design_step: f64,
    /// The slow loop's frequency as a fraction of the joint's elastic mode,
    /// `w_s <= slow_fraction w_e` (singular-perturbation separation).
    pub slow_fraction: f64,
    /// The slow loop's frequency per step, `w_s <= slow_per_step / design_step`.
    pub slow_per_step: f64,
    /// The fast term's damping ratio of the elastic mode, `K_v = 2 zeta J w_e`
    /// (the singular-perturbation RNN-DSC's).
    pub fast_damping: f64,
    /// The composite's fast damping ratio (its own tuning, `K_v = 0.6 J w_e`).
    pub composite_fast_damping: f64,
    /// The sampled fast loop's largest gain `h K_v / J`.
    pub fast_loop_gain: f64,
    /// The RNN-DSC's velocity low-pass as a multiple of the fastest `w_s`:
    /// 10, chosen on the tuning family against 20 and 30 (the largest worst
    /// joint's MSE over the family, Gauss-Seidel: nominal 1.8e-6 against
    /// 2.1e-5 and 1.0e-4; 2 kg in the file 9.5e-7 against 4.4e-5 and
    /// 1.7e-4; 2 kg unknown, 95th percentile 5.3e-6 against 1.8e-5 and
    /// 1.8e-5; Jacobi, nominal: within 1e-5 on 38, 38 and 39 of 40 arms).
    pub velocity_filter_ratio: f64,
    /// The RNN-DSC's integral gain `K_i = integral_ratio w_s^3`.
    pub integral_ratio: f64,
    /// The composite's integral gain `K_i = composite_integral_ratio w_s^3`.
    pub composite_integral_ratio: f64,
    /// The RNN-DSC's network adaptation gain `sp.Gamma` (0: off).
    pub network_gamma: f64,
    /// Where between `M_ii(q0)` (0) and its smallest along the reference's
    /// path (1) the design takes the link inertia (geometric interpolation).
    pub path_inertia: f64,
    /// Where between `M_ii + J` (0) and the smallest slow inertia with the
    /// other joints free along the path (1) the design takes the slow inertia.
    pub coupled_inertia: f64,
    /// How much of the H-infinity term's gain `c` the second surface's gain
    /// counts: `M k2 + surface_hinf c = M 0.8 w_s` (1: the term is part of the
    /// designed z2 loop; 0: `k2 = 0.8 w_s` beside it), `k2` at least
    /// [`K2_FLOOR`] `w_s`.
    pub surface_hinf: f64,
}

impl Rule {
    /// The rule for a class of robot.
    pub fn of_class(class: RobotClass) -> Rule {
        Rule {
            design_step: 1e-3,
            slow_fraction: match class {
                RobotClass::Planar => PLANAR_SLOW_BANDWIDTH,
                RobotClass::Spatial => SPATIAL_SLOW_BANDWIDTH,
            },
            slow_per_step: 0.1,
            fast_damping: 0.6,
            composite_fast_damping: 0.3,
            fast_loop_gain: 0.25,
            velocity_filter_ratio: 10.0,
            integral_ratio: 0.3,
            composite_integral_ratio: match class {
                RobotClass::Planar => PLANAR_COMPOSITE_INTEGRAL_RATIO,
                RobotClass::Spatial => SPATIAL_COMPOSITE_INTEGRAL_RATIO,
            },
            network_gamma: match class {
                RobotClass::Planar => PLANAR_SP_GAMMA,
                RobotClass::Spatial => SPATIAL_SP_GAMMA,
            },
            path_inertia: 1.0,
            coupled_inertia: 0.5,
            surface_hinf: match class {
                RobotClass::Planar => PLANAR_SURFACE_HINF,
                RobotClass::Spatial => SPATIAL_SURFACE_HINF,
            },
        }
    }

    /// Sets the constant `name` (the field's name), for studies of the rule.
    pub fn set(&mut self, name: &str, v: f64) -> Result<(), String> {
        let f = match name {
            "design_step" => &mut self.design_step,
            "slow_fraction" => &mut self.slow_fraction,
            "slow_per_step" => &mut self.slow_per_step,
            "fast_damping" => &mut self.fast_damping,
            "composite_fast_damping" => &mut self.composite_fast_damping,
            "fast_loop_gain" => &mut self.fast_loop_gain,
            "velocity_filter_ratio" => &mut self.velocity_filter_ratio,
            "integral_ratio" => &mut self.integral_ratio,
            "composite_integral_ratio" => &mut self.composite_integral_ratio,
            "network_gamma" => &mut self.network_gamma,
            "path_inertia" => &mut self.path_inertia,
            "coupled_inertia" => &mut self.coupled_inertia,
            "surface_hinf" => &mut self.surface_hinf,
            _ => return Err(format!("no rule constant {name}")),
        };
        *f = v;
        Ok(())
    }

    /// The slow loop's frequency `w_s` of joint `j` (rad/s).
    pub fn slow_frequency(&self, j: &JointModel) -> f64 {
        (self.slow_fraction * j.elastic_frequency()).min(self.slow_per_step / self.design_step)
    }

    /// A fast gain `2 zeta J w_e`, at most `fast_loop_gain J / design_step`.
    fn fast_gain(&self, j: &JointModel, zeta: f64) -> f64 {
        (2.0 * zeta * j.j * j.elastic_frequency()).min(self.fast_loop_gain * j.j / self.design_step)
    }

    /// The RNN-DSC's `sp.K_v`.
    pub fn sp_k_v(&self, j: &JointModel) -> f64 {
        self.fast_gain(j, self.fast_damping)
    }

    /// The composite's `K_v`.
    pub fn composite_k_v(&self, j: &JointModel) -> f64 {
        self.fast_gain(j, self.composite_fast_damping)
    }

    /// The RNN-DSC's `sp.k2` of joint `j` beside the H-infinity gain `c`: the
    /// z2 loop's gain `M k2 + surface_hinf c` is `M 0.8 w_s` (`M = nom_I + J`),
    /// `k2` at least [`K2_FLOOR`] `w_s`.
    pub fn sp_k2(&self, j: &JointModel, c: f64) -> f64 {
        let w_s = self.slow_frequency(j);
        let m = j.m_diag + j.j;
        (0.8 * w_s - self.surface_hinf * c / m).max(K2_FLOOR * w_s)
    }

    /// The RNN-DSC's integral gain.
    pub fn k_i(&self, j: &JointModel) -> f64 {
        self.integral_ratio * self.slow_frequency(j).powi(3)
    }

    /// The composite's integral gain.
    pub fn composite_k_i(&self, j: &JointModel) -> f64 {
        self.composite_integral_ratio * self.slow_frequency(j).powi(3)
    }
}

impl RobotDesign {
    /// A validated planar chain, its joints at rest (q = 0).
    pub fn planar(robot: &Robot) -> RobotDesign {
        let mut rule = Rule::of_class(RobotClass::Planar);
        if robot.n() == 1 {
            rule.network_gamma = crate::SpRnnDscParams::for_joints(1).gamma_adapt;
        }
        RobotDesign {
            class: RobotClass::Planar,
            joints: JointModel::of_robot(robot),
            q0: vec![0.0; robot.n()],
            u_max: None,
            rule,
            path: survey(
                &vec![0.0; robot.n()],
                &robot.links.iter().map(|l| l.j).collect::<Vec<_>>(),
                PRESET_REF_AMPLITUDE,
                |q| flexjoint_dynamics::mass_matrix(robot, q),
                |q| flexjoint_dynamics::gravity_vector(robot, q),
            ),
        }
    }

    /// A validated spatial arm at its start pose `q0` (M(q0) by CRBA), with
    /// the file's torque limits when every joint has one.
    pub fn spatial(robot: &SpatialRobot, q0: &[f64], u_max: Option<Vec<f64>>) -> RobotDesign {
        let nominal = JointNominals::spatial_at(robot, q0);
        RobotDesign {
            class: RobotClass::Spatial,
            joints: JointModel::of_spatial(&nominal, robot),
            q0: q0.to_vec(),
            u_max,
            rule: Rule::of_class(RobotClass::Spatial),
            path: survey(
                q0,
                &robot.drives.iter().map(|d| d.j).collect::<Vec<_>>(),
                ROBOT_REF_AMPLITUDE,
                |q| flexjoint_dynamics::spatial::spatial_mass_matrix(robot, q),
                |q| flexjoint_dynamics::spatial::spatial_gravity(robot, q),
            ),
        }
    }

    /// The joints as the gains are designed for them: the link inertia
    /// `M_ii` taken between its value at `q0` and its smallest along the
    /// reference's path ([`Rule::path_inertia`]: 0 at q0, 1 the smallest).
    pub fn design_joints(&self) -> Vec<JointModel> {
        let x = self.rule.path_inertia;
        self.joints
            .iter()
            .zip(&self.path)
            .map(|(j, p)| {
                let m = j.m_diag.powf(1.0 - x) * p.m_diag.0.min(j.m_diag).powf(x);
                // The slow inertia with the other joints free, at most M_ii + J.
                let c = self.rule.coupled_inertia;
                let free = (p.slow_free.min(m + j.j)).max(1.01 * j.j);
                let slow = (m + j.j).powf(1.0 - c) * free.powf(c);
                JointModel {
                    m_diag: (slow - j.j).max(0.01 * j.j),
                    ..*j
                }
            })
            .collect()
    }

    /// The largest slow frequency over the joints.
    pub fn fastest_slow_frequency(&self) -> f64 {
        self.design_joints()
            .iter()
            .map(|j| self.rule.slow_frequency(j))
            .fold(0.0, f64::max)
    }

    fn per(&self, f: impl Fn(&JointModel) -> f64) -> DefaultValue {
        DefaultValue::PerJoint(self.design_joints().iter().map(f).collect())
    }

    /// The nominal model (`nom_*` per joint) both controllers plan with.
    fn nominal(&self, out: &mut Defaults) {
        out.push(("nom_I", self.per(|j| j.m_diag)));
        out.push(("nom_J", self.per(|j| j.j)));
        out.push(("nom_K", self.per(|j| j.k)));
        out.push(("nom_Mgl", self.per(|j| j.mgl)));
        out.push(("nom_Fv", self.per(|j| j.fv)));
        out.push(("nom_B", self.per(|j| j.b)));
    }

    /// What both archives of a robot-file build share: the reference around
    /// `q0`, the limit, the nominal model.
    fn common(&self, out: &mut Defaults) {
        if self.class == RobotClass::Spatial {
            out.push(("ref_offset", DefaultValue::PerJoint(self.q0.clone())));
            if let Some(u) = &self.u_max {
                out.push(("u_max", DefaultValue::PerJoint(u.clone())));
            }
        }
        self.nominal(out);
        out.push((
            "ref_amplitude",
            DefaultValue::PerJoint(vec![ROBOT_REF_AMPLITUDE; self.joints.len()]),
        ));
    }

    /// The RnnDsc archive's gains: the paper's law's `paper.K_nom`,
    /// `paper.gain_s2`, the inertia its step rule's loop gains are taken
    /// with (`paper.loop_inertia = m_eff`, the one `K_nom`'s rule uses), the
    /// singular-perturbation law's `sp.*` and the planned start
    /// (`start_shaping`: a start from rest onto a moving reference is what
    /// the plan is for; on the two-link preset, whose unplanned start
    /// saturates `u_max`, the worst joint's MSE over 2-10 s behind the
    /// sensors is 6.5e-6 against 2.0e-5, Jacobi 1.2e-5 against 3.3e-5; on
    /// the three-link 6.3e-7 either way; on the tuning family no arm's count
    /// within its bound changes).
    pub fn rnn_dsc_gains(&self) -> Defaults {
        let r = &self.rule;
        let n = self.joints.len();
        let c = HInfinityTerm::new(crate::SpRnnDscParams::for_joints(n).gamma).gain();
        let k_nom: Vec<f64> = self.joints.iter().map(JointModel::k_nom).collect();
        let gain_s2 = self
            .joints
            .iter()
            .zip(&k_nom)
            .map(|(j, &k)| j.gain_s2(k))
            .collect();
        vec![
            ("paper.K_nom", DefaultValue::PerJoint(k_nom)),
            ("paper.gain_s2", DefaultValue::PerJoint(gain_s2)),
            (
                "paper.loop_inertia",
                DefaultValue::PerJoint(self.joints.iter().map(|j| j.m_eff).collect()),
            ),
            ("sp.k1", self.per(|j| r.slow_frequency(j))),
            ("sp.k2", self.per(|j| r.sp_k2(j, c))),
            ("sp.K_v", self.per(|j| r.sp_k_v(j))),
            ("sp.K_i", self.per(|j| r.k_i(j))),
            (
                "sp.velocity_filter",
                DefaultValue::Real(r.velocity_filter_ratio * self.fastest_slow_frequency()),
            ),
            ("sp.Gamma", DefaultValue::Real(r.network_gamma)),
            (
                "sp.motor_loop_gain_max",
                DefaultValue::Real(r.fast_loop_gain),
            ),
            ("start_shaping", DefaultValue::Bool(true)),
        ]
    }

    /// The composite archive's slow model and gains, and the reference's
    /// flat point as its feedforward (`reference_feedforward`: with the
    /// archive's robot model the arm's, the same feedforward as the
    /// RnnDsc archive's; chosen on the tuning family, Gauss-Seidel behind
    /// the sensors: the worst joint's MSE median 6.2e-9 against 1.5e-7
    /// without, 95th percentile 2.0e-8 against 7.8e-7; 2 kg unknown 37 of 40
    /// arms within 1e-4 either way, median 1.2e-7 against 5.3e-7).
    pub fn composite_gains(&self) -> Defaults {
        let r = &self.rule;
        let slow = JointModel::slow_model(&self.design_joints());
        vec![
            ("inertia", DefaultValue::PerJoint(slow.inertia)),
            ("mgl", DefaultValue::PerJoint(slow.mgl)),
            ("damping", DefaultValue::PerJoint(slow.damping)),
            ("omega_n", self.per(|j| r.slow_frequency(j))),
            ("K_v", self.per(|j| r.composite_k_v(j))),
            ("K_i", self.per(|j| r.composite_k_i(j))),
            ("output_timing", DefaultValue::Integer(1)),
            ("reference_feedforward", DefaultValue::Bool(true)),
        ]
    }

    /// Where the derived design leaves the region the rule was validated on,
    /// or cannot work at all (module documentation of the bounds,
    /// [`VALIDATED`]).
    pub fn findings(&self) -> Vec<Finding> {
        let mut out = Vec::new();
        let r = &self.rule;
        let v = &VALIDATED;
        let warn = |i: usize, message: String| Finding {
            severity: Severity::Warn,
            joint: Some(i),
            message,
        };
        match &self.u_max {
            None if self.class == RobotClass::Spatial => out.push(Finding {
                severity: Severity::Warn,
                joint: None,
                message: "no u_max on every joint: the derived controllers' torque is not limited by the drives (the RNN-DSC's default limit, 50 N m, applies to it)".into(),
            }),
            _ => {}
        }
        for (i, j) in self.design_joints().iter().enumerate() {
            let w_s = r.slow_frequency(j);
            if w_s < v.slow_frequency {
                out.push(warn(i, format!(
                    "the slow loop's w_s = {w_s:.1} rad/s (elastic mode {:.1} rad/s), below {} rad/s (validated): the decentralized law leaves the other joints' coupling to a slow loop",
                    j.elastic_frequency(),
                    v.slow_frequency
                )));
            }
        }
        for (i, (j, p)) in self.joints.iter().zip(&self.path).enumerate() {
            if let Some(u) = &self.u_max {
                if p.gravity > v.gravity_share * u[i] {
                    out.push(Finding {
                        severity: Severity::Refuse,
                        joint: Some(i),
                        message: format!(
                            "the gravity torque along the reference reaches {:.3} N m, more than {} u_max = {:.3} N m: the drive cannot hold the arm and track",
                            p.gravity, v.gravity_share, v.gravity_share * u[i]
                        ),
                    });
                }
            }
            let step_mode = r.design_step * j.elastic_frequency();
            if step_mode > v.elastic_step {
                out.push(warn(i, format!(
                    "h w_e = {step_mode:.2} at the design step h = {} s (elastic mode {:.0} rad/s), above {} (validated)",
                    r.design_step,
                    j.elastic_frequency(),
                    v.elastic_step
                )));
            }
            let coupling = j.m_diag / j.m_eff;
            if coupling > v.coupling {
                out.push(warn(i, format!(
                    "M_ii / (1 / (M^-1)_ii) = {coupling:.1} at q0, above {} (validated): the other joints' coupling dominates this joint's inertia",
                    v.coupling
                )));
            }
            let swing = (p.m_diag.1 + j.j) / (p.m_diag.0 + j.j);
            if swing > v.inertia_swing {
                out.push(warn(i, format!(
                    "the slow inertia M_ii + J varies by {swing:.2}x along the reference ({:.4} .. {:.4} kg m^2), above {} (validated)",
                    p.m_diag.0 + j.j,
                    p.m_diag.1 + j.j,
                    v.inertia_swing
                )));
            }
        }
        out
    }

    /// `[defaults]` of a robot-file build's `ID_RnnDsc`.
    pub fn rnn_dsc_defaults(&self) -> Defaults {
        let mut d = self.rnn_dsc_gains();
        self.common(&mut d);
        d
    }

    /// `[defaults]` of a robot-file build's `ID_Composite`.
    pub fn composite_defaults(&self) -> Defaults {
        let mut d = self.composite_gains();
        self.common(&mut d);
        d
    }

    /// `[defaults]` of a preset's controllers (`RnnDscController2`,
    /// `CompositeController2`): the rule's gains, the preset's own built-in
    /// reference, and the nominal model of the design joints, as a
    /// robot-file build has it (the paper's law keeps `m_eff` for its loop
    /// gains through `paper.loop_inertia`).
    pub fn preset_defaults(&self, gains: Defaults) -> Defaults {
        let mut d = gains;
        self.nominal(&mut d);
        d
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The paper's single link (`M = I + m lc^2 = 0.1`, K 100, J 1, B 1,
    /// Fv 1) through the whole rule, against a derivation by hand from the
    /// rule's statement (docs/robots.md): `w_e = sqrt(K (1/M + 1/J)) =
    /// sqrt(1100)`; the path and the free slow inertia are `M` and `M + J`
    /// (one joint), so the design inertia is `M`; `w_s = min(0.3 w_e,
    /// 0.1 / h)`, `sp.k2 = max(0.8 w_s - 0.5 c / (M + J), 0.1 w_s)` with the
    /// H-infinity gain `c = 1/2 + 1/(2 0.2^2) = 13`, `sp.K_v = min(1.2 J w_e,
    /// 0.25 J / h)`, `sp.K_i = 0.3 w_s^3`, the velocity filter `10 w_s`; the
    /// composite's `K_v = min(0.6 J w_e, 0.25 J / h)`, `K_i = 0.3 w_s^3`.
    /// With K = 1e5 the step caps take over: `w_s = 100`, both `K_v = 250`;
    /// with K = 50 `sp.k2` is its floor.
    #[test]
    fn the_rule_on_a_single_link_is_the_hand_derivation() {
        let text = |k: f64| {
            format!(
                "g = 9.8\n[[link]]\nm = 1.0\nl = 0.1\nlc = 0.1\nI = 0.09\nK = {k}\nJ = 1.0\nB = 1.0\nFv = 1.0\nFc = 0.0\n"
            )
        };
        for k in [50.0, 100.0, 1e5] {
            let robot = flexjoint_dynamics::RobotFile::parse(&text(k))
                .unwrap()
                .robot();
            let d = RobotDesign::planar(&robot);
            let w_e = (k * (1.0 / 0.1 + 1.0)).sqrt();
            let h = 1e-3;
            let w_s = (0.3 * w_e).min(0.1 / h);
            let sp_kv = (1.2 * w_e).min(0.25 / h);
            let comp_kv = (0.6 * w_e).min(0.25 / h);
            let sp_k2 = (0.8 * w_s - 0.5 * 13.0 / 1.1).max(0.1 * w_s);
            let get = |g: &Defaults, name: &str| -> f64 {
                match &g.iter().find(|(n, _)| *n == name).unwrap().1 {
                    DefaultValue::PerJoint(v) => v[0],
                    DefaultValue::Real(x) => *x,
                    v => panic!("{name}: {v:?}"),
                }
            };
            let close = |a: f64, b: f64, what: &str| {
                assert!((a / b - 1.0).abs() < 1e-12, "K {k}: {what} {a} by hand {b}")
            };
            let rnn = d.rnn_dsc_defaults();
            close(get(&rnn, "sp.k1"), w_s, "sp.k1");
            close(get(&rnn, "sp.k2"), sp_k2, "sp.k2");
            close(get(&rnn, "sp.K_v"), sp_kv, "sp.K_v");
            close(get(&rnn, "sp.K_i"), 0.3 * w_s.powi(3), "sp.K_i");
            close(
                get(&rnn, "sp.velocity_filter"),
                10.0 * w_s,
                "sp.velocity_filter",
            );
            close(get(&rnn, "nom_I"), 0.1, "nom_I");
            assert_eq!(get(&rnn, "sp.Gamma"), 20.0);
            let comp = d.composite_defaults();
            close(get(&comp, "inertia"), 1.1, "inertia");
            close(get(&comp, "damping"), 2.0, "damping");
            close(get(&comp, "mgl"), 0.98, "mgl");
            close(get(&comp, "omega_n"), w_s, "omega_n");
            close(get(&comp, "K_v"), comp_kv, "K_v");
            close(get(&comp, "K_i"), 0.3 * w_s.powi(3), "K_i");
            if k == 100.0 {
                // The paper's composite tuning is the fixed point; the
                // H-infinity gain takes 5.9 of k2's 7.96.
                assert!((w_s - 9.95).abs() < 5e-3 && (comp_kv - 19.9).abs() < 1e-2);
                assert!((sp_k2 - 2.05).abs() < 1e-2, "{sp_k2}");
            } else if k == 50.0 {
                // w_s = 0.3 sqrt(550) = 7.04: the H-infinity gain's half
                // (5.9) is more than 0.7 w_s, so k2 is the floor 0.1 w_s.
                assert!((sp_k2 - 0.1 * w_s).abs() < 1e-15 && (w_s - 7.035).abs() < 1e-3);
            } else {
                assert_eq!((w_s, sp_kv, comp_kv), (100.0, 250.0, 250.0));
            }
        }
    }

    /// The singular-perturbation rule at the paper robot's elastic mode with the
    /// planar bandwidth gives the law's hand-tuned single-link gains
    /// (`SpRnnDscParams::single_link`: k1 10, k2 8, K_v 40, K_i 300,
    /// velocity filter 100) within 1.5 %.
    #[test]
    fn sp_rule_at_the_paper_robot_is_the_single_link_tuning() {
        let j = JointModel {
            m_diag: 0.1,
            m_eff: 0.1,
            mgl: 0.98,
            k: 100.0,
            j: 1.0,
            b: 1.0,
            fv: 1.0,
            slow_bandwidth: PLANAR_SLOW_BANDWIDTH,
        };
        let p = crate::SpRnnDscParams::for_joints(1);
        let close = |a: f64, b: f64| (a / b - 1.0).abs() < 0.015;
        assert!(close(j.sp_k1(), p.k1[0]), "{}", j.sp_k1());
        assert!(close(j.sp_k2(), p.k2[0]), "{}", j.sp_k2());
        assert!(close(j.sp_k_v(), p.k_v[0]), "{}", j.sp_k_v());
        assert!(close(j.sp_k_i(), p.k_i[0]), "{}", j.sp_k_i());
        let vf = JointModel::sp_velocity_filter(&[j]);
        assert!(close(vf, p.velocity_filter), "{vf}");
    }
}
