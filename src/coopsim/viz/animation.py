"""Animation export of a plan: a simple matplotlib 3D rendering as ``.gif`` or ``.mp4``.

Links are drawn as thick lines along the same polylines the HTML viewer uses, the
object as its box outline (or the cylinder's axis), samples with a status bit in red.
"""

from __future__ import annotations

from pathlib import Path

import matplotlib
import numpy as np
from matplotlib import animation
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from coopsim.errors import InputError
from coopsim.planning.plan import PHASES, Plan
from coopsim.viz._data import (PALETTE, PHASE_LABELS, bin_starts, display_indices,
                              link_polylines, or_bins)
from coopsim.viz._ffmpeg import ffmpeg_exe
from coopsim.viz._io import atomic_path

RED = "#e0162b"

# the 12 edges of a box as pairs of corner indices (corners = all sign combinations)
_BOX_EDGES = [(0, 1), (0, 2), (1, 3), (2, 3), (4, 5), (4, 6), (5, 7), (6, 7),
              (0, 4), (1, 5), (2, 6), (3, 7)]
_BOX_SIGNS = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)], float)


def _object_lines(shape: str, size) -> np.ndarray:
    """Line segments ``(k, 2, 3)`` drawing the object in its own frame (m)."""
    size = np.asarray(size, dtype=float)
    if shape == "cylinder":
        r, length = size[0], size[1]
        a = np.linspace(0, 2 * np.pi, 17)
        ring = np.stack([r * np.cos(a), r * np.sin(a)], axis=1)
        segs = []
        for z in (-length / 2, length / 2):
            pts = np.column_stack([ring, np.full(len(a), z)])
            segs += [pts[k:k + 2] for k in range(len(a) - 1)]
        segs += [np.array([[r * np.cos(q), r * np.sin(q), -length / 2],
                           [r * np.cos(q), r * np.sin(q), length / 2]])
                 for q in np.linspace(0, 2 * np.pi, 4, endpoint=False)]
        return np.array(segs)
    corners = _BOX_SIGNS * size[:3] / 2
    return np.array([corners[[i, j]] for i, j in _BOX_EDGES])


def _writer(path: Path, fps: float):
    ext = path.suffix.lower()
    if ext == ".gif":
        return animation.PillowWriter(fps=fps)
    if ext == ".mp4":
        ffmpeg_exe()    # raises InputError naming what is missing
        return animation.FFMpegWriter(fps=fps, codec="h264", extra_args=["-pix_fmt", "yuv420p"])
    raise InputError(f"unknown animation format {path.suffix!r}: use .gif or .mp4", field="path")


def write_animation(plan: Plan, path, fps: float = 15.0, progress: bool = True,
                    size=(6.4, 4.8), dpi: int = 80) -> Path:
    """Write an animation of the plan (``.gif`` with Pillow, ``.mp4`` with imageio-ffmpeg's
    ffmpeg).

    The plan is shown at ``fps`` frames per second of task time (subsampled with
    :func:`coopsim.viz.display_indices`, so at most ``fps`` samples per second), drawn
    with matplotlib's 3D axes, lengths in the workcell's length unit
    (``plan.workcell.units.length``), the time and phase as the figure's title.
    Written atomically.

    Parameters
    ----------
    plan : Plan
        The planned task.
    path : str or os.PathLike
        Output file; the suffix selects the format (``.gif`` or ``.mp4``).
    fps : float
        Frames per second (1/s), > 0.
    progress : bool
        Show a progress bar (rich) while encoding.
    size : (2,) tuple of float
        Figure size (inches).
    dpi : int
        Resolution (dots per inch).

    Returns
    -------
    pathlib.Path
        ``path``.

    Raises
    ------
    InputError
        Unknown suffix, ``.mp4`` without ffmpeg, or a bad ``fps``.
    """
    path = Path(path)
    try:
        shown = display_indices(plan.t, fps)
    except InputError as exc:
        raise exc.with_context(field="fps", prefix_field=False) from None
    writer = _writer(path, float(fps))
    fig, draw = _scene(plan, shown, size, dpi)
    anim = animation.FuncAnimation(fig, draw, frames=len(shown), blit=False)
    rc = {"animation.ffmpeg_path": ffmpeg_exe()} if path.suffix.lower() == ".mp4" else {}
    with matplotlib.rc_context(rc), atomic_path(path) as tmp:
        if progress:
            from rich.progress import Progress

            with Progress(transient=True) as bar:
                task = bar.add_task(f"writing {path.name}", total=len(shown))
                anim.save(tmp, writer=writer, dpi=dpi,
                          progress_callback=lambda i, n: bar.update(task, completed=i + 1))
        else:
            anim.save(tmp, writer=writer, dpi=dpi)
    return path


def _scene(plan: Plan, shown: np.ndarray, size, dpi):
    """The animation's figure and its ``draw(k)`` for frame ``k`` (sample ``shown[k]``).

    Lengths are drawn in the workcell's length unit (``plan.workcell.units``); the
    caption (time and phase) is the figure's title, above the axes and their ticks.
    """
    wc = plan.workcell
    f = wc.units.length_factor                   # file unit -> m
    u = wc.units.length
    t = np.asarray(plan.t, dtype=float)

    polys = []
    for rp, tr in zip(wc.robots, plan.robots):
        m = rp.model
        polys.append(link_polylines(np.asarray(tr.frames)[shown], m.a, m.modified, m.X_tool,
                                    m.tool_length) / f)
    X_RP = np.asarray(plan.X_RP, dtype=float)[shown]
    obj = _object_lines(wc.object.shape, wc.object.size)                       # (k, 2, 3)
    obj_R = (np.einsum("nij,kpj->nkpi", X_RP[:, :3, :3], obj)
             + X_RP[:, None, None, :3, 3]) / f

    P = np.concatenate([p.reshape(-1, 3) for p in polys] + [obj_R.reshape(-1, 3)])
    lo, hi = P.min(axis=0), P.max(axis=0)
    c, half = (lo + hi) / 2, max(float(np.max(hi - lo)) / 2, 0.05 / f) * 1.05

    fig = Figure(figsize=size, dpi=dpi)
    FigureCanvasAgg(fig)
    ax = fig.add_subplot(projection="3d")
    ax.set_xlim(c[0] - half, c[0] + half)
    ax.set_ylim(c[1] - half, c[1] + half)
    ax.set_zlim(c[2] - half, c[2] + half)
    ax.set_box_aspect((1, 1, 1))
    ax.set_xlabel(f"x [{u}]")
    ax.set_ylabel(f"y [{u}]")
    ax.set_zlabel(f"z [{u}]")
    colors = [rp.color or PALETTE[i % len(PALETTE)] for i, rp in enumerate(wc.robots)]
    arms = [ax.plot([], [], [], "-o", lw=4, ms=4, color=col, label=rp.name)[0]
            for rp, col in zip(wc.robots, colors)]
    obj_lines = [ax.plot([], [], [], color="#8a6a30", lw=1.5)[0] for _ in range(len(obj))]
    if wc.floor_z is not None:
        gx, gy = np.meshgrid(np.linspace(c[0] - half, c[0] + half, 2),
                             np.linspace(c[1] - half, c[1] + half, 2))
        ax.plot_surface(gx, gy, np.full_like(gx, wc.floor_z / f), color="0.85", alpha=0.4)
    ax.legend(loc="upper left", fontsize="small")
    # the caption is the figure's title: in the 3D axes' corner it met the x tick labels
    label = fig.suptitle("", fontsize="small")
    starts = bin_starts(shown, len(t))      # a frame is red if any sample it stands for is
    statuses = [or_bins(tr.status, starts) for tr in plan.robots]

    def draw(k):
        for arm, poly, col, st in zip(arms, polys, colors, statuses):
            arm.set_data_3d(poly[k, :, 0], poly[k, :, 1], poly[k, :, 2])
            arm.set_color(RED if st[k] else col)
        for line, seg in zip(obj_lines, obj_R[k]):
            line.set_data_3d(seg[:, 0], seg[:, 1], seg[:, 2])
        i = shown[k]
        label.set_text(f"t = {t[i]:.2f} s  {PHASE_LABELS[PHASES[plan.phase[i]]]}")
        return arms + obj_lines + [label]

    return fig, draw
