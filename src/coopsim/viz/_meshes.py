"""The robots' visual meshes for the viewer, packed as base64 arrays (read and cut to the
size budget by :func:`coopsim.fileio.urdf_geometry.robot_meshes`).

Each mesh sits in one joint frame of its robot (frame 0: the base link; frame i + 1:
link i, see :func:`coopsim.fileio.urdf_geometry.visual_meshes`) and the page moves it
with that frame's pose at every shown sample. Robots built from the same URDF chain
share one copy. All meshes of a page together keep at most
:data:`coopsim.fileio.urdf_geometry.MESH_FACE_BUDGET`
triangles (each mesh's share in proportion to its size; larger ones are decimated by
vertex clustering), about 9 bytes per triangle before base64: under 2 MB of text.
The link poses go as base64 float32 too (64 characters per link and shown sample).
"""

from __future__ import annotations

import base64

import numpy as np


def _b64(a) -> str:
    return base64.b64encode(np.ascontiguousarray(a).tobytes()).decode("ascii")


def encode_mesh(V, F) -> dict:
    """A mesh as the page reads it: ``vertices`` base64 uint16 ``[x0, y0, z0, ...]``,
    quantised in the mesh's bounding box (vertex = ``lo + value * step``, m: a step of
    1/65535 of the box, 15 µm for a 1 m link), ``faces`` base64 uint16 or uint32
    indices (``index_bytes``), little-endian."""
    V = np.asarray(V, dtype=float).reshape(-1, 3)
    F = np.asarray(F)
    lo = V.min(axis=0) if len(V) else np.zeros(3)
    hi = V.max(axis=0) if len(V) else np.zeros(3)
    step = np.where(hi > lo, (hi - lo) / 65535.0, 1.0)
    qv = np.clip(np.round((V - lo) / step), 0, 65535).astype("<u2")
    dt = "<u2" if len(V) < 65536 else "<u4"
    return {"n_vertices": int(len(V)), "n_faces": int(len(F)), "index_bytes": 2 if dt == "<u2"
            else 4, "lo": lo.tolist(), "step": step.tolist(), "vertices": _b64(qv),
            "faces": _b64(F.astype(dt))}


def encode_poses(X) -> str:
    """Poses ``(..., 4, 4)`` as base64 float32 of their ``[R | p]`` rows (12 each)."""
    return _b64(np.asarray(X, dtype=float)[..., :3, :4].astype("<f4"))
