"""Joint rates from tool twists: resolved-rate motion along a tool path, batched.

A tool path gives, per sample, the tool twist ``V = [v; omega]`` and its derivative
``A`` in the robot's base frame; with the geometric Jacobian ``J`` and its bias
``dJ/dt qd`` (:func:`coopsim.robots.kinematics.jacobian_dot_qd`) the joint rates follow:

* ``qd``: the least-squares solution of ``J qd = V``, damped by ``lambda^2 |qd|^2`` where
  the arm is (near) singular or out of reach (there the exact rates grow without bound):
  ``J qd = V`` for a square, undamped ``J``; ``(J^T J + lambda^2 I) qd = J^T V`` for up to
  six joints; ``qd = J^T (J J^T + lambda^2 I)^-1 V`` (the least-norm rates) for a
  redundant arm;
* ``qdd``: the same for ``A - dJ/dt qd``, since ``[a; alpha] = J qdd + dJ/dt qd``.

:func:`resolved_rates` does all of it for a block of samples from their Jacobians and
joint frames (with the manipulability that decides the damping and the residual
``|J qd - V|``); :func:`path_rates` from the joint values, FK and Jacobian included. Its
compiled twin ``coopsim_fk_rates`` (``_native/fk.c``, fused with the chain walk: the
Jacobians and frames stay in registers and cache, never written out) runs unless the
compiled kernels are absent or ``COOPSIM_NATIVE=0``. The two agree to rounding times the
systems' condition, not bit for bit: the kernel solves the symmetric systems without
pivoting, a square undamped Jacobian through its normal equations too.
"""

from __future__ import annotations

import ctypes

import numpy as np

from coopsim import _native
from coopsim.robots.kinematics import (NATIVE_MAX_JOINTS, _as_q, _native_arm, _native_call,
                                       _native_chain_table, _native_table, _writable_f64,
                                       fk, fk_jacobian, jacobian_dot_qd, manipulability)
from coopsim.spatial import blockwise, pose_errors_into

_P = _native.PTR
_D = ctypes.c_double
# (the last five: whether the tool pose is the last frame times X_tool, the poses' array,
# the target poses and the two error arrays: NULL for none)
_FK_RATES_ARGS = [ctypes.c_int64, ctypes.c_int32, _P, _P, _P, ctypes.c_int32, _P, _P, _P, _P,
                  _D, _D, _P, _P, _P, _P, _P, ctypes.c_int32, _P, _P, _P, _P]
_CHAIN_RATES_ARGS = [ctypes.c_int64, ctypes.c_int32, _P, _P, _P, _P, _P, _P, _P, _D, _D,
                     _P, _P, _P, _P, _P, ctypes.c_int32, _P, _P, _P, _P]
_TWIST_ARGS = [ctypes.c_int64, ctypes.c_int32, _P, _P, _P, _P]


def joint_rates(J, V, damping=0.0) -> np.ndarray:
    """Least-squares joint rates ``(N, n)`` for task-space rates ``V`` ``(N, 6)``.

    ``J`` ``(N, 6, n)``. Without damping: for a 5-DOF arm's ``(6, 5)`` Jacobian the
    least-squares solution (the residual ``J qd - V`` is the part of the motion the arm
    cannot follow), a square Jacobian solved directly, a redundant arm's least-norm
    rates. ``damping`` (a scalar or one value per sample, in the Jacobian's units) gives
    the damped least-squares solution, bounded near singularities. Samples whose
    undamped system is exactly singular fall back to the pseudo-inverse.
    """
    J = np.asarray(J, dtype=float)
    V = np.asarray(V, dtype=float)
    lam2 = np.broadcast_to(np.asarray(damping, dtype=float) ** 2, J.shape[:-2])
    if J.ndim != 3:
        return joint_rates_block(J, V, lam2)
    return blockwise(joint_rates_block, len(J), J, V, lam2)


def joint_rates_block(J, V, lam2) -> np.ndarray:
    """:func:`joint_rates` of a block of samples, ``lam2`` ``(N,)`` the squared damping
    (each sample's system chosen by its own damping, as the compiled kernel does)."""
    J = np.asarray(J, dtype=float)
    V = np.asarray(V, dtype=float)
    lam2 = np.asarray(lam2, dtype=float)
    n = J.shape[-1]
    out = np.empty(J.shape[:-2] + (n,))
    direct = (lam2 == 0.0) if n == 6 else np.zeros(J.shape[:-2], bool)
    if np.any(direct):
        Jd, Vd = J[direct], V[direct]
        out[direct] = _solve_or_pinv(Jd, Vd, Jd, Vd, False)
    rest = ~direct
    if np.any(rest):
        Jr, Vr, l2 = J[rest], V[rest], lam2[rest][..., None, None]
        Jt = np.swapaxes(Jr, -1, -2)
        if n > 6:       # least-norm: qd = J^T (J J^T + l I)^-1 V
            out[rest] = _solve_or_pinv(Jr @ Jt + l2 * np.eye(6), Vr, Jr, Vr, True)
        else:
            out[rest] = _solve_or_pinv(Jt @ Jr + l2 * np.eye(n),
                                       np.einsum("nij,nj->ni", Jt, Vr), Jr, Vr, False)
    return out


def _solve_or_pinv(M, b, J, V, least_norm):
    """``M^-1 b`` per sample (``least_norm``: ``J^T M^-1 b``); where ``M`` is exactly
    singular (a zero pivot, the compiled kernel's test) ``pinv(J) V`` instead."""
    sing = np.linalg.det(M) == 0.0
    ok = ~sing
    out = np.empty(J.shape[:-2] + (J.shape[-1],))
    if np.any(ok):
        x = np.linalg.solve(M[ok], b[ok][..., None])[..., 0]
        out[ok] = np.einsum("nji,nj->ni", J[ok], x) if least_norm else x
    if np.any(sing):
        out[sing] = np.einsum("nij,nj->ni", np.linalg.pinv(J[sing], rcond=1e-10), V[sing])
    return out


def twist_manipulability(J, qd):
    """Tool twists ``J qd`` ``(N, 6)`` and manipulability ``(N,)`` of joint motions:
    ``J`` ``(N, 6, n)``, ``qd`` ``(N, n)`` (compiled: ``coopsim_twist_manip``)."""
    J = np.asarray(J, dtype=float)
    qd = np.asarray(qd, dtype=float)
    N, _, n = J.shape
    fn = _native.kernel("coopsim_twist_manip", _TWIST_ARGS)
    if fn is not None and 1 <= n <= NATIVE_MAX_JOINTS:
        J = np.ascontiguousarray(J)
        qd = np.ascontiguousarray(qd)
        V, w = np.empty((N, 6)), np.empty(N)
        _native_call(fn, N, n, _native.ptr(J), _native.ptr(qd), _native.ptr(V),
                     _native.ptr(w))
        return V, w
    return np.einsum("nij,nj->ni", J, qd), manipulability(J)


def joint_motion_into(q, qd, X_out, V_out, w_out, a, alpha, d, theta, is_revolute, X_base,
                      modified=False, X_tool=None, T=None) -> None:
    """Tool poses ``FK(q)`` into ``X_out`` ``(N, 4, 4)``, twists ``J qd`` into ``V_out``
    ``(N, 6)`` and the manipulability into ``w_out`` ``(N,)`` for a block of joint
    motions (the arm as :func:`coopsim.robots.kinematics.fk_jacobian` takes it).

    :func:`~coopsim.robots.kinematics.fk_jacobian` then :func:`twist_manipulability`,
    the same values, bit for bit: compiled, one kernel (``coopsim_fk_motion``, the same
    operations as those two) writes the poses, twists and manipulability straight into the
    given arrays (slices of a plan's arrays, say), its Jacobians staying in a tile of
    samples in cache.
    """
    q = _as_q(q, len(a))
    N, n = q.shape
    X_tool = np.eye(4) if X_tool is None else np.asarray(X_tool, dtype=float)
    fn = nat = None
    if 1 <= n <= NATIVE_MAX_JOINTS and X_tool.shape == (4, 4) and \
            _writable_f64(X_out, (N, 4, 4)) and _writable_f64(V_out, (N, 6)) and \
            _writable_f64(w_out, (N,)):
        fn, nat = _native_arm("fk_motion", n, a, alpha, d, theta, is_revolute, X_base, T)
    if not nat:
        X, J = fk_jacobian(q, a, alpha, d, theta, is_revolute, X_base, modified, X_tool,
                           T=T)
        X_out[...] = X
        V_out[...], w_out[...] = twist_manipulability(J, qd)
        return
    ptr = _native.ptr
    q = np.ascontiguousarray(q, dtype=np.float64)
    qd = np.ascontiguousarray(qd, dtype=np.float64)
    if qd.shape != (N, n):
        raise ValueError(f"joint_motion_into: qd must be ({N}, {n}), got {qd.shape}")
    tool = np.ascontiguousarray(X_tool)
    rot = int(not np.array_equal(X_tool[:3, :3], np.eye(3)))
    if T is not None:
        _native_call(fn, N, n, ptr(q), ptr(nat[0]), ptr(nat[1]), ptr(tool), rot, ptr(qd),
                     ptr(X_out), ptr(V_out), ptr(w_out))
    else:
        _native_call(fn, N, n, ptr(q), ptr(nat[0]), ptr(nat[1]), int(bool(modified)),
                     ptr(tool), rot, ptr(qd), ptr(X_out), ptr(V_out), ptr(w_out))


def tool_poses_into(q, X_out, a, alpha, d, theta, is_revolute, X_base, modified=False,
                    X_tool=None, T=None) -> None:
    """:func:`coopsim.robots.kinematics.fk` of ``q`` ``(N, n)`` written into ``X_out``
    ``(N, 4, 4)``: with the compiled kernels straight into it (no result array and no
    copy), the same kernel and so the same values."""
    fk(q, a, alpha, d, theta, is_revolute, X_base, modified, X_tool, T, out=X_out)


def resolved_rates(J, frames, V, A, unreachable, w_min: float, damping: float, X_tool,
                   is_revolute, modified=False):
    """Joint rates along a tool path for a block of samples (see the module's text).

    ``J`` ``(N, 6, n)`` and ``frames`` ``(N, n+1, 4, 4)`` from
    :func:`coopsim.robots.kinematics.fk_jacobian` (``return_frames=True``) at the path's
    joint values; ``V``, ``A`` ``(N, 6)`` the asked tool twist and its derivative in the
    base frame (``A`` None: no accelerations); ``unreachable`` ``(N,)`` bool. The damping
    ``damping`` applies where ``unreachable`` or the manipulability is below ``w_min``.

    Returns ``(w, qd, residual, qdd)``: manipulability ``(N,)``, joint rates ``(N, n)``,
    ``|J qd - V|`` ``(N,)`` and joint accelerations ``(N, n)`` (None without ``A``).
    """
    J = np.asarray(J, dtype=float)
    V = np.asarray(V, dtype=float)
    unreach = np.asarray(unreachable, dtype=bool)
    w = manipulability(J)
    lam2 = np.where(unreach | (w < w_min), float(damping) ** 2, 0.0)
    qd = joint_rates_block(J, V, lam2)
    resid = np.linalg.norm(np.einsum("nij,nj->ni", J, qd) - V, axis=-1)
    if A is None:
        return w, qd, resid, None
    bias = jacobian_dot_qd(frames, X_tool, is_revolute, qd, modified)
    qdd = joint_rates_block(J, np.asarray(A, dtype=float) - bias, lam2)
    return w, qd, resid, qdd


def path_rates(q, V, A, unreachable, w_min: float, damping: float, a, alpha, d, theta,
               is_revolute, X_base, modified=False, X_tool=None, T=None, out=None,
               X_out=None, errors=None):
    """:func:`resolved_rates` at joint values ``q`` ``(N, n)`` of an arm given as
    :func:`coopsim.robots.kinematics.fk_jacobian` takes it (``**model.dh_args()``, the
    tool ``X_tool``): its FK, Jacobians and joint frames computed on the way.

    Returns ``(w, qd, residual, qdd)`` as :func:`resolved_rates` does. Compiled:
    ``coopsim_fk_rates`` / ``coopsim_chain_fk_rates``; samples whose undamped system is
    exactly singular (the kernel flags them) take the pseudo-inverse's rates, as in the
    numpy twin. ``out``, optional: arrays ``(w, qd, residual, qdd)`` (``qdd`` None when
    ``A`` is) to write the results into, and return (slices of a plan's arrays, say);
    the compiled kernel writes into them directly where they are float64 and C order.
    ``X_out``, optional, ``(N, 4, 4)``: receives the tool poses of ``q``, the values of
    :func:`coopsim.robots.kinematics.fk` (the compiled kernel takes them from its own chain
    walk, the same operations: the same bits). ``errors``, optional, ``(X_target, pos,
    rot)`` (``X_out`` then given): the errors of those poses against ``X_target`` ``(N, 4,
    4)`` written into ``pos`` and ``rot`` ``(N,)``, the values of
    :func:`coopsim.spatial.pose_errors_into` (the compiled kernel computes them a tile at a
    time, while its poses are in cache, with the same compiled function).
    """
    q = _as_q(q, len(a))
    N, n = q.shape
    X_tool_in = X_tool                 # as fk takes it (None: none)
    if errors is not None and X_out is None:
        raise ValueError("path_rates: errors= needs X_out (the poses they are of)")
    if X_out is not None:
        if not _writable_f64(X_out, (N, 4, 4)):
            res = path_rates(q, V, A, unreachable, w_min, damping, a, alpha, d, theta,
                             is_revolute, X_base, modified, X_tool, T, out)
            X_out[...] = fk(q, a, alpha, d, theta, is_revolute, X_base, modified,
                            X_tool_in, T)
            if errors is not None:
                pose_errors_into(X_out, *errors)
            return res
    X_tool = np.eye(4) if X_tool is None else np.asarray(X_tool, dtype=float)
    unreach = np.asarray(unreachable, dtype=bool)
    if T is not None:
        modified = False            # a general chain (fk_jacobian's convention)
        fn = _native.kernel("coopsim_chain_fk_rates", _CHAIN_RATES_ARGS)
        nat = fn and X_tool.shape == (4, 4) and _native_chain_table(n, T, is_revolute, X_base)
    else:
        fn = _native.kernel("coopsim_fk_rates", _FK_RATES_ARGS)
        nat = fn and X_tool.shape == (4, 4) and \
            _native_table(n, a, alpha, d, theta, is_revolute, X_base)
    if out is not None and not (nat and unreach.shape == (N,) and _writable_f64(out[0], (N,))
                                and _writable_f64(out[1], (N, n)) and _writable_f64(out[2], (N,))
                                and (out[3] is None if A is None
                                     else _writable_f64(out[3], (N, n)))):
        # arrays the kernel cannot write (or the numpy twin): results copied into them
        res = path_rates(q, V, A, unreach, w_min, damping, a, alpha, d, theta, is_revolute,
                         X_base, modified, X_tool, T, X_out=X_out, errors=errors)
        for o, r in zip(out, res):
            if o is not None:
                o[...] = r
        return tuple(out)
    if not nat or unreach.shape != (N,):
        res = _path_rates_numpy(q, V, A, unreach, w_min, damping, a, alpha, d, theta,
                                is_revolute, X_base, modified, X_tool, T)
        if X_out is not None:
            fk(q, a, alpha, d, theta, is_revolute, X_base, modified, X_tool_in, T,
               out=X_out)
        if errors is not None:
            pose_errors_into(X_out, *errors)
        return res
    q = np.ascontiguousarray(q, dtype=np.float64)
    Vc = np.ascontiguousarray(V, dtype=np.float64)
    Ac = None if A is None else np.ascontiguousarray(A, dtype=np.float64)
    if Vc.shape != (N, 6) or (Ac is not None and Ac.shape != (N, 6)):
        raise ValueError(f"path_rates: V and A must be ({N}, 6), got {Vc.shape} and "
                         f"{None if Ac is None else Ac.shape}")
    tool = np.ascontiguousarray(X_tool)
    un = np.ascontiguousarray(unreach, dtype=np.uint8)
    sing = np.empty(N, np.uint8)
    if out is None:
        w, resid = np.empty(N), np.empty(N)
        qd = np.empty((N, n))
        qdd = None if Ac is None else np.empty((N, n))
    else:
        w, qd, resid, qdd = out
    ptr = _native.ptr
    # the tool poses as fk computes them: X_tool applied unless it is the identity
    full_tool = int(not np.array_equal(X_tool, np.eye(4)))
    # the pose errors in the kernel's pass where it can write them (else after it)
    err_in_pass = errors is not None and _pose_error_arrays(errors, N)
    tail = (ptr(Vc), None if Ac is None else ptr(Ac), ptr(un), float(w_min),
            float(damping) ** 2, ptr(w), ptr(qd), ptr(resid),
            None if qdd is None else ptr(qdd), ptr(sing), full_tool,
            None if X_out is None else ptr(X_out),
            *((ptr(e) for e in errors) if err_in_pass else (None, None, None)))
    if T is not None:
        _native_call(fn, N, n, ptr(q), ptr(nat[0]), ptr(nat[1]), ptr(tool), *tail)
    else:
        _native_call(fn, N, n, ptr(q), ptr(nat[0]), ptr(nat[1]), int(bool(modified)),
                     ptr(tool), *tail)
    bad = sing.view(bool)
    if np.any(bad):             # exactly singular systems: the pseudo-inverse (rare)
        _, J, F = fk_jacobian(q[bad], a, alpha, d, theta, is_revolute, X_base, modified,
                              X_tool, return_frames=True, T=T)
        P = np.linalg.pinv(J, rcond=1e-10)
        qd[bad] = qb = np.einsum("nij,nj->ni", P, Vc[bad])
        resid[bad] = np.linalg.norm(np.einsum("nij,nj->ni", J, qb) - Vc[bad], axis=-1)
        if qdd is not None:
            bias = jacobian_dot_qd(F, X_tool, is_revolute, qb, modified)
            qdd[bad] = np.einsum("nij,nj->ni", P, Ac[bad] - bias)
    if errors is not None and not err_in_pass:
        pose_errors_into(X_out, *errors)
    return w, qd, resid, qdd


def _pose_error_arrays(errors, N) -> bool:
    """``errors`` ``(X_target, pos, rot)`` as the compiled pass writes them: float64, C
    order, ``(N, 4, 4)`` and two writable ``(N,)``."""
    X_t, pos, rot = errors
    return isinstance(X_t, np.ndarray) and X_t.shape == (N, 4, 4) and \
        X_t.dtype == np.float64 and X_t.flags.c_contiguous and \
        _writable_f64(pos, (N,)) and _writable_f64(rot, (N,))


def _path_rates_numpy(q, V, A, unreach, w_min, damping, a, alpha, d, theta, is_revolute,
                      X_base, modified, X_tool, T):
    """The numpy twin of ``coopsim_fk_rates``: FK + Jacobian, then :func:`resolved_rates`."""
    _, J, F = fk_jacobian(q, a, alpha, d, theta, is_revolute, X_base, modified, X_tool,
                          return_frames=True, T=T)
    return resolved_rates(J, F, V, A, unreach, w_min, damping, X_tool, is_revolute,
                          modified)

