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


def write_drives_csv(plan, path, controller: str = "mark4") -> Path:
    """Write the drive signals as CSV: ``t``, then per robot and joint
    ``<robot>.<joint>.counts``, ``.motor_rpm``, ``.motor_torque``.

    Written atomically (a temporary file in the same folder, then ``os.replace``),
    so a reader never sees a half-written file.

    Returns
    -------
    Path
        The written file.
    """
    sig = drive_signals(plan, controller)
    names = ["t"] + [k for k in sig if k != "t" and k.rsplit(".", 1)[1] in CSV_FIELDS]
    cols = np.column_stack([np.asarray(sig[k], dtype=float) for k in names])
    fmt = ["%.12g"] + ["%d" if k.endswith(".counts") else "%.12g" for k in names[1:]]
    path = Path(path)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(fd, "w", newline="") as fh:
            np.savetxt(fh, cols, fmt=fmt, delimiter=",", header=",".join(names), comments="")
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
