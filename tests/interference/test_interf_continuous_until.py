"""``check_interference(..., continuous_until=T)``: between samples only the intervals
that start at or before T (or before the first sample in collision), each with exactly
the hits of the full check; the values at the samples are untouched."""

import numpy as np
from scipy.spatial.transform import Rotation

from coopsim.fileio.model_file import load_model
from coopsim.interference import check_interference
from coopsim.planning.assemble import plan_from_joint_motion
from coopsim.planning.workcell import ObjectSpec, Obstacle, RobotPlacement, Workcell
from coopsim.status import Status

RHINO = load_model("rhino_xr3")


def _X(p=(0.0, 0.0, 0.0), yaw=0.0):
    X = np.eye(4)
    X[:3, :3] = Rotation.from_euler("z", yaw).as_matrix()
    X[:3, 3] = p
    return X


def _wall(name, angle, half_thickness=0.005):
    """A wall standing radially at ``angle`` about z, 25 to 45 cm out, at arm height."""
    return Obstacle(name, _X((0.35 * np.cos(angle), 0.35 * np.sin(angle), 0.26), angle),
                    np.array([0.1, half_thickness, 0.05]))


def _plan(walls):
    """The waist turns 150 degrees in 5 s at 1 sample/s: thin walls are hit only between
    samples."""
    obj = ObjectSpec("bar", 1.0, np.eye(3) * 1e-3, "box", np.array([0.03, 0.3, 0.03]),
                     _X((0, 0, 3.0)))
    rp = RobotPlacement("robot1", RHINO, np.eye(4), _X((9.0, 9.0, 9.0)), np.zeros(5),
                        np.zeros(5))
    wc = Workcell("until", [rp], obj, floor_z=None, obstacles=list(walls))
    t = np.linspace(0.0, 5.0, 6)
    q = np.zeros((len(t), 5))
    q[:, 0] = np.deg2rad(30.0) * t
    return plan_from_joint_motion(wc, t, [q])


# thin walls at 45, 75 and 135 degrees: hits in the intervals 1-2, 2-3 and 4-5
WALLS = [_wall("a", np.deg2rad(45)), _wall("b", np.deg2rad(75)), _wall("c", np.deg2rad(135))]


def _hits(res):
    return [(e.sample, e.time, e.value, e.pair) for e in res.between]


def test_until_keeps_the_hits_of_the_intervals_it_checks_and_no_later_ones():
    full = check_interference(_plan(WALLS))
    assert [h[0] for h in _hits(full)] == [1, 2, 4]          # three intervals with a hit
    for until in (0.0, 1.0, 1.5, 2.0, 3.9, 4.0, 5.0, np.inf):
        plan = _plan(WALLS)
        res = check_interference(plan, continuous_until=until)
        want = [h for h in _hits(full) if float(plan.t[h[0]]) <= until]
        assert _hits(res) == want, until
        # values at the samples are those of the full check
        np.testing.assert_array_equal(res.min_distance, full.min_distance)
        np.testing.assert_array_equal(res.per_robot_min, full.per_robot_min)
        # the minimum over the plan: the samples' and the hits found (those after T are
        # not looked for); the full check's counts all its hits
        at_samples = float(full.min_distance.min())
        assert full.min_clearance.value == min([at_samples] + [h[2] for h in _hits(full)])
        assert res.min_clearance.value == min([at_samples] + [h[2] for h in want])
        assert res.min_clearance.between == bool(want and min(h[2] for h in want) < at_samples)
        # a bit set between samples is on the sample nearest the hit, as in the full check
        first_bit = np.flatnonzero(plan.robots[0].status & int(Status.COLLISION))
        if want:
            ks = want[0][0] + (0 if want[0][1] - plan.t[want[0][0]] < 0.5 else 1)
            assert first_bit[0] == ks
        else:
            assert not len(first_bit)
    assert check_interference(_plan(WALLS), continuous_until=None).between == full.between


def test_a_sample_in_collision_ends_the_intervals_checked():
    # a thick wall at 90 degrees is hit at the sample t = 3 s: between samples only the
    # intervals up to that one are refined, whatever the time given
    thick = Obstacle("thick", _X((0.35 * np.cos(np.pi / 2), 0.35 * np.sin(np.pi / 2), 0.26),
                                 np.pi / 2), np.array([0.1, 0.05, 0.05]))
    walls = [WALLS[0], thick, WALLS[2]]
    full = check_interference(_plan(walls))
    first_sample = int(np.argmax(full.min_distance < 0))
    assert first_sample == 3
    assert 4 in [h[0] for h in _hits(full)]                  # the later thin wall
    res = check_interference(_plan(walls), continuous_until=np.inf)
    assert _hits(res) == [h for h in _hits(full) if h[0] <= first_sample]
    assert res.n_between_evaluated < full.n_between_evaluated
    np.testing.assert_array_equal(res.min_distance, full.min_distance)
    assert res.first_collision == full.first_collision
