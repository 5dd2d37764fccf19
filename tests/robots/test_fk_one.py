"""The one-configuration fast path of ``forward_kinematics`` (``q`` of shape ``(n,)``)
gives what the batched kernels give, for DH tables and general chains, follows a
model changed with ``dataclasses.replace``, and steps aside for COOPSIM_NATIVE=0."""

import dataclasses

import numpy as np
import pytest

from coopsim import _native
from coopsim.robots import load_model
from coopsim.robots.kinematics import fk, forward_kinematics

MODELS = ["rhino_xr3", "puma560", "ur5e", "kr6_r700"]


def _batched(m, q):
    # the general path: a batch of one, through the table cache
    return fk(np.asarray(q, dtype=float)[None], X_tool=m.X_tool, **m.dh_args())


@pytest.mark.parametrize("name", MODELS)
def test_one_configuration_equals_the_batched_kernels(name):
    m = load_model(name)
    rng = np.random.default_rng(3)
    for _ in range(5):
        q = rng.uniform(m.q_min, m.q_max)
        X = forward_kinematics(m, q)
        assert X.shape == (1, 4, 4)
        np.testing.assert_array_equal(X, _batched(m, q))
        # and against the numpy kernels (no compiled code)
        np.testing.assert_allclose(X, _numpy_fk(m, q), atol=1e-12)


def _numpy_fk(m, q):
    import os
    old = os.environ.get(_native.ENV_SWITCH)
    os.environ[_native.ENV_SWITCH] = "0"
    try:
        return forward_kinematics(m, q)
    finally:
        if old is None:
            del os.environ[_native.ENV_SWITCH]
        else:
            os.environ[_native.ENV_SWITCH] = old


def test_the_model_arrays_are_read_only_and_replace_is_followed():
    m = load_model("puma560")
    with pytest.raises(ValueError):
        m.a[0] = 1.0
    q = np.full(m.n, 0.2)
    X0 = forward_kinematics(m, q)
    tool = np.eye(4)
    tool[2, 3] = 0.1
    m2 = dataclasses.replace(m, X_tool=tool)
    X2 = forward_kinematics(m2, q)
    np.testing.assert_allclose(X2[0], X0[0] @ tool, atol=1e-12)
    np.testing.assert_array_equal(forward_kinematics(m, q), X0)   # m itself unchanged


def test_caller_arrays_are_not_made_read_only():
    m = load_model("rhino_xr3")
    base = np.eye(4)
    m2 = dataclasses.replace(m, X_base=base)
    assert base.flags.writeable and m2.X_base is not base
    before = forward_kinematics(m2, np.zeros(m.n))
    base[0, 3] = 5.0                                   # no effect on the model
    np.testing.assert_array_equal(forward_kinematics(m2, np.zeros(m.n)), before)


def test_other_inputs_take_the_general_path():
    m = load_model("rhino_xr3")
    q = [0.1, -0.2, 0.3, 0.0, 0.5]
    np.testing.assert_array_equal(forward_kinematics(m, q),
                                  forward_kinematics(m, np.array(q)))
    with pytest.raises(Exception):
        forward_kinematics(m, np.zeros(m.n + 1))        # wrong length: still refused


# --- the one-configuration Jacobian, input checks, threads, the per-model entries -----

from coopsim.errors import InputError                    # noqa: E402
from coopsim.robots.kinematics import geometric_jacobian, jacobian   # noqa: E402


def _with_switch(value, fn):
    import os
    old = os.environ.get(_native.ENV_SWITCH)
    os.environ[_native.ENV_SWITCH] = value
    try:
        return fn()
    finally:
        if old is None:
            del os.environ[_native.ENV_SWITCH]
        else:
            os.environ[_native.ENV_SWITCH] = old


def _tooled(name):
    m = load_model(name)
    tool = np.eye(4)
    tool[:3, :3] = np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])
    tool[:3, 3] = [0.01, -0.02, 0.15]
    return dataclasses.replace(m, X_tool=tool)


@pytest.mark.parametrize("name", MODELS)
@pytest.mark.parametrize("tooled", [False, True])
def test_one_configuration_jacobian_equals_the_batched_kernels(name, tooled):
    m = _tooled(name) if tooled else load_model(name)
    rng = np.random.default_rng(4)
    for _ in range(5):
        q = rng.uniform(m.q_min, m.q_max)
        J = geometric_jacobian(m, q)
        assert J.shape == (1, 6, m.n)
        np.testing.assert_array_equal(J, jacobian(q[None], X_tool=m.X_tool, **m.dh_args()))
        np.testing.assert_array_equal(forward_kinematics(m, q), _batched(m, q))
        # independent evidence: central differences of the tool position, and of the
        # orientation (R' R^T = [omega]x), along each joint
        h = 1e-6
        for k in range(m.n):
            dq = np.zeros(m.n)
            dq[k] = h
            Xp, Xm = forward_kinematics(m, q + dq)[0], forward_kinematics(m, q - dq)[0]
            np.testing.assert_allclose(J[0, :3, k], (Xp[:3, 3] - Xm[:3, 3]) / (2 * h),
                                       atol=1e-7)
            W = (Xp[:3, :3] - Xm[:3, :3]) / (2 * h) @ forward_kinematics(m, q)[0, :3, :3].T
            np.testing.assert_allclose(J[0, 3:, k], [W[2, 1], W[0, 2], W[1, 0]], atol=1e-7)
        # and the numpy kernels
        np.testing.assert_allclose(_with_switch("0", lambda: geometric_jacobian(m, q)), J,
                                   atol=1e-12)


@pytest.mark.parametrize("switch", ["1", "0"])
@pytest.mark.parametrize("fn", [forward_kinematics, geometric_jacobian])
def test_one_configuration_refuses_bad_joint_vectors(switch, fn):
    m = load_model("puma560")
    for bad in (np.nan, np.inf, -np.inf):
        q = np.full(m.n, 0.1)
        q[2] = bad
        with pytest.raises(InputError, match=r"q.*non-finite"):
            _with_switch(switch, lambda: fn(m, q))
    with pytest.raises(InputError, match="shape"):
        _with_switch(switch, lambda: fn(m, np.zeros(m.n - 1)))
    with pytest.raises(InputError, match="shape"):
        _with_switch(switch, lambda: fn(m, np.zeros((2, m.n + 1))))
    # every position, and huge but finite values (accepted, as the batched path does)
    for k in range(m.n):
        q = np.full(m.n, 0.1)
        q[k] = np.inf if k % 2 else np.nan
        with pytest.raises(InputError, match=rf"q.*non-finite.*\({k},\)"):
            _with_switch(switch, lambda: fn(m, q))
    huge = np.full(m.n, 1e300)
    np.testing.assert_array_equal(_with_switch(switch, lambda: fn(m, huge)),
                                  (fk if fn is forward_kinematics else jacobian)(
                                      huge[None], X_tool=m.X_tool, **m.dh_args()))
    # integer and read-only vectors are fine (the general path for the integers)
    qi = np.arange(m.n) % 2
    np.testing.assert_allclose(_with_switch(switch, lambda: fn(m, qi)),
                               _with_switch(switch, lambda: fn(m, qi.astype(float))),
                               atol=0)
    ro = np.full(m.n, 0.25)
    ro.setflags(write=False)
    np.testing.assert_array_equal(fn(m, ro), fn(m, ro.copy()))


def test_one_configuration_results_are_fresh_arrays():
    m = load_model("rhino_xr3")
    a = forward_kinematics(m, np.zeros(m.n))
    b = forward_kinematics(m, np.full(m.n, 0.5))
    assert not np.shares_memory(a, b)
    np.testing.assert_array_equal(a, _batched(m, np.zeros(m.n)))
    a[0, 0, 0] = 7.0                                      # the caller owns it
    np.testing.assert_array_equal(forward_kinematics(m, np.zeros(m.n)),
                                  _batched(m, np.zeros(m.n)))


@pytest.mark.parametrize("module_calls", [True, False])
def test_one_configuration_from_threads(module_calls, monkeypatch):
    """Four threads at once, through module.c's calls and through the ctypes calls (their
    shared buffers behind a lock) that a library without them gets."""
    from concurrent.futures import ThreadPoolExecutor

    from coopsim.robots import kinematics as K
    m = load_model("ur5e")
    if not module_calls:
        monkeypatch.setattr(_native, "module_function", lambda name: None)
        monkeypatch.delitem(K._one, id(m), raising=False)    # made again, restored after
    rng = np.random.default_rng(5)
    qs = rng.uniform(m.q_min, m.q_max, (400, m.n))
    want_X = fk(qs, X_tool=m.X_tool, **m.dh_args())
    want_J = jacobian(qs, X_tool=m.X_tool, **m.dh_args())

    def work(k):
        ok = True
        for _ in range(20):
            ok &= np.array_equal(forward_kinematics(m, qs[k])[0], want_X[k])
            ok &= np.array_equal(geometric_jacobian(m, qs[k])[0], want_J[k])
        return ok

    with ThreadPoolExecutor(4) as pool:
        assert all(pool.map(work, range(len(qs))))


def test_per_model_entries_follow_the_models_lifetime():
    import gc

    from coopsim.robots import kinematics

    base = load_model("puma560")
    q = np.full(base.n, 0.3)
    before = len(kinematics._one)
    for k in range(8):           # ids of dead models are reused: each result is its own
        tool = np.eye(4)
        tool[2, 3] = 0.01 * k
        m = dataclasses.replace(base, X_tool=tool)
        np.testing.assert_array_equal(forward_kinematics(m, q), _batched(m, q))
        np.testing.assert_array_equal(geometric_jacobian(m, q),
                                      jacobian(q[None], X_tool=tool, **m.dh_args()))
        del m
    gc.collect()
    assert len(kinematics._one) <= before + 1


def test_a_model_first_used_with_the_switch_off_still_takes_the_compiled_path():
    m = dataclasses.replace(load_model("rhino_xr3"))
    q = np.full(m.n, -0.4)
    X0 = _with_switch("0", lambda: forward_kinematics(m, q))
    X1 = forward_kinematics(m, q)
    np.testing.assert_allclose(X0, X1, atol=1e-12)
    np.testing.assert_array_equal(X1, _batched(m, q))


@pytest.mark.parametrize("value", [None, "0", "1", "", "00"])
def test_the_switch_is_read_as_the_loader_reads_it(monkeypatch, value):
    from coopsim.robots import kinematics

    if value is None:
        monkeypatch.delenv(_native.ENV_SWITCH, raising=False)
    else:
        monkeypatch.setenv(_native.ENV_SWITCH, value)
    assert kinematics._switched_off() == (value == "0")
    if _native.available():
        assert kinematics._switched_off() == (_native.library() is None)


@pytest.mark.skipif(not _native.available(), reason="compiled kernels not built")
@pytest.mark.parametrize("name", MODELS)
@pytest.mark.parametrize("module_calls", [True, False])
def test_the_ready_calls_write_only_into_buffers_they_keep(name, module_calls, monkeypatch):
    """The one-configuration calls hand the kernel addresses prepared once: every
    buffer behind them must live as long as the call does. Freed, its memory goes to
    the next arrays of its size, which the kernel would then overwrite. (Compared with
    the batch kernels' compiled results, whatever COOPSIM_NATIVE the suite runs with.)
    Both ways: module.c's fk_one / jacobian_one, and the ctypes calls a library
    without them gets."""
    import gc

    monkeypatch.setenv(_native.ENV_SWITCH, "1")

    from coopsim.robots import kinematics as K
    if not module_calls:
        monkeypatch.setattr(_native, "module_function", lambda name: None)
    m = load_model(name)
    fk1, jac1 = K._one_calls(m)
    code = K._module_call(None, b"", (1,), None).__code__
    assert (fk1.__code__ is code) == module_calls
    assert (jac1.__code__ is code) == module_calls
    gc.collect()
    # arrays of the output buffers' sizes take any freed block of those sizes
    canaries = [np.full(shape, 7.0) for shape in [(1, 4, 4), (1, 6, m.n), (m.n,)] * 200]
    q = np.linspace(-0.5, 0.5, m.n)
    for _ in range(5):
        J = jac1(q)
        X = fk1(q)
    assert all(np.all(c == 7.0) for c in canaries)
    np.testing.assert_array_equal(J, jacobian(q[None], X_tool=m.X_tool, **m.dh_args()))
    np.testing.assert_array_equal(X, fk(q[None], X_tool=m.X_tool, **m.dh_args()))


def _module_path():
    return _native.module_function("fk_one")


@pytest.mark.skipif(_native.module_function("fk_one") is None,
                    reason="compiled kernels not built")
@pytest.mark.parametrize("name", MODELS)
@pytest.mark.parametrize("tooled", [False, True])
def test_one_configuration_through_the_module_call(name, tooled):
    """forward_kinematics' and geometric_jacobian's one-configuration calls through
    module.c's fk_one and jacobian_one (the kernel on the caller's q into a new array, no
    shared buffer): the batched kernels' bits for DH tables and general chains (ur5e,
    kr6_r700 come from URDFs), with their own tool and a turned and shifted one; a
    strided view of q; a sum of joint values beyond 1e308 refused, huge finite ones
    accepted."""
    from coopsim.errors import InputError
    from coopsim.robots import kinematics as K
    m = _tooled(name) if tooled else load_model(name)
    rng = np.random.default_rng(12)
    fk1, jac1 = K._one_calls(m)
    code = K._module_call(None, b"", (1,), None).__code__
    assert fk1.__code__ is code and jac1.__code__ is code
    for _ in range(5):
        q = rng.uniform(-2.0, 2.0, m.n)
        X, J = forward_kinematics(m, q), geometric_jacobian(m, q)
        np.testing.assert_array_equal(X, _batched(m, q))
        np.testing.assert_array_equal(J, jacobian(q[None], X_tool=m.X_tool, **m.dh_args()))
        np.testing.assert_array_equal(fk1(q), X)
        np.testing.assert_array_equal(jac1(q), J)
        wide = np.zeros((m.n, 3))
        wide[:, 1] = q
        np.testing.assert_array_equal(forward_kinematics(m, wide[:, 1]), X)  # strided
        np.testing.assert_array_equal(geometric_jacobian(m, wide[:, 1]), J)
    for fn in (forward_kinematics, geometric_jacobian):
        with pytest.raises(InputError, match="too large"):
            fn(m, np.full(m.n, 1e308))
    big = np.full(m.n, 1e300)
    np.testing.assert_array_equal(forward_kinematics(m, big), _batched(m, big))
    np.testing.assert_array_equal(geometric_jacobian(m, big),
                                  jacobian(big[None], X_tool=m.X_tool, **m.dh_args()))


@pytest.mark.skipif(_native.module_function("fk_one") is None,
                    reason="compiled kernels not built")
def test_the_module_call_refuses_what_is_not_its_spec_or_buffers():
    """fk_one checks its arguments: a spec of another size, q of the wrong length or type,
    an output of the wrong size or read-only: ValueError or TypeError, nothing written."""
    import struct
    fast = _module_path()
    m = load_model("rhino_xr3")
    from coopsim.robots import kinematics as K
    nat = K._native_table(m.n, m.a, m.alpha, m.d, m.theta, m.is_revolute, m.X_base)
    spec = struct.pack("=qqqqQQQ", 0, m.n, 0, 0, _native.ptr(nat[0]), _native.ptr(nat[1]),
                       0)
    q, X = np.zeros(m.n), np.full((1, 4, 4), 7.0)
    assert fast(spec, q, X) == 0
    np.testing.assert_array_equal(X, fk(q[None], **m.dh_args()))
    X[:] = 7.0
    for args in [(spec[:-8], q, X), (spec, np.zeros(m.n + 1), X),
                 (spec, q.astype(np.float32), X), (spec, q, np.zeros((1, 4, 3))),
                 (spec, q, np.zeros((1, 4, 4), np.float32))]:
        with pytest.raises(ValueError):
            fast(*args)
    ro = np.zeros((1, 4, 4))
    ro.setflags(write=False)
    with pytest.raises((ValueError, BufferError)):
        fast(spec, q, ro)
    with pytest.raises(TypeError):
        fast(spec, q)
    with pytest.raises(TypeError):
        fast("not bytes", q, X)
    assert np.all(X == 7.0)
    bad = struct.pack("=qqqqQQQ", 0, 0, 0, 0, _native.ptr(nat[0]), _native.ptr(nat[1]), 0)
    with pytest.raises(ValueError):
        fast(bad, q, X)
    jac = _native.module_function("jacobian_one")
    J = np.full((1, 6, m.n), 7.0)
    with pytest.raises(ValueError):          # the Jacobian needs the tool's address
        jac(spec, q, J)
    tool = np.ascontiguousarray(m.X_tool, dtype=float)
    spec_j = spec[:-8] + struct.pack("=Q", _native.ptr(tool))
    with pytest.raises(ValueError):          # an output of the pose's size
        jac(spec_j, q, X)
    assert jac(spec_j, q, J) == 0
    np.testing.assert_array_equal(J, jacobian(q[None], X_tool=m.X_tool, **m.dh_args()))
    q[1] = np.nan
    J[:] = 7.0
    assert fast(spec, q, X) == 1000 and np.all(X == 7.0)
    assert jac(spec_j, q, J) == 1000 and np.all(J == 7.0)
