/* Closed-form IK of OPW and UR-type 6R arms: all of coopsim.robots.ik_6r.ik_6r per
 * sample (validation of the target, the solver's wrist target, all 8 branches, the 2*pi
 * wrap and shifts into the limits and toward the seed, the branch choice, the FK check
 * of the chosen answer with the model's own kinematics and its pose errors).
 *
 * The formulas are those of the numpy code (`_opw_branches`, `_ur_branches`, `ik_6r`),
 * with two rewrites that change results only by rounding: a branch whose wrist angles
 * differ from its sibling's by a half turn (OPW: wrist flipped; UR: the second t5) takes
 * them from the sibling (atan2(-y, -x) = atan2(y, x) -+ pi, cos and sin negated) instead
 * of calling atan2, cos and sin again, and sin(-g) is -sin(g). No FMA contraction
 * (-std=c11 implies -ffp-contract=off). Samples left to the numpy code are flagged:
 * invalid targets (FLAG_INVALID) and non-finite results (FLAG_NONFINITE).
 *
 * Samples are processed in blocks of BLK, structure-of-arrays on the stack (the block's
 * targets too: they are transposed first, see ik_closed_form.h, the helpers this file
 * shares with rhino_ik.c); every loop over the samples of a block is `omp simd` and
 * branch-free, so atan2, acos, asin, sin
 * and cos run through libmvec's vector variants (see simd_math.h). Integers next to
 * doubles in those loops are 64-bit, so both use the same number of vector lanes.
 *
 * Layout: targets X (n, 4, 4) row-major, seeds (n, 6) or NULL; outputs q (n, 6) and one
 * value per sample for every other field; optionally every branch: q_all (n, 8, 6) and
 * valid (n, 8). P holds the model's constants (P_* offsets, packed by
 * coopsim.robots.ik_6r._native_params).
 */
/* A select between two computed values (c ? a : b) vectorises for AVX2 and SSE only if
 * the compiler may evaluate both sides; that changes no result, only floating-point
 * exception flags are not kept. */
#pragma GCC optimize("no-trapping-math")

#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include "ik_closed_form.h"

/* Offsets into P. */
#define P_WB 0       /* inv(X_base) of the solver's DH frame 0, 4x4 row-major */
#define P_WT 16      /* inv(X_tool) of the solver's tool, 4x4 */
#define P_BASE 32    /* FK check: the model's base, 4x4 */
#define P_TOOL 48    /* FK check: the model's tool, 4x4 */
#define P_T 64       /* FK check: joint i = Rz(q_i + off_i) T_i, T_i rows 0-2 (6 x 12) */
#define P_OFF 136    /* FK check: angle offsets (6) */
#define P_A 142      /* solver DH a (6) */
#define P_D 148      /* solver DH d (6) */
#define P_TH0 154    /* theta_i = s_i q_i + theta0_i: theta0 (6) */
#define P_SIGN 160   /* s (6) */
#define P_QMIN 166
#define P_QMAX 172
#define P_K 178      /* OPW: hypot(a3, d4) */
#define P_PSI 179    /* OPW: atan2(d4, a3) */
#define P_FAMILY 180 /* 0 OPW, 1 UR */
#define P_ACCEPT_TOL 181
#define P_ORTH_TOL 182
#define P_LIMIT_TOL 183
#define P_COUNT 184

#define FLAG_INVALID 1
#define FLAG_NONFINITE 4

#define BLK 64

/* sin of an angle whose cos the same loop takes: GCC would merge the two calls into one
 * sincos call, which does not vectorise; t + 0.0 is another value for the compiler and
 * the same angle (only -0.0 becomes +0.0) */
INLINE double sin2(double t) { return sin(t + 0.0); }

/* atan2(-y, -x) from t = atan2(y, x) (t = 0 on the singularity stays 0) */
INLINE double half_turn(double t, int64_t sing)
{
    double u = t > 0.0 ? t - PI : t + PI;
    return sing ? 0.0 : u;
}

typedef struct {
    double wb[16], wt[16], base[16], tool[16], T[6][12], off[6];
    double a[6], d[6], th0[6], sign[6], qmin[6], qmax[6];
    double k, psi, accept_tol, orth_tol, limit_tol;
    int family;
} consts_t;

typedef struct {
    double R[9][BLK], p[3][BLK];       /* the solver's wrist target W, rows of R */
    double q[8][6][BLK];               /* DH angles, then joint values, per branch */
    double ex[8][BLK], cost[8][BLK];
    int64_t reach[8][BLK], within[8][BLK];
    double qs[6][BLK], cq[6][BLK], sq[6][BLK], exs[BLK], b[BLK];
    double X[16][BLK];                 /* the block's targets, X[k][s] = X_s[k / 4][k % 4] */
    int64_t reachs[BLK], withins[BLK], ok[BLK], flag[BLK];
} work_t;

/* spatial.check_transform and W = inv(X_base) X inv(X_tool). */
INLINE void stage_target(long nb, const double *restrict X, const consts_t *restrict K,
                         work_t *restrict w)
{
    const double otol = K->orth_tol;
    double wb[16], wt[16];
    for (int k = 0; k < 16; k++) {
        wb[k] = K->wb[k];
        wt[k] = K->wt[k];
    }
    load_targets(nb, X, w->X[0], BLK);
    const double *restrict Xr = w->X[0];
#pragma omp simd
    for (long s = 0; s < nb; s++) {
        int64_t valid = valid_transform(Xr, BLK, s, otol);
        /* rows 0-2 of X inv(X_tool), then inv(X_base) times that (row 3 of X: 0 0 0 1) */
        double W00 = times_tool(Xr, BLK, s, wt, 0, 0), W01 = times_tool(Xr, BLK, s, wt, 0, 1);
        double W02 = times_tool(Xr, BLK, s, wt, 0, 2), W03 = times_tool(Xr, BLK, s, wt, 0, 3);
        double W10 = times_tool(Xr, BLK, s, wt, 1, 0), W11 = times_tool(Xr, BLK, s, wt, 1, 1);
        double W12 = times_tool(Xr, BLK, s, wt, 1, 2), W13 = times_tool(Xr, BLK, s, wt, 1, 3);
        double W20 = times_tool(Xr, BLK, s, wt, 2, 0), W21 = times_tool(Xr, BLK, s, wt, 2, 1);
        double W22 = times_tool(Xr, BLK, s, wt, 2, 2), W23 = times_tool(Xr, BLK, s, wt, 2, 3);
#define W1_(k) ((k) == 0 ? W00 : (k) == 1 ? W01 : (k) == 2 ? W02 : (k) == 3 ? W03          \
                : (k) == 4 ? W10 : (k) == 5 ? W11 : (k) == 6 ? W12 : (k) == 7 ? W13      \
                : (k) == 8 ? W20 : (k) == 9 ? W21 : (k) == 10 ? W22 : W23)
#pragma GCC unroll 3
        for (int r = 0; r < 3; r++) {
#pragma GCC unroll 3
            for (int c = 0; c < 3; c++)
                w->R[3 * r + c][s] = wb[4 * r] * W1_(c) + wb[4 * r + 1] * W1_(4 + c)
                                     + wb[4 * r + 2] * W1_(8 + c);
            w->p[r][s] = wb[4 * r] * W1_(3) + wb[4 * r + 1] * W1_(7) + wb[4 * r + 2] * W1_(11)
                         + wb[4 * r + 3];
        }
#undef W1_
        w->flag[s] = valid ? 0 : FLAG_INVALID;
    }
}

/* One elbow branch of _opw_branches (el = 0: +g0, 1: -g0) and its wrist flip. */
INLINE void opw_elbow(work_t *restrict w, long s, int b0, int el, double g0, double sg0,
                  double cg0, double tvu, double t1, double c1, double s1,
                  int64_t reach, double ex, double k, double psi, double a2)
{
    const double R00 = w->R[0][s], R01 = w->R[1][s], R02 = w->R[2][s];
    const double R10 = w->R[3][s], R11 = w->R[4][s], R12 = w->R[5][s];
    const double R20 = w->R[6][s], R21 = w->R[7][s], R22 = w->R[8][s];
    double g = el ? -g0 : g0;
    double sgg = el ? -sg0 : sg0;
    double t3 = g - psi;
    double t2 = tvu - atan2(k * sgg, a2 + k * cg0);
    double t23 = t2 + t3;
    double c23 = cos(t23), s23 = sin2(t23);
    /* M = R03^T R; R03 columns x3 = (c1 c23, s1 c23, -s23), y3 = (s1, -c1, 0),
     * z3 = (-c1 s23, -s1 s23, -c23) */
    double x30 = c1 * c23, x31 = s1 * c23, x32 = -s23;
    double y30 = s1, y31 = -c1;
    double z30 = -c1 * s23, z31 = -s1 * s23, z32 = -c23;
    double M00 = x30 * R00 + x31 * R10 + x32 * R20;
    double M01 = x30 * R01 + x31 * R11 + x32 * R21;
    double M02 = x30 * R02 + x31 * R12 + x32 * R22;
    double M10 = y30 * R00 + y31 * R10;
    double M11 = y30 * R01 + y31 * R11;
    double M12 = y30 * R02 + y31 * R12;
    double M22 = z30 * R02 + z31 * R12 + z32 * R22;
    int64_t sing = nmax(fabs(M02), fabs(M12)) < 1e-300;
    double t4 = atan2(M12, M02);
    t4 = sing ? 0.0 : t4;
    double c4 = cos(t4), s4 = sin2(t4);
    double m02 = c4 * M02 + s4 * M12;
    double m10 = -s4 * M00 + c4 * M10;
    double m11 = -s4 * M01 + c4 * M11;
    double uu = atan2(m02, M22);
    double t6 = atan2(m10, m11);
    /* flipped: t4 + pi: c4, s4, m02, m10, m11 negated */
    double t4f = half_turn(t4, sing);
    double uuf = sing ? uu : -uu;
    double t6f = sing ? t6 : half_turn(t6, 0);
    const int b = b0 + 2 * el;
    w->q[b][0][s] = t1, w->q[b + 1][0][s] = t1;
    w->q[b][1][s] = t2, w->q[b + 1][1][s] = t2;
    w->q[b][2][s] = t3, w->q[b + 1][2][s] = t3;
    w->q[b][3][s] = t4, w->q[b + 1][3][s] = t4f;
    w->q[b][4][s] = -uu, w->q[b + 1][4][s] = -uuf;
    w->q[b][5][s] = t6, w->q[b + 1][5][s] = t6f;
    w->reach[b][s] = reach, w->reach[b + 1][s] = reach;
    w->ex[b][s] = ex, w->ex[b + 1][s] = ex;
}

/* _opw_branches, one shoulder (sh = 0 front, 1 back): branches 4 sh + 2 el + fl. */
INLINE void stage_opw(long nb, int sh, const consts_t *restrict K, work_t *restrict w)
{
    const double a1 = K->a[0], a2 = K->a[1];
    const double d1 = K->d[0], d3 = K->d[2], d6 = K->d[5];
    const double k = K->k, psi = K->psi;
    const double a2sq = a2 * a2, ksq = k * k, den = 2 * a2 * k;
    const double lo_r = fabs(fabs(a2) - k), hi_r = fabs(a2) + k, d3sq = d3 * d3;
    const double sgn = sh ? -1.0 : 1.0;
    const int b0 = 4 * sh;
#pragma omp simd
    for (long s = 0; s < nb; s++) {
        const double R02 = w->R[2][s], R12 = w->R[5][s], R22 = w->R[8][s];
        double wx = w->p[0][s] - d6 * R02, wy = w->p[1][s] - d6 * R12;
        double wz = w->p[2][s] - d6 * R22;
        double r2 = wx * wx + wy * wy;
        double X0 = sqrt(nmax(r2 - d3sq, 0.0));
        int64_t reach1 = r2 - d3sq >= -1e-12;
        double v = d1 - wz;
        double X = sgn * X0;
        double t1 = atan2(wy, wx) - atan2(d3, X);
        double u = X - a1;
        double s2 = u * u + v * v;
        double cg = (s2 - a2sq - ksq) / den;
        int64_t reach = reach1 & (fabs(cg) <= 1 + 1e-12);
        double g0 = acos(nmin(nmax(cg, -1.0), 1.0));
        double sr = sqrt(s2);
        double ex = nmax(nmax(sr - hi_r, lo_r - sr), 0.0);
        double c1 = cos(t1), s1 = sin2(t1);
        double sg0 = sin2(g0), cg0 = cos(g0);
        double tvu = atan2(v, u);
        opw_elbow(w, s, b0, 0, g0, sg0, cg0, tvu, t1, c1, s1, reach, ex, k, psi, a2);
        opw_elbow(w, s, b0, 1, g0, sg0, cg0, tvu, t1, c1, s1, reach, ex, k, psi, a2);
    }
}

/* One wrist branch of _ur_branches (wr = 0: t5 from atan2, 1: t5 negated and t6 turned
 * by pi) and its two elbows. */
INLINE void ur_wrist(work_t *restrict w, long s, const double a2, const double a3,
                     const double d1, const double d5, int b0, int wr,
                     double t1, double c1, double s1, double t5, double st5, double ct5,
                     double t6, double c6, double s6, int64_t sing, double p5x, double p5y,
                     double p5z, double rc, double exr)
{
    const double a2sq = a2 * a2, a3sq = a3 * a3, den = 2 * a2 * a3;
    const double hi_r = fabs(a2) + fabs(a3), lo_r = fabs(fabs(a2) - fabs(a3));
    const double R00 = w->R[0][s], R01 = w->R[1][s], R02 = w->R[2][s];
    const double R10 = w->R[3][s], R11 = w->R[4][s], R12 = w->R[5][s];
    const double R20 = w->R[6][s], R21 = w->R[7][s], R22 = w->R[8][s];
    double T5 = wr ? -t5 : t5, S5 = wr ? -st5 : st5;
    double T6 = wr ? half_turn(t6, sing) : t6;
    double C6 = wr ? (sing ? c6 : -c6) : c6, S6 = wr ? (sing ? s6 : -s6) : s6;
    /* R04 = R R46^T: R46 rows (c5 c6, -c5 s6, -s5), (s5 c6, -s5 s6, c5), (-s6, -c6, 0) */
    double r0 = ct5 * C6, r1 = -(ct5 * S6), r2 = -S5;
    double R04_00 = R00 * r0 + R01 * r1 + R02 * r2;
    double R04_10 = R10 * r0 + R11 * r1 + R12 * r2;
    double R04_20 = R20 * r0 + R21 * r1 + R22 * r2;
    double R04_02 = R00 * -S6 + R01 * -C6;
    double R04_12 = R10 * -S6 + R11 * -C6;
    double R04_22 = R20 * -S6 + R21 * -C6;
    /* R14 = R01^T R04 with R01 columns (c1, s1, 0), (0, 0, 1), (s1, -c1, 0) */
    double t234 = atan2(R04_20, c1 * R04_00 + s1 * R04_10);
    /* o4 = p - d6 z6 - d5 z4, in frame 1 (o1 = (0, 0, d1)) */
    double o4x = p5x - d5 * R04_02, o4y = p5y - d5 * R04_12;
    double o4z = p5z - d5 * R04_22;
    double x = c1 * o4x + s1 * o4y, y = o4z - d1;
    double s2 = x * x + y * y;
    double c3 = (s2 - a2sq - a3sq) / den;
    /* reach1 & reach5 & reach3 (rc = max(|ratio|, |c5|), NaN stays NaN) */
    int64_t reach = (rc <= 1 + 1e-12) & (fabs(c3) <= 1 + 1e-12);
    double t3a = acos(nmin(nmax(c3, -1.0), 1.0));
    double st3 = sin2(t3a), ct3 = cos(t3a);
    double sr = sqrt(s2);
    double ex = nmax(nmax(sr - hi_r, lo_r - sr), 0.0) + exr;
    double tyx = atan2(y, x);
    /* elbow a: +t3a, elbow b: -t3a */
    double t2a = tyx - atan2(a3 * st3, a2 + a3 * ct3);
    double t2b = tyx - atan2(a3 * -st3, a2 + a3 * ct3);
    const int b = b0 + 2 * wr;
    w->q[b][0][s] = t1, w->q[b + 1][0][s] = t1;
    w->q[b][1][s] = t2a, w->q[b + 1][1][s] = t2b;
    w->q[b][2][s] = t3a, w->q[b + 1][2][s] = -t3a;
    w->q[b][3][s] = t234 - t2a - t3a, w->q[b + 1][3][s] = t234 - t2b - -t3a;
    w->q[b][4][s] = T5, w->q[b + 1][4][s] = T5;
    w->q[b][5][s] = T6, w->q[b + 1][5][s] = T6;
    w->reach[b][s] = reach, w->reach[b + 1][s] = reach;
    w->ex[b][s] = ex, w->ex[b + 1][s] = ex;
}

/* _ur_branches, one shoulder: branches 4 sh + 2 wr + el. */
INLINE void stage_ur(long nb, int sh, const consts_t *restrict K, work_t *restrict w)
{
    const double d4 = K->d[3], d6 = K->d[5], ad4 = fabs(d4);
    const double a2 = K->a[1], a3 = K->a[2], d1 = K->d[0], d5 = K->d[4];
    const int b0 = 4 * sh;
#pragma omp simd
    for (long s = 0; s < nb; s++) {
        const double R00 = w->R[0][s], R01 = w->R[1][s], R02 = w->R[2][s];
        const double R10 = w->R[3][s], R11 = w->R[4][s], R12 = w->R[5][s];
        const double R22 = w->R[8][s];
        const double px = w->p[0][s], py = w->p[1][s], pz = w->p[2][s];
        double p5x = px - d6 * R02, p5y = py - d6 * R12, p5z = pz - d6 * R22;
        double r = sqrt(p5x * p5x + p5y * p5y);
        double phi = atan2(p5y, p5x);
        double ratio = d4 / (r > 0.0 ? r : 1.0);
        ratio = r > 0.0 ? ratio : INFINITY;
        double base = asin(nmin(nmax(ratio, -1.0), 1.0));
        double t1 = sh ? phi + PI - base : phi + base;
        double c1 = cos(t1), s1 = sin2(t1);
        /* n1 = z1 = (s1, -c1, 0) */
        double c5 = ((px * s1 + py * -c1) - d4) / d6;
        /* z1 in the tool's axes: (s5 c6, -s5 s6, c5) */
        double zx0 = R00 * s1 + R10 * -c1, zx1 = R01 * s1 + R11 * -c1;
        double zx2 = R02 * s1 + R12 * -c1;
        double s5a = sqrt(zx0 * zx0 + zx1 * zx1);
        int64_t sing = nmax(fabs(zx0), fabs(zx1)) < 1e-300;
        double t5 = atan2(s5a, zx2);
        double st5 = sin2(t5), ct5 = cos(t5);
        double t6 = atan2(-zx1, zx0);
        t6 = sing ? 0.0 : t6;
        double c6 = cos(t6), s6 = sin2(t6);
        double exr = fabs(ratio) <= 1 + 1e-12 ? 0.0 : ad4 - r;
        double rc = nmax(fabs(ratio), fabs(c5));
        ur_wrist(w, s, a2, a3, d1, d5, b0, 0, t1, c1, s1, t5, st5, ct5, t6, c6, s6, sing, p5x, p5y, p5z,
                 rc, exr);
        ur_wrist(w, s, a2, a3, d1, d5, b0, 1, t1, c1, s1, t5, st5, ct5, t6, c6, s6, sing, p5x, p5y, p5z,
                 rc, exr);
    }
}

/* Joint j of branch b: DH angle to joint value, principal value, 2*pi shifts into the
 * limits and toward the seed (ik.wrap_into_limits), the limit check and the seed cost. */
INLINE void stage_joint(long nb, int b, int j, const double *restrict seed,
                        const consts_t *restrict K, work_t *restrict w)
{
    const double th0 = K->th0[j], sgn = K->sign[j];
    const double lo = K->qmin[j], hi = K->qmax[j];
    const double lo_t = lo - K->limit_tol, hi_t = hi + K->limit_tol;
    const int64_t first = j == 0;
    double *restrict Q = w->q[b][j];
    int64_t *restrict IN = w->within[b];
    double *restrict C = w->cost[b];
    if (seed) {
#pragma omp simd
        for (long s = 0; s < nb; s++) {
            double a = (Q[s] - th0) * sgn + PI;
            double v = (a - TWO_PI * nfloor(a / TWO_PI)) - PI;
            double up = v + TWO_PI, dn = v - TWO_PI;
            double o = (v < lo) & (up <= hi) ? up : v;
            o = (v > hi) & (dn >= lo) ? dn : o;
            double sd = seed[6 * s + j];
            double near = o + TWO_PI * nround((sd - o) / TWO_PI);
            o = (near >= lo) & (near <= hi) ? near : o;
            Q[s] = o;
            int64_t in = (o >= lo_t) & (o <= hi_t);
            IN[s] = (first | IN[s]) & in;
            double dq = o - sd;
            double c = first ? 0.0 : C[s];
            C[s] = first ? dq * dq : c + dq * dq;
        }
    } else {
#pragma omp simd
        for (long s = 0; s < nb; s++) {
            double a = (Q[s] - th0) * sgn + PI;
            double v = (a - TWO_PI * nfloor(a / TWO_PI)) - PI;
            double up = v + TWO_PI, dn = v - TWO_PI;
            double o = (v < lo) & (up <= hi) ? up : v;
            o = (v > hi) & (dn >= lo) ? dn : o;
            Q[s] = o;
            int64_t in = (o >= lo_t) & (o <= hi_t);
            IN[s] = (first | IN[s]) & in;
            C[s] = (double)b;    /* no seed: the first valid branch */
        }
    }
}

/* stage_joint for a joint whose angle branch b shares with branch src < b (the same
 * value, written by the same statement of stage_opw / stage_ur): its wrapped value is
 * copied, only the limit check and the seed cost are done again. The result is the
 * one stage_joint gives, without its two divisions per sample. */
INLINE void stage_joint_same(long nb, int b, int src, int j, const double *restrict seed,
                             const consts_t *restrict K, work_t *restrict w)
{
    const double lo_t = K->qmin[j] - K->limit_tol, hi_t = K->qmax[j] + K->limit_tol;
    const int64_t first = j == 0;
    const double *restrict S = w->q[src][j];
    double *restrict Q = w->q[b][j];
    int64_t *restrict IN = w->within[b];
    double *restrict C = w->cost[b];
    if (seed) {
#pragma omp simd
        for (long s = 0; s < nb; s++) {
            double o = S[s];
            Q[s] = o;
            int64_t in = (o >= lo_t) & (o <= hi_t);
            IN[s] = (first | IN[s]) & in;
            double dq = o - seed[6 * s + j];
            double c = first ? 0.0 : C[s];
            C[s] = first ? dq * dq : c + dq * dq;
        }
    } else {
#pragma omp simd
        for (long s = 0; s < nb; s++) {
            double o = S[s];
            Q[s] = o;
            int64_t in = (o >= lo_t) & (o <= hi_t);
            IN[s] = (first | IN[s]) & in;
            C[s] = (double)b;
        }
    }
}

/* The branch whose joint j angle branch b takes over (b itself if none): joint 1 is the
 * same for the four branches of a shoulder; OPW: joints 2 and 3 for the two wrists of
 * an elbow; UR: joints 5 and 6 for the two elbows of a wrist. */
INLINE int joint_source(int family, int b, int j)
{
    if (j == 0) return b & ~3;
    if (family == 0 ? (j == 1 || j == 2) : (j == 4 || j == 5)) return b & ~1;
    return b;
}

/* The branch choice (or the forced branch) and the chosen joint values. */
INLINE void stage_choice(long nb, long branch, const consts_t *restrict K,
                         work_t *restrict w)
{
    double off[6];
    for (int j = 0; j < 6; j++)
        off[j] = K->off[j];
    const double fixed = branch >= 0 ? 1.0 : 0.0, bfix = (double)branch;
#pragma omp simd
    for (long s = 0; s < nb; s++) {
        /* ik_6r: cost + big where a branch is not valid, + big again where it is out of
         * reach, big = 1e6 + the sample's largest cost; argmin (ties: the lowest index) */
        double mx = 0.0;
#pragma GCC unroll 8
        for (int b = 0; b < 8; b++)
            mx = nmax(mx, w->cost[b][s]);
        double big = 1e6 + mx;
        double best = 0.0, eb = 0.0;
#pragma GCC unroll 8
        for (int b = 0; b < 8; b++) {
            int64_t r = w->reach[b][s], in = w->within[b][s];
            double e = (w->cost[b][s] + ((r & in) ? 0.0 : big)) + (r ? 0.0 : big);
            int64_t better = b == 0 ? 1 : e < eb;
            best = better ? (double)b : best;
            eb = better ? e : eb;
        }
        double bb = fixed != 0.0 ? bfix : best;
        w->b[s] = bb;
        int64_t rs = 0, ws = 0;
        double xs = 0.0;
#pragma GCC unroll 8
        for (int b = 0; b < 8; b++) {
            int64_t is = bb == (double)b;
            rs = is ? w->reach[b][s] : rs;
            ws = is ? w->within[b][s] : ws;
            xs = is ? w->ex[b][s] : xs;
        }
        w->reachs[s] = rs;
        w->withins[s] = ws;
        w->exs[s] = xs;
#pragma GCC unroll 6
        for (int j = 0; j < 6; j++) {
            double v = 0.0;
#pragma GCC unroll 8
            for (int b = 0; b < 8; b++)
                v = bb == (double)b ? w->q[b][j][s] : v;
            w->qs[j][s] = v;
            w->cq[j][s] = v + off[j];
        }
    }
}

/* stage_choice for one branch b forced at every sample: its values, nothing else read
 * (the other branches are not computed then, see run_block). */
INLINE void stage_forced(long nb, int b, const consts_t *restrict K, work_t *restrict w)
{
    forced_rows(nb, 6, w->q[b][0], K->off, w->qs[0], w->cq[0], BLK);
    for (long s = 0; s < nb; s++) {
        w->b[s] = (double)b;
        w->reachs[s] = w->reach[b][s];
        w->withins[s] = w->within[b][s];
        w->exs[s] = w->ex[b][s];
    }
}

/* FK of the chosen q (base, Rz(q_i + off_i) T_i, tool), pose errors, the ok bits. */
INLINE void stage_check(long nb, const consts_t *restrict K, work_t *restrict w,
                        double *restrict pos_out, double *restrict rot_out)
{
    double base[16], tool[16], T[6][12];
    for (int k = 0; k < 16; k++) {
        base[k] = K->base[k];
        tool[k] = K->tool[k];
    }
    for (int j = 0; j < 6; j++)
        for (int k = 0; k < 12; k++)
            T[j][k] = K->T[j][k];
    const double atol = K->accept_tol;
#pragma omp simd
    for (long s = 0; s < nb; s++) {
        double fx0 = base[0], fx1 = base[4], fx2 = base[8];
        double fy0 = base[1], fy1 = base[5], fy2 = base[9];
        double fz0 = base[2], fz1 = base[6], fz2 = base[10];
        double fp0 = base[3], fp1 = base[7], fp2 = base[11];
#pragma GCC unroll 6
        for (int j = 0; j < 6; j++) {
            double c = w->cq[j][s], sn = w->sq[j][s];
            double xr0 = c * fx0 + sn * fy0, xr1 = c * fx1 + sn * fy1, xr2 = c * fx2 + sn * fy2;
            double yr0 = c * fy0 - sn * fx0, yr1 = c * fy1 - sn * fx1, yr2 = c * fy2 - sn * fx2;
            const double *t = T[j];
            fp0 = fp0 + t[3] * xr0 + t[7] * yr0 + t[11] * fz0;
            fp1 = fp1 + t[3] * xr1 + t[7] * yr1 + t[11] * fz1;
            fp2 = fp2 + t[3] * xr2 + t[7] * yr2 + t[11] * fz2;
            double nx0 = t[0] * xr0 + t[4] * yr0 + t[8] * fz0;
            double nx1 = t[0] * xr1 + t[4] * yr1 + t[8] * fz1;
            double nx2 = t[0] * xr2 + t[4] * yr2 + t[8] * fz2;
            double ny0 = t[1] * xr0 + t[5] * yr0 + t[9] * fz0;
            double ny1 = t[1] * xr1 + t[5] * yr1 + t[9] * fz1;
            double ny2 = t[1] * xr2 + t[5] * yr2 + t[9] * fz2;
            fz0 = t[2] * xr0 + t[6] * yr0 + t[10] * fz0;
            fz1 = t[2] * xr1 + t[6] * yr1 + t[10] * fz1;
            fz2 = t[2] * xr2 + t[6] * yr2 + t[10] * fz2;
            fx0 = nx0, fx1 = nx1, fx2 = nx2;
            fy0 = ny0, fy1 = ny1, fy2 = ny2;
        }
        pose_err_t e = tool_pose_errors(fx0, fx1, fx2, fy0, fy1, fy2, fz0, fz1, fz2, fp0, fp1,
                                        fp2, tool, w->X[0], BLK, s);
        const double pos = e.pos, rot = e.rot;
        pos_out[s] = pos;
        rot_out[s] = rot;
        w->ok[s] = w->reachs[s] & w->withins[s] & (pos <= atol) & (rot <= atol);
        int64_t fin = finite(pos) & finite(rot) & finite(w->exs[s]);
        w->flag[s] = w->flag[s] | (fin ? 0 : FLAG_NONFINITE);
    }
}

INLINE long stage_output(long nb, const work_t *restrict w, double *restrict q_out,
                         uint8_t *restrict ok_out, uint8_t *restrict reach_out,
                         double *restrict excess_out, uint8_t *restrict within_out,
                         int64_t *restrict br_out, uint8_t *restrict flag_out,
                         double *restrict q_all, uint8_t *restrict valid)
{
    long nflag = 0;
    for (long s = 0; s < nb; s++) {
        for (int j = 0; j < 6; j++)
            q_out[6 * s + j] = w->qs[j][s];
        ok_out[s] = (uint8_t)w->ok[s];
        reach_out[s] = (uint8_t)w->reachs[s];
        excess_out[s] = w->exs[s];
        within_out[s] = (uint8_t)w->withins[s];
        br_out[s] = (int64_t)w->b[s];
        flag_out[s] = (uint8_t)w->flag[s];
        nflag += w->flag[s] != 0;
    }
    if (q_all) {
        for (long s = 0; s < nb; s++)
            for (int b = 0; b < 8; b++) {
                for (int j = 0; j < 6; j++)
                    q_all[48 * s + 6 * b + j] = w->q[b][j][s];
                valid[8 * s + b] = (uint8_t)(w->reach[b][s] & w->within[b][s]);
            }
    }
    return nflag;
}

INLINE long run_block(long nb, const double *restrict Xb, const double *restrict sb,
                      long branch, const consts_t *restrict K, work_t *restrict w,
                      double *restrict q, uint8_t *restrict ok, uint8_t *restrict reachable,
                      double *restrict excess, uint8_t *restrict within,
                      double *restrict pos_err, double *restrict rot_err,
                      int64_t *restrict br, uint8_t *restrict flag,
                      double *restrict q_all, uint8_t *restrict valid)
{
    stage_target(nb, Xb, K, w);
    if (branch >= 0 && branch < 8 && !q_all) {
        /* one branch forced and the others not asked for: only its shoulder's branches
         * and its own joints (stage_joint on an angle gives what stage_joint_same copies:
         * the same operations on the same value) */
        const int b = (int)branch;
        if (K->family == 0)
            stage_opw(nb, b / 4, K, w);
        else
            stage_ur(nb, b / 4, K, w);
        for (int j = 0; j < 6; j++)
            stage_joint(nb, b, j, sb, K, w);
        stage_forced(nb, b, K, w);
    } else {
        if (K->family == 0) {
            stage_opw(nb, 0, K, w);
            stage_opw(nb, 1, K, w);
        } else {
            stage_ur(nb, 0, K, w);
            stage_ur(nb, 1, K, w);
        }
        for (int b = 0; b < 8; b++)
            for (int j = 0; j < 6; j++) {
                const int src = joint_source(K->family, b, j);
                if (src == b)
                    stage_joint(nb, b, j, sb, K, w);
                else
                    stage_joint_same(nb, b, src, j, sb, K, w);
            }
        stage_choice(nb, branch, K, w);
    }
    sincos_rows(nb, 6, w->cq[0], w->sq[0], BLK);
    stage_check(nb, K, w, pos_err, rot_err);
    return stage_output(nb, w, q, ok, reachable, excess, within, br, flag, q_all, valid);
}

/* ik_6r on n targets. seed (n, 6) or NULL; branch >= 0 forces that branch; q_all and
 * valid NULL or (n, 8, 6) and (n, 8): every branch. Returns the number of flagged
 * samples (flag[i] != 0), which the caller redoes with the numpy code. */
COOPSIM_KERNEL
long coopsim_ik_6r(long n, const double *restrict X, const double *restrict seed,
                   long branch, const double *restrict P, double *restrict q,
                   uint8_t *restrict ok, uint8_t *restrict reachable,
                   double *restrict excess, uint8_t *restrict within,
                   double *restrict pos_err, double *restrict rot_err,
                   int64_t *restrict br, uint8_t *restrict flag, double *restrict q_all,
                   uint8_t *restrict valid)
{
    consts_t K;
    for (int k = 0; k < 16; k++) {
        K.wb[k] = P[P_WB + k];
        K.wt[k] = P[P_WT + k];
        K.base[k] = P[P_BASE + k];
        K.tool[k] = P[P_TOOL + k];
    }
    for (int j = 0; j < 6; j++) {
        for (int k = 0; k < 12; k++)
            K.T[j][k] = P[P_T + 12 * j + k];
        K.off[j] = P[P_OFF + j];
        K.a[j] = P[P_A + j];
        K.d[j] = P[P_D + j];
        K.th0[j] = P[P_TH0 + j];
        K.sign[j] = P[P_SIGN + j];
        K.qmin[j] = P[P_QMIN + j];
        K.qmax[j] = P[P_QMAX + j];
    }
    K.k = P[P_K];
    K.psi = P[P_PSI];
    K.family = P[P_FAMILY] != 0.0;
    K.accept_tol = P[P_ACCEPT_TOL];
    K.orth_tol = P[P_ORTH_TOL];
    K.limit_tol = P[P_LIMIT_TOL];

    work_t w;
    long nflag = 0;
    long full = n - n % BLK;
    for (long i0 = 0; i0 < full; i0 += BLK)
        nflag += run_block(BLK, X + 16 * i0, seed ? seed + 6 * i0 : NULL, branch, &K, &w,
                           q + 6 * i0, ok + i0, reachable + i0, excess + i0, within + i0,
                           pos_err + i0, rot_err + i0, br + i0, flag + i0,
                           q_all ? q_all + 48 * i0 : NULL, valid ? valid + 8 * i0 : NULL);
    if (full < n) {
        /* the last, partial block runs padded to BLK samples (copies of its last
         * target), so every sample takes the same vector code */
        long nb = n - full;
        double Xp[16 * BLK], sp[6 * BLK], qp[6 * BLK], ex[BLK], pe[BLK], re[BLK],
            qa[48 * BLK];
        uint8_t okp[BLK], rp[BLK], wp[BLK], fp[BLK], vp[8 * BLK];
        int64_t bp[BLK];
        for (long i = 0; i < BLK; i++) {
            long src = full + (i < nb ? i : nb - 1);
            memcpy(Xp + 16 * i, X + 16 * src, 16 * sizeof(double));
            if (seed)
                memcpy(sp + 6 * i, seed + 6 * src, 6 * sizeof(double));
        }
        run_block(BLK, Xp, seed ? sp : NULL, branch, &K, &w, qp, okp, rp, ex, wp, pe, re, bp,
                  fp, q_all ? qa : NULL, valid ? vp : NULL);
        memcpy(q + 6 * full, qp, 6 * nb * sizeof(double));
        memcpy(ok + full, okp, nb);
        memcpy(reachable + full, rp, nb);
        memcpy(excess + full, ex, nb * sizeof(double));
        memcpy(within + full, wp, nb);
        memcpy(pos_err + full, pe, nb * sizeof(double));
        memcpy(rot_err + full, re, nb * sizeof(double));
        memcpy(br + full, bp, nb * sizeof(int64_t));
        memcpy(flag + full, fp, nb);
        if (q_all) {
            memcpy(q_all + 48 * full, qa, 48 * nb * sizeof(double));
            memcpy(valid + 8 * full, vp, 8 * nb);
        }
        for (long i = 0; i < nb; i++)
            nflag += fp[i] != 0;
    }
    return nflag;
}
