"""Batched rotation parameterisations.

Shapes follow the batch convention: the last dimension (vectors) or the last two
dimensions (matrices) hold individual rotations, e.g. ``(..., 3, 3)``.

Conversions are named ``<target>_from_<source>``. They are written here in numpy:
rotation matrix -> quaternion by Shepperd's largest-pivot rule, Rodrigues' formula,
and Euler angles from the quaternion by Bernardes & Viollet ("Quaternion to Euler
angles conversion: a direct, general and computationally efficient method", PLOS ONE
17(11), 2022), the methods scipy's ``Rotation`` uses. scipy is not used for them:
importing ``scipy.spatial`` loads kd-trees, sparse matrices and distance functions
(0.3-0.5 s, the largest part of a command's start-up) for a few lines of arithmetic.
The tests compare every conversion with scipy's. On top of the numerics this module
adds the project's conventions (named Euler conventions, continuity along sequences,
the Euler-rate map needed by trajectory planning).

Quaternions are scalar-last ``[x, y, z, w]`` (scipy's and the exports' order).
"""

from __future__ import annotations

import numpy as np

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


def _tail(arr, shape: tuple[int, ...], what: str) -> np.ndarray:
    """``arr`` as float64 with trailing dimensions ``shape`` (else a ValueError)."""
    arr = np.asarray(arr, dtype=float)
    k = len(shape)
    if arr.ndim < k or arr.shape[arr.ndim - k:] != shape:
        raise ValueError(f"expected {what} of shape (..., {', '.join(map(str, shape))}), "
                         f"got shape {arr.shape}")
    return arr


def _quat_from_matrix(R: np.ndarray) -> np.ndarray:
    """Unit quaternions ``(..., 4)`` ``[x, y, z, w]`` of rotation matrices ``(..., 3, 3)``.

    Shepperd's rule: of ``4 w^2 - 1 = trace`` and ``4 x^2 - 1 = 2 R00 - trace`` (and y,
    z) the largest is formed from the diagonal and the other three from sums and
    differences of off-diagonal pairs, so no entry comes from a small difference. The
    same choice and scaling as scipy's ``Rotation.from_matrix`` (scipy first replaces a
    matrix further than 1e-12 from orthonormal by its nearest rotation; here the
    final normalisation absorbs such round-off, and the callers' matrices pass
    ``check_rotation``).
    """
    r00, r11, r22 = R[..., 0, 0], R[..., 1, 1], R[..., 2, 2]
    tr = r00 + r11 + r22
    choice = np.argmax(np.stack([r00, r11, r22, tr], axis=-1), axis=-1)
    s10 = R[..., 1, 0] + R[..., 0, 1]
    s20 = R[..., 2, 0] + R[..., 0, 2]
    s21 = R[..., 2, 1] + R[..., 1, 2]
    d21 = R[..., 2, 1] - R[..., 1, 2]
    d02 = R[..., 0, 2] - R[..., 2, 0]
    d10 = R[..., 1, 0] - R[..., 0, 1]
    cases = np.stack([
        np.stack([1 - tr + 2 * r00, s10, s20, d21], axis=-1),
        np.stack([s10, 1 - tr + 2 * r11, s21, d02], axis=-1),
        np.stack([s20, s21, 1 - tr + 2 * r22, d10], axis=-1),
        np.stack([d21, d02, d10, 1 + tr], axis=-1)], axis=-2)     # (..., 4 cases, 4)
    q = np.take_along_axis(cases, choice[..., None, None], axis=-2)[..., 0, :]
    return q / np.linalg.norm(q, axis=-1, keepdims=True)


def _matrix_from_unit_quat(q: np.ndarray) -> np.ndarray:
    """Rotation matrices ``(..., 3, 3)`` of unit quaternions ``[x, y, z, w]``."""
    x, y, z, w = q[..., 0], q[..., 1], q[..., 2], q[..., 3]
    x2, y2, z2, w2 = x * x, y * y, z * z, w * w
    xy, zw, xz, yw, yz, xw = x * y, z * w, x * z, y * w, y * z, x * w
    R = np.empty(q.shape[:-1] + (3, 3))
    R[..., 0, 0] = x2 - y2 - z2 + w2
    R[..., 0, 1] = 2 * (xy - zw)
    R[..., 0, 2] = 2 * (xz + yw)
    R[..., 1, 0] = 2 * (xy + zw)
    R[..., 1, 1] = -x2 + y2 - z2 + w2
    R[..., 1, 2] = 2 * (yz - xw)
    R[..., 2, 0] = 2 * (xz - yw)
    R[..., 2, 1] = 2 * (yz + xw)
    R[..., 2, 2] = -x2 - y2 + z2 + w2
    return R


def _rotvec_from_quat(q: np.ndarray) -> np.ndarray:
    """Rotation vectors ``(..., 3)``, angle in ``[0, pi]``, of unit quaternions."""
    q = np.where((q[..., 3] < 0)[..., None], -q, q)          # w >= 0: angle <= pi
    v = q[..., :3]
    angle = 2.0 * np.arctan2(np.linalg.norm(v, axis=-1), q[..., 3])
    small = angle <= 1e-3
    a2 = angle * angle
    # |v| = sin(angle / 2): r = v * angle / sin(angle / 2), its series near 0
    with np.errstate(divide="ignore", invalid="ignore"):
        scale = np.where(small, 2.0 + a2 / 12.0 + 7.0 * a2 * a2 / 2880.0,
                         angle / np.sin(angle / 2.0))
    return scale[..., None] * v


def _matrix_from_rotvec(r: np.ndarray) -> np.ndarray:
    """Rodrigues: ``R = I + sin(t)/t [r]x + (1 - cos t)/t^2 [r]x^2`` with ``t = |r|``
    (Taylor series of both factors below 1e-3 rad)."""
    t2 = np.einsum("...i,...i->...", r, r)
    t = np.sqrt(t2)
    small = t <= 1e-3
    with np.errstate(divide="ignore", invalid="ignore"):
        a = np.where(small, 1.0 - t2 / 6.0 + t2 * t2 / 120.0, np.sin(t) / t)
        b = np.where(small, 0.5 - t2 / 24.0 + t2 * t2 / 720.0, (1.0 - np.cos(t)) / t2)
    x, y, z = r[..., 0], r[..., 1], r[..., 2]
    R = np.empty(r.shape[:-1] + (3, 3))
    # [r]x^2 = r r^T - t^2 I
    R[..., 0, 0] = 1.0 + b * (x * x - t2)
    R[..., 1, 1] = 1.0 + b * (y * y - t2)
    R[..., 2, 2] = 1.0 + b * (z * z - t2)
    R[..., 0, 1] = b * x * y - a * z
    R[..., 1, 0] = b * x * y + a * z
    R[..., 0, 2] = b * x * z + a * y
    R[..., 2, 0] = b * x * z - a * y
    R[..., 1, 2] = b * y * z - a * x
    R[..., 2, 1] = b * y * z + a * x
    return R


def _elementary(axis: int, t: np.ndarray) -> np.ndarray:
    """Rotations ``(..., 3, 3)`` by angles ``t`` about coordinate axis 0, 1 or 2."""
    c, s = np.cos(t), np.sin(t)
    R = np.zeros(t.shape + (3, 3))
    i, j = (axis + 1) % 3, (axis + 2) % 3
    R[..., axis, axis] = 1.0
    R[..., i, i] = c
    R[..., j, j] = c
    R[..., i, j] = -s
    R[..., j, i] = s
    return R


def _euler_from_quat(q: np.ndarray, conv: str) -> np.ndarray:
    """Euler angles ``(..., 3)`` of unit quaternions (Bernardes & Viollet 2022).

    Written for extrinsic sequences (an intrinsic one is the reversed extrinsic one
    with its angles reversed). At gimbal lock (second angle within 1e-7 of 0 or pi) the
    third angle is set to zero and the first carries the whole turn, as scipy does.
    Angles in ``[-pi, pi)``; the second in ``[0, pi]`` for symmetric sequences (ZYZ)
    and in ``[-pi/2, pi/2]`` otherwise.
    """
    extrinsic = conv.islower()
    axes = ["xyz".index(ch) for ch in conv.lower()]
    if not extrinsic:
        axes = axes[::-1]
    i, j, k = axes
    symmetric = i == k
    if symmetric:
        k = 3 - i - j
    sign = float((i - j) * (j - k) * (k - i) // 2)      # +1 for an even permutation
    w = q[..., 3]
    if symmetric:
        a, b, c, d = w, q[..., i], q[..., j], q[..., k] * sign
    else:   # the quaternion turned by pi/2 about the middle axis: a symmetric sequence
        a, b = w - q[..., j], q[..., i] + q[..., k] * sign
        c, d = q[..., j] + w, q[..., k] * sign - q[..., i]
    half_sum = np.arctan2(b, a)
    half_diff = np.arctan2(d, c)
    ang = np.zeros(q.shape[:-1] + (3,))
    ang[..., 1] = 2.0 * np.arctan2(np.hypot(c, d), np.hypot(a, b))
    eps = 1e-7
    near0 = np.abs(ang[..., 1]) <= eps
    near_pi = np.abs(ang[..., 1] - np.pi) <= eps
    regular = ~(near0 | near_pi)
    first, third = (0, 2) if extrinsic else (2, 0)
    ang[..., 0] = np.where(near0, 2.0 * half_sum,
                           2.0 * half_diff * (-1.0 if extrinsic else 1.0))
    ang[..., first] = np.where(regular, half_sum - half_diff, ang[..., first])
    a3 = np.where(regular, half_sum + half_diff, ang[..., third])
    if not symmetric:
        a3 = a3 * sign
        ang[..., 1] -= np.pi / 2
    ang[..., third] = a3
    return (ang + np.pi) % (2 * np.pi) - np.pi


def unwrap_angles(angles, axis: int = 0) -> np.ndarray:
    """Remove 2*pi jumps between neighbouring samples along ``axis``."""
    return np.unwrap(np.asarray(angles, dtype=float), axis=axis)


def matrices_from_euler(angles, convention: str = DEFAULT_EULER) -> np.ndarray:
    """Rotation matrices ``(..., 3, 3)`` from Euler angles ``(..., 3)`` in radians.

    ``convention`` is scipy's: uppercase intrinsic (default ``"ZYX"``: first about z,
    then the new y, then the new x), lowercase extrinsic.
    """
    conv = _check_convention(convention)
    a = _tail(angles, (3,), "Euler angles")
    Rs = [_elementary("xyz".index(ch), a[..., k]) for k, ch in enumerate(conv.lower())]
    # intrinsic A-B-C: R = R_A R_B R_C; extrinsic a-b-c: R = R_c R_b R_a
    return Rs[0] @ Rs[1] @ Rs[2] if conv.isupper() else Rs[2] @ Rs[1] @ Rs[0]


def euler_from_matrices(R, convention: str = DEFAULT_EULER, continuous: bool = True,
                        axis: int = 0) -> np.ndarray:
    """Euler angles ``(..., 3)`` from rotation matrices ``(..., 3, 3)``.

    With ``continuous`` (default) the angles of a sequence along ``axis`` are
    unwrapped so that neighbouring samples never jump by 2*pi.
    """
    conv = _check_convention(convention)
    e = _euler_from_quat(_quat_from_matrix(_tail(R, (3, 3), "rotation matrices")), conv)
    if continuous and e.ndim >= 2:
        e = unwrap_angles(e, axis=axis)
    return e


def matrices_from_axis_angle(rotvec) -> np.ndarray:
    """Rotation matrices from equivalent-axis vectors ``axis * angle`` ``(..., 3)``."""
    return _matrix_from_rotvec(_tail(rotvec, (3,), "rotation vectors"))


def axis_angle_from_matrices(R, continuous: bool = True, axis: int = 0) -> np.ndarray:
    """Equivalent-axis vectors ``axis * angle`` ``(..., 3)``, angle in ``[0, pi]``.

    With ``continuous``, a sequence along ``axis`` is made continuous: each vector is
    replaced by the equivalent ``(angle + 2 pi m) * axis`` nearest the previous one.
    """
    r = _rotvec_from_quat(_quat_from_matrix(_tail(R, (3, 3), "rotation matrices")))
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
    q = _quat_from_matrix(_tail(R, (3, 3), "rotation matrices"))
    if continuous and q.ndim == 2 and len(q) > 1 and axis == 0:
        dots = np.einsum("ij,ij->i", q[1:], q[:-1])
        flips = np.concatenate([[1.0], np.cumprod(np.where(dots < 0, -1.0, 1.0))])
        q = q * flips[:, None]
    return q


def matrices_from_quaternions(quat) -> np.ndarray:
    """Rotation matrices from quaternions ``[x, y, z, w]`` (normalised first)."""
    quat = _tail(quat, (4,), "quaternions")
    norm = np.linalg.norm(quat, axis=-1, keepdims=True)
    if np.any(norm < 1e-12):
        raise InputError("zero quaternion cannot be normalised", "quaternion")
    return _matrix_from_unit_quat(quat / norm)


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
