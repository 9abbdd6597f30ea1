/* Arc length on closed point loops for the C inner loops of the capture stages (the arithmetic of
 * core.capture.arclength, which is numpy's: np.mod for wrapping, np.interp between the points). */
#ifndef GLYPHSMITH_ARCLENGTH_H
#define GLYPHSMITH_ARCLENGTH_H

#include <Python.h>
#include <math.h>

/* a mod b with the sign of b, as numpy's remainder has it. */
static inline double loop_mod(double a, double b)
{
    double mod = fmod(a, b);
    if (!b)
        return mod;
    if (mod) {
        if ((b < 0) != (mod < 0))
            mod += b;
    } else {
        mod = copysign(0.0, b);
    }
    return mod;
}

/* The point (out[0], out[1]) of the closed polygon of n >= 1 points at arc length q (any real value; it wraps),
 * s the arc length at each point (ascending from 0) and total the loop's length: np.interp's arithmetic over the
 * points with the first repeated at `total`. */
static inline void loop_point_at(const double *pts, const double *s, Py_ssize_t n, double total, double q,
                                 double *out)
{
    double x = loop_mod(q, total);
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
    /* the last j with xp[j] <= x */
    Py_ssize_t lo = 0, hi = len;
    while (lo < hi) {
        Py_ssize_t mid = lo + ((hi - lo) >> 1);
        if (x >= XP(mid))
            lo = mid + 1;
        else
            hi = mid;
    }
    Py_ssize_t j = lo - 1;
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
 * measuring the whole loop (core.capture.arclength.indices_near). */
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

#endif
