/*
 * bvh.c — core/fast: the bounding volume hierarchy over a scene's spheres, built
 * once when the scene is loaded (accel.h; walked in accel.c).
 *
 * Each node's box holds its spheres; a node is split at the median of its
 * spheres' centres along the widest axis of those centres, so each level
 * halves the count and the tree is about log2(n / LEAF) deep. The spheres are
 * reordered so that a leaf's spheres sit side by side in the arrays, where
 * the vectorised filter reads them in one pass.
 */
#include "fast.h"

#include <stdlib.h>
#include <string.h>

#define LEAF 8 /* spheres per leaf: one AVX-512 pass of the filter in double */

typedef struct builder {
    rs_accel *A;
    int *idx;  /* sphere order being built */
    real *cen; /* centre of each sphere, 3 per sphere */
} builder;

/* Rearranges idx[lo..hi) so that idx[mid] has the median key along axis,
 * smaller ones before and larger after (Hoare's selection). */
static void select_median(int *idx, const real *cen, int axis, int lo, int hi, int mid)
{
    while (hi - lo > 1) {
        const real pivot = cen[3 * idx[lo + (hi - lo) / 2] + axis];
        int i = lo, j = hi - 1;
        while (i <= j) {
            while (cen[3 * idx[i] + axis] < pivot)
                i++;
            while (cen[3 * idx[j] + axis] > pivot)
                j--;
            if (i <= j) {
                const int t = idx[i];
                idx[i++] = idx[j];
                idx[j--] = t;
            }
        }
        if (mid <= j)
            hi = j + 1;
        else if (mid >= i)
            lo = i;
        else
            return;
    }
}

/* The box of spheres idx[lo..hi), widened by a relative margin far above the
 * rounding of the slab test, so that no ray meeting a sphere misses its box. */
static void box_of(const builder *b, int lo, int hi, rs_bvh_node *n)
{
    for (int i = 0; i < 3; i++) {
        n->lo[i] = (real)INFINITY;
        n->hi[i] = -(real)INFINITY;
    }
    for (int j = lo; j < hi; j++) {
        const int k = b->idx[j];
        const real r = b->A->objects[b->A->sk[k]].u.sphere.radius;
        for (int i = 0; i < 3; i++) {
            n->lo[i] = rs_rmin(n->lo[i], b->cen[3 * k + i] - r);
            n->hi[i] = rs_rmax(n->hi[i], b->cen[3 * k + i] + r);
        }
    }
    for (int i = 0; i < 3; i++) {
        const real pad = 64 * RS_REAL_EPS * (r_fabs(n->lo[i]) + r_fabs(n->hi[i]) + 1);
        n->lo[i] -= pad;
        n->hi[i] += pad;
    }
}

static void build(builder *b, int node, int lo, int hi)
{
    rs_bvh_node *n = &b->A->nodes[node];
    box_of(b, lo, hi, n);
    if (hi - lo <= LEAF) {
        n->start = lo;
        n->count = hi - lo;
        n->first = 0;
        return;
    }
    /* the widest axis of the centres */
    real clo[3], chi[3];
    for (int i = 0; i < 3; i++) {
        clo[i] = (real)INFINITY;
        chi[i] = -(real)INFINITY;
    }
    for (int j = lo; j < hi; j++)
        for (int i = 0; i < 3; i++) {
            clo[i] = rs_rmin(clo[i], b->cen[3 * b->idx[j] + i]);
            chi[i] = rs_rmax(chi[i], b->cen[3 * b->idx[j] + i]);
        }
    int axis = 0;
    for (int i = 1; i < 3; i++)
        if (chi[i] - clo[i] > chi[axis] - clo[axis])
            axis = i;
    const int mid = lo + (hi - lo) / 2;
    select_median(b->idx, b->cen, axis, lo, hi, mid);
    const int first = b->A->nnodes;
    b->A->nnodes += 2;
    n->first = first;
    n->count = 0;
    n->start = 0;
    build(b, first, lo, mid);
    build(b, first + 1, mid, hi);
}

/* Builds A->nodes over A's spheres and puts the spheres in leaf order. */
rs_status rs_bvh_build(rs_accel *A);
rs_status rs_bvh_build(rs_accel *A)
{
    const int n = A->nsph;
    builder b = {A, malloc((size_t)n * sizeof(int)), malloc((size_t)n * 3 * sizeof(real))};
    real *tmp = malloc((size_t)n * sizeof(real));
    int *tmpk = malloc((size_t)n * sizeof(int));
    /* at most 2n/LEAF·2 nodes; 2n is a safe bound */
    A->nodes = malloc((size_t)(2 * n + 1) * sizeof *A->nodes);
    if (!b.idx || !b.cen || !tmp || !tmpk || !A->nodes) {
        free(b.idx);
        free(b.cen);
        free(tmp);
        free(tmpk);
        return RS_ERR_NOMEM;
    }
    for (int i = 0; i < n; i++) {
        b.idx[i] = i;
        b.cen[3 * i] = A->cx[i];
        b.cen[3 * i + 1] = A->cy[i];
        b.cen[3 * i + 2] = A->cz[i];
    }
    A->nnodes = 1;
    build(&b, 0, 0, n);
    /* the arrays in leaf order */
    real *arr[4] = {A->cx, A->cy, A->cz, A->r2};
    for (int a = 0; a < 4; a++) {
        for (int i = 0; i < n; i++)
            tmp[i] = arr[a][b.idx[i]];
        memcpy(arr[a], tmp, (size_t)n * sizeof(real));
    }
    for (int i = 0; i < n; i++)
        tmpk[i] = A->sk[b.idx[i]];
    memcpy(A->sk, tmpk, (size_t)n * sizeof(int));
    free(b.idx);
    free(b.cen);
    free(tmp);
    free(tmpk);
    return RS_OK;
}
