/*
 * test_effects_panels.c — the panels follow the effects' sub-steps: the code
 * panel lists the trace function that replaces putpixel's flat cor and marks
 * the line each sub-step runs; the equations panel shows a secondary ray's
 * own tests and the shading terms with their numbers.
 */
#include <criterion/criterion.h>
#include <math.h>
#include <string.h>

#include "core/stepper.h"
#include "draw/layout.h"
#include "draw/snap_of.h"

static rs_scene scene;
static rs_stepper st;

static void load(const char *text)
{
    rs_error e;
    cr_assert_eq(rs_scene_parse(&scene, text, strlen(text), "p.scene", &e), RS_OK, "%s", e.msg);
    cr_assert_eq(rs_stepper_init(&st, &scene, rs_reading_fixed(), RS_FORMULA_STABLE, &e), RS_OK);
}

static void unload(void)
{
    rs_stepper_free(&st);
    rs_scene_free(&scene);
}

TestSuite(effects_panels, .fini = unload);

/* A floor under one light, seen from above; a mirror sphere on it. */
#define SCENE "observer 0 4 4\ntarget 0 0.5 0\nangle 50\nscreen 9 7\nambient 0.25\n" \
              "light position 0 6 0\nplane point 0 0 0 normal 0 1 0 color 0.5 0.5 0.5\n"  \
              "sphere center 0 0.5 0 radius 0.5 color 1 1 1 reflect 0.5\n"

static int has_line(const rs_code *c, const char *text)
{
    for (int i = 0; i < c->n; i++)
        if (strcmp(c->line[i], text) == 0)
            return 1;
    return 0;
}

Test(effects_panels, listing_follows_the_effects)
{
    load(SCENE "effects lambert shadows reflection 2\n");
    rs_code c;
    rs_code_listing(st.cam.reading, RS_LANG_EN, &c);
    const int flat_lines = c.n;
    cr_expect(has_line(&c, "    if (intersec(V)) putpixel(x,y,cor);"));
    rs_code_listing_effects(scene.effects.on, scene.effects.antialias, &c);
    cr_expect(!has_line(&c, "    if (intersec(V)) putpixel(x,y,cor);"), "putpixel(x,y,cor) is replaced");
    cr_expect(has_line(&c, "    cor = trace(Po, V, 0);") && has_line(&c, "    putpixel(x,y,cor);"));
    cr_expect(has_line(&c, "    if (N·L > 0 && !blocked(X, L))"), "shadows: the blocked() test");
    cr_expect(has_line(&c, "      c += diffuse·(N·L)·cor·light;"), "lambert's term");
    cr_expect(has_line(&c, "    c += reflect·trace(X, V − 2(V·N)N, d+1);"));
    cr_expect(!has_line(&c, "    c += transmit·trace(X, T(Snell), d+1);"), "no refraction asked for");
    cr_expect_eq(c.n, flat_lines + 1 + 9);

    /* each effect sub-step marks its line */
    const struct { rs_phase phase; const char *line; } want[] = {
        {RS_PHASE_LIGHT, "  for (j = 0; j < lights; j++)"},
        {RS_PHASE_REFLECT, "  if (reflect > 0 && d < DEPTH)"},
        {RS_PHASE_SHADE, "  return c;"},
        {RS_PHASE_WRITE, "    putpixel(x,y,cor);"},
    };
    rs_stepper_seek(&st, rs_stepper_pixel_begin(&st, 4, 3));
    int seen[4] = {0};
    while (st.pos < rs_stepper_pixel_end(&st, 4, 3)) {
        for (int i = 0; i < 4; i++)
            if (st.phase == want[i].phase) {
                const rs_code_mark m = rs_code_current(snap_of(&st), &c);
                cr_assert(m.line >= 0);
                cr_expect_str_eq(c.line[m.line], want[i].line);
                seen[i] = 1;
            }
        rs_stepper_step(&st);
    }
    for (int i = 0; i < 4; i++)
        cr_expect(seen[i], "the centre pixel (on the mirror sphere) goes through phase %d",
                  (int)want[i].phase);
}

/* In Portuguese the trace function reads in Portuguese, as the loop's
 * comments do. */
Test(effects_panels, portuguese_listing_of_the_trace_function)
{
    load(SCENE "effects phong shadows reflection 2\n");
    rs_code c;
    rs_code_listing(st.cam.reading, RS_LANG_PT, &c);
    rs_code_listing_effects(scene.effects.on, scene.effects.antialias, &c);
    cr_expect(has_line(&c, "    cor = tracar(Po, V, 0);"));
    cr_expect(has_line(&c, "  X = interseção mais próxima de P + s·V;"));
    cr_expect(has_line(&c, "  c = ambiente·cor;"));
    cr_expect(has_line(&c, "    if (N·L > 0 && !bloqueado(X, L))"));
    cr_expect(has_line(&c, "      c += difusa·(N·L)·cor·luz"));
    cr_expect(has_line(&c, "         + especular·(N·H)^n·luz;"));
    for (int i = 0; i < c.n; i++)
        cr_expect(!strstr(c.line[i], "nearest") && !strstr(c.line[i], "light") && !strstr(c.line[i], "trace("),
                  "English in the Portuguese listing: %s", c.line[i]);
}

Test(effects_panels, flat_listing_is_unchanged)
{
    load(SCENE);
    rs_code a, b;
    rs_code_listing(st.cam.reading, RS_LANG_EN, &a);
    b = a;
    rs_code_listing_effects(scene.effects.on, scene.effects.antialias, &b);
    cr_expect_eq(memcmp(&a, &b, sizeof a), 0);
}

static int find(const rs_eq_text *t, const char *part)
{
    for (int i = 0; i < t->n; i++)
        if (strstr(t->lines[i].markup, part))
            return i;
    return -1;
}

/* The centre pixel's ray goes from Po = (0, 4, 4) through the sphere's
 * centre C = (0, 0.5, 0): it hits at X = C + 0.5·(0, 3.5, 4)/5.3151 =
 * (0, 0.8293, 0.3763), N = (0, 0.6585, 0.7526); towards the light at
 * (0, 6, 0), L = (0, 5.1707, −0.3763)/5.1844, so N·L = 0.6022. */
Test(effects_panels, equations_show_shading_terms_and_secondary_rays)
{
    load(SCENE "effects lambert shadows reflection 2\n");
    rs_stepper_seek(&st, rs_stepper_pixel_begin(&st, 4, 3));
    rs_eq_text eq;
    int saw_shadow = 0, saw_sum = 0, saw_mirror = 0;
    while (st.pos < rs_stepper_pixel_end(&st, 4, 3)) {
        rs_stepper_step(&st);
        rs_equations_build(snap_of(&st), RS_LANG_EN, 4, &eq);
        const rs_ray_frame *f = rs_stepper_ray(&st);
        if (f && f->kind == RS_RAY_SHADOW) {
            cr_expect(find(&eq, "Shadow ray towards light 0") >= 0);
            saw_shadow = 1;
        }
        if (st.phase == RS_PHASE_WRITE) {
            const int l = find(&eq, "light 0: N·L = ");
            cr_assert(l >= 0, "the light's N·L is shown");
            saw_sum = find(&eq, "colour = ambient + lights + reflect·R = ") >= 0;
            saw_mirror = find(&eq, "V⃗·N⃗ = ") >= 0;
        }
    }
    cr_expect(saw_shadow && saw_sum && saw_mirror);
    /* the shown N·L is the one shading used, to 4 digits */
    cr_expect_geq(st.rays[0].best, 0);
    rs_light_geom g;
    cr_assert(rs_light_at(&g, &st.rays[0].sf, &scene.lights[0]));
    int found = 0;
    for (int i = 0; i < eq.nvalues; i++)
        if (eq.values[i].name && strcmp(eq.values[i].name, "N·L") == 0) {
            cr_expect_eq(eq.values[i].v, (double)g.NL);
            found = 1;
        }
    cr_expect(found, "%d values", eq.nvalues);
    cr_expect(fabs((double)g.NL - 0.6022) < 1e-4, "N·L = %.6f, by hand 0.6022", (double)g.NL);
}
