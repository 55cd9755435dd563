//! Per-joint nominal quantities of a robot at rest, `q = 0` (hanging straight
//! down), the numbers a per-joint controller design starts from.

use crate::{mass_matrix, Robot};

/// For each joint `i`, from the link-side model at `q = 0`: the mass matrix
/// `M(0)` (CRBA) and the gravity stiffness `Mgl_i = dG_i/dq_i (0) = g sum_(j >= i) m_j d_ij`,
/// with `d_ij = l_i + ... + l_(j-1) + lc_j` the distance from joint `i` to the
/// centre of mass of link `j` (the links are collinear at `q = 0`).
#[derive(Debug, Clone, PartialEq)]
pub struct JointNominals {
    /// `M_ii(0)`: the inertia joint `i` feels with the other joints locked.
    pub m_diag: Vec<f64>,
    /// `1 / (M(0)^-1)_ii`: the inertia joint `i` feels with the other joints free.
    pub m_eff: Vec<f64>,
    /// Gravity stiffness `dG_i/dq_i` at `q = 0` (N m/rad).
    pub mgl: Vec<f64>,
}

impl JointNominals {
    /// The quantities of a validated robot.
    pub fn at_rest(robot: &Robot) -> JointNominals {
        let (n, links) = (robot.n(), &robot.links);
        let m = mass_matrix(robot, &vec![0.0; n]);
        let inv = m
            .clone()
            .cholesky()
            .expect("M(0) is positive definite for a validated robot")
            .inverse();
        let d = |i: usize, j: usize| links[i..j].iter().map(|x| x.l).sum::<f64>() + links[j].lc;
        JointNominals {
            m_diag: (0..n).map(|i| m[(i, i)]).collect(),
            m_eff: (0..n).map(|i| 1.0 / inv[(i, i)]).collect(),
            mgl: (0..n)
                .map(|i| robot.g * (i..n).map(|j| links[j].m * d(i, j)).sum::<f64>())
                .collect(),
        }
    }
}
