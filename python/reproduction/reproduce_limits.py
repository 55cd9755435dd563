"""The torque-limited runs: the RNN-DSC's default law (the real-loop law,
the singular-perturbation RNN-DSC, with its default u_max = 50 N.m) and the
composite baseline at the same limit, through fmpy with the archives in
target/fmu/, exact measurements at h = 1e-4 s, measured against the physical
floor of python/flexjoint_fmu/floor.py.

Called by python/reproduction/reproduce.py at the end (its cases go into the same
target/repro/results.json, its meta under meta["limits"], its tables between
the LIMITS GENERATED markers of docs/reproduction.md); standalone it reruns
only these cases and replaces them in an existing results.json:

    python python/reproduction/reproduce_limits.py [--quick] [--no-report] [--update-docs]

The block and figures go to target/repro/ (docs/ with --update-docs, where
they differ; python/reproduction/reproduce_docs.py).

Every controller parameter not listed in a case is the archive's default.
"""

from __future__ import annotations

import json
import os
import platform
import subprocess
import sys
import time

import numpy as np

import reproduce_docs
from flexjoint_fmu.paths import OUT
from flexjoint_fmu.laws import PAPER
from reproduce import closed_loop, fmt, report_arguments

BEGIN, END = "<!-- BEGIN LIMITS GENERATED -->", "<!-- END LIMITS GENERATED -->"

H = 1e-4
T_END = 10.0
U_MAX = 50.0
GAMMAS = (0.25, 0.2)
# The acceptance: MSE against the requested sin 2t, each seed.
TARGET = {0.25: 1.2e-4, 0.2: 1.0e-4}
LATE_TORQUE = 20.0   # N.m: no limit cycle = |u| below this after 1 s
ROBUST_RATIO = 4.0   # robustness runs within this multiple of the floor
LOAD = 5.0           # N.m, tau_L step at 5 s

# The RnnDsc archive's defaults: the real-loop law with u_max[1] = U_MAX; a case sets
# only sp.gamma and the seed (and what it is about).
RL: dict = {}
# The composite baseline tuned at the same limit (STUDY.md, H4): computed torque,
# wn = 15 rad/s, zeta = 1, K_v = 30, an integral term K_i = 300 with
# back-calculation anti-windup T_t = 0.1 s, no start shaping (it tracks q_d).
COMPOSITE_TUNED = {"u_max[1]": U_MAX, "slow_law": 2, "omega_n[1]": 15.0, "zeta[1]": 1.0,
                   "K_v[1]": 30.0, "K_i[1]": 300.0, "T_t[1]": 0.1}
COMPOSITE_DEFAULT = {"u_max[1]": U_MAX}
# The same start plan as the RNN-DSC's (start_shaping) with its torque as the
# composite's feedforward during the start (start_feedforward; math/flexjoint-control/src/composite.rs).
PLAN_FF = {"start_shaping": True, "start_feedforward": True}
COMPOSITE_TUNED_FF = {**COMPOSITE_TUNED, **PLAN_FF}

# Plant variants: FMU parameters of FlexJointPlant.fmu, and the same plant in
# floor.py's terms. The paper's I = 0.1 is about the joint; the FMU's I[1] is
# about the centre of mass (0.09, plus m lc^2 = 0.01), so I x f means
# I[1] = 0.1 f - 0.01. Mgl = m g lc is scaled through g (m and lc also set
# the inertia).
VARIANTS = [
    ("nominal", {}, {}),
    ("K x0.5", {"K[1]": 50.0}, {"K": 50.0}),
    ("K x1.5", {"K[1]": 150.0}, {"K": 150.0}),
    ("Mgl x0.5", {"g": 4.9}, {"Mgl": 0.49}),
    ("Mgl x1.5", {"g": 14.7}, {"Mgl": 1.47}),
    ("J x0.5", {"J[1]": 0.5}, {"J": 0.5}),
    ("J x1.5", {"J[1]": 1.5}, {"J": 1.5}),
    ("I x0.5", {"I[1]": 0.04}, {"I": 0.05}),
    ("I x1.5", {"I[1]": 0.14}, {"I": 0.15}),
    ("tau_L 5 N.m at 5 s", {}, None),
]


def slug(s: str) -> str:
    return s.replace(" N.m", "Nm").replace(" ", "_")


def load_step(t):
    return (LOAD if t >= 5.0 - 1e-12 else 0.0,)


def run_case(name, controller, plant, parameters, seed=None, plant_parameters=None, load=False,
             record=False, group="", variant="nominal", floor=None, own_floor=None):
    e, r, wall = closed_loop(
        name, controller, plant, parameters, seed,
        given={"plant_parameters": plant_parameters or {},
               "load_step": {"tau_L": LOAD, "t": 5.0} if load else None},
        extra_keys=("max_abs_u_after_1s", "max_abs_u_after_6s"),
        plant_parameters=plant_parameters or {}, tau_l=load_step if load else None, record=record)
    e["limits"] = {"group": group, "variant": variant, "u_max": U_MAX, "floor": floor,
                   "own_floor": own_floor,
                   "ratio": None if r["mse"] is None or floor is None else r["mse"] / floor,
                   "own_ratio": None if r["mse"] is None or own_floor is None else r["mse"] / own_floor}
    e["wall_s"] = wall
    print(f"{name:52s} mse={e['mse']!s:24s} max|u|={e['max_abs_u']:.4g} "
          f"|u|>1s={e['max_abs_u_after_1s']!s:.6s} diverged={e['diverged']} ({wall:.1f} s)", flush=True)
    return e, r


def floors():
    """The nominal floor (with its achievable check), every variant's own floor,
    and the load step's increase (anticipated and reacted-to), computed by
    python/flexjoint_fmu/floor.py in a subprocess with single-threaded BLAS (threads only
    slow these small problems down on a shared machine)."""
    spec = {"u_max": U_MAX, "plants": {label: fp for label, _, fp in VARIANTS[1:] if fp is not None},
            "load": {"step": LOAD, "t": 5.0}}
    env = dict(os.environ, OMP_NUM_THREADS="1", OPENBLAS_NUM_THREADS="1", MKL_NUM_THREADS="1")
    out = subprocess.run([sys.executable, "-m", "flexjoint_fmu.floor", "--batch"], input=json.dumps(spec),
                         capture_output=True, text=True, check=True, env=env)
    fl = json.loads(out.stdout)
    nominal, ant, react = fl["nominal"], fl["load_anticipated"], fl["load_reacting"]
    fl["own"]["tau_L 5 N.m at 5 s"] = nominal["mse"] + react["extra_mse"]
    print(f"floor {nominal['mse']:.4e} (achievable {nominal['achievable_mse']:.4e}); "
          f"load step +{ant['extra_mse']:.2e} anticipated, +{react['extra_mse']:.2e} reacting "
          f"({fl['wall_s']:.0f} s)", flush=True)
    fl["method"] = ("python/flexjoint_fmu/floor.py: bounded least squares (scipy lsq_linear, BVLS) over inputs held 1 ms, "
                    "first 0.5 s, samples every 1e-4 s, linearised plant, from rest")
    return fl


def run(cases: list, quick: bool = False, report: bool = True) -> dict:
    """Runs every limited case, appends them to `cases`, writes the report block."""
    t_start = time.perf_counter()
    seeds = list(range(3 if quick else 20))
    rseeds = list(range(1 if quick else 5))
    fl = floors()
    f0 = fl["nominal"]["mse"]
    own = fl["own"]
    mine = []
    series = {}

    # 1. Acceptance: the archive's defaults (the real-loop law, u_max = 50), only gamma and
    # the seed changed.
    for g in GAMMAS:
        for s in seeds:
            name = f"limit_rl_gamma{g}_seed{s}"
            e, r = run_case(name, "RnnDscController", "FlexJointPlant", {**RL, "sp.gamma": g}, seed=s,
                            record=(s == 0), group="rl", floor=f0, own_floor=f0)
            mine.append(e)
            if s == 0:
                series[name] = r

    # 2. Robustness: plant variants and the load step, 5 seeds, both gammas; the
    # composite baseline (deterministic: one run) at its defaults and tuned.
    for label, pp, _ in VARIANTS[1:]:
        load = label.startswith("tau_L")
        for g in GAMMAS:
            for s in rseeds:
                e, _ = run_case(f"limit_robust_rl_gamma{g}_{slug(label)}_seed{s}", "RnnDscController",
                                "FlexJointPlant", {**RL, "sp.gamma": g}, seed=s, plant_parameters=pp,
                                load=load, group="rl_robust", variant=label, floor=f0,
                                own_floor=own[label])
                mine.append(e)
    for label, pp, _ in VARIANTS:
        load = label.startswith("tau_L")
        for which, params in (("default", COMPOSITE_DEFAULT), ("tuned", COMPOSITE_TUNED)):
            e, r = run_case(f"limit_composite_{which}_{slug(label)}", "CompositeController",
                            "FlexJointPlant", params, plant_parameters=pp, load=load,
                            record=(label == "nominal" and which == "tuned"),
                            group=f"composite_{which}", variant=label, floor=f0, own_floor=own[label])
            mine.append(e)
            if label == "nominal" and which == "tuned":
                series["limit_composite_tuned_nominal"] = r

    # 3. Ablations (what the design's parts buy), nominal plant.
    # (label, key, parameters, seeds, the name of the law's gamma)
    ablations = [
        ("paper's law (law = 2), clipped", "paper_clipped", {"law": PAPER, "u_max[1]": U_MAX}, rseeds,
         "paper.gamma"),
        ("real-loop law, no start shaping", "no_shaping", {**RL, "start_shaping": False}, [0], "sp.gamma"),
        ("real-loop law, bang-bang plan (start_smoothing = 0)", "bang_bang_plan",
         {**RL, "start_smoothing": 0.0}, [0], "sp.gamma"),
        ("real-loop law, network off (sp.Gamma = 0), load step", "network_off_load",
         {**RL, "sp.Gamma": 0.0}, rseeds, "sp.gamma"),
    ]
    for label, key, params, sd, gname in ablations:
        load = key.endswith("_load")
        for g in GAMMAS:
            for s in sd:
                e, _ = run_case(f"limit_ablation_{key}_gamma{g}_seed{s}", "RnnDscController",
                                "FlexJointPlant", {**params, gname: g}, seed=s, group=f"ablation_{key}",
                                variant=label, floor=f0, load=load,
                                own_floor=own["tau_L 5 N.m at 5 s"] if load else f0)
                mine.append(e)
    e, _ = run_case("limit_ablation_composite_tuned_shaped", "CompositeController", "FlexJointPlant",
                    dict(COMPOSITE_TUNED, start_shaping=True), group="ablation_composite_shaped",
                    variant="composite tuned, with start shaping", floor=f0, own_floor=f0)
    mine.append(e)
    e, _ = run_case("limit_ablation_composite_tuned_load_no_antiwindup", "CompositeController",
                    "FlexJointPlant", dict(COMPOSITE_TUNED, **{"T_t[1]": 1e6}), load=True,
                    group="ablation_composite_no_antiwindup",
                    variant="composite tuned, T_t = 1e6 s (no anti-windup), load step", floor=f0,
                    own_floor=own["tau_L 5 N.m at 5 s"])
    mine.append(e)

    # 4. Two joints with the limit on FlexJointPlant2 (archive defaults: the real-loop law
    # with the planned start), the same without the plan, the paper's law clipped.
    two = {"ref_amplitude[1]": 0.5, "ref_amplitude[2]": 0.5, "ref_phase[2]": 1.0,
           "u_max[1]": U_MAX, "u_max[2]": U_MAX}
    for key, extra, gname in (("rl", {}, "sp.gamma"),
                              ("paper", {"law": PAPER}, "paper.gamma"),
                              ("rl_unshaped", {"start_shaping": False}, "sp.gamma")):
        for g in GAMMAS:
            e, _ = run_case(f"limit_two_link_{key}_gamma{g}_seed0", "RnnDscController2",
                            "FlexJointPlant2", {**two, **extra, gname: g}, seed=0,
                            group=f"two_link_{key}")
            mine.append(e)

    # 5. The composite with the start plan's torque as feedforward: the tuned composite on
    # every plant (a column of the robustness table), the defaults on the nominal plant.
    # Appended last, so the cases before keep their order in results.json; the names
    # (limit_plan_ff_*) share no prefix with the groups before.
    for label, pp, _ in VARIANTS:
        e, _ = run_case(f"limit_plan_ff_composite_tuned_{slug(label)}", "CompositeController", "FlexJointPlant",
                        COMPOSITE_TUNED_FF, plant_parameters=pp, load=label.startswith("tau_L"),
                        group="composite_tuned_ff", variant=label, floor=f0, own_floor=own[label])
        mine.append(e)
    e, _ = run_case("limit_plan_ff_composite_default", "CompositeController", "FlexJointPlant",
                    dict(COMPOSITE_DEFAULT, **PLAN_FF), group="ablation_composite_default_ff",
                    variant="composite defaults, with the start plan's torque as feedforward", floor=f0,
                    own_floor=f0)
    mine.append(e)

    figures(series)
    cases.extend(mine)
    meta = {"u_max": U_MAX, "floor": fl, "seeds": seeds, "robust_seeds": rseeds, "quick": quick,
            "composite_tuned": COMPOSITE_TUNED, "wall_s": time.perf_counter() - t_start,
            "targets": {str(k): v for k, v in TARGET.items()}, "late_torque": LATE_TORQUE,
            "robust_ratio": ROBUST_RATIO}
    reproduce_docs.timing(f"reproduce_limits.py ({platform.machine()}): {meta['wall_s']:.0f} s for "
                          f"{len(mine)} closed loops through fmpy")
    if report:
        write_report(mine, meta)
        for name in series:
            if os.path.exists(os.path.join(OUT, f"{name}.png")):
                reproduce_docs.figure(f"{name}.png")
    print(f"limits: {len(mine)} closed loops, {meta['wall_s']:.0f} s", flush=True)
    return meta


def figures(series):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    for name, title in (("limit_rl_gamma0.2_seed0", "RNN-DSC (real-loop law), u_max = 50 N.m, gamma = 0.2"),
                        ("limit_composite_tuned_nominal", "composite, tuned at u_max = 50 N.m")):
        r = series.get(name)
        if r is None:
            continue
        t = r["t"]
        fig, ax = plt.subplots(3, 1, figsize=(7, 7), sharex=False)
        first = t < 1.0
        ax[0].plot(t[first], r["q_d"][first, 0], "k--", lw=1, label="q_d (requested)")
        ax[0].plot(t[first], r["q"][first, 0], lw=1, label="q")
        ax[0].set_ylabel("rad")
        ax[0].legend(loc="lower right", fontsize=8)
        ax[1].plot(t, r["e"][:, 0], lw=0.8)
        ax[1].set_ylabel("e = q - q_d [rad]")
        ax[2].plot(t[first], r["u"][first, 0], lw=0.8)
        ax[2].set_ylabel("u [N.m] (first 1 s)")
        for a in ax:
            a.set_xlabel("t [s]")
        fig.suptitle(title, fontsize=10)
        fig.tight_layout()
        fig.savefig(os.path.join(OUT, f"{name}.png"), dpi=100)
        plt.close(fig)


def gamma_of(c) -> float | None:
    """The case's gamma: the real-loop law's sp.gamma or the paper's law's paper.gamma."""
    p = c["parameters"]
    return p.get("sp.gamma", p.get("paper.gamma"))


def stats(sel):
    ok = [c for c in sel if not c["diverged"]]
    mses = [c["mse"] for c in ok]
    all_ok = len(ok) == len(sel)
    return {
        "n": len(sel), "stable": len(ok),
        "median": float(np.median(mses)) if mses and all_ok else None,
        "worst": max(mses) if mses and all_ok else None,
        "peak": max(c["max_abs_u"] for c in sel),
        "late": max((c["max_abs_u_after_1s"] or 0.0) for c in sel),
        "last": max((c["max_abs_u_after_6s"] or 0.0) for c in sel),
    }


def write_report(cases, meta):
    fl = meta["floor"]
    f0 = fl["nominal"]["mse"]
    L = ["<!-- GENERATED by python/reproduction/reproduce_limits.py: do not edit by hand -->", ""]
    L.append(f"Run: `cargo xtask reproduce` ({len(cases)} closed loops of {int(T_END / H)} samples through fmpy; "
             f"wall times in `target/repro/timings.txt`). u_max = {U_MAX:g} N.m, q_d = sin 2t, from rest.")
    L.append("")
    L.append(f"**Floor** (nominal linearised plant, |u| <= {U_MAX:g} N.m, 10 s): MSE **{f0:.3e}**; the optimal "
             f"input continued by the model's own tracking reaches {fl['nominal']['achievable_mse']:.3e} over "
             f"the 10 s (so the floor is attained). Every ratio below is MSE / {f0:.3e}.")
    L.append("")
    L.append("Acceptance (defaults of `RnnDscController.fmu`: the real-loop law, `u_max[1] = 50`; only "
             "`sp.gamma` and `seed` set):")
    L.append("")
    L.append("| variant | gamma | seeds | stable | MSE median | MSE worst | worst / floor | target | seeds meeting it "
             "| peak abs(u) [N.m] | max abs(u) after 1 s [N.m] |")
    L.append("|---|---|---|---|---|---|---|---|---|---|---|")
    for g in GAMMAS:
        sel = [c for c in cases if c["limits"]["group"] == "rl" and gamma_of(c) == g]
        st = stats(sel)
        meet = sum(1 for c in sel if not c["diverged"] and c["mse"] <= TARGET[g]
                   and c["max_abs_u"] <= U_MAX and (c["max_abs_u_after_1s"] or 0) < LATE_TORQUE)
        L.append(f"| RNN-DSC, real-loop law (defaults) | {g} | {st['n']} | {st['stable']} of {st['n']} | {fmt(st['median'])} | "
                 f"{fmt(st['worst'])} | {fmt(st['worst'] / f0 if st['worst'] else None)} | <= {TARGET[g]:g} | "
                 f"{meet} of {st['n']} | {fmt(st['peak'], 4)} | {fmt(st['late'])} |")
    for which, label in (("default", "composite, FMU defaults (wn 10, K_v 20, no integrator)"),
                         ("tuned", "composite, tuned at the limit (wn 15, K_v 30, K_i 300, T_t 0.1)"),
                         ("tuned_ff", "composite, tuned, with the start plan's torque as feedforward "
                                      "(start_shaping, start_feedforward)")):
        c = next(c for c in cases if c["limits"]["group"] == f"composite_{which}" and c["limits"]["variant"] == "nominal")
        L.append(f"| {label} | - | 1 | {0 if c['diverged'] else 1} of 1 | {fmt(c['mse'])} | {fmt(c['mse'])} | "
                 f"{fmt(c['mse'] / f0 if c['mse'] else None)} | - | - | {fmt(c['max_abs_u'], 4)} | "
                 f"{fmt(c['max_abs_u_after_1s'])} |")
    L.append("")
    L.append(f"Robustness (plant changed, controller at its defaults; real-loop law: {len(meta['robust_seeds'])} "
             f"seeds per gamma; composite: one run). Worst MSE, its ratio to the floor, and to the changed plant's "
             f"own floor (its best possible MSE under the same limit; for the load step: a controller that reacts "
             f"at the step, {fl['load_reacting']['extra_mse']:.2g} above the nominal floor; one that anticipates it "
             f"loses only {fl['load_anticipated']['extra_mse']:.1g}):")
    L.append("")
    L.append("| plant | own floor | RL gamma 0.25: worst (ratio, own) | RL gamma 0.2: worst (ratio, own) | RL stable "
             "| RL max abs(u): peak / after 1 s / after 6 s [N.m] | composite defaults: MSE (ratio) | composite tuned: MSE (ratio) "
             "| composite tuned + plan torque: MSE (ratio, own) |")
    L.append("|---|---|---|---|---|---|---|---|---|")
    for label, _, _ in VARIANTS:
        own = fl["own"][label]
        row = [label, f"{own:.3g}"]
        stable, n, peak, late, last = 0, 0, 0.0, 0.0, 0.0
        for g in GAMMAS:
            grp = "rl" if label == "nominal" else "rl_robust"
            sel = [c for c in cases if c["limits"]["group"] == grp and c["limits"]["variant"] == label
                   and gamma_of(c) == g]
            if label == "nominal":
                sel = sel[:len(meta["robust_seeds"])]
            st = stats(sel)
            stable += st["stable"]
            n += st["n"]
            peak = max(peak, st["peak"])
            late = max(late, st["late"])
            last = max(last, st["last"])
            w = st["worst"]
            row.append(f"{fmt(w)} ({fmt(w / f0 if w else None)}x, {fmt(w / own if w else None)}x)")
        row.append(f"{stable} of {n}")
        row.append(f"{fmt(peak, 4)} / {fmt(late)} / {fmt(last)}")
        for which in ("default", "tuned"):
            c = next(c for c in cases if c["limits"]["group"] == f"composite_{which}" and c["limits"]["variant"] == label)
            row.append(f"{fmt(c['mse'])} ({fmt(c['mse'] / f0 if c['mse'] else None)}x)" + (" diverged" if c["diverged"] else ""))
        c = next(c for c in cases if c["limits"]["group"] == "composite_tuned_ff" and c["limits"]["variant"] == label)
        row.append(f"{fmt(c['mse'])} ({fmt(c['mse'] / f0 if c['mse'] else None)}x, "
                   f"{fmt(c['mse'] / own if c['mse'] else None)}x)" + (" diverged" if c["diverged"] else ""))
        L.append("| " + " | ".join(row) + " |")
    L.append("")
    L.append("Ablations (nominal plant, u_max = 50 N.m):")
    L.append("")
    L.append("| configuration | gamma | seeds | stable | MSE worst | worst / floor | peak abs(u) | max abs(u) after 1 s |")
    L.append("|---|---|---|---|---|---|---|---|")
    groups = []
    for c in cases:
        gname = c["limits"]["group"]
        if gname.startswith("ablation") and gname not in groups:
            groups.append(gname)
    for gname in groups:
        sel_all = [c for c in cases if c["limits"]["group"] == gname]
        gams = sorted({gamma_of(c) for c in sel_all}, key=lambda x: -(x or 0))
        for g in gams:
            sel = [c for c in sel_all if gamma_of(c) == g]
            ok = [c for c in sel if not c["diverged"]]
            worst = max(c["mse"] for c in ok) if len(ok) == len(sel) else None
            mses = [c["mse"] for c in ok]
            wtxt = fmt(worst) if worst is not None else (f"{len(sel) - len(ok)} diverged" + (f"; others up to {fmt(max(mses))}" if mses else ""))
            L.append(f"| {sel[0]['limits']['variant']} | {fmt(g)} | {len(sel)} | {len(ok)} of {len(sel)} | {wtxt} | "
                     f"{fmt(worst / f0 if worst else None)} | {fmt(max(c['max_abs_u'] for c in sel), 4)} | "
                     f"{fmt(max((c['max_abs_u_after_1s'] or 0) for c in sel))} |")
    L.append("")
    L.append("Figures (seed 0): `docs/figures/limit_rl_gamma0.2_seed0.png` (q, q_d and u over the first second, "
             "e over 10 s), `docs/figures/limit_composite_tuned_nominal.png` (the tuned composite).")
    L.append("")
    L.append("Two joints (`RnnDscController2.fmu` on `FlexJointPlant2.fmu`, u_max[1] = u_max[2] = 50 N.m, "
             "q_d = 0.5 sin 2t, 0.5 sin(2t + 1)):")
    L.append("")
    L.append("| law | gamma | diverged | MSE (both joints) | peak abs(u) [N.m] | max abs(u) after 1 s [N.m] |")
    L.append("|---|---|---|---|---|---|")
    for grp, label in (("two_link_rl", "real-loop law (archive defaults: the planned start)"),
                       ("two_link_rl_unshaped", "real-loop law with start_shaping = false"),
                       ("two_link_paper", "paper's law (law = 2), clipped")):
        for c in [c for c in cases if c["limits"]["group"] == grp]:
            L.append(f"| {label} | {gamma_of(c)} | {'yes' if c['diverged'] else 'no'} | {fmt(c['mse'])} | "
                     f"{fmt(c['max_abs_u'], 4)} | {fmt(c['max_abs_u_after_1s'])} |")
    reproduce_docs.block(BEGIN, END, "\n".join(L))


def main():
    args = report_arguments("3 seeds / 1 robustness seed (not for the report)").parse_args()
    reproduce_docs.update = args.update_docs and not (args.quick or args.no_report)
    os.makedirs(OUT, exist_ok=True)
    path = os.path.join(OUT, "results.json")
    data = json.load(open(path)) if os.path.exists(path) else {"cases": [], "meta": {}}
    cases = [c for c in data["cases"] if not c["name"].startswith("limit_")]
    data["meta"]["limits"] = run(cases, quick=args.quick, report=not (args.quick or args.no_report))
    data["cases"] = cases
    with open(path, "w") as f:
        json.dump(data, f, indent=1)
    if not (args.quick or args.no_report):
        print(reproduce_docs.summary())
    print(f"wrote {path} ({len(cases)} cases)")


if __name__ == "__main__":
    main()
