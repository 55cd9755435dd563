"""FlexJointArm7 in closed loop through fmpy (scripts/cosim.py's master on
fmpy's FMU2Slave): the derived composite controller tracks the 7-joint arm
with its archive defaults, MSE <= 1e-3 over 5 s at h = 1e-4 (the same loop
as runner/tests/arm7.rs; measured 8.8e-5). The arm starts at the file's q0
(plant start values) on which the controller's reference is centred.
"""

from __future__ import annotations

import sys

import numpy as np

from fmi_helpers import FMU_DIR, ROOT, require_archive

sys.path.insert(0, str(ROOT / "scripts"))
from cosim import run_closed_loop  # noqa: E402


def test_derived_composite_tracks_the_seven_joint_arm_through_fmpy():
    plant = str(require_archive(FMU_DIR / "FlexJointArm7.fmu"))
    ctrl = str(require_archive(FMU_DIR / "FlexJointArm7_Composite.fmu"))
    r = run_closed_loop(ctrl, plant, h=1e-4, t_end=5.0, record=True)
    assert not r["diverged"], r["message"]
    assert r["n"] == 7 and r["samples"] == 50_000
    mse = r["mse"]
    assert 0.0 < mse <= 1e-3, mse
    # The reference moves every joint by 0.5 rad around q0: the loop tracks
    # motion, not a resting arm.
    assert np.all(np.ptp(r["q_d"], axis=0) > 0.9)
