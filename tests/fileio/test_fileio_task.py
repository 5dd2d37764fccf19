"""Task files: bad input names file, field and line; frames and units load to SI; the
paper's two misprinted rotations are rejected as printed and corrected in the examples."""

import re
from pathlib import Path

import numpy as np
import pytest
import yaml

import coopsim
from coopsim.errors import InputError
from coopsim.fileio.task_file import load_task, load_task_text

DATA = Path(__file__).resolve().parent.parent / "data"
EXAMPLES = Path(coopsim.__file__).resolve().parent / "examples"
BASE_TASK = (DATA / "two_rhinos.yaml").read_text()
BAD_CASES = yaml.safe_load((DATA / "bad_tasks.yaml").read_text())


def replace_once(text: str, old: str, new: str) -> str:
    assert text.count(old) == 1, f"expected exactly one {old!r} in the text"
    return text.replace(old, new)


def line_of(text: str, needle: str, after: str | None = None) -> int:
    """1-based number of the first line containing ``needle`` (after ``after``)."""
    lines = text.splitlines()
    start = 0
    if after is not None:
        start = next(i for i, s in enumerate(lines) if after in s) + 1
    return next(i for i in range(start, len(lines)) if needle in lines[i]) + 1


def set_frame(text: str, robot: str, key: str, rows) -> tuple[str, int]:
    """Replace the 3x4 block ``key:`` of robot ``robot`` with ``rows``; return the new
    text and the 1-based line of ``key:``."""
    lines = text.splitlines(keepends=True)
    r = next(i for i, s in enumerate(lines) if s.strip() == f"- name: {robot}")
    k = next(i for i in range(r + 1, len(lines)) if lines[i].strip().startswith(f"{key}:"))
    assert all(lines[k + j].strip().startswith("- [") for j in (1, 2, 3)), \
        f"{robot}.{key} is not written as 3x4 rows"
    indent = lines[k + 1][: len(lines[k + 1]) - len(lines[k + 1].lstrip())]
    new = [f"{indent}- [{', '.join(f'{v:g}' for v in row)}]\n" for row in rows]
    return "".join(lines[:k + 1] + new + lines[k + 4:]), k + 1


def transform(rows_cm) -> np.ndarray:
    """A 3x4 [R | p] table entry in cm as a 4x4 transform in metres."""
    X = np.eye(4)
    X[:3, :] = np.asarray(rows_cm, dtype=float)
    X[:3, 3] *= 0.01
    return X


# The paper's Tables 3 and 4 as printed (rows of [R | p], cm).
TABLE3_BASE1_PRINTED = [[-1, 0, 0, 65.0], [0, -1, 0, 45.5], [0, 0, -1, 2.0]]
TABLE3_BASE1_CORRECTED = [[-1, 0, 0, 65.0], [0, -1, 0, 45.5], [0, 0, 1, 2.0]]
TABLE3_BASE2 = [[-1, 0, 0, 65.0], [0, -1, 0, -40.5], [0, 0, 1, 2.0]]
TABLE3_GRASP1 = [[0, 1, 0, 0], [0, 0, -1, 11.0], [-1, 0, 0, 0]]
TABLE3_GRASP2 = [[0, -1, 0, 0], [-1, 0, 0, -13.0], [0, 0, -1, -1.0]]
TABLE4_BASE1 = [[0, 1, 0, 65.0], [-1, 0, 0, 45.5], [0, 0, 1, 2.0]]
TABLE4_BASE2 = [[0, -1, 0, 65.0], [1, 0, 0, -40.5], [0, 0, 1, 2.0]]
TABLE4_GRASP1 = [[-1, 0, 0, 0], [0, 0, -1, 11.0], [0, -1, 0, 0]]
TABLE4_GRASP2_PRINTED = [[-1, 0, 0, 0], [0, 0, 1, -11.0], [0, -1, 0, 0]]
TABLE4_GRASP2_CORRECTED = [[1, 0, 0, 0], [0, 0, 1, -11.0], [0, -1, 0, 0]]


# --- the paper's misprints ---------------------------------------------------------

@pytest.mark.parametrize("example, robot, key, printed, field", [
    ("paper_example1.yaml", "robot1", "base", TABLE3_BASE1_PRINTED, "workcell.robots[0].base"),
    ("paper_example2.yaml", "robot2", "grasp", TABLE4_GRASP2_PRINTED,
     "workcell.robots[1].grasp"),
])
def test_as_printed_table_rotation_is_rejected_as_reflection(example, robot, key, printed,
                                                             field):
    # the printed matrix really is a reflection (independent of the loader)
    assert np.linalg.det(np.asarray(printed)[:, :3]) == pytest.approx(-1.0)
    text, line = set_frame((EXAMPLES / example).read_text(), robot, key, printed)
    with pytest.raises(InputError,
                       match=r"determinant -1\.000: a reflection, not a rotation") as ei:
        load_task_text(text, name=example, base_dir=EXAMPLES)
    e = ei.value
    assert (e.field, e.source, e.line) == (field, example, line)
    assert str(e) == f"{example}:{line}: {field}: determinant -1.000: a reflection, not a rotation"


@pytest.mark.parametrize("example, tables", [
    ("paper_example1.yaml", {("robot1", "X_RB"): TABLE3_BASE1_CORRECTED,
                             ("robot2", "X_RB"): TABLE3_BASE2,
                             ("robot1", "X_PT"): TABLE3_GRASP1,
                             ("robot2", "X_PT"): TABLE3_GRASP2}),
    ("paper_example2.yaml", {("robot1", "X_RB"): TABLE4_BASE1,
                             ("robot2", "X_RB"): TABLE4_BASE2,
                             ("robot1", "X_PT"): TABLE4_GRASP1,
                             ("robot2", "X_PT"): TABLE4_GRASP2_CORRECTED}),
])
def test_shipped_examples_carry_the_table_frames_with_corrections(example, tables):
    wc = load_task(EXAMPLES / example).workcell
    for (robot, attr), rows in tables.items():
        X = getattr(wc.robot(robot), attr)
        assert np.linalg.det(X[:3, :3]) == pytest.approx(1.0, abs=1e-12)
        np.testing.assert_allclose(X, transform(rows), atol=1e-12, err_msg=f"{robot}.{attr}")


def test_corrections_differ_from_print_by_one_sign():
    for printed, corrected in ((TABLE3_BASE1_PRINTED, TABLE3_BASE1_CORRECTED),
                               (TABLE4_GRASP2_PRINTED, TABLE4_GRASP2_CORRECTED)):
        diff = np.asarray(printed) != np.asarray(corrected)
        assert diff.sum() == 1
        assert np.asarray(printed)[diff] == -np.asarray(corrected)[diff]


# --- bad input -----------------------------------------------------------------------

def test_base_task_of_the_bad_cases_loads():
    task = load_task(DATA / "two_rhinos.yaml")
    assert list(task.workcell.robot_names) == ["robot1", "robot2"]
    assert [p.kind for p in task.phases] == ["home", "single", "cooperation", "release",
                                             "retreat", "return"]


@pytest.mark.parametrize("case", BAD_CASES, ids=[c["id"] for c in BAD_CASES])
def test_bad_task_text_names_field_line_and_problem(case):
    text = replace_once(BASE_TASK, case["old"], case["new"])
    line = line_of(text, case["line"], case.get("after"))
    with pytest.raises(InputError, match=re.escape(case["message"])) as ei:
        load_task_text(text, name="bad.yaml", base_dir=DATA)
    e = ei.value
    assert e.field == case["field"]
    assert e.source == "bad.yaml"
    assert e.line == line
    msg = str(e)
    assert "\n" not in msg
    assert msg.startswith(f"bad.yaml:{line}: ")
    if case["field"]:
        assert f": {case['field']}: " in msg


def test_bad_task_file_names_the_file(tmp_path):
    case = next(c for c in BAD_CASES if c["id"] == "unknown-model")
    p = tmp_path / "task.yaml"
    p.write_text(replace_once(BASE_TASK, case["old"], case["new"]))
    with pytest.raises(InputError, match=r"unknown model 'rhino_xr9'") as ei:
        load_task(p)
    assert ei.value.source == str(p)
    assert ei.value.field == "workcell.robots[1].model"
    assert str(ei.value).startswith(f"{p}:{ei.value.line}: workcell.robots[1].model: ")


def test_missing_file(tmp_path):
    p = tmp_path / "nope.yaml"
    with pytest.raises(InputError, match=r"file not found") as ei:
        load_task(p)
    assert ei.value.source == str(p) and ei.value.line is None
    assert str(ei.value) == f"{p}: file not found"


def test_directory_instead_of_file(tmp_path):
    with pytest.raises(InputError, match=r"is a directory, not a file") as ei:
        load_task(tmp_path)
    assert ei.value.source == str(tmp_path)


def test_empty_file_is_not_a_task(tmp_path):
    p = tmp_path / "empty.yaml"
    p.write_text("# nothing\n")
    with pytest.raises(InputError, match=r"a task file must be a mapping") as ei:
        load_task(p)
    assert ei.value.source == str(p)


def test_error_in_separate_workcell_file_names_that_file(tmp_path):
    # the workcell part of the base task, in its own file, with Table 3's printed base
    head, rest = BASE_TASK.split("workcell:\n", 1)
    cell, phases = rest.split("phases:\n", 1)
    cell_text, line = set_frame("workcell:\n" + cell, "robot1", "base", TABLE3_BASE1_PRINTED)
    (tmp_path / "cell.yaml").write_text(cell_text)
    (tmp_path / "task.yaml").write_text(head + "workcell: cell.yaml\nphases:\n" + phases)
    with pytest.raises(InputError, match=r"a reflection, not a rotation") as ei:
        load_task(tmp_path / "task.yaml")
    e = ei.value
    assert Path(e.source).name == "cell.yaml"
    assert (e.field, e.line) == ("workcell.robots[0].base", line)


# --- frames in every form ---------------------------------------------------------

# Table 3 robot 2's grasp: R = [[0,-1,0],[-1,0,0],[0,0,-1]], p = (0, -13, -1) cm.
# By hand: R = Rz(-90) Ry(0) Rx(180) (intrinsic Z-Y-X angles -90, 0, 180; the same as
# extrinsic x-y-z angles 180, 0, -90); trace -1, so a half turn about the axis n with
# n n^T = (R + I) / 2: n = (1, -1, 0) / sqrt(2); quaternion (xyzw) = (n sin 90, cos 90).
GRASP2_BLOCK = ("      grasp:\n        - [ 0, -1,  0,   0.0]\n        - [-1,  0,  0, -13.0]\n"
                "        - [ 0,  0, -1,  -1.0]\n")
GRASP2 = transform(TABLE3_GRASP2)
H = 0.7071067811865476
FRAME_FORMS = {
    "rows-3x4": "[[0, -1, 0, 0], [-1, 0, 0, -13], [0, 0, -1, -1]]",
    "matrix-4x4": "[[0, -1, 0, 0], [-1, 0, 0, -13], [0, 0, -1, -1], [0, 0, 0, 1]]",
    "rotation": "{position: [0, -13, -1], rotation: [[0, -1, 0], [-1, 0, 0], [0, 0, -1]]}",
    "euler-default": "{position: [0, -13, -1], euler: [-90, 0, 180]}",
    "euler-ZYX": "{position: [0, -13, -1], euler: [-90, 0, 180], convention: ZYX}",
    "euler-xyz-extrinsic": "{position: [0, -13, -1], euler: [180, 0, -90], convention: xyz}",
    "axis-angle": "{position: [0, -13, -1], axis_angle: [1, -1, 0, 180]}",
    "axis-angle-unit": f"{{position: [0, -13, -1], axis_angle: [{H}, {-H}, 0, 180]}}",
    "quaternion": f"{{position: [0, -13, -1], quaternion: [{H}, {-H}, 0, 0]}}",
    "quaternion-negated": f"{{position: [0, -13, -1], quaternion: [{-H}, {H}, 0, -0.0]}}",
}


@pytest.mark.parametrize("form", FRAME_FORMS.values(), ids=FRAME_FORMS.keys())
def test_every_frame_form_gives_the_same_transform(form):
    text = replace_once(BASE_TASK, GRASP2_BLOCK, f"      grasp: {form}\n")
    X = load_task_text(text, "t.yaml").workcell.robot("robot2").X_PT
    np.testing.assert_allclose(X, GRASP2, atol=1e-12)


@pytest.mark.parametrize("pose", ["identity", "{position: [0, 0, 0]}", "null",
                                  "[[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]"])
def test_identity_object_pose_forms(pose):
    text = replace_once(BASE_TASK, "pose: {position: [65, -6, 7]}", f"pose: {pose}")
    np.testing.assert_array_equal(load_task_text(text).workcell.object.X_RP0, np.eye(4))


def test_docs_euler_examples():
    # docs/task-format.md: euler [90, 0, 0] intrinsic ZYX and [0, 0, 90] extrinsic xyz are
    # both a quarter turn about z: x -> y, y -> -x
    Rz90 = np.array([[0, -1, 0], [1, 0, 0], [0, 0, 1]])
    for pose in ("{position: [0, 0, 10], euler: [90, 0, 0]}",
                 "{position: [0, 0, 10], euler: [0, 0, 90], convention: xyz}"):
        text = replace_once(BASE_TASK, "pose: {position: [65, -6, 7]}", f"pose: {pose}")
        X = load_task_text(text).workcell.object.X_RP0
        np.testing.assert_allclose(X[:3, :3], Rz90, atol=1e-12)
        np.testing.assert_allclose(X[:3, 3], [0, 0, 0.10], atol=1e-15)


# --- units ---------------------------------------------------------------------------

SI_TASK = """\
units: {length: m, angle: rad, mass: kg, time: s}
rate: 50
workcell:
  floor_z: 0.01
  gravity: [0, 0, -9.81]
  robots:
    - name: a
      model: rhino_xr3
      base: {position: [0.65, 0.455, 0.02], euler: [3.141592653589793, 0, 0]}
      grasp: [[0, 1, 0, 0], [0, 0, -1, 0.11], [-1, 0, 0, 0]]
      home: [1.5707963267948966, -1.0471975511965976, 1.0471975511965976, 0, 0]
  object:
    shape: box
    size: [0.03, 0.30, 0.03]
    mass: 0.5
    inertia: [0.00379, 0.00379, 0.0003, 0.0001, 0, 0]
    com: [0, 0.01, 0]
    pose: {position: [0.65, -0.06, 0.07]}
  obstacles:
    - {name: block, pose: {position: [0.5, 0, 0.1]}, size: [0.1, 0.2, 0.2]}
phases:
  - single: {approach: 0.05, duration: 5.0}
  - cooperation:
      vias:
        - translate: [0, 0.14, 0.17]
          timing: {T1: 0.75, T2: 2.25, Tf: 3.0}
        - rotate: {axis: [1, 0, 0], angle: 1.5707963267948966}
          timing: {v_max: 0.05, a_max: 0.1, w_max: 0.5235987755982988,
                   alpha_max: 1.0471975511965976}
  - retreat: {distance: 0.03, duration: 2.0}
"""

# The same task by hand in mm, degrees and grams (1 kg m^2 = 1e3 g * 1e6 mm^2).
MM_TASK = """\
units: {length: mm, angle: deg, mass: g, time: s}
rate: 50
workcell:
  floor_z: 10
  gravity: [0, 0, -9810]
  robots:
    - name: a
      model: rhino_xr3
      base: {position: [650, 455, 20], euler: [180, 0, 0]}
      grasp: [[0, 1, 0, 0], [0, 0, -1, 110], [-1, 0, 0, 0]]
      home: [90, -60, 60, 0, 0]
  object:
    shape: box
    size: [30, 300, 30]
    mass: 500
    inertia: [3.79e6, 3.79e6, 300000, 100000, 0, 0]
    com: [0, 10, 0]
    pose: {position: [650, -60, 70]}
  obstacles:
    - {name: block, pose: {position: [500, 0, 100]}, size: [100, 200, 200]}
phases:
  - single: {approach: 50, duration: 5.0}
  - cooperation:
      vias:
        - translate: [0, 140, 170]
          timing: {T1: 0.75, T2: 2.25, Tf: 3.0}
        - rotate: {axis: [1, 0, 0], angle: 90}
          timing: {v_max: 50, a_max: 100, w_max: 30, alpha_max: 60}
  - retreat: {distance: 30, duration: 2.0}
"""


def _task_numbers(task):
    wc = task.workcell
    r = wc.robots[0]
    o = wc.object
    coop = next(p for p in task.phases if p.kind == "cooperation")
    single = next(p for p in task.phases if p.kind == "single")
    retreat = next(p for p in task.phases if p.kind == "retreat")
    out = {"X_RB": r.X_RB, "X_PT": r.X_PT, "q_home": r.q_home, "q_start": r.q_start,
           "floor_z": wc.floor_z, "gravity": wc.gravity, "mass": o.mass, "size": o.size,
           "inertia": o.inertia, "com": o.com, "X_RP0": o.X_RP0,
           "X_RO": wc.obstacles[0].X_RO, "half": wc.obstacles[0].half_extents,
           "approach": single.distance, "retreat": retreat.distance,
           "single_Tf": single.timing.Tf}
    for k, v in enumerate(coop.vias):
        out[f"via{k}.X"] = v.X
        for lim in ("v_max", "a_max", "w_max", "alpha_max"):
            out[f"via{k}.{lim}"] = np.nan if getattr(v, lim) is None else getattr(v, lim)
        out[f"via{k}.Tf"] = np.nan if v.timing is None or v.timing.Tf is None else v.timing.Tf
    return out


def test_units_are_converted_to_si():
    si = _task_numbers(load_task_text(SI_TASK, "si.yaml"))
    mm = _task_numbers(load_task_text(MM_TASK, "mm.yaml"))
    assert si.keys() == mm.keys()
    for key in si:
        np.testing.assert_allclose(mm[key], si[key], rtol=1e-12, atol=1e-15, err_msg=key)


def test_si_values_by_hand():
    n = _task_numbers(load_task_text(MM_TASK, "mm.yaml"))
    np.testing.assert_allclose(n["X_RB"][:3, 3], [0.65, 0.455, 0.02])
    np.testing.assert_allclose(n["X_RB"][:3, :3], np.diag([-1, -1, 1]), atol=1e-15)
    np.testing.assert_allclose(n["q_home"], np.pi / 180 * np.array([90, -60, 60, 0, 0]))
    np.testing.assert_array_equal(n["q_start"], n["q_home"])        # start defaults to home
    np.testing.assert_allclose(n["inertia"], [[0.00379, 0.0001, 0], [0.0001, 0.00379, 0],
                                              [0, 0, 0.0003]])
    assert n["mass"] == pytest.approx(0.5)
    np.testing.assert_allclose(n["half"], [0.05, 0.1, 0.1])
    # translate is relative to the start pose; rotate turns about x through the origin
    p1 = np.array([0.65, 0.08, 0.24])
    np.testing.assert_allclose(n["via0.X"][:3, 3], p1)
    np.testing.assert_allclose(n["via1.X"][:3, 3], p1)
    np.testing.assert_allclose(n["via1.X"][:3, :3], [[1, 0, 0], [0, 0, -1], [0, 1, 0]],
                               atol=1e-15)
    assert n["via1.w_max"] == pytest.approx(np.radians(30))
    assert n["via1.v_max"] == pytest.approx(0.05)


# box 3 x 30 x 3 cm, 0.5 kg, by hand: Ixx = m (ly^2 + lz^2) / 12 = 0.5 * 909 / 12,
# Iyy = m (lx^2 + lz^2) / 12 = 0.5 * 18 / 12, Izz = m (lx^2 + ly^2) / 12 (kg cm^2)
BAR_INERTIA_KG_CM2 = np.diag([37.875, 0.75, 37.875])


def test_units_cm_deg_kg_cm2():
    wc = load_task(DATA / "two_rhinos.yaml").workcell
    np.testing.assert_allclose(wc.robot("robot1").X_RB[:3, 3], [0.65, 0.455, 0.02])
    np.testing.assert_allclose(wc.robot("robot1").q_start,
                               np.radians([60, -90, 90, 0, 0]))
    np.testing.assert_allclose(wc.object.size, [0.03, 0.30, 0.03])
    # kg cm^2 -> kg m^2: the file's [37.875, 0.75, 37.875]
    np.testing.assert_allclose(wc.object.inertia, BAR_INERTIA_KG_CM2 * 1e-4)


def test_time_unit_ms():
    text = replace_once(replace_once(BASE_TASK, "time: s", "time: ms"),
                        "{T1: 0.75, T2: 2.25, Tf: 3.0}", "{T1: 750, T2: 2250, Tf: 3000}")
    coop = next(p for p in load_task_text(text).phases if p.kind == "cooperation")
    t = coop.vias[0].timing
    assert (t.T1, t.T2, t.Tf) == pytest.approx((0.75, 2.25, 3.0))


def test_omitted_inertia_is_a_uniform_solid():
    text = replace_once(BASE_TASK, "    inertia: [37.875, 0.75, 37.875]\n", "")
    inertia = load_task_text(text).workcell.object.inertia
    np.testing.assert_allclose(inertia, BAR_INERTIA_KG_CM2 * 1e-4, rtol=1e-12)
    # cylinder r = 12 cm, h = 4 cm, 1.2 kg: Ixx = m (3 r^2 + h^2) / 12, Izz = m r^2 / 2
    disc = load_task(EXAMPLES / "three_robots.yaml").workcell.object
    assert disc.shape == "cylinder"
    np.testing.assert_allclose(disc.inertia, np.diag([0.00448, 0.00448, 0.00864]), rtol=1e-12)


def test_leader_starts_the_path_at_its_grasp_pose():
    text = replace_once(BASE_TASK, "leader: null", "leader: robot2")
    task = load_task_text(text)
    assert task.leader == "robot2"
    coop = next(p for p in task.phases if p.kind == "cooperation")
    # via 0 translates the leader's tool frame X_RP0 @ X_PT(robot2) by (0, 14, 17) cm
    X0 = transform([[1, 0, 0, 65], [0, 1, 0, -6], [0, 0, 1, 7]]) @ GRASP2
    np.testing.assert_allclose(coop.vias[0].X[:3, :3], X0[:3, :3], atol=1e-15)
    np.testing.assert_allclose(coop.vias[0].X[:3, 3], X0[:3, 3] + [0, 0.14, 0.17])


def test_example1_bar_inertia_is_the_uniform_box_its_comment_claims():
    wc = load_task(EXAMPLES / "paper_example1.yaml").workcell
    np.testing.assert_allclose(wc.object.inertia, BAR_INERTIA_KG_CM2 * 1e-4, rtol=2e-3)
