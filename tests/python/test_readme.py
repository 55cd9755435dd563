"""The README's example of the controller in a real loop runs as printed:
the code block after its marker, executed from the repository root, prints
one line per orchestration whose MSE and max |u| say what the comment says;
so does docs/interface.md's example (one Jacobi run behind the sensors)."""

import pathlib
import re
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
MARKER = "<!-- README example: the real loop"


def example(doc: str = "README.md", marker: str = MARKER) -> str:
    text = (ROOT / doc).read_text()
    at = text.index(marker)
    block = re.search(r"```python\n(.*?)```", text[at:], re.S)
    assert block, "no python block after the README's marker"
    return block.group(1)


@pytest.mark.slow
def test_the_readme_real_loop_example_runs_as_printed():
    out = subprocess.run([sys.executable, "-c", example()], cwd=ROOT, capture_output=True,
                         text=True, timeout=600)
    assert out.returncode == 0, out.stderr
    rows = [line.split() for line in out.stdout.splitlines()]
    assert [r[0] for r in rows] == ["gauss-seidel", "jacobi"], out.stdout
    mse = [float(r[1]) for r in rows]
    max_u = [float(r[2]) for r in rows]
    assert all(u <= 50.0 for u in max_u), max_u
    assert abs(mse[1] - mse[0]) <= 1e-3 * mse[0], mse


@pytest.mark.slow
def test_the_interface_example_runs_as_printed():
    code = example("docs/interface.md", "## Example: the controller behind the sensors")
    out = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True,
                         timeout=600)
    assert out.returncode == 0, out.stderr
    mse, max_u = (float(x) for x in out.stdout.split())
    assert 0.0 < mse < 1e-3 and max_u <= 50.0, out.stdout
