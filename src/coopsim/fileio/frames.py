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

A rotation matrix must be orthonormal to 1e-6 (``max |R^T R - I|``). Rotations written to
few digits (``0.7071``) are off by about 1e-4: a task file's ``orthonormalize: true``
replaces such a matrix by the nearest rotation (:func:`nearest_rotation`, through the
SVD) with a warning naming the file, the line and the deviation, up to
:data:`MAX_REPAIR`; without it the error says how far off the matrix is and names the
option.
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
#: Largest deviation ``max |R^T R - I|`` that ``orthonormalize`` repairs: a rotation written
#: to 3 digits is within about 1e-3; a matrix further off is a mistake, not rounding.
MAX_REPAIR = 1e-2


class FrameWarning(UserWarning):
    """A frame of a file was changed on load (re-orthonormalised)."""


def orthonormality_error(R) -> float:
    """``max |R^T R - I|`` of one 3x3 matrix."""
    R = np.asarray(R, dtype=float)
    return float(np.abs(R.T @ R - np.eye(3)).max())


def nearest_rotation(R) -> np.ndarray:
    """The rotation nearest to ``R`` (3x3) in the Frobenius norm: ``U V^T`` of its SVD
    ``R = U S V^T`` (for ``det R > 0``)."""
    U, _, Vt = np.linalg.svd(np.asarray(R, dtype=float))
    return U @ Vt


def _orthonormal(R, orthonormalize, repaired) -> np.ndarray:
    """``R`` as read, or repaired (``orthonormalize`` True) when it is a little off; a
    matrix off by more than the tolerance is an error (with how to repair it when the
    caller offers the option: ``orthonormalize`` False, not None)."""
    from coopsim.spatial._checks import ORTHONORMAL_TOL
    err = orthonormality_error(R)
    if err <= ORTHONORMAL_TOL or orthonormalize is None:
        return R
    det = float(np.linalg.det(R))
    if det < 0:
        raise InputError(f"determinant {det:.3f}: a reflection, not a rotation")
    if not orthonormalize:
        raise InputError(f"not orthonormal: |R^T R - I| = {err:.3g} (tolerance "
                         f"{ORTHONORMAL_TOL:g}): write the rotation to more digits, or set "
                         f"orthonormalize: true in the task file to use the nearest rotation "
                         f"(up to {MAX_REPAIR:g})")
    if err > MAX_REPAIR:
        raise InputError(f"not orthonormal: |R^T R - I| = {err:.3g}, too far from a rotation "
                         f"for orthonormalize (at most {MAX_REPAIR:g}): a mistyped entry?")
    if repaired is not None:
        repaired(err)
    return nearest_rotation(R)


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


def frame_from_value(value, units: Units, orthonormalize: bool | None = None,
                     repaired=None) -> np.ndarray:
    """Parse one frame; return a validated ``(4, 4)`` transform in SI units.

    ``orthonormalize``: a rotation matrix (the ``rotation`` form or a matrix frame) a
    little off orthonormal (up to :data:`MAX_REPAIR`) is replaced by the nearest rotation,
    and ``repaired(deviation)`` called; ``False``: such a matrix is an error that names
    the option; ``None`` (model files): an error without it.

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
                R = check_rotation(_orthonormal(_numbers(value["rotation"], (3, 3), "rotation"),
                                                orthonormalize, repaired))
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
    arr[:3, :3] = _orthonormal(arr[:3, :3], orthonormalize, repaired)
    return check_transform(arr)


def frame_to_rows(X, units: Units) -> list[list[float]]:
    """The paper's 3x4 ``[R | p]`` rows in the file's units (for exports and reports)."""
    X = np.asarray(X, dtype=float)
    rows = X[:3, :].copy()
    rows[:, 3] /= units.length_factor
    return [[float(v) for v in r] for r in rows]
