"""What a user installs: the sdist is the whole project, the wheel only the package (no C
sources, a stripped library), the licence is shipped, the package is typed, and the
``coopsim`` command starts without loading numpy."""

import os
import struct
import subprocess
import sys
import tarfile
import zipfile
from pathlib import Path

import pytest

import coopsim

ROOT = Path(__file__).resolve().parents[2]
PKG = Path(coopsim.__file__).resolve().parent


def _build(kind: str, src: Path, outdir: Path, env=None) -> Path:
    pytest.importorskip("build")
    r = subprocess.run([sys.executable, "-m", "build", f"--{kind}", "--no-isolation",
                        "--outdir", str(outdir), str(src)], capture_output=True, text=True,
                       env=env, cwd=src)
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    (found,) = outdir.glob("*.tar.gz" if kind == "sdist" else "*.whl")
    return found


@pytest.fixture(scope="module")
def dists(tmp_path_factory):
    """The sdist built from the repository, and a wheel built from that sdist (so the
    sdist is proven complete enough to build); the wheel without a C compiler (CC=false:
    the optional kernels are skipped), which keeps the test fast."""
    if not (ROOT / "pyproject.toml").is_file() or not (ROOT / "setup.py").is_file():
        pytest.skip("not a source checkout")
    tmp = tmp_path_factory.mktemp("dist")
    sdist = _build("sdist", ROOT, tmp / "sdist")
    with tarfile.open(sdist) as tf:
        tf.extractall(tmp / "unpacked", filter="tar")
    (src,) = (tmp / "unpacked").iterdir()
    wheel = _build("wheel", src, tmp / "wheel", env={**os.environ, "CC": "false"})
    return sdist, wheel


def test_licence_file_is_mit_and_pyproject_names_it():
    text = (ROOT / "LICENSE").read_text()
    assert text.startswith("MIT License")
    assert "coopsim developers" in text
    assert "THE SOFTWARE IS PROVIDED \"AS IS\"" in text
    pp = (ROOT / "pyproject.toml").read_text()
    assert 'license = "MIT"' in pp and 'license-files = ["LICENSE"]' in pp


def test_package_is_marked_typed():
    assert (PKG / "py.typed").is_file()


def test_sdist_is_the_whole_project(dists):
    sdist, _ = dists
    with tarfile.open(sdist) as tf:
        members = {m.name.split("/", 1)[1]: m for m in tf.getmembers() if "/" in m.name}
    names = set(members)
    for need in ("LICENSE", "README.md", "BENCHMARKS.md", "Makefile", "setup.py",
                 "pyproject.toml", "docs/task-format.md", "docs/architecture.md",
                 "docs/trajectories.md", "viewer/src/main.js", "viewer/package.json",
                 "viewer/package-lock.json", "viewer/build.mjs", "viewer/README.md",
                 "src/coopsim/_native/fk.c", "src/coopsim/py.typed",
                 "src/coopsim/viz/assets/viewer.bundle.js", "tests/data/two_rhinos.yaml",
                 "tests/packaging/test_packaging.py", "benchmarks/run_all.py",
                 "src/coopsim/examples/paper_example1.yaml"):
        assert need in names, need
    # every tracked test and doc is there
    tracked = subprocess.run(["git", "-C", str(ROOT), "ls-files", "tests", "docs", "viewer"],
                             capture_output=True, text=True).stdout.split()
    for path in tracked:
        assert path in names, path
    # the README's relative links resolve inside the sdist
    import re
    for link in re.findall(r"\]\(([^)#:]+)\)", (ROOT / "README.md").read_text()):
        assert link.rstrip("/") in names, link
    # examples/ stays a link to the package's copy, the files are not stored twice
    assert members["examples"].issym() and members["examples"].linkname == "src/coopsim/examples"
    assert not any(n.startswith("examples/") for n in names)
    assert not any("node_modules" in n or n.endswith((".so", ".pyc")) or "__pycache__" in n
                   for n in names)


def test_wheel_holds_the_package_without_c_sources(dists):
    _, wheel = dists
    with zipfile.ZipFile(wheel) as zf:
        names = zf.namelist()
    assert not [n for n in names if n.endswith((".c", ".h"))]
    assert not [n for n in names if n.startswith(("tests/", "docs/", "viewer/", "benchmarks/"))]
    for need in ("coopsim/py.typed", "coopsim/examples/paper_example1.yaml",
                 "coopsim/examples/three_robots.yaml", "coopsim/robots/models/puma560.yaml",
                 "coopsim/viz/assets/viewer.bundle.js", "coopsim/viz/assets/template.html",
                 "coopsim/cli/main.py"):
        assert need in names, need
    assert any(n.endswith(".dist-info/licenses/LICENSE") for n in names)


def _elf_section_names(path: Path) -> set[str]:
    """Section names of a 64-bit little-endian ELF file (read from its header table)."""
    data = path.read_bytes()
    assert data[:4] == b"\x7fELF" and data[4] == 2 and data[5] == 1
    shoff, = struct.unpack_from("<Q", data, 0x28)
    shentsize, shnum, shstrndx = struct.unpack_from("<HHH", data, 0x3A)
    def section(i):
        return struct.unpack_from("<IIQQQQ", data, shoff + i * shentsize)
    _, _, _, _, str_off, str_size = section(shstrndx)
    strtab = data[str_off:str_off + str_size]
    names = set()
    for i in range(shnum):
        name_off = section(i)[0]
        names.add(strtab[name_off:strtab.index(b"\0", name_off)].decode())
    return names


def test_compiled_kernels_are_stripped_but_keep_their_exports():
    try:
        from coopsim._native import KERNELS, _kernels
    except ImportError:
        pytest.skip("compiled kernels not built")
    so = Path(_kernels.__file__)
    if sys.platform != "linux" or os.environ.get("COOPSIM_NO_STRIP"):
        pytest.skip("stripping is done on Linux only")
    sections = _elf_section_names(so)
    assert ".symtab" not in sections and ".debug_info" not in sections
    assert ".dynsym" in sections
    import ctypes
    lib = ctypes.CDLL(str(so))
    for name in KERNELS:
        assert hasattr(lib, name)


def test_version_starts_without_numpy_rich_or_the_api():
    code = ("import sys; from coopsim.cli.main import main; rc = main(['--version']); "
            "bad = [m for m in ('numpy', 'rich', 'scipy', 'pydantic', 'yaml', 'matplotlib', "
            "'coopsim.planning', 'coopsim.fileio') if m in sys.modules]; "
            "print('LOADED', bad); sys.exit(rc)")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert r.stdout.startswith(f"coopsim {coopsim.__version__} (")
    assert "LOADED []" in r.stdout


def test_the_lazy_api_resolves_every_name():
    import importlib
    fresh = importlib.reload(coopsim)
    for name in fresh.__all__:
        assert getattr(fresh, name) is not None, name
    assert set(fresh.__all__) <= set(dir(fresh))
    with pytest.raises(AttributeError):
        fresh.no_such_thing  # noqa: B018
