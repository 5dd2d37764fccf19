"""The safe YAML layer (fileio.yamlsrc) and the reproducers of hostile task files: every
one gives a one-line InputError with the file and line, in bounded time and memory."""

import os
import re
import threading
from pathlib import Path

import numpy as np
import pytest

from coopsim.errors import InputError, printable
from coopsim.fileio import yamlsrc
from coopsim.fileio.task_file import load_task, load_task_text
from coopsim.fileio.yamlsrc import (MAX_DEPTH, MAX_NODES, check_name, check_number,
                                    load_yaml, load_yaml_text)

DATA = Path(__file__).resolve().parent.parent / "data"
BASE_TASK = (DATA / "two_rhinos.yaml").read_text()


def load_error(text: str, name: str = "bad.yaml") -> InputError:
    with pytest.raises(InputError) as ei:
        load_task_text(text, name=name, base_dir=DATA)
    msg = str(ei.value)
    assert "\n" not in msg and msg.isprintable()
    return ei.value


def with_line(text: str) -> str:
    return BASE_TASK.replace("rate: 20\n", f"rate: 20\n{text}\n", 1)


# --- structure: keys, depth, aliases, integers ---------------------------------------

@pytest.mark.parametrize("extra, what", [
    ("? [a]: 1", "a key must be text, got a"),
    ("? !!set {a}: 1", "a key must be text, got a"),
    ("1: 2", "a key must be text, got a int 1"),
    ("on: 3", "yes/no/on/off are read as true/false"),
])
def test_non_text_keys_are_refused_at_their_line(extra, what):
    e = load_error(with_line(extra))
    assert what in e.message
    assert e.line == 6 and e.source == "bad.yaml"


def test_units_given_as_a_list_name_the_unit():
    e = load_error(BASE_TASK.replace("units: {length: cm,", "units: {length: [cm],"))
    assert e.field == "units.length" and e.line == 4
    assert "unknown length unit ['cm']" in e.message


@pytest.mark.parametrize("depth", [MAX_DEPTH + 1, 1000, 100_000])
def test_deep_nesting_is_refused_without_recursion(depth):
    e = load_error(with_line("x: " + "[" * depth + "]" * depth))
    assert e.line == 6
    assert "nest" in e.message


def test_deep_nesting_through_aliases_is_refused():
    # each level holds the previous one twice: 40 levels of aliases, 70 deep in total
    lines = ["a0: &a0 [[[[[[[[[[[[[[[[[[[[[[[[[[[[[[1]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]"]
    lines += [f"a{k}: &a{k} [*a{k - 1}]" for k in range(1, 41)]
    e = load_error(with_line("\n".join(lines)))
    assert "through aliases" in e.message


def test_recursive_alias_is_refused():
    e = load_error(with_line("x: &a [*a]"))
    assert "recursive alias" in e.message and e.line == 6


@pytest.mark.parametrize("levels", [8, 9, 20])
def test_alias_bomb_is_measured_not_expanded(levels):
    lines = ['l0: &l0 ["lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol"]']
    lines += [f"l{k}: &l{k} [" + ", ".join([f"*l{k - 1}"] * 9) + "]"
              for k in range(1, levels + 1)]
    done = {}

    def work():
        try:
            load_task_text(with_line("\n".join(lines)), "bomb.yaml", DATA)
        except InputError as exc:
            done["error"] = exc
    th = threading.Thread(target=work, daemon=True)
    th.start()
    th.join(60)          # a generous bound, not a timing test: an expansion never ends
    assert not th.is_alive(), "the alias bomb was expanded"
    assert f"more than {MAX_NODES} values once its aliases are expanded" in \
        done["error"].message


def test_many_values_are_refused_before_building_them():
    e = load_error(with_line("x: [" + ", ".join(["0"] * (MAX_NODES + 10)) + "]"))
    assert f"more than {MAX_NODES} values" in e.message and e.line == 6


def test_aliases_and_merge_keys_within_the_limits_still_work():
    text = BASE_TASK.replace("      base:\n        - [-1,  0, 0, 65.0]\n"
                             "        - [ 0, -1, 0, 45.5]\n        - [ 0,  0, 1,  2.0]\n",
                             "      base: &b\n        - [-1,  0, 0, 65.0]\n"
                             "        - [ 0, -1, 0, 45.5]\n        - [ 0,  0, 1,  2.0]\n")
    text = text.replace("  object:\n", "  obstacles:\n    - &box {name: b1, size: [1, 1, 1]}\n"
                        "    - {<<: *box, name: b2}\n  object:\n")
    task = load_task_text(text, "ok.yaml", DATA)
    assert [o.name for o in task.workcell.obstacles] == ["b1", "b2"]
    np.testing.assert_allclose(task.workcell.obstacles[1].half_extents, [0.005] * 3)


@pytest.mark.parametrize("literal", ["9" * 400, "9" * 5000, "-" + "1" * 30,
                                     "0x" + "f" * 40, "9223372036854775808"])
def test_huge_integers_are_out_of_range_not_overflow(literal):
    for old in ("mass: 0.5", "[-1,  0, 0, 65.0]", "duration: 2.0}"):
        new = old.replace("0.5", literal).replace("65.0", literal).replace("2.0", literal)
        e = load_error(BASE_TASK.replace(old, new, 1))
        assert "out of range" in e.message
        assert e.line is not None


@pytest.mark.parametrize("value, problem", [
    ("1.0e308", "out of range"), ("-1.0e13", "out of range"), (".inf", "non-finite"),
    (".nan", "non-finite")])
def test_numbers_are_finite_and_bounded(value, problem):
    for old in ("mass: 0.5", "[ 0, 1,  0,  0.0]", "position: [65, -6, 7]"):
        new = (old.replace("0.5", value) if "mass" in old else
               old.replace("0.0]", f"{value}]") if "[ 0, 1" in old else
               old.replace("7]", f"{value}]"))
        e = load_error(BASE_TASK.replace(old, new, 1))
        assert problem in e.message, e
        assert e.line is not None


def test_booleans_are_not_numbers():
    e = load_error(BASE_TASK.replace("mass: 0.5", "mass: true"))
    assert e.field == "workcell.object.mass" and "a boolean" in e.message
    e = load_error(BASE_TASK.replace("home: [90, -60, 60, 0, 0]", "home: [90, -60, 60, 0, no]"))
    assert "a boolean" in e.message


@pytest.mark.parametrize("tagged", ["!!float abc", "!!int xyz", "!!timestamp soon",
                                    "!!binary '@@@'", "!!python/object:os.system ls"])
def test_values_that_cannot_be_read_are_errors_at_their_line(tagged):
    e = load_error(BASE_TASK.replace("mass: 0.5", f"mass: {tagged}"))
    assert e.line == BASE_TASK.splitlines().index("    mass: 0.5") + 1


def test_bad_bytes_name_their_line(tmp_path):
    p = tmp_path / "t.yaml"
    p.write_bytes(BASE_TASK.replace("rate: 20", "rate: 20 \xff").encode("latin-1"))
    with pytest.raises(InputError, match=r"t\.yaml:5: not UTF-8 text"):
        load_task(p)
    p.write_bytes(BASE_TASK.replace("rate: 20", "rate: 20\x00").encode())
    with pytest.raises(InputError, match=r"t\.yaml:5: YAML error: the character #x0000"):
        load_task(p)


# --- files: regular files only, size cap before reading --------------------------------

def test_special_files_are_refused_without_reading(tmp_path):
    fifo = tmp_path / "pipe.yaml"
    os.mkfifo(fifo)
    for path, what in ((fifo, "a FIFO"), ("/dev/zero", "a character device"),
                       (tmp_path, "is a directory")):
        with pytest.raises(InputError, match=re.escape(what)) as ei:
            load_yaml(path)             # returns at once: nothing blocks on the FIFO
        assert str(ei.value).startswith(str(path))


def test_a_file_over_the_size_limit_is_refused_before_reading(tmp_path, monkeypatch):
    p = tmp_path / "big.yaml"
    p.write_text("# " + "x" * 5000 + "\n")
    monkeypatch.setattr(yamlsrc, "MAX_FILE_BYTES", 1000)
    with pytest.raises(InputError, match=r"big\.yaml: the file is 5003 bytes, more than the "
                                         r"limit of 1000 bytes"):
        load_yaml(p)


def test_model_and_workcell_files_that_are_not_files_name_the_task_line(tmp_path):
    (tmp_path / "adir.yaml").mkdir()
    text = BASE_TASK.replace("model: rhino_xr3", f"model: {tmp_path / 'adir.yaml'}", 1)
    e = load_error(text)
    assert e.field == "workcell.robots[0].model" and e.line == 11
    assert "is a directory" in e.message
    e = load_error(BASE_TASK.replace("model: rhino_xr3", "model: /dev/zero", 1))
    assert e.line == 11 and "character device" in e.message
    cut = BASE_TASK.index("workcell:")
    e = load_error(BASE_TASK[:cut] + "workcell: no-such-cell.yaml\n"
                   + BASE_TASK[BASE_TASK.index("phases:"):])
    assert e.field == "workcell" and e.line == 7 and "not found" in e.message


@pytest.mark.parametrize("model", ["x" * 5000, "arm\\0.yaml", "  "])
def test_model_names_the_system_refuses_are_input_errors(model):
    e = load_error(BASE_TASK.replace("model: rhino_xr3", f'model: "{model}"', 1))
    assert e.field == "workcell.robots[0].model" and e.line == 11
    assert len(str(e)) < 600


# --- names and printing ------------------------------------------------------------------

@pytest.mark.parametrize("name, problem", [
    ("''", "must not be empty"), ('"ro\\nbot"', "control characters"),
    ('"\\e[31mred"', "control characters"), ('"\\e]0;title\\a"', "control characters"),
    ("robot.1", "must not contain '.'"), ("'[robot]'", "must not contain '['"),
    ("r" * 200, "too long"), ("12", "valid string")])
def test_robot_names_are_checked(name, problem):
    e = load_error(BASE_TASK.replace("name: robot1", f"name: {name}"))
    assert e.field == "workcell.robots[0].name" and e.line == 10
    assert problem in e.message


def test_escape_sequences_and_newlines_never_reach_the_message():
    e = load_error(with_line('"a\\nb\\e[2J": 1'))
    text = str(e)
    assert "\x1b" not in text and "\n" not in text
    assert "a\\nb\\x1b[2J" in text
    assert printable("x\x9b31m\x7f") == "x\\x9b31m\\x7f"
    long = InputError("too long", "f" * 10_000, "s" * 10_000, 3)
    assert len(str(long)) < 1200


def test_check_number_and_check_name_directly():
    assert check_number(3) == 3.0 and check_number("2.5") == 2.5
    for bad in (True, float("nan"), 1e13, 10 ** 400, "x", None, [1]):
        with pytest.raises(ValueError):
            check_number(bad)
    assert check_name("robot 1", column=True) == "robot 1"
    with pytest.raises(ValueError):
        check_name("a\tb")


def test_load_yaml_text_keeps_lines_and_data():
    data, src = load_yaml_text("a:\n  b: [1, 2]\n  c: &x {d: 1}\n  e: *x\n", "t.yaml")
    assert data == {"a": {"b": [1, 2], "c": {"d": 1}, "e": {"d": 1}}}
    assert src.line("a.b[1]") == 2 and src.line("a.e.d") == 3
