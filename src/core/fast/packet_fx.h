/*
 * packet_fx.h — core/fast: the effects in packets (docs/performance.md,
 * "Effects in packets"): Blinn–Phong or Lambert's shading in lanes with a
 * shadow packet per light, the mirror and refracted rays gathered by depth
 * into packets of their own, and the antialiasing samples side by side.
 *
 * A row's rays are traced breadth first: its primary rays (every sample of
 * every pixel, in the lecture's order), then all the rays they cast, the
 * mirror rays before the refracted ones, then the rays those cast, and so
 * on; each generation goes through the lanes RS_PW rays at a time. Every
 * ray keeps its own colour and the indices of the two rays it cast, so
 * that once the last generation is shaded each colour is summed up the
 * tree, the mirror ray's share first, exactly as effects_path.h sums them
 * on the way back from its recursion: the same operations on the same
 * numbers, hence the same pixel bit for bit.
 */
#ifndef RS_PACKET_FX_H
#define RS_PACKET_FX_H

#include "packet.h"

/* What the effects lanes read for a frame, beside the packets' own frame
 * F: each object's material, indexed by object + 1 as F's arrays are. */
struct rs_fx_lanes;
typedef struct rs_packet_fx rs_packet_fx;

/* The shading of a packet of lanes (rs_packet_fx_shade's contract), one
 * function per light model, with or without shadows: chosen once per frame. */
typedef void (*rs_fx_shade_fn)(const rs_packet_fx *X, struct rs_fx_lanes *q, int primary,
                               unsigned long long *shadow_rays);

struct rs_packet_fx {
    const rs_packet_frame *F;
    rs_fx_shade_fn shade;    /* rs_packet_fx_shader(model, shadows) */
    int model;               /* 0 unlit, 1 Lambert, 2 Blinn–Phong (effects_path.h's FX_LIGHT) */
    int shadows;             /* 1: a shadow ray per light a hit faces */
    int rdepth, tdepth;      /* mirror and refracted rays a path may hold (0: the effect is off) */
    int N;                   /* the sample grid is N × N */
    int nrest;               /* objects neither spheres nor planes, asked ray by ray */
    int *all;                /* 0 .. nsph − 1: every sphere, for rays not from the observer */
    void *block;             /* the one allocation the arrays live in */
};

/* One packet of rays of any generation and what the lanes find for it:
 * the nearest hit, the surface there, and the colour of the hit before
 * the rays it casts are added. */
typedef struct rs_fx_lanes {
    rs_packet p;              /* origins P and directions V */
    int n;                    /* lanes in use; the others repeat lane n − 1 */
    int best[RS_PW];          /* object hit, −1 for none */
    real bs[RS_PW];           /* its s */
    int j[RS_PW], odd[RS_PW]; /* best + 1, and the checker's second colour */
    real x[RS_PW], y[RS_PW], z[RS_PW];    /* the hit point X */
    real nx[RS_PW], ny[RS_PW], nz[RS_PW]; /* the object's unit outward normal there */
    real err[RS_PW];          /* the kind's own bound on X (rs_hit's err) */
    int rec[RS_PW];           /* 1: X, the normal and err are the kind's own record (rs_hit) */
    int recs;                 /* 1 if some lane has one */
    /* the surface (rs_surface_at) */
    real dx[RS_PW], dy[RS_PW], dz[RS_PW]; /* D = V/|V| */
    rs_lane_bool inside[RS_PW];
    real scale[RS_PW];
    /* the mirror ray, where the effect is on: R = D − 2(D·N)N from rs_ray_origin's point */
    real rx[RS_PW], ry[RS_PW], rz[RS_PW];
    real ox[RS_PW], oy[RS_PW], oz[RS_PW];
    /* the colour, linear */
    real r[RS_PW], g[RS_PW], b[RS_PW];
} rs_fx_lanes;

/* 1 if the effects lanes draw s through c with formula f exactly as the
 * effects tracers do, with layout A: spheres, planes and other kinds
 * without a hierarchy, the stable formulas, a set of effects that has a
 * tracer (effects_render.c), in float or double. */
int rs_packet_fx_serves(const rs_scene *s, const rs_accel *A, const rs_camera *c, rs_formula f);

/* Fills X for the packets' frame F (rs_packet_prepare'd for the same
 * scene). Returns RS_ERR_NOMEM if memory runs out. */
rs_status rs_packet_fx_prepare(rs_packet_fx *X, const rs_packet_frame *F);
void rs_packet_fx_release(rs_packet_fx *X);

/* A thread's room for a row's ray tree, kept from row to row so that a
 * row allocates nothing once the first rows have grown it. Zeroed to
 * start; rs_fx_scratch_free gives it back. */
typedef struct rs_fx_scratch {
    struct rs_fx_tree *t, *st;
    real *lin; /* the row's linear colours, 3 × nlin */
    int nlin;
} rs_fx_scratch;
void rs_fx_scratch_free(rs_fx_scratch *sc);

/* Row y of the frame into px, as rs_packet_row (V0 its first V under the
 * incremental steppings), its rays' tree in sc; the rays cast are added
 * to *counts (primary rays are not: the frame counts those). Returns
 * RS_ERR_NOMEM if the row's ray tree finds no memory (nothing is written
 * or counted then). */
rs_status rs_packet_fx_row(const rs_packet_fx *X, rs_fx_scratch *sc, int y, vec3 V0,
                           uint32_t *px, rs_ray_counts *counts);

/* The same row's linear colours, each pixel's as the tracer's loop sums
 * it before packing (render.c, effects_row), into r, g, b (Tx each). */
rs_status rs_packet_fx_row_linear(const rs_packet_fx *X, rs_fx_scratch *sc, int y, vec3 V0,
                                  real *r, real *g, real *b, rs_ray_counts *counts);

/* ---- the lane loops, for the row and the tests ----------------------------- */

/* The nearest hit of each ray P + s·V of q->p, s > RS_S_MIN, among the
 * planes and the spheres of F, into q->best and q->bs, as rs_accel_nearest
 * answers them among those; 0, with nothing found, if some lane's V·V is
 * 0 or not finite (packet_fx_hit.c). */
int rs_packet_fx_nearest(const rs_packet_frame *F, rs_fx_lanes *q);

/* The nearest hits of q's lanes, s > smin, updated with the box o
 * (object k) as box.c's stable intersect finds them, kept by accel.c's
 * rule; a lane whose hit it becomes records its point and normal. */
void rs_packet_fx_box(const rs_object *o, int k, real smin, rs_fx_lanes *q);

/* on[l] = 0 for the lanes whose shadow ray P + s·L, s in (RS_S_MIN,
 * dist[l]), the box o blocks, as rs_object_any_hit answers (p holds P and L). */
void rs_packet_fx_box_blocks(const rs_object *o, const rs_packet *p, const real *dist,
                             rs_lane_bool *on);

/* The refracted ray of each lane of q, shaded (rs_packet_fx_shade's
 * surface), from index n1[l] into n2[l], as rs_transmit forms it: the
 * direction by rs_refract into t, or the mirror direction on total
 * internal reflection (tir[l] = 1), and rs_ray_origin's point for it into o. */
void rs_packet_fx_refract(const rs_fx_lanes *q, const real *n1, const real *n2, real *tx,
                          real *ty, real *tz, real *ox, real *oy, real *oz, rs_lane_bool *tir);

/* The shading for a light model (0 unlit, 1 Lambert, 2 Blinn–Phong), with
 * shadows or without (packet_shade.c). Each fills, for every lane of q
 * whose nearest hit is known (q->rec's lanes with the kind's X and normal
 * in q), the hit point, normal and surface, and the colour before the
 * rays it casts are added: the albedo, or its ambient share and each
 * light the surface faces (and sees, with shadows), as effects_path.h
 * adds them; the background for a miss. primary: the rays come from the
 * observer (their shadow packets may then ask only the spheres round
 * their cone). The shadow rays cast are added to *shadow_rays. */
rs_fx_shade_fn rs_packet_fx_shader(int model, int shadows);

#endif
