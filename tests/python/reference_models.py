"""Independent reference models of the flexible-joint robot plant.

Everything here is written from the published equations and the numbers in
the FMU interface contract (/work/shared/fmu-interface.md), in plain numpy,
without reading, importing or mirroring the Rust code (which uses the
articulated-body algorithm for n links; this file uses the closed-form
single-link equations (50)-(51) of the paper and the textbook closed-form
planar 2R manipulator equations).

Model (n links, planar chain, gravity along -y, relative joint angles,
q = 0 hanging straight down):

    M(q) q'' + V(q, q') q' + G(q) + F(q') + K q + tau_L = K qf
    J qf'' + B qf' + K (qf - q) + tau_E = u

with F(q') = Fv q' + Fc tanh(q' / coulomb_velocity) per joint.

The state layout is the contract's x = [q(1..n), dq(1..n), qf(1..n), dqf(1..n)].
"""

from __future__ import annotations

import math
import tomllib
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Callable, Sequence

import numpy as np
from scipy.integrate import solve_ivp

# Velocity scale of the smoothed Coulomb friction, as documented in the
# FMU's model description (only matters when Fc != 0).
DEFAULT_COULOMB_VELOCITY = 1e-3

LINK_PARAMETERS = ("m", "l", "lc", "I", "K", "J", "B", "Fv", "Fc")


@dataclass(frozen=True)
class Link:
    m: float  # link mass, kg
    l: float  # link length (joint i to joint i+1), m
    lc: float  # joint i to the centre of mass, m
    I: float  # inertia about the centre of mass, kg m^2
    K: float  # joint stiffness, N m / rad
    J: float  # motor inertia, kg m^2
    B: float  # motor-side viscous damping, N m s / rad
    Fv: float  # link-side viscous friction, N m s / rad
    Fc: float = 0.0  # link-side (smoothed) Coulomb friction, N m


@dataclass(frozen=True)
class Robot:
    links: tuple[Link, ...]
    g: float = 9.8
    coulomb_velocity: float = DEFAULT_COULOMB_VELOCITY

    @property
    def n(self) -> int:
        return len(self.links)

    def with_values(self, values: dict[str, float]) -> "Robot":
        """A copy with FMI-named parameters replaced: {'K[1]': 60, 'g': 9.81}.

        Names that are not parameters (state start values such as 'q[1]')
        are ignored, so one start-value dictionary can feed both the FMU and
        the reference.
        """
        links = list(self.links)
        robot = self
        for name, value in values.items():
            if "[" in name:
                base, idx = name[:-1].split("[")
                if base not in LINK_PARAMETERS:
                    continue
                i = int(idx) - 1
                links[i] = replace(links[i], **{base: float(value)})
            elif name in ("g", "coulomb_velocity"):
                robot = replace(robot, **{name: float(value)})
        return replace(robot, links=tuple(links))

    def parameter_values(self) -> dict[str, float]:
        """FMI-named parameter values of this robot."""
        out = {}
        for i, link in enumerate(self.links, start=1):
            for p in LINK_PARAMETERS:
                out[f"{p}[{i}]"] = getattr(link, p)
        out["g"] = self.g
        out["coulomb_velocity"] = self.coulomb_velocity
        return out


ROBOTS_DIR = Path(__file__).resolve().parents[2] / "robots"


def robot_file(path: Path) -> Robot:
    """A robot file of robots/ (the plant FMU's format) as the reference model's Robot."""
    with open(path, "rb") as f:
        data = tomllib.load(f)
    links = tuple(
        Link(m=t["m"], l=t["l"], lc=t["lc"], I=t["I"], K=t["K"], J=t["J"], B=t.get("B", 0.0),
             Fv=t.get("Fv", 0.0), Fc=t.get("Fc", 0.0))
        for t in data["link"]
    )
    return Robot(links=links, g=data["g"],
                 coulomb_velocity=data.get("coulomb_velocity", DEFAULT_COULOMB_VELOCITY))


# The paper's single-link robot (section 5): I + m lc^2 = 0.09 + 0.01 = 0.1.
PAPER_SINGLE_LINK = robot_file(ROBOTS_DIR / "paper-single-link.toml")

# Two-link preset after Ge, Lee & Harris (1998).
TWO_LINK = robot_file(ROBOTS_DIR / "two-link.toml")


def split_state(x: np.ndarray, n: int):
    x = np.asarray(x, dtype=float)
    return x[0:n], x[n : 2 * n], x[2 * n : 3 * n], x[3 * n : 4 * n]


def link_friction(robot: Robot, dq: np.ndarray) -> np.ndarray:
    """F(q') = Fv q' + Fc tanh(q' / coulomb_velocity), per joint."""
    fv = np.array([lk.Fv for lk in robot.links])
    fc = np.array([lk.Fc for lk in robot.links])
    return fv * dq + fc * np.tanh(dq / robot.coulomb_velocity)


def single_link_link_acceleration(robot: Robot, q, dq, qf, tau_l) -> float:
    """The paper's equation (50) solved for q'':

    (I + m lc^2) q'' + m g lc sin q + F(q') + K q + tau_L = K qf
    """
    (lk,) = robot.links
    inertia = lk.I + lk.m * lk.lc**2
    fric = lk.Fv * dq + lk.Fc * math.tanh(dq / robot.coulomb_velocity)
    return (lk.K * (qf - q) - lk.m * robot.g * lk.lc * math.sin(q) - fric - tau_l) / inertia


def two_link_terms(robot: Robot, q: np.ndarray, dq: np.ndarray):
    """Closed-form planar 2R manipulator: M(q), C(q, q') q' and G(q).

    M11 = I1 + I2 + m1 lc1^2 + m2 (l1^2 + lc2^2 + 2 l1 lc2 cos q2)
    M12 = I2 + m2 (lc2^2 + l1 lc2 cos q2)
    M22 = I2 + m2 lc2^2
    h   = -m2 l1 lc2 sin q2
    C q' = [h q2' (2 q1' + q2'), -h q1'^2]
    G1  = (m1 lc1 + m2 l1) g sin q1 + m2 lc2 g sin(q1 + q2)
    G2  = m2 lc2 g sin(q1 + q2)
    (q = 0 hanging down, gravity along -y, relative angles).
    """
    l1_, l2_ = robot.links
    m1, m2 = l1_.m, l2_.m
    I1, I2 = l1_.I, l2_.I
    lc1, lc2 = l1_.lc, l2_.lc
    l1 = l1_.l
    g = robot.g
    q1, q2 = q
    dq1, dq2 = dq
    c2, s2 = math.cos(q2), math.sin(q2)
    m11 = I1 + I2 + m1 * lc1**2 + m2 * (l1**2 + lc2**2 + 2 * l1 * lc2 * c2)
    m12 = I2 + m2 * (lc2**2 + l1 * lc2 * c2)
    m22 = I2 + m2 * lc2**2
    M = np.array([[m11, m12], [m12, m22]])
    h = -m2 * l1 * lc2 * s2
    Cdq = np.array([h * dq2 * (2 * dq1 + dq2), -h * dq1**2])
    G = np.array(
        [
            (m1 * lc1 + m2 * l1) * g * math.sin(q1) + m2 * lc2 * g * math.sin(q1 + q2),
            m2 * lc2 * g * math.sin(q1 + q2),
        ]
    )
    return M, Cdq, G


def two_link_link_acceleration(robot: Robot, q, dq, qf, tau_l) -> np.ndarray:
    M, Cdq, G = two_link_terms(robot, q, dq)
    K = np.array([lk.K for lk in robot.links])
    rhs = K * (qf - q) - Cdq - G - link_friction(robot, dq) - tau_l
    # 2x2 solve by Cramer's rule (M is symmetric positive definite).
    det = M[0, 0] * M[1, 1] - M[0, 1] * M[1, 0]
    return np.array(
        [
            (M[1, 1] * rhs[0] - M[0, 1] * rhs[1]) / det,
            (M[0, 0] * rhs[1] - M[1, 0] * rhs[0]) / det,
        ]
    )


def motor_acceleration(robot: Robot, q, qf, dqf, u, tau_e) -> np.ndarray:
    """J qf'' + B qf' + K (qf - q) + tau_E = u, solved for qf''."""
    J = np.array([lk.J for lk in robot.links])
    B = np.array([lk.B for lk in robot.links])
    K = np.array([lk.K for lk in robot.links])
    return (u - tau_e - B * dqf - K * (qf - q)) / J


def rhs(robot: Robot, x, u, tau_l, tau_e) -> np.ndarray:
    """dx/dt for x = [q, dq, qf, dqf] and the inputs (length-n arrays)."""
    n = robot.n
    q, dq, qf, dqf = split_state(x, n)
    u = np.broadcast_to(np.asarray(u, dtype=float), (n,))
    tau_l = np.broadcast_to(np.asarray(tau_l, dtype=float), (n,))
    tau_e = np.broadcast_to(np.asarray(tau_e, dtype=float), (n,))
    if n == 1:
        ddq = np.array([single_link_link_acceleration(robot, q[0], dq[0], qf[0], tau_l[0])])
    elif n == 2:
        ddq = two_link_link_acceleration(robot, q, dq, qf, tau_l)
    else:
        raise NotImplementedError("reference models exist for n = 1 and n = 2 only")
    ddqf = motor_acceleration(robot, q, qf, dqf, u, tau_e)
    return np.concatenate([dq, ddq, dqf, ddqf])


InputFn = Callable[[float], tuple]  # t -> (u, tau_L, tau_E), each length n


def simulate_continuous(
    robot: Robot,
    x0: Sequence[float],
    t_eval: np.ndarray,
    inputs: InputFn,
    method: str = "DOP853",
    rtol: float = 1e-12,
    atol: float = 1e-12,
) -> np.ndarray:
    """Integrates with inputs evaluated continuously in time.

    Returns the states at t_eval, shape (len(t_eval), 4 n).
    """
    sol = solve_ivp(
        lambda t, x: rhs(robot, x, *inputs(t)),
        (float(t_eval[0]), float(t_eval[-1])),
        np.asarray(x0, dtype=float),
        method=method,
        rtol=rtol,
        atol=atol,
        t_eval=t_eval,
    )
    assert sol.success, sol.message
    return sol.y.T


def simulate_zoh(
    robot: Robot,
    x0: Sequence[float],
    times: np.ndarray,
    inputs: InputFn,
    rtol: float = 1e-12,
    atol: float = 1e-12,
) -> np.ndarray:
    """Integrates with the inputs held constant over each [t_k, t_k+1]
    at their value at t_k (zero-order hold, as a co-simulation master that
    sets u at t_k and calls doStep(t_k, h)). Each interval is integrated
    separately (DOP853), so the input discontinuities fall on step ends.

    Returns the states at `times`, shape (len(times), 4 n).
    """
    x = np.asarray(x0, dtype=float)
    out = np.empty((len(times), x.size))
    out[0] = x
    for k in range(len(times) - 1):
        u, tl, te = (np.asarray(v, dtype=float) for v in inputs(times[k]))
        sol = solve_ivp(
            lambda t, y: rhs(robot, y, u, tl, te),
            (float(times[k]), float(times[k + 1])),
            x,
            method="DOP853",
            rtol=rtol,
            atol=atol,
        )
        assert sol.success, sol.message
        x = sol.y[:, -1]
        out[k + 1] = x
    return out


def rk4_step(robot: Robot, x, u, tau_l, tau_e, h: float) -> np.ndarray:
    """One classical Runge-Kutta step with constant inputs."""
    f = lambda y: rhs(robot, y, u, tau_l, tau_e)  # noqa: E731
    k1 = f(x)
    k2 = f(x + 0.5 * h * k1)
    k3 = f(x + 0.5 * h * k2)
    k4 = f(x + h * k3)
    return x + (h / 6.0) * (k1 + 2 * k2 + 2 * k3 + k4)


def rk4_interval(robot: Robot, x, u, tau_l, tau_e, h: float, substeps: int) -> np.ndarray:
    """`substeps` equal classical RK4 steps across an interval of length h."""
    x = np.asarray(x, dtype=float)
    hs = h / substeps
    for _ in range(substeps):
        x = rk4_step(robot, x, u, tau_l, tau_e, hs)
    return x
