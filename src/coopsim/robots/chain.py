"""General kinematic chains: joints placed by fixed transforms, turning about any axis.

A URDF arm is a chain of links; joint i places its child link by a fixed transform
``O_i`` (URDF ``<origin xyz rpy>``) from its parent link and then turns about (or slides
along) a unit axis ``u_i`` given in the child's frame:
``L_i = L_{i-1} @ O_i @ Rot(u_i, q_i)``. Fixed joints between moving ones fold into the
next ``O`` (or into the tool transform after the last moving joint).

The kinematics kernels (:mod:`coopsim.robots.kinematics`) take a chain as one fixed
transform per joint and turn about z of the frame before, as in standard DH:
``F_i = F_{i-1} @ Rz(q_i) @ T_i``. With ``A_i`` a rotation that takes z onto ``u_i``
(:func:`axis_alignment`), kernel frame i is joint i+1's frame ``F_i = L_i @ O_{i+1} @
A_{i+1}`` (z along its axis), and frame n the tip link's frame; since
``Rot(u, q) = A Rz(q) A^T``::

    F_0 = O_1 A_1 (X_base),   T_i = A_i^T @ O_{i+1} @ A_{i+1},   T_n = A_n^T @ X_tip

So link i's capsule runs from origin i-1 to origin i and its inertial data are given in
frame i, as for a standard DH arm. For the usual axes (+-x, +-y, +-z) ``A_i`` is an
exact axis permutation, so ``T_i`` keeps the exact zeros and ones of the URDF's
transforms (which the numpy kernel skips).

This module is plain array maths (no file reading; :mod:`coopsim.fileio.urdf` parses
URDF files and builds models with it).
"""

from __future__ import annotations

import numpy as np

#: Smallest axis norm accepted (a zero axis is an error in the file).
AXIS_TOL = 1e-9


def rpy_matrix(rpy) -> np.ndarray:
    """URDF roll-pitch-yaw: ``Rz(yaw) @ Ry(pitch) @ Rx(roll)`` (fixed axes x, y, z)."""
    r, p, y = (float(v) for v in rpy)
    cr, sr, cp, sp, cy, sy = np.cos(r), np.sin(r), np.cos(p), np.sin(p), np.cos(y), np.sin(y)
    return np.array([[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
                     [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
                     [-sp, cp * sr, cp * cr]])


def matrix_rpy(R) -> np.ndarray:
    """Roll, pitch, yaw of a rotation matrix (inverse of :func:`rpy_matrix`)."""
    R = np.asarray(R, dtype=float)
    pitch = np.arctan2(-R[2, 0], np.hypot(R[0, 0], R[1, 0]))
    if np.hypot(R[0, 0], R[1, 0]) < 1e-12:          # gimbal lock: put it all in roll
        return np.array([np.arctan2(-R[1, 2], R[1, 1]), pitch, 0.0])
    return np.array([np.arctan2(R[2, 1], R[2, 2]), pitch, np.arctan2(R[1, 0], R[0, 0])])


def transform(xyz=(0.0, 0.0, 0.0), rpy=(0.0, 0.0, 0.0)) -> np.ndarray:
    """4 x 4 transform of a URDF ``<origin xyz rpy>``."""
    X = np.eye(4)
    X[:3, :3] = rpy_matrix(rpy)
    X[:3, 3] = np.asarray(xyz, dtype=float)
    return X


def _exact(R):
    """Round entries within 1e-15 of 0 or +-1 to exactly that (cos(pi/2) is 6e-17)."""
    R = np.array(R, dtype=float)
    R[np.abs(R) < 1e-15] = 0.0
    one = np.abs(np.abs(R) - 1.0) < 1e-15
    R[one] = np.sign(R[one])
    return R


def axis_alignment(axis) -> np.ndarray:
    """A rotation ``A`` (3 x 3) with ``A @ e_z = axis`` (unit ``axis``).

    The six coordinate axes get exact permutation matrices (z: identity; x: the cyclic
    permutation z->x, x->y, y->z; y: z->y, y->x, x->z; negative axes turn half a turn
    about another axis); other axes the shortest rotation from z.
    """
    u = np.asarray(axis, dtype=float)
    u = u / np.linalg.norm(u)
    for k in range(3):
        for sgn in (1.0, -1.0):
            e = np.zeros(3)
            e[k] = sgn
            if np.allclose(u, e, rtol=0, atol=1e-15):
                base = {2: np.eye(3),
                        0: np.array([[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]),
                        1: np.array([[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [1.0, 0.0, 0.0]])}[k]
                if sgn < 0:      # turn half a turn about the aligned frame's x: z -> -z
                    base = base @ np.diag([1.0, -1.0, -1.0])
                return base
    z = np.array([0.0, 0.0, 1.0])
    v = np.cross(z, u)
    s, c = np.linalg.norm(v), float(u[2])
    if s < 1e-15:                          # (only u = +-z, handled above)
        return np.eye(3) if c > 0 else np.diag([1.0, -1.0, -1.0])
    k = v / s
    K = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + s * K + (1 - c) * (K @ K)


def _rot4(A):
    X = np.eye(4)
    X[:3, :3] = A
    return X


def chain_transforms(origins, axes, X_tip=None):
    """The kernels' form of a chain given as URDF joints.

    Parameters
    ----------
    origins : (n, 4, 4) array
        Each moving joint's placement in its parent link's frame (URDF origin, with any
        fixed joints before it multiplied in).
    axes : (n, 3) array
        Unit joint axes in the joint (child link) frames.
    X_tip : (4, 4) array, optional
        The tip link's frame in the last moving link's frame (fixed joints after it).

    Returns
    -------
    joint_T : (n, 4, 4)
        ``T_i`` of ``F_i = F_{i-1} Rz(q_i) T_i`` (or ``Tz(q_i) T_i``): ``A_i^T O_{i+1}
        A_{i+1}``, the last ``A_n^T X_tip``.
    X_base : (4, 4)
        Kernel frame 0 (on joint 1's axis) in the base link's frame: ``O_1 A_1``.
    X_link : (n, 4, 4)
        Each moving link's (URDF) frame in kernel frame i: ``(O_{i+1} A_{i+1})^-1``, the
        last ``X_tip^-1`` (kernel frame n is the tip link's frame).
    """
    origins = np.asarray(origins, dtype=float)
    n = len(origins)
    X_tip = np.eye(4) if X_tip is None else np.asarray(X_tip, dtype=float)
    A = [_rot4(axis_alignment(axes[i])) for i in range(n)]
    G = [origins[i] @ A[i] for i in range(n)] + [X_tip]      # joint frames in the link
    for X in G:
        X[:3, :3] = _exact(X[:3, :3])
        X[3] = (0.0, 0.0, 0.0, 1.0)
    joint_T = np.empty((n, 4, 4))
    X_link = np.empty((n, 4, 4))
    for i in range(n):
        T = A[i].T @ G[i + 1]
        T[:3, :3] = _exact(T[:3, :3])
        T[3] = (0.0, 0.0, 0.0, 1.0)
        joint_T[i] = T
        X_link[i] = _inverse(G[i + 1])
    return joint_T, G[0], X_link


def _inverse(X):
    R, p = X[:3, :3], X[:3, 3]
    out = np.eye(4)
    out[:3, :3] = R.T
    out[:3, 3] = -R.T @ p
    return out


def link_frames_from_kernel(frames, X_link) -> np.ndarray:
    """URDF link frames ``(N, n, 4, 4)`` from kernel frames ``(N, n+1, 4, 4)``:
    ``L_i = F_i @ X_link[i]`` (frame 0, the base link, is ``frames[:, 0]``)."""
    return np.asarray(frames)[:, 1:] @ np.asarray(X_link)[None]


def combine_inertials(items):
    """One rigid body from several: ``items`` of ``(mass, com (3,), inertia (3, 3) about
    the com)``, all in one frame. Returns ``(mass, com, inertia about the new com)``
    (parallel axis theorem); zero total mass gives zeros."""
    m_tot = float(sum(m for m, _, _ in items))
    if m_tot <= 0.0:
        return 0.0, np.zeros(3), sum((np.asarray(I, float) for _, _, I in items), np.zeros((3, 3)))
    com = sum(m * np.asarray(c, float) for m, c, _ in items) / m_tot
    I_tot = np.zeros((3, 3))
    for m, c, I in items:
        r = np.asarray(c, float) - com
        I_tot += np.asarray(I, float) + m * (r @ r * np.eye(3) - np.outer(r, r))
    return m_tot, com, I_tot


def inertial_in_frame(X_FL, mass, X_LC, inertia):
    """A link's inertial data moved into frame F: ``X_FL`` the link frame in F, ``X_LC``
    the inertial frame (URDF ``<inertial><origin>``) in the link frame, ``inertia``
    about the com in the inertial frame's axes. Returns ``(mass, com_F, inertia_F)``."""
    X_FC = np.asarray(X_FL, float) @ np.asarray(X_LC, float)
    R = X_FC[:3, :3]
    return float(mass), X_FC[:3, 3].copy(), R @ np.asarray(inertia, float) @ R.T


def dh_joint_origins(model):
    """A DH model as URDF joints: ``(origins (n, 4, 4), axes (n, 3), X_tip (4, 4),
    X_dh_in_link (n, 4, 4))``; the last is each DH link frame i in the URDF link frame
    of joint i (where that link's inertial data go).

    Standard DH, ``A_i = Rz(q_i) [Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i)]`` (a prismatic
    joint: ``Tz(q_i)`` first, which commutes with ``Rz(theta_i) Tz(d_i)``): URDF link i
    turns about z at DH frame i-1 and the bracket is the next joint's origin. Modified
    DH, ``A_i = [Rx(alpha_{i-1}) Tx(a_{i-1}) Rz(theta_i)] Rz(q_i) Tz(d_i)``: the bracket,
    after the previous link's ``Tz(d)``, is joint i's origin.
    """
    def Rz(t):
        c, s = np.cos(t), np.sin(t)
        X = np.eye(4)
        X[:2, :2] = [[c, -s], [s, c]]
        return X

    def Rx(t):
        c, s = np.cos(t), np.sin(t)
        X = np.eye(4)
        X[1:3, 1:3] = [[c, -s], [s, c]]
        return X

    def Tz(v):
        X = np.eye(4)
        X[2, 3] = v
        return X

    def Tx(v):
        X = np.eye(4)
        X[0, 3] = v
        return X

    n = model.n
    origins = np.empty((n, 4, 4))
    in_link = np.empty((n, 4, 4))
    axes = np.tile([0.0, 0.0, 1.0], (n, 1))
    prev = np.asarray(model.X_base, dtype=float)
    for i in range(n):
        if model.convention == "modified":
            origins[i] = prev @ Rx(model.alpha[i]) @ Tx(model.a[i]) @ Rz(model.theta[i])
            prev = Tz(model.d[i])
            in_link[i] = prev
        else:
            origins[i] = prev
            prev = Rz(model.theta[i]) @ Tz(model.d[i]) @ Tx(model.a[i]) @ Rx(model.alpha[i])
            in_link[i] = prev
    return origins, axes, prev @ np.asarray(model.X_tool, dtype=float), in_link
