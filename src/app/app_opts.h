/*
 * app_opts.h — app: the window's command line: what it asks for, and where
 * the default scene is found.
 */
#ifndef RS_APP_OPTS_H
#define RS_APP_OPTS_H

#include "core/door.h"
#include "core/error.h"
#include "draw/export.h"

/* What the command line asked for. */
typedef struct app_opts {
    const char *scene;
    rs_reading reading;
    rs_formula formula;
    int precision;          /* --precision: the core's (rs_precision), else the default */
    const char *screenshot; /* --screenshot FILE.png: apply --actions, write the frame, exit */
    const char *layout_json; /* --layout-json FILE: the screenshot's layout report, or NULL */
    const char *actions;    /* --actions "F10,F10,run-to-pixel:3:4" */
    int width, height;      /* --size WxH; 0: the default */
    int bench;              /* --bench N: N timed steps per window size, then exit */
    int theme, lang;        /* --theme dark|light, --lang en|pt; −1: the default */
    const char *export_dir; /* --export-dir DIR: where Ctrl+S and Ctrl+Shift+S write; "." */
    rs_format export_format; /* --export-format png|svg|pdf; png */
    const struct rs_options *sides; /* raystep compare: the two columns' settings; NULL: one window */
    const char *save_state; /* --save-state FILE: the state once the actions are done, or NULL */
} app_opts;

/* Parses the words after the command word into o. Returns 0, or 2 after
 * printing why the command line is wrong. */
int rs_app_parse_opts(app_opts *o, int argc, char **argv);

/* Prints "raystep: " and the error in the current language to stderr. */
void rs_app_report(const rs_error *e);

/* Prints a message (already translated, printf's format) to stderr, with
 * the bytes it quotes from the command line, a file or a lesson that are
 * not UTF-8, and every control character, as "\xNN" (rs_utf8_escape), as
 * the other commands' messages are; one trailing newline is kept. */
void rs_app_say(const char *fmt, ...)
#ifdef __GNUC__
    __attribute__((format(printf, 1, 2)))
#endif
    ;

/* The whole decimal number s, if it lies in lo..hi, in *out: returns 1, or
 * 0 (*out untouched) for anything else: "", "12x", "4294967299", "-1". */
int rs_app_int(const char *s, long lo, long hi, int *out);

/* "AxB" (or "AXB"), each a whole number in lo..hi, into *a and *b: 1, or 0
 * for anything else (a side an int cannot hold too): --size, --screen. */
int rs_app_pair(const char *v, long lo, long hi, int *a, int *b);

#endif
