"""Path tests that answer False, not an error, for names the system refuses.

``Path.exists()`` and ``Path.is_file()`` raise for a name too long for the file system
(``ENAMETOOLONG``), a NUL byte or a folder one may not look into; for a file named in a
task, model or URDF file such a name is one that is not there, and the caller's message
(the file, the line, the field) says so.
"""

from __future__ import annotations

from pathlib import Path


def exists(p) -> bool:
    """``Path(p).exists()``, False where the system refuses the name."""
    try:
        return Path(p).exists()
    except (OSError, ValueError):
        return False


def is_file(p) -> bool:
    """``Path(p).is_file()``, False where the system refuses the name."""
    try:
        return Path(p).is_file()
    except (OSError, ValueError):
        return False
