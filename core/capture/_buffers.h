/* Buffer-protocol arguments of the capture pipeline's C modules (core/capture/_*.c): numpy arrays come in
 * C-contiguous (the Python side makes sure of that), results go into arrays the caller allocated, so the
 * modules need no numpy headers. Include after Python.h. */
#ifndef GLYPHSMITH_BUFFERS_H
#define GLYPHSMITH_BUFFERS_H

#include <string.h>

/* A read-only (or writable) buffer of at least n items of one of the struct formats in formats (a
 * NUL-separated list ending in an empty string) and itemsize bytes each. */
static inline int get_items(PyObject *obj, Py_buffer *view, Py_ssize_t n, int writable, const char *formats,
                            Py_ssize_t itemsize, const char *what)
{
    if (PyObject_GetBuffer(obj, view, PyBUF_C_CONTIGUOUS | PyBUF_FORMAT | (writable ? PyBUF_WRITABLE : 0)) < 0)
        return -1;
    int known = 0;
    for (const char *f = formats; *f && view->format; f += strlen(f) + 1)
        known |= strcmp(view->format, f) == 0;
    if (!known || view->itemsize != itemsize || n < 0 || view->len < n * itemsize) {
        PyBuffer_Release(view);
        PyErr_Format(PyExc_ValueError, "%s: expected at least %zd contiguous values of %zd bytes", what, n, itemsize);
        return -1;
    }
    return 0;
}

/* At least n float64 values. */
static inline int get_doubles(PyObject *obj, Py_buffer *view, Py_ssize_t n, int writable, const char *what)
{
    return get_items(obj, view, n, writable, "d\0\0", sizeof(double), what);
}

/* At least n int64 values (numpy's default integer on 64-bit Linux and macOS: "l" or "q"). */
static inline int get_int64s(PyObject *obj, Py_buffer *view, Py_ssize_t n, int writable, const char *what)
{
    return get_items(obj, view, n, writable, "l\0q\0\0", 8, what);
}

/* Release the first n of views. */
static inline void release_all(Py_buffer *views, int n)
{
    for (int k = 0; k < n; k++)
        PyBuffer_Release(&views[k]);
}

#endif
