/* The straight-run test of stage 5 (core.capture.fit._line_fits), in C: fit_span asks it of every span before
 * fitting a curve, and the boundary fit of every corner-to-corner run, each time on tens of points. */
#include "_buffers.h"
#include <math.h>

/* chord_offset(points, n, p0, p3, along, floor) -> the largest offset of the points from the line p0-p3, or
 * -1 where p0 and p3 coincide. With along, offsets are measured along each point's crossing axis (binary
 * boundaries: a crossing on a row of pixel centres, y = k + 1/2, lies between horizontal neighbours): the
 * perpendicular offset divided by the normal's component on that axis, floored. NaN points give NaN. */
static PyObject *py_chord_offset(PyObject *self, PyObject *args)
{
    PyObject *pts_obj;
    Py_ssize_t n;
    double x0, y0, x3, y3, floor_;
    int along;
    if (!PyArg_ParseTuple(args, "On(dd)(dd)pd", &pts_obj, &n, &x0, &y0, &x3, &y3, &along, &floor_))
        return NULL;
    double ex = x3 - x0, ey = y3 - y0, len = hypot(ex, ey);
    if (!(len > 1e-9))
        return PyFloat_FromDouble(-1.0);
    double dx = ex / len, dy = ey / len, worst = 0.0;
    double unit = hypot(dx, dy), ax = fabs(dx / unit), ay = fabs(dy / unit); /* as fit.py normalised it again */
    double on_row = ay > floor_ ? ay : floor_, on_column = ax > floor_ ? ax : floor_;
    Py_buffer v;
    if (get_doubles(pts_obj, &v, 2 * n, 0, "points") < 0)
        return NULL;
    const double *p = v.buf;
    for (Py_ssize_t i = 0; i < n; i++) {
        double wx = p[2 * i] - x0, wy = p[2 * i + 1] - y0, off = fabs(wx * dy - wy * dx);
        if (along) {
            double r = fmod(p[2 * i + 1], 1.0);
            r = (r != 0 && r < 0) ? r + 1.0 : r; /* numpy's mod: in [0, 1) */
            off = off / (fabs(r - 0.5) < 1e-6 ? on_row : on_column);
        }
        if (off > worst || isnan(off))
            worst = isnan(worst) ? worst : off;
    }
    PyBuffer_Release(&v);
    return PyFloat_FromDouble(worst);
}

static PyMethodDef methods[] = {
    {"chord_offset", py_chord_offset, METH_VARARGS,
     "chord_offset(points, n, p0, p3, along, floor) -> the largest offset of the points from the chord p0-p3"},
    {NULL, NULL, 0, NULL},
};

static struct PyModuleDef module = {PyModuleDef_HEAD_INIT, "_spans", "The straight-run test of stage 5.", -1, methods};

PyMODINIT_FUNC PyInit__spans(void) { return PyModule_Create(&module); }
