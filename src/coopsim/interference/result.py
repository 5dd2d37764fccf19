"""The result of the interference check: events, per-sample arrays, report lines."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

#: Pair categories reported separately (see the module notes), in report order.
CATEGORIES = ("robot-robot", "robot-object", "environment", "self")


@dataclass(frozen=True)
class ClearanceEvent:
    """A distance at one sample, or between two (``between``): value (m, negative =
    overlap), time (s), the pair (``()`` where it is not known)."""

    value: float
    time: float
    sample: int
    pair: tuple
    #: found between samples ``sample`` and ``sample + 1``, at the interpolated ``time``
    between: bool = False

    def to_dict(self, length_factor: float = 1.0) -> dict:
        d = {"value": _json_float(self.value / length_factor), "time": self.time,
             "sample": self.sample, "pair": list(self.pair)}
        if self.between:
            d["between_samples"] = [self.sample, self.sample + 1]
        return d

    def where(self) -> str:
        """``"t = 1.5 s"``, with ``" (between samples 1 and 2)"`` for a hit between them."""
        text = f"t = {self.time:.4g} s"
        if self.between:
            text += f" (between samples {self.sample} and {self.sample + 1})"
        return text


@dataclass(eq=False)
class InterferenceResult:
    """Result of :func:`check_interference`.

    t : ``(N,)`` sample times (s)
    min_distance : ``(N,)`` smallest distance over all checked pairs at each sample (m;
        inf if none); per sample only: a collision between samples is not in it (see
        ``between``, ``min_clearance``)
    pair : ``(N,)`` index into ``pair_names`` of the pair giving it (-1 if none)
    pair_names : list of ``(name_a, name_b)``, e.g. ``("robot1.elbow", "robot2.tool")``
    robot_names : robot names in the workcell's order
    per_robot_min : ``(n_robots, N)`` smallest distance of any pair involving that robot
        at each sample (per sample only, as ``min_distance``; see ``robot_min``)
    in_collision : ``(n_robots, N)`` bool, distance below ``clearance + margin``
    collision_links : per robot ``(N, n + 1)`` bool, links (last column: the tool) in
        collision
    link_names : per robot the ``n + 1`` link names (joint names, then ``"tool"``)
    min_clearance : the smallest distance over the plan, or None when nothing is checked:
        over the samples and the hits between samples (``between``), so a collision
        between samples is the minimum when it is closer than every sample (then the
        event has ``between=True``, its interpolated time and the pair there)
    robot_min : per robot the :class:`ClearanceEvent` of its smallest distance over the
        plan, the hits between samples where it is in collision included (None when none
        of its pairs is checked); its pair is ``()`` where the robot's pair is not known
    first_collision : the first sample in collision (its smallest pair), or None
    worst_collision : the sample of deepest penetration (smallest distance below
        ``clearance + margin``) and its pair, or None
    categories : ``{category: ClearanceEvent}`` for each of :data:`CATEGORIES` with a
        pair checked: the smallest distance of that category over the plan, its
        first sample and pair (lowest column on a tie); a hit between samples closer
        than that, of a pair of the category, replaces it
    clearance, margin : the thresholds used (m)
    continuous : whether the motion between samples was checked too
    between : ``ClearanceEvent`` (``between=True``) of each collision found between
        samples, at its interpolated time; the sample nearest to it carries the
        COLLISION bit (and ``in_collision``, ``collision_links``) of the robots involved
    n_between_evaluated : configurations between samples the halvings needed
    witness : ``(N, 2, 3)`` per sample the closest point on each body of the closest pair
        (``pair_names[pair]`` order), reference frame (m), NaN where none; their distance
        is ``|min_distance|`` (:mod:`coopsim.interference.witness`). Those of the pairs
        with a box, a cylinder or a mesh (coal's nearest points) are computed when
        ``witness`` is first read, from the configurations checked; None when the check
        was asked for none
    """

    t: np.ndarray
    min_distance: np.ndarray
    pair: np.ndarray
    pair_names: list
    robot_names: list
    per_robot_min: np.ndarray
    in_collision: np.ndarray
    collision_links: list
    link_names: list
    min_clearance: ClearanceEvent | None
    first_collision: ClearanceEvent | None
    clearance: float = 0.0
    margin: float = 0.0
    n_pairs_checked: int = 0
    notes: list = field(default_factory=list)
    worst_collision: ClearanceEvent | None = None
    categories: dict = field(default_factory=dict)
    continuous: bool = False
    between: list = field(default_factory=list)
    n_between_evaluated: int = 0
    robot_min: list | None = None
    #: ``witness`` as set, and what completes it on first read (see ``witness``)
    _witness: np.ndarray | None = field(default=None, repr=False)
    _witness_fill: object = field(default=None, repr=False)

    @property
    def witness(self) -> np.ndarray | None:
        if self._witness_fill is not None:
            fill, self._witness_fill = self._witness_fill, None
            self._witness = fill()
        return self._witness

    @witness.setter
    def witness(self, value) -> None:
        self._witness, self._witness_fill = value, None

    def witness_later(self, fill) -> None:
        """``witness`` is ``fill()`` (an ``(N, 2, 3)`` array), called on its first read."""
        self._witness, self._witness_fill = None, fill

    def __getstate__(self):
        # pickled or copied (a plan sent to or from a worker): the witness points as
        # arrays, not what computes them
        self.witness
        return dict(self.__dict__)

    @property
    def threshold(self) -> float:
        """``clearance + margin`` (m)."""
        return self.clearance + self.margin

    @property
    def collision_free(self) -> bool:
        return self.first_collision is None

    def pair_name_at(self, k: int) -> tuple | None:
        """Names of the closest pair at sample ``k`` (None when nothing was checked)."""
        i = int(self.pair[k])
        return None if i < 0 else self.pair_names[i]

    def to_dict(self, units=None) -> dict:
        """JSON-ready summary; lengths in ``units.length`` (SI metres when None)."""
        f = 1.0 if units is None else units.length_factor
        unit = "m" if units is None else units.length
        return {
            "length_unit": unit,
            "clearance": self.clearance / f,
            "margin": self.margin / f,
            "threshold": self.threshold / f,
            "collision_free": self.collision_free,
            "min_clearance": None if self.min_clearance is None else self.min_clearance.to_dict(f),
            "first_collision": (None if self.first_collision is None
                                else self.first_collision.to_dict(f)),
            "worst_collision": (None if self.worst_collision is None
                                else self.worst_collision.to_dict(f)),
            "categories": {name: ev.to_dict(f) for name, ev in self.categories.items()},
            "continuous": self.continuous,
            "between_samples": [ev.to_dict(f) for ev in self.between],
            "robot_min": [None if ev is None else ev.to_dict(f) for ev in self.robot_minima()],
            "n_between_evaluated": self.n_between_evaluated,
            "pair_names": [list(p) for p in self.pair_names],
            "robot_names": list(self.robot_names),
            "link_names": [list(n) for n in self.link_names],
            "t": self.t.tolist(),
            "min_distance": [_json_float(v / f) for v in self.min_distance],
            "pair": self.pair.tolist(),
            "per_robot_min": [[_json_float(v / f) for v in row] for row in self.per_robot_min],
            "in_collision": self.in_collision.tolist(),
            "collision_samples": [int(np.count_nonzero(c)) for c in self.in_collision],
            "collision_links": [c.tolist() for c in self.collision_links],
        }

    def summary_dict(self, units=None) -> dict:
        """The summary entries of :meth:`to_dict` (those a report keeps,
        ``planning.report.SUMMARY_KEYS``) without converting the per-sample arrays."""
        f = 1.0 if units is None else units.length_factor
        return {
            "length_unit": "m" if units is None else units.length,
            "clearance": self.clearance / f,
            "margin": self.margin / f,
            "collision_free": self.collision_free,
            "min_clearance": None if self.min_clearance is None else self.min_clearance.to_dict(f),
            "first_collision": (None if self.first_collision is None
                                else self.first_collision.to_dict(f)),
            "robot_names": list(self.robot_names),
            "link_names": [list(n) for n in self.link_names],
            "collision_samples": [int(np.count_nonzero(c)) for c in self.in_collision],
            "continuous": self.continuous,
            "between_samples": [ev.to_dict(f) for ev in self.between],
        }

    def summary_lines(self, units=None) -> list[str]:
        """Report lines, lengths in ``units.length`` (metres when None).

        The overall minimum, what counts as a collision, one line per category
        (:data:`CATEGORIES`) present, the first and the worst collision, per robot
        its smallest distance and where. The minima include the hits between samples
        (``min_clearance``, ``categories``, ``robot_min``).
        """
        f = 1.0 if units is None else units.length_factor
        u = "m" if units is None else units.length

        def length(v):
            return f"{v / f:.4g} {u}"

        if self.min_clearance is None:
            return ["interference: nothing to check"]
        mc = self.min_clearance
        lines = [f"interference: minimum clearance {length(mc.value)} at t = {mc.time:.4g} s "
                 f"between {mc.pair[0]} and {mc.pair[1]}"]
        rule = "  collision when a distance < clearance + margin = "
        if self.clearance or self.margin:
            rule += f"{length(self.clearance)} + {length(self.margin)} = "
        lines.append(rule + length(self.threshold))
        for name in CATEGORIES:
            ev = self.categories.get(name)
            if ev is not None:
                lines.append(f"  clearance {name} {length(ev.value)} at t = {ev.time:.2f} s "
                             f"({ev.pair[0]} / {ev.pair[1]})")
        if self.first_collision is None:
            lines.append("  no collision" + (", also between samples" if self.continuous
                                             else " at the samples (not checked between)"))
        else:
            fc, wc = self.first_collision, self.worst_collision
            n_bad = int(np.count_nonzero(self.in_collision.any(axis=0)))
            lines.append(f"  COLLISION first at {fc.where()}: {fc.pair[0]} / "
                         f"{fc.pair[1]}, distance {length(fc.value)}; "
                         f"{n_bad} of {len(self.t)} samples in collision")
            if wc is not None:
                lines.append(f"  COLLISION worst at {wc.where()}: {wc.pair[0]} / "
                             f"{wc.pair[1]}, distance {length(wc.value)} (penetration "
                             f"{length(self.threshold - wc.value)})")
            if self.between:
                lines.append(f"  {len(self.between)} collision(s) between samples, first "
                             f"at {self.between[0].where()}")
        for name, ev in zip(self.robot_names, self.robot_minima()):
            if ev is None:
                lines.append(f"  {name}: smallest distance inf {u}")
            else:
                lines.append(f"  {name}: smallest distance {length(ev.value)} at {ev.where()}")
        return lines

    def robot_minima(self) -> list:
        """``robot_min``, or (a result built without it) each robot's smallest distance
        at the samples, its pair not known."""
        if self.robot_min is not None:
            return list(self.robot_min)
        out = []
        for row in self.per_robot_min:
            if len(row) and np.any(np.isfinite(row)):
                k = int(np.argmin(row))
                out.append(ClearanceEvent(float(row[k]), float(self.t[k]), k, ()))
            else:
                out.append(None)
        return out


def _json_float(v):
    v = float(v)
    return v if math.isfinite(v) else None

