"""The object alone crossing an obstacle between samples: a thin plate the bar of
tests/data/between_samples_wall.yaml (without its wall) passes through between the
samples at 10 and 11 s of its 1 Hz plan, clear of it at both samples. The check between
samples finds it, flags the robots holding the object, and the plan is infeasible."""

from pathlib import Path

import numpy as np
import pytest

from coopsim.fileio.task_file import load_task_text
from coopsim.pipeline import plan_task
from coopsim.status import Status

DATA = Path(__file__).resolve().parent.parent / "data"
WALL = "    - {name: wall, pose: {position: [55.5, 21.7, 45]}, size: [2, 0.05, 4]}\n"
PLATE = "    - {name: plate, pose: {position: [65, 3, 15.5]}, size: [2, 2, 0.05]}\n"
CM = 0.01


@pytest.fixture(scope="module")
def plan():
    text = (DATA / "between_samples_wall.yaml").read_text()
    assert text.count(WALL) == 1
    return plan_task(load_task_text(text.replace(WALL, PLATE), "plate.yaml", DATA),
                     dynamics=False)


def test_the_bar_passes_the_plate_only_between_two_samples(plan):
    # independent evidence: the bar (a 3 x 30 x 3 cm box, not turned in this part of the
    # lift) against the plate (2 x 2 x 0.05 cm at z = 15.5 cm), from its sampled poses
    P = plan.X_RP[:, :3, 3] / CM
    assert np.allclose(plan.X_RP[10:12, :3, :3], np.eye(3), atol=1e-9)
    gap = np.abs(P[:, 2] - 15.5) - (1.5 + 0.025)         # vertical gap (cm)
    assert gap[10] > 0.5 and gap[11] > 0.5                # clear at both samples
    assert P[10, 2] < 15.5 < P[11, 2]                     # below, then above the plate
    for k in (10, 11):                                    # the plate is under the bar
        assert abs(P[k, 0] - 65) + 1 < 1.5 and abs(P[k, 1] - 3) + 1 < 15


def test_the_check_between_samples_finds_it_and_flags_the_holders(plan):
    hits = [e for e in plan.interference.between if e.pair == ("object", "obstacle:plate")]
    assert len(hits) == 1
    h = hits[0]
    assert h.sample == 10 and 10 < h.time < 11 and h.value < 0
    for r in plan.robots:                                 # both hold the bar there
        assert r.grasped[10] and r.grasped[11]
        assert r.status[11] & int(Status.COLLISION)
    assert not plan.feasible
    # the sample distances at both ends are positive: only the check between samples
    # sees the collision, and the minimum clearance includes it
    assert plan.interference.min_distance[10] > 0 and plan.interference.min_distance[11] > 0
    assert plan.interference.min_clearance.value <= h.value
