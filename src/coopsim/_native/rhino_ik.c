/* Closed-form IK of Rhino-like arms: all of coopsim.robots.ik_rhino.rhino_ik per sample
 * (validation of the target, wrist target, the four branches, the choice, the 2*pi
 * shifts toward a seed, the FK check of the chosen answer and its pose errors).
 *
 * The formulas are those of the numpy code, in the same order of operations (no FMA
 * contraction: -std=c11 implies -ffp-contract=off), so the two agree to the rounding of
 * the vector transcendentals. Samples left to the numpy code are flagged: invalid
 * targets (FLAG_INVALID), targets on the base axis (FLAG_AXIS) and non-finite results
 * (FLAG_NONFINITE).
 *
 * Samples are processed in blocks of BLK, structure-of-arrays on the stack (the block's
 * targets too); every loop over the samples of a block is `omp simd` and branch-free.
 * The helpers shared with ik_6r.c are in ik_closed_form.h. Integers that live next to
 * doubles in those loops are 64-bit, so both use the same number of vector lanes.
 *
 * Layout: targets X (n, 4, 4) row-major, seeds (n, 5), one seed (5,) for all or NULL;
 * outputs q (n, 5) and one value per sample for every other field. P holds the model's constants (P_* offsets,
 * packed by coopsim.robots.ik_rhino); jf per joint the decisions rhino_ik_kernel makes
 * from the joint limits (JF_* bits).
 */
/* A select between two computed values (c ? a : b) vectorises for AVX2 and SSE only if
 * the compiler may evaluate both sides. That changes no result (values, NaN and Inf
 * stay as IEEE 754 defines them); only floating-point exception flags are not kept. */
#pragma GCC optimize("no-trapping-math")

#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include "ik_closed_form.h"

/* Offsets into P. */
#define P_WB 0     /* inv(X_base), 4x4 row-major */
#define P_WT 16    /* inv(Tx(a5) Rx(alpha5) X_tool) */
#define P_BASE 32  /* X_base */
#define P_TOOL 48  /* X_tool */
#define P_A 64     /* DH a[5] */
#define P_CA 69    /* cos(alpha[5]), snapped to 0 / +-1 as kinematics._chain does */
#define P_SA 74    /* sin(alpha[5]), snapped likewise */
#define P_D 79     /* DH d[5] */
#define P_TH 84    /* joint offsets theta[5] */
#define P_QMIN 89
#define P_QMAX 94
#define P_WAIST_TOL 99
#define P_REACH_TOL 100
#define P_LIMIT_TOL 101
#define P_PLANE_TOL 102
#define P_ACCEPT_TOL 103
#define P_ORTH_TOL 104
#define P_COUNT 105

/* jf bits, per joint. */
#define JF_SUB 1    /* the joint offset is nonzero: subtract it */
#define JF_WRAP 2   /* take the principal value */
#define JF_UP 4     /* shift by +2*pi into the limits where that fits */
#define JF_DOWN 8   /* shift by -2*pi likewise */
#define JF_CHECK 16 /* the limits can exclude a value */
#define JF_SEED 32  /* limit span >= 2*pi: shift toward the seed */

#define FLAG_INVALID 1
#define FLAG_AXIS 2
#define FLAG_NONFINITE 4

#define BLK 128

typedef struct {
    double wb[16], wt[16], base[16], tool[16];
    double a[5], ca[5], sa[5], d[5], th[5], qmin[5], qmax[5];
    int32_t jf[5];
    double waist_tol, reach_tol, limit_tol, plane_tol, accept_tol, orth_tol;
} consts_t;

/* Working arrays of one block. */
typedef struct {
    /* per sample */
    double th1[BLK], c234[BLK], s234[BLK], rr0[BLK], pz[BLK], tx[BLK], ty[BLK], ux[BLK],
        uy[BLK], xtz[BLK], ytz[BLK], off[BLK];
    int64_t flag[BLK];
    /* per waist branch (front, back) */
    double ex[2][BLK];
    int64_t reach[2][BLK];
    /* per branch (BRANCHES order) and joint */
    double q[4][5][BLK], cost[4][BLK];
    int64_t within[4][BLK];
    /* the chosen branch */
    double qs[5][BLK], cq[5][BLK], sq[5][BLK], exs[BLK];
    double b[BLK];   /* branch index, as a double to share the lanes of the doubles */
    int64_t reachs[BLK], withins[BLK], exact[BLK], ok[BLK];
    double X[16][BLK];   /* the block's targets, X[k][s] = X_s[k / 4][k % 4] */
} work_t;

/* Validation, wrist target and the quantities both waist branches share. */
INLINE void stage_target(long nb, const double *restrict X, const consts_t *restrict K,
                         work_t *restrict w)
{
    const double otol = K->orth_tol, wtol = K->waist_tol;
    double wb[16], wt[16];
    /* an identity factor is skipped, as the numpy code skips it: x * 1 + y * 0 would
     * turn -0.0 into +0.0 and flip atan2(+-0, x < 0) by 2 pi */
    int64_t wb_id = 1, wt_id = 1;
    for (int k = 0; k < 16; k++) {
        wb[k] = K->wb[k];
        wt[k] = K->wt[k];
        const double e = (k % 5 == 0) ? 1.0 : 0.0;
        wb_id &= wb[k] == e;
        wt_id &= wt[k] == e;
    }
    load_targets(nb, X, w->X[0], BLK);
    const double *restrict Xr = w->X[0];
#pragma omp simd
    for (long s = 0; s < nb; s++) {
        int64_t valid = valid_transform(Xr, BLK, s, otol);     /* spatial.check_transform */

        /* W = inv(X_base) X inv(tail), rows 0-2 (row 3 of X is 0 0 0 1) */
        double W1[12], W[12];
#pragma GCC unroll 3
        for (int r = 0; r < 3; r++)
#pragma GCC unroll 4
            for (int c = 0; c < 4; c++)
                W1[4 * r + c] = wt_id ? TGT(Xr, BLK, s, 4 * r + c)
                                      : times_tool(Xr, BLK, s, wt, r, c);
#pragma GCC unroll 3
        for (int r = 0; r < 3; r++)
#pragma GCC unroll 4
            for (int c = 0; c < 4; c++)
                W[4 * r + c] = wb_id ? W1[4 * r + c]
                                     : wb[4 * r] * W1[c] + wb[4 * r + 1] * W1[4 + c]
                                       + wb[4 * r + 2] * W1[8 + c] + wb[4 * r + 3] * wt[12 + c];

        /* rhino_ik_kernel, the part before the waist branches */
        double px = W[3], py = W[7], pz = W[11];
        double r3x = W[2], r3y = W[6], r3z = W[10];
        double rad = sqrt(px * px + py * py);
        double inv_rad = 1.0 / (rad > 0.0 ? rad : 1.0);
        double c1 = px * inv_rad, s1 = py * inv_rad;
        double u0 = c1 * r3x + s1 * r3y;
        double m = c1 * r3y - s1 * r3x;
        double h = sqrt(u0 * u0 + r3z * r3z);
        int64_t h_ok = h > 0.0;
        double inv_h = 1.0 / (h_ok ? h : 1.0);
        w->th1[s] = atan2(py, px);
        w->off[s] = atan2(fabs(m), h);
        w->c234[s] = h_ok ? -r3z * inv_h : 1.0;
        w->s234[s] = h_ok ? -u0 * inv_h : 0.0;
        w->rr0[s] = c1 * px + s1 * py;
        w->pz[s] = pz;
        w->tx[s] = c1 * W[0] + s1 * W[4];
        w->ty[s] = c1 * W[1] + s1 * W[5];
        w->ux[s] = s1 * W[0] - c1 * W[4];
        w->uy[s] = s1 * W[1] - c1 * W[5];
        w->xtz[s] = W[8];
        w->ytz[s] = W[9];
        w->flag[s] = (valid ? 0 : FLAG_INVALID) | (rad < wtol ? FLAG_AXIS : 0);
    }
}

/* One waist branch (wb = 0 front, 1 back): the raw angles theta_1..5 of its two elbow
 * branches into w->q, its reach and excess. */
INLINE void stage_waist(long nb, int wb, const consts_t *restrict K, work_t *restrict w)
{
    const double sg = wb ? -1.0 : 1.0;
    const double d1 = K->d[0], a2 = K->a[1], a3 = K->a[2], a4 = K->a[3], d5 = K->d[4];
    const double a23 = a2 + a3, a2m3 = fabs(a2 - a3), a2sq3sq = a2 * a2 + a3 * a3;
    const double two_a2a3 = 2.0 * a2 * a3, rtol = K->reach_tol;
    double *restrict Q1 = w->q[2 * wb][0], *restrict Q2 = w->q[2 * wb][1];
    double *restrict Q3 = w->q[2 * wb][2], *restrict Q4 = w->q[2 * wb][3];
    double *restrict Q5 = w->q[2 * wb][4];
    double *restrict R1 = w->q[2 * wb + 1][0], *restrict R2 = w->q[2 * wb + 1][1];
    double *restrict R3 = w->q[2 * wb + 1][2], *restrict R4 = w->q[2 * wb + 1][3];
    double *restrict R5 = w->q[2 * wb + 1][4];
    double *restrict EX = w->ex[wb];
    int64_t *restrict RE = w->reach[wb];
#pragma omp simd
    for (long s = 0; s < nb; s++) {
        double C234 = w->c234[s];
        double S234 = sg * w->s234[s];
        double TH234 = atan2(S234, C234);
        double rr = sg * w->rr0[s];
        double b1 = rr - a4 * C234 + d5 * S234;
        double b2 = (d1 - w->pz[s] - d5 * C234) - a4 * S234;
        double dsq = b1 * b1 + b2 * b2;
        double dist = sqrt(dsq);
        double ex = nmax(nmax(dist - a23, a2m3 - dist), 0.0);
        int64_t reach = ex <= rtol;
        EX[s] = reach ? 0.0 : ex;
        RE[s] = reach;
        double D = nmin(nmax((dsq - a2sq3sq) / two_a2a3, -1.0), 1.0);
        double th3 = acos(D);
        double s3 = sqrt(1.0 - D * D);
        double k1 = a2 + a3 * D;
        double x4_xt = (C234 * sg) * w->tx[s] - S234 * w->xtz[s];
        double x4_yt = (C234 * sg) * w->ty[s] - S234 * w->ytz[s];
        double y4_xt = sg * w->ux[s], y4_yt = sg * w->uy[s];
        double TH5 = atan2(y4_xt - x4_yt, x4_xt + y4_yt);
        double th1 = w->th1[s];
        double TH1 = wb ? th1 + PI : th1;
        /* elbow up */
        double k2 = a3 * s3;
        double TH2 = atan2(k1 * b2 - k2 * b1, k1 * b1 + k2 * b2);
        Q1[s] = TH1;
        Q2[s] = TH2;
        Q3[s] = th3;
        Q4[s] = TH234 - TH2 - th3;
        Q5[s] = TH5;
        /* elbow down */
        double k2d = a3 * -s3;
        double TH2d = atan2(k1 * b2 - k2d * b1, k1 * b1 + k2d * b2);
        R1[s] = TH1;
        R2[s] = TH2d;
        R3[s] = -th3;
        R4[s] = TH234 - TH2d - -th3;
        R5[s] = TH5;
    }
}

/* Joint j of branch b: offset, principal value, 2*pi shifts into the limits and the
 * limit check (rhino_ik_kernel); then the shift toward the seed and the seed cost
 * (_rhino_block). */
INLINE void stage_joint(long nb, int b, int j, const double *restrict seed,
                        const consts_t *restrict K, work_t *restrict w)
{
    const int32_t f = K->jf[j];
    const double off = (f & JF_SUB) ? K->th[j] : 0.0;
    const int64_t wrap = (f & JF_WRAP) != 0, up = (f & JF_UP) != 0;
    const int64_t down = (f & JF_DOWN) != 0, chk = (f & JF_CHECK) != 0;
    const int64_t first = j == 0;
    const double lo = K->qmin[j], hi = K->qmax[j];
    const double lo_t = lo - K->limit_tol, hi_t = hi + K->limit_tol;
    double *restrict Q = w->q[b][j];
    int64_t *restrict IN = w->within[b];
#pragma omp simd
    for (long s = 0; s < nb; s++) {
        double v = Q[s] - off;       /* - 0.0 leaves every value as it is */
        double vw = v - TWO_PI * nfloor((v + PI) / TWO_PI);
        v = wrap ? vw : v;
        double u = v + TWO_PI;
        v = (up & (v < lo) & (u <= hi)) ? u : v;
        double dn = v - TWO_PI;
        v = (down & (v > hi) & (dn >= lo)) ? dn : v;
        int64_t in = (!chk) | ((v >= lo_t) & (v <= hi_t));
        IN[s] = (first | IN[s]) & in;
        Q[s] = v;
    }
    if (seed) {
        const int64_t shift = (f & JF_SEED) != 0;
        double *restrict C = w->cost[b];
#pragma omp simd
        for (long s = 0; s < nb; s++) {
            double v = Q[s], sd = seed[5 * s + j];
            double near = v + TWO_PI * nround((sd - v) / TWO_PI);
            v = (shift & (near >= lo) & (near <= hi)) ? near : v;
            Q[s] = v;
            double dq = v - sd;
            double c = first ? 0.0 : C[s];
            C[s] = first ? dq * dq : c + dq * dq;
        }
    } else if (first) {
        double *restrict C = w->cost[b];
        for (long s = 0; s < nb; s++)
            C[s] = (double)b;       /* no seed: the first valid branch in BRANCHES order */
    }
}

/* The branch choice (or the forced branch) and the chosen joint values. */
INLINE void stage_choice(long nb, long branch, const int64_t *restrict bsel,
                         const consts_t *restrict K,
                         work_t *restrict w)
{
    double th[5];
    for (int j = 0; j < 5; j++)
        th[j] = K->th[j];
    /* per sample the forced branch, or -1: the choice */
    double bf[BLK];
    for (long s = 0; s < nb; s++)
        bf[s] = bsel ? (double)bsel[s] : (double)branch;
#pragma omp simd
    for (long s = 0; s < nb; s++) {
        /* _rhino_block: cost + big where a branch is not valid, + big again where it is
         * out of reach, big = 1e6 + the largest cost; argmin (ties: the lowest index).
         * numpy takes the largest cost over its block of samples, this the sample's own:
         * the two differ only where costs of invalid branches lie within about 1e-10 of
         * each other. */
        int64_t r0 = w->reach[0][s], r1 = w->reach[1][s];
        int64_t i0 = w->within[0][s], i1 = w->within[1][s];
        int64_t i2 = w->within[2][s], i3 = w->within[3][s];
        double c0 = w->cost[0][s], c1 = w->cost[1][s], c2 = w->cost[2][s];
        double c3 = w->cost[3][s];
        double big = 1e6 + nmax(nmax(nmax(c0, c1), nmax(c2, c3)), 0.0);
        double e0 = (c0 + (r0 ? (i0 ? 0.0 : big) : big)) + (r0 ? 0.0 : big);
        double e1 = (c1 + (r0 ? (i1 ? 0.0 : big) : big)) + (r0 ? 0.0 : big);
        double e2 = (c2 + (r1 ? (i2 ? 0.0 : big) : big)) + (r1 ? 0.0 : big);
        double e3 = (c3 + (r1 ? (i3 ? 0.0 : big) : big)) + (r1 ? 0.0 : big);
        double best = 0.0, eb = e0;
        best = e1 < eb ? 1.0 : best;
        eb = e1 < eb ? e1 : eb;
        best = e2 < eb ? 2.0 : best;
        eb = e2 < eb ? e2 : eb;
        best = e3 < eb ? 3.0 : best;
        double b = bf[s] >= 0.0 ? bf[s] : best;
        w->b[s] = b;
#pragma GCC unroll 5
        for (int j = 0; j < 5; j++) {
            double q0 = w->q[0][j][s], q1 = w->q[1][j][s];
            double q2 = w->q[2][j][s], q3 = w->q[3][j][s];
            double v01 = b == 0.0 ? q0 : q1;
            double v23 = b == 2.0 ? q2 : q3;
            double v = b < 2.0 ? v01 : v23;
            w->qs[j][s] = v;
            w->cq[j][s] = v + th[j];      /* the FK's joint angle, kinematics._chain */
        }
        w->reachs[s] = b < 2.0 ? r0 : r1;
        double x0 = w->ex[0][s], x1 = w->ex[1][s];
        w->exs[s] = b < 2.0 ? x0 : x1;
        int64_t in01 = b == 0.0 ? i0 : i1;
        int64_t in23 = b == 2.0 ? i2 : i3;
        w->withins[s] = b < 2.0 ? in01 : in23;
    }
}

/* stage_choice for one branch b forced at every sample: its values, nothing else read
 * (the other branches are not computed then, see run_block). */
INLINE void stage_forced(long nb, int b, const consts_t *restrict K, work_t *restrict w)
{
    const int wb = b / 2;
    /* the FK's joint angles q + theta, kinematics._chain */
    forced_rows(nb, 5, w->q[b][0], K->th, w->qs[0], w->cq[0], BLK);
    for (long s = 0; s < nb; s++) {
        w->b[s] = (double)b;
        w->reachs[s] = w->reach[wb][s];
        w->exs[s] = w->ex[wb][s];
        w->withins[s] = w->within[b][s];
    }
}

/* FK of the chosen q, pose errors against the target, the ok bits. */
INLINE void stage_check(long nb, const consts_t *restrict K, work_t *restrict w,
                        double *restrict pos_out, double *restrict rot_out)
{
    double base[16], tool[16], a[5], ca[5], sa[5], d[5];
    for (int k = 0; k < 16; k++) {
        base[k] = K->base[k];
        tool[k] = K->tool[k];
    }
    for (int j = 0; j < 5; j++) {
        a[j] = K->a[j];
        ca[j] = K->ca[j];
        sa[j] = K->sa[j];
        d[j] = K->d[j];
    }
    const double ptol = K->plane_tol, atol = K->accept_tol;
#pragma omp simd
    for (long s = 0; s < nb; s++) {
        /* kinematics._chain, standard DH: Rz(theta) Tz(d) Tx(a) Rx(alpha) per joint */
        double fx0 = base[0], fx1 = base[4], fx2 = base[8];
        double fy0 = base[1], fy1 = base[5], fy2 = base[9];
        double fz0 = base[2], fz1 = base[6], fz2 = base[10];
        double fp0 = base[3], fp1 = base[7], fp2 = base[11];
#pragma GCC unroll 5
        for (int j = 0; j < 5; j++) {
            double c = w->cq[j][s], sn = w->sq[j][s];
            double xn0 = c * fx0 + sn * fy0, xn1 = c * fx1 + sn * fy1;
            double xn2 = c * fx2 + sn * fy2;
            double yr0 = c * fy0 - sn * fx0, yr1 = c * fy1 - sn * fx1;
            double yr2 = c * fy2 - sn * fx2;
            fp0 = fp0 + d[j] * fz0;
            fp1 = fp1 + d[j] * fz1;
            fp2 = fp2 + d[j] * fz2;
            fp0 = fp0 + a[j] * xn0;
            fp1 = fp1 + a[j] * xn1;
            fp2 = fp2 + a[j] * xn2;
            double yn0 = ca[j] * yr0 + sa[j] * fz0, yn1 = ca[j] * yr1 + sa[j] * fz1;
            double yn2 = ca[j] * yr2 + sa[j] * fz2;
            fz0 = ca[j] * fz0 - sa[j] * yr0;
            fz1 = ca[j] * fz1 - sa[j] * yr1;
            fz2 = ca[j] * fz2 - sa[j] * yr2;
            fx0 = xn0, fx1 = xn1, fx2 = xn2;
            fy0 = yn0, fy1 = yn1, fy2 = yn2;
        }
        /* @ X_tool, spatial.pose_errors(X_fk, X) */
        pose_err_t e = tool_pose_errors(fx0, fx1, fx2, fy0, fy1, fy2, fz0, fz1, fz2, fp0, fp1,
                                        fp2, tool, w->X[0], BLK, s);
        const double pos = e.pos, rot = e.rot;
        pos_out[s] = pos;
        rot_out[s] = rot;

        double off = w->off[s], ex = w->exs[s];
        int64_t exact = w->reachs[s] & (off <= ptol);
        w->exact[s] = exact;
        w->ok[s] = exact & w->withins[s] & (pos <= atol) & (rot <= atol);
        int64_t fin = finite(pos) & finite(rot) & finite(ex) & finite(off);
        w->flag[s] = w->flag[s] | (fin ? 0 : FLAG_NONFINITE);
    }
}

/* Instead of stage_check, for a caller that uses neither the pose errors nor ok: those
 * are NaN and 0. A sample is flagged non-finite where its joint values, its target's
 * rotation and position or its reach excess or plane angle are: wherever stage_check's
 * pose errors would not be finite (with finite q and targets they are), so a caller that
 * redoes flagged samples with the check gets the same joint values. */
INLINE void stage_nocheck(long nb, const consts_t *restrict K, work_t *restrict w,
                          double *restrict pos_out, double *restrict rot_out)
{
    const double nan = NAN, ptol = K->plane_tol;
#pragma omp simd
    for (long s = 0; s < nb; s++) {
        pos_out[s] = nan;
        rot_out[s] = nan;
        double off = w->off[s], ex = w->exs[s];
        int64_t exact = w->reachs[s] & (off <= ptol);
        w->exact[s] = exact;
        w->ok[s] = 0;
        int64_t fin = finite(ex) & finite(off);
        for (int j = 0; j < 5; j++)
            fin &= finite(w->qs[j][s]);
        for (int k = 0; k < 12; k++)
            fin &= finite(w->X[k][s]);
        w->flag[s] = w->flag[s] | (fin ? 0 : FLAG_NONFINITE);
    }
}

/* The block's results into the caller's arrays; returns the number of flagged samples. */
INLINE long stage_output(long nb, const work_t *restrict w, double *restrict q_out,
                         uint8_t *restrict ok_out, uint8_t *restrict reach_out,
                         double *restrict excess_out, double *restrict off_out,
                         uint8_t *restrict within_out, int64_t *restrict br_out,
                         uint8_t *restrict conv_out, uint8_t *restrict flag_out)
{
    long nflag = 0;
    for (long s = 0; s < nb; s++)
        for (int j = 0; j < 5; j++)
            q_out[5 * s + j] = w->qs[j][s];
    /* each output in a loop of its own (copies and conversions, in vector lanes) */
#pragma omp simd
    for (long s = 0; s < nb; s++) excess_out[s] = w->exs[s], off_out[s] = w->off[s];
#pragma omp simd
    for (long s = 0; s < nb; s++) br_out[s] = (int64_t)w->b[s];
#pragma omp simd reduction(+:nflag)
    for (long s = 0; s < nb; s++) {
        ok_out[s] = (uint8_t)w->ok[s];
        reach_out[s] = (uint8_t)w->reachs[s];
        within_out[s] = (uint8_t)w->withins[s];
        conv_out[s] = (uint8_t)w->exact[s];
        flag_out[s] = (uint8_t)w->flag[s];
        nflag += w->flag[s] != 0;
    }
    return nflag;
}

/* One block of nb samples through every stage; returns its number of flagged samples. */
INLINE long run_block(long nb, const double *restrict Xb, const double *restrict sb,
                      long branch, const int64_t *restrict bsel, long check,
                      const consts_t *restrict K, work_t *restrict w,
                      double *restrict q, uint8_t *restrict ok, uint8_t *restrict reachable,
                      double *restrict excess, double *restrict off,
                      uint8_t *restrict within, double *restrict pos_err,
                      double *restrict rot_err, int64_t *restrict br,
                      uint8_t *restrict converged, uint8_t *restrict flag)
{
    stage_target(nb, Xb, K, w);
    if (!bsel && branch >= 0 && branch < 4) {
        /* one branch forced for every sample: only its waist branch and its joints (the
         * same operations on its values as when all four are computed) */
        const int b = (int)branch;
        stage_waist(nb, b / 2, K, w);
        for (int j = 0; j < 5; j++)
            stage_joint(nb, b, j, sb, K, w);
        stage_forced(nb, b, K, w);
    } else {
        stage_waist(nb, 0, K, w);
        stage_waist(nb, 1, K, w);
        for (int b = 0; b < 4; b++)
            for (int j = 0; j < 5; j++)
                stage_joint(nb, b, j, sb, K, w);
        stage_choice(nb, branch, bsel, K, w);
    }
    if (check) {
        sincos_rows(nb, 5, w->cq[0], w->sq[0], BLK);
        stage_check(nb, K, w, pos_err, rot_err);
    } else {
        stage_nocheck(nb, K, w, pos_err, rot_err);
    }
    return stage_output(nb, w, q, ok, reachable, excess, off, within, br, converged, flag);
}

/* rhino_ik on n targets. seed (n, 5), or (5,) for every sample when seed_rows is 1, or
 * NULL; branch >= 0 forces that branch for every sample; branches (n,), when not NULL,
 * one forced branch (0-3) per sample instead; check 0 skips the FK check (stage_nocheck:
 * pose errors NaN, ok 0). Returns the number of flagged samples (flag[i] != 0), which the
 * caller redoes with the numpy code. */
COOPSIM_KERNEL
long coopsim_rhino_ik(long n, const double *restrict X, const double *restrict seed,
                      long seed_rows, long branch, const int64_t *restrict branches,
                      long check, const double *restrict P, const int32_t *restrict jf,
                      double *restrict q, uint8_t *restrict ok, uint8_t *restrict reachable,
                      double *restrict excess, double *restrict off,
                      uint8_t *restrict within, double *restrict pos_err,
                      double *restrict rot_err, int64_t *restrict br,
                      uint8_t *restrict converged, uint8_t *restrict flag)
{
    consts_t K;
    for (int k = 0; k < 16; k++) {
        K.wb[k] = P[P_WB + k];
        K.wt[k] = P[P_WT + k];
        K.base[k] = P[P_BASE + k];
        K.tool[k] = P[P_TOOL + k];
    }
    for (int j = 0; j < 5; j++) {
        K.a[j] = P[P_A + j];
        K.ca[j] = P[P_CA + j];
        K.sa[j] = P[P_SA + j];
        K.d[j] = P[P_D + j];
        K.th[j] = P[P_TH + j];
        K.qmin[j] = P[P_QMIN + j];
        K.qmax[j] = P[P_QMAX + j];
        K.jf[j] = jf[j];
    }
    K.waist_tol = P[P_WAIST_TOL];
    K.reach_tol = P[P_REACH_TOL];
    K.limit_tol = P[P_LIMIT_TOL];
    K.plane_tol = P[P_PLANE_TOL];
    K.accept_tol = P[P_ACCEPT_TOL];
    K.orth_tol = P[P_ORTH_TOL];

    work_t w;
    long nflag = 0;
    long full = n - n % BLK;
    /* one seed for all samples: a block of copies, read by every block */
    double s1[5 * BLK];
    const int shared = seed && seed_rows == 1;
    if (shared)
        for (long i = 0; i < BLK; i++) memcpy(s1 + 5 * i, seed, 5 * sizeof(double));
    for (long i0 = 0; i0 < full; i0 += BLK)
        nflag += run_block(BLK, X + 16 * i0, shared ? s1 : seed ? seed + 5 * i0 : NULL,
                           branch, branches ? branches + i0 : NULL, check, &K, &w,
                           q + 5 * i0, ok + i0, reachable + i0, excess + i0, off + i0,
                           within + i0, pos_err + i0, rot_err + i0, br + i0,
                           converged + i0, flag + i0);
    if (full < n) {
        /* The last, partial block runs padded to BLK samples (copies of its last
         * target): every sample then takes the same vector code, so its result does
         * not depend on its place in the batch (a remainder loop would call libm's
         * scalar functions, which can differ in the last bit and flip a branch). */
        long nb = n - full;
        double Xp[16 * BLK], sp[5 * BLK], qp[5 * BLK], ex[BLK], of[BLK], pe[BLK], re[BLK];
        uint8_t okp[BLK], rp[BLK], wp[BLK], cp[BLK], fp[BLK];
        int64_t bp[BLK], bsp[BLK];
        for (long i = 0; i < BLK; i++) {
            long src = full + (i < nb ? i : nb - 1);
            memcpy(Xp + 16 * i, X + 16 * src, 16 * sizeof(double));
            bsp[i] = branches ? branches[src] : branch;
            if (seed)
                memcpy(sp + 5 * i, shared ? seed : seed + 5 * src, 5 * sizeof(double));
        }
        /* the per-sample branches only where they were given: one branch forced for
         * every sample takes the one-branch stages, as in the full blocks (bsp holds
         * it at every sample, which run_block would solve as four branches and a
         * choice: the same values, four times the work) */
        run_block(BLK, Xp, seed ? sp : NULL, branch, branches ? bsp : NULL, check, &K, &w,
                  qp, okp, rp, ex, of, wp, pe, re, bp, cp, fp);
        memcpy(q + 5 * full, qp, 5 * nb * sizeof(double));
        memcpy(ok + full, okp, nb);
        memcpy(reachable + full, rp, nb);
        memcpy(excess + full, ex, nb * sizeof(double));
        memcpy(off + full, of, nb * sizeof(double));
        memcpy(within + full, wp, nb);
        memcpy(pos_err + full, pe, nb * sizeof(double));
        memcpy(rot_err + full, re, nb * sizeof(double));
        memcpy(br + full, bp, nb * sizeof(int64_t));
        memcpy(converged + full, cp, nb);
        memcpy(flag + full, fp, nb);
        for (long i = 0; i < nb; i++)
            nflag += fp[i] != 0;
    }
    return nflag;
}
