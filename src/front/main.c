/*
 * main.c — front: the raystep program, which dispatches to its commands.
 *
 *     raystep [SCENE] [reading options]        the debugger window
 *     raystep debug [SCENE] [reading options]  the same, by name
 *     raystep render SCENE -o OUT.png [...]    the picture as a PNG
 *     raystep trace SCENE --pixel X,Y [...]    one pixel's derivation
 *     raystep export SCENE -o FILE [...]       any step, any panel as PNG, SVG or PDF
 *     raystep lesson [--check] FILE...         a lesson in the window, or checked headless
 *     raystep compare SCENE [--left W] [--right W] [--json] [-o MAP.png]
 *                                              two readings compared pixel by pixel
 *     raystep open STATE [window options]      the window at the step a state names
 *     raystep help | --help | -h | --version
 *
 * --lang en|pt, anywhere on the line, chooses the language of every message
 * (the environment's LANGUAGE, LC_ALL, LC_MESSAGES or LANG otherwise). The
 * reading options (--precision, --stepping, --formula, --errata,
 * --as-written) may also come before the command word.
 *
 * Only this layer prints and chooses exit statuses; everything below it
 * returns errors as values.
 */
#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "app/app.h"
#include "app/commands.h"
#include "base/i18n.h"
#include "commands.h"
#include "core/options.h"
#include "lesson/lesson.h"

/* The help, one message a section, so that a change to one command's
 * options leaves the other sections' translations standing. */
/* TRANSLATORS: in every section keep the command and option names. */
static const char *const sections[] = {
    N_("usage: raystep [SCENE] [reading options]\n"
       "       raystep debug [SCENE] [reading options]\n"
       "       raystep render SCENE -o OUT.png [--stats] [reading options]\n"
       "       raystep trace SCENE --pixel X,Y [--json] [reading options]\n"
       "       raystep export SCENE|LESSON.lua -o FILE [export options] [reading options]\n"
       "       raystep bench SCENE [--frames N] [--threads N] [--json] [reading options]\n"
       "       raystep bench --accuracy SCENE [--json] [--chart FILE.png|FILE.svg]\n"
       "       raystep lesson [--student] [FILE] | raystep lesson --check [--tap] [--junit FILE] FILE|INDEX...\n"
       "       raystep check STUDENT.c [SCENE] | --values FILE [SCENE]\n"
       "       raystep check --grade FILE.c... [--scenes LIST] --json|--csv\n"
       "       raystep compare SCENE [--left \"OPTIONS\"] [--right \"OPTIONS\"] [--json] [-o MAP.png]\n"
       "       raystep open STATE [window options]\n"
       "       raystep help | --help | -h | --version\n"),
    N_("The ray-casting lecture, one ray at a time.\n"),
    N_("commands:\n"
       "  debug      open the step-by-step debugger window (the default);\n"
       "             SCENE defaults to scenes/lecture.scene\n"
       "  render     render the whole frame and write it as a PNG file\n"
       "  trace      print the derivation of one pixel: the camera (VV, DXTV, DYTV,\n"
       "             RX, RY, DXTF, DYTF, VV1, VV0), the ray V, every object's\n"
       "             equation and roots, the nearest hit and the colour\n"
       "  export     draw a step of the scan (the whole window or one panel) as a\n"
       "             PNG, SVG or PDF file, or a range of steps as numbered files\n"
       "             or the pages of one PDF; a lesson (LESSON.lua) as a slide deck,\n"
       "             a page per slide with its narration (docs/export.md)\n"
       "  bench      time the full-speed render loop: median and least frame time,\n"
       "             Mrays/s by ray kind, on every core and on one thread; with\n"
       "             --accuracy, what each precision, stepping and formula costs\n"
       "             in time and gains in accuracy against quad (docs/accuracy.md)\n"
       "  lesson     play a lesson in the window (PgDn/Space/Right next, PgUp/Left/\n"
       "             Backspace back, I the list of lessons/index), or --check it:\n"
       "             run it headless (or every lesson of an INDEX), report every\n"
       "             failed expectation and every prediction whose answer is on the\n"
       "             screen before its reveal, exit status 2 if one failed; --tap and\n"
       "             --junit FILE for a CI system; --student: a student answers each\n"
       "             prediction (docs/lessons.md)\n"
       "  check      compile a student's ray caster (raystep/student.h) and compare\n"
       "             every number with the lecture's: the first divergence, its step,\n"
       "             pixel and formula; exit 0 all agree, 1 a divergence or a\n"
       "             submission stopped, 2 does not compile (docs/students.md)\n"
       "  compare    two readings of one scene (slips, stepping, formula, precision)\n"
       "             pixel by pixel: the pixels whose colour, object or hit differs,\n"
       "             the first of them and the first quantity that differs there,\n"
       "             as JSON or a difference map; export draws them side by side\n"
       "             (docs/compare.md)\n"
       "  open       the window at the step a state names: a .raystep file, a state's\n"
       "             line (Ctrl+Shift+C copies one), or a PNG, SVG or PDF that raystep\n"
       "             exported, which carries its state (docs/share.md)\n"
       "  help       print this text\n"),
    N_("render options:\n"
       "  -o, --output OUT.png  the file to write (replaced only once complete)\n"
       "  --stats               print the rays cast by kind and the render time as JSON,\n"
       "                        then the ray–object tests beside the lecture's count\n"
       "  --cost-map MAP.png    also draw each pixel's ray–object tests as a heat map\n"
       "  --threads N           threads sharing the rows (default: every core)\n"
       "  --force               replace OUT.png even if read-only (its mode is kept)\n"),
    N_("bench options:\n"
       "  --frames N            timed frames (default 50); one more warms up first\n"
       "  --threads N           only this many threads (default: every core, then one)\n"
       "  --screen TxxTy        this screen instead of the scene's (e.g. 1920x1080)\n"
       "  --json                one JSON object: median_ms, min_ms, threads, frames,\n"
       "                        mrays_per_s, mrays_per_s_by_kind, ...\n"),
    N_("bench --accuracy options:\n"
       "  --accuracy            every combination of --precision, --stepping and\n"
       "                        --formula: median CPU time per frame, Mrays/s, and the\n"
       "                        error against quad (direct, stable); each of the three\n"
       "                        takes a comma list to choose a subset\n"
       "  --json                the table as {\"rows\": [...]}\n"
       "  --chart FILE          error against time, PNG or SVG by FILE's extension\n"
       "  --reps N              frames timed per combination (default 5)\n"
       "  --force               replace the chart even if it is read-only\n"),
    N_("trace options:\n"
       "  --pixel X,Y           the pixel, x in 0..Tx-1 from the left, y in 0..Ty-1\n"
       "                        from the top\n"
       "  --camera NAME         the camera built up to NAME instead: VV, DXTV, DYTV,\n"
       "                        RX, DXTF, DYTF, VV1 or VV0\n"
       "  --json                one JSON object instead of the readable layout\n"),
    N_("export options:\n"
       "  -o, --output FILE     the file; a range writes FILE's stem-0001.ext, ...\n"
       "                        (named 64 at a time, each batch all or none), or the\n"
       "                        pages of one PDF; never the scene or lesson itself\n"
       "  --force               replace read-only files too (their mode is kept)\n"
       "  --format FORMAT       png, svg, pdf or gif (default: from FILE's extension); a\n"
       "                        GIF is one animation, a frame a step\n"
       "  --fps N               a GIF's frames a second, 0.5 to 50 (default 2)\n"
       "  --pixel X,Y           after pixel (X, Y) is written (default: the whole frame)\n"
       "  --substep N           with --pixel: after its first N sub-steps (1: V built,\n"
       "                        2: object 0 tested, ...)\n"
       "  --camera NAME         the camera's construction, just after NAME is built:\n"
       "                        VV, DXTV, DYTV, RX, DXTF, DYTF, VV1 or VV0\n"
       "  --range FROM..TO      the steps from FROM to TO, each X,Y or X,Y:N\n"
       "  --every sub|pixel|row one frame per sub-step, pixel (default) or row\n"
       "  --panel PANEL         image, schematic, code, equations or all (default)\n"
       "  --object K            with --panel equations: object K's lines alone (default:\n"
       "                        every line of every object, in columns)\n"
       "  --size WxH            page size (default 1280x720 for all, 800x600 a panel);\n"
       "                        pixels for PNG and SVG, points for PDF\n"
       "  --scale K             PNG and GIF only: K device pixels per unit (default 1)\n"
       "  --theme light|dark    default light, for slides and paper\n"
       "  --view behind|side|top, --orbit YAW,PITCH[,ZOOM]\n"
       "                        the schematic's view: a preset, or orbit angles in degrees\n"
       "  --font-scale K        text size, 0.5 to 3 (default 1)\n"),
    N_("export --figure options (one panel as a figure for a slide, in points):\n"
       "  --figure              no card, frame or title, cropped to what it draws; its\n"
       "                        smallest text 10 pt; a PNG at 300 dpi unless --scale\n"
       "  --width LENGTH        the width it is shown at: 9cm (default), 3.5in, 400pt\n"
       "  --background white|transparent\n"
       "                        white (default) or none\n"
       "  --hide LIST, --show LIST\n"
       "                        leave out, or draw, captions, numbers, grid, ground, names\n"
       "  --line-width F        the schematic's line widths times F, 0.25 to 8\n"),
    N_("check options:\n"
       "  --values FILE         a text file of the student's numbers instead of C\n"
       "  --grade FILE.c...     every submission, one row each, with --json or --csv\n"
       "  --scenes LIST         --grade: a comma list of scenes (default the lecture's)\n"
       "  --time S              CPU seconds a submission may take (default 10)\n"
       "  --memory MIB          memory it may add (default 512)\n"
       "  --debug               the window at the first divergence, the student's numbers\n"
       "                        beside the lecture's (and the window's --screenshot, --actions,\n"
       "                        --size, --theme, --export-dir, --export-format)\n"),
    N_("compare options (and export's --left, --right):\n"
       "  --left \"OPTIONS\"      the left side's reading options, the words split as a\n"
       "  --right \"OPTIONS\"     shell splits them (--right \"--precision float\"); the\n"
       "                        line's own reading options are both sides', but\n"
       "                        --as-written, the left's alone; with neither --left nor\n"
       "                        --right: the lecture as written against the fixed program\n"
       "  --json                one JSON object: \"differ\" {colour, object, hit}, \"first\"\n"
       "                        [x, y] or null, \"pixels\": the first quantity that differs\n"
       "                        at each of the first K differing pixels\n"
       "  --first K             that K (default 10)\n"
       "  --only LIST           \"first\" and \"pixels\" for these kinds alone: colour,\n"
       "                        object, hit, point, any (default any)\n"
       "  -o, --output MAP.png  the difference map: the pixels that differ marked by kind\n"
       "  --threads N           threads of each side's render (default: every core)\n"
       "  --force               replace MAP.png even if read-only\n"
       "  (neither --json nor -o: the two readings side by side in the window)\n"),
    N_("exit status: 0 success, 1 a file could not be written, 2 bad command line,\n"
       "scene or camera data.  See raystep(1).\n"),
};
enum { SEC_USAGE, SEC_TAGLINE, SEC_COMMANDS, SEC_RENDER, SEC_BENCH, SEC_ACCURACY, SEC_TRACE,
       SEC_EXPORT, SEC_FIGURE, SEC_CHECK, SEC_COMPARE, SEC_EXIT, SEC_COUNT };

/* The options every command reads, printed before the exit status. */
static void reading_help(FILE *f)
{
    fprintf(f, "\n%s%s%s", _("reading options (all commands; a later option wins):\n"), _(rs_options_help),
            _("  --lang en|pt          the language of every message (else LANGUAGE, LC_ALL,\n"
              "                        LC_MESSAGES or LANG)\n"));
}

static void usage(FILE *f)
{
    for (int i = 0; i < SEC_COUNT; i++) {
        if (i == SEC_EXIT)
            reading_help(f);
        fprintf(f, "%s%s", i ? "\n" : "", _(sections[i]));
    }
}

/* 1 if line (up to its newline) names `raystep CMD` or begins "  CMD ". */
static int line_names(const char *line, size_t len, const char *cmd, int listed)
{
    const size_t n = strlen(cmd);
    if (listed)
        return len > n + 2 && strncmp(line, "  ", 2) == 0 && strncmp(line + 2, cmd, n) == 0 &&
               line[n + 2] == ' ';
    for (const char *p = line; p + 8 + n <= line + len; p++)
        if (strncmp(p, "raystep ", 8) == 0 && strncmp(p + 8, cmd, n) == 0 &&
            (p + 8 + n == line + len || p[8 + n] == ' '))
            return 1;
    return 0;
}

/* Prints the lines of text that concern cmd: the usage lines naming it
 * (listed 0), or its entry in the list of commands with the lines that
 * continue it (listed 1). Works on the translation, whose command names
 * are kept. */
static void lines_of(FILE *f, const char *text, const char *cmd, int listed)
{
    int in = 0;
    for (const char *p = text; *p;) {
        const size_t len = strcspn(p, "\n");
        if (listed && in)
            in = len > 3 && strncmp(p, "   ", 3) == 0; /* an entry's continuation is indented deeper */
        if (!in)
            in = line_names(p, len, cmd, listed);
        const size_t lead = listed ? 0 : strspn(p, " "); /* a usage line, unindented on its own */
        if (in)
            fprintf(f, "%.*s\n", (int)(len - lead), p + lead);
        if (!listed)
            in = 0;
        p += len + (p[len] == '\n');
    }
}

/* `raystep CMD --help`: the usage lines of that command, what it does,
 * its options, the reading options and the exit status. Returns 0 if cmd
 * is no command. */
static int command_usage(FILE *f, const char *cmd)
{
    static const struct {
        const char *name;
        int options[3]; /* its options' sections, 0 for none */
    } cmds[] = {{"debug", {0, 0, 0}},           {"render", {SEC_RENDER, 0, 0}}, {"trace", {SEC_TRACE, 0, 0}},
                {"export", {SEC_EXPORT, SEC_FIGURE, SEC_COMPARE}}, {"bench", {SEC_BENCH, SEC_ACCURACY, 0}},
                {"lesson", {0, 0, 0}},          {"check", {SEC_CHECK, 0, 0}},
                {"compare", {SEC_COMPARE, 0, 0}}, {"open", {0, 0, 0}}};
    for (size_t i = 0; i < sizeof cmds / sizeof cmds[0]; i++) {
        if (strcmp(cmd, cmds[i].name) != 0)
            continue;
        lines_of(f, _(sections[SEC_USAGE]), cmd, 0);
        fputc('\n', f);
        lines_of(f, _(sections[SEC_COMMANDS]), cmd, 1);
        for (int k = 0; k < 3; k++)
            if (cmds[i].options[k])
                fprintf(f, "\n%s", _(sections[cmds[i].options[k]]));
        reading_help(f);
        fprintf(f, "\n%s", _(sections[SEC_EXIT]));
        return 1;
    }
    return 0;
}

/* 1 if a command's words ask for its help. */
static int asks_help(int argc, char **argv)
{
    for (int i = 0; i < argc; i++)
        if (strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0)
            return 1;
    return 0;
}

/* 1 if the word could name a scene file, so `raystep WORD` opens it rather
 * than calling a mistyped command a file. */
static int looks_like_scene(const char *word)
{
    size_t n = strlen(word);
    return strchr(word, '/') || (n > 6 && strcmp(word + n - 6, ".scene") == 0) ||
           access(word, F_OK) == 0;
}

/* Takes --lang LL (or --lang=LL) out of argv wherever it is, for every
 * command, and makes it the current language. Returns 0 on a bad value. */
static int take_lang(int *argc, char **argv)
{
    for (int i = 1; i < *argc; i++) {
        const char *v = NULL;
        int used = 1;
        if (strcmp(argv[i], "--lang") == 0) {
            if (i + 1 >= *argc) {
                rs_report("--lang needs a value (en or pt)");
                return 0;
            }
            v = argv[i + 1];
            used = 2;
        } else if (strncmp(argv[i], "--lang=", 7) == 0) {
            v = argv[i] + 7;
        } else {
            continue;
        }
        int l = rs_lang_parse(v);
        if (l < 0) {
            rs_report("--lang: unknown language '%s' (en or pt)", v);
            return 0;
        }
        rs_lang_set(l);
        const char *where = rs_lang_missing(l);
        if (where)
            rs_report("--lang %s: no catalogue %s/%s/LC_MESSAGES/raystep.mo; the messages stay in English",
                      v, where, rs_lang_code(l));
        memmove(argv + i, argv + i + used, (size_t)(*argc - i - used + 1) * sizeof *argv);
        *argc -= used;
        i--;
    }
    return 1;
}

/* The number of words the reading option at argv[i] takes (`--precision P`
 * 2, `--precision=P` or `--as-written` 1; 1 too for a valued option with
 * its value missing, which the command then reports), or 0 if argv[i] is
 * not one. Its value is not checked here: every command's parser does that
 * (bench --accuracy reads lists), in its own words. */
static int reading_words(int argc, char **argv, int i)
{
    static const char *const valued[] = {"--precision", "--stepping", "--formula", "--errata"};
    if (strcmp(argv[i], "--as-written") == 0)
        return 1;
    for (size_t k = 0; k < sizeof valued / sizeof valued[0]; k++) {
        const size_t n = strlen(valued[k]);
        if (strncmp(argv[i], valued[k], n) == 0 && argv[i][n] == '=')
            return 1;
        if (strcmp(argv[i], valued[k]) == 0)
            return i + 1 < argc ? 2 : 1;
    }
    return 0;
}

/* Reading options before the command word (`raystep --precision float
 * lesson FILE`): the command word is moved in front of them, so that the
 * command reads them as its first arguments and a later option still wins.
 * Without a command word after them (the window) nothing moves. */
static void command_first(int argc, char **argv)
{
    int k = 1, w;
    while (k < argc && (w = reading_words(argc, argv, k)) > 0)
        k += w;
    if (k == 1 || k >= argc)
        return;
    char *cmd = argv[k];
    memmove(argv + 2, argv + 1, (size_t)(k - 1) * sizeof *argv);
    argv[1] = cmd;
}

/* The exit status once standard output is flushed: a full disk or a closed
 * pipe is said, not silently ignored. */
static int flushed(void)
{
    if (fflush(stdout) == 0 && !ferror(stdout))
        return RS_EXIT_OK;
    rs_report("cannot write to standard output: %s", strerror(errno));
    return RS_EXIT_IO;
}

int rs_front_main(int argc, char **argv)
{
    /* The lessons' core: the default's for an exported deck, which takes no
     * reading options; `raystep lesson` gives its --precision's (cmd_lesson.c). */
    rs_lesson_use_door(rs_door_of(rs_precision_default));
    rs_lesson_use_builds(rs_prec_builds);
    rs_lesson_use_words(rs_commands_lesson_word);
    rs_i18n_init();
    if (!take_lang(&argc, argv))
        return RS_EXIT_INPUT;
    if (argc < 2)
        return rs_app_main(0, argv + 1);
    command_first(argc, argv);
    const char *cmd = argv[1];
    if (strcmp(cmd, "--help") == 0 || strcmp(cmd, "-h") == 0 || strcmp(cmd, "help") == 0) {
        usage(stdout);
        return flushed();
    }
    if (strcmp(cmd, "--version") == 0) {
        printf("raystep %s\n", RS_VERSION);
        return flushed();
    }
    if (asks_help(argc - 2, argv + 2) && command_usage(stdout, cmd))
        return flushed();
    if (strcmp(cmd, "render") == 0)
        return rs_cmd_render(argc - 2, argv + 2);
    if (strcmp(cmd, "bench") == 0)
        return rs_cmd_bench(argc - 2, argv + 2);
    if (strcmp(cmd, "trace") == 0)
        return rs_cmd_trace(argc - 2, argv + 2);
    if (strcmp(cmd, "lesson") == 0)
        return rs_cmd_lesson(argc - 2, argv + 2);
    if (strcmp(cmd, "export") == 0)
        return rs_cmd_export(argc - 2, argv + 2);
    if (strcmp(cmd, "check") == 0)
        return rs_cmd_check(argc - 2, argv + 2);
    if (strcmp(cmd, "compare") == 0)
        return rs_cmd_compare(argc - 2, argv + 2);
    if (strcmp(cmd, "debug") == 0)
        return rs_app_main(argc - 2, argv + 2);
    if (strcmp(cmd, "open") == 0)
        return rs_cmd_open(argc - 2, argv + 2);
    if (cmd[0] == '-' || looks_like_scene(cmd))
        return rs_app_main(argc - 1, argv + 1);
    rs_report("'%s' is neither a command nor a scene file "
              "(commands: debug, render, trace, export, bench, lesson, check, compare, open, help; see raystep --help)",
              cmd);
    return RS_EXIT_INPUT;
}
