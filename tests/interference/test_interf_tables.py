"""The pair tables kept between checks (interference.pairs.pair_table): reused only while
every value they are built from is the same, and the check's results then the same bits
as with tables built anew."""

import copy
import dataclasses

import numpy as np
import pytest

import coopsim.interference.pairs as pairs
from coopsim import plan_task
from coopsim.fileio.examples import EXAMPLES_DIR
from coopsim.fileio.task_file import load_task
from coopsim.interference import check_interference
from coopsim.planning.workcell import MeshShape, Obstacle


@pytest.fixture(scope="module")
def plan():
    task = dataclasses.replace(load_task(EXAMPLES_DIR / "paper_example1.yaml"), rate=40.0)
    return plan_task(task, interference=False, dynamics=False)


def _fresh(plan, **kw):
    """The check with every table built anew."""
    pairs.clear_tables()
    return check_interference(plan, **kw)


def _same(a, b):
    np.testing.assert_array_equal(a.min_distance, b.min_distance)
    np.testing.assert_array_equal(a.pair, b.pair)
    np.testing.assert_array_equal(a.per_robot_min, b.per_robot_min)
    for x, y in zip(a.collision_links, b.collision_links):
        np.testing.assert_array_equal(x, y)
    assert a.pair_names == b.pair_names
    assert a.min_clearance == b.min_clearance
    assert a.between == b.between
    np.testing.assert_array_equal(a.witness, b.witness)


def _with(plan, wc):
    return dataclasses.replace(plan, workcell=wc,
                               robots=[dataclasses.replace(r) for r in plan.robots])


def test_the_same_cell_reuses_its_table_and_gets_the_same_bits(plan):
    first = _fresh(plan)
    tab = pairs.pair_table(plan.workcell, True)
    assert pairs.pair_table(plan.workcell, True) is tab
    # a copy of the workcell with equal values (the same models): the same table
    assert pairs.pair_table(copy.copy(plan.workcell), True) is tab
    _same(check_interference(plan), first)
    # self collision off is another table
    assert pairs.pair_table(plan.workcell, False) is not tab
    _same(check_interference(plan, self_collision=False), _fresh(plan, self_collision=False))


def _moved_grasp(wc):
    rp = wc.robots[0]
    X_PT = rp.X_PT.copy()
    X_PT[2, 3] += 0.05
    return dataclasses.replace(wc, robots=[dataclasses.replace(rp, X_PT=X_PT)] + wc.robots[1:])


def _raised_base(wc):
    rp = wc.robots[1]
    X_RB = rp.X_RB.copy()
    X_RB[2, 3] += 0.2                   # a longer pedestal down to the floor
    return dataclasses.replace(wc, robots=wc.robots[:1] + [dataclasses.replace(rp, X_RB=X_RB)])


def _thicker_links(wc):
    rp = wc.robots[0]
    model = dataclasses.replace(rp.model, link_radius=np.asarray(rp.model.link_radius) * 1.5)
    return dataclasses.replace(wc, robots=[dataclasses.replace(rp, model=model)] + wc.robots[1:])


def _obstacle(wc, z=0.15):
    X = np.eye(4)
    X[:3, 3] = (0.0, 0.0, z)
    return dataclasses.replace(wc, obstacles=[Obstacle("post", X, np.array([0.03, 0.03, 0.05]))])


def _no_floor(wc):
    return dataclasses.replace(wc, floor_z=None)


def _longer_object(wc):
    return dataclasses.replace(wc, object=dataclasses.replace(
        wc.object, size=np.asarray(wc.object.size) * np.array([1.0, 1.4, 1.0])))


@pytest.mark.parametrize("change", [_moved_grasp, _raised_base, _thicker_links, _obstacle,
                                    _no_floor, _longer_object])
def test_a_changed_value_builds_a_new_table_with_the_results_of_a_fresh_one(plan, change):
    check_interference(plan)                     # the original cell's table kept
    kept = pairs.pair_table(plan.workcell, True)
    other = _with(plan, change(plan.workcell))
    assert pairs.pair_table(other.workcell, True) is not kept
    got = check_interference(other)
    _same(got, _fresh(other))
    # and back: the original cell's results unchanged
    _same(check_interference(plan), _fresh(plan))


def _own_copy(wc):
    """The cell with arrays of its own (placements, obstacles, the models' radii), the
    same read-only kinematic arrays (a deep copy's would be writable: never kept)."""
    robots = [dataclasses.replace(rp, X_PT=rp.X_PT.copy(), X_RB=rp.X_RB.copy(),
                                  model=dataclasses.replace(
                                      rp.model, link_radius=np.array(rp.model.link_radius)))
              for rp in wc.robots]
    return dataclasses.replace(wc, robots=robots, obstacles=list(wc.obstacles))


def test_values_changed_in_place_are_seen(plan):
    wc = _own_copy(plan.workcell)
    p = _with(plan, wc)
    check_interference(p)
    before = pairs.pair_table(wc, True)
    assert pairs.pair_table(wc, True) is before                  # kept
    steps = [
        lambda: wc.robots[0].X_PT.__setitem__((2, 3), wc.robots[0].X_PT[2, 3] + 0.05),
        lambda: wc.obstacles.append(Obstacle("post", _obstacle(wc).obstacles[0].X_RO,
                                             np.array([0.03, 0.03, 0.05]))),
        lambda: wc.obstacles[0].X_RO.__setitem__((2, 3), 0.3),   # moved in place
        lambda: setattr(wc, "floor_z", -0.01),
        # a (frozen) model's radius array written in place (not the first: the pedestal
        # reads that one)
        lambda: wc.robots[1].model.link_radius.__setitem__(2, 0.04),
        lambda: wc.robots[1].X_RB.__setitem__((2, 3), wc.robots[1].X_RB[2, 3] + 0.2),
    ]
    for step in steps:
        step()
        now = pairs.pair_table(wc, True)
        assert now is not before
        before = now
        _same(check_interference(p), _fresh(p))


def test_mesh_arrays_are_read_only_copies():
    v = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]])
    f = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    m = MeshShape(v, f)
    assert m.vertices is not v and v.flags.writeable        # the caller's not touched
    with pytest.raises(ValueError):
        m.vertices[0, 0] = 1.0
    with pytest.raises(ValueError):
        m.faces[0, 0] = 1
    assert m.faces.dtype == np.int64


def test_at_most_table_cache_cells_are_kept(plan):
    pairs.clear_tables()
    first = pairs.pair_table(plan.workcell, True)
    for k in range(pairs.TABLE_CACHE):
        pairs.pair_table(_obstacle(plan.workcell, z=0.1 + 0.01 * k), True)
    assert len(pairs._tables) == pairs.TABLE_CACHE
    assert pairs.pair_table(plan.workcell, True) is not first     # dropped, built anew


def test_a_cell_the_builders_reject_still_gets_their_error(plan):
    from coopsim.errors import InputError
    bad = dataclasses.replace(plan.workcell, object=dataclasses.replace(
        plan.workcell.object, size=np.array([0.1, -1.0, 0.1])))
    with pytest.raises(InputError, match="object.size|size"):
        pairs.pair_table(bad, True)


def test_a_cell_with_meshes_keeps_its_table_and_holds_what_its_key_names():
    task = load_task(EXAMPLES_DIR / "mesh_fixture.yaml")
    wc = task.workcell
    meshes = [ob.mesh for ob in wc.obstacles if ob.mesh is not None] + \
        ([wc.object.mesh] if getattr(wc.object, "mesh", None) is not None else [])
    assert meshes                                   # the example has a mesh
    pairs.clear_tables()
    tab = pairs.pair_table(wc, True)
    assert pairs.pair_table(wc, True) is tab
    held = [x for entry in pairs._tables.values() for x in entry[1]]
    for m in meshes:               # the meshes whose ids the key holds are kept alive
        assert any(h[0] is m for h in held if isinstance(h, tuple) and len(h) == 3)
    # a new mesh with the same values is another object: another table
    ob = next(o for o in wc.obstacles if o.mesh is not None) if any(
        o.mesh is not None for o in wc.obstacles) else None
    if ob is not None:
        other = dataclasses.replace(wc, obstacles=[
            dataclasses.replace(o, mesh=MeshShape(o.mesh.vertices, o.mesh.faces))
            if o is ob else o for o in wc.obstacles])
        assert pairs.pair_table(other, True) is not tab


def test_a_robot_moved_on_the_floor_shares_the_table_and_gets_its_own_results(plan):
    # the table does not depend on where a base stands, only on its pedestal's length:
    # a base moved along the floor reuses it, and the check (its frames from the
    # workcell checked now) gives the results of a table built anew
    check_interference(plan)
    kept = pairs.pair_table(plan.workcell, True)
    wc = plan.workcell
    rp = wc.robots[1]
    X_RB = rp.X_RB.copy()
    X_RB[0, 3] += 0.03
    moved = _with(plan, dataclasses.replace(
        wc, robots=wc.robots[:1] + [dataclasses.replace(rp, X_RB=X_RB)]))
    assert pairs.pair_table(moved.workcell, True) is kept
    got = check_interference(moved)
    _same(got, _fresh(moved))
    assert not np.array_equal(got.min_distance, check_interference(plan).min_distance)
