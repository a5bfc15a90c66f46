/*
 * test_export.c — tests/draw: one frame written as PNG, SVG and PDF agrees
 * with itself, numbered sequences, and a sequence written all or nothing
 * (export.c, file.c).
 *
 * The frame: the 16 × 12 lecture scene, fixed reading, scan finished, the
 * image panel alone on an 800 × 600 light page. Two comparisons, for two
 * reasons:
 *  - the picture's cells are flat colour, so at each cell's centre all three
 *    files must show exactly the pixel the scan wrote (rs_image), within 3
 *    of 255 per channel for the rasterisers' rounding: this is what fails
 *    if a format draws the wrong frame, theme or place;
 *  - the whole page within 48 per channel in all but 5 % of the pixels,
 *    mean difference under 6: the looser allowance is for text and
 *    hairlines, whose glyph hinting and antialiasing differ between cairo's
 *    image backend, librsvg and poppler (the rule the window's own vector
 *    test uses, tests/draw/test_window.c).
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include <criterion/criterion.h>
#include <gif_lib.h>

#include "draw/compare.h"
#include "draw/export.h"
#include "draw/fixture.h"
#include "draw/layout.h"

#define W 800
#define H 600
#define CELL_TOL 3

static fixture f;
static char dir[32];

static void setup(void)
{
    cr_assert(fixture_load(&f, rs_reading_fixed()));
    rs_stepper_seek(&f.st, f.st.total);
    f.view.theme = RS_THEME_LIGHT;
    snprintf(dir, sizeof dir, "/tmp/rs-export-XXXXXX");
    cr_assert_not_null(mkdtemp(dir));
}

static void teardown(void)
{
    char cmd[96];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    cr_expect_eq(system(cmd), 0);
    fixture_free(&f);
}

TestSuite(export, .init = setup, .fini = teardown, .timeout = 60);

static int have(const char *tool)
{
    char cmd[128];
    snprintf(cmd, sizeof cmd, "command -v %s >/dev/null 2>&1", tool);
    return system(cmd) == 0;
}

/* Writes the frame as one page of format fmt to dir/name. */
static void write_one(rs_format fmt, const char *name, double scale)
{
    rs_export_opts o = {fmt, RS_PANEL_IMAGE, W, H, scale, 0, "test", 0};
    char path[128];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    rs_export *x;
    rs_error e;
    cr_assert_eq(rs_export_open(&x, &o, path, &e), RS_OK, "%s", e.msg);
    cr_assert_eq(rs_export_page(x, &f.view, NULL, &e), RS_OK, "%s", e.msg);
    cr_assert_eq(rs_export_close(x, &e), RS_OK, "%s", e.msg);
}

static cairo_surface_t *load(const char *name)
{
    char path[128];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    cairo_surface_t *s = cairo_image_surface_create_from_png(path);
    cr_assert_eq(cairo_surface_status(s), CAIRO_STATUS_SUCCESS, "%s", path);
    return s;
}

/* Every cell's centre shows the scanned pixel's colour (at device scale k). */
static void cells_match(cairo_surface_t *s, double k, const char *what)
{
    rs_rect pic;
    double cell;
    rs_view v = f.view;
    v.device_scale = k;
    cr_assert(rs_image_place(&v, rs_export_panel_rect(W, H), &pic, &cell));
    int bad = 0;
    for (int y = 0; y < f.st.image.h; y++)
        for (int x = 0; x < f.st.image.w; x++) {
            uint32_t want = f.st.image.px[y * f.st.image.w + x] & 0xffffff;
            uint32_t got = surface_rgb(s, (int)((pic.x + (x + 0.5) * cell) * k),
                                       (int)((pic.y + (y + 0.5) * cell) * k));
            for (int c = 0; c < 24; c += 8)
                if (abs((int)(want >> c & 0xff) - (int)(got >> c & 0xff)) > CELL_TOL) {
                    if (!bad++)
                        cr_log_error("%s: cell (%d, %d) is #%06X, the scan wrote #%06X", what, x,
                                     y, (unsigned)got, (unsigned)want);
                    break;
                }
        }
    cr_expect_eq(bad, 0, "%s: %d cells differ from the scanned picture", what, bad);
}

static void pages_agree(cairo_surface_t *png, cairo_surface_t *vec, const char *what)
{
    cmp_result r = cmp_surfaces(png, vec, 48);
    cr_expect(r.same_size, "%s: not %d × %d", what, W, H);
    cr_expect_leq(r.bad, W * H * 5 / 100, "%s: %ld pixels off by more than 48", what, r.bad);
    cr_expect_lt(r.mean, 6.0, "%s: mean difference %g", what, r.mean);
}

Test(export, png_svg_and_pdf_of_one_frame_agree)
{
    if (!have("rsvg-convert") || !have("pdftoppm"))
        cr_skip_test("rsvg-convert (librsvg2-bin) or pdftoppm (poppler-utils) is missing");
    write_one(RS_FORMAT_PNG, "f.png", 1);
    write_one(RS_FORMAT_SVG, "f.svg", 1);
    write_one(RS_FORMAT_PDF, "f.pdf", 1);
    char cmd[320];
    /* the SVG's natural size is W × H px; the PDF's W × H pt, one pixel a point at 72 dpi */
    snprintf(cmd, sizeof cmd, "rsvg-convert -o '%s/svg.png' '%s/f.svg'", dir, dir);
    cr_assert_eq(system(cmd), 0, "%s", cmd);
    snprintf(cmd, sizeof cmd, "pdftoppm -r 72 -png -singlefile '%s/f.pdf' '%s/pdf'", dir, dir);
    cr_assert_eq(system(cmd), 0, "%s", cmd);
    cairo_surface_t *png = load("f.png"), *svg = load("svg.png"), *pdf = load("pdf.png");
    cells_match(png, 1, "PNG");
    cells_match(svg, 1, "SVG");
    cells_match(pdf, 1, "PDF");
    pages_agree(png, svg, "SVG");
    pages_agree(png, pdf, "PDF");
    cairo_surface_destroy(png);
    cairo_surface_destroy(svg);
    cairo_surface_destroy(pdf);
}

/* --scale: twice the pixels a side, the same picture where it falls. */
Test(export, png_scale_doubles_the_pixels)
{
    write_one(RS_FORMAT_PNG, "x2.png", 2);
    cairo_surface_t *s = load("x2.png");
    cr_expect_eq(cairo_image_surface_get_width(s), 2 * W);
    cr_expect_eq(cairo_image_surface_get_height(s), 2 * H);
    cells_match(s, 2, "PNG at scale 2");
    cairo_surface_destroy(s);
}

Test(export, numbered_names)
{
    char b[64];
    rs_export_numbered("out/frame.png", 0, b, sizeof b);
    cr_expect_str_eq(b, "out/frame-0001.png");
    rs_export_numbered("a.b/frame", 41, b, sizeof b);
    cr_expect_str_eq(b, "a.b/frame-0042");
    rs_export_numbered("f.svg", 12344, b, sizeof b);
    cr_expect_str_eq(b, "f-12345.svg");
    cr_expect_eq(rs_format_of_path("x/y.PDF"), RS_FORMAT_PDF);
    cr_expect_eq(rs_format_of_path("x.y/z"), -1);
    cr_expect_eq(rs_format_of_path(".svg"), -1);
}

static int entries(void)
{
    char cmd[96];
    snprintf(cmd, sizeof cmd, "ls -A '%s' | wc -l > '%s.n'", dir, dir);
    cr_assert_eq(system(cmd), 0);
    snprintf(cmd, sizeof cmd, "%s.n", dir);
    FILE *fp = fopen(cmd, "r");
    int n = -1;
    cr_assert(fp && fscanf(fp, "%d", &n) == 1);
    fclose(fp);
    unlink(cmd);
    return n;
}

/* Writes `pages` pages of a sequence to dir/s.png; returns the status of the
 * first failure, or of rs_export_close. */
static rs_status sequence(rs_format fmt, int pages, rs_error *e)
{
    rs_export_opts o = {fmt, RS_PANEL_CODE, 320, 240, 1, 1, NULL, 0};
    char path[128];
    snprintf(path, sizeof path, "%s/s.%s", dir, rs_format_name(fmt));
    rs_export *x;
    rs_status st = rs_export_open(&x, &o, path, e);
    if (st != RS_OK)
        return st;
    for (int i = 0; i < pages; i++) {
        rs_stepper_seek(&f.st, 7 * (i + 1));
        if ((st = rs_export_page(x, &f.view, NULL, e)) != RS_OK) {
            rs_export_discard(x);
            return st;
        }
    }
    return rs_export_close(x, e);
}

Test(export, sequence_is_numbered_files)
{
    rs_error e;
    cr_assert_eq(sequence(RS_FORMAT_SVG, 3, &e), RS_OK, "%s", e.msg);
    cr_expect_eq(entries(), 3);
    char p[128];
    for (int i = 1; i <= 3; i++) {
        snprintf(p, sizeof p, "%s/s-%04d.svg", dir, i);
        cr_expect_eq(access(p, R_OK), 0, "%s missing", p);
    }
}

/* A later file that cannot be written: none of the sequence takes its name,
 * and no temporary file stays behind. */
Test(export, sequence_is_all_or_nothing)
{
    char p[128];
    snprintf(p, sizeof p, "%s/s-0003.png", dir);
    cr_assert_eq(mkdir(p, 0700), 0);
    rs_error e;
    cr_expect_eq(sequence(RS_FORMAT_PNG, 5, &e), RS_ERR_IO);
    cr_expect_str_eq(e.file, p);
    cr_expect_str_eq(e.msg, "cannot write: Is a directory");
    cr_expect_eq(entries(), 1, "only the directory that was in the way may remain");
}

/* A GIF of four pages: one file, four frames of the page's size, each
 * shown 100/fps hundredths of a second, and the scan's colours at the
 * cells' centres (giflib's 256 colours a frame keep the picture's few flat
 * colours, within the rasterisers' allowance). */
Test(export, a_gif_is_one_file_of_frames)
{
    rs_export_opts o = {RS_FORMAT_GIF, RS_PANEL_IMAGE, W, H, 1, 1, NULL, 0};
    char path[128];
    snprintf(path, sizeof path, "%s/a.gif", dir);
    rs_export *x;
    rs_error e;
    cr_assert_eq(rs_export_open(&x, &o, path, &e), RS_OK, "%s", e.msg);
    rs_export_fps(x, 5);
    for (int i = 0; i < 4; i++)
        cr_assert_eq(rs_export_page(x, &f.view, NULL, &e), RS_OK, "%s", e.msg);
    cr_assert_eq(rs_export_close(x, &e), RS_OK, "%s", e.msg);
    cr_expect_eq(entries(), 1, "one file, no temporary");
    int err = 0;
    GifFileType *g = DGifOpenFileName(path, &err);
    cr_assert_not_null(g);
    cr_assert_eq(DGifSlurp(g), GIF_OK);
    cr_expect_eq(g->ImageCount, 4);
    cr_expect_eq(g->SWidth, W);
    cr_expect_eq(g->SHeight, H);
    GraphicsControlBlock gcb;
    cr_assert_eq(DGifSavedExtensionToGCB(g, 3, &gcb), GIF_OK);
    cr_expect_eq(gcb.DelayTime, 20, "5 frames a second: 20 hundredths each, not %d", gcb.DelayTime);
    /* the first frame as an image surface, for cells_match */
    const SavedImage *im = &g->SavedImages[0];
    const ColorMapObject *map = im->ImageDesc.ColorMap ? im->ImageDesc.ColorMap : g->SColorMap;
    cr_assert_not_null(map);
    cairo_surface_t *s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, W, H);
    unsigned char *d = cairo_image_surface_get_data(s);
    const int stride = cairo_image_surface_get_stride(s);
    for (int y = 0; y < H; y++)
        for (int xx = 0; xx < W; xx++) {
            const GifColorType c = map->Colors[im->RasterBits[y * W + xx]];
            ((uint32_t *)(void *)(d + y * stride))[xx] = (uint32_t)c.Red << 16 | (uint32_t)c.Green << 8 | c.Blue;
        }
    cairo_surface_mark_dirty(s);
    cells_match(s, 1, "GIF");
    cairo_surface_destroy(s);
    DGifCloseFile(g, &err);
}

Test(export, full_disk_leaves_nothing)
{
    rs_export_opts o = {RS_FORMAT_PDF, RS_EXPORT_ALL, 640, 360, 1, 1, NULL, 0};
    rs_export *x;
    rs_error e;
    rs_status st = rs_export_open(&x, &o, "/dev/full", &e);
    cr_assert_eq(st, RS_OK, "%s", e.msg);
    for (int i = 0; i < 3 && st == RS_OK; i++)
        st = rs_export_page(x, &f.view, NULL, &e);
    if (st == RS_OK)
        st = rs_export_close(x, &e);
    else
        rs_export_discard(x);
    cr_expect_eq(st, RS_ERR_IO);
    cr_expect_str_eq(e.msg, "cannot write: No space left on device");
}

/* A caption (a lesson's narration) is text on the page, below the panels,
 * wrapped and made smaller until it fits: all of a long one can be read
 * back from the PDF. */
Test(export, a_caption_is_text_below_the_panels)
{
    if (!have("pdftotext"))
        cr_skip_test("pdftotext (poppler-utils) is missing");
    rs_export_opts o = {RS_FORMAT_PDF, RS_EXPORT_ALL, 1280, 720, 1, 1, "caption", 0};
    char path[128], long_text[2048] = "";
    snprintf(path, sizeof path, "%s/c.pdf", dir);
    for (int i = 0; i < 30; i++)
        snprintf(long_text + strlen(long_text), sizeof long_text - strlen(long_text),
                 "Sentence %d of the narration &amp; its words. ", i + 1);
    rs_export *x;
    rs_error e;
    cr_assert_eq(rs_export_open(&x, &o, path, &e), RS_OK, "%s", e.msg);
    cr_assert_eq(rs_export_page(x, &f.view, "The ray V = VV0 + (x+½)·DXTF", &e), RS_OK);
    cr_assert_eq(rs_export_page(x, &f.view, long_text, &e), RS_OK);
    cr_assert_eq(rs_export_close(x, &e), RS_OK, "%s", e.msg);
    char cmd[640];
    snprintf(cmd, sizeof cmd,
             "pdftotext -f 1 -l 1 '%s' - | grep -q 'The ray V = VV0 + (x+½)·DXTF' && "
             "pdftotext -f 2 -l 2 -raw '%s' - | tr '\\n' ' ' | grep -q 'Sentence 30 of the narration & its'",
             path, path);
    cr_expect_eq(system(cmd), 0, "%s", cmd);
}
