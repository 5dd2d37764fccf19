"""The shipped example task files: list them, copy them, find one by its name.

The examples are package data (``coopsim/examples/*.yaml``; the repository's
``examples/`` is a symbolic link to that folder, so there is one copy). After a plain
``pip install`` they are reachable by name: ``coopsim run paper_example1`` (or
``paper_example1.yaml``) uses the shipped file when no such file exists in the current
folder, and ``coopsim examples --copy DIR`` copies them for editing.
"""

from __future__ import annotations

import shutil
from pathlib import Path

from coopsim.errors import InputError

EXAMPLES_DIR = Path(__file__).resolve().parent.parent / "examples"


def example_file(name: str) -> Path:
    """Path of the shipped example ``name`` (``"paper_example1"`` or with ``.yaml``).

    Raises
    ------
    InputError
        No shipped example has that name (the message lists them).
    """
    p = shipped_example(str(name))
    if p is None:
        raise InputError(f"no shipped example {name!r}; "
                         + ", ".join(f.stem for f in example_files()), "example")
    return p


def example_files() -> list[Path]:
    """The shipped example task files, sorted by name."""
    return sorted(EXAMPLES_DIR.glob("*.yaml"))


def example_summary(path: Path) -> str:
    """The first paragraph of the file's leading comment, on one line."""
    words = []
    for line in path.read_text(encoding="utf-8").splitlines():
        if not line.startswith("#"):
            break
        text = line.lstrip("#").strip()
        if not text:
            if words:
                break
            continue
        words.append(text)
    return " ".join(words)


def shipped_example(name: str) -> Path | None:
    """The shipped example called ``name`` (with or without ``.yaml``), or None."""
    stem = name[:-5] if name.endswith(".yaml") else name
    if not stem or "/" in stem or "\\" in stem or stem.startswith("."):
        return None
    p = EXAMPLES_DIR / f"{stem}.yaml"
    return p if p.is_file() else None


def resolve_task_file(arg: str) -> str:
    """``arg`` if it names an existing file, else the shipped example of that name.

    A file in the current folder always wins over a shipped example of the same name;
    when neither exists, ``arg`` is returned unchanged (the loader then reports it as
    not found, and :func:`not_found_hint` adds the example names).
    """
    if Path(arg).exists():
        return arg
    p = shipped_example(arg) if Path(arg).name == arg else None
    return str(p) if p is not None else arg


def not_found_hint() -> str:
    names = ", ".join(p.stem for p in example_files())
    return f"shipped examples (coopsim examples): {names}"


def copy_examples(dest, overwrite: bool = False) -> list[Path]:
    """Copy every shipped example into folder ``dest`` (created if missing).

    Raises
    ------
    InputError
        A file of that name already exists in ``dest`` (and ``overwrite`` is False); no
        file is copied then.
    OSError
        ``dest`` cannot be created or written.
    """
    dest = Path(dest)
    files = example_files()
    # folders the examples refer to (e.g. meshes/) are copied with them
    folders = sorted(p for p in EXAMPLES_DIR.iterdir()
                     if p.is_dir() and not p.name.startswith((".", "__")))
    if not overwrite:
        there = [p.name for p in files + folders if (dest / p.name).exists()]
        if there:
            raise InputError(f"{', '.join(there)} already there; nothing copied (use "
                             "--force to overwrite)", None, str(dest))
    try:
        dest.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise OSError(exc.errno, exc.strerror or str(exc), str(dest)) from None
    done = []
    for p in files:
        target = dest / p.name
        if target.resolve() == p.resolve():       # copying the shipped folder onto itself
            done.append(target)
            continue
        shutil.copyfile(p, target)
        done.append(target)
    for p in folders:
        if (dest / p.name).resolve() != p.resolve():
            # without the bytecode an installed package has beside its scripts
            shutil.copytree(p, dest / p.name, dirs_exist_ok=True,
                            ignore=shutil.ignore_patterns("__pycache__", "*.pyc"))
    return done
