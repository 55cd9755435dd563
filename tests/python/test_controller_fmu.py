"""The controller FMUs as a user drives them through fmpy: the paper's law
(`law = 2`, no torque limit) at the first samples against a hand computation
of its DSC steps, the output timing of each law (the paper's direct
feedthrough, the real-loop law's and the composite's sampled output), seeds,
and FMU state save/restore replaying a closed-loop run bit for bit."""

from __future__ import annotations

import math

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException

from flexjoint_fmu import run_closed_loop
from flexjoint_fmu.laws import paper_law
from fmi_helpers import FMU_DIR, Archive, LogCapture, cs_closed_loop, replayed_window
from fmi_helpers import start_slave as start


@pytest.fixture(scope="module")
def composite(tmp_path_factory) -> Archive:
    return Archive.extract(FMU_DIR / "CompositeController.fmu", tmp_path_factory.mktemp("comp") / "u")


PAPER = paper_law()

# The paper's law with Gamma1 = Gamma2 = 0 and all initial weights 0: the networks
# output 0 forever, so u is the DSC chain (22)-(34) with the robust terms (39) alone.
NO_NETWORK = {**PAPER, "paper.Gamma1": 0.0, "paper.Gamma2": 0.0, "paper.init_omega": 0.0,
              "paper.init_vartheta": 0.0, "paper.init_alpha": 0.0}


def dsc(gamma: float, tau: float, filter_init: int) -> dict:
    """NO_NETWORK with gamma, the three filter time constants and the filter start."""
    return {**NO_NETWORK, "paper.gamma": gamma, "paper.tau2": tau, "paper.tau3": tau, "paper.tau4": tau,
            "paper.filter_init": filter_init}


def dsc_by_hand(x, t, gamma, tau, K, xd_prev=None):
    """The paper's four DSC steps for one joint, H1 = H2 = 0, q_d = sin 2t.

    xd_prev None: the paper's start x_id(0) = x_bar_i(0); else the filter
    outputs (x2d, x3d, x4d). Returns u, the x_bar and the x_d.
    """
    q, dq, qf, dqf = x
    c = 0.5 + 1.0 / (2.0 * gamma ** 2)
    qd, dqd = math.sin(2 * t), 2 * math.cos(2 * t)
    s1 = q - qd
    x2bar = -c * s1 + dqd                      # (23), v1 = -c s1
    x2d = x2bar if xd_prev is None else xd_prev[0]
    s2 = dq - x2d
    x3bar = -c * s2 - s1                       # (27), v2 = -c s2 - s1, H1 = 0
    x3d = x3bar if xd_prev is None else xd_prev[1]
    dx3d = (x3bar - x3d) / tau                 # (28)
    s3 = K * qf - x3d
    x4bar = -c * s3 - s2 + dx3d                # (30), v3 = -c s3 - s2
    x4d = x4bar if xd_prev is None else xd_prev[2]
    s4 = K * dqf - x4d
    u = -c * s4 - s3                           # (34), v4 = -c s4 - s3, H2 = 0
    return u, (x2bar, x3bar, x4bar), (x2d, x3d, x4d)


def set_state(fmu, a: Archive, x):
    fmu.setReal([a.vr[n] for n in ("q[1]", "dq[1]", "qf[1]", "dqf[1]")], list(x))


def test_first_sample_is_the_dsc_chain_by_hand(rnn):
    gamma, tau = 0.25, 0.01
    fmu = start(rnn, dsc(gamma, tau, 1))
    x = (0.1, -0.2, 0.15, 0.3)
    set_state(fmu, rnn, x)
    (u,) = fmu.getReal([rnn.vr["u[1]"]])
    expected, _, _ = dsc_by_hand(x, 0.0, gamma, tau, 100.0)
    assert u == pytest.approx(expected, rel=1e-12, abs=1e-12)
    assert expected != 0.0


def test_filters_follow_the_exact_first_order_response(rnn):
    """filter_init = 2 starts the filters at the measured state, so after one
    step the filter outputs are x_bar + (x(0) - x_bar) exp(-h / tau), and u at
    the second sample follows from them by hand."""
    gamma, tau, h, K = 0.2, 0.01, 1e-3, 100.0
    fmu = start(rnn, dsc(gamma, tau, 2))
    x = (0.1, -0.2, 0.15, 0.3)
    set_state(fmu, rnn, x)
    u0 = fmu.getReal([rnn.vr["u[1]"]])[0]
    # First sample: x2d = dq, x3d = K qf, x4d = K dqf (measured start).
    start_xd = (x[1], K * x[2], K * x[3])
    u0_hand, xbar0, _ = dsc_by_hand(x, 0.0, gamma, tau, K, xd_prev=start_xd)
    assert u0 == pytest.approx(u0_hand, rel=1e-12)
    fmu.doStep(0.0, h)
    decay = math.exp(-h / tau)
    xd1 = tuple(b + (s - b) * decay for b, s in zip(xbar0, start_xd))
    set_state(fmu, rnn, x)
    u1 = fmu.getReal([rnn.vr["u[1]"]])[0]
    u1_hand, _, _ = dsc_by_hand(x, h, gamma, tau, K, xd_prev=xd1)
    assert u1 == pytest.approx(u1_hand, rel=1e-10)
    assert abs(u1 - u0) > 1e-3  # the filters really moved


@pytest.mark.parametrize("which", ["paper", "composite, output_timing = 2", "real-loop, output_timing = 2"])
def test_u_is_direct_feedthrough_for_the_paper_law_and_with_output_timing_2(rnn, composite, which):
    """The paper's law (its own timing) and the composite and the real-loop law with
    output_timing = 2: u at a point changes with the inputs set at that point, also
    after steps (without a limit, so that no value is clipped to the same u_max)."""
    a, params = {"paper": (rnn, PAPER), "composite, output_timing = 2": (composite, {"output_timing": 2}),
                 "real-loop, output_timing = 2": (rnn, {"output_timing": 2, "u_max[1]": math.inf})}[which]
    fmu = start(a, params)
    for k in range(3):
        set_state(fmu, a, (0.0, 0.0, 0.0, 0.0))
        u_a = fmu.getReal([a.vr["u[1]"]])[0]
        set_state(fmu, a, (0.05, 0.0, 0.0, 0.0))
        u_b = fmu.getReal([a.vr["u[1]"]])[0]
        assert u_a != u_b, (which, k)
        e = fmu.getReal([a.vr["e[1]"]])[0]
        assert e == pytest.approx(0.05 - fmu.getReal([a.vr["q_d[1]"]])[0])
        fmu.doStep(k * 1e-3, 1e-3)


@pytest.mark.parametrize("which", ["real-loop", "composite"])
def test_the_real_loop_laws_and_the_composites_output_is_sampled(rnn, composite, which):
    """The default law (law = 1) and the composite, output_timing 0 = their own,
    sampled: after the first step u at t_k is fixed by the step that ended at t_k, so
    inputs set at t_k do not move it."""
    a = {"real-loop": rnn, "composite": composite}[which]
    fmu = start(a, {})
    set_state(fmu, a, (0.0, 0.0, 0.0, 0.0))
    fmu.doStep(0.0, 1e-3)
    set_state(fmu, a, (0.0, 0.0, 0.0, 0.0))
    u_a = fmu.getReal([a.vr["u[1]"]])[0]
    set_state(fmu, a, (0.05, 0.3, 0.0, 0.0))
    assert fmu.getReal([a.vr["u[1]"]])[0] == u_a
    # The inputs set before the next step do decide the u it ends with.
    fmu.doStep(1e-3, 1e-3)
    u_moved = fmu.getReal([a.vr["u[1]"]])[0]
    other = start(a, {})
    set_state(other, a, (0.0, 0.0, 0.0, 0.0))
    other.doStep(0.0, 1e-3)
    other.doStep(1e-3, 1e-3)
    assert other.getReal([a.vr["u[1]"]])[0] != u_moved


def test_composite_law_by_hand(composite):
    """Computed torque: u = (I+J)(q_d'' + 2 zeta wn e' + wn^2 e) + Mgl sin q + (Fv+B) q' + K_v (q' - qf')."""
    p = {"slow_law": 2, "inertia[1]": 1.1, "mgl[1]": 0.98, "damping[1]": 2.0, "omega_n[1]": 7.0,
         "zeta[1]": 0.9, "K_v[1]": 25.0}
    fmu = start(composite, p)
    x = (0.3, -0.4, 0.2, 0.5)
    set_state(fmu, composite, x)
    u = fmu.getReal([composite.vr["u[1]"]])[0]
    q, dq, qf, dqf = x
    e, de = 0.0 - q, 2.0 - dq  # q_d = sin 0, dq_d = 2 cos 0, ddq_d = 0
    hand = 1.1 * (0.0 + 2 * 0.9 * 7.0 * de + 49.0 * e) + 0.98 * math.sin(q) + 2.0 * dq + 25.0 * (dq - dqf)
    assert u == pytest.approx(hand, rel=1e-13)
    fmu.freeInstance()
    p["slow_law"] = 1
    fmu = start(composite, p)
    set_state(fmu, composite, x)
    u = fmu.getReal([composite.vr["u[1]"]])[0]
    hand = 0.98 * math.sin(q) + 1.1 * (49.0 * e + 2 * 0.9 * 7.0 * de) + 25.0 * (dq - dqf)
    assert u == pytest.approx(hand, rel=1e-13)


@pytest.mark.parametrize("params", [{"sp.gamma": 0.2, "seed": 3}, {**PAPER, "paper.gamma": 0.2, "seed": 3}],
                         ids=["real-loop law", "paper's law"])
def test_state_save_restore_replays_the_closed_loop_bit_for_bit(rnn, plant1, params):
    first = replayed_window(rnn, plant1, params, warm=1500, window=1500)
    # The weights really adapt over this window: the replay is not trivial.
    assert np.ptp(first) > 0.1


def test_serialized_state_of_another_fmu_is_refused(rnn, composite):
    a, b = start(rnn, {}), start(composite, {})
    blob = a.serializeFMUstate(a.getFMUstate())
    with pytest.raises(FMICallException):
        b.deSerializeFMUstate(blob)


@pytest.mark.parametrize("law", [{}, PAPER], ids=["real-loop law", "paper's law"])
def test_seed_makes_the_run_reproducible(rnn, plant1, law):
    """`seed` draws either law's initial weights."""
    def run(seed):
        c, p = start(rnn, {**law, "seed": seed}), start(plant1, {})
        return cs_closed_loop(c, p, rnn, plant1, 300)

    assert np.array_equal(run(5), run(5))
    assert not np.array_equal(run(5), run(6))


def test_bad_parameters_are_refused_with_the_name(rnn):
    # Reals at fmi2ExitInitializationMode, Integers (paper.hidden, law, dropout_policy)
    # already at fmi2SetInteger.
    for name, value in (("paper.tau2", -1.0), ("paper.hidden", 0), ("u_max[1]", 0.0), ("paper.gamma", 0.0),
                        ("sp.gamma", 0.0), ("sp.k1[1]", -1.0), ("e_max", 0.0), ("law", 3),
                        ("dropout_policy", 0), ("sp.hidden", -1)):
        log = LogCapture()
        with pytest.raises(FMICallException):
            start(rnn, {name: value}, log=log)
        assert any(name in m for m in log.messages(3)), (name, log.text())


@pytest.mark.slow
def test_printed_configuration_never_returns_nan(rnn, plant1):
    """The paper's printed values blow up; the FMUs say so instead of
    returning NaN (the plant discards the step whose state overflows)."""
    # The paper's law with no loop-lost check (e_max = INF), so that it runs until
    # its own state overflows.
    printed = {**PAPER, "e_max": math.inf, "paper.tau2": 0.05, "paper.tau3": 0.05, "paper.tau4": 0.05,
               "paper.Gamma1": 1000.0, "paper.Gamma2": 1000.0, "paper.gain_omega": 1.0,
               "paper.gain_vartheta": 1.0, "paper.gain_alpha": 1.0, "paper.alpha_max": math.inf,
               "paper.omega_max": math.inf, "paper.init_omega": 1.0, "paper.init_vartheta": 1.0,
               "paper.init_alpha": 1.0, "paper.gamma": 0.25, "seed": 0}
    # The plant without its velocity bound (it would refuse the step first).
    r = run_closed_loop(str(rnn.path), str(plant1.path), t_end=10.0, controller_parameters=printed, e_limit=10.0,
                        plant_parameters={"max_velocity": math.inf})
    assert r["diverged"]
    assert np.all(np.isfinite(r["u"])) and np.all(np.isfinite(r["q"]))
    if r["discarded"]:
        assert "non-finite" in r["message"]
