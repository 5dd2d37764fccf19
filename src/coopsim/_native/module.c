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
int coopsim_native_abi(void) { return 8; }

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

/* fk_one(spec, q, X): one configuration's tool pose, coopsim_fk or coopsim_chain_fk
 * with N = 1 on q (C-contiguous float64 of n values) into X (C-contiguous, writable, 16
 * float64), the model's tables described by spec (bytes of one_spec_t, packed once per
 * model by coopsim.robots.kinematics: their arrays live as long as its entry). The
 * ctypes call with its prepared arguments took about 0.9 us of a 3.3 us call, copying
 * q in and out of shared buffers (which needed a lock) 0.7 more; here the buffers are
 * the caller's. Returns the kernel's status, FK_ONE_NOT_FINITE when the sum of q's
 * values (in order, as Python's sum of floats) is not finite (NaN, infinity, or beyond
 * 1e308: the caller names the entry). */
typedef struct {
    int64_t chain, n, modified;
    const double *table, *X_base, *X_tool;      /* X_tool NULL: the identity */
} one_spec_t;

#define FK_ONE_NOT_FINITE 1000

int coopsim_fk(int64_t N, int32_t n, const double *q, const double *dh,
               const double *X_base, int32_t modified, const double *X_tool, double *X);
int coopsim_chain_fk(int64_t N, int32_t n, const double *q, const double *ch,
                     const double *X_base, const double *X_tool, double *X);

static PyObject *kernels_fk_one(PyObject *self, PyObject *const *args, Py_ssize_t nargs)
{
    (void)self;
    if (nargs != 3) {
        PyErr_SetString(PyExc_TypeError, "fk_one(spec, q, X) takes 3 arguments");
        return NULL;
    }
    char *sp;
    Py_ssize_t sl;
    if (PyBytes_AsStringAndSize(args[0], &sp, &sl) < 0) return NULL;
    one_spec_t s;
    if (sl != (Py_ssize_t)sizeof s) {
        PyErr_SetString(PyExc_ValueError, "fk_one: not a one-configuration spec");
        return NULL;
    }
    memcpy(&s, sp, sizeof s);
    if (s.n < 1 || s.n > 64 || !s.table || !s.X_base) {
        PyErr_SetString(PyExc_ValueError, "fk_one: not a one-configuration spec");
        return NULL;
    }
    Py_buffer qb, xb;
    if (PyObject_GetBuffer(args[1], &qb, PyBUF_C_CONTIGUOUS | PyBUF_FORMAT) < 0) return NULL;
    if (qb.len != (Py_ssize_t)(s.n * (int64_t)sizeof(double)) || qb.itemsize != sizeof(double)
            || (qb.format && strcmp(qb.format, "d") != 0)) {
        PyBuffer_Release(&qb);
        PyErr_SetString(PyExc_ValueError, "fk_one: q must be n float64 values");
        return NULL;
    }
    if (PyObject_GetBuffer(args[2], &xb, PyBUF_C_CONTIGUOUS | PyBUF_WRITABLE | PyBUF_FORMAT)
            < 0) {
        PyBuffer_Release(&qb);
        return NULL;
    }
    if (xb.len != (Py_ssize_t)(16 * sizeof(double)) || xb.itemsize != sizeof(double)
            || (xb.format && strcmp(xb.format, "d") != 0)) {
        PyBuffer_Release(&qb);
        PyBuffer_Release(&xb);
        PyErr_SetString(PyExc_ValueError, "fk_one: X must be 16 writable float64 values");
        return NULL;
    }
    const double *q = (const double *)qb.buf;
    double sum = 0.0;
    for (int64_t i = 0; i < s.n; ++i) sum += q[i];
    int rc;
    if (!isfinite(sum))
        rc = FK_ONE_NOT_FINITE;
    else if (s.chain)
        rc = coopsim_chain_fk(1, (int32_t)s.n, q, s.table, s.X_base, s.X_tool,
                              (double *)xb.buf);
    else
        rc = coopsim_fk(1, (int32_t)s.n, q, s.table, s.X_base, (int32_t)s.modified,
                        s.X_tool, (double *)xb.buf);
    PyBuffer_Release(&qb);
    PyBuffer_Release(&xb);
    return PyLong_FromLong(rc);
}

static PyMethodDef kernels_methods[] = {
    {"addr", kernels_addr, METH_O, "Address of a C-contiguous buffer's data."},
    {"fk_one", (PyCFunction)(void (*)(void))kernels_fk_one, METH_FASTCALL,
     "One configuration's tool pose: fk_one(spec, q, X) -> status."},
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
 * coopsim_interf_rest, coopsim_interf_box_floor) only when this equals its INTERF_ABI
 * (the library's other kernels stay usable with an older or newer interference
 * kernel). */
int coopsim_interf_abi(void) { return 7; }
