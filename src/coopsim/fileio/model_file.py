"""Robot model files (YAML) -> :class:`coopsim.robots.model.RobotModel`.

The schema is checked with pydantic (structure, types, unknown keys); the values are
then converted from the file's declared units to SI/radians. Every error is an
:class:`InputError` naming the file, the field path and the line.
See docs/task-format.md, section "Robot model files".
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Literal

import numpy as np
from pydantic import BaseModel, ConfigDict, ValidationError, field_validator

from coopsim.errors import InputError, printable
from coopsim.fileio._paths import exists
from coopsim.fileio.frames import frame_from_value
from coopsim.units import Units
from coopsim.fileio.yamlsrc import (Number, Source, check_name, check_number, load_yaml,
                                    pydantic_to_input_error)
from coopsim.robots.model import MODIFIED, REVOLUTE, STANDARD, RobotModel

MODELS_DIR = Path(__file__).resolve().parent.parent / "robots" / "models"


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid")


def _finite(v):
    if v is not None and not np.all(np.isfinite(np.asarray(v, dtype=float))):
        raise ValueError(f"non-finite number {v!r}")
    return v


class DHRow(_Strict):
    # all four are required: a row that leaves one out (alpha: 90 forgotten) is a typo,
    # not a zero
    a: Number
    alpha: Number
    d: Number
    theta: Number
    _fin = field_validator("a", "alpha", "d", "theta")(_finite)


class Limits(_Strict):
    min: Number
    max: Number
    _fin = field_validator("min", "max")(_finite)


class Drive(_Strict):
    gear_ratio: Number = 1.0
    encoder_counts_per_motor_rev: Number = 1.0
    motor_inertia: Number = 0.0         # kg m^2 at the motor (SI always)
    viscous_friction: Number = 0.0      # N m s/rad at the joint (SI always)
    coulomb_friction: Number = 0.0      # N m at the joint (SI always)
    motor_torque: Number | None = None  # N m at the motor (SI always): the joint's torque
                                        # limit is motor_torque * gear_ratio


class LinkSpec(_Strict):
    mass: Number = 0.0
    com: list[Number] = [0.0, 0.0, 0.0]
    inertia: object = None   # 3x3 or [ixx, iyy, izz, ixy, iyz, ixz], see inertia_from_value
    radius: Number = 0.0
    _fin = field_validator("mass", "radius", "com")(_finite)


class JointSpec(_Strict):
    name: str | None = None
    type: Literal["revolute", "prismatic"] = "revolute"
    dh: DHRow
    limits: Limits
    max_speed: Number | None = None
    max_accel: Number | None = None
    max_torque: Number | None = None
    drive: Drive = Drive()
    link: LinkSpec = LinkSpec()


class ToolSpec(_Strict):
    frame: object = None
    length: Number = 0.0
    radius: Number = 0.0


class ModelFile(_Strict):
    name: str
    units: dict | None = None
    convention: Literal["standard", "modified"] = "standard"
    ik: Literal["auto", "opw", "ur", "numeric"] = "auto"     # closed-form IK family
    base: object = None
    tool: ToolSpec = ToolSpec()
    notes: str = ""
    joints: list[JointSpec]


#: How far a link's principal moments may miss the triangle inequality I1 + I2 >= I3,
#: as a fraction of I3: published tables are not always consistent (the PUMA 560's
#: third link, as in Corke's model, misses it by 9 %); a task's object must meet it.
LINK_TRIANGLE_SLACK = 0.10


def inertia_from_value(value, units: Units, src: Source, path: str,
                       definite: bool = False, physical: bool = True,
                       slack: float = 0.0) -> np.ndarray:
    """An inertia tensor from a file: ``[ixx, iyy, izz]``, ``[ixx, iyy, izz, ixy, iyz, ixz]``
    or 3x3, in the file's mass x length^2 unit; returned in kg m^2.

    It must be finite, symmetric and positive semi-definite (``definite``: positive
    definite, as for a rigid object's inertia); ``physical``: its principal moments obey
    the triangle inequality, as every rigid body's do, within ``slack`` (a fraction of
    the largest moment; a massless link may instead carry an effective inertia about
    its joint axis, as published for the PUMA 560's first link)."""
    try:
        arr = np.asarray(_numbers_of(value), dtype=float)
    except (TypeError, ValueError) as exc:
        raise src.error(f"inertia must be numbers: {exc}", path) from None
    if arr.shape == (3,):
        arr = np.diag(arr)
    elif arr.shape == (6,):
        ixx, iyy, izz, ixy, iyz, ixz = arr
        arr = np.array([[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]])
    if arr.shape != (3, 3):
        raise src.error(f"inertia must be [ixx, iyy, izz], [ixx, iyy, izz, ixy, iyz, ixz] or "
                        f"3x3, got shape {arr.shape}", path)
    if not np.all(np.isfinite(arr)):
        raise src.error("inertia has a non-finite entry", path)
    if not np.allclose(arr, arr.T, rtol=0, atol=1e-12 * max(1.0, np.abs(arr).max())):
        raise src.error("inertia tensor must be symmetric", path)
    eig = np.linalg.eigvalsh(arr)
    if definite and eig.min() <= 0:
        raise src.error(f"inertia tensor must be positive definite (smallest eigenvalue "
                        f"{eig.min():.3g})", path)
    scale = max(1.0, np.abs(arr).max())
    if eig.min() < -1e-12 * scale:
        raise src.error(f"inertia tensor is not positive semi-definite (eigenvalue "
                        f"{eig.min():.3g})", path)
    # a rigid body's principal moments obey I1 + I2 >= I3 (each is a sum of two of the
    # body's second moments of mass, which are >= 0)
    if physical and eig[0] + eig[1] < eig[2] * (1.0 - slack) - 1e-9 * scale:
        raise src.error(f"principal moments {eig[0]:.6g}, {eig[1]:.6g}, {eig[2]:.6g} violate "
                        "the triangle inequality (I1 + I2 >= I3): no rigid body has them",
                        path)
    return arr * units.inertia_factor


def _numbers_of(value):
    """Nested lists of numbers, each checked by :func:`check_number` (no booleans, no
    overflowing integers); anything else raises ``ValueError``."""
    if isinstance(value, (list, tuple)):
        return [_numbers_of(v) for v in value]
    return check_number(value)


def model_from_data(data, src: Source) -> RobotModel:
    """Build a RobotModel from parsed YAML ``data``; errors name ``src``."""
    if not isinstance(data, dict):
        raise src.error("a robot model file must be a mapping with name, units and joints", "")
    try:
        spec = ModelFile.model_validate(data)
    except ValidationError as exc:
        raise pydantic_to_input_error(exc, src) from None
    try:
        units = Units.from_mapping(spec.units, "units", src.name)
    except InputError as exc:
        raise src.error(exc.message, exc.field or "units") from None
    L, A = units.length_factor, units.angle_factor
    # speed and acceleration limits are per the file's time unit (per time unit squared)
    Tm = units.time_factor
    if not spec.joints:
        raise src.error("a robot needs at least one joint", "joints")
    named = [("name", spec.name)] + [(f"joints[{i}].name", j.name)
                                     for i, j in enumerate(spec.joints) if j.name is not None]
    for path, value in named:
        try:
            check_name(value, column=path != "name")
        except ValueError as exc:
            raise src.error(str(exc), path) from None
    bad = next((c for c in spec.notes if not c.isprintable() and c not in "\n\t"), None)
    if bad is not None:
        raise src.error(f"notes must not contain control characters other than newlines, "
                        f"got {bad!r}", "notes")
    names, types = [], []
    cols = {k: [] for k in ("a", "alpha", "d", "theta", "qmin", "qmax", "qd", "qdd", "tau", "mass",
                            "com", "I", "r", "gear", "enc", "jm", "bv", "bc")}
    for i, j in enumerate(spec.joints):
        p = f"joints[{i}]"
        rev = j.type == REVOLUTE
        names.append(j.name or f"q{i + 1}")
        types.append(j.type)
        cols["a"].append(j.dh.a * L)
        cols["alpha"].append(j.dh.alpha * A)
        cols["d"].append(j.dh.d * L)
        cols["theta"].append(j.dh.theta * A)
        jf = A if rev else L  # joint variable unit
        lo, hi = j.limits.min * jf, j.limits.max * jf
        if lo >= hi:
            raise src.error(f"limits.min ({j.limits.min}) must be below limits.max "
                            f"({j.limits.max})", f"{p}.limits")
        cols["qmin"].append(lo)
        cols["qmax"].append(hi)
        dr = j.drive
        # the drive's own numbers first: motor_torque x gear_ratio below needs both
        for nm in ("gear_ratio", "encoder_counts_per_motor_rev"):
            if not getattr(dr, nm) > 0:
                raise src.error(f"{nm} must be positive, got {getattr(dr, nm)}",
                                f"{p}.drive.{nm}")
        for nm in ("motor_inertia", "viscous_friction", "coulomb_friction"):
            if getattr(dr, nm) < 0:
                raise src.error(f"{nm} must not be negative, got {getattr(dr, nm)}",
                                f"{p}.drive.{nm}")
        tq, tq_name = j.max_torque, "max_torque"
        if j.drive.motor_torque is not None:
            if j.max_torque is not None:
                raise src.error("give max_torque (at the joint) or drive.motor_torque (at the "
                                "motor), not both", f"{p}.max_torque")
            tq_name = "drive.motor_torque"
            if not (np.isfinite(j.drive.motor_torque) and j.drive.motor_torque > 0):
                raise src.error(f"motor_torque must be a positive number, got "
                                f"{j.drive.motor_torque}", f"{p}.{tq_name}")
            tq = j.drive.motor_torque * j.drive.gear_ratio
        for key, val, fac, nm in (("qd", j.max_speed, jf / Tm, "max_speed"),
                                  ("qdd", j.max_accel, jf / Tm ** 2, "max_accel"),
                                  ("tau", tq, 1.0, tq_name)):
            if val is not None and not (np.isfinite(val) and val > 0):
                raise src.error(f"{nm} must be a positive number, got {val}", f"{p}.{nm}")
            cols[key].append(np.inf if val is None else val * fac)
        if j.link.mass < 0:
            raise src.error(f"mass must not be negative, got {j.link.mass}", f"{p}.link.mass")
        if j.link.radius < 0:
            raise src.error(f"radius must not be negative, got {j.link.radius}",
                            f"{p}.link.radius")
        if len(j.link.com) != 3:
            raise src.error(f"com must be [x, y, z], got {j.link.com}", f"{p}.link.com")
        cols["mass"].append(j.link.mass * units.mass_factor)
        cols["com"].append(np.asarray(j.link.com, dtype=float) * L)
        cols["I"].append(np.zeros((3, 3)) if j.link.inertia is None else
                         inertia_from_value(j.link.inertia, units, src, f"{p}.link.inertia",
                                            physical=j.link.mass > 0,
                                            slack=LINK_TRIANGLE_SLACK))
        cols["r"].append(j.link.radius * L)
        cols["gear"].append(dr.gear_ratio)
        cols["enc"].append(dr.encoder_counts_per_motor_rev)
        cols["jm"].append(dr.motor_inertia)
        cols["bv"].append(dr.viscous_friction)
        cols["bc"].append(dr.coulomb_friction)
    for nm in ("length", "radius"):
        if getattr(spec.tool, nm) < 0:
            raise src.error(f"{nm} must not be negative, got {getattr(spec.tool, nm)}",
                            f"tool.{nm}")
    try:
        X_base = frame_from_value(spec.base, units)
    except InputError as exc:
        raise src.wrap(exc, "base") from None
    try:
        X_tool = frame_from_value(spec.tool.frame, units)
    except InputError as exc:
        raise src.wrap(exc, "tool.frame") from None
    arr = {k: np.asarray(v, dtype=float) for k, v in cols.items()}
    return RobotModel(
        name=spec.name, joint_names=tuple(names), joint_types=tuple(types),
        a=arr["a"], alpha=arr["alpha"], d=arr["d"], theta=arr["theta"],
        q_min=arr["qmin"], q_max=arr["qmax"], qd_max=arr["qd"], qdd_max=arr["qdd"],
        tau_max=arr["tau"],
        link_mass=arr["mass"], link_com=arr["com"].reshape(-1, 3),
        link_inertia=arr["I"].reshape(-1, 3, 3), link_radius=arr["r"],
        gear_ratio=arr["gear"], encoder_counts=arr["enc"], motor_inertia=arr["jm"],
        viscous_friction=arr["bv"], coulomb_friction=arr["bc"],
        X_base=X_base, X_tool=X_tool,
        convention=MODIFIED if spec.convention == "modified" else STANDARD,
        units=units, notes=spec.notes.strip(), tool_length=spec.tool.length * L,
        tool_radius=spec.tool.radius * L, source=src.name,
        ik_solver="" if spec.ik == "auto" else spec.ik)


def builtin_models() -> dict[str, Path]:
    """Shipped model files by name (file stem), e.g. ``rhino_xr3``, ``puma560``."""
    return {p.stem: p for p in sorted(MODELS_DIR.glob("*.yaml"))}


def builtin_urdf_models() -> dict[str, Path]:
    """Shipped URDF models by name (file stem), e.g. ``ur5e``."""
    return {p.name[:-5]: p for p in sorted(MODELS_DIR.glob("*.urdf"))}


def resolve_model_path(name_or_path, base_dir: Path | None = None) -> Path:
    """A model file path from a shipped name or a path (relative to ``base_dir``)."""
    s = str(name_or_path)
    shipped = builtin_models()
    shipped.update(builtin_urdf_models())
    if s in shipped:
        return shipped[s]
    if not s.strip():
        raise InputError(f"empty model name: give a shipped model ({', '.join(shipped)}) "
                         "or a model file")
    if "\0" in s:
        raise InputError("the model name contains a NUL byte")
    p = Path(s)
    if not p.is_absolute() and base_dir is not None and exists(base_dir / p):
        return base_dir / p
    if exists(p):
        return p
    raise InputError(f"unknown model {printable(repr(s), 120)}: not a file and not a shipped "
                     f"model ({', '.join(shipped)})")


def load_model(name_or_path, base_link: str | None = None, tip_link: str | None = None,
               package_dirs=None, base_dir: Path | None = None, *,
               geometry=None) -> RobotModel:
    """Load a robot model from a shipped name (``"rhino_xr3"``), a YAML model file or a
    URDF / xacro file (``.urdf``, ``.xacro``: one chain from ``base_link`` to
    ``tip_link``, see :func:`coopsim.fileio.urdf.load_urdf`). Relative paths are
    looked up in ``base_dir`` first (a task file's folder); so are ``package_dirs``
    (``package://`` folders) and ``geometry`` (a URDF's geometry side file, default
    ``ROBOT.geometry.yaml`` next to it: see docs/urdf.md)."""
    path = resolve_model_path(name_or_path, base_dir)
    from coopsim.fileio.urdf import is_urdf_path, load_urdf
    if is_urdf_path(path):
        if package_dirs is not None and base_dir is not None:
            package_dirs = [p if Path(p).is_absolute() else Path(base_dir) / p
                            for p in package_dirs]
        if geometry is not None and base_dir is not None and not Path(geometry).is_absolute():
            geometry = Path(base_dir) / geometry
        return load_urdf(path, base_link=base_link, tip_link=tip_link,
                         package_dirs=package_dirs, geometry=geometry)
    if geometry is not None:
        raise InputError("geometry (a side file of link capsules) is only for URDF models",
                         "geometry", str(path))
    if base_link is not None or tip_link is not None:
        raise InputError("base_link and tip_link are only for URDF models", "base_link",
                         str(path))
    return _load_yaml_model(path)


#: Model files read by :func:`load_model`, by path and file identity: the robots of a
#: workcell often share one model (read once), and a changed file is read again.
_MODEL_CACHE: dict[tuple, RobotModel] = {}
_MODEL_CACHE_SIZE = 32


def _load_yaml_model(path: Path) -> RobotModel:
    try:
        st = os.stat(path)
        key = (str(path), st.st_ino, st.st_size, st.st_mtime_ns)
    except (OSError, ValueError):
        key = None          # load_yaml names the problem
    if key is not None and key in _MODEL_CACHE:
        return _MODEL_CACHE[key]
    data, src = load_yaml(path)
    model = model_from_data(data, src)
    if key is not None:
        if len(_MODEL_CACHE) >= _MODEL_CACHE_SIZE:
            _MODEL_CACHE.pop(next(iter(_MODEL_CACHE)))
        _MODEL_CACHE[key] = model
    return model
