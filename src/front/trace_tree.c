/*
 * trace_tree.c — front: the pixel's ray tree and its colour as the sum of
 * its terms in `raystep trace`: the readable form and the JSON.
 *
 * Every number is the core's (core/tree.h); the shares are written as the
 * panel shows them, to a tenth of a percent, rounded in the core so that
 * those of the terms in the sum add up to exactly 100.0 %.
 */
#include "front/trace_tree.h"

#include <math.h>
#include <stdio.h>

#include "base/i18n.h"
#include "core/msg.h"
#include "draw/tree_text.h"

static json_t *jrgb(const double c[3])
{
    return json_pack("[f,f,f]", c[0], c[1], c[2]);
}

static json_t *jshare(int tenths)
{
    return tenths < 0 ? json_null() : json_real(tenths / 10.0);
}

static json_t *jindex(int i)
{
    return i >= 0 ? json_integer(i) : json_null();
}

/* Ray i and its subtree. */
static json_t *node_json(const rs_tree *t, int i)
{
    const rs_tree_node *o = &t->nodes[i];
    json_t *terms = json_array();
    for (int k = o->first_term; k < o->first_term + o->nterms; k++) {
        const rs_tree_term *m = &t->terms[k];
        json_array_append_new(terms, json_pack("{s:s,s:o,s:o,s:o,s:b}", "name",
                                               rs_tree_term_name(m->kind), "light", jindex(m->light),
                                               "linear", jrgb(m->rgb), "share", jshare(m->tenths),
                                               "removed", m->removed));
    }
    json_t *children = json_array();
    for (int c = i + 1; c < i + o->size; c += t->nodes[c].size)
        json_array_append_new(children, node_json(t, c));
    return json_pack("{s:s,s:o,s:o,s:i,s:o,s:o,s:o}", "kind", rs_ray_kind_name(o->kind), "object",
                     jindex(o->object), "light", jindex(o->light), "depth", o->depth, "term", terms,
                     "share", jshare(o->tenths), "children", children);
}

json_t *rs_trace_tree_json(const rs_tree *t)
{
    json_t *a = json_array();
    for (int i = 0; i < t->nnodes; i += t->nodes[i].size)
        json_array_append_new(a, node_json(t, i));
    return a;
}

json_t *rs_trace_tree_sum_json(const rs_tree *t)
{
    char hex[8];
    snprintf(hex, sizeof hex, "#%06x", (unsigned)t->color);
    return json_pack("{s:s,s:b,s:i,s:o,s:o,s:f,s:o,s:o,s:f,s:s,s:b}", "share_of", "luminance",
                     "linear", t->linear, "samples", t->samples, "value", jrgb(t->value), "terms_sum",
                     jrgb(t->sum), "luminance", t->Y, "clipped", jrgb(t->clipped), "srgb",
                     jrgb(t->encoded), "luminance_srgb", t->Y_encoded, "hex", hex, "truncated",
                     t->truncated);
}

/* "  label ...... value  share", indented by `ind` levels. */
static void line(int ind, const char *label, const char *value, const char *share)
{
    int cols = 0;
    for (const char *p = label; *p; p++)
        cols += ((unsigned char)*p & 0xC0) != 0x80;
    const int w = 52 - 2 * ind - cols;
    char out[512];
    int n = snprintf(out, sizeof out, "  %*s%s%*s %-30s %9s", 2 * ind, "", label, w > 0 ? w : 0, "",
                     value, share);
    if (n > (int)sizeof out - 1)
        n = (int)sizeof out - 1;
    while (n > 0 && out[n - 1] == ' ')
        out[--n] = '\0'; /* no trailing blanks where a column is empty */
    printf("%s\n", out);
}

static void node_text(const rs_tree *t, int i)
{
    const rs_tree_node *o = &t->nodes[i];
    const rs_lang L = rs_lang_current();
    char label[160], share[32], rgb[96];
    rs_tree_node_text(t, i, L, label, sizeof label);
    rs_tree_share_text(o->tenths, L, share, sizeof share);
    line(o->depth, label, "", share);
    for (int k = o->first_term; k < o->first_term + o->nterms; k++) {
        const rs_tree_term *m = &t->terms[k];
        char name[96], sh[48];
        rs_tree_term_text(m, L, name, sizeof name);
        rs_tree_rgb_text(m->rgb, 4, L, rgb, sizeof rgb);
        rs_tree_share_text(m->tenths, L, share, sizeof share);
        if (m->removed) {
            /* TRANSLATORS: a term a blocked shadow ray took away, with its share */
            snprintf(sh, sizeof sh, _("removed %s"), share);
            line(o->depth + 1, name, rgb, sh);
        } else {
            line(o->depth + 1, name, rgb, share);
        }
    }
    for (int c = i + 1; c < i + o->size; c += t->nodes[c].size)
        node_text(t, c);
}

void rs_trace_tree_text(const rs_tree *t)
{
    if (t->x < 0)
        return;
    const rs_lang L = rs_lang_current();
    char a[96], b[32], c[32];
    printf("\n%s\n", _("Why this colour: the ray tree and each term's share of the pixel's luminance Y"));
    for (int i = 0; i < t->nnodes; i += t->nodes[i].size)
        node_text(t, i);
    if (t->truncated)
        printf("  %s\n", _("(more rays than the tree keeps: the rest are left out)"));
    if (t->samples > 1) {
        char n[48];
        snprintf(n, sizeof n, "× 1/%d", t->samples);
        line(0, _("antialiasing: each sample's terms averaged"), n, "");
    }
    rs_tree_rgb_text(t->sum, 4, L, a, sizeof a);
    rs_tree_share_text(t->Y > 0 ? 1000 : -1, L, c, sizeof c);
    line(0, t->linear ? _("Σ terms, linear") : _("Σ terms, as written"), a, c);
    rs_tree_rgb_text(t->value, 4, L, a, sizeof a);
    rs_tree_num_text(t->Y, 4, L, b, sizeof b);
    char y[96];
    snprintf(y, sizeof y, "Y = %s", b);
    line(0, _("the pixel's value"), a, y);
    if (!t->linear)
        return;
    rs_tree_rgb_text(t->clipped, 4, L, a, sizeof a);
    line(0, _("clipped to 0..1"), a, "");
    rs_tree_rgb_text(t->encoded, 4, L, a, sizeof a);
    rs_tree_num_text(t->Y_encoded, 4, L, c, sizeof c);
    snprintf(y, sizeof y, "%s → %s", b, c);
    line(0, _("encoded to sRGB"), a, "");
    line(0, _("Y encoded: how bright"), y, "");
}
