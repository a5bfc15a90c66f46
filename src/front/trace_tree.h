/*
 * trace_tree.h — front: "why this colour?" in `raystep trace`, as text and
 * as the JSON's "tree" (docs/effects.md, "Why this colour").
 */
#ifndef RS_FRONT_TRACE_TREE_H
#define RS_FRONT_TRACE_TREE_H

#include <jansson.h>

#include "core/tree.h"

/* The JSON's "tree": the pixel's primary rays, one per sample, each a node
 * {"kind", "object", "light", "depth", "term", "share", "children"}. */
json_t *rs_trace_tree_json(const rs_tree *t);

/* The JSON's "colour_sum": the pixel's value as the sum of the terms, the
 * luminance the shares are of, the clipping and the sRGB encoding. */
json_t *rs_trace_tree_sum_json(const rs_tree *t);

/* The readable form, in the current language, on standard output. */
void rs_trace_tree_text(const rs_tree *t);

#endif
