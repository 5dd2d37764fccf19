"""Dynamics of a whole plan: object load, its sharing, each robot's joint torques.

:func:`evaluate_dynamics` is the one entry point the planner, the CLI and the
reports use. It fills ``plan.robots[i].tau``, sets :attr:`Status.TORQUE_LIMIT` bits
and stores a :class:`DynamicsResult` on ``plan.dynamics``.
"""

from __future__ import annotations

import threading
from dataclasses import dataclass

import numpy as np

import ctypes

from coopsim import _native
from coopsim.dynamics.load import (GraspMaps, LoadShare, _object_wrench, _vec, derive_share,
                                   object_wrench, share_block)
from coopsim.dynamics.rnea import BlockDynamics, torque_stats
from coopsim.errors import InputError
from coopsim.units import SI, Units

__all__ = ["evaluate_dynamics", "DynamicsResult", "DynamicsRun", "JointPeak", "object_wrench"]

#: Samples per block of :func:`evaluate_dynamics`: the whole stage (object load, its
#: sharing, RNEA, drive terms, torque limits) runs block by block, its working arrays
#: stay in cache, and the results are written into arrays allocated once for the plan.
BLOCK = 4096


@dataclass(frozen=True)
class JointPeak:
    """Peak torque of one joint over a plan.

    peak : largest ``|tau|`` (N m or N); time : when it occurs (s); limit : the
    model's ``tau_max`` (``inf`` when not given); ratio : ``peak / limit``.
    """

    robot: str
    joint: str
    peak: float
    time: float
    limit: float

    @property
    def ratio(self) -> float:
        return self.peak / self.limit if np.isfinite(self.limit) else 0.0

    def to_dict(self) -> dict:
        return {"robot": self.robot, "joint": self.joint, "peak": self.peak,
                "time": self.time, "limit": self.limit if np.isfinite(self.limit) else None,
                "ratio": self.ratio if np.isfinite(self.limit) else None}


@dataclass(eq=False)
class DynamicsResult:
    """The dynamics of a plan (SI units).

    t : (N,) time (s)
    object_wrench : (N, 6) wrench ``[f; n]`` the grasps must apply to the object
        (R, moment about the object-frame origin), zero where nobody holds it
    load : :class:`LoadShare` of the grasping robots (``wrench_R`` is what each tool
        applies on the object)
    tau : per robot ``(N, n)`` joint torques, the arm's own dynamics plus its share
    robot_names, joint_names : names, in the workcell's order
    peaks : per robot a list of :class:`JointPeak`, one per joint
    limit_samples : per robot the number of samples over a torque limit
    wrench_peaks : ``(peak_force, peak_moment, peak_grasp_force per robot)``, the
        largest ``|f|`` and ``|n|`` of ``object_wrench`` and ``|f|`` of each robot's
        share, as :meth:`to_dict` reports them (found by :func:`evaluate_dynamics` block
        by block); None: :meth:`to_dict` computes them from the arrays
    """

    t: np.ndarray
    object_wrench: np.ndarray
    load: LoadShare
    tau: list
    robot_names: list
    joint_names: list
    peaks: list
    limit_samples: list
    wrench_peaks: tuple | None = None

    def to_dict(self) -> dict:
        """JSON-ready summary (no per-sample arrays)."""
        if self.wrench_peaks is not None:
            f, n, grasp = self.wrench_peaks
        else:
            W = self.object_wrench
            f = float(np.linalg.norm(W[:, :3], axis=1).max(initial=0.0))
            n = float(np.linalg.norm(W[:, 3:], axis=1).max(initial=0.0))
            grasp = [float(np.linalg.norm(self.load.wrench_R[:, i, :3],
                                          axis=1).max(initial=0.0))
                     for i in range(len(self.robot_names))]
        return {
            "object": {"peak_force": float(f), "peak_moment": float(n)},
            "robots": [
                {"name": name,
                 "peak_grasp_force": float(grasp[i]),
                 "torque_limit_samples": int(self.limit_samples[i]),
                 "joints": [p.to_dict() for p in self.peaks[i]]}
                for i, name in enumerate(self.robot_names)],
        }

    def summary_lines(self, units: Units | None = None) -> list[str]:
        """A few report lines; times in ``units.time``, torques in N m (N for sliders)."""
        units = units or SI
        tf = units.time_factor
        d = self.to_dict()
        lines = [f"dynamics: object needs up to {d['object']['peak_force']:.3g} N and "
                 f"{d['object']['peak_moment']:.3g} N m from the grasps"]
        for i, rd in enumerate(d["robots"]):
            parts = []
            for p in self.peaks[i]:
                lim = "" if not np.isfinite(p.limit) else f"/{p.limit:.3g} ({p.ratio:.0%})"
                parts.append(f"{p.joint} {p.peak:.3g}{lim} @ {p.time / tf:.3g} {units.time}")
            line = (f"  {rd['name']}: grasp force up to {rd['peak_grasp_force']:.3g} N; "
                    f"peak |tau| N m: " + ", ".join(parts))
            if rd["torque_limit_samples"]:
                line += f"; OVER LIMIT at {rd['torque_limit_samples']} samples"
            lines.append(line)
        return lines


class _FromShares:
    """A plan's load arrays left out, derived from its shares block by block when first
    read (:func:`~coopsim.dynamics.load.derive_share`); a plain object, so that a
    result pickles (a closure would not)."""

    def __init__(self, X_RP, W, wR, maps):
        self.X_RP, self.W, self.wR, self.maps = X_RP, W, wR, maps

    def __call__(self, name):
        X, W, wR, maps = self.X_RP, self.W, self.wR, self.maps
        N = len(wR)
        first = derive_share(name, X[:0, :3, :3], W[:0], wR[:0], maps)
        out = np.empty((N,) + first.shape[1:])
        for lo in range(0, N, BLOCK):
            hi = min(N, lo + BLOCK)
            out[lo:hi] = derive_share(name, X[lo:hi, :3, :3], W[lo:hi], wR[lo:hi], maps)
        return out


def _check_weights(weights, N, k):
    """None (all 1), or the weights as a ``(k,)`` or ``(N, k)`` float array."""
    if weights is None:
        return None
    w = np.asarray(weights, dtype=float)
    if w.shape not in ((k,), (N, k)) or not np.all(np.isfinite(w)) or np.any(w < 0):
        raise InputError(f"expected {k} non-negative finite weights (shape ({k},) or "
                         f"({N}, {k})), got shape {w.shape}", "weights")
    return w


def _block_sets(grasped, wts, lo, hi, maps):
    """The grasp sets of samples ``lo:hi``: ``(which (B,) int64, S_tab (S, 6k, 6))``, each
    sample's load-sharing map in ``S_tab`` or -1 where nobody holds the object. The runs
    of equal rows (a grasp held over a phase) are found first, then their distinct rows
    (in ``np.unique``'s order); each row's map is computed once per plan
    (:class:`GraspMaps`). Equal weights (``wts`` None): the runs from where each robot's
    grasp flag changes, the rows of 0 and 1 (:func:`_flag_sets`, the same result)."""
    if wts is None and grasped:
        return _flag_sets(grasped, lo, hi, maps)
    return _weight_sets(grasped, wts, lo, hi, maps)


def _flag_sets(grasped, lo, hi, maps):
    """:func:`_block_sets` with equal weights: a row is each robot's grasp flag (0 / 1).
    The runs start where a flag changes (found per robot, a few small arrays instead of
    the ``(B, k)`` rows compared); their rows are ordered as ``np.unique`` orders them
    (lexicographically, 0 before 1)."""
    B = hi - lo
    cuts = [np.flatnonzero(g[lo + 1:hi] != g[lo:hi - 1]) for g in grasped]
    cuts = [c for c in cuts if len(c)]
    if not cuts:
        starts = [0]
    else:
        # sorted and distinct (np.unique, the same, loads numpy.ma on first use: 28 ms)
        starts = [0] + [c + 1 for c in sorted({c for part in cuts for c in part.tolist()})]
    keys = [tuple(bool(g[lo + s_]) for g in grasped) for s_ in starts]
    distinct = sorted(set(keys))
    index = {key: j for j, key in enumerate(distinct)}
    rows = np.array(distinct, dtype=float)
    run_row = [index[key] if any(key) else -1 for key in keys]
    if len(starts) == 1:
        which = np.full(B, run_row[0], dtype=np.int64)
    else:
        lengths = np.diff(np.append(starts, B))
        which = np.repeat(np.array(run_row, dtype=np.int64), lengths)
    return which, maps.table(rows)


def _weight_sets(grasped, wts, lo, hi, maps):
    """:func:`_block_sets` of any weights (rows compared as a whole)."""
    B, k = hi - lo, len(grasped)
    g = np.empty((B, k), dtype=bool)
    for i, gi in enumerate(grasped):
        g[:, i] = gi[lo:hi]
    if wts is None:
        gw = g.astype(float)
    else:
        gw = np.where(g, wts if wts.ndim == 1 else wts[lo:hi], 0.0)
    change = np.flatnonzero(np.any(gw[1:] != gw[:-1], axis=1)) + 1
    if not len(change):                                  # one grasp set over the block
        rows, run_row = gw[:1], np.zeros(1, dtype=np.int64)
        lengths = np.array([B])
    else:
        starts = np.concatenate(([0], change))
        rows, run_row = np.unique(gw[starts], axis=0, return_inverse=True)
        run_row = run_row.reshape(-1).astype(np.int64)
        lengths = np.diff(np.append(starts, B))
    held = rows.any(axis=1)
    run_row = np.where(held[run_row], run_row, -1)
    which = run_row.repeat(lengths) if len(run_row) > 1 else np.full(B, run_row[0])
    return np.ascontiguousarray(which, dtype=np.int64), maps.table(rows)


_I64, _I32, _P = ctypes.c_int64, ctypes.c_int32, _native.PTR
#: B, k, X_RP, V_RP, A_RP, object (13), gravity, S_tab, which, p_P, R_PT, R_BR, then the
#: outputs W, wrench_R, wrench_T, residual, grasp_points, f_tool and its rows per robot
#: (see _native/load_share.c)
_LOAD_SIGNATURE = [_I64, _I32] + [_P] * 16 + [_I64]


def _load_kernel():
    """The compiled object load and load sharing of a block (``_native/load_share.c``),
    or None: not built, switched off (``COOPSIM_NATIVE=0``) or an older library."""
    try:
        return _native.kernel("coopsim_object_load", _LOAD_SIGNATURE)
    except AttributeError:
        return None


#: B, m, w (B, m, 6), sq (m, 2) (see _native/wrench_peaks.c)
_PEAKS_SIGNATURE = [_I64, _I32, _P, _P]


def _peaks_kernel():
    """``coopsim_wrench_peaks`` (``_native/wrench_peaks.c``), or None (not built, off)."""
    try:
        return _native.kernel("coopsim_wrench_peaks", _PEAKS_SIGNATURE)
    except AttributeError:
        return None


class _WrenchPeaks:
    """The running peaks of :attr:`DynamicsResult.wrench_peaks`, block by block while the
    block's wrenches are in cache: ``|f|`` and ``|n|`` of the object wrench, ``|f|`` of
    each share. The compiled kernel keeps the largest squared norms (numpy's sums, the
    same order) and takes their square root at the end, numpy the largest norms of each
    block (``np.linalg.norm(...).max()``, as :meth:`DynamicsResult.to_dict` computes them
    over the plan): the same values."""

    def __init__(self, k):
        self.k = k
        self.fn = _peaks_kernel()
        self.sq_W = np.zeros((1, 2))
        self.sq_R = np.zeros((max(k, 1), 2))
        self.peak = [0.0, 0.0] + [0.0] * k

    def add(self, Wb, wRb):
        """Fold the block's ``Wb`` ``(B, 6)`` and ``wRb`` ``(B, k, 6)`` (C order) in."""
        B = len(Wb)
        if self.fn is not None:
            self.fn(B, 1, _native.ptr(Wb), _native.ptr(self.sq_W))
            if self.k:
                self.fn(B, self.k, _native.ptr(wRb), _native.ptr(self.sq_R))
            return
        p = self.peak                # np.maximum: a NaN sticks, as in one max over all
        p[0] = float(np.maximum(p[0], np.linalg.norm(Wb[:, :3], axis=1).max(initial=0.0)))
        p[1] = float(np.maximum(p[1], np.linalg.norm(Wb[:, 3:], axis=1).max(initial=0.0)))
        for i in range(self.k):
            p[2 + i] = float(np.maximum(
                p[2 + i], np.linalg.norm(wRb[:, i, :3], axis=1).max(initial=0.0)))

    def fold(self, other: "_WrenchPeaks") -> None:
        """Fold the peaks ``other`` found (other blocks) into these."""
        np.maximum(self.sq_W, other.sq_W, out=self.sq_W)
        np.maximum(self.sq_R, other.sq_R, out=self.sq_R)
        self.peak = [float(np.maximum(a, b)) for a, b in zip(self.peak, other.peak)]

    def result(self):
        if self.fn is not None:
            p = [float(np.sqrt(self.sq_W[0, 0])), float(np.sqrt(self.sq_W[0, 1]))] + \
                [float(np.sqrt(self.sq_R[i, 0])) for i in range(self.k)]
        else:
            p = self.peak
        return p[0], p[1], p[2:]


def _f64(a):
    return np.ascontiguousarray(a, dtype=np.float64)


def _bad_sample(name, a, lo):
    """InputError naming the first sample of the block ``a`` (samples from ``lo``) with a
    non-finite value."""
    a = np.asarray(a, dtype=float).reshape(len(a), -1)
    bad = np.flatnonzero(~np.all(np.isfinite(a), axis=1))
    if len(bad):
        raise InputError(f"non-finite value at sample {lo + int(bad[0])}", name)


def evaluate_dynamics(plan, weights=None, progress=None) -> DynamicsResult:
    """Object load, load sharing and every robot's joint torques over ``plan``.

    The object's required wrench (:func:`object_wrench`, from ``plan.X_RP``,
    ``plan.V_RP``, ``plan.A_RP``, the workcell's object and gravity) is shared at
    each sample among the robots that hold it (``plan.robots[i].grasped``) as
    :func:`~coopsim.dynamics.load.share_load` does (no internal force; the map of each
    grasp set computed once); where nobody holds it the object load is zero. Each
    robot's torques are :func:`~coopsim.dynamics.rnea.inverse_dynamics` with gravity in
    its base frame and minus its grasp wrench at the tool, including the model's drive
    terms (friction, rotor inertia) when it has them.

    The plan runs in blocks of :data:`BLOCK` samples, each block end to end (object
    load, sharing, RNEA with drive terms, torque limits), written into the result arrays
    allocated once: no other array of the plan's length is made. The object load and
    its sharing run in one compiled call per block (``_native/load_share.c``) and the
    RNEA in one per robot per block (``_native/rnea.c``); with ``COOPSIM_NATIVE=0`` or
    without the compiled kernels their numpy twins give the same values.

    Side effects: sets ``plan.robots[i].tau``, ORs :attr:`Status.TORQUE_LIMIT` where
    ``|tau| > tau_max`` (worst value ``|tau| / tau_max``) and sets ``plan.dynamics``.

    Parameters
    ----------
    plan : Plan
    weights : (k,) or (N, k) array, optional
        Share weights per robot (default equal); a robot not grasping gets 0.
    progress : callable, optional
        ``progress(done, total)`` after each block: samples done, samples in all.

    Returns
    -------
    DynamicsResult
    """
    run = DynamicsRun(plan, weights)
    run.work(progress)
    return run.finish()


def _fold_peaks(peak, peak_at, other, other_at) -> None:
    """Fold the joints' peaks ``other`` (at samples ``other_at``) into ``peak``,
    ``peak_at`` in place: the larger value, the earlier sample of equal ones (-1: none)."""
    up = (other > peak) | ((other == peak) & (other_at < peak_at))
    peak[up], peak_at[up] = other[up], other_at[up]


class _Share:
    """One worker's running results of :class:`DynamicsRun`: its buffers, the joints'
    peaks and the samples over the limit of the blocks it did, the wrench peaks."""

    def __init__(self, run):
        k = len(run.robots)
        self.f_tool = np.empty((k, min(run.N, BLOCK), 6))
        self.worst = np.empty(min(run.N, BLOCK))
        self.peak = [np.full(rp.model.n, -1.0) for _, rp in run.robots]
        self.peak_at = [np.zeros(rp.model.n, dtype=np.int64) for _, rp in run.robots]
        self.over = [[] for _ in run.robots]                 # (samples, worst) over the limit
        self.wpeaks = _WrenchPeaks(k)


class DynamicsRun:
    """:func:`evaluate_dynamics` in three steps, so that several threads can share its
    blocks: the constructor checks the inputs and allocates the results, :meth:`work`
    evaluates blocks until none is left (called on any number of threads at once: each
    takes the next block not taken yet), :meth:`finish` folds what the workers found
    and stores the result on the plan. Every block is computed as on one thread and
    written into its own samples; the peaks fold to the largest value, the first sample
    on a tie; an error is the one of the first block that has one, as on one thread."""

    def __init__(self, plan, weights=None):
        self.plan = plan
        wc = plan.workcell
        obj = wc.object
        N = self.N = plan.n_samples
        k = len(plan.robots)
        self.wts = wts = _check_weights(weights, N, k)
        mass = float(obj.mass)
        if not np.isfinite(mass) or mass < 0:
            raise InputError(f"must be a non-negative number, got {mass}", "object.mass")
        com = _vec(obj.com, (3,), "object.com").reshape(3)
        inertia = _vec(obj.inertia, (3, 3), "object.inertia").reshape(3, 3)
        self.g_R = g_R = _vec(wc.gravity, (3,), "gravity").reshape(3)
        self.robots = robots = list(zip(plan.robots, wc.robots[:k]))
        # equal weights: the maps of each grasp set kept between plans (GraspMaps.shared)
        self.maps = (GraspMaps if wts is not None else GraspMaps.shared)(
            [rp.X_PT for _, rp in robots])
        self.R_BR = R_BR = np.ascontiguousarray(np.stack(
            [np.asarray(rp.X_RB, dtype=float)[:3, :3].T for _, rp in robots])
            if k else np.zeros((0, 3, 3)))
        self.dyn = [BlockDynamics(rp.model, R_BR[i] @ g_R) for i, (_, rp) in enumerate(robots)]
        self.grasped = [np.asarray(rt.grasped, dtype=bool).reshape(N) for rt, _ in robots]
        for i, (rt, rp) in enumerate(robots):
            for name in ("q", "qd", "qdd"):
                a = getattr(rt, name)
                if np.shape(a) != (N, rp.model.n):
                    raise InputError(f"expected shape ({N}, {rp.model.n}) joint vectors, got "
                                     f"shape {np.shape(a)}", f"robots[{i}].{name}")
        self.X_RP, self.V_RP, self.A_RP = (np.asarray(a, dtype=float)
                                           for a in (plan.X_RP, plan.V_RP, plan.A_RP))
        self.mass, self.com, self.inertia = mass, com, inertia
        # the results, allocated once: the object wrench, the shares in R, the torques
        # (the load's other arrays follow from the shares when read, see derive_share)
        self.W = np.empty((N, 6))
        self.wR = np.empty((N, k, 6))
        self.taus = [np.empty((N, rp.model.n)) for _, rp in robots]
        self.tau_max = [np.ascontiguousarray(rp.model.tau_max, dtype=float) for _, rp in robots]
        self.limited = [bool(np.any(np.isfinite(tm))) for tm in self.tau_max]  # else ratio 0
        self.objv = np.concatenate(([mass], com, inertia.ravel()))
        self.kern = _load_kernel() if 1 <= k <= 64 else None       # LOAD_MAX_GRASPS
        self._lock = threading.Lock()
        self._next = 0                     # the first sample of the next block to take
        self._errors = []                  # (block start, exception)
        self._shares = []

    def _take(self):
        with self._lock:
            lo = self._next
            if lo >= self.N or (self._errors and lo > min(e[0] for e in self._errors)):
                return None
            self._next = lo + BLOCK
            return lo

    def work(self, progress=None) -> None:
        """Evaluate blocks until none is left (``progress(done, total)`` after each of
        this thread's blocks: the end of that block, the plan's samples)."""
        sh = _Share(self)
        with self._lock:
            self._shares.append(sh)
        while (lo := self._take()) is not None:
            try:
                self._block(sh, lo)
            except Exception as exc:         # the first block's error is raised in finish
                with self._lock:
                    self._errors.append((lo, exc))
                return
            if progress is not None:
                progress(min(self.N, lo + BLOCK), self.N)

    def _block(self, sh, lo) -> None:
        N, robots, maps, P = self.N, self.robots, self.maps, _native.ptr
        k = len(robots)
        W, wR, f_tool = self.W, self.wR, sh.f_tool
        hi = min(N, lo + BLOCK)
        B = hi - lo
        which, S_tab = _block_sets(self.grasped, self.wts, lo, hi, maps)
        out = (W[lo:hi], wR[lo:hi], None, None, None, f_tool[:, :B])
        Xb, Vb, Ab = _f64(self.X_RP[lo:hi]), _f64(self.V_RP[lo:hi]), _f64(self.A_RP[lo:hi])
        if self.kern is not None:
            S_c = _f64(S_tab)
            err = self.kern(B, k, P(Xb), P(Vb), P(Ab), P(self.objv), P(self.g_R), P(S_c),
                            P(which), P(maps.p_P), P(maps.R_PT), P(self.R_BR), P(out[0]),
                            P(out[1]), None, None, None, P(f_tool), f_tool.shape[1])
            if err:
                raise RuntimeError(f"coopsim native load kernel failed (code {err})")
        elif k:
            Rb = Xb[:, :3, :3]
            with np.errstate(invalid="ignore", over="ignore"):   # non-finite: see below
                share_block(_object_wrench(self.mass, self.com, self.inertia, Rb, Vb, Ab,
                                           self.g_R), Rb, S_tab, which, maps, self.R_BR, out)
        else:
            W[lo:hi] = 0.0
        if not np.all(np.isfinite(W[lo:hi])):
            _bad_sample("X_RP", Xb[:, :3, :3], lo)
            _bad_sample("V_RP", Vb, lo)
            _bad_sample("A_RP", Ab, lo)
        sh.wpeaks.add(W[lo:hi], wR[lo:hi])
        worst = sh.worst
        for i, (rt, rp) in enumerate(robots):
            n = rp.model.n
            tb = self.taus[i][lo:hi]
            if not n:
                continue
            qs = (rt.q[lo:hi], rt.qd[lo:hi], rt.qdd[lo:hi])
            pk, at = np.full(n, -1.0), np.zeros(n, dtype=np.int64)
            try:
                self.dyn[i](*qs, f_tool[i, :B], out=tb)
                # |tau| / tau_max per sample, and each joint's peak in the block
                n_bad = torque_stats(tb, self.tau_max[i], worst, pk, at, lo)
            except InputError:                  # the numpy kernels check their inputs
                n_bad = 1
            _fold_peaks(sh.peak[i], sh.peak_at[i], pk, at)
            if n_bad:
                for name, a in zip(("q", "qd", "qdd"), qs):
                    _bad_sample(f"robots[{i}].{name}", a, lo)
                raise InputError(f"non-finite torque in samples {lo}..{hi - 1}",
                                 f"robots[{i}].tau")
            if self.limited[i]:
                bad = np.flatnonzero(worst[:B] > 1.0)
                if len(bad):
                    sh.over[i].append((bad + lo, worst[bad]))

    def finish(self) -> DynamicsResult:
        """Fold the workers' results (after every :meth:`work` call ended), set the
        torques, the TORQUE_LIMIT bits and ``plan.dynamics``; returns the result."""
        from coopsim.status import Status

        if not self._shares or (self._next < self.N and not self._errors):
            self.work()                          # blocks no worker took
        if self._errors:
            raise min(self._errors, key=lambda e: e[0])[1]
        plan, N, robots = self.plan, self.N, self.robots
        shares = self._shares
        wpeaks = shares[0].wpeaks
        for sh in shares[1:]:
            wpeaks.fold(sh.wpeaks)
        load = LoadShare(wrench_R=self.wR, derive=_FromShares(self.X_RP, self.W, self.wR,
                                                              self.maps))
        t = np.asarray(plan.t)
        peaks, counts = [], []
        for i, (rt, rp) in enumerate(robots):
            m = rp.model
            # the largest of each joint, the first sample of equal ones (as one thread)
            peak, peak_at = shares[0].peak[i].copy(), shares[0].peak_at[i].copy()
            for sh in shares[1:]:
                _fold_peaks(peak, peak_at, sh.peak[i], sh.peak_at[i])
            rt.tau = self.taus[i]
            over = [o for sh in shares for o in sh.over[i]]
            n_over = sum(len(s_) for s_, _ in over)
            if n_over:
                mask = np.zeros(N, dtype=bool)
                value = np.zeros(N)
                for s_, v in over:
                    mask[s_] = True
                    value[s_] = v
                plan.set_status(i, Status.TORQUE_LIMIT, mask, value=value)
            counts.append(n_over)
            peaks.append([JointPeak(rt.name, m.joint_names[j],
                                    float(peak[j]) if N else 0.0,
                                    float(t[peak_at[j]]) if N else 0.0,
                                    float(m.tau_max[j])) for j in range(m.n)])
        result = DynamicsResult(t=t, object_wrench=self.W, load=load, tau=self.taus,
                                robot_names=[r.name for r in plan.robots],
                                joint_names=[list(rp.model.joint_names) for _, rp in robots],
                                peaks=peaks, limit_samples=counts,
                                wrench_peaks=wpeaks.result())
        plan.dynamics = result
        return result
