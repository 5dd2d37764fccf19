/* Vectorised libm for the kernels' sample loops.
 *
 * glibc's libmvec (x86_64) has SIMD versions of sin, cos, atan2, acos, ... (AVX2 and
 * AVX-512 variants). <math.h> announces them to the compiler only under __FAST_MATH__,
 * but -ffast-math would also drop NaN/Inf semantics and reassociate sums, which the
 * kernels' checks rely on. So the announcement is requested here for <math.h> alone,
 * and the kernels are built with -fno-math-errno -fopenmp-simd: loops marked
 * `#pragma omp simd` then call the vector variants, and IEEE semantics stay intact.
 * (SLEEF or hand-written polynomials were passed over: libmvec ships with the C
 * library every Linux machine has, and is maintained with it.)
 */
#ifndef COOPSIM_SIMD_MATH_H
#define COOPSIM_SIMD_MATH_H

#if defined(__x86_64__) && !defined(__FAST_MATH__)
#define __FAST_MATH__ 1
#include <math.h>
#undef __FAST_MATH__
#else
#include <math.h>
#endif

/* Each exported kernel is compiled for AVX-512, AVX2 and baseline x86-64 and picked at
 * load time for the CPU it runs on (GCC function multi-versioning). */
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define COOPSIM_KERNEL __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define COOPSIM_KERNEL
#endif

#endif
