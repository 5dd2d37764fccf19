"""Collision geometry: robot links and tools as capsules, the object, the environment.

Robot links
-----------
Each link is one or more capsules (a segment swept by a ball of the link's radius
``model.link_radius[i]``) placed from the joint frames:

* standard DH (``A_i = Rz Tz(d_i) Tx(a_i) Rx``): link i runs from the origin of
  frame i-1 along ``z_{i-1}`` by ``d_i`` (the "d piece"), then along ``x_i`` by
  ``a_i`` to the origin of frame i (the "a piece");
* modified DH (``A_i = Rx Tx(a_{i-1}) Rz Tz(d_i)``): link i runs from the origin of
  frame i-1 along ``x_{i-1}`` by ``a_{i-1}`` (row i's ``a``), then along ``z_i`` by
  ``d_i`` to the origin of frame i.

A piece of zero length (revolute joint with ``d = 0`` or any ``a = 0``) is dropped;
a link with no piece left becomes a sphere (a zero-length capsule) at the origin of
frame i. A prismatic joint's d piece is always kept (its length is ``q + d``).

URDF links (general chains) run the same way from origin i-1 to origin i, unless the
model gives the link its own capsules (``model.extras["link_capsules"][i]``: tuples
``(p, q, r)`` with ``p``, ``q`` in joint frame i, the frame fixed to link i; fitted to
the URDF's collision shapes or read from a geometry side file, see
:mod:`coopsim.fileio.urdf_geometry`): those ``"fit"`` capsules replace the pieces,
except where ``model.extras["along_joints"][i]`` keeps them too (a collision mesh that
could not be read). A link with an empty capsule list and no pieces has no collision
geometry. Two links of one such robot whose capsules overlap at the zero
configuration (shapes drawn touching, as in most URDFs) are never checked against each
other, like the "default" collision pairs a MoveIt setup disables; nor are two links
joined through a chain shorter than :data:`FIT_SELF_FACTOR` times their two radii
(a UR wrist's first and third links across the 9.5 cm second one: their capsules'
rounded ends reach past the flat ends of the link shells they enclose).

Tool and gripper
----------------
Modelled as one capsule of radius ``model.tool_radius`` from the origin of the last
DH frame n to the tool point (origin of ``frames[:, n] @ model.X_tool``) and on along
the tool's z axis by ``model.tool_length``. A capsule, not a box, because a gripper's
fingers sweep a round envelope as the roll joint turns. When that capsule has zero
length and is not wider than the last link it lies inside the last link and is
left out.

Object and environment
----------------------
``"box"`` and ``"plate"`` objects (size = full extents ``[lx, ly, lz]``) are oriented
boxes centred at the object origin. A ``"cylinder"`` (size = ``[radius, length]``,
axis = object z) is the exact solid cylinder (its distances come from
:mod:`coopsim.interference.solids`); the capsule on its axis segment, which encloses
it, only serves as a cheap lower bound. A ``"mesh"`` is the convex hull of its
vertices (conservative for a non-convex part: the hull contains it); its bounding
sphere is the cheap bound. The floor is the plane ``z = workcell.floor_z``; obstacles
are oriented boxes or meshes (their convex hulls, bounded by their bounding boxes).

Base pedestal
-------------
A robot standing above the floor (base z axis up, base origin higher than its
first link's radius) gets a pedestal: a capsule of the first link's radius from
the base origin straight down to the floor (:func:`pedestal_length`), reported as
``<robot>.base`` and counted as link 0 in the collision flags. It is checked
against obstacles, the object, other robots and the robot's own links beyond the
first; not against the floor it stands on. A URDF base link's collision shapes (and
those of links fixed to it) give capsules of kind ``"base"`` too
(``model.extras["base_capsules"]``, fixed in joint frame 0), checked by the same
rules.

Folded wrists
-------------
Two links i and j > i + 1 joined through a chain shorter than their two radii
(the Rhino's forearm and hand across its 0.95 cm wrist) overlap at the joint by
construction, so the pair as a whole is never checked. Instead the part of link
j beyond ``FOLD_START * (r_i + r_j)`` from its start (an extra, "self-only"
capsule) is checked against link i: with the hand at a right angle to the
forearm it is about ``r_i + r_j`` clear of it, and it meets the forearm when the
wrist folds back onto it.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from coopsim.errors import InputError

#: Piece lengths (m) at or below this count as zero.
LENGTH_TOL = 1e-9

TOOL = "tool"


@dataclass(frozen=True)
class CapsuleLayout:
    """Which capsules make up one robot model (independent of the configuration).

    link_names : ``n + 1`` names: the joint names for links 1..n, then ``"tool"``
    link : ``(K,)`` index of the link each capsule belongs to (0..n-1 links, n tool;
        the base pedestal counts as link 0)
    kind : ``(K,)`` ``"d"``, ``"a"``, ``"joint"`` (sphere), ``"tool"``, ``"base"`` (the
        pedestal) or ``"far"`` (the far part of another capsule, see ``self_only``)
    radius : ``(K,)`` capsule radii (m)
    link_length : ``(n + 1,)`` straight distance between the ends of each link (m;
        the tool's at the model's zero configuration)
    self_only : ``(K,)`` bool: a capsule used only against one other link of the same
        robot (``partner``): the part of capsule ``parent`` from fraction ``frac`` of its
        length on (module notes: folded wrists)
    parent, partner : ``(K,)`` int, -1 where not self-only
    frac : ``(K,)`` float, the start of the far part along the parent (0 elsewhere)
    pedestal : length (m) of the base pedestal capsule (0: none)
    local_p, local_q : ``(K, 3)`` ends of the ``"fit"`` capsules in joint frame
        ``link + 1`` and of a URDF base link's ``"base"`` capsules in joint frame 0 (NaN
        for other kinds), or None when there are none
    reach : ``(n + 1,)`` farthest distance (m) of a point of each link's capsules from
        the origin of its joint frame (the link's far end), or None: the radius
    reach_start : ``(n + 1,)`` the same from the link's start (origin of joint frame
        ``link``, on its own joint's axis), inf where not known (prismatic joints)
    self_skip : link index pairs ``(i, j)``, ``i < j``, never checked for self collision
    """

    link_names: tuple
    link: np.ndarray
    kind: tuple
    radius: np.ndarray
    link_length: np.ndarray
    self_only: np.ndarray = None
    parent: np.ndarray = None
    partner: np.ndarray = None
    frac: np.ndarray = None
    pedestal: float = 0.0
    local_p: np.ndarray | None = None
    local_q: np.ndarray | None = None
    reach: np.ndarray | None = None
    reach_start: np.ndarray | None = None
    self_skip: frozenset = frozenset()

    def capsule_name(self, c: int) -> str:
        """Name of capsule ``c`` in reports: its link's, or ``"base"`` for the pedestal."""
        return "base" if self.kind[c] == "base" else self.link_names[self.link[c]]

    @property
    def n_capsules(self) -> int:
        return len(self.link)

    @property
    def n_links(self) -> int:
        """Links including the tool (``n + 1``)."""
        return len(self.link_names)

    def link_radius(self, j: int) -> float:
        """Largest capsule radius of link ``j``."""
        return float(self.radius[self.link == j].max(initial=0.0))


def tool_offset(model) -> float:
    """Length (m) of the tool capsule: last DH frame to tool point, plus ``tool_length``."""
    return float(np.linalg.norm(np.asarray(model.X_tool)[:3, 3]) + model.tool_length)


#: A folded-wrist capsule starts this many times ``r_i + r_j`` from its link's start.
FOLD_START = 2.0

#: Links with fitted capsules joined through a chain shorter than this many times their
#: two radii are not checked for self collision (module notes).
FIT_SELF_FACTOR = 1.5


def pedestal_length(model, X_RB, floor_z) -> float:
    """Length (m) of the base pedestal of a robot at ``X_RB`` over a floor at ``floor_z``.

    A robot whose base frame's z axis points up (within 8 degrees) and whose base
    origin stands higher above the floor than its first link's radius gets a
    pedestal: a capsule of that radius straight down from the base origin, its
    lower end one radius above the floor (so it reaches the floor). Otherwise 0.
    """
    if floor_z is None or model.n == 0:
        return 0.0
    X = np.asarray(X_RB, dtype=float)
    r0 = float(np.asarray(model.link_radius, dtype=float)[0])
    height = float(X[2, 3]) - float(floor_z)
    if X[2, 2] < np.cos(np.deg2rad(8.0)) or height <= r0 + LENGTH_TOL:
        return 0.0
    return height - r0


def capsule_layout(model, pedestal: float = 0.0) -> CapsuleLayout:
    """The capsules of ``model`` (see the module notes for the rules); ``pedestal``
    (m, from :func:`pedestal_length`) adds the base pedestal."""
    n = model.n
    radius = np.asarray(model.link_radius, dtype=float)
    if radius.shape != (n,) or np.any(radius < 0) or not np.all(np.isfinite(radius)):
        raise InputError(f"link radii must be {n} finite values >= 0, got {radius.tolist()}",
                         "link_radius", model.source or None)
    if not (np.isfinite(model.tool_radius) and model.tool_radius >= 0):
        raise InputError(f"tool radius must be finite and >= 0, got {model.tool_radius}",
                         "tool.radius", model.source or None)
    links, kinds, radii = [], [], []
    rev = model.is_revolute
    fitted = model.extras.get("link_capsules") if model.extras else None
    along = model.extras.get("along_joints") if fitted is not None else None
    loc = {}
    for i in range(n):
        if fitted is None or along[i]:
            d_piece = ("d", (not rev[i]) or abs(model.d[i]) > LENGTH_TOL)
            a_piece = ("a", abs(model.a[i]) > LENGTH_TOL)
            order = (a_piece, d_piece) if model.modified else (d_piece, a_piece)
            pieces = [k for k, keep in order if keep] or ["joint"]
            for k in pieces:
                links.append(i)
                kinds.append(k)
                radii.append(radius[i])
        if fitted is not None:
            for p_loc, q_loc, r_fit in fitted[i]:
                loc[len(links)] = (p_loc, q_loc)
                links.append(i)
                kinds.append("fit")
                radii.append(float(r_fit))
    length_tool = tool_offset(model)
    if length_tool > LENGTH_TOL or model.tool_radius > (radius[-1] if n else 0.0):
        links.append(n)
        kinds.append(TOOL)
        radii.append(float(model.tool_radius))
    link_length = np.append(np.hypot(model.a, model.d), length_tool)
    K0 = len(links)
    parent, partner, frac = [-1] * K0, [-1] * K0, [0.0] * K0
    # folded wrists: links i < j - 1 joined through a chain shorter than r_i + r_j
    # touch at the joint by construction; the part of link j farther than
    # FOLD_START (r_i + r_j) from its start is checked against link i
    piece_len = []
    for c in range(K0):
        i, kind = links[c], kinds[c]
        if kind == "d":
            piece_len.append(abs(model.d[i]) if rev[i] else np.nan)
        elif kind == "a":
            piece_len.append(abs(model.a[i]))
        elif kind == TOOL:
            piece_len.append(length_tool)
        elif kind == "fit":
            piece_len.append(np.nan)             # no folded-wrist part
        else:
            piece_len.append(0.0)
    L = n + 1
    rad_link = [max([radii[c] for c in range(K0) if links[c] == j], default=0.0)
                for j in range(L)]
    for i in range(L):
        for j in range(i + 2, L):
            between = float(np.sum(link_length[i + 1:j]))
            if between > rad_link[i] + rad_link[j]:
                continue                       # checked as a whole (not adjacent)
            start = FOLD_START * (rad_link[i] + rad_link[j])
            caps = [c for c in range(K0) if links[c] == j]
            lens = [piece_len[c] for c in caps]
            if not caps or not np.all(np.isfinite(lens)) or sum(lens) <= start + LENGTH_TOL:
                continue
            acc = 0.0
            for c, ln in zip(caps, lens):
                if acc + ln > start + LENGTH_TOL:
                    links.append(j)
                    kinds.append("far")
                    radii.append(radii[c])
                    parent.append(c)
                    partner.append(i)
                    frac.append(max(0.0, (start - acc) / ln))
                acc += ln
    if pedestal > LENGTH_TOL:
        links.append(0)
        kinds.append("base")
        radii.append(float(radius[0]) if n else 0.0)
        parent.append(-1)
        partner.append(-1)
        frac.append(0.0)
    # the URDF base link's own capsules (fixed in joint frame 0): checked like the
    # pedestal (module notes), so never against the first link or the floor
    base_loc = {}
    for p_loc, q_loc, r_fit in ((model.extras or {}).get("base_capsules") or ()):
        base_loc[len(links)] = (p_loc, q_loc)
        links.append(0)
        kinds.append("base")
        radii.append(float(r_fit))
        parent.append(-1)
        partner.append(-1)
        frac.append(0.0)
    parent = np.array(parent, dtype=int)
    K = len(links)
    local_p = local_q = reach = reach_start = None
    skip = frozenset()
    if loc or base_loc:
        local_p, local_q = np.full((K, 3), np.nan), np.full((K, 3), np.nan)
        for c, (a, b) in (loc | base_loc).items():
            local_p[c], local_q[c] = a, b
        reach = np.zeros(n + 1)
        reach_start = np.full(n + 1, np.inf)
        for j in range(n + 1):
            own = [c for c in range(K) if links[c] == j and c not in base_loc]  # fixed
            r_j = max([radii[c] for c in own], default=0.0)
            far = [max(np.linalg.norm(local_p[c]), np.linalg.norm(local_q[c])) + radii[c]
                   for c in own if c in loc]
            reach[j] = max([r_j] + far)
            if j < n and rev[j] and getattr(model, "joint_T", None) is not None:
                # origin j (on the link's own joint axis) in joint frame j + 1: fixed
                T = np.asarray(model.joint_T[j], dtype=float)
                o = -T[:3, :3].T @ T[:3, 3]
                ends = [max(np.linalg.norm(local_p[c] - o), np.linalg.norm(local_q[c] - o))
                        + radii[c] for c in own if c in loc]
                pieces = [float(np.linalg.norm(o)) + radii[c] for c in own if c not in loc]
                reach_start[j] = max([r_j] + ends + pieces)
        skip = set(_touching_at_zero(model, links, kinds, radii, local_p, local_q, parent))
        # fitted capsules reach past their joints by up to their radius (rounded ends
        # around flat-ended link shells): links joined through a chain shorter than
        # FIT_SELF_FACTOR times their two radii are not checked against each other
        rl = [max([radii[c] for c in range(K) if links[c] == j], default=0.0)
              for j in range(n + 1)]
        for i in range(n + 1):
            for j in range(i + 2, n + 1):
                if float(np.sum(link_length[i + 1:j])) <= FIT_SELF_FACTOR * (rl[i] + rl[j]):
                    skip.add((i, j))
        skip = frozenset(skip)
    return CapsuleLayout(link_names=tuple(model.joint_names) + (TOOL,),
                         link=np.array(links, dtype=int), kind=tuple(kinds),
                         radius=np.array(radii, dtype=float), link_length=link_length,
                         self_only=parent >= 0, parent=parent,
                         partner=np.array(partner, dtype=int), frac=np.array(frac),
                         pedestal=float(pedestal) if pedestal > LENGTH_TOL else 0.0,
                         local_p=local_p, local_q=local_q, reach=reach,
                         reach_start=reach_start, self_skip=skip)



def workcell_layouts(workcell) -> list:
    """Each robot's :func:`capsule_layout` in ``workcell``, its pedestal down to the floor
    (:func:`pedestal_length`): the layouts the interference check uses."""
    return [capsule_layout(rp.model, pedestal_length(rp.model, rp.X_RB, workcell.floor_z))
            for rp in workcell.robots]

def _touching_at_zero(model, links, kinds, radii, local_p, local_q, parent):
    """Link pairs whose capsules overlap at the zero configuration (see module notes)."""
    from coopsim.interference.distance import segment_segment_distance
    from coopsim.robots.kinematics import joint_frames
    q0 = np.clip(np.zeros(model.n), model.q_min, model.q_max)
    frames = joint_frames(model, q0[None])
    lay = CapsuleLayout(link_names=tuple(model.joint_names) + (TOOL,),
                        link=np.array(links, dtype=int), kind=tuple(kinds),
                        radius=np.array(radii, dtype=float),
                        link_length=np.zeros(model.n + 1), parent=parent,
                        local_p=local_p, local_q=local_q)
    p, q = robot_capsules(model, frames, lay)
    out = set()
    K = len(links)
    for a in range(K):
        for b in range(a + 1, K):
            la, lb = links[a], links[b]
            if la == lb or kinds[a] in ("far", "base") or kinds[b] in ("far", "base"):
                continue
            dist = float(segment_segment_distance(p[:, a], q[:, a], p[:, b], q[:, b])[0])
            if dist < radii[a] + radii[b]:
                out.add((min(la, lb), max(la, lb)))
    return frozenset(out)


def _affine(F, v):
    """Frames ``F`` ``(..., 4, 4)`` applied to the local point ``v`` ``(3,)``:
    ``((R_0 v_0 + R_1 v_1) + R_2 v_2) + o`` with ``R_k`` the frames' columns, written out
    in this order so that the compiled kernel (``_native/interf.c``) gives the same bits."""
    return ((F[..., :3, 0] * v[0] + F[..., :3, 1] * v[1]) + F[..., :3, 2] * v[2]) + F[..., :3, 3]


def _tool_point(model):
    """The tool capsule's far end in the last joint frame: the tool point plus
    ``tool_length`` along the tool's z axis."""
    T = np.asarray(model.X_tool, dtype=float)
    return T[:3, 3] + model.tool_length * T[:3, 2]


def capsule_ends(model, layout: CapsuleLayout):
    """Each capsule's two ends as joint frames applied to fixed local points: what
    :func:`robot_capsules` computes, as the table the compiled kernel takes.

    Returns ``(fp, lp, fq, lq)``: ``fp``, ``fq`` ``(K,)`` int frame indices (0..n) and
    ``lp``, ``lq`` ``(K, 3)`` local points, so that ``p_k = F[fp_k] (lp_k)`` (see
    :func:`_affine`); a ``"far"`` capsule (``layout.parent >= 0``) is its parent's part
    from ``layout.frac`` on and has zeros here. Each product with a zero component is an
    exact zero, so the values equal :func:`robot_capsules` bit for bit.
    """
    n = model.n
    K = layout.n_capsules
    fp, fq = np.zeros(K, dtype=np.int32), np.zeros(K, dtype=np.int32)
    lp, lq = np.zeros((K, 3)), np.zeros((K, 3))
    for k, (i, kind) in enumerate(zip(layout.link, layout.kind)):
        i = int(i)
        if kind == "far":
            continue
        if kind == "base" and layout.local_p is not None and np.isfinite(layout.local_p[k, 0]):
            lp[k], lq[k] = layout.local_p[k], layout.local_q[k]     # a URDF base link's
        elif kind == "base":
            lq[k] = (0.0, 0.0, -layout.pedestal)
        elif kind == TOOL:
            fp[k] = fq[k] = n
            lq[k] = _tool_point(model)
        elif kind == "joint":
            fp[k] = fq[k] = i + 1
        elif kind == "fit":
            fp[k] = fq[k] = i + 1
            lp[k], lq[k] = layout.local_p[k], layout.local_q[k]
        else:
            if model.modified:
                fc, corner = i, (float(model.a[i]), 0.0, 0.0)
            else:
                fc, corner = i + 1, (-float(model.a[i]), 0.0, 0.0)
            first = (kind == "a") if model.modified else (kind == "d")
            if first:
                fp[k], fq[k], lq[k] = i, fc, corner
            else:
                fp[k], lp[k], fq[k] = fc, corner, i + 1
    return fp, lp, fq, lq


def robot_capsules(model, frames, layout: CapsuleLayout | None = None):
    """Capsule end points of one robot at every sample.

    Parameters
    ----------
    model : RobotModel
    frames : (N, n+1, 4, 4) ndarray
        Joint frames 0..n (in any common frame, e.g. the reference frame).
    layout : CapsuleLayout, optional
        From :func:`capsule_layout` (computed when not given).

    Returns
    -------
    p, q : (N, K, 3) ndarray
        Start and end points of the ``K`` capsules (m), in the frame of ``frames``.
    """
    layout = capsule_layout(model) if layout is None else layout
    frames = np.asarray(frames, dtype=float)
    n = model.n
    if frames.ndim != 4 or frames.shape[1:] != (n + 1, 4, 4):
        raise InputError(f"expected joint frames of shape (N, {n + 1}, 4, 4), got shape "
                         f"{frames.shape}", "frames")
    o = frames[:, :, :3, 3]                    # origins (N, n+1, 3)
    x = frames[:, :, :3, 0]
    N = frames.shape[0]
    K = layout.n_capsules
    p = np.empty((N, K, 3))
    q = np.empty((N, K, 3))
    for k, (i, kind) in enumerate(zip(layout.link, layout.kind)):
        if kind == "far":
            continue                           # after their parents, below
        if kind == "base" and layout.local_p is not None and np.isfinite(layout.local_p[k, 0]):
            F = frames[:, 0]                   # a URDF base link's capsule
            p[:, k] = _affine(F, layout.local_p[k])
            q[:, k] = _affine(F, layout.local_q[k])
            continue
        if kind == "base":
            p[:, k] = o[:, 0]
            q[:, k] = o[:, 0] - layout.pedestal * frames[:, 0, :3, 2]
            continue
        if kind == TOOL:
            p[:, k] = o[:, n]
            q[:, k] = _affine(frames[:, n], _tool_point(model))
            continue
        if kind == "joint":
            p[:, k] = q[:, k] = o[:, i + 1]
            continue
        if kind == "fit":
            F = frames[:, i + 1]
            p[:, k] = _affine(F, layout.local_p[k])
            q[:, k] = _affine(F, layout.local_q[k])
            continue
        # the corner between the two pieces of link i
        if model.modified:
            corner = o[:, i] + model.a[i] * x[:, i]
        else:
            corner = o[:, i + 1] - model.a[i] * x[:, i + 1]
        first = (kind == "a") if model.modified else (kind == "d")
        if first:
            p[:, k], q[:, k] = o[:, i], corner
        else:
            p[:, k], q[:, k] = corner, o[:, i + 1]
    if layout.parent is not None:
        for k in np.flatnonzero(layout.parent >= 0):
            c, f = layout.parent[k], layout.frac[k]
            p[:, k] = p[:, c] + f * (q[:, c] - p[:, c])
            q[:, k] = q[:, c]
    return p, q


@dataclass(frozen=True)
class ObjectGeometry:
    """The carried object's collision shape in the object frame P.

    kind : ``"box"`` (``half_extents`` (3,)) or ``"cylinder"`` (axis segment ``p``-``q``
        along the object z, ``radius``; the capsule on that segment encloses it and
        gives the cheap bound, the distances are the cylinder's own)
    """

    kind: str
    half_extents: np.ndarray | None = None
    p: np.ndarray | None = None
    q: np.ndarray | None = None
    radius: float = 0.0
    vertices: np.ndarray | None = None

    @property
    def extent(self) -> float:
        """Largest distance (m) of a point of the solid from the object origin."""
        if self.kind == "box":
            return float(np.linalg.norm(self.half_extents))
        if self.kind == "mesh":
            return float(np.linalg.norm(self.vertices, axis=1).max())
        return float(np.hypot(self.radius, np.linalg.norm(self.q)))


def object_geometry(obj) -> ObjectGeometry:
    """Collision shape of an :class:`~coopsim.planning.workcell.ObjectSpec`."""
    size = np.asarray(obj.size, dtype=float).ravel()
    shape = str(obj.shape).lower()
    if shape in ("box", "plate"):
        if size.shape != (3,) or np.any(size < 0) or not np.all(np.isfinite(size)):
            raise InputError(f"a {shape} needs size [lx, ly, lz] >= 0, got {size.tolist()}",
                             "object.size")
        return ObjectGeometry("box", half_extents=size / 2.0)
    if shape == "cylinder":
        if size.shape != (2,) or np.any(size < 0) or not np.all(np.isfinite(size)):
            raise InputError(f"a cylinder needs size [radius, length] >= 0, got {size.tolist()}",
                             "object.size")
        r, length = size
        half = np.array([0.0, 0.0, length / 2.0])
        return ObjectGeometry("cylinder", p=-half, q=half, radius=float(r))
    if shape == "mesh" and getattr(obj, "mesh", None) is not None:
        V = np.asarray(obj.mesh.vertices, dtype=float)
        c = 0.5 * (V.min(axis=0) + V.max(axis=0))
        R = float(np.linalg.norm(V - c, axis=1).max())
        # the bounding sphere is the "capsule" (p = q) that bounds it from below
        return ObjectGeometry("mesh", p=c, q=c.copy(), radius=R, vertices=V)
    raise InputError(f"unknown object shape {obj.shape!r}: use 'box', 'plate', 'cylinder' "
                     "or 'mesh'", "object.shape")
