"""Joint torques along a geometric path, as functions of the path speed.

On a path ``q(s)`` run with path speed ``sd`` and acceleration ``sdd`` the joint
rates are ``qd = q' sd`` and ``qdd = q' sdd + q'' sd^2``. Inverse dynamics is linear
in ``qdd`` and quadratic in ``qd``, and the object's wrench (hence every grasp's
share) is linear in the object's acceleration and quadratic in its twist, so every
joint torque is

.. math:: \\tau(s) = a(s)\\,\\ddot s + b(s)\\,\\dot s^2 + c(s) + v(s)\\,\\dot s

with ``c`` the static torque (gravity and the object's weight, plus Coulomb friction in
the direction of motion) and ``v`` the viscous friction. :func:`path_torque_coefficients`
computes ``a, b, c, v`` by three exact evaluations of the same Newton-Euler and
load-sharing code the plan's dynamics use (:mod:`coopsim.dynamics.evaluate`), so the
time scaling and the plan's torques cannot disagree on the model.
"""

from __future__ import annotations

import numpy as np

from coopsim.dynamics.load import object_wrench, share_load
from coopsim.dynamics.rnea import COULOMB_DEADBAND, inverse_dynamics

__all__ = ["tool_wrenches", "path_torque_coefficients", "joint_torques"]


def tool_wrenches(wc, X_RP, W, grasped) -> list[np.ndarray]:
    """Wrench ``(N, 6)`` at each robot's tool (its base frame; what the arm feels) when
    the robots with ``grasped[:, i]`` share the object wrench ``W`` ``(N, 6)`` equally."""
    k = len(wc.robots)
    gw = np.asarray(grasped, dtype=float).reshape(len(X_RP), k)
    if not np.any(gw):          # nobody holds the object: no load to share
        return [np.zeros((len(X_RP), 6)) for _ in range(k)]
    W = np.where(gw.any(axis=1)[:, None], W, 0.0)
    load = share_load(W, X_RP, [rp.X_PT for rp in wc.robots], weights=gw)
    out = []
    for i, rp in enumerate(wc.robots):
        R_BR = np.asarray(rp.X_RB, dtype=float)[:3, :3].T
        w_R = load.wrench_R[:, i]
        out.append(-np.concatenate([w_R[:, :3] @ R_BR.T, w_R[:, 3:] @ R_BR.T], axis=1))
    return out


def joint_torques(wc, X_RP, V_RP, A_RP, q, qd, qdd, grasped) -> list[np.ndarray]:
    """Every robot's joint torques ``(N, n_i)`` for the given motion of the object and
    the joints (lists over robots), the object's load shared among the robots with
    ``grasped[:, i]``: the computation of :func:`~coopsim.dynamics.evaluate_dynamics`."""
    obj = wc.object
    W = object_wrench(obj.mass, obj.com, obj.inertia, X_RP, V_RP, A_RP, wc.gravity)
    f = tool_wrenches(wc, X_RP, W, grasped)
    g_R = np.asarray(wc.gravity, dtype=float)
    out = []
    for i, rp in enumerate(wc.robots):
        R_BR = np.asarray(rp.X_RB, dtype=float)[:3, :3].T
        out.append(inverse_dynamics(rp.model, q[i], qd[i], qdd[i], R_BR @ g_R, f_tool=f[i]))
    return out


def path_torque_coefficients(wc, X_RP, dX, ddX, q, dq, ddq, grasped, robots=None):
    """Torque coefficients ``a, b, c, v`` (lists over robots of ``(G, n_i)``) along a path.

    Parameters
    ----------
    wc : Workcell
    X_RP : (G, 4, 4) object poses along the path (its frame in R)
    dX, ddX : (G, 6) the object twist and acceleration per unit path speed: ``V = dX sd``,
        ``A = dX sdd + ddX sd^2`` (zero where the robots do not hold the object)
    q, dq, ddq : lists over robots of ``(G, n_i)``: joints and their first and second
        derivatives with respect to the path parameter
    grasped : (G, k) bool, which robots hold the object
    robots : indices of the robots ``q``, ``dq``, ``ddq`` are given for (default all)
    """
    obj = wc.object
    zero6 = np.zeros_like(dX)
    g0 = np.zeros(3)
    W_c = object_wrench(obj.mass, obj.com, obj.inertia, X_RP, zero6, zero6, wc.gravity)
    W_a = object_wrench(obj.mass, obj.com, obj.inertia, X_RP, zero6, dX, g0)
    W_b = object_wrench(obj.mass, obj.com, obj.inertia, X_RP, dX, ddX, g0)
    f_c, f_a, f_b = (tool_wrenches(wc, X_RP, W, grasped) for W in (W_c, W_a, W_b))
    g_R = np.asarray(wc.gravity, dtype=float)
    A, B, C, Vv = [], [], [], []
    robots = range(len(wc.robots)) if robots is None else robots
    for j, i in enumerate(robots):
        rp = wc.robots[i]
        m = rp.model
        R_BR = np.asarray(rp.X_RB, dtype=float)[:3, :3].T
        z = np.zeros_like(dq[j])
        c = inverse_dynamics(m, q[j], z, z, R_BR @ g_R, f_tool=f_c[i], friction=False,
                             motor_inertia=False)
        a = inverse_dynamics(m, q[j], z, dq[j], g0, f_tool=f_a[i], friction=False)
        b = inverse_dynamics(m, q[j], dq[j], ddq[j], g0, f_tool=f_b[i], friction=False)
        # (the rotor term G^2 J_m qdd splits the same way: dq into a, ddq into b)
        moving = np.abs(dq[j]) > COULOMB_DEADBAND
        c = c + m.coulomb_friction * np.where(moving, np.sign(dq[j]), 0.0)
        A.append(a)
        B.append(b)
        C.append(c)
        Vv.append(m.viscous_friction * dq[j])
    return A, B, C, Vv

