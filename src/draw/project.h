/*
 * project.h — draw: the schematic's orbit camera, scene space to panel space.
 *
 * The schematic is drawn in orthographic projection: parallel lines of the
 * lecture's figure (the virtual screen's rows, DXTF at every pixel) stay
 * parallel, circles of spheres stay circles, and the projection of a grid is
 * an affine map, so the picture itself can be painted onto the virtual screen.
 * The orbit is expressed in the scene's own frame: up along UP, forward along
 * VV made horizontal, right along VV × UP, so the preset views mean the same
 * in every scene.
 */
#ifndef RS_DRAW_PROJECT_H
#define RS_DRAW_PROJECT_H

#include "draw/view.h"

/* A fitted orthographic view: panel point = origin + scale·(p·right, −p·up). */
typedef struct rs_proj {
    double right[3], up[3], dir[3]; /* screen axes and the viewing direction, unit, in scene space */
    double cx, cy;                  /* panel point of the scene origin */
    double scale;                   /* panel units per scene unit */
} rs_proj;

/* The orbit's axes for yaw and pitch about the frame (VV, UP): fills right,
 * up and dir of p, leaves cx, cy and scale. fwd and upv need not be unit and
 * must not be parallel; fwd is made perpendicular to upv. */
void rs_proj_orient(rs_proj *p, dvec3 fwd, dvec3 upv, double yaw, double pitch);

/* Sets cx, cy and scale so that the n points pts fit rectangle r with a
 * margin (a fraction of r's smaller side), then zooms by `zoom` about the
 * points' centre. */
void rs_proj_fit(rs_proj *p, const dvec3 *pts, int n, rs_rect r, double margin, double zoom);

/* Panel coordinates of scene point q. */
void rs_proj_point(const rs_proj *p, dvec3 q, double *x, double *y);

/* Depth of q along the viewing direction (larger is farther from the viewer). */
double rs_proj_depth(const rs_proj *p, dvec3 q);

#endif
