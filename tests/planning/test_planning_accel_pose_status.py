"""JOINT_ACCEL_LIMIT, and status bits that agree with the achieved pose errors."""

from pathlib import Path

import numpy as np
import pytest

import coopsim
from coopsim.fileio.task_file import load_task_text
from coopsim.fileio.urdf_write import model_urdf
from coopsim.planning.planner import plan_task
from coopsim.status import Status

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"


def _task(text, path=EXAMPLES / "variant.yaml", base_dir=EXAMPLES):
    return load_task_text(text, str(path), base_dir=base_dir)


def _example(name="paper_example1.yaml"):
    return (EXAMPLES / name).read_text()


def test_hand_timed_fast_home_move_sets_the_accel_bit_at_the_right_joint():
    src = _example()
    old = "- home: {duration: 2.0}"
    assert old in src
    task = _task(src.replace(old, "- home: {duration: 2.0, accel_fraction: 0.01}"))
    plan = plan_task(task, interference=False, dynamics=False)
    assert not plan.feasible
    bad = [x for x in plan.report["violations"] if x["status"] == "JOINT_ACCEL_LIMIT"]
    assert bad
    for x in bad:
        i = [r.name for r in plan.robots].index(x["robot"])
        r, m = plan.robots[i], task.workcell.robots[i].model
        # independent evidence: second differences of q (as from joints.npz)
        dt = np.diff(plan.t)
        qdd_fd = np.diff(r.q, 2, axis=0) / (dt[1:, None] * dt[:-1, None])
        fd_ratio = np.abs(qdd_fd) / m.qdd_max
        k, j = np.unravel_index(np.argmax(fd_ratio), fd_ratio.shape)
        assert fd_ratio[k, j] > 1.0
        # at least what the samples show
        assert x["worst_value"] >= fd_ratio[k, j] * (1 - 1e-6)
        # hand-computed: a trapezoid of duration T, accel phase f T over dq peaks at
        # dq / (T (1 - f)) / (f T)
        T, f = 2.0, 0.01
        rp = task.workcell.robots[i]
        dq = np.abs(np.asarray(rp.q_home) - np.asarray(rp.q_start))
        hand = dq / (T * (1 - f)) / (f * T) / m.qdd_max
        assert x["worst_value"] == pytest.approx(hand.max(), rel=1e-6)
        worst = {m.joint_names[jj] for jj in np.flatnonzero(hand >= hand.max() * (1 - 1e-9))}
        assert x["worst_joint_name"] in worst
        assert m.joint_names[j] in worst
        # the bit is set exactly where |qdd| or the step of qd exceeds the limit
        st = (r.status & int(Status.JOINT_ACCEL_LIMIT)) != 0
        a = np.abs(r.qdd)
        a[1:] = np.maximum(a[1:], np.abs(np.diff(r.qd, axis=0)) / dt[:, None])
        assert np.array_equal(st, (a / m.qdd_max).max(axis=1) > 1 + 1e-6)


@pytest.mark.parametrize("name", sorted(p.name for p in EXAMPLES.glob("*.yaml")))
def test_shipped_examples_are_not_accel_flagged(name):
    task = _task(_example(name), EXAMPLES / name)
    plan = plan_task(task, interference=False, dynamics=False)
    for r in plan.robots:
        assert not np.any(r.status & int(Status.JOINT_ACCEL_LIMIT)), name


def _urdf_example(tmp_path, text=None):
    (tmp_path / "rhino.urdf").write_text(model_urdf(coopsim.load_model("rhino_xr3")))
    text = (text or _example()).replace("model: rhino_xr3", "model: rhino.urdf")
    p = tmp_path / "ex1.yaml"
    p.write_text(text)
    return load_task_text(text, str(p), base_dir=tmp_path)


def test_urdf_rhino_example1_plans_as_the_dh_rhino(tmp_path):
    dh = plan_task(_task(_example(), EXAMPLES / "paper_example1.yaml"),
                   interference=False, dynamics=False)
    ur = plan_task(_urdf_example(tmp_path), interference=False, dynamics=False)
    assert dh.feasible
    for rd, ru in zip(dh.robots, ur.robots):
        assert ru.pos_error.max() < 1e-6 and ru.rot_error.max() < 1e-6
    if ur.feasible:
        for rd, ru in zip(dh.robots, ur.robots):
            # the same joints (the wrist roll at the pre-grasp is pi from the start's 0,
            # where +pi and -pi are the same pose: both solvers must take the same one)
            np.testing.assert_allclose(ru.q, rd.q, atol=1e-8)
            np.testing.assert_allclose(ru.X_BT, rd.X_BT, atol=1e-9)
    else:   # then the status has to say why
        assert any(np.any(r.status) for r in ur.robots)


def test_status_agrees_with_pose_error():
    # a plan whose accepted joints miss the target roll: the pose error sets the bit
    from coopsim.planning.planner import set_kinematic_status
    dh = plan_task(_task(_example(), EXAMPLES / "paper_example1.yaml"),
                   interference=False, dynamics=False)
    r = dh.robots[0]
    N = len(dh.t)
    r.status[:] = 0
    r.rot_error = np.where(np.arange(N) == N // 2, np.pi, 0.0)
    r.pos_error = np.where(np.arange(N) == N // 3, 1e-3, 0.0)
    set_kinematic_status(dh, 0, np.zeros(N, bool), np.zeros(N), 0.0)
    o = (r.status & int(Status.ORIENTATION_OUT_OF_REACH)) != 0
    u = (r.status & int(Status.UNREACHABLE)) != 0
    assert o[N // 2] and o.sum() == 1
    assert u[N // 3] and u.sum() == 1
    assert r.values[Status.ORIENTATION_OUT_OF_REACH][N // 2] == pytest.approx(np.pi)
    assert r.values[Status.UNREACHABLE][N // 3] == pytest.approx(1e-3)


def test_urdf_rhino_with_an_unreachable_roll_is_flagged(tmp_path):
    # the tool roll limited to +-0.3 rad: the grasps need rolls beyond it, which the
    # numerical solve cannot reach; the missed orientation must set the bit, with the
    # angle FK(q) is off the target
    text = model_urdf(coopsim.load_model("rhino_xr3"))
    i = text.index('<joint name="tool_roll"')
    j = text.index("<limit", i)
    k = text.index("/>", j)
    text = text[:j] + '<limit lower="-0.3" upper="0.3" velocity="1.5707963267948966" ' \
        'effort="9.6"' + text[k:]
    (tmp_path / "rhino.urdf").write_text(text)
    # the numerical solve (a URDF of the Rhino's structure gets the closed form by default,
    # which meets the pose on another branch and flags JOINT_LIMIT instead)
    src = _example().replace("model: rhino_xr3", "model: rhino.urdf\n      ik: numeric")
    p = tmp_path / "ex1.yaml"
    p.write_text(src)
    plan = plan_task(load_task_text(src, str(p), base_dir=tmp_path),
                     interference=False, dynamics=False)
    assert not plan.feasible
    for r in plan.robots:
        o = (r.status & int(Status.ORIENTATION_OUT_OF_REACH)) != 0
        assert np.array_equal(o, (r.rot_error > 1e-6) | (r.orientation_off > 1e-6))
        assert np.any(o)
        assert r.rot_error.max() > 1e-3
        only = o & (r.orientation_off <= 1e-6)     # flagged by the pose error alone
        np.testing.assert_allclose(r.values[Status.ORIENTATION_OUT_OF_REACH][only],
                                   r.rot_error[only])
    v = [x for x in plan.report["violations"] if x["status"] == "ORIENTATION_OUT_OF_REACH"]
    assert {x["robot"] for x in v} == {r.name for r in plan.robots}
