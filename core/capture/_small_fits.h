/* Closed-form least-squares fits of a handful of points, for the C inner loops of the capture stages (the
 * C counterparts of core.capture.small_fits): the scatter of the points about their centroid, their total
 * least-squares line from its eigen-decomposition and their rms or largest distance from it, a parabola by
 * its 3 x 3 normal equations.
 *
 * They repeat the Python side's arithmetic operation for operation, so that C and numpy take the same
 * decisions on the same points: numpy's pairwise summation, OpenBLAS's dot and gemv kernels (fused
 * multiply-adds in their order, as the x86-64 builds of numpy 2 call them), Python's math.hypot. Compile
 * the including module with -ffp-contract=off (no fusing beyond what is written here).
 *
 * Points are x, y pairs; `idx` picks m of them (NULL: the first m), summed in that order.
 */
#ifndef GLYPHSMITH_SMALL_FITS_H
#define GLYPHSMITH_SMALL_FITS_H

#include <Python.h>
#include <float.h>
#include <math.h>
#include <string.h>

static inline const double *small_point(const double *pts, const Py_ssize_t *idx, Py_ssize_t k)
{
    return pts + 2 * (idx ? idx[k] : k);
}

/* The larger of a and b as numpy's maximum has it: NaN wins. */
static inline double small_max(double best, double v) { return (v > best || isnan(v)) ? v : best; }

/* numpy's np.add.reduce of n contiguous doubles: pairwise summation, 8 accumulators per block of 128. */
static inline double small_sum(const double *a, Py_ssize_t n)
{
    if (n < 8) {
        double r = 0.0;
        for (Py_ssize_t i = 0; i < n; i++)
            r += a[i];
        return r;
    }
    if (n <= 128) {
        double r[8];
        for (int j = 0; j < 8; j++)
            r[j] = a[j];
        Py_ssize_t i;
        for (i = 8; i < n - n % 8; i += 8)
            for (int j = 0; j < 8; j++)
                r[j] += a[i + j];
        double res = ((r[0] + r[1]) + (r[2] + r[3])) + ((r[4] + r[5]) + (r[6] + r[7]));
        for (; i < n; i++)
            res += a[i];
        return res;
    }
    Py_ssize_t half = n / 2;
    half -= half % 8;
    return small_sum(a, half) + small_sum(a + half, n - half);
}

/* x @ y of two float64 vectors of n entries as OpenBLAS's ddot computes it: blocks of 32 in 4 x 8 lanes,
 * then blocks of 16 in 4 x 4 lanes, a sequential tail, every product fused into its lane's sum. The terms
 * come one at a time (small_dot_add), so that they need not be in an array. */
typedef struct {
    Py_ssize_t n, k, n16, n32; /* terms in all, terms so far, the ends of the blocks of 16 and of 32 */
    double wide[4][8], lane[4][4], dot;
} SmallDot;

static inline void small_dot_start(SmallDot *d, Py_ssize_t n)
{
    memset(d, 0, sizeof *d);
    d->n = n;
    d->n16 = n & -(Py_ssize_t)16;
    d->n32 = n & -(Py_ssize_t)32;
}

/* Where the kernel folds its lanes: the 8-lane sums into 4 lanes after the blocks of 32, the 4 lanes into
 * one sum after the blocks of 16. */
static inline void small_dot_fold(SmallDot *d)
{
    if (d->k == d->n32 && d->k > 0)
        for (int r = 0; r < 4; r++)
            for (int l = 0; l < 4; l++)
                d->lane[r][l] = d->wide[r][l] + d->wide[r][l + 4];
    if (d->k == d->n16 && d->k > 0) {
        double s[4];
        for (int l = 0; l < 4; l++)
            s[l] = ((d->lane[0][l] + d->lane[1][l]) + d->lane[2][l]) + d->lane[3][l];
        d->dot = (s[0] + s[2]) + (s[1] + s[3]);
    }
}

static inline void small_dot_add(SmallDot *d, double x, double y)
{
    small_dot_fold(d);
    Py_ssize_t k = d->k++;
    if (k < d->n32)
        d->wide[(k & 31) >> 3][k & 7] = fma(x, y, d->wide[(k & 31) >> 3][k & 7]);
    else if (k < d->n16)
        d->lane[(k & 15) >> 2][k & 3] = fma(x, y, d->lane[(k & 15) >> 2][k & 3]);
    else
        d->dot = fma(y, x, d->dot);
}

/* The dot product, once all n terms are in. */
static inline double small_dot_end(SmallDot *d)
{
    small_dot_fold(d);
    return d->dot;
}

/* x @ y of two contiguous vectors. */
static inline double small_dot(const double *x, const double *y, Py_ssize_t n)
{
    SmallDot d;
    small_dot_start(&d, n);
    for (Py_ssize_t i = 0; i < n; i++)
        small_dot_add(&d, x[i], y[i]);
    return small_dot_end(&d);
}

/* Column c (0 or 1) of x @ v for x (n,) and v (n, 2), as OpenBLAS's dgemv computes it for two rows. */
static inline double small_dot_column(const double *x, const double *v, Py_ssize_t n, int c)
{
    double t = 0.0;
    Py_ssize_t i = 0;
    for (; i < (n & -(Py_ssize_t)4); i += 4) {
        const double *a = v + 2 * i + c;
        t = t + fma(a[0], x[i], a[2] * x[i + 1]);
        t = t + fma(a[4], x[i + 2], a[6] * x[i + 3]);
    }
    for (; i < n; i++)
        t = fma(v[2 * i + c], x[i], t);
    return t;
}

/* Python's math.hypot (CPython's vector_norm for two coordinates: lossless squares and sums, one
 * differential correction), which rounds differently from the C library's hypot. */
static inline double small_hypot(double x, double y)
{
    x = fabs(x);
    y = fabs(y);
    if (isinf(x) || isinf(y))
        return INFINITY;
    if (isnan(x) || isnan(y))
        return NAN;
    double max = x > y ? x : y;
    if (max == 0.0)
        return 0.0;
    int e;
    frexp(max, &e);
    if (e < -1023) /* subnormal: scale up first (ldexp(1, -e) would overflow) */
        return DBL_MIN * small_hypot(x / DBL_MIN, y / DBL_MIN);
    double scale = ldexp(1.0, -e), csum = 1.0, frac1 = 0.0, frac2 = 0.0, v[2] = {x, y};
    for (int i = 0; i < 2; i++) {
        double t = v[i] * scale;
        double hi = t * t, lo = fma(t, t, -hi); /* the exact square */
        double sum = csum + hi;                    /* the exact sum (csum >= hi) */
        frac1 += lo;
        frac2 += hi - (sum - csum);
        csum = sum;
    }
    double h = sqrt(csum - 1.0 + (frac1 + frac2));
    double hi = -h * h, lo = fma(-h, h, -hi);
    double sum = csum + hi;
    frac1 += lo;
    frac2 += hi - (sum - csum);
    csum = sum;
    h += (csum - 1.0 + (frac1 + frac2)) / (2.0 * h);
    return h / scale;
}

/* numpy's floating remainder (np.mod): the sign of the divisor. */
static inline double small_mod(double a, double b)
{
    double m = fabs(a) < fabs(b) ? a : fmod(a, b); /* fmod is exact: a itself when |a| < |b| */
    if (m != 0.0) {
        if ((b < 0) != (m < 0))
            m += b;
    }
    else
        m = copysign(0.0, b);
    return m;
}

typedef struct {
    double cx, cy;     /* centroid */
    double xx, xy, yy; /* scatter matrix about it */
} Scatter;

/* Centroid and scatter matrix of m >= 1 points (small_fits._scatter: the centroid by numpy's mean over
 * the rows, the matrix by dot products of the offsets). */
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
    SmallDot xx, xy, yy;
    small_dot_start(&xx, m);
    small_dot_start(&xy, m);
    small_dot_start(&yy, m);
    for (Py_ssize_t k = 0; k < m; k++) {
        const double *p = small_point(pts, idx, k);
        double dx = p[0] - sc.cx, dy = p[1] - sc.cy;
        small_dot_add(&xx, dx, dx);
        small_dot_add(&xy, dx, dy);
        small_dot_add(&yy, dy, dy);
    }
    sc.xx = small_dot_end(&xx);
    sc.xy = small_dot_end(&xy);
    sc.yy = small_dot_end(&yy);
    return sc;
}

/* Unit eigenvector (ux, uy) of the larger eigenvalue of the scatter matrix: the line's direction. */
static inline void small_direction(const Scatter *sc, double *ux, double *uy)
{
    double a = sc->xx, b = sc->xy, d = sc->yy;
    double big = 0.5 * (a + d) + small_hypot(0.5 * (a - d), b);
    /* from whichever row of (S - big I) is the better conditioned */
    double vx = a >= d ? big - d : b, vy = a >= d ? b : big - a;
    double n = small_hypot(vx, vy);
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

/* Root-mean-square distance of m >= 1 points to their total least-squares line: from the smaller
 * eigenvalue of the scatter matrix. */
static inline double small_line_rms(const double *pts, const Py_ssize_t *idx, Py_ssize_t m)
{
    Scatter sc = small_scatter(pts, idx, m);
    double small = 0.5 * (sc.xx + sc.yy) - small_hypot(0.5 * (sc.xx - sc.yy), sc.xy);
    return sqrt((small < 0.0 ? 0.0 : small) / (double)m);
}

/* Least-squares coefficients coef[r][c] of values[:, c] ~ c0 + c1 u + c2 u^2 for n points of two values
 * each (small_fits.parabola on an (n, 2) array): abscissae scaled to [-1, 1], the Gram matrix inverted by
 * cofactors. Returns 0, or -1 when u takes (nearly) fewer than three values; small_fits falls back to
 * numpy's lstsq there, the caller chooses its own way out. work holds 2 n doubles. */
static inline int small_parabola(const double *u, const double *values, Py_ssize_t n, double *work, double coef[3][2])
{
    double scale = 0.0;
    for (Py_ssize_t i = 0; i < n; i++)
        if (!(fabs(u[i]) <= scale)) /* np.maximum: NaN wins */
            scale = fabs(u[i]);
    if (scale == 0.0)
        scale = 1.0;
    double *x = work, *x2 = work + n;
    for (Py_ssize_t i = 0; i < n; i++) {
        x[i] = u[i] / scale;
        x2[i] = x[i] * x[i];
    }
    double s0 = (double)n, s1 = small_sum(x, n), s2 = small_sum(x2, n), s3 = small_dot(x2, x, n), s4 = small_dot(x2, x2, n);
    double a00 = s2 * s4 - s3 * s3, a01 = s2 * s3 - s1 * s4, a02 = s1 * s3 - s2 * s2;
    double det = s0 * a00 + s1 * a01 + s2 * a02;
    double big = s0 > 1.0 ? s0 : 1.0;
    if (!(fabs(det) > 1e-12 * (big * big * big)))
        return -1;
    double a11 = s0 * s4 - s2 * s2, a12 = s1 * s2 - s0 * s3, a22 = s0 * s2 - s1 * s1;
    double inv[3][3] = {{a00 / det, a01 / det, a02 / det}, {a01 / det, a11 / det, a12 / det},
                        {a02 / det, a12 / det, a22 / det}};
    double rhs[3][2];
    for (int c = 0; c < 2; c++) {
        double t = 0.0;
        for (Py_ssize_t i = 0; i < n; i++)
            t += values[2 * i + c];
        rhs[0][c] = t;
        rhs[1][c] = small_dot_column(x, values, n, c);
        rhs[2][c] = small_dot_column(x2, values, n, c);
    }
    double unscale[3] = {1.0, scale, scale * scale};
    for (int r = 0; r < 3; r++)
        for (int c = 0; c < 2; c++) /* a 3 x 3 by 3 x 2 product: OpenBLAS fuses each term into the sum */
            coef[r][c] = fma(inv[r][2], rhs[2][c], fma(inv[r][1], rhs[1][c], inv[r][0] * rhs[0][c])) / unscale[r];
    return 0;
}

#endif
