"""What every command shares: the exit status codes and the output-folder check
(``main.py`` and ``search.py`` both import this module; it imports neither)."""

from __future__ import annotations

from typing import TYPE_CHECKING

if TYPE_CHECKING:  # pathlib is imported only when a command needs it
    from pathlib import Path

#: Exit status: 0 feasible, 1 planned but infeasible, 2 bad input, 3 internal error.
EXIT_OK, EXIT_INFEASIBLE, EXIT_BAD_INPUT, EXIT_INTERNAL = 0, 1, 2, 3


def ensure_writable_dir(out: Path) -> list:
    """Create ``out`` (and its parents) and check a file can be created in it.

    Returns the folders this call created, ``out`` first (empty when ``out`` existed):
    on an error before anything is written, :func:`remove_created` takes them away.

    Raises
    ------
    OSError
        Naming ``out``: it cannot be created, is not a folder, or is not writable.
    """
    from pathlib import Path

    for folder in (Path(out), *Path(out).parents):   # the first that exists
        if folder.exists() or folder.is_symlink():
            break
    if folder.exists() and not folder.is_dir():
        raise NotADirectoryError(20, "the output folder is a file" if folder == Path(out)
                                 else f"a file is in the way of the output folder {out}",
                                 str(folder))
    created = []                      # the folders before the first that exists
    for f in (Path(out), *Path(out).parents):
        if f == folder:
            break
        created.append(f)
    try:
        out.mkdir(parents=True, exist_ok=True)
        if not out.is_dir():
            raise NotADirectoryError(20, "not a folder", str(out))
        # os.access says nothing of read-only mounts: really create a file
        import tempfile

        with tempfile.TemporaryFile(dir=out):
            pass
    except OSError as exc:
        remove_created(created)
        raise OSError(exc.errno, exc.strerror or str(exc), str(out)) from None
    return created


def remove_created(created) -> None:
    """Remove the folders :func:`ensure_writable_dir` created (``out`` first, then its
    new parents), each only if it is still empty: an input error found after the
    folder was made leaves nothing behind."""
    for folder in created:
        try:
            folder.rmdir()
        except OSError:     # not empty (or already gone): leave it and its parents
            break
