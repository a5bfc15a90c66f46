/*
 * test_equations.c — tests/draw: the equations panel's text
 * (panel_equations.c).
 *
 * Hand-worked, lecture scene 16 × 12, fixed reading: VV = (−4, −2, −10),
 * W = 2·√120·tan 30° = 12.649, RX = RY = W/16 = 0.79057,
 * DXTF = RX·(10, 0, −4)/√116 = (0.73403, 0, −0.29361),
 * DYTF = RY·(8, −116, 20)/√13920 = (0.053606, −0.77728, 0.13401),
 * VV0 = VV − 8·DXTF − 6·DYTF = (−10.194, 2.6637, −8.4552).
 * Pixel (14, 8): V = VV0 + 14.5·DXTF + 8.5·DYTF = (0.90522, −3.9432, −11.573).
 * The ground y = 0: 3 + s·(−3.9432) = 0, s = 0.76080, hit point
 * (4 + s·0.90522, 0, 10 − s·11.573) = (4.6887, 0, 1.1949).
 * The sphere at (0, 1, 0), r = 1: f = Po − C = (4, 2, 10), a = V·V = 150.31,
 * b = 2·V·f = −240.0, c = f·f − 1 = 119, Δ = b² − 4ac = −1.395×10⁴ < 0.
 */
#include <string.h>

#include <criterion/criterion.h>

#include "draw/fixture.h"
#include "draw/layout.h"
#include "draw/snap_of.h"
#include "draw/text.h"

static fixture f;
static rs_eq_text eq;

static void setup(void) { cr_assert(fixture_load(&f, rs_reading_fixed())); }
static void teardown(void) { fixture_free(&f); }

TestSuite(equations, .init = setup, .fini = teardown);

/* Index of the first line whose markup contains s, or −1. */
static int find(const char *s)
{
    for (int i = 0; i < eq.n; i++)
        if (strstr(eq.lines[i].markup, s))
            return i;
    return -1;
}

static int has(const char *s) { return find(s) >= 0; }

Test(equations, pixel_14_8_hits_the_ground)
{
    rs_stepper_seek(&f.st, rs_stepper_pixel_end(&f.st, 14, 8));
    rs_equations_build(snap_of(&f.st), RS_LANG_EN, 4, &eq);
    cr_expect(has("Pixel (x, y) = (14, 8)"));
    cr_expect(has("0.9052") && has("−3.943") && has("−11.57"), "V, with proper minus signs");
    cr_expect(has("Y" RS_SUB "v" RS_SUB_END " =\t3\t+ s·(−3.943)"), "the parametric Y line, with numbers");
    cr_expect(has("−3.943·s + 3 = 0"), "the plane's substituted equation");
    cr_expect(has("0.7608"), "the root s");
    cr_expect(has("4.689") && has("1.195"), "the hit point");
    int w = find("is nearest");
    cr_assert_geq(w, 0);
    cr_expect_eq(eq.lines[w].kind, RS_EQ_WINNER);
    cr_expect_eq(eq.lines[w].object, 0);
    cr_expect(strstr(eq.lines[w].markup, "object 0 (plane)") && strstr(eq.lines[w].markup, "#8C8C8C"));
}

Test(equations, the_sphere_is_missed_and_says_why)
{
    rs_stepper_seek(&f.st, rs_stepper_pixel_end(&f.st, 14, 8));
    rs_equations_build(snap_of(&f.st), RS_LANG_EN, 4, &eq);
    cr_expect(has("150.3"), "a = V·V");
    cr_expect(has("b</i> = −240"), "b = 2·V·f");
    cr_expect(has("c</i> = 119"), "c = f·f − r²");
    cr_expect(has("−13948.8"), "Δ with all its integer digits, as trace prints it (−13948.8), not −1.395×10⁴");
    cr_expect(has("150.3·s² − 240·s + 119 = 0"), "+ −240 is written − 240");
    cr_expect(has("|P" "\xE2\x83\x97" " + s·V" "\xE2\x83\x97"), "vectors carry an arrow");
    int why = find("Δ &lt; 0");
    cr_assert_geq(why, 0);
    cr_expect_eq(eq.lines[why].object, 1);
    cr_expect(eq.lines[why].missed);
}

Test(equations, values_keep_full_precision_and_place)
{
    rs_stepper_seek(&f.st, rs_stepper_pixel_end(&f.st, 14, 8));
    rs_equations_build(snap_of(&f.st), RS_LANG_EN, 4, &eq);
    const rs_eq_value *s = NULL;
    for (int i = 0; i < eq.nvalues && !s; i++)
        if (eq.values[i].name && !strcmp(eq.values[i].name, "s") && eq.lines[eq.values[i].line].kind == RS_EQ_WINNER)
            s = &eq.values[i];
    cr_assert_not_null(s);
    cr_expect_float_eq(s->v, 3 / 3.943205, 1e-5, "s = 3 / 3.9432");
    cr_expect_eq(s->v, (double)f.st.trace[0].s, "the exact value, not the rounded one");
    cr_expect_eq(s->end - s->start, (int)strlen("0.7608"), "the range covers the shown digits");
}

Test(equations, half_way_through_a_pixel)
{
    rs_stepper_seek(&f.st, (8 * 16 + 14) * 7 + 2); /* built V, tested object 0 */
    rs_equations_build(snap_of(&f.st), RS_LANG_EN, 4, &eq);
    cr_expect(has("0.7608"));
    cr_expect(has("objects 1 to 3: not tested yet"));
    cr_expect(!has("is nearest"), "nothing chosen yet");
    cr_expect(!has("150.3"), "object 1's record is not shown before it is tested");
}

Test(equations, a_miss_says_so)
{
    rs_stepper_seek(&f.st, rs_stepper_pixel_end(&f.st, 0, 0));
    cr_assert_eq(f.st.winner, -1, "the top-left ray goes over everything");
    rs_equations_build(snap_of(&f.st), RS_LANG_EN, 4, &eq);
    int m = find("no object hit");
    cr_assert_geq(m, 0);
    cr_expect_eq(eq.lines[m].kind, RS_EQ_MISS);
    rs_equations_build(snap_of(&f.st), RS_LANG_PT, 4, &eq);
    cr_expect(has("nenhum objeto atingido"));
}

/* Before the first step a note, which names no key: it is on pages too. */
Test(equations, before_the_first_step)
{
    rs_equations_build(snap_of(&f.st), RS_LANG_EN, 4, &eq);
    cr_expect_eq(eq.n, 1);
    cr_expect(has("No ray yet: the first step builds V."));
    cr_expect(!has("F11"));
}

/* The pointer over a number shows it with 17 digits. */
Test(equations, tooltip_shows_all_digits)
{
    rs_stepper_seek(&f.st, rs_stepper_pixel_end(&f.st, 14, 8));
    cairo_surface_t *sf = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 600, 900);
    cairo_t *cr = cairo_create(sf);
    rs_rect r = {0, 0, 600, 900};
    rs_draw_equations(cr, r, &f.view);
    /* Hover somewhere over the top lines, where V's numbers are. */
    const uint32_t tip = rs_theme_get(RS_THEME_DARK)->tip_bg;
    long before = surface_count(sf, r, tip);
    int shown = 0;
    for (double x = 40; x < 300 && !shown; x += 6) {
        f.view.hover = 1;
        f.view.mouse_x = x;
        f.view.mouse_y = 72;
        rs_draw_equations(cr, r, &f.view);
        shown = surface_count(sf, r, tip) > before + 200;
    }
    cr_expect(shown, "a tooltip box appears over some number of the V line");
    cairo_destroy(cr);
    cairo_surface_destroy(sf);
}
