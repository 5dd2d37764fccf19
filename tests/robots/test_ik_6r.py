"""Closed-form IK of OPW and UR-type 6R arms: the shipped models' FK against the published
tables, the structure detected from the joint axes (DH and URDF, any axis directions),
FK of every branch equal to the target on 100,000 random reachable poses."""

import numpy as np
import pytest

from coopsim.fileio.urdf import load_urdf
from coopsim.fileio.urdf_write import opw_urdf
from coopsim.robots import forward_kinematics, load_model
from coopsim.robots.ik import inverse_kinematics
from coopsim.robots.ik_6r import analytic_family, ik_6r
from coopsim.spatial import pose_errors


def dh_std(theta, d, a, alpha):
    ct, st, ca, sa = np.cos(theta), np.sin(theta), np.cos(alpha), np.sin(alpha)
    return np.array([[ct, -st * ca, st * sa, a * ct], [st, ct * ca, -ct * sa, a * st],
                     [0, sa, ca, d], [0, 0, 0, 1.0]])


UR5E = dict(a=[0, -0.425, -0.3922, 0, 0, 0], d=[0.1625, 0, 0, 0.1333, 0.0997, 0.0996],
            alpha=np.array([1, 0, 0, 1, -1, 0]) * np.pi / 2)
KR6 = dict(a1=0.025, a2=-0.035, b=0.0, c1=0.400, c2=0.315, c3=0.365, c4=0.080,
           offsets=(0, -np.pi / 2, 0, 0, 0, 0), signs=(-1, 1, 1, -1, 1, -1))
IRB2400 = dict(a1=0.100, a2=-0.135, b=0.0, c1=0.615, c2=0.705, c3=0.755, c4=0.085,
               offsets=(0, 0, -np.pi / 2, 0, 0, 0), signs=(1,) * 6)


def opw_fk(p, q):
    """The paper's forward kinematics from the seven lengths (written out here)."""
    th = np.asarray(q) * np.asarray(p["signs"]) - np.asarray(p["offsets"])
    t1, t2, t3, t4, t5, t6 = th
    psi = np.arctan2(p["a2"], p["c3"])
    k = np.hypot(p["a2"], p["c3"])
    cx1 = p["c2"] * np.sin(t2) + k * np.sin(t2 + t3 + psi) + p["a1"]
    cz1 = p["c2"] * np.cos(t2) + k * np.cos(t2 + t3 + psi)
    c = np.array([cx1 * np.cos(t1) - p["b"] * np.sin(t1),
                  cx1 * np.sin(t1) + p["b"] * np.cos(t1), cz1 + p["c1"]])

    def rz(t):
        return np.array([[np.cos(t), -np.sin(t), 0], [np.sin(t), np.cos(t), 0], [0, 0, 1]])

    def ry(t):
        return np.array([[np.cos(t), 0, np.sin(t)], [0, 1, 0], [-np.sin(t), 0, np.cos(t)]])

    R = rz(t1) @ ry(t2 + t3) @ rz(t4) @ ry(t5) @ rz(t6)
    X = np.eye(4)
    X[:3, :3] = R
    X[:3, 3] = c + p["c4"] * R[:, 2]
    return X


def test_shipped_ur5e_is_the_published_dh_table():
    m = load_model("ur5e")
    assert m.is_chain and m.n == 6
    rng = np.random.default_rng(0)
    for q in rng.uniform(-np.pi, np.pi, (50, 6)):
        X = np.eye(4)
        for i in range(6):
            X = X @ dh_std(q[i], UR5E["d"][i], UR5E["a"][i], UR5E["alpha"][i])
        np.testing.assert_allclose(forward_kinematics(m, q)[0], X, atol=1e-12)
    assert analytic_family(m)["family"] == "ur"


def test_shipped_kr6_is_the_published_opw_parameters():
    m = load_model("kr6_r700")
    rng = np.random.default_rng(1)
    for q in rng.uniform(-np.pi, np.pi, (50, 6)):
        np.testing.assert_allclose(forward_kinematics(m, q)[0], opw_fk(KR6, q), atol=1e-12)
    assert analytic_family(m)["family"] == "opw"


def _arm(name, tmp_path):
    if name == "irb2400":
        p = tmp_path / "irb2400.urdf"
        p.write_text(opw_urdf("irb2400", **IRB2400))
        return load_urdf(p)
    return load_model(name)


@pytest.mark.parametrize("name, family", [("puma560", "opw"), ("ur5e", "ur"),
                                          ("kr6_r700", "opw"), ("irb2400", "opw")])
def test_every_branch_round_trips_on_100000_poses(tmp_path, name, family):
    m = _arm(name, tmp_path)
    assert analytic_family(m)["family"] == family
    rng = np.random.default_rng(7)
    N = 100_000
    q0 = rng.uniform(-np.pi, np.pi, (N, 6))
    X = forward_kinematics(m, q0)                    # reachable by construction
    q_all, valid = ik_6r(m, X, all_branches=True)
    # limits do not matter for the round trip: count branches reached in the workspace
    wide = m.__class__(**{**m.__dict__, "q_min": np.full(6, -50.0), "q_max": np.full(6, 50.0),
                          "extras": {}})
    q_all, valid = ik_6r(wide, X, all_branches=True)
    assert valid.any(axis=1).all()                  # every pose solved by some branch
    assert valid.mean() > 0.4                       # most branches exist for most poses
    for b in range(8):
        ok = valid[:, b]
        pe, re = pose_errors(forward_kinematics(m, q_all[ok, b]), X[ok])
        assert pe.max() <= 1e-10 and re.max() <= 1e-10, (b, pe.max(), re.max())
    # the branch nearest the original configuration is the original configuration
    r = ik_6r(wide, X[:2000], seed=q0[:2000])
    d = np.angle(np.exp(1j * (r.q - q0[:2000])))
    assert np.mean(np.abs(d).max(axis=1) < 1e-7) > 0.999


def test_detected_with_flipped_axes_and_moved_base(tmp_path):
    """The same UR5e with joint axes written the other way round and a base offset: the
    structure is still found (the signs come from the axes) and the IK still exact."""
    import re
    text = load_model("ur5e").extras["urdf_text"]
    for j in ("elbow_joint", "wrist_2_joint"):
        text = re.sub(rf'(<joint name="{j}".*?)<axis xyz="0 0 1.0"/>', r'\1<axis xyz="0 0 -1"/>',
                      text, flags=re.S)
    text = text.replace('<joint name="shoulder_pan_joint" type="revolute">\n    <parent link="base"/>\n'
                        '    <child link="link1"/>\n    <origin xyz="0 0 0"',
                        '<joint name="shoulder_pan_joint" type="revolute">\n    <parent link="base"/>\n'
                        '    <child link="link1"/>\n    <origin xyz="0.1 -0.2 0.3"')
    assert text.count('<axis xyz="0 0 -1"/>') == 2 and 'xyz="0.1 -0.2 0.3"' in text
    p = tmp_path / "flipped.urdf"
    p.write_text(text)
    m = load_urdf(p)
    assert analytic_family(m)["family"] == "ur"
    rng = np.random.default_rng(3)
    q = rng.uniform(-3, 3, (500, 6))
    X = forward_kinematics(m, q)
    r = inverse_kinematics(m, X, seed=q + 0.001)
    assert r.method == "closed_form" and r.ok.all()
    np.testing.assert_allclose(r.q, q, atol=1e-8)
    # the flipped joints really turn the other way: same poses at negated angles
    ref = load_model("ur5e")
    qf = q.copy()
    qf[:, [2, 4]] *= -1
    np.testing.assert_allclose(forward_kinematics(m, q)[:, :3, :3],
                               forward_kinematics(ref, qf)[:, :3, :3], atol=1e-12)


def test_not_detected_without_the_structure():
    from robots_helpers import make_arm
    H = np.pi / 2
    # a PUMA with an offset wrist (a4 != 0): no spherical wrist, not OPW
    bad = make_arm([0, 0.4318, 0.0203, 0.01, 0, 0], [H, 0, -H, H, -H, 0],
                   [0, 0, 0.15005, 0.4318, 0, 0])
    assert analytic_family(bad) is None
    # UR with axes 2 and 3 not parallel
    bad = make_arm([0, -0.425, -0.3922, 0, 0, 0], [H, 0.01, 0, H, -H, 0],
                   [0.1625, 0, 0, 0.1333, 0.0997, 0.0996])
    assert analytic_family(bad) is None


def test_unreachable_pose_reported():
    m = load_model("ur5e")
    X = np.eye(4)
    X[:3, 3] = [3.0, 0, 0.5]                         # beyond the arm's ~0.85 m reach
    r = inverse_kinematics(m, X)
    assert r.method == "closed_form" and not r.ok[0] and not r.reachable[0]
    assert r.reach_excess[0] > 1.0
