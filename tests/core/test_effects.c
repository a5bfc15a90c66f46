/*
 * test_effects.c — the effects: the stepper's variable sub-steps give the
 * full-speed render's picture exactly under every set of effects; stepping
 * back is exact; the ray counts follow the rules of docs/effects.md exactly;
 * no acne far from the origin; light crosses a thin glass shell.
 */
#include <criterion/criterion.h>
#include <stdio.h>
#include <string.h>

#include "core/render.h"
#include "core/shade.h"
#include "core/stepper.h"
#include "prec.h"

static rs_scene scene;

/* Parses a scene from text; the test fails on a parse error. */
static void load(const char *text)
{
    rs_error e;
    cr_assert_eq(rs_scene_parse(&scene, text, strlen(text), "fx.scene", &e), RS_OK, "%d:%d: %s",
                 e.line, e.col, e.msg);
}

/* Renders at full speed with reading r, on three threads (more than the
 * cores of a small machine, so rows finish out of order); the rays cast go to *n. */
static rs_image render(rs_reading r, rs_ray_counts *n)
{
    rs_camera c;
    rs_image im;
    rs_error e;
    cr_assert_eq(rs_scene_camera(&scene, r, &c, &e), RS_OK, "%s", e.msg);
    cr_assert_eq(rs_image_init(&im, c.d.Tx, c.d.Ty, &e), RS_OK);
    memset(n, 0, sizeof *n);
    const rs_render_opts o = {3, NULL, NULL, 1}; /* every thread, however small the frame */
    cr_assert_eq(rs_render_with(&scene, &c, RS_FORMULA_STABLE, &im, n, &o), RS_OK);
    return im;
}

static int count_diff(const rs_image *a, const rs_image *b)
{
    int n = 0;
    for (int i = 0; i < a->w * a->h; i++)
        n += a->px[i] != b->px[i];
    return n;
}

/* Pixels whose channels differ by more than tol. */
static int count_off(const rs_image *a, const rs_image *b, int tol)
{
    int n = 0;
    for (int i = 0; i < a->w * a->h; i++)
        for (int sh = 0; sh < 24; sh += 8) {
            int d = (int)(a->px[i] >> sh & 255) - (int)(b->px[i] >> sh & 255);
            if (d > tol || d < -tol) {
                n++;
                break;
            }
        }
    return n;
}

#define HEAD "observer 1.5 2.5 7\ntarget 0 0.6 0\nangle 55\nscreen 24 18\n"
#define LIGHTS "light position 4 6 5 color 1 1 1\nlight position -5 3 2 color 0.4 0.5 0.6\n"
#define OBJECTS                                                                                  \
    "plane point 0 0 0 normal 0 1 0 color 0.8 0.8 0.7 checker 0.3 0.3 0.5 square 0.5 reflect 0.3\n" \
    "sphere center 0 1 0 radius 1 color 0.9 0.3 0.2 reflect 0.4 specular 0.8 shininess 40\n"     \
    "sphere center 1.7 0.6 0.8 radius 0.6 color 0.7 0.9 1 transmit 0.8 ior 1.5 diffuse 0.2\n"    \
    "box min -2.5 0 -1 max -1.5 1.2 0 color 0.2 0.6 0.3\n"

/* The sets of effects the tests step through, one scene each. */
static const char *const sets[] = {
    "effects flat antialias 2\n",
    "effects lambert\n",
    "effects lambert shadows\n",
    "effects phong shadows\n",
    "effects phong reflection 2\n",
    "effects lambert refraction 3\n",
    "effects flat reflection 1 refraction 2\n",
    "effects phong shadows reflection 3 refraction 3 antialias 2\n",
};

static void load_set(int i)
{
    char text[2048];
    snprintf(text, sizeof text, HEAD "%s" LIGHTS OBJECTS, sets[i]);
    rs_scene_free(&scene);
    load(text);
}

static void check_stepper(rs_reading r, const char *set)
{
    rs_ray_counts n;
    rs_image full = render(r, &n);
    rs_stepper st;
    rs_error e;
    cr_assert_eq(rs_stepper_init(&st, &scene, r, RS_FORMULA_STABLE, &e), RS_OK, "%s", e.msg);
    long long steps = 0;
    while (rs_stepper_step(&st))
        steps++;
    cr_expect_eq(steps, st.total);
    cr_expect_eq(count_diff(&full, &st.image), 0, "stepper and render differ under %s", set);
    cr_expect(st.counts.primary == n.primary && st.counts.shadow == n.shadow &&
                  st.counts.reflection == n.reflection && st.counts.refraction == n.refraction,
              "counts differ under %s: %llu/%llu %llu/%llu %llu/%llu %llu/%llu", set,
              st.counts.primary, n.primary, st.counts.shadow, n.shadow, st.counts.reflection,
              n.reflection, st.counts.refraction, n.refraction);
    rs_stepper_free(&st);
    rs_image_free(&full);
}

static void unload(void) { rs_scene_free(&scene); }

TestSuite(effects, .fini = unload);

Test(effects, stepper_equals_render_in_every_set_and_reading)
{
    memset(&scene, 0, sizeof scene);
    /* every set, in every reading: each combination of slips, both steppings */
    for (int i = 0; i < (int)(sizeof sets / sizeof sets[0]); i++) {
        load_set(i);
        for (unsigned bits = 0; bits <= RS_SLIP_ALL; bits++) {
            check_stepper((rs_reading){bits, RS_STEPPING_DIRECT}, sets[i]);
            check_stepper((rs_reading){bits, RS_STEPPING_INCREMENTAL}, sets[i]);
        }
    }
}

/* A position's visible state, from a seek back and from a forward run. */
static void expect_same(const rs_stepper *a, const rs_stepper *b)
{
    cr_assert_eq(a->pos, b->pos);
    cr_expect(a->x == b->x && a->y == b->y && a->phase == b->phase && a->nrays == b->nrays &&
                  a->sample == b->sample && a->k == b->k,
              "loop position differs at %lld", a->pos);
    cr_expect(memcmp(&a->last, &b->last, sizeof a->last) == 0, "last sub-step differs at %lld",
              a->pos);
    cr_expect(memcmp(&a->counts, &b->counts, sizeof a->counts) == 0, "counts differ at %lld",
              a->pos);
    if (a->nrays > 0) {
        const rs_ray_frame *fa = rs_stepper_ray(a), *fb = rs_stepper_ray(b);
        cr_expect(same_reals(&fa->V, &fb->V, sizeof fa->V) && fa->kind == fb->kind &&
                      fa->c.r == fb->c.r && fa->c.g == fb->c.g && fa->c.b == fb->c.b,
                  "current ray differs at %lld", a->pos);
    }
    cr_expect_eq(a->nsec, b->nsec);
    /* the primary ray's frame, which the panels read whatever ray is current */
    const rs_ray_frame *pa = &a->rays[0], *pb = &b->rays[0];
    if (a->nrays > 0)
        cr_expect(pa->k == pb->k && pa->best == pb->best && pa->light == pb->light &&
                      pa->lit == pb->lit && same_reals(&pa->hit.s, &pb->hit.s, sizeof pa->hit.s) &&
                      same_reals(&pa->sf.N, &pb->sf.N, sizeof pa->sf.N) &&
                      same_reals(&pa->g.L, &pb->g.L, sizeof pa->g.L) &&
                      same_reals(&pa->c, &pb->c, sizeof pa->c),
                  "primary frame differs at %lld", a->pos);
    /* what the panels show of the pixel: its colour is 0 until the last sample is shaded */
    cr_expect(a->color == b->color && a->chosen == b->chosen && a->written == b->written &&
                  a->winner == b->winner && a->best == b->best,
              "pixel state differs at %lld: cor #%06x / #%06x", a->pos, (unsigned)a->color,
              (unsigned)b->color);
    if (a->best >= 0)
        cr_expect(a->best_hit.s == b->best_hit.s, "best hit differs at %lld", a->pos);
    long long written = rs_stepper_pixels_written(a);
    cr_expect_eq(memcmp(a->image.px, b->image.px, (size_t)written * sizeof *a->image.px), 0);
}

Test(effects, seeking_back_is_exact_when_pixels_differ_in_length)
{
    memset(&scene, 0, sizeof scene);
    load_set(7);
    rs_stepper back, fwd;
    cr_assert_eq(rs_stepper_init(&back, &scene, rs_reading_fixed(), RS_FORMULA_STABLE, NULL), RS_OK);
    cr_assert_eq(rs_stepper_init(&fwd, &scene, rs_reading_fixed(), RS_FORMULA_STABLE, NULL), RS_OK);
    cr_expect_eq(back.uniform, 0, "pixels of this scene have different sub-step lists");
    long long shortest = back.total, longest = 0;
    for (int p = 0; p < 24 * 18; p++) {
        const long long n = rs_stepper_pixel_steps(&back, p % 24, p / 24);
        shortest = n < shortest ? n : shortest;
        longest = n > longest ? n : longest;
    }
    cr_expect(shortest < longest, "%lld .. %lld sub-steps a pixel", shortest, longest);
    rs_stepper_seek(&back, back.total);
    unsigned seed = 99;
    for (long long p = back.total; p >= 0; p -= 1 + (seed = seed * 1103515245u + 12345u) % 2000) {
        rs_stepper_seek(&back, p);
        if (fwd.pos > p)
            rs_stepper_seek(&fwd, 0);
        rs_stepper_run(&fwd, p - fwd.pos, 0);
        expect_same(&back, &fwd);
    }
    /* pixel steps forward and back land on pixel boundaries */
    rs_stepper_seek(&back, rs_stepper_pixel_begin(&back, 10, 9));
    rs_stepper_seek(&back, rs_stepper_target(&back, RS_SIZE_PIXEL, +1));
    cr_expect_eq(back.pos, rs_stepper_pixel_end(&back, 10, 9));
    rs_stepper_seek(&back, rs_stepper_target(&back, RS_SIZE_PIXEL, -1));
    cr_expect_eq(back.pos, rs_stepper_pixel_begin(&back, 10, 9));
    rs_stepper_free(&back);
    rs_stepper_free(&fwd);
}

/* A jump forwards with the rendered frame (rs_stepper_seek_with) leaves
 * exactly what a forward run leaves, in pixels of different lengths and in
 * both steppings. */
Test(effects, jumping_with_the_rendered_frame_is_exact)
{
    memset(&scene, 0, sizeof scene);
    const int set[2] = {2, 7};
    const rs_reading readings[2] = {rs_reading_fixed(), rs_reading_as_written()};
    for (int i = 0; i < 2; i++)
        for (int j = 0; j < 2; j++) {
            load_set(set[i]);
            rs_ray_counts n;
            rs_image frame = render(readings[j], &n);
            rs_stepper jump, fwd;
            cr_assert_eq(rs_stepper_init(&jump, &scene, readings[j], RS_FORMULA_STABLE, NULL), RS_OK);
            cr_assert_eq(rs_stepper_init(&fwd, &scene, readings[j], RS_FORMULA_STABLE, NULL), RS_OK);
            unsigned seed = 7;
            for (long long p = 0; p < jump.total; p += 1 + (seed = seed * 1103515245u + 12345u) % 3000) {
                rs_stepper_seek_with(&jump, p, &frame);
                rs_stepper_run(&fwd, p - fwd.pos, 0);
                expect_same(&jump, &fwd);
            }
            rs_stepper_seek_with(&jump, jump.total, &frame);
            rs_stepper_run(&fwd, fwd.total - fwd.pos, 0);
            expect_same(&jump, &fwd);
            cr_expect_eq(count_diff(&jump.image, &frame), 0, "the whole frame, %s", sets[set[i]]);
            rs_stepper_free(&jump);
            rs_stepper_free(&fwd);
            rs_image_free(&frame);
        }
}

/* ---- ray counts, exact ---------------------------------------------------- */

/* Looking straight down at a floor that fills the screen. */
#define FLOOR "observer 0 5 0.001\ntarget 0 0 0\nangle 40\nscreen 20 15\n" \
              "plane point 0 0 0 normal 0 1 0 color 0.5 0.5 0.5\n"

Test(effects, flat_casts_one_primary_ray_a_pixel_and_nothing_else)
{
    load(FLOOR "light position 0 3 0\n");
    rs_ray_counts n;
    rs_image im = render(rs_reading_fixed(), &n);
    cr_expect(n.primary == 300 && n.shadow == 0 && n.reflection == 0 && n.refraction == 0);
    rs_image_free(&im);
}

Test(effects, antialias_n_casts_n_squared_primary_rays_a_pixel)
{
    load(FLOOR "effects antialias 3\n");
    rs_ray_counts n;
    rs_image im = render(rs_reading_fixed(), &n);
    cr_expect_eq(n.primary, 9u * 300u);
    cr_expect(n.shadow == 0 && n.reflection == 0 && n.refraction == 0);
    rs_image_free(&im);
}

/* One light above the floor, which every hit faces, and one below it, which
 * none does: one shadow ray a pixel. Lambert without shadows casts none. */
Test(effects, shadow_rays_one_per_light_a_hit_faces)
{
    load(FLOOR "effects lambert shadows\nlight position 1 3 1\nlight position 0 -2 0\n");
    rs_ray_counts n;
    rs_image im = render(rs_reading_fixed(), &n);
    cr_expect_eq(n.primary, 300u);
    cr_expect_eq(n.shadow, 300u);
    rs_image_free(&im);
    rs_scene_free(&scene);
    load(FLOOR "effects lambert\nlight position 1 3 1\nlight position 0 -2 0\n");
    im = render(rs_reading_fixed(), &n);
    cr_expect_eq(n.shadow, 0u);
    rs_image_free(&im);
}

/* The same rule counted independently: for each pixel's primary hit, the
 * lights with N·L > 0, N turned towards the observer. */
Test(effects, shadow_rays_follow_the_rule_on_curved_surfaces)
{
    load(HEAD "effects phong shadows\n" LIGHTS
              "plane point 0 0 0 normal 0 1 0 color 0.8 0.8 0.7\n"
              "sphere center 0 1 0 radius 1 color 0.9 0.3 0.2\n"
              "torus center 1.8 0.5 0.5 axis 0.3 1 0.2 major 0.6 minor 0.2 color 1 1 0\n");
    rs_ray_counts n;
    rs_image im = render(rs_reading_fixed(), &n);
    rs_camera c;
    cr_assert_eq(rs_scene_camera(&scene, rs_reading_fixed(), &c, NULL), RS_OK);
    unsigned long long want = 0;
    for (int y = 0; y < c.d.Ty; y++)
        for (int x = 0; x < c.d.Tx; x++) {
            const vec3 V = rs_camera_ray(&c, x, y);
            rs_hit h;
            if (rs_scene_nearest(&scene, c.d.Po, V, RS_S_EYE, RS_FORMULA_STABLE, &h) < 0)
                continue;
            const vec3 N = v3_dot(V, h.normal) > 0 ? v3_neg(h.normal) : h.normal;
            for (int j = 0; j < scene.nlights; j++)
                want += v3_dot(N, v3_sub(scene.lights[j].position, h.point)) > 0;
        }
    cr_expect_eq(n.shadow, want, "%llu shadow rays, the rule gives %llu", n.shadow, want);
    cr_expect(want > 300, "the scene has hits lit by both lights (%llu)", want);
    rs_image_free(&im);
}

/* Between two parallel mirrors every ray bounces for ever: each pixel stops
 * at exactly DEPTH reflection rays. */
Test(effects, facing_mirrors_stop_at_depth)
{
    for (int depth = 0; depth <= 6; depth += 3) {
        char text[512];
        snprintf(text, sizeof text,
                 "observer 0 0 0.5\ntarget 0.2 0.1 -1\nangle 60\nscreen 16 12\n"
                 "effects lambert reflection %d\nlight position 0 0 0\n"
                 "plane point 0 0 -1 normal 0 0 1 color 0.2 0.2 0.2 reflect 0.9\n"
                 "plane point 0 0 1 normal 0 0 -1 color 0.2 0.2 0.2 reflect 0.9\n",
                 depth);
        rs_scene_free(&scene);
        load(text);
        rs_ray_counts n;
        rs_image im = render(rs_reading_fixed(), &n);
        cr_expect_eq(n.reflection, (unsigned long long)depth * 192u, "DEPTH %d: %llu", depth,
                     n.reflection);
        rs_image_free(&im);
        rs_stepper st;
        cr_assert_eq(rs_stepper_init(&st, &scene, rs_reading_fixed(), RS_FORMULA_STABLE, NULL), RS_OK);
        rs_stepper_seek(&st, rs_stepper_pixel_end(&st, 7, 5));
        const rs_ray_counts a = st.counts;
        rs_stepper_seek(&st, rs_stepper_pixel_end(&st, 8, 5));
        cr_expect_eq(st.counts.reflection - a.reflection, (unsigned long long)depth);
        rs_stepper_free(&st);
    }
}

/* ---- self-intersection ---------------------------------------------------- */

/* A lit sphere far from the origin: with shadows on, no point of it may
 * shadow itself (acne), so the picture is the one without shadows. */
Test(effects, no_acne_far_from_the_origin)
{
    const char *base = "observer 100002 -99998.5 30005\ntarget 100000 -100000 30000\nangle 40\n"
                       "screen 48 36\nlight position 100010 -99990 30010\n"
                       "sphere center 100000 -100000 30000 radius 1 color 0.9 0.9 0.9\n"
                       "sphere center 100000.8 -99999.2 30000.4 radius 0.3 color 0.3 0.9 0.3\n";
    char text[1024];
    snprintf(text, sizeof text, "%seffects lambert\n", base);
    load(text);
    rs_ray_counts n;
    rs_image plain = render(rs_reading_fixed(), &n);
    rs_scene_free(&scene);
    snprintf(text, sizeof text, "%seffects lambert shadows\n", base);
    load(text);
    rs_image shadowed = render(rs_reading_fixed(), &n);
    /* the small sphere does shade part of the large one, so compare only
     * pixels that no blocker can reach: count how many differ at all */
    rs_stepper st;
    cr_assert_eq(rs_stepper_init(&st, &scene, rs_reading_fixed(), RS_FORMULA_STABLE, NULL), RS_OK);
    int self = 0, blocked = 0;
    while (rs_stepper_step(&st))
        for (int i = 0; i < st.nsec && i < RS_SECONDARY_MAX; i++)
            if (st.sec[i].kind == RS_RAY_SHADOW && st.sec[i].done && st.sec[i].hit >= 0 &&
                st.phase == RS_PHASE_WRITE) {
                blocked++;
                self += st.sec[i].hit == st.sec[i].from;
            }
    cr_expect_eq(self, 0, "%d shadow rays were blocked by the surface they leave", self);
    cr_expect(blocked > 0, "the small sphere shades the large one");
    cr_expect(count_diff(&plain, &shadowed) > 0);
    rs_stepper_free(&st);
    rs_image_free(&plain);
    rs_image_free(&shadowed);
}

/* The origin of a ray leaving a sphere's surface, from many computed hits far
 * from the origin: the line from it never meets the sphere again on the side
 * it leaves to. */
Test(effects, ray_origin_clears_the_surface)
{
    const vec3 C = v3(1e5, -1e5, 3e4);
    const rs_object o = {.kind = RS_SPHERE, .u.sphere = {C, 1}};
    unsigned seed = 7;
    int fails = 0;
    for (int i = 0; i < 2000; i++) {
        seed = seed * 1103515245u + 12345u;
        const real a = (real)(seed % 10000) / 10000 * 2 * RS_PI;
        seed = seed * 1103515245u + 12345u;
        const real b = (real)(seed % 10000) / 10000 * RS_PI / 2;
        const vec3 P = v3_add(C, v3(5 * r_cos(a) * r_cos(b), 5 * r_sin(b), 5 * r_sin(a) * r_cos(b)));
        const vec3 V = v3_sub(C, P);
        rs_hit h;
        if (!rs_object_intersect(&o, 0, P, V, RS_FORMULA_STABLE, &h, NULL))
            continue;
        rs_surface sf;
        rs_surface_at(&sf, P, V, &h);
        /* outwards: a shadow ray towards a light on this side */
        const vec3 L = v3_norm(v3_add(h.normal, v3(0.3, 0.2, -0.1)));
        if (v3_dot(L, h.normal) <= 0)
            continue;
        fails += rs_object_any_hit(&o, rs_ray_origin(&sf, L), L, 1e9, RS_FORMULA_STABLE);
    }
    cr_expect_eq(fails, 0, "%d of the rays hit the sphere they leave", fails);
}

/* A glass shell: two concentric spheres whose radii differ by 4·10⁻⁵, the
 * outer of glass, the inner of air, both fully transmitting, black and
 * without diffuse light, so they add nothing of their own. Light crosses both walls: the picture is the
 * scene behind (up to the shift of rays grazing the rim), and a central
 * pixel casts exactly four refraction rays. */
Test(effects, light_crosses_a_thin_glass_shell)
{
    const char *base = "observer 0 0.3 6\ntarget 0 0 0\nangle 40\nscreen 40 30\n"
                       "effects lambert refraction 8\nambient 0.2\n"
                       "light position 3 5 8\n"
                       "plane point 0 0 -3 normal 0 0 1 color 0.2 0.5 0.8\n"
                       "sphere center -0.4 0.3 -2 radius 0.6 color 0.9 0.6 0.1\n"
                       "box min 0.1 -0.9 -2.5 max 0.9 -0.1 -1.7 color 0.1 0.7 0.3\n";
    load(base);
    rs_ray_counts n;
    rs_image open = render(rs_reading_fixed(), &n);
    cr_expect_eq(n.refraction, 0u);
    rs_scene_free(&scene);
    char text[1024];
    snprintf(text, sizeof text,
             "%ssphere center 0 0 0 radius 1 color 0 0 0 transmit 1 ior 1.5 diffuse 0\n"
             "sphere center 0 0 0 radius 0.99996 color 0 0 0 transmit 1 ior 1 diffuse 0\n",
             base);
    load(text);
    rs_image shell = render(rs_reading_fixed(), &n);
    const int off = count_off(&open, &shell, 2);
    cr_expect(off <= 1200 / 100, "%d of 1200 pixels differ by more than 2/255", off);
    rs_stepper st;
    cr_assert_eq(rs_stepper_init(&st, &scene, rs_reading_fixed(), RS_FORMULA_STABLE, NULL), RS_OK);
    rs_stepper_seek(&st, rs_stepper_pixel_begin(&st, 20, 15));
    const rs_ray_counts a = st.counts;
    rs_stepper_seek(&st, rs_stepper_pixel_end(&st, 20, 15));
    cr_expect_eq(st.counts.refraction - a.refraction, 4u);
    for (int i = 0; i < 4; i++)
        cr_expect(st.sec[i].kind == RS_RAY_REFRACTION && !st.sec[i].tir &&
                      st.sec[i].from == (i == 0 || i == 3 ? 3 : 4),
                  "ray %d leaves object %d", i, st.sec[i].from);
    cr_expect(st.sec[0].n1 == 1 && st.sec[0].n2 == (real)1.5 && st.sec[1].n1 == (real)1.5 &&
              st.sec[1].n2 == 1 && st.sec[2].n1 == 1 && st.sec[2].n2 == (real)1.5 &&
              st.sec[3].n1 == (real)1.5 && st.sec[3].n2 == 1);
    rs_stepper_free(&st);
    rs_image_free(&open);
    rs_image_free(&shell);
}

/* ---- maths, against hand-worked numbers ----------------------------------- */

Test(effects, mirror_and_snell_by_hand)
{
    /* 45° onto the floor: R = V − 2(V·N)N. With N = (0, 1, 0), V·N is V.y
     * and 2(V·N)N is 2V.y on y alone: every operation is exact, so is R. */
    const vec3 D = v3_norm(v3(1, -1, 0)), N = v3(0, 1, 0);
    const vec3 R = rs_reflect(D, N);
    cr_expect(R.x == D.x && R.y == -D.y && R.z == 0);
    /* air to glass at 45°: sin θ2 = sin 45° / 1.5 = 0.4714045. D's
     * normalisation (a square root and a division), then η·D and
     * η·cos θ1 − √(1 − η²(1 − cos²θ1)): about ten roundings of values below 1,
     * against values worked out in double: 16ε. */
    vec3 T;
    cr_assert(rs_refract(D, N, 1, 1.5, &T));
    cr_expect(fabs((double)T.x - 0.47140452079103168) < TOL_D(16), "sin θ2 = %.17g", (double)T.x);
    cr_expect(fabs((double)T.y + 0.88191710368819687) < TOL_D(16), "cos θ2 = %.17g", (double)T.y);
    /* glass to air at 45°: sin θ2 = 1.06 > 1, total internal reflection */
    cr_expect(!rs_refract(D, N, 1.5, 1, &T));
    /* sRGB: 0.5 decodes to 0.2140411, and back. (v + 0.055) / 1.055 is off
     * by 3ε relatively (its constants rounded to real, an addition and a
     * division), the power 2.4 multiplies that by 2.4 and rounds once more:
     * 8ε of 0.214, under 2ε absolutely; 4ε. Back again the power 1/2.4 divides
     * that by 2.4, and 1.055·x − 0.055 rounds three times more, of 0.5: 8ε. */
    cr_expect(fabs((double)rs_srgb_decode((real)0.5) - 0.21404114048223255) < TOL_D(4),
              "decode(0.5) = %.17g", (double)rs_srgb_decode((real)0.5));
    cr_expect(fabs((double)rs_srgb_encode(rs_srgb_decode((real)0.5)) - 0.5) < TOL_D(8),
              "encode(decode(0.5)) = %.17g", (double)rs_srgb_encode(rs_srgb_decode((real)0.5)));
}

/* ---- statements ----------------------------------------------------------- */

static void expect_error(const char *text, int line, int col, const char *msg)
{
    rs_scene s;
    rs_error e;
    cr_assert_eq(rs_scene_parse(&s, text, strlen(text), "e.scene", &e), RS_ERR_PARSE, "%s", text);
    cr_expect(e.line == line && e.col == col, "%s: at %d:%d, not %d:%d", e.msg, e.line, e.col, line, col);
    cr_expect_str_eq(e.msg, msg);
}

#define CAM "observer 0 0 5\ntarget 0 0 0\nangle 60\nscreen 8 6\n"

Test(effects, bad_effects_are_errors_with_suggestions)
{
    expect_error(CAM "effects phong shadws\n", 5, 15, "effects: unknown effect 'shadws' (did you mean 'shadows'?)");
    expect_error(CAM "effects glow\n", 5, 9,
                 "effects: unknown effect 'glow' (the effects are flat, lambert, phong, shadows, "
                 "reflection, refraction, antialias)");
    expect_error(CAM "effects lambert reflection -1\n", 5, 28,
                 "effects: reflection DEPTH -1 is outside 0..16");
    expect_error(CAM "effects antialias 0\n", 5, 19, "effects: antialias N 0 is outside 1..16");
    expect_error(CAM "effects refraction\n", 5, 19,
                 "effects: expected DEPTH after 'refraction', found the end of the line");
    expect_error(CAM "effects lambert lambert\n", 5, 17, "effects: 'lambert' given twice");
    expect_error(CAM "effects flat lambert\n", 5, 14,
                 "effects: 'lambert' shades surfaces, 'flat' does not: give one of them");
    expect_error(CAM "effects shadows\n", 5, 9,
                 "effects: 'shadows' needs 'lambert' or 'phong' (a flat colour has no light to block)");
    expect_error(CAM "effects lambert\neffects phong\n", 6, 1,
                 "duplicate 'effects' statement (the first is on line 5)");
    expect_error(CAM "effects refraction 2\nsphere center 0 0 0 radius 1 ior 0\n", 6, 30,
                 "sphere: ior 0 must be above 0 and at most 100");
    expect_error(CAM "sphere center 0 0 0 radius 1 reflet 0.5\n", 5, 30,
                 "sphere: unknown attribute 'reflet' (did you mean 'reflect'?)");
    expect_error(CAM "ambient 2\n", 5, 1, "ambient 2 is outside 0..1");
    expect_error(CAM "effectz lambert\n", 5, 1, "unknown statement 'effectz' (did you mean 'effects'?)");
}

Test(effects, attributes_of_effects_that_are_off_are_warnings)
{
    load(CAM "light position 0 5 5\nsphere center 0 0 0 radius 1 reflect 0.5 specular 0.2\n"
             "ambient 0.3\n");
    cr_assert_eq(scene.nwarnings, 3);
    char buf[512];
    rs_scene_warning_format(&scene, 0, buf, sizeof buf);
    cr_expect_str_eq(buf, "fx.scene:7:1: warning: 'ambient' has no effect without 'effects lambert' "
                          "or 'effects phong'", "%s", buf);
    rs_scene_free(&scene);
    load(CAM "light position 0 5 5\nsphere center 0 0 0 radius 1 reflect 0.5 specular 0.2\n"
             "effects lambert\n");
    cr_assert_eq(scene.nwarnings, 2);
    rs_scene_warning_format(&scene, 0, buf, sizeof buf);
    cr_expect_str_eq(buf, "fx.scene:6:30: warning: sphere: 'reflect' has no effect without "
                          "'effects reflection DEPTH'");
    rs_scene_warning_format(&scene, 1, buf, sizeof buf);
    cr_expect_str_eq(buf, "fx.scene:6:42: warning: sphere: 'specular' has no effect without "
                          "'effects phong'");
    cr_expect_eq(scene.effects.ambient, (real)0.1);
    cr_expect(!rs_effects_flat(&scene.effects) && rs_effects_lit(&scene.effects));
}
