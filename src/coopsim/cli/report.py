"""Rendering of the plan report with rich tables, in the task file's units."""

from __future__ import annotations

import math
import textwrap

from rich import box
from rich.console import Console
from rich.markup import escape
from rich.table import Table

from coopsim.planning.plan import Plan
from coopsim.status import Status
from coopsim.robots.ik_rhino import is_rhino_like

PHASE_LABEL = {"home": "home", "single": "single op.", "cooperation": "cooperation",
               "release": "release", "retreat": "retreat", "return": "return"}


#: Smallest widths of the per-phase columns (by their first four letters): a joint value
#: with its joint's name and a speed with its joint and time stay on one line at 80.
TABLE_STYLE = dict(box=box.SIMPLE_HEAD, show_edge=False, pad_edge=False, padding=(0, 1, 0, 0))
MIN_WIDTH = {"phas": 11}


def _ang(v, u):
    return v / u.angle_factor


def _fmt(v, digits=3):
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return "-"
    return f"{v:.{digits}g}"


def _joint_text(v, m, j, u, rate: bool = False) -> str:
    """A joint value (SI) of joint ``j`` of model ``m`` in the file's units: its angle
    unit for a revolute joint, its length unit for a prismatic one."""
    if j is not None and not m.is_revolute[j]:
        return f"{v / u.length_factor:.3g} {u.length}" + ("/s" if rate else "")
    return f"{_ang(v, u):.3g} {u.angle}" + ("/s" if rate else "")


def value_text(status: str, value, plan: Plan, robot_index: int, joint=None) -> str:
    """A status kind's worst value in the file's units (``joint``: the index of the joint
    it belongs to, for JOINT_LIMIT, JOINT_SPEED_LIMIT, JOINT_ACCEL_LIMIT, TORQUE_LIMIT)."""
    if value is None:
        return "-"
    u = plan.workcell.units
    m = plan.workcell.robots[robot_index].model
    bit = Status.__members__.get(status)   # None: a kind this renderer does not know
    if bit in (Status.UNREACHABLE, Status.COLLISION):
        return f"{value / u.length_factor:.3g} {u.length}"
    if bit == Status.ORIENTATION_OUT_OF_REACH:
        if is_rhino_like(m):
            return f"{_ang(value, u):.3g} {u.angle} off the arm's plane"
        return f"{_ang(value, u):.3g} {u.angle} orientation error"
    if bit == Status.JOINT_LIMIT:
        return f"{_joint_text(value, m, joint, u)} beyond"
    if bit in (Status.JOINT_SPEED_LIMIT, Status.JOINT_ACCEL_LIMIT, Status.TORQUE_LIMIT):
        return f"{100 * value:.3g}% of limit"
    if bit == Status.NEAR_SINGULAR:
        return f"manipulability {value:.3g}"
    if bit is not None and bit.name == "DISCONTINUITY":
        if joint is None and not all(m.is_revolute):
            return f"{value:.3g} (rad or m) jump"     # joint unknown: SI as stored
        return f"{_joint_text(value, m, joint, u)} jump"
    return f"{value:.3g}"


def time_scaling_lines(entries) -> list[str]:
    """One line per automatically timed motion: its duration and what binds it."""
    lines = []
    for e in entries or []:
        what = e["motion"]
        if e.get("segment") is not None:
            what += f" segment {e['segment']}" + (f" ({e['name']})" if e.get("name") else "")
        who = "" if len(e["robots"]) != 1 else f" of {e['robots'][0]}"
        head = (f"  {what}{who}: {e['method']} {e['duration']:.3f} s from "
                f"{e['t_start']:.3f} s")
        if e["method"] == "fit":
            head += f" (accel fraction {e['accel_fraction']:.3f})"
        parts = []
        for b in e["binding"][:2]:
            t0, t1 = b["t"]
            s0, s1 = b["s"]
            at = (f"at s = {s0:.2f} ({t0:.3f} s)" if abs(t1 - t0) < 1e-9 else
                  f"s = {s0:.2f}..{s1:.2f} ({t0:.3f}..{t1:.3f} s)")
            parts.append(f"{b['robot']} {b['joint']} {b['kind']} {at}")
        if parts:
            head += "; bound by " + ", ".join(parts)
        pk = e.get("peak_ratio")
        if pk:
            head += ("; sampled peaks " + ", ".join(f"{k} {100 * v:.1f}%"
                                                    for k, v in pk.items() if v > 0))
        lines.append(head)
    return lines


def wrap_line(line: str, width: int) -> list[str]:
    """``line`` wrapped between words to ``width`` columns, the continuation lines
    indented two more than the line itself (so a wrapped entry still reads as one);
    a word longer than the width (a long path) is split."""
    if len(line) <= width:
        return [line]
    lead = line[:len(line) - len(line.lstrip(" "))]
    indent = lead + "  " if len(lead) + 2 < width // 2 else lead
    return textwrap.wrap(line, width=max(width, 20), subsequent_indent=indent,
                         break_on_hyphens=False, break_long_words=True) or [line]


def print_plain(console: Console, line: str) -> None:
    """Print ``line`` (plain text, no markup) wrapped to the console's width."""
    for part in wrap_line(line, console.width):
        console.print(part, markup=False, highlight=False, soft_wrap=True)


def print_time_scaling(entries, console: Console) -> None:
    if entries:
        console.print("[bold]Time scaling[/bold] (the fastest timing within every robot's "
                      "limits):", highlight=False)
        for line in time_scaling_lines(entries):
            print_plain(console, line)


def print_report(plan: Plan, console: Console | None = None) -> None:
    console = console or Console()
    rep = plan.report
    u = plan.workcell.units
    console.print(f"[bold]{escape(rep.get('task') or plan.task_name)}[/bold]: "
                  f"{rep['n_samples']} samples"
                  f" over {rep['duration']:.3f} s"
                  + (f" at {rep['rate']:g} Hz" if rep.get("rate") else ""),
                  markup=True, highlight=False)
    if rep.get("leader"):
        console.print(f"leader-follower: the cooperation path is {rep['leader']}'s tool frame; "
                      "the other robots follow it", markup=False, highlight=False)
    # compact tables (no vertical rules, short headers): the report fits 80 columns; a
    # cell too wide wraps (overflow "fold"), it is never cut off with an ellipsis
    tb = Table(title="Per robot and phase", **TABLE_STYLE)
    for col in ("robot", "phase", "reach", "min limit margin", "peak speed: % of limit",
                "min manip."):
        tb.add_column(col, justify="left" if col in ("robot", "phase") else "right",
                      overflow="fold", min_width=MIN_WIDTH.get(col[:4]))
    errors = []
    for i, r in enumerate(rep["robots"]):
        m = plan.workcell.robots[i].model
        first = True
        pos_err = rot_err = 0.0
        for ph, s in r["phases"].items():
            if not s:
                continue
            j = s["peak_speed_joint"]
            if math.isfinite(s["peak_speed_limit"]):
                speed = (f"{100 * s['peak_speed_ratio']:.3g}% {m.joint_names[j]} "
                         f"{s['peak_speed_time']:.2f} s")
            else:
                speed = f"{_joint_text(s['peak_speed'], m, j, u, rate=True)} (no limit)"
            jm = s["min_limit_margin_joint"]
            margin = f"{_joint_text(s['min_limit_margin'], m, jm, u)} ({m.joint_names[jm]})"
            reach = "[green]yes[/green]" if s["reachable"] else "[red]no[/red]"
            pos_err = max(pos_err, s["max_pos_error"])
            rot_err = max(rot_err, s["max_rot_error"])
            tb.add_row(escape(r["name"]) if first else "", PHASE_LABEL.get(ph, ph), reach,
                       margin, speed, _fmt(s["min_manipulability"]))
            first = False
        errors.append(f"{r['name']} {pos_err / u.length_factor:.2g} {u.length}, "
                      f"{_ang(rot_err, u):.2g} {u.angle}")
    console.print(tb)
    print_plain(console, "Largest pose error |FK(q) - target| over all phases: "
                + "; ".join(errors))
    cr = rep["constraint_residual"]
    print_plain(console, f"Worst residual of conditions (2) and (3) while holding the "
                f"object: position {cr['position'] / u.length_factor:.3g} {u.length}, "
                f"rotation {_ang(cr['rotation'], u):.3g} {u.angle}")
    print_time_scaling(rep.get("time_scaling"), console)
    for key in ("interference", "dynamics"):
        res = getattr(plan, key, None)
        if res is not None and hasattr(res, "summary_lines"):
            for line in res.summary_lines(u):
                print_plain(console, line)
    v = rep["violations"]
    if not v:
        console.print("[bold green]Feasible:[/bold green] no status bit set for any robot "
                      "at any sample.")
        return
    # one line per violation (not a table): status names are long single words, and a
    # line that does not fit 80 columns wraps between words instead of cutting cells
    console.print("[bold]Infeasible: first violation of each kind[/bold]")
    names = [r.name for r in plan.robots]
    for row in v:
        i = names.index(row["robot"])
        j = row.get("worst_joint")
        joint = "" if j is None else f"joint {plan.workcell.robots[i].model.joint_names[j]}  "
        worst_at = "" if row["worst_time"] is None else f" at {row['worst_time']:.3f} s"
        between = " between samples" if row.get("first_between_samples") else ""
        print_plain(console, f"  {row['robot']}  {row['status']}  {joint}first at "
                    f"{row['first_time']:.3f} s{between} ({row['first_phase']}), {row['count']} "
                    f"samples; worst "
                    f"{value_text(row['status'], row['worst_value'], plan, i, j)}{worst_at}")
    console.print("[bold red]Infeasible.[/bold red]")
