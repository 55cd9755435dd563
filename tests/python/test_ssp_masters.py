"""Three masters, one system: FlexJointLoop.ssp run unchanged (10 s,
h = 1e-4 s) by fmpy's simulate_ssp, by libcosim (libcosimpy) and by the
native runner (`flexjoint-cosim --ssp`), and by python/flexjoint_fmu/cosim.py's run_ssp.

fmpy and libcosim are Jacobi masters: every component steps on the inputs
of the previous communication point. The native runner is Gauss-Seidel (the
contract's orchestration). The system's controller is the RnnDsc archive's
default, the real-loop law, whose output is sampled: u at t_k is fixed by the
step that ends at t_k, so both orders give it the same inputs and the same
loop. What remains (docs/ssp.md):
- libcosim hands the outputs after initialization to the inputs: its run is
  the native runner's, one row later (libcosim records after the step), to
  rounding (fmpy and libcosim add h to the time in floating point);
- fmpy starts every connector at 0.0, so its plant gets u = 0 for the first
  step, and the controller, whose planned start assumed its first torque,
  restarts from the next consistent sample: the start differs, the tracking
  after it agrees (q within 1e-4 rad after 1 s), MSE within 1 %;
- all three MSEs within 10 % of each other (the acceptance);
- run_ssp and the native runner make the same FMI calls: identical numbers.
"""

from __future__ import annotations

import csv
import json
import subprocess

import numpy as np
import pytest

from flexjoint_fmu import run_ssp
from fmi_helpers import MISSING_HINT, ROOT, RUNNER, RUNNER_HINT

# libcosim and three masters on 10 s systems: left out of `cargo xtask test --quick`.
pytestmark = pytest.mark.slow


SSP = ROOT / "target" / "ssp" / "FlexJointLoop.ssp"
H, T_END = 1e-4, 10.0
N = int(round(T_END / H))


@pytest.fixture(scope="module")
def ssp():
    if not SSP.is_file():
        pytest.fail(f"{SSP} is missing: {MISSING_HINT}", pytrace=False)
    return str(SSP)


@pytest.fixture(scope="module")
def native(ssp, tmp_path_factory):
    if not RUNNER.is_file():
        pytest.fail(f"{RUNNER} is missing: {RUNNER_HINT}", pytrace=False)
    out = tmp_path_factory.mktemp("native") / "q.csv"
    p = subprocess.run([str(RUNNER), "--ssp", ssp, "--h", repr(H), "--json", "--csv", str(out)],
                       capture_output=True, text=True, check=True)
    r = json.loads(p.stdout)
    with open(out) as f:
        rows = list(csv.DictReader(f))
    r["q"] = np.array([float(x["q[1]"]) for x in rows])
    r["q_d"] = np.array([float(x["q_d[1]"]) for x in rows])
    return r


@pytest.fixture(scope="module")
def fmpy_jacobi(ssp):
    from fmpy.ssp.simulation import simulate_ssp
    r = simulate_ssp(ssp, stop_time=T_END, step_size=H)
    # Row k holds the outputs after the step from t_k: the values of t_k+1.
    # (fmpy adds h to the time in floating point; it may take one step more.)
    return r["plant.q[1]"][:N], r["controller.q_d[1]"][:N]


@pytest.fixture(scope="module")
def libcosim_jacobi(ssp):
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver
    log_output_level(CosimLogLevel.ERROR)
    ex = CosimExecution.from_ssp_file(ssp, step_size=int(round(H * 1e9)))
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    idx = {s.name.decode(): s.index for s in ex.slave_infos()}
    assert set(idx) == {"plant", "controller"}
    vr = {n: {v.name.decode(): v.reference for v in ex.slave_variables(i)} for n, i in idx.items()}
    p, c = idx["plant"], idx["controller"]
    vq, vqd = [vr["plant"]["q[1]"]], [vr["controller"]["q_d[1]"]]
    q, qd = np.empty(N), np.empty(N)
    for k in range(N):
        assert ex.step()
        q[k] = obs.last_real_values(p, vq)[0]
        qd[k] = obs.last_real_values(c, vqd)[0]
    return q, qd


def mse(q, qd):
    return float(np.mean((q - qd) ** 2))


def test_run_ssp_and_the_native_runner_agree_to_the_bit(ssp, native):
    r = run_ssp(ssp, h=H, record=False)
    assert r["order"] == ["plant", "controller"]
    for k in ("mse", "max_abs_e", "max_abs_u", "max_abs_u_after_1s", "samples", "diverged"):
        assert r[k] == native[k], k
    assert native["samples"] == N and not native["diverged"]


def test_the_two_jacobi_masters_agree_after_fmpys_zero_start(fmpy_jacobi, libcosim_jacobi):
    (qf, qdf), (ql, qdl) = fmpy_jacobi, libcosim_jacobi
    k1 = int(round(1.0 / H))
    assert np.max(np.abs(qf[k1:] - ql[k1:])) < 1e-4
    # The same reference at the same instants, up to fmpy's time, which adds
    # h in floating point (~1e-11 s of drift after 1e5 steps; |dq_d/dt| <= 2).
    assert np.max(np.abs(qdf - qdl)) < 1e-10
    assert abs(mse(qf, qdf) - mse(ql, qdl)) / mse(ql, qdl) < 1e-2


def test_gauss_seidel_and_jacobi_give_the_sampled_controller_the_same_loop(native, fmpy_jacobi,
                                                                           libcosim_jacobi):
    qn = native["q"]
    (ql, qdl), (qf, _) = libcosim_jacobi, fmpy_jacobi
    # libcosim row k is t_k+1, native row k is t_k: the same loop, to rounding.
    assert np.max(np.abs(qn[1:] - ql[:-1])) < 1e-9
    assert abs(native["mse"] - mse(ql, qdl)) / native["mse"] < 1e-6
    # fmpy's zero start, then the same tracking.
    k1 = int(round(1.0 / H))
    assert np.max(np.abs(qn[k1 + 1:] - qf[k1:-1])) < 1e-4
    # the acceptance: all three within 10 % of each other
    values = [native["mse"], mse(*fmpy_jacobi), mse(*libcosim_jacobi)]
    assert max(values) / min(values) < 1.10


def test_the_sensors_loop_starts_from_the_plants_state_in_every_master():
    """Plant started at q = 0.3 rad, sensors with a delay of two samples: the
    delay line is filled at initialization with the plant's initial state in
    the native runner (connections from outputs without feedthrough pass their
    start values on in Initialization Mode), in run_ssp and in cosim.py's
    three-FMU loop (which sets the sensors' inputs to the plant's state before
    their initialization); the three make the same FMI calls, so the metrics
    agree to the bit. A master that left the line at the sensors' start values
    (0) differs: the controller would see q = 0 for two samples."""
    sensors_ssp = ROOT / "target" / "ssp" / "FlexJointLoopSensors.ssp"
    if not sensors_ssp.is_file() or not RUNNER.is_file():
        pytest.fail(f"{sensors_ssp} or {RUNNER} is missing: {MISSING_HINT}", pytrace=False)
    from flexjoint_fmu import run_closed_loop
    h, t_end = 1e-4, 1.0
    sets = {"plant.q[1]": 0.3, "sensors.delay_samples": 2}
    # The reference starts 0.3 rad from the arm: a lost loop is |e| > 10 rad here (the
    # runner's default rule, the reference's swing of at least 0.25 rad, would call the
    # start itself lost).
    p = subprocess.run([str(RUNNER), "--ssp", str(sensors_ssp), "--h", repr(h), "--t-end", repr(t_end),
                        "--e-limit", "10", "--json"] + [a for k, v in sets.items() for a in ("--set", f"{k}={v}")],
                       capture_output=True, text=True, check=True)
    native = json.loads(p.stdout)
    ssp_run = run_ssp(str(sensors_ssp), h=h, t_end=t_end, parameters=sets, record=False, e_limit=10.0)
    fmu = ROOT / "target" / "fmu"
    three = run_closed_loop(str(fmu / "RnnDscController.fmu"), str(fmu / "FlexJointPlant.fmu"), h=h,
                            t_end=t_end, plant_parameters={"q[1]": 0.3},
                            sensors=str(fmu / "JointSensors.fmu"),
                            sensors_parameters={"delay_samples": 2}, record=False, e_limit=10.0)
    assert native["mse"] is not None and not native["diverged"]
    for k in ("mse", "max_abs_u", "samples"):
        assert ssp_run[k] == native[k] == three[k], k


def test_fmpys_unset_start_costs_the_arm_only_the_plants_first_torque():
    """FlexJointArm7_Loop.ssp (the arm at its start pose, the reference from
    there) through fmpy's simulate_ssp, which starts every connection at 0:
    the controller's first sample is q = qf = 0 on every joint, 0.8-2.4 rad
    from the robot. It stands in for it with the robot at rest at its pose
    (the reference's offset, the robot file's q0), so the torque fmpy hands the plant for the second step
    (its first row, computed from the unset sample) is the native runner's at
    t = h to 1 %, not a saturated one. The plant's zero torque in the first
    step, which the master imposes, the controller finds at its first
    measured sample and returns in the torques after it, so the tracking
    error over the first second is within 10 % of the native run's."""
    arm = ROOT / "target" / "ssp" / "FlexJointArm7_Loop.ssp"
    if not arm.is_file() or not RUNNER.is_file():
        pytest.fail(f"{arm} or {RUNNER} is missing: {MISSING_HINT}", pytrace=False)
    from fmpy.ssp.simulation import simulate_ssp
    from flexjoint_fmu.systems import native as native_run
    h, t_end = 1e-3, 1.0
    nat = native_run(str(arm), h, t_end=t_end, series=True)
    s = nat["series"]
    n = sum(1 for c in s if c.startswith("u["))
    f = simulate_ssp(str(arm), stop_time=t_end, step_size=h)
    u_nat = np.array([s[f"u[{i}]"][1] for i in range(1, n + 1)])
    u_fmpy = np.array([f[f"controller.u[{i}]"][0] for i in range(1, n + 1)])
    assert np.max(np.abs(u_fmpy - u_nat) / np.abs(u_nat)) < 1e-2, (u_fmpy, u_nat)
    # fmpy's row k holds t_(k+1); the runner's sample k holds t_k.
    e_fmpy = np.concatenate([f[f"plant.q[{i}]"][:-1] - f[f"controller.q_d[{i}]"][:-1] for i in range(1, n + 1)])
    e_nat = np.concatenate([s[f"e[{i}]"][1:] for i in range(1, n + 1)])
    ratio = np.mean(e_fmpy ** 2) / np.mean(e_nat ** 2)
    assert 1.0 <= ratio < 1.1, ratio
