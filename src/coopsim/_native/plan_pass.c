/* One pass over a plan's samples for what the planner and the report derive from them.
 *
 * The compiled twins of
 *   coopsim_pose_errors        coopsim.spatial.pose_errors (the tool's achieved pose
 *                              against its target: position error and rotation angle),
 *                              called by coopsim.planning.assemble
 *   coopsim_kin_checks         the per-sample worst values of the planner's kinematic
 *                              checks (coopsim.planning.plan.kinematic_checks: joint
 *                              limits, speed and acceleration ratios, joint-path jumps)
 *   coopsim_phase_summary      the report's per-phase reductions of one robot
 *                              (coopsim.planning.report.phase_summary)
 *   coopsim_constraint_max     the largest residuals of conditions (2) and (3) over the
 *                              samples where a robot holds the object
 *                              (coopsim.planning.cooperative.constraint_residuals)
 *
 * The checks and the summaries pick or compare values computed with the numpy twin's
 * operations in its order (no fused multiply-adds: setup.py builds with
 * -ffp-contract=off), so they are equal bit for bit, NaN included (numpy's maximum,
 * minimum, max, argmin and argmax propagate NaN: the first NaN wins). The pose errors and
 * the constraint residuals sum products in another order than numpy's matmul and einsum
 * (BLAS): they agree to round-off, a few 1e-16 for the angles and distances near 0 that
 * these are.
 *
 * All arrays float64, C order, unless said.
 */
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include "simd_math.h"

/* numpy's maximum / minimum: NaN if either is NaN */
static inline double np_max(double a, double b) { return (a >= b || isnan(a)) ? a : b; }
static inline double np_min(double a, double b) { return (a <= b || isnan(a)) ? a : b; }

/* The sine and cosine parts of the angle of R_a^T R_b for 3 x 3 blocks with row stride
 * rs (numpy's coopsim.spatial.rotation_angle_between: the skew part's norm, the cosine
 * from the trace) */
static inline void angle_parts(const double *A, int ra, const double *B, int rb,
                               double *s_out, double *c_out)
{
    double tr = 0.0;
    for (int i = 0; i < 3; ++i) {
        double r = 0.0;
        for (int j = 0; j < 3; ++j) r += A[i * ra + j] * B[i * rb + j];
        tr += r;
    }
    double c = (tr - 1.0) / 2.0;
    c = c < -1.0 ? -1.0 : (c > 1.0 ? 1.0 : c);      /* NaN stays NaN, as np.clip */
    /* rel = A^T B: rel_ij = sum_k A_ki B_kj; only its skew part is needed */
#define REL(i, j) (A[(i)] * B[(j)] + A[ra + (i)] * B[rb + (j)] + A[2 * ra + (i)] * B[2 * rb + (j)])
    const double d0 = REL(2, 1) - REL(1, 2);
    const double d1 = REL(0, 2) - REL(2, 0);
    const double d2 = REL(1, 0) - REL(0, 1);
#undef REL
    *s_out = 0.5 * sqrt(d0 * d0 + d1 * d1 + d2 * d2);
    *c_out = c;
}

/* Angle (rad) of R_a^T R_b: atan2 of angle_parts */
static inline double angle_between(const double *A, int ra, const double *B, int rb)
{
    double s, c;
    angle_parts(A, ra, B, rb, &s, &c);
    return atan2(s, c);
}

/* Position error |p_b - p_a| and rotation angle between poses Xa and Xb (N, 4, 4).
 * Vectorised over samples (libmvec's atan2, within an ulp or two of libm's), PE_LANES
 * at a time in loops of that constant length, the last few samples padded to it (with
 * identities): every sample goes through the same vector variant of atan2 wherever it
 * is in the batch (a scalar remainder would call libm's, which can differ in the last
 * bit), so a block's values are those of the whole array's (fk.c's coopsim_fk_rates
 * calls this on its tiles of 64 samples). */
#define PE_LANES 8
/* the position error of one pair of poses and its angle's parts (angle_parts) */
static inline void pose_error_parts(const double *A, const double *B, double *pos,
                                    double *s_out, double *c_out)
{
    const double dx = B[3] - A[3], dy = B[7] - A[7], dz = B[11] - A[11];
    *pos = sqrt(dx * dx + dy * dy + dz * dz);
    angle_parts(A, 4, B, 4, s_out, c_out);
}

/* PE_LANES pairs of poses (row-major, 16 doubles each) into pos and rot: angle_between's
 * operations, its atan2 in a loop of its own over local lanes (as fk.c's block_cos_sin
 * takes cos and sin), so that it is always the vector variant */
static inline void pose_errors_lanes(const double *restrict Xa, const double *restrict Xb,
                                     double *restrict pos, double *restrict rot)
{
    double S[PE_LANES], C[PE_LANES];
#pragma omp simd
    for (int k = 0; k < PE_LANES; ++k)
        pose_error_parts(Xa + 16 * k, Xb + 16 * k, pos + k, S + k, C + k);
#pragma omp simd
    for (int k = 0; k < PE_LANES; ++k) rot[k] = atan2(S[k], C[k]);
}

COOPSIM_KERNEL
int coopsim_pose_errors(int64_t N, const double *Xa, const double *Xb, double *pos,
                        double *rot)
{
    int64_t k0 = 0;
    double P[PE_LANES], R[PE_LANES];
    for (; k0 + PE_LANES <= N; k0 += PE_LANES) {
        pose_errors_lanes(Xa + 16 * k0, Xb + 16 * k0, P, R);
        memcpy(pos + k0, P, sizeof P);
        memcpy(rot + k0, R, sizeof R);
    }
    if (k0 < N) {
        const int m = (int)(N - k0);
        double A[16 * PE_LANES], B[16 * PE_LANES];
        memcpy(A, Xa + 16 * k0, sizeof(double) * 16 * (size_t)m);
        memcpy(B, Xb + 16 * k0, sizeof(double) * 16 * (size_t)m);
        for (int k = m; k < PE_LANES; ++k)
            for (int e = 0; e < 16; ++e) A[16 * k + e] = B[16 * k + e] = e % 5 == 0;
        pose_errors_lanes(A, B, P, R);
        memcpy(pos + k0, P, sizeof(double) * (size_t)m);
        memcpy(rot + k0, R, sizeof(double) * (size_t)m);
    }
    return 0;
}

/* The worst value over the joints, per sample, of the planner's kinematic checks
 * (coopsim.planning.plan.kinematic_checks, its numpy twin):
 *   excess[k] = max_j max(q_min - q, q - q_max)
 *   ratio[k]  = max_j |qd| / qd_max
 *   acc[k]    = max_j max(|qdd|, |qd[k] - qd[k-1]| / dt) / qdd_max   (k = 0: |qdd|)
 *   jump[k]   = max_j |q[k] - q[k-1] - dt (qd[k] + qd[k-1]) / 2|    (k = 0: 0)
 *   bad[k]    = some joint's gap above jump_tol + 1.02 min(A dt^2 / 4, 2 V dt) (the
 *               slack only where both are finite), uint8 (k = 0: 0)
 * with dt = t[k] - t[k-1], A = qdd_max, V = qd_max; n >= 1; for the samples
 * k0 <= k < k1 of the N (a block: the arrays are the whole plan's). The samples after
 * the first side by side in vector lanes (each lane the same operations in the same
 * order as one sample at a time, so the same bits). */

/* the plan's first sample: no step before it (its jump 0, its acceleration |qdd| alone) */
static inline void kin_first(int32_t n, const double *q, const double *qd, const double *qdd,
                             const double *q_min, const double *q_max, const double *qd_max,
                             const double *qdd_max, double *excess, double *ratio,
                             double *acc, double *jump, uint8_t *bad)
{
    double ex = 0.0, ra = 0.0, ac = 0.0;
    for (int j = 0; j < n; ++j) {
        const double e = np_max(q_min[j] - q[j], q[j] - q_max[j]);
        const double r = fabs(qd[j]) / qd_max[j];
        const double a = fabs(qdd[j]) / qdd_max[j];
        ex = j == 0 ? e : np_max(ex, e);
        ra = j == 0 ? r : np_max(ra, r);
        ac = j == 0 ? a : np_max(ac, a);
    }
    excess[0] = ex, ratio[0] = ra, acc[0] = ac, jump[0] = 0.0, bad[0] = 0;
}

#define KC_TILE 128

COOPSIM_KERNEL
int coopsim_kin_checks(int64_t N, int32_t n, int64_t k0, int64_t k1, const double *t,
                       const double *q,
                       const double *qd, const double *qdd, const double *q_min,
                       const double *q_max, const double *qd_max, const double *qdd_max,
                       double jump_tol, double *excess, double *ratio, double *acc,
                       double *jump, uint8_t *bad)
{
    if (n < 1 || k0 < 0 || k1 > N) return -2;
    if (k0 == 0 && k1 > 0) {            /* the first sample: no step before it */
        kin_first(n, q, qd, qdd, q_min, q_max, qd_max, qdd_max, excess, ratio, acc, jump,
                  bad);
        k0 = 1;
    }
    /* tiles of samples, the joints outside, each joint's terms for the tile's samples in
     * vector lanes; per sample the joints are folded in their order */
    for (int64_t c = k0; c < k1; c += KC_TILE) {
        const int m = (int)(k1 - c < KC_TILE ? k1 - c : KC_TILE);
        double dt[KC_TILE], ex[KC_TILE], ra[KC_TILE], ac[KC_TILE], jm[KC_TILE];
        int b[KC_TILE];
#pragma omp simd
        for (int i = 0; i < m; ++i) dt[i] = t[c + i] - t[c + i - 1], b[i] = 0;
        for (int j = 0; j < n; ++j) {
            const double lo = q_min[j], hi = q_max[j], A = qdd_max[j], V = qd_max[j];
            const double *qj = q + c * n + j, *vj = qd + c * n + j, *aj = qdd + c * n + j;
#pragma omp simd
            for (int i = 0; i < m; ++i) {
                const double qk = qj[i * n], qp = qj[i * n - n];
                const double vk = vj[i * n], vp = vj[i * n - n];
                const double h = dt[i];
                const double e = np_max(lo - qk, qk - hi);
                const double r = fabs(vk) / V;
                const double a = np_max(fabs(aj[i * n]), fabs(vk - vp) / h) / A;
                const double gap = fabs((qk - qp) - h * (vk + vp) / 2);
                const double slack = np_min(A * (h * h) / 4, 2 * V * h);
                const double tol = jump_tol + ((isfinite(A) && isfinite(slack)) ?
                                               1.02 * slack : 0.0);
                ex[i] = j == 0 ? e : np_max(ex[i], e);
                ra[i] = j == 0 ? r : np_max(ra[i], r);
                ac[i] = j == 0 ? a : np_max(ac[i], a);
                jm[i] = j == 0 ? gap : np_max(jm[i], gap);
                b[i] |= gap > tol;
            }
        }
#pragma omp simd
        for (int i = 0; i < m; ++i) {
            excess[c + i] = ex[i], ratio[c + i] = ra[i], acc[c + i] = ac[i];
            jump[c + i] = jm[i], bad[c + i] = (uint8_t)b[i];
        }
    }
    return 0;
}

/* A running argmin / argmax with numpy's rules: the first of equal values, the first NaN
 * once there is one. */
typedef struct { double v; int64_t k; int32_t j; int set, nan; } Ext;

static inline void ext_min(Ext *e, double v, int64_t k, int32_t j)
{
    if (e->nan) return;
    if (!e->set || !(v >= e->v)) {
        e->v = v, e->k = k, e->j = j, e->set = 1;
        if (isnan(v)) e->nan = 1;
    }
}

static inline void ext_max(Ext *e, double v, int64_t k, int32_t j)
{
    if (e->nan) return;
    if (!e->set || !(v <= e->v)) {
        e->v = v, e->k = k, e->j = j, e->set = 1;
        if (isnan(v)) e->nan = 1;
    }
}

#define SUMMARY_MAX_CODES 64

/* The report's reductions of one robot per phase code c (0 <= c < n_codes), over the
 * samples k with phase[k] == c (int8), in their order (coopsim.planning.report.
 * phase_summary, its numpy twin):
 *   count[c]                  samples (int64)
 *   margin: the smallest min(q - q_min, q_max - q) and its sample and joint
 *   speed: the largest |qd| / qd_max (use_ratio) or |qd| (not), its sample and joint
 *   manip: the smallest manipulability w and its sample
 *   the largest pos_err, rot_err (argmax: the value at the first NaN) and
 *   twist residual (numpy's max: NaN if any is NaN), the OR of the status bits (uint16)
 * Outputs per code: vals (n_codes, 6): the smallest margin, the largest speed (ratio or
 * |qd|), the smallest w, the largest pos_err, rot_err and twist residual; idx (n_codes,
 * 5) int64: margin sample, margin joint,
 * speed sample, speed joint, w sample (global sample numbers); bits (n_codes,) int64.
 * Returns 0, or -3 for a phase code outside [0, n_codes) (the caller runs the twin). */
int coopsim_phase_summary(int64_t N, int32_t n, int32_t n_codes, const int8_t *phase,
                          const double *q, const double *qd, const double *q_min,
                          const double *q_max, const double *qd_max, int32_t use_ratio,
                          const double *w, const double *pos_err, const double *rot_err,
                          const double *tw, const uint16_t *status, int64_t *count,
                          double *vals, int64_t *idx, int64_t *bits)
{
    if (n_codes < 1 || n_codes > SUMMARY_MAX_CODES) return -2;
    Ext mg[SUMMARY_MAX_CODES], sp[SUMMARY_MAX_CODES], wm[SUMMARY_MAX_CODES];
    Ext pe[SUMMARY_MAX_CODES], re[SUMMARY_MAX_CODES];
    double twm[SUMMARY_MAX_CODES];
    for (int c = 0; c < n_codes; ++c) {
        mg[c].set = sp[c].set = wm[c].set = pe[c].set = re[c].set = 0;
        mg[c].nan = sp[c].nan = wm[c].nan = pe[c].nan = re[c].nan = 0;
        count[c] = 0, bits[c] = 0, twm[c] = 0.0;
    }
    for (int64_t k = 0; k < N; ++k)
        if (phase[k] < 0 || phase[k] >= n_codes) return -3;
    for (int64_t k = 0; k < N; ++k) {
        const int c = phase[k];
        const double *qk = q + k * n, *vk = qd + k * n;
        for (int32_t j = 0; j < n; ++j) {
            ext_min(&mg[c], np_min(qk[j] - q_min[j], q_max[j] - qk[j]), k, j);
            const double s = fabs(vk[j]);
            ext_max(&sp[c], use_ratio ? s / qd_max[j] : s, k, j);
        }
        ext_min(&wm[c], w[k], k, 0);
        ext_max(&pe[c], pos_err[k], k, 0);
        ext_max(&re[c], rot_err[k], k, 0);
        twm[c] = count[c] ? np_max(twm[c], tw[k]) : tw[k];
        bits[c] |= status[k];
        count[c] += 1;
    }
    for (int c = 0; c < n_codes; ++c) {
        double *v = vals + 6 * c;
        int64_t *x = idx + 5 * c;
        if (!count[c]) continue;
        v[0] = mg[c].v, v[1] = sp[c].v, v[2] = wm[c].v, v[3] = pe[c].v, v[4] = re[c].v;
        v[5] = twm[c];
        x[0] = mg[c].k, x[1] = mg[c].j, x[2] = sp[c].k, x[3] = sp[c].j, x[4] = wm[c].k;
    }
    return 0;
}

/* the residuals of one sample (see coopsim_constraint_max) into *p, *r */
static inline __attribute__((always_inline)) void
constraint_sample(const double *RB, const double *RC, const double *pB, const double *pC,
                  const double *X, const double *Y, double *p, double *r)
{
    double u[3], pe[3], M[9], Re[9];
    for (int i = 0; i < 3; ++i)   /* R(X) p(C) + p(X) - p(B) */
        u[i] = (X[4 * i] * pC[0] + X[4 * i + 1] * pC[1] + X[4 * i + 2] * pC[2])
               + X[4 * i + 3] - pB[i];
    for (int i = 0; i < 3; ++i)   /* R(B)^T u */
        pe[i] = RB[i] * u[0] + RB[4 + i] * u[1] + RB[8 + i] * u[2];
    for (int i = 0; i < 3; ++i)   /* R(B)^T R(X) */
        for (int j = 0; j < 3; ++j)
            M[3 * i + j] = RB[i] * X[j] + RB[4 + i] * X[4 + j] + RB[8 + i] * X[8 + j];
    for (int i = 0; i < 3; ++i)   /* ... R(C) */
        for (int j = 0; j < 3; ++j)
            Re[3 * i + j] = M[3 * i] * RC[j] + M[3 * i + 1] * RC[4 + j]
                            + M[3 * i + 2] * RC[8 + j];
    const double dx = pe[0] - Y[3], dy = pe[1] - Y[7], dz = pe[2] - Y[11];
    *p = sqrt(dx * dx + dy * dy + dz * dz);
    *r = angle_between(Y, 4, Re, 3);
}

#define CM_BLOCK 256

/* The largest residuals of conditions (2) and (3) over the samples where grasped[k]
 * (uint8): position |p(Y) - R(B)^T (R(X) p(C) + p(X) - p(B))| and the angle between R(Y)
 * and R(B)^T R(X) R(C), with X = X_RP (N, 4, 4) the object, Y = X_BT (N, 4, 4) the tool,
 * B = X_RB and C = X_PT (4, 4). out[0], out[1]: the maxima (NaN if one is NaN; 0 where
 * no sample is grasped), out[2]: the grasped samples.
 * A block's residuals are computed side by side in vector lanes (libmvec's atan2, as in
 * coopsim_pose_errors), then the held samples' folded in order. */
COOPSIM_KERNEL
int coopsim_constraint_max(int64_t N, const double *X_RB, const double *X_PT,
                           const double *X_RP, const double *X_BT, const uint8_t *grasped,
                           double *out)
{
    double pmax = 0.0, rmax = 0.0;
    int64_t m = 0;
    const double *RB = X_RB, *RC = X_PT;
    const double pB[3] = {X_RB[3], X_RB[7], X_RB[11]};
    const double pC[3] = {X_PT[3], X_PT[7], X_PT[11]};
    double P[CM_BLOCK], R[CM_BLOCK];
    for (int64_t k0 = 0; k0 < N; k0 += CM_BLOCK) {
        const int b = (int)(N - k0 < CM_BLOCK ? N - k0 : CM_BLOCK);
        int held = 0;
        for (int k = 0; k < b; ++k) held |= grasped[k0 + k];
        if (!held) continue;
#pragma omp simd
        for (int k = 0; k < b; ++k)
            constraint_sample(RB, RC, pB, pC, X_RP + 16 * (k0 + k), X_BT + 16 * (k0 + k),
                              &P[k], &R[k]);
        for (int k = 0; k < b; ++k) {
            if (!grasped[k0 + k]) continue;
            pmax = m ? np_max(pmax, P[k]) : P[k];
            rmax = m ? np_max(rmax, R[k]) : R[k];
            ++m;
        }
    }
    out[0] = pmax, out[1] = rmax, out[2] = (double)m;
    return 0;
}
