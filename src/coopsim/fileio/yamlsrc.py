"""YAML loading that remembers where each value was written.

:func:`load_yaml` returns the plain data and a :class:`Source` that maps dotted
field paths (``robots[0].base``) to 1-based line numbers, so that errors found later
(by a schema, by a rotation check) can name the file, the field and the line.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import yaml

from coopsim.errors import InputError


@dataclass
class Source:
    """Where a loaded document came from and the line of each field path."""

    name: str
    lines: dict[str, int] = field(default_factory=dict)
    base_dir: Path | None = None

    def line(self, path: str) -> int | None:
        """Line of ``path`` or of its nearest written parent."""
        while path:
            if path in self.lines:
                return self.lines[path]
            cut = max(path.rfind("."), path.rfind("["))
            if cut <= 0:
                break
            path = path[:cut]
        return self.lines.get(path)

    def error(self, message: str, path: str) -> InputError:
        return InputError(message, path, self.name, self.line(path))

    def wrap(self, exc: InputError, path: str | None = None) -> InputError:
        """Give an :class:`InputError` raised deeper down this file's name and line."""
        full = exc.field if not path else (f"{path}.{exc.field}" if exc.field and not
                                            exc.field.startswith("[") else
                                            f"{path}{exc.field or ''}")
        return InputError(exc.message, full, self.name, exc.line or self.line(full or ""))


def join(path: str, key) -> str:
    if isinstance(key, int):
        return f"{path}[{key}]"
    return f"{path}.{key}" if path else str(key)


def _walk(node, path: str, lines: dict[str, int]):
    lines.setdefault(path, node.start_mark.line + 1)
    if isinstance(node, yaml.MappingNode):
        for k, v in node.value:
            key = k.value
            lines[join(path, key)] = k.start_mark.line + 1
            _walk(v, join(path, key), lines)
    elif isinstance(node, yaml.SequenceNode):
        for i, v in enumerate(node.value):
            _walk(v, join(path, i), lines)


class _UniqueKeyLoader(yaml.SafeLoader):
    """SafeLoader that rejects duplicate keys (PyYAML silently keeps the last one)."""

    def construct_mapping(self, node, deep=False):
        seen = set()
        for k, _ in node.value:
            key = self.construct_object(k, deep=deep)
            if key in seen:
                raise yaml.constructor.ConstructorError(
                    None, None, f"duplicate key {key!r}", k.start_mark)
            seen.add(key)
        return super().construct_mapping(node, deep=deep)


def load_yaml_text(text: str, name: str, base_dir: Path | None = None):
    """Parse YAML text; return ``(data, Source)``. Syntax errors become :class:`InputError`."""
    try:
        node = yaml.compose(text, Loader=_UniqueKeyLoader)
        loader = _UniqueKeyLoader(text)
        try:
            data = loader.get_single_data()
        finally:
            loader.dispose()
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        line = mark.line + 1 if mark is not None else None
        problem = exc.problem or exc.context or "invalid YAML"
        raise InputError(f"YAML syntax error: {problem}", None, name, line) from None
    except yaml.YAMLError as exc:
        raise InputError(f"YAML error: {exc}", None, name) from None
    lines: dict[str, int] = {}
    if node is not None:
        _walk(node, "", lines)
    return data, Source(name=name, lines=lines, base_dir=base_dir)


def load_yaml(path) -> tuple[object, Source]:
    """Read and parse a YAML file; missing or unreadable files are :class:`InputError`."""
    p = Path(path)
    try:
        text = p.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise InputError("file not found", None, str(path)) from None
    except IsADirectoryError:
        raise InputError("is a directory, not a file", None, str(path)) from None
    except (OSError, UnicodeDecodeError) as exc:
        raise InputError(f"cannot read file: {exc}", None, str(path)) from None
    return load_yaml_text(text, str(path), p.resolve().parent)


def pydantic_to_input_error(exc, source: Source, prefix: str = "") -> InputError:
    """Turn the first error of a pydantic ``ValidationError`` into a one-line InputError."""
    errors = exc.errors()
    # A misspelt key shows up twice: as an unknown key and as a missing one. Name the
    # unknown (misspelt) key, which is what the user wrote.
    err = next((e for e in errors if e.get("type") == "extra_forbidden"), errors[0])
    path = prefix
    for part in err.get("loc", ()):
        path = join(path, part)
    msg = err.get("msg", "invalid value")
    if err.get("type") == "missing":
        msg = "missing required field"
    elif err.get("type") == "extra_forbidden":
        msg = "unknown field (check the spelling; see docs/task-format.md)"
    else:
        value = err.get("input")
        if value is not None and not isinstance(value, (dict, list)):
            msg = f"{msg} (got {value!r})"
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
