"""Property-based tests (hypothesis) of the three loaders: for any value put anywhere in a
valid task file, model file or plan.json, the loader returns a result or raises one
InputError whose text is one printable line naming the file (and, for YAML, the line);
and numbers are accepted exactly when they are finite, bounded and in their range."""

import json
import math
from pathlib import Path

import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from coopsim.errors import InputError
from coopsim.fileio.export import load_plan_json, plan_to_json
from coopsim.fileio.model_file import model_from_data
from coopsim.fileio.task_file import load_task_text
from coopsim.fileio.yamlsrc import MAX_ABS, load_yaml_text
from coopsim.planning.planner import plan_task

DATA = Path(__file__).resolve().parent.parent / "data"
BASE_TASK = (DATA / "two_rhinos.yaml").read_text()
BASE_DOC = yaml.safe_load(BASE_TASK)
MODEL_DOC = yaml.safe_load((Path(__file__).resolve().parents[2] / "src/coopsim/robots/models/"
                            "rhino_xr3.yaml").read_text())
SETTINGS = settings(max_examples=120, deadline=None, derandomize=True,
                    suppress_health_check=[HealthCheck.too_slow,
                                           HealthCheck.function_scoped_fixture])

KEYS = st.sampled_from(["name", "duration", "timing", "T1", "Tf", "units", "mode", "rate",
                        "rotate", "axis", "angle", "pose", "position", "mass", "size",
                        "inertia", "limits", "dh", "a", "drive", "gear_ratio", "x", "<<"])
SCALARS = st.one_of(
    st.none(), st.booleans(), st.integers(-10 ** 30, 10 ** 30),
    st.floats(allow_nan=True, allow_infinity=True),
    st.text(alphabet=st.characters(codec="utf-8", exclude_categories=["Cs"]), max_size=20),
    st.sampled_from(["cm", "deg", "rhino_xr3", "identity", "blend", "/dev/zero", "", "."]))
VALUES = st.recursive(SCALARS, lambda kids: st.one_of(
    st.lists(kids, max_size=5), st.dictionaries(KEYS, kids, max_size=4)), max_leaves=12)


def paths_of(doc, path=()):
    yield path
    if isinstance(doc, dict):
        for k, v in doc.items():
            yield from paths_of(v, path + (k,))
    elif isinstance(doc, list):
        for i, v in enumerate(doc):
            yield from paths_of(v, path + (i,))


TASK_PATHS = [p for p in paths_of(BASE_DOC) if p]
MODEL_PATHS = [p for p in paths_of(MODEL_DOC) if p]


def replaced(doc, path, value):
    doc = json.loads(json.dumps(doc))
    node = doc
    for k in path[:-1]:
        node = node[k]
    node[path[-1]] = value
    return doc


def assert_one_line(exc: InputError, name: str, line=True):
    text = str(exc)
    assert "\n" not in text and text.isprintable()
    head = text.split(": ", 1)[0]
    if line:
        assert head.startswith(f"{name}:") and head[len(name) + 1:].isdigit(), text
    else:
        assert text.startswith(name), text


@SETTINGS
@given(path=st.sampled_from(TASK_PATHS), value=VALUES)
def test_task_loader_gives_a_task_or_one_line(path, value):
    text = yaml.safe_dump(replaced(BASE_DOC, path, value), sort_keys=False)
    try:
        task = load_task_text(text, "h.yaml", DATA)
    except InputError as exc:
        assert_one_line(exc, "h.yaml")
    else:
        assert task.rate >= 1 and len(task.workcell.robots) >= 1


@SETTINGS
@given(value=st.one_of(st.floats(allow_nan=True, allow_infinity=True),
                       st.integers(-10 ** 20, 10 ** 20), st.booleans()))
def test_a_mass_is_accepted_exactly_when_finite_positive_and_bounded(value):
    doc = replaced(BASE_DOC, ("workcell", "object", "mass"), value)
    doc["workcell"]["object"].pop("inertia")       # from the shape, so any mass fits
    text = yaml.safe_dump(doc, sort_keys=False)
    ok = (not isinstance(value, bool) and math.isfinite(value) and 0 < value <= MAX_ABS)
    try:
        task = load_task_text(text, "h.yaml", DATA)
    except InputError as exc:
        assert not ok, exc
        # an integer literal beyond int64 is refused by the YAML layer, at its line
        assert exc.field == "workcell.object.mass" or "integer" in exc.message
        assert_one_line(exc, "h.yaml")
    else:
        assert ok
        assert task.workcell.object.mass == pytest.approx(float(value))   # kg declared


@SETTINGS
@given(path=st.sampled_from(MODEL_PATHS), value=VALUES)
def test_model_loader_gives_a_model_or_one_line(path, value):
    text = yaml.safe_dump(replaced(MODEL_DOC, path, value), sort_keys=False)
    try:
        data, src = load_yaml_text(text, "m.yaml")
        model = model_from_data(data, src)
    except InputError as exc:
        assert_one_line(exc, "m.yaml")
    else:
        assert model.n >= 1
        assert all(math.isfinite(x) and x > 0 for x in model.gear_ratio)
        assert all(x >= 0 for x in model.viscous_friction)


@pytest.fixture(scope="module")
def plan_doc():
    text = BASE_TASK.replace("rate: 20", "rate: 1")
    return json.loads(plan_to_json(plan_task(load_task_text(text, "t.yaml", DATA))))


JSON_SCALARS = st.one_of(st.none(), st.booleans(), st.integers(-10 ** 25, 10 ** 25),
                         st.floats(allow_nan=True, allow_infinity=True),
                         st.text(max_size=12))
JSON_VALUES = st.recursive(JSON_SCALARS, lambda kids: st.one_of(
    st.lists(kids, max_size=4), st.dictionaries(st.text(max_size=6), kids, max_size=3)),
    max_leaves=10)


@SETTINGS
@given(data=st.data(), value=JSON_VALUES)
def test_plan_loader_gives_a_plan_or_one_line(tmp_path, plan_doc, data, value):
    paths = [p for p in paths_of(plan_doc) if p and len(p) <= 4]
    path = data.draw(st.sampled_from(paths))
    p = tmp_path / "plan.json"
    p.write_text(json.dumps(replaced(plan_doc, path, value)))   # NaN tokens included
    try:
        plan = load_plan_json(p)
    except InputError as exc:
        assert_one_line(exc, str(p), line=False)
    else:
        t = plan_doc["t"]   # version 2 stores arrays as {dtype, shape, base64}
        assert plan.n_samples == (t["shape"][0] if isinstance(t, dict) else len(t))
