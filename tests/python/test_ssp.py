"""The SSP archives of `cargo xtask bundle` (target/ssp/*.ssp) as a
systems-engineering tool reads them: SystemStructure.ssd and every .ssv valid
against the SSP 1.0 schema (the XSD files fmpy ships), components named as the
contract says, every connection of the loop per joint with connector kinds and
units that match the FMUs' own model descriptions, DefaultExperiment 0..10 s."""

from __future__ import annotations

import io
import zipfile
from pathlib import Path

import fmpy.ssp
import pytest
from fmpy import read_model_description
from lxml import etree

from fmi_helpers import MISSING_HINT, ROOT

SSP_DIR = ROOT / "target" / "ssp"
SCHEMA = Path(fmpy.ssp.__file__).parent / "schema"
NS = {"ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
      "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon",
      "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues"}
# name -> (components, signals (output stem, input stem) per (from, to))
LOOP = {("plant", "controller"): [("q", "q"), ("dq", "dq"), ("qf", "qf"), ("dqf", "dqf")],
        ("controller", "plant"): [("u", "u")]}
SYSTEMS = {
    "FlexJointLoop": ({"controller": "RnnDscController", "plant": "FlexJointPlant"}, LOOP),
    "FlexJointLoopComposite": ({"controller": "CompositeController", "plant": "FlexJointPlant"}, LOOP),
    "FlexJointLoop2": ({"controller": "RnnDscController2", "plant": "FlexJointPlant2"}, LOOP),
    "FlexJointPlant3_Loop": ({"controller": "FlexJointPlant3_RnnDsc", "plant": "FlexJointPlant3"}, LOOP),
    "FlexJointArm7_Loop": ({"controller": "FlexJointArm7_RnnDsc", "plant": "FlexJointArm7"}, LOOP),
    "FlexJointPlant3_Loop_Composite": ({"controller": "FlexJointPlant3_Composite", "plant": "FlexJointPlant3"},
                                       LOOP),
    "FlexJointArm7_Loop_Composite": ({"controller": "FlexJointArm7_Composite", "plant": "FlexJointArm7"}, LOOP),
    "FlexJointLoopSensors": (
        {"controller": "RnnDscController", "sensors": "JointSensors", "plant": "FlexJointPlant"},
        {("plant", "sensors"): LOOP[("plant", "controller")],
         ("sensors", "controller"): [(f"{s}_meas", s) for s in ("q", "dq", "qf", "dqf")],
         ("controller", "plant"): [("u", "u")]}),
}
SENSED = {("plant", "sensors"): LOOP[("plant", "controller")],
          ("sensors", "controller"): [(f"{s}_meas", s) for s in ("q", "dq", "qf", "dqf")],
          ("controller", "plant"): [("u", "u")]}
# Every robot-file build's two controllers behind its _Sensors archive.
for _id in ("FlexJointPlant3", "FlexJointArm7"):
    SYSTEMS[f"{_id}_Loop_Sensors"] = (
        {"controller": f"{_id}_RnnDsc", "sensors": f"{_id}_Sensors", "plant": _id}, SENSED)
    SYSTEMS[f"{_id}_Loop_Composite_Sensors"] = (
        {"controller": f"{_id}_Composite", "sensors": f"{_id}_Sensors", "plant": _id}, SENSED)
# Scalar wires (not per joint): the sensors' stamp to the controller, so that a
# sampled controller knows the age of its measurement.
SCALAR_LINKS = {name: {("sensors", "t_meas", "controller", "t_meas")}
                for name, (components, _) in SYSTEMS.items() if "sensors" in components}
# The SSP connector element of each FMI type.
CONNECTOR_TYPE = {"Real": "ssc:Real", "Integer": "ssc:Integer", "Boolean": "ssc:Boolean"}


def schema(name: str) -> etree.XMLSchema:
    return etree.XMLSchema(etree.parse(str(SCHEMA / name)))


@pytest.fixture(scope="module", params=sorted(SYSTEMS))
def archive(request):
    path = SSP_DIR / f"{request.param}.ssp"
    if not path.is_file():
        pytest.fail(f"{path} is missing: {MISSING_HINT}", pytrace=False)
    return request.param, path


def test_every_archive_in_target_ssp_is_checked():
    found = {p.stem for p in SSP_DIR.glob("*.ssp")}
    assert set(SYSTEMS) <= found, f"missing {set(SYSTEMS) - found}: {MISSING_HINT}"
    # A system without a check here fails this test until it gets one
    # (robot-file builds of other names, ID_Loop.ssp, are the user's).
    assert not {f for f in found - set(SYSTEMS) if f.startswith("FlexJoint")}, found - set(SYSTEMS)


def test_ssd_and_ssv_are_valid_against_the_ssp_1_0_schema(archive):
    _, path = archive
    with zipfile.ZipFile(path) as z:
        ssd = etree.parse(io.BytesIO(z.read("SystemStructure.ssd")))
        xsd = schema("SystemStructureDescription.xsd")
        assert xsd.validate(ssd), xsd.error_log
        sources = ssd.xpath("//ssd:ParameterBinding/@source", namespaces=NS)
        assert sources, "no parameter set bound"
        xsv = schema("SystemStructureParameterValues.xsd")
        for s in sources:
            ssv = etree.parse(io.BytesIO(z.read(s)))
            assert xsv.validate(ssv), (s, xsv.error_log)
    # A deliberately broken copy is refused: the schema check is live.
    root = ssd.getroot()
    root.find("ssd:System", NS).set("bogus", "1")
    assert not xsd.validate(ssd)


def test_components_connections_kinds_and_units_match_the_fmus(archive, tmp_path):
    name, path = archive
    components, links = SYSTEMS[name]
    with zipfile.ZipFile(path) as z:
        z.extractall(tmp_path)
    ssd = etree.parse(str(tmp_path / "SystemStructure.ssd"))
    root = ssd.getroot()
    assert root.get("version") == "1.0" and root.get("name") == name
    de = root.find("ssd:DefaultExperiment", NS)
    assert (float(de.get("startTime")), float(de.get("stopTime"))) == (0.0, 10.0)
    comps = root.findall("ssd:System/ssd:Elements/ssd:Component", NS)
    assert {c.get("name"): c.get("source") for c in comps} == \
        {k: f"resources/{v}.fmu" for k, v in components.items()}
    units = {u.get("name") for u in root.findall("ssd:Units/ssc:Unit", NS)}
    declared = {}
    for c in comps:
        md = read_model_description(str(tmp_path / c.get("source")))
        variables = {v.name: v for v in md.modelVariables}
        for k in c.findall("ssd:Connectors/ssd:Connector", NS):
            v = variables[k.get("name")]
            assert k.get("kind") == v.causality, k.get("name")
            typed = k.find(CONNECTOR_TYPE[v.type], NS)
            assert typed is not None, (k.get("name"), v.type)
            unit = typed.get("unit")
            assert unit == v.unit, (k.get("name"), unit, v.unit)
            assert unit is None or unit in units
            declared[(c.get("name"), k.get("name"))] = (k.get("kind"), unit)
        # every output is declared, for masters to record
        outs = {v.name for v in md.modelVariables if v.causality == "output"}
        assert outs <= {n for (cn, n) in declared if cn == c.get("name")}
    n = sum(1 for (cn, v) in declared if cn == "plant" and v.startswith("u["))
    assert n >= 1
    want = {(a, f"{o}[{i}]", b, f"{s}[{i}]") for (a, b), sig in links.items() for o, s in sig
            for i in range(1, n + 1)} | SCALAR_LINKS.get(name, set())
    got = {(k.get("startElement"), k.get("startConnector"), k.get("endElement"), k.get("endConnector"))
           for k in root.findall("ssd:System/ssd:Connections/ssd:Connection", NS)}
    assert got == want
    for a, ac, b, bc in got:
        assert declared[(a, ac)][0] == "output" and declared[(b, bc)][0] == "input"
        assert declared[(a, ac)][1] == declared[(b, bc)][1], (ac, bc)
    # Only driven inputs are declared (fmpy 0.3.32 mis-wires undriven ones).
    inputs = {(c, v) for (c, v), (kind, _) in declared.items() if kind == "input"}
    assert inputs == {(b, bc) for _, _, b, bc in got}
