"""The section "In a real loop" of docs/reproduction.md.

The archives of target/fmu/ with JointSensors.fmu between plant and controller,
through the native runner's SSP mode in the contract's order (the same FMI calls
in the same order as python/flexjoint_fmu/realloop.py over cosim.py, so the same
numbers, at a tenth of the time; flexjoint_fmu.systems builds the sensors loop of
each controller and plant from the shipped FlexJointLoopSensors.ssp); the sensors' defaults are
the acceptance's: 2^18 counts/rev on q, qf, white noise 1e-5 rad and
1e-2 rad/s; delay_samples 0 or 1), on the validation set
of docs/realloop-study.md, "The declared sets" (sensor seeds 2000.., weight seeds 0..; the sensors'
t_meas wired to the controller's): the RNN-DSC with its defaults (the
real-loop law, the singular-perturbation RNN-DSC, u_max[1] = 50; only sp.gamma
and seed set), the composite's defaults and the tuned
composite (wn 15, K_v 30, K_i 300, T_t 0.1), each with measured and with
estimated velocities (velocity_estimation = true). Writes
target/repro/realloop.json, the figures and the REALLOOP block through
python/reproduction/reproduce_docs.py (docs/ only with --update-docs). Then the rows measured in the
same loop on plants the controllers are not told about (K x0.7 with m x1.4, a 0.5 kg
payload, Coulomb friction 1 N m: FlexJointPlant.fmu's parameters, against each plant's own
floor), 60 s runs (MSE over 10-20 s against 50-60 s) and the two-link RNN-DSC on
FlexJointPlant2.fmu behind JointSensors2.fmu against its noiseless 1e-4 s run.

    python python/reproduction/reproduce_realloop.py [--seeds 20] [--update-docs]
"""

from __future__ import annotations

import json
import os
import time

import numpy as np

import reproduce_docs
import tune_composite2
from flexjoint_fmu import map_parallel
from flexjoint_fmu.realloop import loop, ripple
from flexjoint_fmu.systems import native, sensors_loop

from flexjoint_fmu.paths import FMU, OUT
BEGIN, END = "<!-- BEGIN REALLOOP GENERATED -->", "<!-- END REALLOOP GENERATED -->"
# python/flexjoint_fmu/floor.py: nominal plant, u_max = 50, pieces of 1 ms (h = 1e-4, 1e-3) / 2 ms (2e-3).
FLOOR = {1e-4: 7.0836e-5, 1e-3: 7.0836e-5, 2e-3: 7.0842e-5}
T_END = 10.0
# A loop counts as lost past |e| = 10 rad; the controllers' own loss check (e_max) and
# the plants' bounds discard a run long before that.
E_LIMIT = 10.0
LIMIT = {"u_max[1]": 50.0}
TUNED = {**LIMIT, "omega_n[1]": 15.0, "K_v[1]": 30.0, "K_i[1]": 300.0, "T_t[1]": 0.1}
# The RnnDsc archive's defaults: the real-loop law (the singular-perturbation RNN-DSC) with
# u_max[1] = 50; a row sets sp.gamma (and the seed).
SP: dict = {}
EST = {"velocity_estimation": True}
CONTROLLERS = [
    ("RNN-DSC (SP, default) gamma 0.25", "RnnDscController", {**SP, "sp.gamma": 0.25}, True),
    ("RNN-DSC (SP, default) gamma 0.2", "RnnDscController", {**SP, "sp.gamma": 0.2}, True),
    ("RNN-DSC (SP, default) gamma 0.2, estimated velocities", "RnnDscController",
     {**SP, "sp.gamma": 0.2, **EST}, True),
    ("composite", "CompositeController", LIMIT, False),
    ("composite, estimated velocities", "CompositeController", {**LIMIT, **EST}, False),
    ("tuned composite", "CompositeController", TUNED, False),
    ("tuned composite, estimated velocities", "CompositeController", {**TUNED, **EST}, False),
]
LOOPS = [(1e-4, 0), (1e-3, 0), (1e-3, 1), (2e-3, 0)]
# The composite with the RNN-DSC's start plan (start_shaping) and that plan's torque as its
# feedforward during the start (start_feedforward): one more row in each table above.
PLAN_FF = {"start_shaping": True, "start_feedforward": True}
FEEDFORWARD = [("tuned composite + start plan torque, estimated velocities", "CompositeController",
                {**TUNED, **EST, **PLAN_FF}, False)]
# The validation set's second reference, q_d = 0.6 sin(1.3 t) + 0.4 sin(3.1 t) (the built-in
# reference's second sine). Floor: python -m flexjoint_fmu.floor --reference two-sines --piece 1e-3 --horizon 0.5
# (7.2512e-5 with --h 1e-4 and with --h 1e-3).
TWO_SINES = {"ref_amplitude[1]": 0.6, "ref_omega[1]": 1.3, "ref_amplitude2[1]": 0.4, "ref_omega2[1]": 3.1}
FLOOR_TWO_SINES = 7.2512e-5
TWO_SINE_CONTROLLERS = [
    ("RNN-DSC (SP, default) gamma 0.25", "RnnDscController", {**SP, "sp.gamma": 0.25, **TWO_SINES}, True),
    ("RNN-DSC (SP, default) gamma 0.2", "RnnDscController", {**SP, "sp.gamma": 0.2, **TWO_SINES}, True),
    ("composite", "CompositeController", {**LIMIT, **TWO_SINES}, False),
    ("tuned composite", "CompositeController", {**TUNED, **TWO_SINES}, False),
    ("tuned composite, estimated velocities", "CompositeController", {**TUNED, **EST, **TWO_SINES}, False),
    ("tuned composite + start plan torque, estimated velocities", "CompositeController",
     {**TUNED, **EST, **PLAN_FF, **TWO_SINES}, False),
]
# (h, delay, seeds, rows): 20 seeds at 1 kHz; at the acceptance's 1e-4 s the RNN-DSCs only, 5 seeds.
TWO_SINE_LOOPS = [(1e-3, 0, 20, TWO_SINE_CONTROLLERS), (1e-4, 0, 5, TWO_SINE_CONTROLLERS[:2])]

# Plants the controllers are not told about (validation set, docs/realloop-study.md, "The declared sets"), as
# FlexJointPlant.fmu parameters; the harness's PlantSpec::single gives the same plants
# (studies/src/bin/realloop.rs): K x0.7 with m x1.4 scales K, m and the inertia I about the
# centre of mass; the 0.5 kg payload is a point mass at the link tip, where the centre of mass
# already is (l = lc = 0.1), so only m changes; Coulomb friction Fc = 1 N m (smoothed).
CHANGED_PLANTS = [("K x0.7 with m x1.4", {"K[1]": 70.0, "m[1]": 1.4, "I[1]": 0.126}),
                  ("payload 0.5 kg at the link tip", {"m[1]": 1.5}),
                  ("Coulomb friction Fc = 1 N m", {"Fc[1]": 1.0})]
# Every row of the tables above, the same configurations.
REAL_CONTROLLERS = CONTROLLERS + FEEDFORWARD
ACCEPT_OWN = 3.0  # changed plants: MSE within 3x the plant's own floor
# 60 s at h = 1e-3 with noise: the RNN-DSC and the composites, MSE per 10 s window.
LONG_T_END, LONG_SEEDS = 60.0, 20
LONG_CONTROLLERS = [c for c in REAL_CONTROLLERS if c[0] in (
    "RNN-DSC (SP, default) gamma 0.25", "RNN-DSC (SP, default) gamma 0.2", "composite", "tuned composite",
    "tuned composite + start plan torque, estimated velocities")]
WINDOWS = [(10.0, 20.0), (50.0, 60.0)]
# Two links: RnnDscController2 with its defaults (the real-loop law, both u_max = 50) on
# FlexJointPlant2.fmu behind JointSensors2.fmu at 1e-3 s, against its own 1e-4 s noiseless
# run (exact measurements, no sensors FMU); beside it CompositeController2 (the two-link
# composite, defaults derived from robots/two-link.toml) with its defaults and tuned: the
# best point of python/reproduction/tune_composite2.py's grid on its own tuning set (sensor seeds
# 3000..3002; best of 96): joint 1 omega_n x1.5, K_v x2; joint 2 omega_n x1, K_v x0.5; no
# integrator.
TWO_LINK_LIMIT = tune_composite2.LIMIT
TWO_LINK_TUNED_POINT = (1.5, 2.0, 1.0, 0.5, 0.0)


def two_link_controllers():
    """The two-link rows' controllers: (label, archive, parameters, seeded). The tuned
    composite's gains scale the archive's defaults (read from target/fmu/) at the grid point."""
    tuned = tune_composite2.setting(tune_composite2.defaults(), *TWO_LINK_TUNED_POINT)
    return [(f"RNN-DSC (SP, default) gamma {g}", "RnnDscController2",
             {**TWO_LINK_LIMIT, "sp.gamma": g}, True) for g in (0.25, 0.2)] + [
        ("composite", "CompositeController2", TWO_LINK_LIMIT, False),
        ("tuned composite", "CompositeController2", tuned, False)]


ACCEPT_TWO_LINK = 2.0  # MSE within 2x the 1e-4 s noiseless value
# The noiseless runs do not depend on the weight seed (the network does not adapt for n >= 2):
# two seeds show it (the table reports their spread).
TWO_LINK_EXACT_SEEDS = 2


_SYSTEMS: dict = {}


def system(fmu: str, plant: str, sensors: str | None):
    """The native runner's system of a controller on a plant, behind `sensors` (an SSP
    built once per run of this script) or reading the plant exactly (the archive pair)."""
    if sensors is None:
        return (os.path.join(FMU, f"{fmu}.fmu"), os.path.join(FMU, f"{plant}.fmu"))
    key = (fmu, plant, sensors)
    if key not in _SYSTEMS:
        import tempfile
        n = 2 if plant.endswith("2") else 1
        _SYSTEMS[key] = sensors_loop(fmu, plant, sensors, n, tempfile.mkdtemp(prefix="realloop-"))
    return _SYSTEMS[key]


def native_loop(ssp, params, h, t_end, sensor_seed, delay=0, plant_parameters=None) -> dict:
    """One closed loop through the native runner (Gauss-Seidel, |e| > E_LIMIT lost), its
    series recorded: run_closed_loop's dict with u and e as arrays of n columns."""
    sets = {f"controller.{k}": v for k, v in params.items()}
    sets.update({f"plant.{k}": v for k, v in (plant_parameters or {}).items()})
    if not isinstance(ssp, tuple):
        sets.update({"sensors.seed": sensor_seed, "sensors.delay_samples": delay})
    r = native(ssp, h, t_end=t_end, sets=sets, series=True, e_limit=E_LIMIT)
    if "error" in r:
        raise RuntimeError(r["error"])
    col = r.pop("series")
    n = r["n"]
    r["u"] = np.stack([col[f"u[{i}]"] for i in range(1, n + 1)], axis=1)
    r["e"] = np.stack([col[f"e[{i}]"] for i in range(1, n + 1)], axis=1)
    return r


def worst_ripple(r: dict, h: float) -> float:
    return max(ripple(r["u"][:, i], h) for i in range(r["n"]))


def run_one(ssp, params, h, delay, s):
    """One closed loop of a row (sensor seed 2000 + s); its summary and its wall time."""
    t0 = time.perf_counter()
    r = native_loop(ssp, params, h, T_END, 2000 + s, delay=delay)
    div = r["diverged_at"] if r["diverged"] else None
    return {
        "seed": s, "diverged_at": div, "message": r["message"],
        "mse": None if div is not None else r["mse"],
        "max_abs_u": r["max_abs_u"],
        "max_abs_u_after_1s": None if div is not None else r["max_abs_u_after_1s"],
        "ripple": None if div is not None else ripple(r["u"][:, 0], h),
    }, time.perf_counter() - t0


def run_rows(specs):
    """Rows of (label, name, params, seeded, h, delay, seeds), every closed loop in a
    process pool of one worker per core (each loop is independent and deterministic)."""
    jobs = [(k, s) for k, (_, _, _, _, _, _, seeds) in enumerate(specs) for s in range(seeds)]

    def args(k, s):
        _, name, params, seeded, h, delay, _ = specs[k]
        return system(name, "FlexJointPlant", "JointSensors"), {**params, "seed": s} if seeded else params, h, \
            delay, s

    done = dict(zip(jobs, map_parallel(run_one, [args(k, s) for k, s in jobs])))
    rows = []
    for k, (label, name, params, _, h, delay, seeds) in enumerate(specs):
        runs = [done[(k, s)] for s in range(seeds)]
        rows.append({"label": label, "fmu": name, "parameters": params, "h": h, "delay": delay,
                     "runs": [r for r, _ in runs],
                     "floor": FLOOR_TWO_SINES if "ref_amplitude2[1]" in params else FLOOR[h],
                     "wall_s": sum(w for _, w in runs)})
    return rows


def summary(row):
    runs = row["runs"]
    div = [r for r in runs if r["diverged_at"] is not None]
    ok = [r for r in runs if r["diverged_at"] is None]
    floor = row["floor"]
    cells = [row["label"]]
    if ok:
        worst = max(r["mse"] for r in ok)
        cells += [f"{worst:.3e} ({worst / floor:.2f}x)",
                  f"{max(r['max_abs_u_after_1s'] for r in ok):.1f}",
                  f"{max(r['ripple'] for r in ok):.3f}"]
    else:
        cells += ["-", "-", "-"]
    cells.append(f"{len(div)}/{len(runs)}" + (f" (first at {min(r['diverged_at'] for r in div):.2f} s)"
                                              if div else ""))
    return "| " + " | ".join(cells) + " |"


def two_sine_tables(two):
    """The tables of the second reference (TWO_SINE_LOOPS)."""
    lines = [f"The validation set's second reference, q_d = 0.6 sin(1.3 t) + 0.4 sin(3.1 t) (`ref_amplitude2[1] = 0.4`, "
             f"`ref_omega2[1] = 3.1`; the start plan joins it), same sensors; floor {FLOOR_TWO_SINES:.4e} "
             f"(python -m flexjoint_fmu.floor --reference two-sines).", ""]
    for h, d, n, _ in TWO_SINE_LOOPS:
        sel = [r for r in two if r["h"] == h and r["delay"] == d]
        seeds = len(sel[0]["runs"]) if sel else n
        lines += [f"**Two sines, h = {h:g} s, delay {d} sample{'s' if d != 1 else ''}, {seeds} seeds**", "",
                  "| controller | MSE worst | max \\|u\\| after 1 s | ripple (N m) | diverged |",
                  "|---|---|---|---|---|"]
        lines += [summary(r) for r in sel]
        lines.append("")
    return lines


def run_case(case, s):
    """One closed loop of a case (a dict: fmu, params, seeded, h, t_end, plant,
    plant_parameters, sensors or None for exact measurements, windows, ssp the system);
    sensor seed 2000 + s, weight seed s. Its summary (u and e over every joint) and its
    wall time."""
    t0 = time.perf_counter()
    p = {**case["params"], "seed": s} if case["seeded"] else case["params"]
    h = case["h"]
    r = native_loop(case["ssp"], p, h, case["t_end"], 2000 + s, plant_parameters=case["plant_parameters"])
    div = r["diverged_at"] if r["diverged"] else None
    out = {"seed": s, "diverged_at": div, "message": r["message"],
           "mse": None if div is not None else r["mse"], "max_abs_u": r["max_abs_u"],
           "max_abs_u_after_1s": None if div is not None else r["max_abs_u_after_1s"],
           "ripple": None if div is not None else worst_ripple(r, h),
           "windows": []}
    for a, b in case["windows"]:
        k0, k1 = int(round(a / h)), int(round(b / h))
        full = div is None and len(r["e"]) >= k1
        out["windows"].append({"from": a, "to": b,
                               "mse": float(np.mean(r["e"][k0:k1] ** 2)) if full else None,
                               "max_abs_u": float(np.max(np.abs(r["u"][k0:k1]))) if full else None})
    return out, time.perf_counter() - t0


def run_cases(cases):
    """Every seed of every case in a process pool (one worker per core); the rows in the
    layout of run_rows, with the case's keys."""
    for c in cases:
        c["ssp"] = system(c["fmu"], c["plant"], c["sensors"])
    jobs = [(k, s) for k, c in enumerate(cases) for s in range(c["seeds"])]
    done = dict(zip(jobs, map_parallel(run_case, [(cases[k], s) for k, s in jobs])))
    rows = []
    for k, c in enumerate(cases):
        runs = [done[(k, s)] for s in range(c["seeds"])]
        rows.append({**c, "parameters": c["params"], "runs": [r for r, _ in runs],
                     "wall_s": sum(w for _, w in runs)})
    return rows


def own_floors():
    """Each changed plant's own floor (python/flexjoint_fmu/floor.py: nominal linearised model with the
    plant's K, inertia about the joint I + m lc^2 and Mgl = m g lc; u_max 50, pieces of 1 ms,
    first 0.5 s, samples every 1e-3 s as the loop's). Coulomb friction is not in the linear
    model: its row uses the nominal floor, a lower bound (friction only adds work)."""
    from flexjoint_fmu import floor as fl
    out = {}
    for label, pp in CHANGED_PLANTS:
        m, lc, i_c = pp.get("m[1]", 1.0), 0.1, pp.get("I[1]", 0.09)
        p = {"K": pp.get("K[1]", 100.0), "I": i_c + m * lc ** 2, "Mgl": m * 9.8 * lc}
        out[label] = fl.floor(50.0, p, h=1e-3, piece=1e-3, horizon=0.5, check=False)["mse"]
    return out


def case(row, h, t_end, seeds, plant="FlexJointPlant", plant_parameters=None, sensors="JointSensors",
         windows=(), floor=None, **extra):
    label, name, params, seeded = row
    return {"label": label, "fmu": name, "params": params, "seeded": seeded, "h": h, "delay": 0,
            "t_end": t_end, "seeds": seeds, "plant": plant, "plant_parameters": plant_parameters or {},
            "sensors": sensors, "windows": list(windows), "floor": floor, **extra}


def real_cases(seeds, long_seeds):
    """The changed plants, the 60 s runs and the two links, as cases for run_cases."""
    floors = own_floors()
    cases = [case(c, 1e-3, T_END, seeds, plant_parameters=pp, floor=floors[label], table="changed",
                  plant_label=label) for label, pp in CHANGED_PLANTS for c in REAL_CONTROLLERS]
    cases += [case(c, 1e-3, LONG_T_END, long_seeds, windows=WINDOWS, floor=FLOOR[1e-3], table="long")
              for c in LONG_CONTROLLERS]
    two_link = two_link_controllers()
    cases += [case(c, 1e-3, T_END, seeds, plant="FlexJointPlant2", sensors="JointSensors2", table="two-link")
              for c in two_link]
    cases += [case(c, 1e-4, T_END, min(TWO_LINK_EXACT_SEEDS, seeds), plant="FlexJointPlant2", sensors=None,
                   table="two-link-exact")
              for c in two_link]
    return cases


def worst(runs, key="mse"):
    ok = [r[key] for r in runs if r["diverged_at"] is None]
    return max(ok) if ok else None


def changed_plant_tables(rows):
    """One table per changed plant; the acceptance on the RNN-DSC rows (measured velocities)."""
    lines = [f"Plants changed and not told to the controllers (FlexJointPlant.fmu's parameters; the controllers "
             f"keep their nominal model), h = 1e-3 s, same sensors, {len(rows[0]['runs'])} seeds, "
             f"MSE x the changed plant's own floor (python/flexjoint_fmu/floor.py on its linearised model; Coulomb: the "
             f"nominal floor, a lower bound). Acceptance: the RNN-DSC within {ACCEPT_OWN:g}x.", ""]
    for label, pp in CHANGED_PLANTS:
        sel = [r for r in rows if r["plant_label"] == label]
        setting = ", ".join(f"`{k} = {v:g}`" for k, v in pp.items())
        rnn = [r for r in sel if r["fmu"] == "RnnDscController" and "estimated" not in r["label"]]
        ok = all(not any(x["diverged_at"] is not None for x in r["runs"])
                 and worst(r["runs"]) <= ACCEPT_OWN * r["floor"] for r in rnn)
        lines += [f"**{label} ({setting}), own floor {sel[0]['floor']:.4e}: acceptance "
                  f"{'met' if ok else 'NOT met'}**", "",
                  "| controller | MSE worst (x own floor) | max \\|u\\| after 1 s | ripple (N m) | diverged |",
                  "|---|---|---|---|---|"]
        lines += [summary(r) for r in sel]
        lines.append("")
    return lines


def long_run_table(rows):
    """MSE over 10-20 s and 50-60 s of the 60 s runs, per seed and mean; max |u| over 50-60 s."""
    seeds = len(rows[0]["runs"])
    lines = [f"60 s at h = 1e-3 s, nominal plant, same sensors, {seeds} seed{'s' if seeds != 1 else ''} (sensor "
             f"seeds 2000.., weight seeds 0..): MSE over 10-20 s and 50-60 s, the mean and the worst over the "
             f"seeds, the seeds whose 50-60 s MSE is above their 10-20 s MSE (and the largest such ratio), "
             f"max \\|u\\| over 50-60 s worst over the seeds. The FMUs do not expose the network's weights "
             f"(outputs u, q_d, e, q_cmd only): bounded adaptation is read off the late torque and error. "
             f"Acceptance (the RNN-DSC): no divergence, and over 50-60 s the mean and the worst MSE no higher "
             f"than over 10-20 s.", "",
             "| controller | MSE 10-20 s mean / worst | MSE 50-60 s mean / worst | late / early (mean) | "
             "seeds late > early (max ratio) | max \\|u\\| 50-60 s | diverged | acceptance |",
             "|---|---|---|---|---|---|---|---|"]
    for r in rows:
        runs = r["runs"]
        div = [x for x in runs if x["diverged_at"] is not None]
        ok = [x for x in runs if x["diverged_at"] is None]
        if not ok:
            lines.append(f"| {r['label']} | - | - | - | - | - | {len(div)}/{len(runs)} | NOT met |")
            continue
        early = np.array([x["windows"][0]["mse"] for x in ok])
        late = np.array([x["windows"][1]["mse"] for x in ok])
        ratio = late / early
        up = int(np.sum(ratio > 1.0))
        met = not div and late.mean() <= early.mean() and late.max() <= early.max()
        verdict = ("met" if met else "NOT met") if r["fmu"] == "RnnDscController" else "-"
        lines.append(f"| {r['label']} | {early.mean():.3e} / {early.max():.3e} | {late.mean():.3e} / "
                     f"{late.max():.3e} | {late.mean() / early.mean():.3f} | {up}/{len(ok)}"
                     + (f" ({ratio.max():.2f})" if up else "")
                     + f" | {max(x['windows'][1]['max_abs_u'] for x in ok):.1f} | {len(div)}/{len(runs)} | "
                     f"{verdict} |")
    lines.append("")
    return lines


def two_link_table(noisy, exact):
    """The two-link rows: the 1e-3 s noisy MSE against the 1e-4 s noiseless MSE (the lowest
    over its seeds)."""
    composite = next(r for r in noisy if r["label"] == "composite")
    ripple_ref = worst(composite["runs"], "ripple")
    lines = [f"Two links (`u_max[1] = u_max[2] = 50`): RnnDscController2 (its defaults: the real-loop law) and "
             f"CompositeController2 (defaults, and tuned by python/reproduction/tune_composite2.py on sensor seeds "
             f"3000..3002), FlexJointPlant2.fmu, JointSensors2.fmu (defaults) at h = 1e-3 s, "
             f"{len(noisy[0]['runs'])} seeds, against the same controller at h = 1e-4 s with exact measurements "
             f"(no sensors FMU; weight seeds 0..{len(exact[0]['runs']) - 1}: min - max). Acceptance (the "
             f"RNN-DSC): no divergence, the noisy MSE within {ACCEPT_TWO_LINK:g}x the noiseless one, and the "
             f"ripple within 2x the default composite's ({ripple_ref:.3f} N m).", "",
             "| controller | 1e-4 s noiseless MSE | 1e-3 s noisy MSE worst | noisy worst / noiseless | "
             "max \\|u\\| after 1 s | ripple (N m) | diverged | acceptance |",
             "|---|---|---|---|---|---|---|---|"]
    for r, x in zip(noisy, exact):
        rnn = r["fmu"] == "RnnDscController2"
        div = sum(1 for q in r["runs"] + x["runs"] if q["diverged_at"] is not None)
        if div:
            lines.append(f"| {r['label']} | - | - | - | - | - | {div}/{len(r['runs']) + len(x['runs'])} | "
                         f"{'NOT met' if rnn else '-'} |")
            continue
        ref = [q["mse"] for q in x["runs"]]
        ratio = worst(r["runs"]) / min(ref)
        met = ratio <= ACCEPT_TWO_LINK and worst(r["runs"], "ripple") <= 2.0 * ripple_ref
        lines.append(f"| {r['label']} | {min(ref):.4e} - {max(ref):.4e} | {worst(r['runs']):.3e} | {ratio:.2f} | "
                     f"{worst(r['runs'], 'max_abs_u_after_1s'):.1f} | {worst(r['runs'], 'ripple'):.3f} | "
                     f"0/{len(r['runs'])} | {('met' if met else 'NOT met') if rnn else '-'} |")
    lines.append("")
    tracked = [r for r in noisy if worst(r["runs"]) is not None]
    rnn = [worst(r["runs"]) for r in tracked if r["fmu"] == "RnnDscController2"]
    best = min(tracked, key=lambda r: worst(r["runs"]), default=None)
    if best is not None and best["fmu"] != "RnnDscController2":
        lines += [f"On two links the {best['label']} tracks better than the RNN-DSC in this loop (worst noisy MSE "
                  f"{worst(best['runs']):.3e} against the RNN-DSC's best "
                  + (f"{min(rnn):.3e})." if rnn else "none: every RNN-DSC row diverged)."), ""]
    return lines


def real_tables(real):
    """The tables of real_cases: changed plants, 60 s, two links."""
    by = lambda t: [r for r in real if r["table"] == t]  # noqa: E731
    return (changed_plant_tables(by("changed")) + long_run_table(by("long"))
            + two_link_table(by("two-link"), by("two-link-exact")))


def figure(rows):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(3, 1, figsize=(9, 8), sharex=True)
    for ax, (label, name, params, seeded) in zip(axes, [CONTROLLERS[1], CONTROLLERS[3], CONTROLLERS[6]]):
        p = {**params, "seed": 0} if seeded else params
        r = loop(name, p, 1e-4, 3.0, seed=2000)
        u, t = r["u"][:, 0], r["t"]
        ax.plot(t, u, lw=0.5)
        ax.set_ylabel("u (N m)")
        ax.set_title(f"{label}, h = 1e-4 s, noisy sensors")
    axes[-1].set_xlabel("t (s)")
    fig.tight_layout()
    fig.savefig(os.path.join(OUT, "realloop_torque.png"), dpi=110)
    plt.close(fig)
    reproduce_docs.figure("realloop_torque.png")
    return "realloop_torque.png"


def main():
    reproduce_docs.main(run, seeds=20)


def run(seeds: int = 20) -> str:
    """Runs every row; returns the generated block (staged by reproduce_docs)."""
    os.makedirs(OUT, exist_ok=True)
    t0 = time.perf_counter()
    specs = [(*c, h, d, seeds) for h, d in LOOPS for c in CONTROLLERS + FEEDFORWARD]
    two_specs = [(*c, h, d, min(n, seeds)) for h, d, n, rs in TWO_SINE_LOOPS for c in rs]
    all_rows = run_rows(specs + two_specs)
    rows, two = all_rows[:len(specs)], all_rows[len(specs):]
    real = run_cases(real_cases(seeds, min(LONG_SEEDS, seeds)))
    fig = figure(rows)
    with open(os.path.join(OUT, "realloop.json"), "w") as f:
        json.dump({"rows": rows, "two_sines": two, "real_plants": real}, f, indent=1)
    lines = [
        "<!-- GENERATED by python/reproduction/reproduce_realloop.py: do not edit by hand -->", "",
        f"Through fmpy, JointSensors.fmu between plant and controller (its defaults: 2^18 counts/rev "
        f"on q, qf; white noise 1e-5 rad, 1e-2 rad/s), sin 2t, 10 s, {seeds} seeds (sensor seeds 2000.., weight seeds "
        f"0..; the validation set of docs/realloop-study.md, The declared sets). MSE against q_d worst over the seeds "
        f"(x the floor of python/flexjoint_fmu/floor.py), max |u| after 1 s, ripple = RMS over t >= 1 s of u minus "
        f"its centred 20 ms moving average, both worst over the seeds.", ""]
    for h, d in LOOPS:
        lines += [f"**h = {h:g} s, delay {d} sample{'s' if d != 1 else ''}**", "",
                  "| controller | MSE worst | max \\|u\\| after 1 s | ripple (N m) | diverged |",
                  "|---|---|---|---|---|"]
        lines += [summary(r) for r in rows if r["h"] == h and r["delay"] == d]
        lines.append("")
    lines += two_sine_tables(two)
    lines += real_tables(real)
    lines += [f"![torque under noise](figures/{fig})"]
    return reproduce_docs.stage_block(BEGIN, END, lines, "reproduce_realloop.py", t0,
                                      sum(len(r["runs"]) for r in rows + two + real))


if __name__ == "__main__":
    main()
