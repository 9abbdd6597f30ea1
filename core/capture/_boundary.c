/* Marching squares for stage 3 (core.capture.boundary), in C: the cell cases, the crossings' sub-pixel
 * positions and the walk that chains them into closed loops. A glyph's boundary has hundreds of crossings; in
 * numpy the walk was a Python loop over them. Also the notch count that tells a twice-quantised binary edge.
 *
 * The field comes padded by one cell of paper (-1) as a C-contiguous float32 buffer; the arithmetic of a
 * crossing's position is float32, as numpy did it on the float32 field. */
#include "_buffers.h"
#include <math.h>
#include <stdint.h>
#include <stdlib.h>

/* Cell edges: 0 top (tl-tr), 1 right (tr-br), 2 bottom (bl-br), 3 left (tl-bl). Case bits: tl 1, tr 2, br 4,
 * bl 8 (set = ink). Each case's (from, to) edge pairs keep the ink on the left. The order of the cases, and
 * of the pairs within a case, fixes where each loop starts (its first crossing in this order). */
static const int CASE_ORDER[14] = {1, 2, 4, 8, 14, 13, 11, 7, 3, 6, 12, 9, 5, 10};
static const int PAIRS[16][2][2] = {
    [1] = {{3, 0}},  [2] = {{0, 1}},  [4] = {{1, 2}},  [8] = {{2, 3}},  [14] = {{0, 3}}, [13] = {{1, 0}},
    [11] = {{2, 1}}, [7] = {{3, 2}},  [3] = {{3, 1}},  [6] = {{0, 2}},  [12] = {{1, 3}}, [9] = {{2, 0}},
    /* saddles: ink joined through the cell (the paper corners cut off), as 8-connected ink is */
    [5] = {{1, 0}, {3, 2}}, [10] = {{0, 3}, {2, 1}},
};
/* saddles whose four corners sum below zero: the ink corners are separate */
static const int SPLIT[16][2][2] = {[5] = {{3, 0}, {1, 2}}, [10] = {{0, 1}, {2, 3}}};

typedef struct {
    Py_ssize_t id, at; /* a crossing's edge id and its position in the walk order */
} Entry;

static int by_id(const void *a, const void *b)
{
    Py_ssize_t x = ((const Entry *)a)->id, y = ((const Entry *)b)->id;
    return (x > y) - (x < y);
}

static Py_ssize_t edge_id(int edge, Py_ssize_t r, Py_ssize_t c, Py_ssize_t w, Py_ssize_t n_h)
{
    switch (edge) {
    case 0:
        return r * w + c;
    case 2:
        return (r + 1) * w + c;
    case 3:
        return n_h + r * w + c;
    default:
        return n_h + r * w + c + 1;
    }
}

/* loops(field, h, w, area) -> (bytearray of (x, y) float64 pairs, list of loop lengths). */
static PyObject *py_loops(PyObject *self, PyObject *args)
{
    PyObject *field_obj;
    Py_ssize_t h, w;
    int area;
    if (!PyArg_ParseTuple(args, "Onnp", &field_obj, &h, &w, &area))
        return NULL;
    if (h < 2 || w < 2) {
        PyErr_SetString(PyExc_ValueError, "loops: the padded field must be at least 2 x 2");
        return NULL;
    }
    Py_buffer view;
    if (PyObject_GetBuffer(field_obj, &view, PyBUF_C_CONTIGUOUS | PyBUF_FORMAT) < 0)
        return NULL;
    if (view.format == NULL || strcmp(view.format, "f") != 0 || view.len < (Py_ssize_t)(h * w * sizeof(float))) {
        PyBuffer_Release(&view);
        PyErr_SetString(PyExc_ValueError, "loops: expected a contiguous float32 field of h x w values");
        return NULL;
    }
    const float *f = view.buf;
    Py_ssize_t cw = w - 1, n_h = h * w, cells = 0, crossings = 0;
    /* the cells the boundary crosses, row-major, with their cases */
    for (Py_ssize_t r = 0; r + 1 < h; r++)
        for (Py_ssize_t c = 0; c < cw; c++) {
            int k = (f[r * w + c] > 0) | (f[r * w + c + 1] > 0) << 1 | (f[(r + 1) * w + c + 1] > 0) << 2 |
                    (f[(r + 1) * w + c] > 0) << 3;
            if (k != 0 && k != 15)
                cells++;
        }
    Py_ssize_t *cell = PyMem_Malloc(sizeof(Py_ssize_t) * (cells + 1));
    unsigned char *kind = PyMem_Malloc(cells + 1);
    Entry *entry = PyMem_Malloc(sizeof(Entry) * (2 * cells + 1));
    Py_ssize_t *dst = PyMem_Malloc(sizeof(Py_ssize_t) * (2 * cells + 1));
    char *seen = PyMem_Calloc(2 * cells + 1, 1);
    PyObject *points = NULL, *lengths = NULL, *result = NULL;
    if (!cell || !kind || !entry || !dst || !seen) {
        PyErr_NoMemory();
        goto done;
    }
    cells = 0;
    for (Py_ssize_t r = 0; r + 1 < h; r++)
        for (Py_ssize_t c = 0; c < cw; c++) {
            int k = (f[r * w + c] > 0) | (f[r * w + c + 1] > 0) << 1 | (f[(r + 1) * w + c + 1] > 0) << 2 |
                    (f[(r + 1) * w + c] > 0) << 3;
            if (k != 0 && k != 15) {
                cell[cells] = r * cw + c;
                kind[cells++] = (unsigned char)k;
            }
        }
    /* the crossings in walk order: case by case, a saddle's joined cells before its split ones, pair by pair */
    for (int o = 0; o < 14; o++) {
        int k = CASE_ORDER[o], saddle = k == 5 || k == 10;
        for (int split = 0; split <= saddle; split++)
            for (int p = 0; p < 1 + saddle; p++)
                for (Py_ssize_t i = 0; i < cells; i++) {
                    if (kind[i] != k)
                        continue;
                    Py_ssize_t r = cell[i] / cw, c = cell[i] % cw;
                    if (saddle) {
                        float corners = f[r * w + c] + f[r * w + c + 1] + f[(r + 1) * w + c] + f[(r + 1) * w + c + 1];
                        if ((corners >= 0) == split)
                            continue;
                    }
                    const int *pair = split ? SPLIT[k][p] : PAIRS[k][p];
                    entry[crossings].id = edge_id(pair[0], r, c, w, n_h);
                    entry[crossings].at = crossings;
                    dst[crossings++] = edge_id(pair[1], r, c, w, n_h);
                }
    }
    /* where each crossing lies: linear interpolation of the field between the two pixel centres, or for an
     * anti-aliased (box-filtered) image the ink between them, which puts the edge 0.5 - (fa + fb) from a paper
     * centre (the field is coverage - 0.5) */
    points = PyByteArray_FromStringAndSize(NULL, (Py_ssize_t)(2 * crossings * sizeof(double)));
    lengths = PyList_New(0);
    if (!points || !lengths)
        goto done;
    double *pos = (double *)PyByteArray_AS_STRING(points), *out = pos;
    Entry *sorted = PyMem_Malloc(sizeof(Entry) * (crossings + 1));
    if (!sorted) {
        PyErr_NoMemory();
        goto done;
    }
    memcpy(sorted, entry, sizeof(Entry) * crossings);
    qsort(sorted, crossings, sizeof(Entry), by_id);
    for (Py_ssize_t start = 0; start < crossings; start++) {
        if (seen[start])
            continue;
        Py_ssize_t count = 0;
        for (Py_ssize_t e = start; !seen[e];) {
            seen[e] = 1;
            Py_ssize_t id = entry[e].id, vertical = id >= n_h, k = vertical ? id - n_h : id;
            Py_ssize_t r = k / w, c = k % w, r2 = vertical ? r + 1 : r, c2 = vertical ? c : c + 1;
            float fa = f[r * w + c], fb = f[r2 * w + c2], t;
            if (area) {
                float sum = fa + fb;
                t = fa > 0 ? 0.5f + sum : 0.5f - sum;
                t = t < 0.0f ? 0.0f : (t > 1.0f ? 1.0f : t);
            } else {
                t = fa / (fa - fb);
            }
            /* padded index -> image pixel frame: padded centre (r, c) is image centre (c - 0.5, r - 0.5) */
            out[0] = (double)c - 0.5 + (double)t * (double)(c2 - c);
            out[1] = (double)r - 0.5 + (double)t * (double)(r2 - r);
            out += 2;
            count++;
            /* the next crossing: the one whose edge starts where this one ends */
            Entry key = {dst[e], 0}, *hit = bsearch(&key, sorted, crossings, sizeof(Entry), by_id);
            if (hit == NULL)
                break; /* an open chain cannot happen on a padded field; stop rather than read wrongly */
            e = hit->at;
        }
        PyObject *n = PyLong_FromSsize_t(count);
        if (!n || PyList_Append(lengths, n) < 0) {
            Py_XDECREF(n);
            PyMem_Free(sorted);
            goto done;
        }
        Py_DECREF(n);
    }
    PyMem_Free(sorted);
    result = Py_BuildValue("OO", points, lengths);
done:
    Py_XDECREF(points);
    Py_XDECREF(lengths);
    PyMem_Free(cell);
    PyMem_Free(kind);
    PyMem_Free(entry);
    PyMem_Free(dst);
    PyMem_Free(seen);
    PyBuffer_Release(&view);
    return result;
}

/* notches(points, n, reach, out) -> count: indices of a closed boundary's one-pixel notches and bumps (see
 * boundary.notches): the steps where the direction of travel along x (then along y) reverses, kept where the
 * next reversal along that axis is less than reach further round the loop. out holds 2 n int64. */
static PyObject *py_notches(PyObject *self, PyObject *args)
{
    PyObject *pts_obj, *out_obj;
    Py_ssize_t n;
    double reach;
    if (!PyArg_ParseTuple(args, "OndO", &pts_obj, &n, &reach, &out_obj))
        return NULL;
    Py_buffer pv, ov;
    if (get_doubles(pts_obj, &pv, 2 * n, 0, "points") < 0)
        return NULL;
    if (PyObject_GetBuffer(out_obj, &ov, PyBUF_C_CONTIGUOUS | PyBUF_FORMAT | PyBUF_WRITABLE) < 0) {
        PyBuffer_Release(&pv);
        return NULL;
    }
    if (ov.itemsize != 8 || ov.len < 2 * n * 8) {
        PyBuffer_Release(&pv);
        PyBuffer_Release(&ov);
        PyErr_SetString(PyExc_ValueError, "notches: out must hold 2 n int64 values");
        return NULL;
    }
    const double *p = pv.buf;
    int64_t *out = ov.buf;
    Py_ssize_t count = 0;
    double *at = PyMem_Malloc(sizeof(double) * (n + 1));
    Py_ssize_t *flips = PyMem_Malloc(sizeof(Py_ssize_t) * (n + 1));
    if (!at || !flips) {
        PyMem_Free(at);
        PyMem_Free(flips);
        PyBuffer_Release(&pv);
        PyBuffer_Release(&ov);
        return PyErr_NoMemory();
    }
    /* arc length at the start of each step (step i runs from point i to point i + 1, round the loop) */
    double total = 0.0;
    for (Py_ssize_t i = 0; i < n; i++) {
        Py_ssize_t j = i + 1 < n ? i + 1 : 0;
        at[i] = total;
        total += hypot(p[2 * j] - p[2 * i], p[2 * j + 1] - p[2 * i + 1]);
    }
    for (int axis = 0; axis < 2; axis++) {
        /* the moving steps whose sign differs from the previous moving step's (the last one, for the first) */
        Py_ssize_t m = 0, last = -1;
        for (Py_ssize_t i = n - 1; i >= 0 && last < 0; i--) {
            Py_ssize_t j = i + 1 < n ? i + 1 : 0;
            if (p[2 * j + axis] - p[2 * i + axis] != 0)
                last = i;
        }
        if (last < 0)
            continue;
        Py_ssize_t lj = last + 1 < n ? last + 1 : 0;
        int prev = p[2 * lj + axis] - p[2 * last + axis] > 0 ? 1 : -1;
        for (Py_ssize_t i = 0; i < n; i++) {
            Py_ssize_t j = i + 1 < n ? i + 1 : 0;
            double step = p[2 * j + axis] - p[2 * i + axis];
            if (step == 0)
                continue;
            int sign = step > 0 ? 1 : -1;
            if (sign != prev)
                flips[m++] = i;
            prev = sign;
        }
        if (m < 2)
            continue;
        for (Py_ssize_t k = 0; k < m; k++) {
            double next = k + 1 < m ? at[flips[k + 1]] : at[flips[0]] + total;
            double gap = fmod(next - at[flips[k]], total);
            if (gap < 0)
                gap += total;
            if (gap < reach)
                out[count++] = flips[k];
        }
    }
    PyMem_Free(at);
    PyMem_Free(flips);
    PyBuffer_Release(&pv);
    PyBuffer_Release(&ov);
    return PyLong_FromSsize_t(count);
}

static PyMethodDef methods[] = {
    {"loops", py_loops, METH_VARARGS,
     "loops(field, h, w, area) -> (bytearray of (x, y) float64 pairs, loop lengths): the closed zero-level "
     "boundaries of a padded float32 field, ink (> 0) on the left"},
    {"notches", py_notches, METH_VARARGS,
     "notches(points, n, reach, out) -> count: one-pixel notches and bumps of a closed boundary, into out"},
    {NULL, NULL, 0, NULL},
};

static struct PyModuleDef module = {PyModuleDef_HEAD_INIT, "_boundary", "Marching squares for stage 3.", -1, methods};

PyMODINIT_FUNC PyInit__boundary(void) { return PyModule_Create(&module); }
