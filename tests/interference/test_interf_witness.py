"""Witness points of the closest pair: at the reported distance, and on the two bodies.

Checked against independent point-to-body distances (point to segment for capsules,
point to box, point to cylinder, the floor's height): each witness point is on the
surface of its body (signed distance 0), and the two are ``|min_distance|`` apart, on
random configurations of the blocked check's test cell (every kind of pair occurs).
"""

import numpy as np
import pytest
from test_interf_blocks import _random_plan

from coopsim.interference import check_interference
from coopsim.interference.distance import point_box_distance
from coopsim.interference.geometry import capsule_layout, pedestal_length, robot_capsules
from coopsim.interference.solids import point_cylinder_distance


def _point_segment(x, p, q):
    d = q - p
    s = np.clip(np.einsum("...i,...i", x - p, d) / np.maximum(np.einsum("...i,...i", d, d),
                                                              1e-300), 0.0, 1.0)
    return np.linalg.norm(x - (p + s[..., None] * d), axis=-1)


def _body_distance(plan, name, k, x):
    """Signed distance of point ``x`` to the body ``name`` at sample ``k`` (independent)."""
    wc = plan.workcell
    if name == "floor":
        return x[2] - wc.floor_z
    if name.startswith("obstacle:"):
        ob = next(o for o in wc.obstacles if o.name == name.split(":", 1)[1])
        return float(point_box_distance(x, ob.X_RO, ob.half_extents))
    X = plan.X_RP[k]
    if name == "object":
        o = wc.object
        if o.shape == "box":
            return float(point_box_distance(x, X, np.asarray(o.size) / 2))
        y = X[:3, :3].T @ (x - X[:3, 3])
        return float(point_cylinder_distance(y, o.size[0], o.size[1] / 2))
    robot, link = name.split(".", 1)
    i = [r.name for r in wc.robots].index(robot)
    rp = wc.robots[i]
    lay = capsule_layout(rp.model, pedestal_length(rp.model, rp.X_RB, wc.floor_z))
    p, q = robot_capsules(rp.model, plan.robots[i].frames[k:k + 1], lay)
    caps = [c for c in range(lay.n_capsules) if lay.capsule_name(c) == link]
    assert caps, name
    # on the surface of one of the link's capsules (a folded wrist's link is checked
    # against its partner by its far part only, inside the whole link's capsule)
    return min((_point_segment(x, p[0, c], q[0, c]) - lay.radius[c] for c in caps), key=abs)


@pytest.mark.parametrize("shape,floor_z", [("box", -1.0), ("cylinder", -1.0), ("box", 0.02)])
def test_witness_points_are_on_both_bodies_at_the_distance(shape, floor_z):
    """With the floor far below, the closest pairs are self, robot - robot, robot -
    object, robot - obstacle and object - obstacle pairs; with it at 2 cm, the third
    robot's links in the floor (penetrating)."""
    plan = _random_plan(shape, N=120, seed=7)
    plan.workcell.floor_z = floor_z
    res = check_interference(plan, continuous=False)
    W, d = res.witness, res.min_distance
    assert W.shape == (len(plan.t), 2, 3)
    ok = np.isfinite(d)
    assert ok.all()
    np.testing.assert_allclose(np.linalg.norm(W[:, 0] - W[:, 1], axis=1), np.abs(d),
                               atol=1e-7)
    kinds = set()
    for k in range(len(d)):
        a, b = res.pair_name_at(k)
        kinds.add((a.split(".")[0], b.split(":")[0].split(".")[0]))
        for name, x in ((a, W[k, 0]), (b, W[k, 1])):
            assert abs(_body_distance(plan, name, k, x)) < 1e-6, (k, name, d[k])
    if floor_z < 0:
        assert {("r1", "r2"), ("r1", "r1"), ("r1", "object"), ("r2", "obstacle"),
                ("object", "obstacle"), ("r3", "floor")} <= kinds, kinds



@pytest.mark.parametrize("mode", ["1", "0"])
def test_coal_witness_points_come_on_first_read_from_the_configurations_checked(monkeypatch,
                                                                             mode):
    # the witness points coal gives (pairs with a box, the cylinder, a mesh) are computed
    # when result.witness is first read, not in the check: the same points as when read
    # at once, whatever happens to the plan's joint values in between; a pickled or
    # copied result carries them
    import copy
    import pickle

    import coopsim.interference.check as check_mod
    from pathlib import Path

    from coopsim.fileio.task_file import load_task
    from coopsim.pipeline import plan_task
    monkeypatch.setenv("COOPSIM_NATIVE", mode)
    ex1 = Path(__file__).resolve().parents[2] / "examples" / "paper_example1.yaml"
    plan = plan_task(load_task(ex1), interference=False, dynamics=False, report=False)
    first = check_interference(plan)
    want = np.array(first.witness)
    # some samples' closest pair is a robot link against the box object (coal's points)
    assert any(p >= 0 and first.pair_names[p][1] == "object" for p in first.pair)
    calls = []
    orig = check_mod.witness_points

    def counted(*a, **kw):
        calls.append(1)
        return orig(*a, **kw)

    monkeypatch.setattr(check_mod, "witness_points", counted)
    res = check_interference(plan)
    assert not calls                                  # nothing from coal in the check
    q_checked = [tr.q for tr in plan.robots]
    for tr in plan.robots:                            # the plan moves on
        tr.q = tr.q[::-1].copy()
    got = res.witness
    assert len(calls) == 1 and res.witness is got and len(calls) == 1
    np.testing.assert_array_equal(got, want)
    assert np.isfinite(got).all()
    for tr, q in zip(plan.robots, q_checked):
        tr.q = q
    later = check_interference(plan)
    np.testing.assert_array_equal(pickle.loads(pickle.dumps(later)).witness, want)
    np.testing.assert_array_equal(copy.deepcopy(check_interference(plan)).witness, want)
    assert check_interference(plan, witnesses=False).witness is None


class _FailingCoal:
    """coal, but the distance calls numbered in ``fails`` (from 1) fail as its
    penetration solver was seen to (a depth of -1.8e308)."""

    def __init__(self, coal, fails):
        self._coal, self.fails, self.calls = coal, fails, 0

    def __getattr__(self, name):
        return getattr(self._coal, name)

    def distance(self, *args):
        self.calls += 1
        if self.calls in self.fails:
            return -np.finfo(float).max
        return self._coal.distance(*args)


# the first entry's call fails; then (4: after the other two entries) its second try
@pytest.mark.parametrize("fails", [{1}, {1, 4}])
def test_witness_points_where_coal_fails_are_solved_again_or_none(fails, monkeypatch):
    """A penetration coal's solver fails on (the fuzzer found one: a capsule deep in a
    cylinder object, nearest points at 1e307 m) is solved again with the second shape
    moved by 1 nm, as the distances are; when that fails too the witness is none (NaN,
    not a point anywhere) and the depth the deepest the shapes can overlap."""
    from coopsim.interference import witness as W
    from coopsim.interference.solids import _coal, coal_shape, deepest_overlap

    coal = _coal()
    cap = coal_shape("capsule", radius=0.065, length=0.425)
    cyl = coal_shape("cylinder", radius=0.025, length=0.5)
    Xa = np.tile(np.eye(4), (3, 1, 1))
    Xa[:, :3, 3] = [[0.04, 0.0, 0.01], [0.3, 0.0, 0.0], [0.0, 0.05, 0.0]]
    Xb = np.eye(4)
    want_d, want_a, want_b = W.nearest_points_coal(cap, Xa, cyl, Xb)
    fake = _FailingCoal(coal, fails)
    monkeypatch.setattr(W, "_coal", lambda: fake)
    d, a, b = W.nearest_points_coal(cap, Xa, cyl, Xb)
    deepest = deepest_overlap(cap, cyl)
    assert fake.calls == 4
    if fails == {1}:                    # the second try (1 nm off) is coal's answer
        assert abs(d[0] - want_d[0]) < 1e-6
        np.testing.assert_allclose(a[0], want_a[0], atol=1e-6)
        np.testing.assert_allclose(b[0], want_b[0], atol=1e-6)
    else:
        assert d[0] == -deepest and np.all(np.isnan(a[0])) and np.all(np.isnan(b[0]))
    np.testing.assert_array_equal(d[1:], want_d[1:])             # the others untouched
    np.testing.assert_array_equal(a[1:], want_a[1:])
    assert want_d[1] > 0 and want_d[0] < 0                       # apart, and overlapping
