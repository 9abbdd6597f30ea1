/* The two-scale corner detector (core.capture.corners.twoscale, whose docstring explains the method), in
 * C: the chords at two arc lengths round every point, the corner strength from their angles, and the
 * candidate loop, which per candidate fits one arc, two arms and every three straight runs to a few tens
 * of points, where numpy's per-call overhead was most of the cost. The arithmetic follows the numpy code
 * it replaced operation for operation (see _small_fits.h), so both take the same decisions; the chord
 * angles themselves are numpy's arctan2 (its SIMD arctan2 rounds differently from the C library's).
 *
 * Arrays come in through the buffer protocol (_buffers.h); every work array is allocated once per call.
 */
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include <math.h>
#include <stdlib.h>

#include "_arclength.h"
#include "_buffers.h"
#include "_small_fits.h"

/* Degrees each join of a corner pair turns at least: a binary staircase's own steps turn 45. */
#define PAIR_ANGLE 50.0

typedef struct {
    const double *p; /* the boundary, n interleaved points */
    const double *s; /* arc length at each point */
    Py_ssize_t n;
    double total; /* the closed loop's length */
    /* work arrays of n entries (pts, work: 2 n; sums: 6 (n + 1)) */
    Py_ssize_t *near, *order, *idx;
    double *d, *u, *pts, *work, *at, *sums;
} Loop;

/* The cross and dot products of the chords of arc length a behind and ahead of each point (whose signed
 * angle, numpy's arctan2 of the two, is the chord angle theta(a)): cross into cross[0 .. n - 1], dot
 * into dot[0 .. n - 1]. */
static void chords(const Loop *L, double a, double *cross, double *dot)
{
    Py_ssize_t behind = 0, ahead_knot = 0;
    for (Py_ssize_t i = 0; i < L->n; i++) {
        const double *p = L->p + 2 * i;
        double back[2], ahead[2];
        loop_point_at(L->p, L->s, L->n, L->total, L->s[i] - a, &behind, back);
        loop_point_at(L->p, L->s, L->n, L->total, L->s[i] + a, &ahead_knot, ahead);
        double ux = p[0] - back[0], uy = p[1] - back[1], vx = ahead[0] - p[0], vy = ahead[1] - p[1];
        cross[i] = ux * vy - uy * vx;
        dot[i] = (0.0 + ux * vx) + uy * vy; /* numpy's sum over a row starts at +0 */
    }
}

/* Turn in degrees at every point: the smaller of |theta(a)| and the extrapolated |2 theta(a) -
 * theta(2a)|, zero where they disagree in sign (beside a corner theta(2a) already sees it while theta(a)
 * does not: the extrapolation alone would ring there). */
static void strengths(const double *t1, const double *t2, Py_ssize_t n, double *out)
{
    for (Py_ssize_t i = 0; i < n; i++) {
        double phi = 2.0 * t1[i] - t2[i], a = fabs(phi), b = fabs(t1[i]);
        double smaller = isnan(a) || a < b ? a : b; /* np.minimum: NaN wins */
        out[i] = (phi * t1[i] > 0 ? smaller : 0.0) * (180.0 / M_PI);
    }
}

/* The points of the loop within arc length reach of point i (loop_window, then the exact
 * test): their indices (ascending) in L->near and signed arc lengths from i in L->d; returns the count. */
static Py_ssize_t within(Loop *L, Py_ssize_t i, double reach)
{
    const double *s = L->s;
    double half = 0.5 * L->total;
    Py_ssize_t near = loop_window(s, L->n, L->total, i, reach, L->near), m = 0;
    for (Py_ssize_t k = 0; k < near; k++) {
        double d = small_mod(s[L->near[k]] - s[i] + half, L->total) - half;
        if (fabs(d) <= reach) {
            L->near[m] = L->near[k];
            L->d[m++] = d;
        }
    }
    return m;
}

/* Sum of squared residuals of values (m, 2) to their least-squares line in x, or to their mean where x
 * takes one value: what a parabola fits where x takes fewer than three values (small_fits.parabola's
 * lstsq fallback; the residual of a least-squares fit does not depend on which solution is taken). */
static double degenerate_residual(const double *x, const double *values, Py_ssize_t m)
{
    double s0 = (double)m, s1 = 0.0, s2 = 0.0, v[2] = {0.0, 0.0}, xv[2] = {0.0, 0.0}, c0[2], c1[2], sse = 0.0;
    for (Py_ssize_t k = 0; k < m; k++) {
        s1 += x[k];
        s2 += x[k] * x[k];
        for (int c = 0; c < 2; c++) {
            v[c] += values[2 * k + c];
            xv[c] += x[k] * values[2 * k + c];
        }
    }
    double det = s0 * s2 - s1 * s1;
    for (int c = 0; c < 2; c++) {
        c1[c] = det > 1e-12 * s0 * s0 ? (s0 * xv[c] - s1 * v[c]) / det : 0.0;
        c0[c] = (v[c] - c1[c] * s1) / s0;
    }
    for (Py_ssize_t k = 0; k < m; k++)
        for (int c = 0; c < 2; c++) {
            double r = c0[c] + c1[c] * x[k] - values[2 * k + c];
            sse += r * r;
        }
    return sse;
}

/* RMS distances of the m points L->near (at signed arc lengths L->d from a candidate, within reach) to
 * one smooth arc (x and y quadratic in arc length) and to two straight arms meeting at the candidate
 * (both inf when either side has under three points). */
static void arc_fits(Loop *L, Py_ssize_t m, double reach, double *smooth, double *corner)
{
    Py_ssize_t nb = 0, na = 0;
    for (Py_ssize_t k = 0; k < m; k++) {
        nb += L->d[k] <= 0;
        na += L->d[k] >= 0;
    }
    *smooth = *corner = INFINITY;
    if (nb < 3 || na < 3)
        return;
    double *pts = L->pts, *u = L->u, coef[3][2];
    for (Py_ssize_t k = 0; k < m; k++) {
        u[k] = L->d[k] / reach;
        pts[2 * k] = L->p[2 * L->near[k]];
        pts[2 * k + 1] = L->p[2 * L->near[k] + 1];
    }
    if (small_parabola(u, pts, m, L->work, coef) == 0) {
        double *square = L->work; /* the parabola is done with work */
        for (Py_ssize_t k = 0; k < m; k++) {
            double uu = u[k] * u[k], r[2];
            for (int c = 0; c < 2; c++)
                r[c] = fma(uu, coef[2][c], fma(u[k], coef[1][c], coef[0][c])) - pts[2 * k + c];
            square[k] = r[0] * r[0] + r[1] * r[1];
        }
        *smooth = sqrt(small_sum(square, m) / (double)m);
    }
    else
        *smooth = sqrt(degenerate_residual(u, pts, m) / (double)m);
    /* the arms: the points at or behind the candidate, then those at or ahead of it */
    double rms[2];
    for (int side = 0; side < 2; side++) {
        Py_ssize_t c = 0;
        for (Py_ssize_t k = 0; k < m; k++)
            if (side ? L->d[k] >= 0 : L->d[k] <= 0)
                L->idx[c++] = L->near[k];
        rms[side] = small_line_rms(L->p, L->idx, c);
    }
    *corner = sqrt(((double)nb * (rms[0] * rms[0]) + (double)na * (rms[1] * rms[1])) / (double)(nb + na));
}

/* The largest rms to three straight runs that makes a corner pair of a candidate whose points are
 * ``smooth`` from one arc, ``corner`` from two arms meeting at it and ``two`` from the best two lines:
 * three runs must fit far better than one arc or two lines; splitting a corner that two arms already
 * explain needs more (a jagged corner's noise buys a third line cheaply). */
static double pair_bar(double smooth, double corner, int explained, double two)
{
    double bar = 0.7 * (two < smooth ? two : smooth);
    return explained || !(0.4 * corner < bar) ? bar : 0.4 * corner;
}

/* Scatter (vxx, vyy, vxy) about its centroid of the run pts[a:b] of the sorted points, from the prefix
 * sums L->sums of (1, x, y, x x, y y, x y). */
static void run_scatter(const Loop *L, Py_ssize_t a, Py_ssize_t b, double v[3])
{
    const double *sa = L->sums + 6 * a, *sb = L->sums + 6 * b;
    double n = sb[0] - sa[0], sx = sb[1] - sa[1], sy = sb[2] - sa[2];
    v[0] = (sb[3] - sa[3]) - sx * sx / n;
    v[1] = (sb[4] - sa[4]) - sy * sy / n;
    v[2] = (sb[5] - sa[5]) - sx * sy / n;
}

/* Squared residual sum of the run's total least-squares line. */
static double run_sse(const Loop *L, Py_ssize_t a, Py_ssize_t b)
{
    double v[3];
    run_scatter(L, a, b, v);
    double sse = 0.5 * (v[0] + v[1]) - hypot(0.5 * (v[0] - v[1]), v[2]);
    return sse < 0.0 ? 0.0 : sse;
}

/* Direction (radians) of the run's total least-squares line, oriented from pts[a] towards pts[b - 1]. */
static double run_angle(const Loop *L, Py_ssize_t a, Py_ssize_t b)
{
    double v[3];
    run_scatter(L, a, b, v);
    double theta = 0.5 * atan2(2.0 * v[2], v[0] - v[1]);
    double cx = L->pts[2 * (b - 1)] - L->pts[2 * a], cy = L->pts[2 * (b - 1) + 1] - L->pts[2 * a + 1];
    return cx * cos(theta) + cy * sin(theta) < 0 ? theta + M_PI : theta;
}

/* Degrees from direction a1 to direction a2 (radians), in (-180, 180]. */
static double signed_turn(double a1, double a2)
{
    return (small_mod(a2 - a1 + M_PI, 2.0 * M_PI) - M_PI) * (180.0 / M_PI);
}

typedef struct {
    Py_ssize_t first, second; /* boundary indices of the two joins */
    double three, two;        /* rms to the three lines, rms to the best two lines */
} Pair;

/* Order of the near points by signed arc length (ties by position; insertion sort: m is small). */
static void sort_by_arc(Loop *L, Py_ssize_t m)
{
    for (Py_ssize_t k = 0; k < m; k++) {
        Py_ssize_t t = k;
        while (t > 0 && L->d[L->order[t - 1]] > L->d[k]) {
            L->order[t] = L->order[t - 1];
            t--;
        }
        L->order[t] = k;
    }
}

/* Two corners less than reach / 2 apart near a candidate (a serif's foot, a bar's end, a notch), which
 * one arm length cannot tell apart: the best three straight runs through the m points L->near (within
 * reach, at signed arc lengths L->d from it) whose joins both turn by more than ``angle`` degrees around a
 * middle run at least a pixel long. The runs are pts[:j], pts[j:k] and pts[k:] of the points sorted by arc
 * length, each at least two points long, the middle one 1 to reach / 2 long (a step, its joins turning
 * opposite ways, at least 1.5 px: shorter is a staircase's own jog, not a feature).
 *
 * Returns 1 with the two joins, the rms distance to those three lines and the rms to the best two lines
 * meeting anywhere in reach; 0 when no such three runs exist, or when no three runs at all come within
 * pair_bar(smooth, corner, explained, two) (the turns of the joins are then not measured). */
static int corner_pair(Loop *L, Py_ssize_t m, double reach, double angle, double smooth, double corner,
                       int explained, Pair *out)
{
    if (m < 6)
        return 0;
    sort_by_arc(L, m);
    double *pts = L->pts, *at = L->at, *sums = L->sums, mx = 0.0, my = 0.0;
    for (Py_ssize_t k = 0; k < m; k++) {
        Py_ssize_t q = L->idx[k] = L->near[L->order[k]];
        at[k] = L->d[L->order[k]];
        pts[2 * k] = L->p[2 * q];
        pts[2 * k + 1] = L->p[2 * q + 1];
        mx += pts[2 * k];
        my += pts[2 * k + 1];
    }
    mx /= (double)m;
    my /= (double)m;
    for (int c = 0; c < 6; c++)
        sums[c] = 0.0;
    for (Py_ssize_t k = 0; k < m; k++) {
        double x = pts[2 * k] - mx, y = pts[2 * k + 1] - my, row[6] = {1.0, x, y, x * x, y * y, x * y};
        for (int c = 0; c < 6; c++)
            sums[6 * (k + 1) + c] = sums[6 * k + c] + row[c];
    }
    /* two runs pts[:cut] (residual head[cut]), pts[cut:] (tail[cut]) for cut in 2 .. m - 2 (the arc fits
     * are done with u and work) */
    double best2 = INFINITY, least = INFINITY, half = 0.5 * reach, *head = L->u, *tail = L->work;
    Py_ssize_t runs = 0;
    for (Py_ssize_t cut = 2; cut <= m - 2; cut++) {
        head[cut] = run_sse(L, 0, cut);
        tail[cut] = run_sse(L, cut, m);
        double two = head[cut] + tail[cut];
        if (!(two >= best2))
            best2 = two;
    }
    /* the directions of the first and last runs, measured when first asked for (NaN: not yet; d is done) */
    double *first_angle = L->d, *last_angle = L->work + L->n;
    for (Py_ssize_t cut = 2; cut <= m - 2; cut++)
        first_angle[cut] = last_angle[cut] = NAN;
    for (int pass = 0; pass < 2; pass++) {
        /* pass 0: the least three-run residual; pass 1: the first best of those whose joins turn enough */
        double best = INFINITY;
        for (Py_ssize_t j = 2; j <= m - 2; j++)
            for (Py_ssize_t k = j + 2; k <= m - 2; k++) {
                double middle = at[k - 1] - at[j];
                if (middle > half)
                    break; /* and longer for every later k (at ascends) */
                if (!(middle >= 1.0 && middle <= half))
                    continue;
                runs += pass == 0;
                /* the three runs' residual is at least head + tail (rounding is monotonic) */
                if (!(head[j] + tail[k] < (pass == 0 ? least : best)))
                    continue;
                double three = head[j] + run_sse(L, j, k) + tail[k];
                if (pass == 0) {
                    if (!(three >= least))
                        least = three;
                    continue;
                }
                if (!(three < best))
                    continue;
                if (isnan(first_angle[j]))
                    first_angle[j] = run_angle(L, 0, j);
                if (isnan(last_angle[k]))
                    last_angle[k] = run_angle(L, k, m);
                double mid = run_angle(L, j, k);
                double t1 = signed_turn(first_angle[j], mid), t2 = signed_turn(mid, last_angle[k]);
                double shortest = t1 * t2 > 0 ? 1.0 : 1.5;
                if (middle >= shortest && fabs(t1) > angle && fabs(t2) > angle) {
                    best = three;
                    out->first = L->idx[j];
                    out->second = L->idx[k];
                }
            }
        if (pass == 0) {
            if (runs == 0)
                return 0;
            if (sqrt(least / (double)m) > pair_bar(smooth, corner, explained, sqrt(best2 / (double)m)))
                return 0;
        }
        else {
            if (!isfinite(best))
                return 0;
            out->three = sqrt(best / (double)m);
            out->two = sqrt(best2 / (double)m);
        }
    }
    return 1;
}

typedef struct {
    double strength;
    Py_ssize_t index;
} Candidate;

/* Strongest first, ties by position (numpy's stable argsort of -strength). */
static int stronger(const void *a, const void *b)
{
    const Candidate *p = a, *q = b;
    if (p->strength != q->strength)
        return p->strength > q->strength ? -1 : 1;
    return (p->index > q->index) - (p->index < q->index);
}

/* Distance along the closed loop between points i and j. */
static double loop_distance(const Loop *L, Py_ssize_t i, Py_ssize_t j)
{
    double d = fabs(L->s[i] - L->s[j]), other = L->total - d;
    return other < d ? other : d;
}

/* The corners of twoscale() (see its docstring): candidates strongest first; each one unless a taken
 * corner blocks it (closer than scale), with a tolerance dropped where one smooth arc explains it, or
 * replaced by the two joins of a corner pair; a corner closer than 1 px to one taken is not taken again.
 * Writes the taken indices (in the order taken) to out; returns their count. */
static Py_ssize_t candidates(Loop *L, const double *strength, double scale, double angle, double tolerance,
                             Py_ssize_t *out, char *blocked, Candidate *cand)
{
    Py_ssize_t n = L->n, count = 0, taken = 0;
    for (Py_ssize_t i = 0; i < n; i++)
        if (strength[i] >= angle)
            cand[count++] = (Candidate){strength[i], i};
    qsort(cand, (size_t)count, sizeof(Candidate), stronger);
    for (Py_ssize_t i = 0; i < n; i++)
        blocked[i] = 0;
    double reach = 2.0 * scale, pair_angle = angle > PAIR_ANGLE ? angle : PAIR_ANGLE;
    for (Py_ssize_t c = 0; c < count; c++) {
        Py_ssize_t i = cand[c].index, found[2] = {i, -1};
        if (blocked[i])
            continue;
        if (tolerance > 0) {
            Py_ssize_t m = within(L, i, reach);
            double smooth, corner;
            arc_fits(L, m, reach, &smooth, &corner);
            double limit = 1.25 * corner > 0.35 * tolerance ? 1.25 * corner : 0.35 * tolerance;
            int explained = isfinite(smooth) && smooth <= limit;
            Pair pair = {-1, -1, 0.0, 0.0};
            if (corner_pair(L, m, reach, pair_angle, smooth, corner, explained, &pair) &&
                pair.three <= pair_bar(smooth, corner, explained, pair.two)) {
                found[0] = pair.first;
                found[1] = pair.second;
            }
            else if (explained)
                continue;
        }
        for (int f = 0; f < 2 && found[f] >= 0; f++) {
            Py_ssize_t q = found[f];
            int close = 0;
            for (Py_ssize_t t = 0; t < taken && !close; t++)
                close = loop_distance(L, out[t], q) < 1.0;
            if (close)
                continue;
            out[taken++] = q;
            Py_ssize_t near = loop_window(L->s, n, L->total, q, scale, L->order); /* not the whole loop */
            for (Py_ssize_t k = 0; k < near; k++)
                if (loop_distance(L, L->order[k], q) < scale)
                    blocked[L->order[k]] = 1;
        }
    }
    return taken;
}

/* The work arrays of a loop of n points, in one block (NULL when out of memory): Py_ssize_t near, order,
 * idx, found (n each); Candidate (n); double d, u, at (n each), pts, work (2 n each), sums (6 (n + 1));
 * char blocked (n). */
static char *loop_work(Loop *L, Py_ssize_t **found, Candidate **cand, char **blocked)
{
    Py_ssize_t size = L->n > 0 ? L->n : 1;
    size_t bytes = (size_t)size * (4 * sizeof(Py_ssize_t) + sizeof(Candidate) + 13 * sizeof(double) + 1) +
                   6 * sizeof(double);
    char *block = PyMem_Malloc(bytes);
    if (block == NULL)
        return NULL;
    Py_ssize_t *ints = (Py_ssize_t *)block;
    *found = ints + 3 * size;
    *cand = (Candidate *)(ints + 4 * size);
    double *reals = (double *)(*cand + size);
    L->near = ints;
    L->order = ints + size;
    L->idx = ints + 2 * size;
    L->d = reals;
    L->u = reals + size;
    L->at = reals + 2 * size;
    L->pts = reals + 3 * size;
    L->work = reals + 5 * size;
    L->sums = reals + 7 * size;
    *blocked = (char *)(reals + 13 * size + 6);
    return block;
}

static PyObject *py_chords(PyObject *Py_UNUSED(self), PyObject *args)
{
    PyObject *objs[4]; /* points, s, out */
    Py_ssize_t n;
    double total, scale;
    if (!PyArg_ParseTuple(args, "OnOddO", &objs[0], &n, &objs[1], &total, &scale, &objs[2]))
        return NULL;
    if (n < 0)
        return PyErr_Format(PyExc_ValueError, "chords: n must be >= 0");
    Py_buffer views[3];
    Py_ssize_t sizes[3] = {2 * n, n, 4 * n};
    const char *names[3] = {"points", "s", "out"};
    for (int b = 0; b < 3; b++)
        if (get_doubles(objs[b], &views[b], sizes[b], b == 2, names[b]) < 0) {
            release_all(views, b);
            return NULL;
        }
    Loop L = {.p = views[0].buf, .s = views[1].buf, .n = n, .total = total};
    double *out = views[2].buf;
    chords(&L, scale, out, out + 2 * n);
    chords(&L, 2.0 * scale, out + n, out + 3 * n);
    release_all(views, 3);
    Py_RETURN_NONE;
}

static PyObject *py_corners(PyObject *Py_UNUSED(self), PyObject *args)
{
    PyObject *objs[5]; /* points, s, turns, strength, out */
    Py_ssize_t n;
    double total, scale, angle, tolerance;
    if (!PyArg_ParseTuple(args, "OnOdOdddOO", &objs[0], &n, &objs[1], &total, &objs[2], &scale, &angle, &tolerance,
                          &objs[3], &objs[4]))
        return NULL;
    if (n < 0)
        return PyErr_Format(PyExc_ValueError, "corners: n must be >= 0");
    Py_buffer views[5];
    Py_ssize_t sizes[5] = {2 * n, n, 2 * n, n, n};
    const char *names[5] = {"points", "s", "turns", "strength", "out"};
    for (int b = 0; b < 5; b++)
        if ((b == 4 ? get_int64s(objs[b], &views[b], n, 1, names[b])
                    : get_doubles(objs[b], &views[b], sizes[b], b == 3, names[b])) < 0) {
            release_all(views, b);
            return NULL;
        }
    Loop L = {.p = views[0].buf, .s = views[1].buf, .n = n, .total = total};
    Py_ssize_t *found, taken = 0;
    Candidate *cand;
    char *blocked, *block = loop_work(&L, &found, &cand, &blocked);
    if (block == NULL) {
        release_all(views, 5);
        return PyErr_NoMemory();
    }
    double *strength = views[3].buf, *turns = views[2].buf;
    if (total <= 4 * scale)
        memset(strength, 0, (size_t)n * sizeof(double));
    else
        strengths(turns, turns + n, n, strength);
    taken = candidates(&L, strength, scale, angle, tolerance, found, blocked, cand);
    for (Py_ssize_t t = 0; t < taken; t++)
        ((int64_t *)views[4].buf)[t] = found[t];
    PyMem_Free(block);
    release_all(views, 5);
    return PyLong_FromSsize_t(taken);
}

static PyMethodDef methods[] = {
    {"chords", py_chords, METH_VARARGS,
     "chords(points, n, s, total, scale, out): the cross and dot products of the chords at arc lengths scale "
     "and 2 scale into out (2, 2, n): out[0] the crosses, out[1] the dots"},
    {"corners", py_corners, METH_VARARGS,
     "corners(points, n, s, total, turns, scale, angle, tolerance, strength, out) -> count: the strength at "
     "every point from the chord angles turns (2, n) into strength (n); twoscale's corners, in the order "
     "taken, into out (int64, n)"},
    {NULL, NULL, 0, NULL},
};

static struct PyModuleDef module = {PyModuleDef_HEAD_INIT, "_twoscale", "The two-scale corner detector's candidate loop.",
                                    -1, methods};

PyMODINIT_FUNC PyInit__twoscale(void) { return PyModule_Create(&module); }
