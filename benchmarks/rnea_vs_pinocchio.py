"""Cross-check of coopsim's batched RNEA against pinocchio.

Builds the same arm in pinocchio from the DH table (standard or modified) with the
same link inertias, reflected rotor inertia (pinocchio's ``armature``), gravity and
a wrench at the tool, evaluates both on random samples and reports the largest
torque difference, and the time per sample of each (median of repeats).

Run alone: ``.venv-bench/bin/python benchmarks/rnea_vs_pinocchio.py [--quick]``
(pinocchio, PyPI ``pin``, is in benchmarks/requirements.txt).
"""

from __future__ import annotations

import contextlib
import dataclasses
import os
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))

from _harness import (Row, Section, median_time, optional_import, rot_x, rot_z,  # noqa: E402
                      skipped, trans)

from coopsim import _native  # noqa: E402
from coopsim.dynamics.rnea import BlockDynamics, inverse_dynamics  # noqa: E402
from coopsim.fileio.model_file import load_model  # noqa: E402
from coopsim.robots.model import MODIFIED, PRISMATIC, REVOLUTE, STANDARD, RobotModel  # noqa: E402


@contextlib.contextmanager
def _numpy_kernels():
    old = os.environ.get(_native.ENV_SWITCH)
    os.environ[_native.ENV_SWITCH] = "0"
    try:
        yield
    finally:
        if old is None:
            del os.environ[_native.ENV_SWITCH]
        else:
            os.environ[_native.ENV_SWITCH] = old


def _se3(pin, X):
    X = np.asarray(X, dtype=float)
    return pin.SE3(X[:3, :3].copy(), X[:3, 3].copy())


def pinocchio_model(pin, model: RobotModel, motor_inertia: bool = True):
    """A pinocchio model of ``model`` built from its DH table.

    Joint frame J_i = J_{i-1} S_{i-1} P_i joint_i(q_i), link frame i = J_i S_i, with
    standard DH: P_i = Rz(theta_i), S_i = Tz(d_i) Tx(a_i) Rx(alpha_i); modified DH:
    P_i = Rx(alpha_i) Tx(a_i) Rz(theta_i) Tz(d_i), S_i = I; S_0 = X_base.
    Returns ``(pin_model, S_n @ X_tool)`` (tool frame in the last joint frame).
    """
    pm = pin.Model()
    parent = 0
    S_prev = np.asarray(model.X_base, dtype=float)
    for i in range(model.n):
        if model.modified:
            P = rot_x(model.alpha[i]) @ trans(x=model.a[i]) @ rot_z(model.theta[i]) \
                @ trans(z=model.d[i])
            S = np.eye(4)
        else:
            P = rot_z(model.theta[i])
            S = trans(z=model.d[i]) @ trans(x=model.a[i]) @ rot_x(model.alpha[i])
        if model.joint_types[i] == PRISMATIC:
            # standard DH: the offset d_i is in S_i; the joint adds q along z.
            jm = pin.JointModelPZ()
        else:
            jm = pin.JointModelRZ()
        jid = pm.addJoint(parent, jm, _se3(pin, S_prev @ P), f"j{i + 1}")
        com_J = S[:3, :3] @ model.link_com[i] + S[:3, 3]
        I_J = S[:3, :3] @ model.link_inertia[i] @ S[:3, :3].T
        pm.appendBodyToJoint(jid, pin.Inertia(float(model.link_mass[i]), com_J, I_J),
                             pin.SE3.Identity())
        parent = jid
        S_prev = S
    if motor_inertia:
        pm.armature = np.asarray(model.gear_ratio ** 2 * model.motor_inertia, dtype=float)
    return pm, S_prev @ model.X_tool


def pinocchio_setup(pin, model, q, g, f_tool):
    """pinocchio model, data and per-sample external forces for :func:`pinocchio_rnea`.

    The tool wrench (base coordinates, moment about the tool point) becomes a force on
    the last joint's body in that joint's local frame, as ``pin.rnea`` expects.
    """
    pm, X_JT = pinocchio_model(pin, model)
    pm.gravity = pin.Motion(np.concatenate([g, np.zeros(3)]))
    data = pm.createData()
    n = model.n
    fexts = []
    for k in range(len(q)):
        pin.forwardKinematics(pm, data, q[k])
        oMn = data.oMi[n]
        R = oMn.rotation
        p_tool = oMn.translation + R @ X_JT[:3, 3]
        f, m_tool = f_tool[k, :3], f_tool[k, 3:]
        m_o = m_tool + np.cross(p_tool - oMn.translation, f)   # about joint n's origin
        fext = pin.StdVec_Force()
        for _ in range(pm.njoints):
            fext.append(pin.Force.Zero())
        fext[n] = pin.Force(R.T @ f, R.T @ m_o)
        fexts.append(fext)
    return pm, data, fexts


def pinocchio_rnea(pin, pm, data, q, qd, qdd, fexts):
    """Torques ``(N, n)`` from pinocchio, one sample at a time (its API is per sample)."""
    out = np.empty_like(q)
    for k in range(len(q)):
        out[k] = pin.rnea(pm, data, q[k], qd[k], qdd[k], fexts[k])
    return out


def random_arm(rng, modified: bool) -> RobotModel:
    """A 6-joint arm with one prismatic joint and random inertial data."""
    n = 6
    types = tuple(PRISMATIC if i == 2 else REVOLUTE for i in range(n))
    A = rng.normal(size=(n, 3, 3))
    inertia = 0.02 * (A @ np.swapaxes(A, 1, 2) + 0.1 * np.eye(3))
    X_base = np.eye(4)
    X_base[:3, 3] = rng.normal(scale=0.1, size=3)
    X_tool = np.eye(4)
    X_tool[:3, 3] = [0.01, -0.02, 0.08]
    return RobotModel(
        name="random", joint_names=tuple(f"q{i + 1}" for i in range(n)), joint_types=types,
        a=rng.uniform(-0.3, 0.3, n), alpha=rng.uniform(-np.pi, np.pi, n),
        d=rng.uniform(-0.2, 0.2, n), theta=rng.uniform(-np.pi, np.pi, n),
        q_min=-np.full(n, np.pi), q_max=np.full(n, np.pi), qd_max=np.full(n, np.inf),
        tau_max=np.full(n, np.inf), link_mass=rng.uniform(0.5, 5.0, n),
        link_com=rng.normal(scale=0.1, size=(n, 3)), link_inertia=inertia,
        link_radius=np.full(n, 0.05), gear_ratio=rng.uniform(20, 100, n),
        encoder_counts=np.full(n, 1000.0), motor_inertia=rng.uniform(0, 1e-4, n),
        viscous_friction=np.zeros(n), coulomb_friction=np.zeros(n), X_base=X_base,
        X_tool=X_tool, convention=MODIFIED if modified else STANDARD)


def _samples(model, n_samples, rng):
    n = model.n
    q = rng.uniform(-np.pi, np.pi, (n_samples, n))
    qd = rng.normal(scale=1.0, size=(n_samples, n))
    qdd = rng.normal(scale=3.0, size=(n_samples, n))
    g = rng.normal(size=3)
    g *= 9.81 / np.linalg.norm(g)
    f_tool = rng.normal(scale=[20, 20, 20, 2, 2, 2], size=(n_samples, 6))
    return q, qd, qdd, g, f_tool


def arms(rng) -> list[tuple[str, RobotModel]]:
    """The arms compared: both shipped models, and random arms with a prismatic joint."""
    puma = load_model("puma560")
    return [("rhino_xr3", load_model("rhino_xr3")), ("puma560", puma),
            ("puma560 no rotors", dataclasses.replace(puma, motor_inertia=np.zeros(puma.n))),
            ("random std DH", random_arm(rng, modified=False)),
            ("random mod DH", random_arm(rng, modified=True))]


def run(n: int = 2000, n_loop: int = 500, repeats: int = 5, seed: int = 0,
        pin=None) -> Section:
    """Compare on ``n`` random samples per arm; time pinocchio's loop on ``n_loop``."""
    sec = Section("Inverse dynamics (RNEA): coopsim batch vs pinocchio")
    pin = pin or optional_import("pinocchio")
    rng = np.random.default_rng(seed)
    for name, model in arms(rng):
        case = f"RNEA {name}"
        q, qd, qdd, g, f = _samples(model, n, rng)

        def ours(q=q, qd=qd, qdd=qdd, g=g, f=f, model=model):
            return inverse_dynamics(model, q, qd, qdd, g, f_tool=f, friction=False)

        tau = ours()
        sec.rows.append(Row("dynamics", case, "coopsim batch", n=n,
                            per_item=median_time(ours, repeats) / n,
                            note=f"{model.n} joints, {model.convention} DH, "
                                 f"{_native.kind()} kernels"))
        # as the dynamics stage runs it: prepared once per model, blocks into one array
        prepared = BlockDynamics(model, g, friction=False)
        out = np.empty_like(q)

        def blocks(q=q, qd=qd, qdd=qdd, f=f, prepared=prepared, out=out):
            for lo in range(0, len(q), 4096):
                sl = slice(lo, lo + 4096)
                prepared(q[sl], qd[sl], qdd[sl], f[sl], out=out[sl])
            return out

        tau_b = blocks().copy()
        sec.rows.append(Row("dynamics", case, "coopsim blocks", n=n,
                            per_item=median_time(blocks, repeats) / n,
                            baseline="coopsim batch",
                            max_diff=float(np.abs(tau - tau_b).max()), diff_unit="N m",
                            note="rnea.BlockDynamics, as evaluate_dynamics calls it"))
        if _native.kind() == "compiled":        # the numpy twin, side by side
            with _numpy_kernels():
                tau_np = ours()
                t_np = median_time(ours, repeats) / n
            sec.rows.append(Row("dynamics", case, "coopsim numpy", n=n, per_item=t_np,
                                baseline="coopsim batch",
                                max_diff=float(np.abs(tau - tau_np).max()), diff_unit="N m",
                                note="COOPSIM_NATIVE=0 (numpy RNEA on numpy frames)"))
        if pin is None:
            sec.rows.append(skipped("dynamics", case, "pinocchio loop",
                                    "pinocchio (PyPI: pin) not importable"))
            continue
        pm, data, fexts = pinocchio_setup(pin, model, q, g, f)
        tau_pin = pinocchio_rnea(pin, pm, data, q, qd, qdd, fexts)
        k = min(n_loop, n)
        t_pin = median_time(lambda: pinocchio_rnea(pin, pm, data, q[:k], qd[:k], qdd[:k],
                                                   fexts[:k]), repeats)
        diff = float(np.abs(tau - tau_pin).max())
        scale = float(np.abs(tau_pin).max())
        sec.rows.append(Row("dynamics", case, "pinocchio loop", n=k, per_item=t_pin / k,
                            baseline="coopsim batch", max_diff=diff, diff_unit="N m",
                            note=f"max |tau| {scale:.3g} N m, relative {diff / scale:.1e}"))
    sec.notes.append("random q, qd, qdd, gravity direction and tool wrench per sample; "
                     "friction off, rotor inertia as pinocchio armature; the pinocchio "
                     "time is its pin.rnea loop alone (external forces built beforehand)")
    return sec


def main(quick: bool = False) -> Section:
    from _harness import print_section
    kw = dict(n=500, n_loop=200, repeats=3) if quick else {}
    sec = run(**kw)
    print_section(sec)
    return sec


if __name__ == "__main__":
    from _harness import exit_on_help
    exit_on_help(__doc__)
    main(quick="--quick" in sys.argv)
