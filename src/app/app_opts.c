/*
 * app_opts.c — app: the window's command line (app_opts.h): its options, and
 * the default scene looked for from any folder.
 */
#include "app/app_opts.h"

#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "core/options.h"
#include "core/utf8.h"
#include "base/i18n.h"
#include "base/where.h"

#define DEFAULT_SCENE "scenes/lecture.scene"

void rs_app_report(const rs_error *e)
{
    char line[1536];
    rs_error_format_tr(e, rs_tr, line, sizeof line);
    rs_app_say("raystep: %s\n", line);
}

void rs_app_say(const char *fmt, ...)
{
    char line[1536], out[4 * sizeof line + 1];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(line, sizeof line, fmt, ap);
    va_end(ap);
    size_t n = strlen(line);
    if (n && line[n - 1] == '\n')
        line[--n] = '\0';
    rs_utf8_escape(line, n, out, sizeof out);
    fprintf(stderr, "%s\n", out);
}

int rs_app_int(const char *s, long lo, long hi, int *out)
{
    char *end;
    errno = 0;
    const long v = strtol(s, &end, 10);
    if (end == s || *end != '\0' || errno == ERANGE || v < lo || v > hi)
        return 0;
    *out = (int)v; /* lo..hi lie within int: the callers' ranges */
    return 1;
}

int rs_app_pair(const char *v, long lo, long hi, int *a, int *b)
{
    char first[24];
    const size_t n = strcspn(v, "xX");
    if (v[n] == '\0' || n >= sizeof first)
        return 0;
    memcpy(first, v, n);
    first[n] = '\0';
    int x, y;
    if (!rs_app_int(first, lo, hi, &x) || !rs_app_int(v + n + 1, lo, hi, &y))
        return 0;
    *a = x, *b = y;
    return 1;
}

/* The value of option `name` at argv[*i], as "--name VALUE" or "--name=VALUE";
 * NULL if argv[*i] is not that option. *missing is set when the value is. */
static const char *value_of(const char *name, int argc, char **argv, int *i, int *missing)
{
    size_t n = strlen(name);
    if (strncmp(argv[*i], name, n) != 0)
        return NULL;
    if (argv[*i][n] == '=')
        return argv[*i] + n + 1;
    if (argv[*i][n] != '\0')
        return NULL;
    if (*i + 1 >= argc) {
        *missing = 1;
        return NULL;
    }
    return argv[++*i];
}

/* The default scene, from any folder: in the current directory (a source
 * tree), beside the program as `make install` and the Debian package lay it
 * out (PREFIX/bin/raystep and PREFIX/share/raystep/scenes, so a DESTDIR
 * copy works too), in a source tree's build/, or where PREFIX says. NULL if
 * none can be read; `tried` then lists where it looked. */
static const char *default_scene(char *tried, size_t n)
{
    static char found[1024];
    char dir[800];
    rs_exe_dir(dir, sizeof dir);
    const char *where[4][2] = {{"", DEFAULT_SCENE}, {NULL, NULL}, {NULL, NULL}, {NULL, NULL}};
    int m = 1;
    if (dir[0]) {
        where[m][0] = dir, where[m++][1] = "../share/raystep/" DEFAULT_SCENE;
        where[m][0] = dir, where[m++][1] = "../" DEFAULT_SCENE;
    }
#ifdef RS_DATADIR
    where[m][0] = "", where[m++][1] = RS_DATADIR "/" DEFAULT_SCENE;
#endif
    tried[0] = '\0';
    for (int i = 0; i < m; i++) {
        snprintf(found, sizeof found, "%s%s", where[i][0], where[i][1]);
        if (access(found, R_OK) == 0)
            return found;
        size_t at = strlen(tried);
        snprintf(tried + at, n - at, "%s%s", at ? ", " : "", found);
    }
    return NULL;
}

/* The program's default precision (rs_precision_default, one/main.c's),
 * or in a program that holds fewer precisions (a test), the first it holds. */
static int default_precision(void)
{
    if (rs_door_of(rs_precision_default))
        return rs_precision_default;
    for (int p = 0; p < RS_PREC_COUNT; p++)
        if (rs_door_of(p))
            return p;
    return rs_precision_default;
}

int rs_app_parse_opts(app_opts *o, int argc, char **argv)
{
    memset(o, 0, sizeof *o);
    o->scene = NULL;
    o->reading = rs_reading_fixed();
    o->formula = RS_FORMULA_STABLE;
    o->theme = o->lang = o->precision = -1;
    o->export_dir = ".";
    o->export_format = RS_FORMAT_PNG;
    int have_scene = 0;
    for (int i = 0; i < argc; i++) {
        const char *opt = argv[i], *v = NULL, *valid = "";
        int missing = 0;
        rs_options ro = {o->reading, o->formula, o->precision, ""};
        rs_error msg;
        rs_option_arg took = rs_options_read_arg(&ro, argc, argv, &i, &msg);
        if (took == RS_OPTION_BAD) {
            rs_app_report(&msg);
            return 2;
        }
        if (took == RS_OPTION_READ) {
            o->reading = ro.reading;
            o->formula = ro.formula;
            o->precision = ro.precision;
            i--; /* the loop's i++ steps past what was taken */
            continue;
        }
        if ((v = value_of("--screenshot", argc, argv, &i, &missing))) {
            o->screenshot = v;
        } else if ((v = value_of("--layout-json", argc, argv, &i, &missing))) {
            o->layout_json = v;
        } else if ((v = value_of("--actions", argc, argv, &i, &missing))) {
            o->actions = v;
        } else if ((v = value_of("--size", argc, argv, &i, &missing))) {
            if (!rs_app_pair(v, 64, 8192, &o->width, &o->height)) {
                valid = "WIDTHxHEIGHT, each 64 to 8192, e.g. 1024x768, 1280x720, 1920x1080";
                goto bad;
            }
        } else if ((v = value_of("--bench", argc, argv, &i, &missing))) {
            if (!rs_app_int(v, 1, 1000000, &o->bench)) {
                valid = "a number of steps, 1 to 1000000";
                goto bad;
            }
        } else if ((v = value_of("--theme", argc, argv, &i, &missing))) {
            if (strcmp(v, "dark") && strcmp(v, "light")) {
                valid = "dark, light";
                goto bad;
            }
            o->theme = v[0] == 'l' ? RS_THEME_LIGHT : RS_THEME_DARK;
        } else if ((v = value_of("--lang", argc, argv, &i, &missing))) {
            if ((o->lang = rs_lang_parse(v)) < 0) {
                valid = "en, pt";
                goto bad;
            }
        } else if ((v = value_of("--export-dir", argc, argv, &i, &missing))) {
            if (!*v) {
                valid = "a folder";
                goto bad;
            }
            o->export_dir = v;
        } else if ((v = value_of("--export-format", argc, argv, &i, &missing))) {
            int f = rs_format_parse(v);
            if (f < 0 || f == RS_FORMAT_GIF) { /* an animation is for export --range */
                valid = "png, svg, pdf";
                goto bad;
            }
            o->export_format = (rs_format)f;
        } else if ((v = value_of("--save-state", argc, argv, &i, &missing))) {
            o->save_state = v;
        } else if (missing) {
            rs_app_say(_("raystep: %s needs a value\n"), opt);
            return 2;
        } else if (opt[0] == '-' && opt[1] != '\0') {
            rs_app_say(_("raystep: unknown option '%s' for the window\n"), opt);
            return 2;
        } else if (have_scene) {
            rs_app_say(_("raystep: one scene at a time ('%s' and '%s')\n"), o->scene, opt);
            return 2;
        } else {
            o->scene = opt;
            have_scene = 1;
        }
        continue;
    bad:
        rs_app_say(_("raystep: %.*s: bad value '%s'; valid: %s\n"), (int)strcspn(opt, "="),
                opt, v, valid);
        return 2;
    }
    if (o->layout_json && !o->screenshot) {
        rs_app_say("%s", _("raystep: --layout-json describes a screenshot: give --screenshot FILE.png too\n"));
        return 2;
    }
    if (o->precision < 0)
        o->precision = default_precision();
    if (!o->scene) {
        char tried[4096];
        if (!(o->scene = default_scene(tried, sizeof tried))) {
            rs_app_say(_("raystep: no default scene (looked for %s); name a scene file\n"),
                    tried);
            return 2;
        }
    }
    return 0;
}
