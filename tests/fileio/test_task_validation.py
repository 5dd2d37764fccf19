"""Task-file checks that need more than one bad line: defaults that must not depend on
the declared units, bounds at their edges, and the cooperation path checked at load
time from the right start frame."""

import re
from pathlib import Path

import pytest

from coopsim.errors import InputError
from coopsim.fileio.task_file import (DEFAULT_RELEASE, MAX_RATE, MAX_SAMPLES, load_task_text)

DATA = Path(__file__).resolve().parent.parent / "data"
BASE_TASK = (DATA / "two_rhinos.yaml").read_text()
# The base task's phases give 2 (home) + 5 + 2 (single) + 3 + 8 (cooperation) + 0.5
# (release) + 2 (retreat) + 5 (return) seconds.
BASE_SECONDS = 27.5


def edit(text: str, old: str, new: str) -> str:
    assert text.count(old) == 1, f"expected exactly one {old!r}"
    return text.replace(old, new)


def phase(task, kind):
    return next(p for p in task.phases if p.kind == kind)


# --- release: 0.5 s whatever the time unit ---------------------------------------------

def test_release_default_is_half_a_second_in_seconds():
    text = edit(BASE_TASK, "  - release: {duration: 0.5}\n", "  - release:\n")
    assert phase(load_task_text(text), "release").timing.Tf == pytest.approx(0.5)
    assert DEFAULT_RELEASE == 0.5


def test_release_default_is_half_a_second_in_milliseconds():
    text = edit(edit(BASE_TASK, "time: s", "time: ms"), "  - release: {duration: 0.5}\n",
                "  - release: {}\n")
    tm = phase(load_task_text(text), "release").timing
    assert (tm.T1, tm.T2, tm.Tf) == pytest.approx((0.0, 0.0, 0.5))


def test_release_duration_in_milliseconds_is_converted():
    text = edit(edit(BASE_TASK, "time: s", "time: ms"), "release: {duration: 0.5}",
                "release: {duration: 500}")
    assert phase(load_task_text(text), "release").timing.Tf == pytest.approx(0.5)


# --- accel_fraction of a via's duration: [0, 0.5] with both ends allowed ----------------

@pytest.mark.parametrize("frac, T1, T2", [(0, 0.0, 4.0), (0.5, 2.0, 2.0), (0.1, 0.4, 3.6)])
def test_via_accel_fraction_bounds_are_inclusive(frac, T1, T2):
    text = edit(BASE_TASK, "{T1: 0.75, T2: 2.25, Tf: 3.0}",
                f"{{duration: 4, accel_fraction: {frac}}}")
    tm = phase(load_task_text(text), "cooperation").vias[0].timing
    assert (tm.T1, tm.T2, tm.Tf) == pytest.approx((T1, T2, 4.0))


def test_via_duration_without_accel_fraction_uses_a_quarter():
    text = edit(BASE_TASK, "{T1: 0.75, T2: 2.25, Tf: 3.0}", "{duration: 4}")
    tm = phase(load_task_text(text), "cooperation").vias[0].timing
    assert (tm.T1, tm.T2, tm.Tf) == pytest.approx((1.0, 3.0, 4.0))


def test_approach_timing_lands_in_approach_not_in_the_joint_move():
    text = edit(BASE_TASK, "approach_duration: 2.0", "approach_timing: {T1: 1, T2: 3, Tf: 4}")
    single = phase(load_task_text(text), "single")
    assert (single.approach_timing.T1, single.approach_timing.T2,
            single.approach_timing.Tf) == pytest.approx((1.0, 3.0, 4.0))
    assert single.timing.Tf == pytest.approx(5.0)          # the phase's own duration: 5.0


# --- colours ----------------------------------------------------------------------------

@pytest.mark.parametrize("color", ["#1f77b4", "#1F77B4", "#000000"])
def test_hex_colors_are_accepted(color):
    text = edit(BASE_TASK, "      home: [90, -60, 60, 0, 0]\n",
                f'      home: [90, -60, 60, 0, 0]\n      color: "{color}"\n')
    assert load_task_text(text).workcell.robot("robot1").color == color


@pytest.mark.parametrize("color", ["1f77b4", "#1f77b4ff", "#1f77g4", "# 1f77b"])
def test_malformed_colors_are_refused(color):
    text = edit(BASE_TASK, "      home: [90, -60, 60, 0, 0]\n",
                f'      home: [90, -60, 60, 0, 0]\n      color: "{color}"\n')
    with pytest.raises(InputError, match=re.escape(f"got {color!r}")) as ei:
        load_task_text(text)
    assert ei.value.field == "workcell.robots[0].color"


# --- rate and sample count ----------------------------------------------------------------

def test_rate_at_its_limit_is_accepted():
    # a short task (1 s path + 0.1 s release: 110000 samples) at the highest rate
    text = BASE_TASK.split("phases:\n")[0] + (
        "phases:\n  - cooperation:\n      vias:\n        - translate: [0, 0, 1]\n"
        "          duration: 1\n  - release: {duration: 0.1}\n")
    text = edit(text, "rate: 20", f"rate: {MAX_RATE:g}")
    assert load_task_text(text).rate == MAX_RATE


@pytest.mark.parametrize("share, ok", [(0.99, True), (1.01, False)])
def test_sample_count_bound_counts_the_given_durations(share, ok):
    rate = share * MAX_SAMPLES / BASE_SECONDS
    text = edit(BASE_TASK, "rate: 20", f"rate: {rate!r}")
    if ok:
        assert load_task_text(text).rate == pytest.approx(rate)
    else:
        with pytest.raises(InputError, match=rf"over the {BASE_SECONDS:g} s the phases give"
                                             rf".*more than the limit of {MAX_SAMPLES}") as ei:
            load_task_text(text)
        assert ei.value.field == "rate"


def test_automatic_durations_do_not_count():
    # without durations the joint moves are timed by the planner: only the path (11 s)
    # and the release default (0.5 s) are known at load time
    text = BASE_TASK
    for old, new in (("  - home: {duration: 2.0}", "  - home:"),
                     ("{approach: 5.0, duration: 5.0, approach_duration: 2.0}", "{approach: 5.0}"),
                     ("  - release: {duration: 0.5}", "  - release:"),
                     ("{distance: 3.0, duration: 2.0}", "{distance: 3.0}"),
                     ("  - return: {duration: 5.0}", "  - return:")):
        text = edit(text, old, new)
    rate = 1.01 * MAX_SAMPLES / 11.5
    with pytest.raises(InputError, match=r"over the 11\.5 s the phases give"):
        load_task_text(edit(text, "rate: 20", f"rate: {rate!r}"))
    assert load_task_text(edit(text, "rate: 20", f"rate: {0.99 * MAX_SAMPLES / 11.5!r}"))


# --- the cooperation path, checked at load time -----------------------------------------

# Leader robot2's tool frame at its grasp: object pose (65, -6, 7) cm, identity rotation,
# composed with Table 3's grasp R = [[0,-1,0],[-1,0,0],[0,0,-1]], p = (0, -13, -1):
# R as is, p = (65, -19, 6). A via 20 cm straight up from there keeps the rotation.
LEADER_UP = ("        - name: lifted\n"
             "          pose: {position: [65, -19, 26], "
             "rotation: [[0, -1, 0], [-1, 0, 0], [0, 0, -1]]}\n"
             "          timing: {v_max: 5, a_max: 10}\n")
VIA0 = ("        - name: lifted\n          translate: [0, 14, 17]\n"
        "          timing: {T1: 0.75, T2: 2.25, Tf: 3.0}\n")


def test_path_check_starts_at_the_leaders_grasp():
    text = edit(edit(BASE_TASK, VIA0, LEADER_UP), "leader: null", "leader: robot2")
    coop = phase(load_task_text(text), "cooperation")
    assert coop.vias[0].v_max == pytest.approx(0.05)


def test_path_check_starts_at_the_object_pose_without_leader():
    # the same absolute pose is turned from the object's start pose (identity), and
    # position limits alone cannot time a rotation. With rotation: euler the rotation's
    # length is the sum of the ZYX angle changes: R = Rz(-90) Ry(0) Rx(180), so
    # 90 + 0 + 180 deg = 3 pi / 2 rad
    text = edit(BASE_TASK, VIA0, LEADER_UP)
    with pytest.raises(InputError, match=r"rotation moves 4\.71239 rad but neither w_max "
                                         r"nor alpha_max is given") as ei:
        load_task_text(text, "t.yaml")
    assert ei.value.field == "phases[2].cooperation.vias[0]"
    assert ei.value.line == text.splitlines().index("        - name: lifted") + 1


def test_limit_timed_via_counts_its_duration():
    # 20 cm at v_max 5 cm/s, a_max 10 cm/s^2, by hand: 0.5 s ramps covering 1.25 cm
    # each, 17.5 cm cruise at 5 cm/s = 3.5 s: 4.5 s instead of the 3 s of the base via
    text = edit(edit(BASE_TASK, VIA0, LEADER_UP), "leader: null", "leader: robot2")
    seconds = BASE_SECONDS - 3.0 + 4.5
    rate = 1.01 * MAX_SAMPLES / seconds
    with pytest.raises(InputError, match=rf"over the {seconds:g} s the phases give"):
        load_task_text(edit(text, "rate: 20", f"rate: {rate!r}"))


def test_blend_time_is_accepted_in_blend_mode():
    text = edit(BASE_TASK, "      mode: stop\n", "      mode: blend\n      blend_time: 0.5\n")
    coop = phase(load_task_text(text), "cooperation")
    assert (coop.mode, coop.blend_time) == ("blend", pytest.approx(0.5))


# --- sizes: no larger than a mesh may be (the distance solver crashed on 10,000 km) -----

@pytest.mark.parametrize("size, ok", [("[3, 10000, 3]", True), ("[3, 10001, 3]", False),
                                      ("[3, 1e9, 3]", False)])
def test_object_sizes_at_most_100_m_in_the_files_units(size, ok):
    # the base task's lengths are in cm: 10,000 cm is the limit, 100 m
    text = edit(BASE_TASK, "size: [3, 30, 3]", f"size: {size}")
    if ok:
        assert load_task_text(text).workcell.object.size[1] == pytest.approx(100.0)
        return
    with pytest.raises(InputError, match=r"object\.size.*at most 100 m"):
        load_task_text(text)


def test_a_cylinder_10000_km_long_is_refused_with_its_line():
    text = edit(BASE_TASK, "    shape: box\n    size: [3, 30, 3]",
                "    shape: cylinder\n    size: [2.5, 1e9]")
    with pytest.raises(InputError) as err:
        load_task_text(text)
    msg = str(err.value)
    assert "workcell.object.size" in msg and "at most 100 m" in msg and ":" in msg.split()[0]


def test_obstacle_box_sizes_at_most_100_m():
    text = edit(BASE_TASK, "  object:\n", "  obstacles:\n    - name: wall\n"
                "      size: [20000, 10, 10]\n      pose: {position: [0, 200, 0]}\n"
                "  object:\n")
    with pytest.raises(InputError, match=r"obstacles\[0\]\.size.*at most 100 m"):
        load_task_text(text)
