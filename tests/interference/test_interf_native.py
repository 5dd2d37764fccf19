"""The compiled interference kernel (``_native/interf.c``) against its numpy twin.

The numpy code of :mod:`coopsim.interference.blocks` is itself checked against a dense
all-pairs reference (test_interf_blocks.py, run there with and without the kernel);
here the two are compared directly, bit for bit: the capsule end points from the joint
frames, and every output of the check (per-sample minimum, pair, per-robot minima,
collision links, category minima, witness points, the collisions between samples) on
random plans of the blocked check's test cell, on the shipped examples and on colliding
scenes, for several thresholds and block sizes.
"""

from pathlib import Path

import numpy as np
import pytest
from test_interf_blocks import PUMA, RHINO, _base, _pose, _random_plan

import coopsim.interference.blocks as blocks
import coopsim.interference.pairs as pairs
from coopsim import _native
from coopsim.fileio.model_file import load_model
from coopsim.fileio.task_file import load_task
from coopsim.interference import check_interference, native
from coopsim.interference.geometry import (capsule_layout, object_geometry, pedestal_length,
                                           robot_capsules, tool_offset)
from coopsim.interference.pairs import PairTable
from coopsim.pipeline import plan_task
from coopsim.planning.assemble import plan_from_joint_motion
from coopsim.planning.workcell import ObjectSpec, Obstacle, RobotPlacement, Workcell
from coopsim.robots import joint_frames

EXAMPLES = Path(__file__).resolve().parents[2] / "src" / "coopsim" / "examples"

needs_kernel = pytest.mark.skipif(native._kernel() is None,
                                  reason="compiled interference kernel not built")


_NATIVE_PLAN = blocks.native_plan


def _check(plan, monkeypatch, mode, **kw):
    """The check with the compiled interference kernel (``mode`` "1") or its numpy twin
    ("0"). Only the interference kernel is switched: the joint frames the plan computes
    from ``q`` (compiled forward kinematics, whose last bits may differ from its numpy
    twin's) are the same for both."""
    monkeypatch.setattr(blocks, "native_plan",
                        _NATIVE_PLAN if mode == "1" else (lambda tab: None))
    return check_interference(plan, **kw)


def _assert_identical(a, b, exact=True):
    """Every output of two checks equal (``exact``: bit for bit, else within 1e-12 m)."""
    cmp = np.testing.assert_array_equal if exact else (
        lambda x, y: np.testing.assert_allclose(x, y, rtol=0, atol=1e-12))
    cmp(a.min_distance, b.min_distance)
    np.testing.assert_array_equal(a.pair, b.pair)
    cmp(a.per_robot_min, b.per_robot_min)
    np.testing.assert_array_equal(a.in_collision, b.in_collision)
    for x, y in zip(a.collision_links, b.collision_links):
        np.testing.assert_array_equal(x, y)
    assert a.pair_names == b.pair_names
    assert set(a.categories) == set(b.categories)
    for name, ev in a.categories.items():
        other = b.categories[name]
        assert (ev.sample, ev.pair, ev.time) == (other.sample, other.pair, other.time), name
        assert ev.value == pytest.approx(other.value, rel=0, abs=0 if exact else 1e-12)
    assert a.min_clearance == b.min_clearance
    assert a.first_collision == b.first_collision
    assert a.worst_collision == b.worst_collision
    np.testing.assert_allclose(a.witness, b.witness, rtol=0, atol=1e-12, equal_nan=True)
    assert a.between == b.between
    assert a.n_between_evaluated == b.n_between_evaluated


def _kernel_counts(monkeypatch):
    """Counts of the pairs the kernel evaluated (all plans), for asserting that it ran
    (the kept pair tables are forgotten: each check builds its kernel tables anew)."""
    pairs.clear_tables()
    made = []
    orig = native.NativePlan.__init__

    def init(self, *a):
        orig(self, *a)
        made.append(self)

    monkeypatch.setattr(native.NativePlan, "__init__", init)
    return lambda: sum(int(n.counts[0]) for n in made)


@needs_kernel
@pytest.mark.parametrize("model_name", ["rhino_xr3", "puma560", "ur5e", "kr6_r700"])
def test_capsule_ends_and_grasp_skips_from_the_kernel_equal_numpy_bit_for_bit(model_name):
    # DH (standard), folded wrists ("far" capsules), a pedestal, a tool; URDF arms with
    # capsules fitted to their collision shapes
    m = load_model(model_name)
    rng = np.random.default_rng(1)
    X_RB = np.eye(4)
    X_RB[:3, 3] = (0.1, -0.2, 0.4)
    rp = RobotPlacement("r", m, X_RB, np.eye(4), np.zeros(m.n), np.zeros(m.n))
    obj = ObjectSpec("part", 1.0, np.eye(3) * 1e-3, "cylinder", np.array([0.03, 0.2]),
                     np.eye(4))
    wc = Workcell("one", [rp], obj, floor_z=0.0)
    lay = capsule_layout(m, pedestal_length(m, X_RB, 0.0))
    tab = PairTable(wc, [lay], object_geometry(obj), True)
    nat = native.plan_for(tab)
    b = 257
    q = rng.uniform(m.q_min, m.q_max, size=(b, m.n))
    fr = X_RB @ joint_frames(m, q)
    X = np.stack([np.eye(4)] * b)
    X[:, :3, 3] = rng.normal(size=(b, 3))
    st = blocks._BlockState(tab, b, 0.0, [np.zeros((b, lay.n_links), bool)],
                            blocks.CategoryMinima(tab.P), 0)
    # the object's origin (the grasp point: X_PT is the identity) near the tool point
    # at some samples, within the gripper's length at about half of those
    tool = (fr[:, m.n, :3, :3] @ np.asarray(m.X_tool)[:3, 3]) + fr[:, m.n, :3, 3]
    reach = lay.link_length[m.n - 1] + tool_offset(m)
    near = rng.random(b) < 0.5
    X[near, :3, 3] = tool[near] + rng.normal(size=(int(near.sum()), 3)) * reach * 0.6
    grasped = rng.random(b) < 0.3
    P, Q = np.empty((3, b, tab.Kc)), np.empty((3, b, tab.Kc))
    skip = np.full((1, b), 7, np.uint8)
    given = np.full(b, np.inf)                      # the object - floor column's distances
    nat.run(st, [fr], X, [grasped], skip, blocks.CULL_SLACK, P, Q, given=given)
    # the gripper's skip (held, or the tool point within reach of the grasp point)
    want = tab.grasp_skip(0, fr, X, grasped)
    np.testing.assert_array_equal(skip[0], want.astype(np.uint8))
    if reach > 0:                                   # (a gripper of no length is never near)
        assert 0 < np.count_nonzero(want & ~grasped) < np.count_nonzero(near)
    p, q_ = robot_capsules(m, fr, lay)
    assert {"far", "base", "tool"} & set(lay.kind)
    np.testing.assert_array_equal(P[:, :, :lay.n_capsules], p.transpose(2, 0, 1))
    np.testing.assert_array_equal(Q[:, :, :lay.n_capsules], q_.transpose(2, 0, 1))
    # the object's capsule (the cylinder's axis) from the object pose
    np.testing.assert_array_equal(P[:, :, -1].T, X[:, :3, 2] * -0.1 + X[:, :3, 3])
    np.testing.assert_array_equal(Q[:, :, -1].T, X[:, :3, 2] * 0.1 + X[:, :3, 3])


@needs_kernel
@pytest.mark.parametrize("shape", ["box", "cylinder"])
@pytest.mark.parametrize("seed", [0, 1, 2, 3])
@pytest.mark.parametrize("thr", [0.0, 0.04])
def test_random_plans_compiled_equal_numpy(monkeypatch, shape, seed, thr):
    plan = _random_plan(shape, N=200, seed=seed, spread=1.0 if seed < 3 else 2.0)
    ran = _kernel_counts(monkeypatch)
    monkeypatch.setattr(blocks, "SAMPLE_BLOCK", 61)
    a = _check(plan, monkeypatch, "1", clearance=thr, continuous=False)
    assert ran() > 0
    b = _check(plan, monkeypatch, "0", clearance=thr, continuous=False)
    _assert_identical(a, b)
    assert a.in_collision.any() or thr == 0.0


@needs_kernel
def test_obstacle_boxes_and_no_self_check(monkeypatch):
    # three boxes around the robots (one tilted), self collision off
    plan = _random_plan("box", N=150, seed=9)
    wc = plan.workcell
    rng = np.random.default_rng(2)
    for k in range(2):
        X = np.eye(4)
        X[:3, 3] = rng.uniform(-0.4, 0.6, 3)
        wc.obstacles.append(Obstacle(f"box{k}", X, np.array([0.05, 0.2, 0.1])))
    for thr in (0.0, 0.05):
        a = _check(plan, monkeypatch, "1", clearance=thr, self_collision=False,
                   continuous=False)
        b = _check(plan, monkeypatch, "0", clearance=thr, self_collision=False,
                   continuous=False)
        _assert_identical(a, b)
    assert any(n.startswith("obstacle:box") for pair in a.pair_names for n in pair)


@needs_kernel
@pytest.mark.parametrize("name", ["paper_example1", "three_robots", "mixed_cell"])
def test_shipped_examples_compiled_equal_numpy_with_the_continuous_check(monkeypatch, name):
    plan = plan_task(load_task(EXAMPLES / f"{name}.yaml"), interference=False, dynamics=False)
    clearance = 0.0
    for _ in range(2):     # then 5 mm above the smallest: collisions at and between samples
        ran = _kernel_counts(monkeypatch)
        a = _check(plan, monkeypatch, "1", clearance=clearance)
        assert ran() > 0
        b = _check(plan, monkeypatch, "0", clearance=clearance)
        _assert_identical(a, b)
        clearance = a.min_clearance.value + 0.005
    assert a.in_collision.any()


@needs_kernel
def test_floor_pairs_of_links_far_above_it_are_skipped_by_their_motion_bound(monkeypatch):
    """A link's height above the floor changes no more than its ends move: the kernel
    looks at its floor pair again only when that motion could bring it down to what the
    outputs need, so over Example 1 it evaluates fewer pairs exactly than there are
    floor pairs alone (each robot's closest pair, its hint, every sample); the result
    is the numpy twin's, which evaluates every floor pair at every sample."""
    plan = plan_task(load_task(EXAMPLES / "paper_example1.yaml"), interference=False,
                     dynamics=False)
    ran = _kernel_counts(monkeypatch)
    a = _check(plan, monkeypatch, "1", continuous=False)
    tab = pairs.pair_table(plan.workcell, True)
    floor = sum(len(g.cols) for g in tab.groups if g.kind == "plane")
    N = len(plan.t)
    assert floor >= 2 * len(plan.robots) and ran() > 0
    assert ran() < floor * N
    b = _check(plan, monkeypatch, "0", continuous=False)
    _assert_identical(a, b)


@needs_kernel
def test_blocks_on_two_threads_cull_against_each_others_category_minima(monkeypatch):
    """A block on a thread of its own starts with no category minima of its own; the
    blocks that run at the same time share theirs (the kernel's cat_bound), so that two
    threads evaluate about as many pairs exactly as one (without it, 1.23x as many on
    Example 1 at 1 kHz); the result is the one-thread result."""
    import dataclasses

    task = load_task(EXAMPLES / "paper_example1.yaml")
    plan = plan_task(dataclasses.replace(task, rate=1000.0), interference=False,
                     dynamics=False)
    assert len(plan.t) >= 2 * blocks.THREAD_MIN_SAMPLES
    got = {}
    for k in ("1", "2"):
        monkeypatch.setenv("COOPSIM_THREADS", k)
        ran = _kernel_counts(monkeypatch)
        got[k] = (_check(plan, monkeypatch, "1", continuous=False), ran())
    _assert_identical(got["1"][0], got["2"][0])
    assert 0 < got["2"][1] <= 1.1 * got["1"][1]


@needs_kernel
def test_colliding_scene_robots_through_each_other(monkeypatch):
    # two Rhinos whose bases stand 20 cm apart: their arms pass through each other; the
    # object (a box) is carried through the second robot's links
    m = load_model("rhino_xr3")
    N = 120
    rng = np.random.default_rng(5)
    bases = []
    for i, y in enumerate((0.0, 0.2)):
        X = np.eye(4)
        X[:3, 3] = (0.0, y, 0.02)
        bases.append(X)
    robots = [RobotPlacement(f"r{i}", m, X, np.eye(4), np.zeros(m.n), np.zeros(m.n))
              for i, X in enumerate(bases)]
    obj = ObjectSpec("bar", 1.0, np.eye(3) * 1e-3, "box", np.array([0.03, 0.3, 0.03]),
                     np.eye(4))
    wc = Workcell("crowd", robots, obj, floor_z=0.0)
    t = np.arange(N) * 0.01
    q = [np.linspace(m.q_min * 0.5, m.q_max * 0.5, N) + 0.01 * rng.normal(size=(N, m.n))
         for _ in robots]
    X_RP = np.stack([np.eye(4)] * N)
    X_RP[:, :3, 3] = np.column_stack([np.full(N, 0.15), np.linspace(-0.2, 0.4, N),
                                      np.full(N, 0.2)])
    plan = plan_from_joint_motion(wc, t, q, X_RP=X_RP,
                                  grasped=np.zeros((N, 2), dtype=bool))
    a = _check(plan, monkeypatch, "1", clearance=0.01)
    b = _check(plan, monkeypatch, "0", clearance=0.01)
    _assert_identical(a, b)
    assert a.min_clearance.value < 0 and a.in_collision.all(axis=0).any()
    assert "robot-robot" in a.categories and a.categories["robot-robot"].value < 0


def test_switched_off_runs_numpy(monkeypatch):
    plan = _random_plan("box", N=40, seed=1)
    ran = _kernel_counts(monkeypatch)
    monkeypatch.setenv("COOPSIM_NATIVE", "0")
    check_interference(plan, continuous=False)
    assert ran() == 0
    assert blocks.native_plan(PairTable(plan.workcell, [
        capsule_layout(rp.model) for rp in plan.workcell.robots],
        object_geometry(plan.workcell.object), True)) is None


@pytest.mark.parametrize("mode", ["1", "0"])
def test_progress_counts_samples_up_to_the_total(monkeypatch, mode):
    plan = _random_plan("box", N=300, seed=2)
    monkeypatch.setattr(blocks, "SAMPLE_BLOCK", 64)
    seen = []
    monkeypatch.setenv("COOPSIM_NATIVE", mode)
    res = check_interference(plan, progress=lambda done, total: seen.append((done, total)))
    done = [d for d, _ in seen]
    assert {tot for _, tot in seen} == {300}
    assert done == sorted(done) and len(set(done)) == len(done) and done[-1] == 300
    assert len(done) >= 300 // 64
    assert res.min_clearance is not None


@pytest.mark.parametrize("threads", ["1", "2"])
def test_plan_task_passes_the_interference_progress_on(monkeypatch, threads):
    monkeypatch.setattr(blocks, "SAMPLE_BLOCK", 500)
    monkeypatch.setenv("COOPSIM_THREADS", threads)
    seen = []
    plan = plan_task(load_task(EXAMPLES / "paper_example1.yaml"), dynamics=False,
                     stage_progress=lambda stage, done, total: seen.append((stage, done, total)))
    mine = [(d, t) for s, d, t in seen if s == "interference"]
    N = len(plan.t)
    if threads == "1" or _native.library() is None:
        assert len(mine) == -(-N // 500)             # one call per block
    else:
        # the samples checked while planning (interference.stream) in one call, then
        # the check's own blocks
        m = mine[0][0]
        assert 0 < m <= N and len(mine) == 1 + -(-(N - m) // 500)
    assert [d for d, _ in mine] == sorted({d for d, _ in mine}) and mine[-1] == (N, N)
    assert {t for _, t in mine} == {N}


@needs_kernel
@pytest.mark.parametrize("model_name", ["rhino_xr3", "puma560", "ur5e"])
def test_motion_bounds_compiled_equal_numpy_bit_for_bit(monkeypatch, model_name):
    # the largest link motion per interval (robot_motion) and the object's (object_motion)
    # from the compiled pass and from numpy; a prismatic joint (a slider) too
    from coopsim.interference import continuous
    m = load_model(model_name)
    rng = np.random.default_rng(3)
    lay = capsule_layout(m)
    L = continuous.lever_arms(m, lay)
    q = rng.uniform(m.q_min, m.q_max, size=(501, m.n))
    q[100:200] = q[100]                              # standing still: zero motion
    got = continuous.robot_motion(m, L, q)
    assert got.shape == (500,) and np.all(got[100:199] == 0.0) and np.all(got[:99] > 0)
    monkeypatch.setenv("COOPSIM_NATIVE", "0")
    want = continuous.robot_motion(m, L, q)
    np.testing.assert_array_equal(want, continuous.link_motion(m, L, q).max(axis=1))
    np.testing.assert_array_equal(got, want)
    monkeypatch.delenv("COOPSIM_NATIVE")
    rev = np.asarray(m.is_revolute, dtype=bool).copy()
    rev[1] = False
    got_s = _motion_with(continuous, m, L, q, rev, native=True, monkeypatch=monkeypatch)
    want_s = _motion_with(continuous, m, L, q, rev, native=False, monkeypatch=monkeypatch)
    np.testing.assert_array_equal(got_s, want_s)
    # against the sum written out: a revolute joint's step times its lever arm, a
    # prismatic one's step for each link from its own on
    dq = np.abs(np.diff(q, axis=0))
    ref = [max(sum(dq[k, i] * L[i, j] if rev[i] else (dq[k, i] if i <= j else 0.0)
                   for i in range(m.n)) for j in range(m.n + 1)) for k in range(0, 500, 7)]
    np.testing.assert_allclose(got_s[::7], ref, rtol=1e-14, atol=0)
    assert not np.allclose(got_s, got)
    # the object: random rotations and steps, and at rest
    from scipy.spatial.transform import Rotation
    X = np.tile(np.eye(4), (400, 1, 1))
    X[:, :3, :3] = Rotation.random(400, random_state=5).as_matrix()
    X[:, :3, 3] = rng.normal(size=(400, 3))
    X[200:] = X[200]
    got = continuous.object_motion(X, 0.37)
    monkeypatch.setenv("COOPSIM_NATIVE", "0")
    np.testing.assert_array_equal(got, continuous.object_motion(X, 0.37))
    assert np.all(got[200:] == 0.0) and np.all(got[:199] > 0)


def _motion_with(continuous, m, L, q, rev, native, monkeypatch):
    """robot_motion of ``m`` with joint types ``rev`` (compiled or numpy)."""
    class Model:
        n = m.n
        is_revolute = rev
    if native:
        monkeypatch.delenv("COOPSIM_NATIVE", raising=False)
    else:
        monkeypatch.setenv("COOPSIM_NATIVE", "0")
    return continuous.robot_motion(Model, L, q)


@needs_kernel
def test_object_at_rest_compiled_equals_numpy(monkeypatch):
    from coopsim.interference.check import REST_TOL, object_at_rest
    rng = np.random.default_rng(4)
    X = np.tile(np.eye(4), (300, 1, 1))
    X[:, :3, 3] = rng.normal(size=(300, 3))
    X[:40] = X[0]
    X[-30:] = X[-1]
    X[50] = X[0] + REST_TOL * 0.5                    # within the tolerance of the first
    X[51] = X[0]
    X[51, 1, 2] += 2 * REST_TOL                      # one entry just outside it
    X[52] = X[-1]
    X[52, 3, 3] = np.nan
    got = object_at_rest(X)
    monkeypatch.setenv("COOPSIM_NATIVE", "0")
    want = object_at_rest(X)
    np.testing.assert_array_equal(got, want)
    assert got[:40].all() and got[-30:].all() and got[50] and not got[51] and not got[52]
    assert np.count_nonzero(got) == 71
    assert object_at_rest(np.zeros((0, 4, 4))).shape == (0,)


def _open_by_hand(rob, obj, m, thr):
    """refine's first pass written out per interval: the intervals where some robot clear
    at both ends has (m_a + m_b - D) / 2 < thr, D its motion plus the fastest body's
    (any NaN among the bodies' motions makes every bound NaN: not open)."""
    out = []
    for k in range(rob.shape[1]):
        vals = list(rob[:, k]) + [obj[k]]
        f = np.nan if any(np.isnan(vals)) else max(vals)
        if any(m[r, k] >= thr and m[r, k + 1] >= thr
               and 0.5 * ((m[r, k] + m[r, k + 1]) - (rob[r, k] + f)) < thr
               for r in range(rob.shape[0])):
            out.append(k)
    return out


@needs_kernel
@pytest.mark.parametrize("n_r", [1, 2, 3])
def test_open_intervals_compiled_equal_numpy(monkeypatch, n_r):
    """refine's first pass (which intervals it halves) in C and in numpy: the same
    intervals as the pass written out, with NaN and infinite motions and distances, and
    bounds exactly at the threshold; the distances as the view refine gets (a row
    stride larger than the row, the plan's first samples only)."""
    from coopsim.interference import continuous
    rng = np.random.default_rng(11 + n_r)
    N = 3000
    full = rng.uniform(0.0, 0.3, size=(n_r, N + 7))
    full[:, 5:40] = 0.001                       # in collision: never open
    m = full[:, :N]                             # a view: row stride N + 7
    rob = rng.uniform(0.0, 0.2, size=(n_r, N - 1))
    obj = rng.uniform(0.0, 0.2, size=N - 1)
    rob[0, 100] = np.nan
    obj[200] = np.nan
    rob[-1, 300] = np.inf
    m[0, 400] = np.nan
    m[-1, 500] = np.inf
    m[:, 600:602] = 0.05
    rob[:, 600] = 0.0
    obj[600] = 0.02                            # the bound 0.5 (0.1 - 0.02) = 0.04 = thr
    rob[:, 700] = -0.0
    obj[700] = 0.0
    thr = 0.04
    got = continuous._open_intervals(rob, obj, m, thr)
    monkeypatch.setenv("COOPSIM_NATIVE", "0")
    want = continuous._open_intervals(rob, obj, m, thr)
    np.testing.assert_array_equal(got, want)
    assert got.dtype == want.dtype == np.int64 or got.dtype.kind == want.dtype.kind == "i"
    assert list(got) == _open_by_hand(rob, obj, m, thr)
    assert 0 < len(got) < N - 1 and 100 not in got and 200 not in got and 600 not in got
    monkeypatch.delenv("COOPSIM_NATIVE")
    # the motions where they are given per interval: the values refine's later passes use
    k = np.asarray(got)
    D = continuous._motion_at(rob, obj, k)
    whole = rob + np.maximum(rob.max(axis=0), obj)[None, :]
    np.testing.assert_array_equal(D, whole[:, k])


@needs_kernel
def test_box_object_floor_distances_compiled_equal_numpy_bit_for_bit(monkeypatch):
    """The box object's distances to the floor (the check's object - floor column): the
    compiled pass against box_plane_distance and _resting in numpy, bit for bit, on
    random rotations and heights; a resting sample above the floor gets inf, a resting
    one that penetrates keeps its depth, a NaN entry stays NaN; and the lowest corner's
    height by brute force over the eight corners."""
    from scipy.spatial.transform import Rotation

    from coopsim.interference.solids import _CORNERS
    rng = np.random.default_rng(8)
    N = 700
    X = np.tile(np.eye(4), (N, 1, 1))
    X[:, :3, :3] = Rotation.random(N, random_state=9).as_matrix()
    X[:, :3, 3] = rng.normal(scale=0.2, size=(N, 3))
    h = np.array([0.12, 0.05, 0.3])
    X[600, 2, 1] = np.nan
    rest = rng.random(N) < 0.3
    rest[600] = True

    class St:                        # what _object_floor reads of a block's state
        pass
    st = St()
    st.tab = type("Tab", (), {})()
    st.tab.obj = type("Obj", (), {"kind": "box", "half_extents": h})()
    st.tab.floor_z = -0.05
    st.rest = rest
    got = blocks._object_floor(st, X)
    # without rest flags (NULL): box_plane_distance alone
    from coopsim.interference.solids import box_plane_distance
    fn, P = native.box_floor_kernel(), _native.ptr
    Xc = np.ascontiguousarray(X)
    bare = np.empty(N)
    assert fn(N, P(Xc), P(h), st.tab.floor_z, None, P(bare)) == 0
    np.testing.assert_array_equal(bare, box_plane_distance(X[:, :3, :3], X[:, :3, 3], h,
                                                           st.tab.floor_z))
    monkeypatch.setenv("COOPSIM_NATIVE", "0")
    assert native.box_floor_kernel() is None
    want = blocks._object_floor(st, X)
    np.testing.assert_array_equal(got, want)
    corners = np.einsum("nij,cj->nci", X[:, :3, :3], _CORNERS * h) + X[:, None, :3, 3]
    low = corners[:, :, 2].min(axis=1) - st.tab.floor_z
    ok = np.isfinite(low)
    shown = np.where(rest & (low >= 0.0), np.inf, low)
    np.testing.assert_allclose(got[ok], shown[ok], rtol=0, atol=1e-15)
    assert np.isnan(got[600])
    pen = rest & ok & (low < 0.0)
    assert pen.sum() > 20 and np.all(got[pen] < 0.0)
    assert np.all(np.isinf(got[rest & ok & (low >= 0.0)]))


@needs_kernel
def test_object_at_rest_with_the_ends_given_compiled_equals_numpy(monkeypatch):
    """A part of the plan's poses with the plan's first and last given (the interference
    stream's rest flags): the compiled pass against the numpy one, and against the flags
    of the whole plan; ends not of shape (4, 4) fall back to numpy's broadcasting."""
    from coopsim.interference.check import REST_TOL, object_at_rest
    rng = np.random.default_rng(5)
    X = np.tile(np.eye(4), (400, 1, 1))
    X[:, :3, 3] = rng.normal(size=(400, 3))
    X[:60] = X[0]
    X[-50:] = X[-1]
    X[200] = X[0] + REST_TOL * 0.5
    X[201] = X[-1]
    X[201, 2, 0] += 2 * REST_TOL
    part = X[150:380]
    got = object_at_rest(part, X[0], X[-1])
    got_first = object_at_rest(part, X[0])             # the part's own last
    monkeypatch.setenv("COOPSIM_NATIVE", "0")
    want = object_at_rest(part, X[0], X[-1])
    np.testing.assert_array_equal(got, want)
    np.testing.assert_array_equal(got_first, object_at_rest(part, X[0]))
    np.testing.assert_array_equal(got, object_at_rest(X)[150:380])
    assert got[50] and not got[51] and got[-1] and np.count_nonzero(got) == 31
    assert not np.array_equal(got, object_at_rest(part))    # the part's own ends differ


@needs_kernel
@pytest.mark.parametrize("name", ["paper_example1", "mixed_cell"])
def test_frames_computed_in_the_kernel_equal_frames_given(monkeypatch, name):
    """The plan's own joint frames, computed by the interference kernel from q (its FK
    tables: check.PlanFrames.fk_rows), give every output the frames computed in Python
    and passed in give, bit for bit; blocks not a multiple of the kernel's 64 samples."""
    from coopsim.interference import check as check_mod
    plan = plan_task(load_task(EXAMPLES / f"{name}.yaml"), interference=False, dynamics=False)
    monkeypatch.setattr(blocks, "SAMPLE_BLOCK", 333)
    src = check_mod.PlanFrames(list(plan.workcell.robots), [tr.q for tr in plan.robots])
    rows = src.fk_rows(5, 50)
    assert np.all(rows[:, 3] > 0)                       # every arm's frames in the kernel
    for i, tr in enumerate(plan.robots):
        np.testing.assert_array_equal(src(i, 5, 50), plan.joint_frames(i, 5, 50))
    seen = []
    orig = check_mod.PlanFrames.fk_rows
    monkeypatch.setattr(check_mod.PlanFrames, "fk_rows",
                        lambda self, lo, hi: seen.append(lo) or orig(self, lo, hi))
    a = _check(plan, monkeypatch, "1", clearance=0.01)
    assert seen                                         # the kernel computed them
    given = [np.asarray(plan.joint_frames(i)) for i in range(len(plan.robots))]
    monkeypatch.setattr(check_mod, "_frames_as_checked",
                        lambda plan, frames: blocks.frame_source(given))
    b = _check(plan, monkeypatch, "1", clearance=0.01)
    _assert_identical(a, b)


@needs_kernel
@pytest.mark.parametrize("name,rate,thr", [("paper_example1", 2000.0, 0.0),
                                           ("paper_example1", 2000.0, 0.05),
                                           ("two_ur5e_tray", 1500.0, 0.045),
                                           ("mixed_cell", 1000.0, 0.02)])
def test_long_smooth_plans_compiled_equal_numpy(monkeypatch, name, rate, thr):
    """Plans of many small steps, where the kernel leaves columns asleep for many samples
    (wake_at: the motion since a bound skipped them is a small part of their margin):
    every output equal to the numpy twin's, which looks at every column each sample, bit
    for bit; with a clearance that some samples go below (robots closing in slowly), and
    blocks of the default size and of an odd one."""
    import dataclasses
    task = dataclasses.replace(load_task(EXAMPLES / f"{name}.yaml"), rate=rate)
    plan = plan_task(task, interference=False, dynamics=False)
    ran = _kernel_counts(monkeypatch)
    a = _check(plan, monkeypatch, "1", clearance=thr, continuous=False)
    assert ran() > 0
    b = _check(plan, monkeypatch, "0", clearance=thr, continuous=False)
    _assert_identical(a, b)
    if thr:
        assert a.in_collision.any() and not a.in_collision.all()
    monkeypatch.setattr(blocks, "SAMPLE_BLOCK", 1237)
    _assert_identical(_check(plan, monkeypatch, "1", clearance=thr, continuous=False), b)


def _smooth_plan(seed, N=4000, spread=1.0):
    """The arms of _random_plan on smooth joint motions (sines), the object still."""
    rng = np.random.default_rng(seed)
    models = [RHINO, RHINO, PUMA]
    bases = [_base(0.0, (0.0, 0.0, 0.0)), _base(np.pi, (0.55 * spread, 0.05, 0.0)),
             _base(np.pi / 2, (0.3, -0.75 * spread, -0.3))]
    obj = ObjectSpec("part", 1.0, np.eye(3) * 1e-3, "box", np.array([0.06, 0.3, 0.04]),
                     _pose(rng, (0.3, 0.0, 0.2), 0.0))
    robots = [RobotPlacement(f"r{i + 1}", m, X, _pose(rng, (0.0, 0.0, 0.0), 0.1),
                             np.zeros(m.n), np.zeros(m.n)) for i, (m, X) in enumerate(zip(models, bases))]
    obstacles = [Obstacle("crate", _pose(rng, (0.3, 0.4 * spread, 0.1), 0.0, angle=1.0),
                          np.array([0.1, 0.08, 0.1]))]
    wc = Workcell("smooth", robots, obj, floor_z=0.02, obstacles=obstacles)
    t = np.arange(N) * 0.001
    q = []
    for m in models:
        mid = 0.5 * (m.q_min + m.q_max)
        amp = 0.5 * (m.q_max - m.q_min) * rng.uniform(0.2, 0.9, m.n)
        w = rng.uniform(0.5, 6.0, m.n)
        ph = rng.uniform(0, 2 * np.pi, m.n)
        q.append(mid + amp * np.sin(w * t[:, None] + ph))
    X_RP = np.stack([_pose(rng, (0.3, 0.0, 0.25), 0.25)] * N)
    grasped = np.zeros((N, 3), bool)
    return plan_from_joint_motion(wc, t, q, X_RP=X_RP, grasped=grasped)


@needs_kernel
@pytest.mark.parametrize("seed", range(8))
@pytest.mark.parametrize("thr", [0.0, 0.03])
def test_smooth_random_motions_compiled_equal_numpy(monkeypatch, seed, thr):
    """Three arms swinging through their ranges (sines of random speeds and phases) at
    1 kHz: pairs close in and move apart at many speeds while columns sleep (wake_at);
    every output equal to the numpy twin's. (Waking columns twice as late as wake_at
    does fails here.)"""
    plan = _smooth_plan(seed, spread=1.0 if seed % 2 else 0.8)
    a = _check(plan, monkeypatch, "1", clearance=thr, continuous=False)
    b = _check(plan, monkeypatch, "0", clearance=thr, continuous=False)
    _assert_identical(a, b)



@needs_kernel
@pytest.mark.parametrize("block", [63, 64, 65, 129, 1000])
def test_blocks_across_the_kernels_tiles_compiled_equal_numpy(monkeypatch, block):
    """The kernel does the capsules, steps and sleeping columns 64 samples at a time: a
    block shorter than one tile, exactly one, one sample over, two and a sample, many;
    what carries from tile to tile (each capsule's motion, the block's motion M, the
    columns asleep) gives the numpy twin's outputs. (Dropping the capsules' steps across
    a tile's first sample, or M's carry, or taking a column as asleep through a tile
    from the tile's first M, fails here.)"""
    plan = _smooth_plan(3, spread=0.8)
    monkeypatch.setattr(blocks, "SAMPLE_BLOCK", block)
    ran = _kernel_counts(monkeypatch)
    a = _check(plan, monkeypatch, "1", clearance=0.03, continuous=False)
    assert ran() > 0
    b = _check(plan, monkeypatch, "0", clearance=0.03, continuous=False)
    _assert_identical(a, b)

def _rolling_object_plan(seed, shape, N=3000):
    """One slow arm far from a cylinder (or box) that lies near the floor and tips and
    rolls quickly there: the object - floor distance is every robot's smallest and
    changes with the object's rotation, while the arm's pairs, asleep, barely move."""
    rng = np.random.default_rng(seed)
    size = np.array([0.05, 0.4]) if shape == "cylinder" else np.array([0.05, 0.2, 0.03])
    obj = ObjectSpec("part", 1.0, np.eye(3) * 1e-3, shape, size, np.eye(4))
    robots = [RobotPlacement("r1", RHINO, _base(0.0, (0.0, 0.0, 0.0)), np.eye(4),
                             np.zeros(RHINO.n), np.zeros(RHINO.n))]
    wc = Workcell("rolling", robots, obj, floor_z=0.0)
    t = np.arange(N) * 0.001
    mid = 0.5 * (RHINO.q_min + RHINO.q_max)
    q = [mid + 0.05 * np.sin(0.3 * t[:, None] + rng.uniform(0, 6, RHINO.n))]
    a = 1.2 * np.sin(7.0 * t + rng.uniform(0, 6))          # tipping about x
    b = 3.0 * t                                             # rolling about its axis
    X = np.tile(np.eye(4), (N, 1, 1))
    ca, sa, cb, sb = np.cos(a), np.sin(a), np.cos(b), np.sin(b)
    X[:, 1, 1], X[:, 1, 2], X[:, 2, 1], X[:, 2, 2] = ca, -sa, sa, ca
    Rz = np.tile(np.eye(3), (N, 1, 1))
    Rz[:, 0, 0], Rz[:, 0, 1], Rz[:, 1, 0], Rz[:, 1, 1] = cb, -sb, sb, cb
    X[:, :3, :3] = X[:, :3, :3] @ Rz
    X[:, :3, 3] = [0.9, 0.6, 0.26]
    return plan_from_joint_motion(wc, t, q, X_RP=X, grasped=np.zeros((N, 1), bool))


@needs_kernel
@pytest.mark.parametrize("shape", ["cylinder", "box"])
@pytest.mark.parametrize("seed", range(3))
def test_an_object_rolling_at_the_floor_compiled_equal_numpy(monkeypatch, shape, seed):
    """A cylinder or a box tipping and rolling at the floor beside a slow arm: every
    output the numpy twin's. (The object - floor column changes with the object's whole
    motion, which the kernel's motion sum holds only for a box object, so columns sleep
    only there; this scene does not make a sleeping column the smallest - the arm's own
    floor pairs are - so it checks the rest of the rolling object's path, not that.)"""
    plan = _rolling_object_plan(seed, shape)
    a = _check(plan, monkeypatch, "1", continuous=False)
    b = _check(plan, monkeypatch, "0", continuous=False)
    _assert_identical(a, b)


@pytest.mark.skipif(not _native.available(), reason="compiled kernels not built")
def test_the_kept_kernel_answer_still_follows_the_switch_and_the_library(monkeypatch):
    """native._kernel keeps its answer per loaded library: COOPSIM_NATIVE=0 still turns
    the compiled check off at once, and a library loaded again (another object) is
    looked at again, not answered from the last one."""
    monkeypatch.setenv("COOPSIM_NATIVE", "1")
    fn = native._kernel()
    assert fn is not None and native._kernel() is fn
    monkeypatch.setenv("COOPSIM_NATIVE", "0")
    assert native._kernel() is None and native.rest_kernel() is None
    monkeypatch.setenv("COOPSIM_NATIVE", "1")
    assert native._kernel() is fn
    # looked up again (nothing kept) while the switch reads 0 at the lookup's own second
    # read: the kept answer is still the kernel, not a None kept for good
    monkeypatch.setattr(native, "_checked", (None, None))
    monkeypatch.setattr(_native, "kernel", lambda *a, **k: None)
    assert native._kernel() is fn
    # a library object the kernel was not looked up in: asked again (here: one without
    # the interference kernels, so None)
    class NoInterf:
        pass
    monkeypatch.setattr(_native, "library", lambda: NoInterf())
    assert native._kernel() is None
