/*
 * why.h — draw: the core's reasons for a root (or for none), in the UI's
 * language.
 *
 * Layer: draw. Depends on view.h. The core records its reasons as fixed
 * English strings (trace.h: rs_trace_object.why), so that records stay plain
 * data; the panels translate them here, at the last moment.
 */
#ifndef RS_DRAW_WHY_H
#define RS_DRAW_WHY_H

#include "draw/view.h"

/* The reason `why` in language lang; `why` itself when there is no
 * translation (the English original is never lost). */
const char *rs_why_text(const char *why, rs_lang lang);

#endif
