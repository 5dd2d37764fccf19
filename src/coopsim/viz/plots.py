"""Static plots of a plan (matplotlib, Agg backend, no pyplot state).

Every function builds a :class:`matplotlib.figure.Figure` with an Agg canvas, writes it
atomically and returns it, so callers (and tests) can inspect what was drawn. Limit
lines carry a ``gid`` ``"limit:<robot>:<joint>:<min|max>"`` (angles) or
``"speed_limit:<robot>:<joint>:<+|->"`` / ``"torque_limit:..."``.
"""

from __future__ import annotations

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.patches import Patch

from coopsim.planning.plan import PHASES, Plan
from coopsim.spatial import euler_from_matrices
from coopsim.viz._data import PHASE_LABELS
from coopsim.viz._io import atomic_path

#: Shading of each phase (light, so the curves stay readable).
PHASE_SHADES = ("#9aa5b1", "#5b8def", "#2fb380", "#e6a23c", "#b07cd8", "#7f8c8d")

#: Euler convention of the orientation plot: scipy's intrinsic "ZYX" = yaw, pitch, roll.
ORIENTATION_CONVENTION = "ZYX"

DPI = 100


def _new_figure(width: float, height: float) -> Figure:
    fig = Figure(figsize=(width, height), dpi=DPI, layout="constrained")
    FigureCanvasAgg(fig)
    return fig


def _save(fig: Figure, path) -> None:
    with atomic_path(path) as tmp:
        fig.savefig(tmp, dpi=DPI)


#: Curves longer than this many samples are drawn through their per-bin extremes.
ENVELOPE_BINS = 2000


def envelope(t, y, bins: int = ENVELOPE_BINS):
    """``(t, y)`` reduced for drawing: for a long curve (more than ``4 * bins`` samples)
    the smallest and the largest value of each of ``bins`` equal runs of samples, in
    time order, with the first and the last sample; a shorter curve is returned whole.

    A figure is at most a few thousand pixels wide, so the drawn curve is the same
    (every peak and every spike is kept) while matplotlib draws thousands of points,
    not the 275,000 of a 10 kHz plan (which took tens of seconds).
    """
    t = np.asarray(t)
    y = np.asarray(y)
    N = len(t)
    if N <= 4 * bins:
        return t, y
    k = N // bins
    M = k * bins
    yb = y[:M].reshape(bins, k)
    base = np.arange(bins) * k
    with np.errstate(invalid="ignore"):
        idx = np.concatenate([base + np.nanargmin(np.where(np.isnan(yb), np.inf, yb), axis=1),
                              base + np.nanargmax(np.where(np.isnan(yb), -np.inf, yb), axis=1),
                              np.arange(M, N), [0, N - 1]])
    idx = np.unique(idx)
    return t[idx], y[idx]


def phase_spans(t, phase) -> list[tuple[float, float, int]]:
    """Runs of equal phase code: ``[(t_start, t_end, code), ...]`` (s).

    A run ends where the next one starts, so the spans tile ``[t[0], t[-1]]``.
    """
    t = np.asarray(t, dtype=float)
    phase = np.asarray(phase)
    if len(t) == 0:
        return []
    change = np.flatnonzero(np.diff(phase)) + 1
    starts = np.concatenate([[0], change])
    ends = np.concatenate([change, [len(t) - 1]])
    return [(float(t[s]), float(t[e]), int(phase[s])) for s, e in zip(starts, ends)]


def _shade_phases(ax, spans) -> None:
    for t0, t1, code in spans:
        ax.axvspan(t0, t1, color=PHASE_SHADES[code % len(PHASE_SHADES)], alpha=0.13, lw=0,
                   gid=f"phase:{PHASES[code]}")


def _phase_legend(fig, spans) -> None:
    codes = sorted({c for _, _, c in spans})
    handles = [Patch(color=PHASE_SHADES[c % len(PHASE_SHADES)], alpha=0.35,
                     label=PHASE_LABELS.get(PHASES[c], PHASES[c])) for c in codes]
    if handles:
        fig.legend(handles=handles, loc="outside upper center", ncols=len(handles),
                   fontsize="small", frameon=False)


def _joint_unit(model, joint: int, angle_deg: bool) -> tuple[float, str]:
    """(factor from SI, unit) of joint ``joint``'s position."""
    if model.is_revolute[joint]:
        return (180.0 / np.pi, "deg") if angle_deg else (1.0, "rad")
    return 1.0, "m"


def plot_joints(plan: Plan, path) -> Figure:
    """Joint angles, joint speeds (and torques when known) of every robot over time.

    One column per robot; rows: positions with the limits ``q_min``/``q_max`` dashed,
    speeds with ``±qd_max`` where finite, and torques with ``±tau_max`` when
    ``plan.robots[i].tau`` is set. Revolute joints are shown in degrees when the workcell
    file's angle unit is ``deg`` (radians otherwise), prismatic ones in metres. Phases
    are shaded. The PNG (or any format matplotlib knows from the suffix) is written
    atomically.

    Parameters
    ----------
    plan : Plan
        The planned task.
    path : str or os.PathLike
        Output image file.

    Returns
    -------
    matplotlib.figure.Figure
        The figure; limit lines have ``gid`` ``"limit:<robot>:<joint>:min|max"``,
        ``"speed_limit:<robot>:<joint>:+|-"`` and ``"torque_limit:<robot>:<joint>:+|-"``;
        where the automatic time scaling's constraints bind (``plan.time_scaling``) the
        marks have ``gid`` ``"binding:<robot>:<joint>:<kind>:<k>"``.
    """
    wc = plan.workcell
    t = np.asarray(plan.t, dtype=float)
    deg = wc.units.angle == "deg"
    has_tau = any(r.tau is not None for r in plan.robots)
    rows = 3 if has_tau else 2
    n_rob = len(plan.robots)
    fig = _new_figure(max(6.0, 5.0 * n_rob), 2.6 * rows + 0.6)
    axes = np.asarray(fig.subplots(rows, n_rob, sharex=True, squeeze=False))
    spans = phase_spans(t, plan.phase)
    ang = "deg" if deg else "rad"
    for c, (rp, tr) in enumerate(zip(wc.robots, plan.robots)):
        m = rp.model
        colors = [f"C{j % 10}" for j in range(m.n)]
        ax_q, ax_v = axes[0, c], axes[1, c]
        for j in range(m.n):
            f, _ = _joint_unit(m, j, deg)
            name = m.joint_names[j]
            ax_q.plot(*envelope(t, tr.q[:, j] * f), color=colors[j], lw=1.4, label=name)
            for kind, lim in (("min", m.q_min[j]), ("max", m.q_max[j])):
                if np.isfinite(lim):
                    ax_q.axhline(lim * f, color=colors[j], ls="--", lw=0.9, alpha=0.8,
                                 gid=f"limit:{rp.name}:{name}:{kind}")
            ax_v.plot(*envelope(t, tr.qd[:, j] * f), color=colors[j], lw=1.4, label=name)
            if np.isfinite(m.qd_max[j]):
                for sign in (1, -1):
                    ax_v.axhline(sign * m.qd_max[j] * f, color=colors[j], ls="--", lw=0.9,
                                 alpha=0.8, gid=f"speed_limit:{rp.name}:{name}:"
                                                f"{'+' if sign > 0 else '-'}")
            if has_tau and tr.tau is not None:
                ax_t = axes[2, c]
                ax_t.plot(*envelope(t, tr.tau[:, j]), color=colors[j], lw=1.4, label=name)
                if np.isfinite(m.tau_max[j]):
                    for sign in (1, -1):
                        ax_t.axhline(sign * m.tau_max[j], color=colors[j], ls="--", lw=0.9,
                                     alpha=0.8, gid=f"torque_limit:{rp.name}:{name}:"
                                                    f"{'+' if sign > 0 else '-'}")
        ax_q.set_title(f"{rp.name} ({m.name})", fontsize="medium")
        ax_q.set_ylabel(f"joint position [{ang}]")
        ax_v.set_ylabel(f"joint speed [{ang}/s]")
        ax_q.legend(fontsize="x-small", ncols=2, loc="best")
        if has_tau:
            axes[2, c].set_ylabel("joint torque [N m]")
            if tr.tau is None:
                axes[2, c].text(0.5, 0.5, "no torques", transform=axes[2, c].transAxes,
                                ha="center", va="center", color="0.5")
        for ax in axes[:, c]:
            _shade_phases(ax, spans)
            ax.grid(True, lw=0.4, alpha=0.5)
        _mark_bindings(plan, rp, m, colors, ax_v, axes[2, c] if has_tau else None)
        axes[-1, c].set_xlabel("time [s]")
    _phase_legend(fig, spans)
    _save(fig, path)
    return fig


#: Short labels of the binding constraints marked in joints.png.
_BIND_LABEL = {"speed": "v", "acceleration": "a", "torque": "τ"}


def _mark_bindings(plan, rp, m, colors, ax_v, ax_t) -> None:
    """Mark where the automatic time scaling's binding constraints of robot ``rp`` bind:
    a band (a line for an S(t) fit, which binds at one instant) in the joint's colour on
    the speed axes (speed and acceleration) or the torque axes, labelled ``v``, ``a``
    or ``τ`` with the joint's name; gid ``"binding:<robot>:<joint>:<kind>:<k>"``."""
    k = 0
    for e in getattr(plan, "time_scaling", None) or []:
        for b in e.get("binding", []):
            if b["robot"] != rp.name or b["joint"] not in m.joint_names:
                continue
            ax = ax_t if (b["kind"] == "torque" and ax_t is not None) else ax_v
            col = colors[m.joint_names.index(b["joint"])]
            t0, t1 = b["t"]
            gid = f"binding:{rp.name}:{b['joint']}:{b['kind']}:{k}"
            if t1 - t0 > 1e-9:
                ax.axvspan(t0, t1, color=col, alpha=0.12, lw=0, gid=gid)
            else:
                ax.axvline(t0, color=col, ls=":", lw=1.0, gid=gid)
            ax.annotate(f"{_BIND_LABEL.get(b['kind'], b['kind'])} {b['joint']}",
                        xy=((t0 + t1) / 2, 1.0), xycoords=("data", "axes fraction"),
                        xytext=(0, -2), textcoords="offset points", rotation=90,
                        ha="center", va="top", fontsize=5, color=col)
            k += 1


def plot_object(plan: Plan, path) -> Figure:
    """The object's position and orientation over time.

    Position ``x, y, z`` of the object frame in the reference frame, in the workcell
    file's length unit; orientation as roll/pitch/yaw (scipy intrinsic ``"ZYX"``
    angles, unwrapped) in the file's angle unit. Phases shaded; written atomically.

    Parameters
    ----------
    plan : Plan
        The planned task.
    path : str or os.PathLike
        Output image file.

    Returns
    -------
    matplotlib.figure.Figure
        The figure; the curves have ``gid`` ``"position:x"`` ... ``"orientation:roll"``.
    """
    wc = plan.workcell
    t = np.asarray(plan.t, dtype=float)
    X_RP = np.asarray(plan.X_RP, dtype=float)
    L = wc.units.length_factor
    deg = wc.units.angle == "deg"
    fig = _new_figure(8.0, 6.0)
    ax_p, ax_r = fig.subplots(2, 1, sharex=True)
    spans = phase_spans(t, plan.phase)
    for k, axis in enumerate("xyz"):
        ax_p.plot(*envelope(t, X_RP[:, k, 3] / L), color=f"C{k}", lw=1.5, label=axis,
                  gid=f"position:{axis}")
    ypr = euler_from_matrices(X_RP[:, :3, :3], ORIENTATION_CONVENTION, continuous=True)
    ypr = np.degrees(ypr) if deg else ypr
    for k, name in ((2, "roll"), (1, "pitch"), (0, "yaw")):
        ax_r.plot(*envelope(t, ypr[:, k]), color=f"C{k + 3}", lw=1.5, label=name,
                  gid=f"orientation:{name}")
    ax_p.set_ylabel(f"object position [{wc.units.length}]")
    ax_r.set_ylabel(f"object orientation [{'deg' if deg else 'rad'}]")
    ax_r.set_xlabel("time [s]")
    ax_p.set_title(f"{plan.task_name or wc.name}: {wc.object.name or 'object'} in the reference "
                   "frame", fontsize="medium")
    for ax in (ax_p, ax_r):
        _shade_phases(ax, spans)
        ax.grid(True, lw=0.4, alpha=0.5)
        ax.legend(fontsize="small", loc="best")
    _phase_legend(fig, spans)
    _save(fig, path)
    return fig
