/*
 * step.h — core: the names of the lecture's loop that hold no number, shared
 * by every precision's core and by every layer above it.
 *
 * Precision-neutral: nothing here mentions `real`, so draw/ and the other
 * layers compiled once include it, and so do the four builds of the core
 * (stepper.h, camera.h, object.h, scene.h and trace.h include it). The
 * functions are in step.c, which is compiled once.
 */
#ifndef RS_STEP_H
#define RS_STEP_H

#include <stddef.h>

#include "error.h"

/* ---- the reading of the lecture (camera.c builds it) ------------------------------ */

/* The lecture's slips, one bit each, named as in `--errata`. */
enum {
    RS_SLIP_ROW_RESET = 1 << 0,     /* "V.x = VV0.x": only x is reset at the end of a row */
    RS_SLIP_UPSIDE_DOWN = 1 << 1,   /* DYTV = DXTV × VV points up, yet row 0 is drawn on top */
    RS_SLIP_SQUARE_SCREEN = 1 << 2, /* "width (= height)": H = W even when Tx ≠ Ty */
    RS_SLIP_CORNER_RAYS = 1 << 3,   /* rays through grid corners, not pixel centres */
    RS_SLIP_ALL = (1 << 4) - 1
};

/* How V is advanced from one pixel to the next. */
typedef enum rs_stepping {
    RS_STEPPING_DIRECT,      /* V = VV0 + (x+½)·DXTF + (y+½)·DYTF for every pixel */
    RS_STEPPING_INCREMENTAL, /* V = V + DXTF per pixel and + DYTF per row, as printed */
    RS_STEPPING_KAHAN        /* the same additions, Kahan-compensated (docs/accuracy.md) */
} rs_stepping;

/* The stepping's name, as in `--stepping`: "direct", "incremental", "kahan". */
const char *rs_stepping_name(rs_stepping s);

/* Which reading of the lecture is in force. */
typedef struct rs_reading {
    unsigned errata;      /* RS_SLIP_* bits that are on */
    rs_stepping stepping; /* how V is advanced */
} rs_reading;

rs_reading rs_reading_fixed(void);      /* no slips, direct stepping (the default) */
rs_reading rs_reading_as_written(void); /* all four slips, incremental stepping */

/* Parses a comma-separated list of slip names ("row-reset,upside-down") into
 * RS_SLIP_* bits. An empty list is no slips. Returns RS_ERR_USAGE naming the
 * unknown word otherwise. */
rs_status rs_errata_parse(const char *list, unsigned *bits, rs_error *e);

/* Writes the slip names of `bits`, comma-separated ("none" for 0), into buf. */
void rs_errata_format(unsigned bits, char *buf, size_t n);

/* Names of the slips in bit order, for help texts and the UI. */
extern const char *const rs_slip_names[4];

#define RS_SCREEN_MAX 16384

/* ---- the camera's construction, the lecture's first half ------------------------- */

/* The camera is built in the lecture's order before the scan begins, one
 * step per vector: a host shows how many are built. 0 is the data alone
 * (Po, Pa, α, Tx, Ty, UP); step RS_CAM_VV0 (= RS_CAM_STEPS) has built the
 * whole camera, and is where the scan starts. */
typedef enum rs_cam_step {
    RS_CAM_DATA, /* nothing built yet */
    RS_CAM_VV,   /* VV = Pa − Po */
    RS_CAM_DXTV, /* DXTV = n(VV × UP) */
    RS_CAM_DYTV, /* DYTV = n(DXTV × VV) */
    RS_CAM_RX,   /* the virtual screen's W and H from α, and RX = W/Tx, RY = H/Ty */
    RS_CAM_DXTF, /* DXTF = DXTV·RX */
    RS_CAM_DYTF, /* DYTF = DYTV·RY */
    RS_CAM_VV1,  /* VV1 = VV − Tx/2·DXTF */
    RS_CAM_VV0,  /* VV0 = VV1 − Ty/2·DYTF */
    RS_CAM_STEPS = RS_CAM_VV0
} rs_cam_step;

/* The step's name as the lecture writes what it builds: "VV", "DXTV",
 * "DYTV", "RX", "DXTF", "DYTF", "VV1", "VV0" ("data" for RS_CAM_DATA). */
const char *rs_cam_step_name(int step);
/* The step a name gives, as --camera reads it: the names above (RY, W and
 * H name the screen's step too, as RX does); −1 for none. */
int rs_cam_step_parse(const char *name);

/* ---- objects, formulas and effects ------------------------------------------------- */

typedef enum rs_kind {
    RS_SPHERE,
    RS_PLANE,
    RS_DISK,
    RS_TRIANGLE,
    RS_BOX,
    RS_CYLINDER,
    RS_CONE,
    RS_TORUS,
    RS_KIND_COUNT
} rs_kind;

/* Which family of formulas an intersection uses. */
typedef enum rs_formula {
    RS_FORMULA_STABLE, /* cancellation-free (default); see docs/objects.md */
    RS_FORMULA_NAIVE   /* the textbook form, kept to show what it costs */
} rs_formula;

/* The formula family's name, as in `--formula`: "stable" or "naive". */
const char *rs_formula_name(rs_formula f);

/* The material attributes, in the order of rs_material's fields. */
enum { RS_MAT_DIFFUSE, RS_MAT_SPECULAR, RS_MAT_SHININESS, RS_MAT_REFLECT, RS_MAT_TRANSMIT,
       RS_MAT_IOR, RS_MAT_COUNT };

/* The effects a scene asks for (the `effects` and `ambient` statements). */
enum {
    RS_FX_LAMBERT = 1 << 0,    /* diffuse shading from each light */
    RS_FX_PHONG = 1 << 1,      /* diffuse plus a Blinn–Phong highlight */
    RS_FX_SHADOWS = 1 << 2,    /* a shadow ray per light that a shaded hit faces */
    RS_FX_REFLECTION = 1 << 3, /* mirror rays, up to reflection_depth on a path */
    RS_FX_REFRACTION = 1 << 4  /* refracted rays, up to refraction_depth on a path */
};

#define RS_DEPTH_MAX 16     /* largest reflection or refraction DEPTH */
#define RS_ANTIALIAS_MAX 16 /* largest antialias N */

#define RS_TRACE_TERMS 24 /* the torus needs the most: origin shift, 5 coefficients, steps */
#define RS_TRACE_ROOTS 4  /* a quartic has at most four real roots */

/* One line of an object's derivation: how a coefficient comes from the
 * inputs, "a = V·V = {V}·{V} = {a}", the symbolic form, then the same with
 * the record's terms as {fields} written in, then its value; a field may
 * name a vector's component, {P.x}. A line is shown only when every field
 * it names is in the record. note: what a new name means, or why a stable
 * formula is rearranged from the textbook's (a message, N_), or NULL.
 * Static arrays, ended by a line whose form is NULL. */
typedef struct rs_derive_line {
    const char *form;
    const char *note;
} rs_derive_line;

#define RS_DERIVE_LINES 24 /* lines of a derivation: the triangle's Möller–Trumbore has most */

/* Rays cast, by kind, under the rules of docs/effects.md. */
typedef struct rs_ray_counts {
    unsigned long long primary;    /* Tx·Ty·N² (N of `antialias`, 1 without) */
    unsigned long long shadow;     /* one per light that a shaded hit faces (with shadows) */
    unsigned long long reflection; /* one per hit on a reflect > 0 object with depth left */
    unsigned long long refraction; /* one per hit on a transmit > 0 object with depth left */
} rs_ray_counts;

/* ---- the scan loop's sub-steps (stepper.h) ----------------------------------------- */

/* The sub-step that the next call to rs_stepper_step executes. */
typedef enum rs_phase {
    RS_PHASE_BUILD_V, /* V for (x, y): from VV0, by V + DXTF, or by the row's end code */
    RS_PHASE_TEST,    /* intersect the current ray with object k */
    RS_PHASE_CHOOSE,  /* the nearest hit in front of the ray's origin wins */
    RS_PHASE_WRITE,   /* putpixel(x, y, cor), or the background */
    /* with effects only (docs/effects.md): */
    RS_PHASE_LIGHT,   /* light j at the hit: N·L, and its shadow ray if it faces it */
    RS_PHASE_REFLECT, /* the mirror ray R = V − 2(V·N)N */
    RS_PHASE_REFRACT, /* the refracted ray (Snell), or the mirror ray on total internal reflection */
    RS_PHASE_SHADE    /* the ray's colour: ambient + lights + reflect·R + transmit·T */
} rs_phase;

/* The ray a sub-step works on. */
typedef enum rs_ray_kind {
    RS_RAY_PRIMARY, /* from the observer Po through the pixel */
    RS_RAY_SHADOW,  /* from a hit towards a light */
    RS_RAY_REFLECTION,
    RS_RAY_REFRACTION,
    RS_RAY_KIND_COUNT
} rs_ray_kind;

/* One executed sub-step, as hosts show it and breakpoints test it. */
typedef struct rs_substep {
    rs_phase phase;  /* what it did */
    rs_ray_kind ray; /* on which ray */
    int k;           /* object tested (RS_PHASE_TEST), else -1 */
    int depth;       /* 0 on the primary ray, 1 on a ray it spawned, ... */
    int light;       /* light of RS_PHASE_LIGHT and of a shadow ray's tests, else -1 */
} rs_substep;

#define RS_RAY_STACK (2 * RS_DEPTH_MAX + 2) /* primary, every reflection and refraction, a shadow ray */
#define RS_SECONDARY_MAX 64                 /* secondary rays recorded per pixel */

/* How far the current pixel's primary ray has got. */
typedef struct rs_progress {
    int x, y;    /* pixel (rs_stepper_current); −1, −1 before the first sub-step */
    int built;   /* 1 once V has been built for it */
    int tested;  /* objects tested so far (0..nobjects) */
    int chosen;  /* 1 once the nearest hit has been chosen (st->winner valid) */
    int written; /* 1 once putpixel has run */
} rs_progress;

/* Events a sub-step can raise, for breakpoints and hosts. */
enum {
    RS_EV_PIXEL = 1 << 0,    /* a pixel was written */
    RS_EV_ROW = 1 << 1,      /* the last pixel of a row was written */
    RS_EV_FRAME = 1 << 2,    /* the last pixel of the frame was written */
    RS_EV_HIT = 1 << 3,      /* the object just tested was hit */
    RS_EV_NEG_ROOT = 1 << 4, /* the object just tested has a root with s < 0 */
    RS_EV_NAN = 1 << 5,      /* a NaN appeared in V or in the object's numbers */
    RS_EV_STEP = 1 << 6      /* a sub-step was executed: set on every step but past the end */
};

/* Granularity of a step, forwards or backwards. */
typedef enum rs_step_size {
    RS_SIZE_SUB,   /* one sub-step */
    RS_SIZE_PIXEL, /* to the end of a pixel */
    RS_SIZE_ROW,   /* to the end of a row */
    RS_SIZE_FRAME  /* to the end of the frame */
} rs_step_size;

/* The ray kind's name, as in the counters and traces: "primary", "shadow",
 * "reflection", "refraction". */
const char *rs_ray_kind_name(rs_ray_kind k);

#endif
