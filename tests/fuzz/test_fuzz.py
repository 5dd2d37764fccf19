"""The fuzzer (fuzz/fuzz.py): its mutator, its worker limits and outcome classes, the
minimised reproducers; and the bounded slice of the real fuzzing run that CI runs."""

import json
import os
import random
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[2]
FUZZ = ROOT / "fuzz" / "fuzz.py"
sys.path.insert(0, str(FUZZ.parent))
import fuzz  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))


def test_mutator_is_reproducible_and_changes_the_seeds():
    seeds = fuzz.load_seeds()
    assert seeds["task"] and seeds["model"] and seeds["plan"]
    a, b = fuzz.Mutator(seeds, 3), fuzz.Mutator(seeds, 3)
    cases = [a.case(i) for i in range(300)]
    assert cases == [b.case(i) for i in range(300)]
    originals = {t for items in seeds.values() for _, t in items}
    assert sum(text not in originals for _, text in cases) > 280
    assert {k for k, _ in cases} == {"task", "model", "plan", "urdf", "mesh"}
    # --kinds task,model,plan: the cases of the fuzzer before URDF and mesh cases
    c = fuzz.Mutator(seeds, 3, {k: fuzz.WEIGHTS[k] for k in ("task", "model", "plan")})
    assert {c.case(i)[0] for i in range(300)} == {"task", "model", "plan"}


def test_cases_are_the_same_in_every_run():
    # two processes (different hash seeds, different clocks): the same cases of every
    # kind; the generated plan.json seed once carried its stage timings, so plan cases
    # changed from run to run
    code = ("import hashlib, sys; sys.path.insert(0, %r); import fuzz; "
            "m = fuzz.Mutator(fuzz.load_seeds(), 5); h = {}\n"
            "for i in range(400):\n"
            "    k, t = m.case(i); h.setdefault(k, hashlib.sha1()).update("
            "t.encode('utf-8', 'surrogatepass'))\n"
            "print(sorted((k, v.hexdigest()) for k, v in h.items()))" % str(FUZZ.parent))
    runs = [subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                           timeout=600, env={**os.environ, "PYTHONHASHSEED": seed},
                           check=True).stdout for seed in ("1", "2")]
    assert runs[0] == runs[1] and "'plan'" in runs[0]


def test_structured_mutations_keep_most_cases_parseable():
    rng = random.Random(5)
    doc = yaml.safe_load((ROOT / "tests/data/two_rhinos.yaml").read_text())
    for _ in range(200):
        fuzz.dump("task", fuzz.mutate_data(doc, rng, []), rng)   # never raises


def run_fuzz(tmp_path, *extra):
    out = tmp_path / "findings"
    js = tmp_path / "summary.json"
    r = subprocess.run([sys.executable, str(FUZZ), "--out", str(out), "--json", str(js),
                        "--quiet", *extra], capture_output=True, text=True, timeout=1200,
                       env={**os.environ, "PYTHONPATH": str(Path(__file__).parent)})
    return r, json.loads(js.read_text()), out


def test_faults_are_classified_and_minimised(tmp_path):
    corpus = tmp_path / "corpus"
    corpus.mkdir()
    # seeds whose mutations hit each fault; the fault word sits on one line among many
    for word in ("boom", "spin", "eat", "fine"):
        lines = [f"k{i}: {i}" for i in range(40)]
        lines[17] = f"w: {word}"
        (corpus / f"{word}.yaml").write_text("\n".join(lines) + "\n")
    r, s, out = run_fuzz(tmp_path, "--target", "fuzz_targets:faulty", "--cases", "40",
                         "--corpus", str(corpus), "--only-corpus", "--timeout", "1", "--memory-mb", "1500",
                         "--workers", "2")
    assert r.returncode == 1, r.stdout + r.stderr
    o = s["outcomes"]
    assert o["crash"] > 0 and o["hang"] > 0 and o["memory"] > 0
    assert sum(o.values()) == s["cases"] == 40
    names = sorted(p.name for p in out.glob("*.yaml"))
    kinds = {n.split("-")[0] for n in names}
    assert {"crash", "hang", "memory"} <= kinds
    for p in out.glob("crash-*.yaml"):
        assert "boom" in p.read_text()
        assert len(p.read_text().splitlines()) <= 2            # minimised to its line
        assert "ZeroDivisionError" in Path(f"{p}.txt").read_text()


#: CI runs the slice the issue asks for (>= 20,000 cases, a few minutes on 2 cores);
#: a developer's `make test` a smaller one. COOPSIM_FUZZ_CASES overrides both.
SLICE = int(os.environ.get("COOPSIM_FUZZ_CASES") or (20_000 if os.environ.get("CI") else 3000))


def test_fuzz_slice_finds_no_crash_hang_or_memory_error(tmp_path):
    r, s, out = run_fuzz(tmp_path, "--cases", str(SLICE), "--seed", "12",
                         "--plan-fraction", "0.03", "--workers", "2")
    o = s["outcomes"]
    found = "\n".join(Path(f"{p}.txt").read_text() for p in s["findings"])
    assert r.returncode == 0, r.stdout[-3000:] + found
    assert s["cases"] == SLICE
    assert o["crash"] == o["hang"] == o["memory"] == o["message"] == 0
    assert o["input_error"] > 0 and o["plan"] > 0 and s["planned"] > 0


def test_mesh_mutations_of_a_short_binary_stl_never_fail():
    # a binary STL with fewer bytes than one triangle: the "count +- 1" mutation gave
    # -1, which struct.pack refused (the 1216 run stopped at case 192,000)
    stl = (b"\0" * 80 + (1).to_bytes(4, "little") + b"\x01" * 20).decode("latin-1")
    for s in range(400):
        out = fuzz.mutate_mesh(stl, random.Random(s))
        assert isinstance(out, str)


def test_an_error_in_a_file_the_case_names_is_a_good_message():
    msg = "../../etc/passwd:1: a robot model file must be a mapping with name, units and joints"
    assert fuzz._good_message("task", msg, "robots:\n  - model: ../../etc/passwd\n")
    assert not fuzz._good_message("task", msg, "robots:\n  - model: rhino_xr3\n")
    assert not fuzz._good_message("task", "../../etc/passwd: no line", "../../etc/passwd")
    assert fuzz._good_message("task", "case.yaml:3: rate: must be > 0", "")


def test_the_time_limit_is_cpu_time_and_a_blocked_case_still_stops(tmp_path):
    # --timeout 0.2 (CPU s; wall 1.2 s): "nap" waits 0.5 s computing nothing (what a
    # loaded machine does to a slow case): not a hang; "sleep" blocks for an hour:
    # stopped by the wall limit
    corpus = tmp_path / "corpus"
    corpus.mkdir()
    for word in ("nap", "sleep"):
        lines = [f"k{i}: {i}" for i in range(40)]
        lines[17] = f"w: {word}"
        (corpus / f"{word}.yaml").write_text("\n".join(lines) + "\n")
    r, s, out = run_fuzz(tmp_path, "--target", "fuzz_targets:faulty", "--cases", "8",
                         "--corpus", str(corpus), "--only-corpus", "--timeout", "0.2",
                         "--workers", "2")
    o = s["outcomes"]
    assert sum(o.values()) == 8
    hangs = [p.read_text() for p in out.glob("hang-*.yaml")]
    assert o["hang"] > 0 and hangs and all("sleep" in h for h in hangs), hangs
    assert o["input_error"] > 0                    # the naps (and mutants without a word)


def test_an_infeasible_task_is_an_outcome_not_a_crash():
    """A valid task that no timing can make feasible raises a one-line InfeasibleError
    (the CLI's exit status 1): its own outcome; a reason over several lines is a bad
    message; any other exception stays a crash."""
    from coopsim.errors import InfeasibleError

    def raising(exc):
        def f(kind, text, plan, workdir):
            raise exc
        return f
    one = InfeasibleError("robot1 cannot follow the approach line: out of reach")
    assert fuzz.classify(raising(one), "task", "", True, ".") == ("infeasible", str(one))
    two = InfeasibleError("robot1 cannot follow\nthe approach line")
    assert fuzz.classify(raising(two), "task", "", True, ".")[0] == "message"
    assert fuzz.classify(raising(RuntimeError("x")), "task", "", True, ".")[0] == "crash"
    assert "infeasible" in fuzz.OUTCOMES
