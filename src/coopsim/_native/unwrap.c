/* Joint paths made continuous from a seed: the compiled twin of the unwrapping step of
 * coopsim.planning.planner._unwrap_to_seed (numpy: np.unwrap of the seed and the path's
 * revolute joints, with its shortcut for paths without a step of pi or more).
 *
 * One pass over the samples for the usual case (every step of every revolute joint
 * shorter than pi: the whole path moves by the one 2 pi multiple of the step from the
 * seed, computed as numpy does, q + ((q0 + c) - q0)); a path with a longer step is
 * unwrapped sample by sample as np.unwrap does (its cumulative sum of the corrections is
 * numpy's add.accumulate, a sequential sum). The same operations in the same order (no
 * fused multiply-adds: setup.py builds with -ffp-contract=off), so the same bits, NaN
 * included. numpy's float remainder (np.mod) is fmod with the sign of the divisor.
 *
 * All arrays float64 in C order unless said.
 */
#include <stddef.h>
#include <stdint.h>

#include "simd_math.h"

#define UW_PI 3.141592653589793
#define UW_TWO_PI 6.283185307179586

enum { UW_OK = 0, UW_FULL = 1, UW_EBADN = -2 };

/* np.mod(a, b) for floats (npy_remainder): fmod, moved to the divisor's sign; 0 as +0 */
static inline double np_mod(double a, double b)
{
    double m = fmod(a, b);
    if (m != 0.0) {
        if ((b < 0.0) != (m < 0.0)) m += b;
    } else {
        m = copysign(0.0, b);
    }
    return m;
}

/* np.unwrap's correction of one step dd (period 2 pi, discontinuity pi) */
static inline double correction(double dd)
{
    double ddmod = np_mod(dd - (-UW_PI), UW_TWO_PI) + (-UW_PI);
    if (ddmod == -UW_PI && dd > 0.0) ddmod = UW_PI;
    double ph = ddmod - dd;
    return fabs(dd) < UW_PI ? 0.0 : ph;
}

/* out (N, n) = q (N, n) with its revolute joints (rev[j] != 0) unwrapped from seed (n,);
 * the other joints copied. Returns UW_OK (no step of pi or more: one shift per joint) or
 * UW_FULL (unwrapped sample by sample). */
COOPSIM_KERNEL
int coopsim_unwrap_seed(int64_t N, int32_t n, const double *q, const uint8_t *rev,
                        const double *seed, double *out)
{
    if (n < 1 || n > 64) return UW_EBADN;
    if (N <= 0) return UW_OK;
    double shift[64];
    for (int j = 0; j < n; ++j) {
        const double q0 = q[j];
        const double first = q0 + correction(q0 - seed[j]);
        shift[j] = rev[j] ? first - q0 : 0.0;
    }
    int jump = 0;
    for (int64_t k = 0; k < N && !jump; ++k) {
        const double *qk = q + k * n;
        double *ok = out + k * n;
        for (int j = 0; j < n; ++j) {
            if (rev[j]) {
                /* the step from the sample before (none before the first) */
                if (k > 0 && !(fabs(qk[j] - qk[j - n]) < UW_PI)) jump = 1;
                ok[j] = qk[j] + shift[j];
            } else {
                ok[j] = qk[j];
            }
        }
    }
    if (!jump) return UW_OK;
    /* np.unwrap of [seed; q]: the corrections of the steps summed in sample order */
    double cum[64];
    for (int j = 0; j < n; ++j) cum[j] = 0.0;
    for (int64_t k = 0; k < N; ++k) {
        const double *qk = q + k * n;
        double *ok = out + k * n;
        for (int j = 0; j < n; ++j) {
            if (!rev[j]) {
                ok[j] = qk[j];
                continue;
            }
            const double prev = k > 0 ? qk[j - n] : seed[j];
            const double ph = correction(qk[j] - prev);
            cum[j] = k > 0 ? cum[j] + ph : ph;
            ok[j] = qk[j] + cum[j];
        }
    }
    return UW_FULL;
}
