/* The compiled kernels of coopsim as one shared library.
 *
 * The kernels are plain C functions on arrays (see fk.c, rhino_ik.c) called through
 * ctypes from coopsim._native; this file only makes the library importable as a
 * Python extension module, so that setuptools builds and installs it with the package.
 */
#define PY_SSIZE_T_CLEAN
#include <Python.h>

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

static PyMethodDef kernels_methods[] = {
    {"addr", kernels_addr, METH_O, "Address of a C-contiguous buffer's data."},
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
