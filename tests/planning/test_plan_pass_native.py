"""The passes over a plan's samples compiled in ``_native/plan_pass.c`` against their
numpy twins: the kinematic checks and the report's per-phase summaries bit for bit (NaN
and ties included), the pose errors and the constraint residuals to round-off, and each
against values known independently."""

import dataclasses
import os
from pathlib import Path

import numpy as np
import pytest

import coopsim
from coopsim import _native
from coopsim.pipeline import plan_task
from coopsim.planning.plan import PHASE_CODE, kinematic_checks
from coopsim.planning.report import (build_report, phase_summaries, phase_summary,
                                     worst_constraint_residuals)
from coopsim.spatial import SAMPLE_BLOCK, pose_errors, pose_errors_into, transforms_from
from coopsim.spatial import matrices_from_axis_angle
from coopsim.status import Status


@pytest.fixture
def need_native():
    lib = _native._load()[0]
    if lib is None or not hasattr(lib, "coopsim_kin_checks"):
        if os.environ.get("CI"):
            pytest.fail("compiled plan-pass kernels missing under CI: " + _native.status())
        pytest.skip("compiled kernels not built: " + _native.status())


def _example1(rate=None):
    task = coopsim.load_task(Path(coopsim.__file__).parent / "examples" / "paper_example1.yaml")
    return task if rate is None else dataclasses.replace(task, rate=rate)


def _both(monkeypatch, fn):
    """``fn()`` with the compiled kernels (when built), then with the numpy twins; the
    compiled ones are on again afterwards (whatever the environment said before)."""
    monkeypatch.setenv("COOPSIM_NATIVE", "1")
    got = fn()
    monkeypatch.setenv("COOPSIM_NATIVE", "0")
    want = fn()
    monkeypatch.setenv("COOPSIM_NATIVE", "1")
    return got, want


def _joint_data(N=2 * SAMPLE_BLOCK + 37, n=5, seed=3):
    rng = np.random.default_rng(seed)
    t = np.arange(N) * 1e-3
    q = np.cumsum(rng.normal(0, 1e-3, (N, n)), axis=0)
    qd = rng.normal(0, 1.0, (N, n))
    qdd = rng.normal(0, 10.0, (N, n))
    if N > SAMPLE_BLOCK:
        q[SAMPLE_BLOCK, 1] += 0.5                 # a jump at a block's first sample
        q[123, 2] = np.nan                        # NaN: numpy's maxima propagate it
        qd[SAMPLE_BLOCK - 1, 3] = np.nan
        qdd[77, 0] = np.nan
    lim = dict(q_min=np.full(n, -0.02), q_max=np.array([0.02, 0.03, np.inf, 0.02, 0.05]),
               qd_max=np.array([2.0, np.inf, 1.5, 3.0, 2.5]),
               qdd_max=np.array([20.0, 30.0, np.inf, 25.0, 40.0]))
    return t, q, qd, qdd, lim


def test_kinematic_checks_compiled_equal_numpy_bit_for_bit(need_native, monkeypatch):
    t, q, qd, qdd, lim = _joint_data()
    got, want = _both(monkeypatch, lambda: kinematic_checks(t, q, qd, qdd, jump_tol=1e-3,
                                                            **lim))
    for g, w in zip(got, want):
        assert g.dtype == w.dtype
        np.testing.assert_array_equal(g, w)           # NaN where NaN, the same bits
    assert np.isnan(got[0][123]) and np.isnan(got[1][SAMPLE_BLOCK - 1])
    assert got[4][SAMPLE_BLOCK] and got[4].sum() > 1 and not got[4][0] and got[3][0] == 0


@pytest.mark.parametrize("native", ["1", "0"])
def test_kinematic_checks_equal_the_whole_array_formulas(native, monkeypatch):
    monkeypatch.setenv("COOPSIM_NATIVE", native)
    t, q, qd, qdd, lim = _joint_data()
    excess, ratio, acc, jump, bad = kinematic_checks(t, q, qd, qdd, jump_tol=1e-3, **lim)
    A, V = lim["qdd_max"], lim["qd_max"]
    np.testing.assert_array_equal(excess, np.maximum(lim["q_min"] - q, q - lim["q_max"]).max(1))
    np.testing.assert_array_equal(ratio, (np.abs(qd) / V).max(1))
    dt = np.diff(t)[:, None]
    a = np.abs(qdd)
    a[1:] = np.maximum(a[1:], np.abs(np.diff(qd, axis=0)) / dt)
    np.testing.assert_array_equal(acc, (a / A).max(1))
    gap = np.abs(np.diff(q, axis=0) - dt * (qd[1:] + qd[:-1]) / 2)
    slack = np.minimum(A * dt ** 2 / 4, 2 * V * dt)
    tol = 1e-3 + np.where(np.isfinite(A) & np.isfinite(slack), 1.02 * slack, 0.0)
    np.testing.assert_array_equal(jump, np.concatenate([[0.0], gap.max(1)]))
    np.testing.assert_array_equal(bad, np.concatenate([[False], (gap > tol).any(1)]))


def test_kinematic_checks_of_one_sample(monkeypatch):
    t, q, qd, qdd, lim = _joint_data(N=1)
    got, want = _both(monkeypatch, lambda: kinematic_checks(t, q, qd, qdd, jump_tol=1e-3,
                                                            **lim))
    for g, w in zip(got, want):
        np.testing.assert_array_equal(g, w)
    np.testing.assert_array_equal(got[2], (np.abs(qdd) / lim["qdd_max"]).max(1))


def test_pose_errors_compiled_to_round_off_and_known_values(need_native, monkeypatch):
    rng = np.random.default_rng(5)
    B = 300
    X = transforms_from(matrices_from_axis_angle(rng.normal(size=(B, 3))),
                        rng.normal(size=(B, 3)))
    # targets: a known rotation about each pose's own z and a known offset
    ang = np.linspace(0.0, 3.0, B)
    dz = np.stack([np.zeros(B), np.zeros(B), ang], 1)
    Y = X @ transforms_from(matrices_from_axis_angle(dz), np.zeros((B, 3)))
    Y[:, :3, 3] += np.array([3e-3, 4e-3, 0.0])
    Y[7] = X[7]                                          # exactly met
    Y[9, 0, 0] = np.nan
    pos, rot = np.empty(B), np.empty(B)
    pos_n, rot_n = pose_errors(X, Y)
    pose_errors_into(X, Y, pos, rot)
    np.testing.assert_allclose(pos, pos_n, rtol=0, atol=1e-15)
    np.testing.assert_allclose(rot, rot_n, rtol=0, atol=1e-15)
    assert np.isnan(rot[9]) and np.isnan(rot_n[9])
    keep = (np.arange(B) != 7) & (np.arange(B) != 9)
    np.testing.assert_allclose(pos[keep], 5e-3, rtol=1e-12)
    np.testing.assert_allclose(rot[keep], ang[keep], atol=1e-12)
    assert pos[7] == 0.0 and rot[7] == 0.0
    monkeypatch.setenv("COOPSIM_NATIVE", "0")
    pose_errors_into(X, Y, pos, rot)
    np.testing.assert_array_equal(pos, pos_n)
    np.testing.assert_array_equal(rot, rot_n)


@pytest.mark.parametrize("B", [1, 3, 7, 8, 64])
def test_compiled_pose_errors_do_not_depend_on_the_block_or_the_layout(need_native,
                                                                       monkeypatch, B):
    """Each sample's compiled pose errors are the same bits whether the poses come in one
    array or in blocks of B (the last samples of a block padded to the vector loop's
    length, not left to a scalar atan2 that can differ in the last bit), and whether the
    outputs are contiguous or strided (computed compiled, then copied)."""
    monkeypatch.setenv(_native.ENV_SWITCH, "1")
    rng = np.random.default_rng(8)
    N = 203
    X = transforms_from(matrices_from_axis_angle(rng.normal(size=(N, 3))),
                        rng.normal(size=(N, 3)))
    Y = transforms_from(matrices_from_axis_angle(rng.normal(size=(N, 3))),
                        rng.normal(size=(N, 3)))
    pos, rot = np.empty(N), np.empty(N)
    pose_errors_into(X, Y, pos, rot)
    pb, rb = np.empty(N), np.empty(N)
    for lo in range(0, N, B):
        pose_errors_into(X[lo:lo + B], Y[lo:lo + B], pb[lo:lo + B], rb[lo:lo + B])
    np.testing.assert_array_equal(pb, pos)
    np.testing.assert_array_equal(rb, rot)
    ps, rs = np.zeros(2 * N)[::2], np.zeros((N, 3))[:, 1]
    pose_errors_into(X, Y, ps, rs)
    np.testing.assert_array_equal(ps, pos)
    np.testing.assert_array_equal(rs, rot)
    _, rot_n = pose_errors(X, Y)
    assert not np.array_equal(rot, rot_n)      # the compiled values, not numpy's


def _plan_with_edge_cases():
    plan = plan_task(_example1(500.0), interference=False, dynamics=False, report=False)
    r = plan.robots[0]
    k_coop = int(np.flatnonzero(plan.phase == PHASE_CODE["cooperation"])[10])
    k_home = int(np.flatnonzero(plan.phase == PHASE_CODE["home"])[3])
    r.q = r.q.copy()
    r.q[k_coop, 2] = np.nan                        # NaN margin: the first NaN wins
    r.qd = r.qd.copy()
    r.qd[k_home + 1:k_home + 3, :] = 7.0           # ties: the first of equal values
    r.pos_error = r.pos_error.copy()
    r.pos_error[k_home + 5] = np.nan
    r.twist_residual = r.twist_residual.copy()
    r.twist_residual[k_coop + 4] = np.nan
    r.status[k_coop + 2] |= int(Status.JOINT_LIMIT)
    return plan, k_coop, k_home


def test_phase_summaries_compiled_equal_numpy(need_native, monkeypatch):
    plan, k_coop, k_home = _plan_with_edge_cases()
    for i in range(len(plan.robots)):
        got, want = _both(monkeypatch, lambda: phase_summaries(plan, i))
        assert list(got) == list(want)
        for name in want:
            assert list(got[name]) == list(want[name])
            for k, v in want[name].items():
                g = got[name][k]
                assert type(g) is type(v), (name, k)
                assert g == v or (np.isnan(g) and np.isnan(v)), (i, name, k, g, v)
    s = phase_summaries(plan, 0)
    t = plan.t
    assert np.isnan(s["cooperation"]["min_limit_margin"])
    assert s["cooperation"]["min_limit_margin_time"] == t[k_coop]
    assert s["cooperation"]["min_limit_margin_joint"] == 2
    assert s["home"]["peak_speed"] == 7.0 and s["home"]["peak_speed_time"] == t[k_home + 1]
    assert np.isnan(s["home"]["max_pos_error"])
    assert np.isnan(s["cooperation"]["max_twist_residual"])
    assert s["cooperation"]["status_bits"] & int(Status.JOINT_LIMIT)
    assert not s["home"]["status_bits"] & int(Status.JOINT_LIMIT)


def test_phase_summaries_are_phase_summary_per_phase_of_a_real_plan():
    plan = plan_task(_example1(), interference=False, dynamics=False, report=False)
    for i in range(len(plan.robots)):
        got = phase_summaries(plan, i)
        codes = np.unique(plan.phase)
        assert list(got) == [coopsim.planning.plan.PHASES[c] for c in codes]
        for c in codes:
            want = phase_summary(plan, i, plan.phase == c)
            assert got[coopsim.planning.plan.PHASES[c]] == want


def test_phase_summaries_with_a_code_outside_the_phases_runs_the_twin(need_native,
                                                                     monkeypatch):
    monkeypatch.setenv("COOPSIM_NATIVE", "1")
    plan = plan_task(_example1(), interference=False, dynamics=False, report=False)
    plan.phase = plan.phase.copy()
    plan.phase[:5] = -1          # as numpy indexes it: PHASES[-1], "return"
    got = phase_summaries(plan, 0)
    assert got["return"] == phase_summary(plan, 0, plan.phase == plan.phase[-1])


def test_worst_constraint_residuals_known_offset(need_native, monkeypatch):
    plan = plan_task(_example1(), interference=False, dynamics=False, report=False)
    for i, r in enumerate(plan.robots):
        got, want = _both(monkeypatch, lambda: worst_constraint_residuals(plan, i))
        assert abs(got[0] - want[0]) <= 1e-15 and abs(got[1] - want[1]) <= 1e-15
        assert got[0] < 1e-9 and got[1] < 1e-9
    r = plan.robots[1]
    k = int(np.flatnonzero(r.grasped)[len(np.flatnonzero(r.grasped)) // 2])
    r.X_BT = r.X_BT.copy()
    r.X_BT[k, :3, 3] += np.array([0.0, 2e-3, 0.0])
    r.X_BT[k, :3, :3] = r.X_BT[k, :3, :3] @ matrices_from_axis_angle(np.array([0.01, 0, 0]))
    got, want = _both(monkeypatch, lambda: worst_constraint_residuals(plan, 1))
    assert got[0] == pytest.approx(2e-3, rel=1e-6) and got[1] == pytest.approx(0.01, rel=1e-9)
    assert got == pytest.approx(want, rel=1e-12)
    r.grasped = np.zeros_like(r.grasped)
    assert worst_constraint_residuals(plan, 1) is None


def test_report_compiled_and_numpy_agree(need_native, monkeypatch):
    plan = plan_task(_example1(), interference=False, dynamics=False, report=False)
    got, want = _both(monkeypatch, lambda: build_report(plan))
    assert got["robots"] == want["robots"]
    assert got["violations"] == want["violations"]
    for k in ("position", "rotation"):
        assert abs(got["constraint_residual"][k] - want["constraint_residual"][k]) <= 1e-15
