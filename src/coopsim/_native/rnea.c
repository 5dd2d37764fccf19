/* Batched recursive Newton-Euler inverse dynamics of a DH arm or a general chain, with
 * the drive terms (reflected rotor inertia, viscous and Coulomb friction).
 *
 * The compiled twin of coopsim.dynamics.rnea (`rnea`, `drive_torques`): the same
 * recursion in the base frame B with the same operations in the same order, so both
 * agree to round-off (the tests ask 1e-12 relative). The joint frames come from the FK
 * kernel of fk.c (coopsim_fk_tile: the frames the numpy kernel gets from
 * coopsim.robots.kinematics.fk_frames), a tile of samples at a time, left
 * structure-of-arrays; the recursion then runs joint by joint over the whole tile, each
 * step a loop over the tile's samples (`#pragma omp simd`: the samples side by side in
 * vector lanes, the same operations on each as on one sample, so a sample's torques do
 * not depend on the other samples of its tile).
 *
 * Inputs (all float64, C order):
 *   q, qd, qdd   (N, n)
 *   dh           the DH table (8, n) of fk.c, or NULL with ch: a chain table (n, 16)
 *   X_base       (4, 4); modified: modified DH (ignored for a chain)
 *   link         (n, 13): mass, com (3, link frame i), inertia about the com (3 x 3,
 *                row-major, axes of frame i)
 *   g            (3,) gravity in B
 *   tool         (3,) the tool point in the last frame, or NULL (its origin)
 *   f_ext        wrench [f; n] the environment applies at the tool point (B, moment
 *                about the tool point), f_stride 0 (one for all samples) or 6 (N, 6);
 *                NULL: none
 *   drive        (3, n): G^2 J_m, viscous B, Coulomb tau_C; or NULL
 *   flags        1: friction terms, 2: rotor inertia term (with drive only)
 *   deadband     joint speed below which Coulomb friction is 0
 *   tau          (N, n) out
 */
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "simd_math.h"

#define RT 64                    /* samples per tile: fk.c's FK_BLOCK (checked) */
#define RNEA_MAX_JOINTS 32

enum { RNEA_OK = 0, RNEA_ENOMEM = -1, RNEA_EBADN = -2 };

/* fk.c */
int coopsim_fk_tile(int32_t m, int32_t n, const double *q, const double *dh,
                    const double *ch, const double *X_base, int32_t modified, double *hist);
int coopsim_fk_tile_size(void);

#ifndef INLINE
#define INLINE static inline __attribute__((always_inline))
#endif

/* a tile's frame j, component e (c * 3 + r: row r of axis x, y, z or of the origin p) */
#define FR(hist, j, e) ((hist) + ((size_t)12 * (j) + (e)) * RT)
/* a tile's 3-vector rows: v[c] is component c of every sample */
typedef double row3_t[3][RT];

/* one joint's state over the tile, kept from the forward pass for the backward one */
typedef struct {
    row3_t w, dw, ao;            /* angular velocity, acceleration, origin's acceleration */
} joint_state_t;

/* the recursion's rows of a tile, in one allocation sized for the arm's n joints */
typedef struct {
    joint_state_t *base;         /* base[0]: before the first joint (w = dw = 0, ao = -g);
                                    base[1 + i]: joint i */
    double (*qd)[RT], (*qdd)[RT];  /* the tile's joint rates, one row per joint */
    row3_t ptool, f, mo;         /* the tool point, the force and moment carried inwards */
} rnea_work_t;

#define JS(wk, i) ((wk)->base + 1 + (i))

/* a 3-vector of one vector lane, by value (so that the loops below stay vector loops) */
typedef struct {
    double x, y, z;
} lane3_t;

/* (a + dw x r) + w x (w x r), the acceleration of the point r from a frame's origin
 * (its acceleration a, the frame's w and dw), the products of rnea.py's cross3 in its
 * order */
INLINE lane3_t point_accel(lane3_t w, lane3_t d, lane3_t r, lane3_t a)
{
    const double t10 = d.y * r.z - d.z * r.y, t11 = d.z * r.x - d.x * r.z,
                 t12 = d.x * r.y - d.y * r.x;
    const double t20 = w.y * r.z - w.z * r.y, t21 = w.z * r.x - w.x * r.z,
                 t22 = w.x * r.y - w.y * r.x;
    const double t30 = w.y * t22 - w.z * t21, t31 = w.z * t20 - w.x * t22,
                 t32 = w.x * t21 - w.y * t20;
    return (lane3_t){(a.x + t10) + t30, (a.y + t11) + t31, (a.z + t12) + t32};
}

/* forward pass, joint i of the tile: its axis frame's w, dw, ao from the joint's
 * before (is_rev a constant where it is inlined: each kind one branch-free loop) */
INLINE void forward_joint(int m, int i, int is_rev, int modified,
                          const double *restrict hist, rnea_work_t *restrict wk)
{
    const int ja = modified ? i + 1 : i;             /* joint i's axis frame */
    const double *restrict z0 = FR(hist, ja, 6), *restrict z1 = FR(hist, ja, 7),
                 *restrict z2 = FR(hist, ja, 8);
    const double *restrict o0 = FR(hist, ja, 9), *restrict o1 = FR(hist, ja, 10),
                 *restrict o2 = FR(hist, ja, 11);
    /* the previous joint's origin (frame 0's before the first) */
    const int jp = i == 0 ? 0 : (modified ? i : i - 1);
    const double *restrict p0 = FR(hist, jp, 9), *restrict p1 = FR(hist, jp, 10),
                 *restrict p2 = FR(hist, jp, 11);
    const joint_state_t *restrict prev = JS(wk, i - 1);    /* (i = 0: base[0]) */
    joint_state_t *restrict cur = JS(wk, i);
    const double *restrict qdi = wk->qd[i], *restrict qddi = wk->qdd[i];
#pragma omp simd
    for (int k = 0; k < m; ++k) {
        double w0 = prev->w[0][k], w1 = prev->w[1][k], w2 = prev->w[2][k];
        double d0 = prev->dw[0][k], d1 = prev->dw[1][k], d2 = prev->dw[2][k];
        /* the origin's acceleration carried from the joint before, over r */
        const lane3_t ac = point_accel(
            (lane3_t){w0, w1, w2}, (lane3_t){d0, d1, d2},
            (lane3_t){o0[k] - p0[k], o1[k] - p1[k], o2[k] - p2[k]},
            (lane3_t){prev->ao[0][k], prev->ao[1][k], prev->ao[2][k]});
        double a0 = ac.x, a1 = ac.y, a2 = ac.z;
        const double zk0 = z0[k], zk1 = z1[k], zk2 = z2[k], v = qdi[k], dv = qddi[k];
        const double u0 = zk0 * v, u1 = zk1 * v, u2 = zk2 * v;      /* z qd */
        const double c0 = w1 * u2 - w2 * u1, c1 = w2 * u0 - w0 * u2,
                     c2 = w0 * u1 - w1 * u0;                       /* w x z qd */
        /* revolute: dw += z qdd + w x z qd, w += z qd; prismatic: ao += 2 w x z qd
         * + z qdd (is_rev is a constant here: one of the two is kept) */
        const double e0 = (d0 + zk0 * dv) + c0, e1 = (d1 + zk1 * dv) + c1,
                     e2 = (d2 + zk2 * dv) + c2;
        const double b0 = (a0 + 2.0 * c0) + zk0 * dv, b1 = (a1 + 2.0 * c1) + zk1 * dv,
                     b2 = (a2 + 2.0 * c2) + zk2 * dv;
        d0 = is_rev ? e0 : d0, d1 = is_rev ? e1 : d1, d2 = is_rev ? e2 : d2;
        w0 = is_rev ? w0 + u0 : w0, w1 = is_rev ? w1 + u1 : w1,
        w2 = is_rev ? w2 + u2 : w2;
        a0 = is_rev ? a0 : b0, a1 = is_rev ? a1 : b1, a2 = is_rev ? a2 : b2;
        cur->w[0][k] = w0, cur->w[1][k] = w1, cur->w[2][k] = w2;
        cur->dw[0][k] = d0, cur->dw[1][k] = d1, cur->dw[2][k] = d2;
        cur->ao[0][k] = a0, cur->ao[1][k] = a1, cur->ao[2][k] = a2;
    }
}

/* backward pass, joint i of the tile: link i's Newton-Euler terms added to the force
 * and moment carried inwards, and joint i's torque (or force) into tau (the tile's rows,
 * stride n) */
INLINE void backward_joint(int m, int i, int n, int is_rev, int modified,
                           const double *restrict hist, const double *link,
                           rnea_work_t *restrict wk, double *tau)
{
    const int ja = modified ? i + 1 : i, jl = i + 1;
    const double *lk = link + 13 * i;
    const double mass = lk[0], cm0 = lk[1], cm1 = lk[2], cm2 = lk[3];
    const double I00 = lk[4], I01 = lk[5], I02 = lk[6], I10 = lk[7], I11 = lk[8],
                 I12 = lk[9], I20 = lk[10], I21 = lk[11], I22 = lk[12];
    /* link i's frame: R[r][c] = component c * 3 + r, origin l */
    const double *restrict R00 = FR(hist, jl, 0), *restrict R10 = FR(hist, jl, 1),
                 *restrict R20 = FR(hist, jl, 2), *restrict R01 = FR(hist, jl, 3),
                 *restrict R11 = FR(hist, jl, 4), *restrict R21 = FR(hist, jl, 5),
                 *restrict R02 = FR(hist, jl, 6), *restrict R12 = FR(hist, jl, 7),
                 *restrict R22 = FR(hist, jl, 8), *restrict l0 = FR(hist, jl, 9),
                 *restrict l1 = FR(hist, jl, 10), *restrict l2 = FR(hist, jl, 11);
    const double *restrict z0 = FR(hist, ja, 6), *restrict z1 = FR(hist, ja, 7),
                 *restrict z2 = FR(hist, ja, 8);
    const double *restrict o0 = FR(hist, ja, 9), *restrict o1 = FR(hist, ja, 10),
                 *restrict o2 = FR(hist, ja, 11);
    /* the point the outer wrench acts at: the tool point, then joint i+1's origin */
    const int outer = i == n - 1;
    const int jn = modified ? i + 2 : i + 1;
    const double *restrict n0 = outer ? wk->ptool[0] : FR(hist, jn, 9),
                 *restrict n1 = outer ? wk->ptool[1] : FR(hist, jn, 10),
                 *restrict n2 = outer ? wk->ptool[2] : FR(hist, jn, 11);
    const joint_state_t *restrict js = JS(wk, i);
    double *restrict f0 = wk->f[0], *restrict f1 = wk->f[1], *restrict f2 = wk->f[2];
    double *restrict m0 = wk->mo[0], *restrict m1 = wk->mo[1], *restrict m2 = wk->mo[2];
    double *ti = tau + i;
#pragma omp simd
    for (int k = 0; k < m; ++k) {
        const double r00 = R00[k], r01 = R01[k], r02 = R02[k], r10 = R10[k],
                     r11 = R11[k], r12 = R12[k], r20 = R20[k], r21 = R21[k],
                     r22 = R22[k];
        const double O0 = o0[k], O1 = o1[k], O2 = o2[k];
        /* rc: the centre of mass from joint i's origin, (l + R com) - o */
        const double rc0 = (l0[k] + ((r00 * cm0 + r01 * cm1) + r02 * cm2)) - O0;
        const double rc1 = (l1[k] + ((r10 * cm0 + r11 * cm1) + r12 * cm2)) - O1;
        const double rc2 = (l2[k] + ((r20 * cm0 + r21 * cm1) + r22 * cm2)) - O2;
        const double w0 = js->w[0][k], w1 = js->w[1][k], w2 = js->w[2][k];
        const double d0 = js->dw[0][k], d1 = js->dw[1][k], d2 = js->dw[2][k];
        /* the centre of mass's acceleration ac, Fi = mass ac */
        const lane3_t ac = point_accel((lane3_t){w0, w1, w2}, (lane3_t){d0, d1, d2},
                                       (lane3_t){rc0, rc1, rc2},
                                       (lane3_t){js->ao[0][k], js->ao[1][k], js->ao[2][k]});
        const double F0 = mass * ac.x, F1 = mass * ac.y, F2 = mass * ac.z;
        /* wl = R^T w, dwl = R^T dw (rows of R summed, as _rot_t) */
        const double wl0 = (r00 * w0 + r10 * w1) + r20 * w2;
        const double wl1 = (r01 * w0 + r11 * w1) + r21 * w2;
        const double wl2 = (r02 * w0 + r12 * w1) + r22 * w2;
        const double dl0 = (r00 * d0 + r10 * d1) + r20 * d2;
        const double dl1 = (r01 * d0 + r11 * d1) + r21 * d2;
        const double dl2 = (r02 * d0 + r12 * d1) + r22 * d2;
        /* Euler's equation in the link frame: I dwl + wl x (I wl) */
        const double Id0 = (I00 * dl0 + I01 * dl1) + I02 * dl2;
        const double Id1 = (I10 * dl0 + I11 * dl1) + I12 * dl2;
        const double Id2 = (I20 * dl0 + I21 * dl1) + I22 * dl2;
        const double Iw0 = (I00 * wl0 + I01 * wl1) + I02 * wl2;
        const double Iw1 = (I10 * wl0 + I11 * wl1) + I12 * wl2;
        const double Iw2 = (I20 * wl0 + I21 * wl1) + I22 * wl2;
        const double e0 = Id0 + (wl1 * Iw2 - wl2 * Iw1);
        const double e1 = Id1 + (wl2 * Iw0 - wl0 * Iw2);
        const double e2 = Id2 + (wl0 * Iw1 - wl1 * Iw0);
        /* back in B: Nm = R eul; rf = rc x Fi; mm = (next - o) x f */
        const double N0 = (r00 * e0 + r01 * e1) + r02 * e2;
        const double N1 = (r10 * e0 + r11 * e1) + r12 * e2;
        const double N2 = (r20 * e0 + r21 * e1) + r22 * e2;
        const double rf0 = rc1 * F2 - rc2 * F1, rf1 = rc2 * F0 - rc0 * F2,
                     rf2 = rc0 * F1 - rc1 * F0;
        const double dd0 = n0[k] - O0, dd1 = n1[k] - O1, dd2 = n2[k] - O2;
        const double ff0 = f0[k], ff1 = f1[k], ff2 = f2[k];
        const double mm0 = dd1 * ff2 - dd2 * ff1, mm1 = dd2 * ff0 - dd0 * ff2,
                     mm2 = dd0 * ff1 - dd1 * ff0;
        const double M0 = (m0[k] + mm0) + (N0 + rf0);
        const double M1 = (m1[k] + mm1) + (N1 + rf1);
        const double M2 = (m2[k] + mm2) + (N2 + rf2);
        const double G0 = ff0 + F0, G1 = ff1 + F1, G2 = ff2 + F2;
        m0[k] = M0, m1[k] = M1, m2[k] = M2;
        f0[k] = G0, f1[k] = G1, f2[k] = G2;
        const double zk0 = z0[k], zk1 = z1[k], zk2 = z2[k];
        ti[(ptrdiff_t)k * n] = is_rev ? (zk0 * M0 + zk1 * M1) + zk2 * M2
                                      : (zk0 * G0 + zk1 * G1) + zk2 * G2;
    }
}

/* The recursion of rnea.py over a tile of m samples, frames in hist (see FR); qd, qdd
 * the tile's rows of the (N, n) inputs; tau its rows of the output. Each statement below
 * is, per sample, the scalar operation of rnea.py in the same order (cross products as
 * in spatial.cross3, rotations as _rot / _rot_t). */
INLINE void rnea_tile(int m, int n, const double *restrict hist, const double *qd,
                      const double *qdd, const double *rev, int modified,
                      const double *link, const double *tool, const double *fe,
                      int64_t f_stride, rnea_work_t *restrict wk,
                      double *tau)
{
    for (int i = 0; i < n; ++i) {
        double *restrict a = wk->qd[i], *restrict b = wk->qdd[i];
        for (int k = 0; k < m; ++k) a[k] = qd[(ptrdiff_t)k * n + i], b[k] = qdd[(ptrdiff_t)k * n + i];
    }

    /* forward pass: w, dw, ao of each joint's axis frame */
    for (int i = 0; i < n; ++i) {
        if (rev[i] != 0.0)
            forward_joint(m, i, 1, modified, hist, wk);
        else
            forward_joint(m, i, 0, modified, hist, wk);
    }

    /* the tool point: frame n's origin + its axes @ tool (rnea.py: of + Rf @ t) */
    {
        const double *restrict x0 = FR(hist, n, 0), *restrict x1 = FR(hist, n, 1),
                     *restrict x2 = FR(hist, n, 2), *restrict y0 = FR(hist, n, 3),
                     *restrict y1 = FR(hist, n, 4), *restrict y2 = FR(hist, n, 5),
                     *restrict zz0 = FR(hist, n, 6), *restrict zz1 = FR(hist, n, 7),
                     *restrict zz2 = FR(hist, n, 8), *restrict q0 = FR(hist, n, 9),
                     *restrict q1 = FR(hist, n, 10), *restrict q2 = FR(hist, n, 11);
        double *restrict pt0 = wk->ptool[0], *restrict pt1 = wk->ptool[1],
               *restrict pt2 = wk->ptool[2];
        if (tool) {
            const double tt0 = tool[0], tt1 = tool[1], tt2 = tool[2];
#pragma omp simd
            for (int k = 0; k < m; ++k) {
                pt0[k] = q0[k] + ((x0[k] * tt0 + y0[k] * tt1) + zz0[k] * tt2);
                pt1[k] = q1[k] + ((x1[k] * tt0 + y1[k] * tt1) + zz1[k] * tt2);
                pt2[k] = q2[k] + ((x2[k] * tt0 + y2[k] * tt1) + zz2[k] * tt2);
            }
        } else {
            memcpy(pt0, q0, sizeof(double) * (size_t)m);
            memcpy(pt1, q1, sizeof(double) * (size_t)m);
            memcpy(pt2, q2, sizeof(double) * (size_t)m);
        }
    }

    /* backward pass: the force and moment the link inwards of joint i carries, from the
     * tool's wrench (minus what the environment applies) and each link's Newton-Euler
     * terms */
    for (int c = 0; c < 3; ++c) {
        double *restrict f = wk->f[c], *restrict mo = wk->mo[c];
        if (!fe) {
            for (int k = 0; k < m; ++k) f[k] = 0.0, mo[k] = 0.0;
        } else {
            for (int k = 0; k < m; ++k)
                f[k] = -fe[k * f_stride + c], mo[k] = -fe[k * f_stride + 3 + c];
        }
    }
    for (int i = n - 1; i >= 0; --i) {
        if (rev[i] != 0.0)
            backward_joint(m, i, n, 1, modified, hist, link, wk, tau);
        else
            backward_joint(m, i, n, 0, modified, hist, link, wk, tau);
    }
}

/* the drive terms added to a tile's torques (rnea.py's drive_torques, in its order) */
INLINE void drive_tile(int m, int n, const double *qd, const double *qdd,
                       const double *drive, int flags, double deadband, double *tau)
{
    const double *gj = drive, *B = drive + n, *tc = drive + 2 * n;
    for (int i = 0; i < n; ++i) {
        const double gi = gj[i], bi = B[i], ci = tc[i];
#pragma omp simd
        for (int k = 0; k < m; ++k) {
            const double v = qd[(ptrdiff_t)k * n + i], a = qdd[(ptrdiff_t)k * n + i];
            double dt = 0.0;
            if (flags & 2) dt = gi * a;
            if (flags & 1) {
                const double sg = fabs(v) > deadband ? (v > 0.0 ? 1.0 : (v < 0.0 ? -1.0 : 0.0))
                                                     : 0.0;
                dt = (dt + bi * v) + ci * sg;
            }
            tau[(ptrdiff_t)k * n + i] = tau[(ptrdiff_t)k * n + i] + dt;
        }
    }
}

COOPSIM_KERNEL int coopsim_rnea(int64_t N, int32_t n, const double *q, const double *qd,
                                const double *qdd, const double *dh, const double *ch,
                                const double *X_base, int32_t modified, const double *link,
                                const double *g, const double *tool, const double *f_ext,
                                int64_t f_stride, const double *drive, int32_t flags,
                                double deadband, double *tau)
{
    if (n < 1 || n > RNEA_MAX_JOINTS || (!dh && !ch)) return RNEA_EBADN;
    if (coopsim_fk_tile_size() != RT) return RNEA_EBADN;
    if (N <= 0) return RNEA_OK;
    if (ch) modified = 0;
    /* the tile's frames, then the recursion's rows (each part 64-byte aligned) */
    const size_t nh = sizeof(double) * (size_t)(12 * (n + 1) * RT);
    const size_t ns = sizeof(joint_state_t) * (size_t)(n + 1);
    const size_t nq = sizeof(double) * (size_t)(n * RT);
    const size_t total = (nh + ns + 2 * nq + sizeof(rnea_work_t) + 63) & ~(size_t)63;
    char *mem = aligned_alloc(64, total);      /* (a multiple of the alignment) */
    if (!mem) return RNEA_ENOMEM;
    double *hist = (double *)mem;
    rnea_work_t *wk = (rnea_work_t *)(mem + nh + ns + 2 * nq);
    wk->base = (joint_state_t *)(mem + nh);
    wk->qd = (double (*)[RT])(mem + nh + ns);
    wk->qdd = (double (*)[RT])(mem + nh + ns + nq);
    for (int c = 0; c < 3; ++c)
        for (int k = 0; k < RT; ++k)
            wk->base->w[c][k] = 0.0, wk->base->dw[c][k] = 0.0, wk->base->ao[c][k] = -g[c];
    double rev[RNEA_MAX_JOINTS];
    for (int i = 0; i < n; ++i) rev[i] = dh ? dh[7 * n + i] : ch[16 * i + 12];
    for (int64_t k0 = 0; k0 < N; k0 += RT) {
        const int m = (int)(N - k0 < RT ? N - k0 : RT);
        const int err = coopsim_fk_tile(m, n, q + k0 * n, dh, ch, X_base, modified, hist);
        if (err) {
            free(mem);
            return err;
        }
        const double *fe = f_ext ? f_ext + k0 * f_stride : NULL;
        rnea_tile(m, n, hist, qd + k0 * n, qdd + k0 * n, rev, modified, link, tool, fe, f_stride,
                  wk, tau + k0 * n);
        if (drive) drive_tile(m, n, qd + k0 * n, qdd + k0 * n, drive, flags, deadband,
                              tau + k0 * n);
    }
    free(mem);
    return RNEA_OK;
}

/* Torque statistics of a block of RNEA results (the dynamics stage's limit check):
 *   worst[s]   max over joints of |tau[s, i]| / tau_max[i] (0 where tau_max is inf)
 *   peak[i], peak_at[i]  the running largest |tau[., i]| and its sample (offset + s);
 *              a later equal value does not replace the first
 * Returns the number of non-finite torques (the caller then names the bad input). */
int64_t coopsim_torque_stats(int64_t B, int32_t n, const double *tau, const double *tau_max,
                             double *worst, double *peak, int64_t *peak_at, int64_t offset)
{
    int64_t bad = 0;
    for (int64_t s = 0; s < B; ++s) {
        const double *t = tau + s * n;
        double w = 0.0;
        for (int i = 0; i < n; ++i) {
            const double a = fabs(t[i]);
            if (!isfinite(a)) {
                ++bad;
                continue;
            }
            const double r = a / tau_max[i];
            if (r > w) w = r;
            if (a > peak[i]) peak[i] = a, peak_at[i] = offset + s;
        }
        worst[s] = w;
    }
    return bad;
}
