"""Build of coopsim's optional compiled kernels (everything else is in pyproject.toml).

The extension is optional: without a C compiler the install still succeeds and coopsim
runs its numpy kernels (``coopsim._native.available()`` says which are in use).
"""

from pathlib import Path

from setuptools import Extension, setup

NATIVE = Path("src/coopsim/_native")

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
            libraries=["mvec", "m"],
            optional=True,
        )
    ],
)
