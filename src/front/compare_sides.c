/*
 * compare_sides.c — front: the two settings of a comparison, read from the
 * command line (compare_sides.h).
 */
#include "compare_sides.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/i18n.h"
#include "commands.h"
#include "core/door.h"

int rs_split_words(const char *text, char *buf, size_t n, char **words, int max)
{
    int count = 0;
    size_t o = 0;
    const char *p = text;
    if (n < strlen(text) + 1 + (size_t)max)
        return -2;
    for (;;) {
        while (*p == ' ' || *p == '\t' || *p == '\n')
            p++;
        if (!*p)
            return count;
        if (count == max)
            return -2;
        words[count++] = buf + o;
        while (*p && *p != ' ' && *p != '\t' && *p != '\n') {
            if (*p == '\'') {
                const char *end = strchr(p + 1, '\'');
                if (!end)
                    return -1;
                memcpy(buf + o, p + 1, (size_t)(end - p - 1));
                o += (size_t)(end - p - 1);
                p = end + 1;
            } else if (*p == '"') {
                for (p++; *p != '"'; p++) {
                    if (!*p)
                        return -1;
                    if (*p == '\\' && p[1] == '\n')
                        p++;
                    else if (*p == '\\' && p[1] && strchr("\"\\$`", p[1]))
                        buf[o++] = *++p;
                    else
                        buf[o++] = *p;
                }
                p++;
            } else if (*p == '\\') {
                if (p[1])
                    buf[o++] = *++p;
                p++;
            } else {
                buf[o++] = *p++;
            }
        }
        buf[o++] = '\0';
    }
}

/* 1 if arg is --effects or --effects=WORDS (a side's option, not a
 * reading option every command reads). */
static int is_effects(const char *arg)
{
    return strcmp(arg, "--effects") == 0 || strncmp(arg, "--effects=", 10) == 0;
}

int rs_sides_take(rs_sides *s, int argc, char **argv, int *i, const char *cmd)
{
    const char *arg = argv[*i];
    if (is_effects(arg)) { /* for both sides: read with each side's words */
        const int from = *i;
        *i += strchr(arg, '=') || *i + 1 >= argc ? 1 : 2;
        s->effects = 1;
        return rs_sides_keep(s, argv, from, *i, cmd) ? 1 : -1;
    }
    const int left = strcmp(arg, "--left") == 0, right = strcmp(arg, "--right") == 0;
    if (!left && !right && strncmp(arg, "--left=", 7) != 0 && strncmp(arg, "--right=", 8) != 0)
        return 0;
    const char *v;
    if (left || right) {
        if (*i + 1 >= argc) {
            rs_report("%s: %s needs the side's reading options in one word, e.g. %s \"--precision float\"",
                      cmd, arg, arg);
            return -1;
        }
        v = argv[*i + 1];
        *i += 2;
    } else {
        v = strchr(arg, '=') + 1;
        *i += 1;
    }
    if (arg[2] == 'l')
        s->left = v;
    else
        s->right = v;
    return 1;
}

int rs_sides_keep(rs_sides *s, char **argv, int from, int to, const char *cmd)
{
    for (int k = from; k < to; k++) {
        if (s->nwords == RS_SIDES_WORDS) {
            rs_report("%s: too many reading options", cmd);
            return 0;
        }
        s->as_written |= strcmp(argv[k], "--as-written") == 0;
        s->words[s->nwords++] = argv[k];
    }
    return 1;
}

int rs_sides_arg(rs_sides *s, int argc, char **argv, int *i, const char *cmd)
{
    const int took = rs_sides_take(s, argc, argv, i, cmd);
    if (took)
        return took;
    rs_options scratch = rs_options_default();
    rs_error e;
    const int from = *i;
    const rs_option_arg t = rs_options_read_arg(&scratch, argc, argv, i, &e);
    if (t == RS_OPTION_OTHER)
        return 0;
    if (t == RS_OPTION_BAD) {
        rs_report_error(&e);
        return -1;
    }
    return rs_sides_keep(s, argv, from, *i, cmd) ? 1 : -1;
}

void rs_sides_title(const rs_options *o, char *buf, size_t n)
{
    char slips[128], list[192] = "", word[224];
    rs_errata_format(o->reading.errata, slips, sizeof slips);
    /* the slips as a title reads them: "as written (row-reset, upside-down)" */
    for (const char *c = slips; *c && strlen(list) + 3 < sizeof list; c++)
        strncat(list, *c == ',' ? ", " : (char[2]){*c, 0}, sizeof list - strlen(list) - 1);
    if (strcmp(slips, "none") == 0)
        snprintf(word, sizeof word, "%s", _("fixed"));
    else
        snprintf(word, sizeof word, "%s (%s)", _("as written"), list);
    const int p = o->precision >= 0 ? o->precision : rs_precision_default;
    snprintf(buf, n, "%s, %s, %s, %s%s%s", rs_precision_name(p), word,
             rs_stepping_name(o->reading.stepping), rs_formula_name(o->formula),
             o->effects[0] ? ", effects " : "", o->effects);
}

/* Reads --effects WORDS (or --effects=WORDS) at words[*i] into o: 1 with
 * *i past it, or 0 after saying what is wrong. The words are checked
 * against the scene when the side's core is opened (rs_sides_effects). */
static int read_effects(rs_options *o, int n, char **words, int *i, const char *cmd, const char *side)
{
    const char *eq = strchr(words[*i], '=');
    const char *v = eq ? eq + 1 : *i + 1 < n ? words[*i + 1] : NULL;
    if (!v || !v[0]) {
        rs_report("%s: %s: --effects needs the words of an effects statement, e.g. "
                  "--effects \"lambert shadows\" (or none)",
                  cmd, side);
        return 0;
    }
    if (strlen(v) >= sizeof o->effects) {
        rs_report("%s: %s: --effects: the words are longer than %d bytes", cmd, side,
                  (int)sizeof o->effects - 1);
        return 0;
    }
    snprintf(o->effects, sizeof o->effects, "%s", v);
    *i += eq ? 1 : 2;
    return 1;
}

/* Reads words[0 .. n) into *o as reading options, but --as-written where
 * skip_as_written: 1, or 0 after saying which word is wrong and on which
 * side. */
static int read_words(rs_options *o, int n, char **words, int skip_as_written, const char *cmd,
                      const char *side)
{
    for (int i = 0; i < n;) {
        rs_error e;
        const char *w = words[i];
        if (skip_as_written && strcmp(w, "--as-written") == 0) {
            i++;
            continue;
        }
        if (is_effects(w)) {
            if (!read_effects(o, n, words, &i, cmd, side))
                return 0;
            continue;
        }
        const rs_option_arg t = rs_options_read_arg(o, n, words, &i, &e);
        if (t == RS_OPTION_BAD) {
            char msg[1024];
            rs_error_text(&e, rs_tr, msg, sizeof msg);
            rs_report("%s: %s: %s", cmd, side, msg);
            return 0;
        }
        if (t == RS_OPTION_OTHER) {
            rs_report("%s: %s: '%s' is not a reading option (--as-written, --errata, --stepping, "
                      "--formula, --precision, --effects)",
                      cmd, side, w);
            return 0;
        }
    }
    return 1;
}

/* One side: as written when implied, the line's words (the right without
 * --as-written), then its own. */
static int side(rs_options *o, const rs_sides *s, int implied, int left, const char *text,
                const char *cmd, const char *name)
{
    *o = rs_options_default();
    if (implied)
        o->reading = rs_reading_as_written();
    if (!read_words(o, s->nwords, (char **)s->words, !left, cmd, name))
        return 0;
    if (!text)
        return 1;
    const size_t len = strlen(text);
    char *buf = malloc(len + 1 + RS_SIDES_WORDS);
    char *words[RS_SIDES_WORDS];
    if (!buf) {
        rs_report("%s: out of memory", cmd);
        return 0;
    }
    const int n = rs_split_words(text, buf, len + 1 + RS_SIDES_WORDS, words, RS_SIDES_WORDS);
    int ok = n >= 0;
    if (n == -1)
        rs_report("%s: %s \"%s\": a quote is not closed", cmd, name, text);
    else if (n == -2)
        rs_report("%s: %s: too many words", cmd, name);
    ok = ok && read_words(o, n, words, 0, cmd, name);
    free(buf);
    return ok;
}

int rs_sides_resolve(const rs_sides *s, rs_options *left, rs_options *right, const char *cmd)
{
    const int implied = !s->left && !s->right && !s->as_written;
    return side(left, s, implied, 1, s->left, cmd, "--left") &&
           side(right, s, 0, 0, s->right, cmd, "--right");
}

int rs_sides_effects(rs_cmp_side s, const rs_options *o, const char *cmd, const char *side)
{
    if (!o->effects[0])
        return RS_EXIT_OK;
    rs_error e;
    const rs_status st = rs_cmp_effects(s, o->effects, o->reading, o->formula, &e);
    if (st == RS_OK)
        return RS_EXIT_OK;
    char msg[1024];
    rs_error_text(&e, rs_tr, msg, sizeof msg);
    const char *m = strncmp(msg, "effects: ", 9) == 0 ? msg + 9 : msg; /* said once */
    rs_report("%s: %s: --effects \"%s\": %s", cmd, side, o->effects, m);
    return st == RS_ERR_NOMEM ? RS_EXIT_IO : RS_EXIT_INPUT;
}
