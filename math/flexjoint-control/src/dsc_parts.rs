//! The parts the paper's DSC ([`crate::RnnDsc`]) is built from: the inputs held between `output` and `advance`, the two
//! adaptive networks with their gradient laws, the filter start and the
//! layout of the serialized state.

use crate::dsc::{FilterInit, RnnDscParams};
use crate::rng::SplitMix64;
use crate::rnn::{InitScales, RecurrentNet};
use crate::state::{write_tag, StateSlice};
use crate::{check_finite, ControllerInputs, NonFinite};

/// `K` zero n-vectors (the per-stage signals and scratch of the DSC variants).
pub(crate) fn zeros<const K: usize>(n: usize) -> [Vec<f64>; K] {
    std::array::from_fn(|_| vec![0.0; n])
}

/// Number of per-joint input signals (q, q', q_f, q_f', q_d, q_d', q_d'').
const SIGNALS: usize = 7;

/// Writes the `blocks` (of one entry per joint each) one after another into
/// `out`, `out[k n + i] = blocks[k][i]`, joint by joint in one pass: for the
/// few joints of a robot that is cheaper than a copy call per block.
fn stack_into(out: &mut [f64], blocks: &[&[f64]]) {
    let n = out.len() / blocks.len();
    assert!(
        n * blocks.len() == out.len() && blocks.iter().all(|b| b.len() == n),
        "every block has one entry per joint"
    );
    for i in 0..n {
        for (k, b) in blocks.iter().enumerate() {
            out[k * n + i] = b[i];
        }
    }
}

/// The inputs of the last `output`, held over the following `advance`:
/// the time and `[q, q', q_f, q_f', q_d, q_d', q_d'']` (n each).
#[derive(Debug, Clone, Default)]
pub(crate) struct HeldInputs {
    n: usize,
    t: f64,
    values: Vec<f64>,
}

impl HeldInputs {
    pub(crate) fn new(n: usize) -> Self {
        Self {
            n,
            t: 0.0,
            values: vec![0.0; SIGNALS * n],
        }
    }

    /// Time of the held communication point.
    pub(crate) fn t(&self) -> f64 {
        self.t
    }

    pub(crate) fn store(&mut self, inp: &ControllerInputs) {
        self.t = inp.t;
        stack_into(
            &mut self.values,
            &[inp.q, inp.dq, inp.qf, inp.dqf, inp.q_d, inp.dq_d, inp.ddq_d],
        );
    }

    pub(crate) fn clear(&mut self) {
        self.t = 0.0;
        self.values.fill(0.0);
    }

    /// The held values as controller inputs.
    pub(crate) fn inputs(&self) -> ControllerInputs<'_> {
        ControllerInputs::from_stacked(self.t, &self.values, self.n)
    }
}

/// The two networks of the DSC: `H1hat(chi1)` with `chi1 = [q; q'; q_d]`
/// (step 2) and `H2hat(chi2)` with `chi2 = [q; q'; q_f; q_f'; q_d]` (step 4),
/// their per-parameter adaptation rates (`Gamma_i` times the block
/// multiplier) and the projections applied after every change of the weights.
#[derive(Debug, Clone)]
pub(crate) struct AdaptiveNets {
    pub(crate) net1: RecurrentNet,
    pub(crate) net2: RecurrentNet,
    rate1: Vec<f64>,
    rate2: Vec<f64>,
    chi1: Vec<f64>,
    chi2: Vec<f64>,
    /// The adapted weights of the running step, committed only when finite.
    next1: Vec<f64>,
    next2: Vec<f64>,
    alpha_max: f64,
    omega_max: f64,
    init: InitScales,
    seed: u64,
}

impl AdaptiveNets {
    /// The networks of `p` with the adaptation gains `Gamma1 = p.gamma1`,
    /// `Gamma2 = p.gamma2` (weights not drawn yet: see [`AdaptiveNets::reset`]).
    pub(crate) fn new(p: &RnnDscParams) -> Self {
        let n = p.n;
        let net1 = RecurrentNet::new(3 * n, p.hidden, n);
        let net2 = RecurrentNet::new(5 * n, p.hidden, n);
        Self {
            rate1: Self::rates(&net1, p, p.gamma1),
            rate2: Self::rates(&net2, p, p.gamma2),
            chi1: vec![0.0; 3 * n],
            chi2: vec![0.0; 5 * n],
            next1: vec![0.0; net1.n_params()],
            next2: vec![0.0; net2.n_params()],
            net1,
            net2,
            alpha_max: p.alpha_max,
            omega_max: p.omega_max,
            init: p.init,
            seed: p.seed,
        }
    }

    /// Per-weight adaptation rates of `net` for the gain `g`: `g` times the
    /// per-layer multipliers of `p`.
    fn rates(net: &RecurrentNet, p: &RnnDscParams, g: f64) -> Vec<f64> {
        let mut r = vec![0.0; net.n_params()];
        r[net.omega_range()].fill(g * p.gain_omega);
        r[net.vartheta_range()].fill(g * p.gain_vartheta);
        r[net.alpha_range()].fill(g * p.gain_alpha);
        r
    }

    /// Sets the adaptation gains to `Gamma1 = g1`, `Gamma2 = g2` (the weights
    /// carry over).
    pub(crate) fn set_gains(&mut self, p: &RnnDscParams, g1: f64, g2: f64) {
        self.rate1 = Self::rates(&self.net1, p, g1);
        self.rate2 = Self::rates(&self.net2, p, g2);
    }

    /// Initial weights drawn from the seed (network 1 first), projected; hidden states zero.
    pub(crate) fn reset(&mut self) {
        let mut rng = SplitMix64::new(self.seed);
        self.net1.init_random(&mut rng, self.init);
        self.net2.init_random(&mut rng, self.init);
        self.project();
    }

    /// `|alpha_j| <= alpha_max`, `||omega_k|| <= omega_max` on both networks.
    fn project(&mut self) {
        self.net1.project(self.alpha_max, self.omega_max);
        self.net2.project(self.alpha_max, self.omega_max);
    }

    /// `H1hat(chi1)` at the held hidden state.
    pub(crate) fn h1(&mut self, inp: &ControllerInputs, out: &mut [f64]) {
        stack_into(&mut self.chi1, &[inp.q, inp.dq, inp.q_d]);
        self.net1.forward(&self.chi1, out);
    }

    /// `H2hat(chi2)` at the held hidden state.
    pub(crate) fn h2(&mut self, inp: &ControllerInputs, out: &mut [f64]) {
        stack_into(&mut self.chi2, &[inp.q, inp.dq, inp.qf, inp.dqf, inp.q_d]);
        self.net2.forward(&self.chi2, out);
    }

    /// One forward-Euler step of the adaptive laws (37)-(38),
    /// `theta_i += h rate_i (dH_i/dtheta_i)^T e_i`, with `e1` driving network 1
    /// and `e2` network 2, into scratch weights that [`AdaptiveNets::commit`] takes.
    /// A non-finite weight or hidden output is an error and nothing is kept.
    pub(crate) fn adapt(
        &mut self,
        e1: &[f64],
        e2: &[f64],
        h: f64,
        t: f64,
    ) -> Result<(), NonFinite> {
        if !self.net1.adapted_into(e1, h, &self.rate1, &mut self.next1) {
            check_finite(&self.next1, "theta1", t)?;
        }
        if !self.net2.adapted_into(e2, h, &self.rate2, &mut self.next2) {
            check_finite(&self.next2, "theta2", t)?;
        }
        check_finite(self.net1.hidden_output(), "hidden1", t)?;
        check_finite(self.net2.hidden_output(), "hidden2", t)
    }

    /// Takes the weights of the last [`AdaptiveNets::adapt`], advances both
    /// networks by one recurrent iteration and projects.
    pub(crate) fn commit(&mut self) {
        self.net1.swap_theta(&mut self.next1);
        self.net2.swap_theta(&mut self.next2);
        self.net1.commit();
        self.net2.commit();
        self.project();
    }

    /// Length of [`AdaptiveNets::write`]'s part of the state.
    pub(crate) fn state_len(&self) -> usize {
        self.net1.n_params() + self.net2.n_params() + 2 * self.net1.n_hidden()
    }

    /// Weights and hidden state of network 1, then of network 2.
    pub(crate) fn write(&self, out: &mut Vec<f64>) {
        out.extend_from_slice(self.net1.theta());
        out.extend_from_slice(self.net1.hidden_state());
        out.extend_from_slice(self.net2.theta());
        out.extend_from_slice(self.net2.hidden_state());
    }

    /// Inverse of [`AdaptiveNets::write`].
    pub(crate) fn read(&mut self, r: &mut StateSlice) {
        let (p1, p2, n2) = (
            self.net1.n_params(),
            self.net2.n_params(),
            self.net1.n_hidden(),
        );
        self.net1.theta_mut().copy_from_slice(r.take(p1));
        self.net1.hidden_state_mut().copy_from_slice(r.take(n2));
        self.net2.theta_mut().copy_from_slice(r.take(p2));
        self.net2.hidden_state_mut().copy_from_slice(r.take(n2));
    }
}

/// A filter's value at this point: the stored state once the law has run,
/// at the first sample the start of `FilterInit` (`paper`: the virtual
/// control itself; `measured`: the measured state it stands for).
#[inline]
pub(crate) fn filter_start(
    initialized: bool,
    init: FilterInit,
    stored: f64,
    virtual_control: f64,
    measured: f64,
) -> f64 {
    match (initialized, init) {
        (true, _) => stored,
        (false, FilterInit::Paper) => virtual_control,
        (false, FilterInit::Measured) => measured,
    }
}

/// The common head of a DSC state: `[tag, n, hidden, initialized, t, held inputs]`.
pub(crate) const HEAD_LEN: usize = 5;

/// Writes the head of a DSC state (see [`HEAD_LEN`]) and the held inputs,
/// after clearing `out`.
pub(crate) fn write_head(
    out: &mut Vec<f64>,
    tag: f64,
    hidden: usize,
    initialized: bool,
    held: &HeldInputs,
) {
    write_tag(out, tag, &[("n", held.n), ("hidden", hidden)]);
    out.push(if initialized { 1.0 } else { 0.0 });
    out.push(held.t);
    out.extend_from_slice(&held.values);
}

/// Checks a DSC state's head and length; on success returns the reader
/// positioned after the head, with `initialized` and the held inputs restored.
pub(crate) fn read_head<'a>(
    s: &'a [f64],
    tag: f64,
    what: &str,
    hidden: usize,
    len: usize,
    initialized: &mut bool,
    held: &mut HeldInputs,
) -> Result<StateSlice<'a>, String> {
    let n = held.n;
    let mut r = StateSlice::open(s, tag, &[("n", n), ("hidden", hidden)], len, what)?;
    *initialized = r.next() != 0.0;
    held.t = r.next();
    held.values.copy_from_slice(r.take(SIGNALS * n));
    Ok(r)
}

/// Length of a DSC state's head and held inputs.
pub(crate) fn head_len(n: usize) -> usize {
    HEAD_LEN + SIGNALS * n
}
