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

/* The hit point X = P + s·V of each lane, its object's unit outward normal
 * (sphere.c: (X − C)/|X − C|; a plane's N) and whether the checker puts it
 * on a second-colour square (rs_object_odd). j[l] = best[l] + 1 indexes the
 * frame's per-object arrays, 0 for a miss. */
typedef struct hits {
    int one;                  /* 1: every lane on the same object (or every one a miss) */
    int j[W], odd[W];
    real x[W], y[W], z[W];    /* X */
    real nx[W], ny[W], nz[W]; /* the outward normal */
} hits;

/* out[l] = t[j[l]]: an object's number for each lane. When every lane is
 * on the same object (most packets: 32 pixels side by side on the floor,
 * in the sky or inside one sphere) it is one read broadcast, not a read
 * per lane, which the vector units can only do one lane at a time. One
 * body for the reals and for the flags. */
#define FETCH(name, T)                                                                        \
    RS_LANES_INLINE void name(const T *restrict t, const int *restrict j, int one,           \
                              T *restrict out)                                                \
    {                                                                                         \
        if (one) {                                                                            \
            const T v = t[j[0]];                                                              \
            for (int l = 0; l < W; l++)                                                       \
                out[l] = v;                                                                   \
        } else {                                                                              \
            for (int l = 0; l < W; l++)                                                       \
                out[l] = t[j[l]];                                                             \
        }                                                                                     \
    }
FETCH(fetch, real)
FETCH(fetch_int, int)

/* out[l] = t[2j[l] + odd[l]]: the colour of a lane's square, the first or
 * the checker's; on one object, its two colours broadcast and chosen. */
RS_LANES_INLINE void fetch_square(const real *restrict t, const hits *restrict h,
                                  real *restrict out)
{
    if (h->one) {
        const real v0 = t[2 * h->j[0]], v1 = t[2 * h->j[0] + 1];
        for (int l = 0; l < W; l++)
            out[l] = h->odd[l] ? v1 : v0;
    } else {
        for (int l = 0; l < W; l++)
            out[l] = t[2 * h->j[l] + h->odd[l]];
    }
}

RS_LANES_INLINE void hits_at(const rs_packet_frame *F, const rs_packet *restrict p,
                           const int *restrict best, const real *restrict bs, int normals,
                           hits *restrict h)
{
    const real d = (real)1e-6;
    const int j0 = best[0] + 1;
    int one = 1;
    for (int l = 0; l < W; l++) {
        const int j = best[l] + 1;
        h->j[l] = j;
        h->x[l] = p->px[l] + bs[l] * p->vx[l];
        h->y[l] = p->py[l] + bs[l] * p->vy[l];
        h->z[l] = p->pz[l] + bs[l] * p->vz[l];
        h->odd[l] = 0;
        one &= j == j0;
    }
    h->one = one;
    /* some lane on a checkered object, on a sphere */
    int checker[W], sphere[W], checkered = 0, round = 0;
    fetch_int(F->checker, h->j, one, checker);
    fetch_int(F->sphere, h->j, one, sphere);
    for (int l = 0; l < W; l++) {
        checkered |= checker[l];
        round |= sphere[l];
    }
    /* ⌊x/S + δ⌋ + ⌊y/S + δ⌋ + ⌊z/S + δ⌋ odd, δ = 10⁻⁶ (object.c). When every
     * side S is a power of two, x/S and x·(1/S) are the same number (1/S is
     * exact, and both round the same real), and a product is far cheaper. */
    if (checkered && F->checkers == RS_CHECKERS_POW2) {
        real per[W];
        fetch(F->per_square, h->j, one, per);
        for (int l = 0; l < W; l++) {
            const real n = r_floor(h->x[l] * per[l] + d) + r_floor(h->y[l] * per[l] + d) +
                           r_floor(h->z[l] * per[l] + d);
            h->odd[l] = checker[l] & (r_fabs(n - 2 * r_floor(n / 2)) == 1);
        }
    } else if (checkered && F->checkers == RS_CHECKERS_ANY) {
        real S[W];
        fetch(F->square, h->j, one, S);
        for (int l = 0; l < W; l++) {
            const real n =
                r_floor(h->x[l] / S[l] + d) + r_floor(h->y[l] / S[l] + d) + r_floor(h->z[l] / S[l] + d);
            h->odd[l] = checker[l] & (r_fabs(n - 2 * r_floor(n / 2)) == 1);
        }
    }
    if (!normals)
        return;
    /* a sphere's centre, a plane's unit normal */
    real ox[W], oy[W], oz[W];
    fetch(F->ox, h->j, one, ox);
    fetch(F->oy, h->j, one, oy);
    fetch(F->oz, h->j, one, oz);
    if (!round) {
        /* planes only: their normals as given, no square root to take */
        for (int l = 0; l < W; l++) {
            h->nx[l] = ox[l];
            h->ny[l] = oy[l];
            h->nz[l] = oz[l];
        }
        return;
    }
    for (int l = 0; l < W; l++) {
        const real dx = h->x[l] - ox[l], dy = h->y[l] - oy[l], dz = h->z[l] - oz[l];
        const real inv = 1 / r_sqrt(dx * dx + dy * dy + dz * dz);
        const int sph = sphere[l];
        h->nx[l] = sph ? dx * inv : ox[l];
        h->ny[l] = sph ? dy * inv : oy[l];
        h->nz[l] = sph ? dz * inv : oz[l];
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
    if (h.one) {
        const uint32_t c0 = packed[2 * h.j[0]], c1 = packed[2 * h.j[0] + 1];
        for (int l = 0; l < W; l++)
            out[l] = best[l] < 0 ? background : h.odd[l] ? c1 : c0;
    } else {
        for (int l = 0; l < W; l++)
            out[l] = best[l] < 0 ? background : packed[2 * h.j[l] + h.odd[l]];
    }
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
    /* rs_surface_at's scale takes the larger of max3(P) and max3(X); P is Po */
    const real ambient = F->ambient, sa = F->po_scale;
    real ar[W], ag[W], ab[W], kd[W], off[W];
    int inside[W];
    int hit[W];
    fetch_square(F->alr, &h, ar);
    fetch_square(F->alg, &h, ag);
    fetch_square(F->alb, &h, ab);
    fetch(F->diffuse, h.j, h.one, kd);
    for (int l = 0; l < W; l++) {
        hit[l] = (best[l] >= 0) & (l < n);
        /* rs_surface_at: N turned towards the ray's side, and the scale of X */
        inside[l] = p->vx[l] * h.nx[l] + p->vy[l] * h.ny[l] + p->vz[l] * h.nz[l] > 0;
        const real sb = rs_lanes_max3(h.x[l], h.y[l], h.z[l]);
        const real scale = sa > sb ? sa : sb;
        /* rs_ray_origin's offset, 16 ulps of the scale */
        off[l] = 16 * RS_REAL_EPS * (scale > (real)1 / 32 ? scale : (real)1 / 32);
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
            /* N·L with N = ±n, the normal turned to the ray's side: each
             * product and sum of (−n)·L is that of n·L negated, exactly, so
             * N·L is ±(L·n), the dot product rs_ray_origin takes below */
            const real ld = sh.vx[l] * h.nx[l] + sh.vy[l] * h.ny[l] + sh.vz[l] * h.nz[l];
            NL[l] = inside[l] ? -ld : ld;
            on[l] = hit[l] & (NL[l] > 0) & (NL[l] < (real)INFINITY);
            cast += (unsigned)on[l];
            /* rs_ray_origin: X moved off the surface to the side L goes */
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

/* The 8-bit sRGB value of each lane, as shade.c's channel() gives it:
 * ⌊255·enc(v) + ½⌋, enc(v) = 12.92·v up to 0.0031308 and 1.055·v^(1/2.4) −
 * 0.055 above. pow is out of the vector units' reach, so each lane forms
 * y ≈ 255·enc(v) + ½ in single precision, v = 2^e·m with
 * v^(1/2.4) = 2^((e + log2 m)/2.4), log2 and 2^x by polynomials; y is
 * within 10⁻⁴ of the true value (7.6·10⁻⁵ at worst over every 7th float of
 * (0.0031308, 1), tests/core/test_packet.c; docs/performance.md), and the
 * linear part within 10⁻⁵, so when y lies farther than UNSURE from a whole
 * number, ⌊y⌋ is channel()'s value. A lane nearer than that (about 1 in
 * 1 000) asks the thresholds of rs_accel, found with pow itself (accel.c). */
#define UNSURE 5e-4f

/* y for N values of v in (0.0031308, 1), as float. The polynomials are
 * taken by Estrin's scheme, in pairs and squares, not by Horner's chain,
 * and a packet's three channels go through at once: each step then waits
 * on few others, where a chain of a dozen dependent operations per lane
 * kept the vector units idle. */
#define NY (3 * W)

/* A lane's float and its bits, the same storage read either way (C11
 * 6.5.2.3): no copy between them. */
typedef union lanes_bits {
    float f[NY];
    uint32_t u[NY];
} lanes_bits;

RS_LANES_INLINE void srgb_approx(const float *restrict x, float *restrict y)
{
    lanes_bits m, two_k;
    float k[NY], f[NY];
    int32_t e[NY];
    for (int l = 0; l < NY; l++) {
        /* v = 2^e·m, m in [1, 2), then in [√½, √2) for a polynomial about 1 */
        m.f[l] = x[l];
        e[l] = (int32_t)(m.u[l] >> 23) - 127;
        m.u[l] = (m.u[l] & 0x7fffffu) | 0x3f800000u;
    }
    for (int l = 0; l < NY; l++) {
        const int big = m.f[l] > 1.41421356f;
        const float z = (big ? m.f[l] * 0.5f : m.f[l]) - 1; /* exact: within a factor 2 of 1 */
        /* log2(1 + z) = z·P(z): Chebyshev interpolation on [√½ − 1, √2 − 1], error 6·10⁻⁷ */
        const float z2 = z * z, z4 = z2 * z2;
        const float P = (1.44269652f + z * -0.721360179f) + z2 * (0.480613125f + z * -0.359524455f) +
                        z4 * ((0.296119557f + z * -0.267963871f) + z2 * 0.168186591f);
        const float w = ((float)(e[l] + big) + z * P) * (1 / 2.4f); /* log2(v^(1/2.4)), in (−3.5, 0] */
        k[l] = floorf(w + 0.5f);
        f[l] = w - k[l]; /* in [−½, ½] */
        two_k.u[l] = (uint32_t)((int32_t)k[l] + 127) << 23; /* 2^k, k in [−4, 0] */
    }
    for (int l = 0; l < NY; l++) {
        /* 2^t on [−½, ½]: Chebyshev interpolation, relative error 10⁻⁷ */
        const float t = f[l], t2 = t * t;
        const float E2 = (1.00000008f + t * 0.693147188f) + t2 * (0.240221075f + t * 0.0555035711f) +
                         t2 * t2 * (0.00967603192f + t * 0.00133908634f);
        /* 255·(1.055·p − 0.055) + ½ */
        y[l] = E2 * two_k.f[l] * (255 * 1.055f) + (0.5f - 255 * 0.055f);
    }
}

RS_PACKET_CLONES
void rs_packet_srgb_y(const float *x, float *y)
{
    srgb_approx(x, y);
}

RS_PACKET_CLONES
void rs_packet_pack(const rs_accel *A, const real *r, const real *g, const real *b,
                    uint32_t *restrict out)
{
    const real *v[3] = {r, g, b};
    float xf[NY], y[NY], p[NY];
    int val[NY], near[NY];
    for (int ch = 0; ch < 3; ch++)
        for (int l = 0; l < W; l++)
            xf[ch * W + l] = (float)v[ch][l];
    for (int i = 0; i < NY; i++) /* a lane off the power's range takes a quiet 0.5 through it */
        p[i] = (xf[i] > 0.0031308f) & (xf[i] < 1) ? xf[i] : 0.5f;
    srgb_approx(p, y);
    flag unsure = 0;
    for (int i = 0; i < NY; i++) {
        const float x = xf[i];
        /* the linear part, 12.92·v, within 10⁻⁵ of channel()'s value in
         * single precision; a v within float's rounding of the bend may sit
         * on the other side of it, and asks the thresholds. Off (0, 1) (NaN
         * and ±∞ too) y is not used: it is the linear part's of 0 or the
         * power's of 0.5 there, so that the conversion to int always has a
         * value in its range. */
        const float xs = x > 0 ? x : 0;
        const float yi = x <= 0.0031308f ? xs * (12.92f * 255) + 0.5f : y[i];
        const int k = (int)yi;
        const float fr = yi - (float)k;
        const int part = (x > 0) & (x < 1);
        const int bend = (x > 0.0031308f - 1e-9f) & (x < 0.0031308f + 1e-9f);
        near[i] = part & ((fr < UNSURE) | (fr > 1 - UNSURE) | bend);
        unsure |= (flag)near[i];
        /* channel(): 0 for v ≤ 0 and NaN, 255 from 1 (and from the v below 1
         * that round to 1 in float: their y is 255.5 less a trifle) */
        val[i] = x >= 1 ? 255 : part ? k : 0;
    }
    if (unsure)
        for (int i = 0; i < NY; i++)
            if (near[i])
                val[i] = (int)rs_accel_channel8(A, v[i / W][i % W]);
    for (int l = 0; l < W; l++)
        out[l] = (uint32_t)val[l] << 16 | (uint32_t)val[W + l] << 8 | (uint32_t)val[2 * W + l];
}
