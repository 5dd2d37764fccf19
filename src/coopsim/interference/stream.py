"""The interference check at the samples while the plan is still being made.

The check at the samples (:func:`~coopsim.interference.blocks.evaluate_samples`) needs,
sample by sample, only the robots' joint values, the object's pose and the grasp flags,
and those of a phase do not change once the planner has finished the phase. A
:class:`SampleStream` takes each finished phase (:meth:`SampleStream.feed`, the
planner's ``on_samples`` hook) and checks its samples on a thread of its own while the
planner works on the next phase: the second core, idle while the planner's Python
drives its kernels, does most of the check. :func:`~coopsim.interference.check.
check_interference` then takes what was found (:meth:`SampleStream.take`: the phase
being checked is finished, the phases not started yet are left to the check, whose
blocks run on every thread) and checks only the samples that are left, between the
samples and the result as always.

The result is the one of a check after planning, bit for bit: every sample is
evaluated by the same kernels on the same values (the blocks start elsewhere, which
changes which pairs the bounds skip, never a result, as with the blocks on several
threads), and what was streamed is used only when it is provably what the plan holds:

* the joint values, object poses and grasp flags fed are those of the plan (a 64-bit
  digest of each phase's bytes, :func:`digest`, taken when the phase is checked,
  against the plan's, on the stream's thread both: :meth:`SampleStream.prepare`);
* where the object rests (:func:`~coopsim.interference.check.object_at_rest`: its pose
  equal to the plan's first or last) depends on the plan's last pose, unknown while
  planning; each phase is checked against the last pose fed so far (after the
  cooperation phases, the pose where the object is put down) and the flags are
  compared with the plan's;
* the same workcell, clearance, margin, self-collision switch and witness switch.

The stream checks nothing unless the compiled kernel evaluates every group of pairs
(no cylinder or mesh object, compiled kernels on): the numpy and coal distances hold
the interpreter lock and would only slow the planner down; the check after planning
does those plans whole, as without a stream.

Anything else (a mismatch, an error on the stream's thread) makes :meth:`take` return
None, and the check evaluates every sample itself (an error is then raised there,
with its message, as without the stream).
"""

from __future__ import annotations

import math
import queue
import threading
from typing import NamedTuple

import numpy as np

from coopsim import _native
from coopsim.interference import native
from coopsim.interference.blocks import CategoryMinima, evaluate_samples, native_plan
from coopsim.interference.check import PlanFrames, object_at_rest
from coopsim.interference.pairs import pair_table
from coopsim.spatial import signals_to_main_thread

__all__ = ["SampleStream", "StreamedSamples"]

#: Samples per block at most on the stream's thread: fewer, longer compiled calls than
#: the check's own blocks, so that the thread seldom asks for the interpreter lock
#: while the planner holds it (each hand-over delays the planner's thread).
STREAM_BLOCK = 1 << 15

#: Samples handed to the stream's thread at once at least: shorter phases wait for the
#: next ones (a plan shorter than this is checked after planning, as without a stream,
#: and no thread is started: there the thread's hand-overs would cost more than the
#: samples it could check).
STREAM_MIN = 2048


_K_PLACE = np.uint64(0x9E3779B97F4A7C15)


def _mix64(z: np.ndarray) -> np.ndarray:
    """splitmix64's finaliser on uint64 words (wrapping arithmetic)."""
    z = z ^ (z >> np.uint64(30))
    z = z * np.uint64(0xBF58476D1CE4E5B9)
    z = z ^ (z >> np.uint64(27))
    z = z * np.uint64(0x94D049BB133111EB)
    return z ^ (z >> np.uint64(31))


def _step64(x: np.ndarray) -> np.ndarray:
    """One word's term of the digest: shifts and an odd multiplier (one-to-one)."""
    x = (x ^ (x >> np.uint64(32))) * np.uint64(0xFF51AFD7ED558CCD)
    return x ^ (x >> np.uint64(29))


def digest_numpy(a, seed: int = 0) -> int:
    """The 64-bit digest of the bytes of array ``a`` (C order), keyed by ``seed``: the
    readable twin of ``_native/digest.c`` (whose notes say what it is), the same value.
    A check that two arrays hold the same bytes, not a cryptographic hash."""
    b = np.frombuffer(np.ascontiguousarray(a).tobytes(), dtype=np.uint8)
    n = len(b)
    m = -(-n // 8)
    padded = np.zeros(8 * m, dtype=np.uint8)
    padded[:n] = b
    w = padded.view(np.dtype("=u8"))                 # native words, as the C reads them
    place = np.arange(1, m + 1, dtype=np.uint64) * _K_PLACE + np.uint64(seed)
    total = np.sum(_step64(w ^ place), dtype=np.uint64)     # modulo 2^64
    return int(_mix64(np.array([total ^ np.uint64(n)], dtype=np.uint64))[0])


def digest(arrays, seed: int = 0) -> int:
    """The digest of the bytes of ``arrays`` one after the other (each keyed by the
    previous one's): the compiled kernel where it is built, else :func:`digest_numpy`,
    the same value. (It replaces zlib's CRC-32 here: twice its speed, and the stream's
    take-over waits for it.)"""
    fn = native.digest_kernel()
    h = int(seed)
    for a in arrays:
        a = np.ascontiguousarray(a)
        h = digest_numpy(a, h) if fn is None else int(fn(a.nbytes, _native.ptr(a), h))
    return h


def _one_job(phases):
    """Consecutive phases fed, as one job: per robot its joint values, the poses, per
    robot its grasp flags, one after the other (the one phase's arrays themselves)."""
    if len(phases) == 1:
        return phases[0]
    lo, k = phases[0][0], len(phases[0][1])
    return (lo, [np.concatenate([j[1][i] for j in phases]) for i in range(k)],
            np.concatenate([j[2] for j in phases]),
            [np.concatenate([j[3][i] for j in phases]) for i in range(k)])


class _Chunk(NamedTuple):
    """One job checked on the stream's thread: samples ``lo:lo + m``, the digest of its
    inputs, its rest flags, and what :func:`~coopsim.interference.blocks.
    evaluate_samples` found there."""

    lo: int
    m: int
    digest: int
    rest: np.ndarray
    min_distance: np.ndarray
    pair: np.ndarray
    per_robot_min: np.ndarray
    collision_links: list
    best_col: np.ndarray
    witness: np.ndarray | None
    witnessed: np.ndarray
    cat: CategoryMinima


#: The per-sample fields of a chunk, in the order of check_interference's arrays.
_FIELDS = ("min_distance", "pair", "per_robot_min", "collision_links", "best_col",
           "witness", "witnessed")


class _Verify:
    """The digests of the plan's samples the stream checked, taken on its thread after
    its last phase (:meth:`SampleStream.prepare`): per chunk ``(lo, m)`` its digest."""

    def __init__(self, plan):
        self.plan = plan
        self.digests = None
        self.error = None


def _plan_parts(plan, lo, hi) -> list:
    """The plan's arrays a chunk's digest covers, samples ``lo:hi``."""
    return ([np.asarray(tr.q, dtype=float)[lo:hi] for tr in plan.robots]
            + [np.asarray(plan.X_RP, dtype=float)[lo:hi]]
            + [np.asarray(tr.grasped, dtype=bool)[lo:hi] for tr in plan.robots])


class StreamedSamples:
    """What :meth:`SampleStream.take` hands the check: samples ``0:m`` of the plan, as
    the arrays of each job (joined once, with the check's own samples after them:
    :meth:`append`, :meth:`joined`), the tables and the category minima."""

    def __init__(self, tab, chunks, cat):
        self.tab, self.cat = tab, cat
        self.m = sum(c.m for c in chunks)
        self.has_witness = chunks[0].witness is not None
        self._parts = [[getattr(c, f) for c in chunks] for f in _FIELDS]

    def append(self, *arrays) -> None:
        """The next samples' arrays, in the order of :data:`_FIELDS`."""
        for part, a in zip(self._parts, arrays):
            part.append(a)

    def joined(self) -> tuple:
        """Every field over all the samples given (per robot for the link flags)."""
        out = []
        for f, part in zip(_FIELDS, self._parts):
            if f == "witness" and not self.has_witness:
                out.append(None)
            elif f == "collision_links":
                out.append([np.concatenate(x) for x in zip(*part)])
            else:
                out.append(np.concatenate(part, axis=1 if f == "per_robot_min" else 0))
        self._parts = []
        return tuple(out)


class SampleStream:
    """Checks the plan's samples phase by phase on a thread of its own (module notes).

    ``clearance + margin`` is the collision threshold, ``self_collision`` and
    ``witnesses`` as in :func:`~coopsim.interference.check.check_interference`. Feed
    the phases in order with :meth:`feed`; :meth:`take` ends the thread and gives what
    was found; :meth:`close` ends it without (after an error in planning).
    """

    def __init__(self, workcell, clearance: float = 0.0, margin: float = 0.0,
                 self_collision: bool = True, witnesses: bool = True):
        self.workcell = workcell
        try:        # a bad value: nothing streamed (the check refuses it, with its message)
            c, g = float(clearance), float(margin)
            self.thr = c + g
            ok = min(c, g) >= 0 and np.isfinite(self.thr)
        except (TypeError, ValueError):
            self.thr, ok = math.nan, False
        self.self_collision = bool(self_collision)
        self.witnesses = bool(witnesses)
        self.fed = 0                       # samples fed so far
        self.bad = not ok
        self.error = None
        self.chunks = []                   # per job checked: a _Chunk
        self.tab = None
        self._X0 = None
        self._stop = False                 # take(): no more phases to start
        self._jobs: queue.Queue = queue.Queue()
        self._pending = []                 # phases fed, not handed to the thread yet
        self._thread = None                # started with the first job
        self._verified = None              # a _Verify the thread did (prepare)
        self._prepared = None              # the plan prepare() queued one for

    # ---- the planner's side --------------------------------------------------------
    def feed(self, lo: int, qs, X, grasped) -> None:
        """Phase samples ``lo:lo + len(X)``: per robot its joint values ``(m, n)``, the
        object poses ``(m, 4, 4)`` and per robot its grasp flags ``(m,)``."""
        m = len(X)
        if self.bad or lo != self.fed or any(len(q) != m for q in qs) \
                or any(len(g) != m for g in grasped):
            self.bad = True
            return
        self.fed += m
        if not m:
            return
        self._pending.append((lo, list(qs), X, list(grasped)))
        if self.fed - self._pending[0][0] < STREAM_MIN:
            return                         # with the next phases (or left to the check)
        job, self._pending = _one_job(self._pending), []
        if self._thread is None:
            self._thread = threading.Thread(target=self._run, name="coopsim-interference",
                                            daemon=True)
            self._thread.start()
        self._jobs.put(job)

    def close(self) -> None:
        """End the thread (what it found is dropped)."""
        self.bad = True
        self._finish()

    def _finish(self) -> None:
        if self._thread is not None and self._thread.is_alive():
            self._jobs.put(None)
            self._thread.join()

    # ---- the stream's thread -------------------------------------------------------
    def _run(self) -> None:
        signals_to_main_thread()
        while True:
            job = self._jobs.get()
            try:
                if job is None:
                    return
                if isinstance(job, _Verify):
                    try:
                        job.digests = {(c.lo, c.m): digest(_plan_parts(job.plan, c.lo,
                                                                       c.lo + c.m))
                                       for c in self.chunks}
                    except BaseException as exc:     # take() takes them itself then
                        job.error = exc
                    self._verified = job
                    continue
                if self.bad or self.error is not None or self._stop:
                    continue
                try:
                    self._check(job)
                except BaseException as exc:    # the check after planning raises it again
                    self.error = exc
            finally:
                self._jobs.task_done()

    def drain(self) -> None:
        """Wait until every phase handed to the thread so far is checked (for tests and
        measurements that need the stream's results whatever the machine's timing;
        :meth:`take` does not wait for phases the thread has not started)."""
        if self._thread is not None:
            self._jobs.join()

    def _check(self, job) -> None:
        lo, qs, X, grasped = job
        wc = self.workcell
        if self.tab is None:
            tab = pair_table(wc, self.self_collision)
            # only where the compiled kernel does every group: the numpy and coal
            # distances (cylinders, meshes, COOPSIM_NATIVE=0) hold the interpreter lock,
            # and here they would hold up the planner's thread (they run after it)
            nat = native_plan(tab)
            if nat is None or not {id(g) for g in tab.groups} <= {id(g) for g in nat.groups}:
                self.bad = True
                return
            self.tab = tab
        tab = self.tab
        qs = [np.ascontiguousarray(q, dtype=float) for q in qs]
        X = np.ascontiguousarray(X, dtype=float)
        grasped = [np.ascontiguousarray(g, dtype=bool) for g in grasped]
        dig = digest(qs + [X] + grasped)
        if self._X0 is None:
            self._X0 = X[0].copy()
        # at rest against the plan's first pose and the last pose fed so far (checked
        # against the plan's own flags in take)
        m = len(X)
        rest = object_at_rest(X, self._X0, X[-1])
        cat = CategoryMinima(tab.P)
        best_col = np.full(m, tab.P, dtype=int)
        witness = np.full((m, 2, 3), np.nan) if self.witnesses else None
        witnessed = np.zeros(m, dtype=bool)
        out = evaluate_samples(tab, PlanFrames(list(wc.robots), qs), X, grasped, rest,
                               self.thr, cat, best_col, witness=witness, witnessed=witnessed,
                               offset=lo, threaded=False, block=STREAM_BLOCK)
        self.chunks.append(_Chunk(lo, m, dig, rest, *out, best_col, witness, witnessed, cat))

    # ---- the check's side ----------------------------------------------------------
    def prepare(self, plan) -> None:
        """The check of ``plan`` is about to take over (:meth:`take` follows): the phases
        not started are left to it, and the thread, once the phase it checks is done,
        takes the digests of the plan's samples it checked, while the check's thread
        does other work (its rest flags, the motion bounds between the samples) instead
        of waiting for it and then taking them itself."""
        self._stop = True
        if self._thread is not None and self._thread.is_alive() and not self.bad:
            self._prepared = plan
            self._jobs.put(_Verify(plan))

    def take(self, plan, thr: float, self_collision: bool, witnesses: bool, rest):
        """The samples checked, as a :class:`StreamedSamples` of the first ``m`` samples
        of ``plan``, or None when none can be used (module notes): ``thr`` the check's
        threshold, ``rest`` the plan's flags of :func:`~coopsim.interference.check.
        object_at_rest`. Ends the thread: the phase it checks now is finished, those not
        started are left to the check (its blocks on every thread, instead of this one
        thread's); the phases checked are compared with the plan meanwhile."""
        self._stop = True                  # the thread skips the phases not started
        same = plan.workcell is self.workcell and thr == self.thr \
            and bool(self_collision) == self.self_collision \
            and bool(witnesses) == self.witnesses
        N = len(plan.t)
        known = {}                         # the digests the thread took (prepare)
        if self._prepared is plan:
            self._finish()                 # (it takes them after its phase)
            v = self._verified
            if v is not None and v.plan is plan and v.digests is not None:
                known = v.digests
        done = 0                           # chunks compared with the plan so far
        while True:
            chunks = list(self.chunks)     # (the thread appends to it)
            for c in chunks[done:]:
                lo, hi = c.lo, c.lo + c.m
                if not same or lo != sum(d.m for d in chunks[:done]) or hi > N:
                    same = False
                    break
                d = known.get((lo, c.m))
                if d is None:
                    d = digest(_plan_parts(plan, lo, hi))
                same = d == c.digest and np.array_equal(c.rest, rest[lo:hi])
                if not same:
                    break
                done += 1
            if self._thread is None or not self._thread.is_alive() or not same:
                break
            self._finish()                 # then the chunk it was checking, if any
        self._finish()
        if not same or self.bad or self.error is not None or not self.chunks \
                or self.tab is None or done != len(self.chunks):
            return None
        cat = CategoryMinima(self.tab.P)
        for c in self.chunks:
            cat.fold(c.cat)
        chunks, self.chunks = self.chunks, []
        return StreamedSamples(self.tab, chunks, cat)
