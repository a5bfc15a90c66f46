/*
 * lesson_report.c — front: the report of `raystep lesson --check`, plain,
 * TAP 13 (--tap) or JUnit (--junit FILE), as lesson_report.h says.
 *
 * The plain report is for the author: every failure as "FILE:LINE: message"
 * on stderr, in the current language, and "FILE: 3 steps, 1 slide: every
 * expectation holds" on stdout for a lesson that holds. TAP and JUnit are
 * for a course's CI: everything on stdout (TAP) or in the file (JUnit), in
 * the C locale's words and numbers (the command runs the lessons in English
 * for them). Every report ends with "N passed, N failed" on stdout, the
 * same words in every language, for a script to read.
 */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/i18n.h"
#include "commands.h"
#include "draw/file.h"
#include "lesson_report.h"

/* One line of the report: an expectation, a prediction, or a lesson's error. */
typedef struct verdict {
    int lesson;  /* index into lessons */
    int line;    /* 0 if it has none */
    int ok;
    int error;   /* 1: the lesson's error, not an expectation */
    char *file;
    char *what;
} verdict;

struct rs_lesson_report {
    int tap;
    const char *junit;
    int passed, failed;
    int failed_before; /* failed when the current lesson began */
    char **lessons;
    int nlessons;
    verdict *v; /* kept for the JUnit file only */
    int nv, cap;
    int oom;
};

rs_lesson_report *rs_lesson_report_new(int tap, const char *junit)
{
    rs_lesson_report *r = calloc(1, sizeof *r);
    if (r && tap)
        printf("TAP version 13\n");
    if (r) {
        r->tap = tap;
        r->junit = junit;
    }
    return r;
}

static char *copy(rs_lesson_report *r, const char *s)
{
    char *c = malloc(strlen(s) + 1);
    if (!c)
        r->oom = 1;
    else
        strcpy(c, s);
    return c;
}

void rs_lesson_report_begin(rs_lesson_report *r, const char *path)
{
    r->failed_before = r->failed;
    char **ls = realloc(r->lessons, (size_t)(r->nlessons + 1) * sizeof *ls);
    if (!ls) {
        r->oom = 1;
        return;
    }
    r->lessons = ls;
    ls[r->nlessons++] = copy(r, path);
}

/* Keeps a verdict for the JUnit file. */
static void keep(rs_lesson_report *r, const char *file, int line, int ok, int error, const char *what)
{
    if (!r->junit || r->nlessons == 0)
        return;
    if (r->nv == r->cap) {
        const int cap = r->cap ? 2 * r->cap : 64;
        verdict *v = realloc(r->v, (size_t)cap * sizeof *v);
        if (!v) {
            r->oom = 1;
            return;
        }
        r->v = v;
        r->cap = cap;
    }
    r->v[r->nv++] = (verdict){r->nlessons - 1, line, ok, error, copy(r, file), copy(r, what)};
}

/* s as a TAP YAML block's double-quoted scalar. */
static void yaml_string(const char *s)
{
    putchar('"');
    for (; *s; s++) {
        if (*s == '"' || *s == '\\')
            printf("\\%c", *s);
        else if ((unsigned char)*s < 0x20)
            printf("\\x%02X", (unsigned)(unsigned char)*s);
        else
            putchar(*s);
    }
    putchar('"');
}

/* A TAP test line, with a YAML block of the failure's place and message. */
static void tap_line(const rs_lesson_report *r, const char *file, int line, int ok, const char *what)
{
    const int n = r->passed + r->failed;
    if (line > 0)
        printf("%sok %d - %s:%d: %s\n", ok ? "" : "not ", n, file, line, what);
    else
        printf("%sok %d - %s: %s\n", ok ? "" : "not ", n, file, what);
    if (ok)
        return;
    printf("  ---\n  message: ");
    yaml_string(what);
    printf("\n  file: ");
    yaml_string(file);
    if (line > 0)
        printf("\n  line: %d", line);
    printf("\n  ...\n");
}

void rs_lesson_report_check(void *user, const char *file, int line, int ok, const char *what)
{
    rs_lesson_report *r = user;
    if (ok)
        r->passed++;
    else
        r->failed++;
    keep(r, file, line, ok, 0, what);
    if (r->tap)
        tap_line(r, file, line, ok, what);
    else if (!ok)
        fprintf(stderr, "%s:%d: %s\n", file, line, what);
}

/* A lesson's run error holds its "FILE:LINE: " in its message (lesson.h):
 * the message after it, or NULL if e is an error of another kind. */
static const char *after_place(const rs_error *e)
{
    const size_t n = strlen(e->file);
    if (!n || strncmp(e->msg, e->file, n) != 0 || e->msg[n] != ':')
        return NULL;
    const char *m = e->msg + n + 1;
    while (*m >= '0' && *m <= '9')
        m++;
    return *m == ':' ? m + 1 + (m[1] == ' ') : NULL;
}

void rs_lesson_report_end(rs_lesson_report *r, int steps, int slides, const rs_error *e)
{
    const char *path = r->nlessons && r->lessons[r->nlessons - 1] ? r->lessons[r->nlessons - 1] : "";
    if (e) {
        r->failed++;
        char m[sizeof e->msg];
        const char *bare = after_place(e);
        if (bare)
            snprintf(m, sizeof m, "%s", bare);
        else /* a machine's report in the messages' own words */
            rs_error_text(e, r->tap || r->junit ? NULL : rs_tr, m, sizeof m);
        const char *file = e->file[0] ? e->file : path;
        keep(r, file, e->line, 0, 1, m);
        if (r->tap)
            tap_line(r, file, e->line, 0, m);
        else if (bare)
            fprintf(stderr, "%s\n", e->msg);
        else
            rs_report_error(e);
        return;
    }
    if (r->tap) { /* a comment of the C locale's, in no language's plural */
        printf("# %s: steps %d, slides %d\n", path, steps, slides);
        return;
    }
    char st[64], sl[64];
    snprintf(st, sizeof st, rs_ntr("%d step", "%d steps", (unsigned long long)steps), steps);
    snprintf(sl, sizeof sl, rs_ntr("%d slide", "%d slides", (unsigned long long)slides), slides);
    if (r->failed == r->failed_before)
        printf(_("%s: %s, %s: every expectation holds\n"), path, st, sl);
}

/* s with XML's five characters escaped, and control bytes (which XML 1.0
 * cannot hold) as U+FFFD. */
static void xml_add(FILE *f, const char *s)
{
    for (; *s; s++)
        switch (*s) {
        case '&': fputs("&amp;", f); break;
        case '<': fputs("&lt;", f); break;
        case '>': fputs("&gt;", f); break;
        case '"': fputs("&quot;", f); break;
        case '\'': fputs("&apos;", f); break;
        default:
            if ((unsigned char)*s < 0x20 && *s != '\t' && *s != '\n')
                fputs("\xEF\xBF\xBD", f);
            else
                fputc(*s, f);
        }
}

/* The JUnit file's text: a testsuite per lesson, a testcase per verdict. */
static void junit_text(const rs_lesson_report *r, FILE *f)
{
    fprintf(f, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites tests=\"%d\" failures=\"%d\">\n",
            r->passed + r->failed, r->failed);
    for (int s = 0; s < r->nlessons; s++) {
        int tests = 0, failures = 0, errors = 0;
        for (int i = 0; i < r->nv; i++)
            if (r->v[i].lesson == s) {
                tests++;
                failures += !r->v[i].ok && !r->v[i].error;
                errors += r->v[i].error;
            }
        fputs("  <testsuite name=\"", f);
        xml_add(f, r->lessons[s] ? r->lessons[s] : "");
        fprintf(f, "\" tests=\"%d\" failures=\"%d\" errors=\"%d\">\n", tests, failures, errors);
        for (int i = 0; i < r->nv; i++) {
            const verdict *v = &r->v[i];
            if (v->lesson != s || !v->file || !v->what)
                continue;
            /* "FILE:LINE: expect DXTF" for a check that holds; a failure's
             * why is its message */
            char name[700];
            if (v->line > 0 && v->ok)
                snprintf(name, sizeof name, "%s:%d: %s", v->file, v->line, v->what);
            else if (v->line > 0)
                snprintf(name, sizeof name, "%s:%d", v->file, v->line);
            else
                snprintf(name, sizeof name, "%s", v->file);
            fputs("    <testcase classname=\"", f);
            xml_add(f, r->lessons[s] ? r->lessons[s] : "");
            fputs("\" name=\"", f);
            xml_add(f, name);
            fputs(v->ok ? "\"/>\n" : "\">\n", f);
            if (v->ok)
                continue;
            fprintf(f, "      <%s message=\"", v->error ? "error" : "failure");
            xml_add(f, v->what);
            fprintf(f, "\"/>\n    </testcase>\n");
        }
        fputs("  </testsuite>\n", f);
    }
    fputs("</testsuites>\n", f);
}

/* Writes the JUnit file whole or not at all (draw/file.h). 0 on success. */
static int write_junit(const rs_lesson_report *r)
{
    char *text = NULL;
    size_t len = 0;
    FILE *m = open_memstream(&text, &len);
    if (!m) {
        rs_report("--junit: %s", strerror(errno));
        return -1;
    }
    junit_text(r, m);
    if (fclose(m) != 0 || !text) {
        free(text);
        rs_report("--junit: %s", strerror(ENOMEM));
        return -1;
    }
    rs_file f;
    rs_error e;
    rs_status st = rs_file_open(&f, r->junit, 0, &e);
    if (st == RS_OK) {
        const cairo_status_t cs = rs_file_write(&f, (const unsigned char *)text, (unsigned)len);
        st = rs_file_finish(&f, cs, &e);
        if (st == RS_OK)
            st = rs_file_commit(&f, &e);
        if (st != RS_OK)
            rs_file_discard(&f);
    }
    free(text);
    if (st != RS_OK)
        rs_report_error(&e);
    return st == RS_OK ? 0 : -1;
}

int rs_lesson_report_finish(rs_lesson_report *r)
{
    if (r->tap)
        printf("1..%d\n", r->passed + r->failed);
    printf("%d passed, %d failed\n", r->passed, r->failed);
    int status = r->failed ? RS_EXIT_INPUT : RS_EXIT_OK;
    if (r->oom) {
        rs_report("out of memory");
        status = RS_EXIT_IO;
    } else if (r->junit && write_junit(r) != 0) {
        status = RS_EXIT_IO;
    }
    if (fflush(stdout) != 0 || ferror(stdout)) { /* a full disk or a closed pipe is said */
        rs_report("cannot write to standard output: %s", strerror(errno));
        status = RS_EXIT_IO;
    }
    for (int i = 0; i < r->nv; i++) {
        free(r->v[i].file);
        free(r->v[i].what);
    }
    for (int i = 0; i < r->nlessons; i++)
        free(r->lessons[i]);
    free(r->v);
    free(r->lessons);
    free(r);
    return status;
}
