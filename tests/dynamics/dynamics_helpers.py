"""Arms, conversions and reference computations shared by the dynamics tests.

Everything here is computed independently of :mod:`coopsim.dynamics` (only the
forward kinematics of :mod:`coopsim.robots` is used), so it can serve as evidence.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from coopsim.fileio.model_file import model_from_data
from coopsim.fileio.yamlsrc import load_yaml_text
from coopsim.robots.kinematics import fk_frames
from coopsim.robots.model import MODIFIED, PRISMATIC, REVOLUTE, STANDARD, RobotModel

G0 = 9.81

#: A planar 2-link arm (standard DH, joint axes along z, in the base x-y plane):
#: uniform-ish links with COM at mid-length (com = -l/2 on x of frame i).
PLANAR_2LINK_YAML = """
name: planar 2-link
units: {length: m, angle: rad, mass: kg}
convention: standard
joints:
  - name: shoulder
    dh: {theta: 0, d: 0, a: 0.8, alpha: 0}
    limits: {min: -3.2, max: 3.2}
    link: {mass: 3.0, com: [-0.4, 0, 0], inertia: [0.01, 0.16, 0.16, 0, 0, 0]}
  - name: elbow
    dh: {theta: 0, d: 0, a: 0.6, alpha: 0}
    limits: {min: -3.2, max: 3.2}
    link: {mass: 2.0, com: [-0.3, 0, 0], inertia: [0.01, 0.07, 0.06, 0, 0, 0]}
"""
L1, L2, M1, M2, LC1, LC2, I1, I2 = 0.8, 0.6, 3.0, 2.0, 0.4, 0.3, 0.16, 0.06


def planar_2link() -> RobotModel:
    data, src = load_yaml_text(PLANAR_2LINK_YAML, "planar.yaml")
    return model_from_data(data, src)


def planar_2link_torques(q, qd, qdd, g=G0):
    """Closed-form torques of the planar 2-link arm, gravity along -y of the base.

    The textbook Lagrangian result (e.g. Spong, Hutchinson & Vidyasagar, section 7.3):
    ``tau = M(q) qdd + C(q, qd) qd + g(q)``.
    """
    q, qd, qdd = (np.atleast_2d(np.asarray(x, dtype=float)) for x in (q, qd, qdd))
    c1, c2 = np.cos(q[:, 0]), np.cos(q[:, 1])
    s2 = np.sin(q[:, 1])
    c12 = np.cos(q[:, 0] + q[:, 1])
    m11 = M1 * LC1 ** 2 + M2 * (L1 ** 2 + LC2 ** 2 + 2 * L1 * LC2 * c2) + I1 + I2
    m12 = M2 * (LC2 ** 2 + L1 * LC2 * c2) + I2
    m22 = M2 * LC2 ** 2 + I2
    h = -M2 * L1 * LC2 * s2
    g1 = (M1 * LC1 + M2 * L1) * g * c1 + M2 * LC2 * g * c12
    g2 = M2 * LC2 * g * c12
    t1 = m11 * qdd[:, 0] + m12 * qdd[:, 1] + h * qd[:, 1] ** 2 + 2 * h * qd[:, 0] * qd[:, 1] + g1
    t2 = m12 * qdd[:, 0] + m22 * qdd[:, 1] - h * qd[:, 0] ** 2 + g2
    return np.stack([t1, t2], axis=1)


def _rx(t):
    c, s = np.cos(t), np.sin(t)
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


def to_modified(model: RobotModel) -> RobotModel:
    """The same arm described in modified (Craig) DH.

    Standard ``A_i = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i)`` regroups as
    ``Rz Tz [Tx(a_1) Rx(alpha_1) Rz(theta_2) Tz(d_2)] ...``: modified row i holds
    ``(alpha_{i-1}, a_{i-1})`` of the standard table, row 1 has zeros, and the last
    ``Tx(a_n) Rx(alpha_n)`` moves into the tool frame. Modified link frame i sits
    ``Tx(a_i) Rx(alpha_i)`` before standard link frame i, so the link's COM becomes
    ``[a_i, 0, 0] + Rx(alpha_i) com`` and its inertia ``Rx I Rx^T``.
    """
    assert model.convention == STANDARD
    n = model.n
    a_m = np.concatenate([[0.0], model.a[:-1]])
    al_m = np.concatenate([[0.0], model.alpha[:-1]])
    com, inertia = np.empty((n, 3)), np.empty((n, 3, 3))
    for i in range(n):
        R = _rx(model.alpha[i])
        com[i] = np.array([model.a[i], 0.0, 0.0]) + R @ model.link_com[i]
        inertia[i] = R @ model.link_inertia[i] @ R.T
    T_last = np.eye(4)
    T_last[:3, :3] = _rx(model.alpha[-1])
    T_last[0, 3] = model.a[-1]
    return dataclasses.replace(model, a=a_m, alpha=al_m, link_com=com, link_inertia=inertia,
                               X_tool=T_last @ model.X_tool, convention=MODIFIED)


def random_arm(rng, modified=False, n=5, prismatic=(2,)) -> RobotModel:
    """An arm with random DH table, inertias, drives; joints in ``prismatic`` slide."""
    A = rng.normal(size=(n, 3, 3))
    X_base = np.eye(4)
    X_base[:3, :3] = _rx(0.3)
    X_base[:3, 3] = [0.05, -0.1, 0.2]
    X_tool = np.eye(4)
    X_tool[:3, 3] = [0.02, 0.01, 0.1]
    return RobotModel(
        name="random", joint_names=tuple(f"j{i + 1}" for i in range(n)),
        joint_types=tuple(PRISMATIC if i in prismatic else REVOLUTE for i in range(n)),
        a=rng.uniform(-0.3, 0.3, n), alpha=rng.uniform(-np.pi, np.pi, n),
        d=rng.uniform(-0.2, 0.2, n), theta=rng.uniform(-np.pi, np.pi, n),
        q_min=np.full(n, -4.0), q_max=np.full(n, 4.0), qd_max=np.full(n, np.inf),
        tau_max=np.full(n, np.inf), link_mass=rng.uniform(0.5, 4.0, n),
        link_com=rng.normal(scale=0.1, size=(n, 3)),
        link_inertia=0.02 * (A @ np.swapaxes(A, 1, 2) + 0.1 * np.eye(3)),
        link_radius=np.full(n, 0.05), gear_ratio=rng.uniform(20, 120, n),
        encoder_counts=np.full(n, 500.0), motor_inertia=rng.uniform(1e-5, 1e-4, n),
        viscous_friction=rng.uniform(0, 2, n), coulomb_friction=rng.uniform(0, 1, n),
        X_base=X_base, X_tool=X_tool, convention=MODIFIED if modified else STANDARD)


def link_velocities(model: RobotModel, q, qd):
    """COM velocities ``(N, n, 3)`` and angular velocities ``(N, n, 3)`` of each link.

    Sum of joint contributions (joint j moves links j..n): revolute
    ``omega += z_j qd_j``, ``v_c += z_j x (p_c - o_j) qd_j``; prismatic
    ``v_c += z_j qd_j``. Axes from the forward kinematics.
    """
    frames = fk_frames(q, **model.dh_args())
    n = model.n
    R, o = frames[:, :, :3, :3], frames[:, :, :3, 3]
    p_c = o[:, 1:] + np.einsum("nkij,kj->nki", R[:, 1:], model.link_com)
    N = len(q)
    v = np.zeros((N, n, 3))
    w = np.zeros((N, n, 3))
    for j in range(n):
        k = j + 1 if model.modified else j
        z, oj = R[:, k, :, 2], o[:, k]
        for i in range(j, n):
            if model.is_revolute[j]:
                w[:, i] += z * qd[:, j:j + 1]
                v[:, i] += np.cross(z, p_c[:, i] - oj) * qd[:, j:j + 1]
            else:
                v[:, i] += z * qd[:, j:j + 1]
    return p_c, v, w, R[:, 1:]


def energy(model: RobotModel, q, qd, gravity, rotors=False):
    """Kinetic + potential energy ``(N,)`` (see :func:`kinetic_potential`)."""
    ke, pe = kinetic_potential(model, q, qd, gravity, rotors)
    return ke + pe


def lagrangian(model: RobotModel, q, qd, gravity, rotors=False):
    """``L = KE - PE`` ``(N,)``."""
    ke, pe = kinetic_potential(model, q, qd, gravity, rotors)
    return ke - pe


def kinetic_potential(model: RobotModel, q, qd, gravity, rotors=False):
    """Kinetic and potential energy ``(N,)`` each: sum 1/2 m v_c^2 + 1/2 w^T I w and
    sum -m g . p_c.

    With ``rotors`` the reflected rotor energy ``1/2 G^2 J_m qd^2`` is added.
    """
    p_c, v, w, R = link_velocities(model, q, qd)
    I_B = R @ model.link_inertia[None] @ np.swapaxes(R, -1, -2)
    ke = 0.5 * np.einsum("k,nki,nki->n", model.link_mass, v, v)
    ke += 0.5 * np.einsum("nki,nkij,nkj->n", w, I_B, w)
    pe = -np.einsum("k,nki,i->n", model.link_mass, p_c, np.asarray(gravity))
    if rotors:
        ke += 0.5 * np.sum(model.gear_ratio ** 2 * model.motor_inertia * qd ** 2, axis=1)
    return ke, pe


def lagrange_torques(model: RobotModel, qf, qdf, t, gravity, rotors=False, h_t=1e-4,
                     h=1e-4):
    """Torques ``(N, n)`` from Lagrange's equations by finite differences:
    ``tau_j = d/dt dL/dqd_j - dL/dq_j`` along the motion ``qf(t)``, ``qdf(t)``.

    ``dL/dqd`` is exact under central differences (L is quadratic in qd); the time
    derivative and ``dL/dq`` are central differences with steps ``h_t`` and ``h``.
    """
    n = model.n
    E = np.eye(n)

    def dL_dqd(tt):
        q, qd = qf(tt), qdf(tt)
        return np.stack([(lagrangian(model, q, qd + h * E[j], gravity, rotors)
                          - lagrangian(model, q, qd - h * E[j], gravity, rotors)) / (2 * h)
                         for j in range(n)], axis=1)

    q, qd = qf(t), qdf(t)
    ddt = (dL_dqd(t + h_t) - dL_dqd(t - h_t)) / (2 * h_t)
    dq = np.stack([(lagrangian(model, q + h * E[j], qd, gravity, rotors)
                    - lagrangian(model, q - h * E[j], qd, gravity, rotors)) / (2 * h)
                   for j in range(n)], axis=1)
    return ddt - dq


def smooth_trajectory(rng, n, n_freq=3):
    """A random smooth joint motion: functions ``q(t), qd(t), qdd(t)`` -> (N, n)."""
    A = rng.uniform(0.2, 0.8, (n_freq, n))
    om = rng.uniform(0.5, 3.0, (n_freq, n))
    ph = rng.uniform(0, 2 * np.pi, (n_freq, n))
    q0 = rng.uniform(-1, 1, n)

    def q(t):
        t = np.asarray(t, dtype=float)[:, None, None]
        return q0 + np.sum(A * np.sin(om * t + ph), axis=1)

    def qd(t):
        t = np.asarray(t, dtype=float)[:, None, None]
        return np.sum(A * om * np.cos(om * t + ph), axis=1)

    def qdd(t):
        t = np.asarray(t, dtype=float)[:, None, None]
        return -np.sum(A * om ** 2 * np.sin(om * t + ph), axis=1)

    return q, qd, qdd


# --- workcells and plans -------------------------------------------------------------

def rz(t):
    c, s = np.cos(t), np.sin(t)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1.0]])


def symmetric_pair(mass=2.0, q=(0.0, -0.4, 0.7, -0.9, 0.0), half_width=0.55):
    """Two Rhino XR-3 arms facing each other across x = 0.

    Robot 1 stands at (-half_width, 0, 0), robot 2 at (+half_width, 0, 0) turned by
    180 deg about z; both at joint vector ``q`` (waist 0), so the whole second arm is
    the first turned by 180 deg about the vertical z axis. The symmetric box object's
    origin (its centre of mass) lies midway between the tool points, on that axis.
    Returns ``(workcell, q)``.
    """
    from coopsim.fileio.model_file import load_model
    from coopsim.planning.workcell import ObjectSpec, RobotPlacement, Workcell
    from coopsim.robots.kinematics import forward_kinematics
    from coopsim.spatial import invert_transforms, transforms_from

    model = load_model("rhino_xr3")
    q = np.asarray(q, dtype=float)
    X_RB = [transforms_from(np.eye(3), [-half_width, 0, 0]),
            transforms_from(rz(np.pi), [half_width, 0, 0])]
    X_RT = [X @ forward_kinematics(model, q)[0] for X in X_RB]
    X_RP = transforms_from(np.eye(3), 0.5 * (X_RT[0][:3, 3] + X_RT[1][:3, 3]))
    robots = [RobotPlacement(name=f"r{i + 1}", model=model, X_RB=X_RB[i],
                             X_PT=invert_transforms(X_RP) @ X_RT[i], q_home=q, q_start=q)
              for i in range(2)]
    lx = X_RT[1][0, 3] - X_RT[0][0, 3]
    obj = ObjectSpec(name="bar", mass=mass, inertia=np.diag([0.001, 0.02, 0.02]) * mass,
                     shape="box", size=np.array([lx, 0.03, 0.03]), X_RP0=X_RP)
    return Workcell(name="pair", robots=robots, object=obj), q


def planar_in_vertical_plane(tau_max=None):
    """One planar 2-link arm whose base x-y plane is the reference x-z plane (y up)."""
    from coopsim.planning.workcell import ObjectSpec, RobotPlacement, Workcell
    from coopsim.spatial import transforms_from

    model = planar_2link()
    if tau_max is not None:
        model = dataclasses.replace(model, tau_max=np.asarray(tau_max, dtype=float))
    X_RB = transforms_from(_rx(np.pi / 2))        # base y -> reference z
    rp = RobotPlacement(name="arm", model=model, X_RB=X_RB, X_PT=np.eye(4),
                        q_home=np.zeros(2), q_start=np.zeros(2))
    obj = ObjectSpec(name="none", mass=0.0, inertia=np.zeros((3, 3)), shape="box",
                     size=np.ones(3) * 0.01, X_RP0=np.eye(4))
    return Workcell(name="planar", robots=[rp], object=obj)
