"""Where the generated parts of docs/reproduction.md and docs/figures/ go.

A run puts its generated blocks into target/repro/reproduction.md (a copy
of docs/reproduction.md with the blocks replaced) and its figures into
target/repro/. The tracked files under docs/ are written only with
--update-docs, and then only those whose content changed, so a run that
reproduces the committed numbers leaves the work tree clean. Wall times and
the machine of a run are not in the blocks: they are in
target/repro/timings.txt (and meta of target/repro/results.json).

    import reproduce_docs as docs
    docs.update = args.update_docs
    docs.block(BEGIN, END, text)       # one generated block
    docs.figure("name.png")            # a figure written to target/repro/
    docs.timing("limits: 142 s for 192 closed loops")
    print(docs.summary())
"""

from __future__ import annotations

import argparse
import os
import shutil
import time
from typing import Callable

from flexjoint_fmu.paths import DOC, OUT, ROOT

FIGDIR = os.path.join(ROOT, "docs", "figures")
STAGED = os.path.join(OUT, "reproduction.md")
TIMINGS = os.path.join(OUT, "timings.txt")

# Whether docs/ is written (--update-docs).
update = False

_text: str | None = None
_figures: list[str] = []
_timings: list[str] = []


def _read(path: str) -> bytes | None:
    try:
        with open(path, "rb") as f:
            return f.read()
    except FileNotFoundError:
        return None


def _write_if_changed(path: str, data: bytes) -> bool:
    if _read(path) == data:
        return False
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "wb") as f:
        f.write(data)
    return True


def block(begin: str, end: str, generated: str) -> None:
    """Replaces the text between the markers `begin` and `end` (appended if
    absent) in the staged document; with `update`, in docs/ too."""
    global _text
    if _text is None:
        doc = _read(DOC)
        _text = doc.decode() if doc is not None else "# Reproduction\n"
    if begin not in _text or end not in _text:
        _text += f"\n{begin}\n{end}\n"
    head, rest = _text.split(begin, 1)
    _, tail = rest.split(end, 1)
    _text = head + begin + "\n" + generated + "\n" + end + tail
    os.makedirs(OUT, exist_ok=True)
    with open(STAGED, "w") as f:
        f.write(_text)
    if update:
        _write_if_changed(DOC, _text.encode())


def figure(name: str) -> None:
    """A figure of target/repro/ that docs/figures/ carries; with `update`,
    copied there when its bytes differ."""
    _figures.append(name)
    if update:
        src = os.path.join(OUT, name)
        data = _read(src)
        if data is not None and _read(os.path.join(FIGDIR, name)) != data:
            os.makedirs(FIGDIR, exist_ok=True)
            shutil.copyfile(src, os.path.join(FIGDIR, name))


def timing(line: str) -> None:
    """A wall-time line of this run, for target/repro/timings.txt."""
    _timings.append(line)
    os.makedirs(OUT, exist_ok=True)
    with open(TIMINGS, "w") as f:
        f.write("\n".join(_timings) + "\n")


def stage_block(begin: str, end: str, lines: list[str], stage: str, t0: float, loops: int) -> str:
    """A stage's end: its lines joined into the block between `begin` and `end`
    (staged as by `block`), its wall time since `t0` (time.perf_counter) for
    `loops` closed loops recorded; returns the block."""
    text = "\n".join(lines)
    block(begin, end, text)
    timing(f"{stage}: {time.perf_counter() - t0:.0f} s for {loops} closed loops through fmpy")
    return text


def summary() -> str:
    """Whether docs/ agrees with this run, and what to do if not."""
    stale = []
    if _text is not None and _read(DOC) != _text.encode():
        stale.append("docs/reproduction.md")
    for name in _figures:
        if _read(os.path.join(FIGDIR, name)) != _read(os.path.join(OUT, name)):
            stale.append(f"docs/figures/{name}")
    if not stale:
        return "docs/reproduction.md and docs/figures/ agree with this run"
    shown = ", ".join(stale[:4]) + (f" and {len(stale) - 4} more" if len(stale) > 4 else "")
    return (f"{shown} differ from this run (its version: {STAGED} and the PNGs in {OUT}); "
            "`cargo xtask reproduce --update-docs` writes them")


def main(run: Callable[..., str], seeds: int | None = None) -> None:
    """The command line of a stage that writes one block: `run()` returns the block
    (`run(seeds)` with --seeds N, default `seeds`, for a stage given a seed count);
    --update-docs writes docs/ where the content differs."""
    ap = argparse.ArgumentParser()
    if seeds is not None:
        ap.add_argument("--seeds", type=int, default=seeds)
    ap.add_argument("--update-docs", action="store_true", help="write docs/ where the content differs")
    args = ap.parse_args()
    global update
    update = args.update_docs
    print(run() if seeds is None else run(args.seeds))
    print(summary())
