/* The rounds of the Sarfraz rational cubic fit (core.capture.rational_fit.fit_rational), in C: a fit runs a
 * few rounds of Newton projection and Levenberg-Marquardt steps (each step a 4 to 6 unknown solve, often
 * tried at several dampings) on tens of points, where numpy's per-call overhead was most of the cost.
 *
 * The arithmetic follows the numpy it replaced operation for operation where that is known: element-wise
 * products and quotients as written, numpy's pairwise sums (_small_fits.h), the Bernstein combinations and
 * the normal matrix as OpenBLAS's gemm/syrk kernels have them (one fused multiply-add per term, in order).
 * What is not reproduced (numpy's SIMD exp and power, LAPACK's LU, the gemv kernel's order for the
 * gradient) moves results in the last bits only. Compile with -ffp-contract=off (no fusing beyond what is
 * written).
 *
 * Arrays come in and go out through the buffer protocol (_buffers.h).
 */
#include "_buffers.h"
#include "_small_fits.h"

#include <math.h>

#define SLIDE 0.1 /* weight of the tangential offset */
#define MAX_UNKNOWNS 6

/* What the caller decides (rational_fit): the shape range a fit may return, and when a fit is hopeless. */
typedef struct {
    double lo, hi;      /* SHAPE_RANGE */
    double hopeless;    /* a fit still farther than this many tolerances from some point ... */
    int hopeless_round; /* ... after this many rounds is abandoned */
} Limits;

/* The unknowns: each handle as a length along a fixed direction (k = 1) or as a free point (k = 2), then
 * log v, log w. */
typedef struct {
    double p0[2], p3[2];
    double d0[2], d3[2]; /* the fixed directions (the end one pointing back into the segment: -d3) */
    int k0, k1, m;
} Shape;

/* Control points (x0 y0 .. x3 y3) and v, w of the unknowns x. */
static void unpack(const Shape *s, const double *x, double ctrl[8], double *v, double *w)
{
    ctrl[0] = s->p0[0];
    ctrl[1] = s->p0[1];
    ctrl[6] = s->p3[0];
    ctrl[7] = s->p3[1];
    for (int c = 0; c < 2; c++) {
        ctrl[2 + c] = s->p0[c] + (s->k0 == 1 ? x[0] * s->d0[c] : x[c]);
        ctrl[4 + c] = s->p3[c] + (s->k1 == 1 ? x[s->k0] * s->d3[c] : x[s->k0 + c]);
    }
    double lv = x[s->m - 2], lw = x[s->m - 1]; /* clipped far outside the shape range, but finite */
    *v = exp(isnan(lv) ? lv : (lv < -8.0 ? -8.0 : (lv > 8.0 ? 8.0 : lv)));
    *w = exp(isnan(lw) ? lw : (lw < -8.0 ? -8.0 : (lw > 8.0 ? 8.0 : lw)));
}

/* The unknowns of a control polygon with v = w = 3. */
static void pack(const Shape *s, const double *ctrl, double *x)
{
    double h0[2] = {ctrl[2] - s->p0[0], ctrl[3] - s->p0[1]}, h1[2] = {ctrl[4] - s->p3[0], ctrl[5] - s->p3[1]};
    if (s->k0 == 1)
        x[0] = fma(s->d0[1], h0[1], s->d0[0] * h0[0]);
    else
        x[0] = h0[0], x[1] = h0[1];
    if (s->k1 == 1)
        x[s->k0] = fma(s->d3[1], h1[1], s->d3[0] * h1[0]);
    else
        x[s->k0] = h1[0], x[s->k0 + 1] = h1[1];
    x[s->m - 2] = x[s->m - 1] = log(3.0);
}

/* The cubic Bernstein basis at a parameter and its first two derivatives: what a point's parameter gives,
 * whatever the curve. */
typedef struct {
    double b[4], d1[4], d2[4];
} Basis;

typedef struct {
    double q[2], q1[2], q2[2]; /* Q, Q', Q'' */
    double den;                /* the denominator */
} Point;

static void basis(double t, Basis *e)
{
    double s = 1.0 - t;
    double b[4] = {pow(s, 3.0), 3.0 * s * s * t, 3.0 * s * t * t, pow(t, 3.0)};
    double d1[4] = {-3.0 * s * s, 3.0 * s * s - 6.0 * s * t, 6.0 * s * t - 3.0 * t * t, 3.0 * t * t};
    double d2[4] = {6.0 * s, 6.0 * t - 12.0 * s, 6.0 * s - 12.0 * t, 6.0 * t};
    memcpy(e->b, b, sizeof b);
    memcpy(e->d1, d1, sizeof d1);
    memcpy(e->d2, d2, sizeof d2);
}

/* sum_k a[k] ctrl[k][c], as the gemm kernel sums it. */
static double combine(const double a[4], const double *ctrl, int c)
{
    return fma(a[3], ctrl[6 + c], fma(a[2], ctrl[4 + c], fma(a[1], ctrl[2 + c], a[0] * ctrl[c])));
}

/* The segment at the parameter of basis e: Sarfraz (3.1) as the rational Bézier with weights
 * (1, v/3, w/3, 1), and up to `order` of its derivatives, Q' = (N' - D' Q) / D,
 * Q'' = (N'' - 2 D' Q' - D'' Q) / D. */
static void evaluate(const double ctrl[8], double v, double w, const Basis *e, int order, Point *p)
{
    double wt[4] = {1.0, v / 3.0, w / 3.0, 1.0}, bw[4], d1w[4], d2w[4];
    for (int k = 0; k < 4; k++)
        bw[k] = e->b[k] * wt[k];
    double den = ((bw[0] + bw[1]) + bw[2]) + bw[3];
    p->den = den;
    for (int c = 0; c < 2; c++)
        p->q[c] = combine(bw, ctrl, c) / den;
    if (order < 1)
        return;
    for (int k = 0; k < 4; k++)
        d1w[k] = e->d1[k] * wt[k];
    double den1 = ((d1w[0] + d1w[1]) + d1w[2]) + d1w[3];
    for (int c = 0; c < 2; c++)
        p->q1[c] = (combine(d1w, ctrl, c) - den1 * p->q[c]) / den;
    if (order < 2)
        return;
    for (int k = 0; k < 4; k++)
        d2w[k] = e->d2[k] * wt[k];
    double den2 = ((d2w[0] + d2w[1]) + d2w[2]) + d2w[3];
    for (int c = 0; c < 2; c++)
        p->q2[c] = (combine(d2w, ctrl, c) - 2.0 * den1 * p->q1[c] - den2 * p->q[c]) / den;
}

/* numpy's maximum and clip: NaN wins. */
static double nan_max(double a, double b) { return (isnan(a) || a >= b) ? a : b; }

static double clip01(double x)
{
    if (isnan(x))
        return x;
    return x < 0.0 ? 0.0 : (x > 1.0 ? 1.0 : x);
}

/* Newton steps on (Q(t) - p) . Q'(t) = 0 from the parameters t (n) into out, kept in [0, 1] and in order
 * (Sarfraz §13.6, for the rational curve); at_t: the bases at t, or NULL. */
static void project(const double ctrl[8], double v, double w, const double *pts, Py_ssize_t n, const double *t,
                    const Basis *at_t, double *out, int steps)
{
    memcpy(out, t, n * sizeof(double));
    for (int k = 0; k < steps; k++) {
        double floor = 0.0;
        for (Py_ssize_t i = 0; i < n; i++) {
            Basis own;
            if (k > 0 || at_t == NULL)
                basis(out[i], &own);
            Point p;
            evaluate(ctrl, v, w, k > 0 || at_t == NULL ? &own : &at_t[i], 2, &p);
            double rx = p.q[0] - pts[2 * i], ry = p.q[1] - pts[2 * i + 1];
            double num = rx * p.q1[0] + ry * p.q1[1];
            double den = (p.q1[0] * p.q1[0] + p.q1[1] * p.q1[1]) + (rx * p.q2[0] + ry * p.q2[1]);
            double next = clip01(out[i] - num / (fabs(den) > 1e-12 ? den : INFINITY));
            floor = i == 0 ? next : nan_max(floor, next);
            out[i] = floor;
        }
    }
}

/* Per point at its parameter: the offset r = Q - p along the curve normal (an) and tangent (at), the offset's
 * length (dist), and the point's curve values (for the Jacobian). */
typedef struct {
    double *an, *at, *dist, *sq; /* n each; sq: work for the sums of squares */
    Point *at_point;             /* n */
    Basis *basis;                /* n */
    double (*frame)[4];          /* n: tangent (x, y), normal (x, y) */
} Residuals;

static void residuals(const double ctrl[8], double v, double w, const double *pts, Py_ssize_t n, const double *t,
                      Residuals *res)
{
    for (Py_ssize_t i = 0; i < n; i++) {
        Point p;
        basis(t[i], &res->basis[i]);
        evaluate(ctrl, v, w, &res->basis[i], 1, &p);
        double len = hypot(p.q1[0], p.q1[1]);
        len = nan_max(len, 1e-12);
        double tx = p.q1[0] / len, ty = p.q1[1] / len, nx = -ty, ny = tx;
        double rx = p.q[0] - pts[2 * i], ry = p.q[1] - pts[2 * i + 1];
        res->an[i] = rx * nx + ry * ny;
        res->at[i] = rx * tx + ry * ty;
        res->dist[i] = hypot(rx, ry);
        res->at_point[i] = p;
        res->frame[i][0] = tx, res->frame[i][1] = ty, res->frame[i][2] = nx, res->frame[i][3] = ny;
    }
}

/* The squared normal offsets plus SLIDE^2 times the squared tangential ones, summed as numpy sums. */
static double cost_of(const Residuals *res, Py_ssize_t n)
{
    for (Py_ssize_t i = 0; i < n; i++)
        res->sq[i] = res->an[i] * res->an[i];
    double normal = small_sum(res->sq, n);
    for (Py_ssize_t i = 0; i < n; i++)
        res->sq[i] = res->at[i] * res->at[i];
    return normal + (SLIDE * SLIDE) * small_sum(res->sq, n);
}

/* Rows (2 n, m) of the least-squares system: d (offset along the normal) / d x for each point, then SLIDE
 * times d (offset along the tangent) / d x; d Q / d x from the handle (a length along its direction or its two
 * coordinates) and d / d log v = v d / d v. */
static void jacobian(const Shape *s, const double ctrl[8], double v, double w, const Residuals *res, Py_ssize_t n,
                     double *rows)
{
    int m = s->m;
    for (Py_ssize_t i = 0; i < n; i++) {
        const Point *p = &res->at_point[i];
        const double *f = res->frame[i], *b = res->basis[i].b;
        double g1 = v / 3.0 * b[1] / p->den, g2 = w / 3.0 * b[2] / p->den;
        double col[MAX_UNKNOWNS][2];
        int j = 0;
        if (s->k0 == 1)
            col[j][0] = g1 * s->d0[0], col[j][1] = g1 * s->d0[1], j++;
        else
            col[j][0] = g1, col[j][1] = g1 * 0.0, j++, col[j][0] = g1 * 0.0, col[j][1] = g1, j++;
        if (s->k1 == 1)
            col[j][0] = g2 * s->d3[0], col[j][1] = g2 * s->d3[1], j++;
        else
            col[j][0] = g2, col[j][1] = g2 * 0.0, j++, col[j][0] = g2 * 0.0, col[j][1] = g2, j++;
        col[j][0] = g1 * (ctrl[2] - p->q[0]), col[j][1] = g1 * (ctrl[3] - p->q[1]), j++;
        col[j][0] = g2 * (ctrl[4] - p->q[0]), col[j][1] = g2 * (ctrl[5] - p->q[1]);
        for (int c = 0; c < m; c++) {
            rows[i * m + c] = col[c][0] * f[2] + col[c][1] * f[3];
            rows[(n + i) * m + c] = (col[c][0] * f[0] + col[c][1] * f[1]) * SLIDE;
        }
    }
}

/* The normal equations of rows (r x m) and right-hand side b (r): a = rows^T rows as the syrk kernel sums it
 * (one fused multiply-add per row, in order), g = rows^T b in fused blocks of four rows (the gemv kernel's
 * blocking, though not always its order). */
static void normal_equations(const double *rows, const double *b, Py_ssize_t r, int m,
                             double a[MAX_UNKNOWNS][MAX_UNKNOWNS], double *g)
{
    for (int j = 0; j < m; j++)
        for (int k = j; k < m; k++) {
            double acc = 0.0;
            for (Py_ssize_t i = 0; i < r; i++)
                acc = fma(rows[i * m + j], rows[i * m + k], acc);
            a[j][k] = a[k][j] = acc;
        }
    for (int j = 0; j < m; j++) {
        double acc = 0.0;
        Py_ssize_t i = 0;
        for (; i + 4 <= r; i += 4) {
            double part = rows[i * m + j] * b[i];
            for (int u = 1; u < 4; u++)
                part = fma(rows[(i + u) * m + j], b[i + u], part);
            acc += part;
        }
        for (; i < r; i++)
            acc = fma(rows[i * m + j], b[i], acc);
        g[j] = acc;
    }
}

/* Solve a x = b (m unknowns) by Gaussian elimination with partial pivoting; -1 where the system is singular
 * (a zero or non-finite pivot; numpy.linalg.solve raises there). a and b are overwritten. */
static int gauss_solve(double a[MAX_UNKNOWNS][MAX_UNKNOWNS], double *b, int m, double *x)
{
    for (int c = 0; c < m; c++) {
        int pivot = c;
        for (int r = c + 1; r < m; r++)
            if (fabs(a[r][c]) > fabs(a[pivot][c]))
                pivot = r;
        if (!(fabs(a[pivot][c]) > 0.0) || !isfinite(a[pivot][c]))
            return -1;
        if (pivot != c) {
            for (int k = 0; k < m; k++) {
                double tmp = a[c][k];
                a[c][k] = a[pivot][k];
                a[pivot][k] = tmp;
            }
            double tmp = b[c];
            b[c] = b[pivot];
            b[pivot] = tmp;
        }
        for (int r = c + 1; r < m; r++) {
            double f = a[r][c] / a[c][c];
            for (int k = c; k < m; k++)
                a[r][k] -= f * a[c][k];
            b[r] -= f * b[c];
        }
    }
    for (int r = m - 1; r >= 0; r--) {
        double s = b[r];
        for (int k = r + 1; k < m; k++)
            s -= a[r][k] * x[k];
        x[r] = s / a[r][r];
    }
    return 0;
}

static int all_finite(const double *a, Py_ssize_t n)
{
    for (Py_ssize_t i = 0; i < n; i++)
        if (!isfinite(a[i]))
            return 0;
    return 1;
}

/* The fit itself (see rational_fit.fit_rational): 1 with ctrl, v, w of the fit, 0 for none, -1 out of memory. */
static int fit(const Shape *s, const Limits *lim, const double *pts, Py_ssize_t n, const double *start_ctrl,
               const double *start_t, int rounds, double tol, double ctrl[8], double *v_out, double *w_out)
{
    int m = s->m;
    /* per point: t and the trial t; an, at, dist, sq, a frame and a Point for the current and for the trial
     * residuals; rows (2 n, m) and their right-hand side (2 n) */
    double *mem = PyMem_Malloc(sizeof(double) * ((2 + 16 + 2 * m + 2) * n) + 2 * (sizeof(Point) + sizeof(Basis)) * n);
    if (mem == NULL)
        return -1;
    double *t = mem, *t2 = t + n, *r = t2 + n, *rows = r + 16 * n, *rhs = rows + 2 * m * n;
    Point *points = (Point *)(rhs + 2 * n);
    Basis *bases = (Basis *)(points + 2 * n);
    Residuals one = {r, r + n, r + 2 * n, r + 3 * n, points, bases, (double(*)[4])(r + 4 * n)};
    Residuals two = {r + 8 * n, r + 9 * n, r + 10 * n, r + 11 * n, points + n, bases + n, (double(*)[4])(r + 12 * n)};
    Residuals *cur = &one, *trial = &two;
    double x[MAX_UNKNOWNS], v, w, damping = 1e-3;
    int found = 0, known = 0; /* are cur's residuals those of ctrl, v, w at t? (a step's trial, accepted) */
    pack(s, start_ctrl, x);
    unpack(s, x, ctrl, &v, &w);
    project(ctrl, v, w, pts, n, start_t, NULL, t, 3);
    for (int k = 0; k < rounds; k++) {
        if (!known)
            residuals(ctrl, v, w, pts, n, t, cur);
        double worst = cur->dist[0];
        for (Py_ssize_t i = 1; i < n; i++)
            worst = nan_max(worst, cur->dist[i]);
        if (worst <= tol)
            break; /* the distance at the points' own parameters bounds the true one: within tolerance */
        if (k >= lim->hopeless_round && worst > lim->hopeless * tol)
            goto done; /* far off after several rounds: the caller splits instead */
        double cost = cost_of(cur, n), cost2 = cost, a[MAX_UNKNOWNS][MAX_UNKNOWNS], grad[MAX_UNKNOWNS];
        jacobian(s, ctrl, v, w, cur, n, rows);
        for (Py_ssize_t i = 0; i < n; i++) {
            rhs[i] = cur->an[i];
            rhs[n + i] = SLIDE * cur->at[i];
        }
        normal_equations(rows, rhs, 2 * n, m, a, grad);
        int stepped = 0;
        for (int attempt = 0; attempt < 6; attempt++) { /* Levenberg-Marquardt: damp until the cost falls */
            double damped[MAX_UNKNOWNS][MAX_UNKNOWNS], b[MAX_UNKNOWNS], step[MAX_UNKNOWNS], x2[MAX_UNKNOWNS];
            for (int i = 0; i < m; i++) {
                for (int j = 0; j < m; j++)
                    damped[i][j] = a[i][j] + (i == j ? damping * (a[i][i] + 1e-9) : damping * 0.0);
                b[i] = -grad[i];
            }
            if (gauss_solve(damped, b, m, step) < 0)
                goto done;
            for (int i = 0; i < m; i++)
                x2[i] = x[i] + step[i];
            double c2[8], v2, w2;
            unpack(s, x2, c2, &v2, &w2);
            project(c2, v2, w2, pts, n, t, cur->basis, t2, 1); /* cur's residuals are at t */
            residuals(c2, v2, w2, pts, n, t2, trial);
            cost2 = cost_of(trial, n);
            if (cost2 < cost) {
                memcpy(x, x2, sizeof x);
                damping = damping / 4.0 > 1e-6 ? damping / 4.0 : 1e-6;
                double *swap_t = t;
                t = t2;
                t2 = swap_t;
                Residuals *swap_r = cur;
                cur = trial;
                trial = swap_r;
                memcpy(ctrl, c2, sizeof c2);
                v = v2;
                w = w2;
                stepped = known = 1;
                break;
            }
            damping *= 8.0;
        }
        if (!stepped)
            break; /* no step lowers the cost: converged */
        if (cost2 > 0.999 * cost)
            break; /* stalled */
    }
    {
        int forward = (s->k0 != 1 || x[0] > 0) && (s->k1 != 1 || x[s->k0] > 0);
        if (!(lim->lo <= v && v <= lim->hi && lim->lo <= w && w <= lim->hi && forward) || !all_finite(ctrl, 8))
            goto done;
    }
    *v_out = v;
    *w_out = w;
    found = 1;
done:
    PyMem_Free(mem);
    return found;
}

/* fit_rational(points, n, p0, p3, d0, d3, start_control, start_t, rounds, tolerance, shape_range, hopeless,
 * hopeless_round, control, poly, m) -> (v, w) or None: see rational_fit.fit_rational. points (n, 2); p0, p3
 * (x, y); d0, d3 unit (x, y) or None; start_control (4, 2) and start_t (n) the cubic fit; shape_range (lo, hi);
 * control (4, 2) is filled in, and poly (m + 1, 2) with the fit at m + 1 even parameters. Any input not
 * finite, or a singular step: None. */
static PyObject *py_fit_rational(PyObject *self, PyObject *args)
{
    PyObject *pts_obj, *d0_obj, *d3_obj, *sc_obj, *st_obj, *ctrl_obj, *poly_obj;
    Py_ssize_t n, m;
    Shape s = {{0}};
    Limits lim;
    int rounds;
    double tol;
    if (!PyArg_ParseTuple(args, "On(dd)(dd)OOOOid(dd)diOOn", &pts_obj, &n, &s.p0[0], &s.p0[1], &s.p3[0], &s.p3[1],
                          &d0_obj, &d3_obj, &sc_obj, &st_obj, &rounds, &tol, &lim.lo, &lim.hi, &lim.hopeless,
                          &lim.hopeless_round, &ctrl_obj, &poly_obj, &m))
        return NULL;
    s.k0 = d0_obj == Py_None ? 2 : 1;
    s.k1 = d3_obj == Py_None ? 2 : 1;
    s.m = s.k0 + s.k1 + 2;
    if (s.k0 == 1 && !PyArg_Parse(d0_obj, "(dd)", &s.d0[0], &s.d0[1]))
        return NULL;
    if (s.k1 == 1 && !PyArg_Parse(d3_obj, "(dd)", &s.d3[0], &s.d3[1]))
        return NULL;
    s.d3[0] = -s.d3[0];
    s.d3[1] = -s.d3[1];
    if (n < 1 || m < 1) {
        PyErr_SetString(PyExc_ValueError, "fit_rational: no points or no polyline");
        return NULL;
    }
    Py_buffer views[5];
    if (get_doubles(pts_obj, &views[0], 2 * n, 0, "points") < 0)
        return NULL;
    if (get_doubles(sc_obj, &views[1], 8, 0, "start_control") < 0) {
        release_all(views, 1);
        return NULL;
    }
    if (get_doubles(st_obj, &views[2], n, 0, "start_t") < 0) {
        release_all(views, 2);
        return NULL;
    }
    if (get_doubles(ctrl_obj, &views[3], 8, 1, "control") < 0) {
        release_all(views, 3);
        return NULL;
    }
    if (get_doubles(poly_obj, &views[4], 2 * (m + 1), 1, "poly") < 0) {
        release_all(views, 4);
        return NULL;
    }
    const double *pts = views[0].buf, *start_ctrl = views[1].buf, *start_t = views[2].buf;
    double ends[8] = {s.p0[0], s.p0[1], s.p3[0], s.p3[1], s.d0[0], s.d0[1], s.d3[0], s.d3[1]};
    double ctrl[8], v = 0.0, w = 0.0;
    int found = 0;
    if (all_finite(pts, 2 * n) && all_finite(start_ctrl, 8) && all_finite(start_t, n) && all_finite(ends, 8))
        found = fit(&s, &lim, pts, n, start_ctrl, start_t, rounds, tol, ctrl, &v, &w);
    if (found == 1) {
        double *out = views[3].buf, *poly = views[4].buf;
        memcpy(out, ctrl, sizeof ctrl);
        for (Py_ssize_t i = 0; i <= m; i++) {
            Basis e;
            Point p;
            basis(i == m ? 1.0 : i * (1.0 / m), &e);
            evaluate(ctrl, v, w, &e, 0, &p);
            poly[2 * i] = p.q[0];
            poly[2 * i + 1] = p.q[1];
        }
    }
    release_all(views, 5);
    if (found < 0)
        return PyErr_NoMemory();
    if (found == 0)
        Py_RETURN_NONE;
    return Py_BuildValue("dd", v, w);
}

static PyMethodDef methods[] = {
    {"fit_rational", py_fit_rational, METH_VARARGS,
     "fit_rational(points, n, p0, p3, d0, d3, start_control, start_t, rounds, tolerance, shape_range, hopeless, "
     "hopeless_round, control, poly, m) -> (v, w) or None"},
    {NULL, NULL, 0, NULL},
};

static struct PyModuleDef module = {PyModuleDef_HEAD_INIT, "_rational", "Rounds of the rational cubic fit.", -1,
                                    methods};

PyMODINIT_FUNC PyInit__rational(void) { return PyModule_Create(&module); }
