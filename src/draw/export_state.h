/*
 * export_state.h — draw: an exported PNG or SVG page written with the
 * state it was drawn from (base/state_embed.h): cairo writes the page into
 * memory, the state goes into those bytes, and the whole goes to the file.
 */
#ifndef RS_DRAW_EXPORT_STATE_H
#define RS_DRAW_EXPORT_STATE_H

#include <cairo.h>
#include <stddef.h>

#include "draw/file.h"

/* Where a page's bytes go: straight to file f when there is no state,
 * else into memory until rs_state_sink_end. */
typedef struct rs_state_sink {
    rs_file *f;
    const char *state; /* the state's line, or NULL */
    unsigned char *p;  /* the bytes held */
    size_t n, cap;
    int nomem;
} rs_state_sink;

void rs_state_sink_init(rs_state_sink *k, rs_file *f, const char *state);

/* A cairo_write_func_t, its closure an rs_state_sink. */
cairo_status_t rs_state_sink_write(void *closure, const unsigned char *data, unsigned int len);

/* Ends the page cairo wrote with status cs: the state put into the bytes
 * held (svg: 1 for an SVG, 0 for a PNG), which then go to the file. The
 * status of it all; the memory is freed. */
cairo_status_t rs_state_sink_end(rs_state_sink *k, cairo_status_t cs, int svg);

#endif
