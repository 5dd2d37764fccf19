"""search.png: the objective over the searched variables.

One variable: the objective against it, feasible candidates marked and the feasible
stretches shaded. Two: a heat map (a grid as cells, samples as dots), the feasible
region outlined. More: parallel coordinates, one line per candidate coloured by its
objective, infeasible ones grey. The best candidate (feasible at the file's rate) is
starred.
"""

from __future__ import annotations

import math

import numpy as np


def _objective_range(obj, feas):
    """Colour range: the feasible values and a little below (infeasible candidates can
    be very negative; they are clipped, not allowed to wash the map out)."""
    good = obj[np.isfinite(obj)]
    if not len(good):
        return -1.0, 1.0
    hi = float(good.max())
    fo = obj[feas & np.isfinite(obj)]
    lo = float(np.percentile(good, 5))
    if len(fo):
        lo = max(lo, float(fo.min()) - (hi - float(fo.min()) + 1e-6))
    if hi - lo < 1e-9:
        lo = hi - 1.0
    return lo, hi


def plot_search(result, path) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    variables = result.variables
    rows = result.rows
    X = np.array([r["values"] for r in rows], dtype=float).reshape(len(rows), len(variables))
    obj = np.array([r["objective"] for r in rows], dtype=float)
    obj = np.where(np.isfinite(obj), obj, np.nan)
    feas = np.array([bool(r["feasible"]) for r in rows])
    lo, hi = _objective_range(np.nan_to_num(obj, nan=-np.inf), feas)
    best = result.best
    k = len(variables)
    label = "objective (" + ("smallest margin" if result.settings.objective == "margin"
                             else "minus the duration") + ")"
    fig, ax = plt.subplots(figsize=(8, 5.5) if k <= 2 else (max(8, 1.6 * k + 2), 5.5))
    try:
        if k == 1:
            _one(ax, X[:, 0], obj, feas, variables[0].name, label)
            if best is not None:
                ax.plot(best["values"][0], best["objective"], "r*", ms=16, label="best (exact)")
        elif k == 2:
            _two(fig, ax, X, obj, feas, variables, lo, hi, label, result.method == "grid")
            if best is not None:
                ax.plot(*best["values"], "r*", ms=16, mec="k", label="best (exact)")
        else:
            _parallel(fig, ax, X, obj, feas, variables, lo, hi, label, best)
        n_feas = int(feas.sum())
        import textwrap
        ax.set_title(textwrap.fill(f"{result.template.task.name}: {len(rows)} candidates, "
                                   f"{n_feas} feasible (screened at {result.screen_rate:g} "
                                   "samples/s)", 90), fontsize=10)
        if ax.get_legend_handles_labels()[0]:
            ax.legend(loc="best", fontsize=8)
        fig.tight_layout()
        fig.savefig(path, dpi=110)
    finally:
        plt.close(fig)


def _one(ax, x, obj, feas, name, label):
    order = np.argsort(x, kind="stable")
    ax.plot(x[order], obj[order], "-", color="0.6", lw=1)
    ax.plot(x[~feas], obj[~feas], "x", color="0.4", label="infeasible")
    ax.plot(x[feas], obj[feas], "o", color="tab:green", label="feasible")
    # shade the feasible stretches of the sorted candidates
    xs, fs = x[order], feas[order]
    start = None
    for j in range(len(xs) + 1):
        if j < len(xs) and fs[j]:
            start = j if start is None else start
        elif start is not None:
            a, b = xs[start], xs[j - 1]
            pad = 0.5 * (np.min(np.diff(np.unique(xs))) if len(np.unique(xs)) > 1 else 1.0)
            ax.axvspan(a - pad, b + pad, color="tab:green", alpha=0.12, lw=0)
            start = None
    ax.axhline(0.0, color="k", lw=0.6)
    ax.set_xlabel(name)
    ax.set_ylabel(label)


def _two(fig, ax, X, obj, feas, variables, lo, hi, label, is_grid):
    xs, ys = np.unique(X[:, 0]), np.unique(X[:, 1])
    if is_grid and len(xs) * len(ys) == len(X) and len(xs) > 1 and len(ys) > 1:
        Z = np.full((len(ys), len(xs)), np.nan)
        F = np.zeros((len(ys), len(xs)))
        ix = np.searchsorted(xs, X[:, 0])
        iy = np.searchsorted(ys, X[:, 1])
        Z[iy, ix] = obj
        F[iy, ix] = feas
        mesh = ax.pcolormesh(xs, ys, np.clip(Z, lo, hi), shading="nearest", cmap="viridis",
                             vmin=lo, vmax=hi)
        if F.any():
            _outline_cells(ax, xs, ys, F.astype(bool))
            ax.plot([], [], "-", color="red", lw=2, label="feasible region")
    else:
        mesh = ax.scatter(X[:, 0], X[:, 1], c=np.clip(obj, lo, hi), cmap="viridis", vmin=lo,
                          vmax=hi, s=30, marker="o")
        ax.scatter(X[feas, 0], X[feas, 1], facecolors="none", edgecolors="red", s=60, lw=1.5,
                   label="feasible")
    fig.colorbar(mesh, ax=ax, label=label)
    ax.set_xlabel(variables[0].name)
    ax.set_ylabel(variables[1].name)


def _edges(v):
    """Cell boundaries around grid values ``v`` (midpoints, half a step beyond the ends)."""
    if len(v) == 1:
        return np.array([v[0] - 0.5, v[0] + 0.5])
    mid = (v[1:] + v[:-1]) / 2
    return np.concatenate([[v[0] - (mid[0] - v[0])], mid, [v[-1] + (v[-1] - mid[-1])]])


def _outline_cells(ax, xs, ys, F):
    """Draw the boundary of the union of the feasible cells of a grid heat map."""
    ex, ey = _edges(xs), _edges(ys)
    ny, nx = F.shape
    P = np.pad(F, 1)
    segs = []
    for iy in range(ny):
        for ix in range(nx):
            if not F[iy, ix]:
                continue
            if not P[iy + 1, ix]:          # left neighbour
                segs.append([(ex[ix], ey[iy]), (ex[ix], ey[iy + 1])])
            if not P[iy + 1, ix + 2]:      # right
                segs.append([(ex[ix + 1], ey[iy]), (ex[ix + 1], ey[iy + 1])])
            if not P[iy, ix + 1]:          # below
                segs.append([(ex[ix], ey[iy]), (ex[ix + 1], ey[iy])])
            if not P[iy + 2, ix + 1]:      # above
                segs.append([(ex[ix], ey[iy + 1]), (ex[ix + 1], ey[iy + 1])])
    from matplotlib.collections import LineCollection
    ax.add_collection(LineCollection(segs, colors="red", linewidths=2, zorder=3))


def _parallel(fig, ax, X, obj, feas, variables, lo, hi, label, best):
    import matplotlib.pyplot as plt

    k = len(variables)
    vlo = np.array([v.lo for v in variables])
    vhi = np.array([v.hi for v in variables])
    U = (X - vlo) / np.where(vhi > vlo, vhi - vlo, 1.0)
    xs = np.arange(k)
    cmap = plt.get_cmap("viridis")
    for j in np.nonzero(~feas)[0]:
        ax.plot(xs, U[j], color="0.8", lw=0.5, zorder=1)
    order = np.nonzero(feas)[0]
    order = order[np.argsort(np.nan_to_num(obj[order], nan=-np.inf))]
    for j in order:
        c = cmap((np.clip(obj[j], lo, hi) - lo) / (hi - lo)) if math.isfinite(obj[j]) else "0.5"
        ax.plot(xs, U[j], color=c, lw=1.0, zorder=2)
    if best is not None:
        ub = (np.array(best["values"]) - vlo) / np.where(vhi > vlo, vhi - vlo, 1.0)
        ax.plot(xs, ub, color="red", lw=2.5, zorder=3, label="best (exact)")
    ax.plot([], [], color="0.8", lw=1, label="infeasible")
    sm = plt.cm.ScalarMappable(cmap=cmap, norm=plt.Normalize(lo, hi))
    fig.colorbar(sm, ax=ax, label=label + ", feasible")
    ax.set_xticks(xs)
    ax.set_xticklabels([f"{v.name}\n[{v.lo:g}, {v.hi:g}]" for v in variables], fontsize=8)
    ax.set_yticks([0, 1])
    ax.set_yticklabels(["LO", "HI"])
    ax.set_xlim(-0.2, k - 0.8)
