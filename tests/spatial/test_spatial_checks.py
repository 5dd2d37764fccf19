"""Every check_* error, asserted by its message."""

import numpy as np
import pytest

from coopsim.errors import InputError
from coopsim.spatial import (check_finite, check_joint_vectors, check_rotation, check_shape,
                             check_transform)


def test_check_finite():
    with pytest.raises(InputError, match=r"^q: non-finite entry nan at index \(1,\)$"):
        check_finite([0.0, np.nan], "q")
    with pytest.raises(InputError, match=r"non-finite entry inf at index \(0, 1\)"):
        check_finite([[0.0, np.inf]])
    with pytest.raises(InputError, match="expected numbers"):
        check_finite(["a"], "x")
    np.testing.assert_array_equal(check_finite([1, 2]), [1.0, 2.0])


def test_check_shape():
    with pytest.raises(InputError, match=r"^R: expected shape \(\.\.\., 3, 3\), got shape \(3, 4\)$"):
        check_shape(np.zeros((3, 4)), (3, 3), "R")


def test_check_rotation_errors():
    with pytest.raises(InputError, match=r"expected shape \(\.\.\., 3, 3\), got shape \(2, 2\)"):
        check_rotation(np.eye(2))
    with pytest.raises(InputError, match="non-finite entry nan"):
        check_rotation(np.full((3, 3), np.nan))
    with pytest.raises(InputError, match=r"not orthonormal: \|R\^T R - I\| = 0\.21 "):
        check_rotation(np.diag([1.0, 1.0, 1.1]))
    with pytest.raises(InputError, match=r"^R: determinant -1\.000: a reflection, not a rotation$"):
        check_rotation(np.diag([1.0, 1.0, -1.0]), "R")
    batch = np.stack([np.eye(3), np.eye(3), np.diag([-1.0, 1.0, 1.0])])
    with pytest.raises(InputError, match=r"^R\[2\]: determinant -1\.000: a reflection"):
        check_rotation(batch, "R")
    check_rotation(np.eye(3))


def test_check_transform_errors():
    X = np.eye(4)
    X[3, 0] = 1.0
    with pytest.raises(InputError, match=r"last row must be \[0, 0, 0, 1\], got \[1\.0, 0\.0, 0\.0, 1\.0\]"):
        check_transform(X)
    Xr = np.eye(4)
    Xr[0, 0] = -1.0
    with pytest.raises(InputError, match=r"^base: determinant -1\.000: a reflection, not a rotation$"):
        check_transform(Xr, "base")
    with pytest.raises(InputError, match=r"expected shape \(\.\.\., 4, 4\), got shape \(3, 4\)"):
        check_transform(np.eye(4)[:3])


def test_check_joint_vectors():
    assert check_joint_vectors(np.zeros(5), 5).shape == (1, 5)
    with pytest.raises(InputError, match=r"^q: expected shape \(N, 5\) joint vectors, got shape \(2, 4\)$"):
        check_joint_vectors(np.zeros((2, 4)), 5)
