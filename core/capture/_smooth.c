/* Corner-preserving smoothing of a closed boundary (core.capture.smooth, Sarfraz §13.4), in C: every
 * boundary is smoothed once per fit, a few passes over hundreds of points. */
#include "_buffers.h"

/* passes of p[i] <- 0.5 p[i] + 0.25 (p[i-1] + p[i+1]) over the closed loop of n >= 3 points in out (x, y
 * pairs, smoothed in place), the points marked fixed staying put; work holds 2 n doubles. */
static void smooth_loop(double *out, Py_ssize_t n, const char *fixed, long passes, double *work)
{
    for (long pass = 0; pass < passes; pass++) {
        memcpy(work, out, 2 * n * sizeof(double));
        for (Py_ssize_t i = 0; i < n; i++) {
            if (fixed[i])
                continue;
            const double *prev = work + 2 * (i > 0 ? i - 1 : n - 1), *next = work + 2 * (i + 1 < n ? i + 1 : 0);
            for (int c = 0; c < 2; c++)
                out[2 * i + c] = 0.5 * work[2 * i + c] + 0.25 * (prev[c] + next[c]);
        }
    }
}

static PyObject *py_smooth(PyObject *self, PyObject *args)
{
    PyObject *out_obj, *corners_obj;
    Py_ssize_t n, m;
    long passes;
    if (!PyArg_ParseTuple(args, "OnOnl", &out_obj, &n, &corners_obj, &m, &passes))
        return NULL;
    Py_buffer v[2];
    if (get_doubles(out_obj, &v[0], 2 * n, 1, "points") < 0)
        return NULL;
    if (get_indices(corners_obj, &v[1], m, n, "corners") < 0) {
        release_all(v, 1);
        return NULL;
    }
    char *fixed = PyMem_Calloc(n + 1, 1);
    double *work = PyMem_Malloc((2 * n + 1) * sizeof(double));
    if (fixed == NULL || work == NULL) {
        PyErr_NoMemory();
    } else if (n >= 3) {
        const int64_t *corners = v[1].buf;
        for (Py_ssize_t k = 0; k < m; k++)
            fixed[corners[k]] = 1;
        smooth_loop(v[0].buf, n, fixed, passes, work);
    }
    PyMem_Free(fixed);
    PyMem_Free(work);
    release_all(v, 2);
    if (PyErr_Occurred())
        return NULL;
    Py_RETURN_NONE;
}

static PyMethodDef methods[] = {
    {"smooth", py_smooth, METH_VARARGS,
     "smooth(points, n, corners, m, passes): the closed loop's points smoothed in place, the corners fixed"},
    {NULL, NULL, 0, NULL},
};

static struct PyModuleDef module = {PyModuleDef_HEAD_INIT, "_smooth", "Corner-preserving boundary smoothing.", -1,
                                    methods};

PyMODINIT_FUNC PyInit__smooth(void) { return PyModule_Create(&module); }
