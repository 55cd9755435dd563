"""Spatial URDF plants against Pinocchio: the ME derivatives of the plant
archives equal Pinocchio's articulated-body algorithm (pin.aba) plus the
motor equations, at random states and inputs, for the shipped 7-joint arm
and for random arms written here (random axes, joint frames, inertias,
fixed joints between and after the moving ones) and built with
`cargo xtask bundle --robot FILE.toml --name ID`. Pinocchio reads the same
URDF itself; nothing of our model is shared with the reference.

Model (README, plant section): with tau = K (qf - q) - Fv dq - Fc tanh(dq /
coulomb_velocity) - tau_L, dq' = ABA(q, dq, tau) with gravity g along -z of
the base, and dqf' = (u - B dqf - K (qf - q) - tau_E) / J.
"""

from __future__ import annotations

import math
import re
import subprocess
from pathlib import Path

import numpy as np
import pytest

pin = pytest.importorskip("pinocchio")

from fmi_helpers import FMU_DIR, ROOT, Archive, MEDriver, record_agreement  # noqa: E402
from fmpy.validation import validate_fmu  # noqa: E402

# Pinocchio models of random arms up to nine joints: left out of `cargo xtask test --quick`.
pytestmark = pytest.mark.slow

RTOL = 1e-9


def pin_configuration(model, q):
    """Pinocchio's configuration vector for joint angles q: a continuous
    (unbounded revolute) joint is stored as (cos q, sin q)."""
    out = []
    for joint, qi in zip(list(model.joints)[1:], q):
        if joint.nq == 2:
            out += [math.cos(qi), math.sin(qi)]
        else:
            out.append(qi)
    return np.array(out)


def reference(model, data, params, g, veps, x, u, tau_l, tau_e):
    n = model.nv
    q, dq, qf, dqf = x[:n], x[n : 2 * n], x[2 * n : 3 * n], x[3 * n :]
    K = np.array([p["K"] for p in params])
    J = np.array([p["J"] for p in params])
    B = np.array([p["B"] for p in params])
    Fv = np.array([p["Fv"] for p in params])
    Fc = np.array([p.get("Fc", 0.0) for p in params])
    model.gravity.linear = np.array([0.0, 0.0, -g])
    tau = K * (qf - q) - Fv * dq - Fc * np.tanh(dq / veps) - tau_l
    ddq = pin.aba(model, data, pin_configuration(model, q), dq, tau)
    ddqf = (u - B * dqf - K * (qf - q) - tau_e) / J
    return np.concatenate([dq, ddq, dqf, ddqf])


def compare(archive: Archive, urdf: Path, toml_text: str, rng, samples: int = 20) -> float:
    import tomllib

    cfg = tomllib.loads(toml_text)
    params = cfg["joint"]
    g = cfg["g"]
    veps = cfg.get("coulomb_velocity", 1e-3)
    model = pin.buildModelFromUrdf(str(urdf))
    data = model.createData()
    n = model.nv
    assert n == len(params) == model.njoints - 1
    me = MEDriver(archive)
    worst = 0.0
    try:
        for _ in range(samples):
            x = np.concatenate(
                [
                    rng.uniform(-math.pi, math.pi, n),
                    rng.uniform(-2, 2, n),
                    rng.uniform(-math.pi, math.pi, n),
                    rng.uniform(-2, 2, n),
                ]
            )
            # Spring deflections of a few mrad, as in use (K ~ 1e4 N m/rad).
            x[2 * n : 3 * n] = x[:n] + rng.uniform(-5e-3, 5e-3, n)
            u, tl, te = rng.uniform(-20, 20, n), rng.uniform(-2, 2, n), rng.uniform(-2, 2, n)
            got = me.derivatives(0.0, x, (u, tl, te))
            want = reference(model, data, params, g, veps, x, u, tl, te)
            scale = np.maximum(np.abs(want), 1.0)
            err = np.max(np.abs(got - want) / scale)
            assert err <= RTOL, (
                f"{archive.name}: max relative error {err:.3e} > {RTOL} at x = {x.tolist()}\n"
                f"FMU {got.tolist()}\nPinocchio {want.tolist()}"
            )
            worst = max(worst, err)
    finally:
        me.free()
    return worst


def test_arm7_derivatives_equal_pinocchio(tmp_path):
    path = FMU_DIR / "FlexJointArm7.fmu"
    archive = Archive.extract(path, tmp_path / "arm7")
    res = archive.unzip_dir / "resources"
    toml_text = (res / "robot.toml").read_text()
    urdf = res / "arm7.urdf"
    assert urdf.read_text() == (ROOT / "robots" / "arm7.urdf").read_text()
    worst = compare(archive, urdf, toml_text, np.random.default_rng(7), samples=40)
    record_agreement("FlexJointArm7 ME derivatives vs pin.aba (max rel)", worst)


# ---------------------------------------------------------------------------
# random arms


def rpy_str(rng) -> str:
    return " ".join(f"{v:.17g}" for v in rng.uniform(-math.pi, math.pi, 3))


def xyz_str(rng, s=0.3) -> str:
    return " ".join(f"{v:.17g}" for v in rng.uniform(-s, s, 3))


def inertial(rng) -> str:
    a, b = rng.uniform(0.005, 0.08, 2)
    c = rng.uniform(abs(a - b) + 1e-4, a + b)
    # Principal moments in a rotated inertial frame: the file states the
    # tensor in that frame (diagonal) plus the frame's rpy, and a general
    # off-diagonal tensor in the loader's other case.
    if rng.uniform() < 0.5:
        return (
            f'<inertial><origin xyz="{xyz_str(rng, 0.15)}" rpy="{rpy_str(rng)}"/>'
            f'<mass value="{rng.uniform(0.3, 4):.17g}"/>'
            f'<inertia ixx="{a:.17g}" ixy="0" ixz="0" iyy="{b:.17g}" iyz="0" izz="{c:.17g}"/></inertial>'
        )
    R = pin.rpy.rpyToMatrix(*rng.uniform(-math.pi, math.pi, 3))
    T = R @ np.diag([a, b, c]) @ R.T
    return (
        f'<inertial><origin xyz="{xyz_str(rng, 0.15)}" rpy="0 0 0"/>'
        f'<mass value="{rng.uniform(0.3, 4):.17g}"/>'
        f'<inertia ixx="{T[0,0]:.17g}" ixy="{T[0,1]:.17g}" ixz="{T[0,2]:.17g}" '
        f'iyy="{T[1,1]:.17g}" iyz="{T[1,2]:.17g}" izz="{T[2,2]:.17g}"/></inertial>'
    )


def random_urdf(rng, n: int) -> str:
    links = ['<link name="base"/>']
    joints = []
    parent = "base"
    k = 0
    movable = 0
    while movable < n:
        k += 1
        child = f"l{k}"
        fixed = movable > 0 and rng.uniform() < 0.25
        links.append(f'<link name="{child}">{inertial(rng)}</link>')
        axis = rng.normal(size=3)
        axis /= np.linalg.norm(axis)
        kind = "fixed" if fixed else ("continuous" if rng.uniform() < 0.3 else "revolute")
        limit = '<limit lower="-3" upper="3" effort="100" velocity="2"/>' if kind == "revolute" else ""
        ax = "" if fixed else f'<axis xyz="{axis[0]:.17g} {axis[1]:.17g} {axis[2]:.17g}"/>'
        joints.append(
            f'<joint name="j{k}" type="{kind}"><parent link="{parent}"/><child link="{child}"/>'
            f'<origin xyz="{xyz_str(rng)}" rpy="{rpy_str(rng)}"/>{ax}{limit}</joint>'
        )
        movable += 0 if fixed else 1
        parent = child
    # A tool frame with mass after the last moving joint, merged into it.
    links.append(f'<link name="tool">{inertial(rng)}</link>')
    joints.append(
        f'<joint name="tool_joint" type="fixed"><parent link="{parent}"/><child link="tool"/>'
        f'<origin xyz="{xyz_str(rng)}" rpy="{rpy_str(rng)}"/></joint>'
    )
    return '<robot name="random">' + "".join(links) + "".join(joints) + "</robot>"


def random_toml(rng, n: int, urdf_name: str) -> str:
    out = [f'urdf = "{urdf_name}"', "g = 9.81", "coulomb_velocity = 0.05"]
    for _ in range(n):
        out += [
            "[[joint]]",
            f"K = {rng.uniform(200, 5000):.17g}",
            f"J = {rng.uniform(0.05, 1):.17g}",
            f"B = {rng.uniform(0, 3):.17g}",
            f"Fv = {rng.uniform(0, 1):.17g}",
            f"Fc = {rng.uniform(0, 0.5):.17g}",
        ]
    return "\n".join(out) + "\n"


def bundle(toml: Path, name: str) -> Path:
    """The plant archive of a robot file (`bundle --plant-only`: no controllers to derive)."""
    r = subprocess.run(
        ["cargo", "xtask", "bundle", "--robot", str(toml), "--name", name, "--plant-only"],
        cwd=ROOT,
        capture_output=True,
        text=True,
    )
    assert r.returncode == 0, r.stderr[-3000:]
    return FMU_DIR / f"{name}.fmu"


@pytest.mark.parametrize("seed,n", [(1, 1), (2, 3), (3, 5), (4, 7), (5, 9)])
def test_random_arm_derivatives_equal_pinocchio(tmp_path, seed, n):
    rng = np.random.default_rng(seed)
    (tmp_path / "arm.urdf").write_text(random_urdf(rng, n))
    toml_text = random_toml(rng, n, "arm.urdf")
    (tmp_path / "arm.toml").write_text(toml_text)
    name = f"TestRandomArm{seed}"
    plant = bundle(tmp_path / "arm.toml", name)
    try:
        archive = Archive.extract(plant, tmp_path / "unzipped")
        problems = validate_fmu(str(plant))
        assert not problems, problems
        worst = compare(archive, tmp_path / "arm.urdf", toml_text, rng)
        record_agreement(f"random arm n={n} ME derivatives vs pin.aba (max rel)", worst)
    finally:
        # The bundler also writes the robot's SSP system (target/ssp/ID_Loop.ssp).
        for p in [plant] + list((ROOT / "target" / "ssp").glob(f"{name}_*.ssp")):
            p.unlink(missing_ok=True)


@pytest.mark.parametrize(
    "edit,words",
    [
        (lambda u, t: (re.sub('type="(revolute|continuous)"', 'type="prismatic"', u, count=1), t), ["prismatic", "joint j1"]),
        (lambda u, t: (u, t + "[[joint]]\nK = 1.0\nJ = 1.0\nB = 0.0\nFv = 0.0\n"), ["movable joints", "[[joint]] tables"]),
        (lambda u, t: (u.replace('izz="', 'izz="-', 1), t), ["positive definite", "link l1"]),
    ],
)
def test_bad_robot_files_are_refused_by_the_bundler(tmp_path, edit, words):
    rng = np.random.default_rng(0)
    urdf = random_urdf(rng, 3)
    toml_text = random_toml(rng, 3, "arm.urdf")
    urdf, toml_text = edit(urdf, toml_text)
    (tmp_path / "arm.urdf").write_text(urdf)
    (tmp_path / "arm.toml").write_text(toml_text)
    r = subprocess.run(
        ["cargo", "xtask", "bundle", "--robot", str(tmp_path / "arm.toml"), "--name", "TestBadArm"],
        cwd=ROOT,
        capture_output=True,
        text=True,
    )
    assert r.returncode != 0
    assert "panicked" not in r.stderr, r.stderr
    for w in words:
        assert w in r.stderr, r.stderr[-2000:]
    assert not (FMU_DIR / "TestBadArm.fmu").exists()
