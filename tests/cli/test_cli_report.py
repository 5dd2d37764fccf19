"""The printed report: each worst value in the unit of its joint, ratios that stay short
for huge values, the orientation wording per arm, the joint named in the violations."""

import dataclasses
import io
from pathlib import Path

import numpy as np
import pytest
from rich.console import Console

from coopsim.cli.report import print_report, value_text
from coopsim.fileio.task_file import load_task, load_task_text
from coopsim.planning.assemble import plan_from_joint_motion
from coopsim.planning.report import build_report
from coopsim.status import Status

DATA = Path(__file__).resolve().parent.parent / "data"

SLIDER_TASK = (DATA / "puma_slider_task.yaml").read_text(encoding="utf-8")


def slider_plan():
    """A PUMA 560 with a prismatic third joint (0 .. 0.5 m, at most 0.25 m/s) and torque
    limits of 100 N m (N): the slider goes 0.1 -> 0.6 m in 1 s, 0.1 m beyond its limit
    and at 0.5 m/s, twice its speed limit; wrist_1 (joint 4) is given 250 N m."""
    task = load_task_text(SLIDER_TASK)
    rp = task.workcell.robots[0]
    m = rp.model
    types = list(m.joint_types)
    types[2] = "prismatic"
    q_min, q_max, qd_max = m.q_min.copy(), m.q_max.copy(), m.qd_max.copy()
    q_min[2], q_max[2], qd_max[2] = 0.0, 0.5, 0.25
    rp.model = dataclasses.replace(m, joint_types=tuple(types), q_min=q_min, q_max=q_max,
                                   qd_max=qd_max, tau_max=np.full(6, 100.0))
    t = np.linspace(0.0, 1.0, 11)
    q = np.zeros((11, 6))
    q[:, 2] = 0.1 + 0.5 * t
    p = plan_from_joint_motion(task.workcell, t, [q])
    rt = p.robots[0]
    rt.tau = np.zeros((11, 6))
    rt.tau[7, 3] = 250.0
    # the status bits, with their worst values, as the planner sets them (hand-computed)
    beyond = np.maximum(q[:, 2] - 0.5, 0.0)
    p.set_status(0, Status.JOINT_LIMIT, beyond > 1e-9, beyond)
    p.set_status(0, Status.JOINT_SPEED_LIMIT, np.ones(11, bool), np.full(11, 2.0))
    tau_ratio = np.abs(rt.tau).max(axis=1) / 100.0
    p.set_status(0, Status.TORQUE_LIMIT, tau_ratio > 1, tau_ratio)
    p.report = build_report(p)
    return p


def report_text(plan) -> str:
    console = Console(record=True, width=220, file=io.StringIO())
    print_report(plan, console)
    return console.export_text()


def violation_row(text, status):
    return next(line for line in text.splitlines() if f" {status} " in line)


def test_violations_name_the_worst_joint_from_the_plan_arrays():
    p = slider_plan()
    v = {x["status"]: x for x in p.report["violations"]}
    assert v["JOINT_LIMIT"]["worst_joint_name"] == "elbow"       # the slider
    assert v["JOINT_LIMIT"]["worst_value"] == pytest.approx(0.1)
    assert v["JOINT_LIMIT"]["worst_time"] == pytest.approx(1.0)
    assert v["JOINT_SPEED_LIMIT"]["worst_joint_name"] == "elbow"  # others have no limit
    assert v["TORQUE_LIMIT"]["worst_joint_name"] == "wrist_1"
    assert v["TORQUE_LIMIT"]["worst_time"] == pytest.approx(0.7)
    text = report_text(p)
    for status in ("JOINT_LIMIT", "JOINT_SPEED_LIMIT"):
        assert " elbow " in violation_row(text, status)
    assert " wrist_1 " in violation_row(text, "TORQUE_LIMIT")


def test_prismatic_joint_values_are_printed_in_the_length_unit():
    text = report_text(slider_plan())
    assert "10 cm beyond" in violation_row(text, "JOINT_LIMIT")          # 0.1 m
    assert "200% of limit" in violation_row(text, "JOINT_SPEED_LIMIT")
    assert "250% of limit" in violation_row(text, "TORQUE_LIMIT")
    # per phase: the smallest limit margin, -10 cm on the slider
    assert "-10 cm (elbow)" in text
    assert "deg beyond" not in text


def test_huge_ratios_are_printed_short():
    p = slider_plan()
    assert value_text("JOINT_SPEED_LIMIT", 1e60, p, 0, 2) == "1e+62% of limit"
    assert value_text("TORQUE_LIMIT", 12.345, p, 0, 3) == "1.23e+03% of limit"
    assert value_text("JOINT_ACCEL_LIMIT", 4.209, p, 0, 1) == "421% of limit"
    assert value_text("JOINT_LIMIT", np.radians(5.0), p, 0, 1) == "5 deg beyond"


def test_orientation_wording_depends_on_the_arm():
    rhinos = load_task(DATA / "two_rhinos.yaml")
    t = np.linspace(0.0, 1.0, 5)
    wc = rhinos.workcell
    p = plan_from_joint_motion(wc, t, [np.tile(rp.q_home, (5, 1)) for rp in wc.robots])
    assert value_text("ORIENTATION_OUT_OF_REACH", np.radians(3.0), p, 0) == \
        "3 deg off the arm's plane"
    puma = slider_plan()
    assert value_text("ORIENTATION_OUT_OF_REACH", np.radians(3.0), puma, 0) == \
        "3 deg orientation error"


def test_discontinuity_jump_in_the_angle_unit():
    if "DISCONTINUITY" not in Status.__members__:
        pytest.skip("no DISCONTINUITY status bit")
    rhinos = load_task(DATA / "two_rhinos.yaml")
    wc = rhinos.workcell
    p = plan_from_joint_motion(wc, np.linspace(0, 1, 3), [np.zeros((3, 5))] * 2)
    assert value_text("DISCONTINUITY", np.radians(30.0), p, 0) == "30 deg jump"


def test_report_says_when_a_plan_is_leader_follower(tmp_path):
    import io
    from pathlib import Path

    from rich.console import Console

    from coopsim.cli.report import print_report
    from coopsim.fileio.task_file import load_task_text
    from coopsim.planning.planner import plan_task
    ex = Path(__file__).resolve().parents[2] / "examples"
    src = (ex / "paper_example1.yaml").read_text().replace("rate: 100", "rate: 20")
    for leader, expected in (("robot1", True), (None, False)):
        text = src if leader is None else src.replace("rate: 20", f"rate: 20\nleader: {leader}")
        plan = plan_task(load_task_text(text, "t.yaml", base_dir=ex), interference=False,
                         dynamics=False)
        assert plan.report["leader"] == leader
        buf = io.StringIO()
        print_report(plan, Console(file=buf, width=200))
        assert ("leader-follower: the cooperation path is robot1's tool frame"
                in buf.getvalue()) == expected


def test_names_with_rich_markup_are_printed_literally():
    import io
    from pathlib import Path

    from rich.console import Console

    from coopsim.cli.report import print_report
    from coopsim.fileio.task_file import load_task_text
    from coopsim.planning.planner import plan_task
    ex = Path(__file__).resolve().parents[2] / "examples"
    src = (ex / "paper_example1.yaml").read_text().replace("rate: 100", "rate: 20")
    # robot names may not hold "[" (they prefix column names); a task name may
    src = src.replace("name: Paper example 1", "name: Paper [red]arm[/red] example 1")
    plan = plan_task(load_task_text(src, "t.yaml", base_dir=ex), dynamics=False)
    buf = io.StringIO()
    print_report(plan, Console(file=buf, width=250))
    assert "[red]arm[/red]" in buf.getvalue()


@pytest.mark.parametrize("which", ["slider", "three_robots"])
def test_report_fits_80_columns_without_cutting_anything(which):
    """At 80 columns every line fits and no cell is cut short with an ellipsis (rich
    wraps long cells instead); the values are all still there."""
    from coopsim.fileio.examples import example_file
    from coopsim.planning.planner import plan_task
    if which == "slider":
        plan = slider_plan()
    else:
        plan = plan_task(load_task(example_file("three_robots")))
    console = Console(record=True, width=80, file=io.StringIO())
    print_report(plan, console)
    text = console.export_text()
    lines = text.splitlines()
    assert max(len(line) for line in lines) <= 80
    assert "…" not in text
    wide = report_text(plan)
    for row in plan.report["violations"]:
        assert row["status"] in text
    for r in plan.robots:
        assert r.name in text
    # each phase's row and the violation values are the same at 80 as at 220 columns
    squash = lambda s: "".join(s.split())   # noqa: E731
    for token in ("10cmbeyond", "200%oflimit", "250%oflimit", "-10cm(elbow)"):
        assert (token in squash(wide)) == (token in squash(text))


def _check_output(name, monkeypatch, columns=None):
    import contextlib

    from coopsim.cli.main import main
    from coopsim.fileio.examples import example_file
    if columns is None:
        monkeypatch.delenv("COLUMNS", raising=False)
    else:
        monkeypatch.setenv("COLUMNS", str(columns))
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        rc = main(["check", str(example_file(name))])
    return rc, out.getvalue(), err.getvalue()


def _shipped_examples():
    from coopsim.fileio.examples import example_files
    return [p.stem for p in example_files()]


@pytest.mark.parametrize("name", _shipped_examples())
def test_check_of_shipped_examples_fits_80_columns_when_piped(name, monkeypatch):
    """`coopsim check EXAMPLE | less`: every line of the report (tables, time scaling,
    interference, dynamics, violations) fits 80 columns."""
    rc, out, err = _check_output(name, monkeypatch)
    assert rc in (0, 1), err
    lines = out.splitlines()
    assert len(lines) > 5
    too_long = [ln for ln in lines if len(ln) > 80]
    assert not too_long, too_long
    assert "…" not in out
    assert ("Feasible:" in out) == (rc == 0) and ("Infeasible." in out) == (rc == 1)


def test_check_fits_columns_80(monkeypatch):
    """COLUMNS=80 (an 80-column terminal) gives the same fitting report."""
    rc, out, err = _check_output("paper_example1", monkeypatch, columns=80)
    assert max(len(ln) for ln in out.splitlines()) <= 80, out


def test_wrap_line_hangs_the_continuation():
    from coopsim.cli.report import wrap_line
    line = "  robot1 segment 2: optimal 1.234 s from 0.500 s; bound by " + "x " * 40
    parts = wrap_line(line, 40)
    assert all(len(p) <= 40 for p in parts) and len(parts) > 2
    assert parts[0].startswith("  robot1 ") and all(p.startswith("    ") for p in parts[1:])
    assert " ".join(p.strip() for p in parts) == " ".join(line.split())
    assert wrap_line("short", 80) == ["short"]
