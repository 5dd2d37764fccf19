"""The README's promises: the two commands are there, and its Python tour runs."""

import re
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]


def test_readme_names_the_two_commands_and_the_makefile_has_them():
    text = (ROOT / "README.md").read_text()
    assert "make demo" in text and "make test" in text
    mk = (ROOT / "Makefile").read_text()
    assert re.search(r"^demo:", mk, re.M) and re.search(r"^test:", mk, re.M)
    assert "coopsim demo" in mk


def test_readme_python_tour_runs(tmp_path, monkeypatch):
    code = re.search(r"```python\n(.*?)```", (ROOT / "README.md").read_text(), re.S).group(1)
    monkeypatch.chdir(ROOT)
    code = code.replace('"out"', repr(str(tmp_path / "out")))
    env = {}
    exec(compile(code, "README.md", "exec"), env)
    assert env["plan"].feasible
    assert env["r1"].q.shape == (env["plan"].n_samples, 5)
    assert (tmp_path / "out" / "trajectory.csv").exists()
    assert env["X_BT"].shape == (1000, 4, 4) and np.all(env["ik"].ok)
