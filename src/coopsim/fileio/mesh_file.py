"""Mesh files (STL, OBJ, PLY, OFF, GLB ...) for the object and obstacles, read with trimesh.

A mesh's coordinates are in the task file's length unit, times an optional ``scale``
(one factor or one per axis). It must be one closed solid: a watertight, consistently
wound triangle surface enclosing a positive volume, so that "inside" and its mass
properties (volume, centre of mass, inertia of a uniform solid) mean something.
Limits against absurd input: at most :data:`MAX_FACES` triangles and :data:`MAX_EXTENT`
metres across after scaling.

trimesh is an optional dependency (``pip install coopsim[mesh]``); a task without
meshes never imports it.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from coopsim.fileio._paths import is_file
from coopsim.planning.workcell import MeshShape

#: Triangles of one mesh at most.
MAX_FACES = 200_000

#: Size (m) of one mesh at most along any axis, after the length unit and the scale.
MAX_EXTENT = 100.0


@dataclass(frozen=True)
class MeshSolid:
    """A loaded mesh: its shape (SI) and the mass properties of a uniform solid of unit
    density (kg/m^3): ``volume`` (m^3), ``com`` (3,) (m), ``inertia`` (3, 3) about the
    centre of mass (kg m^2 per kg/m^3)."""

    shape: MeshShape
    volume: float
    com: np.ndarray
    inertia: np.ndarray


def _trimesh(fail):
    try:
        import trimesh
    except ImportError:
        fail("meshes need trimesh: pip install 'coopsim[mesh]'")
    return trimesh


def load_mesh(path, base_dir, length_factor: float, scale, fail) -> MeshSolid:
    """Read a mesh file (relative to ``base_dir``) as a closed solid in metres.

    ``scale``: None, a number or three numbers (validated by the caller). ``fail(msg)``
    raises the caller's one-line error (it names the task file and the field).
    """
    p = Path(str(path))
    if not p.is_absolute() and base_dir is not None:
        p = Path(base_dir) / p
    if not is_file(p):
        fail(f"mesh file {str(path)!r} not found" + (f" (looked in {p.parent})"
                                                     if base_dir is not None else ""))
    if p.stat().st_size == 0:
        fail(f"mesh file {str(path)!r} is empty")
    if p.stat().st_size > 1 << 30:
        fail(f"mesh file {str(path)!r} is larger than 1 GiB")
    trimesh = _trimesh(fail)
    try:
        mesh = trimesh.load(str(p), force="mesh", process=True)
    except Exception as exc:           # trimesh raises many kinds on bad files
        fail(f"cannot read mesh file {str(path)!r}: {type(exc).__name__}: "
             f"{str(exc).splitlines()[0] if str(exc) else 'unreadable'}")
    faces = np.asarray(getattr(mesh, "faces", np.zeros((0, 3))))
    if faces.ndim != 2 or len(faces) == 0:
        fail(f"mesh file {str(path)!r} holds no triangles")
    if len(faces) > MAX_FACES:
        fail(f"mesh file {str(path)!r} has {len(faces)} triangles, more than {MAX_FACES}: "
             "simplify it")
    v = np.asarray(mesh.vertices, dtype=float)
    # a text file's short vertex line ("v 0 0") makes trimesh give 2-D points
    if v.ndim != 2 or v.shape[1] != 3 or faces.shape[1] != 3:
        fail(f"mesh file {str(path)!r} does not hold triangles of 3-D points (vertices of "
             f"shape {v.shape}, faces of shape {faces.shape})")
    if faces.min() < 0 or faces.max() >= len(v):
        fail(f"mesh file {str(path)!r} has faces naming vertices that do not exist")
    if not np.all(np.isfinite(v)):
        fail(f"mesh file {str(path)!r} has vertices that are not finite numbers")
    s = np.ones(3) if scale is None else np.broadcast_to(np.asarray(scale, dtype=float), (3,))
    mesh.apply_scale(s * length_factor) if np.allclose(s, s[0]) else mesh.apply_transform(
        np.diag(np.append(s * length_factor, 1.0)))
    extent = float(np.max(mesh.extents))
    if not np.isfinite(extent) or extent > MAX_EXTENT:
        fail(f"mesh file {str(path)!r} is {extent:.3g} m across, more than {MAX_EXTENT:g} m "
             "(wrong length unit or scale?)")
    if not mesh.is_watertight:
        fail(f"mesh file {str(path)!r} is not a closed surface (not watertight, or "
             "non-manifold edges): a solid is needed")
    if not mesh.is_winding_consistent:
        fail(f"mesh file {str(path)!r} has inconsistently wound triangles")
    if mesh.volume < 0:
        mesh.invert()                    # wound inside out: the same solid
    if not mesh.volume > 0 or extent <= 0:
        fail(f"mesh file {str(path)!r} encloses no volume")
    mp = mesh.mass_properties             # density 1
    shape = MeshShape(np.array(mesh.vertices, dtype=float), np.array(mesh.faces, dtype=np.int64),
                      str(path))
    return MeshSolid(shape, float(mp.volume), np.array(mp.center_mass, dtype=float),
                     np.array(mp.inertia, dtype=float))
