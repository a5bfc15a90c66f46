/*
 * accuracy_view.c — app: the error map and the side-by-side numbers of the
 * window (see accuracy_view.h).
 *
 * The map is the samples of the window's precision (its build's `samples`,
 * the numbers its picture is made of) compared pixel by pixel with the quad
 * build's reference, direct stepping and stable formulas, read with the
 * same slips: the error of the mode alone, as `raystep bench --accuracy`
 * measures it.
 */
#include "app/accuracy_view.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/i18n.h"
#include "core/accuracy.h"

void rs_accuracy_view_init(rs_accuracy_view *av)
{
    memset(av, 0, sizeof *av);
    av->map_key.generation = av->num_key.generation = -1;
    av->num_x = -1;
    av->other_key.generation = -1;
}

void rs_accuracy_view_free(rs_accuracy_view *av)
{
    free(av->map);
    if (av->other)
        av->other_door->close(av->other);
    rs_accuracy_view_init(av);
}

static int same_key(rs_accuracy_key a, long generation, rs_reading r, rs_formula f)
{
    return a.generation == generation && a.reading.errata == r.errata &&
           a.reading.stepping == r.stepping && a.formula == f;
}

/* 0 if ok (the program holds every precision), else 1 with the reason. */
static int have_builds(int ok, char *err, size_t errn)
{
    if (ok)
        return 0;
    snprintf(err, errn, "%s", _("this program holds one precision only"));
    return 1;
}

int rs_accuracy_view_map(rs_accuracy_view *av, const rs_door *door, const char *scene,
                         long generation, rs_reading r, rs_formula f, char *err, size_t errn)
{
    if (av->map && same_key(av->map_key, generation, r, f))
        return 0;
    if (have_builds(rs_prec_builds != NULL, err, errn))
        return 1;
    const rs_prec_build *quad = rs_prec_builds[RS_PREC_QUAD];
    const size_t n = quad->pixels(scene, err, errn);
    if (n == 0)
        return 1;
    rs_sample *sm = malloc(n * sizeof *sm);
    rs_pixel_error *map = malloc(n * sizeof *map);
    int bad = !sm || !map;
    if (bad)
        snprintf(err, errn, _("out of memory for the error map of %zu pixels"), n);
    else
        bad = rs_prec_builds[door->precision]->samples(scene, r.errata, (int)r.stepping, (int)f, sm, n,
                                                       NULL, err, errn) ||
              quad->errors(scene, r.errata, sm, n, map, err, errn);
    free(sm);
    if (bad) {
        free(map);
        return 1;
    }
    free(av->map);
    av->map = map;
    av->n = n;
    av->map_key = (rs_accuracy_key){generation, r, f};
    return 0;
}

/* The core of the other precision, open on the scene as core c reads it:
 * opened again only when the scene's generation or c's reading changed. */
static int other_core(rs_accuracy_view *av, const rs_core_state *s, const char *scene,
                      long generation, char *err, size_t errn)
{
    if (av->other && av->other_door == rs_door_of(av->num_prec[1]) &&
        same_key(av->other_key, generation, s->reading, s->formula))
        return 0;
    if (av->other)
        av->other_door->close(av->other);
    av->other = NULL;
    av->other_door = rs_door_of(av->num_prec[1]);
    const rs_core_source src = {.path = scene};
    rs_error e;
    av->other = av->other_door->open(&src, s->reading, s->formula, NULL, &e);
    if (!av->other) {
        rs_error_format(&e, err, errn);
        return 1;
    }
    av->other_key = (rs_accuracy_key){generation, s->reading, s->formula};
    return 0;
}

int rs_accuracy_view_numbers(rs_accuracy_view *av, const rs_door *door, const rs_core *c,
                             const char *scene, long generation, int x, int y, char *err,
                             size_t errn)
{
    const rs_core_state *s = door->state(c);
    if (av->num_x == x && av->num_y == y && same_key(av->num_key, generation, s->reading, s->formula))
        return 0;
    const int here = door->precision;
    av->num_prec[0] = here;
    av->num_prec[1] = here == RS_PREC_QUAD ? RS_PREC_DOUBLE : RS_PREC_QUAD;
    if (have_builds(rs_door_of(av->num_prec[1]) != NULL, err, errn))
        return 1;
    av->num_x = -1;
    if (other_core(av, s, scene, generation, err, errn) ||
        door->pixel_numbers(c, x, y, &av->num[0], err, errn) ||
        av->other_door->pixel_numbers(av->other, x, y, &av->num[1], err, errn))
        return 1;
    av->num_x = x;
    av->num_y = y;
    av->num_key = (rs_accuracy_key){generation, s->reading, s->formula};
    return 0;
}
