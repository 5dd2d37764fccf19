"""ROS 2 exports of a plan (``coopsim run --outputs ros``), in the folder ``ros/``:

- ``<robot>_joint_trajectory.yaml``: the robot's motion as one
  ``trajectory_msgs/msg/JointTrajectory`` in the YAML form ``ros2 topic pub`` takes
  (``ros2 topic pub --once /<robot>/joint_trajectory trajectory_msgs/msg/JointTrajectory
  "$(cat ros/<robot>_joint_trajectory.yaml)"``);
- ``bag/``: one rosbag2 (sqlite3 storage, CDR) with each robot's JointTrajectory on the
  topic ``/<robot>/joint_trajectory``, written by the pure-Python ``rosbags`` library
  (no ROS installation; ``pip install coopsim[ros]``);
- ``<robot>_joints.csv``: time, then position, velocity, acceleration (and effort when
  the plan has torques) of every joint, one row per sample: a controller's set points.

Every sample of the plan (or of the resampled plan, ``--rate-out``) is one point. Units
are SI as ROS requires (REP 103): radians and metres, rad/s and m/s, rad/s^2 and m/s^2,
N m and N; ``time_from_start`` counts from the plan's first sample. ``header.stamp`` is
zero (a controller then starts the trajectory on receipt) and ``frame_id`` is empty.
Joint names are the model's; robot names become ROS names by :func:`ros_name`.

The messages are serialised here with numpy, block by block (a 10 kHz plan has hundreds
of thousands of points: building one Python object per point would take seconds and
gigabytes); the tests check the bytes against ``rosbags``' own serialiser.
"""

from __future__ import annotations

import json
import os
import re
import shutil
import tempfile
from pathlib import Path

import numpy as np

from coopsim.errors import InputError

#: The ROS 2 message type of the exports.
MSGTYPE = "trajectory_msgs/msg/JointTrajectory"
#: Folder of the ROS exports in the output folder.
ROS_DIR = "ros"
#: Rows (points) formatted per block.
BLOCK = 4096
#: Longest single command-line argument on Linux (MAX_ARG_STRLEN): a YAML file larger
#: than this cannot be given to ``ros2 topic pub`` as ``"$(cat FILE)"``.
ARG_MAX_BYTES = 131072


def ros_name(name: str) -> str:
    """A robot name as a ROS graph name token: letters, digits and ``_`` only (others
    become ``_``), not starting with a digit (then prefixed by ``r``)."""
    out = re.sub(r"[^A-Za-z0-9_]", "_", str(name))
    if not out or out[0].isdigit():
        out = "r" + out
    return out


def ros_names(names) -> list[str]:
    """:func:`ros_name` of every robot, made unique (``_2``, ``_3``, ... appended)."""
    out, seen = [], set()
    for nm in names:
        base = ros_name(nm)
        cand, k = base, 2
        while cand in seen:
            cand, k = f"{base}_{k}", k + 1
        seen.add(cand)
        out.append(cand)
    return out


def _duration(t) -> tuple[np.ndarray, np.ndarray]:
    """``builtin_interfaces/Duration`` of times ``t`` (s, >= 0): whole seconds and
    nanoseconds (0 <= nanosec < 1e9)."""
    ns = np.rint(np.asarray(t, dtype=float) * 1e9).astype(np.int64)
    return (ns // 1_000_000_000).astype(np.int32), (ns % 1_000_000_000).astype(np.uint32)


def trajectory_arrays(plan, index: int) -> dict:
    """The points of robot ``index``: ``positions``, ``velocities``, ``accelerations``
    ``(N, n)`` and ``effort`` (``(N, n)``, or ``(N, 0)`` without torques), SI;
    ``sec``/``nanosec`` of ``time_from_start``; ``joint_names``."""
    r = plan.robots[index]
    m = plan.workcell.robots[index].model
    N = len(plan.t)
    t0 = float(plan.t[0]) if N else 0.0
    sec, nsec = _duration(np.asarray(plan.t, dtype=float) - t0)
    return {"joint_names": list(m.joint_names), "positions": r.q, "velocities": r.qd,
            "accelerations": r.qdd,
            "effort": np.zeros((N, 0)) if r.tau is None else r.tau,
            "sec": sec, "nanosec": nsec}


# --- CDR (XCDR1, little-endian), as rosbag2 stores ROS 2 messages --------------------

_FIELDS = ("positions", "velocities", "accelerations", "effort")


def _align(pos: int, n: int) -> int:
    return (pos + n - 1) & -n


def _point_layout(start: int, counts) -> tuple[list, int]:
    """Offsets (relative to ``start``) of one JointTrajectoryPoint's fields when it
    begins at byte ``start`` (after the 4-byte encapsulation header): four float64
    sequences (count, then the values aligned to 8 bytes) and the Duration."""
    pos = start
    fields = []
    for name, c in zip(_FIELDS, counts):
        pos = _align(pos, 4)
        fields.append((f"{name}_n", "<u4", pos - start))
        pos += 4
        if c:
            pos = _align(pos, 8)
            fields.append((name, ("<f8", (c,)), pos - start))
            pos += 8 * c
    pos = _align(pos, 4)
    fields.append(("sec", "<i4", pos - start))
    fields.append(("nanosec", "<u4", pos + 4 - start))
    pos += 8
    return fields, pos - start


def _string(pos: int, text: str) -> tuple[bytes, int]:
    raw = text.encode("utf-8") + b"\0"
    pad = _align(pos, 4) - pos
    return b"\0" * pad + len(raw).to_bytes(4, "little") + raw, pos + pad + 4 + len(raw)


def _cdr_head(joint_names, n_points: int) -> tuple[bytes, int]:
    """Header, joint names and the points' count: the bytes before the first point
    (after the encapsulation header) and the position they end at."""
    out = bytearray()
    pos = 0
    out += (0).to_bytes(4, "little") + (0).to_bytes(4, "little")    # stamp 0 s, 0 ns
    pos = 8
    b, pos = _string(pos, "")                                          # frame_id
    out += b
    pad = _align(pos, 4) - pos
    out += b"\0" * pad + len(joint_names).to_bytes(4, "little")
    pos += pad + 4
    for nm in joint_names:
        b, pos = _string(pos, nm)
        out += b
    pad = _align(pos, 4) - pos
    out += b"\0" * pad + int(n_points).to_bytes(4, "little")
    pos += pad + 4
    return bytes(out), pos


def _point_records(arrs, sl, start: int):
    """The bytes of points ``sl`` (a slice) when the first begins at ``start``; returns
    ``(bytes, end position)``. Points of equal layout are one structured numpy array."""
    counts = [arrs[f].shape[1] for f in _FIELDS]
    k0, k1 = sl.start, sl.stop
    chunks = []
    pos = start
    while k0 < k1:
        fields, size = _point_layout(pos, counts)
        nxt_fields, nxt_size = _point_layout(pos + size, counts)
        if (pos + size) % 8 == pos % 8:
            run, period = k1 - k0, 1           # every following point has this layout
            recs = [(fields, 0)]
            rec_size = size
        elif (pos + size + nxt_size) % 8 == pos % 8 and k1 - k0 >= 2:
            run, period = (k1 - k0) // 2 * 2, 2   # two layouts alternating: one record
            recs = [(fields, 0), (nxt_fields, size)]
            rec_size = size + nxt_size
        else:
            run, period = 1, 1
            recs = [(fields, 0)]
            rec_size = size
        names, formats, offsets = [], [], []
        for j, (fl, base) in enumerate(recs):
            for nm, fmt, off in fl:
                names.append(f"{nm}{j}")
                formats.append(fmt)
                offsets.append(base + off)
        dt = np.dtype({"names": names, "formats": formats, "offsets": offsets,
                       "itemsize": rec_size})
        n_rec = run // period
        rec = np.zeros(n_rec, dtype=dt)
        for j in range(period):
            idx = slice(k0 + j, k0 + run, period)
            for f, c in zip(_FIELDS, counts):
                rec[f"{f}_n{j}"] = c
                if c:
                    rec[f"{f}{j}"] = arrs[f][idx]
            rec[f"sec{j}"] = arrs["sec"][idx]
            rec[f"nanosec{j}"] = arrs["nanosec"][idx]
        chunks.append(rec.tobytes())
        pos += n_rec * rec_size
        k0 += run
    return b"".join(chunks), pos


def joint_trajectory_cdr(arrs) -> bytes:
    """One ``trajectory_msgs/msg/JointTrajectory`` as CDR bytes (with the 4-byte
    little-endian encapsulation header), from :func:`trajectory_arrays`'s dict."""
    N = len(arrs["sec"])
    head, pos = _cdr_head(arrs["joint_names"], N)
    parts = [b"\x00\x01\x00\x00", head]
    for k0 in range(0, N, BLOCK * 16):
        b, pos = _point_records(arrs, slice(k0, min(N, k0 + BLOCK * 16)), pos)
        parts.append(b)
    return b"".join(parts)


# --- YAML for ros2 topic pub ----------------------------------------------------------

def _flow_list(width: int, fmt: str = "%.12g") -> str:
    return "[" + ", ".join([fmt] * width) + "]"


def write_joint_trajectory_yaml(plan, index: int, fh) -> None:
    """Robot ``index``'s JointTrajectory as YAML to the text stream ``fh``, in blocks of
    :data:`BLOCK` points (``%.12g``: 12 significant digits; NaN as ``.nan``)."""
    arrs = trajectory_arrays(plan, index)
    N = len(arrs["sec"])
    fh.write("# trajectory_msgs/msg/JointTrajectory: SI units (rad, m, rad/s, m/s, rad/s^2, "
             "m/s^2, N m, N)\n")
    fh.write("header:\n  stamp: {sec: 0, nanosec: 0}\n  frame_id: ''\n")
    fh.write("joint_names: [" + ", ".join(json.dumps(n) for n in arrs["joint_names"]) + "]\n")
    if N == 0:
        fh.write("points: []\n")
        return
    fh.write("points:\n")
    n = arrs["positions"].shape[1]
    ne = arrs["effort"].shape[1]
    row = ("- positions: " + _flow_list(n) + "\n  velocities: " + _flow_list(n)
           + "\n  accelerations: " + _flow_list(n) + "\n  effort: " + _flow_list(ne)
           + "\n  time_from_start: {sec: %d, nanosec: %d}\n")
    for k0 in range(0, N, BLOCK):
        sl = slice(k0, min(N, k0 + BLOCK))
        cols = [np.asarray(arrs[f][sl], dtype=float) for f in _FIELDS]
        table = np.concatenate(cols + [arrs["sec"][sl, None].astype(float),
                                       arrs["nanosec"][sl, None].astype(float)], axis=1)
        vals = table.tolist()
        text = (row * len(vals)) % tuple(v for r in vals for v in r)
        if not np.all(np.isfinite(table)):
            text = re.sub(r"(?<![\w.])(-?)(nan|inf)(?![\w])",
                          lambda m: m.group(1) + "." + m.group(2), text)
        fh.write(text)


# --- controller CSV -------------------------------------------------------------------

def controller_columns(plan, index: int) -> list[str]:
    m = plan.workcell.robots[index].model
    r = plan.robots[index]
    cols = ["t"]
    kinds = ["position", "velocity", "acceleration"] + ([] if r.tau is None else ["effort"])
    for kind in kinds:
        cols += [f"{jn}.{kind}" for jn in m.joint_names]
    return cols


def write_controller_csv(plan, index: int, fh) -> None:
    """Robot ``index``'s set points as CSV to ``fh``: ``t`` (s, from the first sample),
    then every joint's position, velocity, acceleration (and effort), SI, ``%.12g``."""
    from coopsim.fileio.csvblock import write_blocks

    r = plan.robots[index]
    t0 = float(plan.t[0]) if len(plan.t) else 0.0
    arrays = [r.q, r.qd, r.qdd] + ([] if r.tau is None else [r.tau])

    def block(sl):
        return np.concatenate([np.asarray(plan.t[sl], dtype=float)[:, None] - t0]
                              + [np.asarray(a[sl], dtype=float) for a in arrays], axis=1)
    ncols = 1 + sum(a.shape[1] for a in arrays)
    write_blocks(fh, controller_columns(plan, index), len(plan.t), block,
                 ["%.9f"] + ["%.12g"] * (ncols - 1))


# --- the rosbag2 ----------------------------------------------------------------------

def _rosbags():
    try:
        from rosbags.rosbag2 import Writer
        from rosbags.typesys import Stores, get_typestore
    except ImportError:
        raise InputError("the ROS exports need the rosbags library: pip install "
                         "'coopsim[ros]' (or pip install rosbags)", "outputs") from None
    return Writer, Stores, get_typestore


def check_ros_possible() -> None:
    """Raise :class:`InputError` now (before planning) when ``rosbags`` is missing."""
    _rosbags()


def write_bag(plan, folder) -> list[Path]:
    """Write the rosbag2 into the new folder ``folder`` (which must not exist): one
    message per robot on ``/<robot>/joint_trajectory``, stamped 0 ns. Returns the
    bag's files."""
    Writer, Stores, get_typestore = _rosbags()
    typestore = get_typestore(Stores.ROS2_HUMBLE)
    names = ros_names([r.name for r in plan.robots])
    with Writer(Path(folder), version=8) as writer:
        conns = [writer.add_connection(f"/{nm}/joint_trajectory", MSGTYPE,
                                       typestore=typestore) for nm in names]
        for i, conn in enumerate(conns):
            writer.write(conn, 0, joint_trajectory_cdr(trajectory_arrays(plan, i)))
    return sorted(p for p in Path(folder).iterdir() if p.is_file())


def ros_writers(plan, out_dir) -> dict:
    """``{target path: writer(temporary path)}`` of the YAML and CSV files (for an
    :class:`~coopsim.fileio.export.AtomicFileSet`); the bag's files come from
    :class:`BagFiles`."""
    out = Path(out_dir) / ROS_DIR
    names = ros_names([r.name for r in plan.robots])
    writers = {}
    for i, nm in enumerate(names):
        def yaml_writer(p, i=i):
            with open(p, "w", encoding="utf-8", newline="\n") as fh:
                write_joint_trajectory_yaml(plan, i, fh)

        def csv_writer(p, i=i):
            with open(p, "w", encoding="utf-8", newline="") as fh:
                write_controller_csv(plan, i, fh)
        writers[out / f"{nm}_joint_trajectory.yaml"] = yaml_writer
        writers[out / f"{nm}_joints.csv"] = csv_writer
    return writers


_BAG_TMP = re.compile(r"^\.bag\.(\d+)\.")


def clean_stale_bag_folders(folder) -> list[Path]:
    """Remove the temporary bag folders (``.bag.<pid>.*``) that a writer which no
    longer runs left in ``folder`` (killed while writing); return what was removed."""
    from coopsim.fileio.export import _alive

    removed = []
    try:
        entries = list(os.scandir(folder))
    except OSError:
        return removed
    for e in entries:
        m = _BAG_TMP.match(e.name)
        if m and e.is_dir(follow_symlinks=False) and not _alive(int(m.group(1))):
            shutil.rmtree(e.path, ignore_errors=True)
            removed.append(Path(e.path))
    return removed


#: The files of ``ros/bag/`` (what rosbags writes for a bag folder named ``bag``).
BAG_FILES = ("bag.db3", "metadata.yaml")


class BagFiles:
    """The bag written once into a temporary folder, its files handed out one by one
    (each into the temporary of an :class:`~coopsim.fileio.export.AtomicFileSet`)."""

    def __init__(self, plan, out_dir):
        self.plan = plan
        self.out = Path(out_dir) / ROS_DIR
        self.tmp = None
        self.files = None

    def build(self) -> list[str]:
        """Write the bag (once); return its file names."""
        if self.files is None:
            self.out.mkdir(parents=True, exist_ok=True)
            clean_stale_bag_folders(self.out)
            self.tmp = Path(tempfile.mkdtemp(prefix=f".bag.{os.getpid()}.", dir=self.out))
            self.files = [p.name for p in write_bag(self.plan, self.tmp / "bag")]
            if sorted(self.files) != sorted(BAG_FILES):
                raise RuntimeError(f"rosbags wrote {self.files}, expected {BAG_FILES}")
        return self.files

    def mover(self, name):
        """A writer of the file ``name`` of the bag: moves it into the given path."""
        def move(p):
            self.build()
            os.replace(self.tmp / "bag" / name, p)
        return move

    def cleanup(self) -> None:
        if self.tmp is not None:
            shutil.rmtree(self.tmp, ignore_errors=True)
            self.tmp = None
