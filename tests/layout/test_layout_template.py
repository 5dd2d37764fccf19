"""Candidates applied to a task file equal the same file edited by hand."""

import math
from pathlib import Path

import numpy as np
import pytest

from coopsim.fileio.task_file import load_task_text
from coopsim.layout.template import candidate_task, load_template, template_from_text
from coopsim.layout.variables import parse_vary
from coopsim.planning.planner import plan_task

DATA = Path(__file__).resolve().parent.parent / "data"
TASK = DATA / "search_task.yaml"
TEXT = TASK.read_text()
CM, DEG = 0.01, math.pi / 180


def by_hand(*edits, text=TEXT):
    for old, new in edits:
        assert text.count(old) == 1, old
        text = text.replace(old, new)
    return load_task_text(text, "hand.yaml", DATA)


def cand(specs, values, text=None):
    t = load_template(TASK) if text is None else template_from_text(text, "t.yaml", DATA)
    vs = parse_vary([f"{s}=0.1:1000:1" if s == "duration_scale" else f"{s}=-1000:1000:1"
                     for s in specs], t.robot_names)
    return candidate_task(t, vs, values)


def test_base_offset_is_the_edited_row():
    got = cand(["robot1.base.y"], [-4])
    want = by_hand(("[ 0, -1, 0, 49.5]", "[ 0, -1, 0, 45.5]"))
    np.testing.assert_allclose(got.workcell.robot("robot1").X_RB, want.workcell.robot("robot1").X_RB,
                               atol=1e-15)
    np.testing.assert_array_equal(got.workcell.robot("robot2").X_RB,
                                  want.workcell.robot("robot2").X_RB)


def test_base_yaw_and_shift_turn_about_the_base_origin():
    got = cand(["robot2.base.yaw", "robot2.base.x"], [10, 1.5])
    c, s = math.cos(190 * DEG), math.sin(190 * DEG)      # the base is turned 180 deg already
    want = by_hand(("[-1,  0, 0,  65.0]", f"[{c!r}, {-s!r}, 0, 66.5]"),
                   ("[ 0, -1, 0, -40.5]", f"[{s!r}, {c!r}, 0, -40.5]"))
    np.testing.assert_allclose(got.workcell.robot("robot2").X_RB,
                               want.workcell.robot("robot2").X_RB, atol=1e-12)


def test_object_pose_and_relative_vias_follow():
    got = cand(["object.x", "object.roll", "object.z"], [2, 90, -1])
    want = by_hand(("pose: {position: [65, -6, 7]}",
                    "pose: {position: [67, -6, 6], euler: [0, 0, 90]}"))
    np.testing.assert_allclose(got.workcell.object.X_RP0, want.workcell.object.X_RP0, atol=1e-12)
    coop_g = next(p for p in got.phases if p.kind == "cooperation")
    coop_w = next(p for p in want.phases if p.kind == "cooperation")
    for a, b in zip(coop_g.vias, coop_w.vias):
        np.testing.assert_allclose(a.X, b.X, atol=1e-12)
    # the relative via "lifted" moved with the start pose
    np.testing.assert_allclose(coop_g.vias[0].X[:3, 3], np.array([67, 8, 23]) * CM, atol=1e-12)


def test_yaw_pitch_roll_order():
    """R = Rz(yaw) Ry(pitch) Rx(roll) R_file, checked against an explicit product."""
    got = cand(["object.roll", "object.pitch", "object.yaw"], [10, 20, 30])

    def rot(axis, a):
        c, s = math.cos(a * DEG), math.sin(a * DEG)
        i, j = [(1, 2), (2, 0), (0, 1)][axis]
        R = np.eye(3)
        R[i, i], R[i, j], R[j, i], R[j, j] = c, -s, s, c
        return R
    want = rot(2, 30) @ rot(1, 20) @ rot(0, 10)
    np.testing.assert_allclose(got.workcell.object.X_RP0[:3, :3], want, atol=1e-12)


def test_grasp_offset_in_object_frame():
    got = cand(["robot1.grasp.z", "robot1.grasp.x"], [1, -0.5])
    want = by_hand(("[ 0, 1,  0,  0.0]", "[ 0, 1,  0,  -0.5]"),
                   ("[-1, 0,  0,  0.0]", "[-1, 0,  0,  1.0]"))
    np.testing.assert_allclose(got.workcell.robot("robot1").X_PT, want.workcell.robot("robot1").X_PT,
                               atol=1e-12)


def test_duration_scale_scales_every_given_timing():
    base = load_template(TASK).task
    got = cand(["duration_scale"], [1.5])
    for pa, pb in zip(got.phases, base.phases):
        for f in ("timing", "approach_timing"):
            ta, tb = getattr(pa, f), getattr(pb, f)
            if tb.Tf is None:
                assert ta.Tf is None
            else:
                np.testing.assert_allclose([ta.T1, ta.T2, ta.Tf],
                                           1.5 * np.array([tb.T1, tb.T2, tb.Tf]))
        for va, vb in zip(pa.vias, pb.vias):
            np.testing.assert_allclose([va.timing.T1, va.timing.T2, va.timing.Tf],
                                       1.5 * np.array([vb.timing.T1, vb.timing.T2,
                                                       vb.timing.Tf]))


def test_duration_scale_on_limit_timed_vias():
    """Speed limits / k and acceleration limits / k^2: the path takes k times as long."""
    text = TEXT.replace("timing: {T1: 0.75, T2: 2.25, Tf: 3.0}",
                        "timing: {v_max: 8, a_max: 10}").replace(
        "timing: {T1: 2.0, T2: 6.0, Tf: 8.0}", "timing: {w_max: 30, alpha_max: 40}")
    text = text.replace("rate: 20 ", "rate: 1000")
    spans = {}
    for k in (1.0, 2.0):
        task = cand(["duration_scale"], [k], text)
        plan = plan_task(task, interference=False, dynamics=False)
        kind, a, b = next(s for s in plan.phase_spans if s[0] == "cooperation")
        spans[k] = b - a
    assert spans[2.0] == pytest.approx(2 * spans[1.0], abs=2e-3)


def test_rate_override_and_models_loaded_once():
    t = load_template(TASK)
    vs = parse_vary(["object.x=0:1:1"], t.robot_names)
    task = candidate_task(t, vs, [0.0], rate=10)
    assert task.rate == 10.0
    assert task.workcell.robots[0].model is t.models[("rhino_xr3", None, None, None)]
    assert task.workcell.robots[0].model is task.workcell.robots[1].model


def test_a_robot_entrys_max_accel_stays_its_own_in_every_candidate():
    # both robots name the same model; only robot1's entry sets max_accel: the model
    # the template keeps for candidates is the file's, so robot2 keeps the model's limits
    home = next(ln for ln in TEXT.splitlines() if ln.strip().startswith("home:"))
    text = TEXT.replace(home, home + "\n" + " " * (len(home) - len(home.lstrip()))
                        + "max_accel: 90", 1)
    t = template_from_text(text, "t.yaml", DATA)
    vs = parse_vary(["robot1.base.x=-1000:1000:1"], t.robot_names)
    task = candidate_task(t, vs, [1.0])
    by = {rp.name: rp.model for rp in task.workcell.robots}
    plain = load_task_text(TEXT, "hand.yaml", DATA).workcell.robots
    np.testing.assert_allclose(by[plain[0].name].qdd_max, np.radians(90.0))
    np.testing.assert_allclose(by[plain[1].name].qdd_max, plain[1].model.qdd_max)
