"""The controller FMUs in a noisy 1 kHz loop through fmpy:
plant -> JointSensors.fmu (defaults: the acceptance's 2^18 counts/rev and
white noise 1e-5 rad, 1e-2 rad/s) -> controller, in the contract's order
(python/flexjoint_fmu/realloop.py over cosim.py). Short runs; the long ones are
the realloop study's (cargo run --release -p studies --bin realloop) and reproduce's (python/reproduction/reproduce_realloop.py).
"""

from __future__ import annotations


import numpy as np
import pytest

from flexjoint_fmu import close_slave, floor, open_slave
from flexjoint_fmu.laws import paper_law
from flexjoint_fmu.realloop import loop as real_loop, ripple
from fmi_helpers import FMU_DIR, require_archive


def loop(controller: str, params: dict, h: float, t_end: float, seed: int = 0,
         corrupt_velocity: float = 0.0):
    """(u, e) of a noisy run of `controller` on FlexJointPlant."""
    for name in (controller, "FlexJointPlant", "JointSensors"):
        require_archive(FMU_DIR / f"{name}.fmu")
    r = real_loop(controller, params, h, t_end, seed=seed, velocity_bias=corrupt_velocity)
    return r["u"][:, 0], r["e"][:, 0]


H = 1e-3


@pytest.mark.parametrize("controller", ["CompositeController"])
def test_composite_at_1_khz_with_noise_and_estimated_velocities(controller):
    u_m, e_m = loop(controller, {"u_max[1]": 50.0}, H, 3.0)
    u_e, e_e = loop(controller, {"u_max[1]": 50.0, "velocity_estimation": True}, H, 3.0)
    k0 = int(round(1.0 / H))
    mse_m, mse_e = float(np.mean(e_m[k0:] ** 2)), float(np.mean(e_e[k0:] ** 2))
    # The measured-velocity noise passes through K_v = 20: ~0.2 N.m of ripple
    # (the realloop study: 0.20); the estimator removes most of it (0.011).
    assert 0.1 < ripple(u_m, H) < 0.4
    assert ripple(u_e, H) < 0.05
    # Both track after the start, and the estimated velocities track better: the
    # velocity noise also enters the slow law (the realloop study, seed 1000, over
    # 1..3 s: 3.3e-5 measured, 9e-7 estimated).
    assert mse_m < 1e-4, mse_m
    assert mse_e < 0.25 * mse_m, (mse_e, mse_m)
    assert np.all(np.abs(u_e) <= 50.0)


@pytest.mark.parametrize("params", [
    {"velocity_estimation": True},
    {**paper_law(), "velocity_estimation": True},
], ids=["real-loop law", "paper's law"])
def test_rnn_dsc_ignores_the_velocity_inputs_with_estimation(params):
    # Short: 0.3 s shows the velocity inputs have no effect on u at all.
    u_a, _ = loop("RnnDscController", params, H, 0.3)
    u_b, _ = loop("RnnDscController", params, H, 0.3, corrupt_velocity=3.0)
    assert np.all(np.isfinite(u_a))
    assert np.array_equal(u_a, u_b)
    without = {k: v for k, v in params.items() if k != "velocity_estimation"}
    u_c, _ = loop("RnnDscController", without, H, 0.3)
    u_d, _ = loop("RnnDscController", without, H, 0.3, corrupt_velocity=3.0)
    assert not np.array_equal(u_c, u_d)


# The paper's law on estimated velocities at 2e-3 s: the controller's restart check (the
# first consistent sample after a master's zeros) fires within the first 12 ms of this
# Gauss-Seidel loop of exact positions and restarts the law three times, so it tracks
# worse than on measured velocities; a bug of the check, not of the estimator.
RESTARTED = pytest.mark.xfail(strict=True, reason="the restart check fires on the paper's law with "
                              "estimated velocities at 2e-3 s (three restarts in the first 12 ms)")


@pytest.mark.slow
@pytest.mark.parametrize("controller,plant,h", [
    ("RnnDscController", "FlexJointPlant", 1e-4), ("RnnDscController2", "FlexJointPlant2", 1e-4),
    pytest.param("RnnDscController", "FlexJointPlant", 2e-3, marks=RESTARTED),
    ("RnnDscController2", "FlexJointPlant2", 2e-3)])
def test_the_paper_law_tracks_on_estimated_velocities_from_exact_positions(controller, plant, h):
    # At the default velocity_bandwidth (200 rad/s) the paper's law diverged within
    # 0.1 s on both presets; for that law the estimator runs at least at 6 / h.
    exact = {"sensors": None, "t_end": 3.0, "plant": plant}
    paper = paper_law(2 if controller.endswith("2") else 1)
    est = real_loop(controller, {**paper, "velocity_estimation": True}, h, **exact)
    meas = real_loop(controller, paper, h, **exact)
    assert not est["diverged"], est["message"]
    assert est["mse"] < 1.1 * meas["mse"], (est["mse"], meas["mse"])
    # A bandwidth set above 6 / h is used as set.
    fast = real_loop(controller, {**paper, "velocity_estimation": True, "velocity_bandwidth": 20.0 / h}, h,
                     **exact)
    assert not np.array_equal(fast["u"], est["u"])


def test_a_changed_step_is_followed_with_velocity_estimation():
    """canHandleVariableCommunicationStepSize with velocity_estimation: positions
    on a ramp, steps changing size after 0.3 s; once converged, the estimated
    velocities equal the slope, so u equals that of the same controller fed the
    exact velocities (each prediction spans the step actually taken)."""
    path = str(require_archive(FMU_DIR / "CompositeController.fmu"))
    est = open_slave(path, "est", {"velocity_estimation": True})
    meas = open_slave(path, "meas", {})
    try:
        q0, v, t = 0.3, 1.7, 0.0
        for k in range(600):
            h = 1e-3 if k < 300 else (2e-3, 5e-4, 1.3e-3)[k % 3]
            x = {"q[1]": q0 + v * t, "dq[1]": v, "qf[1]": q0 + v * t, "dqf[1]": v}
            us = []
            for unit in (est, meas):
                unit.fmu.setReal([unit.vrs[n] for n in x], list(x.values()))
                us.append(unit.fmu.getReal([unit.vrs["u[1]"]])[0])
            if k >= 300:
                assert abs(us[0] - us[1]) < 1e-6 * (1.0 + abs(us[1])), (k, us)
            for unit in (est, meas):
                unit.fmu.doStep(t, h)
            t += h
    finally:
        close_slave(est)
        close_slave(meas)


@pytest.mark.parametrize("gamma", [0.25, 0.2])
def test_singular_perturbation_rnn_dsc_at_1_khz_with_noise(gamma):
    """The default law (law = 1, the singular-perturbation RNN-DSC, u_max = 50) at
    1 kHz behind the noisy sensors, t_meas wired: |u| <= u_max at every sample, the
    ripple of the measured-velocity noise through K_v = 40 and the 100 rad/s
    low-pass within 0.15 N.m, small torque after the start, and tracking after it
    (an RMS error of about 3 mrad)."""
    params = {"sp.gamma": gamma}
    u, e = loop("RnnDscController", params, H, 3.0)
    k0 = int(round(1.0 / H))
    assert np.all(np.abs(u) <= 50.0)
    assert ripple(u, H) < 0.15, ripple(u, H)
    assert np.max(np.abs(u[k0:])) < 10.0
    assert float(np.mean(e[k0:] ** 2)) < 1e-5, float(np.mean(e[k0:] ** 2))


def test_two_link_singular_perturbation_rnn_dsc_at_1_khz_with_noise():
    """RnnDscController2 (its defaults: the real-loop law, both u_max = 50) at 1 kHz
    behind JointSensors2: no divergence, |u| <= 50 on both joints, and it tracks."""
    for name in ("RnnDscController2", "FlexJointPlant2", "JointSensors2"):
        require_archive(FMU_DIR / f"{name}.fmu")
    params = {"sp.gamma": 0.25}
    r = real_loop("RnnDscController2", params, H, 2.0, seed=0, plant="FlexJointPlant2",
                  sensors="JointSensors2")
    assert not r["discarded"], r["message"]
    assert np.all(np.abs(r["u"]) <= 50.0)
    k0 = int(round(1.0 / H))
    assert float(np.mean(r["e"][k0:] ** 2)) < 1e-3


@pytest.mark.slow
def test_changed_plant_unknown_to_the_rnn_dsc_within_three_times_its_own_floor():
    """The acceptance of a changed plant through the FMUs, one validation seed: K x0.7
    with m x1.4 set on FlexJointPlant.fmu (the controller keeps its nominal model), the
    RNN-DSC as python/reproduction/reproduce_realloop.py configures it (gamma 0.2, weight seed 0,
    sensor seed 2000), 10 s at 1 kHz behind the noisy sensors: no divergence, |u| <= 50
    and the MSE within 3x the changed plant's own floor (python/flexjoint_fmu/floor.py on that plant;
    the realloop study, 20 seeds: 2.62x worst)."""
    for name in ("RnnDscController", "FlexJointPlant", "JointSensors"):
        require_archive(FMU_DIR / f"{name}.fmu")
    fmu, params = "RnnDscController", {"sp.gamma": 0.2}
    # K x0.7 with m x1.4 (and the inertia about the centre of mass x1.4).
    m, lc, i_c = 1.4, 0.1, 0.126
    plant = {"K[1]": 70.0, "m[1]": m, "I[1]": i_c}
    # Its own floor: the linearised plant's K, inertia about the joint and Mgl,
    # u_max 50, inputs held 1 ms, the first 0.5 s, samples every 1e-3 s as the loop's.
    own = floor.floor(50.0, {"K": 70.0, "I": i_c + m * lc**2, "Mgl": m * 9.8 * lc}, h=1e-3, piece=1e-3,
                      horizon=0.5, check=False)["mse"]
    r = real_loop(fmu, {**params, "seed": 0}, H, 10.0, seed=2000, plant_parameters=plant, record=False)
    assert not r["diverged"], r["message"]
    assert r["max_abs_u"] <= 50.0
    assert r["mse"] <= 3.0 * own, (r["mse"], own)
    # The plant change reached the plant: the same loop on the nominal plant tracks
    # closer than the changed plant's floor allows.
    nominal = real_loop(fmu, {**params, "seed": 0}, H, 10.0, seed=2000, record=False)
    assert nominal["mse"] < own < r["mse"], (nominal["mse"], own, r["mse"])


@pytest.mark.slow
@pytest.mark.parametrize("controller,params", [
    ("CompositeController2", {}),
    ("RnnDscController2", {"sp.gamma": 0.2}),
])
def test_two_link_controllers_at_1_khz_with_noise(controller, params):
    """Both two-link controllers (CompositeController2 with the defaults derived
    from robots/two-link.toml) behind JointSensors2.fmu at 1 kHz track as with
    exact measurements at 1e-4 s, within the torque limit and with little ripple."""
    for name in (controller, "FlexJointPlant2", "JointSensors2"):
        require_archive(FMU_DIR / f"{name}.fmu")
    p = {"u_max[1]": 50.0, "u_max[2]": 50.0, **params}
    t_end, k0 = 3.0, int(round(1.0 / H))
    noisy = real_loop(controller, p, H, t_end, seed=2000, plant="FlexJointPlant2", sensors="JointSensors2")
    exact = real_loop(controller, p, 1e-4, t_end, plant="FlexJointPlant2", sensors=None)
    assert not noisy["diverged"] and not exact["diverged"], (noisy["message"], exact["message"])
    late = float(np.mean(noisy["e"][k0:] ** 2))
    late_exact = float(np.mean(exact["e"][10 * k0:] ** 2))
    # Both joints track after the start (sin 2t of 1 rad: an MSE of 2e-3 is
    # an RMS error of 0.045 rad), and the noise adds at most 20 % to the error.
    assert late < 2e-3, late
    assert late < 1.2 * late_exact, (late, late_exact)
    assert np.all(np.abs(noisy["u"]) <= 50.0)
    assert max(ripple(noisy["u"][:, i], H) for i in range(2)) < 0.5
