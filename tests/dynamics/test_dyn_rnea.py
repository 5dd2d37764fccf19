"""Recursive Newton-Euler inverse dynamics: hand-worked cases, energy, conventions."""

import dataclasses

import numpy as np
import pytest

from coopsim.dynamics.rnea import drive_torques, inverse_dynamics, rnea
from coopsim.errors import InputError
from coopsim.fileio.model_file import load_model
from coopsim.robots.kinematics import geometric_jacobian
from coopsim.robots.kinematics import forward_kinematics
from dynamics_helpers import (G0, L1, LC1, LC2, M1, M2, energy, lagrange_torques,
                              planar_2link, planar_2link_torques, random_arm,
                              smooth_trajectory, to_modified)

GRAV_Y = np.array([0.0, -G0, 0.0])   # planar arm: gravity along -y of its base


def _no_drives(model):
    z = np.zeros(model.n)
    return dataclasses.replace(model, motor_inertia=z, viscous_friction=z, coulomb_friction=z)


def test_planar_static_gravity_hand_worked():
    m = planar_2link()
    # q = 0: both links horizontal; q = (pi/2, 0): upright; (0, pi/2): forearm up.
    q = np.array([[0.0, 0.0], [np.pi / 2, 0.0], [0.0, np.pi / 2], [np.pi / 4, -np.pi / 4]])
    z = np.zeros_like(q)
    tau = inverse_dynamics(m, q, z, z, GRAV_Y)
    g = G0
    expected = np.array([
        [(M1 * LC1 + M2 * (L1 + LC2)) * g, M2 * LC2 * g],     # 3*.4 + 2*1.1 = 3.4 kg m
        [0.0, 0.0],
        [(M1 * LC1 + M2 * L1) * g, 0.0],
        [(M1 * LC1 + M2 * L1) * g * np.cos(np.pi / 4) + M2 * LC2 * g, M2 * LC2 * g],
    ])
    np.testing.assert_allclose(tau[0], [3.4 * g, 0.6 * g], atol=1e-12)
    np.testing.assert_allclose(tau, expected, atol=1e-12)


def test_planar_full_dynamics_closed_form():
    m = planar_2link()
    rng = np.random.default_rng(1)
    q, qd, qdd = (rng.uniform(-2, 2, (50, 2)) for _ in range(3))
    tau = inverse_dynamics(m, q, qd, qdd, GRAV_Y)
    np.testing.assert_allclose(tau, planar_2link_torques(q, qd, qdd), rtol=1e-12, atol=1e-12)


def test_static_tool_force_is_jacobian_transpose():
    m = _no_drives(load_model("puma560"))
    rng = np.random.default_rng(2)
    q = rng.uniform(-1.5, 1.5, (20, m.n))
    z = np.zeros_like(q)
    f_ext = rng.normal(size=(20, 6))          # environment on the arm at the tool point
    tau = inverse_dynamics(m, q, z, z, np.zeros(3), f_tool=f_ext)
    J = geometric_jacobian(m, q)
    np.testing.assert_allclose(tau, -np.einsum("nji,nj->ni", J, f_ext), atol=1e-12)


@pytest.mark.parametrize("which", ["rhino_xr3", "puma560", "random_std", "random_mod"])
def test_power_balance(which):
    """sum(tau . qd) == d/dt (kinetic + potential) without load or friction."""
    rng = np.random.default_rng(3)
    if which.startswith("random"):
        m = random_arm(rng, modified=which.endswith("mod"))
    else:
        m = load_model(which)
    m = _no_drives(m)
    g = np.array([0.3, -1.0, -9.7])
    qf, qdf, qddf = smooth_trajectory(rng, m.n)
    t = np.linspace(0.0, 3.0, 25)
    tau = inverse_dynamics(m, qf(t), qdf(t), qddf(t), g)
    power = np.sum(tau * qdf(t), axis=1)
    h = 1e-5
    dE = (energy(m, qf(t + h), qdf(t + h), g) - energy(m, qf(t - h), qdf(t - h), g)) / (2 * h)
    scale = np.abs(power).max()
    assert scale > 1e-2                       # the test has something to balance
    np.testing.assert_allclose(power, dE, atol=1e-6 * scale)


@pytest.mark.parametrize("which", ["puma560", "random_std", "random_mod"])
def test_lagrange_equations(which):
    """Every joint torque equals d/dt dL/dqd - dL/dq (L from the link velocities)."""
    rng = np.random.default_rng(11)
    if which.startswith("random"):
        m = random_arm(rng, modified=which.endswith("mod"))
    else:
        m = load_model(which)
    m = dataclasses.replace(m, viscous_friction=np.zeros(m.n), coulomb_friction=np.zeros(m.n))
    g = np.array([0.5, 0.2, -9.7])
    qf, qdf, qddf = smooth_trajectory(rng, m.n)
    t = np.linspace(0.0, 2.0, 6)
    tau = inverse_dynamics(m, qf(t), qdf(t), qddf(t), g)       # with rotor inertia
    expected = lagrange_torques(m, qf, qdf, t, g, rotors=True)
    np.testing.assert_allclose(tau, expected, atol=1e-6 * np.abs(expected).max())


def test_power_balance_with_rotor_inertia():
    rng = np.random.default_rng(4)
    m = dataclasses.replace(random_arm(rng), viscous_friction=np.zeros(5),
                            coulomb_friction=np.zeros(5))
    g = np.array([0.0, 0.0, -G0])
    qf, qdf, qddf = smooth_trajectory(rng, m.n)
    t = np.linspace(0.0, 2.0, 15)
    tau = inverse_dynamics(m, qf(t), qdf(t), qddf(t), g)
    power = np.sum(tau * qdf(t), axis=1)
    h = 1e-5
    dE = (energy(m, qf(t + h), qdf(t + h), g, rotors=True)
          - energy(m, qf(t - h), qdf(t - h), g, rotors=True)) / (2 * h)
    np.testing.assert_allclose(power, dE, atol=1e-6 * np.abs(power).max())


def test_drive_terms_hand_values():
    qd = np.array([[2.0, -0.5, 0.0]])
    qdd = np.array([[1.0, 3.0, -2.0]])
    G = np.array([100.0, 50.0, 10.0])
    Jm = np.array([1e-4, 2e-4, 0.0])
    out = drive_torques(qd, qdd, G, Jm, np.array([0.5, 1.0, 2.0]), np.array([0.1, 0.2, 0.3]))
    # 100^2 1e-4 * 1 + 0.5*2 + 0.1 = 2.1; 2500*2e-4*3 - 0.5 - 0.2 = 0.8; 0 + 0 + 0 = 0
    np.testing.assert_allclose(out, [[2.1, 0.8, 0.0]], atol=1e-12)


def test_inverse_dynamics_adds_model_drive_terms():
    m = load_model("puma560")
    rng = np.random.default_rng(5)
    q, qd, qdd = (rng.normal(size=(7, m.n)) for _ in range(3))
    g = np.array([0, 0, -G0])
    rigid = inverse_dynamics(m, q, qd, qdd, g, friction=False, motor_inertia=False)
    full = inverse_dynamics(m, q, qd, qdd, g)
    G2Jm = m.gear_ratio ** 2 * m.motor_inertia
    expected = rigid + G2Jm * qdd + m.viscous_friction * qd + m.coulomb_friction * np.sign(qd)
    np.testing.assert_allclose(full, expected, rtol=1e-12, atol=1e-12)


def test_batch_equals_single_samples():
    rng = np.random.default_rng(6)
    m = random_arm(rng)
    q, qd, qdd = (rng.normal(size=(9, m.n)) for _ in range(3))
    f = rng.normal(size=(9, 6))
    g = np.array([0.1, 0.2, -9.8])
    batch = inverse_dynamics(m, q, qd, qdd, g, f_tool=f)
    single = np.array([inverse_dynamics(m, q[k], qd[k], qdd[k], g, f_tool=f[k])[0]
                       for k in range(9)])
    np.testing.assert_allclose(batch, single, rtol=1e-13, atol=1e-13)


@pytest.mark.parametrize("name", ["puma560", "rhino_xr3"])
def test_modified_and_standard_dh_agree(name):
    std = load_model(name)
    mod = to_modified(std)
    rng = np.random.default_rng(7)
    q, qd, qdd = (rng.normal(size=(30, std.n)) for _ in range(3))
    f = rng.normal(scale=5.0, size=(30, 6))
    g = np.array([0.0, 0.0, -G0])
    np.testing.assert_allclose(forward_kinematics(mod, q), forward_kinematics(std, q),
                               atol=1e-12)   # the two tables describe one arm
    np.testing.assert_allclose(inverse_dynamics(mod, q, qd, qdd, g, f_tool=f),
                               inverse_dynamics(std, q, qd, qdd, g, f_tool=f),
                               rtol=1e-10, atol=1e-10)


def test_puma_modified_table_matches_craig():
    """The conversion gives Craig's PUMA 560 modified-DH lengths (a2, a3, d3, d4)."""
    mod = to_modified(load_model("puma560"))
    np.testing.assert_allclose(mod.a, [0, 0, 0.4318, 0.0203, 0, 0])
    np.testing.assert_allclose(mod.d, [0, 0, 0.15005, 0.4318, 0, 0])


def test_rnea_kernel_rejects_bad_shapes():
    m = planar_2link()
    with pytest.raises(InputError, match=r"qd: expected shape \(N, 2\) joint vectors"):
        inverse_dynamics(m, np.zeros((3, 2)), np.zeros((3, 3)), np.zeros((3, 2)), GRAV_Y)
    with pytest.raises(InputError, match="same number of samples"):
        inverse_dynamics(m, np.zeros((3, 2)), np.zeros((2, 2)), np.zeros((3, 2)), GRAV_Y)
    with pytest.raises(InputError, match=r"gravity_base: expected shape \(\.\.\., 3\)"):
        inverse_dynamics(m, np.zeros(2), np.zeros(2), np.zeros(2), [0.0, -9.81])
    with pytest.raises(InputError, match="f_ext_tool: non-finite entry"):
        rnea(np.zeros(2), np.zeros(2), np.zeros(2), mass=m.link_mass, com=m.link_com,
             inertia=m.link_inertia, gravity_base=GRAV_Y, f_ext_tool=[np.nan] * 6,
             **m.dh_args())


def test_coulomb_friction_is_zero_for_a_joint_held_still():
    """Round-off speeds (1e-17 rad/s) of a joint that does not move give no Coulomb
    torque; a real motion gets the full +-tau_C."""
    from coopsim.dynamics.rnea import COULOMB_DEADBAND, drive_torques
    qd = np.array([[1e-17, -1.7e-17, 0.0, 0.3, -0.2]])
    tau = drive_torques(qd, np.zeros_like(qd), np.ones(5), np.zeros(5), np.zeros(5),
                        np.full(5, 2.0))
    assert np.allclose(tau, [[0.0, 0.0, 0.0, 2.0, -2.0]])
    assert COULOMB_DEADBAND < 1e-6
