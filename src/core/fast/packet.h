/*
 * packet.h — core/fast: the full-speed render of several neighbouring pixels at
 * once (docs/performance.md, "Packets").
 *
 * The engine of accel.c follows one ray at a time and vectorises across
 * spheres. Here RS_PW consecutive pixels of a row travel together: every
 * step of the lecture's loop (the nearest hit, the surface, each light, the
 * shadow ray, the 8-bit sRGB value) is a loop over the lanes of a packet,
 * `for (l = 0; l < RS_PW; l++)`, over arrays the compiler turns into vector
 * registers. Each lane performs exactly the operations, in exactly the
 * order, of the scalar code it stands for (sphere.c, plane.c, solve.c,
 * shade.c, object.c): IEEE +, −, ×, /, √ and fma round correctly in a vector
 * unit as in a scalar one, and the build contracts nothing into an fma, so a
 * lane's numbers are the stepper's bit for bit. A branch of the scalar code
 * becomes both sides computed and one chosen per lane, chosen by the same
 * comparison, so NaNs and ties go the way they go there.
 *
 * The packets serve the scenes the benchmarks draw and leave the rest to
 * the per-ray engine (rs_packet_serves says which): spheres and planes
 * only, no hierarchy, the stable formulas, one sample a pixel, the flat
 * colour or Lambert's shading with or without hard shadows, in float or
 * double.
 */
#ifndef RS_PACKET_H
#define RS_PACKET_H

#include <stdint.h>

#include "core/camera.h"
#include "core/effects.h"
#include "core/kernel.h"
#include "fast.h"

/* Pixels a packet holds. Wider than a vector register: each lane loop is
 * then a few vector operations in a row, and what a packet pays once (the
 * loop over the objects, their numbers broadcast, the test that skips an
 * object for the whole packet, the calls) is shared by more pixels; the
 * widths tried and their times are in docs/performance.md. */
#define RS_PW 32

/* Runtime choice of vector width for the lane loops, as RS_CLONES (accel.h),
 * by x86-64 level: v3 and v4 have fma, which the compensated dot products
 * use for every lane. Their files are built with -fno-math-errno and
 * -fno-trapping-math (Makefile): a square root then needs no errno test,
 * and an operation the scalar code does on one side of a branch may be done
 * in every lane and the result chosen, so the loops vectorise. Neither
 * changes a value (rounding is IEEE's either way), only errno and the
 * floating-point exception flags, which nothing reads. */
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(RS_NO_CLONES)
#define RS_PACKET_CLONES                                                                    \
    __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default"),             \
                   optimize("vect-cost-model=dynamic")))
#else
#define RS_PACKET_CLONES
#endif

/* The lane loops' helpers are inlined into each clone, so that they are
 * compiled for its vector width rather than called at the baseline one. */
#if defined(__GNUC__)
#define RS_LANES_INLINE static inline __attribute__((always_inline))
#else
#define RS_LANES_INLINE static inline
#endif

/* A lane's yes or no as wide as its real, so that a comparison's vector
 * mask is one without a change of width (an OR of narrower ints took gcc
 * a pack per vector). */
#if defined(RS_REAL_FLOAT)
typedef int rs_lane_bool;
#else
typedef long long rs_lane_bool;
#endif

/* A lane array's alignment: a whole vector register's (64 bytes, AVX-512),
 * so that no vector load or store of a lane loop straddles two cache lines
 * (docs/performance.md). RS_PW reals fill whole vectors, so every array of a
 * struct whose first member is aligned so is aligned too. */
#define RS_LANES_ALIGN _Alignas(64)

/* A packet's rays, one array per coordinate, and their origins. */
typedef struct rs_packet {
    RS_LANES_ALIGN real px[RS_PW], py[RS_PW], pz[RS_PW]; /* origins P */
    real vx[RS_PW], vy[RS_PW], vz[RS_PW];                /* directions V */
} rs_packet;

/* The reals a frame's array is carved in (packet.c): a vector's worth. */
#define RS_VEC (64 / (int)sizeof(real))

/* The scene's checkers: none, every side a power of two (x/S is then
 * x·(1/S) exactly), or some other side. */
enum { RS_CHECKERS_NONE, RS_CHECKERS_POW2, RS_CHECKERS_ANY };

/* What the lanes read for one frame: the scene's spheres and planes with
 * everything that depends only on the observer Po worked out once, and each
 * object's shading numbers, indexed by object + 1 (entry 0 stands for a
 * miss, so a lane's look-up never leaves the arrays). */
typedef struct rs_packet_frame {
    const rs_scene *s;
    const rs_accel *A;
    const rs_camera *c;
    int lit;                   /* 0: flat colour; 1: Lambert */
    int shadows;               /* 1: a shadow ray per light a hit faces */
    int nsph, nplane, nlights;
    /* spheres, in the layout's order */
    int *sk;                   /* object index */
    real *cx, *cy, *cz, *r, *r2;
    real *fx, *fy, *fz;        /* f = Po − C */
    real *ff, *c0, *ffr;       /* |f|², c = f·f − r² by rs_dot2, |f|² − r² */
    real *kmiss;               /* |f|² − r² − 512ε·(|f|² + r²): the filter's K (packet_hit.c) */
    real *lo[3], *hi[3];       /* the widened box rs_object_any_hit tests first */
    /* planes */
    int *pk;
    real *qx, *qy, *qz, *nx, *ny, *nz;
    real *bq;                  /* N·(Po − Q) */
    /* per object + 1 */
    int *sphere;               /* 1 for a sphere, 0 for a plane */
    real *ox, *oy, *oz;        /* a sphere's centre, a plane's unit normal */
    int *checker;
    real *square, *per_square; /* the checker's side S, and 1/S */
    real *diffuse;
    int checkers;              /* RS_CHECKERS_*: which checker arithmetic the lanes need */
    uint32_t *packed;          /* flat: [2(k+1)] cor, [2(k+1) + 1] the checker's colour */
    real *alr, *alg, *alb;     /* Lambert: linear albedo, [2(k+1)] and [2(k+1) + 1] */
    /* lights */
    real *lpx, *lpy, *lpz, *lr, *lg, *lb;
    real ambient;
    real po_scale;             /* max(|Po.x|, |Po.y|, |Po.z|): rs_surface_at's scale of P */
    real bgr, bgg, bgb;        /* the linear background */
    uint32_t background;       /* flat: the background as written, packed */
    uint32_t lit_background;   /* Lambert: the linear background, packed */
    void *block;               /* the one allocation all arrays live in */
} rs_packet_frame;

/* 1 if the packets draw s through c with formula f exactly as the per-ray
 * engine does, with its layout A; 0 for a scene they leave to it. */
int rs_packet_serves(const rs_scene *s, const rs_accel *A, const rs_camera *c, rs_formula f);

/* Fills F for one frame of s through c (rs_packet_serves must hold).
 * Returns RS_ERR_NOMEM if memory runs out (F then holds nothing to free). */
rs_status rs_packet_prepare(rs_packet_frame *F, const rs_scene *s, const rs_accel *A,
                            const rs_camera *c);
void rs_packet_release(rs_packet_frame *F);

/* Row y of the frame into px (Tx pixels): V of pixel 0 is V0 under the
 * incremental steppings (the printed loop's start of the row), ignored under
 * direct stepping. Adds the shadow rays cast to *shadow_rays. */
void rs_packet_row(const rs_packet_frame *F, int y, vec3 V0, uint32_t *px,
                   unsigned long long *shadow_rays);

/* ---- the lane loops (packet_hit.c, packet_shade.c), for the row and the tests -- */

/* The nearest hit of each ray Po + s·V of p (its origins are Po) among
 * the planes and the nsph spheres sph[0 ..] (indices into F's arrays): the
 * object's index in best[l] (−1 for none) and its s in bs[l], as
 * rs_accel_nearest answers, and 1; or 0, with nothing found, if some
 * lane's V·V is 0 or not finite (rs_accel_nearest answers those its own way). */
int rs_packet_nearest(const rs_packet_frame *F, const rs_packet *p, const int *sph, int nsph,
                      int *best, real *bs);

/* The spheres (indices into F's arrays, ascending) that some ray of a row
 * can meet, into list; returns their number. The row's rays are
 * S + x·DXTF for x in [0, Tx), or its sums V = V + DXTF from S when
 * incremental. A sphere left out is missed by every one of them, so asking
 * only those listed changes no answer (docs/performance.md). */
int rs_packet_row_spheres(const rs_packet_frame *F, vec3 S, int incremental, int *list);

/* blocked[l] = 1 if some object blocks P + s·L for s in (RS_S_MIN, dist[l]),
 * as rs_accel_blocked answers, for the lanes with on[l]; p holds P and L.
 * Of the spheres only the nsph listed in sph (indices into F's arrays) are
 * asked, all of them or rs_packet_shadow_spheres' list. Lanes with on[l] = 0
 * get 0. */
void rs_packet_blocked(const rs_packet_frame *F, const rs_packet *p, const real *dist,
                       const rs_lane_bool *on, const int *sph, int nsph, rs_lane_bool *blocked);

/* The spheres (indices into F's arrays, ascending) that may block a shadow
 * ray of the lanes with on[l], when every one is cast from the surface
 * towards the light Q: P = rs_ray_origin's X, L and dist[l] Q − X's
 * direction and length, as rs_packet_lambert forms them. Into list;
 * returns their number. A sphere left out blocks none of those rays
 * (docs/performance.md). */
int rs_packet_shadow_spheres(const rs_packet_frame *F, vec3 Q, const rs_packet *p,
                             const real *dist, const rs_lane_bool *on, int *list);

/* The flat colour as written of each lane (cor, its checker's colour, or
 * the background), packed as rs_render's flat loop packs it. */
void rs_packet_flat(const rs_packet_frame *F, const rs_packet *p, const int *best, const real *bs,
                    uint32_t *out);

/* Lambert's shading of the lanes below n of p (its origins are Po), as the
 * effects tracer with `lambert` (and `shadows` if F->shadows) computes it:
 * linear light into r, g, b; the shadow rays cast are added to
 * *shadow_rays. */
void rs_packet_lambert(const rs_packet_frame *F, const rs_packet *p, int n, const int *best,
                       const real *bs, real *r, real *g, real *b, unsigned long long *shadow_rays);

/* out[l] = rs_color_pack_linear of (r[l], g[l], b[l]): each channel by
 * rs_packet_srgb_y, or by the thresholds of A when that is too near a step. */
void rs_packet_pack(const rs_accel *A, const real *r, const real *g, const real *b,
                    uint32_t *out);

/* y[l] ≈ 255·enc(x[l]) + ½ for the 3·RS_PW values x[l] in (0.0031308, 1)
 * (a packet's three channels), as rs_packet_pack forms it (enc: the sRGB
 * transfer of shade.c's rs_srgb_encode): by polynomials if table is 0, by
 * the table in vector registers that rs_packet_pack takes on machines
 * with AVX-512 if 1. Returns 0, with y untouched, if this machine has no
 * such table. */
int rs_packet_srgb_y(const float *x, float *y, int table);

#endif
