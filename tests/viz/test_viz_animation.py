"""The animation's scene: lengths in the workcell's unit, the caption clear of the axes."""

from __future__ import annotations

import numpy as np
import pytest
from viz_plans import BASES, make_plan

from coopsim.units import Units
from coopsim.viz.animation import _scene


def _bbox_overlap(a, b):
    return a.x0 < b.x1 and b.x0 < a.x1 and a.y0 < b.y1 and b.y0 < a.y1


@pytest.mark.parametrize("units,scale", [(Units(length="cm", angle="deg"), 100.0),
                                         (Units(), 1.0), (Units(length="mm"), 1000.0)])
def test_scene_is_drawn_in_the_workcell_length_unit(rhino, units, scale):
    plan = make_plan(rhino, 2, duration=1.0, rate=20.0, units=units)
    shown = np.arange(0, len(plan.t), 5)
    fig, draw = _scene(plan, shown, (6.4, 4.8), 40)
    draw(0)
    ax = fig.axes[0]
    u = units.length
    assert (ax.get_xlabel(), ax.get_ylabel(), ax.get_zlabel()) == (f"x [{u}]", f"y [{u}]",
                                                                   f"z [{u}]")
    arms = [ln for ln in ax.get_lines() if ln.get_label() in ("robot1", "robot2")]
    for arm, base in zip(arms, BASES):
        x, y, z = arm.get_data_3d()
        # the polyline starts at the base: (65.0, 45.5, 2.0) cm and (65.0, -40.5, 2.0) cm
        np.testing.assert_allclose([x[0], y[0], z[0]], np.array(base) * scale, atol=1e-9)
    # every joint origin (even polyline points) in the file unit
    k = 3
    draw(k)
    origins = plan.robots[1].frames[shown[k], :, :3, 3] * scale
    x, y, z = arms[1].get_data_3d()
    np.testing.assert_allclose(np.column_stack([x, y, z])[0:-1:2], origins, atol=1e-9)
    # the bar: 3 x 30 x 3 cm centred at (65, 2.5, 10) cm at t = 0 (viz_plans.make_plan)
    draw(0)
    pts = np.concatenate([np.column_stack(ln.get_data_3d()) for ln in ax.get_lines()
                          if ln.get_color() == "#8a6a30"])
    np.testing.assert_allclose(pts.min(axis=0), np.array([0.635, -0.125, 0.085]) * scale,
                               atol=1e-9)
    np.testing.assert_allclose(pts.max(axis=0), np.array([0.665, 0.175, 0.115]) * scale,
                               atol=1e-9)
    # the axes' box holds the whole scene, in the same unit
    lo, hi = ax.get_xlim()
    assert lo < 0.635 * scale and hi > 0.665 * scale and hi - lo < 2.0 * scale


def test_caption_is_the_title_clear_of_the_tick_labels(rhino):
    plan = make_plan(rhino, 2, duration=4.0, rate=10.0)
    shown = np.arange(len(plan.t))
    fig, draw = _scene(plan, shown, (6.4, 4.8), 80)
    k = int(np.searchsorted(plan.t, 2.5))             # in the cooperation phase
    draw(k)
    caption = fig.get_suptitle()
    assert caption == f"t = {plan.t[k]:.2f} s  cooperation"
    fig.canvas.draw()
    r = fig.canvas.get_renderer()
    title = fig._suptitle.get_window_extent(r)
    ax = fig.axes[0]
    labels = [t for axis in (ax.xaxis, ax.yaxis, ax.zaxis) for t in axis.get_ticklabels()
              if t.get_text()]
    assert labels
    assert not any(_bbox_overlap(title, t.get_window_extent(r)) for t in labels)
    assert not any(_bbox_overlap(title, t.get_window_extent(r))
                   for t in (ax.xaxis.label, ax.yaxis.label, ax.zaxis.label))
    assert not any(t.get_text().startswith("t = ") for t in ax.texts)
