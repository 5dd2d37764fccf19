"""Interference check along a whole plan, batched over all samples.

What is checked at every sample (geometry from :mod:`coopsim.interference.geometry`:
links and tools as capsules, the base pedestal, the object as a box or an exact
cylinder, obstacles as boxes, the floor as a plane):

* every robot against every other robot, all link (and tool, and pedestal) pairs;
* every robot against the carried object, except the gripper (the last link and
  the tool capsule) while the robot holds the object (``grasped``) and while it
  approaches or leaves its grasp: when the tool point is closer to the grasp point
  (origin of ``X_RP @ X_PT``) than the gripper's length (last link plus tool
  capsule), the fingers are expected to touch the object;
* every robot against the static obstacles, all its links from the first (waist)
  on and its pedestal; against the floor plane all links but the first and the
  pedestal (they stand on it);
* the carried object against the floor and every obstacle. While the object rests
  at its start or its end pose (its pose equal to the plan's first or last one)
  those pairs count only when they penetrate (distance < 0): that is the object on
  its table or fixture before it is picked up and after it is put down. A hit of
  the object counts for every robot (they all carry it);
* every robot against itself: pairs of non-adjacent links only, and only when the
  links between them are longer than the two radii; links joined through a shorter
  chain (a compact wrist) touch at the joint by construction, and the far part of
  the outer one is checked instead (folded wrists, see the geometry module).

Distances are exact signed distances (negative: minus the penetration depth, the
shortest translation that separates the two bodies): capsule pairs and capsule -
plane in closed form, capsule - box by the separating axis theorem when they
overlap (:func:`~coopsim.interference.distance.segment_aabb_depth`), the object's
solids by :mod:`coopsim.interference.solids`.

Collision rule: ``clearance`` is the required minimum gap between surfaces and
``margin`` an extra safety allowance on top of it; a sample is in COLLISION for the
robots of a pair when that pair's distance is below ``clearance + margin``. The
status value stored is the penetration ``(clearance + margin) - distance`` (m).

How it is computed
------------------
The pair columns (which capsule against which capsule, box or plane) are listed
once per plan. The samples are then processed in blocks of :data:`SAMPLE_BLOCK`
(fewer when there are many pairs, see :data:`PAIR_BLOCK`): the capsule end points
of a block are gathered once into component-major ``(3, samples x capsules)``
arrays and each kind of pair is evaluated for the whole block in one vectorised
call, in this order: floor (all pairs, exact), self pairs (all, exact), the
carried object when it is a cylinder, robot against robot, the object when it is
a box, obstacles, then the object against the floor and each obstacle. Only the
block's reductions are kept, so the memory used does not grow with the plan beyond
the result arrays.

Bound-first culling: before the exact distance of a pair is computed at a sample,
a cheap lower bound ``lb`` of it is formed: for robot pairs the distance between
the two robots' bounding spheres, then for each capsule pair the distance between
the capsules' bounding spheres (midpoint, half length plus radius); for a box the
distance from the capsule segment's bounding box (in the box frame) to the box,
minus the radius; for the cylinder object the same bounds with the capsule that
encloses it. The exact distance is computed unless

    lb > (smallest exact distance found so far for each robot of the pair) and
    lb > (smallest exact distance found so far in the pair's category over the plan) and
    lb >= clearance + margin

(with a :data:`CULL_SLACK` allowance for rounding). A pair skipped that way is
farther than a distance already found for each of its robots and in its category,
and is not in collision, so it can change none of the outputs: ``min_distance``,
``pair`` (ties go to the lowest column, as in a dense argmin), ``per_robot_min``,
``in_collision``, ``collision_links`` and the per-category minima ``categories``
are exactly those of evaluating every pair at every sample (the tests compare with
such a dense reference). Only the distances of skipped pairs are never known; the
result does not hold them.

Categories (:data:`CATEGORIES`): ``"robot-robot"`` links of two different robots,
``"robot-object"`` a robot against the carried object, ``"environment"`` the floor
and the obstacles (against robots or the object), ``"self"`` two links of one robot. So that the category term
culls from the first block on, each culled kind is evaluated in two passes: first
the entries the other terms (and the running category minimum) keep, plus the entry
of smallest bound; then the remaining entries whose bound is not above the category
minimum those gave.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from coopsim.errors import InputError
from coopsim.interference.continuous import (lever_arms, link_motion, object_motion,
                                             refine)
from coopsim.interference.distance import (point_aabb_distance, points_to_box_frame_components,
                                           segment_aabb_distance,
                                           segment_aabb_distance_components,
                                           segment_distance_sq_components)
from coopsim.interference.solids import (box_box_distance, box_plane_distance,
                                         capsule_cylinder_penetration, capsule_shape_distance,
                                         coal_shape, cylinder_plane_distance,
                                         segment_cylinder_distance, signed_distance_coal)
from coopsim.interference.geometry import (capsule_layout, object_geometry, pedestal_length,
                                           robot_capsules, tool_offset)
from coopsim.planning.status import Status

OBJECT = "object"
FLOOR = "floor"

#: Samples per block: the check works through the plan this many samples at a time, so
#: its intermediates stay bounded (a few MiB) whatever the plan's length.
SAMPLE_BLOCK = 4096

#: Pair-samples per block at most: with many pairs (many robots) a block has fewer
#: samples, ``min(SAMPLE_BLOCK, PAIR_BLOCK // pairs)``, counting the pairs a block holds
#: densely (all but the robot-robot capsule pairs, plus one bound per pair of robots);
#: the robot-robot capsule pairs left after the bounds run in chunks of this many.
PAIR_BLOCK = 1 << 18

#: Samples per block at least (unless SAMPLE_BLOCK is smaller): a block costs a few
#: numpy calls per robot whatever its length, so blocks that shrank with the number of
#: pairs would make that overhead grow with the square of the robots.
MIN_BLOCK = 512

#: A pair is skipped only when its lower bound exceeds what it is compared with by more
#: than this (m): far above the rounding of the bounds and of the exact kernels.
CULL_SLACK = 1e-9

#: Pair categories reported separately (see the module notes), in report order.
CATEGORIES = ("robot-robot", "robot-object", "environment", "self")

# category index of each kind of pair group
_KIND_CATEGORY = {"robots": 0, "object": 1, "plane": 2, "box": 2, "self": 3, "objenv": 2}


@dataclass(frozen=True)
class ClearanceEvent:
    """A distance at one sample: value (m, negative = overlap), time (s), the pair."""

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
    worst_collision : the sample of deepest penetration (smallest distance below
        ``clearance + margin``) and its pair, or None
    categories : ``{category: ClearanceEvent}`` for each of :data:`CATEGORIES` with a
        pair checked: the smallest distance of that category over the plan, its
        first sample and pair (lowest column on a tie)
    clearance, margin : the thresholds used (m)
    continuous : whether the motion between samples was checked too
    between : ``ClearanceEvent`` (``between=True``) of each collision found between
        samples, at its interpolated time; the sample nearest to it carries the
        COLLISION bit (and ``in_collision``, ``collision_links``) of the robots involved
    n_between_evaluated : configurations evaluated between samples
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

    def summary_lines(self, units=None) -> list[str]:
        """Report lines, lengths in ``units.length`` (metres when None).

        The overall minimum, what counts as a collision, one line per category
        (:data:`CATEGORIES`) present, the first and the worst collision, per robot
        its smallest distance.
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


def _self_pairs(layout):
    """Capsule index pairs of one robot checked for self collision (see module notes)."""
    L = layout.n_links
    checked = np.zeros((L, L), dtype=bool)
    for i in range(L):
        for j in range(i + 2, L):
            between = float(np.sum(layout.link_length[i + 1:j]))
            checked[i, j] = between > layout.link_radius(i) + layout.link_radius(j)
    kind = layout.kind
    own = [c for c in range(layout.n_capsules) if kind[c] not in ("far", "base")]
    pairs = []
    for x, a in enumerate(own):
        for b in own[x + 1:]:
            la, lb = layout.link[a], layout.link[b]
            if checked[min(la, lb), max(la, lb)]:
                pairs.append((a, b))
    # the far parts of folded-wrist links against their partner link
    for f in np.flatnonzero(layout.self_only):
        for a in own:
            if layout.link[a] == layout.partner[f]:
                pairs.append((min(a, f), max(a, f)))
    # the pedestal against links j >= 1 farther along the chain than the two radii
    for b in np.flatnonzero([k == "base" for k in kind]):
        for a in own:
            j = layout.link[a]
            if j >= 1 and (float(np.sum(layout.link_length[:j]))
                           > layout.radius[b] + layout.link_radius(j)):
                pairs.append((min(a, b), max(a, b)))
    return sorted(pairs)


# --- the pair table: what is checked, built once per plan ----------------------------

@dataclass
class _Group:
    """Pair columns of one kind, in ascending column order.

    ``caps`` (and ``other``) are capsule indices; ``cols`` the columns; ``owners``
    per robot the local indices of the columns that robot takes part in.
    """

    kind: str                       # "plane", "self", "robots", "object", "box"
    caps: np.ndarray
    cols: np.ndarray
    other: np.ndarray | None = None
    owners: list = field(default_factory=list)
    grip: np.ndarray | None = None  # per column: robot whose grasp skips it, or -1
    box: tuple | None = None        # (R (3, 3), o (3,), h (3,)) of a static box
    extra: dict = field(default_factory=dict)


def _obstacle_box(ob):
    """``(R, o, h)``: the box of an obstacle, or the bounding box of a mesh obstacle (its
    centre in the reference frame), in which the mesh is checked."""
    X = np.asarray(ob.X_RO, dtype=float)
    h = np.asarray(ob.half_extents, dtype=float)
    if getattr(ob, "mesh", None) is None:
        return X[:3, :3], X[:3, 3], h
    c = 0.5 * (ob.mesh.lower + ob.mesh.upper)
    return X[:3, :3], X[:3, :3] @ c + X[:3, 3], h


def _obstacle_mesh(ob):
    """A mesh obstacle's convex hull as a coal shape in its bounding box's frame, or None."""
    if getattr(ob, "mesh", None) is None:
        return None
    c = 0.5 * (ob.mesh.lower + ob.mesh.upper)
    return coal_shape("convex", vertices=ob.mesh.vertices - c)


class _Table:
    """Capsules of all robots and every pair column checked (independent of the samples).

    Column order (which fixes ``pair_names`` and the tie-break between equal
    distances: the lowest column wins): for each robot i its pairs with every later
    robot j (all capsule pairs), then its self pairs; then every robot against the
    object; then per robot the floor and each obstacle (links from the second on).
    """

    def __init__(self, wc, layouts, obj, self_collision):
        self.layouts = layouts
        self.robots = list(wc.robots)
        self.models = [rp.model for rp in wc.robots]
        self.names = [rp.name for rp in wc.robots]
        self.floor_z = None if wc.floor_z is None else float(wc.floor_z)
        n_r = len(layouts)
        self.offsets = np.cumsum([0] + [lay.n_capsules for lay in layouts]).astype(int)
        self.K = int(self.offsets[-1])
        self.obj = obj
        self.object_capsule = obj.kind in ("cylinder", "mesh")     # bounded by a capsule
        self._coal_object = None
        # the cylinder's capsule comes after the robots' capsules
        radius = [lay.radius for lay in layouts]
        self.robot_of = np.concatenate([np.full(lay.n_capsules, i) for i, lay in
                                        enumerate(layouts)] + [np.zeros(0)]).astype(int)
        self.link_of = np.concatenate([lay.link for lay in layouts] + [np.zeros(0)]).astype(int)
        if self.object_capsule:
            radius.append([obj.radius])
        self.radius = np.concatenate(radius + [np.zeros(0)]).astype(float)
        self.Kc = len(self.radius)
        names, ra, la, rb, lb = [], [], [], [], []

        def cname(g):
            r = self.robot_of[g]
            return f"{self.names[r]}.{layouts[r].capsule_name(g - self.offsets[r])}"

        def shared(i):
            """Capsules of robot i checked against other bodies (not the self-only)."""
            return [off[i] + c for c in range(layouts[i].n_capsules)
                    if not layouts[i].self_only[c]]

        def add(g, other=None, other_name=None):
            names.append((cname(g), cname(other) if other_name is None else other_name))
            ra.append(self.robot_of[g])
            la.append(self.link_of[g])
            rb.append(-1 if other_name is not None else self.robot_of[other])
            lb.append(-1 if other_name is not None else self.link_of[other])
            return len(names) - 1

        rr_I, rr_J, rr_cols, rp = [], [], [], []
        sf_I, sf_J, sf_cols = [], [], []
        off = self.offsets
        for i in range(n_r):
            for j in range(i + 1, n_r):
                start = len(rr_I)
                for a in shared(i):
                    for b in shared(j):
                        rr_I.append(a)
                        rr_J.append(b)
                        rr_cols.append(add(a, b))
                if len(rr_I) > start:
                    rp.append((i, j, start, len(rr_I) - start))
            if self_collision:
                for a, b in _self_pairs(layouts[i]):
                    sf_I.append(off[i] + a)
                    sf_J.append(off[i] + b)
                    sf_cols.append(add(off[i] + a, off[i] + b))
        ob_caps, ob_cols, ob_grip = [], [], []
        for i, (rp_, lay) in enumerate(zip(wc.robots, layouts)):
            n = rp_.model.n
            for g in shared(i):
                c = g - off[i]
                ob_caps.append(g)
                ob_cols.append(add(g, other_name=OBJECT))
                ob_grip.append(i if lay.link[c] >= n - 1 and lay.kind[c] != "base" else -1)
        pl_caps, pl_cols = [], []
        obst = [([], []) for _ in wc.obstacles]
        for i, lay in enumerate(layouts):
            # the first link and the pedestal stand on the floor: not checked against
            # it, but against everything else
            sel = shared(i)
            if wc.floor_z is not None:
                for g in sel:
                    if lay.link[g - off[i]] >= 1 and lay.kind[g - off[i]] != "base":
                        pl_caps.append(g)
                        pl_cols.append(add(g, other_name=FLOOR))
            for k, ob in enumerate(wc.obstacles):
                for g in sel:
                    obst[k][0].append(g)
                    obst[k][1].append(add(g, other_name=f"obstacle:{ob.name}"))
        # the carried object against the floor and every obstacle (no robot's link;
        # a hit counts for every robot: they all carry it)
        env_cols = []
        if wc.floor_z is not None:
            names.append((OBJECT, FLOOR))
            ra.append(-1), la.append(-1), rb.append(-1), lb.append(-1)
            env_cols.append((len(names) - 1, None))
        for ob in wc.obstacles:
            names.append((OBJECT, f"obstacle:{ob.name}"))
            ra.append(-1), la.append(-1), rb.append(-1), lb.append(-1)
            env_cols.append((len(names) - 1, ob))
        self.col_names = names
        self.P = len(names)
        # robot-robot capsule pairs are evaluated sparsely (bounds first); what a block
        # holds densely is every other column plus one bound per pair of robots
        self.P_dense = self.P - len(rr_cols) + len(rp)
        self.col_ra, self.col_la = np.array(ra, dtype=int), np.array(la, dtype=int)
        self.col_rb, self.col_lb = np.array(rb, dtype=int), np.array(lb, dtype=int)
        # link-level pair names (a link with two capsules gives one name)
        self.pair_names, self.col_pair, index = [], np.empty(self.P + 1, dtype=int), {}
        for c, nm in enumerate(names):
            if nm not in index:
                index[nm] = len(self.pair_names)
                self.pair_names.append(nm)
            self.col_pair[c] = index[nm]
        self.col_pair[self.P] = -1                    # "no pair" sentinel column

        def group(kind, caps, cols, other=None, **kw):
            g = _Group(kind, np.array(caps, dtype=int), np.array(cols, dtype=int),
                       None if other is None else np.array(other, dtype=int), **kw)
            for r in range(n_r):
                own = (self.col_ra[g.cols] == r) | (self.col_rb[g.cols] == r)
                if kind == "objenv":
                    own[:] = True
                if np.any(own):
                    g.owners.append((r, np.flatnonzero(own)))
            return g

        # evaluation order: exact cheap kinds first, so that their per-robot minima
        # cull the costlier ones (the order changes speed only, never the result)
        self.groups = []
        if pl_cols:
            self.groups.append(group("plane", pl_caps, pl_cols))
        if sf_cols:
            self.groups.append(group("self", sf_I, sf_cols, sf_J))
        obj_group = None
        if ob_cols:
            obj_group = group("object", ob_caps, ob_cols,
                              np.full(len(ob_caps), self.Kc - 1) if self.object_capsule
                              else None, grip=np.array(ob_grip, dtype=int))
        if obj_group is not None and self.object_capsule:
            self.groups.append(obj_group)
        if rr_cols:
            g = group("robots", rr_I, rr_cols, rr_J)
            g.extra = {name: np.array([x[k] for x in rp], dtype=int) for k, name in
                       enumerate(("ri", "rj", "start", "count"))}
            self.groups.append(g)
        if obj_group is not None and not self.object_capsule:
            obj_group.box = (None, None, obj.half_extents)
            self.groups.append(obj_group)
        for ob, (caps, cols) in zip(wc.obstacles, obst):
            if cols:
                g = group("box", caps, cols, box=_obstacle_box(ob))
                g.extra["mesh"] = _obstacle_mesh(ob)
                self.groups.append(g)
        # the object against the floor first (cheap, exact: its minimum counts for every
        # robot and culls the rest), against obstacles last (culled against the robots'
        # minima found before)
        for col, ob in env_cols:
            g = group("objenv", [], [col], box=None if ob is None else _obstacle_box(ob))
            if ob is not None:
                g.extra["mesh"] = _obstacle_mesh(ob)
            if ob is None:
                self.groups.insert(0, g)
            else:
                self.groups.append(g)

    def coal_object(self):
        """The object as a coal shape (built once)."""
        if self._coal_object is None:
            o = self.obj
            if o.kind == "box":
                self._coal_object = coal_shape("box", half_extents=o.half_extents)
            elif o.kind == "cylinder":
                self._coal_object = coal_shape("cylinder", radius=o.radius,
                                               length=2.0 * float(o.q[2]))
            else:
                self._coal_object = coal_shape("convex", vertices=o.vertices)
        return self._coal_object

    def grasp_skip(self, i, frames, X_RP, grasped):
        """``(b,)`` bool: robot ``i``'s gripper is not checked against the object.

        While it holds the object, and while its tool point is within the gripper's
        length (last link plus tool capsule) of the grasp point ``X_RP @ X_PT``.
        ``frames`` ``(b, n+1, 4, 4)``, ``X_RP`` ``(b, 4, 4)``, ``grasped`` ``(b,)``.
        """
        rp, lay = self.robots[i], self.layouts[i]
        model = rp.model
        n = model.n
        X_RT = frames[:, n] @ model.X_tool
        p_grasp = (X_RP @ rp.X_PT)[:, :3, 3]
        reach = lay.link_length[n - 1] + tool_offset(model)
        near = np.linalg.norm(X_RT[:, :3, 3] - p_grasp, axis=-1) < reach
        return grasped | near


# --- one block of samples -----------------------------------------------------------

class _CategoryMinima:
    """Running smallest distance of each category over the plan (all blocks so far).

    Per category (:data:`CATEGORIES`): ``value`` (m), the first ``sample`` (plan index)
    reaching it and the lowest ``col`` there; ``sample`` -1 while none was found.
    """

    def __init__(self, P):
        n = len(CATEGORIES)
        self.value = np.full(n, np.inf)
        self.sample = np.full(n, -1, dtype=int)
        self.col = np.full(n, P, dtype=int)

    def offer(self, c, v, k, col):
        """Fold the candidate ``v`` at plan sample ``k``, column ``col`` into category ``c``."""
        if (v, k, col) < (self.value[c], self.sample[c] if self.sample[c] >= 0 else math.inf,
                          self.col[c]):
            self.value[c], self.sample[c], self.col[c] = v, k, col


class _BlockState:
    """Running minima of one block of ``b`` samples starting at plan sample ``lo``;
    the category minima ``cat`` are those of the whole plan, updated in place."""

    def __init__(self, tab, b, thr, links, cat, lo):
        self.tab, self.b, self.thr = tab, b, thr
        self.cat, self.lo = cat, lo
        self.best = np.full(b, np.inf)
        self.best_col = np.full(b, tab.P, dtype=int)
        self.rmin = np.full((len(tab.layouts), b), np.inf)
        self.links = links                   # per robot (b, n + 1) bool views

    def merge(self, gm, gc):
        """Fold a group's per-sample minimum ``gm`` at column ``gc`` into the best."""
        upd = (gm < self.best) | ((gm == self.best) & (gc < self.best_col))
        np.copyto(self.best, gm, where=upd)
        np.copyto(self.best_col, gc, where=upd)

    def hits(self, k, cols):
        """Mark the links of pair columns ``cols`` at block samples ``k`` in collision."""
        tab = self.tab
        for r_of, l_of in ((tab.col_ra, tab.col_la), (tab.col_rb, tab.col_lb)):
            r, lk = r_of[cols], l_of[cols]
            for i in np.unique(r[r >= 0]):
                sel = r == i
                self.links[i][k[sel], lk[sel]] = True

    def dense(self, g, D):
        """All ``(b, p)`` distances of group ``g``."""
        if D.size:
            # row-major argmin: the first sample, then the lowest column (cols ascend)
            k, loc = divmod(int(np.argmin(D)), D.shape[1])
            self.cat.offer(_KIND_CATEGORY[g.kind], float(D[k, loc]), self.lo + k,
                           int(g.cols[loc]))
        a = np.argmin(D, axis=1)
        self.merge(D[np.arange(self.b), a], g.cols[a])
        for r, loc in g.owners:
            np.minimum(self.rmin[r], D[:, loc].min(axis=1), out=self.rmin[r])
        hit = D < self.thr
        if hit.any():
            k, c = np.nonzero(hit)
            self.hits(k, g.cols[c])

    def sparse(self, k, cols, v, c):
        """Distances ``v`` at block samples ``k`` of columns ``cols`` (the rest culled),
        all of category ``c``."""
        if not len(v):
            return
        tab, b = self.tab, self.b
        m = float(v.min())
        if m <= self.cat.value[c]:
            eq = np.flatnonzero(v == m)
            i = eq[np.lexsort((cols[eq], k[eq]))[0]]           # first sample, lowest column
            self.cat.offer(c, m, self.lo + int(k[i]), int(cols[i]))
        gm = np.full(b, np.inf)
        np.minimum.at(gm, k, v)
        eq = v == gm[k]
        gc = np.full(b, tab.P, dtype=int)
        np.minimum.at(gc, k[eq], cols[eq])
        self.merge(gm, gc)
        flat = self.rmin.reshape(-1)
        np.minimum.at(flat, tab.col_ra[cols] * b + k, v)
        rb = tab.col_rb[cols]
        two = rb >= 0
        if np.any(two):
            np.minimum.at(flat, rb[two] * b + k[two], v[two])
        hit = v < self.thr
        if np.any(hit):
            self.hits(k[hit], cols[hit])

    def needed(self, lb, ra, rb, k):
        """Entries whose lower bound ``lb`` the per-sample terms do not rule out (see
        module notes; the category term is :meth:`two_passes`' second pass).

        ``ra`` ``(E,)`` robot of each entry, ``rb`` the other robot or None.
        """
        lbs = lb - CULL_SLACK
        flat = self.rmin.reshape(-1)
        need = lbs < self.thr
        need |= lbs <= flat[ra * self.b + k]
        if rb is not None:
            need |= lbs <= flat[rb * self.b + k]
        return need

    def two_passes(self, lb, need, run, c):
        """Evaluate (``run(indices)``) the entries ``need`` and the one of smallest bound
        ``lb``, then those left whose bound is not above category ``c``'s minimum (over
        the plan so far, now including the first pass's: the first pass leaves it
        finite, so the second stays small even in the first block)."""
        if not len(lb):
            return
        need[np.argmin(lb)] = True
        run(np.flatnonzero(need))
        more = lb - CULL_SLACK <= self.cat.value[c]
        more &= ~need
        if np.any(more):
            run(np.flatnonzero(more))


def _take(X, idx):
    """Columns ``idx`` of a component-major ``(3, M)`` array (``np.take`` on axis 1 runs
    several times faster than the equivalent ``X[:, idx]``)."""
    return np.take(X, idx, axis=1)


def _cc_exact(A, Dv, radius, fi, fj, ci, cj):
    """Signed capsule distances of flat capsule-sample indices ``fi``, ``fj`` ``(E,)``."""
    d2 = segment_distance_sq_components(_take(A, fi), _take(Dv, fi), _take(A, fj), _take(Dv, fj))
    return np.sqrt(d2) - radius[ci] - radius[cj]


def _cc_culled(st, g, A, Dv, Mid, ext, k, loc):
    """Capsule pairs of group ``g`` at entries ``(k, loc)``: bound first, exact if needed."""
    tab = st.tab
    c = _KIND_CATEGORY[g.kind]
    I, J = g.caps[loc], g.other[loc]
    fi, fj = k * tab.Kc + I, k * tab.Kc + J
    dm = _take(Mid, fi)
    dm -= _take(Mid, fj)
    dist = np.sqrt(np.einsum("ij,ij->j", dm, dm))      # between the capsules' midpoints
    cols = g.cols[loc]
    rb = tab.col_rb[cols] if g.kind == "robots" else None
    lb = dist - ext[fi] - ext[fj]
    need = st.needed(lb, tab.col_ra[cols], rb, k)

    def run(sel):
        if g.kind == "object" and tab.obj.kind == "mesh":
            d = _mesh_exact(st, A, Dv, fi[sel], I[sel], k[sel])
        elif g.kind == "object":
            d = _cylinder_exact(st, A, Dv, fi[sel], I[sel], k[sel])
        else:
            d = _cc_exact(A, Dv, tab.radius, fi[sel], fj[sel], I[sel], J[sel])
        st.sparse(k[sel], cols[sel], d, c)

    st.two_passes(lb, need, run, c)


def _cylinder_exact(st, A, Dv, fi, ci, k):
    """Signed distances of robot capsules (flat indices ``fi``, capsules ``ci``) to the
    cylinder object at block samples ``k``: golden section while apart, coal where a
    capsule enters it (:mod:`coopsim.interference.solids`)."""
    tab = st.tab
    X = st.X[k]
    R, o = X[:, :3, :3], X[:, :3, 3]
    p = _take(A, fi)
    q = p + _take(Dv, fi)
    Pp = points_to_box_frame_components(p, R, o)       # R^T (x - o): the object frame
    Qp = points_to_box_frame_components(q, R, o)
    radius, half = tab.obj.radius, float(tab.obj.q[2])
    d = segment_cylinder_distance(Pp, Qp, radius, half) - tab.radius[ci]
    bad = np.flatnonzero(d < 0.0)
    if len(bad):
        d[bad] = capsule_cylinder_penetration(p[:, bad].T, q[:, bad].T, tab.radius[ci[bad]],
                                              X[bad], radius, 2.0 * half)
    return d


def _mesh_exact(st, A, Dv, fi, ci, k):
    """Signed distances of robot capsules to the mesh object (its hull) through coal."""
    tab = st.tab
    p = _take(A, fi)
    q = p + _take(Dv, fi)
    return capsule_shape_distance(p.T, q.T, tab.radius[ci], tab.coal_object(), st.X[k])


def _objenv(st, g, X):
    """The object against the floor or one obstacle at every sample of the block."""
    tab, obj = st.tab, st.tab.obj
    R, o = X[:, :3, :3], X[:, :3, 3]
    half = None if obj.kind == "box" else float(obj.q[2])
    if g.box is None:                                            # the floor
        if obj.kind == "box":
            D = box_plane_distance(R, o, obj.half_extents, tab.floor_z)
        elif obj.kind == "mesh":                 # the lowest vertex (of the hull)
            D = (R[:, 2, :] @ obj.vertices.T).min(axis=1) + o[:, 2] - tab.floor_z
        else:
            D = cylinder_plane_distance(R, o, obj.radius, half, tab.floor_z)
        st.dense(g, _resting(st, D)[:, None])
        return
    Rb, ob, hb = g.box
    Rrel = np.einsum("ji,njk->nik", Rb, R)                        # object in the box frame
    crel = (o - ob) @ Rb
    # a lower bound first (box: the bounding spheres; cylinder: the exact distance of its
    # enclosing capsule); the exact value only where it leaves an output open: below
    # the threshold, a robot's minimum (the pair counts for every robot) or the
    # category's minimum so far
    mesh = g.extra.get("mesh")
    if obj.kind == "box":
        lb = (np.linalg.norm(crel, axis=1) - np.linalg.norm(obj.half_extents)
              - np.linalg.norm(hb))
    elif obj.kind == "mesh":                     # the bounding sphere to the (bounding) box
        cs = crel + Rrel @ obj.p
        lb = point_aabb_distance(cs, hb) - obj.radius
    else:
        a = crel - half * Rrel[:, :, 2]
        b = crel + half * Rrel[:, :, 2]
        lb = segment_aabb_distance(a, b, hb) - obj.radius
    c = _KIND_CATEGORY[g.kind]
    limit = np.maximum(np.maximum(st.rmin.max(axis=0), st.thr), st.cat.value[c])
    need = np.flatnonzero(lb - CULL_SLACK <= limit)
    D = np.full(len(X), np.inf)
    if len(need) and obj.kind == "box" and mesh is None:
        D[need] = box_box_distance(Rrel[need], crel[need], obj.half_extents, hb)
    elif len(need):
        Xo = np.zeros((len(need), 4, 4))
        Xo[:, :3, :3], Xo[:, :3, 3], Xo[:, 3, 3] = Rrel[need], crel[need], 1.0
        other = coal_shape("box", half_extents=hb) if mesh is None else mesh
        D[need] = signed_distance_coal(tab.coal_object(), Xo, other, np.eye(4))
    st.dense(g, _resting(st, D)[:, None])


def _resting(st, D):
    """``D`` without the samples where the object rests at its start or end pose and
    does not penetrate (its supports: a part on a table, on a fixture); see the module
    notes."""
    return np.where(st.rest & (D >= 0.0), np.inf, D)


def _box_culled(st, g, P, Q, R, o, skip):
    """Capsules of group ``g`` against a box: AABB-gap bound first, exact if needed.

    ``R`` ``(b, 3, 3)`` or ``(3, 3)``, ``o`` ``(b, 3)`` or ``(3,)`` box pose; ``skip``
    ``(b, p)`` bool entries not checked (gripper at its grasp), or None.
    """
    tab = st.tab
    h = g.box[2]
    caps = g.caps
    if R.ndim == 3:                       # one pose per sample: broadcast over the capsules
        R, o = R[:, None], o[:, None]
    Pb = points_to_box_frame_components(np.take(P, caps, axis=2), R, o)
    Qb = points_to_box_frame_components(np.take(Q, caps, axis=2), R, o)
    # distance from the segment's bounding box to the box; when they overlap the
    # segment may meet the box, and nothing is ruled out
    gap = np.zeros(Pb.shape[1:])
    for ax in range(3):
        lo = np.minimum(Pb[ax], Qb[ax]) - h[ax]
        hi = -h[ax] - np.maximum(Pb[ax], Qb[ax])
        np.maximum(lo, hi, out=lo)
        np.maximum(lo, 0.0, out=lo)
        gap += lo * lo
    np.sqrt(gap, out=gap)
    lb = np.where(gap > 0.0, gap, -np.inf) - tab.radius[caps]
    b, p = lb.shape
    k = np.repeat(np.arange(b), p)
    loc = np.tile(np.arange(p), b)
    lb = lb.reshape(-1)
    Pb, Qb = Pb.reshape(3, -1), Qb.reshape(3, -1)
    if skip is not None:                  # entries not checked take no part at all
        keep = np.flatnonzero(~skip.reshape(-1))
        k, loc, lb, Pb, Qb = k[keep], loc[keep], lb[keep], _take(Pb, keep), _take(Qb, keep)
    c = _KIND_CATEGORY[g.kind]
    need = st.needed(lb, tab.col_ra[g.cols[loc]], None, k)

    mesh = g.extra.get("mesh")

    def run(sel):
        if mesh is not None:                 # a mesh obstacle: its hull, in this frame
            d = capsule_shape_distance(_take(Pb, sel).T, _take(Qb, sel).T,
                                       tab.radius[caps[loc[sel]]], mesh, np.eye(4))
            st.sparse(k[sel], g.cols[loc[sel]], d, c)
            return
        d = segment_aabb_distance_components(_take(Pb, sel), _take(Qb, sel), h)
        st.sparse(k[sel], g.cols[loc[sel]], d - tab.radius[caps[loc[sel]]], c)

    st.two_passes(lb, need, run, c)


def _robot_pairs(st, g, P, Q, A, Dv, Mid, ext):
    """Robot-robot capsule pairs: per-robot bounding spheres first, then per pair."""
    tab, b = st.tab, st.b
    n_r = len(tab.layouts)
    C = np.empty((3, b, n_r))
    Rad = np.empty((b, n_r))
    for i in range(n_r):
        sl = slice(tab.offsets[i], tab.offsets[i + 1])
        if sl.start == sl.stop:
            C[:, :, i] = 0.0
            Rad[:, i] = -np.inf
            continue
        pts = np.concatenate([P[:, :, sl], Q[:, :, sl]], axis=2)     # (3, b, 2 K_i)
        c = 0.5 * (pts.min(axis=2) + pts.max(axis=2))
        C[:, :, i] = c
        pts -= c[:, :, None]
        Rad[:, i] = np.sqrt(np.einsum("ijk,ijk->jk", pts, pts).max(axis=1))
        Rad[:, i] += tab.radius[sl].max()
    ri, rj, start, count = (g.extra[x] for x in ("ri", "rj", "start", "count"))
    dc = C[:, :, ri] - C[:, :, rj]
    lb = np.sqrt(np.einsum("ijk,ijk->jk", dc, dc)) - Rad[:, ri] - Rad[:, rj]   # (b, pairs)
    lbs = lb - CULL_SLACK
    c = _KIND_CATEGORY[g.kind]
    need = (lbs < st.thr) | (lbs <= st.rmin[ri].T) | (lbs <= st.rmin[rj].T)

    def run(sel):
        # in chunks of at most PAIR_BLOCK capsule pairs, so that a block of samples in
        # which many robots are close together still needs bounded memory (the order of
        # evaluation changes no result: ties are broken by sample and column)
        cum = np.cumsum(count[np.unravel_index(sel, lb.shape)[1]])
        cuts = np.searchsorted(cum, np.arange(PAIR_BLOCK, int(cum[-1]), PAIR_BLOCK),
                               side="right") if len(cum) else []
        for part in np.split(sel, cuts):
            if not len(part):
                continue
            k, q = np.unravel_index(part, lb.shape)   # (sample, robot pair) left
            cnt = count[q]
            E = int(cnt.sum())
            first = np.cumsum(cnt) - cnt
            loc = np.arange(E) + np.repeat(start[q] - first, cnt)
            _cc_culled(st, g, A, Dv, Mid, ext, np.repeat(k, cnt), loc)

    st.two_passes(lb.reshape(-1), need.reshape(-1), run, c)


def _check_block(tab, lo, hi, frames, X_RP, grasped, thr, links, cat, rest):
    """Evaluate every group on samples ``lo:hi``; returns the block's state (the
    category minima ``cat`` updated in place)."""
    b = hi - lo
    Kc = tab.Kc
    P = np.empty((3, b, Kc))
    Q = np.empty((3, b, Kc))
    Dv = np.empty((3, b, Kc))
    for i, lay in enumerate(tab.layouts):
        if not lay.n_capsules:
            continue
        sl = slice(tab.offsets[i], tab.offsets[i + 1])
        p, q = robot_capsules(tab.models[i], frames[i][lo:hi], lay)
        P[:, :, sl] = p.transpose(2, 0, 1)
        Q[:, :, sl] = q.transpose(2, 0, 1)
        Dv[:, :, sl] = (q - p).transpose(2, 0, 1)
    X = X_RP[lo:hi]
    if tab.object_capsule:
        op = X[:, None, :3, :3] @ tab.obj.p + X[:, None, :3, 3]
        oq = X[:, None, :3, :3] @ tab.obj.q + X[:, None, :3, 3]
        P[:, :, -1], Q[:, :, -1], Dv[:, :, -1] = op[:, 0].T, oq[:, 0].T, (oq - op)[:, 0].T
    st = _BlockState(tab, b, thr, [c[lo:hi] for c in links], cat, lo)
    st.X = X
    st.rest = rest[lo:hi]
    A, Dvf = P.reshape(3, -1), Dv.reshape(3, -1)
    Mid = ext = None
    for g in tab.groups:
        if g.kind == "plane":
            D = (np.minimum(np.take(P[2], g.caps, axis=1), np.take(Q[2], g.caps, axis=1))
                 - tab.floor_z
                 - tab.radius[g.caps])
            st.dense(g, D)
        elif g.kind == "self":
            p = len(g.cols)
            k = np.repeat(np.arange(b), p)
            fi = k * Kc + np.tile(g.caps, b)
            fj = k * Kc + np.tile(g.other, b)
            d2 = segment_distance_sq_components(_take(A, fi), _take(Dvf, fi), _take(A, fj),
                                                _take(Dvf, fj))
            st.dense(g, np.sqrt(d2).reshape(b, p) - tab.radius[g.caps] - tab.radius[g.other])
        elif g.kind == "objenv":
            _objenv(st, g, X)
        else:
            skip = None
            if g.grip is not None:
                skip = np.zeros((b, len(g.cols)), dtype=bool)
                for i in np.unique(g.grip[g.grip >= 0]):
                    skip[:, g.grip == i] = tab.grasp_skip(i, frames[i][lo:hi], X,
                                                          grasped[i][lo:hi])[:, None]
            if g.kind in ("object", "robots") and Mid is None and g.other is not None:
                Mid = (P + 0.5 * Dv).reshape(3, -1)
                ext = (0.5 * np.sqrt(np.einsum("ijk,ijk->jk", Dv, Dv))
                       + tab.radius).reshape(-1)
            if g.kind == "robots":
                _robot_pairs(st, g, P, Q, A, Dvf, Mid, ext)
            elif g.kind == "object" and g.other is not None:
                p = len(g.cols)
                k = np.repeat(np.arange(b), p)
                loc = np.tile(np.arange(p), b)
                keep = ~skip.reshape(-1)
                _cc_culled(st, g, A, Dvf, Mid, ext, k[keep], loc[keep])
            elif g.kind == "object":
                _box_culled(st, g, P, Q, X[:, :3, :3], X[:, :3, 3], skip)
            else:
                R, o, _ = g.box
                _box_culled(st, g, P, Q, R, o, None)
    return st


def check_interference(plan, clearance: float = 0.0, margin: float = 0.0,
                       self_collision: bool = True,
                       continuous: bool = True) -> InterferenceResult:
    """Check a plan for interference at all its samples and mark collisions.

    The samples are processed in blocks of at most :data:`SAMPLE_BLOCK` (fewer when
    there are many pairs: at most :data:`PAIR_BLOCK` pair-samples per block), so the
    memory used stays bounded whatever the plan's length. Within a block, pairs
    that a cheap lower bound shows to be farther apart than what is already known
    are not evaluated exactly; every reported value is still exact (see the module
    notes).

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
    continuous : bool
        Also find collisions between samples (:mod:`coopsim.interference.continuous`):
        joints linear in time between samples, the object along the line and the
        shortest rotation between its poses.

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
    layouts, frames = [], []
    for i, (rp, tr) in enumerate(zip(wc.robots, plan.robots)):
        model = rp.model
        fr = np.asarray(tr.frames, dtype=float)
        if fr.shape != (N, model.n + 1, 4, 4):
            raise InputError(f"expected joint frames of shape ({N}, {model.n + 1}, 4, 4), got "
                             f"shape {fr.shape}", f"plan.robots[{i}].frames")
        layouts.append(capsule_layout(model, pedestal_length(model, rp.X_RB, wc.floor_z)))
        frames.append(fr)
    obj = object_geometry(wc.object)
    X_RP = np.asarray(plan.X_RP, dtype=float)
    if X_RP.shape != (N, 4, 4):
        raise InputError(f"expected object poses of shape ({N}, 4, 4), got shape {X_RP.shape}",
                         "plan.X_RP")
    grasped = [np.asarray(tr.grasped, dtype=bool) for tr in plan.robots]
    # the object at rest: its pose is the first or the last one of the plan
    rest = np.zeros(N, dtype=bool)
    if N:
        for X0 in (X_RP[0], X_RP[-1]):
            rest |= np.all(np.abs(X_RP - X0) <= 1e-12, axis=(1, 2))
    tab = _Table(wc, layouts, obj, self_collision)
    cat = _CategoryMinima(tab.P)
    min_distance, pair, per_robot_min, collision_links = _evaluate(
        tab, frames, X_RP, grasped, rest, thr, cat)
    hits, n_between = [], 0
    if continuous and tab.P and N > 1:
        qs = [np.asarray(tr.q, dtype=float) for tr in plan.robots]
        rob = np.stack([link_motion(rp.model, lever_arms(rp.model, lay), q).max(axis=1)
                        for rp, lay, q in zip(wc.robots, layouts, qs)])
        motion = (rob, object_motion(X_RP, obj.extent))

        def evaluate(fr, X, g, r):
            d, p, m, lk = _evaluate(tab, fr, X, g, r, thr, _CategoryMinima(tab.P))
            names = [tab.pair_names[i] if i >= 0 else None for i in p]
            return d, names, m, lk

        hits, n_between = refine(t, wc.robots, qs, X_RP, grasped, rest, thr, per_robot_min,
                                 motion, evaluate)
    return _finish(plan, t, tab, min_distance, pair, per_robot_min, collision_links,
                   clearance, margin, thr, cat, hits, n_between, continuous)


def _evaluate(tab, frames, X_RP, grasped, rest, thr, cat):
    """Every pair at every sample of ``frames`` (per robot ``(M, n+1, 4, 4)``), in blocks:
    ``(min_distance, pair, per_robot_min, collision_links)``; ``cat`` updated."""
    M = len(X_RP)
    n_r = len(tab.layouts)
    min_distance = np.full(M, np.inf)
    pair = np.full(M, -1, dtype=int)
    per_robot_min = np.full((n_r, M), np.inf)
    collision_links = [np.zeros((M, lay.n_links), dtype=bool) for lay in tab.layouts]
    if tab.P:
        step = max(1, min(SAMPLE_BLOCK, max(MIN_BLOCK, PAIR_BLOCK // max(1, tab.P_dense))))
        for lo in range(0, M, step):
            hi = min(lo + step, M)
            st = _check_block(tab, lo, hi, frames, X_RP, grasped, thr, collision_links, cat,
                              rest)
            min_distance[lo:hi] = st.best
            pair[lo:hi] = np.where(np.isfinite(st.best), tab.col_pair[st.best_col], -1)
            per_robot_min[:, lo:hi] = st.rmin
    return min_distance, pair, per_robot_min, collision_links


def _finish(plan, t, tab, min_distance, pair, per_robot_min, collision_links, clearance,
            margin, thr, cat, hits=(), n_between=0, continuous=False):
    """Collision flags, status bits, events; the result (also stored on the plan)."""
    N = len(t)
    in_collision = per_robot_min < thr
    value = np.where(in_collision, thr - per_robot_min, -np.inf)
    between = []
    for h in hits:
        ks = h.k if h.frac < 0.5 else h.k + 1           # the sample nearest to the hit
        for i in np.flatnonzero(h.robots):
            in_collision[i, ks] = True
            value[i, ks] = max(value[i, ks], thr - h.distance[i])
            if h.links[i] is not None:
                collision_links[i][ks] |= h.links[i]
        between.append(ClearanceEvent(h.value, h.time, h.k, tuple(h.pair), between=True))
    for i in range(len(tab.layouts)):
        mask = in_collision[i]
        if np.any(mask):
            plan.set_status(i, Status.COLLISION, mask, value=value[i])
    pair_names = tab.pair_names

    def event(k):
        return ClearanceEvent(float(min_distance[k]), float(t[k]), int(k), pair_names[pair[k]])

    min_clearance = None
    if N and np.any(np.isfinite(min_distance)):
        min_clearance = event(int(np.argmin(min_distance)))
    first_collision = None
    any_hit = min_distance < thr
    worst_collision = None
    if np.any(any_hit):
        first_collision = event(int(np.argmax(any_hit)))
        worst_collision = min_clearance          # deepest penetration: smallest distance
    if between:
        b_first = between[0]
        if first_collision is None or b_first.time < first_collision.time:
            first_collision = b_first
        b_worst = min(between, key=lambda e: e.value)
        if worst_collision is None or b_worst.value < worst_collision.value:
            worst_collision = b_worst
    categories = {}
    for c, name in enumerate(CATEGORIES):
        k = int(cat.sample[c])
        if k >= 0 and math.isfinite(cat.value[c]):
            categories[name] = ClearanceEvent(float(cat.value[c]), float(t[k]), k,
                                              pair_names[tab.col_pair[cat.col[c]]])
    result = InterferenceResult(
        t=t, min_distance=min_distance, pair=pair, pair_names=pair_names,
        robot_names=tab.names, per_robot_min=per_robot_min, in_collision=in_collision,
        collision_links=collision_links,
        link_names=[list(lay.link_names) for lay in tab.layouts],
        min_clearance=min_clearance, first_collision=first_collision, clearance=clearance,
        margin=margin, n_pairs_checked=tab.P, worst_collision=worst_collision,
        categories=categories, continuous=bool(continuous), between=between,
        n_between_evaluated=int(n_between))
    plan.interference = result
    return result
