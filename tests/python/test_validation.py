"""Static checks of the archives: fmpy's validator and the interface contract
(/work/shared/fmu-interface.md) as seen in modelDescription.xml."""

from __future__ import annotations

import math
import zipfile

import pytest
from fmpy import read_model_description
from fmpy.validation import validate_fmu

import reference_models as ref
from fmi_helpers import archive_paths, require_archive


@pytest.mark.parametrize("path", archive_paths(), ids=lambda p: p.name)
def test_validate_fmu_reports_no_problems(path):
    """fmpy.validation.validate_fmu returns [] for every target/fmu/*.fmu
    (the required plant archives are listed even when absent, so a missing
    one fails instead of being silently skipped)."""
    require_archive(path)
    problems = validate_fmu(str(path))
    assert problems == [], "\n".join(problems)


@pytest.mark.parametrize("path", archive_paths(), ids=lambda p: p.name)
def test_archive_has_linux64_binary_named_after_model_identifier(path):
    require_archive(path)
    md = read_model_description(str(path))
    ids = {i.modelIdentifier for i in (md.modelExchange, md.coSimulation) if i is not None}
    assert ids, "neither ModelExchange nor CoSimulation declared"
    with zipfile.ZipFile(path) as zf:
        names = set(zf.namelist())
    for mid in ids:
        assert f"binaries/linux64/{mid}.so" in names


PRESETS = {"FlexJointPlant": ref.PAPER_SINGLE_LINK, "FlexJointPlant2": ref.TWO_LINK}

UNITS = {
    "q": "rad", "dq": "rad/s", "qf": "rad", "dqf": "rad/s",
    "u": "N.m", "tau_L": "N.m", "tau_E": "N.m",
    "m": "kg", "l": "m", "lc": "m", "I": "kg.m2", "K": "N.m/rad", "J": "kg.m2",
    "B": "N.m.s/rad", "Fv": "N.m.s/rad", "Fc": "N.m", "g": "m/s2",
}  # fmt: skip


@pytest.mark.parametrize("name", sorted(PRESETS))
def test_plant_model_description_follows_the_contract(name, request):
    """Names, causalities, units, both interfaces, and the documented preset
    values as start values (the physics tests rely on these defaults)."""
    archive = request.getfixturevalue("plant1" if name == "FlexJointPlant" else "plant2")
    md = archive.md
    robot = PRESETS[name]
    n = robot.n
    assert md.modelExchange is not None and md.coSimulation is not None
    assert md.modelExchange.modelIdentifier == md.coSimulation.modelIdentifier == name
    assert md.coSimulation.canHandleVariableCommunicationStepSize
    assert md.variableNamingConvention == "structured"
    var = {v.name: v for v in md.modelVariables}

    def unit(v):
        return v.declaredType.unit if v.unit is None and v.declaredType else v.unit

    for i in range(1, n + 1):
        for b in ("q", "dq", "qf", "dqf"):
            v = var[f"{b}[{i}]"]
            assert v.causality == "output" and v.variability == "continuous"
            assert unit(v) == UNITS[b]
            assert float(v.start) == 0.0, f"{v.name}: the presets start at rest"
            assert f"der({b}[{i}])" in var
        for b in ("u", "tau_L", "tau_E"):
            v = var[f"{b}[{i}]"]
            assert v.causality == "input" and unit(v) == UNITS[b]
        for p in ref.LINK_PARAMETERS:
            v = var[f"{p}[{i}]"]
            assert v.causality == "parameter" and unit(v) == UNITS[p]
            want = getattr(robot.links[i - 1], p)
            assert math.isclose(float(v.start), want, rel_tol=1e-15, abs_tol=0.0), (
                f"{v.name} start {v.start}, contract {want}"
            )
    assert float(var["g"].start) == robot.g and unit(var["g"]) == UNITS["g"]
    assert f"q[{n + 1}]" not in var
    # Continuous states = outputs in the contract's [q, dq, qf, dqf] order.
    assert archive.me_state_names() == archive.state_names()
    assert [o.variable.name for o in md.outputs] == archive.state_names()


@pytest.mark.parametrize("name", sorted(PRESETS))
def test_declared_dependencies_follow_the_equations(name, request):
    """<ModelStructure><Derivatives> dependencies, against the structure of
    the equations: der(q_i) = dq_i; der(dq_i) depends on every q, dq, qf and
    tau_L (through M(q)^-1) and on nothing on the motor side except qf;
    der(qf_i) = dqf_i; der(dqf_i) on q_i, qf_i, dqf_i, u_i, tau_E_i."""
    archive = request.getfixturevalue("plant1" if name == "FlexJointPlant" else "plant2")
    md = archive.md
    n = archive.n
    idx = lambda b, i: f"{b}[{i}]"  # noqa: E731
    allj = range(1, n + 1)
    want = {}
    for i in allj:
        want[f"der(q[{i}])"] = {idx("dq", i)}
        want[f"der(dq[{i}])"] = {idx(b, j) for b in ("q", "dq", "qf", "tau_L") for j in allj}
        want[f"der(qf[{i}])"] = {idx("dqf", i)}
        want[f"der(dqf[{i}])"] = {idx(b, i) for b in ("q", "qf", "dqf", "u", "tau_E")}
    got = {d.variable.name: {v.name for v in d.dependencies} for d in md.derivatives}
    assert got == want
    # Outputs are the states themselves.
    for o in md.outputs:
        assert [v.name for v in o.dependencies] == [o.variable.name]
