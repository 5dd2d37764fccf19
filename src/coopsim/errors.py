"""Exception types shared by every layer.

:class:`InputError` is raised for anything wrong with user input (files,
arrays passed to the API). Its message is a single line naming the source (file),
the field path and what was wrong, so that the CLI can print it as is and exit 2.
"""

from __future__ import annotations

#: Longest part (file name, field path, message) an error prints; longer ones are cut.
MAX_PART = 240


def printable(text, limit: int | None = MAX_PART) -> str:
    """``text`` safe to print on a terminal, on one line.

    Control characters (newlines, tabs, ANSI/OSC escape sequences, C1 controls, DEL) are
    written as Python escapes (``\\n``, ``\\x1b``), so no input can move the cursor,
    recolour the terminal or split a message; text longer than ``limit`` characters is
    cut, saying how much was left out.
    """
    text = str(text)
    if limit is not None and len(text) > limit:
        text = f"{text[:limit]}... ({len(text) - limit} more characters)"
    if text.isprintable():
        return text
    return "".join(c if c.isprintable() else repr(c)[1:-1] for c in text)


class CoopsimError(Exception):
    """Base class of coopsim's own errors."""


class InputError(CoopsimError, ValueError):
    """Bad input: names where (file, field, line) and what was wrong.

    Parameters
    ----------
    message : str
        What was wrong, e.g. ``"determinant -1.000: a reflection, not a rotation"``.
    field : str, optional
        Dotted field path, e.g. ``"robots[0].base"``.
    source : str, optional
        File name the value came from.
    line : int, optional
        1-based line number in the source file, when known.
    """

    def __init__(self, message: str, field: str | None = None,
                 source: str | None = None, line: int | None = None):
        self.message = message
        self.field = field
        self.source = source
        self.line = line
        super().__init__(self._format())

    def _format(self) -> str:
        where = []
        if self.source:
            src = printable(self.source)
            where.append(f"{src}:{self.line}" if self.line else src)
        if self.field:
            where.append(printable(self.field))
        # always one line, and nothing a terminal would act on
        text = printable(" ".join(str(self.message).split()), 4 * MAX_PART)
        return f"{': '.join(where)}: {text}" if where else text

    def with_context(self, field: str | None = None, source: str | None = None,
                     line: int | None = None, prefix_field: bool = True) -> "InputError":
        """Return a copy with more context; a given field is prefixed to the existing one."""
        new_field = self.field
        if field:
            if self.field and prefix_field:
                sep = "" if self.field.startswith("[") else "."
                new_field = f"{field}{sep}{self.field}"
            else:
                new_field = field
        return InputError(self.message, new_field, source or self.source, line or self.line)

    def __reduce__(self):
        return (InputError, (self.message, self.field, self.source, self.line))


class InfeasibleError(CoopsimError):
    """A motion no timing can make feasible (a pose out of reach, a singularity where
    the joint speeds needed are unbounded, a static torque over its limit): the reason
    as one line. The CLI prints it and exits 1 (infeasible), writing no plan."""
