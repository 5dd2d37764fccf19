"""Every output file of a plan in one call: what ``coopsim run`` writes.

:func:`coopsim.write_exports` writes the three data files (``trajectory.csv``,
``plan.json``, ``joints.npz``); :func:`write_outputs` writes those plus the plots, the
drive signals, the 3D viewer and, on request, an animation.
"""

from __future__ import annotations

import shutil
from pathlib import Path


#: Rough bytes per sample written by the default outputs, per robot joint and per
#: sample (trajectory.csv ~16 B a joint, plan.json ~44, joints.npz ~32 before
#: compression, drives.csv ~45), plus a fixed part per sample (time, phase, object pose
#: in three files). An over-estimate: the check refuses only when the disk is clearly
#: too small.
_BYTES_PER_JOINT_SAMPLE = 140
_BYTES_PER_SAMPLE = 600
#: The viewer, the plots and an animation: bounded by their own display rates.
_FIXED_BYTES = 4_000_000
_ANIMATION_BYTES = 40_000_000


def estimate_output_bytes(n_samples: int, n_joints: int, gif: bool = False,
                          mp4: bool = False, outputs=None, n_out: int | None = None) -> int:
    """Rough size (bytes) of ``coopsim run``'s files for ``n_samples`` samples of robots
    with ``n_joints`` joints in all (``outputs``: names of :data:`OUTPUTS`; default:
    :data:`DEFAULT_OUTPUTS` plus the animations asked for); ``n_out``: the samples of
    the exports resampled by ``--rate-out`` (:data:`RESAMPLED_OUTPUTS`)."""
    if outputs is None:
        outputs = list(DEFAULT_OUTPUTS) + ["gif"] * gif + ["mp4"] * mp4
    data = [k for k in outputs if k in ("csv", "npz", "json", "drives", "ros")]
    per_sample = _BYTES_PER_SAMPLE + _BYTES_PER_JOINT_SAMPLE * n_joints
    n_out = n_samples if n_out is None else n_out
    # each data output about a quarter of the per-sample bytes
    samples = sum(n_out if k in RESAMPLED_OUTPUTS else n_samples for k in data)
    anim = sum(k in outputs for k in ("gif", "mp4"))
    return int(samples / 4 * per_sample + _FIXED_BYTES + anim * _ANIMATION_BYTES)


def _known_duration(task) -> float:
    """The task's duration as far as the file gives it (s): a lower bound, since
    automatic timings are found only by planning."""
    total = 0.0
    for ph in task.phases:
        for timing in (ph.timing, ph.approach_timing):
            if timing is not None and timing.Tf is not None:
                total += float(timing.Tf)
        for v in ph.vias:
            if v.timing is not None and v.timing.Tf is not None:
                total += float(v.timing.Tf)
    return total


def check_outputs_possible(gif: bool = False, mp4: bool = False, ros: bool = False) -> None:
    """Raise :class:`InputError` now for an output that would fail after planning: an
    ``.mp4`` without ffmpeg, ROS exports without the rosbags library."""
    if mp4:
        from coopsim.viz._ffmpeg import ffmpeg_exe
        ffmpeg_exe()
    if ros:
        from coopsim.fileio.ros import check_ros_possible
        check_ros_possible()


def output_folders(out_dir, outputs) -> list:
    """The folders inside ``out_dir`` that the writers of ``outputs`` create."""
    if "ros" not in (outputs or ()):
        return []
    from coopsim.fileio.ros import ROS_DIR
    ros = Path(out_dir) / ROS_DIR
    return [ros, ros / "bag"]


def check_output_folders(out_dir, outputs) -> None:
    """Refuse (:class:`NotADirectoryError` naming it) before planning when a file stands
    where a writer of ``outputs`` makes a folder (``ros/``, ``ros/bag/``)."""
    for folder in output_folders(out_dir, outputs):
        if folder.exists() and not folder.is_dir():
            raise NotADirectoryError(20, "a file is in the way of a folder the outputs are "
                                     "written into", str(folder))


def check_rate_out(task, rate_out) -> None:
    """Raise :class:`InputError` before planning when ``--rate-out`` over the durations
    the task file gives already makes more samples than a resampled plan may have."""
    if rate_out is None:
        return
    from coopsim.errors import InputError
    from coopsim.planning.resample import MAX_RESAMPLED
    n = int(_known_duration(task) * float(rate_out)) + 1
    if n > MAX_RESAMPLED:
        raise InputError(f"{float(rate_out):g} samples/s over the {_known_duration(task):g} s "
                         f"the task file gives makes {n} samples, more than the limit of "
                         f"{MAX_RESAMPLED}", "--rate-out")


def check_disk_space(out_dir, task=None, plan=None, gif: bool = False,
                     mp4: bool = False, outputs=None, rate_out: float | None = None) -> int:
    """Refuse (:class:`OSError` naming ``out_dir``) when its file system clearly lacks
    the room for the outputs: the estimate (:func:`estimate_output_bytes`) of ``plan``'s
    size, or, before planning, of ``task``'s (the durations the file gives, at its rate);
    ``rate_out``: the rate of the resampled exports (``--rate-out``).

    Returns the estimate (bytes).
    """
    if plan is not None:
        n = plan.n_samples
        joints = sum(r.q.shape[1] for r in plan.robots)
    else:
        n = int(_known_duration(task) * task.rate) + 1
        joints = sum(rp.model.n for rp in task.workcell.robots)
    n_out = None
    if rate_out is not None:
        if plan is not None:
            span = float(plan.t[-1] - plan.t[0]) if n > 1 else 0.0
        else:
            span = _known_duration(task)
        n_out = int(span * float(rate_out)) + 2
    need = estimate_output_bytes(n, joints, gif, mp4, outputs, n_out)
    folder = Path(out_dir).absolute()
    while not folder.exists() and folder != folder.parent:   # `out_dir` may not exist yet
        folder = folder.parent
    try:
        free = shutil.disk_usage(folder).free
    except OSError:      # the folder check that follows names the problem
        return need
    if need > free:
        raise OSError(28, f"not enough disk space: the outputs need about {need / 1e6:.0f} MB, "
                          f"{free / 1e6:.0f} MB free", str(out_dir))
    return need


#: Every output ``coopsim run --outputs`` can select, with the files it writes.
OUTPUTS = {
    "csv": "trajectory.csv", "npz": "joints.npz", "json": "plan.json",
    "drives": "drives.csv", "plots": "joints.png, object.png", "view": "viewer.html",
    "gif": "animation.gif", "mp4": "animation.mp4",
    "ros": "ros/: <robot>_joint_trajectory.yaml, <robot>_joints.csv, bag/ (rosbag2)",
}
#: What ``coopsim run`` writes without ``--outputs``.
DEFAULT_OUTPUTS = ("csv", "npz", "json", "drives", "plots", "view")


def parse_outputs(text: str) -> tuple[str, ...]:
    """``--outputs`` text: names of :data:`OUTPUTS` separated by commas; ``default``
    stands for :data:`DEFAULT_OUTPUTS`, ``all`` for every one. Raises ``ValueError``
    naming an unknown one."""
    chosen = []
    for word in (w.strip().lower() for w in str(text).split(",")):
        if not word:
            continue
        names = DEFAULT_OUTPUTS if word == "default" else tuple(OUTPUTS) if word == "all" \
            else (word,)
        for name in names:
            if name not in OUTPUTS:
                raise ValueError(f"unknown output {word!r}: use {', '.join(OUTPUTS)}, "
                                 "default or all")
            if name not in chosen:
                chosen.append(name)
    if not chosen:
        raise ValueError("no output named (e.g. --outputs csv,json)")
    return tuple(chosen)


#: Outputs written from the plan resampled at ``rate_out`` (the others keep the plan's
#: own samples: plan.json is the plan itself, plots and viewer are bounded displays).
RESAMPLED_OUTPUTS = ("csv", "npz", "drives", "ros")


def _call(progress, stage, done, total):
    if progress is not None and callable(progress):
        progress(stage, done, total)


def write_outputs(plan, out_dir, view: bool = True, plots: bool = True,
                  drives: bool = True, gif: bool = False, mp4: bool = False,
                  progress=False, outputs=None, on_file=None,
                  rate_out: float | None = None, notes: list | None = None) -> list[Path]:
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
    progress : bool or callable
        ``True``: show a progress bar while encoding an animation. A callable is called
        as ``progress(stage, done, total)``: ``stage`` the file about to be written
        (``"trajectory.csv"``, ...; ``"done"`` at the end), ``done`` the files written so
        far, ``total`` their number.
    outputs : iterable of str, optional
        Names of :data:`OUTPUTS` to write instead of the flags above (which then do not
        count); e.g. ``("csv", "json")``.
    on_file : callable, optional
        ``on_file(name)`` is called before each file is written (progress display).
    rate_out : float, optional
        Samples per second of the exports for controllers (:data:`RESAMPLED_OUTPUTS`:
        trajectory.csv, joints.npz, drives.csv, ros/), resampled from the plan by
        :func:`coopsim.planning.resample.resample_plan` (quintic Hermite from ``q``,
        ``qd``, ``qdd``; the plan's values at every shared time). ``None``: the plan's
        own samples.
    notes : list, optional
        Lines worth telling the user are appended to it: a resampled joint beyond its
        speed or acceleration limit (:func:`coopsim.planning.resample.limit_excess`).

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
        An animation cannot be made (e.g. ``mp4`` without ffmpeg), or ROS exports without
        the rosbags library; nothing is written.
    """
    from coopsim.fileio.export import DATA_EXPORTS, write_exports

    if outputs is None:
        outputs = ["csv", "npz", "json"] + [k for k, on in (
            ("drives", drives), ("plots", plots), ("view", view), ("gif", gif),
            ("mp4", mp4)) if on]
    outputs = list(outputs)
    unknown = [k for k in outputs if k not in OUTPUTS]
    if unknown:
        raise ValueError(f"unknown outputs {unknown}: use {', '.join(OUTPUTS)}")
    plots, drives, view = ("plots" in outputs), ("drives" in outputs), ("view" in outputs)
    gif, mp4, ros = ("gif" in outputs), ("mp4" in outputs), ("ros" in outputs)
    if ros:
        from coopsim.fileio.ros import check_ros_possible
        check_ros_possible()
    ctl = plan       # what the controller exports are written from
    if rate_out is not None and any(k in outputs for k in RESAMPLED_OUTPUTS):
        from coopsim.planning.resample import resample_plan
        _call(progress, "resampling", 0, 1)
        ctl = resample_plan(plan, rate_out)
        if notes is not None and ctl is not plan:
            from coopsim.planning.resample import limit_excess
            notes.extend(limit_excess(ctl))
    files = {}       # name in out_dir -> writer(temporary path), in writing order
    for key in ("csv", "json", "npz"):
        if key in outputs:
            name, writer = DATA_EXPORTS[key]
            src = plan if key == "json" else ctl
            files[name] = lambda p, w=writer, src=src: w(src, p)
    if plots:
        try:
            from coopsim.viz.plots import plot_joints, plot_object
        except ImportError:   # matplotlib is a runtime dependency; a broken install only
            pass
        else:
            files["joints.png"] = lambda p: plot_joints(plan, p)
            files["object.png"] = lambda p: plot_object(plan, p)
    if drives and plan.dynamics is not None:
        from coopsim.dynamics.drives import write_drives_csv
        files["drives.csv"] = lambda p: write_drives_csv(ctl, p)
    if view:
        from coopsim.viz import write_viewer
        files["viewer.html"] = lambda p: write_viewer(plan, p)
    for flag, name in ((gif, "animation.gif"), (mp4, "animation.mp4")):
        if flag:
            from coopsim.viz.animation import write_animation
            # the temporary keeps the suffix, which selects the format
            files[name] = lambda p: write_animation(plan, p, progress=progress is True)
    bag = None
    if ros:
        from coopsim.fileio.ros import BAG_FILES, ROS_DIR, BagFiles, ros_writers
        for target, writer in ros_writers(ctl, Path(out_dir)).items():
            files[f"{ROS_DIR}/{target.name}"] = writer
        bag = BagFiles(ctl, Path(out_dir))
        for name in BAG_FILES:
            files[f"{ROS_DIR}/bag/{name}"] = bag.mover(name)
    total = len(files)
    count = [0]

    def on_each(name):
        if on_file:
            on_file(name)
        _call(progress, name, count[0], total)
        count[0] += 1
    try:
        done = write_exports(plan, Path(out_dir), files, data=(), progress=on_each)
    finally:
        if bag is not None:
            bag.cleanup()
    _call(progress, "done", total, total)
    return done
