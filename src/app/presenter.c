/*
 * presenter.c — app: the lesson presenter window.
 *
 * The window shows the debugger's four panels as the lesson set them up at
 * its current step, with the step's narration in large type across the
 * foot. Going forwards or backwards re-runs the lesson to that step
 * (rs_lesson_goto), so every step looks the same however it was reached.
 * Every input is a presenter command of the command table (commands.c), so
 * --actions drives the window exactly as a remote does. In student mode
 * (--student, S) a prediction's question takes the student's answer
 * (answer.c) and says whether it is right before the reveal.
 */
#include "app/presenter.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "app/answer.h"
#include "app/app_opts.h"
#include "app/commands.h"
#include "app/window.h"
#include "base/i18n.h"
#include "draw/layout.h"
#include "draw/layout_report.h"
#include "base/where.h"
#include "draw/text.h"
#include "lesson/lesson.h"

#define MAX_LESSONS 64
#define DEFAULT_INDEX "lessons/index"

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
    rs_answer answer;    /* student mode and the answer given at this step */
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
    rs_lesson_status(p->lesson, p->note, sizeof p->note);
    if (p->answer.on)
        rs_text_cat(p->note, sizeof p->note, " · %s", _("student mode"));
    rs_answer_reset(&p->answer);
    p->view.note = p->note;
    p->view.help = rs_commands_help(&p->view.nhelp); /* a lesson's view{help = true} */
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

static void apply(presenter *p, rs_cmd_id a, int index)
{
    const int last = rs_lesson_steps(p->lesson) - 1;
    if (p->listing) {
        switch (a) {
        case RS_CMD_UP: p->choice = p->choice > 0 ? p->choice - 1 : 0; return;
        case RS_CMD_DOWN: p->choice = p->choice + 1 < p->nlessons ? p->choice + 1 : p->choice; return;
        case RS_CMD_CHOOSE: p->choice = index; /* fall through */
        case RS_CMD_ENTER:
            if (p->choice >= 0 && p->choice < p->nlessons && play(p, p->paths[p->choice]))
                p->listing = 0;
            return;
        case RS_CMD_INDEX: case RS_CMD_ESCAPE: p->listing = 0; return;
        default: break;
        }
    }
    const rs_lesson_ask *q = rs_lesson_question(p->lesson);
    switch (a) {
    case RS_CMD_CHOOSE: rs_answer_pick(&p->answer, q, index); break;
    case RS_CMD_ENTER: rs_answer_submit(&p->answer, q); break;
    case RS_CMD_STUDENT:
        p->answer.on = !p->answer.on;
        show(p, p->step);
        break;
    case RS_CMD_NEXT: show(p, p->step + 1); break;
    case RS_CMD_BACK: show(p, p->step - 1); break;
    case RS_CMD_FIRST: show(p, 0); break;
    case RS_CMD_LAST: show(p, last); break;
    case RS_CMD_INDEX:
        load_index(p);
        p->listing = 1;
        p->choice = 0;
        for (int i = 0; i < p->nlessons; i++)
            if (strcmp(p->paths[i], rs_lesson_path(p->lesson)) == 0)
                p->choice = i;
        break;
    case RS_CMD_LANGUAGE: {
        p->lang = (p->lang + 1) % rs_lang_count();
        rs_lang_set(p->lang);
        rs_lesson_set_lang(p->lesson, p->lang);
        show(p, p->step);
        break;
    }
    case RS_CMD_THEME:
        p->theme = (rs_theme_id)((p->theme + 1) % RS_THEME_COUNT);
        p->view.theme = p->theme;
        break;
    case RS_CMD_FULLSCREEN: rs_window_fullscreen(&p->win, !p->win.fullscreen); break;
    case RS_CMD_FONT_LARGER: case RS_CMD_FONT_SMALLER: case RS_CMD_FONT_RESET:
        p->view.font_scale = p->font_scale;
        rs_view_font_step(&p->view, a == RS_CMD_FONT_LARGER ? 1 : a == RS_CMD_FONT_SMALLER ? -1 : 0);
        p->font_scale = p->view.font_scale;
        break;
    case RS_CMD_ESCAPE:
        if (p->win.fullscreen)
            rs_window_fullscreen(&p->win, 0);
        else
            p->quit = 1;
        break;
    case RS_CMD_QUIT: p->quit = 1; break;
    default: break;
    }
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
    /* the keys say what they reach: 1 to 9, and 0 for a tenth lesson */
    char keys[40];
    if (p->nlessons >= 10)
        snprintf(keys, sizeof keys, "1–9, 0");
    else
        snprintf(keys, sizeof keys, "1–%d", p->nlessons > 1 ? p->nlessons : 1);
    char head[300];
    snprintf(head, sizeof head, _("Lessons (Up, Down, Enter or %s; I closes)"), keys);
    snprintf(m, sizeof m, "<b>%s</b>", head);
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

/* One frame of the window, w × h logical units. */
static void frame(cairo_t *cr, double w, double h, presenter *p)
{
    rs_draw_window(cr, w, h, &p->view);
    rs_answer_draw(cr, w, h, &p->view, &p->answer, rs_lesson_question(p->lesson));
    if (p->listing)
        draw_index(cr, w, h, p);
}

/* The layout report of the frame (docs/layout-report.md), drawn again onto
 * an image like the window's. */
static void draw_frame(cairo_t *cr, double w, double h, void *p) { frame(cr, w, h, p); }

static rs_status report(presenter *p, const char *path, double w, double h, rs_error *e)
{
    return rs_layout_report_drawn(path, w, h, p->view.device_scale, draw_frame, p, e);
}

static rs_status draw(presenter *p, const char *shot, const char *layout, rs_error *e)
{
    cairo_t *cr = rs_window_begin(&p->win);
    if (!cr)
        return rs_error_set(e, RS_ERR_NOMEM, NULL, 0, 0, "out of memory for the window");
    int lw, lh;
    rs_window_size(&p->win, &lw, &lh, &p->view.device_scale);
    frame(cr, lw, lh, p);
    rs_status st = rs_window_end(&p->win, cr, shot, e);
    if (st == RS_OK && layout)
        st = report(p, layout, lw, lh, e);
    return st;
}

typedef struct opts {
    const char *lesson, *index, *actions, *shot, *layout;
    int width, height, theme, student;
} opts;

static int parse(opts *o, int argc, char **argv)
{
    memset(o, 0, sizeof *o); /* index NULL: find_index's */
    o->width = 1280;
    o->height = 720;
    o->theme = RS_THEME_DARK;
    for (int i = 0; i < argc; i++) {
        const char *a = argv[i];
        const char **slot = strcmp(a, "--index") == 0     ? &o->index
                          : strcmp(a, "--actions") == 0   ? &o->actions
                          : strcmp(a, "--screenshot") == 0 ? &o->shot
                          : strcmp(a, "--layout-json") == 0 ? &o->layout
                          : NULL;
        if (strcmp(a, "--student") == 0) {
            o->student = 1;
            continue;
        }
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

/* A student's typing and clicking at a question (student mode): the number
 * field takes the characters typed and Backspace, a click picks a choice.
 * Returns 1 if ev was one of these. */
static int typing(presenter *p, const SDL_Event *ev)
{
    const rs_lesson_ask *q = rs_lesson_question(p->lesson);
    if (!p->answer.on || !q->open || p->listing)
        return 0;
    if (ev->type == SDL_MOUSEBUTTONDOWN && ev->button.button == SDL_BUTTON_LEFT) {
        const int i = rs_answer_hit(&p->answer, ev->button.x, ev->button.y);
        rs_answer_pick(&p->answer, q, i);
        return i >= 0;
    }
    if (!q->typed)
        return 0;
    if (ev->type == SDL_TEXTINPUT) {
        rs_answer_type(&p->answer, ev->text.text);
        return 1;
    }
    if (ev->type == SDL_KEYDOWN && ev->key.keysym.sym == SDLK_BACKSPACE && p->answer.typed[0]) {
        rs_answer_erase(&p->answer);
        return 1;
    }
    /* the digits' own keys are the choices' (1–9): the field takes them as text */
    return ev->type == SDL_KEYDOWN && ev->key.keysym.sym >= SDLK_0 && ev->key.keysym.sym <= SDLK_9 &&
           !(ev->key.keysym.mod & KMOD_CTRL);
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
        rs_input in;
        if (n > 7 && strncmp(w, "answer:", 7) == 0) { /* a number typed, then Enter */
            char typed[40];
            snprintf(typed, sizeof typed, "%.*s", (int)(n - 7), w + 7);
            rs_answer_reset(&p->answer);
            rs_answer_type(&p->answer, typed);
            rs_answer_submit(&p->answer, rs_lesson_question(p->lesson));
        } else if (n) {
            if (!rs_commands_presenter_word(w, n, &in)) {
                rs_app_say(_("raystep: --actions: '%.*s' is not a key or action of the lesson window\n"),
                        (int)n, w);
                return 0;
            }
            apply(p, in.id, in.index);
        }
        w += len;
        w += *w == ',';
    }
    return 1;
}

/* The list of lessons when --index does not name one: the index beside
 * the lesson played (a course's own folder, the installed lessons), else
 * lessons/index in the working directory (a clone), else the installed one. */
static void find_index(const char *lesson, char *buf, size_t n)
{
    if (lesson) {
        const char *slash = strrchr(lesson, '/');
        const int dir = slash ? (int)(slash - lesson + 1) : 0;
        if (snprintf(buf, n, "%.*sindex", dir, lesson) < (int)n && access(buf, R_OK) == 0)
            return;
    }
    if (access(DEFAULT_INDEX, R_OK) == 0)
        snprintf(buf, n, "%s", DEFAULT_INDEX);
    else
        rs_share_path(DEFAULT_INDEX, buf, n);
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
    if (o.index)
        snprintf(p->index, sizeof p->index, "%s", o.index);
    else
        find_index(o.lesson, p->index, sizeof p->index);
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
    p->answer.on = o.student;
    if (o.layout && !o.shot) {
        rs_app_say("%s", _("raystep: --layout-json describes a screenshot: give --screenshot FILE.png too\n"));
        free(p);
        return 2;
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
        if (draw(p, o.shot, o.layout, &e) != RS_OK) {
            char m[1200];
            rs_error_format_tr(&e, rs_tr, m, sizeof m);
            rs_app_say("raystep: %s\n", m);
            status = 1;
        }
    } else {
        int dirty = 1;
        while (!p->quit) {
            if (dirty && draw(p, NULL, NULL, &e) != RS_OK)
                break;
            dirty = 0;
            SDL_Event ev;
            if (!SDL_WaitEvent(&ev))
                break;
            do {
                rs_input in;
                if (ev.type == SDL_QUIT)
                    p->quit = 1;
                else if (typing(p, &ev))
                    dirty = 1;
                else if (ev.type == SDL_WINDOWEVENT)
                    dirty = 1;
                else if (rs_commands_key(&ev, RS_HOST_PRESENTER, &in)) {
                    apply(p, in.id, in.index);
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
