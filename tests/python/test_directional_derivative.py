"""fmi2GetDirectionalDerivative of every plant archive against central
differences of fmi2GetDerivatives (ME), at random states and inputs, along
random directions of the states and inputs; and the CS outputs' (the
states') derivative w.r.t. the inputs, which is 0 (no direct feedthrough).
"""

from __future__ import annotations

import zipfile

import numpy as np
import pytest

from fmi_helpers import FMU_DIR, Archive, MEDriver, initialize, LogCapture


def _is_plant(path) -> bool:
    """Every plant archive has the Model Exchange interface; the
    controllers and the sensors are Co-Simulation only."""
    with zipfile.ZipFile(path) as z:
        return b"<ModelExchange" in z.read("modelDescription.xml")


PLANTS = sorted(p.stem for p in FMU_DIR.glob("*.fmu") if _is_plant(p))
RTOL = 1e-5


@pytest.mark.parametrize("name", PLANTS)
def test_me_directional_derivative_matches_central_differences(tmp_path, name):
    archive = Archive.extract(FMU_DIR / f"{name}.fmu", tmp_path / name)
    assert 'providesDirectionalDerivative="true"' in (archive.unzip_dir / "modelDescription.xml").read_text()
    me = MEDriver(archive)
    vr = archive.vr
    states = archive.state_names()
    ders = [f"der({s})" for s in states]
    inputs = archive.input_names()
    n = len(states) // 4
    rng = np.random.default_rng(3)
    try:
        for _ in range(5):
            x = rng.uniform(-1, 1, 4 * n)
            x[2 * n : 3 * n] = x[:n] + rng.uniform(-0.01, 0.01, n)
            w = rng.uniform(-1, 1, 3 * n)
            sx, sw = rng.uniform(-1, 1, 4 * n), rng.uniform(-1, 1, 3 * n)
            split = lambda v: (v[:n], v[n : 2 * n], v[2 * n :])
            me.derivatives(0.0, x, split(w))
            got = np.array(
                me.fmu.getDirectionalDerivative(
                    [vr[d] for d in ders],
                    [vr[s] for s in states] + [vr[i] for i in inputs],
                    list(np.concatenate([sx, sw])),
                )
            )
            scale = np.max(np.abs(x)) + np.max(np.abs(w))
            h = 1e-6 / max(1.0, scale)
            fp = me.derivatives(0.0, x + h * sx, split(w + h * sw))
            fm = me.derivatives(0.0, x - h * sx, split(w - h * sw))
            fd = (fp - fm) / (2 * h)
            err = np.max(np.abs(got - fd)) / max(np.max(np.abs(fd)), 1.0)
            assert err < RTOL, f"{name}: AD vs central differences {err:.2e}\n{got}\n{fd}"
            # One column: the state derivatives by one input.
            col = np.array(me.fmu.getDirectionalDerivative([vr[d] for d in ders], [vr[inputs[0]]], [1.0]))
            e0 = np.zeros(3 * n)
            e0[0] = 1.0
            fp = me.derivatives(0.0, x, split(w + h * e0))
            fm = me.derivatives(0.0, x, split(w - h * e0))
            assert np.max(np.abs(col - (fp - fm) / (2 * h))) < RTOL * max(1.0, np.max(np.abs(col)))
    finally:
        me.free()


@pytest.mark.parametrize("name", PLANTS)
def test_cs_outputs_do_not_feed_through_the_inputs(tmp_path, name):
    archive = Archive.extract(FMU_DIR / f"{name}.fmu", tmp_path / name)
    log = LogCapture()
    cs = archive.slave("cs", log)
    initialize(cs, archive, None)
    vr = archive.vr
    outs = [vr[s] for s in archive.state_names()]
    ins = [vr[i] for i in archive.input_names()]
    d = cs.getDirectionalDerivative(outs, ins, [1.0] * len(ins))
    assert list(d) == [0.0] * len(outs)
    cs.terminate()
    cs.freeInstance()
