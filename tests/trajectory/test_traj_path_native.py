"""The compiled path evaluation (``_native/path.c``) against its numpy twin
(``CartesianPath._evaluate_block``), on random paths: many via points, waits and
zero-duration segments, both via modes with every blend option, both rotation options,
every Euler convention, turns of more than pi, times before the start, after the end, at
and next to every switching instant, repeated and unsorted.

The segment index, the parameter vector and the positions with their rates are the same
operations in the same order: equal bit for bit. The rotations and angular rates are too
where numpy forms its 3-term sums as the kernel does (its BLAS fusing a 3 x 3 product's
terms in index order, as OpenBLAS on x86-64 with FMA; einsum's order; libm's cos / sin):
:func:`_same_sums_as_numpy` checks that first; elsewhere they are compared to 1e-14 of
their scale.
"""

import dataclasses
import functools
import itertools
import math
from fractions import Fraction

import numpy as np
import pytest

from coopsim.spatial import matrices_from_axis_angle, matrices_from_euler, transforms_from
from coopsim.trajectory import CartesianPath, ViaPoint

CONVENTIONS = ["".join(c) for c in itertools.product("XYZ", repeat=3)
               if c[0] != c[1] and c[1] != c[2]]
CONVENTIONS += [c.lower() for c in CONVENTIONS]


def _fma(a, b, c):
    """``a b + c`` rounded once (exact rationals)."""
    return float(Fraction(a) * Fraction(b) + Fraction(c))


@functools.lru_cache(maxsize=None)
def _same_sums_as_numpy() -> bool:
    """Whether this numpy forms 3-term sums as ``_native/path.c`` does: a 3 x 3 matmul
    fused in index order, ``fma(a2, b2, fma(a1, b1, a0 b0))``; einsum's matrix-vector and
    dot products over 3 terms as ``(p0 + p2) + p1``; cos and sin those of libm (Python's
    ``math``)."""
    rng = np.random.default_rng(0)
    a, b = rng.normal(size=(64, 3, 3)), rng.normal(size=(64, 3, 3))
    v = rng.normal(size=(64, 3))
    c = a @ b
    w = np.einsum("nij,nj->ni", a, v)
    d = np.einsum("...i,...i->...", v, v)
    for n in range(64):
        for i in range(3):
            p = a[n, i] * v[n]
            if w[n, i] != (p[0] + p[2]) + p[1]:
                return False
            for j in range(3):
                ref = _fma(a[n, i, 2], b[n, 2, j], _fma(a[n, i, 1], b[n, 1, j],
                                                        a[n, i, 0] * b[n, 0, j]))
                if c[n, i, j] != ref:
                    return False
        q = v[n] * v[n]
        if d[n] != (q[0] + q[2]) + q[1]:
            return False
    x = rng.uniform(-10.0, 10.0, 256)
    return bool(np.all(np.sin(x) == [math.sin(y) for y in x])
                and np.all(np.cos(x) == [math.cos(y) for y in x]))


def _evaluate(path, t, monkeypatch, native: bool):
    monkeypatch.setenv("COOPSIM_NATIVE", "1" if native else "0")
    return path.evaluate(t)


def _assert_twins(path, t, monkeypatch):
    a = _evaluate(path, t, monkeypatch, True)
    b = _evaluate(path, t, monkeypatch, False)
    assert a.segment.dtype == b.segment.dtype
    np.testing.assert_array_equal(a.segment, b.segment)
    np.testing.assert_array_equal(a.t, b.t)
    # the position part: the same operations in the same order
    np.testing.assert_array_equal(a.X[:, :3, 3], b.X[:, :3, 3])
    np.testing.assert_array_equal(a.X[:, 3], b.X[:, 3])
    np.testing.assert_array_equal(a.V[:, :3], b.V[:, :3])
    np.testing.assert_array_equal(a.A[:, :3], b.A[:, :3])
    if path.rotation == "euler":
        np.testing.assert_array_equal(a.x, b.x)
    else:
        assert a.x is None and b.x is None
    for name, u, v in (("R", a.X[:, :3, :3], b.X[:, :3, :3]), ("omega", a.V[:, 3:], b.V[:, 3:]),
                       ("alpha", a.A[:, 3:], b.A[:, 3:])):
        if _same_sums_as_numpy():
            np.testing.assert_array_equal(u, v, err_msg=name)
        else:
            scale = max(1.0, float(np.abs(v).max(initial=0.0)))
            np.testing.assert_allclose(u, v, rtol=0, atol=1e-14 * scale, err_msg=name)
    return a, b


def _random_frame(rng, spread=3.0):
    return transforms_from(matrices_from_euler(rng.uniform(-spread, spread, 3)),
                           rng.uniform(-1.0, 1.0, 3))


def _random_path(rng, rotation, convention):
    X0 = _random_frame(rng)
    vias, prev = [], X0
    for _ in range(int(rng.integers(1, 8))):
        u = rng.random()
        if u < 0.1:      # a wait: same frame, a duration
            vias.append(ViaPoint(prev, timing=(0.2, 0.3, 0.5)))
            continue
        if u < 0.2:      # a zero-duration segment (a step of nothing)
            vias.append(ViaPoint(prev, timing=(0.0, 0.0, 0.0)))
            continue
        if u < 0.3:      # a turn of more than pi about a random axis
            w = rng.normal(size=3)
            w *= rng.uniform(np.pi, 3 * np.pi) / np.linalg.norm(w)
            X = transforms_from(matrices_from_axis_angle(w) @ prev[:3, :3],
                                rng.uniform(-1.0, 1.0, 3))
            vias.append(ViaPoint(X, timing=(0.5, 1.5, 2.0), turn=w))
            prev = X
            continue
        X = _random_frame(rng)
        if rng.random() < 0.5:
            Tf = rng.uniform(0.3, 3.0)
            T1, T2 = rng.uniform(0.0, Tf / 2), Tf - rng.uniform(0.0, Tf / 2)
            if rng.random() < 0.2:
                T1 = 0.0                     # the speed jumps at the start
            if rng.random() < 0.2:
                T2 = Tf                      # and at the end
            vias.append(ViaPoint(X, timing=(T1, T2, Tf)))
        else:
            vias.append(ViaPoint(X, v_max=0.5, a_max=1.0, w_max=1.0, alpha_max=2.0))
        prev = X
    mode = "blend" if rng.random() < 0.6 else "stop"
    kw = {}
    if mode == "blend":
        kw = [{}, {"blend_time": 0.3}, {"blend_radius": 0.05}, {"blend_radius": 0}][
            int(rng.integers(0, 4))]
    return CartesianPath(X0, vias, mode=mode, rotation=rotation, convention=convention,
                         t0=float(rng.uniform(-1.0, 1.0)), **kw)


def _times(rng, path, n=400):
    switch = []
    for (start, _), tm in zip(path.segment_times, path.timings):
        switch += [start, start + tm.T1, start + tm.T2, start + tm.Tf]
    switch = np.array(switch)
    return np.concatenate([
        rng.uniform(path.t0 - 1.0, path.t_end + 1.0, n),     # unsorted, outside too
        np.linspace(path.t0 - 0.5, path.t_end + 0.5, n),     # sorted
        switch, np.nextafter(switch, np.inf), np.nextafter(switch, -np.inf),
        np.full(5, path.t_end), np.full(3, path.t0 - 2.0)])  # repeated


@pytest.mark.usefixtures("native_on")
@pytest.mark.parametrize("convention", CONVENTIONS)
def test_euler_paths_every_convention(convention, monkeypatch):
    rng = np.random.default_rng(CONVENTIONS.index(convention))
    for _ in range(6):
        path = _random_path(rng, "euler", convention)
        _assert_twins(path, _times(rng, path), monkeypatch)


@pytest.mark.usefixtures("native_on")
@pytest.mark.parametrize("seed", range(24))
def test_axis_paths(seed, monkeypatch):
    rng = np.random.default_rng(1000 + seed)
    path = _random_path(rng, "axis", "ZYX")
    _assert_twins(path, _times(rng, path), monkeypatch)


@pytest.mark.usefixtures("native_on")
@pytest.mark.parametrize("angle", [0.0, 1e-9, 1e-5, 0.9e-3, 1e-3, 1.1e-3, 1e-2])
def test_axis_small_turns_across_the_series_threshold(angle, monkeypatch):
    # Rodrigues' factors come from their Taylor series up to 1e-3 rad: samples on both
    # sides of it (S sweeps the turn from 0 to its angle)
    rng = np.random.default_rng(7)
    X0 = _random_frame(rng)
    w = rng.normal(size=3)
    w *= angle / np.linalg.norm(w)
    X1 = transforms_from(X0[:3, :3] @ matrices_from_axis_angle(w), [0.1, 0.0, 0.0])
    X2 = transforms_from(X1[:3, :3] @ matrices_from_axis_angle(-2 * w), [0.1, 0.1, 0.0])
    for mode in ("stop", "blend"):
        path = CartesianPath(X0, [ViaPoint(X1, timing=(0.3, 0.7, 1.0)),
                                  ViaPoint(X2, timing=(0.3, 0.7, 1.0))],
                             mode=mode, rotation="axis")
        _assert_twins(path, _times(rng, path), monkeypatch)


@pytest.mark.usefixtures("native_on")
@pytest.mark.parametrize("rotation", ["euler", "axis"])
def test_shapes_and_views(rotation, monkeypatch):
    rng = np.random.default_rng(3)
    path = _random_path(rng, rotation, "xyz")
    for t in (np.zeros(0), 0.25, [path.t_end], np.linspace(path.t0, path.t_end, 301)[::3]):
        a, b = _assert_twins(path, t, monkeypatch)
        n = np.atleast_1d(t).size
        assert a.X.shape == (n, 4, 4) and a.V.shape == a.A.shape == (n, 6)
        assert a.segment.shape == (n,)
        assert (a.x.shape == (n, 6)) if rotation == "euler" else a.x is None


def test_the_probes_fma_rounds_once():
    # 0.1 * 10 is 1 + 2^-54 exactly (then rounded to 1): fused, the -1 keeps the 2^-54
    assert 0.1 * 10.0 - 1.0 == 0.0
    assert _fma(0.1, 10.0, -1.0) == 2.0**-54


@pytest.mark.usefixtures("native_on")
def test_a_long_grid_past_the_blocks_of_the_numpy_twin(monkeypatch):
    # the numpy twin runs in blocks of 8,192 samples, the compiled kernel in blocks too
    # (on both cores)
    rng = np.random.default_rng(11)
    path = _random_path(rng, "euler", "ZYX")
    _assert_twins(path, np.linspace(path.t0 - 0.1, path.t_end + 0.1, 20000), monkeypatch)


@pytest.mark.usefixtures("native_on")
@pytest.mark.parametrize("rotation", ["euler", "axis"])
def test_long_grids_in_blocks_on_two_threads_equal_one_thread_bit_for_bit(rotation,
                                                                          monkeypatch):
    """The compiled kernel over blocks on the pool (every pointer moved to the block's
    first sample) gives the bits of one thread, also where a block starts on a time
    repeated from the block before (the kernel copies a repeated time's values)."""
    from coopsim.spatial import for_each_block
    rng = np.random.default_rng(12)
    path = _random_path(rng, rotation, "ZYX")
    t = np.linspace(path.t0 - 0.1, path.t_end + 0.1, 20000)
    starts = []
    monkeypatch.setenv("COOPSIM_THREADS", "2")
    for_each_block(lambda sl: starts.append(sl.start), len(t))
    starts = sorted(starts)[1:]
    assert starts                                   # more than one block
    for k in starts:
        t[k - 2:k + 2] = t[k - 2]                   # repeated across the boundary
    got = {}
    for k in ("1", "2"):
        monkeypatch.setenv("COOPSIM_THREADS", k)
        got[k] = path.evaluate(t)
    for f in ("X", "V", "A", "segment", "x"):
        a, b = getattr(got["1"], f), getattr(got["2"], f)
        assert (a is None) == (b is None)
        if a is not None:
            np.testing.assert_array_equal(b, a, err_msg=f)


@pytest.mark.parametrize("rotation", ["euler", "axis"])
def test_evaluate_into_given_arrays(rotation, monkeypatch):
    """evaluate(t, out=) writes the compiled kernel's values into the arrays given (the
    planner allocates them on its own thread) and returns them; arrays of another shape,
    type or layout are refused."""
    from coopsim import _native
    from coopsim.trajectory.path import PathSamples
    if _native.library() is None:
        pytest.skip("compiled kernels not built")
    rng = np.random.default_rng(21)
    path = _random_path(rng, rotation, "ZYX")
    t = _times(rng, path, 50)
    N = len(t)
    want = path.evaluate(t)
    out = PathSamples(t=t, X=np.empty((N, 4, 4)), V=np.empty((N, 6)), A=np.empty((N, 6)),
                      segment=np.empty(N, dtype=np.int64),
                      x=np.empty((N, 6)) if rotation == "euler" else None)
    got = path.evaluate(t, out=out)
    assert got.X is out.X and got.V is out.V and got.A is out.A and got.segment is out.segment
    for f in ("X", "V", "A", "segment", "x"):
        a, b = getattr(got, f), getattr(want, f)
        assert (a is None) == (b is None)
        if a is not None:
            np.testing.assert_array_equal(a, b)
    bad = dataclasses.replace(out, V=np.empty((N, 6), dtype=np.float32))
    with pytest.raises(ValueError, match="out"):
        path.evaluate(t, out=bad)
    with pytest.raises(ValueError, match="out"):
        path.evaluate(t, out=dataclasses.replace(out, X=np.empty((N, 4, 4))[::-1]))
