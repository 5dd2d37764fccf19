"""Build of coopsim's optional compiled kernels (everything else is in pyproject.toml).

The extension is optional: without a C compiler the install still succeeds and coopsim
runs its numpy kernels (``coopsim._native.available()`` says which are in use).
"""

import platform
import sys
from pathlib import Path

from setuptools import Extension, setup

NATIVE = Path("src/coopsim/_native")

# glibc's vector maths (libmvec) exists on x86-64 Linux; elsewhere the loops call the
# scalar libm (simd_math.h announces the vector variants on x86-64 only).
LIBS = ["m"]
if sys.platform.startswith("linux") and platform.machine() in ("x86_64", "AMD64") \
        and platform.libc_ver()[0] == "glibc":
    LIBS.insert(0, "mvec")

setup(
    ext_modules=[
        Extension(
            "coopsim._native._kernels",
            sources=sorted(str(p) for p in NATIVE.glob("*.c")),
            depends=sorted(str(p) for p in NATIVE.glob("*.h")),
            # -fno-math-errno lets loops call libmvec's vector sin/cos/atan2 (see
            # simd_math.h); no -ffast-math: NaN, Inf and the order of sums are kept.
            extra_compile_args=["-O3", "-std=c11", "-fno-math-errno", "-fopenmp-simd",
                                "-Wall", "-Wno-unknown-pragmas"],
            libraries=LIBS,
            optional=True,
        )
    ],
)
