"""Numerical inverse kinematics for any DH arm: damped least squares (Levenberg-Marquardt).

All samples iterate together as one batch; a sample that has converged (or stalled)
leaves the active set and is frozen, so each sample follows exactly the iteration it
would follow alone. Per iteration and sample::

    (J^T J + lambda^2 I) dq = J^T e,     q <- limits(q + dq)

with ``e`` the task error (tool position error and rotation vector, masked) and
``J`` the geometric Jacobian (rows masked the same way). A step is accepted only if
it lowers ``|e|``; then ``lambda`` shrinks (towards Gauss-Newton, quadratic
convergence), otherwise it grows (towards a short gradient step).

Task masks: ``"full"`` (6-DOF pose), ``"position+axis"`` (position and the tool z
axis; the roll about it is free, for 5-DOF arms), ``"position"``.
"""

from __future__ import annotations

import ctypes

import numpy as np
from scipy.spatial.transform import Rotation

from coopsim import _native
from coopsim.errors import InputError
from coopsim.robots.ik_common import MASKS, IKResult, seed_vectors, target_poses, wrap_into_limits
from coopsim.robots.kinematics import (_native_chain_table, _native_table, fk_frames,
                                       jacobian_from_frames)


def _task_error(X, X_t, mask):
    """Task error ``e`` ``(M, 6)`` of poses ``X`` against targets ``X_t``, with norms.

    ``e[:, :3]`` is ``p_t - p``; ``e[:, 3:]`` the rotation vector that turns ``X``'s
    orientation (or, for ``"position+axis"``, its z axis) onto the target's, in the
    base frame.
    """
    e = np.zeros((len(X), 6))
    e[:, :3] = X_t[:, :3, 3] - X[:, :3, 3]
    if mask == "full":
        # scipy's rotation vector stays accurate near 0 and near pi.
        e[:, 3:] = Rotation.from_matrix(X_t[:, :3, :3] @ np.swapaxes(X[:, :3, :3], 1, 2)
                                        ).as_rotvec()
    elif mask == "position+axis":
        z, zt = X[:, :3, 2], X_t[:, :3, 2]
        c = np.cross(z, zt)
        s = np.linalg.norm(c, axis=1)
        ang = np.arctan2(s, np.einsum("ij,ij->i", z, zt))
        axis = np.where((s > 1e-300)[:, None], c / np.where(s > 1e-300, s, 1.0)[:, None],
                        X[:, :3, 0])  # opposite axes: turn about any perpendicular
        e[:, 3:] = axis * ang[:, None]
    pos = np.linalg.norm(e[:, :3], axis=1)
    rot = np.linalg.norm(e[:, 3:], axis=1)
    return e, pos, rot


def _masked_jacobian(J, X, mask):
    """Rows of the Jacobian ``(M, 6, n)`` matching :func:`_task_error`."""
    if mask == "full":
        return J
    J = J.copy()
    if mask == "position":
        J[:, 3:] = 0.0
    else:  # the angular velocity about the tool axis does not move the axis
        z = X[:, :3, 2]
        J[:, 3:] -= z[:, :, None] * np.einsum("mi,min->mn", z, J[:, 3:])[:, None, :]
    return J


def _evaluate(q, X_t, dh, X_tool, is_rev, modified, mask):
    frames = fk_frames(q, **dh)
    X = frames[:, -1] @ X_tool
    J = _masked_jacobian(jacobian_from_frames(frames, X_tool, is_rev, modified), X, mask)
    e, pos, rot = _task_error(X, X_t, mask)
    return e, pos, rot, J


def _solve(A, g):
    """``A^-1 g`` for a batch of symmetric ``(m, n, n)`` systems; where one is singular
    (a joint pinned at a limit, an arm with a degenerate DH row) the minimum-norm
    least-squares step (pseudo-inverse), and no step where even that fails."""
    try:
        return np.linalg.solve(A, g[:, :, None])[:, :, 0]
    except np.linalg.LinAlgError:
        pass
    try:
        return np.einsum("mij,mj->mi", np.linalg.pinv(A, rcond=1e-12, hermitian=True), g)
    except np.linalg.LinAlgError:
        return np.zeros_like(g)


def _solve_batch(model, X_t, q0, mask, tol, max_iter, damping, max_damping):
    """Levenberg-Marquardt on all samples; returns q, pos, rot, conv, iters.

    The compiled kernel (``_native/ik_dls.c``, the whole iteration of each sample in C)
    when it is built and not switched off, else :func:`_solve_batch_numpy`, its readable
    twin (the tests compare the two)."""
    out = _solve_batch_native(model, X_t, q0, mask, tol, max_iter, damping, max_damping)
    if out is not None:
        return out
    return _solve_batch_numpy(model, X_t, q0, mask, tol, max_iter, damping, max_damping)


_I64, _I32, _P, _D = ctypes.c_int64, ctypes.c_int32, _native.PTR, ctypes.c_double
#: N, n, X_t, q0, DH table or NULL, chain table or NULL, modified, X_base, X_tool, q_min,
#: q_max, mask, tol, max_iter, damping, max_damping, q, pos, rot, conv (uint8), iters
_DLS_SIGNATURE = [_I64, _I32, _P, _P, _P, _P, _I32, _P, _P, _P, _P, _I32, _D, _I64, _D, _D,
                  _P, _P, _P, _P, _P]


def _solve_batch_native(model, X_t, q0, mask, tol, max_iter, damping, max_damping):
    """:func:`_solve_batch` through the compiled kernel, or None where it cannot run (not
    built or switched off, an arm the FK kernels do not take)."""
    fn = _native.kernel("coopsim_ik_dls", _DLS_SIGNATURE)
    if fn is None:
        return None
    n = model.n
    if model.is_chain:
        nat = _native_chain_table(n, model.joint_T, model.is_revolute, model.X_base)
    else:
        nat = _native_table(n, model.a, model.alpha, model.d, model.theta, model.is_revolute,
                            model.X_base)
    if nat is None:
        return None
    N = len(X_t)
    X_t = np.ascontiguousarray(X_t, dtype=np.float64)
    q0 = np.ascontiguousarray(q0, dtype=np.float64)
    tool = np.ascontiguousarray(model.X_tool, dtype=np.float64)
    lo = np.ascontiguousarray(model.q_min, dtype=np.float64)
    hi = np.ascontiguousarray(model.q_max, dtype=np.float64)
    q = np.empty((N, n))
    pos, rot = np.empty(N), np.empty(N)
    conv = np.empty(N, dtype=np.uint8)
    iters = np.empty(N, dtype=np.int64)
    tab = _native.ptr(nat[0])
    err = fn(N, n, _native.ptr(X_t), _native.ptr(q0), None if model.is_chain else tab,
             tab if model.is_chain else None, int(bool(model.modified)), _native.ptr(nat[1]),
             _native.ptr(tool), _native.ptr(lo), _native.ptr(hi), MASKS.index(mask),
             float(tol), int(max_iter), float(damping), float(max_damping), _native.ptr(q),
             _native.ptr(pos), _native.ptr(rot), _native.ptr(conv), _native.ptr(iters))
    if err != 0:
        raise RuntimeError(f"coopsim native IK kernel failed (code {err})")
    return q, pos, rot, conv.astype(bool), iters


def _solve_batch_numpy(model, X_t, q0, mask, tol, max_iter, damping, max_damping):
    """Levenberg-Marquardt on all samples at once, in numpy (the twin of
    ``_native/ik_dls.c``); returns q, pos, rot, conv, iters."""
    N, n = q0.shape
    dh = model.dh_args()
    rev = model.is_revolute
    q = np.clip(wrap_into_limits(q0, model.q_min, model.q_max, rev), model.q_min, model.q_max)
    e, pos, rot, J = _evaluate(q, X_t, dh, model.X_tool, rev, model.modified, mask)
    lam = np.full(N, float(damping))
    iters = np.zeros(N, dtype=np.int64)
    conv = (pos <= tol) & (rot <= tol)
    active = np.flatnonzero(~conv)
    eye = np.eye(n)
    for _ in range(max_iter):
        if active.size == 0:
            break
        Ja, ea, la = J[active], e[active], lam[active]
        Jt = np.swapaxes(Ja, 1, 2)
        A = Jt @ Ja + (la * la)[:, None, None] * eye
        g = np.einsum("mni,mi->mn", Jt, ea)
        dq = _solve(A, g)
        # Joints pinned at a limit by the step: take them out and solve again for the
        # others (one active-set pass), so the step is not spoilt by the clamping.
        qa = q[active]
        pinned = (((qa <= model.q_min) & (dq < 0)) | ((qa >= model.q_max) & (dq > 0))) \
            & ~(rev & (model.q_max - model.q_min >= 2 * np.pi))
        redo = np.flatnonzero(pinned.any(axis=1))
        if redo.size:
            Jr = Ja[redo] * ~pinned[redo][:, None, :]
            Jrt = np.swapaxes(Jr, 1, 2)
            Ar = Jrt @ Jr + (la[redo] * la[redo])[:, None, None] * eye
            gr = np.einsum("mni,mi->mn", Jrt, ea[redo])
            dq[redo] = _solve(Ar, gr)
        q_try = wrap_into_limits(qa + dq, model.q_min, model.q_max, rev)
        q_try = np.clip(q_try, model.q_min, model.q_max)
        e_t, pos_t, rot_t, J_t = _evaluate(q_try, X_t[active], dh, model.X_tool, rev,
                                           model.modified, mask)
        cost_old = np.einsum("mi,mi->m", ea, ea)
        cost_new = np.einsum("mi,mi->m", e_t, e_t)
        acc = cost_new < cost_old
        ia = active[acc]
        q[ia], e[ia], pos[ia], rot[ia], J[ia] = q_try[acc], e_t[acc], pos_t[acc], rot_t[acc], \
            J_t[acc]
        lam[active] = np.where(acc, np.maximum(la / 3.0, 1e-12), la * 4.0)
        iters[active] += 1
        conv[active] = (pos[active] <= tol) & (rot[active] <= tol)
        # Stalled: no step lowers the error even with heavy damping (local minimum,
        # out of reach or pinned at a limit).
        stalled = lam[active] > max_damping
        active = active[~conv[active] & ~stalled]
    return q, pos, rot, conv, iters


def ik_dls(model, X_BT, seed=None, mask: str = "full", tol: float = 1e-12,
           max_iter: int = 100, damping: float = 0.1, max_damping: float = 1e8,
           path: bool = False, path_coarse: int = 16, reseed_rounds: int = 3,
           restarts: int = 0, rng_seed: int = 0, roll: bool = False) -> IKResult:
    """Damped-least-squares IK of any DH arm for tool poses ``X_BT`` (batched).

    Parameters
    ----------
    model : RobotModel
    X_BT : (N, 4, 4) or (4, 4) array_like
        Tool poses in the robot's base frame (m).
    seed : (n,) or (N, n) array_like, optional
        Start of the iteration (rad or m). Default: the middle of the joint limits
        (with ``path=True``: the start of the path).
    mask : {"full", "position+axis", "position"}
        Which parts of the pose must be met (module docstring).
    tol : float
        Convergence: position error <= ``tol`` (m) and rotation error <= ``tol`` (rad).
    max_iter : int
        Iteration limit per sample.
    damping : float
        Initial damping ``lambda`` (adapted per sample).
    max_damping : float
        A sample whose damping grows past this has stalled and stops.
    path : bool
        The targets are consecutive samples of one path: solve so that the solution
        follows it continuously (on one branch). Method: solve ``path_coarse``
        evenly spaced samples one after another, each seeded by the previous one;
        then repeatedly solve the midpoints between solved samples, all at once,
        seeded by interpolating their solved neighbours; finally re-seed any
        unconverged sample from its nearest converged neighbours
        (``reseed_rounds`` times). The Python loops are over the coarse samples and
        over the ~log2(N) refinement levels, never over all samples.
    path_coarse : int
        Number of coarse path samples solved sequentially.
    reseed_rounds : int
        Re-seeding rounds for unconverged path samples.
    restarts : int
        Without ``path``: retry unconverged samples this many times from random
        configurations within the limits (drawn with ``rng_seed``, so repeatable).
    rng_seed : int
        Seed of the random restarts.
    roll : bool
        With ``mask="position+axis"``: then also meet the roll about the tool axis where
        the arm can (a 5-DOF arm whose last joint turns the tool about its axis reaches
        position, an approach vector on its reachable set and the roll): each sample
        that met position and axis is solved again for the full pose from there, and
        the full solution is kept where it converges. Where it does not, the
        position + axis solution stays and its ``rot_error`` is the full rotation
        error, so a caller sees the roll it misses.

    Returns
    -------
    IKResult
        ``method="numeric"``, ``branch = -1``. ``reachable`` is True where the
        position was met; ``reach_excess`` and ``orientation_off`` are the remaining
        position (m) and rotation (rad) errors where the iteration did not converge
        (estimates: distances to the least-squares optimum found, not certified).
    """
    if mask not in MASKS:
        raise InputError(f"unknown task mask {mask!r}: use one of {', '.join(MASKS)}", "mask")
    for name, val in (("tol", tol), ("damping", damping), ("max_damping", max_damping)):
        if not (np.isfinite(val) and val > 0):
            raise InputError(f"{name} must be a positive number, got {val!r}", name)
    if int(max_iter) < 1:
        raise InputError(f"max_iter must be at least 1, got {max_iter!r}", "max_iter")
    X = target_poses(X_BT)
    N, n = len(X), model.n
    mid = 0.5 * (np.clip(model.q_min, -np.pi, None) + np.clip(model.q_max, None, np.pi))
    seeds = seed_vectors(seed, N, n, default=mid)
    args = (mask, tol, int(max_iter), damping, max_damping)
    if not path or N <= 2:
        q, pos, rot, conv, iters = _solve_batch(model, X, seeds, *args)
        rng = np.random.default_rng(rng_seed)
        lo, hi = np.clip(model.q_min, -np.pi, None), np.clip(model.q_max, None, np.pi)
        for _ in range(int(restarts)):
            bad = np.flatnonzero(~conv)
            if bad.size == 0:
                break
            res = _solve_batch(model, X[bad], rng.uniform(lo, hi, (bad.size, n)), *args)
            better = res[3] | (res[1] + res[2] < pos[bad] + rot[bad])
            sel = bad[better]
            q[sel], pos[sel], rot[sel], conv[sel] = (res[0][better], res[1][better],
                                                     res[2][better], res[3][better])
            iters[bad] += res[4]
    else:
        q, pos, rot, conv, iters = _solve_path(model, X, seeds[0], args, path_coarse,
                                               reseed_rounds)
    if roll and mask == "position+axis":
        q, pos, rot, conv, iters = _meet_roll(model, X, q, pos, rot, conv, iters, args)
    within = model.within_limits(q)
    reachable = conv | (pos <= tol)
    return IKResult(q=q, ok=conv & within, reachable=reachable,
                    reach_excess=np.where(reachable, 0.0, pos),
                    orientation_off=np.where(conv, 0.0, rot), within_limits=within,
                    pos_error=pos, rot_error=rot, branch=np.full(N, -1, dtype=np.int64),
                    converged=conv, iterations=iters, method="numeric", mask=mask)


def _solve_path(model, X, seed0, args, path_coarse, reseed_rounds):
    """Continuation along a path (see :func:`ik_dls`, ``path=True``)."""
    N, n = len(X), model.n
    q = np.zeros((N, n))
    pos = np.full(N, np.inf)
    rot = np.full(N, np.inf)
    conv = np.zeros(N, bool)
    iters = np.zeros(N, dtype=np.int64)
    solved = np.zeros(N, bool)

    def put(idx, res):
        q[idx], pos[idx], rot[idx], conv[idx] = res[0], res[1], res[2], res[3]
        iters[idx] += res[4]
        solved[idx] = True

    # 1. Coarse samples, sequentially, each from the previous solution.
    coarse = np.unique(np.linspace(0, N - 1, max(2, min(int(path_coarse), N))).astype(int))
    s = np.asarray(seed0, dtype=float)
    for k in coarse:
        res = _solve_batch(model, X[k:k + 1], s[None], *args)
        put([k], res)
        if res[3][0]:
            s = res[0][0]
    # 2. Midpoints between solved samples, level by level, all of a level at once.
    while not solved.all():
        idx = np.flatnonzero(solved)
        left, right = idx[:-1], idx[1:]
        gap = right - left > 1
        left, right = left[gap], right[gap]
        midpts = (left + right) // 2
        w = ((midpts - left) / (right - left))[:, None]
        seeds = (1.0 - w) * q[left] + w * q[right]
        put(midpts, _solve_batch(model, X[midpts], seeds, *args))
    # 3. Re-seed unconverged samples from the nearest converged ones on either side.
    for _ in range(int(reseed_rounds)):
        bad = np.flatnonzero(~conv)
        if bad.size == 0 or conv.sum() == 0:
            break
        good = np.flatnonzero(conv)
        for side in ("left", "right"):
            bad = np.flatnonzero(~conv)
            if bad.size == 0:
                break
            pos_in = np.searchsorted(good, bad)
            nb = good[np.clip(pos_in - 1 if side == "left" else pos_in, 0, len(good) - 1)]
            res = _solve_batch(model, X[bad], q[nb], *args)
            better = res[3] | (res[1] + res[2] < pos[bad] + rot[bad])
            sel = bad[better]
            q[sel], pos[sel], rot[sel], conv[sel] = (res[0][better], res[1][better],
                                                     res[2][better], res[3][better])
            iters[bad] += res[4]
    return q, pos, rot, conv, iters


def _meet_roll(model, X, q, pos, rot, conv, iters, args):
    """Full-pose refinement of the samples that met position and tool axis (``roll``
    of :func:`ik_dls`); returns q, pos, rot (full rotation error where the roll is
    not met), conv (True only where the full pose is met), iters."""
    mask, tol = args[0], args[1]
    q, pos, rot, conv, iters = q.copy(), pos.copy(), rot.copy(), conv.copy(), iters.copy()
    frames = fk_frames(q, **model.dh_args())
    _, pos_f, rot_f = _task_error(frames[:, -1] @ model.X_tool, X, "full")
    todo = np.flatnonzero(conv & (rot_f > tol))
    if todo.size:
        res = _solve_batch(model, X[todo], q[todo], "full", *args[1:])
        good = res[3]
        sel = todo[good]
        q[sel], pos_f[sel], rot_f[sel] = res[0][good], res[1][good], res[2][good]
        iters[todo] += res[4]
    met = conv & (rot_f <= tol)
    # the roll missed: not met (the full rotation error stays visible)
    return q, np.where(conv, pos_f, pos), np.where(conv, rot_f, rot), met, iters
