"""Cartesian straight-line interpolation of frames, equation (7), with its kinematics
(the lines are evaluated by :mod:`coopsim.trajectory.path`; one line alone is
:func:`coopsim.trajectory.path.cartesian_line`).

A frame is reduced to the 6-vector ``x = [p; rotation parameters]`` and interpolated
``x(t) = x1 (1 - S(t)) + x2 S(t)`` (equation (7)). Two rotation options:

``"euler"``
    The paper's method: the three parameters are Euler angles in a named scipy
    convention (default intrinsic ``"ZYX"``), chosen at the second frame on the
    branch and ``2 pi`` shift nearest to the first frame's angles (the short way
    in angle space). The rotation does not in general stay about a fixed axis.
``"axis"``
    Equivalent axis: ``R(t) = R1 exp(S(t) log(R1^T R2))``, a rotation about one
    fixed axis by the smallest angle (the geodesic of SO(3)).

Kinematics are analytical: for Euler angles ``omega = E(theta) theta'`` and
``alpha = E theta'' + E' theta'`` (:func:`euler_rate_matrices_dot` gives ``E'``);
for chains of rotations about moving axes (the equivalent-axis option, also with
blended segments) the product rule along the chain, :func:`rotation_chain_kinematics`.

Twists are ``[v; omega]`` (linear velocity of the frame origin, angular velocity),
accelerations ``[a; alpha]``, both expressed in the reference frame, SI units.
"""

from __future__ import annotations

import numpy as np

from coopsim.errors import InputError
from coopsim.spatial import (DEFAULT_EULER, axis_angle_from_matrices,
                             euler_from_matrices, euler_rate_matrices,
                             matrices_from_axis_angle, matrices_from_euler, transforms_from)

__all__ = ["ROTATION_OPTIONS", "euler_rate_matrices_dot", "euler_alternative",
           "euler_parameters", "euler_chain", "euler_kinematics", "rotation_chain_kinematics",
           "cartesian_line", "axis_parameters", "check_rotation_option", "check_convention"]

#: Rotation parameterisations accepted by ``rotation=``.
ROTATION_OPTIONS = ("euler", "axis")


def check_rotation_option(rotation) -> str:
    """Validate ``rotation`` (``"euler"`` or ``"axis"``)."""
    if rotation not in ROTATION_OPTIONS:
        raise InputError(f"unknown rotation option {rotation!r}: use 'euler' or 'axis'",
                         "rotation")
    return rotation


def check_convention(convention) -> str:
    """Validate a scipy Euler convention string; errors name the field ``convention``."""
    try:
        matrices_from_euler(np.zeros(3), convention)
    except InputError as exc:
        raise exc.with_context("convention", prefix_field=False) from None
    return convention


def _chain_order(convention: str) -> list[int]:
    """Angle indices in the order their rotations are chained (outermost first)."""
    return [0, 1, 2] if convention.isupper() else [2, 1, 0]


def euler_rate_matrices_dot(angles, rates, convention: str = DEFAULT_EULER, E=None):
    """Time derivative ``dE/dt`` ``(..., 3, 3)`` of the Euler-rate map.

    ``E`` is :func:`coopsim.spatial.euler_rate_matrices`: ``omega = E theta'``.
    Its column ``j`` is the ``j``-th rotation axis expressed in the reference frame,
    ``P_j e_j`` with ``P_j`` the product of the rotations chained before it. That
    axis turns with the angular velocity of ``P_j``, ``w_j = sum_{i before j} E_i
    theta_i'``, so analytically (product rule on the axis chain)

    .. math:: \\dot E_j = w_j \\times E_j .

    Parameters
    ----------
    angles, rates : array_like, shape (..., 3)
        Euler angles (rad) and their rates (rad/s).
    convention : str
        scipy convention (uppercase intrinsic, lowercase extrinsic).
    E : ndarray, shape (..., 3, 3), optional
        ``euler_rate_matrices(angles, convention)`` if already computed.

    Returns
    -------
    Ed : ndarray, shape (..., 3, 3)
    """
    rates = np.asarray(rates, dtype=float)
    if E is None:
        E = euler_rate_matrices(angles, convention)
    Ed = np.zeros_like(E)
    w = np.zeros(E.shape[:-2] + (3,))
    for j in _chain_order(convention):
        col = E[..., :, j]
        Ed[..., :, j] = np.cross(w, col)
        w = w + col * rates[..., j:j + 1]
    return Ed


def euler_alternative(angles, convention: str = DEFAULT_EULER) -> np.ndarray:
    """The other Euler-angle triple ``(..., 3)`` giving the same rotation.

    Tait-Bryan conventions (first and third axis differ): ``(a + pi, pi - b, c + pi)``;
    proper Euler conventions (first = third): ``(a + pi, -b, c + pi)``.
    """
    a = np.asarray(angles, dtype=float)
    out = a.copy()
    out[..., 0] += np.pi
    out[..., 2] += np.pi
    out[..., 1] = -a[..., 1] if convention[0].upper() == convention[2].upper() \
        else np.pi - a[..., 1]
    return out


def _wrap_near(angles, reference) -> np.ndarray:
    """Shift each angle by a multiple of 2 pi to lie within pi of ``reference``."""
    return reference + np.mod(angles - reference + np.pi, 2 * np.pi) - np.pi


def euler_parameters(R, convention: str = DEFAULT_EULER, reference=None) -> np.ndarray:
    """Euler angles ``(..., 3)`` of rotations ``(..., 3, 3)``, nearest to ``reference``.

    Without ``reference`` the principal angles (scipy's ranges). With it, each
    result is whichever of the two Euler branches, each angle shifted by multiples
    of ``2 pi``, is nearest (Euclidean norm) to the reference angles: interpolating
    from the reference to the result then takes the short way in angle space.
    """
    theta = euler_from_matrices(R, convention, continuous=False)
    if reference is None:
        return theta
    return nearest_euler_branch(theta, reference, convention)


def nearest_euler_branch(theta, reference, convention: str = DEFAULT_EULER) -> np.ndarray:
    """The Euler triple ``(..., 3)`` equivalent to principal angles ``theta`` nearest to
    ``reference`` (the second half of :func:`euler_parameters`, for callers that convert
    many matrices in one call first)."""
    theta = np.asarray(theta, dtype=float)
    ref = np.broadcast_to(np.asarray(reference, dtype=float), theta.shape)
    c1 = _wrap_near(theta, ref)
    c2 = _wrap_near(euler_alternative(theta, convention), ref)
    d1 = np.linalg.norm(c1 - ref, axis=-1)
    d2 = np.linalg.norm(c2 - ref, axis=-1)
    return np.where((d2 < d1 - 1e-12)[..., None], c2, c1)


def _elementary(axis: str, angle) -> np.ndarray:
    """Rotations ``(N, 3, 3)`` about the coordinate axis ``axis`` by ``angle`` ``(N,)``."""
    i = "XYZ".index(axis.upper())
    j, k = (i + 1) % 3, (i + 2) % 3
    c, s = np.cos(angle), np.sin(angle)
    R = np.zeros(angle.shape + (3, 3))
    R[..., i, i] = 1.0
    R[..., j, j] = c
    R[..., k, k] = c
    R[..., j, k] = -s
    R[..., k, j] = s
    return R


def euler_chain(theta, convention: str = DEFAULT_EULER):
    """Rotation matrices and Euler-rate maps ``(R, E)``, each ``(N, 3, 3)``, in one pass.

    Same results as :func:`coopsim.spatial.matrices_from_euler` and
    :func:`coopsim.spatial.euler_rate_matrices` (the tests compare them). The hot
    path of path evaluation builds the chain of elementary rotations with cos/sin
    here instead of calling scipy's ``Rotation.from_euler`` and the axis-angle
    chain, which for 10^5 samples took most of the evaluation time (about 5x
    slower); column ``j`` of ``E`` is read off the partial product of the chain.
    """
    theta = np.asarray(theta, dtype=float)
    order = _chain_order(convention)
    axes = convention.upper()
    E = np.empty(theta.shape[:-1] + (3, 3))
    P = None
    for j in order:
        ax = axes[j]
        if P is None:
            E[..., :, j] = np.eye(3)["XYZ".index(ax)]
            P = _elementary(ax, theta[..., j])
        else:
            E[..., :, j] = P[..., :, "XYZ".index(ax)]
            P = P @ _elementary(ax, theta[..., j])
    return P, E


def euler_kinematics(x, xd, xdd, convention: str = DEFAULT_EULER):
    """Poses, twists and accelerations from the Euler parameter vector and its rates.

    Parameters
    ----------
    x, xd, xdd : ndarray, shape (N, 6)
        ``[p (m); theta (rad)]`` and its first and second time derivatives.
    convention : str
        Euler convention of ``theta``.

    Returns
    -------
    X : ndarray, shape (N, 4, 4)
        Poses in the reference frame.
    V : ndarray, shape (N, 6)
        ``[v; omega]``: ``v = p'``, ``omega = E(theta) theta'`` (m/s, rad/s).
    A : ndarray, shape (N, 6)
        ``[a; alpha]``: ``a = p''``, ``alpha = E theta'' + E' theta'`` (m/s^2, rad/s^2).
    """
    x = np.asarray(x, dtype=float)
    xd = np.asarray(xd, dtype=float)
    xdd = np.asarray(xdd, dtype=float)
    th, thd, thdd = x[:, 3:], xd[:, 3:], xdd[:, 3:]
    R, E = euler_chain(th, convention)
    X = transforms_from(R, x[:, :3])
    Ed = euler_rate_matrices_dot(th, thd, convention, E=E)
    V = np.concatenate([xd[:, :3], np.einsum("nij,nj->ni", E, thd)], axis=1)
    alpha = np.einsum("nij,nj->ni", E, thdd) + np.einsum("nij,nj->ni", Ed, thd)
    A = np.concatenate([xdd[:, :3], alpha], axis=1)
    return X, V, A


def rotation_chain_kinematics(R0, axes, s, sd, sdd):
    """Rotation, angular velocity and acceleration of a chain of axis rotations.

    ``R = R0 exp(s_1 [u_1]) exp(s_2 [u_2]) ... exp(s_m [u_m])``, each ``u_j``
    expressed in the frame left by the factors before it (``R0`` constant). With
    ``P_j = R0 exp(s_1 u_1) ... exp(s_{j-1} u_{j-1})`` and noting that
    ``exp(s u)`` leaves ``u`` unchanged, the product rule gives

    .. math::

        \\omega = \\sum_j P_j u_j \\dot s_j, \\qquad
        \\alpha = \\sum_j \\left( P_j u_j \\ddot s_j
                  + \\omega_{<j} \\times P_j u_j \\dot s_j \\right)

    where ``omega_<j`` is the angular velocity of ``P_j`` (the partial sum).

    Parameters
    ----------
    R0 : ndarray, shape (N, 3, 3) or (3, 3)
    axes : ndarray, shape (N, m, 3)
        Rotation vectors ``u_j`` (any length; ``s_j u_j`` is the rotation vector).
    s, sd, sdd : ndarray, shape (N, m)
        Factor parameters and their time derivatives.

    Returns
    -------
    R : ndarray, shape (N, 3, 3)
    omega, alpha : ndarray, shape (N, 3)
        In the frame of ``R0``'s left side (the reference frame), rad/s and rad/s^2.
    """
    axes = np.asarray(axes, dtype=float)
    N, m = axes.shape[:2]
    P = np.broadcast_to(np.asarray(R0, dtype=float), (N, 3, 3))
    omega = np.zeros((N, 3))
    alpha = np.zeros((N, 3))
    for j in range(m):  # loop over the chain's factors (few), batched over samples
        w_axis = np.einsum("nij,nj->ni", P, axes[:, j])
        rate = w_axis * sd[:, j:j + 1]
        alpha = alpha + w_axis * sdd[:, j:j + 1] + np.cross(omega, rate)
        omega = omega + rate
        P = P @ matrices_from_axis_angle(axes[:, j] * s[:, j:j + 1])
    return P, omega, alpha


def axis_parameters(R1, R2) -> np.ndarray:
    """Rotation vector ``log(R1^T R2)`` ``(..., 3)`` (rad), angle in ``[0, pi]``."""
    return axis_angle_from_matrices(np.swapaxes(R1, -1, -2) @ R2, continuous=False)
