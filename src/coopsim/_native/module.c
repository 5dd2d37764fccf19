/* The compiled kernels of coopsim as one shared library.
 *
 * The kernels are plain C functions on arrays (see fk.c, rhino_ik.c) called through
 * ctypes from coopsim._native; this file only makes the library importable as a
 * Python extension module, so that setuptools builds and installs it with the package.
 */
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include <math.h>
#include <stdint.h>
#include <string.h>

/* Version of the kernels' calling conventions; coopsim._native refuses a library whose
 * number differs from its own (a stale build). Raise it when a signature changes. */
int coopsim_native_abi(void) { return 9; }

/* addr(a): the address of a C-contiguous buffer's data (a numpy array's), for the
 * kernels' pointer arguments: coopsim._native.ptr, about ten times cheaper than numpy's
 * a.ctypes.data (a kernel call passes a dozen of them). ValueError when `a` is not
 * C-contiguous. */
static PyObject *kernels_addr(PyObject *self, PyObject *a)
{
    (void)self;
    Py_buffer v;
    if (PyObject_GetBuffer(a, &v, PyBUF_C_CONTIGUOUS) < 0) {
        if (PyErr_ExceptionMatches(PyExc_ValueError) || PyErr_ExceptionMatches(PyExc_BufferError)) {
            PyErr_Clear();
            PyErr_SetString(PyExc_ValueError, "native kernels need C-contiguous arrays");
        }
        return NULL;
    }
    void *p = v.buf;
    PyBuffer_Release(&v);
    return PyLong_FromVoidPtr(p);
}

/* fk_one(spec, q, X) and jacobian_one(spec, q, J): one configuration's tool pose X (16
 * float64) or geometric Jacobian J (6 n float64), coopsim_fk / coopsim_chain_fk or
 * coopsim_fk_jacobian / coopsim_chain_fk_jacobian with N = 1 on q (C-contiguous float64,
 * n values), written into the caller's C-contiguous writable array; the model's tables
 * described by spec (bytes of one_spec_t, packed once per model by
 * coopsim.robots.kinematics, whose entry keeps their arrays alive). Through ctypes with
 * prepared arguments the call took about 0.9 us of a 3.3 us FK, copying q in and out of
 * shared buffers (which needed a lock) 0.7 more; here the buffers are the caller's.
 * Return the kernel's status, or ONE_NOT_FINITE when the sum of q's values (in order, as
 * Python's sum of floats) is not finite (NaN, infinity, or beyond 1e308: the caller
 * names the entry). */
typedef struct {
    int64_t chain, n, modified, rot_tool;
    const double *table, *X_base, *X_tool;      /* X_tool NULL: the identity (FK only) */
} one_spec_t;

#define ONE_NOT_FINITE 1000

int coopsim_fk(int64_t N, int32_t n, const double *q, const double *dh,
               const double *X_base, int32_t modified, const double *X_tool, double *X);
int coopsim_chain_fk(int64_t N, int32_t n, const double *q, const double *ch,
                     const double *X_base, const double *X_tool, double *X);
int coopsim_fk_jacobian(int64_t N, int32_t n, const double *q, const double *dh,
                        const double *X_base, int32_t modified, const double *X_tool,
                        int32_t rot_tool, double *X, double *J, double *F);
int coopsim_chain_fk_jacobian(int64_t N, int32_t n, const double *q, const double *ch,
                              const double *X_base, const double *X_tool, int32_t rot_tool,
                              double *X, double *J, double *F);

static PyObject *one_call(PyObject *const *args, Py_ssize_t nargs, int jac)
{
    if (nargs != 3) {
        PyErr_SetString(PyExc_TypeError, "takes 3 arguments: (spec, q, out)");
        return NULL;
    }
    char *sp;
    Py_ssize_t sl;
    if (PyBytes_AsStringAndSize(args[0], &sp, &sl) < 0) return NULL;
    one_spec_t s;
    if (sl != (Py_ssize_t)sizeof s) {
        PyErr_SetString(PyExc_ValueError, "not a one-configuration spec");
        return NULL;
    }
    memcpy(&s, sp, sizeof s);
    if (s.n < 1 || s.n > 64 || !s.table || !s.X_base || (jac && !s.X_tool)) {
        PyErr_SetString(PyExc_ValueError, "not a one-configuration spec");
        return NULL;
    }
    Py_buffer qb, ob;
    if (PyObject_GetBuffer(args[1], &qb, PyBUF_C_CONTIGUOUS | PyBUF_FORMAT) < 0) return NULL;
    if (qb.len != (Py_ssize_t)(s.n * (int64_t)sizeof(double)) || qb.itemsize != sizeof(double)
            || (qb.format && strcmp(qb.format, "d") != 0)) {
        PyBuffer_Release(&qb);
        PyErr_SetString(PyExc_ValueError, "q must be n float64 values");
        return NULL;
    }
    if (PyObject_GetBuffer(args[2], &ob, PyBUF_C_CONTIGUOUS | PyBUF_WRITABLE | PyBUF_FORMAT)
            < 0) {
        PyBuffer_Release(&qb);
        return NULL;
    }
    const int64_t want = jac ? 6 * s.n : 16;
    if (ob.len != (Py_ssize_t)(want * (int64_t)sizeof(double)) || ob.itemsize != sizeof(double)
            || (ob.format && strcmp(ob.format, "d") != 0)) {
        PyBuffer_Release(&qb);
        PyBuffer_Release(&ob);
        PyErr_SetString(PyExc_ValueError, "the output must be writable float64 values of "
                                          "the result's size");
        return NULL;
    }
    const double *q = (const double *)qb.buf;
    double *out = (double *)ob.buf;
    double sum = 0.0;
    for (int64_t i = 0; i < s.n; ++i) sum += q[i];
    const int32_t n = (int32_t)s.n, rot = (int32_t)(s.rot_tool != 0);
    int rc;
    double X[16];                 /* the Jacobian kernels' tool pose, not returned */
    if (!isfinite(sum))
        rc = ONE_NOT_FINITE;
    else if (jac)
        rc = s.chain ? coopsim_chain_fk_jacobian(1, n, q, s.table, s.X_base, s.X_tool, rot, X,
                                                 out, NULL)
                     : coopsim_fk_jacobian(1, n, q, s.table, s.X_base, (int32_t)s.modified,
                                           s.X_tool, rot, X, out, NULL);
    else
        rc = s.chain ? coopsim_chain_fk(1, n, q, s.table, s.X_base, s.X_tool, out)
                     : coopsim_fk(1, n, q, s.table, s.X_base, (int32_t)s.modified, s.X_tool,
                                  out);
    PyBuffer_Release(&qb);
    PyBuffer_Release(&ob);
    return PyLong_FromLong(rc);
}

static PyObject *kernels_fk_one(PyObject *self, PyObject *const *args, Py_ssize_t nargs)
{
    (void)self;
    return one_call(args, nargs, 0);
}

static PyObject *kernels_jacobian_one(PyObject *self, PyObject *const *args,
                                      Py_ssize_t nargs)
{
    (void)self;
    return one_call(args, nargs, 1);
}

static PyMethodDef kernels_methods[] = {
    {"addr", kernels_addr, METH_O, "Address of a C-contiguous buffer's data."},
    {"fk_one", (PyCFunction)(void (*)(void))kernels_fk_one, METH_FASTCALL,
     "One configuration's tool pose: fk_one(spec, q, X) -> status."},
    {"jacobian_one", (PyCFunction)(void (*)(void))kernels_jacobian_one, METH_FASTCALL,
     "One configuration's geometric Jacobian: jacobian_one(spec, q, J) -> status."},
    {NULL, NULL, 0, NULL},
};

static struct PyModuleDef kernels_module = {
    PyModuleDef_HEAD_INIT, "_kernels",
    "coopsim's compiled kernels (called through ctypes, see coopsim._native).", -1,
    kernels_methods,
};

PyMODINIT_FUNC PyInit__kernels(void) { return PyModule_Create(&kernels_module); }

/* --- interference (interf.c) ---------------------------------------------------------
 * The interference kernels' own argument version: coopsim.interference.native uses
 * coopsim_interf_block (and coopsim_interf_motion, coopsim_interf_object_motion,
 * coopsim_interf_rest, coopsim_interf_box_floor, coopsim_interf_open_intervals,
 * coopsim_interf_object_pass) only when this equals its INTERF_ABI
 * (the library's other kernels stay usable with an older or newer interference
 * kernel). */
int coopsim_interf_abi(void) { return 8; }
