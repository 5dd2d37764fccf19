"""The robots' visual meshes for the viewer, packed as base64 arrays (read and cut to the
size budget by :func:`coopsim.fileio.urdf_geometry.robot_meshes`).

Each mesh sits in one joint frame of its robot (frame 0: the base link; frame i + 1:
link i, see :func:`coopsim.fileio.urdf_geometry.visual_meshes`) and the page moves it
with that frame's pose at every shown sample. Robots built from the same URDF chain
share one copy. All meshes of a page together keep at most
:data:`coopsim.fileio.urdf_geometry.MESH_FACE_BUDGET`
triangles (each mesh's share in proportion to its size; larger ones are decimated by
vertex clustering), about 12 bytes per triangle before base64: under 2.5 MB of text.
"""

from __future__ import annotations

import base64

import numpy as np


def _b64(a) -> str:
    return base64.b64encode(np.ascontiguousarray(a).tobytes()).decode("ascii")


def encode_mesh(V, F) -> dict:
    """A mesh as the page reads it: ``vertices`` base64 float32 ``[x0, y0, z0, ...]``
    (m), ``faces`` base64 uint16 or uint32 indices (``index_bytes``), little-endian."""
    V = np.asarray(V, dtype="<f4")
    F = np.asarray(F)
    dt = "<u2" if len(V) < 65536 else "<u4"
    return {"n_vertices": int(len(V)), "n_faces": int(len(F)), "index_bytes": 2 if dt == "<u2"
            else 4, "vertices": _b64(V), "faces": _b64(F.astype(dt))}
