"""SSP systems for the native runner (`flexjoint-cosim --ssp`) built from the
shipped FlexJointLoopSensors.ssp, and one-run helpers around the runner.

The shipped sensors loop is the single-link RNN-DSC; `sensors_loop` writes the
same system (plant -> sensors -> controller, the sensors' `t_meas` wired to the
controller's `t_meas`) for another controller, plant and sensors archive of
`n` joints, so that every master can run it with `--orchestration`.

    from flexjoint_fmu.systems import sensors_loop, native
    ssp = sensors_loop("CompositeController", "FlexJointPlant", "JointSensors", 1, "/tmp/x")
    r = native(ssp, h=1e-3, sets={"sensors.seed": 2000}, order="jacobi", series=True)
    r["mse"], r["series"]["u[1]"]
"""

from __future__ import annotations

import copy
import csv
import glob
import json
import math
import os
import re
import shutil
import subprocess
import tempfile
import zipfile
from typing import Dict, Optional

import numpy as np
from lxml import etree

from .paths import FMU, ROOT

SSP_DIR = os.path.join(ROOT, "target", "ssp")
RUNNER = os.environ.get("FLEXJOINT_RUNNER", os.path.join(ROOT, "target", "release", "flexjoint-cosim"))
TEMPLATE = os.path.join(SSP_DIR, "FlexJointLoopSensors.ssp")
SSD = "http://ssp-standard.org/SSP1/SystemStructureDescription"
JOINT1 = re.compile(r"^(\w+)\[1\]$")


def controller_plant_pairs() -> list[tuple[str, str]]:
    """The (controller, plant) archive pairs in target/fmu: the presets, then
    every robot-file build (`<ID>_RnnDsc.fmu`, `<ID>_Composite.fmu` on
    `<ID>.fmu`)."""
    pairs = [("RnnDscController", "FlexJointPlant"), ("CompositeController", "FlexJointPlant"),
             ("RnnDscController2", "FlexJointPlant2"), ("CompositeController2", "FlexJointPlant2")]
    for law in ("RnnDsc", "Composite"):
        for path in sorted(glob.glob(os.path.join(FMU, f"*_{law}.fmu"))):
            robot = os.path.basename(path)[: -len(f"_{law}.fmu")]
            if os.path.exists(os.path.join(FMU, f"{robot}.fmu")):
                pairs.append((f"{robot}_{law}", robot))
    return pairs


def sensors_loop(controller: str, plant: str, sensors: str, n: int, out_dir: str,
                 template: str = TEMPLATE) -> str:
    """Writes `<controller>_<plant>_Sensors.ssp` into out_dir: the shipped
    sensors loop with the archives of target/fmu/ named here (a name or a
    path), every per-joint connector and connection of joint 1 repeated for
    joints 2..n. Returns its path."""
    def archive(name):
        return name if name.endswith(".fmu") else os.path.join(FMU, f"{name}.fmu")
    sources = {"controller": archive(controller), "plant": archive(plant), "sensors": archive(sensors)}
    os.makedirs(out_dir, exist_ok=True)
    name = "_".join(os.path.basename(sources[k])[:-4] for k in ("controller", "plant")) + "_Sensors"
    path = os.path.join(out_dir, name + ".ssp")
    with zipfile.ZipFile(template) as z:
        ssd = etree.fromstring(z.read("SystemStructure.ssd"))
        parameter_sets = {i.filename: z.read(i.filename) for i in z.infolist() if i.filename.endswith(".ssv")}
    ns = {"ssd": SSD}
    for comp in ssd.iterfind(".//ssd:Component", ns):
        comp.set("source", f"resources/{os.path.basename(sources[comp.get('name')])}")
        box = comp.find("ssd:Connectors", ns)
        for k in list(box):
            m = JOINT1.match(k.get("name"))
            if m:
                for i in range(2, n + 1):
                    c = copy.deepcopy(k)
                    c.set("name", f"{m.group(1)}[{i}]")
                    box.append(c)
    box = ssd.find(".//ssd:Connections", ns)
    for k in list(box):
        a, b = JOINT1.match(k.get("startConnector")), JOINT1.match(k.get("endConnector"))
        if a and b:
            for i in range(2, n + 1):
                c = copy.deepcopy(k)
                c.set("startConnector", f"{a.group(1)}[{i}]")
                c.set("endConnector", f"{b.group(1)}[{i}]")
                box.append(c)
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("SystemStructure.ssd", etree.tostring(ssd, xml_declaration=True, encoding="UTF-8"))
        for f, data in parameter_sets.items():
            z.writestr(f, data)
        for src in sources.values():
            z.write(src, f"resources/{os.path.basename(src)}")
    return path


def _text(v) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float) and math.isinf(v):
        return "inf" if v > 0 else "-inf"
    return repr(v) if isinstance(v, float) else str(v)


def native(ssp, h: float, t_end: Optional[float] = None, sets: Optional[Dict[str, object]] = None,
           order: str = "gauss-seidel", series: bool = False, e_limit: Optional[float] = None,
           load_step: Optional[tuple] = None, runner: str = RUNNER) -> dict:
    """One run through the native runner of an SSP system (`ssp` its path) or
    of a controller and a plant archive (`ssp` a pair of paths): its JSON
    result, with `series` the recorded samples too (result["series"][column],
    columns t, q[i], q_d[i], e[i], u[i] as the runner's --csv writes them).
    `sets`: {"component.NAME": value}; load_step: (t, tau_L)."""
    if isinstance(ssp, (tuple, list)):
        system = ["--controller", ssp[0], "--plant", ssp[1]]
    else:
        system = ["--ssp", ssp]
    args = [runner, *system, "--h", repr(h), "--orchestration", order, "--json"]
    if t_end is not None:
        args += ["--t-end", repr(t_end)]
    if e_limit is not None:
        args += ["--e-limit", repr(e_limit)]
    if load_step is not None:
        args += ["--load-step", f"{load_step[0]!r}:{load_step[1]!r}"]
    for k, v in (sets or {}).items():
        args += ["--set", f"{k}={_text(v)}"]
    tmp = None
    if series:
        tmp = tempfile.mkdtemp(prefix="native-")
        args += ["--csv", os.path.join(tmp, "run.csv")]
    try:
        p = subprocess.run(args, capture_output=True, text=True)
        if p.returncode != 0:
            return {"error": (p.stderr or p.stdout).strip(), "args": args}
        r = json.loads(p.stdout)
        if series:
            with open(os.path.join(tmp, "run.csv")) as f:
                rows = list(csv.reader(f))
            head, data = rows[0], np.array(rows[1:], dtype=float)
            r["series"] = {c: data[:, j] for j, c in enumerate(head)}
        return r
    finally:
        if tmp:
            shutil.rmtree(tmp, ignore_errors=True)
