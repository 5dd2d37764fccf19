"""The planner's IK along a path with the branches of a Rhino-like arm solved in one
compiled call (ik_rhino.forced_branches, first_branches) against one call per branch."""

import numpy as np
import pytest

pytestmark = pytest.mark.usefixtures("native_on")


@pytest.mark.parametrize("free_start", [True, False])
def test_ik_path_branches_in_one_call_equal_one_call_per_branch(monkeypatch, free_start):
    """The planner's IK along a path with the branches solved in one kernel call
    (forced_branches / first_branches, without the FK check) against one call per branch
    of rhino_ik: the same joint values and answers, for seeds near each of the four
    branches (so that each gets chosen)."""
    import dataclasses
    from pathlib import Path

    import coopsim
    from coopsim.planning import planner as P
    from coopsim.robots.ik_rhino import rhino_ik
    from coopsim.robots.kinematics import fk

    task = coopsim.load_task(Path(coopsim.__file__).parent / "examples" /
                             "paper_example1.yaml")
    pl = P._Planner(task)
    m = task.workcell.robots[0].model
    q0 = np.array(task.workcell.robots[0].q_home, dtype=float)
    path = q0 + np.linspace(0.0, 0.2, 30)[:, None] * np.array([1, -1, 1, 0.5, 1])
    X = fk(path, X_tool=m.X_tool, **m.dh_args())
    X_BT, look = (X[:1], X[1:]) if free_start else (X, None)
    chosen = set()
    for b in range(4):
        seed = rhino_ik(m, X[0], branch=b).q[0] + 0.01
        got_r, got_q = pl._ik_path(0, X_BT, seed, look, free_start=free_start)
        with monkeypatch.context() as mp:
            mp.setattr(P, "forced_branches", lambda *a, **k: None)
            mp.setattr(P, "first_branches", lambda *a: None)
            want_r, want_q = pl._ik_path(0, X_BT, seed, look, free_start=free_start)
        np.testing.assert_array_equal(got_q, want_q)
        # the same answers; only the FK check is skipped (pose errors NaN, ok False)
        for f in dataclasses.fields(want_r):
            a, w = getattr(got_r, f.name), getattr(want_r, f.name)
            if f.name in ("pos_error", "rot_error"):
                assert np.isnan(a).all() and np.all(w < 1e-9)
            elif f.name == "ok":
                assert not a.any()
            elif isinstance(w, np.ndarray):
                np.testing.assert_array_equal(a, w, err_msg=f.name)
        chosen.add(int(got_r.branch[0]))
    assert len(chosen) > 1
