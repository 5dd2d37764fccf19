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
 * It also holds the kernels' shared vector type of four doubles and their 4 x 4 register
 * transpose.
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

/* Four doubles in a vector register (GCC's and clang's vector extension: two SSE2
 * registers in the clone without AVX, one 256-bit register in the AVX2 and AVX-512
 * clones; always four lanes), loaded from and stored to any double array through a
 * pointer to it (aligned to 8 bytes, may alias); with -ffp-contract=off each operation
 * rounds as the scalar one does. (No function returns one: that would change the ABI of
 * the clone without AVX, -Wpsabi.) */
#if defined(__GNUC__)
typedef double coopsim_v4d __attribute__((vector_size(32), aligned(8), may_alias));
#endif

/* The 4 x 4 transpose of rows s0..s3 (four doubles each) into d0..d3: d_c[i] = s_i[c]
 * (GCC's __builtin_shuffle; copies, the same values). COOPSIM_TRANSPOSE4 says whether it
 * exists (callers keep a scalar loop for other compilers). */
#if defined(__GNUC__) && !defined(__clang__)
#define COOPSIM_TRANSPOSE4 1
typedef long long coopsim_v4i __attribute__((vector_size(32)));
static inline __attribute__((always_inline)) void coopsim_transpose4(
    const double *s0, const double *s1, const double *s2, const double *s3, double *d0,
    double *d1, double *d2, double *d3)
{
    const coopsim_v4i lo = {0, 4, 2, 6}, hi = {1, 5, 3, 7};
    const coopsim_v4i lo2 = {0, 1, 4, 5}, hi2 = {2, 3, 6, 7};
    const coopsim_v4d a0 = *(const coopsim_v4d *)s0, a1 = *(const coopsim_v4d *)s1;
    const coopsim_v4d a2 = *(const coopsim_v4d *)s2, a3 = *(const coopsim_v4d *)s3;
    const coopsim_v4d t0 = __builtin_shuffle(a0, a1, lo), t1 = __builtin_shuffle(a0, a1, hi);
    const coopsim_v4d t2 = __builtin_shuffle(a2, a3, lo), t3 = __builtin_shuffle(a2, a3, hi);
    *(coopsim_v4d *)d0 = __builtin_shuffle(t0, t2, lo2);
    *(coopsim_v4d *)d1 = __builtin_shuffle(t1, t3, lo2);
    *(coopsim_v4d *)d2 = __builtin_shuffle(t0, t2, hi2);
    *(coopsim_v4d *)d3 = __builtin_shuffle(t1, t3, hi2);
}
#endif

#endif
