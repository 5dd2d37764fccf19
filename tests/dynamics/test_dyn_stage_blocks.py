"""The dynamics stage in blocks: compiled object load and sharing (``_native/load_share.c``)
against its numpy twin, the blocked stage against the whole-plan reference computations,
its progress calls and its bad-input errors."""

from __future__ import annotations

import importlib
import os

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from coopsim import _native
from coopsim.dynamics.along_path import joint_torques
from coopsim.dynamics.load import (GraspMaps, object_wrench, share_block,
                                   share_load_per_sample)
from coopsim.errors import InputError
from coopsim.planning.assemble import plan_from_joint_motion
from coopsim.status import Status
from dynamics_helpers import symmetric_pair

ev = importlib.import_module("coopsim.dynamics.evaluate")


@pytest.fixture
def need_native():
    lib = _native._load()[0]
    if lib is None or not hasattr(lib, "coopsim_object_load"):
        if os.environ.get("CI"):
            pytest.fail("compiled load kernel missing under CI: " + _native.status())
        pytest.skip("compiled kernels not built: " + _native.status())


def _moving_pair_plan(n, grasped, seed=0, mass=1.5):
    """The symmetric Rhino pair with random object twists and joint rates (the torques
    need not be those of a consistent motion: every check compares computations)."""
    wc, q = symmetric_pair(mass)
    t = np.linspace(0.0, 1.0, n)
    rng = np.random.default_rng(seed)
    Q = [q + rng.normal(scale=0.3, size=(n, len(q))) for _ in range(2)]
    plan = plan_from_joint_motion(wc, t, Q, phase="cooperation", grasped=grasped)
    X = np.tile(np.eye(4), (n, 1, 1))
    X[:, :3, :3] = Rotation.random(n, random_state=rng).as_matrix()
    X[:, :3, 3] = rng.uniform(-1, 1, (n, 3))
    plan.X_RP = X
    plan.V_RP = rng.normal(size=(n, 6))
    plan.A_RP = rng.normal(scale=3.0, size=(n, 6))
    for rt in plan.robots:
        rt.qd = rng.normal(size=rt.q.shape)
        rt.qdd = rng.normal(size=rt.q.shape)
    return plan, wc


def _grasp_runs(n):
    g = np.ones((n, 2), bool)
    g[n // 5:n // 3, 1] = False               # robot 2 lets go for a while
    g[n // 2:n // 2 + 9] = False              # nobody holds it
    g[-7:, 0] = False
    return g


def _result_arrays(plan, res):
    return {"W": res.object_wrench, "wR": res.load.wrench_R, "wT": res.load.wrench_T,
            "res": res.load.residual, "gp": res.load.grasp_points,
            **{f"tau{i}": rt.tau for i, rt in enumerate(plan.robots)}}


def test_compiled_load_kernel_equals_numpy_twin(need_native):
    rng = np.random.default_rng(3)
    B, k = 300, 3
    X = np.tile(np.eye(4), (B, 1, 1))
    X[:, :3, :3] = Rotation.random(B, random_state=rng).as_matrix()
    V, A = rng.normal(size=(B, 6)), rng.normal(scale=4.0, size=(B, 6))
    X_PT = np.tile(np.eye(4), (k, 1, 1))
    X_PT[:, :3, :3] = Rotation.random(k, random_state=rng).as_matrix()
    X_PT[:, :3, 3] = rng.uniform(-0.5, 0.5, (k, 3))
    maps = GraspMaps(list(X_PT))
    rows = np.array([[1.0, 1.0, 1.0], [2.0, 0.5, 0.0], [0.0, 0.0, 1.0]])
    S_tab = maps.table(rows)
    which = rng.integers(-1, 3, B).astype(np.int64)
    R_BR = Rotation.random(k, random_state=rng).as_matrix()
    mass, com = 2.5, np.array([0.05, -0.02, 0.1])
    inertia = np.array([[0.03, 0.001, 0.0], [0.001, 0.05, 0.002], [0.0, 0.002, 0.04]])
    g = np.array([0.0, 0.3, -9.81])

    def outs(rows_ft):
        return (np.full((B, 6), np.nan), np.full((B, k, 6), np.nan),
                np.full((B, k, 6), np.nan), np.full(B, np.nan), np.full((B, k, 3), np.nan),
                np.full((k, rows_ft, 6), np.nan))

    ref = outs(B)
    share_block(object_wrench(mass, com, inertia, X, V, A, g), X[:, :3, :3], S_tab, which,
                maps, R_BR, ref)
    got = outs(B + 5)                       # f_tool rows of a larger block
    kern = _native.declare("coopsim_object_load", ev._LOAD_SIGNATURE)   # whatever the switch
    P = _native.ptr
    objv = np.concatenate(([mass], com, inertia.ravel()))
    err = kern(B, k, P(X), P(V), P(A), P(objv), P(g), P(np.ascontiguousarray(S_tab)),
               P(which), P(maps.p_P), P(maps.R_PT), P(np.ascontiguousarray(R_BR)),
               *(P(o) for o in got[:5]), P(got[5]), got[5].shape[1])
    assert err == 0
    for name, a, b in zip(("W", "wR", "wT", "gp"), ref[:3] + ref[4:5], got[:3] + got[4:5]):
        np.testing.assert_allclose(b, a, rtol=1e-12, atol=1e-12 * np.abs(a).max(),
                                   err_msg=name)
    # the residual is round-off of the object wrench's size in both
    assert np.abs(got[3]).max() < 1e-13 * np.abs(ref[0]).max()
    np.testing.assert_allclose(got[5][:, :B], ref[5], rtol=1e-12,
                               atol=1e-12 * np.abs(ref[5]).max())
    assert np.all(np.isnan(got[5][:, B:]))  # nothing written past the block
    # nobody holds the object: no wrench, no shares
    none = which < 0
    assert none.any() and np.all(got[0][none] == 0) and np.all(got[5][:, :B][:, none] == 0)
    assert np.abs(got[1][~none]).max() > 1.0


def test_stage_compiled_and_numpy_give_the_same_plan(need_native, monkeypatch):
    n = 5000
    monkeypatch.setattr(ev, "BLOCK", 1024)
    out = {}
    for switch in ("1", "0"):
        monkeypatch.setenv(_native.ENV_SWITCH, switch)
        plan, wc = _moving_pair_plan(n, _grasp_runs(n))
        out[switch] = _result_arrays(plan, ev.evaluate_dynamics(plan))
    for name, a in out["0"].items():
        b = out["1"][name]
        scale = np.abs(out["0"]["W" if name == "res" else name]).max()
        np.testing.assert_allclose(b, a, rtol=1e-11, atol=1e-11 * scale, err_msg=name)


@pytest.mark.parametrize("native", ["1", "0"])
def test_blocked_stage_equals_whole_plan_reference(native, monkeypatch):
    """Blocks of 97 samples with the grasp changing inside blocks: the torques equal
    along_path.joint_torques (object wrench, per-sample-solved share_load and RNEA on all
    samples at once), the shares the per-sample pseudo-inverse of every sample."""
    monkeypatch.setenv(_native.ENV_SWITCH, native)
    monkeypatch.setattr(ev, "BLOCK", 97)
    n = 1000
    g = _grasp_runs(n)
    plan, wc = _moving_pair_plan(n, g, seed=1)
    res = ev.evaluate_dynamics(plan)
    expected = joint_torques(wc, plan.X_RP, plan.V_RP, plan.A_RP,
                             [rt.q for rt in plan.robots], [rt.qd for rt in plan.robots],
                             [rt.qdd for rt in plan.robots], g)
    for rt, tau in zip(plan.robots, expected):
        np.testing.assert_allclose(rt.tau, tau, rtol=1e-10, atol=1e-10 * np.abs(tau).max())
    obj = wc.object
    W = object_wrench(obj.mass, obj.com, obj.inertia, plan.X_RP, plan.V_RP, plan.A_RP,
                      wc.gravity)
    W[~g.any(axis=1)] = 0.0
    ref = share_load_per_sample(W, plan.X_RP, [rp.X_PT for rp in wc.robots],
                                weights=g.astype(float))
    np.testing.assert_allclose(res.object_wrench, W, rtol=1e-12, atol=1e-12 * np.abs(W).max())
    for name in ("wrench_R", "wrench_T", "grasp_points", "residual"):
        a, b = getattr(ref, name), getattr(res.load, name)
        np.testing.assert_allclose(b, a, rtol=0, atol=1e-10 * max(1.0, np.abs(a).max()),
                                   err_msg=name)
    assert np.all(res.load.internal == 0.0)
    assert res.load.residual.max() < 1e-9


def test_weights_per_sample(monkeypatch):
    """Weights that change at every sample (more grasp sets than are kept): each sample
    shares as the per-sample pseudo-inverse does."""
    monkeypatch.setattr(ev, "BLOCK", 64)
    monkeypatch.setattr(ev.GraspMaps, "MAX_KEPT", 50)
    n = 300
    plan, wc = _moving_pair_plan(n, np.ones((n, 2), bool), seed=2)
    w = np.random.default_rng(5).uniform(0.1, 3.0, (n, 2))
    res = ev.evaluate_dynamics(plan, weights=w)
    obj = wc.object
    W = object_wrench(obj.mass, obj.com, obj.inertia, plan.X_RP, plan.V_RP, plan.A_RP,
                      wc.gravity)
    ref = share_load_per_sample(W, plan.X_RP, [rp.X_PT for rp in wc.robots], weights=w)
    np.testing.assert_allclose(res.load.wrench_R, ref.wrench_R, rtol=0,
                               atol=1e-10 * np.abs(ref.wrench_R).max())
    # more weight, more load: the ratio of force norms follows the weights on average
    fn = np.linalg.norm(res.load.wrench_R[..., :3], axis=2)
    assert np.corrcoef(np.log(fn[:, 0] / fn[:, 1]), np.log(w[:, 0] / w[:, 1]))[0, 1] > 0.5


def test_progress_counts_increase_to_the_total(monkeypatch):
    monkeypatch.setattr(ev, "BLOCK", 128)
    n = 1000
    plan, _ = _moving_pair_plan(n, _grasp_runs(n))
    calls = []
    ev.evaluate_dynamics(plan, progress=lambda done, total: calls.append((done, total)))
    done = [d for d, _ in calls]
    assert all(t == n for _, t in calls)
    assert done == sorted(set(done)) and done[-1] == n and len(done) == -(-n // 128)


def test_plan_task_passes_dynamics_progress():
    from coopsim import pipeline
    from coopsim.fileio.task_file import load_task
    from pathlib import Path
    ex = Path(__file__).resolve().parents[2] / "examples" / "paper_example1.yaml"
    seen = []
    plan = pipeline.plan_task(load_task(ex), interference=False, report=False,
                              stage_progress=lambda *a: seen.append(a))
    dyn = [(d, t) for s, d, t in seen if s == "dynamics"]
    assert dyn and dyn[-1] == (plan.n_samples, plan.n_samples)
    assert [d for d, _ in dyn] == sorted(d for d, _ in dyn)


def test_torque_limit_bits_across_blocks(monkeypatch):
    """Limits set so that some samples of several blocks are over: the bits, the worst
    ratios, the counts and the peaks equal those computed from the torques directly."""
    import dataclasses
    monkeypatch.setattr(ev, "BLOCK", 50)
    n = 400
    plan, wc = _moving_pair_plan(n, _grasp_runs(n), seed=4)
    free = ev.evaluate_dynamics(plan)
    tau0 = plan.robots[0].tau.copy()
    lim = np.quantile(np.abs(tau0), 0.9, axis=0)
    lim[1] = np.inf                              # one joint without a limit
    rp = wc.robots[0]
    wc.robots[0] = dataclasses.replace(rp, model=dataclasses.replace(rp.model, tau_max=lim))
    for rt in plan.robots:
        rt.status[:] = 0
        rt.values.clear()
    res = ev.evaluate_dynamics(plan)
    np.testing.assert_array_equal(plan.robots[0].tau, tau0)
    ratio = np.abs(tau0) / lim
    worst = ratio.max(axis=1)
    over = worst > 1.0
    assert 10 < over.sum() < n
    np.testing.assert_array_equal((plan.robots[0].status & Status.TORQUE_LIMIT) != 0, over)
    vals = plan.robots[0].values[Status.TORQUE_LIMIT]
    np.testing.assert_allclose(vals[over], worst[over], rtol=1e-15)
    assert np.all(np.isnan(vals[~over]))
    assert res.limit_samples[0] == over.sum()
    for j, p in enumerate(res.peaks[0]):
        i = int(np.argmax(np.abs(tau0[:, j])))
        assert p.peak == np.abs(tau0[i, j]) and p.time == plan.t[i]
    assert [p.peak for p in free.peaks[1]] == [p.peak for p in res.peaks[1]]


@pytest.mark.parametrize("native", ["1", "0"])
@pytest.mark.parametrize("field", ["V_RP", "A_RP", "qdd"])
def test_non_finite_input_names_field_and_sample(native, field, monkeypatch):
    monkeypatch.setenv(_native.ENV_SWITCH, native)
    monkeypatch.setattr(ev, "BLOCK", 64)
    n = 300
    plan, _ = _moving_pair_plan(n, np.ones((n, 2), bool))
    if field == "qdd":
        plan.robots[1].qdd[217, 2] = np.nan
        match = r"robots\[1\]\.qdd: non-finite value at sample 217"
    else:
        getattr(plan, field)[217, 4] = np.inf
        match = rf"{field}: non-finite value at sample 217"
    with pytest.raises(InputError, match=match):
        ev.evaluate_dynamics(plan)


def test_empty_plan_and_wrong_joint_shape():
    plan, _ = _moving_pair_plan(3, np.ones((3, 2), bool))
    plan.robots[0].qd = plan.robots[0].qd[:, :4]
    with pytest.raises(InputError, match=r"robots\[0\]\.qd: expected shape \(3, 5\)"):
        ev.evaluate_dynamics(plan)


@pytest.mark.parametrize("native", ["1", "0"])
def test_torque_stats_against_direct_values(native, monkeypatch):
    """worst ratio per sample, running peaks with their first sample, non-finite count:
    compiled and numpy against values computed here directly."""
    from coopsim.dynamics.rnea import torque_stats
    if native == "1" and not hasattr(_native._load()[0] or object(), "coopsim_torque_stats"):
        pytest.skip("compiled kernels not built: " + _native.status())
    monkeypatch.setenv(_native.ENV_SWITCH, native)
    rng = np.random.default_rng(8)
    tau = np.round(rng.normal(scale=5.0, size=(200, 4)), 1)   # ties of |tau| are common
    lim = np.array([4.0, np.inf, 7.5, 2.0])
    worst, peak, at = np.full(256, np.nan), np.full(4, -1.0), np.zeros(4, np.int64)
    assert torque_stats(tau[:120], lim, worst, peak, at, 0) == 0
    assert torque_stats(tau[120:], lim, worst[120:], peak, at, 120) == 0
    a = np.abs(tau)
    np.testing.assert_array_equal(worst[:200], (a / lim).max(axis=1))
    np.testing.assert_array_equal(peak, a.max(axis=0))
    np.testing.assert_array_equal(at, a.argmax(axis=0))       # the first of equal peaks
    bad = tau[:10].copy()
    bad[3, 2], bad[7, 0] = np.nan, -np.inf
    assert torque_stats(bad, lim, worst, peak, at, 0) == 2


def test_result_pickles_with_its_derived_arrays():
    """A plan's dynamics result goes through pickle (a pool of worker processes sends
    results back) and derives the left-out load arrays after it as before."""
    import pickle
    n = 50
    plan, wc = _moving_pair_plan(n, _grasp_runs(n), seed=6)
    res = ev.evaluate_dynamics(plan)
    back = pickle.loads(pickle.dumps(res))
    for name in ("wrench_T", "grasp_points", "residual", "internal"):
        np.testing.assert_array_equal(getattr(back.load, name), getattr(res.load, name))
    # grasp points: the object's rotation applied to the grasp in P, directly
    p = np.stack([plan.X_RP[:, :3, :3] @ rp.X_PT[:3, 3] for rp in wc.robots], axis=1)
    np.testing.assert_allclose(back.load.grasp_points, p, atol=1e-15)


@pytest.mark.parametrize("native", ["1", "0"])
def test_report_peaks_found_in_the_blocks_equal_the_whole_plan_norms(native, monkeypatch):
    """The wrench peaks the stage keeps block by block (compiled: the largest squared
    norms; numpy: each block's norms) are to_dict's norms over the whole arrays, bit for
    bit, with the largest values in different blocks."""
    monkeypatch.setenv(_native.ENV_SWITCH, native)
    monkeypatch.setattr(ev, "BLOCK", 97)
    n = 1000
    plan, _ = _moving_pair_plan(n, _grasp_runs(n), seed=3)
    plan.A_RP[611] *= 40.0                     # a force peak late, in its own block
    plan.V_RP[105, 3:] *= 30.0                 # a moment peak early
    res = ev.evaluate_dynamics(plan)
    assert res.wrench_peaks is not None
    got = res.to_dict()
    W, wR = res.object_wrench, res.load.wrench_R
    assert got["object"]["peak_force"] == float(np.linalg.norm(W[:, :3], axis=1).max())
    assert got["object"]["peak_moment"] == float(np.linalg.norm(W[:, 3:], axis=1).max())
    for i, rd in enumerate(got["robots"]):
        assert rd["peak_grasp_force"] == float(np.linalg.norm(wR[:, i, :3], axis=1).max())
    import dataclasses
    assert dataclasses.replace(res, wrench_peaks=None).to_dict() == got
    assert int(np.argmax(np.linalg.norm(W[:, :3], axis=1))) // 97 != \
        int(np.argmax(np.linalg.norm(W[:, 3:], axis=1))) // 97


def test_wrench_peaks_kernel_keeps_nan_and_the_largest(native_on):
    fn = ev._peaks_kernel()
    w = np.random.default_rng(4).normal(size=(50, 3, 6))
    sq = np.zeros((3, 2))
    assert fn(50, 3, _native.ptr(w), _native.ptr(sq)) == 0
    for i in range(3):
        assert np.sqrt(sq[i, 0]) == np.linalg.norm(w[:, i, :3], axis=1).max()
        assert np.sqrt(sq[i, 1]) == np.linalg.norm(w[:, i, 3:], axis=1).max()
    w[7, 1, 4] = np.nan
    fn(50, 3, _native.ptr(w), _native.ptr(sq))
    assert np.isnan(sq[1, 1]) and not np.isnan(sq[1, 0]) and not np.isnan(sq[0, 1])
    # one row of many wrenches: each one's squared norm, numpy's sums bit for bit
    w = np.random.default_rng(5).normal(size=(1, 20000, 6)) * np.logspace(-3, 3, 6)
    sq = np.zeros((20000, 2))
    fn(1, 20000, _native.ptr(w), _native.ptr(sq))
    np.testing.assert_array_equal(np.sqrt(sq[:, 0]), np.linalg.norm(w[0, :, :3], axis=1))
    np.testing.assert_array_equal(np.sqrt(sq[:, 1]), np.linalg.norm(w[0, :, 3:], axis=1))


@pytest.mark.parametrize("k", [1, 2, 3])
def test_grasp_sets_from_the_flags_equal_the_rows_compared(k):
    """Equal weights: the runs found from each robot's flag changes give the same maps
    in the same order and the same per-sample index as the rows compared as a whole."""
    rng = np.random.default_rng(k)
    n = 700
    g = np.ones((n, k), bool)
    for _ in range(12):                                   # runs of random lengths
        a, b = sorted(rng.integers(0, n, 2))
        g[a:b, rng.integers(0, k)] ^= True
    g[300:302] = rng.random((2, k)) < 0.5                 # short runs
    grasped = [g[:, i].copy() for i in range(k)]
    X_PT = np.tile(np.eye(4), (k, 1, 1))
    X_PT[:, :3, 3] = rng.normal(size=(k, 3))
    maps = GraspMaps(list(X_PT))
    for lo, hi in [(0, n), (0, 97), (250, 350), (299, 301), (400, 401), (650, 700)]:
        w1, s1 = ev._flag_sets(grasped, lo, hi, maps)
        w2, s2 = ev._weight_sets(grasped, None, lo, hi, maps)
        np.testing.assert_array_equal(w1, w2)
        assert w1.dtype == w2.dtype == np.int64
        np.testing.assert_array_equal(s1, s2)
    held = g.any(axis=1)
    w, _ = ev._flag_sets(grasped, 0, n, maps)
    np.testing.assert_array_equal(w >= 0, held)


def test_shared_grasp_maps_equal_new_ones_whatever_the_rows_asked_before():
    """GraspMaps.shared keeps one cell's maps between plans: a map depends on its row
    only, not on which rows were computed with it, so the values are a new object's."""
    rng = np.random.default_rng(8)
    X_PT = np.tile(np.eye(4), (3, 1, 1))
    X_PT[:, :3, 3] = rng.normal(size=(3, 3))
    X_PT[1, :3, :3] = Rotation.random(random_state=rng).as_matrix()
    rows = np.array([[1, 1, 1], [0, 1, 1], [1, 0, 0], [0, 0, 0], [1, 1, 0]], float)
    a = GraspMaps.shared(list(X_PT))
    a.table(rows[[2, 4]])                      # some rows first, in a batch of two
    assert GraspMaps.shared(list(X_PT.copy())) is a
    np.testing.assert_array_equal(a.table(rows), GraspMaps(list(X_PT)).table(rows))
    for r in rows:                              # one at a time
        np.testing.assert_array_equal(GraspMaps(list(X_PT)).table(r[None]),
                                      a.table(r[None]))
    other = X_PT.copy()
    other[0, 0, 3] += 1e-9
    assert GraspMaps.shared(list(other)) is not a
    with pytest.raises(InputError):
        GraspMaps.shared([np.full((4, 4), np.nan)])


@pytest.mark.parametrize("native", ["1", "0"])
def test_wrench_peaks_keep_a_nan_of_an_earlier_block(native, monkeypatch):
    monkeypatch.setenv(_native.ENV_SWITCH, native)
    peaks = ev._WrenchPeaks(2)
    w = np.random.default_rng(6).normal(size=(30, 3, 6))
    w[4, 2, 1] = np.nan                                 # robot 2's share, first block
    peaks.add(np.ascontiguousarray(w[:20, 0]), np.ascontiguousarray(w[:20, 1:]))
    peaks.add(np.ascontiguousarray(w[20:, 0]), np.ascontiguousarray(w[20:, 1:]))
    f, n, grasp = peaks.result()
    assert f == np.linalg.norm(w[:, 0, :3], axis=1).max()
    assert n == np.linalg.norm(w[:, 0, 3:], axis=1).max()
    assert grasp[0] == np.linalg.norm(w[:, 1, :3], axis=1).max()
    assert np.isnan(grasp[1])
