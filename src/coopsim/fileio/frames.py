"""Frames written in files, in the paper's form or as position + rotation parameters.

Accepted forms (lengths in the file's length unit, angles in its angle unit):

- the paper's 3x4 ``[R | p]`` rows: ``[[r11, r12, r13, px], [..], [..]]``
- a full 4x4 matrix (last row ``[0, 0, 0, 1]``)
- a mapping with ``position: [x, y, z]`` and at most one of
  ``euler: [a, b, c]`` (with optional ``convention:``, default intrinsic ``ZYX``;
  ``convention`` without ``euler`` is an error),
  ``axis_angle: [ax, ay, az, angle]``, ``quaternion: [x, y, z, w]``,
  ``rotation: [[3x3]]``
- the string ``identity``
"""

from __future__ import annotations

import numpy as np

from coopsim.errors import InputError, printable
from coopsim.units import Units
from coopsim.fileio.yamlsrc import check_number
from coopsim.spatial import (DEFAULT_EULER, check_finite, check_rotation, check_transform,
                             matrices_from_axis_angle, matrices_from_euler,
                             matrices_from_quaternions, transforms_from)

_FRAME_KEYS = {"position", "euler", "convention", "axis_angle", "quaternion", "rotation"}


def _checked(value):
    """Nested lists with every number checked (:func:`check_number`: finite, bounded,
    not a boolean); raises ``ValueError``."""
    if isinstance(value, (list, tuple)):
        return [_checked(v) for v in value]
    if isinstance(value, float) and not np.isfinite(value):
        return value          # reported with its index by check_finite
    return check_number(value)


def _array(value) -> np.ndarray:
    """A float array of checked numbers; a number out of range or not finite is an
    InputError saying so, anything not made of numbers raises ``ValueError``."""
    try:
        checked = _checked(value)
    except ValueError as exc:
        text = str(exc)
        if text.startswith(("non-finite", "number")):
            raise InputError(text) from None
        raise
    return np.array(checked, dtype=float)


def _numbers(value, shape, what: str) -> np.ndarray:
    try:
        arr = _array(value)
    except InputError:
        raise
    except (TypeError, ValueError):
        raise InputError(f"{what} must be numbers of shape {shape}, got "
                         f"{printable(repr(value), 80)}") from None
    if arr.shape != shape:
        raise InputError(f"{what} must have shape {shape}, got shape {arr.shape}")
    return check_finite(arr)


def frame_from_value(value, units: Units) -> np.ndarray:
    """Parse one frame; return a validated ``(4, 4)`` transform in SI units.

    Raises :class:`InputError` whose field is relative to the frame (``.position``...).
    """
    if value is None or (isinstance(value, str) and value.strip().lower() == "identity"):
        return np.eye(4)
    L = units.length_factor
    if isinstance(value, dict):
        unknown = set(value) - _FRAME_KEYS
        if unknown:
            raise InputError(f"unknown frame key {sorted(unknown)[0]!r}: use position with one "
                             "of euler, axis_angle, quaternion, rotation")
        given = [k for k in ("euler", "axis_angle", "quaternion", "rotation") if k in value]
        if len(given) > 1:
            raise InputError(f"give only one rotation, got {given}")
        if "convention" in value and given != ["euler"]:
            raise InputError("convention is only used with euler angles: add euler: [a, b, c] "
                             "or remove convention", "convention")
        try:
            p = _numbers(value.get("position", [0, 0, 0]), (3,), "position") * L
        except InputError as exc:
            raise exc.with_context("position", prefix_field=False) from None
        try:
            if not given:
                R = np.eye(3)
            elif given[0] == "euler":
                conv = value.get("convention", DEFAULT_EULER)
                angles = _numbers(value["euler"], (3,), "euler") * units.angle_factor
                try:
                    R = matrices_from_euler(angles, conv)
                except InputError as exc:
                    raise InputError(exc.message, "convention") from None
            elif given[0] == "axis_angle":
                aa = _numbers(value["axis_angle"], (4,), "axis_angle [ax, ay, az, angle]")
                n = np.linalg.norm(aa[:3])
                if n < 1e-12:
                    raise InputError("axis_angle axis must not be zero")
                R = matrices_from_axis_angle(aa[:3] / n * aa[3] * units.angle_factor)
            elif given[0] == "quaternion":
                R = matrices_from_quaternions(_numbers(value["quaternion"], (4,), "quaternion"))
            else:
                R = check_rotation(_numbers(value["rotation"], (3, 3), "rotation"))
        except InputError as exc:
            if exc.field == "convention":
                raise
            raise exc.with_context(given[0] if given else None, prefix_field=False) from None
        return check_transform(transforms_from(R, p))
    try:
        arr = _array(value)
    except InputError:
        raise
    except (TypeError, ValueError):
        raise InputError(f"a frame must be 3x4 [R | p] rows, a 4x4 matrix or a mapping with "
                         f"position and rotation, got {printable(repr(value), 80)}") from None
    if arr.shape == (3, 4):
        arr = np.vstack([arr, [0.0, 0.0, 0.0, 1.0]])
    if arr.shape != (4, 4):
        raise InputError(f"a frame must be 3x4 [R | p] rows or a 4x4 matrix, got shape {arr.shape}")
    check_finite(arr)
    arr = arr.copy()
    arr[:3, 3] *= L
    return check_transform(arr)


def frame_to_rows(X, units: Units) -> list[list[float]]:
    """The paper's 3x4 ``[R | p]`` rows in the file's units (for exports and reports)."""
    X = np.asarray(X, dtype=float)
    rows = X[:3, :].copy()
    rows[:, 3] /= units.length_factor
    return [[float(v) for v in r] for r in rows]
