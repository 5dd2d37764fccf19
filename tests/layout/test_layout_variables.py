"""--vary specs: parsing, one-line errors, grids that include both ends, samples."""

import numpy as np
import pytest

from coopsim.errors import InputError
from coopsim.layout.variables import MAX_CANDIDATES, grid, grid_count, parse_vary, sample

ROBOTS = ["left", "right", "arm.2"]


def test_parse_all_kinds():
    vs = parse_vary(["object.yaw=-5:5:2.5", "right.base.x=-8:0:1", "left.grasp.z=0:1",
                     "arm.2.base.yaw=-10:10:10", "duration_scale=0.5:1.5:0.25"], ROBOTS)
    assert [(v.target, v.robot, v.field) for v in vs] == [
        ("object", None, "yaw"), ("base", "right", "x"), ("grasp", "left", "z"),
        ("base", "arm.2", "yaw"), ("duration_scale", None, None)]
    assert [v.name for v in vs] == ["object.yaw", "right.base.x", "left.grasp.z",
                                    "arm.2.base.yaw", "duration_scale"]
    assert vs[2].step is None and vs[1].step == 1.0
    assert [v.kind for v in vs] == ["angle", "length", "length", "angle", "factor"]


def test_grid_includes_both_ends():
    v, = parse_vary(["right.base.x=-8:0:1"], ROBOTS)
    assert v.grid_values().tolist() == [-8, -7, -6, -5, -4, -3, -2, -1, 0]
    assert v.grid_count() == 9
    # a step that does not divide the range: HI is added, values without binary noise
    w, = parse_vary(["object.z=0:1:0.3"], ROBOTS)
    assert w.grid_values().tolist() == [0.0, 0.3, 0.6, 0.9, 1.0]
    assert w.grid_count() == 5
    one, = parse_vary(["object.x=2:2:1"], ROBOTS)
    assert one.grid_values().tolist() == [2.0]


def test_grid_order_and_count():
    vs = parse_vary(["object.x=0:1:1", "object.y=0:2:1"], ROBOTS)
    X = grid(vs)
    assert X.tolist() == [[0, 0], [0, 1], [0, 2], [1, 0], [1, 1], [1, 2]]
    assert grid_count(vs) == len(X)


@pytest.mark.parametrize("spec, words", [
    ("nobody.base.x=0:1:1", ["unknown robot 'nobody'", "left, right"]),
    ("right.base.roll=0:1:1", ["unknown field 'roll'", "x, y, z, yaw"]),
    ("right.grasp.yaw=0:1:1", ["unknown field 'yaw'", "x, y, z"]),
    ("right.tool.x=0:1:1", ["unknown field 'tool' of robot right"]),
    ("right.x=0:1:1", ["unknown field 'x' of robot right"]),
    ("object.w=0:1:1", ["unknown field 'w' of object"]),
    ("speed=0:1:1", ["unknown variable 'speed'"]),
    ("object.x=2:1:1", ["LO (2) is greater than HI (1)"]),
    ("object.x=0:1:0", ["STEP must be positive"]),
    ("object.x=0:1:-1", ["STEP must be positive"]),
    ("object.x=0:1:a", ["expected VAR=LO:HI"]),
    ("object.x", ["expected VAR=LO:HI"]),
    ("duration_scale=0:2:0.5", ["must be positive"]),
])
def test_bad_specs_are_one_line(spec, words):
    with pytest.raises(InputError) as exc:
        parse_vary([spec], ROBOTS)
    msg = str(exc.value)
    assert "\n" not in msg and spec in msg
    for w in words:
        assert w in msg


def test_twice_and_none():
    with pytest.raises(InputError, match="given twice"):
        parse_vary(["object.x=0:1:1", "object.x=0:2:1"], ROBOTS)
    with pytest.raises(InputError, match="at least one"):
        parse_vary([], ROBOTS)


def test_too_many_grid_points_refused_before_building():
    vs = parse_vary(["object.x=0:1000:1", "object.y=0:1000:1"], ROBOTS)
    assert grid_count(vs) == 1001 ** 2 > MAX_CANDIDATES
    with pytest.raises(InputError, match="more than the limit"):
        grid(vs)
    tiny = parse_vary(["object.x=0:1:1e-300"], ROBOTS)
    with pytest.raises(InputError, match="more than the limit"):
        grid(tiny)


def test_latin_hypercube_strata_and_seed():
    vs = parse_vary(["object.x=-10:10", "right.base.yaw=0:5"], ROBOTS)
    n = 50
    X = sample(vs, n, "lhs", seed=3)
    assert X.shape == (n, 2)
    # a Latin hypercube puts exactly one sample into each of the n strata per variable
    for j, v in enumerate(vs):
        strata = np.floor((X[:, j] - v.lo) / (v.hi - v.lo) * n).astype(int)
        assert sorted(strata.tolist()) == list(range(n))
    assert np.array_equal(X, sample(vs, n, "lhs", seed=3))
    assert not np.array_equal(X, sample(vs, n, "lhs", seed=4))
    R = sample(vs, n, "random", seed=3)
    assert np.all((R[:, 0] >= -10) & (R[:, 0] <= 10) & (R[:, 1] >= 0) & (R[:, 1] <= 5))
    with pytest.raises(InputError):
        sample(vs, 0)
    with pytest.raises(InputError):
        sample(vs, 10, "sobolish")
