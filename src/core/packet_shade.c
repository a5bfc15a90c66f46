/*
 * packet_shade.c — core: the colour of each pixel of a packet once its
 * nearest hits are known (packet.h): the flat colour, or Lambert's shading
 * with its shadow rays, and the 8-bit sRGB value.
 *
 * Layer: core (C11 + libm). Depends on packet.h.
 *
 * Each lane repeats, operation by operation, what the per-ray engine does
 * for its pixel: sphere.c's normal, rs_object_odd's checker, rs_surface_at,
 * rs_light_at, rs_ray_origin, rs_lambert_term in effects_path.h's order, and
 * channel8 of accel.c for the 8-bit value.
 */
#include "packet.h"

#define W RS_PW

/* max(|x|, |y|, |z|) as shade.c's max3 chooses it. */
RS_LANES_INLINE real max3(real x, real y, real z)
{
    const real ax = r_fabs(x), ay = r_fabs(y), az = r_fabs(z);
    return ax > ay ? (ax > az ? ax : az) : (ay > az ? ay : az);
}

/* The hit point X = P + s·V of each lane, its object's unit outward normal
 * (sphere.c: (X − C)/|X − C|; a plane's N) and whether the checker puts it
 * on a second-colour square (rs_object_odd). j[l] = best[l] + 1 indexes the
 * frame's per-object arrays, 0 for a miss. */
typedef struct hits {
    int j[W], odd[W];
    real x[W], y[W], z[W];    /* X */
    real nx[W], ny[W], nz[W]; /* the outward normal */
} hits;

RS_LANES_INLINE void hits_at(const rs_packet_frame *F, const rs_packet *restrict p,
                           const int *restrict best, const real *restrict bs, int normals,
                           hits *restrict h)
{
    const real *restrict square = F->square, *restrict per = F->per_square;
    const int *restrict checker = F->checker;
    const int *restrict sphere = F->sphere;
    const real d = (real)1e-6;
    int checkered = 0, round = 0; /* some lane on a checkered object, on a sphere */
    for (int l = 0; l < W; l++) {
        const int j = best[l] + 1;
        h->j[l] = j;
        h->x[l] = p->px[l] + bs[l] * p->vx[l];
        h->y[l] = p->py[l] + bs[l] * p->vy[l];
        h->z[l] = p->pz[l] + bs[l] * p->vz[l];
        h->odd[l] = 0;
        checkered |= checker[j];
        round |= sphere[j];
    }
    /* ⌊x/S + δ⌋ + ⌊y/S + δ⌋ + ⌊z/S + δ⌋ odd, δ = 10⁻⁶ (object.c). When every
     * side S is a power of two, x/S and x·(1/S) are the same number (1/S is
     * exact, and both round the same real), and a product is far cheaper. */
    if (checkered && F->checkers == RS_CHECKERS_POW2) {
        for (int l = 0; l < W; l++) {
            const int j = h->j[l];
            const real n = r_floor(h->x[l] * per[j] + d) + r_floor(h->y[l] * per[j] + d) +
                           r_floor(h->z[l] * per[j] + d);
            h->odd[l] = checker[j] & (r_fabs(n - 2 * r_floor(n / 2)) == 1);
        }
    } else if (checkered && F->checkers == RS_CHECKERS_ANY) {
        for (int l = 0; l < W; l++) {
            const int j = h->j[l];
            const real S = square[j];
            const real n = r_floor(h->x[l] / S + d) + r_floor(h->y[l] / S + d) + r_floor(h->z[l] / S + d);
            h->odd[l] = checker[j] & (r_fabs(n - 2 * r_floor(n / 2)) == 1);
        }
    }
    if (!normals)
        return;
    const real *restrict ox = F->ox, *restrict oy = F->oy, *restrict oz = F->oz;
    if (!round) {
        /* planes only: their normals as given, no square root to take */
        for (int l = 0; l < W; l++) {
            const int j = h->j[l];
            h->nx[l] = ox[j];
            h->ny[l] = oy[j];
            h->nz[l] = oz[j];
        }
        return;
    }
    for (int l = 0; l < W; l++) {
        const int j = h->j[l];
        const real dx = h->x[l] - ox[j], dy = h->y[l] - oy[j], dz = h->z[l] - oz[j];
        const real inv = 1 / r_sqrt(dx * dx + dy * dy + dz * dz);
        const int sph = sphere[j];
        h->nx[l] = sph ? dx * inv : ox[j];
        h->ny[l] = sph ? dy * inv : oy[j];
        h->nz[l] = sph ? dz * inv : oz[j];
    }
}

RS_PACKET_CLONES
void rs_packet_flat(const rs_packet_frame *F, const rs_packet *p, const int *best, const real *bs,
                    uint32_t *restrict out)
{
    hits h;
    hits_at(F, p, best, bs, 0, &h);
    const uint32_t *restrict packed = F->packed, background = F->background;
    /* if (intersec(V)) putpixel(x,y,cor); */
    for (int l = 0; l < W; l++)
        out[l] = best[l] < 0 ? background : packed[2 * h.j[l] + h.odd[l]];
}

/* Lambert's shading of the lanes below n (effects_path.h with FX_LIGHT 1):
 * ambient K·albedo, then each light the surface faces, and with shadows
 * sees. Linear light into r, g, b; the shadow rays cast are added to
 * *shadow_rays. */
RS_PACKET_CLONES
void rs_packet_lambert(const rs_packet_frame *F, const rs_packet *restrict p, int n,
                       const int *restrict best, const real *restrict bs, real *restrict r,
                       real *restrict g, real *restrict b, unsigned long long *shadow_rays)
{
    hits h;
    hits_at(F, p, best, bs, 1, &h);
    const real *restrict alr = F->alr, *restrict alg = F->alg, *restrict alb = F->alb;
    const real *restrict diffuse = F->diffuse, ambient = F->ambient;
    real Nx[W], Ny[W], Nz[W], ar[W], ag[W], ab[W], kd[W], off[W];
    int hit[W];
    for (int l = 0; l < W; l++) {
        const int j = h.j[l], a = 2 * j + h.odd[l];
        hit[l] = (best[l] >= 0) & (l < n);
        /* rs_surface_at: N turned towards the ray's side, and the scale of X */
        const int inside = p->vx[l] * h.nx[l] + p->vy[l] * h.ny[l] + p->vz[l] * h.nz[l] > 0;
        Nx[l] = inside ? -h.nx[l] : h.nx[l];
        Ny[l] = inside ? -h.ny[l] : h.ny[l];
        Nz[l] = inside ? -h.nz[l] : h.nz[l];
        const real sa = max3(p->px[l], p->py[l], p->pz[l]), sb = max3(h.x[l], h.y[l], h.z[l]);
        const real scale = sa > sb ? sa : sb;
        /* rs_ray_origin's offset, 16 ulps of the scale */
        off[l] = 16 * RS_REAL_EPS * (scale > (real)1 / 32 ? scale : (real)1 / 32);
        ar[l] = alr[a];
        ag[l] = alg[a];
        ab[l] = alb[a];
        kd[l] = diffuse[j];
        r[l] = ar[l] * ambient;
        g[l] = ag[l] * ambient;
        b[l] = ab[l] * ambient;
    }
    for (int i = 0; i < F->nlights; i++) {
        const real qx = F->lpx[i], qy = F->lpy[i], qz = F->lpz[i];
        real NL[W], dist[W];
        int on[W], blocked[W];
        rs_packet sh;
        unsigned cast = 0;
        for (int l = 0; l < W; l++) {
            /* rs_light_at: L = (light − X)/|light − X|, N·L */
            const real tx = qx - h.x[l], ty = qy - h.y[l], tz = qz - h.z[l];
            dist[l] = r_sqrt(tx * tx + ty * ty + tz * tz);
            const real inv = 1 / dist[l];
            sh.vx[l] = tx * inv;
            sh.vy[l] = ty * inv;
            sh.vz[l] = tz * inv;
            NL[l] = Nx[l] * sh.vx[l] + Ny[l] * sh.vy[l] + Nz[l] * sh.vz[l];
            on[l] = hit[l] & (NL[l] > 0) & (NL[l] < (real)INFINITY);
            cast += (unsigned)on[l];
            /* rs_ray_origin: X moved off the surface to the side L goes */
            const real ld = sh.vx[l] * h.nx[l] + sh.vy[l] * h.ny[l] + sh.vz[l] * h.nz[l];
            const real o = ld > 0 ? off[l] : -off[l];
            sh.px[l] = h.x[l] + h.nx[l] * o;
            sh.py[l] = h.y[l] + h.ny[l] * o;
            sh.pz[l] = h.z[l] + h.nz[l] * o;
        }
        if (F->shadows) {
            *shadow_rays += cast;
            rs_packet_blocked(F, &sh, dist, on, blocked);
            for (int l = 0; l < W; l++)
                on[l] &= !blocked[l];
        }
        const real cr = F->lr[i], cg = F->lg[i], cb = F->lb[i];
        for (int l = 0; l < W; l++) {
            /* rs_lambert_term: (albedo·light)·(diffuse·N·L), added */
            const real k = kd[l] * NL[l];
            r[l] = on[l] ? r[l] + ar[l] * cr * k : r[l];
            g[l] = on[l] ? g[l] + ag[l] * cg * k : g[l];
            b[l] = on[l] ? b[l] + ab[l] * cb * k : b[l];
        }
    }
    const real bgr = F->bgr, bgg = F->bgg, bgb = F->bgb;
    for (int l = 0; l < W; l++) {
        r[l] = best[l] < 0 ? bgr : r[l];
        g[l] = best[l] < 0 ? bgg : g[l];
        b[l] = best[l] < 0 ? bgb : b[l];
    }
}

/* accel.c's channel8 for each lane. Its value for v in bin j is the bin's
 * value plus the steps up to the thresholds v has reached, and a bin spans
 * at most two steps (tests/core/test_packet.c checks the table), so it is
 * bin + [v ≥ t1] + [v ≥ t2] with the bin's next two thresholds t1 ≤ t2:
 * three numbers side by side (accel.h, srgb8_step), read at once rather
 * than a chain of reads each waiting for the last. The bins and the sums
 * are vector loops; the reads between them are a plain loop of loads, as
 * gcc would gather them one load per lane anyway (docs/performance.md). */
RS_PACKET_CLONES
void rs_packet_pack(const rs_accel *A, const real *r, const real *g, const real *b,
                    uint32_t *restrict out)
{
    const real *restrict step = A->srgb8_step;
    const real *v[3] = {r, g, b};
    real u[3][W], t0[3][W], t1[3][W], t2[3][W];
    int j[3][W];
    for (int ch = 0; ch < 3; ch++)
        for (int l = 0; l < W; l++) {
            const real x = v[ch][l];
            u[ch][l] = x > 0 ? (x < 1 ? x : 0) : 0; /* NaN: 0, as channel8 */
            j[ch][l] = 3 * (int)(u[ch][l] * RS_SRGB8_BINS);
        }
    for (int ch = 0; ch < 3; ch++)
        for (int l = 0; l < W; l++) {
            const real *st = step + j[ch][l];
            t0[ch][l] = st[0];
            t1[ch][l] = st[1];
            t2[ch][l] = st[2];
        }
    for (int l = 0; l < W; l++)
        out[l] = 0;
    for (int ch = 0; ch < 3; ch++)
        for (int l = 0; l < W; l++) {
            const real x = v[ch][l], w = u[ch][l];
            const real i = t0[ch][l] + (w >= t1[ch][l] ? 1 : 0) + (w >= t2[ch][l] ? 1 : 0);
            out[l] |= (uint32_t)(int)(x >= 1 ? 255 : x > 0 ? i : 0) << (16 - 8 * ch);
        }
}
