/* The interference check's primitive pairs over a block of samples: the compiled twin of
 * coopsim.interference.blocks (the numpy kernels of coopsim.interference.distance).
 *
 * What it does, per sample of the block (see coopsim.interference.check for the rules):
 *   1. the capsules' end points from the joint frames (and the object pose, for the
 *      capsule that bounds a cylinder or mesh object): each end is one joint frame
 *      applied to a fixed local point, ((R0 l0 + R1 l1) + R2 l2) + o with R_k the frame's
 *      columns, as geometry.robot_capsules computes it; a "far" capsule (folded wrist) is
 *      the part of its parent from a fraction on;
 *   2. every column of the kinds below, in the order given (the pair table's group
 *      order), with the same bound-first culling as the numpy code: the exact distance
 *      is computed unless a lower bound of it exceeds, by more than CULL_SLACK, the
 *      smallest distance found so far at this sample for each robot of the pair, the
 *      smallest so far in the pair's category over the plan, and is not below the
 *      threshold. A skipped pair changes no output (check.py's module notes). A column
 *      so skipped sleeps, not looked at, until the block's motion has grown by a
 *      quarter of its margin (wake_at, which says why that skips nothing the rule would
 *      not).
 *      Kinds: 0 capsule - floor, 1 self capsule pair, 2 robot - robot capsule pair,
 *      3 capsule - the box object (pose per sample), 4 capsule - a static box,
 *      5 a column whose distances are given (the object against the floor, computed
 *      in numpy): it counts for every robot, as blocks.py's dense() takes it.
 *   3. the running minima: the sample's smallest distance and its lowest column, each
 *      robot's smallest, the links below the threshold, the per-category minimum over
 *      the plan (value, first sample, lowest column), all updated in place.
 * Step 1 (and the grippers' skips, the box object's steps, the block's motion) is done
 * a tile of IT samples at a time, the samples side by side in vector lanes
 * (tile_prepare: per sample the same operations as one sample at a time, each running
 * sum in sample order); step 2 then walks the tile's samples in order, reading what it
 * needs of each (a column asleep through the whole tile is not looked at: counted
 * skipped at each of its samples, as before).
 * The exact distances are those of distance.py with the same operations in the same
 * order (segment_distance_sq_components, segment_aabb_distance_components,
 * segment_aabb_depth), so both agree bit for bit when built without floating-point
 * contraction (setup.py passes -ffp-contract=off).
 *
 * Inputs (float64 / int32 / uint8, C order):
 *   b                 samples in the block; lo its first plan sample
 *   frames[r]         per robot the address of its (b, nf[r], 4, 4) joint frames, or (fk)
 *   fk                NULL, or (n_r, 4) int64 per robot: the address of its joint values
 *                     (b, nf[r] - 1) at the block's samples, of its DH table (fk.c's
 *                     (FK_ROWS, n)) or chain table ((n, 16)), of its base frame (4, 4), and
 *                     the mode: 0 its frames given in frames[r], 1 standard DH, 2 modified
 *                     DH, 3 a general chain. The frames of a robot with mode > 0 are
 *                     computed here by fk.c's coopsim_fk_tile, one tile at a time (the
 *                     same chain walk and inputs as
 *                     coopsim.planning.plan.joint_frames_in_reference, whose results do
 *                     not depend on a sample's place in the batch: the same bits as the
 *                     frames given)
 *   X                 (b, 4, 4) object poses
 *   Kc; cap_robot     (Kc,) robot of each capsule, -1: the object's capsule (frame X)
 *   cap_fp, cap_fq    (Kc,) frame index of each end; cap_lp, cap_lq (Kc, 3) local points
 *   cap_parent        (Kc,) parent capsule of a far capsule, else -1; cap_frac (Kc,)
 *   radius            (Kc,)
 *   C; col_*          per column: kind, capsule i, capsule j (kind 1, 2) or box (kind 4),
 *                     global column id, category, robots ra / rb (-1 none) and their
 *                     links la / lb, grip robot (kind 3: the robot whose grasp mask skips
 *                     it, or -1), robot pair run (kind 2: index into rp_*, else -1)
 *   rp_i, rp_j        robots of each robot pair (for its bounding-sphere bound)
 *   grasped[r]        address of robot r's (b,) uint8 grasp flags (robots with grip_on)
 *   grip              (n_r, 7): the tool point in the last joint frame (3), the grasp point
 *                     in the object frame (X_PT's origin, 3), the gripper's length
 *   grip_on           (n_r,) 1: robot r's skip is computed (it has columns a grasp skips)
 *   box               (n_box, 15): R (9, row-major), o (3), h (3) of each static box;
 *   objh              (3,) the box object's half extents
 *   floor_z, thr, slack
 *   given             (b,) the distances of the kind 5 column, or NULL when there is none
 * Out:
 *   skip              (n_r, b) uint8, rows of grip_on robots: the gripper not checked
 *                     against the object (held, or its tool point within the gripper's
 *                     length of the grasp point: pairs.grasp_skip, the same bits)
 * In/out:
 *   best (b,), best_col (b,) int64, rmin (n_r, b), links[r] address of (b, nl[r]) uint8,
 *   cat_value (4,), cat_sample (4,) int64 (-1 none), cat_col (4,) int64
 *   P, Q              (3, b, Kc) capsule ends out, or NULL
 *   W, wcol           (b, 2, 3) witness points and (b,) the column they belong to, or
 *                     NULL: at each new closest pair of a sample found here, the witness
 *                     points of witness.py (capsule pairs: the closest points moved by
 *                     the radii; the floor: the lower end) and its column, or -1 for a
 *                     box pair (its witness points come from coal, in numpy)
 *   counts            (2,) int64 += pairs evaluated exactly, pairs skipped
 */
#include "simd_math.h"
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#define INLINE static inline __attribute__((always_inline))

#define PARALLEL_TOL 1e-12
#define DEGENERATE_SQ 1e-24

enum { IF_OK = 0, IF_ENOMEM = -1, IF_EBAD = -2 };

enum { K_PLANE = 0, K_SELF = 1, K_ROBOTS = 2, K_OBJBOX = 3, K_BOX = 4, K_GIVEN = 5 };

/* min / max of two values, inlined (libm's fmin / fmax are calls); numpy's minimum and
 * maximum give the same value for numbers (NaN does not arise from finite frames) */
INLINE double mn2(double a, double b) { return b < a ? b : a; }
INLINE double mx2(double a, double b) { return b > a ? b : a; }

INLINE double clip01(double x) { return x < 0.0 ? 0.0 : (x > 1.0 ? 1.0 : x); }
INLINE double dot3(const double *u, const double *v)
{
    return (u[0] * v[0] + u[1] * v[1]) + u[2] * v[2];
}

/* distance.py _closest_params on scalars */
INLINE void closest_params(double b, double c, double e, double f, double den, int ok,
                           double inv_a, double inv_e, double *s_out, double *t_out)
{
    double s = b * f;
    s -= c * e;
    if (ok) s = s / den;
    s *= (double)ok;
    s = clip01(s);
    double t = b * s;
    t += f;
    t *= inv_e;
    t = clip01(t);
    s = b * t;
    s -= c;
    s *= inv_a;
    s = clip01(s);
    *s_out = s, *t_out = t;
}

/* distance.py _block_sq: squared distance of segments p1 + s d1, p2 + t d2 */
INLINE double seg_seg_sq(const double *p1, const double *d1, const double *p2,
                         const double *d2, double *s_out, double *t_out)
{
    double r[3] = {p1[0] - p2[0], p1[1] - p2[1], p1[2] - p2[2]};
    const double a = dot3(d1, d1), e = dot3(d2, d2), b = dot3(d1, d2);
    const double c = dot3(d1, r), f = dot3(d2, r);
    const double inv_a = a > DEGENERATE_SQ ? 1.0 / a : 0.0;
    const double inv_e = e > DEGENERATE_SQ ? 1.0 / e : 0.0;
    double tmp = a * e;
    const double den = tmp - b * b;
    tmp *= PARALLEL_TOL;
    const int ok = den > tmp;
    double s, t;
    closest_params(b, c, e, f, den, ok, inv_a, inv_e, &s, &t);
    for (int k = 0; k < 3; ++k) {
        r[k] += s * d1[k];
        r[k] -= t * d2[k];
    }
    *s_out = s, *t_out = t;
    return dot3(r, r);
}

INLINE double norm3(const double *v) { return sqrt(dot3(v, v)); }
INLINE void cross3(const double *u, const double *v, double *out)
{
    out[0] = u[1] * v[2] - u[2] * v[1];
    out[1] = u[2] * v[0] - u[0] * v[2];
    out[2] = u[0] * v[1] - u[1] * v[0];
}

/* witness.py _across: the unit vector from segment 1's closest point to segment 2's
 * (gap = c2 - c1); where the axes meet, across both, or across the first when parallel */
static void across(const double *gap, const double *d1, const double *d2, double *u)
{
    const double n = norm3(gap);
    const double n1 = norm3(d1);
    for (int j = 0; j < 3; ++j) u[j] = n > 0.0 ? gap[j] / n : gap[j];
    if (!(n <= 1e-12 * mx2(1.0, n1))) return;
    double c[3], pp[3];
    cross3(d1, d2, c);
    const double nc = norm3(c);
    if (nc > 0.0)
        for (int j = 0; j < 3; ++j) c[j] /= nc;
    const double *a = n1 > 0.0 ? d1 : d2;
    const double helper_x[3] = {1.0, 0.0, 0.0}, helper_y[3] = {0.0, 1.0, 0.0};
    cross3(a, fabs(a[0]) < 0.9 * norm3(a) ? helper_x : helper_y, pp);
    const double npn = norm3(pp);
    if (npn > 0.0)
        for (int j = 0; j < 3; ++j) pp[j] /= npn;
    for (int j = 0; j < 3; ++j) u[j] = nc > 1e-12 ? c[j] : pp[j];
    if (!(mx2(nc, npn) > 0.0)) u[0] = 0.0, u[1] = 0.0, u[2] = 1.0;
}

/* distance.py _point_aabb_block on one point */
INLINE double point_aabb(const double *x, const double *h)
{
    double out = 0.0, inside = 0.0;
    for (int k = 0; k < 3; ++k) {
        double tmp = fabs(x[k]) - h[k];
        inside = k == 0 ? tmp : mx2(inside, tmp);
        tmp = mx2(tmp, 0.0);
        tmp *= tmp;
        out += tmp;
    }
    out = sqrt(out);
    inside = mn2(inside, 0.0);
    return out + inside;
}

/* distance.py segment_aabb_depth on one segment */
static double segment_aabb_depth(const double *p, const double *q, const double *h)
{
    const double d[3] = {q[0] - p[0], q[1] - p[1], q[2] - p[2]};
    double depth = INFINITY;
    for (int k = 0; k < 3; ++k) {
        const double lo = mn2(p[k], q[k]), hi = mx2(p[k], q[k]);
        depth = mn2(depth, mn2(h[k] - lo, hi + h[k]));
    }
    const double dd = sqrt(dot3(d, d));
    for (int k = 0; k < 3; ++k) {
        const int i = (k + 1) % 3, j = (k + 2) % 3;
        const double ui = d[j], uj = -d[i];
        const double nu = sqrt(ui * ui + uj * uj);
        if (nu > 1e-9 * dd) {
            const double hb = (h[i] * fabs(ui) + h[j] * fabs(uj)) / nu;
            const double up = fabs(ui * p[i] + uj * p[j]) / nu;
            depth = mn2(depth, hb - up);
        }
    }
    return mx2(depth, 0.0);
}

static const double SIGNS[4][2] = {{-1.0, -1.0}, {-1.0, 1.0}, {1.0, -1.0}, {1.0, 1.0}};

/* distance.py _segment_aabb_block on one segment [p, q] in the box frame */
static double segment_aabb(const double *p, const double *q, const double *h)
{
    const double d[3] = {q[0] - p[0], q[1] - p[1], q[2] - p[2]};
    double lo = 0.0, hi = 1.0;
    int ok = 1;
    for (int k = 0; k < 3; ++k) {
        const double pk = p[k], dk = d[k], hk = h[k];
        const int flat = fabs(dk) <= 1e-300;
        if (flat) {
            ok &= fabs(pk) <= hk;
        } else {
            const double t1 = (-hk - pk) / dk, t2 = (hk - pk) / dk;
            lo = mx2(lo, mn2(t1, t2));
            hi = mn2(hi, mx2(t1, t2));
        }
    }
    if (ok && lo <= hi) return -segment_aabb_depth(p, q, h);
    const double ends = mn2(point_aabb(p, h), point_aabb(q, h));
    const double a = dot3(d, d);
    const double inv_a = a > DEGENERATE_SQ ? 1.0 / a : 0.0;
    double best = INFINITY;
    for (int k = 0; k < 3; ++k) {
        const int i = k == 0 ? 1 : 0, j = k == 2 ? 1 : 2;
        const double L = 2.0 * h[k];
        const double e = L * L;
        const double inv_e = e > DEGENERATE_SQ ? 1.0 / e : 0.0;
        const double b = d[k] * L;
        double tmp = a * e;
        const double den = tmp - b * b;
        tmp *= PARALLEL_TOL;
        const int okp = den > tmp;
        for (int sg = 0; sg < 4; ++sg) {
            double r[3];
            r[i] = p[i] - SIGNS[sg][0] * h[i];
            r[j] = p[j] - SIGNS[sg][1] * h[j];
            r[k] = p[k] - (-h[k]);
            const double c = dot3(d, r);
            const double f = r[k] * L;
            double s, t;
            closest_params(b, c, e, f, den, okp, inv_a, inv_e, &s, &t);
            for (int x = 0; x < 3; ++x) r[x] += s * d[x];
            r[k] -= t * L;
            best = mn2(best, dot3(r, r));
        }
    }
    return mn2(ends, sqrt(best));
}

/* points_to_box_frame_components: R^T (x - o), R row-major 3x3 at stride rs */
INLINE void to_box(const double *x, const double *R, int rs, const double *o, double *out)
{
    const double v0 = x[0] - o[0], v1 = x[1] - o[1], v2 = x[2] - o[2];
    for (int i = 0; i < 3; ++i) {
        double w = R[i] * v0;
        w += R[rs + i] * v1;
        w += R[2 * rs + i] * v2;
        out[i] = w;
    }
}

/* a frame (4x4 row-major) applied to a local point: ((R0 l0 + R1 l1) + R2 l2) + o */
INLINE void affine(const double *F, const double *l, double *out)
{
    for (int j = 0; j < 3; ++j)
        out[j] = ((F[4 * j] * l[0] + F[4 * j + 1] * l[1]) + F[4 * j + 2] * l[2]) + F[4 * j + 3];
}

/* the lower bound of a box pair: the segment's bounding box (box frame) to the box */
INLINE double box_gap(const double *pb, const double *qb, const double *h)
{
    double gap = 0.0;
    for (int ax = 0; ax < 3; ++ax) {
        double lo = mn2(pb[ax], qb[ax]) - h[ax];
        const double hi = -h[ax] - mx2(pb[ax], qb[ax]);
        lo = mx2(mx2(lo, hi), 0.0);
        gap += lo * lo;
    }
    gap = sqrt(gap);
    return gap > 0.0 ? gap : -INFINITY;
}

/* is the lower bound lb of a pair (robots ra, rb; -1 none; category c) at block sample
 * k needed: not above the threshold, a robot's minimum at k or the category's minimum,
 * by more than the slack (check.py's module notes) */
INLINE int needed(double lb, int32_t ra, int32_t rb, int32_t c, int64_t k, int64_t b,
                  double thr, double slack, const double *rmin, const double *cat_value)
{
    const double lbs = lb - slack;
    if (lbs < thr) return 1;
    if (ra >= 0 && lbs <= rmin[ra * b + k]) return 1;
    if (rb >= 0 && lbs <= rmin[rb * b + k]) return 1;
    return lbs <= cat_value[c];
}

/* The motion budget of a column a bound has just skipped at block sample k: the column
 * stays skipped, without a look, while the block's motion M (the sum over its samples of
 * the largest step of any capsule or of the box object) has grown by less than a quarter
 * of its margin B = (lb - slack) - max(thr, its robots' smallest so far, its category's
 * smallest), returned as the M at which it wakes (-inf: look at the next sample).
 * Why that is safe: over a motion dM since now the column's distance falls by at most
 * 2 dM (its two parts move no farther than dM each), and each robot's smallest distance
 * rises by at most 2 dM (the pair that has it now, or an object - floor column, moves no
 * farther), thr is fixed and a category's smallest only falls; so while 4 dM < B the
 * column's lower bound minus the slack stays above everything needed() compares it
 * with: needed() would skip it too, and a skipped column changes no output. 0.2499
 * instead of 0.25 and M rounded up below keep it so through the sums' rounding. */
INLINE double wake_at(double lb, int32_t ra, int32_t rb, int32_t c, int64_t k, int64_t b,
                      double thr, double slack, const double *rmin, const double *cat_value,
                      double M)
{
    double u = mx2(thr, cat_value[c]);
    if (ra >= 0) u = mx2(u, rmin[ra * b + k]);
    if (rb >= 0) u = mx2(u, rmin[rb * b + k]);
    const double B = (lb - slack) - u;
    return B > 0.0 ? M + 0.2499 * B : -INFINITY;
}

/* ---- a tile's per-sample quantities, the samples side by side in vector lanes ------ */

/* the categories of the columns (col_cat): result.CATEGORIES */
#define N_CATEGORIES 4

#define IT 64                    /* samples per tile: fk.c's FK_BLOCK (checked) */

/* fk.c's SoA frames of one tile: component e (c * 3 + r: row r of axis c, c = 3 the
 * origin) of frame j of sample s at h[(12 j + e) IT + s] */
int coopsim_fk_tile(int32_t m, int32_t n, const double *q, const double *dh,
                    const double *ch, const double *X_base, int32_t modified, double *hist);
int coopsim_fk_tile_size(void);
#define FRC(h, j, e) ((h) + ((size_t)12 * (j) + (e)) * IT)
/* row e of capsule g in the tile's cap (P 0-2, Q 3-5, D 6-8, mid 9-11) */
#define CAPR(cap, g, e) ((cap) + ((size_t)12 * (g) + (e)) * IT)

/* What the columns read at each sample s of a tile (structure-of-arrays: a column reads
 * the few entries it needs of sample s, so nothing is scattered per sample), and the
 * tile's scratch. */
typedef struct {
    double *cap;       /* (Kc, 12, IT): P, Q, D = Q - P, mid = P + D / 2 per capsule */
    double *ext;       /* (Kc, IT): half length + radius */
    double *cum;       /* (Kc, IT): how far the capsule has moved since the block's start */
    double *sph;       /* (n_r, 4, IT): each robot's bounding sphere */
    double *hist;      /* per robot (nf[r], 12, IT): its joint frames, SoA */
    double obj[12][IT];  /* the object's pose, SoA */
    double st[IT], smax[IT], Mt[IT], Mk[IT], cumobj[IT];
} tile_t;

/* the frame (SoA rows v) applied to the local point l, lanes 0..m: the same operations as
 * affine() on the row-major frame: ((R0 l0 + R1 l1) + R2 l2) + o */
INLINE void affine_lanes(const double *v, const double *l, double *out, int m)
{
    const double l0 = l[0], l1 = l[1], l2 = l[2];
    for (int j = 0; j < 3; ++j) {
        const double *a = v + (size_t)j * IT, *b = v + (size_t)(3 + j) * IT;
        const double *c = v + (size_t)(6 + j) * IT, *o = v + (size_t)(9 + j) * IT;
        double *restrict d = out + (size_t)j * IT;
#pragma omp simd
        for (int s = 0; s < m; ++s) d[s] = ((a[s] * l0 + b[s] * l1) + c[s] * l2) + o[s];
    }
}

/* row-major 4 x 4 frames (stride `stride` doubles per sample) into SoA rows v: four
 * samples at a time, each row of theirs (4 samples x 4 entries) transposed in registers
 * (coopsim_transpose4; copies, the same values), the rest one sample at a time */
INLINE void frames_to_lanes(const double *F, int64_t stride, double *v, int m)
{
    int s0 = 0;
#ifdef COOPSIM_TRANSPOSE4
    for (; s0 + 4 <= m; s0 += 4)
        for (int r = 0; r < 3; ++r) {
            const double *x = F + (int64_t)s0 * stride + 4 * r;
            coopsim_transpose4(x, x + stride, x + 2 * stride, x + 3 * stride,
                               v + (size_t)r * IT + s0, v + (size_t)(3 + r) * IT + s0,
                               v + (size_t)(6 + r) * IT + s0, v + (size_t)(9 + r) * IT + s0);
        }
#endif
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 4; ++c) {
            double *restrict d = v + (size_t)(c * 3 + r) * IT;
            const double *src = F + r * 4 + c;
            for (int s = s0; s < m; ++s) d[s] = src[(int64_t)s * stride];
        }
}

/* Samples k0 .. k0 + m of the block: the robots' frames (computed or given), the
 * capsules' ends and their steps, the block's motion M, the robots' bounding spheres,
 * the grippers' skips and the box object's steps; per sample the same operations in the
 * same order as the one-sample code this replaces (each sum in its order, each running
 * sum over the samples in sample order), so the same bits. prev (Kc, 6): the capsule
 * ends at the sample before k0 (k0 > 0); running (Kc + 2): each capsule's cum, the
 * object's, M, carried from tile to tile. */
COOPSIM_KERNEL static int tile_prepare(
    tile_t *T, int64_t k0, int m, int64_t b, int32_t n_r, const int64_t *frames,
    const int32_t *nf, const int64_t *fk, const double *X, int32_t Kc,
    const int32_t *cap_robot, const int32_t *cap_fp, const int32_t *cap_fq,
    const double *cap_lp, const double *cap_lq, const int32_t *cap_parent,
    const double *cap_frac, const double *radius, const double *rob_rad, int need_spheres,
    const int64_t *grasped, const double *grip, const int32_t *grip_on, uint8_t *skip,
    int has_objbox, double obj_rho, double eps, double *prev, double *running,
    double *P_out, double *Q_out)
{
    /* 0. frames (hr[r]: robot r's in T->hist) */
    const double *hr[n_r > 0 ? n_r : 1];
    size_t off = 0;
    for (int32_t r = 0; r < n_r; ++r) {
        double *h = T->hist + off;
        hr[r] = h;
        off += (size_t)nf[r] * 12 * IT;
        const int32_t n = nf[r] - 1;
        if (fk && fk[4 * r + 3] > 0) {
            const int64_t *f = fk + 4 * r;
            const double *q = (const double *)(intptr_t)f[0] + (int64_t)n * k0;
            const double *tab = (const double *)(intptr_t)f[1];
            const double *Xb = (const double *)(intptr_t)f[2];
            const int err = coopsim_fk_tile(m, n, q, f[3] == 3 ? NULL : tab,
                                            f[3] == 3 ? tab : NULL, Xb, (int32_t)(f[3] == 2), h);
            if (err) return err == -1 ? IF_ENOMEM : IF_EBAD;
        } else {
            const double *F = (const double *)(intptr_t)frames[r] + 16 * (int64_t)nf[r] * k0;
            for (int32_t j = 0; j < nf[r]; ++j)
                frames_to_lanes(F + 16 * j, 16 * (int64_t)nf[r], FRC(h, j, 0), m);
        }
    }
    frames_to_lanes(X + 16 * k0, 16, T->obj[0], m);
    /* 1. capsule ends (E[g]: P rows 0-2, Q rows 3-5), the far ones from their parents */
    for (int32_t g = 0; g < Kc; ++g) {
        if (cap_parent[g] >= 0) continue;
        double *e = CAPR(T->cap, g, 0);
        const int32_t r = cap_robot[g];
        const double *vp = r < 0 ? T->obj[0] : FRC(hr[r], cap_fp[g], 0);
        const double *vq = r < 0 ? T->obj[0] : FRC(hr[r], cap_fq[g], 0);
        affine_lanes(vp, cap_lp + 3 * g, e, m);
        affine_lanes(vq, cap_lq + 3 * g, e + 3 * IT, m);
    }
    for (int32_t g = 0; g < Kc; ++g) {
        const int32_t c = cap_parent[g];
        if (c < 0) continue;
        double *e = CAPR(T->cap, g, 0);
        const double *ec = CAPR(T->cap, c, 0);
        const double f = cap_frac[g];
        for (int j = 0; j < 3; ++j) {
            const double *pc = ec + (size_t)j * IT, *qc = ec + (size_t)(3 + j) * IT;
            double *restrict pp = e + (size_t)j * IT, *restrict qq = e + (size_t)(3 + j) * IT;
#pragma omp simd
            for (int s = 0; s < m; ++s) pp[s] = pc[s] + f * (qc[s] - pc[s]), qq[s] = qc[s];
        }
    }
    /* D, mid, ext; each capsule's step (the larger of its two ends'), its cum; the
     * sample's largest step */
    const int first = k0 == 0;             /* the block's first sample has no step */
    for (int s = 0; s < m; ++s) T->smax[s] = 0.0;
    for (int32_t g = 0; g < Kc; ++g) {
        const double *e = CAPR(T->cap, g, 0);
        const double *p0 = e, *p1 = e + IT, *p2 = e + 2 * IT;
        const double *q0 = e + 3 * IT, *q1 = e + 4 * IT, *q2 = e + 5 * IT;
        double *restrict dd0 = CAPR(T->cap, g, 6), *restrict dd1 = dd0 + IT;
        double *restrict dd2 = dd1 + IT, *restrict mm0 = dd2 + IT, *restrict mm1 = mm0 + IT;
        double *restrict mm2 = mm1 + IT, *restrict ex = T->ext + (size_t)g * IT;
        const double rg = radius[g];
#pragma omp simd
        for (int s = 0; s < m; ++s) {
            const double d0 = q0[s] - p0[s], d1 = q1[s] - p1[s], d2 = q2[s] - p2[s];
            dd0[s] = d0, dd1[s] = d1, dd2[s] = d2;
            mm0[s] = p0[s] + 0.5 * d0, mm1[s] = p1[s] + 0.5 * d1, mm2[s] = p2[s] + 0.5 * d2;
            ex[s] = 0.5 * sqrt((d0 * d0 + d1 * d1) + d2 * d2) + rg;
        }
        /* the steps go into the capsule's cum row, summed below */
        double *st = T->cum + (size_t)g * IT;
        const double *pv = prev + 6 * g;
        if (!first) {
            const double u0 = p0[0] - pv[0], u1 = p1[0] - pv[1], u2 = p2[0] - pv[2];
            const double w0 = q0[0] - pv[3], w1 = q1[0] - pv[4], w2 = q2[0] - pv[5];
            st[0] = sqrt(mx2((u0 * u0 + u1 * u1) + u2 * u2, (w0 * w0 + w1 * w1) + w2 * w2));
        }
#pragma omp simd
        for (int s = 1; s < m; ++s) {
            const double u0 = p0[s] - p0[s - 1], u1 = p1[s] - p1[s - 1], u2 = p2[s] - p2[s - 1];
            const double w0 = q0[s] - q0[s - 1], w1 = q1[s] - q1[s - 1], w2 = q2[s] - q2[s - 1];
            st[s] = sqrt(mx2((u0 * u0 + u1 * u1) + u2 * u2, (w0 * w0 + w1 * w1) + w2 * w2));
        }
        if (first) st[0] = running[g];
        double *restrict smax = T->smax;
#pragma omp simd
        for (int s = first; s < m; ++s) smax[s] = mx2(smax[s], st[s]);
        double *pw = prev + 6 * g;
        pw[0] = p0[m - 1], pw[1] = p1[m - 1], pw[2] = p2[m - 1];
        pw[3] = q0[m - 1], pw[4] = q1[m - 1], pw[5] = q2[m - 1];
        if (P_out) {
            for (int j = 0; j < 3; ++j) {
                const double *pj = e + (size_t)j * IT, *qj = e + (size_t)(3 + j) * IT;
                double *po = P_out + (j * b + k0) * Kc + g, *qo = Q_out + (j * b + k0) * Kc + g;
                for (int s = 0; s < m; ++s) po[(int64_t)s * Kc] = pj[s], qo[(int64_t)s * Kc] = qj[s];
            }
        }
    }
    /* each capsule's cum: the running sum of its steps in sample order, the capsules side
     * by side (independent sums, not one after the other) */
    for (int s = first; s < m; ++s)
        for (int32_t g = 0; g < Kc; ++g) {
            double *cu = T->cum + (size_t)g * IT + s;
            running[g] += *cu;
            *cu = running[g];
        }
    /* each robot's bounding sphere (centre of its capsules' end points' box) */
    if (need_spheres) {
        for (int32_t r = 0; r < n_r; ++r) {
            double mn[3][IT], mx[3][IT], far[IT];
            int any = 0;
            for (int j = 0; j < 3; ++j)
                for (int s = 0; s < m; ++s) mn[j][s] = INFINITY, mx[j][s] = -INFINITY;
            for (int32_t g = 0; g < Kc; ++g) {
                if (cap_robot[g] != r) continue;
                any = 1;
                const double *e = CAPR(T->cap, g, 0);
                for (int x = 0; x < 2; ++x)
                    for (int j = 0; j < 3; ++j) {
                        const double *v = e + (size_t)(3 * x + j) * IT;
#pragma omp simd
                        for (int s = 0; s < m; ++s) {
                            mn[j][s] = mn2(mn[j][s], v[s]);
                            mx[j][s] = mx2(mx[j][s], v[s]);
                        }
                    }
            }
            double *sp = T->sph + (size_t)4 * r * IT;
            if (!any) {
                for (int s = 0; s < m; ++s)
                    sp[s] = sp[IT + s] = sp[2 * IT + s] = 0.0, sp[3 * IT + s] = -INFINITY;
                continue;
            }
            for (int j = 0; j < 3; ++j)
#pragma omp simd
                for (int s = 0; s < m; ++s) mn[j][s] = 0.5 * (mn[j][s] + mx[j][s]);  /* centre */
            for (int s = 0; s < m; ++s) far[s] = 0.0;
            for (int32_t g = 0; g < Kc; ++g) {
                if (cap_robot[g] != r) continue;
                const double *e = CAPR(T->cap, g, 0);
                for (int x = 0; x < 2; ++x) {
                    const double *v0 = e + (size_t)(3 * x) * IT, *v1 = v0 + IT, *v2 = v1 + IT;
#pragma omp simd
                    for (int s = 0; s < m; ++s) {
                        const double a = v0[s] - mn[0][s], c = v1[s] - mn[1][s];
                        const double d = v2[s] - mn[2][s];
                        far[s] = mx2(far[s], (a * a + c * c) + d * d);
                    }
                }
            }
            const double rad = rob_rad[r];
#pragma omp simd
            for (int s = 0; s < m; ++s) {
                sp[s] = mn[0][s], sp[IT + s] = mn[1][s], sp[2 * IT + s] = mn[2][s];
                sp[3 * IT + s] = sqrt(far[s]) + rad;
            }
        }
    }
    /* the grippers at their grasp (pairs.grasp_skip): held, or the tool point within
     * the gripper's length of the grasp point */
    for (int32_t r = 0; r < n_r; ++r) {
        if (!grip_on[r]) continue;
        const double *gr = grip + 7 * r;
        double pt[3][IT], pg[3][IT];
        affine_lanes(FRC(hr[r], nf[r] - 1, 0), gr, pt[0], m);
        affine_lanes(T->obj[0], gr + 3, pg[0], m);
        const uint8_t *held = (const uint8_t *)(intptr_t)grasped[r] + k0;
        uint8_t *sk = skip + r * b + k0;
        const double len = gr[6];
#pragma omp simd
        for (int s = 0; s < m; ++s) {
            const double v0 = pt[0][s] - pg[0][s], v1 = pt[1][s] - pg[1][s];
            const double v2 = pt[2][s] - pg[2][s];
            const int near = sqrt((v0 * v0 + v1 * v1) + v2 * v2) < len;
            sk[s] = (uint8_t)(held[s] | near);
        }
    }
    /* the box object's steps: its origin's step plus the Frobenius norm of its rotation's
     * change times its half diagonal (no point of the box moves farther) */
    double cumobj = running[Kc], Mtot = running[Kc + 1];
    if (has_objbox) {
        double *st = T->st;
#pragma omp simd
        for (int s = 0; s < m; ++s) {
            const int64_t k = k0 + s;
            const double *A = X + 16 * (k > 0 ? k - 1 : 0), *B = X + 16 * k;
            double dr = 0.0;
            for (int r = 0; r < 3; ++r)
                for (int e = 0; e < 3; ++e)
                    dr += (B[4 * r + e] - A[4 * r + e]) * (B[4 * r + e] - A[4 * r + e]);
            const double v0 = B[3] - A[3], v1 = B[7] - A[7], v2 = B[11] - A[11];
            st[s] = sqrt((v0 * v0 + v1 * v1) + v2 * v2) + sqrt(dr) * obj_rho;
        }
        if (first) T->cumobj[0] = cumobj;
        for (int s = first; s < m; ++s) {      /* in sample order */
            cumobj += st[s];
            T->cumobj[s] = cumobj;
            T->smax[s] = mx2(T->smax[s], st[s]);
        }
    } else {
        for (int s = 0; s < m; ++s) T->cumobj[s] = 0.0;
    }
    /* the block's motion M at each sample, and M rounded up (see wake_at) */
    for (int s = 0; s < m; ++s) {
        Mtot += T->smax[s];
        T->Mt[s] = Mtot;
        T->Mk[s] = Mtot + Mtot * eps;
    }
    running[Kc] = cumobj, running[Kc + 1] = Mtot;
    return IF_OK;
}

/* Lower the shared category bounds `shared` to `mine` where smaller, and `mine` to
 * `shared` (each entry an atomic minimum: other threads' blocks do the same) */
static void share_minima(double *shared, double *mine)
{
    for (int c = 0; c < N_CATEGORIES; ++c) {
        int64_t *w = (int64_t *)(shared + c);
        int64_t old = __atomic_load_n(w, __ATOMIC_RELAXED);
        for (;;) {
            double v;
            memcpy(&v, &old, sizeof v);
            if (!(mine[c] < v)) {
                if (v < mine[c]) mine[c] = v;
                break;
            }
            int64_t nw;
            memcpy(&nw, mine + c, sizeof nw);
            if (__atomic_compare_exchange_n(w, &old, nw, 0, __ATOMIC_RELAXED,
                                            __ATOMIC_RELAXED))
                break;
        }
    }
}

int coopsim_interf_block(
    int64_t b, int64_t lo, int32_t n_r, const int64_t *frames, const int32_t *nf,
    const int64_t *fk, const double *X, int32_t Kc, const int32_t *cap_robot, const int32_t *cap_fp,
    const int32_t *cap_fq, const double *cap_lp, const double *cap_lq,
    const int32_t *cap_parent, const double *cap_frac, const double *radius, int32_t C,
    const int32_t *col_kind, const int32_t *col_i, const int32_t *col_j,
    const int64_t *col_id, const int32_t *col_cat, const int32_t *col_ra,
    const int32_t *col_la, const int32_t *col_rb, const int32_t *col_lb,
    const int32_t *col_grip, const int32_t *col_rp, const int32_t *rp_i,
    const int32_t *rp_j, const int64_t *grasped, const double *grip, const int32_t *grip_on,
    uint8_t *skip, const double *box, const double *objh,
    double floor_z, double thr, double slack, const double *given, double *best,
    int64_t *best_col,
    double *rmin, const int64_t *links, const int32_t *nl, double *cat_value_io,
    int64_t *cat_sample_io, int64_t *cat_col_io, double *cat_bound, double *P_out,
    double *Q_out, double *W, int64_t *wcol, int64_t *counts)
{
    if (b < 0 || n_r < 0 || Kc < 0 || C < 0) return IF_EBAD;
    if (b == 0 || Kc == 0) return IF_OK;
    for (int32_t c = 0; c < C; ++c)
        if (col_cat[c] < 0 || col_cat[c] >= N_CATEGORIES) return IF_EBAD;
    /* the category minima: this call works on copies, written back at the end (so the
     * caller's arrays are written once, whatever the return path below) */
    double cat_value[N_CATEGORIES];
    int64_t cat_sample[N_CATEGORIES], cat_col[N_CATEGORIES];
    memcpy(cat_value, cat_value_io, sizeof cat_value);
    memcpy(cat_sample, cat_sample_io, sizeof cat_sample);
    memcpy(cat_col, cat_col_io, sizeof cat_col);
    /* what the bounds compare with (needed, wake_at): each category's smallest distance
     * found so far by this call or, through cat_bound (shared, NULL: none), by the
     * blocks of the same plan that run at the same time on other threads, read and
     * lowered once per tile. The plan's smallest is at most either, so a column
     * above it is not the category's smallest (nor tied with it: the bounds skip
     * only what is strictly above); the category minima this call returns stay its
     * own columns' (folded with the other blocks' by the caller) */
    double cat_cull[N_CATEGORIES];
    memcpy(cat_cull, cat_value, sizeof cat_cull);
    if (coopsim_fk_tile_size() != IT) return IF_EBAD;
    const int32_t nr1 = n_r > 0 ? n_r : 1, C1 = C > 0 ? C : 1;
    size_t nhist = 0;
    for (int32_t r = 0; r < n_r; ++r) {
        if (nf[r] < 1) return IF_EBAD;
        nhist += (size_t)nf[r] * 12 * IT;
    }
    tile_t *T = malloc(sizeof(tile_t));
    double *work = malloc(sizeof(double) * ((size_t)IT * Kc * 14 + (size_t)IT * nr1 * 4
                                            + (nhist ? nhist : 1)));
    /* each robot's closest column at the previous sample (-1 none): evaluated first, so
     * that the robots' minima are close from the start and cull the other columns;
     * stamp[c] = the sample at which column c was so evaluated */
    int32_t *hint = malloc(sizeof(int32_t) * (size_t)(2 * nr1));
    int64_t *stamp = malloc(sizeof(int64_t) * (size_t)C1);
    /* a capsule pair's bound from the samples before: its distance (or a lower bound)
     * at an earlier sample minus how far the two capsules have moved since. cum[g] is
     * how far capsule g has moved since the block's first sample at most (the sum over
     * the samples of the larger of its two ends' steps: no point of the segment moves
     * farther), and lbm[c] = that earlier bound + cum[i] + cum[j] then, so that
     * lbm[c] - cum[i] - cum[j] bounds the pair's distance now (a capsule pair's signed
     * distance changes no more than its segments move) */
    double *prev = malloc(sizeof(double) * ((size_t)Kc * 6 + (size_t)Kc + 2 + nr1));
    double *lbm = malloc(sizeof(double) * (size_t)C1);
    /* the block's motion M at which each column skipped by a bound is looked at again
     * (wake_at; -inf: at every sample) */
    double *wake = malloc(sizeof(double) * (size_t)C1);
    /* the end of each run of robot-robot columns of one pair of robots; the columns
     * awake in a tile (lst) and the end of each one's run among them */
    int32_t *run_end = malloc(sizeof(int32_t) * (size_t)C1 * 3);
    if (!T || !work || !hint || !stamp || !prev || !lbm || !wake || !run_end) {
        free(T), free(work), free(hint), free(stamp), free(prev), free(lbm), free(wake);
        free(run_end);
        return IF_ENOMEM;
    }
    int32_t *lst = run_end + C1, *lrun_end = lst + C1;
    T->cap = work;
    T->ext = T->cap + (size_t)IT * Kc * 12;
    T->cum = T->ext + (size_t)IT * Kc;
    T->sph = T->cum + (size_t)IT * Kc;
    T->hist = T->sph + (size_t)IT * nr1 * 4;
    double *running = prev + (size_t)Kc * 6;      /* Kc cums, the object's, M */
    double *rob_rad = running + Kc + 2;           /* each robot's largest capsule radius */
    int rc = IF_OK;
    for (int32_t g = 0; g < Kc + 2; ++g) running[g] = 0.0;
    for (int32_t r = 0; r < n_r; ++r) {
        double rad = -INFINITY;
        for (int32_t g = 0; g < Kc; ++g)
            if (cap_robot[g] == r) rad = mx2(rad, radius[g]);
        rob_rad[r] = rad;
    }
    for (int32_t c = 0; c < C; ++c) lbm[c] = -INFINITY, wake[c] = -INFINITY;
    int has_objbox = 0, has_given = 0;
    for (int32_t c = C - 1; c >= 0; --c) {
        has_objbox |= col_kind[c] == K_OBJBOX;
        has_given |= col_kind[c] == K_GIVEN;
        run_end[c] = c + 1 < C && col_kind[c] == K_ROBOTS && col_kind[c + 1] == K_ROBOTS
                     && col_rp[c + 1] == col_rp[c] ? run_end[c + 1] : c + 1;
    }
    if (has_given && !given) {
        rc = IF_EBAD;
        goto done;
    }
    const double obj_rho = sqrt(dot3(objh, objh));
    /* the rounding of those sums, relative: each of the block's b steps rounds once
     * (and its length once), so a motion since an earlier sample is taken as (its sum
     * times 1 + eps), above what the rounding can hide */
    const double eps = 1e-15 * (double)(b + 4);
    int32_t *hnext = hint + nr1;
    for (int32_t r = 0; r < n_r; ++r) hnext[r] = -1;
    for (int32_t c = 0; c < C; ++c) stamp[c] = -1;
    int need_spheres = 0;
    for (int32_t c = 0; c < C; ++c) need_spheres |= col_kind[c] == K_ROBOTS;
    int64_t n_exact = 0, n_skip = 0;
    for (int64_t k0 = 0; k0 < b; k0 += IT) {
        const int m = (int)(b - k0 < IT ? b - k0 : IT);
        rc = tile_prepare(T, k0, m, b, n_r, frames, nf, fk, X, Kc, cap_robot, cap_fp, cap_fq,
                          cap_lp, cap_lq, cap_parent, cap_frac, radius, rob_rad, need_spheres,
                          grasped, grip, grip_on, skip, has_objbox, obj_rho, eps, prev,
                          running, P_out, Q_out);
        if (rc) goto done;
        if (cat_bound) share_minima(cat_bound, cat_cull);
        /* the columns awake at some sample of the tile: one asleep at its last sample's
         * M (which only grows) sleeps through the whole tile, not looked at (each such
         * sample counted skipped, as below) */
        int32_t L = 0;
        for (int32_t c = 0; c < C; ++c) {
            if (wake[c] > T->Mk[m - 1]) n_skip += m;
            else lst[L++] = c;
        }
        for (int32_t x = L - 1; x >= 0; --x)     /* a run is a range of columns */
            lrun_end[x] = x + 1 < L && lst[x + 1] < run_end[lst[x]] ? lrun_end[x + 1] : x + 1;
        for (int s = 0; s < m; ++s) {
            const int64_t k = k0 + s;
            /* row e of capsule g at this sample, its ext and cum, robot r's sphere */
            const double *cap = T->cap + s, *ext = T->ext + s, *cum = T->cum + s;
            const double *sph = T->sph + s;
#define CAP(g, e) cap[((size_t)12 * (g) + (e)) * IT]
#define EXT(g) ext[(size_t)(g) * IT]
#define CUM(g) cum[(size_t)(g) * IT]
#define SPH(r, e) sph[((size_t)4 * (r) + (e)) * IT]
            const double cumobj = T->cumobj[s];
            /* 2. the columns: first each robot's closest at the previous sample (exactly,
             * without bounds), then all the others in their order. The order changes
             * which columns the bounds skip, never a result: a column is skipped only
             * when it is farther than what was found for each of its robots and its
             * category, and the minima's ties are broken by sample and column, not by
             * order */
            const double Mk = T->Mk[s];            /* rounded up, as the moves below */
            /* the M a column skipped now sleeps from; -inf: none sleeps. Only where M
             * bounds every distance's change: the object - floor column (given) changes
             * with the object's whole motion, which M holds only for a box object (its
             * step with its rotation, as the box pairs take it); a cylinder's or a
             * mesh's is not in M */
            const double Ms = (!has_given || has_objbox) ? T->Mt[s] : -INFINITY;
            int32_t nh = 0;
            for (int32_t r = 0; r < n_r; ++r) {
                const int32_t h = hnext[r];
                hnext[r] = -1;
                if (h >= 0 && stamp[h] != k) stamp[h] = k, hint[nh++] = h;
            }
            int32_t run_rp = -1, run_on = 0;
            for (int32_t x = -nh; x < L; ++x) {
                const int hinted = x < 0;
                const int32_t c = hinted ? hint[x + nh] : lst[x];
                if (!hinted && stamp[c] == k) continue;         /* done first */
                if (!hinted && wake[c] > Mk) {                  /* asleep (wake_at) */
                    ++n_skip;
                    continue;
                }
                const int32_t kind = col_kind[c], cat = col_cat[c];
                const int32_t ra = col_ra[c], rb = col_rb[c];
                const int32_t i = col_i[c];
                double d = INFINITY;
                if (kind == K_GIVEN) {
                    d = given[k];
                    if (W && (d < best[k] || (d == best[k] && col_id[c] < best_col[k])))
                        wcol[k] = -1;                  /* its witness points in numpy */
                } else if (kind == K_PLANE) {
                    /* the bound from before: a capsule's height above the floor changes
                     * no more than its ends move */
                    const double moved = CUM(i);
                    if (!hinted) {
                        const double lbt = lbm[c] - (moved + moved * eps);
                        if (!needed(lbt, ra, -1, cat, k, b, thr, slack, rmin, cat_cull)) {
                            wake[c] = wake_at(lbt, ra, -1, cat, k, b, thr, slack, rmin,
                                              cat_cull, Ms);
                            ++n_skip;
                            continue;
                        }
                    }
                    const double pz = CAP(i, 2), qz = CAP(i, 5);
                    d = (mn2(pz, qz) - floor_z) - radius[i];
                    lbm[c] = d + moved;
                    if (W && (d < best[k] || (d == best[k] && col_id[c] < best_col[k]))) {
                        const int e0 = pz <= qz ? 0 : 3;              /* the lower end */
                        const double e[3] = {CAP(i, e0), CAP(i, e0 + 1), CAP(i, e0 + 2)};
                        W[6 * k] = e[0], W[6 * k + 1] = e[1], W[6 * k + 2] = e[2] - radius[i];
                        W[6 * k + 3] = e[0], W[6 * k + 4] = e[1], W[6 * k + 5] = floor_z;
                        wcol[k] = col_id[c];
                    }
                } else if (kind == K_SELF || kind == K_ROBOTS) {
                    const int32_t j = col_j[c];
                    if (kind == K_ROBOTS && !hinted) {
                        if (col_rp[c] != run_rp) {     /* a new pair of robots: its bound */
                            run_rp = col_rp[c];
                            const int32_t a = rp_i[run_rp], e = rp_j[run_rp];
                            const double v[3] = {SPH(a, 0) - SPH(e, 0), SPH(a, 1) - SPH(e, 1),
                                                 SPH(a, 2) - SPH(e, 2)};
                            const double lbr = sqrt(dot3(v, v)) - SPH(a, 3) - SPH(e, 3);
                            run_on = needed(lbr, rp_i[run_rp], rp_j[run_rp], cat, k, b, thr, slack,
                                            rmin, cat_cull);
                        }
                        if (!run_on) {                 /* the whole run of this pair */
                            n_skip += lrun_end[x] - x;
                            x = lrun_end[x] - 1;
                            continue;
                        }
                    }
                    const double moved = CUM(i) + CUM(j);
                    if (!hinted) {
                        /* the bound from before, then the capsules' bounding spheres */
                        const double lbt = lbm[c] - (moved + moved * eps);
                        if (!needed(lbt, ra, rb, cat, k, b, thr, slack, rmin, cat_cull)) {
                            wake[c] = wake_at(lbt, ra, rb, cat, k, b, thr, slack, rmin, cat_cull,
                                              Ms);
                            ++n_skip;
                            continue;
                        }
                        const double v[3] = {CAP(i, 9) - CAP(j, 9), CAP(i, 10) - CAP(j, 10),
                                             CAP(i, 11) - CAP(j, 11)};
                        const double lbc = sqrt(dot3(v, v)) - EXT(i) - EXT(j);
                        if (!needed(lbc, ra, rb, cat, k, b, thr, slack, rmin, cat_cull)) {
                            lbm[c] = mx2(lbt, lbc) + moved;
                            wake[c] = wake_at(mx2(lbt, lbc), ra, rb, cat, k, b, thr, slack, rmin,
                                              cat_cull, Ms);
                            ++n_skip;
                            continue;
                        }
                    }
                    const double pi[3] = {CAP(i, 0), CAP(i, 1), CAP(i, 2)};
                    const double di[3] = {CAP(i, 6), CAP(i, 7), CAP(i, 8)};
                    const double pj[3] = {CAP(j, 0), CAP(j, 1), CAP(j, 2)};
                    const double dj[3] = {CAP(j, 6), CAP(j, 7), CAP(j, 8)};
                    double sp, tp;
                    d = (sqrt(seg_seg_sq(pi, di, pj, dj, &sp, &tp)) - radius[i]) - radius[j];
                    lbm[c] = d + moved;
                    if (W && (d < best[k] || (d == best[k] && col_id[c] < best_col[k]))) {
                        /* the sample's closest pair so far: its witness points */
                        double c1[3], c2[3], gap[3], u[3];
                        for (int x = 0; x < 3; ++x) {
                            c1[x] = pi[x] + sp * di[x];
                            c2[x] = pj[x] + tp * dj[x];
                            gap[x] = c2[x] - c1[x];
                        }
                        across(gap, di, dj, u);
                        for (int x = 0; x < 3; ++x) {
                            W[6 * k + x] = c1[x] + radius[i] * u[x];
                            W[6 * k + 3 + x] = c2[x] - radius[j] * u[x];
                        }
                        wcol[k] = col_id[c];
                    }
                } else if (kind == K_OBJBOX || kind == K_BOX) {
                    if (kind == K_OBJBOX && col_grip[c] >= 0 && skip[col_grip[c] * b + k])
                        continue;                       /* the gripper at its grasp */
                    const double *R, *o, *h;
                    int rs;
                    if (kind == K_OBJBOX) {
                        R = X + 16 * k, rs = 4, o = NULL, h = objh;
                    } else {
                        const double *bx = box + 15 * col_j[c];
                        R = bx, rs = 3, o = bx + 9, h = bx + 12;
                    }
                    double oo[3];
                    if (!o) {
                        oo[0] = R[3], oo[1] = R[7], oo[2] = R[11];
                        o = oo;
                    }
                    /* the bound from before (while apart: the distance of two sets changes
                     * no more than they move), then the segment's box against the box */
                    const double moved = CUM(i) + (kind == K_OBJBOX ? cumobj : 0.0);
                    const double lbt = lbm[c] - (moved + moved * eps);
                    if (!hinted && !needed(lbt, ra, -1, cat, k, b, thr, slack, rmin, cat_cull)) {
                        wake[c] = wake_at(lbt, ra, -1, cat, k, b, thr, slack, rmin, cat_cull, Ms);
                        ++n_skip;
                        continue;
                    }
                    double pb[3], qb[3];
                    const double pi[3] = {CAP(i, 0), CAP(i, 1), CAP(i, 2)};
                    const double qi[3] = {CAP(i, 3), CAP(i, 4), CAP(i, 5)};
                    to_box(pi, R, rs, o, pb);
                    to_box(qi, R, rs, o, qb);
                    const double lbb = box_gap(pb, qb, h) - radius[i];
                    if (!hinted && !needed(lbb, ra, -1, cat, k, b, thr, slack, rmin, cat_cull)) {
                        lbm[c] = mx2(lbt, lbb) + moved;
                        wake[c] = wake_at(mx2(lbt, lbb), ra, -1, cat, k, b, thr, slack, rmin,
                                          cat_cull, Ms);
                        ++n_skip;
                        continue;
                    }
                    const double sd = segment_aabb(pb, qb, h);
                    d = sd - radius[i];
                    lbm[c] = sd >= 0.0 ? d + moved : -INFINITY;
                    if (W && (d < best[k] || (d == best[k] && col_id[c] < best_col[k])))
                        wcol[k] = -1;                  /* coal's nearest points (numpy) */
                } else {
                    continue;
                }
                ++n_exact;
                /* 3. the running minima */
                const int64_t col = col_id[c];
                if (d < best[k] || (d == best[k] && col < best_col[k]))
                    best[k] = d, best_col[k] = col;
                const int64_t ks = lo + k;
                const double cv = cat_value[cat];
                if (d < cv || (d == cv && (cat_sample[cat] < 0 || ks < cat_sample[cat] ||
                                           (ks == cat_sample[cat] && col < cat_col[cat]))))
                    cat_value[cat] = d, cat_sample[cat] = ks, cat_col[cat] = col;
                if (d < cat_cull[cat]) cat_cull[cat] = d;
                if (kind == K_GIVEN) {                 /* every robot's */
                    for (int32_t r = 0; r < n_r; ++r)
                        if (d < rmin[r * b + k]) rmin[r * b + k] = d, hnext[r] = c;
                }
                if (ra >= 0 && d < rmin[ra * b + k]) rmin[ra * b + k] = d, hnext[ra] = c;
                if (rb >= 0 && d < rmin[rb * b + k]) rmin[rb * b + k] = d, hnext[rb] = c;
                if (d < thr) {
                    if (ra >= 0 && col_la[c] >= 0)
                        ((uint8_t *)(intptr_t)links[ra])[k * nl[ra] + col_la[c]] = 1;
                    if (rb >= 0 && col_lb[c] >= 0)
                        ((uint8_t *)(intptr_t)links[rb])[k * nl[rb] + col_lb[c]] = 1;
                }
            }
#undef CAP
#undef EXT
#undef CUM
#undef SPH
        }
    }
    counts[0] += n_exact;
    counts[1] += n_skip;
done:
    if (cat_bound) share_minima(cat_bound, cat_cull);
    memcpy(cat_value_io, cat_value, sizeof cat_value);
    memcpy(cat_sample_io, cat_sample, sizeof cat_sample);
    memcpy(cat_col_io, cat_col, sizeof cat_col);
    free(T), free(work), free(hint), free(stamp), free(prev), free(lbm), free(wake);
    free(run_end);
    return rc;
}

/* ---- once per plan: the motion bounds between samples, the object at rest ---------- */

/* continuous.robot_motion: per interval k (N - 1 of them) the largest motion of any link
 * of one robot, max_j (sum_i |q_i(k+1) - q_i(k)| L[i, j] over the revolute joints i in
 * their order, then + |step| of each prismatic joint i <= j in its order); q (N, n),
 * L (n, n + 1), rev (n,) 1 revolute / 0 prismatic; out (N - 1,). */
#define MOTION_TILE 64

COOPSIM_KERNEL int coopsim_interf_motion(int64_t N, int32_t n, const double *q,
                                         const double *L, const uint8_t *rev, double *out)
{
    if (N < 0 || n < 0 || n > 64) return IF_EBAD;
    /* a tile of intervals side by side (the loops over them vectorise); per interval the
     * same sums in the same order as before: per link j the revolute terms in joint
     * order, then the prismatic steps, then the largest over the links */
    double dq[64][MOTION_TILE], acc[65][MOTION_TILE];
    for (int64_t k0 = 0; k0 + 1 < N; k0 += MOTION_TILE) {
        const int m = (int)(N - 1 - k0 < MOTION_TILE ? N - 1 - k0 : MOTION_TILE);
        for (int32_t i = 0; i < n; ++i) {
            const double *qi = q + (int64_t)n * k0 + i;
#pragma omp simd
            for (int s = 0; s < m; ++s) dq[i][s] = fabs(qi[(int64_t)n * (s + 1)] - qi[(int64_t)n * s]);
        }
        for (int32_t j = 0; j <= n; ++j)
            for (int s = 0; s < m; ++s) acc[j][s] = 0.0;
        for (int32_t i = 0; i < n; ++i) {
            if (!rev[i]) continue;
            const double *Li = L + (int64_t)i * (n + 1);
            for (int32_t j = 0; j <= n; ++j) {
                const double l = Li[j];
#pragma omp simd
                for (int s = 0; s < m; ++s) acc[j][s] += dq[i][s] * l;
            }
        }
        for (int32_t i = 0; i < n; ++i)
            if (!rev[i])
                for (int32_t j = i; j <= n; ++j)
#pragma omp simd
                    for (int s = 0; s < m; ++s) acc[j][s] += dq[i][s];
        double mx[MOTION_TILE];
        for (int s = 0; s < m; ++s) mx[s] = -INFINITY;
        for (int32_t j = 0; j <= n; ++j)
#pragma omp simd
            for (int s = 0; s < m; ++s) mx[s] = mx2(mx[s], acc[j][s]);
        for (int s = 0; s < m; ++s) out[k0 + s] = mx[s];
    }
    return IF_OK;
}

/* continuous.refine's first pass over the N1 = N - 1 intervals of a plan: robot r's bound
 * over the whole interval k, lb = 0.5 * ((m[r, k] + m[r, k + 1]) - (rob[r, k] + f[k])) with
 * f[k] = max(max_r rob[r, k], obj[k]) (numpy's maximum, over the robots in their order:
 * a NaN wins), is below thr while the robot is clear at both ends (m >= thr): the
 * interval is open. The open intervals' indices into idx (N1,) in order; returns their
 * count (IF_EBAD: bad sizes). rob (n_r, N1), obj (N1,), m (n_r, N) each robot's smallest
 * distance at the samples (row stride ms doubles). The same operations as refine's numpy
 * on every interval, so the same intervals (its later passes take only these). */
INLINE double max_nan(double a, double b) { return (a >= b || a != a) ? a : b; }

COOPSIM_KERNEL int64_t coopsim_interf_open_intervals(int64_t N1, int32_t n_r, const double *rob,
                                                     const double *obj, const double *m,
                                                     int64_t ms, double thr, int64_t *idx)
{
    if (N1 < 0 || n_r < 0 || (n_r > 1 && ms < N1 + 1)) return IF_EBAD;
    int64_t cnt = 0;
    if (n_r == 0) return 0;
    enum { CH = 256 };
    double f[CH];
    uint8_t flag[CH];
    for (int64_t k0 = 0; k0 < N1; k0 += CH) {  /* a chunk's flags, then its indices */
        const int c = (int)(N1 - k0 < CH ? N1 - k0 : CH);
        /* the fastest body per interval: the robots in their order, then the object */
        const double *r0 = rob + k0, *ob = obj + k0;
#pragma omp simd
        for (int s = 0; s < c; ++s) f[s] = r0[s], flag[s] = 0;
        for (int32_t r = 1; r < n_r; ++r) {
            const double *rr = rob + (int64_t)r * N1 + k0;
#pragma omp simd
            for (int s = 0; s < c; ++s) f[s] = max_nan(f[s], rr[s]);
        }
#pragma omp simd
        for (int s = 0; s < c; ++s) f[s] = max_nan(f[s], ob[s]);
        for (int32_t r = 0; r < n_r; ++r) {
            const double *rr = rob + (int64_t)r * N1 + k0, *mr = m + (int64_t)r * ms + k0;
#pragma omp simd
            for (int s = 0; s < c; ++s) {
                const double ma = mr[s], mb = mr[s + 1];
                const double lb = 0.5 * ((ma + mb) - (rr[s] + f[s]));
                flag[s] |= (uint8_t)((lb < thr) & (ma >= thr) & (mb >= thr));
            }
        }
        for (int s = 0; s < c; ++s) {
            idx[cnt] = k0 + s;
            cnt += flag[s];
        }
    }
    return cnt;
}

/* The object's quantities per sample or interval, each once: the object motion's step and
 * cosine, a box object's floor distance, the rest flag; the kernels below run them over
 * a plan's poses one kind at a time, or all in one pass (coopsim_interf_object_pass). */

/* continuous.object_motion's parts of the interval from pose A to pose B (row-major
 * 4 x 4): the origin's step |p(B) - p(A)| and the cosine of the rotation between the two
 * orientations, clip((trace(R(A)^T R(B)) - 1) / 2, -1, 1), summed in numpy's order */
INLINE void object_step(const double *A, const double *B, double *dp, double *cs)
{
    const double v0 = B[3] - A[3], v1 = B[7] - A[7], v2 = B[11] - A[11];
    *dp = sqrt((v0 * v0 + v1 * v1) + v2 * v2);
    double tr = 0.0;
    for (int i = 0; i < 3; ++i) {
        double s = A[i] * B[i];
        s += A[4 + i] * B[4 + i];
        s += A[8 + i] * B[8 + i];
        tr = i == 0 ? s : tr + s;
    }
    *cs = mn2(mx2((tr - 1.0) / 2.0, -1.0), 1.0);
}

/* blocks._object_floor of a box object (half extents h) at pose Y above the floor z =
 * floor_z: solids.box_plane_distance, its lowest corner's height o_z - sum_j h_j |R_zj|
 * (the same operations in the same order: ((|R20| h0 + |R21| h1) + |R22| h2), subtracted
 * from o_z, then floor_z), and blocks._resting: inf where the object rests and the
 * distance is >= 0 (a NaN stays NaN, as numpy's where) */
INLINE double box_floor(const double *Y, const double *h, double floor_z, int rest)
{
    const double s = (fabs(Y[8]) * h[0] + fabs(Y[9]) * h[1]) + fabs(Y[10]) * h[2];
    const double d = (Y[11] - s) - floor_z;
    return (rest && d >= 0.0) ? INFINITY : d;
}

/* check.py's object at rest: 1 where every entry of pose Y is within tol of pose f or
 * of pose e; every entry compared (no early exit: the 16 entries side by side in vector
 * lanes); a NaN entry is off both, as in numpy */
INLINE uint8_t at_rest(const double *Y, const double *f, const double *e, double tol)
{
    int a = 1, b = 1;
#pragma omp simd reduction(&: a, b)
    for (int j = 0; j < 16; ++j) {
        a &= fabs(Y[j] - f[j]) <= tol;
        b &= fabs(Y[j] - e[j]) <= tol;
    }
    return (uint8_t)(a | b);
}

/* object_step of the intervals k -> k + 1 of the poses X (N, 4, 4); dp, cs (N - 1,) */
COOPSIM_KERNEL int coopsim_interf_object_motion(int64_t N, const double *X, double *dp,
                                                double *cs)
{
    if (N < 0) return IF_EBAD;
    for (int64_t k = 0; k + 1 < N; ++k)
        object_step(X + 16 * k, X + 16 * (k + 1), dp + k, cs + k);
    return IF_OK;
}

/* box_floor at every pose of X (N, 4, 4), rest[k] (NULL: none) the rest flags; out (N,) */
COOPSIM_KERNEL int coopsim_interf_box_floor(int64_t N, const double *X, const double *h,
                                            double floor_z, const uint8_t *rest, double *out)
{
    if (N < 0) return IF_EBAD;
    const double hh[3] = {h[0], h[1], h[2]};
#pragma omp simd
    for (int64_t k = 0; k < N; ++k)
        out[k] = box_floor(X + 16 * k, hh, floor_z, rest && rest[k]);
    return IF_OK;
}

/* at_rest of every pose of X (N, 4, 4) against the poses F and E (each (4, 4); NULL: the
 * first and the last of X: the plan's poses, or a part of them with the plan's two ends
 * given); out (N,) */
COOPSIM_KERNEL int coopsim_interf_rest(int64_t N, const double *X, const double *F,
                                       const double *E, double tol, uint8_t *out)
{
    if (N < 0) return IF_EBAD;
    if (N == 0) return IF_OK;
    if (!F) F = X;
    if (!E) E = X + 16 * (N - 1);
    double f[16], e[16];
    memcpy(f, F, sizeof f);
    memcpy(e, E, sizeof e);
    for (int64_t k = 0; k < N; ++k) out[k] = at_rest(X + 16 * k, f, e, tol);
    return IF_OK;
}

/* The three above in one pass over the poses (each read once, not once per kernel): for
 * k < n the rest flag rest[k] against F and E (each (4, 4), given) and, when h is given
 * (a box object), given[k] = box_floor with that flag; for k < n1 the step and cosine of
 * the interval k -> k + 1 into dp[k], cs[k] (X holds n1 + 1 poses or more: the interval
 * from a block's last sample reads the next block's first). The same bits as the three
 * kernels. */
COOPSIM_KERNEL int coopsim_interf_object_pass(int64_t n, int64_t n1, const double *X,
                                              const double *F, const double *E, double tol,
                                              uint8_t *rest, double *dp, double *cs,
                                              const double *h, double floor_z, double *given)
{
    if (n < 0 || n1 < 0 || n1 > n || !F || !E || (h && !given)) return IF_EBAD;
    double f[16], e[16];
    memcpy(f, F, sizeof f);
    memcpy(e, E, sizeof e);
    const double hh[3] = {h ? h[0] : 0.0, h ? h[1] : 0.0, h ? h[2] : 0.0};
    for (int64_t k = 0; k < n; ++k) {
        const double *Y = X + 16 * k;
        const uint8_t r = at_rest(Y, f, e, tol);
        rest[k] = r;
        if (h) given[k] = box_floor(Y, hh, floor_z, r);
        if (k < n1) object_step(Y, Y + 16, dp + k, cs + k);
    }
    return IF_OK;
}
