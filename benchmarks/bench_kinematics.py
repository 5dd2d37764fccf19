"""Kinematics side by side (issue 2): FK, Jacobian and IK of the Rhino XR-3.

coopsim's batch kernels against the tools a user would pick instead, in one run:

- roboticstoolbox-python: ``DHRobot.fkine`` / ``DHRobot.jacob0`` on the Rhino built as a
  ``DHRobot`` from the model's DH table (``a, alpha, d, theta``), its compiled
  ``robot.ets().fkine`` / ``ets().jacob0``, and ``ikine_LM`` with a 5-DOF mask;
- pinocchio: a per-configuration loop of ``forwardKinematics`` + ``updateFramePlacement``
  and ``computeFrameJacobian`` on the same arm built with ``pin.Model.addJoint``.

Every tool's result is compared with coopsim's (largest difference reported) before its
time is trusted. Slow per-sample tools run on fewer configurations; all times are per
configuration (median of repeats).

Run alone: ``python benchmarks/bench_kinematics.py [--quick]``.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))

from _harness import (Row, Section, median_time, optional_import, max_abs_diff,  # noqa: E402
                      numpy_kernels, pending, rot_x, rot_z, skipped, trans)

from coopsim import _native  # noqa: E402
from coopsim.robots import forward_kinematics, geometric_jacobian, load_model  # noqa: E402

GROUP = "kinematics"
FK, JAC, IK = "FK tool pose", "Jacobian (6 x n)", "IK (5-DOF: position + approach)"
COOPSIM = "coopsim batch"
COOPSIM_NUMPY = "coopsim batch, numpy kernels"
CLOSED, NUMERIC = "coopsim closed form", "coopsim numerical (DLS)"
RTB_MASK_5DOF = [1, 1, 1, 1, 1, 0]   # vx vy vz wx wy (base frame); wz left free
#: ikine_LM stops when E = 1/2 e^T W e < tol. Its default 1e-6 leaves errors of about
#: 1 mm / 0.02 rad; 1e-20 (|e| < 1.4e-10) makes its answers comparable with coopsim's.
RTB_TOL = 1e-20


# --- the same arm in the other tools ----------------------------------------------

def rtb_robot(model, rtb=None):
    """``model`` as a roboticstoolbox ``DHRobot`` (same DH table, base and tool)."""
    rtb = rtb or optional_import("roboticstoolbox")
    from spatialmath import SE3
    links = []
    for i in range(model.n):
        kw = dict(a=model.a[i], alpha=model.alpha[i], qlim=[model.q_min[i], model.q_max[i]])
        if model.is_revolute[i]:
            cls = rtb.RevoluteMDH if model.modified else rtb.RevoluteDH
            links.append(cls(d=model.d[i], offset=model.theta[i], **kw))
        else:
            cls = rtb.PrismaticMDH if model.modified else rtb.PrismaticDH
            links.append(cls(theta=model.theta[i], offset=model.d[i], **kw))
    return rtb.DHRobot(links, name=model.name, base=SE3(model.X_base, check=False),
                       tool=SE3(model.X_tool, check=False))


def pin_model(model, pin=None):
    """``model`` as a pinocchio ``Model`` built joint by joint from its DH table.

    Returns ``(pin_model, tool_frame_id)``. Standard DH: joint i turns about z of DH
    frame i-1, so joint 1 sits at ``X_base`` and joint i+1 at ``A_i(q_i = 0)`` in joint
    i's frame. Modified DH: joint i sits at ``Rx(alpha) Tx(a) Rz(theta) Tz(d)`` in joint
    i-1's frame (``Rz(q)`` commutes with ``Tz(d)``). The tool frame hangs off the last
    joint. Inertias are zero: only kinematics is compared here.
    """
    pin = pin or optional_import("pinocchio")
    pm = pin.Model()
    parent, placement = 0, np.asarray(model.X_base, dtype=float)
    for i in range(model.n):
        rev = model.is_revolute[i]
        if model.modified:
            placement = placement @ rot_x(model.alpha[i]) @ trans(x=model.a[i]) \
                @ rot_z(model.theta[i]) @ trans(z=model.d[i])
        jtype = pin.JointModelRZ() if rev else pin.JointModelPZ()
        jid = pm.addJoint(parent, jtype, pin.SE3(placement), f"joint{i + 1}")
        pm.appendBodyToJoint(jid, pin.Inertia.Zero(), pin.SE3.Identity())
        parent = jid
        if model.modified:
            placement = np.eye(4)
        else:
            placement = rot_z(model.theta[i]) @ trans(z=model.d[i]) \
                @ trans(x=model.a[i]) @ rot_x(model.alpha[i])
    fid = pm.addFrame(pin.Frame("tool", parent, 0, pin.SE3(placement @ model.X_tool),
                                pin.FrameType.OP_FRAME))
    return pm, fid


def pin_fk_loop(pm, fid, q, pin):
    """Tool poses ``(N, 4, 4)`` by a per-configuration pinocchio loop."""
    data = pm.createData()
    out = np.empty((len(q), 4, 4))
    for k in range(len(q)):
        pin.forwardKinematics(pm, data, q[k])
        out[k] = pin.updateFramePlacement(pm, data, fid).homogeneous
    return out


def pin_jacobian_loop(pm, fid, q, pin):
    """Tool Jacobians ``(N, 6, n)`` ``[v; omega]`` in the base frame, per configuration."""
    data = pm.createData()
    out = np.empty((len(q), 6, pm.nv))
    frame = pin.LOCAL_WORLD_ALIGNED   # tool-point velocity, axes of the base (= world)
    for k in range(len(q)):
        out[k] = pin.computeFrameJacobian(pm, data, q[k], fid, frame)
    return out


def rtb_fkine(robot, q):
    """``DHRobot.fkine`` on a batch; poses ``(N, 4, 4)``."""
    return np.asarray(robot.fkine(q).A).reshape(len(q), 4, 4)


def rtb_ets_fkine(ets, q):
    return np.asarray(ets.fkine(q).A).reshape(len(q), 4, 4)


def rtb_ikine_lm(robot, X_BT, seeds):
    """``ikine_LM`` per target with the 5-DOF mask; ``(q (N, n), success (N,))``."""
    from spatialmath import SE3
    q = np.empty(seeds.shape)
    ok = np.empty(len(seeds), dtype=bool)
    for k in range(len(seeds)):
        sol = robot.ikine_LM(SE3(X_BT[k], check=False), q0=seeds[k], mask=RTB_MASK_5DOF,
                             tol=RTB_TOL)
        q[k], ok[k] = sol.q, sol.success
    return q, ok


def position_axis_error(X, Y) -> float:
    """Largest position (m) or approach-axis (unit vector) difference of two pose batches."""
    return max(max_abs_diff(X[:, :3, 3], Y[:, :3, 3]), max_abs_diff(X[:, :3, 2], Y[:, :3, 2]))


def find_ik():
    """coopsim's IK entry points ``(closed_form, numerical)``; None where not written yet."""
    rhino = optional_import("coopsim.robots.ik_rhino")
    numeric = optional_import("coopsim.robots.ik_numeric")
    return (getattr(rhino, "rhino_ik", None) if rhino else None,
            getattr(numeric, "ik_dls", None) if numeric else None)


# --- the benchmark ------------------------------------------------------------------

def run(n: int = 100_000, n_loop: int = 2_000, n_slow: int = 200, n_ik_numeric: int = 10_000,
        n_ik_rtb: int = 1_000, repeats: int = 5, seed: int = 0, model_name: str = "rhino_xr3",
        use_rtb: bool = True, use_pin: bool = True, sweep=(1_000, 10_000)) -> Section:
    """Measure FK, Jacobian and IK per configuration; returns the section's rows.

    ``n`` configurations for coopsim's batch calls; ``n_loop`` for the compiled per-sample
    tools (pinocchio, rtb ETS); ``n_slow`` for rtb's pure-Python ``DHRobot`` calls;
    ``n_ik_numeric`` for coopsim's iterative IK; ``n_ik_rtb`` for ``ikine_LM``.
    ``use_rtb`` / ``use_pin`` False act as if the tool were not installed. ``sweep``:
    smaller batch sizes at which coopsim's FK and Jacobian are timed too.
    """
    sec = Section(f"Kinematics, {model_name} (per configuration)")
    model = load_model(model_name)
    rng = np.random.default_rng(seed)
    q = rng.uniform(model.q_min, model.q_max, (n, model.n))
    ql = q[:n_loop]
    rows = sec.rows

    # coopsim, batch
    X = forward_kinematics(model, q)
    J = geometric_jacobian(model, q)
    t = median_time(lambda: forward_kinematics(model, q), repeats)
    rows.append(Row(GROUP, FK, COOPSIM, n, t / n))
    t = median_time(lambda: geometric_jacobian(model, q), repeats)
    rows.append(Row(GROUP, JAC, COOPSIM, n, t / n))
    # the same calls on the numpy kernels (what runs where no C compiler was at install)
    if _native.available():
        with numpy_kernels():
            d_fk = max_abs_diff(forward_kinematics(model, q), X)
            d_j = max_abs_diff(geometric_jacobian(model, q), J)
            t = median_time(lambda: forward_kinematics(model, q), repeats)
            rows.append(Row(GROUP, FK, COOPSIM_NUMPY, n, t / n, COOPSIM, d_fk,
                            "(pose entries, m)", note="COOPSIM_NATIVE=0"))
            t = median_time(lambda: geometric_jacobian(model, q), repeats)
            rows.append(Row(GROUP, JAC, COOPSIM_NUMPY, n, t / n, COOPSIM, d_j, "(m/rad, 1)",
                            note="COOPSIM_NATIVE=0"))

    # the same batch calls at smaller N: does the time per configuration stay flat?
    for m_ in sweep:
        if m_ >= n:
            continue
        qm = q[:m_]
        reps = max(repeats, min(50, n // m_))
        t = median_time(lambda: forward_kinematics(model, qm), reps)
        rows.append(Row(GROUP, FK, f"coopsim batch, N = {m_:,}", m_, t / m_, None,
                        note="size sweep"))
        t = median_time(lambda: geometric_jacobian(model, qm), reps)
        rows.append(Row(GROUP, JAC, f"coopsim batch, N = {m_:,}", m_, t / m_, None,
                        note="size sweep"))

    rtb = optional_import("roboticstoolbox") if use_rtb else None
    pin = optional_import("pinocchio") if use_pin else None
    miss_rtb = "roboticstoolbox-python not importable"
    miss_pin = "pinocchio (PyPI: pin) not importable"

    # pinocchio loop
    if pin is None:
        rows += [skipped(GROUP, FK, "pinocchio loop", miss_pin),
                 skipped(GROUP, JAC, "pinocchio loop", miss_pin)]
    else:
        pm, fid = pin_model(model, pin)
        Xp = pin_fk_loop(pm, fid, ql, pin)
        t = median_time(lambda: pin_fk_loop(pm, fid, ql, pin), repeats)
        rows.append(Row(GROUP, FK, "pinocchio loop", n_loop, t / n_loop, COOPSIM,
                        max_abs_diff(Xp, X[:n_loop]), "(pose entries, m)",
                        note="forwardKinematics + updateFramePlacement"))
        Jp = pin_jacobian_loop(pm, fid, ql, pin)
        t = median_time(lambda: pin_jacobian_loop(pm, fid, ql, pin), repeats)
        rows.append(Row(GROUP, JAC, "pinocchio loop", n_loop, t / n_loop, COOPSIM,
                        max_abs_diff(Jp, J[:n_loop]), "(m/rad, 1)",
                        note="computeFrameJacobian, LOCAL_WORLD_ALIGNED"))

    # roboticstoolbox
    if rtb is None:
        for case, tool in ((FK, "rtb DHRobot.fkine"), (FK, "rtb ets().fkine"),
                           (JAC, "rtb DHRobot.jacob0"), (JAC, "rtb ets().jacob0 loop")):
            rows.append(skipped(GROUP, case, tool, miss_rtb))
    else:
        robot = rtb_robot(model, rtb)
        ets = robot.ets()
        qs = q[:n_slow]
        reps_slow = max(1, min(repeats, 3))
        Xr = rtb_fkine(robot, qs)
        t = median_time(lambda: rtb_fkine(robot, qs), reps_slow)
        rows.append(Row(GROUP, FK, "rtb DHRobot.fkine", n_slow, t / n_slow, COOPSIM,
                        max_abs_diff(Xr, X[:n_slow]), "(pose entries, m)"))
        Xe = rtb_ets_fkine(ets, ql)
        t = median_time(lambda: rtb_ets_fkine(ets, ql), repeats)
        rows.append(Row(GROUP, FK, "rtb ets().fkine", n_loop, t / n_loop, COOPSIM,
                        max_abs_diff(Xe, X[:n_loop]), "(pose entries, m)",
                        note="trajectory (N, n) in one call"))
        jac_dh = lambda: np.array([robot.jacob0(qk) for qk in qs])  # noqa: E731
        t = median_time(jac_dh, reps_slow)
        rows.append(Row(GROUP, JAC, "rtb DHRobot.jacob0", n_slow, t / n_slow, COOPSIM,
                        max_abs_diff(jac_dh(), J[:n_slow]), "(m/rad, 1)"))
        jac_ets = lambda: np.array([ets.jacob0(qk) for qk in ql])  # noqa: E731
        t = median_time(jac_ets, repeats)
        rows.append(Row(GROUP, JAC, "rtb ets().jacob0 loop", n_loop, t / n_loop, COOPSIM,
                        max_abs_diff(jac_ets(), J[:n_loop]), "(m/rad, 1)"))

    # inverse kinematics: targets are FK of known configurations (reachable by construction)
    closed, numeric = find_ik()
    q_seed = np.clip(q + rng.normal(0.0, 0.1, q.shape), model.q_min, model.q_max)
    if closed is None:
        rows.append(pending(GROUP, IK, CLOSED, "coopsim.robots.ik_rhino.rhino_ik not there yet"))
    else:
        res = closed(model, X, seed=q)
        t = median_time(lambda: closed(model, X, seed=q), repeats)
        err = position_axis_error(forward_kinematics(model, res.q), X)
        rows.append(Row(GROUP, IK, CLOSED, n, t / n, None, err, "(m, axis)",
                        note=f"ok {np.mean(res.ok):.1%}; |q - q_true| max "
                             f"{max_abs_diff(_wrap(res.q - q), 0 * q):.1e} rad (seed = q_true); "
                             "validation, 4 branches, choice, FK check of every answer; "
                             f"{_native.kind()} kernels"))
        if _native.available():
            with numpy_kernels():
                res_np = closed(model, X, seed=q)
                t = median_time(lambda: closed(model, X, seed=q), repeats)
            rows.append(Row(GROUP, IK, CLOSED + ", numpy kernels", n, t / n, CLOSED,
                            max_abs_diff(res_np.q, res.q), "rad (q)",
                            note=f"COOPSIM_NATIVE=0; same ok flags: "
                                 f"{bool(np.array_equal(res_np.ok, res.ok))}"))
    if numeric is None:
        rows.append(pending(GROUP, IK, NUMERIC,
                            "coopsim.robots.ik_numeric.ik_dls not there yet"))
    else:
        m_ = min(n, n_ik_numeric)
        res = numeric(model, X[:m_], q_seed[:m_], mask="position+axis")
        t = median_time(lambda: numeric(model, X[:m_], q_seed[:m_], mask="position+axis"),
                        max(1, min(repeats, 3)))
        conv = np.asarray(res.converged, dtype=bool)
        err = position_axis_error(forward_kinematics(model, res.q[conv]), X[:m_][conv])
        rows.append(Row(GROUP, IK, NUMERIC, m_, t / m_, CLOSED if closed else None, err,
                        "(m, axis)", note=f"not converged {np.sum(~conv)} of {m_} (max diff "
                                          "over the converged); seed = q_true + N(0, 0.1 rad)"))
    if rtb is None:
        rows.append(skipped(GROUP, IK, "rtb ikine_LM", miss_rtb))
    else:
        m_ = min(n, n_ik_rtb)
        qr, ok = rtb_ikine_lm(robot, X[:m_], q_seed[:m_])
        t = median_time(lambda: rtb_ikine_lm(robot, X[:m_], q_seed[:m_]), 1, warmup=0)
        err = position_axis_error(forward_kinematics(model, qr[ok]), X[:m_][ok])
        base = CLOSED if closed else (NUMERIC if numeric else None)
        rows.append(Row(GROUP, IK, "rtb ikine_LM", m_, t / m_, base, err, "(m, axis)",
                        note=f"failed {np.sum(~ok)} of {m_}, mask {RTB_MASK_5DOF}, "
                             f"tol {RTB_TOL:g}, same seeds"))

    sec.target_at_most("FK <= 300 ns per configuration", FK, COOPSIM, 300e-9)
    sec.target_at_most("closed-form IK <= 300 ns per configuration", IK, CLOSED, 300e-9)
    sec.target_ratio("FK >= 4x faster than the pinocchio loop", FK, "pinocchio loop", COOPSIM, 4)
    sec.target_ratio("FK >= 100x faster than DHRobot.fkine", FK, "rtb DHRobot.fkine",
                     COOPSIM, 100)
    sec.notes.append(f"coopsim batch calls at N = {n:,}; compiled per-sample loops at "
                     f"{n_loop:,}; rtb DHRobot (pure Python) at {n_slow:,}; "
                     f"numerical IK at {min(n, n_ik_numeric):,}; ikine_LM at "
                     f"{min(n, n_ik_rtb):,} (one timed run). Median of {repeats} repeats.")
    return sec


def _wrap(a):
    return (np.asarray(a) + np.pi) % (2 * np.pi) - np.pi


def main(quick: bool = False) -> Section:
    from _harness import print_section
    kw = dict(n=2_000, n_loop=200, n_slow=50, n_ik_numeric=500, n_ik_rtb=50,
              repeats=3) if quick else {}
    sec = run(**kw)
    print_section(sec)
    return sec


def one_configuration(rounds: int = 7, calls: int = 20_000) -> dict:
    """A single-configuration call, ``forward_kinematics(model, q)`` and
    ``geometric_jacobian(model, q)`` with ``q`` of shape ``(n,)`` (the direct path into
    the compiled kernel), beside the general batched path on a batch of one and, when
    installed, pinocchio's ``forwardKinematics`` + ``updateFramePlacement`` and
    ``computeFrameJacobian``; interleaved rounds in one process. Prints the best and
    worst round per call (us) and, per round, coopsim's time over pinocchio's; returns
    ``{(model, call): [us per round]}``."""
    import os
    import timeit

    from coopsim.robots.kinematics import fk, geometric_jacobian
    pin = optional_import("pinocchio")
    out = {}
    print(f"load {os.getloadavg()[0]:.1f} at the start")
    for name in ("rhino_xr3", "puma560", "ur5e"):
        m = load_model(name)
        q = np.full(m.n, 0.3)
        args = m.dh_args()
        q1 = q[None]
        calls_by = {"FK: direct path forward_kinematics(model, q)":
                    lambda: forward_kinematics(m, q),
                    "FK: general path fk(q[None], ...)":
                    lambda: fk(q1, X_tool=m.X_tool, **args),
                    "Jacobian: direct path geometric_jacobian(model, q)":
                    lambda: geometric_jacobian(m, q)}
        if pin is not None and not m.is_chain:    # pin_model builds from a DH table
            pm, fid = pin_model(m, pin)
            data = pm.createData()
            frame = pin.LOCAL_WORLD_ALIGNED

            def pin_one():
                pin.forwardKinematics(pm, data, q)
                return pin.updateFramePlacement(pm, data, fid)

            def pin_jac():
                return pin.computeFrameJacobian(pm, data, q, fid, frame)
            calls_by["FK: pinocchio forwardKinematics + updateFramePlacement"] = pin_one
            calls_by["Jacobian: pinocchio computeFrameJacobian"] = pin_jac
            # the same values (else the comparison is void)
            X_pin = pin_one().homogeneous
            assert np.allclose(X_pin, forward_kinematics(m, q)[0], atol=1e-9), name
            J_pin = pin_jac()
            assert np.allclose(J_pin, geometric_jacobian(m, q)[0], atol=1e-9), name
        times = {k: [] for k in calls_by}
        for _ in range(rounds):
            for k, f in calls_by.items():
                times[k].append(timeit.timeit(f, number=calls) / calls * 1e6)
        for k, ts in times.items():
            out[(name, k)] = ts
            print(f"{name:10s} {k:58s} {min(ts):6.2f}-{max(ts):6.2f} us")
        if pin is not None and not m.is_chain:
            for what, ours, theirs in (
                    ("FK", "FK: direct path forward_kinematics(model, q)",
                     "FK: pinocchio forwardKinematics + updateFramePlacement"),
                    ("Jacobian", "Jacobian: direct path geometric_jacobian(model, q)",
                     "Jacobian: pinocchio computeFrameJacobian")):
                r = [a / b for a, b in zip(times[ours], times[theirs])]
                print(f"{name:10s} {what}: coopsim / pinocchio per round "
                      f"{min(r):.2f}-{max(r):.2f}")
    print(f"load {os.getloadavg()[0]:.1f} at the end")
    return out

if __name__ == "__main__":
    from _harness import exit_on_help
    exit_on_help(__doc__)
    if "--one" in sys.argv:
        one_configuration()
    else:
        main(quick="--quick" in sys.argv)
