"""Task files (YAML): a workcell (the paper's Table 2) and the phases of a task.

Structure is checked with pydantic (unknown keys, missing fields, types); values are
converted from the file's declared units to SI on load; frames are validated (a
reflection is rejected with the field that holds it). Every problem is a one-line
:class:`InputError` naming the file, the field path and the line.
The format is documented in docs/task-format.md.
"""

from __future__ import annotations

import math
import re
from contextvars import ContextVar
from pathlib import Path
from typing import Literal

import numpy as np
from pydantic import BaseModel, ConfigDict, StrictBool, ValidationError

from coopsim.errors import InputError
from coopsim.fileio._paths import is_file
from coopsim.fileio.frames import frame_from_value
from coopsim.fileio.model_file import inertia_from_value, load_model
from coopsim.units import Units
from coopsim.fileio.yamlsrc import (Number, Source, check_name, check_number, join, load_yaml,
                                    load_yaml_text, pydantic_to_input_error)
from coopsim.planning.task import DEFAULT_APPROACH, Phase, PhaseTiming, Task, ViaSpec
from coopsim.planning.task import MAX_SAMPLES as _MAX_SAMPLES
from coopsim.planning.workcell import Obstacle, ObjectSpec, RobotPlacement, Workcell
from coopsim.spatial import matrices_from_axis_angle
from coopsim.trajectory.path import MAX_TURN, CartesianPath, ViaPoint
from coopsim.trajectory.timelaw import Timing

class _S(BaseModel):
    model_config = ConfigDict(extra="forbid", arbitrary_types_allowed=True)


class RobotEntry(_S):
    name: str
    model: str
    base_link: str | None = None       # URDF models: the chain's ends
    tip_link: str | None = None
    package_dirs: list[str] | None = None
    geometry: str | None = None        # URDF models: geometry side file (docs/urdf.md)
    ik: Literal["auto", "opw", "ur", "numeric"] | None = None   # IK solver choice
    base: object
    grasp: object
    home: list[Number]
    start: list[Number] | None = None
    color: str | None = None
    # acceleration limits replacing the model's (a URDF has none): one for every joint,
    # or one per joint (null: the model's)
    max_accel: Number | list[Number | None] | None = None


class ObjectEntry(_S):
    name: str = "object"
    shape: Literal["box", "plate", "cylinder", "mesh"]
    size: list[Number] | None = None
    mass: Number | None = None
    inertia: object = None     # checked by inertia_from_value
    com: list[Number] | None = None
    pose: object = None
    mesh: str | None = None              # shape: mesh: the file, relative to the task file
    scale: Number | list[Number] | None = None
    density: Number | None = None        # mass per volume, in the file's units


class ObstacleEntry(_S):
    name: str
    pose: object = None
    size: list[Number] | None = None
    mesh: str | None = None
    scale: Number | list[Number] | None = None


class WorkcellEntry(_S):
    name: str | None = None
    units: dict | None = None
    gravity: list[Number] | None = None
    floor_z: Number | None = 0.0
    robots: list[RobotEntry]
    object: ObjectEntry
    package_dirs: list[str] | None = None   # package:// folders of URDF models
    obstacles: list[ObstacleEntry] = []


class TimingEntry(_S):
    T1: Number | None = None
    T2: Number | None = None
    Tf: Number | None = None
    duration: Number | None = None
    accel_fraction: Number | None = None
    v_max: Number | None = None
    a_max: Number | None = None
    w_max: Number | None = None
    alpha_max: Number | None = None


class ViaEntry(_S):
    name: str | None = None
    pose: object = None
    translate: list[Number] | None = None
    rotate: dict | None = None          # {axis: [x, y, z], angle: a}
    timing: TimingEntry | None = None
    duration: Number | None = None


class PhaseEntry(_S):
    home: dict | None = None
    single: dict | None = None
    cooperation: dict | None = None
    release: dict | None = None
    retreat: dict | None = None
    # `return` is a Python keyword: accepted through an alias
    return_: dict | None = None
    model_config = ConfigDict(extra="forbid", populate_by_name=True)


class TaskEntry(_S):
    name: str | None = None
    units: dict | None = None
    rate: Number = 100.0
    leader: str | None = None
    speed_fraction: Number | None = None
    torque_fraction: Number | None = None
    manipulability_min: Number = 1e-4
    orthonormalize: StrictBool = False     # rotation matrices a little off: the nearest rotation
    workcell: object
    phases: list[dict]


#: Dwell of the ``release`` phase when no duration is given (s, whatever the file's unit).
DEFAULT_RELEASE = 0.5
#: Share of a ``duration`` spent accelerating (and decelerating) when none is given.
DEFAULT_ACCEL_FRACTION = 0.25
#: Highest accepted ``rate`` (samples per second).
MAX_RATE = 100_000.0
#: Lowest accepted ``rate`` (samples per second): phase durations are rounded up to
#: whole samples, so a slower rate would stretch them past recognition.
MIN_RATE = 1.0
#: Most samples a task may ask for (:data:`coopsim.planning.task.MAX_SAMPLES`): the loader
#: checks the durations the file gives, the planner the automatic ones too.
MAX_SAMPLES = _MAX_SAMPLES
#: A viewer colour.
_COLOR = re.compile(r"#[0-9a-fA-F]{6}")
#: Limits of a via point, as the trajectory layer names them (``vias[k].a_max``).
_LIMIT_FIELD = re.compile(r"(vias\[\d+\])\.(v_max|a_max|w_max|alpha_max)$")
_EXCLUSIVE_TIMING = "give either times (T1, T2, Tf) or duration, or limits, not both"

PHASE_KINDS = ("home", "single", "cooperation", "release", "retreat", "return")
_PHASE_KEYS = {
    "home": {"duration", "timing", "accel_fraction", "time_scaling"},
    "single": {"duration", "timing", "accel_fraction", "approach", "approach_duration",
               "approach_timing", "time_scaling", "approach_time_scaling"},
    "cooperation": {"vias", "mode", "rotation", "convention", "blend_time", "time_scaling",
                    "blend_radius"},
    "release": {"duration"},
    "retreat": {"distance", "duration", "timing", "accel_fraction", "time_scaling"},
    "return": {"duration", "timing", "accel_fraction", "time_scaling"},
}
#: Values of ``time_scaling`` (see coopsim.planning.timescale).
TIME_SCALING = ("fit", "optimal")
#: A relative ``rotate`` of this angle (rad) or more keeps its angle and direction (the
#: path turns as written; below it, the shortest rotation is the same turn).
HALF_TURN = math.pi - 1e-9
#: Speed fraction of the automatic joint-move timing when the file gives none.
DEFAULT_SPEED_FRACTION = 0.5


def _finite(value, src: Source, path: str, positive=False, nonneg=False) -> float:
    try:
        v = check_number(value)
    except ValueError as exc:
        raise src.error(str(exc), path) from None
    if positive and v <= 0:
        raise src.error(f"must be positive, got {value!r}", path)
    if nonneg and v < 0:
        raise src.error(f"must not be negative, got {value!r}", path)
    return v


def _name(value, src: Source, path: str, column: bool = False):
    """A name (:func:`check_name`), or None when not given."""
    if value is None:
        return None
    try:
        return check_name(value, column)
    except ValueError as exc:
        raise src.error(str(exc), path) from None


def _units(value, src: Source, path: str) -> Units:
    """Declared units; an error names the line of the bad unit."""
    try:
        return Units.from_mapping(value, path, src.name)
    except InputError as exc:
        raise src.error(exc.message, exc.field or path) from None


def _vector(value, n, src, path, what="values") -> np.ndarray:
    if not isinstance(value, (list, tuple)) or len(value) != n:
        got = f"{len(value)} values" if isinstance(value, (list, tuple)) else repr(value)
        raise src.error(f"expected {n} {what}, got {got}", path)
    return np.array([_finite(v, src, join(path, i)) for i, v in enumerate(value)])


#: The task file's ``orthonormalize`` while it is read (frames of its workcell file too).
_ORTHONORMALIZE: ContextVar[bool] = ContextVar("orthonormalize", default=False)


def _frame(value, units: Units, src: Source, path: str, required=True) -> np.ndarray:
    if value is None and required:
        raise src.error("missing required field", path)

    def repaired(err):
        import warnings
        from coopsim.fileio.frames import FrameWarning
        warnings.warn(f"{src.name}:{src.line(path)}: {path}: rotation not orthonormal "
                      f"(|R^T R - I| = {err:.2g}): replaced by the nearest rotation "
                      "(orthonormalize: true)", FrameWarning, stacklevel=2)
    try:
        return frame_from_value(value, units, _ORTHONORMALIZE.get(), repaired)
    except InputError as exc:
        raise src.wrap(exc, path) from None


def _accel_fraction(value, src: Source, path: str) -> float:
    """``accel_fraction`` of a ``duration``: within [0, 0.5] (T1 <= T2)."""
    if value is None:
        return DEFAULT_ACCEL_FRACTION
    frac = _finite(value, src, path)
    if not 0 <= frac <= 0.5:
        raise src.error(f"accel_fraction must be within [0, 0.5], got {frac:g}", path)
    return frac


def _timing(entry: dict | None, src: Source, path: str, units: Units,
            duration_key: str = "duration", timing_key: str = "timing",
            fraction_key: str | None = "accel_fraction") -> PhaseTiming:
    """Phase timing from ``duration`` (+ ``accel_fraction``) or ``timing: {T1, T2, Tf}``.

    The keys are named by the caller (``approach_duration``/``approach_timing`` for the
    straight line of a ``single`` phase), so that errors name the field as written.
    Neither given: automatic timing (``PhaseTiming()``).
    """
    entry = entry or {}
    tf = entry.get(timing_key)
    T = units.time_factor
    tp = join(path, timing_key)
    if fraction_key is not None and fraction_key in entry and duration_key not in entry:
        raise src.error(f"{fraction_key} is only used with {duration_key}",
                        join(path, fraction_key))
    if tf is not None:
        if duration_key in entry:
            raise src.error(f"give either {duration_key} or {timing_key}, not both", tp)
        if not isinstance(tf, dict):
            raise src.error(f"{timing_key} must be a mapping {{T1, T2, Tf}}", tp)
        for key in tf:
            if key not in ("T1", "T2", "Tf"):
                raise src.error("unknown field (use T1, T2, Tf)", join(tp, key))
        return _explicit_times(tf, src, tp, T)
    if duration_key in entry:
        D = _finite(entry[duration_key], src, join(path, duration_key), nonneg=True) * T
        frac = (DEFAULT_ACCEL_FRACTION if fraction_key is None else
                _accel_fraction(entry.get(fraction_key), src, join(path, fraction_key)))
        return PhaseTiming.from_duration(D, frac)
    return PhaseTiming()


def _explicit_times(tf: dict, src: Source, path: str, T: float) -> PhaseTiming:
    """``{T1, T2, Tf}`` (all three required, non-negative, in order) -> SI timing."""
    for key in ("T1", "T2", "Tf"):
        if key not in tf:
            raise src.error("missing required field", join(path, key))
    T1, T2, Tf = (_finite(tf[k], src, join(path, k), nonneg=True) * T for k in ("T1", "T2", "Tf"))
    _check_order(T1, T2, Tf, src, path)
    return PhaseTiming(T1, T2, Tf)


def _check_order(T1, T2, Tf, src, path):
    if Tf <= 0:
        raise src.error(f"Tf must be positive, got {Tf:g}", join(path, "Tf"))
    if T1 > T2:
        raise src.error(f"timing out of order: T1 ({T1:g}) must not exceed T2 ({T2:g})",
                        join(path, "T1"))
    if T2 > Tf:
        raise src.error(f"timing out of order: T2 ({T2:g}) must not exceed Tf ({Tf:g})",
                        join(path, "T2"))


def _check_extent(size_m, given, src, where) -> None:
    """A shape's sizes (m) within :data:`~coopsim.fileio.mesh_file.MAX_EXTENT`, as a mesh
    file's extent is: larger is no workcell's part or fixture, and the distance solver
    (coal's GJK / EPA) has crashed the process on a cylinder 10,000 km long."""
    from coopsim.fileio.mesh_file import MAX_EXTENT
    if np.any(np.asarray(size_m) > MAX_EXTENT):
        raise src.error(f"sizes must be at most {MAX_EXTENT:g} m, got {given}", where)


def shape_inertia(shape: str, size, mass: float) -> np.ndarray:
    """Inertia about the centre of a uniform solid of the given shape (SI)."""
    if shape in ("box", "plate"):
        lx, ly, lz = size
        return mass / 12.0 * np.diag([ly ** 2 + lz ** 2, lx ** 2 + lz ** 2, lx ** 2 + ly ** 2])
    r, h = size
    ixx = mass * (3 * r ** 2 + h ** 2) / 12.0
    return np.diag([ixx, ixx, mass * r ** 2 / 2.0])


def _mesh(file, scale, units, src, path):
    """A mesh file of the object or an obstacle at ``path``: a closed solid (SI)."""
    from coopsim.fileio.mesh_file import load_mesh
    if scale is not None:
        vals = scale if isinstance(scale, list) else [scale]
        sc = _vector(vals, len(vals), src, join(path, "scale"), "scale factors")
        if len(vals) not in (1, 3) or np.any(sc <= 0):
            raise src.error(f"scale must be one positive number or three, got {scale}",
                            join(path, "scale"))
        scale = sc if len(vals) == 3 else float(sc[0])

    def fail(message):
        raise src.error(message, join(path, "mesh"))
    return load_mesh(file, src.base_dir, units.length_factor, scale, fail)


def _object(o, units, src, op) -> ObjectSpec:
    """The object entry: a box, plate, cylinder (size) or a mesh file."""
    L = units.length_factor
    mass = None
    if o.mass is not None:
        mass = _finite(o.mass, src, join(op, "mass"))
        if mass <= 0:
            raise src.error(f"mass must be positive, got {o.mass}", join(op, "mass"))
        mass *= units.mass_factor
    X_RP0 = _frame(o.pose, units, src, join(op, "pose"), required=False)
    if o.shape == "mesh":
        if o.mesh is None:
            raise src.error("a mesh object needs mesh: <file>", join(op, "mesh"))
        if o.size is not None:
            raise src.error("a mesh object takes its size from the mesh: remove size",
                            join(op, "size"))
        if (mass is None) == (o.density is None):
            raise src.error("a mesh object needs mass or density (one of them)",
                            join(op, "mass" if mass is not None else "density"))
        solid = _mesh(o.mesh, o.scale, units, src, op)
        if mass is None:
            rho = _finite(o.density, src, join(op, "density"))
            if rho <= 0:
                raise src.error(f"density must be positive, got {o.density}",
                                join(op, "density"))
            mass = rho * units.mass_factor / L ** 3 * solid.volume
        # a uniform solid of that mass: the mesh's inertia scaled by its density
        inertia = (solid.inertia * (mass / solid.volume) if o.inertia is None else
                   inertia_from_value(o.inertia, units, src, join(op, "inertia"),
                                      definite=True))
        com = solid.com if o.com is None else _vector(o.com, 3, src, join(op, "com")) * L
        m = solid.shape
        return ObjectSpec(o.name, mass, inertia, "mesh", m.upper - m.lower, X_RP0, com, m)
    for key in ("mesh", "scale", "density"):
        if getattr(o, key) is not None:
            raise src.error(f"{key} applies to shape: mesh only", join(op, key))
    if mass is None:
        raise src.error("missing required field", join(op, "mass"))
    if o.size is None:
        raise src.error(f"missing required field (a {o.shape} needs its size)",
                        join(op, "size"))
    nsize = 2 if o.shape == "cylinder" else 3
    size = _vector(o.size, nsize, src, join(op, "size"),
                   "sizes ([radius, length])" if o.shape == "cylinder" else "sizes ([lx, ly, lz])")
    if np.any(size <= 0):
        raise src.error(f"sizes must be positive, got {o.size}", join(op, "size"))
    size = size * L
    _check_extent(size, o.size, src, join(op, "size"))
    inertia = (shape_inertia(o.shape, size, mass) if o.inertia is None else
               inertia_from_value(o.inertia, units, src, join(op, "inertia"), definite=True))
    com = np.zeros(3) if o.com is None else _vector(o.com, 3, src, join(op, "com")) * L
    return ObjectSpec(o.name, mass, inertia, o.shape, size, X_RP0, com)


def _joint_vector(value, model, units, src, path) -> np.ndarray:
    v = _vector(value, model.n, src, path, f"joint values (the model {model.name!r} has "
                f"{model.n} joints)")
    fac = np.where(model.is_revolute, units.angle_factor, units.length_factor)
    return v * fac


def _with_max_accel(model, value, units: Units, src: Source, path: str):
    """``model`` with the acceleration limits of a robot entry's ``max_accel``: one number
    for every joint or one per joint (``null``: the model's own), in the file's angle
    (length, for a prismatic joint) unit per time unit squared."""
    import dataclasses
    vals = value if isinstance(value, list) else [value] * model.n
    if isinstance(value, list) and len(value) != model.n:
        raise src.error(f"expected one number or {model.n} values (the model "
                        f"{model.name!r} has {model.n} joints), got {len(value)} values", path)
    fac = (np.where(model.is_revolute, units.angle_factor, units.length_factor)
           / units.time_factor ** 2)
    qdd = np.array(model.qdd_max, dtype=float)
    for k, v in enumerate(vals):
        if v is not None:
            qp = join(path, k) if isinstance(value, list) else path
            qdd[k] = _finite(v, src, qp, positive=True) * fac[k]
    return dataclasses.replace(model, qdd_max=qdd,
                               extras={k: v for k, v in model.extras.items() if k != "_cache"})


def _check_accel_limits(phases: list[Phase], wc: Workcell, src: Source, wpath: str,
                        wsrc: Source) -> None:
    """``time_scaling`` needs every joint's acceleration limit: without one the time
    scaling would let a joint's speed jump (and the plan would show DISCONTINUITY). One
    line naming the robot, its joints without ``max_accel`` and how to give them."""
    scaled = [(i, key) for i, ph in enumerate(phases)
              for key in ("time_scaling", "approach_time_scaling") if getattr(ph, key, None)]
    if not scaled:
        return
    i, key = scaled[0]
    u = wc.units
    for k, rp in enumerate(wc.robots):
        m = rp.model
        missing = [nm for nm, a in zip(m.joint_names, m.qdd_max) if not np.isfinite(a)]
        if not missing:
            continue
        entry = join(join(wpath, "robots"), k) if wpath else f"robots[{k}]"
        where = "" if wsrc is src else f" of {Path(wsrc.name).name}"
        urdf = " (a URDF gives no acceleration limits)" if m.is_chain else ""
        raise src.error(
            f"{key} needs an acceleration limit for every joint, and robot {rp.name!r} "
            f"(model {m.name!r}) has none for {', '.join(missing)}{urdf}: give max_accel in "
            f"{entry}{where} (one value for every joint, or a list, in {u.angle}/{u.time}^2; "
            f"{u.length}/{u.time}^2 for a prismatic joint), or in the model file",
            join(join("phases", i), join(phases[i].kind, key)))


def model_key(model: str, base_link=None, tip_link=None, package_dirs=None,
              geometry=None) -> tuple:
    """What identifies a robot entry's model: the model as written, the URDF chain's
    ends, package folders and geometry side file (see :func:`workcell_from_data`'s
    ``models``)."""
    key = (model, base_link, tip_link,
           None if package_dirs is None else tuple(str(p) for p in package_dirs))
    return key if geometry is None else (*key, str(geometry))


def workcell_from_data(data, src: Source, units: Units, path: str = "workcell",
                       models: dict | None = None) -> Workcell:
    """The workcell of ``data`` (SI units).

    ``models`` maps :func:`model_key` of a robot entry (its ``model`` as written, and
    for URDF models the chain's ends and package folders) to an already loaded
    :class:`~coopsim.robots.model.RobotModel`, used instead of loading it again (a
    layout search rebuilds the same workcell thousands of times).
    """
    if not isinstance(data, dict):
        raise src.error("expected a mapping with robots and object", path)
    try:
        w = WorkcellEntry.model_validate(data)
    except ValidationError as exc:
        raise pydantic_to_input_error(exc, src, path) from None
    if w.units is not None:
        units = _units(w.units, src, join(path, "units"))
    L = units.length_factor
    if len(w.robots) < 1:
        raise src.error("a workcell needs at least one robot", join(path, "robots"))
    robots, names = [], set()
    for i, r in enumerate(w.robots):
        p = join(join(path, "robots"), i)
        _name(r.name, src, join(p, "name"), column=True)
        if r.name in names:
            raise src.error(f"duplicate robot name {r.name!r}", join(p, "name"))
        names.add(r.name)
        try:
            pkg = r.package_dirs if r.package_dirs is not None else w.package_dirs
            if r.geometry is not None:      # the side file of a URDF's link capsules
                g = Path(r.geometry)
                g = g if g.is_absolute() or src.base_dir is None else Path(src.base_dir) / g
                if not is_file(g):
                    raise src.error(f"geometry file {str(g)!r} not found",
                                    join(p, "geometry"))
            key = model_key(r.model, r.base_link, r.tip_link, pkg, r.geometry)
            model = (models[key] if models is not None and key in models
                     else load_model(r.model, r.base_link, r.tip_link, pkg,
                                     base_dir=src.base_dir, geometry=r.geometry))
        except InputError as exc:
            if exc.source is None:
                raise src.error(exc.message, join(p, "model")) from None
            if exc.line is None:    # the model file itself: missing, a directory, too big
                raise src.error(f"model file {exc.source}: {exc.message}",
                                join(p, "model")) from None
            raise
        if r.ik is not None:
            import dataclasses
            model = dataclasses.replace(model, ik_solver="" if r.ik == "auto" else r.ik,
                                        extras={k: v for k, v in model.extras.items()
                                                if k != "_cache"})
            if model.ik_solver in ("opw", "ur"):
                from coopsim.robots.ik_6r import analytic_family
                if analytic_family(model, model.ik_solver) is None:
                    raise src.error(f"ik: {model.ik_solver}: the model {model.name!r} does "
                                    f"not have that structure (use auto or numeric)",
                                    join(p, "ik"))
        if r.max_accel is not None:
            model = _with_max_accel(model, r.max_accel, units, src, join(p, "max_accel"))
        X_RB = _frame(r.base, units, src, join(p, "base"))
        X_PT = _frame(r.grasp, units, src, join(p, "grasp"))
        q_home = _joint_vector(r.home, model, units, src, join(p, "home"))
        q_start = q_home if r.start is None else _joint_vector(r.start, model, units, src,
                                                               join(p, "start"))
        for nm, qv in (("home", q_home), ("start", q_start)):
            bad = (qv < model.q_min - 1e-9) | (qv > model.q_max + 1e-9)
            if np.any(bad):
                k = int(np.argmax(bad))
                f = units.angle_factor if model.is_revolute[k] else L
                raise src.error(
                    f"joint {k + 1} ({model.joint_names[k]}) = {qv[k] / f:g} is outside its "
                    f"limits [{model.q_min[k] / f:g}, {model.q_max[k] / f:g}]",
                    join(join(p, nm), k))
        if r.color is not None and not _COLOR.fullmatch(r.color):
            raise src.error(f"color must be '#rrggbb' (# and 6 hex digits), got {r.color!r}",
                            join(p, "color"))
        robots.append(RobotPlacement(r.name, model, X_RB, X_PT, q_home, q_start, r.color))
    o = w.object
    op = join(path, "object")
    _name(o.name, src, join(op, "name"))
    _name(w.name, src, join(path, "name"))
    obj = _object(o, units, src, op)
    obstacles = []
    for i, ob in enumerate(w.obstacles):
        p = join(join(path, "obstacles"), i)
        _name(ob.name, src, join(p, "name"))
        X_RO = _frame(ob.pose, units, src, join(p, "pose"), False)
        if (ob.mesh is None) == (ob.size is None):
            raise src.error("give an obstacle either size (a box) or mesh (a mesh file)",
                            join(p, "mesh" if ob.mesh is not None else "size"))
        if ob.mesh is not None:
            solid = _mesh(ob.mesh, ob.scale, units, src, p)
            m = solid.shape
            obstacles.append(Obstacle(ob.name, X_RO, (m.upper - m.lower) / 2.0, m))
            continue
        if ob.scale is not None:
            raise src.error("scale applies to a mesh obstacle only", join(p, "scale"))
        sz = _vector(ob.size, 3, src, join(p, "size"), "sizes ([lx, ly, lz])")
        if np.any(sz <= 0):
            raise src.error(f"sizes must be positive, got {ob.size}", join(p, "size"))
        _check_extent(sz * L, ob.size, src, join(p, "size"))
        obstacles.append(Obstacle(ob.name, X_RO, sz * L / 2.0))
    g = (np.array([0.0, 0.0, -9.81]) if w.gravity is None else
         _vector(w.gravity, 3, src, join(path, "gravity")) * L / units.time_factor ** 2)
    floor = None if w.floor_z is None else _finite(w.floor_z, src, join(path, "floor_z")) * L
    return Workcell(w.name or Path(src.name).stem, robots, obj, g, floor, obstacles, units,
                    src.name)


def _time_scaling(body: dict, key: str, timing_keys, src: Source, path: str) -> str | None:
    """``time_scaling`` / ``approach_time_scaling``: fit or optimal, never with a timing
    of the same motion."""
    if key not in body:
        return None
    val = body[key]
    if val not in TIME_SCALING:
        raise src.error(f"{key} must be one of {', '.join(TIME_SCALING)}, got {val!r}",
                        join(path, key))
    for tk in timing_keys:
        if tk in body:
            raise src.error(f"{tk} and {key} both time this motion ({join(path, tk)} and "
                            f"{join(path, key)}): give one of them", join(path, tk))
    return val


def _via(entry, prev_X, units, src, path, scaled: str | None = None) -> ViaSpec:
    if not isinstance(entry, dict):
        raise src.error("a via point must be a mapping (pose or translate/rotate, timing)", path)
    try:
        v = ViaEntry.model_validate(entry)
    except ValidationError as exc:
        raise pydantic_to_input_error(exc, src, path) from None
    _name(v.name, src, join(path, "name"))
    if v.pose is not None and (v.translate is not None or v.rotate is not None):
        raise src.error("give either pose or translate/rotate, not both", path)
    if v.pose is not None:
        X = _frame(v.pose, units, src, join(path, "pose"))
        turn = None
    else:
        if v.translate is None and v.rotate is None:
            raise src.error("missing pose (or translate/rotate relative to the previous point)",
                            path)
        X = prev_X.copy()
        turn = None
        if v.rotate is not None:
            rp = join(path, "rotate")
            if set(v.rotate) - {"axis", "angle"} or "axis" not in v.rotate or "angle" not in v.rotate:
                raise src.error("rotate must be {axis: [x, y, z], angle: a}", rp)
            axis = _vector(v.rotate["axis"], 3, src, join(rp, "axis"))
            n = np.linalg.norm(axis)
            if n < 1e-12:
                raise src.error("rotation axis must not be zero", join(rp, "axis"))
            ang = _finite(v.rotate["angle"], src, join(rp, "angle")) * units.angle_factor
            if abs(ang) > MAX_TURN * (1 + 1e-12):
                raise src.error(f"angle {v.rotate['angle']:g} {units.angle} is more than ten "
                                "full turns", join(rp, "angle"))
            # rotate about an axis through the frame's origin, axis given in the reference
            X[:3, :3] = matrices_from_axis_angle(axis / n * ang) @ X[:3, :3]
            if abs(ang) >= HALF_TURN:   # the path turns as written, not the short way
                turn = axis / n * ang
        if v.translate is not None:
            X[:3, 3] += _vector(v.translate, 3, src, join(path, "translate")) * units.length_factor
    tim = None
    lim = {}
    if scaled is not None:
        for key in ("timing", "duration"):
            if getattr(v, key) is not None:
                raise src.error(f"{key} and time_scaling both time this segment "
                                f"({join(path, key)} and {scaled}): give one of them "
                                "(time_scaling times every segment)", join(path, key))
        return ViaSpec(X, None, name=v.name, turn=turn)
    if v.timing is not None and v.duration is not None:
        raise src.error("give either duration or timing, not both", path)
    if v.duration is not None:
        D = _finite(v.duration, src, join(path, "duration"), positive=True) * units.time_factor
        tim = PhaseTiming.from_duration(D)
    elif v.timing is not None:
        t = v.timing
        tp = join(path, "timing")
        given = [k for k in ("T1", "T2", "Tf", "duration", "v_max", "a_max", "w_max",
                             "alpha_max") if getattr(t, k) is not None]
        kinds = {"times" if k in ("T1", "T2", "Tf") else "limits" if k.endswith("_max")
                 else k for k in given}
        if len(kinds) > 1:
            # name the first field of the second kind written: the one that conflicts
            second = next(k for k in given if k not in ("T1", "T2", "Tf")) \
                if "times" in kinds else next(k for k in given if k.endswith("_max"))
            raise src.error(_EXCLUSIVE_TIMING, join(tp, second))
        if t.accel_fraction is not None and t.duration is None:
            raise src.error("accel_fraction is only used with duration",
                            join(tp, "accel_fraction"))
        if "times" in kinds:
            tim = _explicit_times({k: getattr(t, k) for k in ("T1", "T2", "Tf")
                                   if getattr(t, k) is not None}, src, tp, units.time_factor)
        elif t.duration is not None:
            tim = PhaseTiming.from_duration(
                _finite(t.duration, src, join(tp, "duration"), positive=True) * units.time_factor,
                _accel_fraction(t.accel_fraction, src, join(tp, "accel_fraction")))
        else:
            L, A, T = units.length_factor, units.angle_factor, units.time_factor
            for k, fac in (("v_max", L / T), ("a_max", L / T ** 2), ("w_max", A / T),
                           ("alpha_max", A / T ** 2)):
                val = getattr(t, k)
                if val is not None:
                    lim[k] = _finite(val, src, join(tp, k), positive=True) * fac
            if not lim:
                raise src.error("timing needs T1/T2/Tf, duration, or limits (v_max, a_max, "
                                "w_max, alpha_max)", tp)
    else:
        raise src.error("missing timing: give duration, timing {T1, T2, Tf} or limits", path)
    return ViaSpec(X, tim, name=v.name, turn=turn, **lim)


def _phase(entry, units, src, path, wc: Workcell, X_start) -> Phase:
    if not isinstance(entry, dict) or len(entry) != 1:
        raise src.error(f"each phase is a mapping with one key of {', '.join(PHASE_KINDS)}", path)
    kind, body = next(iter(entry.items()))
    if kind not in PHASE_KINDS:
        raise src.error(f"unknown phase {kind!r}: use one of {', '.join(PHASE_KINDS)}", path)
    body = {} if body is None else body
    p = join(path, kind)
    if not isinstance(body, dict):
        raise src.error("phase options must be a mapping", p)
    for key in body:
        if key not in _PHASE_KEYS[kind]:
            raise src.error(f"unknown field (the {kind} phase takes "
                            f"{', '.join(sorted(_PHASE_KEYS[kind]))})", join(p, key))
    ph = Phase(kind)
    L = units.length_factor
    ph.time_scaling = _time_scaling(body, "time_scaling", ("duration", "timing",
                                                          "accel_fraction"), src, p)
    if kind == "single":
        ph.approach_time_scaling = _time_scaling(body, "approach_time_scaling",
                                                 ("approach_duration", "approach_timing"),
                                                 src, p)
    if kind in ("home", "return", "retreat"):
        ph.timing = _timing(body, src, p, units)
    if kind == "release":
        # the default is in seconds, not in the file's time unit
        D = (_finite(body["duration"], src, join(p, "duration"), nonneg=True) * units.time_factor
             if "duration" in body else DEFAULT_RELEASE)
        ph.timing = PhaseTiming(0.0, 0.0, D)
    if kind == "single":
        ph.timing = _timing({k: body[k] for k in ("duration", "timing", "accel_fraction")
                             if k in body}, src, p, units)
        ph.approach_timing = _timing(body, src, p, units, "approach_duration",
                                     "approach_timing", None)
        ph.distance = _finite(body.get("approach", DEFAULT_APPROACH / L), src,
                              join(p, "approach"), nonneg=True) * L
    if kind == "retreat":
        if "distance" in body:
            ph.distance = _finite(body["distance"], src, join(p, "distance"), nonneg=True) * L
        else:
            ph.distance = None
    if kind == "cooperation":
        ph.mode = body.get("mode", "stop")
        if ph.mode not in ("stop", "blend"):
            raise src.error(f"mode must be stop or blend, got {ph.mode!r}", join(p, "mode"))
        ph.rotation = body.get("rotation", "euler")
        if ph.rotation not in ("euler", "axis"):
            raise src.error(f"rotation must be euler or axis, got {ph.rotation!r}",
                            join(p, "rotation"))
        ph.convention = body.get("convention", "ZYX")
        try:
            from coopsim.spatial._rotations import _check_convention
            _check_convention(ph.convention)
        except InputError as exc:
            raise src.error(exc.message, join(p, "convention")) from None
        if "blend_time" in body:
            if ph.mode != "blend":
                raise src.error(f"blend_time needs mode: blend (mode is {ph.mode})",
                                join(p, "blend_time"))
            ph.blend_time = _finite(body["blend_time"], src, join(p, "blend_time"),
                                    positive=True) * units.time_factor
        if "blend_radius" in body:
            if ph.mode != "blend":
                raise src.error(f"blend_radius needs mode: blend (mode is {ph.mode})",
                                join(p, "blend_radius"))
            if "blend_time" in body:
                raise src.error("give blend_time or blend_radius, not both",
                                join(p, "blend_radius"))
            ph.blend_radius = _finite(body["blend_radius"], src, join(p, "blend_radius"),
                                      nonneg=True) * L
        vias = body.get("vias")
        if not isinstance(vias, list) or not vias:
            raise src.error("missing or empty list of via points", join(p, "vias"))
        prev = X_start
        scaled = join(p, "time_scaling") if ph.time_scaling else None
        for i, ve in enumerate(vias):
            v = _via(ve, prev, units, src, join(join(p, "vias"), i), scaled)
            ph.vias.append(v)
            prev = v.X
    return ph


def _check_path(ph: Phase, X_start: np.ndarray, src: Source, path: str,
                units: Units | None = None) -> CartesianPath:
    """Build the cooperation phase's :class:`CartesianPath` as the planner will, so that
    every check of the trajectory layer (a speed limit without its acceleration limit, a
    rotation with only position limits...) is reported now, with the file and line.

    ``X_start`` is the path's start frame: the object's start pose, or the leader's tool
    frame at its grasp in leader-follower mode. Limits, which the trajectory layer names
    ``vias[k].a_max``, are reported where the file writes them: ``vias[k].timing.a_max``.
    """
    if ph.time_scaling:     # timed when planning: only the geometry can be checked now
        vias = [ViaPoint(v.X, timing=(1.0, 1.0, 1.0), name=v.name, turn=v.turn)
                for v in ph.vias]
    else:
        vias = [ViaPoint(v.X, timing=None if v.timing is None else
                         Timing(v.timing.T1, v.timing.T2, v.timing.Tf),
                         v_max=v.v_max, a_max=v.a_max, w_max=v.w_max, alpha_max=v.alpha_max,
                         name=v.name, turn=v.turn) for v in ph.vias]
    kw = {} if ph.blend_time is None else {"blend_time": ph.blend_time}
    if ph.blend_radius is not None:
        kw["blend_radius"] = ph.blend_radius
    try:
        cp = CartesianPath(X_start, vias, mode=ph.mode, rotation=ph.rotation,
                           convention=ph.convention, **kw)
    except InputError as exc:
        field = _LIMIT_FIELD.sub(r"\1.timing.\2", exc.field or "")
        raise src.error(exc.message, join(path, field) if field else path) from None
    if ph.blend_radius is not None:
        _check_blend_radius(ph, cp, units or Units(), src, path)
    return cp


def _check_blend_radius(ph: Phase, cp: CartesianPath, units: Units, src: Source,
                        path: str) -> None:
    """``blend_radius`` at most half of each segment next to a blend (so that the two
    blends of one segment do not overlap and each starts on its straight part)."""
    L, lu = units.length_factor, units.length
    lengths = np.linalg.norm(np.diff(cp.points[:, :3], axis=0), axis=1)
    r = ph.blend_radius
    for k in range(len(lengths) - 1):
        for j in (k, k + 1):
            if lengths[j] >= 1e-12 and not cp._still[k] and not cp._still[k + 1] \
                    and r > lengths[j] / 2 * (1 + 1e-9):
                name = ph.vias[j].name
                label = f"segment {j}" + (f" ({name!r})" if name else "")
                raise src.error(f"blend_radius {r / L:g} {lu} is more than half of {label}, "
                                f"{lengths[j] / L:g} {lu} long, next to the blend at via {k}: "
                                f"at most {lengths[j] / L / 2:g} {lu}",
                                join(path, "blend_radius"))


def given_duration(phases: list[Phase], path_duration: float = 0.0) -> float:
    """Sum of the durations a task's phases fix before planning (s).

    ``path_duration`` is the cooperation path's duration (via points timed by limits
    included, blends overlapping), which the phase's own fields do not hold. Joint
    moves and straight lines without a timing get theirs from the planner and count 0,
    so this is a lower bound of the plan's duration.
    """
    total = float(path_duration)
    for ph in phases:
        for tm in (ph.timing, ph.approach_timing):
            if tm.Tf is not None:
                total += tm.Tf
    return total


def _check_sample_count(phases: list[Phase], path_duration: float, rate: float,
                        src: Source) -> None:
    total = given_duration(phases, path_duration)
    n = rate * total
    if n > MAX_SAMPLES:
        raise src.error(f"rate {rate:g} samples/s over the {total:g} s the phases give makes "
                        f"{n:.3g} samples, more than the limit of {MAX_SAMPLES}", "rate")


def task_from_data(data, src: Source, models: dict | None = None,
                   workcell_doc: tuple | None = None) -> Task:
    """The :class:`Task` of parsed task-file ``data`` (SI units).

    ``models``: see :func:`workcell_from_data`. ``workcell_doc`` is ``(data, source,
    path)`` of a separate workcell file already read (:func:`read_workcell_file`), used
    instead of reading the file ``workcell:`` names.
    """
    orth = isinstance(data, dict) and data.get("orthonormalize") is True
    token = _ORTHONORMALIZE.set(orth)
    try:
        return _task_from_data(data, src, models, workcell_doc)
    finally:
        _ORTHONORMALIZE.reset(token)


def _task_from_data(data, src: Source, models: dict | None = None,
                    workcell_doc: tuple | None = None) -> Task:
    """:func:`task_from_data` with the frames' ``orthonormalize`` set."""
    if not isinstance(data, dict):
        raise src.error("a task file must be a mapping with units, workcell and phases", "")
    try:
        t = TaskEntry.model_validate(data)
    except ValidationError as exc:
        raise pydantic_to_input_error(exc, src) from None
    units = _units(t.units, src, "units")
    _name(t.name, src, "name")
    wdata = t.workcell
    wsrc = src
    wpath = "workcell"
    if isinstance(wdata, str):  # a separate workcell file
        wdata, wsrc, wpath = (workcell_doc if workcell_doc is not None
                              else read_workcell_file(wdata, src))
    wc = workcell_from_data(wdata, wsrc, units, wpath, models)
    rate = _finite(t.rate, src, "rate", positive=True)
    if rate > MAX_RATE:
        raise src.error(f"rate {rate:g} samples/s is above the limit of {MAX_RATE:g}", "rate")
    if rate < MIN_RATE:
        raise src.error(f"rate {rate:g} samples/s is below the lowest rate of {MIN_RATE:g}",
                        "rate")
    leader = t.leader
    if leader is not None and leader not in wc.robot_names:
        raise src.error(f"unknown robot {leader!r}: the workcell has {', '.join(wc.robot_names)}",
                        "leader")
    X_start = wc.object.X_RP0
    if leader is not None:
        X_start = X_start @ wc.robot(leader).X_PT
    phases = []
    kinds = []
    path_duration = 0.0
    for i, pe in enumerate(t.phases):
        ph = _phase(pe, units, src, join("phases", i), wc, X_start)
        if ph.kind == "cooperation":
            path = _check_path(ph, X_start, src, join(join("phases", i), "cooperation"),
                               units)
            path_duration += 0.0 if ph.time_scaling else path.duration
        if ph.kind in kinds:
            raise src.error(f"phase {ph.kind!r} appears twice", join("phases", i))
        if kinds and PHASE_KINDS.index(ph.kind) < PHASE_KINDS.index(kinds[-1]):
            raise src.error(f"phase {ph.kind!r} cannot come after {kinds[-1]!r} (order: "
                            f"{', '.join(PHASE_KINDS)})", join("phases", i))
        kinds.append(ph.kind)
        phases.append(ph)
    if "cooperation" not in kinds:
        raise src.error("a task needs a cooperation phase", "phases")
    _check_sample_count(phases, path_duration, rate, src)
    _check_accel_limits(phases, wc, src, wpath, wsrc)
    fr = {}
    for key in ("speed_fraction", "torque_fraction"):
        val = getattr(t, key)
        if val is not None:
            fr[key] = _finite(val, src, key, positive=True)
            if fr[key] > 1:
                raise src.error(f"{key} must be within (0, 1], got {fr[key]}", key)
    sf = fr.get("speed_fraction", DEFAULT_SPEED_FRACTION)
    return Task(t.name or Path(src.name).stem, wc, phases, rate, leader, sf,
                _finite(t.manipulability_min, src, "manipulability_min", nonneg=True), src.name,
                locate=src.line,
                scaling_speed_fraction=fr.get("speed_fraction", 1.0),
                torque_fraction=fr.get("torque_fraction", 1.0))


def read_workcell_file(name: str, src: Source) -> tuple:
    """``(data, source, path)`` of the workcell file ``name`` given in the task file
    ``src``: ``data`` is the workcell mapping, ``path`` its field path in that file
    (``"workcell"`` when the file wraps it in a ``workcell:`` key, else ``""``)."""
    try:
        wdata, wsrc = load_yaml((src.base_dir / name) if src.base_dir else Path(name))
    except InputError as exc:
        if exc.line is not None:
            raise
        # the file itself (missing, a directory, too big): name the task file's line
        raise src.error(f"workcell file {exc.source}: {exc.message}", "workcell") from None
    if isinstance(wdata, dict) and "workcell" in wdata:
        return wdata["workcell"], wsrc, "workcell"
    return wdata, wsrc, ""


def load_task(path) -> Task:
    """Load a task file (workcell + phases) into a :class:`Task` (SI units)."""
    data, src = load_yaml(path)
    return task_from_data(data, src)


def load_task_text(text: str, name: str = "<task>", base_dir=None) -> Task:
    """Load a task from YAML text (for tests and the Python API)."""
    data, src = load_yaml_text(text, name, Path(base_dir) if base_dir else None)
    return task_from_data(data, src)
