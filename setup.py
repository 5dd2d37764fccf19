"""Build of coopsim's optional compiled kernels (everything else is in pyproject.toml).

The extension is optional: without a C compiler the install still succeeds and coopsim
runs its numpy kernels (``coopsim._native.available()`` says which are in use).
"""

import os
import platform
import sys
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.sdist import sdist

NATIVE = Path("src/coopsim/_native")

# glibc's vector maths (libmvec) exists on x86-64 Linux; elsewhere the loops call the
# scalar libm (simd_math.h announces the vector variants on x86-64 only).
LIBS = ["m"]
if sys.platform.startswith("linux") and platform.machine() in ("x86_64", "AMD64") \
        and platform.libc_ver()[0] == "glibc":
    LIBS.insert(0, "mvec")

# Linux linkers strip the symbol tables (-s): the library is called through ctypes by
# its exported names only, which stay; COOPSIM_NO_STRIP=1 keeps them for debugging.
LINK_ARGS = ["-s"] if sys.platform.startswith("linux") and not os.environ.get(
    "COOPSIM_NO_STRIP") else []




class Sdist(sdist):
    """sdist that keeps the repository's ``examples`` link (to ``src/coopsim/examples``, the
    one copy of the example files) as a link instead of copying the files a second time."""

    def make_release_tree(self, base_dir, files):
        super().make_release_tree(base_dir, [f for f in files
                                             if not f.replace(os.sep, "/").startswith("examples/")])
        link = os.path.join(base_dir, "examples")
        if os.path.islink("examples") and not os.path.lexists(link):
            os.symlink(os.readlink("examples"), link)


setup(
    cmdclass={"sdist": Sdist},
    ext_modules=[
        Extension(
            "coopsim._native._kernels",
            sources=sorted(str(p) for p in NATIVE.glob("*.c")),
            depends=sorted(str(p) for p in NATIVE.glob("*.h")),
            # -fno-math-errno lets loops call libmvec's vector sin/cos/atan2 (see
            # simd_math.h); no -ffast-math: NaN, Inf and the order of sums are kept.
            extra_compile_args=["-O3", "-std=c11", "-fno-math-errno", "-fopenmp-simd",
                                "-Wall", "-Wno-unknown-pragmas",
                                # no fused multiply-adds where the C would round twice:
                                # interf.c gives numpy's bits (its tests compare them)
                                "-ffp-contract=off"],
            libraries=LIBS,
            extra_link_args=LINK_ARGS,
            optional=True,
        )
    ],
)
