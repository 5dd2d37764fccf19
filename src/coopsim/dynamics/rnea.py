"""Batched recursive Newton-Euler inverse dynamics of a serial DH arm.

The kernel :func:`rnea` is a plain function on arrays (no model object, no hidden
state), vectorised over the ``N`` samples with a Python loop over the ``n`` joints
only. Every vector is expressed in the robot's base frame B (the frames come from
:func:`coopsim.robots.kinematics.fk_frames`, so ``X_base`` is honoured); this keeps
the recursion free of per-joint frame changes and lets it reuse the batched FK.

Link inertial data (Table 1, item 2) follow robotics-toolbox's convention for both
DH conventions: link i's centre of mass ``com[i]`` is given in link frame i, and
its inertia ``inertia[i]`` is about that centre of mass, with axes of frame i.
(Standard DH: frame i sits at the distal end of link i, on joint i+1's axis;
modified DH: at its proximal end, on joint i's axis.)

Why not pinocchio or robotics-toolbox at run time: neither is a runtime dependency
of the package; ``benchmarks/rnea_vs_pinocchio.py`` cross-checks this kernel against
pinocchio.
"""

from __future__ import annotations

import numpy as np

import ctypes

from coopsim import _native
from coopsim.errors import InputError
from coopsim.robots.kinematics import (_native_chain_table, _native_table, fk_frames,
                                       NATIVE_MAX_JOINTS)
from coopsim.spatial import check_finite, check_joint_vectors, check_shape, cross3


#: Joint speed (rad/s or m/s) below which a joint counts as standing still for Coulomb
#: friction: far below any real motion, far above the round-off of a joint held still.
COULOMB_DEADBAND = 1e-9


def _rot(R, v):
    """``R @ v`` for stacks of 3x3 matrices ``(..., 3, 3)`` and vectors ``(..., 3)``.

    Written as a sum of columns: faster than einsum or matmul on 3x3 stacks."""
    return R[..., 0] * v[..., 0:1] + R[..., 1] * v[..., 1:2] + R[..., 2] * v[..., 2:3]


def _rot_t(R, v):
    """``R^T @ v`` for stacks of 3x3 matrices and vectors (sum of rows)."""
    return (R[..., 0, :] * v[..., 0:1] + R[..., 1, :] * v[..., 1:2]
            + R[..., 2, :] * v[..., 2:3])


_I64, _I32, _P, _D = ctypes.c_int64, ctypes.c_int32, _native.PTR, ctypes.c_double
#: N, n, q, qd, qdd, DH table or NULL, chain table or NULL, X_base, modified, link table
#: (n, 13), gravity, tool point or NULL, f_ext or NULL, its stride, drive table (3, n) or
#: NULL, flags, Coulomb dead band, tau (N, n) (see _native/rnea.c)
_RNEA_SIGNATURE = [_I64, _I32, _P, _P, _P, _P, _P, _P, _I32, _P, _P, _P, _P, _I64, _P, _I32,
                   _D, _P]


def _rnea_kernel():
    """The compiled RNEA (``_native/rnea.c``), or None: not built, switched off
    (``COOPSIM_NATIVE=0``) or a library built before it existed."""
    try:
        return _native.kernel("coopsim_rnea", _RNEA_SIGNATURE)
    except AttributeError:
        return None


def _f64(a):
    return np.ascontiguousarray(a, dtype=np.float64)


def _native_rnea(q, qd, qdd, a, alpha, d, theta, is_revolute, modified, mass, com,
                 inertia, g, X_base, f_ext_tool=None, X_tool=None, T=None, drive=None):
    """:func:`rnea` (plus the drive terms of :func:`drive_torques` when ``drive`` is
    ``(gear_ratio, motor_inertia, viscous, coulomb, friction, motor_inertia_term)``) by
    the compiled kernel; None when it does not run (the caller then runs the numpy code).
    Inputs are already checked: q, qd, qdd ``(N, n)``, mass, com, inertia, g shaped."""
    fn = _rnea_kernel()
    if fn is None:
        return None
    N, n = q.shape
    if not 1 <= n <= NATIVE_MAX_JOINTS:
        return None
    if T is not None:
        tab = _native_chain_table(n, T, is_revolute, X_base)
        if not tab:
            return None
        dh_p, ch_p, modified = None, _native.ptr(tab[0]), False
    else:
        tab = _native_table(n, a, alpha, d, theta, is_revolute, X_base)
        if not tab:
            return None
        dh_p, ch_p = _native.ptr(tab[0]), None
    link = np.empty((n, 13))
    link[:, 0] = mass
    link[:, 1:4] = com
    link[:, 4:] = inertia.reshape(n, 9)
    g = _f64(g)
    tool = None
    if X_tool is not None:
        Xt = np.asarray(X_tool, dtype=float)
        if Xt.shape != (4, 4):
            return None
        tool = _f64(Xt[:3, 3])
    fe, fstride = None, 0
    if f_ext_tool is not None:
        fe = _f64(check_shape(check_finite(f_ext_tool, "f_ext_tool"), (6,), "f_ext_tool"))
        if fe.ndim == 1:
            fstride = 0
        elif fe.ndim == 2 and len(fe) in (1, N):
            fstride = 6 if len(fe) == N else 0
        else:
            return None
    drv, flags = None, 0
    if drive is not None:
        gear, jm, visc, coul, friction, motor = drive
        flags = (1 if friction else 0) | (2 if motor else 0)
        if flags:
            drv = np.empty((3, n))
            drv[0] = np.asarray(gear) ** 2 * np.asarray(jm)
            drv[1] = visc
            drv[2] = coul
    q, qd, qdd = _f64(q), _f64(qd), _f64(qdd)
    tau = np.empty((N, n))
    P = _native.ptr
    err = fn(N, n, P(q), P(qd), P(qdd), dh_p, ch_p, P(tab[1]), int(bool(modified)),
             P(link), P(g), None if tool is None else P(tool), None if fe is None else P(fe),
             fstride, None if drv is None else P(drv), flags, COULOMB_DEADBAND, P(tau))
    if err == -1:
        raise MemoryError("coopsim native RNEA kernel: out of memory")
    if err != 0:
        raise RuntimeError(f"coopsim native RNEA kernel failed (code {err})")
    return tau


class BlockDynamics:
    """:func:`inverse_dynamics` of one model prepared once for many blocks of samples:
    the checks of the model's data and the compiled kernel's tables are done here, and
    :meth:`__call__` writes each block's torques into the caller's array (the dynamics
    stage runs a plan block by block into arrays allocated once).

    Without the compiled kernel (not built, or ``COOPSIM_NATIVE=0``) each call runs
    :func:`inverse_dynamics`'s numpy code: the same torques.
    """

    def __init__(self, model, gravity_base, friction=True, motor_inertia=True):
        self.model = model
        self.n = model.n
        self.friction, self.motor_inertia = friction, motor_inertia
        self.g = _f64(check_shape(check_finite(gravity_base, "gravity_base"), (3,),
                                  "gravity_base"))
        self._native = None
        if model.n and _rnea_kernel() is not None and model.n <= NATIVE_MAX_JOINTS:
            self._native = self._prepare()

    def _prepare(self):
        m, n = self.model, self.model.n
        args = m.dh_args()
        mass = check_shape(check_finite(m.link_mass, "mass"), (n,), "mass")
        com = check_shape(check_finite(m.link_com, "com"), (n, 3), "com")
        inertia = check_shape(check_finite(m.link_inertia, "inertia"), (n, 3, 3), "inertia")
        rev = np.asarray(args["is_revolute"], dtype=bool)
        T = args.get("T")
        if T is not None:
            tab = _native_chain_table(n, T, rev, args["X_base"])
            modified = False
        else:
            tab = _native_table(n, args["a"], args["alpha"], args["d"], args["theta"], rev,
                                args["X_base"])
            modified = bool(args["modified"])
        if not tab:
            return None
        link = np.empty((n, 13))
        link[:, 0] = mass
        link[:, 1:4] = com
        link[:, 4:] = inertia.reshape(n, 9)
        tool = None
        if m.X_tool is not None:
            Xt = np.asarray(m.X_tool, dtype=float)
            if Xt.shape != (4, 4):
                return None
            tool = _f64(Xt[:3, 3])
        flags = (1 if self.friction else 0) | (2 if self.motor_inertia else 0)
        drv = None
        if flags:
            drv = np.empty((3, n))
            drv[0] = np.asarray(m.gear_ratio) ** 2 * np.asarray(m.motor_inertia)
            drv[1] = m.viscous_friction
            drv[2] = m.coulomb_friction
        # kept alive with the pointers
        self._keep = (tab, link, tool, drv)
        P = _native.ptr
        return (P(tab[0]) if T is None else None, P(tab[0]) if T is not None else None,
                P(tab[1]), int(modified), P(link), P(self.g),
                None if tool is None else P(tool), None if drv is None else P(drv), flags)

    @property
    def compiled(self) -> bool:
        return self._native is not None

    def __call__(self, q, qd, qdd, f_tool, out):
        """Torques of one block into ``out`` ``(B, n)`` (C-contiguous float64): ``q``,
        ``qd``, ``qdd`` ``(B, n)``, ``f_tool`` ``(B, 6)`` (C-contiguous) or None, as for
        :func:`inverse_dynamics`."""
        B = len(out)
        if not self.n or not B:
            return out
        if self._native is None or _rnea_kernel() is None:
            out[:] = inverse_dynamics(self.model, q, qd, qdd, self.g, f_tool=f_tool,
                                      friction=self.friction,
                                      motor_inertia=self.motor_inertia)
            return out
        dh_p, ch_p, X_p, modified, link_p, g_p, tool_p, drv_p, flags = self._native
        q, qd, qdd = _f64(q), _f64(qd), _f64(qdd)
        P = _native.ptr
        fe = None if f_tool is None else _f64(f_tool)
        err = _rnea_kernel()(B, self.n, P(q), P(qd), P(qdd), dh_p, ch_p, X_p, modified,
                             link_p, g_p, tool_p, None if fe is None else P(fe),
                             6 if fe is not None and fe.ndim == 2 else 0, drv_p, flags,
                             COULOMB_DEADBAND, P(out))
        if err == -1:
            raise MemoryError("coopsim native RNEA kernel: out of memory")
        if err != 0:
            raise RuntimeError(f"coopsim native RNEA kernel failed (code {err})")
        return out


def _joint_arrays(q, qd, qdd, n):
    q = check_joint_vectors(q, n, "q")
    qd = check_joint_vectors(qd, n, "qd")
    qdd = check_joint_vectors(qdd, n, "qdd")
    if not (len(q) == len(qd) == len(qdd)):
        raise InputError(f"q, qd and qdd need the same number of samples, got {len(q)}, "
                         f"{len(qd)} and {len(qdd)}", "qd")
    return q, qd, qdd


def rnea(q, qd, qdd, a, alpha, d, theta, is_revolute, modified, mass, com, inertia,
         gravity_base, X_base, f_ext_tool=None, X_tool=None, T=None) -> np.ndarray:
    r"""Joint torques ``tau`` ``(N, n)`` of a rigid serial arm (recursive Newton-Euler).

    Forward pass (joint i about/along unit axis ``z`` through point ``o``; standard
    DH: ``z_{i-1}, o_{i-1}``, modified DH: ``z_i, o_i``), the base accelerating at
    ``-g`` so that gravity needs no separate term:

    .. math::

        \omega_i = \omega_{i-1} + z\,\dot q_i, \quad
        \dot\omega_i = \dot\omega_{i-1} + z\,\ddot q_i + \omega_{i-1}\times z\,\dot q_i \\
        a_{c,i} = a_{o} + \dot\omega_i \times r_{c,i} + \omega_i\times(\omega_i\times r_{c,i})

    (prismatic: ``omega`` unchanged, plus ``2 omega x z qd + z qdd``). Backward pass,
    moments about each joint's axis point:

    .. math::

        f_i = m_i a_{c,i} + f_{i+1}, \quad
        n_i = I_i\dot\omega_i + \omega_i\times I_i\omega_i + r_{c,i}\times m_i a_{c,i}
              + n_{i+1} + (o_{i+1} - o_i)\times f_{i+1}, \quad
        \tau_i = z^T n_i \ (\text{revolute}),\ z^T f_i \ (\text{prismatic})

    with ``f_{n+1} = -f_ext``, ``n_{n+1} = -n_ext`` at the tool point.

    Parameters
    ----------
    q, qd, qdd : (N, n) arrays
        Joint positions, velocities, accelerations (rad or m, per s, per s^2).
    a, alpha, d, theta : (n,) arrays
        DH table (m, rad), as :meth:`RobotModel.dh_args` gives it.
    is_revolute : (n,) bool array
    modified : bool
        Modified (Craig) instead of standard DH.
    mass : (n,) array
        Link masses (kg).
    com : (n, 3) array
        Link centres of mass in link frame i (m).
    inertia : (n, 3, 3) array
        Link inertias about the centre of mass, axes of link frame i (kg m^2).
    gravity_base : (3,) array
        Gravity in the robot's base frame B (m/s^2).
    X_base : (4, 4) array
        DH frame 0 in the base frame B.
    f_ext_tool : (N, 6) or (6,) array, optional
        Wrench ``[f; n]`` the environment applies to the arm at the tool point,
        coordinates of B, moment about the tool point (N, N m).
    X_tool : (4, 4) array, optional
        Tool frame in the last DH frame (only its origin, the tool point, matters).
    T : (n, 4, 4) array, optional
        A general chain's fixed joint placements (URDF arms, see
        :mod:`coopsim.robots.model`): the DH table is then not used and joint i turns
        about z of frame i-1, with link i's inertial data in frame i, as for standard DH.

    Returns
    -------
    (N, n) array
        Joint torques (N m) or forces (N) of the rigid links (no drive terms).
    """
    a = np.asarray(a, dtype=float)
    n = len(a)
    q, qd, qdd = _joint_arrays(q, qd, qdd, n)
    mass = check_shape(check_finite(mass, "mass"), (n,), "mass")
    com = check_shape(check_finite(com, "com"), (n, 3), "com")
    inertia = check_shape(check_finite(inertia, "inertia"), (n, 3, 3), "inertia")
    g = check_shape(check_finite(gravity_base, "gravity_base"), (3,), "gravity_base")
    rev = np.asarray(is_revolute, dtype=bool)

    if T is not None:
        modified = False
    tau = _native_rnea(q, qd, qdd, a, alpha, d, theta, rev, modified, mass, com, inertia,
                       g, X_base, f_ext_tool=f_ext_tool, X_tool=X_tool, T=T)
    if tau is not None:
        return tau
    return _rnea_numpy(q, qd, qdd, a, rev, modified, mass, com, inertia, g, X_base,
                       f_ext_tool, X_tool, T, alpha=alpha, d=d, theta=theta)


def _rnea_numpy(q, qd, qdd, a, rev, modified, mass, com, inertia, g, X_base, f_ext_tool,
                X_tool, T, alpha, d, theta):
    """The numpy kernel of :func:`rnea` (the reference the compiled one is tested
    against, and the fallback); inputs already checked."""
    N, n = q.shape
    frames = fk_frames(q, a, alpha, d, theta, rev, X_base, modified, T=T)  # (N, n+1, 4, 4)
    Rf = frames[:, :, :3, :3]
    of = frames[:, :, :3, 3]
    # Joint i's axis and axis point (index into frames).
    jf = np.arange(1, n + 1) if modified else np.arange(0, n)
    z_ax = Rf[:, jf][..., 2]                                  # (N, n, 3)
    o_ax = of[:, jf]                                          # (N, n, 3)
    # Link COMs in B.
    R_link = Rf[:, 1:]                                        # (N, n, 3, 3)
    p_c = of[:, 1:] + _rot(R_link, com[None])                 # (N, n, 3)
    rc = p_c - o_ax                                           # axis point -> COM

    if X_tool is None:
        p_tool = of[:, n]
    else:
        Xt = np.asarray(X_tool, dtype=float)
        p_tool = of[:, n] + Rf[:, n] @ Xt[:3, 3]

    # Forward pass (the recursion only): angular velocity/acceleration of link i and
    # the acceleration of its joint's axis point (a point of link i, coincident with
    # one of link i-1). The per-link Newton-Euler terms follow for all links at once.
    W = np.empty((N, n, 3))
    DW = np.empty((N, n, 3))
    A_o = np.empty((N, n, 3))
    w = np.zeros((N, 3))
    dw = np.zeros((N, 3))
    a_o = np.broadcast_to(-g, (N, 3)).copy()   # the base accelerates at -g ...
    prev_o = of[:, 0]                           # ... and translates only: any point
    for i in range(n):
        z = z_ax[:, i]
        r = o_ax[:, i] - prev_o
        # Carry a_o to joint i's axis point through link i-1 (rigid, w/dw of link i-1).
        a_o = a_o + cross3(dw, r) + cross3(w, cross3(w, r))
        if rev[i]:
            wz = z * qd[:, i:i + 1]
            dw = dw + z * qdd[:, i:i + 1] + cross3(w, wz)
            w = w + wz
        else:
            # The axis point slides with the joint: relative velocity z qd.
            a_o = a_o + 2.0 * cross3(w, z * qd[:, i:i + 1]) + z * qdd[:, i:i + 1]
        prev_o = o_ax[:, i]
        W[:, i], DW[:, i], A_o[:, i] = w, dw, a_o

    # Newton-Euler of every link: force, and moment about its joint's axis point.
    # The Euler term is formed in link frame i, where the inertia is constant.
    a_c = A_o + cross3(DW, rc) + cross3(W, cross3(W, rc))
    F = mass[None, :, None] * a_c
    w_L = _rot_t(R_link, W)
    dw_L = _rot_t(R_link, DW)
    euler_L = _rot(inertia[None], dw_L) + cross3(w_L, _rot(inertia[None], w_L))
    Nm = _rot(R_link, euler_L) + cross3(rc, F)

    # Backward pass.
    if f_ext_tool is None:
        f = np.zeros((N, 3))
        m = np.zeros((N, 3))
    else:
        fe = check_shape(check_finite(f_ext_tool, "f_ext_tool"), (6,), "f_ext_tool")
        fe = np.broadcast_to(fe.reshape(-1, 6), (N, 6))
        f = -fe[:, :3]
        m = -fe[:, 3:]
    next_o = p_tool
    tau = np.empty((N, n))
    for i in range(n - 1, -1, -1):
        m = m + cross3(next_o - o_ax[:, i], f) + Nm[:, i]
        f = f + F[:, i]
        next_o = o_ax[:, i]
        tau[:, i] = np.sum(z_ax[:, i] * (m if rev[i] else f), axis=1)
    return tau


def drive_torques(qd, qdd, gear_ratio, motor_inertia, viscous_friction, coulomb_friction,
                  friction=True, motor_inertia_term=True) -> np.ndarray:
    r"""Drive terms at the joint ``(N, n)``: rotor inertia and friction (Table 1, item 3).

    .. math::

        \tau_{drive} = G^2 J_m \ddot q + B\,\dot q + \tau_C\,\mathrm{sign}(\dot q)

    ``J_m`` at the motor (kg m^2); ``B`` (N m s/rad) and ``tau_C`` (N m) already
    referred to the joint. Ideal (lossless) gearbox.
    """
    qd = np.asarray(qd, dtype=float)
    out = np.zeros_like(qd)
    if motor_inertia_term:
        out = out + (np.asarray(gear_ratio) ** 2 * np.asarray(motor_inertia)) * np.asarray(qdd)
    if friction:
        # speeds below COULOMB_DEADBAND are numerically zero (round-off of a joint that
        # does not move): their Coulomb term is 0, not a +-tau_C chatter
        sgn = np.where(np.abs(qd) > COULOMB_DEADBAND, np.sign(qd), 0.0)
        out = out + np.asarray(viscous_friction) * qd + np.asarray(coulomb_friction) * sgn
    return out


def inverse_dynamics(model, q, qd, qdd, gravity_base=(0.0, 0.0, -9.81), f_tool=None,
                     friction=True, motor_inertia=True) -> np.ndarray:
    """Joint torques ``(N, n)`` of ``model`` including its drive terms when it has them.

    Parameters
    ----------
    model : RobotModel
    q, qd, qdd : (N, n) or (n,) arrays
        Joint positions, velocities, accelerations.
    gravity_base : (3,) array
        Gravity in the robot's base frame B (m/s^2).
    f_tool : (N, 6) or (6,) array, optional
        Wrench ``[f; n]`` the environment applies at the tool point (B coordinates,
        moment about the tool point). A robot holding an object feels minus the grasp
        wrench it applies (see :mod:`coopsim.dynamics.load`).
    friction, motor_inertia : bool
        Add the model's joint friction and reflected rotor inertia ``G^2 J_m qdd``.

    Returns
    -------
    (N, n) array
        Joint torques (N m) or forces (N).
    """
    q, qd, qdd = _joint_arrays(q, qd, qdd, model.n)
    tau = None
    if model.n:
        args = model.dh_args()
        mass = check_shape(check_finite(model.link_mass, "mass"), (model.n,), "mass")
        com = check_shape(check_finite(model.link_com, "com"), (model.n, 3), "com")
        inertia = check_shape(check_finite(model.link_inertia, "inertia"),
                              (model.n, 3, 3), "inertia")
        g = check_shape(check_finite(gravity_base, "gravity_base"), (3,), "gravity_base")
        tau = _native_rnea(q, qd, qdd, args["a"], args["alpha"], args["d"], args["theta"],
                           np.asarray(args["is_revolute"], dtype=bool), args["modified"],
                           mass, com, inertia, g, args["X_base"], f_ext_tool=f_tool,
                           X_tool=model.X_tool, T=args.get("T"),
                           drive=(model.gear_ratio, model.motor_inertia,
                                  model.viscous_friction, model.coulomb_friction,
                                  friction, motor_inertia))
    if tau is not None:
        return tau
    tau = rnea(q, qd, qdd, mass=model.link_mass, com=model.link_com,
               inertia=model.link_inertia, gravity_base=gravity_base, f_ext_tool=f_tool,
               X_tool=model.X_tool, **model.dh_args())
    if friction or motor_inertia:
        tau = tau + drive_torques(qd, qdd, model.gear_ratio, model.motor_inertia,
                                  model.viscous_friction, model.coulomb_friction,
                                  friction=friction, motor_inertia_term=motor_inertia)
    return tau


#: B, n, tau, tau_max, worst, peak, peak_at, offset (see _native/rnea.c)
_STATS_SIGNATURE = [_I64, _I32, _P, _P, _P, _P, _P, _I64]


def torque_stats(tau, tau_max, worst, peak, peak_at, offset=0) -> int:
    """Limit check and peaks of a block of torques ``tau`` ``(B, n)``, in place.

    ``worst[:B]`` gets each sample's largest ``|tau| / tau_max`` (0 where the limit is
    inf); ``peak`` ``(n,)`` and ``peak_at`` ``(n,)`` int64 are the running largest
    ``|tau|`` of each joint and its sample (``offset`` + index; the first of equal
    values is kept; start with ``peak = -1``). Returns the number of non-finite torques
    (they enter neither). Compiled (``coopsim_torque_stats``) with this numpy twin.
    """
    B, n = tau.shape
    fn = None
    try:
        fn = _native.kernel("coopsim_torque_stats", _STATS_SIGNATURE, ctypes.c_int64)
    except AttributeError:
        pass
    if fn is not None and tau.flags.c_contiguous and tau.dtype == np.float64:
        P = _native.ptr
        return int(fn(B, n, P(tau), P(tau_max), P(worst), P(peak), P(peak_at), offset))
    absT = np.abs(tau)
    finite = np.isfinite(absT)
    bad = int(B * n - np.count_nonzero(finite))
    absT = np.where(finite, absT, -np.inf)
    with np.errstate(invalid="ignore", divide="ignore"):
        ratio = absT / tau_max
    ratio = np.where(finite & ~np.isnan(ratio), ratio, 0.0)
    worst[:B] = ratio.max(axis=1, initial=0.0)
    if B:
        at = absT.argmax(axis=0)
        val = absT[at, np.arange(n)]
        up = val > peak
        peak[up] = val[up]
        peak_at[up] = at[up] + offset
    return bad
