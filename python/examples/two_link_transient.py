"""The two-link preset's error, second by second, on the nominal plant
without noise (FlexJointLoop2.ssp through the native runner, h = 1e-4 s,
Gauss-Seidel): how fast the start's transient decays, with and without
the planned start. Settings as `controller.NAME=VALUE` arguments.

    cargo xtask bundle && cargo build --release -p flexjoint-cosim
    .venv/bin/python python/examples/two_link_transient.py controller.start_shaping=false
"""

from __future__ import annotations

import os
import sys

import numpy as np

from flexjoint_fmu.systems import SSP_DIR, native


def value(v: str):
    if v in ("true", "false"):
        return v == "true"
    return int(v) if v.isdigit() else float(v)


def main() -> None:
    sets = {"controller.seed": 0}
    sets.update({k: value(v) for k, v in (a.split("=", 1) for a in sys.argv[1:])})
    r = native(os.path.join(SSP_DIR, "FlexJointLoop2.ssp"), 1e-4, sets=sets,
               order="gauss-seidel", series=True)
    s = r["series"]
    t = s["t"]
    for k in ("e[1]", "e[2]"):
        windows = [float(np.mean(s[k][(t >= a) & (t < a + 1)] ** 2)) for a in range(10)]
        print(k, " ".join(f"{a}-{a + 1} s: {w:.1e}" for a, w in enumerate(windows)))


if __name__ == "__main__":
    main()
