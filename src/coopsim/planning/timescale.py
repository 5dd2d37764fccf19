"""Automatic time scaling: the fastest timing every robot can follow.

A motion whose geometry is fixed (the object's via path, an approach or retreat line,
a joint move) is a path ``q(s)`` of all the robots' joints stacked into one vector.
Run with path speed ``sd`` and acceleration ``sdd`` its joint rates are
``qd = q' sd``, ``qdd = q' sdd + q'' sd^2`` and its torques
``tau = a sdd + b sd^2 + c + v sd`` (:mod:`coopsim.dynamics.along_path`, the
object's load and its sharing included). A :class:`PathProblem` holds those arrays at
gridpoints of ``s``; two solvers time it within every joint's speed, acceleration and
torque limit:

- :func:`fit` - the paper's S(t) (equation (8)), symmetric ramps: the shortest ``Tf``
  and the accel fraction ``T1 / Tf`` that keep every limit. For a fixed fraction the
  speeds scale with ``1/Tf``, accelerations with ``1/Tf^2`` and the torques are
  ``c + v Sd / Tf + (a Sdd + b Sd^2) / Tf^2`` on the unit-duration law, so each limit
  gives a lower bound on ``Tf`` in closed form; the fraction is searched.
- :func:`optimal` - time-optimal path parameterisation (TOPP-RA, the ``toppra``
  package: Pham and Pham, IEEE T-RO 34(3), 2018) with the same constraints written as
  its canonical linear constraints, in its first-order interpolation discretisation;
  viscous friction, which is not of that form, enters as a second pass with the first
  pass's speeds.

Both aim at :data:`SAFETY` of each limit; the planner samples the result at the plan
rate through the usual inverse kinematics and dynamics and, when a sample still exceeds
a limit (the solvers see the constraints at gridpoints only), tightens that kind of
limit by the excess and solves again (:func:`solve`).

A path no timing makes feasible raises :class:`~coopsim.errors.InfeasibleError`: a
static torque (gravity and the load, at rest) over a limit, or a path the solver
cannot cross (the caller checks reach and singularities before).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field

import numpy as np

from coopsim.errors import InfeasibleError, InputError
from coopsim.trajectory.timelaw import Timing, s_profile_kernel
from coopsim.trajectory.timemap import TimeMap

__all__ = ["PathProblem", "FitResult", "OptimalResult", "fit", "optimal", "solve",
           "SAFETY", "BINDING_TOL", "KINDS", "METHODS"]

#: Fraction of each limit the solvers aim at: room for what happens between gridpoints.
SAFETY = 0.995
#: A constraint within this fraction of its limit binds (2 %).
BINDING_TOL = 0.02
#: Constraint kinds, in the order of :meth:`PathProblem.ratios`'s last axis.
KINDS = ("speed", "acceleration", "torque")
#: The ``time_scaling`` values.
METHODS = ("fit", "optimal")
#: Largest path speed squared the optimal solver is offered where nothing limits the
#: speed (per unit of the path parameter).
_X_CAP = 1e10
#: Accel fractions the S(t) fit tries before refining around the best.
_FRACTIONS = np.linspace(0.02, 0.5, 13)
#: Samples of the unit-duration S(t) on which the fit evaluates the limits (the search
#: for the accel fraction uses fewer, on at most _FIT_GRID gridpoints).
_FIT_SAMPLES = 1500
_FIT_SEARCH_SAMPLES = 300
_FIT_GRID = 150
#: Coefficients of a constraint row (per unit of its limit) below this are round-off.
_TINY = 1e-10
#: Re-solves after a sampled check found a limit exceeded.
MAX_REFINE = 4


@dataclass
class PathProblem:
    """A geometric path of stacked joints at gridpoints ``s`` ``(G,)``.

    dq, ddq : ``(G, n)`` first and second derivatives of the joints with respect to s
    qd_max, qdd_max, tau_max : ``(n,)`` limits (``inf`` where none)
    robot, joint : names of each column, for the report
    tau_a, tau_b, tau_c, tau_v : ``(G, n)`` torque coefficients (None: no torque limit)
    """

    s: np.ndarray
    dq: np.ndarray
    ddq: np.ndarray
    qd_max: np.ndarray
    qdd_max: np.ndarray
    tau_max: np.ndarray
    robot: tuple
    joint: tuple
    tau_a: np.ndarray | None = None
    tau_b: np.ndarray | None = None
    tau_c: np.ndarray | None = None
    tau_v: np.ndarray | None = None

    @property
    def n(self) -> int:
        return self.dq.shape[1]

    @property
    def has_torque(self) -> bool:
        return self.tau_a is not None and bool(np.any(np.isfinite(self.tau_max)))

    def limits(self, scale=(1.0, 1.0, 1.0)):
        """The three limit vectors, each multiplied by its ``scale``."""
        return (self.qd_max * scale[0], self.qdd_max * scale[1], self.tau_max * scale[2])

    def ratios(self, sd, sdd) -> np.ndarray:
        """``(G, n, 3)``: |speed|, |acceleration|, |torque| over their limits (0 where no
        limit) with path speed ``sd`` and acceleration ``sdd`` at the gridpoints."""
        sd = np.asarray(sd, dtype=float)[:, None]
        sdd = np.asarray(sdd, dtype=float)[:, None]
        out = np.zeros(self.dq.shape + (3,))
        out[..., 0] = _over(np.abs(self.dq * sd), self.qd_max)
        out[..., 1] = _over(np.abs(self.dq * sdd + self.ddq * sd ** 2), self.qdd_max)
        if self.tau_a is not None:
            tau = self.tau_a * sdd + self.tau_b * sd ** 2 + self.tau_c + self.tau_v * sd
            out[..., 2] = _over(np.abs(tau), self.tau_max)
        return out

    def check_static(self) -> None:
        """Raise :class:`InfeasibleError` where holding still already exceeds a torque
        limit (no timing can help)."""
        if not self.has_torque:
            return
        r = _over(np.abs(self.tau_c), self.tau_max)
        if np.any(r >= 1.0):
            g, j = np.unravel_index(np.argmax(r), r.shape)
            raise InfeasibleError(
                f"{self.robot[j]} {self.joint[j]}: holding the path still at s = "
                f"{self.s[g]:.3g} already needs {abs(self.tau_c[g, j]):.4g} of its "
                f"{self.tau_max[j]:.4g} N m torque limit (gravity and the load): no timing "
                "can follow it")


def _over(value, limit):
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(np.isfinite(limit), value / limit, 0.0)


def stack(parts: list[PathProblem]) -> PathProblem:
    """Several robots' problems on the same gridpoints as one (columns side by side)."""
    cat = lambda name: (None if any(getattr(p, name) is None for p in parts)   # noqa: E731
                        else np.concatenate([getattr(p, name) for p in parts], axis=1))
    return PathProblem(
        s=parts[0].s, dq=cat("dq"), ddq=cat("ddq"),
        qd_max=np.concatenate([p.qd_max for p in parts]),
        qdd_max=np.concatenate([p.qdd_max for p in parts]),
        tau_max=np.concatenate([p.tau_max for p in parts]),
        robot=sum((tuple(p.robot) for p in parts), ()),
        joint=sum((tuple(p.joint) for p in parts), ()),
        tau_a=cat("tau_a"), tau_b=cat("tau_b"), tau_c=cat("tau_c"), tau_v=cat("tau_v"))


# --- results -------------------------------------------------------------------------

@dataclass
class Binding:
    """One constraint at (or within :data:`BINDING_TOL` of) its limit over a stretch of
    the path: ``s`` from ``s0`` to ``s1`` (0..1 within the segment), plan time ``t0``
    to ``t1`` (s, filled in by the planner), peak ``ratio`` of the limit."""

    robot: str
    joint: str
    kind: str
    s0: float
    s1: float
    t0: float
    t1: float
    ratio: float

    def to_dict(self) -> dict:
        return {"robot": self.robot, "joint": self.joint, "kind": self.kind,
                "s": [self.s0, self.s1], "t": [self.t0, self.t1], "ratio": self.ratio}

    def shifted(self, dt: float) -> "Binding":
        return Binding(self.robot, self.joint, self.kind, self.s0, self.s1, self.t0 + dt,
                       self.t1 + dt, self.ratio)


@dataclass
class FitResult:
    """The S(t) fit: its :class:`Timing` and the constraint that sets ``Tf``."""

    timing: Timing
    accel_fraction: float
    binding: list = field(default_factory=list)

    @property
    def duration(self) -> float:
        return self.timing.Tf


@dataclass
class OptimalResult:
    """The time-optimal parameterisation: ``s(t)`` and the binding constraints."""

    timemap: TimeMap
    binding: list = field(default_factory=list)

    @property
    def duration(self) -> float:
        return self.timemap.duration


# --- S(t) fit ----------------------------------------------------------------------

def _interp_rows(s, arr, x):
    """Rows of ``arr`` ``(G, n)`` linearly interpolated at ``x`` (in ``s``)."""
    i = np.clip(np.searchsorted(s, x, side="right") - 1, 0, len(s) - 2)
    w = ((x - s[i]) / (s[i + 1] - s[i]))[:, None]
    return arr[i] * (1.0 - w) + arr[i + 1] * w


def _first_root(A, B, C):
    """Smallest positive y with ``A y^2 + B y + C = 0`` where ``C < 0`` (``inf``: none),
    elementwise: where the constraint ``A y^2 + B y + C <= 0``, true at ``y = 0``,
    first fails."""
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        disc = B * B - 4.0 * A * C
        sq = np.sqrt(np.maximum(disc, 0.0))
        r1 = np.where(A != 0, (-B - sq) / (2.0 * A), np.where(B > 0, -C / B, np.inf))
        r2 = np.where(A != 0, (-B + sq) / (2.0 * A), np.inf)
        r1 = np.where((disc >= 0) & (r1 > 0), r1, np.inf)
        r2 = np.where((disc >= 0) & (r2 > 0), r2, np.inf)
    return np.minimum(r1, r2)


def _fit_fraction(p: PathProblem, f, lim, samples: int = _FIT_SAMPLES):
    """Shortest Tf for accel fraction ``f`` (a number, or an array of them):
    ``(Tf, kind, S where it binds, column)`` (a list of those for an array).

    S(t) runs over the whole parameter range of ``p``: ``s = s0 + S (s1 - s0)``."""
    fs = np.atleast_1d(np.asarray(f, dtype=float))
    v, a, tq = lim
    n = p.n
    u = np.linspace(0.0, 1.0, samples)[:-1]
    if fs.size == 1:            # one fraction: its switching instants sampled exactly
        u = np.unique(np.concatenate([u, [fs[0], 1.0 - fs[0]]]))
    u = np.concatenate([u, [1.0 - 1e-12]])
    F, M = fs.size, u.size
    S, Sd, Sdd = s_profile_kernel(u[None, :], fs[:, None], 1.0 - fs[:, None], 1.0)  # (F, M)
    Ls = float(p.s[-1] - p.s[0])
    x = p.s[0] + S.ravel() * Ls
    arrs = [p.dq, p.ddq] + ([p.tau_a, p.tau_b, p.tau_c, p.tau_v] if p.has_torque else [])
    allv = _interp_rows(p.s, np.concatenate(arrs, axis=1), x).reshape(F, M, -1)
    dq = allv[..., :n] * Ls
    ddq = allv[..., n:2 * n] * Ls ** 2
    Sd3, Sdd3 = Sd[..., None], Sdd[..., None]
    spd = _over(np.abs(dq * Sd3), v).reshape(F, -1)                       # Tf >= spd
    acc = np.sqrt(_over(np.abs(dq * Sdd3 + ddq * Sd3 ** 2), a)).reshape(F, -1)   # Tf >= acc
    kinds = [("speed", spd, np.arange(n)), ("acceleration", acc, np.arange(n))]
    if p.has_torque:
        fin = np.isfinite(tq)
        ta, tb, tc, tv = (allv[..., (2 + j) * n:(3 + j) * n][..., fin] for j in range(4))
        e = ta * (Ls * Sdd3) + tb * (Ls ** 2 * Sd3 ** 2)
        g = tv * (Ls * Sd3)
        T = tq[fin]
        y = np.minimum(_first_root(e, g, tc - T), _first_root(-e, -g, -tc - T))   # y = 1/Tf
        with np.errstate(divide="ignore"):
            kinds.append(("torque", np.where(y > 0, 1.0 / y, np.inf).reshape(F, -1),
                          np.nonzero(fin)[0]))
    out = []
    for i in range(F):
        best = None
        for name, arr, cols in kinds:
            k = int(np.argmax(arr[i]))
            m_, c_ = divmod(k, len(cols))
            cand = (float(arr[i, k]), name, float(S[i, m_]), int(cols[c_]))
            if best is None or cand[0] > best[0]:
                best = cand
        out.append(best)
    return out[0] if np.ndim(f) == 0 else out


def _decimated(p: PathProblem, G: int) -> PathProblem:
    """``p`` on at most ``G`` of its gridpoints (ends kept), for the fit's search."""
    if len(p.s) <= G:
        return p
    idx = np.unique(np.round(np.linspace(0, len(p.s) - 1, G)).astype(int))
    sub = lambda a: None if a is None else a[idx]   # noqa: E731
    return PathProblem(p.s[idx], p.dq[idx], p.ddq[idx], p.qd_max, p.qdd_max, p.tau_max,
                       p.robot, p.joint, sub(p.tau_a), sub(p.tau_b), sub(p.tau_c),
                       sub(p.tau_v))


def fit(p: PathProblem, scale=(SAFETY, SAFETY, SAFETY), quick: bool = False) -> FitResult:
    """The paper's S(t) with the shortest ``Tf`` (and its accel fraction) that keeps
    every limit (times ``scale``) on the path ``p``, S running over its whole parameter
    range; the binding's ``s`` is the fraction of that range. ``quick``: the search's
    estimate only (coarser grid), not evaluated on the full grid."""
    p.check_static()
    lim = p.limits(scale)
    q = _decimated(p, _FIT_GRID)          # the search on a coarser grid ...
    best = None
    fs = _FRACTIONS
    step = _FRACTIONS[1] - _FRACTIONS[0]
    for _ in range(4):          # a coarse search, then 3 refinements 4 times finer each
        for f, r in zip(fs, _fit_fraction(q, fs, lim, _FIT_SEARCH_SAMPLES)):
            if best is None or r[0] < best[1][0]:
                best = (float(f), r)
        f0 = best[0]
        fs = np.linspace(max(f0 - step, 0.005), min(f0 + step, 0.5), 9)
        step /= 4.0
    f = best[0]
    Tf, kind, s_at, col = (best[1] if quick else
                           _fit_fraction(p, f, lim))     # ... the result on the full one
    if not np.isfinite(Tf) or Tf <= 0:
        raise InputError("no finite speed, acceleration or torque limit bounds this motion: "
                         "give the models max_speed / max_accel / max_torque, or a timing",
                         "time_scaling")
    tim = Timing(f * Tf, (1.0 - f) * Tf, Tf)
    b = Binding(p.robot[col], p.joint[col], kind, float(s_at), float(s_at), np.nan, np.nan,
                1.0)
    return FitResult(tim, f, [b])


# --- time-optimal ----------------------------------------------------------------------

def _toppra():
    try:
        import toppra  # noqa: F401
        import toppra.algorithm  # noqa: F401
        import toppra.constraint  # noqa: F401
    except ImportError:
        raise InputError("time_scaling: optimal needs the toppra package: "
                         "pip install 'coopsim[timing]'", "time_scaling") from None
    import logging
    logging.getLogger("toppra").setLevel(logging.ERROR)
    return toppra


def _constraints(p: PathProblem, lim, c_extra=None):
    """toppra constraint objects: path-speed bounds (joint speeds) and one canonical
    linear constraint holding the finite acceleration and torque limits, each row
    divided by its limit."""
    _toppra()
    from toppra.constraint import (DiscretizationType, LinearConstraint,
                                   canlinear_colloc_to_interpolate)
    v, a, tq = lim
    G = len(p.s)
    with np.errstate(divide="ignore", over="ignore"):
        xv = np.where(np.isfinite(v), (v / np.maximum(np.abs(p.dq), 1e-300)) ** 2, np.inf)
    xmax = np.minimum(xv.min(axis=1), _X_CAP)
    xbound = np.stack([np.zeros(G), xmax], axis=1)
    rows_a, rows_b, rows_c = [], [], []
    fa = np.isfinite(a)
    if np.any(fa):
        rows_a.append(p.dq[:, fa] / a[fa])
        rows_b.append(p.ddq[:, fa] / a[fa])
        rows_c.append(np.zeros((G, int(fa.sum()))))
    if p.has_torque:
        ft = np.isfinite(tq)
        c = p.tau_c if c_extra is None else p.tau_c + c_extra
        rows_a.append(p.tau_a[:, ft] / tq[ft])
        rows_b.append(p.tau_b[:, ft] / tq[ft])
        rows_c.append(c[:, ft] / tq[ft])

    class _Speed(LinearConstraint):
        def __init__(self):
            super().__init__()

        def compute_constraint_params(self, path, gridpoints, *args, **kwargs):
            return None, None, None, None, None, None, xbound

    out = [_Speed()]
    if rows_a:
        A = np.concatenate(rows_a, axis=1)
        B = np.concatenate(rows_b, axis=1)
        C = np.concatenate(rows_c, axis=1)
        # round-off coefficients (a joint the path does not load, 1e-20 of its limit) make
        # the stage LPs degenerate: zero them, and drop rows that constrain nothing
        A = np.where(np.abs(A) < _TINY, 0.0, A)
        B = np.where(np.abs(B) < _TINY, 0.0, B)
        keep = np.any(A != 0, axis=0) | np.any(B != 0, axis=0)
        A, B, C = A[:, keep], B[:, keep], C[:, keep]
        rows_a = [A] if A.shape[1] else []
    if rows_a:
        m = A.shape[1]
        F = np.vstack([np.eye(m), -np.eye(m)])
        g = np.ones(2 * m)
        # a box on sdd implied by the rows (|a u| <= 1 + |b| x_max + |c|): it cuts nothing
        # feasible and keeps toppra's LP solver away from its numerically loose defaults
        with np.errstate(divide="ignore"):
            U = np.where(A != 0, (1.0 + np.abs(B) * xmax[:, None] + np.abs(C))
                         / np.abs(A), np.inf).min(axis=1)
        U = np.minimum(U, 1e12)
        ubound = np.stack([-U, U], axis=1)

        class _Lin(LinearConstraint):
            def __init__(self):
                super().__init__()
                self.set_discretization_type(DiscretizationType.Interpolation)
                self.identical = True

            def compute_constraint_params(self, path, gridpoints, *args, **kwargs):
                out = canlinear_colloc_to_interpolate(A, B, C, F, g, None, None, gridpoints,
                                                      identical=True)
                return out[:5] + (ubound, None)
        out.append(_Lin())
    return out


class _GridPath:
    """The least a toppra algorithm needs of a path when every constraint brings its
    own coefficients: the parameter interval."""

    def __init__(self, s):
        self._s = s
        self.dof = 1

    @property
    def path_interval(self):
        return np.array([self._s[0], self._s[-1]])

    @property
    def duration(self):
        return float(self._s[-1] - self._s[0])


def _rescaled(p: PathProblem, k: float) -> PathProblem:
    """The same path in the parameter ``k s``: derivatives divided by ``k`` (``k^2``)."""
    return PathProblem(p.s * k, p.dq / k, p.ddq / k ** 2, p.qd_max, p.qdd_max, p.tau_max,
                       p.robot, p.joint,
                       None if p.tau_a is None else p.tau_a / k,
                       None if p.tau_b is None else p.tau_b / k ** 2, p.tau_c,
                       None if p.tau_v is None else p.tau_v / k)


#: Rescalings of the path parameter tried when toppra's LP solver fails on a stage (its
#: 2-D LPs are sensitive to the scale of the path acceleration; the solution is the same).
_RESCALE = (1.0, 0.1, 10.0, 0.03, 30.0)


def _topp(p: PathProblem, lim, c_extra=None) -> np.ndarray:
    """Path speeds ``(G,)`` at the gridpoints (rest to rest), time-optimal."""
    _toppra()
    from toppra.algorithm import TOPPRA
    for k in _RESCALE:
        q = _rescaled(p, k) if k != 1.0 else p
        cons = _constraints(q, lim, c_extra)
        inst = TOPPRA(cons, _GridPath(q.s), gridpoints=q.s, solver_wrapper="seidel")
        sdd, sd, _ = inst.compute_parameterization(0.0, 0.0)
        if sd is not None and np.all(np.isfinite(sd)):
            return np.maximum(np.asarray(sd, dtype=float), 0.0) / k
    raise InfeasibleError(_uncontrollable_reason(p, lim))


def _uncontrollable_reason(p: PathProblem, lim) -> str:
    v = lim[0]
    with np.errstate(divide="ignore", invalid="ignore"):
        need = np.where(np.isfinite(v), np.abs(p.dq) / v, 0.0)
    g, j = np.unravel_index(np.argmax(need), need.shape)
    return (f"no timing keeps every joint within its limits along this path (the time-optimal "
            f"solver finds it uncontrollable); the hardest point is s = {p.s[g]:.3g}, where "
            f"{p.robot[j]} {p.joint[j]} moves {abs(p.dq[g, j]):.4g} per unit of path")


def optimal(p: PathProblem, scale=(SAFETY, SAFETY, SAFETY)) -> OptimalResult:
    """Time-optimal ``s(t)`` from rest to rest on ``p`` within every limit (times
    ``scale``) at the gridpoints."""
    p.check_static()
    lim = p.limits(scale)
    if not (np.any(np.isfinite(lim[0])) or np.any(np.isfinite(lim[1]))
            or p.has_torque):
        raise InputError("no finite speed, acceleration or torque limit bounds this motion: "
                         "give the models max_speed / max_accel / max_torque, or a timing",
                         "time_scaling")
    sd = _topp(p, lim)
    if p.tau_v is not None and p.has_torque and np.any(p.tau_v):
        # viscous friction v sd: a static term at the first pass's speeds (the sampled
        # check catches what the second pass's slightly different speeds change)
        sd = _topp(p, lim, c_extra=p.tau_v * sd[:, None])
    tm = TimeMap(p.s, sd)
    # On a path where the S(t) law is itself optimal (a straight joint line under speed and
    # acceleration limits), the gridpoint discretisation leaves the solver a hair slower:
    # never return a time-optimal timing slower than the fit
    try:
        # speeds and accelerations alone bound the fit from below: skip it when even that
        # bound is slower (the usual case on a Cartesian path)
        kin = dataclasses.replace(p, tau_a=None, tau_b=None, tau_c=None, tau_v=None)
        f = fit(kin, scale, quick=True)
        f = fit(p, scale) if f.duration < tm.duration * (1 + 1e-3) else None
    except (InputError, InfeasibleError):
        f = None
    if f is not None and f.duration < tm.duration:
        tm = fit_timemap(p, f.timing)
    return OptimalResult(tm, binding_intervals(p, tm))


def fit_timemap(p: PathProblem, tim: Timing) -> TimeMap:
    """The S(t) law ``tim`` over ``p``'s parameter range as a :class:`TimeMap` (exact:
    S(t) has piecewise-constant acceleration), gridpoints at its switching points."""
    S = np.array([0.0, tim.profile(tim.T1)[0], tim.profile(tim.T2)[0], 1.0], dtype=float)
    S = np.atleast_1d(S).astype(float)
    sd = np.array([0.0, tim.K, tim.K, 0.0])
    keep = np.concatenate([[True], np.diff(S) > 1e-15])
    Ls = float(p.s[-1] - p.s[0])
    return TimeMap(p.s[0] + S[keep] * Ls, sd[keep] * Ls)


def binding_intervals(p: PathProblem, tm: TimeMap, max_items: int = 8) -> list:
    """Stretches of the path where the tightest constraint is within
    :data:`BINDING_TOL` of its limit, grouped by (robot, joint, kind), longest first."""
    tg = tm.time_at(p.s)
    tg[-1] = np.nextafter(tm.duration, 0.0)         # the last interval's acceleration
    _, sd, sdd = tm.evaluate(tg)
    r = p.ratios(sd, sdd)                          # (G, n, 3)
    flat = r.reshape(len(p.s), -1)
    top = flat.argmax(axis=1)
    val = flat.max(axis=1)
    bind = val >= 1.0 - BINDING_TOL - (1.0 - SAFETY)
    out = []
    k = 0
    G = len(p.s)
    while k < G:
        if not bind[k]:
            k += 1
            continue
        e = k
        while e + 1 < G and bind[e + 1] and top[e + 1] == top[k]:
            e += 1
        col, kind = divmod(int(top[k]), 3)
        Ls = p.s[-1] - p.s[0]
        out.append(Binding(p.robot[col], p.joint[col], KINDS[kind],
                           float((p.s[k] - p.s[0]) / Ls), float((p.s[e] - p.s[0]) / Ls),
                           float(tg[k]), float(tg[e]), float(val[k:e + 1].max())))
        k = e + 1
    # merge the same constraint's neighbouring stretches for the summary
    out.sort(key=lambda b: -(b.t1 - b.t0))
    return out[:max_items]


def dominant(bindings: list) -> dict | None:
    """The constraint that binds longest over a list of :class:`Binding`."""
    if not bindings:
        return None
    tot: dict = {}
    for b in bindings:
        key = (b.robot, b.joint, b.kind)
        tot[key] = tot.get(key, 0.0) + (b.t1 - b.t0)
    (robot, joint, kind), dur = max(tot.items(), key=lambda kv: kv[1])
    return {"robot": robot, "joint": joint, "kind": kind, "time": dur}


def solve(p: PathProblem, method: str, check=None):
    """:func:`fit` or :func:`optimal`, then ``check(result)`` -> the sampled peak ratio of
    each kind ``(3,)`` (1 = at the limit); while one exceeds 1, that kind's limits are
    tightened by the excess and the path solved again (at most :data:`MAX_REFINE`
    times). Returns ``(result, peaks)``."""
    if method not in METHODS:
        raise InputError(f"time_scaling must be one of {', '.join(METHODS)}, got {method!r}",
                         "time_scaling")
    scale = np.full(3, SAFETY)
    solver = fit if method == "fit" else optimal
    res = solver(p, tuple(scale))
    peaks = None if check is None else np.asarray(check(res), dtype=float)
    for _ in range(MAX_REFINE):
        if peaks is None or np.all(peaks <= 1.0):
            break
        over = peaks > 1.0
        scale = np.where(over, scale / peaks * (1.0 - 1e-3), scale)
        res = solver(p, tuple(scale))
        peaks = np.asarray(check(res), dtype=float)
    return res, peaks
