"""Batched homogeneous transforms ``(..., 4, 4)``.

Frame naming follows Drake's monogram notation: ``X_AB`` is frame B's pose in frame
A, so compositions chain the inner letters: ``X_AC = X_AB @ X_BC``.
"""

from __future__ import annotations

import ctypes

import numpy as np

from coopsim.spatial._rotations import (DEFAULT_EULER, matrices_from_axis_angle,
                                        matrices_from_euler, matrices_from_quaternions)


def transforms_from(R=None, p=None) -> np.ndarray:
    """Transforms ``(..., 4, 4)`` from rotations ``(..., 3, 3)`` and positions ``(..., 3)``.

    Either may be omitted (identity rotation / zero translation); batches broadcast.
    """
    R = np.eye(3) if R is None else np.asarray(R, dtype=float)
    p = np.zeros(3) if p is None else np.asarray(p, dtype=float)
    lead = np.broadcast_shapes(R.shape[:-2], p.shape[:-1])
    X = np.zeros(lead + (4, 4))
    X[..., :3, :3] = R
    X[..., :3, 3] = p
    X[..., 3, 3] = 1.0
    return X


def invert_transforms(X) -> np.ndarray:
    """Inverse of rigid transforms: ``[R^T, -R^T p]`` (no general matrix inverse)."""
    X = np.asarray(X, dtype=float)
    Rt = np.swapaxes(X[..., :3, :3], -1, -2)
    out = np.zeros_like(X)
    out[..., :3, :3] = Rt
    out[..., :3, 3] = -np.einsum("...ij,...j->...i", Rt, X[..., :3, 3])
    out[..., 3, 3] = 1.0
    return out


def compose(*Xs) -> np.ndarray:
    """Compose transforms left to right: ``compose(X_AB, X_BC) == X_AC`` (broadcasting)."""
    if not Xs:
        return np.eye(4)
    out = np.asarray(Xs[0], dtype=float)
    for X in Xs[1:]:
        out = out @ np.asarray(X, dtype=float)
    return out


def apply_transforms(X, points) -> np.ndarray:
    """Apply transforms ``(..., 4, 4)`` to points ``(..., 3)`` (broadcasting)."""
    X = np.asarray(X, dtype=float)
    points = np.asarray(points, dtype=float)
    return np.einsum("...ij,...j->...i", X[..., :3, :3], points) + X[..., :3, 3]


def transforms_from_pos_rot(p, rot, kind: str = "euler",
                            convention: str = DEFAULT_EULER) -> np.ndarray:
    """Transforms from positions ``(..., 3)`` and rotation parameters.

    ``kind`` is ``"euler"`` (``rot`` ``(..., 3)`` in radians, ``convention`` named),
    ``"axis"`` (equivalent axis ``axis * angle``), ``"quat"`` (``[x, y, z, w]``) or
    ``"matrix"`` (``(..., 3, 3)``).
    """
    if kind == "euler":
        R = matrices_from_euler(rot, convention)
    elif kind == "axis":
        R = matrices_from_axis_angle(rot)
    elif kind == "quat":
        R = matrices_from_quaternions(rot)
    elif kind == "matrix":
        R = np.asarray(rot, dtype=float)
    else:
        from coopsim.errors import InputError
        raise InputError(f"unknown rotation kind {kind!r}: use euler, axis, quat or matrix",
                         "rotation")
    return transforms_from(R, p)


def rotation_angle_between(R_a, R_b) -> np.ndarray:
    """Angle (rad) of the relative rotation ``R_a^T R_b``, batched ``(...)``."""
    R_a = np.asarray(R_a, dtype=float)
    R_b = np.asarray(R_b, dtype=float)
    tr = np.einsum("...ij,...ij->...", R_a, R_b)  # trace(R_a^T R_b)
    c = np.clip((tr - 1.0) / 2.0, -1.0, 1.0)
    # acos loses precision near 0; use the skew part for small angles
    rel = np.swapaxes(R_a, -1, -2) @ R_b
    s = 0.5 * np.sqrt((rel[..., 2, 1] - rel[..., 1, 2]) ** 2 + (rel[..., 0, 2] - rel[..., 2, 0]) ** 2
                      + (rel[..., 1, 0] - rel[..., 0, 1]) ** 2)
    return np.arctan2(s, c)


def pose_errors(X_a, X_b) -> tuple[np.ndarray, np.ndarray]:
    """Position error (norm of ``p_b - p_a``) and rotation angle between two pose batches."""
    X_a = np.asarray(X_a, dtype=float)
    X_b = np.asarray(X_b, dtype=float)
    dp = np.linalg.norm(X_b[..., :3, 3] - X_a[..., :3, 3], axis=-1)
    return dp, rotation_angle_between(X_a[..., :3, :3], X_b[..., :3, :3])


def pose_errors_into(X, X_target, pos, rot) -> None:
    """:func:`pose_errors` of poses ``X`` against ``X_target`` (a block, ``(B, 4, 4)``)
    written into ``pos`` and ``rot`` ``(B,)``: compiled (``coopsim_pose_errors`` in
    ``_native/plan_pass.c``, equal to round-off: its sums of products run in another order
    than numpy's) with :func:`pose_errors` as its numpy twin. The joint-rates pass of
    :func:`coopsim.robots.rates.path_rates` calls the same compiled function on its tiles
    (``errors=``)."""
    from coopsim import _native         # (lazily: the spatial layer loads no library)
    fn = _native.kernel("coopsim_pose_errors", _POSE_ERRORS)
    B = len(pos)
    if fn is not None and np.shape(X) == np.shape(X_target) == (B, 4, 4) and \
            np.shape(rot) == (B,):
        # the compiled values whatever the arrays' layout (copies where it needs them)
        Xc = np.ascontiguousarray(X, dtype=np.float64)
        Yc = np.ascontiguousarray(X_target, dtype=np.float64)
        direct = all(isinstance(a, np.ndarray) and a.dtype == np.float64 and
                     a.flags.c_contiguous and a.flags.writeable for a in (pos, rot))
        p, r = (pos, rot) if direct else (np.empty(B), np.empty(B))
        P = _native.ptr
        fn(B, P(Xc), P(Yc), P(p), P(r))
        if not direct:
            pos[...], rot[...] = p, r
        return
    pos[...], rot[...] = pose_errors(X, X_target)


#: its arguments: N, X_a, X_b, pos, rot (ctypes: int64 and four addresses)
_POSE_ERRORS = [ctypes.c_int64] + [ctypes.c_void_p] * 4


def cross3(u, v) -> np.ndarray:
    """``u x v`` over the last axis (length 3), broadcast like ``np.cross``.

    The same products and differences as ``np.cross`` (so the same bits), without its
    axis handling, which costs more than the products themselves on the small arrays of
    a short plan."""
    u = np.asarray(u)
    v = np.asarray(v)
    u0, u1, u2 = u[..., 0], u[..., 1], u[..., 2]
    v0, v1, v2 = v[..., 0], v[..., 1], v[..., 2]
    return np.stack([u1 * v2 - u2 * v1, u2 * v0 - u0 * v2, u0 * v1 - u1 * v0], axis=-1)
