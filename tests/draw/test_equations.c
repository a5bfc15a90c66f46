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
    cr_expect(has("Y<sub>v</sub> =\t3\t+ s·(−3.943)"), "the parametric Y line, with numbers");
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

/* ---- the camera, built step by step before the scan (header's numbers) ---- */

/* The snapshot a debugger at position 0 shows once `step` of the camera's
 * steps are built (the door sets it; the stepper's own says all of them). */
static const rs_snap *at_camera(int step)
{
    rs_stepper_seek(&f.st, 0);
    snap_of(&f.st);
    snap_of_one.camera = step;
    return &snap_of_one;
}

#define NB "\xC2\xA0" /* the no-break space that keeps a component whole */

Test(equations, the_data_before_the_camera)
{
    rs_equations_build(at_camera(RS_CAM_DATA), RS_LANG_EN, 4, &eq);
    cr_expect(has("The camera: the lecture's data"));
    cr_expect(has("α = 60°") && has("Tx × Ty = 16 × 12"));
    cr_expect(has("Next: VV = Pa − Po."));
    cr_expect(!has("DXTV"), "nothing built yet");
}

Test(equations, camera_vv_is_pa_minus_po)
{
    rs_equations_build(at_camera(RS_CAM_VV), RS_LANG_EN, 4, &eq);
    cr_expect(has("The camera, step 1 of 8: VV"));
    cr_expect(has("VV = (0 − 4, 1 − 3, 0 − 10)"), "Pa − Po component by component");
    cr_expect(has("VV = (−4, −2, −10)"));
}

/* DXTV = VV × UP / |VV × UP|: (−2)·0 − (−10)·1 = 10, (−10)·0 − (−4)·0 = 0,
 * (−4)·1 − (−2)·0 = −4; |(10, 0, −4)| = √116 = 10.770. */
Test(equations, camera_dxtv_is_a_cross_product_worked_out)
{
    rs_equations_build(at_camera(RS_CAM_DXTV), RS_LANG_EN, 4, &eq);
    cr_expect(has("The camera, step 2 of 8: DXTV"));
    cr_expect(has("DXTV = VV × UP / |VV × UP|"));
    cr_expect(has("VV<sub>y</sub>·UP<sub>z</sub>" NB "−" NB "VV<sub>z</sub>·UP<sub>y</sub>"), "the formula");
    cr_expect(has("((−2)·0" NB "−" NB "(−10)·1, (−10)·0" NB "−" NB "(−4)·0, (−4)·1" NB "−" NB "(−2)·0)"),
              "the numbers, each component whole");
    cr_expect(has("VV × UP = (10, 0, −4)"));
    cr_expect(has("|VV × UP| = √(10² + 0² + (−4)²) = 10.77"));
    cr_expect(has("DXTV = (10, 0, −4) / 10.77 = (0.9285, 0, −0.3714)"));
    cr_expect(has("VV =") && has("Next: DYTV = VV × DXTV / |VV × DXTV|."), "VV before it, DYTV next");
}

/* The fix's DYTV = VV × DXTV = (0.7428, −10.77, 1.857), |·| = √120 = 10.954. */
Test(equations, camera_dytv_says_which_factors_the_reading_takes)
{
    rs_equations_build(at_camera(RS_CAM_DYTV), RS_LANG_EN, 4, &eq);
    cr_expect(has("VV × DXTV = (0.7428, −10.77, 1.857)"));
    cr_expect(has("= 10.95"));
    cr_expect(has("DYTV = (0.7428, −10.77, 1.857) / 10.95 = (0.06781, −0.9832, 0.1695)"));
    cr_expect(has("the fix swaps the factors"));
}

/* W = 2·√120·tan 30° = 12.649, H = W·12/16 = 9.4868, RX = RY = 0.79057. */
Test(equations, camera_rx_sizes_the_screen_from_alpha)
{
    rs_equations_build(at_camera(RS_CAM_RX), RS_LANG_EN, 4, &eq);
    cr_expect(has("W = 2·|VV|·tan(α/2) = 2·10.95·tan(30°) = 2·10.95·0.5774 = 12.65"));
    cr_expect(has("H = W·Ty/Tx = 12.65·12/16 = 9.487"));
    cr_expect(has("RX = W/Tx = 12.65/16 = 0.7906"));
    cr_expect(has("RY = H/Ty = 9.487/12 = 0.7906"));
}

/* VV1 = VV − 8·DXTF = (−9.872, −2, −7.651); VV0 = VV1 − 6·DYTF. */
Test(equations, camera_vv0_is_the_corner_and_the_scan_is_next)
{
    rs_equations_build(at_camera(RS_CAM_VV0), RS_LANG_EN, 4, &eq);
    cr_expect(has("VV0 = VV1 − Ty/2·DYTF = (−9.872, −2, −7.651) − 6·(0.05361, −0.7773, 0.134) = "
                  "(−10.19, 2.664, −8.455)"));
    cr_expect(has("The camera is built. Next: the scan builds the first ray V."));
    rs_equations_build(at_camera(RS_CAM_VV0), RS_LANG_PT, 4, &eq);
    cr_expect(has("(−9,872; −2; −7,651)"), "decimal comma, the real minus");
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
