/*
 * tree_text.c — draw: the words of "why this colour?", shared by the
 * ray-tree panel (panel_tree.c) and the trace (front/trace_tree.c), so that
 * both name every ray and term alike in each language.
 */
#include "draw/tree_text.h"

#include <stdio.h>
#include <string.h>

void rs_tree_num_text(double v, int digits, rs_lang lang, char *buf, size_t n)
{
    if (v == 0)
        v = 0; /* no −0 */
    snprintf(buf, n, "%.*f", digits, v);
    rs_lang_localize_number(lang, buf, n);
}

void rs_tree_rgb_text(const double rgb[3], int digits, rs_lang lang, char *buf, size_t n)
{
    char c[3][32];
    for (int i = 0; i < 3; i++)
        rs_tree_num_text(rgb[i], digits, lang, c[i], sizeof c[i]);
    const char *sep = rs_lang_list_sep(lang);
    snprintf(buf, n, "(%s%s%s%s%s)", c[0], sep, c[1], sep, c[2]);
}

void rs_tree_share_text(int tenths, rs_lang lang, char *buf, size_t n)
{
    if (tenths < 0) {
        snprintf(buf, n, "—");
        return;
    }
    char num[32];
    snprintf(num, sizeof num, "%d.%d", tenths / 10, tenths % 10);
    rs_lang_localize_number(lang, num, sizeof num);
    snprintf(buf, n, "%s %%", num);
}

void rs_tree_term_text(const rs_tree_term *m, rs_lang lang, char *buf, size_t n)
{
    switch (m->kind) {
    case RS_TERM_AMBIENT: snprintf(buf, n, "%s", rs_tr_in(lang, N_("ambient"))); break;
    case RS_TERM_DIFFUSE: snprintf(buf, n, rs_tr_in(lang, N_("diffuse, light %d")), m->light); break;
    case RS_TERM_SPECULAR: snprintf(buf, n, rs_tr_in(lang, N_("specular, light %d")), m->light); break;
    case RS_TERM_COLOUR: snprintf(buf, n, "%s", rs_tr_in(lang, N_("the object's colour"))); break;
    default: snprintf(buf, n, "%s", rs_tr_in(lang, N_("background"))); break;
    }
}

/* What ray o met: "object 2", or the background. */
static void met(const rs_tree_node *o, rs_lang lang, char *buf, size_t n)
{
    if (o->object >= 0)
        snprintf(buf, n, rs_tr_in(lang, N_("object %d")), o->object);
    else
        snprintf(buf, n, "%s", rs_tr_in(lang, N_("the background")));
}

void rs_tree_node_text(const rs_tree *t, int i, rs_lang lang, char *buf, size_t n)
{
    const rs_tree_node *o = &t->nodes[i];
    char what[64];
    met(o, lang, what, sizeof what);
    switch (o->kind) {
    case RS_RAY_PRIMARY:
        if (t->samples > 1)
            snprintf(buf, n, rs_tr_in(lang, N_("primary ray, sample %d: %s")), o->sample, what);
        else
            snprintf(buf, n, rs_tr_in(lang, N_("primary ray: %s")), what);
        break;
    case RS_RAY_SHADOW:
        if (o->object >= 0)
            snprintf(buf, n, rs_tr_in(lang, N_("shadow ray to light %d: blocked by object %d")), o->light,
                     o->object);
        else
            snprintf(buf, n, rs_tr_in(lang, N_("shadow ray to light %d: lit")), o->light);
        break;
    case RS_RAY_REFLECTION:
        snprintf(buf, n, rs_tr_in(lang, N_("reflected ray, depth %d: %s")), o->depth, what);
        break;
    default:
        if (o->tir)
            snprintf(buf, n, rs_tr_in(lang, N_("refracted ray, depth %d, total internal reflection: %s")),
                     o->depth, what);
        else
            snprintf(buf, n, rs_tr_in(lang, N_("refracted ray, depth %d: %s")), o->depth, what);
        break;
    }
}
