/* Arrays in and out of the C inner loops of the capture stages, through the buffer protocol: C-contiguous
 * float64 (or int64 indices) that the Python side allocates, so the modules need no numpy headers. */
#ifndef GLYPHSMITH_BUFFERS_H
#define GLYPHSMITH_BUFFERS_H

#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include <string.h>

/* A read-only (or writable) float64 buffer of at least n doubles. */
static inline int get_doubles(PyObject *obj, Py_buffer *view, Py_ssize_t n, int writable, const char *what)
{
    if (PyObject_GetBuffer(obj, view, PyBUF_C_CONTIGUOUS | PyBUF_FORMAT | (writable ? PyBUF_WRITABLE : 0)) < 0)
        return -1;
    if (n < 0 || view->format == NULL || strcmp(view->format, "d") != 0 ||
        view->len < n * (Py_ssize_t)sizeof(double)) {
        PyBuffer_Release(view);
        PyErr_Format(PyExc_ValueError, "%s: expected at least %zd contiguous float64 values", what, n);
        return -1;
    }
    return 0;
}

/* A read-only (or writable) buffer of at least n int64 values. */
static inline int get_int64s(PyObject *obj, Py_buffer *view, Py_ssize_t n, int writable, const char *what)
{
    if (PyObject_GetBuffer(obj, view, PyBUF_C_CONTIGUOUS | PyBUF_FORMAT | (writable ? PyBUF_WRITABLE : 0)) < 0)
        return -1;
    const char *f = view->format;
    int int64 = f != NULL && view->itemsize == 8 && (strcmp(f, "l") == 0 || strcmp(f, "q") == 0);
    if (n < 0 || !int64 || view->len < n * 8) {
        PyBuffer_Release(view);
        PyErr_Format(PyExc_ValueError, "%s: expected at least %zd contiguous int64 values", what, n);
        return -1;
    }
    return 0;
}

/* A read-only buffer of at least n int64 indices, each in [0, bound). */
static inline int get_indices(PyObject *obj, Py_buffer *view, Py_ssize_t n, Py_ssize_t bound, const char *what)
{
    if (get_int64s(obj, view, n, 0, what) < 0)
        return -1;
    const int64_t *idx = view->buf;
    for (Py_ssize_t k = 0; k < n; k++) {
        if (idx[k] < 0 || idx[k] >= bound) {
            PyBuffer_Release(view);
            PyErr_Format(PyExc_ValueError, "%s: index %lld outside [0, %zd)", what, (long long)idx[k], bound);
            return -1;
        }
    }
    return 0;
}

/* Release the first n of views. */
static inline void release_all(Py_buffer *views, int n)
{
    for (int k = 0; k < n; k++)
        PyBuffer_Release(&views[k]);
}

#endif
