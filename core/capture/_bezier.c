/* Inner loops of the cubic fitter (core.capture.bezier_fit), in C: the pipeline calls them tens of times per
 * glyph on tens of points, where numpy's per-call overhead is most of the cost.
 *
 * Arrays come in and go out through the buffer protocol (_buffers.h).
 */
#include "_buffers.h"
#include "_segment.h"
#include <math.h>
#include <stdlib.h>

/* distances(poly, m, points, n, out): distance of each of n points (x, y pairs) to the open polyline of m
 * vertices. */
static void polyline_distances(const double *poly, Py_ssize_t m, const double *pts, Py_ssize_t n, double *out)
{
    for (Py_ssize_t i = 0; i < n; i++) {
        double px = pts[2 * i], py = pts[2 * i + 1], best = INFINITY;
        for (Py_ssize_t k = 0; k + 1 < m; k++) {
            double ax = poly[2 * k], ay = poly[2 * k + 1], dx, dy;
            segment_offset(ax, ay, poly[2 * k + 2] - ax, poly[2 * k + 3] - ay, px, py, &dx, &dy);
            double d = hypot(dx, dy);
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


/* ---- the cubic fitter: Sarfraz §13.5-13.6 (least squares with Newton reparameterisation) ----
 * The arithmetic follows bezier_fit's description step by step: power sums of the parameters give the normal
 * equations through the Gram matrix of the Bernstein basis, a 2 x 2 solve (Cramer) gives the handles, and
 * one Newton step per point on (Q(t) - p) . Q'(t) = 0 refines the parameters. */

/* Cubic Bernstein basis in powers of t: b_j(t) = sum_k BERN[j][k] t^k. */
static const double BERN[4][4] = {{1, -3, 3, -1}, {0, 3, -6, 3}, {0, 0, 3, -3}, {0, 0, 0, 1}};
/* Gram entries <b_a, b_b> as combinations of the power sums S_0..S_6, for the pairs the solve needs. */
static const int GRAM_PAIRS[7][2] = {{1, 0}, {1, 1}, {1, 2}, {1, 3}, {2, 0}, {2, 2}, {2, 3}};
static double GRAM[7][7];

static void init_gram(void)
{
    for (int r = 0; r < 7; r++) {
        int a = GRAM_PAIRS[r][0], b = GRAM_PAIRS[r][1];
        for (int m = 0; m < 7; m++) {
            double s = 0.0;
            for (int k = (m - 3 > 0 ? m - 3 : 0); k <= (m < 3 ? m : 3); k++)
                s += BERN[a][k] * BERN[b][m - k];
            GRAM[r][m] = s;
        }
    }
}

static double handle_length(double value, double chord)
{
    /* a solved handle length, or a third of the chord (Schneider's fallback) for a backwards or runaway one */
    return (0.0 < value && value < 2.0 * chord) ? value : chord / 3.0;
}

/* Eigen-decomposition of a symmetric k x k matrix (k <= 4) by cyclic Jacobi rotations: a holds the matrix on
 * entry and the eigenvalues on its diagonal on exit; v the eigenvectors (columns). */
static void jacobi(double a[4][4], double v[4][4], int k)
{
    for (int i = 0; i < k; i++)
        for (int j = 0; j < k; j++)
            v[i][j] = i == j;
    for (int sweep = 0; sweep < 50; sweep++) {
        double off = 0.0;
        for (int p = 0; p < k; p++)
            for (int q = p + 1; q < k; q++)
                off += a[p][q] * a[p][q];
        if (off < 1e-300)
            return;
        for (int p = 0; p < k; p++)
            for (int q = p + 1; q < k; q++) {
                if (a[p][q] == 0.0)
                    continue;
                double theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
                double t = (theta >= 0 ? 1.0 : -1.0) / (fabs(theta) + sqrt(theta * theta + 1.0));
                double c = 1.0 / sqrt(t * t + 1.0), s = t * c;
                for (int r = 0; r < k; r++) {
                    double arp = a[r][p], arq = a[r][q];
                    a[r][p] = c * arp - s * arq;
                    a[r][q] = s * arp + c * arq;
                }
                for (int r = 0; r < k; r++) {
                    double apr = a[p][r], aqr = a[q][r];
                    a[p][r] = c * apr - s * aqr;
                    a[q][r] = s * apr + c * aqr;
                }
                for (int r = 0; r < k; r++) {
                    double vrp = v[r][p], vrq = v[r][q];
                    v[r][p] = c * vrp - s * vrq;
                    v[r][q] = s * vrp + c * vrq;
                }
            }
    }
}

/* The minimum-norm least-squares solution x of the symmetric system m x = b (k <= 4 unknowns), singular
 * values below machine epsilon times k times the largest counted as zero (numpy.linalg.lstsq's default). */
static void min_norm_solve(double m[4][4], const double *b, int k, double *x)
{
    double a[4][4], v[4][4], big = 0.0;
    for (int i = 0; i < k; i++)
        for (int j = 0; j < k; j++)
            a[i][j] = m[i][j];
    jacobi(a, v, k);
    for (int i = 0; i < k; i++)
        if (fabs(a[i][i]) > big)
            big = fabs(a[i][i]);
    for (int i = 0; i < k; i++)
        x[i] = 0.0;
    for (int e = 0; e < k; e++) {
        double lam = a[e][e];
        if (!(fabs(lam) > 2.220446049250313e-16 * k * big))
            continue;
        double proj = 0.0;
        for (int i = 0; i < k; i++)
            proj += v[i][e] * b[i];
        for (int i = 0; i < k; i++)
            x[i] += v[i][e] * proj / lam;
    }
}

typedef struct {
    double x3, y3;         /* the end point (the start is the origin) */
    int fixed0, fixed3;    /* is the tangent at the start / end fixed? */
    double ax, ay, bx, by; /* the directions of travel there (unit) */
    double chord;          /* |p3| */
} Ends;

/* Control polygon (x0 y0 .. x3 y3) minimising sum |Q(t_i) - p_i|^2 under the end constraints; sums[k][c] are
 * sum_i t_i^k (c = 0), sum_i t_i^k x_i (c = 1) and sum_i t_i^k y_i (c = 2). */
static void solve(const double sums[7][3], const Ends *e, double *ctrl)
{
    double g[7];
    for (int r = 0; r < 7; r++) {
        double s = 0.0;
        for (int m = 0; m < 7; m++)
            s += GRAM[r][m] * sums[m][0];
        g[r] = s;
    }
    double g10 = g[0], g11 = g[1], g12 = g[2], g13 = g[3], g20 = g[4], g22 = g[5], g23 = g[6];
    double c1x = 0, c1y = 0, c2x = 0, c2y = 0;
    for (int k = 0; k < 4; k++) {
        c1x += BERN[1][k] * sums[k][1];
        c1y += BERN[1][k] * sums[k][2];
        c2x += BERN[2][k] * sums[k][1];
        c2y += BERN[2][k] * sums[k][2];
    }
    /* a fixed-direction handle starts at its end point: its basis joins the end point's weight */
    double u1 = e->fixed3 ? g13 + g12 : g13, u2 = e->fixed3 ? g23 + g22 : g23;
    double x3 = e->x3, y3 = e->y3, chord = e->chord;
    /* the start is the origin: b1 . (p - ends), b2 . (p - ends) */
    double r1x = c1x - u1 * x3, r1y = c1y - u1 * y3, r2x = c2x - u2 * x3, r2y = c2y - u2 * y3;
    (void)g10;
    (void)g20;
    double det_g = g11 * g22 - g12 * g12;
    ctrl[0] = ctrl[1] = 0.0;
    ctrl[6] = x3;
    ctrl[7] = y3;
    if (e->fixed0 && e->fixed3) { /* both tangents fixed (the common case): Cramer's rule on 2 x 2 */
        double ax = e->ax, ay = e->ay, bx = e->bx, by = e->by;
        double a00 = g11 * (ax * ax + ay * ay), a11 = g22 * (bx * bx + by * by);
        double a01 = -g12 * (ax * bx + ay * by);
        double c0 = r1x * ax + r1y * ay, c1 = -(r2x * bx + r2y * by);
        double det = a00 * a11 - a01 * a01, l0, l3;
        if (fabs(det) > 1e-12) {
            l0 = (c0 * a11 - a01 * c1) / det;
            l3 = (a00 * c1 - a01 * c0) / det;
        } else {
            double m[4][4] = {{a00, a01}, {a01, a11}}, b[2] = {c0, c1}, x[2];
            min_norm_solve(m, b, 2, x);
            l0 = x[0];
            l3 = x[1];
        }
        l0 = handle_length(l0, chord);
        l3 = handle_length(l3, chord);
        ctrl[2] = l0 * ax;
        ctrl[3] = l0 * ay;
        ctrl[4] = x3 - l3 * bx;
        ctrl[5] = y3 - l3 * by;
        return;
    }
    if (det_g <= 1e-9 * g11 * g22) {
        /* the two bases nearly proportional: the minimum-norm solution over the unknowns (a length along a
         * fixed direction, or a free handle's two coordinates) */
        double dirs[4][2];
        int basis[4], k = 0;
        if (e->fixed0) {
            dirs[k][0] = e->ax, dirs[k][1] = e->ay, basis[k++] = 0;
        } else {
            dirs[k][0] = 1, dirs[k][1] = 0, basis[k++] = 0;
            dirs[k][0] = 0, dirs[k][1] = 1, basis[k++] = 0;
        }
        if (e->fixed3) {
            dirs[k][0] = -e->bx, dirs[k][1] = -e->by, basis[k++] = 1;
        } else {
            dirs[k][0] = 1, dirs[k][1] = 0, basis[k++] = 1;
            dirs[k][0] = 0, dirs[k][1] = 1, basis[k++] = 1;
        }
        double gg[2][2] = {{g11, g12}, {g12, g22}}, rb[2][2] = {{r1x, r1y}, {r2x, r2y}};
        double m[4][4], b[4], sol[4];
        for (int i = 0; i < k; i++) {
            for (int j = 0; j < k; j++)
                m[i][j] = gg[basis[i]][basis[j]] * (dirs[i][0] * dirs[j][0] + dirs[i][1] * dirs[j][1]);
            b[i] = rb[basis[i]][0] * dirs[i][0] + rb[basis[i]][1] * dirs[i][1];
        }
        min_norm_solve(m, b, k, sol);
        int at = 0;
        if (e->fixed0) {
            double l0 = handle_length(sol[at++], chord);
            ctrl[2] = l0 * e->ax;
            ctrl[3] = l0 * e->ay;
        } else {
            ctrl[2] = sol[at++];
            ctrl[3] = sol[at++];
        }
        if (e->fixed3) {
            double l3 = handle_length(sol[at], chord);
            ctrl[4] = x3 - l3 * e->bx;
            ctrl[5] = y3 - l3 * e->by;
        } else {
            ctrl[4] = sol[at];
            ctrl[5] = sol[at + 1];
        }
        return;
    }
    if (e->fixed0) {
        double ax = e->ax, ay = e->ay;
        double l0 = (g22 * (r1x * ax + r1y * ay) - g12 * (r2x * ax + r2y * ay)) / ((ax * ax + ay * ay) * det_g);
        ctrl[4] = (r2x - g12 * l0 * ax) / g22; /* the joint solution's free handle */
        ctrl[5] = (r2y - g12 * l0 * ay) / g22;
        l0 = handle_length(l0, chord);
        ctrl[2] = l0 * ax;
        ctrl[3] = l0 * ay;
        return;
    }
    if (e->fixed3) {
        double bx = e->bx, by = e->by;
        double l3 = (g12 * (r1x * bx + r1y * by) - g11 * (r2x * bx + r2y * by)) / ((bx * bx + by * by) * det_g);
        ctrl[2] = (r1x + g12 * l3 * bx) / g11;
        ctrl[3] = (r1y + g12 * l3 * by) / g11;
        l3 = handle_length(l3, chord);
        ctrl[4] = x3 - l3 * bx;
        ctrl[5] = y3 - l3 * by;
        return;
    }
    ctrl[2] = (g22 * r1x - g12 * r2x) / det_g;
    ctrl[3] = (g22 * r1y - g12 * r2y) / det_g;
    ctrl[4] = (g11 * r2x - g12 * r1x) / det_g;
    ctrl[5] = (g11 * r2y - g12 * r1y) / det_g;
}

static void power_sums(const double *t, const double *px, const double *py, Py_ssize_t n, double sums[7][3])
{
    for (int k = 0; k < 7; k++)
        sums[k][0] = sums[k][1] = sums[k][2] = 0.0;
    for (Py_ssize_t i = 0; i < n; i++) {
        double p[7];
        p[0] = 1.0;
        p[1] = t[i];
        p[2] = t[i] * t[i];
        p[3] = p[2] * t[i];
        p[4] = p[2] * p[2];
        p[5] = p[4] * t[i];
        p[6] = p[3] * p[3];
        for (int k = 0; k < 7; k++) {
            sums[k][0] += p[k];
            sums[k][1] += p[k] * px[i];
            sums[k][2] += p[k] * py[i];
        }
    }
}

/* Power coefficients (t^0..t^3) of Q, Q' and Q'' in x and y: coef[j][c][k]. */
static void value_coefficients(const double *ctrl, double coef[3][2][4])
{
    double m[4][2];
    for (int k = 0; k < 4; k++)
        for (int c = 0; c < 2; c++) {
            double s = 0.0;
            for (int i = 0; i < 4; i++)
                s += BERN[i][k] * ctrl[2 * i + c];
            m[k][c] = s;
        }
    for (int c = 0; c < 2; c++)
        for (int k = 0; k < 4; k++) {
            coef[0][c][k] = m[k][c];
            coef[1][c][k] = k < 3 ? (k + 1) * m[k + 1][c] : 0.0;
            coef[2][c][k] = k < 2 ? (k + 1) * (k + 2) * m[k + 2][c] : 0.0;
        }
}

static double poly3(const double *c, double t, double t2, double t3) { return c[0] + c[1] * t + c[2] * t2 + c[3] * t3; }

static int polyline_segments(Py_ssize_t points)
{
    Py_ssize_t m = points / 2;
    return (int)(m < 24 ? 24 : (m > 64 ? 64 : m));
}

/* The curve as a polyline of m segments at even parameters, into poly (2 (m + 1) doubles). */
static void dense_polyline(const double *ctrl, int m, double *poly)
{
    for (int i = 0; i <= m; i++) {
        double t = i == m ? 1.0 : i * (1.0 / m), s = 1.0 - t;
        double b0 = pow(s, 3.0), b1 = 3 * s * s * t, b2 = 3 * s * t * t, b3 = pow(t, 3.0);
        for (int c = 0; c < 2; c++)
            poly[2 * i + c] = b0 * ctrl[c] + b1 * ctrl[2 + c] + b2 * ctrl[4 + c] + b3 * ctrl[6 + c];
    }
}

/* the bounds qsort's comparator reads (qsort passes it no context; the GIL keeps one caller at a time) */
static const double *sort_bound;

static int by_falling_bound(const void *a, const void *b)
{
    Py_ssize_t i = *(const Py_ssize_t *)a, j = *(const Py_ssize_t *)b;
    if (sort_bound[i] > sort_bound[j])
        return -1;
    if (sort_bound[i] < sort_bound[j])
        return 1;
    return (i > j) - (i < j);
}

/* The largest of min(polyline distance / factor, max(own)) over the points (x, y pairs), and its first index.
 * own are the distances at each point's own parameter (divided by its factor). A point's polyline distance is
 * at most its own distance plus the polyline's sag (an m-segment chord polygon of a cubic strays at most
 * |Q''| / (8 m^2) <= 6 max |second difference| / (8 m^2) from it), so points are measured in order of falling
 * bound until the worst value found beats the bound of every point not yet measured: the answer of measuring
 * them all, ties included, for a fraction of the work. work: 2 n doubles; order: n indices. */
static double worst_distance(const double *ctrl, const double *pts, const double *own, const double *factor,
                             Py_ssize_t n, double *work, Py_ssize_t *order, Py_ssize_t *worst)
{
    int m = polyline_segments(n);
    double cap = -INFINITY, sag = 0.0;
    for (Py_ssize_t i = 0; i < n; i++)
        if (own[i] > cap)
            cap = own[i];
    for (int k = 0; k < 2; k++) {
        double sx = ctrl[2 * k] - 2.0 * ctrl[2 * k + 2] + ctrl[2 * k + 4];
        double sy = ctrl[2 * k + 1] - 2.0 * ctrl[2 * k + 3] + ctrl[2 * k + 5];
        double h = hypot(sx, sy);
        if (h > sag)
            sag = h;
    }
    sag = 0.75 * sag / (m * m) + 1e-9;
    double *bound = work, *one = work + n, polybuf[2 * 65]; /* m <= 64 */
    for (Py_ssize_t i = 0; i < n; i++) {
        double b = own[i] + sag / factor[i];
        bound[i] = b < cap ? b : cap;
        order[i] = i;
    }
    sort_bound = bound;
    qsort(order, n, sizeof(Py_ssize_t), by_falling_bound);
    dense_polyline(ctrl, m, polybuf);
    Py_ssize_t k = n < 8 ? n : 8, done = 0;
    double top = -INFINITY;
    Py_ssize_t at = 0;
    for (;;) {
        for (; done < k; done++) {
            Py_ssize_t i = order[done];
            double d;
            polyline_distances(polybuf, m + 1, pts + 2 * i, 1, &d);
            d = d / factor[i];
            one[done] = d < cap ? d : cap;
        }
        top = -INFINITY;
        for (Py_ssize_t j = 0; j < k; j++)
            if (one[j] > top)
                top = one[j];
        at = n;
        for (Py_ssize_t j = 0; j < k; j++)
            if (one[j] == top && order[j] < at)
                at = order[j];
        if (k == n || top > bound[order[k]])
            break;
        k = 2 * k < n ? 2 * k : n;
    }
    *worst = at;
    return top;
}

/* fit_cubic(points, n, p0, p3, d0, d3, rounds, tolerance, axes, floor, control, t) -> (error, worst): see
 * bezier_fit.fit_cubic. points (n, 2); p0, p3 (x, y) sequences; d0, d3 unit (x, y) or None; axes (n, 2) or None, with
 * floor the least |cos| of an offset's angle to its axis; control (4, 2) and t (n) are filled in. */
static PyObject *py_fit_cubic(PyObject *self, PyObject *args)
{
    PyObject *pts_obj, *d0_obj, *d3_obj, *axes_obj, *ctrl_obj, *t_obj;
    Py_ssize_t n;
    double x0, y0, x3, y3, tol, axis_floor;
    int rounds;
    if (!PyArg_ParseTuple(args, "On(dd)(dd)OOidOdOO", &pts_obj, &n, &x0, &y0, &x3, &y3, &d0_obj, &d3_obj,
                          &rounds, &tol, &axes_obj, &axis_floor, &ctrl_obj, &t_obj))
        return NULL;
    Ends e = {x3 - x0, y3 - y0, d0_obj != Py_None, d3_obj != Py_None, 0, 0, 0, 0, 0};
    if (e.fixed0 && !PyArg_Parse(d0_obj, "(dd)", &e.ax, &e.ay))
        return NULL;
    if (e.fixed3 && !PyArg_Parse(d3_obj, "(dd)", &e.bx, &e.by))
        return NULL;
    e.chord = hypot(e.x3, e.y3);
    Py_buffer pb, cb, tb, ab = {0};
    if (get_doubles(pts_obj, &pb, 2 * n, 0, "points") < 0)
        return NULL;
    if (get_doubles(ctrl_obj, &cb, 8, 1, "control") < 0) {
        PyBuffer_Release(&pb);
        return NULL;
    }
    if (get_doubles(t_obj, &tb, n, 1, "t") < 0) {
        PyBuffer_Release(&pb);
        PyBuffer_Release(&cb);
        return NULL;
    }
    int has_axes = axes_obj != Py_None;
    if (has_axes && get_doubles(axes_obj, &ab, 2 * n, 0, "axes") < 0) {
        PyBuffer_Release(&pb);
        PyBuffer_Release(&cb);
        PyBuffer_Release(&tb);
        return NULL;
    }
    const double *raw = pb.buf, *axes = has_axes ? ab.buf : NULL;
    double *out_ctrl = cb.buf, *out_t = tb.buf;
    /* per point: x, y, t, err, factor, best t, best err, best factor, (x, y) pairs, 2 of work; n indices */
    double *mem = PyMem_Malloc(sizeof(double) * (12 * n + 1) + sizeof(Py_ssize_t) * (n + 1));
    if (mem == NULL) {
        PyBuffer_Release(&pb);
        PyBuffer_Release(&cb);
        PyBuffer_Release(&tb);
        if (has_axes)
            PyBuffer_Release(&ab);
        return PyErr_NoMemory();
    }
    double *px = mem, *py = px + n, *t = py + n, *err = t + n, *fac = err + n, *bt = fac + n, *berr = bt + n,
           *bfac = berr + n, *rel = bfac + n, *work = rel + 2 * n;
    Py_ssize_t *order = (Py_ssize_t *)(mem + 12 * n + 1);
    double ctrl[8], best_ctrl[8], best_err = 0.0, sums[7][3];
    Py_ssize_t worst = 0;
    for (Py_ssize_t i = 0; i < n; i++) { /* the points relative to p0, as the control polygon is */
        rel[2 * i] = px[i] = raw[2 * i] - x0;
        rel[2 * i + 1] = py[i] = raw[2 * i + 1] - y0;
    }
    if (n == 0) {
        power_sums(t, px, py, 0, sums);
        solve(sums, &e, ctrl);
        for (int i = 0; i < 4; i++) {
            out_ctrl[2 * i] = ctrl[2 * i] + x0;
            out_ctrl[2 * i + 1] = ctrl[2 * i + 1] + y0;
        }
        goto done;
    }
    /* chord-length parameters of the points between p0 (the origin) and p3 */
    {
        double d = 0.0, lx = 0.0, ly = 0.0;
        for (Py_ssize_t i = 0; i < n; i++) {
            d += hypot(px[i] - lx, py[i] - ly);
            t[i] = d;
            lx = px[i];
            ly = py[i];
        }
        d += hypot(e.x3 - lx, e.y3 - ly);
        if (d > 0) {
            for (Py_ssize_t i = 0; i < n; i++)
                t[i] = t[i] / d;
        } else {
            for (Py_ssize_t i = 0; i < n; i++)
                t[i] = (i + 1) * (1.0 / (n + 1));
        }
    }
    int have_best = 0, broke = 0;
    for (int k = 0; k <= rounds; k++) {
        power_sums(t, px, py, n, sums);
        solve(sums, &e, ctrl);
        double coef[3][2][4];
        value_coefficients(ctrl, coef);
        Py_ssize_t w = 0;
        double top = -INFINITY;
        /* the distance at the point's own parameter bounds the true distance from above: cheap and enough to
         * accept; the true distance is measured once, for the best fit, when that bound is too high */
        for (Py_ssize_t i = 0; i < n; i++) {
            double ti = t[i], t2 = ti * ti, t3 = t2 * ti;
            double qx = poly3(coef[0][0], ti, t2, t3) - px[i], qy = poly3(coef[0][1], ti, t2, t3) - py[i];
            double dist = hypot(qx, qy), f = 1.0;
            if (axes) {
                double along = fabs(qx * axes[2 * i] + qy * axes[2 * i + 1]);
                f = along / (dist > 1e-12 ? dist : 1e-12);
                f = f > axis_floor ? f : axis_floor;
            }
            err[i] = dist / f;
            fac[i] = f;
            if (err[i] > top) {
                top = err[i];
                w = i;
            }
        }
        if (!have_best || top < best_err) {
            have_best = 1;
            memcpy(best_ctrl, ctrl, sizeof ctrl);
            best_err = top;
            worst = w;
            memcpy(bt, t, n * sizeof(double));
            memcpy(berr, err, n * sizeof(double));
            memcpy(bfac, fac, n * sizeof(double));
        }
        if (best_err <= tol || (tol > 0 && best_err > 4.0 * tol)) {
            broke = 1; /* good enough; or hopeless: the caller splits, refining would not rescue it */
            break;
        }
        if (k < rounds) { /* one Newton step per point, kept in [0, 1] and in order */
            double floor = 0.0;
            for (Py_ssize_t i = 0; i < n; i++) {
                double ti = t[i], t2 = ti * ti, t3 = t2 * ti;
                double qx = poly3(coef[0][0], ti, t2, t3) - px[i], qy = poly3(coef[0][1], ti, t2, t3) - py[i];
                double dx = poly3(coef[1][0], ti, t2, t3), dy = poly3(coef[1][1], ti, t2, t3);
                double ex = poly3(coef[2][0], ti, t2, t3), ey = poly3(coef[2][1], ti, t2, t3);
                double num = qx * dx + qy * dy, den = dx * dx + dy * dy + qx * ex + qy * ey;
                double step = num / (fabs(den) > 1e-12 ? den : INFINITY);
                double v = ti - step;
                v = v > 0.0 ? v : 0.0;
                v = v < 1.0 ? v : 1.0;
                floor = v > floor ? v : floor;
                t[i] = floor;
            }
        }
    }
    if (!broke && !(tol > 0 && best_err > 2.5 * tol))
        best_err = worst_distance(best_ctrl, rel, berr, bfac, n, work, order, &worst);
    for (int i = 0; i < 4; i++) {
        out_ctrl[2 * i] = best_ctrl[2 * i] + x0;
        out_ctrl[2 * i + 1] = best_ctrl[2 * i + 1] + y0;
    }
    memcpy(out_t, bt, n * sizeof(double));
done:
    PyMem_Free(mem);
    PyBuffer_Release(&pb);
    PyBuffer_Release(&cb);
    PyBuffer_Release(&tb);
    if (has_axes)
        PyBuffer_Release(&ab);
    return Py_BuildValue("dn", n ? best_err : 0.0, n ? worst : 0);
}

static PyMethodDef methods[] = {
    {"polyline_distances", py_polyline_distances, METH_VARARGS,
     "polyline_distances(poly, m, points, n, out): distance of each point to the open polyline"},
    {"fit_cubic", py_fit_cubic, METH_VARARGS,
     "fit_cubic(points, n, p0, p3, d0, d3, rounds, tolerance, axes, floor, control, t) -> (error, worst)"},
    {NULL, NULL, 0, NULL},
};

static struct PyModuleDef module = {PyModuleDef_HEAD_INIT, "_bezier", "Inner loops of the cubic fitter.", -1, methods};

PyMODINIT_FUNC PyInit__bezier(void)
{
    init_gram();
    return PyModule_Create(&module);
}
