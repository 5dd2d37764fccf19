"""A task file read once, and candidate tasks made from it with search offsets applied.

A :class:`TaskTemplate` holds the parsed task file (and its separate workcell file, if
any), the robot models loaded once, and the file's text (for ``best.yaml``). It is what
a search sends to its workers, once. :func:`candidate_data` applies one candidate's
offsets to a copy of the parsed data, in the file's own units, and
:func:`candidate_task` loads that data as :func:`coopsim.load_task` loads a file: a
candidate is exactly the task file edited by hand (relative via points follow a moved
object, absolute ones stay where they are).
"""

from __future__ import annotations

import copy
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from coopsim.errors import InputError
from coopsim.fileio.frames import frame_from_value
from coopsim.fileio.task_file import model_key, read_workcell_file, task_from_data
from coopsim.units import Units
from coopsim.fileio.yamlsrc import Source, load_yaml_text
from coopsim.planning.task import Task
from coopsim.spatial import matrices_from_euler


@dataclass(eq=False)
class TaskTemplate:
    """A task file ready to be varied.

    path : the task file as given
    text : its text
    data, source : the parsed YAML and where each field was written
    workcell_doc : ``(data, source, path)`` of a separate workcell file, else None
    workcell_path, workcell_text : that file's path and text (None without one)
    models : ``{task_file.model_key(...): RobotModel}``, loaded once
    task : the task as given (SI units), loaded once to validate the file
    """

    path: str
    text: str
    data: dict
    source: Source
    workcell_doc: tuple | None
    workcell_path: Path | None
    workcell_text: str | None
    models: dict
    task: Task

    @property
    def robot_names(self) -> list[str]:
        return self.task.workcell.robot_names

    @property
    def units(self) -> Units:
        """The task file's units (time, and lengths/angles outside the workcell)."""
        return Units.from_mapping(self.data.get("units"), "units", self.source.name)

    @property
    def workcell_units(self) -> Units:
        """Units of the workcell's values: its own ``units`` if it declares them."""
        return self.task.workcell.units

    def workcell_data(self, data=None, wdoc=None) -> dict:
        """The workcell mapping of ``data`` (or of a separate workcell file)."""
        data = self.data if data is None else data
        if isinstance(data.get("workcell"), str):
            return (self.workcell_doc if wdoc is None else wdoc)[0]
        return data["workcell"]


def load_template(path) -> TaskTemplate:
    """Read and validate a task file for a search (bad input: :class:`InputError`)."""
    p = Path(path)
    try:
        text = p.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise InputError("file not found", None, str(path)) from None
    except IsADirectoryError:
        raise InputError("is a directory, not a file", None, str(path)) from None
    except (OSError, UnicodeDecodeError) as exc:
        raise InputError(f"cannot read file: {exc}", None, str(path)) from None
    return template_from_text(text, str(path), p.resolve().parent)


def template_from_text(text: str, name: str = "<task>", base_dir=None) -> TaskTemplate:
    """:func:`load_template` of YAML text."""
    data, src = load_yaml_text(text, name, Path(base_dir) if base_dir else None)
    wdoc = wpath = wtext = None
    if isinstance(data, dict) and isinstance(data.get("workcell"), str):
        wdoc = read_workcell_file(data["workcell"], src)
        wpath = Path(wdoc[1].name)
        wtext = wpath.read_text(encoding="utf-8")
    task = task_from_data(data, src, workcell_doc=wdoc)   # validates, with file and line
    wsrc = src if wdoc is None else wdoc[1]
    wdata = data["workcell"] if wdoc is None else wdoc[0]
    # the models the task loaded, reused for every candidate
    models = {}
    for entry, rp in zip(wdata["robots"], task.workcell.robots):
        pkg = entry.get("package_dirs", wdata.get("package_dirs"))
        key = model_key(entry["model"], entry.get("base_link"), entry.get("tip_link"), pkg,
                        entry.get("geometry"))
        if key in models:
            continue
        if "ik" in entry or "max_accel" in entry:
            # this entry changed the model it names (solver, acceleration limits): keep the
            # model as its file gives it, for the other entries that name the same file
            from coopsim.fileio.model_file import load_model
            models[key] = load_model(entry["model"], entry.get("base_link"),
                                     entry.get("tip_link"), pkg, base_dir=wsrc.base_dir,
                                     geometry=entry.get("geometry"))
        else:
            models[key] = rp.model
    return TaskTemplate(name, text, data, src, wdoc, wpath, wtext, models, task)


def _frame_si(value, units: Units) -> np.ndarray:
    # the task file was loaded (and its frames checked) first: a rotation a little off
    # is there only with orthonormalize: true, so take its nearest rotation here too
    return frame_from_value(value, units, orthonormalize=True)


def _frame_file(X: np.ndarray, units: Units) -> list[list[float]]:
    """A 4x4 matrix in the file's length unit (a form every frame field accepts)."""
    M = np.array(X, dtype=float)
    M[:3, 3] /= units.length_factor
    return [[float(v) for v in row] for row in M]


def offset_transforms(variables, values, units: Units) -> dict:
    """The SI offsets of one candidate, grouped by what they move.

    Returns ``{("object", None): (d, R), ("base", robot): (d, R), ("grasp", robot): (d,
    None), ("duration_scale", None): k}`` for the targets the variables name: ``d`` a
    translation (m), ``R`` a rotation applied on the left (about the frame's origin, axes
    of R), ``k`` a factor.
    """
    L, A = units.length_factor, units.angle_factor
    acc: dict = {}
    for v, x in zip(variables, values):
        key = (v.target, v.robot)
        if v.target == "duration_scale":
            acc[key] = float(x)
            continue
        d, ang = acc.setdefault(key, (np.zeros(3), np.zeros(3)))   # ang: roll, pitch, yaw
        if v.field in ("x", "y", "z"):
            d["xyz".index(v.field)] += float(x) * L
        else:
            ang[("roll", "pitch", "yaw").index(v.field)] += float(x) * A
    out = {}
    for key, val in acc.items():
        if key[0] == "duration_scale":
            out[key] = val
            continue
        d, (roll, pitch, yaw) = val
        R = None
        if roll or pitch or yaw:
            R = matrices_from_euler(np.array([yaw, pitch, roll]), "ZYX")
        out[key] = (d, R)
    return out


def moved_frame(X: np.ndarray, d, R) -> np.ndarray:
    """``X`` translated by ``d`` and turned by ``R`` about its own origin (axes of the
    frame ``X`` is given in)."""
    Y = np.array(X, dtype=float)
    if R is not None:
        Y[:3, :3] = R @ Y[:3, :3]
    Y[:3, 3] = Y[:3, 3] + d
    return Y


def candidate_frames(template: TaskTemplate, variables, values) -> dict:
    """The frames a candidate changes (SI): ``{("object", None): X_RP0, ("base", robot):
    X_RB, ("grasp", robot): X_PT}``, and ``("duration_scale", None): k`` when varied."""
    wc = template.task.workcell
    offs = offset_transforms(variables, values, template.workcell_units)
    out = {}
    for (target, robot), val in offs.items():
        if target == "duration_scale":
            out[(target, robot)] = val
        elif target == "object":
            out[(target, robot)] = moved_frame(wc.object.X_RP0, *val)
        elif target == "base":
            out[(target, robot)] = moved_frame(wc.robot(robot).X_RB, *val)
        else:
            out[(target, robot)] = moved_frame(wc.robot(robot).X_PT, *val)
    return out


def _robot_entry(wdata: dict, name: str) -> dict:
    return next(r for r in wdata["robots"] if r.get("name") == name)


def candidate_data(template: TaskTemplate, variables, values):
    """A copy of the parsed task (and workcell file) with one candidate applied.

    Returns ``(data, workcell_doc)`` for :func:`coopsim.fileio.task_file.task_from_data`.
    Changed frames are written as 4x4 matrices in the file's units.
    """
    data = copy.deepcopy(template.data)
    wdoc = None
    if template.workcell_doc is not None:
        wd, ws, wp = template.workcell_doc
        wdoc = (copy.deepcopy(wd), ws, wp)
    wdata = template.workcell_data(data, wdoc)
    units = template.workcell_units
    for (target, robot), val in candidate_frames(template, variables, values).items():
        if target == "duration_scale":
            scale_timings(data.get("phases") or [], val)
        elif target == "object":
            wdata["object"]["pose"] = _frame_file(val, units)
        else:
            _robot_entry(wdata, robot)["base" if target == "base" else "grasp"] = \
                _frame_file(val, units)
    return data, wdoc


#: Timing fields multiplied by a duration scale k (times), and those divided by k
#: (speeds) or by k^2 (accelerations).
TIME_KEYS = ("duration", "approach_duration", "blend_time", "T1", "T2", "Tf")
SPEED_KEYS = ("v_max", "w_max")
ACCEL_KEYS = ("a_max", "alpha_max")


def timing_changes(phases: list, k: float) -> list[tuple[tuple, float]]:
    """The timings the phases give, scaled by ``k``: ``[(path, new value)]`` with
    ``path`` the keys from the phase list down to the number (``(0, "home",
    "duration")``). Times are multiplied by ``k``, speed limits divided by it,
    acceleration limits by its square, so the motions keep their shape."""
    out = []

    def block(t, path):
        if not isinstance(t, dict):
            return
        for key, val in t.items():
            if not isinstance(val, (int, float)) or isinstance(val, bool):
                continue
            if key in TIME_KEYS:
                out.append((path + (key,), val * k))
            elif key in SPEED_KEYS:
                out.append((path + (key,), val / k))
            elif key in ACCEL_KEYS:
                out.append((path + (key,), val / (k * k)))

    for i, ph in enumerate(phases):
        if not isinstance(ph, dict):
            continue
        for kind, body in ph.items():
            if not isinstance(body, dict):
                continue
            p = (i, kind)
            block(body, p)                   # duration, approach_duration, blend_time
            for key in ("timing", "approach_timing"):
                block(body.get(key), p + (key,))
            for j, via in enumerate(body.get("vias") or []):
                if isinstance(via, dict):
                    block(via, p + ("vias", j))
                    block(via.get("timing"), p + ("vias", j, "timing"))
    return out


def scale_timings(phases: list, k: float) -> None:
    """Scale every timing the phases give by ``k``, in place (:func:`timing_changes`)."""
    for path, new in timing_changes(phases, k):
        node = phases
        for key in path[:-1]:
            node = node[key]
        node[path[-1]] = new


def candidate_task(template: TaskTemplate, variables, values, rate: float | None = None) -> Task:
    """The task of one candidate; ``rate`` (samples/s) replaces the file's when given."""
    data, wdoc = candidate_data(template, variables, values)
    if rate is not None:
        data["rate"] = float(rate)
    return task_from_data(data, template.source, models=template.models, workcell_doc=wdoc)
