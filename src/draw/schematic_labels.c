/*
 * schematic_labels.c — draw: the schematic's labels: asked for while the
 * figure is drawn, each with a priority, then placed together where they
 * fit, the most important first.
 *
 * A label is placed away from the line it names, never over another label
 * nor out of the panel; one that finds no room is dropped, so in a crowded
 * view the legends give way first and the lecture's symbols stay.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "draw/layout_report.h"
#include "draw/schematic_internal.h"
#include "draw/text.h"

/* Asks for a label naming panel point q, preferably on the side away from
 * `from` (so it does not sit on the line it names), with the priority of
 * the symbol it names (prios; any other label gets 1); labels are placed
 * together once everything is drawn (rs_sch_place_labels). */
void rs_sch_label(rs_figure *f, pt q, pt from, rs_role role, const char *markup)
{
    static const struct { const char *name; int prio; } prios[] = {
        {"<b>Po</b>", 12}, {"<b>V</b>", 11}, {"<b>X</b>", 10}, {"<b>X</b>?", 10}, {"<b>Pa</b>", 9},
        {"<b>VV</b>", 8}, {"<b>N" "\xE2\x83\x97" "</b>", 7}, {"<b>DXTF", 6}, {"<b>DYTF", 6},
        {"<b>UP</b>", 5}, {"<b>VV0</b>", 4}, {"<b>VV1</b>", 4},
    };
    if (f->nlab >= RS_SCHEMATIC_MAX_LABELS || !isfinite(q.x) || !isfinite(q.y))
        return; /* a point not a number (an overflowing scene) is named nowhere */
    struct lab *l = &f->lab[f->nlab++];
    l->q = q;
    l->from = from;
    l->role = role;
    l->size = 1;
    l->tag = 0;
    l->mark = -1;
    l->prio = 1;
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

/* A legend beside a symbol: the lecture's name for what it shows, "Vetor de
 * Visão (VV)", a little smaller. It is placed after every symbol (priority 3),
 * so that in a crowded view a legend gives way and the symbols stay. */
void rs_sch_legend(rs_figure *f, pt q, pt from, rs_role role, const char *text, const char *names)
{
    char m[96];
    snprintf(m, sizeof m, "%s (<b>%s</b>)", text, names);
    const int n = f->nlab;
    rs_sch_label(f, q, from, role, m);
    if (f->nlab > n) {
        f->lab[n].prio = 3;
        f->lab[n].size = 0.85;
    }
}

/* 1 if boxes a and b (x, y, w, h) overlap. */
static int overlap(const rs_label_box *a, const rs_label_box *b)
{
    return a->x < b->x + b->w && b->x < a->x + a->w && a->y < b->y + b->h && b->y < a->y + a->h;
}

/* Places the labels asked for: the most important first, each at the first
 * of 16 candidate places around its point (two rings of eight directions,
 * starting with the one away from `from`) where its box lies inside the
 * panel and meets no label placed before; a label placed on the outer ring
 * gets a leader line to its point; a label with no free place is dropped,
 * so the least important go first. Draws them, and returns the boxes in out
 * (up to max) for tests, the screen's caption first when there is one. */
int rs_sch_place_labels(cairo_t *cr, rs_figure *f, rs_label_box *out, int max)
{
    int order[RS_SCHEMATIC_MAX_LABELS];
    for (int i = 0; i < f->nlab; i++)
        order[i] = i;
    for (int i = 1; i < f->nlab; i++) /* by priority, stable */
        for (int j = i; j > 0 && f->lab[order[j]].prio > f->lab[order[j - 1]].prio; j--) {
            int tmp = order[j];
            order[j] = order[j - 1];
            order[j - 1] = tmp;
        }
    rs_label_box placed[RS_SCHEMATIC_MAX_LABELS + 1];
    int np = 0;
    if (f->caption.w > 0) /* drawn already: the labels keep off it */
        placed[np++] = f->caption;
    const double pad = f->em * 0.2;
    for (int oi = 0; oi < f->nlab; oi++) {
        struct lab *l = &f->lab[order[oi]];
        const double px = f->em * l->size;
        double w, h;
        rs_text_extent(rs_text_layout(cr, RS_FONT_SANS, px, l->markup, 1), &w, &h);
        w += 2 * pad;
        double dx = l->q.x - l->from.x, dy = l->q.y - l->from.y, len = hypot(dx, dy);
        if (!(len >= 1e-6 && isfinite(len))) /* on its point, far away or not a number: above right */
            dx = 1, dy = -1, len = sqrt(2);
        const double a0 = atan2(dy / len, dx / len);
        int done = 0;
        for (int ring = 0; ring < 3 && !done; ring++)
            for (int k = 0; k < 8 && !done; k++) {
                /* away from `from` first, then alternately either side of it */
                const int turn = (k + 1) / 2 * (k % 2 ? 1 : -1);
                const double a = a0 + turn * RS_DRAW_PI / 4;
                const double off = (l->tag ? f->em * 0.5 : f->em * 0.95) * (1 + ring * 1.1);
                /* the box's centre: far enough that its edge, not its centre, is `off` away */
                const double cx = l->q.x + cos(a) * (off + w * 0.5 * fabs(cos(a)) * (ring > 0));
                const double cy = l->q.y + sin(a) * (off + h * 0.5 * fabs(sin(a)) * (ring > 0));
                rs_label_box b = {cx - w / 2, cy - h / 2, w, h, "", l->prio};
                if (b.x < f->in.x || b.y < f->in.y || b.x + b.w > f->in.x + f->in.w ||
                    b.y + b.h > f->in.y + f->in.h)
                    continue;
                int free = 1;
                for (int j = 0; j < np && free; j++)
                    free = !overlap(&b, &placed[j]);
                if (!free)
                    continue;
                snprintf(b.text, sizeof b.text, "%s", l->markup);
                placed[np++] = b;
                done = 1;
                int leader = -1;
                if (ring > 0) { /* a leader line from the point to the box */
                    rs_theme_rgba(cr, f->t->muted, 0.9);
                    cairo_set_line_width(cr, fmax(1, f->lw * 0.6));
                    cairo_set_dash(cr, NULL, 0, 0);
                    const double ex = fmax(b.x, fmin(l->q.x, b.x + b.w)), ey = fmax(b.y, fmin(l->q.y, b.y + b.h));
                    cairo_move_to(cr, l->q.x, l->q.y);
                    cairo_line_to(cr, ex, ey);
                    rs_layout_report_begin(cr, RS_MARK_LINE);
                    rs_layout_report_path(cr, 0);
                    leader = rs_layout_report_end(cr);
                    cairo_stroke(cr);
                }
                const uint32_t col = l->tag ? f->t->fg
                                   : f->t->role_labels && l->role != RS_ROLE_OBJECT ? f->t->role[l->role].rgb
                                                                                      : f->t->fg;
                rs_text_label(cr, RS_FONT_SANS, px, cx, cy, col, f->t->panel, l->tag ? 0.6 : 0.78, l->markup);
                rs_layout_report_link(cr, l->mark, rs_layout_report_last_text(cr));
                rs_layout_report_link(cr, leader, rs_layout_report_last_text(cr));
            }
    }
    for (int i = 0; i < np && i < max && out; i++)
        out[i] = placed[i];
    return np;
}
