"""The RnnDsc archives' two laws as parameter sets.

An RnnDsc archive runs the real-loop law (`law = 1`, the singular-perturbation
RNN-DSC, sampled output, a finite `u_max[i]`) with its defaults; the paper's
law is `law = 2`, and the paper's runs also lift the torque limit
(`u_max[i] = INF`): that is what `paper_law` returns.

    from flexjoint_fmu.laws import paper_law
    params = {**paper_law(), "paper.gamma": 0.2, "seed": 3}

`printed()` is the paper's law in the configuration its section 5 prints,
and `PRINTED_PLANT` the plant that configuration is run on.
"""

from __future__ import annotations

import math

#: The law selector's values (the archives' Integer parameter `law`).
REAL_LOOP, PAPER = 1, 2


def paper_law(n: int = 1) -> dict:
    """The paper's RNN-DSC on `n` joints as published: `law = 2` and no torque
    limit on any joint (the other `paper.*` parameters keep their defaults)."""
    return {"law": PAPER, **{f"u_max[{i}]": math.inf for i in range(1, n + 1)}}


def limit(u_max: float, n: int = 1) -> dict:
    """`u_max[i] = u_max` on every one of `n` joints."""
    return {f"u_max[{i}]": float(u_max) for i in range(1, n + 1)}


def printed(n: int = 1) -> dict:
    """The paper's printed configuration (section 5) in the FMU's parameter
    names: tau2 = tau3 = tau4 = 0.05, Gamma1 = Gamma2 = 1000 on every weight,
    10 hidden neurons, weights random in [-1, 1], no projection, the filters
    started at the reference. No loop-lost check (`e_max = INF`: the paper's
    law has none), so a run goes on until the law's own state overflows and
    the FMU refuses the step."""
    return {
        **paper_law(n), "e_max": math.inf,
        "paper.tau2": 0.05, "paper.tau3": 0.05, "paper.tau4": 0.05,
        "paper.Gamma1": 1000.0, "paper.Gamma2": 1000.0,
        "paper.gain_omega": 1.0, "paper.gain_vartheta": 1.0, "paper.gain_alpha": 1.0,
        "paper.alpha_max": math.inf, "paper.omega_max": math.inf,
        "paper.init_omega": 1.0, "paper.init_vartheta": 1.0, "paper.init_alpha": 1.0,
        "paper.hidden": 10, "paper.filter_init": 1,
    }


#: The plant of the printed runs: without its velocity bound (`max_velocity`,
#: 1000 rad/s by default, past which the plant refuses the step), which the
#: printed law passes within 0.2 s; the run goes on to where the law's own
#: state overflows, the failure that configuration is reported for.
PRINTED_PLANT = {"max_velocity": math.inf}


def paper_noise_gain(gamma: float, tau: float, h: float) -> float:
    """The leading-order gain from white link-velocity noise to the torque of
    the paper's law (N.m per rad/s of the noise's sigma), derived by hand on
    its path dq -> c s2 -> (x3bar - x3d) / tau3 -> x4d -> c s4, with
    c = 0.5 + 0.5 / gamma^2 and the first-order filter of time constant `tau`
    discretised at step `h` (pole a = 1 - exp(-h / tau)): c^2 sqrt(a / (2 - a)) / tau."""
    c = 0.5 + 0.5 / gamma**2
    a = 1.0 - math.exp(-h / tau)
    return c * c * math.sqrt(a / (2.0 - a)) / tau
