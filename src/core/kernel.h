/*
 * kernel.h — core: the per-ray formulas that the full-speed packets repeat
 * lane by lane, written once.
 *
 * The packet lanes (core/fast/packet_hit.c, packet_shade.c) must give the
 * per-ray engine's answers bit for bit, so each lane has to run the scalar
 * code's operations in the scalar code's order. Rather than a second copy
 * to keep in step, those operations live here, as inline functions of
 * plain reals, and both sides call them: sphere.c and solve.c for the
 * sphere's quadratic, object.c for the checker, shade.c for the hit point's
 * scale and the ray origin's offset, and every lane of a packet. Inside a
 * lane loop they inline into the loop body, which then vectorises as if
 * written out; they are written without branches around arithmetic (both
 * sides of a choice are formed, then one is chosen), which changes no value
 * in the scalar code and lets the lanes use a select.
 */
#ifndef RS_KERNEL_H
#define RS_KERNEL_H

#include "real.h"

/* Inlined even into the lane loops' target clones (core/fast/packet.h),
 * whose optimisation attributes would otherwise keep gcc from inlining a
 * function compiled with the defaults. */
#if defined(__GNUC__)
#define RS_KERNEL static inline __attribute__((always_inline))
#else
#define RS_KERNEL static inline
#endif

/* The rounding error of the product h = a·b, exactly: a·b − h. float and
 * double have a hardware fma; long double's and quad's are software and
 * slow, so there Dekker's TwoProduct (Veltkamp's split of each factor into
 * halves whose products are exact; Dekker 1971) does it in 17 operations. */
RS_KERNEL real rs_product_error(real a, real b, real h)
{
#if defined(RS_REAL_LONG) || defined(RS_REAL_QUAD)
#if defined(RS_REAL_LONG)
    const real split = (real)4294967297.0L; /* 2^32 + 1, for a 64-bit significand */
#else
    const real split = (real)144115188075855873.0L; /* 2^57 + 1, for 113 bits */
#endif
    real ca = split * a, cb = split * b;
    real ah = ca - (ca - a), al = a - ah, bh = cb - (cb - b), bl = b - bh;
    return ((ah * bh - h) + ah * bl + al * bh) + al * bl;
#else
    return r_fma(a, b, -h);
#endif
}

/* One term of rs_dot2 (solve.c): *p + *comp accumulates x·y, the product's
 * rounding error recovered exactly and the sum's by TwoSum. Start from
 * *p = *comp = 0; the dot product is *p + *comp. */
RS_KERNEL void rs_dot2_term(real *p, real *comp, real x, real y)
{
    const real h = x * y;
    const real herr = rs_product_error(x, y, h); /* x·y = h + herr exactly */
    const real q = *p + h;
    const real z = q - *p;
    const real serr = (*p - (q - z)) + (h - z); /* p + h = q + serr exactly (TwoSum) */
    *p = q;
    *comp += herr + serr;
}

/* Two roots s0, s1 in ascending order, lo ≤ hi; when disc = 0 both are the
 * double root, lo their mean (rs_quadratic_roots). */
RS_KERNEL void rs_roots_ordered(real s0, real s1, real disc, real *lo, real *hi)
{
    const int swap = s0 > s1;
    const real l = swap ? s1 : s0, h = swap ? s0 : s1;
    *lo = disc == 0 ? (l + h) / 2 : l;
    *hi = h;
}

/* The stable roots of a·s² + b·s + c = 0 with discriminant disc ≥ 0:
 * q = −(b + sign(b)·√Δ)/2, the roots q/a and c/q (−b and −sign(b)·√Δ have
 * the same sign, so q is a sum, never a difference; the second root comes
 * from the product of the roots), or the double root 0 when q = 0 (b = 0
 * and Δ = 0). Ascending, as rs_roots_ordered. */
RS_KERNEL void rs_roots_stable(real a, real b, real c, real disc, real *lo, real *hi)
{
    const real sq = r_sqrt(disc);
    const real q = -(b + r_copysign(sq, b)) / 2;
    /* both quotients are formed, then chosen: a select, not a branch around a division */
    const real qa = q / a, cq = c / q;
    rs_roots_ordered(q == 0 ? 0 : qa, q == 0 ? 0 : cq, disc, lo, hi);
}

/* The sphere's stable discriminant (sphere.c, Haines et al.): with f = P − C,
 * a = V·V and vf = V·f, l = f − (vf/a)·V is the vector from the centre to
 * the line's nearest point, and Δ = 4a(r − |l|)(r + |l|). l is returned in
 * *lx, *ly, *lz for the derivation record. */
RS_KERNEL real rs_sphere_disc(real fx, real fy, real fz, real vx, real vy, real vz, real a,
                              real vf, real r, real *lx, real *ly, real *lz)
{
    const real t = vf / a;
    *lx = fx - vx * t;
    *ly = fy - vy * t;
    *lz = fz - vz * t;
    const real ll = r_sqrt(*lx * *lx + *ly * *ly + *lz * *lz);
    return 4 * a * (r - ll) * (r + ll);
}

/* The sphere's root a ray takes, of the ascending roots lo ≤ hi: the
 * nearer if it lies beyond smin (always, for the double root), else the
 * farther (the origin inside). The ray meets the sphere if it is > smin. */
RS_KERNEL real rs_sphere_root(real lo, real hi, real disc, real smin)
{
    return ((lo > smin) | (disc == 0)) ? lo : hi;
}

/* 1 if a root of lo ≤ hi (just lo when disc = 0) lies in (smin, smax): the
 * sphere blocks a shadow ray of length smax. */
RS_KERNEL int rs_sphere_blocks(real lo, real hi, real disc, real smin, real smax)
{
    return ((lo > smin) & (lo < smax)) | ((disc != 0) & (hi > smin) & (hi < smax));
}

/* One slab of the box test (rs_object_any_hit's meets_box): narrows the
 * line's parameter interval [*t0, *t1] to where p + s·v lies between lo
 * and hi on one axis, and returns 0 if the line runs parallel to the slab
 * (v = 0) outside it, else 1. A NaN from 0·∞ (a line in a slab's plane)
 * keeps the interval. The box is met if every slab returns 1 and then
 * *t0 ≤ *t1. */
RS_KERNEL int rs_slab(real lo, real hi, real p, real v, real *t0, real *t1)
{
    const real u0 = (lo - p) / v, w0 = (hi - p) / v;
    const int swap = u0 > w0;
    const real u = swap ? w0 : u0, w = swap ? u0 : w0;
    const int flat = v == 0;
    /* formed before the interval is narrowed: the lanes then schedule better */
    const int in = !(flat & ((p < lo) | (p > hi)));
    *t0 = (!flat & (u > *t0)) ? u : *t0;
    *t1 = (!flat & (w < *t1)) ? w : *t1;
    return in;
}

/* The length |v| of v = (x, y, z) into *len, and the unit vector along it,
 * as v3_norm forms it, x·(1/|v|) each, into *ux, *uy, *uz: a sphere's
 * outward normal (sphere.c) and the direction to a light (rs_light_at). */
RS_KERNEL void rs_unit(real x, real y, real z, real *len, real *ux, real *uy, real *uz)
{
    *len = r_sqrt(x * x + y * y + z * z);
    const real inv = 1 / *len;
    *ux = x * inv;
    *uy = y * inv;
    *uz = z * inv;
}

/* The checker's square (rs_object_odd): 1 if ⌊x/S + δ⌋ + ⌊y/S + δ⌋ +
 * ⌊z/S + δ⌋ is odd, δ = 10⁻⁶, given the quotients qx = x/S, qy, qz. */
RS_KERNEL int rs_checker_odd(real qx, real qy, real qz)
{
    const real d = (real)1e-6;
    const real n = r_floor(qx + d) + r_floor(qy + d) + r_floor(qz + d);
    return r_fabs(n - 2 * r_floor(n / 2)) == 1;
}

/* max(|x|, |y|, |z|): rs_surface_at's scale of a point. */
RS_KERNEL real rs_max3(real x, real y, real z)
{
    const real ax = r_fabs(x), ay = r_fabs(y), az = r_fabs(z);
    return ax > ay ? (ax > az ? ax : az) : (ay > az ? ay : az);
}

/* rs_ray_origin's offset along the normal for a point of that scale:
 * 16 ulps of it, and never less than 16 ulps of 1/32. */
RS_KERNEL real rs_origin_offset(real scale)
{
    return 16 * RS_REAL_EPS * (scale > (real)1 / 32 ? scale : (real)1 / 32);
}

#endif
