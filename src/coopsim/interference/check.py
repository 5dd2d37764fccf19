"""Interference check along a whole plan, batched over all samples.

What is checked at every sample (capsule geometry from
:mod:`coopsim.interference.geometry`):

* every robot against every other robot, all link (and tool) pairs;
* every robot against the carried object, except the gripper (the last link and
  the tool capsule) while the robot holds the object (``grasped``) and while it
  approaches or leaves its grasp: when the tool point is closer to the grasp point
  (origin of ``X_RP @ X_PT``) than the gripper's length (last link plus tool
  capsule), the fingers are expected to touch the object;
* every robot against the floor plane and the static obstacles, except its first
  link (it stands on the floor / its base);
* every robot against itself: pairs of non-adjacent links only, and only when the
  links between them are longer than the two radii (links joined through a
  shorter chain, e.g. across a compact wrist, touch by construction and are
  treated as adjacent).

Collision rule: ``clearance`` is the required minimum gap between surfaces and
``margin`` an extra safety allowance on top of it; a sample is in COLLISION for the
robots of a pair when that pair's distance is below ``clearance + margin``. The
status value stored is the penetration ``(clearance + margin) - distance`` (m).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from coopsim.errors import InputError
from coopsim.interference.distance import (capsule_box_distance, capsule_capsule_distance,
                                           capsule_plane_distance,
                                           segment_distance_sq_components)
from coopsim.interference.geometry import (capsule_layout, object_geometry, robot_capsules,
                                           tool_offset)
from coopsim.planning.status import Status

OBJECT = "object"
FLOOR = "floor"

#: Pair-samples per block when gathering capsule pairs (bounds the memory used).
PAIR_BLOCK = 1 << 18


@dataclass(frozen=True)
class ClearanceEvent:
    """A distance at one sample: value (m, negative = overlap), time (s), the pair."""

    value: float
    time: float
    sample: int
    pair: tuple

    def to_dict(self, length_factor: float = 1.0) -> dict:
        return {"value": _json_float(self.value / length_factor), "time": self.time,
                "sample": self.sample, "pair": list(self.pair)}


@dataclass(eq=False)
class InterferenceResult:
    """Result of :func:`check_interference`.

    t : ``(N,)`` sample times (s)
    min_distance : ``(N,)`` smallest distance over all checked pairs (m; inf if none)
    pair : ``(N,)`` index into ``pair_names`` of the pair giving it (-1 if none)
    pair_names : list of ``(name_a, name_b)``, e.g. ``("robot1.elbow", "robot2.tool")``
    robot_names : robot names in the workcell's order
    per_robot_min : ``(n_robots, N)`` smallest distance of any pair involving that robot
    in_collision : ``(n_robots, N)`` bool, distance below ``clearance + margin``
    collision_links : per robot ``(N, n + 1)`` bool, links (last column: the tool) in
        collision
    link_names : per robot the ``n + 1`` link names (joint names, then ``"tool"``)
    min_clearance : the smallest distance over the plan, or None when nothing is checked
    first_collision : the first sample in collision (its smallest pair), or None
    clearance, margin : the thresholds used (m)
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
            "collision_free": self.collision_free,
            "min_clearance": None if self.min_clearance is None else self.min_clearance.to_dict(f),
            "first_collision": (None if self.first_collision is None
                                else self.first_collision.to_dict(f)),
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

    def summary_lines(self, units=None) -> list[str]:
        """Report lines, lengths in ``units.length`` (metres when None)."""
        f = 1.0 if units is None else units.length_factor
        u = "m" if units is None else units.length
        lines = []
        if self.min_clearance is None:
            return ["interference: nothing to check"]
        mc = self.min_clearance
        lines.append(f"interference: minimum clearance {mc.value / f:.4g} {u} at t = "
                     f"{mc.time:.4g} s between {mc.pair[0]} and {mc.pair[1]}")
        lines.append(f"  required gap {self.clearance / f:.4g} {u} + margin "
                     f"{self.margin / f:.4g} {u}")
        if self.first_collision is None:
            lines.append("  no collision")
        else:
            fc = self.first_collision
            n_bad = int(np.count_nonzero(self.in_collision.any(axis=0)))
            lines.append(f"  COLLISION first at t = {fc.time:.4g} s: {fc.pair[0]} / "
                         f"{fc.pair[1]}, distance {fc.value / f:.4g} {u}; "
                         f"{n_bad} of {len(self.t)} samples in collision")
        for name, row in zip(self.robot_names, self.per_robot_min):
            lines.append(f"  {name}: smallest distance {np.min(row, initial=np.inf) / f:.4g} {u}")
        return lines


def _json_float(v):
    v = float(v)
    return v if math.isfinite(v) else None


def _check_threshold(value, name):
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise InputError(f"expected a length in metres, got {value!r}", name) from None
    if not math.isfinite(v) or v < 0:
        raise InputError(f"must be a finite length >= 0 m, got {value!r}", name)
    return v


class _Pairs:
    """Distance columns ``(N, P)`` with the names and owners of each column."""

    def __init__(self, N):
        self.N = N
        self.cols = []          # list of (N, p) arrays
        self.names = []         # per column (name_a, name_b)
        self.owners = []        # per column ((robot, link) or None, (robot, link) or None)

    def add(self, D, names, owners):
        self.cols.append(np.asarray(D, dtype=float).reshape(self.N, -1))
        self.names.extend(names)
        self.owners.extend(owners)

    def matrix(self):
        if not self.cols:
            return np.empty((self.N, 0))
        return np.concatenate(self.cols, axis=1)


def _capsule_pair_distances(At, Bt, radius, I, J):
    """Signed capsule distances ``(N, P)`` for capsule index pairs ``I, J`` ``(P,)``.

    ``At, Bt`` ``(3, N, K)`` component-major end points of all capsules.
    """
    N = At.shape[1]
    P = len(I)
    out = np.empty((N, P))
    if P == 0:
        return out
    step = max(1, PAIR_BLOCK // P)
    for lo in range(0, N, step):
        sl = slice(lo, min(lo + step, N))
        p1 = At[:, sl][:, :, I].reshape(3, -1)
        d1 = Bt[:, sl][:, :, I].reshape(3, -1) - p1
        p2 = At[:, sl][:, :, J].reshape(3, -1)
        d2 = Bt[:, sl][:, :, J].reshape(3, -1) - p2
        out[sl] = np.sqrt(segment_distance_sq_components(p1, d1, p2, d2)).reshape(-1, P)
    return out - radius[I] - radius[J]


def _self_pairs(layout):
    """Capsule index pairs of one robot checked for self collision (see module notes)."""
    L = layout.n_links
    checked = np.zeros((L, L), dtype=bool)
    for i in range(L):
        for j in range(i + 2, L):
            between = float(np.sum(layout.link_length[i + 1:j]))
            checked[i, j] = between > layout.link_radius(i) + layout.link_radius(j)
    pairs = []
    for a in range(layout.n_capsules):
        for b in range(a + 1, layout.n_capsules):
            la, lb = layout.link[a], layout.link[b]
            if checked[min(la, lb), max(la, lb)]:
                pairs.append((a, b))
    return pairs


def check_interference(plan, clearance: float = 0.0, margin: float = 0.0,
                       self_collision: bool = True) -> InterferenceResult:
    """Check a plan for interference at all its samples and mark collisions.

    Parameters
    ----------
    plan : Plan
        Uses ``plan.robots[i].frames`` ``(N, n+1, 4, 4)`` (reference frame),
        ``plan.robots[i].grasped`` ``(N,)``, ``plan.X_RP`` ``(N, 4, 4)`` and the
        workcell's models, object, floor and obstacles.
    clearance : float
        Required minimum gap between surfaces (m).
    margin : float
        Extra safety allowance added to ``clearance`` (m).
    self_collision : bool
        Also check each robot against itself.

    Returns
    -------
    InterferenceResult
        Also stored on ``plan.interference``. Samples below ``clearance + margin``
        get :attr:`Status.COLLISION` on the robots involved, with the penetration
        ``(clearance + margin) - distance`` (m) as value.

    Raises
    ------
    InputError
        Negative or non-finite ``clearance``/``margin``; frames of the wrong shape.
    """
    clearance = _check_threshold(clearance, "clearance")
    margin = _check_threshold(margin, "margin")
    thr = clearance + margin
    wc = plan.workcell
    t = np.asarray(plan.t, dtype=float)
    N = len(t)
    if len(plan.robots) != len(wc.robots):
        raise InputError(f"plan has {len(plan.robots)} robot trajectories, workcell has "
                         f"{len(wc.robots)} robots", "plan.robots")
    names = [rp.name for rp in wc.robots]
    layouts, caps = [], []
    for i, (rp, tr) in enumerate(zip(wc.robots, plan.robots)):
        model = rp.model
        frames = np.asarray(tr.frames, dtype=float)
        if frames.shape != (N, model.n + 1, 4, 4):
            raise InputError(f"expected joint frames of shape ({N}, {model.n + 1}, 4, 4), got "
                             f"shape {frames.shape}", f"plan.robots[{i}].frames")
        lay = capsule_layout(model)
        layouts.append(lay)
        caps.append(robot_capsules(model, frames, lay))

    def cname(i, c):
        return f"{names[i]}.{layouts[i].link_names[layouts[i].link[c]]}"

    def owner(i, c):
        return (i, int(layouts[i].link[c]))

    # all capsules of all robots, component-major (3, N, K)
    offsets = np.cumsum([0] + [lay.n_capsules for lay in layouts])
    K = int(offsets[-1])
    pairs = _Pairs(N)
    if K:
        A = np.concatenate([c[0] for c in caps], axis=1)
        B = np.concatenate([c[1] for c in caps], axis=1)
        At = np.ascontiguousarray(A.transpose(2, 0, 1))
        Bt = np.ascontiguousarray(B.transpose(2, 0, 1))
        radius = np.concatenate([lay.radius for lay in layouts])
        robot_of = np.concatenate([np.full(lay.n_capsules, i) for i, lay in enumerate(layouts)])
        local = np.concatenate([np.arange(lay.n_capsules) for lay in layouts])
        I, J = [], []
        for i in range(len(layouts)):
            for j in range(i + 1, len(layouts)):
                for a in range(offsets[i], offsets[i + 1]):
                    for b in range(offsets[j], offsets[j + 1]):
                        I.append(a)
                        J.append(b)
            if self_collision:
                for a, b in _self_pairs(layouts[i]):
                    I.append(offsets[i] + a)
                    J.append(offsets[i] + b)
        I, J = np.array(I, dtype=int), np.array(J, dtype=int)
        if len(I):
            pairs.add(_capsule_pair_distances(At, Bt, radius, I, J),
                      [(cname(robot_of[a], local[a]), cname(robot_of[b], local[b]))
                       for a, b in zip(I, J)],
                      [(owner(robot_of[a], local[a]), owner(robot_of[b], local[b]))
                       for a, b in zip(I, J)])

    # object
    obj = object_geometry(wc.object)
    X_RP = np.asarray(plan.X_RP, dtype=float)
    if X_RP.shape != (N, 4, 4):
        raise InputError(f"expected object poses of shape ({N}, 4, 4), got shape {X_RP.shape}",
                         "plan.X_RP")
    for i, (rp, tr) in enumerate(zip(wc.robots, plan.robots)):
        lay, (p, q) = layouts[i], caps[i]
        if not lay.n_capsules:
            continue
        if obj.kind == "box":
            D = capsule_box_distance(p, q, lay.radius, X_RP[:, None], obj.half_extents)
        else:
            op = X_RP[:, None, :3, :3] @ obj.p + X_RP[:, None, :3, 3]
            oq = X_RP[:, None, :3, :3] @ obj.q + X_RP[:, None, :3, 3]
            D = capsule_capsule_distance(p, q, lay.radius, op, oq, obj.radius)
        # gripper excluded while holding and while within its length of the grasp point
        model = rp.model
        n = model.n
        gripper = lay.link >= n - 1
        if np.any(gripper):
            X_RT = np.asarray(tr.frames)[:, n] @ model.X_tool
            p_grasp = (X_RP @ rp.X_PT)[:, :3, 3]
            reach = lay.link_length[n - 1] + tool_offset(model)
            near = np.linalg.norm(X_RT[:, :3, 3] - p_grasp, axis=-1) < reach
            skip = np.asarray(tr.grasped, dtype=bool) | near
            D[:, gripper] = np.where(skip[:, None], np.inf, D[:, gripper])
        pairs.add(D, [(cname(i, c), OBJECT) for c in range(lay.n_capsules)],
                  [(owner(i, c), None) for c in range(lay.n_capsules)])

    # floor and obstacles: not the first link
    for i in range(len(layouts)):
        lay, (p, q) = layouts[i], caps[i]
        sel = np.flatnonzero(lay.link >= 1)
        if not len(sel):
            continue
        ps, qs, rs = p[:, sel], q[:, sel], lay.radius[sel]
        if wc.floor_z is not None:
            pairs.add(capsule_plane_distance(ps, qs, rs, np.array([0.0, 0.0, 1.0]),
                                             float(wc.floor_z)),
                      [(cname(i, c), FLOOR) for c in sel], [(owner(i, c), None) for c in sel])
        for ob in wc.obstacles:
            pairs.add(capsule_box_distance(ps, qs, rs, np.asarray(ob.X_RO, dtype=float),
                                           np.asarray(ob.half_extents, dtype=float)),
                      [(cname(i, c), f"obstacle:{ob.name}") for c in sel],
                      [(owner(i, c), None) for c in sel])

    return _collect(plan, t, pairs, names, layouts, clearance, margin, thr)


def _collect(plan, t, pairs, names, layouts, clearance, margin, thr):
    """Reduce the distance columns to per-sample and per-robot results; set status bits."""
    D = pairs.matrix()
    N, P = D.shape
    # link-level pair names (a link with two capsules gives one name)
    pair_names, col_pair, index = [], np.empty(P, dtype=int), {}
    for c, nm in enumerate(pairs.names):
        if nm not in index:
            index[nm] = len(pair_names)
            pair_names.append(nm)
        col_pair[c] = index[nm]
    if P:
        best = np.argmin(D, axis=1)
        min_distance = D[np.arange(N), best]
        pair = np.where(np.isfinite(min_distance), col_pair[best], -1)
    else:
        min_distance = np.full(N, np.inf)
        pair = np.full(N, -1, dtype=int)
    hit = D < thr
    n_r = len(names)
    per_robot_min = np.full((n_r, N), np.inf)
    collision_links = [np.zeros((N, lay.n_links), dtype=bool) for lay in layouts]
    own_a = [o[0] for o in pairs.owners]
    own_b = [o[1] for o in pairs.owners]
    for i in range(n_r):
        cols = [c for c in range(P) if (own_a[c] and own_a[c][0] == i)
                or (own_b[c] and own_b[c][0] == i)]
        if cols:
            per_robot_min[i] = D[:, cols].min(axis=1)
        for link in range(layouts[i].n_links):
            lc = [c for c in cols if own_a[c] == (i, link) or own_b[c] == (i, link)]
            if lc:
                collision_links[i][:, link] = hit[:, lc].any(axis=1)
    in_collision = per_robot_min < thr
    for i in range(n_r):
        mask = in_collision[i]
        if np.any(mask):
            plan.set_status(i, Status.COLLISION, mask, value=thr - per_robot_min[i])

    def event(k):
        return ClearanceEvent(float(min_distance[k]), float(t[k]), int(k), pair_names[pair[k]])

    min_clearance = None
    if N and np.any(np.isfinite(min_distance)):
        min_clearance = event(int(np.argmin(min_distance)))
    first_collision = None
    any_hit = min_distance < thr
    if np.any(any_hit):
        first_collision = event(int(np.argmax(any_hit)))
    result = InterferenceResult(
        t=t, min_distance=min_distance, pair=pair, pair_names=pair_names, robot_names=names,
        per_robot_min=per_robot_min, in_collision=in_collision,
        collision_links=collision_links, link_names=[list(lay.link_names) for lay in layouts],
        min_clearance=min_clearance, first_collision=first_collision, clearance=clearance,
        margin=margin, n_pairs_checked=P)
    plan.interference = result
    return result
