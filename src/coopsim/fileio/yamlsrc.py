"""YAML loading that remembers where each value was written.

:func:`load_yaml` returns the plain data and a :class:`Source` that maps dotted
field paths (``robots[0].base``) to 1-based line numbers, so that errors found later
(by a schema, by a rotation check) can name the file, the field and the line.
"""

from __future__ import annotations

import math
import os
import re
import stat
from pathlib import Path
from typing import Annotated

import yaml
from pydantic import AfterValidator, BeforeValidator

from coopsim.errors import InputError, printable


class Source:
    """Where a loaded document came from and the line of each field path.

    The table of lines (:attr:`lines`) is built from the document's node tree when it is
    asked for (pickling, comparison); :meth:`line` before that walks only the nodes along
    the asked path, so a file that loads cleanly, or stops at its first error, never
    pays for the whole table."""

    __slots__ = ("name", "_lines", "base_dir", "_root")

    def __init__(self, name: str, lines: dict[str, int] | None = None,
                 base_dir: Path | None = None, root=None):
        self.name = name
        self._lines = lines
        self.base_dir = base_dir
        self._root = root          # the composed node tree, until the table is built

    @property
    def lines(self) -> dict[str, int]:
        if self._lines is None:
            lines: dict[str, int] = {}
            if self._root is not None:
                _walk(self._root, "", lines)
            self._lines, self._root = lines, None
        return self._lines

    def __getstate__(self):        # pickled (a task sent to a worker): the table, not nodes
        return {"name": self.name, "_lines": self.lines, "base_dir": self.base_dir,
                "_root": None}

    def __setstate__(self, state):
        for k, v in state.items():
            setattr(self, k, v)

    def __repr__(self):
        return f"Source(name={self.name!r}, base_dir={self.base_dir!r})"

    def __eq__(self, other):
        return (isinstance(other, Source) and (self.name, self.lines, self.base_dir) ==
                (other.name, other.lines, other.base_dir))

    __hash__ = None

    def line(self, path: str) -> int | None:
        """Line of ``path``, of its nearest written parent, or of the document."""
        if self._lines is None and self._root is not None:
            # before the table is built: the entries of the paths that are prefixes of
            # this one (all that the lookup below reads), the same values as the table's
            lines: dict[str, int] = {}
            _walk(self._root, "", lines, path)
        else:
            lines = self.lines
        while path:
            if path in lines:
                return lines[path]
            cut = max(path.rfind("."), path.rfind("["))
            if cut <= 0:
                break
            path = path[:cut]
        # a field missing at the top level: the document's first line (1 when empty)
        return lines.get(path, lines.get("", 1))

    def error(self, message: str, path: str) -> InputError:
        return InputError(message, path, self.name, self.line(path))

    def wrap(self, exc: InputError, path: str | None = None) -> InputError:
        """Give an :class:`InputError` raised deeper down this file's name and line."""
        full = exc.field if not path else (f"{path}.{exc.field}" if exc.field and not
                                            exc.field.startswith("[") else
                                            f"{path}{exc.field or ''}")
        return InputError(exc.message, full, self.name, exc.line or self.line(full or ""))


#: Largest magnitude of any number in a task, workcell or model file (in the file's
#: units): 1e12 m is beyond any workcell, and products of such numbers (squares of
#: lengths in inertias, forces) stay far from overflow, so no input reaches inf.
MAX_ABS = 1e12


def check_number(value, what: str = "a number") -> float:
    """``value`` as a finite float of magnitude at most :data:`MAX_ABS`.

    A boolean is not a number (``mass: true`` is refused, not read as 1); an integer too
    large for a float is out of range, not an ``OverflowError``. Raises ``ValueError``
    with the message (pydantic and :class:`Source` callers name the field).
    """
    if isinstance(value, bool):
        raise ValueError(f"expected {what}, got {value!r} (a boolean)")
    if isinstance(value, (int, float)):
        v = value
    else:
        try:
            v = float(value)
        except (TypeError, ValueError, OverflowError):
            raise ValueError(f"expected {what}, got {printable(repr(value), 60)}") from None
    try:
        v = float(v)
    except OverflowError:
        raise ValueError(f"number out of range (|x| <= {MAX_ABS:g})") from None
    if not math.isfinite(v):
        raise ValueError(f"non-finite number {v!r}")
    if abs(v) > MAX_ABS:
        raise ValueError(f"number {v:g} out of range (|x| <= {MAX_ABS:g})")
    return v


def _number_validator(v):
    if isinstance(v, bool):
        raise ValueError(f"expected a number, got {v!r} (a boolean)")
    return v


def _finite_validator(v: float) -> float:
    return check_number(v)


#: A pydantic field type: a finite number of bounded magnitude, not a boolean.
Number = Annotated[float, BeforeValidator(_number_validator), AfterValidator(_finite_validator)]


#: Longest robot or joint name (they make column names: ``robot1.q1``).
MAX_NAME = 64
#: Longest other name (task, workcell, object, obstacle, via point, model).
MAX_TITLE = 200


def check_name(value, column: bool = False) -> str:
    """A name from a file: text, not empty, no control character (newline, tab,
    terminal escape sequence), at most :data:`MAX_TITLE` characters. ``column``: the
    name prefixes column and array names (``robot1.q1`` in trajectory.csv, joints.npz),
    so it has at most :data:`MAX_NAME` characters and no ``.``, ``[`` or ``]``.
    Raises ``ValueError`` with the message."""
    limit = MAX_NAME if column else MAX_TITLE
    if not isinstance(value, str):
        raise ValueError(f"a name must be text, got {printable(repr(value), 60)}")
    if not value.strip():
        raise ValueError("a name must not be empty")
    if len(value) > limit:
        raise ValueError(f"a name of {len(value)} characters is too long (at most "
                         f"{limit})")
    bad = next((c for c in value if not c.isprintable()), None)
    if bad is not None:
        raise ValueError(f"a name must not contain control characters, got "
                         f"{printable(repr(value), 80)}")
    if column:
        bad = next((c for c in value if c in ".[]"), None)
        if bad is not None:
            raise ValueError(f"a robot name must not contain {bad!r} (it prefixes the "
                             f"column names, e.g. robot1.q1), got {printable(repr(value), 80)}")
    return value


def join(path: str, key) -> str:
    if isinstance(key, int):
        return f"{path}[{key}]"
    return f"{path}.{key}" if path else str(key)


def _walk(node, path: str, lines: dict[str, int], only: str | None = None):
    """The line of every path under ``node``; with ``only``, of the paths that are
    prefixes of it (as text: a subtree whose path is not one holds none), written in
    the same order, so with the same values as in the whole table."""
    lines.setdefault(path, node.start_mark.line + 1)
    if isinstance(node, yaml.MappingNode):
        for k, v in node.value:
            key = k.value if isinstance(k, yaml.ScalarNode) else "?"   # merge keys, ...
            p = join(path, key)
            if only is not None and not only.startswith(p):
                continue
            lines[p] = k.start_mark.line + 1
            _walk(v, p, lines, only)
    elif isinstance(node, yaml.SequenceNode):
        for i, v in enumerate(node.value):
            p = join(path, i)
            if only is None or only.startswith(p):
                _walk(v, p, lines, only)


#: Largest file read (bytes): task, workcell and model files are kilobytes; the limit is
#: checked before reading, so a huge or endless file (``/dev/zero``) costs nothing.
MAX_FILE_BYTES = 4 * 1024 * 1024
#: Deepest nesting of mappings and lists, in the text and through aliases (the task
#: format nests 8 deep).
MAX_DEPTH = 64
#: Most values (scalars, mappings, lists) a document may hold once its aliases are
#: expanded: bounds the work of a 300-byte "alias bomb" as much as of a flat 4 MB list.
MAX_NODES = 250_000
#: Longest integer literal (characters): larger ones cannot be a length, a time or a
#: count, and converting them costs time (or fails beyond 4300 digits).
MAX_INT_CHARS = 20

class _LimitError(yaml.MarkedYAMLError):
    """A document over one of the limits above (not a syntax error)."""


_BaseLoader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)   # libyaml when present: faster


def _kind_of(mode: int) -> str:
    for test, kind in ((stat.S_ISDIR, "a directory"), (stat.S_ISFIFO, "a FIFO (named pipe)"),
                       (stat.S_ISCHR, "a character device"), (stat.S_ISBLK, "a block device"),
                       (stat.S_ISSOCK, "a socket")):
        if test(mode):
            return kind
    return "not a regular file"


def read_bytes_file(path, max_bytes: int | None = None, what: str = "file") -> bytes:
    """The bytes of a regular file of at most ``max_bytes``; anything else is an InputError.

    Directories, FIFOs, devices and sockets are refused without blocking or reading
    (the file is opened non-blocking and checked with ``fstat`` before any read); so
    is a file larger than ``max_bytes``, before it is read. The error names the file.
    """
    max_bytes = MAX_FILE_BYTES if max_bytes is None else max_bytes
    name = os.fspath(path) if isinstance(path, (str, os.PathLike)) else str(path)
    if not isinstance(name, str):
        name = os.fsdecode(name)
    if "\0" in name:
        raise InputError("the file name contains a NUL byte", None, name)
    try:
        fd = os.open(name, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_CLOEXEC", 0))
    except FileNotFoundError:
        raise InputError("file not found", None, name) from None
    except IsADirectoryError:
        raise InputError("is a directory, not a file", None, name) from None
    except OSError as exc:
        raise InputError(f"cannot open the {what}: {exc.strerror or exc}", None, name) from None
    try:
        st = os.fstat(fd)
        if stat.S_ISDIR(st.st_mode):
            raise InputError("is a directory, not a file", None, name)
        if not stat.S_ISREG(st.st_mode):
            raise InputError(f"is {_kind_of(st.st_mode)}, not a regular file", None, name)
        if st.st_size > max_bytes:
            raise InputError(f"the {what} is {st.st_size} bytes, more than the limit of "
                             f"{max_bytes} bytes", None, name)
        chunks, total = [], 0
        while total <= max_bytes:      # a file that grows while read is still cut off
            chunk = os.read(fd, min(1 << 20, max_bytes + 1 - total))
            if not chunk:
                break
            chunks.append(chunk)
            total += len(chunk)
        if total > max_bytes:
            raise InputError(f"the {what} is more than the limit of {max_bytes} bytes",
                             None, name)
        return b"".join(chunks)
    except OSError as exc:
        raise InputError(f"cannot read the {what}: {exc.strerror or exc}", None, name) from None
    finally:
        os.close(fd)


def read_text_file(path, max_bytes: int | None = None, what: str = "file") -> str:
    """:func:`read_bytes_file` decoded as UTF-8; a bad byte is named with its line."""
    data = read_bytes_file(path, max_bytes, what)
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        line = data[:exc.start].count(b"\n") + 1
        raise InputError(f"not UTF-8 text: byte 0x{data[exc.start]:02x} cannot be decoded",
                         None, os.fspath(path), line) from None


def _check_events(text: str, Loader) -> bool:
    """Nesting depth and value count from the parser's event stream, before any tree is
    built (composing is recursive: a deep document would exhaust the stack). Returns
    whether the document has an alias."""
    depth = count = 0
    aliases = False
    for ev in yaml.parse(text, Loader=Loader):
        if ev.__class__ is yaml.AliasEvent:
            aliases = True
        if isinstance(ev, (yaml.MappingStartEvent, yaml.SequenceStartEvent)):
            depth += 1
            if depth > MAX_DEPTH:
                raise _LimitError(
                    None, None, f"nested more than {MAX_DEPTH} levels deep", ev.start_mark)
        elif isinstance(ev, (yaml.MappingEndEvent, yaml.SequenceEndEvent)):
            depth -= 1
        if isinstance(ev, yaml.NodeEvent):
            count += 1
            if count > MAX_NODES:
                raise _LimitError(
                    None, None, f"more than {MAX_NODES} values in one document",
                    ev.start_mark)
    return aliases


def _check_graph(root) -> None:
    """The node graph after aliases: no cycle (``a: &a [*a]``), at most :data:`MAX_DEPTH`
    deep and :data:`MAX_NODES` values once every alias is expanded. Iterative, with one
    visit per distinct node (an alias bomb is measured, never expanded)."""
    size: dict[int, int] = {}
    depth: dict[int, int] = {}
    on_path: set[int] = set()
    stack = [(root, False)]
    while stack:
        node, done = stack.pop()
        nid = id(node)
        kids = []
        if isinstance(node, yaml.SequenceNode):
            kids = node.value
        elif isinstance(node, yaml.MappingNode):
            kids = [n for kv in node.value for n in kv]
        if done:
            on_path.discard(nid)
            size[nid] = 1 + sum(size[id(k)] for k in kids)
            depth[nid] = 1 + max((depth[id(k)] for k in kids), default=0)
            if size[nid] > MAX_NODES:
                raise _LimitError(
                    None, None, f"more than {MAX_NODES} values once its aliases are "
                    "expanded", node.start_mark)
            if depth[nid] > MAX_DEPTH + 1:
                raise _LimitError(
                    None, None, f"nested more than {MAX_DEPTH} levels deep through aliases",
                    node.start_mark)
            continue
        if nid in size:
            continue
        if nid in on_path:
            raise _LimitError(None, None, "an alias refers to a value that contains "
                                       "it (a recursive alias)", node.start_mark)
        on_path.add(nid)
        stack.append((node, True))
        for k in kids:
            kid = id(k)
            if kid in on_path:
                raise _LimitError(None, None, "an alias refers to a value that "
                                           "contains it (a recursive alias)", k.start_mark)
            if kid not in size:
                stack.append((k, False))


class _SafeLoader(_BaseLoader):
    """The safe loader with the checks a task file needs: mapping keys are text and
    unique (PyYAML silently keeps the last of two), integers are bounded, and a value
    that cannot be read (``!!float abc``) is a YAML error at its line, not a crash."""

    def construct_object(self, node, deep=False):
        try:
            return super().construct_object(node, deep=deep)
        except yaml.YAMLError:
            raise
        except (ValueError, TypeError, AttributeError, OverflowError, KeyError,
                IndexError) as exc:
            raise yaml.constructor.ConstructorError(
                None, None, f"cannot read the value ({type(exc).__name__}: {exc})",
                node.start_mark) from None

    def construct_yaml_int(self, node):
        text = node.value
        if (text.__class__ is str and 0 < len(text) <= 18 and text.isdigit() and text.isascii()
                and (text[0] != "0" or len(text) == 1)):
            return int(text)        # plain decimal (a leading 0 is octal in YAML 1.1)
        text = str(text)
        if len(text.replace("_", "")) > MAX_INT_CHARS:
            raise _LimitError(
                None, None, f"integer of {len(text)} characters is out of range "
                f"(at most {MAX_INT_CHARS})", node.start_mark)
        value = super().construct_yaml_int(node)
        if abs(value) >= 2 ** 63:
            raise _LimitError(
                None, None, "integer out of range (|n| < 2^63)", node.start_mark)
        return value

    def construct_mapping(self, node, deep=False):
        seen = set()
        if isinstance(node, yaml.MappingNode):
            for k, _ in node.value:
                if k.tag == "tag:yaml.org,2002:merge":
                    continue        # `<<: *defaults`: merged by the base class
                key = self.construct_object(k, deep=deep)
                if not isinstance(key, str):
                    hint = (" (write it in quotes: yes/no/on/off are read as true/false)"
                            if isinstance(key, bool) else "")
                    shown = (f" {printable(repr(key), 60)}" if isinstance(k, yaml.ScalarNode)
                             else "")
                    raise yaml.constructor.ConstructorError(
                        None, None, f"a key must be text, got a {type(key).__name__}{shown}"
                        f"{hint}", k.start_mark)
                if key in seen:
                    raise yaml.constructor.ConstructorError(
                        None, None, f"duplicate key {printable(repr(key), 60)}", k.start_mark)
                seen.add(key)
        return super().construct_mapping(node, deep=deep)


    def resolve(self, kind, value, implicit):
        # The tag of a plain scalar depends on its text only (the safe loader has no path
        # resolvers): remembered for the short texts a file repeats (keys, units, 0, 1)
        if kind is yaml.ScalarNode and implicit[0] and len(value) <= 64:
            tag = _RESOLVED.get(value)
            if tag is None:
                tag = super().resolve(kind, value, implicit)
                if len(_RESOLVED) < 50_000:
                    _RESOLVED[value] = tag
            return tag
        return super().resolve(kind, value, implicit)


_SafeLoader.add_constructor("tag:yaml.org,2002:int", _SafeLoader.construct_yaml_int)
assert not _SafeLoader.yaml_path_resolvers      # resolve() above relies on it
_RESOLVED: dict[str, str] = {}


def parse_yaml(text: str, name: str):
    """Parse one YAML document safely; return ``(data, root node or None)``.

    Bounded work for any text: the nesting depth and the number of values (aliases
    expanded) are checked before the document is built; recursive aliases, non-text or
    duplicate keys and out-of-range integers are refused. Every problem is an
    :class:`InputError` naming ``name`` and the line.

    Most documents (no alias, at most :data:`FAST_CHARS` characters, the plain tags)
    are read in one pass (:func:`_parse_fast`); any other document, and every document
    with a problem, goes through the checked passes (:func:`_parse_checked`), which give
    the messages and lines.
    """
    if len(text) <= FAST_CHARS and "*" not in text and (
            _LIBYAML_NESTING_LIMIT or sum(map(text.count, "[{-:?")) <= FAST_CHARS_DEPTH):
        try:
            return _parse_fast(text)
        except _NotFast:
            pass
    return _parse_checked(text, name)


#: Longest text read in one pass (composing it in libyaml is bounded work: a few
#: hundred thousand nodes at most); its depth and value count are checked as it is built.
FAST_CHARS = 65_536
#: Without libyaml's own nesting limit, the one pass is taken only when the structure
#: characters bound the nesting (each level opens with one of ``[{-:?``) to this depth:
#: the composer in libyaml's binding recurses once per level.
FAST_CHARS_DEPTH = 1000


def _libyaml_limits_nesting() -> bool:
    """Whether the composer of the libyaml binding stops at a nesting limit of its own
    (libyaml 0.2.5+ refuses more than 1000 levels), tried once on a 1,001-deep list."""
    if _BaseLoader is yaml.SafeLoader:
        return False          # pure Python: RecursionError, caught
    loader = _BaseLoader("[" * 1001 + "]" * 1001)
    try:
        loader.get_single_node()
    except yaml.YAMLError:
        return True
    finally:
        loader.dispose()
    return False


_LIBYAML_NESTING_LIMIT = _libyaml_limits_nesting()


class _NotFast(Exception):
    """The document needs the checked passes (an alias, a rare tag, any problem)."""


_STR, _INT, _FLOAT, _BOOL, _NULL = (f"tag:yaml.org,2002:{t}" for t in
                                    ("str", "int", "float", "bool", "null"))
_SEQ, _MAP = "tag:yaml.org,2002:seq", "tag:yaml.org,2002:map"


def _parse_fast(text: str):
    """One composition (libyaml) and a direct construction of the plain tags, with the
    checks of :func:`_parse_checked`: nesting depth, text keys, no duplicate key,
    bounded integers. Raises :class:`_NotFast` for anything else (the caller then
    reads the document the checked way, which names the problem): a syntax error, an
    alias, a merge key, another tag, a limit."""
    loader = _SafeLoader(text)
    try:
        try:
            node = loader.get_single_node()
        except (yaml.YAMLError, RecursionError):
            raise _NotFast() from None
        if node is None:
            return None, None
        scalar = {_STR: None, _INT: loader.construct_yaml_int,
                  _FLOAT: loader.construct_yaml_float, _BOOL: loader.construct_yaml_bool,
                  _NULL: None}
        Scalar, Seq, Map = yaml.ScalarNode, yaml.SequenceNode, yaml.MappingNode
        count = [1]

        def build(n, depth):
            cls = n.__class__
            if cls is Scalar:
                tag = n.tag
                if tag == _STR:
                    return n.value
                if tag not in scalar:
                    raise _NotFast()
                f = scalar[tag]
                return None if f is None else f(n)
            if depth >= MAX_DEPTH:
                raise _NotFast()
            count[0] += len(n.value) * (2 if cls is Map else 1)
            if count[0] > MAX_NODES:
                raise _NotFast()
            if cls is Seq and n.tag == _SEQ:
                return [build(c, depth + 1) for c in n.value]
            if cls is not Map or n.tag != _MAP:
                raise _NotFast()
            out = {}
            for k, v in n.value:
                if k.__class__ is not Scalar or k.tag != _STR or k.value in out:
                    raise _NotFast()        # merge keys and non-text keys are tagged
                out[k.value] = build(v, depth + 1)
            return out

        try:
            return build(node, 0), node
        except (yaml.YAMLError, ValueError, TypeError, AttributeError, OverflowError,
                KeyError, IndexError, RecursionError):
            raise _NotFast() from None
    finally:
        loader.dispose()


def _parse_checked(text: str, name: str):
    """:func:`parse_yaml` in three passes: the event pass for depth and size, the
    composition with the alias-graph check, the construction. Every problem is an
    :class:`InputError` naming ``name`` and the line."""
    try:
        aliases = _check_events(text, _SafeLoader)
        loader = _SafeLoader(text)
        try:
            node = loader.get_single_node()
            if node is None:
                return None, None
            if aliases:         # without one the nodes form a tree the events measured
                _check_graph(node)
            data = loader.construct_document(node)
        finally:
            loader.dispose()
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        line = mark.line + 1 if mark is not None else None
        problem = exc.problem or exc.context or "invalid YAML"
        kind = "YAML error" if isinstance(exc, _LimitError) else "YAML syntax error"
        raise InputError(f"{kind}: {problem}", None, name, line) from None
    except yaml.reader.ReaderError as exc:
        line = text[:max(exc.position, 0)].count("\n") + 1 if isinstance(
            exc.position, int) else None
        ch = exc.character
        code = ord(ch) if isinstance(ch, str) and len(ch) == 1 else ch
        what = f"#x{code:04x}" if isinstance(code, int) else repr(ch)
        raise InputError(f"YAML error: the character {what} is not allowed in YAML text",
                         None, name, line) from None
    except yaml.YAMLError as exc:
        raise InputError(f"YAML error: {exc}", None, name) from None
    except RecursionError:   # cannot happen after the checks; never a traceback
        raise InputError(f"YAML error: nested too deeply (limit {MAX_DEPTH})", None,
                         name) from None
    return data, node


def load_yaml_text(text: str, name: str, base_dir: Path | None = None):
    """Parse YAML text; return ``(data, Source)``. Every problem is an :class:`InputError`."""
    if len(text) > MAX_FILE_BYTES:
        raise InputError(f"the text is {len(text)} characters, more than the limit of "
                         f"{MAX_FILE_BYTES}", None, name)
    data, node = parse_yaml(text, name)
    return data, Source(name=name, base_dir=base_dir, root=node)


def load_yaml(path) -> tuple[object, Source]:
    """Read and parse a YAML file: a regular file of at most :data:`MAX_FILE_BYTES`
    (:func:`read_text_file`); every problem is an :class:`InputError` naming the file."""
    text = read_text_file(path)
    p = Path(path)
    try:
        base = p.resolve().parent
    except (OSError, RuntimeError):
        base = p.parent
    return load_yaml_text(text, str(path), base)


_UNION_TAG = re.compile(r"^[a-z][a-z-]*\[.*\]$")


def pydantic_to_input_error(exc, source: Source, prefix: str = "") -> InputError:
    """Turn the first error of a pydantic ``ValidationError`` into a one-line InputError."""
    errors = exc.errors()
    # A misspelt key shows up twice: as an unknown key and as a missing one. Name the
    # unknown (misspelt) key, which is what the user wrote.
    err = next((e for e in errors if e.get("type") == "extra_forbidden"), errors[0])
    path = prefix
    for part in err.get("loc", ()):
        if (err.get("type") != "extra_forbidden" and isinstance(part, str)
                and _UNION_TAG.match(part)):
            continue      # a union member's tag ("list[float]"), not a field of the file
        path = join(path, part)
    msg = err.get("msg", "invalid value")
    if err.get("type") == "missing":
        msg = "missing required field"
    elif err.get("type") == "extra_forbidden":
        msg = "unknown field (check the spelling; see docs/task-format.md)"
    elif not msg.startswith("Value error, "):    # a validator's message names the value
        value = err.get("input")
        if value is not None and not isinstance(value, (dict, list)):
            msg = f"{msg} (got {printable(repr(value), 80)})"
    # Custom validators raise InputError wrapped in a ValueError: keep their text.
    ctx = err.get("ctx") or {}
    inner = ctx.get("error")
    if isinstance(inner, InputError):
        sub = inner.field
        if sub:
            path = join(path, sub) if not sub.startswith("[") else f"{path}{sub}"
        msg = inner.message
    elif msg.startswith("Value error, "):
        msg = msg[len("Value error, "):]
    return source.error(msg, path)
