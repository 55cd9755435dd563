//! Controller defaults designed from a robot's nominal per-joint model.
//!
//! A robot gives each joint a [`JointModel`] ([`JointModel::of_robot`]): the
//! link side at rest ([`JointNominals`]) and the joint's drive (K, J, B, Fv).
//! The rules below turn it into the RNN-DSC's `K_nom` and `gain_s2` and the
//! composite baseline's nominal model and gains; the paper's single link is
//! the fixed point (`K_nom = K = 100`, `gain_s2 = 1`, `omega_n = 9.95`, `K_v = 19.9`).

use flexjoint_dynamics::{JointNominals, Robot};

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
}

impl JointModel {
    /// Every joint of `robot` (validated): the dynamics crate's nominal
    /// quantities at rest and the link's drive parameters.
    pub fn of_robot(robot: &Robot) -> Vec<JointModel> {
        Self::of_nominals(&JointNominals::at_rest(robot), robot)
    }

    /// The joints of `robot` with its nominal quantities `nom` already computed.
    pub fn of_nominals(nom: &JointNominals, robot: &Robot) -> Vec<JointModel> {
        robot
            .links
            .iter()
            .enumerate()
            .map(|(i, l)| JointModel {
                m_diag: nom.m_diag[i],
                m_eff: nom.m_eff[i],
                mgl: nom.mgl[i],
                k: l.k,
                j: l.j,
                b: l.b,
                fv: l.fv,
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

    /// The composite's slow-loop frequency: the single link's tuning rescaled
    /// to the elastic mode, `omega_n = 0.3 w_e`.
    pub fn composite_omega_n(&self) -> f64 {
        0.3 * self.elastic_frequency()
    }

    /// The composite's fast-loop gain `K_v = 0.6 J w_e`.
    pub fn composite_k_v(&self) -> f64 {
        0.6 * self.j * self.elastic_frequency()
    }
}
