"""Forward kinematics against hand-computed and published poses."""

import numpy as np
import pytest

from coopsim.robots import fk, forward_kinematics, joint_frames, load_model
from robots_helpers import dh_product, make_arm, modified_arm, rot_x, rot_z, stanford_arm, tx, tz

CM = 0.01
DEG = np.pi / 180


@pytest.fixture(scope="module")
def rhino():
    return load_model("rhino_xr3")


@pytest.fixture(scope="module")
def puma():
    return load_model("puma560")


def test_rhino_home_pose(rhino):
    X = forward_kinematics(rhino, np.zeros(5))[0]
    np.testing.assert_allclose(X[:3, 3], [46.67 * CM, 0, 9.21 * CM], atol=1e-12)
    np.testing.assert_allclose(X[:3, 2], [0, 0, -1], atol=1e-15)   # tool axis straight down


@pytest.mark.parametrize("q_deg, p_cm, z_axis", [
    # upper arm, forearm and wrist straight up; tool axis horizontal, outward
    ([0, -90, 0, 0, 0], [16.83, 0, 26.04 + 22.86 + 22.86 + 0.95], [1, 0, 0]),
    # waist turned 90 deg: the home pose turned onto the y axis
    ([90, 0, 0, 0, 0], [0, 46.67, 9.21], [0, 0, -1]),
    # elbow bent 90 deg down: forearm vertical, wrist pointing down, tool back at the base
    ([0, 0, 90, 0, 0], [22.86 - 16.83, 0, 26.04 - 22.86 - 0.95], [-1, 0, 0]),
    # tool roll alone changes no position
    ([0, 0, 0, 0, 77], [46.67, 0, 9.21], [0, 0, -1]),
])
def test_rhino_hand_worked_poses(rhino, q_deg, p_cm, z_axis):
    X = forward_kinematics(rhino, np.radians(q_deg))[0]
    np.testing.assert_allclose(X[:3, 3], np.array(p_cm) * CM, atol=1e-12)
    np.testing.assert_allclose(X[:3, 2], z_axis, atol=1e-15)


def test_rhino_roll_turns_tool_x_axis(rhino):
    X0 = forward_kinematics(rhino, np.zeros(5))[0]
    X1 = forward_kinematics(rhino, np.radians([0, 0, 0, 0, 30]))[0]
    # roll about the (downward) tool axis by 30 deg: x axis turns by 30 deg about -z_base
    np.testing.assert_allclose(X1[:3, 0], X0[:3, :3] @ [np.cos(DEG * 30), np.sin(DEG * 30), 0],
                               atol=1e-15)


def test_puma_home_pose_published(puma):
    X = forward_kinematics(puma, np.zeros(6))[0]
    np.testing.assert_allclose(X[:3, 3], [0.4521, -0.15005, 0.4318], atol=1e-12)
    np.testing.assert_allclose(X[:3, :3], np.eye(3), atol=1e-15)


@pytest.mark.parametrize("arm", ["rhino", "puma", "stanford", "modified"])
def test_fk_against_matrix_product(arm, rhino, puma):
    m = {"rhino": rhino, "puma": puma, "stanford": stanford_arm(),
         "modified": modified_arm()}[arm]
    rng = np.random.default_rng(2)
    q = rng.uniform(np.maximum(m.q_min, -3), np.minimum(m.q_max, 3), (20, m.n))
    X = forward_kinematics(m, q)
    for k in range(len(q)):
        ref = m.X_base @ dh_product(q[k], m.a, m.alpha, m.d, m.theta, m.joint_types,
                                    m.modified) @ m.X_tool
        np.testing.assert_allclose(X[k], ref, atol=1e-13)


def test_modified_dh_equals_equivalent_standard_description(puma):
    # Standard A_i = Rz Tz Tx Rx; shifting each Tx(a_i) Rx(alpha_i) onto the next row
    # gives the modified table (alpha_{i-1}, a_{i-1}) and a tool Tx(a_n) Rx(alpha_n).
    s = puma
    mod = make_arm(a=np.r_[0.0, s.a[:-1]], alpha=np.r_[0.0, s.alpha[:-1]], d=s.d,
                   theta=s.theta, convention="modified",
                   X_tool=tx(s.a[-1]) @ rot_x(s.alpha[-1]) @ s.X_tool)
    q = np.random.default_rng(3).uniform(-3, 3, (100, 6))
    np.testing.assert_allclose(forward_kinematics(mod, q), forward_kinematics(s, q), atol=1e-13)


def test_modified_dh_hand_computed_planar():
    # modified rows: (alpha0=0, a0=0, theta1), (alpha1=0, a1=L1, theta2); tool Tx(L2)
    L1, L2 = 0.5, 0.3
    m = make_arm(a=[0, L1], alpha=[0, 0], d=[0, 0], convention="modified", X_tool=tx(L2))
    t1, t2 = 0.4, -1.1
    X = forward_kinematics(m, [t1, t2])[0]
    np.testing.assert_allclose(X[:3, 3], [L1 * np.cos(t1) + L2 * np.cos(t1 + t2),
                                          L1 * np.sin(t1) + L2 * np.sin(t1 + t2), 0], atol=1e-15)
    frames = joint_frames(m, [t1, t2])[0]
    np.testing.assert_allclose(frames[2, :3, 3], [L1 * np.cos(t1), L1 * np.sin(t1), 0], atol=1e-15)


def test_prismatic_joint_moves_along_its_axis():
    m = stanford_arm()
    q = np.array([0.3, 0.7, 0.1, 0.2, -0.4, 0.5])
    dq = np.array([0, 0, 0.05, 0, 0, 0])
    f = joint_frames(m, q)[0]
    z2 = f[2, :3, 2]  # joint 3 slides along z of frame 2 (standard DH)
    np.testing.assert_allclose(forward_kinematics(m, q + dq)[0, :3, 3]
                               - forward_kinematics(m, q)[0, :3, 3], 0.05 * z2, atol=1e-15)


def test_base_and_tool_frames_compose(rhino):
    from dataclasses import replace
    X_base = tz(0.02) @ rot_z(np.pi)
    X_tool = tz(0.03)
    m = replace(rhino, X_base=X_base, X_tool=X_tool)
    q = np.random.default_rng(4).uniform(-1, 1, (10, 5))
    np.testing.assert_allclose(forward_kinematics(m, q),
                               X_base @ forward_kinematics(rhino, q) @ X_tool, atol=1e-15)


def test_batch_equals_loop_fk(puma):
    q = np.random.default_rng(5).uniform(-2, 2, (64, 6))
    batch = forward_kinematics(puma, q)
    loop = np.stack([forward_kinematics(puma, qi)[0] for qi in q])
    np.testing.assert_allclose(batch, loop, rtol=0, atol=1e-15)
    frames = joint_frames(puma, q)
    assert frames.shape == (64, 7, 4, 4)
    np.testing.assert_allclose(frames[:, -1] @ puma.X_tool, batch, atol=1e-15)


def test_fk_rejects_wrong_joint_count(puma):
    with pytest.raises(ValueError, match=r"expected shape \(N, 6\) joint vectors, got shape \(2, 5\)"):
        fk(np.zeros((2, 5)), **puma.dh_args())


@pytest.mark.parametrize("native", ["0", "1"])
def test_fk_into_out_gives_the_poses_it_returns(native, monkeypatch):
    """``fk(..., out=)``: the same poses written into the given array (a C-contiguous
    one, which the compiled kernel fills in place, and a strided view) and returned."""
    monkeypatch.setenv("COOPSIM_NATIVE", native)
    m = load_model("ur5e")
    q = np.random.default_rng(3).normal(size=(40, m.n))
    X = fk(q, X_tool=m.X_tool, **m.dh_args())
    for out in (np.full((40, 4, 4), np.nan), np.full((80, 4, 4), np.nan)[::2]):
        assert fk(q, X_tool=m.X_tool, out=out, **m.dh_args()) is out
        np.testing.assert_array_equal(out, X)
