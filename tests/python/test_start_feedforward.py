"""The composite's start-plan feedforward (`start_feedforward`) and the built-in
reference's second sine (`ref_amplitude2`, `ref_omega2`, `ref_phase2`) through
fmpy, as a user sets them."""

from __future__ import annotations


import numpy as np
import pytest
from fmpy import read_model_description
from fmpy.fmi1 import FMICallException

from flexjoint_fmu import run_closed_loop
from fmi_helpers import FMU_DIR, Archive, LogCapture, cs_closed_loop as closed_loop, require_archive
from fmi_helpers import start_slave as start


LIMIT = {"u_max[1]": 50.0}
TUNED = {**LIMIT, "omega_n[1]": 15.0, "K_v[1]": 30.0, "K_i[1]": 300.0, "T_t[1]": 0.1}
SHAPED = {"start_shaping": True}
PLAN_FF = {"start_shaping": True, "start_feedforward": True}
TWO_SINES = {"ref_amplitude[1]": 0.6, "ref_omega[1]": 1.3, "ref_amplitude2[1]": 0.4, "ref_omega2[1]": 3.1}


def archive(name: str) -> str:
    return str(require_archive(FMU_DIR / f"{name}.fmu"))


@pytest.fixture(scope="module")
def composite(tmp_path_factory) -> Archive:
    return Archive.extract(FMU_DIR / "CompositeController.fmu", tmp_path_factory.mktemp("comp") / "u")


@pytest.fixture(scope="module")
def plant1(tmp_path_factory) -> Archive:
    return Archive.extract(FMU_DIR / "FlexJointPlant.fmu", tmp_path_factory.mktemp("plant") / "u")


def test_new_parameters_are_declared_with_defaults_that_change_nothing():
    for name in ("CompositeController", "RnnDscController"):
        v = {x.name: x for x in read_model_description(archive(name)).modelVariables}
        for var, unit in (("ref_amplitude2[1]", "rad"), ("ref_omega2[1]", "rad/s"), ("ref_phase2[1]", "rad")):
            assert v[var].causality == "parameter" and v[var].type == "Real", var
            assert float(v[var].start) == 0.0 and v[var].unit == unit, var
            assert v[var].description, var
        ff = v.get("start_feedforward")
        if name == "CompositeController":
            assert ff.type == "Boolean" and ff.causality == "parameter"
            assert ff.start in (False, "false"), ff.start
            assert "start_shaping" in ff.description
        else:
            assert ff is None


def test_the_built_in_reference_is_the_sum_of_two_sines():
    r = run_closed_loop(archive("CompositeController"), archive("FlexJointPlant"), h=1e-3, t_end=2.0,
                        controller_parameters={**TWO_SINES, "ref_phase2[1]": 0.7, "ref_offset[1]": 0.1},
                        record=True)
    t = r["t"]
    want = 0.1 + 0.6 * np.sin(1.3 * t) + 0.4 * np.sin(3.1 * t + 0.7)
    assert np.max(np.abs(r["q_d"][:, 0] - want)) < 1e-12
    # and the composite tracks it once the initial error (0.36 rad) has gone
    late = t >= 1.0
    assert np.max(np.abs(r["e"][late, 0])) < 1e-2


def mse_and_peak(params: dict, t_end: float = 2.0) -> tuple[float, float]:
    r = run_closed_loop(archive("CompositeController"), archive("FlexJointPlant"), h=1e-3, t_end=t_end,
                        controller_parameters=params, record=True)
    assert not r["diverged"], r["message"]
    return r["mse"], r["max_abs_u"]


@pytest.mark.parametrize("reference", [{}, TWO_SINES], ids=["sin2t", "two_sines"])
def test_the_plans_torque_as_feedforward_makes_the_planned_start_pay(reference):
    plain, plain_peak = mse_and_peak({**TUNED, **reference})
    shaped, shaped_peak = mse_and_peak({**TUNED, **SHAPED, **reference})
    ff, ff_peak = mse_and_peak({**TUNED, **PLAN_FF, **reference})
    # Tracking the plan with the rigid-model feedforward lags it (docs/STUDY.md H4:
    # 4.0e-4 against 1.13e-4 over 10 s); with the plan's torque the composite follows
    # the plan and beats q_d tracking (over 10 s, sin 2t: 9.2e-5 against 1.13e-4).
    assert shaped > 2.0 * plain, (shaped, plain)
    assert ff < 0.9 * plain, (ff, plain)
    # The plan uses start_margin u_max = 45 N.m; on the (nearly nominal) plant the
    # feedback adds little to it, while both other starts hit the limit.
    assert ff_peak < 47.0, ff_peak
    assert plain_peak == pytest.approx(50.0) and shaped_peak == pytest.approx(50.0)


def test_start_feedforward_without_start_shaping_is_refused_with_its_name(composite):
    log = LogCapture()
    with pytest.raises(FMICallException):
        start(composite, {**TUNED, "start_feedforward": True}, log=log)
    assert any("start_feedforward" in m and "start_shaping" in m for m in log.messages(3)), log.text()


def test_a_saved_state_inside_the_plan_replays_bit_for_bit(composite, plant1):
    params = {**TUNED, **PLAN_FF, **TWO_SINES}
    ctrl, plant = start(composite, params), start(plant1, {})
    closed_loop(ctrl, plant, composite, plant1, 150, h=1e-3)  # 0.15 s: inside the 0.5 s plan
    blob_c = ctrl.serializeFMUstate(ctrl.getFMUstate())
    blob_p = plant.serializeFMUstate(plant.getFMUstate())
    first = closed_loop(ctrl, plant, composite, plant1, 600, t0=0.15, h=1e-3)
    c2, p2 = start(composite, {}), start(plant1, {})
    c2.setFMUstate(c2.deSerializeFMUstate(blob_c))
    p2.setFMUstate(p2.deSerializeFMUstate(blob_p))
    again = closed_loop(c2, p2, composite, plant1, 600, t0=0.15, h=1e-3)
    assert np.array_equal(first, again)
    # The replayed window (the rest of the plan and beyond) differs from the same run
    # without the plan's torque: the restored state did carry the feedforward.
    c3, p3 = start(composite, {**TUNED, **SHAPED, **TWO_SINES}), start(plant1, {})
    closed_loop(c3, p3, composite, plant1, 150, h=1e-3)
    other = closed_loop(c3, p3, composite, plant1, 600, t0=0.15, h=1e-3)
    assert np.max(np.abs(first - other)) > 1.0
