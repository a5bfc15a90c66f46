/*
 * packet_shade.c — core/fast: the colour of each pixel of a packet once its
 * nearest hits are known (packet.h): the flat colour, or Lambert's shading
 * with its shadow rays (the 8-bit value is packet_pack.c's).
 *
 * Each lane repeats, operation by operation, what the per-ray engine does
 * for its pixel: sphere.c's normal, rs_object_odd's checker, rs_surface_at,
 * rs_light_at, rs_ray_origin, rs_lambert_term in effects_path.h's order;
 * the checker's parity, the point's scale and the origin's offset through
 * the functions the scalar code calls (kernel.h).
 */
#include "packet_fx.h"

#include <math.h>

#include "core/shade.h"

#define W RS_PW

/* The hit point X = P + s·V of each lane, its object's unit outward normal
 * (sphere.c: (X − C)/|X − C|; a plane's N) and whether the checker puts it
 * on a second-colour square (rs_object_odd). j[l] = best[l] + 1 indexes the
 * frame's per-object arrays, 0 for a miss. */
typedef struct hits {
    RS_LANES_ALIGN real x[W], y[W], z[W]; /* X */
    real nx[W], ny[W], nz[W];             /* the outward normal */
    int j[W], odd[W];
    int jo; /* j of every lane that meets an object when they all meet the same one
             * (or 0 when none does), else −1 */
} hits;

/* out[l] = t[j[l]]: an object's number for each lane. When every lane
 * that meets an object meets the same one, jo (most packets: 32 pixels
 * side by side on the floor, in the sky or inside one sphere, and those
 * where such a run meets the sky) it is one read broadcast, not a read per
 * lane, which the vector units can only do one lane at a time. A lane that
 * meets nothing then takes that object's numbers too: what is formed from
 * them for it is never used (its colour is the background, and it casts no
 * shadow ray). One body for the reals and for the flags. */
#define FETCH(name, T)                                                                        \
    RS_LANES_INLINE void name(const T *restrict t, const int *restrict j, int jo,            \
                              T *restrict out)                                                \
    {                                                                                         \
        if (jo >= 0) {                                                                        \
            const T v = t[jo];                                                                \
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
    if (h->jo >= 0) {
        const real v0 = t[2 * h->jo], v1 = t[2 * h->jo + 1];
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
    int jmax = 0, one = 1;
    for (int l = 0; l < W; l++) {
        const int j = best[l] + 1;
        h->j[l] = j;
        h->x[l] = p->px[l] + bs[l] * p->vx[l];
        h->y[l] = p->py[l] + bs[l] * p->vy[l];
        h->z[l] = p->pz[l] + bs[l] * p->vz[l];
        h->odd[l] = 0;
        jmax = j > jmax ? j : jmax;
    }
    for (int l = 0; l < W; l++)
        one &= (h->j[l] == 0) | (h->j[l] == jmax);
    const int jo = one ? jmax : -1;
    h->jo = jo;
    /* some lane on a checkered object, on a sphere */
    int checker[W], sphere[W], checkered = 0, round = 0;
    fetch_int(F->checker, h->j, jo, checker);
    fetch_int(F->sphere, h->j, jo, sphere);
    for (int l = 0; l < W; l++) {
        checkered |= checker[l];
        round |= sphere[l];
    }
    /* ⌊x/S + δ⌋ + ⌊y/S + δ⌋ + ⌊z/S + δ⌋ odd (rs_checker_odd). When every
     * side S is a power of two, x/S and x·(1/S) are the same number (1/S is
     * exact, and both round the same real), and a product is far cheaper. */
    if (checkered && F->checkers == RS_CHECKERS_POW2) {
        real per[W];
        fetch(F->per_square, h->j, jo, per);
        for (int l = 0; l < W; l++)
            h->odd[l] = checker[l] &
                        rs_checker_odd(h->x[l] * per[l], h->y[l] * per[l], h->z[l] * per[l]);
    } else if (checkered && F->checkers == RS_CHECKERS_ANY) {
        real S[W];
        fetch(F->square, h->j, jo, S);
        for (int l = 0; l < W; l++)
            h->odd[l] = checker[l] & rs_checker_odd(h->x[l] / S[l], h->y[l] / S[l], h->z[l] / S[l]);
    }
    if (!normals)
        return;
    /* a sphere's centre, a plane's unit normal, read straight into the
     * normal's arrays: a plane's normal is the one given, and a packet on
     * planes alone is done (no square root, and no copy) */
    fetch(F->ox, h->j, jo, h->nx);
    fetch(F->oy, h->j, jo, h->ny);
    fetch(F->oz, h->j, jo, h->nz);
    if (!round)
        return;
    for (int l = 0; l < W; l++) {
        real len, ux, uy, uz;
        rs_unit(h->x[l] - h->nx[l], h->y[l] - h->ny[l], h->z[l] - h->nz[l], &len, &ux, &uy, &uz);
        const int sph = sphere[l];
        h->nx[l] = sph ? ux : h->nx[l];
        h->ny[l] = sph ? uy : h->ny[l];
        h->nz[l] = sph ? uz : h->nz[l];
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
    if (h.jo >= 0) {
        const uint32_t c0 = packed[2 * h.jo], c1 = packed[2 * h.jo + 1];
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
    rs_lane_bool inside[W];
    rs_lane_bool hit[W];
    fetch_square(F->alr, &h, ar);
    fetch_square(F->alg, &h, ag);
    fetch_square(F->alb, &h, ab);
    fetch(F->diffuse, h.j, h.jo, kd);
    for (int l = 0; l < W; l++) {
        hit[l] = (best[l] >= 0) & (l < n);
        /* rs_surface_at: N turned towards the ray's side, and the scale of X */
        inside[l] = p->vx[l] * h.nx[l] + p->vy[l] * h.ny[l] + p->vz[l] * h.nz[l] > 0;
        const real sb = rs_max3(h.x[l], h.y[l], h.z[l]);
        const real scale = sa > sb ? sa : sb;
        /* rs_ray_origin's offset, 16 ulps of the scale */
        off[l] = rs_origin_offset(scale);
        r[l] = ar[l] * ambient;
        g[l] = ag[l] * ambient;
        b[l] = ab[l] * ambient;
    }
    for (int i = 0; i < F->nlights; i++) {
        const real qx = F->lpx[i], qy = F->lpy[i], qz = F->lpz[i];
        real NL[W], dist[W];
        rs_lane_bool on[W], blocked[W];
        rs_packet sh;
        unsigned cast = 0;
        for (int l = 0; l < W; l++) {
            /* rs_light_at: L = (light − X)/|light − X|, N·L */
            rs_unit(qx - h.x[l], qy - h.y[l], qz - h.z[l], &dist[l], &sh.vx[l], &sh.vy[l],
                    &sh.vz[l]);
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
        if (F->shadows && cast) {
            *shadow_rays += cast;
            int sph[RS_BVH_MIN];
            const int nsph = rs_packet_shadow_spheres(F, v3(qx, qy, qz), &sh, dist, on, sph);
            rs_packet_blocked(F, &sh, dist, on, sph, nsph, blocked);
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

/* ---- the effects' shading (packet_fx.h) ----------------------------------- */

/* rs_phong_term's specular factor for each lane lit: specular·(N·H)^shininess
 * where N·H > 0, by pow itself, which no vector unit has, one lane at a
 * time. A surface of specular 0 takes 0·pow(N·H, n) = ±0, the sign of its
 * specular, with no call: for N·H in (0, 1] and n ≥ 0 pow lies in [0, 1]. */
static void phong_spec(const rs_scene *s, const rs_fx_lanes *q, const real *NH,
                       const rs_lane_bool *on, real *spec)
{
    for (int l = 0; l < W; l++) {
        spec[l] = 0;
        if (!on[l])
            continue;
        const rs_material *m = &s->objects[q->best[l]].mat;
        if (!(NH[l] > 0))
            continue;
        spec[l] = m->specular == 0 && NH[l] <= 1 && m->shininess >= 0
                      ? m->specular
                      : m->specular * (real)pow((double)NH[l], (double)m->shininess);
    }
}

/* The hit points and normals of q's lanes (hits_at, or the kind's record
 * where q->rec says), and the surface rs_surface_at forms from them. */
RS_LANES_INLINE void fx_surface(const rs_packet_frame *F, rs_fx_lanes *restrict q, hits *restrict h)
{
    hits_at(F, &q->p, q->best, q->bs, 1, h);
    if (q->recs)
        for (int l = 0; l < W; l++) {
            if (!q->rec[l])
                continue;
            h->x[l] = q->x[l];
            h->y[l] = q->y[l];
            h->z[l] = q->z[l];
            h->nx[l] = q->nx[l];
            h->ny[l] = q->ny[l];
            h->nz[l] = q->nz[l];
            h->odd[l] = rs_object_odd(&F->s->objects[q->best[l]], v3(q->x[l], q->y[l], q->z[l]));
        }
    for (int l = 0; l < W; l++) {
        const rs_lane_bool rec = q->rec[l];
        q->j[l] = h->j[l];
        q->odd[l] = h->odd[l];
        q->x[l] = h->x[l];
        q->y[l] = h->y[l];
        q->z[l] = h->z[l];
        q->nx[l] = h->nx[l];
        q->ny[l] = h->ny[l];
        q->nz[l] = h->nz[l];
        q->err[l] = rec ? q->err[l] : 0;
        /* D = V/|V| (v3_norm), the side the ray arrives from, the scale */
        const real vx = q->p.vx[l], vy = q->p.vy[l], vz = q->p.vz[l];
        const real inv = 1 / r_sqrt(vx * vx + vy * vy + vz * vz);
        q->dx[l] = vx * inv;
        q->dy[l] = vy * inv;
        q->dz[l] = vz * inv;
        q->inside[l] = vx * h->nx[l] + vy * h->ny[l] + vz * h->nz[l] > 0;
        const real sa = rs_max3(q->p.px[l], q->p.py[l], q->p.pz[l]);
        const real sb = rs_max3(h->x[l], h->y[l], h->z[l]);
        q->scale[l] = sa > sb ? sa : sb;
    }
}

/* One light model's shading (effects_path.h with FX_LIGHT model and
 * FX_SHADOWS shadows), model and shadows constants in each caller. */
RS_LANES_INLINE void fx_shade(const rs_packet_fx *X, rs_fx_lanes *restrict q, int primary,
                              unsigned long long *shadow_rays, const int model, const int shadows)
{
    const rs_packet_frame *F = X->F;
    hits h;
    fx_surface(F, q, &h);
    real ar[W], ag[W], ab[W];
    fetch_square(F->alr, &h, ar);
    fetch_square(F->alg, &h, ag);
    fetch_square(F->alb, &h, ab);
    real *restrict r = q->r, *restrict g = q->g, *restrict b = q->b;
    if (model == 0) {
        for (int l = 0; l < W; l++) {
            r[l] = ar[l];
            g[l] = ag[l];
            b[l] = ab[l];
        }
    } else {
        const real ambient = F->ambient;
        real kd[W], off[W];
        rs_lane_bool hit[W];
        int far = 0; /* some lane's kind bounds its own X beyond the offset */
        fetch(F->diffuse, h.j, h.jo, kd);
        for (int l = 0; l < W; l++) {
            hit[l] = (q->best[l] >= 0) & (l < q->n);
            /* rs_ray_origin's offset: 16 ulps of the scale, or twice err */
            const real d0 = rs_origin_offset(q->scale[l]), e2 = 2 * q->err[l];
            off[l] = e2 > d0 ? e2 : d0;
            far |= e2 > d0;
            /* ambient K · cor */
            r[l] = ar[l] * ambient;
            g[l] = ag[l] * ambient;
            b[l] = ab[l] * ambient;
        }
        for (int i = 0; i < F->nlights; i++) {
            const real qx = F->lpx[i], qy = F->lpy[i], qz = F->lpz[i];
            real NL[W], NH[W], dist[W];
            rs_lane_bool on[W];
            rs_packet sh;
            unsigned cast = 0;
            for (int l = 0; l < W; l++) {
                /* rs_light_at: L = (light − X)/|light − X|, N·L, H = (L + E)/|L + E|, N·H,
                 * with N = ±n: each product and sum of (−n)·L is that of n·L negated */
                rs_unit(qx - h.x[l], qy - h.y[l], qz - h.z[l], &dist[l], &sh.vx[l], &sh.vy[l],
                        &sh.vz[l]);
                const real ld = sh.vx[l] * h.nx[l] + sh.vy[l] * h.ny[l] + sh.vz[l] * h.nz[l];
                NL[l] = q->inside[l] ? -ld : ld;
                on[l] = hit[l] & (NL[l] > 0) & (NL[l] < (real)INFINITY);
                cast += (unsigned)on[l];
                if (model == 2) {
                    real len, ux, uy, uz;
                    rs_unit(sh.vx[l] + -q->dx[l], sh.vy[l] + -q->dy[l], sh.vz[l] + -q->dz[l], &len,
                            &ux, &uy, &uz);
                    const real hn = h.nx[l] * ux + h.ny[l] * uy + h.nz[l] * uz;
                    NH[l] = q->inside[l] ? -hn : hn;
                }
                if (shadows) {
                    /* rs_ray_origin: X moved off the surface to the side L goes */
                    const real o = ld > 0 ? off[l] : -off[l];
                    sh.px[l] = h.x[l] + h.nx[l] * o;
                    sh.py[l] = h.y[l] + h.ny[l] * o;
                    sh.pz[l] = h.z[l] + h.nz[l] * o;
                }
            }
            if (shadows && cast) {
                *shadow_rays += cast;
                int sph[RS_BVH_MIN];
                /* the cone holds for rays from the observer's hits, offset by the scale */
                const int nsph = primary && !far
                                     ? rs_packet_shadow_spheres(F, v3(qx, qy, qz), &sh, dist, on, sph)
                                     : F->nsph;
                rs_lane_bool blocked[W];
                rs_packet_blocked(F, &sh, dist, on, nsph == F->nsph ? X->all : sph, nsph, blocked);
                for (int l = 0; l < W; l++)
                    on[l] &= !blocked[l];
                /* the other kinds: boxes in lanes, the rest ray by ray */
                const rs_accel *A = F->A;
                for (int k = 0; k < A->nrest; k++) {
                    const rs_object *o = &F->s->objects[A->rk[k]];
                    if (o->kind == RS_BOX) {
                        rs_packet_fx_box_blocks(o, &sh, dist, on);
                        continue;
                    }
                    for (int l = 0; l < W; l++)
                        on[l] = on[l] && !rs_object_any_hit(o, v3(sh.px[l], sh.py[l], sh.pz[l]),
                                                            v3(sh.vx[l], sh.vy[l], sh.vz[l]),
                                                            dist[l], RS_FORMULA_STABLE);
                }
            }
            real spec[W];
            if (model == 2)
                phong_spec(F->s, q, NH, on, spec);
            const real cr = F->lr[i], cg = F->lg[i], cb = F->lb[i];
            for (int l = 0; l < W; l++) {
                /* rs_lambert_term: (albedo·light)·(diffuse·N·L); rs_phong_term adds light·spec */
                const real k = kd[l] * NL[l];
                real tr = ar[l] * cr * k, tg = ag[l] * cg * k, tb = ab[l] * cb * k;
                if (model == 2) {
                    tr = tr + cr * spec[l];
                    tg = tg + cg * spec[l];
                    tb = tb + cb * spec[l];
                }
                r[l] = on[l] ? r[l] + tr : r[l];
                g[l] = on[l] ? g[l] + tg : g[l];
                b[l] = on[l] ? b[l] + tb : b[l];
            }
        }
    }
    const real bgr = F->bgr, bgg = F->bgg, bgb = F->bgb;
    for (int l = 0; l < W; l++) {
        r[l] = q->best[l] < 0 ? bgr : r[l];
        g[l] = q->best[l] < 0 ? bgg : g[l];
        b[l] = q->best[l] < 0 ? bgb : b[l];
    }
    if (X->rdepth > 0)
        for (int l = 0; l < W; l++) {
            /* rs_reflect(D, N), N turned to the ray's side */
            const rs_lane_bool in = q->inside[l];
            const real Nx = in ? -h.nx[l] : h.nx[l], Ny = in ? -h.ny[l] : h.ny[l],
                       Nz = in ? -h.nz[l] : h.nz[l];
            const real dx = q->dx[l], dy = q->dy[l], dz = q->dz[l];
            const real k = 2 * (dx * Nx + dy * Ny + dz * Nz);
            const real rx = dx - Nx * k, ry = dy - Ny * k, rz = dz - Nz * k;
            q->rx[l] = rx;
            q->ry[l] = ry;
            q->rz[l] = rz;
            /* rs_ray_origin(R): 16 ulps of the scale, or twice err, to R's side */
            const real d0 = rs_origin_offset(q->scale[l]), e2 = 2 * q->err[l];
            const real d = e2 > d0 ? e2 : d0;
            const real o = rx * h.nx[l] + ry * h.ny[l] + rz * h.nz[l] > 0 ? d : -d;
            q->ox[l] = h.x[l] + h.nx[l] * o;
            q->oy[l] = h.y[l] + h.ny[l] * o;
            q->oz[l] = h.z[l] + h.nz[l] * o;
        }
}

#define FX_SHADER(name, model, shadows)                                                       \
    RS_PACKET_CLONES static void name(const rs_packet_fx *X, rs_fx_lanes *q, int primary,     \
                                      unsigned long long *shadow_rays)                        \
    {                                                                                         \
        fx_shade(X, q, primary, shadow_rays, model, shadows);                                 \
    }
FX_SHADER(fx_unlit, 0, 0)
FX_SHADER(fx_lambert, 1, 0)
FX_SHADER(fx_lambert_shadows, 1, 1)
FX_SHADER(fx_phong, 2, 0)
FX_SHADER(fx_phong_shadows, 2, 1)

rs_fx_shade_fn rs_packet_fx_shader(int model, int shadows)
{
    static const rs_fx_shade_fn by[3][2] = {
        {fx_unlit, fx_unlit}, {fx_lambert, fx_lambert_shadows}, {fx_phong, fx_phong_shadows}};
    return by[model][shadows != 0];
}
