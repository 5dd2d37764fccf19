"""A non-physical signed distance from coal's EPA (once seen: -1.8e308 for a capsule
touching a cylinder) is solved again or bounded: a reported depth is never deeper than
the smaller shape can overlap, and never non-finite."""

from __future__ import annotations

import numpy as np

from coopsim.interference import solids


def _poses(z):
    X = np.tile(np.eye(4), (len(z), 1, 1))
    X[:, 2, 3] = z
    return X


def test_a_failed_epa_result_is_solved_again(monkeypatch):
    coal = solids._coal()
    cyl, cap = coal.Cylinder(0.04, 0.3), coal.Capsule(0.03, 0.2)
    Xa, Xb = np.eye(4), _poses([0.0, 0.05, 0.5])
    good = solids.signed_distance_coal(cyl, Xa, cap, Xb)
    real = coal.distance
    calls = []

    def flaky(*a):
        calls.append(1)
        return -1.8e308 if len(calls) == 2 else real(*a)   # the second entry fails once

    monkeypatch.setattr(coal, "distance", flaky)
    got = solids.signed_distance_coal(cyl, Xa, cap, Xb)
    np.testing.assert_allclose(got, good, atol=1e-8)
    assert len(calls) == 4                                  # one entry solved again


def test_a_result_that_stays_non_physical_is_bounded(monkeypatch):
    coal = solids._coal()
    cyl, cap = coal.Cylinder(0.04, 0.3), coal.Capsule(0.03, 0.2)
    monkeypatch.setattr(coal, "distance", lambda *a: -1.8e308)
    got = solids.signed_distance_coal(cyl, np.eye(4), cap, _poses([0.0, 0.1]))
    deepest = 2 * min(solids._bounding_radius(cyl), solids._bounding_radius(cap))
    np.testing.assert_allclose(got, -deepest)
    # and physical values pass unchanged: a real overlap of the two at the same place
    monkeypatch.undo()
    d = solids.signed_distance_coal(cyl, np.eye(4), cap, _poses([0.0]))
    assert -deepest < d[0] < 0
