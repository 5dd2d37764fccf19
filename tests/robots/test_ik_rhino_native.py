"""Closed-form Rhino IK, compiled path: every IKResult field equal to the numpy path's on
random targets of every kind (reachable, out of reach, off the arm's plane, seeded,
forced branches, narrow and 2*pi-wide limits, base/tool/offset models), the same errors
for bad input, and FK(IK(X)) = X through the compiled path.

The random cases keep clear of the tolerances (no value within 1e-9 of one), so the
booleans and branches must agree exactly."""

import os
from dataclasses import replace

import numpy as np
import pytest

from coopsim import _native
from coopsim.errors import InputError
from coopsim.robots import forward_kinematics, load_model
from coopsim.robots import ik_rhino
from coopsim.robots.ik_rhino import BRANCHES, rhino_ik
from coopsim.spatial import matrices_from_axis_angle, pose_errors
from robots_helpers import rot_x, rot_z, tx, tz

FLOAT_FIELDS = ("q", "reach_excess", "orientation_off", "pos_error", "rot_error")
EXACT_FIELDS = ("ok", "reachable", "within_limits", "branch", "converged", "iterations")


@pytest.fixture(autouse=True)
def need_native():
    if not _native.available():
        if os.environ.get("CI"):
            pytest.fail("compiled kernels missing under CI: " + _native.status())
        pytest.skip(_native.status())


@pytest.fixture(scope="module")
def rhino():
    return load_model("rhino_xr3")


@pytest.fixture(scope="module")
def general(rhino):
    """Rhino structure with everything optional set: offsets, a5, alpha5, base, tool,
    a2 != a3 (an inner hole in the workspace) and limits of every kind: joint 1 may need
    a -2*pi shift, joint 2 a +2*pi shift, joints 4 and 5 span more than 2*pi."""
    return replace(
        rhino, theta=np.array([0.1, -0.2, 0.3, 0.05, -0.4]),
        a=np.array([0.0, 0.2286, 0.15, 0.0095, 0.01]),
        alpha=rhino.alpha + np.array([0, 0, 0, 0, 0.3]),
        X_base=tz(0.02) @ rot_z(np.pi / 3) @ rot_x(0.1),
        X_tool=tz(0.04) @ rot_x(0.2) @ tx(0.01),
        q_min=np.array([-4.0, -2.0, -2.8, -4.7, -5.0]),
        q_max=np.array([2.0, 4.0, 2.8, 4.7, 5.0]))


def solve_both(monkeypatch, model, X, expect_numpy=0, **kw):
    """rhino_ik through the compiled path and through numpy. ``expect_numpy``: how many
    samples the compiled path may hand to the numpy code (it must not do more)."""
    redone = []
    real_block = ik_rhino._rhino_block

    def counting_block(model_, Xb, *args):
        redone.append(len(Xb))
        return real_block(model_, Xb, *args)

    monkeypatch.setenv(_native.ENV_SWITCH, "1")
    monkeypatch.setattr(ik_rhino, "_rhino_block", counting_block)
    nat = rhino_ik(model, X, **kw)
    monkeypatch.setattr(ik_rhino, "_rhino_block", real_block)
    assert sum(redone) == expect_numpy
    monkeypatch.setenv(_native.ENV_SWITCH, "0")
    ref = rhino_ik(model, X, **kw)
    monkeypatch.setenv(_native.ENV_SWITCH, "1")
    return nat, ref


def assert_same(nat, ref, atol=1e-12):
    assert (nat.method, nat.mask) == (ref.method, ref.mask)
    for f in EXACT_FIELDS:
        a, b = getattr(nat, f), getattr(ref, f)
        assert a.dtype == b.dtype and a.shape == b.shape, f
        np.testing.assert_array_equal(a, b, err_msg=f)
    for f in FLOAT_FIELDS:
        a, b = getattr(nat, f), getattr(ref, f)
        assert a.dtype == b.dtype and a.shape == b.shape, f
        np.testing.assert_allclose(a, b, rtol=0, atol=atol, err_msg=f)


def random_q(model, rng, n):
    """Joint vectors inside the limits."""
    return rng.uniform(model.q_min, model.q_max, (n, 5))


def conditioned(model, X):
    """Targets clear of the spots where the two paths may differ by more than rounding:
    on every branch the elbow is 0.02 rad or more from stretched or folded (arccos there
    turns rounding of the target into 1e-12 differences), and no reach excess lies
    between 0 and 1e-8 m (the reach tolerance is 1e-12 m)."""
    keep = np.ones(len(X), dtype=bool)
    for b in range(4):
        r = ik_rhino._rhino_block(model, X, None, b, 1e-6, 1e-6, 1e-12, 1e-12)
        th3 = r["q"][:, 2] + model.theta[2]
        keep &= (np.abs(np.sin(th3)) > 0.02) | (r["reach_excess"] > 1e-8)
        keep &= (r["reach_excess"] == 0.0) | (r["reach_excess"] > 1e-8)
    return keep


def off_plane(X, rng, lo=1e-4, hi=1.0):
    """Targets turned about random axes by angles in [lo, hi] rad (most leave the plane)."""
    n = len(X)
    axis = rng.normal(size=(n, 3))
    axis /= np.linalg.norm(axis, axis=1, keepdims=True)
    ang = rng.uniform(lo, hi, n)
    Y = X.copy()
    Y[:, :3, :3] = matrices_from_axis_angle(axis * ang[:, None]) @ X[:, :3, :3]
    return Y


def moved(X, rng, lo=1e-5, hi=0.3):
    """Targets moved by random offsets of length [lo, hi] m (many out of reach)."""
    n = len(X)
    d = rng.normal(size=(n, 3))
    d *= rng.uniform(lo, hi, n)[:, None] / np.linalg.norm(d, axis=1, keepdims=True)
    Y = X.copy()
    Y[:, :3, 3] += d
    return Y


def mixed_targets(model, rng, n):
    """Joint vectors and targets: a quarter each FK of the joint vectors, turned off the
    plane, moved (often out of reach), both; only :func:`conditioned` ones."""
    m = n + n // 4 + 10
    q = random_q(model, rng, m)
    X = forward_kinematics(model, q)
    k = m // 4
    X[k:2 * k] = off_plane(X[k:2 * k], rng)
    X[2 * k:3 * k] = moved(X[2 * k:3 * k], rng)
    X[3 * k:] = moved(off_plane(X[3 * k:], rng), rng)
    keep = np.flatnonzero(conditioned(model, X))
    assert len(keep) >= n
    keep = np.sort(rng.permutation(keep)[:n])
    return q[keep], X[keep]


def reachable_targets(model, rng, n):
    """Joint vectors and their FK, only :func:`conditioned` ones."""
    q = random_q(model, rng, n + n // 4 + 10)
    X = forward_kinematics(model, q)
    keep = np.flatnonzero(conditioned(model, X))[:n]
    assert len(keep) == n
    return q[keep], X[keep]


@pytest.mark.parametrize("seeded", [False, True])
def test_rhino_mixed_targets_match_numpy(monkeypatch, rhino, seeded):
    rng = np.random.default_rng(101)
    q, X = mixed_targets(rhino, rng, 12_000)
    seed = q + rng.normal(0.0, 0.3, q.shape) if seeded else None
    nat, ref = solve_both(monkeypatch, rhino, X, seed=seed)
    assert_same(nat, ref)
    # every kind of outcome is in the batch
    assert 0.2 < nat.ok.mean() < 0.5
    assert (~nat.reachable).sum() > 500 and (nat.orientation_off > 1e-3).sum() > 5000
    assert len(np.unique(nat.branch)) == 4


@pytest.mark.parametrize("b", range(4))
def test_forced_branches_match_numpy(monkeypatch, general, b):
    rng = np.random.default_rng(200 + b)
    q, X = mixed_targets(general, rng, 10_000)
    nat, ref = solve_both(monkeypatch, general, X, branch=BRANCHES[b] if b % 2 else b)
    assert_same(nat, ref)
    assert np.all(nat.branch == b)
    # the limits exclude this branch for part of the reachable targets, not all
    assert 0.05 < np.mean(nat.within_limits[nat.reachable]) < 0.95


@pytest.mark.parametrize("seeded", [False, True])
def test_general_model_matches_numpy(monkeypatch, general, seeded):
    rng = np.random.default_rng(300)
    q, X = mixed_targets(general, rng, 12_000)
    seed = rng.uniform(-4.0, 4.0, q.shape) if seeded else None
    nat, ref = solve_both(monkeypatch, general, X, seed=seed)
    assert_same(nat, ref)
    assert nat.ok.sum() > 1500
    # the inner hole (a2 != a3) puts some targets out of reach from inside
    assert np.any(~nat.reachable & (nat.reach_excess > 0))


def test_seeds_far_away_shift_by_two_pi(monkeypatch, general):
    """Seeds 2*pi*k away on the joints whose limits span more than 2*pi: the answer moves
    toward the seed where the shifted value fits the limits."""
    rng = np.random.default_rng(400)
    q, X = reachable_targets(general, rng, 10_000)
    seed = q.copy()
    k = rng.integers(-3, 4, (len(q), 2))
    seed[:, 3:] += 2 * np.pi * k + rng.uniform(-0.5, 0.5, (len(q), 2))
    nat, ref = solve_both(monkeypatch, general, X, seed=seed)
    assert_same(nat, ref)
    assert nat.ok.all()
    for j in (3, 4):
        v, s = nat.q[:, j], seed[:, j]
        # outside (-pi, pi]: shifted by 2*pi (the kernel's values start as principal ones)
        assert np.sum(np.abs(v) > np.pi) > 1000
        # no further shift by 2*pi brings it nearer the seed within the limits
        toward = v + 2 * np.pi * np.rint((s - v) / (2 * np.pi))
        stays = np.abs(toward - v) < 1e-9
        blocked = (toward < general.q_min[j]) | (toward > general.q_max[j])
        assert np.all(stays | blocked)
        assert blocked.sum() > 100


def test_single_seed_for_all_targets(monkeypatch, rhino):
    rng = np.random.default_rng(450)
    q, X = mixed_targets(rhino, rng, 5_000)
    nat, ref = solve_both(monkeypatch, rhino, X, seed=[0.3, -0.5, 1.0, 0.2, 3.5])
    assert_same(nat, ref)


@pytest.mark.parametrize("n", [1, 127, 128, 129, 1_000, 4_097])
def test_batch_sizes(monkeypatch, general, n):
    rng = np.random.default_rng(500 + n)
    q, X = mixed_targets(general, rng, n)
    nat, ref = solve_both(monkeypatch, general, X, seed=q[::-1])
    assert_same(nat, ref)
    assert len(nat) == n


def test_single_pose_and_empty_batch(monkeypatch, rhino):
    X = forward_kinematics(rhino, [0.3, -0.5, 1.0, 0.2, 0.1])[0]
    nat, ref = solve_both(monkeypatch, rhino, X)
    assert_same(nat, ref)
    assert nat.q.shape == (1, 5) and nat.ok[0]
    nat, ref = solve_both(monkeypatch, rhino, np.zeros((0, 4, 4)))
    assert_same(nat, ref)
    assert nat.q.shape == (0, 5)


def test_targets_on_the_base_axis_go_to_numpy(monkeypatch, rhino):
    rng = np.random.default_rng(600)
    q, X = reachable_targets(rhino, rng, 1_000)
    X[::100, 0, 3] = 0.0                  # 10 wrist points on the base axis (no tool)
    X[::100, 1, 3] = 0.0
    nat, ref = solve_both(monkeypatch, rhino, X, expect_numpy=10, seed=q)
    assert_same(nat, ref)


def test_round_trip_through_the_native_path(monkeypatch, general):
    monkeypatch.setenv(_native.ENV_SWITCH, "1")
    rng = np.random.default_rng(700)
    q = random_q(general, rng, 20_000)
    X = forward_kinematics(general, q)      # all of them, ill-conditioned ones too
    r = rhino_ik(general, X, seed=q)
    assert r.ok.all()
    dp, dr = pose_errors(forward_kinematics(general, r.q), X)
    assert dp.max() < 1e-9 and dr.max() < 1e-9
    np.testing.assert_allclose(r.pos_error, dp, atol=1e-12)
    np.testing.assert_allclose(r.rot_error, dr, atol=1e-12)
    assert np.abs(r.q - q).max() < 1e-9


def test_ok_follows_its_definition(monkeypatch, rhino):
    """Independent evidence for the compiled path's bits: ok is reachable, in the plane,
    within the limits and FK-checked; converged is reachable and in the plane."""
    monkeypatch.setenv(_native.ENV_SWITCH, "1")
    rng = np.random.default_rng(800)
    q, X = mixed_targets(rhino, rng, 8_000)
    r = rhino_ik(rhino, X)
    inside = rhino.within_limits(r.q)
    np.testing.assert_array_equal(r.within_limits, inside)
    dp, dr = pose_errors(forward_kinematics(rhino, r.q), X)
    np.testing.assert_allclose(r.pos_error, dp, atol=1e-12)
    np.testing.assert_allclose(r.rot_error, dr, atol=1e-12)
    plane = r.orientation_off <= 1e-6
    np.testing.assert_array_equal(r.converged, r.reachable & plane)
    np.testing.assert_array_equal(r.ok, r.converged & inside & (dp <= 1e-6) & (dr <= 1e-6))


@pytest.mark.parametrize("case", ["nan", "inf", "reflection", "not_orthonormal",
                                  "bottom_row", "nan_after_reflection"])
def test_bad_input_same_error(monkeypatch, rhino, case):
    rng = np.random.default_rng(900)
    X = forward_kinematics(rhino, random_q(rhino, rng, 6_000))
    if case == "nan":
        X[4321, 1, 3] = np.nan
    elif case == "inf":
        X[17, 2, 2] = -np.inf
    elif case == "reflection":
        X[5000, :3, 0] *= -1.0
    elif case == "not_orthonormal":
        X[77, :3, :3] *= 1.01
    elif case == "bottom_row":
        X[300, 3, 0] = 0.5
    else:                                  # the batch-wide check reports the NaN first
        X[10, :3, 1] *= -1.0
        X[5999, 0, 0] = np.nan
    messages = []
    for switch in ("1", "0"):
        monkeypatch.setenv(_native.ENV_SWITCH, switch)
        with pytest.raises(InputError) as exc:
            rhino_ik(rhino, X)
        messages.append(str(exc.value))
    assert messages[0] == messages[1]


@pytest.mark.filterwarnings("ignore:invalid value:RuntimeWarning")
def test_unvalidated_bad_input_same_results(monkeypatch, rhino):
    """validate=False: non-finite or non-rigid targets give what the numpy code gives.
    (No reflection here: the roll that best matches a reflected frame is ill-defined, so
    rounding alone moves it.)"""
    rng = np.random.default_rng(950)
    X = forward_kinematics(rhino, random_q(rhino, rng, 600))
    X[5, 0, 3] = np.nan
    X[50, :3, :3] *= 1.001
    X[500, 2, 2] = np.inf
    for kw, redone in ((dict(), 3), (dict(seed=rng.uniform(-2.0, 2.0, (600, 5))), 600)):
        nat, ref = solve_both(monkeypatch, rhino, X, expect_numpy=redone, validate=False,
                              **kw)
        for f in FLOAT_FIELDS:
            np.testing.assert_allclose(getattr(nat, f), getattr(ref, f), rtol=0,
                                       atol=1e-12, equal_nan=True, err_msg=f)
        for f in EXACT_FIELDS:
            np.testing.assert_array_equal(getattr(nat, f), getattr(ref, f), err_msg=f)
        assert np.isnan(nat.q[5]).any()


def test_tolerances_are_passed_through(monkeypatch, rhino):
    rng = np.random.default_rng(990)
    q, X = reachable_targets(rhino, rng, 2_000)
    X = off_plane(X, rng, 1e-4, 5e-4)
    nat, ref = solve_both(monkeypatch, rhino, X, plane_tol=1e-3, accept_tol=1e-3)
    assert_same(nat, ref)
    assert nat.converged.all()
    nat, ref = solve_both(monkeypatch, rhino, moved(X, rng, 2e-3, 4e-3), reach_tol=1e-2)
    assert_same(nat, ref)


def test_signed_zero_roll_matches_numpy(monkeypatch, rhino):
    # at q = 0 the roll comes from atan2(+-0, x < 0): an identity base or tool factor must
    # be skipped as numpy skips it, or -0.0 becomes +0.0 and q5 flips between -pi and pi
    grid = np.array(np.meshgrid(*[np.linspace(-np.pi / 2, np.pi / 2, 3)] * 5)).reshape(5, -1).T
    X = forward_kinematics(rhino, np.vstack([np.zeros((1, 5)), grid]))
    for b in range(4):
        nat, ref = solve_both(monkeypatch, rhino, X, branch=b)
        assert_same(nat, ref)


def test_result_does_not_depend_on_the_place_in_the_batch(monkeypatch, rhino):
    # a stretched elbow (q3 = 0): the same target in a full block and in the last,
    # partial one must give the same answer (the partial block is padded, not run through
    # scalar libm). Here the two elbow branches are the same pose: acos near 1 turns the
    # last bit of its argument into q3 = +-2e-8 rad, so which one a kernel picks is
    # rounding (numpy's and libmvec's acos may differ); both must be right.
    q0 = np.array([0.0, 1.0, 0.0, -np.pi, 0.0])
    X = np.repeat(forward_kinematics(rhino, q0[None]), 130, axis=0)
    nat, ref = solve_both(monkeypatch, rhino, X, seed=q0)
    assert np.all(nat.branch == nat.branch[0]) and np.all(ref.branch == ref.branch[0])
    np.testing.assert_array_equal(nat.q, np.repeat(nat.q[:1], 130, axis=0))
    assert np.all(nat.ok) and np.all(ref.ok)
    np.testing.assert_allclose(nat.q, ref.q, rtol=0, atol=1e-7)
    np.testing.assert_allclose(forward_kinematics(rhino, nat.q), X, rtol=0, atol=1e-9)
    # away from the stretched elbow the two agree exactly, wherever the sample sits
    q1 = np.array([0.0, 1.0, 0.5, -np.pi, 0.0])
    X1 = np.repeat(forward_kinematics(rhino, q1[None]), 130, axis=0)
    nat, ref = solve_both(monkeypatch, rhino, X1, seed=q1)
    np.testing.assert_array_equal(nat.q, np.repeat(nat.q[:1], 130, axis=0))
    assert_same(nat, ref)


def test_model_constants_computed_once_per_model_and_read_only():
    """The kernel's constants are cached per model: a changed copy of a model gets its
    own, and the cached arrays cannot be changed in place."""
    m = load_model("rhino_xr3")
    P1, jf1 = ik_rhino._native_params(m, 1e-6, 1e-6, 1e-12, 1e-12)
    P2, _ = ik_rhino._native_params(m, 1e-6, 1e-6, 1e-12, 1e-12)
    assert P1 is P2 and not P1.flags.writeable and not jf1.flags.writeable
    narrow = replace(m, q_max=m.q_max - 0.1)
    P3, _ = ik_rhino._native_params(narrow, 1e-6, 1e-6, 1e-12, 1e-12)
    assert P3 is not P1 and not np.array_equal(P3, P1)
    np.testing.assert_array_equal(P1, ik_rhino._make_native_params(m, 1e-6, 1e-6, 1e-12, 1e-12)[0])
    assert ik_rhino.is_rhino_like(m) and not ik_rhino.is_rhino_like(replace(m, a=m.a * 0))


@pytest.mark.parametrize("n", [1, 128, 300])
def test_one_seed_passed_once_equals_it_per_sample(monkeypatch, rhino, n):
    """One seed for all targets (handed to the kernel once) against the same seed
    repeated for every target: the same bits, the padded last block included; shape
    (1, 5) as (5,); a seed of the wrong length is the dispatcher's InputError."""
    monkeypatch.setenv(_native.ENV_SWITCH, "1")
    rng = np.random.default_rng(800 + n)
    _, X = mixed_targets(rhino, rng, n)
    s = np.array([0.3, -0.5, 1.0, 0.2, 3.5])
    one = rhino_ik(rhino, X, seed=s)
    every = rhino_ik(rhino, X, seed=np.tile(s, (n, 1)))
    row = rhino_ik(rhino, X, seed=s[None])
    for f in EXACT_FIELDS:
        np.testing.assert_array_equal(getattr(one, f), getattr(every, f), err_msg=f)
        np.testing.assert_array_equal(getattr(one, f), getattr(row, f), err_msg=f)
    with pytest.raises(InputError, match=r"seed must have shape \(5,\) or"):
        rhino_ik(rhino, X, seed=np.zeros((n + 1, 5)))


def test_first_branches_equal_the_four_forced_branches(monkeypatch, rhino):
    """first_branches (the four branches at one pose in one kernel call, per-sample forced
    branches) against rhino_ik with each branch forced: the same bits, for reachable and
    unreachable poses, near and far seeds; None where the kernel would leave the pose to
    numpy (the base axis) and with the compiled kernels off."""
    monkeypatch.setenv(_native.ENV_SWITCH, "1")
    rng = np.random.default_rng(900)
    q, X = mixed_targets(rhino, rng, 200)
    for k in range(len(X)):
        seed = q[k] + rng.normal(0, 2.0, 5) if k % 2 else rng.uniform(-7, 7, 5)
        got = ik_rhino.first_branches(rhino, X[k], seed)
        assert got is not None and got.shape == (4, 5)
        for b in range(4):
            want = rhino_ik(rhino, X[k], seed=seed, branch=b, validate=False).q[0]
            np.testing.assert_array_equal(got[b], want)
    on_axis = X[0].copy()
    on_axis[:2, 3] = 0.0
    assert ik_rhino.first_branches(rhino, on_axis, q[0]) is None
    monkeypatch.setenv(_native.ENV_SWITCH, "0")
    assert ik_rhino.first_branches(rhino, X[0], q[0]) is None


@pytest.mark.parametrize("check", [True, False])
@pytest.mark.parametrize("n", [1, 41, 300])
def test_forced_branches_equal_separate_calls(monkeypatch, rhino, n, check):
    """forced_branches (a branch per target, one kernel call) against rhino_ik with that
    branch forced, all the targets of each branch together: every field the same bits;
    bad branch indices are an InputError; no compiled kernels: None. Without the FK
    check the pose errors are NaN and ok False, all else the same."""
    monkeypatch.setenv(_native.ENV_SWITCH, "1")
    rng = np.random.default_rng(950 + n)
    q, X = mixed_targets(rhino, rng, n)
    b = rng.integers(0, 4, n)
    seed = rng.uniform(-4, 4, 5)
    got = ik_rhino.forced_branches(rhino, X, seed, b, check=check)
    assert got is not None and len(got) == n
    if not check:
        assert np.isnan(got.pos_error).all() and np.isnan(got.rot_error).all()
        assert not got.ok.any()
    same = ("q", "reachable", "reach_excess", "orientation_off", "within_limits", "branch",
            "converged", "iterations") + (() if not check else ("ok", "pos_error",
                                                                 "rot_error"))
    np.testing.assert_array_equal(got.branch, b)
    for k in range(4):
        sel = np.flatnonzero(b == k)
        if not len(sel):
            continue
        want = rhino_ik(rhino, X[sel], seed=seed, branch=k, validate=False)
        for f in same:
            np.testing.assert_array_equal(getattr(got, f)[sel], getattr(want, f), err_msg=f)
    one = ik_rhino.forced_branches(rhino, X, seed, 2, check=check)
    want = rhino_ik(rhino, X, seed=seed, branch=2, validate=False)
    for f in same:
        np.testing.assert_array_equal(getattr(one, f), getattr(want, f), err_msg=f)
    with pytest.raises(InputError, match="indices 0-3"):
        ik_rhino.forced_branches(rhino, X, seed, np.full(n, 4))
    with pytest.raises(InputError, match="indices 0-3"):
        ik_rhino.forced_branches(rhino, X, seed, -1)
    bad = X.copy()
    bad[n // 2, 0, 1] = np.nan          # a non-finite target: left to rhino_ik (None)
    assert ik_rhino.forced_branches(rhino, bad, seed, b, check=check) is None
    monkeypatch.setenv(_native.ENV_SWITCH, "0")
    assert ik_rhino.forced_branches(rhino, X, seed, b) is None


@pytest.mark.parametrize("seeds", ["one", "per sample", "none"])
def test_long_paths_in_blocks_on_two_threads_equal_one_call_bit_for_bit(monkeypatch, general,
                                                                         seeds):
    # more samples than ik_rhino.IK_BLOCK: blocks on the pool, every pointer moved to its
    # block's first sample; the results the same bits as one call on one thread (and a
    # forced branch per sample, the planner's branch choice, too)
    rng = np.random.default_rng(7)
    N = ik_rhino.IK_BLOCK + 3 * 128 + 37
    q = random_q(general, rng, N)
    X = forward_kinematics(general, q)
    seed = {"one": q[0] + 0.1, "per sample": q + 0.05, "none": None}[seeds]
    kw = {} if seed is None else {"seed": seed}
    monkeypatch.setenv("COOPSIM_THREADS", "1")
    one = rhino_ik(general, X, **kw)
    monkeypatch.setenv("COOPSIM_THREADS", "2")
    two = rhino_ik(general, X, **kw)
    for f in EXACT_FIELDS + FLOAT_FIELDS:
        np.testing.assert_array_equal(getattr(two, f), getattr(one, f), err_msg=f)
    branches = rng.integers(0, 4, N)
    monkeypatch.setenv("COOPSIM_THREADS", "1")
    b1 = ik_rhino.forced_branches(general, X, q[0], branches)
    monkeypatch.setenv("COOPSIM_THREADS", "2")
    b2 = ik_rhino.forced_branches(general, X, q[0], branches)
    assert (b1 is None) == (b2 is None)
    if b1 is not None:
        for f in EXACT_FIELDS + FLOAT_FIELDS:
            np.testing.assert_array_equal(getattr(b2, f), getattr(b1, f), err_msg=f)


@pytest.mark.parametrize("start,count", [(0, 5), (120, 20), (250, 50)])
def test_a_forced_branch_is_the_same_in_a_full_block_and_in_the_last_one(monkeypatch, rhino,
                                                                          start, count):
    """One branch forced for all targets: a target solved in a full block of the kernel
    and in the padded last block of a shorter batch gives the same bits (joint values,
    pose errors and flags), for each branch (the last block takes the one-branch stages
    as the full ones do)."""
    monkeypatch.setenv(_native.ENV_SWITCH, "1")
    rng = np.random.default_rng(950 + start)
    q, X = mixed_targets(rhino, rng, 300)
    seed = np.array([0.1, -0.4, 0.9, 0.3, -2.0])
    for b in range(4):
        whole = rhino_ik(rhino, X, seed=seed, branch=b, validate=False)
        part = rhino_ik(rhino, X[start:start + count], seed=seed, branch=b, validate=False)
        sl = slice(start, start + count)
        np.testing.assert_array_equal(part.q, whole.q[sl])
        np.testing.assert_array_equal(part.pos_error, whole.pos_error[sl])
        np.testing.assert_array_equal(part.rot_error, whole.rot_error[sl])
        for f in EXACT_FIELDS:
            np.testing.assert_array_equal(getattr(part, f), getattr(whole, f)[sl], err_msg=f)
        # the branch reported is the forced one
        assert np.all(part.branch == b)
