/*
 * test_code.c — tests/draw: the code panel's listings and current line
 * (code_listing.c).
 *
 * The lecture scene has 4 objects, so a pixel takes 4 + 3 = 7 sub-steps:
 * build V, test objects 0..3, choose, write. Position p·7 + k is sub-step k
 * of pixel p; pixel 16 is (0, 1), the first of the second row.
 */
#include <string.h>

#include <criterion/criterion.h>

#include "draw/fixture.h"
#include "draw/layout.h"
#include "draw/snap_of.h"

static fixture f;

/* The camera's construction comes first, one step a line, VV to VV0: the
 * loops' lines follow it. */
enum { CAM = 8 };

static void teardown(void) { fixture_free(&f); }

/* Loads with reading r and moves to position pos. */
static void at(rs_reading r, long long pos)
{
    cr_assert(fixture_load(&f, r));
    cr_assert_eq(rs_stepper_pixel_steps(&f.st, 0, 0), 7);
    rs_stepper_seek(&f.st, pos);
}

TestSuite(code, .fini = teardown);

Test(code, as_written_is_the_printed_text)
{
    rs_code c;
    rs_code_listing(rs_reading_as_written(), RS_LANG_EN, &c);
    cr_expect(c.verbatim);
    cr_assert_eq(c.n, CAM + 18, "the camera, 17 lines and the extra brace");
    cr_expect_str_eq(c.line[CAM], "V = VV0;");
    cr_expect_str_eq(c.line[CAM + 5], "    if (intersec(V)) putpixel(x,y,cor);");
    cr_expect_str_eq(c.line[CAM + 6], "    V.x = V.x + DXTF.x; /* move V one */");
    cr_expect_str_eq(c.line[CAM + 10], "  V.x = VV0.x ; /* bring V back */");
    cr_expect_str_eq(c.line[CAM + 16], "}");
    cr_expect_str_eq(c.line[CAM + 17], "}");
    rs_code_listing(rs_reading_as_written(), RS_LANG_PT, &c);
    cr_expect_str_eq(c.line[CAM + 10], "  V.x = VV0.x ; /* volta V para */", "Portuguese: the notes' own comments");
    cr_expect_str_eq(c.line[CAM + 15], "  V.z = V.z + DYTF.z; /* baixo */");
}

Test(code, fixed_is_direct)
{
    rs_code c;
    rs_code_listing(rs_reading_fixed(), RS_LANG_EN, &c);
    cr_expect(!c.verbatim);
    cr_assert_eq(c.n, CAM + 8);
    cr_expect_str_eq(c.line[CAM + 4], "    V = VV0 + (x+½)·DXTF + (y+½)·DYTF;");
    for (int i = 0; i < c.n; i++)
        cr_expect_null(strstr(c.line[i], "VV0.x"), "no row reset in the direct loop");
}

Test(code, row_reset_fixed_restarts_the_row)
{
    rs_code c;
    rs_reading r = {RS_SLIP_ALL & ~RS_SLIP_ROW_RESET, RS_STEPPING_INCREMENTAL};
    rs_code_listing(r, RS_LANG_EN, &c);
    int saves = 0, restarts = 0;
    for (int i = 0; i < c.n; i++) {
        saves += strncmp(c.line[i], "  R = V;", 8) == 0;
        restarts += strncmp(c.line[i], "  V = R + DYTF;", 15) == 0;
        cr_expect_null(strstr(c.line[i], "V.x = VV0.x"));
    }
    cr_expect_eq(saves, 1);
    cr_expect_eq(restarts, 1);
}

Test(code, pixel_centres_start_from_S)
{
    rs_code c;
    rs_reading r = {RS_SLIP_ROW_RESET, RS_STEPPING_INCREMENTAL};
    rs_code_listing(r, RS_LANG_EN, &c);
    cr_expect_str_eq(c.line[CAM], "S = VV0 + ½·DXTF + ½·DYTF;");
    cr_expect_str_eq(c.line[CAM + 1], "V = S;");
    int found = 0;
    for (int i = 0; i < c.n; i++)
        found |= strncmp(c.line[i], "  V.x = S.x ;", 13) == 0;
    cr_expect(found, "the printed reset, to the first ray's x");
}

/* As written: building V is "V = VV0;" at (0,0), the DXTF lines within a
 * row, the row's end code at the start of the next; testing and choosing are
 * intersec(V); writing is putpixel. */
Test(code, as_written_lines_follow_the_phase)
{
    at(rs_reading_as_written(), 0);
    cr_expect_eq(rs_code_current_line(snap_of(&f.st), RS_LANG_EN), CAM);
    rs_stepper_seek(&f.st, 1);
    cr_expect_eq(f.st.phase, RS_PHASE_TEST);
    cr_expect_eq(rs_code_current_line(snap_of(&f.st), RS_LANG_EN), CAM + 5);
    rs_stepper_seek(&f.st, 5);
    cr_expect_eq(f.st.phase, RS_PHASE_CHOOSE);
    cr_expect_eq(rs_code_current_line(snap_of(&f.st), RS_LANG_EN), CAM + 5);
    rs_stepper_seek(&f.st, 7);
    cr_expect(f.st.phase == RS_PHASE_BUILD_V && f.st.x == 1);
    rs_code c;
    rs_code_listing(f.st.cam.reading, RS_LANG_EN, &c);
    rs_code_mark m = rs_code_current(snap_of(&f.st), &c);
    cr_expect(m.line == CAM + 6 && m.nlines == 3, "V.x, V.y, V.z = V + DXTF: got %d+%d", m.line, m.nlines);
    rs_stepper_seek(&f.st, 16 * 7);
    m = rs_code_current(snap_of(&f.st), &c);
    cr_expect(f.st.x == 0 && f.st.y == 1);
    cr_expect(m.line == CAM + 10 && m.nlines == 6, "V.x = VV0.x ; ... V.z + DYTF.z: got %d+%d", m.line, m.nlines);
}

Test(code, test_and_write_mark_their_part_of_the_line)
{
    at(rs_reading_fixed(), 2);
    rs_code c;
    rs_code_listing(f.st.cam.reading, RS_LANG_EN, &c);
    rs_code_mark m = rs_code_current(snap_of(&f.st), &c);
    cr_expect_eq(m.line, CAM + 5);
    cr_expect_eq(m.nlines, 1);
    cr_expect_eq(strncmp(c.line[CAM + 5] + m.col0, "if (intersec(V))", (size_t)(m.col1 - m.col0)), 0);
    cr_expect_eq(m.col1 - m.col0, (int)strlen("if (intersec(V))"));
    rs_stepper_seek(&f.st, 6);
    cr_expect_eq(f.st.phase, RS_PHASE_WRITE);
    m = rs_code_current(snap_of(&f.st), &c);
    cr_expect_eq(m.line, CAM + 5);
    cr_expect_eq(strncmp(c.line[CAM + 5] + m.col0, "putpixel(x,y,cor);", (size_t)(m.col1 - m.col0)), 0);
    rs_stepper_seek(&f.st, 7 * 40);
    cr_expect_eq(rs_code_current_line(snap_of(&f.st), RS_LANG_EN), CAM + 4, "the direct formula builds V");
    rs_stepper_seek(&f.st, f.st.total);
    cr_expect_eq(rs_code_current_line(snap_of(&f.st), RS_LANG_EN), -1, "nothing runs after the frame");
}

/* The highlighted line is drawn: the current-line colour fills a band at the
 * height of line 5 and not at line 1. */
Test(code, highlight_is_drawn_on_the_line)
{
    at(rs_reading_fixed(), 2);
    cairo_surface_t *sf = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 500, 700);
    cairo_t *cr = cairo_create(sf);
    rs_draw_code(cr, (rs_rect){0, 0, 500, 700}, &f.view);
    cairo_destroy(cr);
    const uint32_t hl = rs_theme_get(RS_THEME_DARK)->hl_bg;
    long rows_lit = 0;
    int first = -1;
    for (int y = 0; y < 700; y++)
        if (surface_rgb(sf, 2, y) == hl || surface_rgb(sf, 30, y) == hl) {
            rows_lit++;
            if (first < 0)
                first = y;
        }
    cr_expect_gt(rows_lit, 10, "a band as tall as a line");
    cr_expect_lt(rows_lit, 60, "one line, not the listing");
    cr_expect_gt(first, 100, "below the title and the first lines");
    cairo_surface_destroy(sf);
}

/* The panel shows C's state at the lit statement, the one that just ran:
 * after pixel (9, 6) is written, x = 9 and y = 6 as in the status bar and
 * putpixel is lit; at position 0, no value yet and the camera's last line lit; at the
 * frame's end x = TX and y = TY, as C leaves the loops, and the closing
 * brace is lit. */
Test(code, loop_state_is_the_pixel_shown)
{
    at(rs_reading_fixed(), 0);
    rs_code c;
    rs_code_listing(f.st.cam.reading, RS_LANG_EN, &c);
    rs_code_vars s = rs_code_state(snap_of(&f.st));
    cr_expect_eq(s.set, 0, "at step 0 V has no value yet");
    cr_expect_eq(rs_code_done(snap_of(&f.st), &c).line, CAM - 1, "the camera's last line, VV0, just ran");
    rs_stepper_seek(&f.st, rs_stepper_pixel_end(&f.st, 9, 6));
    s = rs_code_state(snap_of(&f.st));
    rs_progress p = rs_progress_of(snap_of(&f.st));
    cr_expect(s.set && s.x == 9 && s.y == 6 && p.x == 9 && p.y == 6, "x = %d, y = %d", s.x, s.y);
    const vec3 V96 = rs_camera_ray(&f.st.cam, 9, 6);
    cr_expect(s.V.x == V96.x && s.V.y == V96.y && s.V.z == V96.z, "V of (9, 6)");
    rs_code_mark m = rs_code_done(snap_of(&f.st), &c);
    cr_expect_eq(strncmp(c.line[m.line] + m.col0, "putpixel", 8), 0);
    rs_stepper_seek(&f.st, rs_stepper_pixel_end(&f.st, 9, 6) + 1); /* V of (10, 6) built */
    s = rs_code_state(snap_of(&f.st));
    cr_expect(s.x == 10 && s.y == 6);
    cr_expect_eq(rs_code_done(snap_of(&f.st), &c).line, CAM + 4, "the direct formula just ran");
    rs_stepper_seek(&f.st, f.st.total);
    s = rs_code_state(snap_of(&f.st));
    cr_expect(s.x == 16 && s.y == 12, "x = %d, y = %d", s.x, s.y);
    cr_expect_eq(rs_code_done(snap_of(&f.st), &c).line, c.n - 1);
}

/* The camera's construction, one step a line before the loops: the line of
 * the step just taken is the one that ran (DXTF and DYTF share a line, each
 * its half; the screen's size is two), the next step's is the one to run. */
static const rs_snap *at_camera(int step)
{
    snap_of(&f.st);
    snap_of_one.camera = step;
    return &snap_of_one;
}

Test(code, the_camera_lights_its_lines_as_it_is_built)
{
    at(rs_reading_fixed(), 0);
    rs_code c;
    rs_code_listing(f.st.cam.reading, RS_LANG_EN, &c);
    cr_expect_str_eq(c.line[0], "VV = Pa − Po;");
    cr_expect_str_eq(c.line[2], "DYTV = VV×DXTV / |VV×DXTV|;");
    cr_expect_str_eq(c.line[3], "W = 2·|VV|·tan(α/2);  H = W·Ty/Tx;");
    cr_expect_str_eq(c.line[CAM - 1], "VV0 = VV1 − Ty/2·DYTF;");
    cr_expect_eq(rs_code_done(at_camera(RS_CAM_DATA), &c).line, -1, "nothing built yet");
    cr_expect_eq(rs_code_current(at_camera(RS_CAM_DATA), &c).line, 0, "VV is next");
    static const int line[RS_CAM_STEPS + 1] = {-1, 0, 1, 2, 3, 5, 5, 6, 7};
    for (int k = RS_CAM_VV; k <= RS_CAM_VV0; k++)
        cr_expect_eq(rs_code_done(at_camera(k), &c).line, line[k], "step %d", k);
    rs_code_mark m = rs_code_done(at_camera(RS_CAM_RX), &c);
    cr_expect_eq(m.nlines, 2, "W and H, then RX and RY");
    m = rs_code_done(at_camera(RS_CAM_DYTF), &c);
    cr_expect_eq(strncmp(c.line[5] + m.col0, "DYTF = DYTV·RY;", (size_t)(m.col1 - m.col0)), 0);
    m = rs_code_current(at_camera(RS_CAM_DYTF), &c);
    cr_expect_eq(m.line, 6, "VV1 next");
    cr_expect_eq(rs_code_current(at_camera(RS_CAM_VV0), &c).line, CAM + 4, "then the loop's V");
}

Test(code, the_camera_lines_follow_the_reading)
{
    rs_code c;
    rs_code_listing(rs_reading_as_written(), RS_LANG_EN, &c);
    cr_expect_str_eq(c.line[2], "DYTV = DXTV×VV / |DXTV×VV|;", "as printed: points up");
    cr_expect_str_eq(c.line[3], "W = 2·|VV|·tan(α/2);  H = W;", "as printed: width (= height)");
}
