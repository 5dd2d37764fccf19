"""best.yaml: the task file's text with a candidate applied in the file's own form,
comments kept, loading back to the candidate (and runnable from the output folder)."""

import math
import re
import shutil
from pathlib import Path

import numpy as np
import pytest
import yaml

from coopsim.fileio.model_file import builtin_models
from coopsim.fileio.task_file import load_task
from coopsim.layout.template import candidate_task, load_template, template_from_text
from coopsim.layout.variables import parse_vary
from coopsim.layout.yamledit import BEST_WORKCELL, best_files, fmt

DATA = Path(__file__).resolve().parent.parent / "data"
TEXT = (DATA / "search_task.yaml").read_text()
POSE = "pose: {position: [65, -6, 7]}"


def comments(text):
    return [line.split("#", 1)[1] for line in text.splitlines() if "#" in line]


def changed_lines(a, b):
    la, lb = a.splitlines(), b.splitlines()
    assert len(la) == len(lb)
    return [(x, y) for x, y in zip(la, lb) if x != y]


def run_edit(tmp_path, text, specs, values):
    t = template_from_text(text, str(tmp_path / "task.yaml"), DATA)
    vs = parse_vary([f"{s}=-1000:1000:1" if s != "duration_scale" else f"{s}=0.1:10:1"
                     for s in specs], t.robot_names)
    out = tmp_path / "out"
    out.mkdir()
    files = best_files(t, vs, values, out)      # raises if it does not load back the same
    assert comments(files["best.yaml"]) == comments(text)
    return t, vs, files


def test_fmt():
    assert fmt(62.0) == "62" and fmt(-0.0) == "0" and fmt(1e-17) == "0"
    assert fmt(0.30000000000000004) == "0.3" and fmt(-40.5) == "-40.5"
    assert float(fmt(math.pi)) == pytest.approx(math.pi, abs=1e-11)


def test_rows_edit_only_the_numbers_that_change(tmp_path):
    _, _, files = run_edit(tmp_path, TEXT, ["robot1.base.y", "robot1.base.x"], [-4, 0])
    assert changed_lines(TEXT, files["best.yaml"]) == [
        ("        - [ 0, -1, 0, 49.5]   # 4 cm too far", "        - [ 0, -1, 0, 45.5]   # 4 cm too far")]


def test_rows_with_a_turn(tmp_path):
    _, _, files = run_edit(tmp_path, TEXT, ["robot2.base.yaw"], [90])
    ch = changed_lines(TEXT, files["best.yaml"])
    # Rz(90) Rz(180) = Rz(270): [[0, 1], [-1, 0]]
    assert [b.strip() for _, b in ch] == ["- [0,  1, 0,  65.0]", "- [ -1, 0, 0, -40.5]"]


@pytest.mark.parametrize("pose, expect", [
    ("pose: {position: [65, -6, 7]}", "pose: {position: [66, -6, 7], euler: [10, 0, 0]}"),
    ("pose: {position: [65, -6, 7], euler: [5, 0, 0]}",
     "pose: {position: [66, -6, 7], euler: [15, 0, 0]}"),
    ("pose: {position: [65, -6, 7], euler: [0, 0, 5], convention: xyz}",
     "pose: {position: [66, -6, 7], euler: [0, 0, 15], convention: xyz}"),
    ("pose: {position: [65, -6, 7], axis_angle: [0, 0, 2, 5]}",
     "pose: {position: [66, -6, 7], axis_angle: [0, 0, 1, 15]}"),
    ("pose: {position: [65, -6, 7], quaternion: [0, 0, 0, 1]}",
     f"pose: {{position: [66, -6, 7], quaternion: [0, 0, {fmt(math.sin(math.radians(5)))}, "
     f"{fmt(math.cos(math.radians(5)))}]}}"),
    ("pose: {position: [65, -6, 7], rotation: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]}",
     f"pose: {{position: [66, -6, 7], rotation: [[{fmt(math.cos(math.radians(10)))}, "
     f"{fmt(-math.sin(math.radians(10)))}, 0], [{fmt(math.sin(math.radians(10)))}, "
     f"{fmt(math.cos(math.radians(10)))}, 0], [0, 0, 1]]}}"),
])
def test_pose_forms_keep_their_form(tmp_path, pose, expect):
    text = TEXT.replace(POSE, pose)
    _, _, files = run_edit(tmp_path, text, ["object.x", "object.yaw"], [1, 10])
    ch = changed_lines(text, files["best.yaml"])
    assert len(ch) == 1
    assert ch[0][1].strip().startswith(expect), ch[0][1]


def test_identity_and_missing_pose(tmp_path):
    # the bar at the origin would not be reachable: only the text is checked here
    text = TEXT.replace(POSE, "pose: identity   # at the origin")
    _, _, files = run_edit(tmp_path, text, ["object.x", "object.z"], [65, 7])
    assert "pose: {position: [65, 0, 7]}   # at the origin" in files["best.yaml"]
    text = TEXT.replace("    " + POSE + "  # object frame parallel to the reference frame\n", "")
    assert "pose" not in text.split("object:")[1].split("phases:")[0]
    (tmp_path / "b").mkdir()
    _, _, files = run_edit(tmp_path / "b", text, ["object.x"], [65])
    assert "    pose: {position: [65, 0, 0]}\n    name: bar" in files["best.yaml"]


def test_block_mapping_pose_with_comments(tmp_path):
    text = TEXT.replace(POSE, "pose:\n      position: [65, -6, 7]   # on a stand\n"
                              "      euler: [0, 0, 0]        # parallel to R")
    _, _, files = run_edit(tmp_path, text, ["object.y", "object.pitch"], [2, 30])
    assert "      position: [65, -4, 7]   # on a stand" in files["best.yaml"]
    assert "      euler: [0, 30, 0]        # parallel to R" in files["best.yaml"]


def test_duration_scale_edits_each_timing(tmp_path):
    _, _, files = run_edit(tmp_path, TEXT, ["duration_scale"], [1.5])
    out = files["best.yaml"]
    assert "- home: {duration: 3}" in out
    assert "timing: {T1: 1.125, T2: 3.375, Tf: 4.5}" in out
    assert "duration: 7.5        # joint move home -> pre-grasp" in out
    assert "- retreat: {distance: 3.0, duration: 3}" in out


def test_separate_workcell_and_model_file_run_from_the_output_folder(tmp_path):
    """A task whose workcell is another file and whose robots use a model file next to
    it: best.yaml points to an edited copy of the workcell, whose model path is
    rewritten relative to the output folder."""
    src = tmp_path / "cell"
    (src / "models").mkdir(parents=True)
    shutil.copy(builtin_models()["rhino_xr3"], src / "models" / "my_rhino.yaml")
    doc = yaml.safe_load(TEXT)
    wc_text = "# the cell\nworkcell:\n" + "\n".join(
        "  " + line for line in TEXT.split("workcell:\n", 1)[1].split("phases:")[0].splitlines())
    wc_text = wc_text.replace("model: rhino_xr3", "model: models/my_rhino.yaml")
    (src / "cell.yaml").write_text(wc_text)
    task_text = TEXT.split("workcell:\n", 1)[0] + "workcell: cell.yaml\nphases:" + \
        TEXT.split("phases:", 1)[1]
    (src / "task.yaml").write_text(task_text)
    assert doc["rate"] == 20
    t = load_template(src / "task.yaml")
    vs = parse_vary(["robot1.base.y=-8:0:1", "object.x=-1:1:1"], t.robot_names)
    out = tmp_path / "elsewhere" / "out"
    out.mkdir(parents=True)
    files = best_files(t, vs, [-4, 1], out)
    assert set(files) == {"best.yaml", BEST_WORKCELL}
    assert 'workcell: "best-workcell.yaml"' in files["best.yaml"]
    assert files[BEST_WORKCELL].count('model: "../../cell/models/my_rhino.yaml"') == 2
    assert files[BEST_WORKCELL].startswith("# the cell\n")
    for name, text in files.items():
        (out / name).write_text(text)
    got = load_task(out / "best.yaml")
    want = candidate_task(t, vs, [-4, 1])
    np.testing.assert_allclose(got.workcell.robot("robot1").X_RB,
                               want.workcell.robot("robot1").X_RB, atol=1e-12)
    np.testing.assert_allclose(got.workcell.object.X_RP0, want.workcell.object.X_RP0, atol=1e-12)
    assert re.search(r"position: \[66, -6, 7\]", files[BEST_WORKCELL])
