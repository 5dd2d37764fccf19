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

/* a 3-vector of one vector lane, by value: the helpers below are vec3.h's cross, rot and
 * rot_t (the same products in the same order) on values, not pointers (with vec3.h's
 * pointer arguments GCC leaves the sample loops scalar: 193 against 84 ns per
 * robot-sample, measured) */
typedef struct {
    double x, y, z;
} lane3_t;

/* u x v, the products and differences of coopsim.spatial.cross3 */
INLINE lane3_t cross_l(lane3_t u, lane3_t v)
{
    return (lane3_t){u.y * v.z - u.z * v.y, u.z * v.x - u.x * v.z, u.x * v.y - u.y * v.x};
}

/* M v for M given by its columns c0, c1, c2 (rnea.py's _rot: a sum of columns) */
INLINE lane3_t mat_vec(lane3_t c0, lane3_t c1, lane3_t c2, lane3_t v)
{
    return (lane3_t){(c0.x * v.x + c1.x * v.y) + c2.x * v.z,
                     (c0.y * v.x + c1.y * v.y) + c2.y * v.z,
                     (c0.z * v.x + c1.z * v.y) + c2.z * v.z};
}

/* M^T v for M given by its columns (rnea.py's _rot_t: a sum of rows) */
INLINE lane3_t mat_t_vec(lane3_t c0, lane3_t c1, lane3_t c2, lane3_t v)
{
    return (lane3_t){(c0.x * v.x + c0.y * v.y) + c0.z * v.z,
                     (c1.x * v.x + c1.y * v.y) + c1.z * v.z,
                     (c2.x * v.x + c2.y * v.y) + c2.z * v.z};
}

/* (a + dw x r) + w x (w x r), the acceleration of the point r from a frame's origin
 * (its acceleration a, the frame's w and dw) */
INLINE lane3_t point_accel(lane3_t w, lane3_t d, lane3_t r, lane3_t a)
{
    const lane3_t t1 = cross_l(d, r), t3 = cross_l(w, cross_l(w, r));
    return (lane3_t){(a.x + t1.x) + t3.x, (a.y + t1.y) + t3.y, (a.z + t1.z) + t3.z};
}

/* the lane k of three rows */
INLINE lane3_t lane(const double *restrict x, const double *restrict y,
                    const double *restrict z, int k)
{
    return (lane3_t){x[k], y[k], z[k]};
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
        /* w x z qd */
        const lane3_t c = cross_l((lane3_t){w0, w1, w2}, (lane3_t){u0, u1, u2});
        const double c0 = c.x, c1 = c.y, c2 = c.z;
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
    const double mass = lk[0];
    const lane3_t com = {lk[1], lk[2], lk[3]};
    /* the inertia about the centre of mass (row-major in lk[4..12]) by its columns */
    const lane3_t Ic0 = {lk[4], lk[7], lk[10]}, Ic1 = {lk[5], lk[8], lk[11]},
                  Ic2 = {lk[6], lk[9], lk[12]};
    /* link i's frame: axes x, y, z (the columns of R) and origin l */
    const double *restrict Rx0 = FR(hist, jl, 0), *restrict Rx1 = FR(hist, jl, 1),
                 *restrict Rx2 = FR(hist, jl, 2), *restrict Ry0 = FR(hist, jl, 3),
                 *restrict Ry1 = FR(hist, jl, 4), *restrict Ry2 = FR(hist, jl, 5),
                 *restrict Rz0 = FR(hist, jl, 6), *restrict Rz1 = FR(hist, jl, 7),
                 *restrict Rz2 = FR(hist, jl, 8), *restrict l0 = FR(hist, jl, 9),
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
        const lane3_t Rx = lane(Rx0, Rx1, Rx2, k), Ry = lane(Ry0, Ry1, Ry2, k),
                      Rz = lane(Rz0, Rz1, Rz2, k);
        const lane3_t o = lane(o0, o1, o2, k), l = lane(l0, l1, l2, k);
        const lane3_t w = lane(js->w[0], js->w[1], js->w[2], k);
        const lane3_t dw = lane(js->dw[0], js->dw[1], js->dw[2], k);
        /* rc: the centre of mass from joint i's origin, (l + R com) - o */
        const lane3_t Rc = mat_vec(Rx, Ry, Rz, com);
        const lane3_t rc = {(l.x + Rc.x) - o.x, (l.y + Rc.y) - o.y, (l.z + Rc.z) - o.z};
        /* the centre of mass's acceleration ac, Fi = mass ac */
        const lane3_t ac = point_accel(w, dw, rc, lane(js->ao[0], js->ao[1], js->ao[2], k));
        const lane3_t F = {mass * ac.x, mass * ac.y, mass * ac.z};
        /* Euler's equation in the link frame: I dwl + wl x (I wl), wl = R^T w,
         * dwl = R^T dw; then back in B: Nm = R eul */
        const lane3_t wl = mat_t_vec(Rx, Ry, Rz, w), dl = mat_t_vec(Rx, Ry, Rz, dw);
        const lane3_t Id = mat_vec(Ic0, Ic1, Ic2, dl);
        const lane3_t gy = cross_l(wl, mat_vec(Ic0, Ic1, Ic2, wl));
        const lane3_t Nm = mat_vec(Rx, Ry, Rz,
                                   (lane3_t){Id.x + gy.x, Id.y + gy.y, Id.z + gy.z});
        /* rf = rc x Fi; mm = (next - o) x f */
        const lane3_t rf = cross_l(rc, F);
        const lane3_t f = lane(f0, f1, f2, k);
        const lane3_t mm = cross_l((lane3_t){n0[k] - o.x, n1[k] - o.y, n2[k] - o.z}, f);
        const lane3_t M = {(m0[k] + mm.x) + (Nm.x + rf.x), (m1[k] + mm.y) + (Nm.y + rf.y),
                           (m2[k] + mm.z) + (Nm.z + rf.z)};
        const lane3_t G = {f.x + F.x, f.y + F.y, f.z + F.z};
        m0[k] = M.x, m1[k] = M.y, m2[k] = M.z;
        f0[k] = G.x, f1[k] = G.y, f2[k] = G.z;
        const lane3_t z = lane(z0, z1, z2, k), v = is_rev ? M : G;
        ti[(ptrdiff_t)k * n] = (z.x * v.x + z.y * v.y) + z.z * v.z;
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
        for (int k = 0; k < m; ++k)
            a[k] = qd[(ptrdiff_t)k * n + i], b[k] = qdd[(ptrdiff_t)k * n + i];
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
                const double sg =
                    fabs(v) > deadband ? (v > 0.0 ? 1.0 : (v < 0.0 ? -1.0 : 0.0)) : 0.0;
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
        rnea_tile(m, n, hist, qd + k0 * n, qdd + k0 * n, rev, modified, link, tool, fe,
                  f_stride, wk, tau + k0 * n);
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
