/*
 * cmd_export.c — front: `raystep export SCENE|LESSON.lua -o FILE [what] [how] [reading options]`.
 *
 * Any step of the scan, any panel or the whole window, as PNG, SVG or PDF,
 * drawn by the same code as the window. A range of steps becomes numbered
 * files or the pages of one PDF; it is written all or nothing. A lesson
 * goes to deck.c.
 */
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "app/app_opts.h" /* rs_app_int, rs_app_pair */
#include "base/compare_diff.h"
#include "commands.h"
#include "compare_sides.h"
#include "core/door.h"
#include "draw/state_view.h"
#include "core/mark.h"
#include "core/options.h"
#include "draw/export.h"
#include "draw/file.h"
#include "draw/layout.h"
#include "front/deck.h"

#define PI 3.14159265358979323846

/* What the command line asked for. */
typedef struct export_args {
    rs_options reading;
    const char *scene, *out;
    const char *layout_json;   /* --layout-json FILE: the page's layout report, or NULL */
    const char *pixel, *range; /* --pixel X,Y and --range A..B, as written */
    int substep;               /* --substep N, 0 if not given */
    int camera;                /* --camera NAME: the camera step (step.h), −1 if not given */
    int every;                 /* --every: RS_EVERY_* */
    int format;                /* --format, −1: from the extension */
    int panel;
    double w, h, scale;        /* w = 0: the panel's default size */
    rs_theme_id theme;
    rs_lang lang;
    int preset;                /* --view, −1: not given */
    int orbit;                 /* 1 if --orbit was given */
    double yaw, pitch, zoom;   /* --orbit YAW,PITCH[,ZOOM], degrees */
    double font_scale;
    int force;                 /* --force: a read-only file may be replaced */
    int reading_given;         /* 1 once a reading option was read */
    int every_given;
    int format_given, scale_given; /* --format and --scale were on the command line */
    int object;                    /* --object K: the equations panel's one object, −1: all */
    int tree;                      /* --panel tree: why this colour, the pixel's ray tree */
    double fps;                    /* --fps N: a GIF's frames a second, 0 if not given */
    /* A figure for a slide: --figure and the options only it takes. */
    int figure;                /* --figure */
    double fig_width;          /* --width LENGTH, points; 0: not given */
    int transparent;           /* --background transparent */
    unsigned hide, show;       /* --hide LIST, --show LIST: RS_HIDE_* bits */
    double line_width;         /* --line-width F; 0: not given */
    /* A comparison: --left WORDS, --right WORDS, and the line's reading words for both. */
    rs_sides sides;
} export_args;

/* The value of option `name` at argv[*i] ("--name VALUE" or "--name=VALUE"),
 * advancing *i past it; NULL if argv[*i] is another word. *missing is set
 * when the option is there without its value. */
static const char *value_of(const char *name, int argc, char **argv, int *i, int *missing)
{
    size_t n = strlen(name);
    if (strncmp(argv[*i], name, n) != 0)
        return NULL;
    if (argv[*i][n] == '=')
        return argv[(*i)++] + n + 1;
    if (argv[*i][n] != '\0')
        return NULL;
    if (*i + 1 >= argc) {
        *missing = 1;
        return NULL;
    }
    *i += 2;
    return argv[*i - 1];
}

/* ---- what may be asked together ------------------------------------------------- */

/* The words an option of a fixed set of values takes, for its message, or
 * NULL for one that takes a number or a step. */
static const char *allowed_values(const char *opt)
{
    static const char *const sets[][2] = {
        {"--panel", "image, schematic, code, equations, tree, all"},
        {"--format", "png, svg, pdf, gif"},
        {"--every", "sub, pixel, row"},
        {"--theme", "light, dark"},
        {"--view", "behind, side, top"},
    };
    const size_t n = strcspn(opt, "=");
    for (size_t i = 0; i < sizeof sets / sizeof sets[0]; i++)
        if (strlen(sets[i][0]) == n && strncmp(opt, sets[i][0], n) == 0)
            return sets[i][1];
    return NULL;
}

/* Options that cannot hold together are refused before anything is drawn:
 * a --format other than the one the name's extension says (a PDF named
 * a.svg would open as neither), and --scale, which only a PNG has (an SVG
 * or PDF is drawn in units, at every scale at once). Returns 1 if none. */
static int agrees(const export_args *a)
{
    const int named = rs_format_of_path(a->out);
    if (a->format_given && named >= 0 && named != a->format) {
        rs_report("export: %s: the name says %s but --format says %s (give one, or make them agree)",
                  a->out, rs_format_name((rs_format)named), rs_format_name((rs_format)a->format));
        return 0;
    }
    if (a->object >= 0 && a->panel != RS_PANEL_EQUATIONS) {
        rs_report("export: --object K is for --panel equations (one object's equations)");
        return 0;
    }
    if (a->fps > 0 && a->format != RS_FORMAT_GIF) {
        rs_report("export: --fps N is for an animated GIF (-o FILE.gif)");
        return 0;
    }
    if (a->scale_given && a->format != RS_FORMAT_PNG && a->format != RS_FORMAT_GIF && a->scale != 1) {
        rs_report("export: --scale is for PNG and GIF only (an SVG or a PDF is vector, sharp at any "
                  "size; --size gives a larger page)");
        return 0;
    }
    return 1;
}

/* The PDF's title: the scene file's name without its folders, so that it
 * says nothing of where the file was, and two exports from different
 * folders are the same file. */
static const char *title_of(const char *scene)
{
    const char *slash = strrchr(scene, '/');
    return slash && slash[1] ? slash + 1 : scene;
}

/* Reads one option that takes a value. Returns 1 if argv[*i] was one (and
 * *i moved past it), 0 if it is not, −1 after reporting a bad value. */
static int take_value(export_args *a, int argc, char **argv, int *i)
{
    int missing = 0;
    const char *opt = argv[*i], *v;
    char c;
    if ((v = value_of("-o", argc, argv, i, &missing)) || (v = value_of("--output", argc, argv, i, &missing))) {
        a->out = v;
    } else if ((v = value_of("--layout-json", argc, argv, i, &missing))) {
        a->layout_json = v;
    } else if ((v = value_of("--pixel", argc, argv, i, &missing))) {
        a->pixel = v;
    } else if ((v = value_of("--camera", argc, argv, i, &missing))) {
        if ((a->camera = rs_cam_step_parse(v)) <= RS_CAM_DATA) {
            rs_report("export: --camera: no camera step '%s' (the steps: VV, DXTV, DYTV, RX, DXTF, "
                      "DYTF, VV1, VV0)",
                      v);
            return -1;
        }
    } else if ((v = value_of("--substep", argc, argv, i, &missing))) {
        if (!rs_app_int(v, 1, INT_MAX, &a->substep))
            goto bad;
    } else if ((v = value_of("--range", argc, argv, i, &missing))) {
        a->range = v;
    } else if ((v = value_of("--every", argc, argv, i, &missing))) {
        if ((a->every = rs_every_parse(v)) < 0)
            goto bad;
        a->every_given = 1;
    } else if ((v = value_of("--format", argc, argv, i, &missing))) {
        if ((a->format = rs_format_parse(v)) < 0)
            goto bad;
        a->format_given = 1;
    } else if ((v = value_of("--panel", argc, argv, i, &missing))) {
        /* the ray tree is drawn in the equations' place, as the window shows it (Y) */
        a->tree = strcmp(v, "tree") == 0;
        if ((a->panel = a->tree ? RS_PANEL_EQUATIONS : rs_export_panel_parse(v)) == -2)
            goto bad;
    } else if ((v = value_of("--size", argc, argv, i, &missing))) {
        int w, h;
        if (!rs_app_pair(v, 64, 16384, &w, &h))
            goto bad;
        a->w = w;
        a->h = h;
    } else if ((v = value_of("--scale", argc, argv, i, &missing))) {
        if (sscanf(v, "%lf%c", &a->scale, &c) != 1 || !(a->scale >= 0.25 && a->scale <= 8))
            goto bad;
        a->scale_given = 1;
    } else if ((v = value_of("--font-scale", argc, argv, i, &missing))) {
        if (sscanf(v, "%lf%c", &a->font_scale, &c) != 1 ||
            !(a->font_scale >= RS_FONT_SCALE_MIN && a->font_scale <= RS_FONT_SCALE_MAX))
            goto bad;
    } else if ((v = value_of("--theme", argc, argv, i, &missing))) {
        if (strcmp(v, "light") == 0)
            a->theme = RS_THEME_LIGHT;
        else if (strcmp(v, "dark") == 0)
            a->theme = RS_THEME_DARK;
        else
            goto bad;
    } else if ((v = value_of("--view", argc, argv, i, &missing))) {
        static const char *const names[RS_PRESET_COUNT] = {"behind", "side", "top"};
        a->preset = -1;
        for (int p = 0; p < RS_PRESET_COUNT; p++)
            if (strcmp(v, names[p]) == 0)
                a->preset = p;
        if (a->preset < 0)
            goto bad;
    } else if ((v = value_of("--orbit", argc, argv, i, &missing))) {
        a->zoom = 1;
        int got = sscanf(v, "%lf,%lf%c", &a->yaw, &a->pitch, &c);
        if (got == 3 && c == ',')
            got = sscanf(v, "%lf,%lf,%lf%c", &a->yaw, &a->pitch, &a->zoom, &c) == 3 ? 2 : 0;
        if (got != 2 || !isfinite(a->yaw) || !(fabs(a->pitch) <= 90) ||
            !(a->zoom >= RS_DISTANCE_MIN && a->zoom <= RS_DISTANCE_MAX))
            goto bad;
        a->orbit = 1;
    } else if ((v = value_of("--fps", argc, argv, i, &missing))) {
        if (sscanf(v, "%lf%c", &a->fps, &c) != 1 || !(a->fps >= 0.5 && a->fps <= 50))
            goto bad;
    } else if ((v = value_of("--object", argc, argv, i, &missing))) {
        if (!rs_app_int(v, 0, INT_MAX, &a->object))
            goto bad;
    } else if (missing) {
        rs_report("export: %s: missing value (see raystep --help)", opt);
        return -1;
    } else {
        return 0;
    }
    return 1;
bad:
    if (allowed_values(opt))
        rs_report("export: %.*s: bad value '%s'; valid: %s", (int)strcspn(opt, "="), opt, v,
                  allowed_values(opt));
    else
        rs_report("export: %.*s: bad value '%s' (see raystep export --help)", (int)strcspn(opt, "="),
                  opt, v);
    return -1;
}

/* Reads one of a figure's options: --figure, --width LENGTH, --background
 * white|transparent, --hide LIST, --show LIST, --line-width F. Returns as
 * take_value does. */
static int take_figure(export_args *a, int argc, char **argv, int *i)
{
    int missing = 0;
    const char *opt = argv[*i], *v;
    char c, bad[64];
    if (strcmp(opt, "--figure") == 0) {
        a->figure = 1;
        (*i)++;
    } else if ((v = value_of("--width", argc, argv, i, &missing))) {
        if (!rs_export_length_parse(v, &a->fig_width)) {
            rs_report("export: --width: bad length '%s' (a number and cm, mm, in or pt, from 1 cm "
                      "to 1 m: 9cm, 3in, 400pt)",
                      v);
            return -1;
        }
    } else if ((v = value_of("--background", argc, argv, i, &missing))) {
        if (strcmp(v, "white") != 0 && strcmp(v, "transparent") != 0)
            goto bad;
        a->transparent = strcmp(v, "transparent") == 0;
    } else if ((v = value_of("--hide", argc, argv, i, &missing)) ||
               (v = value_of("--show", argc, argv, i, &missing))) {
        unsigned bits;
        if (!rs_export_hide_parse(v, &bits, bad, sizeof bad)) {
            rs_report("export: %.*s: cannot tell '%s' (captions, numbers, grid, ground, names)",
                      (int)strcspn(opt, "="), opt, bad);
            return -1;
        }
        if (opt[2] == 'h') {
            a->hide |= bits;
            a->show &= ~bits;
        } else {
            a->show |= bits;
            a->hide &= ~bits;
        }
    } else if ((v = value_of("--line-width", argc, argv, i, &missing))) {
        if (sscanf(v, "%lf%c", &a->line_width, &c) != 1 || !(a->line_width >= 0.25 && a->line_width <= 8))
            goto bad;
    } else if (missing) {
        rs_report("export: %s: missing value (see raystep --help)", opt);
        return -1;
    } else {
        return 0;
    }
    if (!a->figure && strcmp(opt, "--figure") != 0)
        a->figure = -1; /* a figure's option without --figure, said once the line is read */
    return 1;
bad:
    rs_report("export: %.*s: bad value '%s' (see raystep --help)", (int)strcspn(opt, "="), opt, v);
    return -1;
}

/* 1 if the file names a lesson (a Lua script) rather than a scene. */
static int is_lesson(const char *path)
{
    const size_t n = strlen(path);
    return n > 4 && strcmp(path + n - 4, ".lua") == 0;
}

/* Checks a figure's options once the line is read: 1, or reports the
 * problem and returns 0. */
static int figure_args(export_args *a)
{
    if (a->figure < 0) {
        rs_report("export: --width, --background, --hide, --show and --line-width are a figure's "
                  "(give --figure)");
        return 0;
    }
    if (a->figure && is_lesson(a->scene)) {
        rs_report("export: %s: a lesson's slides are whole pages (--figure is for a scene's step)",
                  a->scene);
        return 0;
    }
    if (a->figure && a->panel == RS_EXPORT_ALL) {
        rs_report("export: --figure draws one panel (give --panel image|schematic|code|equations)");
        return 0;
    }
    if (a->figure && !a->scale_given) /* points: RS_FIGURE_DPI pixels an inch */
        a->scale = RS_FIGURE_DPI / 72;
    return 1;
}

/* Reads the command line. Returns 1, or reports the problem and returns 0. */
static int parse_args(export_args *a, int argc, char **argv)
{
    rs_error msg;
    for (int i = 0; i < argc;) {
        const char *arg = argv[i];
        const int side = rs_sides_take(&a->sides, argc, argv, &i, "export");
        if (side < 0)
            return 0;
        if (side > 0)
            continue;
        const int from = i;
        rs_option_arg t = rs_options_read_arg(&a->reading, argc, argv, &i, &msg);
        if (t == RS_OPTION_BAD) {
            rs_report_error(&msg);
            return 0;
        }
        if (t == RS_OPTION_READ) {
            a->reading_given = 1;
            if (!rs_sides_keep(&a->sides, argv, from, i, "export"))
                return 0;
            continue;
        }
        if (strcmp(arg, "--force") == 0) {
            a->force = 1;
            i++;
            continue;
        }
        int took = take_value(a, argc, argv, &i);
        if (took == 0)
            took = take_figure(a, argc, argv, &i);
        if (took < 0)
            return 0;
        if (took)
            continue;
        if (arg[0] == '-' && arg[1] != '\0') {
            rs_report("export: unknown option '%s' (see raystep --help)", arg);
            return 0;
        }
        if (a->scene) {
            rs_report("export: one scene at a time ('%s' and '%s')", a->scene, arg);
            return 0;
        }
        a->scene = arg;
        i++;
    }
    if (!a->scene) {
        rs_report("export: no scene given (usage: raystep export SCENE|LESSON.lua -o FILE)");
        return 0;
    }
    if (!a->out || !*a->out) {
        rs_report("export: no output file given (usage: raystep export SCENE|LESSON.lua -o FILE)");
        return 0;
    }
    if (a->format < 0 && (a->format = rs_format_of_path(a->out)) < 0) {
        rs_report("export: %s: cannot tell the format from the name (end it in .png, .svg, .pdf "
                  "or .gif, or give --format png|svg|pdf|gif)",
                  a->out);
        return 0;
    }
    if (!agrees(a))
        return 0;
    if (is_lesson(a->scene) && (a->pixel || a->substep || a->range || a->every_given)) {
        rs_report("export: %s: a lesson's slides are its own steps (--pixel, --substep, --range "
                  "and --every are for scenes)",
                  a->scene);
        return 0;
    }
    if (is_lesson(a->scene) && a->format == RS_FORMAT_GIF) {
        rs_report("export: %s: a lesson's deck is a PDF or numbered PNG or SVG files (a GIF is for "
                  "--range)",
                  a->scene);
        return 0;
    }
    if (is_lesson(a->scene) && a->reading_given) {
        rs_report("export: %s: a lesson chooses its own reading (the reading options are for "
                  "scenes)",
                  a->scene);
        return 0;
    }
    if (a->layout_json && (is_lesson(a->scene) || a->range)) {
        rs_report("export: --layout-json describes one picture: give --pixel, not --range or a lesson");
        return 0;
    }
    if (a->camera >= 0 && (is_lesson(a->scene) || a->range || a->pixel || a->substep)) {
        rs_report("export: --camera names a step of the camera's construction, before the scan: "
                  "give it alone, without --pixel, --substep, --range or a lesson");
        return 0;
    }
    if (a->range && (a->pixel || a->substep)) {
        rs_report("export: --range and --pixel/--substep name different steps; give one of them");
        return 0;
    }
    if (a->substep && !a->pixel) {
        rs_report("export: --substep N needs --pixel X,Y");
        return 0;
    }
    if ((a->sides.left || a->sides.right) &&
        (is_lesson(a->scene) || a->range || a->figure || a->layout_json)) {
        rs_report("export: --left and --right draw one step of a scene side by side: give --pixel "
                  "or --camera, not --range, --figure, --layout-json or a lesson");
        return 0;
    }
    return figure_args(a);
}

/* The stepper positions to draw: one, or a range's. */
static rs_status positions(const export_args *a, const rs_door *door, rs_core *core, long long **pos,
                           long *n, rs_error *e)
{
    rs_mark m0, m1;
    long long p0, p1;
    rs_status s = RS_OK;
    if (a->range) {
        s = rs_range_parse(a->range, &m0, &m1, e);
        if (s == RS_OK)
            s = door->mark_pos(core, &m0, &p0, e);
        if (s == RS_OK)
            s = door->mark_pos(core, &m1, &p1, e);
        return s == RS_OK ? door->range_positions(core, p0, p1, (rs_every)a->every, pos, n, e) : s;
    }
    *pos = malloc(sizeof **pos);
    if (!*pos)
        return rs_error_set(e, RS_ERR_NOMEM, NULL, 0, 0, "out of memory");
    *n = 1;
    **pos = a->camera >= 0 ? 0 : door->state(core)->total; /* no step named: the finished frame */
    if (a->pixel) {
        s = rs_mark_parse(a->pixel, strlen(a->pixel), &m0, e);
        m0.sub = s == RS_OK && m0.sub < 0 && a->substep ? a->substep : m0.sub;
        if (s == RS_OK)
            s = door->mark_pos(core, &m0, *pos, e);
        if (s != RS_OK) {
            free(*pos);
            *pos = NULL;
        }
    }
    return s;
}

/* After a range written as numbered files: the frames beyond its last that
 * an earlier, longer range to the same name left are removed, so that
 * STEM-*.EXT is this range and no more; one that may not be removed is said. */
static void stale_frames(const export_args *a, long n)
{
    char left[4096];
    if (!a->range || (a->format != RS_FORMAT_PNG && a->format != RS_FORMAT_SVG))
        return; /* a PDF's or a GIF's range is one file */
    rs_export_remove_stale(a->out, (int)n, a->force, left, sizeof left);
    if (left[0])
        rs_report("export: %s: left from an earlier, longer range, not removed (a read-only file "
                  "needs --force; an input or a folder is never removed)",
                  left);
}

/* Makes x's pages figures if --figure was given. */
static rs_status figure_of(const export_args *a, rs_export *x, rs_error *e)
{
    const rs_figure_opts g = {a->fig_width > 0 ? a->fig_width : RS_FIGURE_WIDTH_PT, RS_FIGURE_TEXT_PT,
                              a->transparent, a->hide, a->show, a->line_width};
    return a->figure > 0 ? rs_export_figure(x, &g, e) : RS_OK;
}

/* The state of the page about to be drawn, which the file carries
 * (docs/share.md): the window at the page's size, if one could be that size. */
static void carry_state(const export_args *a, const rs_door *door, const rs_core *core, const rs_view *v,
                        rs_export *x, double w, double h)
{
    static char line[RS_STATE_MAX];
    rs_error e;
    if (rs_state_line_for(line, sizeof line, door, core, v, (int)w, (int)h, a->scene, a->out, &e) == RS_OK)
        rs_export_state(x, line);
}

/* Draws every position into the export and closes it. Returns the exit status. */
static int write_pages(const export_args *a, const rs_door *door, rs_core *core, const long long *pos,
                       long n, rs_view *v)
{
    rs_export_opts o = {(rs_format)a->format, a->panel, a->w, a->h, a->scale, a->range != NULL,
                        title_of(a->scene), a->force};
    v->show_tree = a->tree;
    if (o.w <= 0)
        rs_export_default_size(a->panel, &o.w, &o.h);
    rs_export *x;
    rs_error e;
    char line[1024];
    rs_status s = rs_export_open(&x, &o, a->out, &e);
    if (s == RS_OK && a->object >= 0)
        rs_export_object(x, a->object);
    if (s == RS_OK && a->fps > 0)
        rs_export_fps(x, a->fps);
    if (s == RS_OK)
        s = figure_of(a, x, &e);
    if (s == RS_OK && a->layout_json)
        s = rs_export_report_to(x, a->layout_json, &e);
    for (long i = 0; s == RS_OK && i < n; i++) {
        door->seek(core, pos[i]);
        if (a->camera >= 0) {
            const rs_action step = {.kind = RS_ACT_CAMERA, .index = a->camera};
            door->apply(core, &step);
        }
        carry_state(a, door, core, v, x, o.w, o.h);
        s = rs_export_page(x, v, NULL, &e);
        if (s == RS_OK)
            rs_report_progress((int)(i + 1), n, rs_export_path(x), i + 1 == n);
    }
    const int named = x ? rs_export_named(x) : 0; /* batches of a long range, each file whole */
    if (x && s != RS_OK) {
        if (isatty(2) && n > 1)
            fputc('\n', stderr);
        rs_export_discard(x);
    } else if (x) {
        s = rs_export_close(x, &e);
    }
    if (s == RS_OK) {
        stale_frames(a, n);
        return RS_EXIT_OK;
    }
    rs_error_format_tr(&e, rs_tr, line, sizeof line);
    if (n > 1) {
        if (named > 0)
            rs_report("%s (the range's first %d files were written, the rest not)", line, named);
        else
            rs_report("%s (no file of the range was written)", line);
        if (rs_file_read_only(&e))
            rs_report("--force replaces a read-only file (its permissions are kept)");
    } else {
        rs_report_error(&e);
    }
    return s == RS_ERR_USAGE ? RS_EXIT_INPUT : RS_EXIT_IO;
}

/* The view of a page of core, as the command line asks for it. */
static void view_of(const export_args *a, const rs_door *door, rs_core *core, rs_view *v)
{
    rs_view_init(v);
    v->core = core;
    v->fill = door->fill;
    v->theme = a->theme;
    v->lang = a->lang;
    v->font_scale = a->font_scale;
    if (a->preset >= 0)
        rs_view_preset(v, a->preset);
    if (a->orbit) {
        v->yaw = a->yaw * PI / 180;
        v->pitch = a->pitch * PI / 180;
        v->distance = a->zoom;
    }
    rs_view_clamp(v);
}

/* One side of a comparison: its core opened and moved to the step the
 * command line names, its snapshot filled. RS_EXIT_OK, or the exit status
 * after saying why not. */
static int pair_side(const export_args *a, const rs_options *o, rs_cmp_side *s, rs_snap *sn)
{
    s->core = NULL;
    if (!(s->door = rs_door_for(o)))
        return RS_EXIT_INPUT;
    rs_error e;
    const rs_core_source src = {a->scene, NULL, 0, NULL};
    if (!(s->core = s->door->open(&src, o->reading, o->formula, NULL, &e))) {
        rs_report_scene_error(&e, a->scene);
        return e.status == RS_ERR_NOMEM ? RS_EXIT_IO : RS_EXIT_INPUT;
    }
    long long *pos = NULL;
    long n = 0;
    if (positions(a, s->door, s->core, &pos, &n, &e) != RS_OK) {
        char m[sizeof e.msg * 2];
        rs_error_text(&e, rs_tr, m, sizeof m);
        rs_report("export: %s", m);
        return e.status == RS_ERR_NOMEM ? RS_EXIT_IO : RS_EXIT_INPUT;
    }
    s->door->seek(s->core, pos[0]);
    free(pos);
    if (a->camera >= 0) {
        const rs_action step = {.kind = RS_ACT_CAMERA, .index = a->camera};
        s->door->apply(s->core, &step);
    }
    if (s->door->fill(sn, s->core, &e) != RS_OK) {
        rs_report_error(&e);
        return RS_EXIT_IO;
    }
    return RS_EXIT_OK;
}

/* `export --left … --right …`: the two readings side by side on one page,
 * each the size of a page of its own, the pixels that differ marked. */
static int export_pair(const export_args *a)
{
    rs_options lo, ro;
    if (!rs_sides_resolve(&a->sides, &lo, &ro, "export"))
        return RS_EXIT_INPUT;
    rs_file_input(a->scene);
    rs_cmp_side side[2] = {{NULL, NULL}, {NULL, NULL}};
    rs_snap sn[2];
    memset(sn, 0, sizeof sn);
    rs_cmp d;
    memset(&d, 0, sizeof d);
    rs_error e;
    int status = pair_side(a, &lo, &side[0], &sn[0]);
    if (status == RS_EXIT_OK)
        status = pair_side(a, &ro, &side[1], &sn[1]);
    if (status == RS_EXIT_OK && rs_cmp_make(&d, side[0], side[1], rs_cores(), &e) != RS_OK) {
        rs_report_error(&e);
        status = e.status == RS_ERR_NOMEM ? RS_EXIT_IO : RS_EXIT_INPUT;
    }
    if (status == RS_EXIT_OK) {
        rs_view v[2];
        char title[2][256], words[256];
        const char *side_of[2] = {N_("left: %s"), N_("right: %s")};
        for (int i = 0; i < 2; i++) {
            view_of(a, side[i].door, side[i].core, &v[i]);
            v[i].snap = &sn[i];
            rs_sides_title(i ? &ro : &lo, words, sizeof words);
            snprintf(title[i], sizeof title[i], rs_tr_in(a->lang, side_of[i]), words);
        }
        rs_export_opts o = {(rs_format)a->format, a->panel, a->w, a->h, a->scale, 0,
                            title_of(a->scene), a->force};
        if (o.w <= 0) {
            rs_export_default_size(a->panel, &o.w, &o.h);
            o.w *= 2;
        }
        rs_export *x;
        rs_status st = rs_export_open(&x, &o, a->out, &e);
        if (st == RS_OK && a->object >= 0)
            rs_export_object(x, a->object);
        if (st == RS_OK)
            st = rs_export_pair(x, &v[1], title[0], title[1], &d, &e);
        if (st == RS_OK)
            st = rs_export_page(x, &v[0], NULL, &e);
        if (x && st != RS_OK)
            rs_export_discard(x);
        else if (x)
            st = rs_export_close(x, &e);
        if (st != RS_OK) {
            rs_report_error(&e);
            status = st == RS_ERR_USAGE ? RS_EXIT_INPUT : RS_EXIT_IO;
        }
    }
    rs_cmp_free(&d);
    for (int i = 0; i < 2; i++) {
        rs_snap_free(&sn[i]);
        if (side[i].core)
            side[i].door->close(side[i].core);
    }
    return status;
}

int rs_cmd_export(int argc, char **argv)
{
    export_args a = {.reading = rs_options_default(), .every = RS_EVERY_PIXEL, .format = -1,
                     .panel = RS_EXPORT_ALL, .scale = 1, .theme = RS_THEME_LIGHT,
                     .lang = rs_lang_current(), /* main() took --lang */
                     .preset = -1, .font_scale = 1, .camera = -1, .object = -1};
    if (!parse_args(&a, argc, argv))
        return RS_EXIT_INPUT;
    if (is_lesson(a.scene)) {
        rs_export_opts o = {(rs_format)a.format, a.panel, a.w, a.h, a.scale, 1, NULL, a.force};
        if (o.w <= 0)
            rs_export_default_size(a.panel, &o.w, &o.h);
        rs_deck_look look = {a.theme, a.font_scale, a.preset, a.orbit, a.yaw * PI / 180,
                             a.pitch * PI / 180, a.zoom};
        return rs_export_deck(a.scene, a.out, &o, &look);
    }

    if (a.sides.left || a.sides.right)
        return export_pair(&a);
    const rs_door *door = rs_door_for(&a.reading);
    if (!door)
        return RS_EXIT_INPUT;
    rs_error e;
    rs_file_input(a.scene);
    const rs_core_source src = {a.scene, NULL, 0, NULL};
    rs_core *core = door->open(&src, a.reading.reading, a.reading.formula, NULL, &e);
    if (!core) {
        rs_report_scene_error(&e, a.scene);
        /* the debugger's memory (the core's messages say "out of memory ...") */
        return strncmp(e.msg, "out of memory", 13) == 0 ? RS_EXIT_IO : RS_EXIT_INPUT;
    }
    int status;
    long long *pos = NULL;
    long n = 0;
    const int nobjects = door->state(core)->nobjects;
    if (a.object >= nobjects) {
        rs_report("export: --object %d: %s has %d objects (0 to %d)", a.object, a.scene, nobjects,
                  nobjects - 1);
        status = RS_EXIT_INPUT;
    } else if (positions(&a, door, core, &pos, &n, &e) != RS_OK) {
        char m[sizeof e.msg * 2];
        rs_error_text(&e, rs_tr, m, sizeof m);
        rs_report("export: %s", m);
        status = e.msg[0] && strstr(e.msg, "memory") ? RS_EXIT_IO : RS_EXIT_INPUT;
    } else {
        rs_view v;
        view_of(&a, door, core, &v);
        status = write_pages(&a, door, core, pos, n, &v);
    }
    free(pos);
    door->close(core);
    return status;
}
