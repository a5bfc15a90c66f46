/*
 * tree_text.h — draw: the words of "why this colour?" (core/tree.h), which
 * the ray-tree panel and `raystep trace` both write, in either language.
 */
#ifndef RS_DRAW_TREE_TEXT_H
#define RS_DRAW_TREE_TEXT_H

#include <stddef.h>

#include "base/i18n.h"
#include "core/tree.h"

/* Ray i of t as one line: "shadow ray to light 1: blocked by object 2". */
void rs_tree_node_text(const rs_tree *t, int i, rs_lang lang, char *buf, size_t n);

/* A term's name: "ambient", "diffuse, light 0", "background". */
void rs_tree_term_text(const rs_tree_term *m, rs_lang lang, char *buf, size_t n);

/* A share as shown, from its tenths of a percent: "62.3 %" ("62,3 %"), or
 * "—" for a black pixel's (tenths < 0). */
void rs_tree_share_text(int tenths, rs_lang lang, char *buf, size_t n);

/* A colour's three channels with `digits` decimals: "(0.2140, 0.0500, 0)". */
void rs_tree_rgb_text(const double rgb[3], int digits, rs_lang lang, char *buf, size_t n);

/* One number with `digits` decimals in lang. */
void rs_tree_num_text(double v, int digits, rs_lang lang, char *buf, size_t n);

#endif
