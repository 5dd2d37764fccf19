"""Closed-form OPW / UR-type 6R IK, compiled path (_native/ik_6r.c) against the numpy
code (COOPSIM_NATIVE=0) sample for sample on every branch: UR5e and KR 6 URDF chains,
the PUMA 560 DH table, example-robot-data's UR5 when installed; reachable, unreachable
and seeded targets, forced branches, narrow limits; FK(IK(X)) = X through the compiled
path; the same error for a bad target."""

import os
from dataclasses import replace

import numpy as np
import pytest

from coopsim import _native
from coopsim.errors import InputError
from coopsim.robots import forward_kinematics, load_model
from coopsim.robots.ik_6r import ik_6r
from coopsim.spatial import pose_errors


@pytest.fixture(autouse=True)
def need_native():
    if not _native.available():
        if os.environ.get("CI"):
            pytest.fail("compiled kernels missing under CI: " + _native.status())
        pytest.skip(_native.status())


def _numpy(monkeypatch, fn):
    monkeypatch.setenv("COOPSIM_NATIVE", "0")
    try:
        return fn()
    finally:
        monkeypatch.delenv("COOPSIM_NATIVE")


def _erd_ur5():
    import site
    import sys
    from pathlib import Path
    sub = Path("cmeel.prefix/share/example-robot-data/robots/ur_description/urdf/ur5_robot.urdf")
    for p in [*site.getsitepackages(), *sys.path]:
        if (Path(p) / sub).is_file():
            from coopsim.fileio.urdf import load_urdf
            return load_urdf(Path(p) / sub, tip_link="tool0")
    return None


def _wrapped(a, b):
    return np.abs(np.angle(np.exp(1j * (a - b))))


MODELS = ["ur5e", "kr6_r700", "puma560", "erd_ur5"]


def _model(name):
    if name == "erd_ur5":
        m = _erd_ur5()
        if m is None:
            pytest.skip("example-robot-data not installed")
        return m
    return load_model(name)


@pytest.mark.parametrize("name", MODELS)
def test_every_branch_equals_numpy(monkeypatch, name):
    m = _model(name)
    rng = np.random.default_rng(11)
    N = 20_000
    q = rng.uniform(np.maximum(m.q_min, -np.pi), np.minimum(m.q_max, np.pi), (N, 6))
    X = forward_kinematics(m, q)
    # also targets out of reach: positions pushed outwards
    far = X[:2000].copy()
    far[:, :3, 3] *= 3.0
    X = np.concatenate([X, far])
    qc, vc = ik_6r(m, X, all_branches=True)
    qn, vn = _numpy(monkeypatch, lambda: ik_6r(m, X, all_branches=True))
    assert (vc == vn).mean() > 0.9999
    both = vc & vn
    assert _wrapped(qc[both], qn[both]).max() < 1e-8
    assert np.median(_wrapped(qc[both], qn[both])) < 1e-13
    # the compiled answers round-trip on every valid branch
    for b in range(8):
        ok = vc[:, b]
        pe, re = pose_errors(forward_kinematics(m, qc[ok, b]), X[ok])
        assert pe.max() <= 1e-10 and re.max() <= 1e-10
    # seeded choice: every field
    seed = q[:2000] + rng.normal(0, 0.3, (2000, 6))
    rc = ik_6r(m, X[:2000], seed=seed)
    rn = _numpy(monkeypatch, lambda: ik_6r(m, X[:2000], seed=seed))
    assert (rc.branch == rn.branch).mean() > 0.999
    same = rc.branch == rn.branch
    assert _wrapped(rc.q[same], rn.q[same]).max() < 1e-8
    for f in ("ok", "reachable", "within_limits", "converged"):
        assert (getattr(rc, f) == getattr(rn, f)).mean() > 0.999, f
    np.testing.assert_allclose(rc.reach_excess, rn.reach_excess, atol=1e-9)
    assert rc.ok.mean() > 0.99
    assert rc.pos_error[rc.ok].max() < 1e-10 and rc.rot_error[rc.ok].max() < 1e-10
    # unseeded, forced branch, unreachable targets
    for kw in (dict(), dict(branch=5)):
        rc = ik_6r(m, X, **kw)
        rn = _numpy(monkeypatch, lambda: ik_6r(m, X, **kw))
        assert (rc.branch == rn.branch).mean() > 0.999
        assert (rc.ok == rn.ok).mean() > 0.999
        assert rc.ok[N:].mean() < 0.5          # most pushed-out targets are out of reach


def test_narrow_limits_and_small_batches(monkeypatch):
    m = load_model("kr6_r700")
    narrow = replace(m, q_min=np.full(6, -1.0), q_max=np.full(6, 1.0), extras={})
    rng = np.random.default_rng(2)
    q = rng.uniform(-1, 1, (333, 6))                 # not a multiple of the block size
    X = forward_kinematics(narrow, q)
    for n in (1, 7, 333):
        rc = ik_6r(narrow, X[:n], seed=np.zeros(6))
        rn = _numpy(monkeypatch, lambda: ik_6r(narrow, X[:n], seed=np.zeros(6)))
        np.testing.assert_array_equal(rc.branch, rn.branch)
        np.testing.assert_array_equal(rc.within_limits, rn.within_limits)
        assert _wrapped(rc.q, rn.q).max() < 1e-9
        assert np.all(rc.q[rc.ok] >= -1 - 1e-9) and np.all(rc.q[rc.ok] <= 1 + 1e-9)


def test_bad_targets(monkeypatch):
    m = load_model("ur5e")
    X = forward_kinematics(m, np.zeros((10, 6)))
    bad = X.copy()
    bad[3, 0, 0] = 2.0
    with pytest.raises(InputError) as ec:
        ik_6r(m, bad)
    with pytest.raises(InputError) as en:
        _numpy(monkeypatch, lambda: ik_6r(m, bad))
    assert str(ec.value) == str(en.value)
    # unvalidated NaN: that sample is left to numpy, the others are unaffected
    nan = X.copy()
    nan[4, 0, 3] = np.nan
    r = ik_6r(m, nan, seed=np.zeros(6), validate=False)
    assert not r.ok[4] and r.ok[np.arange(10) != 4].all()


@pytest.mark.skipif(not _native.available(), reason="compiled kernels not built")
@pytest.mark.parametrize("name", ["puma560", "ur5e"])
def test_each_forced_branch_with_joint_offsets_equals_numpy(monkeypatch, name):
    """A branch forced for every sample: the kernel computes only that branch (its
    shoulder's angles, its joints); the same answers as numpy's, which computes all
    eight: a DH arm given joint offsets (so the joint values and the FK check's angles
    differ) and a URDF chain, seeded and not."""
    m = load_model(name)
    if not m.is_chain:
        m = replace(m, theta=np.array([0.3, -np.pi / 2, 0.2, -0.4, 0.5, np.pi]), extras={})
    rng = np.random.default_rng(11)
    q = rng.uniform(m.q_min, m.q_max, (700, 6))
    X = forward_kinematics(m, q)
    seed = q + rng.normal(0.0, 0.2, q.shape)
    for b in range(8):
        for kw in (dict(branch=b), dict(branch=b, seed=seed)):
            rc = ik_6r(m, X, **kw)
            rn = _numpy(monkeypatch, lambda: ik_6r(m, X, **kw))
            assert np.all(rc.branch == b) and np.all(rn.branch == b)
            for f in ("ok", "reachable", "within_limits"):
                np.testing.assert_array_equal(getattr(rc, f), getattr(rn, f), err_msg=f)
            assert _wrapped(rc.q, rn.q).max() < 1e-9
            np.testing.assert_allclose(rc.pos_error, rn.pos_error, atol=1e-9)
            np.testing.assert_allclose(rc.reach_excess, rn.reach_excess, atol=1e-9)
            assert rc.ok.mean() > 0.1           # the branch holds for part of the targets


@pytest.mark.parametrize("name", ["ur5e", "kr6_r700"])
@pytest.mark.parametrize("seeded, branch, all_branches", [(True, None, False),
                                                          (False, 3, False),
                                                          (True, None, True)])
def test_long_paths_in_blocks_on_two_threads_equal_one_call_bit_for_bit(
        monkeypatch, name, seeded, branch, all_branches):
    # more samples than ik_6r.IK_BLOCK: blocks on the pool, every pointer moved to its
    # block's first sample; the results the same bits as one call on one thread
    from coopsim.robots import ik_6r as mod

    m = load_model(name)
    rng = np.random.default_rng(11)
    N = mod.IK_BLOCK + 5 * 64 + 29
    q = rng.uniform(m.q_min, m.q_max, (N, 6))
    X = forward_kinematics(m, q)
    kw = dict(branch=branch, all_branches=all_branches)
    if seeded:
        kw["seed"] = q + rng.normal(0, 0.05, q.shape)
    monkeypatch.setenv("COOPSIM_THREADS", "1")
    one = ik_6r(m, X, **kw)
    monkeypatch.setenv("COOPSIM_THREADS", "2")
    two = ik_6r(m, X, **kw)
    if all_branches:                 # (every branch's q, which are valid)
        assert isinstance(one, tuple) and len(one) == len(two) == 2
        for x, y in zip(two, one):
            np.testing.assert_array_equal(x, y)
        assert np.any(one[1]) and not np.all(np.isnan(one[0]))
        return
    for f in ["q", "ok", "reachable", "reach_excess", "within_limits", "pos_error",
              "rot_error", "branch"]:
        np.testing.assert_array_equal(getattr(two, f), getattr(one, f), err_msg=f)
