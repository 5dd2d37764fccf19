/* A rigid body's motion seen at another point and in another frame, per sample: the
 * paper's equations (1) and (4)-(6) for a block of samples.
 *
 * The compiled twin of coopsim.planning.cooperative (`tool_motion_from_object`: (4) and
 * (6) in R; `twists_in_base` with `inv(X_RB) @ X_RT`: (1) and (5)). For poses X (N, 4, 4)
 * of a body, its twist V = [v; w] and acceleration A = [a; alpha] (N, 6) at the body
 * frame's origin, in R, a constant point-and-frame offset T (the grasp X_PT) and a
 * constant left transform L (inv(X_RB), R -> B):
 *   Xo = L X T
 *   p  = R_X t_T                        (body origin -> the point, in R)
 *   Vo = R_L [v + w x p; w]             (4), then (5)
 *   Ao = R_L [a + alpha x p + w x (w x p); alpha]   (6)
 * V / A (and Vo / Ao) may be NULL. The same operations in the same order as the numpy
 * functions where they do one product at a time; numpy's matmul sums the three or four
 * terms of a row in its own order, so the values agree to rounding (~1e-16), not bit for
 * bit.
 */
#include <stddef.h>
#include <stdint.h>

#include "simd_math.h"

enum { MO_OK = 0, MO_EBADN = -2 };

static inline void cross3(const double *a, const double *b, double *o)
{
    o[0] = a[1] * b[2] - a[2] * b[1];
    o[1] = a[2] * b[0] - a[0] * b[2];
    o[2] = a[0] * b[1] - a[1] * b[0];
}

/* o = R x for the 3 x 3 rotation of a row-major 4 x 4 M */
static inline void rot(const double *M, const double *x, double *o)
{
    for (int r = 0; r < 3; ++r) o[r] = M[r * 4] * x[0] + M[r * 4 + 1] * x[1] + M[r * 4 + 2] * x[2];
}

/* o = a b for row-major 4 x 4 a, b (rigid transforms: the bottom row set to 0 0 0 1): each
 * row of o as the rows of b scaled by a's entries and summed left to right, four columns
 * at a time (per entry the same operations in the same order as one at a time) */
static inline void mul44(const double *a, const double *b, double *o)
{
#if defined(__GNUC__)
    typedef coopsim_v4d row4;            /* a row of four doubles (simd_math.h) */
    const row4 b0 = *(const row4 *)b, b1 = *(const row4 *)(b + 4);
    const row4 b2 = *(const row4 *)(b + 8), b3 = *(const row4 *)(b + 12);
    for (int r = 0; r < 3; ++r) {
        const double *ar = a + 4 * r;
        *(row4 *)(o + 4 * r) = ((ar[0] * b0 + ar[1] * b1) + ar[2] * b2) + ar[3] * b3;
    }
#else
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 4; ++c)
            o[r * 4 + c] = a[r * 4] * b[c] + a[r * 4 + 1] * b[4 + c] + a[r * 4 + 2] * b[8 + c]
                           + a[r * 4 + 3] * b[12 + c];
#endif
    o[12] = o[13] = o[14] = 0.0;
    o[15] = 1.0;
}

/* See the file's comment. L, T (4, 4); X (N, 4, 4); V, A (N, 6) or NULL; outputs Xo
 * (N, 4, 4), Vo, Ao (N, 6) (NULL where V / A are). */
COOPSIM_KERNEL int coopsim_rigid_motion(int64_t N, const double *L, const double *T,
                                        const double *X, const double *V, const double *A,
                                        double *Xo, double *Vo, double *Ao)
{
    if (N < 0) return MO_EBADN;
    for (int64_t k = 0; k < N; ++k) {
        const double *Xk = X + k * 16;
        double XT[16];
        mul44(Xk, T, XT);
        mul44(L, XT, Xo + k * 16);
        if (!V) continue;
        const double t[3] = {T[3], T[7], T[11]};
        double p[3], wp[3], v[3];
        rot(Xk, t, p);
        const double *Vk = V + k * 6;
        cross3(Vk + 3, p, wp);
        for (int r = 0; r < 3; ++r) v[r] = Vk[r] + wp[r];
        rot(L, v, Vo + k * 6);
        rot(L, Vk + 3, Vo + k * 6 + 3);
        if (!A) continue;
        const double *Ak = A + k * 6;
        double ap[3], wwp[3], a[3];
        cross3(Ak + 3, p, ap);
        cross3(Vk + 3, wp, wwp);
        for (int r = 0; r < 3; ++r) a[r] = Ak[r] + ap[r] + wwp[r];
        rot(L, a, Ao + k * 6);
        rot(L, Ak + 3, Ao + k * 6 + 3);
    }
    return MO_OK;
}
