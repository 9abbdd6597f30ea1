/* The circle and conic-arc fits (core.capture.conic_fit), in C: the conic weight search asks for the deviation
 * of tens of candidate arcs from the same points (a coarse scan, then golden-section steps), each measured
 * against 129 vertices; every boundary without
 * corners is tried as a circle, six least-squares solves over its points.
 *
 * Arrays come in through the buffer protocol (_buffers.h); results go into buffers the caller allocated.
 */
#include "_buffers.h"
#include "_segment.h"

#include <math.h>

#define VERTICES 129 /* the arc as a polyline through t = k / 128 */
#define COARSE_VERTICES 65 /* t = k / 64: enough to rank the coarse scan's weights */

/* Vertices of the conic arc from p0 to p2 with apex a and weight w,
 * ((1-t)^2 p0 + 2 w t (1-t) a + t^2 p2) / ((1-t)^2 + 2 w t (1-t) + t^2). */
static void conic_vertices(const double *p0, const double *a, const double *p2, double w, double *out, int m)
{
    for (int k = 0; k < m; k++) {
        double t = k / (double)(m - 1), s = 1.0 - t;
        double b0 = s * s, b1 = 2 * w * s * t, b2 = t * t;
        double den = b0 + b1 + b2;
        out[2 * k] = (b0 * p0[0] + b1 * a[0] + b2 * p2[0]) / den;
        out[2 * k + 1] = (b0 * p0[1] + b1 * a[1] + b2 * p2[1]) / den;
    }
}

/* Squared distance of (px, py) to the segment from vertex k to vertex k + 1. */
static double segment_distance2(const double *v, int k, double px, double py)
{
    double dx, dy;
    segment_offset(v[2 * k], v[2 * k + 1], v[2 * k + 2] - v[2 * k], v[2 * k + 3] - v[2 * k + 1], px, py, &dx, &dy);
    return dx * dx + dy * dy;
}

/* The largest distance of the n points to the open polyline through the m vertices (0 for no points; NaN
 * where any input is not finite). Each point's nearest vertex is found first, then its distance to the two
 * edges at that vertex (the polyline is dense, so the nearest edge is one of them). A point already nearer
 * some vertex than the largest distance found so far cannot raise it, so its search stops there; it starts
 * at the vertex nearest the previous point (points in order along the arc), which makes most searches a step
 * or two. */
static double max_polyline_distance(const double *pts, Py_ssize_t n, const double *vertices, int m)
{
    for (int k = 0; k < 2 * m; k++)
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
        for (int j = 0; j < m; j++) {
            int k = (start + j) % m;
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
        if (best <= worst)
            continue;
        if (at > 0) {
            double d2 = segment_distance2(vertices, at - 1, px, py);
            best = d2 < best ? d2 : best;
        }
        if (at + 1 < m) {
            double d2 = segment_distance2(vertices, at, px, py);
            best = d2 < best ? d2 : best;
        }
        if (best > worst)
            worst = best;
    }
    return sqrt(worst);
}

static double deviation(const double *pts, Py_ssize_t n, const double *p0, const double *a, const double *p2, double w,
                        int m)
{
    double vertices[2 * VERTICES];
    conic_vertices(p0, a, p2, w, vertices, m);
    return max_polyline_distance(pts, n, vertices, m);
}

/* fit_weight(points, n, p0, apex, p2, coarse, k, tolerance) -> (weight, deviation) or None: the conic weight
 * whose arc lies nearest the points (largest distance), from the best of the k coarse weights (ranked on 65
 * vertices), refined by 12 golden-section steps within 15% of it (on 129). None where even that best is more than twice the tolerance off
 * (refining does not gain that much) or not finite. */
static PyObject *py_fit_weight(PyObject *self, PyObject *args)
{
    PyObject *pts_obj, *p0_obj, *apex_obj, *p2_obj, *w_obj;
    Py_ssize_t n, k;
    double tol;
    if (!PyArg_ParseTuple(args, "OnOOOOnd", &pts_obj, &n, &p0_obj, &apex_obj, &p2_obj, &w_obj, &k, &tol))
        return NULL;
    Py_buffer v[5];
    PyObject *objs[] = {pts_obj, p0_obj, apex_obj, p2_obj, w_obj};
    Py_ssize_t sizes[] = {2 * n, 2, 2, 2, k};
    const char *names[] = {"points", "p0", "apex", "p2", "weights"};
    for (int b = 0; b < 5; b++) {
        if (get_doubles(objs[b], &v[b], sizes[b], 0, names[b]) < 0) {
            release_all(v, b);
            return NULL;
        }
    }
    const double *pts = v[0].buf, *p0 = v[1].buf, *a = v[2].buf, *p2 = v[3].buf, *coarse = v[4].buf;
    double best = NAN, best_dev = INFINITY;
    for (Py_ssize_t c = 0; c < k; c++) { /* the first of equal deviations, as a scan keeps */
        double d = deviation(pts, n, p0, a, p2, coarse[c], COARSE_VERTICES);
        if (d < best_dev) {
            best_dev = d;
            best = coarse[c];
        }
    }
    if (!(deviation(pts, n, p0, a, p2, best, VERTICES) <= 2.0 * tol)) {
        release_all(v, 5);
        Py_RETURN_NONE;
    }
    double lo = best / 1.15, hi = best * 1.15;
    for (int step = 0; step < 12; step++) {
        double m1 = lo + 0.382 * (hi - lo), m2 = lo + 0.618 * (hi - lo);
        if (deviation(pts, n, p0, a, p2, m1, VERTICES) < deviation(pts, n, p0, a, p2, m2, VERTICES))
            hi = m2;
        else
            lo = m1;
    }
    double w = 0.5 * (lo + hi), dev = deviation(pts, n, p0, a, p2, w, VERTICES);
    release_all(v, 5);
    return Py_BuildValue("dd", w, dev);
}

/* Solves the 3 x 3 system a x = b by elimination with partial pivoting; returns -1 where a is (nearly)
 * singular. a and b are overwritten. */
static int solve3(double a[3][3], double b[3], double x[3])
{
    double big = 0.0;
    for (int r = 0; r < 3; r++)
        for (int c = 0; c < 3; c++)
            big = fabs(a[r][c]) > big ? fabs(a[r][c]) : big;
    if (!(big > 0) || !isfinite(big))
        return -1;
    for (int k = 0; k < 3; k++) {
        int pivot = k;
        for (int r = k + 1; r < 3; r++)
            if (fabs(a[r][k]) > fabs(a[pivot][k]))
                pivot = r;
        if (!(fabs(a[pivot][k]) > 1e-12 * big))
            return -1;
        for (int c = 0; c < 3; c++) {
            double t = a[k][c];
            a[k][c] = a[pivot][c];
            a[pivot][c] = t;
        }
        double t = b[k];
        b[k] = b[pivot];
        b[pivot] = t;
        for (int r = k + 1; r < 3; r++) {
            double f = a[r][k] / a[k][k];
            for (int c = k; c < 3; c++)
                a[r][c] -= f * a[k][c];
            b[r] -= f * b[k];
        }
    }
    for (int k = 2; k >= 0; k--) {
        double t = b[k];
        for (int c = k + 1; c < 3; c++)
            t -= a[k][c] * x[c];
        x[k] = t / a[k][k];
    }
    return 0;
}

/* The least-squares circle of n points: Kasa's algebraic fit (|p|^2 = 2 c.p + r^2 - |c|^2, linear in c and
 * that constant), refined by five Gauss-Newton steps on sum (|p - c| - r)^2, each through its 3 x 3 normal
 * equations, in coordinates about the points' mean. Fills out with the centre, radius and the largest
 * deviation |p - c| - r; returns -1 where no circle fits (fewer than 8 points, points not finite, a system
 * without a single solution, a point at the centre). */
static int fit_circle(const double *pts, Py_ssize_t n, double out[4])
{
    if (n < 8)
        return -1;
    double mx = 0.0, my = 0.0;
    for (Py_ssize_t i = 0; i < n; i++) {
        if (!isfinite(pts[2 * i]) || !isfinite(pts[2 * i + 1]))
            return -1;
        mx += pts[2 * i];
        my += pts[2 * i + 1];
    }
    mx /= (double)n;
    my /= (double)n;
    double a[3][3] = {{0}}, b[3] = {0}, sol[3];
    for (Py_ssize_t i = 0; i < n; i++) {
        double x = pts[2 * i] - mx, y = pts[2 * i + 1] - my, row[3] = {2 * x, 2 * y, 1.0}, rhs = x * x + y * y;
        for (int r = 0; r < 3; r++) {
            for (int c = 0; c < 3; c++)
                a[r][c] += row[r] * row[c];
            b[r] += row[r] * rhs;
        }
    }
    if (solve3(a, b, sol) < 0)
        return -1;
    double cx = sol[0], cy = sol[1], r2 = sol[2] + cx * cx + cy * cy;
    if (!(r2 > 0))
        return -1;
    double rad = sqrt(r2);
    for (int round = 0; round < 5; round++) {
        double jj[3][3] = {{0}}, jr[3] = {0}, step[3];
        for (Py_ssize_t i = 0; i < n; i++) {
            double dx = pts[2 * i] - mx - cx, dy = pts[2 * i + 1] - my - cy, dist = hypot(dx, dy);
            if (!(dist >= 1e-9))
                return -1;
            double row[3] = {-dx / dist, -dy / dist, -1.0}, res = dist - rad;
            for (int r = 0; r < 3; r++) {
                for (int c = 0; c < 3; c++)
                    jj[r][c] += row[r] * row[c];
                jr[r] -= row[r] * res;
            }
        }
        if (solve3(jj, jr, step) < 0)
            return -1;
        cx += step[0];
        cy += step[1];
        rad += step[2];
    }
    double dev = 0.0;
    for (Py_ssize_t i = 0; i < n; i++) {
        double d = fabs(hypot(pts[2 * i] - mx - cx, pts[2 * i + 1] - my - cy) - rad);
        dev = d > dev || isnan(d) ? d : dev;
    }
    out[0] = cx + mx;
    out[1] = cy + my;
    out[2] = rad;
    out[3] = dev;
    return isfinite(dev) ? 0 : -1;
}

static PyObject *py_fit_circle(PyObject *self, PyObject *args)
{
    PyObject *pts_obj, *out_obj;
    Py_ssize_t n;
    if (!PyArg_ParseTuple(args, "OnO", &pts_obj, &n, &out_obj))
        return NULL;
    Py_buffer v[2];
    if (get_doubles(pts_obj, &v[0], 2 * n, 0, "points") < 0)
        return NULL;
    if (get_doubles(out_obj, &v[1], 4, 1, "out") < 0) {
        release_all(v, 1);
        return NULL;
    }
    int found = fit_circle(v[0].buf, n, v[1].buf) == 0;
    release_all(v, 2);
    return PyBool_FromLong(found);
}

static PyMethodDef methods[] = {
    {"fit_weight", py_fit_weight, METH_VARARGS,
     "fit_weight(points, n, p0, apex, p2, coarse, k, tolerance) -> (weight, deviation) or None: the conic arc "
     "nearest the points"},
    {"fit_circle", py_fit_circle, METH_VARARGS,
     "fit_circle(points, n, out) -> bool: the least-squares circle's centre, radius and largest deviation into "
     "out, False where none fits"},
    {NULL, NULL, 0, NULL},
};

static struct PyModuleDef module = {PyModuleDef_HEAD_INIT, "_conic", "Circle and conic-arc fits.", -1,
                                    methods};

PyMODINIT_FUNC PyInit__conic(void) { return PyModule_Create(&module); }
