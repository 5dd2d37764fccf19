"""Resampling a plan for controllers (--rate-out): the plan's values at every shared
time, a quintic Hermite in between (checked against a known motion and against its own
finite differences), limits and status bits kept, and the exports written at the new
rate."""

import csv
from pathlib import Path

import numpy as np
import pytest

import coopsim
from coopsim.fileio.task_file import load_task_text
from coopsim.outputs import write_outputs
from coopsim.planning.plan import PHASES
from coopsim.planning.planner import plan_task
from coopsim.planning.resample import Interval, hermite5, resample_plan, resample_times

EXAMPLES = Path(coopsim.__file__).resolve().parent / "examples"


@pytest.fixture(scope="module")
def plan():
    """The paper's Example 1 at 25 samples/s (feasible: limits respected)."""
    text = (EXAMPLES / "paper_example1.yaml").read_text()
    task = load_task_text(text.replace("\nrate: 100", "\nrate: 25"), "ex1.yaml", EXAMPLES)
    p = plan_task(task, interference=False)
    assert p.feasible
    return p


def test_time_grid():
    t = np.linspace(0.0, 1.03, 104)
    g = resample_times(t, 10.0)
    assert np.allclose(g[:-1], np.arange(11) / 10.0) and g[-1] == pytest.approx(1.03)
    g = resample_times(np.linspace(0, 2, 21), 5.0)
    assert len(g) == 11 and g[-1] == 2.0
    with pytest.raises(ValueError, match="positive"):
        resample_times(t, 0.0)
    with pytest.raises(ValueError, match="limit"):
        resample_times(np.array([0.0, 1e6]), 100.0)


def test_quintic_hermite_reproduces_a_quintic_exactly():
    """A polynomial of degree 5 is its own quintic Hermite interpolant."""
    c = np.array([0.3, -1.2, 0.7, 2.0, -0.4, 0.15])
    t = np.linspace(0, 2, 9)
    f = lambda x, d=0: np.polyval(np.polyder(c[::-1], d) if d else c[::-1], x)  # noqa: E731
    tn = np.linspace(0, 2, 97)
    val, vel, acc = hermite5(Interval(t, tn), f(t)[:, None], f(t, 1)[:, None],
                             f(t, 2)[:, None])
    assert np.allclose(val[:, 0], f(tn), atol=1e-12)
    assert np.allclose(vel[:, 0], f(tn, 1), atol=1e-11)
    assert np.allclose(acc[:, 0], f(tn, 2), atol=1e-10)


def test_hermite_error_of_a_sine_shrinks_as_h_to_the_sixth():
    errs = []
    for n in (11, 21, 41):
        t = np.linspace(0, 2 * np.pi, n)
        tn = np.linspace(0, 2 * np.pi, 1001)
        val, _, _ = hermite5(Interval(t, tn), np.sin(t)[:, None], np.cos(t)[:, None],
                             -np.sin(t)[:, None])
        errs.append(np.max(np.abs(val[:, 0] - np.sin(tn))))
    assert errs[0] / errs[1] > 40 and errs[1] / errs[2] > 40      # 2^6 = 64


def test_shared_times_give_the_plans_values(plan):
    rate = 1.0 / float(plan.t[1] - plan.t[0])
    up = resample_plan(plan, 4 * rate)
    assert len(up.t) == 4 * (plan.n_samples - 1) + 1
    shared = slice(0, None, 4)
    assert np.allclose(up.t[shared], plan.t, rtol=0, atol=1e-12)
    for a, b in zip(up.robots, plan.robots):
        for key in ("q", "qd", "qdd", "tau"):
            assert np.allclose(getattr(a, key)[shared], getattr(b, key), rtol=1e-12,
                               atol=1e-12), key
        assert np.array_equal(a.status[shared], b.status)
        assert np.array_equal(a.grasped[shared], b.grasped)
    assert np.array_equal(up.phase[shared], plan.phase)
    assert np.allclose(up.X_RP[shared], plan.X_RP, atol=1e-12)


def test_velocities_and_accelerations_are_derivatives_of_the_positions(plan):
    up = resample_plan(plan, 2000.0)
    dt = up.t[1] - up.t[0]
    for r in up.robots:
        fd = np.gradient(r.q, up.t, axis=0)
        inner = slice(2, -2)
        assert np.allclose(fd[inner], r.qd[inner], atol=50 * dt * np.abs(r.qdd).max() + 1e-9)
        fd2 = np.gradient(r.qd, up.t, axis=0)
        scale = np.abs(r.qdd).max()
        assert np.max(np.abs(fd2[inner] - r.qdd[inner])) < 0.05 * scale + 1e-9


def test_limits_stay_respected_and_follow_the_plan_closely(plan):
    up = resample_plan(plan, 1000.0)
    for r, ro, rp in zip(up.robots, plan.robots, plan.workcell.robots):
        m = rp.model
        assert np.all(r.q >= m.q_min) and np.all(r.q <= m.q_max)
        assert np.all(np.abs(r.qd) <= m.qd_max)
        # between samples, no overshoot beyond the plan's own range of values
        span = ro.q.max(0) - ro.q.min(0)
        assert np.all(r.q.max(0) <= ro.q.max(0) + 1e-3 * span + 1e-12)
        assert np.all(r.q.min(0) >= ro.q.min(0) - 1e-3 * span - 1e-12)
        vmax = np.abs(ro.qd).max(0)
        assert np.all(np.abs(r.qd).max(0) <= vmax * 1.01 + 1e-12)


def test_a_status_bit_is_never_lost(plan):
    import dataclasses
    r = plan.robots[0]
    status = r.status.copy()
    status[7] = 4                 # one flagged sample
    p2 = dataclasses.replace(plan, robots=[dataclasses.replace(r, status=status)]
                             + plan.robots[1:])
    for rate in (10.0, 60.0, 1000.0):
        down = resample_plan(p2, rate)
        hit = down.robots[0].status != 0
        assert hit.any(), rate
        # flagged: exactly the new samples within the steps next to sample 7
        near = (down.t > plan.t[6] + 1e-12) & (down.t < plan.t[8] - 1e-12)
        assert np.array_equal(hit, near), rate


def test_downsampling_keeps_the_endpoints(plan):
    down = resample_plan(plan, 10.0)
    assert down.t[0] == plan.t[0] and down.t[-1] == pytest.approx(plan.t[-1])
    assert np.allclose(np.diff(down.t[:-1]), 0.1)
    for a, b in zip(down.robots, plan.robots):
        assert np.allclose(a.q[0], b.q[0]) and np.allclose(a.q[-1], b.q[-1])


def test_same_rate_returns_the_plan(plan):
    rate = 1.0 / float(plan.t[1] - plan.t[0])
    assert resample_plan(plan, rate) is plan


def test_tool_poses_are_forward_kinematics_of_the_new_joints(plan):
    from coopsim.robots.kinematics import forward_kinematics
    up = resample_plan(plan, 300.0)
    for r, rp in zip(up.robots, plan.workcell.robots):
        assert np.allclose(r.X_BT, forward_kinematics(rp.model, r.q), atol=1e-12)


def test_exports_are_written_at_the_output_rate(plan, tmp_path):
    files = write_outputs(plan, tmp_path, outputs=["csv", "npz", "json", "drives"],
                          rate_out=200.0)
    assert {p.name for p in files} == {"trajectory.csv", "joints.npz", "plan.json",
                                       "drives.csv"}
    n = int(round((plan.t[-1] - plan.t[0]) * 200)) + 1
    rows = list(csv.reader((tmp_path / "trajectory.csv").open()))[1:]
    assert len(rows) == n
    t = np.array([float(r[0]) for r in rows])
    assert np.allclose(np.diff(t), 0.005, atol=2e-6)
    assert {r[1] for r in rows} <= set(PHASES)
    z = np.load(tmp_path / "joints.npz")
    assert len(z["t"]) == n
    up = resample_plan(plan, 200.0)
    assert np.allclose(z["robot1.q"], up.robots[0].q)
    drows = list(csv.reader((tmp_path / "drives.csv").open()))
    assert len(drows) == n + 1
    # plan.json keeps the plan's own samples
    from coopsim.fileio.export import load_plan_json
    assert load_plan_json(tmp_path / "plan.json").n_samples == plan.n_samples


def test_object_orientation_is_slerp_between_samples(plan):
    from scipy.spatial.transform import Rotation
    rate = 1.0 / float(plan.t[1] - plan.t[0])
    up = resample_plan(plan, 2 * rate)
    R0 = Rotation.from_matrix(plan.X_RP[:-1, :3, :3])
    R1 = Rotation.from_matrix(plan.X_RP[1:, :3, :3])
    Rm = Rotation.from_matrix(up.X_RP[1::2, :3, :3])
    step = (R0.inv() * R1).magnitude()
    assert step.max() > 1e-3                         # the object does turn
    assert np.allclose((R0.inv() * Rm).magnitude(), step / 2, atol=1e-9)
    assert np.allclose((Rm.inv() * R1).magnitude(), step / 2, atol=1e-9)
    assert np.allclose(np.linalg.det(up.X_RP[:, :3, :3]), 1.0)


#: Two UR5e with every motion time-scaled at 20 samples/s: the optimal scalings switch
#: their acceleration between samples, where the quintic between the samples overshoots.
BANG_BANG = Path(__file__).resolve().parents[1] / "data" / "two_ur5e_bang_bang.yaml"


def test_an_acceleration_beyond_the_limit_between_samples_is_flagged(tmp_path):
    from coopsim.planning.resample import LIMIT_TOL, limit_excess
    from coopsim.status import Status

    task = load_task_text(BANG_BANG.read_text(), str(BANG_BANG), tmp_path)
    plan = plan_task(task, interference=False)
    for r in plan.robots:      # the plan itself is within its acceleration limits
        assert not np.any(r.status & int(Status.JOINT_ACCEL_LIMIT))
    up = resample_plan(plan, 1000.0)
    worst = 0.0
    for r, rp in zip(up.robots, up.workcell.robots):
        qdd_max = rp.model.qdd_max
        # independent evidence: second differences of the written positions
        dt = np.diff(up.t)
        fd = 2 * (np.diff(r.q, axis=0)[1:] / dt[1:, None] - np.diff(r.q, axis=0)[:-1]
                  / dt[:-1, None]) / (dt[1:, None] + dt[:-1, None])
        ratio = (np.abs(fd) / qdd_max).max(axis=1)
        worst = max(worst, ratio.max())
        over = np.flatnonzero(ratio > 1.0 + LIMIT_TOL + 1e-3) + 1    # sample index
        flagged = (r.status & int(Status.JOINT_ACCEL_LIMIT)) != 0
        # every sample whose finite-difference acceleration is beyond the limit is
        # flagged, or one of its neighbours is
        near = flagged[over] | flagged[over - 1] | flagged[np.minimum(over + 1, len(up.t) - 1)]
        assert near.all(), up.t[over[~near]]
        # and no sample is flagged whose neighbourhood stays within the limit
        fl = np.flatnonzero(flagged)
        fl = fl[(fl > 1) & (fl < len(up.t) - 2)]
        around = np.maximum.reduce([ratio[np.clip(fl - 1 + d, 0, len(ratio) - 1)]
                                    for d in (-2, -1, 0, 1)])
        assert np.all(around > 1.0 + LIMIT_TOL - 1e-3)
    assert worst > 1.2          # the case this guards: an overshoot of a fifth or more
    lines = limit_excess(up)
    assert lines and "acceleration" in lines[0] and "%" in lines[0]
    assert lines[0].startswith("resampled left joint") or lines[0].startswith(
        "resampled right joint")
    import re
    shown = max(float(x) for x in re.findall(r"(\d+)% of its limit", " ".join(lines)))
    assert shown == pytest.approx(100 * worst, abs=1.0)


def test_a_plan_within_its_limits_resampled_within_them_is_not_flagged(plan):
    from coopsim.planning.resample import limit_excess
    up = resample_plan(plan, 1000.0)
    assert limit_excess(up) == []
    for r, ro in zip(up.robots, plan.robots):
        assert not np.any(r.status & ~np.bitwise_or.reduce(ro.status))
