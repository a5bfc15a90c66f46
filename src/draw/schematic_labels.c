/*
 * schematic_labels.c — draw: the schematic's labels: asked for while the
 * figure is drawn, each with a priority, then placed together where they
 * fit, round by round, the most important first; and the legend under the
 * figure.
 *
 * A label is placed away from the line it names, never over another label,
 * over the ink of a mark it does not name (schematic_ink.c) nor out of the
 * figure; one that finds no room is dropped, so in a crowded view the
 * objects' numbers give way first and the lecture's symbols stay.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "draw/layout_report.h"
#include "draw/schematic_internal.h"
#include "draw/text.h"

/* Asks for a label naming panel point q, preferably on the side away from
 * `from` (so it does not sit on the line it names), with the priority of
 * the symbol it names (prios; any other label gets 1); labels are placed
 * together once everything is drawn (rs_sch_place_labels), round by round.
 * N goes first in its round, before X: X's label changes from "X?" to "X"
 * as the hit is chosen, and N then keeps its place. */
void rs_sch_label(rs_figure *f, pt q, pt from, rs_role role, const char *markup)
{
    static const struct { const char *name; int prio; } prios[] = {
        {"<b>Po</b>", 12}, {"<b>V</b>", 11}, {"<b>X</b>", 10}, {"<b>X</b>?", 10}, {"<b>Pa</b>", 9},
        {"<b>VV</b>", 8}, {"<b>N" "\xE2\x83\x97" "</b>", 13}, {"<b>DXTF", 6}, {"<b>DYTF", 6},
        {"<b>UP</b>", 5}, {"<b>VV0</b>", 4}, {"<b>VV1</b>", 4}, {"<b>DXTV", 6}, {"<b>DYTV", 6},
    };
    if (f->nlab >= RS_SCHEMATIC_MAX_LABELS || !isfinite(q.x) || !isfinite(q.y))
        return; /* a point not a number (an overflowing scene) is named nowhere */
    struct lab *l = &f->lab[f->nlab++];
    l->q = l->seek = q;
    l->from = from;
    l->role = role;
    l->size = 1;
    l->tag = 0;
    l->round = 0;
    l->mark = -1;
    l->prio = 1;
    l->ghost = f->ghosting;
    for (size_t i = 0; i < sizeof prios / sizeof prios[0]; i++)
        if (strncmp(markup, prios[i].name, strlen(prios[i].name)) == 0)
            l->prio = prios[i].prio;
    snprintf(l->markup, sizeof l->markup, "%s", markup);
}

void rs_sch_names(rs_figure *f, int mark)
{
    if (f->nlab > 0)
        f->lab[f->nlab - 1].mark = mark;
}

void rs_sch_seek(rs_figure *f, pt at, pt from)
{
    if (f->nlab > 0 && isfinite(at.x) && isfinite(at.y)) {
        f->lab[f->nlab - 1].seek = at;
        f->lab[f->nlab - 1].from = from;
    }
}

void rs_sch_round(rs_figure *f, int round)
{
    if (f->nlab > 0)
        f->lab[f->nlab - 1].round = round;
}

/* 1 if boxes a and b (x, y, w, h) overlap. */
static int overlap(const rs_label_box *a, const rs_label_box *b)
{
    return a->x < b->x + b->w && b->x < a->x + a->w && a->y < b->y + b->h && b->y < a->y + a->h;
}

/* 1 if box b, widened by gap on every side, meets a label placed before
 * (placed[0..np)): two labels keep at least gap between their boxes, so
 * that "VV" above "DYTF ×50" never touches it. */
static int meets_label(const rs_label_box *b, double gap, const rs_label_box *placed, int np)
{
    const rs_label_box wide = {b->x - gap, b->y - gap, b->w + 2 * gap, b->h + 2 * gap, "", 0};
    for (int j = 0; j < np; j++)
        if (overlap(&wide, &placed[j]))
            return 1;
    return 0;
}

/* 1 if the leader from q to the nearest point e of box b would cross a label
 * placed before: tested as the chain of small boxes it is drawn as. */
static int leader_meets(pt q, pt e, double hw, const rs_label_box *placed, int np)
{
    const double len = hypot(e.x - q.x, e.y - q.y);
    const int n = (int)fmin(256, ceil(len / 4));
    for (int i = 0; i < n; i++) {
        const double t0 = (double)i / n, t1 = (double)(i + 1) / n;
        const double ax = q.x + (e.x - q.x) * t0, ay = q.y + (e.y - q.y) * t0;
        const double bx = q.x + (e.x - q.x) * t1, by = q.y + (e.y - q.y) * t1;
        const rs_label_box s = {fmin(ax, bx) - hw, fmin(ay, by) - hw, fabs(bx - ax) + 2 * hw, fabs(by - ay) + 2 * hw,
                                "", 0};
        if (meets_label(&s, 0, placed, np))
            return 1;
    }
    return 0;
}

/* Rings of candidate places a label tries, nearest first, as multiples of
 * its first distance: far enough out, a point on the virtual screen or in
 * an object's disc is named from outside it. From the second ring on, a
 * leader joins the label to its point, and the rings past the fourth try
 * sixteen directions rather than eight. */
#define RINGS 10
static const double ring_at[RINGS] = {1, 2.1, 3.2, 4.5, 6, 8, 10.5, 13.5, 17, 21};

/* Places the labels of round `round` (schematic_internal.h), the most
 * important first: each at the first of its candidate places (RINGS rings
 * of directions, starting with the one away from `from`, then alternately
 * either side of it) where its box lies inside the figure and meets no
 * label placed before and no ink of a mark other than its own that this
 * round sees, and where its leader, if it needs one, crosses no label. A
 * label with no such place is dropped, never drawn over anything: in a
 * crowded view the least important go first. Since the places depend only
 * on what a round sees, which is the same at every sub-step of a pixel up
 * to that round, a label keeps its place while a pixel is stepped. */
void rs_sch_place_labels(cairo_t *cr, rs_figure *f, int round)
{
    int order[RS_SCHEMATIC_MAX_LABELS], n = 0;
    for (int i = 0; i < f->nlab; i++) /* a figure may leave the lecture's names out */
        if (f->lab[i].round == round && (f->lab[i].tag || !(f->v->hide & RS_HIDE_NAMES)))
            order[n++] = i;
    for (int i = 1; i < n; i++) /* by priority, stable */
        for (int j = i; j > 0 && f->lab[order[j]].prio > f->lab[order[j - 1]].prio; j--) {
            int tmp = order[j];
            order[j] = order[j - 1];
            order[j - 1] = tmp;
        }
    rs_label_box *placed = f->placed;
    const double pad = f->em * 0.2, lead = fmax(1, f->lw * 0.6), gap = f->em * 0.15;
    for (int oi = 0; oi < n; oi++) {
        struct lab *l = &f->lab[order[oi]];
        const double px = fmax(f->em * l->size, f->body);
        double w, h;
        rs_text_extent(rs_text_layout(cr, RS_FONT_SANS, px, l->markup, 1), &w, &h);
        w += 2 * pad;
        const pt c = l->seek; /* the places are looked for around it */
        const int away = hypot(c.x - l->q.x, c.y - l->q.y) > f->em * 0.5; /* then a leader always */
        double dx = c.x - l->from.x, dy = c.y - l->from.y, len = hypot(dx, dy);
        if (!(len >= 1e-6 && isfinite(len))) /* on its point, far away or not a number: above right */
            dx = 1, dy = -1, len = sqrt(2);
        const double a0 = atan2(dy / len, dx / len);
        int done = 0;
        for (int ring = 0; ring < RINGS && !done; ring++)
            for (int k = 0, dirs = ring > 3 ? 16 : 8; k < dirs && !done; k++) {
                /* away from `from` first, then alternately either side of it */
                const int turn = (k + 1) / 2 * (k % 2 ? 1 : -1);
                const double a = a0 + turn * 2 * RS_DRAW_PI / dirs;
                const double off = (l->tag ? f->em * 0.5 : f->em * 0.95) * ring_at[ring];
                /* the box's centre: far enough that its edge, not its centre, is `off` away */
                const double cx = c.x + cos(a) * (off + w * 0.5 * fabs(cos(a)) * (ring > 0 || away));
                const double cy = c.y + sin(a) * (off + h * 0.5 * fabs(sin(a)) * (ring > 0 || away));
                rs_label_box b = {cx - w / 2, cy - h / 2, w, h, "", l->prio};
                if (b.x < f->in.x || b.y < f->in.y || b.x + b.w > f->in.x + f->in.w ||
                    b.y + b.h > f->in.y + f->in.h)
                    continue;
                if (meets_label(&b, gap, placed, f->np) ||
                    rs_sch_ink_hits(f, b.x, b.y, b.x + b.w, b.y + b.h, l->mark, round))
                    continue;
                const pt e = {fmax(b.x, fmin(l->q.x, b.x + b.w)), fmax(b.y, fmin(l->q.y, b.y + b.h))};
                const int leads = ring > 0 || away;
                if (leads && leader_meets(l->q, e, lead / 2 + 1, placed, f->np))
                    continue;
                snprintf(b.text, sizeof b.text, "%s", l->markup);
                f->placed_ghost[f->np] = l->ghost;
                placed[f->np++] = b;
                done = 1;
                if (l->ghost) { /* its place and its leader's kept, nothing drawn */
                    if (leads) {
                        cairo_move_to(cr, l->q.x, l->q.y);
                        cairo_line_to(cr, e.x, e.y);
                        cairo_set_line_width(cr, lead);
                        rs_sch_reserve(cr, f, 0, RS_INK_FIXED);
                    }
                    continue;
                }
                int leader = -1;
                if (leads) { /* a leader line from the point to the box */
                    rs_theme_rgba(cr, f->t->muted, 0.9);
                    cairo_set_line_width(cr, lead);
                    cairo_set_dash(cr, NULL, 0, 0);
                    cairo_move_to(cr, l->q.x, l->q.y);
                    cairo_line_to(cr, e.x, e.y);
                    const int was = f->ink->kind;
                    f->ink->kind = RS_INK_FIXED;
                    rs_sch_begin(cr, f, RS_MARK_LINE);
                    rs_sch_ink(cr, f, 0);
                    leader = rs_sch_end(cr, f);
                    f->ink->kind = was;
                    cairo_stroke(cr);
                }
                const uint32_t col = l->tag ? f->t->fg
                                   : f->t->role_labels && l->role != RS_ROLE_OBJECT ? f->t->role[l->role].rgb
                                                                                      : f->t->fg;
                rs_text_label(cr, RS_FONT_SANS, px, cx, cy, col, f->t->panel, l->tag ? 0.6 : 0.78, l->markup);
                rs_layout_report_link(cr, rs_sch_mark_of(f, l->mark), rs_layout_report_last_text(cr));
                rs_layout_report_link(cr, rs_sch_mark_of(f, leader), rs_layout_report_last_text(cr));
            }
    }
}

/* The strip under the figure: the thinned grid's caption, then the
 * lecture's words for the figure's symbols, once (OBS and ALVO are its
 * words for Po and Pa), each line drawn only if it fits the strip's width
 * (wrapped, the legend), so that it never runs into the figure. */
void rs_sch_draw_legend(cairo_t *cr, rs_figure *f)
{
    const rs_rect r = f->strip;
    if (!(r.w > 0 && r.h > 0) || (f->v->hide & RS_HIDE_CAPTIONS))
        return;
    /* a figure's text is all one size */
    const double px = f->v->figure ? f->em : rs_sch_legend_px(f->em, f->body);
    double y = r.y;
    const rs_text_role was = rs_layout_report_role(cr, RS_TEXT_LABEL);
    if (f->kx > 1 || f->ky > 1) {
        const rs_snap_camera *c = &f->s->scene->cam;
        char note[160];
        snprintf(note, sizeof note, RS_TR(f->v, "physical screen %d × %d: a grid line every %d × %d pixels"), c->Tx,
                 c->Ty, f->kx, f->ky);
        double w, h;
        rs_text_extent(rs_text_layout(cr, RS_FONT_SANS, px, note, 0), &w, &h);
        /* under the ghost of a screen not built yet its room is kept, so
         * that the legend keeps its place through the camera's steps */
        if (w <= r.w && y + h <= r.y + r.h && f->s->camera < RS_CAM_RX) {
            y += h;
        } else if (w <= r.w && y + h <= r.y + r.h) {
            rs_text(cr, RS_FONT_SANS, px, r.x, y, 0, f->t->muted, note);
            rs_sch_begin(cr, f, RS_MARK_CAPTION);
            cairo_rectangle(cr, r.x, y, w, h);
            rs_sch_ink(cr, f, 1);
            cairo_new_path(cr);
            const int g = rs_sch_end(cr, f);
            rs_layout_report_link(cr, rs_sch_mark_of(f, g), rs_layout_report_last_text(cr));
            y += h;
        }
    }
    /* it wraps only between its entries: each name stays with its symbol
     * (no-break spaces) and whole ("Vetor Inicial", "vetores-deslocamento") */
    char legend[400];
    snprintf(legend, sizeof legend,
             "<b>Po</b>\u00A0OBS · <b>Pa</b>\u00A0ALVO · <b>VV</b>\u00A0%s · <b>VV0</b>\u00A0%s · "
             "<b>DXTF</b>,\u00A0<b>DYTF</b>\u00A0%s",
             RS_TR(f->v, "view vector"), RS_TR(f->v, "initial vector"), RS_TR(f->v, "displacement vectors"));
    char *whole = rs_text_keep_terms(f->v->lang, legend);
    PangoLayout *l = rs_text_layout(cr, RS_FONT_SANS, px, whole ? whole : legend, 1);
    free(whole);
    pango_layout_set_width(l, (int)(r.w * PANGO_SCALE));
    pango_layout_set_wrap(l, PANGO_WRAP_WORD);
    double w, h;
    rs_text_extent(l, &w, &h);
    if (y + h <= r.y + r.h + 0.5) {
        rs_theme_rgb(cr, f->t->muted);
        cairo_move_to(cr, r.x, y);
        rs_text_show(cr, l);
    }
    pango_layout_set_width(l, -1);
    rs_layout_report_role(cr, was);
}
