/*
 * test_layout_report.c — tests/draw: the layout report written beside an
 * export (layout_report.c, export.c): its keys and types, and what it says
 * of a known page checked against figures worked by hand from layout.c,
 * text.c and the scene file.
 *
 * The page: the 16 × 12 lecture scene, fixed reading, at the end of pixel
 * (8, 6), the whole window on a 1280 × 720 light page (export's default).
 * The window's layout there (layout.c, rs_layout_panel), by hand:
 *   gap g = max(4, min(1280, 720) / 160) = 4.5, status bar sb = max(24,
 *   min(56, 720 / 24)) = 30; the columns share W = 1280 − 4g = 1262:
 *   a = 0.30·W = 378.6 (the picture over the code), c = 0.31·W = 391.22
 *   (the equations), b = W − a − c = 492.18 (the schematic); the panels'
 *   height H = 720 − 30 − 2g = 681, the picture's min(0.82·a, 0.40·(H − g))
 *   = 270.6 and the code's the rest, H − 270.6 − g = 405.9.
 * Text sizes (text.c): every panel's title is sized from the window's em,
 *   min(720 / 48, 1280 / 85) = min(15, 15.06) = 15 (rs_text_em_of_window),
 *   the code panel's title 0.95 em = 14.25; each panel's own em (rs_text_em:
 *   min(h / 19, w / 30), within 10..44) sizes the schematic: its em =
 *   492.18 / 30 = 16.406, its labels 0.8 em = 13.125;
 *   the status bar's text half the bar's height (layout.c), 15.
 */
#include <jansson.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include <criterion/criterion.h>

#include "draw/export.h"
#include "draw/fixture.h"
#include "draw/layout.h"

static fixture f;
static char dir[32];

static void setup(void)
{
    cr_assert(fixture_load(&f, rs_reading_fixed()));
    rs_stepper_seek(&f.st, rs_stepper_pixel_end(&f.st, 8, 6));
    f.view.theme = RS_THEME_LIGHT;
    snprintf(dir, sizeof dir, "/tmp/rs-layout-XXXXXX");
    cr_assert_not_null(mkdtemp(dir));
}

static void teardown(void)
{
    char cmd[96];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    cr_expect_eq(system(cmd), 0);
    fixture_free(&f);
}

TestSuite(layout_report, .init = setup, .fini = teardown, .timeout = 60);

/* Exports the page as format fmt (panel, size w × h, scale) to dir/NAME.EXT
 * with its report in dir/NAME.json, and returns the report parsed. */
static json_t *export_report(rs_format fmt, int panel, double w, double h, double scale, const char *name)
{
    rs_export_opts o = {fmt, panel, w, h, scale, 0, NULL, 0};
    char pic[128], rep[128];
    snprintf(pic, sizeof pic, "%s/%s.%s", dir, name, rs_format_name(fmt));
    snprintf(rep, sizeof rep, "%s/%s.json", dir, name);
    rs_export *x;
    rs_error e;
    cr_assert_eq(rs_export_open(&x, &o, pic, &e), RS_OK, "%s", e.msg);
    cr_assert_eq(rs_export_report_to(x, rep, &e), RS_OK, "%s", e.msg);
    cr_assert_eq(rs_export_page(x, &f.view, NULL, &e), RS_OK, "%s", e.msg);
    cr_assert_eq(rs_export_close(x, &e), RS_OK, "%s", e.msg);
    json_error_t je;
    json_t *r = json_load_file(rep, 0, &je);
    cr_assert_not_null(r, "%s:%d: %s", rep, je.line, je.text);
    return r;
}

static json_t *window_report(rs_format fmt, double scale, const char *name)
{
    return export_report(fmt, RS_EXPORT_ALL, 1280, 720, scale, name);
}

/* Component i of a box, as a number. */
static double at(const json_t *box, size_t i) { return json_number_value(json_array_get(box, i)); }

/* 1 if o is an object with exactly the n keys named. */
static int has_keys(const json_t *o, const char *const *keys, size_t n)
{
    if (!json_is_object(o) || json_object_size(o) != n)
        return 0;
    for (size_t i = 0; i < n; i++)
        if (!json_object_get(o, keys[i]))
            return 0;
    return 1;
}

/* 1 if b is [x, y, w, h] of numbers with w, h ≥ 0. */
static int is_box(const json_t *b)
{
    if (!json_is_array(b) || json_array_size(b) != 4)
        return 0;
    for (size_t i = 0; i < 4; i++)
        if (!json_is_number(json_array_get(b, i)))
            return 0;
    return at(b, 2) >= 0 && at(b, 3) >= 0;
}

static int one_of(const json_t *s, const char *const *names, size_t n)
{
    for (size_t i = 0; json_is_string(s) && i < n; i++)
        if (strcmp(json_string_value(s), names[i]) == 0)
            return 1;
    return 0;
}

/* The box of the panel named name in report r (NULL if none). */
static const json_t *panel_box(const json_t *r, const char *name)
{
    size_t i;
    json_t *p;
    json_array_foreach(json_object_get(r, "panels"), i, p)
        if (strcmp(json_string_value(json_object_get(p, "name")), name) == 0)
            return json_object_get(p, "box");
    return NULL;
}

/* The index of the first text of panel `panel` whose string is text, −1 if none. */
static int find_text(const json_t *r, const char *panel, const char *text)
{
    size_t i;
    json_t *t;
    json_array_foreach(json_object_get(r, "texts"), i, t)
        if (strcmp(json_string_value(json_object_get(t, "text")), text) == 0 &&
            strcmp(json_string_value(json_object_get(t, "panel")), panel) == 0)
            return (int)i;
    return -1;
}

static int inside(const json_t *in, const json_t *out)
{
    return at(in, 0) >= at(out, 0) && at(in, 1) >= at(out, 1) && at(in, 0) + at(in, 2) <= at(out, 0) + at(out, 2) &&
           at(in, 1) + at(in, 3) <= at(out, 1) + at(out, 3);
}

Test(layout_report, has_exactly_the_contracts_keys_and_types)
{
    json_t *r = window_report(RS_FORMAT_PNG, 1, "keys");
    static const char *const top[] = {"size", "panels", "texts", "marks"};
    static const char *const pk[] = {"name", "box"};
    static const char *const tk[] = {"panel", "text", "box", "px", "role"};
    static const char *const mk[] = {"panel", "kind", "box", "label"};
    static const char *const mkp[] = {"panel", "kind", "box", "label", "parts"};
    static const char *const roles[] = {"title", "body", "label", "hint", "status"};
    static const char *const kinds[] = {"disc", "arrow", "line", "point", "grid", "caption"};
    static const char *const panels[] = {"image", "schematic", "code", "equations", "status"};
    cr_assert(has_keys(r, top, 4));
    const json_t *size = json_object_get(r, "size");
    cr_assert(json_is_array(size) && json_array_size(size) == 2);
    cr_expect_float_eq(at(size, 0), 1280, 1e-9);
    cr_expect_float_eq(at(size, 1), 720, 1e-9);
    size_t i;
    json_t *o;
    json_array_foreach(json_object_get(r, "panels"), i, o) {
        cr_expect(has_keys(o, pk, 2), "panel %zu", i);
        cr_expect(one_of(json_object_get(o, "name"), panels, 5), "panel %zu", i);
        cr_expect(is_box(json_object_get(o, "box")), "panel %zu", i);
    }
    cr_expect_eq(json_array_size(json_object_get(r, "panels")), 5);
    const size_t ntexts = json_array_size(json_object_get(r, "texts"));
    cr_expect_gt(ntexts, 50); /* the code, the equations, the rulers and the labels */
    json_array_foreach(json_object_get(r, "texts"), i, o) {
        cr_expect(has_keys(o, tk, 5), "text %zu", i);
        cr_expect(one_of(json_object_get(o, "panel"), panels, 5), "text %zu", i);
        cr_expect(json_is_string(json_object_get(o, "text")), "text %zu", i);
        cr_expect(is_box(json_object_get(o, "box")), "text %zu", i);
        cr_expect(json_is_number(json_object_get(o, "px")) && json_number_value(json_object_get(o, "px")) > 0,
                  "text %zu", i);
        cr_expect(one_of(json_object_get(o, "role"), roles, 5), "text %zu", i);
        /* plain text as shown: no tag nor entity of the markup is left */
        const char *s = json_string_value(json_object_get(o, "text"));
        cr_expect(s && !strstr(s, "<b>") && !strstr(s, "</") && !strstr(s, "&lt;") && !strstr(s, "&amp;"),
                  "text %zu: %s", i, s);
    }
    size_t parted = 0;
    json_array_foreach(json_object_get(r, "marks"), i, o) {
        /* the contract's four keys, and a schematic's mark its parts: boxes
         * that lie in the mark's box */
        const json_t *parts = json_object_get(o, "parts");
        cr_expect(parts ? has_keys(o, mkp, 5) : has_keys(o, mk, 4), "mark %zu", i);
        if (parts) {
            parted++;
            cr_expect(json_is_array(parts), "mark %zu", i);
            cr_expect_str_eq(json_string_value(json_object_get(o, "panel")), "schematic", "mark %zu", i);
            const json_t *b = json_object_get(o, "box");
            size_t k;
            json_t *q;
            json_array_foreach(parts, k, q) {
                cr_expect(is_box(q), "mark %zu part %zu", i, k);
                cr_expect(at(q, 0) >= at(b, 0) - 0.011 && at(q, 1) >= at(b, 1) - 0.011 &&
                              at(q, 0) + at(q, 2) <= at(b, 0) + at(b, 2) + 0.021 &&
                              at(q, 1) + at(q, 3) <= at(b, 1) + at(b, 3) + 0.021,
                          "mark %zu part %zu lies in its box", i, k);
            }
        }
        cr_expect(one_of(json_object_get(o, "panel"), panels, 5), "mark %zu", i);
        cr_expect(one_of(json_object_get(o, "kind"), kinds, 6), "mark %zu", i);
        cr_expect(is_box(json_object_get(o, "box")), "mark %zu", i);
        const json_t *l = json_object_get(o, "label");
        cr_expect(json_is_null(l) || (json_is_integer(l) && json_integer_value(l) >= 0 &&
                                      (size_t)json_integer_value(l) < ntexts),
                  "mark %zu", i);
    }
    cr_expect_gt(parted, 5, "the schematic's marks have their parts");
    json_decref(r);
}

Test(layout_report, panels_tile_the_page_as_the_layout_says)
{
    json_t *r = window_report(RS_FORMAT_PNG, 1, "tile");
    static const struct {
        const char *name;
        double box[4];
    } want[] = {
        /* W = 1280 − 4g = 1262: a = 0.30 W, c = 0.31 W, b the rest; the
         * picture min(0.82 a, 0.40 (H − g)) = min(310.45, 270.6) high */
        {"image", {4.5, 4.5, 378.6, 270.6}},
        {"code", {4.5, 279.6, 378.6, 405.9}},          /* below it, a gap apart, to the foot: 681 − 270.6 − 4.5 */
        {"schematic", {387.6, 4.5, 492.18, 681}},      /* 2g + a, the full height */
        {"equations", {884.28, 4.5, 391.22, 681}},     /* 3g + a + b */
        {"status", {0, 690, 1280, 30}},                /* 720 − sb */
    };
    for (size_t k = 0; k < sizeof want / sizeof want[0]; k++) {
        const json_t *b = panel_box(r, want[k].name);
        cr_assert_not_null(b, "%s", want[k].name);
        for (size_t i = 0; i < 4; i++)
            cr_expect(fabs(at(b, i) - want[k].box[i]) <= 0.01, "%s[%zu] = %g, not %g", want[k].name, i, at(b, i),
                      want[k].box[i]);
    }
    json_decref(r);
}

Test(layout_report, known_texts_in_their_panels_at_their_sizes)
{
    json_t *r = window_report(RS_FORMAT_PNG, 1, "texts");
    const json_t *texts = json_object_get(r, "texts");
    const int title = find_text(r, "code", "Scan loop — fixed");
    cr_assert_geq(title, 0);
    const json_t *t = json_array_get(texts, (size_t)title);
    cr_expect_str_eq(json_string_value(json_object_get(t, "role")), "title");
    cr_expect(inside(json_object_get(t, "box"), panel_box(r, "code")));
    cr_expect(fabs(json_number_value(json_object_get(t, "px")) - 14.25) <= 0.01, "px %g",
              json_number_value(json_object_get(t, "px")));

    const int vv0 = find_text(r, "schematic", "VV0");
    cr_assert_geq(vv0, 0);
    t = json_array_get(texts, (size_t)vv0);
    cr_expect_str_eq(json_string_value(json_object_get(t, "role")), "label");
    cr_expect(inside(json_object_get(t, "box"), panel_box(r, "schematic")));
    cr_expect(fabs(json_number_value(json_object_get(t, "px")) - 13.125) <= 0.01, "px %g",
              json_number_value(json_object_get(t, "px")));
    /* the label names an arrow: VV0, from Po to the screen's corner */
    size_t i;
    json_t *m;
    int named = 0;
    json_array_foreach(json_object_get(r, "marks"), i, m)
        if (json_integer_value(json_object_get(m, "label")) == vv0 && json_is_integer(json_object_get(m, "label")))
            named += strcmp(json_string_value(json_object_get(m, "kind")), "arrow") == 0;
    cr_expect_eq(named, 1);

    /* the status bar's one text, at half the bar's height: 30 / 2 = 15 */
    int status = -1;
    json_t *x;
    json_array_foreach(texts, i, x)
        if (strcmp(json_string_value(json_object_get(x, "panel")), "status") == 0)
            status = status < 0 ? (int)i : -2;
    cr_assert_geq(status, 0, "one text in the status bar (a page has no \"? keys\")");
    t = json_array_get(texts, (size_t)status);
    cr_expect_str_eq(json_string_value(json_object_get(t, "role")), "status");
    cr_expect(strstr(json_string_value(json_object_get(t, "text")), "pixel (8, 6)") != NULL);
    cr_expect(inside(json_object_get(t, "box"), panel_box(r, "status")));
    cr_expect(fabs(json_number_value(json_object_get(t, "px")) - 15) <= 0.01);
    json_decref(r);
}

Test(layout_report, one_disc_per_object_each_named_by_its_number)
{
    /* scenes/lecture-16x12.scene: a plane and three spheres; the spheres
     * are numbered 1, 2, 3 (the plane, 0, has no anchor for a number) */
    json_t *r = window_report(RS_FORMAT_PNG, 1, "discs");
    const json_t *texts = json_object_get(r, "texts");
    size_t i;
    json_t *m;
    int discs = 0, numbered[4] = {0};
    json_array_foreach(json_object_get(r, "marks"), i, m) {
        if (strcmp(json_string_value(json_object_get(m, "kind")), "disc") != 0)
            continue;
        cr_expect_str_eq(json_string_value(json_object_get(m, "panel")), "schematic");
        cr_expect(inside(json_object_get(m, "box"), panel_box(r, "schematic")));
        discs++;
        const json_t *l = json_object_get(m, "label");
        if (json_is_integer(l)) {
            const char *s = json_string_value(json_object_get(json_array_get(texts, (size_t)json_integer_value(l)), "text"));
            if (strlen(s) == 1 && s[0] >= '0' && s[0] <= '3')
                numbered[s[0] - '0']++;
        }
    }
    cr_expect_eq(discs, 4);
    cr_expect_eq(numbered[0], 0);
    for (int k = 1; k <= 3; k++)
        cr_expect_eq(numbered[k], 1, "sphere %d", k);
    json_decref(r);
}

Test(layout_report, twice_the_scale_twice_the_boxes)
{
    json_t *a = window_report(RS_FORMAT_PNG, 1, "x1"), *b = window_report(RS_FORMAT_PNG, 2, "x2");
    cr_expect_float_eq(at(json_object_get(b, "size"), 0), 2560, 1e-9);
    cr_expect_float_eq(at(json_object_get(b, "size"), 1), 1440, 1e-9);
    static const char *const names[] = {"image", "schematic", "code", "equations", "status"};
    for (size_t k = 0; k < 5; k++)
        for (size_t i = 0; i < 4; i++)
            cr_expect(fabs(at(panel_box(b, names[k]), i) - 2 * at(panel_box(a, names[k]), i)) <= 0.02, "%s", names[k]);
    /* marks are paths: twice as large, but for the hairlines that stay one
     * device pixel wide and the rounding of a stroke's end; a label's
     * leader goes where its label was placed, which an image's hinted
     * widths may change (docs/layout-report.md) */
    const json_t *ma = json_object_get(a, "marks"), *mb = json_object_get(b, "marks");
    cr_assert_eq(json_array_size(ma), json_array_size(mb));
    for (size_t j = 0; j < json_array_size(ma); j++)
        for (size_t i = 0; i < 4; i++)
            if (!(strcmp(json_string_value(json_object_get(json_array_get(ma, j), "kind")), "line") == 0 &&
                  json_is_integer(json_object_get(json_array_get(ma, j), "label"))))
                cr_expect(fabs(at(json_object_get(json_array_get(mb, j), "box"), i) -
                               2 * at(json_object_get(json_array_get(ma, j), "box"), i)) <= 1.6,
                          "mark %zu", j);
    /* texts: the same, at twice the glyph height; the titles (drawn at a
     * place the layout fixes, not after other text) start twice as far in */
    const json_t *ta = json_object_get(a, "texts"), *tb = json_object_get(b, "texts");
    cr_assert_eq(json_array_size(ta), json_array_size(tb));
    for (size_t j = 0; j < json_array_size(ta); j++) {
        const json_t *x = json_array_get(ta, j), *y = json_array_get(tb, j);
        cr_expect_str_eq(json_string_value(json_object_get(x, "text")), json_string_value(json_object_get(y, "text")));
        cr_expect(fabs(json_number_value(json_object_get(y, "px")) - 2 * json_number_value(json_object_get(x, "px"))) <=
                      0.02,
                  "text %zu", j);
        if (strcmp(json_string_value(json_object_get(x, "role")), "title") == 0)
            for (size_t i = 0; i < 2; i++)
                cr_expect(fabs(at(json_object_get(y, "box"), i) - 2 * at(json_object_get(x, "box"), i)) <= 2.5,
                          "title %zu", j);
    }
    json_decref(a);
    json_decref(b);
}

/* Every format lays an export's text out with the same unhinted metrics
 * (rs_text_unhinted): the three reports are one, the PNG's boxes those of
 * the SVG and the PDF (a hinted image's differed by up to 5 px here, and
 * at 800 × 600 a label went elsewhere). */
Test(layout_report, png_svg_and_pdf_report_the_same_page)
{
    json_t *png = window_report(RS_FORMAT_PNG, 1, "p"), *svg = window_report(RS_FORMAT_SVG, 1, "s"),
           *pdf = window_report(RS_FORMAT_PDF, 1, "d");
    cr_expect(json_equal(svg, pdf));
    cr_expect(json_equal(json_object_get(png, "panels"), json_object_get(svg, "panels")));
    cr_expect(json_equal(json_object_get(png, "size"), json_object_get(svg, "size")));
    const json_t *ta = json_object_get(png, "texts"), *tb = json_object_get(svg, "texts");
    cr_assert_eq(json_array_size(ta), json_array_size(tb));
    for (size_t j = 0; j < json_array_size(ta); j++) {
        const json_t *x = json_array_get(ta, j), *y = json_array_get(tb, j);
        static const char *const same[] = {"panel", "text", "px", "role"};
        for (size_t k = 0; k < 4; k++)
            cr_expect(json_equal(json_object_get(x, same[k]), json_object_get(y, same[k])), "text %zu: %s", j, same[k]);
        cr_expect(json_equal(json_object_get(x, "box"), json_object_get(y, "box")), "text %zu", j);
    }
    const json_t *ma = json_object_get(png, "marks"), *mb = json_object_get(svg, "marks");
    cr_assert_eq(json_array_size(ma), json_array_size(mb));
    for (size_t j = 0; j < json_array_size(ma); j++) {
        const json_t *x = json_array_get(ma, j), *y = json_array_get(mb, j);
        cr_expect(json_equal(json_object_get(x, "kind"), json_object_get(y, "kind")), "mark %zu", j);
        cr_expect(json_equal(json_object_get(x, "label"), json_object_get(y, "label")), "mark %zu", j);
        cr_expect(json_equal(json_object_get(x, "box"), json_object_get(y, "box")), "mark %zu", j);
    }
    json_decref(png);
    json_decref(svg);
    json_decref(pdf);
}

/* A PNG at scale 2 is the scale-1 page twice as large, laid out alike: its
 * texts' boxes twice theirs (to the report's hundredths). A subscript was
 * the exception, sized by pango in device pixels: the equations' s₁ twice
 * too tall at scale 2, and the lines under it moved down. */
Test(layout_report, a_png_at_scale_2_is_the_same_layout)
{
    json_t *one = window_report(RS_FORMAT_PNG, 1, "one"), *two = window_report(RS_FORMAT_PNG, 2, "two");
    const json_t *ta = json_object_get(one, "texts"), *tb = json_object_get(two, "texts");
    cr_assert_eq(json_array_size(ta), json_array_size(tb));
    for (size_t j = 0; j < json_array_size(ta); j++)
        for (size_t i = 0; i < 4; i++)
            cr_expect_float_eq(at(json_object_get(json_array_get(ta, j), "box"), i) * 2,
                               at(json_object_get(json_array_get(tb, j), "box"), i), 0.021, "text %zu: %s", j,
                               json_string_value(json_object_get(json_array_get(ta, j), "text")));
    json_decref(one);
    json_decref(two);
}

/* One panel on an 800 × 600 page: inset by the window's gap, max(4, 600 /
 * 160) = 4, so the panel is 792 × 592 and its em min(592 / 19, 792 / 30) =
 * 26.4: the title 0.95 em = 25.08. */
Test(layout_report, one_panel_page)
{
    json_t *r = export_report(RS_FORMAT_SVG, RS_PANEL_CODE, 800, 600, 1, "code");
    cr_assert_eq(json_array_size(json_object_get(r, "panels")), 1);
    const json_t *b = panel_box(r, "code");
    cr_assert_not_null(b);
    const double want[4] = {4, 4, 792, 592};
    for (size_t i = 0; i < 4; i++)
        cr_expect_float_eq(at(b, i), want[i], 1e-9);
    const int title = find_text(r, "code", "Scan loop — fixed");
    cr_assert_geq(title, 0);
    const json_t *t = json_array_get(json_object_get(r, "texts"), (size_t)title);
    cr_expect(fabs(json_number_value(json_object_get(t, "px")) - 25.08) <= 0.01);
    cr_expect(inside(json_object_get(t, "box"), b));
    json_decref(r);
}

/* A report that cannot be written fails before any drawing, and the export
 * abandoned leaves neither file; a sequence has no one picture to report. */
Test(layout_report, unwritable_or_sequence_leaves_nothing)
{
    char pic[128], rep[160], flat[128];
    snprintf(pic, sizeof pic, "%s/pic.png", dir);
    snprintf(flat, sizeof flat, "%s/file", dir);
    FILE *fp = fopen(flat, "w");
    cr_assert_not_null(fp);
    fclose(fp);
    snprintf(rep, sizeof rep, "%s/under/r.json", flat); /* a path under a regular file */
    rs_export_opts o = {RS_FORMAT_PNG, RS_EXPORT_ALL, 640, 360, 1, 0, NULL, 0};
    rs_export *x;
    rs_error e;
    cr_assert_eq(rs_export_open(&x, &o, pic, &e), RS_OK, "%s", e.msg);
    cr_expect_eq(rs_export_report_to(x, rep, &e), RS_ERR_IO);
    cr_expect(strstr(e.msg, "cannot write") != NULL, "%s", e.msg);
    rs_export_discard(x);
    struct stat sb;
    cr_expect_neq(stat(pic, &sb), 0);

    o.sequence = 1;
    snprintf(rep, sizeof rep, "%s/r.json", dir);
    cr_assert_eq(rs_export_open(&x, &o, pic, &e), RS_OK, "%s", e.msg);
    cr_expect_eq(rs_export_report_to(x, rep, &e), RS_ERR_USAGE);
    rs_export_discard(x);
    cr_expect_neq(stat(rep, &sb), 0);
}
