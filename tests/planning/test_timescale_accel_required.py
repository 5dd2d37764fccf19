"""time_scaling needs an acceleration limit for every joint: a model without them (every
URDF) is refused when the task is loaded, with one line naming the robot, the joints and
how to give them; given in the task's robot entry (`max_accel`), the plan keeps them and
never shows DISCONTINUITY."""

import contextlib
import dataclasses
import io
import re
from pathlib import Path

import numpy as np
import pytest

from coopsim.cli.main import EXIT_BAD_INPUT, main
from coopsim.errors import InputError
from coopsim.fileio.model_file import load_model
from coopsim.fileio.task_file import load_task, load_task_text
from coopsim.fileio.urdf_write import model_urdf
from coopsim.planning.planner import plan_task
from coopsim.status import Status

from timescale_helpers import fd_peak_ratios, fd_rates

EX = Path(__file__).resolve().parents[2] / "src" / "coopsim" / "examples"
FASTEST = EX / "paper_example1_fastest.yaml"
JOINTS = "waist, shoulder, elbow, tool_pitch, tool_roll"


def _urdf_task(tmp_path, entry_extra=""):
    """Example 1 fastest with both arms the Rhino written as a URDF (no max_accel);
    ``entry_extra`` is added to both robot entries."""
    (tmp_path / "rhino.urdf").write_text(model_urdf(load_model("rhino_xr3"), "rhino"))
    txt = FASTEST.read_text().replace("model: rhino_xr3", "model: rhino.urdf")
    if entry_extra:
        txt = re.sub(r"(\n      color: [^\n]*)", rf"\1\n      {entry_extra}", txt)
    f = tmp_path / "t.yaml"
    f.write_text(txt)
    return f


def test_urdf_arm_with_time_scaling_is_refused_in_one_line(tmp_path):
    f = _urdf_task(tmp_path)
    with pytest.raises(InputError) as exc:
        load_task(f)
    msg = str(exc.value)
    assert "\n" not in msg
    assert re.match(r"^.*t\.yaml:\d+: phases\[0\]\.home\.time_scaling: time_scaling needs an "
                    r"acceleration limit for every joint, and robot 'robot1'", msg), msg
    assert f"has none for {JOINTS} (a URDF gives no acceleration limits)" in msg
    assert "give max_accel in workcell.robots[0]" in msg and "deg/s^2" in msg
    # the line is the one of the first time_scaling
    line = int(re.match(r"^.*t\.yaml:(\d+):", msg).group(1))
    assert "- home: {time_scaling: optimal}" in f.read_text().splitlines()[line - 1]
    err = io.StringIO()
    with contextlib.redirect_stderr(err), contextlib.redirect_stdout(io.StringIO()):
        assert main(["check", str(f), "-q"]) == EXIT_BAD_INPUT
    assert len(err.getvalue().strip().splitlines()) == 1


def test_the_same_urdf_task_hand_timed_is_not_refused(tmp_path):
    (tmp_path / "rhino.urdf").write_text(model_urdf(load_model("rhino_xr3"), "rhino"))
    txt = (EX / "paper_example1.yaml").read_text().replace("model: rhino_xr3",
                                                           "model: rhino.urdf")
    task = load_task_text(txt, "t.yaml", tmp_path)
    assert np.all(np.isinf(task.workcell.robots[0].model.qdd_max))


def test_max_accel_in_the_robot_entry_gives_a_continuous_plan_within_the_limits(tmp_path):
    # the URDF keeps the DH model's speed and torque limits; with the DH model's 180 deg/s^2
    # given in the task, the plan is the DH example's
    task = load_task(_urdf_task(tmp_path, "max_accel: 180"))
    for rp in task.workcell.robots:
        np.testing.assert_allclose(rp.model.qdd_max, np.radians(180.0), rtol=1e-12)
    plan = plan_task(task, interference=False)
    assert plan.feasible, plan.report["violations"]
    for rt in plan.robots:
        assert not np.any(rt.status & int(Status.DISCONTINUITY))
    assert np.all(fd_peak_ratios(plan) <= 1.0)
    dh = plan_task(load_task(FASTEST), interference=False, dynamics=False)
    assert plan.t[-1] == pytest.approx(dh.t[-1], rel=0.02)


def test_a_list_names_only_the_joints_still_missing(tmp_path):
    f = _urdf_task(tmp_path, "max_accel: [180, 180, 180, 180, null]")
    with pytest.raises(InputError, match=r"robot 'robot1' \(model 'rhino'\) has none for "
                                         r"tool_roll \(a URDF"):
        load_task(f)


@pytest.mark.parametrize("value, msg", [
    ("-5", r"workcell\.robots\[0\]\.max_accel: must be positive, got -5"),
    ("[180, 180]", r"workcell\.robots\[0\]\.max_accel: expected one number or 5 values "
                   r"\(the model 'Rhino XR-3' has 5 joints\), got 2 values"),
    ("[180, 180, 0, 180, 180]", r"workcell\.robots\[0\]\.max_accel\[2\]: must be positive"),
    ("fast", r"workcell\.robots\[0\]\.max_accel"),
])
def test_bad_max_accel_is_one_line(value, msg):
    txt = FASTEST.read_text().replace("      color: \"#1f77b4\"",
                                      f"      color: \"#1f77b4\"\n      max_accel: {value}")
    with pytest.raises(InputError, match=r"^ex1\.yaml:\d+: " + msg) as exc:
        load_task_text(txt, "ex1.yaml", EX)
    assert "\n" not in str(exc.value)


def test_max_accel_in_the_entry_replaces_the_models_and_is_kept(tmp_path):
    txt = FASTEST.read_text().replace("      color: \"#1f77b4\"",
                                      "      color: \"#1f77b4\"\n      max_accel: 90")
    task = load_task_text(txt, "ex1.yaml", EX)
    np.testing.assert_allclose(task.workcell.robots[0].model.qdd_max, np.radians(90.0))
    np.testing.assert_allclose(task.workcell.robots[1].model.qdd_max, np.radians(180.0))
    plan = plan_task(task, interference=False, dynamics=False)
    fast = plan_task(load_task(FASTEST), interference=False, dynamics=False)
    assert plan.feasible and plan.t[-1] > fast.t[-1]
    dt = plan.t[1] - plan.t[0]
    _, qdd = fd_rates(plan.robots[0].q, dt)
    assert np.abs(qdd).max() <= np.radians(90.0) * 1.0 + 1e-9
    assert np.abs(qdd).max() > 0.95 * np.radians(90.0)


def test_a_plan_built_in_code_without_accel_limits_is_refused_by_the_planner():
    task = load_task(FASTEST)
    rp = task.workcell.robots[1]
    acc = rp.model.qdd_max.copy()
    acc[[0, 2]] = np.inf
    task.workcell.robots[1] = dataclasses.replace(rp, model=dataclasses.replace(
        rp.model, qdd_max=acc))
    with pytest.raises(InputError, match=r"paper_example1_fastest\.yaml:\d+: phases\[0\]\.home"
                                         r"\.time_scaling: time_scaling needs an acceleration "
                                         r"limit for every joint that moves, and robot "
                                         r"'robot2' has none for waist, elbow"):
        plan_task(task, interference=False, dynamics=False)
