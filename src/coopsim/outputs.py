"""Every output file of a plan in one call: what ``coopsim run`` writes.

:func:`coopsim.write_exports` writes the three data files (``trajectory.csv``,
``plan.json``, ``joints.npz``); :func:`write_outputs` writes those plus the plots, the
drive signals, the 3D viewer and, on request, an animation.
"""

from __future__ import annotations

from pathlib import Path

from coopsim.fileio.export import write_exports
from coopsim.planning.plan import Plan


def write_outputs(plan: Plan, out_dir, view: bool = True, plots: bool = True,
                  drives: bool = True, gif: bool = False, mp4: bool = False,
                  progress: bool = False) -> list[Path]:
    """Write all outputs of ``plan`` into ``out_dir``, every file whole or none at all.

    Parameters
    ----------
    plan : Plan
        A planned task (:func:`coopsim.plan_task`).
    out_dir : str or os.PathLike
        Output folder, created if missing.
    view : bool
        Write ``viewer.html`` (the self-contained 3D viewer).
    plots : bool
        Write ``joints.png`` and ``object.png`` (needs matplotlib).
    drives : bool
        Write ``drives.csv`` (encoder counts, motor speed and torque per joint) when the
        plan has dynamics.
    gif, mp4 : bool
        Also write ``animation.gif`` / ``animation.mp4`` (the latter needs ffmpeg).
    progress : bool
        Show a progress bar while encoding an animation.

    Returns
    -------
    list of pathlib.Path
        The files written: ``trajectory.csv``, ``plan.json``, ``joints.npz`` (see
        :func:`coopsim.fileio.export.write_exports`) and the optional ones above.

    Raises
    ------
    OSError
        ``out_dir`` cannot be created or written (the error names the file).
    InputError
        An animation cannot be made (e.g. ``mp4`` without ffmpeg); nothing is written.
    """
    extra = {}
    if plots:
        try:
            from coopsim.viz.plots import plot_joints, plot_object
        except ImportError:   # matplotlib is a runtime dependency; a broken install only
            pass
        else:
            extra["joints.png"] = lambda p: plot_joints(plan, p)
            extra["object.png"] = lambda p: plot_object(plan, p)
    if drives and plan.dynamics is not None:
        from coopsim.dynamics.drives import write_drives_csv
        extra["drives.csv"] = lambda p: write_drives_csv(plan, p)
    if view:
        from coopsim.viz import write_viewer
        extra["viewer.html"] = lambda p: write_viewer(plan, p)
    for flag, name in ((gif, "animation.gif"), (mp4, "animation.mp4")):
        if flag:
            from coopsim.viz.animation import write_animation
            # the temporary keeps the suffix, which selects the format
            extra[name] = lambda p: write_animation(plan, p, progress=progress)
    return write_exports(plan, Path(out_dir), extra)
