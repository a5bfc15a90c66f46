/*
 * layout.c — draw: the whole window (four panels and the status bar), panel
 * frames, tooltips, the key-help overlay and the view's own state.
 *
 * Layout on a landscape window: the picture over the code on the left, the
 * 3D schematic in the middle, the largest panel, and the equations on the
 * right, the schematic and the equations at full height; a portrait or
 * square window gets a 2×2 grid instead. The status bar runs along the
 * bottom.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "draw/layout.h"
#include "draw/layout_report.h"
#include "draw/student.h"
#include "draw/text.h"

/* ---- view state -------------------------------------------------------------- */

void rs_view_init(rs_view *v)
{
    memset(v, 0, sizeof *v);
    v->theme = RS_THEME_DARK;
    v->lang = RS_LANG_EN;
    v->font_scale = 1;
    v->device_scale = 1;
    v->zoom = 1;
    v->pan_x = v->pan_y = -1;
    v->frame_ms = -1;
    v->maximized = -1;
    rs_view_preset(v, RS_PRESET_BEHIND);
}

/* The default view (RS_PRESET_BEHIND) looks over the observer's shoulder
 * from well aside and above, a three-quarter view: the line of sight VV
 * runs across the panel, so Po, the virtual screen and the objects lie
 * apart along it, as in the lecture's drawing, while the screen still
 * shows its face (its width foreshortened by cos(yaw), its height by
 * cos(pitch)). Straight from behind they would all fall on the middle of
 * an orthographic view. */
void rs_view_preset(rs_view *v, int preset)
{
    static const struct { double yaw, pitch; } p[RS_PRESET_COUNT] = {
        [RS_PRESET_BEHIND] = {-0.9, 0.6},
        [RS_PRESET_SIDE] = {-RS_DRAW_PI / 2, 0},
        [RS_PRESET_TOP] = {0, RS_DRAW_PI / 2},
    };
    if (preset < 0 || preset >= RS_PRESET_COUNT)
        preset = RS_PRESET_BEHIND;
    v->preset = (rs_preset)preset;
    v->yaw = p[preset].yaw;
    v->pitch = p[preset].pitch;
    v->distance = 1;
}

void rs_view_font_step(rs_view *v, int dir)
{
    double s = dir > 0 ? v->font_scale * RS_FONT_SCALE_STEP
             : dir < 0 ? v->font_scale / RS_FONT_SCALE_STEP : 1;
    v->font_scale = fmax(RS_FONT_SCALE_MIN, fmin(RS_FONT_SCALE_MAX, s));
}

/* v clamped to lo..hi, or def if it is not a number. */
static double within(double v, double lo, double hi, double def)
{
    return isnan(v) ? def : v < lo ? lo : v > hi ? hi : v;
}

void rs_view_clamp(rs_view *v)
{
    v->zoom = within(v->zoom, RS_ZOOM_MIN, RS_ZOOM_MAX, 1);
    v->distance = within(v->distance, RS_DISTANCE_MIN, RS_DISTANCE_MAX, 1);
    v->font_scale = within(v->font_scale, RS_FONT_SCALE_MIN, RS_FONT_SCALE_MAX, 1);
    v->pitch = within(v->pitch, -RS_DRAW_PI / 2, RS_DRAW_PI / 2, 0);
    v->yaw = isfinite(v->yaw) ? fmod(v->yaw, 2 * RS_DRAW_PI) : 0;
    v->eq_scroll = within(v->eq_scroll, -RS_EQ_MAX_LINES, RS_EQ_MAX_LINES, 0);
    /* pan: an image pixel, or < 0 for the picture's centre */
    const rs_snap_scene *sc = rs_view_snap(v)->scene;
    const double w = sc ? sc->cam.Tx : 0, h = sc ? sc->cam.Ty : 0;
    if (!(v->pan_x >= 0 && v->pan_y >= 0)) /* NaN too */
        v->pan_x = v->pan_y = -1;
    else if (sc) {
        v->pan_x = fmin(v->pan_x, w);
        v->pan_y = fmin(v->pan_y, h);
    }
}

/* ---- progress of the current pixel -------------------------------------------- */

rs_progress rs_progress_of(const rs_snap *s)
{
    rs_progress none = {-1, -1, 0, 0, 0, 0};
    return s && s->scene ? s->progress : none;
}

/* ---- window layout ------------------------------------------------------------ */

static double status_height(double h) { return fmax(24, fmin(56, h / 24)); }

/* The status bar's text size in a w × h window at font scale fs: half the
 * bar, grown with the font scale up to 1.3 times, and never under the body
 * text's size (rs_text_body), which the bar grows to hold. */
static double status_px(double w, double h, double fs)
{
    fs = fs > 0 ? fs : 1;
    return fmax(status_height(h) * 0.5 * fmin(fs, 1.3), rs_text_em_of_window(w, h) * fs * 0.82);
}

/* The panels of a w × h window whose status bar is sb high. */
static rs_rect panel_at(double w, double h, double sb, int panel)
{
    const double g = fmax(4, fmin(w, h) / 160); /* gap between panels */
    const double top = g, bottom = h - sb - g, H = bottom - top;
    rs_rect r = {0, 0, 0, 0};
    if (panel == RS_PANEL_STATUS) {
        r.x = 0; r.y = h - sb; r.w = w; r.h = sb;
        return r;
    }
    if (w >= 1.2 * h) {
        /* Three columns: the picture over the code, the schematic, the
         * equations. A panel's text size follows its width (rs_text_em:
         * about 30 em across), so the code column and the equations keep
         * the width their lines need and the schematic takes the rest; the
         * code needs only its lines, so the picture takes the top of its
         * column. */
        const double W = w - 4 * g;
        const double a = W * 0.30, c = W * 0.31, b = W - a - c;
        const double pic = fmin(a * 0.82, (H - g) * 0.40);
        switch (panel) {
        case RS_PANEL_IMAGE: r = (rs_rect){g, top, a, pic}; break;
        case RS_PANEL_CODE: r = (rs_rect){g, top + pic + g, a, H - pic - g}; break;
        case RS_PANEL_SCHEMATIC: r = (rs_rect){2 * g + a, top, b, H}; break;
        case RS_PANEL_EQUATIONS: r = (rs_rect){3 * g + a + b, top, c, H}; break;
        default: break;
        }
    } else {
        const double cw = (w - 3 * g) / 2, ch = (H - g) / 2;
        switch (panel) {
        case RS_PANEL_IMAGE: r = (rs_rect){g, top, cw, ch}; break;
        case RS_PANEL_SCHEMATIC: r = (rs_rect){2 * g + cw, top, cw, ch}; break;
        case RS_PANEL_CODE: r = (rs_rect){g, top + ch + g, cw, ch}; break;
        case RS_PANEL_EQUATIONS: r = (rs_rect){2 * g + cw, top + ch + g, cw, ch}; break;
        default: break;
        }
    }
    return r;
}

rs_rect rs_layout_panel(double w, double h, int panel) { return panel_at(w, h, status_height(h), panel); }

/* The status bar's height for view v: taller when a larger font needs it. */
static double view_status_height(const rs_view *v, double w, double h)
{
    return fmax(status_height(h), status_px(w, h, v ? v->font_scale : 1) * 1.9);
}

int rs_layout_hit(double w, double h, double mx, double my)
{
    for (int p = 0; p < RS_PANEL_COUNT; p++) {
        rs_rect r = rs_layout_panel(w, h, p);
        if (mx >= r.x && mx < r.x + r.w && my >= r.y && my < r.y + r.h)
            return p;
    }
    return -1;
}

rs_rect rs_layout_view_panel(const rs_view *v, double w, double h, int panel)
{
    const int m = v ? v->maximized : -1;
    const double sb = view_status_height(v, w, h);
    if (m < 0 || m >= RS_PANEL_STATUS || panel == RS_PANEL_STATUS)
        return panel_at(w, h, sb, panel);
    if (panel != m)
        return (rs_rect){0, 0, 0, 0};
    const double g = fmax(4, fmin(w, h) / 160);
    return (rs_rect){g, g, w - 2 * g, h - sb - 2 * g};
}

int rs_layout_view_hit(const rs_view *v, double w, double h, double mx, double my)
{
    for (int p = 0; p < RS_PANEL_COUNT; p++) {
        rs_rect r = rs_layout_view_panel(v, w, h, p);
        if (mx >= r.x && mx < r.x + r.w && my >= r.y && my < r.y + r.h)
            return p;
    }
    return -1;
}

/* ---- frames and tooltips -------------------------------------------------------- */

static void rounded(cairo_t *cr, double x, double y, double w, double h, double rad)
{
    rad = fmin(rad, fmin(w, h) / 2);
    cairo_new_sub_path(cr);
    cairo_arc(cr, x + w - rad, y + rad, rad, -RS_DRAW_PI / 2, 0);
    cairo_arc(cr, x + w - rad, y + h - rad, rad, 0, RS_DRAW_PI / 2);
    cairo_arc(cr, x + rad, y + h - rad, rad, RS_DRAW_PI / 2, RS_DRAW_PI);
    cairo_arc(cr, x + rad, y + rad, rad, RS_DRAW_PI, 1.5 * RS_DRAW_PI);
    cairo_close_path(cr);
}

/* The title strip is 1.55 em high; the content keeps 0.3 em off the frame.
 * The em is the window's, so that every panel's title is the same size. */
rs_rect rs_panel_content(rs_rect r, const rs_view *v)
{
    if (v->figure)
        return r;
    double em = rs_text_window_em(r, v), th = em * 1.55;
    rs_rect in = {r.x + em * 0.3, r.y + th + em * 0.2, r.w - em * 0.6, r.h - th - em * 0.4};
    if (in.w < 0)
        in.w = 0;
    if (in.h < 0)
        in.h = 0;
    return in;
}

rs_rect rs_panel_frame(cairo_t *cr, rs_rect r, const rs_view *v, const char *title)
{
    if (v->figure) /* a figure for a slide: the slide is its card */
        return rs_panel_content(r, v);
    const rs_theme *t = rs_theme_get(v->theme);
    double em = rs_text_window_em(r, v);
    double th = em * 1.55;
    rounded(cr, r.x, r.y, r.w, r.h, em * 0.3);
    rs_theme_rgb(cr, t->panel);
    cairo_fill_preserve(cr);
    rs_theme_rgb(cr, t->border);
    cairo_set_line_width(cr, 1.0 / (v->device_scale > 0 ? v->device_scale : 1));
    cairo_set_dash(cr, NULL, 0, 0);
    cairo_stroke(cr);
    cairo_save(cr);
    cairo_rectangle(cr, r.x, r.y, r.w, th);
    cairo_clip(cr);
    char m[512];
    snprintf(m, sizeof m, "<b>%s</b>", title ? title : "");
    /* A long title (Portuguese, large text) is set smaller, down to the
     * body text's size, and past that ends in an ellipsis: never cut, never
     * smaller than the text under it. */
    const double room = r.w - em * 0.9, body = rs_text_body(r, v);
    double px = em * 0.95, tw;
    rs_text_extent(rs_text_layout(cr, RS_FONT_SANS, px, m, 1), &tw, NULL);
    if (tw > room && tw > 0)
        px = fmax(body, px * room / tw);
    /* a title's detail, after three spaces or a dash ("Physical screen   Tx
     * × Ty = 16 × 12", "Scan loop — fixed"), goes first: the status bar
     * says it too */
    const char *detail = title ? strstr(title, "   ") : NULL;
    if (!detail && title)
        detail = strstr(title, " — ");
    rs_text_extent(rs_text_layout(cr, RS_FONT_SANS, px, m, 1), &tw, NULL);
    if (detail && tw > room + 0.01) {
        snprintf(m, sizeof m, "<b>%.*s</b>", (int)(detail - title), title);
        px = em * 0.95;
        rs_text_extent(rs_text_layout(cr, RS_FONT_SANS, px, m, 1), &tw, NULL);
        if (tw > room && tw > 0)
            px = fmax(body, px * room / tw);
    }
    PangoLayout *l = rs_text_layout(cr, RS_FONT_SANS, px, m, 1);
    const rs_text_role was = rs_layout_report_role(cr, RS_TEXT_TITLE);
    rs_text_extent(l, &tw, NULL);
    if (l && tw > room + 0.01) {
        pango_layout_set_width(l, (int)(fmax(room, px * 4) * PANGO_SCALE));
        pango_layout_set_ellipsize(l, PANGO_ELLIPSIZE_END);
    }
    if (l) {
        rs_theme_rgb(cr, t->title);
        cairo_move_to(cr, r.x + em * 0.6, r.y + em * 0.25 + (em * 0.95 - px) * 0.6);
        rs_text_show(cr, l);
    }
    rs_layout_report_role(cr, was);
    cairo_restore(cr);
    rs_theme_rgb(cr, t->border);
    cairo_move_to(cr, r.x + em * 0.3, r.y + th);
    cairo_line_to(cr, r.x + r.w - em * 0.3, r.y + th);
    cairo_stroke(cr);
    return rs_panel_content(r, v);
}

void rs_draw_tooltip(cairo_t *cr, rs_rect bounds, double x, double y, double em,
                     const rs_view *v, const char *markup)
{
    const rs_theme *t = rs_theme_get(v->theme);
    PangoLayout *l = rs_text_layout(cr, RS_FONT_MONO, em, markup, 1);
    if (!l)
        return;
    double w, h, pad = em * 0.4;
    rs_text_extent(l, &w, &h);
    double bx = x + em, by = y + em;
    if (bx + w + 2 * pad > bounds.x + bounds.w)
        bx = x - em - w - 2 * pad;
    if (by + h + 2 * pad > bounds.y + bounds.h)
        by = y - em - h - 2 * pad;
    bx = fmax(bounds.x, bx);
    by = fmax(bounds.y, by);
    rounded(cr, bx, by, w + 2 * pad, h + 2 * pad, em * 0.3);
    rs_theme_rgb(cr, t->tip_bg);
    cairo_fill(cr);
    rs_theme_rgb(cr, t->tip_fg);
    cairo_move_to(cr, bx + pad, by + pad);
    rs_text_show(cr, l);
}

/* ---- status bar --------------------------------------------------------------- */

void rs_status_reading(const rs_view *v, const rs_snap *s, char *buf, size_t n)
{
    buf[0] = '\0';
    if (!s->scene)
        return;
    rs_reading r = s->scene->cam.reading;
    /* The switches by the names the UI's language gives them (the options
     * keep theirs: --errata row-reset). */
    static const char *const shown[4] = {
        /* TRANSLATORS: the four switches of the lecture's reading, as the status bar names them */
        N_("row-reset"), N_("upside-down"), N_("square-screen"), N_("corner-rays"),
    };
    /* The first two are slips of the text, the other two readings of it
     * (docs/lecture.md): each group under its own word. A prediction's
     * answer reads "?". */
    const unsigned hide = v->conceal.status;
    char all[200] = "", slips[200] = "", group[2][100] = {"", ""};
    int count[2] = {0, 0};
    for (int i = 0; i < 4; i++)
        if (r.errata & (1u << i)) {
            const int g = i >= 2;
            rs_text_cat(group[g], sizeof group[g], "%s%s", count[g] ? ", " : "", RS_TR(v, shown[i]));
            rs_text_cat(all, sizeof all, "%s%s", all[0] ? ", " : "", RS_TR(v, shown[i]));
            count[g]++;
        }
    if (count[0])
        rs_text_cat(slips, sizeof slips, "%s: %s", RS_NTR(v, "slip", "slips", count[0]), group[0]);
    if (count[1])
        rs_text_cat(slips, sizeof slips, "%s%s: %s", count[0] ? "; " : "",
                    RS_NTR(v, "reading", "readings", count[1]), group[1]);
    if (hide & (1u << RS_STATUS_READING)) {
        rs_text_cat(buf, n, "%s: ?", RS_NTR(v, "reading", "readings", 1));
    } else {
        if (r.errata == RS_SLIP_ALL && r.stepping == RS_STEPPING_INCREMENTAL)
            rs_text_cat(buf, n, "%s (%s)", RS_TR(v, "as written"), all);
        else if (r.errata == 0)
            rs_text_cat(buf, n, "%s", RS_TR(v, "fixed"));
        else
            rs_text_cat(buf, n, "%s", slips);
        rs_text_cat(buf, n, " · %s · %s",
                    r.stepping == RS_STEPPING_DIRECT        ? RS_TR(v, "direct")
                    : r.stepping == RS_STEPPING_INCREMENTAL ? RS_TR(v, "incremental")
                                                            : RS_TR(v, "kahan"),
                    s->formula == RS_FORMULA_STABLE ? RS_TR(v, "stable") : RS_TR(v, "naive"));
    }
    /* the arithmetic: float, double, long or quad (--precision, Shift+P) */
    rs_text_cat(buf, n, " · %s", rs_precision_name(s->precision));
}

void rs_status_text(const rs_view *v, char *buf, size_t n)
{
    buf[0] = '\0';
    const rs_snap *s = rs_view_snap(v);
    if (!s->scene) {
        snprintf(buf, n, "%s", RS_TR(v, "no scene"));
        return;
    }
    rs_status_reading(v, s, buf, n);
    const unsigned hide = v->conceal.status;
    rs_progress p = rs_progress_of(s);
    if (hide & (1u << RS_STATUS_PIXEL))
        rs_text_cat(buf, n, "   %s ?", RS_TR(v, "pixel"));
    else if (p.x >= 0)
        rs_text_cat(buf, n, "   %s (%d, %d)", RS_TR(v, "pixel"), p.x, p.y);
    else if (s->camera == RS_CAM_DATA)
        rs_text_cat(buf, n, "   %s", RS_TR(v, "the lecture's data, before the camera"));
    else if (s->camera < RS_CAM_STEPS)
        rs_text_cat(buf, n, RS_TR(v, "   camera step %d of %d: %s"), s->camera, RS_CAM_STEPS,
                    rs_cam_step_name(s->camera));
    else
        rs_text_cat(buf, n, "   %s", RS_TR(v, "before the first pixel"));
    if (p.x >= 0 || s->camera == RS_CAM_STEPS)
        rs_text_cat(buf, n, " %s %d×%d", RS_TR(v, "of"), s->scene->cam.Tx, s->scene->cam.Ty);
    rs_text_cat(buf, n, "   %s %lld/%lld", RS_TR(v, "step"), s->pos, s->total);
    /* rays by kind: the primary ones, then each kind the scene's effects cast */
    const unsigned fx = s->scene->effects;
    const rs_ray_counts *c = &s->counts;
    rs_text_cat(buf, n, "   %s ", RS_TR(v, "rays"));
    if (hide & (1u << RS_STATUS_RAYS))
        rs_text_cat(buf, n, "?");
    else if (!fx)
        rs_text_cat(buf, n, "%llu", c->primary);
    else
        rs_text_cat(buf, n, RS_NTR(v, "%llu primary", "%llu primary", c->primary), c->primary);
    if (fx & RS_FX_SHADOWS && !(hide & (1u << RS_STATUS_RAYS)))
        rs_text_cat(buf, n, RS_NTR(v, " · %llu shadow", " · %llu shadow", c->shadow), c->shadow);
    if (fx & RS_FX_REFLECTION && !(hide & (1u << RS_STATUS_RAYS)))
        rs_text_cat(buf, n, RS_NTR(v, " · %llu reflection", " · %llu reflection", c->reflection),
                    c->reflection);
    if (fx & RS_FX_REFRACTION && !(hide & (1u << RS_STATUS_RAYS)))
        rs_text_cat(buf, n, RS_NTR(v, " · %llu refraction", " · %llu refraction", c->refraction),
                    c->refraction);
    if (v->frame_ms >= 0)
        rs_text_cat(buf, n, "   %s %.1f ms", RS_TR(v, "frame"), v->frame_ms);
    if (v->note && *v->note)
        rs_text_cat(buf, n, "   %s", v->note);
    if (v->student) {
        const int k = rs_student_pixels(v->student);
        rs_text_cat(buf, n, "   ");
        rs_text_cat(buf, n, RS_NTR(v, "%d pixel differs (D: the next)", "%d pixels differ (D: the next)", k), k);
    }
}

void rs_draw_status(cairo_t *cr, rs_rect r, const rs_view *v)
{
    const rs_theme *t = rs_theme_get(v->theme);
    rs_theme_rgb(cr, t->panel);
    cairo_rectangle(cr, r.x, r.y, r.w, r.h);
    cairo_fill(cr);
    rs_theme_rgb(cr, t->border);
    cairo_set_line_width(cr, 1.0 / (v->device_scale > 0 ? v->device_scale : 1));
    cairo_move_to(cr, r.x, r.y + 0.5);
    cairo_line_to(cr, r.x + r.w, r.y + 0.5);
    cairo_stroke(cr);
    char text[512], esc[768];
    rs_status_text(v, text, sizeof text);
    rs_text_escape(text, esc, sizeof esc);
    /* The hint names a key of the window: a page has none to press. */
    const char *keys = v->page ? "" : RS_TR(v, "? keys");
    /* The bar is as tall as its text needs (view_status_height); a status
     * too long for it is set smaller, down to the body text's size, and
     * past that ends in an ellipsis: never cut, never smaller than the rest. */
    const double fs = v->font_scale > 0 ? v->font_scale : 1, body = rs_text_body(r, v);
    double px = fmin(r.h / 1.9, fmax(r.h * 0.5 * fmin(fs, 1.3), body)), kw, w;
    rs_text_extent(rs_text_layout(cr, RS_FONT_SANS, px, keys, 0), &kw, NULL);
    rs_text_extent(rs_text_layout(cr, RS_FONT_SANS, px, esc, 1), &w, NULL);
    const double room = r.w - kw - px * 2.5;
    if (w > room && w > 0)
        px = fmax(body, px * room / w);
    cairo_save(cr);
    cairo_rectangle(cr, r.x, r.y, r.w, r.h);
    cairo_clip(cr);
    const rs_text_role was = rs_layout_report_role(cr, RS_TEXT_STATUS);
    PangoLayout *l = rs_text_layout(cr, RS_FONT_SANS, px, esc, 1);
    rs_text_extent(l, &w, NULL);
    if (l && w > room + 0.01) {
        pango_layout_set_width(l, (int)(fmax(room, px * 4) * PANGO_SCALE));
        pango_layout_set_ellipsize(l, PANGO_ELLIPSIZE_END);
    }
    if (l) {
        rs_theme_rgb(cr, t->fg);
        cairo_move_to(cr, r.x + px * 0.6, r.y + (r.h - px * 1.2) / 2);
        rs_text_show(cr, l);
    }
    rs_layout_report_role(cr, RS_TEXT_HINT);
    if (*keys)
        rs_text(cr, RS_FONT_SANS, px, r.x + r.w - px * 0.6, r.y + (r.h - px * 1.2) / 2, 1, t->muted, keys);
    rs_layout_report_role(cr, was);
    cairo_restore(cr);
}

/* ---- key help ------------------------------------------------------------------ */

/* The key help's lines drawn at most (the command table has some sixty). */
#define HELP_MAX_LINES 256

/* Width of the widest key text and description at size px. */
static void help_widths(cairo_t *cr, const rs_view *v, double px, double *kw, double *dw)
{
    char m[256], esc[200];
    double w;
    *kw = *dw = 0;
    for (int i = 0; i < v->nhelp; i++) {
        const rs_key_help *k = &v->help[i];
        if (k->keys) {
            rs_text_escape(RS_TR(v, k->keys), esc, sizeof esc);
            snprintf(m, sizeof m, "<b>%s</b>", esc);
            rs_text_extent(rs_text_layout(cr, RS_FONT_SANS, px, m, 1), &w, NULL);
            *kw = fmax(*kw, w);
        }
        rs_text_extent(rs_text_layout(cr, RS_FONT_SANS, px, RS_TR(v, k->what), 0), &w, NULL);
        *dw = fmax(*dw, w);
    }
}

/* The widest the key help goes: two columns, or three when two would
 * leave the window even at the least size. */
#define HELP_MAX_COLS 3

/* The key help laid out in ncol columns, each starting at a topic. */
typedef struct {
    int ncol, start[HELP_MAX_COLS + 1]; /* column k holds lines start[k] to start[k+1] − 1 */
    int balance; /* 1: the columns split where their heights come nearest, not their lines' counts */
    double px, kw, dw, bw, bh;
    double hgt[HELP_MAX_LINES]; /* each line's height, its description wrapped at dw */
} help_plan;

static int help_col(const help_plan *h, int i)
{
    int k = 0;
    while (k + 1 < h->ncol && i >= h->start[k + 1])
        k++;
    return k;
}

/* The box at size h->px: the descriptions' width dw (kw the keys'),
 * wrapped so that the columns fit the window, each line's height, and the
 * box's size bw × bh. */
static void help_box(cairo_t *cr, const rs_view *v, rs_rect r, int count, help_plan *h)
{
    const double px = h->px, lh = px * 1.4;
    h->dw = fmin(h->dw, fmax(px * 6, (r.w * 0.97 - px * 2) / h->ncol - h->kw - px * 3));
    double col_h[HELP_MAX_COLS] = {0};
    for (int i = 0; i < count; i++) {
        double w, hh = 0;
        if (v->help[i].keys) {
            PangoLayout *l = rs_text_layout(cr, RS_FONT_SANS, px, RS_TR(v, v->help[i].what), 0);
            if (l)
                pango_layout_set_width(l, (int)(h->dw * PANGO_SCALE));
            rs_text_extent(l, &w, &hh);
        }
        h->hgt[i] = fmax(lh, hh + px * 0.23);
    }
    if (h->balance) {
        double total = 0, cum = 0;
        for (int i = 0; i < count; i++)
            total += h->hgt[i];
        int k = 1;
        double best = -1;
        for (int i = 0; i < count && k < h->ncol; i++) {
            if (!v->help[i].keys && i > h->start[k - 1]) {
                /* a topic starts at i: the cut nearest k shares of the height */
                const double miss = fabs(cum - total * k / h->ncol);
                if (best < 0 || miss <= best) {
                    best = miss;
                    h->start[k] = i;
                } else {
                    k++;
                    best = -1;
                    i--;
                    continue;
                }
            }
            cum += h->hgt[i];
        }
        for (int j = 1; j < h->ncol; j++)
            h->start[j] = h->start[j] > h->start[j - 1] ? h->start[j] : h->start[j - 1];
    }
    for (int i = 0; i < count; i++)
        col_h[help_col(h, i)] += h->hgt[i];
    double tall = 0;
    for (int k = 0; k < h->ncol; k++)
        tall = fmax(tall, col_h[k]);
    h->bw = h->ncol * (h->kw + h->dw + px * 3) + px * (2 + (h->ncol - 2) * 0.5);
    h->bh = tall + lh * 2.2;
}

/* Plans the key help in ncol columns, split at the topics nearest the
 * equal shares; its size shrinks until the columns fit the width and the
 * box the height, down to the least size (never under the body text's at
 * the default font scale); past that the descriptions wrap. 1 if it fits. */
static int help_plan_in(cairo_t *cr, const rs_view *v, rs_rect r, int count, int ncol, int balance,
                        help_plan *h)
{
    h->ncol = ncol;
    h->balance = balance;
    h->start[0] = 0;
    int rows = 0;
    for (int k = 1; k <= ncol; k++) {
        int at = k == ncol ? count : count * k / ncol;
        at = at > h->start[k - 1] ? at : h->start[k - 1];
        while (at < count && v->help[at].keys)
            at++;
        h->start[k] = at;
        rows = rows > at - h->start[k - 1] ? rows : at - h->start[k - 1];
    }
    const double least = rs_text_em_of_window(r.w, r.h) * 0.82;
    h->px = fmax(least, fmin(r.h / (rows + 3.5) / 1.4, r.w / 80) * (v->font_scale > 0 ? fmin(v->font_scale, 1.5) : 1));
    for (;;) {
        help_widths(cr, v, h->px, &h->kw, &h->dw);
        if (ncol * (h->kw + h->dw + h->px * 3) + h->px * 2 > r.w * 0.97 && h->px * 0.92 >= least) {
            h->px *= 0.92;
            continue;
        }
        help_box(cr, v, r, count, h);
        if (h->bh <= r.h)
            return 1;
        if (h->px * 0.92 < least)
            return 0;
        h->px *= 0.92;
    }
}

/* The overlay: the view's key-help lines in two columns (three if two
 * cannot fit), each starting at a topic. */
void rs_draw_help(cairo_t *cr, rs_rect r, const rs_view *v)
{
    const rs_theme *t = rs_theme_get(v->theme);
    rs_theme_rgba(cr, t->bg, 0.75);
    cairo_rectangle(cr, r.x, r.y, r.w, r.h);
    cairo_fill(cr);
    const int count = v->nhelp < HELP_MAX_LINES ? v->nhelp : HELP_MAX_LINES;
    /* two columns of equal counts; else of equal heights; else three; else
     * the shortest of these */
    static const int tries[][2] = {{2, 0}, {2, 1}, {3, 1}};
    help_plan plan, least;
    int fits = 0;
    for (size_t i = 0; i < sizeof tries / sizeof tries[0] && !fits; i++) {
        fits = help_plan_in(cr, v, r, count, tries[i][0], tries[i][1], &plan);
        if (i == 0 || plan.bh < least.bh)
            least = plan;
    }
    if (!fits)
        plan = least;
    const double px = plan.px, kw = plan.kw, dw = plan.dw, bw = plan.bw, bh = plan.bh;
    const double lh = px * 1.4, colw = kw + dw + px * 3;
    double bx = r.x + (r.w - bw) / 2, by = r.y + (r.h - bh) / 2;
    rounded(cr, bx, by, bw, bh, px * 0.5);
    rs_theme_rgb(cr, t->panel);
    cairo_fill_preserve(cr);
    rs_theme_stroke_style(cr, t, RS_ROLE_VV, 1);
    cairo_stroke(cr);
    char m[256], esc[200];
    snprintf(m, sizeof m, "<b>%s</b>", RS_TR(v, "Keys"));
    const rs_text_role was = rs_layout_report_role(cr, RS_TEXT_TITLE);
    rs_text(cr, RS_FONT_SANS, px * 1.15, bx + px, by + px * 0.4, 0, t->title, m);
    double y_of[HELP_MAX_COLS];
    for (int k = 0; k < HELP_MAX_COLS; k++)
        y_of[k] = by + lh * 1.6;
    for (int i = 0; i < count; i++) {
        const rs_key_help *k = &v->help[i];
        const int col = help_col(&plan, i);
        const double x = bx + px + col * (colw + px * 0.5), y = y_of[col];
        y_of[col] += plan.hgt[i];
        rs_text_escape(RS_TR(v, k->what), esc, sizeof esc);
        if (!k->keys) {
            snprintf(m, sizeof m, "<b>%s</b>", esc);
            rs_layout_report_role(cr, RS_TEXT_TITLE);
            rs_text(cr, RS_FONT_SANS, px, x, y, 0, t->title, m);
            continue;
        }
        char ke[200];
        rs_text_escape(RS_TR(v, k->keys), ke, sizeof ke);
        snprintf(m, sizeof m, "<b>%s</b>", ke);
        rs_layout_report_role(cr, RS_TEXT_BODY);
        rs_text(cr, RS_FONT_SANS, px, x + px, y, 0, t->role[RS_ROLE_CURRENT].rgb, m);
        PangoLayout *l = rs_text_layout(cr, RS_FONT_SANS, px, esc, 1);
        if (l) {
            pango_layout_set_width(l, (int)(dw * PANGO_SCALE));
            rs_theme_rgb(cr, t->fg);
            cairo_move_to(cr, x + px * 2 + kw, y);
            rs_text_show(cr, l);
        }
    }
    rs_layout_report_role(cr, was);
}

/* A one-line question in a box at the middle of r, over everything. */
void rs_draw_question(cairo_t *cr, rs_rect r, const rs_view *v, const char *question)
{
    const rs_theme *t = rs_theme_get(v->theme);
    char esc[512];
    rs_text_escape(question, esc, sizeof esc);
    double px = fmax(12, fmin(r.h / 24, r.w / 40)) * (v->font_scale > 0 ? fmin(v->font_scale, 1.5) : 1), tw, th;
    rs_text_extent(rs_text_layout(cr, RS_FONT_SANS, px, esc, 1), &tw, &th);
    if (tw > r.w * 0.9) {
        px *= r.w * 0.9 / tw;
        rs_text_extent(rs_text_layout(cr, RS_FONT_SANS, px, esc, 1), &tw, &th);
    }
    const double bw = tw + px * 2, bh = th + px * 1.4, bx = r.x + (r.w - bw) / 2, by = r.y + (r.h - bh) / 2;
    rounded(cr, bx, by, bw, bh, px * 0.5);
    rs_theme_rgb(cr, t->panel);
    cairo_fill_preserve(cr);
    rs_theme_stroke_style(cr, t, RS_ROLE_CURRENT, 2);
    cairo_stroke(cr);
    rs_text(cr, RS_FONT_SANS, px, bx + px, by + px * 0.7, 0, t->fg, esc);
}

/* ---- the window ------------------------------------------------------------------ */

void rs_draw_window(cairo_t *cr, double w, double h, const rs_view *view)
{
    rs_view snapped = rs_view_snapped(view);
    snapped.window_em = rs_text_em_of_window(w, h);
    const rs_view *v = &snapped;
    const rs_theme *t = rs_theme_get(v->theme);
    cairo_save(cr);
    rs_theme_rgb(cr, t->bg);
    cairo_rectangle(cr, 0, 0, w, h);
    cairo_fill(cr);
    static void (*const draw[RS_PANEL_COUNT])(cairo_t *, rs_rect, const rs_view *) = {
        [RS_PANEL_IMAGE] = rs_draw_image,
        [RS_PANEL_SCHEMATIC] = rs_draw_schematic,
        [RS_PANEL_CODE] = rs_draw_code,
        [RS_PANEL_EQUATIONS] = rs_draw_equations,
        [RS_PANEL_STATUS] = rs_draw_status,
    };
    const double ph = h - rs_narration_height(cr, w, h, v); /* the panels' height */
    for (int p = 0; p < RS_PANEL_COUNT; p++) {
        const rs_rect r = rs_layout_view_panel(v, w, ph, p);
        if (r.w <= 0 || r.h <= 0)
            continue;
        cairo_save(cr);
        rs_layout_report_panel(cr, rs_layout_panel_name(p), r);
        if (v->conceal.panels & (1u << p))
            rs_draw_concealed(cr, r, v);
        else
            draw[p](cr, r, v);
        cairo_restore(cr);
    }
    rs_draw_narration(cr, w, h, v);
    if (v->confirm_quit) {
        rs_layout_report_panel(cr, "question", (rs_rect){0, 0, w, h});
        rs_draw_question(cr, (rs_rect){0, 0, w, h}, v,
                         RS_TR(v, "Quit raystep? Esc again quits; any other key stays."));
    }
    if (v->show_help) {
        rs_layout_report_panel(cr, "help", (rs_rect){0, 0, w, h});
        rs_draw_help(cr, (rs_rect){0, 0, w, h}, v);
    }
    cairo_restore(cr);
}
