"""Equations (1)-(6) against independent evidence: finite differences and composition."""

import numpy as np
import pytest

from coopsim.planning.cooperative import (constraint_residuals, tool_motion_from_object,
                                          tool_targets_from_object, twists_in_base)
from coopsim.spatial import (axis_angle_from_matrices, invert_transforms, matrices_from_axis_angle,
                             matrices_from_euler, transforms_from)


def _object_motion(t):
    """A smooth object motion with analytic pose only (derivatives taken numerically)."""
    p = np.stack([0.1 * np.sin(t), 0.05 * t ** 2, 0.2 + 0.03 * np.cos(2 * t)], axis=-1)
    ang = np.stack([0.3 * t, 0.2 * np.sin(t), 0.1 * t ** 2], axis=-1)
    return transforms_from(matrices_from_euler(ang, "ZYX"), p)


def _numeric_twist(fn, t, h=1e-5):
    Xp, Xm, X0 = fn(t + h), fn(t - h), fn(t)
    v = (Xp[:, :3, 3] - Xm[:, :3, 3]) / (2 * h)
    w = axis_angle_from_matrices(Xp[:, :3, :3] @ np.swapaxes(Xm[:, :3, :3], 1, 2),
                                 continuous=False) / (2 * h)
    a = (Xp[:, :3, 3] - 2 * X0[:, :3, 3] + Xm[:, :3, 3]) / h ** 2
    return v, w, a


def test_equation_1_composes_frames_in_monogram_order():
    rng = np.random.default_rng(3)
    X_RB = transforms_from(matrices_from_axis_angle(rng.normal(size=3)), rng.normal(size=3))
    X_PT = transforms_from(matrices_from_axis_angle(rng.normal(size=3)), rng.normal(size=3))
    X_RP = _object_motion(np.linspace(0, 2, 7))
    X_BT = tool_targets_from_object(X_RB, X_RP, X_PT)
    # the tool seen from R two ways: through the base and through the object
    assert np.allclose(X_RB @ X_BT, X_RP @ X_PT, atol=1e-14)
    pos, rot = constraint_residuals(X_RB, X_RP, X_PT, X_BT)
    assert pos.max() < 1e-14 and rot.max() < 1e-7


def test_residuals_measure_a_known_offset():
    X_RB = transforms_from(matrices_from_axis_angle([0, 0, np.pi]), [0.65, 0.455, 0.02])
    X_PT = transforms_from(None, [0, 0.11, 0])
    X_RP = _object_motion(np.linspace(0, 1, 5))
    X_BT = tool_targets_from_object(X_RB, X_RP, X_PT)
    bad = X_BT.copy()
    bad[:, :3, 3] += [0.003, -0.004, 0.0]                       # 5 mm off
    bad[:, :3, :3] = bad[:, :3, :3] @ matrices_from_axis_angle([0.0, 0.02, 0.0])
    pos, rot = constraint_residuals(X_RB, X_RP, X_PT, bad)
    assert np.allclose(pos, 0.005, atol=1e-12)
    assert np.allclose(rot, 0.02, atol=1e-9)


def test_equations_4_and_6_against_finite_differences():
    X_PT = transforms_from(matrices_from_axis_angle([0.3, -0.2, 0.1]), [0.0, 0.11, -0.02])
    t = np.linspace(0.2, 1.8, 9)
    v, w, a = _numeric_twist(_object_motion, t)
    h = 1e-4
    alpha = (_numeric_twist(_object_motion, t + h)[1] - _numeric_twist(_object_motion, t - h)[1]) / (2 * h)
    V = np.concatenate([v, w], axis=1)
    A = np.concatenate([a, alpha], axis=1)
    X_RT, V_RT, A_RT = tool_motion_from_object(_object_motion(t), V, A, X_PT)
    vt, wt, at = _numeric_twist(lambda s: _object_motion(s) @ X_PT, t)
    assert np.allclose(X_RT, _object_motion(t) @ X_PT)
    assert np.allclose(V_RT[:, :3], vt, atol=1e-7)
    assert np.allclose(V_RT[:, 3:], wt, atol=1e-7)
    assert np.allclose(A_RT[:, :3], at, atol=2e-4)
    assert np.allclose(A_RT[:, 3:], alpha, atol=1e-12)


def test_equation_5_expresses_twists_in_the_base_frame():
    rng = np.random.default_rng(0)
    R = matrices_from_axis_angle(rng.normal(size=3))
    X_RB = transforms_from(R, rng.normal(size=3))
    V_R = rng.normal(size=(4, 6))
    V_B = twists_in_base(X_RB, V_R)
    Ri = np.zeros((6, 6))
    Ri[:3, :3] = R
    Ri[3:, 3:] = R
    assert np.allclose(V_B, V_R @ Ri)                      # R_i^T v for each row
    assert np.allclose(np.einsum("ij,nj->ni", Ri, V_B), V_R)


@pytest.mark.parametrize("seed", [1, 2])
def test_invert_composition_identity(seed):
    rng = np.random.default_rng(seed)
    X = transforms_from(matrices_from_axis_angle(rng.normal(size=(5, 3))), rng.normal(size=(5, 3)))
    assert np.allclose(invert_transforms(X) @ X, np.eye(4), atol=1e-14)


@pytest.mark.parametrize("N", [0, 1, 5, 9000])
def test_compiled_motion_equals_numpy(native_on, monkeypatch, N):
    """tool_motion_from_object and motion_in_base through the compiled kernel
    (coopsim_rigid_motion) against their numpy bodies (COOPSIM_NATIVE=0), and
    motion_in_base against the composition of equations (1) and (5)."""
    from coopsim import _native
    from coopsim.planning.cooperative import motion_in_base
    rng = np.random.default_rng(N)
    X = _object_motion(np.linspace(0, 3, N))
    V, A = rng.normal(size=(N, 6)), rng.normal(size=(N, 6))
    X_PT = transforms_from(matrices_from_axis_angle([0.3, -0.2, 0.1]), [0.02, 0.11, -0.05])
    X_RB = transforms_from(matrices_from_axis_angle([0.0, 0.1, 2.5]), [0.6, -0.4, 0.02])
    out = {}
    for flag in ("1", "0"):
        monkeypatch.setenv(_native.ENV_SWITCH, flag)
        X_RT, V_RT, A_RT = tool_motion_from_object(X, V, A, X_PT)
        out[flag] = (X_RT, V_RT, A_RT) + motion_in_base(X_RB, X_RT, V_RT, A_RT)
    for a, b in zip(out["1"], out["0"]):
        assert a.shape == b.shape
        np.testing.assert_allclose(a, b, rtol=1e-13, atol=1e-14)
    X_BT, V_B, A_B = out["1"][3:]
    np.testing.assert_allclose(X_BT, tool_targets_from_object(X_RB, X, X_PT), atol=1e-14)
    np.testing.assert_allclose(V_B, twists_in_base(X_RB, out["1"][1]), atol=1e-14)
    np.testing.assert_allclose(A_B, twists_in_base(X_RB, out["1"][2]), atol=1e-14)


def test_motion_in_base_without_accelerations(monkeypatch):
    from coopsim import _native
    from coopsim.planning.cooperative import motion_in_base
    X = _object_motion(np.linspace(0, 1, 6))
    V = np.random.default_rng(1).normal(size=(6, 6))
    X_RB = transforms_from(matrices_from_axis_angle([0.0, 0.2, 1.0]), [0.5, 0.1, 0.0])
    for flag in ("1", "0"):
        monkeypatch.setenv(_native.ENV_SWITCH, flag)
        X_BT, V_B, A_B = motion_in_base(X_RB, X, V, None)
        assert A_B is None
        np.testing.assert_allclose(X_BT, invert_transforms(X_RB) @ X, atol=1e-14)
        np.testing.assert_allclose(V_B, twists_in_base(X_RB, V), atol=1e-14)


@pytest.mark.parametrize("N", [0, 1, 7, 5000])
def test_tool_motion_in_base_is_the_two_steps_in_one(native_on, monkeypatch, N):
    """Equations (1), (4)-(6) in one pass (tool_motion_in_base, one compiled call) give
    motion_in_base of tool_motion_from_object: the same values (== also takes a zero of
    the other sign as equal), compiled and numpy; and equation (1) as written."""
    from coopsim import _native
    from coopsim.planning.cooperative import motion_in_base, tool_motion_in_base
    rng = np.random.default_rng(N + 3)
    X = _object_motion(np.linspace(0, 2, N))
    V, A = rng.normal(size=(N, 6)), rng.normal(size=(N, 6))
    X_PT = transforms_from(matrices_from_axis_angle([-0.4, 0.2, 0.3]), [0.05, -0.12, 0.03])
    X_RB = transforms_from(matrices_from_axis_angle([0.1, 0.0, -2.0]), [-0.5, 0.3, 0.1])
    got = {}
    for flag in ("1", "0"):
        monkeypatch.setenv(_native.ENV_SWITCH, flag)
        one = tool_motion_in_base(X_RB, X, V, A, X_PT)
        two = motion_in_base(X_RB, *tool_motion_from_object(X, V, A, X_PT))
        for a, b in zip(one, two):
            assert a.shape == b.shape
            np.testing.assert_array_equal(a, b)
        got[flag] = one
    for a, b in zip(got["1"], got["0"]):
        np.testing.assert_allclose(a, b, rtol=1e-13, atol=1e-14)
    np.testing.assert_allclose(got["1"][0], tool_targets_from_object(X_RB, X, X_PT),
                               atol=1e-14)


def test_tool_motions_in_blocks_on_two_threads_equal_one_thread_bit_for_bit(native_on,
                                                                            monkeypatch):
    """Equations (1), (4)-(6) through the compiled kernel over blocks on the pool
    (pointers moved to each block's first sample): the bits of one thread."""
    from coopsim.planning.cooperative import tool_motion_in_base
    N = 20000
    rng = np.random.default_rng(9)
    X = _object_motion(np.linspace(0, 3, N))
    V, A = rng.normal(size=(N, 6)), rng.normal(size=(N, 6))
    X_PT = transforms_from(matrices_from_axis_angle([0.3, 0.1, -0.2]), [0.04, -0.1, 0.02])
    X_RB = transforms_from(matrices_from_axis_angle([0.0, 0.2, 1.5]), [0.4, -0.3, 0.05])
    got = {}
    for k in ("1", "2"):
        monkeypatch.setenv("COOPSIM_THREADS", k)
        got[k] = tool_motion_in_base(X_RB, X, V, A, X_PT)
    for a, b in zip(got["1"], got["2"]):
        np.testing.assert_array_equal(b, a)
    np.testing.assert_allclose(got["2"][0], tool_targets_from_object(X_RB, X, X_PT),
                               atol=1e-14)


def test_tool_motion_in_base_into_given_arrays(native_on):
    """out=: the compiled kernel writes into the arrays given and returns them; arrays
    of another shape or layout are refused."""
    from coopsim.planning.cooperative import tool_motion_in_base
    N = 40
    rng = np.random.default_rng(5)
    X = _object_motion(np.linspace(0, 1, N))
    V, A = rng.normal(size=(N, 6)), rng.normal(size=(N, 6))
    X_PT = transforms_from(matrices_from_axis_angle([0.2, 0.1, -0.3]), [0.1, 0.0, 0.02])
    X_RB = transforms_from(matrices_from_axis_angle([0.0, 0.0, 1.0]), [0.3, 0.2, 0.0])
    want = tool_motion_in_base(X_RB, X, V, A, X_PT)
    out = (np.empty((N, 4, 4)), np.empty((N, 6)), np.empty((N, 6)))
    got = tool_motion_in_base(X_RB, X, V, A, X_PT, out=out)
    for g, o, w in zip(got, out, want):
        assert g is o
        np.testing.assert_array_equal(g, w)
    with pytest.raises(ValueError, match="out"):
        tool_motion_in_base(X_RB, X, V, A, X_PT, out=(out[0], out[1], np.empty((N, 3))))
    with pytest.raises(ValueError, match="out"):
        tool_motion_in_base(X_RB, X, V, A, X_PT, out=(out[0], np.empty((N, 12))[:, :6], out[2]))
