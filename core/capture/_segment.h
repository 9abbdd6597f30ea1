/* The nearest point of a line segment, for the C inner loops that measure distances to polylines and paths
 * (the cubic fitter's worst distance, the conic weight search, the corner's hold to the pixel centres). */
#ifndef GLYPHSMITH_SEGMENT_H
#define GLYPHSMITH_SEGMENT_H

/* The offset (dx, dy) from the point of the segment a -> a + e nearest to w, to w (a segment shorter than
 * 1e-6 counts as that long, so a degenerate one is its start point). */
static inline void segment_offset(double ax, double ay, double ex, double ey, double wx, double wy, double *dx,
                                  double *dy)
{
    double ll = ex * ex + ey * ey, rx = wx - ax, ry = wy - ay;
    double u = (rx * ex + ry * ey) / (ll > 1e-12 ? ll : 1e-12);
    u = u < 0.0 ? 0.0 : (u > 1.0 ? 1.0 : u);
    *dx = rx - u * ex;
    *dy = ry - u * ey;
}

#endif
