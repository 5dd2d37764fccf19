"""Frames in every accepted file form give the same transform (SI), bad ones are named."""

import numpy as np
import pytest

from coopsim.errors import InputError
from coopsim.fileio.frames import frame_from_value, frame_to_rows
from coopsim.units import Units

CM_DEG = Units(length="cm", angle="deg")
# 90 deg about z, at (10, 20, 30) cm
R90 = np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])
EXPECTED = np.eye(4)
EXPECTED[:3, :3] = R90
EXPECTED[:3, 3] = [0.1, 0.2, 0.3]

FORMS = {
    "3x4 rows": [[0, -1, 0, 10], [1, 0, 0, 20], [0, 0, 1, 30]],
    "4x4": [[0, -1, 0, 10], [1, 0, 0, 20], [0, 0, 1, 30], [0, 0, 0, 1]],
    "euler ZYX": {"position": [10, 20, 30], "euler": [90, 0, 0]},
    "euler xyz": {"position": [10, 20, 30], "euler": [0, 0, 90], "convention": "xyz"},
    "euler ZXZ": {"position": [10, 20, 30], "euler": [30, 0, 60], "convention": "ZXZ"},
    "axis_angle": {"position": [10, 20, 30], "axis_angle": [0, 0, 2, 90]},
    "quaternion": {"position": [10, 20, 30], "quaternion": [0, 0, 1, 1]},
    "rotation": {"position": [10, 20, 30], "rotation": R90.tolist()},
}


@pytest.mark.parametrize("form", list(FORMS))
def test_every_form(form):
    np.testing.assert_allclose(frame_from_value(FORMS[form], CM_DEG), EXPECTED, atol=1e-15)


def test_identity_forms_and_position_only():
    for v in (None, "identity", " Identity ", {}):
        np.testing.assert_array_equal(frame_from_value(v, CM_DEG), np.eye(4))
    X = frame_from_value({"position": [1, 2, 3]}, Units())
    np.testing.assert_array_equal(X[:3, 3], [1, 2, 3])


def test_rows_round_trip():
    rows = frame_to_rows(EXPECTED, CM_DEG)
    np.testing.assert_allclose(rows, FORMS["3x4 rows"], atol=1e-12)


@pytest.mark.parametrize("value, pattern", [
    ({"position": [0, 0, 0], "spin": [1, 2, 3]}, "unknown frame key 'spin'"),
    ({"euler": [0, 0, 0], "quaternion": [0, 0, 0, 1]},
     r"give only one rotation, got \['euler', 'quaternion'\]"),
    ({"position": [0, 0]}, r"position must have shape \(3,\), got shape \(2,\)"),
    ({"axis_angle": [0, 0, 0, 30]}, "^axis_angle: axis_angle axis must not be zero"),
    ({"quaternion": [0, 0, 0, 0]}, "^quaternion: zero quaternion cannot be normalised"),
    ({"euler": [0, 0, 0], "convention": "ZZY"}, "^convention: unknown Euler convention 'ZZY'"),
    ({"position": [0, 0, 0], "convention": "xyz"},
     "^convention: convention is only used with euler angles"),
    ({"quaternion": [0, 0, 0, 1], "convention": "ZYX"},
     "^convention: convention is only used with euler angles"),
    ({"rotation": [[1, 0, 0], [0, 1, 0], [0, 0, -1]]},
     "determinant -1.000: a reflection, not a rotation"),
    ({"rotation": [[1, 0, 0], [0, 2, 0], [0, 0, 1]]}, "not orthonormal"),
    ([[1, 0, 0], [0, 1, 0]], r"a frame must be 3x4 \[R \| p\] rows or a 4x4 matrix, got shape \(2, 3\)"),
    ([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [1, 0, 0, 1]], r"last row must be \[0, 0, 0, 1\]"),
    ([[1, 0, 0, "x"], [0, 1, 0, 0], [0, 0, 1, 0]], "a frame must be 3x4"),
    ([[1, 0, 0, float("nan")], [0, 1, 0, 0], [0, 0, 1, 0]], "non-finite entry nan"),
])
def test_bad_frames(value, pattern):
    with pytest.raises(InputError, match=pattern):
        frame_from_value(value, CM_DEG)
