/*
 * test_layout.c — tests/draw: window layout, view state, status bar and key
 * help (layout.c).
 */
#include <string.h>

#include <criterion/criterion.h>

#include "draw/fixture.h"
#include "draw/layout.h"
#include "draw/snap_of.h"
#include "draw/text.h"

static int inside(rs_rect a, double w, double h) { return a.x >= 0 && a.y >= 0 && a.x + a.w <= w && a.y + a.h <= h; }

static int overlap(rs_rect a, rs_rect b)
{
    return a.x < b.x + b.w && b.x < a.x + a.w && a.y < b.y + b.h && b.y < a.y + a.h;
}

static void check_layout(double w, double h)
{
    for (int p = 0; p < RS_PANEL_COUNT; p++) {
        rs_rect a = rs_layout_panel(w, h, p);
        cr_expect(inside(a, w, h), "panel %d inside %g × %g", p, w, h);
        cr_expect(a.w > 0 && a.h > 0);
        for (int q = p + 1; q < RS_PANEL_COUNT; q++)
            cr_expect(!overlap(a, rs_layout_panel(w, h, q)), "panels %d and %d overlap", p, q);
        cr_expect_eq(rs_layout_hit(w, h, a.x + a.w / 2, a.y + a.h / 2), p);
    }
    rs_rect s = rs_layout_panel(w, h, RS_PANEL_STATUS);
    cr_expect_eq(s.y + s.h, h, "the status bar runs along the bottom");
    cr_expect_eq(s.w, w);
}

Test(layout, panels_tile_the_window)
{
    check_layout(1280, 720);
    check_layout(1920, 1080);
    check_layout(800, 800); /* square: the 2 × 2 grid */
    cr_expect_eq(rs_layout_hit(1280, 720, -5, 10), -1);
}

/* At the classroom's window sizes the picture sits over the code, the
 * schematic is the middle column at full height and the largest panel, and
 * the code and equations columns keep the width their lines need (30 em
 * at the smallest em, 10: 300 units at 1024 × 768). */
Test(layout, the_schematic_is_the_largest_panel)
{
    static const double sizes[][2] = {{1024, 768}, {1280, 720}, {1366, 768}, {1920, 1080}};
    for (size_t k = 0; k < sizeof sizes / sizeof sizes[0]; k++) {
        const double w = sizes[k][0], h = sizes[k][1];
        rs_rect r[RS_PANEL_STATUS];
        for (int p = 0; p < RS_PANEL_STATUS; p++)
            r[p] = rs_layout_panel(w, h, p);
        const rs_rect i = r[RS_PANEL_IMAGE], c = r[RS_PANEL_CODE], s = r[RS_PANEL_SCHEMATIC],
                      e = r[RS_PANEL_EQUATIONS];
        cr_expect(i.x == c.x && i.y < c.y, "%gx%g: the picture over the code", w, h);
        cr_expect(c.x < s.x && s.x < e.x, "%gx%g: then the schematic, then the equations", w, h);
        cr_expect(s.h == e.h && s.h > 0.85 * h, "%gx%g: the schematic at full height", w, h);
        for (int p = 0; p < RS_PANEL_STATUS; p++)
            if (p != RS_PANEL_SCHEMATIC)
                cr_expect_gt(s.w * s.h, 1.15 * r[p].w * r[p].h, "%gx%g: the schematic larger than panel %d", w, h,
                             p);
        cr_expect_geq(c.w, 300, "%gx%g: the code's lines fit", w, h);
        cr_expect_geq(e.w, 300, "%gx%g: the equations' lines fit", w, h);
    }
}

Test(layout, view_defaults_and_steps)
{
    rs_view v;
    rs_view_init(&v);
    cr_expect(v.theme == RS_THEME_DARK && v.lang == RS_LANG_EN && v.font_scale == 1 && v.zoom == 1);
    cr_expect(v.snap == NULL && v.core == NULL && v.fill == NULL && v.dbg == NULL && !v.show_help && v.frame_ms < 0);
    for (int i = 0; i < 50; i++)
        rs_view_font_step(&v, 1);
    cr_expect_eq(v.font_scale, RS_FONT_SCALE_MAX);
    rs_view_font_step(&v, -1);
    cr_expect_lt(v.font_scale, RS_FONT_SCALE_MAX);
    rs_view_font_step(&v, 0);
    cr_expect_eq(v.font_scale, 1);
    rs_view_preset(&v, RS_PRESET_TOP);
    cr_expect(v.preset == RS_PRESET_TOP && v.pitch > 1.5);
    rs_view_preset(&v, 99);
    cr_expect_eq(v.preset, RS_PRESET_BEHIND, "an unknown preset is the first one");
    cr_expect_eq(rs_lang_parse("pt_BR.UTF-8"), RS_LANG_PT);
    cr_expect_eq(rs_lang_parse("en"), RS_LANG_EN);
    cr_expect_eq(rs_lang_parse("fr"), -1);
    cr_expect_eq(rs_lang_parse("english"), -1);
}

Test(layout, status_names_the_reading_and_the_pixel)
{
    fixture f;
    char b[512];
    cr_assert(fixture_load(&f, rs_reading_as_written()));
    rs_stepper_seek(&f.st, rs_stepper_pixel_end(&f.st, 14, 8));
    f.view.frame_ms = 2.25;
    f.view.note = "paused";
    rs_status_text(&f.view, b, sizeof b);
    cr_expect(strstr(b, "as written (row-reset, upside-down, square-screen, corner-rays)"), "%s", b);
    cr_expect(strstr(b, "incremental"));
    cr_expect(strstr(b, "pixel (14, 8) of 16×12"), "%s", b);
    cr_expect(strstr(b, "rays 143"), "8 rows of 16 and 15 more: %s", b);
    cr_expect(strstr(b, "2.2 ms") || strstr(b, "2.3 ms"));
    cr_expect(strstr(b, "paused"));
    f.view.lang = RS_LANG_PT;
    rs_status_text(&f.view, b, sizeof b);
    cr_expect(strstr(b, "como impresso"));
    fixture_free(&f);
    cr_assert(fixture_load(&f, rs_reading_fixed()));
    rs_status_text(&f.view, b, sizeof b);
    cr_expect(strstr(b, "fixed · direct"), "%s", b);
    cr_expect(strstr(b, "before the first pixel"));
    fixture_free(&f);
    /* row-reset and upside-down are slips of the text, square-screen a
     * reading of it (docs/lecture.md): each under its own word */
    rs_reading r = rs_reading_fixed();
    r.errata = RS_SLIP_ROW_RESET | RS_SLIP_UPSIDE_DOWN | RS_SLIP_SQUARE_SCREEN;
    cr_assert(fixture_load(&f, r));
    rs_status_text(&f.view, b, sizeof b);
    cr_expect(strstr(b, "slips: row-reset, upside-down; reading: square-screen · direct"), "%s", b);
    f.view.lang = RS_LANG_PT;
    rs_status_text(&f.view, b, sizeof b);
    cr_expect(strstr(b, "erros: retorno da linha, de cabeça para baixo; leitura: tela quadrada · direto"), "%s", b);
    fixture_free(&f);
}

/* The counts of rays by kind take the singular or plural form the language
 * asks for: Portuguese says "1 primário" but "0 primários" and "2 primários"
 * (only n = 1 is singular), and "de sombra" after any count. */
Test(layout, status_counts_rays_in_the_right_number)
{
    fixture f;
    char b[512];
    cr_assert(fixture_load(&f, rs_reading_fixed()));
    f.scene.effects.on = RS_FX_SHADOWS | RS_FX_REFLECTION;
    f.st.counts.primary = 1, f.st.counts.shadow = 1, f.st.counts.reflection = 0;
    rs_status_text(&f.view, b, sizeof b);
    cr_expect(strstr(b, "rays 1 primary · 1 shadow · 0 reflection"), "%s", b);
    f.view.lang = RS_LANG_PT;
    rs_status_text(&f.view, b, sizeof b);
    cr_expect(strstr(b, "raios 1 primário · 1 de sombra · 0 de reflexão"), "%s", b);
    f.st.counts.primary = 0;
    rs_status_text(&f.view, b, sizeof b);
    cr_expect(strstr(b, "raios 0 primários · 1 de sombra"), "%s", b);
    f.st.counts.primary = 2, f.st.counts.shadow = 12;
    rs_status_text(&f.view, b, sizeof b);
    cr_expect(strstr(b, "raios 2 primários · 12 de sombra"), "%s", b);
    f.scene.effects.on = 0;
    rs_status_text(&f.view, b, sizeof b);
    cr_expect(strstr(b, "raios 2"), "%s", b);
    cr_expect_null(strstr(b, "primári"), "no kind named without effects: %s", b);
    fixture_free(&f);
}

Test(layout, progress_of_a_pixel)
{
    fixture f;
    cr_assert(fixture_load(&f, rs_reading_fixed()));
    rs_progress p = rs_progress_of(snap_of(&f.st));
    cr_expect(p.x == -1 && !p.built);
    rs_stepper_seek(&f.st, 7 * 20 + 3); /* pixel 20 = (4, 1): V built, objects 0 and 1 tested */
    p = rs_progress_of(snap_of(&f.st));
    cr_expect(p.x == 4 && p.y == 1 && p.built && p.tested == 2 && !p.chosen && !p.written);
    rs_stepper_seek(&f.st, 7 * 21);
    p = rs_progress_of(snap_of(&f.st));
    cr_expect(p.x == 4 && p.tested == 4 && p.chosen && p.written);
    fixture_free(&f);
}

/* At 1024 × 768 the window's em is min(768 / 48, 1024 / 85) = min(16, 12.047)
 * = 12.047; at font scale 2 the body text is 2 · 0.82 · 12.047 = 19.76 and
 * the status bar's text max(32 / 2 · 1.3, 19.76) = 20.8 (its bar is
 * max(24, min(56, 768 / 24)) = 32 at the default font), so the bar grows to
 * 1.9 · 20.8 = 39.52 and the panels end above it. */
Test(layout, the_status_bar_grows_with_the_font)
{
    rs_view v;
    rs_view_init(&v);
    const rs_rect s1 = rs_layout_view_panel(&v, 1024, 768, RS_PANEL_STATUS);
    cr_expect_float_eq(s1.h, 32, 1e-9, "the default font: the bar as it was");
    v.font_scale = 2;
    const rs_rect s2 = rs_layout_view_panel(&v, 1024, 768, RS_PANEL_STATUS);
    cr_expect_float_eq(s2.h, 39.52, 1e-6, "bar %g", s2.h);
    cr_expect_float_eq(s2.y + s2.h, 768, 1e-9);
    for (int p = 0; p < RS_PANEL_STATUS; p++) {
        const rs_rect r = rs_layout_view_panel(&v, 1024, 768, p);
        cr_expect_leq(r.y + r.h, s2.y + 1e-9, "panel %d ends above the bar", p);
        cr_expect_eq(rs_layout_view_hit(&v, 1024, 768, r.x + r.w / 2, r.y + r.h / 2), p);
    }
    cr_expect_float_eq(rs_text_em_of_window(1024, 768), 1024.0 / 85, 1e-12);
    cr_expect_float_eq(rs_text_body((rs_rect){0, 0, 300, 700}, &(rs_view){.window_em = 1024.0 / 85, .font_scale = 2}),
                       2 * 0.82 * 1024 / 85, 1e-9, "the window's em, whatever the panel");
}

/* A prediction's conceal set: the status bar's hidden fields read "?",
 * the others as before, and a hidden panel draws its card, not its text. */
Test(layout, a_concealed_field_reads_a_question_mark)
{
    fixture f;
    char b[512];
    cr_assert(fixture_load(&f, rs_reading_as_written()));
    rs_stepper_seek(&f.st, rs_stepper_pixel_end(&f.st, 14, 8));
    f.view.conceal.status = 1u << RS_STATUS_READING | 1u << RS_STATUS_RAYS;
    rs_status_text(&f.view, b, sizeof b);
    cr_expect(strstr(b, "reading: ?"), "%s", b);
    cr_expect(!strstr(b, "upside-down") && !strstr(b, "incremental"), "the reading is hidden: %s", b);
    cr_expect(strstr(b, "rays ?") && !strstr(b, "143"), "%s", b);
    cr_expect(strstr(b, "pixel (14, 8) of 16×12"), "the pixel is not hidden: %s", b);
    f.view.conceal.status = 1u << RS_STATUS_PIXEL;
    rs_status_text(&f.view, b, sizeof b);
    cr_expect(strstr(b, "pixel ? of 16×12") && strstr(b, "as written"), "%s", b);
    fixture_free(&f);
}

Test(layout, a_name_is_concealed_whole_or_as_the_end_of_a_longer_one)
{
    rs_conceal c = {.n = 2, .names = {"DYTF", "light[0].N·L"}};
    cr_expect(rs_conceals(&c, "DYTF"));
    cr_expect(rs_conceals(&c, "DYTF "), "the code panel's aligned names");
    cr_expect(rs_conceals(&c, "N·L"));
    cr_expect(!rs_conceals(&c, "DXTF"));
    cr_expect(!rs_conceals(&c, "L"), "L is not the end of N·L after a dot");
    cr_expect(!rs_conceals(&c, "TF"));
    cr_expect(!rs_conceals(NULL, "DYTF"));
}
