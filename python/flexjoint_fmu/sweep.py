"""Parameter sweeps of the closed loop on Dask (`cargo xtask sweep`).

    python -m flexjoint_fmu.sweep SPEC.toml --runner target/release/flexjoint-cosim
        [--workers N] [--scheduler tcp://HOST:PORT] [--out DIR]

SPEC.toml (docs/sweeps.md): `controller` and `plant` (archive names under
target/fmu/ or paths) or `ssp` (a system archive); `h`, `t_end`, `e_limit`;
`[set]` fixed values; `[grid]` lists of values (every combination);
`[random]` with `n`, `seed` and per name `{ uniform = [lo, hi] }` or
`{ normal = [mean, sd] }`. Names as the runner's `--set`:
`[COMPONENT.]NAME`. The spec is checked against the FMUs' model
descriptions before any case runs; a bad one is refused with its key named.

Cases are the grid combinations (in the spec's order, the last key fastest)
times the random samples (drawn up front here, sample by sample, in the
spec's order of the names, from numpy's PCG64 seeded with `seed`), so a
case is fixed by the spec alone. Each case runs in a Dask worker through a
worker-local `flexjoint-cosim --serve` process (one per worker thread),
which keeps every archive it has loaded: an FMU is unpacked once per worker,
not once per case. Fresh FMU instances per case make a case's result
independent of the worker and of the order.

DIR (default target/sweeps/<spec name>) gets results.csv (one row a case,
appended as cases finish and sorted by case id at the end), summary.md,
heatmap.png (exactly two grid names) and mse_histogram.png (random names),
spec.json (the resolved spec: a restart with the same spec and DIR runs only
the cases missing from results.csv; another spec is refused).
"""

from __future__ import annotations

import argparse
import csv
import itertools
import json
import math
import os
import subprocess
import sys
import threading
import time
import tomllib
import zipfile
from pathlib import Path

import numpy as np

from .paths import ROOT as _ROOT

ROOT = Path(_ROOT)
RESULT_COLUMNS = ["mse", "max_abs_u", "max_abs_u_after_1s", "diverged", "message", "wall_s"]
TOP_KEYS = {"controller", "plant", "ssp", "h", "t_end", "e_limit", "set", "grid", "random"}
DISTRIBUTIONS = ("uniform", "normal")
# The largest spec read (a hand-written spec is a few hundred bytes) and the
# most cases a spec may make (every grid combination times the random
# samples): a longer spec or a larger product is refused, naming the bound,
# before anything is read whole or allocated per case.
MAX_SPEC_BYTES = 1 << 20
MAX_CASES = 1_000_000
# The most components of an SSP a spec names, as the runner bounds them.
MAX_COMPONENTS = 1000


class SpecError(ValueError):
    """A spec that cannot run, with the offending key named."""


# --- the spec ----------------------------------------------------------------


def _archive(value, key: str, kind: str) -> Path:
    if not isinstance(value, str) or not value:
        raise SpecError(f"{key}: expected the name or path of an archive, got {value!r}")
    p = Path(value)
    candidates = [p, ROOT / p] if p.suffix == f".{kind}" else [ROOT / "target" / kind / f"{value}.{kind}"]
    for c in candidates:
        try:
            found = c.is_file()
        except OSError as e:  # a name the file system cannot hold (ENAMETOOLONG, ELOOP)
            raise SpecError(f"{key} = {value!r}: not a usable archive path ({e.strerror})") from None
        if found:
            return c.resolve()
    raise SpecError(f"{key} = {value!r}: no such archive ({candidates[-1]}); run cargo xtask bundle first")


def _variables(fmu_path) -> dict:
    """name -> (type, causality) of an FMU (a path, or an open file object)."""
    from fmpy import read_model_description
    md = read_model_description(fmu_path, validate=False)
    return {v.name: (v.type, v.causality) for v in md.modelVariables}


def _components(spec: dict) -> tuple[dict, dict]:
    """The run's archives and the variables of each component."""
    if "ssp" in spec:
        for k in ("controller", "plant"):
            if k in spec:
                raise SpecError(f"{k}: give either ssp or controller and plant, not both")
        ssp = _archive(spec["ssp"], "ssp", "ssp")
        from fmpy.ssp.ssd import read_ssd
        import tempfile
        ssd = read_ssd(str(ssp), validate=True)
        if len(ssd.system.elements) > MAX_COMPONENTS:
            raise SpecError(f"ssp: {len(ssd.system.elements)} components exceed the bound of "
                            f"{MAX_COMPONENTS}")
        comps = {}
        with zipfile.ZipFile(ssp) as z, tempfile.TemporaryDirectory() as tmp:
            for c in ssd.system.elements:
                comps[c.name] = _variables(z.extract(c.source, tmp))
        return {"ssp": str(ssp)}, comps
    for k in ("controller", "plant"):
        if k not in spec:
            raise SpecError(f"{k}: missing (or give ssp = \"target/ssp/NAME.ssp\")")
    paths = {k: _archive(spec[k], k, "fmu") for k in ("controller", "plant")}
    return {k: str(p) for k, p in paths.items()}, {k: _variables(str(p)) for k, p in paths.items()}


def _resolve(name: str, comps: dict, key: str) -> tuple[str, str, str]:
    """(component, variable, type) of a --set name, as the runner resolves it."""
    comp, dot, rest = name.partition(".")
    if dot and comp in comps:
        if rest not in comps[comp]:
            raise SpecError(f"{key}: {rest} is not a variable of the component {comp}")
        found = [(comp, rest)]
    else:
        found = [(c, name) for c, v in comps.items() if name in v]
        if not found:
            raise SpecError(f"{key}: unknown variable {name} (not a variable of "
                            f"{' nor '.join(comps)})")
        if len(found) > 1:
            raise SpecError(f"{key}: {name} is a variable of {' and '.join(c for c, _ in found)}: "
                            f"write {' or '.join(f'{c}.{name}' for c, _ in found)}")
    c, v = found[0]
    t, causality = comps[c][v]
    if causality not in ("parameter", "input"):
        raise SpecError(f"{key}: {c}.{v} is {causality}, not a parameter or input")
    return c, v, t


def _check_value(value, vtype: str, key: str):
    if vtype == "Real":
        if isinstance(value, bool) or not isinstance(value, (int, float, str)):
            raise SpecError(f"{key}: {value!r} is not a number (the variable is Real)")
        if isinstance(value, str):
            try:
                value = float(value)
            except ValueError:
                raise SpecError(f"{key}: {value!r} is not a number (the variable is Real)") from None
        if math.isnan(value):
            raise SpecError(f"{key}: nan is not a value (the variable is Real; inf is allowed where "
                            f"the variable takes it)")
        return float(value)
    if vtype in ("Integer", "Enumeration"):
        if isinstance(value, bool) or not isinstance(value, int):
            raise SpecError(f"{key}: {value!r} is not an integer (the variable is {vtype})")
        return value
    if vtype == "Boolean":
        if not isinstance(value, bool):
            raise SpecError(f"{key}: {value!r} is not true or false (the variable is Boolean)")
        return value
    raise SpecError(f"{key}: variables of type {vtype} cannot be set")


def _number(spec: dict, key: str, default: float) -> float:
    v = spec.get(key, default)
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) or v <= 0:
        raise SpecError(f"{key}: expected a number > 0, got {v!r}")
    return float(v)


def load_spec(text: str) -> dict:
    """Parses and checks a spec; returns the resolved spec (archives, names,
    values, random distributions) as plain JSON data."""
    if len(text) > MAX_SPEC_BYTES:
        raise SpecError(f"spec of {len(text)} characters exceeds the bound of {MAX_SPEC_BYTES}")
    try:
        spec = tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        raise SpecError(f"not TOML: {e}") from None
    for k in spec:
        if k not in TOP_KEYS:
            raise SpecError(f"{k}: unknown key (expected one of {', '.join(sorted(TOP_KEYS))})")
    archives, comps = _components(spec)
    out = {**archives, "h": _number(spec, "h", 1e-4), "e_limit": _number(spec, "e_limit", 10.0)}
    if "t_end" in spec:
        out["t_end"] = _number(spec, "t_end", 10.0)
    seen = set()

    def name_of(section, name):
        key = f"{section}.\"{name}\""
        if name in seen:
            raise SpecError(f"{key}: the name appears twice in the spec")
        seen.add(name)
        return key, _resolve(name, comps, key)[2]

    for section in ("set", "grid", "random"):
        if section in spec and not isinstance(spec[section], dict):
            raise SpecError(f"{section}: expected a table [{section}]")
    out["set"] = []
    for name, value in spec.get("set", {}).items():
        key, t = name_of("set", name)
        out["set"].append([name, _check_value(value, t, key)])
    out["grid"] = []
    for name, values in spec.get("grid", {}).items():
        key, t = name_of("grid", name)
        if not isinstance(values, list):
            raise SpecError(f"{key}: expected a list of values, got {values!r}")
        if not values:
            raise SpecError(f"{key}: empty grid (give at least one value)")
        out["grid"].append([name, [_check_value(v, t, key) for v in values]])
    random = dict(spec.get("random", {}))
    out["random"] = {"n": 1, "seed": 0, "names": []}
    if random:
        for k in ("n", "seed"):
            v = random.pop(k, None)
            if v is None or isinstance(v, bool) or not isinstance(v, int) or v < (1 if k == "n" else 0):
                raise SpecError(f"random.{k}: expected an integer {'>= 1' if k == 'n' else '>= 0'}, got {v!r}")
            out["random"][k] = v
        for name, dist in random.items():
            key, t = name_of("random", name)
            if t != "Real":
                raise SpecError(f"{key}: random values need a Real variable (it is {t})")
            if not isinstance(dist, dict) or len(dist) != 1:
                raise SpecError(f"{key}: expected {{ uniform = [lo, hi] }} or {{ normal = [mean, sd] }}")
            (kind, args), = dist.items()
            if kind not in DISTRIBUTIONS:
                raise SpecError(f"{key}: unknown distribution {kind} (expected uniform or normal)")
            if (not isinstance(args, list) or len(args) != 2
                    or any(isinstance(a, bool) or not isinstance(a, (int, float)) or not math.isfinite(a)
                           for a in args)):
                raise SpecError(f"{key}: {kind} needs two finite numbers, got {args!r}")
            a, b = map(float, args)
            if kind == "uniform" and not a < b:
                raise SpecError(f"{key}: uniform = [lo, hi] needs lo < hi, got {args!r}")
            if kind == "normal" and not b >= 0:
                raise SpecError(f"{key}: normal = [mean, sd] needs sd >= 0, got {args!r}")
            out["random"]["names"].append([name, kind, a, b])
    total = out["random"]["n"] if out["random"]["names"] else 1
    for name, values in out["grid"]:
        total *= len(values)
        if total > MAX_CASES:
            break
    if total > MAX_CASES:
        raise SpecError(f"the spec makes more than {MAX_CASES} cases (the bound): "
                        f"{' x '.join(str(len(v)) for _, v in out['grid'])} grid values"
                        + (f" x random.n = {out['random']['n']}" if out["random"]["names"] else ""))
    return out


def cases(spec: dict) -> list[dict]:
    """Every case of a resolved spec: {"id", "values": {name: value}}."""
    rnd = spec["random"]
    rng = np.random.default_rng(rnd["seed"])
    samples = []
    for _ in range(rnd["n"] if rnd["names"] else 1):
        s = {}
        for name, kind, a, b in rnd["names"]:
            s[name] = float(rng.uniform(a, b) if kind == "uniform" else rng.normal(a, b))
        samples.append(s)
    grid_names = [g[0] for g in spec["grid"]]
    combos = list(itertools.product(*[g[1] for g in spec["grid"]]))
    total = len(combos) * len(samples)
    width = max(5, len(str(total - 1)))
    out = []
    for combo in combos:
        for s in samples:
            values = dict(spec["set"])
            values.update(zip(grid_names, combo))
            values.update(s)
            out.append({"id": f"c{len(out):0{width}d}", "values": values})
    return out


def _json_value(v):
    """A setting as JSON carries it: an infinite Real as the text "inf" / "-inf",
    which the runner converts by the variable's type (JSON has no infinity)."""
    if isinstance(v, float) and math.isinf(v):
        return "inf" if v > 0 else "-inf"
    return v


def case_document(spec: dict, case: dict) -> dict:
    """The runner's --serve line of a case."""
    doc = {"id": case["id"], "h": spec["h"], "e_limit": spec["e_limit"],
           "settings": [[k, _json_value(v)] for k, v in case["values"].items()]}
    for k in ("ssp", "controller", "plant", "t_end"):
        if k in spec:
            doc[k] = spec[k]
    return doc


def columns(spec: dict) -> list[str]:
    names = [n for n, _ in spec["set"]] + [n for n, _ in spec["grid"]] + [n[0] for n in spec["random"]["names"]]
    return ["case"] + names + RESULT_COLUMNS


# --- running a case in a worker ------------------------------------------------

_LOCAL_RUNNERS: dict = {}


def run_case(doc: dict, runner: str) -> dict:
    """Runs one case through this worker thread's `flexjoint-cosim --serve`
    process (started on first use, kept for the worker's life)."""
    try:
        from distributed import get_worker
        store = get_worker().__dict__.setdefault("_flexjoint_runners", {})
    except (ImportError, ValueError):
        store = _LOCAL_RUNNERS
    key = (runner, threading.get_ident())
    p = store.get(key)
    if p is None or p.poll() is not None:
        p = subprocess.Popen([runner, "--serve"], stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                             text=True, bufsize=1)
        store[key] = p
    try:
        p.stdin.write(json.dumps(doc) + "\n")
        p.stdin.flush()
        line = p.stdout.readline()
    except OSError as e:
        line, err = "", str(e)
    else:
        err = ""
    if not line:
        store.pop(key, None)
        code = p.poll()
        return {"id": doc["id"], "error": f"the runner process ended ({err or f'exit status {code}'})"}
    return json.loads(line)


# --- results -------------------------------------------------------------------


def cell(v) -> str:
    """A value that reads back exactly: repr of floats, True/False, '' for none."""
    if v is None:
        return ""
    if isinstance(v, float):
        return repr(v)
    return str(v)


def row_of(case: dict, result: dict) -> dict:
    row = {"case": case["id"], **{k: cell(v) for k, v in case["values"].items()}}
    if "error" in result:
        row.update(mse="", max_abs_u="", max_abs_u_after_1s="", diverged="False",
                   message="refused: " + result["error"], wall_s="")
    else:
        row.update({k: cell(result.get(k)) for k in RESULT_COLUMNS})
    return row


def read_rows(path: Path, cols: list[str]) -> dict:
    """Complete rows of an existing results.csv by case id (a row cut short
    by an interruption is dropped, its case runs again)."""
    if not path.is_file():
        return {}
    with open(path, newline="") as f:
        r = csv.reader(f)
        header = next(r, None)
        if header != cols:
            raise SpecError(f"{path}: its columns are not this spec's ({header})")
        return {row[0]: dict(zip(cols, row)) for row in r if len(row) == len(cols)}


def progress(done: int, total: int, t0: float, ran: int) -> None:
    width = 30
    filled = int(width * done / max(total, 1))
    el = time.perf_counter() - t0
    rate = ran / el if el > 0 else 0.0
    eta = (total - done) / rate if rate > 0 else float("nan")
    sys.stderr.write(f"\r[{'#' * filled}{'.' * (width - filled)}] {done}/{total} cases, "
                     f"{rate:.2f} cases/s, eta {eta:.0f} s ")
    sys.stderr.flush()


def read_spec(spec_path: Path) -> str:
    """The spec's text, refused from its size over MAX_SPEC_BYTES (not read)."""
    try:
        size = spec_path.stat().st_size
        if size > MAX_SPEC_BYTES:
            raise SpecError(f"spec of {size} bytes exceeds the bound of {MAX_SPEC_BYTES} bytes")
        with open(spec_path, "rb") as f:
            data = f.read(MAX_SPEC_BYTES + 1)
    except OSError as e:
        raise SpecError(f"cannot read the spec: {e}") from None
    if len(data) > MAX_SPEC_BYTES:
        raise SpecError(f"spec exceeds the bound of {MAX_SPEC_BYTES} bytes")
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as e:
        raise SpecError(f"the spec is not UTF-8: {e}") from None


def run(spec_path: Path, runner: str, out: Path, workers: int | None, scheduler: str | None) -> dict:
    spec = load_spec(read_spec(spec_path))
    all_cases = cases(spec)
    cols = columns(spec)
    out.mkdir(parents=True, exist_ok=True)
    spec_file = out / "spec.json"
    canon = json.dumps(spec, sort_keys=True)
    if spec_file.is_file() and spec_file.read_text() != canon:
        raise SpecError(f"{out} holds the results of another spec (spec.json differs): "
                        "use another --out or remove it")
    spec_file.write_text(canon)
    results_path = out / "results.csv"
    have = read_rows(results_path, cols)
    todo = [c for c in all_cases if c["id"] not in have]
    print(f"sweep: {len(all_cases)} cases, {len(have)} already in {results_path}, running {len(todo)}",
          file=sys.stderr)
    t0 = time.perf_counter()
    n_workers = 0
    if todo:
        from dask.distributed import Client, LocalCluster, as_completed
        if scheduler:
            client, cluster = Client(scheduler), None
        else:
            cluster = LocalCluster(n_workers=workers or os.cpu_count(), threads_per_worker=1,
                                   processes=True, dashboard_address=None)
            client = Client(cluster)
        try:
            n_workers = len(client.scheduler_info()["workers"])
            t0 = time.perf_counter()
            by_id = {c["id"]: c for c in todo}
            futures = client.map(run_case, [case_document(spec, c) for c in todo], runner=runner,
                                 pure=False)
            new_file = not results_path.is_file() or not have
            with open(results_path, "w" if new_file else "a", newline="") as f:
                w = csv.DictWriter(f, fieldnames=cols)
                if new_file:
                    w.writeheader()
                    for r in have.values():
                        w.writerow(r)
                done = len(have)
                for fut in as_completed(futures):
                    res = fut.result()
                    if res.get("id") not in by_id:
                        raise SpecError(f"the runner answered a case it was not given: {res!r}")
                    row = row_of(by_id[res["id"]], res)
                    w.writerow(row)
                    f.flush()
                    have[row["case"]] = row
                    done += 1
                    progress(done, len(all_cases), t0, done - (len(all_cases) - len(todo)))
            sys.stderr.write("\n")
        finally:
            client.close()
            if cluster is not None:
                cluster.close()
    wall = time.perf_counter() - t0
    rows = [have[c["id"]] for c in all_cases]
    with open(results_path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=cols)
        w.writeheader()
        w.writerows(rows)
    stats = {"cases": len(all_cases), "ran": len(todo), "wall_s": wall, "workers": n_workers,
             "cases_per_s": len(todo) / wall if todo and wall > 0 else None}
    report(spec, spec_path, rows, out, stats)
    return stats


# --- summary and plots -----------------------------------------------------------


def _f(s: str):
    return float(s) if s != "" else None


def report(spec: dict, spec_path: Path, rows: list[dict], out: Path, stats: dict) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    mse = np.array([_f(r["mse"]) if r["mse"] != "" else np.nan for r in rows])
    diverged = [r for r in rows if r["diverged"] == "True"]
    refused = [r for r in rows if r["message"].startswith("refused: ")]
    ok = np.isfinite(mse) & np.array([r["diverged"] != "True" for r in rows])
    lines = [f"# Sweep {spec_path.name}", "",
             f"{len(rows)} cases ({stats['ran']} run now"
             + (f" on {stats['workers']} workers in {stats['wall_s']:.1f} s, "
                f"{stats['cases_per_s']:.2f} cases/s" if stats["ran"] else "") + "); "
             f"{len(diverged)} diverged, {len(refused)} refused.", ""]
    if ok.any():
        m = mse[ok]
        lines += ["| MSE of the tracking cases (rad^2) | value |", "|---|---|",
                  f"| min | {m.min():.4e} |", f"| median | {np.median(m):.4e} |",
                  f"| 95th percentile | {np.percentile(m, 95):.4e} |", f"| max | {m.max():.4e} |", ""]
        worst = sorted((r for r, good in zip(rows, ok) if good), key=lambda r: -float(r["mse"]))[:5]
        names = columns(spec)[1:-len(RESULT_COLUMNS)]
        lines += ["Largest MSE:", "", "| case | " + " | ".join(names) + " | mse | max_abs_u |",
                  "|---" * (len(names) + 3) + "|"]
        for r in worst:
            lines.append(f"| {r['case']} | " + " | ".join(r[n] for n in names)
                         + f" | {float(r['mse']):.4e} | {float(r['max_abs_u']):.4g} |")
        lines.append("")
    for r in (diverged + refused)[:10]:
        lines.append(f"- {r['case']}: {r['message']}")
    figures = []
    if len(spec["grid"]) == 2:
        (na, va), (nb, vb) = spec["grid"]
        grid = np.full((len(va), len(vb)), np.nan)
        per = len(rows) // (len(va) * len(vb))
        for i in range(len(va)):
            for j in range(len(vb)):
                block = mse[(i * len(vb) + j) * per:(i * len(vb) + j + 1) * per]
                good = block[np.isfinite(block)]
                if good.size == block.size:
                    grid[i, j] = np.log10(np.mean(good))
        fig, ax = plt.subplots(figsize=(6, 4.5))
        im = ax.imshow(grid, origin="lower", aspect="auto", cmap="viridis")
        ax.set_xticks(range(len(vb)), [str(v) for v in vb])
        ax.set_yticks(range(len(va)), [str(v) for v in va])
        ax.set_xlabel(nb)
        ax.set_ylabel(na)
        fig.colorbar(im, label="log10 mean MSE (blank: a case diverged or was refused)")
        ax.set_title(f"{spec_path.stem}: MSE over {per} sample(s) per cell")
        fig.tight_layout()
        fig.savefig(out / "heatmap.png", dpi=120)
        plt.close(fig)
        figures.append("heatmap.png")
    if spec["random"]["names"] and ok.any():
        fig, ax = plt.subplots(figsize=(6, 4))
        ax.hist(np.log10(mse[ok]), bins=40, color="tab:blue")
        ax.set_xlabel("log10 MSE (rad^2)")
        ax.set_ylabel("cases")
        ax.set_title(f"{spec_path.stem}: {int(ok.sum())} tracking cases, {len(diverged)} diverged, "
                     f"{len(refused)} refused")
        fig.tight_layout()
        fig.savefig(out / "mse_histogram.png", dpi=120)
        plt.close(fig)
        figures.append("mse_histogram.png")
        # MSE against each drawn value: which parameter the spread comes from.
        names = [n[0] for n in spec["random"]["names"]]
        fig, axes = plt.subplots(1, len(names), figsize=(3.2 * len(names), 3.2), sharey=True, squeeze=False)
        for ax, name in zip(axes[0], names):
            x = np.array([float(r[name]) for r in rows])
            ax.scatter(x[ok], mse[ok], s=4)
            ax.set_yscale("log")
            ax.set_xlabel(name)
        axes[0][0].set_ylabel("MSE (rad^2)")
        fig.tight_layout()
        fig.savefig(out / "mse_sensitivity.png", dpi=120)
        plt.close(fig)
        figures.append("mse_sensitivity.png")
    if figures:
        lines += ["", *[f"![{f}]({f})" for f in figures]]
    (out / "summary.md").write_text("\n".join(lines) + "\n")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("spec", type=Path)
    ap.add_argument("--runner", default=str(ROOT / "target" / "release" / "flexjoint-cosim"))
    ap.add_argument("--workers", type=int, default=None)
    ap.add_argument("--scheduler", default=None)
    ap.add_argument("--out", type=Path, default=None)
    a = ap.parse_args(argv)
    if a.workers is not None and a.workers < 1:
        ap.error("--workers must be >= 1")
    out = a.out or ROOT / "target" / "sweeps" / a.spec.stem
    runner = str(Path(a.runner).resolve())
    try:
        stats = run(a.spec, runner, out, a.workers, a.scheduler)
    except SpecError as e:
        print(f"sweep: {a.spec}: {e}", file=sys.stderr)
        return 2
    print(f"sweep: wrote {out}/results.csv, {out}/summary.md ({stats['cases']} cases, {stats['ran']} run "
          f"in {stats['wall_s']:.1f} s)", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
