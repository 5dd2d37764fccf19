"""Batched rotation parameterisations.

Shapes follow the batch convention: the last dimension (vectors) or the last two
dimensions (matrices) hold individual rotations, e.g. ``(..., 3, 3)``.

Conversions are named ``<target>_from_<source>``. scipy's
:class:`~scipy.spatial.transform.Rotation` does the numerics; this module adds the
project's conventions (named Euler conventions, continuity along sequences, the
Euler-rate map needed by trajectory planning).

Quaternions are scalar-last ``[x, y, z, w]`` (scipy's and the exports' order).
"""

from __future__ import annotations

import numpy as np
from scipy.spatial.transform import Rotation

from coopsim.errors import InputError

#: Default Euler convention: intrinsic Z-Y-X (yaw-pitch-roll), regular at the identity.
DEFAULT_EULER = "ZYX"

_VALID_AXES = set("XYZ")


def _check_convention(convention: str) -> str:
    """Validate a scipy-style convention: uppercase = intrinsic, lowercase = extrinsic."""
    if (not isinstance(convention, str) or len(convention) != 3
            or not (convention.isupper() or convention.islower())
            or set(convention.upper()) - _VALID_AXES
            or convention[0].upper() == convention[1].upper()
            or convention[1].upper() == convention[2].upper()):
        raise InputError(
            f"unknown Euler convention {convention!r}: use three axes from X, Y, Z with no "
            "two neighbours equal, uppercase for intrinsic (e.g. 'ZYX') or lowercase for "
            "extrinsic (e.g. 'xyz')", "euler_convention")
    return convention


def skew(v) -> np.ndarray:
    """Skew-symmetric matrices ``[v]x`` of shape ``(..., 3, 3)`` from vectors ``(..., 3)``.

    ``skew(a) @ b == cross(a, b)``; this is the paper's ``p3i`` in equation (4).
    """
    v = np.asarray(v, dtype=float)
    S = np.zeros(v.shape[:-1] + (3, 3))
    S[..., 0, 1] = -v[..., 2]
    S[..., 0, 2] = v[..., 1]
    S[..., 1, 0] = v[..., 2]
    S[..., 1, 2] = -v[..., 0]
    S[..., 2, 0] = -v[..., 1]
    S[..., 2, 1] = v[..., 0]
    return S


def _batched(fn, arr, tail_in: int):
    """Apply a scipy Rotation constructor/getter to an arbitrary leading batch."""
    arr = np.asarray(arr, dtype=float)
    lead = arr.shape[: arr.ndim - tail_in]
    flat = arr.reshape((-1,) + arr.shape[arr.ndim - tail_in:])
    out = fn(flat)
    return out.reshape(lead + out.shape[1:])


def unwrap_angles(angles, axis: int = 0) -> np.ndarray:
    """Remove 2*pi jumps between neighbouring samples along ``axis``."""
    return np.unwrap(np.asarray(angles, dtype=float), axis=axis)


def matrices_from_euler(angles, convention: str = DEFAULT_EULER) -> np.ndarray:
    """Rotation matrices ``(..., 3, 3)`` from Euler angles ``(..., 3)`` in radians.

    ``convention`` is scipy's: uppercase intrinsic (default ``"ZYX"``: first about z,
    then the new y, then the new x), lowercase extrinsic.
    """
    conv = _check_convention(convention)
    return _batched(lambda a: Rotation.from_euler(conv, a).as_matrix(), angles, 1)


def euler_from_matrices(R, convention: str = DEFAULT_EULER, continuous: bool = True,
                        axis: int = 0) -> np.ndarray:
    """Euler angles ``(..., 3)`` from rotation matrices ``(..., 3, 3)``.

    With ``continuous`` (default) the angles of a sequence along ``axis`` are
    unwrapped so that neighbouring samples never jump by 2*pi.
    """
    import warnings

    conv = _check_convention(convention)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # gimbal-lock warning: the angles are still valid
        e = _batched(lambda m: Rotation.from_matrix(m).as_euler(conv), R, 2)
    if continuous and e.ndim >= 2:
        e = unwrap_angles(e, axis=axis)
    return e


def matrices_from_axis_angle(rotvec) -> np.ndarray:
    """Rotation matrices from equivalent-axis vectors ``axis * angle`` ``(..., 3)``."""
    return _batched(lambda r: Rotation.from_rotvec(r).as_matrix(), rotvec, 1)


def axis_angle_from_matrices(R, continuous: bool = True, axis: int = 0) -> np.ndarray:
    """Equivalent-axis vectors ``axis * angle`` ``(..., 3)``, angle in ``[0, pi]``.

    With ``continuous``, a sequence along ``axis`` is made continuous: each vector is
    replaced by the equivalent ``(angle + 2 pi m) * axis`` nearest the previous one.
    """
    r = _batched(lambda m: Rotation.from_matrix(m).as_rotvec(), R, 2)
    if continuous and r.ndim == 2 and len(r) > 1 and axis == 0:
        r = r.copy()
        for k in range(1, len(r)):  # sequence walk is inherently sequential; cheap per sample
            ang = np.linalg.norm(r[k])
            prev = np.linalg.norm(r[k - 1])
            # (ang + 2 pi m) * axis is the same rotation for every integer m: take the
            # one nearest the previous sample (a sequence may turn many times). At a
            # zero angle the axis is free: keep the previous one.
            if ang > 1e-12 or prev > 1e-12:
                u = r[k] / ang if ang > 1e-12 else r[k - 1] / prev
                m = np.rint((u @ r[k - 1] - ang) / (2 * np.pi))
                r[k] = u * (ang + 2 * np.pi * m)
    return r


def quaternions_from_matrices(R, continuous: bool = True, axis: int = 0) -> np.ndarray:
    """Unit quaternions ``[x, y, z, w]`` ``(..., 4)`` from rotation matrices.

    With ``continuous``, the sign of each quaternion in a sequence is chosen so that
    neighbours have a non-negative dot product (no q -> -q flips).
    """
    q = _batched(lambda m: Rotation.from_matrix(m).as_quat(), R, 2)
    if continuous and q.ndim == 2 and len(q) > 1 and axis == 0:
        dots = np.einsum("ij,ij->i", q[1:], q[:-1])
        flips = np.concatenate([[1.0], np.cumprod(np.where(dots < 0, -1.0, 1.0))])
        q = q * flips[:, None]
    return q


def matrices_from_quaternions(quat) -> np.ndarray:
    """Rotation matrices from quaternions ``[x, y, z, w]`` (normalised first)."""
    quat = np.asarray(quat, dtype=float)
    norm = np.linalg.norm(quat, axis=-1)
    if np.any(norm < 1e-12):
        raise InputError("zero quaternion cannot be normalised", "quaternion")
    return _batched(lambda q: Rotation.from_quat(q).as_matrix(), quat, 1)


def _axis_vector(ch: str) -> np.ndarray:
    return np.eye(3)["XYZ".index(ch.upper())]


def euler_rate_matrices(angles, convention: str = DEFAULT_EULER) -> np.ndarray:
    """Map ``E(angles)`` ``(..., 3, 3)`` with ``omega = E @ d(angles)/dt``.

    ``omega`` is the angular velocity expressed in the fixed (reference) frame.
    For intrinsic ``a-b-c``: ``R = Ra(t1) Rb(t2) Rc(t3)`` and
    ``omega = e_a t1' + Ra e_b t2' + Ra Rb e_c t3'``. Extrinsic conventions are the
    intrinsic ones read in reverse order.
    """
    conv = _check_convention(convention)
    angles = np.asarray(angles, dtype=float)
    intrinsic = conv.isupper()
    axes = conv.upper()
    # Express as intrinsic sequence of axes with the angles matching that order.
    if not intrinsic:
        axes = axes[::-1]
        angles = angles[..., ::-1]
    E = np.empty(angles.shape[:-1] + (3, 3))
    R_acc = np.broadcast_to(np.eye(3), angles.shape[:-1] + (3, 3))
    cols = []
    for k, ch in enumerate(axes):
        e = _axis_vector(ch)
        cols.append(R_acc @ e)
        rotvec = angles[..., k:k + 1] * e
        R_acc = R_acc @ matrices_from_axis_angle(rotvec)
    if not intrinsic:
        cols = cols[::-1]
    for k in range(3):
        E[..., :, k] = cols[k]
    return E
