"""Batched forward kinematics, geometric Jacobian and manipulability.

The kernels are plain functions on arrays with no hidden state (so they can move
to compiled code without touching callers). They take the DH table as arrays
(``RobotModel.dh_args()``) and joint vectors ``(N, n)``.

Why not ``(N, 4, 4) @ (N, 4, 4)`` per joint: numpy's batched matmul on 4x4 blocks
costs several times more than updating the three frame axes and the origin as
``(3, N)`` arrays with the DH structure written out (zeros and ones skipped); the
component-major layout keeps every numpy loop long and contiguous.

When the compiled kernels are built (``coopsim._native``), :func:`fk`, :func:`fk_frames`
and :func:`fk_jacobian` run the C twin of this chain walk (``_native/fk.c``: the same
operations in the same order, vectorised over samples); otherwise, or with
``COOPSIM_NATIVE=0``, the numpy code below. Both give the same results.
"""

from __future__ import annotations

import ctypes
import math
import os
import struct
import threading
import weakref

import numpy as np

from coopsim import _native
from coopsim.errors import InputError
from coopsim.spatial import SAMPLE_BLOCK, check_finite, check_joint_vectors, cross3


def _as_q(q, n):
    q = np.asarray(q, dtype=float)
    if q.ndim == 1:
        q = q[None, :]
    if q.ndim != 2 or q.shape[1] != n:
        check_joint_vectors(q, n)
    return q


def _twist_cos_sin(alpha):
    """cos and sin of the DH twists, with exact zeros and ones for the common twists
    (cos(pi/2) is 6e-17, not 0)."""
    ca, sa = np.cos(alpha), np.sin(alpha)
    ca = np.where(np.abs(ca) < 1e-15, 0.0, ca)
    sa = np.where(np.abs(sa) < 1e-15, 0.0, sa)
    ca = np.where(np.abs(np.abs(ca) - 1) < 1e-15, np.sign(ca), ca)
    sa = np.where(np.abs(np.abs(sa) - 1) < 1e-15, np.sign(sa), sa)
    return ca, sa


def _chain(q, a, alpha, d, theta, is_revolute, X_base, modified, keep):
    """Walk the DH chain; return frames as (x, y, z, p), each ``(3, N)`` (component-major,
    so every update is a long contiguous loop over samples)."""
    N, n = q.shape
    R0 = np.asarray(X_base, dtype=float)
    x = np.repeat(R0[:3, 0:1], N, axis=1)
    y = np.repeat(R0[:3, 1:2], N, axis=1)
    z = np.repeat(R0[:3, 2:3], N, axis=1)
    p = np.repeat(R0[:3, 3:4], N, axis=1)
    frames = [(x, y, z, p)] if keep else None
    ca, sa = _twist_cos_sin(alpha)
    qT = q.T
    for i in range(n):
        if is_revolute[i]:
            th = qT[i] + theta[i]
            c = np.cos(th)
            s = np.sin(th)
            di = d[i]
        else:
            c = np.cos(theta[i])
            s = np.sin(theta[i])
            di = qT[i] + d[i]
        if not modified:
            # Rz(theta) Tz(d) Tx(a) Rx(alpha); terms that vanish for the table's constant
            # a, d = 0 or alpha = 0, +-90 deg are skipped (most arms are built of those)
            xn = c * x + s * y
            yr = c * y - s * x
            if not (np.isscalar(di) and di == 0.0):
                p = p + di * z
            if a[i] != 0.0:
                p = p + a[i] * xn
            if sa[i] == 0.0 and ca[i] == 1.0:
                yn = yr
            elif ca[i] == 0.0:
                yn = z if sa[i] > 0 else -z
                z = -yr if sa[i] > 0 else yr
            else:
                yn = ca[i] * yr + sa[i] * z
                z = ca[i] * z - sa[i] * yr
            x, y = xn, yn
        else:
            # Rx(alpha_{i-1}) Tx(a_{i-1}) Rz(theta_i) Tz(d_i)
            p = p + a[i] * x
            y1 = ca[i] * y + sa[i] * z
            z = ca[i] * z - sa[i] * y
            xn = c * x + s * y1
            y = c * y1 - s * x
            x = xn
            p = p + di * z
        if keep:
            frames.append((x, y, z, p))
    return frames if keep else (x, y, z, p)


def _comb(p, c0, x, c1, y, c2, z):
    """``p + c0 x + c1 y + c2 z`` (``p`` None: no start term), the terms added in this
    order and the exact zero coefficients skipped, ones and minus ones not multiplied
    (the compiled kernel keeps every term; adding its exact zeros changes no value)."""
    out = p
    for c, v in ((c0, x), (c1, y), (c2, z)):
        if c == 0.0:
            continue
        if out is None:
            out = v if c == 1.0 else (-v if c == -1.0 else c * v)
        elif c == 1.0:
            out = out + v
        elif c == -1.0:
            out = out - v
        else:
            out = out + c * v
    return np.zeros_like(x) if out is None else out


def _chain_general(q, T, is_revolute, X_base, keep):
    """Walk a general chain ``F_i = F_{i-1} Rz(q_i) T_i`` (revolute) or ``F_{i-1} Tz(q_i)
    T_i`` (prismatic); frames as in :func:`_chain` (``(3, N)`` components).

    A URDF joint's fixed transform is often an axis permutation or the identity, so its
    zero and unit entries are skipped (see :func:`_comb`)."""
    N, n = q.shape
    R0 = np.asarray(X_base, dtype=float)
    x = np.repeat(R0[:3, 0:1], N, axis=1)
    y = np.repeat(R0[:3, 1:2], N, axis=1)
    z = np.repeat(R0[:3, 2:3], N, axis=1)
    p = np.repeat(R0[:3, 3:4], N, axis=1)
    frames = [(x, y, z, p)] if keep else None
    T = np.asarray(T, dtype=float)
    qT = q.T
    for i in range(n):
        t = T[i]
        if is_revolute[i]:
            c = np.cos(qT[i])
            s = np.sin(qT[i])
            x, y = c * x + s * y, c * y - s * x
        else:
            p = p + qT[i] * z
        pn = _comb(p, t[0, 3], x, t[1, 3], y, t[2, 3], z)
        if not np.array_equal(t[:3, :3], np.eye(3)):
            x, y, z = (_comb(None, t[0, 0], x, t[1, 0], y, t[2, 0], z),
                       _comb(None, t[0, 1], x, t[1, 1], y, t[2, 1], z),
                       _comb(None, t[0, 2], x, t[1, 2], y, t[2, 2], z))
        p = pn
        if keep:
            frames.append((x, y, z, p))
    return frames if keep else (x, y, z, p)


def _walk(q, a, alpha, d, theta, is_revolute, X_base, modified, keep, T=None):
    """The chain walk of a DH table, or of a general chain when ``T`` is given."""
    if T is not None:
        return _chain_general(q, T, is_revolute, X_base, keep)
    return _chain(q, a, alpha, d, theta, is_revolute, X_base, modified, keep)


# --- the compiled kernels (coopsim._native, src/coopsim/_native/fk.c) --------------

#: Most joints the compiled kernels take (longer chains run the numpy kernels).
NATIVE_MAX_JOINTS = 32

_I64, _I32, _P = ctypes.c_int64, ctypes.c_int32, _native.PTR
_SIGNATURES = {
    # N, n, q (N, n), DH table (8, n), X_base, modified, X_tool or NULL, X (N, 4, 4)
    "coopsim_fk": [_I64, _I32, _P, _P, _P, _I32, _P, _P],
    # N, n, q, DH table, X_base, modified, F (N, n+1, 4, 4)
    "coopsim_fk_frames": [_I64, _I32, _P, _P, _P, _I32, _P],
    # N, n, q, DH table, X_base, modified, X_tool, rotate tool, X, J (N, 6, n), F or NULL
    "coopsim_fk_jacobian": [_I64, _I32, _P, _P, _P, _I32, _P, _I32, _P, _P, _P],
    # the same for a general chain: its table (n, 16) replaces the DH table and modified
    "coopsim_chain_fk": [_I64, _I32, _P, _P, _P, _P, _P],
    "coopsim_chain_fk_frames": [_I64, _I32, _P, _P, _P, _P],
    "coopsim_chain_fk_jacobian": [_I64, _I32, _P, _P, _P, _P, _I32, _P, _P, _P],
    # N, n, q, DH table, X_base, modified, X_tool, rotate tool, qd (N, n), X, V (N, 6),
    # w (N,): tool poses, twists J qd and manipulability (robots.rates.joint_motion_into)
    "coopsim_fk_motion": [_I64, _I32, _P, _P, _P, _I32, _P, _I32, _P, _P, _P, _P],
    "coopsim_chain_fk_motion": [_I64, _I32, _P, _P, _P, _P, _I32, _P, _P, _P, _P],
}


def _native_kernel(name):
    """The compiled kernel ``name`` (ctypes function), or None when the compiled kernels
    are not built or switched off (``COOPSIM_NATIVE=0``)."""
    return _native.kernel(name, _SIGNATURES[name])


_tables: dict = {}


def _native_table(n, a, alpha, d, theta, is_revolute, X_base):
    """The DH table as the compiled kernels take it, or None if this arm runs the numpy
    kernels (no joints, too many, a table whose lengths do not match, a base that is not
    4 x 4).

    Returns ``(table (8, n), X_base (4, 4))``, float64 and C-contiguous. The table's rows:
    theta, d, a, cos(alpha), sin(alpha) (exact zeros and ones as in :func:`_chain`),
    cos(theta), sin(theta) (as :func:`_chain` computes them, for prismatic joints),
    revolute (1.0 / 0.0). Tables are kept by value (a few arms are used again and again).
    """
    if not 1 <= n <= NATIVE_MAX_JOINTS:
        return None
    try:
        cols = [np.asarray(v, dtype=np.float64) for v in (theta, d, a, alpha, X_base)]
        rev = np.asarray(is_revolute, dtype=bool)
    except (TypeError, ValueError):
        return None
    if cols[4].shape != (4, 4) or rev.shape != (n,) \
            or any(c.shape != (n,) for c in cols[:4]):
        return None
    key = b"".join(c.tobytes() for c in cols) + rev.tobytes()
    hit = _tables.get(key)
    if hit is not None:
        return hit
    tab = np.empty((8, n))
    tab[0], tab[1], tab[2] = cols[0], cols[1], cols[2]
    tab[3], tab[4] = _twist_cos_sin(cols[3])
    for i in range(n):
        tab[5, i] = 1.0 if rev[i] else np.cos(cols[0][i])
        tab[6, i] = 0.0 if rev[i] else np.sin(cols[0][i])
    tab[7] = rev
    if len(_tables) >= 64:
        _tables.clear()
    # a copy: the caller may change its X_base in place after this call
    hit = _tables[key] = (tab, np.array(cols[4], order="C", copy=True))
    return hit


def _native_chain_table(n, T, is_revolute, X_base):
    """A general chain as the compiled kernels take it, or None (numpy kernels): rows
    ``T_i[:3, :4]`` (12 values) and 1.0 / 0.0 for revolute / prismatic, padded to 16.

    Returns ``(table (n, 16), X_base (4, 4))``, float64 and C-contiguous, kept by value."""
    if not 1 <= n <= NATIVE_MAX_JOINTS:
        return None
    try:
        T = np.asarray(T, dtype=np.float64)
        Xb = np.asarray(X_base, dtype=np.float64)
        rev = np.asarray(is_revolute, dtype=bool)
    except (TypeError, ValueError):
        return None
    if T.shape != (n, 4, 4) or Xb.shape != (4, 4) or rev.shape != (n,):
        return None
    key = b"chain" + T.tobytes() + Xb.tobytes() + rev.tobytes()
    hit = _tables.get(key)
    if hit is not None:
        return hit
    tab = np.zeros((n, 16))
    tab[:, :12] = T[:, :3, :4].reshape(n, 12)
    tab[:, 12] = rev
    if len(_tables) >= 64:
        _tables.clear()
    hit = _tables[key] = (tab, np.array(Xb, order="C", copy=True))
    return hit


def _native_arm(kind, n, a, alpha, d, theta, is_revolute, X_base, T=None):
    """``(kernel, (table, X_base))`` of the compiled ``kind`` (``"fk"``, ``"fk_frames"``,
    ``"fk_jacobian"``) for an arm of ``n`` joints: the general chain's kernel and table
    when ``T`` is given, the DH table's otherwise; ``(None, None)`` when it runs the
    numpy kernels (not built, switched off, or a table they do not take)."""
    if T is not None:
        fn = _native_kernel("coopsim_chain_" + kind)
        nat = fn and _native_chain_table(n, T, is_revolute, X_base)
    else:
        fn = _native_kernel("coopsim_" + kind)
        nat = fn and _native_table(n, a, alpha, d, theta, is_revolute, X_base)
    return (fn, nat) if nat else (None, None)


def _native_call(fn, *args):
    err = fn(*args)
    if err != 0:
        _kernel_failed(err)


def _kernel_failed(err):
    if err == -1:
        raise MemoryError("coopsim native FK kernel: out of memory")
    raise RuntimeError(f"coopsim native FK kernel failed (code {err})")


#: Samples per block in the numpy kernels: the working arrays of a block stay in cache,
#: which is several times faster than one pass over a large batch (memory-bound).
BLOCK = SAMPLE_BLOCK


def fk(q, a, alpha, d, theta, is_revolute, X_base, modified=False, X_tool=None,
       T=None, out=None) -> np.ndarray:
    """Tool poses ``X_BT`` ``(N, 4, 4)`` for joint vectors ``q`` ``(N, n)``.

    ``X_BT = X_base @ A_1(q_1) ... A_n(q_n) @ X_tool`` in the robot's base frame B.
    With ``T`` ``(n, 4, 4)`` (a general chain, see :mod:`coopsim.robots.model`) the
    joints are ``A_i = Rz(q_i) T_i`` or ``Tz(q_i) T_i`` and the DH table is not used.
    ``out`` ``(N, 4, 4)``, when given, receives the poses and is returned (the compiled
    kernel writes straight into it when it is float64 and C-contiguous).
    """
    q = _as_q(q, len(a))
    N = len(q)
    fn, nat = _native_arm("fk", q.shape[1], a, alpha, d, theta, is_revolute, X_base, T)
    if nat:
        tool = None
        if X_tool is not None and not np.array_equal(X_tool, np.eye(4)):
            tool = np.ascontiguousarray(X_tool, dtype=np.float64)
        if tool is None or tool.shape == (4, 4):
            q = np.ascontiguousarray(q, dtype=np.float64)
            direct = out is not None and _writable_f64(out, (N, 4, 4))
            X = out if direct else np.empty((N, 4, 4))
            tp = None if tool is None else _native.ptr(tool)
            if T is not None:
                _native_call(fn, N, q.shape[1], _native.ptr(q), _native.ptr(nat[0]),
                             _native.ptr(nat[1]), tp, _native.ptr(X))
            else:
                _native_call(fn, N, q.shape[1], _native.ptr(q), _native.ptr(nat[0]),
                             _native.ptr(nat[1]), int(bool(modified)), tp, _native.ptr(X))
            if out is not None and not direct:
                out[...] = X
                return out
            return X
    X = _fk_numpy(q, a, alpha, d, theta, is_revolute, X_base, modified, X_tool, T)
    if out is None:
        return X
    out[...] = X
    return out


def _writable_f64(a, shape) -> bool:
    """``a`` can take a kernel's output of ``shape`` in place (float64, C order)."""
    return (isinstance(a, np.ndarray) and a.shape == shape and a.dtype == np.float64
            and a.flags.c_contiguous and a.flags.writeable)


def _fk_numpy(q, a, alpha, d, theta, is_revolute, X_base, modified, X_tool, T):
    """:func:`fk` by the numpy kernels, in blocks of samples."""
    N = len(q)
    out = np.empty((N, 4, 4))
    out[:, 3, :3] = 0.0
    out[:, 3, 3] = 1.0
    for k0 in range(0, N, BLOCK):          # blocks of samples, not single samples
        x, y, z, p = _walk(q[k0:k0 + BLOCK], a, alpha, d, theta, is_revolute, X_base,
                           modified, False, T)
        blk = out[k0:k0 + BLOCK]
        blk[:, :3, 0] = x.T
        blk[:, :3, 1] = y.T
        blk[:, :3, 2] = z.T
        blk[:, :3, 3] = p.T
    if X_tool is not None and not np.array_equal(X_tool, np.eye(4)):
        out = out @ X_tool
    return out


def fk_frames(q, a, alpha, d, theta, is_revolute, X_base, modified=False,
              T=None) -> np.ndarray:
    """All joint frames ``(N, n+1, 4, 4)`` in the base frame: frame 0 (= ``X_base``) to n.

    Frame n is the last DH frame; the tool frame is ``frames[:, n] @ X_tool``. ``T``: a
    general chain (see :func:`fk`).
    """
    q = _as_q(q, len(a))
    N, n = q.shape
    fn, nat = _native_arm("fk_frames", n, a, alpha, d, theta, is_revolute, X_base, T)
    if nat:
        q = np.ascontiguousarray(q, dtype=np.float64)
        out = np.empty((N, n + 1, 4, 4))
        if T is not None:
            _native_call(fn, N, n, _native.ptr(q), _native.ptr(nat[0]), _native.ptr(nat[1]),
                         _native.ptr(out))
        else:
            _native_call(fn, N, n, _native.ptr(q), _native.ptr(nat[0]), _native.ptr(nat[1]),
                         int(bool(modified)), _native.ptr(out))
        return out
    frames = _walk(q, a, alpha, d, theta, is_revolute, X_base, modified, True, T)
    out = np.empty((N, n + 1, 4, 4))
    for k, (x, y, z, p) in enumerate(frames):
        out[:, k, :3, 0] = x.T
        out[:, k, :3, 1] = y.T
        out[:, k, :3, 2] = z.T
        out[:, k, :3, 3] = p.T
    out[:, :, 3, :3] = 0.0
    out[:, :, 3, 3] = 1.0
    return out


def jacobian_from_frames(frames, X_tool, is_revolute, modified=False) -> np.ndarray:
    """Geometric Jacobian ``(N, 6, n)`` ``[v; omega]`` of the tool point, in base frame.

    ``frames`` from :func:`fk_frames`. Joint i turns/slides along z of frame i-1
    (standard DH) or of frame i (modified DH).
    """
    frames = np.asarray(frames)
    n = frames.shape[1] - 1
    p_tool = frames[:, n, :3, :3] @ np.asarray(X_tool)[:3, 3] + frames[:, n, :3, 3]
    sel = slice(1, n + 1) if modified else slice(0, n)
    z = frames[:, sel, :3, 2]            # (N, n, 3)
    o = frames[:, sel, :3, 3]
    rev = np.asarray(is_revolute, dtype=bool)
    Jv = np.where(rev[None, :, None], cross3(z, p_tool[:, None, :] - o), z)
    Jw = np.where(rev[None, :, None], z, 0.0)
    return np.concatenate([np.swapaxes(Jv, 1, 2), np.swapaxes(Jw, 1, 2)], axis=1)


def fk_jacobian(q, a, alpha, d, theta, is_revolute, X_base, modified=False, X_tool=None,
                return_frames=False, T=None):
    """Tool poses ``X_BT`` ``(N, 4, 4)`` and geometric Jacobians ``(N, 6, n)`` in one pass.

    The same chain walk as :func:`fk`, keeping each joint axis ``z`` and origin ``o``
    (``(3, N)`` blocks, in cache): column i is ``[z x (p_tool - o); z]`` for a revolute
    joint and ``[z; 0]`` for a prismatic one, in the base frame. With ``return_frames``
    the joint frames ``(N, n+1, 4, 4)`` of :func:`fk_frames` are returned third.
    ``T``: a general chain (see :func:`fk`; joint i's axis is z of frame i-1, as in
    standard DH).
    """
    q = _as_q(q, len(a))
    N, n = q.shape
    X_tool = np.eye(4) if X_tool is None else np.asarray(X_tool, dtype=float)
    if T is not None:
        modified = False
    fn, nat = _native_arm("fk_jacobian", n, a, alpha, d, theta, is_revolute, X_base, T) \
        if X_tool.shape == (4, 4) else (None, None)
    if nat:
        q = np.ascontiguousarray(q, dtype=np.float64)
        tool = np.ascontiguousarray(X_tool)
        X = np.empty((N, 4, 4))
        J = np.empty((N, 6, n))
        F = np.empty((N, n + 1, 4, 4)) if return_frames else None
        rot = int(not np.array_equal(X_tool[:3, :3], np.eye(3)))
        Fp = None if F is None else _native.ptr(F)
        if T is not None:
            _native_call(fn, N, n, _native.ptr(q), _native.ptr(nat[0]), _native.ptr(nat[1]),
                         _native.ptr(tool), rot, _native.ptr(X), _native.ptr(J), Fp)
        else:
            _native_call(fn, N, n, _native.ptr(q), _native.ptr(nat[0]), _native.ptr(nat[1]),
                         int(bool(modified)), _native.ptr(tool), rot, _native.ptr(X),
                         _native.ptr(J), Fp)
        return (X, J, F) if return_frames else (X, J)
    t = X_tool[:3, 3]
    rev = np.asarray(is_revolute, dtype=bool)
    X = np.empty((N, 4, 4))
    X[:, 3, :3] = 0.0
    X[:, 3, 3] = 1.0
    J = np.empty((N, 6, n))
    F = None
    if return_frames:
        F = np.empty((N, n + 1, 4, 4))
        F[:, :, 3, :3] = 0.0
        F[:, :, 3, 3] = 1.0
    for k0 in range(0, N, BLOCK):
        k1 = min(N, k0 + BLOCK)
        frames = _walk(q[k0:k1], a, alpha, d, theta, is_revolute, X_base, modified, True, T)
        if F is not None:
            # (n+1, 4 columns, 3 rows, B) component-major, then one transposing copy
            Fc = np.array(frames)
            F[k0:k1, :, :3, :] = Fc.transpose(3, 0, 2, 1)
        x, y, z, p = frames[-1]
        pt = p + x * t[0] + y * t[1] + z * t[2]
        Jc = np.empty((6, n, k1 - k0))          # component-major, one transpose at the end
        for i in range(n):
            _, _, zi, oi = frames[i + 1] if modified else frames[i]
            if rev[i]:
                r = pt - oi
                np.multiply(zi[1], r[2], out=Jc[0, i])
                Jc[0, i] -= zi[2] * r[1]
                np.multiply(zi[2], r[0], out=Jc[1, i])
                Jc[1, i] -= zi[0] * r[2]
                np.multiply(zi[0], r[1], out=Jc[2, i])
                Jc[2, i] -= zi[1] * r[0]
                Jc[3:, i] = zi
            else:
                Jc[:3, i] = zi
                Jc[3:, i] = 0.0
        J[k0:k1] = Jc.transpose(2, 0, 1)
        blk = X[k0:k1]
        blk[:, :3, 0] = x.T
        blk[:, :3, 1] = y.T
        blk[:, :3, 2] = z.T
        blk[:, :3, 3] = pt.T
    if not np.array_equal(X_tool[:3, :3], np.eye(3)):
        X[:, :3, :3] = X[:, :3, :3] @ X_tool[:3, :3]
    return (X, J, F) if return_frames else (X, J)


def jacobian(q, a, alpha, d, theta, is_revolute, X_base, modified=False, X_tool=None,
             T=None):
    """Geometric Jacobian ``(N, 6, n)`` in the base frame: ``[v; omega] = J @ qdot``."""
    return fk_jacobian(q, a, alpha, d, theta, is_revolute, X_base, modified, X_tool,
                       T=T)[1]


def manipulability(J) -> np.ndarray:
    """Yoshikawa's measure ``sqrt(det(J J^T))`` ``(N,)`` (``sqrt(det(J^T J))`` if n < 6)."""
    J = np.asarray(J, dtype=float)
    M = J @ np.swapaxes(J, -1, -2) if J.shape[-1] >= J.shape[-2] else np.swapaxes(J, -1, -2) @ J
    return np.sqrt(np.clip(np.linalg.det(M), 0.0, None))


# --- model-level conveniences -----------------------------------------------------

def forward_kinematics(model, q) -> np.ndarray:
    """Tool poses ``X_BT`` ``(N, 4, 4)`` of ``model`` at joint vectors ``q`` ``(N, n)``.

    One configuration, ``q`` a numpy array of shape ``(n,)``, gives shape ``(1, 4, 4)``
    and is checked whole (length, every value finite: else :class:`InputError`). With
    the compiled kernels it takes a direct path: what the kernel needs is prepared once
    per model (its kinematic arrays are read-only) and each call is one kernel call on
    that configuration (same values as :func:`fk`, bit for bit).
    """
    if type(q) is np.ndarray and q.ndim == 1:
        entry = _one.get(id(model))
        if entry is None or entry[0]() is not model:
            entry = _one_entry(model)
        if entry[1] is not None and q.shape == entry[3] and q.dtype is _F64 \
                and not _switched_off():
            return entry[1](q)
        check_joint_vectors(q, model.n)     # the general path's check does not ask finite
    return fk(q, X_tool=model.X_tool, **model.dh_args())


def geometric_jacobian(model, q) -> np.ndarray:
    """Geometric Jacobian ``(N, 6, n)`` of ``model``'s tool point in its base frame.

    One configuration ``q`` ``(n,)`` gives ``(1, 6, n)``, checked and computed as in
    :func:`forward_kinematics` (one kernel call, the same values as :func:`jacobian`).
    """
    if type(q) is np.ndarray and q.ndim == 1:
        entry = _one.get(id(model))
        if entry is None or entry[0]() is not model:
            entry = _one_entry(model)
        if entry[2] is not None and q.shape == entry[3] and q.dtype is _F64 \
                and not _switched_off():
            return entry[2](q)
        check_joint_vectors(q, model.n)
    return jacobian(q, X_tool=model.X_tool, **model.dh_args())


#: The one-configuration paths, per model while it lives: ``id(model) -> (weak
#: reference to the model, fk(q) or None, jacobian(q) or None, (n,))``. Kept beside the
#: model, not in it: ``model.__dict__`` stays its fields (and a model pickles to a dask
#: worker without ctypes objects). The weak reference tells a reused id from its model.
_one: dict = {}
_F64 = np.dtype(np.float64)

# COOPSIM_NATIVE is read at every call, as coopsim._native.library() does, but from
# os.environ's own dict of encoded names: os.environ.get(name) of an absent name raises
# and catches a KeyError inside, which costs more than the kernel call here.
try:
    _ENV_KEY, _ENV_OFF = os.environ.encodekey(_native.ENV_SWITCH), os.environ.encodevalue("0")
except AttributeError:          # not CPython's os.environ
    _ENV_KEY = _ENV_OFF = None


def _switched_off() -> bool:
    """``COOPSIM_NATIVE=0`` now (the numpy kernels are asked for)."""
    try:
        return os.environ._data.get(_ENV_KEY) == _ENV_OFF
    except AttributeError:
        return os.environ.get(_native.ENV_SWITCH) == "0"


def _one_entry(model):
    """Prepare (once per model) and keep the one-configuration kernel calls of
    ``model``; ``(ref, None, None, (n,))`` when they cannot run (numpy kernels, a model
    whose arrays are not a RobotModel's read-only ones, an unusual table)."""
    try:
        ref = weakref.ref(model, lambda _r, key=id(model): _one.pop(key, None))
    except TypeError:                     # not weak-referenceable: never kept
        return (lambda: model, None, None, None)
    fk1 = jac1 = None
    if _native.available():     # built (whether COOPSIM_NATIVE switches it off now or not)
        fk1, jac1 = _one_calls(model)
    entry = _one[id(model)] = (ref, fk1, jac1, (model.n,))
    return entry


def _one_calls(model):
    """``(fk(q), jacobian(q))`` for one configuration of ``model``, each one kernel
    call, or ``(None, None)``.

    Where the library module has ``fk_one`` and ``jacobian_one`` (``_native/module.c``),
    each is :func:`_module_call`: the kernel on the caller's ``q`` into a new array, the
    model's table addresses packed here once. Otherwise each has its own buffers (``q``
    is copied in, the result copied out) whose addresses, like the model's table's, are
    ctypes arguments built here once: taking an array's address costs more than the
    kernel on one configuration. A lock per model keeps threads from sharing the
    buffers; each call is :func:`_ready_call`.
    """
    arrays = (model.a, model.alpha, model.d, model.theta, model.X_base, model.X_tool,
              model.joint_T)
    if any(v is not None and (type(v) is not np.ndarray or v.flags.writeable)
           for v in arrays):
        return None, None       # not a RobotModel's read-only arrays: nothing kept
    n = model.n
    rev = model.is_revolute
    chain = model.joint_T is not None
    if chain:
        nat = _native_chain_table(n, model.joint_T, rev, model.X_base)
    else:
        nat = _native_table(n, model.a, model.alpha, model.d, model.theta, rev,
                            model.X_base)
    X_tool = np.ascontiguousarray(model.X_tool, dtype=np.float64)
    if not nat or X_tool.shape != (4, 4):
        return None, None
    tool_is_eye = np.array_equal(X_tool, np.eye(4))
    rot_tool = int(not np.array_equal(X_tool[:3, :3], np.eye(3)))
    keep = (nat, X_tool)             # the kernels are given these arrays' addresses

    fast_fk, fast_jac = _native.module_function("fk_one"), \
        _native.module_function("jacobian_one")
    if fast_fk is not None and fast_jac is not None:
        def spec(tool):
            # module.c's one_spec_t: the model's table addresses, packed once
            return struct.pack("=qqqqQQQ", int(chain), n,
                               0 if chain else int(bool(model.modified)), rot_tool,
                               _native.ptr(nat[0]), _native.ptr(nat[1]), tool)
        # the kernel on the caller's q into a new array, no shared buffers (the FK
        # without a tool when it is the identity, as coopsim_fk takes it)
        return (_module_call(fast_fk, spec(0 if tool_is_eye else _native.ptr(X_tool)),
                             (1, 4, 4), keep),
                _module_call(fast_jac, spec(_native.ptr(X_tool)), (1, 6, n), keep))

    # a library without them: ctypes calls with ready arguments on buffers of their own
    lib = _native._load()[0]          # the library, whatever the switch says now
    vp, i32, i64 = ctypes.c_void_p, ctypes.c_int32, ctypes.c_int64

    def kernel(name):
        # a function object of its own (CDLL[name] is not the shared, declared one),
        # called with ready ctypes arguments: no per-call conversion
        f = lib[name]
        f.restype = ctypes.c_int
        f.argtypes = None
        return f

    table = (vp(_native.ptr(nat[0])), vp(_native.ptr(nat[1])))
    mod = () if chain else (i32(int(bool(model.modified))),)
    lock = threading.Lock()
    q_fk = np.zeros(n)
    X = np.empty((1, 4, 4))
    args_fk = (i64(1), i32(n), vp(_native.ptr(q_fk))) + table + mod + (
        None if tool_is_eye else vp(_native.ptr(X_tool)), vp(_native.ptr(X)))
    fk_one = _ready_call(kernel("coopsim_chain_fk" if chain else "coopsim_fk"), args_fk,
                         q_fk, X, lock, keep)

    q_j = np.zeros(n)
    XJ = np.empty((1, 4, 4))
    J = np.empty((1, 6, n))
    rot = i32(rot_tool)
    args_j = (i64(1), i32(n), vp(_native.ptr(q_j))) + table + mod + (
        vp(_native.ptr(X_tool)), rot, vp(_native.ptr(XJ)), vp(_native.ptr(J)), None)
    jac_one = _ready_call(kernel("coopsim_chain_fk_jacobian" if chain else
                                 "coopsim_fk_jacobian"), args_j, q_j, J, lock, (keep, XJ))
    return fk_one, jac_one


def _ready_call(call, args, q_in, out, lock, keep):
    """``f(q)``: one kernel call with the ready ``args``: ``q`` copied into ``q_in``
    (checked finite as a sum of Python floats: NaN and infinity propagate, with no
    floating-point warning; a sum beyond 1e308 is refused as too large), a copy of
    ``out`` returned. ``f.keep`` holds every other array whose address is in ``args``
    (a closure keeps only the names it reads: an output buffer the kernel writes but
    ``f`` never reads, freed with the preparing frame, would be written after its
    release)."""
    isfinite = math.isfinite

    def one(q):
        with lock:
            q_in[:] = q
            if not isfinite(sum(q_in.tolist())):
                _not_finite(q)
            err = call(*args)
            if err:
                _kernel_failed(err)
            return out.copy()

    one.keep = keep
    return one


#: ``fk_one``'s and ``jacobian_one``'s status for joint values whose sum is not finite
#: (``ONE_NOT_FINITE`` in ``module.c``)
_ONE_NOT_FINITE = 1000


def _module_call(fast, spec, shape, keep):
    """``f(q)``: ``module.c``'s ``fk_one`` or ``jacobian_one`` (``fast``) on ``q``
    (float64, ``(n,)``) into a new array of ``shape``; ``q`` checked finite as in
    :func:`_ready_call`. ``f.keep`` holds the arrays whose addresses ``spec`` packs."""
    empty = np.empty

    def one(q):
        X = empty(shape)
        try:
            err = fast(spec, q, X)
        except (ValueError, BufferError):     # a strided view: its values side by side
            err = fast(spec, np.ascontiguousarray(q, dtype=np.float64), X)
        if err:
            if err == _ONE_NOT_FINITE:
                _not_finite(q)
            _kernel_failed(err)
        return X

    one.keep = keep
    return one


def _not_finite(q):
    check_finite(q, "q")                  # names the first NaN or infinite entry
    raise InputError("joint values too large: their sum exceeds 1e308", "q")


def joint_frames(model, q) -> np.ndarray:
    """All joint frames ``(N, n+1, 4, 4)`` of ``model`` (see :func:`fk_frames`)."""
    return fk_frames(q, **model.dh_args())


def jacobian_dot_qd(frames, X_tool, is_revolute, qd, modified=False) -> np.ndarray:
    """The bias acceleration ``dJ/dt @ qd`` ``(N, 6)`` of the tool point, in base frame.

    With it, ``[a; alpha] = J @ qdd + jacobian_dot_qd(...)``, so joint accelerations
    follow from a tool acceleration without differentiating samples.
    ``frames`` from :func:`fk_frames`, ``qd`` ``(N, n)``.

    Joint k's axis ``z_k`` (at ``o_k``) is fixed in a frame that turns with
    ``w_k = sum_{j<k} z_j qd_j`` (revolute j), so ``dz_k/dt = w_k x z_k``;
    for a revolute joint ``d/dt [z x (p - o)] = dz x (p - o) + z x (dp - do)``.
    """
    frames = np.asarray(frames)
    qd = np.asarray(qd, dtype=float)
    N = len(qd)
    if N <= _BIAS_BLOCK:
        return _jacobian_dot_qd_block(frames, X_tool, is_revolute, qd, modified)
    out = np.empty((N, 6))
    for k0 in range(0, N, _BIAS_BLOCK):     # blocks of samples: same values, in cache
        sl = slice(k0, k0 + _BIAS_BLOCK)
        out[sl] = _jacobian_dot_qd_block(frames[sl], X_tool, is_revolute, qd[sl], modified)
    return out


#: Samples per block of :func:`jacobian_dot_qd`: its ~20 temporaries of (block, 3) stay
#: in the L2 cache (3-5x faster than one pass over 30,000 samples; 8,192 is already
#: slower than 1,024-2,048).
_BIAS_BLOCK = 2048


def _jacobian_dot_qd_block(frames, X_tool, is_revolute, qd, modified):
    n = frames.shape[1] - 1
    sel = slice(1, n + 1) if modified else slice(0, n)
    z = frames[:, sel, :3, 2]
    o = frames[:, sel, :3, 3]
    p = frames[:, n, :3, :3] @ np.asarray(X_tool)[:3, 3] + frames[:, n, :3, 3]
    rev = np.asarray(is_revolute, dtype=bool)
    N = len(qd)
    w = np.zeros((N, 3))        # angular velocity of the frame holding the current axis
    out_v = np.zeros((N, 3))
    out_w = np.zeros((N, 3))
    # velocity of the tool point and of every axis origin (sum of the joints before it)
    Jv = np.where(rev[None, :, None], cross3(z, p[:, None, :] - o), z)
    p_dot = np.einsum("nkj,nk->nj", Jv, qd)
    for k in range(n):
        zdot = cross3(w, z[:, k])
        # origin velocity of axis k: contributions of joints j < k
        o_dot = np.zeros((N, 3))
        for j in range(k):
            if rev[j]:
                o_dot += cross3(z[:, j], o[:, k] - o[:, j]) * qd[:, j:j + 1]
            else:
                o_dot += z[:, j] * qd[:, j:j + 1]
        if rev[k]:
            out_v += (cross3(zdot, p - o[:, k]) + cross3(z[:, k], p_dot - o_dot)) * qd[:, k:k + 1]
            out_w += zdot * qd[:, k:k + 1]
            w = w + z[:, k] * qd[:, k:k + 1]
        else:
            out_v += zdot * qd[:, k:k + 1]
    return np.concatenate([out_v, out_w], axis=1)
