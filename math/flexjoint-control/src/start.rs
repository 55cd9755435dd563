//! A start the actuator can follow: the built-in reference begins where the
//! robot is and joins the requested sine within a set time.
//!
//! For each joint, at the first sample `t0` (measured state `x0`), the
//! planner takes the nominal single-joint model, linearised at `q0`
//! (state `x = [q, q', qf, qf']`):
//!
//! ```text
//! I q''  = K (qf - q) - Mgl (sin q0 + cos q0 (q - q0)) - Fv q'
//! J qf'' = u - B qf' - K (qf - q)
//! ```
//!
//! and chooses the input, piecewise constant over `piece` seconds on
//! `[t0, t0 + time)` with `|u| <= margin * u_max`, that minimises
//!
//! ```text
//! sum_k (q(t_k) - q_d(t_k))^2  +  W sum_m ((x_m(T) - x_d,m(T)) / sigma_m)^2  +  eps |u / (margin u_max)|^2
//! ```
//!
//! with the samples `t_k` five per piece, `x_d(T)` the state on the requested
//! trajectory at `T = t0 + time` (q_d, q_d' and the motor angle and velocity
//! the nominal model needs there), `sigma = (1, 1, 1, 1)`, `W` = 1e3 x the
//! number of samples and `eps` = 1e-9 x the mean diagonal of the quadratic
//! term (uniqueness only: the cost rises by less than 1e-3 relative). The
//! bounded least-squares problem is solved by a primal-dual interior-point
//! method (dense, a few hundred variables).
//!
//! The shaped reference `q_cmd` is the nominal model's response to that
//! input, evaluated exactly (matrix exponential) at any `t < T`; for `t >= T`
//! it is the requested `q_d` plus the small terminal residual
//! `r0 + r1 (t - T)` faded out by a quintic over `time / 5`, so `q_cmd` is
//! continuously differentiable and equal to `q_d` from `T + time / 5` on.

use crate::SineReference;
use nalgebra::{Matrix6, Vector6};

/// The controller's nominal model of one flexible joint (the FMU's `nom_*`):
/// what the pipeline assumes of the joint it drives. The start plan, the
/// prediction over a measurement's age and the RNN-DSC laws' loop gains and
/// slow models are computed from it.
///
/// The neighbouring types are other things: [`flexjoint_dynamics::JointNominals`]
/// are the link side of an actual robot at a configuration (the inertias each
/// joint feels, the gravity stiffness), [`crate::JointModel`] is one joint of
/// an actual robot as the design rule sees it (those and its drive), from which
/// a robot-file build derives its controllers' `NominalJoint`s; [`crate::SlowModel`]
/// is the rigid reduction of nominal joints (`I + J`, `Mgl`, `Fv + B`) that the
/// singular-perturbation laws compensate.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NominalJoint {
    /// Link inertia about the joint (kg m^2).
    pub inertia: f64,
    /// Motor inertia (kg m^2).
    pub j: f64,
    /// Joint stiffness (N m/rad).
    pub k: f64,
    /// Gravity coefficient Mgl (N m).
    pub mgl: f64,
    /// Link-side viscous friction (N m s/rad).
    pub fv: f64,
    /// Motor-side viscous damping (N m s/rad).
    pub b: f64,
}

impl NominalJoint {
    /// The joint of a planar link's drive with link inertia `inertia` and no
    /// gravity term (the tests' arms).
    #[cfg(test)]
    pub(crate) fn on_drive_of(link: &flexjoint_dynamics::Link, inertia: f64) -> Self {
        NominalJoint {
            inertia,
            j: link.j,
            k: link.k,
            mgl: 0.0,
            fv: link.fv,
            b: link.b,
        }
    }

    /// The paper's single link (section 5): I = 0.1 about the joint, J = 1, K = 100,
    /// Mgl = 0.98, B1 = B2 = 1.
    pub fn paper() -> Self {
        Self {
            inertia: 0.1,
            j: 1.0,
            k: 100.0,
            mgl: 0.98,
            fv: 1.0,
            b: 1.0,
        }
    }

    /// Defaults for `n` joints: the paper's single link for `n = 1`; for `n >= 2` the
    /// two-link preset of the contract (m = (2, 0.85) kg, l = (0.35, 0.31) m, lc = l/2,
    /// I = m l^2/12, K = 100, J = 1, B = Fv = 1) at q = 0, each joint seen alone:
    /// inertia `1 / (M(0)^-1)_ii` (0.1077, 0.00961 kg m^2) and gravity stiffness
    /// `dG_i/dq_i` (7.64, 1.29 N m); joints beyond the second repeat the second.
    pub fn for_joints(n: usize) -> Vec<Self> {
        if n == 1 {
            return vec![Self::paper()];
        }
        let (m1, m2, l1, l2) = (2.0, 0.85, 0.35, 0.31);
        let (c1, c2, g) = (l1 / 2.0, l2 / 2.0, 9.8);
        let (i1, i2) = (m1 * l1 * l1 / 12.0, m2 * l2 * l2 / 12.0);
        let m11 = i1 + i2 + m1 * c1 * c1 + m2 * (l1 * l1 + c2 * c2 + 2.0 * l1 * c2);
        let m12 = i2 + m2 * (c2 * c2 + l1 * c2);
        let m22 = i2 + m2 * c2 * c2;
        let det = m11 * m22 - m12 * m12;
        let joint = |inertia: f64, mgl: f64| Self {
            inertia,
            j: 1.0,
            k: 100.0,
            mgl,
            fv: 1.0,
            b: 1.0,
        };
        let first = joint(det / m22, (m1 * c1 + m2 * l1 + m2 * c2) * g);
        let second = joint(det / m11, m2 * c2 * g);
        (0..n)
            .map(|i| if i == 0 { first } else { second })
            .collect()
    }

    /// The input and state `[q, q', qf, qf']` that keep the joint's link
    /// exactly on a path with derivatives `d = [q, q', q'', q''', q'''']`.
    /// The link angle is the elastic joint's flat output: the spring carries
    /// the link's torque `tau = I q'' + Mgl sin q + Fv q'`, so
    /// `qf = q + tau / K` (and its rates from those of `tau`), and the motor
    /// equation gives `u = J qf'' + B qf' + tau`.
    pub fn flat_point(&self, d: &[f64; 5]) -> (f64, [f64; 4]) {
        let [q, dq, ddq, d3q, d4q] = *d;
        let (s, c) = q.sin_cos();
        let tau = self.inertia * ddq + self.mgl * s + self.fv * dq;
        let dtau = self.inertia * d3q + self.mgl * c * dq + self.fv * ddq;
        let ddtau = self.inertia * d4q + self.mgl * (c * ddq - s * dq * dq) + self.fv * d3q;
        let dqf = dq + dtau / self.k;
        let ddqf = ddq + ddtau / self.k;
        (
            self.j * ddqf + self.b * dqf + tau,
            [q, dq, q + tau / self.k, dqf],
        )
    }

    pub(crate) fn validate(&self, i: usize) -> Result<(), crate::ParamError> {
        crate::positive("nom_I", self.inertia).map_err(|e| e.at_joint(i))?;
        crate::positive("nom_J", self.j).map_err(|e| e.at_joint(i))?;
        crate::positive("nom_K", self.k).map_err(|e| e.at_joint(i))?;
        crate::non_negative("nom_Mgl", self.mgl).map_err(|e| e.at_joint(i))?;
        crate::non_negative("nom_Fv", self.fv).map_err(|e| e.at_joint(i))?;
        crate::non_negative("nom_B", self.b).map_err(|e| e.at_joint(i))?;
        Ok(())
    }
}

/// Settings of the start shaping.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StartParams {
    /// Time after the first sample by which the shaped reference has joined q_d (s).
    pub time: f64,
    /// Fraction of u_max the plan may use on the nominal model (0 < margin <= 1).
    pub margin: f64,
    /// Length of the plan's constant-input pieces (s).
    pub piece: f64,
    /// Weight rho of the torque rate in the plan's cost, `int e^2 dt + rho int u'^2 dt`
    /// (rad^2 s^2 / (N m)^2); 0 = the bounded least-squares optimum (bang-bang).
    pub smoothing: f64,
}

impl Default for StartParams {
    fn default() -> Self {
        Self {
            time: 0.5,
            margin: 0.9,
            piece: 5e-3,
            smoothing: 1e-11,
        }
    }
}

impl StartParams {
    /// Checks the settings; the error names the FMU variable.
    pub fn validate(&self) -> Result<(), crate::ParamError> {
        crate::positive("start_time", self.time)?;
        crate::positive("start_piece", self.piece)?;
        crate::non_negative("start_smoothing", self.smoothing)?;
        if !(self.margin > 0.0 && self.margin <= 1.0) {
            return Err(crate::ParamError::new(
                "start_margin",
                format!("must be in (0, 1], got {}", self.margin),
            ));
        }
        let pieces = (self.time / self.piece).round();
        if !(1.0..=Self::MAX_PIECES as f64).contains(&pieces)
            || (pieces * self.piece - self.time).abs() > 1e-9 * self.time
        {
            return Err(crate::ParamError::new(
                "start_piece",
                format!(
                    "start_time / start_piece must be a whole number in 1..={}, got {}",
                    Self::MAX_PIECES,
                    self.time / self.piece
                ),
            ));
        }
        Ok(())
    }

    /// The most pieces a plan has: its bounded least-squares problem is dense
    /// in them and its cost grows with their cube (`cargo bench -p
    /// flexjoint-control -- start_plan` times the default 100), and it is
    /// solved at the first sample, at a restart and when a saved state is
    /// restored.
    pub const MAX_PIECES: usize = 200;

    fn pieces(&self) -> usize {
        (self.time / self.piece).round() as usize
    }
}

// The 6x6 transition matrices are nalgebra's fixed-size matrices (their
// products are those of a plain row-by-column loop, bit for bit). The
// exponential stays a Taylor polynomial with scaling and squaring rather than
// nalgebra's `Matrix6::exp` (a Pade approximant), and the box QP below keeps
// its own Cholesky factorization rather than nalgebra's `Cholesky`: every
// shaped start of the reproduction depends on the plans' exact bits, and the
// bounded least-squares optimum magnifies last-bit changes. Over 72 plans
// (1-3 joints, both built-in references, u_max 5-200 N m, pieces 1e-3 to
// 2.5e-2 s, from rest and from moving states) nalgebra's exp moves the
// planned inputs by up to 1.4e-2 N m and the shaped q_cmd by up to 2.2e-8 rad,
// its Cholesky by up to 1.5e-2 N m and 1.6e-8 rad.
pub(crate) type M6 = Matrix6<f64>;
type V6 = Vector6<f64>;

/// The most squarings [`expm`] takes: `|m s|` up to 0.25 * 2^64, far past
/// any model a plan accepts ([`MAX_SUBSTEP_NORM`]); beyond it the result is
/// not meaningful, and an unbounded count (an infinite norm) would not end.
const MAX_SQUARINGS: i32 = 64;

/// The largest `|m| * piece / 5` (the infinity norm of the nominal model's
/// rates over a sample of the plan) a plan accepts: past it the model is
/// far too fast for the piece, and its transitions lose their accuracy.
pub(crate) const MAX_SUBSTEP_NORM: f64 = 1e6;

/// The infinity norm of `m`: the largest row sum of `|m|`.
fn norm_inf(m: &M6) -> f64 {
    m.abs().column_sum().max()
}

/// `exp(m s)` by scaling and squaring with a degree-16 Taylor polynomial.
pub(crate) fn expm(m: &M6, s: f64) -> M6 {
    let norm = norm_inf(m) * s.abs();
    let squarings = if norm > 0.25 {
        ((norm / 0.25).log2().ceil() as i32).min(MAX_SQUARINGS)
    } else {
        0
    };
    let a = m * (s / 2f64.powi(squarings));
    let mut result = M6::identity();
    let mut term = M6::identity();
    for k in 1..=16 {
        term *= a;
        term *= 1.0 / k as f64;
        result += term;
    }
    for _ in 0..squarings {
        result = result * result;
    }
    result
}

/// Solves `min 1/2 u^T H u - f^T u` over `|u_i| <= 1` (H symmetric positive definite,
/// row-major n x n) by a primal-dual interior-point method (Mehrotra predictor-corrector).
pub(crate) fn box_qp(h: &[f64], f: &[f64], n: usize) -> Vec<f64> {
    let mut u = vec![0.0; n];
    let mut zl = vec![1.0; n];
    let mut zu = vec![1.0; n];
    let mut chol = vec![0.0; n * n];
    let mut rhs = vec![0.0; n];
    let (mut du, mut dzl, mut dzu) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    let scale = (0..n).map(|i| h[i * n + i]).fold(0.0, f64::max).max(1e-300);
    for _iter in 0..200 {
        // residuals
        let sl: Vec<f64> = u.iter().map(|x| x + 1.0).collect();
        let su: Vec<f64> = u.iter().map(|x| 1.0 - x).collect();
        let mut rd = vec![0.0; n];
        mat_vec(h, n, &u, &mut rd);
        for i in 0..n {
            rd[i] = rd[i] - f[i] - zl[i] + zu[i];
        }
        let mu = (0..n).map(|i| zl[i] * sl[i] + zu[i] * su[i]).sum::<f64>() / (2 * n) as f64;
        let rd_norm = rd.iter().map(|x| x.abs()).fold(0.0, f64::max);
        if mu < 1e-14 * scale && rd_norm < 1e-11 * scale {
            break;
        }
        // factor H + D (its upper triangle: all that `cholesky` reads)
        for i in 0..n {
            chol[i * n + i..(i + 1) * n].copy_from_slice(&h[i * n + i..(i + 1) * n]);
            chol[i * n + i] += zl[i] / sl[i] + zu[i] / su[i];
        }
        cholesky(&mut chol, n);
        let solve = |sig_mu: f64,
                     corr: Option<(&[f64], &[f64], &[f64])>,
                     rhs: &mut [f64],
                     du: &mut [f64],
                     dzl: &mut [f64],
                     dzu: &mut [f64]| {
            // complementarity targets: zl sl + dzl sl + zl dsl (+ dsl dzl) = sig_mu
            for i in 0..n {
                let (cl, cu) = match corr {
                    Some((d, dl, dv)) => (-d[i] * dl[i], d[i] * dv[i]),
                    None => (0.0, 0.0),
                };
                let tl = sig_mu - zl[i] * sl[i] + cl;
                let tu = sig_mu - zu[i] * su[i] + cu;
                rhs[i] = -rd[i] + tl / sl[i] - tu / su[i];
            }
            chol_solve(&chol, n, rhs, du);
            for i in 0..n {
                let (cl, cu) = match corr {
                    Some((d, dl, dv)) => (-d[i] * dl[i], d[i] * dv[i]),
                    None => (0.0, 0.0),
                };
                dzl[i] = (sig_mu - zl[i] * sl[i] + cl - zl[i] * du[i]) / sl[i];
                dzu[i] = (sig_mu - zu[i] * su[i] + cu + zu[i] * du[i]) / su[i];
            }
        };
        // predictor (affine)
        solve(0.0, None, &mut rhs, &mut du, &mut dzl, &mut dzu);
        let (ap, ad) = step_lengths(&u, &zl, &zu, &du, &dzl, &dzu, 1.0);
        let mut mu_aff = 0.0;
        for i in 0..n {
            mu_aff += (zl[i] + ad * dzl[i]) * (sl[i] + ap * du[i])
                + (zu[i] + ad * dzu[i]) * (su[i] - ap * du[i]);
        }
        mu_aff /= (2 * n) as f64;
        let sigma = (mu_aff / mu).powi(3).clamp(0.0, 1.0);
        let (pdu, pdzl, pdzu) = (du.clone(), dzl.clone(), dzu.clone());
        solve(
            sigma * mu,
            Some((&pdu, &pdzl, &pdzu)),
            &mut rhs,
            &mut du,
            &mut dzl,
            &mut dzu,
        );
        let (ap, ad) = step_lengths(&u, &zl, &zu, &du, &dzl, &dzu, 0.995);
        for i in 0..n {
            u[i] = (u[i] + ap * du[i]).clamp(-1.0 + 1e-15, 1.0 - 1e-15);
            zl[i] = (zl[i] + ad * dzl[i]).max(1e-300);
            zu[i] = (zu[i] + ad * dzu[i]).max(1e-300);
        }
    }
    u
}

/// `y = H x` for a row-major n x n `H`, each row's sum in increasing column
/// order from -0.0 (the sum of `Iterator::sum`, to the bit), four rows at a
/// time so their additions overlap.
fn mat_vec(h: &[f64], n: usize, x: &[f64], y: &mut [f64]) {
    let mut rows = h.chunks_exact(n);
    let mut out = y.chunks_exact_mut(4);
    for y4 in &mut out {
        let (r0, r1, r2, r3) = (
            rows.next().unwrap(),
            rows.next().unwrap(),
            rows.next().unwrap(),
            rows.next().unwrap(),
        );
        let mut s = [-0.0f64; 4];
        for j in 0..n {
            s[0] += r0[j] * x[j];
            s[1] += r1[j] * x[j];
            s[2] += r2[j] * x[j];
            s[3] += r3[j] * x[j];
        }
        y4.copy_from_slice(&s);
    }
    for (y_i, row) in out.into_remainder().iter_mut().zip(rows) {
        *y_i = row.iter().zip(x).fold(-0.0, |s, (a, b)| s + a * b);
    }
}

fn step_lengths(
    u: &[f64],
    zl: &[f64],
    zu: &[f64],
    du: &[f64],
    dzl: &[f64],
    dzu: &[f64],
    frac: f64,
) -> (f64, f64) {
    let (mut ap, mut ad) = (1.0f64, 1.0f64);
    for i in 0..u.len() {
        // sl = u + 1 >= 0, su = 1 - u >= 0
        if du[i] < 0.0 {
            ap = ap.min(-frac * (u[i] + 1.0) / du[i]);
        }
        if du[i] > 0.0 {
            ap = ap.min(frac * (1.0 - u[i]) / du[i]);
        }
        if dzl[i] < 0.0 {
            ad = ad.min(-frac * zl[i] / dzl[i]);
        }
        if dzu[i] < 0.0 {
            ad = ad.min(-frac * zu[i] / dzu[i]);
        }
    }
    (ap, ad)
}

/// In-place Cholesky factor of a symmetric positive definite n x n matrix
/// (row-major): on return the upper triangle holds `L^T` (row `j` is column
/// `j` of the lower factor `L`, `a[j n + i] = L[i][j]` for `i >= j`); the
/// strict lower triangle is left as it was.
///
/// Right-looking: after column `j` of `L` is known it is subtracted from
/// every later column at once, each entry `a_ij - sum_k L_ik L_jk` taking
/// its terms in increasing `k` (the order of the textbook dot-product form,
/// so the factor is the same to the bit), with contiguous, independent
/// updates the compiler vectorizes.
fn cholesky(a: &mut [f64], n: usize) {
    for j in 0..n {
        let (done, rest) = a.split_at_mut((j + 1) * n);
        let row_j = &mut done[j * n..];
        let d = row_j[j].max(1e-300).sqrt();
        row_j[j] = d;
        for x in &mut row_j[j + 1..] {
            *x /= d;
        }
        let row_j = &*row_j;
        for (r, row_r) in rest.chunks_exact_mut(n).enumerate() {
            let r = j + 1 + r;
            let l_rj = row_j[r];
            for (x, &l_ij) in row_r[r..].iter_mut().zip(&row_j[r..]) {
                *x -= l_rj * l_ij;
            }
        }
    }
}

/// Solves `L L^T x = b` for the factor [`cholesky`] leaves (`L^T` in the
/// upper triangle), the forward substitution column by column (each `y_i`
/// takes its terms in increasing `k`, as the row form does).
fn chol_solve(l: &[f64], n: usize, b: &[f64], x: &mut [f64]) {
    x.copy_from_slice(b);
    for k in 0..n {
        let row_k = &l[k * n..(k + 1) * n];
        let y_k = x[k] / row_k[k];
        x[k] = y_k;
        for (x_i, &l_ik) in x[k + 1..].iter_mut().zip(&row_k[k + 1..]) {
            *x_i -= l_ik * y_k;
        }
    }
    for i in (0..n).rev() {
        let row_i = &l[i * n..(i + 1) * n];
        let mut s = x[i];
        for (&l_ki, &x_k) in row_i[i + 1..].iter().zip(&x[i + 1..]) {
            s -= l_ki * x_k;
        }
        x[i] = s / row_i[i];
    }
}

/// `exp(m s)` for the offsets `s` into a piece the plan is evaluated at,
/// with `s` on a grid of [`Transitions::GRID`] seconds: at a fixed
/// communication step the same few offsets come back in every piece (up to
/// the rounding of the master's time, which the grid removes), so each is
/// computed once (a degree-16 Taylor polynomial with squarings) and then
/// looked up. The result depends on the offset only, cached or not.
#[derive(Debug, Clone, Default)]
struct Transitions {
    cache: Vec<(i64, M6)>,
}

impl Transitions {
    /// The most offsets kept (a piece of 5 ms at 1e-4 s has 50).
    const CAPACITY: usize = 64;
    /// The offsets' grid (s): far below any step a master takes.
    const GRID: f64 = 1e-9;

    fn get(&mut self, m: &M6, s: f64) -> M6 {
        let key = (s / Self::GRID).round() as i64;
        if let Some((_, e)) = self.cache.iter().find(|(k, _)| *k == key) {
            return *e;
        }
        let e = expm(m, key as f64 * Self::GRID);
        if self.cache.len() < Self::CAPACITY {
            self.cache.push((key, e));
        }
        e
    }
}

/// The plan of one joint.
#[derive(Debug, Clone)]
struct JointPlan {
    /// Augmented dynamics of z = [q, q', qf, qf', 1, u].
    m: M6,
    reference: SineReference,
    /// Piece inputs (N m).
    u: Vec<f64>,
    /// z at the start of each piece (u entry = that piece's input).
    z: Vec<V6>,
    /// Terminal residual of q and q' against q_d at T.
    r0: f64,
    r1: f64,
    transitions: Transitions,
}

impl JointPlan {
    /// The piece in force `tau` after the plan's first sample (pieces of `piece`
    /// seconds; a `tau` past the last piece stays in it) and the time into that
    /// piece. `snap` takes a `tau` within 1e-9 pieces before a boundary as on it.
    #[inline]
    fn piece_at(&self, tau: f64, piece: f64, snap: bool) -> (usize, f64) {
        let x = tau / piece;
        let k = (if snap { x + 1e-9 } else { x } as usize).min(self.u.len() - 1);
        (k, tau - k as f64 * piece)
    }
}

/// Shaped start references for all joints (see the module documentation).
#[derive(Debug, Clone)]
pub struct StartPlan {
    params: StartParams,
    t0: f64,
    /// The state the plan started from: q, dq, qf, dqf (n each).
    x0: Vec<f64>,
    joints: Vec<JointPlan>,
}

impl StartPlan {
    /// Plans the start of every joint from the measured state at `t0`.
    ///
    /// `u_max[i]` must be finite (the limit the plan keeps `margin` below).
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        nominal: &[NominalJoint],
        refs: &[SineReference],
        u_max: &[f64],
        params: StartParams,
        t0: f64,
        q: &[f64],
        dq: &[f64],
        qf: &[f64],
        dqf: &[f64],
    ) -> Result<Self, crate::ParamError> {
        Self::check(nominal, u_max, params, q)?;
        let n = nominal.len();
        assert!(refs.len() == n);
        let mut joints = Vec::with_capacity(n);
        for i in 0..n {
            joints.push(plan_joint(
                &nominal[i],
                &refs[i],
                params.margin * u_max[i],
                &params,
                t0,
                [q[i], dq[i], qf[i], dqf[i]],
            ));
        }
        let x0 = [q, dq, qf, dqf].concat();
        Ok(Self {
            params,
            t0,
            x0,
            joints,
        })
    }

    /// Whether a plan can be made with these settings from the angles `q`
    /// (what [`StartPlan::new`] refuses, without solving for the plan): the
    /// settings, the nominal model, a finite `u_max` per joint, a nominal
    /// model slow enough for the plan's sub-steps.
    pub fn check(
        nominal: &[NominalJoint],
        u_max: &[f64],
        params: StartParams,
        q: &[f64],
    ) -> Result<(), crate::ParamError> {
        params.validate()?;
        let n = nominal.len();
        assert!(u_max.len() == n && q.len() == n);
        for i in 0..n {
            nominal[i].validate(i)?;
            if !(u_max[i].is_finite() && u_max[i] > 0.0) {
                return Err(crate::ParamError::joint(
                    "u_max",
                    i,
                    "start shaping needs a finite limit",
                ));
            }
            let m = dynamics(&nominal[i], q[i]);
            let rate = norm_inf(&m) * params.piece / SUBSAMPLES as f64;
            if rate.is_nan() || rate > MAX_SUBSTEP_NORM {
                return Err(crate::ParamError::joint(
                    "nom_K",
                    i,
                    format!(
                        "the nominal model (nom_I, nom_J, nom_K, nom_B, nom_Fv, nom_Mgl) moves {rate:e} times \
                         its state within start_piece / {SUBSAMPLES}: too fast for the start plan \
                         (at most {MAX_SUBSTEP_NORM:e})"
                    ),
                ));
            }
        }
        Ok(())
    }

    /// Settings.
    pub fn params(&self) -> &StartParams {
        &self.params
    }

    /// Time of the first sample the plan starts from.
    pub fn t0(&self) -> f64 {
        self.t0
    }

    /// The measured state the plan started from: q, dq, qf, dqf (n each).
    pub fn start_state(&self) -> &[f64] {
        &self.x0
    }

    /// Whether the plan was made from the sample `x` (q, dq, qf, dqf) at `t`,
    /// bit for bit: then [`StartPlan::new`] from them would make this plan.
    pub fn made_from(&self, t: f64, x: &[f64]) -> bool {
        self.t0.to_bits() == t.to_bits()
            && self.x0.len() == x.len()
            && self
                .x0
                .iter()
                .zip(x)
                .all(|(a, b)| a.to_bits() == b.to_bits())
    }

    /// The planned nominal input of joint `i` at `t` (0 after the plan).
    pub fn input(&self, i: usize, t: f64) -> f64 {
        let tau = t - self.t0;
        if tau < 0.0 || tau >= self.params.time {
            return 0.0;
        }
        let jp = &self.joints[i];
        jp.u[jp.piece_at(tau, self.params.piece, false).0]
    }

    /// The planned nominal state `x = [q, q', qf, qf']` (n each) and input `u` of every
    /// joint at `t` while the plan lasts (`t0 <= t < t0 + time`: returns true); outside it
    /// returns false and leaves `x`, `u` as they were. `q`, `q'` are those of
    /// [`StartPlan::eval`], `u` that of [`StartPlan::input`].
    pub fn planned(&mut self, t: f64, x: &mut [f64], u: &mut [f64]) -> bool {
        let p = &self.params;
        let tau = t - self.t0;
        if tau < 0.0 || tau >= p.time {
            return false;
        }
        let n = self.joints.len();
        for (i, jp) in self.joints.iter_mut().enumerate() {
            // A sample on a piece boundary (up to the rounding of the master's time)
            // takes the piece that begins there: its input is the one held over the
            // next step.
            let (k, s) = jp.piece_at(tau, p.piece, true);
            let z = jp.transitions.get(&jp.m, s) * jp.z[k];
            for m in 0..4 {
                x[m * n + i] = z[m];
            }
            u[i] = jp.u[k];
        }
        true
    }

    /// Shaped reference `q_cmd`, `q_cmd'`, `q_cmd''` of every joint at `t`.
    pub fn eval(&mut self, t: f64, q: &mut [f64], dq: &mut [f64], ddq: &mut [f64]) {
        let p = &self.params;
        let tau = (t - self.t0).max(0.0);
        for (i, jp) in self.joints.iter_mut().enumerate() {
            if tau < p.time {
                let (k, s) = jp.piece_at(tau, p.piece, false);
                let z = jp.transitions.get(&jp.m, s) * jp.z[k];
                let dz = jp.m * z;
                q[i] = z[0];
                dq[i] = z[1];
                ddq[i] = dz[1];
            } else {
                let d = jp.reference.derivatives(t);
                let tb = p.time / 5.0;
                let x = (tau - p.time) / tb;
                let (w, dw, ddw) = if x >= 1.0 {
                    (0.0, 0.0, 0.0)
                } else {
                    // w = 1 - (10 x^3 - 15 x^4 + 6 x^5)
                    (
                        1.0 - x * x * x * (10.0 - 15.0 * x + 6.0 * x * x),
                        -30.0 * x * x * (1.0 - x) * (1.0 - x) / tb,
                        -60.0 * x * (1.0 - x) * (1.0 - 2.0 * x) / (tb * tb),
                    )
                };
                let s = tau - p.time;
                let r = jp.r0 + jp.r1 * s;
                q[i] = d[0] + w * r;
                dq[i] = d[1] + dw * r + w * jp.r1;
                ddq[i] = d[2] + ddw * r + 2.0 * dw * jp.r1;
            }
        }
    }

    /// Time from which `q_cmd = q_d` exactly.
    pub fn joined_at(&self) -> f64 {
        self.t0 + 1.2 * self.params.time
    }

    /// Largest planned |u| of joint `i`.
    pub fn peak_input(&self, i: usize) -> f64 {
        self.joints[i].u.iter().fold(0.0, |a, b| a.max(b.abs()))
    }
}

impl StartPlan {
    /// The plan of the paper's single link ([`NominalJoint::paper`]) from rest
    /// at t0 = 0 with the default settings, towards `reference` under the
    /// torque limit `u_max`; an invalid limit is the error of [`StartPlan::new`].
    pub fn from_rest(reference: SineReference, u_max: f64) -> Result<Self, crate::ParamError> {
        Self::joint_from_rest(NominalJoint::paper(), reference, u_max)
    }

    /// The plan of one joint of nominal model `nominal` from rest at t0 = 0
    /// with the default settings, towards `reference` under the torque
    /// limit `u_max`; an invalid model or limit is the error of
    /// [`StartPlan::new`].
    pub fn joint_from_rest(
        nominal: NominalJoint,
        reference: SineReference,
        u_max: f64,
    ) -> Result<Self, crate::ParamError> {
        let z = [0.0];
        Self::new(
            &[nominal],
            &[reference],
            &[u_max],
            StartParams::default(),
            0.0,
            &z,
            &z,
            &z,
            &z,
        )
    }
}

/// Samples of the plan's tracking cost per piece.
const SUBSAMPLES: usize = 5;

/// The augmented dynamics of `z = [q, q', qf, qf', 1, u]`: the nominal joint
/// linearised at the measured angle `q0`.
fn dynamics(nom: &NominalJoint, q0: f64) -> M6 {
    let (i, j, k) = (nom.inertia, nom.j, nom.k);
    let (sq0, cq0) = q0.sin_cos();
    let mut m = M6::zeros();
    m[(0, 1)] = 1.0;
    m[(1, 0)] = -(k + nom.mgl * cq0) / i;
    m[(1, 1)] = -nom.fv / i;
    m[(1, 2)] = k / i;
    m[(1, 4)] = -nom.mgl * (sq0 - q0 * cq0) / i;
    m[(2, 3)] = 1.0;
    m[(3, 0)] = k / j;
    m[(3, 2)] = -k / j;
    m[(3, 3)] = -nom.b / j;
    m[(3, 5)] = 1.0 / j;
    m
}

fn plan_joint(
    nom: &NominalJoint,
    reference: &SineReference,
    limit: f64,
    p: &StartParams,
    t0: f64,
    x0: [f64; 4],
) -> JointPlan {
    let (i, k) = (nom.inertia, nom.k);
    let (sq0, cq0) = x0[0].sin_cos();
    let m = dynamics(nom, x0[0]);

    let pieces = p.pieces();
    const SUB: usize = SUBSAMPLES;
    let rows = pieces * SUB;
    let hs = p.piece / SUB as f64;
    let phi_s = expm(&m, hs);
    // Free response (input 0) and unit-piece response at the samples.
    let mut free = vec![V6::zeros(); rows + 1];
    let mut z = V6::new(x0[0], x0[1], x0[2], x0[3], 1.0, 0.0);
    for row in free.iter_mut() {
        *row = z;
        z = phi_s * z;
    }
    let mut unit = vec![V6::zeros(); rows + 1];
    let mut z = V6::new(0.0, 0.0, 0.0, 0.0, 0.0, 1.0);
    for (r, row) in unit.iter_mut().enumerate() {
        if r == SUB {
            z[5] = 0.0;
        }
        *row = z;
        z = phi_s * z;
    }
    // Least squares in the scaled input w = u / limit.
    let qd: Vec<f64> = (0..rows)
        .map(|r| reference.derivatives(t0 + r as f64 * hs)[0])
        .collect();
    let t_end = t0 + p.time;
    let d = reference.derivatives(t_end);
    // State on the requested trajectory at T, by the nominal model's inverse dynamics.
    let grav = |q: f64| nom.mgl * (sq0 + cq0 * (q - x0[0]));
    let qf_d = d[0] + (i * d[2] + nom.fv * d[1] + grav(d[0])) / k;
    let dqf_d = d[1] + (i * d[3] + nom.fv * d[2] + nom.mgl * cq0 * d[1]) / k;
    let x_d = [d[0], d[1], qf_d, dqf_d];
    let w_term = 1e3 * rows as f64;
    let mut hmat = vec![0.0; pieces * pieces];
    let mut f = vec![0.0; pieces];
    let g = |row: usize, col: usize| -> f64 {
        let s = col * SUB;
        if row >= s {
            unit[row - s][0] * limit
        } else {
            0.0
        }
    };
    // H[a][b] (b >= a) sums g(r, a) g(r, b) over r >= b SUB, i.e.
    // unit[j + (b - a) SUB] unit[j] over j < rows - b SUB: for each lag
    // d = b - a one running sum over j gives every H[a][a + d] (the same
    // additions in the same order as summing each entry alone).
    let mut lagged = vec![vec![0.0; pieces]; pieces];
    for d in 0..pieces {
        let mut s = 0.0;
        let mut j = 0;
        for b in (d..pieces).rev() {
            let len = rows - b * SUB;
            while j < len {
                s += g(j + b * SUB, b - d) * g(j + b * SUB, b);
                j += 1;
            }
            lagged[d][b - d] = s;
        }
    }
    for a in 0..pieces {
        for b in a..pieces {
            let mut s = lagged[b - a][a];
            for m_ in 0..4 {
                s += w_term * unit[rows - a * SUB][m_] * unit[rows - b * SUB][m_] * limit * limit;
            }
            hmat[a * pieces + b] = s;
            hmat[b * pieces + a] = s;
        }
        let mut s = 0.0;
        for r in (a * SUB)..rows {
            s += g(r, a) * (qd[r] - free[r][0]);
        }
        for m_ in 0..4 {
            s += w_term * unit[rows - a * SUB][m_] * limit * (x_d[m_] - free[rows][m_]);
        }
        f[a] = s;
    }
    // Torque-rate penalty rho int u'^2 dt ~ rho / piece sum (u_j - u_{j-1})^2, divided by
    // the sample spacing like the tracking term; u_{-1} = the spring torque at the start.
    let wr = p.smoothing / (p.piece * hs) * limit * limit;
    if wr > 0.0 {
        let u_prev = k * (x0[2] - x0[0]) / limit;
        for a in 0..pieces {
            hmat[a * pieces + a] += if a + 1 < pieces { 2.0 * wr } else { wr };
            if a + 1 < pieces {
                hmat[a * pieces + a + 1] -= wr;
                hmat[(a + 1) * pieces + a] -= wr;
            }
        }
        f[0] += wr * u_prev;
    }
    let mean_diag = (0..pieces).map(|a| hmat[a * pieces + a]).sum::<f64>() / pieces as f64;
    for a in 0..pieces {
        hmat[a * pieces + a] += 1e-9 * mean_diag;
    }
    let w = box_qp(&hmat, &f, pieces);
    let u: Vec<f64> = w.iter().map(|x| x * limit).collect();
    // States at the piece boundaries, exactly.
    let phi_p = expm(&m, p.piece);
    let mut zs = Vec::with_capacity(pieces + 1);
    let mut z = V6::new(x0[0], x0[1], x0[2], x0[3], 1.0, 0.0);
    for &uk in &u {
        z[5] = uk;
        zs.push(z);
        z = phi_p * z;
    }
    z[5] = 0.0;
    zs.push(z);
    let r0 = z[0] - d[0];
    let r1 = z[1] - d[1];
    JointPlan {
        m,
        reference: *reference,
        u,
        z: zs,
        r0,
        r1,
        transitions: Transitions::default(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn expm_matches_known_rotation_and_decay() {
        let mut m = M6::zeros();
        m[(0, 1)] = 1.0;
        m[(1, 0)] = -4.0; // x'' = -4 x: cos 2t
        m[(2, 2)] = -3.0;
        let e = expm(&m, 0.7);
        assert!((e[(0, 0)] - (1.4f64).cos()).abs() < 1e-13);
        assert!((e[(0, 1)] - (1.4f64).sin() / 2.0).abs() < 1e-13);
        assert!((e[(2, 2)] - (-2.1f64).exp()).abs() < 1e-13);
        let e = expm(&m, 50.0);
        assert!((e[(0, 0)] - (100.0f64).cos()).abs() < 1e-9);
    }

    /// The textbook dot-product (Cholesky-Crout) factor and substitutions:
    /// the order of operations the right-looking [`cholesky`] and
    /// [`chol_solve`] keep.
    fn dot_product_solve(a: &[f64], n: usize, b: &[f64]) -> Vec<f64> {
        let mut l = a.to_vec();
        for j in 0..n {
            let mut d = l[j * n + j];
            for k in 0..j {
                d -= l[j * n + k] * l[j * n + k];
            }
            let d = d.max(1e-300).sqrt();
            l[j * n + j] = d;
            for i in j + 1..n {
                let mut s = l[i * n + j];
                for k in 0..j {
                    s -= l[i * n + k] * l[j * n + k];
                }
                l[i * n + j] = s / d;
            }
        }
        let mut x = vec![0.0; n];
        for i in 0..n {
            let mut s = b[i];
            for k in 0..i {
                s -= l[i * n + k] * x[k];
            }
            x[i] = s / l[i * n + i];
        }
        for i in (0..n).rev() {
            let mut s = x[i];
            for k in i + 1..n {
                s -= l[k * n + i] * x[k];
            }
            x[i] = s / l[i * n + i];
        }
        x
    }

    #[test]
    fn factor_and_products_are_those_of_the_textbook_order_to_the_bit() {
        let mut rng = crate::SplitMix64::new(7);
        for n in [1, 2, 3, 5, 8, 31, 100] {
            // H = G G^T + n I, symmetric positive definite.
            let g: Vec<f64> = (0..n * n).map(|_| rng.next_f64() - 0.5).collect();
            let mut h = vec![0.0; n * n];
            for i in 0..n {
                for j in 0..n {
                    h[i * n + j] = (0..n).map(|k| g[i * n + k] * g[j * n + k]).sum::<f64>();
                }
                h[i * n + i] += n as f64;
            }
            let b: Vec<f64> = (0..n).map(|_| rng.next_f64() - 0.5).collect();
            let mut l = h.clone();
            cholesky(&mut l, n);
            let mut x = vec![0.0; n];
            chol_solve(&l, n, &b, &mut x);
            let want = dot_product_solve(&h, n, &b);
            for i in 0..n {
                assert_eq!(x[i].to_bits(), want[i].to_bits(), "n = {n}, x[{i}]");
            }
            let mut y = vec![0.0; n];
            mat_vec(&h, n, &b, &mut y);
            for i in 0..n {
                let want: f64 = (0..n).map(|j| h[i * n + j] * b[j]).sum();
                assert_eq!(y[i].to_bits(), want.to_bits(), "n = {n}, (H b)[{i}]");
            }
        }
    }

    #[test]
    fn box_qp_matches_hand_solutions() {
        // min 1/2 (u0^2 + u1^2) - 2 u0 + 0.5 u1: u0 = 2 -> clipped to 1; u1 = -0.5
        let u = box_qp(&[1.0, 0.0, 0.0, 1.0], &[2.0, -0.5], 2);
        assert!(
            (u[0] - 1.0).abs() < 1e-9 && (u[1] + 0.5).abs() < 1e-9,
            "{u:?}"
        );
        // coupled: H = [[2, 1], [1, 2]], f = [3, -3]: unconstrained u = [3, -3]; optimum at the corner
        let u = box_qp(&[2.0, 1.0, 1.0, 2.0], &[3.0, -3.0], 2);
        assert!(
            (u[0] - 1.0).abs() < 1e-9 && (u[1] + 1.0).abs() < 1e-9,
            "{u:?}"
        );
        // coupled with one bound active: H = [[1, 0.9], [0.9, 1]], f = [2, 0]
        // u0 = 1 active, then u1 = -0.9 (interior)
        let u = box_qp(&[1.0, 0.9, 0.9, 1.0], &[2.0, 0.0], 2);
        assert!(
            (u[0] - 1.0).abs() < 1e-9 && (u[1] + 0.9).abs() < 1e-8,
            "{u:?}"
        );
    }

    fn nominal_plan(u_max: f64) -> StartPlan {
        StartPlan::from_rest(SineReference::default(), u_max).unwrap()
    }

    /// q_cmd and q_cmd' are continuous at the plan's end and at the end of the fade.
    fn assert_joins_continuously(plan: &mut StartPlan) {
        let mut ddq = [0.0];
        for &t in &[0.5, 0.6] {
            let (mut a, mut da, mut b, mut db) = ([0.0], [0.0], [0.0], [0.0]);
            plan.eval(t - 1e-9, &mut a, &mut da, &mut ddq);
            plan.eval(t + 1e-9, &mut b, &mut db, &mut ddq);
            assert!(
                (a[0] - b[0]).abs() < 1e-7,
                "q jump at {t}: {} {}",
                a[0],
                b[0]
            );
            assert!((da[0] - db[0]).abs() < 1e-5, "q' jump at {t}");
        }
    }

    #[test]
    fn plan_starts_at_rest_respects_the_margin_and_joins_q_d() {
        let mut plan = nominal_plan(50.0);
        assert!(plan.peak_input(0) <= 45.0 + 1e-9);
        assert!(plan.peak_input(0) > 44.0, "the catch-up uses the budget");
        let (mut q, mut dq, mut ddq) = ([0.0], [0.0], [0.0]);
        plan.eval(0.0, &mut q, &mut dq, &mut ddq);
        assert_eq!((q[0], dq[0]), (0.0, 0.0));
        assert_joins_continuously(&mut plan);
        plan.eval(0.5, &mut q, &mut dq, &mut ddq);
        assert!((q[0] - 1.0f64.sin()).abs() < 1e-4, "joined: {}", q[0]);
        plan.eval(0.7, &mut q, &mut dq, &mut ddq);
        assert_eq!(q[0], (1.4f64).sin());
        assert_eq!(dq[0], 2.0 * (1.4f64).cos());
    }

    #[test]
    fn plan_cost_is_close_to_the_bounded_least_squares_optimum() {
        // python/flexjoint_fmu/floor.py: floor(45 N m) = 8.10e-5 over 10 s; the plan's own
        // deviation from q_d must be within 1 % of it.
        let mut plan = nominal_plan(50.0);
        let (mut q, mut dq, mut ddq) = ([0.0], [0.0], [0.0]);
        let mut se = 0.0;
        for k in 0..100_000 {
            let t = k as f64 * 1e-4;
            plan.eval(t, &mut q, &mut dq, &mut ddq);
            se += (q[0] - (2.0 * t).sin()).powi(2);
        }
        let mse = se / 1e5;
        assert!(mse > 8.0e-5 && mse < 8.2e-5, "plan MSE {mse:e}");
    }

    #[test]
    fn derivatives_are_consistent() {
        let mut plan = nominal_plan(50.0);
        let (mut q, mut dq, mut ddq) = ([0.0], [0.0], [0.0]);
        let (mut qp, mut dqp, mut qm, mut dqm) = ([0.0], [0.0], [0.0], [0.0]);
        for &t in &[0.0123, 0.2, 0.47, 0.55, 0.58] {
            let e = 1e-7;
            plan.eval(t, &mut q, &mut dq, &mut ddq);
            plan.eval(t + e, &mut qp, &mut dqp, &mut [0.0]);
            plan.eval(t - e, &mut qm, &mut dqm, &mut [0.0]);
            assert!(((qp[0] - qm[0]) / (2.0 * e) - dq[0]).abs() < 1e-5, "t {t}");
            assert!(
                ((dqp[0] - dqm[0]) / (2.0 * e) - ddq[0]).abs() < 1e-3 * (1.0 + ddq[0].abs()),
                "t {t}"
            );
        }
    }

    #[test]
    fn a_nominal_model_too_fast_for_the_piece_is_refused_by_name_not_planned() {
        // nom_K = 1e300 makes the rates infinite: the exponential's squarings
        // would not end. The plan is refused naming the joint's nom_K.
        let mut stiff = NominalJoint::paper();
        stiff.k = 1e300;
        let e = StartPlan::joint_from_rest(stiff, SineReference::default(), 50.0).unwrap_err();
        assert_eq!((e.variable, e.joint), ("nom_K", Some(0)), "{e}");
        assert!(e.to_string().contains("too fast for the start plan"), "{e}");
    }

    #[test]
    fn validation_names_the_variable() {
        let bad = StartParams {
            margin: 1.5,
            ..StartParams::default()
        };
        assert_eq!(bad.validate().unwrap_err().variable, "start_margin");
        let bad = StartParams {
            piece: 0.3,
            ..StartParams::default()
        };
        assert_eq!(bad.validate().unwrap_err().variable, "start_piece");
    }

    #[test]
    fn plan_joins_a_two_sine_reference() {
        let r = SineReference::two_sines();
        let mut plan = StartPlan::from_rest(r, 50.0).unwrap();
        assert!(plan.peak_input(0) <= 45.0 + 1e-9);
        let (mut q, mut dq, mut ddq) = ([0.0], [0.0], [0.0]);
        assert_joins_continuously(&mut plan);
        plan.eval(0.5, &mut q, &mut dq, &mut ddq);
        let (qd, dqd, _) = r.eval(0.5);
        assert!((q[0] - qd).abs() < 1e-4 && (dq[0] - dqd).abs() < 1e-3);
        for &t in &[0.61, 1.0, 7.3] {
            plan.eval(t, &mut q, &mut dq, &mut ddq);
            assert_eq!((q[0], dq[0], ddq[0]), r.eval(t), "t {t}");
        }
        // The plan's own deviation from q_d over 10 s against the floor of this reference
        // at 45 N m (`python -m flexjoint_fmu.floor --reference two-sines --u-max 45 --piece 1e-3
        // --horizon 0.5`: 8.287e-5, attained to 4 digits); the plan (5 ms pieces, the
        // torque-rate term) may cost up to 2 % more.
        const FLOOR_TWO_SINES_45: f64 = 8.287e-5;
        let mut se = 0.0;
        for k in 0..100_000 {
            let t = k as f64 * 1e-4;
            plan.eval(t, &mut q, &mut dq, &mut ddq);
            se += (q[0] - r.eval(t).0).powi(2);
        }
        let mse = se / 1e5;
        assert!(
            mse > FLOOR_TWO_SINES_45 && mse < 1.02 * FLOOR_TWO_SINES_45,
            "plan MSE {mse:e}"
        );
    }

    #[test]
    fn planned_state_and_input_are_the_plans() {
        let mut plan = nominal_plan(50.0);
        let (mut x, mut u) = ([0.0; 4], [0.0]);
        let (mut q, mut dq, mut ddq) = ([0.0], [0.0], [0.0]);
        for &t in &[0.0, 0.0123, 0.2, 0.4999] {
            assert!(plan.planned(t, &mut x, &mut u));
            plan.eval(t, &mut q, &mut dq, &mut ddq);
            assert!(
                (x[0] - q[0]).abs() < 1e-12 && (x[1] - dq[0]).abs() < 1e-10,
                "t {t}"
            );
            assert_eq!(u[0], plan.input(0, t));
            // the nominal model's link equation holds along the plan:
            // I q'' = K (qf - q) - Mgl q - Fv q' (linearised at q0 = 0)
            let nom = NominalJoint::paper();
            let rhs = nom.k * (x[2] - x[0]) - nom.mgl * x[0] - nom.fv * x[1];
            assert!((nom.inertia * ddq[0] - rhs).abs() < 1e-9, "t {t}");
        }
        // on a piece boundary reached by accumulated steps (100 x 1e-4 = 0.00999..),
        // the piece that begins there
        let t: f64 = (0..100).fold(0.0, |t, _| t + 1e-4);
        assert!(t < 0.01);
        plan.planned(t, &mut x, &mut u);
        assert_eq!(u[0], plan.input(0, 0.01 + 1e-12));
        assert_ne!(u[0], plan.input(0, t));
        // after the plan: false, outputs untouched
        let (mut x2, mut u2) = ([9.0; 4], [9.0]);
        assert!(!plan.planned(0.5, &mut x2, &mut u2));
        assert_eq!((x2, u2), ([9.0; 4], [9.0]));
    }
}
