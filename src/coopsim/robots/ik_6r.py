"""Closed-form IK of the two 6R families most industrial arms belong to.

- **OPW** (ortho-parallel basis, spherical wrist: KUKA, ABB, Fanuc, Staubli, the PUMA):
  axis 1 perpendicular to axis 2, axes 2 and 3 parallel, axes 4-6 meet in the wrist
  centre (M. Brandstoetter, A. Angerer, M. Hofbaur, "An Analytical Solution of the
  Inverse Kinematics Problem of Industrial Serial Manipulators with an Ortho-parallel
  Basis and a Spherical Wrist", Austrian Robotics Workshop 2014).
- **UR** (Universal Robots and alike): axes 2, 3 and 4 parallel, axis 1 perpendicular to
  them, axis 5 perpendicular to axis 4 and to axis 6, axes 1-2, 4-5 and 5-6 meeting
  (K. P. Hawkins, "Analytic Inverse Kinematics for the Universal Robots UR-5/UR-10
  Arms", 2013).

Both work on any model (DH table or URDF chain): :func:`dh_from_axes` reads the arm's
joint axes at q = 0 and writes them as a standard DH table (z along each joint's own
axis, so ``theta_i = q_i + offset_i``), :func:`_normalise` turns twists of the opposite
sign into the family's canonical ones (a twist of pi moved down the chain negates the
joint angles and offsets after it: ``Rx(pi) Rz(t) Tz(d) = Rz(-t) Tz(-d) Rx(pi)``), and
the table found is checked against the model's own FK on random configurations before it
is used (:func:`analytic_family`). Each pose has up to 8 solutions (branches, see
:data:`BRANCHES_6R`); all are computed, batched, and the one nearest the seed within the
joint limits is returned.

Canonical standard-DH structures solved here (theta_i = s_i q_i + offset_i):

``opw``: alpha = (-90, 0, -90, 90, -90, 0) deg, a = (a1, a2, a3, 0, 0, 0),
d = (d1, 0, d3, d4, 0, d6). The wrist centre is ``w = p - d6 z``; in frame 1 it is
``a2 e(t2) + k e(t2 + t3 + psi)`` in the arm's plane (``k = hypot(a3, d4)``,
``psi = atan2(d4, a3)``) plus ``d3`` across it, which fixes t1 (two ways: shoulder front
or back), then t3 (elbow up / down, law of cosines) and t2; the wrist is
``R_36 = Rz(t4) Ry(-t5) Rz(t6)`` (two ways: wrist flipped or not).

``ur``: alpha = (90, 0, 0, 90, -90, 0) deg, a = (0, a2, a3, 0, 0, 0),
d = (d1, 0, 0, d4, d5, d6). Frame 5's origin ``p5 = p - d6 z`` lies at height d4 across
the arm's plane: ``p5_x sin t1 - p5_y cos t1 = d4`` (two t1); the tool's height across
it gives ``cos t5`` (two t5); t6 from the plane's normal seen in the tool frame; then
the planar 2R problem of joints 2-3 (two t3) and t4 = t234 - t2 - t3.
"""

from __future__ import annotations

import ctypes

import numpy as np

from coopsim import _native
from coopsim.errors import InputError
from coopsim.robots.ik_common import IKResult, seed_vectors, target_poses
from coopsim.spatial import for_each_block, invert_transforms, pose_errors

#: Branch index bits: 4 = shoulder back (second t1), 2 = elbow down (second t3 for OPW,
#: second t5 for UR's wrist), 1 = wrist flipped (OPW: second t5; UR: second t3).
BRANCHES_6R = tuple(f"{'back' if b & 4 else 'front'}_{'b' if b & 2 else 'a'}_"
                    f"{'flip' if b & 1 else 'noflip'}" for b in range(8))

FAMILIES = ("opw", "ur")
_H = np.pi / 2
_PATTERN = {"opw": np.array([-_H, 0.0, -_H, _H, -_H, 0.0]),
            "ur": np.array([_H, 0.0, 0.0, _H, -_H, 0.0])}
# structural zeros of each family: (a index, d index) lists
_ZERO_A = {"opw": (3, 4, 5), "ur": (0, 3, 4, 5)}
_ZERO_D = {"opw": (1, 4), "ur": (1, 2)}

#: Tolerance (m, rad) on the structure: twists and structural zeros of the DH table read
#: from the model, and the check of that table against the model's FK.
STRUCTURE_TOL = 1e-10


# --- the model's axes as a DH table ------------------------------------------------------

def _rz(t):
    c, s = np.cos(t), np.sin(t)
    X = np.eye(4)
    X[:2, :2] = [[c, -s], [s, c]]
    return X


def _dh(theta, d, a, alpha):
    ct, st, ca, sa = np.cos(theta), np.sin(theta), np.cos(alpha), np.sin(alpha)
    return np.array([[ct, -st * ca, st * sa, a * ct], [st, ct * ca, -ct * sa, a * st],
                     [0.0, sa, ca, d], [0.0, 0.0, 0.0, 1.0]])


def axis_lines(model):
    """Joint axes at q = 0 in the base frame B: ``(points (n, 3), directions (n, 3),
    X_BT(0))``; joint i turns positively about its direction."""
    from coopsim.robots.kinematics import fk_frames
    F = fk_frames(np.zeros((1, model.n)), **model.dh_args())[0]
    sel = range(1, model.n + 1) if model.modified else range(model.n)
    pts = np.array([F[k, :3, 3] for k in sel])
    dirs = np.array([F[k, :3, 2] for k in sel])
    return pts, dirs, F[model.n] @ np.asarray(model.X_tool, dtype=float)


def dh_from_axes(points, dirs, X_tip, eps: float = 1e-12):
    """A standard DH table for revolute joints turning about the given axis lines.

    Returns ``dict(theta, d, a, alpha, X_base, X_tool)``: ``X_base`` is DH frame 0 in the
    frame of the lines, ``X_tool`` the tip in DH frame n; z_{i-1} is joint i's own
    direction (so ``theta_i = q_i + theta[i]``), x_i the common normal of axes i and
    i+1 (for parallel axes the one through frame i-1's origin, d_i = 0), frame n = frame
    n-1 turned by joint n, theta_1 = 0.
    """
    P, Z = np.asarray(points, float), np.asarray(dirs, float)
    Z = Z / np.linalg.norm(Z, axis=1, keepdims=True)
    n = len(Z)
    O = P[0] - (P[0] @ Z[0]) * Z[0]           # on axis 1, nearest the frame's origin
    xs, origins = [], [O]
    th, d, a, al = (np.zeros(n) for _ in range(4))
    for i in range(1, n):
        zp, zn, pn, Op = Z[i - 1], Z[i], P[i], origins[-1]
        c = np.cross(zp, zn)
        if np.linalg.norm(c) > eps:
            # closest points of the lines Op + t zp and pn + s zn
            w = Op - pn
            b = zp @ zn
            den = 1.0 - b * b
            t = (b * (zn @ w) - (zp @ w)) / den
            s = ((zn @ w) - b * (zp @ w)) / den
            fp, fn = Op + t * zp, pn + s * zn
            v = fn - fp
            x = v / np.linalg.norm(v) if np.linalg.norm(v) > eps else c / np.linalg.norm(c)
            d[i - 1], a[i - 1] = t, v @ x
        else:
            fn = pn + ((Op - pn) @ zn) * zn
            v = fn - Op
            if np.linalg.norm(v) > eps:
                x = v / np.linalg.norm(v)
            else:
                x = xs[-1] if xs else _any_perp(zp)
            d[i - 1], a[i - 1] = 0.0, v @ x
        al[i - 1] = np.arctan2(np.cross(zp, zn) @ x, zp @ zn)
        xs.append(x)
        origins.append(fn)
    x0 = xs[0] if xs else _any_perp(Z[0])
    xs = [x0] + xs
    for r in range(n - 1):     # row r: from x_r to x_{r+1} about z_r (theta_1 = 0, x_0 = x_1)
        th[r] = np.arctan2(np.cross(xs[r], xs[r + 1]) @ Z[r], xs[r] @ xs[r + 1])
    # last joint: frame n = frame n-1 turned (theta_n = 0, d = a = alpha = 0)
    X_base = np.eye(4)
    X_base[:3, 0], X_base[:3, 2] = x0, Z[0]
    X_base[:3, 1] = np.cross(Z[0], x0)
    X_base[:3, 3] = O
    F = X_base.copy()
    for i in range(n):
        F = F @ _dh(th[i], d[i], a[i], al[i])
    return dict(theta=th, d=d, a=a, alpha=al, X_base=X_base,
                X_tool=invert_transforms(F) @ np.asarray(X_tip, float))


def _any_perp(z):
    r = np.array([1.0, 0.0, 0.0]) if abs(z[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    x = np.cross(r, z)
    return x / np.linalg.norm(x)


def _normalise(dh, pattern, tol):
    """The DH table with twists turned into ``pattern`` by pushing half turns down the
    chain: returns ``(theta0, s, d, a, tail)`` or None; ``theta_i = s_i q_i + theta0_i``
    and ``tail`` (4 x 4) the half turn left after joint 6 (for the tool)."""
    n = len(pattern)
    th0, s, d = dh["theta"].copy(), np.ones(n), dh["d"].copy()
    a, al = dh["a"].copy(), dh["alpha"].copy()
    flip = False
    for i in range(n):
        if flip:                       # Rx(pi) Rz(t) Tz(d) Tx(a) Rx(al) = Rz(-t) Tz(-d) Tx(a) Rx(al + pi)
            th0[i], s[i], d[i], al[i] = -th0[i], -s[i], -d[i], al[i] + np.pi
        diff = np.angle(np.exp(1j * (al[i] - pattern[i])))
        if abs(diff) <= tol:
            flip = False
        elif abs(abs(diff) - np.pi) <= tol:
            flip = True                # Rx(al) = Rx(pattern) Rx(pi)
        else:
            return None
    tail = np.eye(4)
    if flip:
        tail[1, 1] = tail[2, 2] = -1.0
    return th0, s, d, a, tail


def analytic_family(model, family: str | None = None):
    """The closed-form 6R solver data of ``model``, or None when it is neither an OPW
    nor a UR-type arm (``family`` forces one). Cached on the model."""
    key = ("ik_6r", family)
    cache = model.extras.setdefault("_cache", {}) if isinstance(model.extras, dict) else {}
    if key in cache:
        return cache[key]
    out = None
    if model.n == 6 and all(model.is_revolute):
        pts, dirs, X_tip = axis_lines(model)
        dh = dh_from_axes(pts, dirs, X_tip)
        for fam in ((family,) if family else FAMILIES):
            norm = _normalise(dh, _PATTERN[fam], 1e-9)
            if norm is None:
                continue
            th0, s, d, a, tail = norm
            scale = max(1.0, float(np.abs(np.r_[a, d]).max()))
            if any(abs(a[k]) > STRUCTURE_TOL * scale for k in _ZERO_A[fam]) or \
                    any(abs(d[k]) > STRUCTURE_TOL * scale for k in _ZERO_D[fam]):
                continue
            X_tool = tail @ dh["X_tool"]
            if fam == "ur":
                # frame 6's origin may be any point of axis 6, but the UR solution needs
                # it off axis 5: put it at the tool's height on axis 6 (0.1 m if that is 0)
                h = X_tool[2, 3] if abs(X_tool[2, 3]) > 1e-3 else 0.1
                d = d.copy()
                d[5] += h
                X_tool = X_tool.copy()
                X_tool[2, 3] -= h
            cand = dict(family=fam, theta0=th0, sign=s, a=a, d=d,
                        X_base=dh["X_base"], X_tool=X_tool,
                        X_base_inv=invert_transforms(dh["X_base"]))
            cand["X_tool_inv"] = invert_transforms(cand["X_tool"])
            if _check(model, cand):
                out = cand
                break
    cache[key] = out
    return out


def _canonical_fk(p, th):
    """FK of the canonical table (the family's exact twists) at DH angles th (N, 6)."""
    al = _PATTERN[p["family"]]
    X = np.broadcast_to(p["X_base"], (len(th), 4, 4)).copy()
    for i in range(6):
        A = np.stack([_dh(t, p["d"][i], p["a"][i], al[i]) for t in th[:, i]])
        X = X @ A
    return X @ p["X_tool"]


def _check(model, p, trials: int = 16) -> bool:
    from coopsim.robots.kinematics import forward_kinematics
    rng = np.random.default_rng(0)
    q = rng.uniform(-np.pi, np.pi, (trials, 6))
    X = forward_kinematics(model, q)
    Xc = _canonical_fk(p, q * p["sign"] + p["theta0"])
    scale = max(1.0, float(np.abs(X[:, :3, 3]).max()))
    return bool(np.abs(X - Xc).max() <= 1e-9 * scale)


# --- the solvers: all 8 branches, batched -------------------------------------------------

def _wrap(t):
    """Angles into [-pi, pi)."""
    return (t + np.pi) % (2 * np.pi) - np.pi


def _mt_m(A, B):
    """``A^T @ B`` for stacks of 3 x 3 matrices, as sums of columns (numpy's batched
    matmul costs several times more on 3 x 3 blocks)."""
    return np.stack([np.stack([(A[:, :, i] * B[:, :, j]).sum(axis=1) for j in range(3)],
                              axis=1) for i in range(3)], axis=1)


def _m_mt(A, B):
    """``A @ B^T`` for stacks of 3 x 3 matrices."""
    return np.stack([np.stack([(A[:, i, :] * B[:, j, :]).sum(axis=1) for j in range(3)],
                              axis=1) for i in range(3)], axis=1)


def _opw_branches(p, R, pos):
    """DH angles (N, 8, 6) and reach flags (N, 8) of the OPW structure."""
    a1, a2, a3 = p["a"][0], p["a"][1], p["a"][2]
    d1, d3, d4, d6 = p["d"][0], p["d"][2], p["d"][3], p["d"][5]
    N = len(pos)
    w = pos - d6 * R[:, :, 2]
    r2 = w[:, 0] ** 2 + w[:, 1] ** 2
    X0 = np.sqrt(np.maximum(r2 - d3 * d3, 0.0))
    reach1 = r2 - d3 * d3 >= -1e-12
    k = np.hypot(a3, d4)
    psi = np.arctan2(d4, a3)
    th = np.empty((N, 8, 6))
    ok = np.empty((N, 8), dtype=bool)
    excess = np.zeros((N, 8))
    v = d1 - w[:, 2]
    for sh in (0, 1):
        X = X0 if sh == 0 else -X0
        t1 = np.arctan2(w[:, 1], w[:, 0]) - np.arctan2(d3, X)
        u = X - a1
        s2 = u * u + v * v
        cg = (s2 - a2 * a2 - k * k) / (2 * a2 * k)
        reach = reach1 & (np.abs(cg) <= 1 + 1e-12)
        g0 = np.arccos(np.clip(cg, -1.0, 1.0))
        s = np.sqrt(s2)
        ex = np.maximum.reduce([s - (abs(a2) + k), (abs(abs(a2) - k)) - s,
                                np.zeros(N)])
        c1, s1 = np.cos(t1), np.sin(t1)
        for el in (0, 1):
            g = g0 if el == 0 else -g0
            t3 = g - psi
            t2 = np.arctan2(v, u) - np.arctan2(k * np.sin(g), a2 + k * np.cos(g))
            t23 = t2 + t3
            c23, s23 = np.cos(t23), np.sin(t23)
            # R_03 = Rz(t1) Rx(-90) Rz(t23) Rx(-90): its columns
            x3 = np.stack([c1 * c23, s1 * c23, -s23], axis=1)
            y3 = np.stack([s1, -c1, np.zeros(N)], axis=1)
            z3 = np.stack([-c1 * s23, -s1 * s23, -c23], axis=1)
            R03 = np.stack([x3, y3, z3], axis=2)
            M = _mt_m(R03, R)                         # Rz(t4) Ry(-t5) Rz(t6)
            sb = np.hypot(M[:, 0, 2], M[:, 1, 2])
            for fl in (0, 1):
                b = sh * 4 + el * 2 + fl
                sg = 1.0 if fl == 0 else -1.0
                # Rz(t4) Ry(u) Rz(t6) with u = -t5: M13 = c4 su, M23 = s4 su. t4 from them
                # (when su is small t4 is poorly fixed; on the wrist singularity t4 = 0),
                # then u and t6 from Rz(-t4) M = Ry(u) Rz(t6), so that the three angles
                # always give M to rounding, however poorly t4 itself is fixed
                sing = sb < 1e-300
                t4 = np.where(sing, 0.0, np.arctan2(sg * M[:, 1, 2], sg * M[:, 0, 2]))
                c4, s4 = np.cos(t4), np.sin(t4)
                m02 = c4 * M[:, 0, 2] + s4 * M[:, 1, 2]
                m10 = -s4 * M[:, 0, 0] + c4 * M[:, 1, 0]
                m11 = -s4 * M[:, 0, 1] + c4 * M[:, 1, 1]
                uu = np.arctan2(m02, M[:, 2, 2])
                t6 = np.arctan2(m10, m11)
                th[:, b] = np.stack([t1, t2, t3, t4, -uu, t6], axis=1)
                ok[:, b] = reach
                excess[:, b] = ex
    return th, ok, excess


def _ur_branches(p, R, pos):
    """DH angles (N, 8, 6) and reach flags (N, 8) of the UR structure."""
    a2, a3 = p["a"][1], p["a"][2]
    d1, d4, d5, d6 = p["d"][0], p["d"][3], p["d"][4], p["d"][5]
    N = len(pos)
    p5 = pos - d6 * R[:, :, 2]
    r = np.hypot(p5[:, 0], p5[:, 1])
    phi = np.arctan2(p5[:, 1], p5[:, 0])
    ratio = np.where(r > 0, d4 / np.where(r > 0, r, 1.0), np.inf)
    reach1 = np.abs(ratio) <= 1 + 1e-12
    base = np.arcsin(np.clip(ratio, -1.0, 1.0))
    th = np.empty((N, 8, 6))
    ok = np.empty((N, 8), dtype=bool)
    excess = np.zeros((N, 8))
    for sh in (0, 1):
        t1 = phi + base if sh == 0 else phi + np.pi - base
        c1, s1 = np.cos(t1), np.sin(t1)
        n1 = np.stack([s1, -c1, np.zeros(N)], axis=1)       # z1, the plane's normal
        c5 = ((pos * n1).sum(axis=1) - d4) / d6
        reach5 = np.abs(c5) <= 1 + 1e-12
        # z1 in tool (frame 6) axes: (s5 c6, -s5 s6, c5); t5 from it with atan2 (well
        # conditioned also near the wrist singularity, where arccos(c5) is not)
        zx = np.einsum("nij,ni->nj", R, n1)
        s5a = np.hypot(zx[:, 0], zx[:, 1])
        # frame 1: o1 = (0, 0, d1), x1 = (c1, s1, 0), y1 = (0, 0, 1), z1 = n1
        for wr in (0, 1):
            sg = 1.0 if wr == 0 else -1.0
            t5 = np.arctan2(sg * s5a, zx[:, 2])
            s5 = np.sin(t5)
            sing = s5a < 1e-300
            t6 = np.where(sing, 0.0, np.arctan2(-sg * zx[:, 1], sg * zx[:, 0]))
            # T14 = A2 A3 A4 = inv(A1) T inv(A6) inv(A5), in frame 1
            c6, s6 = np.cos(t6), np.sin(t6)
            # R_46 = Rz(t5) Rx(-90) Rz(t6); R_14 = R_01^T R R_46^T; p_14 = o4 in frame 1
            c5v = np.cos(t5)
            R45 = np.zeros((N, 3, 3))
            R45[:, 0, 0], R45[:, 0, 2] = c5v, -s5
            R45[:, 1, 0], R45[:, 1, 2] = s5, c5v
            R45[:, 2, 1] = -1.0
            R56 = np.zeros((N, 3, 3))
            R56[:, 0, 0], R56[:, 0, 1], R56[:, 1, 0], R56[:, 1, 1] = c6, -s6, s6, c6
            R56[:, 2, 2] = 1.0
            R46 = _m_mt(R45, np.swapaxes(R56, 1, 2))
            R01 = np.zeros((N, 3, 3))
            R01[:, 0, 0], R01[:, 1, 0] = c1, s1
            R01[:, 2, 1] = 1.0
            R01[:, 0, 2], R01[:, 1, 2] = s1, -c1
            R04 = _m_mt(R, R46)
            R14 = _mt_m(R01, R04)
            # o4 = p - d6 z6 - d5 z4  (o5 = o4 + d5 z4, o6 = o5 + d6 z5)
            o4 = p5 - d5 * R04[:, :, 2]
            q14 = np.einsum("nji,nj->ni", R01, o4 - np.array([0.0, 0.0, d1]))
            x, y = q14[:, 0], q14[:, 1]     # o3 = o4 - d4 z3 and z3 = z1: same x, y
            s2 = x * x + y * y
            c3 = (s2 - a2 * a2 - a3 * a3) / (2 * a2 * a3)
            reach3 = np.abs(c3) <= 1 + 1e-12
            t3a = np.arccos(np.clip(c3, -1.0, 1.0))
            t234 = np.arctan2(R14[:, 1, 0], R14[:, 0, 0])
            s = np.sqrt(s2)
            ex = np.maximum.reduce([s - (abs(a2) + abs(a3)), abs(abs(a2) - abs(a3)) - s,
                                    np.zeros(N)])
            for el in (0, 1):
                b = sh * 4 + wr * 2 + el
                t3 = t3a if el == 0 else -t3a
                t2 = np.arctan2(y, x) - np.arctan2(a3 * np.sin(t3), a2 + a3 * np.cos(t3))
                t4 = t234 - t2 - t3
                th[:, b] = np.stack([t1, t2, t3, t4, t5, t6], axis=1)
                ok[:, b] = reach1 & reach5 & reach3
                excess[:, b] = ex + np.where(reach1, 0.0, np.abs(d4) - r)
    return th, ok, excess


def ik_6r(model, X_BT, seed=None, family: str | None = None, branch: int | None = None,
          accept_tol: float = 1e-9, all_branches: bool = False, validate: bool = True):
    """Closed-form IK of an OPW or UR-type 6R arm (see the module notes).

    With the compiled kernels built (``coopsim._native``) the whole call runs per sample
    in C (``_native/ik_6r.c``: validation, all 8 branches, the wrap into the limits, the
    choice nearest the seed, the FK check), with the results of the numpy code below to
    rounding; samples it leaves out (invalid or non-finite targets) are redone by the
    numpy code, which runs for every sample with ``COOPSIM_NATIVE=0``.

    Parameters
    ----------
    model : RobotModel
    X_BT : (N, 4, 4) or (4, 4) array_like
        Tool poses in the robot's base frame.
    seed : (6,) or (N, 6) array_like, optional
        The branch nearest the seed is chosen (and 2*pi shifts nearest it).
    family : {"opw", "ur"}, optional
        Force a family (default: detected).
    branch : int, optional
        Always this branch (index into :data:`BRANCHES_6R`).
    all_branches : bool
        Return ``(q (N, 8, 6), valid (N, 8))`` instead of an :class:`IKResult`.
    validate : bool
        Check that the targets are rigid transforms (the planner's computed poses are).
    """
    from coopsim.spatial import check_shape
    p = analytic_family(model, family)
    if p is None:
        raise InputError(f"no closed-form IK for {model.name!r}: it is neither an OPW arm "
                         "(spherical wrist, axes 2 and 3 parallel) nor a UR-type arm (axes "
                         "2-4 parallel); use method='numeric'", "method")
    if branch is not None and not (isinstance(branch, (int, np.integer))
                                   and 0 <= int(branch) < 8):
        raise InputError(f"branch must be an index 0-7 into BRANCHES_6R, got {branch!r}",
                         "branch")
    X = check_shape(X_BT, (4, 4), "X_BT")
    if X.ndim == 2:
        X = X[None]
    if X.ndim != 3:
        X = target_poses(X)          # raises the shape error
    N = len(X)
    seeds = seed_vectors(seed, N, 6)
    kernel = _native_kernel() if N else None
    if kernel is None:
        if validate:
            X = target_poses(X)
        return _ik_6r_numpy(model, p, X, seeds, branch, accept_tol, all_branches)
    out, flag = _ik_6r_native(kernel, model, p, X, seeds, branch, accept_tol, all_branches)
    redo = np.flatnonzero(flag)
    if len(redo):
        if validate and np.any(flag[redo] & _FLAG_INVALID):
            target_poses(X)          # raises the error the numpy path raises
        part = _ik_6r_numpy(model, p, X[redo], None if seeds is None else seeds[redo],
                            branch, accept_tol, all_branches)
        if all_branches:
            out["q_all"][redo], out["valid"][redo] = part
        else:
            for key in out:
                if key not in ("q_all", "valid"):
                    out[key][redo] = getattr(part, key)
    if all_branches:
        return out["q_all"], out["valid"]
    return IKResult(q=out["q"], ok=out["ok"], reachable=out["reachable"],
                    reach_excess=out["reach_excess"], orientation_off=np.zeros(N),
                    within_limits=out["within_limits"], pos_error=out["pos_error"],
                    rot_error=out["rot_error"], branch=out["branch"],
                    converged=out["reachable"].copy(),
                    iterations=np.zeros(N, dtype=np.int64), method="closed_form",
                    mask="full")


def _ik_6r_numpy(model, p, X, seeds, branch, accept_tol, all_branches):
    """:func:`ik_6r` in numpy on validated targets ``X`` (N, 4, 4)."""
    from coopsim.robots.ik_common import wrap_into_limits
    from coopsim.robots.kinematics import forward_kinematics
    N = len(X)
    W = p["X_base_inv"] @ X @ p["X_tool_inv"]
    fn = _opw_branches if p["family"] == "opw" else _ur_branches
    th, reach, excess = fn(p, W[:, :3, :3], W[:, :3, 3])
    q_all = _wrap((th - p["theta0"]) * p["sign"])
    ref = None if seeds is None else np.broadcast_to(seeds[:, None, :], q_all.shape)
    q_all = wrap_into_limits(q_all, model.q_min, model.q_max, model.is_revolute, ref=ref)
    within = np.all((q_all >= model.q_min - _LIMIT_TOL) & (q_all <= model.q_max + _LIMIT_TOL),
                    axis=2)
    if all_branches:
        return q_all, reach & within
    rows = np.arange(N)
    if branch is not None:
        b = np.full(N, int(branch))
    else:
        cost = np.sum((q_all - seeds[:, None, :]) ** 2, axis=2) if seeds is not None \
            else np.broadcast_to(np.arange(8.0), (N, 8))
        # invalid branches only when nothing better exists, unreachable ones last; big
        # from the sample's own costs (the compiled kernel's choice, and one sample's
        # NaN does not change another's)
        big = 1e6 + cost.max(axis=1, initial=0.0)[:, None]
        cost = cost + np.where(reach & within, 0.0, big) + np.where(reach, 0.0, big)
        b = np.argmin(cost, axis=1)
    q = q_all[rows, b]
    X_fk = forward_kinematics(model, q)
    pos_err, rot_err = pose_errors(X_fk, X)
    reachable = reach[rows, b]
    within_b = within[rows, b]
    ok = reachable & within_b & (pos_err <= accept_tol) & (rot_err <= accept_tol)
    return IKResult(q=q, ok=ok, reachable=reachable, reach_excess=excess[rows, b],
                    orientation_off=np.zeros(N), within_limits=within_b, pos_error=pos_err,
                    rot_error=rot_err, branch=b, converged=reachable,
                    iterations=np.zeros(N, dtype=np.int64), method="closed_form",
                    mask="full")


# --- the compiled path (_native/ik_6r.c) ---------------------------------------------------

#: Tolerance (rad) on the joint limits of a branch.
_LIMIT_TOL = 1e-9
#: Bits of the C kernel's per-sample flag: the sample is redone by the numpy code.
_FLAG_INVALID, _FLAG_NONFINITE = 1, 4


def _native_kernel():
    """The C function ``coopsim_ik_6r`` with its signature, or None if not built or
    switched off."""
    P, L = _native.PTR, ctypes.c_long
    return _native.kernel("coopsim_ik_6r", [L, P, P, L, P] + [P] * 11, ctypes.c_long)


def fk_check_chain(model):
    """The model's FK as ``X_base, [(offset_i, T_i)], X_tool`` with joint i =
    ``Rz(q_i + offset_i) T_i`` (a DH table written as a general chain; the same poses as
    :func:`coopsim.robots.kinematics.forward_kinematics` to rounding)."""
    from coopsim.robots.kinematics import _twist_cos_sin
    n = model.n
    Xb = np.asarray(model.X_base, dtype=float).copy()
    Xt = np.asarray(model.X_tool, dtype=float).copy()
    if model.is_chain:
        return Xb, np.zeros(n), np.asarray(model.joint_T, dtype=float).copy(), Xt
    a, d = np.asarray(model.a, float), np.asarray(model.d, float)
    ca, sa = _twist_cos_sin(np.asarray(model.alpha, float))

    def txrx(i):
        M = np.eye(4)
        M[1, 1], M[1, 2], M[2, 1], M[2, 2] = ca[i], -sa[i], sa[i], ca[i]
        M[0, 3] = a[i]
        return M

    T = np.zeros((n, 4, 4))
    for i in range(n):
        Tz = np.eye(4)
        Tz[2, 3] = d[i]
        if not model.modified:            # Rz(q + theta) Tz(d) Tx(a) Rx(alpha)
            T[i] = Tz @ txrx(i)
        else:                             # Tx(a) Rx(alpha) Rz(q + theta) Tz(d)
            T[i] = Tz @ txrx(i + 1) if i + 1 < n else Tz
    if model.modified:
        Xb = Xb @ txrx(0)
    return Xb, np.asarray(model.theta, float).copy(), T, Xt


def _native_params(model, p, accept_tol):
    cache = model.extras.setdefault("_cache", {}) if isinstance(model.extras, dict) else {}
    key = ("ik_6r_native", p["family"], id(p), float(accept_tol))
    hit = cache.get(key)
    if hit is not None:
        return hit
    from coopsim.spatial import ORTHONORMAL_TOL
    Xb, off, T, Xt = fk_check_chain(model)
    a, d = p["a"], p["d"]
    P = np.concatenate([
        np.asarray(p["X_base_inv"], float).ravel(), np.asarray(p["X_tool_inv"], float).ravel(),
        Xb.ravel(), Xt.ravel(), T[:, :3, :4].ravel(), off, a, d, p["theta0"], p["sign"],
        np.asarray(model.q_min, float), np.asarray(model.q_max, float),
        [np.hypot(a[2], d[3]), np.arctan2(d[3], a[2]), 0.0 if p["family"] == "opw" else 1.0,
         accept_tol, ORTHONORMAL_TOL, _LIMIT_TOL]])
    assert P.shape == (184,)
    P = np.ascontiguousarray(P, dtype=float)
    P.flags.writeable = False
    cache[key] = P
    return P


#: Samples per call of the compiled kernel at most (:func:`_ik_6r_native`): longer paths
#: are split, their blocks run on both cores.
IK_BLOCK = 8192


def _ik_6r_native(kernel, model, p, X, seeds, branch, accept_tol, all_branches):
    """:func:`ik_6r` on all samples in C; returns the outputs and the per-sample flags
    (nonzero: left to the numpy code)."""
    N = len(X)
    Xc = np.ascontiguousarray(X, dtype=float)
    sc = None if seeds is None else np.ascontiguousarray(seeds, dtype=float)
    P = _native_params(model, p, accept_tol)
    out = dict(q=np.empty((N, 6)), ok=np.empty(N, bool), reachable=np.empty(N, bool),
               reach_excess=np.empty(N), within_limits=np.empty(N, bool),
               pos_error=np.empty(N), rot_error=np.empty(N), branch=np.empty(N, np.int64))
    if all_branches:
        out["q_all"], out["valid"] = np.empty((N, 8, 6)), np.empty((N, 8), bool)
    flag = np.empty(N, dtype=np.uint8)
    ptr = _native.ptr
    # each output's address and its bytes per sample
    outs = [(ptr(out[k]), out[k].strides[0]) for k in
            ("q", "ok", "reachable", "reach_excess", "within_limits", "pos_error",
             "rot_error", "branch")] + [(ptr(flag), 1)]
    tail = [(ptr(out["q_all"]), 8 * 48), (ptr(out["valid"]), 8)] if all_branches else None
    X0, s0, b = ptr(Xc), None if sc is None else ptr(sc), -1 if branch is None else int(branch)

    def block(sl):
        # samples sl.start:sl.stop, every pointer moved to its first (a sample's result
        # does not depend on its place in the batch: the kernel pads its last block)
        k = sl.start
        extra = (None, None) if tail is None else tuple(a + st * k for a, st in tail)
        kernel(sl.stop - k, X0 + 128 * k, None if s0 is None else s0 + 48 * k, b, ptr(P),
               *(a + st * k for a, st in outs), *extra)
    # long paths in blocks on both cores (the kernel releases the GIL; COOPSIM_THREADS=1
    # or a thread whose blocks stay on it: one call)
    for_each_block(block, N, block=IK_BLOCK)
    return out, flag
