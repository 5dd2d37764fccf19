"""Inverse kinematics: the shared result type and the dispatcher the planner calls.

Two solvers produce an :class:`IKResult`:

- :func:`coopsim.robots.ik_rhino.rhino_ik` - closed form for arms with the Rhino XR-3's
  structure (all four branches at once, exact, no iteration);
- :func:`coopsim.robots.ik_6r.ik_6r` - closed form for OPW arms (spherical wrist:
  KUKA, ABB, Fanuc, the PUMA) and UR-type arms (three parallel axes), all 8 branches,
  for DH and URDF models alike (the structure is read from the joint axes);
- :func:`coopsim.robots.ik_numeric.ik_dls` - damped least squares for any arm.

:func:`inverse_kinematics` picks one. All of them solve for tool poses ``X_BT`` (tool
in the robot's base frame B, equation (1) of the paper gives them from the object
path) and work on whole batches ``(N, 4, 4)`` at once.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from coopsim.errors import InputError

#: Task masks of the numerical solver (which parts of the pose must be met).
MASKS = ("full", "position+axis", "position")
#: Solver names accepted by :func:`inverse_kinematics`.
METHODS = ("auto", "closed_form", "numeric")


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


def default_mask(n: int) -> str:
    """Task mask for an ``n``-joint arm: full pose for n >= 6, position + tool axis for
    4 or 5 joints, position only for fewer."""
    if n >= 6:
        return "full"
    return "position+axis" if n >= 4 else "position"


def inverse_kinematics(model, X_BT, seed=None, method: str = "auto", mask: str | None = None,
                       **kw) -> IKResult:
    """Joint vectors that put ``model``'s tool at poses ``X_BT``.

    Parameters
    ----------
    model : RobotModel
    X_BT : (N, 4, 4) or (4, 4) array_like
        Tool poses in the robot's base frame (m).
    seed : (n,) or (N, n) array_like, optional
        Configurations to stay near (branch choice for the closed form, start of the
        iteration for the numerical solver).
    method : {"auto", "closed_form", "numeric"}
        ``"auto"``: the model's ``ik_solver`` when it names one (``"opw"``, ``"ur"``,
        ``"numeric"``); else closed form when the arm is Rhino-like
        (:func:`~coopsim.robots.ik_rhino.is_rhino_like`) or an OPW / UR-type 6R arm
        (:func:`~coopsim.robots.ik_6r.analytic_family`), numerical otherwise.
    mask : {"full", "position+axis", "position"}, optional
        Numerical solver only; default from :func:`default_mask` (``"position+axis"``
        for 5 joints, then also the roll about the tool axis where it can be met,
        ``roll=True`` of :func:`~coopsim.robots.ik_numeric.ik_dls`; ``"full"`` for 6
        or more). The closed form always solves the
        full pose and reports an unreachable approach vector in ``orientation_off``.
    **kw
        Passed to the solver (e.g. ``branch=``, ``plane_tol=`` for the closed form;
        ``tol=``, ``max_iter=``, ``damping=``, ``path=`` for the numerical one).

    Returns
    -------
    IKResult
    """
    from coopsim.robots.ik_6r import ik_6r
    from coopsim.robots.ik_numeric import ik_dls
    from coopsim.robots.ik_rhino import rhino_ik

    solver = solver_for(model, method)
    if solver == "rhino":
        return rhino_ik(model, X_BT, seed=seed, **kw)
    if solver == "6r":
        return ik_6r(model, X_BT, seed=seed, family=_family(model), **kw)
    if mask is None:
        mask = default_mask(model.n)
        # a 5-DOF arm: position, tool axis and, where the arm can reach it, the roll
        kw.setdefault("roll", mask == "position+axis")
    return ik_dls(model, X_BT, seed=seed, mask=mask, **kw)


def _family(model):
    chosen = getattr(model, "ik_solver", "") or ""
    return chosen if chosen in ("opw", "ur") else None


def solver_for(model, method: str = "auto") -> str:
    """The solver :func:`inverse_kinematics` runs for ``model`` and ``method``, without
    solving anything: ``"rhino"`` or ``"6r"`` (closed form, ``IKResult.method ==
    "closed_form"``) or ``"numeric"``. Raises the dispatcher's :class:`InputError` for an
    unknown method or a closed form the model does not have."""
    from coopsim.robots.ik_6r import analytic_family
    from coopsim.robots.ik_rhino import is_rhino_like

    if method not in METHODS:
        raise InputError(f"unknown IK method {method!r}: use one of {', '.join(METHODS)}",
                         "method")
    chosen = getattr(model, "ik_solver", "") or ""
    if method == "auto" and chosen == "numeric":
        method = "numeric"
    if method != "numeric":
        if is_rhino_like(model):
            return "rhino"
        fam = _family(model)
        if analytic_family(model, fam) is not None:
            return "6r"
        if method == "closed_form" or fam is not None:
            raise InputError(f"no closed-form IK for {model.name!r}: it has neither the "
                             "Rhino XR-3 structure nor that of an OPW or UR-type 6R arm"
                             + (f" (ik: {fam} was asked for)" if fam else "")
                             + "; use method='numeric'", "method")
    return "numeric"
