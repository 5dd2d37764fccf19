"""A general chain (URDF) with the Rhino XR-3's structure uses the Rhino closed form
through its equivalent DH model: the same joint values and branches as the DH model, FK
of the chain itself reproducing the targets; a chain that is only nearly Rhino-like keeps
the numerical solver."""

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from coopsim.fileio.urdf import load_urdf
from coopsim.fileio.urdf_write import model_urdf
from coopsim.robots import forward_kinematics, load_model
from coopsim.robots.ik import inverse_kinematics, solver_for
from coopsim.robots.ik_rhino import is_rhino_like, rhino_equivalent
from coopsim.spatial import pose_errors

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def pair(tmp_path_factory):
    dh = load_model("rhino_xr3")
    path = tmp_path_factory.mktemp("urdf") / "rhino.urdf"
    path.write_text(model_urdf(dh))
    return dh, load_urdf(path)


def random_q(model, rng, n):
    return rng.uniform(model.q_min, model.q_max, (n, model.n))


def test_urdf_rhino_is_routed_to_the_closed_form(pair):
    dh, ur = pair
    assert ur.is_chain and is_rhino_like(ur)
    assert solver_for(ur) == "rhino" and solver_for(ur, "closed_form") == "rhino"
    assert rhino_equivalent(ur) is rhino_equivalent(ur)          # built once
    assert rhino_equivalent(dh) is None                          # DH models need none
    q = np.radians([[20.0, -40.0, 60.0, 10.0, 30.0]])
    r = inverse_kinematics(ur, forward_kinematics(ur, q), seed=q)
    assert r.method == "closed_form" and r.ok[0] and r.iterations[0] == 0
    np.testing.assert_allclose(r.q, q, atol=1e-9)


@pytest.mark.parametrize("seeded", [False, True])
def test_urdf_solutions_equal_the_dh_models(pair, seeded):
    dh, ur = pair
    rng = np.random.default_rng(7)
    q = random_q(dh, rng, 10_000)
    X = forward_kinematics(dh, q)
    # the same poses written by the chain: the two models agree
    np.testing.assert_allclose(forward_kinematics(ur, q), X, atol=1e-12)
    seed = q + rng.normal(0.0, 0.3, q.shape) if seeded else None
    rd = inverse_kinematics(dh, X, seed=seed)
    ru = inverse_kinematics(ur, X, seed=seed)
    assert ru.method == rd.method == "closed_form"
    assert rd.ok.all() and ru.ok.all()
    np.testing.assert_array_equal(ru.branch, rd.branch)
    assert np.abs(ru.q - rd.q).max() <= 1e-9
    # FK of the chain itself (not of its DH equivalent) meets every target
    pos, rot = pose_errors(forward_kinematics(ur, ru.q), X)
    assert pos.max() <= 1e-10 and rot.max() <= 1e-10
    np.testing.assert_allclose(ru.pos_error, pos, atol=0)


def test_base_and_tool_offsets_of_the_chain_are_kept(pair):
    """A chain with its own base and tool transforms (and a prefix joint placement):
    the closed form returns the chain's joint values."""
    dh, ur = pair
    c, s = np.cos(0.4), np.sin(0.4)
    Xb = np.array([[c, -s, 0, 0.3], [s, c, 0, -0.2], [0, 0, 1, 0.05], [0, 0, 0, 1.0]])
    Xt = np.array([[1, 0, 0, 0.01], [0, 0, -1, 0.02], [0, 1, 0, 0.07], [0, 0, 0, 1.0]])
    m = replace(ur, X_base=Xb, X_tool=Xt)
    assert solver_for(m) == "rhino"
    rng = np.random.default_rng(3)
    q = random_q(m, rng, 500)
    X = forward_kinematics(m, q)
    r = inverse_kinematics(m, X, seed=q + 0.05)
    assert r.ok.all()
    np.testing.assert_allclose(r.q, q, atol=1e-9)


def _moved(ur, joint, direction=None, turn=None):
    """``ur`` with joint ``joint``'s placement moved by 1 mm along ``direction`` (in the
    frame it is given in; default: along joint ``joint``'s own axis) or turned by
    ``turn`` rad about its x axis."""
    T = np.array(ur.joint_T)
    if turn is not None:
        c, s = np.cos(turn), np.sin(turn)
        T[joint] = T[joint] @ np.array([[1, 0, 0, 0], [0, c, -s, 0], [0, s, c, 0],
                                        [0, 0, 0, 1.0]])
    else:
        v = np.array([0.0, 0.0, 1.0]) if direction is None else np.asarray(direction)
        T[joint, :3, 3] += 1e-3 * v / np.linalg.norm(v)
    return replace(ur, joint_T=T)


@pytest.mark.parametrize("case", ["a1", "d2", "d3", "d4", "twist"])
def test_nearly_rhino_like_chain_stays_numeric(pair, case):
    """One joint placement moved by 1 mm out of the arm's plane (d2, d3, d4 nonzero),
    off the waist-shoulder intersection (a1) or one axis tilted by 1 mrad: not the
    Rhino structure, so the numerical solver is used."""
    dh, ur = pair
    if case == "a1":   # across both axis 1 (z) and axis 2 (z of joint 1's placement)
        m = _moved(ur, 0, np.cross([0.0, 0.0, 1.0], ur.joint_T[0][:3, 2]))
    elif case == "twist":
        m = _moved(ur, 2, turn=1e-3)
    else:
        m = _moved(ur, int(case[1]) - 1)
    # the move is a real change of the kinematics
    q = random_q(m, np.random.default_rng(1), 8)
    assert np.abs(forward_kinematics(m, q) - forward_kinematics(ur, q)).max() > 1e-4
    assert not is_rhino_like(m) and rhino_equivalent(m) is None
    assert solver_for(m) == "numeric"
    r = inverse_kinematics(m, forward_kinematics(m, q[:2]), seed=q[:2] + 0.02)
    assert r.method == "numeric"


def test_moves_within_the_structure_keep_the_closed_form(pair):
    """Moving the elbow within the arm's plane, or the waist joint along its axis,
    changes link lengths and offsets but keeps the structure: still the closed form,
    and exact for the changed chain (its own FK)."""
    dh, ur = pair
    for m in (_moved(ur, 1, [1.0, 1.0, 0.0]), _moved(ur, 0)):
        assert solver_for(m) == "rhino"
        q = random_q(m, np.random.default_rng(5), 2000)
        X = forward_kinematics(m, q)
        r = inverse_kinematics(m, X, seed=q + 0.05)
        assert r.method == "closed_form" and r.ok.all()
        pos, rot = pose_errors(forward_kinematics(m, r.q), X)
        assert pos.max() <= 1e-10 and rot.max() <= 1e-10
        np.testing.assert_allclose(r.q, q, atol=1e-9)


def test_paper_example_with_urdf_rhinos_plans_like_dh(tmp_path):
    from coopsim.fileio.task_file import load_task
    from coopsim.pipeline import plan_task
    text = (ROOT / "examples" / "paper_example1.yaml").read_text()
    assert text.count("model: rhino_xr3") == 2
    (tmp_path / "rhino.urdf").write_text(model_urdf(load_model("rhino_xr3")))
    (tmp_path / "dh.yaml").write_text(text)
    (tmp_path / "urdf.yaml").write_text(text.replace("model: rhino_xr3", "model: rhino.urdf"))
    pd = plan_task(load_task(tmp_path / "dh.yaml"))
    pu = plan_task(load_task(tmp_path / "urdf.yaml"))
    assert all(r.model.is_chain for r in pu.workcell.robots)
    assert pd.feasible and pu.feasible
    for ru, rd in zip(pu.robots, pd.robots):
        assert ru.q.shape == rd.q.shape
        assert np.abs(ru.q - rd.q).max() <= 1e-9
