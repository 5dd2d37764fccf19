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
        lo = max(lo, float(fo.min()) - max(hi - float(fo.min()), 0.05))
    if hi - lo < 0.05:          # a readable colour bar, not an offset of 1e-6
        lo = hi - 1.0
    return lo, hi


def plot_search(result, path) -> None:
    """Write search.png of ``result`` to ``path``."""
    import matplotlib.pyplot as plt

    fig = search_figure(result)
    try:
        fig.savefig(path, dpi=110)
    finally:
        plt.close(fig)


def search_figure(result):
    """The matplotlib figure of search.png (the caller closes it)."""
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
    margin = result.settings.objective == "margin"
    label = ("objective (smallest margin, 1 = comfortable)" if margin
             else "objective (minus the duration, s)")
    units = result.template.workcell_units
    names = [axis_name(v, units) for v in variables]
    fig, ax = plt.subplots(figsize=(8, 5.5) if k <= 2 else (max(8, 1.8 * k + 3), 6.2))
    try:
        if k == 1:
            _one(ax, X[:, 0], obj, feas, names[0], label, MARGIN_FLOOR if margin else None)
            if best is not None:
                ax.plot(best["values"][0], best["objective"], "r*", ms=16, mec="k",
                        label=f"best: {best['values'][0]:g}, planned at the file's rate")
        elif k == 2:
            _two(fig, ax, X, obj, feas, names, lo, hi, label, result.method == "grid")
            if best is not None:
                ax.plot(*best["values"], "r*", ms=16, mec="k", label="best (exact)")
        else:
            _parallel(fig, ax, X, obj, feas, variables, names, lo, hi, label, best)
        n_feas = int(feas.sum())
        import textwrap
        ax.set_title(textwrap.fill(f"{result.template.task.name}: {len(rows)} candidates, "
                                   f"{n_feas} feasible (screened at {result.screen_rate:g} "
                                   "samples/s)", 90), fontsize=10)
        if k > 2:        # below the axes: the lines fill the whole plot
            ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.13), ncol=2, fontsize=8,
                      frameon=False)
        elif ax.get_legend_handles_labels()[0]:
            ax.legend(loc="best", fontsize=8)
        fig.tight_layout()
    except BaseException:
        plt.close(fig)
        raise
    return fig


#: Lowest margin objective shown by the one-variable plot: below -1 a candidate is far
#: from feasible (a penalty, not a margin); such points sit on the bottom edge.
MARGIN_FLOOR = -1.1

_UNIT_WORD = {"factor": "factor, 1 = as in the file"}


def axis_name(v, units) -> str:
    """A variable's axis label: its name, what its values are and their unit
    (``robot1.base.y (offset, cm)``)."""
    if v.kind == "factor":
        return f"{v.name} ({_UNIT_WORD['factor']})"
    return f"{v.name} (offset, {units.angle if v.kind == 'angle' else units.length})"


def _one(ax, x, obj, feas, name, label, floor=None):
    order = np.argsort(x, kind="stable")
    shown = obj if floor is None else np.maximum(obj, floor)
    ax.plot(x[order], shown[order], "-", color="0.6", lw=1)
    low = np.zeros(len(x), bool) if floor is None else (obj < floor)
    ax.plot(x[~feas & ~low], obj[~feas & ~low], "x", color="0.3", ms=8, label="infeasible")
    if np.any(low):
        ax.plot(x[low], np.full(int(low.sum()), floor), "v", color="0.3", ms=8,
                label=f"infeasible, objective below {floor:g} (on the edge)")
    ax.plot(x[feas], obj[feas], "o", color="tab:green", ms=8,
            label="feasible at the screening rate")
    # shade the feasible stretches of the sorted candidates
    xs, fs = x[order], feas[order]
    start = None
    shaded = False
    for j in range(len(xs) + 1):
        if j < len(xs) and fs[j]:
            start = j if start is None else start
        elif start is not None:
            a, b = xs[start], xs[j - 1]
            pad = 0.5 * (np.min(np.diff(np.unique(xs))) if len(np.unique(xs)) > 1 else 1.0)
            ax.axvspan(a - pad, b + pad, color="tab:green", alpha=0.15, lw=0,
                       label=None if shaded else "feasible region")
            shaded = True
            start = None
    ax.axhline(0.0, color="k", lw=0.6)
    if floor is not None and np.any(np.isfinite(obj)):
        top = max(0.05, float(np.nanmax(obj)))
        ax.set_ylim(floor - 0.05, top + 0.1 * (top - floor))
    ax.set_xlabel(name)
    ax.set_ylabel(label)
    ax.grid(True, color="0.9", lw=0.6)


def _two(fig, ax, X, obj, feas, variables, lo, hi, label, is_grid):
    """``variables``: the two axis labels."""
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
    _no_offset(fig.colorbar(mesh, ax=ax, label=label))
    ax.set_xlabel(variables[0])
    ax.set_ylabel(variables[1])


def _no_offset(cb):
    """Colour bar ticks as plain values (no '1e-6+5e-2' offset above the bar)."""
    fmt = cb.ax.yaxis.get_major_formatter()
    if hasattr(fmt, "set_useOffset"):
        fmt.set_useOffset(False)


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


def _parallel(fig, ax, X, obj, feas, variables, names, lo, hi, label, best):
    """One vertical axis per variable, each scaled from its LO (bottom) to its HI (top)
    and labelled with its own values; one line per candidate."""
    import matplotlib.pyplot as plt

    k = len(variables)
    vlo = np.array([v.lo for v in variables])
    vhi = np.array([v.hi for v in variables])
    span = np.where(vhi > vlo, vhi - vlo, 1.0)
    U = (X - vlo) / span
    xs = np.arange(k)
    cmap = plt.get_cmap("viridis")
    for j in np.nonzero(~feas)[0]:
        ax.plot(xs, U[j], color="0.75", lw=0.6, zorder=1)
    order = np.nonzero(feas)[0]
    order = order[np.argsort(np.nan_to_num(obj[order], nan=-np.inf))]
    for j in order:
        c = cmap((np.clip(obj[j], lo, hi) - lo) / (hi - lo)) if math.isfinite(obj[j]) else "0.5"
        ax.plot(xs, U[j], color=c, lw=1.6, zorder=2)
    # the variables' own axes: a vertical line each, ticks at the values searched
    for i, v in enumerate(variables):
        ax.axvline(i, color="k", lw=0.8, zorder=0)
        vals = np.unique(X[:, i])
        ticks = vals if len(vals) <= 11 else np.linspace(v.lo, v.hi, 5)
        for val in ticks:
            u = (val - v.lo) / span[i]
            ax.plot([i - 0.02, i], [u, u], color="k", lw=0.8, zorder=0)
            ax.text(i - 0.03, u, f"{val:g}", ha="right", va="center", fontsize=8, zorder=5,
                    bbox=dict(facecolor="white", edgecolor="none", pad=0.6, alpha=0.85))
    ax.plot([], [], color="0.75", lw=1, label="infeasible")
    ax.plot([], [], color=cmap(0.8), lw=1.6, label="feasible at the screening rate "
            "(colour: objective)")
    if best is not None:
        ub = (np.array(best["values"]) - vlo) / span
        ax.plot(xs, ub, color="red", lw=3, zorder=3, marker="o",
                label="best (planned at the file's rate): " + ", ".join(
                    f"{x:g}" for x in best["values"]))
    sm = plt.cm.ScalarMappable(cmap=cmap, norm=plt.Normalize(lo, hi))
    _no_offset(fig.colorbar(sm, ax=ax, label=label + ", feasible"))
    ax.set_xticks(xs)
    ax.set_xticklabels([n.replace(" (", "\n(") for n in names], fontsize=8)
    ax.set_yticks([])
    ax.set_ylabel("each axis from its LO (bottom) to its HI (top)")
    ax.set_xlim(-0.35, k - 0.8)
    ax.set_ylim(-0.05, 1.05)
    for side in ("top", "right", "left"):
        ax.spines[side].set_visible(False)
