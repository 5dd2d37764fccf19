"""Automatic time scaling (time_scaling: fit | optimal): limits kept (checked from the
sampled joint positions by finite differences and by inverse dynamics on them, not from
the planner's own rates), hand-computed minimum times, optimality, reports, errors."""

import dataclasses
import json
import math
from pathlib import Path

import numpy as np
import pytest

from coopsim.cli.main import main
from coopsim.errors import InfeasibleError, InputError
from coopsim.fileio.export import plan_to_json
from coopsim.fileio.task_file import load_task, load_task_text
from coopsim.planning.planner import plan_task
from coopsim.planning.timescale import PathProblem, fit, optimal
from coopsim.robots import forward_kinematics
from coopsim.fileio.model_file import load_model
from coopsim.trajectory.timemap import TimeMap

from timescale_helpers import fd_peak_ratios, scaled_text

EX = Path(__file__).resolve().parents[2] / "src" / "coopsim" / "examples"
FASTEST = EX / "paper_example1_fastest.yaml"


def _ex1(method="optimal", rate=200, extra="", torque_bound=False):
    """Example 1 timed by ``method``; ``torque_bound``: the drives limited to 70 % of their
    torque and accelerations allowed up to 3000 deg/s^2, so that torques bind."""
    txt = FASTEST.read_text().replace("time_scaling: optimal", f"time_scaling: {method}")
    txt = txt.replace("rate: 100 ", f"rate: {rate} ")
    if torque_bound:
        extra += "torque_fraction: 0.7\n"
    txt = txt.replace("\nphases:\n", f"\n{extra}phases:\n", 1)
    task = load_task_text(txt, "ex1.yaml", EX)
    if torque_bound:
        for k, rp in enumerate(task.workcell.robots):
            task.workcell.robots[k] = dataclasses.replace(rp, model=dataclasses.replace(
                rp.model, qdd_max=np.full(rp.model.n, np.radians(3000.0))))
    return task


@pytest.fixture(scope="module")
def plans():
    out = {}
    for method in ("fit", "optimal"):
        for tb in (False, True):
            task = _ex1(method, torque_bound=tb)
            out[method, tb] = (task, plan_task(task, interference=False))
    return out


# --- solvers on hand-made paths ---------------------------------------------------------

def _one_joint(L, v, a, G=401):
    s = np.linspace(0.0, 1.0, G)
    return PathProblem(s, np.full((G, 1), L), np.zeros((G, 1)), np.array([v]),
                       np.array([a]), np.array([np.inf]), ("r",), ("j",))


@pytest.mark.parametrize("L, v, a", [(1.0, 0.8, 2.0), (0.2, 0.8, 2.0), (3.0, 1.5, 0.7)])
def test_one_joint_line_takes_the_hand_computed_minimum(L, v, a):
    # trapezoidal speed (L > v^2/a): L/v + v/a; triangular: 2 sqrt(L/a)
    hand = L / v + v / a if L > v * v / a else 2.0 * math.sqrt(L / a)
    p = _one_joint(L, v, a)
    assert optimal(p, (1, 1, 1)).duration == pytest.approx(hand, rel=5e-3)
    # the paper's S(t) is the same trapezoid: the fit finds it (ramps at the accel limit)
    f = fit(p, (1, 1, 1))
    assert f.duration == pytest.approx(hand, rel=5e-3)
    assert f.duration >= hand * (1 - 1e-9)


def test_torque_limit_through_the_inertia_acts_like_an_acceleration_limit():
    # tau = I qdd on a straight joint line: the torque limit T is the acceleration limit T/I
    G, L, v, I, T = 401, 1.0, 0.8, 0.5, 1.0
    s = np.linspace(0.0, 1.0, G)
    col = np.full((G, 1), L)
    z = np.zeros((G, 1))
    p = PathProblem(s, col, z, np.array([v]), np.array([np.inf]), np.array([T]), ("r",),
                    ("j",), tau_a=I * col, tau_b=z, tau_c=z, tau_v=z)
    a = T / I
    assert optimal(p, (1, 1, 1)).duration == pytest.approx(L / v + v / a, rel=5e-3)
    assert fit(p, (1, 1, 1)).duration == pytest.approx(L / v + v / a, rel=5e-3)


def test_static_torque_over_the_limit_is_infeasible():
    G = 11
    s = np.linspace(0.0, 1.0, G)
    one = np.ones((G, 1))
    p = PathProblem(s, one, 0 * one, np.array([1.0]), np.array([1.0]), np.array([2.0]),
                    ("r",), ("j",), tau_a=one, tau_b=0 * one, tau_c=2.5 * one, tau_v=0 * one)
    for solver in (fit, optimal):
        with pytest.raises(InfeasibleError, match="r j: holding the path still"):
            solver(p)


def test_timemap_integrates_its_speeds():
    s = np.linspace(0.0, 2.0, 51)
    sd = np.sqrt(np.maximum(0.0, 1.0 - (s - 1.0) ** 2)) + np.where((s > 0) & (s < 2), 0.1, 0)
    tm = TimeMap(s, sd)
    t = np.linspace(0.0, tm.duration, 20001)
    u, ud, udd = tm.evaluate(t)
    assert u[0] == 0.0 and u[-1] == 2.0
    np.testing.assert_allclose(np.gradient(u, t)[1:-1], ud[1:-1], atol=2e-3)
    np.testing.assert_allclose(tm.time_at(s), tm.t, atol=1e-12)
    with pytest.raises(InputError, match="never crossed"):
        TimeMap([0.0, 1.0, 2.0], [0.0, 0.0, 1.0])


# --- planner: hand-computed minimum on a real arm -----------------------------------------

def _puma_roll_task(method, v, a, angle=90.0):
    """One PUMA holding the object at its tool frame; the object turns ``angle`` about the
    tool axis: only wrist_3 moves, linearly in the path parameter."""
    m = load_model("puma560")
    q = np.radians([10.0, -30.0, 40.0, 20.0, 50.0, 0.0])
    X = forward_kinematics(m, q[None])[0]
    rows = "\n".join(f"        - [{', '.join(f'{x:.15g}' for x in r)}]" for r in X[:3])
    z = ", ".join(f"{x:.15g}" for x in X[:3, 2])
    txt = f"""
units: {{length: m, angle: deg, mass: kg}}
rate: 1000
workcell:
  robots:
    - name: p
      model: puma560
      base: identity
      grasp: identity
      home: [{', '.join(f'{x:.15g}' for x in np.degrees(q))}]
  object:
    shape: box
    size: [0.05, 0.05, 0.05]
    mass: 0.1
    pose:
{rows}
phases:
  - cooperation:
      rotation: axis
      time_scaling: {method}
      vias:
        - rotate: {{axis: [{z}], angle: {angle}}}
"""
    task = load_task_text(txt, "roll.yaml")
    rp = task.workcell.robots[0]
    inf = np.full(6, np.inf)
    task.workcell.robots[0] = dataclasses.replace(rp, model=dataclasses.replace(
        rp.model, qd_max=np.r_[inf[:5], v], qdd_max=np.r_[inf[:5], a], tau_max=inf))
    return task


@pytest.mark.parametrize("method", ["fit", "optimal"])
def test_single_segment_limited_by_one_joint_takes_the_hand_minimum(method):
    v, a = np.radians(120.0), np.radians(300.0)
    L = np.radians(90.0)
    hand = L / v + v / a                       # trapezoid: L > v^2 / a
    plan = plan_task(_puma_roll_task(method, v, a), interference=False, dynamics=False)
    (e,) = plan.time_scaling
    assert e["duration"] == pytest.approx(hand, rel=5e-3)
    assert {b["joint"] for b in e["binding"]} == {"wrist_3"}
    r = plan.robots[0]
    assert np.ptp(r.q[:, :5], axis=0).max() < 1e-9           # only wrist_3 moved
    assert np.ptp(r.q[:, 5]) == pytest.approx(L, abs=1e-9)
    dt = plan.t[1] - plan.t[0]
    qd = np.gradient(r.q[:, 5], dt)
    assert np.abs(qd).max() <= v and np.abs(qd).max() > 0.99 * v


# --- limits kept, checked independently ----------------------------------------------------

@pytest.mark.parametrize("method", ["fit", "optimal"])
@pytest.mark.parametrize("torque_bound", [False, True])
def test_timed_plans_never_exceed_a_limit(plans, method, torque_bound):
    task, plan = plans[method, torque_bound]
    r = fd_peak_ratios(plan, task.scaling_speed_fraction, task.torque_fraction)
    assert np.all(r <= 1.0), r
    assert plan.feasible, plan.report["violations"]
    assert r[:, 0].max() > 0.98                 # speeds do bind somewhere
    if torque_bound:
        assert r[:, 2].max() > 0.98             # and here torques do too
    # the plan's own arrays agree
    for rt, rp in zip(plan.robots, plan.workcell.robots):
        m = rp.model
        assert np.all(np.abs(rt.qd) <= m.qd_max * (1 + 1e-12))
        assert np.all(np.abs(rt.qdd) <= m.qdd_max * (1 + 1e-12))
        assert np.all(np.abs(rt.tau) <= m.tau_max * task.torque_fraction)


@pytest.mark.parametrize("torque_bound", [False, True])
def test_optimal_is_never_longer_than_fit(plans, torque_bound):
    _, pf = plans["fit", torque_bound]
    _, po = plans["optimal", torque_bound]
    assert len(pf.time_scaling) == len(po.time_scaling)
    for ef, eo in zip(pf.time_scaling, po.time_scaling):
        assert (ef["motion"], ef["robots"]) == (eo["motion"], eo["robots"])
        assert eo["duration"] <= ef["duration"] * (1 + 1e-6)
    assert po.t[-1] <= pf.t[-1]


@pytest.mark.parametrize("example", ["paper_example2", "three_robots"])
def test_other_examples_timed_keep_limits_and_optimal_is_faster(example):
    txt = (EX / f"{example}.yaml").read_text()
    res = {}
    for method in ("fit", "optimal"):
        task = load_task_text(scaled_text(txt, method), f"{example}.yaml", EX)
        plan = plan_task(task, interference=False)
        assert np.all(fd_peak_ratios(plan) <= 1.0)
        assert plan.feasible
        res[method] = plan
    assert res["optimal"].t[-1] <= res["fit"].t[-1]
    assert res["fit"].t[-1] < plan_task(load_task(EX / f"{example}.yaml"),
                                        interference=False, dynamics=False).t[-1]


def _sample_ratios(plan, e):
    """Per sample of motion ``e``: the tightest (ratio, robot, joint, kind) of its robots,
    from the plan's sampled speeds, accelerations and torques."""
    t0, D = e["t_start"], e["duration"]
    sel = (plan.t >= t0) & (plan.t <= t0 + D)
    best = np.zeros(sel.sum())
    which = np.zeros(sel.sum(), int)
    col = 0
    for rt, rp in zip(plan.robots, plan.workcell.robots):
        if rp.name not in e["robots"]:
            continue
        m = rp.model
        for k, (val, lim) in enumerate(((rt.qd, m.qd_max), (rt.qdd, m.qdd_max),
                                        (rt.tau, m.tau_max))):
            r = np.abs(val[sel]) / lim
            j = r.argmax(axis=1)
            rv = r.max(axis=1)
            upd = rv > best
            best = np.where(upd, rv, best)
            which = np.where(upd, col + k * 100 + j, which)
        col += 1000
    return plan.t[sel], best, which


@pytest.mark.parametrize("torque_bound", [False, True])
def test_optimal_keeps_some_constraint_at_its_limit(plans, torque_bound):
    _, plan = plans["optimal", torque_bound]
    dt = plan.t[1] - plan.t[0]
    n_all = n_near = 0
    for e in plan.time_scaling:
        t, best, which = _sample_ratios(plan, e)
        # switching points: where the tightest constraint changes, and the ends; "near" is
        # within 5 samples or 3 % of the motion's duration
        sw = np.concatenate([[t[0]], t[1:][np.diff(which) != 0], [t[-1]]])
        near = np.abs(t[:, None] - sw[None, :]).min(axis=1) <= max(5 * dt, 0.03 * e["duration"])
        assert np.all(best[~near] >= 0.98), (e["motion"], best[~near].min())
        n_all += len(t)
        n_near += int(near.sum())
    assert n_near < 0.25 * n_all          # the check covers most of the plan


# --- report, files -------------------------------------------------------------------------

def test_report_names_the_binding_constraints(plans, tmp_path):
    _, plan = plans["optimal", False]
    coop = [e for e in plan.time_scaling if e["motion"] == "cooperation path"]
    assert [e["name"] for e in coop] == ["lifted", "turned"]
    for e in plan.time_scaling:
        assert e["binding"] and e["dominant"]["kind"] in ("speed", "acceleration", "torque")
        for b in e["binding"]:
            assert b["robot"] in e["robots"]
            assert e["t_start"] - 1e-9 <= b["t"][0] <= b["t"][1] <= e["t_start"] + e["duration"] + 1e-9
            assert 0.0 <= b["s"][0] <= b["s"][1] <= 1.0 + 1e-12
    d = json.loads(plan_to_json(plan))
    assert d["report"]["time_scaling"][0]["method"] == "optimal"
    j = d["workcell"]["robots"][0]["joints"][1]
    assert j["qd_max"] == pytest.approx(np.radians(60)) and j["tau_max"] == pytest.approx(13.1)
    assert j["qdd_max"] == pytest.approx(np.radians(180))


def test_cli_prints_and_plots_the_binding_constraints(tmp_path, capsys):
    from coopsim.viz.plots import plot_joints
    rc = main(["run", str(FASTEST), "-o", str(tmp_path / "out"), "--no-view",
               "--no-interference"])
    out = " ".join(capsys.readouterr().out.split())   # piped: lines wrap at 80 columns
    assert rc == 0
    assert "Time scaling" in out and "cooperation path segment 1 (turned): optimal" in out
    assert "bound by robot1" in out
    assert (tmp_path / "out" / "joints.png").stat().st_size > 0
    fig = plot_joints(plan_task(load_task(FASTEST), interference=False), tmp_path / "j.png")
    gids = {a.get_gid() for ax in fig.axes for a in ax.get_children() if a.get_gid()}
    assert any(g.startswith("binding:robot1:") for g in gids)


def test_fastest_example_is_faster_than_the_hand_timed_one():
    hand = plan_task(load_task(EX / "paper_example1.yaml"), interference=False, dynamics=False)
    fast = plan_task(load_task(FASTEST), interference=False)
    assert fast.feasible and fast.t[-1] < 0.6 * hand.t[-1]


# --- input errors and infeasible paths --------------------------------------------------------

def _edit(old, new):
    txt = FASTEST.read_text()
    assert old in txt
    return txt.replace(old, new)


@pytest.mark.parametrize("old, new, field", [
    ("          translate: [0, 14, 17]\n",
     "          translate: [0, 14, 17]\n          duration: 3.0\n",
     r"phases\[2\]\.cooperation\.vias\[0\]\.duration: duration and time_scaling both time "
     r"this segment \(phases\[2\]\.cooperation\.vias\[0\]\.duration and "
     r"phases\[2\]\.cooperation\.time_scaling\)"),
    ("- home: {time_scaling: optimal}", "- home: {time_scaling: optimal, duration: 2}",
     r"phases\[0\]\.home\.duration: duration and time_scaling both time this motion"),
    ("approach_time_scaling: optimal", "approach_time_scaling: optimal\n      "
     "approach_duration: 2", r"phases\[1\]\.single\.approach_duration: approach_duration "
     r"and approach_time_scaling"),
    ("- return: {time_scaling: optimal}", "- return: {time_scaling: fastest}",
     r"phases\[5\]\.return\.time_scaling: time_scaling must be one of fit, optimal"),
])
def test_timing_and_time_scaling_together_is_one_line_error(old, new, field):
    with pytest.raises(InputError, match=r"^ex1\.yaml:\d+: " + field) as exc:
        load_task_text(_edit(old, new), "ex1.yaml", EX)
    assert "\n" not in str(exc.value)


def test_unreachable_path_exits_1_with_the_reason(tmp_path, capsys):
    f = tmp_path / "far.yaml"
    f.write_text(_edit("translate: [0, 14, 17]", "translate: [0, 14, 60]"))
    rc = main(["check", str(f), "-q"])
    err = capsys.readouterr().err
    assert rc == 1
    assert "coopsim: infeasible: robot" in err and "out of reach" in err
    assert "segment 0, 'lifted'" in err


def test_heavy_object_exits_1_with_the_static_torque():
    task = load_task_text(_edit("mass: 0.5 ", "mass: 6.0 "), "ex1.yaml", EX)
    with pytest.raises(InfeasibleError, match="holding the path still .* N m torque limit"):
        plan_task(task, interference=False)


def test_singular_path_is_infeasible():
    # the roll task with the arm stretched into the wrist singularity (q5 = 0)
    task = _puma_roll_task("optimal", 1.0, 1.0)
    rp = task.workcell.robots[0]
    q = np.radians([10.0, -30.0, 40.0, 20.0, 0.0, 0.0])
    X = forward_kinematics(rp.model, q[None])[0]
    task.workcell.object = dataclasses.replace(task.workcell.object, X_RP0=X)
    task.workcell.robots[0] = dataclasses.replace(rp, q_home=q, q_start=q)
    with pytest.raises(InfeasibleError, match="singularity"):
        plan_task(task, interference=False)


def test_models_without_limits_name_the_time_scaling_field(tmp_path):
    import re
    m = (Path(load_model("rhino_xr3").source)).read_text()
    m = re.sub(r"\n\s*max_(speed|accel):[^\n]*", "", m)
    m = re.sub(r",\s*motor_torque: 0\.025\}[^\n]*", "}", m)
    (tmp_path / "arm.yaml").write_text(m)
    assert np.all(np.isinf(load_model(tmp_path / "arm.yaml").tau_max))
    f = tmp_path / "t.yaml"
    f.write_text(FASTEST.read_text().replace("model: rhino_xr3", "model: arm.yaml"))
    # refused when loaded: the time scaling needs every joint's acceleration limit
    with pytest.raises(InputError, match=r"t\.yaml:\d+: phases\[0\]\.home\.time_scaling: "
                                         r"time_scaling needs an acceleration limit for every "
                                         r"joint, and robot 'robot1'"):
        load_task(f)
    # the solvers themselves name the field when nothing bounds a path
    p = _one_joint(1.0, np.inf, np.inf)
    for solver in (fit, optimal):
        with pytest.raises(InputError, match=r"^time_scaling: no finite speed, acceleration "
                                             r"or torque limit"):
            solver(p)


def test_leader_follower_path_is_timed_too():
    # the lift only: a translation moves the object the same in either frame
    lift = "        - name: turned\n          rotate: {axis: [1, 0, 0], angle: 90}\n"
    plans = []
    for extra in ("leader: robot1\n", ""):
        txt = FASTEST.read_text().replace(lift, "").replace("\nphases:\n",
                                                            f"\n{extra}phases:\n", 1)
        plans.append(plan_task(load_task_text(txt, "ex1.yaml", EX), interference=False))
    lead, obj = plans
    assert lead.feasible and np.all(fd_peak_ratios(lead) <= 1.0)
    assert lead.t[-1] == pytest.approx(obj.t[-1], abs=0.02)
    np.testing.assert_allclose(lead.X_RP[-1], obj.X_RP[-1], atol=1e-9)
