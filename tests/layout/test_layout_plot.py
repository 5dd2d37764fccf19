"""search.png: axis labels with the variables' units, the feasible region and the best
candidate marked, for one, two and more variables (made from result rows, no planning)."""

from pathlib import Path

import numpy as np
import pytest
from matplotlib.collections import LineCollection
from matplotlib.patches import Polygon, Rectangle

from coopsim.layout.engine import SearchResult
from coopsim.layout.evaluate import Settings
from coopsim.layout.plot import MARGIN_FLOOR, plot_search, search_figure
from coopsim.layout.template import load_template
from coopsim.layout.variables import grid, parse_vary

SEARCH_TASK = Path(__file__).resolve().parent.parent / "data" / "search_task.yaml"


@pytest.fixture(scope="module")
def template():
    return load_template(SEARCH_TASK)     # lengths in cm, angles in deg


def result_of(template, vary, objective_of, feasible_of, best_at, objective="margin"):
    variables = parse_vary(vary, template.robot_names)
    rows = []
    for x in grid(variables):
        x = [float(v) for v in x]
        rows.append({"values": x, "objective": objective_of(x), "feasible": feasible_of(x),
                     "stage": "exact" if x == best_at else "screen"})
    best = next(r for r in rows if r["values"] == best_at)
    return SearchResult(variables, rows, best, template, 10.0, 20.0, Settings(objective),
                        method="grid")


def legend_texts(ax):
    return [t.get_text() for t in ax.get_legend().get_texts()]


def test_one_variable_units_region_best_and_clipped_penalties(template, tmp_path):
    res = result_of(template, ["robot1.base.y=-8:0:1"],
                    lambda x: {-5.0: 0.03, -4.0: 0.06, 0.0: -3.4}.get(x[0], -0.2),
                    lambda x: x[0] in (-5.0, -4.0), [-4.0])
    fig = search_figure(res)
    ax = fig.axes[0]
    assert ax.get_xlabel() == "robot1.base.y (offset, cm)"
    assert "smallest margin" in ax.get_ylabel()
    # the feasible stretch -5..-4 is shaded, half a step beyond each end
    spans = [p for p in ax.patches if isinstance(p, (Polygon, Rectangle))]
    assert len(spans) == 1
    sp = spans[0]
    if isinstance(sp, Rectangle):          # axvspan: x in data units
        xs = sorted({round(sp.get_x(), 9), round(sp.get_x() + sp.get_width(), 9)})
    else:
        xs = sorted({round(float(v), 9) for v in np.asarray(sp.get_xy())[:, 0]})
    assert xs == [-5.5, -3.5]
    texts = legend_texts(ax)
    assert "feasible region" in texts
    assert any(t.startswith("best: -4") for t in texts)
    # the -3.4 penalty does not squash the margins near 0: drawn on the bottom edge
    lo, hi = ax.get_ylim()
    assert lo == pytest.approx(MARGIN_FLOOR - 0.05) and hi < 0.5
    assert any("below" in t for t in texts)
    fig.clf()
    plot_search(res, tmp_path / "one.png")
    assert (tmp_path / "one.png").stat().st_size > 10_000


def test_two_variables_heat_map_outlines_the_feasible_cells(template):
    feas = {(-4.0, 0.0), (-5.0, 0.0), (-4.0, 1.0)}
    res = result_of(template, ["robot1.base.y=-6:-3:1", "object.yaw=-1:1:1"],
                    lambda x: 0.05 if tuple(x) in feas else -0.5,
                    lambda x: tuple(x) in feas, [-4.0, 0.0])
    fig = search_figure(res)
    ax = fig.axes[0]
    assert ax.get_xlabel() == "robot1.base.y (offset, cm)"
    assert ax.get_ylabel() == "object.yaw (offset, deg)"
    outline = [c for c in ax.collections if isinstance(c, LineCollection)]
    # the union of three unit cells in an L has 8 boundary edges
    assert len(outline) == 1 and len(outline[0].get_segments()) == 8
    assert "feasible region" in legend_texts(ax)
    assert any(t.startswith("best") for t in legend_texts(ax))
    # equal feasible objectives: still a colour bar of readable values, no offset
    bar = fig.axes[1]
    lo, hi = bar.get_ylim()
    assert hi == pytest.approx(0.05) and hi - lo >= 0.05
    fig.canvas.draw()
    assert bar.yaxis.get_offset_text().get_text() == ""


def test_parallel_coordinates_label_every_axis_with_its_values(template):
    vary = ["robot1.base.y=-6:-2:1", "object.x=-1:1:1", "duration_scale=0.8:1.2:0.2"]
    res = result_of(template, vary, lambda x: 0.04 if x[0] == -4.0 else -0.3,
                    lambda x: x[0] == -4.0, [-4.0, 0.0, 1.0])
    fig = search_figure(res)
    ax = fig.axes[0]
    labels = [t.get_text() for t in ax.get_xticklabels()]
    assert labels == ["robot1.base.y\n(offset, cm)", "object.x\n(offset, cm)",
                      "duration_scale\n(factor, 1 = as in the file)"]
    # each axis carries its own searched values, not a shared LO/HI
    values = {t.get_text() for t in ax.texts}
    for v in ("-6", "-5", "-4", "-3", "-2", "-1", "0", "1", "0.8", "1.2"):
        assert v in values
    texts = legend_texts(ax)
    assert "infeasible" in texts
    assert any(t.startswith("feasible") for t in texts)
    assert any(t.startswith("best") and t.endswith("-4, 0, 1") for t in texts)
    # the best line goes through its values on each axis (scaled LO..HI to 0..1)
    best_line = next(ln for ln in ax.get_lines() if ln.get_label().startswith("best"))
    assert np.allclose(best_line.get_ydata(), [0.5, 0.5, 0.5])
