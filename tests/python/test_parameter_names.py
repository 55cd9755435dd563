"""Every per-joint parameter of every archive, set to an invalid value, is
refused with its FMU name and its 1-based index (and never the 0-based
index of the math crates)."""

from __future__ import annotations

import math
import re
from pathlib import Path

import pytest
from fmpy import read_model_description
from fmpy.fmi1 import FMICallException

from fmi_helpers import FMU_DIR, Archive, LogCapture

PER_JOINT = re.compile(r"(\w+)\[(\d+)\]")

# Parameters of any sign or value: only a non-finite value is invalid.
SIGNED = re.compile(r"ref_\w+|bias_\w+|com_[xyz]|I(xy|xz|yz)")


def kind(path: Path) -> str:
    """controller (a u[1] output, no der(q[1])), plant (der(q[1])) or sensors."""
    names = {v.name for v in read_model_description(str(path)).modelVariables}
    if "der(q[1])" in names:
        return "plant"
    return "controller" if "u[1]" in names else "sensors"


# Parameters each kind must have among its per-joint ones, so that the test
# cannot pass on an archive whose table lost them.
EXPECTED = {
    "controller": {"u_max", "nom_I", "ref_amplitude"},
    "plant": {"m", "K", "J", "B", "Fv", "Fc"},
    "sensors": {"sigma_q", "counts_q", "bias_q"},
}


def invalid_value(base: str) -> float:
    """A value outside the parameter's range: everything else is > 0 or >= 0."""
    return math.inf if SIGNED.fullmatch(base) else -1.0


@pytest.mark.parametrize("path", sorted(FMU_DIR.glob("*.fmu")), ids=lambda p: p.stem)
def test_each_per_joint_parameter_is_refused_with_its_1_based_name(path, tmp_path):
    a = Archive.extract(path, tmp_path / "u")
    per_joint = [v for v in a.md.modelVariables
                 if v.causality == "parameter" and v.type == "Real" and PER_JOINT.fullmatch(v.name)]
    assert per_joint, path
    bases = set()
    for v in per_joint:
        base, k = PER_JOINT.fullmatch(v.name).groups()
        bases.add(base)
        log = LogCapture()
        fmu = a.slave(log=log)
        fmu.setupExperiment(startTime=0.0)
        with pytest.raises(FMICallException):
            fmu.setReal([v.valueReference], [invalid_value(base)])
            fmu.enterInitializationMode()
            fmu.exitInitializationMode()
        errors = log.messages(3)
        assert any(v.name in m for m in errors), (v.name, log.text())
        wrong = f"{base}[{int(k) - 1}]"
        assert not any(wrong in m for m in errors), (v.name, log.text())
        fmu.freeInstance()
    assert EXPECTED[kind(path)] <= bases, bases
