/*
 * test_code.c — tests/draw: the code panel's listings and current line
 * (code_listing.c).
 *
 * The lecture scene has 4 objects, so a pixel takes 4 + 3 = 7 sub-steps:
 * build V, test objects 0..3, choose, write. Position p·7 + k is sub-step k
 * of pixel p; pixel 16 is (0, 1), the first of the second row.
 */
#include <jansson.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include <criterion/criterion.h>

#include "draw/fixture.h"
#include "draw/layout.h"
#include "draw/layout_report.h"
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

/* Rays through pixel centres start from S, half a pixel in; the row end
 * is the printed reset, then that half pixel added back to V.x, which
 * together set V.x = S.x as the stepper does (camera.c). */
Test(code, pixel_centres_start_from_S)
{
    rs_code c;
    rs_reading r = {RS_SLIP_ROW_RESET, RS_STEPPING_INCREMENTAL};
    rs_code_listing(r, RS_LANG_EN, &c);
    cr_expect_str_eq(c.line[CAM], "S = VV0 + ½·DXTF + ½·DYTF;");
    cr_expect_str_eq(c.line[CAM + 1], "V = S;");
    cr_assert_eq(c.n, CAM + 19, "the printed 16 lines (no extra brace), S's two and the half pixel");
    cr_expect_str_eq(c.line[CAM + 11], "  V.x = VV0.x ; /* bring V back */");
    cr_expect_str_eq(c.line[CAM + 12], "                /* to the start of */");
    cr_expect_str_eq(c.line[CAM + 14], "  V.x = V.x + ½·DXTF.x + ½·DYTF.x;");
    cr_expect_str_eq(c.line[CAM + 15], "  V.x = V.x + DYTF.x; /* move V one */");
}

/* Key 1 alone (the fixed reading's direct stepping with the row-reset
 * slip): the slip is a line of the printed loop, so the listing is that
 * loop, with one comment saying each V is computed directly; at the start
 * of row 1 the lit lines are the printed row end, "V.x = VV0.x ;" first,
 * and V is what those lines make of the row's last V. */
Test(code, row_reset_alone_shows_the_printed_reset)
{
    const rs_reading r = {RS_SLIP_ROW_RESET, RS_STEPPING_DIRECT};
    rs_code c;
    rs_code_listing(r, RS_LANG_EN, &c);
    cr_expect(!c.verbatim);
    cr_assert_eq(c.n, CAM + 20);
    cr_expect_str_eq(c.line[CAM + 2], "/* direct: each V is computed from VV0 */");
    cr_expect_str_eq(c.line[CAM + 12], "  V.x = VV0.x ; /* bring V back */");
    at(r, 16 * 7); /* the next sub-step builds V of (0, 1) */
    rs_code_mark m = rs_code_current(snap_of(&f.st), &c);
    cr_expect(m.line == CAM + 12 && m.nlines == 7, "V.x = VV0.x ; ... V.z + DYTF.z: got %d+%d", m.line,
              m.nlines);
    rs_stepper_seek(&f.st, 16 * 7 + 1);
    m = rs_code_done(snap_of(&f.st), &c);
    cr_expect_eq(m.line, CAM + 12, "lit once it has run");
    /* V after (15, 0) and its V = V + DXTF is S + 16·DXTF; the printed lines
     * set its x to VV0.x, add the half pixel, then add DYTF */
    const rs_camera *k = &f.st.cam;
    const double Vx = (double)k->VV0.x + 0.5 * (double)k->DXTF.x + 0.5 * (double)k->DYTF.x + (double)k->DYTF.x;
    const double Vy = (double)k->S.y + 16 * (double)k->DXTF.y + (double)k->DYTF.y;
    const double Vz = (double)k->S.z + 16 * (double)k->DXTF.z + (double)k->DYTF.z;
    const rs_code_vars s = rs_code_state(snap_of(&f.st));
    cr_expect(fabs(s.V.x - Vx) < 1e-12 && fabs(s.V.y - Vy) < 1e-12 && fabs(s.V.z - Vz) < 1e-12,
              "V = (%g, %g, %g), the printed lines give (%g, %g, %g)", s.V.x, s.V.y, s.V.z, Vx, Vy, Vz);
    /* within the row, the DXTF lines */
    rs_stepper_seek(&f.st, 17 * 7);
    m = rs_code_current(snap_of(&f.st), &c);
    cr_expect(m.line == CAM + 8 && m.nlines == 3, "V.x, V.y, V.z + DXTF: got %d+%d", m.line, m.nlines);
}

/* Only the printed text is shown as printed: the four slips with
 * incremental stepping (direct or compensated sums are not the notes'). */
Test(code, verbatim_is_all_slips_and_incremental_stepping)
{
    rs_code c;
    rs_code_listing((rs_reading){RS_SLIP_ALL, RS_STEPPING_DIRECT}, RS_LANG_EN, &c);
    cr_expect(!c.verbatim);
    cr_expect_str_eq(c.line[c.n - 2], "  V.z = V.z + DYTF.z; /* down */", "no extra brace");
    rs_code_listing((rs_reading){RS_SLIP_ALL, RS_STEPPING_KAHAN}, RS_LANG_EN, &c);
    cr_expect(!c.verbatim);
    rs_code_listing((rs_reading){RS_SLIP_ALL, RS_STEPPING_INCREMENTAL}, RS_LANG_EN, &c);
    cr_expect(c.verbatim);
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
    rs_stepper_seek(&f.st, 7 * 40);
    cr_expect_eq(rs_code_current_line(snap_of(&f.st), RS_LANG_EN), CAM + 4, "the direct formula builds V");
    rs_stepper_seek(&f.st, f.st.total);
    cr_expect_eq(rs_code_current_line(snap_of(&f.st), RS_LANG_EN), -1, "nothing runs after the frame");
}

/* The branch the lecture takes at putpixel. Pixel (0, 0) is a miss: its
 * ray leaves Po at height 3 going up (V.y = 2.275 > 0), the plane y = 0 is
 * behind it and every sphere lies below y = 2 (the highest, centre 1 and
 * radius 1). Pixel (8, 6) is a hit: its ray runs half a pixel from VV, so
 * it passes within (|DXTF| + |DYTF|)/2 < 1 of Pa, the centre of the orange
 * sphere of radius 1. At a miss the lit part is the condition, and
 * putpixel is marked as not run; at a hit putpixel is. */
Test(code, write_lights_the_branch_taken)
{
    at(rs_reading_fixed(), 6); /* pixel (0, 0): built, 4 tests, chosen; WRITE next */
    cr_assert_eq(f.st.phase, RS_PHASE_WRITE);
    cr_assert_gt(f.st.V.y, 0);
    rs_code c;
    rs_code_listing(f.st.cam.reading, RS_LANG_EN, &c);
    const char *line = c.line[CAM + 5];
    for (int done = 0; done < 2; done++) {
        const rs_code_mark m = done ? rs_code_done(snap_of(&f.st), &c) : rs_code_current(snap_of(&f.st), &c);
        cr_expect_eq(m.line, CAM + 5);
        cr_expect_eq(m.col1 - m.col0, (int)strlen("if (intersec(V))"));
        cr_expect_eq(strncmp(line + m.col0, "if (intersec(V))", 16), 0, "miss: the condition, false");
        cr_expect_eq(m.skip1 - m.skip0, (int)strlen("putpixel(x,y,cor);"));
        cr_expect_eq(strncmp(line + m.skip0, "putpixel(x,y,cor);", 18), 0, "miss: putpixel skipped");
        rs_stepper_seek(&f.st, 7); /* (0, 0) written */
    }
    const long long hit = rs_stepper_pixel_end(&f.st, 8, 6);
    for (int done = 0; done < 2; done++) {
        rs_stepper_seek(&f.st, hit - 1 + done);
        const rs_code_mark m = done ? rs_code_done(snap_of(&f.st), &c) : rs_code_current(snap_of(&f.st), &c);
        cr_expect_eq(m.line, CAM + 5);
        cr_expect_eq(strncmp(line + m.col0, "putpixel(x,y,cor);", (size_t)(m.col1 - m.col0)), 0,
                     "hit: putpixel runs");
        cr_expect_eq(m.col1 - m.col0, (int)strlen("putpixel(x,y,cor);"));
        cr_expect_lt(m.skip1, 0, "hit: nothing skipped");
    }
    /* the printed loop: the same line, where the notes have it (line 6) */
    at(rs_reading_as_written(), 0);
    rs_code_listing(rs_reading_as_written(), RS_LANG_EN, &c);
    int miss = -1;
    for (int p = 0; p < 16 * 12 && miss < 0; p++) {
        rs_stepper_seek(&f.st, rs_stepper_pixel_end(&f.st, p % 16, p / 16));
        if (f.st.winner < 0)
            miss = p;
    }
    cr_assert_geq(miss, 0, "the sky shows somewhere as written too");
    const rs_code_mark m = rs_code_done(snap_of(&f.st), &c);
    cr_expect(m.line == CAM + 5 && strncmp(c.line[CAM + 5] + m.col0, "if (intersec(V))", 16) == 0 && m.skip1 > m.skip0);
}

/* WCAG's contrast ratio of two 0xRRGGBB colours. */
static double luminance(uint32_t rgb)
{
    double l = 0;
    const double w[3] = {0.2126, 0.7152, 0.0722};
    for (int i = 0; i < 3; i++) {
        const double c = ((rgb >> (16 - 8 * i)) & 0xff) / 255.0;
        l += w[i] * (c <= 0.03928 ? c / 12.92 : pow((c + 0.055) / 1.055, 2.4));
    }
    return l;
}
static double contrast(uint32_t a, uint32_t b)
{
    const double la = luminance(a), lb = luminance(b);
    return (fmax(la, lb) + 0.05) / (fmin(la, lb) + 0.05);
}

/* The code panel drawn at 500 × 700 on a new image surface *sf, with its
 * layout report (layout_report.h) read back as JSON. */
static json_t *drawn(cairo_surface_t **sf)
{
    *sf = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 500, 700);
    cairo_t *cr = cairo_create(*sf);
    rs_layout_report *rep = rs_layout_report_new(500, 700);
    rs_layout_report_attach(cr, rep);
    rs_draw_code(cr, (rs_rect){0, 0, 500, 700}, &f.view);
    char path[] = "/tmp/rs-code-XXXXXX";
    const int fd = mkstemp(path);
    cr_assert_geq(fd, 0);
    close(fd);
    rs_error e;
    cr_assert_eq(rs_layout_report_write(rep, path, 1, &e), RS_OK);
    json_t *r = json_load_file(path, 0, NULL);
    unlink(path);
    cr_assert_not_null(r);
    rs_layout_report_free(rep);
    cairo_destroy(cr);
    return r;
}

/* The printed row end, lines 11 to 16 of the as-written listing, lit at
 * the start of row 1 keeps its line numbers, each drawn in the band and
 * legible on it (some of its ink at WCAG's 4.5:1 against the band), in
 * both themes. */
Test(code, lit_lines_keep_their_numbers)
{
    at(rs_reading_as_written(), 16 * 7 + 1); /* V of (0, 1) built by the row end */
    const rs_theme_id themes[2] = {RS_THEME_DARK, RS_THEME_LIGHT};
    for (int th = 0; th < 2; th++) {
        f.view.theme = themes[th];
        const uint32_t band = rs_theme_get(themes[th])->hl_bg;
        cairo_surface_t *sf;
        json_t *r = drawn(&sf);
        for (int line = 11; line <= 16; line++) {
            char want[12];
            snprintf(want, sizeof want, "%d", line);
            size_t i;
            json_t *t;
            int found = 0;
            json_array_foreach(json_object_get(r, "texts"), i, t) {
                if (strcmp(json_string_value(json_object_get(t, "text")), want) != 0)
                    continue;
                const json_t *b = json_object_get(t, "box");
                const double bx = json_number_value(json_array_get(b, 0)), by = json_number_value(json_array_get(b, 1));
                const double bw = json_number_value(json_array_get(b, 2)), bh = json_number_value(json_array_get(b, 3));
                cr_expect_eq(surface_rgb(sf, 480, (int)(by + bh / 2)), band, "line %d's number is on the band", line);
                long legible = 0;
                for (int y = (int)by; y < (int)(by + bh); y++)
                    for (int x = (int)bx; x < (int)(bx + bw); x++)
                        legible += contrast(surface_rgb(sf, x, y), band) >= 4.5;
                cr_expect_gt(legible, 10, "line %d's number legible on the band (theme %d)", line, th);
                found = 1;
            }
            cr_expect(found, "line %d keeps its number under the highlight (theme %d)", line, th);
        }
        json_decref(r);
        cairo_surface_destroy(sf);
    }
}

/* The watch lines say what the next sub-step does: before the WRITE of a
 * miss, that putpixel is not called (pixel (0, 0), as above); before a
 * hit's, putpixel. */
Test(code, next_write_says_whether_putpixel_runs)
{
    static const struct { long long pos; const char *says; } cases[] = {
        {6, "next: no hit: putpixel is not called"},
        {104 * 7 + 6, "next: putpixel(x,y,cor)"}, /* (8, 6), the 104th pixel */
    };
    for (int k = 0; k < 2; k++) {
        if (k)
            fixture_free(&f); /* the teardown frees the last */
        at(rs_reading_fixed(), cases[k].pos);
        cr_assert_eq(f.st.phase, RS_PHASE_WRITE);
        cairo_surface_t *sf;
        json_t *r = drawn(&sf);
        size_t i;
        json_t *t;
        int found = 0;
        json_array_foreach(json_object_get(r, "texts"), i, t)
            found |= strcmp(json_string_value(json_object_get(t, "text")), cases[k].says) == 0;
        cr_expect(found, "the panel says \"%s\"", cases[k].says);
        json_decref(r);
        cairo_surface_destroy(sf);
    }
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
