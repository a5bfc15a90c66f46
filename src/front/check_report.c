/*
 * check_report.c — front: the words of `raystep check`: each quantity's
 * step of the lecture, formula and hint, the readings' names, why a run
 * stopped, and the report of a comparison.
 */
#include <signal.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "core/step.h"
#include "base/i18n.h"

const char *rs_chk_step(int q, int kind)
{
    switch (q) {
    case RS_Q_VV: return _("the view vector");
    case RS_Q_DXTV: case RS_Q_DYTV: return _("the virtual displacements");
    case RS_Q_W: case RS_Q_H: return _("the virtual screen");
    case RS_Q_RX: case RS_Q_RY: return _("the ratios");
    case RS_Q_DXTF: case RS_Q_DYTF: return _("the physical displacements");
    case RS_Q_VV1: case RS_Q_VV0: return _("the initial vector");
    case RS_Q_V: return _("the scan loop");
    case RS_Q_S: return _("intersec: the nearest root");
    case RS_Q_POINT: return _("intersec: the point");
    case RS_Q_NEAREST: return _("intersec: the object hit");
    default: return kind ? _("intersec: the plane") : _("intersec: the sphere");
    }
}

const char *rs_chk_name(int q)
{
    static const char *const names[] = {"VV", "DXTV", "DYTV", "W", "H", "RX", "RY", "DXTF",
                                        "DYTF", "VV1", "VV0", "V", "a", "b", "c", "Δ",
                                        "s1, s2", "s", "P + s·V", "intersec"};
    return q >= 0 && q < (int)(sizeof names / sizeof names[0]) ? names[q] : "?";
}

const char *rs_chk_formula(int q, int kind)
{
    switch (q) {
    case RS_Q_VV: return "VV = Pa − Po";
    case RS_Q_DXTV: return "DXTV = (VV × UP)/|VV × UP|";
    case RS_Q_DYTV: return "DYTV = (VV × DXTV)/|VV × DXTV|";
    case RS_Q_W: return "W = 2·|VV|·tan(α/2)";
    case RS_Q_H: return "H = W·Ty/Tx";
    case RS_Q_RX: return "RX = W/Tx";
    case RS_Q_RY: return "RY = H/Ty";
    case RS_Q_DXTF: return "DXTF = DXTV·RX";
    case RS_Q_DYTF: return "DYTF = DYTV·RY";
    case RS_Q_VV1: return "VV1 = VV − Tx/2·DXTF";
    case RS_Q_VV0: return "VV0 = VV1 − Ty/2·DYTF";
    case RS_Q_V: return "V = VV0 + (x + ½)·DXTF + (y + ½)·DYTF";
    case RS_Q_A: return kind ? "a = N·V" : "a = V·V";
    case RS_Q_B: return kind ? "b = N·(P − Q)" : "b = 2·V·(P − C)";
    case RS_Q_C: return "c = (P − C)·(P − C) − r²";
    case RS_Q_DELTA: return "Δ = b² − 4ac";
    case RS_Q_ROOTS: return kind ? "s = −b/a" : "s = (−b ∓ √Δ)/2a";
    case RS_Q_S: return _("the smallest root with s > 0");
    case RS_Q_POINT: return "P + s·V";
    default: return _("the object with the smallest s > 0");
    }
}

const char *rs_chk_hint(int q, int kind, int x, int y)
{
    switch (q) {
    case RS_Q_VV: return _("VV goes from the observer to the target: Pa − Po, not Po − Pa");
    case RS_Q_DXTV: return _("the order of the cross product VV × UP (UP × VV points left)");
    case RS_Q_DYTV: return _("the order of the cross product VV × DXTV (DXTV × VV points up)");
    case RS_Q_W: return _("tan takes radians: α/2·π/180; and VV's length, not VV itself");
    case RS_Q_H: return _("H = W·Ty/Tx keeps pixels square; divide as doubles, not ints");
    case RS_Q_RX: case RS_Q_RY: return _("divide as doubles: an int division drops the fraction");
    case RS_Q_DXTF: return _("DXTF = DXTV·RX: one pixel, in virtual units");
    case RS_Q_DYTF: return _("its sign: DYTF points down the picture, as DYTV does");
    case RS_Q_VV1: return _("minus Tx/2·DXTF, and Tx/2 as a double (Tx/2 in ints drops a half)");
    case RS_Q_VV0: return _("minus Ty/2·DYTF: the top of the screen, and Ty/2 as a double");
    case RS_Q_V:
        if (x == 0 && y == 0)
            return _("the half-pixel offset: pixel (0, 0)'s ray goes through its centre, "
                     "VV0 + ½·DXTF + ½·DYTF");
        if (x == 0)
            return _("the row reset: at the end of a row V goes back to the start of the row "
                     "(all three components), then one DYTF down");
        return _("one DXTF per pixel along the row");
    case RS_Q_A: return kind ? _("N·V, the normal against the ray's direction")
                             : _("a = V·V, not |V|");
    case RS_Q_B: return kind ? _("N·(P − Q): from the plane's point Q to the observer P")
                             : _("the factor 2, and P − C (from the centre to the observer)");
    case RS_Q_C: return _("c = |P − C|² − r²: the radius squared");
    case RS_Q_DELTA: return _("the factor 4 in b² − 4ac");
    case RS_Q_ROOTS:
        return kind ? _("s = −b/a: the sign")
                    : _("both roots over 2a, the smaller first; how many: 2 for Δ > 0, 1 for Δ = 0, 0 for Δ < 0");
    case RS_Q_S: return _("the nearest root: the smaller one with s > 0; a root with s ≤ 0 is "
                          "behind the observer");
    case RS_Q_POINT: return _("the point is P + s·V at the root chosen");
    default: return _("the object with the smallest s, among those hit in front (s > 0)");
    }
}

const char *rs_chk_function(int q, int kind)
{
    switch (q) {
    case RS_Q_VV: return "calc_VV";
    case RS_Q_DXTV: return "calc_DXTV";
    case RS_Q_DYTV: return "calc_DYTV";
    case RS_Q_W: case RS_Q_H: return "calc_screen";
    case RS_Q_RX: case RS_Q_RY: return "calc_RX_RY";
    case RS_Q_DXTF: return "calc_DXTF";
    case RS_Q_DYTF: return "calc_DYTF";
    case RS_Q_VV1: return "calc_VV1";
    case RS_Q_VV0: return "calc_VV0";
    case RS_Q_V: return "scan";
    case RS_Q_S: return "nearest_s";
    case RS_Q_POINT: return "hit_point";
    case RS_Q_NEAREST: return "intersec";
    case RS_Q_A: return kind ? "intersec_plane" : "intersec_sphere";
    default: return NULL;
    }
}

void rs_chk_reading_name(const rs_chk_reading *r, char *buf, size_t n)
{
    const char *formula = r->formula == RS_FORMULA_NAIVE ? _(", with the naive formulas") : "";
    if (r->slips == 0 && r->stepping == RS_STEPPING_DIRECT)
        snprintf(buf, n, _("the fixed reading (raystep's default)%s"), formula);
    else if (r->slips == 0)
        snprintf(buf, n, _("the fixed reading with V stepped by additions (--stepping %s)%s"),
                 rs_stepping_name((rs_stepping)r->stepping), formula);
    else if (r->slips == RS_SLIP_ALL && r->stepping == RS_STEPPING_INCREMENTAL)
        snprintf(buf, n, _("the lecture as printed (--as-written)%s"), formula);
    else {
        char slips[128];
        rs_errata_format(r->slips, slips, sizeof slips);
        snprintf(buf, n, _("the reading --errata %s --stepping %s%s"), slips,
                 rs_stepping_name((rs_stepping)r->stepping), formula);
    }
}

/* " at pixel (x, y), in FUNCTION" or " in FUNCTION", where the child was. */
static void where_text(const rs_chk_where *at, const int *kinds, char *buf, size_t n)
{
    const int kind = at->obj >= 0 && kinds ? kinds[at->obj] : 0;
    const char *fn = rs_chk_function(at->q, kind);
    buf[0] = '\0';
    if (at->q < 0)
        snprintf(buf, n, "%s", _(", while loading (a constructor)"));
    else if (at->x >= 0)
        snprintf(buf, n, _(" at pixel (%d, %d), in %s"), at->x, at->y, fn ? fn : "?");
    else
        snprintf(buf, n, _(", in %s"), fn ? fn : "?");
}

void rs_chk_stop_text(const rs_chk_outcome *o, const int *kinds, const rs_chk_limits *lim,
                      char *buf, size_t n)
{
    char where[256];
    where_text(&o->at, kinds, where, sizeof where);
    switch (o->end) {
    case RS_END_SIGNAL:
        if (o->sig == SIGSEGV || o->sig == SIGBUS)
            snprintf(buf, n, _("segmentation fault (%s)%s; memory is limited to %d MiB, so an "
                               "allocation beyond it returns NULL"),
                     o->sig == SIGSEGV ? "SIGSEGV" : "SIGBUS", where, lim->mem_mib);
        else if (o->sig == SIGFPE)
            snprintf(buf, n, _("arithmetic exception (SIGFPE: an integer division by 0?)%s"), where);
        else if (o->sig == SIGABRT)
            snprintf(buf, n, _("aborted (SIGABRT: a failed assert?)%s"), where);
        else
            snprintf(buf, n, _("killed by signal %d (%s)%s"), o->sig, strsignal(o->sig), where);
        break;
    case RS_END_CPU:
        snprintf(buf, n, _("over its %d s of CPU time (an endless loop?)%s"), lim->cpu_s, where);
        break;
    case RS_END_WALL:
        snprintf(buf, n, _("still running after %d s (an endless loop, or one that waits?)%s"),
                 lim->wall_s, where);
        break;
    case RS_END_FORBIDDEN: {
        const char *name = rs_chk_syscall_name(o->at.syscall);
        snprintf(buf, n, _("stopped at a forbidden system call, %s (a submission may not write "
                           "or remove files, start processes or signal others)%s"),
                 name ? name : "?", where);
        break;
    }
    case RS_END_EXIT:
        snprintf(buf, n, _("ended the program itself (exit status %d) before the scan was "
                           "over%s"), o->sig, where);
        break;
    case RS_END_LOAD:
        if (o->sig == 5)
            snprintf(buf, n, _("the file does not define %s (see raystep/student.h)"), o->msg);
        else
            snprintf(buf, n, _("the compiled file does not load: %s"), o->msg);
        break;
    case RS_END_SETUP:
        snprintf(buf, n, _("could not be run: %s"), o->msg);
        break;
    default:
        buf[0] = '\0';
    }
}

/* The numbers of a divergence: "(x, y, z)" or "x" or "x, y". */
static void numbers(const double *v, int dim, char *buf, size_t n)
{
    if (dim == 3)
        snprintf(buf, n, "(%.17g, %.17g, %.17g)", v[0], v[1], v[2]);
    else if (dim == 2)
        snprintf(buf, n, "%.17g, %.17g", v[0], v[1]);
    else
        snprintf(buf, n, "%.17g", v[0]);
}

/* Expected and got of a divergence into e and g. */
static void values(const rs_chk_div *d, char *e, char *g, size_t n)
{
    if (d->q == RS_Q_ROOTS) {
        char a[128];
        numbers(d->exp, d->exp_n > 1 ? 2 : 1, a, sizeof a);
        snprintf(e, n, d->exp_n ? _("%d roots: %s") : _("%d roots"), d->exp_n, a);
        numbers(d->got, d->got_n > 1 ? 2 : 1, a, sizeof a);
        snprintf(g, n, d->got_n ? _("%d roots: %s") : _("%d roots"), d->got_n, a);
    } else if (d->q == RS_Q_S) {
        numbers(d->exp, 1, e, n);
        numbers(d->got, 1, g, n);
        if (!d->exp_n)
            snprintf(e, n, "%s", _("none (no root with s > 0)"));
        if (!d->got_n)
            snprintf(g, n, "%s", _("none"));
    } else if (d->q == RS_Q_NEAREST) {
        char a[64];
        numbers(d->exp, 1, a, sizeof a);
        if (d->exp_n < 0)
            snprintf(e, n, "%s", _("no object (−1)"));
        else
            snprintf(e, n, _("object %d at s = %s"), d->exp_n, a);
        numbers(d->got, 1, a, sizeof a);
        if (d->got_n < 0)
            snprintf(g, n, "%s", _("no object (−1)"));
        else
            snprintf(g, n, _("object %d at s = %s"), d->got_n, a);
    } else {
        numbers(d->exp, d->dim, e, n);
        numbers(d->got, d->dim, g, n);
    }
}

/* The formula of q as the reading's slips have it, where they change it. */
static const char *reading_formula(int q, int kind, unsigned slips)
{
    if (q == RS_Q_DYTV && (slips & RS_SLIP_UPSIDE_DOWN))
        return "DYTV = (DXTV × VV)/|DXTV × VV|";
    if (q == RS_Q_H && (slips & RS_SLIP_SQUARE_SCREEN))
        return "H = W";
    if (q == RS_Q_V && (slips & RS_SLIP_CORNER_RAYS))
        return "V = VV0 + x·DXTF + y·DYTF";
    return rs_chk_formula(q, kind);
}

void rs_chk_print(const char *who, const char *scene, const rs_chk_result *res, const int *kinds)
{
    char reading[256];
    rs_chk_reading_name(&res->reading, reading, sizeof reading);
    const int usual = res->reading.slips == 0 && res->reading.stepping == RS_STEPPING_DIRECT &&
                      res->reading.formula == RS_FORMULA_STABLE;
    if (res->agrees) {
        char counts[160], q[64], px[64];
        snprintf(q, sizeof q, rs_ntr("%llu quantity", "%llu quantities",
                                     (unsigned long long)res->compared),
                 (unsigned long long)res->compared);
        snprintf(px, sizeof px, rs_ntr("%llu pixel", "%llu pixels", (unsigned long long)res->pixels),
                 (unsigned long long)res->pixels);
        snprintf(counts, sizeof counts, "%s, %s", q, px);
        printf(_("%s: every quantity agrees with the lecture on %s (%s)\n"), who, scene, counts);
        if (!usual)
            printf(_("  your program follows %s\n"), reading);
        return;
    }
    const rs_chk_div *d = &res->div;
    const int kind = d->obj >= 0 && kinds ? kinds[d->obj] : 0;
    printf(_("%s: the first divergence from the lecture on %s\n"), who, scene);
    if (!usual)
        printf(_("  your numbers follow %s; compared on that reading:\n"), reading);
    if (d->order) {
        if (d->got_n < 0)
            printf(_("  the scan loop: it stopped before pixel (%d, %d); every pixel, row by "
                     "row, must be cast once\n"), d->x, d->y);
        else
            printf(_("  the scan loop: pixel (%d, %d) came where pixel (%d, %d) was due; row "
                     "by row from the top, each row from the left\n"), d->exp_n, d->got_n,
                   d->x, d->y);
        return;
    }
    char e[256], g[256];
    values(d, e, g, sizeof e);
    printf(_("  step:      %s\n"), rs_chk_step(d->q, kind));
    if (d->x < 0)
        printf(_("  quantity:  %s\n"), rs_chk_name(d->q));
    else if (d->obj < 0)
        printf(_("  quantity:  %s at pixel (%d, %d)\n"), rs_chk_name(d->q), d->x, d->y);
    else
        printf(_("  quantity:  %s of object %d (%s) at pixel (%d, %d)\n"), rs_chk_name(d->q),
               d->obj, kind ? _("plane") : _("sphere"), d->x, d->y);
    if (d->line > 0)
        printf(_("  line:      %d\n"), d->line);
    printf(_("  expected:  %s\n"), e);
    printf(_("  got:       %s\n"), g);
    if (d->dim > 0 && d->tol > 0)
        printf(_("  tolerance: %.3g\n"), d->tol);
    printf(_("  formula:   %s\n"), reading_formula(d->q, kind, res->reading.slips));
    printf(_("  hint:      %s\n"), rs_chk_hint(d->q, kind, d->x, d->y));
}
