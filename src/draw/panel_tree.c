/*
 * panel_tree.c — draw: "why this colour?", the current pixel's ray tree
 * (core/tree.h): each ray, indented by its depth and marked in its kind's
 * colour, line style and letter (V, L, R, T), with the terms it adds and
 * each one's share of the pixel, then the sum in linear light, the clipping
 * and the sRGB encoding as the last step.
 *
 * The rows are laid out by rs_tree_rows from the rectangle and the view
 * alone, so that a click (rs_tree_pick, app/mouse.c) finds the row drawn
 * under the pointer without a cairo_t.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "draw/layout.h"
#include "draw/layout_report.h"
#include "draw/text.h"
#include "draw/tree_text.h"

/* The colour of a ray kind in the tree and the figure, paired with the
 * kind's letter and line style: primary in the current ray's colour, then
 * the Okabe-Ito orange, blue and green (the darker blue on white). */
uint32_t rs_tree_kind_rgb(const rs_view *v, int kind)
{
    const int light = v->theme == RS_THEME_LIGHT;
    switch (kind) {
    case RS_RAY_PRIMARY: return rs_theme_get(v->theme)->role[RS_ROLE_CURRENT].rgb;
    case RS_RAY_SHADOW: return 0xE69F00;
    case RS_RAY_REFLECTION: return light ? 0x0072B2 : 0x56B4E9;
    default: return 0x009E73;
    }
}

static const char kind_letter[RS_RAY_KIND_COUNT] = {'V', 'L', 'R', 'T'};

/* The line height and the top of the rows of the panel drawn in r. */
static void metrics(rs_rect r, const rs_view *v, rs_rect *in, double *px, double *lh)
{
    *in = rs_panel_content(r, v);
    *px = rs_text_body(r, v);
    *lh = *px * 1.38;
}

/* Lines under the rows: the sum, the value, the clipping, the encoding. */
static int foot_lines(const rs_tree *t)
{
    return (t->samples > 1) + 2 + (t->linear ? 3 : 0);
}

int rs_tree_rows(rs_rect r, const rs_view *v, rs_tree_row *rows, int max, int *more)
{
    const rs_snap *s = rs_view_snap(v);
    const rs_tree *t = s && s->scene ? s->tree : NULL;
    *more = 0;
    if (!t || t->x < 0)
        return 0;
    rs_rect in;
    double px, lh;
    metrics(r, v, &in, &px, &lh);
    const int room = (int)((in.h - px * 0.6) / lh) - foot_lines(t) - 1; /* a line between */
    int n = 0;
    /* all the rays and their terms, else without the terms shown as 0.0 %,
     * else the rays alone, and what fits of them */
    for (int terms = 2; terms >= 0; terms--) {
        n = 0;
        /* a line kept for the "more" note only when the rays alone do not fit */
        const int fit = terms > 0 ? room : room - 1;
        int want = 0;
        for (int i = 0; i < t->nnodes; i++) {
            want++;
            if (n < max && n < fit)
                rows[n++] = (rs_tree_row){i, -1};
            for (int k = 0; terms && k < t->nodes[i].nterms; k++) {
                const int m = t->nodes[i].first_term + k;
                if (terms == 1 && t->terms[m].tenths == 0)
                    continue;
                want++;
                if (n < max && n < fit)
                    rows[n++] = (rs_tree_row){i, m};
            }
        }
        *more = want - n;
        if (*more == 0)
            break;
    }
    return n;
}

/* The top of row i. */
static double row_y(rs_rect in, double px, double lh, int i)
{
    return in.y + px * 0.3 + i * lh;
}

int rs_tree_pick(rs_rect r, const rs_view *v, double x, double y)
{
    rs_tree_row rows[RS_TREE_NODES];
    int more;
    const int n = rs_tree_rows(r, v, rows, RS_TREE_NODES, &more);
    rs_rect in;
    double px, lh;
    metrics(r, v, &in, &px, &lh);
    if (x < in.x || x > in.x + in.w)
        return -1;
    for (int i = 0; i < n; i++)
        if (y >= row_y(in, px, lh, i) && y < row_y(in, px, lh, i + 1))
            return rows[i].node;
    return -1;
}

/* Text at (x, y) in colour rgb, right-aligned to x if right, ending in an
 * ellipsis past maxw (> 0): never over the column beside it. Returns its width. */
static double put(cairo_t *cr, double x, double y, double px, rs_font f, uint32_t rgb,
                  const char *markup, int right, double maxw)
{
    PangoLayout *lay = rs_text_layout(cr, f, px, markup, 1);
    if (!lay)
        return 0;
    if (maxw > 0) {
        pango_layout_set_width(lay, (int)(maxw * PANGO_SCALE));
        pango_layout_set_ellipsize(lay, PANGO_ELLIPSIZE_END);
    }
    double w, h;
    rs_text_extent(lay, &w, &h);
    rs_theme_rgb(cr, rgb);
    cairo_move_to(cr, right ? x - w : x, y);
    rs_text_show(cr, lay);
    if (maxw > 0) { /* the layout is shared: leave it as the next caller expects */
        pango_layout_set_width(lay, -1);
        pango_layout_set_ellipsize(lay, PANGO_ELLIPSIZE_NONE);
    }
    return w;
}

/* The width of markup in font f at px. */
static double width_of(cairo_t *cr, rs_font f, double px, const char *markup)
{
    double w = 0, h;
    PangoLayout *lay = rs_text_layout(cr, f, px, markup, 1);
    if (lay)
        rs_text_extent(lay, &w, &h);
    return w;
}

/* The kind's mark: a short stroke in its colour and dashes, and its letter. */
static void kind_mark(cairo_t *cr, const rs_view *v, int kind, double x, double y, double px)
{
    static const double dash[RS_RAY_KIND_COUNT][4] = {{0}, {1.5, 2.5}, {7, 3}, {7, 2.5, 1.5, 2.5}};
    static const int ndash[RS_RAY_KIND_COUNT] = {0, 2, 2, 4};
    const double lw = fmax(1.5, px * 0.14);
    double d[4];
    for (int k = 0; k < ndash[kind]; k++)
        d[k] = dash[kind][k] * lw * 0.6;
    rs_theme_rgb(cr, rs_tree_kind_rgb(v, kind));
    cairo_set_line_width(cr, lw);
    cairo_set_dash(cr, d, ndash[kind], 0);
    cairo_move_to(cr, x, y + px * 0.62);
    cairo_line_to(cr, x + px * 1.6, y + px * 0.62);
    cairo_stroke(cr);
    cairo_set_dash(cr, NULL, 0, 0);
    char m[32];
    snprintf(m, sizeof m, "<b>%c</b>", kind_letter[kind]);
    put(cr, x + px * 1.8, y, px, RS_FONT_SANS, rs_tree_kind_rgb(v, kind), m, 0, 0);
}

/* The columns of a row: the label from x to label_end, the value
 * right-aligned to value_end (none if value_end is 0), the share to right. */
typedef struct columns {
    double value_end, right, gap;
} columns;

/* One row: label at x (in colour rgb), value and share (plain text). */
static void row(cairo_t *cr, const columns *c, double x, double y, double px, uint32_t rgb,
                const char *label, const char *value, const char *share, int bold, int strike)
{
    char m[400], e[320];
    double w = 0;
    if (share) {
        rs_text_escape(share, e, sizeof e);
        snprintf(m, sizeof m, bold ? "<b>%s</b>" : "%s", e);
        w = put(cr, c->right, y, px, RS_FONT_MONO, rgb, m, 1, 0);
    }
    double end = c->right - w - c->gap;
    if (value && c->value_end > 0) {
        rs_text_escape(value, e, sizeof e);
        snprintf(m, sizeof m, strike ? "<s>%s</s>" : "%s", e);
        const double ve = fmin(end, c->value_end);
        end = ve - put(cr, ve, y, px, RS_FONT_MONO, rgb, m, 1, 0) - c->gap;
    }
    rs_text_escape(label, e, sizeof e);
    put(cr, x, y, px, RS_FONT_SANS, rgb, e, 0, fmax(end - x, px * 2));
}

void rs_draw_tree(cairo_t *cr, rs_rect r, const rs_view *v)
{
    const rs_theme *th = rs_theme_get(v->theme);
    char title[160];
    snprintf(title, sizeof title, "%s", RS_TR(v, "Why this colour?"));
    const rs_snap *s = rs_view_snap(v);
    const rs_tree *t = s && s->scene ? s->tree : NULL;
    if (t && t->x >= 0) {
        char at[96];
        snprintf(at, sizeof at, RS_TR(v, "pixel (%d, %d)"), t->x, t->y);
        snprintf(title + strlen(title), sizeof title - strlen(title), "   %s", at);
    }
    rs_rect in = rs_panel_frame(cr, r, v, title);
    const double px = rs_text_body(r, v), lh = px * 1.38;
    cairo_save(cr);
    cairo_rectangle(cr, in.x, in.y, in.w, in.h);
    cairo_clip(cr);
    if (!t || t->x < 0) {
        char m[160];
        rs_text_escape(RS_TR(v, "No pixel yet: step into the scan to see its ray tree."), m, sizeof m);
        put(cr, in.x + px * 0.4, in.y + px * 0.3, px, RS_FONT_SANS, th->muted, m, 0, in.w - px * 0.8);
        cairo_restore(cr);
        return;
    }
    rs_tree_row rows[RS_TREE_NODES];
    int more;
    const int n = rs_tree_rows(r, v, rows, RS_TREE_NODES, &more);
    /* the values' column where the panel has room for it beside the labels */
    columns c = {0, in.x + in.w - px * 0.4, px * 0.8};
    const double share_w = width_of(cr, RS_FONT_MONO, px, "<b>100.0 %</b>");
    const double value_w = width_of(cr, RS_FONT_MONO, px, "(0.0000, 0.0000, 0.0000)");
    if (in.w - share_w - value_w - 2 * c.gap > in.w * 0.4)
        c.value_end = c.right - share_w - c.gap;
    char buf[192], val[96], sh[48];
    /* while the pixel is being stepped: the ray last cast is lit, those to come are muted */
    const long long within = s->pos - t->begin;
    const int stepping = within >= 0 && within < t->steps;
    int now = -1;
    for (int i = 0; stepping && i < t->nnodes; i++)
        if (t->nodes[i].at < within)
            now = i;
    for (int i = 0; i < n; i++) {
        const double y = row_y(in, px, lh, i);
        const rs_tree_node *o = &t->nodes[rows[i].node];
        const double x0 = in.x + px * (0.4 + 1.2 * o->depth);
        if (rows[i].term < 0) {
            const int ahead = stepping && o->at >= within;
            if (rows[i].node == now) {
                rs_theme_rgb(cr, th->hl_bg);
                cairo_rectangle(cr, in.x, y - px * 0.1, in.w, lh);
                cairo_fill(cr);
            }
            kind_mark(cr, v, o->kind, x0, y, px);
            rs_tree_node_text(t, rows[i].node, v->lang, buf, sizeof buf);
            rs_tree_share_text(o->tenths, v->lang, sh, sizeof sh);
            row(cr, &c, x0 + px * 3.0, y, px, ahead ? th->muted : th->fg, buf, NULL, sh, 1, 0);
            continue;
        }
        const rs_tree_term *tm = &t->terms[rows[i].term];
        rs_tree_term_text(tm, v->lang, buf, sizeof buf);
        rs_tree_rgb_text(tm->rgb, 4, v->lang, val, sizeof val);
        rs_tree_share_text(tm->tenths, v->lang, sh, sizeof sh);
        char removed[96];
        if (tm->removed)
            snprintf(removed, sizeof removed, RS_TR(v, "removed %s"), sh);
        row(cr, &c, x0 + px * 3.0, y, px, th->muted, buf, val, tm->removed ? removed : sh, 0,
            tm->removed);
    }
    double y = row_y(in, px, lh, n);
    if (more > 0) {
        snprintf(buf, sizeof buf, RS_NTR(v, "… %d more row", "… %d more rows", more), more);
        row(cr, &c, in.x + px * 0.4, y, px, th->muted, buf, NULL, NULL, 0, 0);
    } else if (t->truncated) { /* the core kept RS_TREE_NODES rays: the sum is short of the value */
        row(cr, &c, in.x + px * 0.4, y, px, th->muted,
            RS_TR(v, "(more rays than the tree keeps: the rest are left out)"), NULL, NULL, 0, 0);
    }
    /* the sum, at the foot: always shown, the values right-aligned */
    y = fmax(y + lh, in.y + in.h - px * 0.3 - foot_lines(t) * lh);
    rs_theme_rgb(cr, th->border);
    cairo_set_line_width(cr, 1.0 / (v->device_scale > 0 ? v->device_scale : 1));
    cairo_move_to(cr, in.x + px * 0.3, y - px * 0.15);
    cairo_line_to(cr, in.x + in.w - px * 0.3, y - px * 0.15);
    cairo_stroke(cr);
    columns f = {c.right, c.right, c.gap}; /* the foot's values where the shares are */
    const double lx = in.x + px * 0.4;
    char num[48];
    if (t->samples > 1) {
        snprintf(val, sizeof val, "× 1/%d", t->samples);
        row(cr, &f, lx, y, px, th->fg, RS_TR(v, "antialiasing: each sample's terms averaged"), val, NULL, 0, 0);
        y += lh;
    }
    rs_tree_share_text(t->Y > 0 ? 1000 : -1, v->lang, sh, sizeof sh);
    rs_tree_rgb_text(t->sum, 4, v->lang, val, sizeof val);
    snprintf(buf, sizeof buf, "%s = %s", val, sh);
    row(cr, &f, lx, y, px, th->fg,
        t->linear ? RS_TR(v, "Σ terms, linear") : RS_TR(v, "Σ terms, as written"),
        buf, NULL, 0, 0);
    y += lh;
    rs_tree_num_text(t->Y, 4, v->lang, num, sizeof num);
    rs_tree_rgb_text(t->value, 4, v->lang, val, sizeof val);
    snprintf(buf, sizeof buf, "%s, Y = %s", val, num);
    row(cr, &f, lx + px * 1.6, y, px, th->fg, RS_TR(v, "the pixel's value"), buf, NULL, 0, 0);
    /* the pixel itself, a swatch before its value */
    const double sw = px * 1.1;
    rs_theme_rgb(cr, t->color);
    cairo_rectangle(cr, lx, y + px * 0.15, sw, sw);
    cairo_fill_preserve(cr);
    rs_theme_rgb(cr, th->border);
    cairo_stroke(cr);
    y += lh;
    if (t->linear) {
        rs_tree_rgb_text(t->clipped, 4, v->lang, val, sizeof val);
        row(cr, &f, lx, y, px, th->fg, RS_TR(v, "clipped to 0..1"), val, NULL, 0, 0);
        y += lh;
        rs_tree_rgb_text(t->encoded, 4, v->lang, val, sizeof val);
        snprintf(buf, sizeof buf, "%s = #%06x", val, (unsigned)t->color);
        row(cr, &f, lx, y, px, th->fg, RS_TR(v, "encoded to sRGB"), buf, NULL, 0, 0);
        y += lh;
        char enc[48];
        rs_tree_num_text(t->Y_encoded, 4, v->lang, enc, sizeof enc);
        snprintf(buf, sizeof buf, "%s → %s", num, enc);
        row(cr, &f, lx, y, px, th->fg, RS_TR(v, "Y encoded: how bright"), buf, NULL, 0, 0);
    }
    cairo_restore(cr);
}
