/* Small least-squares fits for the C inner loops of the capture pipeline (core/capture/_*.c), the C
 * counterparts of core.capture.small_fits: the scatter of a handful of points, the rms distance to their
 * total least-squares line, a parabola by its 3 x 3 normal equations.
 *
 * They repeat the Python side's arithmetic operation for operation, so that C and numpy take the same
 * decisions on the same points: numpy's pairwise summation, OpenBLAS's dot and gemv kernels (fused
 * multiply-adds in their order, as the x86-64 builds of numpy 2 call them), Python's math.hypot. The
 * including module must be compiled with -ffp-contract=off (no fusing beyond what is written here).
 *
 * Points are interleaved (x, y) pairs, C-contiguous. Include after Python.h (Py_ssize_t).
 */
#ifndef GLYPHSMITH_SMALL_FITS_H
#define GLYPHSMITH_SMALL_FITS_H

#include <float.h>
#include <math.h>

/* numpy's np.add.reduce of n contiguous doubles: pairwise summation, 8 accumulators per block of 128. */
static inline double sf_sum(const double *a, Py_ssize_t n)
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
    return sf_sum(a, half) + sf_sum(a + half, n - half);
}

/* x @ y of two contiguous float64 vectors as OpenBLAS's ddot computes it (blocks of 32 in 4 x 8 lanes,
 * then blocks of 16 in 4 x 4 lanes, a sequential tail; every product fused into its lane's sum). */
static inline double sf_dot(const double *x, const double *y, Py_ssize_t n)
{
    double dot = 0.0;
    Py_ssize_t n16 = n & -(Py_ssize_t)16, i = 0;
    if (n16) {
        double lane[4][4] = {{0.0}};
        Py_ssize_t n32 = n16 & -(Py_ssize_t)32;
        if (n32) {
            double wide[4][8] = {{0.0}};
            for (; i < n32; i += 32)
                for (int k = 0; k < 4; k++)
                    for (int l = 0; l < 8; l++)
                        wide[k][l] = fma(x[i + 8 * k + l], y[i + 8 * k + l], wide[k][l]);
            for (int k = 0; k < 4; k++)
                for (int l = 0; l < 4; l++)
                    lane[k][l] = wide[k][l] + wide[k][l + 4];
        }
        for (; i < n16; i += 16)
            for (int k = 0; k < 4; k++)
                for (int l = 0; l < 4; l++)
                    lane[k][l] = fma(x[i + 4 * k + l], y[i + 4 * k + l], lane[k][l]);
        double s[4];
        for (int l = 0; l < 4; l++)
            s[l] = ((lane[0][l] + lane[1][l]) + lane[2][l]) + lane[3][l];
        dot = (s[0] + s[2]) + (s[1] + s[3]);
    }
    for (; i < n; i++)
        dot = fma(y[i], x[i], dot);
    return dot;
}

/* Column c (0 or 1) of x @ v for x (n,) and v (n, 2), as OpenBLAS's dgemv computes it for two rows. */
static inline double sf_dot_column(const double *x, const double *v, Py_ssize_t n, int c)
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
static inline double sf_py_hypot(double x, double y)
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
        return DBL_MIN * sf_py_hypot(x / DBL_MIN, y / DBL_MIN);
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
static inline double sf_mod(double a, double b)
{
    double m = fmod(a, b);
    if (m != 0.0) {
        if ((b < 0) != (m < 0))
            m += b;
    }
    else
        m = copysign(0.0, b);
    return m;
}

/* Scatter of n >= 1 points (small_fits._scatter): centroid (cx, cy) and the sums xx, xy, yy of the
 * offsets' products. work holds 2 n doubles (the offsets). */
static inline void sf_scatter(const double *pts, Py_ssize_t n, double *work, double *cx, double *cy, double *xx,
                              double *xy, double *yy)
{
    double sx = 0.0, sy = 0.0;
    for (Py_ssize_t i = 0; i < n; i++) {
        sx += pts[2 * i];
        sy += pts[2 * i + 1];
    }
    *cx = sx / (double)n;
    *cy = sy / (double)n;
    double *dx = work, *dy = work + n;
    for (Py_ssize_t i = 0; i < n; i++) {
        dx[i] = pts[2 * i] - *cx;
        dy[i] = pts[2 * i + 1] - *cy;
    }
    *xx = sf_dot(dx, dx, n);
    *xy = sf_dot(dx, dy, n);
    *yy = sf_dot(dy, dy, n);
}

/* Root-mean-square distance of n >= 1 points to their total least-squares line (small_fits.line_rms):
 * from the smaller eigenvalue of the scatter matrix. work holds 2 n doubles. */
static inline double sf_line_rms(const double *pts, Py_ssize_t n, double *work)
{
    double cx, cy, a, b, d;
    sf_scatter(pts, n, work, &cx, &cy, &a, &b, &d);
    double small = 0.5 * (a + d) - sf_py_hypot(0.5 * (a - d), b);
    if (small < 0.0)
        small = 0.0;
    return sqrt(small / (double)n);
}

/* Least-squares coefficients coef[r][c] of values[:, c] ~ c0 + c1 u + c2 u^2 for n points of two values
 * each (small_fits.parabola on an (n, 2) array): abscissae scaled to [-1, 1], the Gram matrix inverted by
 * cofactors. Returns 0, or -1 when u takes (nearly) fewer than three values; small_fits falls back to
 * numpy's lstsq there, the caller chooses its own way out. work holds 2 n doubles. */
static inline int sf_parabola(const double *u, const double *values, Py_ssize_t n, double *work, double coef[3][2])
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
    double s0 = (double)n, s1 = sf_sum(x, n), s2 = sf_sum(x2, n), s3 = sf_dot(x2, x, n), s4 = sf_dot(x2, x2, n);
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
        rhs[1][c] = sf_dot_column(x, values, n, c);
        rhs[2][c] = sf_dot_column(x2, values, n, c);
    }
    double unscale[3] = {1.0, scale, scale * scale};
    for (int r = 0; r < 3; r++)
        for (int c = 0; c < 2; c++) /* a 3 x 3 by 3 x 2 product: OpenBLAS fuses each term into the sum */
            coef[r][c] = fma(inv[r][2], rhs[2][c], fma(inv[r][1], rhs[1][c], inv[r][0] * rhs[0][c])) / unscale[r];
    return 0;
}

#endif
