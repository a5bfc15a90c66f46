/*
 * options.c — core: reading the options that choose a reading of the lecture.
 *
 * The messages here are part of the command line's contract (scripts and
 * lessons match them), so each names the option, the bad word and the words
 * that would have been accepted.
 */
#include "options.h"

#include "msg.h"
#include "utf8.h"

#include <stdio.h>
#include <string.h>

const char rs_options_help[] = N_(
    "  --as-written          the lecture as printed: its slips and readings, incremental\n"
    "                        stepping\n"
    "  --errata LIST         exactly these, comma-separated (or all, none): the slips\n"
    "                        row-reset, upside-down; the readings square-screen, corner-rays\n"
    "  --stepping MODE       direct (V = VV0 + x·DXTF + y·DYTF), incremental (V = V + DXTF)\n"
    "                        or kahan (the same additions, Kahan-compensated)\n"
    "  --formula FAMILY      stable (default) or naive intersection formulas\n"
    "                        (a lit naive torus shadows itself, even at the origin)\n"
    "  --precision P         float, double (default), long or quad arithmetic\n");

rs_options rs_options_default(void)
{
    rs_options o;
    o.reading = rs_reading_fixed();
    o.formula = RS_FORMULA_STABLE;
    o.precision = -1;
    o.effects[0] = '\0';
    return o;
}

/* The user's word v as a message shows it: at most 64 bytes, anything not
 * printable UTF-8 as "\xNN" (utf8.h). */
static const char *shown(const char *v, char *buf, size_t n)
{
    size_t len = strlen(v);
    rs_utf8_escape(v, len > 64 ? 64 : len, buf, n);
    return buf;
}

/* Matches arg against `--name` or `--name=VALUE`. Returns 0 if it is neither,
 * 1 for the bare name, 2 for the joined form with *value pointing after '='. */
static int match(const char *arg, const char *name, const char **value)
{
    size_t len = strlen(name);
    if (strncmp(arg, name, len) != 0)
        return 0;
    if (arg[len] == '\0')
        return 1;
    if (arg[len] == '=') {
        *value = arg + len + 1;
        return 2;
    }
    return 0;
}

/* The values each valued option accepts, as its messages list them. */
static const char *const valued[] = {"--errata", "--stepping", "--formula", "--precision"};
static const char *const accepted[] = {
    N_("slips: row-reset, upside-down, square-screen, corner-rays"),
    N_("steppings: direct, incremental, kahan"),
    N_("formulas: stable, naive"),
    N_("precisions: float, double, long, quad"),
};

/* Parses a comma list of slips word by word, so that a bad list is reported
 * by the word at fault in the command line's own terms. */
static int parse_errata(const char *list, unsigned *bits, rs_error *e)
{
    unsigned out = 0;
    const char *p = list;
    for (;;) {
        const char *end = strchr(p, ',');
        size_t len = end ? (size_t)(end - p) : strlen(p);
        char word[64];
        unsigned b = 0;
        int ok = len < sizeof word;
        if (ok) {
            memcpy(word, p, len);
            word[len] = '\0';
            ok = rs_errata_parse(word, &b, NULL) == RS_OK;
        }
        if (!ok) {
            char w[300];
            rs_utf8_escape(p, len > 64 ? 64 : len, w, sizeof w);
            rs_error_set(e, RS_ERR_USAGE, NULL, 0, 0, "--errata: unknown slip '%.*s' (%s)",
                         (int)strlen(w), w, accepted[0]);
            return 0;
        }
        out |= b;
        if (!end)
            break;
        p = end + 1;
    }
    *bits = out;
    return 1;
}

rs_option_arg rs_options_read_arg(rs_options *o, int argc, char **argv, int *i, rs_error *e)
{
    const char *arg = argv[*i];
    const char *value = NULL;
    char w[300]; /* the value as a message shows it */
    int form = match(arg, "--as-written", &value);
    if (form == 1) {
        o->reading = rs_reading_as_written();
        (*i)++;
        return RS_OPTION_READ;
    }
    if (form == 2) {
        rs_error_set(e, RS_ERR_USAGE, NULL, 0, 0, "--as-written: takes no value (got '%s')",
                     shown(value, w, sizeof w));
        return RS_OPTION_BAD;
    }
    int which = -1;
    for (int k = 0; k < 4 && which < 0; k++) {
        form = match(arg, valued[k], &value);
        if (form)
            which = k;
    }
    if (which < 0)
        return RS_OPTION_OTHER;
    if (form == 1) {
        if (*i + 1 >= argc) {
            rs_error_set(e, RS_ERR_USAGE, NULL, 0, 0, "%s: missing value (%s)", valued[which],
                         accepted[which]);
            return RS_OPTION_BAD;
        }
        value = argv[*i + 1];
    }
    switch (which) {
    case 0: {
        unsigned bits;
        if (!parse_errata(value, &bits, e))
            return RS_OPTION_BAD;
        o->reading.errata = bits;
        break;
    }
    case 1:
        if (strcmp(value, "direct") == 0)
            o->reading.stepping = RS_STEPPING_DIRECT;
        else if (strcmp(value, "incremental") == 0)
            o->reading.stepping = RS_STEPPING_INCREMENTAL;
        else if (strcmp(value, "kahan") == 0)
            o->reading.stepping = RS_STEPPING_KAHAN;
        else {
            rs_error_set(e, RS_ERR_USAGE, NULL, 0, 0, "--stepping: unknown stepping '%s' (%s)",
                         shown(value, w, sizeof w), accepted[1]);
            return RS_OPTION_BAD;
        }
        break;
    case 3:
        /* The program's main has already chosen the build by this word;
         * here it is only checked and kept. */
        if ((o->precision = rs_precision_lookup(value)) < 0) {
            rs_error_set(e, RS_ERR_USAGE, NULL, 0, 0, "--precision: unknown precision '%s' (%s)",
                         shown(value, w, sizeof w), accepted[3]);
            return RS_OPTION_BAD;
        }
        break;
    default:
        if (strcmp(value, rs_formula_name(RS_FORMULA_STABLE)) == 0)
            o->formula = RS_FORMULA_STABLE;
        else if (strcmp(value, rs_formula_name(RS_FORMULA_NAIVE)) == 0)
            o->formula = RS_FORMULA_NAIVE;
        else {
            rs_error_set(e, RS_ERR_USAGE, NULL, 0, 0, "--formula: unknown formula '%s' (%s)",
                         shown(value, w, sizeof w), accepted[2]);
            return RS_OPTION_BAD;
        }
        break;
    }
    *i += form == 1 ? 2 : 1;
    return RS_OPTION_READ;
}
