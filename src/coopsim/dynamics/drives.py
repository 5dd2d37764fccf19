"""Drive-level signals of a plan (Table 1, item 3: motor resolutions, gear ratios).

Per joint, from the gear ratio ``G`` (motor turns per joint turn) and the encoder
resolution (counts per motor turn):

- motor angle ``theta_m = G q`` (rad);
- motor speed ``G qd * 60 / (2 pi)`` (rpm);
- motor torque ``tau / G`` (N m), with ``tau`` the joint torque of
  :func:`coopsim.dynamics.evaluate.evaluate_dynamics`. That torque already holds
  the reflected rotor inertia ``G^2 J_m qdd`` and the joint friction when the model
  gives them, so ``tau / G = tau_links / G + G J_m qdd + friction / G`` is the torque
  the motor itself must produce through an ideal (lossless) gearbox;
- the encoder count stream, integers as the controller counts them.

Controllers: the model's counts per motor turn are those of the Rhino Mark IV
controller (quadrature decoding); ``controller="mark3"`` gives the Mark III's, a
quarter of them (e.g. waist: 6288 vs 1572 counts per joint turn).
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

import numpy as np

from coopsim.errors import InputError

#: Encoder counts seen by each controller per count of the model (Mark IV).
CONTROLLER_COUNT_FACTOR = {"mark4": 1.0, "mark3": 0.25}

RAD_S_TO_RPM = 60.0 / (2.0 * np.pi)


def _factor(controller: str) -> float:
    try:
        return CONTROLLER_COUNT_FACTOR[controller]
    except KeyError:
        raise InputError(f"unknown controller {controller!r}: use one of "
                         f"{sorted(CONTROLLER_COUNT_FACTOR)}", "controller") from None


def joint_drive_signals(model, q, qd, tau, controller: str = "mark4") -> dict:
    """Drive signals of one robot.

    Parameters
    ----------
    model : RobotModel
    q, qd : (N, n) arrays
        Joint positions and velocities (rad, rad/s).
    tau : (N, n) array
        Joint torques (N m), drive terms included.
    controller : ``"mark4"`` or ``"mark3"``

    Returns
    -------
    dict
        ``motor_angle`` (N, n) rad, ``counts`` (N, n) int64, ``motor_rpm`` (N, n),
        ``motor_torque`` (N, n) N m.
    """
    f = _factor(controller)
    q = np.asarray(q, dtype=float)
    counts = model.encoder_counts_from_joint(q, rounded=False) * f
    return {
        "motor_angle": model.motor_angles(q),
        "counts": np.rint(counts).astype(np.int64),
        "motor_rpm": np.asarray(qd, dtype=float) * model.gear_ratio * RAD_S_TO_RPM,
        "motor_torque": np.asarray(tau, dtype=float) / model.gear_ratio,
    }


def drive_signals(plan, controller: str = "mark4") -> dict:
    """Drive signals of every robot and joint of ``plan``.

    Evaluates the plan's dynamics first if a robot has no torques yet
    (:func:`~coopsim.dynamics.evaluate.evaluate_dynamics`, which also sets the
    plan's TORQUE_LIMIT bits).

    Returns
    -------
    dict of arrays
        ``"t"`` (N,) s, then per robot and joint ``"<robot>.<joint>.motor_angle"``
        (rad), ``".counts"`` (int64), ``".motor_rpm"``, ``".motor_torque"`` (N m),
        each (N,), in workcell and joint order.
    """
    _factor(controller)
    if any(r.tau is None for r in plan.robots):
        from coopsim.dynamics.evaluate import evaluate_dynamics
        evaluate_dynamics(plan)
    out = {"t": np.asarray(plan.t, dtype=float)}
    for rt, rp in zip(plan.robots, plan.workcell.robots):
        m = rp.model
        sig = joint_drive_signals(m, rt.q, rt.qd, rt.tau, controller)
        for j, jn in enumerate(m.joint_names):
            for key in ("motor_angle", "counts", "motor_rpm", "motor_torque"):
                out[f"{rt.name}.{jn}.{key}"] = sig[key][:, j]
    return out


#: Per-joint CSV columns, in order.
CSV_FIELDS = ("counts", "motor_rpm", "motor_torque")


#: Rows of drives.csv formatted per block (memory holds one block).
CSV_BLOCK_ROWS = 8192


def drives_csv_columns(plan) -> list[str]:
    """The columns of drives.csv: ``t``, then per robot and joint
    ``<robot>.<joint>.counts``, ``.motor_rpm``, ``.motor_torque``."""
    names = ["t"]
    for rt, rp in zip(plan.robots, plan.workcell.robots):
        for jn in rp.model.joint_names:
            names += [f"{rt.name}.{jn}.{key}" for key in CSV_FIELDS]
    return names


def write_drives_csv(plan, path, controller: str = "mark4") -> Path:
    """Write the drive signals as CSV: ``t``, then per robot and joint
    ``<robot>.<joint>.counts``, ``.motor_rpm``, ``.motor_torque``
    (:func:`drives_csv_columns`), counts as integers, the rest ``%.12g``.

    Streamed: the signals of a block of :data:`CSV_BLOCK_ROWS` samples are computed and
    formatted (one %-operation per block), so memory stays bounded for any plan length.
    Written atomically (a temporary file in the same folder, then ``os.replace``),
    so a reader never sees a half-written file.

    Returns
    -------
    Path
        The written file.
    """
    _factor(controller)
    if any(r.tau is None for r in plan.robots):
        from coopsim.dynamics.evaluate import evaluate_dynamics
        evaluate_dynamics(plan)
    names = drives_csv_columns(plan)
    fmt = ["%.12g"]
    for rp in plan.workcell.robots:
        fmt += ["%d", "%.12g", "%.12g"] * rp.model.n
    row = ",".join(fmt) + "\n"
    N = len(plan.t)
    path = Path(path)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(fd, "w", newline="") as fh:
            fh.write(",".join(names) + "\n")
            for k0 in range(0, N, CSV_BLOCK_ROWS):
                sl = slice(k0, min(N, k0 + CSV_BLOCK_ROWS))
                cols = [np.asarray(plan.t[sl], dtype=float)[:, None]]
                for rt, rp in zip(plan.robots, plan.workcell.robots):
                    sig = joint_drive_signals(rp.model, rt.q[sl], rt.qd[sl], rt.tau[sl],
                                              controller)
                    # per joint: counts, rpm, torque side by side
                    cols.append(np.stack([sig[k].astype(float) for k in CSV_FIELDS],
                                         axis=2).reshape(len(cols[0]), -1))
                table = np.concatenate(cols, axis=1)
                fh.write((row * table.shape[0]) % tuple(table.ravel().tolist()))
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, path)
    except BaseException:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        raise
    return path
