"""Small helpers to drive the plant FMUs through fmpy's low-level FMI 2.0
classes (fmpy.fmi2.FMU2Model / FMU2Slave) with a log-capturing logger.

Nothing here knows the plant's equations; the physics references live in
reference_models.py.
"""

from __future__ import annotations

import ctypes
import os
import shutil
import zipfile
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Sequence

import numpy as np
from fmpy import calloc, free, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import (
    FMU2Model,
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
    fmi2OK,
)

ROOT = Path(__file__).resolve().parents[2]
FMU_DIR = ROOT / "target" / "fmu"
# The archives the suite needs; any other *.fmu under target/fmu/ is
# validated too.
REQUIRED_ARCHIVES = ("FlexJointPlant.fmu", "FlexJointPlant2.fmu")
MISSING_HINT = "run cargo xtask bundle first"
# The native runner the tests compare with fmpy and drive SSP systems and
# sweeps with: FLEXJOINT_RUNNER (cargo xtask test passes the debug build that
# cargo test --workspace has just made), else the release build.
RUNNER = Path(os.environ.get("FLEXJOINT_RUNNER", ROOT / "target" / "release" / "flexjoint-cosim"))
RUNNER_HINT = "cargo build --release -p flexjoint-cosim, or set FLEXJOINT_RUNNER"

# max |error| numbers collected by the tests, printed at the end of the run
# (see conftest.pytest_terminal_summary).
AGREEMENT: dict[str, float] = {}


def record_agreement(name: str, value: float) -> None:
    AGREEMENT[name] = float(value)


def archive_paths() -> list[Path]:
    found = {p.name: p for p in FMU_DIR.glob("*.fmu")}
    for name in REQUIRED_ARCHIVES:
        found.setdefault(name, FMU_DIR / name)
    return [found[k] for k in sorted(found)]


def require_archive(path: Path) -> Path:
    if not path.is_file():
        import pytest

        pytest.fail(f"{path} is missing: {MISSING_HINT}", pytrace=False)
    return path


# ---------------------------------------------------------------------------
# logging


@dataclass
class LogRecord:
    instance: str
    status: int
    category: str
    message: str


class LogCapture:
    """An fmi2CallbackFunctions whose logger stores every message.

    fmpy's own loggers go through `fmpy.logging.addLoggerProxy`, a native
    shim that formats the printf-style message and forwards it to one
    process-wide Python function (the last one registered). To keep each
    test's messages separate, the Python callback is installed directly,
    without the proxy: the FMU passes no variadic arguments (it escapes '%'
    as '%%', which is undone here), so the message arrives complete.
    """

    def __init__(self) -> None:
        self.records: list[LogRecord] = []

        def _log(env, instance_name, status, category, message):  # noqa: ANN001
            self.records.append(
                LogRecord(
                    instance=(instance_name or b"").decode("utf-8", "replace"),
                    status=int(status),
                    category=(category or b"").decode("utf-8", "replace"),
                    message=(message or b"").decode("utf-8", "replace").replace("%%", "%"),
                )
            )

        self._py_logger = _log
        self._c_logger = fmi2CallbackLoggerTYPE(_log)
        self._alloc = fmi2CallbackAllocateMemoryTYPE(calloc)
        self._free = fmi2CallbackFreeMemoryTYPE(free)
        cb = fmi2CallbackFunctions()
        cb.logger = self._c_logger
        cb.allocateMemory = self._alloc
        cb.freeMemory = self._free
        self.callbacks = cb

    def messages(self, min_status: int = 0) -> list[str]:
        return [r.message for r in self.records if r.status >= min_status]

    def text(self) -> str:
        return "\n".join(f"[{r.status} {r.category}] {r.message}" for r in self.records)

    def clear(self) -> None:
        self.records.clear()


# ---------------------------------------------------------------------------
# archives


@dataclass
class Archive:
    """An extracted FMU archive plus its model description."""

    path: Path
    unzip_dir: Path
    md: object = field(repr=False)

    @classmethod
    def extract(cls, path: Path, dest: Path) -> "Archive":
        require_archive(path)
        if dest.exists():
            shutil.rmtree(dest)
        dest.mkdir(parents=True)
        with zipfile.ZipFile(path) as zf:
            zf.extractall(dest)
        return cls(path=path, unzip_dir=dest, md=read_model_description(str(path)))

    @property
    def name(self) -> str:
        return self.md.modelName

    @property
    def guid(self) -> str:
        return self.md.guid

    @property
    def vr(self) -> dict[str, int]:
        return {v.name: v.valueReference for v in self.md.modelVariables}

    @property
    def n(self) -> int:
        return sum(1 for v in self.md.modelVariables if v.name.startswith("q["))

    def state_names(self) -> list[str]:
        """The contract's state layout [q, dq, qf, dqf], each 1..n."""
        n = self.n
        return [f"{b}[{i}]" for b in ("q", "dq", "qf", "dqf") for i in range(1, n + 1)]

    def me_state_names(self) -> list[str]:
        """The order of the ME continuous-state vector (by <Derivatives>)."""
        return [d.variable.derivative.name for d in self.md.derivatives]

    def input_names(self) -> list[str]:
        n = self.n
        return [f"{b}[{i}]" for b in ("u", "tau_L", "tau_E") for i in range(1, n + 1)]

    def variable(self, name: str):
        for v in self.md.modelVariables:
            if v.name == name:
                return v
        raise KeyError(name)

    def start_value(self, name: str) -> float:
        return float(self.variable(name).start)

    def slave(
        self,
        instance_name: str = "cs",
        log: LogCapture | None = None,
        unzip_dir: Path | None = None,
        guid: str | None = None,
        logging_on: bool = False,
    ) -> FMU2Slave:
        fmu = FMU2Slave(
            guid=self.guid if guid is None else guid,
            unzipDirectory=str(unzip_dir or self.unzip_dir),
            modelIdentifier=self.md.coSimulation.modelIdentifier,
            instanceName=instance_name,
        )
        log = log or LogCapture()
        fmu._test_log = log  # keep the callbacks alive with the instance
        fmu.instantiate(callbacks=log.callbacks, loggingOn=logging_on)
        return fmu

    def model(
        self,
        instance_name: str = "me",
        log: LogCapture | None = None,
        unzip_dir: Path | None = None,
    ) -> FMU2Model:
        fmu = FMU2Model(
            guid=self.guid,
            unzipDirectory=str(unzip_dir or self.unzip_dir),
            modelIdentifier=self.md.modelExchange.modelIdentifier,
            instanceName=instance_name,
        )
        log = log or LogCapture()
        fmu._test_log = log
        fmu.instantiate(callbacks=log.callbacks)
        return fmu


def set_values(fmu, archive: Archive, values: dict[str, float]) -> None:
    vr = archive.vr
    if values:
        fmu.setReal([vr[k] for k in values], [float(v) for v in values.values()])


def initialize(fmu, archive: Archive, values: dict[str, float] | None = None, t0: float = 0.0):
    """setupExperiment, set start values/parameters, enter/exit init."""
    fmu.setupExperiment(startTime=t0)
    set_values(fmu, archive, values or {})
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()


def start_slave(a: Archive, params: dict, log: LogCapture | None = None):
    """A Co-Simulation instance of `a` with `params` set through the setter
    of each variable's type, initialized at t = 0."""
    fmu = a.slave(log=log)
    types = {v.name: v.type for v in a.md.modelVariables}
    fmu.setupExperiment(startTime=0.0)
    for k, v in params.items():
        {"Real": lambda: fmu.setReal([a.vr[k]], [float(v)]),
         "Integer": lambda: fmu.setInteger([a.vr[k]], [int(v)]),
         "Boolean": lambda: fmu.setBoolean([a.vr[k]], [bool(v)])}[types[k]]()
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    return fmu


def cs_closed_loop(ctrl, plant, a_ctrl: Archive, a_plant: Archive, steps: int, t0: float = 0.0,
                   h: float = 1e-4) -> np.ndarray:
    """`steps` Gauss-Seidel steps of a single-joint controller instance on a
    plant instance (the plant's state into the controller, then u into the
    plant); returns u at each step."""
    states = a_plant.state_names()
    vr_px = [a_plant.vr[s] for s in states]
    vr_cx = [a_ctrl.vr[s] for s in states]
    vr_u, vr_pu = [a_ctrl.vr["u[1]"]], [a_plant.vr["u[1]"]]
    us = []
    for k in range(steps):
        t = t0 + k * h
        ctrl.setReal(vr_cx, plant.getReal(vr_px))
        u = ctrl.getReal(vr_u)
        plant.setReal(vr_pu, u)
        us.append(u[0])
        ctrl.doStep(t, h)
        plant.doStep(t, h)
    return np.array(us)


def replayed_window(a_ctrl: Archive, a_plant: Archive, params: dict, warm: int, window: int,
                    h: float = 1e-4) -> np.ndarray:
    """Runs `warm` steps, saves both FMU states, runs `window` more, and
    asserts that the window replays bit for bit after fmi2SetFMUstate and in
    fresh instances through the serialized bytes; returns the window's u."""
    ctrl, plant = start_slave(a_ctrl, params), start_slave(a_plant, {})
    cs_closed_loop(ctrl, plant, a_ctrl, a_plant, warm, h=h)
    sc, sp = ctrl.getFMUstate(), plant.getFMUstate()
    blob_c, blob_p = ctrl.serializeFMUstate(sc), plant.serializeFMUstate(sp)
    t0 = warm * h
    first = cs_closed_loop(ctrl, plant, a_ctrl, a_plant, window, t0=t0, h=h)
    ctrl.setFMUstate(sc)
    plant.setFMUstate(sp)
    assert np.array_equal(first, cs_closed_loop(ctrl, plant, a_ctrl, a_plant, window, t0=t0, h=h))
    c2, p2 = start_slave(a_ctrl, params), start_slave(a_plant, {})
    c2.setFMUstate(c2.deSerializeFMUstate(blob_c))
    p2.setFMUstate(p2.deSerializeFMUstate(blob_p))
    assert np.array_equal(first, cs_closed_loop(c2, p2, a_ctrl, a_plant, window, t0=t0, h=h))
    return first


def read_states(fmu, archive: Archive) -> np.ndarray:
    vr = archive.vr
    return np.array(fmu.getReal([vr[k] for k in archive.state_names()]))


# ---------------------------------------------------------------------------
# Model Exchange driver


class MEDriver:
    """An initialized ME instance in continuous-time mode whose derivative
    function can be handed to an ODE solver.

    Each evaluation calls, in this order: fmi2SetTime(t),
    fmi2SetContinuousStates(x), fmi2SetReal(inputs at t),
    fmi2GetDerivatives().
    """

    def __init__(
        self,
        archive: Archive,
        inputs: Callable[[float], tuple] | None = None,
        values: dict[str, float] | None = None,
        instance_name: str = "me",
    ) -> None:
        self.archive = archive
        self.log = LogCapture()
        self.fmu = archive.model(instance_name, self.log)
        initialize(self.fmu, archive, values)
        # FMI 2.0 ME: event iteration after initialization, then continuous time.
        while True:
            info = self.fmu.newDiscreteStates()
            if not info[0]:  # newDiscreteStatesNeeded
                break
        self.fmu.enterContinuousTimeMode()
        names = archive.me_state_names()
        assert names == archive.state_names(), (
            f"ME state order {names} is not the contract's [q, dq, qf, dqf]"
        )
        self.nx = len(names)
        self.inputs = inputs
        self.x = np.zeros(self.nx)
        self.dx = np.zeros(self.nx)
        self._xp = self.x.ctypes.data_as(ctypes.POINTER(ctypes.c_double))
        self._dxp = self.dx.ctypes.data_as(ctypes.POINTER(ctypes.c_double))
        vr = archive.vr
        in_names = archive.input_names()
        self._nin = len(in_names)
        self._in_vr = (ctypes.c_uint * self._nin)(*[vr[k] for k in in_names])
        self._in_val = (ctypes.c_double * self._nin)()
        self.nfev = 0

    def set_inputs(self, u, tau_l, tau_e) -> None:
        vals = np.concatenate([np.atleast_1d(u), np.atleast_1d(tau_l), np.atleast_1d(tau_e)])
        self._in_val[:] = [float(v) for v in vals]
        self.fmu.fmi2SetReal(self.fmu.component, self._in_vr, self._nin, self._in_val)

    def derivatives(self, t: float, x: np.ndarray, inputs: tuple | None = None) -> np.ndarray:
        self.nfev += 1
        self.fmu.setTime(float(t))
        self.x[:] = x
        self.fmu.setContinuousStates(self._xp, self.nx)
        self.set_inputs(*(inputs if inputs is not None else self.inputs(t)))
        self.fmu.getDerivatives(self._dxp, self.nx)
        return self.dx.copy()

    def free(self) -> None:
        self.fmu.terminate()
        self.fmu.freeInstance()


# ---------------------------------------------------------------------------
# Co-Simulation driver


def run_cs(
    archive: Archive,
    times: Sequence[float],
    inputs: Callable[[float], tuple] | None = None,
    values: dict[str, float] | None = None,
    instance_name: str = "cs",
    fmu: FMU2Slave | None = None,
) -> np.ndarray:
    """Steps a CS instance across the communication points `times`, setting
    the inputs at t_k and calling doStep(t_k, t_k+1 - t_k). Returns the
    states [q, dq, qf, dqf] at every point, shape (len(times), 4 n)."""
    own = fmu is None
    if own:
        fmu = archive.slave(instance_name)
        initialize(fmu, archive, values)
    vr = archive.vr
    state_vr = [vr[k] for k in archive.state_names()]
    in_vr = [vr[k] for k in archive.input_names()]
    out = np.empty((len(times), len(state_vr)))
    out[0] = fmu.getReal(state_vr)
    for k in range(len(times) - 1):
        t, h = times[k], times[k + 1] - times[k]
        if inputs is not None:
            values = np.concatenate([np.atleast_1d(a) for a in inputs(t)])
            fmu.setReal(in_vr, [float(v) for v in values])
        fmu.doStep(t, h)
        out[k + 1] = fmu.getReal(state_vr)
    if own:
        fmu.terminate()
        fmu.freeInstance()
    return out


__all__ = [
    "AGREEMENT",
    "Archive",
    "FMICallException",
    "FMU_DIR",
    "LogCapture",
    "MEDriver",
    "MISSING_HINT",
    "archive_paths",
    "fmi2OK",
    "initialize",
    "read_states",
    "record_agreement",
    "require_archive",
    "run_cs",
    "set_values",
]
