"""The real-loop acceptance of the default controllers, the ACCEPTANCE block
of docs/reproduction.md ("In a real loop").

Every run uses the archives' defaults; a case sets only the seeds and what it
is about. The tables of 20 seeds run through the native runner's SSP mode
(`flexjoint-cosim --ssp ... --orchestration gauss-seidel|jacobi`), the
dropout rows through fmpy (run_closed_loop's `measured` hook), the shipped
systems through fmpy's simulate_ssp, libcosim and the native runner.

1. Behind JointSensors (its defaults: 2^18 counts/rev, sigma 1e-5 rad and
   1e-2 rad/s; t_meas wired), single link, h = 1e-4, 1e-3, 2e-3, 5e-3, 1e-2 s,
   both orders, sensor seeds 2000.., weight seeds 0..: |u| <= 50 N.m at every
   sample; MSE over 0-10 s within 1.5x the floor (python -m flexjoint_fmu.floor
   at that step) at h <= 2e-3 s and 3x at 5e-3 and 1e-2 s; the Jacobi run's MSE
   over 1-10 s within 1.5x the Gauss-Seidel run's of the same seeds; ripple
   (RMS of u minus its 20 ms moving average after 1 s) <= 0.5 N.m. The same
   for RnnDscController2 on FlexJointPlant2 behind JointSensors2 against its
   own noiseless h = 1e-4 s Gauss-Seidel run (within 2x), no divergence.
2. Sensor dropouts (NaN) on the controller's q or dq input at 5 s: one sample
   and five in a row, the run continues and its MSE stays within 1.1x the
   clean run's; 20 in a row: fmi2Discard naming the count.
3. h = 0.05 s on every controller archive with its plant: tracks, or is
   refused at the first step; never |q - q_d| > 1 rad without fmi2Discard.
4. Every shipped .ssp with its defaults: fmpy's simulate_ssp at 1e-3 s and at
   its default step, libcosim at 1e-3 s and the native runner at 1e-3 s track
   (|u| <= u_max) with MSEs within 10 % of each other; the arm's and every
   robot file's _Loop.ssp through simulate_ssp within 2x the native runner's.
5. Plants the controllers are not told about (the validation rows of the
   in-process study, studies/src/bin/realloop.rs; nothing is tuned on them),
   h = 1e-3 s, both orders, MSE over 5-20 s: the default RNN-DSC, the same law
   with its network off (sp.Gamma = 0), and the composite given the start
   plan's torque and estimated velocities (start_shaping, start_feedforward,
   velocity_estimation, u_max = 50) in its own timing and sampled.

    python python/reproduction/reproduce_acceptance.py [--seeds 20] [--update-docs]
"""

from __future__ import annotations

import glob
import json
import math
import os
import tempfile
import time

import numpy as np

import reproduce_docs
from flexjoint_fmu import map_parallel, run_closed_loop
from flexjoint_fmu import floor as fl
from flexjoint_fmu.paths import FMU, OUT
from flexjoint_fmu.realloop import ripple
from flexjoint_fmu.systems import SSP_DIR, controller_plant_pairs, native, sensors_loop

BEGIN, END = "<!-- BEGIN ACCEPTANCE GENERATED -->", "<!-- END ACCEPTANCE GENERATED -->"
STEPS = (1e-4, 1e-3, 2e-3, 5e-3, 1e-2)
ORDERS = ("gauss-seidel", "jacobi")
U_MAX = 50.0
T_END = 10.0
RIPPLE_MAX = 0.5
JACOBI_MAX = 1.5        # Jacobi MSE over 1-10 s against Gauss-Seidel's
TWO_LINK_MAX = 2.0      # two links: against the own noiseless 1e-4 s run
DROPOUT_MAX = 1.1       # a dropout's MSE against the clean run's
H_DROPOUT = 1e-3
COARSE = 0.05           # the step outside every law's domain but the composite's
LOST = 1.0              # rad: |q - q_d| beyond this must come with fmi2Discard
SSP_SPREAD = 1.10       # the masters' MSEs at 1e-3 s within 10 % of each other
SSP_FMPY_MAX = 2.0      # the arms' _Loop.ssp through simulate_ssp against the native runner
PLANT_T_END, STEADY = 20.0, (5.0, 20.0)


def floor_ratio_max(h: float) -> float:
    """The acceptance's bound on MSE / floor at step h."""
    return 1.5 if h <= 2e-3 + 1e-12 else 3.0


def floor_at(h: float) -> float:
    """The floor of the nominal single link under |u| <= 50 at step h: inputs held
    1 ms (or h, when longer) over the first 0.5 s, samples every h (every 1 ms at
    1e-4 s, which gives the same floor to 1e-9 relative)."""
    piece = max(1e-3, h)
    return fl.floor(U_MAX, h=max(h, 1e-3), piece=piece, horizon=0.5, check=False)["mse"]


def window_mse(r: dict, a: float, b: float) -> float | None:
    """MSE over the joints of the recorded samples with a <= t < b."""
    s = r.get("series")
    if s is None or r.get("discarded"):
        return None
    t = s["t"]
    sel = (t >= a - 1e-12) & (t < b - 1e-12)
    es = [s[k][sel] for k in s if k.startswith("e[")]
    return float(np.mean(np.concatenate(es) ** 2))


def worst_ripple(r: dict, h: float) -> float | None:
    s = r.get("series")
    if s is None or r.get("discarded"):
        return None
    return max(ripple(s[k], h) for k in s if k.startswith("u["))


def summary(r: dict, h: float, windows=((1.0, T_END),)) -> dict:
    """The numbers of a native run that the tables need (the series dropped)."""
    out = {k: r.get(k) for k in ("mse", "max_abs_u", "max_abs_e", "discarded", "diverged", "diverged_at",
                                 "message", "error")}
    out["windows"] = [window_mse(r, a, b) for a, b in windows]
    out["ripple"] = worst_ripple(r, h)
    return out


# --- 1. behind the sensors, every step, both orders ---------------------------------------

def sensors_run(ssp: str, h: float, order: str, s: int) -> dict:
    r = native(ssp, h, sets={"sensors.seed": 2000 + s, "controller.seed": s}, order=order, series=True)
    return summary(r, h)


def exact_run(ssp: str, h: float, s: int) -> dict:
    return summary(native(ssp, h, sets={"controller.seed": s}, series=True), h)


def part_steps(seeds: int, tmp: str) -> dict:
    one = os.path.join(SSP_DIR, "FlexJointLoopSensors.ssp")
    two = sensors_loop("RnnDscController2", "FlexJointPlant2", "JointSensors2", 2, tmp)
    jobs = [(ssp, h, o, s) for ssp in (one, two) for h in STEPS for o in ORDERS for s in range(seeds)]
    done = dict(zip(jobs, map_parallel(sensors_run, jobs)))
    exact2 = map_parallel(exact_run, [(os.path.join(SSP_DIR, "FlexJointLoop2.ssp"), 1e-4, s)
                                      for s in range(seeds)])
    floors = dict(zip(STEPS, map_parallel(floor_at, [(h,) for h in STEPS])))
    out = {"floors": {repr(h): f for h, f in floors.items()}, "one": {}, "two": {},
           "two_exact": exact2}
    for key, ssp in (("one", one), ("two", two)):
        for h in STEPS:
            for o in ORDERS:
                out[key][f"{h!r} {o}"] = [done[(ssp, h, o, s)] for s in range(seeds)]
    return out


def steps_tables(res: dict) -> list[str]:
    seeds = len(res["one"][f"{STEPS[0]!r} gauss-seidel"])
    L = [f"**Behind the sensors, the defaults** (only `seed` set; {seeds} seeds: sensor seeds 2000.., weight "
         "seeds 0..): FlexJointLoopSensors.ssp through the native runner, JointSensors' defaults (2^18 "
         "counts/rev, 1e-5 rad, 1e-2 rad/s), its t_meas wired to the controller's, 10 s. MSE over 0-10 s worst "
         f"over the seeds (x the floor at that step; bound {floor_ratio_max(1e-3):g}x at h <= 2e-3 s, "
         f"{floor_ratio_max(5e-3):g}x above), the Jacobi run's MSE over 1-10 s against the Gauss-Seidel run's "
         f"of the same seed (worst ratio; bound {JACOBI_MAX:g}), max |u| (bound {U_MAX:g} N m), ripple worst "
         f"(bound {RIPPLE_MAX:g} N m).", "",
         "| h (s) | order | floor | MSE 0-10 s worst (x floor) | Jacobi / GS, 1-10 s | max \\|u\\| (N m) | "
         "ripple (N m) | diverged | met |", "|---|---|---|---|---|---|---|---|---|"]
    for h in STEPS:
        f = res["floors"][repr(h)]
        gs = res["one"][f"{h!r} gauss-seidel"]
        for o in ORDERS:
            runs = res["one"][f"{h!r} {o}"]
            L.append(row_one(h, o, f, runs, gs))
    L.append("")
    exact = res["two_exact"]
    ex_ok = [r["mse"] for r in exact if not r["diverged"]]
    L += [f"**Two links, the defaults** (RnnDscController2 on FlexJointPlant2 behind JointSensors2, the same "
          f"system built from the shipped one; {seeds} seeds), against the same controller's noiseless "
          "Gauss-Seidel run at 1e-4 s without sensors (FlexJointLoop2.ssp, the same weight seed; "
          + (f"{min(ex_ok):.3e} - {max(ex_ok):.3e}" if ex_ok else "diverged") +
          f"). Bound: within {TWO_LINK_MAX:g}x of it, no divergence, and the other columns' bounds as above.", "",
          "| h (s) | order | MSE worst | worst / noiseless | Jacobi / GS, 1-10 s | max \\|u\\| (N m) | "
          "ripple (N m) | diverged | met |", "|---|---|---|---|---|---|---|---|---|"]
    for h in STEPS:
        gs = res["two"][f"{h!r} gauss-seidel"]
        for o in ORDERS:
            L.append(row_two(h, o, res["two"][f"{h!r} {o}"], gs, exact))
    L.append("")
    return L


def _jacobi_ratio(runs, gs):
    ratios = [r["windows"][0] / g["windows"][0] for r, g in zip(runs, gs)
              if r["windows"][0] is not None and g["windows"][0]]
    return max(ratios) if ratios else None


def _stats(runs):
    bad = [r for r in runs if r.get("error") or r["diverged"]]
    ok = [r for r in runs if not (r.get("error") or r["diverged"])]
    return bad, ok


def _diverged_cell(bad, runs):
    if not bad:
        return f"0/{len(runs)}"
    first = bad[0]
    why = first.get("error") or first.get("message") or ""
    return f"{len(bad)}/{len(runs)} ({why[:90]})"


def row_one(h, o, f, runs, gs):
    bad, ok = _stats(runs)
    worst = max((r["mse"] for r in ok), default=None)
    jac = _jacobi_ratio(runs, gs) if o == "jacobi" else None
    umax = max((r["max_abs_u"] for r in runs if r.get("max_abs_u") is not None), default=None)
    rip = max((r["ripple"] for r in ok if r["ripple"] is not None), default=None)
    met = (not bad and worst is not None and worst <= floor_ratio_max(h) * f and umax <= U_MAX
           and rip <= RIPPLE_MAX and (jac is None or jac <= JACOBI_MAX))
    return (f"| {h:g} | {o} | {f:.4e} | " + (f"{worst:.3e} ({worst / f:.2f}x)" if worst else "-") + " | "
            + (f"{jac:.3f}" if jac is not None else "-") + f" | {fmt(umax, 1)} | {fmt(rip, 3)} | "
            f"{_diverged_cell(bad, runs)} | {'yes' if met else 'NO'} |")


def row_two(h, o, runs, gs, exact):
    bad, ok = _stats(runs)
    worst = max((r["mse"] for r in ok), default=None)
    ratios = [r["mse"] / x["mse"] for r, x in zip(runs, exact)
              if not (r.get("error") or r["diverged"]) and not x["diverged"]]
    ratio = max(ratios) if ratios else None
    jac = _jacobi_ratio(runs, gs) if o == "jacobi" else None
    umax = max((r["max_abs_u"] for r in runs if r.get("max_abs_u") is not None), default=None)
    rip = max((r["ripple"] for r in ok if r["ripple"] is not None), default=None)
    met = (not bad and ratio is not None and ratio <= TWO_LINK_MAX and umax <= U_MAX and rip <= RIPPLE_MAX
           and (jac is None or jac <= JACOBI_MAX))
    return (f"| {h:g} | {o} | " + (f"{worst:.3e}" if worst else "-") + f" | {fmt(ratio, 2)} | "
            + (f"{jac:.3f}" if jac is not None else "-") + f" | {fmt(umax, 1)} | {fmt(rip, 3)} | "
            f"{_diverged_cell(bad, runs)} | {'yes' if met else 'NO'} |")


def fmt(x, digits=3):
    return "-" if x is None else f"{x:.{digits}f}"


# --- 2. dropouts -----------------------------------------------------------------------------

DROPOUTS = [("clean", None, 0), ("q, 1 sample", "q", 1), ("q, 5 in a row", "q", 5), ("dq, 1 sample", "dq", 1),
            ("dq, 5 in a row", "dq", 5), ("q, 20 in a row", "q", 20), ("dq, 20 in a row", "dq", 20)]
DROPOUT_AT = 5.0


class Dropout:
    """A measured(k, t, values) hook: NaN on joint 1's `channel` for `count` samples from DROPOUT_AT."""

    def __init__(self, channel: str | None, count: int, h: float):
        self.index = {"q": 0, "dq": 1, "qf": 2, "dqf": 3}.get(channel)
        self.k0 = int(round(DROPOUT_AT / h))
        self.count = count

    def __call__(self, k, t, values):
        if self.index is not None and self.k0 <= k < self.k0 + self.count:
            values[self.index] = math.nan


def dropout_run(channel, count, s):
    r = run_closed_loop(os.path.join(FMU, "RnnDscController.fmu"), os.path.join(FMU, "FlexJointPlant.fmu"),
                        h=H_DROPOUT, t_end=T_END, controller_parameters={"seed": s}, record=False,
                        sensors=os.path.join(FMU, "JointSensors.fmu"), sensors_parameters={"seed": 2000 + s},
                        measured=Dropout(channel, count, H_DROPOUT))
    return {k: r[k] for k in ("mse", "discarded", "diverged", "discarded_at", "message", "max_abs_u")} | {
        "warnings": len(r["warnings"]), "first_warning": r["warnings"][0] if r["warnings"] else ""}


def part_dropouts(seeds: int) -> dict:
    jobs = [(c, n, s) for _, c, n in DROPOUTS for s in range(seeds)]
    done = dict(zip(jobs, map_parallel(dropout_run, jobs)))
    return {label: [done[(c, n, s)] for s in range(seeds)] for label, c, n in DROPOUTS}


def dropout_table(res: dict) -> list[str]:
    clean = res["clean"]
    seeds = len(clean)
    L = [f"**Sensor dropouts** (the default RNN-DSC behind JointSensors at h = {H_DROPOUT:g} s through fmpy, "
         f"{seeds} seeds; NaN on the controller's measured q[1] or dq[1] from t = {DROPOUT_AT:g} s, the "
         f"default dropout_policy 1 (hold) and dropout_limit 10). Bound: the run goes on, its MSE within "
         f"{DROPOUT_MAX:g}x the clean run's of the same seed; more than dropout_limit in a row: fmi2Discard "
         "naming the count.", "",
         "| dropout | completed | MSE / clean, worst | fmi2Warning steps | discarded at | FMU message | met |",
         "|---|---|---|---|---|---|---|"]
    for label, _, n in DROPOUTS:
        runs = res[label]
        done = [r for r in runs if not r["discarded"]]
        ratios = [r["mse"] / c["mse"] for r, c in zip(runs, clean) if not r["discarded"] and c["mse"]]
        worst = max(ratios) if ratios else None
        disc = [r for r in runs if r["discarded"]]
        msg = (disc[0]["message"] if disc else runs[0]["first_warning"]).replace("|", "\\|")
        if n > 10:
            met = len(disc) == len(runs) and all(f"{10 + 1}" in r["message"] for r in disc)
        else:
            met = not disc and (worst is None or worst <= DROPOUT_MAX)
        L.append(f"| {label} | {len(done)}/{len(runs)} | {fmt(worst, 6)} | "
                 f"{max(r['warnings'] for r in runs)} | "
                 + (f"{disc[0]['discarded_at']:g} s" if disc else "-") + f" | {msg[:160] or '-'} | "
                 f"{'yes' if met else 'NO'} |")
    L.append("")
    return L


# --- 3. a step of 0.05 s on every controller archive -------------------------------------------

def coarse_run(controller, plant, order):
    import subprocess
    from flexjoint_fmu.systems import RUNNER
    args = [RUNNER, "--controller", os.path.join(FMU, controller + ".fmu"),
            "--plant", os.path.join(FMU, plant + ".fmu"), "--h", repr(COARSE), "--orchestration", order,
            "--e-limit", "1e300", "--json"]
    p = subprocess.run(args, capture_output=True, text=True)
    if p.returncode != 0:
        return {"error": p.stderr.strip()}
    r = json.loads(p.stdout)
    return {k: r[k] for k in ("mse", "max_abs_e", "max_abs_u", "discarded", "discarded_at", "message")}


def part_coarse() -> dict:
    jobs = [(c, p, o) for c, p in controller_plant_pairs() for o in ORDERS]
    return {f"{c} {p} {o}": r for (c, p, o), r in zip(jobs, map_parallel(coarse_run, jobs))}


def coarse_table(res: dict) -> list[str]:
    L = [f"**A step of {COARSE:g} s** on every controller archive with its plant (the defaults, seed 0, exact "
         "measurements, 10 s, the native runner). Bound: it tracks, or the first fmi2DoStep is refused; "
         f"|q - q_d| never above {LOST:g} rad without fmi2Discard.", "",
         "| controller | plant | order | outcome | max \\|q - q_d\\| (rad) | MSE | FMU message | tracks or refused "
         f"at the first step | \\|q - q_d\\| > {LOST:g} rad only with fmi2Discard |",
         "|---|---|---|---|---|---|---|---|---|"]
    for key, r in res.items():
        c, p, o = key.split(" ")
        if r.get("error"):
            L.append(f"| {c} | {p} | {o} | runner error | - | - | {r['error'][:120]} | NO | NO |")
            continue
        if r["discarded"]:
            outcome = "refused at the first step" if r["discarded_at"] == 0.0 else \
                f"discarded at {r['discarded_at']:g} s"
        else:
            outcome = "ran 10 s"
        tracked = not r["discarded"] and r["max_abs_e"] <= LOST
        refused_first = r["discarded"] and r["discarded_at"] == 0.0
        detected = r["discarded"] or r["max_abs_e"] <= LOST
        msg = (r["message"] or "-").replace("|", "\\|")
        L.append(f"| {c} | {p} | {o} | {outcome} | {r['max_abs_e']:.3g} | "
                 + (f"{r['mse']:.3e}" if r["mse"] is not None else "-") + f" | {msg[:140]} | "
                 f"{'yes' if tracked or refused_first else 'NO'} | {'yes' if detected else 'NO'} |")
    L.append("")
    return L


# --- 4. every shipped SSP in three masters -------------------------------------------------------

def _u_max(ssp: str) -> list[float]:
    """The controller's u_max[i] starts (the SSPs set no controller parameter)."""
    import zipfile
    from fmpy import read_model_description
    with zipfile.ZipFile(ssp) as z:
        src = [n for n in z.namelist() if n.endswith(".fmu")]
        with tempfile.TemporaryDirectory() as d:
            z.extractall(d)
            for s in src:
                md = read_model_description(os.path.join(d, s))
                u = [float(v.start) for v in md.modelVariables if v.name.startswith("u_max[")]
                if u:
                    return u
    return []


def fmpy_ssp(ssp: str, step: float | None) -> dict:
    from fmpy.ssp.simulation import simulate_ssp
    try:
        r = simulate_ssp(ssp, stop_time=T_END, step_size=step)
    except Exception as e:  # an FMU's refused step surfaces as an exception
        return {"error": f"{type(e).__name__}: {str(e)[:200]}"}
    names = r.dtype.names
    n = sum(1 for c in names if c.startswith("plant.q[") )
    e = np.concatenate([r[f"plant.q[{i}]"] - r[f"controller.q_d[{i}]"] for i in range(1, n + 1)])
    u = max(float(np.max(np.abs(r[f"controller.u[{i}]"]))) for i in range(1, n + 1))
    h = step if step is not None else float(r["time"][1] - r["time"][0])
    return {"mse": float(np.mean(e ** 2)), "max_abs_u": u, "h": h, "samples": len(r)}


def libcosim_ssp(ssp: str, h: float) -> dict:
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver
    log_output_level(CosimLogLevel.ERROR)
    ex = CosimExecution.from_ssp_file(ssp, step_size=int(round(h * 1e9)))
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    idx = {s.name.decode(): s.index for s in ex.slave_infos()}
    vr = {k: {v.name.decode(): v.reference for v in ex.slave_variables(i)} for k, i in idx.items()}
    n = sum(1 for k in vr["plant"] if k.startswith("u["))
    vq = [vr["plant"][f"q[{i}]"] for i in range(1, n + 1)]
    vqd = [vr["controller"][f"q_d[{i}]"] for i in range(1, n + 1)]
    vu = [vr["controller"][f"u[{i}]"] for i in range(1, n + 1)]
    steps = int(round(T_END / h))
    se, umax = 0.0, 0.0
    for k in range(steps):
        if not ex.step():
            return {"error": f"step {k} failed", "samples": k}
        q = np.array(obs.last_real_values(idx["plant"], vq))
        qd = np.array(obs.last_real_values(idx["controller"], vqd))
        u = np.array(obs.last_real_values(idx["controller"], vu))
        se += float(np.sum((q - qd) ** 2))
        umax = max(umax, float(np.max(np.abs(u))))
    return {"mse": se / (steps * n), "max_abs_u": umax, "samples": steps}


def ssp_master(ssp: str, master: str) -> dict:
    if master == "native":
        r = native(ssp, 1e-3)
        return {k: r.get(k) for k in ("mse", "max_abs_u", "discarded", "message", "error")}
    if master == "native jacobi":
        r = native(ssp, 1e-3, order="jacobi")
        return {k: r.get(k) for k in ("mse", "max_abs_u", "discarded", "message", "error")}
    if master == "fmpy 1e-3":
        return fmpy_ssp(ssp, 1e-3)
    if master == "fmpy default":
        return fmpy_ssp(ssp, None)
    try:
        return libcosim_ssp(ssp, 1e-3)
    except Exception as e:
        return {"error": f"{type(e).__name__}: {str(e)[:200]}"}


SSP_MASTERS = ("native", "native jacobi", "fmpy 1e-3", "libcosim 1e-3", "fmpy default")


def part_ssps() -> dict:
    ssps = sorted(glob.glob(os.path.join(SSP_DIR, "*.ssp")))
    jobs = [(s, m) for s in ssps for m in SSP_MASTERS]
    done = dict(zip(jobs, map_parallel(ssp_master, jobs)))
    return {os.path.basename(s): {"u_max": _u_max(s), **{m: done[(s, m)] for m in SSP_MASTERS}} for s in ssps}


def ssp_table(res: dict) -> list[str]:
    L = [f"**Every shipped system** (`target/ssp/*.ssp`, their defaults, 10 s): the native runner at 1e-3 s in "
         "both orders, fmpy's `simulate_ssp` at `step_size` 1e-3 s and at its default step (1 % of the stop "
         "time: 0.1 s), libcosim at 1e-3 s. Cell: MSE over the joints / max \\|u\\|. Bound: |u| <= u_max, the "
         f"MSEs at 1e-3 s within {SSP_SPREAD - 1:.0%} of each other; for the arms' `_Loop.ssp` (fmpy starts "
         f"every connection at 0) simulate_ssp within {SSP_FMPY_MAX:g}x the native runner's.", "",
         "| system | u_max | " + " | ".join(SSP_MASTERS) + " | spread at 1e-3 s | met |",
         "|---|---|" + "---|" * len(SSP_MASTERS) + "---|---|"]
    for name, r in res.items():
        cells = []
        for m in SSP_MASTERS:
            x = r[m]
            if x.get("error") or x.get("discarded") or x.get("mse") is None:
                why = x.get("error") or x.get("message") or "no MSE"
                cells.append("stopped: " + why.replace("|", "\\|")[:80])
            else:
                cells.append(f"{x['mse']:.3e} / {x['max_abs_u']:.1f}")
        at = [r[m] for m in SSP_MASTERS[:4]]
        ok = all(not (x.get("error") or x.get("discarded")) and x.get("mse") for x in at)
        umax = max(r["u_max"]) if r["u_max"] else math.inf
        spread = max(x["mse"] for x in at) / min(x["mse"] for x in at) if ok else None
        arm = not name.startswith("FlexJointLoop") and name.endswith("_Loop.ssp")
        if arm:
            met = ok and r["fmpy 1e-3"]["mse"] <= SSP_FMPY_MAX * r["native"]["mse"] and \
                all(x["max_abs_u"] <= umax + 1e-9 for x in at)
        else:
            met = ok and spread <= SSP_SPREAD and all(x["max_abs_u"] <= umax + 1e-9 for x in at)
        L.append(f"| {name} | {umax:g} | " + " | ".join(cells) + f" | {fmt(spread, 3)} | {'yes' if met else 'NO'} |")
    L.append("")
    return L


# --- 5. plants the controllers are not told about ------------------------------------------------

PLANTS = [("nominal", {}, None),
          ("K x0.7, m and I x1.4", {"plant.K[1]": 70.0, "plant.m[1]": 1.4, "plant.I[1]": 0.126}, None),
          ("payload: m x1.8 at the tip", {"plant.m[1]": 1.8}, None),
          ("Coulomb Fc 1.5 N.m", {"plant.Fc[1]": 1.5}, None),
          ("viscous Fv x4", {"plant.Fv[1]": 4.0}, None),
          ("load 3 N.m at 10 s", {}, (10.0, 3.0))]
COMPOSITE_PLAN = {"controller.u_max[1]": U_MAX, "controller.start_shaping": True,
                  "controller.start_feedforward": True, "controller.velocity_estimation": True}
PLANT_CONTROLLERS = [("RNN-DSC (defaults)", "RnnDscController", {}),
                     ("RNN-DSC, network off (sp.Gamma = 0)", "RnnDscController", {"controller.sp.Gamma": 0.0}),
                     ("composite + plan + est. (feedthrough)", "CompositeController",
                      {**COMPOSITE_PLAN, "controller.output_timing": 2}),
                     ("composite + plan + est. (sampled, its own)", "CompositeController",
                      {**COMPOSITE_PLAN, "controller.output_timing": 1})]


def plant_run(ssp, sets, load, order, s, seeded):
    weights = {"controller.seed": s} if seeded else {}
    r = native(ssp, 1e-3, t_end=PLANT_T_END, sets={**sets, "sensors.seed": 2000 + s, **weights},
               order=order, series=True, load_step=load)
    return summary(r, 1e-3, windows=(STEADY,))


def part_plants(seeds: int, tmp: str) -> dict:
    ssps = {"RnnDscController": os.path.join(SSP_DIR, "FlexJointLoopSensors.ssp"),
            "CompositeController": sensors_loop("CompositeController", "FlexJointPlant", "JointSensors", 1, tmp)}
    jobs = [(ssps[fmu], {**pp, **cp}, load, o, s, fmu == "RnnDscController") for _, pp, load in PLANTS
            for _, fmu, cp in PLANT_CONTROLLERS for o in ORDERS for s in range(seeds)]
    runs = map_parallel(plant_run, jobs)
    out, k = {}, 0
    for plant, _, _ in PLANTS:
        for label, _, _ in PLANT_CONTROLLERS:
            for o in ORDERS:
                out[f"{plant} | {label} | {o}"] = runs[k:k + seeds]
                k += seeds
    return out


def plant_table(res: dict, seeds: int) -> list[str]:
    L = [f"**Plants the controllers are not told about** (FlexJointPlant's parameters; the controllers keep "
         f"their nominal model), behind JointSensors (t_meas wired) at h = 1e-3 s, {seeds} seeds, 20 s; the "
         f"MSE over {STEADY[0]:g}-{STEADY[1]:g} s worst over the seeds (mean in brackets). These are the "
         "validation rows of the in-process study (`cargo run --release -p studies --bin realloop -- plants`); "
         "nothing was tuned on them. The composite is given the start plan's torque and estimated velocities "
         "(`start_shaping`, `start_feedforward`, `velocity_estimation`, `u_max[1] = 50`), in its own timing "
         "(sampled, `output_timing = 1`) and with direct feedthrough (`output_timing = 2`).", "",
         "| plant | order | " + " | ".join(c for c, _, _ in PLANT_CONTROLLERS) + " | RNN-DSC / composite (its own timing) |",
         "|---|---|" + "---|" * len(PLANT_CONTROLLERS) + "---|"]
    for plant, _, _ in PLANTS:
        for o in ORDERS:
            cells, worsts = [], []
            for label, _, _ in PLANT_CONTROLLERS:
                runs = res[f"{plant} | {label} | {o}"]
                bad, ok = _stats(runs)
                w = [r["windows"][0] for r in ok]
                if bad:
                    cells.append(f"stopped {len(bad)}/{len(runs)}" + (f"; others {max(w):.2e}" if w else ""))
                    worsts.append(None)
                else:
                    cells.append(f"{max(w):.3e} ({np.mean(w):.2e})")
                    worsts.append(max(w))
            ratio = worsts[0] / worsts[3] if worsts[0] and worsts[3] else None
            L.append(f"| {plant} | {o} | " + " | ".join(cells) + f" | {fmt(ratio, 2)} |")
    L.append("")
    return L


def run(seeds: int = 20) -> str:
    os.makedirs(OUT, exist_ok=True)
    t0 = time.perf_counter()
    with tempfile.TemporaryDirectory(prefix="acceptance-") as tmp:
        steps = part_steps(seeds, tmp)
        plants = part_plants(seeds, tmp)
    drops = part_dropouts(seeds)
    coarse = part_coarse()
    ssps = part_ssps()
    with open(os.path.join(OUT, "acceptance.json"), "w") as f:
        json.dump({"seeds": seeds, "steps": steps, "dropouts": drops, "coarse": coarse, "ssps": ssps,
                   "plants": plants}, f, indent=1, default=float)
    lines = ["<!-- GENERATED by python/reproduction/reproduce_acceptance.py: do not edit by hand -->", ""]
    lines += steps_tables(steps) + dropout_table(drops) + coarse_table(coarse) + ssp_table(ssps)
    lines += plant_table(plants, seeds)
    loops = (sum(len(v) for v in steps["one"].values()) + sum(len(v) for v in steps["two"].values())
             + len(steps["two_exact"]) + sum(len(v) for v in drops.values()) + len(coarse)
             + len(ssps) * len(SSP_MASTERS) + sum(len(v) for v in plants.values()))
    return reproduce_docs.stage_block(BEGIN, END, lines, "reproduce_acceptance.py", t0, loops)


def main():
    reproduce_docs.main(run, seeds=20)


if __name__ == "__main__":
    main()
