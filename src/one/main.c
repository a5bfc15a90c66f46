/*
 * main.c — the raystep program's entry: every precision's build in one
 * binary, and the choice between them.
 *
 * This file belongs to no precision. Everything else (core, draw, app,
 * lesson, front) is compiled once per precision and each build's global
 * symbols get its prefix (float_, double_, long_, quad_; Makefile, "one
 * binary"), so the four builds sit side by side and this file hands the whole
 * command line to the one that `--precision` names, default double. Nothing
 * is dispatched per pixel: a build runs entirely in its precision.
 * docs/accuracy.md says why it is done this way.
 */
#include <string.h>

#include "core/precision.h"

#ifndef RS_DEFAULT_PRECISION
#define RS_DEFAULT_PRECISION RS_PREC_DOUBLE /* make PREC=... changes it for its tests */
#endif

extern const rs_prec_build float_rs_prec_this, double_rs_prec_this, long_rs_prec_this,
    quad_rs_prec_this;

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
    return builds[chosen(argc, argv)]->main(argc, argv, builds);
}
