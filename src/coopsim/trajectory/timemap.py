"""Time maps: a path parameter ``s(t)`` with piecewise-constant acceleration.

A time-optimal path parameterisation gives the path speed ``sd`` at gridpoints
``s_0 < s_1 < ... < s_G`` of a path parameter, with a constant path acceleration
``sdd_i = (sd_{i+1}^2 - sd_i^2) / (2 (s_{i+1} - s_i))`` between them (so ``sd^2`` is
linear in ``s`` on each interval). :class:`TimeMap` turns that into a function of
time: the time of each gridpoint, then ``s(t)``, ``sd(t)``, ``sdd(t)`` at any times,
batched. :class:`RetimedPath` applies a time map to a geometric path (any object with
``evaluate(u)`` returning poses, first and second derivatives with respect to ``u``),
giving the usual :class:`~coopsim.trajectory.path.PathSamples` by the chain rule:

.. math:: V = X' \\dot s, \\qquad A = X' \\ddot s + X'' \\dot s^2 .
"""

from __future__ import annotations

import numpy as np

from coopsim.errors import InputError

__all__ = ["TimeMap", "RetimedPath"]


class TimeMap:
    """``s(t)`` from gridpoints ``s`` ``(G,)`` and path speeds ``sd`` ``(G,)`` (>= 0).

    Between gridpoints the path acceleration is constant. An interval whose two
    speeds are both zero cannot be crossed in finite time: :class:`InputError`.
    Before 0 the map rests at ``s[0]``, after :attr:`duration` at ``s[-1]``.
    """

    def __init__(self, s, sd):
        s = np.asarray(s, dtype=float)
        sd = np.asarray(sd, dtype=float)
        if s.ndim != 1 or s.shape != sd.shape or len(s) < 2:
            raise InputError(f"expected matching 1-D gridpoints and speeds (at least 2), got "
                             f"shapes {s.shape} and {sd.shape}", "sd")
        if not (np.all(np.isfinite(s)) and np.all(np.isfinite(sd))):
            raise InputError("gridpoints and speeds must be finite", "sd")
        if np.any(np.diff(s) <= 0):
            raise InputError("gridpoints must increase", "s")
        sd = np.maximum(sd, 0.0)
        ds = np.diff(s)
        vsum = sd[1:] + sd[:-1]
        if np.any(vsum <= 0):
            k = int(np.argmax(vsum <= 0))
            raise InputError(f"the path speed is zero on both ends of interval {k} "
                             f"(s = {s[k]:.6g} .. {s[k + 1]:.6g}): it is never crossed", "sd")
        dt = 2.0 * ds / vsum
        self.s = s
        self.sd = sd
        self.sdd = (sd[1:] ** 2 - sd[:-1] ** 2) / (2.0 * ds)     # (G-1,)
        self.t = np.concatenate([[0.0], np.cumsum(dt)])           # (G,)
        self.duration = float(self.t[-1])

    def evaluate(self, t):
        """``(s, sd, sdd)`` at times ``t`` (any shape)."""
        t = np.asarray(t, dtype=float)
        tc = np.clip(t, 0.0, self.duration)
        i = np.clip(np.searchsorted(self.t, tc, side="right") - 1, 0, len(self.sdd) - 1)
        tau = tc - self.t[i]
        a = self.sdd[i]
        sd = np.maximum(self.sd[i] + a * tau, 0.0)
        s = np.minimum(self.s[i] + self.sd[i] * tau + 0.5 * a * tau ** 2, self.s[i + 1])
        inside = (t >= 0.0) & (t < self.duration)
        s = np.where(t >= self.duration, self.s[-1], np.where(t < 0, self.s[0], s))
        return s, np.where(inside, sd, 0.0), np.where(inside, a, 0.0)

    def time_at(self, s):
        """Time (s) at which the map reaches path parameter ``s`` (any shape)."""
        s = np.clip(np.asarray(s, dtype=float), self.s[0], self.s[-1])
        i = np.clip(np.searchsorted(self.s, s, side="right") - 1, 0, len(self.sdd) - 1)
        v0 = self.sd[i]
        v1 = np.sqrt(np.maximum(v0 ** 2 + 2.0 * self.sdd[i] * (s - self.s[i]), 0.0))
        return self.t[i] + 2.0 * (s - self.s[i]) / np.maximum(v0 + v1, 1e-300)


class RetimedPath:
    """A geometric path run along a :class:`TimeMap`.

    ``geometry.evaluate(u)`` must return an object with ``X``, ``V``, ``A`` (poses, and
    first and second derivatives with respect to the parameter ``u``, as twists) and
    ``segment``; ``u = s(t)``. Evaluating gives :class:`PathSamples` in time.
    """

    def __init__(self, geometry, timemap: TimeMap, t0: float = 0.0):
        self.geometry = geometry
        self.timemap = timemap
        self.t0 = float(t0)
        self.duration = timemap.duration

    def evaluate(self, t):
        from coopsim.trajectory.path import PathSamples

        t = np.atleast_1d(np.asarray(t, dtype=float))
        u, ud, udd = self.timemap.evaluate(t - self.t0)
        g = self.geometry.evaluate(u)
        V = g.V * ud[:, None]
        A = g.V * udd[:, None] + g.A * (ud ** 2)[:, None]
        return PathSamples(t=t, X=g.X, V=V, A=A, segment=g.segment, x=None)


class ChainedTimeMap:
    """Time maps run one after the other: map ``k`` takes the parameter from
    ``u_start[k] + maps[k].s[0]`` on (stop-mode via paths: each segment from rest to
    rest). Same interface as :class:`TimeMap`: ``evaluate(t) -> (u, ud, udd)``."""

    def __init__(self, maps, u_start):
        self.maps = list(maps)
        self.u_start = np.asarray(u_start, dtype=float)
        d = np.array([m.duration for m in self.maps])
        self.t_start = np.concatenate([[0.0], np.cumsum(d)[:-1]])
        self.duration = float(d.sum())

    def evaluate(self, t):
        t = np.asarray(t, dtype=float)
        k = np.clip(np.searchsorted(self.t_start, t, side="right") - 1, 0, len(self.maps) - 1)
        u = np.empty(t.shape)
        ud = np.zeros(t.shape)
        udd = np.zeros(t.shape)
        for j, m in enumerate(self.maps):           # a few segments: loop over them
            sel = k == j
            if np.any(sel):
                s, sd, sdd = m.evaluate(t[sel] - self.t_start[j])
                u[sel] = self.u_start[j] + s
                ud[sel] = sd
                udd[sel] = sdd
        return u, ud, udd


class TimedJointMove:
    """The straight joint-space move ``q0 -> q1`` run along a time map of its
    parameter ``s`` in [0, 1] (``q = q0 + s (q1 - q0)``); the interface of
    :class:`~coopsim.trajectory.joint.JointMove` (``duration``, ``evaluate(t)``)."""

    def __init__(self, q0, q1, timemap):
        self.q0 = np.asarray(q0, dtype=float)
        self.q1 = np.asarray(q1, dtype=float)
        self.dq = self.q1 - self.q0
        self.timemap = timemap
        self.duration = timemap.duration

    def evaluate(self, t):
        s, sd, sdd = self.timemap.evaluate(np.atleast_1d(np.asarray(t, dtype=float)))
        return (self.q0 + s[:, None] * self.dq, sd[:, None] * self.dq,
                sdd[:, None] * self.dq)
