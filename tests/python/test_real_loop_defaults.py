"""The default controllers in a real loop, as a user wires them: a few seeds of
the acceptance that python/reproduction/reproduce_acceptance.py runs with 20
(`cargo xtask reproduce`; tables in docs/reproduction.md, "In a real loop").

Behind JointSensors (its defaults, t_meas wired) through fmpy in both orders;
sensor dropouts through run_closed_loop's `measured` hook; a step of 0.05 s
on every controller archive through the native runner. Only `seed` (and the
sensors' seed) is set: every other value is the archives' default."""

from __future__ import annotations

import functools
import json
import math
import subprocess

import numpy as np
import pytest

from flexjoint_fmu import floor as fl
from flexjoint_fmu.realloop import loop, worst_ripple
from fmi_helpers import FMU_DIR, RUNNER, RUNNER_HINT, require_archive

U_MAX = 50.0
ORDERS = ("gauss-seidel", "jacobi")


def floor_ratio_max(h: float) -> float:
    """MSE over 0-10 s within this multiple of the floor at step h."""
    return 1.5 if h <= 2e-3 + 1e-12 else 3.0


@functools.cache
def floor_at(h: float) -> float:
    """The nominal single link's floor under |u| <= 50 at step h (inputs held 1 ms,
    or h when longer, over the first 0.5 s; samples every max(h, 1 ms))."""
    return fl.floor(U_MAX, h=max(h, 1e-3), piece=max(1e-3, h), horizon=0.5, check=False)["mse"]


@functools.cache
def behind_sensors(controller: str, plant: str, sensors: str, h: float, order: str, seed: int) -> dict:
    for name in (controller, plant, sensors):
        require_archive(FMU_DIR / f"{name}.fmu")
    return loop(controller, {"seed": seed}, h, 10.0, seed=2000 + seed, plant=plant, sensors=sensors,
                order=order)


def single(h, order, seed):
    return behind_sensors("RnnDscController", "FlexJointPlant", "JointSensors", h, order, seed)


def late_mse(r: dict, h: float) -> float:
    return float(np.mean(r["e"][int(round(1.0 / h)):] ** 2))


SLOW_STEPS = [pytest.param(h, marks=pytest.mark.slow) for h in (1e-4, 1e-3, 2e-3, 5e-3)]


@pytest.mark.parametrize("h", SLOW_STEPS + [1e-2])
def test_the_default_rnn_dsc_behind_the_sensors_at_every_step_in_both_orders(h):
    seeds = (0,) if h == 1e-2 else (0, 1)
    for seed in seeds:
        gs, jac = single(h, "gauss-seidel", seed), single(h, "jacobi", seed)
        for order, r in (("gauss-seidel", gs), ("jacobi", jac)):
            assert not r["diverged"], (order, seed, r["message"])
            assert np.max(np.abs(r["u"])) <= U_MAX, (order, seed)
            assert r["mse"] <= floor_ratio_max(h) * floor_at(h), (order, seed, r["mse"] / floor_at(h))
            assert worst_ripple(r, h) <= 0.5, (order, seed, worst_ripple(r, h))
        # A Jacobi master delays the sensors' feedthrough by a step; t_meas tells the
        # sampled controller, so the loop tracks as in the contract's order.
        assert late_mse(jac, h) <= 1.5 * late_mse(gs, h), (seed, late_mse(jac, h), late_mse(gs, h))


@functools.cache
def two_link_noiseless(seed: int) -> float:
    for name in ("RnnDscController2", "FlexJointPlant2"):
        require_archive(FMU_DIR / f"{name}.fmu")
    r = loop("RnnDscController2", {"seed": seed}, 1e-4, 10.0, plant="FlexJointPlant2", sensors=None,
             record=False)
    assert not r["diverged"], r["message"]
    return r["mse"]


def two_link(h, order, seed=0):
    return behind_sensors("RnnDscController2", "FlexJointPlant2", "JointSensors2", h, order, seed)


@pytest.mark.slow
def test_the_two_link_defaults_behind_the_sensors_at_1_ms():
    """RnnDscController2's defaults behind JointSensors2 at 1e-3 s in the contract's
    order: within 2x its own noiseless run at 1e-4 s, |u| <= 50, ripple <= 0.5 N m;
    in both orders no divergence."""
    h = 1e-3
    r = two_link(h, "gauss-seidel")
    assert not r["diverged"], r["message"]
    assert r["mse"] <= 2.0 * two_link_noiseless(0), (r["mse"], two_link_noiseless(0))
    assert np.max(np.abs(r["u"])) <= U_MAX
    assert worst_ripple(r, h) <= 0.5
    assert not two_link(h, "jacobi")["diverged"]


@pytest.mark.slow
def test_the_two_link_defaults_behind_the_sensors_at_2_ms():
    h = 2e-3
    r = two_link(h, "gauss-seidel")
    assert not r["diverged"], r["message"]
    assert r["mse"] <= 2.0 * two_link_noiseless(0), (r["mse"], two_link_noiseless(0))


# --- sensor dropouts --------------------------------------------------------------------------

def dropout(channel: str, count: int, at: float):
    """measured(k, t, values): NaN on joint 1's `channel` for `count` samples from t = at."""
    index = {"q": 0, "dq": 1}[channel]

    def hook(k, t, values):
        if at - 1e-9 <= t < at + (count - 0.5) * 1e-3:
            values[index] = math.nan
    return hook


def dropout_run(channel=None, count=0, at=5.0, t_end=10.0):
    for name in ("RnnDscController", "FlexJointPlant", "JointSensors"):
        require_archive(FMU_DIR / f"{name}.fmu")
    return loop("RnnDscController", {"seed": 0}, 1e-3, t_end, seed=2000, record=False,
                measured=None if channel is None else dropout(channel, count, at))


@pytest.mark.slow
@pytest.mark.parametrize("channel", ["q", "dq"])
@pytest.mark.parametrize("count", [1, 5])
def test_a_few_dropouts_are_held_and_the_run_goes_on(channel, count):
    clean, r = dropout_run(), dropout_run(channel, count)
    assert not r["discarded"], r["message"]
    assert r["mse"] <= 1.1 * clean["mse"], (r["mse"], clean["mse"])
    held = [w for w in r["warnings"] if f"{channel}[1] = NaN" in w]
    assert len(held) == count, r["warnings"]
    assert clean["warnings"] == []


@pytest.mark.parametrize("channel", ["q", "dq"])
def test_more_dropouts_in_a_row_than_the_limit_end_the_run_naming_the_count(channel):
    r = dropout_run(channel, 20, at=0.2, t_end=0.3)
    assert r["discarded"]
    # The default dropout_limit is 10: the 11th held sample in a row is refused.
    assert "11 consecutive" in r["message"] and "dropout_limit = 10" in r["message"], r["message"]
    assert r["discarded_at"] == pytest.approx(0.21)


# --- a step of 0.05 s on every controller archive ---------------------------------------------

def pairs():
    out = [("RnnDscController", "FlexJointPlant"), ("CompositeController", "FlexJointPlant"),
           ("RnnDscController2", "FlexJointPlant2"), ("CompositeController2", "FlexJointPlant2")]
    for law in ("RnnDsc", "Composite"):
        for p in sorted(FMU_DIR.glob(f"*_{law}.fmu")):
            robot = p.name[: -len(f"_{law}.fmu")]
            if (FMU_DIR / f"{robot}.fmu").is_file():
                out.append((f"{robot}_{law}", robot))
    return out


@functools.cache
def coarse(controller: str, plant: str, order: str) -> dict:
    if not RUNNER.is_file():
        pytest.fail(f"{RUNNER} is missing: {RUNNER_HINT}", pytrace=False)
    p = subprocess.run([str(RUNNER), "--controller", str(FMU_DIR / f"{controller}.fmu"), "--plant",
                        str(FMU_DIR / f"{plant}.fmu"), "--h", "0.05", "--orchestration", order,
                        "--e-limit", "1e300", "--json"], capture_output=True, text=True, check=True)
    return json.loads(p.stdout)


@pytest.mark.parametrize("order", ORDERS)
@pytest.mark.parametrize("controller,plant", pairs())
def test_a_step_of_50_ms_tracks_or_is_refused_at_the_first_step(controller, plant, order):
    r = coarse(controller, plant, order)
    if r["discarded"]:
        assert r["discarded_at"] == 0.0, r["message"]
        assert "step domain" in r["message"], r["message"]
    else:
        assert r["max_abs_e"] <= 1.0, r["max_abs_e"]


@pytest.mark.parametrize("order", ORDERS)
@pytest.mark.parametrize("controller,plant", pairs())
def test_a_step_of_50_ms_never_leaves_the_reference_unreported(controller, plant, order):
    """|q - q_d| > 1 rad only with fmi2Discard (the controller's loss check, e_max = 1)."""
    r = coarse(controller, plant, order)
    assert r["discarded"] or r["max_abs_e"] <= 1.0, (r["max_abs_e"], r["message"])
    if r["discarded"] and r["discarded_at"] > 0.0:
        assert "loop is lost" in r["message"], r["message"]
