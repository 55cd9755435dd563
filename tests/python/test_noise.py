"""Where the sensors' noise enters the RNN-DSC's torque, through fmpy:
FlexJointPlant behind JointSensors with white noise on the link velocity dq
only. The full tables are python/reproduction/reproduce_noise.py's."""

from __future__ import annotations


import pytest

from flexjoint_fmu import run_closed_loop
from flexjoint_fmu.laws import paper_law, paper_noise_gain
from flexjoint_fmu.realloop import ripple
from fmi_helpers import FMU_DIR, require_archive

# closed loops of 2 s at 1e-4 s: left out of `cargo xtask test --quick`.
pytestmark = pytest.mark.slow


H, T_END, SIGMA_DQ = 1e-4, 2.0, 1e-3


def quiet_sensors() -> dict:
    """JointSensors with every noise source and the quantization off (seed 2000)."""
    p = {f"sigma_{c}[1]": 0.0 for c in ("q", "qf", "dq", "dqf")}
    p.update({"counts_q[1]": 0.0, "counts_qf[1]": 0.0, "seed": 2000})
    return p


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
# x4d filter -> c s4 is derived by hand (flexjoint_fmu.laws.paper_noise_gain); the other
# paths add to it or cancel part of it, so agreement within a factor 2 is asked.
# (At tau = 3e-3 s the law oscillates on its own, so only the default tau.)
@pytest.mark.parametrize("gamma", [0.2, 0.25])
def test_the_paper_laws_link_velocity_noise_gain_is_the_filter_derivative_path(gamma):
    measured = _dq_noise_gain({**paper_law(), "paper.gamma": gamma})
    estimate = paper_noise_gain(gamma, 1e-3, H)
    assert 0.5 * estimate < measured < 2.0 * estimate, (measured, estimate)


def test_the_real_loop_law_does_not_differentiate_the_velocity_noise():
    paper = _dq_noise_gain(paper_law())
    filtered = _dq_noise_gain({})
    assert paper > 1e4, paper
    assert filtered < 1e-3 * paper, (filtered, paper)
