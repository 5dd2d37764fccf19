/* Object paths through via points and joint moves, evaluated in one pass over the samples.
 *
 * coopsim_path_eval is the compiled twin of coopsim.trajectory.path
 * (`CartesianPath._evaluate_block`), coopsim_joint_move that of
 * coopsim.trajectory.joint (`JointMove.evaluate`). The path kernel does per
 * sample the segment lookup (np.searchsorted on the segment starts), the two overlapping
 * segments' time laws, equation (8), the parameter vector, equation (7), and the pose,
 * twist and acceleration for both rotation options (Euler angles: `euler_kinematics`;
 * equivalent axis: `rotation_chain_kinematics` with Rodrigues' formula), written straight
 * into the row-major outputs.
 *
 * The same operations in the same order as the numpy code, so that both give the same
 * bits (the tests compare them; the build has no implicit fused multiply-adds):
 * - the time law is `s_profile_kernel` (trajectory/timelaw.py): the same divisions
 *   guarded by the same comparisons, np.clip as numpy's (a max, then a min, each one
 *   comparison), right-continuous phases, S = 1 from Tf on, a Tf = 0 timing a step;
 * - cos and sin are libm's scalar ones, as numpy's (not libmvec's vector variants,
 *   which differ from them in the last bit for most angles);
 * - numpy's 3-term sums are reproduced as numpy forms them with the wheels' baseline
 *   SIMD: einsum over 3 terms (`"nij,nj->ni"`, `"...i,...i->..."`) adds the first and
 *   the third product, then the second; a 3 x 3 matmul goes to BLAS, which (OpenBLAS on
 *   x86-64 with FMA) fuses the products in index order, `fma(a2, b2, fma(a1, b1,
 *   a0 b0))`. On a platform whose BLAS or numpy forms them otherwise the rotations and
 *   angular rates agree to rounding (about 1e-16) instead of bit for bit; positions,
 *   their rates, the parameter vector and the segment index are exact everywhere.
 */
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include "simd_math.h"

#define INLINE static inline __attribute__((always_inline))

/* The kernels' clones: as COOPSIM_KERNEL (simd_math.h), but the AVX2 one replaced by one
 * for FMA (and AVX), so that the explicit fma() below is one instruction on every CPU
 * that has it, not a libm call (the loops here do not vectorise: AVX2 adds nothing). */
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define PATH_KERNEL __attribute__((target_clones("avx512f", "fma", "default")))
#else
#define PATH_KERNEL COOPSIM_KERNEL
#endif

/* Columns of one segment's row of the table (trajectory.path._Segments, padded: row 0 is
 * the null segment before the first). */
enum {
    PC_START = 0, PC_T1 = 1, PC_T2 = 2, PC_TF = 3,
    PC_XB = 4,      /* x_base, 6 values: the parameter vector at the segment's start */
    PC_DX = 10,     /* dx, 6: the segment's displacement */
    PC_RB = 16,     /* R_base, 9 (row-major): the rotation at the segment's start */
    PC_R = 25,      /* r, 3: the equivalent-axis rotation vector of the segment */
    PATH_COLS = 28
};

enum { PATH_EULER = 0, PATH_AXIS = 1 };
enum { PATH_OK = 0, PATH_EBADN = -2, PATH_EBADARG = -3 };

/* One segment's time law, equation (8): its switching times and the constants of
 * s_profile_kernel (the same divisions, guarded by the same comparisons) */
typedef struct {
    double start, T1, T2, Tf, K, accel, decel;
} law_t;

INLINE void law_init(law_t *L, const double *row)
{
    const double T1 = row[PC_T1], T2 = row[PC_T2], Tf = row[PC_TF];
    const double denom = Tf + T2 - T1;
    const double K = denom > 0.0 ? 2.0 / denom : 0.0;
    const double Td = Tf - T2;
    L->start = row[PC_START], L->T1 = T1, L->T2 = T2, L->Tf = Tf, L->K = K;
    L->accel = T1 > 0.0 ? K / T1 : 0.0;
    L->decel = Td > 0.0 ? K / Td : 0.0;
}

/* s_profile_kernel at time t (s from the segment's start): S, Sd, Sdd */
INLINE void s_profile(const law_t *L, double t, double *S, double *Sd, double *Sdd)
{
    const double T1 = L->T1, T2 = L->T2, Tf = L->Tf, K = L->K;
    const double accel = L->accel, decel = L->decel;
    /* np.clip(t, lo, hi) is min(max(t, lo), hi), each by one comparison */
    double m;
    m = t > 0.0 ? t : 0.0;
    const double tau1 = m < T1 ? m : T1;
    m = t > T1 ? t : T1;
    const double tau2 = (m < T2 ? m : T2) - T1;
    m = t > T2 ? t : T2;
    const double tau3 = (m < Tf ? m : Tf) - T2;
    double s = 0.5 * accel * (tau1 * tau1) + K * (tau2 + tau3) - 0.5 * decel * (tau3 * tau3);
    /* right-continuous phases: a switching instant belongs to the phase it starts */
    const int in_accel = t < T1;
    const int outside = t < 0.0 || t >= Tf;
    double sd = in_accel ? accel * tau1 : K - decel * tau3;
    double sdd = in_accel ? accel : (t < T2 ? 0.0 : -decel);
    if (t >= Tf) s = 1.0;
    if (outside) sd = 0.0, sdd = 0.0;
    *S = s, *Sd = sd, *Sdd = sdd;
}

/* cos and sin of x, libm's, in one call where the compiler has one (GCC fuses a cos and
 * a sin of the same angle into sincos itself when it sees both: the same values) */
INLINE void cos_sin(double x, double *c, double *s)
{
#if defined(__GNUC__) && !defined(__clang__)
    __builtin_sincos(x, s, c);
#else
    *c = cos(x), *s = sin(x);
#endif
}

/* the same bits (a value computed again from the same bits gives the same bits: what the
 * kernel reuses from the sample before is exactly what it would compute again) */
INLINE int same_bits(const double *a, const double *b, int n)
{
    return memcmp(a, b, (size_t)n * sizeof(double)) == 0;
}

/* np.searchsorted(start[1:], t, side="right") clipped to [1, m]: the latest segment
 * started at or before t (padded index; before the start, the first). The starts are
 * non-decreasing. */
INLINE int64_t latest_segment(const double *tab, int64_t m, double t)
{
    int64_t lo = 0, hi = m;
    while (lo < hi) {
        const int64_t mid = lo + ((hi - lo) >> 1);
        if (tab[(mid + 1) * PATH_COLS + PC_START] <= t)
            lo = mid + 1;
        else
            hi = mid;
    }
    return lo < 1 ? 1 : lo;
}

/* np.cross(u, v) */
INLINE void cross3(const double *u, const double *v, double *o)
{
    const double c0 = u[1] * v[2] - u[2] * v[1];
    const double c1 = u[2] * v[0] - u[0] * v[2];
    const double c2 = u[0] * v[1] - u[1] * v[0];
    o[0] = c0, o[1] = c1, o[2] = c2;
}

/* o = M v, M 3 x 3 row-major: einsum's order (the first and third products, then the
 * second) */
INLINE void mul3(const double *M, const double *v, double *o)
{
    for (int r = 0; r < 3; ++r)
        o[r] = M[r * 3] * v[0] + M[r * 3 + 2] * v[2] + M[r * 3 + 1] * v[1];
}

/* o = a b, 3 x 3 row-major: BLAS's order, fused */
INLINE void mul33(const double *a, const double *b, double *o)
{
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            o[r * 3 + c] = fma(a[r * 3 + 2], b[6 + c],
                               fma(a[r * 3 + 1], b[3 + c], a[r * 3] * b[c]));
}

/* P <- P Rot(axis i; cos c, sin s) (cartesian._elementary): mul33 with the elementary
 * rotation's zeros left out (a fused product with 0 adds exactly nothing): column i is
 * kept, columns j = i + 1 and k = i + 2 (mod 3) turn; in each the product of the lower
 * index is rounded, the other fused onto it */
INLINE void right_elementary(double *P, int i, double c, double s)
{
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    if (j < k) {
        for (int r = 0; r < 3; ++r) {
            const double pj = P[r * 3 + j], pk = P[r * 3 + k];
            P[r * 3 + j] = fma(pk, s, pj * c);
            P[r * 3 + k] = fma(pk, c, pj * -s);
        }
    } else {
        for (int r = 0; r < 3; ++r) {
            const double pj = P[r * 3 + j], pk = P[r * 3 + k];
            P[r * 3 + j] = fma(pj, c, pk * s);
            P[r * 3 + k] = fma(pj, -s, pk * c);
        }
    }
}

/* Rodrigues (spatial._rotations._matrix_from_rotvec) of the rotation vector r: the
 * Taylor series of both factors at angles up to 1e-3 rad */
INLINE void rodrigues(const double *r, double *R)
{
    const double x = r[0], y = r[1], z = r[2];
    const double t2 = x * x + z * z + y * y;      /* einsum's order */
    const double t = sqrt(t2);
    double a, b;
    if (t <= 1e-3) {
        a = 1.0 - t2 / 6.0 + t2 * t2 / 120.0;
        b = 0.5 - t2 / 24.0 + t2 * t2 / 720.0;
    } else {
        a = sin(t) / t;
        b = (1.0 - cos(t)) / t2;
    }
    R[0] = 1.0 + b * (x * x - t2);
    R[4] = 1.0 + b * (y * y - t2);
    R[8] = 1.0 + b * (z * z - t2);
    R[1] = b * x * y - a * z;
    R[3] = b * x * y + a * z;
    R[2] = b * x * z + a * y;
    R[6] = b * x * z - a * y;
    R[5] = b * y * z - a * x;
    R[7] = b * y * z + a * x;
}

/* The rotation part of a pose: R into the row-major 4 x 4 X (its origin column is
 * written by the caller), the bottom row 0 0 0 1 */
INLINE void put_rotation(double *X, const double *R)
{
    for (int r = 0; r < 3; ++r)
        X[r * 4] = R[r * 3], X[r * 4 + 1] = R[r * 3 + 1], X[r * 4 + 2] = R[r * 3 + 2];
    X[12] = 0.0, X[13] = 0.0, X[14] = 0.0, X[15] = 1.0;
}

/* cartesian.euler_kinematics' rotation part for one sample: R, omega = E th', alpha =
 * E th'' + E' th' from the angles' cos co and sin si, rates thd, accelerations thdd;
 * order: the angles' indices in chain order (outermost first), axis: each angle's
 * coordinate axis */
INLINE void euler_sample(const double *co, const double *si, const double *thd,
                         const double *thdd, const int *order, const int *axis, double *R,
                         double *om, double *al)
{
    /* euler_chain: the partial products R and the rate map E (column j: angle j's axis
     * in the reference frame) */
    double E[9];
    const int j0 = order[0], a0 = axis[j0];
    for (int r = 0; r < 3; ++r) E[r * 3 + j0] = r == a0 ? 1.0 : 0.0;
    for (int e = 0; e < 9; ++e) R[e] = 0.0;
    {
        const int jj = (a0 + 1) % 3, kk = (a0 + 2) % 3;
        R[a0 * 3 + a0] = 1.0;
        R[jj * 3 + jj] = co[j0];
        R[kk * 3 + kk] = co[j0];
        R[jj * 3 + kk] = -si[j0];
        R[kk * 3 + jj] = si[j0];
    }
    for (int step = 1; step < 3; ++step) {
        const int j = order[step], a = axis[j];
        for (int r = 0; r < 3; ++r) E[r * 3 + j] = R[r * 3 + a];
        right_elementary(R, a, co[j], si[j]);
    }
    /* euler_rate_matrices_dot: E'_j = w_j x E_j, w_j the rate of the factors before j */
    double Ed[9], w[3] = {0.0, 0.0, 0.0};
    for (int step = 0; step < 3; ++step) {
        const int j = order[step];
        const double col[3] = {E[j], E[3 + j], E[6 + j]};
        double o[3];
        cross3(w, col, o);
        for (int r = 0; r < 3; ++r) Ed[r * 3 + j] = o[r];
        for (int r = 0; r < 3; ++r) w[r] = w[r] + col[r] * thd[j];
    }
    double a1[3], a2[3];
    mul3(E, thd, om);
    mul3(E, thdd, a1);
    mul3(Ed, thd, a2);
    for (int r = 0; r < 3; ++r) al[r] = a1[r] + a2[r];
}

/* The state of cartesian.rotation_chain_kinematics' loop: the partial product R, omega,
 * alpha */
typedef struct {
    double R[9], om[3], al[3];
} chain_t;

/* One factor exp(s [u]) of the chain (Rodrigues' matrix Rf of s u given) onto c */
INLINE void chain_step(chain_t *c, const double *u, double sd, double sdd, const double *Rf)
{
    double wa[3], rate[3], x[3], Rn[9];
    mul3(c->R, u, wa);
    for (int i = 0; i < 3; ++i) rate[i] = wa[i] * sd;
    cross3(c->om, rate, x);
    for (int i = 0; i < 3; ++i) {
        c->al[i] = c->al[i] + wa[i] * sdd + x[i];
        c->om[i] = c->om[i] + rate[i];
    }
    mul33(c->R, Rf, Rn);
    memcpy(c->R, Rn, sizeof Rn);
}

/* coopsim_path_eval: CartesianPath._evaluate_block for N times t.
 *   tab (m + 1, PATH_COLS): the padded segments (see the enum above), m >= 1
 *   rotation: PATH_EULER or PATH_AXIS
 *   euler (6): the angles' indices in chain order (outermost first;
 *     cartesian._chain_order), then each angle's coordinate axis (0 x, 1 y, 2 z);
 *     unused for PATH_AXIS (may be NULL)
 * Outputs: X (N, 4, 4), V (N, 6), A (N, 6), segment (N,) (the index of the latest segment
 * started, 0-based), x (N, 6) the parameter vector (PATH_EULER only; may be NULL).
 *
 * What does not change from one sample to the next is not computed again: a repeated
 * time (a clipped grid's end), an Euler angle's cos and sin, the first factor of the
 * axis chain (a segment that has ended: S = 1), the second factor's Rodrigues matrix.
 * Each reuse is keyed on the exact bits of what it was computed from. */
PATH_KERNEL int coopsim_path_eval(int64_t N, const double *t, int64_t m, const double *tab,
                                  int64_t rotation, const int64_t *euler, double *X,
                                  double *V, double *A, int64_t *segment, double *x)
{
    if (N < 0) return PATH_EBADN;
    if (m < 1 || (rotation != PATH_EULER && rotation != PATH_AXIS)) return PATH_EBADARG;
    int order[3] = {0, 1, 2}, axis[3] = {0, 1, 2};
    if (rotation == PATH_EULER) {
        if (!euler) return PATH_EBADARG;
        for (int j = 0; j < 3; ++j) {
            if (euler[j] < 0 || euler[j] > 2 || euler[3 + j] < 0 || euler[3 + j] > 2)
                return PATH_EBADARG;
            order[j] = (int)euler[j], axis[j] = (int)euler[3 + j];
        }
    }
    law_t La = {0}, Lb = {0};
    int64_t ib_law = -1;
    /* reuse: Euler angles and their cos / sin; the chain after its first factor and
     * that factor's key (segment, S, Sd, Sdd); the second factor's rotation vector and
     * matrix */
    double th_prev[3] = {0.0}, co[3] = {0.0}, si[3] = {0.0};
    int th_valid = 0;
    chain_t first = {{0.0}, {0.0}, {0.0}};
    double first_key[4] = {0.0};
    int first_valid = 0;
    double rb_prev[3] = {0.0}, Rb[9] = {0.0};
    int rb_valid = 0;
    for (int64_t g = 0; g < N; ++g) {
        double *Xg = X + g * 16, *Vg = V + g * 6, *Ag = A + g * 6;
        if (g && same_bits(t + g, t + g - 1, 1)) {
            memcpy(Xg, Xg - 16, 16 * sizeof(double));
            memcpy(Vg, Vg - 6, 6 * sizeof(double));
            memcpy(Ag, Ag - 6, 6 * sizeof(double));
            segment[g] = segment[g - 1];
            if (x && rotation == PATH_EULER) memcpy(x + g * 6, x + (g - 1) * 6, 6 * sizeof(double));
            continue;
        }
        const double tk = t[g];
        const int64_t ib = latest_segment(tab, m, tk), ia = ib - 1;
        const double *sa = tab + ia * PATH_COLS, *sb = tab + ib * PATH_COLS;
        if (ib != ib_law) {
            law_init(&La, sa);
            law_init(&Lb, sb);
            ib_law = ib;
        }
        double S[2], Sd[2], Sdd[2];
        s_profile(&La, tk - La.start, S, Sd, Sdd);
        s_profile(&Lb, tk - Lb.start, S + 1, Sd + 1, Sdd + 1);
        segment[g] = ia;
        double xs[6], xds[6], xdds[6];
        for (int i = 0; i < 6; ++i) {
            const double da = sa[PC_DX + i], db = sb[PC_DX + i];
            xs[i] = sa[PC_XB + i] + da * S[0] + db * S[1];
            xds[i] = da * Sd[0] + db * Sd[1];
            xdds[i] = da * Sdd[0] + db * Sdd[1];
        }
        for (int i = 0; i < 3; ++i) {
            Xg[i * 4 + 3] = xs[i];
            Vg[i] = xds[i];
            Ag[i] = xdds[i];
        }
        if (rotation == PATH_EULER) {
            if (x) memcpy(x + g * 6, xs, sizeof xs);
            for (int j = 0; j < 3; ++j)
                if (!th_valid || !same_bits(xs + 3 + j, th_prev + j, 1)) {
                    cos_sin(xs[3 + j], co + j, si + j);
                    th_prev[j] = xs[3 + j];
                }
            th_valid = 1;
            double R[9];
            euler_sample(co, si, xds + 3, xdds + 3, order, axis, R, Vg + 3, Ag + 3);
            put_rotation(Xg, R);
        } else {
            /* rotation_chain_kinematics with R0 = R_base[ia] and the factors
             * exp(Sa [r_a]) exp(Sb [r_b]) */
            const double key[4] = {(double)ia, S[0], Sd[0], Sdd[0]};
            if (!first_valid || !same_bits(key, first_key, 4)) {
                const double *u = sa + PC_R;
                double r[3], Rf[9];
                for (int i = 0; i < 3; ++i) r[i] = u[i] * S[0];
                rodrigues(r, Rf);
                memcpy(first.R, sa + PC_RB, sizeof first.R);
                for (int i = 0; i < 3; ++i) first.om[i] = 0.0, first.al[i] = 0.0;
                chain_step(&first, u, Sd[0], Sdd[0], Rf);
                memcpy(first_key, key, sizeof key);
                first_valid = 1;
            }
            const double *u = sb + PC_R;
            double r[3];
            for (int i = 0; i < 3; ++i) r[i] = u[i] * S[1];
            if (!rb_valid || !same_bits(r, rb_prev, 3)) {
                rodrigues(r, Rb);
                memcpy(rb_prev, r, sizeof r);
                rb_valid = 1;
            }
            chain_t c = first;
            chain_step(&c, u, Sd[1], Sdd[1], Rb);
            put_rotation(Xg, c.R);
            for (int i = 0; i < 3; ++i) Vg[3 + i] = c.om[i], Ag[3 + i] = c.al[i];
        }
    }
    return PATH_OK;
}

/* coopsim_joint_move: JointMove.evaluate (trajectory/joint.py) for N times t (s from the
 * move's start): q = q0 + S dq, qd = Sd dq, qdd = Sdd dq, (N, n) each, with S from the
 * move's timing (T1, T2, Tf), equation (8), as s_profile_kernel. */
PATH_KERNEL int coopsim_joint_move(int64_t N, const double *t, int64_t n, const double *q0,
                                   const double *dq, const double *timing, double *q,
                                   double *qd, double *qdd)
{
    if (N < 0) return PATH_EBADN;
    if (n < 0) return PATH_EBADARG;
    const double row[PC_TF + 1] = {0.0, timing[0], timing[1], timing[2]};
    law_t L;
    law_init(&L, row);
    for (int64_t g = 0; g < N; ++g) {
        double S, Sd, Sdd;
        s_profile(&L, t[g], &S, &Sd, &Sdd);
        double *qg = q + g * n, *qdg = qd + g * n, *qddg = qdd + g * n;
        for (int64_t i = 0; i < n; ++i) {
            qg[i] = q0[i] + S * dq[i];
            qdg[i] = Sd * dq[i];
            qddg[i] = Sdd * dq[i];
        }
    }
    return PATH_OK;
}
