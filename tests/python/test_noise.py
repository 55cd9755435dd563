"""Where the sensors' noise enters the RNN-DSC's torque (issue 10, item 4),
through fmpy: FlexJointPlant behind JointSensors with white noise on the link
velocity dq only. The full tables are scripts/reproduce_noise.py's."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

from fmi_helpers import FMU_DIR, require_archive

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "scripts"))

from cosim import run_closed_loop  # noqa: E402
from realloop import ripple  # noqa: E402
from reproduce_noise import gain_estimate, quiet_sensors  # noqa: E402

H, T_END, SIGMA_DQ = 1e-4, 2.0, 1e-3


def _dq_noise_gain(params: dict) -> float:
    """Torque ripple per rad/s of white noise on the measured link velocity."""
    c = require_archive(FMU_DIR / "RnnDscController.fmu")
    p = require_archive(FMU_DIR / "FlexJointPlant.fmu")
    s = require_archive(FMU_DIR / "JointSensors.fmu")
    sensors = quiet_sensors()
    sensors["sigma_dq[1]"] = SIGMA_DQ
    r = run_closed_loop(str(c), str(p), h=H, t_end=T_END, controller_parameters=params,
                        record=True, sensors=str(s), sensors_parameters=sensors)
    assert not r["diverged"], r["message"]
    return ripple(r["u"][:, 0], H) / SIGMA_DQ


# The leading-order path dq -> c s2 -> filter derivative (x3bar - x3d)/tau3 ->
# x4d filter -> c s4 is derived by hand (reproduce_noise.gain_estimate); the other
# paths add to it or cancel part of it, so agreement within a factor 2 is asked.
# (At tau = 3e-3 s the law oscillates on its own, so only the default tau.)
@pytest.mark.parametrize("gamma", [0.2, 0.25])
def test_the_paper_laws_link_velocity_noise_gain_is_the_filter_derivative_path(gamma):
    measured = _dq_noise_gain({"gamma": gamma})
    estimate = gain_estimate(gamma, 1e-3, H)
    assert 0.5 * estimate < measured < 2.0 * estimate, (measured, estimate)


def test_the_command_filtered_law_does_not_differentiate_the_velocity_noise():
    paper = _dq_noise_gain({})
    filtered = _dq_noise_gain({"command_filtered": True})
    assert paper > 1e4, paper
    assert filtered < 1e-3 * paper, (filtered, paper)
