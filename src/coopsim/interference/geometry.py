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
axis = object z) is APPROXIMATED by the capsule with the same axis segment (full
length) and radius: it contains the cylinder and adds at most one radius beyond
each flat end, so the check is conservative there. The floor is the plane
``z = workcell.floor_z``; obstacles are oriented boxes.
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
    link : ``(K,)`` index of the link each capsule belongs to (0..n-1 links, n tool)
    kind : ``(K,)`` ``"d"``, ``"a"``, ``"joint"`` (sphere) or ``"tool"``
    radius : ``(K,)`` capsule radii (m)
    link_length : ``(n + 1,)`` straight distance between the ends of each link (m;
        the tool's at the model's zero configuration)
    """

    link_names: tuple
    link: np.ndarray
    kind: tuple
    radius: np.ndarray
    link_length: np.ndarray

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


def capsule_layout(model) -> CapsuleLayout:
    """The capsules of ``model`` (see the module notes for the rules)."""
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
    for i in range(n):
        d_piece = ("d", (not rev[i]) or abs(model.d[i]) > LENGTH_TOL)
        a_piece = ("a", abs(model.a[i]) > LENGTH_TOL)
        order = (a_piece, d_piece) if model.modified else (d_piece, a_piece)
        pieces = [k for k, keep in order if keep] or ["joint"]
        for k in pieces:
            links.append(i)
            kinds.append(k)
            radii.append(radius[i])
    length_tool = tool_offset(model)
    if length_tool > LENGTH_TOL or model.tool_radius > (radius[-1] if n else 0.0):
        links.append(n)
        kinds.append(TOOL)
        radii.append(float(model.tool_radius))
    link_length = np.append(np.hypot(model.a, model.d), length_tool)
    return CapsuleLayout(link_names=tuple(model.joint_names) + (TOOL,),
                         link=np.array(links, dtype=int), kind=tuple(kinds),
                         radius=np.array(radii, dtype=float), link_length=link_length)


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
        if kind == TOOL:
            X_nT = frames[:, n] @ model.X_tool
            p[:, k] = o[:, n]
            q[:, k] = X_nT[:, :3, 3] + model.tool_length * X_nT[:, :3, 2]
            continue
        if kind == "joint":
            p[:, k] = q[:, k] = o[:, i + 1]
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
    return p, q


@dataclass(frozen=True)
class ObjectGeometry:
    """The carried object's collision shape in the object frame P.

    kind : ``"box"`` (``half_extents`` (3,)) or ``"capsule"`` (segment ``p``-``q``,
        ``radius``; the cylinder approximation)
    """

    kind: str
    half_extents: np.ndarray | None = None
    p: np.ndarray | None = None
    q: np.ndarray | None = None
    radius: float = 0.0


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
        return ObjectGeometry("capsule", p=-half, q=half, radius=float(r))
    raise InputError(f"unknown object shape {obj.shape!r}: use 'box', 'plate' or 'cylinder'",
                     "object.shape")
