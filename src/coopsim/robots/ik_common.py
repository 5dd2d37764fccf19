"""What every inverse kinematics solver shares: the result type :class:`IKResult`, the
task masks, and the checks of targets and seeds.

The solvers (:mod:`coopsim.robots.ik_rhino`, :mod:`coopsim.robots.ik_6r`,
:mod:`coopsim.robots.ik_numeric`) and the dispatcher (:mod:`coopsim.robots.ik`) import
this module; it imports none of them.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from coopsim.errors import InputError

#: Task masks of the numerical solver (which parts of the pose must be met).
MASKS = ("full", "position+axis", "position")


@dataclass(frozen=True, eq=False)
class IKResult:
    """Per-sample outcome of an inverse kinematics solve (``N`` targets, ``n`` joints).

    Attributes
    ----------
    q : (N, n) ndarray
        Joint vectors (rad or m). Where ``ok`` is False they hold the nearest
        configuration the solver found (projected orientation, clamped reach), so a
        caller can show how far off a target is.
    ok : (N,) bool ndarray
        The target is met: reachable, orientation achievable, within the joint
        limits and FK(q) matches the target.
    reachable : (N,) bool ndarray
        The target position lies in the arm's workspace.
    reach_excess : (N,) ndarray
        How far the position is out of reach (m); 0 when reachable.
    orientation_off : (N,) ndarray
        Angle (rad) by which the asked orientation cannot be met: for a 5-DOF arm the
        angle of the approach vector out of the arm's reachable plane (at most the
        solver's tolerance when met).
    within_limits : (N,) bool ndarray
        ``q`` lies within the joint limits.
    pos_error, rot_error : (N,) ndarray
        Position (m) and rotation (rad) error of ``FK(q)`` against the target. With
        ``mask="position+axis"`` ``rot_error`` is the angle between the tool z axes.
    branch : (N,) int ndarray
        Closed form: index into :data:`coopsim.robots.ik_rhino.BRANCHES`; -1 otherwise.
    converged : (N,) bool ndarray
        Numerical: the iteration met ``tol``. Closed form: an exact solution exists.
    iterations : (N,) int ndarray
        Iterations used (0 for the closed form).
    method : str
        ``"closed_form"`` or ``"numeric"``.
    mask : str
        The task mask the errors refer to.
    """

    q: np.ndarray
    ok: np.ndarray
    reachable: np.ndarray
    reach_excess: np.ndarray
    orientation_off: np.ndarray
    within_limits: np.ndarray
    pos_error: np.ndarray
    rot_error: np.ndarray
    branch: np.ndarray
    converged: np.ndarray
    iterations: np.ndarray
    method: str = ""
    mask: str = "full"

    def __len__(self) -> int:
        return len(self.q)


def target_poses(X_BT, name: str = "X_BT") -> np.ndarray:
    """Validate tool targets ``(4, 4)`` or ``(N, 4, 4)``; return them as ``(N, 4, 4)``."""
    from coopsim.spatial import check_transform

    X = check_transform(X_BT, name)
    if X.ndim == 2:
        X = X[None]
    if X.ndim != 3:
        raise InputError(f"expected shape (N, 4, 4) tool poses, got shape {X.shape}", name)
    return X


def seed_vectors(seed, N: int, n: int, default=None) -> np.ndarray:
    """Seeds ``(n,)`` or ``(N, n)`` broadcast to ``(N, n)``; ``default`` ``(n,)`` if None."""
    from coopsim.spatial import check_joint_vectors

    if seed is None:
        if default is None:
            return None
        seed = default
    s = check_joint_vectors(seed, n, "seed")
    if len(s) == 1:
        return np.broadcast_to(s, (N, n)).copy()
    if len(s) != N:
        raise InputError(f"seed must have shape ({n},) or ({N}, {n}), got shape {s.shape}",
                         "seed")
    return s


def wrap_into_limits(q, q_min, q_max, is_revolute, ref=None) -> np.ndarray:
    """Shift revolute joint values by multiples of 2*pi to fit their limits.

    A value already inside its limits is kept unless ``ref`` (same shape, e.g. a seed)
    is given: then the 2*pi-equivalent value nearest to ``ref`` is taken when it also
    fits the limits. Values that fit no shift are left as they are (the caller reports
    them as out of limits). Prismatic joints are never changed.

    Parameters
    ----------
    q : (..., n) ndarray
        Joint values (rad for revolute joints).
    q_min, q_max : (n,) ndarray
    is_revolute : (n,) bool ndarray
    ref : (..., n) ndarray, optional
    """
    two_pi = 2.0 * np.pi
    q = np.asarray(q, dtype=float)
    rev = np.asarray(is_revolute, dtype=bool)
    out = q.copy()
    up = q + two_pi
    down = q - two_pi
    out = np.where((q < q_min) & (up <= q_max), up, out)
    out = np.where((q > q_max) & (down >= q_min), down, out)
    if ref is not None:
        k = np.rint((ref - out) / two_pi)
        near = out + two_pi * k
        fits = (near >= q_min) & (near <= q_max)
        out = np.where(fits, near, out)
    return np.where(rev, out, q)
