"""Every robot-file build's closed loop behind its `_Sensors` archive through
fmpy (`ID_Loop_Sensors.ssp`, `ID_Loop_Composite_Sensors.ssp`: plant,
sensors at their defaults, 2^18 counts and noise, controller), h = 1e-3,
10 s, fmpy's Jacobi order (connections start at 0).

The worst joint's steady-state MSE (2-10 s) equals the in-process family
harness's Jacobi run (`studies::families`, docs/robots.md "The design
rule", the presets' table) within 1 %, and FlexJointArm7 is within the
acceptance's bounds (RNN-DSC 1e-5, composite 1e-4). FlexJointPlant3 is not
within the RNN-DSC's 1e-5 (2.3e-5: its joints' slow loops are below the
validated w_s, and `cargo xtask bundle` warns so).
"""

from __future__ import annotations

import numpy as np
import pytest

from fmi_helpers import MISSING_HINT, ROOT

# 3 FMUs through ctypes for 10 000 steps, four systems: ~16 s.
pytestmark = pytest.mark.slow

# system -> (joints, the harness's worst-joint MSE, the bound it must keep)
CASES = {
    "FlexJointArm7_Loop_Sensors": (7, 3.07e-6, 1e-5),
    "FlexJointArm7_Loop_Composite_Sensors": (7, 5.85e-6, 1e-4),
    "FlexJointPlant3_Loop_Sensors": (3, 4.55e-6, 1e-4),
    "FlexJointPlant3_Loop_Composite_Sensors": (3, 1.06e-5, 1e-4),
}


@pytest.mark.parametrize("name", sorted(CASES))
def test_robot_loop_behind_sensors_tracks_through_fmpy(name):
    from fmpy.ssp.simulation import simulate_ssp
    path = ROOT / "target" / "ssp" / f"{name}.ssp"
    if not path.is_file():
        pytest.fail(f"{path} is missing: {MISSING_HINT}", pytrace=False)
    n, harness, bound = CASES[name]
    r = simulate_ssp(str(path), stop_time=10.0, step_size=1e-3)
    t = r["time"]
    steady = (t >= 2.0) & (t < 10.0)
    mse = [float(np.mean((r[f"plant.q[{i}]"][steady] - r[f"controller.q_d[{i}]"][steady]) ** 2))
           for i in range(1, n + 1)]
    worst = max(mse)
    assert np.isfinite(worst) and worst <= bound, (name, mse)
    assert abs(worst / harness - 1.0) < 0.01, (name, worst, harness)
