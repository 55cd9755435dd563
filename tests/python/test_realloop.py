"""The controller FMUs in a noisy 1 kHz loop, through fmpy (issue 10).

Between plant and controller: 2^18-count encoders on q and qf and white noise
(sigma 1e-5 rad on q, qf, 1e-2 rad/s on dq, dqf), the acceptance's sensors,
modelled here in numpy (the JointSensors FMU does the same in the three-FMU
loop). The contract's order at every point: plant outputs -> sensors ->
controller inputs -> u -> plant input -> fmi2DoStep on both. Short runs; the
long ones are realloop-study's (realloop-study/STUDY.md).
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest

from fmi_helpers import FMU_DIR, require_archive

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "scripts"))

from cosim import _close, _open  # noqa: E402
from realloop import loop as real_loop, ripple  # noqa: E402


def loop(controller: str, params: dict, h: float, t_end: float, seed: int = 0,
         corrupt_velocity: float = 0.0):
    """(u, e) of a noisy run of `controller` on FlexJointPlant (scripts/realloop.py)."""
    u, e, _ = real_loop(str(require_archive(FMU_DIR / f"{controller}.fmu")),
                        str(require_archive(FMU_DIR / "FlexJointPlant.fmu")),
                        params, h, t_end, seed=seed, corrupt_velocity=corrupt_velocity)
    return u, e


H = 1e-3


@pytest.mark.parametrize("controller", ["CompositeController"])
def test_composite_at_1_khz_with_noise_and_estimated_velocities(controller):
    u_m, e_m = loop(controller, {"u_max[1]": 50.0}, H, 3.0)
    u_e, e_e = loop(controller, {"u_max[1]": 50.0, "velocity_estimation": True}, H, 3.0)
    k0 = int(round(1.0 / H))
    mse_m, mse_e = float(np.mean(e_m[k0:] ** 2)), float(np.mean(e_e[k0:] ** 2))
    # The measured-velocity noise passes through K_v = 20: ~0.2 N.m of ripple
    # (realloop-study: 0.20); the estimator removes most of it (0.011).
    assert 0.1 < ripple(u_m, H) < 0.4
    assert ripple(u_e, H) < 0.05
    # Both track after the start; the estimated velocities do not cost tracking.
    assert mse_m < 2e-5 and mse_e < 2e-5, (mse_m, mse_e)
    assert np.all(np.abs(u_e) <= 50.0)


@pytest.mark.parametrize("params", [
    {"u_max[1]": 50.0, "command_filtered": True, "velocity_estimation": True},
    {"velocity_estimation": True},
])
def test_rnn_dsc_ignores_the_velocity_inputs_with_estimation(params):
    # Short: the command-filtered law diverges at 1 kHz after ~3 s (STUDY.md, 4);
    # 0.3 s shows the velocity inputs have no effect on u at all.
    u_a, _ = loop("RnnDscController", params, H, 0.3)
    u_b, _ = loop("RnnDscController", params, H, 0.3, corrupt_velocity=3.0)
    assert np.all(np.isfinite(u_a))
    assert np.array_equal(u_a, u_b)
    without = {k: v for k, v in params.items() if k != "velocity_estimation"}
    u_c, _ = loop("RnnDscController", without, H, 0.3)
    u_d, _ = loop("RnnDscController", without, H, 0.3, corrupt_velocity=3.0)
    assert not np.array_equal(u_c, u_d)


def test_a_changed_step_is_refused_with_velocity_estimation():
    ctrl = _open(str(require_archive(FMU_DIR / "CompositeController.fmu")), "c",
                 {"velocity_estimation": True})
    try:
        ctrl.fmu.doStep(0.0, 1e-3)
        with pytest.raises(Exception):
            ctrl.fmu.doStep(1e-3, 2e-3)
        assert any("changed from 0.001 s to 0.002 s" in m for _, m in ctrl.log), ctrl.log
    finally:
        _close(ctrl)
