"""The plant's link side against Pinocchio on the arms of the validation
family (arm-families/families.toml) and on FlexJointArm7: the ME
derivatives equal pin.aba (plus the motor equations) to 1e-9 relative, and
the directional derivatives equal pin.computeABADerivatives, mapped to the
plant's states and inputs, to 1e-8 relative.

Each arm is written by the arm-families binary and built with
`cargo xtask bundle --robot FILE --name ID`; Pinocchio reads the same URDF
itself. The test command checks a seeded handful (FLEXJOINT_FAMILY_ARMS
arms, default 3, one of them with a 2 kg payload); the whole family:

    FLEXJOINT_FAMILY_ARMS=all .venv/bin/python -m pytest tests/python/test_arm_families_pinocchio.py

Mapping of the link rows (der(dq) = q'' = ABA(q, dq, tau) with the joint
torque tau = K (qf - q) - F(dq) - tau_L, F(dq) = Fv dq + Fc tanh(dq / v)):

    d der(dq) / d q     = ddq_dq - Minv K        d der(dq) / d qf    = Minv K
    d der(dq) / d dq    = ddq_dv - Minv F'(dq)   d der(dq) / d dqf   = 0
    d der(dq) / d tau_L = -Minv                  d der(dq) / d u, tau_E = 0

and of the motor rows der(dqf) = (u - B dqf - K (qf - q) - tau_E) / J:
K/J by q, -K/J by qf, -B/J by dqf, 1/J by u, -1/J by tau_E.
"""

from __future__ import annotations

import math
import os
import subprocess
import tomllib
from pathlib import Path

import numpy as np
import pytest

pin = pytest.importorskip("pinocchio")

from fmi_helpers import FMU_DIR, ROOT, Archive, MEDriver, record_agreement  # noqa: E402

ABA_RTOL = 1e-9
JACOBIAN_RTOL = 1e-8
# The family generator: FLEXJOINT_ARM_FAMILIES (cargo xtask test passes the
# debug build it has made with the workspace's features), else cargo builds
# and runs the release binary.
ARM_FAMILIES = (
    [os.environ["FLEXJOINT_ARM_FAMILIES"]] if "FLEXJOINT_ARM_FAMILIES" in os.environ
    else ["cargo", "run", "-q", "--release", "-p", "arm-families", "--"]
)
FAMILY_SIZE = tomllib.loads((ROOT / "arm-families" / "families.toml").read_text())["validation"]["count"]


def family_selection() -> list[tuple[int, float]]:
    """(1-based index in the validation family, payload kg) of the arms to
    check: a seeded handful, or every arm with FLEXJOINT_FAMILY_ARMS=all."""
    want = os.environ.get("FLEXJOINT_FAMILY_ARMS", "3")
    if want == "all":
        return [(k, 0.0) for k in range(1, FAMILY_SIZE + 1)] + [(k, 2.0) for k in range(1, FAMILY_SIZE + 1)]
    picks = np.random.default_rng(2024).choice(FAMILY_SIZE, size=int(want), replace=False) + 1
    return [(int(k), 2.0 if i == 0 else 0.0) for i, k in enumerate(picks)]


def write_family(out: Path, payload: float, limit: int) -> None:
    r = subprocess.run(
        ARM_FAMILIES + ["--family", "validation",
                        "--out", str(out), "--payload", repr(payload), "--limit", str(limit)],
        cwd=ROOT, capture_output=True, text=True,
    )
    assert r.returncode == 0, r.stderr[-3000:]


def bundle(toml: Path, name: str) -> Path:
    """The plant archive of a robot file (`bundle --plant-only`: no controllers to derive)."""
    r = subprocess.run(
        ["cargo", "xtask", "bundle", "--robot", str(toml), "--name", name, "--plant-only"],
        cwd=ROOT, capture_output=True, text=True,
    )
    assert r.returncode == 0, r.stderr[-3000:]
    return FMU_DIR / f"{name}.fmu"


def pin_configuration(model, q):
    """Pinocchio's configuration for joint angles q (a continuous joint is
    stored as (cos q, sin q))."""
    out = []
    for joint, qi in zip(list(model.joints)[1:], q):
        out += [math.cos(qi), math.sin(qi)] if joint.nq == 2 else [qi]
    return np.array(out)


class Reference:
    """The plant's model around Pinocchio's link side, from the archive's
    robot file (drives, payload, g) and URDF."""

    def __init__(self, archive: Archive):
        res = archive.unzip_dir / "resources"
        cfg = tomllib.loads((res / "robot.toml").read_text())
        self.model = pin.buildModelFromUrdf(str(res / cfg["urdf"]))
        n = self.n = self.model.nv
        joints = cfg["joint"]
        assert n == len(joints)
        get = lambda k, d=0.0: np.array([float(j.get(k, d)) for j in joints])  # noqa: E731
        self.K, self.J, self.B, self.Fv, self.Fc = get("K"), get("J"), get("B"), get("Fv"), get("Fc")
        self.veps = float(cfg.get("coulomb_velocity", 1e-3))
        self.model.gravity.linear = np.array([0.0, 0.0, -float(cfg["g"])])
        if "payload" in cfg:
            # A point mass in the last link's frame, which is the last
            # joint's frame in both models.
            p = cfg["payload"]
            body = pin.Inertia(float(p["m"]), np.array(p["com"], dtype=float), np.zeros((3, 3)))
            self.model.appendBodyToJoint(self.model.njoints - 1, body, pin.SE3.Identity())
        self.data = self.model.createData()

    def split(self, x):
        n = self.n
        return x[:n], x[n : 2 * n], x[2 * n : 3 * n], x[3 * n :]

    def torque(self, x, tau_l):
        q, dq, qf, _ = self.split(x)
        return self.K * (qf - q) - self.Fv * dq - self.Fc * np.tanh(dq / self.veps) - tau_l

    def derivatives(self, x, u, tau_l, tau_e):
        q, dq, qf, dqf = self.split(x)
        ddq = pin.aba(self.model, self.data, pin_configuration(self.model, q), dq, self.torque(x, tau_l))
        ddqf = (u - self.B * dqf - self.K * (qf - q) - tau_e) / self.J
        return np.concatenate([dq, ddq, dqf, ddqf])

    def link_jacobian(self, x, tau_l):
        """d der(dq) / d [q, dq, qf, dqf, u, tau_L, tau_E] (n x 7n) from
        computeABADerivatives, by the mapping in the module docstring."""
        n = self.n
        q, dq, _, _ = self.split(x)
        pin.computeABADerivatives(self.model, self.data, pin_configuration(self.model, q), dq, self.torque(x, tau_l))
        minv = np.triu(self.data.Minv) + np.triu(self.data.Minv, 1).T
        slope = self.Fv + self.Fc * (1 - np.tanh(dq / self.veps) ** 2) / self.veps
        z = np.zeros((n, n))
        return (
            np.hstack([
                self.data.ddq_dq - minv * self.K,
                self.data.ddq_dv - minv * slope,
                minv * self.K, z, z, -minv, z,
            ]),
            minv,
        )


def random_point(rng, n):
    x = np.concatenate([rng.uniform(-math.pi, math.pi, n), rng.uniform(-2, 2, n),
                        rng.uniform(-math.pi, math.pi, n), rng.uniform(-2, 2, n)])
    x[2 * n : 3 * n] = x[:n] + rng.uniform(-5e-3, 5e-3, n)
    return x, rng.uniform(-20, 20, n), rng.uniform(-2, 2, n), rng.uniform(-2, 2, n)


def fmu_jacobian(me: MEDriver, archive: Archive) -> np.ndarray:
    """The plant's 4n x 7n Jacobian at the instance's point, one column per
    fmi2GetDirectionalDerivative call (as CVODE asks for it)."""
    vr = archive.vr
    ders = [vr[f"der({s})"] for s in archive.state_names()]
    knowns = [vr[s] for s in archive.state_names() + archive.input_names()]
    return np.column_stack([np.array(me.fmu.getDirectionalDerivative(ders, [k], [1.0])) for k in knowns])


def check_archive(archive: Archive, rng, samples: int) -> tuple[float, float]:
    ref = Reference(archive)
    n = ref.n
    me = MEDriver(archive)
    worst_aba = worst_jac = 0.0
    try:
        for _ in range(samples):
            x, u, tl, te = random_point(rng, n)
            got = me.derivatives(0.0, x, (u, tl, te))
            want = ref.derivatives(x, u, tl, te)
            err = np.max(np.abs(got - want) / np.maximum(np.abs(want), 1.0))
            assert err <= ABA_RTOL, f"{archive.name}: ME derivatives vs pin.aba {err:.3e} at {x.tolist()}"
            worst_aba = max(worst_aba, err)

            jac = fmu_jacobian(me, archive)
            link, minv = ref.link_jacobian(x, tl)
            # Column by column, relative to the column's largest entry.
            scale = np.maximum(np.max(np.abs(link), axis=0), 1.0)
            err = np.max(np.abs(jac[n : 2 * n] - link) / scale)
            assert err <= JACOBIAN_RTOL, (
                f"{archive.name}: d der(dq) vs computeABADerivatives {err:.3e}\n{jac[n:2*n]}\n{link}"
            )
            worst_jac = max(worst_jac, err)
            # The elastic coupling by hand: the spring's columns are M^-1 K
            # (by qf) and cancel it (by q), so their sum is Pinocchio's pure
            # rigid-body d qdd / d q; the motor rows are the drive's constants.
            cancel = jac[n : 2 * n, :n] + jac[n : 2 * n, 2 * n : 3 * n]
            s = max(np.max(np.abs(ref.data.ddq_dq)), 1.0)
            assert np.max(np.abs(cancel - ref.data.ddq_dq)) <= JACOBIAN_RTOL * s
            assert np.allclose(jac[n : 2 * n, 2 * n : 3 * n] / ref.K, minv, rtol=0, atol=JACOBIAN_RTOL * np.max(np.abs(minv)))
            motor = jac[3 * n :]
            for block, want in ((0, ref.K / ref.J), (2, -ref.K / ref.J), (3, -ref.B / ref.J),
                                (4, 1 / ref.J), (6, -1 / ref.J)):
                assert np.allclose(np.diag(motor[:, block * n : (block + 1) * n]), want, rtol=1e-14, atol=0)
            for block in (1, 5):
                assert not motor[:, block * n : (block + 1) * n].any()
            assert np.array_equal(jac[:n, n : 2 * n], np.eye(n))
            assert np.array_equal(jac[2 * n : 3 * n, 3 * n :4 * n], np.eye(n))
    finally:
        me.free()
    return worst_aba, worst_jac


def test_arm7_jacobian_equals_compute_aba_derivatives(tmp_path):
    archive = Archive.extract(FMU_DIR / "FlexJointArm7.fmu", tmp_path / "arm7")
    aba, jac = check_archive(archive, np.random.default_rng(11), samples=10)
    record_agreement("FlexJointArm7 Jacobian vs pin.computeABADerivatives (max rel)", jac)


@pytest.mark.parametrize("index,payload", family_selection())
def test_validation_arm_matches_pinocchio(tmp_path, index, payload):
    write_family(tmp_path / "family", payload, index)
    name = f"ArmV{index:03d}"
    toml = tmp_path / "family" / f"{name}.toml"
    archive_name = f"Test{name}P{int(payload * 10)}"
    plant = bundle(toml, archive_name)
    try:
        archive = Archive.extract(plant, tmp_path / "unzipped")
        aba, jac = check_archive(archive, np.random.default_rng(index), samples=4)
        record_agreement(f"{name} payload {payload} kg: ME derivatives vs pin.aba (max rel)", aba)
        record_agreement(f"{name} payload {payload} kg: Jacobian vs computeABADerivatives (max rel)", jac)
    finally:
        for p in [plant] + list((ROOT / "target" / "ssp").glob(f"{archive_name}_*.ssp")):
            p.unlink(missing_ok=True)
