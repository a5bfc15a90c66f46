/*
 * presenter.c — app: the lesson presenter window.
 *
 * The window shows the debugger's four panels as the lesson set them up at
 * its current step, with the step's narration in large type across the
 * foot. Going forwards or backwards re-runs the lesson to that step
 * (rs_lesson_goto), so every step looks the same however it was reached.
 * Every input is a presenter action, so --actions drives the window exactly
 * as a remote does.
 */
#include "app/presenter.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <unistd.h>

#include "app/app_opts.h"
#include "app/window.h"
#include "base/i18n.h"
#include "draw/layout.h"
#include "base/where.h"
#include "draw/text.h"
#include "lesson/lesson.h"

#define MAX_LESSONS 64
#define DEFAULT_INDEX "lessons/index"

typedef enum pact {
    P_NONE, P_NEXT, P_BACK, P_FIRST, P_LAST, P_INDEX, P_UP, P_DOWN, P_ENTER, P_CHOOSE,
    P_LANGUAGE, P_THEME, P_FULLSCREEN, P_FONT_LARGER, P_FONT_SMALLER, P_FONT_RESET, P_ESCAPE,
    P_QUIT
} pact;

/* One key or action word and what it does; `index` for P_CHOOSE. */
static const struct binding {
    const char *name;
    SDL_Keycode sym;
    unsigned mods; /* KMOD_CTRL if it needs Ctrl */
    pact act;
} bindings[] = {
    {"PgDn", SDLK_PAGEDOWN, 0, P_NEXT},    {"Space", SDLK_SPACE, 0, P_NEXT},
    {"Right", SDLK_RIGHT, 0, P_NEXT},      {"PgUp", SDLK_PAGEUP, 0, P_BACK},
    {"Left", SDLK_LEFT, 0, P_BACK},        {"Backspace", SDLK_BACKSPACE, 0, P_BACK},
    {"Home", SDLK_HOME, 0, P_FIRST},       {"End", SDLK_END, 0, P_LAST},
    {"I", SDLK_i, 0, P_INDEX},             {"Up", SDLK_UP, 0, P_UP},
    {"Down", SDLK_DOWN, 0, P_DOWN},        {"Return", SDLK_RETURN, 0, P_ENTER},
    {"L", SDLK_l, 0, P_LANGUAGE},          {"T", SDLK_t, 0, P_THEME},
    {"F", SDLK_f, 0, P_FULLSCREEN},        {"Ctrl+=", SDLK_EQUALS, KMOD_CTRL, P_FONT_LARGER},
    {"Ctrl+-", SDLK_MINUS, KMOD_CTRL, P_FONT_SMALLER}, {"Ctrl+0", SDLK_0, KMOD_CTRL, P_FONT_RESET},
    {"Esc", SDLK_ESCAPE, 0, P_ESCAPE},     {"Ctrl+Q", SDLK_q, KMOD_CTRL, P_QUIT},
    {"next", 0, 0, P_NEXT},     {"back", 0, 0, P_BACK},         {"first", 0, 0, P_FIRST},
    {"last", 0, 0, P_LAST},     {"index", 0, 0, P_INDEX},       {"language", 0, 0, P_LANGUAGE},
    {"theme", 0, 0, P_THEME},   {"quit", 0, 0, P_QUIT},
};

typedef struct presenter {
    rs_window win;
    rs_lesson *lesson;
    int step;
    char error[700];     /* the lesson's error, shown instead of the narration */
    char note[400];      /* the status bar's lesson and step */
    rs_view view;        /* what is drawn: the lesson's view with the presenter's choices */
    rs_theme_id theme;
    double font_scale;
    rs_lang lang;
    /* The lessons' list. */
    char index[512];
    char paths[MAX_LESSONS][512];
    char titles[MAX_LESSONS][200];
    int nlessons, listing, choice;
    int quit;
} presenter;

/* Shows step i of the lesson (clamped), or the lesson's error. */
static void show(presenter *p, int i)
{
    rs_error e;
    p->error[0] = '\0';
    if (rs_lesson_goto(p->lesson, i, &e) != RS_OK) {
        snprintf(p->error, sizeof p->error, "%s", e.msg);
        rs_app_say("raystep: %s\n", e.msg);
    }
    p->step = rs_lesson_step(p->lesson);
    p->view = *rs_lesson_view(p->lesson);
    p->view.theme = p->theme;
    p->view.font_scale = p->font_scale;
    p->view.frame_ms = -1;
    rs_view_clamp(&p->view);
    p->view.narration = p->error[0] ? p->error : rs_lesson_narration(p->lesson);
    snprintf(p->note, sizeof p->note, _("%s · step %d of %d"), rs_lesson_title(p->lesson),
             p->step + 1, rs_lesson_steps(p->lesson) > 0 ? rs_lesson_steps(p->lesson) : 1);
    p->view.note = p->note;
}

/* Opens lesson path at its first step. Returns 0 if it cannot be read. */
static int play(presenter *p, const char *path)
{
    rs_lesson *l;
    rs_error e;
    if (rs_lesson_open(&l, path, p->lang, &e) != RS_OK) {
        char m[1200];
        rs_error_format_tr(&e, rs_tr, m, sizeof m);
        rs_app_say("raystep: %s\n", m);
        return 0;
    }
    rs_lesson_close(p->lesson);
    p->lesson = l;
    show(p, 0);
    return 1;
}

/* A menu entry's text, cut to its size: copied by hand, where snprintf
   from one of the presenter's arrays into another is one gcc cannot tell
   apart from an overlapping copy. */
static void set_title(char *dst, size_t size, const char *src)
{
    size_t n = strlen(src);
    if (n >= size)
        n = size - 1;
    memcpy(dst, src, n);
    dst[n] = '\0';
}

/* Reads the index and each lesson's title (one run each). */
static void load_index(presenter *p)
{
    rs_error e;
    p->nlessons = rs_lesson_index(p->index, p->paths, MAX_LESSONS, &e);
    if (p->nlessons < 0)
        p->nlessons = 0;
    for (int i = 0; i < p->nlessons; i++) {
        rs_lesson *l;
        set_title(p->titles[i], sizeof p->titles[i], p->paths[i]);
        if (rs_lesson_open(&l, p->paths[i], p->lang, &e) != RS_OK)
            continue;
        rs_lesson_run(l, NULL, NULL, &e);
        set_title(p->titles[i], sizeof p->titles[i], rs_lesson_title(l));
        rs_lesson_close(l);
    }
}

static void apply(presenter *p, pact a, int index)
{
    const int last = rs_lesson_steps(p->lesson) - 1;
    if (p->listing) {
        switch (a) {
        case P_UP: p->choice = p->choice > 0 ? p->choice - 1 : 0; return;
        case P_DOWN: p->choice = p->choice + 1 < p->nlessons ? p->choice + 1 : p->choice; return;
        case P_CHOOSE: p->choice = index; /* fall through */
        case P_ENTER:
            if (p->choice >= 0 && p->choice < p->nlessons && play(p, p->paths[p->choice]))
                p->listing = 0;
            return;
        case P_INDEX: case P_ESCAPE: p->listing = 0; return;
        default: break;
        }
    }
    switch (a) {
    case P_NEXT: show(p, p->step + 1); break;
    case P_BACK: show(p, p->step - 1); break;
    case P_FIRST: show(p, 0); break;
    case P_LAST: show(p, last); break;
    case P_INDEX:
        load_index(p);
        p->listing = 1;
        p->choice = 0;
        for (int i = 0; i < p->nlessons; i++)
            if (strcmp(p->paths[i], rs_lesson_path(p->lesson)) == 0)
                p->choice = i;
        break;
    case P_LANGUAGE: {
        p->lang = (p->lang + 1) % rs_lang_count();
        rs_lang_set(p->lang);
        rs_lesson_set_lang(p->lesson, p->lang);
        show(p, p->step);
        break;
    }
    case P_THEME:
        p->theme = (rs_theme_id)((p->theme + 1) % RS_THEME_COUNT);
        p->view.theme = p->theme;
        break;
    case P_FULLSCREEN: rs_window_fullscreen(&p->win, !p->win.fullscreen); break;
    case P_FONT_LARGER: case P_FONT_SMALLER: case P_FONT_RESET:
        p->view.font_scale = p->font_scale;
        rs_view_font_step(&p->view, a == P_FONT_LARGER ? 1 : a == P_FONT_SMALLER ? -1 : 0);
        p->font_scale = p->view.font_scale;
        break;
    case P_ESCAPE:
        if (p->win.fullscreen)
            rs_window_fullscreen(&p->win, 0);
        else
            p->quit = 1;
        break;
    case P_QUIT: p->quit = 1; break;
    default: break;
    }
}

/* A key or action word of --actions: "PgDn", "next", "choose:2". */
static int parse_word(const char *w, size_t len, pact *a, int *index)
{
    if (len > 7 && strncmp(w, "choose:", 7) == 0) {
        *a = P_CHOOSE;
        *index = atoi(w + 7) - 1;
        return *index >= 0;
    }
    for (size_t i = 0; i < sizeof bindings / sizeof bindings[0]; i++)
        if (strlen(bindings[i].name) == len && strncasecmp(bindings[i].name, w, len) == 0) {
            *a = bindings[i].act;
            return 1;
        }
    return 0;
}

static pact from_key(const SDL_KeyboardEvent *k, int *index)
{
    const unsigned ctrl = (k->keysym.mod & KMOD_CTRL) ? KMOD_CTRL : 0;
    if (!ctrl && k->keysym.sym >= SDLK_1 && k->keysym.sym <= SDLK_9) {
        *index = (int)(k->keysym.sym - SDLK_1);
        return P_CHOOSE;
    }
    for (size_t i = 0; i < sizeof bindings / sizeof bindings[0]; i++)
        if (bindings[i].sym && bindings[i].sym == k->keysym.sym && bindings[i].mods == ctrl)
            return bindings[i].act;
    return P_NONE;
}

/* The lessons' list over the window. */
static void draw_index(cairo_t *cr, double w, double h, const presenter *p)
{
    const rs_theme *t = rs_theme_get(p->view.theme);
    const double px = fmax(12, h / 28) * p->font_scale, lh = px * 1.5;
    const int rows = p->nlessons > 0 ? p->nlessons : 1;
    const double bw = fmin(w * 0.8, px * 34), bh = lh * (rows + 2.2);
    const double bx = (w - bw) / 2, by = fmax(px, (h - bh) / 2);
    rs_theme_rgba(cr, t->bg, 0.6);
    cairo_rectangle(cr, 0, 0, w, h);
    cairo_fill(cr);
    rs_theme_rgb(cr, t->panel);
    cairo_rectangle(cr, bx, by, bw, bh);
    cairo_fill_preserve(cr);
    rs_theme_stroke_style(cr, t, RS_ROLE_VV, 1.5);
    cairo_stroke(cr);
    char m[600], esc[450];
    snprintf(m, sizeof m, "<b>%s</b>", _("Lessons (Up, Down, Enter or 1–9; I closes)"));
    rs_text(cr, RS_FONT_SANS, px, bx + px, by + px * 0.5, 0, t->title, m);
    if (p->nlessons == 0) {
        rs_text_escape(p->index, esc, sizeof esc);
        snprintf(m, sizeof m, _("no lessons listed in %s"), esc);
        rs_text(cr, RS_FONT_SANS, px, bx + px, by + lh * 1.5, 0, t->fg, m);
        return;
    }
    for (int i = 0; i < p->nlessons; i++) {
        double y = by + lh * (1.4 + i);
        if (i == p->choice) {
            rs_theme_rgb(cr, t->hl_bg);
            cairo_rectangle(cr, bx + px * 0.5, y - px * 0.15, bw - px, lh);
            cairo_fill(cr);
        }
        rs_text_escape(p->titles[i], esc, sizeof esc);
        /* the lessons' titles carry their number; an unnumbered one gets its key */
        if (p->titles[i][0] >= '0' && p->titles[i][0] <= '9')
            snprintf(m, sizeof m, "%s", esc);
        else
            snprintf(m, sizeof m, "%d   %s", i + 1, esc);
        rs_text(cr, RS_FONT_SANS, px, bx + px, y, 0, i == p->choice ? t->role[RS_ROLE_CURRENT].rgb : t->fg, m);
    }
}

static rs_status draw(presenter *p, const char *shot, rs_error *e)
{
    cairo_t *cr = rs_window_begin(&p->win);
    if (!cr)
        return rs_error_set(e, RS_ERR_NOMEM, NULL, 0, 0, "out of memory for the window");
    int lw, lh;
    rs_window_size(&p->win, &lw, &lh, &p->view.device_scale);
    rs_draw_window(cr, lw, lh, &p->view);
    if (p->listing)
        draw_index(cr, lw, lh, p);
    return rs_window_end(&p->win, cr, shot, e);
}

typedef struct opts {
    const char *lesson, *index, *actions, *shot;
    int width, height, theme;
} opts;

static int parse(opts *o, int argc, char **argv)
{
    memset(o, 0, sizeof *o);
    o->index = DEFAULT_INDEX;
    o->width = 1280;
    o->height = 720;
    o->theme = RS_THEME_DARK;
    for (int i = 0; i < argc; i++) {
        const char *a = argv[i];
        const char **slot = strcmp(a, "--index") == 0     ? &o->index
                          : strcmp(a, "--actions") == 0   ? &o->actions
                          : strcmp(a, "--screenshot") == 0 ? &o->shot
                          : NULL;
        const char *v = i + 1 < argc ? argv[i + 1] : NULL;
        if (slot || strcmp(a, "--size") == 0 || strcmp(a, "--theme") == 0) {
            if (!v) {
                rs_app_say(_("raystep: %s needs a value\n"), a);
                return 0;
            }
            i++;
            if (slot) {
                *slot = v;
            } else if (a[2] == 's') {
                if (!rs_app_pair(v, 64, 8192, &o->width, &o->height))
                    goto bad;
            } else if (strcmp(v, "dark") == 0 || strcmp(v, "light") == 0) {
                o->theme = v[0] == 'l' ? RS_THEME_LIGHT : RS_THEME_DARK;
            } else {
                goto bad;
            }
            continue;
        bad:
            rs_app_say(_("raystep: %.*s: bad value '%s'\n"), (int)strlen(a), a, v);
            return 0;
        }
        if (a[0] == '-' || o->lesson) {
            rs_app_say(_("raystep: lesson: unknown argument '%s' (see raystep --help)\n"), a);
            return 0;
        }
        o->lesson = a;
    }
    return 1;
}

/* Applies --actions, word by word. Returns 0 on an unknown word. */
static int run_actions(presenter *p, const char *list)
{
    for (const char *w = list; w && *w;) {
        size_t len = strcspn(w, ",");
        while (len && *w == ' ')
            w++, len--;
        size_t n = len;
        while (n && w[n - 1] == ' ')
            n--;
        pact a;
        int index = -1;
        if (n) {
            if (!parse_word(w, n, &a, &index)) {
                rs_app_say(_("raystep: --actions: '%.*s' is not a key or action of the lesson window\n"),
                        (int)n, w);
                return 0;
            }
            apply(p, a, index);
        }
        w += len;
        w += *w == ',';
    }
    return 1;
}

int rs_presenter_main(int argc, char **argv)
{
    opts o;
    if (!parse(&o, argc, argv))
        return 2;
    presenter *p = calloc(1, sizeof *p);
    if (!p) {
        rs_app_say("%s", _("raystep: out of memory\n"));
        return 1;
    }
    p->lang = rs_lang_current();
    p->theme = (rs_theme_id)o.theme;
    p->font_scale = 1;
    /* lessons/index from the working directory (a clone), else the installed one */
    char installed[1100];
    if (strcmp(o.index, DEFAULT_INDEX) == 0 && access(DEFAULT_INDEX, R_OK) != 0)
        o.index = rs_share_path(DEFAULT_INDEX, installed, sizeof installed);
    snprintf(p->index, sizeof p->index, "%s", o.index);
    int status = 0;
    if (!o.lesson) { /* the index's first lesson */
        rs_error e;
        p->nlessons = rs_lesson_index(p->index, p->paths, MAX_LESSONS, &e);
        if (p->nlessons <= 0) {
            rs_app_say(_("raystep: lesson: no lesson given and none listed in %s\n"), p->index);
            free(p);
            return 2;
        }
        o.lesson = p->paths[0];
    }
    if (!play(p, o.lesson)) {
        free(p);
        return 2;
    }
    if (SDL_Init(SDL_INIT_VIDEO) != 0) {
        rs_app_say(_("raystep: SDL: %s\n"), SDL_GetError());
        rs_lesson_close(p->lesson);
        free(p);
        return 1;
    }
    rs_error e;
    if (rs_window_open(&p->win, rs_lesson_title(p->lesson), o.width, o.height, &e) != RS_OK) {
        char m[1200];
        rs_error_format_tr(&e, rs_tr, m, sizeof m);
        rs_app_say("raystep: %s\n", m);
        status = 1;
    } else if (!run_actions(p, o.actions)) {
        status = 2;
    } else if (o.shot) {
        if (draw(p, o.shot, &e) != RS_OK) {
            char m[1200];
            rs_error_format_tr(&e, rs_tr, m, sizeof m);
            rs_app_say("raystep: %s\n", m);
            status = 1;
        }
    } else {
        int dirty = 1;
        while (!p->quit) {
            if (dirty && draw(p, NULL, &e) != RS_OK)
                break;
            dirty = 0;
            SDL_Event ev;
            if (!SDL_WaitEvent(&ev))
                break;
            do {
                int index = -1;
                pact a = P_NONE;
                if (ev.type == SDL_QUIT)
                    p->quit = 1;
                else if (ev.type == SDL_KEYDOWN)
                    a = from_key(&ev.key, &index);
                else if (ev.type == SDL_WINDOWEVENT)
                    dirty = 1;
                if (a != P_NONE) {
                    apply(p, a, index);
                    dirty = 1;
                }
            } while (SDL_PollEvent(&ev));
        }
    }
    if (p->win.win)
        rs_window_close(&p->win);
    SDL_Quit();
    rs_lesson_close(p->lesson);
    free(p);
    return status;
}
