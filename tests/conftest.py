"""Fixtures shared by the test folders."""

import os

import pytest


@pytest.fixture
def native_on(monkeypatch):
    """The compiled kernels switched on for the test (whatever ``COOPSIM_NATIVE`` the
    suite runs with); skipped where they are not built, a failure under CI."""
    from coopsim import _native
    if not _native.available():
        if os.environ.get("CI"):
            pytest.fail("compiled kernels missing under CI: " + _native.status())
        pytest.skip(_native.status())
    monkeypatch.setenv(_native.ENV_SWITCH, "1")
