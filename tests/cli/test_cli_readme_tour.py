"""The README's short tour runs as printed, from an empty folder outside the repository.

Every ``coopsim`` line of the tour's command block (continuation lines joined, comments
dropped) runs in order in a fresh folder, each exiting 0 (feasible) and writing what the
later lines read (``out/plan.json``); ``coopsim search`` (a 63-point layout search on a
local Dask cluster, about a minute) is left to tests/cli/test_cli_search*.py, and the
``pip install`` line is not run. The wheel-installed check of the same lines is done by
hand before a release (README: built with ``python -m build --wheel``).
"""

import contextlib
import io
import re
import shlex
from pathlib import Path

import pytest

from coopsim.cli.main import EXIT_OK, main

ROOT = Path(__file__).resolve().parents[2]


def tour_commands() -> list[list[str]]:
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    block = text.split("## A short tour", 1)[1].split("\n## ", 1)[0]
    lines, cur = [], ""
    for raw in block.splitlines():
        if not raw.startswith("    ") or not raw.strip():
            continue
        line = raw.strip()
        if line.startswith("#"):
            continue
        cur += " " + line
        if cur.rstrip().endswith("\\"):
            cur = cur.rstrip()[:-1]
            continue
        lines.append(cur.strip())
        cur = ""
    cmds = []
    for line in lines:
        words = shlex.split(line, comments=True)
        if words and words[0] == "coopsim":
            cmds.append(words[1:])
    return cmds


def test_the_tour_has_the_commands_it_promises():
    cmds = tour_commands()
    assert [c[0] for c in cmds if c[0] != "--version"] == [
        "examples", "examples", "run", "check", "info", "info", "export-urdf", "view", "run",
        "check", "search"]


def test_the_readme_tour_runs_as_printed(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    monkeypatch.setenv("COLUMNS", "80")
    for args in tour_commands():
        if args[0] == "search":
            continue
        out, err = io.StringIO(), io.StringIO()
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            try:
                rc = main(args)
            except SystemExit as exc:
                rc = exc.code
        assert rc in (EXIT_OK, None), f"coopsim {' '.join(args)}: {err.getvalue()}"
    assert (tmp_path / "out" / "plan.json").is_file()
    assert (tmp_path / "view.html").is_file() and (tmp_path / "cell.urdf").is_file()
    assert (tmp_path / "three_robots-out" / "animation.gif").is_file()
    assert len(list((tmp_path / "my-examples").glob("*.yaml"))) >= 7
    assert re.search(r"<robot", (tmp_path / "cell.urdf").read_text())
