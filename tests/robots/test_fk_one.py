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
