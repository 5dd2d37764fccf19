"""The committed viewer bundle is what ``viewer/`` builds (``make viewer``)."""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
VIEWER = ROOT / "viewer"
COMMITTED = ROOT / "src" / "coopsim" / "viz" / "assets" / "viewer.bundle.js"


def _run(cmd, timeout):
    return subprocess.run(cmd, cwd=VIEWER, capture_output=True, text=True, timeout=timeout)


def test_committed_bundle_is_up_to_date(tmp_path):
    npm = shutil.which("npm")
    if npm is None:
        pytest.skip("npm not found: cannot check that viewer.bundle.js matches viewer/src")
    if not (VIEWER / "node_modules" / "three").is_dir() or \
            not (VIEWER / "node_modules" / "esbuild").is_dir():
        res = _run([npm, "ci", "--no-audit", "--no-fund"], timeout=600)
        if res.returncode != 0:
            pytest.skip(f"npm ci failed (no network?): {res.stderr.strip()[-300:]}")
    out = tmp_path / "viewer.bundle.js"
    res = _run([npm, "run", "--silent", "build", "--", str(out)], timeout=300)
    assert res.returncode == 0, f"npm run build failed:\n{res.stdout}\n{res.stderr}"
    built = out.read_bytes()
    assert built, "the build wrote an empty bundle"
    assert built == COMMITTED.read_bytes(), (
        "src/coopsim/viz/assets/viewer.bundle.js is stale (it differs from a fresh build of "
        "viewer/src): run make viewer and commit the bundle")
