/*
 * packet_pack.c — core/fast: the 8-bit sRGB value of each pixel of a packet
 * (packet.h, rs_packet_pack), as the per-ray engine packs linear light.
 */
#include "packet.h"

#include <string.h>

#define W RS_PW

/* The 8-bit sRGB value of each lane, as shade.c's channel() gives it:
 * ⌊255·enc(v) + ½⌋, enc(v) = 12.92·v up to 0.0031308 and 1.055·v^(1/2.4) −
 * 0.055 above. pow is out of the vector units' reach, so each lane forms
 * y ≈ 255·enc(v) + ½ in single precision, v = 2^e·m with
 * v^(1/2.4) = 2^((e + log2 m)/2.4), log2 and 2^x by polynomials (or by a
 * table in registers, srgb_table, where the machine has AVX-512); y is
 * within 10⁻⁴ of the true value (7.6·10⁻⁵ and 4.5·10⁻⁵ at worst over every
 * 7th float of (0.0031308, 1), tests/core/test_packet.c;
 * docs/performance.md), and the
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

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(RS_NO_CLONES)
/* On a machine with AVX-512 (x86-64-v4), y by a table in registers rather
 * than by the polynomials: v = 2^e·m with m = 1 + (j + t)/32, j the top 5
 * bits of m's fraction and t in [0, 1) the rest, exactly; then
 * v^(1/2.4) = 2^(e/2.4)·m^(1/2.4), the first a table of the 9 exponents
 * of (0.0031308, 1), the second a quadratic in t on the j-th of 32 pieces
 * of [1, 2). A vector's 16 look-ups into a table of 32 are one permutation
 * of two registers (vpermi2ps), far fewer operations than the polynomials
 * (docs/performance.md counts both). The quadratics interpolate m^(1/2.4)
 * at Chebyshev's nodes (coefficients computed with mpmath, rounded to
 * float): relative error 1.2·10⁻⁷; y within 10⁻⁴ (tests/core/test_packet.c). */
#define RS_PACK_TABLE 1

typedef float f16 __attribute__((vector_size(64)));
typedef int32_t i16 __attribute__((vector_size(64)));
typedef uint32_t u16 __attribute__((vector_size(64)));

/* The quadratics c0 + t·(c1 + t·c2) of the 32 pieces, and 255·1.055·2^(e/2.4)
 * for e = −9 .. −1 (the rest never read). */
static const float root_c0[32] = {
    1.0f, 1.01290417f, 1.02558208f, 1.03804433f, 1.05030048f, 1.06235969f, 1.07423019f,
    1.08591986f, 1.09743595f, 1.10878527f, 1.11997426f, 1.13100898f, 1.14189494f, 1.15263748f,
    1.16324162f, 1.17371225f, 1.18405366f, 1.19427001f, 1.20436561f, 1.21434402f, 1.22420907f,
    1.23396397f, 1.24361205f, 1.25315642f, 1.26260018f, 1.27194607f, 1.28119683f, 1.29035497f,
    1.29942298f, 1.30840325f, 1.31729805f, 1.32610953f};
static const float root_c1[32] = {
    0.0130197639f, 0.0127882045f, 0.0125674903f, 0.0123568187f, 0.0121554639f, 0.0119627714f,
    0.0117781498f, 0.0116010625f, 0.0114310198f, 0.0112675754f, 0.0111103225f, 0.0109588867f,
    0.0108129252f, 0.0106721222f, 0.0105361864f, 0.0104048504f, 0.0102778636f, 0.0101549979f,
    0.0100360392f, 0.00992078707f, 0.00980905816f, 0.00970068015f, 0.00959549192f,
    0.0094933426f, 0.00939409155f, 0.00929760747f, 0.00920376647f, 0.00911245309f,
    0.00902355649f, 0.00893697608f, 0.00885261316f, 0.00877037738f};
static const float root_c2[32] = {
    -0.000115808565f, -0.000110382491f, -0.000105359286f, -0.00010069862f, -9.6365191e-05f,
    -9.23279731e-05f, -8.85595946e-05f, -8.50358629e-05f, -8.17352775e-05f, -7.863871e-05f,
    -7.57290691e-05f, -7.29910753e-05f, -7.04109843e-05f, -6.79764416e-05f, -6.56763077e-05f,
    -6.35004981e-05f, -6.14398959e-05f, -5.94861922e-05f, -5.76318562e-05f, -5.58700121e-05f,
    -5.41943773e-05f, -5.25992182e-05f, -5.10792634e-05f, -4.96296852e-05f, -4.82460455e-05f,
    -4.6924255e-05f, -4.56605412e-05f, -4.44514262e-05f, -4.3293694e-05f, -4.21843615e-05f,
    -4.11206674e-05f, -4.0100047e-05f};
static const float root_e[16] = {
    19.9954033f, 26.6906605f, 35.627758f, 47.5573502f, 63.4814453f, 84.7375641f, 113.111076f,
    150.985184f, 201.541031f};

__attribute__((target("arch=x86-64-v4"))) static void srgb_table(const float *restrict x,
                                                                  float *restrict y)
{
    f16 c0[2], c1[2], c2[2], e9;
    memcpy(c0, root_c0, sizeof c0);
    memcpy(c1, root_c1, sizeof c1);
    memcpy(c2, root_c2, sizeof c2);
    memcpy(&e9, root_e, sizeof e9);
    for (int i = 0; i < NY; i += 16) {
        u16 u;
        memcpy(&u, x + i, sizeof u);
        const i16 j = (i16)((u >> 18) & 31), e = (i16)(u >> 23) - (127 - 9);
        const f16 t = __builtin_convertvector((i16)(u & 0x3ffff), f16) * (1.0f / 262144);
        const f16 a = __builtin_shuffle(c0[0], c0[1], j), b = __builtin_shuffle(c1[0], c1[1], j),
                  c = __builtin_shuffle(c2[0], c2[1], j), s = __builtin_shuffle(e9, e);
        const f16 v = s * (a + t * (b + t * c)) + (0.5f - 255 * 0.055f);
        memcpy(y + i, &v, sizeof v);
    }
}

/* This machine has the instructions srgb_table is built for. */
#define TABLE_HERE() __builtin_cpu_supports("x86-64-v4")
#else
#define RS_PACK_TABLE 0
#endif

RS_PACKET_CLONES
int rs_packet_srgb_y(const float *x, float *y, int table)
{
    if (!table) {
        srgb_approx(x, y);
        return 1;
    }
#if RS_PACK_TABLE
    if (TABLE_HERE()) {
        srgb_table(x, y);
        return 1;
    }
#endif
    return 0;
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
        p[i] = ((xf[i] > 0.0031308f) & (xf[i] < 1)) ? xf[i] : 0.5f;
#if RS_PACK_TABLE
    if (TABLE_HERE())
        srgb_table(p, y);
    else
#endif
        srgb_approx(p, y);
    int unsure = 0; /* as wide as the float lanes, as an rs_lane_bool is as the real ones */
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
        unsure |= near[i];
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
