/*
 * lesson.c — lesson: opening a lesson, running it to its end or to a step,
 * and reading the lessons' index.
 *
 * Each run starts from nothing: a new sandbox, no scene, the lesson's view
 * reset. Going to step i runs the script again from its first line and
 * stops it, uncatchably, when step i ends; the debugger and the view then
 * hold that step's state. The debugger is deterministic, so a step reached
 * again, forwards or backwards, is the same step.
 */
#include <lauxlib.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/input.h"
#include "core/utf8.h"
#include "draw/file.h"
#include "base/i18n.h"
#include "lesson/run.h"

/* The wall time a run may take, a safety net behind the budget:
 * RS_LESSON_SECONDS, or the environment's RAYSTEP_LESSON_SECONDS for a
 * machine on which the debugger's work is much slower (under valgrind,
 * `lesson --check` takes about 20 times as long). The lesson cannot change it. Returns NULL, or the variable's text if it
 * is anything but a number of seconds above 0 and at most
 * RS_LESSON_SECONDS_MAX (and then *s is left alone). */
static const char *time_limit(double *s)
{
    const char *v = getenv("RAYSTEP_LESSON_SECONDS");
    if (!v)
        return NULL;
    char *end;
    const double t = strtod(v, &end);
    if (end == v || *end != '\0' || !(t > 0 && t <= RS_LESSON_SECONDS_MAX))
        return v;
    *s = t;
    return NULL;
}

/* The units of work a run may spend: RS_LESSON_BUDGET, or the
 * environment's RAYSTEP_LESSON_BUDGET for a lesson that does more (a large
 * frame run to its end). The lesson cannot change it. Returns NULL, or the
 * variable's text if it is anything but a whole number from 1 to
 * RS_LESSON_BUDGET_MAX (and then *units is left alone). */
static const char *budget(long long *units)
{
    const char *v = getenv("RAYSTEP_LESSON_BUDGET");
    if (!v)
        return NULL;
    long long n = 0;
    const char *c = v;
    for (; *c >= '0' && *c <= '9' && n <= RS_LESSON_BUDGET_MAX; c++)
        n = n * 10 + (*c - '0');
    if (c == v || *c != '\0' || n < 1 || n > RS_LESSON_BUDGET_MAX)
        return v;
    *units = n;
    return NULL;
}

static const rs_door *door_used; /* rs_lesson_use_door */

void rs_lesson_use_door(const rs_door *door) { door_used = door; }

rs_status rs_lesson_open(rs_lesson **out, const char *path, rs_lang lang, rs_error *e)
{
    *out = NULL;
    double seconds = RS_LESSON_SECONDS;
    const char *limit = time_limit(&seconds);
    if (limit) {
        char shown[64];
        rs_utf8_escape(limit, strlen(limit), shown, sizeof shown);
        return rs_error_set(e, RS_ERR_USAGE, path, 0, 0,
                            "RAYSTEP_LESSON_SECONDS must be a number of seconds above 0 and at most %g, not '%s'",
                            RS_LESSON_SECONDS_MAX, shown);
    }
    long long units = RS_LESSON_BUDGET;
    const char *bad_budget = budget(&units);
    if (bad_budget) {
        char shown[64];
        rs_utf8_escape(bad_budget, strlen(bad_budget), shown, sizeof shown);
        return rs_error_set(e, RS_ERR_USAGE, path, 0, 0,
                            "RAYSTEP_LESSON_BUDGET must be a whole number of units of work from 1 to %lld, not '%s'",
                            RS_LESSON_BUDGET_MAX, shown);
    }
    if (!door_used)
        return rs_error_set(e, RS_ERR_USAGE, path, 0, 0, "no precision to run a lesson in (no door given)");
    rs_lesson *l = calloc(1, sizeof *l);
    if (!l)
        return rs_error_set(e, RS_ERR_NOMEM, path, 0, 0, "out of memory");
    snprintf(l->path, sizeof l->path, "%s", path);
    l->lang = lang;
    l->door = door_used;
    l->seconds = seconds;
    l->budget = units;
    rs_file_input(path); /* no output of this run may replace it */
    FILE *f;
    const rs_status opened = rs_input_open(&f, path, e);
    if (opened != RS_OK) {
        free(l);
        return opened;
    }
    l->text = malloc(RS_LESSON_TEXT + 1);
    if (!l->text) {
        fclose(f);
        free(l);
        return rs_error_set(e, RS_ERR_NOMEM, path, 0, 0, "out of memory");
    }
    l->len = fread(l->text, 1, RS_LESSON_TEXT + 1, f);
    int bad = ferror(f);
    fclose(f);
    if (bad || l->len > RS_LESSON_TEXT) {
        rs_lesson_close(l);
        return bad ? rs_error_set(e, RS_ERR_IO, path, 0, 0, "cannot read: read error")
                   : rs_error_set(e, RS_ERR_IO, path, 0, 0, "a lesson is at most %u bytes",
                                  RS_LESSON_TEXT);
    }
    rs_view_init(&l->view);
    l->view.lang = lang;
    *out = l;
    return RS_OK;
}

void rs_lesson_drop_scene(rs_lesson *l)
{
    if (l->core)
        l->door->close(l->core);
    l->core = NULL;
    l->view.core = NULL;
    l->view.break_xy = l->view.nbreak = NULL;
}

void rs_lesson_close(rs_lesson *l)
{
    if (!l)
        return;
    rs_sandbox_close(l);
    rs_lesson_drop_scene(l);
    free(l->screen);
    free(l->text);
    free(l);
}

/* "FILE:LINE: message" into e, with e->file and e->line parsed back out so
 * hosts can point at the line. */
/* Lua shortens a chunk's name to its last few dozen bytes behind "...": a
 * message that begins with the tail of the lesson's path gets the whole
 * path back, so that its file:line names the file wherever it lies. */
static const char *whole_place(const rs_lesson *l, const char *msg, char *buf, size_t n)
{
    if (strncmp(msg, "...", 3) != 0)
        return msg;
    const size_t plen = strlen(l->path);
    for (const char *c = strchr(msg + 3, ':'); c; c = strchr(c + 1, ':')) {
        const size_t tail = (size_t)(c - (msg + 3));
        if (c[1] >= '0' && c[1] <= '9' && tail <= plen && memcmp(l->path + plen - tail, msg + 3, tail) == 0) {
            snprintf(buf, n, "%s%s", l->path, c);
            return buf;
        }
    }
    return msg;
}

static rs_status failed(rs_lesson *l, const char *msg, rs_error *e)
{
    if (!e)
        return RS_ERR_PARSE;
    char placed[sizeof e->msg];
    msg = whole_place(l, msg, placed, sizeof placed);
    /* The message is Lua's or the runner's, already whole: it is kept as
     * given (no format to translate), with a place if Lua gave none (a
     * binary chunk is refused before any line). */
    memset(e, 0, sizeof *e);
    const char *c = strchr(msg, ':');
    char whole[sizeof e->msg];
    if (!(c && c[1] >= '0' && c[1] <= '9'))
        snprintf(whole, sizeof whole, "%.255s:1: %.250s", l->path, msg);
    else
        snprintf(whole, sizeof whole, "%s", msg);
    /* A lesson's own words (error("..."), a bad name) may hold any bytes:
     * shown as "\xNN" where they are not printable UTF-8. */
    rs_utf8_escape(whole, strlen(whole), e->msg, sizeof e->msg);
    c = strchr(e->msg, ':');
    if (c && c - e->msg < (long)sizeof e->file) {
        snprintf(e->file, sizeof e->file, "%.*s", (int)(c - e->msg), e->msg);
        e->line = atoi(c + 1);
    }
    return RS_ERR_PARSE;
}

/* The script's end closes its last step (in protected mode: the step may
 * be the one to stop at, or a slide whose callback runs). */
static int close_last(lua_State *L)
{
    rs_lesson *l = *(rs_lesson **)lua_getextraspace(L);
    rs_api_end_step(L, l);
    return 0;
}

static rs_options start;   /* the reading a run starts with (rs_lesson_use_options) */
static int start_given;    /* 0: rs_options_default() */

void rs_lesson_use_options(const rs_options *o)
{
    start = *o;
    start_given = 1;
}

/* One run from the first line: to the end (target −1) or to the end of step
 * target. */
static rs_status run(rs_lesson *l, int target, rs_lesson_slide_fn fn, void *user, rs_error *e)
{
    rs_sandbox_close(l);
    rs_lesson_drop_scene(l);
    rs_view_init(&l->view);
    l->view.lang = l->lang;
    l->opts = start_given ? start : rs_options_default();
    l->title[0] = l->narration[0] = '\0';
    l->nlangs = l->langs_given = 0;
    l->target = target;
    l->step = l->slides = l->slide_marked = l->touched = 0;
    l->reached = 0;
    memset(&l->ask, 0, sizeof l->ask);
    free(l->screen);
    l->screen = NULL;
    l->slide_fn = fn;
    l->slide_user = user;
    lua_State *L = rs_sandbox_open(l);
    if (!L)
        return rs_error_set(e, RS_ERR_NOMEM, l->path, 0, 0, "out of memory");
    char chunk[520];
    snprintf(chunk, sizeof chunk, "@%s", l->path);
    /* Text only ("t"): bytecode could break the sandbox. It is named here,
     * in the lesson's language, before Lua would refuse it in its own words. */
    /* A byte order mark, as some editors begin a UTF-8 file, is not Lua:
     * skipped, as luaL_loadfile skips it. */
    const size_t bom = l->len >= 3 && memcmp(l->text, "\xEF\xBB\xBF", 3) == 0 ? 3 : 0;
    int st = LUA_ERRSYNTAX;
    if (l->len > bom && l->text[bom] == LUA_SIGNATURE[0])
        lua_pushstring(L, rs_tr_in(l->lang, N_("the file is compiled Lua (bytecode): a lesson is "
                                               "read as text only")));
    else
        st = luaL_loadbufferx(L, l->text + bom, l->len - bom, chunk, "t");
    if (st == LUA_OK)
        st = lua_pcall(L, 0, 0, 0);
    /* A last step that a pause has already closed is not a step of its own. */
    if (st == LUA_OK && l->abort == RS_ABORT_NONE && (l->step == 0 || l->touched || l->slide_marked)) {
        lua_pushcfunction(L, close_last);
        st = lua_pcall(L, 0, 0, 0);
    }
    rs_status result = RS_OK;
    if (l->abort == RS_ABORT_STOP)
        result = RS_OK;
    else if (l->abort != RS_ABORT_NONE)
        result = failed(l, l->abort_msg, e);
    else if (st != LUA_OK)
        result = failed(l, lua_type(L, -1) == LUA_TSTRING ? lua_tostring(L, -1)
                                                          : rs_tr_in(l->lang, N_("the error raised is not a text")), e);
    if (result == RS_OK && l->abort != RS_ABORT_STOP) { /* a complete run */
        l->nsteps = l->step;
        l->nslides = l->slides;
        l->reached = l->step > 0 ? l->step - 1 : 0;
    } else if (result != RS_OK) {
        l->reached = l->step;
    }
    rs_sandbox_close(l);
    return result;
}

rs_status rs_lesson_run(rs_lesson *l, rs_lesson_slide_fn slide, void *user, rs_error *e)
{
    return run(l, -1, slide, user, e);
}

rs_status rs_lesson_goto(rs_lesson *l, int i, rs_error *e)
{
    if (l->nsteps == 0) { /* the number of steps: one complete run first */
        rs_status st = run(l, -1, NULL, NULL, e);
        if (st != RS_OK)
            return st;
    }
    if (i < 0)
        i = 0;
    if (i >= l->nsteps)
        i = l->nsteps - 1;
    return run(l, i, NULL, NULL, e);
}

void rs_lesson_set_lang(rs_lesson *l, rs_lang lang) { l->lang = lang; }

void rs_lesson_on_check(rs_lesson *l, rs_lesson_check_fn fn, void *user)
{
    l->check_fn = fn;
    l->check_user = user;
}

int rs_lesson_steps(const rs_lesson *l) { return l->nsteps; }
int rs_lesson_step(const rs_lesson *l) { return l->reached; }
int rs_lesson_slides(const rs_lesson *l) { return l->nslides; }
const char *rs_lesson_path(const rs_lesson *l) { return l->path; }
const rs_door *rs_lesson_door(const rs_lesson *l) { return l->door; }
const rs_core *rs_lesson_core(const rs_lesson *l) { return l->core; }
const rs_view *rs_lesson_view(const rs_lesson *l) { return &l->view; }
const char *rs_lesson_narration(const rs_lesson *l) { return l->narration; }
const rs_lesson_ask *rs_lesson_question(const rs_lesson *l) { return &l->ask; }
void rs_lesson_check_screen(rs_lesson *l, int on) { l->check_screen = on; }

const char *rs_lesson_title(const rs_lesson *l)
{
    if (l->title[0])
        return l->title;
    const char *slash = strrchr(l->path, '/');
    return slash ? slash + 1 : l->path;
}

void rs_lesson_status(const rs_lesson *l, char *b, size_t n)
{
    if (l->nsteps > 0)
        snprintf(b, n, rs_tr_in(l->lang, N_("%s · step %d of %d")), rs_lesson_title(l), l->reached + 1,
                 l->nsteps);
    else
        snprintf(b, n, rs_tr_in(l->lang, N_("%s · step %d, where the lesson stops")), rs_lesson_title(l),
                 l->reached + 1);
}

int rs_lesson_index(const char *index, char (*paths)[512], int max, rs_error *e)
{
    FILE *f;
    if (rs_input_open(&f, index, e) != RS_OK)
        return -1;
    const char *slash = strrchr(index, '/');
    int dir = slash ? (int)(slash - index + 1) : 0;
    char line[600];
    int n = 0;
    while (n < max && fgets(line, sizeof line, f)) {
        line[strcspn(line, "#\r\n")] = '\0';
        char *p = line;
        while (*p == ' ' || *p == '\t')
            p++;
        size_t len = strlen(p);
        while (len && (p[len - 1] == ' ' || p[len - 1] == '\t'))
            p[--len] = '\0';
        if (!len)
            continue;
        snprintf(paths[n++], 512, "%.*s%.*s", dir, index, 500 - dir, p);
    }
    fclose(f);
    return n;
}
