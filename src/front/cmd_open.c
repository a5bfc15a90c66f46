/*
 * cmd_open.c — front: `raystep open STATE [window options]`, the window
 * at the step a state names (docs/share.md): a state's line, a .raystep
 * file, or a PNG, SVG or PDF figure raystep exported, which carries one.
 *
 * The state is read whole and checked before anything else is opened:
 * then only the one scene file it names is read, under the rule of
 * base/state.h (relative to the state's folder and never out of it, or
 * absolute; a name ending in .scene; a regular file). A scene whose text
 * has changed since the state was made still opens, with a warning that
 * gives both hashes; a scene that is not there opens from the text the
 * state carries, if it carries it.
 */
#define _DEFAULT_SOURCE /* mkstemps, beyond the POSIX base the build asks for */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "app/app.h"
#include "base/i18n.h"
#include "base/state.h"
#include "base/state_embed.h"
#include "commands.h"
#include "draw/state_view.h"

#define FIGURE_MAX (512u << 20) /* the largest figure read for its state */

/* The state's text from word: a file's (the state in it, for a figure),
 * or the word itself when it is a state's line. NULL after saying why. */
static char *state_text(const char *word, size_t *n, int *is_file)
{
    rs_error e;
    *is_file = strncmp(word, "raystep=", 8) != 0;
    if (!*is_file) {
        *n = strlen(word);
        char *t = malloc(*n + 1);
        if (t)
            memcpy(t, word, *n + 1);
        return t;
    }
    if (access(word, F_OK) != 0) {
        rs_report("open: '%s' is neither a state file nor a state's line (raystep=1;...)", word);
        return NULL;
    }
    char *data = rs_state_read_file(word, FIGURE_MAX, n, &e);
    if (!data) {
        rs_report_error(&e);
        return NULL;
    }
    const int figure = (*n >= 8 && memcmp(data, "\x89PNG", 4) == 0) || (*n >= 5 && memcmp(data, "%PDF-", 5) == 0) ||
                       strstr(data, "<svg") != NULL;
    if (!figure)
        return data;
    char *line = malloc(RS_STATE_MAX + 1);
    const long got = line ? rs_state_find((const unsigned char *)data, *n, line, RS_STATE_MAX + 1) : -1;
    free(data);
    if (got <= 0) {
        rs_report(got == 0 ? "open: %s carries no state (a figure raystep exported carries one)"
                           : "open: %s: its state is longer than a state may be",
                  word);
        free(line);
        return NULL;
    }
    *n = (size_t)got;
    return line;
}

/* 1 if the words hold option name (as "--name" or "--name=..."). */
static int given(int argc, char **argv, const char *name)
{
    const size_t k = strlen(name);
    for (int i = 0; i < argc; i++)
        if (strncmp(argv[i], name, k) == 0 && (argv[i][k] == '\0' || argv[i][k] == '='))
            return 1;
    return 0;
}

/* The scene's text written to a new file of the temporary folder, for a
 * state whose scene file is not there: its path in out, or 0 after saying why. */
static int scene_from_text(const rs_state *s, char *out, size_t n)
{
    const char *tmp = getenv("TMPDIR");
    snprintf(out, n, "%s/raystep-state-XXXXXX.scene", tmp && *tmp ? tmp : "/tmp");
    const int fd = mkstemps(out, 6);
    if (fd < 0 || write(fd, s->text, s->text_len) != (ssize_t)s->text_len || close(fd) != 0) {
        rs_report("open: cannot write the state's scene to %s", out);
        if (fd >= 0)
            unlink(out);
        return 0;
    }
    return 1;
}

int rs_cmd_open(int argc, char **argv)
{
    if (argc < 1 || argv[0][0] == '-') {
        rs_report("open: name a state: a .raystep file, a state's line, or a figure raystep exported");
        return RS_EXIT_INPUT;
    }
    static rs_state s;
    size_t n;
    int is_file;
    char *text = state_text(argv[0], &n, &is_file);
    if (!text)
        return RS_EXIT_INPUT;
    rs_error e;
    const rs_status st = rs_state_parse(&s, text, n, is_file ? argv[0] : NULL, &e);
    free(text);
    if (st != RS_OK) {
        rs_report_error(&e);
        return RS_EXIT_INPUT;
    }
    char dir[4096], scene[4096 + RS_STATE_PATH_MAX], tmp[4096] = "";
    if (is_file)
        rs_state_dir_of(argv[0], dir, sizeof dir);
    else
        dir[0] = '\0';
    if (rs_state_scene_path(&s, is_file ? argv[0] : NULL, dir, scene, sizeof scene, &e) != RS_OK) {
        rs_report_error(&e);
        return RS_EXIT_INPUT;
    }
    size_t len;
    char *now = rs_state_read_file(scene, 1u << 30, &len, &e);
    if (!now && !s.has_text) {
        rs_report_error(&e);
        return RS_EXIT_INPUT;
    }
    if (!now) {
        rs_report("warning: %s cannot be read; the scene's text the state carries is opened instead", scene);
        if (!scene_from_text(&s, tmp, sizeof tmp))
            return RS_EXIT_IO;
        snprintf(scene, sizeof scene, "%s", tmp);
    }
    const uint64_t h = now ? rs_state_hash(now, len) : rs_state_hash(s.text, s.text_len);
    free(now);
    if (h != s.hash)
        rs_report("warning: %s has changed since the state was made (its text hashes to %016llx, "
                  "the state's to %016llx); it opens as it is now",
                  scene, (unsigned long long)h, (unsigned long long)s.hash);
    /* the window's own command line, the state's reading first, the user's words after */
    char errata[128], size[32];
    rs_errata_format(s.errata, errata, sizeof errata);
    snprintf(size, sizeof size, "%dx%d", s.width, s.height);
    const char *pre[16];
    int k = 0;
    pre[k++] = scene;
    pre[k++] = "--precision", pre[k++] = rs_precision_name(s.precision);
    pre[k++] = "--errata", pre[k++] = errata;
    pre[k++] = "--stepping", pre[k++] = rs_stepping_name((rs_stepping)s.stepping);
    pre[k++] = "--formula", pre[k++] = rs_formula_name((rs_formula)s.formula);
    if (!given(argc - 1, argv + 1, "--size"))
        pre[k++] = "--size", pre[k++] = size;
    char **words = malloc(sizeof *words * (size_t)(k + argc));
    if (!words)
        return RS_EXIT_IO;
    for (int i = 0; i < k; i++)
        words[i] = (char *)pre[i];
    for (int i = 1; i < argc; i++)
        words[k + i - 1] = argv[i];
    words[k + argc - 1] = NULL;
    rs_app_set_state(&s);
    const int status = rs_app_main(k + argc - 1, words);
    rs_app_set_state(NULL);
    free(words);
    if (tmp[0])
        unlink(tmp);
    return status;
}
