"""The carried object's load and how the grasping robots share it.

Sign convention (used throughout :mod:`coopsim.dynamics`)
----------------------------------------------------------
A *grasp wrench* ``w_i = [f_i; n_i]`` is the force and moment that robot i's tool
applies **on the object**, expressed in the reference frame R, the moment taken
about the grasp point (the tool point, at ``p_i`` from the object-frame origin).
The robot feels the opposite, ``-w_i``, at its flange: that is the wrench the
environment applies to the arm, which :func:`coopsim.dynamics.rnea.rnea` takes as
``f_ext_tool``.

The *object wrench* ``W = [f; n]`` is the total the grasps must apply (moment about
the object-frame origin, in R) so that the object follows its path under gravity;
``W = G w`` with the grasp matrix ``G`` of :func:`grasp_matrix`.
"""

from __future__ import annotations

import numpy as np

from coopsim.errors import InputError
from coopsim.spatial import check_finite, check_shape, check_transform, skew


def _vec(a, n_tail, name):
    arr = check_finite(a, name)
    return check_shape(arr, n_tail, name)


def object_wrench(mass, com, inertia, X_RP, V_RP, A_RP, gravity) -> np.ndarray:
    r"""Wrench ``[f; n]`` the grasps must apply to move the object along its path.

    Newton-Euler equations of the rigid object (Table 2: its mass and inertia)
    written at the object-frame origin, with the origin's twist and acceleration
    as the path gives them (section 2.2, the ``v`` and ``v̇`` of equations (4)-(6)):

    .. math::

        c = R\,c_P, \quad I_R = R\,I_P\,R^T, \quad
        a_c = a + \alpha \times c + \omega \times (\omega \times c) \\
        f = m\,(a_c - g), \quad
        n = I_R\,\alpha + \omega \times I_R\,\omega + c \times f

    Parameters
    ----------
    mass : float
        Object mass (kg), >= 0.
    com : (3,) array
        Centre of mass in the object frame P (m).
    inertia : (3, 3) array
        Inertia about the centre of mass, in the object frame (kg m^2).
    X_RP : (N, 4, 4) array
        Object pose in the reference frame.
    V_RP : (N, 6) array
        ``[v; omega]``: velocity of the object-frame origin and angular velocity,
        in R (m/s, rad/s).
    A_RP : (N, 6) array
        ``[a; alpha]``: acceleration of the object-frame origin and angular
        acceleration, in R (m/s^2, rad/s^2).
    gravity : (3,) array
        Gravitational acceleration in R (m/s^2), e.g. ``[0, 0, -9.81]``.

    Returns
    -------
    (N, 6) array
        ``[f; n]`` in R (N, N m), moment about the object-frame origin.
    """
    mass = float(mass)
    if not np.isfinite(mass) or mass < 0:
        raise InputError(f"must be a non-negative number, got {mass}", "object.mass")
    com = _vec(com, (3,), "object.com").reshape(3)
    inertia = _vec(inertia, (3, 3), "object.inertia").reshape(3, 3)
    X_RP = check_transform(X_RP, "X_RP").reshape(-1, 4, 4)
    N = len(X_RP)
    V = _vec(V_RP, (6,), "V_RP").reshape(-1, 6)
    A = _vec(A_RP, (6,), "A_RP").reshape(-1, 6)
    if len(V) != N or len(A) != N:
        raise InputError(f"expected {N} samples like X_RP, got V_RP {len(V)} and A_RP {len(A)}",
                         "V_RP")
    g = _vec(gravity, (3,), "gravity").reshape(3)
    return _object_wrench(mass, com, inertia, X_RP[:, :3, :3], V, A, g)


def _object_wrench(mass, com, inertia, R, V, A, g) -> np.ndarray:
    """:func:`object_wrench` on checked inputs: ``R`` ``(N, 3, 3)`` the object's
    orientation, ``V``, ``A`` ``(N, 6)``, ``g`` ``(3,)``."""
    w, a, alpha = V[:, 3:], A[:, :3], A[:, 3:]
    c = R @ com                                           # (N, 3)
    I_R = R @ inertia @ np.swapaxes(R, 1, 2)               # (N, 3, 3)
    a_c = a + np.cross(alpha, c) + np.cross(w, np.cross(w, c))
    f = mass * (a_c - g)
    Iw = np.einsum("nij,nj->ni", I_R, w)
    n = np.einsum("nij,nj->ni", I_R, alpha) + np.cross(w, Iw) + np.cross(c, f)
    return np.concatenate([f, n], axis=1)


def grasp_matrix(p) -> np.ndarray:
    r"""Grasp matrix ``G`` ``(N, 6, 6k)``: object wrench from the k grasp wrenches.

    ``W = G w`` with ``w = [f_1; n_1; ...; f_k; n_k]``; block i is the paper's
    ``h_i`` of equation (4), ``[[I3, 0], [skew(p_i), I3]]`` — the transpose of the
    map from the object's twist to the twist of tool i (statics is the dual of
    equation (4)).

    Parameters
    ----------
    p : (N, k, 3) array
        Vectors from the object-frame origin to each grasp point, in R (m).

    Returns
    -------
    (N, 6, 6k) array
    """
    p = _vec(p, (3,), "p")
    if p.ndim != 3:
        raise InputError(f"expected shape (N, k, 3), got shape {p.shape}", "p")
    N, k, _ = p.shape
    G = np.zeros((N, 6, 6 * k))
    eye = np.eye(3)
    for i in range(k):                      # k is the number of robots (2 or 3)
        G[:, :3, 6 * i:6 * i + 3] = eye
        G[:, 3:, 6 * i:6 * i + 3] = skew(p[:, i])
        G[:, 3:, 6 * i + 3:6 * i + 6] = eye
    return G


class LoadShare:
    """How the grasps share an object wrench (see the module's sign convention).

    wrench_R : (N, k, 6)
        ``[f; n]`` each tool applies on the object, in R, moment about its tool point.
    wrench_T : (N, k, 6)
        The same in the tool frame T_i (coordinates of T_i, moment about the tool point).
    internal : (N, k, 6)
        The internal (squeezing) part of ``wrench_R``: it lies in the null space of
        ``G`` and adds nothing to the object wrench. Zero unless asked for.
    residual : (N,)
        ``|G w - W|``; non-zero only where no robot carries load (all weights 0).
    grasp_points : (N, k, 3)
        Vectors from the object-frame origin to each tool point, in R (m).
    G : (N, 6, 6k)
        The grasp matrix (:func:`grasp_matrix` of ``grasp_points``; formed when asked
        for, the solution does not need it per sample).

    Every array but ``wrench_R`` may be left out (None) with ``derive(name)`` given to
    compute it when first read: the dynamics stage keeps only ``wrench_R`` for a whole
    plan, the rest follows from it and the object's poses.
    """

    _DERIVED = ("wrench_T", "internal", "residual", "grasp_points")

    def __init__(self, wrench_R, wrench_T=None, internal=None, residual=None,
                 grasp_points=None, derive=None):
        self.wrench_R = wrench_R
        self._arrays = {"wrench_T": wrench_T, "internal": internal, "residual": residual,
                        "grasp_points": grasp_points}
        self._derive = derive

    def _get(self, name):
        a = self._arrays[name]
        if a is None:
            if self._derive is None:
                raise AttributeError(f"LoadShare has no {name}")
            a = self._arrays[name] = self._derive(name)
        return a

    def _set(self, name, value):
        self._arrays[name] = value

    wrench_T = property(lambda s: s._get("wrench_T"), lambda s, v: s._set("wrench_T", v))
    internal = property(lambda s: s._get("internal"), lambda s, v: s._set("internal", v))
    residual = property(lambda s: s._get("residual"), lambda s, v: s._set("residual", v))
    grasp_points = property(lambda s: s._get("grasp_points"),
                            lambda s, v: s._set("grasp_points", v))

    @property
    def G(self) -> np.ndarray:
        return grasp_matrix(self.grasp_points)

    @property
    def flange_wrench_R(self) -> np.ndarray:
        """``(N, k, 6)`` what each robot feels at its flange: ``-wrench_R``."""
        return -self.wrench_R


def _share_inputs(W, X_RP, X_PT, weights):
    """Checked inputs of the load sharing: W (N, 6), X_RP (N, 4, 4), X_PT (k, 4, 4),
    weights (N, k) (a broadcast view) or None (all 1)."""
    W = _vec(W, (6,), "W").reshape(-1, 6)
    X_RP = check_transform(X_RP, "X_RP").reshape(-1, 4, 4)
    N = len(X_RP)
    if len(W) != N:
        raise InputError(f"expected {N} samples like X_RP, got {len(W)}", "W")
    X_PT = [check_transform(X, f"X_PT[{i}]").reshape(4, 4) for i, X in enumerate(X_PT)]
    k = len(X_PT)
    if k == 0:
        raise InputError("needs at least one grasp", "X_PT")
    X_PT = np.stack(X_PT)                                   # (k, 4, 4)
    wts = None
    if weights is not None:
        wts = check_finite(weights, "weights")
        if wts.shape not in ((k,), (N, k)):
            raise InputError(f"expected shape ({k},) or ({N}, {k}), got shape {wts.shape}",
                             "weights")
        if np.any(wts < 0):
            raise InputError(f"weights must not be negative, got {wts.min():g}", "weights")
        wts = np.broadcast_to(wts, (N, k))
    return W, X_RP, X_PT, wts


def _rot(R, v):
    """``R @ v`` for ``(N, 3, 3)`` and ``(N, ..., 3)`` (sum of columns, as in rnea.py)."""
    if v.ndim == 3:
        R = R[:, None]
    return R[..., 0] * v[..., 0:1] + R[..., 1] * v[..., 1:2] + R[..., 2] * v[..., 2:3]


def _rot_t(R, v):
    """``R^T @ v`` for ``(N, 3, 3)`` and ``(N, ..., 3)`` (sum of rows)."""
    if v.ndim == 3:
        R = R[:, None]
    return (R[..., 0, :] * v[..., 0:1] + R[..., 1, :] * v[..., 1:2]
            + R[..., 2, :] * v[..., 2:3])


def _grasp_sets(wts, N, k):
    """The distinct rows of the weights, and the runs of samples that have each.

    Returns ``(sets (S, k), starts (r,), run_set (r,))``: run j covers samples
    ``starts[j]`` up to the next start and has weights ``sets[run_set[j]]``. Consecutive
    equal rows (a grasp held over a phase) are found first, so the cost is one pass over
    the samples plus a sort of the few runs."""
    if wts is None or N == 0:
        return np.ones((1, k)), np.zeros(1, dtype=np.intp), np.zeros(1, dtype=np.intp)
    change = np.any(wts[1:] != wts[:-1], axis=1)
    starts = np.flatnonzero(np.concatenate(([True], change)))
    sets, inv = np.unique(np.asarray(wts[starts]), axis=0, return_inverse=True)
    return sets, starts, inv.reshape(-1)


def grasp_set_maps(G_P, sets) -> np.ndarray:
    """``S_P = D G_P^T (G_P D G_P^T)^+`` ``(S, 6k, 6)`` for each row of weights in
    ``sets`` ``(S, k)`` (``D`` their diagonal, each weight repeated 6 times): the map
    from the object wrench in P to the grasp wrenches in P (see :func:`share_load`).
    A row of zeros (nobody holds the object) maps everything to zero."""
    D = np.repeat(np.asarray(sets, dtype=float), 6, axis=1)   # (S, 6k) diagonals
    GD = G_P[None] * D[:, None, :]                          # (S, 6, 6k)
    M = GD @ G_P.T                                          # (S, 6, 6)
    return np.swapaxes(GD, 1, 2) @ np.linalg.pinv(M, hermitian=True)


class GraspMaps:
    """The fixed grasps ``X_PT`` of k robots and the load-sharing map of each grasp set
    (row of share weights), each computed once and kept: what the dynamics stage
    applies block by block (:func:`share_block`).

    Attributes: ``k``; ``p_P`` ``(k, 3)`` grasp points in P; ``R_PT`` ``(k, 3, 3)``;
    ``G_P`` ``(6, 6k)`` the grasp matrix in P (constant for fixed grasps).
    """

    #: Grasp sets kept; beyond this (weights that change at nearly every sample) the
    #: maps of a block are computed for that block only.
    MAX_KEPT = 4096

    def __init__(self, X_PT):
        X = np.stack([check_transform(x, f"X_PT[{i}]").reshape(4, 4)
                      for i, x in enumerate(X_PT)]) if len(X_PT) else np.zeros((0, 4, 4))
        self.k = len(X)
        self.p_P = np.ascontiguousarray(X[:, :3, 3])
        self.R_PT = np.ascontiguousarray(X[:, :3, :3])
        self.G_P = grasp_matrix(self.p_P[None])[0] if self.k else np.zeros((6, 0))
        self._kept: dict = {}

    #: Grasps whose maps :meth:`shared` keeps between plans (the oldest dropped first).
    SHARED_KEPT = 16
    _shared: dict = {}

    @classmethod
    def shared(cls, X_PT) -> "GraspMaps":
        """The maps of the grasps ``X_PT``, kept between calls for grasps of equal values
        (a plan planned again, or plans of one cell: their maps are computed once). For
        the rows of grasp flags (equal weights: at most ``2**k`` rows) only; each map is
        a function of its row and the grasps alone, so the values are those of a new
        :class:`GraspMaps`."""
        try:
            X = [np.asarray(x, dtype=float) for x in X_PT]
        except (TypeError, ValueError):
            return cls(X_PT)                     # its check names the bad grasp
        key = (len(X),) + tuple(x.shape for x in X) + (b"".join(x.tobytes() for x in X),)
        hit = cls._shared.get(key)
        if hit is None:
            hit = cls(X_PT)
            if len(cls._shared) >= cls.SHARED_KEPT:
                cls._shared.pop(next(iter(cls._shared)))
            cls._shared[key] = hit
        return hit

    def table(self, rows) -> np.ndarray:
        """``(S, 6k, 6)`` maps of the weight rows ``rows`` ``(S, k)``, in their order."""
        rows = np.asarray(rows, dtype=float)
        keys = [r.tobytes() for r in rows]
        missing = [i for i, key in enumerate(keys) if key not in self._kept]
        new = grasp_set_maps(self.G_P, rows[missing]) if missing else None
        if not missing or len(self._kept) + len(missing) <= self.MAX_KEPT:
            for j, i in enumerate(missing):
                self._kept[keys[i]] = new[j]
            return np.stack([self._kept[key] for key in keys]) if keys else \
                np.zeros((0, 6 * self.k, 6))
        out = np.empty((len(rows), 6 * self.k, 6))
        out[missing] = new
        for i, key in enumerate(keys):
            if key in self._kept:
                out[i] = self._kept[key]
        return out


def share_block(W, R, S_tab, which, maps: GraspMaps, R_BR, out):
    """The load sharing of one block of samples, written into ``out`` (the numpy twin of
    ``coopsim_share_block`` in ``_native/load_share.c``).

    ``W`` ``(B, 6)`` object wrench in R (set to zero where ``which < 0``: nobody holds
    the object), ``R`` ``(B, 3, 3)`` the object's orientation, ``S_tab`` ``(S, 6k, 6)``
    maps (:meth:`GraspMaps.table`), ``which`` ``(B,)`` each sample's map (-1: none),
    ``R_BR`` ``(k, 3, 3)`` rotations from R to each robot's base. ``out`` is the tuple
    ``(W, wrench_R (B, k, 6), wrench_T (B, k, 6), residual (B,), grasp_points (B, k, 3),
    f_tool (k, B, 6))``, wrench_T, residual and grasp_points None when not wanted;
    ``f_tool[i]`` is what robot i feels at its tool, in its base frame (minus its grasp
    wrench), the RNEA's external tip wrench.
    """
    W_out, wR_out, wT_out, res_out, gp_out, ft_out = out     # wT, res, gp may be None
    B, k = len(W), maps.k
    held = which >= 0
    W = np.where(held[:, None], W, 0.0)
    W_out[:] = W
    W_P = np.empty((B, 2, 3))
    W_P[:, 0] = _rot_t(R, W[:, :3])
    W_P[:, 1] = _rot_t(R, W[:, 3:])
    W_P = W_P.reshape(B, 6)
    w_P = np.zeros((B, 6 * k))
    if len(S_tab) <= 8:                     # a few grasp sets: one product each
        for s_ in range(len(S_tab)):
            sel = which == s_
            w_P[sel] = W_P[sel] @ S_tab[s_].T
    else:                                   # weights varying per sample
        w_P[held] = np.einsum("nij,nj->ni", S_tab[which[held]], W_P[held])
    if res_out is not None:
        res_out[:] = np.linalg.norm(w_P @ maps.G_P.T - W_P, axis=1)
    w_Pv = w_P.reshape(B, 2 * k, 3)
    wR = _rot(R, w_Pv).reshape(B, k, 6)
    wR_out[:] = wR
    for i in range(k):
        if wT_out is not None:
            # in T_i: R_RT^T = R_PT^T R^T, so the tool-frame wrench is R_PT^T w_P
            wT_out[:, i, :3] = w_Pv[:, 2 * i] @ maps.R_PT[i]
            wT_out[:, i, 3:] = w_Pv[:, 2 * i + 1] @ maps.R_PT[i]
        ft_out[i, :, :3] = wR[:, i, :3] @ -R_BR[i].T
        ft_out[i, :, 3:] = wR[:, i, 3:] @ -R_BR[i].T
    if gp_out is not None:
        gp_out[:] = _rot(R, np.broadcast_to(maps.p_P, (B, k, 3)))


def derive_share(name, R, W, wR, maps: GraspMaps) -> np.ndarray:
    """One of the arrays of a :class:`LoadShare` left out, from ``wrench_R``: ``"wrench_T"``,
    ``"grasp_points"``, ``"residual"`` (``|G w - W|``, in R) or ``"internal"`` (zero),
    for samples with object orientations ``R`` ``(B, 3, 3)``, object wrench ``W``."""
    B, k = len(wR), maps.k
    if name == "internal":
        return np.zeros((B, k, 6))
    gp = _rot(R, np.broadcast_to(maps.p_P, (B, k, 3)))
    if name == "grasp_points":
        return gp
    if name == "wrench_T":
        # R_RT^T = R_PT^T R^T: into P, then into each tool frame
        w_P = _rot_t(R, np.ascontiguousarray(wR).reshape(B, 2 * k, 3))
        out = np.empty((B, k, 6))
        for i in range(k):
            out[:, i, :3] = w_P[:, 2 * i] @ maps.R_PT[i]
            out[:, i, 3:] = w_P[:, 2 * i + 1] @ maps.R_PT[i]
        return out
    if name == "residual":
        F = wR[..., :3].sum(axis=1) - W[:, :3]
        M = (wR[..., 3:] + np.cross(gp, wR[..., :3])).sum(axis=1) - W[:, 3:]
        return np.sqrt(np.sum(F * F, axis=1) + np.sum(M * M, axis=1))
    raise KeyError(name)


def share_load(W, X_RP, X_PT, weights=None, internal=None) -> LoadShare:
    r"""Share the object wrench ``W`` among k grasps: weighted minimum-norm solution.

    Solves ``G w = W`` (:func:`grasp_matrix`) for the grasp wrenches ``w`` with the
    least ``sum_i |w_i|^2 / weight_i``:

    .. math::

        w = D\,G^T (G\,D\,G^T)^{+}\,W, \qquad D = \mathrm{diag}(\mathrm{weights}_i I_6)

    so a robot with twice the weight carries about twice the load, and a weight of
    0 carries nothing (robots that do not hold the object at a sample). With equal
    weights this is ``G^+ W``, which is orthogonal to the null space of ``G``: no
    internal (squeezing) force. Forces (N) and moments (N m) enter one norm, so the
    split of a moment between a force couple and grasp moments depends on the
    length unit; SI is used.

    A fixed grasp's matrix is constant in the object frame P: with ``R = R_RP``,
    ``G_R = Q_6 G_P Q_{6k}^T`` (``Q`` block-diagonal copies of ``R``, since
    ``skew(R p) = R skew(p) R^T``), and ``D`` commutes with ``Q_{6k}``, so
    ``w_R = Q_{6k} S_P Q_6^T W`` with the constant ``S_P = D G_P^T (G_P D G_P^T)^+``.
    ``S_P`` is computed once per distinct row of weights (a grasp set: who holds the
    object), and each sample only rotates ``W`` into P and the result back;
    :func:`share_load_per_sample` is the same solution with one pseudo-inverse per
    sample, the reference the tests compare with.

    Parameters
    ----------
    W : (N, 6) array
        Object wrench ``[f; n]`` in R, moment about the object-frame origin
        (:func:`object_wrench`).
    X_RP : (N, 4, 4) array
        Object pose in R.
    X_PT : sequence of k (4, 4) arrays
        Grasps: tool frame of each robot in the object frame.
    weights : (k,) or (N, k) array, optional
        Non-negative share weights (default all 1).
    internal : (N, 6k) or (6k,) array, optional
        Wanted internal wrenches ``[f_1; n_1; ...]`` (R, moment about each grasp
        point); only their part in the null space of ``G`` is added.

    Returns
    -------
    LoadShare
    """
    W, X_RP, X_PT, wts = _share_inputs(W, X_RP, X_PT, weights)
    N, k = len(X_RP), len(X_PT)
    R = X_RP[:, :3, :3]
    p_P = X_PT[:, :3, 3]                                    # (k, 3) grasp points in P
    G_P = grasp_matrix(p_P[None])[0]                        # (6, 6k), constant
    sets, starts, run_set = _grasp_sets(wts, N, k)
    S_P = grasp_set_maps(G_P, sets)                         # (S, 6k, 6)
    # the object wrench in P, then each grasp set's constant map
    W_P = np.empty((N, 2, 3))
    W_P[:, 0] = _rot_t(R, W[:, :3])
    W_P[:, 1] = _rot_t(R, W[:, 3:])
    W_P = W_P.reshape(N, 6)
    if len(sets) == 1:
        w_P = W_P @ S_P[0].T
    elif len(starts) <= 256:                                # runs: contiguous slices
        w_P = np.empty((N, 6 * k))
        ends = np.append(starts[1:], N)
        for a, b, s_ in zip(starts, ends, run_set):
            np.matmul(W_P[a:b], S_P[s_].T, out=w_P[a:b])
    else:                                                   # weights varying per sample
        which = np.repeat(run_set, np.diff(np.append(starts, N)))
        w_P = np.einsum("nij,nj->ni", S_P[which], W_P)
    w_int_P = None
    if internal is not None:
        z = _vec(internal, (6 * k,), "internal")
        z = np.broadcast_to(z.reshape(-1, 6 * k), (N, 6 * k)).reshape(N, 2 * k, 3)
        z_P = _rot_t(R, z).reshape(N, 6 * k)
        # null-space projector I - G^+ G, constant in P (G has rank 6)
        Gp = G_P.T @ np.linalg.inv(G_P @ G_P.T)
        w_int_P = z_P - z_P @ (Gp @ G_P).T
        w_P = w_P + w_int_P
    residual = np.linalg.norm(w_P @ G_P.T - W_P, axis=1)
    w_Pv = w_P.reshape(N, 2 * k, 3)
    w = _rot(R, w_Pv).reshape(N, k, 6)
    # in T_i: R_RT^T = R_PT^T R^T, so the tool-frame wrench is R_PT^T w_P (constant)
    # (as rows: v^T R_PT, one constant block-diagonal matrix for all grasps)
    BD = np.zeros((6 * k, 6 * k))
    for i in range(2 * k):
        BD[3 * i:3 * i + 3, 3 * i:3 * i + 3] = X_PT[i // 2, :3, :3]
    w_T = (w_P @ BD).reshape(N, k, 6)
    if w_int_P is None:
        w_int = np.zeros((N, k, 6))
    else:
        w_int = _rot(R, w_int_P.reshape(N, 2 * k, 3)).reshape(N, k, 6)
    return LoadShare(wrench_R=w, wrench_T=w_T, internal=w_int, residual=residual,
                     grasp_points=_rot(R, np.broadcast_to(p_P, (N, k, 3))))


def share_load_per_sample(W, X_RP, X_PT, weights=None, internal=None) -> LoadShare:
    """:func:`share_load` solved directly in R, one pseudo-inverse of ``G D G^T`` per
    sample: the formula as written, kept as the reference the tests compare the
    per-grasp-set solution with (and slower: an SVD per sample)."""
    W, X_RP, X_PT, wts = _share_inputs(W, X_RP, X_PT, weights)
    N, k = len(X_RP), len(X_PT)
    X_RT = np.einsum("nij,kjl->nkil", X_RP, X_PT)             # (N, k, 4, 4)
    p = X_RT[:, :, :3, 3] - X_RP[:, None, :3, 3]              # (N, k, 3)
    G = grasp_matrix(p)
    if wts is None:
        wts = np.ones((N, k))
    D = np.repeat(wts, 6, axis=1)                              # (N, 6k) diagonal
    GD = G * D[:, None, :]
    M = GD @ np.swapaxes(G, 1, 2)                              # (N, 6, 6)
    lam = np.einsum("nij,nj->ni", np.linalg.pinv(M, hermitian=True), W)
    w = np.einsum("nji,nj->ni", GD, lam)                       # D G^T lam
    w_int = np.zeros((N, 6 * k))
    if internal is not None:
        z = _vec(internal, (6 * k,), "internal")
        z = np.broadcast_to(z.reshape(-1, 6 * k), (N, 6 * k))
        # Null-space projector I - G^+ G; lstsq-free: G^+ = G^T (G G^T)^-1 (G has rank 6).
        Gp = np.swapaxes(G, 1, 2) @ np.linalg.inv(G @ np.swapaxes(G, 1, 2))
        w_int = z - np.einsum("nij,nj->ni", Gp @ G, z)
        w = w + w_int
    residual = np.linalg.norm(np.einsum("nij,nj->ni", G, w) - W, axis=1)
    w = w.reshape(N, k, 6)
    R_RT = X_RT[:, :, :3, :3]
    RtT = np.swapaxes(R_RT, -1, -2)
    w_T = np.concatenate([np.einsum("nkij,nkj->nki", RtT, w[..., :3]),
                          np.einsum("nkij,nkj->nki", RtT, w[..., 3:])], axis=-1)
    return LoadShare(wrench_R=w, wrench_T=w_T, internal=w_int.reshape(N, k, 6),
                     residual=residual, grasp_points=p)
