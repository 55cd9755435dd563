"""Reproduces the paper's single-link runs through fmpy with the archives
in target/fmu/, as a user has them.

Writes target/repro/results.json (schema in the contract), CSV series and
PNG figures (the paper's Figs. 4-11), and the generated tables of
docs/reproduction.md (between the GENERATED markers) into
target/repro/reproduction.md; with --update-docs into docs/reproduction.md
and docs/figures/ as well, where they differ (python/reproduction/reproduce_docs.py).
Wall times go to target/repro/timings.txt.

    python python/reproduction/reproduce.py [--quick] [--no-report] [--update-docs] [--native BIN]

--quick runs fewer seeds (for a fast look); the committed report comes
from the full run. --native BIN runs every case (the torque-limit cases
of python/reproduction/reproduce_limits.py included: plant variants, load steps) a
second time through the native runner (flexjoint-cosim; `cargo xtask
reproduce` passes it) and stores its numbers in each
case's "native" entry, with the agreement.
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import os
import platform
import subprocess
import sys
import time

import numpy as np

import reproduce_docs
from flexjoint_fmu import run_closed_loop
from flexjoint_fmu.laws import PRINTED_PLANT, paper_law, printed
from flexjoint_fmu.paths import FMU, OUT

H = 1e-4
T_END = 10.0
# A loop counts as lost past |e| = 10 rad (in both masters; the paper's cases
# are about a law that either tracks or leaves the reference for good).
E_LIMIT = 10.0

# The paper's law as published: law = 2 (the archives' default is the
# real-loop law) and no torque limit (the default is 50 N.m); every paper.*
# parameter not set by a case keeps the archive's default.
PAPER = paper_law()
PRINTED = printed()

PAPER_MSE = {"gamma=0.25": 3e-4, "gamma=0.2": 1e-4, "composite": 3.2e-3}


def fmu(name: str) -> str:
    path = os.path.join(FMU, name + ".fmu")
    if not os.path.exists(path):
        sys.exit(f"{path} is missing: run cargo xtask bundle first")
    return path


def json_value(v):
    if isinstance(v, float) and not math.isfinite(v):
        return "inf" if v > 0 else "-inf"
    return v


# The metrics every case's entry carries, as run_closed_loop returns them.
CASE_KEYS = ("samples", "diverged", "discarded", "diverged_at", "lost_at", "discarded_at", "message", "mse",
             "max_abs_e", "max_abs_u", "max_abs_u_after_0_5s")


def closed_loop(name, controller, plant, parameters, seed=None, given=None, extra_keys=(), **kw):
    """Runs one closed loop through fmpy (the archives' defaults but
    `parameters` and the seed; kw go to run_closed_loop) and returns its
    results entry without wall_s, the run and its wall time. The entry: name,
    controller, plant, parameters, `given` (what else the case sets), seed,
    dt, the metrics CASE_KEYS and then extra_keys."""
    p = dict(parameters)
    if seed is not None:
        p["seed"] = seed
    t0 = time.perf_counter()
    r = run_closed_loop(fmu(controller), fmu(plant), h=H, t_end=T_END, controller_parameters=p, e_limit=E_LIMIT,
                        **kw)
    wall = time.perf_counter() - t0
    entry = {"name": name, "controller": controller, "plant": plant,
             "parameters": {k: json_value(v) for k, v in p.items()}, **(given or {}), "seed": seed, "dt": H}
    entry.update((k, r[k]) for k in CASE_KEYS + tuple(extra_keys))
    return entry, r, wall


def case(name, controller, plant, parameters, seed=None, record=False, given=None, **kw):
    entry, r, wall = closed_loop(name, controller, plant, parameters, seed, given=given, record=record, **kw)
    entry["wall_s"] = wall
    print(f"{name:44s} mse={entry['mse']!s:24s} max|u|={entry['max_abs_u']:.4g} "
          f"diverged={entry['diverged']} ({wall:.1f} s)", flush=True)
    return entry, r


def write_csv(name, r):
    path = os.path.join(OUT, name + ".csv")
    n = r["q"].shape[1]
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["t"] + [f"{s}[{i}]" for s in ("q", "q_d", "e", "u") for i in range(1, n + 1)])
        step = 10  # every 1 ms: 10 001 rows
        for k in range(0, len(r["t"]), step):
            w.writerow([f"{r['t'][k]:.4f}"] + [f"{v:.9g}" for v in
                       np.r_[r["q"][k], r["q_d"][k], r["e"][k], r["u"][k]]])


def figures(name, r, title, first_fig):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    t = r["t"]
    specs = [("tracking", "q, q_d [rad]"), ("error", "e [rad]"), ("torque", "u [N.m]")]
    paths = []
    for j, (kind, ylabel) in enumerate(specs):
        if kind == "torque" and first_fig is None:
            continue
        fig, ax = plt.subplots(figsize=(7, 3.2))
        if kind == "tracking":
            ax.plot(t, r["q_d"][:, 0], "k--", lw=1, label="q_d")
            ax.plot(t, r["q"][:, 0], lw=1, label="q")
            ax.legend(loc="upper right")
        elif kind == "error":
            ax.plot(t, r["e"][:, 0], lw=1)
        else:
            ax.plot(t, r["u"][:, 0], lw=1)
            late = t >= 0.5
            lim = 1.2 * np.max(np.abs(r["u"][late, 0])) if np.any(late) else None
            if lim:
                ax.set_ylim(-lim, lim)
                ax.set_title("(y axis scaled to t >= 0.5 s; peak %.3g N.m at start)"
                             % np.max(np.abs(r["u"][:, 0])), fontsize=8)
        ax.set_xlabel("t [s]")
        ax.set_ylabel(ylabel)
        fig.suptitle(f"{title}: {kind}", fontsize=10)
        fig.tight_layout()
        path = os.path.join(OUT, f"{name}_{kind}.png")
        fig.savefig(path, dpi=100)
        plt.close(fig)
        paths.append(path)
    return paths


def fmt(x, digits=3):
    if x is None:
        return "-"
    if isinstance(x, float):
        if not math.isfinite(x):
            return "inf"
        return f"{x:.{digits}g}"
    return str(x)


def report_arguments(quick_help: str) -> argparse.ArgumentParser:
    """The options of every reproduction script: --quick, --no-report, --update-docs."""
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true", help=quick_help)
    ap.add_argument("--no-report", action="store_true", help="no generated tables at all")
    ap.add_argument("--update-docs", action="store_true",
                    help="write the generated tables and figures into docs/ where they differ")
    return ap


def main():
    ap = report_arguments("3 seeds instead of 10 (not for the report)")
    ap.add_argument("--native", metavar="BIN", help="also run every case through this flexjoint-cosim binary")
    args = ap.parse_args()
    reproduce_docs.update = args.update_docs and not (args.quick or args.no_report)
    seeds = list(range(3 if args.quick else 10))
    printed_seeds = list(range(2 if args.quick else 5))
    os.makedirs(OUT, exist_ok=True)
    cases = []
    t_start = time.perf_counter()

    # 1. The printed configuration.
    for g in (0.25, 0.2):
        for s in printed_seeds:
            e, _ = case(f"printed_gamma{g}_seed{s}", "RnnDscController", "FlexJointPlant",
                        {**PRINTED, "paper.gamma": g}, seed=s, plant_parameters=PRINTED_PLANT,
                        given={"plant_parameters": {k: json_value(v) for k, v in PRINTED_PLANT.items()}})
            cases.append(e)

    # 2. The paper's law with the archive's defaults, only gamma (and the seed) changed.
    series = {}
    for g in (0.25, 0.2):
        for s in seeds:
            name = f"default_gamma{g}_seed{s}"
            e, r = case(name, "RnnDscController", "FlexJointPlant", {**PAPER, "paper.gamma": g}, seed=s,
                        record=(s == 0))
            cases.append(e)
            if s == 0:
                series[name] = r

    # 3. The composite baseline, both slow laws: the FMU's defaults
    # (wn = 10 rad/s, zeta = 1, K_v = 20 for either law), the PD gains
    # nearest the paper's 0.0032, and the best computed-torque gains found.
    for name, params in COMPOSITE_CASES:
        e, r = case(name, "CompositeController", "FlexJointPlant", params, record=True)
        cases.append(e)
        series[name] = r

    # 4. Two joints on the two-link arm.
    two = {**paper_law(2), "ref_amplitude[1]": 0.5, "ref_amplitude[2]": 0.5, "ref_phase[2]": 1.0}
    for g in (0.25, 0.2):
        e, r = case(f"two_link_gamma{g}_seed0", "RnnDscController2", "FlexJointPlant2",
                    {**two, "paper.gamma": g}, seed=0, record=(g == 0.2))
        cases.append(e)
        if g == 0.2:
            series["two_link_gamma0.2_seed0"] = r

    meta = {
        "machine": f"{platform.machine()} {platform.processor() or ''} {os.cpu_count()} cores".strip(),
        "python": platform.python_version(),
        "seeds": seeds,
        "wall_s": time.perf_counter() - t_start,
        "quick": args.quick,
    }
    # 5. The torque-limited runs (python/reproduction/reproduce_limits.py; its cases,
    # meta["limits"] and the LIMITS GENERATED block of docs/reproduction.md).
    import reproduce_limits
    meta["limits"] = reproduce_limits.run(cases, quick=args.quick, report=not (args.quick or args.no_report))
    # 6. Every case, main and limited, a second time through the native runner.
    if args.native:
        meta["native"] = run_native(args.native, cases)
    with open(os.path.join(OUT, "results.json"), "w") as f:
        json.dump({"cases": cases, "meta": meta}, f, indent=1)

    for name, r in series.items():
        write_csv(name, r)
    figures("default_gamma0.25_seed0", series["default_gamma0.25_seed0"], "RNN-DSC, gamma = 0.25 (Figs. 4-6)", 4)
    figures("default_gamma0.2_seed0", series["default_gamma0.2_seed0"], "RNN-DSC, gamma = 0.2 (Figs. 7-9)", 7)
    figures("composite_pd_gravity", series["composite_pd_gravity"], "composite, PD + gravity (Figs. 10-11)", 10)
    figures("composite_computed_torque", series["composite_computed_torque"], "composite, computed torque", 10)
    figures("two_link_gamma0.2_seed0", series["two_link_gamma0.2_seed0"], "RNN-DSC, two-link, joint 1", 0)

    main_cases = [c for c in cases if not c["name"].startswith("limit_")]
    reproduce_docs.timing(f"reproduce.py ({meta['machine']}): {meta['wall_s']:.0f} s for {len(main_cases)} "
                          f"closed loops through fmpy (before the torque-limit runs)")
    if "native" in meta:
        reproduce_docs.timing(f"native runner: {meta['native']['wall_s']:.1f} s for {len(cases)} cases")
    if not (args.quick or args.no_report):
        write_report(cases, meta)
        # 7. The controllers in a real loop: JointSensors, 1e-4..2e-3 s, a delay
        # (python/reproduction/reproduce_realloop.py; target/repro/realloop.json, the
        # REALLOOP GENERATED block and its figures).
        import reproduce_realloop
        reproduce_realloop.run()
        # 8. Every controller archive with its defaults at 1e-4..2e-3 s
        # (python/reproduction/reproduce_steps.py; target/repro/steps.json, the STEPS block).
        import reproduce_steps
        reproduce_steps.run()
        # 9. Where the sensors' noise enters the RNN-DSC's torque, both laws
        # (python/reproduction/reproduce_noise.py; target/repro/noise.json, the NOISE block).
        import reproduce_noise
        reproduce_noise.run()
        # 10. The real-loop acceptance of the defaults: behind the sensors at 1e-4..1e-2 s in
        # both orders, dropouts, a step of 0.05 s, every shipped system in three masters,
        # plants the controllers are not told about (python/reproduction/reproduce_acceptance.py;
        # target/repro/acceptance.json, the ACCEPTANCE block).
        import reproduce_acceptance
        reproduce_acceptance.run()
        for png in sorted(os.listdir(OUT)):
            if png.endswith(".png") and not png.startswith("limit_"):
                reproduce_docs.figure(png)
        print(reproduce_docs.summary())
    print(f"wrote {OUT}/results.json ({len(cases)} cases, {meta['wall_s']:.0f} s)")


NATIVE_KEYS = ("diverged", "discarded", "diverged_at", "lost_at", "discarded_at", "message", "mse",
               "max_abs_e", "max_abs_u", "max_abs_u_after_0_5s", "wall_s", "loop_s")
# The torque-limit cases' extra metrics (python/reproduction/reproduce_limits.py).
LATE_KEYS = ("max_abs_u_after_1s", "max_abs_u_after_6s")


def run_native(binary, cases):
    """Runs the cases again through the native runner (one process, JSON
    batch) and stores its numbers in case["native"]; both paths call the
    same binaries in the same order, so they must agree to the bit."""
    doc = {"cases": [{"name": c["name"], "controller": fmu(c["controller"]), "plant": fmu(c["plant"]),
                      "h": H, "t_end": T_END, "e_limit": E_LIMIT, "controller_parameters": c["parameters"],
                      "plant_parameters": c.get("plant_parameters") or {},
                      "load_step": c.get("load_step")} for c in cases]}
    t0 = time.perf_counter()
    out = subprocess.run([binary, "--native", "-"], input=json.dumps(doc), capture_output=True,
                         text=True, check=True)
    wall = time.perf_counter() - t0
    results = {r["name"]: r for r in json.loads(out.stdout)["results"]}
    worst, identical = 0.0, 0
    for c in cases:
        r = results[c["name"]]
        if "error" in r:
            sys.exit(f"native runner, case {c['name']}: {r['error']}")
        keys = NATIVE_KEYS + tuple(k for k in LATE_KEYS if k in c)
        nat = {k: r[k] for k in keys}
        nat["load_s"] = r.get("load_s")  # archives are loaded once per batch
        a, b = c["mse"], nat["mse"]
        if a is None or b is None:
            nat["mse_rel_diff"] = 0.0 if a is None and b is None else math.inf
        else:
            nat["mse_rel_diff"] = abs(a - b) / abs(a) if a != b else 0.0
        same = all(c[k] == nat[k] for k in keys if k not in ("wall_s", "loop_s"))
        nat["identical"] = same
        identical += same
        worst = max(worst, nat["mse_rel_diff"])
        c["native"] = nat
    fmpy_s = sum(c["wall_s"] for c in cases)
    native_s = sum(c["native"]["wall_s"] for c in cases)
    print(f"native runner: {len(cases)} cases in {wall:.1f} s ({native_s:.2f} s in the cases; fmpy "
          f"{fmpy_s:.1f} s, {fmpy_s / native_s:.0f}x); identical results in {identical} of {len(cases)}, "
          f"largest relative MSE difference {worst:.3g}", flush=True)
    if worst > 1e-12:
        print("WARNING: the native runner and fmpy disagree (see results.json, native.mse_rel_diff)",
              file=sys.stderr)
    return {"binary": binary, "wall_s": wall, "cases_wall_s": native_s, "fmpy_cases_wall_s": fmpy_s,
            "identical": identical, "max_mse_rel_diff": worst}


def summary(cases, prefix):
    sel = [c for c in cases if c["name"].startswith(prefix)]
    ok = [c for c in sel if not c["diverged"]]
    mses = [c["mse"] for c in ok]
    return sel, ok, mses


def write_report(cases, meta):
    lines = ["<!-- GENERATED by python/reproduction/reproduce.py: do not edit by hand -->", ""]
    main_cases = [c for c in cases if not c["name"].startswith("limit_")]
    lines.append(f"Run: `cargo xtask reproduce` ({len(main_cases)} closed loops of {int(T_END / H)} samples "
                 f"each through fmpy, "
                 f"h = {H} s; every case, these and the {len(cases) - len(main_cases)} torque-limit "
                 f"cases below, also through the native runner: identical in "
                 f"{meta['native']['identical'] if 'native' in meta else '-'} of {len(cases)}; wall times in "
                 f"`target/repro/timings.txt`).")
    lines.append("")
    lines.append("| configuration | gamma | seeds | stable | MSE median | MSE worst | paper | peak abs(u) [N.m] | max abs(u) after 0.5 s [N.m] |")
    lines.append("|---|---|---|---|---|---|---|---|---|")
    rows = [
        ("printed (tau = 0.05, Gamma = 1000)", "printed_gamma0.25_", 0.25, PAPER_MSE["gamma=0.25"]),
        ("printed (tau = 0.05, Gamma = 1000)", "printed_gamma0.2_", 0.2, PAPER_MSE["gamma=0.2"]),
        ("paper's law, archive defaults (law = 2, u_max = INF)", "default_gamma0.25_", 0.25, PAPER_MSE["gamma=0.25"]),
        ("paper's law, archive defaults (law = 2, u_max = INF)", "default_gamma0.2_", 0.2, PAPER_MSE["gamma=0.2"]),
    ]
    for label, prefix, g, paper in rows:
        sel, ok, mses = summary(cases, prefix)
        peak = max(c["max_abs_u"] for c in sel)
        late = [c["max_abs_u_after_0_5s"] for c in sel if c["max_abs_u_after_0_5s"] is not None]
        med = float(np.median(mses)) if len(ok) == len(sel) else None
        worst = max(mses) if len(ok) == len(sel) else None
        lines.append(f"| {label} | {g} | {len(sel)} | {len(ok)} of {len(sel)} | {fmt(med)} | {fmt(worst)} | "
                     f"{paper} | {fmt(peak)} | {fmt(max(late) if late else None)} |")
    by = {c["name"]: c for c in cases}
    for key, label in (("composite_pd_gravity", "composite, PD + gravity (defaults: wn 10, zeta 1, K_v 20)"),
                       ("composite_pd_gravity_wn8", "composite, PD + gravity, wn 8"),
                       ("composite_computed_torque", "composite, computed torque (defaults: wn 10, zeta 1, K_v 20)"),
                       ("composite_computed_torque_wn15_kv30", "composite, computed torque, wn 15, K_v 30")):
        c = by[key]
        ok = [] if c["diverged"] else [c]
        lines.append(f"| {label} | - | - | {len(ok)} of 1 | {fmt(c['mse'])} | {fmt(c['mse'])} | "
                     f"{PAPER_MSE['composite']} | {fmt(c['max_abs_u'])} | {fmt(c['max_abs_u_after_0_5s'])} |")
    for g in (0.25, 0.2):
        sel, ok, mses = summary(cases, f"two_link_gamma{g}_")
        c = sel[0]
        lines.append(f"| two-link arm, both joints (0.5 sin 2t, 0.5 sin(2t + 1)) | {g} | 1 | {len(ok)} of 1 | "
                     f"{fmt(c['mse'])} | {fmt(c['mse'])} | - | {fmt(c['max_abs_u'])} | {fmt(c['max_abs_u_after_0_5s'])} |")
    lines.append("")
    lines.append("Per seed (the paper's law, archive defaults):")
    lines.append("")
    lines.append("| seed | MSE gamma = 0.25 | MSE gamma = 0.2 | 0.2 better | peak abs(u) 0.25 / 0.2 |")
    lines.append("|---|---|---|---|---|")
    for s in meta["seeds"]:
        a, b = by[f"default_gamma0.25_seed{s}"], by[f"default_gamma0.2_seed{s}"]
        better = (a["mse"] is not None and b["mse"] is not None and b["mse"] < a["mse"])
        lines.append(f"| {s} | {fmt(a['mse'])} | {fmt(b['mse'])} | {'yes' if better else 'no'} | "
                     f"{fmt(a['max_abs_u'])} / {fmt(b['max_abs_u'])} |")
    lines.append("")
    lines.append("Printed configuration, per run:")
    lines.append("")
    lines.append("| gamma | seed | diverged | abs(e) > 10 rad from t [s] | step refused at t [s] | FMU message | peak abs(u) |")
    lines.append("|---|---|---|---|---|---|---|")
    for c in cases:
        if c["name"].startswith("printed"):
            lines.append(f"| {c['parameters']['paper.gamma']} | {c['seed']} | {'yes' if c['diverged'] else 'no'} | "
                         f"{fmt(c['lost_at'], 4)} | {fmt(c['discarded_at'], 5)} | {c['message'] or '-'} | "
                         f"{fmt(c['max_abs_u'])} |")
    reproduce_docs.block("<!-- BEGIN GENERATED -->", "<!-- END GENERATED -->", "\n".join(lines))


COMPOSITE_CASES = [
    ("composite_pd_gravity", {"slow_law": 1}),
    ("composite_pd_gravity_wn8", {"slow_law": 1, "omega_n[1]": 8.0}),
    ("composite_computed_torque", {"slow_law": 2}),
    ("composite_computed_torque_wn15_kv30", {"slow_law": 2, "omega_n[1]": 15.0, "K_v[1]": 30.0}),
]

if __name__ == "__main__":
    main()
