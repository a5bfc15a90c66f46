/*
 * door_trace.h — core: the door's part for `raystep trace` (door_trace.c),
 * which only door.c calls.
 */
#ifndef RS_DOOR_TRACE_H
#define RS_DOOR_TRACE_H

#include <stddef.h>

#include "door_core.h"
#include "trace_report.h"

/* The door's load and build (door.h): a core whose scene alone is read,
 * its debugger built afterwards. */
rs_status rs_door_trace_build(rs_core *c, rs_reading r, rs_formula f, rs_error *e);

/* Runs c's stepper of pixel (x, y) and fills o with its derivation, the
 * substituted equations' numbers with eq_digits digits (0: every digit
 * of this precision, and at least a double's 17). RS_ERR_NOMEM with e set
 * if the records cannot be allocated. */
rs_status rs_door_trace_pixel(rs_core *c, int x, int y, int eq_digits, rs_trace_report *o,
                              rs_error *e);

/* Releases what rs_door_trace_pixel allocated in o. */
void rs_door_trace_free(rs_trace_report *o);

/* v, this precision's number, with `digits` significant digits (as
 * rs_num_format, RS_NUM_FULL: every digit) into buf. Returns buf. */
const char *rs_door_trace_num(const rs_tnum *v, int digits, char *buf, size_t n);

#endif
