"""The physical floor: the best MSE any controller can reach on the nominal
linearised single-link plant from rest under |u| <= u_max.

Plant (paper eqs. 50-51, linearised sin q ~ q), state x = [q, q', qf, qf']:

    I q''  = K (qf - q) - Mgl q - B1 q'
    J qf'' = u - B2 qf' - K (qf - q)

The controller class is the one the FMUs live in: u held constant over
pieces of `piece` seconds (a multiple of the sample time h), |u| <= u_max.
The MSE is the contract's: mean over the samples t_k = k h, k = 0..N-1, of
(q(t_k) - q_d(t_k))^2, q(t_k) taken before the input of step k acts.

q(t_k) is linear in the inputs, q = G u (G from the exact zero-order-hold
discretisation, a matrix exponential), so the floor is the bounded linear
least-squares problem

    min_u  || G u - q_d ||^2   subject to  -u_max <= u_j <= u_max

solved with scipy.optimize.lsq_linear (BVLS). Only the first `horizon`
seconds are optimised and costed: the samples after it contribute >= 0, so
dropping them can only lower the optimum (a lower bound for the class), and
`achievable` continues the optimal input by the exact inverse-dynamics
feedforward of q_d (with a small state correction) and simulates the whole
run, which is an upper bound; the two agree when the horizon is long enough
(the catch-up takes ~0.1 s). `python -m flexjoint_fmu.floor --study` prints the
convergence in piece length and horizon.

    python -m flexjoint_fmu.floor [--u-max 50] [--reference sin2t|two-sines] [--h 1e-4] [--piece 5e-4]
                            [--horizon 1] [--study | --load | --batch < spec.json]
"""

from __future__ import annotations

import argparse
import json
import sys
import time

import numpy as np
from scipy.linalg import expm
from scipy.optimize import lsq_linear

# The paper's single link (section 5): I about the joint.
NOMINAL = {"I": 0.1, "J": 1.0, "K": 100.0, "Mgl": 0.98, "B1": 1.0, "B2": 1.0}


def system(p: dict):
    """Continuous (A, B) of the linearised plant for x = [q, q', qf, qf']."""
    i, j, k, mgl, b1, b2 = (p[n] for n in ("I", "J", "K", "Mgl", "B1", "B2"))
    a = np.array([
        [0.0, 1.0, 0.0, 0.0],
        [-(k + mgl) / i, -b1 / i, k / i, 0.0],
        [0.0, 0.0, 0.0, 1.0],
        [k / j, 0.0, -k / j, -b2 / j],
    ])
    b = np.array([0.0, 0.0, 0.0, 1.0 / j])
    return a, b


def zoh(p: dict, h: float):
    """Exact zero-order-hold discretisation over h: x+ = Ad x + Bd u."""
    a, b = system(p)
    m = np.zeros((5, 5))
    m[:4, :4] = a
    m[:4, 4] = b
    e = expm(m * h)
    return e[:4, :4], e[:4, 4]


# The validation set's second reference (docs/realloop-study.md, "The declared sets"): 0.6 sin(1.3 t) + 0.4 sin(3.1 t),
# in the keys of the controllers' built-in reference (ref_amplitude, ..., ref_amplitude2, ...).
TWO_SINES = {"amplitude": 0.6, "omega": 1.3, "amplitude2": 0.4, "omega2": 3.1}
REFERENCES = {"sin2t": {}, "two-sines": TWO_SINES}


def derivatives(t, ref: dict | None = None, order: int = 4):
    """q_d and its derivatives up to `order`, of offset + a sin(w t + ph) + a2 sin(w2 t + ph2)
    (the keys of `ref`; defaults: sin 2t, no second sine)."""
    ref = ref or {}
    t = np.asarray(t, dtype=float)
    out = [np.full_like(t, ref.get("offset", 0.0))] + [np.zeros_like(t) for _ in range(order)]
    for a, w, ph in ((ref.get("amplitude", 1.0), ref.get("omega", 2.0), ref.get("phase", 0.0)),
                     (ref.get("amplitude2", 0.0), ref.get("omega2", 0.0), ref.get("phase2", 0.0))):
        if a == 0.0:
            continue
        s, c = np.sin(w * t + ph), np.cos(w * t + ph)
        for m in range(order + 1):
            # the m-th derivative of sin x is s, c, -s, -c, s, ...
            out[m] = out[m] + a * w ** m * (s, c, -s, -c)[m % 4]
    return out


def reference(t, **ref):
    return derivatives(t, ref, order=0)[0]


def pieces_response(ad, bd, m: int, rows: int, cols: int):
    """The (rows x cols) matrix whose column c is q at the samples from rest
    for a unit input held over piece c (samples c m to (c + 1) m - 1)."""
    x = np.zeros(4)
    resp = np.empty(rows)
    for k in range(rows):
        resp[k] = x[0]
        x = ad @ x + bd * (1.0 if k < m else 0.0)
    g = np.zeros((rows, cols))
    for c in range(cols):
        g[c * m:, c] = resp[: rows - c * m]
    return g


def solve(u_max: float, p: dict = NOMINAL, h: float = 1e-4, piece: float = 5e-4,
          horizon: float = 1.0, ref: dict | None = None):
    """Bounded least squares over the first `horizon` seconds.

    Returns (u pieces, sum of e^2 over the horizon's samples, G, q_d)."""
    ref = ref or {}
    m = int(round(piece / h))
    assert abs(m * h - piece) < 1e-12 and m >= 1, "piece must be a multiple of h"
    rows = int(round(horizon / h))
    cols = rows // m
    ad, bd = zoh(p, h)
    g = pieces_response(ad, bd, m, rows, cols)
    t = np.arange(rows) * h
    qd = reference(t, **ref)
    r = lsq_linear(g, qd, bounds=(-u_max, u_max), method="bvls", tol=1e-12, max_iter=10 * cols)
    sse = float(np.sum((g @ r.x - qd) ** 2))
    return r.x, sse, m, r


def feedforward(t, p, ref):
    """Inverse dynamics of the linear model along q_d: (x_d(t), u_d(t))."""
    q, *d = derivatives(t, ref)  # d = [q', q'', q''', q'''']
    i, j, k, mgl, b1, b2 = (p[n] for n in ("I", "J", "K", "Mgl", "B1", "B2"))
    qf = q + (i * d[1] + b1 * d[0] + mgl * q) / k
    dqf = d[0] + (i * d[2] + b1 * d[1] + mgl * d[0]) / k
    ddqf = d[1] + (i * d[3] + b1 * d[2] + mgl * d[1]) / k
    u = j * ddqf + b2 * dqf + k * (qf - q)
    return np.array([q, d[0], qf, dqf]), u


def achievable(u_pieces, m, u_max, p=NOMINAL, h=1e-4, t_end=10.0, ref=None):
    """Simulates the optimal pieces, then the feedforward of q_d plus a
    deadbeat-free LQ-like correction (clipped), over the whole run: an MSE
    any controller that knows the model can reach (upper bound)."""
    ref = ref or {}
    ad, bd = zoh(p, h)
    n = int(round(t_end / h))
    n_opt = len(u_pieces) * m
    x = np.zeros(4)
    sse = 0.0
    peak = 0.0
    # Correction gain: a discrete LQR on the error dynamics.
    from scipy.linalg import solve_discrete_are
    q_w = np.diag([1e6, 1e2, 1e2, 1.0])
    pmat = solve_discrete_are(ad, bd[:, None], q_w, np.array([[1.0]]))
    kgain = np.linalg.solve(np.array([[1.0]]) + bd[None, :] @ pmat @ bd[:, None], bd[None, :] @ pmat @ ad)[0]
    for k in range(n):
        t = k * h
        xd, ud = feedforward(t, p, ref)
        sse += (x[0] - xd[0]) ** 2
        if k < n_opt:
            u = u_pieces[k // m]
        else:
            u = float(np.clip(ud - kgain @ (x - xd), -u_max, u_max))
        peak = max(peak, abs(u))
        x = ad @ x + bd * u
    return sse / n, peak


def floor(u_max: float, p: dict | None = None, h: float = 1e-4, t_end: float = 10.0,
          piece: float = 5e-4, horizon: float = 1.0, ref: dict | None = None, check: bool = True) -> dict:
    """The floor MSE over t_end (lower bound) and the achievable check."""
    p = dict(NOMINAL, **(p or {}))
    t0 = time.perf_counter()
    u, sse, m, r = solve(u_max, p, h, piece, horizon, ref)
    n = int(round(t_end / h))
    out = {
        "u_max": u_max,
        "plant": p,
        "h": h,
        "samples": n,
        "piece": piece,
        "horizon": horizon,
        "mse": sse / n,
        "solver_status": int(r.status),
        "saturated_pieces": int(np.sum(np.abs(np.abs(u) - u_max) < 1e-6 * u_max)),
        "last_saturated_t": float(np.max(np.nonzero(np.abs(np.abs(u) - u_max) < 1e-6 * u_max)[0], initial=-1) + 1) * piece,
    }
    if check:
        mse_up, peak = achievable(u, m, u_max, p, h, t_end, ref)
        out["achievable_mse"] = mse_up
        out["achievable_peak_u"] = peak
    out["wall_s"] = time.perf_counter() - t0
    return out


def load_step_extra(u_max: float, step: float = 5.0, t_step: float = 5.0, p: dict | None = None,
                    h: float = 1e-4, t_end: float = 10.0, piece: float = 1e-3, pre: float = 0.3,
                    post: float = 0.7, ref: dict | None = None) -> dict:
    """The floor's increase from a link-side load step tau_L = `step` at `t_step`.

    By superposition on the linear model, the best run with the step is the
    best run without it (which tracks q_d exactly long before t_step) plus the
    best correction du of the step's response r_L, with the nominal tracking
    torque u_d(t) (inverse dynamics of q_d) leaving |u_d + du| <= u_max. The
    correction may start `pre` seconds before the step (a controller that knows
    it is coming) and is costed until `post` after it (the error has decayed to
    nothing by then).
    """
    p = dict(NOMINAL, **(p or {}))
    ref = ref or {}
    m = int(round(piece / h))
    k0 = int(round((t_step - pre) / h))
    rows = int(round((pre + post) / h))
    cols = rows // m
    ad, bd = zoh(p, h)
    # Load enters the link equation: I q'' = ... - tau_L.
    a, _ = system(p)
    mm = np.zeros((5, 5))
    mm[:4, :4] = a
    mm[1, 4] = -1.0 / p["I"]
    bl = expm(mm * h)[:4, 4]
    x = np.zeros(4)
    r_load = np.empty(rows)
    for k in range(rows):
        r_load[k] = x[0]
        x = ad @ x + bl * (step if (k0 + k) * h >= t_step - 1e-12 else 0.0)
    g = pieces_response(ad, bd, m, rows, cols)
    t = (k0 + np.arange(rows)) * h
    _, ud = feedforward(t, p, ref)
    # Tracking the load also needs the static load torque (through the spring).
    lo = np.array([np.max(-u_max - ud[c * m:(c + 1) * m]) for c in range(cols)])
    hi = np.array([np.min(u_max - ud[c * m:(c + 1) * m]) for c in range(cols)])
    r = lsq_linear(g, -r_load, bounds=(lo, hi), method="bvls", tol=1e-12)
    extra = float(np.sum((g @ r.x + r_load) ** 2)) / int(round(t_end / h))
    return {"step": step, "t_step": t_step, "extra_mse": extra, "uncorrected_extra_mse":
            float(np.sum(r_load ** 2)) / int(round(t_end / h)), "solver_status": int(r.status)}


def batch(spec: dict) -> dict:
    """The floors python/reproduction/reproduce_limits.py reports: the nominal one with its
    achievable check, each changed plant's own floor, and the load step's
    increase (anticipated: correction from 0.2 s before; reacting: from the step)."""
    u_max = spec["u_max"]
    t0 = time.perf_counter()
    nominal = floor(u_max, piece=1e-3, horizon=0.5, check=True)
    own = {"nominal": nominal["mse"]}
    for label, p in spec.get("plants", {}).items():
        own[label] = floor(u_max, p, piece=1e-3, horizon=0.5, check=False)["mse"]
    out = {"nominal": nominal, "own": own}
    if "load" in spec:
        step, t_step = spec["load"]["step"], spec["load"]["t"]
        out["load_anticipated"] = load_step_extra(u_max, step, t_step, pre=0.2, post=0.4)
        out["load_reacting"] = load_step_extra(u_max, step, t_step, pre=0.0, post=0.4)
    out["wall_s"] = time.perf_counter() - t0
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--u-max", type=float, default=50.0)
    ap.add_argument("--study", action="store_true", help="convergence in piece length and horizon")
    ap.add_argument("--load", action="store_true", help="the floor's increase from a 5 N.m load step at 5 s")
    ap.add_argument("--batch", action="store_true", help="read a batch spec (JSON) on stdin, write the floors")
    ap.add_argument("--reference", choices=sorted(REFERENCES), default="sin2t",
                    help="q_d: sin 2t (default) or two-sines, 0.6 sin(1.3 t) + 0.4 sin(3.1 t)")
    ap.add_argument("--h", type=float, default=1e-4, help="sample time (s)")
    ap.add_argument("--piece", type=float, default=5e-4, help="length of the optimised input pieces (s)")
    ap.add_argument("--horizon", type=float, default=1.0, help="optimised horizon (s)")
    args = ap.parse_args()
    ref = REFERENCES[args.reference]
    if args.batch:
        json.dump(batch(json.load(sys.stdin)), sys.stdout)
        return
    if args.load:
        json.dump({"anticipated": load_step_extra(args.u_max, pre=0.2, post=0.4),
                   "reacting": load_step_extra(args.u_max, pre=0.0, post=0.4)}, sys.stdout, indent=1)
        print()
        return
    if args.study:
        for piece, horizon in ((2e-3, 1.0), (1e-3, 1.0), (5e-4, 1.0), (5e-4, 0.5), (5e-4, 2.0),
                               (2e-4, 0.5), (1e-4, 0.4)):
            f = floor(args.u_max, piece=piece, horizon=horizon, ref=ref)
            print(f"piece {piece:.0e} s horizon {horizon:.1f} s: floor MSE {f['mse']:.4e}, "
                  f"achievable {f['achievable_mse']:.4e}, saturated pieces {f['saturated_pieces']} "
                  f"(last ends at {f['last_saturated_t']:.4f} s), {f['wall_s']:.1f} s", flush=True)
        return
    f = floor(args.u_max, h=args.h, piece=args.piece, horizon=args.horizon, ref=ref)
    f["reference"] = args.reference
    json.dump(f, sys.stdout, indent=1)
    print()


if __name__ == "__main__":
    main()
