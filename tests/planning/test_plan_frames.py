"""Plan.joint_frames: the joint frames of a block of samples equal FK of q in R."""

from pathlib import Path

import numpy as np
import pytest

import coopsim
from coopsim.pipeline import plan_task
from coopsim.planning.plan import joint_frames_in_reference
from coopsim.robots.kinematics import joint_frames
from coopsim.spatial import SAMPLE_BLOCK
from coopsim.status import Status


def test_joint_frames_block_equals_fk_of_q_in_the_reference_frame():
    task = coopsim.load_task(Path(coopsim.__file__).parent / "examples" / "paper_example1.yaml")
    plan = plan_task(task, interference=False, dynamics=False, report=False)
    lo, hi = 7, 31
    for i, rob in enumerate(plan.workcell.robots):
        got = plan.joint_frames(i, lo, hi)
        q = plan.robots[i].q[lo:hi]
        want = rob.X_RB @ joint_frames(rob.model, q)
        assert got.shape == (hi - lo, rob.model.n + 1, 4, 4)
        np.testing.assert_allclose(got, want, atol=1e-12)
    assert plan.joint_frames(0).shape[0] == plan.n_samples


def _example1(rate=None):
    import dataclasses
    task = coopsim.load_task(Path(coopsim.__file__).parent / "examples" / "paper_example1.yaml")
    return task if rate is None else dataclasses.replace(task, rate=rate)


def test_frames_are_not_stored_and_the_property_computes_them():
    plan = plan_task(_example1(), interference=False, dynamics=False, report=False)
    for i, (r, rob) in enumerate(zip(plan.robots, plan.workcell.robots)):
        # nothing of shape (N, n+1, 4, 4) is kept in the trajectory
        assert not any(getattr(v, "ndim", 0) == 4 for v in vars(r).values())
        want = rob.X_RB @ joint_frames(rob.model, r.q)
        np.testing.assert_allclose(r.frames, want, atol=1e-12)
        idx = np.array([0, 3, 3, plan.n_samples - 1])
        np.testing.assert_allclose(plan.joint_frames_at(i, idx), want[idx], atol=1e-12)


@pytest.mark.parametrize("native", ["1", "0"])
def test_frames_in_blocks_equal_one_batch_across_block_edges(native, monkeypatch):
    """More samples than a block: the blocks of joint_frames_in_reference join up
    (compiled kernel and numpy twin alike), against X_RB @ FK of one batch."""
    monkeypatch.setenv("COOPSIM_NATIVE", native)
    plan = plan_task(_example1(), interference=False, dynamics=False, report=False)
    rob = plan.workcell.robots[1]
    rng = np.random.default_rng(5)
    q = rng.uniform(-2, 2, (SAMPLE_BLOCK * 2 + 17, rob.model.n))
    got = joint_frames_in_reference(rob, q)
    want = rob.X_RB @ joint_frames(rob.model, q)
    np.testing.assert_allclose(got, want, atol=1e-12)
    # and into a given array
    out = np.full_like(got, np.nan)
    joint_frames_in_reference(rob, q, out=out)
    np.testing.assert_array_equal(out, got)


def test_set_status_keeps_no_value_array_for_a_bit_never_set():
    plan = plan_task(_example1(), interference=False, dynamics=False, report=False)
    r = plan.robots[0]
    before = dict(r.values)
    plan.set_status(0, Status.TORQUE_LIMIT, np.zeros(plan.n_samples, bool),
                    np.ones(plan.n_samples))
    assert r.values.keys() == before.keys() and Status.TORQUE_LIMIT not in r.values
    mask = np.zeros(plan.n_samples, bool)
    mask[5] = True
    plan.set_status(0, Status.TORQUE_LIMIT, mask, np.full(plan.n_samples, 2.0))
    v = r.values[Status.TORQUE_LIMIT]
    assert v[5] == 2.0 and np.isnan(np.delete(v, 5)).all()
    assert r.status[5] & Status.TORQUE_LIMIT


def test_kinematic_status_in_blocks_equals_whole_plan_formulas():
    """set_kinematic_status works in blocks of samples: a jump, a speed and an
    acceleration excess placed on block edges are found, with the values of the
    whole-array formulas (written out here independently)."""
    from coopsim.planning.assemble import plan_from_joint_motion
    from coopsim.planning.planner import JUMP_TOL, set_kinematic_status

    wc = _example1().workcell
    m = wc.robots[0].model
    N = 2 * SAMPLE_BLOCK + 50
    t = np.arange(N) * 1e-3
    s = 0.5 - 0.5 * np.cos(np.pi * t / t[-1])
    q = np.outer(s, np.full(m.n, 0.3)) + wc.robots[0].q_home
    q1 = q.copy()
    q1[SAMPLE_BLOCK:, 1] += 0.01                       # a jump just at a block's start
    q1[2 * SAMPLE_BLOCK - 1:, 2] += 0.02               # and one at the last sample of one
    plan = plan_from_joint_motion(wc, t, [q1, q])
    r = plan.robots[0]
    r.qd = r.qd.copy()
    r.qd[SAMPLE_BLOCK - 1] = 0.0                       # leaves a gap the rates do not explain
    set_kinematic_status(plan, 0, np.zeros(N, bool), np.zeros(N), 0.0)
    # the whole-array formulas
    dt = np.diff(t)[:, None]
    gap = np.abs(np.diff(r.q, axis=0) - dt * (r.qd[1:] + r.qd[:-1]) / 2)
    A, V = np.asarray(m.qdd_max, float), np.asarray(m.qd_max, float)
    slack = np.minimum(A * dt ** 2 / 4, 2 * V * dt)
    tol = JUMP_TOL + np.where(np.isfinite(A) & np.isfinite(slack), 1.02 * slack, 0.0)
    bad = np.concatenate([[False], (gap > tol).any(axis=1)])
    jump = np.concatenate([[0.0], gap.max(axis=1)])
    got = (r.status & Status.DISCONTINUITY) != 0
    np.testing.assert_array_equal(got, bad)
    assert got[SAMPLE_BLOCK] and got[2 * SAMPLE_BLOCK - 1]
    np.testing.assert_allclose(r.values[Status.DISCONTINUITY][bad], jump[bad], rtol=1e-15)
    acc = np.abs(r.qdd).copy()
    acc[1:] = np.maximum(acc[1:], np.abs(np.diff(r.qd, axis=0)) / dt)
    acc = (acc / A).max(axis=1)
    flagged = acc > 1.0 + 1e-6
    assert flagged.any()
    np.testing.assert_array_equal((r.status & Status.JOINT_ACCEL_LIMIT) != 0, flagged)
    np.testing.assert_allclose(r.values[Status.JOINT_ACCEL_LIMIT][flagged], acc[flagged])


def test_joint_frames_view_slices_like_the_array():
    plan = plan_task(_example1(), interference=False, dynamics=False, report=False)
    v = plan.joint_frames_view(1)
    full = plan.robots[1].frames
    assert v.shape == full.shape and len(v) == len(full)
    np.testing.assert_array_equal(v[3:40], full[3:40])
    np.testing.assert_array_equal(v[-5:], full[-5:])
    np.testing.assert_array_equal(v[7], full[7])
    np.testing.assert_array_equal(v[[1, 9]], full[[1, 9]])
    np.testing.assert_array_equal(v[2:6, -1], full[2:6, -1])
    np.testing.assert_array_equal(np.asarray(v), full)
