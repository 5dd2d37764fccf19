"""Inverse kinematics: the dispatcher the planner calls (the shared result type is in
:mod:`coopsim.robots.ik_common`, re-exported here).

Two solvers produce an :class:`IKResult`:

- :func:`coopsim.robots.ik_rhino.rhino_ik` - closed form for arms with the Rhino XR-3's
  structure (all four branches at once, exact, no iteration), DH tables and URDF chains
  whose joint axes give that structure (:func:`~coopsim.robots.ik_rhino.rhino_equivalent`);
- :func:`coopsim.robots.ik_6r.ik_6r` - closed form for OPW arms (spherical wrist:
  KUKA, ABB, Fanuc, the PUMA) and UR-type arms (three parallel axes), all 8 branches,
  for DH and URDF models alike (the structure is read from the joint axes);
- :func:`coopsim.robots.ik_numeric.ik_dls` - damped least squares for any arm.

:func:`inverse_kinematics` picks one. All of them solve for tool poses ``X_BT`` (tool
in the robot's base frame B, equation (1) of the paper gives them from the object
path) and work on whole batches ``(N, 4, 4)`` at once.
"""

from __future__ import annotations

from coopsim.errors import InputError
from coopsim.robots.ik_common import (MASKS, IKResult, seed_vectors,  # noqa: F401 (re-exported)
                                      target_poses, wrap_into_limits)

#: Solver names accepted by :func:`inverse_kinematics`.
METHODS = ("auto", "closed_form", "numeric")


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
    from coopsim.robots.ik_numeric import ik_dls   # here: only the numerical IK needs scipy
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
