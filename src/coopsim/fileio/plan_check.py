"""Reading and checking ``plan.json`` before a plan is rebuilt from it (``coopsim view``).

:func:`read_plan_data` reads a regular file of bounded size as strict JSON (no ``NaN`` or
``Infinity`` tokens, integers of bounded size, bounded nesting) and checks every value
the viewer uses: types, shapes (``(N, n)`` joints for ``N`` samples), finite numbers,
proper rigid transforms (a reflection is refused), known joint types, phase names and
status bits in range. Every problem is an :class:`InputError` naming the file, the
field path (``robots[0].status[12]``) and, for JSON syntax, the line.
"""

from __future__ import annotations

import json
import re

import numpy as np

from coopsim.errors import InputError, printable
from coopsim.fileio.yamlsrc import MAX_ABS, MAX_DEPTH, check_name, read_text_file
from coopsim.spatial import check_transform

#: Largest plan.json read (bytes): a plan at the sample limit writes about 1.5 GB.
MAX_PLAN_BYTES = 4 * 1024 ** 3
#: Longest integer literal accepted in plan.json (characters).
MAX_INT_CHARS = 20
#: Every status bit a plan may set (coopsim.status.Status) fits in this mask.
STATUS_MASK = 0xFFFF
JOINT_TYPES = ("revolute", "prismatic")
CONVENTIONS = ("standard", "modified", "chain")
SHAPES = ("box", "plate", "cylinder", "mesh")

#: Triangles of one mesh in a plan.json at most (as mesh files, fileio.mesh_file).
MAX_MESH_FACES = 200_000


#: A robot's colour: ``#rrggbb`` (the same rule as task files and the viewer's data).
_COLOR_RE = re.compile(r"#[0-9a-fA-F]{6}")


class _Bad(Exception):
    """A problem at a field path (turned into an InputError with the file name)."""

    def __init__(self, message: str, path: str):
        super().__init__(message)
        self.message, self.path = message, path


def _constant(token):
    raise ValueError(f"{token} is not a JSON number (a plan writes null for a missing value)")


def _int(text: str):
    if len(text) > MAX_INT_CHARS:
        raise ValueError(f"an integer of {len(text)} digits is out of range")
    return int(text)


def _depth_ok(text: str) -> int:
    """Deepest bracket nesting outside strings (an iterative scan: json's parser recurses)."""
    depth = best = 0
    # strip strings first (escaped quotes included) so brackets in names do not count
    for m in re.finditer(r'"(?:[^"\\]|\\.)*"|[\[\]{}]', text):
        tok = m.group()
        if tok in "[{":
            depth += 1
            best = max(best, depth)
            if best > MAX_DEPTH:
                return best
        elif tok in "]}":
            depth -= 1
    return best


def read_plan_data(path) -> dict:
    """The JSON data of ``plan.json``, checked (see the module docstring)."""
    name = str(path)
    text = read_text_file(path, MAX_PLAN_BYTES, "plan file")
    if _depth_ok(text) > MAX_DEPTH:
        raise InputError(f"nested more than {MAX_DEPTH} levels deep: not a plan written by "
                         "coopsim", None, name)
    try:
        data = json.loads(text, parse_constant=_constant, parse_int=_int)
    except json.JSONDecodeError as exc:
        raise InputError(f"not valid JSON: {exc.msg} (column {exc.colno})", None, name,
                         exc.lineno) from None
    except (ValueError, RecursionError) as exc:
        raise InputError(f"not a valid plan file: {exc}", None, name) from None
    from coopsim.fileio.planjson import expand_arrays
    try:
        expand_arrays(data)           # version 2: base64 arrays (see fileio.planjson)
    except (ValueError, KeyError, TypeError) as exc:
        raise InputError(f"a malformed array: {exc}", None, name) from None
    try:
        check_plan_data(data)
    except _Bad as bad:
        raise InputError(bad.message, bad.path or None, name) from None
    return data


# --- the checks ----------------------------------------------------------------------

def _j(path, key):
    return f"{path}[{key}]" if isinstance(key, int) else (f"{path}.{key}" if path else key)


def _dict(d, path):
    if not isinstance(d, dict):
        raise _Bad(f"expected a mapping, got {_kind(d)}", path)
    return d


def _list(v, path, min_len=0):
    if not isinstance(v, list):
        raise _Bad(f"expected a list, got {_kind(v)}", path)
    if len(v) < min_len:
        raise _Bad(f"expected at least {min_len} entries, got {len(v)}", path)
    return v


def _kind(v) -> str:
    return {dict: "a mapping", list: "a list", str: "text", bool: "a boolean",
            type(None): "null"}.get(type(v), type(v).__name__)


def _key(d, key, path):
    if key not in d:
        raise _Bad("missing required field", _j(path, key))
    return d[key]


def _str(d, key, path, choices=None, optional=False):
    v = d.get(key) if optional else _key(d, key, path)
    if v is None and optional:
        return None
    if not isinstance(v, str):
        raise _Bad(f"expected text, got {_kind(v)}", _j(path, key))
    if choices is not None and v not in choices:
        raise _Bad(f"unknown value {printable(repr(v), 60)}: use one of {', '.join(choices)}",
                   _j(path, key))
    return v


def _num(d, key, path, optional=False, nonneg=False, positive=False):
    v = d.get(key) if optional else _key(d, key, path)
    if v is None and optional:
        return None
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        raise _Bad(f"expected a number, got {_kind(v)}", _j(path, key))
    v = float(v)
    if not np.isfinite(v) or abs(v) > MAX_ABS:
        raise _Bad(f"number {v:g} out of range", _j(path, key))
    if nonneg and v < 0 or positive and v <= 0:
        raise _Bad(f"must be {'positive' if positive else '>= 0'}, got {v:g}", _j(path, key))
    return v


def _array(v, path, shape, nonneg=False):
    """A finite float array of ``shape`` (``None`` entries: any length)."""
    if not isinstance(v, (list, np.ndarray)):   # ndarray: a version-2 array, decoded
        raise _Bad(f"expected a list, got {_kind(v)}", path)
    try:
        arr = np.array(v, dtype=float)
    except (TypeError, ValueError):
        raise _Bad("expected numbers in rows of equal length", path) from None
    if arr.ndim != len(shape) or any(s is not None and s != a for s, a in zip(shape, arr.shape)):
        want = "(" + ", ".join("N" if s is None else str(s) for s in shape) + ")"
        raise _Bad(f"expected shape {want}, got {arr.shape}", path)
    bad = ~np.isfinite(arr) | (np.abs(arr) > MAX_ABS)
    if np.any(bad):
        idx = tuple(int(i) for i in np.argwhere(bad)[0])
        raise _Bad(f"number out of range at index {idx}", path)
    if nonneg and np.any(arr < 0):
        raise _Bad("must not be negative", path)
    return arr


def _frame(d, key, path):
    p = _j(path, key)
    X = _array(_key(d, key, path), p, (4, 4))
    try:
        check_transform(X, None)
    except InputError as exc:
        raise _Bad(exc.message, p) from None
    return X


def _name(d, key, path, column=False):
    v = _key(d, key, path)
    try:
        check_name(v, column)
    except ValueError as exc:
        raise _Bad(str(exc), _j(path, key)) from None
    return v


def _mesh(d, path):
    """A mesh entry: vertices ``(V, 3)``, faces ``(F, 3)`` indices into them."""
    m = _dict(_key(d, "mesh", path), _j(path, "mesh"))
    mp = _j(path, "mesh")
    V = _array(_key(m, "vertices", mp), _j(mp, "vertices"), (None, 3))
    F = _array(_key(m, "faces", mp), _j(mp, "faces"), (None, 3))
    if len(F) == 0 or len(F) > MAX_MESH_FACES:
        raise _Bad(f"expected 1 to {MAX_MESH_FACES} triangles, got {len(F)}", _j(mp, "faces"))
    if np.any(F != np.round(F)) or np.any(F < 0) or np.any(F >= len(V)):
        raise _Bad(f"faces must be indices of the {len(V)} vertices", _j(mp, "faces"))


def _visual_meshes(items, path, n):
    """A robot's visual meshes: ``[{frame: 0..n, vertices, faces}]`` (arrays as lists or
    base64 objects)."""
    from coopsim.fileio.planjson import decode_array
    for k, v in enumerate(_list(items, path)):
        vp = _j(path, k)
        _dict(v, vp)
        fr = _key(v, "frame", vp)
        if isinstance(fr, bool) or not isinstance(fr, int) or not 0 <= fr <= n:
            raise _Bad(f"expected a joint frame index 0..{n}, got {printable(repr(fr), 40)}",
                       _j(vp, "frame"))
        try:
            V = decode_array(_key(v, "vertices", vp), float)
            F = decode_array(_key(v, "faces", vp), float)
        except (ValueError, KeyError, TypeError) as exc:
            raise _Bad(f"a malformed array: {exc}", vp) from None
        if V.ndim != 2 or V.shape[1:] != (3,) or not np.all(np.isfinite(V)):
            raise _Bad(f"expected (V, 3) finite vertices, got shape {V.shape}",
                       _j(vp, "vertices"))
        if F.ndim != 2 or F.shape[1:] != (3,) or len(F) > MAX_MESH_FACES:
            raise _Bad(f"expected (F, 3) faces, at most {MAX_MESH_FACES}, got shape "
                       f"{F.shape}", _j(vp, "faces"))
        if np.any(F != np.round(F)) or np.any(F < 0) or np.any(F >= len(V)):
            raise _Bad(f"faces must be indices of the {len(V)} vertices", _j(vp, "faces"))


def check_plan_data(d) -> None:
    """Check the data of a ``plan.json`` (raises :class:`_Bad` with the field path)."""
    _dict(d, "")
    from coopsim.fileio.planjson import FORMAT, FORMAT_VERSION
    from coopsim.planning.plan import PHASES
    if d.get("format") != FORMAT:
        raise _Bad(f"not a coopsim plan (expected format {FORMAT!r})", "format")
    version = d.get("version")
    if version not in range(1, FORMAT_VERSION + 1) or isinstance(version, bool):
        raise _Bad(f"unsupported version {printable(repr(version), 40)} (this coopsim reads "
                   f"versions 1 to {FORMAT_VERSION})", "version")
    units = _dict(_key(d, "units", ""), "units")
    _dict(_key(units, "declared", "units"), "units.declared")
    wc = _dict(_key(d, "workcell", ""), "workcell")
    robots_wc = _list(_key(wc, "robots", "workcell"), "workcell.robots", 1)
    joints_n = []
    for i, r in enumerate(robots_wc):
        p = f"workcell.robots[{i}]"
        _dict(r, p)
        _name(r, "name", p, column=True)
        _str(r, "model", p)
        color = _str(r, "color", p, optional=True)
        if color is not None and not _COLOR_RE.fullmatch(color):
            raise _Bad(f"expected a colour like '#1f77b4' (# and 6 hex digits), got "
                       f"{printable(repr(color), 40)}", _j(p, "color"))
        _str(r, "convention", p, CONVENTIONS)
        js = _list(_key(r, "joints", p), _j(p, "joints"), 1)
        for k, jt in enumerate(js):
            jp = f"{p}.joints[{k}]"
            _dict(jt, jp)
            _str(jt, "name", jp)
            _str(jt, "type", jp, JOINT_TYPES)
            for key in ("a", "alpha", "d", "theta", "q_min", "q_max"):
                _num(jt, key, jp)
            if _num(jt, "q_min", jp) >= _num(jt, "q_max", jp):
                raise _Bad("q_min must be below q_max", _j(jp, "q_min"))
            for key in ("qd_max", "qdd_max", "tau_max"):
                _num(jt, key, jp, optional=True, positive=True)
            _num(jt, "link_radius", jp, nonneg=True)
        n = len(js)
        joints_n.append(n)
        for key in ("X_RB", "X_PT", "X_base", "X_tool"):
            _frame(r, key, p)
        if r.get("convention") == "chain":     # a general chain (URDF): joint placements
            Ts = _list(_key(r, "joint_T", p), _j(p, "joint_T"), n)
            if len(Ts) != n:
                raise _Bad(f"expected {n} joint placements, got {len(Ts)}", _j(p, "joint_T"))
            for k in range(n):
                _frame({"T": Ts[k]}, "T", f"{p}.joint_T[{k}]")
        if r.get("visual_meshes") is not None:
            _visual_meshes(r["visual_meshes"], _j(p, "visual_meshes"), n)
        if r.get("visual_meshes_of") is not None:   # the meshes of an earlier robot
            j = r["visual_meshes_of"]
            if (isinstance(j, bool) or not isinstance(j, int) or not 0 <= j < i
                    or not isinstance(robots_wc[j], dict)
                    or robots_wc[j].get("visual_meshes") is None
                    or len(robots_wc[j].get("joints") or ()) != n):
                raise _Bad(f"expected the index of an earlier robot with visual_meshes and "
                           f"{n} joints, got {printable(repr(j), 40)}", _j(p, "visual_meshes_of"))
        for key in ("q_home", "q_start"):
            _array(_key(r, key, p), _j(p, key), (n,))
        _num(r, "tool_length", p, nonneg=True)
        _num(r, "tool_radius", p, nonneg=True)
    o = _dict(_key(wc, "object", "workcell"), "workcell.object")
    op = "workcell.object"
    _str(o, "name", op)
    shape = _str(o, "shape", op, SHAPES)
    size = _array(_key(o, "size", op), _j(op, "size"), (2 if shape == "cylinder" else 3,))
    if np.any(size <= 0):
        raise _Bad("sizes must be positive", _j(op, "size"))
    _num(o, "mass", op, positive=True)
    _array(_key(o, "com", op), _j(op, "com"), (3,))
    _array(_key(o, "inertia", op), _j(op, "inertia"), (3, 3))
    _frame(o, "X_RP0", op)
    if shape == "mesh" or "mesh" in o:
        _mesh(o, op)
    for i, b in enumerate(_list(wc.get("obstacles", []), "workcell.obstacles")):
        bp = f"workcell.obstacles[{i}]"
        _dict(b, bp)
        _str(b, "name", bp)
        _frame(b, "X_RO", bp)
        h = _array(_key(b, "half_extents", bp), _j(bp, "half_extents"), (3,))
        if np.any(h <= 0):
            raise _Bad("half extents must be positive", _j(bp, "half_extents"))
        if "mesh" in b:
            _mesh(b, bp)
    _num(wc, "floor_z", "workcell", optional=True)
    _array(_key(wc, "gravity", "workcell"), "workcell.gravity", (3,))
    _str(wc, "name", "workcell")

    t = _array(_key(d, "t", ""), "t", (None,))
    N = len(t)
    if N < 1:
        raise _Bad("a plan needs at least one sample", "t")
    if N > 1 and np.any(np.diff(t) < 0):
        raise _Bad(f"times must not decrease (at sample {int(np.argmax(np.diff(t) < 0)) + 1})",
                   "t")
    phase = _list(_key(d, "phase", ""), "phase")
    if len(phase) != N:
        raise _Bad(f"expected {N} entries (one per sample), got {len(phase)}", "phase")
    for k, ph in enumerate(phase):
        if not isinstance(ph, str) or ph not in PHASES:
            raise _Bad(f"unknown phase {printable(repr(ph), 40)}: use one of "
                       f"{', '.join(PHASES)}", f"phase[{k}]")
    ob = _dict(_key(d, "object", ""), "object")
    _array(_key(ob, "position", "object"), "object.position", (N, 3))
    quat = _array(_key(ob, "quaternion_xyzw", "object"), "object.quaternion_xyzw", (N, 4))
    if np.any(np.linalg.norm(quat, axis=1) < 1e-9):
        raise _Bad("a zero quaternion is not a rotation", "object.quaternion_xyzw")
    robots = _list(_key(d, "robots", ""), "robots")
    if len(robots) != len(robots_wc):
        raise _Bad(f"expected {len(robots_wc)} robots (as in workcell.robots), got "
                   f"{len(robots)}", "robots")
    for i, (r, n) in enumerate(zip(robots, joints_n)):
        p = f"robots[{i}]"
        _dict(r, p)
        if r.get("name") != robots_wc[i]["name"]:
            raise _Bad("the name differs from workcell.robots", _j(p, "name"))
        for key in ("q", "qd", "qdd"):
            _array(_key(r, key, p), _j(p, key), (N, n))
        st = _list(_key(r, "status", p), _j(p, "status"))
        if len(st) != N:
            raise _Bad(f"expected {N} entries (one per sample), got {len(st)}", _j(p, "status"))
        for k, s in enumerate(st):
            if isinstance(s, bool) or not isinstance(s, int) or not 0 <= s <= STATUS_MASK:
                raise _Bad(f"a status is an integer of bits in [0, {STATUS_MASK}], got "
                           f"{printable(repr(s), 40)}", f"{p}.status[{k}]")
        g = _list(_key(r, "grasped", p), _j(p, "grasped"))
        if len(g) != N or not all(isinstance(x, bool) for x in g):
            raise _Bad(f"expected {N} booleans (one per sample)", _j(p, "grasped"))
        if r.get("tau") is not None:
            _array(r["tau"], _j(p, "tau"), (N, n))
    rep = d.get("report")
    if rep is not None:
        _dict(rep, "report")
        spans = rep.get("phases")
        if spans is not None:
            for k, s in enumerate(_list(spans, "report.phases")):
                sp = f"report.phases[{k}]"
                _dict(s, sp)
                _str(s, "phase", sp, PHASES)
                _num(s, "start", sp)
                _num(s, "end", sp)
        scaled = rep.get("time_scaling")
        if scaled is not None:            # what the plots read of it: the binding spans
            for k, e in enumerate(_list(scaled, "report.time_scaling")):
                ep = f"report.time_scaling[{k}]"
                _dict(e, ep)
                if e.get("binding") is None:
                    continue
                for j, b in enumerate(_list(e["binding"], f"{ep}.binding")):
                    bp = f"{ep}.binding[{j}]"
                    _dict(b, bp)
                    for key in ("robot", "joint", "kind"):
                        _str(b, key, bp)
                    span = _list(_key(b, "t", bp), _j(bp, "t"))
                    if len(span) != 2:
                        raise _Bad(f"expected [start, end], got {len(span)} entries",
                                   _j(bp, "t"))
                    _num({"start": span[0], "end": span[1]}, "start", _j(bp, "t"))
                    _num({"start": span[0], "end": span[1]}, "end", _j(bp, "t"))
    if d.get("task") is not None and not isinstance(d["task"], str):
        raise _Bad(f"expected text, got {_kind(d['task'])}", "task")
