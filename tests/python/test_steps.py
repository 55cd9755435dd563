"""Every controller archive works with its defaults at the slowest step of the
contract's range, 2e-3 s: the two-FMU loop through fmpy,
exact measurements, the built-in reference, only the seed set. The full table
(1e-4..2e-3 s, 10 s, three seeds) is python/reproduction/reproduce_steps.py's."""

from __future__ import annotations


import numpy as np
import pytest

from flexjoint_fmu import run_closed_loop
from flexjoint_fmu.laws import paper_law
from fmi_helpers import FMU_DIR, require_archive


H, T_END = 2e-3, 4.0


def _run(controller, plant, h, params=None):
    c = require_archive(FMU_DIR / f"{controller}.fmu")
    p = require_archive(FMU_DIR / f"{plant}.fmu")
    return run_closed_loop(str(c), str(p), h=h, t_end=T_END, controller_parameters=params or {},
                           record=True)


# Every RnnDsc archive runs the real-loop law (the singular-perturbation RNN-DSC)
# by default; the paper's law (law = 2) has a step rule of its own, below.
@pytest.mark.parametrize("controller,plant", [
    ("RnnDscController", "FlexJointPlant"), ("RnnDscController2", "FlexJointPlant2"),
    ("CompositeController", "FlexJointPlant"), ("CompositeController2", "FlexJointPlant2"),
    ("FlexJointArm7_RnnDsc", "FlexJointArm7"), ("FlexJointArm7_Composite", "FlexJointArm7"),
    ("FlexJointPlant3_RnnDsc", "FlexJointPlant3"), ("FlexJointPlant3_Composite", "FlexJointPlant3"),
])
def test_defaults_track_at_2_ms(controller, plant):
    r = _run(controller, plant, H)
    assert not r["diverged"], r["message"]
    k0 = int(round(1.0 / H))
    mse_late = float(np.mean(r["e"][k0:] ** 2))
    # After the start every archive tracks to within a few 1e-3 rad RMS (the
    # two-link RnnDsc, whose Gamma1 the rule lowers most, to 1.6e-3 over 10 s)
    # with no torque bursts.
    assert mse_late < 5e-3, mse_late
    assert r["max_abs_u_after_1s"] < 50.0, r["max_abs_u_after_1s"]


# The paper's law without its step rule: every limit out of reach.
RULE_OFF = {"paper.tau_steps_min": 0.0, "paper.link_loop_gain_max": float("inf"),
            "paper.motor_loop_gain_max": float("inf"), "paper.adaptation_gain_max": float("inf")}


@pytest.mark.parametrize("controller,plant,n", [("RnnDscController", "FlexJointPlant", 1),
                                                ("RnnDscController2", "FlexJointPlant2", 2)])
def test_the_paper_law_tracks_at_2_ms_with_its_step_rule(controller, plant, n):
    r = _run(controller, plant, H, paper_law(n))
    assert not r["diverged"], r["message"]
    k0 = int(round(1.0 / H))
    assert float(np.mean(r["e"][k0:] ** 2)) < 5e-3
    assert r["max_abs_u_after_1s"] < 50.0, r["max_abs_u_after_1s"]


def test_the_step_rule_is_what_keeps_the_paper_law_at_2_ms():
    r = _run("RnnDscController", "FlexJointPlant", H, {**paper_law(), **RULE_OFF})
    assert r["diverged"] or r["max_abs_u_after_1s"] > 1e3


def test_at_1e_4_the_step_rule_leaves_the_paper_law_as_printed():
    # Every loop of the single-link defaults is slow against 1e-4 s: the continuous law, bit for bit.
    a = run_closed_loop(str(require_archive(FMU_DIR / "RnnDscController.fmu")),
                        str(require_archive(FMU_DIR / "FlexJointPlant.fmu")), h=1e-4, t_end=0.5,
                        controller_parameters=paper_law(), record=True)
    b = run_closed_loop(str(require_archive(FMU_DIR / "RnnDscController.fmu")),
                        str(require_archive(FMU_DIR / "FlexJointPlant.fmu")), h=1e-4, t_end=0.5,
                        controller_parameters={**paper_law(), **RULE_OFF}, record=True)
    assert np.array_equal(a["u"], b["u"])


def _worst_ripple(r, h):
    from flexjoint_fmu.realloop import worst_ripple
    return worst_ripple(r, h)


def test_the_fast_gain_rule_keeps_the_arms_motor_loops_quiet_at_2_ms():
    """Panda joint 7 with a fast motor loop set by hand: sp.K_v[7] = 143 N m s/rad on
    nom_J 0.15 kg m^2, h K_v / J = 1.9 at 2 ms (the sampled motor loop's pole at -0.9
    without the rule; the archive's derived 37.5 is at 0.5). With exact measurements the
    sampled law's prediction keeps that loop quiet either way; behind the arm's sensors the
    measured-velocity noise excites it, and the rule is what damps it."""
    from flexjoint_fmu.realloop import loop
    for name in ("FlexJointArm7_RnnDsc", "FlexJointArm7", "FlexJointArm7_Sensors"):
        require_archive(FMU_DIR / f"{name}.fmu")
    runs = {}
    fast = {"sp.K_v[7]": 143.0}
    for key, params in (("on", fast), ("off", {**fast, "sp.motor_loop_gain_max": float("inf")})):
        runs[key] = loop("FlexJointArm7_RnnDsc", params, H, T_END, seed=2000, plant="FlexJointArm7",
                         sensors="FlexJointArm7_Sensors")
        assert not runs[key]["diverged"], (key, runs[key]["message"])
    on, off = _worst_ripple(runs["on"], H), _worst_ripple(runs["off"], H)
    assert on < 2.0, on
    assert off > 3.0 * on, (off, on)


def test_below_its_limit_the_fast_gain_rule_leaves_the_law_unchanged():
    # At 1 ms every joint of the arm has h sp.K_v / nom_J <= 0.95 < 1: bit for bit.
    a = _run("FlexJointArm7_RnnDsc", "FlexJointArm7", 1e-3)
    b = _run("FlexJointArm7_RnnDsc", "FlexJointArm7", 1e-3, {"sp.motor_loop_gain_max": float("inf")})
    assert np.array_equal(a["u"], b["u"])
