/*
 * redraw.c — draw: the window drawn again only where it changed since the
 * frame before.
 *
 * A panel is drawn from a few inputs: its rectangle, the theme, the language
 * and the type size, the step the loop is at, and the view's fields of its
 * own (the schematic's orbit, the picture's zoom and pan, the equations'
 * scroll, the pointer while it is over the panel). Each frame keeps a key of
 * every panel's inputs; the next frame draws again only the panels whose key
 * changed, each under a clip to its rectangle, onto the surface that still
 * holds the last frame. The picture goes further: when only the scan moved,
 * only the rows of cells written or unwritten since, and the old and new
 * current-pixel outlines, are drawn again (rs_image_damage), so a step costs
 * a few cells, not the whole picture. A new window size, the key help, the
 * quit question, a narration or a maximised panel changing redraws it all.
 *
 * Clips are widened to whole device pixels, so that no edge of a clip is
 * blended into what was there: each pixel inside gets what a full redraw
 * gives it, but for the last bit of rounding of a gradient or an
 * antialiased edge (a few levels in 255; tests/draw/test_redraw.c compares
 * the two frame by frame).
 */
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "draw/layout.h"
#include "draw/text.h"

/* FNV-1a, 64 bits: a key of bytes, good enough to tell inputs apart. */
static uint64_t mix(uint64_t h, const void *p, size_t n)
{
    const unsigned char *b = p;
    for (size_t i = 0; i < n; i++)
        h = (h ^ b[i]) * 0x100000001b3ull;
    return h;
}
static uint64_t mix_d(uint64_t h, double d) { return mix(h, &d, sizeof d); }
static uint64_t mix_i(uint64_t h, long long i) { return mix(h, &i, sizeof i); }
static uint64_t mix_s(uint64_t h, const char *s) { return s ? mix(h, s, strlen(s) + 1) : mix_i(h, -1); }

/* What the panels show of the snapshot s that a step may leave alone: the
 * scene it is of, the frame's length, the reading, the formula and the
 * precision; with `step`, where the loop is and the effects too. */
static uint64_t snap_key(uint64_t h, const rs_snap *s, int step)
{
    h = mix_i(h, s->scene != NULL);
    if (!s->scene)
        return h;
    h = mix(h, &s->scene->file, sizeof s->scene->file); /* a scene loaded anew is named anew */
    h = mix_i(h, s->scene->nobjects);
    h = mix_i(h, s->precision);
    h = mix_i(h, s->total);
    h = mix_i(h, s->scene->cam.reading.errata);
    h = mix_i(h, s->scene->cam.reading.stepping);
    h = mix_i(h, s->formula);
    if (step) {
        h = mix_i(h, s->pos);
        h = mix_i(h, s->fx);
        h = mix_i(h, s->scene->effects);
    }
    return h;
}

/* What every panel is drawn from: the view, less the fields only some
 * panels read (keyed by those panels below), and where the loop is. The
 * view is hashed whole, so that a field added to it later, which no panel
 * key names yet, redraws every panel rather than none. */
static uint64_t common_key(const rs_view *v, int step)
{
    rs_view c;
    memcpy(&c, v, sizeof c); /* with its padding, which rs_view_init zeroed */
    c.hover = 0;
    c.mouse_x = c.mouse_y = 0;
    c.yaw = c.pitch = c.distance = 0;
    c.preset = RS_PRESET_BEHIND;
    c.zoom = c.pan_x = c.pan_y = 0;
    c.eq_scroll = 0;
    c.eq_expand = 0;
    c.show_boxes = 0;
    c.highlight = 0;
    c.frame_ms = 0;
    c.cost_percent = 0; /* the cost map's count moving on: the picture's alone */
    c.note = NULL;
    c.show_help = c.confirm_quit = 0;
    c.maximized = 0;
    c.narration = NULL;
    uint64_t h = mix(0xcbf29ce484222325ull, &c, sizeof c);
    return step ? snap_key(h, rs_view_snap(v), 1) : h;
}

static uint64_t rect_key(uint64_t h, rs_rect r)
{
    return mix_d(mix_d(mix_d(mix_d(h, r.x), r.y), r.w), r.h);
}

/* The pointer, for a panel that shows a tooltip under it: only while it is
 * over r, so that moving it elsewhere leaves the panel alone. */
static uint64_t pointer_key(uint64_t h, const rs_view *v, rs_rect r)
{
    const int over = v->hover && v->mouse_x >= r.x && v->mouse_y >= r.y && v->mouse_x < r.x + r.w &&
                     v->mouse_y < r.y + r.h;
    if (!over)
        return mix_i(h, -1);
    return mix_d(mix_d(h, v->mouse_x), v->mouse_y);
}

/* The picture's key without the scan's progress: the common inputs but the
 * step, and its frame, zoom, pan, breakpoints and the pointer. */
static uint64_t picture_key(const rs_view *v, rs_rect r)
{
    uint64_t h = rect_key(common_key(v, 0), r); /* the loop's position is the progress */
    h = snap_key(h, rs_view_snap(v), 0);
    h = mix_d(mix_d(mix_d(h, v->zoom), v->pan_x), v->pan_y);
    h = mix_i(h, v->cost_percent);
    const int nbreak = v->break_xy && v->nbreak ? *v->nbreak : 0;
    h = mix_i(h, nbreak);
    if (nbreak > 0)
        h = mix(h, v->break_xy, 2 * sizeof *v->break_xy * (size_t)nbreak);
    return pointer_key(h, v, r);
}

/* Panel p's key: the common inputs, its rectangle and its own fields. */
static uint64_t panel_key(const rs_view *v, int p, rs_rect r, uint64_t common)
{
    uint64_t h = rect_key(mix_i(common, p), r);
    switch (p) {
    case RS_PANEL_IMAGE:
        h = mix_i(h, (long long)picture_key(v, r));
        break;
    case RS_PANEL_SCHEMATIC:
        h = mix_d(mix_d(mix_d(h, v->yaw), v->pitch), v->distance);
        h = mix_i(mix_i(h, v->highlight), v->show_boxes);
        break;
    case RS_PANEL_EQUATIONS:
        h = mix_d(mix_i(h, v->eq_expand), v->eq_scroll);
        h = pointer_key(h, v, r);
        break;
    case RS_PANEL_STATUS: {
        char text[512];
        rs_status_text(v, text, sizeof text);
        h = mix_s(h, text);
        break;
    }
    default: /* the code panel: the common inputs alone */
        break;
    }
    return h;
}

/* What covers every panel or moves them all: the size, what is drawn over
 * the panels, and the maximised panel. */
static uint64_t window_key(const rs_view *v, double w, double h)
{
    uint64_t k = mix_d(mix_d(0x9e3779b97f4a7c15ull, w), h);
    k = mix_i(k, v->theme);
    k = mix_d(k, v->font_scale);
    k = mix_d(k, v->device_scale);
    k = mix_i(k, v->maximized);
    k = mix_i(k, v->show_help);
    k = mix_i(k, v->confirm_quit);
    /* a prediction's conceal set changes what several panels show */
    k = mix_i(mix_i(k, (int)v->conceal.panels), (int)v->conceal.status);
    for (int i = 0; i < v->conceal.n && i < RS_CONCEAL_NAMES; i++)
        k = mix_s(k, v->conceal.names[i]);
    k = mix_i(k, (int)v->hide); /* a lesson's view{hide = ...} */
    return mix_s(k, v->narration);
}

void rs_redraw_reset(rs_redraw *m) { m->valid = 0; }

/* r widened by a unit (the frame's hairline and the outlines stroked on the
 * edge) and out to whole device pixels. */
static rs_rect device_aligned(rs_rect r, double ds)
{
    const double x0 = floor((r.x - 1.5) * ds) / ds, y0 = floor((r.y - 1.5) * ds) / ds;
    const double x1 = ceil((r.x + r.w + 1.5) * ds) / ds, y1 = ceil((r.y + r.h + 1.5) * ds) / ds;
    return (rs_rect){x0, y0, x1 - x0, y1 - y0};
}

/* Appends r to the n rectangles of out (max); past max, the last grows to
 * hold it. */
static int add_rect(rs_rect *out, int n, int max, rs_rect r)
{
    if (max <= 0)
        return n + 1;
    if (n < max) {
        out[n] = r;
        return n + 1;
    }
    rs_rect *u = &out[max - 1];
    const double x0 = fmin(u->x, r.x), y0 = fmin(u->y, r.y);
    const double x1 = fmax(u->x + u->w, r.x + r.w), y1 = fmax(u->y + u->h, r.y + r.h);
    *u = (rs_rect){x0, y0, x1 - x0, y1 - y0};
    return n;
}

static void (*const draw_panel[RS_PANEL_COUNT])(cairo_t *, rs_rect, const rs_view *) = {
    [RS_PANEL_IMAGE] = rs_draw_image,
    [RS_PANEL_SCHEMATIC] = rs_draw_schematic,
    [RS_PANEL_CODE] = rs_draw_code,
    [RS_PANEL_EQUATIONS] = rs_draw_equations,
    [RS_PANEL_STATUS] = rs_draw_status,
};

/* Draws panel p as rs_draw_window does, but only inside the n rectangles
 * clip (device-aligned): the window's background there, then the panel. */
static void redraw_in(cairo_t *cr, const rs_view *v, int p, rs_rect r, const rs_rect *clip, int n)
{
    cairo_save(cr);
    for (int i = 0; i < n; i++)
        cairo_rectangle(cr, clip[i].x, clip[i].y, clip[i].w, clip[i].h);
    cairo_clip(cr);
    rs_theme_rgb(cr, rs_theme_get(v->theme)->bg);
    cairo_paint(cr);
    cairo_save(cr);
    if (v->conceal.panels & (1u << p))
        rs_draw_concealed(cr, r, v);
    else
        draw_panel[p](cr, r, v);
    cairo_restore(cr);
    cairo_restore(cr);
}

int rs_draw_window_changes(cairo_t *cr, double w, double h, const rs_view *view, rs_redraw *m, rs_rect *out,
                           int max)
{
    rs_view snapped = rs_view_snapped(view);
    snapped.window_em = rs_text_em_of_window(w, h); /* as rs_draw_window sizes the text */
    const rs_view *v = &snapped;
    const double ds = v->device_scale > 0 ? v->device_scale : 1;
    const double ph = h - rs_narration_height(cr, w, h, v);
    const uint64_t whole = window_key(v, w, h), common = common_key(v, 1);
    rs_rect r[RS_PANEL_COUNT];
    uint64_t key[RS_PANEL_COUNT];
    for (int p = 0; p < RS_PANEL_COUNT; p++) {
        r[p] = rs_layout_view_panel(v, w, ph, p);
        key[p] = panel_key(v, p, r[p], common);
    }
    const rs_snap *s = rs_view_snap(v);
    long long written = s->scene ? s->written_pixels : 0;
    int cx = -1, cy = -1;
    if (s->scene)
        rs_snap_current(s, &cx, &cy);
    const uint64_t picture = picture_key(v, r[RS_PANEL_IMAGE]);
    int n = 0;
    /* Anything over the panels is drawn whole, every frame. */
    const int overlay = v->show_help || v->confirm_quit;
    if (!m->valid || m->window != whole || m->w != w || m->h != h || overlay) {
        rs_draw_window(cr, w, h, v);
        n = add_rect(out, 0, max, (rs_rect){0, 0, w, h});
    } else {
        for (int p = 0; p < RS_PANEL_COUNT; p++) {
            if (key[p] == m->panel[p] || r[p].w <= 0 || r[p].h <= 0)
                continue;
            rs_rect clip[RS_IMAGE_DAMAGE_MAX];
            int nc = 0;
            if (p == RS_PANEL_IMAGE && picture == m->picture)
                nc = rs_image_damage(v, r[p], m->written, m->cx, m->cy, clip, RS_IMAGE_DAMAGE_MAX);
            if (nc <= 0) {
                clip[0] = r[p];
                nc = 1;
            }
            for (int i = 0; i < nc; i++) {
                clip[i] = device_aligned(clip[i], ds);
                n = add_rect(out, n, max, clip[i]);
            }
            redraw_in(cr, v, p, r[p], clip, nc);
        }
    }
    m->valid = 1;
    m->w = w;
    m->h = h;
    m->window = whole;
    memcpy(m->panel, key, sizeof key);
    m->picture = picture;
    m->written = written;
    m->cx = cx;
    m->cy = cy;
    return n;
}
