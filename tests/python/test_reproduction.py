"""The paper reproduction's acceptance, asserted on target/repro/results.json
as `cargo xtask reproduce` (or `cargo xtask test`, which runs the same
script first) writes it by running the FMUs through fmpy."""

from __future__ import annotations

import math

import pytest

from fmi_helpers import reproduction_results

SEEDS = range(10)


@pytest.fixture(scope="module")
def cases():
    data = reproduction_results()
    assert not data["meta"]["quick"], "results.json comes from a --quick run"
    return {c["name"]: c for c in data["cases"]}


def test_schema(cases):
    for c in cases.values():
        for key in ("name", "controller", "parameters", "seed", "dt", "samples", "diverged", "mse",
                    "max_abs_u", "max_abs_u_after_0_5s"):
            assert key in c, key
        assert c["dt"] == 1e-4 and c["samples"] == 100_000


def test_printed_configuration_is_reported_for_both_gammas(cases):
    for g in (0.25, 0.2):
        runs = [c for c in cases.values() if c["name"].startswith(f"printed_gamma{g}_")]
        assert len(runs) >= 5
        for c in runs:
            # Either a finite MSE, or the FMU refused the step (never NaN).
            if c["mse"] is None:
                assert c["discarded"] and c["message"]
            else:
                assert math.isfinite(c["mse"])


@pytest.mark.parametrize("seed", SEEDS)
def test_defaults_meet_the_paper_at_both_gammas(cases, seed):
    a = cases[f"default_gamma0.25_seed{seed}"]
    b = cases[f"default_gamma0.2_seed{seed}"]
    assert not a["diverged"] and not b["diverged"]
    assert a["mse"] <= 3e-4, a["mse"]
    assert b["mse"] <= 1e-4, b["mse"]
    assert b["mse"] < a["mse"]
    assert a["parameters"] == {"gamma": 0.25, "seed": seed}


def test_composite_is_reported_for_both_slow_laws(cases):
    for name in ("composite_pd_gravity", "composite_computed_torque"):
        c = cases[name]
        assert not c["diverged"] and math.isfinite(c["mse"])
    # The computed-torque slow law cancels the rigid dynamics; it must track better.
    assert cases["composite_computed_torque"]["mse"] < cases["composite_pd_gravity"]["mse"]


def test_two_link_controller_tracks_without_diverging(cases):
    for g in (0.25, 0.2):
        c = cases[f"two_link_gamma{g}_seed0"]
        assert not c["diverged"], c["message"]
        assert c["mse"] < 1e-2


def test_the_native_runner_agrees_with_fmpy_on_every_case(cases):
    """`cargo xtask reproduce` and `cargo xtask test` run every case a second
    time through the native runner (flexjoint-cosim --native), load-step and
    plant-variant cases included; both masters drive the same binaries in the
    same order, so every reported number must be the same to the bit."""
    missing = [n for n, c in cases.items() if "native" not in c]
    assert not missing, f"{len(missing)} cases without a native run, e.g. {missing[:3]}"
    keys = ("diverged", "discarded", "diverged_at", "lost_at", "discarded_at", "message", "mse",
            "max_abs_e", "max_abs_u", "max_abs_u_after_0_5s", "max_abs_u_after_1s", "max_abs_u_after_6s")
    loads = 0
    for name, c in cases.items():
        nat = c["native"]
        for k in keys:
            if k in c:
                assert nat[k] == c[k], f"{name}: {k} fmpy {c[k]!r} native {nat[k]!r}"
        assert nat["identical"] and nat["mse_rel_diff"] == 0.0, name
        loads += c.get("load_step") is not None
    assert loads >= 10, "the load-step cases must be among them"
