"""pytest configuration for the FMU tests.

The archives are expected under target/fmu/ (written by `cargo xtask
bundle`); the suite never builds them. A missing archive fails the tests
that need it with "run cargo xtask bundle first".
"""

from __future__ import annotations

import pytest

import reference_models as ref
from fmi_helpers import AGREEMENT, FMU_DIR, Archive, MISSING_HINT

PLANTS = {
    "FlexJointPlant": ref.PAPER_SINGLE_LINK,
    "FlexJointPlant2": ref.TWO_LINK,
}


def _extract(tmp_path_factory, name: str) -> Archive:
    path = FMU_DIR / f"{name}.fmu"
    if not path.is_file():
        pytest.fail(f"{path} is missing: {MISSING_HINT}", pytrace=False)
    return Archive.extract(path, tmp_path_factory.mktemp(name) / "unzipped")


@pytest.fixture(scope="session")
def plant1(tmp_path_factory) -> Archive:
    """FlexJointPlant.fmu (n = 1, the paper's single link), extracted."""
    return _extract(tmp_path_factory, "FlexJointPlant")


@pytest.fixture(scope="session")
def plant2(tmp_path_factory) -> Archive:
    """FlexJointPlant2.fmu (two-link preset), extracted."""
    return _extract(tmp_path_factory, "FlexJointPlant2")


@pytest.fixture(scope="session")
def rnn(tmp_path_factory) -> Archive:
    """RnnDscController.fmu (n = 1), extracted."""
    return _extract(tmp_path_factory, "RnnDscController")


@pytest.fixture(scope="session", params=sorted(PLANTS))
def plant(request, tmp_path_factory):
    """(archive, reference Robot of its documented preset), for each plant."""
    archive = request.getfixturevalue("plant1" if request.param == "FlexJointPlant" else "plant2")
    return archive, PLANTS[request.param]


def pytest_configure(config):
    config.addinivalue_line(
        "markers", "slow: a case of several seconds or more (closed loops of seconds of simulated time, "
        "sweeps, other masters); `cargo xtask test --quick` leaves them out, `cargo xtask test` runs them")


def pytest_sessionfinish(session):
    """A pytest-xdist worker hands its agreement figures to the controller."""
    workeroutput = getattr(session.config, "workeroutput", None)
    if workeroutput is not None:
        workeroutput["agreement"] = dict(AGREEMENT)


@pytest.hookimpl(optionalhook=True)
def pytest_testnodedown(node, error):
    """pytest-xdist's controller collects each worker's agreement figures."""
    AGREEMENT.update(getattr(node, "workeroutput", {}).get("agreement", {}))


def pytest_terminal_summary(terminalreporter, exitstatus, config):
    if not AGREEMENT:
        return
    terminalreporter.section("FMU agreement with the independent references")
    width = max(len(k) for k in AGREEMENT)
    for name in sorted(AGREEMENT):
        terminalreporter.write_line(f"{name:<{width}}  {AGREEMENT[name]:.3e}")
