"""The pair table of the interference check: which capsule, solid or plane is checked
against which, built once per cell and kept for the next checks of it (:func:`pair_table`;
see :mod:`coopsim.interference.check` for the rules)."""

from __future__ import annotations

import threading
from collections import OrderedDict
from dataclasses import dataclass, field

import numpy as np

from coopsim.interference.geometry import (_affine, object_geometry, pedestal_length,
                                           tool_offset, workcell_layouts)
from coopsim.interference.solids import coal_shape
from coopsim.robots.model import KINEMATIC_ARRAYS

OBJECT = "object"
FLOOR = "floor"

# category index of each kind of pair group
KIND_CATEGORY = {"robots": 0, "object": 1, "plane": 2, "box": 2, "self": 3, "objenv": 2}


def _self_pairs(layout):
    """Capsule index pairs of one robot checked for self collision (see module notes)."""
    L = layout.n_links
    checked = np.zeros((L, L), dtype=bool)
    for i in range(L):
        for j in range(i + 2, L):
            between = float(np.sum(layout.link_length[i + 1:j]))
            checked[i, j] = (between > layout.link_radius(i) + layout.link_radius(j)
                             and (i, j) not in layout.self_skip)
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
class PairGroup:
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


class PairTable:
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
        # what the check derives from the table alone (the lever arms of the motion
        # bounds), kept with it
        self.derived = {}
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
            g = PairGroup(kind, np.array(caps, dtype=int), np.array(cols, dtype=int),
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
        p_tool = _affine(frames[:, n], np.asarray(model.X_tool, dtype=float)[:3, 3])
        p_grasp = _affine(X_RP, np.asarray(rp.X_PT, dtype=float)[:3, 3])
        reach = lay.link_length[n - 1] + tool_offset(model)
        near = np.linalg.norm(p_tool - p_grasp, axis=-1) < reach
        return grasped | near


# --- the tables of a cell, kept between checks -----------------------------------------

#: Pair tables kept for the cells checked last (:func:`pair_table`), the least recently
#: used dropped first: a plan's check after the stream's, or a caller's checks of one
#: cell in a loop, build them once (about 2.5 ms for two six-link arms, a tenth of a
#: 1 kHz cooperation phase's check).
TABLE_CACHE = 8

_tables: OrderedDict = OrderedDict()
_tables_lock = threading.Lock()


def pair_table(workcell, self_collision: bool) -> PairTable:
    """The pair table of ``workcell`` (capsule layouts, object shape, columns; and, built
    on first use, the compiled kernel's tables and the lever arms), the one kept from an
    earlier call when every value it is built from is the same (:func:`_cell_key`): the
    robots' names, models and their radii and limits, grasps and pedestals, the floor,
    the obstacles and the object. A model's kinematic arrays and a mesh's arrays are
    read-only (:class:`~coopsim.robots.model.RobotModel`,
    :class:`~coopsim.planning.workcell.MeshShape`): a table keeps the model and mesh it
    was built from, and is reused for those same objects only."""
    held = []
    try:
        key = _cell_key(workcell, self_collision, held)
    except Exception:          # values the builders reject: their error, not a key's
        key = None
    if key is not None:
        with _tables_lock:
            entry = _tables.get(key)
            if entry is not None:
                _tables.move_to_end(key)
                return entry[0]
    tab = PairTable(workcell, workcell_layouts(workcell), object_geometry(workcell.object),
                    self_collision)
    if key is not None:
        with _tables_lock:
            # the objects whose ids the key holds, held with the table: while the entry
            # lives, no other object can have their ids
            _tables[key] = (tab, held)
            while len(_tables) > TABLE_CACHE:
                _tables.popitem(last=False)
    return tab


def clear_tables() -> None:
    """Forget the kept pair tables (:func:`pair_table`)."""
    with _tables_lock:
        _tables.clear()


def _values(a) -> tuple:
    v = np.asarray(a, dtype=float)
    return v.shape, v.tobytes()


def _mesh_key(mesh, held):
    """A mesh by identity: its arrays are read-only (MeshShape), so the same object holds
    the same values; a mesh whose arrays were made writable again is not kept."""
    if mesh is None:
        return None
    v, f = mesh.vertices, mesh.faces
    if not (isinstance(v, np.ndarray) and isinstance(f, np.ndarray)) or v.flags.writeable \
            or f.flags.writeable:
        raise ValueError("a writable mesh: not kept")
    held.append((mesh, v, f))
    return id(mesh), id(v), id(f)


def _model_key(model, held):
    """What the capsule layout and lever arms read of a model beyond its read-only
    kinematic arrays (those are the model's own: kept by identity)."""
    ex = model.extras or {}
    for name in KINEMATIC_ARRAYS:
        v = getattr(model, name)
        if v is not None and v.flags.writeable:
            raise ValueError("a writable kinematic array: not kept")
    held.append((model, [ex.get(k) for k in ("link_capsules", "along_joints",
                                               "base_capsules")]))
    return (id(model), _values(model.link_radius), float(model.tool_radius),
            float(model.tool_length), _values(model.q_min), _values(model.q_max),
            tuple(id(ex.get(k)) for k in ("link_capsules", "along_joints", "base_capsules")))


def _cell_key(wc, self_collision, held: list) -> tuple:
    """The values :class:`PairTable` (and the compiled kernel's tables built from it) are
    built from, as a hashable key; the objects whose identity it holds (models, their
    extras, meshes and their arrays) are appended to ``held``, which the entry keeps
    alive so that their ids stay theirs."""
    floor = None if wc.floor_z is None else float(wc.floor_z)
    robots = tuple((rp.name, _model_key(rp.model, held), _values(rp.X_PT),
                    pedestal_length(rp.model, rp.X_RB, wc.floor_z)) for rp in wc.robots)
    obstacles = tuple((ob.name, _values(ob.X_RO), _values(ob.half_extents),
                       _mesh_key(getattr(ob, "mesh", None), held)) for ob in wc.obstacles)
    o = wc.object
    obj = (str(o.shape), _values(o.size), _mesh_key(getattr(o, "mesh", None), held))
    return bool(self_collision), floor, robots, obstacles, obj
