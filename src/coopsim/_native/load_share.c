/* The carried object's load and its sharing among the grasps, for a block of samples.
 *
 * The compiled twin of coopsim.dynamics.load (`_object_wrench`, `share_block`): per
 * sample the Newton-Euler wrench of the object at its frame's origin, then the share of
 * each grasp by the grasp set's constant map S_P (the weighted pseudo-inverse of the
 * grasp matrix in the object frame P, computed once per grasp set on the Python side):
 * the object wrench turned into P, mapped, and the shares turned back into R, into each
 * tool frame, and into each robot's base frame as the RNEA's external tip wrench.
 * Results equal the numpy twin's to round-off (the tests ask 1e-12 relative).
 *
 * Inputs (all float64 unless said, C order):
 *   B, k          samples in the block, grasps (robots), 1 <= k <= LOAD_MAX_GRASPS
 *   X_RP          (B, 4, 4) object poses in R (only the rotation is used)
 *   V_RP, A_RP    (B, 6) [v; omega] and [a; alpha] of the object-frame origin, in R
 *   obj           (13,) mass, com (3, in P), inertia about the com (3 x 3, axes of P)
 *   g             (3,) gravity in R
 *   S             (S, 6k, 6) each grasp set's map from the object wrench in P to the
 *                 grasp wrenches in P ([f_1; n_1; ...], moments about each grasp point)
 *   which         (B,) int64: each sample's grasp set, -1 where nobody holds the object
 *                 (then its wrench and every share are 0)
 *   p_P           (k, 3) grasp points in P;  R_PT (k, 3, 3) tool orientations in P
 *   R_BR          (k, 3, 3) rotation from R to each robot's base frame
 * Outputs (wT, res, gp may be NULL: not wanted; the dynamics stage derives them from wR
 * only when they are read):
 *   W (B, 6), wR (B, k, 6) shares on the object in R, wT (B, k, 6) the same in each
 *   tool frame, res (B,) |G w - W|, gp (B, k, 3) grasp points in R,
 *   ft (k, ft_rows, 6) what each robot feels at its tool in its base frame (-share)
 */
#include <math.h>
#include <stddef.h>
#include <stdint.h>

#define LOAD_MAX_GRASPS 64

enum { LOAD_OK = 0, LOAD_EBADK = -2 };

#include "vec3.h"          /* INLINE, cross, rot, rot_t */

int coopsim_object_load(int64_t B, int32_t k, const double *X_RP, const double *V_RP,
                        const double *A_RP, const double *obj, const double *g,
                        const double *S, const int64_t *which, const double *p_P,
                        const double *R_PT, const double *R_BR, double *W, double *wR,
                        double *wT, double *res, double *gp, double *ft, int64_t ft_rows)
{
    if (k < 1 || k > LOAD_MAX_GRASPS) return LOAD_EBADK;
    const int m6 = 6 * k;
    const double mass = obj[0], *com = obj + 1, *I = obj + 4;
    double wP[6 * LOAD_MAX_GRASPS];
    for (int64_t s = 0; s < B; ++s) {
        const double *R = X_RP + 16 * s;                      /* row stride 4 */
        const double *v = V_RP + 6 * s, *a = A_RP + 6 * s;
        const double *w = v + 3, *alpha = a + 3;
        double *Ws = W + 6 * s, *wRs = wR + (int64_t)m6 * s;
        double *wTs = wT ? wT + (int64_t)m6 * s : NULL;
        if (gp)
            for (int i = 0; i < k; ++i) rot(R, 4, p_P + 3 * i, gp + (int64_t)3 * k * s + 3 * i);
        const int64_t j = which[s];
        if (j < 0) {                                          /* nobody holds it */
            for (int c = 0; c < 6; ++c) Ws[c] = 0.0;
            for (int c = 0; c < m6; ++c) wRs[c] = 0.0;
            if (wTs)
                for (int c = 0; c < m6; ++c) wTs[c] = 0.0;
            if (res) res[s] = 0.0;
            for (int i = 0; i < k; ++i)
                for (int c = 0; c < 6; ++c) ft[((int64_t)i * ft_rows + s) * 6 + c] = 0.0;
            continue;
        }
        /* Newton-Euler of the object at its frame's origin (load.object_wrench) */
        double c[3], t1[3], t2[3], t3[3], f[3], n[3];
        rot(R, 4, com, c);
        cross(alpha, c, t1);
        cross(w, c, t2);
        cross(w, t2, t3);
        for (int r = 0; r < 3; ++r) f[r] = mass * (((a[r] + t1[r]) + t3[r]) - g[r]);
        double wl[3], al[3], Iwl[3], Ial[3], Iw[3], Ia[3], gyr[3], cf[3];
        rot_t(R, 4, w, wl);                                   /* I_R x = R (I (R^T x)) */
        rot_t(R, 4, alpha, al);
        rot(I, 3, wl, Iwl);
        rot(I, 3, al, Ial);
        rot(R, 4, Iwl, Iw);
        rot(R, 4, Ial, Ia);
        cross(w, Iw, gyr);
        cross(c, f, cf);
        for (int r = 0; r < 3; ++r) n[r] = (Ia[r] + gyr[r]) + cf[r];
        double WP[6];
        for (int r = 0; r < 3; ++r) Ws[r] = f[r], Ws[3 + r] = n[r];
        rot_t(R, 4, f, WP);
        rot_t(R, 4, n, WP + 3);
        /* the grasp set's constant map, in P */
        const double *Sj = S + (int64_t)j * m6 * 6;
        for (int r = 0; r < m6; ++r) {
            const double *row = Sj + 6 * r;
            wP[r] = row[0] * WP[0] + row[1] * WP[1] + row[2] * WP[2] + row[3] * WP[3]
                    + row[4] * WP[4] + row[5] * WP[5];
        }
        if (res) {
            /* residual |G_P w_P - W_P|: sum of forces, sum of (p_i x f_i + n_i) */
            double F[3] = {0.0, 0.0, 0.0}, M[3] = {0.0, 0.0, 0.0};
            for (int i = 0; i < k; ++i) {
                const double *fi = wP + 6 * i, *ni = fi + 3;
                double pf[3];
                cross(p_P + 3 * i, fi, pf);
                for (int r = 0; r < 3; ++r) F[r] += fi[r], M[r] += pf[r] + ni[r];
            }
            double e = 0.0;
            for (int r = 0; r < 3; ++r) {
                const double d0 = F[r] - WP[r], d1 = M[r] - WP[3 + r];
                e += d0 * d0 + d1 * d1;
            }
            res[s] = sqrt(e);
        }
        for (int i = 0; i < k; ++i) {
            const double *fi = wP + 6 * i, *ni = fi + 3;
            double *oR = wRs + 6 * i;
            rot(R, 4, fi, oR);
            rot(R, 4, ni, oR + 3);
            if (wTs) {
                rot_t(R_PT + 9 * i, 3, fi, wTs + 6 * i);
                rot_t(R_PT + 9 * i, 3, ni, wTs + 6 * i + 3);
            }
            double fb[3], nb[3];
            rot(R_BR + 9 * i, 3, oR, fb);
            rot(R_BR + 9 * i, 3, oR + 3, nb);
            double *o = ft + ((int64_t)i * ft_rows + s) * 6;
            for (int r = 0; r < 3; ++r) o[r] = -fb[r], o[3 + r] = -nb[r];
        }
    }
    return LOAD_OK;
}
