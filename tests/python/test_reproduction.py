"""The paper reproduction's claims, on the cases they are about, run here
through fmpy (10 s at 1e-4 s, as `cargo xtask reproduce` runs them): the
FMU's defaults meet the paper's MSE at both gammas, the printed
configuration gives a finite MSE or a refused step, never NaN, both
composite slow laws track and computed torque better, the two-link arm
tracks, and the native runner gives every number of every case to the bit,
a plant variant and a load step included. The same claims over every seed
and every case are the reproduction's own acceptance
(python/reproduction/acceptance.py, run by `cargo xtask reproduce`)."""

from __future__ import annotations

import functools
import json
import math
import subprocess

import pytest

from flexjoint_fmu import run_closed_loop
from flexjoint_fmu.laws import PRINTED_PLANT, paper_law, printed
from fmi_helpers import FMU_DIR, RUNNER, RUNNER_HINT, require_archive

# 13 closed loops of 10 s at 1e-4 s: left out of `cargo xtask test --quick`.
pytestmark = pytest.mark.slow

H, T_END = 1e-4, 10.0
# As the reproduction: a loop is lost past |e| = 10 rad (both masters).
E_LIMIT = 10.0

# The paper's law as published (law = 2, no torque limit), as the reproduction runs it.
PAPER = paper_law()
PRINTED = printed()
TWO = {**paper_law(2), "ref_amplitude[1]": 0.5, "ref_amplitude[2]": 0.5, "ref_phase[2]": 1.0}
LOAD = {"tau_L": 5.0, "t": 5.0}
TUNED = {"u_max[1]": 50.0, "slow_law": 2, "omega_n[1]": 15.0, "K_v[1]": 30.0, "K_i[1]": 300.0, "T_t[1]": 0.1}

# name: (controller, plant, controller parameters, plant parameters, load step)
CASES = {
    **{f"default_gamma{g}_seed0": ("RnnDscController", "FlexJointPlant", {**PAPER, "paper.gamma": g, "seed": 0},
                                   {}, None)
       for g in (0.25, 0.2)},
    **{f"printed_gamma{g}_seed0": ("RnnDscController", "FlexJointPlant", {**PRINTED, "paper.gamma": g, "seed": 0},
                                   PRINTED_PLANT, None)
       for g in (0.25, 0.2)},
    "composite_pd_gravity": ("CompositeController", "FlexJointPlant", {"slow_law": 1}, {}, None),
    "composite_computed_torque": ("CompositeController", "FlexJointPlant", {"slow_law": 2}, {}, None),
    **{f"two_link_gamma{g}_seed0": ("RnnDscController2", "FlexJointPlant2", {**TWO, "paper.gamma": g, "seed": 0},
                                    {}, None)
       for g in (0.25, 0.2)},
    "composite_tuned": ("CompositeController", "FlexJointPlant", TUNED, {}, None),
    "composite_tuned_K_x0.5": ("CompositeController", "FlexJointPlant", TUNED, {"K[1]": 50.0}, None),
    "composite_tuned_load_step": ("CompositeController", "FlexJointPlant", TUNED, {}, LOAD),
}


def archive(name: str) -> str:
    return str(require_archive(FMU_DIR / f"{name}.fmu"))


@functools.cache
def fmpy_run(name: str) -> dict:
    """Case `name` of CASES through fmpy (cosim.run_closed_loop), once per session."""
    controller, plant, params, plant_params, load = CASES[name]
    tau_l = None
    if load is not None:
        def tau_l(t):
            return (load["tau_L"] if t >= load["t"] - 1e-12 else 0.0,)
    return run_closed_loop(archive(controller), archive(plant), h=H, t_end=T_END, controller_parameters=params,
                           plant_parameters=plant_params, tau_l=tau_l, record=False, e_limit=E_LIMIT)


def json_parameters(p: dict) -> dict:
    """Parameters as the batch's JSON takes them: an infinite value as "inf" / "-inf"."""
    return {k: ("inf" if v > 0 else "-inf") if isinstance(v, float) and math.isinf(v) else v for k, v in p.items()}


def native_runs(names) -> dict:
    """The cases `names` through the native runner, in one batch (--native -)."""
    if not RUNNER.is_file():
        pytest.fail(f"{RUNNER} is missing: {RUNNER_HINT}", pytrace=False)
    doc = {"cases": [{"name": n, "controller": archive(CASES[n][0]), "plant": archive(CASES[n][1]), "h": H,
                      "t_end": T_END, "e_limit": E_LIMIT, "controller_parameters": json_parameters(CASES[n][2]),
                      "plant_parameters": json_parameters(CASES[n][3]), "load_step": CASES[n][4]} for n in names]}
    out = subprocess.run([str(RUNNER), "--native", "-"], input=json.dumps(doc), capture_output=True, text=True,
                         check=True)
    results = {r["name"]: r for r in json.loads(out.stdout)["results"]}
    for n, r in results.items():
        assert "error" not in r, (n, r["error"])
    return results


@pytest.mark.parametrize("name", sorted(CASES))
def test_every_case_reports_the_contracts_metrics(name):
    r = fmpy_run(name)
    assert r["samples"] == 100_000 and r["dt"] == H
    for key in ("diverged", "discarded", "message", "mse", "max_abs_e", "max_abs_u", "max_abs_u_after_0_5s"):
        assert key in r, key


@pytest.mark.parametrize("gamma", [0.25, 0.2])
def test_the_printed_configuration_gives_a_finite_mse_or_a_refused_step(gamma):
    c = fmpy_run(f"printed_gamma{gamma}_seed0")
    if c["mse"] is None:
        assert c["discarded"] and c["message"]
    else:
        assert math.isfinite(c["mse"])


def test_defaults_meet_the_paper_at_both_gammas():
    a, b = fmpy_run("default_gamma0.25_seed0"), fmpy_run("default_gamma0.2_seed0")
    assert not a["diverged"] and not b["diverged"]
    assert a["mse"] <= 3e-4, a["mse"]
    assert b["mse"] <= 1e-4, b["mse"]
    assert b["mse"] < a["mse"]


def test_composite_tracks_with_both_slow_laws():
    pd, ct = fmpy_run("composite_pd_gravity"), fmpy_run("composite_computed_torque")
    for c in (pd, ct):
        assert not c["diverged"] and math.isfinite(c["mse"])
    # The computed-torque slow law cancels the rigid dynamics; it must track better.
    assert ct["mse"] < pd["mse"]


@pytest.mark.parametrize("gamma", [0.25, 0.2])
def test_two_link_controller_tracks_without_diverging(gamma):
    c = fmpy_run(f"two_link_gamma{gamma}_seed0")
    assert not c["diverged"], c["message"]
    assert c["mse"] < 1e-2


def test_the_native_runner_agrees_with_fmpy_to_the_bit():
    """Both masters drive the same binaries in the same order, so every number
    of every case, the plant variant and the load step included, must be the
    same to the bit."""
    native = native_runs(sorted(CASES))
    keys = ("diverged", "discarded", "diverged_at", "lost_at", "discarded_at", "message", "mse", "max_abs_e",
            "max_abs_u", "max_abs_u_after_0_5s", "max_abs_u_after_1s", "max_abs_u_after_6s")
    for name in CASES:
        c, nat = fmpy_run(name), native[name]
        for k in keys:
            assert nat[k] == c[k], f"{name}: {k} fmpy {c[k]!r} native {nat[k]!r}"
    # The plant variant and the load step reached the plant: the same tuned
    # composite differs without them, and holds the 5 N.m load with more torque.
    nominal = native["composite_tuned"]
    assert native["composite_tuned_K_x0.5"]["mse"] != nominal["mse"]
    assert native["composite_tuned_load_step"]["max_abs_u_after_6s"] > nominal["max_abs_u_after_6s"] + 2.0
