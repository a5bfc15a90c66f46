/*
 * srgb8.c — core/fast: the 8-bit sRGB encoding of a linear colour without pow,
 * by thresholds computed once per scene (rs_accel's srgb8, accel.h), for the
 * full-speed render.
 */
#include <math.h>

#include "core/shade.h"
#include "fast.h"

static int channel_of(real lin)
{
    const rs_color c = {lin, 0, 0};
    return (int)(rs_color_pack_linear(c) >> 16);
}

/* The 8-bit value of a linear channel only grows with it, so it is fixed by
 * the 255 places where it steps up; each is found by bisection down to
 * neighbouring floating-point numbers, with the packing function itself as
 * the judge, so the table answers exactly as that function does. */
void rs_srgb8_table(real *t, unsigned char *bin)
{
    t[0] = -(real)INFINITY;
    for (int i = 1; i < 256; i++) {
        real lo = i > 1 ? t[i - 1] : 0, hi = 1;
        while (1) {
            const real mid = lo + (hi - lo) / 2;
            if (mid <= lo || mid >= hi)
                break;
            if (channel_of(mid) >= i)
                hi = mid;
            else
                lo = mid;
        }
        t[i] = hi;
    }
    t[256] = (real)INFINITY;
    /* the value at each bin's lower end, by the thresholds */
    for (int j = 0, i = 0; j <= RS_SRGB8_BINS; j++) {
        const real v = (real)j / RS_SRGB8_BINS;
        while (i < 255 && v >= t[i + 1])
            i++;
        bin[j] = (unsigned char)i;
    }
}

/* The largest i with v ≥ t[i]: start from the value at v's bin and step to
 * the threshold; a step or two at most, so the branches are predictable. */
uint32_t rs_accel_channel8(const rs_accel *A, real v)
{
    if (!(v > 0)) /* NaN too, as in shade.c */
        return 0;
    if (v >= 1)
        return 255;
    int i = A->srgb8_bin[(int)(v * RS_SRGB8_BINS)];
    while (i > 0 && v < A->srgb8[i])
        i--;
    while (v >= A->srgb8[i + 1])
        i++;
    return (uint32_t)i;
}

uint32_t rs_accel_pack_linear(const rs_accel *A, rs_color lin)
{
    return rs_accel_channel8(A, lin.r) << 16 | rs_accel_channel8(A, lin.g) << 8 |
           rs_accel_channel8(A, lin.b);
}
