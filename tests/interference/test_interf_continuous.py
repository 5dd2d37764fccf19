"""Continuous checking: collisions between samples, against dense re-sampling.

The reference is the same motion (joints linear in time between the samples, the
object along the straight line) planned again at a much higher rate and checked at
its samples only.
"""

import dataclasses

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from coopsim.fileio.model_file import load_model
from coopsim.interference import check_interference
from coopsim.interference.continuous import lever_arms, link_motion, object_motion
from coopsim.interference.geometry import capsule_layout, robot_capsules
from coopsim.planning.assemble import plan_from_joint_motion
from coopsim.status import Status
from coopsim.planning.workcell import ObjectSpec, Obstacle, RobotPlacement, Workcell
from coopsim.robots.kinematics import joint_frames

RHINO = load_model("rhino_xr3")
PUMA = load_model("puma560")


def _X(p=(0.0, 0.0, 0.0), yaw=0.0):
    X = np.eye(4)
    X[:3, :3] = Rotation.from_euler("z", yaw).as_matrix()
    X[:3, 3] = p
    return X


def _cell(bases, obstacles=(), models=None, size=(0.03, 0.3, 0.03)):
    models = models or [RHINO] * len(bases)
    obj = ObjectSpec("bar", 1.0, np.eye(3) * 1e-3, "box", np.array(size), _X((0, 0, 3.0)))
    robots = [RobotPlacement(f"robot{i + 1}", m, X, _X((9.0, 9.0, 9.0)), np.zeros(m.n),
                             np.zeros(m.n)) for i, (m, X) in enumerate(zip(models, bases))]
    return Workcell("ccd", robots, obj, floor_z=None, obstacles=list(obstacles))


def _resample(t, q, factor):
    """The motion at ``factor`` times the rate, joints linear between the samples."""
    tf = np.linspace(t[0], t[-1], factor * (len(t) - 1) + 1)
    return tf, np.array([np.interp(tf, t, q[:, j]) for j in range(q.shape[1])]).T


def _wall_plan(rate):
    # the waist turns 90 degrees in 3 s; a 1 cm wall stands at 45 degrees, radially
    # from 25 to 45 cm out, around the arm's height
    wall = Obstacle("wall", _X((0.35 * np.cos(np.pi / 4), 0.35 * np.sin(np.pi / 4), 0.26),
                               np.pi / 4), np.array([0.1, 0.005, 0.05]))
    wc = _cell([np.eye(4)], [wall])
    t = np.linspace(0.0, 3.0, 3 * rate + 1)
    q = np.zeros((len(t), 5))
    q[:, 0] = np.deg2rad(30.0) * t
    return wc, t, q


def test_fast_sweep_through_a_thin_wall_at_1_hz_is_found_between_samples():
    wc, t, q = _wall_plan(rate=1)
    plan = plan_from_joint_motion(wc, t, [q])
    at_samples = check_interference(plan, continuous=False)
    assert at_samples.first_collision is None              # every sample misses the wall
    plan = plan_from_joint_motion(wc, t, [q])
    res = check_interference(plan)
    fc = res.first_collision
    assert fc is not None and fc.between
    assert fc.pair[1] == "obstacle:wall" and fc.pair[0].startswith("robot1.")
    assert fc.sample == 1 and 1.0 < fc.time < 2.0
    # the dense reference: in collision at that time, and its collision starts in the
    # same interval
    tf, qf = _resample(t, q, 1000)
    dense = check_interference(plan_from_joint_motion(wc, tf, [qf]), continuous=False)
    hit = dense.min_distance < 0
    assert np.any(hit)
    first = tf[np.argmax(hit)]
    assert 1.0 < first <= fc.time + 1e-3
    k = int(np.argmin(np.abs(tf - fc.time)))
    assert dense.min_distance[k] < 0.005                   # 1 ms from a colliding time
    # the nearest sample carries the bit; the report says it is between samples
    ks = 1 if fc.time - 1.0 < 0.5 else 2
    assert plan.robots[0].status[ks] & Status.COLLISION
    assert res.in_collision[0, ks]
    lines = res.summary_lines()
    assert any("between samples 1 and 2" in ln for ln in lines)
    assert res.to_dict()["first_collision"]["between_samples"] == [1, 2]


def test_clear_sweep_is_flagged_nowhere_and_costs_no_refinement_at_a_high_rate():
    wc, t, q = _wall_plan(rate=100)
    wc.obstacles[0].X_RO = _X((0.35 * np.cos(2.0), 0.35 * np.sin(2.0), 0.26), 2.0)
    res = check_interference(plan_from_joint_motion(wc, t, [q]))
    assert res.first_collision is None and not res.between
    # at 100 Hz the steps are short: the bound clears almost every interval at once
    assert res.n_between_evaluated < 0.05 * len(t)


def test_bar_thrown_through_a_thin_plate_between_samples():
    # the object jumps 40 cm per sample across a 1 cm plate: no sample touches it
    plate = Obstacle("plate", _X((0.5, 0.0, 0.5)), np.array([0.005, 0.2, 0.2]))
    wc = _cell([_X((0.0, -3.0, 0.0))], [plate])
    N = 4
    X = np.tile(np.eye(4), (N, 1, 1))
    X[:, 0, 3] = [-0.1, 0.3, 0.7, 1.1]
    X[:, 2, 3] = 0.5
    t = np.arange(N, dtype=float)
    plan = plan_from_joint_motion(wc, t, [np.zeros((N, 5))], X_RP=X)
    assert check_interference(plan, continuous=False).first_collision is None
    res = check_interference(plan_from_joint_motion(wc, t, [np.zeros((N, 5))], X_RP=X))
    fc = res.first_collision
    assert fc.between and fc.pair == ("object", "obstacle:plate") and fc.sample == 1
    # the bar's x extent [x - 0.015, x + 0.015] meets the plate's [0.495, 0.505] for
    # x in [0.48, 0.52], i.e. t in [1.45, 1.55]
    assert 1.45 <= fc.time <= 1.55


def test_motion_bounds_hold_on_random_steps():
    # no point of any capsule moves farther than its link's bound between two samples
    rng = np.random.default_rng(2)
    for model in (RHINO, PUMA):
        lay = capsule_layout(model)
        L = lever_arms(model, lay)
        q0 = rng.uniform(model.q_min, model.q_max, (200, model.n))
        q1 = q0 + rng.normal(size=q0.shape) * 0.2
        bound = link_motion(model, L, np.stack([q0, q1], axis=1).reshape(-1, model.n))[::2]
        s = np.linspace(0, 1, 11)
        worst = np.zeros_like(bound)
        for f in np.linspace(0, 1, 21):
            qf = q0 + f * (q1 - q0)
            p0, e0 = robot_capsules(model, joint_frames(model, q0), lay)
            pf, ef = robot_capsules(model, joint_frames(model, qf), lay)
            for c in range(lay.n_capsules):
                for u in s:
                    a = p0[:, c] + u * (e0[:, c] - p0[:, c])
                    b = pf[:, c] + u * (ef[:, c] - pf[:, c])
                    j = lay.link[c]
                    worst[:, j] = np.maximum(worst[:, j], np.linalg.norm(b - a, axis=1))
        assert np.all(worst <= bound + 1e-12)
        assert np.any(worst > 0.3 * bound)                 # and not absurdly loose


def test_object_motion_bound_holds():
    rng = np.random.default_rng(3)
    rot = Rotation.random(100, random_state=4)
    step = Rotation.from_rotvec(rng.normal(size=(100, 3)) * 0.3)
    X = np.tile(np.eye(4), (200, 1, 1))
    X[0::2, :3, :3] = rot.as_matrix()
    X[1::2, :3, :3] = (rot * step).as_matrix()
    X[0::2, :3, 3] = rng.normal(size=(100, 3))
    X[1::2, :3, 3] = X[0::2, :3, 3] + rng.normal(size=(100, 3)) * 0.1
    pts = rng.normal(size=(50, 3))
    rho = np.linalg.norm(pts, axis=1).max()
    bound = object_motion(X, rho)[::2]
    moved = np.linalg.norm(np.einsum("nij,pj->npi", X[1::2, :3, :3] - X[0::2, :3, :3], pts)
                           + (X[1::2, None, :3, 3] - X[0::2, None, :3, 3]), axis=2).max(axis=1)
    assert np.all(moved <= bound + 1e-12)


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_no_false_negative_against_dense_resampling(seed):
    # two arms swinging with large steps (5 Hz) near each other and a post: every
    # interval where the dense re-sampling collides while both ends are clear is found
    rng = np.random.default_rng(seed)
    post = Obstacle("post", _X((0.35, 0.25, 0.2)), np.array([0.03, 0.03, 0.2]))
    wc = _cell([np.eye(4), _X((0.75, 0.0, 0.0), np.pi)], [post])
    t = np.linspace(0.0, 2.0, 11)
    qs = []
    for _ in range(2):
        knots = rng.uniform(np.deg2rad([-90, -100, -90, -90, -90]),
                            np.deg2rad([90, 20, 90, 90, 90]), (len(t), 5))
        qs.append(knots)
    plan = plan_from_joint_motion(wc, t, qs)
    res = check_interference(plan)
    factor = 200
    tf = np.linspace(t[0], t[-1], factor * (len(t) - 1) + 1)
    qf = [np.array([np.interp(tf, t, q[:, j]) for j in range(5)]).T for q in qs]
    dense = check_interference(plan_from_joint_motion(wc, tf, qf), continuous=False)
    found = {ev.sample for ev in res.between}
    at_samples = res.per_robot_min < 0
    missed = []
    for k in range(len(t) - 1):
        inner = dense.per_robot_min[:, k * factor + 1:(k + 1) * factor]
        for r in range(2):
            if at_samples[r, k] or at_samples[r, k + 1]:
                continue
            if np.any(inner[r] < 0) and k not in found:
                missed.append((k, r))
    assert not missed
    # and each hit between samples is a real collision: the dense check agrees at a
    # time within one dense step of it (or the interval was left as a bound)
    for ev in res.between:
        if ev.pair[1] == "(bound)":
            continue
        j = int(np.argmin(np.abs(tf - ev.time)))
        assert dense.min_distance[max(0, j - 1):j + 2].min() < 0.01


def test_partial_rotation_equals_scipy_rotation_vectors():
    # the object's rotation between samples: exp(frac log R), against scipy's rotation
    # vectors, on random rotations and near the identity and near half turns
    from coopsim.interference.continuous import _partial_rotation
    rng = np.random.default_rng(0)
    axes = rng.normal(size=(300, 3))
    axes /= np.linalg.norm(axes, axis=1, keepdims=True)
    R = Rotation.concatenate([
        Rotation.random(3000, random_state=1),
        Rotation.from_rotvec(axes * 1e-9), Rotation.from_rotvec(axes * (np.pi - 1e-7)),
        Rotation.from_rotvec(np.zeros((2, 3))), Rotation.from_rotvec(0.5 * np.pi * np.eye(3))])
    frac = rng.uniform(0.0, 1.0, len(R))
    frac[:5], frac[5:10] = 0.0, 1.0
    want = Rotation.from_rotvec(R.as_rotvec() * frac[:, None]).as_matrix()
    got = _partial_rotation(R.as_matrix(), frac)
    np.testing.assert_allclose(got, want, rtol=0, atol=1e-12)
    np.testing.assert_allclose(got[5:10], R.as_matrix()[5:10], rtol=0, atol=1e-12)


@pytest.mark.parametrize("native", ["1", "0"])
@pytest.mark.parametrize("threads, N, floor_z", [("2", 1000, None), ("1", 1025, -0.5),
                                                 ("2", 1000, -0.5)])
def test_rest_and_motion_in_blocks_equal_one_pass_bit_for_bit(native, threads, N, floor_z,
                                                              monkeypatch):
    """The check's rest flags and motion bounds in blocks of 64 samples (many of them,
    each interval at a block's edge included; on two threads, and on one with a last
    block of one sample, which starts no interval) are the bits of object_at_rest and
    the motion bounds over the whole plan in one pass, compiled and numpy: the object
    resting at both ends, still in the middle too (not at rest there: neither end's
    pose)."""
    from coopsim import _native
    from coopsim.interference import check as ck
    from coopsim.interference.pairs import pair_table
    monkeypatch.setenv(_native.ENV_SWITCH, native)
    rng = np.random.default_rng(11)
    wc = _cell([_X((0.0, 0.0, 0.0)), _X((0.6, 0.0, 0.0), np.pi)])
    t = np.linspace(0.0, 2.0, N)
    qs = [np.cumsum(rng.normal(scale=0.01, size=(N, 5)), axis=0) for _ in range(2)]
    X = np.tile(_X((0.3, 0.0, 0.2)), (N, 1, 1))
    move = slice(200, 800)
    X[move, :3, 3] += np.linspace(0.0, 0.3, 600)[:, None] * [1.0, 0.5, 0.2]
    X[move, :3, :3] = Rotation.from_rotvec(
        np.linspace(0.0, 0.8, 600)[:, None] * [0.0, 0.6, 0.8]).as_matrix()
    X[800:, :3, 3] += [0.3, 0.15, 0.06]           # put down elsewhere
    X[800:, :3, :3] = X[799, :3, :3]
    X[450:470] = X[449]                           # still for a moment in the air
    wc = dataclasses.replace(wc, floor_z=floor_z)
    X[300:320, 2, 3] = -0.6                       # through the floor for a moment
    plan = plan_from_joint_motion(wc, t, qs, phase="cooperation", X_RP=X)
    tab = pair_table(wc, True)
    monkeypatch.setenv("COOPSIM_THREADS", threads)
    calls = []
    real = ck.for_each_block

    def counted(fn, n, block=64):           # blocks of 64 samples
        calls.append(n)
        return real(fn, n, block)
    monkeypatch.setattr(ck, "for_each_block", counted)
    rest, (rob, obj), floor = ck._rest_and_motion(tab, plan, N, plan.X_RP)
    assert calls == [N]
    want_rob, want_obj = ck._motion_bounds(tab, plan, N, plan.X_RP)
    want_rest = ck.object_at_rest(plan.X_RP)
    np.testing.assert_array_equal(rest, want_rest)
    np.testing.assert_array_equal(rob, want_rob)
    np.testing.assert_array_equal(obj, want_obj)
    # compiled, the box object's floor distances come with them (the kernel's object -
    # floor column reads them): the values each block's own computes
    from types import SimpleNamespace

    from coopsim.interference import blocks
    assert tab.obj.kind == "box"
    if native == "1" and floor_z is not None and blocks.native_plan(tab) is not None:
        want_floor = blocks._object_floor(SimpleNamespace(tab=tab, rest=want_rest),
                                          np.asarray(plan.X_RP))
        np.testing.assert_array_equal(floor, want_floor)
        # inf where it rests (at both ends) above the floor; below it at 300-319
        assert np.isinf(floor[:201]).all() and np.isfinite(floor[201:799]).all()
        assert (floor[300:320] < 0).all() and (floor[201:300] > 0).all()
    else:
        assert floor is None
    assert rob.shape == (2, N - 1) and obj.shape == (N - 1,)
    # what the flags mean: at rest at the two ends only, not while still in the air
    # (sample 200 is still the start pose, 799 already the end pose)
    assert rest[:201].all() and rest[799:].all() and not rest[201:799].any()
    assert np.all(obj[200:449] > 0.0) and np.all(obj[449:469] == 0.0)
    assert np.all(obj[469:799] > 0.0) and np.all(obj[799:] == 0.0)
