"""Every kind of body pair, each on a hand-made scene with a hand-computed answer.

The object against an obstacle and the floor, an obstacle in the waist, the base
pedestal, the folded wrist, the exact depth of a link in a box and the exact
distance to a cylinder; and a clear scene that must be flagged nowhere.
"""

import numpy as np
import pytest
from scipy.spatial.distance import cdist

from coopsim.fileio.model_file import load_model
from coopsim.interference import check_interference
from coopsim.planning.assemble import plan_from_joint_motion
from coopsim.status import Status
from coopsim.planning.workcell import ObjectSpec, Obstacle, RobotPlacement, Workcell
from coopsim.robots.kinematics import joint_frames

RHINO = load_model("rhino_xr3")


def _X(p=(0.0, 0.0, 0.0), R=None):
    X = np.eye(4)
    if R is not None:
        X[:3, :3] = R
    X[:3, 3] = p
    return X


def _far_grasp():
    return _X((5.0, 5.0, 5.0))                 # grasp point far away: no gripper exclusion


def _cell(shape="box", size=(0.03, 0.3, 0.03), base=None, floor_z=None, obstacles=()):
    obj = ObjectSpec("part", 1.0, np.eye(3) * 1e-3, shape, np.array(size), _X((0, 0, 1.0)))
    robot = RobotPlacement("robot1", RHINO, _X((0.0, -2.0, 0.0)) if base is None else base,
                           _far_grasp(), np.zeros(5), np.zeros(5))
    return Workcell("pairs", [robot], obj, floor_z=floor_z, obstacles=list(obstacles))


def _object_path(x, z, N):
    X = np.tile(np.eye(4), (N, 1, 1))
    X[:, 0, 3], X[:, 2, 3] = x, z
    return X


def test_object_swept_through_an_obstacle_is_flagged_when_it_enters():
    # a bar (3 x 30 x 3 cm, long along y) moves along x at 1 m/s through a 10 cm cube at
    # x = 0.5: its leading face x + 0.015 passes the cube's face 0.45 at t = 0.435 s
    cube = Obstacle("cube", _X((0.5, 0.0, 0.1)), np.array([0.05, 0.05, 0.05]))
    wc = _cell(obstacles=[cube])
    N = 101
    t = np.linspace(0.0, 1.0, N)
    plan = plan_from_joint_motion(wc, t, [np.zeros((N, 5))], X_RP=_object_path(t, 0.1, N))
    res = check_interference(plan)
    fc = res.first_collision
    assert fc.pair == ("object", "obstacle:cube")
    assert fc.sample == 44 and fc.time == pytest.approx(0.44)
    assert fc.value == pytest.approx(-0.005, abs=1e-12)          # 5 mm in along x
    # centred in the cube (t = 0.5): out along x or z, 1.5 + 5 = 6.5 cm deep
    assert res.min_distance[50] == pytest.approx(-0.065, abs=1e-12)
    assert res.worst_collision.value == pytest.approx(-0.065, abs=1e-12)
    # the bar has left the cube at x > 0.565
    hit = res.min_distance < 0
    assert np.array_equal(np.flatnonzero(hit), np.arange(44, 57))
    assert np.array_equal((plan.robots[0].status & Status.COLLISION) > 0, hit)
    assert res.categories["environment"].pair == ("object", "obstacle:cube")


def test_disc_lowered_into_the_table_is_flagged_and_exact():
    # a disc (radius 12 cm, 4 cm thick) lowered from 5 cm to 1 cm (centre height): its
    # underside goes below the table z = 0 after t = 0.75 s, 1 cm deep at the end
    wc = _cell("cylinder", (0.12, 0.04), floor_z=0.0)
    N = 101
    t = np.linspace(0.0, 1.0, N)
    z = 0.05 - 0.04 * t
    plan = plan_from_joint_motion(wc, t, [np.zeros((N, 5))], X_RP=_object_path(0.0, z, N))
    res = check_interference(plan)
    fc = res.first_collision
    assert fc.pair == ("object", "floor") and fc.sample == 76
    np.testing.assert_allclose(res.min_distance[1:-1], (z - 0.02)[1:-1], atol=1e-12)
    # resting at its end pose it still penetrates: that counts (a support that is only
    # touched does not, see the next test)
    assert res.worst_collision.value == pytest.approx(-0.01, abs=1e-12)
    assert res.worst_collision.sample == N - 1


def test_tilted_cylinder_over_the_floor_is_the_exact_cylinder():
    # axis tilted 30 degrees: lowest rim point at z_c - H cos 30 - R sin 30
    c, s = np.cos(np.pi / 6), np.sin(np.pi / 6)
    R = np.array([[1, 0, 0], [0, c, -s], [0, s, c]])
    wc = _cell("cylinder", (0.1, 0.3), floor_z=0.0)
    low = 0.15 * c + 0.1 * s
    gaps = np.array([0.5, 0.03, 0.01, -0.02, 0.5])
    X = np.stack([_X((0, 0, low + g), R) for g in gaps])
    plan = plan_from_joint_motion(wc, np.arange(5.0), [np.zeros((5, 5))], X_RP=X)
    res = check_interference(plan, self_collision=False)
    np.testing.assert_allclose(res.min_distance[1:4], gaps[1:4], atol=1e-12)
    assert res.pair_name_at(3) == ("object", "floor")


def test_an_object_resting_on_its_support_is_not_a_collision():
    # the bar sits on the table at its start and end poses (distance 0) and is lifted
    # 5 cm in between: with a 2 cm clearance only the lifted samples are checked
    wc = _cell(floor_z=0.0)
    N = 21
    t = np.linspace(0.0, 1.0, N)
    z = 0.015 + 0.05 * np.sin(np.pi * t)
    z[0] = z[-1] = 0.015
    plan = plan_from_joint_motion(wc, t, [np.zeros((N, 5))], X_RP=_object_path(0.0, z, N))
    res = check_interference(plan, clearance=0.02)
    lifted = z - 0.015
    near = (lifted < 0.02) & (np.arange(N) > 0) & (np.arange(N) < N - 1)
    assert np.array_equal(res.min_distance < 0.02, near)
    assert res.first_collision.sample == 1 and res.first_collision.pair == ("object", "floor")


def test_obstacle_in_the_waist_is_flagged():
    # a 6 cm post at x = 6 cm beside the waist (radius 5 cm): it reaches 2 cm into it
    post = Obstacle("post", _X((0.06, 0.0, 0.1)), np.array([0.03, 0.03, 0.03]))
    wc = _cell(base=np.eye(4), obstacles=[post])
    plan = plan_from_joint_motion(wc, np.arange(2.0), [np.zeros((2, 5))])
    res = check_interference(plan)
    assert res.first_collision.pair == ("robot1.waist", "obstacle:post")
    assert res.first_collision.value == pytest.approx(-0.02, abs=1e-12)
    assert res.collision_links[0][:, 0].all()                     # link 0 (waist) flagged


def test_base_pedestal_reaches_the_floor_and_meets_obstacles():
    # the base stands 40 cm above the floor: a pedestal of the waist's radius (5 cm) runs
    # from the base down to the floor; a crate beside it, 3 cm from its axis at z = 0.2
    base = _X((0.0, 0.0, 0.4))
    crate = Obstacle("crate", _X((0.08, 0.0, 0.2)), np.array([0.05, 0.05, 0.05]))
    wc = _cell(base=base, floor_z=0.0, obstacles=[crate])
    plan = plan_from_joint_motion(wc, np.arange(2.0), [np.zeros((2, 5))])
    res = check_interference(plan)
    assert ("robot1.base", "obstacle:crate") in res.pair_names
    assert not any(a == "robot1.base" and b == "floor" for a, b in res.pair_names)
    assert res.first_collision.pair == ("robot1.base", "obstacle:crate")
    assert res.first_collision.value == pytest.approx(0.03 - 0.05, abs=1e-12)
    # without the crate: nothing touches, the pedestal is not checked against the floor
    wc.obstacles = []
    res = check_interference(plan_from_joint_motion(wc, np.arange(2.0), [np.zeros((2, 5))]))
    assert res.first_collision is None


def _hand_far_part(q):
    """The folded-wrist check's geometry, computed independently: the forearm segment
    (frames 2 -> 3) and the hand beyond 12 cm from the wrist (frames 4 -> 5)."""
    o = joint_frames(RHINO, q)[:, :, :3, 3]
    f = 0.12 / 0.1683
    return o[:, 2], o[:, 3], o[:, 4] + f * (o[:, 5] - o[:, 4]), o[:, 5]


def test_wrist_folded_back_onto_the_forearm_is_a_self_collision():
    # tool pitch swept from 0 (hand at a right angle to the forearm) to 170 degrees
    # folded back along it
    N = 171
    t = np.linspace(0.0, 1.7, N)
    q = np.zeros((N, 5))
    q[:, 3] = np.deg2rad(np.linspace(0.0, 170.0, N))
    wc = _cell(base=np.eye(4))
    res = check_interference(plan_from_joint_motion(wc, t, [q]))
    a0, a1, b0, b1 = _hand_far_part(q)
    s = np.linspace(0, 1, 400)[:, None]
    brute = np.array([cdist(a0[k] + s * (a1[k] - a0[k]), b0[k] + s * (b1[k] - b0[k])).min()
                      for k in range(N)]) - 0.035 - 0.025
    first = int(np.argmax(brute < 0))
    assert brute[0] > 0.05 and first > 0                    # clear at a right angle
    fc = res.first_collision
    assert fc.pair == ("robot1.elbow", "robot1.tool_roll")
    assert abs(fc.sample - first) <= 1                      # brute force is a bit high
    step = 0.25 / 399
    assert fc.value <= brute[fc.sample] + 1e-9
    assert brute[fc.sample] - fc.value <= step


def test_elbow_in_the_bar_reports_the_true_depth():
    # arm at q = 0: the forearm (radius 3.5 cm) runs along x at z = 26.04 cm; a bar across
    # it (along y) with its centre on the forearm's axis: the shortest way out is up or
    # down by half the bar's 3 cm, so the capsule is 1.5 + 3.5 = 5 cm deep in the bar
    X_bar = _X((0.35, 0.0, 0.2604))
    wc = _cell(base=np.eye(4))
    wc.object.X_RP0 = X_bar
    plan = plan_from_joint_motion(wc, np.arange(2.0), [np.zeros((2, 5))],
                                  X_RP=np.stack([X_bar, X_bar]))
    res = check_interference(plan)
    assert res.first_collision.pair == ("robot1.elbow", "object")
    assert res.first_collision.value == pytest.approx(-0.05, abs=1e-12)


def test_disc_under_the_forearm_is_the_exact_cylinder():
    # a disc (radius 6 cm, 4 cm thick, axis z) whose top is 3 cm below the forearm's
    # underside: its enclosing capsule would reach 6 cm higher and overlap the forearm
    top = 0.2604 - 0.035 - 0.03
    X = _X((0.34, 0.0, top - 0.02))
    wc = _cell("cylinder", (0.06, 0.04), base=np.eye(4))
    plan = plan_from_joint_motion(wc, np.arange(2.0), [np.zeros((2, 5))],
                                  X_RP=np.stack([X, X]))
    res = check_interference(plan)
    ro = res.categories["robot-object"]
    assert ro.pair == ("robot1.elbow", "object")
    assert ro.value == pytest.approx(0.03, abs=1e-12)
    assert res.first_collision is None


def test_clear_scene_is_flagged_nowhere():
    # every pair kind present, all apart: arm at q = 0, a bar lifted beside it, a crate
    # and the floor
    crate = Obstacle("crate", _X((0.0, 0.6, 0.1)), np.array([0.1, 0.1, 0.1]))
    wc = _cell(base=_X((0.0, 0.0, 0.3)), floor_z=0.0, obstacles=[crate])
    N = 11
    t = np.linspace(0.0, 1.0, N)
    X = _object_path(np.linspace(-0.3, 0.3, N), 0.6, N)
    X[:, 1, 3] = -0.5
    plan = plan_from_joint_motion(wc, t, [np.zeros((N, 5))], X_RP=X)
    res = check_interference(plan, clearance=0.01)
    kinds = {b.split(":")[0] if ":" in b else b.split(".")[-1] for _, b in res.pair_names}
    assert {"object", "floor", "obstacle"} <= kinds
    assert ("object", "floor") in res.pair_names and ("object", "obstacle:crate") in res.pair_names
    assert ("robot1.base", "obstacle:crate") in res.pair_names
    assert ("robot1.elbow", "robot1.tool_roll") in res.pair_names
    assert res.first_collision is None
    assert not np.any(plan.robots[0].status & Status.COLLISION)
    assert res.min_clearance.value > 0.01


def test_layout_far_part_and_pedestal():
    from coopsim.interference.geometry import capsule_layout, pedestal_length
    lay = capsule_layout(RHINO)
    far = np.flatnonzero(lay.self_only)
    assert len(far) == 1
    f = far[0]
    assert lay.link[f] == 4 and lay.partner[f] == 2 and lay.kind[f] == "far"
    assert lay.frac[f] == pytest.approx(2 * (0.035 + 0.025) / 0.1683)
    # pedestal: 40 cm up over the floor, waist radius 5 cm: 35 cm long; none when the
    # base is tilted, hangs below the floor or stands lower than the radius
    assert pedestal_length(RHINO, _X((1, 2, 0.4)), 0.0) == pytest.approx(0.35)
    assert pedestal_length(RHINO, _X((1, 2, 0.04)), 0.0) == 0.0
    assert pedestal_length(RHINO, _X((1, 2, 0.4)), None) == 0.0
    flipped = _X((1, 2, 0.4), np.diag([1.0, -1.0, -1.0]))
    assert pedestal_length(RHINO, flipped, 0.0) == 0.0
    lay = capsule_layout(RHINO, 0.35)
    assert lay.kind[-1] == "base" and lay.capsule_name(lay.n_capsules - 1) == "base"
