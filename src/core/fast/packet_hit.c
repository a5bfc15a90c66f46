/*
 * packet_hit.c — core/fast: which object each ray of a packet meets first, and
 * whether anything blocks each shadow ray of a packet (packet.h).
 *
 * Each lane runs the scalar code it stands for operation by operation, the
 * sphere's through the very functions sphere.c calls (kernel.h: rs_dot2's
 * term for b, rs_sphere_disc's Δ = 4a(r − |l|)(r + |l|), rs_roots_stable,
 * and the root taken): sphere.c's intersect for the nearest hit, its
 * any_hit behind rs_object_any_hit's widened box (rs_slab) for a shadow
 * ray, and rs_plane_hit for planes. A sphere is skipped for the whole
 * packet only when accel.c's certain-miss filter rules it out for every
 * lane; otherwise every lane computes the exact answer, which for a lane
 * the filter rules out is a miss (docs/performance.md proves the filter's
 * margin), so the answers are the per-ray engine's.
 */
#include "packet.h"

#define W RS_PW

/* The filter's margin (accel.c, sphere_filter). */
#define MARGIN (512 * RS_REAL_EPS)

RS_PACKET_CLONES
int rs_packet_nearest(const rs_packet_frame *F, const rs_packet *p, const int *sph, int nsph,
                      int *restrict best, real *restrict bs)
{
    const real *restrict vx = p->vx, *restrict vy = p->vy, *restrict vz = p->vz;
    real a[W];
    rs_lane_bool lines = 1;
    for (int l = 0; l < W; l++) {
        best[l] = -1;
        bs[l] = 0;
        a[l] = vx[l] * vx[l] + vy[l] * vy[l] + vz[l] * vz[l];
        lines &= (a[l] != 0) & (a[l] < (real)INFINITY);
    }
    /* V·V = 0 or beyond the range: rs_accel_nearest's other way */
    if (!lines)
        return 0;
    for (int q = 0; q < nsph; q++) {
        const int i = sph[q];
        const real fx = F->fx[i], fy = F->fy[i], fz = F->fz[i];
        const real r = F->r[i], ffr = F->ffr[i], c = F->c0[i];
        const int k = F->sk[i];
        /* The certain-miss filter, lane by lane: skip the sphere if it holds
         * for all. From Po, f and |f|² are the sphere's own, so accel.c's
         * M − margin·(a|f|² + a r²) is formed as a·K − (V·f)², K = |f|² − r² −
         * margin·(|f|² + r²) once per frame (packet.c): the same quantity with
         * fewer roundings, each within a few ε·a(|f|² + r²), far inside the
         * margin of 512ε (docs/performance.md). Behind the origin: V·f > 0
         * from outside the sphere. */
        const real K = F->kmiss[i];
        const int outside = ffr > 0;
        real vf[W];
        rs_lane_bool ask = 0;
        for (int l = 0; l < W; l++) {
            vf[l] = vx[l] * fx + vy[l] * fy + vz[l] * fz;
            const real far = a[l] * K - vf[l] * vf[l];
            ask |= (rs_lane_bool)(!(far > 0) & !((vf[l] > 0) & outside));
        }
        if (!ask)
            continue;
        for (int l = 0; l < W; l++) {
            /* b = 2·V·f by the compensated dot product */
            real pp = 0, comp = 0;
            rs_dot2_term(&pp, &comp, vx[l], fx);
            rs_dot2_term(&pp, &comp, vy[l], fy);
            rs_dot2_term(&pp, &comp, vz[l], fz);
            const real b = 2 * (pp + comp);
            real lx, ly, lz, lo, hi;
            const real disc =
                rs_sphere_disc(fx, fy, fz, vx[l], vy[l], vz[l], a[l], vf[l], r, &lx, &ly, &lz);
            rs_roots_stable(a[l], b, c, disc, &lo, &hi);
            /* rays from the observer: every root s > 0 (RS_S_EYE) */
            const real sh = rs_sphere_root(lo, hi, disc, RS_S_EYE);
            const int hit = (disc >= 0) & (sh > RS_S_EYE);
            /* accel.c's keep(): nearer, or as near with a lower index */
            const int take = hit & ((best[l] < 0) | (sh < bs[l]) | ((sh == bs[l]) & (k < best[l])));
            best[l] = take ? k : best[l];
            bs[l] = take ? sh : bs[l];
        }
    }
    for (int i = 0; i < F->nplane; i++) {
        const real nx = F->nx[i], ny = F->ny[i], nz = F->nz[i], bq = F->bq[i];
        const int k = F->pk[i];
        /* s = −bq/an > RS_S_EYE = 0 needs bq and an of opposite signs (a
         * quotient's sign is exact): the rays going away from the plane,
         * such as the sky's from above a floor, skip the division */
        real an[W];
        rs_lane_bool ask = 0;
        for (int l = 0; l < W; l++) {
            an[l] = nx * vx[l] + ny * vy[l] + nz * vz[l];
            ask |= (rs_lane_bool)(((bq > 0) & (an[l] < 0)) | ((bq < 0) & (an[l] > 0)));
        }
        if (!ask)
            continue;
        for (int l = 0; l < W; l++) {
            /* rs_plane_hit: s = −N·(P − Q) / N·V */
            const real s = -bq / an[l];
            const int hit = (an[l] != 0) & (s > RS_S_EYE);
            const int take = hit & ((best[l] < 0) | (s < bs[l]) | ((s == bs[l]) & (k < best[l])));
            best[l] = take ? k : best[l];
            bs[l] = take ? s : bs[l];
        }
    }
    return 1;
}

/* rs_object_any_hit's box test (object.c, meets_box, by rs_slab) of the
 * rays of p against sphere i's widened box, for s in [0, smax]: in[l] = 1
 * if a lane's ray enters it. */
RS_LANES_INLINE void box_lanes(const rs_packet_frame *F, int i, const rs_packet *p,
                             const real *smax, rs_lane_bool *in)
{
    const real *P[3] = {p->px, p->py, p->pz}, *V[3] = {p->vx, p->vy, p->vz};
    real t0[W], t1[W];
    for (int l = 0; l < W; l++) {
        t0[l] = 0;
        t1[l] = smax[l];
        in[l] = 1;
    }
    for (int d = 0; d < 3; d++) {
        const real lo = F->lo[d][i], hi = F->hi[d][i];
        for (int l = 0; l < W; l++)
            in[l] &= rs_slab(lo, hi, P[d][l], V[d][l], &t0[l], &t1[l]);
    }
    for (int l = 0; l < W; l++)
        in[l] &= t0[l] <= t1[l];
}

/* The spheres that may block a shadow ray of p, all cast towards the one
 * light Q (docs/performance.md, "The shadow rays' cone"). A lane's ray
 * P + s·L, s in (RS_S_MIN, dist), runs within e of the segment from Q
 * back along −L (P is X moved off its surface by rs_ray_origin's offset, L
 * and dist are Q − X's direction and length, each rounded), so every ray
 * of the packet lies within e of the cone from Q round an axis A whose
 * half-angle β has cos β = cb/|A|. A sphere is left out if its centre C is
 * farther from that cone than r and every rounding allows, or nearer Q
 * than none of the rays reaches: |w|·sin(α − β) ≤ the distance from C to
 * the cone (w = C − Q, α its angle to A), which times |A|² is
 * |w × A|·cb − (w·A)·√(|A|² − cb²), formed from bounds that can only make
 * it smaller. A is not made a unit vector: a square root and a division
 * fewer on the path every shadow packet waits on.
 *
 * A is the sum of the first and the last lane's −L, and cb and the longest
 * ray are those two lanes'; every lane cast is then checked to lie inside
 * (a packet of a row's floor or of one sphere has its directions from Q on
 * an arc between its two ends), which is a few comparisons a lane where a
 * minimum over the lanes would be a chain of them. A lane outside gives up
 * the cone, or the length, and keeps every sphere. */
RS_PACKET_CLONES
int rs_packet_shadow_spheres(const rs_packet_frame *F, vec3 Q, const rs_packet *p,
                             const real *restrict dist, const rs_lane_bool *restrict on,
                             int *restrict list)
{
    const real *restrict vx = p->vx, *restrict vy = p->vy, *restrict vz = p->vz;
    const int z = W - 1;
    const real ax = -(vx[0] + vx[z]), ay = -(vy[0] + vy[z]), az = -(vz[0] + vz[z]);
    const real a2 = ax * ax + ay * ay + az * az;
    /* |L| is 1 within 3ε, |A| at most 2 within as much, and a dot product
     * rounds by 3ε|L||A|: a lane whose −L·A is at least cb + 32ε is within
     * the angle β of the axis */
    const real c0 = -(vx[0] * ax + vy[0] * ay + vz[0] * az), cz = -(vx[z] * ax + vy[z] * ay + vz[z] * az);
    const real cb = (c0 < cz ? c0 : cz) - 64 * RS_REAL_EPS, dmax = dist[0] > dist[z] ? dist[0] : dist[z];
    rs_lane_bool wide = 0, long_ = 0;
    for (int l = 0; l < W; l++) {
        const real cl = -(vx[l] * ax + vy[l] * ay + vz[l] * az);
        wide |= on[l] & !(cl - 32 * RS_REAL_EPS >= cb);
        long_ |= on[l] & !(dist[l] <= dmax);
    }
    int k = 0;
    if (!wide && a2 > (real)0.25 && a2 < 5 && cb > 0) {
        const real sb = r_sqrt(a2 - cb * cb + 16 * RS_REAL_EPS * a2); /* ≥ |A|·sin β */
        const real reach = long_ ? (real)INFINITY : dmax;
        const real R = dmax + rs_max3(Q.x, Q.y, Q.z) + F->po_scale + 1;
        /* a vector's worth of spheres at a time: the frame's arrays are
         * carved in whole vectors, the spheres past the last read as zeros
         * (radius 0) and are never listed */
        const int nv = (F->nsph + RS_VEC - 1) / RS_VEC * RS_VEC;
        rs_lane_bool keep[RS_BVH_MIN + RS_VEC];
        for (int i = 0; i < nv; i++) {
            const real wx = F->cx[i] - Q.x, wy = F->cy[i] - Q.y, wz = F->cz[i] - Q.z;
            const real wl = r_sqrt(wx * wx + wy * wy + wz * wz), r = F->r[i];
            /* e, the rays' rounding and the exact test's, which may answer a
             * hit for a line that passes within 256ε(|f|² + r²)/r of r */
            const real far = R + wl + r;
            const real tol = 1024 * RS_REAL_EPS * (far + far * far / r);
            /* |w × A| from below and w·A from above, each within 64ε|w| */
            const real cx = wy * az - wz * ay, cy = wz * ax - wx * az, cz2 = wx * ay - wy * ax;
            const real sa = r_sqrt(cx * cx + cy * cy + cz2 * cz2) - 64 * RS_REAL_EPS * wl;
            const real ca = wx * ax + wy * ay + wz * az + 64 * RS_REAL_EPS * wl;
            /* a centre behind the light (w·A < 0) is at least |w|·sin α·cos β away */
            const real gap = sa * cb - (ca > 0 ? ca : 0) * sb;
            keep[i] = !(gap > (r + tol) * a2) & !(wl - r > reach + tol);
        }
        for (int i = 0; i < F->nsph; i++)
            if (keep[i])
                list[k++] = i;
        return k;
    }
    for (int i = 0; i < F->nsph; i++)
        list[k++] = i;
    return k;
}

RS_PACKET_CLONES
void rs_packet_blocked(const rs_packet_frame *F, const rs_packet *p, const real *restrict dist,
                       const rs_lane_bool *on, const int *sph, int nsph,
                       rs_lane_bool *restrict blocked)
{
    const real *restrict px = p->px, *restrict py = p->py, *restrict pz = p->pz;
    const real *restrict vx = p->vx, *restrict vy = p->vy, *restrict vz = p->vz;
    real a[W];
    rs_lane_bool act[W], any = 0, odd = 0;
    for (int l = 0; l < W; l++) {
        blocked[l] = 0;
        a[l] = vx[l] * vx[l] + vy[l] * vy[l] + vz[l] * vz[l];
        const rs_lane_bool line = (a[l] != 0) & (a[l] < (real)INFINITY);
        act[l] = on[l] & line;
        any |= act[l];
        odd |= on[l] & !line;
    }
    /* an L of no length or beyond the range: rs_accel_blocked's other way */
    if (odd)
        for (int l = 0; l < W; l++)
            if (on[l] && !act[l])
                blocked[l] = rs_accel_blocked(F->A, F->s, v3(px[l], py[l], pz[l]),
                                              v3(vx[l], vy[l], vz[l]), dist[l], RS_FORMULA_STABLE);
    if (!any)
        return;
    on = act;
    /* planes first, as rs_accel_blocked asks them: rs_plane_hit with s < dist */
    for (int i = 0; i < F->nplane; i++) {
        const real nx = F->nx[i], ny = F->ny[i], nz = F->nz[i];
        const real qx = F->qx[i], qy = F->qy[i], qz = F->qz[i];
        /* as for primary rays (rs_packet_nearest): only b and an of
         * opposite signs can give s > RS_S_MIN, so a packet whose rays all
         * leave the plane, the light on their side, divides nothing */
        real an[W], b[W];
        rs_lane_bool ask = 0;
        for (int l = 0; l < W; l++) {
            an[l] = nx * vx[l] + ny * vy[l] + nz * vz[l];
            b[l] = nx * (px[l] - qx) + ny * (py[l] - qy) + nz * (pz[l] - qz);
            ask |= on[l] & (((b[l] > 0) & (an[l] < 0)) | ((b[l] < 0) & (an[l] > 0)));
        }
        if (!ask)
            continue;
        for (int l = 0; l < W; l++) {
            const real s = -b[l] / an[l];
            blocked[l] |= on[l] & (an[l] != 0) & (s > RS_S_MIN) & (s < dist[l]);
        }
    }
    for (int q = 0; q < nsph; q++) {
        const int i = sph[q];
        const real cx = F->cx[i], cy = F->cy[i], cz = F->cz[i];
        const real r = F->r[i], r2 = F->r2[i];
        real fx[W], fy[W], fz[W], vf[W], ff[W];
        rs_lane_bool ask = 0;
        for (int l = 0; l < W; l++) {
            fx[l] = px[l] - cx;
            fy[l] = py[l] - cy;
            fz[l] = pz[l] - cz;
            vf[l] = vx[l] * fx[l] + vy[l] * fy[l] + vz[l] * fz[l];
            ff[l] = fx[l] * fx[l] + fy[l] * fy[l] + fz[l] * fz[l];
            const real aff = a[l] * ff[l], ar2 = a[l] * r2;
            const real M = aff - vf[l] * vf[l] - ar2;
            const real far = M - MARGIN * (aff + ar2);
            ask |= on[l] & !blocked[l] & !(far > 0) & !((vf[l] > 0) & (ff[l] - r2 > 0));
        }
        if (!ask)
            continue;
        rs_lane_bool hit[W], some = 0;
        for (int l = 0; l < W; l++) {
            /* sphere.c's any_hit: plain b and c, the stable Δ and roots */
            const real b = 2 * vf[l], c = ff[l] - r2;
            real lx, ly, lz, lo, hi;
            const real disc = rs_sphere_disc(fx[l], fy[l], fz[l], vx[l], vy[l], vz[l], a[l], vf[l],
                                             r, &lx, &ly, &lz);
            rs_roots_stable(a[l], b, c, disc, &lo, &hi);
            const rs_lane_bool blocks = rs_sphere_blocks(lo, hi, disc, RS_S_MIN, dist[l]);
            hit[l] = on[l] & (a[l] != 0) & (disc >= 0) & blocks;
            some |= hit[l];
        }
        /* rs_object_any_hit asks the box first; it can only turn a hit down,
         * so it is asked only of the lanes the sphere blocks */
        if (!some)
            continue;
        rs_lane_bool in[W];
        box_lanes(F, i, p, dist, in);
        for (int l = 0; l < W; l++)
            blocked[l] |= hit[l] & in[l];
    }
}
