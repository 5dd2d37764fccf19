"""Exports of a plan: ``trajectory.csv``, ``plan.json``, ``joints.npz``.

Lengths are written in the task file's declared length unit, joint values in radians
(revolute) or that length unit (prismatic), everywhere in ``trajectory.csv`` and
``plan.json`` except ``plan.json``'s ``report`` block, torques and the joints' rate and
torque limits (``qd_max``, ``qdd_max``, ``tau_max``), which are SI (m, rad, s, kg, N,
N m); ``plan.json`` states this in its ``units``. (Versions 1 and 2 of ``plan.json``
gave a prismatic joint's ``qd_max`` / ``qdd_max`` in the file's length unit; they are
still read so.) ``joints.npz`` is SI
throughout and says so in its ``units`` entry.
Every file is written completely or not at all: to a temporary file in the same
folder, then renamed over the target (:func:`atomic_write`); a set of files is first
written to temporaries and renamed together (:class:`AtomicFileSet`).
"""

from __future__ import annotations

import errno
import io
import json
import os
import re
import tempfile
from pathlib import Path

import numpy as np

from coopsim.errors import InputError
from coopsim.planning.plan import PHASE_CODE, PHASES, Plan
from coopsim.status import Status
from coopsim.spatial import quaternions_from_matrices

from coopsim.fileio.planjson import FORMAT, FORMAT_VERSION  # noqa: E402,F401 (re-exported)
#: First version whose joint rate limits are SI.
SI_LIMITS_VERSION = 3
#: The ``units.joint_limits`` entry of plan.json (version 3).
LIMIT_UNITS = ("SI: qd_max rad/s (revolute) or m/s (prismatic), qdd_max rad/s^2 or m/s^2, "
               "tau_max N m or N; q_min, q_max as q")
#: Units of ``plan.json``'s ``report`` block (:func:`coopsim.planning.report.build_report`).
REPORT_UNITS = "SI: m, rad, s, kg, N, N m"
#: Units of the joint torques ``tau`` (plan.json and joints.npz).
TAU_UNITS = "N m (revolute) or N (prismatic)"
#: The ``units`` entry of ``joints.npz``.
NPZ_UNITS = ("SI: m, rad, s, kg, N, N m; joint values in rad (revolute) or m (prismatic), "
             "tau in N m (revolute) or N (prismatic)")


#: Temporaries of a file being written: ``.<name>.<pid>.<random>.tmp<suffix>`` in the
#: target's folder; the pid tells a dead writer's leftovers from a running one's.
_TEMP = re.compile(r"^\.(?P<name>.+)\.(?P<pid>\d+)\.[A-Za-z0-9_]{6,}\.(tmp|bak)(\.[^.]*)?$")
_cleaned: set[str] = set()


def temp_prefix(target: Path) -> str:
    """The name prefix of ``target``'s temporaries (see :data:`_TEMP`)."""
    return f".{target.name}.{os.getpid()}."


def _alive(pid: int) -> bool:
    if pid == os.getpid():
        return True
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except (PermissionError, OverflowError, OSError):
        return True     # someone else's process (or a pid we cannot test): leave it
    return True


def clean_stale_temporaries(folder) -> list[Path]:
    """Remove coopsim's temporaries in ``folder`` left by a writer that no longer runs
    (killed while writing: SIGKILL, a power cut); return what was removed. Files of
    running writers and every other file are left alone."""
    removed = []
    try:
        entries = list(os.scandir(folder))
    except OSError:
        return removed
    for e in entries:
        m = _TEMP.match(e.name)
        if m is None or _alive(int(m.group("pid"))):
            continue
        try:
            if e.is_file(follow_symlinks=False):
                os.unlink(e.path)
                removed.append(Path(e.path))
        except OSError:
            pass
    return removed


def _renamed(exc: OSError, target) -> OSError:
    """``exc`` naming ``target`` (not a temporary, which means nothing to the user)."""
    new = OSError(exc.errno, exc.strerror or str(exc), str(target))
    return new


class AtomicFileSet:
    """Collect files as temporaries in their target folders; rename all on commit.

    All or nothing: a target that cannot be replaced (a directory in its place) is found
    before any file is renamed, and a rename that fails half-way restores the files
    already replaced. Temporaries are removed on failure, and those of earlier writers
    that were killed are removed when a folder is first written (they carry the
    writer's pid)."""

    def __init__(self):
        self._pending: list[tuple[str, Path]] = []

    def path_for(self, target) -> str:
        """A new temporary file next to ``target``, renamed over it on :meth:`commit`.

        Raises
        ------
        OSError
            If the folder cannot be created or written; its ``filename`` is ``target``
            (not the temporary's name, which means nothing to the user).
        """
        target = Path(target)
        try:
            target.parent.mkdir(parents=True, exist_ok=True)
            folder = str(target.parent.resolve())
            if folder not in _cleaned:
                clean_stale_temporaries(folder)
                _cleaned.add(folder)
            # the temporary keeps the target's suffix: writers that pick the format from
            # the name (matplotlib's savefig) must see ".png", not ".tmp"
            fd, tmp = tempfile.mkstemp(prefix=temp_prefix(target),
                                       suffix=f".tmp{target.suffix}", dir=target.parent)
        except OSError as exc:
            raise _renamed(exc, target) from None
        os.close(fd)
        # mkstemp makes the file private (0600); give it the mode a plain open() would
        mask = os.umask(0o022)
        os.umask(mask)
        os.chmod(tmp, 0o666 & ~mask)
        self._pending.append((tmp, target))
        return tmp

    def write_bytes(self, target, data: bytes) -> None:
        tmp = self.path_for(target)
        try:
            with open(tmp, "wb") as fh:
                fh.write(data)
        except OSError as exc:      # e.g. a full disk: name the file being written
            raise _renamed(exc, target) from None

    def write_text(self, target, text: str) -> None:
        self.write_bytes(target, text.encode("utf-8"))

    def write_with(self, target, writer) -> None:
        """``writer(temporary path)`` writes the file; its OSError names ``target``."""
        tmp = self.path_for(target)
        try:
            writer(tmp)
        except OSError as exc:
            raise _renamed(exc, target) from None

    def _check_targets(self) -> None:
        """What would make a rename fail, checked before any file is replaced."""
        for tmp, target in self._pending:
            if target.is_dir() and not target.is_symlink():
                raise IsADirectoryError(errno.EISDIR, "a directory is in the way of this "
                                        "output file (nothing was written)", str(target))
            if not os.path.lexists(tmp):
                raise FileNotFoundError(errno.ENOENT, "its writer removed the temporary "
                                        "file (nothing was written)", str(target))

    def commit(self) -> list[Path]:
        try:
            self._check_targets()
            mask = os.umask(0o022)
            os.umask(mask)
            for tmp, target in self._pending:
                # a writer may have replaced our temporary by one of its own (mode 0600)
                try:
                    os.chmod(tmp, 0o666 & ~mask)
                except OSError as exc:
                    raise _renamed(exc, target) from None
            done = self._replace_all()
        except BaseException:
            self.abort()
            raise
        self._pending = []
        return done

    def _replace_all(self) -> list[Path]:
        """Rename every temporary over its target; if one fails, put back the files
        already replaced (from hard-link backups) and raise naming the target."""
        replaced: list[tuple[Path, str | None]] = []
        try:
            for tmp, target in self._pending:
                backup = None
                if os.path.lexists(target):
                    backup = f"{tmp[:-len('.tmp' + target.suffix)]}.bak"
                    try:
                        os.link(target, backup, follow_symlinks=False)
                    except OSError:      # no hard links here: no way back for this one
                        backup = None
                try:
                    os.replace(tmp, target)
                except OSError as exc:
                    if backup is not None:
                        os.unlink(backup)
                    raise _renamed(exc, target) from None
                replaced.append((target, backup))
        except BaseException:
            for target, backup in reversed(replaced):
                try:
                    if backup is not None:
                        os.replace(backup, target)
                    else:
                        os.unlink(target)
                except OSError:
                    pass
            raise
        for _, backup in replaced:
            if backup is not None:
                try:
                    os.unlink(backup)
                except OSError:
                    pass
        return [t for t, _ in replaced]

    def abort(self) -> None:
        for tmp, _ in self._pending:
            try:
                os.unlink(tmp)
            except OSError:
                pass
        self._pending = []

    def __enter__(self):
        return self

    def __exit__(self, exc_type, exc, tb):
        if exc_type is None:
            self.commit()
        else:
            self.abort()
        return False



def _mesh_dict(mesh, L) -> dict:
    """A mesh in plan.json: vertices in the file's length unit, faces, its source file."""
    return {"vertices": (np.asarray(mesh.vertices) / L).tolist(),
            "faces": np.asarray(mesh.faces).tolist(), "source": mesh.source}


def _small_array(a, dtype, compact):
    """A fixed array of plan.json: base64 (version 2) or a list (version 1)."""
    from coopsim.fileio.planjson import encode_array
    if compact:
        return encode_array(a, dtype)
    a = np.asarray(a)
    return a.astype(int).tolist() if dtype == "<i4" else a.astype(float).tolist()


def _visual_from(items, L):
    """A plan.json's visual meshes: ``[(frame, vertices (m), faces)]``."""
    from coopsim.fileio.planjson import decode_array
    return tuple((int(v["frame"]), decode_array(v["vertices"], float) * L,
                  decode_array(v["faces"], np.int64)) for v in items)


def _mesh_from(d, L):
    if d is None:
        return None
    from coopsim.planning.workcell import MeshShape
    return MeshShape(np.array(d["vertices"], dtype=float) * L,
                     np.array(d["faces"], dtype=np.int64), d.get("source", ""))

def atomic_write(target, data: bytes | str) -> Path:
    """Write one file completely or not at all."""
    with AtomicFileSet() as fs:
        if isinstance(data, str):
            fs.write_text(target, data)
        else:
            fs.write_bytes(target, data)
    return Path(target)


def trajectory_columns(plan: Plan) -> list[str]:
    cols = ["t", "phase", "object.x", "object.y", "object.z", "object.qx", "object.qy",
            "object.qz", "object.qw"]
    for r in plan.robots:
        cols += [f"{r.name}.q{k + 1}" for k in range(r.q.shape[1])] + [f"{r.name}.status"]
    return cols


def write_trajectory_csv_to(plan: Plan, fh) -> None:
    """``trajectory.csv`` to the text stream ``fh``, one row per sample, written in blocks
    of rows (:func:`coopsim.fileio.csvblock.write_blocks`: bounded memory).

    Columns (:func:`trajectory_columns`): time (s, ``%.6f``), phase name, object position
    (file length unit) and quaternion xyzw (``%.10g``), the joints of every robot (rad or
    the file's length unit, ``%.12g``) and its status bits (integer).
    """
    from coopsim.fileio.csvblock import write_blocks

    L = plan.workcell.units.length_factor
    fmt = ["%.6f", "%s"] + ["%.10g"] * 7
    factors = []
    for r, rp in zip(plan.robots, plan.workcell.robots):
        factors.append(_joint_factor(rp.model, L))
        fmt += ["%.12g"] * r.q.shape[1] + ["%d"]

    last = []      # the previous block's last quaternion: no sign flip between blocks

    def block(sl):
        quat = quaternions_from_matrices(plan.X_RP[sl, :3, :3])
        if last and len(quat) and float(np.dot(quat[0], last[0])) < 0:
            quat = -quat
        last[:] = [quat[-1]] if len(quat) else last
        cols = [np.asarray(plan.t[sl], dtype=float)[:, None], plan.X_RP[sl, :3, 3] / L, quat]
        for r, pf in zip(plan.robots, factors):
            cols += [r.q[sl] * pf, r.status[sl, None].astype(float)]
        return np.concatenate(cols, axis=1)

    write_blocks(fh, trajectory_columns(plan), plan.n_samples, block, fmt,
                 text_columns={1: (PHASES, lambda sl: np.asarray(plan.phase[sl]))})


def trajectory_csv(plan: Plan) -> str:
    """``trajectory.csv`` text (see :func:`write_trajectory_csv_to`)."""
    buf = io.StringIO()
    write_trajectory_csv_to(plan, buf)
    return buf.getvalue()


_PACKAGE_DIR = Path(__file__).resolve().parent.parent


def public_source(source) -> str:
    """A file name for an output, without this machine's folders: a shipped file as
    ``coopsim/<path in the package>`` (e.g. ``coopsim/robots/models/rhino_xr3.yaml``),
    any other file by its name only."""
    if not source:
        return ""
    p = Path(str(source))
    try:
        return "coopsim/" + p.resolve().relative_to(_PACKAGE_DIR).as_posix()
    except (ValueError, OSError):
        return p.name


def _joint_factor(model, L) -> np.ndarray:
    """(n,) factor from SI joint values to the file's: 1 (rad) or 1 / L (prismatic)."""
    return np.where(model.is_revolute, 1.0, 1.0 / L)


def _mat(X, L):
    X = np.array(X, dtype=float)
    X[..., :3, 3] /= L
    return X


def _limit_column(joints, key) -> np.ndarray:
    """A limit of every joint from plan.json (null or absent: none)."""
    return np.array([np.inf if j.get(key) is None else j[key] for j in joints], dtype=float)


def _limit_or_none(v):
    """A joint limit as JSON: a float, or None where there is no limit (inf)."""
    return float(v) if np.isfinite(v) else None


def plan_to_dict(plan: Plan, compact: bool = False, version: int | None = None) -> dict:
    """Everything of the plan as JSON-able data (lengths in the file's unit, angles rad,
    joint rate and torque limits SI).

    ``compact``: the per-sample arrays as :class:`coopsim.fileio.planjson.Deferred`
    (written base64-encoded by :func:`write_plan_json`, version 2 and later) instead of
    lists (version 1). ``version``: the format version written (default: 1 for lists,
    :data:`FORMAT_VERSION` when compact); before :data:`SI_LIMITS_VERSION` a prismatic
    joint's ``qd_max`` / ``qdd_max`` are in the file's length unit, as those versions
    wrote them."""
    if version is None:
        version = FORMAT_VERSION if compact else 1
    if (version == 1) == compact or version not in (1, 2, FORMAT_VERSION):
        raise ValueError(f"cannot write plan.json version {version} with compact={compact}")
    from coopsim.fileio.planjson import Deferred

    def arr(a, dtype):
        if compact:
            return Deferred(a, dtype)
        a = np.asarray(a)
        return a.astype(bool).tolist() if dtype == "|b1" else (
            a.astype(int).tolist() if dtype in ("<u2", "<i4") else a.tolist())

    def rows(fn, shape, dtype):
        """An array given by its rows ``fn(lo, hi)``: computed block by block as it is
        written (compact), so no whole-plan copy of it is made."""
        return Deferred(fn, dtype, shape) if compact else arr(fn(0, shape[0]), dtype)

    wc = plan.workcell
    u = wc.units
    L = u.length_factor
    robots_wc = []
    from coopsim.fileio.urdf_geometry import robot_meshes
    mesh_keys, mesh_sets = robot_meshes([rp.model for rp in wc.robots])
    first_of = {}
    for i_rp, rp in enumerate(wc.robots):
        m = rp.model
        pf = _joint_factor(m, L)    # SI joint value -> file unit
        lf = 1.0 if version >= SI_LIMITS_VERSION else pf    # rate limits: SI (version 3)
        robots_wc.append({
            "name": rp.name, "model": m.name, "model_source": public_source(m.source),
            "color": rp.color,
            "X_RB": _mat(rp.X_RB, L).tolist(), "X_PT": _mat(rp.X_PT, L).tolist(),
            "q_home": (rp.q_home * pf).tolist(), "q_start": (rp.q_start * pf).tolist(),
            "joints": [{"name": nm, "type": tp, "a": a / L, "alpha": al, "d": d / L,
                        "theta": th, "q_min": lo, "q_max": hi,
                        "qd_max": _limit_or_none(v), "qdd_max": _limit_or_none(acc),
                        "tau_max": _limit_or_none(tq), "link_radius": r / L}
                       for nm, tp, a, al, d, th, lo, hi, v, acc, tq, r in zip(
                           m.joint_names, m.joint_types, m.a, m.alpha, m.d, m.theta,
                           m.q_min * pf, m.q_max * pf, m.qd_max * lf, m.qdd_max * lf,
                           m.tau_max, m.link_radius)],
            "convention": m.convention, "X_base": _mat(m.X_base, L).tolist(),
            "X_tool": _mat(m.X_tool, L).tolist(),
            "tool_length": m.tool_length / L, "tool_radius": m.tool_radius / L,
        })
        if m.is_chain:     # a general chain (URDF): the joint placements, lengths in L
            robots_wc[-1]["joint_T"] = [_mat(T, L).tolist() for T in m.joint_T]
        if mesh_keys[i_rp] >= 0 and mesh_keys[i_rp] in first_of:   # the same URDF chain
            robots_wc[-1]["visual_meshes_of"] = first_of[mesh_keys[i_rp]]
        elif mesh_keys[i_rp] >= 0:   # visual meshes (URDF), as the viewer draws them
            first_of[mesh_keys[i_rp]] = i_rp
            robots_wc[-1]["visual_meshes"] = [
                {"frame": int(k), "vertices": _small_array(V / L, "<f4", compact),
                 "faces": _small_array(Fc, "<i4", compact)}
                for k, V, Fc in mesh_sets[mesh_keys[i_rp]]]
    o = wc.object
    obj = {"name": o.name, "shape": o.shape, "size": (o.size / L).tolist(), "mass": o.mass,
           "com": (o.com / L).tolist(), "inertia": o.inertia.tolist(),
           "X_RP0": _mat(o.X_RP0, L).tolist()}
    if getattr(o, "mesh", None) is not None:
        obj["mesh"] = _mesh_dict(o.mesh, L)
    rate = "<f4" if compact else "<f8"
    d = {
        "format": FORMAT, "version": version, "task": plan.task_name,
        "units": {"length": u.length, "angle": "rad", "time": "s", "mass": "kg",
                  "inertia": "kg m^2", "declared": u.as_dict(),
                  "joint": f"rad (revolute) or {u.length} (prismatic)",
                  "tau": TAU_UNITS, "report": REPORT_UNITS,
                  **({"joint_limits": LIMIT_UNITS} if version >= SI_LIMITS_VERSION else {}),
                  "note": (f"lengths in {u.length}, joint values (q, qd, qdd, q_min, q_max, "
                           f"home, start) in rad or {u.length}, angles in rad; except "
                           "'report', 'tau' and the joint limits qd_max, qdd_max, tau_max, "
                           "which are SI" if version >= SI_LIMITS_VERSION else
                           f"lengths in {u.length}, joint values (q, qd, qdd, limits, home, "
                           f"start) in rad or {u.length}, angles in rad; except 'report' "
                           "and 'tau', which are SI")},
        "workcell": {"name": wc.name, "source": public_source(wc.source), "robots": robots_wc,
                     "object": obj,
                     "floor_z": None if wc.floor_z is None else wc.floor_z / L,
                     "gravity": (wc.gravity / L).tolist(),
                     "obstacles": [dict({"name": ob.name, "X_RO": _mat(ob.X_RO, L).tolist(),
                                         "half_extents": (ob.half_extents / L).tolist()},
                                        **({} if getattr(ob, "mesh", None) is None
                                           else {"mesh": _mesh_dict(ob.mesh, L)}))
                                   for ob in wc.obstacles]},
        "phases": list(PHASES),
        "status_bits": {s.name: int(s) for s in Status},
        "t": arr(plan.t, "<f8"),
        "phase": [PHASES[c] for c in plan.phase],
        "object": {"position": rows(lambda lo, hi: plan.X_RP[lo:hi, :3, 3] / L,
                                    (plan.n_samples, 3), "<f8"),
                   "quaternion_xyzw": rows(_quaternion_rows(plan.X_RP),
                                           (plan.n_samples, 4), "<f8")},
        "robots": [],
        "report": plan.report,
    }
    if compact:
        from coopsim.fileio.planjson import PRECISION
        d["arrays"] = {"encoding": "base64 of the array's bytes, C order, little-endian",
                       "dtypes": dict(PRECISION),
                       "note": "t, q, object poses exact (float64); qd, qdd, tau and "
                               "distances float32 (about 7 significant digits)"}
    for i, r in enumerate(plan.robots):
        pf = _joint_factor(wc.robots[i].model, L)
        rd = {"name": r.name,
              **{k: rows(lambda lo, hi, a=getattr(r, k), pf=pf: a[lo:hi] * pf,
                         getattr(r, k).shape, dt)
                 for k, dt in (("q", "<f8"), ("qd", rate), ("qdd", rate))},
              "status": arr(r.status, "<u2"),
              "grasped": arr(r.grasped, "|b1"),
              "tau": None if r.tau is None else arr(r.tau, rate)}
        if not compact:       # version 1 also wrote the tool poses (FK of q)
            rd["tool_position"] = (r.X_BT[:, :3, 3] / L).tolist()
            rd["tool_quaternion_xyzw"] = quaternions_from_matrices(r.X_BT[:, :3, :3]).tolist()
        d["robots"].append(rd)
    inter = plan.interference
    links = getattr(inter, "collision_links", None)
    if compact and links is not None:
        # what the viewer shows of the interference check: per robot and sample the links
        # in collision (so coopsim view colours the links, not whole robots)
        d["interference"] = {
            "link_names": [list(n) for n in getattr(inter, "link_names", [])],
            "collision_links": [arr(np.asarray(c, dtype=bool), "|b1") for c in links],
            # NaN where no pair was checked (negative distances are penetrations)
            "min_distance": rows(lambda lo, hi, md=np.asarray(inter.min_distance):
                                 np.where(np.isfinite(md[lo:hi]), md[lo:hi] / L, np.nan),
                                 np.shape(inter.min_distance), "<f4"),
        }
        _add_closest_pair(d["interference"], inter, L, arr, rows)
    return d


def _quaternion_rows(X_RP):
    """``rows(lo, hi)``: the quaternions xyzw of ``X_RP[lo:hi]``, continuous (no sign
    flip) within and across blocks read in order."""
    last = []

    def fn(lo, hi):
        quat = quaternions_from_matrices(X_RP[lo:hi, :3, :3])
        if lo > 0 and last and len(quat) and float(np.dot(quat[0], last[0])) < 0:
            quat = -quat
        last[:] = [quat[-1]] if len(quat) else last
        return quat
    return fn


def _add_closest_pair(d: dict, inter, L: float, arr, rows=None) -> None:
    """The closest pair per sample (index into ``pair_names``, -1: none), its witness
    points ``(N, 2, 3)`` (the file's length unit, NaN where none) and the collision
    threshold (file unit): what the viewer's clearance lane and closest-pair line show."""
    pair, names = getattr(inter, "pair", None), getattr(inter, "pair_names", None)
    if pair is not None and names is not None:
        d["pair_names"] = [[str(a), str(b)] for a, b in names]
        d["pair"] = arr(np.asarray(pair, dtype=np.int32), "<i4")
    thr = getattr(inter, "threshold", None)
    if thr is not None:
        d["threshold"] = float(thr) / L
    W = getattr(inter, "witness", None)
    if W is not None:
        W = np.asarray(W, dtype=float)
        d["witness"] = (arr(W / L, "<f4") if rows is None else
                        rows(lambda lo, hi: W[lo:hi] / L, W.shape, "<f4"))


def write_plan_json(plan: Plan, fh, version: int = FORMAT_VERSION) -> None:
    """Write ``plan.json`` (version 3: per-sample arrays base64-encoded, see
    :mod:`coopsim.fileio.planjson`; joint rate limits SI) to the text stream ``fh``, the
    arrays block by block. Strict JSON: a non-finite number outside the arrays (e.g. the
    speed limit of a joint that has none, ``inf``) is written as ``null``. ``version=2``
    writes the older form (a prismatic joint's rate limits in the file's length unit)."""
    from coopsim.fileio.planjson import write_json_with_arrays
    # inf / NaN outside the arrays (limits, report) -> null; the arrays are not walked
    d = _finite_or_none(plan_to_dict(plan, compact=True, version=version))
    write_json_with_arrays(d, fh, default=_json_default)


def plan_to_json(plan: Plan, version: int = FORMAT_VERSION) -> str:
    """``plan.json`` text (see :func:`write_plan_json`); ``version=1`` writes the oldest
    form with every array as JSON lists (about three times larger), ``version=2`` base64
    arrays with a prismatic joint's rate limits in the file's length unit; both are what
    older coopsim versions wrote, and :func:`load_plan_json` reads them as well."""
    if version == 1:
        d = _finite_or_none(plan_to_dict(plan, compact=False))
        return json.dumps(d, separators=(",", ":"), allow_nan=False, default=_json_default)
    buf = io.StringIO()
    write_plan_json(plan, buf, version)
    return buf.getvalue()


def _finite_or_none(o):
    if isinstance(o, float):
        return o if np.isfinite(o) else None
    if isinstance(o, dict):
        return {k: _finite_or_none(v) for k, v in o.items()}
    if isinstance(o, (list, tuple)):
        return [_finite_or_none(v) for v in o]
    if isinstance(o, np.ndarray):
        return _finite_or_none(o.tolist())
    return o


def _json_default(o):
    if isinstance(o, (np.integer,)):
        return int(o)
    if isinstance(o, (np.floating,)):
        return float(o) if np.isfinite(o) else None
    if isinstance(o, np.ndarray):
        return o.tolist()
    raise TypeError(f"not JSON serialisable: {type(o).__name__}")


#: joints.npz is compressed (deflate level 1) up to this many bytes of arrays, stored
#: uncompressed above (as ``numpy.savez`` does): deflate runs at 20-50 MB/s, so a 10 kHz
#: plan's ~200 MB took 5-10 s to shrink to ~85 MB, while storing takes a fraction of a
#: second.
NPZ_COMPRESS_MAX_BYTES = 64_000_000


def write_npz(target, arrays, compresslevel: int = 1, compress: bool | None = None) -> None:
    """Write ``arrays`` ({name: array}) as an ``.npz`` (a zip of ``.npy`` files, what
    ``numpy.load`` reads) to the path or binary stream ``target``, each array streamed
    into the archive: no copy of the file is held in memory. Deflate level 1 is about
    as small as numpy's default (level 6) for these arrays and several times faster.
    ``compress``: deflate the arrays; by default only when they hold at most
    :data:`NPZ_COMPRESS_MAX_BYTES` bytes."""
    import zipfile

    from numpy.lib import format as npformat

    if compress is None:
        compress = sum(np.asanyarray(a).nbytes for a in arrays.values()) \
            <= NPZ_COMPRESS_MAX_BYTES
    kw = dict(compression=zipfile.ZIP_DEFLATED, compresslevel=compresslevel) if compress \
        else dict(compression=zipfile.ZIP_STORED)
    with zipfile.ZipFile(target, "w", allowZip64=True, **kw) as zf:
        for name, a in arrays.items():
            with zf.open(f"{name}.npy", "w", force_zip64=True) as fh:
                npformat.write_array(fh, np.asanyarray(a), allow_pickle=False)


def npz_arrays(plan: Plan) -> dict:
    """The arrays of ``joints.npz`` by key (SI, see :data:`NPZ_UNITS`)."""
    arrays = {"units": np.array(NPZ_UNITS), "t": plan.t, "phase": plan.phase,
              "phase_names": np.array(PHASES), "X_RP": plan.X_RP}
    for r in plan.robots:
        arrays[f"{r.name}.q"] = r.q
        arrays[f"{r.name}.qd"] = r.qd
        arrays[f"{r.name}.qdd"] = r.qdd
        arrays[f"{r.name}.status"] = r.status
        arrays[f"{r.name}.X_BT"] = r.X_BT
        if r.tau is not None:
            arrays[f"{r.name}.tau"] = r.tau
    return arrays


def joints_npz(plan: Plan) -> bytes:
    """``joints.npz`` bytes: SI arrays (its ``units`` entry says so)."""
    buf = io.BytesIO()
    write_npz(buf, npz_arrays(plan))
    return buf.getvalue()


def write_joints_npz(plan: Plan, path) -> None:
    """Write ``joints.npz`` to ``path``, streamed (see :func:`write_npz`)."""
    write_npz(path, npz_arrays(plan))


def write_trajectory_csv(plan: Plan, path) -> None:
    with open(path, "w", encoding="utf-8", newline="") as fh:
        write_trajectory_csv_to(plan, fh)


def write_plan_json_file(plan: Plan, path) -> None:
    with open(path, "w", encoding="utf-8") as fh:
        write_plan_json(plan, fh)


#: The data exports by ``--outputs`` name: (file name, writer(plan, path)).
DATA_EXPORTS = {"csv": ("trajectory.csv", write_trajectory_csv),
                "json": ("plan.json", write_plan_json_file),
                "npz": ("joints.npz", write_joints_npz)}


def write_exports(plan: Plan, out_dir, extra=None, data=("csv", "json", "npz"),
                  progress=None) -> list[Path]:
    """Write trajectory.csv, plan.json, joints.npz (those of ``data``: names of
    :data:`DATA_EXPORTS`) and ``extra`` ({name: writer(path)}) into ``out_dir``, all or
    nothing; each file is written straight to its temporary, block by block.
    ``progress(name)``, if given, is called before each file."""
    out = Path(out_dir)
    fs = AtomicFileSet()
    try:
        for key in data:
            name, writer = DATA_EXPORTS[key]
            if progress:
                progress(name)
            fs.write_with(out / name, lambda p, w=writer: w(plan, p))
        for name, writer in (extra or {}).items():
            if progress:
                progress(name)
            fs.write_with(out / name, writer)
    except BaseException:
        fs.abort()
        raise
    return fs.commit()


def load_plan_json(path) -> Plan:
    """Rebuild a :class:`Plan` from ``plan.json`` (for ``coopsim view``).

    The robot models are rebuilt from the DH data stored in the file; joint frames
    and tool poses are recomputed by forward kinematics.
    """
    from coopsim.units import Units
    from coopsim.planning.assemble import robot_trajectory
    from coopsim.planning.workcell import Obstacle, ObjectSpec, RobotPlacement, Workcell
    from coopsim.robots.model import RobotModel
    from coopsim.spatial import matrices_from_quaternions, transforms_from

    from coopsim.fileio.plan_check import read_plan_data

    # a regular file of bounded size, strict JSON, every value checked (types, shapes,
    # finite numbers, proper rotations, joint types, phases, status bits)
    d = read_plan_data(path)
    try:
        u = Units.from_mapping(d["units"]["declared"], "units.declared", str(path))
        L = u.length_factor
        si_limits = d["version"] >= SI_LIMITS_VERSION

        def mat(X):
            X = np.array(X, dtype=float)
            X[..., :3, 3] *= L
            return X

        wd = d["workcell"]
        placements = []
        for r in wd["robots"]:
            js = r["joints"]
            n = len(js)
            f = lambda k: np.array([j[k] for j in js], dtype=float)  # noqa: E731
            # joint values are in rad (revolute) or the file's length unit (prismatic)
            pf = np.where([j["type"] == "revolute" for j in js], 1.0, L)
            # rate limits: SI from version 3 on, before as the joint values
            lf = 1.0 if si_limits else pf
            vis = (wd["robots"][r["visual_meshes_of"]].get("visual_meshes")
                   if r.get("visual_meshes_of") is not None else r.get("visual_meshes"))
            model = RobotModel(
                name=r["model"], joint_names=tuple(j["name"] for j in js),
                joint_types=tuple(j["type"] for j in js), a=f("a") * L, alpha=f("alpha"),
                d=f("d") * L, theta=f("theta"), q_min=f("q_min") * pf, q_max=f("q_max") * pf,
                qd_max=_limit_column(js, "qd_max") * lf,
                qdd_max=_limit_column(js, "qdd_max") * lf,
                tau_max=_limit_column(js, "tau_max"), link_mass=np.zeros(n), link_com=np.zeros((n, 3)),
                link_inertia=np.zeros((n, 3, 3)), link_radius=f("link_radius") * L,
                gear_ratio=np.ones(n), encoder_counts=np.ones(n), motor_inertia=np.zeros(n),
                viscous_friction=np.zeros(n), coulomb_friction=np.zeros(n),
                X_base=mat(r["X_base"]), X_tool=mat(r["X_tool"]), convention=r["convention"],
                units=u, tool_length=r["tool_length"] * L, tool_radius=r["tool_radius"] * L,
                joint_T=(np.array([mat(T) for T in r["joint_T"]]) if r.get("joint_T")
                         is not None else None),
                extras=({"visual_meshes": _visual_from(vis, L)} if vis else {}))
            placements.append(RobotPlacement(r["name"], model, mat(r["X_RB"]), mat(r["X_PT"]),
                                             np.array(r["q_home"], dtype=float) * pf,
                                             np.array(r["q_start"], dtype=float) * pf,
                                             r.get("color")))
        o = wd["object"]
        obj = ObjectSpec(o["name"], o["mass"], np.array(o["inertia"]), o["shape"],
                         np.array(o["size"]) * L, mat(o["X_RP0"]), np.array(o["com"]) * L,
                         _mesh_from(o.get("mesh"), L))
        obs = [Obstacle(b["name"], mat(b["X_RO"]), np.array(b["half_extents"]) * L,
                        _mesh_from(b.get("mesh"), L))
               for b in wd.get("obstacles", [])]
        wc = Workcell(wd["name"], placements, obj, np.array(wd["gravity"]) * L,
                      None if wd["floor_z"] is None else wd["floor_z"] * L, obs, u,
                      wd.get("source", ""))
        t = np.array(d["t"], dtype=float)
        phase = np.array([PHASE_CODE[k] for k in d["phase"]], dtype=np.int8)
        X_RP = transforms_from(matrices_from_quaternions(np.array(d["object"]["quaternion_xyzw"])),
                               np.array(d["object"]["position"]) * L)
        robots = []
        for i, r in enumerate(d["robots"]):
            pf = np.where(placements[i].model.is_revolute, 1.0, L)
            rt = robot_trajectory(wc, i, t, np.array(r["q"]) * pf, np.array(r["qd"]) * pf,
                                  np.array(r["qdd"]) * pf, grasped=np.array(r["grasped"]))
            rt.status = np.array(r["status"], dtype=np.uint16)
            if r.get("tau") is not None:
                rt.tau = np.array(r["tau"])
            robots.append(rt)
    except InputError as exc:
        raise InputError(exc.message, exc.field, str(path)) from None
    except (KeyError, TypeError, ValueError, IndexError, OverflowError,
            np.linalg.LinAlgError) as exc:
        raise InputError(f"malformed plan file: {type(exc).__name__}: {exc}", None,
                         str(path)) from None
    N = len(t)
    plan = Plan(t=t, phase=phase, X_RP=X_RP, V_RP=np.zeros((N, 6)), A_RP=np.zeros((N, 6)),
                robots=robots, workcell=wc, task_name=d.get("task", ""),
                report=d.get("report") or {})
    plan.phase_spans = [(s["phase"], s["start"], s["end"])
                        for s in (plan.report.get("phases") or [])]
    plan.time_scaling = list(plan.report.get("time_scaling") or [])
    plan.interference = _saved_interference(d.get("interference"), plan, str(path))
    return plan


class SavedInterference:
    """What ``plan.json`` (version 2) keeps of the interference check: per robot and
    sample the links in collision, and the smallest distance (m; inf where none)."""

    def __init__(self, collision_links, link_names, min_distance, pair=None,
                 pair_names=None, witness=None, threshold=0.0):
        self.collision_links = collision_links
        self.link_names = link_names
        self.min_distance = min_distance
        self.pair = pair                    # (N,) index into pair_names, -1: none
        self.pair_names = pair_names
        self.witness = witness              # (N, 2, 3) m, NaN where none
        self.threshold = threshold          # m


def _saved_interference(d, plan: Plan, source: str):
    if not isinstance(d, dict) or d.get("collision_links") is None:
        return None
    N = plan.n_samples
    links = []
    try:
        for i, (c, r) in enumerate(zip(d["collision_links"], plan.workcell.robots)):
            m = np.asarray(c, dtype=bool)
            if m.shape != (N, r.model.n + 1):
                raise InputError(f"expected ({N}, {r.model.n + 1}) booleans, got shape "
                                 f"{m.shape}", f"interference.collision_links[{i}]", source)
            links.append(m)
        if len(links) != len(plan.robots):
            raise InputError(f"expected {len(plan.robots)} robots, got {len(links)}",
                             "interference.collision_links", source)
        md = d.get("min_distance")
        md = None if md is None else np.asarray(md, dtype=float)
        if md is not None and md.shape == (N,):
            md = np.where(np.isnan(md), np.inf, md * plan.workcell.units.length_factor)
        else:
            md = None
        names = d.get("link_names") or []
        if not isinstance(names, list) or not all(
                isinstance(n, list) and all(isinstance(x, str) for x in n) for n in names):
            raise InputError("expected a list of lists of link names",
                             "interference.link_names", source)
        names = [list(n) for n in names]
        extra = _saved_closest_pair(d, N, plan.workcell.units.length_factor, source)
    except (TypeError, ValueError, OverflowError) as exc:   # e.g. a 400-digit index
        raise InputError(f"malformed interference data: {exc}", "interference",
                         source) from None
    return SavedInterference(links, names, md, **extra)


def _saved_closest_pair(d: dict, N: int, f: float, source: str) -> dict:
    """The closest pair, its witness points and the threshold of a saved plan (SI), each
    left out when the file does not have it."""
    out = {}
    pn, pair = d.get("pair_names"), d.get("pair")
    if pn is not None and pair is not None:
        if not isinstance(pn, list) or not all(
                isinstance(p, list) and len(p) == 2 and all(isinstance(x, str) for x in p)
                for p in pn):
            raise InputError("expected a list of [name, name] pairs",
                             "interference.pair_names", source)
        pair = np.asarray(pair, dtype=np.int64).reshape(-1)
        if pair.shape != (N,) or np.any((pair < -1) | (pair >= len(pn))):
            raise InputError(f"expected {N} pair indices in -1..{len(pn) - 1}",
                             "interference.pair", source)
        out["pair"], out["pair_names"] = pair, [tuple(p) for p in pn]
    W = d.get("witness")
    if W is not None:
        W = np.asarray(W, dtype=float)
        if W.shape != (N, 2, 3):
            raise InputError(f"expected ({N}, 2, 3) witness points, got shape {W.shape}",
                             "interference.witness", source)
        out["witness"] = W * f
    thr = d.get("threshold")
    if thr is not None:
        thr = float(thr)
        if not np.isfinite(thr) or thr < 0:
            raise InputError(f"expected a length >= 0, got {thr!r}",
                             "interference.threshold", source)
        out["threshold"] = thr * f
    return out
