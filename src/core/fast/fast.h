/*
 * fast.h — core/fast: what the files of the full-speed engine share and no
 * file outside core/fast/ includes.
 *
 * The engine's doors are core/render.h (the render, the one entry) and
 * core/accel.h (the layout the parser builds and the schematic shows). The
 * searches through the layout, the 8-bit sRGB look-up and the effects' shadow
 * test below are its insides; the tests in tests/core/ check them against the
 * lecture's loop, which is why they are declared here and not there.
 */
#ifndef RS_FAST_H
#define RS_FAST_H

#include <stdint.h>

#include "core/accel.h"
#include "core/effects.h"

/* The nearest hit of P + s·V, s > smin, among the objects: its index and
 * *hit, or -1, exactly as rs_scene_nearest answers. */
int rs_accel_nearest(const rs_accel *a, const rs_scene *s, vec3 P, vec3 V, real smin,
                     rs_formula f, rs_hit *hit);

/* 1 if some object blocks P + s·L for s in (RS_S_MIN, dist), as rs_fx_blocked
 * answers. */
int rs_accel_blocked(const rs_accel *a, const rs_scene *s, vec3 P, vec3 L, real dist,
                     rs_formula f);

/* Fills the thresholds of the 8-bit sRGB look-up (rs_accel's srgb8 and
 * srgb8_bin, srgb8.c) so that they answer exactly as rs_color_pack_linear. */
void rs_srgb8_table(real *t, unsigned char *bin);

/* Packs a linear colour as rs_color_pack_linear does, by searching the
 * thresholds a->srgb8 instead of calling pow per channel. */
uint32_t rs_accel_pack_linear(const rs_accel *a, rs_color lin);

/* One channel of it: the 8-bit value of linear v. */
uint32_t rs_accel_channel8(const rs_accel *a, real v);

/* Runtime choice of vector width: the loops marked with it are compiled for
 * several x86-64 levels and the best one the CPU has is picked at load. */
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(RS_NO_CLONES)
#define RS_CLONES                                                                          \
    __attribute__((target_clones("avx512f", "avx2", "default"), optimize("vect-cost-model=dynamic")))
#else
#define RS_CLONES
#endif

/* 1 if some object blocks the shadow ray P + s·L, s in (0, dist): the
 * any-hit test of each object in turn, stopping at the first (through
 * t->accel when there is one, with the same answer). */
int rs_fx_blocked(const rs_fx_ctx *t, vec3 P, vec3 L, real dist);

#endif
