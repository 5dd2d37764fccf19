/* Resolved joint rates along a tool path, per sample, from the geometric Jacobian and the
 * joint frames that the FK + Jacobian kernel (fk.c) has just computed for a block.
 *
 * The compiled twin of coopsim.robots.rates (`resolved_rates`, `twist_manipulability`):
 *   w      Yoshikawa's manipulability sqrt(det(J J^T)) (n >= 6) or sqrt(det(J^T J)) (n < 6)
 *   lam2   damp2 where the sample is out of reach or w < w_min, else 0
 *   qd     the (damped) least-squares joint rates for the asked twist V:
 *            n == 6, lam2 == 0: J qd = V;  n <= 6: (J^T J + lam2 I) qd = J^T V;
 *            n > 6: qd = J^T y, (J J^T + lam2 I) y = V (the least-norm rates)
 *   resid  |J qd - V|, the part of V the arm cannot follow
 *   bias   dJ/dt qd of the tool point (coopsim.robots.kinematics.jacobian_dot_qd)
 *   qdd    the same solve (the same factors) for A - bias
 * A sample whose system is exactly singular (a zero pivot) is flagged in `singular` and its
 * rates left for the caller (the numpy twin's pseudo-inverse).
 *
 * The systems are small (n <= 6, or 6 x 6), one per sample: Gaussian elimination with
 * partial pivoting in scalar code (the same algorithm as LAPACK's getrf, which numpy's solve
 * and det call; values agree to rounding, about 1e-15 relative, not bit for bit).
 */
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include "simd_math.h"

#define RT_MAX 32          /* joints (fk.c's FK_MAX_JOINTS) */

enum { RT_OK = 0, RT_EBADN = -2 };

/* LU with partial pivoting of the m x m matrix a (row-major, in place); piv the row
 * swaps; returns the determinant (0.0 when a pivot is exactly zero, *zero set). */
static double lu(double *a, int m, int *piv, int *zero)
{
    double det = 1.0;
    *zero = 0;
    for (int c = 0; c < m; ++c) {
        int p = c;
        double big = fabs(a[c * m + c]);
        for (int r = c + 1; r < m; ++r)
            if (fabs(a[r * m + c]) > big) big = fabs(a[r * m + c]), p = r;
        piv[c] = p;
        if (p != c) {
            for (int k = 0; k < m; ++k) {
                const double t = a[c * m + k];
                a[c * m + k] = a[p * m + k];
                a[p * m + k] = t;
            }
            det = -det;
        }
        const double d = a[c * m + c];
        det *= d;
        if (d == 0.0) {
            *zero = 1;
            continue;
        }
        for (int r = c + 1; r < m; ++r) {
            const double f = a[r * m + c] / d;
            a[r * m + c] = f;
            for (int k = c + 1; k < m; ++k) a[r * m + k] -= f * a[c * m + k];
        }
    }
    return *zero ? 0.0 : det;
}

/* x <- a^-1 b with the factors of lu() (b and x may be the same array) */
static void lu_solve(const double *a, int m, const int *piv, const double *b, double *x)
{
    if (x != b) memcpy(x, b, (size_t)m * sizeof(double));
    for (int c = 0; c < m; ++c)         /* P b: the row swaps in their order */
        if (piv[c] != c) {
            const double t = x[c];
            x[c] = x[piv[c]];
            x[piv[c]] = t;
        }
    for (int c = 0; c < m; ++c)         /* L y = P b */
        for (int r = c + 1; r < m; ++r) x[r] -= a[r * m + c] * x[c];
    for (int r = m - 1; r >= 0; --r) {
        double s = x[r];
        for (int k = r + 1; k < m; ++k) s -= a[r * m + k] * x[k];
        x[r] = s / a[r * m + r];
    }
}

/* M = J J^T (6 x 6) or J^T J (n x n) of one sample's J (6 x n, row-major); returns its size */
static int gram(const double *J, int n, int rows_side, double *M)
{
    if (rows_side) {            /* J J^T */
        for (int r = 0; r < 6; ++r)
            for (int c = r; c < 6; ++c) {
                double s = 0.0;
                for (int i = 0; i < n; ++i) s += J[r * n + i] * J[c * n + i];
                M[r * 6 + c] = M[c * 6 + r] = s;
            }
        return 6;
    }
    for (int r = 0; r < n; ++r)
        for (int c = r; c < n; ++c) {
            double s = 0.0;
            for (int e = 0; e < 6; ++e) s += J[e * n + r] * J[e * n + c];
            M[r * n + c] = M[c * n + r] = s;
        }
    return n;
}

static double manip_one(const double *J, int n, double *M, int *piv)
{
    const int m = gram(J, n, n >= 6, M);
    int zero;
    const double det = lu(M, m, piv, &zero);
    return sqrt(det > 0.0 ? det : 0.0);
}

/* Twists V = J qd (N, 6) and manipulability w (N,) of joint motions (J (N, 6, n)). */
COOPSIM_KERNEL int coopsim_twist_manip(int64_t N, int32_t n, const double *J,
                                       const double *qd, double *V, double *w)
{
    if (n < 1 || n > RT_MAX) return RT_EBADN;
    double M[RT_MAX * RT_MAX];
    int piv[RT_MAX];
    for (int64_t k = 0; k < N; ++k) {
        const double *Jk = J + k * 6 * n, *q = qd + k * n;
        for (int r = 0; r < 6; ++r) {
            double s = 0.0;
            for (int i = 0; i < n; ++i) s += Jk[r * n + i] * q[i];
            V[k * 6 + r] = s;
        }
        w[k] = manip_one(Jk, n, M, piv);
    }
    return RT_OK;
}

static inline void cross(const double *a, const double *b, double *o)
{
    o[0] = a[1] * b[2] - a[2] * b[1];
    o[1] = a[2] * b[0] - a[0] * b[2];
    o[2] = a[0] * b[1] - a[1] * b[0];
}

/* dJ/dt qd (6) of one sample: frames F ((n+1) 4 x 4), tool offset t, joint rates qd */
static void bias_one(const double *F, int n, const double *t, const double *rev,
                     int modified, const double *qd, double *out)
{
    double z[RT_MAX][3], o[RT_MAX][3], p[3], pdot[3] = {0.0, 0.0, 0.0};
    for (int k = 0; k < n; ++k) {
        const double *f = F + (ptrdiff_t)(modified ? k + 1 : k) * 16;
        for (int r = 0; r < 3; ++r) z[k][r] = f[r * 4 + 2], o[k][r] = f[r * 4 + 3];
    }
    const double *fn = F + (ptrdiff_t)n * 16;
    for (int r = 0; r < 3; ++r)
        p[r] = fn[r * 4] * t[0] + fn[r * 4 + 1] * t[1] + fn[r * 4 + 2] * t[2] + fn[r * 4 + 3];
    for (int k = 0; k < n; ++k) {       /* tool point velocity */
        double jv[3];
        if (rev[k] != 0.0) {
            const double d[3] = {p[0] - o[k][0], p[1] - o[k][1], p[2] - o[k][2]};
            cross(z[k], d, jv);
        } else {
            jv[0] = z[k][0], jv[1] = z[k][1], jv[2] = z[k][2];
        }
        for (int r = 0; r < 3; ++r) pdot[r] += jv[r] * qd[k];
    }
    double w[3] = {0.0, 0.0, 0.0}, ov[3] = {0.0, 0.0, 0.0}, ow[3] = {0.0, 0.0, 0.0};
    for (int k = 0; k < n; ++k) {
        double zdot[3], odot[3] = {0.0, 0.0, 0.0};
        cross(w, z[k], zdot);
        for (int j = 0; j < k; ++j) {   /* velocity of axis k's origin */
            if (rev[j] != 0.0) {
                const double d[3] = {o[k][0] - o[j][0], o[k][1] - o[j][1], o[k][2] - o[j][2]};
                double c[3];
                cross(z[j], d, c);
                for (int r = 0; r < 3; ++r) odot[r] += c[r] * qd[j];
            } else {
                for (int r = 0; r < 3; ++r) odot[r] += z[j][r] * qd[j];
            }
        }
        if (rev[k] != 0.0) {
            const double d[3] = {p[0] - o[k][0], p[1] - o[k][1], p[2] - o[k][2]};
            const double e[3] = {pdot[0] - odot[0], pdot[1] - odot[1], pdot[2] - odot[2]};
            double c1[3], c2[3];
            cross(zdot, d, c1);
            cross(z[k], e, c2);
            for (int r = 0; r < 3; ++r) {
                ov[r] += (c1[r] + c2[r]) * qd[k];
                ow[r] += zdot[r] * qd[k];
                w[r] += z[k][r] * qd[k];
            }
        } else {
            for (int r = 0; r < 3; ++r) ov[r] += zdot[r] * qd[k];
        }
    }
    for (int r = 0; r < 3; ++r) out[r] = ov[r], out[3 + r] = ow[r];
}

/* The system of one sample: its factors in S, and how to turn a twist into rates. */
typedef struct {
    double S[RT_MAX * RT_MAX];
    int piv[RT_MAX];
    int m;          /* size of S */
    int form;       /* 0: J x = b; 1: (J^T J + l I) x = J^T b; 2: x = J^T (J J^T + l I)^-1 b */
} sys_t;

static int sys_factor(sys_t *s, const double *J, int n, double lam2)
{
    int zero;
    if (n == 6 && lam2 == 0.0) {
        s->form = 0, s->m = 6;
        memcpy(s->S, J, 36 * sizeof(double));
    } else {
        s->form = n > 6 ? 2 : 1;
        s->m = gram(J, n, n > 6, s->S);
        for (int i = 0; i < s->m; ++i) s->S[i * s->m + i] += lam2;
    }
    lu(s->S, s->m, s->piv, &zero);
    return zero;
}

static void sys_solve(const sys_t *s, const double *J, int n, const double *b, double *x)
{
    double y[RT_MAX];
    if (s->form == 0) {
        lu_solve(s->S, 6, s->piv, b, x);
    } else if (s->form == 1) {
        for (int i = 0; i < n; ++i) {
            double v = 0.0;
            for (int e = 0; e < 6; ++e) v += J[e * n + i] * b[e];
            y[i] = v;
        }
        lu_solve(s->S, n, s->piv, y, x);
    } else {
        lu_solve(s->S, 6, s->piv, b, y);
        for (int i = 0; i < n; ++i) {
            double v = 0.0;
            for (int e = 0; e < 6; ++e) v += J[e * n + i] * y[e];
            x[i] = v;
        }
    }
}

/* Per sample k < N (see the file's comment): J (N, 6, n), F (N, n+1, 4, 4), t (3,) the tool
 * point in frame n, rev (n,), V and A (N, 6) (A may be NULL: no bias, no qdd), unreach (N,)
 * 0 / 1; out w, resid (N,), qd, qdd (N, n), singular (N,) 0 / 1. */
COOPSIM_KERNEL int coopsim_resolved_rates(int64_t N, int32_t n, const double *J,
                                          const double *F, const double *t,
                                          const double *rev, int32_t modified,
                                          const double *V, const double *A,
                                          const uint8_t *unreach, double w_min, double damp2,
                                          double *w, double *qd, double *resid, double *qdd,
                                          uint8_t *singular)
{
    if (n < 1 || n > RT_MAX) return RT_EBADN;
    sys_t s;
    double M[RT_MAX * RT_MAX];
    int piv[RT_MAX];
    for (int64_t k = 0; k < N; ++k) {
        const double *Jk = J + k * 6 * n, *Vk = V + k * 6;
        double *x = qd + k * n;
        const double wk = manip_one(Jk, n, M, piv);
        w[k] = wk;
        const double lam2 = (unreach[k] || wk < w_min) ? damp2 : 0.0;
        if (sys_factor(&s, Jk, n, lam2)) {
            singular[k] = 1;
            continue;
        }
        singular[k] = 0;
        sys_solve(&s, Jk, n, Vk, x);
        double r2 = 0.0;
        for (int r = 0; r < 6; ++r) {
            double v = 0.0;
            for (int i = 0; i < n; ++i) v += Jk[r * n + i] * x[i];
            r2 += (v - Vk[r]) * (v - Vk[r]);
        }
        resid[k] = sqrt(r2);
        if (!A) continue;
        double b[6];
        bias_one(F + k * (ptrdiff_t)(n + 1) * 16, n, t, rev, modified, x, b);
        for (int r = 0; r < 6; ++r) b[r] = A[k * 6 + r] - b[r];
        sys_solve(&s, Jk, n, b, qdd + k * n);
    }
    return RT_OK;
}
