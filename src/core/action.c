/*
 * action.c — core, precision-neutral: the names of the debugger's actions
 * and their parser, as --actions, lessons and the command table write them.
 */
#include "action.h"

#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "step.h"

/* ---- action names --------------------------------------------------------- */

/* Name and argument count (minimum, maximum) of every action, by kind. */
static const struct {
    const char *name;
    int min, max;
} names[RS_ACT_COUNT] = {
    [RS_ACT_NONE] = {"none", 0, 0},
    [RS_ACT_STEP_INTO] = {"step-into", 0, 0},
    [RS_ACT_STEP_OVER] = {"step-over", 0, 0},
    [RS_ACT_STEP_OUT] = {"step-out", 0, 0},
    [RS_ACT_NEXT_ROW] = {"next-row", 0, 0},
    [RS_ACT_RUN_TO_END] = {"run-to-end", 0, 0},
    [RS_ACT_BACK_SUB] = {"back-sub", 0, 0},
    [RS_ACT_BACK_PIXEL] = {"back-pixel", 0, 0},
    [RS_ACT_BACK_ROW] = {"back-row", 0, 0},
    [RS_ACT_BACK_FRAME] = {"back-frame", 0, 0},
    [RS_ACT_CONTINUE] = {"continue", 0, 0},
    [RS_ACT_PAUSE] = {"pause", 0, 0},
    [RS_ACT_RUN_PAUSE] = {"run-pause", 0, 0},
    [RS_ACT_SPEED_UP] = {"speed-up", 0, 0},
    [RS_ACT_SPEED_DOWN] = {"speed-down", 0, 0},
    [RS_ACT_RUN_TO_PIXEL] = {"run-to-pixel", 2, 2},
    [RS_ACT_ANIMATE] = {"animate", 0, 0},
    [RS_ACT_TOGGLE_SLIP] = {"toggle-slip", 1, 1},
    [RS_ACT_TOGGLE_STEPPING] = {"toggle-stepping", 0, 0},
    [RS_ACT_TOGGLE_FORMULA] = {"toggle-formula", 0, 0},
    [RS_ACT_BREAK_PIXEL] = {"break-pixel", 0, 2},
    [RS_ACT_BREAK_HIT] = {"break-hit", 1, 1},
    [RS_ACT_BREAK_EDGE] = {"break-edge", 0, 0},
    [RS_ACT_BREAK_NEG_ROOT] = {"break-neg-root", 0, 0},
    [RS_ACT_BREAK_NAN] = {"break-nan", 0, 0},
    [RS_ACT_BREAK_CLEAR] = {"break-clear", 0, 0},
    [RS_ACT_CAMERA] = {"camera", 1, 1},
};

const char *rs_action_name(rs_action_kind k)
{
    return k >= 0 && k < RS_ACT_COUNT ? names[k].name : NULL;
}

/* Stores argument number i (from 0) of an action of kind a->kind. Slips are
 * numbered from 1 as on the keys, and may also be named. */
static int set_arg(rs_action *a, int i, const char *text)
{
    if (a->kind == RS_ACT_TOGGLE_SLIP)
        for (int s = 0; s < 4; s++)
            if (strcmp(text, rs_slip_names[s]) == 0) {
                a->index = s;
                return 1;
            }
    if (a->kind == RS_ACT_CAMERA && rs_cam_step_parse(text) >= 0) {
        a->index = rs_cam_step_parse(text);
        return 1;
    }
    char *end;
    const double v = strtod(text, &end);
    if (end == text || *end != '\0' || !isfinite(v))
        return 0;
    if (v != floor(v) || fabs(v) > INT_MAX - 1)
        return 0; /* a whole number that an int holds, or 2^32 + 3 would run to pixel 3 */
    switch (a->kind) {
    case RS_ACT_RUN_TO_PIXEL:
    case RS_ACT_BREAK_PIXEL: *(i == 0 ? &a->x : &a->y) = (int)v; break;
    case RS_ACT_TOGGLE_SLIP: a->index = (int)v - 1; break;
    default: a->index = (int)v; break; /* BREAK_HIT, CAMERA */
    }
    return 1;
}

rs_status rs_action_parse(const char *word, size_t len, rs_action *a, rs_error *e)
{
    char buf[128];
    if (len >= sizeof buf)
        return rs_error_set(e, RS_ERR_USAGE, NULL, 0, 0, "action '%.40s...' is too long", word);
    memcpy(buf, word, len);
    buf[len] = '\0';
    memset(a, 0, sizeof *a);
    a->x = a->y = -1; /* break-pixel with no pixel: the current one */
    a->index = -1;
    char *args = strchr(buf, ':');
    if (args)
        *args++ = '\0';
    int k = 0;
    while (k < RS_ACT_COUNT && strcmp(names[k].name, buf) != 0)
        k++;
    if (k == RS_ACT_COUNT)
        return rs_error_set(e, RS_ERR_USAGE, NULL, 0, 0, "unknown action '%s'", buf);
    a->kind = (rs_action_kind)k;
    int n = 0;
    for (char *p = args; p; n++) {
        char *next = strchr(p, ':');
        if (next)
            *next++ = '\0';
        if (n >= names[k].max || !set_arg(a, n, p))
            return rs_error_set(e, RS_ERR_USAGE, NULL, 0, 0, "action '%s': bad argument '%s'",
                                names[k].name, p);
        p = next;
    }
    if (n < names[k].min || (k == RS_ACT_BREAK_PIXEL && n == 1))
        return rs_error_set(e, RS_ERR_USAGE, NULL, 0, 0, "action '%s' needs %d argument%s",
                            names[k].name, names[k].max, names[k].max == 1 ? "" : "s");
    return RS_OK;
}
