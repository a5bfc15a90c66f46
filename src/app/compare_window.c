/*
 * compare_window.c — app: the comparison window's entry (compare_window.h):
 * the window of app_compare.c opened on the scene with the two sides'
 * settings, run until it is closed (or its screenshot written).
 */
#include "app/compare_window.h"

#include <stdlib.h>
#include <string.h>

#include "app/app_internal.h"
#include "base/i18n.h"

int rs_compare_window(const char *scene, const rs_options *left, const rs_options *right,
                      int argc, char **argv)
{
    /* the window reads its options as the one-column window does, the scene first */
    char **words = malloc(((size_t)argc + 1) * sizeof *words);
    if (!words) {
        rs_app_say("%s", _("raystep: out of memory\n"));
        return 1;
    }
    words[0] = (char *)scene;
    for (int i = 0; i < argc; i++)
        words[i + 1] = argv[i];
    const rs_options sides[2] = {*left, *right};
    rs_app *a;
    int status = rs_app_open_compare(&a, argc + 1, words, sides);
    if (!status) {
        status = rs_app_run(a);
        rs_app_close(a);
    }
    free(words);
    return status;
}

int rs_compare_window_takes_value(const char *arg)
{
    static const char *const valued[] = {"--screenshot", "--layout-json", "--actions", "--size",
                                         "--bench", "--theme", "--lang", "--export-dir",
                                         "--export-format"}; /* as app_opts.c reads them */
    for (size_t i = 0; i < sizeof valued / sizeof valued[0]; i++)
        if (strcmp(arg, valued[i]) == 0)
            return 1;
    return 0;
}
