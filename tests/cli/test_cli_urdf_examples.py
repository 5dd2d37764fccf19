"""The URDF examples (two UR5e with a tray, a KUKA and a UR with a bar) plan feasible with
the closed-form 6R IK, and their files (plan.json with the chains' joint placements,
the viewer) are written and read back."""

import contextlib
import io
import json
from pathlib import Path

import numpy as np
import pytest

import coopsim
from coopsim.cli.main import EXIT_OK, main
from coopsim.fileio.export import load_plan_json
from coopsim.fileio.task_file import load_task
from coopsim.planning.planner import plan_task
from coopsim.robots import forward_kinematics
from coopsim.robots.ik_6r import analytic_family

EXAMPLES = Path(coopsim.__file__).resolve().parent / "examples"


def run_cli(args):
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        rc = main(args)
    return rc, out.getvalue(), err.getvalue()


@pytest.mark.parametrize("name, families", [("two_ur5e_tray", {"ur"}),
                                            ("mixed_cell", {"ur", "opw"})])
def test_urdf_example_plans_feasible(name, families):
    task = load_task(EXAMPLES / f"{name}.yaml")
    assert {analytic_family(rp.model)["family"] for rp in task.workcell.robots} == families
    assert all(rp.model.is_chain for rp in task.workcell.robots)
    plan = plan_task(task)
    assert plan.feasible, plan.report["violations"]
    # the tools follow the object: FK of the planned joints is the grasp on the object
    coop = next(ph for ph in plan.phase_spans if ph[0] == "cooperation")
    held = (plan.t > coop[1]) & (plan.t < coop[2])
    assert held.sum() > 10
    for rp, tr in zip(task.workcell.robots, plan.robots):
        X = rp.X_RB @ forward_kinematics(rp.model, tr.q[held])
        np.testing.assert_allclose(X, plan.X_RP[held] @ rp.X_PT, atol=1e-9)


def test_mixed_cell_run_writes_files_and_view_reads_them(tmp_path):
    out = tmp_path / "out"
    rc, stdout, stderr = run_cli(["run", str(EXAMPLES / "mixed_cell.yaml"), "-o", str(out),
                                  "-q"])
    assert rc == EXIT_OK, stdout[-2000:] + stderr
    d = json.loads((out / "plan.json").read_text())
    kuka = d["workcell"]["robots"][0]
    assert kuka["convention"] == "chain" and len(kuka["joint_T"]) == 6
    back = load_plan_json(out / "plan.json")
    m = back.workcell.robots[0].model
    q = back.robots[0].q[::50]
    ref = load_task(EXAMPLES / "mixed_cell.yaml").workcell.robots[0].model
    np.testing.assert_allclose(forward_kinematics(m, q), forward_kinematics(ref, q), atol=1e-12)
    rc, _, err = run_cli(["view", str(out / "plan.json"), "-o", str(tmp_path / "v.html")])
    assert rc == EXIT_OK, err
    assert (tmp_path / "v.html").stat().st_size > 1000


def test_ik_choice_in_the_task_file(tmp_path):
    from coopsim.errors import InputError
    from coopsim.robots.ik import inverse_kinematics
    text = (EXAMPLES / "two_ur5e_tray.yaml").read_text()
    p = tmp_path / "t.yaml"
    p.write_text(text.replace("      model: ur5e\n", "      model: ur5e\n      ik: numeric\n", 1))
    task = load_task(p)
    m_num, m_auto = (rp.model for rp in task.workcell.robots)
    X = forward_kinematics(m_auto, np.array([[0.1, -1.2, -1.4, 1.0, -1.5, 0.2]]))
    assert inverse_kinematics(m_num, X, seed=np.zeros(6) + 0.1).method == "numeric"
    assert inverse_kinematics(m_auto, X).method == "closed_form"
    p.write_text(text.replace("      model: ur5e\n", "      model: ur5e\n      ik: opw\n", 1))
    with pytest.raises(InputError, match=r"t\.yaml:\d+: workcell\.robots\[0\]\.ik: ik: opw"):
        load_task(p)
