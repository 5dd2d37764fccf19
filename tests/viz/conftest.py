"""Fixtures of the viz tests (plans built in viz_plans.py)."""

from __future__ import annotations

import pytest
from viz_plans import make_plan

from coopsim.fileio.model_file import load_model


@pytest.fixture(scope="session")
def rhino():
    return load_model("rhino_xr3")


@pytest.fixture
def plan2(rhino):
    """Two arms, 4 s at 100 samples/s, cm/deg workcell."""
    return make_plan(rhino, 2)
