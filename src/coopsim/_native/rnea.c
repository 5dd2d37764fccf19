/* Batched recursive Newton-Euler inverse dynamics of a DH arm or a general chain, with
 * the drive terms (reflected rotor inertia, viscous and Coulomb friction).
 *
 * The compiled twin of coopsim.dynamics.rnea (`rnea`, `drive_torques`): the same
 * recursion in the base frame B with the same operations in the same order, so both
 * agree to round-off (the tests ask 1e-12 relative). The joint frames come from the FK
 * kernels of fk.c (coopsim_fk_frames / coopsim_chain_fk_frames, the same frames the
 * numpy kernel gets from coopsim.robots.kinematics.fk_frames), a block of RNEA_BLOCK
 * samples at a time so that the frames stay in cache; the recursion then runs sample by
 * sample over the block.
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

#include "simd_math.h"

#define RNEA_BLOCK 64
#define RNEA_MAX_JOINTS 32

enum { RNEA_OK = 0, RNEA_ENOMEM = -1, RNEA_EBADN = -2 };

/* fk.c */
int coopsim_fk_frames(int64_t N, int32_t n, const double *q, const double *dh,
                      const double *X_base, int32_t modified, double *F);
int coopsim_chain_fk_frames(int64_t N, int32_t n, const double *q, const double *ch,
                            const double *X_base, double *F);

#include "vec3.h"          /* INLINE, cross, rot, rot_t */

/* One sample: F its frames (n+1, 4, 4). */
INLINE void rnea_sample(int n, const double *F, const double *q_unused, const double *qd,
                        const double *qdd, const double *rev, int modified,
                        const double *link, const double *g, const double *tool,
                        const double *fe, double *tau)
{
    (void)q_unused;
    double W[RNEA_MAX_JOINTS][3], DW[RNEA_MAX_JOINTS][3], AO[RNEA_MAX_JOINTS][3];
    double Z[RNEA_MAX_JOINTS][3], O[RNEA_MAX_JOINTS][3], RC[RNEA_MAX_JOINTS][3];
    for (int i = 0; i < n; ++i) {
        const double *fa = F + 16 * (modified ? i + 1 : i);   /* joint i's axis frame */
        const double *fl = F + 16 * (i + 1);                  /* link i's frame */
        for (int r = 0; r < 3; ++r) {
            Z[i][r] = fa[r * 4 + 2];
            O[i][r] = fa[r * 4 + 3];
        }
        double pc[3];
        rot(fl, 4, link + 13 * i + 1, pc);
        for (int r = 0; r < 3; ++r) RC[i][r] = (fl[r * 4 + 3] + pc[r]) - O[i][r];
    }
    const double *fn = F + 16 * n;
    double p_tool[3];
    if (tool) {
        /* Rf[:, n] @ t, then the origin added (rnea.py: of + Rf @ t) */
        for (int r = 0; r < 3; ++r)
            p_tool[r] = fn[r * 4 + 3] + (fn[r * 4] * tool[0] + fn[r * 4 + 1] * tool[1]
                                         + fn[r * 4 + 2] * tool[2]);
    } else {
        for (int r = 0; r < 3; ++r) p_tool[r] = fn[r * 4 + 3];
    }

    /* forward pass */
    double w[3] = {0.0, 0.0, 0.0}, dw[3] = {0.0, 0.0, 0.0};
    double ao[3] = {-g[0], -g[1], -g[2]};
    double prev[3] = {F[3], F[7], F[11]};
    for (int i = 0; i < n; ++i) {
        const double *z = Z[i];
        double r[3], t1[3], t2[3], t3[3];
        for (int c = 0; c < 3; ++c) r[c] = O[i][c] - prev[c];
        cross(dw, r, t1);
        cross(w, r, t2);
        cross(w, t2, t3);
        for (int c = 0; c < 3; ++c) ao[c] = (ao[c] + t1[c]) + t3[c];
        if (rev[i] != 0.0) {
            double wz[3], c1[3];
            for (int c = 0; c < 3; ++c) wz[c] = z[c] * qd[i];
            cross(w, wz, c1);
            for (int c = 0; c < 3; ++c) {
                dw[c] = (dw[c] + z[c] * qdd[i]) + c1[c];
                w[c] = w[c] + wz[c];
            }
        } else {
            double zq[3], c1[3];
            for (int c = 0; c < 3; ++c) zq[c] = z[c] * qd[i];
            cross(w, zq, c1);
            for (int c = 0; c < 3; ++c) ao[c] = (ao[c] + 2.0 * c1[c]) + z[c] * qdd[i];
        }
        for (int c = 0; c < 3; ++c) {
            prev[c] = O[i][c];
            W[i][c] = w[c], DW[i][c] = dw[c], AO[i][c] = ao[c];
        }
    }

    /* backward pass, each link's Newton-Euler terms formed on the way */
    double f[3], m[3];
    if (fe) {
        for (int c = 0; c < 3; ++c) f[c] = -fe[c], m[c] = -fe[3 + c];
    } else {
        for (int c = 0; c < 3; ++c) f[c] = 0.0, m[c] = 0.0;
    }
    const double *next = p_tool;
    for (int i = n - 1; i >= 0; --i) {
        const double *R = F + 16 * (i + 1);
        const double *lk = link + 13 * i;
        const double mass = lk[0], *I = lk + 4;
        const double *rc = RC[i];
        double t1[3], t2[3], t3[3], ac[3], Fi[3];
        cross(DW[i], rc, t1);
        cross(W[i], rc, t2);
        cross(W[i], t2, t3);
        for (int c = 0; c < 3; ++c) {
            ac[c] = (AO[i][c] + t1[c]) + t3[c];
            Fi[c] = mass * ac[c];
        }
        double wl[3], dwl[3], Idw[3], Iw[3], gyr[3], eul[3], Nm[3], rf[3];
        rot_t(R, 4, W[i], wl);
        rot_t(R, 4, DW[i], dwl);
        rot(I, 3, dwl, Idw);
        rot(I, 3, wl, Iw);
        cross(wl, Iw, gyr);
        for (int c = 0; c < 3; ++c) eul[c] = Idw[c] + gyr[c];
        rot(R, 4, eul, Nm);
        cross(rc, Fi, rf);
        double d[3], mm[3];
        for (int c = 0; c < 3; ++c) d[c] = next[c] - O[i][c];
        cross(d, f, mm);
        for (int c = 0; c < 3; ++c) {
            m[c] = (m[c] + mm[c]) + (Nm[c] + rf[c]);
            f[c] = f[c] + Fi[c];
        }
        next = O[i];
        const double *v = rev[i] != 0.0 ? m : f;
        tau[i] = Z[i][0] * v[0] + Z[i][1] * v[1] + Z[i][2] * v[2];
    }
}

int coopsim_rnea(int64_t N, int32_t n, const double *q, const double *qd, const double *qdd,
                 const double *dh, const double *ch, const double *X_base, int32_t modified,
                 const double *link, const double *g, const double *tool,
                 const double *f_ext, int64_t f_stride, const double *drive, int32_t flags,
                 double deadband, double *tau)
{
    if (n < 1 || n > RNEA_MAX_JOINTS || (!dh && !ch)) return RNEA_EBADN;
    if (N <= 0) return RNEA_OK;
    if (ch) modified = 0;
    const int64_t fsz = (int64_t)(n + 1) * 16;
    double *F = malloc(sizeof(double) * (size_t)(fsz * RNEA_BLOCK));
    if (!F) return RNEA_ENOMEM;
    double rev[RNEA_MAX_JOINTS];
    for (int i = 0; i < n; ++i) rev[i] = dh ? dh[7 * n + i] : ch[16 * i + 12];
    for (int64_t k0 = 0; k0 < N; k0 += RNEA_BLOCK) {
        const int64_t m = N - k0 < RNEA_BLOCK ? N - k0 : RNEA_BLOCK;
        const int err = dh ? coopsim_fk_frames(m, n, q + k0 * n, dh, X_base, modified, F)
                           : coopsim_chain_fk_frames(m, n, q + k0 * n, ch, X_base, F);
        if (err) {
            free(F);
            return err;
        }
        for (int64_t k = 0; k < m; ++k) {
            const int64_t s = k0 + k;
            const double *fe = f_ext ? f_ext + s * f_stride : NULL;
            double *t = tau + s * n;
            rnea_sample(n, F + k * fsz, q + s * n, qd + s * n, qdd + s * n, rev, modified,
                        link, g, tool, fe, t);
            if (drive) {
                const double *gj = drive, *B = drive + n, *tc = drive + 2 * n;
                const double *v = qd + s * n, *a = qdd + s * n;
                for (int i = 0; i < n; ++i) {
                    double dt = 0.0;
                    if (flags & 2) dt = gj[i] * a[i];
                    if (flags & 1) {
                        const double sg = fabs(v[i]) > deadband
                                              ? (v[i] > 0.0 ? 1.0 : (v[i] < 0.0 ? -1.0 : 0.0))
                                              : 0.0;
                        dt = (dt + B[i] * v[i]) + tc[i] * sg;
                    }
                    t[i] = t[i] + dt;
                }
            }
        }
    }
    free(F);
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
