"""The compiled RNEA (``_native/rnea.c``) against its numpy twin and independent checks.

Compiled and numpy kernels must agree to 1e-12 relative on random configurations of
every shipped model, DH (standard, modified) and URDF chains, with gravity, a tool
wrench and the drive terms; the power balance (finite differences of the energy, see
``dynamics_helpers``) must hold for both."""

from __future__ import annotations

import dataclasses
import importlib
import os
import sys
from pathlib import Path

import numpy as np
import pytest

from coopsim import _native
from coopsim.dynamics.rnea import inverse_dynamics, rnea
from coopsim.fileio.model_file import load_model
from coopsim.fileio.urdf import load_urdf
from dynamics_helpers import energy, random_arm, smooth_trajectory, to_modified

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "robots"))
from urdf_helpers import random_q, random_urdf  # noqa: E402

# the module (coopsim.dynamics re-exports a function of the same name)
R = importlib.import_module("coopsim.dynamics.rnea")

SHIPPED = ["rhino_xr3", "puma560", "ur5e.urdf", "kr6_r700.urdf"]
MODELS_DIR = Path(__file__).resolve().parents[2] / "src" / "coopsim" / "robots" / "models"


@pytest.fixture
def need_native():
    lib = _native._load()[0]           # built and current, whatever COOPSIM_NATIVE says
    if lib is None or not hasattr(lib, "coopsim_rnea"):
        if os.environ.get("CI"):
            pytest.fail("compiled RNEA missing under CI: " + _native.status())
        pytest.skip(_native.status())


def _model(name, rng, tmp_path):
    if name == "random_std":
        return random_arm(rng, modified=False, n=6, prismatic=(2,))
    if name == "random_mod":
        return random_arm(rng, modified=True, n=6, prismatic=(1, 4))
    if name == "puma560_modified":
        return to_modified(load_model("puma560"))
    if name == "random_urdf":
        p = tmp_path / "arm.urdf"
        p.write_text(random_urdf(rng, 7)[0])
        return load_urdf(p)
    if name.endswith(".urdf"):
        return load_model(MODELS_DIR / name)
    return load_model(name)


def _both(monkeypatch, fn):
    """fn() with the compiled kernels, then with the numpy ones; asserts the compiled
    RNEA really ran in the first and not in the second."""
    calls = []
    real = R._native_rnea

    def spy(*a, **k):
        out = real(*a, **k)
        calls.append(out is not None)
        return out

    monkeypatch.setattr(R, "_native_rnea", spy)
    monkeypatch.setenv(_native.ENV_SWITCH, "1")
    a = fn()
    assert calls and all(calls)
    calls.clear()
    monkeypatch.setenv(_native.ENV_SWITCH, "0")
    b = fn()
    assert not any(calls)
    return a, b


def _close(a, b, rtol=1e-12):
    """Relative agreement, per sample, on the scale of that sample's torques."""
    assert a.shape == b.shape
    scale = np.maximum(np.abs(b).max(axis=-1, keepdims=True), 1e-300)
    err = np.abs(a - b) / scale
    assert err.max() <= rtol, f"largest relative difference {err.max():.3g}"


MODELS = SHIPPED + ["puma560_modified", "random_std", "random_mod", "random_urdf"]


@pytest.mark.parametrize("name", MODELS)
@pytest.mark.parametrize("N", [1, 63, 64, 65, 300])
def test_compiled_inverse_dynamics_equals_numpy(name, N, need_native, monkeypatch,
                                                tmp_path):
    rng = np.random.default_rng(N + 7 * len(name))
    m = _model(name, rng, tmp_path)
    q = random_q(m, rng, N)
    qd = rng.normal(scale=2.0, size=(N, m.n))
    qd[:, 0] = 0.0                                  # a joint held still: no Coulomb term
    qdd = rng.normal(scale=5.0, size=(N, m.n))
    g = rng.normal(size=3) * 5.0
    f = rng.normal(scale=20.0, size=(N, 6))
    for kw in (dict(), dict(f_tool=f), dict(f_tool=f[0]), dict(friction=False),
               dict(motor_inertia=False), dict(friction=False, motor_inertia=False)):
        a, b = _both(monkeypatch, lambda: inverse_dynamics(m, q, qd, qdd, g, **kw))
        _close(a, b)


@pytest.mark.parametrize("name", ["puma560", "random_mod", "random_urdf"])
def test_compiled_rnea_kernel_equals_numpy(name, need_native, monkeypatch, tmp_path):
    """The plain kernel rnea() (no drive terms), tool transform and single wrench."""
    rng = np.random.default_rng(3)
    m = _model(name, rng, tmp_path)
    N = 129
    q = random_q(m, rng, N)
    qd, qdd = rng.normal(size=(2, N, m.n))
    args = dict(mass=m.link_mass, com=m.link_com, inertia=m.link_inertia,
                gravity_base=[0.0, 0.0, -9.81], X_tool=m.X_tool, **m.dh_args())
    for fe in (None, rng.normal(size=6), rng.normal(size=(N, 6))):
        a, b = _both(monkeypatch, lambda: rnea(q, qd, qdd, f_ext_tool=fe, **args))
        _close(a, b)


def test_compiled_result_independent_of_place_in_batch(need_native, monkeypatch):
    monkeypatch.setenv(_native.ENV_SWITCH, "1")
    rng = np.random.default_rng(9)
    m = load_model("puma560")
    q, qd, qdd = rng.normal(size=(3, 200, m.n))
    g = np.array([0.0, 0.0, -9.81])
    tau = inverse_dynamics(m, q, qd, qdd, g)
    for k in (0, 63, 64, 199):
        np.testing.assert_array_equal(inverse_dynamics(m, q[k], qd[k], qdd[k], g)[0], tau[k])


@pytest.mark.parametrize("native", ["1", "0"])
@pytest.mark.parametrize("name", ["ur5e.urdf", "random_urdf", "random_mod"])
def test_power_balance_both_kernels(name, native, monkeypatch, tmp_path):
    """sum(tau . qd) == d/dt (kinetic + potential + rotor energy) with either kernel:
    independent evidence (the energy is built from the link velocities only)."""
    monkeypatch.setenv(_native.ENV_SWITCH, native)
    rng = np.random.default_rng(21)
    m = _model(name, rng, tmp_path)
    m = dataclasses.replace(m, viscous_friction=np.zeros(m.n), coulomb_friction=np.zeros(m.n))
    g = np.array([0.3, -1.0, -9.7])
    qf, qdf, qddf = smooth_trajectory(rng, m.n)
    t = np.linspace(0.0, 3.0, 25)
    tau = inverse_dynamics(m, qf(t), qdf(t), qddf(t), g)
    power = np.sum(tau * qdf(t), axis=1)
    h = 1e-5
    dE = (energy(m, qf(t + h), qdf(t + h), g, rotors=True)
          - energy(m, qf(t - h), qdf(t - h), g, rotors=True)) / (2 * h)
    scale = np.abs(power).max()
    assert scale > 1e-2
    np.testing.assert_allclose(power, dE, atol=1e-6 * scale)


def test_numpy_fallback_without_kernel(monkeypatch):
    """A library built before the RNEA kernel existed: the numpy kernel runs."""
    monkeypatch.setattr(R, "_rnea_kernel", lambda: None)
    rng = np.random.default_rng(2)
    m = load_model("rhino_xr3")
    q, qd, qdd = rng.normal(size=(3, 10, m.n))
    tau = inverse_dynamics(m, q, qd, qdd, [0, 0, -9.81])
    assert tau.shape == (10, m.n) and np.all(np.isfinite(tau))


@pytest.mark.parametrize("modified", [False, True])
@pytest.mark.parametrize("n, prismatic", [(1, ()), (1, (0,)), (4, (0, 3)), (7, (6,))])
def test_compiled_rnea_tiles_equal_numpy_at_the_chain_ends(modified, n, prismatic,
                                                           need_native, monkeypatch):
    """The compiled recursion runs joint by joint over tiles of samples, each kind of
    joint its own loop: arms whose first or last joint slides (the tool's wrench and the
    base's state meet a prismatic step), one-joint arms, and tiles cut anywhere (N not a
    multiple of the tile), against the numpy kernel."""
    rng = np.random.default_rng(11 + n + 3 * len(prismatic) + int(modified))
    m = random_arm(rng, modified=modified, n=n, prismatic=prismatic)
    for N in (1, 64, 129):
        q = random_q(m, rng, N)
        qd = rng.normal(scale=2.0, size=(N, n))
        qdd = rng.normal(scale=5.0, size=(N, n))
        f = rng.normal(scale=20.0, size=(N, 6))
        g = rng.normal(size=3) * 5.0
        a, b = _both(monkeypatch, lambda: inverse_dynamics(m, q, qd, qdd, g, f_tool=f))
        _close(a, b)
