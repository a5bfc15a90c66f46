/*
 * cmd_check.c — front: `raystep check`, a student's own ray caster stepped
 * against the lecture's.
 *
 *     raystep check STUDENT.c [SCENE] [--time S] [--memory MIB]
 *     raystep check --values FILE [SCENE]
 *     raystep check --grade FILE.c... [--scenes LIST] --json|--csv
 *     raystep check STUDENT.c|--values FILE [SCENE] --debug [window options]
 *
 * The file is compiled with the system's C compiler (cc) into a shared
 * object in a temporary folder, run contained (check_run.c), and its
 * numbers compared with the core's reference through its door (check_new,
 * check_take: core/door_check.c), in --precision's; SCENE defaults to
 * the lecture's. Exit status: 0 every quantity agrees, 1 a divergence or a
 * submission stopped, 2 a file that does not compile or bad input.
 */
#define _XOPEN_SOURCE 700 /* nftw */
#include <errno.h>
#include <ftw.h>
#include <jansson.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "check.h"
#include "commands.h"
#include "core/door.h"
#include "core/options.h"
#include "base/i18n.h"
#include "base/where.h"

#define MAX_SCENES 64

typedef struct check_args {
    const char *file;            /* STUDENT.c, or the values file */
    const char *scenes[MAX_SCENES];
    int nscenes;
    int values, grade, json, csv;
    int debug;                   /* --debug: the window at the first divergence */
    char *win[16];               /* the window's options given with it */
    int nwin;
    const char **files;          /* --grade: the submissions */
    int nfiles;
    int precision;               /* --precision's rs_precision, −1 if not given */
    rs_chk_limits lim;
} check_args;

/* One scene loaded for checking: a core of it (its debugger not built:
 * the comparison makes its own cameras), the scene as the student's
 * functions see it, and its kinds for the report. */
typedef struct loaded {
    const rs_door *door;
    rs_core *core;
    const char *file;            /* the scene's name in messages */
    int Tx, Ty, nobjects;
    rs_chk_scene cs;
    int kinds[RS_CHK_OBJECTS];
} loaded;

static int positive(const char *opt, const char *v, int max, int *out)
{
    char *end;
    errno = 0;
    long n = strtol(v, &end, 10);
    if (end == v || *end || errno || n < 1 || n > max) {
        rs_report("check: %s: '%s' is not a whole number from 1 to %d", opt, v, max);
        return 0;
    }
    *out = (int)n;
    return 1;
}

/* Splits a comma list of scenes into a. Returns 0 when it holds too many. */
static int scene_list(char *list, check_args *a)
{
    for (char *t = strtok(list, ","); t; t = strtok(NULL, ",")) {
        if (a->nscenes == MAX_SCENES) {
            rs_report("check: --scenes: at most %d scenes", MAX_SCENES);
            return 0;
        }
        a->scenes[a->nscenes++] = t;
    }
    return 1;
}

static int parse_args(int argc, char **argv, check_args *a)
{
    static const char *files[4096];
    a->files = files;
    for (int i = 0; i < argc; i++) {
        const char *arg = argv[i];
        const char *next = i + 1 < argc ? argv[i + 1] : NULL;
        rs_options o = rs_options_default();
        rs_error msg;
        int at = i;
        const rs_option_arg t = rs_options_read_arg(&o, argc, argv, &at, &msg);
        if (t == RS_OPTION_BAD) {
            rs_report_error(&msg);
            return 0;
        }
        if (t == RS_OPTION_READ) {
            /* --precision chooses the core the reference is computed in;
             * the others would narrow what check tries on its own */
            if (strncmp(arg, "--precision", 11) != 0) {
                rs_report("check: %s: check tries every reading of the lecture itself "
                          "(docs/students.md); only --precision applies", arg);
                return 0;
            }
            a->precision = o.precision;
            i = at - 1;
            continue;
        }
        if (strcmp(arg, "--values") == 0) {
            a->values = 1;
        } else if (strcmp(arg, "--grade") == 0) {
            a->grade = 1;
        } else if (strcmp(arg, "--debug") == 0) {
            a->debug = 1;
        } else if (strcmp(arg, "--screenshot") == 0 || strcmp(arg, "--actions") == 0 ||
                   strcmp(arg, "--size") == 0 || strcmp(arg, "--theme") == 0 ||
                   strcmp(arg, "--export-dir") == 0 || strcmp(arg, "--export-format") == 0) {
            /* the window's own, passed on with --debug and checked there */
            if (!next) {
                rs_report("check: %s needs a value", arg);
                return 0;
            }
            if (a->nwin + 2 > (int)(sizeof a->win / sizeof a->win[0])) {
                rs_report("check: %s: too many window options", arg);
                return 0;
            }
            a->win[a->nwin++] = argv[i];
            a->win[a->nwin++] = argv[++i];
        } else if (strcmp(arg, "--json") == 0) {
            a->json = 1;
        } else if (strcmp(arg, "--csv") == 0) {
            a->csv = 1;
        } else if (strcmp(arg, "--scenes") == 0 || strcmp(arg, "--time") == 0 ||
                   strcmp(arg, "--memory") == 0) {
            if (!next) {
                rs_report("check: %s needs a value", arg);
                return 0;
            }
            i++;
            if (strcmp(arg, "--scenes") == 0 && !scene_list(argv[i], a))
                return 0;
            if (strcmp(arg, "--time") == 0 && !positive(arg, next, 3600, &a->lim.cpu_s))
                return 0;
            if (strcmp(arg, "--memory") == 0 && !positive(arg, next, 65536, &a->lim.mem_mib))
                return 0;
        } else if (arg[0] == '-' && arg[1]) {
            rs_report("check: unknown option '%s' (see raystep --help)", arg);
            return 0;
        } else if (a->grade) {
            if (a->nfiles == (int)(sizeof files / sizeof files[0])) {
                rs_report("check: --grade: at most %d files at once",
                          (int)(sizeof files / sizeof files[0]));
                return 0;
            }
            a->files[a->nfiles++] = arg;
        } else if (!a->file) {
            a->file = arg;
        } else if (a->nscenes == 0) {
            a->scenes[a->nscenes++] = arg;
        } else {
            rs_report("check: one file and one scene at a time ('%s')", arg);
            return 0;
        }
    }
    if (a->grade ? a->nfiles == 0 : !a->file) {
        rs_report("check: no file given (usage: raystep check STUDENT.c [SCENE], raystep "
                  "check --values FILE [SCENE], raystep check --grade FILE.c... --json|--csv)");
        return 0;
    }
    if (a->nwin && !a->debug) {
        rs_report("check: %s is the window's: it needs --debug", a->win[0]);
        return 0;
    }
    if (a->debug && a->grade) {
        rs_report("check: --debug opens one submission's window: not with --grade");
        return 0;
    }
    if (a->grade && a->json == a->csv) {
        rs_report("check: --grade needs one of --json and --csv");
        return 0;
    }
    if (a->nscenes == 0) {
        /* the lecture's scene: here, else the installed one */
        static char share[4096];
        a->scenes[a->nscenes++] = access("scenes/lecture.scene", R_OK) == 0
                                      ? "scenes/lecture.scene"
                                      : rs_share_path("scenes/lecture.scene", share, sizeof share);
    }
    a->lim.wall_s = 3 * a->lim.cpu_s + 5;
    a->lim.quiet = a->grade;
    return 1;
}

/* Loads a scene and checks it holds only what the student interface has. */
static int load_scene(const char *path, int precision, loaded *l)
{
    rs_error e;
    rs_options o = rs_options_default();
    o.precision = precision;
    l->door = rs_door_for(&o);
    if (!l->door)
        return 0;
    const rs_core_source src = {path, NULL, 0, NULL};
    l->core = l->door->load(&src, &e);
    if (!l->core) {
        rs_report_scene_error(&e, path);
        return 0;
    }
    const rs_core_state *st = l->door->state(l->core);
    l->file = st->file;
    l->Tx = st->Tx, l->Ty = st->Ty, l->nobjects = st->nobjects;
    rs_chk_misfit m;
    switch (l->door->check_scene(l->core, &l->cs, l->kinds, &m, &e)) {
    case RS_CHK_SCENE_OK:
        return 1;
    case RS_CHK_SCENE_CAMERA:
        rs_report_scene_error(&e, path);
        break;
    case RS_CHK_SCENE_MANY:
        rs_report("%s: check: at most %d objects (this scene has %d)", path, RS_CHK_OBJECTS,
                  l->nobjects);
        break;
    default:
        rs_report("%s:%d: check: the student interface has spheres and planes only; this "
                  "scene has a %s", path, m.line, _(m.kind));
        break;
    }
    l->door->close(l->core);
    return 0;
}

static int remove_one(const char *path, const struct stat *st, int flag, struct FTW *ftw)
{
    (void)st, (void)flag, (void)ftw;
    remove(path);
    return 0;
}

/* Compiles file into dir/student.so with cc, its messages passed through
 * (or dropped when quiet). Returns 1 on success. */
static int compile(const char *file, const char *dir, int quiet, char *so, size_t n)
{
    char inc[4200], exe[4096];
    rs_exe_dir(exe, sizeof exe);
    snprintf(inc, sizeof inc, "-I%s../include", exe);
    /* installed, PREFIX/bin/raystep beside PREFIX/include; in the build tree,
     * build/raystep beside the source's include/ */
    snprintf(so, n, "%s/student.so", dir);
    fflush(NULL);
    const pid_t pid = fork();
    if (pid == 0) {
        /* the compiler reads the student's file: a minute of CPU, 4 GiB of
         * address space, and no terminal to wait on (an #include of /dev/stdin) */
        struct rlimit cpu = {60, 61}, as = {(rlim_t)4 << 30, (rlim_t)4 << 30};
        setrlimit(RLIMIT_CPU, &cpu);
        setrlimit(RLIMIT_AS, &as);
        if (!freopen("/dev/null", "r", stdin) || (quiet && !freopen("/dev/null", "w", stderr)))
            _exit(127);
        dup2(2, 1);
        execlp("cc", "cc", "-std=c11", "-O1", "-fPIC", "-shared", "-Wall", inc, "-o", so, file,
               "-lm", (char *)NULL);
        fprintf(stderr, "raystep: check: cannot run cc: %s\n", strerror(errno));
        _exit(127);
    }
    int status = 0;
    if (pid < 0)
        return 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR)
        ;
    return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

/* One comparison's outcome, for the report and a grade's row. */
typedef struct graded {
    int compiled;
    rs_chk_outcome run;
    rs_chk_result res;
    double seconds;
} graded;

/* Compiles and runs file on scene l, filling g. Returns 0, or 2 when the
 * temporary folder cannot be made. */
static int check_file(const char *file, loaded *l, const rs_chk_limits *lim, graded *g,
                      const rs_chk_result *follow, rs_chk_debug *dbg)
{
    memset(g, 0, sizeof *g);
    struct timespec t0, t1;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    const char *tmp = getenv("TMPDIR");
    char dir[4096], work[4200], so[4300];
    snprintf(dir, sizeof dir, "%s/raystep-check-XXXXXX", tmp && *tmp ? tmp : "/tmp");
    if (!mkdtemp(dir)) {
        rs_report("check: cannot make a temporary folder: %s", strerror(errno));
        return 2;
    }
    g->compiled = compile(file, dir, lim->quiet, so, sizeof so);
    snprintf(work, sizeof work, "%s/work", dir);
    if (g->compiled && mkdir(work, 0700) == 0) {
        struct rs_chk_cmp *cmp = follow ? rs_chk_debug_cmp(l->door, l->core, 0, follow, dbg)
                                        : l->door->check_new(l->core, 0);
        if (cmp) {
            rs_chk_run(so, work, &l->cs, lim, l->door->check_take, cmp, &g->run);
            l->door->check_result(cmp, &g->res);
            l->door->check_free(cmp);
        } else {
            g->run.end = RS_END_SETUP;
            snprintf(g->run.msg, sizeof g->run.msg, "%s", strerror(ENOMEM));
        }
    }
    nftw(dir, remove_one, 16, FTW_DEPTH | FTW_PHYS);
    clock_gettime(CLOCK_MONOTONIC, &t1);
    g->seconds = (double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0.tv_nsec);
    return 0;
}

/* A run that did not come to the end, or to a divergence, was stopped. */
static int stopped(const graded *g)
{
    return g->run.end != RS_END_DONE && g->run.end != RS_END_STOPPED;
}

/* --debug: the window at the first divergence, the student's numbers
 * collected by a second run that follows the reading found (check_debug.c). */
static int debug_file(const check_args *a, loaded *l, const rs_chk_result *res)
{
    rs_chk_debug *d = rs_chk_debug_new();
    graded g;
    if (!d || check_file(a->file, l, &a->lim, &g, res, d)) {
        rs_chk_debug_free(d);
        return RS_EXIT_INPUT;
    }
    const int st = rs_chk_debug_open(a->file, l->file, l->Tx, l->door->name, res, d, a->nwin,
                                     (char **)a->win);
    rs_chk_debug_free(d);
    return st ? st : 1;
}

static int check_one(const check_args *a, loaded *l)
{
    graded g;
    if (check_file(a->file, l, &a->lim, &g, NULL, NULL))
        return RS_EXIT_INPUT;
    if (!g.compiled) {
        rs_report("check: %s does not compile", a->file);
        return RS_EXIT_INPUT;
    }
    if (!g.run.contained && g.run.end != RS_END_SETUP)
        rs_report("check: this system has no system-call filter (seccomp): the submission "
                  "ran with its limits and its own folder only (docs/students.md)");
    if (g.run.end == RS_END_LOAD || g.run.end == RS_END_SETUP) {
        char why[1024];
        rs_chk_stop_text(&g.run, l->kinds, &a->lim, why, sizeof why);
        rs_report("check: %s: %s", a->file, why);
        return RS_EXIT_INPUT;
    }
    /* a divergence before the stop is the first thing wrong; else the stop */
    if (stopped(&g) && g.res.agrees) {
        char why[1024];
        rs_chk_stop_text(&g.run, l->kinds, &a->lim, why, sizeof why);
        printf(_("%s: stopped on %s: %s\n"), a->file, l->file, why);
        return 1;
    }
    rs_chk_print(a->file, l->file, &g.res, l->kinds);
    if (a->debug && !g.res.agrees)
        return debug_file(a, l, &g.res);
    return g.res.agrees ? RS_EXIT_OK : 1;
}

/* A values file's records on their way to the comparison: a pixel off the
 * screen or an object the scene does not have is bad input, said with the
 * file's line. */
typedef struct values_gate {
    struct rs_chk_cmp *cmp;
    const loaded *l;
    const char *path;
    int bad;
} values_gate;

static int gate(void *ctx, const rs_chk_rec *r)
{
    values_gate *g = ctx;
    const loaded *s = g->l;
    if (r->x >= 0 && (r->x >= s->Tx || r->y < 0 || r->y >= s->Ty)) {
        rs_report("%s:%d: pixel %d %d is off the screen of %s (%d × %d)", g->path, r->line, r->x,
                  r->y, s->file, s->Tx, s->Ty);
        return g->bad = 1;
    }
    const int k = r->q == RS_Q_NEAREST ? r->n : r->obj;
    if (k >= s->nobjects) {
        rs_report("%s:%d: object %d: %s has %d objects, numbered from 0", g->path, r->line, k,
                  s->file, s->nobjects);
        return g->bad = 1;
    }
    return s->door->check_take(g->cmp, r);
}

/* --debug for a values file: read a second time, following the reading found. */
static int debug_values(const check_args *a, loaded *l, const rs_chk_result *res)
{
    rs_chk_debug *d = rs_chk_debug_new();
    values_gate g = {d ? rs_chk_debug_cmp(l->door, l->core, 1, res, d) : NULL, l, a->file, 0};
    if (!g.cmp) {
        rs_chk_debug_free(d);
        rs_report("check: out of memory");
        return RS_EXIT_IO;
    }
    const int bad = rs_chk_values(a->file, gate, &g) || g.bad;
    l->door->check_free(g.cmp);
    const int st = bad ? RS_EXIT_INPUT
                       : rs_chk_debug_open(a->file, l->file, l->Tx, l->door->name, res, d, a->nwin,
                                           (char **)a->win);
    rs_chk_debug_free(d);
    return st ? st : 1;
}

static int check_values(const check_args *a, loaded *l)
{
    values_gate g = {l->door->check_new(l->core, 1), l, a->file, 0};
    struct rs_chk_cmp *cmp = g.cmp;
    if (!cmp) {
        rs_report("check: out of memory");
        return RS_EXIT_IO;
    }
    if (rs_chk_values(a->file, gate, &g) || g.bad) {
        l->door->check_free(cmp);
        return RS_EXIT_INPUT;
    }
    rs_chk_result res;
    l->door->check_result(cmp, &res);
    l->door->check_free(cmp);
    rs_chk_print(a->file, l->file, &res, l->kinds);
    if (a->debug && !res.agrees)
        return debug_values(a, l, &res);
    return res.agrees ? RS_EXIT_OK : 1;
}

/* ---- a teacher's batch ---------------------------------------------------- */

/* The outcome of a row in one word, for the JSON and CSV. */
static const char *verdict(const graded *g)
{
    if (!g->compiled)
        return "not-compiled";
    switch (g->run.end) {
    case RS_END_LOAD: return "not-loaded";
    case RS_END_SETUP: return "not-run";
    case RS_END_DONE: case RS_END_STOPPED: return g->res.agrees ? "agrees" : "diverges";
    default: return g->res.agrees ? "stopped" : "diverges";
    }
}

/* The first divergence, or why it stopped, as one line of text ("" if neither). */
static void first_problem(const graded *g, const loaded *l, const rs_chk_limits *lim, char *buf,
                          size_t n)
{
    buf[0] = '\0';
    if (!g->compiled)
        return;
    if (!g->res.agrees && (g->run.end == RS_END_DONE || g->run.end == RS_END_STOPPED ||
                           g->res.compared > 0)) {
        const rs_chk_div *d = &g->res.div;
        const int kind = d->obj >= 0 ? l->kinds[d->obj] : 0;
        if (d->order)
            snprintf(buf, n, "%s (%d, %d)", rs_chk_step(RS_Q_V, 0), d->x, d->y);
        else if (d->x < 0)
            snprintf(buf, n, "%s: %s", rs_chk_step(d->q, kind), rs_chk_name(d->q));
        else if (d->obj < 0)
            snprintf(buf, n, "%s: %s (%d, %d)", rs_chk_step(d->q, kind), rs_chk_name(d->q), d->x, d->y);
        else
            snprintf(buf, n, "%s: %s, object %d (%d, %d)", rs_chk_step(d->q, kind),
                     rs_chk_name(d->q), d->obj, d->x, d->y);
    } else {
        rs_chk_stop_text(&g->run, l->kinds, lim, buf, n);
    }
}

/* A CSV field, quoted when it holds a comma, a quote or a newline. */
static void csv_field(const char *s, int last)
{
    if (strpbrk(s, ",\"\n")) {
        putchar('"');
        for (; *s; s++) {
            if (*s == '"')
                putchar('"');
            putchar(*s);
        }
        putchar('"');
    } else {
        fputs(s, stdout);
    }
    putchar(last ? '\n' : ',');
}

static void progress(int done, int total, const char *name)
{
    if (!isatty(2))
        return;
    fprintf(stderr, "\rraystep: check: %d/%d %s\033[K%s", done, total, name,
            done == total ? "\n" : "");
    fflush(stderr);
}

static int check_grade(const check_args *a, loaded *scenes, int nscenes)
{
    json_t *rows = a->json ? json_array() : NULL;
    if (a->csv)
        printf("file,scene,compiled,verdict,agreed,first,reading,seconds\n");
    const int total = a->nfiles * nscenes;
    int done = 0;
    for (int f = 0; f < a->nfiles; f++)
        for (int k = 0; k < nscenes; k++) {
            progress(done, total, a->files[f]);
            graded g;
            if (check_file(a->files[f], &scenes[k], &a->lim, &g, NULL, NULL)) {
                json_decref(rows);
                return RS_EXIT_INPUT;
            }
            done++;
            char first[1024], reading[256], agreed[32], secs[32];
            first_problem(&g, &scenes[k], &a->lim, first, sizeof first);
            rs_chk_reading_name(&g.res.reading, reading, sizeof reading);
            if (!g.compiled || g.run.end == RS_END_LOAD || g.run.end == RS_END_SETUP)
                reading[0] = '\0';
            snprintf(agreed, sizeof agreed, "%ld", g.res.compared);
            snprintf(secs, sizeof secs, "%.3f", g.seconds);
            if (rows) {
                json_t *o = json_object();
                json_object_set_new(o, "file", json_string(a->files[f]));
                json_object_set_new(o, "scene", json_string(scenes[k].file));
                json_object_set_new(o, "compiled", json_boolean(g.compiled));
                json_object_set_new(o, "verdict", json_string(verdict(&g)));
                json_object_set_new(o, "agreed", json_integer(g.res.compared));
                json_object_set_new(o, "first", first[0] ? json_string(first) : json_null());
                json_object_set_new(o, "reading", reading[0] ? json_string(reading) : json_null());
                json_object_set_new(o, "seconds", json_real(g.seconds));
                json_array_append_new(rows, o);
            } else {
                csv_field(a->files[f], 0);
                csv_field(scenes[k].file, 0);
                csv_field(g.compiled ? "yes" : "no", 0);
                csv_field(verdict(&g), 0);
                csv_field(agreed, 0);
                csv_field(first, 0);
                csv_field(reading, 0);
                csv_field(secs, 1);
            }
        }
    progress(done, total, "");
    if (rows) {
        json_t *top = json_pack("{s:o}", "rows", rows);
        char *text = json_dumps(top, JSON_INDENT(2) | JSON_PRESERVE_ORDER);
        if (text)
            puts(text);
        free(text);
        json_decref(top);
    }
    return RS_EXIT_OK;
}

int rs_cmd_check(int argc, char **argv)
{
    check_args a;
    memset(&a, 0, sizeof a);
    a.lim.cpu_s = 10;
    a.lim.mem_mib = 512;
    a.precision = -1;
    if (!parse_args(argc, argv, &a))
        return RS_EXIT_INPUT;
    static loaded scenes[MAX_SCENES];
    for (int i = 0; i < a.nscenes; i++)
        if (!load_scene(a.scenes[i], a.precision, &scenes[i])) {
            for (int j = 0; j < i; j++)
                scenes[j].door->close(scenes[j].core);
            return RS_EXIT_INPUT;
        }
    int status;
    if (a.grade)
        status = check_grade(&a, scenes, a.nscenes);
    else if (a.values)
        status = check_values(&a, &scenes[0]);
    else
        status = check_one(&a, &scenes[0]);
    for (int i = 0; i < a.nscenes; i++)
        scenes[i].door->close(scenes[i].core);
    return status;
}
