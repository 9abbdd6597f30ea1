/* Arc length on closed point loops for the C inner loops of the capture stages (the arithmetic of
 * core.capture.arclength, which is numpy's: np.mod for wrapping (small_mod), np.interp between the points). */
#ifndef GLYPHSMITH_ARCLENGTH_H
#define GLYPHSMITH_ARCLENGTH_H

#include "_small_fits.h" /* small_mod */

/* The point (out[0], out[1]) of the closed polygon of n >= 1 points at arc length q (any real value; it wraps),
 * s the arc length at each point (ascending from 0) and total the loop's length: np.interp's arithmetic over the
 * points with the first repeated at `total`. *guess is the edge the previous query fell on (0 at first), where
 * successive queries along the loop find the next one in a step or two; it is updated. */
static inline void loop_point_at(const double *pts, const double *s, Py_ssize_t n, double total, double q,
                                 Py_ssize_t *guess, double *out)
{
    double x = small_mod(q, total);
    if (isnan(x)) {
        out[0] = out[1] = x;
        return;
    }
    /* xp = s[0..n-1], total; fp = pts[0..n-1], pts[0] */
#define XP(k) ((k) < n ? s[k] : total)
#define FP(k, c) ((k) < n ? pts[2 * (k) + (c)] : pts[c])
    Py_ssize_t len = n + 1;
    if (x > XP(len - 1)) {
        out[0] = FP(len - 1, 0);
        out[1] = FP(len - 1, 1);
        return;
    }
    if (x < XP(0)) {
        out[0] = FP(0, 0);
        out[1] = FP(0, 1);
        return;
    }
    /* the last j with xp[j] <= x (a single one: np.interp's search finds the same) */
    Py_ssize_t j = *guess;
    for (int step = 0; step < 2 && j >= 0 && j < len && XP(j) <= x && j + 1 < len && XP(j + 1) <= x; step++)
        j++;
    if (!(j >= 0 && j < len && XP(j) <= x && (j + 1 == len || x < XP(j + 1)))) {
        Py_ssize_t lo = 0, hi = len;
        while (lo < hi) {
            Py_ssize_t mid = lo + ((hi - lo) >> 1);
            if (x >= XP(mid))
                lo = mid + 1;
            else
                hi = mid;
        }
        j = lo - 1;
    }
    *guess = j;
    for (int c = 0; c < 2; c++) {
        if (j == len - 1 || XP(j) == x) {
            out[c] = FP(j, c);
            continue;
        }
        double slope = (FP(j + 1, c) - FP(j, c)) / (XP(j + 1) - XP(j));
        double r = slope * (x - XP(j)) + FP(j, c);
        if (isnan(r)) {
            r = slope * (x - XP(j + 1)) + FP(j + 1, c);
            if (isnan(r) && FP(j, c) == FP(j + 1, c))
                r = FP(j, c);
        }
        out[c] = r;
    }
#undef XP
#undef FP
}

/* The first index k of the ascending s[0..n-1] with s[k] >= v (right: s[k] > v), as np.searchsorted. */
static inline Py_ssize_t loop_search(const double *s, Py_ssize_t n, double v, int right)
{
    Py_ssize_t lo = 0, hi = n;
    while (lo < hi) {
        Py_ssize_t mid = lo + ((hi - lo) >> 1);
        if (right ? s[mid] <= v : s[mid] < v)
            lo = mid + 1;
        else
            hi = mid;
    }
    return lo;
}

/* Indices (ascending) of a closed loop's points within about `reach` of point i along it, into out (room for
 * n); returns how many: every point within reach and perhaps a few just beyond, found by bisection instead of
 * measuring the whole loop. */
static inline Py_ssize_t loop_window(const double *s, Py_ssize_t n, double total, Py_ssize_t i, double reach,
                                     Py_ssize_t *out)
{
    double lo_s = s[i] - reach - 1.0, hi_s = s[i] + reach + 1.0;
    Py_ssize_t m = 0;
    if (hi_s - lo_s >= total) {
        for (Py_ssize_t k = 0; k < n; k++)
            out[m++] = k;
        return m;
    }
    Py_ssize_t lo = loop_search(s, n, lo_s, 0), hi = loop_search(s, n, hi_s, 0);
    Py_ssize_t head = hi_s > total ? loop_search(s, n, hi_s - total, 1) : 0; /* wrapped past the end */
    Py_ssize_t tail = lo_s < 0 ? loop_search(s, n, lo_s + total, 0) : n;  /* wrapped before the start */
    /* the three ranges are disjoint and in order; kept so even where s or total is not finite */
    lo = lo > head ? lo : head;
    hi = hi > lo ? hi : lo;
    tail = tail > hi ? tail : hi;
    for (Py_ssize_t k = 0; k < head; k++)
        out[m++] = k;
    for (Py_ssize_t k = lo; k < hi; k++)
        out[m++] = k;
    for (Py_ssize_t k = tail; k < n; k++)
        out[m++] = k;
    return m;
}

/* The arc length at each of the n points (x, y pairs) into s, from 0, and the length of the polyline
 * through them (a closed loop's closing edge included): the hypot of each edge, summed in order. */
static inline double loop_lengths(const double *pts, Py_ssize_t n, int closed, double *s)
{
    double total = 0.0;
    for (Py_ssize_t k = 0; k < n; k++) {
        s[k] = total;
        Py_ssize_t next = k + 1 < n ? k + 1 : 0;
        if (k + 1 < n || closed)
            total += hypot(pts[2 * next] - pts[2 * k], pts[2 * next + 1] - pts[2 * k + 1]);
    }
    return total;
}

#endif
