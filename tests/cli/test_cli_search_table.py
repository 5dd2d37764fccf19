"""The top-10 table of `coopsim search`: within 80 columns when piped (the five margins
as the smallest one and its name), every margin in its own column on a wide console;
a candidate without a plan (NO_TIMING) has no time."""

import math
from pathlib import Path

from rich.console import Console

from coopsim.cli.search import top_table
from coopsim.layout.engine import SearchResult
from coopsim.layout.evaluate import MARGIN_COLUMNS, Settings
from coopsim.layout.template import load_template
from coopsim.layout.variables import grid, parse_vary

SEARCH_TASK = Path(__file__).resolve().parent.parent / "data" / "search_task.yaml"


def result():
    t = load_template(SEARCH_TASK)
    v = parse_vary(["robot1.base.y=-8:0:1"], t.robot_names)
    rows = []
    for i, (y,) in enumerate(grid(v)):
        ok = y in (-5.0, -4.0)
        r = dict(values=[float(y)], index=i, feasible=ok, stage="exact" if ok else "screen",
                 rate=20.0 if ok else 10.0, violation="" if ok else "COLLISION",
                 violation_robot="" if ok else "robot1",
                 violation_time_s=math.nan if ok else 11.6)
        r.update({c: 0.5 for c in MARGIN_COLUMNS})
        r["speed_margin"] = 0.09 + 0.01 * y if ok else -0.2 + 0.01 * y
        r["objective"] = r["speed_margin"]
        rows.append(r)
    rows[-1].update(violation="NO_TIMING", violation_time_s=math.nan,
                    **{c: math.nan for c in MARGIN_COLUMNS}, objective=-100.0)
    return SearchResult(v, rows, rows[4], t, 10.0, 20.0, Settings(), method="grid")


def render(width):
    con = Console(width=width, record=True, color_system=None)
    con.print(top_table(result(), width=width))
    return con.export_text()


def test_piped_table_fits_80_columns_with_the_smallest_margin():
    text = render(80)
    lines = text.splitlines()
    assert max(len(x) for x in lines) <= 80
    assert "smallest" in text and "margin" in text    # the heading, on two lines
    row4 = next(x for x in lines if x.split()[:1] == ["4"])
    # candidate 4: the smallest of its margins is the speed margin 0.05, whole words
    assert "speed 0.050" in row4 and "-4.0000" in row4 and "20/s exact" in row4
    row0 = next(x for x in lines if x.split()[:1] == ["0"])
    assert "COLLISION" in row0 and "robot1" in text
    row8 = next(x for x in lines if x.split()[:1] == ["8"])
    assert "NO_TIMING" in row8 and "nan" not in text


def test_wide_table_has_every_margin():
    text = render(140)
    header = next(x for x in text.splitlines() if "objective" in x and "#" in x)
    assert header.split()[:8] == ["#", "robot1.base.y", "ok", "limit", "clear", "manip",
                                  "speed", "torque"]
    row0 = next(x for x in text.splitlines() if x.split()[:1] == ["0"])
    assert "COLLISION robot1 at 11.60 s" in row0
