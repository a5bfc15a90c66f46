/*
 * render.c — core: the scan loop at full speed ("Algoritmo de Varredura da Tela").
 *
 * Layer: core (C11 + libm). Depends on render.h, object.h.
 */
#include "render.h"

#include "effects.h"

int rs_scene_nearest(const rs_scene *s, vec3 P, vec3 V, rs_formula f, rs_hit *hit)
{
    int best = -1;
    rs_hit h;
    for (int k = 0; k < s->nobjects; k++)
        if (rs_object_intersect(&s->objects[k], k, P, V, f, &h, NULL) && (best < 0 || h.s < hit->s)) {
            best = k;
            *hit = h;
        }
    if (best >= 0) {
        hit->object = best;
        hit->mat = &s->objects[best].mat;
    }
    return best;
}

rs_status rs_render(const rs_scene *s, const rs_camera *c, rs_formula f, rs_image *im,
                    rs_ray_counts *counts)
{
    if (!rs_effects_flat(&s->effects))
        return rs_render_effects(s, c, f, im, counts, NULL);
    const int Tx = c->d.Tx, Ty = c->d.Ty;
    const int incremental = c->reading.stepping == RS_STEPPING_INCREMENTAL;
    const uint32_t background = rs_color_pack(s->background);
    rs_hit hit;

    /* V = VV0; (or the first pixel centre) */
    vec3 V = c->S, start = c->S;
    for (int y = 0; y < Ty; y++) {
        for (int x = 0; x < Tx; x++) {
            if (!incremental)
                V = rs_camera_ray(c, x, y);
            /* if (intersec(V)) putpixel(x,y,cor); */
            int k = rs_scene_nearest(s, c->d.Po, V, f, &hit);
            im->px[(size_t)y * (size_t)Tx + (size_t)x] =
                k >= 0 ? rs_color_pack(s->objects[k].color) : background;
            /* V = V + DXTF: one point to the right */
            if (incremental)
                V = v3_add(V, c->DXTF);
        }
        /* back to the start of the line, then V = V + DYTF: one point down */
        if (incremental)
            V = start = rs_camera_next_row(c, V, start);
    }
    if (counts)
        counts->primary += (unsigned long long)Tx * (unsigned long long)Ty;
    return RS_OK;
}
