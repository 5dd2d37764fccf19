"""Arrays inside ``plan.json``: compact, exact where it matters, streamed to the file.

``plan.json`` version 2 stores every per-sample array as one JSON object::

    {"dtype": "<f8", "shape": [N, 5], "base64": "..."}

the array's bytes in C order, little-endian, base64-encoded (RFC 4648): ``<f8`` (IEEE
float64: every value exact), ``<f4`` (float32: 24-bit mantissa, a relative precision of
6e-8, used for rates, accelerations, torques and distances), ``<u2`` / ``<i4`` / ``|i1``
(integers, exact) or ``|b1`` with ``"packed": true`` (booleans, 8 to a byte, numpy's
``packbits`` order). In Python, :func:`decode_array` reads one (and a plain JSON list of
numbers, as version 1 wrote them); in other languages: base64-decode, then read the
bytes as the dtype says (JavaScript: ``new Float64Array(bytes.buffer)``).

:func:`write_json_with_arrays` writes a document whose arrays are :class:`Deferred`
placeholders: the JSON text around them is written as it is, each array is encoded
block by block straight into the file, so memory stays bounded for any plan length.
"""

from __future__ import annotations

import base64
import json
import math

import numpy as np

#: The ``format`` and newest ``version`` fields of a plan.json.
FORMAT = "coopsim.plan"
#: Version 3: as version 2 (base64 arrays), but the joints' ``qd_max`` / ``qdd_max`` are
#: SI (m/s, m/s^2 for a prismatic joint) like ``tau_max``; versions 1 and 2 wrote them in
#: the file's length unit for a prismatic joint (and are read so).
FORMAT_VERSION = 3

#: dtypes used in plan.json, with what their values keep.
PRECISION = {
    "<f8": "float64, exact",
    "<f4": "float32, about 7 significant digits (relative 6e-8)",
    "<u2": "uint16, exact", "<i4": "int32, exact", "|i1": "int8, exact",
    "|b1": "booleans, packed 8 to a byte (numpy packbits, big bit order)",
}
_CHUNK = 3 * (1 << 18)       # bytes per base64 piece: a multiple of 3 (no padding inside)


#: Rows of an array encoded at a time by :func:`write_json_with_arrays`.
ROW_BLOCK = 65536


class Deferred:
    """An array to be encoded as ``dtype`` when the document is written.

    ``array`` is an array, or a function ``block(lo, hi)`` that returns rows ``lo:hi``
    of an array of ``shape`` (then ``shape`` is required): rows are computed, converted
    and encoded a block at a time, so no whole-plan copy is made (e.g. joint values
    scaled to the file's units)."""

    __slots__ = ("array", "dtype", "index", "shape")

    def __init__(self, array, dtype: str, shape=None):
        self.array = array
        self.dtype = dtype
        self.index = -1
        if callable(array):
            if shape is None:
                raise ValueError("a Deferred block function needs the array's shape")
            self.shape = tuple(int(v) for v in shape)
        else:
            self.shape = tuple(np.shape(array))

    def rows(self, lo: int, hi: int) -> np.ndarray:
        """Rows ``lo:hi`` as a C-contiguous array of the file's dtype."""
        a = self.array(lo, hi) if callable(self.array) else np.asarray(self.array)[lo:hi]
        return np.ascontiguousarray(a, dtype=np.dtype(self.dtype))

    def byte_blocks(self, rows: int | None = None):
        """The array's bytes as written (C order; booleans packed), block by block of
        ``rows`` rows (default :data:`ROW_BLOCK`)."""
        rows = rows or ROW_BLOCK
        if self.dtype == "|b1" or len(self.shape) == 0:
            flat, _ = _prepare(self.rows(0, self.shape[0]) if self.shape else
                               self.array, self.dtype)
            yield memoryview(flat.view(np.uint8).reshape(-1))
            return
        N = self.shape[0]
        for lo in range(0, N, rows):
            blk = self.rows(lo, min(N, lo + rows))
            if blk.shape[1:] != self.shape[1:]:
                raise ValueError(f"block of shape {blk.shape} for an array of shape "
                                 f"{self.shape}")
            yield memoryview(blk.view(np.uint8).reshape(-1))


def _prepare(a, dtype: str):
    if dtype == "|b1":
        a = np.asarray(a, dtype=bool)
        return np.packbits(a.reshape(-1)), list(a.shape)
    a = np.ascontiguousarray(a, dtype=np.dtype(dtype))
    return a.reshape(-1), list(a.shape)


def encode_array(a, dtype: str) -> dict:
    """One array as the JSON object described above (small arrays; large ones go through
    :func:`write_json_with_arrays`)."""
    flat, shape = _prepare(a, dtype)
    d = {"dtype": dtype, "shape": shape, "base64": base64.b64encode(flat.tobytes()).decode()}
    if dtype == "|b1":
        d["packed"] = True
    return d


def decode_array(v, dtype=float) -> np.ndarray:
    """An array of ``plan.json``: the version-2 object, or a JSON list (version 1).

    Raises ``ValueError`` (or ``KeyError`` / ``TypeError``) for a malformed object.
    """
    if isinstance(v, dict) and "base64" in v:
        dt = str(v["dtype"])
        if dt not in PRECISION:
            raise ValueError(f"unknown array dtype {dt!r}")
        try:
            shape = tuple(int(s) for s in v["shape"])
        except OverflowError:          # int(inf)
            raise ValueError("array shape of numbers that are not finite") from None
        if any(s < 0 for s in shape):
            raise ValueError(f"negative array shape {shape}")
        raw = base64.b64decode(v["base64"], validate=True)
        # Python integers: a dimension above 2^63 (or a product of dimensions past it,
        # which int64 would wrap, to 0 for [2^32, 2^32]) is simply a size the bytes lack
        n = math.prod(shape)
        if dt == "|b1":
            bits = np.unpackbits(np.frombuffer(raw, np.uint8))
            if bits.size < n or bits.size - n >= 8:
                raise ValueError(f"{len(raw)} bytes do not hold {n} packed booleans")
            return bits[:n].astype(bool).reshape(shape)
        itemsize = np.dtype(dt).itemsize
        if len(raw) != n * itemsize:
            raise ValueError(f"{len(raw)} bytes where shape {list(shape)} of {dt} needs "
                             f"{n * itemsize}")
        a = np.frombuffer(raw, dtype=np.dtype(dt)).reshape(shape)
        return a.astype(dtype) if dtype is not None else a.astype(a.dtype.newbyteorder("="))
    return np.asarray(v, dtype=dtype)


def is_encoded(v) -> bool:
    return isinstance(v, dict) and "base64" in v and "dtype" in v


#: Where version 2 stores arrays: (path of keys, "float" / "int" / "bool"); "*" stands
#: for every element of a list.
ARRAY_FIELDS = (
    (("t",), "float"), (("object", "position"), "float"),
    (("object", "quaternion_xyzw"), "float"),
    (("robots", "*", "q"), "float"), (("robots", "*", "qd"), "float"),
    (("robots", "*", "qdd"), "float"), (("robots", "*", "tau"), "float"),
    (("robots", "*", "status"), "int"), (("robots", "*", "grasped"), "bool"),
    (("interference", "min_distance"), "float"),
    (("interference", "collision_links", "*"), "bool"),
    (("interference", "pair"), "int"), (("interference", "witness"), "float"),
)


def expand_arrays(d):
    """Decode the version-2 arrays of a ``plan.json`` document in place: float arrays to
    numpy arrays, status bits and booleans to plain lists (what the checks of
    :mod:`coopsim.fileio.plan_check` read). A version-1 document is left as it is."""
    def walk(node, keys, kind):
        if not keys:
            return
        k, rest = keys[0], keys[1:]
        items = (range(len(node)) if k == "*" and isinstance(node, list)
                 else [k] if isinstance(node, dict) and k in node else [])
        for key in items:
            v = node[key]
            if rest:
                walk(v, rest, kind)
            elif is_encoded(v):
                if kind == "float":
                    node[key] = decode_array(v, float)
                elif kind == "int":
                    node[key] = decode_array(v, np.int64).tolist()
                else:
                    node[key] = decode_array(v, None).astype(bool).tolist()
    if isinstance(d, dict):
        for keys, kind in ARRAY_FIELDS:
            walk(d, keys, kind)
    return d


def _array_head(dfr: Deferred, shape) -> str:
    head = {"dtype": dfr.dtype, "shape": shape}
    if dfr.dtype == "|b1":
        head["packed"] = True
    return json.dumps(head, separators=(",", ":"))[:-1] + ',"base64":"'


def write_json_with_arrays(doc, fh, default=None) -> None:
    """Write ``doc`` (JSON-able, with :class:`Deferred` arrays anywhere) to the text
    stream ``fh`` as strict JSON; non-finite floats outside the arrays raise
    ``ValueError`` (the caller replaces them first)."""
    deferred: list[Deferred] = []
    marker = "\x00coopsim-array-{}\x00"

    def hook(o):
        if isinstance(o, Deferred):
            o.index = len(deferred)
            deferred.append(o)
            return marker.format(o.index)
        if default is not None:
            return default(o)
        raise TypeError(f"not JSON serialisable: {type(o).__name__}")

    text = json.dumps(doc, separators=(",", ":"), allow_nan=False, default=hook)
    pos = 0
    for dfr in deferred:
        token = json.dumps(marker.format(dfr.index))     # the marker as JSON wrote it
        k = text.index(token, pos)
        fh.write(text[pos:k])
        fh.write(_array_head(dfr, list(dfr.shape)))
        carry = b""
        for raw in dfr.byte_blocks():
            # base64 in pieces of a multiple of 3 bytes (no padding inside); the rest
            # of a block is carried into the next one
            if carry:
                raw = memoryview(carry + bytes(raw))
            cut = len(raw) - len(raw) % 3
            for a in range(0, cut, _CHUNK):
                fh.write(base64.b64encode(raw[a:min(a + _CHUNK, cut)]).decode("ascii"))
            carry = bytes(raw[cut:])
        if carry:
            fh.write(base64.b64encode(carry).decode("ascii"))
        fh.write('"}')
        pos = k + len(token)
    fh.write(text[pos:])
