/*
 * test_tree.c — "why this colour?" (core/tree.c): hand-worked ray trees of
 * three small scenes — one light blocked and one lit, a mirror bounce, a
 * refraction that total internal reflection turns back — each term and
 * share computed here from the scene's numbers; the shares add up to the
 * pixel's linear value; each ray's sub-step is the one the stepper casts
 * it in; the tree's colour is the pixel the stepper writes.
 *
 * Every scene has a 1 × 1 screen, so its one ray is V = VV (Pa − Po), and
 * every hit, normal and N·L below follows from the scene's text by hand.
 */
#include <criterion/criterion.h>
#include <math.h>
#include <string.h>

#include "core/stepper.h"
#include "core/tree_build.h"
#include "prec.h"

/* Tolerances: a term against its hand-worked value (the core's rounding of
 * a few operations, in float as in quad), and the sum of the shares
 * against 100 %: the shares are of Y, which is linear, so they add up to
 * 100 % but for rounding. */
#define TOL_TERM 1e-5
#define TOL_SUM 1e-4

static rs_scene scene;
static rs_stepper st;
static rs_tree tree;

/* IEC 61966-2-1's decoding, written here again so the test does not use the core's. */
static double decode(double v)
{
    return v <= 0.04045 ? v / 12.92 : pow((v + 0.055) / 1.055, 2.4);
}

static double lum(double r, double g, double b)
{
    return 0.2126 * r + 0.7152 * g + 0.0722 * b;
}

/* Parses text, steps its one pixel to the end and builds the tree. */
static void build(const char *text)
{
    rs_error e;
    cr_assert_eq(rs_scene_parse(&scene, text, strlen(text), "tree.scene", &e), RS_OK, "%d:%d: %s",
                 e.line, e.col, e.msg);
    cr_assert_eq(rs_stepper_init(&st, &scene, rs_reading_fixed(), RS_FORMULA_STABLE, &e), RS_OK,
                 "%s", e.msg);
    rs_stepper_seek(&st, rs_stepper_pixel_end(&st, 0, 0));
    cr_assert_eq(rs_tree_current(&st, &tree), RS_OK);
    cr_assert_eq(tree.x, 0);
    cr_assert_eq(tree.color, st.image.px[0], "the tree's colour is the pixel written");
    cr_assert_eq(tree.steps, rs_stepper_pixel_steps(&st, 0, 0));
}

static void done(void)
{
    rs_stepper_free(&st);
    rs_scene_free(&scene);
}

/* Checks term i: its kind, light, node, linear value and removal. */
static void term_is(int i, int kind, int light, int node, double r, double g, double b, int removed)
{
    cr_assert_lt(i, tree.nterms);
    const rs_tree_term *m = &tree.terms[i];
    cr_assert_eq(m->kind, kind, "term %d is %s", i, rs_tree_term_name(m->kind));
    cr_assert_eq(m->light, light, "term %d's light", i);
    cr_assert_eq(m->node, node, "term %d's ray", i);
    cr_assert_eq(m->removed, removed, "term %d removed", i);
    cr_assert_float_eq(m->rgb[0], r, TOL_TERM, "term %d red %.9g, by hand %.9g", i, m->rgb[0], r);
    cr_assert_float_eq(m->rgb[1], g, TOL_TERM, "term %d green %.9g, by hand %.9g", i, m->rgb[1], g);
    cr_assert_float_eq(m->rgb[2], b, TOL_TERM, "term %d blue %.9g, by hand %.9g", i, m->rgb[2], b);
    const double Yp = lum(tree.value[0], tree.value[1], tree.value[2]);
    cr_assert_float_eq(m->share, 100 * lum(r, g, b) / Yp, 1e-3, "term %d's share %.6g", i, m->share);
}

/* The terms not removed add up to the pixel's linear value, their shares
 * to 100 %, and as shown (tenths) to exactly 100.0 %. */
static void sums_hold(void)
{
    double s[3] = {0, 0, 0}, share = 0;
    int tenths = 0;
    for (int i = 0; i < tree.nterms; i++)
        if (!tree.terms[i].removed) {
            for (int c = 0; c < 3; c++)
                s[c] += tree.terms[i].rgb[c];
            share += tree.terms[i].share;
            tenths += tree.terms[i].tenths;
        }
    for (int c = 0; c < 3; c++)
        cr_assert_float_eq(s[c], tree.value[c], TOL_TERM, "channel %d: terms %.9g, pixel %.9g", c,
                           s[c], tree.value[c]);
    cr_assert_float_eq(share, 100, TOL_SUM, "shares add up to %.9g %%", share);
    cr_assert_eq(tenths, 1000, "the shares shown add up to %d tenths", tenths);
    int root = 0;
    for (int i = 0; i < tree.nnodes; i += tree.nodes[i].size)
        root += tree.nodes[i].tenths;
    cr_assert_eq(root, 1000, "the primary rays' shares add up to 100.0 %%");
}

/* Stepping to after ray i's sub-step finds that ray just cast. */
static void cast_at(int i, rs_phase phase)
{
    const rs_tree_node *o = &tree.nodes[i];
    rs_stepper_seek(&st, rs_stepper_pixel_begin(&st, 0, 0) + o->at + 1);
    cr_assert_eq(st.last.phase, phase, "ray %d's sub-step is phase %d, not %d", i, st.last.phase,
                 phase);
    if (phase == RS_PHASE_LIGHT)
        cr_assert_eq(st.last.light, o->light);
    else if (phase != RS_PHASE_BUILD_V) {
        cr_assert_eq(st.nrays - 1, o->depth, "the cast ray is on top of the stack");
        cr_assert_eq(st.rays[st.nrays - 1].kind, o->kind);
    }
}

/*
 * Po (0, 0, 5) looks at the origin: V = (0, 0, −5) meets the plane z = 0
 * at X = 0, N = (0, 0, 1). cor 0.5 decodes to g; diffuse 0.5, ambient 0.1.
 * Light 0 at (0, 0, 10), white: L = N, N·L = 1, lit. Light 1 at (10, 0, 10),
 * red: L = (1, 0, 1)/√2, N·L = 1/√2, and the ball at (5, 0, 5) of radius 1
 * sits on that segment: blocked by object 1, its term removed.
 */
Test(tree, one_light_blocked_one_lit)
{
    build("observer 0 0 5\ntarget 0 0 0\nangle 40\nscreen 1 1\nbackground 0 0 0\n"
          "effects lambert shadows\nambient 0.1\n"
          "light position 0 0 10 color 1 1 1\nlight position 10 0 10 color 1 0 0\n"
          "plane point 0 0 0 normal 0 0 1 color 0.5 0.5 0.5 diffuse 0.5\n"
          "sphere center 5 0 5 radius 1 color 1 1 1\n");
    const double g = decode(0.5), nl1 = 1 / sqrt(2);
    cr_assert_eq(tree.nnodes, 3, "the primary ray and two shadow rays");
    cr_assert_eq(tree.nodes[0].kind, RS_RAY_PRIMARY);
    cr_assert_eq(tree.nodes[0].object, 0);
    cr_assert_eq(tree.nodes[1].kind, RS_RAY_SHADOW);
    cr_assert_eq(tree.nodes[1].light, 0);
    cr_assert_eq(tree.nodes[1].object, -1, "light 0 is lit");
    cr_assert_eq(tree.nodes[2].light, 1);
    cr_assert_eq(tree.nodes[2].object, 1, "light 1 is blocked by the ball");
    cr_assert_eq(tree.nterms, 3);
    term_is(0, RS_TERM_AMBIENT, -1, 0, 0.1 * g, 0.1 * g, 0.1 * g, 0);
    term_is(1, RS_TERM_DIFFUSE, 0, 1, 0.5 * g, 0.5 * g, 0.5 * g, 0);
    term_is(2, RS_TERM_DIFFUSE, 1, 2, 0.5 * nl1 * g, 0, 0, 1);
    cr_assert_float_eq(tree.value[0], 0.6 * g, TOL_TERM);
    /* grey: ambient is 0.1/0.6 of Y, light 0 the rest; the removed term
     * would have added 0.2126·0.5/√2·g of Y */
    cr_assert_eq(tree.terms[0].tenths, 167);
    cr_assert_eq(tree.terms[1].tenths, 833);
    cr_assert_eq(tree.terms[2].tenths, (int)(1000 * 0.2126 * 0.5 * nl1 / 0.6 + 0.5));
    cr_assert_eq(tree.nodes[2].tenths, 0, "a blocked shadow ray brings nothing");
    sums_hold();
    cr_assert_float_eq(tree.encoded[0], 1.055 * pow(0.6 * g, 1 / 2.4) - 0.055, 1e-5,
                       "the sRGB encoding is the last step");
    cast_at(0, RS_PHASE_BUILD_V);
    cast_at(1, RS_PHASE_LIGHT);
    cast_at(2, RS_PHASE_LIGHT);
    done();
}

/*
 * The same view of a mirror plane (reflect 0.5, phong): light 0 at
 * (0, 0, 6) lies along N, so L = E = H = N and N·L = N·H = 1: ambient
 * 0.1·g, diffuse 0.5·g, specular 0.2. The mirror ray R = (0, 0, 1) goes
 * back past Po to the red ball centred at (0, 0, 8), radius 1, hit at
 * (0, 0, 7) with N = (0, 0, −1); the light at (0, 0, 6) is along that N
 * too: ambient 0.1, diffuse 1, specular 0, each times reflect 0.5.
 */
Test(tree, mirror_bounce)
{
    build("observer 0 0 5\ntarget 0 0 0\nangle 40\nscreen 1 1\nbackground 0 0 0\n"
          "effects phong reflection 2\nambient 0.1\n"
          "light position 0 0 6 color 1 1 1\n"
          "plane point 0 0 0 normal 0 0 1 color 0.5 0.5 0.5 diffuse 0.5 specular 0.2 reflect 0.5\n"
          "sphere center 0 0 8 radius 1 color 1 0 0 specular 0\n");
    const double g = decode(0.5);
    cr_assert_eq(tree.nnodes, 2, "the primary ray and its mirror ray");
    cr_assert_eq(tree.nodes[1].kind, RS_RAY_REFLECTION);
    cr_assert_eq(tree.nodes[1].depth, 1);
    cr_assert_eq(tree.nodes[1].object, 1);
    cr_assert_float_eq(tree.nodes[1].weight, 0.5, 1e-12);
    cr_assert_eq(tree.nterms, 6);
    term_is(0, RS_TERM_AMBIENT, -1, 0, 0.1 * g, 0.1 * g, 0.1 * g, 0);
    term_is(1, RS_TERM_DIFFUSE, 0, 0, 0.5 * g, 0.5 * g, 0.5 * g, 0);
    term_is(2, RS_TERM_SPECULAR, 0, 0, 0.2, 0.2, 0.2, 0);
    term_is(3, RS_TERM_AMBIENT, -1, 1, 0.5 * 0.1, 0, 0, 0);
    term_is(4, RS_TERM_DIFFUSE, 0, 1, 0.5 * 1, 0, 0, 0);
    term_is(5, RS_TERM_SPECULAR, 0, 1, 0, 0, 0, 0);
    const double Y = lum(0.6 * g + 0.2 + 0.55, 0.6 * g + 0.2, 0.6 * g + 0.2);
    cr_assert_float_eq(tree.Y, Y, TOL_TERM);
    cr_assert_float_eq(tree.nodes[1].share, 100 * 0.2126 * 0.55 / Y, 1e-3, "the reflected term");
    sums_hold();
    cast_at(1, RS_PHASE_REFLECT);
    done();
}

/*
 * Po (0, 0, −1) behind a glass plane z = 0 (ior 1.5, transmit 0.5), looking
 * at Pa (3, 0, 0): the ray arrives from inside, going from 1.5 to air at
 * cos θ₁ = 1/√10, sin θ₁ = 3/√10 ≈ 0.95 > 1/1.5, so total internal
 * reflection sends it back to z < 0, where it meets nothing: the
 * background (0.2, 0.4, 0.6), decoded, times transmit 0.5. X = (3, 0, 0),
 * N turned to the ray = (0, 0, −1); the light at (3, 0, −2) lies along N,
 * N·L = 1, its shadow ray lit: ambient 0.1·g, diffuse 0.5·g.
 */
Test(tree, refraction_total_internal_reflection)
{
    build("observer 0 0 -1\ntarget 3 0 0\nangle 40\nscreen 1 1\nbackground 0.2 0.4 0.6\n"
          "effects lambert shadows refraction 2\nambient 0.1\n"
          "light position 3 0 -2 color 1 1 1\n"
          "plane point 0 0 0 normal 0 0 1 color 0.5 0.5 0.5 diffuse 0.5 transmit 0.5 ior 1.5\n");
    const double g = decode(0.5);
    cr_assert_eq(tree.nnodes, 3, "primary, its shadow ray, the refracted ray");
    const rs_tree_node *t = &tree.nodes[2];
    cr_assert_eq(t->kind, RS_RAY_REFRACTION);
    cr_assert_eq(t->tir, 1, "sin θ₁ = 0.95 > 1/1.5: total internal reflection");
    cr_assert_float_eq(t->n1, 1.5, 1e-6);
    cr_assert_float_eq(t->n2, 1, 1e-6);
    cr_assert_float_eq(t->dir[0], 3 / sqrt(10), 1e-6, "the mirror direction (3, 0, −1)/√10");
    cr_assert_float_eq(t->dir[2], -1 / sqrt(10), 1e-6);
    cr_assert_eq(t->object, -1, "down to the background");
    cr_assert_eq(tree.nterms, 3);
    term_is(0, RS_TERM_AMBIENT, -1, 0, 0.1 * g, 0.1 * g, 0.1 * g, 0);
    term_is(1, RS_TERM_DIFFUSE, 0, 1, 0.5 * g, 0.5 * g, 0.5 * g, 0);
    term_is(2, RS_TERM_BACKGROUND, -1, 2, 0.5 * decode(0.2), 0.5 * decode(0.4), 0.5 * decode(0.6), 0);
    sums_hold();
    cast_at(1, RS_PHASE_LIGHT);
    cast_at(2, RS_PHASE_REFRACT);
    done();
}

/* Antialiasing: N² primary rays, each weighted 1/N², whose shares add up
 * to 100 %; a flat scene's one term is the colour as written. */
Test(tree, antialias_averages_and_flat_is_as_written)
{
    build("observer 0 0 5\ntarget 0 0 0\nangle 40\nscreen 1 1\nbackground 0 0 0\n"
          "effects lambert antialias 3\nambient 0.2\nlight position 0 0 10 color 1 1 1\n"
          "plane point 0 0 0 normal 0 0 1 color 0.5 0.5 0.5 diffuse 0.5\n");
    cr_assert_eq(tree.samples, 9);
    int primaries = 0;
    for (int i = 0; i < tree.nnodes; i += tree.nodes[i].size, primaries++)
        cr_assert_float_eq(tree.nodes[i].weight, 1.0 / 9, 1e-7);
    cr_assert_eq(primaries, 9);
    sums_hold();
    done();
    build("observer 0 0 5\ntarget 0 0 0\nangle 40\nscreen 1 1\n"
          "plane point 0 0 0 normal 0 0 1 color 0.5 0.25 0\n");
    cr_assert_eq(tree.linear, 0);
    cr_assert_eq(tree.nterms, 1);
    term_is(0, RS_TERM_COLOUR, -1, 0, 0.5, 0.25, 0, 0);
    sums_hold();
    done();
}

/* A black pixel has no shares: none is made up. */
Test(tree, black_pixel_has_no_share)
{
    build("observer 0 0 5\ntarget 0 0 0\nangle 40\nscreen 1 1\nbackground 0 0 0\n"
          "effects lambert\nambient 0\nlight position 0 0 -10 color 1 1 1\n"
          "plane point 0 0 0 normal 0 0 1 color 0.5 0.5 0.5\n");
    cr_assert_eq(tree.Y, 0);
    cr_assert(isnan(tree.terms[0].share));
    cr_assert_eq(tree.terms[0].tenths, -1);
    done();
}

/* More rays than the tree keeps (100 samples of a primary ray and its 5
 * shadow rays: 600 > RS_TREE_NODES): the rest are left out and said to
 * be, and the colour is still the pixel's. */
Test(tree, too_many_rays_are_left_out_and_said)
{
    build("observer 0 0 5\ntarget 0 0 0\nangle 40\nscreen 1 1\nbackground 0 0 0\n"
          "effects lambert shadows antialias 10\nambient 0.1\n"
          "light position 0 0 10\nlight position 1 0 10\nlight position 2 0 10\n"
          "light position 3 0 10\nlight position 4 0 10\n"
          "plane point 0 0 0 normal 0 0 1 color 0.5 0.5 0.5\n");
    cr_assert_eq(tree.nnodes, RS_TREE_NODES);
    cr_assert_eq(tree.truncated, 1);
    done();
}
