/*
 * error.c — core: filling, translating and formatting rs_error values.
 *
 * rs_error_set formats the English message as printf would and also keeps
 * each argument formatted by its own conversion ("%.*s" with 40 becomes
 * "%.40s" applied alone). rs_error_text then walks the translated format and
 * puts the kept arguments where its conversions are, in order or by
 * position ("%2$s"), which is all a translation may change.
 */
#include "error.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

/* One printf conversion: where it ends, its argument position (0: next),
 * its conversion letter and the length modifier. */
typedef struct spec {
    const char *end;
    int pos;
    char conv;
    char len[3];
    int star_w, star_p; /* width / precision given as '*' */
    char text[32];      /* the conversion without position, '*'s kept */
} spec;

/* Reads the conversion that starts at p (just after '%'). Returns 0 if it is
 * not one this module knows (the message is then kept only in English). */
static int read_spec(const char *p, spec *s)
{
    memset(s, 0, sizeof *s);
    const char *q = p;
    int pos = 0;
    while (*q >= '0' && *q <= '9')
        pos = pos * 10 + (*q++ - '0');
    if (*q == '$' && pos > 0)
        p = ++q;
    else
        pos = 0, q = p;
    s->pos = pos;
    while (*q && strchr("-+ #0", *q))
        q++;
    if (*q == '*')
        s->star_w = 1, q++;
    while (*q >= '0' && *q <= '9')
        q++;
    if (*q == '.') {
        q++;
        if (*q == '*')
            s->star_p = 1, q++;
        while (*q >= '0' && *q <= '9')
            q++;
    }
    int l = 0;
    while (*q && strchr("hlLzjt", *q) && l < 2)
        s->len[l++] = *q++;
    if (!*q || !strchr("diouxXcsfFeEgGaAp", *q))
        return 0;
    s->conv = *q;
    s->end = q + 1;
    size_t n = (size_t)(s->end - p);
    if (n + 2 > sizeof s->text)
        return 0;
    s->text[0] = '%';
    memcpy(s->text + 1, p, n);
    s->text[n + 1] = '\0';
    return 1;
}

/* Formats the next argument of ap by conversion s into out. */
static void format_one(const spec *s, va_list *ap, char *out, size_t n)
{
    int w = s->star_w ? va_arg(*ap, int) : 0;
    int pr = s->star_p ? va_arg(*ap, int) : 0;
    char f[48];
    /* Fold the '*'s into the text: "%.*s" with 40 is "%.40s". */
    size_t o = 0;
    int stars = 0;
    for (const char *c = s->text; *c && o + 12 < sizeof f; c++) {
        if (*c == '*')
            o += (size_t)snprintf(f + o, sizeof f - o, "%d", stars++ == 0 && s->star_w ? w : pr);
        else
            f[o++] = *c;
    }
    f[o] = '\0';
    const int l = s->len[0] == 'l' ? (s->len[1] == 'l' ? 2 : 1) : s->len[0] == 'z' ? 3 : 0;
    switch (s->conv) {
    case 'd': case 'i': case 'c':
        if (l == 2) snprintf(out, n, f, va_arg(*ap, long long));
        else if (l == 1) snprintf(out, n, f, va_arg(*ap, long));
        else if (l == 3) snprintf(out, n, f, va_arg(*ap, size_t));
        else snprintf(out, n, f, va_arg(*ap, int));
        break;
    case 'o': case 'u': case 'x': case 'X':
        if (l == 2) snprintf(out, n, f, va_arg(*ap, unsigned long long));
        else if (l == 1) snprintf(out, n, f, va_arg(*ap, unsigned long));
        else if (l == 3) snprintf(out, n, f, va_arg(*ap, size_t));
        else snprintf(out, n, f, va_arg(*ap, unsigned));
        break;
    case 's': snprintf(out, n, f, va_arg(*ap, const char *)); break;
    case 'p': snprintf(out, n, f, va_arg(*ap, void *)); break;
    default:
        if (s->len[0] == 'L') snprintf(out, n, f, va_arg(*ap, long double));
        else snprintf(out, n, f, va_arg(*ap, double));
        break;
    }
}

/* Keeps fmt's arguments apart in e; gives up (fmt NULL) on anything odd. */
static void keep_args(rs_error *e, const char *fmt, va_list ap)
{
    va_list aq;
    va_copy(aq, ap);
    e->fmt = fmt;
    e->nargs = 0;
    for (const char *p = fmt; *p; p++) {
        if (*p != '%')
            continue;
        if (p[1] == '%') {
            p++;
            continue;
        }
        spec s;
        if (!read_spec(p + 1, &s) || s.pos || e->nargs >= RS_ERROR_ARGS) {
            e->fmt = NULL;
            break;
        }
        e->arg_is_text[e->nargs] = s.conv == 's';
        format_one(&s, &aq, e->arg[e->nargs], sizeof e->arg[0]);
        e->nargs++;
        p = s.end - 1;
    }
    va_end(aq);
}

rs_status rs_error_setv(rs_error *e, rs_status st, const char *file, int line, int col,
                        const char *fmt, va_list ap)
{
    if (!e)
        return st;
    snprintf(e->file, sizeof e->file, "%s", file ? file : "");
    e->line = line;
    e->col = col;
    e->status = st;
    va_list aq;
    va_copy(aq, ap);
    keep_args(e, fmt, aq);
    va_end(aq);
    vsnprintf(e->msg, sizeof e->msg, fmt, ap);
    return st;
}

rs_status rs_error_set(rs_error *e, rs_status st, const char *file, int line, int col,
                       const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    rs_error_setv(e, st, file, line, col, fmt, ap);
    va_end(ap);
    return st;
}

void rs_error_text(const rs_error *e, rs_translate_fn tr, char *buf, size_t n)
{
    const char *f = e->fmt && tr ? tr(e->fmt) : NULL;
    if (!f || f == e->fmt || n == 0) {
        snprintf(buf, n, "%s", e->msg);
        return;
    }
    size_t o = 0;
    int next = 0;
    for (const char *p = f; *p && o + 1 < n;) {
        spec s;
        if (*p != '%') {
            buf[o++] = *p++;
            continue;
        }
        if (p[1] == '%') {
            buf[o++] = '%';
            p += 2;
            continue;
        }
        int i = read_spec(p + 1, &s) ? (s.pos ? s.pos - 1 : next++) : -1;
        if (i < 0 || i >= e->nargs) { /* a translation that does not fit its arguments */
            snprintf(buf, n, "%s", e->msg);
            return;
        }
        /* A phrase given as %s ("the end of the line") is a message too; a
         * single word (a statement, an option, the user's word) is kept. */
        const char *a = e->arg_is_text[i] && strchr(e->arg[i], ' ') ? tr(e->arg[i]) : e->arg[i];
        int w = snprintf(buf + o, n - o, "%s", a);
        o = w < 0 ? o : o + (size_t)w >= n ? n - 1 : o + (size_t)w;
        p = s.end;
    }
    buf[o] = '\0';
}

void rs_error_format_tr(const rs_error *e, rs_translate_fn tr, char *buf, size_t n)
{
    char m[sizeof e->msg * 2];
    rs_error_text(e, tr, m, sizeof m);
    if (!e->file[0])
        snprintf(buf, n, "%s", m);
    else if (e->line <= 0)
        snprintf(buf, n, "%s: %s", e->file, m);
    else if (e->col <= 0)
        snprintf(buf, n, "%s:%d: %s", e->file, e->line, m);
    else
        snprintf(buf, n, "%s:%d:%d: %s", e->file, e->line, e->col, m);
}

void rs_error_format(const rs_error *e, char *buf, size_t n) { rs_error_format_tr(e, NULL, buf, n); }
