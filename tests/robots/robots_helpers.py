"""Small arms built in code for the robot tests (independent of the model files)."""

import numpy as np

from coopsim.robots.model import RobotModel


def make_arm(a, alpha, d, theta=None, types=None, convention="standard", X_base=None,
             X_tool=None, q_min=None, q_max=None, name="test arm"):
    n = len(a)
    types = types or ["revolute"] * n
    z = np.zeros(n)
    return RobotModel(
        name=name, joint_names=tuple(f"j{i + 1}" for i in range(n)), joint_types=tuple(types),
        a=np.asarray(a, float), alpha=np.asarray(alpha, float), d=np.asarray(d, float),
        theta=z.copy() if theta is None else np.asarray(theta, float),
        q_min=np.full(n, -np.pi) if q_min is None else np.asarray(q_min, float),
        q_max=np.full(n, np.pi) if q_max is None else np.asarray(q_max, float),
        qd_max=np.full(n, np.inf), tau_max=np.full(n, np.inf), link_mass=z.copy(),
        link_com=np.zeros((n, 3)), link_inertia=np.zeros((n, 3, 3)), link_radius=z.copy(),
        gear_ratio=np.ones(n), encoder_counts=np.ones(n), motor_inertia=z.copy(),
        viscous_friction=z.copy(), coulomb_friction=z.copy(),
        X_base=np.eye(4) if X_base is None else np.asarray(X_base, float),
        X_tool=np.eye(4) if X_tool is None else np.asarray(X_tool, float),
        convention=convention)


def tx(a):
    X = np.eye(4)
    X[0, 3] = a
    return X


def rot_x(t):
    c, s = np.cos(t), np.sin(t)
    X = np.eye(4)
    X[1:3, 1:3] = [[c, -s], [s, c]]
    return X


def rot_z(t):
    c, s = np.cos(t), np.sin(t)
    X = np.eye(4)
    X[0:2, 0:2] = [[c, -s], [s, c]]
    return X


def tz(dz):
    X = np.eye(4)
    X[2, 3] = dz
    return X


def dh_product(q, a, alpha, d, theta, types=None, modified=False):
    """One configuration's FK by the textbook matrix product (the reference)."""
    X = np.eye(4)
    for i in range(len(a)):
        rev = types is None or types[i] == "revolute"
        th = theta[i] + (q[i] if rev else 0.0)
        di = d[i] + (0.0 if rev else q[i])
        if modified:
            X = X @ rot_x(alpha[i]) @ tx(a[i]) @ rot_z(th) @ tz(di)
        else:
            X = X @ rot_z(th) @ tz(di) @ tx(a[i]) @ rot_x(alpha[i])
    return X


def stanford_arm():
    """Stanford arm (standard DH): joint 3 prismatic."""
    return make_arm(a=[0, 0, 0, 0, 0, 0], alpha=np.radians([-90, 90, 0, -90, 90, 0]),
                    d=[0.412, 0.154, 0.3, 0, 0, 0.263],
                    types=["revolute", "revolute", "prismatic", "revolute", "revolute",
                           "revolute"],
                    q_min=[-np.pi, -np.pi, 0.0, -np.pi, -np.pi, -np.pi],
                    q_max=[np.pi, np.pi, 0.5, np.pi, np.pi, np.pi], name="Stanford")


def modified_arm():
    """A 6-joint arm in modified (Craig) DH with nonzero offsets and twists."""
    return make_arm(a=[0, 0.1, 0.4, 0.05, 0, 0], alpha=np.radians([0, -90, 0, -90, 90, -90]),
                    d=[0.3, 0, 0.05, 0.35, 0, 0.08], theta=[0, -0.3, 0.2, 0, 0, 0.1],
                    convention="modified", X_base=tz(0.1) @ rot_z(0.4),
                    X_tool=tz(0.12) @ rot_x(0.3), name="modified")
