/*
 * app_opts.h — app: the window's command line: what it asks for, and where
 * the default scene is found.
 */
#ifndef RS_APP_OPTS_H
#define RS_APP_OPTS_H

#include "core/camera.h"
#include "core/error.h"
#include "core/object.h"
#include "draw/export.h"

/* What the command line asked for. */
typedef struct app_opts {
    const char *scene;
    rs_reading reading;
    rs_formula formula;
    const char *screenshot; /* --screenshot FILE.png: apply --actions, write the frame, exit */
    const char *actions;    /* --actions "F10,F10,run-to-pixel:3:4" */
    int width, height;      /* --size WxH; 0: the default */
    int bench;              /* --bench N: N timed steps per window size, then exit */
    int theme, lang;        /* --theme dark|light, --lang en|pt; −1: the default */
    const char *export_dir; /* --export-dir DIR: where Ctrl+S and Ctrl+Shift+S write; "." */
    rs_format export_format; /* --export-format png|svg|pdf; png */
} app_opts;

/* Parses the words after the command word into o. Returns 0, or 2 after
 * printing why the command line is wrong. */
int rs_app_parse_opts(app_opts *o, int argc, char **argv);

/* Prints "raystep: " and the error in the current language to stderr. */
void rs_app_report(const rs_error *e);

#endif
