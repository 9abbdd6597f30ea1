/* Closed-form least-squares fits of a handful of points, for the C inner loops of the capture stages (the
 * method of core.capture.small_fits): a total least-squares line from the eigen-decomposition of the 2 x 2
 * scatter matrix about the centroid.
 *
 * Points are x, y pairs; `idx` picks m of them (NULL: the first m), summed in that order.
 */
#ifndef GLYPHSMITH_SMALL_FITS_H
#define GLYPHSMITH_SMALL_FITS_H

#include <Python.h>
#include <math.h>

typedef struct {
    double cx, cy;      /* centroid */
    double xx, xy, yy;  /* scatter matrix about it */
} Scatter;

static inline const double *small_point(const double *pts, const Py_ssize_t *idx, Py_ssize_t k)
{
    return pts + 2 * (idx ? idx[k] : k);
}

/* The larger of a and b as numpy's maximum has it: NaN wins. */
static inline double small_max(double best, double v) { return (v > best || isnan(v)) ? v : best; }

/* Centroid and scatter matrix of m >= 1 points. */
static inline Scatter small_scatter(const double *pts, const Py_ssize_t *idx, Py_ssize_t m)
{
    Scatter sc = {0.0, 0.0, 0.0, 0.0, 0.0};
    for (Py_ssize_t k = 0; k < m; k++) {
        const double *p = small_point(pts, idx, k);
        sc.cx += p[0];
        sc.cy += p[1];
    }
    sc.cx /= (double)m;
    sc.cy /= (double)m;
    for (Py_ssize_t k = 0; k < m; k++) {
        const double *p = small_point(pts, idx, k);
        double dx = p[0] - sc.cx, dy = p[1] - sc.cy;
        sc.xx += dx * dx;
        sc.xy += dx * dy;
        sc.yy += dy * dy;
    }
    return sc;
}

/* Unit eigenvector (ux, uy) of the larger eigenvalue of the scatter matrix: the line's direction. */
static inline void small_direction(const Scatter *sc, double *ux, double *uy)
{
    double a = sc->xx, b = sc->xy, d = sc->yy;
    double big = 0.5 * (a + d) + hypot(0.5 * (a - d), b);
    /* from whichever row of (S - big I) is the better conditioned */
    double vx = a >= d ? big - d : b, vy = a >= d ? b : big - a;
    double n = hypot(vx, vy);
    if (n > 0) {
        *ux = vx / n;
        *uy = vy / n;
    } else {
        *ux = 1.0;
        *uy = 0.0;
    }
}

/* Largest distance of the points from the line through the scatter's centroid along (ux, uy). */
static inline double small_line_distance(const double *pts, const Py_ssize_t *idx, Py_ssize_t m, const Scatter *sc,
                                         double ux, double uy)
{
    double worst = 0.0;
    for (Py_ssize_t k = 0; k < m; k++) {
        const double *p = small_point(pts, idx, k);
        worst = small_max(worst, fabs((p[0] - sc->cx) * uy - (p[1] - sc->cy) * ux));
    }
    return worst;
}

/* Largest distance of m points from their total least-squares line (0 for fewer than two). */
static inline double small_tls_residual(const double *pts, const Py_ssize_t *idx, Py_ssize_t m)
{
    if (m < 2)
        return 0.0;
    Scatter sc = small_scatter(pts, idx, m);
    double ux, uy;
    small_direction(&sc, &ux, &uy);
    return small_line_distance(pts, idx, m, &sc, ux, uy);
}

#endif
