"""The blocked, bound-culled interference check against a dense all-pairs reference.

The check runs on the samples only (``continuous=False``: the random joints jump between
samples). The reference below evaluates every pair column at every sample with the plain public
kernels (``capsule_capsule_distance``, ``capsule_box_distance``,
``capsule_plane_distance``) and reduces the full ``(N, P)`` matrix directly; the check
must give the same per-sample minimum, pair, per-robot minima, collision flags,
collision links and per-category minima on random configurations of mixed robots, for
block sizes that cut the samples into many blocks.
"""

import tracemalloc

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

import coopsim.interference.blocks as check_mod
from coopsim.fileio.model_file import load_model
from coopsim.interference import check_interference
from coopsim.interference.distance import (capsule_box_distance, capsule_capsule_distance,
                                           capsule_plane_distance)
from coopsim.interference.geometry import (capsule_layout, pedestal_length, robot_capsules,
                                           tool_offset)
from coopsim.interference.solids import (box_box_distance, box_plane_distance, coal_shape,
                                         cylinder_plane_distance, segment_cylinder_distance,
                                         segment_pose, signed_distance_coal)
from coopsim.planning.assemble import plan_from_joint_motion
from coopsim.planning.workcell import ObjectSpec, Obstacle, RobotPlacement, Workcell

RHINO = load_model("rhino_xr3")
PUMA = load_model("puma560")


def _pose(rng, centre, spread, angle=np.pi):
    X = np.eye(4)
    X[:3, :3] = Rotation.from_rotvec(rng.normal(size=3) * angle / 3).as_matrix()
    X[:3, 3] = np.asarray(centre) + rng.uniform(-spread, spread, 3)
    return X


def _base(angle, p):
    X = np.eye(4)
    c, s = np.cos(angle), np.sin(angle)
    X[:2, :2] = [[c, -s], [s, c]]
    X[:3, 3] = p
    return X


def _random_plan(shape="box", N=300, seed=0, spread=1.0):
    """Two Rhinos and a Puma close enough to touch, random joints at every sample.

    ``spread`` scales the bases' distances from the first robot (and the obstacle's):
    with 3 the robots never meet and the floor and self distances are the smallest.
    """
    rng = np.random.default_rng(seed)
    models = [RHINO, RHINO, PUMA]
    bases = [_base(0.0, (0.0, 0.0, 0.0)), _base(np.pi, (0.55 * spread, 0.05, 0.0)),
             _base(np.pi / 2, (0.3, -0.75 * spread, -0.3))]
    size = np.array([0.06, 0.3, 0.04]) if shape == "box" else np.array([0.04, 0.3])
    X_RP0 = _pose(rng, (0.3, 0.0, 0.2), 0.0)
    obj = ObjectSpec("part", 1.0, np.eye(3) * 1e-3, shape, size, X_RP0)
    robots = [RobotPlacement(f"r{i + 1}", m, X, _pose(rng, (0.0, 0.0, 0.0), 0.1),
                             np.zeros(m.n), np.zeros(m.n))
              for i, (m, X) in enumerate(zip(models, bases))]
    obstacles = [Obstacle("crate", _pose(rng, (0.3, 0.4 * spread, 0.1), 0.0, angle=1.0),
                          np.array([0.1, 0.08, 0.1]))]
    wc = Workcell("random", robots, obj, floor_z=0.02, obstacles=obstacles)
    t = np.arange(N) * 0.01
    q = [rng.uniform(m.q_min, m.q_max, size=(N, m.n)) for m in models]
    X_RP = np.stack([_pose(rng, (0.3, 0.0, 0.25), 0.25) for _ in range(N)])
    grasped = rng.random((N, 3)) < 0.3
    return plan_from_joint_motion(wc, t, q, X_RP=X_RP, grasped=grasped)


def _self_link_pairs(lay):
    """Non-adjacent link pairs whose links in between are longer than the two radii."""
    rad = [float(lay.radius[lay.link == j].max(initial=0.0)) for j in range(lay.n_links)]
    return {(i, j) for i in range(lay.n_links) for j in range(i + 2, lay.n_links)
            if lay.link_length[i + 1:j].sum() > rad[i] + rad[j]}


def _reference(plan, clearance, margin, self_collision):
    """Dense all pairs at all samples with the plain kernels; the straightforward result."""
    wc = plan.workcell
    thr = clearance + margin
    N = len(plan.t)
    lays = [capsule_layout(rp.model, pedestal_length(rp.model, rp.X_RB, wc.floor_z))
            for rp in wc.robots]
    caps = [robot_capsules(rp.model, tr.frames, lay)
            for rp, tr, lay in zip(wc.robots, plan.robots, lays)]

    def name(i, c):
        return f"{wc.robots[i].name}.{lays[i].capsule_name(c)}"

    def shared(i):
        return [c for c in range(lays[i].n_capsules) if not lays[i].self_only[c]]

    def own(i, c):
        return (i, int(lays[i].link[c]))

    cols = []                      # (distances (N,), name pair, owners)
    for i in range(len(lays)):
        (pi, qi), ri = caps[i], lays[i].radius
        for j in range(i + 1, len(lays)):
            (pj, qj), rj = caps[j], lays[j].radius
            for a in shared(i):
                for b in shared(j):
                    d = capsule_capsule_distance(pi[:, a], qi[:, a], ri[a], pj[:, b], qj[:, b],
                                                 rj[b])
                    cols.append((d, (name(i, a), name(j, b)), (own(i, a), own(j, b))))
        if self_collision:
            links = _self_link_pairs(lays[i])
            lay = lays[i]
            plain = [c for c in shared(i) if lay.kind[c] != "base"]
            pairs = [(a, b) for a in plain for b in plain if a < b
                     and tuple(sorted((lay.link[a], lay.link[b]))) in links]
            pairs += [(min(a, f), max(a, f)) for f in np.flatnonzero(lay.self_only)
                      for a in plain if lay.link[a] == lay.partner[f]]
            for a, b in sorted(pairs):
                d = capsule_capsule_distance(pi[:, a], qi[:, a], ri[a], pi[:, b],
                                             qi[:, b], ri[b])
                cols.append((d, (name(i, a), name(i, b)), (own(i, a), own(i, b))))
    X_RP = plan.X_RP
    size = np.asarray(wc.object.size, dtype=float)
    for i, (rp, tr) in enumerate(zip(wc.robots, plan.robots)):
        (p, q), lay, n = caps[i], lays[i], rp.model.n
        tip = (tr.frames[:, n] @ rp.model.X_tool)[:, :3, 3]
        grasp = (X_RP @ rp.X_PT)[:, :3, 3]
        near = np.linalg.norm(tip - grasp, axis=1) < lay.link_length[n - 1] + tool_offset(
            rp.model)
        for c in shared(i):
            if wc.object.shape == "box":
                d = capsule_box_distance(p[:, c], q[:, c], lay.radius[c], X_RP, size / 2)
            else:
                d = _capsule_cylinder(p[:, c], q[:, c], lay.radius[c], X_RP, size[0],
                                      size[1])
            if lay.link[c] >= n - 1:
                d = np.where(tr.grasped | near, np.inf, d)
            cols.append((d, (name(i, c), "object"), (own(i, c), None)))
    for i in range(len(lays)):
        (p, q), lay = caps[i], lays[i]
        for c in shared(i):
            if lay.link[c] < 1 or lay.kind[c] == "base":
                continue
            d = capsule_plane_distance(p[:, c], q[:, c], lay.radius[c], [0.0, 0.0, 1.0],
                                       wc.floor_z)
            cols.append((d, (name(i, c), "floor"), (own(i, c), None)))
        for ob in wc.obstacles:
            for c in shared(i):
                d = capsule_box_distance(p[:, c], q[:, c], lay.radius[c], ob.X_RO,
                                         ob.half_extents)
                cols.append((d, (name(i, c), f"obstacle:{ob.name}"), (own(i, c), None)))
    everyone = [(r, None) for r in range(len(lays))]
    # the object rests at its first and last pose: only penetration counts there
    rest = np.zeros(N, dtype=bool)
    rest[[0, -1]] = True

    def resting(d):
        return np.where(rest & (d >= 0), np.inf, d)

    R, o = X_RP[:, :3, :3], X_RP[:, :3, 3]
    if wc.object.shape == "box":
        d = box_plane_distance(R, o, size / 2, wc.floor_z)
    else:
        d = cylinder_plane_distance(R, o, size[0], size[1] / 2, wc.floor_z)
    cols.append((resting(d), ("object", "floor"), everyone))
    for ob in wc.obstacles:
        Rb, ob_o = ob.X_RO[:3, :3], ob.X_RO[:3, 3]
        Rrel = Rb.T @ R
        crel = (o - ob_o) @ Rb
        if wc.object.shape == "box":
            d = box_box_distance(Rrel, crel, size / 2, ob.half_extents)
        else:
            X = np.tile(np.eye(4), (N, 1, 1))
            X[:, :3, :3], X[:, :3, 3] = Rrel, crel
            d = signed_distance_coal(coal_shape("cylinder", radius=size[0], length=size[1]), X,
                                     coal_shape("box", half_extents=ob.half_extents), np.eye(4))
        cols.append((resting(d), ("object", f"obstacle:{ob.name}"), everyone))
    D = np.stack([c[0] for c in cols], axis=1)                     # (N, P)
    names = list(dict.fromkeys(c[1] for c in cols))
    col_name = np.array([names.index(c[1]) for c in cols])
    best = np.argmin(D, axis=1)
    dmin = D[np.arange(N), best]
    per_robot = np.full((len(lays), N), np.inf)
    links = [np.zeros((N, lay.n_links), dtype=bool) for lay in lays]
    for c, (d, _, owners) in enumerate(cols):
        for o in owners:
            if o is not None:
                per_robot[o[0]] = np.minimum(per_robot[o[0]], d)
                if o[1] is not None:
                    links[o[0]][:, o[1]] |= d < thr
    categories = {}
    for cat in ("robot-robot", "robot-object", "environment", "self"):
        sel = np.array([_category(c[1], c[2]) == cat for c in cols])
        if not np.any(sel):
            continue
        Dc = D[:, sel]
        m = Dc.min()
        if not np.isfinite(m):
            continue
        k = int(np.flatnonzero((Dc == m).any(axis=1))[0])       # first sample reaching it
        col = np.flatnonzero(sel)[np.flatnonzero(Dc[k] == m)[0]]    # lowest column there
        categories[cat] = (m, k, names[col_name[col]])
    return dict(min_distance=dmin, pair=np.where(np.isfinite(dmin), col_name[best], -1),
                pair_names=names, per_robot_min=per_robot, links=links, P=D.shape[1], D=D,
                owners=[c[2] for c in cols], col_names=[c[1] for c in cols],
                categories=categories)


def _capsule_cylinder(p, q, r, X, radius, length):
    """Capsules (world ``(N, 3)``) to the cylinder at ``X`` ``(N, 4, 4)``: the public
    kernels, golden section apart and coal for the capsules that enter it."""
    R, o = X[:, :3, :3], X[:, :3, 3]
    pl = np.einsum("nji,nj->ni", R, p - o)
    ql = np.einsum("nji,nj->ni", R, q - o)
    d = segment_cylinder_distance(pl.T, ql.T, radius, length / 2) - r
    for k in np.flatnonzero(d < 0):
        Xc, L = segment_pose(p[k:k + 1], q[k:k + 1])
        d[k] = signed_distance_coal(coal_shape("capsule", radius=r, length=L[0]), Xc,
                                    coal_shape("cylinder", radius=radius, length=length),
                                    X[k:k + 1])[0]
    return d


def _category(names, owners):
    """Category of a reference column from its names and owners."""
    if names[1] == "object":
        return "robot-object"
    if names[0] == "object":
        return "environment"
    if names[1] == "floor" or names[1].startswith("obstacle:"):
        return "environment"
    return "self" if owners[0][0] == owners[1][0] else "robot-robot"


def _assert_same(res, ref, thr):
    assert res.pair_names == ref["pair_names"]
    assert res.n_pairs_checked == ref["P"]
    np.testing.assert_allclose(res.min_distance, ref["min_distance"], rtol=0, atol=1e-12)
    np.testing.assert_array_equal(res.pair, ref["pair"])
    np.testing.assert_allclose(res.per_robot_min, ref["per_robot_min"], rtol=0, atol=1e-12)
    np.testing.assert_array_equal(res.in_collision, ref["per_robot_min"] < thr)
    for got, want in zip(res.collision_links, ref["links"]):
        np.testing.assert_array_equal(got, want)
    k = int(np.argmin(ref["min_distance"]))
    assert res.min_clearance.sample == k
    assert res.min_clearance.pair == ref["pair_names"][ref["pair"][k]]
    assert set(res.categories) == set(ref["categories"])
    for name, (m, k, pair) in ref["categories"].items():
        ev = res.categories[name]
        assert ev.value == pytest.approx(m, rel=0, abs=1e-12), name
        assert (ev.sample, ev.pair, ev.time) == (k, pair, res.t[k]), name
    # the worst collision is the deepest penetration, with its pair
    if np.min(ref["min_distance"]) < thr:
        w = res.worst_collision
        assert w.value == pytest.approx(np.min(ref["min_distance"]), rel=0, abs=1e-12)
        assert w.pair == ref["pair_names"][ref["pair"][w.sample]]
        assert thr - w.value == pytest.approx(np.max(thr - ref["per_robot_min"]), abs=1e-12)
    else:
        assert res.worst_collision is None


# "1": the compiled kernel for the primitive pairs (where built), "0": numpy only
NATIVE = pytest.mark.parametrize("native", ["1", "0"])


@NATIVE
@pytest.mark.parametrize("shape", ["box", "cylinder"])
@pytest.mark.parametrize("clearance,margin,self_collision",
                         [(0.0, 0.0, True), (0.03, 0.01, True), (0.0, 0.0, False)])
def test_blocked_culled_check_equals_dense_reference(monkeypatch, shape, clearance, margin,
                                                     self_collision, native):
    monkeypatch.setenv("COOPSIM_NATIVE", native)
    plan = _random_plan(shape, seed=3 if shape == "box" else 4)
    ref = _reference(plan, clearance, margin, self_collision)
    thr = clearance + margin
    # the random scene must hold both close and distant pairs, collisions and clear samples
    assert 0.05 < np.mean(ref["per_robot_min"] < thr) < 0.95
    # ... and samples where a robot's smallest distance is to the object
    assert any(np.any(ref["D"][:, c] == ref["per_robot_min"][o[0][0]])
               for c, (nm, o) in enumerate(zip(ref["col_names"], ref["owners"]))
               if nm[1] == "object")
    monkeypatch.setattr(check_mod, "SAMPLE_BLOCK", 37)         # many blocks, a ragged last
    res = check_interference(plan, clearance, margin, self_collision, continuous=False)
    _assert_same(res, ref, thr)


def test_category_minima_survive_the_culling(monkeypatch):
    monkeypatch.setenv("COOPSIM_NATIVE", "0")       # counts the numpy kernel's pairs
    # robots 1.1 m and more apart: at every sample each robot's nearest is the floor,
    # its own links or the object, so the per-sample rule alone would skip most
    # robot-robot pairs (here also the one of the smallest distance over the plan);
    # the robot-robot minimum must still be the dense one
    plan = _random_plan("box", N=200, seed=7, spread=2.0)
    ref = _reference(plan, 0.0, 0.0, True)
    rr = [c for c, (nm, o) in enumerate(zip(ref["col_names"], ref["owners"]))
          if _category(nm, o) == "robot-robot"]
    D_rr = ref["D"][:, rr].min(axis=1)
    assert np.all(D_rr > ref["per_robot_min"].max(axis=0))      # never a robot's nearest
    assert ref["categories"]["robot-robot"][0] > 0.3
    evaluated = []
    exact = check_mod._cc_exact

    def counting(A, Dv, radius, fi, fj, ci, cj):
        evaluated.append(len(fi))
        return exact(A, Dv, radius, fi, fj, ci, cj)

    monkeypatch.setattr(check_mod, "_cc_exact", counting)
    monkeypatch.setattr(check_mod, "SAMPLE_BLOCK", 23)
    res = check_interference(plan, continuous=False)
    _assert_same(res, ref, 0.0)
    # and the culling still works: far fewer exact capsule pairs than the dense count
    assert sum(evaluated) < 0.2 * len(rr) * len(plan.t)


@NATIVE
def test_result_does_not_depend_on_the_block_size(monkeypatch, native):
    monkeypatch.setenv("COOPSIM_NATIVE", native)
    plan = _random_plan("box", N=120, seed=5)
    ref = _reference(plan, 0.01, 0.0, True)
    for block in (1, 16, 4096):
        monkeypatch.setattr(check_mod, "SAMPLE_BLOCK", block)
        _assert_same(check_interference(plan, 0.01, continuous=False), ref, 0.01)
    # the pair budget shrinks the block when there are many pairs
    monkeypatch.setattr(check_mod, "SAMPLE_BLOCK", 4096)
    monkeypatch.setattr(check_mod, "PAIR_BLOCK", 500)
    monkeypatch.setattr(check_mod, "MIN_BLOCK", 1)
    _assert_same(check_interference(plan, 0.01, continuous=False), ref, 0.01)


def _traced_peak(plan):
    tracemalloc.start()
    try:
        check_interference(plan, continuous=False)
        return tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()


def test_peak_memory_grows_only_with_the_outputs(monkeypatch):
    # with blocks of 64 samples the intermediates stay the same size; what grows with N
    # is the result: min_distance, pair (8 + 8 B), per robot its minimum (8 B), flags
    # and link flags (1 + n + 1 B), the closest pair's column and witness points
    # (8 + 48 B), a few (N,) temporaries of the final reduction.
    # The dense computation it replaced held ~12 KB per sample for two robots.
    monkeypatch.setattr(check_mod, "SAMPLE_BLOCK", 64)
    plans = [_random_plan("box", N=n, seed=6) for n in (256, 2048)]
    for p in plans:                       # two robots only
        p.workcell.robots = p.workcell.robots[:2]
        p.robots = p.robots[:2]
    small, large = (_traced_peak(p) for p in plans)
    per_sample = (large - small) / (2048 - 256)
    outputs = 8 + 8 + 2 * (8 + 1 + 6) + 8 + 48
    print(f"peak {small} B at 256 samples, {large} B at 2048: {per_sample:.0f} B per sample")
    assert per_sample < 3 * outputs + 64


def test_close_robot_pairs_run_in_bounded_chunks(monkeypatch):
    monkeypatch.setenv("COOPSIM_NATIVE", "0")       # the numpy code's chunks
    # many capsule pairs left after the bounds are evaluated in chunks of about
    # PAIR_BLOCK entries (memory stays bounded when robots crowd together), with the
    # same result as the dense reference
    plan = _random_plan("box", N=120, seed=5)
    ref = _reference(plan, 0.01, 0.0, True)
    sizes, per_pair = [], [0]
    culled = check_mod._cc_culled

    def spy(st, g, A, Dv, Mid, ext, k, loc):
        if g.kind == "robots":
            sizes.append(len(k))
            per_pair[0] = int(g.extra["count"].max())   # capsule pairs of one robot pair
        return culled(st, g, A, Dv, Mid, ext, k, loc)

    monkeypatch.setattr(check_mod, "_cc_culled", spy)
    monkeypatch.setattr(check_mod, "PAIR_BLOCK", 60)
    _assert_same(check_interference(plan, 0.01, continuous=False), ref, 0.01)
    # a chunk ends at the robot pair that crosses the budget
    assert len(sizes) > 1 and max(sizes) <= 60 + per_pair[0]
