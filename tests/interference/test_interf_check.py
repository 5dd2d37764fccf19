"""Interference check on constructed workcells, against independent brute-force geometry.

The independent geometry uses the Rhino XR-3's DH table directly: each of its links
has either d = 0 or a = 0, so link i is the straight segment between the origins of
joint frames i-1 and i (computed by forward kinematics), with the model's radius.
Distances are brute force: both segments sampled densely, smallest point distance
minus the radii.
"""

import json

import numpy as np
import pytest
from scipy.spatial.distance import cdist

from coopsim.errors import InputError
from coopsim.fileio.model_file import load_model
from coopsim.units import Units
from coopsim.interference import check_interference
from coopsim.planning.assemble import plan_from_joint_motion
from coopsim.status import Status
from coopsim.planning.workcell import ObjectSpec, Obstacle, RobotPlacement, Workcell
from coopsim.robots.kinematics import joint_frames

RHINO = load_model("rhino_xr3")
LINKS = list(RHINO.joint_names)
POINTS = 80          # samples per link segment in the brute-force distance


def _Rz(angle, p=(0.0, 0.0, 0.0)):
    X = np.eye(4)
    c, s = np.cos(angle), np.sin(angle)
    X[:2, :2] = [[c, -s], [s, c]]
    X[:3, 3] = p
    return X


def _workcell(bases, object_pose=None, size=(0.1, 0.1, 0.1), floor_z=None, obstacles=(),
              grasps=None, units=Units(length="cm", angle="deg")):
    X_RP0 = _Rz(0.0, (0.4, 1.5, 0.05)) if object_pose is None else object_pose
    obj = ObjectSpec("block", 1.0, np.eye(3) * 1e-3, "box", np.array(size), X_RP0)
    robots = [RobotPlacement(f"robot{i + 1}", RHINO, X, np.eye(4) if grasps is None else grasps[i],
                             np.zeros(5), np.zeros(5)) for i, X in enumerate(bases)]
    return Workcell("test", robots, obj, floor_z=floor_z, obstacles=list(obstacles), units=units)


def _segments(X_RB, q):
    """Independent link segments ``(M, 5, 2, 3)`` of a Rhino at ``q`` ``(M, 5)``."""
    assert np.all(RHINO.a * RHINO.d == 0)          # each link is one straight segment
    o = (X_RB @ joint_frames(RHINO, q))[:, :, :3, 3]
    return np.stack([o[:, :-1], o[:, 1:]], axis=2)


def _sample(seg):
    s = np.linspace(0.0, 1.0, POINTS)[:, None]
    return seg[0] + s * (seg[1] - seg[0])


# The forearm (elbow) and hand (tool_roll) meet across the 0.95 cm wrist: what is
# checked against the forearm is the hand beyond 2 (3.5 + 2.5) = 12 cm from the wrist.
FAR = {(2, 4): 0.12 / 0.1683}


def _brute_pairs(seg_a, seg_b, pairs, own=False):
    """{(i, j): brute-force capsule distance} for link pairs of one configuration
    (``own``: of one arm, whose folded-wrist pairs use the far part of the hand)."""
    r = RHINO.link_radius

    def part(i, j):
        f = FAR.get((i, j), 0.0) if own else 0.0
        return np.stack([seg_b[j][0] + f * (seg_b[j][1] - seg_b[j][0]), seg_b[j][1]])

    return {(i, j): cdist(_sample(seg_a[i]), _sample(part(i, j))).min() - r[i] - r[j]
            for i, j in pairs}


ALL_PAIRS = [(i, j) for i in range(5) for j in range(5)]


def _brute_all(seg_a, seg_b):
    """Smallest brute-force capsule distance over all link pairs of two arms, and the pair."""
    pa = np.concatenate([_sample(s) for s in seg_a])
    pb = np.concatenate([_sample(s) for s in seg_b])
    r = np.repeat(RHINO.link_radius, POINTS)
    D = cdist(pa, pb) - r[:, None] - r[None, :]
    a, b = np.unravel_index(np.argmin(D), D.shape)
    return D[a, b], (a // POINTS, b // POINTS)


# --- two arms driven into each other ------------------------------------------------

def _facing_plan(N=101, T=2.0):
    bases = [np.eye(4), _Rz(np.pi, (0.8, 0.0, 0.0))]
    wc = _workcell(bases)
    t = np.linspace(0.0, T, N)
    s = (t / T)[:, None]
    q1 = np.deg2rad([90, 0, 0, 0, 0]) * (1 - s)                       # waist swings in
    q2 = np.deg2rad([-60, -20, 20, 0, 0]) + np.deg2rad([70, 20, -30, 0, 0]) * s
    return wc, plan_from_joint_motion(wc, t, [q1, q2]), (q1, q2), bases, t


def test_first_collision_time_and_links_match_dense_computation():
    wc, plan, (q1, q2), bases, t = _facing_plan(N=51)
    res = check_interference(plan)
    assert res.first_collision is not None
    # dense independent computation: 5 times finer in time, brute-force distances
    tf = np.linspace(t[0], t[-1], 5 * (len(t) - 1) + 1)
    qf1 = np.array([np.interp(tf, t, q1[:, k]) for k in range(5)]).T   # q linear in time
    qf2 = np.array([np.interp(tf, t, q2[:, k]) for k in range(5)]).T
    s1, s2 = _segments(bases[0], qf1), _segments(bases[1], qf2)
    first = None
    for m in range(len(tf)):
        if _brute_all(s1[m], s2[m])[0] < 0:
            first = m
            break
    assert first is not None and first > 0
    dt = t[1] - t[0]
    print(f"first collision: check {res.first_collision.time:.4f} s, dense {tf[first]:.4f} s")
    assert abs(res.first_collision.time - tf[first]) <= dt
    # the links named are the pair of smallest brute-force distance at that sample
    k = res.first_collision.sample
    d = _brute_pairs(_segments(bases[0], q1[k:k + 1])[0], _segments(bases[1], q2[k:k + 1])[0],
                     ALL_PAIRS)
    i, j = min(d, key=d.get)
    assert res.first_collision.pair == (f"robot1.{LINKS[i]}", f"robot2.{LINKS[j]}")
    assert res.first_collision.value == pytest.approx(d[(i, j)], abs=2e-3)
    # and the samples before were clear
    assert np.all(res.min_distance[:k] >= 0)


def test_worst_collision_is_the_deepest_penetration():
    wc, plan, (q1, q2), bases, t = _facing_plan(N=51)
    res = check_interference(plan, clearance=0.01)
    s1, s2 = _segments(bases[0], q1), _segments(bases[1], q2)
    brute = [_brute_all(s1[m], s2[m]) for m in range(len(t))]
    d = np.array([b[0] for b in brute])
    step = 0.2286 / (POINTS - 1)                 # brute force is at most this much high
    w, fc = res.worst_collision, res.first_collision
    assert w is not None and w.sample != fc.sample
    # deepest: no sample goes deeper, by the brute-force distances
    assert w.value <= d.min() + 1e-9 and d.min() - w.value <= step
    assert d[w.sample] - w.value <= step
    i, j = brute[w.sample][1]
    assert w.pair == (f"robot1.{LINKS[i]}", f"robot2.{LINKS[j]}")
    lines = res.summary_lines(wc.units)
    pen = (0.01 - w.value) * 100
    assert (f"  COLLISION worst at t = {w.time:.4g} s: {w.pair[0]} / {w.pair[1]}, distance "
            f"{w.value * 100:.4g} cm (penetration {pen:.4g} cm)") in lines
    data = json.loads(json.dumps(res.to_dict(wc.units)))
    assert data["worst_collision"]["sample"] == w.sample
    assert data["worst_collision"]["value"] == pytest.approx(w.value * 100)
    assert data["categories"]["robot-robot"]["value"] == pytest.approx(w.value * 100)


def test_per_sample_distances_match_brute_force_and_status_bits():
    wc, plan, (q1, q2), bases, t = _facing_plan(N=21)
    res = check_interference(plan, clearance=0.01, margin=0.005)
    s1, s2 = _segments(bases[0], q1), _segments(bases[1], q2)
    step = 0.2286 / (POINTS - 1)                 # brute force is at most this much high
    for k in range(0, len(t), 4):
        d = _brute_pairs(s1[k], s2[k], ALL_PAIRS)
        own = _brute_pairs(s1[k], s1[k], RHINO_SELF, own=True)
        d.update({("self",) + ij: v for ij, v in own.items()})
        rr = min(d.values())
        # robot1's smallest distance: robot pairs and its own (the object is far away)
        assert res.per_robot_min[0, k] <= rr + 1e-9
        assert rr - res.per_robot_min[0, k] <= step
    thr = 0.015
    for i in range(2):
        bad = res.per_robot_min[i] < thr
        assert np.array_equal(res.in_collision[i], bad)
        assert np.array_equal((plan.robots[i].status & Status.COLLISION) > 0, bad)
        np.testing.assert_allclose(plan.robots[i].values[Status.COLLISION][bad],
                                   thr - res.per_robot_min[i][bad])
    assert plan.interference is res
    # links in collision: at the last sample the links named by the closest pair
    a, b = res.pair_name_at(len(t) - 1)
    assert res.collision_links[0][-1, LINKS.index(a.split(".")[1])]
    assert res.collision_links[1][-1, LINKS.index(b.split(".")[1])]
    assert res.collision_links[0].shape == (len(t), 6)


def test_clear_motion_reports_min_clearance_and_no_collision():
    bases = [np.eye(4), _Rz(np.pi, (1.4, 0.0, 0.0))]         # too far apart to touch
    wc = _workcell(bases)
    t = np.linspace(0.0, 1.0, 11)
    q = np.zeros((11, 5))
    plan = plan_from_joint_motion(wc, t, [q, q])
    res = check_interference(plan, self_collision=False)
    assert res.first_collision is None
    # at q = 0 both arms are horizontal, facing each other; the tool_pitch links
    # (radius 3 cm, the widest at the front) end 0.2286 + 0.2286 + 0.0095 m out
    tip = 0.2286 + 0.2286 + 0.0095
    gap = 1.4 - 2 * tip - 2 * 0.03
    assert res.min_clearance.value == pytest.approx(gap, abs=1e-9)
    assert res.min_clearance.pair == ("robot1.tool_pitch", "robot2.tool_pitch")
    lines = res.summary_lines(wc.units)
    assert f"{gap * 100:.4g} cm" in lines[0]
    assert lines[1] == "  collision when a distance < clearance + margin = 0 cm"
    assert f"  clearance robot-robot {gap * 100:.4g} cm at t = 0.00 s (robot1.tool_pitch / " \
           "robot2.tool_pitch)" in lines
    assert "  no collision, also between samples" in lines
    assert not any("COLLISION" in ln or "clearance self" in ln for ln in lines)
    data = json.loads(json.dumps(res.to_dict(wc.units)))
    assert data["length_unit"] == "cm"
    assert data["first_collision"] is None and data["worst_collision"] is None
    assert data["min_clearance"]["value"] == pytest.approx(gap * 100)
    assert len(data["min_distance"]) == 11
    assert set(data["categories"]) == {"robot-robot", "robot-object"}    # no floor, no self
    assert data["categories"]["robot-robot"] == {
        "value": pytest.approx(gap * 100), "time": 0.0, "sample": 0,
        "pair": ["robot1.tool_pitch", "robot2.tool_pitch"]}
    # with the floor at z = 0 the nearest is the gripper over the floor: the tool tip
    # is 9.21 cm up (the published check value) and the gripper's radius 2.5 cm
    wc.floor_z = 0.0
    res = check_interference(plan, self_collision=False)
    assert res.min_clearance.value == pytest.approx(0.0921 - 0.025, abs=1e-4)
    assert res.min_clearance.pair == ("robot1.tool_roll", "floor")
    # the headline is now the floor; the robot-robot line still gives the arms' gap
    env, rr = res.categories["environment"], res.categories["robot-robot"]
    assert env.value == res.min_clearance.value and env.pair == ("robot1.tool_roll", "floor")
    assert rr.value == pytest.approx(gap, abs=1e-9)
    assert rr.pair == ("robot1.tool_pitch", "robot2.tool_pitch")
    lines = res.summary_lines(wc.units)
    assert f"  clearance environment {(0.0921 - 0.025) * 100:.3g}" in "\n".join(lines)
    res = check_interference(plan, clearance=0.01, margin=0.005, self_collision=False)
    assert res.summary_lines(wc.units)[1] == ("  collision when a distance < clearance + "
                                              "margin = 1 cm + 0.5 cm = 1.5 cm")
    assert res.to_dict(wc.units)["threshold"] == pytest.approx(1.5)


# --- self collision -----------------------------------------------------------------

# Links checked against each other on the Rhino: non-adjacent ones; elbow and tool_roll,
# joined through the 0.95 cm tool_pitch link (shorter than 3.5 + 2.5 cm), through the
# far part of the hand (FAR).
RHINO_SELF = [(0, 2), (0, 3), (0, 4), (1, 3), (1, 4), (2, 4)]


def test_folding_the_arm_is_a_self_collision():
    wc = _workcell([np.eye(4)])
    t = np.linspace(0.0, 1.0, 81)
    # shoulder up, wrist pitched: folding the elbow swings the gripper into the body
    q = np.deg2rad([0, -45, 0, -90, 0]) + np.deg2rad([0, 0, 160, 0, 0]) * t[:, None]
    plan = plan_from_joint_motion(wc, t, [q])
    res = check_interference(plan)
    names = {(f"robot1.{LINKS[i]}", f"robot1.{LINKS[j]}") for i, j in RHINO_SELF}
    assert set(p for p in res.pair_names if "object" not in p) == names
    fc = res.first_collision
    assert fc is not None and fc.pair in names
    seg = _segments(np.eye(4), q)
    k = fc.sample
    d_k = _brute_pairs(seg[k], seg[k], RHINO_SELF, own=True)
    d_prev = _brute_pairs(seg[k - 1], seg[k - 1], RHINO_SELF, own=True)
    assert min(d_k.values()) < 0.0 <= min(d_prev.values()) + 0.2286 / (POINTS - 1)
    i, j = min(d_k, key=d_k.get)
    assert fc.pair == (f"robot1.{LINKS[i]}", f"robot1.{LINKS[j]}")
    assert res.collision_links[0][k, i] and res.collision_links[0][k, j]


def test_adjacent_links_never_reported():
    wc = _workcell([np.eye(4)])
    # elbow folded back: upper arm and forearm capsules overlap at every sample
    q = np.deg2rad(np.array([[0, -90, -150, -90, 0], [0, -90, -150, -90, 30]]))
    seg = _segments(np.eye(4), q)
    adj = _brute_pairs(seg[0], seg[0], [(1, 2), (2, 3), (3, 4)])
    assert all(v < 0 for v in adj.values())
    assert min(_brute_pairs(seg[0], seg[0], RHINO_SELF, own=True).values()) > 0.02
    plan = plan_from_joint_motion(wc, np.array([0.0, 1.0]), [q])
    res = check_interference(plan)
    assert res.first_collision is None
    for a, b in res.pair_names:
        if b.startswith("robot1."):
            i, j = LINKS.index(a.split(".")[1]), LINKS.index(b.split(".")[1])
            assert abs(i - j) >= 2


# --- object, floor, obstacles ----------------------------------------------------------

def _tip_pose():
    """Tool pose (tool point and frame) of a Rhino at q = 0 in its base frame."""
    return joint_frames(RHINO, np.zeros((1, 5)))[0, -1]


def test_gripper_inside_object_is_excluded_while_grasped_or_at_the_grasp():
    X_tip = _tip_pose()
    # a 6 cm cube around the tool tip; the grasp is the tool frame itself
    X_RP = np.eye(4)
    X_RP[:3, 3] = X_tip[:3, 3]
    X_PT = np.linalg.inv(X_RP) @ X_tip
    wc = _workcell([np.eye(4)], object_pose=X_RP, size=(0.06, 0.06, 0.06), grasps=[X_PT])
    q = np.zeros((3, 5))
    t = np.arange(3.0)
    plan = plan_from_joint_motion(wc, t, [q], grasped=np.array([[True], [False], [False]]))
    res = check_interference(plan)
    assert res.first_collision is None                     # grasped, then at the grasp point
    # the same object, but the robot's grasp is 30 cm away: not excluded
    X_PT_far = X_PT.copy()
    X_PT_far[2, 3] += 0.30
    wc2 = _workcell([np.eye(4)], object_pose=X_RP, size=(0.06, 0.06, 0.06), grasps=[X_PT_far])
    res2 = check_interference(plan_from_joint_motion(wc2, t, [q]))
    assert res2.first_collision is not None
    assert res2.first_collision.pair == ("robot1.tool_roll", "object")
    # the tool tip is at the cube centre: segment meets the box, distance -radius
    assert res2.first_collision.value == pytest.approx(-RHINO.link_radius[4] - 0.03)


def test_floor_and_obstacle_collisions():
    # shoulder turned down by 40 degrees: the arm dips to the floor
    q = np.deg2rad(np.array([[0, 0, 0, 0, 0], [0, 40, 0, 0, 0]]))
    o = joint_frames(RHINO, q)[:, :, :3, 3]
    ob = Obstacle("crate", _Rz(0.0, (0.0, -0.6, 0.1)), np.array([0.1, 0.1, 0.1]))
    wc = _workcell([np.eye(4)], floor_z=0.0, obstacles=[ob])
    res = check_interference(plan_from_joint_motion(wc, np.array([0.0, 1.0]), [q]))
    z_min = min(o[1, 2:, 2].min() - RHINO.link_radius[4], o[1, 3, 2] - RHINO.link_radius[2])
    assert z_min < 0 and res.first_collision.sample == 1
    assert res.first_collision.pair[1] == "floor"
    assert res.first_collision.value == pytest.approx(z_min, abs=1e-9)
    assert not any(a == "robot1.waist" and b == "floor" for a, b in res.pair_names)
    # obstacle beside the arm, 0.6 m away along -y: distance from the waist is excluded,
    # the shoulder segment (along x at z = 0.2604) passes at 0.5 - 0.04 m from it
    assert ("robot1.shoulder", "obstacle:crate") in res.pair_names
    # the waist is checked against obstacles (not against the floor it stands on)
    assert ("robot1.waist", "obstacle:crate") in res.pair_names


def test_bad_thresholds_and_frames_are_rejected():
    wc, plan, *_ = _facing_plan(N=5)
    with pytest.raises(InputError, match=r"clearance: must be a finite length >= 0 m, got -0.1"):
        check_interference(plan, clearance=-0.1)
    with pytest.raises(InputError, match=r"margin: must be a finite length"):
        check_interference(plan, margin=float("nan"))
    plan.robots[1].q = plan.robots[1].q[:, :3]       # frames are computed from q
    with pytest.raises(InputError, match=r"plan.robots\[1\].q: expected joint values of "
                                         r"shape \(5, 5\), got shape \(5, 3\)"):
        check_interference(plan)
