/*
 * main.c — the raystep program's entry: every precision's core in one
 * binary, and the program above them, which is one for all.
 *
 * This file belongs to no precision. The core is compiled once per
 * precision and each build's global symbols get its prefix (float_,
 * double_, long_, quad_; Makefile, "one binary"), so the four cores sit
 * side by side; each enrols its door (core/door.h) before main, and each
 * command opens the core its options name (--precision), the default
 * otherwise. Nothing is dispatched per pixel: a core runs entirely in its
 * precision. docs/accuracy.md says why it is done this way.
 */
#include <string.h>

#include "core/door.h"

#ifndef RS_DEFAULT_PRECISION
#define RS_DEFAULT_PRECISION RS_PREC_DOUBLE /* make PREC=... changes it for its tests */
#endif

extern const rs_prec_build float_rs_prec_this, double_rs_prec_this, long_rs_prec_this,
    quad_rs_prec_this;

/* Until the window, the lessons and the front are compiled once (the
 * Makefile's ONCE_SRC), each precision's build holds a copy of them, and
 * the commands that still reach their core without the door (trace,
 * check) run in their copy's precision: main calls the copy that
 * --precision names, whose other commands open their core through the
 * door. Once they are compiled once, main calls rs_front_main. */
extern int float_rs_front_main(int argc, char **argv), double_rs_front_main(int argc, char **argv),
    long_rs_front_main(int argc, char **argv), quad_rs_front_main(int argc, char **argv);

/* The precision the command line asks for: the last `--precision P` or
 * `--precision=P` naming exactly one; a list (bench) or a bad word leaves
 * the default, whose option parser then reads or rejects it. */
static int chosen(int argc, char **argv)
{
    int p = RS_DEFAULT_PRECISION;
    for (int i = 1; i < argc; i++) {
        const char *v = NULL;
        if (strcmp(argv[i], "--precision") == 0 && i + 1 < argc)
            v = argv[i + 1];
        else if (strncmp(argv[i], "--precision=", 12) == 0)
            v = argv[i] + 12;
        if (v && rs_precision_lookup(v) >= 0)
            p = rs_precision_lookup(v);
    }
    return p;
}

int main(int argc, char **argv)
{
    static const rs_prec_build *const builds[RS_PREC_COUNT] = {
        &float_rs_prec_this, &double_rs_prec_this, &long_rs_prec_this, &quad_rs_prec_this};
    static int (*const front[RS_PREC_COUNT])(int, char **) = {
        float_rs_front_main, double_rs_front_main, long_rs_front_main, quad_rs_front_main};
    rs_precision_default = RS_DEFAULT_PRECISION;
    rs_prec_builds = builds;
    return front[chosen(argc, argv)](argc, argv);
}
