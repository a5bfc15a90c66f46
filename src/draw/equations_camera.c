/*
 * equations_camera.c — draw: the equations panel while the camera is built,
 * before the scan: the step just taken worked out with its numbers (a cross
 * product component by component, a normalisation with its length, the
 * screen's size from α), the vectors built before it, the lecture's data,
 * and what the next step builds.
 *
 * Every number is the core's (snap.h's rs_snap_camera, with the cross
 * products and lengths the construction passes through), so what the panel
 * writes is what the scan then uses.
 */
#include <stdio.h>

#include "draw/equations_internal.h"

/* A factor of a product: a negative number in parentheses, "(−2)·0". */
static void factor(rs_eq_text *t, rs_eq_line *l, double v, int digits, const char *name)
{
    if (v < 0)
        rs_eq_plain(l, "(");
    rs_eq_num(t, l, v, digits, name);
    if (v < 0)
        rs_eq_plain(l, ")");
}

/* "a − b" with b in parentheses when negative. */
static void difference(rs_eq_text *t, rs_eq_line *l, double a, double b, int digits, const char *name)
{
    rs_eq_num(t, l, a, digits, name);
    rs_eq_plain(l, " − ");
    factor(t, l, b, digits, name);
}

static rs_eq_line *body(rs_eq_text *t, const char *text)
{
    rs_eq_line *l = rs_eq_add_line(t, RS_EQ_BODY, -1);
    if (l && text)
        rs_eq_plain(l, text);
    return l;
}

static void note(rs_eq_text *t, const char *text)
{
    rs_eq_line *l = rs_eq_add_line(t, RS_EQ_NOTE, -1);
    if (l)
        rs_eq_plain(l, text);
}

/* name = a × b / |a × b|, worked: the cross product's formula, its
 * components with the numbers, its value, its length, the quotient. */
static void normalised_cross(rs_eq_text *t, const char *name, const char *an, dvec3 a,
                             const char *bn, dvec3 b, dvec3 cross, double len, dvec3 out,
                             int digits)
{
    char cn[48], f[200];
    snprintf(cn, sizeof cn, "%s × %s", an, bn);
    rs_eq_line *l;
    snprintf(f, sizeof f, "%s = %s / |%s|", name, cn, cn);
    body(t, f);
    if ((l = body(t, cn))) { /* (a_y·b_z − a_z·b_y; a_z·b_x − a_x·b_z; a_x·b_y − a_y·b_x) */
        static const char *const xyz[3] = {"x", "y", "z"};
        rs_eq_plain(l, " = (");
        for (int i = 0; i < 3; i++) {
            const int j = (i + 1) % 3, k = (i + 2) % 3;
            if (i)
                rs_eq_plain(l, rs_lang_list_sep(t->lang));
            const char *const parts[4][2] = {{an, xyz[j]}, {bn, xyz[k]}, {an, xyz[k]}, {bn, xyz[j]}};
            for (int p = 0; p < 4; p++) {
                rs_eq_plain(l, p == 1 || p == 3 ? "·" : p == 2 ? NBSP "−" NBSP : "");
                rs_eq_plain(l, parts[p][0]);
                rs_eq_tag(l, "<sub>");
                rs_eq_plain(l, parts[p][1]);
                rs_eq_tag(l, "</sub>");
            }
        }
        rs_eq_plain(l, ")");
    }
    if ((l = body(t, NULL))) {
        const double A[3] = {a.x, a.y, a.z}, B[3] = {b.x, b.y, b.z};
        rs_eq_plain(l, cn);
        rs_eq_plain(l, " = (");
        for (int i = 0; i < 3; i++) {
            const int j = (i + 1) % 3, k = (i + 2) % 3; /* component i: a_j·b_k − a_k·b_j */
            if (i)
                rs_eq_plain(l, rs_lang_list_sep(t->lang));
            factor(t, l, A[j], digits, an);
            rs_eq_plain(l, "·");
            factor(t, l, B[k], digits, bn);
            rs_eq_plain(l, NBSP "−" NBSP); /* a component wraps whole */
            factor(t, l, A[k], digits, an);
            rs_eq_plain(l, "·");
            factor(t, l, B[j], digits, bn);
        }
        rs_eq_plain(l, ")");
    }
    if ((l = body(t, NULL))) {
        rs_eq_plain(l, cn);
        rs_eq_plain(l, " = ");
        rs_eq_vec(t, l, cross, digits, cn);
    }
    if ((l = body(t, NULL))) {
        snprintf(f, sizeof f, "|%s| = √(", cn);
        rs_eq_plain(l, f);
        const double C[3] = {cross.x, cross.y, cross.z};
        for (int i = 0; i < 3; i++) {
            if (i)
                rs_eq_plain(l, " + ");
            factor(t, l, C[i], digits, cn);
            rs_eq_plain(l, "²");
        }
        rs_eq_plain(l, ") = ");
        rs_eq_num(t, l, len, digits, "|·|");
    }
    if ((l = body(t, NULL))) {
        rs_eq_plain(l, name);
        rs_eq_plain(l, " = ");
        rs_eq_vec(t, l, cross, digits, cn);
        rs_eq_plain(l, " / ");
        rs_eq_num(t, l, len, digits, "|·|");
        rs_eq_plain(l, " = ");
        rs_eq_vec(t, l, out, digits, name);
    }
}

/* name = v·k = (…)·k = (…) */
static void scaled(rs_eq_text *t, const char *name, const char *formula, dvec3 v, const char *kn,
                   double k, dvec3 out, int digits)
{
    rs_eq_line *l = body(t, NULL);
    if (!l)
        return;
    rs_eq_plain(l, name);
    rs_eq_plain(l, " = ");
    rs_eq_plain(l, formula);
    rs_eq_plain(l, " = ");
    rs_eq_vec(t, l, v, digits, formula);
    rs_eq_plain(l, "·");
    rs_eq_num(t, l, k, digits, kn);
    rs_eq_plain(l, " = ");
    rs_eq_vec(t, l, out, digits, name);
}

/* name = a − n·d = (…) − n·(…) = (…) */
static void corner(rs_eq_text *t, const char *name, const char *formula, dvec3 a, const char *an,
                   double n, dvec3 d, const char *dn, dvec3 out, int digits)
{
    rs_eq_line *l = body(t, NULL);
    if (!l)
        return;
    rs_eq_plain(l, name);
    rs_eq_plain(l, " = ");
    rs_eq_plain(l, formula);
    rs_eq_plain(l, " = ");
    rs_eq_vec(t, l, a, digits, an);
    rs_eq_plain(l, " − ");
    rs_eq_num(t, l, n, digits, "n");
    rs_eq_plain(l, "·");
    rs_eq_vec(t, l, d, digits, dn);
    rs_eq_plain(l, " = ");
    rs_eq_vec(t, l, out, digits, name);
}

/* "RX = W/Tx = 12.65/16 = 0.7906": a virtual length over a count of pixels. */
static void ratio(rs_eq_text *t, const char *head, double len, const char *ln, int pixels, double out,
                  const char *on, int digits)
{
    rs_eq_line *l = body(t, head);
    if (!l)
        return;
    char b[32];
    rs_eq_num(t, l, len, digits, ln);
    snprintf(b, sizeof b, "/%d = ", pixels);
    rs_eq_plain(l, b);
    rs_eq_num(t, l, out, digits, on);
}

/* The step just taken, worked out. */
static void worked(rs_eq_text *t, const rs_snap_camera *c, int step, int digits, const rs_view *v)
{
    const int upside = (c->reading.errata & RS_SLIP_UPSIDE_DOWN) != 0;
    const int square = (c->reading.errata & RS_SLIP_SQUARE_SCREEN) != 0;
    rs_eq_line *l;
    switch (step) {
    case RS_CAM_VV:
        body(t, "VV = Pa − Po");
        if ((l = body(t, "VV = ("))) {
            const double a[3] = {c->Pa.x, c->Pa.y, c->Pa.z}, b[3] = {c->Po.x, c->Po.y, c->Po.z};
            for (int i = 0; i < 3; i++) {
                if (i)
                    rs_eq_plain(l, rs_lang_list_sep(t->lang));
                difference(t, l, a[i], b[i], digits, "Pa − Po");
            }
            rs_eq_plain(l, ")");
        }
        if ((l = body(t, "VV = ")))
            rs_eq_vec(t, l, c->VV, digits, "VV");
        note(t, RS_TR(v, "VV runs from the observer to the target: the centre of the virtual screen. It is not made unit: its length sets the screen's size."));
        break;
    case RS_CAM_DXTV:
        normalised_cross(t, "DXTV", "VV", c->VV, "UP", c->UP, c->cross_x, c->len_x, c->DXTV, digits);
        note(t, RS_TR(v, "VV × UP is perpendicular to both: along the screen's rows. Divided by its length it is one unit long."));
        break;
    case RS_CAM_DYTV:
        if (upside)
            normalised_cross(t, "DYTV", "DXTV", c->DXTV, "VV", c->VV, c->cross_y, c->len_y, c->DYTV, digits);
        else
            normalised_cross(t, "DYTV", "VV", c->VV, "DXTV", c->DXTV, c->cross_y, c->len_y, c->DYTV, digits);
        note(t, upside ? RS_TR(v, "As printed: DXTV × VV points up, yet row 0 is drawn at the top, so the picture comes out upside down (key 2 fixes it).")
                       : RS_TR(v, "The lecture writes DXTV × VV, which points up; row 0 is drawn at the top, so the fix swaps the factors: VV × DXTV points down."));
        break;
    case RS_CAM_RX:
        if ((l = body(t, "W = 2·|VV|·tan(α/2) = 2·"))) {
            rs_eq_num(t, l, c->len_VV, digits, "|VV|");
            rs_eq_plain(l, "·tan(");
            rs_eq_num(t, l, c->alpha / 2, digits, "α/2");
            rs_eq_plain(l, "°) = 2·");
            rs_eq_num(t, l, c->len_VV, digits, "|VV|");
            rs_eq_plain(l, "·");
            rs_eq_num(t, l, c->tan_half, digits, "tan(α/2)");
            rs_eq_plain(l, " = ");
            rs_eq_num(t, l, c->W, digits, "W");
        }
        if ((l = body(t, square ? "H = W = " : "H = W·Ty/Tx = "))) {
            if (!square) {
                char b[48];
                rs_eq_num(t, l, c->W, digits, "W");
                snprintf(b, sizeof b, "·%d/%d = ", c->Ty, c->Tx);
                rs_eq_plain(l, b);
            }
            rs_eq_num(t, l, c->H, digits, "H");
        }
        ratio(t, "RX = W/Tx = ", c->W, "W", c->Tx, c->RX, "RX", digits);
        ratio(t, "RY = H/Ty = ", c->H, "H", c->Ty, c->RY, "RY", digits);
        note(t, square ? RS_TR(v, "As printed the virtual screen is square, \"width (= height)\": with Tx ≠ Ty a pixel is taller than it is wide (key 3 fixes it).")
                       : RS_TR(v, "The angle α spans the virtual screen's width; its height keeps the physical screen's proportions. RX and RY are one pixel's width and height on it."));
        break;
    case RS_CAM_DXTF:
        scaled(t, "DXTF", "DXTV·RX", c->DXTV, "RX", c->RX, c->DXTF, digits);
        note(t, RS_TR(v, "DXTF moves V one pixel to the right on the virtual screen."));
        break;
    case RS_CAM_DYTF:
        scaled(t, "DYTF", "DYTV·RY", c->DYTV, "RY", c->RY, c->DYTF, digits);
        note(t, RS_TR(v, "DYTF moves V one pixel down to the next row."));
        break;
    case RS_CAM_VV1:
        corner(t, "VV1", "VV − Tx/2·DXTF", c->VV, "VV", c->Tx / 2.0, c->DXTF, "DXTF", c->VV1, digits);
        note(t, RS_TR(v, "From the screen's centre, half the screen's width to the left: the middle of its left edge."));
        break;
    case RS_CAM_VV0:
        corner(t, "VV0", "VV1 − Ty/2·DYTF", c->VV1, "VV1", c->Ty / 2.0, c->DYTF, "DYTF", c->VV0, digits);
        note(t, RS_TR(v, "Then half its height up: VV0 points at the screen's top-left corner, where the scan starts."));
        break;
    default: break;
    }
}

/* The vectors built before `step`, one line each. */
static void built(rs_eq_text *t, const rs_snap_camera *c, int step, int digits)
{
    const struct { int step; const char *name; dvec3 v; } vec[] = {
        {RS_CAM_VV, "VV", c->VV},       {RS_CAM_DXTV, "DXTV", c->DXTV}, {RS_CAM_DYTV, "DYTV", c->DYTV},
        {RS_CAM_DXTF, "DXTF", c->DXTF}, {RS_CAM_DYTF, "DYTF", c->DYTF}, {RS_CAM_VV1, "VV1", c->VV1},
    };
    rs_eq_line *l;
    for (size_t i = 0; i < sizeof vec / sizeof vec[0]; i++) {
        if (vec[i].step == RS_CAM_DXTF && step > RS_CAM_RX && (l = body(t, "RX = "))) {
            rs_eq_num(t, l, c->RX, digits, "RX");
            rs_eq_plain(l, "   RY = ");
            rs_eq_num(t, l, c->RY, digits, "RY");
        }
        if (vec[i].step < step && (l = body(t, vec[i].name))) {
            rs_eq_plain(l, " =");
            rs_eq_vec_cols(t, l, vec[i].v, digits, vec[i].name);
        }
    }
}

/* The lecture's data, from which everything is built. */
static void data(rs_eq_text *t, const rs_snap_camera *c, int digits)
{
    rs_eq_line *l;
    const struct { const char *name; dvec3 v; } pts[] = {{"Po", c->Po}, {"Pa", c->Pa}, {"UP", c->UP}};
    for (int i = 0; i < 3; i++)
        if ((l = body(t, pts[i].name))) {
            rs_eq_plain(l, " =");
            rs_eq_vec_cols(t, l, pts[i].v, digits, pts[i].name);
        }
    if ((l = body(t, "α = "))) {
        rs_eq_num(t, l, c->alpha, digits, "α");
        char b[64];
        snprintf(b, sizeof b, "°    Tx × Ty = %d × %d", c->Tx, c->Ty);
        rs_eq_plain(l, b);
    }
}

void rs_eq_camera(rs_eq_text *out, const rs_snap *s, int digits, const rs_view *v)
{
    const rs_snap_camera *c = &s->scene->cam;
    const int step = s->camera;
    char b[160];
    rs_eq_line *l = rs_eq_add_line(out, RS_EQ_HEAD, -1);
    if (l) {
        rs_eq_tag(l, "<b>");
        if (step == RS_CAM_DATA)
            rs_eq_plain(l, RS_TR(v, "The camera: the lecture's data"));
        else {
            snprintf(b, sizeof b, RS_TR(v, "The camera, step %d of %d: %s"), step, RS_CAM_STEPS,
                     rs_cam_step_name(step));
            rs_eq_plain(l, b);
        }
        rs_eq_tag(l, "</b>");
    }
    worked(out, c, step, digits, v);
    if (step > RS_CAM_VV && (l = rs_eq_add_line(out, RS_EQ_HEAD, -1)))
        rs_eq_plain(l, RS_TR(v, "Built before it"));
    built(out, c, step, digits);
    if (step > RS_CAM_DATA && (l = rs_eq_add_line(out, RS_EQ_HEAD, -1)))
        rs_eq_plain(l, RS_TR(v, "The lecture's data"));
    data(out, c, digits);
    static const char *const next[RS_CAM_STEPS + 1] = {
        "VV = Pa − Po", "DXTV = VV × UP / |VV × UP|", NULL, "RX = W/Tx, RY = H/Ty", "DXTF = DXTV·RX",
        "DYTF = DYTV·RY", "VV1 = VV − Tx/2·DXTF", "VV0 = VV1 − Ty/2·DYTF", NULL};
    const char *n = step == RS_CAM_DYTV - 1
                        ? (c->reading.errata & RS_SLIP_UPSIDE_DOWN ? "DYTV = DXTV × VV / |DXTV × VV|"
                                                                   : "DYTV = VV × DXTV / |VV × DXTV|")
                        : next[step];
    if (n)
        snprintf(b, sizeof b, RS_TR(v, "Next: %s."), n);
    else
        snprintf(b, sizeof b, "%s", RS_TR(v, "The camera is built. Next: the scan builds the first ray V."));
    note(out, b);
}
