/*
 * tree_build.h — core: a precision's core builds the ray tree of a pixel
 * (tree.h) from its stepper.
 */
#ifndef RS_TREE_BUILD_H
#define RS_TREE_BUILD_H

#include "stepper.h"
#include "tree.h"

/* Fills t with the ray tree of pixel (x, y), whose ray the reading's loop
 * made V (the stepper's V once that pixel's BUILD_V has run), traced by the
 * stepper's calls in its order: t->color is the pixel the stepper writes.
 * x < 0 (no pixel yet) leaves t empty, x and y −1. */
rs_status rs_tree_build(const rs_stepper *st, int x, int y, vec3 V, rs_tree *t);

/* rs_tree_build for the pixel the stepper's last sub-step belongs to. */
rs_status rs_tree_current(const rs_stepper *st, rs_tree *t);

#endif
