"""Drive-level signals: encoder counts, motor speed and torque, CSV export."""

import csv

import numpy as np
import pytest

from coopsim.dynamics.drives import drive_signals, joint_drive_signals, write_drives_csv
from coopsim.dynamics.evaluate import evaluate_dynamics
from coopsim.errors import InputError
from coopsim.fileio.model_file import load_model
from coopsim.planning.assemble import plan_from_joint_motion
from dynamics_helpers import symmetric_pair

TWO_PI = 2 * np.pi


def test_rhino_counts_per_joint_turn_match_the_vendor_table():
    m = load_model("rhino_xr3")
    q = np.eye(5) * TWO_PI                        # one joint turn each, one joint at a time
    z = np.zeros_like(q)
    mk4 = joint_drive_signals(m, q, z, z, "mark4")["counts"]
    mk3 = joint_drive_signals(m, q, z, z, "mark3")["counts"]
    # Vendor's XR-3 encoder page: counts per revolution of the joint's output shaft.
    np.testing.assert_array_equal(np.diag(mk4), [6288, 12576, 12576, 12576, 4608])
    np.testing.assert_array_equal(np.diag(mk3), [1572, 3144, 3144, 3144, 1152])
    assert mk4.dtype == np.int64


def test_rpm_and_motor_torque_hand_values():
    m = load_model("rhino_xr3")
    qd = np.array([[TWO_PI, 0.0, -np.pi, 0.0, 0.5 * np.pi]])     # rev/s: 1, 0, -0.5, 0, 0.25
    tau = np.array([[2.62, 5.24, -1.048, 0.0, 0.384]])
    sig = joint_drive_signals(m, np.zeros((1, 5)), qd, tau)
    np.testing.assert_allclose(sig["motor_rpm"], [[262 * 60, 0, -524 * 30, 0, 384 * 15]])
    np.testing.assert_allclose(sig["motor_torque"], [[0.01, 0.01, -0.002, 0.0, 0.001]])
    np.testing.assert_allclose(sig["motor_angle"], 0.0)


def _moving_plan(n=40):
    wc, q0 = symmetric_pair()
    t = np.linspace(0.0, 2.0, n)
    s = np.sin(np.pi * t / 2)[:, None]
    Q1 = q0 + s * np.array([0.4, -0.2, 0.3, 0.1, -1.0])
    Q2 = q0 + s * np.array([-0.3, 0.1, 0.2, -0.2, 0.8])
    return plan_from_joint_motion(wc, t, [Q1, Q2], phase="single"), wc


def test_plan_signals_follow_model_conversions():
    plan, wc = _moving_plan()
    sig = drive_signals(plan)                         # evaluates the dynamics itself
    assert plan.dynamics is not None
    np.testing.assert_array_equal(sig["t"], plan.t)
    for rp, rt in zip(wc.robots, plan.robots):
        m = rp.model
        counts = m.encoder_counts_from_joint(rt.q)
        for j, jn in enumerate(m.joint_names):
            key = f"{rt.name}.{jn}"
            np.testing.assert_array_equal(sig[key + ".counts"], counts[:, j])
            np.testing.assert_allclose(sig[key + ".motor_rpm"],
                                       rt.qd[:, j] * m.gear_ratio[j] * 60 / TWO_PI)
            np.testing.assert_allclose(sig[key + ".motor_torque"], rt.tau[:, j] / m.gear_ratio[j])
            np.testing.assert_allclose(sig[key + ".motor_angle"], rt.q[:, j] * m.gear_ratio[j])
    mk3 = drive_signals(plan, controller="mark3")
    c4 = sig["r1.waist.counts"]
    assert np.abs(mk3["r1.waist.counts"] - c4 / 4).max() <= 0.5   # a quarter, rounded


def test_counts_stream_recovers_joint_angles():
    plan, wc = _moving_plan()
    sig = drive_signals(plan)
    m = wc.robots[0].model
    counts = np.stack([sig[f"r1.{jn}.counts"] for jn in m.joint_names], axis=1)
    q_back = m.joint_from_encoder_counts(counts)
    one_count = TWO_PI / m.counts_per_joint_rev          # joint radians per count
    assert np.all(np.abs(q_back - plan.robots[0].q).max(axis=0) <= 0.5 * one_count + 1e-12)
    assert np.all(np.ptp(counts, axis=0) > 100)          # the joints do move


def test_write_drives_csv(tmp_path):
    plan, wc = _moving_plan(n=12)
    evaluate_dynamics(plan)
    path = tmp_path / "drives.csv"
    path.write_text("old contents\n")
    out = write_drives_csv(plan, path)
    assert out == path
    assert [p.name for p in tmp_path.iterdir()] == ["drives.csv"]   # no temp file left
    with path.open() as fh:
        rows = list(csv.reader(fh))
    header = rows[0]
    joints = wc.robots[0].model.joint_names
    expected = ["t"] + [f"{r}.{j}.{k}" for r in ("r1", "r2") for j in joints
                        for k in ("counts", "motor_rpm", "motor_torque")]
    assert header == expected
    data = np.array(rows[1:], dtype=float)
    assert data.shape == (12, 1 + 2 * 5 * 3)
    np.testing.assert_allclose(data[:, 0], plan.t, rtol=1e-9)
    m = wc.robots[1].model
    col = header.index("r2.elbow.counts")
    assert all("." not in rows[k][col] for k in range(1, 13))      # integers
    np.testing.assert_array_equal(data[:, col], m.encoder_counts_from_joint(plan.robots[1].q)[:, 2])
    col = header.index("r2.elbow.motor_torque")
    np.testing.assert_allclose(data[:, col], plan.robots[1].tau[:, 2] / 524, rtol=1e-8)


def test_unknown_controller():
    plan, _ = _moving_plan(n=5)
    with pytest.raises(InputError, match=r"controller: unknown controller 'mark5'"):
        drive_signals(plan, controller="mark5")


def test_drives_csv_in_blocks_equals_the_signals(tmp_path, monkeypatch):
    """Written in blocks of 5 rows: every value is that of drive_signals."""
    from coopsim.dynamics import drives
    plan, wc = _moving_plan(n=23)
    evaluate_dynamics(plan)
    monkeypatch.setattr(drives, "CSV_BLOCK_ROWS", 5)
    path = write_drives_csv(plan, tmp_path / "drives.csv")
    with path.open() as fh:
        rows = list(csv.reader(fh))
    sig = drive_signals(plan)
    assert rows[0] == ["t"] + [k for k in sig if k != "t" and k.rsplit(".", 1)[1] in
                               drives.CSV_FIELDS]
    data = np.array(rows[1:], dtype=float)
    assert data.shape[0] == 23
    for j, name in enumerate(rows[0]):
        np.testing.assert_allclose(data[:, j], sig[name], rtol=1e-11, atol=1e-300)
        if name.endswith(".counts"):
            assert all(r[j].lstrip("-").isdigit() for r in rows[1:])
