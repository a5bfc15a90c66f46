/*
 * stepper.h — core: the lecture's scan loop as a resumable state machine.
 *
 * All state lives in one rs_stepper. rs_stepper_step() executes exactly one
 * sub-step of the loop; a host (the window, a lesson, a test) drives it and
 * draws it. A pixel's sub-steps are a list whose length depends on the pixel:
 *
 *     build V · test object 0 … test object n−1 · choose the hit
 *     · [effects: each shadow ray and its tests, each reflected or refracted
 *        ray and its tests, recursively · shade] · write the pixel
 *
 * A position in the frame is one integer, the count of sub-steps executed.
 * Where each pixel starts is known (arithmetic when every pixel has the same
 * list, a table filled by one counting pass otherwise), so any position can
 * be reached again by replaying its own pixel from that pixel's start: going
 * back, at any size and across the whole frame, costs one pixel's replay and
 * keeps no history. Hosts never compute positions themselves: they call the
 * functions below.
 */
#ifndef RS_STEPPER_H
#define RS_STEPPER_H

#include "camera.h"
#include "cancel.h"
#include "effects.h"
#include "image.h"
#include "scene.h"
#include "shade.h"
#include "trace.h"


/* One ray of the current pixel's tree while it is followed: the primary ray
 * at depth 0, and above it the chain of rays it spawned that are not done. */
typedef struct rs_ray_frame {
    rs_ray_kind kind;
    vec3 P, V;       /* the ray P + s·V (V unit for secondary rays) */
    real smax;       /* a shadow ray looks for blockers with s < smax, the light's distance */
    int dr, dt;      /* reflection and refraction rays on the path so far */
    rs_media media;  /* what it travels through */
    int k;           /* objects tested so far */
    int best;        /* nearest object hit so far, -1 if none; for a shadow ray, the blocker */
    rs_hit hit;      /* its hit */
    rs_surface sf;   /* after CHOOSE: the hit seen from this ray */
    int light;       /* next light to consider */
    rs_light_geom g; /* the light being considered */
    unsigned long long lit; /* bit j: light j added its term (lights 0..63) */
    rs_color c;      /* colour so far, linear (as written in a flat antialiased scene) */
    int tir;         /* refraction: total internal reflection gave this ray */
    real n1, n2;     /* refraction: indices on either side */
    int sec;         /* its record in st->sec, -1 if none was kept */
} rs_ray_frame;


/* A secondary ray of the current pixel, for traces and the panels. */
typedef struct rs_secondary {
    rs_ray_kind kind;
    int depth;      /* of the ray (the primary is 0) */
    int sample;     /* antialiasing sample it belongs to */
    int from;       /* object whose surface it leaves */
    int light;      /* shadow ray: the light, else -1 */
    vec3 origin, dir;
    real smax;      /* shadow ray: distance to the light */
    int hit;        /* object hit (a shadow ray's blocker), -1 for none or not yet known */
    real s;         /* parameter of that hit */
    int done;       /* 1 once its tests are over */
    int tir;        /* refraction: total internal reflection */
    real n1, n2;    /* refraction: indices n1 → n2 */
} rs_secondary;


typedef struct rs_stepper {
    const rs_scene *scene; /* not owned; must outlive the stepper */
    rs_camera cam;
    rs_formula formula;
    long long uniform; /* sub-steps of every pixel when they all have the same list, else 0 */
    long long *start;  /* with uniform == 0: position of each pixel's first sub-step, Tx·Ty + 1 */
    long long total;   /* sub-steps in the frame */
    long long pos;     /* sub-steps executed since the frame began */
    rs_substep last;   /* the sub-step that led to pos (phase BUILD_V, k −1 at pos 0) */
    const rs_cancel *cancel; /* not owned, may be NULL: asked between slices of a long run */
    /* The loop's variables, as the lecture names them. */
    int x, y;       /* pixel of the next sub-step (y == Ty at the end); see rs_stepper_current */
    rs_phase phase; /* next sub-step */
    int k;          /* objects tested so far for the current pixel (next to test) */
    vec3 V;         /* the current ray direction */
    vec3 Vc;        /* Kahan stepping: what rounding took from the row's additions so far */
    vec3 row_start; /* V at x = 0 of row y */
    vec3 *rows;     /* V at x = 0 of every row, as the reading's stepping produced it */
    /* The current pixel's work. k, best and best_hit repeat the primary ray's
     * frame (rays[0]), where the panels read them. */
    rs_trace_object *trace; /* records of the current pixel: nobjects for each ray depth */
    int best;               /* object nearest so far, -1 if none */
    rs_hit best_hit;        /* its hit; zero while best is -1 */
    int winner;          /* object chosen after RS_PHASE_CHOOSE, -1 for a miss */
    int chosen, written; /* 1 once the current pixel's CHOOSE / WRITE has run */
    uint32_t color;      /* colour written (or about to be) */
    rs_ray_counts counts; /* rays cast since the frame began */
    rs_image image;       /* pixels of rows before the current position are final */
    /* The stack of rays (stepper_step.c), the same machine for every scene:
     * a flat one has fx 0, one sample, one frame (the primary ray), no lights
     * and no secondary rays, and its fxc and pixel_counts stay empty. */
    int fx;                   /* 1 if the scene asks for effects */
    int linear;               /* 1 if colours are linear and encoded to sRGB at WRITE */
    rs_fx_ctx fxc;            /* the scene's colours, decoded */
    rs_ray_counts *pixel_counts; /* counts at each pixel's start, Tx·Ty entries */
    int samples, sample;      /* N × N samples; the one being traced */
    rs_color sum;             /* of the samples done */
    int nrays;                /* rays on the stack; rays[nrays − 1] is the current one */
    rs_ray_frame rays[RS_RAY_STACK];
    int nsec;                 /* secondary rays cast for the current pixel (kept: ≤ RS_SECONDARY_MAX) */
    rs_secondary sec[RS_SECONDARY_MAX];
} rs_stepper;

/* Builds the camera for reading r and a stepper at position 0. The stepper
 * points at scene, which must outlive it. Camera errors are returned as by
 * rs_scene_camera. */
rs_status rs_stepper_init(rs_stepper *st, const rs_scene *scene, rs_reading r, rs_formula f,
                          rs_error *e);
/* rs_stepper_init, with cancel (may be NULL; not owned, kept for the
 * stepper's runs) asked as the frame's row starts and, with effects, the
 * counting pass are made: if it asks to stop, nothing is built and the
 * result is RS_ERR_STOPPED. */
rs_status rs_stepper_init_cancel(rs_stepper *st, const rs_scene *scene, rs_reading r, rs_formula f,
                                 const rs_cancel *cancel, rs_error *e);
void rs_stepper_free(rs_stepper *st);

/* Executes one sub-step; returns RS_EV_STEP with the other RS_EV_* events it
 * raised, or 0 when the frame is already complete. */
unsigned rs_stepper_step(rs_stepper *st);

/* Executes at most n sub-steps, stopping after the first whose events meet
 * stop_mask (0: never), or where st->cancel asks to stop (asked every
 * RS_CANCEL_SLICE sub-steps). Returns the union of the events raised. */
unsigned rs_stepper_run(rs_stepper *st, long long n, unsigned stop_mask);

/* Goes to position pos (clamped to 0..total), forwards or backwards, replaying
 * from the start of pos's row so that V, the current trace and the image are
 * exactly what a forward run would have left. */
void rs_stepper_seek(rs_stepper *st, long long pos);

/* rs_stepper_seek forwards with the whole pixels it passes over taken from
 * frame, the full-speed render of this stepper's scene, camera and formula
 * (rs_render_with gives the stepped pixels bit for bit, tests/core): only
 * the pixel pos lies in is stepped, so a jump across a frame costs one
 * pixel's replay. A frame of another size, or a move backwards, is a plain
 * rs_stepper_seek. */
void rs_stepper_seek_with(rs_stepper *st, long long pos, const rs_image *frame);

/* The position a step of `size` forwards (dir > 0) or backwards (dir < 0)
 * leads to; a pixel step ends when a pixel is written. */
long long rs_stepper_target(const rs_stepper *st, rs_step_size size, int dir);

/* Position of the first sub-step of pixel p = y·Tx + x (0 ≤ p ≤ Tx·Ty; p = Tx·Ty
 * gives total). */
long long rs_stepper_pixel_start(const rs_stepper *st, long long p);

/* Pixel p of the sub-step executed from position pos to pos + 1 (0 ≤ pos < total);
 * Tx·Ty for pos ≥ total. */
long long rs_stepper_pixel_at(const rs_stepper *st, long long pos);

/* Position of the first sub-step of pixel (x, y): where its BUILD_V starts. */
long long rs_stepper_pixel_begin(const rs_stepper *st, int x, int y);

/* Position just after pixel (x, y) is written: where "run to this pixel" goes. */
long long rs_stepper_pixel_end(const rs_stepper *st, int x, int y);

/* Number of sub-steps of pixel (x, y). */
long long rs_stepper_pixel_steps(const rs_stepper *st, int x, int y);

/* Pixels written at the current position (they are the first ones in scan order). */
long long rs_stepper_pixels_written(const rs_stepper *st);

/* 1 if the current position is between two pixels (or at the frame's ends). */
int rs_stepper_at_pixel_boundary(const rs_stepper *st);

/* The pixel the last executed sub-step belongs to (-1, -1 at position 0). */
void rs_stepper_current(const rs_stepper *st, int *x, int *y);

/* How far that pixel's primary ray has got: built, objects tested, chosen, written. */
rs_progress rs_stepper_progress(const rs_stepper *st);

/* 1 if pixel (x, y) has been written at the current position. */
int rs_stepper_written(const rs_stepper *st, int x, int y);

/* The record of object k's test by the ray at depth `depth` of the stack
 * (0: the primary ray, whose records are st->trace[0..nobjects)). */
const rs_trace_object *rs_stepper_record(const rs_stepper *st, int depth, int k);

/* The ray the next sub-step works on, NULL at a pixel boundary of a flat scene. */
const rs_ray_frame *rs_stepper_ray(const rs_stepper *st);


#endif
