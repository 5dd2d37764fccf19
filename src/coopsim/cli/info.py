"""``coopsim info MODEL``: the robot model's data as tables (the paper's Table 1 items).

Values are shown in the model file's declared units (``model.units``: length and
angle; masses in its mass unit), converted back from the SI values held in memory.
Drive data (motor inertia, friction) are SI, as in the file.
"""

from __future__ import annotations

import numpy as np
from rich.console import Console
from rich.panel import Panel
from rich.markup import escape
from rich.table import Table


def _fmt(v: float, digits: int = 6) -> str:
    if not np.isfinite(v):
        return "-"
    return f"{v:.{digits}g}"


def model_tables(model) -> list:
    """Rich renderables describing ``model``: DH table, limits, links, drives, notes.

    Parameters
    ----------
    model : RobotModel

    Returns
    -------
    list of rich renderables
        Tables ``"Denavit-Hartenberg"``, ``"Joint limits"``, ``"Links"``, ``"Drives"``,
        ``"Base and tool frames"`` and a panel with the model's notes (which values are
        assumed or estimated).
    """
    u = model.units
    L, A, M = u.length_factor, u.angle_factor, u.mass_factor
    lu, au, mu = u.length, u.angle, u.mass
    rev = model.is_revolute

    def joint_unit(i):
        return au if rev[i] else lu

    def joint_value(i, v):
        return v / (A if rev[i] else L)

    if model.is_chain:
        dh = chain_table(model)
    else:
        dh = Table(title=f"{escape(model.name)}: Denavit-Hartenberg ({model.convention})")
        for col in ("i", "joint", "type", f"theta ({au})", f"d ({lu})", f"a ({lu})",
                    f"alpha ({au})"):
            dh.add_column(col, justify="right" if col != "joint" else "left")
        for i in range(model.n):
            var = "q" if rev[i] else ""
            dh.add_row(str(i + 1), escape(model.joint_names[i]), model.joint_types[i],
                       (f"{var}{i + 1} + " if rev[i] else "") + _fmt(model.theta[i] / A),
                       _fmt(model.d[i] / L) + ("" if rev[i] else f" + q{i + 1}"),
                       _fmt(model.a[i] / L), _fmt(model.alpha[i] / A))

    lim = Table(title="Joint limits")
    for col in ("joint", "min", "max", "max speed", "max accel", "max torque/force"):
        lim.add_column(col, justify="left" if col == "joint" else "right")
    for i in range(model.n):
        ju = joint_unit(i)
        lim.add_row(escape(model.joint_names[i]), f"{_fmt(joint_value(i, model.q_min[i]))} {ju}",
                    f"{_fmt(joint_value(i, model.q_max[i]))} {ju}",
                    f"{_fmt(joint_value(i, model.qd_max[i]))} {ju}/s"
                    if np.isfinite(model.qd_max[i]) else "-",
                    f"{_fmt(joint_value(i, model.qdd_max[i]))} {ju}/s^2"
                    if np.isfinite(model.qdd_max[i]) else "-",
                    f"{_fmt(model.tau_max[i])} {'N m' if rev[i] else 'N'}"
                    if np.isfinite(model.tau_max[i]) else "-")

    links = Table(title="Links (centre of mass and inertia in link frame i)")
    for col in ("link", f"mass ({mu})", f"com ({lu})", f"inertia diag ({mu} {lu}^2)",
                f"radius ({lu})"):
        links.add_column(col, justify="left" if col == "link" else "right")
    inertia_factor = u.inertia_factor
    for i in range(model.n):
        com = model.link_com[i] / L
        diag = np.diag(model.link_inertia[i]) / inertia_factor
        links.add_row(str(i + 1), _fmt(model.link_mass[i] / M),
                      "[" + ", ".join(_fmt(c) for c in com) + "]",
                      "[" + ", ".join(_fmt(c) for c in diag) + "]",
                      _fmt(model.link_radius[i] / L))

    drives = Table(title="Drives")
    for col in ("joint", "gear ratio", "counts/motor rev", "counts/joint rev", "counts/deg",
                "motor inertia (kg m^2)", "viscous (N m s/rad)", "coulomb (N m)"):
        drives.add_column(col, justify="left" if col == "joint" else "right")
    per_rev = model.counts_per_joint_rev
    for i in range(model.n):
        drives.add_row(escape(model.joint_names[i]), _fmt(model.gear_ratio[i], 6),
                       _fmt(model.encoder_counts[i], 6),
                       _fmt(per_rev[i], 6) if rev[i] else "-",
                       f"{per_rev[i] / 360.0:.2f}" if rev[i] else "-",
                       _fmt(model.motor_inertia[i]), _fmt(model.viscous_friction[i]),
                       _fmt(model.coulomb_friction[i]))

    frames = Table(title=f"Base and tool frames ([R | p], p in {lu})")
    for col in ("frame", "row 1", "row 2", "row 3"):
        frames.add_column(col, justify="left" if col == "frame" else "right")
    tool_label = "tip link in the last joint frame" if model.is_chain else \
        "tool in the last DH frame"
    for label, X in (("DH frame 0 in the base" if not model.is_chain else
                      "joint frame 0 in the base", model.X_base), (tool_label, model.X_tool)):
        rows = [" ".join(_fmt(v) for v in X[r, :3]) + f" | {_fmt(X[r, 3] / L)}" for r in range(3)]
        frames.add_row(label, *rows)
    if model.tool_length or model.tool_radius:
        frames.caption = (f"gripper drawn as a capsule: length {_fmt(model.tool_length / L)} "
                          f"{lu} beyond the tool frame, radius {_fmt(model.tool_radius / L)} {lu}")

    notes = model.notes or "(no notes)"
    source = f"\nsource: {model.source}" if model.source else ""
    return [dh, lim, links, drives, frames, Panel(notes + source, title="Notes")]


def chain_table(model) -> Table:
    """A general chain (URDF) as its joints: the placement of each moving joint in its
    parent link (fixed joints folded in; xyz in the model's length unit, roll-pitch-yaw
    in its angle unit) and the axis in the joint frame, as a URDF would write them."""
    from coopsim.robots.chain import matrix_rpy
    u = model.units
    L, A = u.length_factor, u.angle_factor
    tab = Table(title=f"{escape(model.name)}: kinematic chain "
                      f"({escape(' -> '.join(model.link_names[:1] + model.link_names[-1:]))})")
    for col in ("i", "joint", "type", "parent -> child link", f"xyz ({u.length})",
                f"rpy ({u.angle})", "axis"):
        tab.add_column(col, justify="left" if col in ("joint", "parent -> child link")
                       else "right")
    ex = model.extras
    origins, axes = ex.get("origins"), ex.get("axes")
    links = model.link_names if len(model.link_names) == model.n + 1 else ("?",) * (model.n + 1)
    for i in range(model.n):
        if origins is not None:
            O, axis = origins[i], axes[i]
        else:           # a chain without its URDF data: kernel frames, z axes
            O, axis = (model.X_base if i == 0 else model.joint_T[i - 1]), np.array([0, 0, 1.0])
        tab.add_row(str(i + 1), escape(model.joint_names[i]), model.joint_types[i],
                    escape(f"{links[i]} -> {links[i + 1]}"),
                    " ".join(_fmt(v / L + 0.0, 5) for v in O[:3, 3]),
                    " ".join(_fmt(v / A + 0.0, 5) for v in matrix_rpy(O[:3, :3])),
                    " ".join(_fmt(v + 0.0, 4) for v in axis))
    return tab


def print_model_info(model, console: Console | None = None) -> None:
    """Print :func:`model_tables` of ``model`` to ``console`` (default: stdout)."""
    console = console or Console()
    for item in model_tables(model):
        console.print(item)
