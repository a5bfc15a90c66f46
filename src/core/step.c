/*
 * step.c — core: the names of the lecture's readings, formulas and rays
 * (step.h), compiled once for every precision and every layer above it.
 */
#include "step.h"

#include <stdio.h>
#include <string.h>

#include "msg.h"

const char *const rs_slip_names[4] = {"row-reset", "upside-down", "square-screen", "corner-rays"};

rs_reading rs_reading_fixed(void)
{
    rs_reading r = {0, RS_STEPPING_DIRECT};
    return r;
}

rs_reading rs_reading_as_written(void)
{
    rs_reading r = {RS_SLIP_ALL, RS_STEPPING_INCREMENTAL};
    return r;
}

rs_status rs_errata_parse(const char *list, unsigned *bits, rs_error *e)
{
    unsigned out = 0;
    const char *p = list ? list : "";
    while (*p) {
        const char *end = strchr(p, ',');
        size_t len = end ? (size_t)(end - p) : strlen(p);
        int found = len == 0; /* "a,,b" and a trailing comma are harmless */
        for (int i = 0; i < 4 && !found; i++)
            if (strlen(rs_slip_names[i]) == len && strncmp(p, rs_slip_names[i], len) == 0) {
                out |= 1u << i;
                found = 1;
            }
        if (!found && len == 4 && strncmp(p, "none", 4) == 0)
            found = 1;
        if (!found && len == 3 && strncmp(p, "all", 3) == 0) {
            out |= RS_SLIP_ALL;
            found = 1;
        }
        if (!found)
            return rs_error_set(e, RS_ERR_USAGE, NULL, 0, 0,
                                "unknown slip '%.*s' (slips: row-reset, upside-down, "
                                "square-screen, corner-rays, or all, none)",
                                (int)(len > 64 ? 64 : len), p);
        p += len + (end != NULL);
    }
    *bits = out;
    return RS_OK;
}

void rs_errata_format(unsigned bits, char *buf, size_t n)
{
    size_t at = 0;
    if (n == 0)
        return;
    buf[0] = '\0';
    for (int i = 0; i < 4; i++)
        if (bits & (1u << i)) {
            int w = snprintf(buf + at, n - at, "%s%s", at ? "," : "", rs_slip_names[i]);
            if (w < 0 || (size_t)w >= n - at)
                return;
            at += (size_t)w;
        }
    if (at == 0)
        snprintf(buf, n, "none");
}

const char *rs_stepping_name(rs_stepping s)
{
    return s == RS_STEPPING_KAHAN ? "kahan" : s == RS_STEPPING_INCREMENTAL ? "incremental" : "direct";
}

const char *rs_formula_name(rs_formula f)
{
    return f == RS_FORMULA_NAIVE ? "naive" : "stable";
}

const char *rs_ray_kind_name(rs_ray_kind k)
{
    static const char *const names[RS_RAY_KIND_COUNT] = {N_("primary"), N_("shadow"),
                                                         N_("reflection"), N_("refraction")};
    return k >= 0 && k < RS_RAY_KIND_COUNT ? names[k] : "?";
}

static const char *const cam_names[RS_CAM_STEPS + 1] = {"data", "VV", "DXTV", "DYTV", "RX",
                                                       "DXTF", "DYTF", "VV1", "VV0"};

const char *rs_cam_step_name(int step)
{
    return step >= 0 && step <= RS_CAM_STEPS ? cam_names[step] : "?";
}

int rs_cam_step_parse(const char *name)
{
    for (int i = 0; i <= RS_CAM_STEPS; i++)
        if (strcmp(name, cam_names[i]) == 0)
            return i;
    /* the screen's size is one step: RX and RY come from W and H */
    if (strcmp(name, "RY") == 0 || strcmp(name, "W") == 0 || strcmp(name, "H") == 0)
        return RS_CAM_RX;
    return -1;
}
