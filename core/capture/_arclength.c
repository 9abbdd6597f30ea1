/* Arc length along boundaries (core.capture.arclength), in C: every boundary, every span split and every
 * corner's arms measure it, each time on tens to hundreds of points. */
#include "_arclength.h"
#include "_buffers.h"

/* cumulative_length(points, n, closed, s) -> total: the arc length at each of the n points into s (from 0)
 * and the loop's length (the closing edge included where closed): np.hypot of each edge, summed in order. */
static PyObject *py_cumulative_length(PyObject *self, PyObject *args)
{
    PyObject *pts_obj, *s_obj;
    Py_ssize_t n;
    int closed;
    if (!PyArg_ParseTuple(args, "OnpO", &pts_obj, &n, &closed, &s_obj))
        return NULL;
    Py_buffer v[2];
    if (get_doubles(pts_obj, &v[0], 2 * n, 0, "points") < 0)
        return NULL;
    if (get_doubles(s_obj, &v[1], n, 1, "s") < 0) {
        release_all(v, 1);
        return NULL;
    }
    double total = loop_lengths(v[0].buf, n, closed, v[1].buf);
    release_all(v, 2);
    return PyFloat_FromDouble(total);
}

static PyMethodDef methods[] = {
    {"cumulative_length", py_cumulative_length, METH_VARARGS,
     "cumulative_length(points, n, closed, s) -> total: arc length at each point into s, and the length"},
    {NULL, NULL, 0, NULL},
};

static struct PyModuleDef module = {PyModuleDef_HEAD_INIT, "_arclength", "Arc length along boundaries.", -1,
                                    methods};

PyMODINIT_FUNC PyInit__arclength(void) { return PyModule_Create(&module); }
