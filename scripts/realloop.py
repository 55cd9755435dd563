"""A controller FMU and the plant FMU in a real loop through fmpy (issue 10).

Between plant and controller: encoders of `counts` counts per revolution on q
and qf, white noise (sigma_pos on q, qf; sigma_vel on dq, dqf) and a delay of
`delay` communication steps, the semantics of the JointSensors FMU, in numpy.
The contract's order at every point: plant outputs -> sensors -> controller
inputs -> u -> plant input -> fmi2DoStep on both. Single joint.

    from realloop import loop, ripple
    u, e = loop("target/fmu/CompositeController.fmu", "target/fmu/FlexJointPlant.fmu",
                {"u_max[1]": 50.0, "velocity_estimation": True}, h=1e-3, t_end=10.0, seed=2000)
"""

from __future__ import annotations

import math
from collections import deque

import numpy as np

from cosim import _close, _open

STATES = ["q[1]", "dq[1]", "qf[1]", "dqf[1]"]
ENCODER = {"counts": 2**18, "sigma_pos": 1e-5, "sigma_vel": 1e-2}


def loop(controller: str, plant: str, params: dict, h: float, t_end: float, seed: int = 0,
         delay: int = 0, corrupt_velocity: float = 0.0, sensors: dict = ENCODER):
    """Returns (u, e, diverged_at): u and the true tracking error q - q_d per
    sample (NaN after a refused step), and the time of the first refused step or
    |e| > 10 rad (None if none)."""
    ctrl = _open(controller, "controller", params)
    plnt = _open(plant, "plant", {})
    rng = np.random.default_rng(seed)
    count = 2 * math.pi / sensors["counts"] if sensors["counts"] else 0.0
    line: deque = deque()
    try:
        pv = [plnt.vrs[s] for s in STATES]
        cv = [ctrl.vrs[s] for s in STATES]
        cu, cqd, pu = ctrl.vrs["u[1]"], ctrl.vrs["q_d[1]"], plnt.vrs["u[1]"]
        steps = int(round(t_end / h))
        us, es = np.full(steps, np.nan), np.full(steps, np.nan)
        # The noise of the whole run, drawn up front: [q, dq, qf, dqf] per sample.
        noise = rng.normal(0.0, 1.0, (steps, 4)) * np.array(
            [sensors["sigma_pos"], sensors["sigma_vel"], sensors["sigma_pos"], sensors["sigma_vel"]])
        noise[:, [1, 3]] += corrupt_velocity
        for k in range(steps):
            t = k * h
            x = plnt.fmu.getReal(pv)
            y = [round(v / count) * count if count and j % 2 == 0 else v for j, v in enumerate(x)]
            y = [v + w for v, w in zip(y, noise[k].tolist())]
            if not line:
                line.extend([y] * delay)
            line.append(y)
            ctrl.fmu.setReal(cv, line.popleft())
            u, qd = ctrl.fmu.getReal([cu, cqd])
            plnt.fmu.setReal([pu], [u])
            us[k] = u
            es[k] = x[0] - qd
            if abs(es[k]) > 10.0:
                return us, es, t
            try:
                ctrl.fmu.doStep(t, h)
                plnt.fmu.doStep(t, h)
            except Exception:
                return us, es, t
        return us, es, None
    finally:
        _close(ctrl)
        _close(plnt)


def ripple(u: np.ndarray, h: float) -> float:
    """RMS over t >= 1 s of u minus its centred 20 ms moving average."""
    m = int(round(0.02 / h))
    avg = np.convolve(u, np.ones(m) / m, mode="same")
    k0 = int(round(1.0 / h))
    return float(np.sqrt(np.mean((u - avg)[k0:-m] ** 2)))
