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
