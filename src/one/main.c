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
#include "core/door.h"
#include "front/commands.h"

#ifndef RS_DEFAULT_PRECISION
#define RS_DEFAULT_PRECISION RS_PREC_DOUBLE /* make PREC=... changes it for its tests */
#endif

extern const rs_prec_build float_rs_prec_this, double_rs_prec_this, long_rs_prec_this,
    quad_rs_prec_this;

int main(int argc, char **argv)
{
    static const rs_prec_build *const builds[RS_PREC_COUNT] = {
        &float_rs_prec_this, &double_rs_prec_this, &long_rs_prec_this, &quad_rs_prec_this};
    rs_precision_default = RS_DEFAULT_PRECISION;
    rs_prec_builds = builds;
    return rs_front_main(argc, argv);
}
