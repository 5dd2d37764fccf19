"""Drive conversions (the paper's Table 1 item 3): gear ratios and encoder counts."""

import numpy as np
import pytest

from coopsim.robots import load_model


@pytest.fixture(scope="module")
def rhino():
    return load_model("rhino_xr3")


def test_rhino_counts_match_vendor_table(rhino):
    # vendor page, Mark IV: counts per degree 17.5 / 34.9 / 34.9 / 34.9 / 12.8,
    # counts per joint revolution 6288 / 12576 / 12576 / 12576 / 4608
    np.testing.assert_array_equal(rhino.counts_per_joint_rev, [6288, 12576, 12576, 12576, 4608])
    np.testing.assert_allclose(rhino.counts_per_joint_rev / 360, [17.5, 34.9, 34.9, 34.9, 12.8],
                               atol=0.05)
    # Mark III sees a quarter of them: 1572 counts per waist revolution
    assert rhino.counts_per_joint_rev[0] / 4 == 1572


def test_counts_from_joint_hand_value(rhino):
    # 10 deg of waist: 10/360 joint turns * 262 motor turns/joint turn * 24 counts/motor turn
    c = rhino.encoder_counts_from_joint(np.radians([10, 0, 0, 0, 0]), rounded=False)
    assert c[0] == pytest.approx(10 / 360 * 262 * 24)
    assert rhino.encoder_counts_from_joint(np.radians([10, 0, 0, 0, 0]))[0] == 175


def test_round_trips(rhino):
    q = np.random.default_rng(31).uniform(rhino.q_min, rhino.q_max, (100, 5))
    np.testing.assert_allclose(rhino.joint_from_motor(rhino.motor_angles(q)), q, atol=1e-12)
    c = rhino.encoder_counts_from_joint(q, rounded=False)
    np.testing.assert_allclose(rhino.joint_from_encoder_counts(c), q, atol=1e-12)
    # rounded counts: back within half a count
    counts = rhino.encoder_counts_from_joint(q)
    assert counts.dtype.kind == "i"
    half_count = np.pi / rhino.counts_per_joint_rev   # half a count in rad at the joint
    assert np.all(np.abs(rhino.joint_from_encoder_counts(counts) - q) <= half_count + 1e-15)
    np.testing.assert_allclose(rhino.motor_angles(q), q * rhino.gear_ratio)
