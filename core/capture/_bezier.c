/* Inner loops of the cubic fitter (core.capture.bezier_fit), in C: the pipeline calls them tens of times per
 * glyph on tens of points, where numpy's per-call overhead is most of the cost.
 *
 * Arrays come in through the buffer protocol as C-contiguous float64 (the Python side makes sure of that);
 * results go into buffers the caller allocated, so the module needs no numpy headers.
 */
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include <math.h>

/* A read-only (or writable) float64 buffer of at least n doubles. */
static int get_doubles(PyObject *obj, Py_buffer *view, Py_ssize_t n, int writable, const char *what)
{
    if (PyObject_GetBuffer(obj, view, PyBUF_C_CONTIGUOUS | PyBUF_FORMAT | (writable ? PyBUF_WRITABLE : 0)) < 0)
        return -1;
    if (view->format == NULL || strcmp(view->format, "d") != 0 || view->len < n * (Py_ssize_t)sizeof(double)) {
        PyBuffer_Release(view);
        PyErr_Format(PyExc_ValueError, "%s: expected at least %zd contiguous float64 values", what, n);
        return -1;
    }
    return 0;
}

/* distances(poly, m, points, n, out): distance of each of n points (x, y pairs) to the open polyline of m
 * vertices. */
static void polyline_distances(const double *poly, Py_ssize_t m, const double *pts, Py_ssize_t n, double *out)
{
    for (Py_ssize_t i = 0; i < n; i++) {
        double px = pts[2 * i], py = pts[2 * i + 1], best = INFINITY;
        for (Py_ssize_t k = 0; k + 1 < m; k++) {
            double ax = poly[2 * k], ay = poly[2 * k + 1];
            double ex = poly[2 * k + 2] - ax, ey = poly[2 * k + 3] - ay;
            double ll = ex * ex + ey * ey, wx = px - ax, wy = py - ay;
            double u = (wx * ex + wy * ey) / (ll > 1e-12 ? ll : 1e-12);
            u = u < 0.0 ? 0.0 : (u > 1.0 ? 1.0 : u);
            double d = hypot(wx - u * ex, wy - u * ey);
            if (d < best)
                best = d;
        }
        out[i] = best;
    }
}

static PyObject *py_polyline_distances(PyObject *self, PyObject *args)
{
    PyObject *poly_obj, *pts_obj, *out_obj;
    Py_ssize_t m, n;
    if (!PyArg_ParseTuple(args, "OnOnO", &poly_obj, &m, &pts_obj, &n, &out_obj))
        return NULL;
    Py_buffer poly, pts, out;
    if (get_doubles(poly_obj, &poly, 2 * m, 0, "poly") < 0)
        return NULL;
    if (get_doubles(pts_obj, &pts, 2 * n, 0, "points") < 0) {
        PyBuffer_Release(&poly);
        return NULL;
    }
    if (get_doubles(out_obj, &out, n, 1, "out") < 0) {
        PyBuffer_Release(&poly);
        PyBuffer_Release(&pts);
        return NULL;
    }
    polyline_distances(poly.buf, m, pts.buf, n, out.buf);
    PyBuffer_Release(&poly);
    PyBuffer_Release(&pts);
    PyBuffer_Release(&out);
    Py_RETURN_NONE;
}

static PyMethodDef methods[] = {
    {"polyline_distances", py_polyline_distances, METH_VARARGS,
     "polyline_distances(poly, m, points, n, out): distance of each point to the open polyline"},
    {NULL, NULL, 0, NULL},
};

static struct PyModuleDef module = {PyModuleDef_HEAD_INIT, "_bezier", "Inner loops of the cubic fitter.", -1, methods};

PyMODINIT_FUNC PyInit__bezier(void) { return PyModule_Create(&module); }
