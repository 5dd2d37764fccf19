"""The paper's cooperative kinematics, section II: equations (1)-(6), each once.

Shapes: poses ``(N, 4, 4)``, twists ``[v; omega]`` and accelerations ``[a; alpha]``
``(N, 6)``. Names follow the monogram notation: ``X_RP`` object in reference,
``X_RB`` base in reference, ``X_PT`` grasp, ``X_BT`` tool in base.
"""

from __future__ import annotations

import ctypes

import numpy as np

from coopsim import _native
from coopsim.spatial import (blockwise, cross3, for_each_block, invert_transforms,
                             is_out_array, rotation_angle_between)

__all__ = ["tool_targets_from_object", "tool_motion_from_object", "twists_in_base",
           "motion_in_base", "constraint_residuals"]

# Equations (1) and (4)-(6) for a block of samples are also compiled
# (``coopsim_rigid_motion``, ``_native/motion.c``): the functions below call it when the
# compiled kernels are there (the numpy bodies are the reference and the fallback; the
# two agree to rounding).
_P = _native.PTR
_MOTION_ARGS = [ctypes.c_int64, _P, _P, _P, _P, _P, _P, _P, _P]
_EYE = np.eye(4)


def _rigid_motion(L, T, X, V, A, out=None):
    """``(L X T, motion at T's origin in L's frame)`` by the compiled kernel, or None;
    ``out`` ``(Xo, Vo, Ao)``: the arrays written into (C-contiguous float64)."""
    fn = _native.kernel("coopsim_rigid_motion", _MOTION_ARGS)
    if fn is None:
        return None
    X = np.ascontiguousarray(X, dtype=np.float64)
    N = len(X)
    if X.shape != (N, 4, 4) or np.shape(V) != (N, 6) or (A is not None and
                                                          np.shape(A) != (N, 6)):
        return None
    L = np.ascontiguousarray(L, dtype=np.float64)
    T = np.ascontiguousarray(T, dtype=np.float64)
    V = np.ascontiguousarray(V, dtype=np.float64)
    A = None if A is None else np.ascontiguousarray(A, dtype=np.float64)
    if out is None:
        Xo, Vo = np.empty((N, 4, 4)), np.empty((N, 6))
        Ao = None if A is None else np.empty((N, 6))
    else:
        Xo, Vo, Ao = out
        shapes = ((N, 4, 4), (N, 6)) + (() if A is None else ((N, 6),))
        if not all(is_out_array(o, sh) for o, sh in zip((Xo, Vo, Ao), shapes)):
            raise ValueError(f"out: expected C-contiguous arrays for {N} samples")
        Ao = None if A is None else Ao
    p = _native.ptr
    L0, T0, X0, V0, Xo0, Vo0 = p(L), p(T), p(X), p(V), p(Xo), p(Vo)
    A0 = None if A is None else p(A)
    Ao0 = None if Ao is None else p(Ao)
    errs = []

    def block(sl):
        # samples sl (each sample's motion from its own pose, twist and acceleration)
        k, n = sl.start, sl.stop - sl.start
        err = fn(n, L0, T0, X0 + 128 * k, V0 + 48 * k, None if A0 is None else A0 + 48 * k,
                 Xo0 + 128 * k, Vo0 + 48 * k, None if Ao0 is None else Ao0 + 48 * k)
        if err != 0:
            errs.append(err)
    # long paths in blocks on both cores (the kernel releases the GIL)
    for_each_block(block, N)
    if errs:
        raise RuntimeError(f"coopsim native motion kernel failed (code {errs[0]})")
    return Xo, Vo, Ao


def tool_targets_from_object(X_RB, X_RP, X_PT) -> np.ndarray:
    """Equation (1): ``X_BT(t) = inv(X_RB) @ X_RP(t) @ X_PT`` ``(N, 4, 4)``."""
    return invert_transforms(X_RB) @ np.asarray(X_RP) @ X_PT


def tool_motion_from_object(X_RP, V_RP, A_RP, X_PT):
    """Equations (4) and (6) in the reference frame: a tool's motion from the object's.

    Parameters
    ----------
    X_RP : (N, 4, 4) object poses in R
    V_RP : (N, 6) object twist ``[v; omega]`` (velocity of the object-frame origin), in R
    A_RP : (N, 6) object acceleration ``[a; alpha]``, in R
    X_PT : (4, 4) grasp (tool frame in object frame), constant

    Returns
    -------
    X_RT : (N, 4, 4)
    V_RT : (N, 6) equation (4): ``v_T = v + omega x p_i``, ``omega_T = omega``
        (``h_i^T v`` with ``h_i = [[I, 0], [skew(p_i), I]]``)
    A_RT : (N, 6) equation (6) (in R): ``a_T = a + alpha x p_i + omega x (omega x p_i)``,
        ``alpha_T = alpha``

    ``p_i = R_RP @ p_PT``, the vector from the object origin to the tool origin, in R.
    """
    X_RP = np.asarray(X_RP, dtype=float)
    V_RP = np.asarray(V_RP, dtype=float)
    A_RP = np.asarray(A_RP, dtype=float)
    X_PT = np.asarray(X_PT, dtype=float)
    if X_PT.shape == (4, 4):
        out = _rigid_motion(_EYE, X_PT, X_RP, V_RP, A_RP)
        if out is not None:
            return out
    return blockwise(lambda X, V, A: _tool_motion(X, V, A, X_PT), len(X_RP), X_RP, V_RP, A_RP)


def _tool_motion(X_RP, V_RP, A_RP, X_PT):
    """:func:`tool_motion_from_object` on one block of samples."""
    X_RT = X_RP @ X_PT
    p = X_RP[:, :3, :3] @ np.asarray(X_PT)[:3, 3]
    v, w = V_RP[:, :3], V_RP[:, 3:]
    a, al = A_RP[:, :3], A_RP[:, 3:]
    V_RT = np.concatenate([v + cross3(w, p), w], axis=1)
    N_i = cross3(w, cross3(w, p))                      # the paper's N_i (linear part)
    A_RT = np.concatenate([a + cross3(al, p) + N_i, al], axis=1)
    return X_RT, V_RT, A_RT


def twists_in_base(X_RB, V_R) -> np.ndarray:
    """Equation (5) (and the base-frame part of (6)): ``R_i^T @ V`` with
    ``R_i = blockdiag(R_RB, R_RB)``: a twist or acceleration in R expressed in base B."""
    R = np.asarray(X_RB)[:3, :3]
    V_R = np.asarray(V_R, dtype=float)
    out = np.empty_like(V_R)
    np.matmul(V_R[:, :3], R, out=out[:, :3])
    np.matmul(V_R[:, 3:], R, out=out[:, 3:])
    return out


def motion_in_base(X_RB, X_RT, V_RT, A_RT):
    """Equations (1) and (5): a tool's poses ``X_BT = inv(X_RB) @ X_RT`` ``(N, 4, 4)``, its
    twists and accelerations (``(N, 6)``, given in R) in the robot's base B (``A_RT``
    None: the accelerations are None)."""
    X_RB = np.asarray(X_RB, dtype=float)
    X_BR = invert_transforms(X_RB)
    out = _rigid_motion(X_BR, _EYE, X_RT, V_RT, A_RT)
    if out is not None:
        return out
    return (X_BR @ np.asarray(X_RT), twists_in_base(X_RB, V_RT),
            None if A_RT is None else twists_in_base(X_RB, A_RT))


def tool_motion_in_base(X_RB, X_RP, V_RP, A_RP, X_PT, out=None):
    """Equations (1) and (4)-(6) in one pass: a tool's poses ``X_BT = inv(X_RB) @ X_RP @
    X_PT`` ``(N, 4, 4)``, its twists and accelerations ``(N, 6)`` in the robot's base B,
    from the object's motion in R.

    :func:`motion_in_base` of :func:`tool_motion_from_object` without the tool's motion in
    R in between (one compiled call where the kernels are built: the products are the
    same, so are the values, but for the sign of a zero). ``out`` ``(X_BT, V_B, A_B)``:
    arrays the compiled kernel writes into (the numpy body makes its own)."""
    X_RB = np.asarray(X_RB, dtype=float)
    X_PT = np.asarray(X_PT, dtype=float)
    if X_PT.shape == (4, 4) and X_RB.shape == (4, 4):
        res = _rigid_motion(invert_transforms(X_RB), X_PT, X_RP, V_RP, A_RP, out)
        if res is not None:
            return res
    return motion_in_base(X_RB, *tool_motion_from_object(X_RP, V_RP, A_RP, X_PT))


def constraint_residuals(X_RB, X_RP, X_PT, X_BT):
    """Residuals of conditions (2) and (3) for achieved tool poses ``X_BT`` ``(N, 4, 4)``.

    (2)  ``p(Y) - R(B)^T (R(X) p(C) + p(X) - p(B)) = 0``
    (3)  ``R(Y) - R(B)^T R(X) R(C) = 0``

    Returns the position residual norm (m) and the rotation residual angle (rad), ``(N,)``.
    """
    X_RB = np.asarray(X_RB)
    X_RP = np.asarray(X_RP)
    X_BT = np.asarray(X_BT)
    RB, pB = X_RB[:3, :3], X_RB[:3, 3]
    RC, pC = np.asarray(X_PT)[:3, :3], np.asarray(X_PT)[:3, 3]
    RX, pX = X_RP[:, :3, :3], X_RP[:, :3, 3]
    p_expected = (RX @ pC + pX - pB) @ RB                  # R(B)^T (...) for row vectors
    R_expected = RB.T @ RX @ RC
    pos = np.linalg.norm(X_BT[:, :3, 3] - p_expected, axis=-1)
    rot = rotation_angle_between(X_BT[:, :3, :3], R_expected)
    return pos, rot
