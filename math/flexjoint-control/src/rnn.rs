//! Three-layer recurrent neural network of section 3 (eqs. 6-20).

use crate::rng::SplitMix64;

#[inline]
fn sigmoid(x: f64) -> f64 {
    1.0 / (1.0 + (-x).exp())
}

/// Whether every entry of `x` is finite, without a branch per entry: `v - v`
/// is 0 for a finite `v` and NaN otherwise, and a NaN survives any sum, so
/// four running sums (in any order) are 0 exactly when all entries are finite.
#[allow(clippy::eq_op)] // `v - v` is the test itself, not a slip
fn all_finite(x: &[f64]) -> bool {
    let mut acc = [0.0_f64; 4];
    let mut chunks = x.chunks_exact(4);
    for c in &mut chunks {
        for (a, &v) in acc.iter_mut().zip(c) {
            *a += v - v;
        }
    }
    for &v in chunks.remainder() {
        acc[0] += v - v;
    }
    acc.iter().sum::<f64>() == 0.0
}

/// Half-widths of the uniform initial weight distributions, per parameter block.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InitScales {
    /// Output weights omega ~ U(-omega, omega).
    pub omega: f64,
    /// Input-to-hidden weights vartheta ~ U(-vartheta, vartheta).
    pub vartheta: f64,
    /// Self-feedback weights alpha ~ U(-alpha, alpha).
    pub alpha: f64,
}

impl InitScales {
    /// The same half-width for all three blocks.
    pub fn uniform(a: f64) -> Self {
        Self {
            omega: a,
            vartheta: a,
            alpha: a,
        }
    }
}

/// Three-layer RNN `Upsilon(chi | theta)` with `n1` inputs, `n2` hidden and `n3` outputs.
///
/// * Layer 1 (eq. 6): `O1_i = sigmoid(chi_i)`.
/// * Layer 2 (eq. 7): `net_j = alpha_j O2_j(N-1) + sum_i vartheta_ij O1_i`,
///   `O2_j = sigmoid(net_j)`. The paper's eq. (7) writes the sum over "chi2_i",
///   the inputs of the hidden layer; we take these to be the input-layer
///   outputs `O1_i` (the sigmoids of chi), as the layered structure of Fig. 2 implies.
/// * Layer 3 (eq. 8): `Y_k = sum_j omega_jk O2_j` (linear).
///
/// Parameters `theta = [omega; vartheta; alpha]` (eqs. 9-12), laid out as
/// `omega[k*n2 + j] = omega_jk`, `vartheta[j*n1 + i] = vartheta_ij`, `alpha[j]`.
///
/// **Recurrent path: truncated.** The Jacobian (eqs. 17-20) treats the previous
/// hidden output `O2(N-1)` as a constant input, so `d net_j / d alpha_j = O2_j(N-1)`
/// and no sensitivities are propagated through time. This is exactly the
/// Taylor expansion (16) of the map `Upsilon(chi | theta)` at a given hidden
/// state, which is what the Lyapunov argument behind the adaptive laws (37)-(38)
/// uses; it needs no extra state besides `O2(N-1)`, and with one network
/// iteration per 1e-4 s control step the recurrence settles far faster than the
/// plant moves, so the omitted through-time factor only rescales the (already
/// tuned) adaptation gain of the alpha block.
///
/// `forward` evaluates the network at the stored `O2(N-1)` without changing it;
/// `commit` then makes the new hidden output the state for the next iteration.
#[derive(Debug, Clone)]
pub struct RecurrentNet {
    n_in: usize,
    n_hidden: usize,
    n_out: usize,
    theta: Vec<f64>,
    /// O2(N-1): the hidden state (part of the controller state).
    hidden_prev: Vec<f64>,
    /// O1(N) of the last forward pass.
    o1: Vec<f64>,
    /// O2(N) of the last forward pass.
    o2: Vec<f64>,
}

impl RecurrentNet {
    /// Projections after an adaptation step: `|alpha_j| <= alpha_max` and
    /// `||omega_k|| <= omega_max` (scaled back onto the ball); an infinite
    /// bound is no projection.
    pub fn project(&mut self, alpha_max: f64, omega_max: f64) {
        if alpha_max.is_finite() {
            let r = self.alpha_range();
            for x in &mut self.theta_mut()[r] {
                *x = x.clamp(-alpha_max, alpha_max);
            }
        }
        if omega_max.is_finite() {
            let n2 = self.n_hidden();
            for k in 0..self.n_out() {
                let row = &mut self.theta_mut()[k * n2..(k + 1) * n2];
                let norm = row.iter().map(|x| x * x).sum::<f64>().sqrt();
                if norm > omega_max {
                    let f = omega_max / norm;
                    row.iter_mut().for_each(|x| *x *= f);
                }
            }
        }
    }

    /// Network with all weights and the hidden state zero.
    pub fn new(n_in: usize, n_hidden: usize, n_out: usize) -> Self {
        let p = n_out * n_hidden + n_hidden * n_in + n_hidden;
        Self {
            n_in,
            n_hidden,
            n_out,
            theta: vec![0.0; p],
            hidden_prev: vec![0.0; n_hidden],
            o1: vec![0.0; n_in],
            o2: vec![0.0; n_hidden],
        }
    }

    /// Number of inputs n1.
    pub fn n_in(&self) -> usize {
        self.n_in
    }
    /// Number of hidden neurons n2.
    pub fn n_hidden(&self) -> usize {
        self.n_hidden
    }
    /// Number of outputs n3.
    pub fn n_out(&self) -> usize {
        self.n_out
    }
    /// Number of parameters `n3 n2 + n2 n1 + n2`.
    pub fn n_params(&self) -> usize {
        self.theta.len()
    }

    /// Index range of the omega block (output weights) in theta.
    pub fn omega_range(&self) -> std::ops::Range<usize> {
        0..self.n_out * self.n_hidden
    }
    /// Index range of the vartheta block (input-to-hidden weights) in theta.
    pub fn vartheta_range(&self) -> std::ops::Range<usize> {
        let a = self.n_out * self.n_hidden;
        a..a + self.n_hidden * self.n_in
    }
    /// Index range of the alpha block (self-feedback weights) in theta.
    pub fn alpha_range(&self) -> std::ops::Range<usize> {
        let a = self.n_out * self.n_hidden + self.n_hidden * self.n_in;
        a..a + self.n_hidden
    }

    /// Parameter vector theta.
    pub fn theta(&self) -> &[f64] {
        &self.theta
    }
    /// Mutable parameter vector theta.
    pub fn theta_mut(&mut self) -> &mut [f64] {
        &mut self.theta
    }
    /// Hidden state O2(N-1).
    pub fn hidden_state(&self) -> &[f64] {
        &self.hidden_prev
    }
    /// Mutable hidden state O2(N-1).
    pub fn hidden_state_mut(&mut self) -> &mut [f64] {
        &mut self.hidden_prev
    }
    /// Hidden output O2(N) of the last forward pass.
    pub fn hidden_output(&self) -> &[f64] {
        &self.o2
    }

    /// Draws theta from `rng` block by block (omega, vartheta, alpha) and zeroes the hidden state.
    pub fn init_random(&mut self, rng: &mut SplitMix64, scales: InitScales) {
        let (om, vt, al) = (
            self.omega_range(),
            self.vartheta_range(),
            self.alpha_range(),
        );
        for x in &mut self.theta[om] {
            *x = rng.symmetric(scales.omega);
        }
        for x in &mut self.theta[vt] {
            *x = rng.symmetric(scales.vartheta);
        }
        for x in &mut self.theta[al] {
            *x = rng.symmetric(scales.alpha);
        }
        self.hidden_prev.fill(0.0);
    }

    /// Evaluates `y = Upsilon(chi | theta)` at the stored hidden state (which is not changed).
    pub fn forward(&mut self, chi: &[f64], y: &mut [f64]) {
        assert_eq!(chi.len(), self.n_in);
        assert_eq!(y.len(), self.n_out);
        for (o, &c) in self.o1.iter_mut().zip(chi) {
            *o = sigmoid(c);
        }
        let (omega, vartheta, alpha) = (
            &self.theta[self.omega_range()],
            &self.theta[self.vartheta_range()],
            &self.theta[self.alpha_range()],
        );
        for (((o2, row), &a), &prev) in self
            .o2
            .iter_mut()
            .zip(vartheta.chunks_exact(self.n_in))
            .zip(alpha)
            .zip(&self.hidden_prev)
        {
            let mut net = a * prev;
            for (w, o) in row.iter().zip(&self.o1) {
                net += w * o;
            }
            *o2 = sigmoid(net);
        }
        for (yk, w) in y.iter_mut().zip(omega.chunks_exact(self.n_hidden)) {
            *yk = w.iter().zip(&self.o2).map(|(a, b)| a * b).sum();
        }
    }

    /// `out = (dY/dtheta)^T s` at the last forward pass (truncated recurrent path).
    ///
    /// This is the direction of the adaptive laws (37)-(38), computed without
    /// forming the `n3 x P` Jacobian.
    pub fn jacobian_transpose_mul(&self, s: &[f64], out: &mut [f64]) {
        assert_eq!(s.len(), self.n_out);
        assert_eq!(out.len(), self.theta.len());
        let n2 = self.n_hidden;
        let vt0 = self.vartheta_range().start;
        let al0 = self.alpha_range().start;
        for (k, &sk) in s.iter().enumerate() {
            for j in 0..n2 {
                out[k * n2 + j] = self.o2[j] * sk;
            }
        }
        for j in 0..n2 {
            // sum_k omega_jk s_k * sigmoid'(net_j)
            let mut g = 0.0;
            for (k, &sk) in s.iter().enumerate() {
                g += self.theta[k * n2 + j] * sk;
            }
            g *= self.o2[j] * (1.0 - self.o2[j]);
            for i in 0..self.n_in {
                out[vt0 + j * self.n_in + i] = g * self.o1[i];
            }
            out[al0 + j] = g * self.hidden_prev[j];
        }
    }

    /// One forward-Euler step of the adaptive laws (37)-(38) written into
    /// `out`: `out = theta + h rate (dY/dtheta)^T s` at the last forward pass,
    /// element by element with the same operations in the same order as
    /// [`Self::jacobian_transpose_mul`] followed by that update (so the result
    /// is bit for bit the same), in one pass without the intermediate vector.
    /// Returns whether every entry of `out` is finite; the caller commits
    /// `out` with [`Self::swap_theta`] only then.
    pub fn adapted_into(&self, s: &[f64], h: f64, rate: &[f64], out: &mut [f64]) -> bool {
        let p = self.theta.len();
        assert_eq!(s.len(), self.n_out);
        assert_eq!(rate.len(), p);
        assert_eq!(out.len(), p);
        let (n1, n2) = (self.n_in, self.n_hidden);
        let (a, b) = (self.vartheta_range().start, self.alpha_range().start);
        let (th_om, th_rest) = self.theta.split_at(a);
        let (th_vt, th_al) = th_rest.split_at(b - a);
        let (r_om, r_rest) = rate.split_at(a);
        let (r_vt, r_al) = r_rest.split_at(b - a);
        let (o_om, o_rest) = out.split_at_mut(a);
        let (o_vt, o_al) = o_rest.split_at_mut(b - a);
        // omega_jk: dY_k/d omega_jk = O2_j.
        for (((o_row, th_row), r_row), &sk) in o_om
            .chunks_exact_mut(n2)
            .zip(th_om.chunks_exact(n2))
            .zip(r_om.chunks_exact(n2))
            .zip(s)
        {
            for (((o, &th), &r), &o2) in o_row.iter_mut().zip(th_row).zip(r_row).zip(&self.o2) {
                *o = th + h * r * (o2 * sk);
            }
        }
        // vartheta_ij and alpha_j: through sigmoid'(net_j) sum_k omega_jk s_k.
        for (j, ((o_row, th_row), r_row)) in o_vt
            .chunks_exact_mut(n1)
            .zip(th_vt.chunks_exact(n1))
            .zip(r_vt.chunks_exact(n1))
            .enumerate()
        {
            let mut g = 0.0;
            for (k, &sk) in s.iter().enumerate() {
                g += th_om[k * n2 + j] * sk;
            }
            g *= self.o2[j] * (1.0 - self.o2[j]);
            for (((o, &th), &r), &o1) in o_row.iter_mut().zip(th_row).zip(r_row).zip(&self.o1) {
                *o = th + h * r * (g * o1);
            }
            o_al[j] = th_al[j] + h * r_al[j] * (g * self.hidden_prev[j]);
        }
        all_finite(out)
    }

    /// Makes `theta` (of the same length, e.g. filled by
    /// [`Self::adapted_into`]) the parameter vector and hands the old one
    /// back in it: a commit without a copy.
    pub fn swap_theta(&mut self, theta: &mut Vec<f64>) {
        assert_eq!(theta.len(), self.theta.len());
        std::mem::swap(&mut self.theta, theta);
    }

    /// Full Jacobian `dY/dtheta` (eqs. 17-20), row-major `n3 x P`, at the last forward pass.
    pub fn jacobian(&self, out: &mut [f64]) {
        let p = self.theta.len();
        assert_eq!(out.len(), self.n_out * p);
        let mut e = vec![0.0; self.n_out];
        for k in 0..self.n_out {
            e.fill(0.0);
            e[k] = 1.0;
            self.jacobian_transpose_mul(&e, &mut out[k * p..(k + 1) * p]);
        }
    }

    /// Makes the last forward pass's hidden output the new hidden state: O2(N-1) <- O2(N).
    pub fn commit(&mut self) {
        self.hidden_prev.copy_from_slice(&self.o2);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn random_net(seed: u64) -> RecurrentNet {
        let mut net = RecurrentNet::new(5, 4, 2);
        let mut rng = SplitMix64::new(seed);
        net.init_random(&mut rng, InitScales::uniform(1.5));
        for h in net.hidden_state_mut() {
            *h = rng.next_f64();
        }
        net
    }

    /// The input the Jacobian tests evaluate the network at.
    const CHI: [f64; 5] = [0.3, -1.2, 0.8, 2.0, -0.4];

    /// `random_net(seed)` after a forward pass at [`CHI`], and its Jacobian
    /// (2 x n_params, row-major).
    fn evaluated_net(seed: u64) -> (RecurrentNet, Vec<f64>) {
        let mut net = random_net(seed);
        let mut y = [0.0; 2];
        net.forward(&CHI, &mut y);
        let mut jac = vec![0.0; 2 * net.n_params()];
        net.jacobian(&mut jac);
        (net, jac)
    }

    #[test]
    fn layout_and_sizes() {
        let net = RecurrentNet::new(5, 4, 2);
        assert_eq!(net.n_params(), 2 * 4 + 4 * 5 + 4);
        assert_eq!(net.omega_range(), 0..8);
        assert_eq!(net.vartheta_range(), 8..28);
        assert_eq!(net.alpha_range(), 28..32);
    }

    #[test]
    fn forward_matches_hand_computation() {
        // n1 = 1, n2 = 1, n3 = 1: y = w * sig(a*h + v*sig(chi)).
        let mut net = RecurrentNet::new(1, 1, 1);
        net.theta_mut().copy_from_slice(&[2.0, 0.5, -1.0]);
        net.hidden_state_mut()[0] = 0.3;
        let mut y = [0.0];
        net.forward(&[0.7], &mut y);
        let o1 = 1.0 / (1.0 + (-0.7f64).exp());
        let o2 = 1.0 / (1.0 + (-(-0.3 + 0.5 * o1)).exp());
        assert!((y[0] - 2.0 * o2).abs() < 1e-15);
        // hidden state unchanged until commit
        assert_eq!(net.hidden_state()[0], 0.3);
        net.commit();
        assert_eq!(net.hidden_state()[0], o2);
    }

    #[test]
    fn jacobian_matches_central_differences_all_blocks() {
        let (net, jac) = evaluated_net(11);
        let p = net.n_params();
        let hstep = 1e-6;
        let mut yp = [0.0; 2];
        let mut ym = [0.0; 2];
        let blocks = [net.omega_range(), net.vartheta_range(), net.alpha_range()];
        for (b, range) in blocks.iter().enumerate() {
            let mut max_abs = 0.0f64;
            for idx in range.clone() {
                let mut pert = net.clone();
                pert.theta_mut()[idx] += hstep;
                pert.forward(&CHI, &mut yp);
                let mut pert = net.clone();
                pert.theta_mut()[idx] -= hstep;
                pert.forward(&CHI, &mut ym);
                for k in 0..2 {
                    let fd = (yp[k] - ym[k]) / (2.0 * hstep);
                    let an = jac[k * p + idx];
                    assert!(
                        (fd - an).abs() < 1e-8,
                        "block {b} idx {idx} k {k}: fd {fd} vs {an}"
                    );
                    max_abs = max_abs.max(an.abs());
                }
            }
            assert!(max_abs > 1e-3, "block {b} Jacobian is trivially zero");
        }
    }

    #[test]
    fn jacobian_transpose_mul_equals_jt_times_s() {
        let (net, jac) = evaluated_net(3);
        let p = net.n_params();
        let s = [0.7, -1.9];
        let mut g = vec![0.0; p];
        net.jacobian_transpose_mul(&s, &mut g);
        for i in 0..p {
            let want = jac[i] * s[0] + jac[p + i] * s[1];
            assert!((g[i] - want).abs() < 1e-14);
        }
    }

    /// The one-pass update is theta + h rate (J^T s) bit for bit, with J
    /// the full Jacobian of eqs. (17)-(20) (checked against finite
    /// differences above), for every block and per-parameter rates.
    #[test]
    fn adapted_into_is_the_euler_step_of_the_adaptive_law() {
        let (mut net, jac) = evaluated_net(7);
        let p = net.n_params();
        let s = [0.7, -1.9];
        let rate: Vec<f64> = (0..p).map(|i| 10.0 + 37.0 * i as f64).collect();
        let h = 1e-4;
        let mut g = vec![0.0; p];
        net.jacobian_transpose_mul(&s, &mut g);
        let want: Vec<f64> = (0..p)
            .map(|i| net.theta()[i] + h * rate[i] * g[i])
            .collect();
        let mut out = vec![f64::NAN; p];
        assert!(net.adapted_into(&s, h, &rate, &mut out));
        for i in 0..p {
            assert_eq!(out[i].to_bits(), want[i].to_bits(), "parameter {i}");
            let from_jac = net.theta()[i] + h * rate[i] * (jac[i] * s[0] + jac[p + i] * s[1]);
            assert!(
                (out[i] - from_jac).abs() <= 1e-15 * from_jac.abs().max(1.0),
                "parameter {i}"
            );
        }
        // Commit by swapping: the new vector is theta, the old one comes back.
        let old = net.theta().to_vec();
        net.swap_theta(&mut out);
        assert_eq!(net.theta(), &want[..]);
        assert_eq!(out, old);
    }

    /// An overflowing update is reported in any block, and theta is not touched.
    #[test]
    fn all_finite_finds_any_non_finite_entry_at_any_position() {
        for len in 0..10 {
            let clean: Vec<f64> = (0..len).map(|i| (i as f64 - 4.0) * 1e300).collect();
            assert!(all_finite(&clean), "{len}");
            for pos in 0..len {
                for bad in [f64::INFINITY, f64::NEG_INFINITY, f64::NAN] {
                    let mut x = clean.clone();
                    x[pos] = bad;
                    assert!(!all_finite(&x), "{len} {pos} {bad}");
                }
            }
        }
    }

    #[test]
    fn adapted_into_reports_a_non_finite_entry_in_each_block() {
        let mut net = random_net(9);
        let mut y = [0.0; 2];
        net.forward(&[0.1, 0.2, 0.3, 0.4, 0.5], &mut y);
        let p = net.n_params();
        let before = net.theta().to_vec();
        for range in [net.omega_range(), net.vartheta_range(), net.alpha_range()] {
            for idx in [range.start, range.end - 1] {
                let mut rate = vec![1.0; p];
                rate[idx] = f64::MAX;
                let mut out = vec![0.0; p];
                assert!(
                    !net.adapted_into(&[1e300, -1e300], 1.0, &rate, &mut out),
                    "{idx}"
                );
                assert!(!out[idx].is_finite());
                assert_eq!(out.iter().filter(|v| !v.is_finite()).count(), 1, "{idx}");
            }
        }
        assert_eq!(net.theta(), &before[..]);
    }

    #[test]
    fn omega_jacobian_is_block_sparse_eq18() {
        let mut net = random_net(5);
        let p = net.n_params();
        let mut y = [0.0; 2];
        net.forward(&[0.1, 0.2, 0.3, 0.4, 0.5], &mut y);
        let mut jac = vec![0.0; 2 * p];
        net.jacobian(&mut jac);
        // dY_0/d omega_j1 = 0 and dY_1/d omega_j0 = 0
        for j in 0..4 {
            assert_eq!(jac[4 + j], 0.0);
            assert_eq!(jac[p + j], 0.0);
            assert_eq!(jac[j], net.hidden_output()[j]);
        }
    }
}
