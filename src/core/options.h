/*
 * options.h — core: the reading options every command shares.
 *
 * It lives in the core, not in front/, because the window (app/) reads the
 * same words.
 *
 * `--as-written`, `--errata LIST`, `--stepping direct|incremental|kahan`,
 * `--formula stable|naive` and `--precision float|double|long|quad` choose which reading of the lecture a command
 * shows. render, trace and the debugger window read them with the same code,
 * so a picture, a trace and the window always agree for the same words.
 */
#ifndef RS_FRONT_OPTIONS_H
#define RS_FRONT_OPTIONS_H

#include "error.h"
#include "step.h"
#include "precision.h"

/* Everything the reading options set; start from rs_options_default(). */
typedef struct rs_options {
    rs_reading reading; /* slips and stepping */
    rs_formula formula; /* intersection formulas */
    int precision;      /* rs_precision named by --precision, -1 if none */
    char effects[256];  /* a compare side's --effects: the words of an `effects` statement
                         * replacing the scene's ("none": flat), "" for the scene's own */
} rs_options;

/* The fixed reading (no slips, direct stepping) with the stable formulas. */
rs_options rs_options_default(void);

/* What rs_options_read_arg found at argv[*i]. */
typedef enum rs_option_arg {
    RS_OPTION_OTHER, /* not a reading option: the caller reads it */
    RS_OPTION_READ,  /* a reading option, read; *i now points past it and its value */
    RS_OPTION_BAD    /* a reading option with a bad or missing value; see e */
} rs_option_arg;

/* Reads argv[*i] if it is a reading option, as `--name VALUE` or
 * `--name=VALUE`. Options apply in order, so a later one wins: --errata sets
 * exactly its list of slips, --as-written sets all four slips and incremental
 * stepping, --stepping and --formula set only themselves. On RS_OPTION_BAD,
 * e holds one line without the "raystep: " prefix, such as
 * "--errata: unknown slip 'foo' (slips: row-reset, ...)". */
rs_option_arg rs_options_read_arg(rs_options *o, int argc, char **argv, int *i, rs_error *e);

/* The reading options as they appear in --help, one per line, indented
 * (a message: translated where it is printed). */
extern const char rs_options_help[];

#endif
