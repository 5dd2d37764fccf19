"""``coopsim search -q``: as for run, nothing on stdout or stderr but errors and the
warnings that matter; the files are written and the exit status is the search's."""

import contextlib
import io

from coopsim.cli.main import EXIT_INFEASIBLE, EXIT_OK, main
from coopsim.fileio.examples import resolve_task_file


def run_cli(args):
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        rc = main(args)
    return rc, out.getvalue(), err.getvalue()


def test_search_quiet_prints_nothing(dask_client, tmp_path):
    task = str(resolve_task_file("paper_example1"))
    common = [task, "--vary", "robot1.base.x=-0.01:0.01:0.01",
              "--screen-rate", "5", "--no-plot", "--scheduler", dask_client.scheduler.address]
    rc, stdout, stderr = run_cli(["search", *common, "-o", str(tmp_path / "q"), "-q"])
    assert rc in (EXIT_OK, EXIT_INFEASIBLE), stderr
    assert (stdout, stderr) == ("", "")
    assert (tmp_path / "q" / "results.csv").exists()
    rc2, stdout2, _ = run_cli(["search", *common, "-o", str(tmp_path / "v")])
    assert rc2 == rc and "candidates" in stdout2 and "Wrote" in stdout2
