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

/* 1 if a line, its no-break spaces read as spaces, contains s: a tuple's
 * separators are no-break spaces, so that it wraps whole. */
static int has_sp(const char *s)
{
    for (int i = 0; i < eq.n; i++) {
        char plain[sizeof eq.lines[i].markup];
        size_t n = 0;
        for (const char *p = eq.lines[i].markup; *p && n + 1 < sizeof plain; p++)
            if (p[0] == '\xC2' && p[1] == '\xA0') {
                plain[n++] = ' ';
                p++;
            } else {
                plain[n++] = *p;
            }
        plain[n] = '\0';
        if (strstr(plain, s))
            return 1;
    }
    return 0;
}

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
    cr_expect(has("= 150.3"), "a = V·V");
    cr_expect(has("= −240"), "b = 2·V·f");
    cr_expect(has("= 119"), "c = f·f − r²");
    cr_expect(has("= −13948.8"), "Δ with all its integer digits, as trace prints it (−13948.8), not −1.395×10⁴");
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

/* While the objects are tested, the figure's X? is said to be the nearest
 * hit so far; once the nearest is chosen it is X, and the note goes. At
 * pixel (14, 8) the ground, object 0, is hit first (s = 0.7608). */
Test(equations, x_query_is_the_nearest_hit_so_far)
{
    rs_stepper_seek(&f.st, rs_stepper_pixel_begin(&f.st, 14, 8) + 2); /* V built, object 0 tested */
    rs_equations_build(snap_of(&f.st), RS_LANG_EN, 4, &eq);
    cr_expect(has("X? in the figure: the nearest hit so far, object 0"));
    rs_stepper_seek(&f.st, rs_stepper_pixel_end(&f.st, 14, 8));
    rs_equations_build(snap_of(&f.st), RS_LANG_EN, 4, &eq);
    cr_expect(!has("X? in the figure"), "chosen: X");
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

/* The camera's notes name no key: they are drawn in a lesson, where F11 is
 * not the lesson window's, and on a slide's page, where no key works. */
Test(equations, the_camera_names_no_key)
{
    for (int step = RS_CAM_DATA; step <= RS_CAM_STEPS; step++)
        for (int pt = 0; pt < 2; pt++) {
            rs_equations_build(at_camera(step), pt ? RS_LANG_PT : RS_LANG_EN, 4, &eq);
            cr_expect(!has("F11") && !has("F10"), "step %d", step);
        }
}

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
    cr_expect(has_sp("VV = (0 − 4, 1 − 3, 0 − 10)"), "Pa − Po component by component");
    cr_expect(has_sp("VV = (−4, −2, −10)"));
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
    cr_expect(has_sp("VV × UP = (10, 0, −4)"));
    cr_expect(has("|VV × UP| = √(10² + 0² + (−4)²) = 10.77"));
    cr_expect(has_sp("DXTV = (10, 0, −4) / 10.77 = (0.9285, 0, −0.3714)"));
    cr_expect(has("VV =") && has("Next: DYTV = VV × DXTV / |VV × DXTV|."), "VV before it, DYTV next");
}

/* The fix's DYTV = VV × DXTV = (0.7428, −10.77, 1.857), |·| = √120 = 10.954. */
Test(equations, camera_dytv_says_which_factors_the_reading_takes)
{
    rs_equations_build(at_camera(RS_CAM_DYTV), RS_LANG_EN, 4, &eq);
    cr_expect(has_sp("VV × DXTV = (0.7428, −10.77, 1.857)"));
    cr_expect(has("= 10.95"));
    cr_expect(has_sp("DYTV = (0.7428, −10.77, 1.857) / 10.95 = (0.06781, −0.9832, 0.1695)"));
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
    cr_expect(has_sp("VV0 = VV1 − Ty/2·DYTF = (−9.872, −2, −7.651) − 6·(0.05361, −0.7773, 0.134) = "
                  "(−10.19, 2.664, −8.455)"));
    cr_expect(has("The camera is built. Next: the scan builds the first ray V."));
    rs_equations_build(at_camera(RS_CAM_VV0), RS_LANG_PT, 4, &eq);
    cr_expect(has_sp("(−9,872; −2; −7,651)"), "decimal comma, the real minus");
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

/* ---- the derivation of the coefficients ----------------------------------------- */

/*
 * tests/draw/derive.scene, its one pixel: P = Po = 0 and V = VV = (0, 0, 1)
 * (a 1 × 1 screen: VV0 + ½·DXTF + ½·DYTF = VV).
 * Sphere C = (0, 0, 5), r = 1: f = P − C = (0, 0, −5), a = V·V = 1,
 * b = 2·V·f = −10, c = f·f − r² = 25 − 1 = 24, Δ = b² − 4ac = 100 − 96 = 4;
 * stable: l = f − (b/2a)·V = (0, 0, −5) + 5·(0, 0, 1) = 0, so
 * Δ = 4a·(r² − |l|²) = 4·1·(1 − 0) = 4 as well.
 * Plane Q = (0, 0, 10), N = (0, 0, 1): a = N·V = 1; naive d = −N·Q = −10,
 * b = N·P + d = −10; stable b = N·(P − Q) = −10; s = 10.
 * Triangle A = (−1, −1, 3), B = (2, −1, 3), C = (−1, 2, 3), Möller–Trumbore:
 * E1 = B − A = (3, 0, 0), E2 = C − A = (0, 3, 0), T = P − A = (1, 1, −3),
 * p = V × E2 = (0·0 − 1·3, 1·0 − 0·0, 0·3 − 0·0) = (−3, 0, 0),
 * q = T × E1 = (1·0 − (−3)·0, (−3)·3 − 1·0, 1·0 − 1·3) = (0, −9, −3),
 * det = E1·p = −9, u = T·p/det = −3/−9 = 1/3, v = V·q/det = 1/3,
 * s = E2·q/det = −27/−9 = 3. Woop (V along z, no shear): with
 * a, b, c = A, B, C − P, e_A = c.x·b.y − c.y·b.x = 1 − 4 = −3,
 * e_B = a.x·c.y − a.y·c.x = −2 − 1 = −3, e_C = b.x·a.y − b.y·a.x = −3,
 * det = −9, u = e_B/det = 1/3.
 */
static fixture g;

static void load_derive(rs_formula fm)
{
    rs_error e;
    cr_assert_eq(rs_scene_load(&g.scene, "tests/draw/derive.scene", &e), RS_OK, "%s", e.msg);
    cr_assert_eq(rs_stepper_init(&g.st, &g.scene, rs_reading_fixed(), fm, &e), RS_OK, "%s", e.msg);
    rs_stepper_seek(&g.st, rs_stepper_pixel_end(&g.st, 0, 0));
    rs_equations_build(snap_of(&g.st), RS_LANG_EN, 4, &eq);
}

static void free_derive(void) { fixture_free(&g); }

TestSuite(derive, .fini = free_derive);

/* Line i's text as read: the markup's tags left out, its entities read, a
 * tuple's no-break spaces as spaces. */
static const char *text_of(int i)
{
    static char out[1024];
    size_t n = 0;
    for (const char *p = eq.lines[i].markup; *p && n + 1 < sizeof out; p++) {
        if (*p == '<') {
            p = strchr(p, '>');
            if (!p)
                break;
        } else if (p[0] == '\xC2' && p[1] == '\xA0') {
            out[n++] = ' ';
            p++;
        } else if (*p == '&') {
            const char *semi = strchr(p, ';');
            out[n++] = !strncmp(p, "&lt;", 4) ? '<' : !strncmp(p, "&gt;", 4) ? '>' : '&';
            p = semi ? semi : p;
        } else {
            out[n++] = *p;
        }
    }
    out[n] = '\0';
    return out;
}

/* The index of the line of object k whose text is exactly s, or −1. */
static int line_is(int k, const char *s)
{
    for (int i = 0; i < eq.n; i++)
        if (eq.lines[i].object == k && strcmp(text_of(i), s) == 0)
            return i;
    return -1;
}

#define A_ "\xE2\x83\x97" /* the vector arrow */

static void expect_line(int k, const char *s)
{
    if (line_is(k, s) >= 0)
        return;
    cr_log_info("object %d's lines:", k);
    for (int i = 0; i < eq.n; i++)
        if (eq.lines[i].object == k)
            cr_log_info("  %s", text_of(i));
    cr_expect_fail("no line reads: %s", s);
}

Test(derive, sphere_shows_each_coefficient_formed)
{
    load_derive(RS_FORMULA_NAIVE);
    expect_line(0, "f" A_ " = P" A_ " − C" A_ " = (0, 0, 0) − (0, 0, 5) = (0, 0, −5)");
    expect_line(0, "f: the vector from the centre C to the ray's origin P");
    expect_line(0, "a = V" A_ "·V" A_ " = (0, 0, 1)·(0, 0, 1) = 1");
    expect_line(0, "b = 2·V" A_ "·f" A_ " = 2·(0, 0, 1)·(0, 0, −5) = −10");
    expect_line(0, "c = f" A_ "·f" A_ " − r² = (0, 0, −5)·(0, 0, −5) − 1² = 24");
    expect_line(0, "Δ = b² − 4ac = (−10)² − 4·1·24 = 4");
    expect_line(0, "1·s² − 10·s + 24 = 0");
    /* a tuple never breaks: its separators' spaces are no-break spaces */
    cr_expect(has("(0,\xC2\xA0" "0,\xC2\xA0" "−5)"));
    /* the numbers derived are not listed again among the terms */
    cr_expect_eq(line_is(0, "a = 1"), -1);
}

Test(derive, stable_sphere_shows_the_textbook_form_beside_its_own)
{
    load_derive(RS_FORMULA_STABLE);
    expect_line(0, "b = 2·V" A_ "·f" A_ " = 2·(0, 0, 1)·(0, 0, −5) = −10");
    expect_line(0, "l" A_ " = f" A_ " − (b/2a)·V" A_ " = (0, 0, 0)");
    expect_line(0, "l: the part of f perpendicular to V, from C to the line");
    const int d = line_is(0, "Δ = b² − 4ac = 4a·(r² − |l" A_ "|²) = 4·1·(1² − |(0, 0, 0)|²) = 4");
    cr_assert_geq(d, 0, "the textbook Δ beside the stable one");
    cr_expect_eq(eq.lines[d + 1].kind, RS_EQ_NOTE, "and why it is rearranged, under it");
    cr_expect(strstr(text_of(d + 1), "rearranged"));
}

Test(derive, plane_and_triangle_naive)
{
    load_derive(RS_FORMULA_NAIVE);
    expect_line(1, "d = −N" A_ "·Q" A_ " = −(0, 0, 1)·(0, 0, 10) = −10");
    expect_line(1, "a = N" A_ "·V" A_ " = (0, 0, 1)·(0, 0, 1) = 1");
    expect_line(1, "b = N" A_ "·P" A_ " + d = (0, 0, 1)·(0, 0, 0) − 10 = −10");
    expect_line(1, "s = −b/a = −(−10)/1");
    expect_line(2, "E" A_ "1 = B" A_ " − A" A_ " = (2, −1, 3) − (−1, −1, 3) = (3, 0, 0)");
    expect_line(2, "p" A_ " = V" A_ " × E" A_ "2 = (0, 0, 1) × (0, 3, 0) = (−3, 0, 0)");
    expect_line(2, "q" A_ " = T" A_ " × E" A_ "1 = (1, 1, −3) × (3, 0, 0) = (0, −9, −3)");
    expect_line(2, "det = E" A_ "1·p" A_ " = (3, 0, 0)·(−3, 0, 0) = −9");
    expect_line(2, "u = T" A_ "·p" A_ "/det = (1, 1, −3)·(−3, 0, 0)/(−9) = 0.3333");
    expect_line(2, "s = E" A_ "2·q" A_ "/det = (0, 3, 0)·(0, −9, −3)/(−9) = 3");
}

Test(derive, plane_and_triangle_stable)
{
    load_derive(RS_FORMULA_STABLE);
    expect_line(1, "b = N" A_ "·P" A_ " + d = N" A_ "·(P" A_ " − Q" A_ ") = (0, 0, 1)·((0, 0, 0) − (0, 0, 10)) = −10");
    expect_line(2, "det = eA + eB + eC = −3 − 3 − 3 = −9"); /* e_A: e, A below */
    expect_line(2, "u = T" A_ "·(V" A_ " × E2)/det = eB/det = −3/(−9) = 0.3333");
}

Test(derive, portuguese_numbers_and_notes)
{
    load_derive(RS_FORMULA_STABLE);
    rs_equations_build(snap_of(&g.st), RS_LANG_PT, 4, &eq);
    expect_line(0, "b = 2·V" A_ "·f" A_ " = 2·(0; 0; 1)·(0; 0; −5) = −10");
    expect_line(0, "f: o vetor do centro C à origem P do raio");
}
