"""The one-pass YAML read (fileio.yamlsrc._parse_fast) against the checked passes
(_parse_checked, the reference): the same data, the same lines, and for every document
with a problem the same message and line; and the line table built only when asked."""

import math
import pickle
import random
import sys
from pathlib import Path

import pytest
import yaml

from coopsim.errors import InputError
from coopsim.fileio import yamlsrc
from coopsim.fileio.yamlsrc import MAX_DEPTH, Source, load_yaml_text

ROOT = Path(__file__).resolve().parents[2]
FILES = (sorted((ROOT / "examples").glob("*.yaml")) + sorted((ROOT / "tests/data").glob("*.yaml"))
         + sorted((ROOT / "src/coopsim/robots/models").glob("*.yaml"))
         + sorted((ROOT / "fuzz/corpus").glob("*.yaml")))


def outcome(parse, text):
    """``("ok", data, lines)`` or ``("error", message)``; repr so that NaN == NaN."""
    try:
        data, node = parse(text, "f.yaml")
    except InputError as exc:
        return ("error", str(exc))
    return repr(("ok", data, Source("f.yaml", root=node).lines))


def same(text):
    a = outcome(yamlsrc.parse_yaml, text)
    b = outcome(yamlsrc._parse_checked, text)
    assert a == b, text[:300]
    return a


def nested(depth):
    return "x: " + "[" * depth + "1" + "]" * depth


DOCS = [
    "", "# only a comment", "a: 1", "- 1\n- 2", "a: {b: [1, 2.5, -3, .inf, .NaN, ~, null]}",
    "a: 0777", "a: 0x1f", "a: 1_000", "a: +12", "a: -0", "a: 12345678901234567890",
    "a: 123456789012345678901", "a: 9223372036854775808", "a: 190:20:30", "a: 1e400",
    "a: yes\nb: Off\nc: TRUE", "a: 2001-12-14", "a: !!binary 'AAAA'", "a: !!float abc",
    "a: !!int 0x", "a: !!bool maybe", "a: !!str 12", "a: !custom 1", "=: 1", "a: =",
    "1: 2", "on: 3", "~: 3", "? [a]: 1", "? {a: 1}: 2", "a: 1\na: 2", "'a': 1\na: 2",
    "a: !!set {x, y}", "a: !!omap [b: 1]", "a: !!pairs [b: 1]", "<<: {a: 1}\nb: 2",
    "a: &x [1]\nb: *x", "a: &x [*x]", "a: *nothing", "a: 'x*y'",
    "a: [1, 2", "a: b: c", "\t- tab", "--- a\n--- b", "a: \x07", "a: \ufeffb", "a: \u202e",
    "a: |\n  text\n  more", "a: >-\n  folded", "? a\n: 1", "[a: 1, b: 2]", "{a, b}",
    "a: !!null ''", "a: !!map {b: 1}", "a: !!seq [1]", "a: !!int '12'", "a: !!float '1'",
    nested(MAX_DEPTH - 1), nested(MAX_DEPTH), nested(MAX_DEPTH + 1), nested(2000),
    "".join("  " * i + "-\n" for i in range(MAX_DEPTH + 2)),
    "a: [" + ", ".join(["1"] * 5000) + "]",
]


@pytest.mark.parametrize("text", DOCS)
def test_one_pass_equals_the_checked_passes(text):
    same(text)


def test_the_plain_documents_take_the_one_pass():
    for text in ("a: 1", "x: {b: [1, 2.5, null, true, text]}", nested(MAX_DEPTH - 1)):
        data, node = yamlsrc._parse_fast(text)
        assert data == yaml.safe_load(text) and node is not None
    for text in ("<<: {a: 1}", "1: 2", "a: 1\na: 2", nested(MAX_DEPTH),
                 "a: 2001-12-14", "a: [1, 2", "a: 123456789012345678901"):
        with pytest.raises(yamlsrc._NotFast):
            yamlsrc._parse_fast(text)


def test_the_limit_messages_are_the_checked_ones():
    assert "nested more than 64 levels deep" in same(nested(MAX_DEPTH))[1]
    assert ":1:" in same(nested(MAX_DEPTH))[1]
    assert "integer of 21 characters" in same("a: 123456789012345678901")[1]
    assert "duplicate key 'a'" in same("x: 1\na: 1\na: 2")[1]
    assert same("x: 1\na: 1\na: 2")[1].startswith("f.yaml:3:")


@pytest.mark.parametrize("path", FILES, ids=lambda p: p.name)
def test_shipped_files_read_the_same(path):
    text = path.read_text()
    a = same(text)
    assert a[0] != "e"        # they load


def _mutants(text, rng, n):
    lines = text.split("\n")
    for _ in range(n):
        c = list(lines)
        for _ in range(rng.randint(1, 3)):
            k = rng.randrange(len(c))
            op = rng.random()
            if op < 0.25:
                del c[k]
            elif op < 0.5:
                c.insert(k, c[k])
            elif op < 0.7:
                c[k] = "  " + c[k]
            else:
                i = rng.randrange(len(c[k]) + 1)
                c[k] = c[k][:i] + rng.choice(["1", ":", "-", "[", "{", "!!int ", "0", "yes",
                                              "'", "#", "1e999", "x: 1"]) + c[k][i:]
        yield "\n".join(c)


def test_mutated_files_read_the_same():
    rng = random.Random(4)
    for path in FILES[:8]:
        for text in _mutants(path.read_text(), rng, 60):
            same(text)


def test_without_libyaml_nesting_limit_the_structure_characters_bound_the_one_pass(
        monkeypatch):
    monkeypatch.setattr(yamlsrc, "_LIBYAML_NESTING_LIMIT", False)
    called = []
    real = yamlsrc._parse_fast
    monkeypatch.setattr(yamlsrc, "_parse_fast", lambda t: called.append(t) or real(t))
    yamlsrc.parse_yaml("a: [1, 2]", "f.yaml")
    deep = "a: " + "[" * 1000 + "]" * 1000
    with pytest.raises(InputError, match="nest"):     # libyaml's own limit or ours
        yamlsrc.parse_yaml(deep, "f.yaml")
    assert called == ["a: [1, 2]"]       # 1,001 structure characters: checked passes only


def test_line_table_is_built_only_when_a_line_is_asked_for(monkeypatch):
    walks = []
    real = yamlsrc._walk
    monkeypatch.setattr(yamlsrc, "_walk", lambda n, path, lines, only=None: (
        path == "" and walks.append(only)) or real(n, path, lines, only))
    data, src = load_yaml_text("a:\n  b: 1\nc: [1, 2]\n", "f.yaml")
    assert data == {"a": {"b": 1}, "c": [1, 2]} and not walks
    assert src.line("a.b") == 2 and src.line("c[1]") == 3 and src.line("zzz") == 1
    assert src.error("bad", "a.b.q").line == 2
    # each line is looked up along its own path: the whole table is not built
    assert walks == ["a.b", "c[1]", "zzz", "a.b.q"]
    assert src.lines == {"": 1, "a": 1, "a.b": 2, "c": 3, "c[0]": 3, "c[1]": 3}
    assert walks[-1] is None
    src.line("c")
    assert len(walks) == 5                # built once, then used


def _paths_to_ask(table, rng):
    for p in table:
        yield p
        yield p + ".zz"
        yield p + "[7]"
        yield p + "." + rng.choice(["a", "name", "x.y", "[0]"])
        if len(p) > 1:
            yield p[:rng.randrange(1, len(p))]       # cut anywhere, also inside a key


def test_a_line_looked_up_along_its_path_is_the_tables():
    # against the whole table (the one built before the lookup along a path), on the
    # shipped files, their mutants and documents with dotted, bracketed, duplicate,
    # non-text and merge keys
    rng = random.Random(8)
    texts = [p.read_text() for p in FILES[:10]]
    texts += [t for p in FILES[:4] for t in _mutants(p.read_text(), rng, 15)]
    texts += ["a.b: 1\na: {b: 2}", "a: {b: 1}\na.b: 2", "'a[0]': 1\na: [5, 6]",
              "a: 1\na: 2", "? [x]: 1\n'?': 2", "<<: {a: 1}\na: 2", "x:\n- a: 1\n  a: 2"]
    asked = 0
    for text in texts:
        try:
            node = yaml.compose(text, Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))
        except yaml.YAMLError:
            continue
        if node is None:
            continue
        table = Source("f.yaml", root=node).lines
        for path in list(_paths_to_ask(table, rng)) + ["", "nothing", "[0]"]:
            lazy = Source("f.yaml", root=node)
            full = Source("f.yaml", lines=table)
            assert lazy.line(path) == full.line(path), (text[:200], path)
            asked += 1
    assert asked > 2000


def test_a_source_pickles_with_its_lines():
    data, src = load_yaml_text("a:\n  b: 1\n", "f.yaml", Path("/tmp"))
    back = pickle.loads(pickle.dumps(src))
    assert back.lines == {"": 1, "a": 1, "a.b": 2} and back.base_dir == Path("/tmp")
    assert back == src and back.line("a.b.c") == 2


def test_number_values_keep_their_types():
    data, _ = yamlsrc.parse_yaml("a: [0, 7, 010, 1.5, .nan, -.inf, 12e3, 1_0]", "f.yaml")
    a = data["a"]
    assert a[:3] == [0, 7, 8] and all(type(v) is int for v in a[:3])
    assert a[3] == 1.5 and math.isnan(a[4]) and a[5] == -math.inf and a[6] == "12e3"
    assert a[7] == 10


def test_recursion_limit_is_not_reached_by_the_one_pass():
    # the one pass recurses once per level: at most MAX_DEPTH, far below the limit
    assert MAX_DEPTH * 2 + 50 < sys.getrecursionlimit()
