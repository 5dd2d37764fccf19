"""Closed-form inverse kinematics of the Rhino XR-3 and arms of the same structure.

Structure (standard DH, 5 revolute joints): ``alpha = [-90, 0, 0, -90, *]`` deg,
``a1 = 0``, ``d2 = d3 = d4 = 0``; any ``d1, a2, a3, a4, d5``, joint offsets ``theta``,
``a5``, ``alpha5``, ``X_base`` and ``X_tool``. Joints 2-4 turn about parallel
horizontal axes, so the arm moves its tool in the vertical plane through the base
axis, turned by the waist q1; the tool roll q5 turns about the approach vector.

Method (R. J. Schilling, *Fundamentals of Robotics*, 1990, pp. 62-64), with ``p`` the
position and ``r3`` the approach vector (third column) of the wrist target
``W = A_1 ... A_4 Rz(theta_5) Tz(d5)`` in frame 0 (notation ``C1 = cos(theta_1)``,
``C234 = cos(theta_2 + theta_3 + theta_4)``, ``theta_i = q_i + offset_i``)::

    theta1   = atan2(p_y, p_x)                      (or + pi: the "back" branches)
    theta234 = atan2(-(C1 r3_x + S1 r3_y), -r3_z)
    b1 = C1 p_x + S1 p_y - a4 C234 + d5 S234
    b2 = d1 - a4 S234 - d5 C234 - p_z
    theta3 = +-arccos((b1^2 + b2^2 - a2^2 - a3^2) / (2 a2 a3))
    theta2 = atan2((a2 + a3 C3) b2 - a3 S3 b1, (a2 + a3 C3) b1 + a3 S3 b2)
    theta4 = theta234 - theta2 - theta3
    theta5 = the roll about r3 that best matches the target's x and y axes

Pitfalls of published code avoided here: ``C23`` is ``cos(theta2 + theta3)``, not
``C2 C3``; step 5 uses ``a3`` (not ``a4``); all angles are radians.

5-DOF restriction: the approach vector is reachable only in the arm's vertical
plane, ``-S1 r3_x + C1 r3_y = 0``. Other orientations are reported with their angle
out of that plane (``orientation_off``) and ``ok = False``; ``q`` then realises the
projected orientation (the nearest one the arm can reach).

Singular waist: when the target point lies on the base axis (``p_x = p_y = 0``), the
position does not fix theta1. It is then taken from the approach vector (the plane
must contain it) and, when that is vertical too, from the seed's q1 (0 without seed).

General chains (URDF): a chain whose joint axes read as a DH table of this structure
(:func:`rhino_equivalent`, to :data:`CHAIN_TOL`) is solved on that equivalent DH model,
built once per model; its joint values are the chain's own, and the errors and ``ok``
come from the chain's FK. Any other chain is not Rhino-like.

Compiled path: when coopsim's compiled kernels are built (``coopsim._native``),
:func:`rhino_ik` runs the whole solve per sample in C (``_native/rhino_ik.c``):
validation, the four branches, the choice, the 2*pi shifts and the FK check, the same
formulas in the same order as the numpy code below. Samples it leaves out (invalid
targets, targets on the base axis, non-finite results) are redone by the numpy code;
with ``COOPSIM_NATIVE=0`` the numpy code runs for every sample.
"""

from __future__ import annotations

import ctypes
import weakref

import numpy as np

from coopsim import _native
from coopsim.errors import InputError
from coopsim.robots.ik_common import IKResult, target_poses
from coopsim.robots.kinematics import fk
from coopsim.spatial import (ORTHONORMAL_TOL, check_shape, for_each_block, invert_transforms,
                             pose_errors)

#: Branch names, in the order of the kernel's branch axis: waist facing the target
#: ("front", theta1 = atan2(p_y, p_x)) or turned by pi ("back"), elbow up (q3 > 0 with
#: the Rhino's DH: the elbow above the shoulder-wrist line) or down.
BRANCHES = ("front_up", "front_down", "back_up", "back_down")

_RHINO_ALPHA = np.array([-np.pi / 2, 0.0, 0.0, -np.pi / 2])


#: Per model (a frozen RobotModel, weakly held): facts the IK derives from its constant
#: parameters on every call, kept so that a plan's many short IK calls (and a layout
#: search's thousands of plans of the same models) compute them once.
_MODEL_CACHE: "weakref.WeakKeyDictionary" = weakref.WeakKeyDictionary()


def _cached(model, key, make):
    try:
        per_model = _MODEL_CACHE.setdefault(model, {})
    except TypeError:            # not weakly referenceable: no cache
        return make()
    if key not in per_model:
        per_model[key] = make()
    return per_model[key]


def is_rhino_like(model, tol: float = 1e-12) -> bool:
    """True if ``model`` has the Rhino XR-3's kinematic structure (module docstring).

    A general chain (URDF) is Rhino-like when its equivalent DH table is
    (:func:`rhino_equivalent`, tolerance :data:`CHAIN_TOL`; ``tol`` is not used then).

    Parameters
    ----------
    model : RobotModel
    tol : float
        Tolerance on the structural zeros (m) and on the twist angles (rad).
    """
    if model.is_chain:
        return rhino_equivalent(model) is not None
    return _cached(model, ("rhino_like", tol), lambda: _is_rhino_like(model, tol))


#: Tolerance on a general chain's equivalent DH table (:func:`rhino_equivalent`): on the
#: twists (rad), on the structural zeros (m, times the arm's size when above 1 m) and on
#: the check of the table's FK against the chain's own.
CHAIN_TOL = 1e-10


def rhino_equivalent(model):
    """A standard-DH :class:`RobotModel` with the same kinematics and joint values as
    the general chain (URDF) ``model``, when that has the Rhino XR-3's structure; else
    None (also for DH models). Built once per model (cached).

    The chain's joint axes at q = 0 are read as a DH table
    (:func:`coopsim.robots.ik_6r.dh_from_axes`: z along each joint's own axis, so
    ``theta_i = q_i + offset_i``); where it picks x_i with the opposite twist of the
    Rhino's (-90 deg), x_i is turned by pi about z_i (``A_i Rz(pi) = Rz(theta_i + pi)
    Tz(d_i) Tx(-a_i) Rx(-alpha_i)`` and ``theta_{i+1}`` gains pi), which keeps the joints'
    senses. Frame 0 in the base frame and the tool in the last DH frame carry the
    chain's base and tool offsets. The structure is then checked to :data:`CHAIN_TOL`,
    its zeros and twists are made exact, and the table's FK is compared with the chain's
    on random configurations; a chain that fails any of it is not Rhino-like (the
    dispatcher then uses the numerical IK).
    """
    if not model.is_chain:
        return None
    return _cached(model, "rhino_equivalent", lambda: _make_equivalent(model))


def _rot_z(t):
    c, s = np.cos(t), np.sin(t)
    return np.array([[c, -s, 0.0, 0.0], [s, c, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0],
                     [0.0, 0.0, 0.0, 1.0]])


def _make_equivalent(model, tol=CHAIN_TOL):
    import dataclasses

    from coopsim.robots.ik_6r import axis_lines, dh_from_axes
    from coopsim.robots.kinematics import forward_kinematics
    from coopsim.robots.model import STANDARD

    if model.n != 5 or not np.all(model.is_revolute):
        return None
    pts, dirs, X_tip = axis_lines(model)
    dh = dh_from_axes(pts, dirs, X_tip)
    th, d, a, al = (np.array(dh[k], dtype=float) for k in ("theta", "d", "a", "alpha"))
    for i in range(4):
        if _RHINO_ALPHA[i] != 0.0 and abs(al[i] + _RHINO_ALPHA[i]) <= tol:
            th[i] += np.pi
            th[i + 1] += np.pi
            a[i], al[i] = -a[i], -al[i]
    scale = max(1.0, float(np.abs(np.r_[a, d]).max()))
    if (np.any(np.abs(np.angle(np.exp(1j * (al[:4] - _RHINO_ALPHA)))) > tol)
            or abs(a[0]) > tol * scale or np.any(np.abs(d[1:4]) > tol * scale)
            or abs(a[1]) <= tol * scale or abs(a[2]) <= tol * scale):
        return None
    al[:4], a[0], d[1:4] = _RHINO_ALPHA, 0.0, 0.0
    # Frame 0 turned by theta_1 (so theta_1 = 0: "front" is where q1 = 0 points) and the
    # tool's offset along axis 5 as d5 (the wrist point of the closed form), as a DH
    # table written from the arm would have them.
    X_base = dh["X_base"] @ _rot_z(th[0])
    th[0] = 0.0
    X_tool = np.array(dh["X_tool"], dtype=float)
    d[4], X_tool[2, 3] = X_tool[2, 3], 0.0
    th = th - 2.0 * np.pi * np.floor((th + np.pi) / (2.0 * np.pi))     # [-pi, pi)
    th[np.abs(th) < 1e-15] = 0.0
    eq = dataclasses.replace(model, a=a, alpha=al, d=d, theta=th, X_base=X_base,
                             X_tool=X_tool, convention=STANDARD, joint_T=None,
                             X_link=None, extras={})
    if not _is_rhino_like(eq, 1e-12):
        return None
    q = np.random.default_rng(0).uniform(-np.pi, np.pi, (16, 5))
    X, Xe = forward_kinematics(model, q), forward_kinematics(eq, q)
    size = max(1.0, float(np.abs(X[:, :3, 3]).max()))
    if not np.abs(X - Xe).max() <= tol * size:
        return None
    return eq


def _is_rhino_like(model, tol):
    if model.n != 5 or model.modified or not np.all(model.is_revolute):
        return False
    if np.any(np.abs(np.asarray(model.alpha[:4]) - _RHINO_ALPHA) > tol):
        return False
    a, d = np.asarray(model.a), np.asarray(model.d)
    return bool(abs(a[0]) <= tol and np.all(np.abs(d[1:4]) <= tol)
                and abs(a[1]) > tol and abs(a[2]) > tol)


def rhino_ik_kernel(R, p, d1, a2, a3, a4, d5, theta_offset, q_min, q_max, q1_fallback,
                    waist_tol=1e-12, reach_tol=1e-12, limit_tol=1e-9):
    """All four closed-form branches for ``N`` wrist targets at once.

    Plain-array kernel (no model object, no hidden state).

    Parameters
    ----------
    R : (N, 3, 3) ndarray
        Rotation of the wrist target ``W = A_1 A_2 A_3 A_4 Rz(theta_5) Tz(d5)`` in DH
        frame 0.
    p : (N, 3) ndarray
        Its position (m).
    d1, a2, a3, a4, d5 : float
        DH lengths (m).
    theta_offset : (5,) ndarray
        Joint offsets (rad): ``theta_i = q_i + theta_offset[i]``.
    q_min, q_max : (5,) ndarray
        Joint limits (rad).
    q1_fallback : (N,) ndarray
        q1 used where neither the position nor the approach vector fixes it.
    waist_tol : float
        Horizontal distance (m) from the base axis, and horizontal length of the unit
        approach vector, below which it is taken as on the axis.
    reach_tol : float
        Reach excess (m) still counted as reachable.
    limit_tol : float
        Tolerance (rad) on the joint limits.

    Returns
    -------
    q : (N, 4, 5) ndarray
        Joint vectors (rad) of the branches :data:`BRANCHES`, shifted by 2*pi into
        the limits where that makes them fit.
    reachable : (N, 4) bool ndarray
    within_limits : (N, 4) bool ndarray
    reach_excess : (N, 4) ndarray
        Distance (m) of the wrist-pitch point beyond the reach of links 2 and 3.
    orientation_off : (N,) ndarray
        Angle (rad) of the approach vector out of the arm's vertical plane.
    """
    N = len(p)
    px, py, pz = p[:, 0], p[:, 1], p[:, 2]
    r3x, r3y, r3z = R[:, 0, 2], R[:, 1, 2], R[:, 2, 2]
    # sqrt(x*x + y*y) rather than np.hypot: hypot guards against overflow, which cannot
    # happen with lengths of metres, and costs ~10x more.
    rad = np.sqrt(px * px + py * py)
    th1 = np.arctan2(py, px)
    inv_rad = 1.0 / np.where(rad > 0, rad, 1.0)
    c1 = px * inv_rad
    s1 = py * inv_rad
    sing = rad < waist_tol
    if np.any(sing):
        # Target on the base axis: the vertical plane must hold the approach vector;
        # when that is vertical too, any theta1 works and the fallback is kept.
        hx, hy = r3x[sing], r3y[sing]
        th_s = np.where(np.sqrt(hx * hx + hy * hy) > waist_tol, np.arctan2(hy, hx),
                        q1_fallback[sing] + theta_offset[0])
        th1[sing] = th_s
        c1[sing] = np.cos(th_s)
        s1[sing] = np.sin(th_s)
    # Waist branches on axis 0 (front: theta1, back: theta1 + pi), samples on axis 1.
    sgn = np.array([[1.0], [-1.0]])
    # In-plane (u) and normal (m) components of the approach vector.
    u0 = c1 * r3x + s1 * r3y                                 # front; back is -u0
    m = c1 * r3y - s1 * r3x
    h = np.sqrt(u0 * u0 + r3z * r3z)                         # same for both branches
    orientation_off = np.arctan2(np.abs(m), h)
    # theta234 = atan2(-u, -r3z): its cosine and sine from the projected approach vector
    # (exactly the in-plane direction when r3 is off the plane).
    h_ok = h > 0
    inv_h = 1.0 / np.where(h_ok, h, 1.0)
    C234 = np.where(h_ok, -r3z * inv_h, 1.0)                 # same for both branches
    S234 = sgn * np.where(h_ok, -u0 * inv_h, 0.0)            # (2, N)
    TH234 = np.arctan2(S234, C234)
    rr = sgn * (c1 * px + s1 * py)
    b1 = rr - a4 * C234 + d5 * S234                          # (2, N)
    b2 = (d1 - pz - d5 * C234) - a4 * S234
    dsq = b1 * b1 + b2 * b2
    dist = np.sqrt(dsq)
    excess = np.maximum(np.maximum(dist - (a2 + a3), abs(a2 - a3) - dist), 0.0)
    reachable = excess <= reach_tol
    excess = np.where(reachable, 0.0, excess)
    D = np.clip((dsq - (a2 * a2 + a3 * a3)) / (2.0 * a2 * a3), -1.0, 1.0)
    th3 = np.arccos(D)                                       # (2, N), elbow up
    s3 = np.sqrt(1.0 - D * D)
    # Elbow branches: (waist, elbow) -> branch index 2 * waist + elbow, axis 0 of (4, N).
    TH3 = np.stack([th3[0], -th3[0], th3[1], -th3[1]])
    S3 = np.stack([s3[0], -s3[0], s3[1], -s3[1]])
    k1 = np.repeat(a2 + a3 * D, 2, axis=0)
    k2 = a3 * S3
    B1 = np.repeat(b1, 2, axis=0)
    B2 = np.repeat(b2, 2, axis=0)
    TH2 = np.arctan2(k1 * B2 - k2 * B1, k1 * B1 + k2 * B2)
    TH4 = np.repeat(TH234, 2, axis=0) - TH2 - TH3
    # Roll: frame 4 axes x4 = (C234 C1, C234 S1, -S234), y4 = (S1, -C1, 0); the roll
    # about z4 nearest the target maximises trace(R5^T R):
    # theta5 = atan2(y4.x_t - x4.y_t, x4.x_t + y4.y_t).
    xtx, xty, xtz = R[:, 0, 0], R[:, 1, 0], R[:, 2, 0]
    ytx, yty, ytz = R[:, 0, 1], R[:, 1, 1], R[:, 2, 1]
    x4_xt = C234 * sgn * (c1 * xtx + s1 * xty) - S234 * xtz
    x4_yt = C234 * sgn * (c1 * ytx + s1 * yty) - S234 * ytz
    y4_xt = sgn * (s1 * xtx - c1 * xty)
    y4_yt = sgn * (s1 * ytx - c1 * yty)
    TH5 = np.arctan2(y4_xt - x4_yt, x4_xt + y4_yt)           # (2, N)
    TH1 = np.stack([th1, th1 + np.pi])
    cols = [np.repeat(TH1, 2, axis=0), TH2, TH3, TH4, np.repeat(TH5, 2, axis=0)]
    within = np.ones((4, N), dtype=bool)
    two_pi = 2.0 * np.pi
    for j in range(5):
        qj = cols[j] if theta_offset[j] == 0.0 else cols[j] - theta_offset[j]
        # Principal value (-pi, pi]: atan2/arccos give it already except for the back
        # waist, theta4 (a sum) and offset joints.
        if j in (0, 3) or theta_offset[j] != 0.0:
            qj = qj - two_pi * np.floor((qj + np.pi) / two_pi)
        lo, hi = q_min[j], q_max[j]
        # A 2*pi shift can bring a principal value into [lo, hi] only if hi >= pi or
        # lo <= -pi; and when [lo, hi] holds [-pi, pi] every value is inside already.
        if hi >= np.pi and lo > -np.pi:
            qj = np.where((qj < lo) & (qj + two_pi <= hi), qj + two_pi, qj)
        if lo <= -np.pi and hi < np.pi:
            qj = np.where((qj > hi) & (qj - two_pi >= lo), qj - two_pi, qj)
        if not (lo <= -np.pi - limit_tol and hi >= np.pi + limit_tol):
            within &= (qj >= lo - limit_tol) & (qj <= hi + limit_tol)
        cols[j] = qj
    q = np.stack(cols, axis=-1).transpose(1, 0, 2)           # (N, 4, 5)
    reach4 = np.repeat(reachable, 2, axis=0).T
    excess4 = np.repeat(excess, 2, axis=0).T
    return q, reach4, within.T, excess4, orientation_off


def _branch_index(branch) -> int:
    if isinstance(branch, str):
        if branch not in BRANCHES:
            raise InputError(f"unknown branch {branch!r}: use one of {', '.join(BRANCHES)}",
                             "branch")
        return BRANCHES.index(branch)
    if isinstance(branch, (int, np.integer)) and 0 <= int(branch) < len(BRANCHES):
        return int(branch)
    raise InputError(f"branch must be a name ({', '.join(BRANCHES)}) or an index 0-3, got "
                     f"{branch!r}", "branch")


def _dh_tail(alpha5: float, a5: float) -> np.ndarray:
    """``Tx(a5) Rx(alpha5)``, the part of ``A_5`` after ``Rz(theta_5) Tz(d5)``."""
    c, s = np.cos(alpha5), np.sin(alpha5)
    return np.array([[1.0, 0.0, 0.0, a5], [0.0, c, -s, 0.0], [0.0, s, c, 0.0],
                     [0.0, 0.0, 0.0, 1.0]])


def rhino_ik(model, X_BT, seed=None, branch=None, plane_tol: float = 1e-6,
             accept_tol: float = 1e-6, waist_tol: float = 1e-12,
             reach_tol: float = 1e-12, validate: bool = True) -> IKResult:
    """Closed-form IK of a Rhino-like arm for tool poses ``X_BT`` (all samples at once).

    Solves for the last DH frame ``inv(X_base) @ X_BT @ inv(X_tool)``, computes the four
    branches with :func:`rhino_ik_kernel` and picks one per sample. With the compiled
    kernels built (``coopsim._native.library()`` not None) all of it runs in C, several
    times faster, with the same results (to rounding); the numpy code then only redoes
    the samples the C kernel leaves to it (module docstring).

    Parameters
    ----------
    model : RobotModel
        Must satisfy :func:`is_rhino_like`.
    X_BT : (N, 4, 4) or (4, 4) array_like
        Tool poses in the robot's base frame (m).
    seed : (5,) or (N, 5) array_like, optional
        Per sample, the valid branch nearest to the seed (sum of squared joint
        differences) is taken, and revolute values are shifted by 2*pi towards the
        seed where the limits allow. Without a seed the first valid branch in
        :data:`BRANCHES` order is taken. The seed's q1 is also the waist angle used
        for targets on the base axis with a vertical approach vector.
    branch : str or int, optional
        Force one branch (name from :data:`BRANCHES` or its index) for every sample.
    plane_tol : float
        Angle (rad) of the approach vector out of the arm's plane still accepted.
    accept_tol : float
        Largest FK(q) position (m) and rotation (rad) error accepted as ``ok``.
    waist_tol, reach_tol : float
        See :func:`rhino_ik_kernel`.
    validate : bool
        Check that every target is a proper rigid transform (about a third of the
        numpy path's run time, little of the compiled one's); a caller passing poses it
        computed itself may switch it off.

    Returns
    -------
    IKResult
        With ``method="closed_form"``; where no branch is valid, the branch chosen
        is the nearest reachable (or, if none is, the nearest) one.
    """
    if not is_rhino_like(model):
        raise InputError(f"model {model.name!r} does not have the Rhino XR-3 structure "
                         "(5 revolute joints, alpha = [-90, 0, 0, -90, *] deg, a1 = 0, "
                         "d2 = d3 = d4 = 0)", "model")
    if model.is_chain:
        return _rhino_ik_chain(model, X_BT, seed, branch, plane_tol, accept_tol, waist_tol,
                               reach_tol, validate)
    X = check_shape(X_BT, (4, 4), "X_BT")
    if X.ndim == 2:
        X = X[None]
    N = len(X)
    seeds, seed1 = _seeds(seed, N)
    b_fixed = None if branch is None else _branch_index(branch)
    # the result's fields: rows of three arrays (fewer to allocate and to hand to C)
    fl, by = np.empty((4, N)), np.empty((5, N), np.uint8)
    out = dict(q=np.empty((N, 5)), ok=by[0].view(bool), reachable=by[1].view(bool),
               reach_excess=fl[0], orientation_off=fl[1], within_limits=by[2].view(bool),
               pos_error=fl[2], rot_error=fl[3], branch=np.empty(N, np.int64),
               converged=by[3].view(bool))
    kernel = _native_kernel() if N and X.ndim == 3 else None
    if kernel is not None:
        flag = _rhino_native(kernel, model, X, seeds, seed1, b_fixed, out, fl, by,
                             plane_tol, accept_tol, waist_tol, reach_tol)
        redo = np.flatnonzero(flag)
        if len(redo) and validate and np.any(flag[redo] & _FLAG_INVALID):
            target_poses(X)  # raises the error the numpy path raises
        if (len(redo) and seeds is not None and b_fixed is None
                and (np.any(flag[redo] & _FLAG_NONFINITE) or not np.isfinite(X[redo]).all())):
            # unvalidated NaN: its NaN seed cost takes part in the numpy choice of its
            # whole block (_rhino_block's big), so the numpy code redoes all samples
            redo = None
    else:
        redo = None
    # Blocks of BLOCK samples keep numpy's temporaries in the CPU cache (about three
    # times faster than one pass over 100,000 samples); the loop is over blocks.
    todo = range(0, N, BLOCK) if redo is None else range(0, len(redo), BLOCK)
    for i in todo:
        if redo is None:
            sl = slice(i, min(i + BLOCK, N))
        else:
            sl = redo[i:i + BLOCK]
        Xb = X[sl]
        if validate:
            try:
                Xb = target_poses(Xb)
            except InputError:
                target_poses(X)  # raises the same error, indexed in the whole batch
                raise
        part = _rhino_block(model, Xb, None if seeds is None else seeds[sl], b_fixed,
                            plane_tol, accept_tol, waist_tol, reach_tol)
        for key, val in part.items():
            out[key][sl] = val
    return IKResult(**out, iterations=np.zeros(N, dtype=np.int64), method="closed_form",
                    mask="full")


def _seeds(seed, N):
    """:func:`~coopsim.robots.ik_common.seed_vectors` for :func:`rhino_ik`, without the
    copies of one seed for every sample: ``(seeds, seed1)``, ``seeds`` ``(N, 5)`` (a
    read-only broadcast view for one seed) or None, and ``seed1`` the one seed ``(5,)``
    (C order) or None."""
    from coopsim.spatial import check_joint_vectors

    if seed is None:
        return None, None
    s = check_joint_vectors(seed, 5, "seed")
    if len(s) == 1:
        return np.broadcast_to(s, (N, 5)), np.ascontiguousarray(s[0])
    if len(s) != N:
        raise InputError(f"seed must have shape (5,) or ({N}, 5), got shape {s.shape}",
                         "seed")
    return s, None


def _rhino_ik_chain(model, X_BT, seed, branch, plane_tol, accept_tol, waist_tol,
                   reach_tol, validate):
    """:func:`rhino_ik` of a general chain: solved on its equivalent DH model (same joint
    values), the errors and ``ok`` then from the chain's own FK."""
    import dataclasses

    from coopsim.robots.kinematics import forward_kinematics

    res = rhino_ik(rhino_equivalent(model), X_BT, seed=seed, branch=branch,
                   plane_tol=plane_tol, accept_tol=accept_tol, waist_tol=waist_tol,
                   reach_tol=reach_tol, validate=validate)
    X = np.asarray(X_BT, dtype=float)
    X = X[None] if X.ndim == 2 else X
    pos_err, rot_err = pose_errors(forward_kinematics(model, res.q), X)
    ok = (res.converged & res.within_limits & (pos_err <= accept_tol)
          & (rot_err <= accept_tol))
    return dataclasses.replace(res, ok=ok, pos_error=pos_err, rot_error=rot_err)


#: Samples per block in :func:`rhino_ik`.
BLOCK = 4096


def _rhino_block(model, X, seeds, b_fixed, plane_tol, accept_tol, waist_tol, reach_tol):
    """:func:`rhino_ik` on one block of validated samples."""
    N = len(X)
    # Wrist target W = inv(X_base) X_BT inv(X_tool) inv(Tx(a5) Rx(alpha5)).
    tail = _dh_tail(model.alpha[4], model.a[4]) @ model.X_tool
    W = X
    if not np.array_equal(tail, np.eye(4)):
        W = W @ invert_transforms(tail)
    if not np.array_equal(model.X_base, np.eye(4)):
        W = invert_transforms(model.X_base) @ W
    q1_fb = seeds[:, 0] if seeds is not None else np.zeros(N)
    a, d = model.a, model.d
    q_all, reach, within, excess, off = rhino_ik_kernel(
        W[:, :3, :3], W[:, :3, 3], d[0], a[1], a[2], a[3], d[4], model.theta,
        model.q_min, model.q_max, q1_fb, waist_tol=waist_tol, reach_tol=reach_tol)
    rows = np.arange(N)
    if seeds is not None:
        # 2*pi-equivalent values nearest the seed, where they fit the limits (only
        # joints whose limits span 2*pi or more can hold two equivalent values).
        two_pi = 2.0 * np.pi
        for j in np.flatnonzero(model.q_max - model.q_min >= two_pi):
            qj = q_all[:, :, j]
            near = qj + two_pi * np.rint((seeds[:, j:j + 1] - qj) / two_pi)
            fits = (near >= model.q_min[j]) & (near <= model.q_max[j])
            q_all[:, :, j] = np.where(fits, near, qj)
    if b_fixed is not None:
        b = np.full(N, b_fixed)
    else:
        if seeds is not None:
            cost = np.sum((q_all - seeds[:, None, :]) ** 2, axis=2)
        else:
            cost = np.broadcast_to(np.arange(4.0), (N, 4))
        # Invalid branches only when nothing better exists; unreachable ones last.
        big = 1e6 + cost.max(initial=0.0)
        cost = cost + np.where(reach & within, 0.0, big) + np.where(reach, 0.0, big)
        b = np.argmin(cost, axis=1)
    q = q_all[rows, b]
    X_fk = fk(q, X_tool=model.X_tool, **model.dh_args())
    pos_err, rot_err = pose_errors(X_fk, X)
    reachable = reach[rows, b]
    within_b = within[rows, b]
    exact = reachable & (off <= plane_tol)
    ok = exact & within_b & (pos_err <= accept_tol) & (rot_err <= accept_tol)
    return dict(q=q, ok=ok, reachable=reachable, reach_excess=excess[rows, b],
                orientation_off=off, within_limits=within_b, pos_error=pos_err,
                rot_error=rot_err, branch=b, converged=exact)


# --- the compiled path -----------------------------------------------------------------

#: Bits of the C kernel's per-sample flag (``_native/rhino_ik.c``): the sample is redone
#: by the numpy code.
_FLAG_INVALID, _FLAG_AXIS, _FLAG_NONFINITE = 1, 2, 4
#: Bits of the per-joint decisions passed to the C kernel (JF_* in rhino_ik.c).
_JF_SUB, _JF_WRAP, _JF_UP, _JF_DOWN, _JF_CHECK, _JF_SEED = 1, 2, 4, 8, 16, 32
#: rhino_ik_kernel's default joint-limit tolerance (rad), which rhino_ik uses.
_LIMIT_TOL = 1e-9

def _native_kernel():
    """The C function ``coopsim_rhino_ik`` with its signature, or None if not built or
    switched off."""
    P, L = _native.PTR, ctypes.c_long
    return _native.kernel("coopsim_rhino_ik", [L, P, P, L, L, P, L, P, P] + [P] * 11,
                          ctypes.c_long)


def _native_params(model, plane_tol, accept_tol, waist_tol, reach_tol):
    """The model's constants as the C kernel reads them (``P_*`` offsets, ``JF_*`` bits):
    the same matrices and per-joint decisions as :func:`_rhino_block`,
    :func:`rhino_ik_kernel` and :func:`coopsim.robots.kinematics.fk`. Computed once per
    model and tolerances (the kernel only reads them)."""
    return _cached(model, ("native", plane_tol, accept_tol, waist_tol, reach_tol),
                   lambda: _make_native_params(model, plane_tol, accept_tol, waist_tol,
                                               reach_tol))


def _make_native_params(model, plane_tol, accept_tol, waist_tol, reach_tol):
    tail = _dh_tail(model.alpha[4], model.a[4]) @ model.X_tool
    alpha = np.asarray(model.alpha, dtype=float)
    ca, sa = np.cos(alpha), np.sin(alpha)
    # the exact zeros and ones kinematics._chain uses for the twists
    ca = np.where(np.abs(ca) < 1e-15, 0.0, ca)
    sa = np.where(np.abs(sa) < 1e-15, 0.0, sa)
    ca = np.where(np.abs(np.abs(ca) - 1) < 1e-15, np.sign(ca), ca)
    sa = np.where(np.abs(np.abs(sa) - 1) < 1e-15, np.sign(sa), sa)
    theta = np.asarray(model.theta, dtype=float)
    q_min = np.asarray(model.q_min, dtype=float)
    q_max = np.asarray(model.q_max, dtype=float)
    P = np.concatenate([
        invert_transforms(model.X_base).ravel(), invert_transforms(tail).ravel(),
        np.asarray(model.X_base, dtype=float).ravel(),
        np.asarray(model.X_tool, dtype=float).ravel(),
        np.asarray(model.a, dtype=float), ca, sa, np.asarray(model.d, dtype=float), theta,
        q_min, q_max,
        [waist_tol, reach_tol, _LIMIT_TOL, plane_tol, accept_tol, ORTHONORMAL_TOL]])
    jf = np.zeros(5, dtype=np.int32)
    for j in range(5):
        lo, hi = q_min[j], q_max[j]
        f = 0
        if theta[j] != 0.0:
            f |= _JF_SUB
        if j in (0, 3) or theta[j] != 0.0:
            f |= _JF_WRAP
        if hi >= np.pi and lo > -np.pi:
            f |= _JF_UP
        if lo <= -np.pi and hi < np.pi:
            f |= _JF_DOWN
        if not (lo <= -np.pi - _LIMIT_TOL and hi >= np.pi + _LIMIT_TOL):
            f |= _JF_CHECK
        if hi - lo >= 2.0 * np.pi:
            f |= _JF_SEED
        jf[j] = f
    P = np.ascontiguousarray(P, dtype=float)
    P.flags.writeable = False
    jf.flags.writeable = False
    return P, jf


#: Samples per call of the compiled kernel at most (:func:`_rhino_native`): longer paths
#: are split, their blocks run on both cores.
IK_BLOCK = 8192


def _rhino_native(kernel, model, X, seeds, seed1, b_fixed, out, fl, by, plane_tol,
                  accept_tol, waist_tol, reach_tol, branches=None, check=True):
    """:func:`rhino_ik` on all samples in C, into ``out`` (whose scalar fields are the rows
    of ``fl`` ``(4, N)`` and ``by`` ``(5, N)``, the last row of ``by`` the flags); returns
    the per-sample flags (nonzero: left to the numpy code). ``seed1``: one seed for all
    samples (passed once, not per sample); ``branches`` (int64 ``(N,)``): a forced branch
    per sample; ``check`` False: no FK check (pose errors NaN, ``ok`` False)."""
    N = len(X)
    Xc = np.ascontiguousarray(X, dtype=float)
    if seed1 is not None:
        sc, rows = seed1, 1
    else:
        sc = None if seeds is None else np.ascontiguousarray(seeds, dtype=float)
        rows = N
    consts = _native_pointers(model, plane_tol, accept_tol, waist_tol, reach_tol)
    ptr = _native.ptr
    f0, b0, d, u = ptr(fl), ptr(by), 8 * N, N
    X0, s0, q0 = ptr(Xc), None if sc is None else ptr(sc), ptr(out["q"])
    br0 = None if branches is None else ptr(branches)
    o0 = ptr(out["branch"])

    def block(sl):
        # samples sl.start:sl.stop, every pointer moved to its first (a sample's result
        # does not depend on its place in the batch: the kernel pads its last block)
        k, m = sl.start, sl.stop - sl.start
        kernel(m, X0 + 128 * k, None if s0 is None else s0 + (0 if rows == 1 else 40 * k),
               rows if rows == 1 else m, -1 if b_fixed is None else b_fixed,
               None if br0 is None else br0 + 8 * k, int(bool(check)), consts[2],
               consts[3], q0 + 40 * k, b0 + k, b0 + u + k, f0 + 8 * k, f0 + d + 8 * k,
               b0 + 2 * u + k, f0 + 2 * d + 8 * k, f0 + 3 * d + 8 * k, o0 + 8 * k,
               b0 + 3 * u + k, b0 + 4 * u + k)
    # long paths in blocks on both cores (the kernel releases the GIL; COOPSIM_THREADS=1
    # or a thread whose blocks stay on it: one call)
    for_each_block(block, N, block=IK_BLOCK)
    return by[4]


def _native_pointers(model, plane_tol, accept_tol, waist_tol, reach_tol):
    """:func:`_native_params`'s arrays and their addresses ``(P, jf, &P, &jf)`` (the
    caller holds the tuple while the kernel runs)."""
    def make():
        P, jf = _native_params(model, plane_tol, accept_tol, waist_tol, reach_tol)
        return P, jf, P.ctypes.data, jf.ctypes.data
    return _cached(model, ("native_ptrs", plane_tol, accept_tol, waist_tol, reach_tol), make)


def forced_branches(model, X, seed, branches, check=True):
    """``rhino_ik(model, X, seed=seed)`` (default tolerances) with the branch
    ``branches[k]`` forced at target ``k``, in one call of the compiled kernel: each
    sample the same as ``rhino_ik(model, X[k], seed=seed, branch=branches[k])`` (the
    kernel's per-sample code does not depend on a sample's place in the batch). For
    several branches of the same path at once (the planner's branch choice). None where
    one call cannot stand in for the separate ones (no compiled kernels, a general
    chain, a sample the kernel leaves to the numpy code): then solve per branch.

    ``X`` ``(N, 4, 4)`` computed poses (not validated), ``seed`` ``(5,)``, ``(N, 5)`` or
    None, ``branches`` ``(N,)`` indices 0-3 or one index for all. ``check`` False skips
    the FK check of the answers (about a tenth of the kernel's time), for a caller that
    uses neither the pose errors nor ``ok``: those are then NaN and False (the joint
    values, reach, plane angle, limits, branch and ``converged`` are the same).
    """
    kernel = _native_kernel()
    X = np.asarray(X, dtype=float)
    N = len(X)
    if kernel is None or model.is_chain or not is_rhino_like(model) or N == 0 \
            or X.shape != (N, 4, 4):
        return None
    if isinstance(branches, (int, np.integer)):
        b_fixed, b = int(branches), None
        if not 0 <= b_fixed <= 3:
            raise InputError(f"branches must be {N} indices 0-3", "branch")
    else:
        b_fixed, b = None, np.ascontiguousarray(branches, dtype=np.int64)
        if b.shape != (N,) or b.min() < 0 or b.max() > 3:
            raise InputError(f"branches must be {N} indices 0-3", "branch")
    seeds, seed1 = _seeds(seed, N)
    fl, by = np.empty((4, N)), np.empty((5, N), np.uint8)
    out = dict(q=np.empty((N, 5)), ok=by[0].view(bool), reachable=by[1].view(bool),
               reach_excess=fl[0], orientation_off=fl[1], within_limits=by[2].view(bool),
               pos_error=fl[2], rot_error=fl[3], branch=np.empty(N, np.int64),
               converged=by[3].view(bool))
    flag = _rhino_native(kernel, model, X, seeds, seed1, b_fixed, out, fl, by, 1e-6, 1e-6,
                         1e-12, 1e-12, branches=b, check=check)
    if flag.any():
        return None
    return IKResult(**out, iterations=np.zeros(N, dtype=np.int64), method="closed_form",
                    mask="full")


def first_branches(model, X1, seed):
    """The joint values ``(4, 5)`` of all four branches (:data:`BRANCHES` order) at the
    one tool pose ``X1`` ``(4, 4)``: :func:`forced_branches` of the pose four times, or
    None where it is None."""
    if seed is None:
        return None
    r = forced_branches(model, np.broadcast_to(np.asarray(X1, dtype=float), (4, 4, 4)),
                        seed, _FOUR, check=False)
    return None if r is None else r.q


_FOUR = np.arange(4, dtype=np.int64)
_FOUR.flags.writeable = False
