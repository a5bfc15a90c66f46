/*
 * commands.h — front: the sub-commands of the raystep program and what they
 * share (exit statuses, error reporting).
 */
#ifndef RS_FRONT_COMMANDS_H
#define RS_FRONT_COMMANDS_H

#include "core/door.h"
#include "core/error.h"
#include "core/options.h"
#include "core/precision.h"

/* Exit statuses, as documented in raystep(1). */
enum {
    RS_EXIT_OK = 0,
    RS_EXIT_IO = 1,   /* a file could not be written, or memory ran out */
    RS_EXIT_INPUT = 2 /* bad command line, scene or camera data */
};

/* Each takes the arguments after its command word and returns the exit status. */
int rs_cmd_render(int argc, char **argv); /* raystep render SCENE -o OUT.png [options] */
int rs_cmd_trace(int argc, char **argv);  /* raystep trace SCENE --pixel X,Y [--json] [options] */
int rs_cmd_lesson(int argc, char **argv); /* raystep lesson [--check] FILE... */
int rs_cmd_export(int argc, char **argv); /* raystep export SCENE -o FILE [options] */
int rs_cmd_bench(int argc, char **argv);  /* raystep bench SCENE [--frames N] [--threads N] [--json] */
int rs_cmd_bench_accuracy(int argc, char **argv); /* raystep bench --accuracy SCENE [--json] [--chart F] */
int rs_cmd_check(int argc, char **argv);  /* raystep check STUDENT.c [SCENE] | --values F | --grade */
int rs_cmd_compare(int argc, char **argv); /* raystep compare SCENE [--left W] [--right W] [--json] [-o MAP.png] */
int rs_cmd_open(int argc, char **argv);   /* raystep open STATE [window options] (cmd_open.c) */

/* The whole program (main.c), called by the program's real main
 * (src/one/main.c) once it has set rs_precision_default and rs_prec_builds
 * (core/door.h, core/precision.h). */
int rs_front_main(int argc, char **argv);

/* The door of the precision o names (−1: rs_precision_default), or NULL
 * after saying that the program holds no core of it (a test's program,
 * which links one precision's core alone). */
const rs_door *rs_door_for(const rs_options *o);

/* Threads of a full-speed render: the cores online (at most RS_THREADS_MAX),
 * and `--threads N` read from text (1..RS_THREADS_MAX; returns 0 otherwise). */
#define RS_THREADS_MAX 256
int rs_cores(void);
int rs_threads_parse(const char *text, int *n);

/* Prints a scene or camera error to stderr as rs_error_format_tr writes it
 * in the current language, so the line starts with the scene file name; an
 * error that names no file is given `scene` as its file first. */
void rs_report_scene_error(rs_error *e, const char *scene);

/* Prints a scene's warning w to stderr as "file:line:col: warning: ...";
 * and, for more > 0, "file: N more warnings": those the parser counted but
 * did not keep. */
void rs_report_warning(const char *file, const rs_error *w);
void rs_report_more_warnings(const char *file, int more);

/* Shows "raystep: export: 12/240 NAME" on stderr, over the line before,
 * when stderr is a terminal and there is more than one page (total < 0: a
 * count not known ahead, shown as "12 NAME"); at most ten updates a second,
 * the last one (last = 1) always, ending the line. */
void rs_report_progress(int done, long total, const char *name, int last);

/* Prints "raystep: " and the error's message (file:line:col first when it
 * has them) in the current language to stderr, with a newline. */
void rs_report_error(const rs_error *e);

/* Prints "raystep: " and the message fmt, translated into the current
 * language (fmt is a message id: a gettext keyword), formatted, to stderr,
 * with a newline. */
void rs_report(const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 1, 2)))
#endif
    ;

#endif
