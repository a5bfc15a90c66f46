/*
 * app_tree.c — app: a click on a ray of "why this colour?" (Y) steps the
 * debugger to the sub-step that casts that ray: the primary ray's BUILD_V,
 * a shadow ray's LIGHT, a mirror ray's REFLECT, a refracted ray's REFRACT.
 * The tree says where each ray is cast within its pixel (core/tree.h), so
 * the window computes no position itself.
 */
#include "app/app_internal.h"

rs_status rs_app_tree_node(rs_app *a, const rs_input *in)
{
    const rs_snap *s = rs_view_snap(&a->view);
    const rs_tree *t = s && s->scene ? s->tree : NULL;
    if (!t || t->x < 0 || in->index < 0 || in->index >= t->nnodes)
        return RS_OK;
    a->door->set_running(a->core, 0);
    a->door->seek(a->core, t->begin + t->nodes[in->index].at + 1);
    a->dirty = 1;
    return RS_OK;
}
