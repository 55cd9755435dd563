"""The RNN-DSC's noise gain: where measurement noise enters the torque, for the
paper's law (law = 2, u_max = INF) and the default real-loop law, beside the
composite, through fmpy.

1. Per measurement channel: the acceptance's sensor noise (JointSensors: 1e-5 rad
   on q, qf; 1e-2 rad/s on dq, dqf) on one channel at a time, scaled by 0.1 (the
   paper's law stays in its linear range there), or the 2^18-count encoders
   alone; RnnDscController with the paper's law (its defaults otherwise), the
   archive's defaults (the real-loop law, the singular-perturbation RNN-DSC),
   CompositeController;
   h = 1e-4 and 1e-3 s. Cell: the torque ripple (N m) and the noise gain it
   implies (ripple / sigma); beside it the ripple with exact measurements.
2. The paper's law behind JointSensors with every white-noise sigma
   scaled by 0.01, 0.1 and 1 (no quantization): the torque ripple per unit of
   scale (linear in the noise where it is constant along the row).
3. The paper's law's own noise knobs, the filter time constant
   tau = tau2 = tau3 = tau4 and the attenuation level gamma (c = 1/2 + 1/(2 gamma^2)),
   at h = 1e-4 s: MSE and ripple with exact measurements and behind the
   acceptance's sensors; with the leading-order estimate of the link-velocity
   noise gain c^2 sqrt(a / (2 - a)) / tau, a = 1 - exp(-h / tau) (dq -> c s2 ->
   the filter derivative (x3bar - x3d) / tau3 -> the x4d filter -> c s4); then
   its per-surface gains, gain_s2 and the s4 scale (through motor_loop_gain_max).

Weight seed 0, sensor seed 2000, nominal plant, sin 2t, 10 s. Writes
target/repro/noise.json and the NOISE block of docs/reproduction.md through
python/reproduction/reproduce_docs.py (docs/ only with --update-docs).

    python python/reproduction/reproduce_noise.py [--update-docs]
"""

from __future__ import annotations

import json
import os
import time

import reproduce_docs
from flexjoint_fmu import map_parallel, run_closed_loop
from flexjoint_fmu.laws import paper_law, paper_noise_gain
from flexjoint_fmu.realloop import worst_ripple

from flexjoint_fmu.paths import FMU, OUT
BEGIN, END = "<!-- BEGIN NOISE GENERATED -->", "<!-- END NOISE GENERATED -->"
T_END = 10.0
SENSOR_SEED = 2000
# The acceptance's sensors (JointSensors' defaults): white-noise sigma per channel.
SIGMA = {"q": 1e-5, "qf": 1e-5, "dq": 1e-2, "dqf": 1e-2}
COUNTS = 2.0 ** 18
CHANNEL_SCALE = 0.1
UNIT = {"q": "rad", "qf": "rad", "dq": "rad/s", "dqf": "rad/s"}
# The paper's law as published: law = 2, no torque limit (its paper.* defaults otherwise).
PAPER = paper_law()
CONTROLLERS = (("RnnDscController", PAPER, "RNN-DSC, paper's law (`law = 2`, `u_max = INF`)"),
               ("RnnDscController", {}, "RNN-DSC, defaults (the real-loop law)"),
               ("CompositeController", {}, "composite (defaults)"))
STEPS = (1e-4, 1e-3)
TAUS = (1e-3, 3e-3, 1e-2, 5e-2)
GAMMAS = (0.2, 0.25, 0.5)
# Per-surface gains: gain_s2 (c's multiplier on s2) and the s4 scale, set through the
# step rule's motor cap: gain_s4 = min(1, motor_loop_gain_max / (h c G2)), h c G2 = 0.13
# for the defaults at 1e-4 s (c = 13, G2 = K_nom / nom_J = 100 1/s).
GAIN_S2 = (1.0, 0.3, 0.1, 0.03)
MOTOR_CAPS = (1.5, 0.04, 0.013)
H_KNOBS = 1e-4
SCALES = (0.01, 0.1, 1.0)


def quiet_sensors() -> dict:
    """JointSensors with every noise source off."""
    p = {f"sigma_{c}[1]": 0.0 for c in SIGMA}
    p.update({"counts_q[1]": 0.0, "counts_qf[1]": 0.0, "seed": SENSOR_SEED})
    return p


def channel_sensors(channel: str) -> dict:
    """One channel's white noise (scaled), or `counts`: the encoders alone."""
    p = quiet_sensors()
    if channel == "counts":
        p.update({"counts_q[1]": COUNTS, "counts_qf[1]": COUNTS})
    else:
        p[f"sigma_{channel}[1]"] = CHANNEL_SCALE * SIGMA[channel]
    return p


def scaled_sensors(scale: float) -> dict:
    """Every white-noise sigma times `scale`, no quantization."""
    p = quiet_sensors()
    p.update({f"sigma_{c}[1]": scale * SIGMA[c] for c in SIGMA})
    return p


def run_one(controller: str, params: dict, h: float, sensors: dict | None) -> dict:
    """One closed loop on FlexJointPlant behind JointSensors (`sensors` its parameters;
    None: no sensors, the controller reads the plant exactly); its MSE and torque ripple."""
    r = run_closed_loop(os.path.join(FMU, controller + ".fmu"), os.path.join(FMU, "FlexJointPlant.fmu"),
                        h=h, t_end=T_END, controller_parameters=params, record=True,
                        sensors=None if sensors is None else os.path.join(FMU, "JointSensors.fmu"),
                        sensors_parameters=sensors)
    ok = not r["diverged"]
    out = {"diverged": not ok, "diverged_at": None if ok else r["diverged_at"],
           "mse": r["mse"] if ok else None, "ripple": worst_ripple(r, h) if ok else None}
    return out


def run() -> str:
    """Runs every part; returns the generated block."""
    os.makedirs(OUT, exist_ok=True)
    t0 = time.perf_counter()
    channels = ("q", "qf", "dq", "dqf", "counts", None)
    jobs1 = [(c, p, h, None if ch is None else channel_sensors(ch))
             for c, p, _ in CONTROLLERS for h in STEPS for ch in channels]
    jobs_s = [("RnnDscController", PAPER, h, scaled_sensors(s)) for h in STEPS for s in SCALES]
    knobs = [(tau, g) for g in GAMMAS for tau in TAUS]
    surfaces = [(g2, cap) for g2 in GAIN_S2 for cap in MOTOR_CAPS]
    settings = [{**PAPER, "paper.tau2": tau, "paper.tau3": tau, "paper.tau4": tau, "paper.gamma": g}
                for tau, g in knobs]
    settings += [{**PAPER, "paper.gain_s2[1]": g2, "paper.motor_loop_gain_max": cap} for g2, cap in surfaces]
    jobs2 = []
    for p in settings:
        jobs2 += [("RnnDscController", p, H_KNOBS, None), ("RnnDscController", p, H_KNOBS, {"seed": SENSOR_SEED})]
    results = map_parallel(run_one, jobs1 + jobs_s + jobs2)
    r1, rs = results[: len(jobs1)], results[len(jobs1): len(jobs1) + len(jobs_s)]
    r2 = results[len(jobs1) + len(jobs_s):]
    pairs = [(r2[2 * i], r2[2 * i + 1]) for i in range(len(settings))]
    with open(os.path.join(OUT, "noise.json"), "w") as f:
        json.dump({"channels": [{"controller": c, "parameters": p, "h": h, "sensors": s, "run": r}
                                for (c, p, h, s), r in zip(jobs1, r1)],
                   "scales": [{"h": h, "sensors": s, "run": r} for (_, _, h, s), r in zip(jobs_s, rs)],
                   "knobs": [{"parameters": p, "h": h, "sensors": s, "run": r}
                             for (_, p, h, s), r in zip(jobs2, r2)]}, f, indent=1)

    def ripple_cell(r, sigma):
        if r["diverged"]:
            return f"diverged at {r['diverged_at']:.3g} s"
        return f"{r['ripple']:.3g}" + ("" if sigma is None else f" ({r['ripple'] / sigma:.3g})")

    lines = ["<!-- GENERATED by python/reproduction/reproduce_noise.py: do not edit by hand -->", "",
             f"Where the sensors' noise enters the torque (FlexJointPlant behind JointSensors, sin 2t, "
             f"{T_END:g} s, weight seed 0, sensor seed {SENSOR_SEED}). One channel at a time: "
             f"{CHANNEL_SCALE:g} x the acceptance's white noise on it (sigma "
             + ", ".join(f"{CHANNEL_SCALE * SIGMA[c]:g} {UNIT[c]} on {c}" for c in SIGMA)
             + "), or the 2^18-count encoders on q and qf alone. Cell: torque ripple in N m (RMS of "
             "u minus its 20 ms moving average after 1 s) and, in brackets, the noise gain it implies "
             "(ripple / sigma, N m per rad or per rad/s); last column the ripple with exact measurements "
             "(the law's own, without noise).", "",
             "| controller | h (s) | " + " | ".join(f"noise on {c}" for c in SIGMA)
             + " | encoders alone | exact |",
             "|---|---|" + "---|" * (len(SIGMA) + 2)]
    k = 0
    for _, _, label in CONTROLLERS:
        for h in STEPS:
            cells = []
            for ch in channels:
                cells.append(ripple_cell(r1[k], CHANNEL_SCALE * SIGMA[ch] if ch in SIGMA else None))
                k += 1
            lines.append(f"| {label} | {h:g} | " + " | ".join(cells) + " |")
    lines += ["", "The paper's law behind JointSensors with every white-noise sigma scaled "
              "(no quantization). Cell: ripple (N m) and, in brackets, ripple / scale.", "",
              "| h (s) | " + " | ".join(f"scale {s:g}" for s in SCALES) + " |", "|---|" + "---|" * len(SCALES)]
    for i, h in enumerate(STEPS):
        cells = [ripple_cell(rs[i * len(SCALES) + j], s) for j, s in enumerate(SCALES)]
        lines.append(f"| {h:g} | " + " | ".join(cells) + " |")
    lines += ["", f"The paper's law's own noise knobs at h = {H_KNOBS:g} s: the filter time constant "
              "tau = paper.tau2 = paper.tau3 = paper.tau4 (default 1e-3 s; the paper prints 0.05 s) and "
              "paper.gamma (default 0.2). "
              "Exact: the controller reads the plant; noisy: behind JointSensors' defaults (the acceptance's "
              "sensors). Ripple exact: the law's own, without noise. Estimate: the leading-order "
              "link-velocity noise gain c^2 sqrt(a / (2 - a)) / tau, "
              "a = 1 - exp(-h / tau), times sigma_dq = 1e-2 rad/s, a ripple in N m.", "",
              "| gamma | tau (s) | MSE exact | ripple exact (N m) | MSE noisy | ripple noisy (N m) "
              "| estimate (N m) |",
              "|---|---|---|---|---|---|---|"]
    def mse(r):
        return f"diverged at {r['diverged_at']:.3g} s" if r["diverged"] else f"{r['mse']:.2e}"

    def rip(r):
        return "-" if r["diverged"] else f"{r['ripple']:.3g}"

    def measured(exact, noisy):
        return f"{mse(exact)} | {rip(exact)} | {mse(noisy)} | {rip(noisy)}"

    for (tau, g), (exact, noisy) in zip(knobs, pairs):
        est = paper_noise_gain(g, tau, H_KNOBS) * SIGMA["dq"]
        lines.append(f"| {g:g} | {tau:g} | {measured(exact, noisy)} | {est:.3g} |")
    c_g2 = H_KNOBS * (0.5 + 0.5 / 0.2**2) * 100.0
    lines += ["", f"Its per-surface gains at h = {H_KNOBS:g} s (gamma 0.2, tau 1e-3 s): `paper.gain_s2[1]`, c's "
              "multiplier on the s2 surface, and c's scale on the s4 surface, set through the step rule's "
              f"`paper.motor_loop_gain_max` (s4 scale = min(1, motor_loop_gain_max / (h c G2)), h c G2 = {c_g2:.2g}).",
              "", "| gain_s2 | s4 scale (motor_loop_gain_max) | MSE exact | ripple exact (N m) | MSE noisy "
              "| ripple noisy (N m) |", "|---|---|---|---|---|---|"]
    for (g2, cap), (exact, noisy) in zip(surfaces, pairs[len(knobs):]):
        lines.append(f"| {g2:g} | {min(1.0, cap / c_g2):.2g} ({cap:g}) | {measured(exact, noisy)} |")
    return reproduce_docs.stage_block(BEGIN, END, lines, "reproduce_noise.py", t0, len(results))


if __name__ == "__main__":
    reproduce_docs.main(run)
