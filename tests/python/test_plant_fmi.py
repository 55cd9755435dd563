"""FMI mechanics of the plant FMUs through fmpy: simulate_fmu on both
interfaces, independent instances, FMU state save/restore/serialize, error
handling with log messages, wrong-state calls and GUID checks."""

from __future__ import annotations

import ctypes
import math
import re
import time

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.fmi2 import fmi2Discard, fmi2Error, fmi2LastSuccessfulTime

import reference_models as ref
from fmi_helpers import (
    Archive,
    FMICallException,
    LogCapture,
    MEDriver,
    initialize,
    read_states,
    record_agreement,
    run_cs,
    set_values,
)


def dptr(a: np.ndarray):
    return a.ctypes.data_as(ctypes.POINTER(ctypes.c_double))


def cs_inputs(n: int, w: float, a: float):
    def f(t):
        return (
            np.array([a * math.sin(w * t + i) for i in range(n)]),
            np.array([0.05 * math.cos(2 * w * t + i) for i in range(n)]),
            np.array([0.02 * math.sin(3 * t + i) for i in range(n)]),
        )

    return f


def names_variable(message: str, name: str) -> bool:
    """Whether `message` mentions the variable `name` as a whole word
    ('g' must not match inside 'got')."""
    return re.search(rf"(?<![A-Za-z0-9_]){re.escape(name)}(?![A-Za-z0-9_\[])", message) is not None


def assert_bitwise_equal(a: np.ndarray, b: np.ndarray, what: str) -> None:
    a, b = np.ascontiguousarray(a, dtype=np.float64), np.ascontiguousarray(b, dtype=np.float64)
    assert a.shape == b.shape, what
    if a.tobytes() != b.tobytes():
        diff = np.max(np.abs(a - b))
        pytest.fail(f"{what}: not bit-for-bit equal (max |diff| = {diff:.3e})")


# ---------------------------------------------------------------------------
# 2. simulate_fmu on both interfaces


@pytest.mark.parametrize("fmi_type", ["ModelExchange", "CoSimulation"])
def test_simulate_fmu_runs_on_both_interfaces(plant, fmi_type):
    """simulate_fmu (CVode for ME) returns finite results of the right shape
    with time and every output, under a constant input from an input table,
    close to the reference (constant u, so no input-interpolation question)."""
    archive, robot = plant
    n = robot.n
    u_const = [0.7, -0.4][:n]
    sig = np.array(
        [(0.0, *u_const), (1.0, *u_const)],
        dtype=[("time", np.float64)] + [(f"u[{i + 1}]", np.float64) for i in range(n)],
    )
    start = {"q[1]": 0.5}
    res = simulate_fmu(
        str(archive.path),
        fmi_type=fmi_type,
        stop_time=1.0,
        output_interval=0.01,
        start_values=start,
        input=sig,
        relative_tolerance=1e-10 if fmi_type == "ModelExchange" else None,
    )
    names = archive.state_names()
    assert res.dtype.names == ("time", *names)
    assert res.shape == (101,)
    np.testing.assert_allclose(res["time"], np.linspace(0.0, 1.0, 101), rtol=0, atol=1e-12)
    got = np.column_stack([res[k] for k in names])
    assert np.all(np.isfinite(got))
    assert got[0, 0] == 0.5 and np.all(got[0, 1:] == 0.0)
    x0 = np.zeros(4 * n)
    x0[0] = 0.5
    zeros = np.zeros(n)
    want = ref.simulate_continuous(
        robot, x0, res["time"], lambda t: (np.array(u_const), zeros, zeros)
    )
    err = float(np.max(np.abs(got[:, :n] - want[:, :n])))
    record_agreement(f"{archive.name} simulate_fmu {fmi_type} smoke max|q err|", err)
    assert np.ptp(got[:, 0]) > 0.1  # it moved
    assert err < (1e-5 if fmi_type == "ModelExchange" else 1e-6)


# ---------------------------------------------------------------------------
# 7. independent instances


@pytest.mark.parametrize("layout", ["same_unzip_dir", "separate_unzip_dirs"])
def test_instances_do_not_interfere(plant, layout, tmp_path):
    """Two CS instances (different parameters, start values, inputs) and one
    ME instance of the same archive, used interleaved call by call in one
    process, each give bit-for-bit what it gives alone."""
    archive, robot = plant
    n = robot.n
    times = np.arange(0, 301) * 1e-3
    va = {"K[1]": 70.0, "q[1]": 0.2, "Fv[1]": 0.5}
    vb = {f"m[{n}]": 1.5, f"qf[{n}]": -0.1, "g": 9.0}
    ia, ib = cs_inputs(n, 3.0, 2.0), cs_inputs(n, 5.0, -1.0)
    rng = np.random.default_rng(5)
    me_states = rng.uniform(-1.0, 1.0, (len(times), 4 * n))
    me_inputs = rng.uniform(-1.0, 1.0, (len(times), 3, n))

    alone_a = run_cs(archive, times, ia, va, instance_name="A")
    alone_b = run_cs(archive, times, ib, vb, instance_name="B")
    me = MEDriver(archive, values={"K[1]": 123.0}, instance_name="M")
    alone_me = np.array([me.derivatives(0.0, x, tuple(u)) for x, u in zip(me_states, me_inputs)])
    me.free()

    if layout == "same_unzip_dir":
        dir_a = dir_b = archive.unzip_dir
    else:
        dir_a = Archive.extract(archive.path, tmp_path / "a").unzip_dir
        dir_b = Archive.extract(archive.path, tmp_path / "b").unzip_dir
    a = archive.slave("A", unzip_dir=dir_a)
    b = archive.slave("B", unzip_dir=dir_b)
    me = MEDriver(archive, values={"K[1]": 123.0}, instance_name="M")
    # Interleave the initialization too.
    a.setupExperiment(startTime=0.0)
    b.setupExperiment(startTime=0.0)
    set_values(a, archive, va)
    set_values(b, archive, vb)
    a.enterInitializationMode()
    b.enterInitializationMode()
    b.exitInitializationMode()
    a.exitInitializationMode()
    vr = archive.vr
    in_vr = [vr[k] for k in archive.input_names()]
    both_a, both_b, both_me = [read_states(a, archive)], [read_states(b, archive)], []
    for k in range(len(times) - 1):
        t, h = times[k], times[k + 1] - times[k]
        a.setReal(in_vr, np.concatenate(ia(t)).tolist())
        b.setReal(in_vr, np.concatenate(ib(t)).tolist())
        both_me.append(me.derivatives(0.0, me_states[k], tuple(me_inputs[k])))
        a.doStep(t, h)
        # B, read between A's step and its own, still holds its state at t_k.
        assert_bitwise_equal(read_states(b, archive), both_b[-1], "B between steps")
        b.doStep(t, h)
        both_b.append(read_states(b, archive))
        both_a.append(read_states(a, archive))
    both_me.append(me.derivatives(0.0, me_states[-1], tuple(me_inputs[-1])))
    for f in (a, b):
        f.terminate()
        f.freeInstance()
    me.free()

    assert_bitwise_equal(np.vstack(both_a), alone_a, "instance A")
    assert_bitwise_equal(np.vstack(both_b), alone_b, "instance B")
    assert_bitwise_equal(np.array(both_me), alone_me, "ME instance")
    # The two configurations really differ (so sharing would be noticed).
    assert np.max(np.abs(alone_a - alone_b)) > 0.05


# ---------------------------------------------------------------------------
# 8. FMU state


def test_cs_fmu_state_get_set_and_serialize_reproduce_the_continuation(plant):
    """Run to t1, save; run to t2 recording; restore; rerun: bit for bit.
    Serialize the state to bytes and deserialize it into a fresh instance
    that has the default parameters: the continuation is again bit for bit
    the same (the state carries parameters, states, inputs and time)."""
    archive, robot = plant
    n = robot.n
    inputs = cs_inputs(n, 4.0, 1.5)
    values = {"K[1]": 65.0, f"J[{n}]": 0.7, "q[1]": 0.3, f"dqf[{n}]": 0.5}
    h = 1e-3
    t1_steps, t2_steps = 200, 400
    times = np.arange(0, t2_steps + 1) * h

    fmu = archive.slave("orig")
    initialize(fmu, archive, values)
    run_cs(archive, times[: t1_steps + 1], inputs, fmu=fmu)
    x_t1 = read_states(fmu, archive)
    state = fmu.getFMUstate()
    first = run_cs(archive, times[t1_steps:], inputs, fmu=fmu)
    assert np.max(np.abs(first[-1] - first[0])) > 1e-3  # it moved on
    fmu.setFMUstate(state)
    assert_bitwise_equal(read_states(fmu, archive), x_t1, "state right after setFMUstate")
    again = run_cs(archive, times[t1_steps:], inputs, fmu=fmu)
    assert_bitwise_equal(again, first, "rerun after setFMUstate")

    blob = fmu.serializeFMUstate(state)
    assert isinstance(blob, bytes) and len(blob) > 0
    fmu.freeFMUstate(state)
    fmu.terminate()
    fmu.freeInstance()

    fresh = archive.slave("fresh")
    initialize(fresh, archive)  # default parameters, at rest, t = 0
    restored = fresh.deSerializeFMUstate(blob)
    fresh.setFMUstate(restored)
    assert fresh.serializeFMUstate(fresh.getFMUstate()) == blob
    vr = archive.vr
    assert fresh.getReal([vr["K[1]"]]) == [65.0]
    third = run_cs(archive, times[t1_steps:], inputs, fmu=fresh)
    assert_bitwise_equal(third, first, "continuation in a fresh instance after deserialize")
    fresh.freeFMUstate(restored)
    fresh.terminate()
    fresh.freeInstance()


def test_me_fmu_state_restores_states_inputs_and_derivatives(plant):
    archive, robot = plant
    n = robot.n
    me = MEDriver(archive, values={"K[1]": 90.0})
    x1 = np.linspace(-0.5, 0.7, 4 * n)
    inp1 = (np.full(n, 0.3), np.full(n, -0.1), np.full(n, 0.05))
    d1 = me.derivatives(0.1, x1, inp1)
    state = me.fmu.getFMUstate()
    me.derivatives(0.2, -2 * x1, (np.ones(n), np.ones(n), np.ones(n)))
    me.fmu.setFMUstate(state)
    x = np.zeros(4 * n)
    me.fmu.getContinuousStates(dptr(x), x.size)
    assert_bitwise_equal(x, x1, "ME states after setFMUstate")
    d = np.zeros(4 * n)
    me.fmu.getDerivatives(dptr(d), d.size)  # inputs restored as well
    assert_bitwise_equal(d, d1, "ME derivatives after setFMUstate")
    blob = me.fmu.serializeFMUstate(state)
    me.fmu.freeFMUstate(state)
    me.free()

    other = MEDriver(archive, instance_name="me2")  # default K
    s2 = other.fmu.deSerializeFMUstate(blob)
    other.fmu.setFMUstate(s2)
    d = np.zeros(4 * n)
    other.fmu.getDerivatives(dptr(d), d.size)
    assert_bitwise_equal(d, d1, "ME derivatives after deserialize into a fresh instance")
    other.fmu.freeFMUstate(s2)
    other.free()


def serialized_state(archive: Archive) -> bytes:
    fmu = archive.slave("src")
    initialize(fmu, archive, {"q[1]": 0.1})
    fmu.doStep(0.0, 1e-3)
    s = fmu.getFMUstate()
    blob = fmu.serializeFMUstate(s)
    fmu.freeFMUstate(s)
    fmu.terminate()
    fmu.freeInstance()
    return blob


@pytest.mark.parametrize("case", ["plant1_into_plant2", "plant2_into_plant1", "truncated", "garbage"])
def test_deserialize_rejects_foreign_or_corrupt_states(plant1, plant2, case):
    src, dst = (plant2, plant1) if case == "plant2_into_plant1" else (plant1, plant2)
    blob = serialized_state(src)
    if case == "truncated":
        dst, blob = src, blob[: len(blob) - 5]
    elif case == "garbage":
        dst, blob = src, bytes(range(256)) * 2
    log = LogCapture()
    fmu = dst.slave("dst", log)
    initialize(fmu, dst)
    with pytest.raises(FMICallException) as exc:
        fmu.deSerializeFMUstate(blob)
    assert exc.value.function == "fmi2DeSerializeFMUstate"
    assert exc.value.status == fmi2Error
    errors = log.messages(min_status=fmi2Error)
    assert errors and "fmi2DeSerializeFMUstate" in errors[-1], log.text()
    fmu.freeInstance()


# FMU BUG (found by this suite; fails until fixed in fmi-export):
# a state serialized from a Co-Simulation instance is accepted by
# fmi2DeSerializeFMUstate + fmi2SetFMUstate of a Model Exchange instance of
# the same FMU (same GUID). The serialized format carries the machine state
# (here StepComplete) but not the interface, so the ME instance ends up in
# the CS-only state StepComplete, where every ME call (fmi2GetContinuousStates,
# fmi2GetDerivatives, fmi2SetTime, ...) is refused with "not allowed in state
# StepComplete". Expected: either the deserialization is refused with
# fmi2Error (the state belongs to the other interface), or the restored ME
# instance is usable and holds the CS instance's states.
@pytest.mark.parametrize("direction", ["cs_into_me", "me_into_cs"])
def test_state_from_the_other_interface_is_rejected_or_usable(plant1, direction):
    archive = plant1
    values = {"q[1]": 0.2, "K[1]": 80.0}
    if direction == "cs_into_me":
        src = archive.slave("src")
        initialize(src, archive, values)
        src.doStep(0.0, 0.01)
        x_src = read_states(src, archive)
    else:
        drv = MEDriver(archive, values=values, instance_name="src")
        src = drv.fmu
        x_src = np.array([0.2, 0.1, -0.1, 0.3])
        drv.derivatives(0.01, x_src, (np.zeros(1),) * 3)
    s = src.getFMUstate()
    blob = src.serializeFMUstate(s)
    src.freeFMUstate(s)
    src.freeInstance()

    if direction == "cs_into_me":
        dst = MEDriver(archive, instance_name="dst")
        fmu, log = dst.fmu, dst.log
    else:
        log = LogCapture()
        fmu = archive.slave("dst", log)
        initialize(fmu, archive)
    try:
        state = fmu.deSerializeFMUstate(blob)
        fmu.setFMUstate(state)
    except FMICallException as e:
        assert e.status == fmi2Error
        assert log.messages(fmi2Error), "refused without a message"
        fmu.freeInstance()
        return
    # Accepted: then the instance must work as an instance of its own kind.
    try:
        if direction == "cs_into_me":
            x = np.zeros(4)
            fmu.getContinuousStates(dptr(x), 4)
            np.testing.assert_array_equal(x, x_src)
            d = np.zeros(4)
            fmu.getDerivatives(dptr(d), 4)
        else:
            np.testing.assert_array_equal(read_states(fmu, archive), x_src)
            fmu.doStep(0.01, 0.01)
    except FMICallException as e:
        pytest.fail(
            f"FMU BUG: {direction}: the foreign state was accepted but left the "
            f"instance unusable: {e}; log: {log.text()}"
        )
    finally:
        fmu.freeInstance()


# ---------------------------------------------------------------------------
# 9. bad parameters, non-finite inputs, blow-up


def bad_parameter_cases():
    # (variable, value); {n} = the last link ("[1]" and "[{n}]" coincide for n = 1)
    return [
        ("m[1]", -1.0),
        ("J[1]", 0.0),
        ("lc[1]", "l+0.05"),
        ("K[1]", float("nan")),
        ("m[{n}]", -1.0),
        ("J[{n}]", 0.0),
        ("lc[{n}]", "l+0.05"),
        ("K[{n}]", float("nan")),
        ("K[1]", float("inf")),
        ("I[1]", 0.0),
        ("l[1]", -0.2),
        ("dq[{n}]", float("inf")),  # a state start value
        ("g", float("nan")),
        ("max_step", 0.0),
        ("coulomb_velocity", -1.0),
    ]


@pytest.mark.parametrize("template,value", bad_parameter_cases(), ids=lambda v: str(v))
def test_bad_parameter_is_an_error_naming_the_variable(plant, template, value):
    """fmi2SetReal (non-finite values) or at the latest
    fmi2ExitInitializationMode returns fmi2Error, fmpy raises, the logged
    error names the parameter, and the process carries on."""
    archive, robot = plant
    n = robot.n
    name = template.format(n=n)
    if value == "l+0.05":  # lc[i] > l[i]
        value = archive.start_value(name.replace("lc", "l")) + 0.05
    log = LogCapture()
    fmu = archive.slave("bad", log)
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    failed_in = None
    try:
        fmu.setReal([archive.vr[name]], [value])
        fmu.exitInitializationMode()
    except FMICallException as e:
        failed_in = e.function
        assert e.status == fmi2Error, e
    assert failed_in in ("fmi2SetReal", "fmi2ExitInitializationMode"), (
        f"{name} = {value} was accepted"
    )
    is_parameter = archive.variable(name).causality == "parameter"
    if math.isnan(value) or (math.isinf(value) and not is_parameter):
        # NaN is never a value and only parameters may be infinite (the
        # model then checks their range): rejected on the spot.
        assert failed_in == "fmi2SetReal"
    errors = log.messages(min_status=fmi2Error)
    assert errors, "no error message was logged"
    assert names_variable(errors[-1], name) and failed_in in errors[-1], log.text()
    fmu.freeInstance()
    # Still alive: a good instance works afterwards.
    assert np.all(np.isfinite(run_cs(archive, np.array([0.0, 1e-3]), None, {"q[1]": 0.1})))


@pytest.mark.parametrize("var,value", [("u[1]", float("nan")), ("tau_L[{n}]", float("inf")), ("tau_E[1]", float("-inf"))])
def test_non_finite_input_is_an_error_naming_the_input(plant, var, value):
    archive, robot = plant
    name = var.format(n=robot.n)
    log = LogCapture()
    fmu = archive.slave("nan", log)
    initialize(fmu, archive)
    with pytest.raises(FMICallException) as exc:
        fmu.setReal([archive.vr[name]], [value])
    assert exc.value.function == "fmi2SetReal" and exc.value.status == fmi2Error
    errors = log.messages(min_status=fmi2Error)
    assert errors and names_variable(errors[-1], name), log.text()
    # The instance can be reset and used again.
    fmu.reset()
    initialize(fmu, archive, {"q[1]": 0.2})
    fmu.doStep(0.0, 1e-3)
    assert np.all(np.isfinite(read_states(fmu, archive)))
    fmu.terminate()
    fmu.freeInstance()


def test_blow_up_is_discarded_with_finite_outputs(plant):
    """u = 1e308 over a 1 s step overflows the integration: doStep returns
    fmi2Discard (fmpy raises with status 2), a discard message is logged,
    and the outputs read afterwards are finite (those of the last
    successful time)."""
    archive, robot = plant
    log = LogCapture()
    fmu = archive.slave("huge", log)
    initialize(fmu, archive, {"q[1]": 0.1})
    fmu.doStep(0.0, 0.01)
    before = read_states(fmu, archive)
    saved = fmu.getFMUstate()
    fmu.setReal([archive.vr["u[1]"]], [1e308])
    with pytest.raises(FMICallException) as exc:
        fmu.doStep(0.01, 1.0)
    assert exc.value.function == "fmi2DoStep"
    assert exc.value.status == fmi2Discard, exc.value
    after = read_states(fmu, archive)
    assert np.all(np.isfinite(after)), after
    t_ok = fmu.getRealStatus(fmi2LastSuccessfulTime)
    assert 0.01 <= t_ok < 1.01
    if t_ok == 0.01:
        assert_bitwise_equal(after, before, "states after a step discarded at its start")
    assert any(r.status == fmi2Discard for r in log.records), log.text()
    # Recovery the FMI way: restore a saved state and carry on.
    fmu.setFMUstate(saved)
    fmu.setReal([archive.vr["u[1]"]], [0.0])
    fmu.doStep(0.01, 0.01)
    assert np.all(np.isfinite(read_states(fmu, archive)))
    fmu.freeFMUstate(saved)
    fmu.terminate()
    fmu.freeInstance()


def test_too_many_internal_steps_is_an_error_not_a_hang(plant1):
    """max_step = 1e-12 and a 1 s step would need 1e12 RK4 steps: doStep
    refuses at once with fmi2Error and a message, instead of running."""
    archive = plant1
    log = LogCapture()
    fmu = archive.slave("tiny", log)
    initialize(fmu, archive, {"max_step": 1e-12})
    t0 = time.perf_counter()
    with pytest.raises(FMICallException) as exc:
        fmu.doStep(0.0, 1.0)
    assert time.perf_counter() - t0 < 1.0
    assert exc.value.status == fmi2Error
    assert "max_step" in log.messages(fmi2Error)[-1], log.text()
    fmu.freeInstance()


def test_me_non_finite_derivatives_are_an_error(plant):
    """States so large that the derivatives overflow: fmi2GetDerivatives
    returns fmi2Error with a message naming the derivative, never NaN/inf."""
    archive, robot = plant
    me = MEDriver(archive)
    x = np.full(me.nx, 1e308)
    with pytest.raises(FMICallException) as exc:
        me.derivatives(0.0, x, (np.zeros(robot.n),) * 3)
    assert exc.value.function == "fmi2GetDerivatives" and exc.value.status == fmi2Error
    errors = me.log.messages(min_status=fmi2Error)
    assert errors and "der(" in errors[-1], me.log.text()
    me.fmu.freeInstance()


# ---------------------------------------------------------------------------
# 10. wrong-state calls and GUID


def test_wrong_state_calls_are_errors(plant1):
    archive = plant1
    vr = archive.vr
    log = LogCapture()
    cs = archive.slave("order", log)
    with pytest.raises(FMICallException) as exc:
        cs.doStep(0.0, 1e-3)  # before initialization
    assert exc.value.status == fmi2Error
    assert "fmi2DoStep" in log.messages(fmi2Error)[-1]
    cs.freeInstance()

    cs = archive.slave("order2", log)
    with pytest.raises(FMICallException):
        cs.exitInitializationMode()  # never entered
    cs.freeInstance()

    cs = archive.slave("order3", log)
    initialize(cs, archive)
    log.clear()
    with pytest.raises(FMICallException):
        cs.setReal([vr["K[1]"]], [50.0])  # a fixed parameter after initialization
    assert names_variable(log.messages(fmi2Error)[-1], "K[1]"), log.text()
    cs.freeInstance()

    cs = archive.slave("order4", log)
    initialize(cs, archive)
    with pytest.raises(FMICallException):
        cs.doStep(0.5, 1e-3)  # not the FMU's current time (0)
    cs.freeInstance()

    me = archive.model("order5", log)
    with pytest.raises(FMICallException):
        me.setTime(0.1)  # ME call before initialization
    me.freeInstance()


def test_guid_mismatch_fails_to_instantiate(plant1, plant2):
    log = LogCapture()
    with pytest.raises(Exception, match="Failed to instantiate"):
        plant1.slave("wrong", log, guid="{00000000-0000-0000-0000-000000000000}")
    assert any("GUID" in m for m in log.messages(fmi2Error)), log.text()
    # The other plant's GUID is wrong too.
    with pytest.raises(Exception, match="Failed to instantiate"):
        plant1.slave("wrong2", log, guid=plant2.guid)


def test_reset_returns_to_the_loaded_defaults(plant):
    """After a run with changed parameters, fmi2Reset + a default
    initialization reproduces a fresh default run bit for bit."""
    archive, robot = plant
    n = robot.n
    times = np.arange(0, 101) * 1e-3
    inputs = cs_inputs(n, 2.0, 1.0)
    fresh = run_cs(archive, times, inputs, {"q[1]": 0.2})
    fmu = archive.slave("reset")
    initialize(fmu, archive, {"q[1]": 0.2, "K[1]": 40.0, "g": 3.0})
    changed = run_cs(archive, times, inputs, fmu=fmu)
    assert np.max(np.abs(changed - fresh)) > 1e-4
    fmu.reset()
    initialize(fmu, archive, {"q[1]": 0.2})
    again = run_cs(archive, times, inputs, fmu=fmu)
    assert_bitwise_equal(again, fresh, "run after fmi2Reset")
    fmu.terminate()
    fmu.freeInstance()
