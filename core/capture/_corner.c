/* Inner loops of stage 5's nodes and spans (core.capture.fit), in C: a corner's straight arms and where they
 * meet (corner_meet), its hold to the pixel centres (place_corner), the extrema along a run and where they
 * peak (run_extrema, extremum_position), the points of each span and whether they lie on its chord
 * (_line_fits). Every corner and every span of every glyph runs them on a few tens of points, where numpy's
 * per-call overhead was most of the cost.
 *
 * Arrays come in through the buffer protocol (_buffers.h); results go into buffers the caller allocated.
 */
#include "_arclength.h"
#include "_buffers.h"
#include "_segment.h"
#include "_small_fits.h"

static inline double smaller(double a, double b) { return b < a ? b : a; } /* Python's min(a, b) */

/* Indices k of the points with lo < dist[k] < hi, in order; returns how many. */
static Py_ssize_t select_between(const double *dist, Py_ssize_t n, double lo, double hi, Py_ssize_t *sel)
{
    Py_ssize_t m = 0;
    for (Py_ssize_t k = 0; k < n; k++)
        if (dist[k] > lo && dist[k] < hi)
            sel[m++] = k;
    return m;
}

/* One straight arm of a corner: the points at arc distance `dist` (from the corner, along the arm) between
 * `skip` and the arm's reach. The points the pixel grid cut off next to the corner are skipped (`near`, or
 * half that where a short edge leaves fewer than three points); the arm reaches `far`, and on in steps of
 * 1.5 while a line still fits within `max_residual` (a longer run of pixel steps gives the direction far
 * better than the few steps next to the corner), but never past `limit - skip` (the next corner) or
 * `longest`. Returns the number of points chosen; fills `line` with their total least-squares line
 * (centroid x, y, unit direction x, y) when there are at least two, and `*residual` with their largest
 * distance from it. */
static Py_ssize_t straight_arm(const double *pts, const double *dist, Py_ssize_t n, double near, double far,
                               double limit, double longest, double max_residual, Py_ssize_t *sel,
                               Py_ssize_t *longer, double *line, double *residual)
{
    double skip = near;
    Py_ssize_t m = select_between(dist, n, skip, smaller(far, limit - skip), sel);
    if (m < 3) {
        skip = 0.5 * near;
        m = select_between(dist, n, skip, smaller(far, limit - skip), sel);
    }
    /* the line of the points chosen so far, once known: a longer reach that adds no point keeps it */
    Scatter sc;
    double ux = 1.0, uy = 0.0, stray = 0.0;
    int known = 0;
    double reach = far, end = smaller(limit - skip, longest);
    while (m >= 3 && reach < end) {
        reach *= 1.5;
        Py_ssize_t m2 = select_between(dist, n, skip, smaller(reach, end), longer);
        if (m2 != m || !known) { /* (the reach only grows: as many points are the same points) */
            sc = small_scatter(pts, longer, m2);
            small_direction(&sc, &ux, &uy);
            stray = small_line_distance(pts, longer, m2, &sc, ux, uy);
            known = 1;
        }
        if (stray > max_residual) {
            known = 0;
            break;
        }
        Py_ssize_t *swap = sel;
        sel = longer;
        longer = swap;
        m = m2;
    }
    *residual = 0.0;
    if (m >= 2) {
        if (!known) {
            sc = small_scatter(pts, sel, m);
            small_direction(&sc, &ux, &uy);
            stray = small_line_distance(pts, sel, m, &sc, ux, uy);
        }
        line[0] = sc.cx;
        line[1] = sc.cy;
        line[2] = ux;
        line[3] = uy;
        *residual = stray;
    }
    return m;
}

/* Both straight arms of corner i of the closed loop raw (n points, arc length s at each, total): the points
 * within `longest` along the loop either way (loop_window) are the candidates, each arm limited by the room to
 * the neighbouring corner (room_behind, room_ahead: an arm stops short of it, so the two corners of a serif or a
 * bar end each get their own edge, not the turn beyond it). Fills lines (the arm ahead's line, then behind's,
 * each centroid x, y, direction x, y), residuals (how far each arm's points lie from its line at most) and
 * close with the indices of the points within `far` of the corner either way (ascending), and where both arms
 * have a line, meet with where the lines cross; returns how many points each arm has (a line needs two), how
 * many are close, whether the lines cross (not within ~12 deg of parallel, where no meeting point is
 * reliable) and whether the corner is concave (a right turn on screen, y down: away from the ink on the
 * left). */
typedef struct {
    Py_ssize_t ahead, behind, close;
    int crossing, concave;
} ArmCounts;

static ArmCounts corner_arms(const double *raw, const double *s, Py_ssize_t n, double total, Py_ssize_t i,
                             double near, double far, double longest, double room_behind, double room_ahead,
                             double max_residual, Py_ssize_t *work, double *fwork, double *lines,
                             double *residuals, int64_t *close, double *meet)
{
    Py_ssize_t *window = work, *sel = work + n, *longer = work + 2 * n;
    double *pts = fwork, *ahead = fwork + 2 * n, *behind = fwork + 3 * n;
    Py_ssize_t m = loop_window(s, n, total, i, longest, window);
    ArmCounts c = {0, 0, 0, 0, 0};
    for (Py_ssize_t k = 0; k < m; k++) {
        Py_ssize_t w = window[k];
        double d = s[w] - s[i];
        pts[2 * k] = raw[2 * w];
        pts[2 * k + 1] = raw[2 * w + 1];
        ahead[k] = small_mod(d, total);
        behind[k] = small_mod(-d, total);
        if (ahead[k] < far || behind[k] < far)
            close[c.close++] = w;
    }
    c.ahead = straight_arm(pts, ahead, m, near, far, room_ahead, longest, max_residual, sel, longer, lines,
                           &residuals[0]);
    c.behind = straight_arm(pts, behind, m, near, far, room_behind, longest, max_residual, sel, longer, lines + 4,
                            &residuals[1]);
    if (c.ahead < 2 || c.behind < 2)
        return c;
    const double *ca = lines, *da = lines + 2, *cb = lines + 4, *db = lines + 6, *p = raw + 2 * i;
    double cross = da[0] * db[1] - da[1] * db[0];
    if (!(fabs(cross) < 0.2)) {
        double wx = cb[0] - ca[0], wy = cb[1] - ca[1];
        double t = (wx * db[1] - wy * db[0]) / cross;
        meet[0] = ca[0] + t * da[0];
        meet[1] = ca[1] + t * da[1];
        c.crossing = 1;
    }
    double ux = p[0] - cb[0], uy = p[1] - cb[1], vx = ca[0] - p[0], vy = ca[1] - p[1];
    c.concave = ux * vy - uy * vx > 0;
    return c;
}

static PyObject *py_corner_arms(PyObject *self, PyObject *args)
{
    PyObject *raw_obj, *s_obj, *lines_obj, *res_obj, *close_obj, *meet_obj;
    Py_ssize_t n, i;
    double total, near, far, longest, room_behind, room_ahead, max_residual;
    if (!PyArg_ParseTuple(args, "OOndnddddddOOOO", &raw_obj, &s_obj, &n, &total, &i, &near, &far, &longest,
                          &room_behind, &room_ahead, &max_residual, &lines_obj, &res_obj, &close_obj, &meet_obj))
        return NULL;
    if (i < 0 || i >= n) {
        PyErr_Format(PyExc_ValueError, "corner_arms: corner %zd outside [0, %zd)", i, n);
        return NULL;
    }
    PyObject *objs[] = {raw_obj, s_obj, lines_obj, res_obj, meet_obj};
    Py_ssize_t sizes[] = {2 * n, n, 8, 2, 2};
    const char *names[] = {"raw", "s", "lines", "residuals", "meet"};
    Py_buffer v[6];
    for (int b = 0; b < 5; b++) {
        if (get_doubles(objs[b], &v[b], sizes[b], b >= 2, names[b]) < 0) {
            release_all(v, b);
            return NULL;
        }
    }
    if (get_int64s(close_obj, &v[5], n, 1, "close") < 0) {
        release_all(v, 5);
        return NULL;
    }
    Py_ssize_t *work = PyMem_Malloc((3 * n + 1) * sizeof(Py_ssize_t));
    double *fwork = PyMem_Malloc((4 * n + 1) * sizeof(double));
    PyObject *out = NULL;
    if (work == NULL || fwork == NULL) {
        PyErr_NoMemory();
    } else {
        ArmCounts c = corner_arms(v[0].buf, v[1].buf, n, total, i, near, far, longest, room_behind, room_ahead,
                                  max_residual, work, fwork, v[2].buf, v[3].buf, v[5].buf, v[4].buf);
        out = Py_BuildValue("nnnOO", c.ahead, c.behind, c.close, c.crossing ? Py_True : Py_False,
                            c.concave ? Py_True : Py_False);
    }
    PyMem_Free(work);
    PyMem_Free(fwork);
    release_all(v, 6);
    return out;
}

static PyObject *py_tls_residual(PyObject *self, PyObject *args)
{
    PyObject *pts_obj;
    Py_ssize_t n;
    if (!PyArg_ParseTuple(args, "On", &pts_obj, &n))
        return NULL;
    Py_buffer v;
    if (get_doubles(pts_obj, &v, 2 * n, 0, "points") < 0)
        return NULL;
    double r = small_tls_residual(v.buf, NULL, n);
    PyBuffer_Release(&v);
    return PyFloat_FromDouble(r);
}

static inline double sign(double x) { return x > 0 ? 1.0 : (x < 0 ? -1.0 : x); } /* numpy's: NaN stays NaN */

/* Does a boundary point at height y lie between horizontal neighbours, on a row of centres (y = k + 1/2)? */
static inline int on_row(double y) { return fabs(small_mod(y, 1.0) - 0.5) < 1e-6; }

/* The ink and the paper pixel centre either side of boundary point i of the n in raw (binary crossings: half a
 * pixel along the crossing axis, the one between horizontal neighbours on a row of centres, y = k + 1/2; ink
 * lies on the left of travel, as core.capture.boundary orients it). */
static void centres_beside(const double *raw, Py_ssize_t n, Py_ssize_t i, double *ink, double *paper)
{
    const double *p = raw + 2 * i, *next = raw + 2 * ((i + 1) % n), *prev = raw + 2 * ((i + n - 1) % n);
    int row = on_row(p[1]);
    double hx = row ? 0.5 : 0.0, hy = row ? 0.0 : 0.5;
    /* the axis component of the left of travel on screen (y down), (travel_y, -travel_x) */
    double side = sign(row ? next[1] - prev[1] : -(next[0] - prev[0]));
    ink[0] = p[0] + side * hx;
    ink[1] = p[1] + side * hy;
    paper[0] = p[0] - side * hx;
    paper[1] = p[1] - side * hy;
}

/* Distance of point w from the segment u -> v and on which side of it the point lies (+1 left of travel on
 * screen, y down; -1 right). */
static inline double edge_distance(const double *u, const double *v, const double *w, double *side)
{
    double ex = v[0] - u[0], ey = v[1] - u[1], dx, dy;
    segment_offset(u[0], u[1], ex, ey, w[0], w[1], &dx, &dy);
    *side = -sign(ex * (w[1] - u[1]) - ey * (w[0] - u[0]));
    return hypot(dx, dy);
}

/* Does the path a -> c -> b keep the pixel centre w on its side (want +1: left of travel, the ink; -1: right,
 * the paper), judged by the nearer of the path's two edges? */
static int keeps(const double *a, const double *c, const double *b, const double *w, double want)
{
    double first, second;
    double d1 = edge_distance(a, c, w, &first), d2 = edge_distance(c, b, w, &second);
    return !((d2 < d1 ? second : first) * want < 0);
}

/* How far (0 to 1) corner p may move towards q: the first of 1, 3/4, 1/2, 1/4 where the path behind -> corner
 * -> ahead keeps every pixel centre beside the boundary points idx on its own side, each centre judged where
 * it lies within 1.5 px of p or of the moved corner; 0 where none does. */
static double hold_towards(const double *raw, Py_ssize_t n, const int64_t *idx, Py_ssize_t m, const double *p,
                           const double *q, const double *behind, const double *ahead, double *centres)
{
    /* centres: ink of each point, then paper of each */
    for (Py_ssize_t k = 0; k < m; k++)
        centres_beside(raw, n, idx[k], centres + 2 * k, centres + 2 * (m + k));
    static const double steps[] = {1.0, 0.75, 0.5, 0.25};
    for (int s = 0; s < 4; s++) {
        double lam = steps[s];
        double c[2] = {p[0] + lam * (q[0] - p[0]), p[1] + lam * (q[1] - p[1])};
        int ok = 1;
        for (Py_ssize_t k = 0; k < 2 * m && ok; k++) {
            const double *w = centres + 2 * k;
            if (hypot(w[0] - p[0], w[1] - p[1]) < 1.5 || hypot(w[0] - c[0], w[1] - c[1]) < 1.5)
                ok = keeps(behind, c, ahead, w, k < m ? 1.0 : -1.0);
        }
        if (ok)
            return lam;
    }
    return 0.0;
}

static PyObject *py_hold(PyObject *self, PyObject *args)
{
    PyObject *raw_obj, *idx_obj, *p_obj, *q_obj, *behind_obj, *ahead_obj;
    Py_ssize_t n, m;
    if (!PyArg_ParseTuple(args, "OnOnOOOO", &raw_obj, &n, &idx_obj, &m, &p_obj, &q_obj, &behind_obj, &ahead_obj))
        return NULL;
    Py_buffer v[6];
    if (get_doubles(raw_obj, &v[0], 2 * n, 0, "raw") < 0)
        return NULL;
    if (get_indices(idx_obj, &v[1], m, n, "indices") < 0) {
        release_all(v, 1);
        return NULL;
    }
    PyObject *pairs[] = {p_obj, q_obj, behind_obj, ahead_obj};
    for (int k = 0; k < 4; k++) {
        if (get_doubles(pairs[k], &v[2 + k], 2, 0, "point") < 0) {
            release_all(v, 2 + k);
            return NULL;
        }
    }
    double *centres = PyMem_Malloc((4 * m + 1) * sizeof(double));
    if (centres == NULL) {
        release_all(v, 6);
        return PyErr_NoMemory();
    }
    double lam = hold_towards(v[0].buf, n, v[1].buf, m, v[2].buf, v[3].buf, v[4].buf, v[5].buf, centres);
    PyMem_Free(centres);
    release_all(v, 6);
    return PyFloat_FromDouble(lam);
}

/* The boundary points start .. stop - 1 (indices mod n) between two nodes p0 and p3, less those within cut0 of
 * p0 or cut3 of p3 (a negative cut keeps them all): the points the pixel grid cut off next to a corner say
 * nothing of the edges. Copies them, and the same points of a second loop `also` if given, in order into
 * out and out_also; returns how many. */
static Py_ssize_t span_points(const double *raw, const double *also, Py_ssize_t n, Py_ssize_t start, Py_ssize_t stop,
                              const double *p0, double cut0, const double *p3, double cut3, double *out,
                              double *out_also)
{
    Py_ssize_t m = 0;
    for (Py_ssize_t k = start; k < stop; k++) {
        Py_ssize_t i = ((k % n) + n) % n;
        const double *p = raw + 2 * i;
        if (cut0 >= 0 && !(hypot(p[0] - p0[0], p[1] - p0[1]) > cut0))
            continue;
        if (cut3 >= 0 && !(hypot(p[0] - p3[0], p[1] - p3[1]) > cut3))
            continue;
        out[2 * m] = p[0];
        out[2 * m + 1] = p[1];
        if (also != NULL) {
            out_also[2 * m] = also[2 * i];
            out_also[2 * m + 1] = also[2 * i + 1];
        }
        m++;
    }
    return m;
}

static PyObject *py_span_points(PyObject *self, PyObject *args)
{
    PyObject *raw_obj, *also_obj, *p0_obj, *p3_obj, *out_obj, *out_also_obj;
    Py_ssize_t n, start, stop;
    double cut0, cut3;
    if (!PyArg_ParseTuple(args, "OOnnnOdOdOO", &raw_obj, &also_obj, &n, &start, &stop, &p0_obj, &cut0, &p3_obj,
                          &cut3, &out_obj, &out_also_obj))
        return NULL;
    if (n <= 0 && stop > start) {
        PyErr_SetString(PyExc_ValueError, "span_points: points of an empty loop");
        return NULL;
    }
    Py_ssize_t m = stop > start ? stop - start : 0;
    int with_also = also_obj != Py_None;
    PyObject *objs[] = {raw_obj, p0_obj, p3_obj, out_obj, also_obj, out_also_obj};
    Py_ssize_t sizes[] = {2 * n, 2, 2, 2 * m, 2 * n, 2 * m};
    const char *names[] = {"raw", "p0", "p3", "out", "also", "out_also"};
    Py_buffer v[6];
    int count = with_also ? 6 : 4;
    for (int b = 0; b < count; b++) {
        if (get_doubles(objs[b], &v[b], sizes[b], b == 3 || b == 5, names[b]) < 0) {
            release_all(v, b);
            return NULL;
        }
    }
    Py_ssize_t kept = span_points(v[0].buf, with_also ? v[4].buf : NULL, n, start, stop, v[1].buf, cut0, v[2].buf,
                                  cut3, v[3].buf, with_also ? v[5].buf : NULL);
    release_all(v, count);
    return PyLong_FromSsize_t(kept);
}

/* One extremum candidate of a run: where along it (arc length), at which of its points, the tangent there. */
typedef struct {
    double at;
    Py_ssize_t m;
    double dx, dy;
} Extremum;

/* Points of a run (indices `run` into the smoothed loop sm of n points, in order) with a horizontal or vertical
 * tangent: the derivative over +-h (from the points at arc length s +- h) changes sign along one axis, under
 * ~1.5 deg off the axis counting as on it. Sign changes that come in close pairs (closer than 2h) are noise
 * and cancel; an odd cluster gives one extremum at its middle, at least h from either end of the run and h
 * from the one before. Fills found (capacity 2 * len) in order along the run; returns how many. */
static Py_ssize_t run_extrema(const double *sm, const double *s, Py_ssize_t n, double total, const int64_t *run,
                              Py_ssize_t len, double h, double *work, Extremum *found)
{
    double *der = work, *arc = work + 2 * len, *pos = work + 3 * len;
    Py_ssize_t behind = 0, ahead = 0;
    for (Py_ssize_t k = 0; k < len; k++) {
        double lo[2], hi[2];
        loop_point_at(sm, s, n, total, s[run[k]] - h, &behind, lo);
        loop_point_at(sm, s, n, total, s[run[k]] + h, &ahead, hi);
        der[2 * k] = hi[0] - lo[0];
        der[2 * k + 1] = hi[1] - lo[1];
    }
    /* arc length along the run; a run round the whole loop (one corner, or none) ends at total, not 0 */
    arc[0] = 0.0;
    for (Py_ssize_t k = 1; k < len; k++)
        arc[k] = arc[k - 1] + small_mod(s[run[k]] - s[run[k - 1]], total);
    double length = arc[len - 1];
    Py_ssize_t count = 0;
    for (int axis = 0; axis < 2; axis++) {
        /* sign changes between successive points of nonzero sign, at the middle of the pair */
        Py_ssize_t flips = 0, last = -1;
        double last_sign = 0.0;
        for (Py_ssize_t k = 0; k < len; k++) {
            double v = der[2 * k + axis];
            double sg = sign(fabs(v) < 0.05 * h ? 0.0 : v);
            if (sg == 0)
                continue;
            if (last >= 0 && sg != last_sign)
                pos[flips++] = 0.5 * (arc[k] + arc[last]);
            last = k;
            last_sign = sg;
        }
        int other = 1 - axis;
        for (Py_ssize_t k = 0; k < flips;) {
            Py_ssize_t j = k;
            while (j + 1 < flips && pos[j + 1] - pos[j] < 2 * h)
                j++;
            if ((j - k) % 2 == 0) {
                double at = 0.5 * (pos[k] + pos[j]);
                if (h < at && at < length - h) {
                    Py_ssize_t m = 0;
                    double best = INFINITY;
                    for (Py_ssize_t i = 0; i < len; i++) {
                        double d = fabs(arc[i] - at);
                        if (d < best) {
                            best = d;
                            m = i;
                        }
                    }
                    double t = sign(der[2 * m + other]);
                    Extremum e = {at, m, 0.0, 0.0};
                    (other == 0 ? &e.dx : &e.dy)[0] = t != 0 ? t : 1.0;
                    /* in order of at, after any equal one (a stable sort) */
                    Py_ssize_t i = count++;
                    while (i > 0 && found[i - 1].at > at) {
                        found[i] = found[i - 1];
                        i--;
                    }
                    found[i] = e;
                }
            }
            k = j + 1;
        }
    }
    Py_ssize_t kept = 0;
    double last_at = -INFINITY;
    for (Py_ssize_t k = 0; k < count; k++) {
        if (found[k].at - last_at >= h) {
            found[kept++] = found[k];
            last_at = found[k].at;
        }
    }
    return kept;
}

static PyObject *py_run_extrema(PyObject *self, PyObject *args)
{
    PyObject *sm_obj, *s_obj, *run_obj;
    Py_ssize_t n, len;
    double total, h;
    if (!PyArg_ParseTuple(args, "OOndOnd", &sm_obj, &s_obj, &n, &total, &run_obj, &len, &h))
        return NULL;
    if (len < 1 || n < 1)
        return PyList_New(0);
    Py_buffer v[3];
    if (get_doubles(sm_obj, &v[0], 2 * n, 0, "sm") < 0)
        return NULL;
    if (get_doubles(s_obj, &v[1], n, 0, "s") < 0) {
        release_all(v, 1);
        return NULL;
    }
    if (get_indices(run_obj, &v[2], len, n, "run") < 0) {
        release_all(v, 2);
        return NULL;
    }
    double *work = PyMem_Malloc(4 * len * sizeof(double));
    Extremum *found = PyMem_Malloc(2 * len * sizeof(Extremum));
    PyObject *out = NULL;
    if (work == NULL || found == NULL) {
        PyErr_NoMemory();
    } else {
        const int64_t *run = v[2].buf;
        Py_ssize_t count = run_extrema(v[0].buf, v[1].buf, n, total, run, len, h, work, found);
        out = PyList_New(count);
        for (Py_ssize_t k = 0; out != NULL && k < count; k++) {
            PyObject *item = Py_BuildValue("(Ldd)", (long long)run[found[k].m], found[k].dx, found[k].dy);
            if (item == NULL)
                Py_CLEAR(out);
            else
                PyList_SET_ITEM(out, k, item);
        }
    }
    PyMem_Free(work);
    PyMem_Free(found);
    release_all(v, 3);
    return out;
}

/* Where the boundary near point i of the n in raw peaks across an axis-aligned tangent (`along`: 0 where the
 * tangent is horizontal, 1 vertical): the vertex of the least-squares parabola (small_parabola) of the
 * points within arc length w of it, across against along, a binary staircase's flat top saying little on its
 * own. Writes it to out; raw[i] itself where fewer than five points or less than a pixel along give no
 * parabola, or their abscissae take fewer than three values. */
static void extremum_position(const double *raw, const double *s, Py_ssize_t n, double total, Py_ssize_t i,
                              int along, double w, Py_ssize_t *window, double *work, double *out)
{
    int across = 1 - along;
    double *u = work, *pts = work + n, *scratch = work + 3 * n;
    Py_ssize_t m = loop_window(s, n, total, i, w, window), kept = 0;
    double lo = INFINITY, hi = -INFINITY;
    for (Py_ssize_t k = 0; k < m; k++) {
        const double *p = raw + 2 * window[k];
        double d = fabs(s[window[k]] - s[i]), wrapped = total - d;
        d = (wrapped < d || isnan(wrapped)) ? wrapped : d; /* np.minimum */
        if (!(d <= w))
            continue;
        pts[2 * kept] = p[0];
        pts[2 * kept + 1] = p[1];
        u[kept] = p[along] - raw[2 * i + along];
        lo = small_max(lo, -u[kept]);
        hi = small_max(hi, u[kept]);
        kept++;
    }
    double coef[3][2];
    out[0] = raw[2 * i];
    out[1] = raw[2 * i + 1];
    if (kept < 5 || hi + lo < 1.0 || small_parabola(u, pts, kept, scratch, coef) < 0)
        return;
    double c0 = coef[0][across], c1 = coef[1][across], c2 = coef[2][across];
    double uv = fabs(c2) > 1e-9 ? -c1 / (2 * c2) : 0.0;
    if (fabs(uv) > 0.5 * w)
        uv = 0.0;
    out[along] = raw[2 * i + along] + uv;
    out[across] = c0 + c1 * uv + c2 * uv * uv;
}

static PyObject *py_extremum_position(PyObject *self, PyObject *args)
{
    PyObject *raw_obj, *s_obj, *out_obj;
    Py_ssize_t n, i;
    double total, w;
    int along;
    if (!PyArg_ParseTuple(args, "OOndnidO", &raw_obj, &s_obj, &n, &total, &i, &along, &w, &out_obj))
        return NULL;
    if (i < 0 || i >= n || along < 0 || along > 1) {
        PyErr_Format(PyExc_ValueError, "extremum_position: point %zd of %zd, axis %d", i, n, along);
        return NULL;
    }
    PyObject *objs[] = {raw_obj, s_obj, out_obj};
    Py_ssize_t sizes[] = {2 * n, n, 2};
    const char *names[] = {"raw", "s", "out"};
    Py_buffer v[3];
    for (int b = 0; b < 3; b++) {
        if (get_doubles(objs[b], &v[b], sizes[b], b == 2, names[b]) < 0) {
            release_all(v, b);
            return NULL;
        }
    }
    Py_ssize_t *window = PyMem_Malloc((n + 1) * sizeof(Py_ssize_t));
    double *work = PyMem_Malloc((5 * n + 1) * sizeof(double));
    if (window == NULL || work == NULL)
        PyErr_NoMemory();
    else
        extremum_position(v[0].buf, v[1].buf, n, total, i, along, w, window, work, v[2].buf);
    PyMem_Free(window);
    PyMem_Free(work);
    release_all(v, 3);
    if (PyErr_Occurred())
        return NULL;
    Py_RETURN_NONE;
}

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
    {"corner_arms", py_corner_arms, METH_VARARGS,
     "corner_arms(raw, s, n, total, i, near, far, longest, room_behind, room_ahead, max_residual, lines, "
     "residuals, close, meet) -> (ahead, behind, close, crossing, concave): the straight arms of corner i and "
     "where they meet"},
    {"tls_residual", py_tls_residual, METH_VARARGS,
     "tls_residual(points, n): largest distance of the points from their total least-squares line"},
    {"hold", py_hold, METH_VARARGS,
     "hold(raw, n, indices, m, p, q, behind, ahead) -> lam: how far corner p may move towards q keeping the "
     "pixel centres beside the points on their sides"},
    {"span_points", py_span_points, METH_VARARGS,
     "span_points(raw, also, n, start, stop, p0, cut0, p3, cut3, out, out_also) -> count: the loop's points "
     "start .. stop - 1 farther than the cuts from the nodes, and the same points of also (or None)"},
    {"run_extrema", py_run_extrema, METH_VARARGS,
     "run_extrema(sm, s, n, total, run, len, h) -> [(index, tx, ty)]: the run's points with an axis-aligned "
     "tangent, and that tangent"},
    {"extremum_position", py_extremum_position, METH_VARARGS,
     "extremum_position(raw, s, n, total, i, along, w, out): where the boundary near point i peaks across an "
     "axis-aligned tangent"},
    {"chord_offset", py_chord_offset, METH_VARARGS,
     "chord_offset(points, n, p0, p3, along, floor) -> the largest offset of the points from the chord p0-p3"},
    {NULL, NULL, 0, NULL},
};

static struct PyModuleDef module = {PyModuleDef_HEAD_INIT, "_corner", "Inner loops of stage 5's nodes and spans.", -1,
                                    methods};

PyMODINIT_FUNC PyInit__corner(void) { return PyModule_Create(&module); }
