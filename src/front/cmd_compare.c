/*
 * cmd_compare.c — front: `raystep compare SCENE [--left "WORDS"] [--right
 * "WORDS"] [--json] [--first K] [-o MAP.png]`.
 *
 * Two readings of one scene, each a core of its own precision opened
 * through its own door, compared pixel by pixel (base/compare_diff.h):
 * with --json one JSON object, with -o the difference map as a picture;
 * with neither, the comparison window (app/compare_window.h).
 */
#include <jansson.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "app/compare_window.h"
#include "base/compare_diff.h"
#include "base/i18n.h"
#include "commands.h"
#include "compare_sides.h"
#include "core/door.h"
#include "draw/diff_map.h"
#include "draw/file.h"

#define FIRST_DEFAULT 10 /* pixels whose first differing quantity --json gives */
#define FIRST_MAX 100000

typedef struct compare_args {
    rs_sides sides;
    const char *scene, *out;
    int json, force, threads;
    long first;
    unsigned only; /* the kinds "first" and "pixels" look for (RS_CMP_*) */
    int nrest;   /* words for the window, which reads them itself */
    char **rest;
} compare_args;

/* A whole number in lo..hi, or 0. */
static int whole(const char *text, long lo, long hi, long *v)
{
    char *end;
    const long n = strtol(text, &end, 10);
    if (end == text || *end || n < lo || n > hi)
        return 0;
    *v = n;
    return 1;
}

/* --only LIST: kinds from colour, object, hit (hit against miss), point
 * (both hit, at points that differ), any; 1 and the bits, or 0. */
static int kinds_parse(const char *list, unsigned *bits)
{
    static const struct {
        const char *name;
        unsigned bits;
    } names[] = {{"colour", RS_CMP_COLOUR}, {"color", RS_CMP_COLOUR}, {"object", RS_CMP_OBJECT},
                 {"hit", RS_CMP_HIT}, {"point", RS_CMP_POINT}, {"any", RS_CMP_ANY}};
    *bits = 0;
    for (const char *p = list;;) {
        const size_t len = strcspn(p, ",");
        size_t k = 0;
        while (k < sizeof names / sizeof names[0] &&
               (strlen(names[k].name) != len || strncmp(p, names[k].name, len) != 0))
            k++;
        if (k == sizeof names / sizeof names[0])
            return 0;
        *bits |= names[k].bits;
        if (!p[len])
            return 1;
        p += len + 1;
    }
}

/* Reads the command line into *a: 1, or 0 after saying what is wrong. The
 * words no headless form knows are kept for the window. */
static int parse_args(int argc, char **argv, compare_args *a)
{
    a->rest = calloc((size_t)argc + 1, sizeof *a->rest);
    if (!a->rest) {
        rs_report("compare: out of memory");
        return 0;
    }
    for (int i = 0; i < argc;) {
        const char *arg = argv[i];
        const int r = rs_sides_arg(&a->sides, argc, argv, &i, "compare");
        if (r < 0)
            return 0;
        if (r > 0)
            continue;
        if (strcmp(arg, "-o") == 0 || strcmp(arg, "--output") == 0) {
            if (i + 1 >= argc || !argv[i + 1][0]) {
                rs_report("compare: %s: missing file name (use -o MAP.png)", arg);
                return 0;
            }
            a->out = argv[i + 1];
            i += 2;
            continue;
        }
        if (strcmp(arg, "--first") == 0) {
            if (i + 1 >= argc || !whole(argv[i + 1], 0, FIRST_MAX, &a->first)) {
                rs_report("compare: --first needs a whole number of pixels, 0..%d", FIRST_MAX);
                return 0;
            }
            i += 2;
            continue;
        }
        if (strcmp(arg, "--only") == 0) {
            if (i + 1 >= argc || !kinds_parse(argv[i + 1], &a->only)) {
                rs_report("compare: --only needs a comma list of colour, object, hit, point or any");
                return 0;
            }
            i += 2;
            continue;
        }
        if (strcmp(arg, "--threads") == 0) {
            if (i + 1 >= argc || !rs_threads_parse(argv[i + 1], &a->threads)) {
                rs_report("compare: --threads needs a whole number of threads, 1..%d", RS_THREADS_MAX);
                return 0;
            }
            i += 2;
            continue;
        }
        if (strcmp(arg, "--json") == 0)
            a->json = 1;
        else if (strcmp(arg, "--force") == 0)
            a->force = 1;
        else if (strncmp(arg, "--output=", 9) == 0 && arg[9])
            a->out = arg + 9;
        else if (arg[0] == '-' && arg[1] != '\0') {
            a->rest[a->nrest++] = argv[i]; /* the window's, or refused below */
            if (rs_compare_window_takes_value(arg) && i + 1 < argc)
                a->rest[a->nrest++] = argv[++i]; /* its value with it: --size 1280x720 */
        }
        else if (a->scene) {
            rs_report("compare: one scene at a time ('%s' and '%s')", a->scene, arg);
            return 0;
        } else
            a->scene = arg;
        i++;
    }
    if ((a->json || a->out) && a->nrest > 0) {
        rs_report("compare: unknown option '%s' (see raystep compare --help)", a->rest[0]);
        return 0;
    }
    if (!a->scene && (a->json || a->out)) {
        rs_report("compare: no scene given (usage: raystep compare SCENE --json)");
        return 0;
    }
    return 1;
}

/* The scene's warnings, as side's parser gave them. */
static void report_warnings(rs_cmp_side s)
{
    const rs_core_state *st = s.door->state(s.core);
    for (int i = 0; i < st->nwarnings && i < RS_CORE_WARNINGS; i++) {
        rs_error w;
        s.door->warning(s.core, i, &w);
        rs_report_warning(st->file, &w);
    }
    rs_report_more_warnings(st->file, st->nwarnings - RS_CORE_WARNINGS);
}

/* Opens one side's core (`name` "--left" or "--right"), with its
 * --effects: RS_EXIT_OK, or the exit status after saying why not. Its
 * warnings are said when `warn`. */
static int open_side(const char *scene, const rs_options *o, int warn, const char *name,
                     rs_cmp_side *s)
{
    s->door = rs_door_for(o);
    s->core = NULL;
    if (!s->door)
        return RS_EXIT_INPUT;
    rs_error e;
    const rs_core_source src = {scene, NULL, 0, NULL};
    s->core = s->door->load(&src, &e);
    if (!s->core) {
        rs_report_scene_error(&e, scene);
        return e.status == RS_ERR_NOMEM ? RS_EXIT_IO : RS_EXIT_INPUT;
    }
    if (warn)
        report_warnings(*s);
    const rs_status st = s->door->build(s->core, o->reading, o->formula, &e);
    if (st == RS_OK) {
        const int status = rs_sides_effects(*s, o, "compare", name);
        if (status != RS_EXIT_OK) {
            s->door->close(s->core);
            s->core = NULL;
        }
        return status;
    }
    s->door->close(s->core);
    s->core = NULL;
    if (st == RS_ERR_NOMEM) {
        rs_report_error(&e);
        return RS_EXIT_IO;
    }
    rs_report_scene_error(&e, scene);
    return RS_EXIT_INPUT;
}

/* The --json object: "differ" (colour, object, hit), "point", "camera"
 * (the first quantity of the camera that differs, or null), "first" and
 * "pixels", the first quantity of its own work that differs at each of
 * the first `first` pixels that differ in a kind of `only`. Returns
 * RS_EXIT_OK or the exit status after saying why not. */
static int print_json(const rs_cmp *d, rs_cmp_side l, rs_cmp_side r, long first, unsigned only)
{
    int fx = -1, fy = -1;
    if (!rs_cmp_next(d, -1, 0, only, 0, &fx, &fy))
        fx = fy = -1;
    rs_cmp_quantity q;
    rs_error e;
    if (rs_cmp_camera_quantity(l, r, &q, &e) != RS_OK) {
        rs_report_error(&e);
        return RS_EXIT_IO;
    }
    json_t *pixels = json_array();
    json_t *j = json_pack("{s:{s:I,s:I,s:I},s:I,s:o,s:o,s:o}", "differ", "colour",
                          (json_int_t)rs_cmp_count(d, RS_CMP_COLOUR), "object",
                          (json_int_t)rs_cmp_count(d, RS_CMP_OBJECT), "hit",
                          (json_int_t)rs_cmp_count(d, RS_CMP_HIT), "point",
                          (json_int_t)rs_cmp_count(d, RS_CMP_POINT), "camera",
                          q.name[0] ? json_pack("{s:s,s:s,s:s}", "quantity", q.name, "left", q.left,
                                                "right", q.right)
                                    : json_null(), "first",
                          fx >= 0 ? json_pack("[i,i]", fx, fy) : json_null(),
                          "pixels", pixels);
    if (!j) {
        rs_report("compare: out of memory");
        return RS_EXIT_IO;
    }
    int x = -1, y = 0;
    for (long n = 0; n < first && rs_cmp_next(d, x, y, only, 0, &x, &y); n++) {
        if (rs_cmp_first_quantity(l, r, x, y, &q, &e) != RS_OK) {
            rs_report_error(&e);
            json_decref(j);
            return RS_EXIT_IO;
        }
        json_t *p = json_pack("{s:[i,i],s:o,s:s,s:s}", "pixel", x, y, "quantity",
                              q.name[0] ? json_string(q.name) : json_null(), "left", q.left,
                              "right", q.right);
        if (!p || json_array_append_new(pixels, p) != 0) {
            rs_report("compare: out of memory");
            json_decref(j);
            return RS_EXIT_IO;
        }
    }
    const int rc = json_dumpf(j, stdout, JSON_COMPACT | JSON_PRESERVE_ORDER);
    json_decref(j);
    if (rc != 0 || fputc('\n', stdout) == EOF || fflush(stdout) != 0) {
        rs_report("compare: cannot write to standard output");
        return RS_EXIT_IO;
    }
    return RS_EXIT_OK;
}

/* Writes the difference map to a->out: RS_EXIT_OK or the exit status
 * after saying why not. */
static int write_map(const compare_args *a, const rs_cmp *d, const rs_options *lo,
                     const rs_options *ro)
{
    rs_diff_map m = {d, d->px, {"", ""}};
    rs_sides_title(lo, m.title[0], sizeof m.title[0]);
    rs_sides_title(ro, m.title[1], sizeof m.title[1]);
    rs_error e;
    if (rs_diff_map_write(&m, a->out, a->force, &e) != RS_OK) {
        rs_report_error(&e);
        return RS_EXIT_IO;
    }
    return RS_EXIT_OK;
}

/* The comparison once the command line is read. */
static int compare(const compare_args *a, const rs_options *lo, const rs_options *ro)
{
    rs_error e;
    rs_file_input(a->scene);
    if (a->out && rs_file_check(a->out, a->force, &e) != RS_OK) {
        rs_report_error(&e); /* before the renders, which may take long */
        return RS_EXIT_IO;
    }
    rs_cmp_side l, r;
    int status = open_side(a->scene, lo, 1, "--left", &l);
    if (status != RS_EXIT_OK)
        return status;
    status = open_side(a->scene, ro, rs_door_for(ro) != l.door, "--right", &r);
    if (status != RS_EXIT_OK) {
        l.door->close(l.core);
        return status;
    }
    rs_cmp d;
    if (rs_cmp_make(&d, l, r, a->threads, &e) != RS_OK) {
        rs_report_error(&e);
        status = e.status == RS_ERR_NOMEM ? RS_EXIT_IO : RS_EXIT_INPUT;
    } else {
        if (a->out)
            status = write_map(a, &d, lo, ro);
        if (status == RS_EXIT_OK && a->json)
            status = print_json(&d, l, r, a->first, a->only);
        rs_cmp_free(&d);
    }
    l.door->close(l.core);
    r.door->close(r.core);
    return status;
}

int rs_cmd_compare(int argc, char **argv)
{
    compare_args a;
    memset(&a, 0, sizeof a);
    a.threads = rs_cores();
    a.first = FIRST_DEFAULT;
    a.only = RS_CMP_ANY;
    rs_options lo, ro;
    int status = RS_EXIT_INPUT;
    if (parse_args(argc, argv, &a) && rs_sides_resolve(&a.sides, &lo, &ro, "compare")) {
        if (a.json || a.out)
            status = compare(&a, &lo, &ro);
        else
            status = rs_compare_window(a.scene, &lo, &ro, a.nrest, a.rest);
    }
    free(a.rest);
    return status;
}
