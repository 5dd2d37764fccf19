/* Numerical IK of any arm, damped least squares (Levenberg-Marquardt), the whole
 * iteration of each pose in C.
 *
 * The compiled twin of coopsim.robots.ik_numeric._solve_batch_numpy (read that first: this
 * file follows it step for step). Per pose and iteration:
 *
 *     (J^T J + lambda^2 I) dq = J^T e,     q <- clip(wrap(q + dq))
 *
 * with e the task error (position, rotation vector; masked) and J the geometric Jacobian
 * of the tool point (rows masked the same way). A step is kept only if it lowers |e|^2;
 * lambda then shrinks by 3 (floor 1e-12), else grows by 4; a pose stops when it meets
 * tol in position and rotation, after max_iter iterations, or when lambda passes
 * max_damping (stalled). Joints that the step would push out through a limit (revolute
 * joints with a range of a full turn or more excepted) are taken out and the step is
 * solved again for the others, once, as in the numpy code.
 *
 * The arm is given as the FK kernels take it (fk.c): a DH table (FK_ROWS, n) or a general
 * chain (n, CH_STRIDE); the chain walk here is the same sequence of operations per pose
 * (scalar, with libm's cos / sin: poses are independent and each iterates its own number
 * of times, so there is nothing to vectorise across them without masking most lanes).
 * Terms fk.c and the numpy kernel skip (a = 0, d = 0, exact twists of 0 and +-90 deg)
 * are kept: adding and multiplying by their exact zeros and ones changes no value.
 *
 * The rotation error is scipy's Rotation.from_matrix(R_t R^T).as_rotvec(): the
 * quaternion by the largest of trace and diagonal, normalised, sign made w >= 0, angle
 * 2 atan2(|v|, w), scale angle / sin(angle / 2) (Taylor series below 1e-3 rad). (scipy
 * first projects a matrix that is not orthogonal to 1e-12 onto the nearest rotation; R_t
 * R^T is orthogonal to rounding for any valid target, so that step is not repeated.)
 * The linear system is solved by Cholesky (it is symmetric positive definite for
 * lambda > 0); where that fails in floating point, by the eigen-decomposition
 * pseudo-inverse with the numpy code's cut-off (rcond 1e-12), and no step where even that
 * is not finite.
 */
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include "simd_math.h"

#define DLS_MAX_JOINTS 32

/* the FK kernels' tables (fk.c) */
enum { FK_THETA, FK_D, FK_A, FK_CA, FK_SA, FK_CT, FK_ST, FK_REV, FK_ROWS };
#define CH_STRIDE 16
#define CH_REV 12

enum { DLS_OK = 0, DLS_EBADN = -2, DLS_EBADMASK = -3 };
enum { MASK_FULL = 0, MASK_POS_AXIS = 1, MASK_POS = 2 };

static const double TWO_PI = 2.0 * 3.141592653589793;

/* A frame: x, y, z axes and origin p, component c * 3 + r (as fk.c's frame_t). */
typedef struct {
    double v[12];
} frame1_t;

typedef struct {
    int n, modified, mask;
    const double *dh, *ch, *Xb, *Xt;
    const double *qmin, *qmax;
    int rev[DLS_MAX_JOINTS];
    int free_turn[DLS_MAX_JOINTS];   /* revolute with a full turn of range: never pinned */
} arm_t;

/* ---- the chain walk (one pose) --------------------------------------------------- */

static inline void dh_step(const frame1_t *in, frame1_t *out, const arm_t *a, int i,
                           double qi)
{
    const int n = a->n;
    const double *dh = a->dh;
    double c, s, di;
    if (a->rev[i]) {
        const double th = qi + dh[FK_THETA * n + i];
        c = cos(th);
        s = sin(th);
        di = dh[FK_D * n + i];
    } else {
        c = dh[FK_CT * n + i];
        s = dh[FK_ST * n + i];
        di = qi + dh[FK_D * n + i];
    }
    const double ai = dh[FK_A * n + i], ca = dh[FK_CA * n + i], sa = dh[FK_SA * n + i];
    const double *x = in->v, *y = in->v + 3, *z = in->v + 6, *p = in->v + 9;
    double *xo = out->v, *yo = out->v + 3, *zo = out->v + 6, *po = out->v + 9;
    double t[12];
    if (!a->modified) {     /* Rz(theta) Tz(d) Tx(a) Rx(alpha) */
        for (int r = 0; r < 3; ++r) {
            const double xn = c * x[r] + s * y[r];
            const double yr = c * y[r] - s * x[r];
            t[9 + r] = (p[r] + di * z[r]) + ai * xn;
            t[r] = xn;
            t[3 + r] = ca * yr + sa * z[r];
            t[6 + r] = ca * z[r] - sa * yr;
        }
    } else {                /* Rx(alpha_{i-1}) Tx(a_{i-1}) Rz(theta_i) Tz(d_i) */
        for (int r = 0; r < 3; ++r) {
            const double ya = ca * y[r] + sa * z[r];
            const double zn = ca * z[r] - sa * y[r];
            t[r] = c * x[r] + s * ya;
            t[3 + r] = c * ya - s * x[r];
            t[6 + r] = zn;
            t[9 + r] = (p[r] + ai * x[r]) + di * zn;
        }
    }
    for (int k = 0; k < 3; ++k) xo[k] = t[k], yo[k] = t[3 + k], zo[k] = t[6 + k];
    for (int k = 0; k < 3; ++k) po[k] = t[9 + k];
}

/* general chain: out <- in Rz(q) T_i (revolute) or in Tz(q) T_i (prismatic) */
static inline void chain_step(const frame1_t *in, frame1_t *out, const arm_t *a, int i,
                              double qi)
{
    const double *t = a->ch + (ptrdiff_t)i * CH_STRIDE;
    double x[3], y[3], z[3], p[3];
    if (a->rev[i]) {
        const double c = cos(qi), s = sin(qi);
        for (int r = 0; r < 3; ++r) {
            x[r] = c * in->v[r] + s * in->v[3 + r];
            y[r] = c * in->v[3 + r] - s * in->v[r];
            z[r] = in->v[6 + r];
            p[r] = in->v[9 + r];
        }
    } else {
        for (int r = 0; r < 3; ++r) {
            x[r] = in->v[r], y[r] = in->v[3 + r], z[r] = in->v[6 + r];
            p[r] = in->v[9 + r] + qi * z[r];
        }
    }
    for (int r = 0; r < 3; ++r) {
        out->v[r] = (t[0] * x[r] + t[4] * y[r]) + t[8] * z[r];
        out->v[3 + r] = (t[1] * x[r] + t[5] * y[r]) + t[9] * z[r];
        out->v[6 + r] = (t[2] * x[r] + t[6] * y[r]) + t[10] * z[r];
        out->v[9 + r] = ((p[r] + t[3] * x[r]) + t[7] * y[r]) + t[11] * z[r];
    }
}

/* ---- task error and masked Jacobian ------------------------------------------------ */

/* rotation vector of the rotation matrix M (row-major 3 x 3), as scipy computes it */
static inline void rotvec(const double M[9], double w[3])
{
    const double tr = M[0] + M[4] + M[8];
    const double dec[4] = {M[0], M[4], M[8], tr};
    int ch = 0;
    for (int k = 1; k < 4; ++k)
        if (dec[k] > dec[ch]) ch = k;      /* argmax: the first of equal values */
    double qv[4];
    if (ch != 3) {
        const int i = ch, j = (i + 1) % 3, k = (j + 1) % 3;
        qv[i] = 1.0 - tr + 2.0 * M[i * 4];
        qv[j] = M[j * 3 + i] + M[i * 3 + j];
        qv[k] = M[k * 3 + i] + M[i * 3 + k];
        qv[3] = M[k * 3 + j] - M[j * 3 + k];
    } else {
        qv[0] = M[7] - M[5];
        qv[1] = M[2] - M[6];
        qv[2] = M[3] - M[1];
        qv[3] = 1.0 + tr;
    }
    const double nq = sqrt(qv[0] * qv[0] + qv[1] * qv[1] + qv[2] * qv[2] + qv[3] * qv[3]);
    double sg = 1.0 / nq;
    if (qv[3] < 0.0) sg = -sg;
    const double v0 = qv[0] * sg, v1 = qv[1] * sg, v2 = qv[2] * sg, qw = qv[3] * sg;
    const double an = sqrt(v0 * v0 + v1 * v1 + v2 * v2);
    const double angle = 2.0 * atan2(an, qw);
    const double a2 = angle * angle;
    const double scale = angle <= 1e-3 ? 2.0 + a2 / 12.0 + 7.0 * a2 * a2 / 2880.0
                                       : angle / sin(angle / 2.0);
    w[0] = scale * v0, w[1] = scale * v1, w[2] = scale * v2;
}

/* Walk the chain at q; the task error e (6), its norms, and the masked Jacobian J
 * (6 x n, row-major) against the target Xt (4 x 4, row-major). */
static void evaluate(const arm_t *a, const double *q, const double *X_t, double e[6],
                     double *pos, double *rot, double *J)
{
    const int n = a->n;
    frame1_t F[DLS_MAX_JOINTS + 1];
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 3; ++r) F[0].v[c * 3 + r] = a->Xb[r * 4 + c];
    for (int i = 0; i < n; ++i) {
        if (a->ch)
            chain_step(F + i, F + i + 1, a, i, q[i]);
        else
            dh_step(F + i, F + i + 1, a, i, q[i]);
    }
    /* the tool: point p + R t, axes R T[:3, :3] (R's columns are x, y, z) */
    const double *Fn = F[n].v, *T = a->Xt;
    double pt[3], Rt[9];     /* Rt row-major */
    for (int r = 0; r < 3; ++r) {
        pt[r] = Fn[9 + r] + ((Fn[r] * T[3] + Fn[3 + r] * T[7]) + Fn[6 + r] * T[11]);
        for (int c = 0; c < 3; ++c)
            Rt[r * 3 + c] = (Fn[r] * T[c] + Fn[3 + r] * T[4 + c]) + Fn[6 + r] * T[8 + c];
    }
    for (int r = 0; r < 3; ++r) e[r] = X_t[r * 4 + 3] - pt[r];
    if (a->mask == MASK_FULL) {
        double M[9];         /* R_target R^T */
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c)
                M[r * 3 + c] = (X_t[r * 4] * Rt[c * 3] + X_t[r * 4 + 1] * Rt[c * 3 + 1])
                               + X_t[r * 4 + 2] * Rt[c * 3 + 2];
        rotvec(M, e + 3);
    } else if (a->mask == MASK_POS_AXIS) {
        const double z0 = Rt[2], z1 = Rt[5], z2 = Rt[8];
        const double t0 = X_t[2], t1 = X_t[6], t2 = X_t[10];
        const double c0 = z1 * t2 - z2 * t1, c1 = z2 * t0 - z0 * t2, c2 = z0 * t1 - z1 * t0;
        const double s = sqrt(c0 * c0 + c1 * c1 + c2 * c2);
        const double ang = atan2(s, (z0 * t0 + z1 * t1) + z2 * t2);
        if (s > 1e-300)
            e[3] = c0 / s * ang, e[4] = c1 / s * ang, e[5] = c2 / s * ang;
        else        /* opposite axes: turn about any perpendicular (the tool's x) */
            e[3] = Rt[0] * ang, e[4] = Rt[3] * ang, e[5] = Rt[6] * ang;
    } else {
        e[3] = e[4] = e[5] = 0.0;
    }
    *pos = sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
    *rot = sqrt(e[3] * e[3] + e[4] * e[4] + e[5] * e[5]);

    /* Jacobian columns: [z x (p_tool - o); z] (revolute) or [z; 0] (prismatic), about
     * z of frame i (standard DH, chains) or frame i + 1 (modified DH) */
    for (int i = 0; i < n; ++i) {
        const double *f = F[a->modified && !a->ch ? i + 1 : i].v;
        const double *z = f + 6, *o = f + 9;
        if (a->rev[i]) {
            const double r0 = pt[0] - o[0], r1 = pt[1] - o[1], r2 = pt[2] - o[2];
            J[0 * n + i] = z[1] * r2 - z[2] * r1;
            J[1 * n + i] = z[2] * r0 - z[0] * r2;
            J[2 * n + i] = z[0] * r1 - z[1] * r0;
            J[3 * n + i] = z[0], J[4 * n + i] = z[1], J[5 * n + i] = z[2];
        } else {
            J[0 * n + i] = z[0], J[1 * n + i] = z[1], J[2 * n + i] = z[2];
            J[3 * n + i] = J[4 * n + i] = J[5 * n + i] = 0.0;
        }
    }
    if (a->mask == MASK_POS) {
        for (int k = 3 * n; k < 6 * n; ++k) J[k] = 0.0;
    } else if (a->mask == MASK_POS_AXIS) {
        /* the angular velocity about the tool axis does not move the axis */
        const double z0 = Rt[2], z1 = Rt[5], z2 = Rt[8];
        for (int i = 0; i < n; ++i) {
            const double w = (z0 * J[3 * n + i] + z1 * J[4 * n + i]) + z2 * J[5 * n + i];
            J[3 * n + i] -= z0 * w;
            J[4 * n + i] -= z1 * w;
            J[5 * n + i] -= z2 * w;
        }
    }
}

/* ---- the damped normal equations ----------------------------------------------------- */

/* pseudo-inverse solve of the symmetric A (n x n, destroyed) by Jacobi eigenvalues:
 * x = V diag(1 / l, |l| > rcond max |l|) V^T g */
static void pinv_solve(int n, double *A, const double *g, double *x)
{
    double V[DLS_MAX_JOINTS * DLS_MAX_JOINTS];
    for (int i = 0; i < n * n; ++i) V[i] = 0.0;
    for (int i = 0; i < n; ++i) V[i * n + i] = 1.0;
    for (int sweep = 0; sweep < 60; ++sweep) {
        double off = 0.0, diag = 0.0;
        for (int i = 0; i < n; ++i) {
            diag += A[i * n + i] * A[i * n + i];
            for (int j = i + 1; j < n; ++j) off += A[i * n + j] * A[i * n + j];
        }
        if (!(off > 1e-32 * diag)) break;
        for (int p = 0; p < n; ++p)
            for (int r = p + 1; r < n; ++r) {
                const double apr = A[p * n + r];
                if (apr == 0.0) continue;
                const double th = (A[r * n + r] - A[p * n + p]) / (2.0 * apr);
                const double t = (th >= 0.0 ? 1.0 : -1.0) / (fabs(th) + sqrt(th * th + 1.0));
                const double c = 1.0 / sqrt(t * t + 1.0), s = t * c;
                for (int k = 0; k < n; ++k) {     /* columns p, r */
                    const double akp = A[k * n + p], akr = A[k * n + r];
                    A[k * n + p] = c * akp - s * akr;
                    A[k * n + r] = s * akp + c * akr;
                }
                for (int k = 0; k < n; ++k) {     /* rows p, r */
                    const double apk = A[p * n + k], ark = A[r * n + k];
                    A[p * n + k] = c * apk - s * ark;
                    A[r * n + k] = s * apk + c * ark;
                }
                for (int k = 0; k < n; ++k) {
                    const double vkp = V[k * n + p], vkr = V[k * n + r];
                    V[k * n + p] = c * vkp - s * vkr;
                    V[k * n + r] = s * vkp + c * vkr;
                }
            }
    }
    double big = 0.0;
    for (int i = 0; i < n; ++i) big = fmax(big, fabs(A[i * n + i]));
    for (int i = 0; i < n; ++i) x[i] = 0.0;
    for (int j = 0; j < n; ++j) {
        const double l = A[j * n + j];
        if (!(fabs(l) > 1e-12 * big)) continue;
        double vg = 0.0;
        for (int k = 0; k < n; ++k) vg += V[k * n + j] * g[k];
        vg /= l;
        for (int k = 0; k < n; ++k) x[k] += V[k * n + j] * vg;
    }
    for (int i = 0; i < n; ++i)
        if (!isfinite(x[i])) {
            for (int k = 0; k < n; ++k) x[k] = 0.0;
            return;
        }
}

/* dq = (J_s^T J_s + lam^2 I)^-1 J_s^T e, J_s = J with the columns `skip` zeroed */
static void dls_step(int n, const double *J, const double e[6], double lam, const int *skip,
                     double *dq)
{
    double A[DLS_MAX_JOINTS * DLS_MAX_JOINTS], g[DLS_MAX_JOINTS];
    const double l2 = lam * lam;
    for (int i = 0; i < n; ++i) {
        double gi = 0.0;
        if (!skip || !skip[i])
            for (int r = 0; r < 6; ++r) gi += J[r * n + i] * e[r];
        g[i] = gi;
        for (int j = 0; j <= i; ++j) {
            double s = 0.0;
            if (!skip || (!skip[i] && !skip[j]))
                for (int r = 0; r < 6; ++r) s += J[r * n + i] * J[r * n + j];
            A[i * n + j] = A[j * n + i] = s;
        }
        A[i * n + i] += l2;
    }
    /* Cholesky A = L L^T in a copy (the pseudo-inverse needs A again if it fails) */
    double L[DLS_MAX_JOINTS * DLS_MAX_JOINTS];
    int ok = 1;
    for (int j = 0; j < n && ok; ++j) {
        double d = A[j * n + j];
        for (int k = 0; k < j; ++k) d -= L[j * n + k] * L[j * n + k];
        if (!(d > 0.0) || !isfinite(d)) {
            ok = 0;
            break;
        }
        const double ljj = sqrt(d);
        L[j * n + j] = ljj;
        for (int i = j + 1; i < n; ++i) {
            double s = A[i * n + j];
            for (int k = 0; k < j; ++k) s -= L[i * n + k] * L[j * n + k];
            L[i * n + j] = s / ljj;
        }
    }
    if (ok) {
        double y[DLS_MAX_JOINTS];
        for (int i = 0; i < n; ++i) {
            double s = g[i];
            for (int k = 0; k < i; ++k) s -= L[i * n + k] * y[k];
            y[i] = s / L[i * n + i];
        }
        for (int i = n - 1; i >= 0; --i) {
            double s = y[i];
            for (int k = i + 1; k < n; ++k) s -= L[k * n + i] * dq[k];
            dq[i] = s / L[i * n + i];
        }
        for (int i = 0; i < n; ++i)
            if (!isfinite(dq[i])) ok = 0;
    }
    if (!ok) pinv_solve(n, A, g, dq);
}

/* ik_common.wrap_into_limits (no reference) and then np.clip into the limits */
static inline double wrap_clip(const arm_t *a, int i, double q)
{
    const double lo = a->qmin[i], hi = a->qmax[i];
    if (a->rev[i]) {
        const double up = q + TWO_PI, down = q - TWO_PI;
        if (q < lo && up <= hi)
            q = up;
        else if (q > hi && down >= lo)
            q = down;
    }
    return fmin(fmax(q, lo), hi);
}

/* ---- one pose -------------------------------------------------------------------------- */

static void solve_one(const arm_t *a, const double *X_t, const double *q0, double tol,
                      int64_t max_iter, double damping, double max_damping, double *q,
                      double *pos_out, double *rot_out, uint8_t *conv_out, int64_t *it_out)
{
    const int n = a->n;
    double J[6 * DLS_MAX_JOINTS], Jt[6 * DLS_MAX_JOINTS], e[6], et[6];
    double dq[DLS_MAX_JOINTS], qt[DLS_MAX_JOINTS];
    int pinned[DLS_MAX_JOINTS];
    double pos, rot, pos_t, rot_t;
    for (int i = 0; i < n; ++i) q[i] = wrap_clip(a, i, q0[i]);
    evaluate(a, q, X_t, e, &pos, &rot, J);
    double lam = damping;
    int64_t it = 0;
    int conv = pos <= tol && rot <= tol;
    for (int64_t t = 0; t < max_iter && !conv; ++t) {
        dls_step(n, J, e, lam, NULL, dq);
        int any = 0;
        for (int i = 0; i < n; ++i) {
            pinned[i] = ((q[i] <= a->qmin[i] && dq[i] < 0.0)
                         || (q[i] >= a->qmax[i] && dq[i] > 0.0)) && !a->free_turn[i];
            any |= pinned[i];
        }
        if (any) dls_step(n, J, e, lam, pinned, dq);
        for (int i = 0; i < n; ++i) qt[i] = wrap_clip(a, i, q[i] + dq[i]);
        evaluate(a, qt, X_t, et, &pos_t, &rot_t, Jt);
        double c_old = 0.0, c_new = 0.0;
        for (int r = 0; r < 6; ++r) c_old += e[r] * e[r], c_new += et[r] * et[r];
        if (c_new < c_old) {
            memcpy(q, qt, sizeof(double) * n);
            memcpy(e, et, sizeof e);
            memcpy(J, Jt, sizeof(double) * 6 * n);
            pos = pos_t, rot = rot_t;
            lam = fmax(lam / 3.0, 1e-12);
        } else {
            lam = lam * 4.0;
        }
        ++it;
        conv = pos <= tol && rot <= tol;
        if (lam > max_damping) break;       /* stalled */
    }
    *pos_out = pos, *rot_out = rot, *conv_out = (uint8_t)conv, *it_out = it;
}

/* ---- the exported kernel ----------------------------------------------------------------- */

/* N poses X_t (N, 4, 4), seeds q0 (N, n); the arm as a DH table dh (FK_ROWS, n) with
 * `modified`, or (dh NULL) a general chain ch (n, CH_STRIDE); X_base, X_tool (4, 4);
 * limits q_min, q_max (n); mask 0 full, 1 position + axis, 2 position. Out: q (N, n),
 * pos, rot (N) errors, conv (N, 0 / 1), iters (N). Returns 0, or a negative code. */
COOPSIM_KERNEL int coopsim_ik_dls(int64_t N, int32_t n, const double *X_t, const double *q0,
                                  const double *dh, const double *ch, int32_t modified,
                                  const double *X_base, const double *X_tool,
                                  const double *q_min, const double *q_max, int32_t mask,
                                  double tol, int64_t max_iter, double damping,
                                  double max_damping, double *q, double *pos, double *rot,
                                  uint8_t *conv, int64_t *iters)
{
    if (n < 1 || n > DLS_MAX_JOINTS || (!dh && !ch)) return DLS_EBADN;
    if (mask < MASK_FULL || mask > MASK_POS) return DLS_EBADMASK;
    arm_t a;
    a.n = n, a.modified = modified != 0, a.mask = mask;
    a.dh = dh, a.ch = dh ? NULL : ch, a.Xb = X_base, a.Xt = X_tool;
    a.qmin = q_min, a.qmax = q_max;
    for (int i = 0; i < n; ++i) {
        a.rev[i] = dh ? dh[FK_REV * n + i] != 0.0 : ch[(ptrdiff_t)i * CH_STRIDE + CH_REV] != 0.0;
        a.free_turn[i] = a.rev[i] && q_max[i] - q_min[i] >= TWO_PI;
    }
    for (int64_t k = 0; k < N; ++k)
        solve_one(&a, X_t + 16 * k, q0 + (ptrdiff_t)n * k, tol, max_iter, damping,
                  max_damping, q + (ptrdiff_t)n * k, pos + k, rot + k, conv + k, iters + k);
    return DLS_OK;
}
