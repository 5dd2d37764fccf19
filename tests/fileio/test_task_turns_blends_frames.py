"""Task-file options of the cooperation path and of frames: a `rotate` of 180 degrees or
more turns as written (checked through the planned joints of an arm that rolls its
wrist), `blend_radius` (validated; the blended path is continuous in velocity and leaves
the corner where the radius says), `orthonormalize` for rotations written to 4 digits."""

import contextlib
import io
import warnings

import numpy as np
import pytest

from coopsim.cli.main import EXIT_OK, main
from coopsim.errors import InputError
from coopsim.fileio.frames import FrameWarning
from coopsim.fileio.model_file import load_model
from coopsim.fileio.task_file import load_task_text
from coopsim.planning.planner import plan_task
from coopsim.robots import forward_kinematics


# --- rotate: 180 degrees or more ---------------------------------------------------------

def _roll_text(angle, q6_deg=0.0, rotation="axis"):
    """One PUMA holding the object at its tool frame; the object turns ``angle`` about the
    tool axis, so only wrist_3 has to move: by exactly that angle."""
    m = load_model("puma560")
    q = np.radians([10.0, -30.0, 40.0, 20.0, 50.0, q6_deg])
    X = forward_kinematics(m, q[None])[0]
    rows = "\n".join(f"        - [{', '.join(f'{x:.17g}' for x in r)}]" for r in X[:3])
    z = ", ".join(f"{x:.17g}" for x in X[:3, 2])
    return f"""
units: {{length: m, angle: deg, mass: kg}}
rate: 100
workcell:
  robots:
    - name: p
      model: puma560
      base: identity
      grasp: identity
      home: [{', '.join(f'{x:.17g}' for x in np.degrees(q))}]
  object:
    shape: box
    size: [0.05, 0.05, 0.05]
    mass: 0.1
    pose:
{rows}
phases:
  - cooperation:
      rotation: {rotation}
      vias:
        - rotate: {{axis: [{z}], angle: {angle}}}
          duration: 4
"""


@pytest.mark.parametrize("angle, q6, rotation", [(200.0, 0.0, "axis"), (-200.0, 0.0, "axis"),
                                                 (360.0, -170.0, "axis")])
def test_a_rotate_of_180_or_more_turns_the_wrist_by_that_angle(angle, q6, rotation):
    task = load_task_text(_roll_text(angle, q6, rotation), "roll.yaml")
    v = task.phases[0].vias[0]
    assert v.turn is not None and np.degrees(np.linalg.norm(v.turn)) == pytest.approx(abs(angle))
    plan = plan_task(task, interference=False, dynamics=False)
    assert plan.feasible, plan.report["violations"]
    q = plan.robots[0].q
    travel = np.degrees(q[-1, 5] - q[0, 5])
    assert abs(travel) == pytest.approx(abs(angle), abs=1e-6)   # not 160 the other way
    assert np.ptp(q[:, :5], axis=0).max() < 1e-6                # only the roll moves
    mid = np.argmin(np.abs(plan.t - plan.t[-1] / 2))
    assert abs(np.degrees(q[mid, 5] - q[0, 5])) == pytest.approx(abs(angle) / 2, abs=0.5)
    np.testing.assert_allclose(plan.X_RP[-1], task.phases[0].vias[0].X, atol=1e-9)
    # the speed never changes sign: one turn one way
    qd = np.gradient(q[:, 5], plan.t)
    assert np.all(np.sign(angle) * qd >= -1e-9)


def test_a_rotate_below_180_is_unchanged():
    task = load_task_text(_roll_text(90.0), "roll.yaml")
    assert task.phases[0].vias[0].turn is None


def test_time_scaling_follows_the_written_turn_too():
    txt = _roll_text(270.0, -100.0).replace("          duration: 4\n", "").replace(
        "      rotation: axis\n", "      rotation: axis\n      time_scaling: fit\n")
    plan = plan_task(load_task_text(txt, "roll.yaml"), interference=False, dynamics=False)
    q = plan.robots[0].q
    assert np.degrees(q[-1, 5] - q[0, 5]) == pytest.approx(270.0, abs=1e-6)


# --- blend_radius --------------------------------------------------------------------------

def _blend_text(extra="blend_radius: 2.0", mode="blend"):
    """The PUMA carrying a box round a right-angled corner in cm: 10 cm along x, then
    10 cm along y."""
    m = load_model("puma560")
    q = np.radians([10.0, -30.0, 40.0, 20.0, 50.0, 0.0])
    X = forward_kinematics(m, q[None])[0]
    rows = "\n".join(f"        - [{', '.join(f'{x:.17g}' for x in r[:3])}, {r[3] * 100:.17g}]"
                     for r in X[:3])
    return f"""
units: {{length: cm, angle: deg, mass: kg}}
rate: 500
workcell:
  robots:
    - name: p
      model: puma560
      base: identity
      grasp: identity
      home: [{', '.join(f'{x:.17g}' for x in np.degrees(q))}]
  object:
    shape: box
    size: [5, 5, 5]
    mass: 0.1
    pose:
{rows}
phases:
  - cooperation:
      mode: {mode}
      {extra}
      vias:
        - translate: [10, 0, 0]
          duration: 2
        - name: across
          translate: [0, 10, 0]
          duration: 2
"""


def test_blend_radius_gives_a_continuous_path_that_leaves_the_corner_at_the_radius():
    # 1 cm: inside the ramps (each 0.5 s ramp covers 1.67 cm of a 10 cm, 2 s segment)
    task = load_task_text(_blend_text("blend_radius: 1.0"), "blend.yaml")
    assert task.phases[0].blend_radius == pytest.approx(0.01)
    plan = plan_task(task, interference=False, dynamics=False)
    assert plan.feasible, plan.report["violations"]
    p = plan.X_RP[:, :3, 3]
    p0 = p[0]
    corner = p0 + [0.1, 0.0, 0.0]
    # velocity from finite differences: continuous (no step larger than the peak
    # acceleration times the step), and matching the planned twist
    dt = plan.t[1] - plan.t[0]
    v = np.diff(p, axis=0) / dt
    a_max = np.abs(plan.A_RP[:, :3]).max()
    assert np.abs(np.diff(v, axis=0)).max() <= 1.01 * a_max * dt
    np.testing.assert_allclose(v, (plan.V_RP[1:, :3] + plan.V_RP[:-1, :3]) / 2,
                               atol=a_max * dt)
    assert np.linalg.norm(v[len(v) // 2]) > 0.03                  # no stop at the corner
    # the corner is cut (not reached), the path comes no further from it than the radius
    # while off the straight lines, and it leaves them where the radius says
    d = np.linalg.norm(p - corner, axis=1)
    on_x = np.abs(p[:, 1] - p0[1]) < 1e-9
    on_y = np.abs(p[:, 0] - corner[0]) < 1e-9
    off = ~(on_x | on_y)
    assert off.any() and d.min() > 0.003          # 0.35 r at the middle of the blend
    assert d[off].max() <= 0.01 * (1 + 1e-6)
    assert d[off].max() > 0.0095
    # shorter than stopping at the corner
    stop = plan_task(load_task_text(_blend_text("", "stop"), "stop.yaml"),
                     interference=False, dynamics=False)
    assert plan.t[-1] < stop.t[-1] - 0.2


def test_blend_radius_0_stops_at_the_via():
    a = plan_task(load_task_text(_blend_text("blend_radius: 0"), "b.yaml"), interference=False,
                  dynamics=False)
    b = plan_task(load_task_text(_blend_text("", "stop"), "s.yaml"), interference=False,
                  dynamics=False)
    assert a.t[-1] == pytest.approx(b.t[-1])
    np.testing.assert_allclose(a.X_RP, b.X_RP, atol=1e-12)


@pytest.mark.parametrize("extra, mode, msg", [
    ("blend_radius: 2.0", "stop", r"cooperation\.blend_radius: blend_radius needs mode: blend"),
    ("blend_radius: -1", "blend", r"cooperation\.blend_radius: must not be negative"),
    ("{blend_radius: 2.0, blend_time: 0.2}", "blend", None),
    ("blend_radius: 6", "blend", r"cooperation\.blend_radius: blend_radius 6 cm is more than "
                                 r"half of segment 0, 10 cm long, next to the blend at via 0: "
                                 r"at most 5 cm"),
    ("blend_radius: .nan", "blend", r"cooperation\.blend_radius"),
])
def test_bad_blend_radius_is_one_line(extra, mode, msg):
    if extra.startswith("{"):
        extra = "blend_radius: 2.0\n      blend_time: 0.2"
        msg = r"cooperation\.blend_radius: give blend_time or blend_radius, not both"
    with pytest.raises(InputError, match=r"^blend\.yaml:\d+: phases\[0\]\." + msg) as exc:
        load_task_text(_blend_text(extra, mode), "blend.yaml")
    assert "\n" not in str(exc.value)


# --- orthonormalize --------------------------------------------------------------------------

def _rounded_text(orth=None, rows=None):
    rows = rows or ("        - [0.7071, -0.7071, 0, 50]\n"
                    "        - [0.7071, 0.7071, 0, 0]\n"
                    "        - [0, 0, 1, 30]\n")
    head = "" if orth is None else f"orthonormalize: {orth}\n"
    return f"""units: {{length: cm, angle: deg}}
{head}workcell:
  robots:
    - {{name: p, model: puma560, base: identity, grasp: identity, home: [0, 0, 0, 0, 0, 0]}}
  object:
    shape: box
    size: [10, 10, 10]
    mass: 1
    pose:
{rows}phases:
  - cooperation: {{vias: [{{translate: [0, 0, 5], duration: 1}}]}}
"""


def test_a_rotation_written_to_4_digits_is_refused_with_the_deviation_and_the_option():
    with pytest.raises(InputError) as exc:
        load_task_text(_rounded_text(), "r.yaml")
    msg = str(exc.value)
    dev = abs(0.7071 ** 2 * 2 - 1)
    assert msg.startswith("r.yaml:9: workcell.object.pose: not orthonormal: |R^T R - I| = "
                          f"{dev:.3g} (tolerance 1e-06)"), msg
    assert "orthonormalize: true" in msg and "\n" not in msg


def test_orthonormalize_takes_the_nearest_rotation_with_one_warning_line():
    with warnings.catch_warnings(record=True) as w:
        warnings.simplefilter("always")
        task = load_task_text(_rounded_text("true"), "r.yaml")
    msgs = [str(x.message) for x in w if issubclass(x.category, FrameWarning)]
    assert len(msgs) == 1
    dev = abs(0.7071 ** 2 * 2 - 1)             # |c1 . c1 - 1| of a column (1.9e-05)
    assert msgs[0].startswith("r.yaml:10: workcell.object.pose: rotation not orthonormal "
                              f"(|R^T R - I| = {dev:.2g}): replaced by the nearest rotation")
    R = task.workcell.object.X_RP0[:3, :3]
    np.testing.assert_allclose(R.T @ R, np.eye(3), atol=1e-14)
    c = np.cos(np.pi / 4)
    np.testing.assert_allclose(R, [[c, -c, 0], [c, c, 0], [0, 0, 1]], atol=1e-15)
    np.testing.assert_allclose(task.workcell.object.X_RP0[:3, 3], [0.5, 0, 0.3])


def test_orthonormalize_still_refuses_a_reflection_and_a_wrong_matrix():
    refl = ("        - [0.7071, 0.7071, 0, 50]\n"
            "        - [0.7071, -0.7071, 0, 0]\n"
            "        - [0, 0, 1, 30]\n")
    with pytest.raises(InputError, match=r"workcell\.object\.pose: determinant -1\.000: a "
                                         r"reflection"):
        load_task_text(_rounded_text("true", refl), "r.yaml")
    typo = ("        - [0.7071, -0.7071, 0, 50]\n"
            "        - [0.7071, 0.6071, 0, 0]\n"
            "        - [0, 0, 1, 30]\n")
    with pytest.raises(InputError, match=r"workcell\.object\.pose: not orthonormal: .* too far "
                                         r"from a rotation for orthonormalize"):
        load_task_text(_rounded_text("true", typo), "r.yaml")
    with pytest.raises(InputError, match=r"r\.yaml:\d+: orthonormalize"):
        load_task_text(_rounded_text("yes please"), "r.yaml")


def test_orthonormalize_in_the_rotation_form_and_through_the_cli(tmp_path):
    rows = ("      position: [50, 0, 30]\n"
            "      rotation: [[0.7071, -0.7071, 0], [0.7071, 0.7071, 0], [0, 0, 1]]\n")
    txt = _rounded_text("true", rows).replace("    pose:\n", "    pose:\n")
    f = tmp_path / "r.yaml"
    f.write_text(txt)
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        rc = main(["check", str(f), "-q", "--no-interference"])
    lines = [ln for ln in err.getvalue().splitlines() if "warning" in ln]
    assert len(lines) == 1 and "r.yaml:" in lines[0] and "workcell.object.pose" in lines[0]
    assert "replaced by the nearest rotation" in lines[0]
    assert rc in (EXIT_OK, 1)        # planned (the plan's own feasibility is not the point)
