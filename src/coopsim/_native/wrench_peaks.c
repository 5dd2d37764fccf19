/* The peaks of a block of wrenches, for the dynamics report (coopsim.dynamics.evaluate).
 *
 * The compiled twin of numpy's np.linalg.norm(w[..., :3], axis=-1).max() and of the same
 * for w[..., 3:]: per row the squared norm (w0 * w0 + w1 * w1) + w2 * w2 (numpy's order:
 * the squares, then their sum from the first), kept as the running largest, so that
 * sqrt of it (sqrt rounds correctly and never decreases) is numpy's peak bit for bit.
 * A NaN is kept once seen, as numpy's max keeps it.
 *
 * Inputs: B rows of m wrenches w (B, m, 6) float64, C order.
 * In/out: sq (m, 2) the running largest squared norm of each wrench's force (w[:3]) and
 *         moment (w[3:]) over the rows seen so far (start with 0).
 */
#include <stdint.h>

int coopsim_wrench_peaks(int64_t B, int32_t m, const double *w, double *sq)
{
    if (B < 0 || m < 0) return -2;
    for (int32_t i = 0; i < m; ++i) {
        double f = sq[2 * i], n = sq[2 * i + 1];
        for (int64_t k = 0; k < B; ++k) {
            const double *x = w + 6 * ((int64_t)m * k + i);
            const double a = (x[0] * x[0] + x[1] * x[1]) + x[2] * x[2];
            const double b = (x[3] * x[3] + x[4] * x[4]) + x[5] * x[5];
            if (!(a <= f)) f = a != a || f == f ? a : f;   /* NaN sticks */
            if (!(b <= n)) n = b != b || n == n ? b : n;
        }
        sq[2 * i] = f, sq[2 * i + 1] = n;
    }
    return 0;
}
