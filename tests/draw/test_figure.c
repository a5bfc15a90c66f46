/*
 * test_figure.c — tests/draw: one panel exported as a figure for a slide
 * (export_figure.c, export.c), and a lesson's slides (rs_export_slide).
 *
 * The step: the 16 × 12 lecture scene, fixed reading, at the end of pixel
 * (8, 6), on the light theme, whose panel colour is white (theme.c) and
 * whose window background is 0xe9e9e9: a page that is not a figure has
 * that grey round its panel's card, a figure has none.
 * A figure of width W points has its text at least 10 pt (the slide's body
 * size, RS_FIGURE_TEXT_PT) and is cropped to its ink with a margin, so its
 * page is at most W wide (within the rounding to whole points) and, since
 * its drawing grows to the width, not much narrower. Its PNG is at 300 dpi:
 * 300 / 72 pixels a point, so 10 pt is 41.67 px there.
 */
#include <jansson.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <criterion/criterion.h>

#include "draw/export.h"
#include "draw/fixture.h"

static fixture f;
static char dir[32];

static void setup(void)
{
    cr_assert(fixture_load(&f, rs_reading_fixed()));
    rs_stepper_seek(&f.st, rs_stepper_pixel_end(&f.st, 8, 6));
    f.view.theme = RS_THEME_LIGHT;
    snprintf(dir, sizeof dir, "/tmp/rs-figure-XXXXXX");
    cr_assert_not_null(mkdtemp(dir));
}

static void teardown(void)
{
    char cmd[96];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    cr_expect_eq(system(cmd), 0);
    fixture_free(&f);
}

TestSuite(figure, .init = setup, .fini = teardown, .timeout = 60);

#define NINE_CM (9 / 2.54 * 72) /* 255.1 pt */

/* Exports the schematic (a figure of width W if W > 0, else a plain
 * 800 × 600 page) as fmt at scale to dir/NAME.EXT, its report to
 * dir/NAME.json, and returns the report. */
static json_t *export(rs_format fmt, double W, double scale, unsigned hide, const char *name)
{
    rs_export_opts o = {fmt, RS_PANEL_SCHEMATIC, 800, 600, scale, 0, NULL, 0};
    const rs_figure_opts g = {W, 0, 0, hide, 0, 0};
    char pic[128], rep[128];
    snprintf(pic, sizeof pic, "%s/%s.%s", dir, name, rs_format_name(fmt));
    snprintf(rep, sizeof rep, "%s/%s.json", dir, name);
    rs_export *x;
    rs_error e;
    cr_assert_eq(rs_export_open(&x, &o, pic, &e), RS_OK, "%s", e.msg);
    if (W > 0)
        cr_assert_eq(rs_export_figure(x, &g, &e), RS_OK, "%s", e.msg);
    cr_assert_eq(rs_export_report_to(x, rep, &e), RS_OK, "%s", e.msg);
    cr_assert_eq(rs_export_page(x, &f.view, NULL, &e), RS_OK, "%s", e.msg);
    cr_assert_eq(rs_export_close(x, &e), RS_OK, "%s", e.msg);
    json_error_t je;
    json_t *r = json_load_file(rep, 0, &je);
    cr_assert_not_null(r, "%s:%d: %s", rep, je.line, je.text);
    return r;
}

static double at(const json_t *a, size_t i) { return json_number_value(json_array_get(a, i)); }

/* The smallest glyph height of the report's texts. */
static double smallest(const json_t *r)
{
    const json_t *t = json_object_get(r, "texts");
    double px = INFINITY;
    for (size_t i = 0; i < json_array_size(t); i++)
        px = fmin(px, json_number_value(json_object_get(json_array_get(t, i), "px")));
    return px;
}

/* 1 if some text of the report reads s. */
static int has_text(const json_t *r, const char *s)
{
    const json_t *t = json_object_get(r, "texts");
    for (size_t i = 0; i < json_array_size(t); i++)
        if (strcmp(json_string_value(json_object_get(json_array_get(t, i), "text")), s) == 0)
            return 1;
    return 0;
}

/* The number of pixels along the border of the PNG dir/NAME.png that are
 * not white. */
static int border_not_white(const char *name, int *w, int *h)
{
    char path[128];
    snprintf(path, sizeof path, "%s/%s.png", dir, name);
    cairo_surface_t *s = cairo_image_surface_create_from_png(path);
    cr_assert_eq(cairo_surface_status(s), CAIRO_STATUS_SUCCESS);
    *w = cairo_image_surface_get_width(s);
    *h = cairo_image_surface_get_height(s);
    int n = 0;
    for (int x = 0; x < *w; x++)
        n += (surface_rgb(s, x, 0) != 0xffffff) + (surface_rgb(s, x, *h - 1) != 0xffffff);
    for (int y = 0; y < *h; y++)
        n += (surface_rgb(s, 0, y) != 0xffffff) + (surface_rgb(s, *w - 1, y) != 0xffffff);
    cairo_surface_destroy(s);
    return n;
}

Test(figure, has_no_card_at_its_border)
{
    int w, h;
    json_decref(export(RS_FORMAT_PNG, 0, 1, 0, "page"));
    const int grey = border_not_white("page", &w, &h); /* w and h are set by it: read them after */
    cr_expect_gt(grey, 2 * (w + h) / 2, "a page's border is the window's grey");
    json_t *r = export(RS_FORMAT_PNG, NINE_CM, 300 / 72.0, 0, "fig");
    cr_expect_eq(border_not_white("fig", &w, &h), 0);
    cr_expect_eq(w, (int)ceil(at(json_object_get(r, "size"), 0)));
    json_decref(r);
}

Test(figure, its_smallest_text_is_a_slides_body_size)
{
    json_t *page = export(RS_FORMAT_SVG, 0, 1, 0, "page");
    json_t *svg = export(RS_FORMAT_SVG, NINE_CM, 1, 0, "fig"), *pdf = export(RS_FORMAT_PDF, NINE_CM, 1, 0, "fig");
    json_t *png = export(RS_FORMAT_PNG, NINE_CM, 300 / 72.0, 0, "fig");
    cr_expect_lt(smallest(page) * NINE_CM / 800, 10, "the page shrunk to 9 cm: its text under 10 pt");
    cr_expect_geq(smallest(svg), 10 - 1e-6);
    cr_expect_leq(smallest(svg), 10.05, "and no larger than asked: the labels need the room");
    cr_expect_geq(smallest(pdf), 10 - 1e-6);
    cr_expect_geq(smallest(png), 10 * 300 / 72.0 - 1e-3);
    json_decref(page);
    json_decref(svg);
    json_decref(pdf);
    json_decref(png);
}

Test(figure, is_as_wide_as_asked_at_most)
{
    for (double W = NINE_CM; W < 500; W += 120) {
        json_t *r = export(RS_FORMAT_PDF, W, 1, 0, "fig");
        const double w = at(json_object_get(r, "size"), 0);
        cr_expect_leq(w, W, "%g pt for %g", w, W);
        cr_expect_geq(w, W * 0.9, "%g pt for %g", w, W);
        json_decref(r);
    }
}

/* The figure's texts, boxes and sizes alike in the three formats: the PNG's
 * at 300 dpi divided by its scale. */
Test(figure, png_svg_and_pdf_give_the_same_label_boxes)
{
    const double k = 300 / 72.0;
    json_t *svg = export(RS_FORMAT_SVG, NINE_CM, 1, 0, "s"), *pdf = export(RS_FORMAT_PDF, NINE_CM, 1, 0, "p");
    json_t *png = export(RS_FORMAT_PNG, NINE_CM, k, 0, "g");
    const json_t *ts = json_object_get(svg, "texts"), *tp = json_object_get(pdf, "texts"),
                 *tg = json_object_get(png, "texts");
    cr_assert_eq(json_array_size(ts), json_array_size(tp));
    cr_assert_eq(json_array_size(ts), json_array_size(tg));
    for (size_t i = 0; i < json_array_size(ts); i++) {
        const json_t *a = json_array_get(ts, i), *b = json_array_get(tp, i), *c = json_array_get(tg, i);
        cr_expect_str_eq(json_string_value(json_object_get(a, "text")), json_string_value(json_object_get(c, "text")));
        for (size_t j = 0; j < 4; j++) {
            const double s = at(json_object_get(a, "box"), j);
            cr_expect_float_eq(s, at(json_object_get(b, "box"), j), 0.011, "text %zu", i);
            cr_expect_float_eq(s, at(json_object_get(c, "box"), j) / k, 0.02, "text %zu", i);
        }
    }
    json_decref(svg);
    json_decref(pdf);
    json_decref(png);
}

Test(figure, draws_only_what_is_shown)
{
    json_t *all = export(RS_FORMAT_SVG, NINE_CM, 1, 0, "all");
    cr_assert(has_text(all, "VV") && has_text(all, "UP") && has_text(all, "1"));
    json_t *r = export(RS_FORMAT_SVG, NINE_CM, 1, RS_HIDE_NAMES, "names");
    cr_expect(!has_text(r, "VV") && !has_text(r, "UP") && !has_text(r, "Po"));
    cr_expect(has_text(r, "1"), "the objects' numbers stay");
    json_decref(r);
    r = export(RS_FORMAT_SVG, NINE_CM, 1, RS_HIDE_NUMBERS | RS_HIDE_CAPTIONS, "numbers");
    cr_expect(!has_text(r, "1") && !has_text(r, "2") && has_text(r, "VV"));
    const json_t *t = json_object_get(r, "texts");
    for (size_t i = 0; i < json_array_size(t); i++)
        cr_expect_null(strstr(json_string_value(json_object_get(json_array_get(t, i), "text")), "OBS"),
                       "no legend");
    json_decref(r);
    json_decref(all);
}

Test(figure, is_one_panel_not_the_window)
{
    rs_export_opts o = {RS_FORMAT_SVG, RS_EXPORT_ALL, 800, 600, 1, 0, NULL, 0};
    const rs_figure_opts g = {NINE_CM, 0, 0, 0, 0, 0};
    char pic[128];
    snprintf(pic, sizeof pic, "%s/w.svg", dir);
    rs_export *x;
    rs_error e;
    cr_assert_eq(rs_export_open(&x, &o, pic, &e), RS_OK);
    cr_expect_eq(rs_export_figure(x, &g, &e), RS_ERR_USAGE);
    rs_export_discard(x);
    cr_expect_neq(access(pic, F_OK), 0, "nothing written");
}

/* ---- slides ---------------------------------------------------------------------- */

/* One slide of `text` (from byte *from) on a 1280 × 720 PDF page, its
 * report returned. */
static json_t *slide(const char *text, size_t *from, const char *name)
{
    rs_export_opts o = {RS_FORMAT_PDF, RS_EXPORT_ALL, 1280, 720, 1, 0, NULL, 0};
    char pic[128], rep[128];
    snprintf(pic, sizeof pic, "%s/%s.pdf", dir, name);
    snprintf(rep, sizeof rep, "%s/%s.json", dir, name);
    rs_export *x;
    rs_error e;
    cr_assert_eq(rs_export_open(&x, &o, pic, &e), RS_OK, "%s", e.msg);
    cr_assert_eq(rs_export_report_to(x, rep, &e), RS_OK, "%s", e.msg);
    cr_assert_eq(rs_export_slide(x, &f.view, "7. The line–sphere intersection", text, from, &e), RS_OK, "%s",
                 e.msg);
    cr_assert_eq(rs_export_close(x, &e), RS_OK, "%s", e.msg);
    json_error_t je;
    json_t *r = json_load_file(rep, 0, &je);
    cr_assert_not_null(r, "%s:%d: %s", rep, je.line, je.text);
    return r;
}

/* Every panel of a slide, the title strip and the band included, in one
 * place whatever the narration's length: one line, four lines, a text far
 * longer than the band holds (which goes on over further pages). */
Test(figure, slides_keep_their_panels_in_place)
{
    static char lot[6000];
    lot[0] = '\0';
    for (int i = 0; i < 60; i++)
        strcat(lot, "The line through P = Po with the direction of V: X = Xp + s·Xv. ");
    const char *texts[] = {"One line.", "A longer narration that wraps. A longer narration that wraps. "
                                        "A longer narration that wraps. A longer narration that wraps. "
                                        "A longer narration that wraps. A longer narration that wraps.",
                           lot};
    json_t *first = NULL;
    for (size_t k = 0; k < 3; k++) {
        size_t from = 0;
        json_t *r = slide(texts[k], &from, "s");
        if (k < 2)
            cr_expect_eq(from, strlen(texts[k]), "all of it on one page");
        else
            cr_expect(from > 0 && from < strlen(lot), "the rest on the next page: %zu of %zu", from, strlen(lot));
        cr_expect(has_text(r, "7. The line–sphere intersection"), "the title");
        if (!first)
            first = r;
        else {
            cr_expect(json_equal(json_object_get(first, "panels"), json_object_get(r, "panels")), "text %zu", k);
            json_decref(r);
        }
    }
    /* the rest of the long text, page after page, each with what the last left */
    size_t from = 0;
    int pages = 0;
    while (from < strlen(lot) && pages < 20) {
        const size_t was = from;
        json_t *r = slide(lot, &from, "s");
        cr_assert_gt(from, was);
        cr_expect(json_equal(json_object_get(first, "panels"), json_object_get(r, "panels")), "page %d", pages);
        json_decref(r);
        pages++;
    }
    cr_expect(pages >= 2 && pages < 20, "%d pages", pages);
    json_decref(first);
}
