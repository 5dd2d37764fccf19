"""Damped-least-squares IK, compiled path (_native/ik_dls.c) against its numpy twin
(ik_numeric._solve_batch_numpy, also what COOPSIM_NATIVE=0 runs): standard and modified DH
tables, URDF chains (random ones with prismatic joints, the shipped UR5e), a 5-DOF arm
with the position + axis mask, the position mask, a 7-joint redundant chain, joint limits
that pin joints, unreachable targets. Same convergence flags and iteration counts, the
same solutions where the problem is well posed, FK(q) = target independently of either
solver, and each sample's answer independent of the batch."""

import os
from dataclasses import replace

import numpy as np
import pytest

from coopsim import _native
from coopsim.fileio.urdf import load_urdf
from coopsim.robots import forward_kinematics, load_model
from coopsim.robots import ik_numeric as IKN
from coopsim.robots.ik import inverse_kinematics
from coopsim.robots.ik_numeric import ik_dls
from coopsim.spatial import pose_errors
from robots_helpers import make_arm, modified_arm, stanford_arm
from urdf_helpers import random_q, random_urdf

ARGS = dict(tol=1e-10, max_iter=100, damping=0.1, max_damping=1e8)


@pytest.fixture(autouse=True)
def need_native(monkeypatch):
    monkeypatch.delenv(_native.ENV_SWITCH, raising=False)   # these tests are of the C path
    if not _native.available():
        if os.environ.get("CI"):
            pytest.fail("compiled kernels missing under CI: " + _native.status())
        pytest.skip(_native.status())


def _both(m, X, seeds, mask="full", **kw):
    a = dict(ARGS, **kw)
    args = (mask, a["tol"], a["max_iter"], a["damping"], a["max_damping"])
    nat = IKN._solve_batch_native(m, X, seeds, *args)
    assert nat is not None, "the compiled kernel did not run"
    return nat, IKN._solve_batch_numpy(m, X, seeds, *args)


def _wrapped(a, b):
    return np.abs(np.angle(np.exp(1j * (a - b))))


def _check_same(nat, ref, q_tol=1e-8, flags=0.998):
    qn, pn, rn, cn, itn = nat
    qr, pr, rr, cr, itr = ref
    # a sample that meets tol in one and misses it by a hair in the other may differ
    assert (cn == cr).mean() >= flags
    both = cn & cr
    assert both.any()
    # iterations: of the converged ones (a sample that never converges wanders until
    # max_iter or stalls, its path sensitive to the last bits)
    assert (itn[both] == itr[both]).mean() >= flags
    assert np.median(np.abs(qn[both] - qr[both])) < 1e-12
    assert np.quantile(np.abs(qn[both] - qr[both]).max(axis=1), 0.99) < q_tol
    return both


def _fk_check(m, q, X, tol=1e-9):
    pe, re = pose_errors(forward_kinematics(m, q), X)
    assert pe.max() < tol and re.max() < tol


def _random_targets(m, rng, N, spread=0.1):
    lo, hi = np.maximum(m.q_min, -np.pi), np.minimum(m.q_max, np.pi)
    q = rng.uniform(lo, hi, (N, m.n))
    return q, forward_kinematics(m, q), q + rng.normal(0.0, spread, q.shape)


@pytest.mark.parametrize("name", ["puma560", "ur5e", "kr6_r700", "stanford", "modified"])
def test_full_pose_equals_numpy_and_round_trips(name):
    m = {"stanford": stanford_arm, "modified": modified_arm}.get(name, lambda: load_model(name))()
    rng = np.random.default_rng(31)
    q, X, seeds = _random_targets(m, rng, 1500)
    nat, ref = _both(m, X, seeds)
    _check_same(nat, ref)
    assert nat[3].mean() > 0.98
    _fk_check(m, nat[0][nat[3]], X[nat[3]])
    assert nat[1][nat[3]].max() <= 1e-10 and nat[2][nat[3]].max() <= 1e-10


@pytest.mark.parametrize("seed", range(4))
def test_random_urdf_chains_equal_numpy(tmp_path, seed):
    rng = np.random.default_rng(200 + seed)
    text, _, _ = random_urdf(rng, 6 + seed % 2)       # revolute and prismatic, 6 or 7 joints
    p = tmp_path / "arm.urdf"
    p.write_text(text)
    m = load_urdf(p)
    q = random_q(m, rng, 400)
    X = forward_kinematics(m, q)
    seeds = np.clip(q + rng.normal(0.0, 0.05, q.shape), m.q_min, m.q_max)
    nat, ref = _both(m, X, seeds)
    # random chains may be singular anywhere: compare flags, FK-check the answers
    assert (nat[3] == ref[3]).mean() >= 0.98
    assert nat[3].mean() > 0.8
    _fk_check(m, nat[0][nat[3]], X[nat[3]])


def test_redundant_chain_nearest_seed():
    """7 joints for a 6-DOF task: the step is the damped minimum-norm one, so both
    solvers walk to the same point of the self-motion manifold from the same seed."""
    rng = np.random.default_rng(41)
    # a KUKA LBR iiwa-like 7R arm (standard DH)
    m = make_arm(a=[0] * 7, alpha=np.radians([-90, 90, -90, 90, -90, 90, 0]),
                 d=[0.34, 0, 0.4, 0, 0.4, 0, 0.126], q_min=np.radians([-170, -120] * 3 + [-175]),
                 q_max=np.radians([170, 120] * 3 + [175]), name="7R")
    assert m.n == 7
    q, X, seeds = _random_targets(m, rng, 800, spread=0.05)
    nat, ref = _both(m, X, seeds)
    both = _check_same(nat, ref, q_tol=1e-6)
    _fk_check(m, nat[0][both], X[both])
    # a nearby seed: the answer stays near it (no jump along the self motion)
    assert np.median(np.abs(nat[0][both] - seeds[both]).max(axis=1)) < 0.3


def test_five_dof_position_axis_and_position_masks():
    m = load_model("rhino_xr3")
    rng = np.random.default_rng(42)
    q, X, seeds = _random_targets(m, rng, 1500)
    for mask in ("position+axis", "position"):
        nat, ref = _both(m, X, seeds, mask=mask)
        both = _check_same(nat, ref, q_tol=1e-6)
        Xg = forward_kinematics(m, nat[0][both])
        np.testing.assert_allclose(Xg[:, :3, 3], X[both][:, :3, 3], atol=1e-9)
        if mask == "position+axis":
            cosang = np.einsum("ni,ni->n", Xg[:, :3, 2], X[both][:, :3, 2])
            assert np.all(np.arccos(np.clip(cosang, -1, 1)) < 1e-7)
        else:
            assert np.all(nat[2] == 0.0)


def test_opposite_tool_axis_start():
    """position + axis from a start whose tool axis points exactly away from the
    target's: the rotation error's axis falls back to the tool x axis in both."""
    m = load_model("rhino_xr3")
    q0 = np.zeros((1, 5))
    X = forward_kinematics(m, q0)
    X[:, :3, :3] = X[:, :3, :3] @ np.diag([1.0, -1.0, -1.0])      # z flipped, same origin
    nat, ref = _both(m, X, q0, mask="position+axis")
    assert nat[4][0] == ref[4][0] and nat[3][0] == ref[3][0]
    np.testing.assert_allclose(nat[0], ref[0], atol=1e-9)


def test_limits_pin_joints_and_unreachable_targets():
    puma = load_model("puma560")
    rng = np.random.default_rng(43)
    q, X, seeds = _random_targets(puma, rng, 600, spread=0.3)
    narrow = replace(puma, q_min=puma.q_min * 0.4, q_max=puma.q_max * 0.4)
    nat, ref = _both(narrow, X, seeds)
    _check_same(nat, ref, q_tol=1e-6, flags=0.99)
    assert (~nat[3]).sum() > 50                  # many targets need a joint beyond a limit
    assert narrow.within_limits(nat[0]).all()
    far = X[:100].copy()
    far[:, :3, 3] *= 4.0                          # out of reach
    nat, ref = _both(puma, far, seeds[:100], max_iter=200)
    assert not nat[3].any() and not ref[3].any()
    np.testing.assert_allclose(nat[1], ref[1], rtol=1e-6)


def test_batch_independent_and_one_iteration_limit():
    m = load_model("ur5e")
    rng = np.random.default_rng(44)
    q, X, seeds = _random_targets(m, rng, 64)
    nat, _ = _both(m, X, seeds)
    for k in (0, 17, 63):
        one, _ = _both(m, X[k:k + 1], seeds[k:k + 1])
        assert np.array_equal(one[0][0], nat[0][k]) and one[4][0] == nat[4][k]
    nat1, ref1 = _both(m, X, seeds, max_iter=1)
    assert nat1[4].max() == 1 and np.array_equal(nat1[4], ref1[4])
    np.testing.assert_allclose(nat1[0], ref1[0], atol=1e-9)


def test_ik_dls_and_dispatcher_use_the_kernel(monkeypatch):
    """ik_dls (and so the planner's numerical path through inverse_kinematics) runs the
    compiled kernel; with COOPSIM_NATIVE=0 it runs numpy, with the same outcome."""
    puma = load_model("puma560")
    rng = np.random.default_rng(45)
    q, X, seeds = _random_targets(puma, rng, 300)
    calls = []
    real = IKN._solve_batch_native

    def spy(*a, **k):
        out = real(*a, **k)
        calls.append(out is not None)
        return out

    monkeypatch.setattr(IKN, "_solve_batch_native", spy)
    r = inverse_kinematics(puma, X, seed=seeds, method="numeric")
    assert calls and all(calls)
    monkeypatch.setenv(_native.ENV_SWITCH, "0")
    r0 = ik_dls(puma, X, seed=seeds)
    assert calls[-1] is False
    assert (r.converged == r0.converged).mean() > 0.99 and r.ok.mean() > 0.99
    ok = r.ok & r0.ok
    assert _wrapped(r.q[ok], r0.q[ok]).max() < 1e-6
    _fk_check(puma, r.q[r.ok], X[r.ok])


def test_path_mode_through_the_kernel():
    puma = load_model("puma560")
    s = np.linspace(0.0, 1.0, 500)[:, None]
    qa = np.array([0.2, -0.4, -0.5, 0.3, 0.6, 0.1])
    qb = np.array([1.5, 0.3, -0.9, -0.6, 1.2, 2.0])
    q_path = qa + s * (qb - qa)
    X = forward_kinematics(puma, q_path)
    r = ik_dls(puma, X, seed=qa, path=True)
    assert r.converged.all()
    np.testing.assert_allclose(r.q, q_path, atol=1e-8)
