"""Resolved joint rates (``robots/rates.py``) and their compiled twin (``coopsim_fk_rates``
in ``_native/fk.c``; the joint moves' twists: ``_native/rates.c``):
against least squares on the stacked damped system (numpy's lstsq), the pseudo-inverse,
finite differences of a joint path's tool twist (the dJ/dt qd term), and each other."""

import numpy as np
import pytest

from coopsim import _native
from coopsim.robots import load_model
from coopsim.robots import rates as R
from coopsim.robots.kinematics import fk_jacobian, manipulability
from robots_helpers import make_arm

#: a 7-joint arm (Kuka iiwa-like DH table): redundant, its rates are the least-norm ones
IIWA = make_arm(a=[0] * 7, alpha=[-np.pi / 2, np.pi / 2, np.pi / 2, -np.pi / 2,
                                  -np.pi / 2, np.pi / 2, 0],
                d=[0.34, 0, 0.4, 0, 0.4, 0, 0.126], name="iiwa-like")
#: a 6-joint arm with a prismatic joint and modified DH (the Stanford arm's structure)
STANFORD = make_arm(a=[0, 0, 0, 0, 0, 0], alpha=[0, -np.pi / 2, np.pi / 2, 0, -np.pi / 2,
                                                 np.pi / 2],
                    d=[0.4, 0.15, 0, 0, 0, 0.1], types=["revolute", "revolute", "prismatic",
                                                        "revolute", "revolute", "revolute"],
                    convention="modified", X_tool=np.array([[0, 0, 1, 0.02], [1, 0, 0, 0.0],
                                                            [0, 1, 0, 0.05], [0, 0, 0, 1.0]]))
MODELS = {"rhino_xr3": None, "puma560": None, "ur5e": None, "iiwa": IIWA,
          "stanford": STANFORD}


def model(name):
    return MODELS[name] if MODELS[name] is not None else load_model(name)


def compiled(m, q):
    """path_rates of ``m`` at ``q`` as a resolved_rates-like function (for the loops)."""
    def impl(J, F, V, A, unreach, w_min, damping, X_tool, rev, modified):
        return R.path_rates(q, V, A, unreach, w_min, damping, X_tool=X_tool, **m.dh_args())
    return impl


def well_conditioned(m, rng, N, frac=0.3):
    """N joint vectors of ``m`` away from singularities (manipulability above ``frac`` of
    the largest of a random sample), their J and frames."""
    q = rng.uniform(-2.0, 2.0, size=(4 * N, m.n))
    if m.joint_types[2] == "prismatic":
        q[:, 2] = rng.uniform(0.2, 0.6, size=4 * N)
    _, J, F = fk_jacobian(q, X_tool=m.X_tool, return_frames=True, **m.dh_args())
    w = manipulability(J)
    keep = np.nonzero(w > frac * w.max())[0][:N]
    assert len(keep) == N
    return q[keep], J[keep], F[keep]


@pytest.mark.parametrize("name", list(MODELS))
def test_rates_are_damped_least_squares(name):
    """qd minimises |J qd - V|^2 + lam^2 |qd|^2 (lstsq on [J; lam I] qd = [V; 0]); for the
    redundant arm without damping, the least-norm solution (pinv)."""
    m = model(name)
    rng = np.random.default_rng(3)
    N = 40
    q, J, F = well_conditioned(m, rng, N)
    V = rng.normal(size=(N, 6))
    unreach = np.arange(N) % 3 == 0           # damped there
    lam = 0.05
    for impl in (compiled(m, q), R.resolved_rates):
        w, qd, res, qdd = impl(J, F, V, None, unreach, 0.0, lam, m.X_tool, m.is_revolute,
                               m.modified)
        assert qdd is None
        for k in range(N):
            l = lam if unreach[k] else 0.0
            if m.n > 6 and l == 0.0:
                ref = np.linalg.pinv(J[k]) @ V[k]
            else:
                Aug = np.vstack([J[k], l * np.eye(m.n)])
                ref = np.linalg.lstsq(Aug, np.r_[V[k], np.zeros(m.n)], rcond=None)[0]
            np.testing.assert_allclose(qd[k], ref, rtol=1e-8, atol=1e-9)
            assert res[k] == pytest.approx(np.linalg.norm(J[k] @ qd[k] - V[k]), abs=1e-9)
        np.testing.assert_allclose(w, manipulability(J), rtol=1e-9)
        if m.n >= 6:
            assert np.all(res[~unreach] < 1e-9)       # (redundant / square) arms follow V


@pytest.mark.parametrize("name", list(MODELS))
def test_accelerations_from_a_finite_difference_twist(name):
    """Along a smooth joint path q(t): the tool twist V = J(q) qd and its derivative A
    (central differences of V); resolved_rates gives back qd and qdd (so the dJ/dt qd
    term is right)."""
    m = model(name)
    t = np.linspace(0.0, 1.0, 41)
    h = 1e-5
    rng = np.random.default_rng(5)
    q0 = well_conditioned(m, rng, 1, frac=0.5)[0][0]
    c = rng.uniform(-0.3, 0.3, size=(2, m.n))

    def path(tt):
        tt = np.asarray(tt)[:, None]
        return (q0 + c[0] * np.sin(2 * tt) + c[1] * tt ** 2,
                c[0] * 2 * np.cos(2 * tt) + c[1] * 2 * tt,
                -c[0] * 4 * np.sin(2 * tt) + c[1] * 2)

    def twist(tt):
        q, qd, _ = path(tt)
        _, J = fk_jacobian(q, X_tool=m.X_tool, **m.dh_args())
        return np.einsum("nij,nj->ni", J, qd)

    q, qd, qdd = path(t)
    _, J, F = fk_jacobian(q, X_tool=m.X_tool, return_frames=True, **m.dh_args())
    V = twist(t)
    A = (twist(t + h) - twist(t - h)) / (2 * h)
    for impl in (compiled(m, q), R.resolved_rates):
        w, qd_r, res, qdd_r = impl(J, F, V, A, np.zeros(len(t), bool), 0.0, 0.01,
                                   m.X_tool, m.is_revolute, m.modified)
        if m.n > 6:     # the least-norm rates, not the path's own: J qd_r = V
            np.testing.assert_allclose(np.einsum("nij,nj->ni", J, qd_r), V, atol=1e-9)
            continue
        np.testing.assert_allclose(qd_r, qd, rtol=1e-8, atol=1e-9)
        np.testing.assert_allclose(qdd_r, qdd, rtol=1e-5, atol=1e-5)


@pytest.mark.parametrize("name", list(MODELS))
@pytest.mark.parametrize("N", [0, 1, 7, 300])
def test_compiled_equals_numpy(native_on, name, N):
    """The compiled kernel against its numpy twin: damping chosen per sample by reach and
    by the manipulability threshold (some samples on each side), with accelerations."""
    m = model(name)
    rng = np.random.default_rng(11)
    q = rng.uniform(-2.0, 2.0, size=(N, m.n))
    _, J, F = fk_jacobian(q, X_tool=m.X_tool, return_frames=True, **m.dh_args())
    V, A = rng.normal(size=(N, 6)), rng.normal(size=(N, 6))
    unreach = rng.random(N) < 0.2
    # a threshold between two samples' values (one at it exactly could go either way by
    # rounding: damped in one implementation, not in the other)
    ws = np.sort(manipulability(J))
    w_min = float(ws[len(ws) // 2 - 1:len(ws) // 2 + 1].mean()) if N > 1 else 0.0
    a = R.path_rates(q, V, A, unreach, w_min, 0.02, X_tool=m.X_tool, **m.dh_args())
    b = R.resolved_rates(J, F, V, A, unreach, w_min, 0.02, m.X_tool, m.is_revolute,
                         m.modified)
    np.testing.assert_allclose(a[0], b[0], rtol=1e-9, atol=1e-8)    # sqrt of a det
    for x, y in zip(a[1:], b[1:]):
        assert x.shape == y.shape
        # the systems' conditioning (random configurations, some near singular) scales
        # the rounding: compare relative to the size of the values
        np.testing.assert_allclose(x, y, rtol=1e-9, atol=1e-9 * (1 + np.abs(y).max(initial=0)))


def test_exactly_singular_samples_take_the_pseudo_inverse(native_on):
    """An arm whose first two joints share one axis (a = d = alpha = 0 between them): its
    Jacobian has two equal columns at every configuration and, undamped (w_min 0), the
    normal equations an exactly zero pivot. The compiled path flags those samples and
    gives the pseudo-inverse's rates there, pinv(J) V (the least-norm ones: equal rates
    of the two joints)."""
    m = make_arm(a=[0, 0.4, 0.35, 0, 0], alpha=[0, np.pi / 2, 0, np.pi / 2, 0],
                 d=[0, 0.1, 0, 0.3, 0.1], name="two joints on one axis")
    rng = np.random.default_rng(2)
    q = rng.uniform(-2, 2, size=(20, 5))
    _, J, F = fk_jacobian(q, X_tool=m.X_tool, return_frames=True, **m.dh_args())
    np.testing.assert_array_equal(J[:, :, 0], J[:, :, 1])
    V, A = rng.normal(size=(20, 6)), rng.normal(size=(20, 6))
    w, qd, res, qdd = R.path_rates(q, V, A, np.zeros(20, bool), 0.0, 0.01, X_tool=m.X_tool,
                                   **m.dh_args())
    assert np.all(w == 0.0)
    ref = np.einsum("nij,nj->ni", np.linalg.pinv(J, rcond=1e-10), V)
    np.testing.assert_allclose(qd, ref, atol=1e-9)
    np.testing.assert_allclose(qd[:, 0], qd[:, 1], atol=1e-9)
    np.testing.assert_allclose(res, np.linalg.norm(np.einsum("nij,nj->ni", J, qd) - V,
                                                   axis=1), atol=1e-9)
    assert np.all(np.isfinite(qdd))


@pytest.mark.parametrize("name", list(MODELS))
def test_twist_manipulability(native_on, monkeypatch, name):
    m = model(name)
    rng = np.random.default_rng(4)
    q = rng.uniform(-2, 2, size=(50, m.n))
    qd = rng.normal(size=(50, m.n))
    _, J = fk_jacobian(q, X_tool=m.X_tool, **m.dh_args())
    V, w = R.twist_manipulability(J, qd)
    np.testing.assert_allclose(V, np.einsum("nij,nj->ni", J, qd), rtol=1e-13, atol=1e-14)
    np.testing.assert_allclose(w, manipulability(J), rtol=1e-9, atol=1e-8)
    monkeypatch.setenv(_native.ENV_SWITCH, "0")
    V0, w0 = R.twist_manipulability(J, qd)
    np.testing.assert_array_equal(V0, np.einsum("nij,nj->ni", J, qd))


def test_joint_rates_damping_per_sample():
    """joint_rates (the planner's old name too): a square Jacobian undamped is solved
    directly, damped samples by the normal equations, each sample by its own damping."""
    from coopsim.planning.planner import joint_rates as from_planner
    assert from_planner is R.joint_rates
    m = load_model("ur5e")
    rng = np.random.default_rng(8)
    q, J, _ = well_conditioned(m, rng, 10)
    V = rng.normal(size=(10, 6))
    lam = np.where(np.arange(10) < 5, 0.0, 0.1)
    qd = R.joint_rates(J, V, damping=lam)
    np.testing.assert_allclose(qd[:5], np.linalg.solve(J[:5], V[:5, :, None])[..., 0],
                               rtol=1e-10)
    one = R.joint_rates(J[5:6], V[5:6], damping=0.1)
    np.testing.assert_allclose(qd[5], one[0], rtol=1e-12)


@pytest.mark.parametrize("n_joints", [5, 6, 7])
def test_chain_path_rates_compiled_equals_numpy_and_least_squares(tmp_path, native_on,
                                                                  n_joints):
    """A general chain (a random URDF arm, any joint placement and axis): the compiled
    coopsim_chain_fk_rates against the numpy twin, and its rates against lstsq."""
    from coopsim.fileio.urdf import load_urdf
    from urdf_helpers import random_q, random_urdf
    for seed in range(100):         # the first random arm that is not singular throughout
        rng = np.random.default_rng(1000 * n_joints + seed)
        text, _, _ = random_urdf(rng, n_joints)
        p = tmp_path / f"arm{seed}.urdf"
        p.write_text(text)
        m = load_urdf(p)
        q = random_q(m, rng, 200)
        _, J, F = fk_jacobian(q, X_tool=m.X_tool, return_frames=True, **m.dh_args())
        if manipulability(J).max() > 1e-3:
            break
    assert m.joint_T is not None and manipulability(J).max() > 1e-3
    keep = manipulability(J) > 0.2 * manipulability(J).max()
    q, J, F = q[keep], J[keep], F[keep]
    N = len(q)
    V, A = rng.normal(size=(N, 6)), rng.normal(size=(N, 6))
    unreach = np.arange(N) % 4 == 0
    a = R.path_rates(q, V, A, unreach, 0.0, 0.05, X_tool=m.X_tool, **m.dh_args())
    b = R.resolved_rates(J, F, V, A, unreach, 0.0, 0.05, m.X_tool, m.is_revolute)
    for x, y in zip(a, b):
        np.testing.assert_allclose(x, y, rtol=1e-9, atol=1e-9 * (1 + np.abs(y).max()))
    for k in range(N):
        lam = 0.05 if unreach[k] else 0.0
        if m.n > 6 and lam == 0.0:
            ref = np.linalg.pinv(J[k]) @ V[k]
        else:
            ref = np.linalg.lstsq(np.vstack([J[k], lam * np.eye(m.n)]),
                                  np.r_[V[k], np.zeros(m.n)], rcond=None)[0]
        np.testing.assert_allclose(a[1][k], ref, rtol=1e-8, atol=1e-9)


def _chain_model(tmp_path, n_joints=6):
    from coopsim.fileio.urdf import load_urdf
    from urdf_helpers import random_urdf
    text, _, _ = random_urdf(np.random.default_rng(77), n_joints)
    p = tmp_path / "arm.urdf"
    p.write_text(text)
    return load_urdf(p)


@pytest.mark.parametrize("N", [37, 150])
@pytest.mark.parametrize("name", list(MODELS) + ["chain"])
@pytest.mark.parametrize("switch", ["1", "0"])
def test_joint_motion_and_tool_poses_into(native_on, monkeypatch, tmp_path, name, switch, N):
    """joint_motion_into / tool_poses_into write what fk_jacobian + twist_manipulability
    and fk return (the same bits, with either kernel setting: compiled, one fused kernel
    against the two, in one tile of samples and across tiles, a sample of NaN joint
    values included) into the given arrays, also into non-contiguous ones (then through
    the returned arrays); and the twists are J qd and match a central difference of the
    tool poses."""
    from coopsim.robots.kinematics import fk
    from coopsim.spatial import axis_angle_from_matrices
    monkeypatch.setenv(_native.ENV_SWITCH, switch)
    m = _chain_model(tmp_path) if name == "chain" else model(name)
    rng = np.random.default_rng(11)
    q = rng.uniform(-2, 2, size=(N, m.n))
    qd = rng.normal(size=(N, m.n))
    q[N // 2, 1] = np.nan          # its pose and twist NaN (in both: the same)
    X_ref, J = fk_jacobian(q, X_tool=m.X_tool, **m.dh_args())
    V_ref, w_ref = R.twist_manipulability(J, qd)
    X, V, w = np.full((N, 4, 4), np.nan), np.full((N, 6), np.nan), np.full(N, np.nan)
    R.joint_motion_into(q, qd, X, V, w, X_tool=m.X_tool, **m.dh_args())
    np.testing.assert_array_equal(X, X_ref)
    np.testing.assert_array_equal(V, V_ref)
    np.testing.assert_array_equal(w, w_ref)
    assert np.isnan(X[N // 2]).any() and np.isnan(V[N // 2]).any()
    q[N // 2, 1] = 0.5
    X_ref, J = fk_jacobian(q, X_tool=m.X_tool, **m.dh_args())
    V_ref, w_ref = R.twist_manipulability(J, qd)
    R.joint_motion_into(q, qd, X, V, w, X_tool=m.X_tool, **m.dh_args())
    np.testing.assert_array_equal(X, X_ref)
    np.testing.assert_array_equal(V, V_ref)
    np.testing.assert_array_equal(w, w_ref)
    # strided outputs (every other sample of bigger arrays): the fallback, same values
    X2, V2, w2 = np.zeros((2 * N, 4, 4)), np.zeros((2 * N, 6)), np.zeros(2 * N)
    R.joint_motion_into(q, qd, X2[::2], V2[::2], w2[::2], X_tool=m.X_tool, **m.dh_args())
    np.testing.assert_array_equal(X2[::2], X_ref)
    np.testing.assert_array_equal(V2[::2], V_ref)
    assert not X2[1::2].any() and not V2[1::2].any() and not w2[1::2].any()
    P = np.full((N, 4, 4), np.nan)
    R.tool_poses_into(q, P, X_tool=m.X_tool, **m.dh_args())
    np.testing.assert_array_equal(P, fk(q, X_tool=m.X_tool, **m.dh_args()))
    np.testing.assert_allclose(P, X_ref, rtol=0, atol=1e-13)
    P2 = np.zeros((2 * N, 4, 4))
    R.tool_poses_into(q, P2[::2], X_tool=m.X_tool, **m.dh_args())
    np.testing.assert_array_equal(P2[::2], P)
    # independent: the tool's motion over +-h along qd
    h = 1e-6
    Xp = fk(q + h * qd, X_tool=m.X_tool, **m.dh_args())
    Xm = fk(q - h * qd, X_tool=m.X_tool, **m.dh_args())
    v = (Xp[:, :3, 3] - Xm[:, :3, 3]) / (2 * h)
    om = axis_angle_from_matrices(Xp[:, :3, :3] @ np.swapaxes(Xm[:, :3, :3], 1, 2),
                                  continuous=False) / (2 * h)
    np.testing.assert_allclose(V[:, :3], v, atol=1e-6 * (1 + np.abs(v).max()))
    np.testing.assert_allclose(V[:, 3:], om, atol=1e-6 * (1 + np.abs(om).max()))


def _random_path(m, seed, N):
    """path_rates' first arguments for N random samples of arm m: q, V, A, no sample
    out of reach, w_min 1e-4, damping 1e-3 (``seed`` a seed or a generator)."""
    rng = np.random.default_rng(seed)
    q = rng.uniform(-2, 2, size=(N, m.n))
    V, A = rng.normal(size=(N, 6)), rng.normal(size=(N, 6))
    return q, V, A, np.zeros(N, bool), 1e-4, 1e-3


@pytest.mark.parametrize("name", ["rhino_xr3", "puma560", "chain"])
@pytest.mark.parametrize("tool", [False, True])
@pytest.mark.parametrize("switch", ["1", "0"])
def test_path_rates_gives_the_tool_poses_of_fk(native_on, monkeypatch, tmp_path, name, tool,
                                               switch):
    """path_rates(X_out=): the tool poses of q, equal bit for bit to fk's (the compiled
    kernel takes them from its own chain walk: in one tile and across tiles, with the
    model's tool and with a turned and shifted one), into a given array or a strided one;
    the rates are those of the call without it."""
    import dataclasses
    from coopsim.robots.kinematics import fk
    from coopsim.spatial import matrices_from_axis_angle, transforms_from
    monkeypatch.setenv(_native.ENV_SWITCH, switch)
    m = _chain_model(tmp_path) if name == "chain" else model(name)
    if tool:
        m = dataclasses.replace(m, X_tool=transforms_from(
            matrices_from_axis_angle(np.array([[0.3, -0.2, 0.5]]))[0],
            np.array([0.01, -0.02, 0.13])))
    N = 150
    args = _random_path(m, 5, N)
    q = args[0]
    ref = fk(q, X_tool=m.X_tool, **m.dh_args())
    X = np.full((N, 4, 4), np.nan)
    got = R.path_rates(*args, X_tool=m.X_tool, **m.dh_args(), X_out=X)
    want = R.path_rates(*args, X_tool=m.X_tool, **m.dh_args())
    np.testing.assert_array_equal(X, ref)
    for g, w in zip(got, want):
        np.testing.assert_array_equal(g, w)
    X2 = np.zeros((2 * N, 4, 4))
    R.path_rates(*args, X_tool=m.X_tool, **m.dh_args(), X_out=X2[::2])
    np.testing.assert_array_equal(X2[::2], ref)
    assert not X2[1::2].any()


@pytest.mark.parametrize("switch", ["1", "0"])
@pytest.mark.parametrize("singular", [False, True])
def test_path_rates_into_given_arrays(native_on, monkeypatch, switch, singular):
    """path_rates(out=...) writes into the given arrays (slices of bigger ones, strided
    ones through a copy) exactly what it returns without them, exactly singular samples
    (the pseudo-inverse's rates) included; the returned arrays are the given ones."""
    monkeypatch.setenv(_native.ENV_SWITCH, switch)
    m = make_arm(a=[0, 0.4, 0.35, 0, 0], alpha=[0, np.pi / 2, 0, np.pi / 2, 0],
                 d=[0, 0.1, 0, 0.3, 0.1], name="two joints on one axis") if singular \
        else model("rhino_xr3")
    rng = np.random.default_rng(5)
    N = 40
    q = rng.uniform(-2, 2, size=(N, m.n))
    V, A = rng.normal(size=(N, 6)), rng.normal(size=(N, 6))
    unreach = np.arange(N) % 5 == 0
    want = R.path_rates(q, V, A, unreach, 1e-3, 0.01, X_tool=m.X_tool, **m.dh_args())
    big = [np.full(N + 3, np.nan), np.full((N + 3, m.n), np.nan), np.full(N + 3, np.nan),
           np.full((N + 3, m.n), np.nan)]
    out = tuple(b[2:N + 2] for b in big)
    got = R.path_rates(q, V, A, unreach, 1e-3, 0.01, X_tool=m.X_tool, **m.dh_args(), out=out)
    assert all(g is o for g, o in zip(got, out))
    for g, w in zip(got, want):
        np.testing.assert_array_equal(g, w)
    assert all(np.isnan(b[:2]).all() and np.isnan(b[N + 2:]).all() for b in big)
    strided = (np.zeros(2 * N)[::2], np.zeros((N, 2 * m.n))[:, ::2], np.zeros(N), None)
    got = R.path_rates(q, V, None, unreach, 1e-3, 0.01, X_tool=m.X_tool, **m.dh_args(),
                       out=strided)
    for g, w in zip(got[:3], want[:3]):
        np.testing.assert_array_equal(g, w)
    assert got[3] is None


@pytest.mark.parametrize("name", ["rhino_xr3", "puma560", "chain"])
@pytest.mark.parametrize("switch", ["1", "0"])
def test_path_rates_gives_the_pose_errors(native_on, monkeypatch, tmp_path, name, switch):
    """path_rates(errors=(X_target, pos, rot)): the errors of its tool poses against the
    targets, equal bit for bit to spatial.pose_errors_into of those poses (the compiled
    pass computes them tile by tile: 150 samples are three tiles, a wrong tile offset
    puts a sample's error at another's place); into given arrays, slices and strided
    ones (through the pass after it); the rates and poses those of the call without it;
    errors without X_out refused."""
    from coopsim.spatial import pose_errors_into
    monkeypatch.setenv(_native.ENV_SWITCH, switch)
    m = _chain_model(tmp_path) if name == "chain" else model(name)
    rng = np.random.default_rng(11)
    N = 150
    args = _random_path(m, rng, N)
    q, V, A, un = args[:4]
    X_ref = np.empty((N, 4, 4))
    want = R.path_rates(*args, X_tool=m.X_tool, **m.dh_args(), X_out=X_ref)
    # targets near the poses, each sample's own error
    dq = rng.normal(scale=0.05, size=(N, m.n))
    X_tgt = np.empty((N, 4, 4))
    R.path_rates(q + dq, V, A, un, 1e-4, 1e-3, X_tool=m.X_tool, **m.dh_args(), X_out=X_tgt)
    pos_ref, rot_ref = np.empty(N), np.empty(N)
    pose_errors_into(X_ref, X_tgt, pos_ref, rot_ref)
    assert np.ptp(pos_ref) > 0 and np.ptp(rot_ref) > 0       # samples differ
    big_p, big_r = np.full(N + 2, np.nan), np.full(N + 2, np.nan)
    for pos, rot in ((np.full(N, np.nan), np.full(N, np.nan)), (big_p[1:-1], big_r[1:-1]),
                     (np.zeros(2 * N)[::2], np.zeros(2 * N)[1::2])):
        X = np.full((N, 4, 4), np.nan)
        got = R.path_rates(*args, X_tool=m.X_tool, **m.dh_args(), X_out=X,
                           errors=(X_tgt, pos, rot))
        np.testing.assert_array_equal(X, X_ref)
        np.testing.assert_array_equal(pos, pos_ref)
        np.testing.assert_array_equal(rot, rot_ref)
        for g, w in zip(got, want):
            np.testing.assert_array_equal(g, w)
    assert np.isnan(big_p[[0, -1]]).all() and np.isnan(big_r[[0, -1]]).all()
    # poses into a strided array, results into arrays the kernel cannot write: the
    # errors after the pass, the same values
    X2 = np.zeros((2 * N, 4, 4))
    out = (np.zeros(2 * N)[::2], np.zeros((N, 2 * m.n))[:, ::2], np.zeros(N),
           np.zeros((N, m.n)))
    for kw in ({"X_out": X2[::2]}, {"X_out": np.empty((N, 4, 4)), "out": out}):
        pos, rot = np.full(N, np.nan), np.full(N, np.nan)
        R.path_rates(*args, X_tool=m.X_tool, **m.dh_args(), errors=(X_tgt, pos, rot), **kw)
        np.testing.assert_array_equal(kw["X_out"], X_ref)
        np.testing.assert_array_equal(pos, pos_ref)
        np.testing.assert_array_equal(rot, rot_ref)
    with pytest.raises(ValueError, match="X_out"):
        R.path_rates(*args, X_tool=m.X_tool, **m.dh_args(), errors=(X_tgt, pos, rot))


@pytest.mark.parametrize("switch", ["1", "0"])
def test_path_rates_pose_errors_with_exactly_singular_samples(native_on, monkeypatch, switch):
    """An arm with two joints on one axis (every undamped system exactly singular: the
    pseudo-inverse's rates after the compiled pass): its pose errors are still those of
    its tool poses."""
    from coopsim.spatial import pose_errors_into
    monkeypatch.setenv(_native.ENV_SWITCH, switch)
    m = make_arm(a=[0, 0.4, 0.35, 0, 0], alpha=[0, np.pi / 2, 0, np.pi / 2, 0],
                 d=[0, 0.1, 0, 0.3, 0.1], name="two joints on one axis")
    rng = np.random.default_rng(3)
    N = 90
    q = rng.uniform(-2, 2, size=(N, m.n))
    V, A = rng.normal(size=(N, 6)), rng.normal(size=(N, 6))
    X_tgt = np.empty((N, 4, 4))
    R.path_rates(q + 0.1, V, A, np.zeros(N, bool), 0.0, 0.0, X_tool=m.X_tool, **m.dh_args(),
                 X_out=X_tgt)
    X, pos, rot = np.empty((N, 4, 4)), np.full(N, np.nan), np.full(N, np.nan)
    R.path_rates(q, V, A, np.zeros(N, bool), 0.0, 0.0, X_tool=m.X_tool, **m.dh_args(),
                 X_out=X, errors=(X_tgt, pos, rot))
    pr, rr = np.empty(N), np.empty(N)
    pose_errors_into(X, X_tgt, pr, rr)
    np.testing.assert_array_equal(pos, pr)
    np.testing.assert_array_equal(rot, rr)
    assert (pos > 0).all()
