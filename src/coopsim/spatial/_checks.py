"""Validation of batches of rotations and transforms.

Every ``check_*`` function validates a whole batch at once and raises
:class:`coopsim.errors.InputError` with a message that says what was found.
They return the validated array (as float64) so they can be used inline.
"""

from __future__ import annotations

import numpy as np

from coopsim.errors import InputError

#: Default tolerance on ``|R^T R - I|`` (max abs entry) for a rotation matrix.
ORTHONORMAL_TOL = 1e-6


def _where(name: str | None, index) -> str | None:
    if name is None:
        return None if index is None else f"[{index}]"
    return name if index is None else f"{name}[{index}]"


def _first_bad(mask: np.ndarray):
    """Index (tuple, or None for a scalar batch) of the first True entry."""
    idx = np.argwhere(mask)
    if idx.size == 0:
        return None
    first = tuple(int(i) for i in idx[0])
    return first[0] if len(first) == 1 else (first if first else None)


def check_finite(a, name: str | None = None) -> np.ndarray:
    """Reject NaN or infinite entries; return ``a`` as a float64 array."""
    try:
        arr = np.asarray(a, dtype=float)
    except (TypeError, ValueError) as exc:
        raise InputError(f"expected numbers, got {a!r} ({exc})", name) from None
    if not np.all(np.isfinite(arr)):
        flat = np.argwhere(~np.isfinite(arr))[0]
        bad = arr[tuple(flat)]
        raise InputError(f"non-finite entry {bad} at index {tuple(int(i) for i in flat)}", name)
    return arr


def check_shape(a, shape_tail: tuple[int, ...], name: str | None = None) -> np.ndarray:
    """Check that the trailing dimensions of ``a`` equal ``shape_tail``."""
    arr = np.asarray(a, dtype=float)
    k = len(shape_tail)
    if arr.ndim < k or tuple(arr.shape[arr.ndim - k:]) != tuple(shape_tail):
        tail = "(..., " + ", ".join(map(str, shape_tail)) + ")"
        raise InputError(f"expected shape {tail}, got shape {arr.shape}", name)
    return arr


def _det3(R) -> np.ndarray:
    """Determinants of ``(..., 3, 3)`` matrices by the rule of Sarrus (np.linalg.det goes
    through an LU factorisation per matrix, several times slower for 3x3 batches)."""
    return (R[..., 0, 0] * (R[..., 1, 1] * R[..., 2, 2] - R[..., 1, 2] * R[..., 2, 1])
            - R[..., 0, 1] * (R[..., 1, 0] * R[..., 2, 2] - R[..., 1, 2] * R[..., 2, 0])
            + R[..., 0, 2] * (R[..., 1, 0] * R[..., 2, 1] - R[..., 1, 1] * R[..., 2, 0]))


def _orthonormality_error(R) -> np.ndarray:
    """``max |R^T R - I|`` per matrix, from the six column dot products written out
    (numpy's batched matmul runs a separate small product per 3x3 matrix)."""
    c = [[R[..., k, i] for k in range(3)] for i in range(3)]   # c[i][k] = R[k, i]
    err = None
    for i in range(3):
        for j in range(i, 3):
            dot = c[i][0] * c[j][0] + c[i][1] * c[j][1] + c[i][2] * c[j][2]
            e = np.abs(dot - 1.0) if i == j else np.abs(dot)
            err = e if err is None else np.maximum(err, e)
    return err


def check_rotation(R, name: str | None = None, tol: float = ORTHONORMAL_TOL) -> np.ndarray:
    """Validate rotation matrices of shape ``(..., 3, 3)``.

    Rejects wrong shapes, non-finite entries, non-orthonormal matrices and
    matrices with determinant -1 (reflections).

    Raises
    ------
    InputError
        e.g. ``"determinant -1.000: a reflection, not a rotation"``.
    """
    R = check_shape(R, (3, 3), name)
    R = check_finite(R, name)
    err = _orthonormality_error(R)
    det = _det3(R)
    bad_orth = err > tol
    if np.any(bad_orth):
        i = _first_bad(bad_orth)
        e = float(np.asarray(err)[i] if i is not None else err)
        raise InputError(f"not orthonormal: |R^T R - I| = {e:.3g} (tolerance {tol:g})",
                         _where(name, i))
    bad_det = det < 0
    if np.any(bad_det):
        i = _first_bad(bad_det)
        d = float(np.asarray(det)[i] if i is not None else det)
        raise InputError(f"determinant {d:.3f}: a reflection, not a rotation", _where(name, i))
    return R


def check_transform(X, name: str | None = None, tol: float = ORTHONORMAL_TOL) -> np.ndarray:
    """Validate homogeneous transforms of shape ``(..., 4, 4)``.

    The rotation block must be a proper rotation and the last row ``[0, 0, 0, 1]``.
    """
    X = check_shape(X, (4, 4), name)
    X = check_finite(X, name)
    bottom = np.abs(X[..., 3, :] - np.array([0.0, 0.0, 0.0, 1.0])).max(axis=-1)
    if np.any(bottom > tol):
        i = _first_bad(bottom > tol)
        row = X[..., 3, :][i] if i is not None else X[3, :]
        raise InputError(f"last row must be [0, 0, 0, 1], got {np.round(row, 6).tolist()}",
                         _where(name, i))
    check_rotation(X[..., :3, :3], name, tol)
    return X


def is_out_array(a, shape: tuple[int, ...], dtype=np.float64) -> bool:
    """``a`` is an array a compiled kernel can write into: a writable, C-contiguous
    ``np.ndarray`` of exactly ``shape`` and ``dtype`` (the ``out=`` of kernel wrappers)."""
    return (isinstance(a, np.ndarray) and a.shape == tuple(shape) and a.dtype == dtype
            and a.flags.c_contiguous and a.flags.writeable)


def check_joint_vectors(q, n: int, name: str | None = "q") -> np.ndarray:
    """Validate joint vectors ``(n,)`` or ``(N, n)``; return as ``(N, n)`` float64."""
    arr = check_finite(q, name)
    if arr.ndim == 1:
        arr = arr[None, :]
    if arr.ndim != 2 or arr.shape[1] != n:
        raise InputError(f"expected shape (N, {n}) joint vectors, got shape {np.shape(q)}", name)
    return arr
