/* Small 3-vector helpers of the dynamics kernels (load_share.c; rnea.c has the same
 * products on by-value lane vectors, lane3_t): the same products and sums, in the same
 * order, as their numpy twins in dynamics/rnea.py (cross3, _rot, _rot_t), so that the
 * compiled and numpy results agree bit for bit. */
#ifndef COOPSIM_VEC3_H
#define COOPSIM_VEC3_H

#ifndef INLINE
#define INLINE static inline __attribute__((always_inline))
#endif

/* out = u x v, the products and differences of coopsim.spatial.cross3 */
INLINE void cross(const double *u, const double *v, double *out)
{
    const double c0 = u[1] * v[2] - u[2] * v[1];
    const double c1 = u[2] * v[0] - u[0] * v[2];
    const double c2 = u[0] * v[1] - u[1] * v[0];
    out[0] = c0, out[1] = c1, out[2] = c2;
}

/* R @ v with R row-major at stride rs (4 for a pose, 3 for an inertia): rnea.py's _rot,
 * a sum of columns */
INLINE void rot(const double *R, int rs, const double *v, double *out)
{
    for (int r = 0; r < 3; ++r)
        out[r] = R[r * rs] * v[0] + R[r * rs + 1] * v[1] + R[r * rs + 2] * v[2];
}

/* R^T @ v (rnea.py's _rot_t, a sum of rows) */
INLINE void rot_t(const double *R, int rs, const double *v, double *out)
{
    for (int c = 0; c < 3; ++c)
        out[c] = R[c] * v[0] + R[rs + c] * v[1] + R[2 * rs + c] * v[2];
}

#endif
