"""Hostile plan.json files for ``coopsim view``: each is refused with one line naming the
file and the field (exit 2), never a crash or a wrong viewer."""

import contextlib
import copy
import io
import json
import os
from pathlib import Path

import pytest

from coopsim.cli.main import EXIT_BAD_INPUT, EXIT_OK, main
from coopsim.errors import InputError
from coopsim.fileio.export import load_plan_json, plan_to_json
from coopsim.fileio.task_file import load_task_text
from coopsim.planning.planner import plan_task

DATA = Path(__file__).resolve().parent.parent / "data"


@pytest.fixture(scope="module")
def small_plan():
    text = (DATA / "two_rhinos.yaml").read_text().replace("rate: 20", "rate: 2")
    return plan_task(load_task_text(text, "t.yaml", DATA), interference=False)


@pytest.fixture(scope="module")
def plan_text(small_plan):
    """plan.json version 1 (arrays as JSON lists: every element can be edited)."""
    return plan_to_json(small_plan, version=1)


def view(tmp_path, text):
    p = tmp_path / "plan.json"
    p.write_text(text)
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        rc = main(["view", str(p), "-o", str(tmp_path / "v.html")])
    return rc, err.getvalue(), p


def edited(plan_text, edit):
    d = json.loads(plan_text)
    edit(d)
    return json.dumps(d)


def set_path(d, path, value):
    *head, last = path
    for k in head:
        d = d[k]
    d[last] = value


def reflect(d):
    d["workcell"]["robots"][0]["X_RB"][2][2] *= -1


CASES = {
    "report-as-list": (["report"], [1, 2], "report: expected a mapping"),
    "status-negative": (["robots", 0, "status", 3], -1, "robots[0].status[3]"),
    "status-huge": (["robots", 0, "status", 3], 10 ** 30, "out of range"),
    "status-bool": (["robots", 1, "status", 0], True, "robots[1].status[0]"),
    "unknown-joint-type": (["workcell", "robots", 0, "joints", 2, "type"], "spherical",
                           "workcell.robots[0].joints[2].type: unknown value 'spherical'"),
    "joint-count": (["robots", 0, "q", 1], [0.0, 1.0], "robots[0].q: expected numbers in rows"),
    "joint-count-all": (["robots", 0, "qd"], [[0.0]] * 5, "got (5, 1)"),
    "times-as-text": (["t"], "0 1 2", "t: expected a list, got text"),
    "phase-unknown": (["phase", 0], "dance", "phase[0]: unknown phase 'dance'"),
    "quaternion-zero": (["object", "quaternion_xyzw", 0], [0, 0, 0, 0], "zero quaternion"),
    "robot-count": (["robots"], [], "robots: expected 2 robots"),
    "grasped-numbers": (["robots", 0, "grasped", 0], 1, "robots[0].grasped"),
    "obstacles-mapping": (["workcell", "obstacles"], {"a": 1}, "workcell.obstacles"),
    "name-newline": (["workcell", "robots", 0, "name"], "a\nb", "control characters"),
    "mass-text": (["workcell", "object", "mass"], "heavy", "workcell.object.mass"),
    "shape-unknown": (["workcell", "object", "shape"], "torus", "workcell.object.shape"),
    "version": (["version"], 99, "unsupported version 99"),
    "units-list": (["units", "declared"], ["cm"], "units.declared: expected a mapping"),
    "tau-shape": (["robots", 0, "tau"], [[1.0]], "robots[0].tau"),
    "color-not-a-colour": (["workcell", "robots", 0, "color"], "blue",
                           "workcell.robots[0].color: expected a colour like '#1f77b4'"),
    "color-short": (["workcell", "robots", 1, "color"], "#fff", "workcell.robots[1].color"),
}


@pytest.mark.parametrize("case", sorted(CASES))
def test_hostile_plan_fields_are_refused(tmp_path, plan_text, case):
    path, value, part = CASES[case]
    rc, err, p = view(tmp_path, edited(plan_text, lambda d: set_path(d, path, value)))
    assert rc == EXIT_BAD_INPUT, err
    lines = err.splitlines()
    assert len(lines) == 1 and "Traceback" not in err, err
    assert lines[0].startswith(f"coopsim: error: {p}: ")
    assert part in lines[0]
    assert not (tmp_path / "v.html").exists()


def test_reflection_base_is_refused(tmp_path, plan_text):
    rc, err, p = view(tmp_path, edited(plan_text, reflect))
    assert rc == EXIT_BAD_INPUT
    assert "workcell.robots[0].X_RB: determinant -1.000: a reflection" in err


@pytest.mark.parametrize("text, part", [
    ('{"format": "coopsim.plan", "t": [NaN]}', "NaN is not a JSON number"),
    ('{"format": "coopsim.plan", "t": [Infinity]}', "Infinity is not a JSON number"),
    ('{"format": "coopsim.plan", "t": [' + "9" * 400 + "]}", "400 digits is out of range"),
    ("[" * 100_000 + "]" * 100_000, "nested more than"),
    ('{"format": "coopsim.plan",\n "t": [1,,2]}', ":2: not valid JSON"),
    ("[1, 2]", "expected a mapping"),
    ('{"format": "other"}', "format: not a coopsim plan"),
])
def test_hostile_json_is_refused(tmp_path, text, part):
    rc, err, _ = view(tmp_path, text)
    assert rc == EXIT_BAD_INPUT and len(err.splitlines()) == 1, err
    assert part in err


def test_special_files_are_refused(tmp_path):
    fifo = tmp_path / "plan.json"
    os.mkfifo(fifo)
    with pytest.raises(InputError, match="a FIFO"):
        load_plan_json(fifo)
    with pytest.raises(InputError, match="character device"):
        load_plan_json("/dev/zero")


@pytest.mark.parametrize("version", [1, 2, 3])
def test_the_written_plan_still_views(tmp_path, small_plan, version):
    plan_text = plan_to_json(small_plan, version=version)
    rc, err, _ = view(tmp_path, plan_text)
    assert rc == EXIT_OK, err
    assert (tmp_path / "v.html").stat().st_size > 1000
    plan = load_plan_json(tmp_path / "plan.json")
    ref = json.loads(plan_text)
    assert ref["version"] == version
    assert plan.n_samples == small_plan.n_samples
    assert plan.n_samples == (len(ref["t"]) if version == 1 else ref["t"]["shape"][0])
    assert [r.name for r in plan.robots] == [r["name"] for r in ref["robots"]]


def test_every_mutation_of_one_field_is_refused_or_viewed(tmp_path, plan_text):
    """Replace each top-level and workcell field by a value of another type: never a
    crash (exit 3)."""
    base = json.loads(plan_text)
    targets = [[k] for k in base] + [["workcell", k] for k in base["workcell"]] + \
        [["workcell", "robots", 0, k] for k in base["workcell"]["robots"][0]] + \
        [["robots", 0, k] for k in base["robots"][0]]
    for path in targets:
        for value in (None, "x", 1, [], {}, [[1, 2]], True):
            d = copy.deepcopy(base)
            set_path(d, path, value)
            rc, err, _ = view(tmp_path, json.dumps(d))
            assert rc in (EXIT_OK, EXIT_BAD_INPUT), (path, value, err)
            assert len(err.splitlines()) <= 1, (path, value, err)


@pytest.mark.parametrize("case", ["bad-base64", "short", "dtype", "shape", "shape-2e300",
                                  "shape-wraps", "shape-inf"])
def test_hostile_version_2_arrays_are_refused(tmp_path, small_plan, case):
    d = json.loads(plan_to_json(small_plan))
    q = d["robots"][0]["q"]
    if case == "bad-base64":
        q["base64"] = "@@@" + q["base64"]
    elif case == "short":
        q["base64"] = q["base64"][:-8]
    elif case == "dtype":
        q["dtype"] = "object"
    elif case == "shape":
        q["shape"] = [q["shape"][0], q["shape"][1] + 1]
    elif case == "shape-2e300":       # past int64: was an OverflowError in the product
        q["shape"] = [q["shape"][0], 2e300, q["shape"][1]]
    elif case == "shape-wraps":       # 2^32 x 2^32 wraps to 0 in int64
        q["shape"] = [2 ** 32, 2 ** 32]
        q["base64"] = ""
    else:
        q["shape"] = [float("inf"), q["shape"][1]]
    rc, err, p = view(tmp_path, json.dumps(d))
    assert rc == EXIT_BAD_INPUT
    assert len(err.splitlines()) == 1 and str(p) in err


@pytest.fixture(scope="module")
def checked_plan_text():
    """plan.json of a plan with its interference check (closest pairs, witness points,
    threshold)."""
    text = (DATA / "two_rhinos.yaml").read_text().replace("rate: 20", "rate: 2")
    return plan_to_json(plan_task(load_task_text(text, "t.yaml", DATA)))


@pytest.mark.parametrize("field", ["pair", "witness", "threshold", "min_distance",
                                   "pair_names", "collision_links"])
@pytest.mark.parametrize("value", ["huge", "huge-list", 1e300, "x", [1], {}, None, True])
def test_hostile_closest_pair_data_is_refused_or_viewed(tmp_path, checked_plan_text, field,
                                                        value):
    d = json.loads(checked_plan_text)
    inter = d["interference"]
    assert inter.get("pair") is not None and inter.get("witness") is not None
    N = len(d["t"])
    if value == "huge":
        value = 10 ** 400
    elif value == "huge-list":                  # was an OverflowError from numpy
        value = [10 ** 400] * N
    inter[field] = value
    rc, err, p = view(tmp_path, json.dumps(d))
    assert rc in (EXIT_OK, EXIT_BAD_INPUT), err
    assert len(err.splitlines()) <= 1, err
    if rc == EXIT_BAD_INPUT:
        assert str(p) in err and "Traceback" not in err


@pytest.fixture(scope="module")
def timed_plan_text():
    """plan.json of a time-scaled plan (its report has time_scaling entries with their
    binding constraints)."""
    from coopsim.fileio.task_file import load_task
    ex = Path(__file__).resolve().parents[2] / "src" / "coopsim" / "examples"
    plan = plan_task(load_task(ex / "paper_example1_fastest.yaml"), interference=False,
                     dynamics=False)
    assert plan.time_scaling and any(e.get("binding") for e in plan.time_scaling)
    return plan_to_json(plan)


def test_a_time_scaled_plan_loads_with_its_bindings(tmp_path, timed_plan_text):
    from coopsim.fileio.export import load_plan_json
    p = tmp_path / "plan.json"
    p.write_text(timed_plan_text)
    plan = load_plan_json(p)
    assert plan.time_scaling == json.loads(timed_plan_text)["report"]["time_scaling"]


@pytest.mark.parametrize("edit", [
    lambda r: r.__setitem__("time_scaling", True),           # a fuzzer's find
    lambda r: r.__setitem__("time_scaling", [1]),
    lambda r: r["time_scaling"][0].__setitem__("binding", "x"),
    lambda r: r["time_scaling"][0]["binding"][0].__setitem__("t", [0.0]),
    lambda r: r["time_scaling"][0]["binding"][0].__setitem__("t", ["a", 1.0]),
    lambda r: r["time_scaling"][0]["binding"][0].__setitem__("robot", 3),
    lambda r: r["time_scaling"][0]["binding"][0].pop("kind"),
])
def test_hostile_time_scaling_reports_are_refused(tmp_path, timed_plan_text, edit):
    d = json.loads(timed_plan_text)
    d["report"]["time_scaling"] = [e for e in d["report"]["time_scaling"] if e.get("binding")]
    edit(d["report"])
    rc, err, p = view(tmp_path, json.dumps(d))
    assert rc == EXIT_BAD_INPUT, err
    assert len(err.splitlines()) == 1 and str(p) in err and "report.time_scaling" in err
