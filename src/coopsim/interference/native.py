"""The compiled twin of the block evaluation (``_native/interf.c``) for the primitive pairs.

The kernel takes, once per plan, the capsules as joint frames applied to fixed local
points (:func:`~coopsim.interference.geometry.capsule_ends`) and the columns of the pair
groups it handles, in the pair table's group order: the object - floor column (its
distances given per block: :func:`~coopsim.interference.blocks._object_floor`, compiled
for a box object), capsule - floor, self pairs, robot - robot pairs, capsule - box
object, capsule - static box obstacle. Per block it computes
the capsules from the joint frames, which grippers are at their grasp, and every such
column with the same exact kernels as :mod:`coopsim.interference.blocks` (the same
operations in the same order, so the same bits), updating the block's running minima
in place. Its culling follows the same rule with more bounds (each robot's closest
column of the previous sample first; a pair's bound at an earlier sample minus the
motion since): which pairs are skipped differs from numpy, no output does. What stays in
numpy: the object against the obstacles, the cylinder and mesh objects, mesh obstacles
(coal); those groups read the capsules the kernel wrote.

:func:`plan_for` returns ``None`` when the compiled kernels are not built or are off
(``COOPSIM_NATIVE=0``): the numpy code then runs as before.
"""

from __future__ import annotations

import ctypes

import numpy as np

from coopsim import _native
from coopsim.interference.geometry import capsule_ends, tool_offset
from coopsim.interference.pairs import KIND_CATEGORY
from coopsim.interference.result import CATEGORIES

#: Version of ``coopsim_interf_block``'s arguments this module passes (``coopsim_interf_abi``
#: in ``_native/module.c``).
INTERF_ABI = 8

_P = _native.PTR
_I64, _I32, _F = ctypes.c_int64, ctypes.c_int32, ctypes.c_double
_ARGS = [_I64, _I64, _I32, _P, _P, _P, _P, _I32, _P, _P, _P, _P, _P, _P, _P, _P, _I32,
         _P, _P, _P, _P, _P, _P, _P, _P, _P, _P, _P, _P, _P, _P, _P, _P, _P, _P,
         _P, _F, _F, _F, _P, _P, _P, _P, _P, _P, _P, _P, _P, _P, _P, _P, _P, _P, _P]

#: The interference kernels (``_native/interf.c``), all of one argument version.
NAMES = ("coopsim_interf_block", "coopsim_interf_motion", "coopsim_interf_object_motion",
         "coopsim_interf_rest", "coopsim_interf_box_floor", "coopsim_interf_open_intervals",
         "coopsim_interf_object_pass")

#: The kernel's number of categories (``N_CATEGORIES`` in ``_native/interf.c``).
N_CATEGORIES = 4
assert len(CATEGORIES) == N_CATEGORIES

KIND_CODE = {"plane": 0, "self": 1, "robots": 2, "object": 3, "box": 4, "objenv": 5}


#: ``(library, its block kernel or None)`` of the last library looked at by :func:`_kernel`
_checked = (None, None)


def _kernel():
    """The compiled block kernel, or None (no library, switched off, or one without this
    version of the interference kernels). The library's answer is kept: a check asks
    some ten times, and the switch (``COOPSIM_NATIVE``) is still read at each."""
    global _checked
    lib = _native.library()
    if lib is None:
        return None
    if _checked[0] is lib:
        return _checked[1]
    fn = None
    # declare, not kernel: the switch read again here could flip between the two reads
    # and leave None kept for this library
    if all(hasattr(lib, x) for x in NAMES + ("coopsim_interf_abi",)):
        abi = _native.declare("coopsim_interf_abi", [], ctypes.c_int)
        if abi is not None and abi() == INTERF_ABI:
            fn = _native.declare("coopsim_interf_block", _ARGS)
    _checked = (lib, fn)
    return fn


def rest_kernel():
    """``coopsim_interf_rest`` (the object at rest, :func:`~coopsim.interference.check.object_at_rest`),
    or None when the compiled interference kernels are not usable."""
    if _kernel() is None:
        return None
    return _native.kernel("coopsim_interf_rest", [_I64, _P, _P, _P, _F, _P])


def box_floor_kernel():
    """``coopsim_interf_box_floor`` (a box object's distances to the floor, as
    :func:`~coopsim.interference.blocks._object_floor` computes them), or None when the
    compiled interference kernels are not usable."""
    if _kernel() is None:
        return None
    return _native.kernel("coopsim_interf_box_floor", [_I64, _P, _P, _F, _P, _P])


def object_pass_kernel():
    """``coopsim_interf_object_pass`` (the object at rest, its motion's step and cosine and
    a box object's floor distances in one pass over its poses, the same bits as
    :func:`rest_kernel`, ``coopsim_interf_object_motion`` and :func:`box_floor_kernel`),
    or None when the compiled interference kernels are not usable."""
    if _kernel() is None:
        return None
    return _native.kernel("coopsim_interf_object_pass",
                          [_I64, _I64, _P, _P, _P, _F, _P, _P, _P, _P, _F, _P])


def digest_kernel():
    """``coopsim_digest`` (``_native/digest.c``: the bytes' digest of
    :func:`coopsim.interference.stream.digest`), or None without the compiled kernels."""
    return _native.kernel("coopsim_digest", [_I64, _P, ctypes.c_uint64], ctypes.c_uint64)


def handles(tab, g) -> bool:
    """True if group ``g`` runs in the compiled kernel."""
    if g.kind in ("plane", "self", "robots"):
        return True
    if g.kind == "objenv":                    # the object on the floor: its distances given
        return g.box is None and tab.Kc > 0
    if g.kind == "object":                    # the box object (not a cylinder, a mesh)
        return g.other is None and tab.obj.kind == "box"
    if g.kind == "box":
        return g.extra.get("mesh") is None
    return False


class NativePlan:
    """The kernel's tables for one pair table (built once per plan)."""

    def __init__(self, tab, fn):
        self.fn = fn
        n_r = len(tab.layouts)
        K = tab.Kc
        self.cap_robot = np.full(K, -1, dtype=np.int32)
        self.cap_fp = np.zeros(K, dtype=np.int32)
        self.cap_fq = np.zeros(K, dtype=np.int32)
        self.cap_lp = np.zeros((K, 3))
        self.cap_lq = np.zeros((K, 3))
        self.cap_parent = np.full(K, -1, dtype=np.int32)
        self.cap_frac = np.zeros(K)
        for i, (model, lay) in enumerate(zip(tab.models, tab.layouts)):
            sl = slice(int(tab.offsets[i]), int(tab.offsets[i + 1]))
            if sl.start == sl.stop:
                continue
            fp, lp, fq, lq = capsule_ends(model, lay)
            self.cap_robot[sl] = i
            self.cap_fp[sl], self.cap_fq[sl] = fp, fq
            self.cap_lp[sl], self.cap_lq[sl] = lp, lq
            if lay.parent is not None:
                par = np.asarray(lay.parent)
                self.cap_parent[sl] = np.where(par >= 0, par + sl.start, -1)
                self.cap_frac[sl] = np.where(par >= 0, lay.frac, 0.0)
        if tab.object_capsule:                    # its capsule: the object pose applied
            self.cap_lp[-1], self.cap_lq[-1] = tab.obj.p, tab.obj.q
        self.radius = np.ascontiguousarray(tab.radius, dtype=float)
        self.nf = np.array([m.n + 1 for m in tab.models], dtype=np.int32)
        self.nl = np.array([lay.n_links for lay in tab.layouts], dtype=np.int32)
        kind, ci, cj, cid, cat, grip, rp = [], [], [], [], [], [], []
        boxes, rp_i, rp_j = [], [], []
        self.groups = []                 # the groups the kernel handles, in order
        self.given_group = None          # the object - floor group (its distances given)
        for g in tab.groups:
            if not handles(tab, g):
                continue
            self.groups.append(g)
            if g.kind == "objenv":
                self.given_group = g
            p = len(g.cols)
            code = KIND_CODE[g.kind]
            kind.append(np.full(p, code))
            ci.append(g.caps if len(g.caps) == p else np.zeros(p))
            cid.append(g.cols)
            cat.append(np.full(p, KIND_CATEGORY[g.kind]))
            grip.append(g.grip if g.grip is not None else np.full(p, -1))
            if g.kind in ("self", "robots"):
                cj.append(g.other)
            elif g.kind == "box":
                R, o, h = g.box
                cj.append(np.full(p, len(boxes)))
                boxes.append(np.concatenate([np.asarray(R, float).ravel(),
                                             np.asarray(o, float), np.asarray(h, float)]))
            else:
                cj.append(np.full(p, -1))
            run = np.full(p, -1)
            if g.kind == "robots":
                ex = g.extra
                for q, (a, b, start, count) in enumerate(zip(ex["ri"], ex["rj"], ex["start"],
                                                             ex["count"])):
                    run[start:start + count] = len(rp_i)
                    rp_i.append(a)
                    rp_j.append(b)
            rp.append(run)

        def cat32(parts):
            return np.ascontiguousarray(np.concatenate(parts + [np.zeros(0)]), dtype=np.int32)

        self.C = int(sum(len(x) for x in kind))
        self.col_kind, self.col_i, self.col_j = cat32(kind), cat32(ci), cat32(cj)
        self.col_id = np.ascontiguousarray(np.concatenate(cid + [np.zeros(0)]), dtype=np.int64)
        self.col_cat, self.col_grip, self.col_rp = cat32(cat), cat32(grip), cat32(rp)
        self.col_ra = np.ascontiguousarray(tab.col_ra[self.col_id], dtype=np.int32)
        self.col_la = np.ascontiguousarray(tab.col_la[self.col_id], dtype=np.int32)
        self.col_rb = np.ascontiguousarray(tab.col_rb[self.col_id], dtype=np.int32)
        self.col_lb = np.ascontiguousarray(tab.col_lb[self.col_id], dtype=np.int32)
        self.rp_i = np.array(rp_i + [0], dtype=np.int32)
        self.rp_j = np.array(rp_j + [0], dtype=np.int32)
        self.box = np.ascontiguousarray(np.array(boxes).reshape(-1, 15) if boxes
                                        else np.zeros((1, 15)))
        self.objh = np.ascontiguousarray(tab.obj.half_extents if tab.obj.kind == "box"
                                         else np.zeros(3), dtype=float)
        self.floor_z = 0.0 if tab.floor_z is None else float(tab.floor_z)
        self.n_r = n_r
        # the grippers whose grasp skips columns of any group (pairs.grasp_skip's terms)
        self.grip_on = np.zeros(max(1, n_r), dtype=np.int32)
        self.grip = np.zeros((max(1, n_r), 7))
        for g in tab.groups:
            if g.grip is not None:
                self.grip_on[g.grip[g.grip >= 0]] = 1    # (np.unique would load numpy.ma: 28 ms)
        for i in np.flatnonzero(self.grip_on[:n_r]):
            rp, lay = tab.robots[i], tab.layouts[i]
            model = rp.model
            self.grip[i, :3] = np.asarray(model.X_tool, dtype=float)[:3, 3]
            self.grip[i, 3:6] = np.asarray(rp.X_PT, dtype=float)[:3, 3]
            self.grip[i, 6] = lay.link_length[model.n - 1] + tool_offset(model)
        self.counts = np.zeros(2, dtype=np.int64)   # pairs evaluated exactly, skipped
        ptr = _native.ptr
        # the fixed tables' addresses, once (the arrays live as long as this object)
        self._caps = (len(self.radius), ptr(self.cap_robot), ptr(self.cap_fp),
                      ptr(self.cap_fq), ptr(self.cap_lp), ptr(self.cap_lq),
                      ptr(self.cap_parent), ptr(self.cap_frac), ptr(self.radius), self.C,
                      ptr(self.col_kind), ptr(self.col_i), ptr(self.col_j), ptr(self.col_id),
                      ptr(self.col_cat), ptr(self.col_ra), ptr(self.col_la), ptr(self.col_rb),
                      ptr(self.col_lb), ptr(self.col_grip), ptr(self.col_rp), ptr(self.rp_i),
                      ptr(self.rp_j))
        self._tables = (ptr(self.box), ptr(self.objh), self.floor_z)
        self._grip = (ptr(self.grip), ptr(self.grip_on))

    def run(self, st, frames, X, grasped, skip, slack, P=None, Q=None, W=None, wcol=None,
            given=None, counts=None, fk=None, bound=None):
        """Evaluate the kernel's columns on one block (state ``st`` updated in place).

        ``slack`` the culling allowance (``blocks.CULL_SLACK``); ``frames`` per robot
        ``(b, n+1, 4, 4)``, ``X`` ``(b, 4, 4)``, ``grasped`` per robot ``(b,)`` bool;
        ``skip`` ``(n_r, b)`` uint8 receives, in the rows of the robots with a gripper
        skip (``grip_on``), :meth:`~coopsim.interference.pairs.PairTable.grasp_skip`;
        ``P``, ``Q`` ``(3, b, Kc)`` receive the capsule ends when given; ``W``
        ``(b, 2, 3)`` and ``wcol`` ``(b,)`` int64 (-1 on entry) the witness points of each
        sample's closest pair found here and its column (-1: a box pair, not given);
        ``given`` ``(b,)`` the distances of the object - floor column (when the kernel
        handles it, :attr:`given_group`). ``counts`` ``(2,)`` int64 receives the pairs
        evaluated exactly and skipped (default: this plan's :attr:`counts`; blocks run on
        several threads each pass their own). ``fk`` ``(n_r, 4)`` int64 or None: per robot
        whose frames the kernel computes itself (mode > 0; its entry of ``frames`` is then
        None) the addresses of its joint values at the block's first sample, of its
        compiled FK tables and its mode (see ``_native/interf.c``). ``bound``
        ``(len(CATEGORIES),)`` float64 or None: per category the smallest distance found
        so far by any block of the plan, shared by the blocks that run at the same time
        (the kernel lowers it, and culls against it as well as against its own minima).
        """
        b = st.b
        if self.given_group is not None and (given is None or np.shape(given) != (b,)):
            raise ValueError(f"expected the object - floor distances of shape ({b},)")
        fr = [None if f is None else np.ascontiguousarray(f, dtype=float) for f in frames]
        X = np.ascontiguousarray(X, dtype=float)
        ptr = _native.ptr        # (an array's .ctypes.data costs some 3 us: a ctypes object)
        faddr = np.array([0 if f is None else ptr(f) for f in fr] + [0], dtype=np.int64)
        if fk is not None:
            fk = np.ascontiguousarray(fk, dtype=np.int64)
            if fk.shape != (self.n_r, 4) or any(f is None and m <= 0
                                                for f, m in zip(fr, fk[:, 3])):
                raise ValueError("expected per robot its frames or its FK tables")
        elif any(f is None for f in fr):
            raise ValueError("expected the joint frames of every robot")
        links = [np.ascontiguousarray(lk) for lk in st.links]
        laddr = np.array([ptr(lk) for lk in links] + [0], dtype=np.int64)
        gr = [np.ascontiguousarray(grasped[i], dtype=np.bool_) if self.grip_on[i] else None
              for i in range(self.n_r)]
        gaddr = np.array([0 if g is None else ptr(g) for g in gr] + [0], dtype=np.int64)
        # the state's arrays, in the kernel's types (copied back below where converted)
        best_col = st.best_col.astype(np.int64, copy=False)
        cat = st.cat
        cat_sample = cat.sample.astype(np.int64, copy=False)
        cat_col = cat.col.astype(np.int64, copy=False)
        if len(cat.value) != N_CATEGORIES or (bound is not None and (
                bound.dtype != np.float64 or bound.shape != (N_CATEGORIES,))):
            raise ValueError(f"expected {N_CATEGORIES} category minima")
        rc = self.fn(b, st.lo, self.n_r, ptr(faddr), ptr(self.nf),
                     None if fk is None else ptr(fk), ptr(X), *self._caps,
                     ptr(gaddr), *self._grip, ptr(skip), *self._tables, st.thr, slack,
                     None if given is None else ptr(given), ptr(st.best), ptr(best_col),
                     ptr(st.rmin), ptr(laddr), ptr(self.nl), ptr(cat.value), ptr(cat_sample),
                     ptr(cat_col), None if bound is None else ptr(bound),
                     None if P is None else ptr(P), None if Q is None else ptr(Q),
                     None if W is None else ptr(W), None if wcol is None else ptr(wcol),
                     ptr(self.counts if counts is None else counts))
        if rc != 0:
            raise MemoryError(f"interference kernel failed ({rc})")
        if best_col is not st.best_col:
            st.best_col[:] = best_col
        if cat_sample is not cat.sample:
            cat.sample[:] = cat_sample
            cat.col[:] = cat_col
        for lk, dst in zip(links, st.links):
            if lk is not dst:
                dst[...] = lk


def plan_for(tab):
    """The kernel's tables for pair table ``tab``, or None (no compiled kernels)."""
    fn = _kernel()
    if fn is None or not tab.P:
        return None
    return NativePlan(tab, fn)

