"""Display data of the viewer: subsampling, link polylines, static and per-sample data."""

from __future__ import annotations

import json
from dataclasses import replace
from types import SimpleNamespace

import numpy as np
import pytest
from viz_plans import make_plan

from coopsim.errors import InputError
from coopsim.status import Status
from coopsim.robots.kinematics import fk_frames
from coopsim.spatial import transforms_from
from coopsim.viz import display_indices, link_polylines, viewer_data
from coopsim.viz._data import PALETTE


# --- subsampling ------------------------------------------------------------------------
def test_display_indices_uniform_grid_hand_computed():
    t = np.linspace(0.0, 10.0, 10001)              # 1 kHz for 10 s
    idx = display_indices(t, 30.0)
    assert len(idx) == 301                         # 10 s * 30 /s + 1
    # shown times are the nearest samples to k/30 s: sample round(k * 1000 / 30)
    np.testing.assert_array_equal(idx, np.rint(np.arange(301) * 1000 / 30).astype(int))
    assert idx[0] == 0 and idx[-1] == 10000


def test_display_indices_keeps_sparse_plans_whole():
    t = np.linspace(0.0, 2.0, 21)                  # 10 samples/s, below 30
    np.testing.assert_array_equal(display_indices(t, 30.0), np.arange(21))
    np.testing.assert_array_equal(display_indices([0.0], 30.0), [0])


def test_display_indices_irregular_grid_respects_rate():
    rng = np.random.default_rng(3)
    t = np.sort(np.concatenate([[0.0, 5.0], rng.uniform(0, 5, 3000)]))
    idx = display_indices(t, 12.0)
    assert len(idx) <= 5 * 12 + 1
    assert idx[0] == 0 and idx[-1] == len(t) - 1
    assert np.all(np.diff(idx) > 0)
    # each shown sample is the nearest one to its grid time
    grid = np.linspace(0, 5, 61)
    nearest = np.abs(t[None, :] - grid[:, None]).argmin(axis=1)
    np.testing.assert_array_equal(idx, np.unique(nearest))


@pytest.mark.parametrize("rate", [0, -1.0, float("nan"), float("inf"), "30"])
def test_display_indices_rejects_bad_rate(rate):
    with pytest.raises(InputError, match=r"max_rate: expected a finite number"):
        display_indices(np.linspace(0, 1, 11), rate)


# --- link polylines -----------------------------------------------------------------------
def test_polyline_of_rhino_at_zero_matches_published_tool_point(rhino):
    frames = fk_frames(np.zeros((1, rhino.n)), **rhino.dh_args())
    pts = link_polylines(frames, rhino.a, False, rhino.X_tool, rhino.tool_length)
    assert pts.shape == (1, 2 * rhino.n + 2, 3)
    # rhino_xr3.yaml: "at q = 0 the tool tip is at (46.67, 0, 9.21) cm"
    np.testing.assert_allclose(pts[0, -1], [0.4667, 0.0, 0.0921], atol=1e-4)
    # waist column: from the base straight up by d1 = 26.04 cm
    np.testing.assert_allclose(pts[0, 1], [0, 0, 0.2604], atol=1e-12)


def test_polyline_elbows_follow_d_along_previous_z(rhino):
    """Standard DH: the elbow is o_{i-1} + d_i z_{i-1} (computed there as o_i - a_i x_i)."""
    q = np.random.default_rng(0).uniform(-1, 1, (7, rhino.n))
    F = fk_frames(q, **rhino.dh_args())
    pts = link_polylines(F, rhino.a, False, rhino.X_tool)
    expected = F[:, :-1, :3, 3] + rhino.d[None, :, None] * F[:, :-1, :3, 2]
    np.testing.assert_allclose(pts[:, 1:-1:2], expected, atol=1e-12)
    np.testing.assert_allclose(pts[:, 2:-1:2], F[:, 1:, :3, 3], atol=1e-12)


def test_polyline_modified_dh_elbow_is_d_back_along_z():
    """Modified DH: origin i = elbow + d_i z_i."""
    rng = np.random.default_rng(1)
    n = 4
    a, alpha, d, th = (rng.uniform(-0.3, 0.3, n) for _ in range(4))
    q = rng.uniform(-1, 1, (5, n))
    F = fk_frames(q, a=a, alpha=alpha, d=d, theta=th, is_revolute=np.ones(n, bool),
                  X_base=np.eye(4), modified=True)
    pts = link_polylines(F, a, True, np.eye(4))
    expected = F[:, 1:, :3, 3] - d[None, :, None] * F[:, 1:, :3, 2]
    np.testing.assert_allclose(pts[:, 1:-1:2], expected, atol=1e-12)


def test_polyline_tool_end(rhino):
    F = fk_frames(np.zeros((1, rhino.n)), **rhino.dh_args())
    # no tool offset: tool_length along z_n
    pts = link_polylines(F, rhino.a, False, np.eye(4), tool_length=0.05)
    np.testing.assert_allclose(pts[0, -1], F[0, -1, :3, 3] + 0.05 * F[0, -1, :3, 2])
    # a tool offset wins over tool_length
    X_tool = transforms_from(np.eye(3), [0.0, 0.01, 0.03])
    pts = link_polylines(F, rhino.a, False, X_tool, tool_length=0.05)
    np.testing.assert_allclose(pts[0, -1], F[0, -1, :3, 3] + F[0, -1, :3, :3] @ [0, 0.01, 0.03])


# --- viewer data ------------------------------------------------------------------------------
def test_viewer_data_per_sample_arrays(rhino):
    plan = make_plan(rhino, 2, duration=4.0, rate=100.0)         # 401 samples
    d = viewer_data(plan, max_rate=30.0)
    json.dumps(d, allow_nan=False)                               # JSON-able
    M = 121
    assert d["n_samples"] == 401 and d["n_shown"] == M and len(d["t"]) == M
    assert len(d["phase"]) == M and len(d["object_pose"]) == 12 * M
    shown = np.array(d["sample_index"])
    np.testing.assert_allclose(d["t"], plan.t[shown], atol=5e-5)
    assert [d["phases"][c] for c in d["phase"]] == [plan.phase_names[i] for i in shown]
    for r, tr, rp in zip(d["robots"], plan.robots, plan.workcell.robots):
        n = rp.model.n
        assert len(r["points"]) == M * (2 * n + 2) * 3
        assert len(r["tool"]) == 12 * M and len(r["status"]) == M
        P = np.array(r["points"]).reshape(M, 2 * n + 2, 3)
        # frame origins are the plan's joint frames (reference frame), rounded to 0.1 mm
        np.testing.assert_allclose(P[:, 0:-1:2], tr.frames[shown][:, :, :3, 3], atol=5.1e-5)
        # tool pose = frames[:, n] @ X_tool, as rows of [R | p]
        X = np.array(r["tool"]).reshape(M, 3, 4)
        X_RT = tr.frames[shown][:, n] @ rp.model.X_tool
        np.testing.assert_allclose(X, X_RT[:, :3, :4], atol=5.1e-5)
        # the tool end point is the tool frame's origin (the Rhino's d5 reaches the tip)
        np.testing.assert_allclose(P[:, -1], X_RT[:, :3, 3], atol=5.1e-5)
        np.testing.assert_allclose(r["base"], rp.X_RB[:3, :4].ravel(), atol=5.1e-5)
        assert len(r["segment_radius"]) == 2 * n + 1 and len(r["joint_radius"]) == n + 1
        np.testing.assert_allclose(r["link_radius"], rp.model.link_radius)


def test_viewer_data_rounds_to_tenth_of_millimetre(rhino):
    d = viewer_data(make_plan(rhino, 2, duration=1.0, rate=50.0))
    pts = np.array(d["robots"][0]["points"])
    np.testing.assert_allclose(pts * 1e4, np.rint(pts * 1e4), atol=1e-6)


def test_viewer_data_static_fields(rhino):
    plan = make_plan(rhino, 2, colors=["#AA0000", None])
    d = viewer_data(plan)
    assert [r["name"] for r in d["robots"]] == ["robot1", "robot2"]
    assert d["robots"][0]["color"] == "#aa0000"          # the placement's colour
    assert d["robots"][1]["color"] == PALETTE[1]         # automatic: palette by index
    assert d["object"] == {"name": "bar", "shape": "box", "size": [0.03, 0.3, 0.03]}
    assert d["floor_z"] == 0.0
    assert d["units"]["length"] == "cm" and d["units"]["length_factor"] == 0.01
    assert d["task"] == "lift the bar" and d["title"] == "lift the bar — coopsim"
    assert {s["name"]: s["bit"] for s in d["status_bits"]} == {s.name: int(s) for s in Status}
    assert d["phases"][:3] == ["home", "single", "cooperation"]
    assert viewer_data(plan, title="Example 1")["title"] == "Example 1"
    # the bounds hold every drawn point
    lo, hi = np.array(d["bounds"][:3]), np.array(d["bounds"][3:])
    P = np.array(d["robots"][0]["points"]).reshape(-1, 3)
    assert np.all(P >= lo - 1e-9) and np.all(P <= hi + 1e-9)


def test_distinct_automatic_colours(rhino):
    d = viewer_data(make_plan(rhino, 3))
    colours = [r["color"] for r in d["robots"]]
    assert len(set(colours)) == 3


def test_bad_colour_names_the_field(rhino):
    plan = make_plan(rhino, 2, colors=[None, "blue"])
    with pytest.raises(InputError, match=r"robots\[1\]\.color: expected a colour like"):
        viewer_data(plan)


def test_wrong_joint_count_is_input_error(rhino):
    plan = make_plan(rhino, 2, duration=1.0, rate=20.0)
    plan.robots[1].q = plan.robots[1].q[:, :-1]
    with pytest.raises(InputError, match=r"robots\[1\]\.q: expected shape \(\.\.\., 5\)"):
        viewer_data(plan)


def test_status_of_unshown_samples_is_kept(rhino):
    """A one-sample violation between two shown samples marks the nearer shown one."""
    plan = make_plan(rhino, 2, duration=10.0, rate=1000.0)
    shown = display_indices(plan.t, 30.0)
    assert shown[1] == 33
    plan.set_status(0, Status.JOINT_LIMIT, np.arange(10001) == 16)        # nearer 0
    plan.set_status(1, Status.NEAR_SINGULAR, np.arange(10001) == 17)      # nearer 33
    plan.set_status(1, Status.COLLISION, np.arange(10001) == 5000)        # itself shown
    d = viewer_data(plan)
    s0, s1 = np.array(d["robots"][0]["status"]), np.array(d["robots"][1]["status"])
    assert s0[0] == Status.JOINT_LIMIT and not s0[1:].any()
    assert s1[1] == Status.NEAR_SINGULAR
    k = int(np.flatnonzero(shown == 5000)[0])
    assert s1[k] == Status.COLLISION
    assert np.count_nonzero(s1) == 2


def test_collision_links_as_bit_masks(rhino):
    plan = make_plan(rhino, 2, duration=1.0, rate=10.0)             # 11 samples, all shown
    links0 = np.zeros((11, rhino.n + 1), bool)
    links0[3, 1] = True                                              # link 1 at sample 3
    links0[4, [0, rhino.n]] = True                                   # link 0 and the tool
    links1 = np.zeros((11, rhino.n + 1), bool)
    plan.interference = SimpleNamespace(collision_links=[links0, links1])
    d = viewer_data(plan)
    c0 = d["robots"][0]["collision"]
    assert c0[3] == 2 and c0[4] == 1 + 2 ** rhino.n and c0[0] == 0
    assert d["robots"][1]["collision"] == [0] * 11
    plan.interference = None
    assert viewer_data(plan)["robots"][0]["collision"] is None


def test_cylinder_object_and_obstacles(rhino):
    from coopsim.planning import Obstacle

    plan = make_plan(rhino, 2, duration=1.0, rate=10.0, shape="cylinder")
    X = transforms_from(np.eye(3), [2.0, 0.0, 0.1])
    plan.workcell.obstacles.append(Obstacle("post", X, np.array([0.1, 0.1, 0.3])))
    d = viewer_data(plan)
    assert d["object"]["shape"] == "cylinder" and d["object"]["size"] == [0.02, 0.3]
    assert d["obstacles"][0]["name"] == "post"
    assert d["bounds"][3] == pytest.approx(2.1)          # the obstacle's far corner


def test_mismatched_robot_count(rhino):
    plan = make_plan(rhino, 2, duration=1.0, rate=10.0)
    plan.robots.pop()
    with pytest.raises(InputError, match=r"robots: the plan has 1 robot trajectories"):
        viewer_data(plan)


def test_modified_model_plan(rhino):
    """Viewer data of a plan whose model uses modified DH is built from the same frames."""
    m = replace(rhino, convention="modified")
    plan = make_plan(m, 2, duration=1.0, rate=10.0)
    d = viewer_data(plan)
    P = np.array(d["robots"][0]["points"]).reshape(11, -1, 3)
    F = plan.robots[0].frames
    expected = F[:, 1:, :3, 3] - m.d[None, :, None] * F[:, 1:, :3, 2]
    np.testing.assert_allclose(P[:, 1:-1:2], expected, atol=5.1e-5)


def test_witness_points_that_are_not_numbers_after_rounding_are_none(rhino):
    """A witness coordinate that rounding to the micrometre turns into infinity (1e307 m:
    coal's output where its solver failed, found by the fuzzer) or NaN is shown as no
    witness, and the viewer's data stays valid JSON; the others are kept."""
    plan = make_plan(rhino)
    N = plan.n_samples
    W = np.zeros((N, 2, 3))
    W[:, 1, 2] = 0.25
    W[1] = 1e307
    W[2, 0, 0] = np.nan
    plan.interference = SimpleNamespace(min_distance=np.full(N, 0.1), pair=np.zeros(N, int),
                                        pair_names=[("robot1", "robot2")], witness=W,
                                        threshold=0.0, clearance=0.0, margin=0.0,
                                        collision_links=None)
    data = viewer_data(plan, max_rate=1e6)
    json.dumps(data, allow_nan=False)
    inter = data["interference"]
    shown = list(data["sample_index"])
    assert inter["has_witness"][shown.index(1)] is False
    assert inter["has_witness"][shown.index(2)] is False
    k = shown.index(3)
    assert inter["has_witness"][k] is True
    assert inter["witness"][6 * k + 5] == 0.25
