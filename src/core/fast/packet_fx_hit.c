/*
 * packet_fx_hit.c — core/fast: the nearest hit of each ray of a packet whose
 * rays start anywhere, as the mirror and refracted rays do (packet_fx.h).
 *
 * rs_packet_nearest (packet_hit.c) serves rays from the observer, with f =
 * Po − C formed once per frame; here each lane forms its own f = P − C and
 * runs sphere.c's stable intersect on it operation by operation (b and c
 * by rs_dot2's terms, rs_sphere_disc, rs_roots_stable, the root beyond
 * RS_S_MIN), and rs_plane_hit for planes. A sphere is skipped for the
 * whole packet only when accel.c's certain-miss filter, computed as it
 * computes it, rules it out for every lane; the nearest is kept by
 * accel.c's rule (nearer, or as near with a lower index).
 */
#include "packet_fx.h"

#define W RS_PW

/* The filter's margin (accel.c, sphere_filter). */
#define MARGIN (512 * RS_REAL_EPS)

RS_PACKET_CLONES
int rs_packet_fx_nearest(const rs_packet_frame *F, rs_fx_lanes *q)
{
    const real *restrict px = q->p.px, *restrict py = q->p.py, *restrict pz = q->p.pz;
    const real *restrict vx = q->p.vx, *restrict vy = q->p.vy, *restrict vz = q->p.vz;
    int *restrict best = q->best;
    real *restrict bs = q->bs;
    real a[W];
    rs_lane_bool lines = 1;
    for (int l = 0; l < W; l++) {
        best[l] = -1;
        bs[l] = 0;
        a[l] = vx[l] * vx[l] + vy[l] * vy[l] + vz[l] * vz[l];
        lines &= (a[l] != 0) & (a[l] < (real)INFINITY);
    }
    if (!lines)
        return 0;
    for (int i = 0; i < F->nsph; i++) {
        const real cx = F->cx[i], cy = F->cy[i], cz = F->cz[i];
        const real r = F->r[i], r2 = F->r2[i];
        const int k = F->sk[i];
        real fx[W], fy[W], fz[W], vf[W];
        rs_lane_bool ask = 0;
        for (int l = 0; l < W; l++) {
            fx[l] = px[l] - cx;
            fy[l] = py[l] - cy;
            fz[l] = pz[l] - cz;
            vf[l] = vx[l] * fx[l] + vy[l] * fy[l] + vz[l] * fz[l];
            const real ff = fx[l] * fx[l] + fy[l] * fy[l] + fz[l] * fz[l];
            const real aff = a[l] * ff, ar2 = a[l] * r2;
            const real far = aff - vf[l] * vf[l] - ar2 - MARGIN * (aff + ar2);
            const rs_lane_bool behind = (vf[l] > 0) & (ff - r2 > 0);
            ask |= !(far + (real)behind * (real)1e30 > 0);
        }
        if (!ask)
            continue;
        for (int l = 0; l < W; l++) {
            /* b = 2·V·f and c = f·f − r·r by the compensated dot product */
            real pb = 0, cb = 0, pc = 0, cc = 0;
            rs_dot2_term(&pb, &cb, vx[l], fx[l]);
            rs_dot2_term(&pb, &cb, vy[l], fy[l]);
            rs_dot2_term(&pb, &cb, vz[l], fz[l]);
            rs_dot2_term(&pc, &cc, fx[l], fx[l]);
            rs_dot2_term(&pc, &cc, fy[l], fy[l]);
            rs_dot2_term(&pc, &cc, fz[l], fz[l]);
            rs_dot2_term(&pc, &cc, r, -r);
            const real b = 2 * (pb + cb), c = pc + cc;
            real lx, ly, lz, lo, hi;
            const real disc =
                rs_sphere_disc(fx[l], fy[l], fz[l], vx[l], vy[l], vz[l], a[l], vf[l], r, &lx, &ly, &lz);
            rs_roots_stable(a[l], b, c, disc, &lo, &hi);
            const real sh = rs_sphere_root(lo, hi, disc, RS_S_MIN);
            const int hit = (disc >= 0) & (sh > RS_S_MIN);
            const int take = hit & ((best[l] < 0) | (sh < bs[l]) | ((sh == bs[l]) & (k < best[l])));
            best[l] = take ? k : best[l];
            bs[l] = take ? sh : bs[l];
        }
    }
    for (int i = 0; i < F->nplane; i++) {
        const real nx = F->nx[i], ny = F->ny[i], nz = F->nz[i];
        const real qx = F->qx[i], qy = F->qy[i], qz = F->qz[i];
        const int k = F->pk[i];
        /* rs_plane_hit: s = −N·(P − Q) / N·V; s > RS_S_MIN > 0 needs the two
         * of opposite signs (a quotient's sign is exact), so a packet whose
         * rays all leave the plane divides nothing */
        real an[W], bq[W];
        rs_lane_bool ask = 0;
        for (int l = 0; l < W; l++) {
            an[l] = nx * vx[l] + ny * vy[l] + nz * vz[l];
            bq[l] = nx * (px[l] - qx) + ny * (py[l] - qy) + nz * (pz[l] - qz);
            ask |= ((bq[l] > 0) & (an[l] < 0)) | ((bq[l] < 0) & (an[l] > 0));
        }
        if (!ask)
            continue;
        for (int l = 0; l < W; l++) {
            const real s = -bq[l] / an[l];
            const int hit = (an[l] != 0) & (s > RS_S_MIN);
            const int take = hit & ((best[l] < 0) | (s < bs[l]) | ((s == bs[l]) & (k < best[l])));
            best[l] = take ? k : best[l];
            bs[l] = take ? s : bs[l];
        }
    }
    return 1;
}

/* box.c's stable intersect, lane by lane, for the box lo–hi: each slab's
 * crossings (an axis along which V is 0 tested without dividing: P between
 * its faces or not), the last entry and the first exit with the axis and
 * side each came through, and the first of the two beyond smin
 * (rs_first_ahead). hit[l], s[l] and the unit normal into n. */
RS_LANES_INLINE void box_lanes(vec3 lo, vec3 hi, const rs_packet *restrict p, real smin,
                               rs_lane_bool *restrict hit, real *restrict s, real *restrict n[3])
{
    const real L[3] = {lo.x, lo.y, lo.z}, H[3] = {hi.x, hi.y, hi.z};
    const real *P[3] = {p->px, p->py, p->pz}, *V[3] = {p->vx, p->vy, p->vz};
    real sn[W], sf[W], isg[W], osg[W];
    int ia[W], oa[W];
    rs_lane_bool out[W];
    for (int l = 0; l < W; l++) {
        sn[l] = -(real)INFINITY;
        sf[l] = (real)INFINITY;
        isg[l] = osg[l] = 0;
        ia[l] = oa[l] = -1;
        out[l] = 0;
    }
    for (int d = 0; d < 3; d++) {
        const real a = L[d], b = H[d];
        for (int l = 0; l < W; l++) {
            const real pd = P[d][l], vd = V[d][l];
            const rs_lane_bool flat = vd == 0;
            out[l] |= flat & ((pd < a) | (pd > b));
            const real s0 = (a - pd) / vd, s1 = (b - pd) / vd;
            const rs_lane_bool swap = s0 > s1;
            const real u = swap ? s1 : s0, w = swap ? s0 : s1;
            /* entering through the min face: normal −e_d; swapped, the max face */
            const real sign = swap ? 1 : -1;
            const rs_lane_bool in = !flat & (u > sn[l]), ex = !flat & (w < sf[l]);
            sn[l] = in ? u : sn[l];
            ia[l] = in ? d : ia[l];
            isg[l] = in ? sign : isg[l];
            sf[l] = ex ? w : sf[l];
            oa[l] = ex ? d : oa[l];
            osg[l] = ex ? -sign : osg[l];
        }
    }
    for (int l = 0; l < W; l++) {
        const rs_lane_bool ok = !out[l] & (sn[l] <= sf[l]) & (ia[l] >= 0) & (oa[l] >= 0);
        const rs_lane_bool first = sn[l] > smin;
        const rs_lane_bool second = !first & (sn[l] != sf[l]) & (sf[l] > smin);
        hit[l] = ok & (first | second);
        s[l] = first ? sn[l] : sf[l];
        const int axis = first ? ia[l] : oa[l];
        const real sign = first ? isg[l] : osg[l];
        n[0][l] = axis == 0 ? sign : 0;
        n[1][l] = axis == 1 ? sign : 0;
        n[2][l] = axis == 2 ? sign : 0;
    }
}

/* 1 if no ray of p (of those with on[l], or all for on NULL) can meet the
 * box lo–hi as box.c computes it: each misses, by accel.c's certain-miss
 * filter, a ball round the box wide enough for every rounding. A hit that
 * box.c computes at s puts the true point P + s·V within 3ε(|P|∞ + |box|∞)
 * of the box on each axis (each slab's crossing is one subtraction and one
 * division off the true one), so within R + 6ε(…) of its centre, R its
 * half-diagonal; the computed centre and R are a few ε off theirs. The
 * ball of radius R·(1 + 64ε) + 64ε(|lo|∞ + |hi|∞ + |P|∞ + 1) holds that
 * point, and a line the filter drops misses its ball (docs/performance.md,
 * point 3). */
RS_LANES_INLINE int box_missed(vec3 lo, vec3 hi, const rs_packet *restrict p,
                               const rs_lane_bool *restrict on)
{
    const real cx = (lo.x + hi.x) / 2, cy = (lo.y + hi.y) / 2, cz = (lo.z + hi.z) / 2;
    const real ex = (hi.x - lo.x) / 2, ey = (hi.y - lo.y) / 2, ez = (hi.z - lo.z) / 2;
    const real R = r_sqrt(ex * ex + ey * ey + ez * ez) * (1 + 64 * RS_REAL_EPS);
    const real e = 64 * RS_REAL_EPS, bs = rs_max3(lo.x, lo.y, lo.z) + rs_max3(hi.x, hi.y, hi.z) + 1;
    rs_lane_bool ask = 0;
    for (int l = 0; l < W; l++) {
        const real r = R + e * (bs + rs_max3(p->px[l], p->py[l], p->pz[l])), r2 = r * r;
        const real fx = p->px[l] - cx, fy = p->py[l] - cy, fz = p->pz[l] - cz;
        const real vx = p->vx[l], vy = p->vy[l], vz = p->vz[l];
        const real a = vx * vx + vy * vy + vz * vz;
        const real vf = vx * fx + vy * fy + vz * fz, ff = fx * fx + fy * fy + fz * fz;
        const real aff = a * ff, ar2 = a * r2;
        const real far = aff - vf * vf - ar2 - MARGIN * (aff + ar2);
        ask |= (on ? on[l] : 1) & !(far > 0);
    }
    return !ask;
}

RS_PACKET_CLONES
void rs_packet_fx_box(const rs_object *o, int k, real smin, rs_fx_lanes *q)
{
    if (box_missed(o->u.box.min, o->u.box.max, &q->p, NULL))
        return;
    rs_lane_bool hit[W];
    real s[W], nx[W], ny[W], nz[W];
    real *n[3] = {nx, ny, nz};
    box_lanes(o->u.box.min, o->u.box.max, &q->p, smin, hit, s, n);
    rs_lane_bool some = 0;
    for (int l = 0; l < W; l++) {
        const int b = q->best[l];
        /* accel.c's keep(): nearer, or as near with a lower index */
        const rs_lane_bool take = hit[l] & ((b < 0) | (s[l] < q->bs[l]) | ((s[l] == q->bs[l]) & (k < b)));
        q->best[l] = take ? k : b;
        q->bs[l] = take ? s[l] : q->bs[l];
        q->rec[l] = take ? 1 : q->rec[l];
        /* v3_at(P, V, s), the face's normal */
        q->x[l] = take ? q->p.px[l] + s[l] * q->p.vx[l] : q->x[l];
        q->y[l] = take ? q->p.py[l] + s[l] * q->p.vy[l] : q->y[l];
        q->z[l] = take ? q->p.pz[l] + s[l] * q->p.vz[l] : q->z[l];
        q->nx[l] = take ? nx[l] : q->nx[l];
        q->ny[l] = take ? ny[l] : q->ny[l];
        q->nz[l] = take ? nz[l] : q->nz[l];
        q->err[l] = take ? 0 : q->err[l];
        some |= take;
    }
    q->recs |= some != 0;
}

RS_PACKET_CLONES
void rs_packet_fx_box_blocks(const rs_object *o, const rs_packet *p, const real *restrict dist,
                             rs_lane_bool *restrict on)
{
    /* rs_object_any_hit: the bounds widened by 64ε of their magnitude, met
     * within dist (rs_slab), then the intersect from RS_S_MIN nearer than dist */
    const vec3 lo = o->u.box.min, hi = o->u.box.max;
    if (box_missed(lo, hi, p, on))
        return;
    const real pad = 64 * RS_REAL_EPS *
                     (r_fabs(lo.x) + r_fabs(lo.y) + r_fabs(lo.z) + r_fabs(hi.x) + r_fabs(hi.y) +
                      r_fabs(hi.z) + 1);
    const real bl[3] = {lo.x - pad, lo.y - pad, lo.z - pad}, bh[3] = {hi.x + pad, hi.y + pad, hi.z + pad};
    const real *P[3] = {p->px, p->py, p->pz}, *V[3] = {p->vx, p->vy, p->vz};
    real t0[W], t1[W];
    rs_lane_bool in[W];
    for (int l = 0; l < W; l++) {
        t0[l] = 0;
        t1[l] = dist[l];
        in[l] = 1;
    }
    for (int d = 0; d < 3; d++)
        for (int l = 0; l < W; l++)
            in[l] &= rs_slab(bl[d], bh[d], P[d][l], V[d][l], &t0[l], &t1[l]);
    /* the intersect only for a packet some of whose rays meet the bounds */
    rs_lane_bool some = 0;
    for (int l = 0; l < W; l++) {
        in[l] &= t0[l] <= t1[l];
        some |= on[l] & in[l];
    }
    if (!some)
        return;
    rs_lane_bool hit[W];
    real s[W], nx[W], ny[W], nz[W];
    real *n[3] = {nx, ny, nz};
    box_lanes(lo, hi, p, RS_S_MIN, hit, s, n);
    for (int l = 0; l < W; l++)
        on[l] &= !(in[l] & hit[l] & (s[l] < dist[l]));
}

RS_PACKET_CLONES
void rs_packet_fx_refract(const rs_fx_lanes *q, const real *restrict n1, const real *restrict n2,
                          real *restrict tx, real *restrict ty, real *restrict tz,
                          real *restrict ox, real *restrict oy, real *restrict oz,
                          rs_lane_bool *restrict tir)
{
    for (int l = 0; l < W; l++) {
        const rs_lane_bool in = q->inside[l];
        const real nx = q->nx[l], ny = q->ny[l], nz = q->nz[l];
        const real Nx = in ? -nx : nx, Ny = in ? -ny : ny, Nz = in ? -nz : nz;
        const real dx = q->dx[l], dy = q->dy[l], dz = q->dz[l];
        /* rs_refract: η = n1/n2, cos θ1 = −D·N, sin² θ2 = η²(1 − cos² θ1) */
        const real eta = n1[l] / n2[l], dn = dx * Nx + dy * Ny + dz * Nz, cos1 = -dn;
        const real sin2sq = eta * eta * (1 - cos1 * cos1);
        const rs_lane_bool total = sin2sq > 1;
        const real cos2 = r_sqrt(1 - sin2sq);
        const real m = eta * cos1 - cos2;
        real len, ux, uy, uz;
        rs_unit(dx * eta + Nx * m, dy * eta + Ny * m, dz * eta + Nz * m, &len, &ux, &uy, &uz);
        /* rs_reflect on total internal reflection */
        const real k = 2 * dn;
        const real x = total ? dx - Nx * k : ux, y = total ? dy - Ny * k : uy,
                   z = total ? dz - Nz * k : uz;
        tir[l] = total;
        tx[l] = x;
        ty[l] = y;
        tz[l] = z;
        /* rs_ray_origin: 16 ulps of the scale, or twice err, to the new ray's side */
        const real d0 = rs_origin_offset(q->scale[l]), e2 = 2 * q->err[l];
        const real d = e2 > d0 ? e2 : d0;
        const real o = x * nx + y * ny + z * nz > 0 ? d : -d;
        ox[l] = q->x[l] + nx * o;
        oy[l] = q->y[l] + ny * o;
        oz[l] = q->z[l] + nz * o;
    }
}
