"""Writes the two meshes of examples/mesh_fixture.yaml (lengths in cm, as that file).

    python examples/meshes/make_meshes.py      # needs trimesh (pip install 'coopsim[mesh]')

* fixture_stand.stl: a T-shaped stand (a 16 x 8 x 2 cm foot with a 4 x 8 cm post up to
  9.4 cm), its frame at the middle of the foot's underside;
* part_plate.stl: the carried part, a 30 x 20 x 1 cm plate with its four corners
  chamfered 3 cm, its frame at its centre.

Both are prisms: a polygon in one plane extruded along the third axis, triangulated as
a fan from a vertex that sees the whole polygon, so every one is a closed, consistently
wound solid (the script checks it).
"""

from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent


def prism(outline, depth, plane="xz"):
    """A closed prism: ``outline`` ``(n, 2)`` counter-clockwise polygon, star-shaped from its
    first vertex, extruded by ``depth`` centred on its plane. ``plane`` "xz": the
    outline's axes are x and z, the depth is along y; "xy": depth along z."""
    import trimesh
    P = np.asarray(outline, dtype=float)
    n = len(P)
    lo, hi = -depth / 2.0, depth / 2.0
    if plane == "xz":
        bottom = np.column_stack([P[:, 0], np.full(n, lo), P[:, 1]])
        top = np.column_stack([P[:, 0], np.full(n, hi), P[:, 1]])
    else:
        bottom = np.column_stack([P[:, 0], P[:, 1], np.full(n, lo)])
        top = np.column_stack([P[:, 0], P[:, 1], np.full(n, hi)])
    V = np.vstack([bottom, top])
    F = []
    for i in range(1, n - 1):
        F.append([0, i + 1, i])                   # one cap
        F.append([n, n + i, n + i + 1])           # the other
    for i in range(n):
        j = (i + 1) % n
        F.append([i, j, n + j])
        F.append([i, n + j, n + i])
    mesh = trimesh.Trimesh(V, np.array(F), process=True)
    trimesh.repair.fix_normals(mesh)             # outward, whichever plane was used
    assert mesh.is_watertight and mesh.is_winding_consistent and mesh.volume > 0
    return mesh


def main():
    stand = prism([(0, 0), (8, 0), (8, 2), (2, 2), (2, 9.4), (-2, 9.4), (-2, 2), (-8, 2),
                   (-8, 0)], 8.0, "xz")
    c = 3.0
    plate = prism([(-15 + c, -10), (15 - c, -10), (15, -10 + c), (15, 10 - c), (15 - c, 10),
                   (-15 + c, 10), (-15, 10 - c), (-15, -10 + c)], 1.0, "xy")
    for name, mesh in (("fixture_stand.stl", stand), ("part_plate.stl", plate)):
        mesh.export(HERE / name)
        print(f"{name}: {len(mesh.faces)} triangles, volume {mesh.volume:.2f} cm^3, "
              f"extents {np.round(mesh.extents, 3).tolist()} cm")


if __name__ == "__main__":
    main()
