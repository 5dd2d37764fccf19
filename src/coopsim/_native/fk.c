/* Batched forward kinematics, joint frames and FK + geometric Jacobian of a DH arm or of
 * a general chain (URDF: each joint placed by a fixed transform, turning about z).
 *
 * The compiled twin of coopsim.robots.kinematics (`_chain`, `fk`, `fk_frames`,
 * `fk_jacobian`): the same chain walk with the same floating-point operations in the same
 * order, so both agree to the last bits of cos/sin (about 1e-15).
 *
 * Samples are processed in blocks of FK_BLOCK. Inside a block a frame (axes x, y, z and
 * origin p: 12 components) is held structure-of-arrays; the joint loop is outside and
 * every arithmetic loop over the block's samples is `#pragma omp simd` and branch-free, so
 * cos/sin of q + theta run through libmvec's vector variants (on whole blocks, so that
 * a sample's result does not depend on its place in the batch). The per-joint choices of
 * the numpy kernel (terms skipped for d = 0, a = 0, exact twists alpha = 0, +-90 deg) are
 * made once per joint, outside the sample loops, by dispatching to specialised loops. At
 * the end of a block the results are transposed (8 x 8 tiles in registers) straight into
 * the row-major (N, 4, 4), (N, 6, n) and (N, n+1, 4, 4) outputs.
 *
 * The DH table comes as one (FK_ROWS, n) array, rows FK_THETA .. FK_REV below; cos and
 * sin of alpha are the numpy kernel's (exact 0 and +-1 for the common twists) and cos/sin
 * of theta (used by prismatic joints) are computed by numpy as well.
 */
#include <float.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "simd_math.h"

#ifndef FK_BLOCK
#define FK_BLOCK 64
#endif
#define FK_MAX_JOINTS 32

enum { FK_THETA, FK_D, FK_A, FK_CA, FK_SA, FK_CT, FK_ST, FK_REV, FK_ROWS };

enum { FK_OK = 0, FK_ENOMEM = -1, FK_EBADN = -2, FK_EBADARG = -3 };

/* how the twist Rx(alpha) acts on (y, z) in standard DH: the numpy kernel's four cases */
enum { TW_NONE, TW_PLUS90, TW_MINUS90, TW_GENERAL };

/* A block's frame: component c * 3 + r is row r of x (c = 0), y, z, p (c = 3). */
typedef struct {
    double v[12][FK_BLOCK];
} frame_t;

#define AL __attribute__((aligned(64)))
#define INLINE static inline __attribute__((always_inline))

/* ---- transposition into the row-major outputs ----------------------------------- */

#if defined(__GNUC__) && !defined(__clang__)
typedef double v8d __attribute__((vector_size(64)));
typedef int64_t v8i __attribute__((vector_size(64)));
#define SHUF __builtin_shuffle   /* two-vector shuffle by an index vector */
#endif

/* unaligned 8-double load / store (macros: functions passing vectors warn under -Wpsabi) */
#define LOAD8(v, p) memcpy(&(v), (p), sizeof(v8d))
#define STORE8(p, v)                                                                     \
    do {                                                                                 \
        const v8d w_ = (v);                                                              \
        memcpy((p), &w_, sizeof(v8d));                                                   \
    } while (0)

/* out[k * stride + e] = src[e][k] for k < m, e < E: E rows of the block become the first
 * E entries of each sample's output row. Tiles of 8 samples x 8 entries are transposed
 * in registers; the last tile of each direction is moved back to overlap the one before
 * (it rewrites equal values) so no scalar remainder is needed unless m or E < 8. */
INLINE void put_rows(double *restrict out, ptrdiff_t stride, const double *const *src,
                     int E, int m)
{
#if defined(__GNUC__) && !defined(__clang__)
    const int scalar = m < 8 || E < 8;
#else
    const int scalar = 1;   /* the register transpose uses GCC's __builtin_shuffle */
#endif
    if (scalar) {
        for (int k = 0; k < m; ++k)
            for (int e = 0; e < E; ++e) out[k * stride + e] = src[e][k];
        return;
    }
#if defined(__GNUC__) && !defined(__clang__)
    const v8i lo2 = {0, 8, 2, 10, 4, 12, 6, 14}, hi2 = {1, 9, 3, 11, 5, 13, 7, 15};
    const v8i lo4 = {0, 1, 8, 9, 4, 5, 12, 13}, hi4 = {2, 3, 10, 11, 6, 7, 14, 15};
    const v8i lo8 = {0, 1, 2, 3, 8, 9, 10, 11}, hi8 = {4, 5, 6, 7, 12, 13, 14, 15};
    for (int k0 = 0; k0 < m; k0 += 8) {         /* output rows in order */
        const int k = k0 + 8 <= m ? k0 : m - 8;
        for (int e0 = 0; e0 < E; e0 += 8) {
            const int e = e0 + 8 <= E ? e0 : E - 8;
            const double *s0 = src[e], *s1 = src[e + 1], *s2 = src[e + 2];
            const double *s3 = src[e + 3], *s4 = src[e + 4], *s5 = src[e + 5];
            const double *s6 = src[e + 6], *s7 = src[e + 7];
            v8d r0, r1, r2, r3, r4, r5, r6, r7;
            LOAD8(r0, s0 + k), LOAD8(r1, s1 + k), LOAD8(r2, s2 + k), LOAD8(r3, s3 + k);
            LOAD8(r4, s4 + k), LOAD8(r5, s5 + k), LOAD8(r6, s6 + k), LOAD8(r7, s7 + k);
            const v8d t0 = SHUF(r0, r1, lo2), t1 = SHUF(r0, r1, hi2);
            const v8d t2 = SHUF(r2, r3, lo2), t3 = SHUF(r2, r3, hi2);
            const v8d t4 = SHUF(r4, r5, lo2), t5 = SHUF(r4, r5, hi2);
            const v8d t6 = SHUF(r6, r7, lo2), t7 = SHUF(r6, r7, hi2);
            const v8d u0 = SHUF(t0, t2, lo4), u2 = SHUF(t0, t2, hi4);
            const v8d u1 = SHUF(t1, t3, lo4), u3 = SHUF(t1, t3, hi4);
            const v8d u4 = SHUF(t4, t6, lo4), u6 = SHUF(t4, t6, hi4);
            const v8d u5 = SHUF(t5, t7, lo4), u7 = SHUF(t5, t7, hi4);
            double *o = out + k * stride + e;
            STORE8(o, SHUF(u0, u4, lo8));
            STORE8(o + stride, SHUF(u1, u5, lo8));
            STORE8(o + 2 * stride, SHUF(u2, u6, lo8));
            STORE8(o + 3 * stride, SHUF(u3, u7, lo8));
            STORE8(o + 4 * stride, SHUF(u0, u4, hi8));
            STORE8(o + 5 * stride, SHUF(u1, u5, hi8));
            STORE8(o + 6 * stride, SHUF(u2, u6, hi8));
            STORE8(o + 7 * stride, SHUF(u3, u7, hi8));
        }
    }
#endif
}

/* the 16 source rows of a frame as a row-major 4 x 4 pose; `last` the bottom row */
INLINE void pose_rows(const double **src, const frame_t *f, const double *const last[4])
{
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 4; ++c) src[r * 4 + c] = f->v[c * 3 + r];
    for (int c = 0; c < 4; ++c) src[12 + c] = last[c];
}

/* ---- the chain walk ------------------------------------------------------------ */

INLINE void frame_init(frame_t *f, const double *Xb, int m)
{
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 3; ++r) {
            const double v = Xb[r * 4 + c];
            double *dst = f->v[c * 3 + r];
#pragma omp simd
            for (int k = 0; k < m; ++k) dst[k] = v;
        }
}

/* cos and sin of th[0..m) (th is scratch: padded with zeros). A block of at most
 * FK_SMALL samples (one configuration, say) takes FK_SMALL lanes, a larger one the whole
 * FK_BLOCK: both loops have a constant length, a multiple of every vector width, so every
 * sample goes through the same vector variant of cos / sin wherever it is in the batch
 * (a scalar remainder loop would call libm's scalar cos, which can differ in the last
 * bit), and one configuration does not pay for 64. Separate loops: in one, GCC fuses
 * cos and sin into a scalar sincos call. */
#define FK_SMALL 8
INLINE void block_cos_sin(double *restrict th, double *restrict cq, double *restrict sq,
                          int m)
{
    if (m <= FK_SMALL) {
        for (int k = m; k < FK_SMALL; ++k) th[k] = 0.0;
#pragma omp simd
        for (int k = 0; k < FK_SMALL; ++k) cq[k] = cos(th[k]);
#pragma omp simd
        for (int k = 0; k < FK_SMALL; ++k) sq[k] = sin(th[k]);
        return;
    }
    for (int k = m; k < FK_BLOCK; ++k) th[k] = 0.0;
#pragma omp simd
    for (int k = 0; k < FK_BLOCK; ++k) cq[k] = cos(th[k]);
#pragma omp simd
    for (int k = 0; k < FK_BLOCK; ++k) sq[k] = sin(th[k]);
}

/* cos/sin of the joint angle and (prismatic) the joint offset d of joint i for the
 * block's samples; dq is scratch for a revolute joint */
INLINE void joint_values(const double *q, ptrdiff_t n, int i, const double *dh, int m,
                         double *restrict cq, double *restrict sq, double *restrict dq)
{
    cq = __builtin_assume_aligned(cq, 64);
    sq = __builtin_assume_aligned(sq, 64);
    dq = __builtin_assume_aligned(dq, 64);
    const double *qi = q + i;
    if (dh[FK_REV * n + i] != 0.0) {
        const double th0 = dh[FK_THETA * n + i];
        /* cos and sin through the vector variants (block_cos_sin): a sample's result
         * does not depend on its place in the batch */
        double *restrict th = dq;
#pragma omp simd
        for (int k = 0; k < m; ++k) th[k] = qi[k * n] + th0;
        block_cos_sin(th, cq, sq, m);
    } else {
        const double ct = dh[FK_CT * n + i], st = dh[FK_ST * n + i], d0 = dh[FK_D * n + i];
#pragma omp simd
        for (int k = 0; k < m; ++k) {
            cq[k] = ct;
            sq[k] = st;
            dq[k] = qi[k * n] + d0;
        }
    }
}

/* Standard DH: out <- in Rz(theta) Tz(d) Tx(a) Rx(alpha). DMODE 0: no d term (revolute,
 * d = 0), 1: constant d, 2: d per sample (prismatic). `in` may be `out` (each sample's
 * components are all read before any is written). */
INLINE void std_step(const frame_t *in, frame_t *out, const double *restrict cq,
                     const double *restrict sq, const double *restrict dq, double d0,
                     double a, double ca, double sa, const int DMODE, const int HAS_A,
                     const int TW, int m)
{
#pragma omp simd
    for (int k = 0; k < m; ++k) {
        const double c = cq[k], s = sq[k];
        const double xo0 = in->v[0][k], xo1 = in->v[1][k], xo2 = in->v[2][k];
        const double yo0 = in->v[3][k], yo1 = in->v[4][k], yo2 = in->v[5][k];
        const double zo0 = in->v[6][k], zo1 = in->v[7][k], zo2 = in->v[8][k];
        double q0 = in->v[9][k], q1 = in->v[10][k], q2 = in->v[11][k];
        const double xn0 = c * xo0 + s * yo0;
        const double xn1 = c * xo1 + s * yo1;
        const double xn2 = c * xo2 + s * yo2;
        const double yr0 = c * yo0 - s * xo0;
        const double yr1 = c * yo1 - s * xo1;
        const double yr2 = c * yo2 - s * xo2;
        if (DMODE) {
            const double di = DMODE == 2 ? dq[k] : d0;
            q0 = q0 + di * zo0;
            q1 = q1 + di * zo1;
            q2 = q2 + di * zo2;
        }
        if (HAS_A) {
            q0 = q0 + a * xn0;
            q1 = q1 + a * xn1;
            q2 = q2 + a * xn2;
        }
        double yn0, yn1, yn2, zn0, zn1, zn2;
        if (TW == TW_NONE) {
            yn0 = yr0, yn1 = yr1, yn2 = yr2;
            zn0 = zo0, zn1 = zo1, zn2 = zo2;
        } else if (TW == TW_PLUS90) {
            yn0 = zo0, yn1 = zo1, yn2 = zo2;
            zn0 = -yr0, zn1 = -yr1, zn2 = -yr2;
        } else if (TW == TW_MINUS90) {
            yn0 = -zo0, yn1 = -zo1, yn2 = -zo2;
            zn0 = yr0, zn1 = yr1, zn2 = yr2;
        } else {
            yn0 = ca * yr0 + sa * zo0;
            yn1 = ca * yr1 + sa * zo1;
            yn2 = ca * yr2 + sa * zo2;
            zn0 = ca * zo0 - sa * yr0;
            zn1 = ca * zo1 - sa * yr1;
            zn2 = ca * zo2 - sa * yr2;
        }
        out->v[0][k] = xn0, out->v[1][k] = xn1, out->v[2][k] = xn2;
        out->v[3][k] = yn0, out->v[4][k] = yn1, out->v[5][k] = yn2;
        out->v[6][k] = zn0, out->v[7][k] = zn1, out->v[8][k] = zn2;
        out->v[9][k] = q0, out->v[10][k] = q1, out->v[11][k] = q2;
    }
}

/* Modified DH: out <- in Rx(alpha_{i-1}) Tx(a_{i-1}) Rz(theta_i) Tz(d_i); every term is
 * kept, as in the numpy kernel. `in` may be `out`. */
INLINE void mod_step(const frame_t *in, frame_t *out, const double *restrict cq,
                     const double *restrict sq, const double *restrict dq, double d0,
                     double a, double ca, double sa, const int PRISMATIC, int m)
{
#pragma omp simd
    for (int k = 0; k < m; ++k) {
        const double c = cq[k], s = sq[k];
        const double di = PRISMATIC ? dq[k] : d0;
        const double xo0 = in->v[0][k], xo1 = in->v[1][k], xo2 = in->v[2][k];
        const double yo0 = in->v[3][k], yo1 = in->v[4][k], yo2 = in->v[5][k];
        const double zo0 = in->v[6][k], zo1 = in->v[7][k], zo2 = in->v[8][k];
        const double q0 = in->v[9][k] + a * xo0, q1 = in->v[10][k] + a * xo1;
        const double q2 = in->v[11][k] + a * xo2;
        const double ya0 = ca * yo0 + sa * zo0;
        const double ya1 = ca * yo1 + sa * zo1;
        const double ya2 = ca * yo2 + sa * zo2;
        const double zn0 = ca * zo0 - sa * yo0;
        const double zn1 = ca * zo1 - sa * yo1;
        const double zn2 = ca * zo2 - sa * yo2;
        out->v[0][k] = c * xo0 + s * ya0;
        out->v[1][k] = c * xo1 + s * ya1;
        out->v[2][k] = c * xo2 + s * ya2;
        out->v[3][k] = c * ya0 - s * xo0;
        out->v[4][k] = c * ya1 - s * xo1;
        out->v[5][k] = c * ya2 - s * xo2;
        out->v[6][k] = zn0, out->v[7][k] = zn1, out->v[8][k] = zn2;
        out->v[9][k] = q0 + di * zn0;
        out->v[10][k] = q1 + di * zn1;
        out->v[11][k] = q2 + di * zn2;
    }
}

/* joint i's step, the numpy kernel's per-joint cases dispatched to specialised loops */
INLINE void joint_step(const frame_t *in, frame_t *out, const double *q, ptrdiff_t n,
                       int i, const double *dh, int modified, int m, double *restrict cq,
                       double *restrict sq, double *restrict dq)
{
    joint_values(q, n, i, dh, m, cq, sq, dq);
    const int rev = dh[FK_REV * n + i] != 0.0;
    const double d0 = dh[FK_D * n + i], a = dh[FK_A * n + i];
    const double ca = dh[FK_CA * n + i], sa = dh[FK_SA * n + i];
    if (modified) {
        if (rev)
            mod_step(in, out, cq, sq, dq, d0, a, ca, sa, 0, m);
        else
            mod_step(in, out, cq, sq, dq, d0, a, ca, sa, 1, m);
        return;
    }
    const int dmode = !rev ? 2 : (d0 == 0.0 ? 0 : 1);
    const int has_a = a != 0.0;
    const int tw = (sa == 0.0 && ca == 1.0) ? TW_NONE
                   : ca == 0.0 ? (sa > 0.0 ? TW_PLUS90 : TW_MINUS90)
                               : TW_GENERAL;
#define FK_STEP(D, A, T) std_step(in, out, cq, sq, dq, d0, a, ca, sa, D, A, T, m)
#define FK_TW(D, A)                                                                      \
    switch (tw) {                                                                        \
    case TW_NONE: FK_STEP(D, A, TW_NONE); break;                                         \
    case TW_PLUS90: FK_STEP(D, A, TW_PLUS90); break;                                     \
    case TW_MINUS90: FK_STEP(D, A, TW_MINUS90); break;                                   \
    default: FK_STEP(D, A, TW_GENERAL); break;                                           \
    }
    switch (dmode * 2 + has_a) {
    case 0: FK_TW(0, 0); break;
    case 1: FK_TW(0, 1); break;
    case 2: FK_TW(1, 0); break;
    case 3: FK_TW(1, 1); break;
    case 4: FK_TW(2, 0); break;
    default: FK_TW(2, 1); break;
    }
#undef FK_TW
#undef FK_STEP
}

/* ---- general chains (URDF): out <- in Rz(q_i) T_i or in Tz(q_i) T_i ---------------- */

/* A general chain comes as a (n, CH_STRIDE) table: row i holds T_i[:3, :4] row-major
 * (12 values), then 1.0 / 0.0 for revolute / prismatic. The fixed part is a full 3 x 4
 * product (every term kept: adding the exact zeros of a sparse T_i changes no value, so
 * this equals the numpy kernel, which skips them); then the joint's own motion. */
#define CH_STRIDE 16
#define CH_REV 12

INLINE void chain_step(const frame_t *in, frame_t *out, const double *restrict cq,
                       const double *restrict sq, const double *restrict dq,
                       const double *t, const int REV, int m)
{
    const double t00 = t[0], t01 = t[1], t02 = t[2], t03 = t[3];
    const double t10 = t[4], t11 = t[5], t12 = t[6], t13 = t[7];
    const double t20 = t[8], t21 = t[9], t22 = t[10], t23 = t[11];
#pragma omp simd
    for (int k = 0; k < m; ++k) {
        const double xo0 = in->v[0][k], xo1 = in->v[1][k], xo2 = in->v[2][k];
        const double yo0 = in->v[3][k], yo1 = in->v[4][k], yo2 = in->v[5][k];
        const double z0 = in->v[6][k], z1 = in->v[7][k], z2 = in->v[8][k];
        double p0 = in->v[9][k], p1 = in->v[10][k], p2 = in->v[11][k];
        double x0, x1, x2, y0, y1, y2;
        if (REV) {          /* Rz(q): turn x and y */
            const double c = cq[k], s = sq[k];
            x0 = c * xo0 + s * yo0, x1 = c * xo1 + s * yo1, x2 = c * xo2 + s * yo2;
            y0 = c * yo0 - s * xo0, y1 = c * yo1 - s * xo1, y2 = c * yo2 - s * xo2;
        } else {            /* Tz(q): slide along z */
            const double di = dq[k];
            x0 = xo0, x1 = xo1, x2 = xo2, y0 = yo0, y1 = yo1, y2 = yo2;
            p0 = p0 + di * z0, p1 = p1 + di * z1, p2 = p2 + di * z2;
        }
        out->v[0][k] = (t00 * x0 + t10 * y0) + t20 * z0;
        out->v[1][k] = (t00 * x1 + t10 * y1) + t20 * z1;
        out->v[2][k] = (t00 * x2 + t10 * y2) + t20 * z2;
        out->v[3][k] = (t01 * x0 + t11 * y0) + t21 * z0;
        out->v[4][k] = (t01 * x1 + t11 * y1) + t21 * z1;
        out->v[5][k] = (t01 * x2 + t11 * y2) + t21 * z2;
        out->v[6][k] = (t02 * x0 + t12 * y0) + t22 * z0;
        out->v[7][k] = (t02 * x1 + t12 * y1) + t22 * z1;
        out->v[8][k] = (t02 * x2 + t12 * y2) + t22 * z2;
        out->v[9][k] = ((p0 + t03 * x0) + t13 * y0) + t23 * z0;
        out->v[10][k] = ((p1 + t03 * x1) + t13 * y1) + t23 * z1;
        out->v[11][k] = ((p2 + t03 * x2) + t13 * y2) + t23 * z2;
    }
}

INLINE void chain_joint_step(const frame_t *in, frame_t *out, const double *q, ptrdiff_t n,
                             int i, const double *ch, int m, double *restrict cq,
                             double *restrict sq, double *restrict dq)
{
    cq = __builtin_assume_aligned(cq, 64);
    sq = __builtin_assume_aligned(sq, 64);
    dq = __builtin_assume_aligned(dq, 64);
    const double *t = ch + (ptrdiff_t)i * CH_STRIDE;
    const double *qi = q + i;
    if (t[CH_REV] != 0.0) {
        /* whole (padded) blocks through the vector cos / sin, as joint_values does */
        double *restrict th = dq;
#pragma omp simd
        for (int k = 0; k < m; ++k) th[k] = qi[k * n];
        block_cos_sin(th, cq, sq, m);
        chain_step(in, out, cq, sq, dq, t, 1, m);
    } else {
#pragma omp simd
        for (int k = 0; k < m; ++k) dq[k] = qi[k * n];
        chain_step(in, out, cq, sq, dq, t, 0, m);
    }
}

/* one joint of either kind of arm: a DH table (ch NULL) or a general chain */
INLINE void any_joint_step(const frame_t *in, frame_t *out, const double *q, ptrdiff_t n,
                           int i, const double *dh, const double *ch, int modified, int m,
                           double *restrict cq, double *restrict sq, double *restrict dq)
{
    if (ch)
        chain_joint_step(in, out, q, n, i, ch, m, cq, sq, dq);
    else
        joint_step(in, out, q, n, i, dh, modified, m, cq, sq, dq);
}

/* revolute flag of joint i */
INLINE int joint_revolute(const double *dh, const double *ch, int n, int i)
{
    return ch ? ch[(ptrdiff_t)i * CH_STRIDE + CH_REV] != 0.0 : dh[FK_REV * n + i] != 0.0;
}

/* ---- the tool frame ---------------------------------------------------------------- */

/* fk's tool, X <- X @ T for a full 4 x 4 T (in place): column c = x T0c + y T1c + z T2c
 * + p T3c; the bottom row (0 0 0 1) @ T goes to last[c] */
INLINE void tool_full(frame_t *f, const double *T, double last[4], int m)
{
    for (int c = 0; c < 4; ++c)
        last[c] = ((0.0 * T[c] + 0.0 * T[4 + c]) + 0.0 * T[8 + c]) + 1.0 * T[12 + c];
    const double t00 = T[0], t01 = T[1], t02 = T[2], t03 = T[3];
    const double t10 = T[4], t11 = T[5], t12 = T[6], t13 = T[7];
    const double t20 = T[8], t21 = T[9], t22 = T[10], t23 = T[11];
    const double t30 = T[12], t31 = T[13], t32 = T[14], t33 = T[15];
    for (int r = 0; r < 3; ++r) {
        double *restrict x = f->v[r], *restrict y = f->v[3 + r];
        double *restrict z = f->v[6 + r], *restrict p = f->v[9 + r];
#pragma omp simd
        for (int k = 0; k < m; ++k) {
            const double xk = x[k], yk = y[k], zk = z[k], pk = p[k];
            x[k] = ((xk * t00 + yk * t10) + zk * t20) + pk * t30;
            y[k] = ((xk * t01 + yk * t11) + zk * t21) + pk * t31;
            z[k] = ((xk * t02 + yk * t12) + zk * t22) + pk * t32;
            p[k] = ((xk * t03 + yk * t13) + zk * t23) + pk * t33;
        }
    }
}

/* fk_jacobian's tool, out <- in with p + x t0 + y t1 + z t2 (t = T[:3, 3]) and, with
 * `rot`, axes R @ T[:3, :3] (else the axes of `in`, which the caller reads from there) */
INLINE void tool_split(const frame_t *restrict in, frame_t *restrict out, const double *T,
                       int rot, int m)
{
    const double t0 = T[3], t1 = T[7], t2 = T[11];
    const double t00 = T[0], t01 = T[1], t02 = T[2];
    const double t10 = T[4], t11 = T[5], t12 = T[6];
    const double t20 = T[8], t21 = T[9], t22 = T[10];
    for (int r = 0; r < 3; ++r) {
        const double *restrict x = in->v[r], *restrict y = in->v[3 + r];
        const double *restrict z = in->v[6 + r], *restrict p = in->v[9 + r];
        double *restrict po = out->v[9 + r];
        if (rot) {
            double *restrict xo = out->v[r], *restrict yo = out->v[3 + r];
            double *restrict zo = out->v[6 + r];
#pragma omp simd
            for (int k = 0; k < m; ++k) {
                const double xk = x[k], yk = y[k], zk = z[k];
                po[k] = ((p[k] + xk * t0) + yk * t1) + zk * t2;
                xo[k] = (xk * t00 + yk * t10) + zk * t20;
                yo[k] = (xk * t01 + yk * t11) + zk * t21;
                zo[k] = (xk * t02 + yk * t12) + zk * t22;
            }
        } else {
#pragma omp simd
            for (int k = 0; k < m; ++k) po[k] = ((p[k] + x[k] * t0) + y[k] * t1) + z[k] * t2;
        }
    }
}

INLINE void fill(double *dst, double v, int m)
{
    for (int k = 0; k < m; ++k) dst[k] = v;
}

/* the tile's joint frames 0..n into hist[0..n] (frame 0 = X_base) */
INLINE void walk_frames(frame_t *hist, const double *qb, int n, const double *dh,
                        const double *ch, const double *X_base, int modified, int m,
                        double *cq, double *sq, double *dq)
{
    frame_init(hist, X_base, m);
    for (int i = 0; i < n; ++i)
        any_joint_step(hist + i, hist + i + 1, qb, n, i, dh, ch, modified, m, cq, sq, dq);
}

/* The Jacobian's rows as pointers to a tile's rows: jr[e n + i] is entry (e, i) of every
 * sample (column i: [z x (p_tool - o); z] revolute, [z; 0] prismatic; the linear rows of
 * revolute joints in jv, see jacobian_linear; z, o of joint i's axis in hist) */
INLINE void jacobian_rows(const double **jr, const frame_t *hist, double *jv,
                          const double *zeros, const double *dh, const double *ch, int n,
                          int modified)
{
    for (int i = 0; i < n; ++i) {
        const frame_t *axis = hist + (modified ? i + 1 : i);   /* joint i's axis: z */
        const int rev = joint_revolute(dh, ch, n, i);
        for (int r = 0; r < 3; ++r) {
            jr[r * n + i] = rev ? jv + (size_t)(3 * i + r) * FK_BLOCK : axis->v[6 + r];
            jr[(3 + r) * n + i] = rev ? axis->v[6 + r] : zeros;
        }
    }
}

/* jv's rows 3 i .. 3 i + 2: z x (p_tool - o) of each revolute joint i, for m samples */
INLINE void jacobian_linear(double *jv, const frame_t *hist, const frame_t *tool,
                            const double *dh, const double *ch, int n, int modified, int m)
{
    const double *pt0 = tool->v[9], *pt1 = tool->v[10], *pt2 = tool->v[11];
    for (int i = 0; i < n; ++i) {
        if (!joint_revolute(dh, ch, n, i)) continue;
        const frame_t *axis = hist + (modified ? i + 1 : i);
        const double *z0 = axis->v[6], *z1 = axis->v[7], *z2 = axis->v[8];
        const double *o0 = axis->v[9], *o1 = axis->v[10], *o2 = axis->v[11];
        double *restrict v0 = jv + (size_t)3 * i * FK_BLOCK;
        double *restrict v1 = v0 + FK_BLOCK, *restrict v2 = v1 + FK_BLOCK;
#pragma omp simd
        for (int k = 0; k < m; ++k) {
            const double r0 = pt0[k] - o0[k], r1 = pt1[k] - o1[k], r2 = pt2[k] - o2[k];
            v0[k] = z1[k] * r2 - z2[k] * r1;
            v1[k] = z2[k] * r0 - z0[k] * r2;
            v2[k] = z0[k] * r1 - z1[k] * r0;
        }
    }
}

/* ---- exported kernels ---------------------------------------------------------------- */

/* Tool poses X (N, 4, 4) = X_base A_1 ... A_n [@ X_tool]; X_tool NULL: none. */
INLINE int fk_any(int64_t N, int32_t n, const double *q, const double *dh, const double *ch,
                  const double *X_base, int32_t modified, const double *X_tool, double *X)
{
    if (n < 1 || n > FK_MAX_JOINTS) return FK_EBADN;
    frame_t f AL;
    double cq[FK_BLOCK] AL, sq[FK_BLOCK] AL, dq[FK_BLOCK] AL, bottom[4][FK_BLOCK] AL;
    double last[4] = {0.0, 0.0, 0.0, 1.0};
    if (X_tool) tool_full(&f, X_tool, last, 0);
    for (int c = 0; c < 4; ++c) fill(bottom[c], last[c], FK_BLOCK);
    const double *const lastrow[4] = {bottom[0], bottom[1], bottom[2], bottom[3]};
    const double *src[16];
    pose_rows(src, &f, lastrow);
    for (int64_t k0 = 0; k0 < N; k0 += FK_BLOCK) {
        const int m = (int)(N - k0 < FK_BLOCK ? N - k0 : FK_BLOCK);
        const double *qb = q + k0 * n;
        frame_init(&f, X_base, m);
        for (int i = 0; i < n; ++i)
            any_joint_step(&f, &f, qb, n, i, dh, ch, modified, m, cq, sq, dq);
        if (X_tool) tool_full(&f, X_tool, last, m);
        put_rows(X + k0 * 16, 16, src, 16, m);
    }
    return FK_OK;
}

COOPSIM_KERNEL int coopsim_fk(int64_t N, int32_t n, const double *q, const double *dh,
                              const double *X_base, int32_t modified,
                              const double *X_tool, double *X)
{
    return fk_any(N, n, q, dh, NULL, X_base, modified, X_tool, X);
}

/* All joint frames F (N, n+1, 4, 4) (frame 0 = X_base, ..., frame n) and, when J is not
 * NULL, tool poses X (N, 4, 4) and geometric Jacobians J (N, 6, n) [v; omega] in the base
 * frame; F may then be NULL. The tool point is p + R t (t = X_tool[:3, 3]); with
 * rot_tool the tool axes are R @ X_tool[:3, :3]. */
INLINE int frames_jacobian(int64_t N, int32_t n, const double *q, const double *dh,
                           const double *ch, const double *X_base, int32_t modified, const double *X_tool,
                           int32_t rot_tool, double *X, double *J, double *F)
{
    if (n < 1 || n > FK_MAX_JOINTS) return FK_EBADN;
    /* the block's frames 0..n, the tool frame, the Jacobian's linear rows (3 per joint),
     * and rows of zeros and ones */
    const size_t nw = (size_t)(n + 2) * sizeof(frame_t) + (size_t)(3 * n + 2) * FK_BLOCK
                      * sizeof(double);
    char *work = aligned_alloc(64, nw);
    if (!work) return FK_ENOMEM;
    frame_t *hist = (frame_t *)work, *tool = hist + n + 1;
    double *jv = (double *)(tool + 1);      /* jv[(3 i + r) FK_BLOCK + k] */
    double *zeros = jv + (size_t)3 * n * FK_BLOCK, *ones = zeros + FK_BLOCK;
    fill(zeros, 0.0, FK_BLOCK);
    fill(ones, 1.0, FK_BLOCK);
    double cq[FK_BLOCK] AL, sq[FK_BLOCK] AL, dq[FK_BLOCK] AL;
    const double *const lastrow[4] = {zeros, zeros, zeros, ones};

    /* source rows of each sample's output: F[k] (16 (n+1)), X[k] (16), J[k] (6 n) */
    const double *fsrc[16 * (FK_MAX_JOINTS + 1)], *xsrc[16], *jsrc[6 * FK_MAX_JOINTS];
    for (int j = 0; j <= n; ++j) pose_rows(fsrc + 16 * j, hist + j, lastrow);
    pose_rows(xsrc, tool, lastrow);
    if (!rot_tool)                          /* tool axes are frame n's */
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) xsrc[r * 4 + c] = hist[n].v[c * 3 + r];
    jacobian_rows(jsrc, hist, jv, zeros, dh, ch, n, modified);

    const ptrdiff_t fstride = (ptrdiff_t)(n + 1) * 16, jstride = (ptrdiff_t)6 * n;
    for (int64_t k0 = 0; k0 < N; k0 += FK_BLOCK) {
        const int m = (int)(N - k0 < FK_BLOCK ? N - k0 : FK_BLOCK);
        walk_frames(hist, q + k0 * n, n, dh, ch, X_base, modified, m, cq, sq, dq);
        if (F) put_rows(F + k0 * fstride, fstride, fsrc, (int)fstride, m);
        if (!J) continue;
        tool_split(hist + n, tool, X_tool, rot_tool, m);
        jacobian_linear(jv, hist, tool, dh, ch, n, modified, m);
        put_rows(J + k0 * jstride, jstride, jsrc, (int)jstride, m);
        put_rows(X + k0 * 16, 16, xsrc, 16, m);
    }
    free(work);
    return FK_OK;
}

/* The joint frames 0..n of one tile of m <= FK_BLOCK samples (q (m, n)), left
 * structure-of-arrays for rnea.c: component e (see frame_t) of frame j of sample k at
 * hist[(12 j + e) FK_BLOCK + k]; hist holds (n + 1) frame_t. The same frames as
 * coopsim_fk_frames. FK_EBADN for a tile larger than FK_BLOCK (coopsim_fk_tile_size). */
COOPSIM_KERNEL int coopsim_fk_tile(int32_t m, int32_t n, const double *q, const double *dh,
                                   const double *ch, const double *X_base, int32_t modified,
                                   double *hist)
{
    if (n < 1 || n > FK_MAX_JOINTS || m < 0 || m > FK_BLOCK) return FK_EBADN;
    double cq[FK_BLOCK] AL, sq[FK_BLOCK] AL, dq[FK_BLOCK] AL;
    walk_frames((frame_t *)hist, q, n, dh, ch, X_base, ch ? 0 : modified, m, cq, sq, dq);
    return FK_OK;
}

int coopsim_fk_tile_size(void)
{
    return FK_BLOCK;
}

/* All joint frames F (N, n+1, 4, 4): frame 0 = X_base, ..., frame n. */
COOPSIM_KERNEL int coopsim_fk_frames(int64_t N, int32_t n, const double *q, const double *dh,
                                     const double *X_base, int32_t modified, double *F)
{
    return frames_jacobian(N, n, q, dh, NULL, X_base, modified, NULL, 0, NULL, NULL, F);
}

/* Tool poses X (N, 4, 4) and geometric Jacobians J (N, 6, n), and the joint frames F
 * (N, n+1, 4, 4) unless F is NULL (see frames_jacobian). */
COOPSIM_KERNEL int coopsim_fk_jacobian(int64_t N, int32_t n, const double *q,
                                       const double *dh, const double *X_base,
                                       int32_t modified, const double *X_tool,
                                       int32_t rot_tool, double *X, double *J, double *F)
{
    return frames_jacobian(N, n, q, dh, NULL, X_base, modified, X_tool, rot_tool, X, J, F);
}

/* ---- the same three kernels for a general chain (table ch (n, CH_STRIDE), see
 * chain_step); joint i turns about z of frame i-1, as in standard DH ---------------- */

COOPSIM_KERNEL int coopsim_chain_fk(int64_t N, int32_t n, const double *q, const double *ch,
                                    const double *X_base, const double *X_tool, double *X)
{
    return fk_any(N, n, q, NULL, ch, X_base, 0, X_tool, X);
}

COOPSIM_KERNEL int coopsim_chain_fk_frames(int64_t N, int32_t n, const double *q,
                                           const double *ch, const double *X_base, double *F)
{
    return frames_jacobian(N, n, q, NULL, ch, X_base, 0, NULL, 0, NULL, NULL, F);
}

COOPSIM_KERNEL int coopsim_chain_fk_jacobian(int64_t N, int32_t n, const double *q,
                                             const double *ch, const double *X_base,
                                             const double *X_tool, int32_t rot_tool,
                                             double *X, double *J, double *F)
{
    return frames_jacobian(N, n, q, NULL, ch, X_base, 0, X_tool, rot_tool, X, J, F);
}

/* ---- joint rates along a tool path, fused with FK + Jacobian ----------------------
 *
 * The compiled twin of coopsim.robots.rates.path_rates (numpy: fk_jacobian, then
 * resolved_rates): per sample, from the tile's Jacobian and joint frames (held
 * structure-of-arrays, never written out),
 *   w      manipulability sqrt(det G), G = J^T J (n <= 6) or J J^T (n > 6)
 *   lam2   damp2 where the sample is out of reach or w < w_min, else 0
 *   qd     (J^T J + lam2 I) qd = J^T V (n <= 6), or qd = J^T (J J^T + lam2 I)^-1 V (n > 6,
 *          the least-norm rates)
 *   resid  |J qd - V|
 *   bias   dJ/dt qd of the tool point (coopsim.robots.kinematics.jacobian_dot_qd)
 *   qdd    the same system for A - bias
 * The systems are symmetric positive (semi-)definite: eliminated without pivoting, the
 * samples of a tile side by side in vector lanes. A sample with a zero pivot (an exactly
 * singular, undamped system) is flagged in `singular` and left to the caller (the numpy
 * twin's pseudo-inverse). The normal equations of a square J agree with numpy's direct
 * solve to rounding times the condition number, not bit for bit. */

#define RT_M 6                      /* the systems are at most 6 x 6 */

typedef struct {
    double G[RT_M][RT_M][FK_BLOCK];  /* the Gram matrix */
    double S[RT_M][RT_M][FK_BLOCK];  /* the system's factors */
    double x[FK_MAX_JOINTS][FK_BLOCK], y[RT_M][FK_BLOCK];  /* rates; J J^T's unknowns */
    double b[6][FK_BLOCK];           /* the right-hand side (V, then A - bias) */
    double inv[RT_M][FK_BLOCK];      /* 1 / the pivots (0 where one counts as zero) */
    double det[FK_BLOCK], lam2[FK_BLOCK], zero[FK_BLOCK];
} rates_t;

/* LU without pivoting of the tile's m x m systems S (in place); det and zero (1.0 where a
 * pivot is zero or subnormal) per sample; R->inv the pivots' reciprocals (0 for those),
 * by which the solves multiply. The multipliers divide: an exactly singular system
 * (two equal columns of J) then has an exactly zero pivot, which multiplying by the
 * reciprocal would round away */
INLINE void tile_lu(rates_t *R, int msz, int m, double *restrict det, double *restrict zero)
{
#pragma omp simd
    for (int k = 0; k < m; ++k) det[k] = 1.0, zero[k] = 0.0;
    for (int c = 0; c < msz; ++c) {
        double *restrict dc = R->S[c][c], *restrict iv = R->inv[c];
#pragma omp simd
        for (int k = 0; k < m; ++k) {
            /* a pivot below the smallest normal number counts as zero: its reciprocal
             * would be infinite (0 times it NaN), the sample goes to the caller's
             * pseudo-inverse like an exactly singular one */
            const int tiny = fabs(dc[k]) < DBL_MIN;
            det[k] *= dc[k];
            zero[k] = tiny ? 1.0 : zero[k];
            iv[k] = tiny ? 0.0 : 1.0 / dc[k];
        }
        for (int r = c + 1; r < msz; ++r) {
            double *restrict f = R->S[r][c];
#pragma omp simd
            for (int k = 0; k < m; ++k) f[k] = dc[k] == 0.0 ? 0.0 : f[k] / dc[k];
            for (int e = c + 1; e < msz; ++e) {
                double *restrict s = R->S[r][e];
                const double *restrict u = R->S[c][e];
#pragma omp simd
                for (int k = 0; k < m; ++k) s[k] -= f[k] * u[k];
            }
        }
    }
}

/* four lanes in a vector register (simd_math.h's coopsim_v4d), loaded and stored through
 * macros (a function returning one would change the ABI of the clone without AVX) */
typedef coopsim_v4d v4d;
#define ld4(p) (*(const coopsim_v4d *)(const void *)(p))
#define st4(p, v) (*(coopsim_v4d *)(void *)(p) = (v))

/* x <- S^-1 x for the factors of tile_lu (rows x[0..msz)): row by row, each row's sum in
 * a register, four lanes at a time (the rest one by one); per entry the same operations in
 * the same order as column by column (x[c] is final when a row below takes it) */
INLINE void tile_solve(const rates_t *R, int msz, int m, double (*x)[FK_BLOCK])
{
    const int m4 = m & ~3;
    for (int r = 1; r < msz; ++r) {
        const double (*Sr)[FK_BLOCK] = R->S[r];
        int k = 0;
        for (; k < m4; k += 4) {
            v4d v = ld4(x[r] + k);
            for (int c = 0; c < r; ++c) v -= ld4(Sr[c] + k) * ld4(x[c] + k);
            st4(x[r] + k, v);
        }
        for (; k < m; ++k) {
            double v = x[r][k];
            for (int c = 0; c < r; ++c) v -= Sr[c][k] * x[c][k];
            x[r][k] = v;
        }
    }
    for (int r = msz - 1; r >= 0; --r) {
        const double (*Sr)[FK_BLOCK] = R->S[r];
        const double *iv = R->inv[r];
        int k = 0;
        for (; k < m4; k += 4) {
            v4d v = ld4(x[r] + k);
            for (int e = r + 1; e < msz; ++e) v -= ld4(Sr[e] + k) * ld4(x[e] + k);
            st4(x[r] + k, v * ld4(iv + k));
        }
        for (; k < m; ++k) {
            double v = x[r][k];
            for (int e = r + 1; e < msz; ++e) v -= Sr[e][k] * x[e][k];
            x[r][k] = v * iv[k];
        }
    }
}

/* out[i] = (J^T b)_i for the tile's samples, b given by its 6 rows */
INLINE void tile_jt(const double *const *jr, int n, int m, double (*b)[FK_BLOCK],
                    double (*out)[FK_BLOCK])
{
    for (int i = 0; i < n; ++i) {
        const double *restrict j0 = jr[i], *restrict j1 = jr[n + i], *restrict j2 = jr[2 * n + i];
        const double *restrict j3 = jr[3 * n + i], *restrict j4 = jr[4 * n + i];
        const double *restrict j5 = jr[5 * n + i];
        double *restrict o = out[i];
#pragma omp simd
        for (int k = 0; k < m; ++k)          /* the sum from 0.0 in row order */
            o[k] = (((((0.0 + j0[k] * b[0][k]) + j1[k] * b[1][k]) + j2[k] * b[2][k])
                     + j3[k] * b[3][k]) + j4[k] * b[4][k]) + j5[k] * b[5][k];
    }
}

/* rates from the right-hand side in R->b (6 rows): qd rows into out[0..n) */
INLINE void tile_rates(rates_t *R, const double *const *jr, int n, int m,
                       double (*out)[FK_BLOCK])
{
    if (n <= RT_M) {            /* (J^T J + l I) x = J^T b */
        tile_jt(jr, n, m, R->b, out);
        tile_solve(R, n, m, out);
        return;
    }
    for (int e = 0; e < 6; ++e)     /* x = J^T (J J^T + l I)^-1 b */
        memcpy(R->y[e], R->b[e], (size_t)m * sizeof(double));
    tile_solve(R, 6, m, R->y);
    tile_jt(jr, n, m, R->y, out);
}

/* R->b <- A - dJ/dt qd (qd rows in qd[0..n)); z, o of joint i's axis from its frame
 * (ax + i: hist, one frame on for modified DH), the tool point from `tool`, Jv rows of
 * the tile's Jacobian jr. Four lanes at a time, every running sum (w, the origins'
 * velocities, ov, ow, pd) in registers; per lane the same operations in the same order
 * as row by row. The lanes past m up to the next multiple of four compute on the tile's
 * other entries (initialised: an earlier tile's values, NaN or infinite ones included,
 * or the zeros the work block starts with; each lane on its own) and are discarded. */
_Static_assert(FK_BLOCK % 4 == 0, "tile_bias takes the tile's lanes four at a time");
INLINE void tile_bias(rates_t *R, const frame_t *hist, const frame_t *tool,
                      const double *const *jr, const double *dh, const double *ch, int n,
                      int modified, int m, double (*qd)[FK_BLOCK], const double *A, int64_t k0)
{
    double ov[3][FK_BLOCK] AL, ow[3][FK_BLOCK] AL;
    int rev[FK_MAX_JOINTS];
    for (int i = 0; i < n; ++i) rev[i] = joint_revolute(dh, ch, n, i);
    const frame_t *ax = hist + (modified ? 1 : 0);       /* joint i's axis: ax + i */
    const int mu = (m + 3) & ~3;
    for (int k = 0; k < mu; k += 4) {
        const v4d zero = {0.0, 0.0, 0.0, 0.0};
        v4d w0 = zero, w1 = zero, w2 = zero, v0 = zero, v1 = zero, v2 = zero;
        v4d u0 = zero, u1 = zero, u2 = zero, pd0 = zero, pd1 = zero, pd2 = zero;
        for (int i = 0; i < n; ++i) {       /* tool point velocity J_v qd */
            const v4d qi = ld4(qd[i] + k);
            pd0 += ld4(jr[i] + k) * qi;
            pd1 += ld4(jr[n + i] + k) * qi;
            pd2 += ld4(jr[2 * n + i] + k) * qi;
        }
        const v4d p0 = ld4(tool->v[9] + k), p1 = ld4(tool->v[10] + k);
        const v4d p2 = ld4(tool->v[11] + k);
        for (int kk = 0; kk < n; ++kk) {
            const frame_t *ak = ax + kk;
            const v4d z0 = ld4(ak->v[6] + k), z1 = ld4(ak->v[7] + k), z2 = ld4(ak->v[8] + k);
            const v4d o0 = ld4(ak->v[9] + k), o1 = ld4(ak->v[10] + k);
            const v4d o2 = ld4(ak->v[11] + k);
            const v4d qk = ld4(qd[kk] + k);
            const v4d zd0 = w1 * z2 - w2 * z1, zd1 = w2 * z0 - w0 * z2;   /* w x z */
            const v4d zd2 = w0 * z1 - w1 * z0;
            v4d od0 = zero, od1 = zero, od2 = zero;
            for (int j = 0; j < kk; ++j) {      /* velocity of axis kk's origin */
                const frame_t *aj = ax + j;
                const v4d qj = ld4(qd[j] + k);
                const v4d y0 = ld4(aj->v[6] + k), y1 = ld4(aj->v[7] + k);
                const v4d y2 = ld4(aj->v[8] + k);
                if (rev[j]) {
                    const v4d t0 = o0 - ld4(aj->v[9] + k), t1 = o1 - ld4(aj->v[10] + k);
                    const v4d t2 = o2 - ld4(aj->v[11] + k);
                    od0 += (y1 * t2 - y2 * t1) * qj;
                    od1 += (y2 * t0 - y0 * t2) * qj;
                    od2 += (y0 * t1 - y1 * t0) * qj;
                } else {
                    od0 += y0 * qj, od1 += y1 * qj, od2 += y2 * qj;
                }
            }
            if (rev[kk]) {
                /* d/dt [z x (p - o)] = zd x (p - o) + z x (pd - od) */
                const v4d r0 = p0 - o0, r1 = p1 - o1, r2 = p2 - o2;
                const v4d e0 = pd0 - od0, e1 = pd1 - od1, e2 = pd2 - od2;
                const v4d a0 = zd1 * r2 - zd2 * r1, a1 = zd2 * r0 - zd0 * r2;
                const v4d a2 = zd0 * r1 - zd1 * r0;
                const v4d c0 = z1 * e2 - z2 * e1, c1 = z2 * e0 - z0 * e2;
                const v4d c2 = z0 * e1 - z1 * e0;
                v0 += (a0 + c0) * qk, v1 += (a1 + c1) * qk, v2 += (a2 + c2) * qk;
                u0 += zd0 * qk, u1 += zd1 * qk, u2 += zd2 * qk;
                w0 += z0 * qk, w1 += z1 * qk, w2 += z2 * qk;
            } else {
                v0 += zd0 * qk, v1 += zd1 * qk, v2 += zd2 * qk;
            }
        }
        st4(ov[0] + k, v0), st4(ov[1] + k, v1), st4(ov[2] + k, v2);
        st4(ow[0] + k, u0), st4(ow[1] + k, u1), st4(ow[2] + k, u2);
    }
    for (int r = 0; r < 3; ++r) {
        double *restrict b0 = R->b[r], *restrict b1 = R->b[3 + r];
        const double *a = A + k0 * 6;
        for (int k = 0; k < m; ++k) {
            b0[k] = a[k * 6 + r] - ov[r][k];
            b1[k] = a[k * 6 + 3 + r] - ow[r][k];
        }
    }
}

/* The working memory of a kernel that walks a tile's frames and keeps its Jacobian and
 * systems (fk_rates_any, fk_motion_any): frames 0..n and the tool, the Jacobian's linear
 * rows (3 per joint), a row of zeros and one of ones, the systems (64-byte aligned).
 * Returns the block to free (NULL: out of memory). */
typedef struct {
    frame_t *hist, *tool, *pose;
    double *jv, *zeros, *ones;
    rates_t *R;
} tile_work_t;

INLINE char *tile_work(int n, tile_work_t *tw)
{
    const size_t nw = (size_t)(n + 3) * sizeof(frame_t) + (size_t)(3 * n + 2) * FK_BLOCK
                      * sizeof(double) + sizeof(rates_t) + 64;
    char *work = aligned_alloc(64, (nw + 63) / 64 * 64);
    if (!work) return NULL;
    /* zeros to start with: the lanes of a tile past its samples are then initialised
     * (tile_bias computes on them, four lanes at a time, and discards them) */
    memset(work, 0, (nw + 63) / 64 * 64);
    tw->hist = (frame_t *)work;
    tw->tool = tw->hist + n + 1;
    tw->pose = tw->tool + 1;
    tw->jv = (double *)(tw->pose + 1);
    tw->zeros = tw->jv + (size_t)3 * n * FK_BLOCK;
    tw->ones = tw->zeros + FK_BLOCK;
    tw->R = (rates_t *)(((uintptr_t)(tw->ones + FK_BLOCK) + 63) & ~(uintptr_t)63);
    fill(tw->zeros, 0.0, FK_BLOCK);
    fill(tw->ones, 1.0, FK_BLOCK);
    return work;
}

/* plan_pass.c: position error and rotation angle of poses Xa against Xb (N, 4, 4) */
int coopsim_pose_errors(int64_t N, const double *Xa, const double *Xb, double *pos,
                        double *rot);

INLINE int fk_rates_any(int64_t N, int32_t n, const double *q, const double *dh,
                        const double *ch, const double *X_base, int32_t modified,
                        const double *X_tool, const double *V, const double *A,
                        const uint8_t *unreach, double w_min, double damp2, double *w,
                        double *qd, double *resid, double *qdd, uint8_t *singular,
                        int32_t full_tool, double *X, const double *X_target, double *pos,
                        double *rot)
{
    if (n < 1 || n > FK_MAX_JOINTS) return FK_EBADN;
    if (X_target && (!X || !pos || !rot)) return FK_EBADARG;   /* errors need the poses */
    tile_work_t tw;
    char *work = tile_work(n, &tw);
    if (!work) return FK_ENOMEM;
    frame_t *hist = tw.hist, *tool = tw.tool, *pose = tw.pose;
    double *jv = tw.jv, *zeros = tw.zeros;
    rates_t *R = tw.R;
    /* the tool poses X, when asked for: fk_any's (the last frame times X_tool, the full
     * 4 x 4 product, when full_tool; else the last frame), the same bits as coopsim_fk */
    double last[4] = {0.0, 0.0, 0.0, 1.0}, bottom[4][FK_BLOCK] AL;
    if (X && full_tool) tool_full(pose, X_tool, last, 0);
    for (int c = 0; c < 4; ++c) fill(bottom[c], last[c], FK_BLOCK);
    const double *const lastrow[4] = {bottom[0], bottom[1], bottom[2], bottom[3]};
    const double *psrc[16];
    pose_rows(psrc, pose, lastrow);
    double cq[FK_BLOCK] AL, sq[FK_BLOCK] AL, dq[FK_BLOCK] AL;
    const double *jr[6 * FK_MAX_JOINTS];       /* J's rows: jr[e n + i] */
    jacobian_rows(jr, hist, jv, zeros, dh, ch, n, modified);
    const int msz = n <= RT_M ? n : RT_M;
    for (int64_t k0 = 0; k0 < N; k0 += FK_BLOCK) {
        const int m = (int)(N - k0 < FK_BLOCK ? N - k0 : FK_BLOCK);
        walk_frames(hist, q + k0 * n, n, dh, ch, X_base, modified, m, cq, sq, dq);
        tool_split(hist + n, tool, X_tool, 0, m);
        if (X) {
            for (int e = 0; e < 12; ++e)
                memcpy(pose->v[e], hist[n].v[e], (size_t)m * sizeof(double));
            if (full_tool) tool_full(pose, X_tool, last, m);
            put_rows(X + k0 * 16, 16, psrc, 16, m);
            /* their errors against the targets while the tile's poses are in cache
             * (plan_pass.c's function: the same values as a pass of its own) */
            if (X_target)
                coopsim_pose_errors(m, X + k0 * 16, X_target + k0 * 16, pos + k0, rot + k0);
        }
        jacobian_linear(jv, hist, tool, dh, ch, n, modified, m);
        /* Gram matrix G: J^T J (n <= 6) or J J^T (n > 6), each entry stored at once into
         * both its places of G and of S (the system the LU factors in place) */
        for (int a = 0; a < msz; ++a)
            for (int c = a; c < msz; ++c) {
                /* not restrict: for c == a, gt is g and st is sg */
                double *g = R->G[a][c], *gt = R->G[c][a];
                double *sg = R->S[a][c], *st = R->S[c][a];
                if (n <= RT_M) {         /* the sum from 0.0 in row order, in a register */
                    const double *restrict a0 = jr[a], *restrict c0 = jr[c];
                    const double *restrict a1 = jr[n + a], *restrict c1 = jr[n + c];
                    const double *restrict a2 = jr[2 * n + a], *restrict c2 = jr[2 * n + c];
                    const double *restrict a3 = jr[3 * n + a], *restrict c3 = jr[3 * n + c];
                    const double *restrict a4 = jr[4 * n + a], *restrict c4 = jr[4 * n + c];
                    const double *restrict a5 = jr[5 * n + a], *restrict c5 = jr[5 * n + c];
                    /* (c == a: the same value stored twice in each place) */
#pragma omp simd
                    for (int k = 0; k < m; ++k) {
                        const double v = (((((0.0 + a0[k] * c0[k]) + a1[k] * c1[k])
                                            + a2[k] * c2[k]) + a3[k] * c3[k]) + a4[k] * c4[k])
                                         + a5[k] * c5[k];
                        g[k] = v, sg[k] = v;
                        gt[k] = v, st[k] = v;
                    }
                } else {
#pragma omp simd
                    for (int k = 0; k < m; ++k) g[k] = 0.0;
                    for (int i = 0; i < n; ++i) {
                        const double *restrict ja = jr[a * n + i], *restrict jc = jr[c * n + i];
#pragma omp simd
                        for (int k = 0; k < m; ++k) g[k] += ja[k] * jc[k];
                    }
                    memcpy(sg, g, (size_t)m * sizeof(double));
                    if (c != a) {
                        memcpy(gt, g, (size_t)m * sizeof(double));
                        memcpy(st, g, (size_t)m * sizeof(double));
                    }
                }
            }
        /* the manipulability from G's factors; the damping it decides */
        tile_lu(R, msz, m, R->det, R->zero);
        int damped = 0;
        const uint8_t *restrict un = unreach + k0;
        double *restrict wo = w + k0, *restrict l2 = R->lam2;
        const double *restrict dt = R->det;
#pragma omp simd reduction(|:damped)
        for (int k = 0; k < m; ++k) {
            const double wk = sqrt(dt[k] > 0.0 ? dt[k] : 0.0);
            wo[k] = wk;
            const double l = (un[k] != 0) | (wk < w_min) ? damp2 : 0.0;
            l2[k] = l;
            damped |= l != 0.0;
        }
        if (damped) {           /* the system G + lam2 I (G's factors where lam2 is 0) */
            for (int a = 0; a < msz; ++a)
                for (int c = 0; c < msz; ++c) {
                    double *restrict s = R->S[a][c];
                    const double *restrict g = R->G[a][c];
#pragma omp simd
                    for (int k = 0; k < m; ++k) s[k] = g[k] + (a == c ? R->lam2[k] : 0.0);
                }
            tile_lu(R, msz, m, R->det, R->zero);
        }
        /* qd for V */
        for (int e = 0; e < 6; ++e)
            for (int k = 0; k < m; ++k) R->b[e][k] = V[(k0 + k) * 6 + e];
        tile_rates(R, jr, n, m, R->x);
        for (int k = 0; k < m; ++k) singular[k0 + k] = R->zero[k] != 0.0;
        for (int k = 0; k < m; ++k)          /* each sample's row in order */
            for (int i = 0; i < n; ++i) qd[(k0 + k) * n + i] = R->x[i][k];
        /* the residual |J qd - V| */
        double r2[FK_BLOCK] AL;
#pragma omp simd
        for (int k = 0; k < m; ++k) r2[k] = 0.0;
        const int m4 = m & ~3;
        for (int e = 0; e < 6; ++e) {          /* each row's sum in a register (tile_solve) */
            const double *const *je = jr + e * n;
            int k = 0;
            for (; k < m4; k += 4) {
                v4d v = -ld4(R->b[e] + k);
                for (int i = 0; i < n; ++i) v += ld4(je[i] + k) * ld4(R->x[i] + k);
                st4(r2 + k, ld4(r2 + k) + v * v);
            }
            for (; k < m; ++k) {
                double v = -R->b[e][k];
                for (int i = 0; i < n; ++i) v += je[i][k] * R->x[i][k];
                r2[k] += v * v;
            }
        }
#pragma omp simd
        for (int k = 0; k < m; ++k) resid[k0 + k] = sqrt(r2[k]);
        if (!A) continue;
        tile_bias(R, hist, tool, jr, dh, ch, n, modified, m, R->x, A, k0);
        double (*xq)[FK_BLOCK] = R->x;      /* qd is written out: reuse its rows */
        tile_rates(R, jr, n, m, xq);
        for (int k = 0; k < m; ++k)
            for (int i = 0; i < n; ++i) qdd[(k0 + k) * n + i] = xq[i][k];
    }
    free(work);
    return FK_OK;
}

/* ---- joint motions: tool poses, twists and manipulability in one pass --------------
 *
 * Tool poses X (N, 4, 4), twists V = J qd (N, 6) and manipulability w (N,) of joint
 * values q and rates qd (N, n): coopsim_fk_jacobian's X and J, then rates.c's
 * coopsim_twist_manip of that J (w = sqrt(det G), G = J^T J for n < 6 and J J^T for
 * n >= 6, eliminated without pivoting, 0 at an exactly zero pivot), with the same
 * operations in the same order, so the same bits; but the Jacobian stays in the tile
 * (not written out and read back) and the samples of a tile are side by side in vector
 * lanes for the twists and the eliminations as well. */
INLINE int fk_motion_any(int64_t N, int32_t n, const double *q, const double *dh,
                         const double *ch, const double *X_base, int32_t modified,
                         const double *X_tool, int32_t rot_tool, const double *qd, double *X,
                         double *V, double *w)
{
    if (n < 1 || n > FK_MAX_JOINTS) return FK_EBADN;
    tile_work_t tw;
    char *work = tile_work(n, &tw);
    if (!work) return FK_ENOMEM;
    frame_t *hist = tw.hist, *tool = tw.tool;
    double *jv = tw.jv, *zeros = tw.zeros, *ones = tw.ones;
    rates_t *R = tw.R;
    double cq[FK_BLOCK] AL, sq[FK_BLOCK] AL, dq[FK_BLOCK] AL;
    const double *const lastrow[4] = {zeros, zeros, zeros, ones};
    const double *xsrc[16], *jr[6 * FK_MAX_JOINTS], *vsrc[6];
    pose_rows(xsrc, tool, lastrow);
    if (!rot_tool)                          /* tool axes are frame n's */
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) xsrc[r * 4 + c] = hist[n].v[c * 3 + r];
    jacobian_rows(jr, hist, jv, zeros, dh, ch, n, modified);
    for (int e = 0; e < 6; ++e) vsrc[e] = R->b[e];
    const int msz = n >= 6 ? 6 : n, rows_side = n >= 6;
    for (int64_t k0 = 0; k0 < N; k0 += FK_BLOCK) {
        const int m = (int)(N - k0 < FK_BLOCK ? N - k0 : FK_BLOCK);
        walk_frames(hist, q + k0 * n, n, dh, ch, X_base, modified, m, cq, sq, dq);
        tool_split(hist + n, tool, X_tool, rot_tool, m);
        jacobian_linear(jv, hist, tool, dh, ch, n, modified, m);
        put_rows(X + k0 * 16, 16, xsrc, 16, m);
        /* V = J qd: per row the joints in order, from 0.0 (twist_loop's sums) */
        const double *qb = qd + k0 * n;
        for (int i = 0; i < n; ++i)
            for (int k = 0; k < m; ++k) R->x[i][k] = qb[k * n + i];
        for (int e = 0; e < 6; ++e) {
            double *restrict v = R->b[e];
#pragma omp simd
            for (int k = 0; k < m; ++k) v[k] = 0.0;
            for (int i = 0; i < n; ++i) {
                const double *restrict je = jr[e * n + i], *restrict xi = R->x[i];
#pragma omp simd
                for (int k = 0; k < m; ++k) v[k] += je[k] * xi[k];
            }
        }
        put_rows(V + k0 * 6, 6, vsrc, 6, m);
        /* the Gram matrix as rates.c's gram() sums it, then its elimination */
        for (int a = 0; a < msz; ++a)
            for (int c = a; c < msz; ++c) {
                double *restrict g = R->S[a][c];
#pragma omp simd
                for (int k = 0; k < m; ++k) g[k] = 0.0;
                const int terms = rows_side ? n : 6;
                for (int i = 0; i < terms; ++i) {
                    const double *restrict ja = rows_side ? jr[a * n + i] : jr[i * n + a];
                    const double *restrict jc = rows_side ? jr[c * n + i] : jr[i * n + c];
#pragma omp simd
                    for (int k = 0; k < m; ++k) g[k] += ja[k] * jc[k];
                }
                if (c != a) memcpy(R->S[c][a], g, (size_t)m * sizeof(double));
            }
        tile_lu(R, msz, m, R->det, R->zero);
        double *restrict wo = w + k0;
#pragma omp simd
        for (int k = 0; k < m; ++k)
            wo[k] = R->zero[k] != 0.0 ? 0.0 : sqrt(R->det[k] > 0.0 ? R->det[k] : 0.0);
    }
    free(work);
    return FK_OK;
}

COOPSIM_KERNEL int coopsim_fk_motion(int64_t N, int32_t n, const double *q, const double *dh,
                                     const double *X_base, int32_t modified,
                                     const double *X_tool, int32_t rot_tool,
                                     const double *qd, double *X, double *V, double *w)
{
    return fk_motion_any(N, n, q, dh, NULL, X_base, modified, X_tool, rot_tool, qd, X, V, w);
}

COOPSIM_KERNEL int coopsim_chain_fk_motion(int64_t N, int32_t n, const double *q,
                                           const double *ch, const double *X_base,
                                           const double *X_tool, int32_t rot_tool,
                                           const double *qd, double *X, double *V, double *w)
{
    return fk_motion_any(N, n, q, NULL, ch, X_base, 0, X_tool, rot_tool, qd, X, V, w);
}

/* Joint rates qd, accelerations qdd (N, n), manipulability w and residual resid (N,) of
 * a DH arm along tool twists V and their derivatives A (N, 6) in its base frame (A NULL:
 * no qdd); see fk_rates_any. X (N, 4, 4), when not NULL, receives the tool poses of q,
 * coopsim_fk's (the same bits): the last frame times X_tool when full_tool, else the last
 * frame (coopsim_fk's X_tool NULL). X_target (N, 4, 4), when not NULL (X then given),
 * the poses asked for: pos and rot (N,) receive coopsim_pose_errors of X against them. */
COOPSIM_KERNEL int coopsim_fk_rates(int64_t N, int32_t n, const double *q, const double *dh,
                                    const double *X_base, int32_t modified,
                                    const double *X_tool, const double *V, const double *A,
                                    const uint8_t *unreach, double w_min, double damp2,
                                    double *w, double *qd, double *resid, double *qdd,
                                    uint8_t *singular, int32_t full_tool, double *X,
                                    const double *X_target, double *pos, double *rot)
{
    return fk_rates_any(N, n, q, dh, NULL, X_base, modified, X_tool, V, A, unreach, w_min,
                        damp2, w, qd, resid, qdd, singular, full_tool, X, X_target, pos,
                        rot);
}

/* the same for a general chain (table ch, see chain_step) */
COOPSIM_KERNEL int coopsim_chain_fk_rates(int64_t N, int32_t n, const double *q,
                                          const double *ch, const double *X_base,
                                          const double *X_tool, const double *V,
                                          const double *A, const uint8_t *unreach,
                                          double w_min, double damp2, double *w, double *qd,
                                          double *resid, double *qdd, uint8_t *singular,
                                          int32_t full_tool, double *X,
                                          const double *X_target, double *pos, double *rot)
{
    return fk_rates_any(N, n, q, NULL, ch, X_base, 0, X_tool, V, A, unreach, w_min, damp2, w,
                        qd, resid, qdd, singular, full_tool, X, X_target, pos, rot);
}
