"""The interference check of each phase while the plan is made (interference.stream):
the result is the one of the check after planning, bit for bit, and what was streamed
is used only where it is the plan's (a changed joint value, a different rest pose, an
error on the stream's thread: the check evaluates those samples itself)."""

import dataclasses
from pathlib import Path

import numpy as np
import pytest

import coopsim
from coopsim.interference import native, stream as stream_mod
from coopsim.interference.check import PlanFrames, check_interference
from coopsim.interference.stream import SampleStream
from coopsim.pipeline import plan_task
from coopsim.planning.planner import plan_phases

EXAMPLES = Path(coopsim.__file__).parent / "examples"
needs_kernel = pytest.mark.skipif(native._kernel() is None, reason="compiled kernels not built")


def _task(name="paper_example1.yaml", rate=200.0):
    return dataclasses.replace(coopsim.load_task(EXAMPLES / name), rate=rate)


@pytest.fixture(autouse=True)
def every_phase(monkeypatch):
    """Each phase handed to the stream's thread as it comes (the plans here are short)."""
    monkeypatch.setattr(stream_mod, "STREAM_MIN", 1)


@pytest.fixture
def takes(monkeypatch):
    """What each SampleStream.take returned: the samples streamed, or None."""
    seen = []
    real = SampleStream.take

    def spy(self, *a):
        got = real(self, *a)
        seen.append(None if got is None else got.m)
        return got
    monkeypatch.setattr(SampleStream, "take", spy)
    return seen


def _same(a, b):
    """Two interference results (and their plans' status bits) are the same."""
    for f in ("min_distance", "pair", "per_robot_min", "in_collision"):
        np.testing.assert_array_equal(getattr(a, f), getattr(b, f), err_msg=f)
    for x, y in zip(a.collision_links, b.collision_links):
        np.testing.assert_array_equal(x, y)
    if a.witness is None or b.witness is None:
        assert a.witness is None and b.witness is None
    else:
        np.testing.assert_array_equal(a.witness, b.witness)
    assert repr(a.categories) == repr(b.categories)
    assert repr(a.robot_min) == repr(b.robot_min)
    assert repr(a.first_collision) == repr(b.first_collision)
    assert repr(a.min_clearance) == repr(b.min_clearance)


def _streamed(task, monkeypatch=None, **kw):
    """The plan of ``task`` with a stream fed by the planner, and the stream."""
    st = SampleStream(task.workcell, kw.get("clearance", 0.0), kw.get("margin", 0.0),
                      witnesses=kw.get("witnesses", True))
    plan = plan_phases(task, on_samples=st.feed)
    st.drain()                      # every phase fed checked (whatever the timing)
    return plan, st


@needs_kernel
@pytest.mark.parametrize("name", ["paper_example1.yaml", "paper_example2.yaml",
                                  "two_ur5e_tray.yaml"])
@pytest.mark.parametrize("clearance", [0.0, 0.06])
def test_plan_task_on_two_threads_streams_and_gives_the_one_thread_result(
        name, clearance, takes, monkeypatch):
    # every phase fed is checked by the stream before the check takes over (drain), so
    # that the streamed path runs whatever the machine's timing
    real = SampleStream.take
    monkeypatch.setattr(SampleStream, "take", lambda self, *a: (self.drain(), real(self, *a))[1])
    real_prepare = SampleStream.prepare
    monkeypatch.setattr(SampleStream, "prepare",
                        lambda self, plan: (self.drain(), real_prepare(self, plan))[1])
    task = _task(name)
    monkeypatch.setenv("COOPSIM_THREADS", "1")
    a = plan_task(task, clearance=clearance)
    assert takes == []                                   # one thread: no stream
    monkeypatch.setenv("COOPSIM_THREADS", "2")
    b = plan_task(task, clearance=clearance)
    assert takes == [b.n_samples]                        # every sample streamed
    _same(a.interference, b.interference)
    for x, y in zip(a.robots, b.robots):
        np.testing.assert_array_equal(x.status, y.status)
    ra, rb = dict(a.report), dict(b.report)
    ra.pop("timings"), rb.pop("timings")
    assert repr(ra) == repr(rb)
    if clearance:                                        # the case of collisions too
        assert a.interference.first_collision is not None


@needs_kernel
def test_a_joint_value_changed_after_planning_is_not_taken_from_the_stream(takes):
    task = _task()
    plan, st = _streamed(task)
    k = plan.n_samples // 2
    plan.robots[0].q[k, 1] += 0.3                       # the plan is not what was fed
    got = check_interference(plan, early=st)
    assert takes == [None]
    _same(got, check_interference(plan))
    # what the stream found there is not the changed plan's: taking it would be wrong
    before = check_interference(plan_phases(task))
    assert got.per_robot_min[0, k] != before.per_robot_min[0, k]


@needs_kernel
def test_an_object_pose_or_grasp_flag_changed_is_not_taken(takes):
    task = _task()
    for change in ("X", "grasped"):
        plan, st = _streamed(task)
        k = plan.n_samples // 3
        if change == "X":
            plan.X_RP[k, 2, 3] += 0.01
        else:
            plan.robots[1].grasped[k] = not plan.robots[1].grasped[k]
        _same(check_interference(plan, early=st), check_interference(plan))
    assert takes == [None, None]


@needs_kernel
def test_a_rest_pose_guessed_wrong_is_not_taken(takes):
    # a phase fed that ends with the object moving: its last pose is taken as the
    # plan's last (where the object rests), which the plan's flags contradict
    task = _task()
    plan = plan_phases(task)
    moving = np.flatnonzero(np.any(np.abs(np.diff(plan.X_RP[:, :3, 3], axis=0)) > 0, axis=1))
    m = int(moving[len(moving) // 2])                   # mid-way through the carry
    st = SampleStream(task.workcell)
    st.feed(0, [r.q[:m] for r in plan.robots], plan.X_RP[:m],
            [r.grasped[:m] for r in plan.robots])
    st.drain()
    assert len(st.chunks) == 1                           # checked, then refused
    _same(check_interference(plan, early=st), check_interference(plan))
    assert takes == [None]


@needs_kernel
@pytest.mark.parametrize("frames", ["plan", "callable"])
def test_the_samples_not_fed_are_checked_after_planning(takes, frames, monkeypatch):
    # the first phases streamed, the rest checked by check_interference itself, with the
    # plan's own frames or another frame source
    task = _task()
    plan = plan_phases(task)
    spans = np.cumsum([0] + [int(np.count_nonzero(plan.phase == c)) for c in
                             dict.fromkeys(plan.phase.tolist())])
    m = int(spans[2])                                    # home and single operation
    st = SampleStream(task.workcell, 0.03)
    st.feed(0, [r.q[:m] for r in plan.robots], plan.X_RP[:m],
            [r.grasped[:m] for r in plan.robots])
    st.drain()
    if frames == "callable":
        pf = PlanFrames(list(plan.workcell.robots), [r.q for r in plan.robots])
        monkeypatch.setattr(plan, "joint_frames", lambda i, lo, hi: pf(i, lo, hi),
                            raising=False)
    seen = []
    got = check_interference(plan, clearance=0.03, early=st,
                             progress=lambda d, n: seen.append((d, n)))
    assert takes == [m] and 0 < m < plan.n_samples
    assert seen[0] == (m, plan.n_samples) and seen[-1] == (plan.n_samples,) * 2
    _same(got, check_interference(plan, clearance=0.03))


@needs_kernel
def test_other_settings_than_the_streams_are_not_taken(takes):
    task = _task()
    for kw in ({"clearance": 0.01}, {"self_collision": False}, {"witnesses": False}):
        plan, st = _streamed(task)
        _same(check_interference(plan, early=st, **kw), check_interference(plan, **kw))
    assert takes == [None, None, None]


def test_an_error_on_the_streams_thread_leaves_the_check_to_raise_it(takes, monkeypatch):
    def broken(*a, **k):
        raise ValueError("broken on purpose")
    monkeypatch.setattr(stream_mod, "evaluate_samples", broken)
    task = _task()
    plan, st = _streamed(task)
    _same(check_interference(plan, early=st), check_interference(plan))
    assert takes == [None]


def test_phases_fed_out_of_order_are_not_used(takes):
    task = _task()
    plan = plan_phases(task)
    st = SampleStream(task.workcell)
    st.feed(10, [r.q[10:20] for r in plan.robots], plan.X_RP[10:20],
            [r.grasped[10:20] for r in plan.robots])
    _same(check_interference(plan, early=st), check_interference(plan))
    assert takes == [None]


@pytest.mark.parametrize("case", ["mesh", "no kernels"])
def test_nothing_is_streamed_where_numpy_or_coal_does_a_group(case, takes, monkeypatch):
    # those distances hold the interpreter lock: the planner's thread would wait for them
    if case == "mesh":
        task = _task("mesh_fixture.yaml")
    else:
        monkeypatch.setenv("COOPSIM_NATIVE", "0")
        task = _task()
    plan, st = _streamed(task)
    assert check_interference(plan, early=st) is not None
    assert takes == [None]


def test_a_stream_closed_after_an_error_in_planning_ends_its_thread(monkeypatch):
    import threading

    def broken(*a, **k):
        raise RuntimeError("planner broken")
    task = _task()
    monkeypatch.setenv("COOPSIM_THREADS", "2")
    monkeypatch.setattr("coopsim.pipeline.plan_phases", broken)
    with pytest.raises(RuntimeError, match="planner broken"):
        plan_task(task)
    assert not [t for t in threading.enumerate() if t.name == "coopsim-interference"]


@needs_kernel
def test_phases_not_started_when_the_check_takes_over_are_checked_there(takes, monkeypatch):
    # the stream's thread held up on its first phase: the check does the others itself
    import threading
    gate, inside = threading.Event(), threading.Event()
    real = SampleStream._check

    def slow(self, job, *a):
        inside.set()
        gate.wait(30)
        return real(self, job, *a)
    monkeypatch.setattr(SampleStream, "_check", slow)
    task = _task()
    st = SampleStream(task.workcell)
    plan = plan_phases(task, on_samples=st.feed)
    assert inside.wait(30)                               # the first phase started
    assert len(st._jobs.queue) >= 3                      # the others queued, not started
    threading.Timer(0.2, gate.set).start()
    got = check_interference(plan, early=st)
    assert takes and takes[0] is not None and 0 < takes[0] < plan.n_samples
    _same(got, check_interference(plan))


@needs_kernel
def test_short_phases_go_to_the_thread_together_and_a_short_plan_starts_none(
        takes, monkeypatch):
    import threading
    task = _task()
    plan = plan_phases(task)
    N = plan.n_samples
    lengths = [int(np.count_nonzero(plan.phase == c)) for c in dict.fromkeys(plan.phase.tolist())]
    monkeypatch.setattr(stream_mod, "STREAM_MIN", N + 1)    # longer than the plan
    plan, st = _streamed(task)
    assert st._thread is None and st._jobs.empty()       # no thread, nothing checked
    _same(check_interference(plan, early=st), check_interference(plan))
    assert takes == [None]
    assert not [t for t in threading.enumerate() if t.name == "coopsim-interference"]
    # phases shorter than STREAM_MIN join the next ones: the jobs start where a run of
    # phases reaches it
    limit = lengths[0] + lengths[1] // 2 + 1          # more than the first phase
    monkeypatch.setattr(stream_mod, "STREAM_MIN", limit)
    plan, st = _streamed(task)
    got = check_interference(plan, early=st)
    starts = [c for c in np.cumsum([0] + lengths)]
    assert takes[-1] is not None and takes[-1] in starts and takes[-1] >= limit
    _same(got, check_interference(plan))


def test_rest_flags_of_a_phase_are_those_of_the_plan_with_its_ends_given():
    # the stream's rest flags (a phase against the plan's first pose and a last one,
    # given) are object_at_rest's for the same two poses: here the plan's own ends
    from coopsim.interference.check import object_at_rest
    plan = plan_phases(_task(rate=1000.0))
    X = np.ascontiguousarray(plan.X_RP)
    got = object_at_rest(X, X[0], X[-1])
    np.testing.assert_array_equal(got, object_at_rest(X))
    assert got.any() and not got.all()                    # at rest, then carried
    X2 = X.copy()
    X2[5000, 0, 3] += 2e-12                               # just beyond REST_TOL
    assert object_at_rest(X2)[5000] == object_at_rest(X2, X2[0], X2[-1])[5000]
    # a part of the plan against the plan's ends: the plan's flags there
    np.testing.assert_array_equal(object_at_rest(X[9000:21000], X[0], X[-1]),
                                  object_at_rest(X)[9000:21000])


@pytest.mark.parametrize("clearance", ["abc", -0.1, float("nan"), None])
def test_a_bad_clearance_is_the_checks_one_line_error_with_a_stream(clearance, monkeypatch):
    from coopsim.errors import InputError
    monkeypatch.setenv("COOPSIM_THREADS", "2")
    with pytest.raises(InputError, match="clearance"):
        plan_task(_task(), clearance=clearance)
    st = SampleStream(_task().workcell, clearance)
    assert st.bad


@pytest.mark.parametrize("a", [
    np.random.default_rng(7).normal(size=(1000, 5)),        # a phase's joint values
    np.random.default_rng(8).normal(size=(37, 4, 4))[:, :3],   # not contiguous
    np.arange(13, dtype=np.uint8),                          # a tail of 5 bytes
    np.array([True, False, True]),                          # grasp flags
    np.zeros(0),
])
def test_the_digest_compiled_equals_its_numpy_twin(a, monkeypatch):
    got = [stream_mod.digest([a]), stream_mod.digest([a, a[::-1]], seed=12345)]
    monkeypatch.setenv("COOPSIM_NATIVE", "0")
    assert native.digest_kernel() is None
    want = [stream_mod.digest([a]), stream_mod.digest([a, a[::-1]], seed=12345)]
    assert got == want
    assert want[0] == stream_mod.digest_numpy(a)


def test_the_digest_tells_changed_bytes_apart():
    """Every one-bit change of 16 values (random, and zeros) gives a digest of its own;
    two samples swapped, a byte more or less, another seed or another order of the
    arrays give other digests (here, for these inputs); equal bytes the same one."""
    rng = np.random.default_rng(9)
    for x in (rng.normal(size=16), np.zeros(16)):
        seen = {stream_mod.digest([x])}
        for k in range(8 * x.nbytes):
            b = x.copy().view(np.uint8)
            b[k // 8] ^= 1 << (k % 8)
            seen.add(stream_mod.digest([b]))
        assert len(seen) == 8 * x.nbytes + 1
    q = rng.normal(size=(500, 5))
    X = rng.normal(size=(500, 4, 4))
    base = stream_mod.digest([q, X])
    sw = q.copy()
    sw[[10, 11]] = sw[[11, 10]]                      # two samples swapped
    u = np.arange(16, dtype=np.uint8)
    seen = {base, stream_mod.digest([sw, X]), stream_mod.digest([X, q]),
            stream_mod.digest([q, X], seed=1),
            *(stream_mod.digest([u[:n]]) for n in (8, 9, 15, 16))}
    assert len(seen) == 8
    assert stream_mod.digest([q.copy(), X.copy()]) == base      # the bytes, not the object


@needs_kernel
def test_a_prepared_take_has_the_streams_thread_take_the_plans_digests(takes, monkeypatch):
    """check_interference calls prepare(): the stream's thread, after its last phase,
    takes the digests of the plan's samples it checked (the check's thread meanwhile
    does its own work); take() without prepare() takes them itself. The same result."""
    import threading
    seen = []
    real = stream_mod.digest

    def spy(arrays, seed=0):
        seen.append(threading.current_thread().name)
        return real(arrays, seed)
    task = _task()
    plan, st = _streamed(task)
    monkeypatch.setattr(stream_mod, "digest", spy)
    a = check_interference(plan, early=st)               # prepare, then take
    assert takes == [plan.n_samples]
    assert seen and set(seen) == {"coopsim-interference"}
    plan2, st2 = _streamed(task)
    seen.clear()
    from coopsim.interference.check import object_at_rest
    pre = st2.take(plan2, 0.0, True, True, object_at_rest(plan2.X_RP))   # no prepare
    assert pre is not None and pre.m == plan2.n_samples
    assert seen and set(seen) == {threading.current_thread().name}
    _same(a, check_interference(plan))
