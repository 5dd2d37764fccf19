/* Tool twists and manipulability of joint motions, per sample (the joint moves of a plan:
 * V = J qd and Yoshikawa's sqrt(det(J J^T)) (n >= 6) or sqrt(det(J^T J)) (n < 6)).
 *
 * The compiled twin of coopsim.robots.rates.twist_manipulability (numpy: einsum and
 * coopsim.robots.kinematics.manipulability, whose determinant is LAPACK's LU with
 * pivoting; here the symmetric Gram matrix is eliminated without pivoting: the values
 * agree to rounding, not bit for bit). The joint rates along tool paths are fk.c's
 * coopsim_fk_rates, fused with the chain walk.
 */
#include <stddef.h>
#include <stdint.h>

#include "simd_math.h"

#define RT_MAX 32          /* joints (fk.c's FK_MAX_JOINTS) */
#define INLINE static inline __attribute__((always_inline))

enum { RT_OK = 0, RT_EBADN = -2 };

/* det of the symmetric positive semi-definite m x m matrix a (row-major, destroyed) by
 * elimination without pivoting (stable for such matrices) */
INLINE double det_spd(double *a, const int m)
{
    double det = 1.0;
    for (int c = 0; c < m; ++c) {
        const double d = a[c * m + c];
        det *= d;
        if (d == 0.0) return 0.0;
        for (int r = c + 1; r < m; ++r) {
            const double f = a[r * m + c] / d;
            for (int k = c + 1; k < m; ++k) a[r * m + k] -= f * a[c * m + k];
        }
    }
    return det;
}

/* M = J J^T (6 x 6) or J^T J (n x n) of one sample's J (6 x n, row-major); returns its size */
INLINE int gram(const double *J, int n, int rows_side, double *M)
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

INLINE double manip_one(const double *J, const int n, double *M)
{
    const int m = gram(J, n, n >= 6, M);
    const double det = det_spd(M, m);
    return sqrt(det > 0.0 ? det : 0.0);
}

/* the loop of coopsim_twist_manip for n joints (n a constant where it is inlined) */
INLINE void twist_loop(int64_t N, const int n, const double *J, const double *qd, double *V,
                       double *w)
{
    double M[RT_MAX * RT_MAX];
    for (int64_t k = 0; k < N; ++k) {
        const double *Jk = J + k * 6 * n, *q = qd + k * n;
        for (int r = 0; r < 6; ++r) {
            double s = 0.0;
            for (int i = 0; i < n; ++i) s += Jk[r * n + i] * q[i];
            V[k * 6 + r] = s;
        }
        w[k] = manip_one(Jk, n, M);
    }
}

/* Twists V = J qd (N, 6) and manipulability w (N,) of joint motions (J (N, 6, n)). */
COOPSIM_KERNEL int coopsim_twist_manip(int64_t N, int32_t n, const double *J,
                                       const double *qd, double *V, double *w)
{
    if (n < 1 || n > RT_MAX) return RT_EBADN;
    /* the common arm sizes with n known to the compiler (its loops unrolled) */
    switch (n) {
    case 5: twist_loop(N, 5, J, qd, V, w); break;
    case 6: twist_loop(N, 6, J, qd, V, w); break;
    case 7: twist_loop(N, 7, J, qd, V, w); break;
    default: twist_loop(N, n, J, qd, V, w); break;
    }
    return RT_OK;
}
