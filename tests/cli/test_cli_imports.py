"""What the command imports: heavy libraries only where a command uses them.

Start-up time is measured in benchmarks/bench_cli.py; these tests check the behaviour
behind it (which modules a fresh interpreter has loaded), so they do not depend on the
machine's speed. Each runs in its own interpreter: the test process has imported
everything already.
"""

import json
import subprocess
import sys
from pathlib import Path

import pytest

EXAMPLE = Path(__file__).resolve().parents[2] / "src/coopsim/examples/paper_example1.yaml"

#: Libraries that cost 50 ms or more to import, and the commands that need them.
HEAVY = ("numpy", "scipy", "scipy.spatial", "scipy.linalg", "scipy.sparse", "matplotlib",
         "coal", "trimesh", "yourdfpy", "toppra", "dask", "distributed", "PIL", "pydantic",
         "rich", "yaml", "rosbags", "imageio_ffmpeg")


def _loaded_after(code: str) -> list[str]:
    """The HEAVY modules in ``sys.modules`` after running ``code`` in a fresh
    interpreter (its standard output is discarded; the list comes back on a pipe)."""
    probe = (
        "import io, contextlib, json, os, sys\n"
        "out = os.fdopen(os.dup(1), 'w')\n"
        "with contextlib.redirect_stdout(io.StringIO()):\n"
        + "".join(f"    {line}\n" for line in code.splitlines())
        + f"out.write(json.dumps([m for m in {HEAVY!r} if m in sys.modules]))\n")
    res = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True,
                         timeout=300)
    assert res.returncode == 0, res.stderr
    return json.loads(res.stdout.strip().splitlines()[-1])


def test_importing_the_command_loads_no_heavy_library():
    assert _loaded_after("import coopsim.cli.main") == []


def test_version_loads_no_heavy_library():
    code = ("from coopsim.cli.main import main\n"
            "assert main(['--version']) == 0")
    assert _loaded_after(code) == []


def test_usage_error_loads_no_heavy_library():
    code = ("from coopsim.cli.main import main\n"
            "try:\n"
            "    main(['check'])\n"
            "except SystemExit as exc:\n"
            "    assert exc.code == 2")
    assert _loaded_after(code) == []


def test_spatial_and_kinematics_do_not_import_scipy():
    # the rotation conversions are coopsim's own; the closed-form IK needs no scipy
    code = ("import coopsim.spatial, coopsim.robots, coopsim.robots.ik\n"
            "import coopsim.trajectory.path, coopsim.planning.planner")
    loaded = _loaded_after(code)
    assert not [m for m in loaded if m.startswith("scipy")], loaded
    assert "matplotlib" not in loaded and "coal" not in loaded, loaded


@pytest.mark.parametrize("flags, absent", [
    # interference is the stage that needs coal; nothing of check needs the plots, the
    # mesh readers, the time scaling, dask, pillow or the ROS writer
    (["--no-interference"], ("scipy", "coal")),
    ([], ("matplotlib", "trimesh", "yourdfpy", "toppra", "dask", "distributed", "PIL",
          "rosbags", "imageio_ffmpeg")),
])
def test_check_loads_only_what_it_uses(flags, absent):
    code = ("from coopsim.cli.main import main\n"
            f"assert main(['check', {str(EXAMPLE)!r}, '-q', *{flags!r}]) == 0")
    loaded = _loaded_after(code)
    assert "numpy" in loaded          # it did plan (the probe itself works)
    assert not [m for m in absent if m in loaded], loaded
