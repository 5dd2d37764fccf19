"""Link geometry of URDF robots: collision capsules, mesh paths, the geometry side file.

Collision capsules
------------------
Each URDF link with ``<collision>`` shapes gets one capsule fitted around all of them
(:func:`coopsim.interference.fit.fit_capsule`: boxes by their corners, spheres
exactly, cylinders by circumscribed rim polygons, meshes by their vertices), expressed
in the kernel frame of the moving link it is fixed to (link ``i`` of the model, frame
``i + 1`` of the joint frames; links fixed to it by fixed joints, such as ``tool0``,
add their own capsules). A moving link none of whose links has a collision shape
keeps the capsule along its joints (from joint ``i`` to joint ``i + 1``) with the
radius of its visual primitives or :data:`coopsim.fileio.urdf.DEFAULT_LINK_RADIUS`.
The chain's base link (and the links fixed to it) gets capsules fitted the same way,
in joint frame 0 (:func:`base_capsules`); the interference check treats them as the
base pedestal (never against the first link or the floor).

A collision mesh that cannot be found or read gives one warning naming it, and its
link falls back to that capsule along its joints: kinematics and dynamics never need
meshes.

Mesh paths
----------
``package://NAME/rest`` is looked up, in this order, in each folder of
``package_dirs``, of ``ROS_PACKAGE_PATH``, and the URDF's own folder and its parents:
``DIR/NAME/rest``, or ``DIR/rest`` when the folder itself is named ``NAME``.
``file:///abs/path`` is that path; any other name is relative to the URDF's folder.

Side file
---------
``ROBOT.geometry.yaml`` next to ``ROBOT.urdf`` (or the file given as ``geometry:`` in
a task's robot entry / ``load_model(..., geometry=...)``) replaces the shapes of named
links; see docs/urdf.md::

    units: {length: m}            # optional (m, mm, cm, in)
    links:
      upper_arm_link: {from: [0, 0, 0.136], to: [0.425, 0, 0.136], radius: 0.06}
      forearm_link:                                 # several capsules
        - {from: [0, 0, 0], to: [0.392, 0, 0], radius: 0.05}
        - {from: [0, 0, 0.02], to: [0, 0, 0.02], radius: 0.06}   # a sphere
      ee_link: none                                  # no collision geometry

Points are in the URDF link's own frame.
"""

from __future__ import annotations

import hashlib
import math
import os
import warnings
from dataclasses import dataclass
from pathlib import Path
from urllib.parse import unquote, urlparse

import numpy as np

from coopsim.errors import InputError, printable
from coopsim.fileio._paths import exists, is_file

#: Bytes of one mesh file at most (collision and visual).
MAX_MESH_BYTES = 256 << 20


class GeometryWarning(UserWarning):
    """A link's geometry could not be read; the model falls back to simpler geometry."""


def package_search_dirs(urdf_path, package_dirs=None) -> list[Path]:
    """Folders searched for ``package://NAME/...``: ``package_dirs``, then
    ``ROS_PACKAGE_PATH``, then the URDF's own folder and its parents."""
    out = [Path(p) for p in (package_dirs or ())]
    out += [Path(p) for p in os.environ.get("ROS_PACKAGE_PATH", "").split(os.pathsep) if p]
    p = Path(urdf_path).resolve().parent
    out += [p, *p.parents]
    return out


def resolve_mesh_path(filename: str, urdf_path, search_dirs) -> Path | None:
    """The file a URDF mesh name refers to (see the module notes), or None."""
    name = str(filename).strip()
    if name.startswith("package://"):
        rest = name[len("package://"):]
        pkg, _, sub = rest.partition("/")
        if not pkg or not sub:
            return None
        for d in search_dirs:
            for cand in (Path(d) / pkg / sub, Path(d) / sub if Path(d).name == pkg else None):
                if cand is not None and is_file(cand):
                    return cand
        return None
    if name.startswith("file://"):
        p = Path(unquote(urlparse(name).path))
    else:
        p = Path(name)
        if not p.is_absolute():
            p = Path(urdf_path).resolve().parent / p
    # a FIFO, a device or a folder is returned too: read_mesh names what it is
    return p if exists(p) else None


class MeshError(Exception):
    """A mesh that cannot be used (the message names it)."""


def read_mesh(path: Path, scale=None):
    """``(vertices (m, 3), faces (k, 3))`` of a mesh file through trimesh (a scene's
    geometries merged with their transforms), times ``scale``."""
    import stat
    try:
        st = path.stat()
    except OSError as exc:
        raise MeshError(f"cannot read it: {exc.strerror or exc}") from None
    if not stat.S_ISREG(st.st_mode):        # never opened: a FIFO blocks, /dev/zero is endless
        from coopsim.fileio.yamlsrc import _kind_of
        raise MeshError(f"is {_kind_of(st.st_mode)}"
                        f", not a regular file")
    size = st.st_size
    if size > MAX_MESH_BYTES:
        raise MeshError(f"{size} bytes, more than {MAX_MESH_BYTES}")
    try:
        import trimesh
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            mesh = trimesh.load(str(path), force="mesh", process=False)
    except Exception as exc:          # trimesh raises many kinds on bad or unknown files
        first = str(exc).splitlines()[0] if str(exc) else "unreadable"
        raise MeshError(f"cannot read it: {type(exc).__name__}: {first}") from None
    V = np.asarray(getattr(mesh, "vertices", np.zeros((0, 3))), dtype=float).reshape(-1, 3)
    F = np.asarray(getattr(mesh, "faces", np.zeros((0, 3))), dtype=np.int64).reshape(-1, 3)
    if len(V) == 0 or not np.all(np.isfinite(V)):
        raise MeshError("no vertices" if len(V) == 0 else "vertices that are not finite")
    if scale is not None:
        V = V * np.asarray(scale, dtype=float)
    return V, F


@dataclass
class MeshResolver:
    """Finds and reads the meshes of one URDF; warns once per missing or bad mesh."""

    urdf_path: Path
    search_dirs: list
    src_name: str
    warned: set = None

    def __post_init__(self):
        self.warned = set()

    def load(self, filename: str, scale, line, link: str, why: str):
        """Vertices and faces, or None after a warning (once per file name)."""
        p = resolve_mesh_path(filename, self.urdf_path, self.search_dirs)
        try:
            if p is None:
                raise MeshError("not found (package:// through package_dirs, "
                                "ROS_PACKAGE_PATH and the URDF's folders)"
                                if str(filename).startswith("package://") else "not found")
            return read_mesh(p, scale)
        except MeshError as exc:
            if filename not in self.warned:
                self.warned.add(filename)
                where = f"{self.src_name}:{line}" if line else self.src_name
                warnings.warn(f"{printable(where)}: link {link!r}: mesh "
                              f"{printable(repr(str(filename)), 160)} {exc}; {why}",
                              GeometryWarning, stacklevel=4)
            return None


def _origin(el):
    from coopsim.robots.chain import transform
    o = el.find("origin")
    if o is None:
        return np.eye(4)
    xyz = [float(v) for v in (o.get("xyz") or "0 0 0").split()]
    rpy = [float(v) for v in (o.get("rpy") or "0 0 0").split()]
    return transform(xyz, rpy)


def _scale(shape):
    s = shape.get("scale")
    return None if s is None else np.array([float(v) for v in s.split()])


def collision_capsule(link_el, X_F_L, resolver: MeshResolver,
                      why: str = "the link falls back to a capsule along its joints"):
    """One capsule ``(p, q, r)`` in frame F around the link's collision shapes (``X_F_L``:
    the link frame in F); ``None`` when it has none; ``"missing"`` when a mesh could not
    be read (the caller falls back)."""
    from coopsim.interference.fit import fit_capsule, primitive_balls
    from coopsim.interference.fit import capsule_volume
    P, R, axes = [], [], []
    P2, R2 = [], []            # cylinders as balls at their ends (exact along their axis)
    shapes = link_el.findall("collision")
    if not shapes:
        return None
    for g in shapes:
        X = X_F_L @ _origin(g)
        shape = g.find("geometry")[0]
        tag = shape.tag
        if tag == "box":
            b = primitive_balls("box", X, size=[float(v) for v in shape.get("size").split()])
        elif tag == "sphere":
            b = primitive_balls("sphere", X, radius=float(shape.get("radius")))
        elif tag == "cylinder":
            b = primitive_balls("cylinder", X, radius=float(shape.get("radius")),
                                length=float(shape.get("length")))
            b2 = primitive_balls("cylinder_ends", X, radius=float(shape.get("radius")),
                                 length=float(shape.get("length")))
        else:
            mesh = resolver.load(shape.get("filename"), _scale(shape), shape.sourceline,
                                 link_el.get("name"), why)
            if mesh is None:
                return "missing"
            b = primitive_balls("mesh", X, vertices=mesh[0])
        P.append(b[0])
        R.append(b[1])
        axes += b[2]
        b2 = b if tag != "cylinder" else b2
        P2.append(b2[0])
        R2.append(b2[1])
    p, q, r = fit_capsule(np.concatenate(P), np.concatenate(R), axes)
    if any(g.find("geometry")[0].tag == "cylinder" for g in shapes):
        # both forms enclose every shape: keep the smaller capsule
        p2, q2, r2 = fit_capsule(np.concatenate(P2), np.concatenate(R2), axes)
        if capsule_volume(p2, q2, r2) <= capsule_volume(p, q, r):
            p, q, r = p2, q2, r2
    return p, q, float(r)


def base_capsules(base_group, X_0_base, links_el, overrides, resolver) -> tuple:
    """The capsules ``(p, q, r)`` in joint frame 0 of the chain's base link and the links
    fixed to it (``base_group``: ``(link name, its frame in the base link's frame)``):
    one fitted around each link's collision shapes, or the side file's. A link without
    shapes, or whose mesh cannot be read (one warning), adds none."""
    out = []
    for lk, X in base_group:
        X_0_lk = X_0_base @ X
        if lk in overrides:
            for a, b, rc in overrides[lk]:
                out.append((X_0_lk[:3, :3] @ a + X_0_lk[:3, 3],
                            X_0_lk[:3, :3] @ b + X_0_lk[:3, 3], float(rc)))
            continue
        c = collision_capsule(links_el[lk], X_0_lk, resolver, "the base link is not "
                              "checked for collisions")
        if c is not None and not isinstance(c, str):
            out.append(c)
    return tuple((np.asarray(p, float), np.asarray(q, float), float(r)) for p, q, r in out)


# --- the side file ---------------------------------------------------------------------

def side_file_for(urdf_path) -> Path | None:
    """``ROBOT.geometry.yaml`` next to ``ROBOT.urdf`` / ``ROBOT.urdf.xacro`` /
    ``ROBOT.xacro``, when it exists."""
    p = Path(urdf_path)
    stem = p.name
    for suf in (".urdf.xacro", ".xacro", ".urdf"):
        if stem.lower().endswith(suf):
            stem = stem[: -len(suf)]
            break
    cand = p.with_name(stem + ".geometry.yaml")
    return cand if is_file(cand) else None


def _vec3(value, src, path):
    if not isinstance(value, list) or len(value) != 3:
        raise src.error(f"expected a point [x, y, z], got {printable(repr(value), 60)}", path)
    from coopsim.fileio.yamlsrc import check_number
    out = []
    for k, v in enumerate(value):
        try:
            out.append(check_number(v))
        except ValueError as exc:
            raise src.error(str(exc), f"{path}[{k}]") from None
    return np.array(out)


def read_side_file(path, link_names) -> dict:
    """``{link name: [(p, q, r), ...]}`` (points in the URDF link's frame, m; an empty
    list for ``none``) from a geometry side file; ``link_names``: the links it may name.
    Errors are one line naming the file, the line and the field."""
    from coopsim.units import Units
    from coopsim.fileio.yamlsrc import check_number, load_yaml
    data, src = load_yaml(path)
    if not isinstance(data, dict):
        raise src.error("expected a mapping with 'links:' (and optionally 'units:')", "")
    extra = sorted(set(data) - {"links", "units"})
    if extra:
        raise src.error(f"unknown field {extra[0]!r} (links, units)", str(extra[0]))
    L = 1.0
    if data.get("units") is not None:
        u = data["units"]
        if not isinstance(u, dict) or set(u) - {"length"}:
            raise src.error("units: give {length: m|mm|cm|in}", "units")
        try:
            L = Units.from_mapping({"length": u.get("length", "m")}, "units", src.name) \
                .length_factor
        except InputError as exc:
            raise src.error(exc.message, "units.length") from None
    links = data.get("links")
    if not isinstance(links, dict) or not links:
        raise src.error("expected 'links:' mapping link names to capsules or none", "links")
    out = {}
    for name, spec in links.items():
        p = f"links.{name}"
        if name not in link_names:
            known = ", ".join(sorted(link_names)[:10])
            raise src.error(f"{printable(repr(name), 80)} is not a link of the chain "
                            f"(links: {known}{' ...' if len(link_names) > 10 else ''})", p)
        if spec is None or (isinstance(spec, str) and spec.strip().lower() == "none"):
            out[name] = []
            continue
        items = spec if isinstance(spec, list) else [spec]
        caps = []
        for k, c in enumerate(items):
            pk = f"{p}[{k}]" if isinstance(spec, list) else p
            if not isinstance(c, dict):
                raise src.error(f"expected a capsule {{from: [x, y, z], to: [x, y, z], "
                                f"radius: r}} or none, got {printable(repr(c), 60)}", pk)
            bad = sorted(set(c) - {"from", "to", "radius"})
            if bad:
                raise src.error(f"unknown field {bad[0]!r} (from, to, radius)", f"{pk}.{bad[0]}")
            for key in ("from", "to", "radius"):
                if key not in c:
                    raise src.error(f"missing {key!r} (a capsule is from, to, radius)", pk)
            a = _vec3(c["from"], src, f"{pk}.from") * L
            b = _vec3(c["to"], src, f"{pk}.to") * L
            try:
                r = check_number(c["radius"])
            except ValueError as exc:
                raise src.error(str(exc), f"{pk}.radius") from None
            if r <= 0:
                raise src.error(f"radius must be > 0, got {r:g}", f"{pk}.radius")
            caps.append((a, b, r * L))
        out[name] = caps
    return out


# --- visual shapes (drawn by the viewer) -------------------------------------------------

def visual_specs(groups, links_el) -> tuple:
    """The ``<visual>`` shapes of the links, placed in joint frames: ``groups`` is
    ``[(k, [(link name, its frame in joint frame k), ...]), ...]``. Returns dicts with
    ``frame``, ``link``, ``X`` (4 x 4, the shape in frame k), ``tag``, the shape's
    numbers, ``filename`` / ``scale`` / ``line`` for meshes. No file is read here."""
    out = []
    for k, items in groups:
        for lk, X_k_lk in items:
            for g in links_el[lk].findall("visual"):
                shape = g.find("geometry")[0]
                d = {"frame": int(k), "link": lk, "X": X_k_lk @ _origin(g), "tag": shape.tag,
                     "line": shape.sourceline}
                if shape.tag == "box":
                    d["size"] = [float(v) for v in shape.get("size").split()]
                elif shape.tag == "sphere":
                    d["radius"] = float(shape.get("radius"))
                elif shape.tag == "cylinder":
                    d["radius"] = float(shape.get("radius"))
                    d["length"] = float(shape.get("length"))
                else:
                    d["filename"] = shape.get("filename")
                    s = _scale(shape)
                    d["scale"] = None if s is None else s.tolist()
                out.append(d)
    return tuple(out)


def visual_meshes(model) -> list:
    """The model's visual shapes as triangle meshes: ``[(frame k, vertices (m, 3) in
    joint frame k (m), faces (f, 3))]``, one per joint frame that carries any; a mesh
    that cannot be found or read warns once and is left out (its link is then drawn as
    capsules). Empty for models without URDF visuals."""
    ex = model.extras or {}
    if "visual_meshes" in ex:                 # a plan.json's stored meshes
        return list(ex["visual_meshes"])
    specs = ex.get("visual_specs") or ()
    if not specs:
        return []
    cache = ex.setdefault("_cache", {}) if isinstance(ex, dict) else {}
    if "visual_meshes" in cache:              # read once per model (viewer and plan.json)
        return list(cache["visual_meshes"])
    out = _read_visuals(model, specs)
    cache["visual_meshes"] = tuple(out)
    return out


def _read_visuals(model, specs):
    ex = model.extras
    import trimesh
    urdf = Path(ex.get("urdf_path", "robot.urdf"))
    resolver = MeshResolver(urdf, package_search_dirs(urdf, ex.get("package_dirs")),
                            model.source or str(urdf))
    per_frame, missing = {}, set()
    for d in specs:
        if d["tag"] == "box":
            m = trimesh.creation.box(extents=d["size"])
            V, F = m.vertices, m.faces
        elif d["tag"] == "sphere":
            m = trimesh.creation.icosphere(subdivisions=2, radius=d["radius"])
            V, F = m.vertices, m.faces
        elif d["tag"] == "cylinder":
            m = trimesh.creation.cylinder(radius=d["radius"], height=d["length"], sections=24)
            V, F = m.vertices, m.faces
        else:
            got = resolver.load(d["filename"], d["scale"], d["line"], d["link"],
                                "the link is drawn as capsules")
            if got is None:
                missing.add(d["frame"])
                continue
            V, F = got
        X = np.asarray(d["X"], dtype=float)
        V = np.asarray(V, dtype=float) @ X[:3, :3].T + X[:3, 3]
        per_frame.setdefault(d["frame"], []).append((V, np.asarray(F, dtype=np.int64)))
    out = []
    for k in sorted(per_frame):
        if k in missing:
            continue                          # drawn as capsules, not half a mesh
        Vs, Fs, off = [], [], 0
        for V, F in per_frame[k]:
            Vs.append(V)
            Fs.append(F + off)
            off += len(V)
        out.append((k, np.concatenate(Vs), np.concatenate(Fs)))
    return out


def decimate(V, F, max_faces: int):
    """At most ``max_faces`` triangles of a mesh.

    With the ``fast-simplification`` package (the ``mesh`` extra) by quadric error
    decimation (:func:`decimate_quadric`) when it reaches ``max_faces`` (within 5 %,
    the rest by clustering); otherwise, and without the package, by vertex clustering
    (:func:`decimate_clustering`). Quadric decimation stalls on meshes with open borders
    and seams (most DAE exports: the UR5's of example-robot-data stop at about a quarter
    of their triangles), and where it stalls its result is no better than clustering's,
    sometimes worse; where it reaches the count it keeps the shape better (a sphere of
    20,480 triangles at 2,048: 0.30 mm largest deviation against 0.75 mm).
    """
    V = np.asarray(V, dtype=float)
    F = np.asarray(F, dtype=np.int64)
    if len(F) <= max_faces:
        return V, F
    got = decimate_quadric(V, F, max_faces)
    if got is not None and len(got[1]) <= 1.05 * max_faces:
        return decimate_clustering(*got, max_faces)
    return decimate_clustering(V, F, max_faces)


def _weld(V, F):
    """Vertices closer than 1e-9 of the mesh's size merged (seams of DAE files)."""
    span = float(np.ptp(V, axis=0).max()) or 1.0
    key = np.round(V / (span * 1e-9)).astype(np.int64)
    _, first, inv = np.unique(key, axis=0, return_index=True, return_inverse=True)
    G = inv.ravel()[F]
    ok = (G[:, 0] != G[:, 1]) & (G[:, 1] != G[:, 2]) & (G[:, 0] != G[:, 2])
    return V[first], G[ok]


def decimate_quadric(V, F, max_faces: int):
    """Quadric error decimation (Garland-Heckbert, through ``fast_simplification``, the
    library trimesh's ``simplify_quadric_decimation`` calls: used directly, its
    signature is stable across trimesh versions) toward ``max_faces`` triangles, after
    welding duplicate vertices; it may stop above ``max_faces``. Aggressiveness 3, not
    the default 7, which moved the UR5's upper arm shell by 4 cm at a quarter of its
    triangles. None when the package is missing or fails."""
    try:
        import fast_simplification
    except ImportError:
        return None
    V, F = _weld(np.asarray(V, dtype=np.float64), np.asarray(F, dtype=np.int64))
    if len(F) <= max_faces:
        return V, F
    try:
        W, G = fast_simplification.simplify(np.ascontiguousarray(V), np.ascontiguousarray(
            F, dtype=np.int32), min(1.0 - max_faces / len(F), 0.999), agg=3)
    except Exception:                  # noqa: BLE001 - a mesh it cannot take: cluster
        return None
    W = np.asarray(W, dtype=float)
    G = np.asarray(G, dtype=np.int64).reshape(-1, 3)
    if len(G) == 0 or not np.all(np.isfinite(W)) or len(G) >= len(F):
        return None
    return W, G


def decimate_clustering(V, F, max_faces: int):
    """At most ``max_faces`` triangles of a mesh, by vertex clustering: vertices are
    snapped to a grid and merged (each cell's mean), faces that collapse are dropped;
    the coarsest grid that keeps the most faces under the limit is found by bisection
    on the cell size. Enough for drawing without the extra package."""
    V = np.asarray(V, dtype=float)
    F = np.asarray(F, dtype=np.int64)
    if len(F) <= max_faces:
        return V, F
    lo_corner = V.min(axis=0)
    diag = float(np.linalg.norm(V.max(axis=0) - lo_corner)) or 1.0

    def cluster(h):
        key = np.floor((V - lo_corner) / h).astype(np.int64)
        _, inv, counts = np.unique(key, axis=0, return_inverse=True, return_counts=True)
        inv = inv.ravel()
        W = np.zeros((len(counts), 3))
        np.add.at(W, inv, V)
        W /= counts[:, None]
        G = inv[F]
        ok = (G[:, 0] != G[:, 1]) & (G[:, 1] != G[:, 2]) & (G[:, 0] != G[:, 2])
        G = G[ok]
        if len(G):
            _, first = np.unique(np.sort(G, axis=1), axis=0, return_index=True)
            G = G[np.sort(first)]
        used = np.unique(G)
        remap = np.full(len(W), -1, dtype=np.int64)
        remap[used] = np.arange(len(used))
        return W[used], remap[G]

    lo, hi = diag * 1e-5, diag * 0.5          # fine (many faces) .. coarse (few)
    best = cluster(hi)
    for _ in range(18):
        mid = math.sqrt(lo * hi)
        W, G = cluster(mid)
        if len(G) <= max_faces:
            best, hi = (W, G), mid
        else:
            lo = mid
    return best


#: Triangles of all robot meshes of one page at most.
MESH_FACE_BUDGET = 150_000


def _key(model):
    ex = model.extras or {}
    if "visual_meshes" in ex:            # stored in a plan.json: the arrays themselves
        h = hashlib.sha1()
        for k, V, F in ex["visual_meshes"]:
            h.update(np.int64(k).tobytes())
            h.update(np.ascontiguousarray(V, dtype=np.float32).tobytes())
            h.update(np.ascontiguousarray(F, dtype=np.int64).tobytes())
        return ("stored", h.hexdigest())
    return ("urdf", ex.get("urdf_path"), ex.get("chain_joints"), ex.get("package_dirs"),
            model.source)


def robot_meshes(models, budget: int = MESH_FACE_BUDGET):
    """``(keys, meshes)``: per model the index of its mesh set in ``meshes`` (or -1 for a
    model without visual meshes) and the mesh sets ``[[(k, V, F), ...], ...]`` within
    ``budget`` triangles in all."""
    index, sets, keys = {}, [], []
    for m in models:
        if not ((m.extras or {}).get("visual_specs") or (m.extras or {}).get("visual_meshes")):
            keys.append(-1)
            continue
        key = _key(m)
        if key not in index:
            got = visual_meshes(m)
            index[key] = len(sets) if got else -1
            if got:
                sets.append(got)
        keys.append(index[key])
    total = sum(len(F) for s in sets for _, _, F in s)
    if total > budget:
        scale = budget / total
        sets = [[(k, *decimate(V, F, max(12, int(len(F) * scale)))) for k, V, F in s]
                for s in sets]
    return keys, sets
