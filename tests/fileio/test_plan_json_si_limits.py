"""plan.json's joint rate limits are SI (version 3), also for a prismatic joint in a
millimetre file, while its joint values stay in the file's unit; versions 1 and 2 (rate
limits of a prismatic joint in the file's length unit) are still read correctly."""

import contextlib
import io
import json
from pathlib import Path

import numpy as np
import pytest

from coopsim.cli.main import EXIT_OK, main
from coopsim.fileio.export import (FORMAT_VERSION, LIMIT_UNITS, atomic_write, load_plan_json,
                                   plan_to_json)
from coopsim.fileio.model_file import load_model
from coopsim.fileio.task_file import load_task_text
from coopsim.planning.planner import plan_task
from coopsim.robots import forward_kinematics

DATA = Path(__file__).resolve().parent.parent / "data"
HOME_DEG = [20.0, 70.0, 0.0, 10.0, 60.0, 15.0]     # the slide (mm) filled in below
HOME_SLIDE, START_SLIDE = 500.0, 300.0


def _task_text(method="fit"):
    m = load_model(DATA / "stanford_mm.yaml")
    q = np.radians(HOME_DEG)
    q[2] = HOME_SLIDE / 1000.0
    X = forward_kinematics(m, q[None])[0]
    rows = "\n".join(f"        - [{', '.join(f'{v:.17g}' for v in X[i, :3])}, "
                     f"{X[i, 3] * 1000.0:.17g}]" for i in range(3))
    home = [*HOME_DEG]
    home[2] = HOME_SLIDE
    start = [*home]
    start[2] = START_SLIDE
    return f"""
units: {{length: mm, angle: deg, mass: kg}}
rate: 200
workcell:
  robots:
    - name: arm
      model: stanford_mm.yaml
      base: identity
      grasp: identity
      home: [{', '.join(f'{v:g}' for v in home)}]
      start: [{', '.join(f'{v:g}' for v in start)}]
  object:
    shape: box
    size: [40, 40, 40]
    mass: 0.2
    pose:
{rows}
phases:
  - home: {{time_scaling: {method}}}
  - cooperation:
      time_scaling: {method}
      rotation: axis
      vias:
        - translate: [0, 0, 60]
"""


@pytest.fixture(scope="module")
def slide_plan():
    task = load_task_text(_task_text("fit"), "slide.yaml", DATA)
    return plan_task(task, interference=False)


def test_prismatic_joint_in_mm_is_timed_to_its_si_limits(slide_plan):
    p = slide_plan
    m = p.workcell.robots[0].model
    assert m.joint_types[2] == "prismatic"
    # the model file's 500 mm/s and 1000 mm/s^2 are 0.5 m/s and 1 m/s^2 inside
    assert m.qd_max[2] == pytest.approx(0.5) and m.qdd_max[2] == pytest.approx(1.0)
    assert p.feasible, p.report["violations"]
    from coopsim.planning.plan import PHASE_CODE
    home = p.phase == PHASE_CODE["home"]
    q3 = p.robots[0].q[home, 2]
    np.testing.assert_allclose([q3[0], q3[-1]], [0.3, 0.5], atol=1e-9)
    # the home move of 0.2 m is bound by the slide: v^2 / a = 0.25 m > 0.2 m, so a
    # triangle: the shortest time is 2 sqrt(d / a) (the fit aims at 99.5 % of the limits)
    assert p.time_scaling[0]["duration"] == pytest.approx(2 * np.sqrt(0.2 / 1.0), rel=0.01)
    qd = np.gradient(p.robots[0].q[:, 2], p.t)
    assert np.abs(qd).max() <= 0.5 * (1 + 1e-9)


def test_plan_json_rate_limits_are_si_and_joint_values_in_the_file_unit(slide_plan):
    d = json.loads(plan_to_json(slide_plan))
    assert d["version"] == FORMAT_VERSION == 3
    assert d["units"]["length"] == "mm" and d["units"]["joint_limits"] == LIMIT_UNITS
    j = d["workcell"]["robots"][0]["joints"]
    assert j[2]["type"] == "prismatic"
    assert j[2]["qd_max"] == pytest.approx(0.5)            # m/s, not 500 mm/s
    assert j[2]["qdd_max"] == pytest.approx(1.0)           # m/s^2
    assert (j[2]["q_min"], j[2]["q_max"]) == pytest.approx((200.0, 900.0))   # mm, as q
    assert j[0]["qd_max"] == pytest.approx(np.radians(90.0))
    assert j[0]["qdd_max"] == pytest.approx(np.radians(300.0))
    assert all(x["tau_max"] is None for x in j)
    assert d["workcell"]["robots"][0]["q_home"][2] == pytest.approx(HOME_SLIDE)
    # the slide's values and rates in mm, mm/s: 300 -> 500 mm
    from coopsim.fileio.planjson import decode_array
    q = decode_array(d["robots"][0]["q"])
    assert q[0, 2] == pytest.approx(START_SLIDE)
    pf = np.array([1, 1, 1000.0, 1, 1, 1])
    np.testing.assert_allclose(q, slide_plan.robots[0].q * pf, rtol=1e-12, atol=1e-12)
    qd = decode_array(d["robots"][0]["qd"])
    assert np.abs(qd[:, 2]).max() == pytest.approx(1000 * np.abs(slide_plan.robots[0].qd[:, 2]).max(),
                                                   rel=1e-6)


@pytest.mark.parametrize("version", [1, 2, 3])
def test_every_version_loads_the_same_si_limits(slide_plan, tmp_path, version):
    text = plan_to_json(slide_plan, version=version)
    d = json.loads(text)
    assert d["version"] == version
    # versions 1 and 2 kept a prismatic joint's rate limits in the file's unit
    assert d["workcell"]["robots"][0]["joints"][2]["qd_max"] == pytest.approx(
        0.5 if version >= 3 else 500.0)
    assert ("joint_limits" in d["units"]) == (version >= 3)
    back = load_plan_json(atomic_write(tmp_path / "plan.json", text))
    m, mb = slide_plan.workcell.robots[0].model, back.workcell.robots[0].model
    np.testing.assert_allclose(mb.qd_max, m.qd_max, rtol=1e-12)
    np.testing.assert_allclose(mb.qdd_max, m.qdd_max, rtol=1e-12)
    np.testing.assert_allclose(mb.q_min, m.q_min, rtol=1e-12)
    np.testing.assert_allclose(back.robots[0].q, slide_plan.robots[0].q, atol=1e-12)
    np.testing.assert_allclose(back.robots[0].X_BT, slide_plan.robots[0].X_BT, atol=1e-9)


def test_coopsim_run_then_view_round_trips(tmp_path):
    task = tmp_path / "slide.yaml"
    task.write_text(_task_text("optimal"))
    (tmp_path / "stanford_mm.yaml").write_text((DATA / "stanford_mm.yaml").read_text())
    out = io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(out):
        rc = main(["run", str(task), "-o", str(tmp_path / "out"), "-q", "--outputs", "json"])
        assert rc == EXIT_OK, out.getvalue()
        rc = main(["view", str(tmp_path / "out" / "plan.json"), "-o", str(tmp_path / "v.html")])
    assert rc == EXIT_OK, out.getvalue()
    d = json.loads((tmp_path / "out" / "plan.json").read_text())
    assert d["workcell"]["robots"][0]["joints"][2]["qd_max"] == pytest.approx(0.5)
    back = load_plan_json(tmp_path / "out" / "plan.json")
    assert back.workcell.robots[0].model.qd_max[2] == pytest.approx(0.5)
    assert back.workcell.robots[0].model.qdd_max[2] == pytest.approx(1.0)
    assert (tmp_path / "v.html").stat().st_size > 1000


def test_a_limit_that_is_not_positive_is_refused(slide_plan, tmp_path):
    d = json.loads(plan_to_json(slide_plan, version=1))
    d["workcell"]["robots"][0]["joints"][2]["qdd_max"] = -1.0
    p = tmp_path / "plan.json"
    p.write_text(json.dumps(d))
    from coopsim.errors import InputError
    with pytest.raises(InputError, match=r"workcell\.robots\[0\]\.joints\[2\]\.qdd_max: "
                                         r"must be positive"):
        load_plan_json(p)
