/*
 * main.c — front: the raystep program, which dispatches to its commands.
 *
 * Layer: front (programs). Depends on commands.h, core/options.h, app/app.h.
 *
 *     raystep [SCENE] [reading options]        the debugger window
 *     raystep debug [SCENE] [reading options]  the same, by name
 *     raystep render SCENE -o OUT.png [...]    the picture as a PNG
 *     raystep trace SCENE --pixel X,Y [...]    one pixel's derivation
 *     raystep help | --help | -h | --version
 *
 * Only this layer prints and chooses exit statuses; everything below it
 * returns errors as values.
 */
#include <stdarg.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "app/app.h"
#include "commands.h"
#include "core/options.h"
#include "core/scene.h"

#define DEFAULT_SCENE "scenes/lecture.scene"

void rs_report(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    fputs("raystep: ", stderr);
    vfprintf(stderr, fmt, ap);
    fputc('\n', stderr);
    va_end(ap);
}

void rs_report_scene_error(rs_error *e, const char *scene)
{
    char line[1024];
    if (!e->file[0])
        snprintf(e->file, sizeof e->file, "%s", scene);
    rs_error_format(e, line, sizeof line);
    fprintf(stderr, "%s\n", line);
}

void rs_report_scene_warnings(const rs_scene *s)
{
    char line[512];
    for (int i = 0; i < s->nwarnings && i < RS_SCENE_WARNINGS; i++) {
        rs_scene_warning_format(s, i, line, sizeof line);
        fprintf(stderr, "%s\n", line);
    }
    if (s->nwarnings > RS_SCENE_WARNINGS)
        fprintf(stderr, "%s: %d more warnings\n", s->file, s->nwarnings - RS_SCENE_WARNINGS);
}

static void usage(FILE *f)
{
    fprintf(f,
            "usage: raystep [SCENE] [reading options]\n"
            "       raystep debug [SCENE] [reading options]\n"
            "       raystep render SCENE -o OUT.png [--stats] [reading options]\n"
            "       raystep trace SCENE --pixel X,Y [--json] [reading options]\n"
            "       raystep help | --help | -h | --version\n"
            "\n"
            "The ray-casting lecture, one ray at a time.\n"
            "\n"
            "commands:\n"
            "  debug      open the step-by-step debugger window (the default);\n"
            "             SCENE defaults to " DEFAULT_SCENE "\n"
            "  render     render the whole frame and write it as a PNG file\n"
            "  trace      print the derivation of one pixel: the camera (VV, DXTV, DYTV,\n"
            "             RX, RY, DXTF, DYTF, VV1, VV0), the ray V, every object's\n"
            "             equation and roots, the nearest hit and the colour\n"
            "  help       print this text\n"
            "\n"
            "render options:\n"
            "  -o, --output OUT.png  the file to write (replaced only once complete)\n"
            "  --stats               print the rays cast by kind and the render time as JSON\n"
            "\n"
            "trace options:\n"
            "  --pixel X,Y           the pixel, x in 0..Tx-1 from the left, y in 0..Ty-1\n"
            "                        from the top\n"
            "  --json                one JSON object instead of the readable layout\n"
            "\n"
            "reading options (all commands; a later option wins):\n"
            "%s"
            "\n"
            "exit status: 0 success, 1 a file could not be written, 2 bad command line,\n"
            "scene or camera data.  See raystep(1).\n",
            rs_options_help);
}

/* 1 if the word could name a scene file, so `raystep WORD` opens it rather
 * than calling a mistyped command a file. */
static int looks_like_scene(const char *word)
{
    size_t n = strlen(word);
    return strchr(word, '/') || (n > 6 && strcmp(word + n - 6, ".scene") == 0) ||
           access(word, F_OK) == 0;
}

int main(int argc, char **argv)
{
    if (argc < 2)
        return rs_app_main(0, argv + 1);
    const char *cmd = argv[1];
    if (strcmp(cmd, "--help") == 0 || strcmp(cmd, "-h") == 0 || strcmp(cmd, "help") == 0) {
        usage(stdout);
        return fflush(stdout) == 0 ? RS_EXIT_OK : RS_EXIT_IO;
    }
    if (strcmp(cmd, "--version") == 0) {
        printf("raystep %s\n", RS_VERSION);
        return fflush(stdout) == 0 ? RS_EXIT_OK : RS_EXIT_IO;
    }
    if (strcmp(cmd, "render") == 0)
        return rs_cmd_render(argc - 2, argv + 2);
    if (strcmp(cmd, "trace") == 0)
        return rs_cmd_trace(argc - 2, argv + 2);
    if (strcmp(cmd, "debug") == 0)
        return rs_app_main(argc - 2, argv + 2);
    if (cmd[0] == '-' || looks_like_scene(cmd))
        return rs_app_main(argc - 1, argv + 1);
    rs_report("'%s' is neither a command nor a scene file "
              "(commands: debug, render, trace, help; see raystep --help)",
              cmd);
    return RS_EXIT_INPUT;
}
