/*
 * deck.h — front: a lesson as a slide deck (`raystep export LESSON -o FILE`).
 */
#ifndef RS_FRONT_DECK_H
#define RS_FRONT_DECK_H

#include "draw/export.h"
#include "draw/view.h"

/* What the export's command line sets over the lesson's own view. */
typedef struct rs_deck_look {
    rs_theme_id theme;
    double font_scale;
    int preset;              /* RS_PRESET_*, −1: the lesson's view */
    int orbit;               /* 1: yaw, pitch (radians) and zoom replace the lesson's */
    double yaw, pitch, zoom;
} rs_deck_look;

/* Runs the lesson at path headless, in the current language, and writes a
 * page for every step it marks as a slide: under the lesson's title the
 * panels as the lesson set them up and the step's narration in a band of
 * fixed height below them (rs_export_slide: a narration too long for it
 * goes on over more pages of the step); one PDF of that many pages,
 * or numbered PNG or SVG files (o->sequence is implied). All or nothing: a
 * lesson that fails, has no slide, or a page that cannot be written leaves
 * no file. Reports on stderr and returns the exit status. */
int rs_export_deck(const char *path, const char *out, const rs_export_opts *o,
                   const rs_deck_look *look);

#endif
