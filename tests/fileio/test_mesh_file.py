"""Mesh files for the object and obstacles: units, scale, mass properties, bad input."""

from pathlib import Path

import numpy as np
import pytest

from coopsim.cli.main import EXIT_BAD_INPUT, main
from coopsim.errors import InputError
from coopsim.fileio.task_file import load_task, load_task_text, shape_inertia

trimesh = pytest.importorskip("trimesh")

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"
TASK = (EXAMPLES / "paper_example2.yaml").read_text()
PLATE = '''  object:
    name: plate
    shape: plate
    size: [30, 20, 1]      # cm: 30 along the object's x, 20 along y, 1 thick
    mass: 0.8              # kg (not given by the paper)
    pose: {position: [65, 4, 10]}   # on a 9.5 cm stand
'''


def _task(tmp_path, object_yaml, obstacles_yaml=""):
    assert TASK.count(PLATE) == 1
    p = tmp_path / "task.yaml"
    p.write_text(TASK.replace(PLATE, object_yaml + obstacles_yaml))
    return p


def _box_file(tmp_path, name="box.stl", extents=(30.0, 20.0, 1.0)):
    path = tmp_path / name
    trimesh.creation.box(extents).export(path)
    return path


def test_mesh_object_mass_properties_are_the_uniform_solid(tmp_path):
    # a 30 x 20 x 1 cm box mesh of density 0.002 kg/cm^3: 1.2 kg, the box's own inertia
    _box_file(tmp_path)
    task = load_task(_task(tmp_path, '''  object:
    shape: mesh
    mesh: box.stl
    density: 0.002
    pose: {position: [65, 4, 10]}
'''))
    o = task.workcell.object
    assert o.shape == "mesh" and o.mass == pytest.approx(1.2)
    np.testing.assert_allclose(o.size, [0.30, 0.20, 0.01], atol=1e-12)       # metres
    np.testing.assert_allclose(o.com, 0.0, atol=1e-12)
    np.testing.assert_allclose(o.inertia, shape_inertia("box", o.size, 1.2), rtol=1e-9,
                               atol=1e-15)
    np.testing.assert_allclose(o.mesh.vertices.max(axis=0), [0.15, 0.10, 0.005], atol=1e-12)


def test_mesh_scale_and_given_mass(tmp_path):
    # coordinates in mm written for a cm task: scale 0.1; a given mass keeps its value,
    # the inertia is the uniform solid of that mass
    _box_file(tmp_path, "mm.stl", (300.0, 200.0, 10.0))
    task = load_task(_task(tmp_path, '''  object:
    shape: mesh
    mesh: mm.stl
    scale: 0.1
    mass: 0.8
    pose: {position: [65, 4, 10]}
'''))
    o = task.workcell.object
    np.testing.assert_allclose(o.size, [0.30, 0.20, 0.01], atol=1e-12)
    assert o.mass == 0.8
    np.testing.assert_allclose(o.inertia, shape_inertia("box", o.size, 0.8), rtol=1e-9,
                               atol=1e-15)
    # per-axis scale
    task = load_task(_task(tmp_path, '''  object:
    shape: mesh
    mesh: mm.stl
    scale: [0.1, 0.05, 0.1]
    mass: 0.8
    pose: {position: [65, 4, 10]}
'''))
    np.testing.assert_allclose(task.workcell.object.size, [0.30, 0.10, 0.01], atol=1e-12)


def test_the_shipped_mesh_example_loads_and_its_meshes_are_closed():
    task = load_task(EXAMPLES / "mesh_fixture.yaml")
    o, (stand,) = task.workcell.object, task.workcell.obstacles
    # the chamfered plate: 30 x 20 x 1 cm less four 3 x 3 cm half squares, at 1.4 g/cm^3
    volume = (30 * 20 - 4 * 4.5) * 1.0
    assert o.mass == pytest.approx(volume * 0.0014)
    assert stand.mesh is not None
    np.testing.assert_allclose(2 * stand.half_extents, [0.16, 0.08, 0.094], atol=1e-12)
    for path in (EXAMPLES / "meshes").glob("*.stl"):
        m = trimesh.load(path)
        assert m.is_watertight and m.is_winding_consistent and m.volume > 0


def _bad(tmp_path, content=None, name="bad.stl", scale=None, where="object"):
    path = tmp_path / name
    if content is not None:
        if isinstance(content, bytes):
            path.write_bytes(content)
        else:
            content.export(path)
    sc = "" if scale is None else f"    scale: {scale}\n"
    if where == "object":
        return _task(tmp_path, f'''  object:
    shape: mesh
    mesh: {name}
{sc}    mass: 1.0
    pose: {{position: [65, 4, 10]}}
''')
    return _task(tmp_path, PLATE, f'''  obstacles:
    - name: fixture
      mesh: {name}
{sc.replace("    scale", "      scale")}      pose: {{position: [90, 0, 0]}}
''')


def _open_box():
    m = trimesh.creation.box((1.0, 1.0, 1.0))
    return trimesh.Trimesh(m.vertices, m.faces[:-1], process=False)   # one triangle missing


@pytest.mark.parametrize("where", ["object", "obstacle"])
@pytest.mark.parametrize("case,message", [
    ("missing", "mesh file 'bad.stl' not found"),
    ("empty", "mesh file 'bad.stl' is empty"),
    ("garbage", "mesh file 'bad.stl' holds no triangles|cannot read mesh file 'bad.stl'"),
    ("open", "mesh file 'bad.stl' is not a closed surface"),
    ("huge", "mesh file 'bad.stl' is 1e\\+03 m across, more than 100 m"),
])
def test_bad_meshes_give_one_line_naming_file_and_field(tmp_path, where, case, message):
    content = {"missing": None, "empty": b"", "garbage": b"solid x\nnot a mesh\n",
               "open": _open_box(), "huge": trimesh.creation.box((1.0, 1.0, 1.0))}[case]
    scale = 1e5 if case == "huge" else None              # 1 cm x 1e5 = 1 km
    task = _bad(tmp_path, content, scale=scale, where=where)
    field = "workcell.object.mesh" if where == "object" else "workcell.obstacles[0].mesh"
    with pytest.raises(InputError, match=message) as exc:
        load_task(task)
    text = str(exc.value)
    assert "\n" not in text and "task.yaml" in text and field in text
    # and the command line: one line on stderr, exit 2
    import contextlib
    import io
    err = io.StringIO()
    with contextlib.redirect_stderr(err), contextlib.redirect_stdout(io.StringIO()):
        rc = main(["check", str(task), "-q"])
    assert rc == EXIT_BAD_INPUT
    lines = err.getvalue().strip().splitlines()
    assert len(lines) == 1 and field in lines[0] and "bad.stl" in lines[0]


CUBE_OBJ = "".join(f"v {x} {y} {z}\n" for x in (0, 1) for y in (0, 1) for z in (0, 1)) + "".join(
    f"f {a} {b} {c}\n" for a, b, c in [(1, 3, 7), (1, 7, 5), (2, 6, 8), (2, 8, 4), (1, 5, 6),
                                       (1, 6, 2), (3, 4, 8), (3, 8, 7), (1, 2, 4), (1, 4, 3),
                                       (5, 7, 8), (5, 8, 6)])


@pytest.mark.parametrize("where", ["object", "obstacle"])
def test_an_obj_with_a_short_vertex_line_is_refused(tmp_path, where):
    # the cube loads; one vertex line with two numbers made trimesh give 2-D points, and
    # scaling them raised a bare ValueError
    load_task(_bad(tmp_path, CUBE_OBJ.encode(), name="c.obj", where=where))
    task = _bad(tmp_path, CUBE_OBJ.replace("v 0 0 0\n", "v 0 0\n").encode(), name="c.obj",
                where=where)
    with pytest.raises(InputError, match="'c.obj' does not hold triangles of 3-D points") as e:
        load_task(task)
    assert "\n" not in str(e.value) and "task.yaml:" in str(e.value)


def test_mesh_fields_are_checked(tmp_path):
    _box_file(tmp_path)
    cases = [
        ('''  object:
    shape: mesh
    mass: 1.0
''', "a mesh object needs mesh"),
        ('''  object:
    shape: mesh
    mesh: box.stl
''', "a mesh object needs mass or density"),
        ('''  object:
    shape: mesh
    mesh: box.stl
    mass: 1
    density: 0.002
''', "a mesh object needs mass or density"),
        ('''  object:
    shape: mesh
    mesh: box.stl
    mass: 1
    scale: -2
''', "scale must be one positive number or three"),
        ('''  object:
    shape: box
    size: [1, 2, 3]
    mass: 1
    mesh: box.stl
''', "mesh applies to shape: mesh only"),
    ]
    for text, message in cases:
        with pytest.raises(InputError, match=message):
            load_task(_task(tmp_path, text))
    with pytest.raises(InputError, match="either size .* or mesh"):
        load_task(_task(tmp_path, PLATE, '''  obstacles:
    - name: both
      size: [1, 1, 1]
      mesh: box.stl
'''))


def test_mesh_paths_are_relative_to_the_task_file(tmp_path):
    sub = tmp_path / "parts"
    sub.mkdir()
    _box_file(sub)
    text = TASK.replace(PLATE, '''  object:
    shape: mesh
    mesh: parts/box.stl
    mass: 1.0
    pose: {position: [65, 4, 10]}
''')
    task = load_task_text(text, str(tmp_path / "t.yaml"), base_dir=tmp_path)
    assert task.workcell.object.mesh is not None


@pytest.mark.parametrize("where", ["object", "obstacle"])
def test_a_mesh_name_too_long_for_the_file_system_is_not_found(tmp_path, where):
    """A name the system refuses to look up (longer than a file name may be: the
    fuzzer's, found as an OSError traceback) is a file not found, on one line."""
    name = "9" * 400 + ".stl"
    task = _bad(tmp_path, None, name=name, where=where)
    with pytest.raises(InputError, match="not found") as exc:
        load_task(task)
    assert "\n" not in str(exc.value) and "task.yaml:" in str(exc.value)
