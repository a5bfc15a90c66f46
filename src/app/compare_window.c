/*
 * compare_window.c — app: the comparison window's entry (compare_window.h),
 * in a build that has no comparison window yet: it says so, and points to
 * the headless forms.
 */
#include "app/compare_window.h"

#include <stdio.h>

#include "base/i18n.h"

int rs_compare_window(const char *scene, const rs_options *left, const rs_options *right,
                      int argc, char **argv)
{
    (void)scene, (void)left, (void)right, (void)argc, (void)argv;
    fprintf(stderr, "raystep: %s\n",
            _("compare: the comparison window is not available in this build; "
              "use --json or -o FILE.png"));
    return 1;
}
