"""``best.yaml``: the task file's own text with a candidate applied, comments kept.

The numbers a candidate changes are replaced where they are written (at the YAML
nodes' positions, found with PyYAML's composer), in the form the file uses: the
position column of 3x4 ``[R | p]`` rows (and the rotation entries, when the candidate
turns the frame), ``position`` / ``euler`` / ``axis_angle`` / ``quaternion`` /
``rotation`` of a mapping, ``identity`` or a missing pose replaced by a flow mapping.
Everything else - comments, layout, key order - stays as written. Relative paths
(model files, a separate workcell file) are rewritten relative to the output folder, so
that the file runs from there. The result is loaded again and compared with the
candidate (:func:`best_files` raises if they differ: that would be a bug).
"""

from __future__ import annotations

import json
import math
import os
from pathlib import Path

import numpy as np
import yaml

from coopsim.fileio.model_file import builtin_models, builtin_urdf_models, resolve_model_path
from coopsim.fileio.task_file import task_from_data
from coopsim.fileio.yamlsrc import load_yaml_text
from coopsim.layout.template import (TaskTemplate, candidate_frames, candidate_task,
                                     timing_changes)
from coopsim.spatial import (DEFAULT_EULER, axis_angle_from_matrices, euler_from_matrices,
                             quaternions_from_matrices)

#: Name of the edited copy of a separate workcell file, next to best.yaml.
BEST_WORKCELL = "best-workcell.yaml"


def fmt(v: float) -> str:
    """A number as written in best.yaml: 12 significant digits, no ``-0``."""
    v = float(v)
    if abs(v) < 1e-12:
        return "0"
    s = f"{v:.12g}"
    if "e" not in s and "." in s:
        s = s.rstrip("0").rstrip(".")
    return s


class TextEdits:
    """Replacements of spans of one text, applied together."""

    def __init__(self, text: str):
        self.text = text
        self.edits: list[tuple[int, int, str]] = []

    def replace(self, node, new: str) -> None:
        self.edits.append((node.start_mark.index, node.end_mark.index, new))

    def insert(self, index: int, new: str) -> None:
        self.edits.append((index, index, new))

    def apply(self) -> str:
        out = self.text
        last = math.inf
        for a, b, new in sorted(self.edits, key=lambda e: (e[0], e[1]), reverse=True):
            if b > last:
                raise RuntimeError("overlapping edits of the YAML text")
            out = out[:a] + new + out[b:]
            last = a
        return out


def _child(node, key):
    """The value node of ``key`` in a mapping node (or item ``key`` of a sequence)."""
    if isinstance(node, yaml.SequenceNode):
        return node.value[key]
    if isinstance(node, yaml.MappingNode):
        for k, v in node.value:
            if k.value == key:
                return v
    return None


def _node_at(root, path):
    node = root
    for key in path:
        node = _child(node, key)
        if node is None:
            return None
    return node


def _set_number(ed: TextEdits, node, old, new: float, tol=1e-12) -> None:
    """Replace a scalar number node when the value really changed."""
    try:
        same = abs(float(old) - new) <= tol * max(1.0, abs(new))
    except (TypeError, ValueError):
        same = False
    if not same:
        ed.replace(node, fmt(new))


def _set_numbers(ed, seq_node, old_values, new_values):
    for node, old, new in zip(seq_node.value, old_values, new_values):
        _set_number(ed, node, old, new)


def _flow_list(vals) -> str:
    return "[" + ", ".join(fmt(v) for v in vals) + "]"


def _insert_entry(ed: TextEdits, mapping_node, key: str, value_text: str) -> None:
    """Add ``key: value`` to a mapping: after its last entry in a flow mapping
    (``{a: 1, key: value}``), before its first key in a block mapping (same
    indentation; that also works for a mapping that starts on a sequence's dash line)."""
    first = mapping_node.value[0][0] if mapping_node.value else None
    if first is None:                # {} : replace the whole mapping
        ed.replace(mapping_node, f"{{{key}: {value_text}}}")
        return
    if mapping_node.flow_style:
        ed.insert(mapping_node.value[-1][1].end_mark.index, f", {key}: {value_text}")
        return
    col = first.start_mark.column
    ed.insert(first.start_mark.index, f"{key}: {value_text}\n" + " " * col)


def _rotation_entries(R, form: str, old, units):
    """Rotation ``R`` in the form of the file (``euler``/``axis_angle``/``quaternion``/
    ``rotation``), angles in the file's unit; ``old`` the values written."""
    A = units.angle_factor
    if form == "euler":
        conv = old.get("convention", DEFAULT_EULER)
        ang = euler_from_matrices(R, conv, continuous=False) / A
        return [float(a) for a in ang]
    if form == "axis_angle":
        rv = axis_angle_from_matrices(R, continuous=False)
        ang = float(np.linalg.norm(rv))
        if ang < 1e-12:
            axis = np.array(old["axis_angle"][:3], dtype=float)
            return [*map(float, axis), 0.0]
        return [*map(float, rv / ang), ang / A]
    if form == "quaternion":
        q = quaternions_from_matrices(R, continuous=False)
        if np.dot(q, np.array(old["quaternion"], dtype=float)) < 0:
            q = -q
        return [float(v) for v in q]
    return [float(v) for v in R.ravel()]


def edit_frame(ed: TextEdits, parent_node, key: str, node, value, X, units) -> None:
    """Write frame ``X`` (SI) over the frame ``value`` written at ``node`` (the value of
    ``key`` in ``parent_node``; None when the key is missing), in the file's form."""
    L = units.length_factor
    p = X[:3, 3] / L
    R = X[:3, :3]
    rot_changed = None

    def full_mapping():
        parts = [f"position: {_flow_list(p)}"]
        if not np.allclose(R, np.eye(3), atol=1e-12):
            parts.append(f"euler: {_flow_list(euler_from_matrices(R, DEFAULT_EULER, continuous=False) / units.angle_factor)}")
        return "{" + ", ".join(parts) + "}"

    if node is None:
        _insert_entry(ed, parent_node, key, full_mapping())
        return
    if isinstance(node, yaml.ScalarNode):             # identity, or nothing written
        if node.start_mark.index == node.end_mark.index:
            ed.insert(node.start_mark.index, " " + full_mapping())
        else:
            ed.replace(node, full_mapping())
        return
    if isinstance(node, yaml.SequenceNode):          # 3x4 or 4x4 rows
        M = np.array(value, dtype=float)
        new = np.vstack([np.hstack([R, p[:, None]]), [[0, 0, 0, 1]]])
        for i in range(3):
            row = node.value[i]
            for j in range(4):
                _set_number(ed, row.value[j], M[i, j], new[i, j])
        return
    # a mapping: position plus at most one rotation
    pos_node = _child(node, "position")
    if pos_node is None:
        if not np.allclose(p, 0.0, atol=1e-12):
            _insert_entry(ed, node, "position", _flow_list(p))
    else:
        _set_numbers(ed, pos_node, value["position"], p)
    form = next((k for k in ("euler", "axis_angle", "quaternion", "rotation") if k in value),
                None)
    from coopsim.fileio.frames import frame_from_value
    R_old = frame_from_value(value, units)[:3, :3]
    rot_changed = not np.allclose(R_old, R, atol=1e-13)
    if not rot_changed:
        return
    if form is None:
        ang = euler_from_matrices(R, DEFAULT_EULER, continuous=False) / units.angle_factor
        _insert_entry(ed, node, "euler", _flow_list(ang))
        return
    new_vals = _rotation_entries(R, form, value, units)
    rnode = _child(node, form)
    if form == "rotation":
        old_flat = np.array(value["rotation"], dtype=float).ravel()
        leaves = [leaf for row in rnode.value for leaf in row.value]
        for leaf, old, new in zip(leaves, old_flat, new_vals):
            _set_number(ed, leaf, old, new)
    else:
        _set_numbers(ed, rnode, value[form], new_vals)


def _rel(target: Path, out_dir: Path) -> str:
    try:
        return os.path.relpath(target.resolve(), out_dir.resolve())
    except ValueError:      # another drive (Windows)
        return str(target.resolve())


def _rewrite_model_paths(ed, root, wpath, wdata, src, out_dir):
    """Model files and URDF package folders given as relative paths: rewritten relative
    to ``out_dir``, where best.yaml (or best-workcell.yaml) is written."""
    shipped = set(builtin_models()) | set(builtin_urdf_models())
    wnode = _node_at(root, wpath)
    robots = _child(wnode, "robots")

    def rel_dirs(node, dirs):
        for leaf, d in zip(node.value, dirs):
            if not Path(d).is_absolute() and src.base_dir is not None:
                ed.replace(leaf, json.dumps(_rel(Path(src.base_dir) / d, out_dir)))

    if isinstance(wdata.get("package_dirs"), list):
        rel_dirs(_child(wnode, "package_dirs"), wdata["package_dirs"])
    for k, entry in enumerate(wdata["robots"]):
        rnode = robots.value[k]
        if isinstance(entry.get("package_dirs"), list):
            rel_dirs(_child(rnode, "package_dirs"), entry["package_dirs"])
        geo = entry.get("geometry")           # a URDF's geometry side file
        if isinstance(geo, str) and not Path(geo).is_absolute() and src.base_dir is not None:
            ed.replace(_child(rnode, "geometry"),
                       json.dumps(_rel(Path(src.base_dir) / geo, out_dir)))
        name = entry["model"]
        if name in shipped:
            continue
        target = resolve_model_path(name, src.base_dir)
        ed.replace(_child(rnode, "model"), json.dumps(_rel(target, out_dir)))


def best_files(template: TaskTemplate, variables, values, out_dir) -> dict[str, str]:
    """The texts to write into ``out_dir``: ``{"best.yaml": text}``, and the edited
    workcell file (:data:`BEST_WORKCELL`) when the task keeps its workcell in a separate
    file. Checked: loading them gives the candidate's task."""
    out_dir = Path(out_dir)
    frames = candidate_frames(template, variables, values)
    task_ed = TextEdits(template.text)
    task_root = yaml.compose(template.text)
    separate = template.workcell_doc is not None
    if separate:
        wdata, wsrc, wp = template.workcell_doc
        wc_ed = TextEdits(template.workcell_text)
        wc_root = yaml.compose(template.workcell_text)
        wpath = (wp,) if wp else ()
    else:
        wdata, wsrc = template.data["workcell"], template.source
        wc_ed, wc_root, wpath = task_ed, task_root, ("workcell",)
    units = template.workcell_units
    for (target, robot), val in frames.items():
        if target == "duration_scale":
            for path, new in timing_changes(template.data.get("phases") or [], val):
                old = template.data["phases"]
                for key in path:
                    old = old[key]
                _set_number(task_ed, _node_at(task_root, ("phases", *path)), old, new)
        elif target == "object":
            obj_node = _node_at(wc_root, (*wpath, "object"))
            edit_frame(wc_ed, obj_node, "pose", _child(obj_node, "pose"),
                       wdata["object"].get("pose"), val, units)
        else:
            k = next(i for i, r in enumerate(wdata["robots"]) if r["name"] == robot)
            rnode = _node_at(wc_root, (*wpath, "robots", k))
            key = "base" if target == "base" else "grasp"
            edit_frame(wc_ed, rnode, key, _child(rnode, key), wdata["robots"][k][key], val, units)
    _rewrite_model_paths(wc_ed, wc_root, wpath, wdata, wsrc, out_dir)
    files = {}
    if separate:
        wc_text = wc_ed.apply()
        files[BEST_WORKCELL] = wc_text
        task_ed.replace(_child(task_root, "workcell"), json.dumps(BEST_WORKCELL))
    files["best.yaml"] = task_ed.apply()
    _verify(template, variables, values, files, out_dir)
    return files


def _verify(template, variables, values, files, out_dir):
    """Load the edited texts and compare them with the candidate (SI, 1e-9)."""
    data, src = load_yaml_text(files["best.yaml"], str(out_dir / "best.yaml"), out_dir)
    wdoc = None
    if BEST_WORKCELL in files:
        wd, ws = load_yaml_text(files[BEST_WORKCELL], str(out_dir / BEST_WORKCELL), out_dir)
        wdoc = (wd["workcell"], ws, "workcell") if isinstance(wd, dict) and "workcell" in wd \
            else (wd, ws, "")
    got = task_from_data(data, src, workcell_doc=wdoc)
    want = candidate_task(template, variables, values)
    problems = []
    for a, b in zip(got.workcell.robots, want.workcell.robots):
        for f in ("X_RB", "X_PT"):
            if not np.allclose(getattr(a, f), getattr(b, f), atol=1e-9):
                problems.append(f"{a.name}.{f}")
        if a.model.name != b.model.name or a.model.n != b.model.n:
            problems.append(f"{a.name}.model")
    if not np.allclose(got.workcell.object.X_RP0, want.workcell.object.X_RP0, atol=1e-9):
        problems.append("object.pose")
    for i, (pa, pb) in enumerate(zip(got.phases, want.phases)):
        for f in ("timing", "approach_timing"):
            ta, tb = getattr(pa, f), getattr(pb, f)
            if (ta.Tf is None) != (tb.Tf is None) or (ta.Tf is not None and not np.allclose(
                    [ta.T1, ta.T2, ta.Tf], [tb.T1, tb.T2, tb.Tf], atol=1e-9)):
                problems.append(f"phases[{i}].{f}")
        for j, (va, vb) in enumerate(zip(pa.vias, pb.vias)):
            if not np.allclose(va.X, vb.X, atol=1e-9):
                problems.append(f"phases[{i}].vias[{j}]")
    if problems:
        raise RuntimeError(f"best.yaml does not reproduce the candidate ({', '.join(problems)})")
