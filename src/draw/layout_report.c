/*
 * layout_report.c — draw: the layout report's recorder, attached to a cairo_t
 * as user data, and its JSON (docs/layout-report.md).
 *
 * Boxes are measured where the drawing happens, through cairo's transform in
 * force (cairo_user_to_device on the four corners), so a page scaled for a
 * sharper PNG reports its boxes in that PNG's pixels, and a panel that
 * translates or scales before it draws needs to say nothing about it.
 */
#include "draw/layout_report.h"

#include <jansson.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "draw/file.h"
#include "draw/layout.h"

typedef struct box {
    double x, y, w, h;
} box;

typedef struct rec_text {
    int panel;
    char *text;
    box b;
    double px;
    rs_text_role role;
} rec_text;

typedef struct rec_mark {
    int panel;
    rs_mark_kind kind;
    box b;
    int label;  /* index into texts, −1: none */
    int parted; /* 1: told by its parts (rs_layout_report_parted) */
} rec_mark;

typedef struct rec_part {
    int mark;
    box b;
} rec_part;

typedef struct rec_panel {
    char name[32];
    box b;
} rec_panel;

struct rs_layout_report {
    double w, h;
    rec_panel *panels;
    int npanels, cpanels;
    rec_text *texts;
    int ntexts, ctexts;
    rec_mark *marks;
    int nmarks, cmarks;
    rec_part *parts; /* the marks' parts, in the order added */
    int nparts, cparts;
    int panel;         /* the current panel, −1 before the first */
    rs_text_role role; /* the role of the texts shown next */
    int open;          /* 1 while a mark is begun */
    int have;          /* 1 once the open mark has a box */
    rs_mark_kind kind; /* the open mark's kind */
    double x0, y0, x1, y1; /* its device box so far */
    int failed;        /* out of memory: the report is incomplete */
};

static const cairo_user_data_key_t report_key;

static rs_layout_report *of(cairo_t *cr) { return cairo_get_user_data(cr, &report_key); }

/* Grows *p (of *cap elements of size sz) to hold one more; 0 out of memory. */
static int grow(void **p, int *cap, int n, size_t sz)
{
    if (n < *cap)
        return 1;
    const int c = *cap ? *cap * 2 : 32;
    void *q = realloc(*p, (size_t)c * sz);
    if (!q)
        return 0;
    *p = q;
    *cap = c;
    return 1;
}

rs_layout_report *rs_layout_report_new(double w, double h)
{
    rs_layout_report *r = calloc(1, sizeof *r);
    if (r) {
        r->w = w;
        r->h = h;
        r->panel = -1;
    }
    return r;
}

void rs_layout_report_free(rs_layout_report *r)
{
    if (!r)
        return;
    for (int i = 0; i < r->ntexts; i++)
        free(r->texts[i].text);
    free(r->texts);
    free(r->marks);
    free(r->parts);
    free(r->panels);
    free(r);
}

void rs_layout_report_attach(cairo_t *cr, rs_layout_report *r) { cairo_set_user_data(cr, &report_key, r, NULL); }

const char *rs_layout_panel_name(int panel)
{
    static const char *const names[RS_PANEL_COUNT] = {
        [RS_PANEL_IMAGE] = "image", [RS_PANEL_SCHEMATIC] = "schematic", [RS_PANEL_CODE] = "code",
        [RS_PANEL_EQUATIONS] = "equations", [RS_PANEL_STATUS] = "status"};
    return panel >= 0 && panel < RS_PANEL_COUNT ? names[panel] : "?";
}

/* The device box of the user rectangle x0..x1 × y0..y1: the bounds of its
 * four corners, so a rotation or a shear is covered too. */
static box device_box(cairo_t *cr, double x0, double y0, double x1, double y1)
{
    double xs[4] = {x0, x1, x1, x0}, ys[4] = {y0, y0, y1, y1};
    double lx = INFINITY, ly = INFINITY, hx = -INFINITY, hy = -INFINITY;
    for (int i = 0; i < 4; i++) {
        cairo_user_to_device(cr, &xs[i], &ys[i]);
        lx = fmin(lx, xs[i]), ly = fmin(ly, ys[i]), hx = fmax(hx, xs[i]), hy = fmax(hy, ys[i]);
    }
    return (box){lx, ly, hx - lx, hy - ly};
}

void rs_layout_report_panel(cairo_t *cr, const char *name, rs_rect rect)
{
    rs_layout_report *r = of(cr);
    if (!r)
        return;
    const box b = device_box(cr, rect.x, rect.y, rect.x + rect.w, rect.y + rect.h);
    for (int i = 0; i < r->npanels; i++)
        if (strcmp(r->panels[i].name, name) == 0) {
            r->panels[i].b = b;
            r->panel = i;
            return;
        }
    if (!grow((void **)&r->panels, &r->cpanels, r->npanels, sizeof *r->panels)) {
        r->failed = 1;
        return;
    }
    rec_panel *p = &r->panels[r->npanels];
    snprintf(p->name, sizeof p->name, "%s", name);
    p->b = b;
    r->panel = r->npanels++;
}

rs_text_role rs_layout_report_role(cairo_t *cr, rs_text_role role)
{
    rs_layout_report *r = of(cr);
    if (!r)
        return RS_TEXT_BODY;
    const rs_text_role was = r->role;
    r->role = role;
    return was;
}

/* The scale cairo's transform applies to lengths: the square root of its
 * determinant, which is the scale itself for the uniform scales drawn here. */
static double ctm_scale(cairo_t *cr)
{
    cairo_matrix_t m;
    cairo_get_matrix(cr, &m);
    return sqrt(fabs(m.xx * m.yy - m.xy * m.yx));
}

void rs_layout_report_text(cairo_t *cr, PangoLayout *l)
{
    rs_layout_report *r = of(cr);
    if (!r || !l || !cairo_has_current_point(cr))
        return;
    PangoRectangle ink;
    pango_layout_get_extents(l, &ink, NULL);
    if (ink.width <= 0 || ink.height <= 0)
        return; /* spaces only: no ink to place */
    double x, y, cx0, cy0, cx1, cy1;
    cairo_get_current_point(cr, &x, &y);
    const double ix = x + (double)ink.x / PANGO_SCALE, iy = y + (double)ink.y / PANGO_SCALE;
    const double iw = (double)ink.width / PANGO_SCALE, ih = (double)ink.height / PANGO_SCALE;
    cairo_clip_extents(cr, &cx0, &cy0, &cx1, &cy1);
    if (ix >= cx1 || iy >= cy1 || ix + iw <= cx0 || iy + ih <= cy0)
        return; /* wholly clipped away: nothing of it is drawn */
    if (!grow((void **)&r->texts, &r->ctexts, r->ntexts, sizeof *r->texts)) {
        r->failed = 1;
        return;
    }
    const PangoFontDescription *fd = pango_layout_get_font_description(l);
    const double size = fd ? (double)pango_font_description_get_size(fd) / PANGO_SCALE : 0;
    rec_text *t = &r->texts[r->ntexts];
    t->text = strdup(pango_layout_get_text(l)); /* markup parsed: the text as shown */
    if (!t->text) {
        r->failed = 1;
        return;
    }
    t->panel = r->panel;
    t->b = device_box(cr, ix, iy, ix + iw, iy + ih);
    t->px = size * ctm_scale(cr);
    t->role = r->role;
    r->ntexts++;
}

double rs_layout_report_smallest(const rs_layout_report *r)
{
    double px = 0;
    for (int i = 0; i < r->ntexts; i++)
        if (r->texts[i].px > 0 && (px == 0 || r->texts[i].px < px))
            px = r->texts[i].px;
    return px;
}

int rs_layout_report_last_text(cairo_t *cr)
{
    rs_layout_report *r = of(cr);
    return r ? r->ntexts - 1 : -1;
}

void rs_layout_report_begin(cairo_t *cr, rs_mark_kind kind)
{
    rs_layout_report *r = of(cr);
    if (!r)
        return;
    r->open = 1;
    r->have = 0;
    r->kind = kind;
}

void rs_layout_report_path(cairo_t *cr, int fill)
{
    rs_layout_report *r = of(cr);
    if (!r || !r->open)
        return;
    double x0, y0, x1, y1, cx0, cy0, cx1, cy1;
    if (fill)
        cairo_fill_extents(cr, &x0, &y0, &x1, &y1);
    else
        cairo_stroke_extents(cr, &x0, &y0, &x1, &y1);
    /* what shows of it: the part inside the clip */
    cairo_clip_extents(cr, &cx0, &cy0, &cx1, &cy1);
    x0 = fmax(x0, cx0), y0 = fmax(y0, cy0), x1 = fmin(x1, cx1), y1 = fmin(y1, cy1);
    if (!(x1 > x0 || y1 > y0) || x1 < x0 || y1 < y0)
        return; /* an empty path, or one the clip hides */
    const box b = device_box(cr, x0, y0, x1, y1);
    if (!r->have) {
        r->x0 = b.x, r->y0 = b.y, r->x1 = b.x + b.w, r->y1 = b.y + b.h;
        r->have = 1;
        return;
    }
    r->x0 = fmin(r->x0, b.x), r->y0 = fmin(r->y0, b.y);
    r->x1 = fmax(r->x1, b.x + b.w), r->y1 = fmax(r->y1, b.y + b.h);
}

int rs_layout_report_end(cairo_t *cr)
{
    rs_layout_report *r = of(cr);
    if (!r || !r->open)
        return -1;
    r->open = 0;
    if (!r->have)
        return -1;
    if (!grow((void **)&r->marks, &r->cmarks, r->nmarks, sizeof *r->marks)) {
        r->failed = 1;
        return -1;
    }
    r->marks[r->nmarks] = (rec_mark){r->panel, r->kind, {r->x0, r->y0, r->x1 - r->x0, r->y1 - r->y0}, -1, 0};
    return r->nmarks++;
}

void rs_layout_report_part(cairo_t *cr, int mark, double x0, double y0, double x1, double y1)
{
    rs_layout_report *r = of(cr);
    if (!r || mark < 0 || mark >= r->nmarks)
        return;
    const box m = r->marks[mark].b, d = device_box(cr, x0, y0, x1, y1);
    const double lx = fmax(d.x, m.x), ly = fmax(d.y, m.y);
    const double hx = fmin(d.x + d.w, m.x + m.w), hy = fmin(d.y + d.h, m.y + m.h);
    if (!(hx > lx && hy > ly))
        return;
    if (!grow((void **)&r->parts, &r->cparts, r->nparts, sizeof *r->parts)) {
        r->failed = 1;
        return;
    }
    r->parts[r->nparts++] = (rec_part){mark, {lx, ly, hx - lx, hy - ly}};
}

void rs_layout_report_parted(cairo_t *cr, int mark)
{
    rs_layout_report *r = of(cr);
    if (r && mark >= 0 && mark < r->nmarks)
        r->marks[mark].parted = 1;
}

void rs_layout_report_link(cairo_t *cr, int mark, int text)
{
    rs_layout_report *r = of(cr);
    if (r && mark >= 0 && mark < r->nmarks && text >= 0 && text < r->ntexts && r->marks[mark].label < 0)
        r->marks[mark].label = text;
}

/* ---- JSON ------------------------------------------------------------------------ */

/* A length in device pixels, to a hundredth: finer is noise of the rasteriser. */
static json_t *num(double v) { return json_real(round(v * 100) / 100); }

static json_t *box_json(box b)
{
    json_t *a = json_array();
    json_array_append_new(a, num(b.x));
    json_array_append_new(a, num(b.y));
    json_array_append_new(a, num(b.w));
    json_array_append_new(a, num(b.h));
    return a;
}

static json_t *panel_json(const rs_layout_report *r, int p)
{
    return p >= 0 && p < r->npanels ? json_string(r->panels[p].name) : json_null();
}

int rs_layout_report_texts(const rs_layout_report *r) { return r ? r->ntexts : 0; }

const char *rs_layout_report_text_at(const rs_layout_report *r, int i)
{
    return r && i >= 0 && i < r->ntexts ? r->texts[i].text : "";
}

const char *rs_layout_report_text_panel(const rs_layout_report *r, int i)
{
    const int p = r && i >= 0 && i < r->ntexts ? r->texts[i].panel : -1;
    return p >= 0 && p < r->npanels ? r->panels[p].name : "";
}

/* The report as one JSON object, or NULL out of memory. */
static json_t *report_json(const rs_layout_report *r)
{
    static const char *const roles[RS_TEXT_ROLES] = {"body", "title", "label", "hint", "status"};
    static const char *const kinds[RS_MARK_KINDS] = {"disc", "arrow", "line", "point", "grid", "caption"};
    json_t *size = json_array(), *panels = json_array(), *texts = json_array(), *marks = json_array();
    json_array_append_new(size, num(r->w));
    json_array_append_new(size, num(r->h));
    for (int i = 0; i < r->npanels; i++)
        json_array_append_new(panels, json_pack("{s:s, s:o}", "name", r->panels[i].name, "box",
                                                box_json(r->panels[i].b)));
    for (int i = 0; i < r->ntexts; i++) {
        const rec_text *t = &r->texts[i];
        json_array_append_new(texts, json_pack("{s:o, s:s, s:o, s:o, s:s}", "panel", panel_json(r, t->panel),
                                               "text", t->text, "box", box_json(t->b), "px", num(t->px),
                                               "role", roles[t->role]));
    }
    for (int i = 0, p = 0; i < r->nmarks; i++) {
        const rec_mark *m = &r->marks[i];
        json_t *o = json_pack("{s:o, s:s, s:o, s:o}", "panel", panel_json(r, m->panel), "kind", kinds[m->kind],
                              "box", box_json(m->b), "label", m->label >= 0 ? json_integer(m->label) : json_null());
        /* parts are added mark by mark, after the mark they belong to */
        json_t *parts = m->parted ? json_array() : NULL;
        for (; p < r->nparts && r->parts[p].mark <= i; p++)
            if (r->parts[p].mark == i) {
                if (!parts)
                    parts = json_array();
                json_array_append_new(parts, box_json(r->parts[p].b));
            }
        if (o && parts)
            json_object_set_new(o, "parts", parts);
        json_array_append_new(marks, o);
    }
    json_t *o = json_pack("{s:o, s:o, s:o, s:o}", "size", size, "panels", panels, "texts", texts, "marks", marks);
    return o && json_array_size(texts) == (size_t)r->ntexts && json_array_size(marks) == (size_t)r->nmarks ? o
                                                                                                         : NULL;
}

rs_status rs_layout_report_save(const rs_layout_report *r, rs_file *f, rs_error *e)
{
    json_t *o = r->failed ? NULL : report_json(r);
    char *text = o ? json_dumps(o, JSON_INDENT(1) | JSON_PRESERVE_ORDER | JSON_REAL_PRECISION(12)) : NULL;
    json_decref(o);
    cairo_status_t cs = text ? rs_file_write(f, (const unsigned char *)text, (unsigned)strlen(text))
                             : CAIRO_STATUS_NO_MEMORY;
    if (cs == CAIRO_STATUS_SUCCESS)
        cs = rs_file_write(f, (const unsigned char *)"\n", 1);
    free(text);
    return rs_file_finish(f, cs, e);
}

rs_status rs_layout_report_write(const rs_layout_report *r, const char *path, int force, rs_error *e)
{
    rs_file f;
    rs_status st = rs_file_open(&f, path, force, e);
    if (st == RS_OK)
        st = rs_layout_report_save(r, &f, e);
    if (st == RS_OK)
        st = rs_file_commit(&f, e);
    return st;
}

rs_status rs_layout_report_drawn(const char *path, double w, double h, double device_scale,
                                 void (*draw)(cairo_t *cr, double w, double h, void *ctx), void *ctx,
                                 rs_error *e)
{
    const double ds = device_scale > 0 ? device_scale : 1;
    const int pw = (int)ceil(w * ds), ph = (int)ceil(h * ds);
    /* an image surface as the window's, so that text is hinted and laid out as there */
    cairo_surface_t *s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, pw, ph);
    cairo_t *cr = cairo_create(s);
    rs_layout_report *r = rs_layout_report_new(pw, ph);
    rs_status st;
    if (!r || cairo_status(cr) != CAIRO_STATUS_SUCCESS) {
        st = rs_error_set(e, RS_ERR_NOMEM, path, 0, 0, "cannot write: out of memory");
    } else {
        cairo_scale(cr, ds, ds);
        rs_layout_report_attach(cr, r);
        draw(cr, w, h, ctx);
        rs_layout_report_attach(cr, NULL);
        st = rs_layout_report_write(r, path, 0, e);
    }
    rs_layout_report_free(r);
    cairo_destroy(cr);
    cairo_surface_destroy(s);
    return st;
}

static void draw_window(cairo_t *cr, double w, double h, void *v) { rs_draw_window(cr, w, h, v); }

rs_status rs_layout_report_window(const char *path, double w, double h, const rs_view *v, rs_error *e)
{
    return rs_layout_report_drawn(path, w, h, v->device_scale, draw_window, (void *)v, e);
}
