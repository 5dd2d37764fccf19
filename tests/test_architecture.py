"""The layer table of docs/architecture.md holds for the source: every import of every
module (top-level, inside functions, under ``if TYPE_CHECKING``) goes to the same layer
or to a layer listed before it, and no modules import each other in a circle.

The layers are read from the page's table (the ``folder`` column, in order), so the page
and this test cannot disagree; the few upward imports the page names as exceptions are
listed here too and must be named on the page.
"""

from __future__ import annotations

import ast
import functools
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
SRC = ROOT / "src" / "coopsim"
DOC = ROOT / "docs" / "architecture.md"

# Upward imports kept for existing import paths, made on first use only (inside a
# function); docs/architecture.md names each of them (checked below).
EXCEPTIONS = {
    ("coopsim.robots", "coopsim.fileio.model_file"),   # coopsim.robots.load_model / builtin_models
    ("coopsim.planning.planner", "coopsim.pipeline"),  # coopsim.planning.planner.plan_task
}


def module_name(path: Path) -> str:
    parts = list(path.relative_to(SRC.parent).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


#: Package data, no layer: the example task files and meshes (and the script that
#: made the meshes, which imports nothing of coopsim; checked below).
DATA = "coopsim.examples"


def all_modules(data: bool = False) -> dict[str, Path]:
    mods = {module_name(p): p for p in sorted(SRC.rglob("*.py"))}
    return {m: p for m, p in mods.items() if data == (m == DATA or m.startswith(DATA + "."))}


def _is_module(name: str, modules) -> bool:
    return name in modules


def imports_of(mod: str, path: Path, modules) -> set[str]:
    """The coopsim modules ``mod`` imports (``from pkg import sub`` counts as ``pkg.sub``)."""
    tree = ast.parse(path.read_text(encoding="utf-8"), str(path))
    is_pkg = path.name == "__init__.py"
    package = mod if is_pkg else mod.rpartition(".")[0]
    out: set[str] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for alias in node.names:
                if alias.name.split(".")[0] == "coopsim":
                    out.add(alias.name)
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")
                if node.level > 1:
                    base = base[: len(base) - (node.level - 1)]
                target = ".".join(base + ([node.module] if node.module else []))
            else:
                target = node.module or ""
            if target.split(".")[0] != "coopsim":
                continue
            subs = [f"{target}.{a.name}" for a in node.names if f"{target}.{a.name}" in modules]
            out.update(subs)
            if len(subs) < len(node.names):
                out.add(target)
        elif (isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute)
              and node.func.attr == "import_module" and node.args
              and isinstance(node.args[0], ast.Constant)
              and str(node.args[0].value).startswith("coopsim")):
            out.add(node.args[0].value)
    out.discard(mod)
    return out


def layer_table() -> list[list[str]]:
    """The ``folder`` cells of the page's layer table, in order: per layer the folders
    (``robots``) and single-file modules (``errors``) it owns."""
    rows = []
    in_table = False
    for line in DOC.read_text(encoding="utf-8").splitlines():
        if line.startswith("| layer | folder |"):
            in_table = True
            continue
        if in_table:
            if not line.startswith("|"):
                break
            cells = [c.strip() for c in line.strip().strip("|").split("|")]
            if set(cells[0]) <= {"-", " "}:
                continue
            names = re.findall(r"`([^`]+)`", cells[1])
            rows.append([n.rstrip("/").removesuffix(".py") for n in names])
    return rows


def layer_of(mod: str, table) -> int:
    parts = mod.split(".")
    key = "__init__" if len(parts) == 1 else parts[1]
    for i, names in enumerate(table):
        if key in names:
            return i
    raise AssertionError(f"{mod}: its folder or file is in no row of the layer table "
                         f"in docs/architecture.md")


@functools.cache
def graph():
    modules = all_modules()
    return {m: imports_of(m, p, modules) for m, p in modules.items()}


def test_every_module_has_a_layer():
    table = layer_table()
    assert len(table) >= 10, "the layer table of docs/architecture.md was not found"
    for mod in all_modules():
        layer_of(mod, table)
    # no folder or file in two rows
    names = [n for row in table for n in row]
    assert len(names) == len(set(names))


def test_package_data_imports_no_coopsim_module():
    data = all_modules(data=True)
    modules = set(all_modules()) | set(data)
    for mod, path in data.items():
        assert not imports_of(mod, path, modules), mod


def test_imports_follow_the_layer_table():
    table = layer_table()
    bad = []
    for mod, targets in graph().items():
        for target in sorted(targets):
            if (mod, target) in EXCEPTIONS:
                continue
            if layer_of(target, table) > layer_of(mod, table):
                bad.append(f"{mod} imports {target} (a layer below it in docs/architecture.md)")
    assert not bad, "\n".join(bad)


def test_no_import_circles():
    g = {m: {t for t in ts if (m, t) not in EXCEPTIONS} for m, ts in graph().items()}
    # Tarjan's strongly connected components
    index, low, stack, on, comps = {}, {}, [], set(), []

    def visit(v):
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in g.get(v, ()):
            if w not in g:
                continue
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                comps.append(sorted(comp))

    for v in sorted(g):
        if v not in index:
            visit(v)
    assert not comps, "import circles: " + "; ".join(" <-> ".join(c) for c in comps)


def test_exceptions_are_named_on_the_page():
    text = DOC.read_text(encoding="utf-8")
    g = graph()
    for mod, target in EXCEPTIONS:
        assert target in g[mod], f"exception {mod} -> {target} no longer exists: drop it"
        short = lambda m: m.removeprefix("coopsim.")  # noqa: E731
        assert f"`{short(mod)}`" in text and f"`{short(target)}`" in text, (mod, target)


def test_the_checker_sees_imports_inside_functions(tmp_path):
    # the parser is what makes the other tests able to fail: check it on known text
    modules = {"coopsim.a", "coopsim.a.b", "coopsim.c"}
    p = tmp_path / "x.py"
    p.write_text("import numpy\n"
                 "def f():\n"
                 "    from coopsim.a import b, name\n"
                 "    import coopsim.c\n")
    assert imports_of("coopsim.x", p, modules) == {"coopsim.a.b", "coopsim.a", "coopsim.c"}


@pytest.mark.parametrize("mod", ["coopsim.planning.planner", "coopsim.robots.kinematics"])
def test_known_modules_have_imports(mod):
    assert graph()[mod], mod
