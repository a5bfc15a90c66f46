/*
 * report.c — front: the program's messages on standard error (commands.h):
 * a message in the current language after "raystep: ", an error, a scene's
 * error and warnings with their file:line:col, an export's progress.
 *
 * Every command (cmd_*.c) and main.c call these; they call none of them.
 */
#include <stdarg.h>
#include <stdio.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "base/i18n.h"
#include "commands.h"
#include "core/utf8.h"
#include "draw/file.h"

/* Writes one line of a message to stderr with its newline. A file name, an
 * argument or a word from a file may hold any bytes: those that are not
 * UTF-8, and control characters, are written as "\xNN" (core/utf8.h), so
 * that nothing raw reaches the terminal. */
static void put_message(const char *text)
{
    char out[4 * 1536 + 1];
    rs_utf8_escape(text, strlen(text), out, sizeof out);
    fprintf(stderr, "%s\n", out);
}

void rs_report(const char *fmt, ...)
{
    char line[1536];
    va_list ap;
    va_start(ap, fmt);
    int n = snprintf(line, sizeof line, "raystep: ");
    vsnprintf(line + n, sizeof line - (size_t)n, _(fmt), ap);
    va_end(ap);
    put_message(line);
}

void rs_report_progress(int done, long total, const char *name, int last)
{
    if (total == 1 || total == 0 || !isatty(2))
        return;
    static struct timespec then;
    struct timespec now;
    clock_gettime(CLOCK_MONOTONIC, &now);
    const double since = (double)(now.tv_sec - then.tv_sec) + 1e-9 * (double)(now.tv_nsec - then.tv_nsec);
    if (!last && done > 1 && since < 0.1) /* a terminal needs no more than ten lines a second */
        return;
    then = now;
    if (total > 0)
        fprintf(stderr, "\rraystep: export: %d/%ld %s\033[K%s", done, total, name, last ? "\n" : "");
    else
        fprintf(stderr, "\rraystep: export: %d %s\033[K%s", done, name, last ? "\n" : "");
    fflush(stderr);
}

void rs_report_error(const rs_error *e)
{
    char line[1536];
    int n = snprintf(line, sizeof line, "raystep: ");
    rs_error_format_tr(e, rs_tr, line + n, sizeof line - (size_t)n);
    put_message(line);
    if (rs_file_read_only(e))
        rs_report("--force replaces a read-only file (its permissions are kept)");
}

void rs_report_scene_error(rs_error *e, const char *scene)
{
    char line[1536];
    if (!e->file[0])
        snprintf(e->file, sizeof e->file, "%s", scene);
    rs_error_format_tr(e, rs_tr, line, sizeof line);
    put_message(line);
}

void rs_report_warning(const char *file, const rs_error *w)
{
    char msg[1024], line[1536];
    rs_error_text(w, rs_tr, msg, sizeof msg);
    snprintf(line, sizeof line, "%s:%d:%d: %s %s", file, w->line, w->col, _("warning:"), msg);
    put_message(line);
}

void rs_report_more_warnings(const char *file, int more)
{
    char line[1536];
    if (more <= 0)
        return;
    snprintf(line, sizeof line, _("%s: %d more warnings\n"), file, more);
    line[strcspn(line, "\n")] = '\0';
    put_message(line);
}
