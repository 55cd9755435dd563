"""Every robot-file build's closed loop behind its `_Sensors` archive through
fmpy (`ID_Loop_Sensors.ssp`, `ID_Loop_Composite_Sensors.ssp`: plant,
sensors at their defaults, 2^18 counts and noise, controller), h = 1e-3,
10 s, fmpy's Jacobi order (connections start at 0): on the nominal plant,
with a 2 kg payload the controllers do not know (at the last link's frame
origin of FlexJointArm7, at the tip of FlexJointPlant3's last link) and
with Coulomb friction on every joint (FlexJointPlant3's file has its own;
FlexJointArm7's file has none, so the plant is given the published values
of Gaz et al. for the Franka Emika Panda, the harness's
`studies::families::FLEXJOINTARM7_COULOMB`).

fmpy's run is the in-process family harness's Jacobi run (`studies::families`,
the presets' table of docs/robots.md) to rounding while both are the same
loop: the worst joint's MSE over 1-2 s agrees to 1e-6. Later a last-bit
difference flips an encoder level in one run and not the other, and from
there the two are two runs of the same noisy loop (on FlexJointArm7 the
torques agree to 1e-11 at 1 s and 1e-10 at 3 s, and differ by 0.3 N m at 6 s),
so the steady-state MSE (2-10 s) is checked against the acceptance's bounds
(RNN-DSC 1e-5, composite 1e-4; x3 with the unknown payload) where the
harness meets them: FlexJointPlant3 with 2 kg unknown does not (a 2 kg mass
at the tip of a 0.3 kg link): the RNN-DSC's row asserts the agreement, the
composite's that the loop is reported lost (fmi2Discard), as the harness
loses it.
"""

from __future__ import annotations

import tomllib
from types import SimpleNamespace

import numpy as np
import pytest

from fmi_helpers import MISSING_HINT, ROOT

# 3 FMUs through ctypes for 10 000 steps, twelve systems: ~50 s.
pytestmark = pytest.mark.slow

# Gaz et al., IEEE RA-L 4(4) 2019: half the swing phi_1 / 2 of the identified
# sigmoid friction of each Panda joint (N m), smoothed over 0.1 rad/s as in
# the harness (arm_families::COULOMB_VELOCITY).
ARM7_COULOMB = [0.273, 0.436, 0.320, 0.640, 0.420, 0.152, 0.282]
COULOMB_VELOCITY = 0.1


def unknown_payload(robot: str) -> dict[str, float]:
    """The plant's parameters with 2 kg the controllers do not know."""
    if robot == "FlexJointArm7":
        return {"plant.payload_m": 2.0}
    links = tomllib.loads((ROOT / "robots" / "three-link-coulomb.toml").read_text())["link"]
    last = links[-1]
    m0, m1, lc, length = last["m"], 2.0, last["lc"], last["l"]
    c = (m0 * lc + m1 * length) / (m0 + m1)
    inertia = last["I"] + m0 * (lc - c) ** 2 + m1 * (length - c) ** 2
    k = len(links)
    return {f"plant.m[{k}]": m0 + m1, f"plant.lc[{k}]": c, f"plant.I[{k}]": inertia}


def coulomb(robot: str) -> dict[str, float]:
    """Coulomb friction on every joint, smoothed as in the harness."""
    sets = {"plant.coulomb_velocity": COULOMB_VELOCITY}
    if robot == "FlexJointArm7":
        sets.update({f"plant.Fc[{i + 1}]": f for i, f in enumerate(ARM7_COULOMB)})
    return sets


SCENARIOS = {"nominal": lambda robot: {}, "2 kg unknown": unknown_payload, "Coulomb": coulomb}

# (robot, joints, controller) -> {scenario: the harness's worst-joint MSE over
# 1-2 s} from `target/release/families --files
# robots/arm7.toml,robots/three-link-coulomb.toml --order jacobi --early
# [--payload 2 | --coulomb]` (its "early" figure).
HARNESS = {
    ("FlexJointArm7", 7, "RnnDsc"): {"nominal": 2.163059237e-7, "2 kg unknown": 2.226023213e-6,
                                     "Coulomb": 2.312581331e-7},
    ("FlexJointArm7", 7, "Composite"): {"nominal": 4.210113955e-8, "2 kg unknown": 4.010386772e-6,
                                        "Coulomb": 1.293853840e-7},
    ("FlexJointPlant3", 3, "RnnDsc"): {"nominal": 3.984592518e-6, "2 kg unknown": 5.496295754e-2,
                                       "Coulomb": 3.975583959e-6},
    # None: the harness loses the loop (at 2.87 s, joint 3).
    ("FlexJointPlant3", 3, "Composite"): {"nominal": 2.686059187e-6, "2 kg unknown": None,
                                          "Coulomb": 2.664744814e-6},
}
BOUND = {"RnnDsc": 1e-5, "Composite": 1e-4}
OUTSIDE = {("FlexJointPlant3", "2 kg unknown")}

CASES = [(key, scenario) for key in HARNESS for scenario in SCENARIOS]


@pytest.mark.parametrize("key,scenario", CASES, ids=[f"{k[0]}-{k[2]}-{s}" for k, s in CASES])
def test_robot_loop_behind_sensors_tracks_through_fmpy(key, scenario, capfd):
    from fmpy.ssp.simulation import simulate_ssp
    robot, n, controller = key
    system = f"{robot}_Loop_Sensors" if controller == "RnnDsc" else f"{robot}_Loop_Composite_Sensors"
    path = ROOT / "target" / "ssp" / f"{system}.ssp"
    if not path.is_file():
        pytest.fail(f"{path} is missing: {MISSING_HINT}", pytrace=False)
    sets = SCENARIOS[scenario](robot)
    parameters = SimpleNamespace(parameters=[SimpleNamespace(name=k, value=v) for k, v in sets.items()])
    harness = HARNESS[key][scenario]
    if harness is None:
        # The controller ends the run with fmi2Discard naming the lost joint.
        with pytest.raises(Exception, match="discard"):
            simulate_ssp(str(path), stop_time=10.0, step_size=1e-3, parameter_set=parameters)
        assert "the loop is lost: |q[3] - q_cmd[3]|" in capfd.readouterr().out
        return
    r = simulate_ssp(str(path), stop_time=10.0, step_size=1e-3, parameter_set=parameters)

    def worst_over(k0: int, k1: int) -> tuple[float, list[float]]:
        # fmpy's row j holds the outputs after the step from t_j: the
        # harness's samples k0..k1 (t_k) are its rows k0 - 1..k1 - 1.
        rows = slice(k0 - 1, k1 - 1)
        mse = [float(np.mean((r[f"plant.q[{i}]"][rows] - r[f"controller.q_d[{i}]"][rows]) ** 2))
               for i in range(1, n + 1)]
        return max(mse), mse

    early, _ = worst_over(1000, 2000)
    assert abs(early / harness - 1.0) < 1e-6, (system, scenario, early, harness)
    worst, mse = worst_over(2000, 10000)
    assert np.isfinite(worst), (system, scenario, mse)
    if (robot, scenario) not in OUTSIDE:
        limit = BOUND[controller] * (3.0 if scenario == "2 kg unknown" else 1.0)
        assert worst <= limit, (system, scenario, mse)
