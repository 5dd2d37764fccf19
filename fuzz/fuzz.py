#!/usr/bin/env python3
"""Mutation fuzzer for coopsim's input files: task files, robot model files, plan.json.

    python fuzz/fuzz.py --cases 20000                # what CI runs (make fuzz FUZZ_CASES=...)
    python fuzz/fuzz.py --cases 1000000 --workers 1  # a long run (docs/fuzzing.md)

Each case is a seed file (the shipped examples, the test data, the shipped models, a
small plan.json and fuzz/corpus/) changed by a structured mutator (values of the parsed
document replaced by edge values, keys deleted, added, duplicated, subtrees moved
between seeds) and/or a text mutator (lines dropped, duplicated, re-indented; YAML
constructs injected: anchors, aliases, alias bombs, merge keys, tags, deep nesting;
characters flipped). The case runs in a forked worker process, started once and
restarted after a crash, with a memory limit (RLIMIT_AS) and a time limit (an
interval timer in the worker, and a watchdog in the parent that kills a worker stuck
in compiled code). A share of the cases that load is also planned (at a low rate,
with interference and dynamics) and its plan written to plan.json, trajectory.csv and
the viewer, in memory.

Outcomes: ``input_error`` (a clear one-line InputError), ``plan`` (a valid input),
``infeasible`` (a valid task no timing can make feasible: a one-line InfeasibleError,
which the CLI reports with exit status 1), ``crash`` (any other exception, or the worker
killed by a signal), ``hang`` (over the time limit), ``memory`` (MemoryError or the
memory limit), ``message`` (an InputError whose text is not one printable line naming
the file and the line, or an InfeasibleError not on one line). The last four are
findings: each distinct one (by outcome, exception type and the innermost coopsim
frame) is minimised (line-wise delta debugging, re-run in the worker) and saved to
``--out`` (default fuzz/findings/) as the reproducer plus a ``.txt`` with the error.
The run prints the counts and exits 1 if there was any finding.
"""

from __future__ import annotations

import os

# one thread per worker (set before numpy is imported): the fuzzer runs several
# workers, and BLAS threads would only reserve memory under the address-space limit
for _v in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_v, "1")

import argparse  # noqa: E402
import copy  # noqa: E402
import hashlib  # noqa: E402
import json  # noqa: E402
import math  # noqa: E402
import pickle  # noqa: E402
import platform  # noqa: E402
import random  # noqa: E402
import re  # noqa: E402
import resource  # noqa: E402
import shutil  # noqa: E402
import signal  # noqa: E402
import sys  # noqa: E402
import tempfile  # noqa: E402
import time  # noqa: E402
import traceback  # noqa: E402
import warnings  # noqa: E402
from collections import deque  # noqa: E402
from multiprocessing import get_context  # noqa: E402
from multiprocessing.connection import wait  # noqa: E402
from pathlib import Path  # noqa: E402

import yaml  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
CORPUS = Path(__file__).resolve().parent / "corpus"
OUTCOMES = ("input_error", "plan", "infeasible", "crash", "hang", "memory", "message")
FINDINGS = ("crash", "hang", "memory", "message")
#: The names a case is loaded under (errors must name them with a line).
CASE_NAMES = {"task": "case.yaml", "model": "case_model.yaml", "plan": "case_plan.json",
              "urdf": "case.urdf", "mesh": "case_mesh_task.yaml"}
#: The share of each kind of case (``--kinds`` picks some; the first three alone give the
#: cases of the fuzzer before URDF and mesh cases were added, for the same seed).
WEIGHTS = {"task": 0.7, "model": 0.15, "plan": 0.15, "urdf": 0.03, "mesh": 0.03}
#: Samples a planned case may have in the worker (the planner's cap is lowered to this
#: so that every planned case stays well inside the memory limit; hitting it is an
#: InputError, which is what the cap's check must give).
PLAN_SAMPLE_CAP = 20_000
#: Cases a worker holds at once: the one it runs and the next, already in its pipe, so
#: that it never waits for the parent to make a case (only cases of at most
#: PREFETCH_BYTES characters are sent ahead: a larger one could fill the pipe and block
#: the parent until the worker reads it).
QUEUE_DEPTH = 2
PREFETCH_BYTES = 16_384


# --- seeds ----------------------------------------------------------------------------

def load_seeds(corpus_dirs=(), defaults: bool = True) -> dict[str, list[tuple[str, str]]]:
    """``{kind: [(name, text)]}``: the shipped examples and models, the test data, a
    small plan.json, generated meshes and every file of the corpus folders (``*.yaml``
    with a ``joints:`` key are model files, ``*.json`` plans, ``*.urdf`` URDF files,
    ``*.stl`` / ``*.obj`` meshes (binary files as latin-1 text), other ``*.yaml``
    tasks)."""
    seeds = {"task": [], "model": [], "plan": [], "urdf": [], "mesh": []}
    files = sorted((ROOT / "examples").glob("*.yaml")) + [ROOT / "tests/data/two_rhinos.yaml",
                                                          ROOT / "tests/data/puma_slider_task.yaml"]
    files += sorted((ROOT / "src/coopsim/robots/models").glob("*.yaml"))
    files += sorted((ROOT / "src/coopsim/robots/models").glob("*.urdf"))
    files += sorted((ROOT / "src/coopsim/examples/meshes").glob("*.stl"))
    if not defaults:
        files = []
    for d in ([CORPUS] if defaults else []) + list(map(Path, corpus_dirs)):
        files += sorted(p for p in Path(d).glob("*")
                        if p.suffix in (".yaml", ".json", ".urdf", ".stl", ".obj"))
    for p in files:
        if not p.is_file():
            continue
        if p.suffix in (".stl", ".obj"):
            seeds["mesh"].append((p.name, p.read_bytes().decode("latin-1")))
            continue
        text = p.read_text(encoding="utf-8", errors="replace")
        if p.suffix == ".json":
            seeds["plan"].append((p.name, text))
        elif p.suffix == ".urdf":
            seeds["urdf"].append((p.name, text))
        elif "\njoints:" in "\n" + text:
            seeds["model"].append((p.name, text))
        else:
            seeds["task"].append((p.name, text))
    if defaults:
        if not seeds["plan"]:
            seeds["plan"].append(("generated_plan.json", small_plan_json()))
        seeds["mesh"] += [("cube.stl", CUBE_STL), ("cube.obj", CUBE_OBJ)]
    return seeds


def _cube():
    V = [(x, y, z) for x in (0, 1) for y in (0, 1) for z in (0, 1)]
    # two outward-wound triangles per face, vertex k = 4x + 2y + z
    F = [(0, 2, 6), (0, 6, 4), (1, 5, 7), (1, 7, 3), (0, 4, 5), (0, 5, 1), (2, 3, 7),
         (2, 7, 6), (0, 1, 3), (0, 3, 2), (4, 6, 7), (4, 7, 5)]
    return V, F


def _cube_stl() -> str:
    V, F = _cube()
    out = ["solid cube"]
    for f in F:
        out += ["facet normal 0 0 0", " outer loop"]
        out += [f"  vertex {V[k][0]} {V[k][1]} {V[k][2]}" for k in f]
        out += [" endloop", "endfacet"]
    return "\n".join(out + ["endsolid cube", ""])


def _cube_obj() -> str:
    V, F = _cube()
    return "\n".join([f"v {x} {y} {z}" for x, y, z in V] +
                     [f"f {a + 1} {b + 1} {c + 1}" for a, b, c in F] + [""])


CUBE_STL = _cube_stl()
CUBE_OBJ = _cube_obj()


def small_plan_json() -> str:
    """plan.json of the test workcell at 1 sample/s (a small, complete plan)."""
    from coopsim.fileio.export import plan_to_json
    from coopsim.fileio.task_file import load_task_text
    from coopsim.planning.planner import plan_task
    text = (ROOT / "tests/data/two_rhinos.yaml").read_text().replace("rate: 20", "rate: 1")
    plan = plan_task(load_task_text(text, "t.yaml", ROOT / "tests/data"))
    # the report's stage timings are the clock's: fixed, so that the seed (and every
    # plan case made from it) is the same in every run
    timings = plan.report.get("timings") or {}
    for k in timings:
        timings[k] = 0.0
    return plan_to_json(plan)


# --- the mutator ----------------------------------------------------------------------

EDGE_NUMBERS = [0, -1, 1, 2, 0.5, -0.5, 1e-12, -1e-12, 1e-300, 1e12, 1e13, 1e308, -1e308,
                float("nan"), float("inf"), -float("inf"), 10 ** 19, 10 ** 400, 2 ** 63,
                180, 360, 720, -360, 90.0000001, 1e7, 36000, 100000, 3.0e-7]
EDGE_STRINGS = ["", " ", "x" * 300, "a.b", "r[0]", "a\nb", "\x1b[31mred", "\x1b]0;t\x07",
                "\x00", "/dev/zero", "/", ".", "..", "../../etc/passwd", "nul\x00name",
                "rhino_xr3", "puma560", "identity", "cm", "deg", "mm", "rad", "ms", "blend",
                "stop", "axis", "euler", "ZYX", "XYZ", "zyx", "box", "cylinder", "plate",
                "#ff0000", "NaN", "1e3", "yes", "null", "~", "\u202e", "é" * 5, "%s%n",
                "{{x}}", "[red]x[/red]"]
EDGE_OTHER = [None, True, False, [], {}, [[]], [1, 2, 3], [0, 0, 0], {"a": 1}, [None],
              [1, 2, 3, 4], [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]]
EXTRA_KEYS = ["name", "duration", "timing", "T1", "T2", "Tf", "rate", "units", "mode",
              "blend_time", "blend_radius", "distance", "approach", "v_max", "a_max",
              "w_max", "alpha_max", "rotate", "translate", "pose", "axis", "angle",
              "leader", "speed_fraction", "accel_fraction", "obstacles", "floor_z",
              "gravity", "inertia", "com", "mass", "radius", "length", "frame", "limits",
              "max_speed", "max_torque", "drive", "gear_ratio", "tool", "base", "grasp",
              "home", "start", "color", "convention", "rotation", "quaternion", "euler",
              "axis_angle", "position", "shape", "size", "bogus", "<<", "release",
              "retreat", "return", "single", "cooperation", "vias", "workcell",
              "max_accel", "orthonormalize", "time_scaling"]
SNIPPETS = [
    "x: &a [*a]", "x: *undefined", "<<: {rate: 5}", "? [a]: 1", "? {a: 1}: 2",
    "x: !!set {a, b}", "x: !!binary 'AAAA'", "x: !!float abc", "x: !!int 0x",
    "x: !!timestamp 2001-12-14", "x: !!python/object:os.system ls", "x: !!omap [a: 1]",
    "x: " + "[" * 80 + "]" * 80, "x: " + "{a: " * 70 + "1" + "}" * 70,
    "x: 1\nx: 2", "\t- tab", "%YAML 1.1\n---", "--- a\n--- b", "...", "x: |\n  text",
    "x: >-\n  folded", "x: 'unterminated", 'x: "\\u0000"', "x: 0o777", "x: 1_000_000",
    "x: 190:20:30", "x: .NaN", "x: -.inf", "x: 0b1010", "x: 1e400", "x: " + "9" * 500,
    "- &b [1, 2]\n- *b",
]


def bomb(levels: int) -> str:
    lines = ['b0: &b0 ["x", "x", "x", "x", "x", "x", "x", "x", "x"]']
    lines += [f"b{k}: &b{k} [" + ", ".join([f"*b{k - 1}"] * 9) + "]"
              for k in range(1, levels + 1)]
    return "\n".join(lines)


def _pick(node, rng: random.Random, stop: float = 0.3):
    """A random (path, value) of a parsed document: a random descent from the root,
    stopping at each level with probability ``stop`` (cost: the depth, not the size)."""
    path = ()
    while True:
        if isinstance(node, dict) and node:
            keys = list(node)
        elif isinstance(node, list) and node:
            keys = range(len(node))
        else:
            return path, node
        if path and rng.random() < stop:
            return path, node
        k = rng.choice(keys)
        path, node = path + (k,), node[k]


def _set(doc, path, value):
    if not path:
        return value
    node = doc
    for k in path[:-1]:
        node = node[k]
    node[path[-1]] = value
    return doc


def _random_value(rng: random.Random, old=None):
    r = rng.random()
    if isinstance(old, (int, float)) and not isinstance(old, bool) and r < 0.45:
        f = rng.choice([0, -1, 2, 10, 100, 1e6, 1e-6, 1e-12, 1e12, 1.0001, 0.9999, 1e300])
        try:
            v = old * f
            w = old + rng.choice([-1, 1, 0.5, 1e-9])
            i = int(old) if isinstance(old, int) or math.isfinite(old) else old
        except OverflowError:
            v = w = i = float("inf")
        return rng.choice([v, w, -old, i])
    if r < 0.65:
        return rng.choice(EDGE_NUMBERS)
    if r < 0.85:
        return rng.choice(EDGE_STRINGS)
    return copy.deepcopy(rng.choice(EDGE_OTHER))


def mutate_data(doc, rng: random.Random, donors=()):
    """One structured mutation of a parsed document (returns the new document)."""
    path, node = _pick(doc, rng, rng.choice([0.15, 0.3, 0.5]))
    op = rng.random()
    parent = None
    if path:
        parent = doc
        for k in path[:-1]:
            parent = parent[k]
    if op < 0.40:                                     # replace a value
        return _set(doc, path, _random_value(rng, node))
    if op < 0.52 and parent is not None:              # delete
        del parent[path[-1]]
        return doc
    if op < 0.62 and isinstance(node, dict):          # add a key
        node[rng.choice(EXTRA_KEYS)] = _random_value(rng)
        return doc
    if op < 0.70 and isinstance(node, list) and node:  # duplicate / drop / swap elements
        k = rng.randrange(len(node))
        choice = rng.random()
        if choice < 0.4:
            node.insert(k, copy.deepcopy(node[k]))
        elif choice < 0.7:
            node.pop(k)
        else:
            j = rng.randrange(len(node))
            node[k], node[j] = node[j], node[k]
        return doc
    if op < 0.80 and donors:                          # graft a subtree of another seed
        _, sub = _pick(pickle.loads(rng.choice(donors)), rng)
        return _set(doc, path, sub)
    if op < 0.86:                                     # wrap or unwrap
        if isinstance(node, list) and node:
            return _set(doc, path, node[0])
        return _set(doc, path, [node])
    if op < 0.93 and isinstance(node, dict) and node:  # rename a key
        k = rng.choice(list(node))
        node[rng.choice(EXTRA_KEYS + [k.upper() if isinstance(k, str) else k])] = node.pop(k)
        return doc
    return _set(doc, path, _random_value(rng, node))


def mutate_text(text: str, rng: random.Random) -> str:
    """One text mutation (YAML or JSON text)."""
    lines = text.split("\n")
    op = rng.random()
    k = rng.randrange(len(lines)) if lines else 0
    if op < 0.15 and lines:
        del lines[k]
    elif op < 0.25 and lines:
        lines.insert(k, lines[k])
    elif op < 0.35 and lines:
        lines[k] = rng.choice(["  ", "    ", "\t", ""]) + lines[k] if rng.random() < 0.5 \
            else lines[k].lstrip()
    elif op < 0.60:
        snippet = rng.choice(SNIPPETS) if rng.random() < 0.9 else bomb(rng.randint(3, 12))
        indent = (len(lines[k]) - len(lines[k].lstrip())) if lines else 0
        lines.insert(k, "\n".join(" " * indent + s for s in snippet.split("\n")))
    elif op < 0.75 and text:
        i = rng.randrange(len(text))
        ch = rng.choice([chr(rng.randrange(0, 0x80)), chr(rng.randrange(0x80, 0x3000)), "\x00",
                         ":", "-", "[", "{", "&", "*", "!", "#", "'", '"', "\n", "\ufeff"])
        return text[:i] + ch + text[i + 1:] if rng.random() < 0.5 else text[:i] + ch + text[i:]
    elif op < 0.85 and text:
        return text[:rng.randrange(len(text))]
    elif op < 0.95 and len(lines) > 1:
        j = rng.randrange(len(lines))
        lines[k], lines[j] = lines[j], lines[k]
    else:
        i = rng.randrange(len(text) + 1)
        return text[:i] + rng.choice(EDGE_STRINGS) + text[i:]
    return "\n".join(lines)


# --- URDF and mesh cases ----------------------------------------------------------------

#: Files each worker keeps in its folder, which URDF cases name as meshes (relative to
#: the case file): a closed cube, a FIFO, /dev/zero, an empty file, a folder.
FIXTURES = ("cube.stl", "cube.obj", "fifo.stl", "zero.stl", "empty.stl", "folder.stl")
URDF_VALUES = ["nan", "NaN", "inf", "-inf", "1e308", "-1e308", "1e400", "0", "-1", "1e-12",
               "", " ", "1 2", "1 2 3 4", "1,2,3", "abc", "0x10", "1e12 0 0", "nan 0 0",
               "0 0 0", "9" * 400, "\u202e", "&amp;", "revolute", "continuous", "prismatic",
               "fixed", "floating", "planar", "base_link", "tool", "l1", "link1",
               "/dev/zero", "/dev/urandom", "/", "fifo.stl", "zero.stl", "empty.stl",
               "folder.stl", "cube.obj", "cube.stl", "missing.stl", "package://p/cube.stl",
               "package://", "file:///dev/zero", "file://" + "/x" * 300, "x" * 5000]
URDF_ATTRS = ["name", "type", "xyz", "rpy", "value", "ixx", "iyy", "izz", "ixy", "size",
              "radius", "length", "filename", "scale", "lower", "upper", "velocity",
              "effort", "damping", "friction", "link", "joint", "multiplier", "offset"]
URDF_SNIPPETS = [
    '<!DOCTYPE robot [<!ENTITY a "aaaaaaaaaa"><!ENTITY b "&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;">'
    '<!ENTITY c "&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;"><!ENTITY d "&c;&c;&c;&c;&c;&c;&c;&c;&c;&c;">'
    '<!ENTITY e "&d;&d;&d;&d;&d;&d;&d;&d;&d;&d;"><!ENTITY f "&e;&e;&e;&e;&e;&e;&e;&e;&e;&e;">'
    '<!ENTITY g "&f;&f;&f;&f;&f;&f;&f;&f;&f;&f;"><!ENTITY h "&g;&g;&g;&g;&g;&g;&g;&g;&g;&g;">]>',
    '<!DOCTYPE robot [<!ENTITY x SYSTEM "file:///dev/zero">]>',
    '<!DOCTYPE robot [<!ENTITY x SYSTEM "file:///etc/passwd">]>',
    '<!DOCTYPE robot [<!ENTITY x SYSTEM "http://127.0.0.1:9/x">]>',
    '<!DOCTYPE robot [<!ENTITY % p SYSTEM "file:///dev/zero"> %p;]>',
    '<!DOCTYPE robot SYSTEM "fifo.stl">', '<?xml version="1.0" encoding="latin-1"?>',
    "<xi:include xmlns:xi='http://www.w3.org/2001/XInclude' href='/dev/zero'/>",
    "<a>" * 300 + "</a>" * 300, "<a>" * 5000 + "</a>" * 5000, "&x;", "&h;", "&undefined;",
    "<link/>", '<link name=""/>', '<joint name="j" type="revolute"/>',
    '<joint name="jx" type="revolute"><parent link="tool"/><child link="base_link"/></joint>',
    '<link name="base_link"/>', '<mimic joint="j1" multiplier="nan"/>', "<![CDATA[x]]>",
    "<!-- -->", "\x00", "<robot>", "</robot>", '<transmission name="t"/>',
]
_ATTR = re.compile(r'([A-Za-z_:]+)="([^"]*)"')
_NUMBER = re.compile(r"-?\d+(?:\.\d+)?(?:[eE][-+]?\d+)?")


def mutate_urdf(text: str, rng: random.Random) -> str:
    """One XML-level mutation of a URDF text: an attribute's value (edge numbers, NaN,
    huge, paths of special files as meshes), its name, an element removed, doubled or
    moved (lines), entities (billion laughs, external: /dev/zero, a FIFO), deep nesting,
    or a text mutation."""
    op = rng.random()
    attrs = list(_ATTR.finditer(text))
    if op < 0.4 and attrs:
        m = rng.choice(attrs)
        old = m.group(2)
        if rng.random() < 0.3 and _NUMBER.search(old):
            nums = list(_NUMBER.finditer(old))
            n = rng.choice(nums)
            new = old[:n.start()] + rng.choice(URDF_VALUES[:20]) + old[n.end():]
        else:
            new = rng.choice(URDF_VALUES)
        return text[:m.start(2)] + new + text[m.end(2):]
    if op < 0.5 and attrs:
        m = rng.choice(attrs)
        if rng.random() < 0.5:              # drop the attribute
            return text[:m.start()] + text[m.end():]
        return text[:m.start(1)] + rng.choice(URDF_ATTRS) + text[m.end(1):]
    if op < 0.65:
        lines = text.split("\n")
        k = rng.randrange(1, len(lines) + 1) if rng.random() < 0.7 else 1
        lines.insert(k, rng.choice(URDF_SNIPPETS))
        text = "\n".join(lines)
        if "DOCTYPE" in lines[k] and rng.random() < 0.7:   # and use the entity
            at = [m.end() for m in _ATTR.finditer(text)]
            if at:
                i = rng.choice(at) - 1
                text = text[:i] + rng.choice(["&x;", "&h;", "&g;"]) + text[i:]
        if "DOCTYPE" in lines[k] or "<?xml" in lines[k]:   # the prologue goes first
            rest = [ln for j, ln in enumerate(text.split("\n")) if j != k and
                    not ln.startswith("<?xml")]
            text = "\n".join([lines[k]] + rest)
        return text
    return mutate_text(text, rng)


def mutate_mesh(text: str, rng: random.Random) -> str:
    """One mutation of a mesh file (latin-1 text of its bytes): a binary STL's triangle
    count or a float set to an edge value (NaN, inf, 1e38, huge), numbers of a text
    STL / OBJ replaced (NaN, 1e400, face indices out of range), truncation, bytes
    flipped, or a text mutation."""
    import struct
    binary = not text.lstrip().startswith("solid") and not re.search(r"^[vf] ", text, re.M)
    op = rng.random()
    if binary and len(text) >= 84 and op < 0.5:
        b = bytearray(text.encode("latin-1", "replace"))
        if rng.random() < 0.4:
            count = rng.choice([0, 1, 2 ** 31 - 1, 2 ** 32 - 1, 10 ** 6, 10 ** 9,
                                (len(b) - 84) // 50 + rng.choice([-1, 1])])
            b[80:84] = struct.pack("<I", count % 2 ** 32)   # -1 for a short file
        else:
            k = rng.randrange(84, max(85, len(b) - 4))
            v = rng.choice([float("nan"), float("inf"), -float("inf"), 3.4e38, -3.4e38, 0.0,
                            1e-45, 1e20])
            b[k:k + 4] = struct.pack("<f", v)
        return b.decode("latin-1")
    if not binary and op < 0.5:
        nums = list(_NUMBER.finditer(text))
        if nums:
            n = rng.choice(nums)
            new = rng.choice(["nan", "inf", "-inf", "1e400", "-1e38", "0", "-1", "-9",
                              "99999999", "2147483648", "1e12", "", "1.5", "x"])
            return text[:n.start()] + new + text[n.end():]
    if op < 0.7 and text:
        return text[:rng.randrange(len(text))]
    if op < 0.85 and text:
        i = rng.randrange(len(text))
        return text[:i] + chr(rng.randrange(256)) + text[i + 1:]
    if op < 0.9:
        return text + text[rng.randrange(len(text) + 1):] if text else text
    return mutate_text(text, rng)


#: The task a mesh case is loaded through: Example 2's plate from mesh_fixture.yaml,
#: with the case's mesh file as the object and as an obstacle.
def mesh_task_text(mesh_name: str) -> str:
    text = (ROOT / "examples/mesh_fixture.yaml").read_text()
    text = text.replace("meshes/part_plate.stl", mesh_name)
    return text.replace("meshes/fixture_stand.stl", mesh_name)


def dump(kind: str, doc, rng: random.Random) -> str:
    if kind == "plan":
        return json.dumps(doc, allow_nan=rng.random() < 0.3, separators=(",", ":"),
                          default=str)
    return yaml.dump(doc, Dumper=_Dumper, sort_keys=False, default_flow_style=rng.choice([None, False]),
                          allow_unicode=rng.random() < 0.5, width=rng.choice([80, 10 ** 6]))


_Dumper = getattr(yaml, "CSafeDumper", yaml.SafeDumper)


class Mutator:
    """Cases from seeds, reproducible from (seed, index)."""

    def __init__(self, seeds, seed: int, weights=None):
        self.seeds = seeds
        self.seed = seed
        self.parsed = {}          # pickled documents: a fresh copy is one C call
        for kind, items in seeds.items():
            if kind in ("urdf", "mesh"):
                self.parsed[kind] = [None] * len(items)
                continue
            docs = []
            for name, text in items:
                try:
                    d = json.loads(text) if kind == "plan" else yaml.safe_load(text)
                    docs.append(pickle.dumps(d))
                except (ValueError, yaml.YAMLError):
                    docs.append(None)
            self.parsed[kind] = docs
        weights = weights or WEIGHTS
        self.kinds = [k for k in WEIGHTS if seeds.get(k) and k in weights]
        self.weights = [weights[k] for k in self.kinds]

    def case(self, index: int) -> tuple[str, str]:
        rng = random.Random(f"{self.seed}:{index}")
        kind = rng.choices(self.kinds, self.weights)[0]
        j = rng.randrange(len(self.seeds[kind]))
        text = self.seeds[kind][j][1]
        doc = self.parsed[kind][j]
        n = rng.choice([1, 1, 1, 2, 2, 3, 5])
        if kind in ("urdf", "mesh"):
            f = mutate_urdf if kind == "urdf" else mutate_mesh
            for _ in range(n):
                text = f(text, rng)
        elif doc is not None and rng.random() < 0.8:
            doc = pickle.loads(doc)
            donors = [d for d in self.parsed[kind] if d is not None]
            for _ in range(n):
                doc = mutate_data(doc, rng, donors)
            try:
                text = dump(kind, doc, rng)
            except (ValueError, TypeError, yaml.YAMLError, RecursionError):
                pass
            if rng.random() < 0.3:
                text = mutate_text(text, rng)
        else:
            for _ in range(n):
                text = mutate_text(text, rng)
        return kind, text


# --- running one case (in the worker) ---------------------------------------------------

#: A case's wall-time limit as a multiple of its CPU-time limit (``--timeout``).
WALL_FACTOR = 6.0


class _Timeout(BaseException):
    pass


def _alarm(signum, frame):
    raise _Timeout()


def run_case(kind: str, text: str, plan: bool, workdir: str) -> tuple[str, str]:
    """Load (and maybe plan) one case; ``("plan", "")`` when valid, else it raises."""
    name = CASE_NAMES[kind]
    if kind == "task":
        from coopsim.fileio.task_file import load_task_text
        task = load_task_text(text, name, base_dir=ROOT / "tests/data")
        if plan:
            _plan_and_write(task, workdir)
    elif kind == "model":
        from coopsim.fileio.model_file import model_from_data
        from coopsim.fileio.yamlsrc import load_yaml_text
        data, src = load_yaml_text(text, name)
        model_from_data(data, src)
    elif kind == "urdf":
        from coopsim.fileio.model_file import load_model
        p = os.path.join(workdir, name)
        with open(p, "w", encoding="utf-8", errors="surrogatepass") as fh:
            fh.write(text)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")       # a missing mesh warns; the link falls back
            load_model(p)
    elif kind == "mesh":
        from coopsim.fileio.task_file import load_task_text
        obj = re.search(r"^[vf] ", text, re.M) is not None
        mesh = "case_mesh.obj" if obj else "case_mesh.stl"
        with open(os.path.join(workdir, mesh), "wb") as fh:
            fh.write(text.encode("latin-1", "replace"))
        load_task_text(mesh_task_text(mesh), name, base_dir=workdir)
    else:
        from coopsim.fileio.export import load_plan_json
        p = os.path.join(workdir, name)
        with open(p, "w", encoding="utf-8", errors="surrogatepass") as fh:
            fh.write(text)
        plan_obj = load_plan_json(p)
        if plan:
            from coopsim.viz import viewer_html
            viewer_html(plan_obj)
    return "plan", ""


def classify(func, kind: str, text: str, plan: bool, workdir: str) -> tuple[str, str]:
    """Run ``func`` on a case; return (outcome, detail). Only the timeout escapes."""
    from coopsim.errors import InfeasibleError, InputError
    try:
        return func(kind, text, plan, workdir)
    except InputError as exc:
        msg = str(exc)
        return ("message" if not _good_message(kind, msg, text) else "input_error"), msg
    except InfeasibleError as exc:
        # a valid task no timing can make feasible: the documented outcome of planning
        # (the CLI prints the line and exits 1), as long as the reason is one line
        msg = str(exc)
        one_line = bool(msg) and "\n" not in msg and msg.isprintable() and len(msg) <= 2000
        return ("infeasible" if one_line else "message"), msg
    except MemoryError:
        return "memory", traceback.format_exc(limit=-8)
    except _Timeout:
        raise
    except BaseException:     # noqa: BLE001 - every other exception is a finding
        return "crash", traceback.format_exc(limit=-12)


def _good_message(kind: str, msg: str, text: str = "") -> bool:
    """One printable line that starts with the file's name (and, for a task or model
    file, its line: ``case.yaml:12: ...``), or with a file the case names and its line
    (a task whose ``model:`` a mutation turned into another file's path: the error is
    that file's, ``../../etc/passwd:1: ...``)."""
    if "\n" in msg or not msg.isprintable() or len(msg) > 2000:
        return False
    name = CASE_NAMES[kind]
    other, _, rest = msg.partition(": ")
    path, _, line = other.rpartition(":")
    if kind == "task" and path and path != name and line.isdigit() and rest \
            and os.path.basename(path) in text:
        return True
    if kind == "plan":
        return msg.startswith(name) or "case_plan.json" in msg
    if kind == "urdf":          # the case's path (a file-level problem has no line)
        return name in msg.split(": ", 1)[0]
    head = msg.split(": ", 1)[0]
    return head.startswith(name + ":") and head[len(name) + 1:].isdigit()


def _plan_and_write(task, workdir):
    from coopsim.fileio.export import joints_npz, plan_to_json, trajectory_csv
    from coopsim.planning.planner import plan_task
    from coopsim.viz import viewer_html
    task.rate = min(task.rate, 5.0)
    plan = plan_task(task, interference=True, dynamics=True)
    plan_to_json(plan)
    trajectory_csv(plan)
    joints_npz(plan)
    viewer_html(plan)
    if plan.dynamics is not None:
        from coopsim.dynamics.drives import write_drives_csv
        write_drives_csv(plan, os.path.join(workdir, "drives.csv"))


def _memoised_models():
    """Robot models named by task cases are loaded once per worker: a task case changes
    which file it names, never the file (the shipped models and URDFs, tests/data), and
    loading is deterministic, so a model loaded before is the same model. Only loads
    that succeed are kept (every failing one runs again); model files themselves are
    fuzzed as ``model`` cases. Parsing the shipped URDFs was about 6 % of the time of a
    run."""
    import coopsim.fileio.task_file as tf
    load = tf.load_model
    cache: dict = {}

    def cached(name, base_link=None, tip_link=None, package_dirs=None, base_dir=None,
               **kw):
        # kw: keyword-only options of load_model (e.g. ``geometry``, a side file's path)
        try:
            key = (name, base_link, tip_link,
                   None if package_dirs is None else tuple(map(str, package_dirs)),
                   None if base_dir is None else str(base_dir),
                   tuple(sorted((k, str(v)) for k, v in kw.items())))
            hash(key)
        except TypeError:
            return load(name, base_link, tip_link, package_dirs, base_dir=base_dir, **kw)
        if key not in cache:
            cache[key] = load(name, base_link, tip_link, package_dirs, base_dir=base_dir,
                              **kw)
        return cache[key]
    tf.load_model = cached


def worker(conn, mem_bytes: int, timeout: float, target: str | None, workdir: str):
    """The persistent worker: limits, then cases from ``conn`` until it closes. Files a
    case writes go to ``workdir`` (the pool's, removed by it)."""
    if mem_bytes:
        resource.setrlimit(resource.RLIMIT_AS, (mem_bytes, mem_bytes))
    resource.setrlimit(resource.RLIMIT_CORE, (0, 0))
    signal.signal(signal.SIGALRM, _alarm)
    signal.signal(signal.SIGPROF, _alarm)
    signal.signal(signal.SIGINT, signal.SIG_IGN)     # the parent handles Ctrl-C
    # warnings (a repaired rotation, a missing mesh) and trimesh's log of the files it
    # cannot read are not findings: printing them only costs time
    warnings.simplefilter("ignore")
    import logging
    logging.disable(logging.CRITICAL)
    import coopsim.planning.planner as planner
    import coopsim.planning.task as task_mod
    planner.MAX_SAMPLES = task_mod.MAX_SAMPLES = PLAN_SAMPLE_CAP
    _memoised_models()
    make_fixtures(workdir)
    func = _import_target(target) if target else run_case
    while True:
        try:
            msg = conn.recv()
        except (EOFError, OSError):
            break
        kind, text, plan = msg
        # the limit is CPU time (a loaded machine does not turn a slow case into a
        # hang); wall time, WALL_FACTOR times longer, catches a case blocked without
        # computing (a FIFO read)
        signal.setitimer(signal.ITIMER_PROF, timeout)
        signal.setitimer(signal.ITIMER_REAL, WALL_FACTOR * timeout)
        try:
            out = classify(func, kind, text, plan, workdir)
        except _Timeout:
            out = ("hang", "over the time limit:\n" + traceback.format_exc(limit=-8))
        finally:
            signal.setitimer(signal.ITIMER_REAL, 0)
            signal.setitimer(signal.ITIMER_PROF, 0)
        try:
            conn.send(out)
        except (OSError, ValueError):
            break


def make_fixtures(workdir: str) -> None:
    """The files of :data:`FIXTURES` in a worker's folder."""
    d = Path(workdir)
    (d / "cube.stl").write_text(CUBE_STL)
    (d / "cube.obj").write_text(CUBE_OBJ)
    (d / "empty.stl").write_bytes(b"")
    (d / "folder.stl").mkdir(exist_ok=True)
    for name, make in (("fifo.stl", lambda p: os.mkfifo(p)),
                       ("zero.stl", lambda p: os.symlink("/dev/zero", p))):
        try:
            make(d / name)
        except (OSError, AttributeError):
            pass


def _import_target(spec: str):
    mod, _, fn = spec.partition(":")
    import importlib
    return getattr(importlib.import_module(mod), fn)


class Pool:
    """Forked persistent workers; a worker that dies or overruns is restarted."""

    def __init__(self, n, mem_bytes, timeout, target=None, depth=QUEUE_DEPTH):
        self.ctx = get_context("fork")
        # the files the cases write (plan.json cases, planned cases): in memory (tmpfs)
        # when the machine has it; on a disk, writing a file again waits for its data
        # (ext4 flushes a file truncated and rewritten when it is closed: ~6 ms a case)
        shm = "/dev/shm"
        self.tmp = tempfile.mkdtemp(prefix="coopsim-fuzz-", dir=shm if os.path.isdir(shm)
                                    and os.access(shm, os.W_OK) else None)
        self.args = (mem_bytes, timeout, target)
        self.timeout = timeout
        self.depth = max(1, int(depth))
        self.workers = [self._start() for _ in range(n)]

    def _start(self):
        parent, child = self.ctx.Pipe()
        wd = tempfile.mkdtemp(dir=self.tmp)
        p = self.ctx.Process(target=worker, args=(child, *self.args, wd), daemon=True)
        p.start()
        child.close()
        # queue: the jobs sent to this worker, oldest (the one it runs) first
        return {"proc": p, "conn": parent, "queue": deque(), "deadline": None, "dir": wd}

    def _restart(self, w):
        try:
            w["proc"].kill()
        except (OSError, AttributeError):
            pass
        w["proc"].join(5)
        w["conn"].close()
        shutil.rmtree(w["dir"], ignore_errors=True)
        w.update(self._start())

    def run(self, jobs, on_result):
        """``jobs``: iterator of (key, kind, text, plan); ``on_result(key, job, outcome,
        detail)`` for each. Each worker holds up to ``depth`` jobs (:data:`QUEUE_DEPTH`);
        the jobs queued behind one that crashed, hung or ran out of memory are sent again
        to the restarted worker (they never ran)."""
        jobs = iter(jobs)
        again: deque = deque()          # jobs to send again after a restart
        exhausted = False

        def next_job(idle: bool):
            nonlocal exhausted
            if again:
                job = again.popleft()
            elif exhausted:
                return None
            else:
                try:
                    job = next(jobs)
                except StopIteration:
                    exhausted = True
                    return None
            if not idle and len(job[2]) > PREFETCH_BYTES:
                again.appendleft(job)    # a large case waits until a worker is idle
                return None
            return job

        def requeue(w):
            again.extendleft(reversed(w["queue"]))
            w["queue"].clear()

        while True:
            for w in self.workers:
                while len(w["queue"]) < self.depth:
                    idle = not w["queue"]
                    job = next_job(idle)
                    if job is None:
                        break
                    if idle:
                        w["deadline"] = time.monotonic() + WALL_FACTOR * self.timeout + 5.0
                    w["queue"].append(job)
                    w["conn"].send(job[1:])
            if exhausted and not again and not any(w["queue"] for w in self.workers):
                return
            ready = wait([w["conn"] for w in self.workers if w["queue"]], 0.5)
            now = time.monotonic()
            for w in self.workers:
                if not w["queue"]:
                    continue
                if w["conn"] in ready:
                    job = w["queue"].popleft()
                    try:
                        outcome, detail = w["conn"].recv()
                    except (EOFError, OSError):
                        w["proc"].join(5)
                        code = w["proc"].exitcode
                        sig = -code if code is not None and code < 0 else None
                        outcome = "crash"
                        detail = (f"worker killed by signal {signal.Signals(sig).name}"
                                  if sig else f"worker exited with status {code}")
                        requeue(w)
                        self._restart(w)
                    else:
                        if outcome in ("memory", "hang"):
                            requeue(w)
                            self._restart(w)      # its state cannot be trusted any more
                        elif w["queue"]:          # the next one started just now
                            w["deadline"] = now + WALL_FACTOR * self.timeout + 5.0
                elif now > w["deadline"]:          # stuck where the timer cannot reach
                    job = w["queue"].popleft()
                    outcome, detail = "hang", "the worker did not answer: killed"
                    requeue(w)
                    self._restart(w)
                else:
                    continue
                on_result(job[0], job, outcome, detail)

    def close(self):
        for w in self.workers:
            w["conn"].close()
            w["proc"].join(2)
            if w["proc"].is_alive():
                w["proc"].kill()
                w["proc"].join(5)
        shutil.rmtree(self.tmp, ignore_errors=True)


# --- findings -----------------------------------------------------------------------

def signature(outcome: str, detail: str) -> str:
    """Outcome, exception type and the innermost coopsim frame (file:line)."""
    frames = [ln.strip() for ln in detail.splitlines() if ln.strip().startswith("File ")]
    own = [f for f in frames if "coopsim" in f and "fuzz.py" not in f]
    where = own[-1] if own else (frames[-1] if frames else "")
    last = detail.strip().splitlines()[-1] if detail.strip() else ""
    etype = last.split(":", 1)[0] if outcome in ("crash", "memory") else outcome
    if outcome == "message":
        etype = "message"
        where = ""
    return f"{outcome}|{etype}|{where}"


def minimise(pool: Pool, kind, text, plan, sig, budget=300) -> str:
    """Line-wise delta debugging: the smallest set of lines with the same signature."""
    lines = text.split("\n")
    runs = [0]

    def same(cand_lines):
        if runs[0] >= budget:
            return False
        runs[0] += 1
        res = {}
        pool.run([(0, kind, "\n".join(cand_lines), plan)],
                 lambda k, j, o, d: res.update(o=o, d=d))
        return signature(res["o"], res["d"]) == sig
    n = 2
    while len(lines) >= 2 and runs[0] < budget:
        chunk = max(1, len(lines) // n)
        reduced = False
        for i in range(0, len(lines), chunk):
            cand = lines[:i] + lines[i + chunk:]
            if cand and same(cand):
                lines = cand
                n = max(n - 1, 2)
                reduced = True
                break
        if not reduced:
            if chunk == 1:
                break
            n = min(len(lines), n * 2)
    return "\n".join(lines)


# --- main -----------------------------------------------------------------------------

def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--cases", type=int, default=20_000)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--start", type=int, default=0, help="first case index")
    ap.add_argument("--workers", type=int, default=max(1, min(2, os.cpu_count() or 1)))
    ap.add_argument("--timeout", type=float, default=20.0, help="CPU seconds per case (wall time: 6 times that)")
    ap.add_argument("--memory-mb", type=int, default=3072, help="address-space limit per "
                                                                "worker (MiB)")
    ap.add_argument("--plan-fraction", type=float, default=0.003,
                    help="share of the cases that load which are also planned")
    ap.add_argument("--kinds", default=",".join(WEIGHTS),
                    help="kinds of case, comma-separated (default: all: %(default)s)")
    ap.add_argument("--corpus", action="append", default=[], help="more seed folders")
    ap.add_argument("--only-corpus", action="store_true",
                    help="seeds from --corpus only (not the shipped files)")
    ap.add_argument("--out", default=str(Path(__file__).resolve().parent / "findings"))
    ap.add_argument("--max-time", type=float, default=None, help="stop after this many "
                                                                  "seconds")
    ap.add_argument("--target", default=None, help=argparse.SUPPRESS)   # tests: module:func
    ap.add_argument("--json", default=None, help="write the counts to this JSON file")
    ap.add_argument("--quiet", action="store_true")
    args = ap.parse_args(argv)

    seeds = load_seeds(args.corpus, defaults=not args.only_corpus)
    kinds = [k.strip() for k in args.kinds.split(",") if k.strip()]
    bad = [k for k in kinds if k not in WEIGHTS]
    if bad or not kinds:
        ap.error(f"--kinds: unknown kind(s) {', '.join(bad) or '(none)'}; choose from "
                 f"{', '.join(WEIGHTS)}")
    mut = Mutator(seeds, args.seed, {k: WEIGHTS[k] for k in kinds})
    pool = Pool(args.workers, args.memory_mb * 2 ** 20, args.timeout, args.target)
    counts = {k: 0 for k in OUTCOMES}
    per_kind = {k: {o: 0 for o in OUTCOMES} for k in CASE_NAMES}
    planned = [0]
    found: dict[str, tuple] = {}
    t0 = time.monotonic()
    stop = [False]

    def jobs():
        for i in range(args.start, args.start + args.cases):
            if stop[0] or (args.max_time and time.monotonic() - t0 > args.max_time):
                return
            kind, text = mut.case(i)
            rng = random.Random(f"plan:{args.seed}:{i}")
            yield (i, kind, text, rng.random() < args.plan_fraction)

    done = [0]

    def on_result(i, job, outcome, detail):
        counts[outcome] += 1
        per_kind[job[1]][outcome] += 1
        planned[0] += job[3] and outcome == "plan"
        done[0] += 1
        if outcome in FINDINGS:
            sig = signature(outcome, detail)
            if sig not in found:
                found[sig] = (i, job, detail)
                if not args.quiet:
                    print(f"\n[{outcome}] case {i}: {detail.strip().splitlines()[-1][:200]}",
                          flush=True)
        if not args.quiet and done[0] % 2000 == 0:
            rate = done[0] / (time.monotonic() - t0)
            print(f"{done[0]} cases, {rate:.0f}/s: " + ", ".join(
                f"{k} {v}" for k, v in counts.items()), flush=True)

    old = signal.signal(signal.SIGINT, lambda s, f: stop.__setitem__(0, True))
    try:
        pool.run(jobs(), on_result)
        elapsed = time.monotonic() - t0
        out = Path(args.out)
        saved = []
        for sig, (i, job, detail) in found.items():
            _, kind, text, plan = job
            # a hang or a memory blow-up costs up to the time limit per try
            small = minimise(pool, kind, text, plan, sig,
                             budget=300 if sig.startswith(("crash", "message")) else 25)
            out.mkdir(parents=True, exist_ok=True)
            h = hashlib.sha1(sig.encode()).hexdigest()[:10]
            ext = ".json" if kind == "plan" else ".yaml"
            case_file = out / f"{sig.split('|')[0]}-{kind}-{h}{ext}"
            case_file.write_text(small, encoding="utf-8", errors="surrogatepass")
            (out / f"{case_file.name}.txt").write_text(
                f"outcome: {sig}\ncase: {i} (seed {args.seed}), planned: {plan}\n"
                f"kind: {kind} (loaded as {CASE_NAMES[kind]})\n\n{detail}\n")
            saved.append(case_file)
    finally:
        signal.signal(signal.SIGINT, old)
        pool.close()
    summary = {
        "date": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()),
        "machine": f"{platform.node()} {platform.machine()} {os.cpu_count()} cpus, "
                   f"{platform.python_implementation()} {platform.python_version()}",
        "seed": args.seed, "cases": done[0], "seconds": round(elapsed, 1),
        "cases_per_second": round(done[0] / max(elapsed, 1e-9), 1),
        "workers": args.workers, "planned": planned[0], "outcomes": counts,
        "by_kind": per_kind, "findings": [str(p) for p in saved]}
    if args.json:
        Path(args.json).write_text(json.dumps(summary, indent=2))
    print(f"\n{done[0]} cases in {elapsed:.1f} s ({summary['cases_per_second']}/s, "
          f"{args.workers} workers), {planned[0]} planned")
    for k in OUTCOMES:
        print(f"  {k:12s} {counts[k]}")
    for p in saved:
        print(f"  reproducer: {p}")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
