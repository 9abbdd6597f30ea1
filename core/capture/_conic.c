/* The inner loop of the conic-arc fit (core.capture.conic_fit.fit_conic_weight), in C: the weight search asks
 * for the deviation of tens of candidate arcs from the same points, each measured against 129 vertices.
 *
 * Arrays come in through the buffer protocol (_buffers.h); results go into buffers the caller allocated.
 */
#include "_buffers.h"

#include <math.h>

#define VERTICES 129 /* the arc as a polyline through t = k / 128, fine enough for a distance to its vertices */

/* Vertices of the conic arc from p0 to p2 with apex a and weight w,
 * ((1-t)^2 p0 + 2 w t (1-t) a + t^2 p2) / ((1-t)^2 + 2 w t (1-t) + t^2). */
static void conic_vertices(const double *p0, const double *a, const double *p2, double w, double *out)
{
    for (int k = 0; k < VERTICES; k++) {
        double t = k / (double)(VERTICES - 1), s = 1.0 - t;
        double b0 = s * s, b1 = 2 * w * s * t, b2 = t * t;
        double den = b0 + b1 + b2;
        out[2 * k] = (b0 * p0[0] + b1 * a[0] + b2 * p2[0]) / den;
        out[2 * k + 1] = (b0 * p0[1] + b1 * a[1] + b2 * p2[1]) / den;
    }
}

/* The largest distance of the n points to their nearest vertex (0 for no points; NaN where any input is
 * not finite). A point whose distance to some vertex is already below the largest found so far cannot raise
 * it, so its search stops there; it starts at the vertex nearest the previous point (points in order along
 * the arc), which makes most searches a step or two. */
static double max_vertex_distance(const double *pts, Py_ssize_t n, const double *vertices)
{
    for (int k = 0; k < 2 * VERTICES; k++)
        if (!isfinite(vertices[k]))
            return NAN;
    double worst = 0.0; /* squared */
    int start = 0;
    for (Py_ssize_t i = 0; i < n; i++) {
        double px = pts[2 * i], py = pts[2 * i + 1];
        if (!isfinite(px) || !isfinite(py))
            return NAN;
        double best = INFINITY;
        int at = start;
        for (int j = 0; j < VERTICES; j++) {
            int k = (start + j) % VERTICES;
            double dx = px - vertices[2 * k], dy = py - vertices[2 * k + 1];
            double d2 = dx * dx + dy * dy;
            if (d2 < best) {
                best = d2;
                at = k;
                if (best < worst)
                    break;
            }
        }
        start = at;
        if (best > worst)
            worst = best;
    }
    return sqrt(worst);
}

static PyObject *py_max_deviations(PyObject *self, PyObject *args)
{
    PyObject *pts_obj, *p0_obj, *apex_obj, *p2_obj, *w_obj, *out_obj;
    Py_ssize_t n, k;
    if (!PyArg_ParseTuple(args, "OnOOOOnO", &pts_obj, &n, &p0_obj, &apex_obj, &p2_obj, &w_obj, &k, &out_obj))
        return NULL;
    Py_buffer v[6];
    PyObject *objs[] = {pts_obj, p0_obj, apex_obj, p2_obj, w_obj, out_obj};
    Py_ssize_t sizes[] = {2 * n, 2, 2, 2, k, k};
    const char *names[] = {"points", "p0", "apex", "p2", "weights", "out"};
    for (int b = 0; b < 6; b++) {
        if (get_doubles(objs[b], &v[b], sizes[b], b == 5, names[b]) < 0) {
            release_all(v, b);
            return NULL;
        }
    }
    const double *w = v[4].buf;
    double *out = v[5].buf, vertices[2 * VERTICES];
    for (Py_ssize_t c = 0; c < k; c++) {
        conic_vertices(v[1].buf, v[2].buf, v[3].buf, w[c], vertices);
        out[c] = max_vertex_distance(v[0].buf, n, vertices);
    }
    release_all(v, 6);
    Py_RETURN_NONE;
}

static PyMethodDef methods[] = {
    {"max_deviations", py_max_deviations, METH_VARARGS,
     "max_deviations(points, n, p0, apex, p2, weights, k, out): the largest distance of the points to the conic "
     "arc of each of the k weights (to its 129 vertices)"},
    {NULL, NULL, 0, NULL},
};

static struct PyModuleDef module = {PyModuleDef_HEAD_INIT, "_conic", "The inner loop of the conic-arc fit.", -1,
                                    methods};

PyMODINIT_FUNC PyInit__conic(void) { return PyModule_Create(&module); }
