/* What the closed-form IK kernels (rhino_ik.c, ik_6r.c) share: NaN-keeping min / max,
 * branch-free round and floor, the validation of a target (spatial.check_transform), the
 * product with a fixed tool-side transform, a forced branch's joints as the chosen ones,
 * the cos / sin of the chosen joints, the tool frame of the FK check and the pose errors
 * (spatial.pose_errors).
 *
 * Every function is inlined into the kernels' `omp simd` sample loops and is
 * branch-free there. The kernels process samples in blocks, structure-of-arrays: a
 * block's targets are first transposed into rows X[k][s] (load_targets), so the loops
 * that read them load whole vectors instead of gathering 16 strided values per sample
 * (GCC does not vectorise that gather, which kept the validation stage scalar).
 *
 * The order of the floating-point operations is the one both kernels used before these
 * helpers were shared, so their results are unchanged (no FMA contraction: -std=c11
 * implies -ffp-contract=off).
 */
#ifndef COOPSIM_IK_CLOSED_FORM_H
#define COOPSIM_IK_CLOSED_FORM_H

#include <stddef.h>
#include <stdint.h>

#include "simd_math.h"

#define INLINE static inline __attribute__((always_inline))

static const double PI = 3.141592653589793;
static const double TWO_PI = 2.0 * 3.141592653589793;
static const double TWO52 = 4503599627370496.0;

/* np.maximum / np.minimum: NaN in either argument gives NaN (fmax would drop it, and
 * does not vectorise). */
INLINE double nmax(double a, double b)
{
    double m = a >= b ? a : b;
    return a != a ? a : m;
}
INLINE double nmin(double a, double b)
{
    double m = a <= b ? a : b;
    return a != a ? a : m;
}
INLINE int64_t finite(double x) { return (x - x) == 0.0; }

/* rint(x) in round-to-nearest-even and floor(x) (up to the sign of a zero result), by
 * adding and removing 2^52: libm's floor does not vectorise here. */
INLINE double nround(double x)
{
    double s = x < 0.0 ? -TWO52 : TWO52;
    double r = (x + s) - s;
    return fabs(x) < TWO52 ? r : x;
}
INLINE double nfloor(double x)
{
    double r = nround(x);
    return r - (r > x ? 1.0 : 0.0);
}

/* rows[k][s] = X[16 s + k] for the nb targets of a block (row-major 4 x 4 each), rows
 * `stride` doubles apart: the block's targets structure-of-arrays. */
INLINE void load_targets(long nb, const double *restrict X, double *restrict rows,
                         long stride)
{
    const int n = (int)nb;     /* a block's samples (BLK at most) */
    int s = 0;
#ifdef COOPSIM_TRANSPOSE4
    /* four samples at a time, each 4 x 4 piece (4 samples x 4 entries) transposed in
     * registers (coopsim_transpose4): four loads and four stores instead of sixteen each
     * (copies: the same values) */
    for (; s + 4 <= n; s += 4)
        for (int r = 0; r < 4; r++) {
            const double *x = X + 16 * s + 4 * r;
            double *o = rows + 4 * r * stride + s;
            coopsim_transpose4(x, x + 16, x + 32, x + 48, o, o + stride, o + 2 * stride,
                               o + 3 * stride);
        }
#endif
    for (; s < n; s++)
        for (int k = 0; k < 16; k++)
            rows[(size_t)k * (size_t)stride + (size_t)s] = X[16 * (size_t)s + (size_t)k];
}

/* T(k): entry k (row-major) of target s of a block loaded by load_targets, rows
 * `stride` apart (read from the rows each time: a local copy, an array private to each
 * lane of an `omp simd` loop, keeps GCC from vectorising the loop) */
#define TGT(rows, stride, s, k) ((rows)[(k) * (stride) + (s)])

/* spatial.check_transform of target s of a block (load_targets): finite, bottom row
 * 0 0 0 1 and the rotation orthonormal to otol, determinant >= 0. */
INLINE int64_t valid_transform(const double *restrict X, long st, long s, double otol)
{
#define T_(k) TGT(X, st, s, k)
    int64_t fin = 1;
#pragma GCC unroll 16
    for (int k = 0; k < 16; k++)
        fin &= finite(T_(k));
    double bottom = nmax(nmax(fabs(T_(12)), fabs(T_(13))), nmax(fabs(T_(14)), fabs(T_(15) - 1.0)));
    double d00 = T_(0) * T_(0) + T_(4) * T_(4) + T_(8) * T_(8);
    double d01 = T_(0) * T_(1) + T_(4) * T_(5) + T_(8) * T_(9);
    double d02 = T_(0) * T_(2) + T_(4) * T_(6) + T_(8) * T_(10);
    double d11 = T_(1) * T_(1) + T_(5) * T_(5) + T_(9) * T_(9);
    double d12 = T_(1) * T_(2) + T_(5) * T_(6) + T_(9) * T_(10);
    double d22 = T_(2) * T_(2) + T_(6) * T_(6) + T_(10) * T_(10);
    double orth = nmax(nmax(nmax(fabs(d00 - 1.0), fabs(d01)), nmax(fabs(d02), fabs(d11 - 1.0))),
                       nmax(fabs(d12), fabs(d22 - 1.0)));
    double det = T_(0) * (T_(5) * T_(10) - T_(6) * T_(9))
                 - T_(1) * (T_(4) * T_(10) - T_(6) * T_(8))
                 + T_(2) * (T_(4) * T_(9) - T_(5) * T_(8));
    return fin & (bottom <= otol) & (orth <= otol) & (det >= 0.0);
}

/* entry (r, c), r < 3, of T @ wt for target s of a block (load_targets) and a
 * row-major 4 x 4 wt, every term kept */
INLINE double times_tool(const double *restrict X, long st, long s, const double wt[16],
                         int r, int c)
{
    return T_(4 * r) * wt[c] + T_(4 * r + 1) * wt[4 + c] + T_(4 * r + 2) * wt[8 + c]
           + T_(4 * r + 3) * wt[12 + c];
}

/* One branch forced at every sample taken as the chosen one (what the kernels'
 * stage_choice writes for it): its joint rows q[j] (nj rows of nb values, `stride`
 * apart) into qs, and the FK check's angles q[j] + off[j] into cq (rows alike). */
INLINE void forced_rows(long nb, int nj, const double *restrict q, const double *off,
                        double *restrict qs, double *restrict cq, long stride)
{
    for (int j = 0; j < nj; j++) {
        const double o = off[j];
        const double *restrict Q = q + j * stride;
        double *restrict QS = qs + j * stride, *restrict CQ = cq + j * stride;
#pragma omp simd
        for (long s = 0; s < nb; s++) {
            QS[s] = Q[s];
            CQ[s] = Q[s] + o;
        }
    }
}

/* cos and sin of rows[j] (nj rows of nb values, `stride` apart; cosines replace the
 * angles), in separate loops: GCC would merge them into a sincos call, which does not
 * vectorise. */
INLINE void sincos_rows(long nb, int nj, double *restrict rows, double *restrict sins,
                        long stride)
{
    for (int j = 0; j < nj; j++) {
        const double *restrict t = rows + j * stride;
        double *restrict sn = sins + j * stride;
#pragma omp simd
        for (long s = 0; s < nb; s++)
            sn[s] = sin(t[s]);
    }
    for (int j = 0; j < nj; j++) {
        double *restrict t = rows + j * stride;
#pragma omp simd
        for (long s = 0; s < nb; s++)
            t[s] = cos(t[s]);
    }
}

typedef struct {
    double pos, rot;
} pose_err_t;

/* The FK check's end: the pose R = F tool[:3, :3], p = F tool[:3, 3] + o of the frame F
 * with axes x, y, z and origin o, and its spatial.pose_errors against target s of a
 * block (load_targets): position error (m) and rotation angle of R^T T (rad, atan2 of
 * the skew part's norm and the trace's cosine). Scalars in and out: no array private to
 * a lane of the caller's `omp simd` loop. */
INLINE pose_err_t tool_pose_errors(double fx0, double fx1, double fx2, double fy0, double fy1,
                                   double fy2, double fz0, double fz1, double fz2,
                                   double fp0, double fp1, double fp2,
                                   const double tool[16], const double *restrict X, long st,
                                   long s)
{
    double R00 = fx0 * tool[0] + fy0 * tool[4] + fz0 * tool[8];
    double R01 = fx0 * tool[1] + fy0 * tool[5] + fz0 * tool[9];
    double R02 = fx0 * tool[2] + fy0 * tool[6] + fz0 * tool[10];
    double R10 = fx1 * tool[0] + fy1 * tool[4] + fz1 * tool[8];
    double R11 = fx1 * tool[1] + fy1 * tool[5] + fz1 * tool[9];
    double R12 = fx1 * tool[2] + fy1 * tool[6] + fz1 * tool[10];
    double R20 = fx2 * tool[0] + fy2 * tool[4] + fz2 * tool[8];
    double R21 = fx2 * tool[1] + fy2 * tool[5] + fz2 * tool[9];
    double R22 = fx2 * tool[2] + fy2 * tool[6] + fz2 * tool[10];
    double p0 = fx0 * tool[3] + fy0 * tool[7] + fz0 * tool[11] + fp0;
    double p1 = fx1 * tool[3] + fy1 * tool[7] + fz1 * tool[11] + fp1;
    double p2 = fx2 * tool[3] + fy2 * tool[7] + fz2 * tool[11] + fp2;
    double T00 = T_(0), T01 = T_(1), T02 = T_(2), T03 = T_(3);
    double T10 = T_(4), T11 = T_(5), T12 = T_(6), T13 = T_(7);
    double T20 = T_(8), T21 = T_(9), T22 = T_(10), T23 = T_(11);
    double dx = T03 - p0, dy = T13 - p1, dz = T23 - p2;
    pose_err_t e;
    e.pos = sqrt(dx * dx + dy * dy + dz * dz);
    double tr = R00 * T00 + R01 * T01 + R02 * T02 + R10 * T10 + R11 * T11 + R12 * T12
                + R20 * T20 + R21 * T21 + R22 * T22;
    double cth = nmin(nmax((tr - 1.0) / 2.0, -1.0), 1.0);
    /* rel = R^T T; its skew part */
    double rel01 = R00 * T01 + R10 * T11 + R20 * T21;
    double rel02 = R00 * T02 + R10 * T12 + R20 * T22;
    double rel10 = R01 * T00 + R11 * T10 + R21 * T20;
    double rel12 = R01 * T02 + R11 * T12 + R21 * T22;
    double rel20 = R02 * T00 + R12 * T10 + R22 * T20;
    double rel21 = R02 * T01 + R12 * T11 + R22 * T21;
    double e1 = rel21 - rel12, e2 = rel02 - rel20, e3 = rel10 - rel01;
    double sth = 0.5 * sqrt(e1 * e1 + e2 * e2 + e3 * e3);
    e.rot = atan2(sth, cth);
    return e;
}
#undef T_

#endif
