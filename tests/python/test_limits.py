"""The torque-limited controllers as a user drives them through fmpy: the
limit u_max at every sample (the real-loop law, the default with its default
u_max = 50 N.m; the paper's law clipped; the composite; two joints), the
requested trajectory in q_d and e with the shaped start in q_cmd, FMU state
replay with a start plan, parameter checks; then the acceptance of the
torque-limited runs (the floor, the real-loop law, robustness, the composite
at the same limit, the start plan's feedforward, an ablation, two joints) on
one case of each, run here (10 s at 1e-4 s). Every seed and every case of
them is the reproduction's acceptance (python/reproduction/acceptance.py, run
by `cargo xtask reproduce`)."""

from __future__ import annotations

import functools
import math

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException

from flexjoint_fmu import run_closed_loop
from flexjoint_fmu import floor
from flexjoint_fmu.laws import PAPER
from fmi_helpers import FMU_DIR, LogCapture, replayed_window
from fmi_helpers import start_slave as start


U_MAX = 50.0
# The RnnDsc archive's defaults: the real-loop law with u_max[1] = 50 N.m.
RL: dict = {}
TARGET = {0.25: 1.2e-4, 0.2: 1.0e-4}
FLOOR = 7.08e-5  # python/flexjoint_fmu/floor.py, checked below against the run's own computation


def path(name: str) -> str:
    p = FMU_DIR / f"{name}.fmu"
    if not p.is_file():
        pytest.fail(f"{p} is missing: run cargo xtask bundle first", pytrace=False)
    return str(p)


# --- the limit, through fmpy, at every sample -------------------------------------------

def test_the_default_limit_is_50_nm():
    from fmpy import read_model_description
    for name in ("RnnDscController", "RnnDscController2"):
        v = {x.name: x for x in read_model_description(path(name)).modelVariables}
        assert float(v["u_max[1]"].start) == U_MAX, name


@pytest.mark.parametrize("gamma", [0.25, 0.2])
def test_the_real_loop_law_respects_the_limit_at_every_sample(gamma):
    r = run_closed_loop(path("RnnDscController"), path("FlexJointPlant"), t_end=2.0,
                        controller_parameters={"sp.gamma": gamma, "seed": 1})
    assert not r["diverged"], r["message"]
    assert np.max(np.abs(r["u"])) <= U_MAX
    assert r["max_abs_u"] == pytest.approx(U_MAX)  # the start uses the budget
    assert r["max_abs_u_after_1s"] < 20.0           # and then tracks without a limit cycle


@pytest.mark.parametrize("controller,params,limit", [
    ("RnnDscController", {"law": PAPER, "u_max[1]": 5.0}, 5.0),                 # paper's DSC, clipped
    ("RnnDscController", {"u_max[1]": 5.0}, 5.0),                               # the real-loop law
    ("CompositeController", {"u_max[1]": 5.0}, 5.0),                            # static law, clipped
    ("CompositeController", {"u_max[1]": 5.0, "K_i[1]": 300.0, "T_t[1]": 0.1}, 5.0),
])
def test_every_law_respects_a_tight_limit(controller, params, limit):
    r = run_closed_loop(path(controller), path("FlexJointPlant"), t_end=1.0, controller_parameters=params)
    assert not r["discarded"], r["message"]
    assert np.max(np.abs(r["u"])) <= limit
    assert np.any(np.abs(r["u"]) == limit)


@pytest.mark.parametrize("law", ["real-loop", "paper"])
def test_two_link_controller_respects_the_limit_on_both_joints(law):
    params = {"ref_amplitude[1]": 0.5, "ref_amplitude[2]": 0.5, "ref_phase[2]": 1.0,
              "u_max[1]": U_MAX, "u_max[2]": U_MAX}
    params.update({"sp.gamma": 0.2} if law == "real-loop" else {"law": PAPER, "paper.gamma": 0.2})
    # Joint 2's reference starts 0.42 rad from the arm at rest: a lost loop is |e| > 10 rad
    # here, as in the reproduction (the runner's default rule, the reference's swing of at
    # least 0.25 rad, would call the start itself lost).
    r = run_closed_loop(path("RnnDscController2"), path("FlexJointPlant2"), t_end=2.0,
                        controller_parameters=params, e_limit=10.0)
    if law == "real-loop":
        assert not r["diverged"] and r["max_abs_u_after_1s"] < 20.0, r["message"]
    else:
        # The paper's law clipped may lose the reference (the controller then
        # discards the step: loop lost), but never passes the limit.
        assert not r["discarded"] or "lost" in r["message"], r["message"]
    assert np.max(np.abs(r["u"])) <= U_MAX


# --- the requested trajectory and the shaped start ---------------------------------------

def test_q_d_and_e_stay_the_requested_trajectory_while_q_cmd_is_shaped(rnn, plant1):
    ctrl, plant = start(rnn, {"sp.gamma": 0.2}), start(plant1, {})
    states = ["q[1]", "dq[1]", "qf[1]", "dqf[1]"]
    h = 1e-4
    for k in range(7000):
        t = k * h
        x = plant.getReal([plant1.vr[s] for s in states])
        ctrl.setReal([rnn.vr[s] for s in states], x)
        u, qd, e, qc = ctrl.getReal([rnn.vr[n] for n in ("u[1]", "q_d[1]", "e[1]", "q_cmd[1]")])
        assert qd == pytest.approx(math.sin(2 * t), abs=1e-12)
        assert e == pytest.approx(x[0] - qd, abs=1e-15)
        if k == 0:
            assert qc == 0.0  # the start is where the robot is
        if k == 1000:
            assert qd - qc > 0.05  # at 0.1 s the shaped start is still catching up
        if t >= 0.61:
            assert qc == qd  # joined: start_time 0.5 s plus the fade of start_time / 5
        assert abs(u) <= U_MAX
        plant.setReal([plant1.vr["u[1]"]], [u])
        ctrl.doStep(t, h)
        plant.doStep(t, h)


def test_the_plan_starts_from_the_measured_state(rnn):
    fmu = start(rnn, {"sp.gamma": 0.2})
    fmu.setReal([rnn.vr[s] for s in ("q[1]", "dq[1]", "qf[1]", "dqf[1]")], [0.3, 0.0, 0.31, 0.0])
    qc, qd = fmu.getReal([rnn.vr["q_cmd[1]"], rnn.vr["q_d[1]"]])
    assert qc == pytest.approx(0.3, abs=1e-12) and qd == 0.0
    # Without the limit, or with start_shaping off, the law tracks q_d itself.
    for params in ({"u_max[1]": math.inf}, {"law": PAPER, "u_max[1]": math.inf}, {"start_shaping": False}):
        fmu = start(rnn, params)
        fmu.setReal([rnn.vr["q[1]"]], [0.3])
        assert fmu.getReal([rnn.vr["q_cmd[1]"]])[0] == 0.0, params


def test_state_save_restore_replays_the_limited_loop_bit_for_bit(rnn, plant1):
    """The start plan is rebuilt from the saved start state on restore."""
    first = replayed_window(rnn, plant1, {"sp.gamma": 0.2, "seed": 4}, warm=1000, window=2000)
    assert np.max(np.abs(first)) == U_MAX  # the replayed window is saturated at times


@pytest.mark.parametrize("name,value", [("start_margin", 1.5), ("start_piece", 0.3), ("nom_I[1]", 0.0),
                                        ("sp.T_t[1]", 0.0), ("sp.K_i[1]", -1.0), ("start_smoothing", -1.0)])
def test_bad_limit_parameters_are_refused_with_the_name(rnn, name, value):
    log = LogCapture()
    with pytest.raises(FMICallException):
        start(rnn, {name: value}, log=log)
    assert any(name.split("[")[0] in m for m in log.messages(3)), (name, log.text())


# --- the acceptance, on one case of each kind ----------------------------------------------

COMPOSITE_TUNED = {"u_max[1]": U_MAX, "slow_law": 2, "omega_n[1]": 15.0, "zeta[1]": 1.0,
                   "K_v[1]": 30.0, "K_i[1]": 300.0, "T_t[1]": 0.1}
PLAN_FF = {"start_shaping": True, "start_feedforward": True}
TWO_LIMITED = {"ref_amplitude[1]": 0.5, "ref_amplitude[2]": 0.5, "ref_phase[2]": 1.0,
               "u_max[1]": U_MAX, "u_max[2]": U_MAX}
# name: (controller, plant, controller parameters, plant parameters, load step at 5 s)
LIMITED = {
    **{f"rl_gamma{g}_seed0": ("RnnDscController", "FlexJointPlant", {"sp.gamma": g, "seed": 0}, {}, False)
       for g in (0.25, 0.2)},
    "robust_rl_gamma0.2_K_x0.5_seed0": ("RnnDscController", "FlexJointPlant", {"sp.gamma": 0.2, "seed": 0},
                                        {"K[1]": 50.0}, False),
    "robust_rl_gamma0.2_load_step_seed0": ("RnnDscController", "FlexJointPlant", {"sp.gamma": 0.2, "seed": 0},
                                           {}, True),
    "composite_default": ("CompositeController", "FlexJointPlant", {"u_max[1]": U_MAX}, {}, False),
    "composite_tuned": ("CompositeController", "FlexJointPlant", COMPOSITE_TUNED, {}, False),
    "plan_ff_composite_tuned": ("CompositeController", "FlexJointPlant", {**COMPOSITE_TUNED, **PLAN_FF}, {},
                                False),
    "ablation_no_shaping_gamma0.2_seed0": ("RnnDscController", "FlexJointPlant",
                                           {"start_shaping": False, "sp.gamma": 0.2, "seed": 0}, {}, False),
    "two_link_rl_gamma0.25_seed0": ("RnnDscController2", "FlexJointPlant2",
                                    {**TWO_LIMITED, "sp.gamma": 0.25, "seed": 0}, {}, False),
}


@functools.cache
def limited(name: str) -> dict:
    """Case `name` of LIMITED through fmpy, 10 s at 1e-4 s, once per session; a loop is
    lost past |e| = 10 rad, as in the reproduction."""
    controller, plant, params, plant_params, load = LIMITED[name]

    def load_step(t):
        return (5.0 if t >= 5.0 - 1e-12 else 0.0,)

    return run_closed_loop(path(controller), path(plant), h=1e-4, t_end=10.0, controller_parameters=params,
                           plant_parameters=plant_params, tau_l=load_step if load else None, record=False,
                           e_limit=10.0)


@functools.cache
def nominal_floor() -> dict:
    """The physical floor of the nominal plant at U_MAX as the reproduction
    computes it (inputs held 1 ms, the first 0.5 s optimised, 10 s), with
    its achievable check, on samples every 1e-3 s: the reproduction's 1e-4 s
    samples give the same floor to 1e-9 relative for ten times the work."""
    return floor.floor(U_MAX, h=1e-3, piece=1e-3, horizon=0.5)


@pytest.mark.slow
def test_the_floor():
    f = nominal_floor()
    assert f["mse"] == pytest.approx(FLOOR, rel=0.01)
    # the optimum over the first 0.5 s, continued by tracking, is reached over 10 s
    assert f["achievable_mse"] == pytest.approx(f["mse"], rel=1e-3)
    assert f["solver_status"] > 0


@pytest.mark.slow
@pytest.mark.parametrize("gamma", [0.25, 0.2])
def test_the_real_loop_law_meets_the_acceptance(gamma):
    c = limited(f"rl_gamma{gamma}_seed0")
    assert not c["diverged"], c["message"]
    assert c["max_abs_u"] <= U_MAX
    assert c["mse"] <= TARGET[gamma], c["mse"]
    assert c["max_abs_u_after_1s"] < 20.0


@pytest.mark.slow
@pytest.mark.parametrize("name", ["robust_rl_gamma0.2_K_x0.5_seed0", "robust_rl_gamma0.2_load_step_seed0"])
def test_robustness_runs_are_stable_and_within_4x_the_floor(name):
    c, f0 = limited(name), nominal_floor()["mse"]
    assert not c["diverged"], c["message"]
    assert c["max_abs_u"] <= U_MAX
    assert c["mse"] <= 4.0 * f0, c["mse"] / f0
    # no limit cycle once the start (and the load step's transient) is over
    assert c["max_abs_u_after_6s"] < 20.0


@pytest.mark.slow
@pytest.mark.parametrize("name", ["composite_default", "composite_tuned"])
def test_composite_baseline_runs_at_the_same_limit(name):
    c = limited(name)
    assert c["max_abs_u"] <= U_MAX
    assert not c["diverged"], c["message"]


@pytest.mark.slow
def test_the_start_plans_torque_as_the_composites_feedforward():
    """start_feedforward: on the nominal plant the tuned composite with the
    real-loop law's start plan gains over tracking q_d, and the plan keeps
    its torque within start_margin u_max = 45 N.m."""
    ff, plain = limited("plan_ff_composite_tuned"), limited("composite_tuned")
    assert ff["max_abs_u"] <= U_MAX and not ff["diverged"]
    assert ff["mse"] < 0.9 * plain["mse"], (ff["mse"], plain["mse"])
    assert ff["max_abs_u"] < 45.5


@pytest.mark.slow
def test_the_planned_start_pays():
    """Without the start plan the real-loop law tracks q_d from rest at the limit
    and loses more than a fifth of its MSE to the start."""
    assert limited("ablation_no_shaping_gamma0.2_seed0")["mse"] > 1.2 * limited("rl_gamma0.2_seed0")["mse"]


@pytest.mark.slow
def test_two_link_runs_within_the_limit():
    c = limited("two_link_rl_gamma0.25_seed0")
    assert c["max_abs_u"] <= U_MAX
    assert not c["diverged"] and c["max_abs_u_after_1s"] < 20.0, c["message"]
