"""Wall time of fmi2Instantiate + fmi2SetupExperiment + initialization +
the first fmi2DoStep (1 ms) + fmi2Terminate + fmi2FreeInstance of a
controller archive through fmpy, the mean of K repetitions: the planned
start is solved at the first sample (one bounded least-squares problem per
joint), the robot file is read at instantiation.

    cargo xtask bundle
    .venv/bin/python flexjoint-cosim/benches/instantiate.py [K] [ARCHIVE ...]
"""

from __future__ import annotations

import os
import sys
import time

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
DEFAULT = ("FlexJointArm7_RnnDsc", "FlexJointArm7_Composite", "RnnDscController2", "RnnDscController")


def main() -> None:
    k = int(sys.argv[1]) if len(sys.argv) > 1 else 10
    for name in sys.argv[2:] or DEFAULT:
        path = os.path.join(ROOT, "target", "fmu", f"{name}.fmu")
        md = read_model_description(path)
        unzipped = extract(path)
        t0 = time.perf_counter()
        for _ in range(k):
            f = FMU2Slave(guid=md.guid, unzipDirectory=unzipped,
                          modelIdentifier=md.coSimulation.modelIdentifier, instanceName="c")
            f.instantiate()
            f.setupExperiment(startTime=0.0)
            f.enterInitializationMode()
            f.exitInitializationMode()
            f.doStep(0.0, 1e-3)
            f.terminate()
            f.freeInstance()
        print(f"{name:28s} {(time.perf_counter() - t0) / k * 1e3:6.1f} ms per instantiate, initialize, first step")


if __name__ == "__main__":
    main()
