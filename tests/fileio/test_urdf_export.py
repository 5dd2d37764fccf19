"""`coopsim export-urdf`: the whole cell as one URDF that another tool (yourdfpy) loads,
with every robot on its base, its joints moving as coopsim's, the object at its start."""

import contextlib
import io
from pathlib import Path

import numpy as np
import pytest

import coopsim
from coopsim.cli.main import EXIT_OK, main
from coopsim.fileio.task_file import load_task
from coopsim.robots import forward_kinematics

yourdfpy = pytest.importorskip("yourdfpy")
EXAMPLES = Path(coopsim.__file__).resolve().parent / "examples"


@pytest.mark.parametrize("name", ["mixed_cell", "paper_example1"])
def test_exported_cell_loads_and_matches(tmp_path, name):
    out = tmp_path / "cell.urdf"
    buf = io.StringIO()
    with contextlib.redirect_stdout(buf):
        rc = main(["export-urdf", str(EXAMPLES / f"{name}.yaml"), "-o", str(out)])
    assert rc == EXIT_OK and out.exists()
    task = load_task(EXAMPLES / f"{name}.yaml")
    y = yourdfpy.URDF.load(str(out), load_meshes=False)
    rng = np.random.default_rng(0)
    cfg, expect = {}, {}
    for rp in task.workcell.robots:
        m = rp.model
        pre = rp.name + "__"
        q = rng.uniform(np.maximum(m.q_min, -2), np.minimum(m.q_max, 2))
        names = m.joint_names if m.is_chain else m.joint_names
        cfg.update({pre + j: v for j, v in zip(names, q)})
        tip = pre + (m.extras["tip_link"] if m.is_chain else "tool")
        expect[tip] = rp.X_RB @ forward_kinematics(m, q)[0]
    y.update_cfg({**{j: 0.0 for j in y.actuated_joint_names}, **cfg})
    for link, X in expect.items():
        np.testing.assert_allclose(y.get_transform(link, "world"), X, atol=1e-9)
    o = task.workcell.object
    np.testing.assert_allclose(y.get_transform(o.name, "world"), o.X_RP0, atol=1e-12)
