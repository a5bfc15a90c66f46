/*
 * export_state.c — draw: a PNG or SVG page with its state (export_state.h).
 */
#include "draw/export_state.h"

#include <stdlib.h>
#include <string.h>

#include "base/state_embed.h"

void rs_state_sink_init(rs_state_sink *k, rs_file *f, const char *state)
{
    memset(k, 0, sizeof *k);
    k->f = f;
    k->state = state && *state ? state : NULL;
}

cairo_status_t rs_state_sink_write(void *closure, const unsigned char *data, unsigned int len)
{
    rs_state_sink *k = closure;
    if (!k->state)
        return rs_file_write(k->f, data, len);
    if (k->n + len > k->cap) {
        size_t cap = k->cap ? k->cap : 1 << 16;
        while (cap < k->n + len)
            cap *= 2;
        unsigned char *q = realloc(k->p, cap);
        if (!q) {
            k->nomem = 1;
            return CAIRO_STATUS_NO_MEMORY;
        }
        k->p = q, k->cap = cap;
    }
    memcpy(k->p + k->n, data, len);
    k->n += len;
    return CAIRO_STATUS_SUCCESS;
}

cairo_status_t rs_state_sink_end(rs_state_sink *k, cairo_status_t cs, int svg)
{
    if (!k->state)
        return cs;
    if (cs == CAIRO_STATUS_SUCCESS && k->nomem)
        cs = CAIRO_STATUS_NO_MEMORY;
    if (cs == CAIRO_STATUS_SUCCESS) {
        size_t n = 0;
        unsigned char *with = svg ? rs_state_svg_insert(k->p, k->n, k->state, &n)
                                  : rs_state_png_insert(k->p, k->n, k->state, &n);
        /* bytes cairo wrote with no place for the state are written as they are */
        const unsigned char *out = with ? with : k->p;
        const size_t len = with ? n : k->n;
        for (size_t at = 0; at < len && cs == CAIRO_STATUS_SUCCESS; at += 1u << 30)
            cs = rs_file_write(k->f, out + at, (unsigned)(len - at < (1u << 30) ? len - at : 1u << 30));
        free(with);
    }
    free(k->p);
    k->p = NULL;
    k->n = k->cap = 0;
    return cs;
}
