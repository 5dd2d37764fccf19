"""Display data of a plan for the 3D viewer: subsampled, rounded, flat, JSON-able.

Everything here is SI (metres, seconds, radians); the page converts lengths to the
workcell file's unit for display. Poses are sent as the 12 numbers of the 3x4 matrix
``[R | p]`` in row order.
"""

from __future__ import annotations

import math
import re

import numpy as np

from coopsim.errors import InputError
from coopsim.planning.plan import PHASES, Plan
from coopsim.status import Status
from coopsim.spatial import check_shape

#: Decimal places kept for lengths (m) and rotation entries: 0.1 mm.
DECIMALS = 4

#: Automatic robot colours (``RobotPlacement.color`` is None). Red is left out: it marks
#: samples with a status bit set.
PALETTE = ("#1f77b4", "#2ca02c", "#9467bd", "#ff7f0e", "#17becf", "#8c564b", "#e377c2",
           "#bcbd22")

#: How the page names each phase.
PHASE_LABELS = {"home": "home", "single": "single operation", "cooperation": "cooperation",
                "release": "release", "retreat": "retreat", "return": "return"}

#: Timeline colour of each kind of violation (status bit name); the 3D view keeps red
#: for whatever is flagged.
STATUS_COLORS = {"UNREACHABLE": "#1d2430", "ORIENTATION_OUT_OF_REACH": "#7f7f7f",
                 "JOINT_LIMIT": "#ff7f0e", "JOINT_SPEED_LIMIT": "#d4b400",
                 "NEAR_SINGULAR": "#17becf", "COLLISION": "#e0162b",
                 "TORQUE_LIMIT": "#9467bd", "DISCONTINUITY": "#e377c2",
                 "JOINT_ACCEL_LIMIT": "#8c564b"}

_COLOR_RE = re.compile(r"^#[0-9a-fA-F]{6}$")


def display_indices(t, max_rate: float = 30.0) -> np.ndarray:
    """Indices of the samples shown at no more than ``max_rate`` samples per second.

    The shown samples are the ones nearest to an even grid of
    ``floor(duration * max_rate) + 1`` times over ``[t[0], t[-1]]`` (so the first and
    last samples are always shown); a plan already sparse enough is shown whole.

    Parameters
    ----------
    t : (N,) array_like
        Sample times (s), non-decreasing.
    max_rate : float
        Most samples per second to show (1/s), > 0.

    Returns
    -------
    (M,) int ndarray
        Increasing sample indices, ``M <= N``.
    """
    if not (isinstance(max_rate, (int, float, np.floating, np.integer))
            and math.isfinite(max_rate) and max_rate > 0):
        raise InputError(f"expected a finite number of samples per second > 0, got {max_rate!r}",
                         field="max_rate")
    t = np.asarray(t, dtype=float)
    N = len(t)
    if N == 0:
        raise InputError("the plan has no samples", field="t")
    duration = float(t[-1] - t[0])
    M = int(math.floor(duration * max_rate + 1e-9)) + 1
    if M >= N:
        return np.arange(N)
    grid = np.linspace(t[0], t[-1], M)
    idx = np.clip(np.searchsorted(t, grid), 1, N - 1)
    nearer_left = (grid - t[idx - 1]) <= (t[idx] - grid)
    return np.unique(np.where(nearer_left, idx - 1, idx))


def bin_starts(shown: np.ndarray, N: int) -> np.ndarray:
    """Start index of the run of samples each shown sample stands for (midpoint rule)."""
    starts = np.empty(len(shown), dtype=np.intp)
    starts[0] = 0
    starts[1:] = (shown[:-1] + shown[1:] + 1) // 2
    return starts


def or_bins(values: np.ndarray, starts: np.ndarray) -> np.ndarray:
    """Bitwise OR of ``values`` ``(N,)`` over the runs beginning at ``starts``."""
    return np.bitwise_or.reduceat(np.asarray(values, dtype=np.int64), starts)


def _r(a) -> list:
    """Round to 0.1 mm, drop negative zeros, flatten: a small JSON list."""
    return (np.round(np.asarray(a, dtype=float), DECIMALS) + 0.0).ravel().tolist()


def _mesh_data(mesh) -> dict:
    """A mesh for the viewer: ``vertices`` flat ``[x0, y0, z0, ...]`` (m, 0.1 mm), ``faces``
    flat vertex indices, drawn as they are (the viewer computes the normals)."""
    return {"vertices": _r(mesh.vertices),
            "faces": np.asarray(mesh.faces, dtype=np.int64).ravel().tolist()}


def _pose12(X) -> list:
    """``(..., 4, 4)`` transforms -> flat list of their ``[R | p]`` rows."""
    return _r(np.asarray(X)[..., :3, :4])


def link_polylines(frames, a, modified: bool, X_tool, tool_length: float = 0.0) -> np.ndarray:
    """Points of the polyline that draws an arm: frame origins and DH elbows.

    Link i runs from origin i-1 along ``z_{i-1}`` by ``d_i`` and then along ``x_i`` by
    ``a_i`` (standard DH), or along ``x_{i-1}`` by ``a_{i-1}`` and then along ``z_i`` by
    ``d_i`` (modified DH). The elbow point is computed from the constant ``a`` only, so it
    also holds for prismatic joints. The last point is the tool frame's origin, or, when
    ``X_tool`` has no offset, origin n moved ``tool_length`` along ``z_n``.

    Parameters
    ----------
    frames : (N, n+1, 4, 4) array_like
        Joint frames 0..n (any common frame, e.g. the reference frame), m.
    a : (n,) array_like
        DH link lengths (m); for modified DH row i holds ``a_{i-1}``.
    modified : bool
        Modified (Craig) DH convention.
    X_tool : (4, 4) array_like
        Tool frame in frame n.
    tool_length : float
        Drawn tool length beyond frame n (m), used when ``X_tool`` has no offset.

    Returns
    -------
    (N, 2n+2, 3) ndarray
        ``[o_0, e_1, o_1, e_2, o_2, ..., e_n, o_n, tool]`` in the frames' frame (m).
    """
    F = np.asarray(frames, dtype=float)
    N, n1 = F.shape[:2]
    n = n1 - 1
    a = np.asarray(a, dtype=float)
    o = F[:, :, :3, 3]                       # (N, n+1, 3) origins
    x = F[:, :, :3, 0]                       # x axes
    if modified:
        elbows = o[:, :-1] + a[None, :, None] * x[:, :-1]
    else:
        elbows = o[:, 1:] - a[None, :, None] * x[:, 1:]
    X_tool = np.asarray(X_tool, dtype=float)
    if np.linalg.norm(X_tool[:3, 3]) > 0 or tool_length <= 0:
        tool = (F[:, n] @ X_tool)[:, :3, 3]
    else:
        tool = o[:, n] + tool_length * F[:, n, :3, 2]
    pts = np.empty((N, 2 * n + 2, 3))
    pts[:, 0] = o[:, 0]
    pts[:, 1:2 * n:2] = elbows
    pts[:, 2:2 * n + 1:2] = o[:, 1:]
    pts[:, 2 * n + 1] = tool
    return pts


def _color(value, index: int) -> str:
    if value is None:
        return PALETTE[index % len(PALETTE)]
    if not isinstance(value, str) or not _COLOR_RE.match(value):
        raise InputError(f"expected a colour like '#1f77b4', got {value!r}",
                         field=f"robots[{index}].color")
    return value.lower()


def _collision_masks(plan: Plan, index: int, N: int, n: int):
    """Per-sample bit mask of the links in collision (bit j = link j; bit n = tool)."""
    inter = plan.interference
    links = getattr(inter, "collision_links", None) if inter is not None else None
    if links is None:
        return None
    try:
        m = np.asarray(links[index], dtype=bool)
    except (IndexError, KeyError, TypeError):
        return None
    if m.ndim != 2 or m.shape[0] != N:
        raise InputError(f"expected ({N}, n_links) booleans, got shape {m.shape}",
                         field=f"interference.collision_links[{index}]")
    m = m[:, :min(m.shape[1], 62)]
    return (m.astype(np.int64) << np.arange(m.shape[1], dtype=np.int64)).sum(axis=1)


def _object_corners(obj) -> np.ndarray:
    """Corners ``(8, 3)`` of the object's bounding box in its own frame (m)."""
    size = np.asarray(obj.size, dtype=float).ravel()
    mesh = getattr(obj, "mesh", None)
    if obj.shape == "mesh" and mesh is not None:
        V = np.asarray(mesh.vertices, dtype=float)
        lo, hi = V.min(axis=0), V.max(axis=0)
    elif obj.shape == "cylinder":
        hi = np.array([size[0], size[0], size[1] / 2])
        lo = -hi
    else:
        hi = size[:3] / 2
        lo = -hi
    g = np.array(np.meshgrid([0, 1], [0, 1], [0, 1])).reshape(3, -1).T
    return lo + g * (hi - lo)


def saved_distances(plan: Plan):
    """``(min_distance (N,), threshold)`` (m) of the plan's interference check, or None
    when no check ran (or a saved plan has no distances of the plan's length)."""
    inter = plan.interference
    md = getattr(inter, "min_distance", None) if inter is not None else None
    if md is None:
        return None
    md = np.asarray(md, dtype=float)
    if md.shape != (len(plan.t),):
        return None
    return md, float(getattr(inter, "threshold", 0.0) or 0.0)


def _interference_data(plan: Plan, shown: np.ndarray, starts: np.ndarray):
    """The interference check at the shown samples: the smallest distance (m, None where
    nothing was checked), its pair and the pair's witness points; per shown sample
    whether any sample it stands for is below the threshold. None without a check."""
    got = saved_distances(plan)
    if got is None:
        return None
    md, thr = got
    inter = plan.interference
    N = len(plan.t)
    pair = getattr(inter, "pair", None)
    names = getattr(inter, "pair_names", None)
    W = getattr(inter, "witness", None)
    pair = (np.full(N, -1) if pair is None or names is None
            else np.asarray(pair, dtype=np.int64).reshape(-1))
    if pair.shape != (N,):
        pair = np.full(N, -1)
    d = md[shown]
    fin = np.isfinite(d)
    below = or_bins((md < thr).astype(np.int64), starts)
    out = {"threshold": round(thr, 6),
           "min_distance": [round(float(v), 6) if f else None for v, f in zip(d, fin)],
           "below": below.tolist(),
           "pair_names": [] if names is None else [[str(a), str(b)] for a, b in names],
           "pair": np.where(fin, pair[shown], -1).tolist(),
           "witness": None}
    if W is not None:
        W = np.asarray(W, dtype=float)
        if W.shape == (N, 2, 3):
            # rounded to the micrometre; a coordinate that does not stay a number then
            # (beyond 1e302 m: no witness point is) is none
            with np.errstate(over="ignore", invalid="ignore"):
                w = np.round(W[shown], 6) + 0.0
            ok = fin & np.all(np.isfinite(w), axis=(1, 2))
            out["witness"] = np.where(ok[:, None, None], w, 0.0).ravel().tolist()
            out["has_witness"] = ok.tolist()
    return out


def viewer_data(plan: Plan, max_rate: float = 30.0, title: str | None = None) -> dict:
    """The display data of ``plan`` for the 3D viewer (a JSON-able dict).

    The plan is subsampled to at most ``max_rate`` samples per second
    (:func:`display_indices`); each shown sample's status bits and links in collision are
    the OR over the samples it stands for, so short violations stay visible. Lengths are
    rounded to 0.1 mm.

    Parameters
    ----------
    plan : Plan
        The planned task; the joint frames of the shown samples are computed from ``q``
        (:meth:`Plan.joint_frames_at`), never all of them.
    max_rate : float
        Most samples per second to show (1/s).
    title : str, optional
        Page title; defaults to the task (or workcell) name.

    Returns
    -------
    dict
        Static data (robots, colours, radii, bases, object, floor, obstacles, names of
        phases and status bits) and per shown sample: ``t`` (M,), ``phase`` (M,),
        ``object_pose`` (M*12,), per robot ``points`` (M*(2n+2)*3,), ``tool`` (M*12,),
        ``status`` (M,), ``collision`` (M,) or None; robots with visual meshes (URDF)
        ``meshes``: ``set`` (index into ``mesh_sets``), ``frames`` (the joint frame of
        each mesh of the set), ``poses`` (M*len(frames)*12 float32, base64); ``mesh_sets``:
        lists of packed meshes (:func:`coopsim.viz._meshes.encode_mesh`).
    """
    wc = plan.workcell
    t = np.asarray(plan.t, dtype=float)
    N = len(t)
    if len(plan.robots) != len(wc.robots):
        raise InputError(f"the plan has {len(plan.robots)} robot trajectories but the workcell "
                         f"has {len(wc.robots)} robots", field="robots")
    shown = display_indices(t, max_rate)
    starts = bin_starts(shown, N)
    X_RP = check_shape(plan.X_RP, (4, 4), "X_RP")
    if X_RP.shape[0] != N:
        raise InputError(f"expected {N} object poses, got {X_RP.shape[0]}", field="X_RP")

    robots = []
    all_pts = [X_RP[shown, :3, 3]]
    from coopsim.fileio.urdf_geometry import robot_meshes
    from coopsim.viz._meshes import encode_mesh, encode_poses
    mesh_keys, mesh_sets = robot_meshes([rp.model for rp in wc.robots])
    for i, (rp, tr) in enumerate(zip(wc.robots, plan.robots)):
        m = rp.model
        n = m.n
        q = check_shape(tr.q, (n,), f"robots[{i}].q")
        if q.shape[0] != N:
            raise InputError(f"expected {N} samples, got {q.shape[0]}",
                             field=f"robots[{i}].q")
        F = plan.joint_frames_at(i, shown)
        pts = link_polylines(F, m.a, m.modified, m.X_tool, m.tool_length)
        X_RT = F[:, n] @ m.X_tool
        all_pts.append(pts.reshape(-1, 3))
        link_r = np.asarray(m.link_radius, dtype=float)
        tool_r = float(m.tool_radius) if m.tool_radius > 0 else 0.6 * float(link_r[-1])
        # segment 2i and 2i+1 belong to link i; the last one to the tool
        seg_r = np.append(np.repeat(link_r, 2), tool_r)
        seg_link = np.append(np.repeat(np.arange(n), 2), n)
        # joint sphere at origin k sits between link k and link k+1 (origin n: the wrist)
        joint_r = 1.15 * np.maximum(np.append(link_r[:1], link_r), np.append(link_r, tool_r))
        grip = max(tool_r, 0.005)
        status = or_bins(tr.status, starts)
        coll = _collision_masks(plan, i, N, n)
        X_RB = np.asarray(rp.X_RB, dtype=float)
        robots.append({
            "name": str(rp.name),
            "model": str(m.name),
            "color": _color(rp.color, i),
            "n": n,
            "base": _pose12(X_RB),
            "base_radius": round(2.0 * float(link_r[0]), DECIMALS),
            "base_height": round(max(0.4 * float(link_r[0]), 0.005), DECIMALS),
            "segment_radius": _r(seg_r),
            "segment_link": seg_link.tolist(),
            "tool_link": n,
            "joint_points": list(range(0, 2 * n + 1, 2)),
            "joint_radius": _r(joint_r),
            "link_radius": _r(link_r),
            "tool_radius": round(float(m.tool_radius), DECIMALS),
            "tool_length": round(float(m.tool_length), DECIMALS),
            "gripper": {"width": round(1.6 * grip, DECIMALS), "span": round(4.0 * grip, DECIMALS),
                        "thickness": round(0.6 * grip, DECIMALS),
                        "finger": round(2.5 * grip, DECIMALS)},
            "points": _r(pts),
            "tool": _pose12(X_RT),
            "status": status.tolist(),
            "collision_bit": int(Status.COLLISION),
            "collision": None if coll is None else or_bins(coll, starts).tolist(),
        })
        if mesh_keys[i] >= 0:       # visual meshes, each moved by one joint frame's pose
            ks = [k for k, _, _ in mesh_sets[mesh_keys[i]]]
            robots[-1]["meshes"] = {"set": mesh_keys[i], "frames": ks,
                                    "poses": encode_poses(F[:, ks])}
        all_pts.append(X_RB[None, :3, 3])

    obj = wc.object
    # the object along its path: its bounding box's corners at every shown sample
    oc = _object_corners(obj)
    all_pts.append((np.einsum("nij,kj->nki", X_RP[shown, :3, :3], oc)
                    + X_RP[shown, None, :3, 3]).reshape(-1, 3))
    obstacles = []
    for ob in wc.obstacles:
        he = np.asarray(ob.half_extents, dtype=float)
        X = np.asarray(ob.X_RO, dtype=float)
        entry = {"name": str(ob.name), "pose": _pose12(X), "half_extents": _r(he)}
        mesh = getattr(ob, "mesh", None)
        if mesh is not None:
            entry["mesh"] = _mesh_data(mesh)
            corners = np.asarray(mesh.vertices, dtype=float)
        else:
            corners = np.array(np.meshgrid([-1, 1], [-1, 1], [-1, 1])).reshape(3, -1).T * he
        obstacles.append(entry)
        all_pts.append(corners @ X[:3, :3].T + X[:3, 3])
    P = np.concatenate(all_pts, axis=0)
    lo, hi = P.min(axis=0), P.max(axis=0)
    # the links' and base plates' thickness around the robots' axes
    pad = max([2.0 * float(np.max(rp.model.link_radius, initial=0.0)) for rp in wc.robots],
              default=0.0)
    R = np.concatenate([np.asarray(r["points"]).reshape(-1, 3) for r in robots]
                       + [np.zeros((0, 3))])
    if len(R):
        lo = np.minimum(lo, R.min(axis=0) - pad)
        hi = np.maximum(hi, R.max(axis=0) + pad)
    if wc.floor_z is not None:
        lo[2] = min(lo[2], wc.floor_z)

    units = wc.units
    name = plan.task_name or wc.name or "plan"
    phase = np.asarray(plan.phase)[shown].astype(int)
    return {
        "format": "coopsim-viewer/1",
        "title": str(title) if title is not None else f"{name} — coopsim",
        "task": str(plan.task_name),
        "workcell": str(wc.name),
        "units": {"length": units.length, "length_factor": units.length_factor,
                  "angle": units.angle},
        "n_samples": int(N),
        "n_shown": int(len(shown)),
        "max_rate": float(max_rate),
        "duration": round(float(t[-1] - t[0]), DECIMALS),
        "phases": list(PHASES),
        "phase_labels": dict(PHASE_LABELS),
        "status_bits": [{"name": s.name, "bit": int(s),
                         "color": STATUS_COLORS.get(s.name, "#e0162b")} for s in Status],
        "interference": _interference_data(plan, shown, starts),
        "floor_z": None if wc.floor_z is None else round(float(wc.floor_z), DECIMALS),
        "bounds": _r(np.concatenate([lo, hi])),
        "object": dict({"name": str(obj.name), "shape": str(obj.shape), "size": _r(obj.size)},
                       **({} if getattr(obj, "mesh", None) is None
                          else {"mesh": _mesh_data(obj.mesh)})),
        "obstacles": obstacles,
        "sample_index": shown.tolist(),
        "t": _r(t[shown]),
        "phase": phase.tolist(),
        "object_pose": _pose12(X_RP[shown]),
        "robots": robots,
        "mesh_sets": [[dict(encode_mesh(V, Fc), frame=int(k)) for k, V, Fc in st]
                      for st in mesh_sets],
    }
