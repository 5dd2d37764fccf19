"""The compiled FK / joint frames / FK + Jacobian kernels (``_native/fk.c``) against the
numpy kernels, against a one-configuration 4 x 4 matrix-product DH chain written here,
and the Jacobian against finite differences of the compiled FK."""

import os

import numpy as np
import pytest

from coopsim import _native
from coopsim.robots import kinematics as K
from coopsim.robots import load_model
from robots_helpers import rot_x, rot_z, tx, tz

#: batch sizes around the kernel's tiles (8 samples) and blocks (a power of two <= 256)
SIZES = (0, 1, 2, 7, 8, 9, 15, 17, 63, 64, 65, 127, 128, 129, 255, 256, 257, 1000)
TWISTS = (0.0, np.pi / 2, -np.pi / 2, np.pi, np.pi / 2 + 1e-16, -np.pi / 2 - 3e-16)


@pytest.fixture(autouse=True)
def need_native(monkeypatch):
    """Compiled kernels switched on (whatever the environment says), or skip."""
    if not _native.available():
        if os.environ.get("CI"):
            pytest.fail("compiled kernels missing under CI: " + _native.status())
        pytest.skip(_native.status())
    monkeypatch.setenv(_native.ENV_SWITCH, "1")


@pytest.fixture
def used(monkeypatch):
    """Names of the compiled kernels actually called (a fallback to numpy shows here)."""
    names = []
    real = K._native_kernel

    def spy(name):
        fn = real(name)
        if fn is None:
            return None

        def call(*args):
            names.append(name)
            return fn(*args)
        return call

    monkeypatch.setattr(K, "_native_kernel", spy)
    return names


def run_both(monkeypatch, fn, *args, **kw):
    monkeypatch.setenv(_native.ENV_SWITCH, "1")
    nat = fn(*args, **kw)
    monkeypatch.setenv(_native.ENV_SWITCH, "0")
    ref = fn(*args, **kw)
    monkeypatch.setenv(_native.ENV_SWITCH, "1")
    return nat, ref


# --- the reference: one configuration, textbook 4 x 4 products ------------------------

def ref_frames(q, arm):
    """Frames 0..n of one configuration ``q`` (n,) by matrix products."""
    X = np.array(arm["X_base"], dtype=float)
    out = [X]
    for i in range(len(q)):
        rev = arm["is_revolute"][i]
        th = arm["theta"][i] + (q[i] if rev else 0.0)
        di = arm["d"][i] + (0.0 if rev else q[i])
        if arm["modified"]:
            A = rot_x(arm["alpha"][i]) @ tx(arm["a"][i]) @ rot_z(th) @ tz(di)
        else:
            A = rot_z(th) @ tz(di) @ tx(arm["a"][i]) @ rot_x(arm["alpha"][i])
        X = X @ A
        out.append(X)
    return np.array(out)


def ref_jacobian(q, arm, X_tool):
    """[v; omega] columns from the reference frames: z x (p - o) / z, and z / 0."""
    F = ref_frames(q, arm)
    n = len(q)
    p = (F[n] @ X_tool)[:3, 3]
    J = np.zeros((6, n))
    for i in range(n):
        f = F[i + 1] if arm["modified"] else F[i]
        z, o = f[:3, 2], f[:3, 3]
        if arm["is_revolute"][i]:
            J[:3, i], J[3:, i] = np.cross(z, p - o), z
        else:
            J[:3, i] = z
    return J


# --- random arms ---------------------------------------------------------------------

def rigid(rng):
    """A random rigid transform."""
    w = rng.normal(size=3)
    ang = rng.uniform(0, np.pi)
    k = w / np.linalg.norm(w)
    Kx = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    T = np.eye(4)
    T[:3, :3] = np.eye(3) + np.sin(ang) * Kx + (1 - np.cos(ang)) * Kx @ Kx
    T[:3, 3] = rng.uniform(-0.5, 0.5, 3)
    return T


def random_arm(rng, n, modified, prismatic=True, trivial_ends=False):
    """DH arrays of a random arm: twists from TWISTS or arbitrary, zero and nonzero a, d,
    theta offsets, some prismatic joints, a random base and tool."""
    pick = rng.integers(0, len(TWISTS) + 1, n)
    alpha = np.array([TWISTS[j] if j < len(TWISTS) else rng.uniform(-3, 3) for j in pick])
    a = np.where(rng.random(n) < 0.4, 0.0, rng.uniform(-0.6, 0.6, n))
    d = np.where(rng.random(n) < 0.4, 0.0, rng.uniform(-0.6, 0.6, n))
    theta = np.where(rng.random(n) < 0.5, 0.0, rng.uniform(-np.pi, np.pi, n))
    rev = rng.random(n) >= (0.3 if prismatic else 0.0)
    arm = dict(a=a, alpha=alpha, d=d, theta=theta, is_revolute=rev,
               X_base=np.eye(4) if trivial_ends else rigid(rng), modified=modified)
    X_tool = np.eye(4) if trivial_ends else rigid(rng)
    return arm, X_tool


def random_q(rng, arm, N):
    rev = arm["is_revolute"]
    return np.where(rev, rng.uniform(-np.pi, np.pi, (N, len(rev))),
                    rng.uniform(-0.5, 0.5, (N, len(rev))))


ARMS = [(n, modified, seed) for n in range(1, 8) for modified in (False, True)
        for seed in (0, 1)]


@pytest.mark.parametrize("n, modified, seed", ARMS)
def test_fk_random_arms_against_numpy_and_products(monkeypatch, used, n, modified, seed):
    rng = np.random.default_rng(100 * n + 10 * modified + seed)
    arm, X_tool = random_arm(rng, n, modified)
    q = random_q(rng, arm, 300)
    nat, ref = run_both(monkeypatch, K.fk, q, X_tool=X_tool, **arm)
    assert "coopsim_fk" in used
    assert nat.shape == (300, 4, 4)
    np.testing.assert_allclose(nat, ref, rtol=0, atol=1e-14)
    for k in range(0, 300, 37):
        np.testing.assert_allclose(nat[k], ref_frames(q[k], arm)[-1] @ X_tool, rtol=0,
                                   atol=1e-13)
    np.testing.assert_array_equal(nat[:, 3], np.broadcast_to([0, 0, 0, 1.0], (300, 4)))


@pytest.mark.parametrize("n, modified, seed", ARMS)
def test_frames_random_arms_against_numpy_and_products(monkeypatch, used, n, modified, seed):
    rng = np.random.default_rng(200 * n + 10 * modified + seed)
    arm, _ = random_arm(rng, n, modified)
    q = random_q(rng, arm, 150)
    nat, ref = run_both(monkeypatch, K.fk_frames, q, **arm)
    assert "coopsim_fk_frames" in used
    assert nat.shape == (150, n + 1, 4, 4)
    np.testing.assert_allclose(nat, ref, rtol=0, atol=1e-14)
    for k in range(0, 150, 29):
        np.testing.assert_allclose(nat[k], ref_frames(q[k], arm), rtol=0, atol=1e-13)


@pytest.mark.parametrize("n, modified, seed", ARMS)
def test_fk_jacobian_random_arms_against_numpy_and_products(monkeypatch, used, n, modified,
                                                            seed):
    rng = np.random.default_rng(300 * n + 10 * modified + seed)
    arm, X_tool = random_arm(rng, n, modified)
    q = random_q(rng, arm, 150)
    (X, J, F), (Xr, Jr, Fr) = run_both(monkeypatch, K.fk_jacobian, q, X_tool=X_tool,
                                       return_frames=True, **arm)
    assert "coopsim_fk_jacobian" in used
    assert X.shape == (150, 4, 4) and J.shape == (150, 6, n) and F.shape == (150, n + 1, 4, 4)
    np.testing.assert_allclose(X, Xr, rtol=0, atol=1e-14)
    np.testing.assert_allclose(J, Jr, rtol=0, atol=1e-14)
    np.testing.assert_allclose(F, Fr, rtol=0, atol=1e-14)
    for k in range(0, 150, 29):
        np.testing.assert_allclose(X[k], ref_frames(q[k], arm)[-1] @ X_tool, rtol=0,
                                   atol=1e-13)
        np.testing.assert_allclose(J[k], ref_jacobian(q[k], arm, X_tool), rtol=0, atol=1e-13)
    # without frames: the same X and J
    X2, J2 = K.fk_jacobian(q, X_tool=X_tool, **arm)
    np.testing.assert_array_equal(X2, X)
    np.testing.assert_array_equal(J2, J)
    # the frames are fk_frames' frames, and the jacobian wrapper's columns
    np.testing.assert_array_equal(K.fk_frames(q, **arm), F)
    np.testing.assert_array_equal(K.jacobian(q, X_tool=X_tool, **arm), J)


@pytest.mark.parametrize("N", SIZES)
@pytest.mark.parametrize("modified", [False, True])
def test_batch_sizes(monkeypatch, used, N, modified):
    rng = np.random.default_rng(N + 7 * modified)
    arm, X_tool = random_arm(rng, 6, modified)
    q = random_q(rng, arm, N)
    for fn, kw in ((K.fk, dict(X_tool=X_tool)), (K.fk_frames, {}),
                   (K.fk_jacobian, dict(X_tool=X_tool, return_frames=True))):
        nat, ref = run_both(monkeypatch, fn, q, **kw, **arm)
        nat, ref = (nat, ref) if isinstance(nat, tuple) else ((nat,), (ref,))
        for a, b in zip(nat, ref):
            assert a.shape == b.shape and a.shape[0] == N
            np.testing.assert_allclose(a, b, rtol=0, atol=1e-14)
    assert set(used) == {"coopsim_fk", "coopsim_fk_frames", "coopsim_fk_jacobian"}


def test_a_sample_does_not_depend_on_its_place_in_the_batch():
    """Every sample goes through the same vector cos/sin: alone or anywhere in a block
    (full or partial), a configuration gives bit-identical results."""
    rng = np.random.default_rng(5)
    arm, X_tool = random_arm(rng, 6, False)
    q = random_q(rng, arm, 261)
    X, J, F = K.fk_jacobian(q, X_tool=X_tool, return_frames=True, **arm)
    Xf = K.fk(q, X_tool=X_tool, **arm)
    for k in (0, 1, 7, 63, 64, 65, 130, 255, 256, 260):
        Xk, Jk, Fk = K.fk_jacobian(q[k], X_tool=X_tool, return_frames=True, **arm)
        np.testing.assert_array_equal(Xk[0], X[k])
        np.testing.assert_array_equal(Jk[0], J[k])
        np.testing.assert_array_equal(Fk[0], F[k])
        np.testing.assert_array_equal(K.fk(q[k], X_tool=X_tool, **arm)[0], Xf[k])
        np.testing.assert_array_equal(K.fk(q[k:], X_tool=X_tool, **arm)[0], Xf[k])


def test_large_batch(monkeypatch):
    rng = np.random.default_rng(11)
    arm, X_tool = random_arm(rng, 7, False)
    q = random_q(rng, arm, 40_001)
    (X, J), (Xr, Jr) = run_both(monkeypatch, K.fk_jacobian, q, X_tool=X_tool, **arm)
    np.testing.assert_allclose(X, Xr, rtol=0, atol=1e-14)
    np.testing.assert_allclose(J, Jr, rtol=0, atol=1e-14)
    nat, ref = run_both(monkeypatch, K.fk, q, X_tool=X_tool, **arm)
    np.testing.assert_allclose(nat, ref, rtol=0, atol=1e-14)


@pytest.mark.parametrize("name", ["rhino_xr3", "puma560"])
def test_shipped_models(monkeypatch, used, name):
    m = load_model(name)
    q = np.random.default_rng(3).uniform(m.q_min, m.q_max, (5000, m.n))
    nat, ref = run_both(monkeypatch, K.forward_kinematics, m, q)
    np.testing.assert_allclose(nat, ref, rtol=0, atol=2e-15)
    nat, ref = run_both(monkeypatch, K.geometric_jacobian, m, q)
    np.testing.assert_allclose(nat, ref, rtol=0, atol=2e-15)
    nat, ref = run_both(monkeypatch, K.joint_frames, m, q)
    np.testing.assert_allclose(nat, ref, rtol=0, atol=2e-15)
    assert set(used) == {"coopsim_fk", "coopsim_fk_frames", "coopsim_fk_jacobian"}


def test_tools_and_bases(monkeypatch, used):
    """X_tool None, identity, a pure translation, a pure rotation; identity base."""
    rng = np.random.default_rng(21)
    arm, T = random_arm(rng, 5, False, trivial_ends=True)
    q = random_q(rng, arm, 100)
    trans = np.eye(4)
    trans[:3, 3] = (0.1, -0.2, 0.3)
    rot = np.eye(4)
    rot[:3, :3] = T[:3, :3] if not np.allclose(T, np.eye(4)) else rigid(rng)[:3, :3]
    for tool in (None, np.eye(4), trans, rot, rigid(rng)):
        for fn in (K.fk, K.fk_jacobian):
            nat, ref = run_both(monkeypatch, fn, q, X_tool=tool, **arm)
            nat, ref = (nat, ref) if isinstance(nat, tuple) else ((nat,), (ref,))
            for a, b in zip(nat, ref):
                np.testing.assert_allclose(a, b, rtol=0, atol=1e-14)
        want = ref_frames(q[3], arm)[-1] @ (np.eye(4) if tool is None else tool)
        np.testing.assert_allclose(K.fk(q[3], X_tool=tool, **arm)[0], want, atol=1e-13)
    assert "coopsim_fk" in used and "coopsim_fk_jacobian" in used


def test_inputs_converted(monkeypatch, used):
    """Lists, integer joint values, a single configuration and non-contiguous q."""
    rng = np.random.default_rng(31)
    arm, X_tool = random_arm(rng, 4, True)
    q = random_q(rng, arm, 50)
    base = K.fk(q, X_tool=X_tool, **arm)
    qF = np.asfortranarray(q)
    np.testing.assert_array_equal(K.fk(qF, X_tool=X_tool, **arm), base)
    wide = np.zeros((50, 8))
    wide[:, ::2] = q
    np.testing.assert_array_equal(K.fk(wide[:, ::2], X_tool=X_tool, **arm), base)
    listed = {k: (v.tolist() if isinstance(v, np.ndarray) else v) for k, v in arm.items()}
    np.testing.assert_array_equal(K.fk(q.tolist(), X_tool=X_tool.tolist(), **listed), base)
    np.testing.assert_array_equal(K.fk(q[4], X_tool=X_tool, **arm)[0], base[4])
    qi = np.array([[1, 0, -1, 2]])
    nat, ref = run_both(monkeypatch, K.fk_jacobian, qi, X_tool=X_tool, **arm)
    np.testing.assert_allclose(nat[1], ref[1], rtol=0, atol=1e-14)
    assert used.count("coopsim_fk") >= 4


def test_long_chains_fall_back_to_numpy(monkeypatch, used):
    """More joints than the compiled kernels take: the numpy kernels run (and are right)."""
    n = K.NATIVE_MAX_JOINTS + 1
    rng = np.random.default_rng(41)
    arm, X_tool = random_arm(rng, n, False)
    arm["a"] = arm["a"] / 10
    arm["d"] = arm["d"] / 10
    q = random_q(rng, arm, 3)
    X = K.fk(q, X_tool=X_tool, **arm)
    X2, J = K.fk_jacobian(q, X_tool=X_tool, **arm)
    assert used == []
    np.testing.assert_allclose(X[1], ref_frames(q[1], arm)[-1] @ X_tool, atol=1e-12)
    np.testing.assert_allclose(J[1], ref_jacobian(q[1], arm, X_tool), atol=1e-12)
    # the longest chain the compiled kernels take
    arm32 = {k: (v[:-1] if isinstance(v, np.ndarray) and v.ndim == 1 else v)
             for k, v in arm.items()}
    nat, ref = run_both(monkeypatch, K.fk_jacobian, q[:, :-1], X_tool=X_tool, **arm32)
    assert used == ["coopsim_fk_jacobian"]
    np.testing.assert_allclose(nat[0], ref[0], rtol=0, atol=1e-14)
    np.testing.assert_allclose(nat[1], ref[1], rtol=0, atol=1e-14)


@pytest.mark.filterwarnings("ignore:invalid value:RuntimeWarning")
@pytest.mark.parametrize("modified", [False, True])
def test_nan_propagates_like_numpy(monkeypatch, modified):
    """A NaN joint value makes the same entries NaN as in the numpy kernels (with exact
    zeros for d, a and the twists, some entries stay finite)."""
    rng = np.random.default_rng(51 + modified)
    arm, X_tool = random_arm(rng, 6, modified)
    arm["a"][[1, 4]] = 0.0
    arm["d"][[0, 2, 5]] = 0.0
    q = random_q(rng, arm, 70)
    for k in range(6):
        q[10 * k + 1, k] = np.nan                    # one joint NaN
    q[65, :] = np.nan                                # all NaN
    for fn, kw in ((K.fk, dict(X_tool=X_tool)), (K.fk, dict(X_tool=None)),
                   (K.fk_frames, {}),
                   (K.fk_jacobian, dict(X_tool=X_tool, return_frames=True)),
                   (K.fk_jacobian, dict(X_tool=None))):
        nat, ref = run_both(monkeypatch, fn, q, **kw, **arm)
        nat, ref = (nat, ref) if isinstance(nat, tuple) else ((nat,), (ref,))
        for a, b in zip(nat, ref):
            np.testing.assert_array_equal(np.isnan(a), np.isnan(b))
            np.testing.assert_allclose(a, b, rtol=0, atol=1e-14, equal_nan=True)
            assert np.isnan(a[1]).any() and not np.isnan(a[0]).any()


def test_nan_in_last_joint_leaves_standard_origin_finite():
    """Independent evidence for the skipped terms: standard DH, last joint revolute with
    a = d = 0: its NaN angle reaches the frame's axes but not its origin."""
    arm = dict(a=np.array([0.3, 0.0]), alpha=np.array([np.pi / 2, 0.0]),
               d=np.array([0.2, 0.0]), theta=np.zeros(2), is_revolute=np.array([True, True]),
               X_base=np.eye(4), modified=False)
    with np.errstate(invalid="ignore"):
        X = K.fk(np.array([[0.4, np.nan]]), **arm)[0]
    assert np.isnan(X[:3, :2]).all() and np.isfinite(X[:3, 2:]).all()
    np.testing.assert_allclose(X[:3, 3], [0.3 * np.cos(0.4), 0.3 * np.sin(0.4), 0.2],
                               atol=1e-15)


def test_nan_wrist_angle_leaves_wrist_centre_finite(monkeypatch):
    """Standard DH: joints 2 and 3 have a = d = 0, so frames 1 to 3 share one origin
    whatever q_2 and q_3 are; a NaN q_2 (twisted axis: z turns NaN too) must not reach it,
    in either kernel (the zero terms are skipped, not multiplied by NaN)."""
    arm = dict(a=np.array([0.3, 0.0, 0.0]), alpha=np.array([np.pi / 2, -np.pi / 2, 0.0]),
               d=np.array([0.2, 0.0, 0.0]), theta=np.zeros(3),
               is_revolute=np.array([True, True, True]), X_base=np.eye(4), modified=False)
    q = np.array([[0.4, np.nan, 0.1], [0.4, 0.2, np.nan]])
    want = [0.3 * np.cos(0.4), 0.3 * np.sin(0.4), 0.2]
    for sw in ("1", "0"):
        monkeypatch.setenv(_native.ENV_SWITCH, sw)
        with np.errstate(invalid="ignore"):
            F = K.fk_frames(q, **arm)
            X = K.fk(q, **arm)
        for k in range(2):
            for f in (F[k, 1], F[k, 2], F[k, 3], X[k]):
                np.testing.assert_allclose(f[:3, 3], want, atol=1e-15)
        assert np.isnan(F[0, 2, :3, :3]).any() and np.isnan(X[1, :3, :3]).any()


def test_fk_general_tool_matrix(monkeypatch, used):
    """fk multiplies by the whole 4 x 4 X_tool, also a bottom row other than (0 0 0 1)."""
    rng = np.random.default_rng(71)
    arm, _ = random_arm(rng, 4, False)
    q = random_q(rng, arm, 20)
    T = rng.normal(size=(4, 4))
    nat, ref = run_both(monkeypatch, K.fk, q, X_tool=T, **arm)
    assert used == ["coopsim_fk"]
    np.testing.assert_allclose(nat, ref, rtol=0, atol=1e-14)
    np.testing.assert_allclose(nat[3], ref_frames(q[3], arm)[-1] @ T, atol=1e-13)


@pytest.mark.parametrize("modified", [False, True])
def test_jacobian_against_finite_differences_of_native_fk(used, modified):
    rng = np.random.default_rng(61 + modified)
    arm, X_tool = random_arm(rng, 7, modified)
    arm["is_revolute"][[1, 4]] = False
    q = random_q(rng, arm, 40)
    X, J = K.fk_jacobian(q, X_tool=X_tool, **arm)
    h = 1e-6
    for j in range(7):
        dq = np.zeros(7)
        dq[j] = h
        Xp = K.fk(q + dq, X_tool=X_tool, **arm)
        Xm = K.fk(q - dq, X_tool=X_tool, **arm)
        v = (Xp[:, :3, 3] - Xm[:, :3, 3]) / (2 * h)
        dR = (Xp[:, :3, :3] - Xm[:, :3, :3]) / (2 * h) @ np.swapaxes(X[:, :3, :3], 1, 2)
        w = np.stack([dR[:, 2, 1], dR[:, 0, 2], dR[:, 1, 0]], axis=1)   # skew part
        np.testing.assert_allclose(J[:, :3, j], v, atol=1e-8)
        np.testing.assert_allclose(J[:, 3:, j], w, atol=1e-8)
    np.testing.assert_allclose(X, K.fk(q, X_tool=X_tool, **arm), rtol=0, atol=2e-15)
    assert set(used) == {"coopsim_fk", "coopsim_fk_jacobian"}


def test_base_changed_in_place_after_a_call(monkeypatch, used):
    # the prepared-table cache must not keep the caller's X_base array: changing it in
    # place after a call must not change what a later call with the old value gets
    dh = dict(a=np.array([1.0, 1.0]), alpha=np.zeros(2), d=np.zeros(2), theta=np.zeros(2),
              is_revolute=np.array([True, True]))
    q = np.zeros((3, 2))
    Xb = np.eye(4)
    K.fk(q, X_base=Xb, **dh)
    Xb[0, 3] = 5.0
    nat, ref = run_both(monkeypatch, K.fk, q, X_base=np.eye(4), **dh)
    assert used and np.allclose(nat[:, 0, 3], 2.0)
    np.testing.assert_array_equal(nat, ref)
