/*
 * code_listing.c — draw: the code panel's listing, the lecture's scan loop
 * as a reading amounts to, and the trace function a scene with effects adds;
 * and where the stepper stands in it: the part the next sub-step executes,
 * the statement the last one ran, and the loop's variables as C holds them
 * (layout.h).
 *
 * The as-written reading shows the loop exactly as the notes print it
 * (component-wise additions, "V.x = VV0.x ;", the extra closing brace); any
 * other reading shows the loop its switches amount to, so the listing is
 * always the code that is running. The row-reset slip lives in the printed
 * loop's row end, so under it the listing is the printed loop whatever the
 * stepping: with direct stepping each V is those lines' sum computed in
 * closed form from VV0 (camera.h), the same drift without the rounding
 * carried from pixel to pixel.
 */
#include <string.h>

#include "draw/layout.h"

/* One line of a listing and what it does. A line with a comment or a word
 * is a message: in Portuguese it reads as the lecture printed it. */
typedef struct src_line {
    const char *text;
    rs_code_role role;
} src_line;

#define L(text, role) {text, role}

static const src_line head_start[] = {L("V = VV0;", RS_CODE_START)};
static const src_line head_centre[] = {
    L("S = VV0 + ½·DXTF + ½·DYTF;", RS_CODE_START),
    L("V = S;", RS_CODE_START),
};
static const src_line loop_y[] = {
    L("for (y=0; y<TY; y++)", RS_CODE_OTHER),
    L("{", RS_CODE_OTHER),
};
static const src_line loop_x[] = {
    L("  for (x=0; x<TX; x++)", RS_CODE_OTHER),
    L("  {", RS_CODE_OTHER),
};
static const src_line test[] = {L("    if (intersec(V)) putpixel(x,y,cor);", RS_CODE_TEST)};
static const src_line step_printed[] = {
    L(N_("    V.x = V.x + DXTF.x; /* move V one */"), RS_CODE_STEP),
    L(N_("    V.y = V.y + DXTF.y; /* point to the */"), RS_CODE_STEP),
    L(N_("    V.z = V.z + DXTF.z; /* right */"), RS_CODE_STEP),
};
static const src_line close_x[] = {L("  }", RS_CODE_OTHER)};
static const src_line reset_printed[] = {
    L(N_("  V.x = VV0.x ; /* bring V back */"), RS_CODE_ROW),
};
/* With rays through pixel centres the row starts half a pixel in: the
 * printed reset, then the half pixel S adds to VV0 (V.x = S.x in all). */
static const src_line reset_centre[] = {
    L("  V.x = V.x + ½·DXTF.x + ½·DYTF.x;", RS_CODE_ROW),
};
static const src_line reset_comment[] = {
    L(N_("                /* to the start of */"), RS_CODE_ROW),
    L(N_("                /* the line */"), RS_CODE_ROW),
};
static const src_line row_printed[] = {
    L(N_("  V.x = V.x + DYTF.x; /* move V one */"), RS_CODE_ROW),
    L(N_("  V.y = V.y + DYTF.y; /* point */"), RS_CODE_ROW),
    L(N_("  V.z = V.z + DYTF.z; /* down */"), RS_CODE_ROW),
};
static const src_line row_save[] = {
    L(N_("  R = V;           /* start of the row */"), RS_CODE_OTHER),
};
static const src_line step_vector[] = {
    L(N_("    V = V + DXTF;  /* one pixel right */"), RS_CODE_STEP),
};
static const src_line row_vector[] = {
    L(N_("  V = R + DYTF;    /* next row, from its start */"), RS_CODE_ROW),
};
static const src_line direct_centre[] = {
    L("    V = VV0 + (x+½)·DXTF + (y+½)·DYTF;", RS_CODE_DIRECT),
};
static const src_line direct_corner[] = {
    L("    V = VV0 + x·DXTF + y·DYTF;", RS_CODE_DIRECT),
};
static const src_line closed_form[] = {
    L(N_("/* direct: each V is computed from VV0 */"), RS_CODE_OTHER),
};
static const src_line close_y[] = {L("}", RS_CODE_OTHER)};

/* The camera's construction, one step (or two, on one line) a line, in the
 * lecture's order; the reading picks DYTV's factors and H. */
static const src_line camera_head[] = {
    L("VV = Pa − Po;", RS_CODE_CAMERA),
    L("DXTV = VV×UP / |VV×UP|;", RS_CODE_CAMERA),
};
static const src_line camera_dytv_fixed[] = {L("DYTV = VV×DXTV / |VV×DXTV|;", RS_CODE_CAMERA)};
static const src_line camera_dytv_printed[] = {L("DYTV = DXTV×VV / |DXTV×VV|;", RS_CODE_CAMERA)};
static const src_line camera_size_fixed[] = {L("W = 2·|VV|·tan(α/2);  H = W·Ty/Tx;", RS_CODE_CAMERA)};
static const src_line camera_size_printed[] = {L("W = 2·|VV|·tan(α/2);  H = W;", RS_CODE_CAMERA)};
static const src_line camera_tail[] = {
    L("RX = W/Tx;  RY = H/Ty;", RS_CODE_CAMERA),
    L("DXTF = DXTV·RX;  DYTF = DYTV·RY;", RS_CODE_CAMERA),
    L("VV1 = VV − Tx/2·DXTF;", RS_CODE_CAMERA),
    L("VV0 = VV1 − Ty/2·DYTF;", RS_CODE_CAMERA),
};

static void add(rs_code *c, rs_lang lang, const src_line *s, int n)
{
    for (int i = 0; i < n && c->n < RS_CODE_MAX_LINES; i++, c->n++) {
        c->line[c->n] = rs_tr_in(lang, s[i].text);
        c->role[c->n] = s[i].role;
    }
}

#define ADD(c, lang, arr) add(c, lang, arr, (int)(sizeof arr / sizeof arr[0]))

void rs_code_listing(rs_reading r, rs_lang lang, rs_code *c)
{
    memset(c, 0, sizeof *c);
    c->lang = lang;
    ADD(c, lang, camera_head);
    if (r.errata & RS_SLIP_UPSIDE_DOWN)
        ADD(c, lang, camera_dytv_printed);
    else
        ADD(c, lang, camera_dytv_fixed);
    if (r.errata & RS_SLIP_SQUARE_SCREEN)
        ADD(c, lang, camera_size_printed);
    else
        ADD(c, lang, camera_size_fixed);
    ADD(c, lang, camera_tail);
    const int corner = (r.errata & RS_SLIP_CORNER_RAYS) != 0;
    const int printed = (r.errata & RS_SLIP_ROW_RESET) != 0;
    if (r.stepping == RS_STEPPING_DIRECT && !printed) {
        /* V from its pixel's indices: no state carried from pixel to pixel. */
        ADD(c, lang, loop_y);
        ADD(c, lang, loop_x);
        if (corner)
            ADD(c, lang, direct_corner);
        else
            ADD(c, lang, direct_centre);
        ADD(c, lang, test);
        ADD(c, lang, close_x);
        ADD(c, lang, close_y);
        return;
    }
    if (corner)
        ADD(c, lang, head_start);
    else
        ADD(c, lang, head_centre);
    if (printed && r.stepping == RS_STEPPING_DIRECT)
        ADD(c, lang, closed_form);
    ADD(c, lang, loop_y);
    if (printed) {
        /* The printed loop, component by component, its row end as printed. */
        ADD(c, lang, loop_x);
        ADD(c, lang, test);
        ADD(c, lang, step_printed);
        ADD(c, lang, close_x);
        ADD(c, lang, reset_printed);
        ADD(c, lang, reset_comment);
        if (!corner)
            ADD(c, lang, reset_centre);
        ADD(c, lang, row_printed);
        ADD(c, lang, close_y);
        c->verbatim = r.errata == RS_SLIP_ALL && r.stepping == RS_STEPPING_INCREMENTAL;
        if (c->verbatim)
            ADD(c, lang, close_y); /* the notes' extra brace, kept as printed */
        return;
    }
    ADD(c, lang, row_save);
    ADD(c, lang, loop_x);
    ADD(c, lang, test);
    ADD(c, lang, step_vector);
    ADD(c, lang, close_x);
    ADD(c, lang, row_vector);
    ADD(c, lang, close_y);
}

/* The loop that replaces putpixel(x,y,cor) when the scene asks for effects.
 * Its lines are messages, as the loop's comments are: in Portuguese the
 * trace function and its words read in Portuguese, cor and all. */
static const src_line fx_call[] = {
    L(N_("    cor = trace(Po, V, 0);"), RS_CODE_TEST),
    L("    putpixel(x,y,cor);", RS_CODE_WRITE),
};
static const src_line fx_head[] = {
    L(N_("trace(P, V, d):"), RS_CODE_OTHER),
    L(N_("  X = nearest hit of P + s·V;"), RS_CODE_HIT),
};
static const src_line fx_flat[] = {L("  c = cor;", RS_CODE_HIT)};
static const src_line fx_lit[] = {L(N_("  c = ambient·cor;"), RS_CODE_HIT)};
static const src_line fx_lights[] = {L(N_("  for (j = 0; j < lights; j++)"), RS_CODE_LIGHT)};
static const src_line fx_shadow_test[] = {L(N_("    if (N·L > 0 && !blocked(X, L))"), RS_CODE_LIGHT)};
static const src_line fx_facing[] = {L("    if (N·L > 0)", RS_CODE_LIGHT)};
static const src_line fx_lambert[] = {L(N_("      c += diffuse·(N·L)·cor·light;"), RS_CODE_LIGHT)};
static const src_line fx_phong[] = {
    L(N_("      c += diffuse·(N·L)·cor·light"), RS_CODE_LIGHT),
    L(N_("         + specular·(N·H)^n·light;"), RS_CODE_LIGHT),
};
static const src_line fx_reflect[] = {
    L(N_("  if (reflect > 0 && d < DEPTH)"), RS_CODE_REFLECT),
    L(N_("    c += reflect·trace(X, V − 2(V·N)N, d+1);"), RS_CODE_REFLECT),
};
static const src_line fx_refract[] = {
    L(N_("  if (transmit > 0 && d < DEPTH)"), RS_CODE_REFRACT),
    L(N_("    c += transmit·trace(X, T(Snell), d+1);"), RS_CODE_REFRACT),
};
static const src_line fx_return[] = {L("  return c;", RS_CODE_SHADE)};

void rs_code_listing_effects(unsigned on, int antialias, rs_code *c)
{
    if (on == 0 && antialias <= 1) /* the lecture's flat colour, one ray a pixel */
        return;
    /* the call where putpixel was */
    int at = 0;
    while (at < c->n && c->role[at] != RS_CODE_TEST)
        at++;
    if (at == c->n || c->n + 1 >= RS_CODE_MAX_LINES)
        return;
    for (int i = c->n; i > at + 1; i--) {
        c->line[i] = c->line[i - 1];
        c->role[i] = c->role[i - 1];
    }
    c->n++;
    for (int i = 0; i < 2; i++) {
        c->line[at + i] = rs_tr_in(c->lang, fx_call[i].text);
        c->role[at + i] = fx_call[i].role;
    }
    /* the trace function, after the loops */
    ADD(c, c->lang, fx_head);
    if (on & (RS_FX_LAMBERT | RS_FX_PHONG)) {
        ADD(c, c->lang, fx_lit);
        ADD(c, c->lang, fx_lights);
        if (on & RS_FX_SHADOWS)
            ADD(c, c->lang, fx_shadow_test);
        else
            ADD(c, c->lang, fx_facing);
        if (on & RS_FX_PHONG)
            ADD(c, c->lang, fx_phong);
        else
            ADD(c, c->lang, fx_lambert);
    } else {
        ADD(c, c->lang, fx_flat);
    }
    if (on & RS_FX_REFLECTION)
        ADD(c, c->lang, fx_reflect);
    if (on & RS_FX_REFRACTION)
        ADD(c, c->lang, fx_refract);
    ADD(c, c->lang, fx_return);
}

/* ---- the stepper's place in the listing ---------------------------------- */

/* No place in the listing. */
static rs_code_mark no_mark(void)
{
    rs_code_mark m = {-1, 0, 0, -1, 0, -1};
    return m;
}

/* The first run of lines with role `role`. */
static rs_code_mark find_role(const rs_code *c, rs_code_role role)
{
    rs_code_mark m = no_mark();
    for (int i = 0; i < c->n; i++)
        if (c->role[i] == role) {
            if (m.line < 0)
                m.line = i;
            m.nlines++;
        } else if (m.line >= 0) {
            break;
        }
    return m;
}

/* Narrows a single-line mark to the columns of `part` within its line. */
static rs_code_mark narrow(rs_code_mark m, const rs_code *c, const char *part)
{
    if (m.line < 0)
        return m;
    const char *at = strstr(c->line[m.line], part);
    if (at) {
        m.col0 = (int)(at - c->line[m.line]);
        m.col1 = m.col0 + (int)strlen(part);
    }
    return m;
}

/*
 * putpixel(x,y,cor) as the lecture runs it: only when intersec(V) is true.
 * On a hit the call is the statement; on a miss (no object chosen) it is the
 * condition that came out false, with the call marked as skipped. With
 * effects the loop calls putpixel with trace's colour either way.
 */
static rs_code_mark write_mark(const rs_snap *s, const rs_code *c)
{
    if (s->fx)
        return find_role(c, RS_CODE_WRITE);
    const rs_code_mark call = narrow(find_role(c, RS_CODE_TEST), c, "putpixel(x,y,cor);");
    if (s->winner >= 0)
        return call;
    rs_code_mark m = narrow(find_role(c, RS_CODE_TEST), c, "if (intersec(V))");
    m.skip0 = call.col0;
    m.skip1 = call.col1;
    return m;
}

/*
 * The stepper's next sub-step, as a place in the listing. Building V is the
 * direct formula where the listing has one, else the start of the loop for
 * pixel (0,0), the end-of-row code for the first pixel of any other row and
 * the DXTF addition otherwise; testing and choosing are the intersec(V)
 * call; writing is putpixel, or the condition that skipped it.
 */
static rs_code_mark mark_at(const rs_snap *s, const rs_code *c, rs_phase phase, int x, int y)
{
    switch (phase) {
    case RS_PHASE_BUILD_V: {
        const rs_code_mark direct = find_role(c, RS_CODE_DIRECT);
        if (direct.line >= 0)
            return direct;
        if (x == 0 && y == 0)
            return find_role(c, RS_CODE_START);
        return find_role(c, x == 0 ? RS_CODE_ROW : RS_CODE_STEP);
    }
    case RS_PHASE_TEST:
    case RS_PHASE_CHOOSE:
        if (s->fx) {
            /* the primary ray's tests are the call; a secondary ray's, the hit in trace,
             * and a shadow ray's, the blocked() test */
            const rs_snap_ray *f = rs_snap_ray_now(s);
            if (!f || f->kind == RS_RAY_PRIMARY)
                return narrow(find_role(c, RS_CODE_TEST), c, rs_tr_in(c->lang, N_("trace(Po, V, 0)")));
            if (f->kind == RS_RAY_SHADOW)
                return narrow(find_role(c, RS_CODE_LIGHT), c, rs_tr_in(c->lang, N_("blocked(X, L)")));
            return find_role(c, RS_CODE_HIT);
        }
        return narrow(find_role(c, RS_CODE_TEST), c, "if (intersec(V))");
    case RS_PHASE_WRITE: return write_mark(s, c);
    case RS_PHASE_LIGHT: return find_role(c, RS_CODE_LIGHT);
    case RS_PHASE_REFLECT: return find_role(c, RS_CODE_REFLECT);
    case RS_PHASE_REFRACT: return find_role(c, RS_CODE_REFRACT);
    case RS_PHASE_SHADE: return find_role(c, RS_CODE_SHADE);
    }
    return no_mark();
}

/* Camera step `step` (1 .. RS_CAM_STEPS) as a place in the camera's lines:
 * its line, or its half of the line it shares; the screen's size is two
 * lines (W and H, then RX and RY). */
static rs_code_mark camera_mark(const rs_code *c, int step)
{
    rs_code_mark m = find_role(c, RS_CODE_CAMERA);
    if (m.line < 0 || step < RS_CAM_VV || step > RS_CAM_STEPS)
        return no_mark();
    static const int line[RS_CAM_STEPS + 1] = {0, 0, 1, 2, 3, 5, 5, 6, 7};
    m.line += line[step];
    m.nlines = step == RS_CAM_RX ? 2 : 1;
    if (step == RS_CAM_DXTF)
        return narrow(m, c, "DXTF = DXTV·RX;");
    if (step == RS_CAM_DYTF)
        return narrow(m, c, "DYTF = DYTV·RY;");
    return m;
}

rs_code_mark rs_code_current(const rs_snap *s, const rs_code *c)
{
    if (s && s->scene && s->pos == 0 && s->camera < RS_CAM_STEPS)
        return camera_mark(c, s->camera + 1); /* the camera's next step */
    if (!s || !s->scene || s->pos >= s->total || s->y >= s->scene->cam.Ty)
        return no_mark();
    return mark_at(s, c, s->phase, s->x, s->y);
}

rs_code_mark rs_code_done(const rs_snap *s, const rs_code *c)
{
    rs_code_mark m = no_mark();
    if (s && s->scene && s->pos == 0)
        return camera_mark(c, s->camera); /* the camera's step just taken, none for the data */
    if (!s || !s->scene || s->pos <= 0)
        return m;
    if (s->pos >= s->total) {
        m.line = c->n - 1; /* the loops' closing brace: both loops have ended */
        m.nlines = 1;
        return m;
    }
    const rs_progress p = rs_progress_of(s);
    if (s->fx)
        return mark_at(s, c, s->last.phase, p.x, p.y); /* what the last sub-step ran */
    const rs_phase ph = p.written ? RS_PHASE_WRITE : p.chosen ? RS_PHASE_CHOOSE
                        : p.tested > 0 ? RS_PHASE_TEST : RS_PHASE_BUILD_V;
    return mark_at(s, c, ph, p.x, p.y);
}

rs_code_vars rs_code_state(const rs_snap *s)
{
    rs_code_vars cv = {0, 0, 0, {0, 0, 0}};
    if (!s || !s->scene || s->pos <= 0)
        return cv; /* nothing has run: x, y and V hold no value yet */
    cv.set = 1;
    cv.V = s->V;
    if (s->pos >= s->total) {
        /* after the loops, as C leaves them: x = TX from the last row, y = TY */
        cv.x = s->scene->cam.Tx;
        cv.y = s->scene->cam.Ty;
        return cv;
    }
    const rs_progress p = rs_progress_of(s);
    cv.x = p.x;
    cv.y = p.y;
    return cv;
}

int rs_code_current_line(const rs_snap *s, rs_lang lang)
{
    if (!s || !s->scene)
        return -1;
    rs_code c;
    rs_code_listing(s->scene->cam.reading, lang, &c);
    rs_code_listing_effects(s->scene->effects, s->scene->antialias, &c);
    return rs_code_current(s, &c).line;
}
