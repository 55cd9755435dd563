"""The sweeps' spec reader against its fuzz corpus and its bounds: every
committed input of the sweep_spec fuzz target (fuzz/corpus/sweep_spec/ and
every input that ever failed, fuzz/regressions/sweep_spec/) runs through
the target's own check (fuzz/sweep_spec.py) without atheris; a spec over
the size bound or making more cases than the bound is refused naming it."""

from __future__ import annotations

import importlib.util
import time

import pytest

from flexjoint_fmu import sweep
from fmi_helpers import ROOT

BASE = 'controller = "RnnDscController"\nplant = "FlexJointPlant"\n'


def _target():
    spec = importlib.util.spec_from_file_location("sweep_spec", ROOT / "fuzz" / "sweep_spec.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_the_committed_corpus_replays():
    target = _target()
    sw = target._load(False)
    files = sorted(p for d in ("corpus", "regressions")
                   for p in (ROOT / "fuzz" / d / "sweep_spec").glob("*") if p.is_file())
    assert files, "no committed inputs for sweep_spec"
    t0 = time.perf_counter()
    for f in files:
        target.one_input(sw, f.read_bytes())
    assert time.perf_counter() - t0 < 30


def test_a_spec_over_the_size_bound_is_refused_unread(tmp_path):
    big = tmp_path / "big.toml"
    with open(big, "wb") as f:
        f.truncate(10_000_000)
    t0 = time.perf_counter()
    with pytest.raises(sweep.SpecError, match=r"^spec of 10000000 bytes exceeds the bound of 1048576 bytes$"):
        sweep.read_spec(big)
    assert time.perf_counter() - t0 < 1
    with pytest.raises(sweep.SpecError, match=r"exceeds the bound of 1048576"):
        sweep.load_spec(" " * (sweep.MAX_SPEC_BYTES + 1))


def test_a_spec_of_too_many_cases_is_refused_before_they_are_made():
    grid = '[grid]\n"plant.K[1]" = [' + ", ".join(str(70.0 + i) for i in range(10)) + "]\n"
    spec = BASE + grid + '[random]\nn = 100001\nseed = 0\n"plant.J[1]" = { uniform = [0.7, 1.3] }\n'
    t0 = time.perf_counter()
    with pytest.raises(sweep.SpecError, match=r"more than 1000000 cases \(the bound\): 10 grid values x random.n = 100001"):
        sweep.load_spec(spec)
    assert time.perf_counter() - t0 < 5
    ok = BASE + '[random]\nn = 1000000\nseed = 0\n"plant.J[1]" = { uniform = [0.7, 1.3] }\n'
    assert sweep.load_spec(ok)["random"]["n"] == 1_000_000


def test_an_archive_name_the_file_system_cannot_hold_is_refused_naming_the_key():
    """A name past the file system's 255 bytes per component is a SpecError
    naming the key, not an OSError out of the reader's path probe."""
    name = "RnnDscController" + "7" * 300
    with pytest.raises(sweep.SpecError, match=r"^controller = 'RnnDscController7+': not a usable archive path \(File name too long\)$"):
        sweep.load_spec(f'controller = "{name}"\nplant = "FlexJointPlant"\n')
