/*
 * snap_free.c — core: releases a snapshot (snap.h) and finds a term in its
 * records. Compiled once: whoever holds a snapshot releases it, whichever
 * precision filled it.
 */
#include "snap.h"

#include <stdlib.h>
#include <string.h>

void rs_snap_free(rs_snap *s)
{
    free(s->scene_part.objects);
    free(s->scene_part.lights);
    free(s->scene_part.strokes);
    free(s->scene_part.corners);
    free(s->records);
    free(s->tree);
    memset(s, 0, sizeof *s);
}

const rs_snap_term *rs_snap_term_find(const rs_snap_record *r, const char *name)
{
    for (int i = 0; i < r->nterms; i++)
        if (strcmp(r->terms[i].name, name) == 0)
            return &r->terms[i];
    return NULL;
}
