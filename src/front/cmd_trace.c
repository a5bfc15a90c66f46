/*
 * cmd_trace.c — front: `raystep trace SCENE --pixel X,Y [--json] [options]`,
 * the whole derivation of one pixel, as text or as one JSON object.
 *
 * The numbers come from the stepper run to the end of the pixel, so a trace
 * shows exactly what the debugger window and the scan loop compute: the
 * camera, the ray V, each object's derivation record and the chosen hit.
 * The core reports them through its door (trace_pixel, trace_report.h) in
 * its own precision, and this file asks the door for the digits it prints.
 */
#include <errno.h>
#include <jansson.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "commands.h"
#include "core/door.h"
#include "core/options.h"
#include "core/trace_report.h"
#include "base/i18n.h"
#include "front/trace_tree.h"

#define TEXT_DIGITS 6  /* significant digits in the readable form */
#define JSON_DIGITS 17 /* enough for every double to round-trip */
#define FULL_DIGITS 0  /* the door's num_format: every digit of the precision */
#define NUM_BUF 64     /* enough for any number in any precision (core/num.h) */

/* One finished pixel: the core's report of it. */
typedef struct pixel_run {
    const char *scene; /* file name as given */
    int x, y;
    const rs_trace_report *t;
} pixel_run;

/* The door of the core whose numbers are being written: the JSON and text
 * helpers below format every number through it (one trace at a time). */
static const rs_door *door;

/* ---- command line ---------------------------------------------------------- */

/* Reads "X,Y" as two whole numbers. Returns 1 on success. */
static int parse_pixel(const char *s, int *x, int *y)
{
    char *end;
    errno = 0;
    long a = strtol(s, &end, 10);
    if (end == s || *end != ',' || errno)
        return 0;
    const char *t = end + 1;
    long b = strtol(t, &end, 10);
    if (end == t || *end != '\0' || errno || a < INT_MIN || a > INT_MAX || b < INT_MIN ||
        b > INT_MAX)
        return 0;
    *x = (int)a;
    *y = (int)b;
    return 1;
}

typedef struct trace_args {
    rs_options o;
    const char *scene;
    const char *pixel; /* the --pixel value as given, for messages */
    int x, y;
    int json;
    int camera; /* --camera NAME: the camera step (step.h), −1 if not given */
} trace_args;

/* Reads the command line into *a. Returns 1, or prints the problem and returns 0. */
static int parse_args(int argc, char **argv, trace_args *a)
{
    rs_error msg;
    for (int i = 0; i < argc;) {
        const char *arg = argv[i];
        rs_option_arg t = rs_options_read_arg(&a->o, argc, argv, &i, &msg);
        if (t == RS_OPTION_READ)
            continue;
        if (t == RS_OPTION_BAD) {
            rs_report_error(&msg);
            return 0;
        }
        const char *value = NULL;
        if (strcmp(arg, "--pixel") == 0) {
            if (i + 1 >= argc) {
                rs_report("--pixel: missing value (use --pixel X,Y)");
                return 0;
            }
            value = argv[++i];
        } else if (strncmp(arg, "--pixel=", 8) == 0) {
            value = arg + 8;
        } else if (strcmp(arg, "--json") == 0) {
            a->json = 1;
        } else if (strcmp(arg, "--camera") == 0 || strncmp(arg, "--camera=", 9) == 0) {
            const char *name = arg[8] == '=' ? arg + 9 : i + 1 < argc ? argv[++i] : NULL;
            if (!name) {
                rs_report("--camera: missing value (use --camera VV, DXTV, DYTV, RX, DXTF, DYTF, "
                          "VV1 or VV0)");
                return 0;
            }
            if ((a->camera = rs_cam_step_parse(name)) <= RS_CAM_DATA) {
                rs_report("--camera: no camera step '%s' (the steps: VV, DXTV, DYTV, RX, DXTF, "
                          "DYTF, VV1, VV0)",
                          name);
                return 0;
            }
        } else if (arg[0] == '-' && arg[1] != '\0') {
            rs_report("trace: unknown option '%s' (see raystep --help)", arg);
            return 0;
        } else if (a->scene) {
            rs_report("trace: one scene at a time ('%s' and '%s')", a->scene, arg);
            return 0;
        } else {
            a->scene = arg;
        }
        if (value) {
            if (!parse_pixel(value, &a->x, &a->y)) {
                rs_report("--pixel: '%s' is not X,Y (two whole numbers, e.g. --pixel 10,20)",
                          value);
                return 0;
            }
            a->pixel = value;
        }
        i++;
    }
    if (!a->scene) {
        rs_report("trace: no scene given (usage: raystep trace SCENE --pixel X,Y)");
        return 0;
    }
    if (a->pixel && a->camera >= 0) {
        rs_report("trace: --pixel and --camera name different steps; give one of them");
        return 0;
    }
    if (!a->pixel && a->camera < 0) {
        rs_report("trace: no pixel given (usage: raystep trace SCENE --pixel X,Y)");
        return 0;
    }
    return 1;
}

/* ---- JSON ---------------------------------------------------------------------- */

/* A number as a JSON real with every digit of the core's precision; NaN
 * and infinity, which JSON cannot spell, as null. jansson's reals are
 * doubles, so where the core has more digits than a double (long double, quad)
 * the number goes into the tree as its digits behind NUM_MARK, a string no
 * scene can hold (the lexer refuses control characters), and write_json
 * takes the quotes and the mark off again: a JSON number of every digit. */
#define NUM_MARK "\001rs-num:"
#define NUM_MARK_JSON "\"\\u0001rs-num:" /* as jansson writes it, with the opening quote */

static int wide_numbers; /* the core's numbers have more digits than a double's */

static json_t *jnum(rs_tnum v)
{
    /* hi is the number rounded to a long double: finite when it is */
    if (!isfinite(v.hi))
        return json_null();
    if (!wide_numbers)
        return json_real((double)v.hi); /* float and double: hi is the number itself */
    char b[NUM_BUF + 16] = NUM_MARK;
    door->num_format(&v, FULL_DIGITS, b + strlen(b), sizeof b - strlen(b));
    /* a whole number as a real, "4.0" as jansson writes double's: a reader
     * finds the same JSON type in every precision */
    if (!strpbrk(b + strlen(NUM_MARK), ".eE") && strlen(b) + 3 <= sizeof b)
        strcat(b, ".0");
    return json_string(b);
}

/* Writes root to stdout, the marked numbers as numbers. Returns 1, or 0 if
 * it could not be written. */
static int write_json(json_t *root)
{
    char *text = json_dumps(root, JSON_INDENT(2) | JSON_REAL_PRECISION(JSON_DIGITS));
    if (!text)
        return 0;
    const size_t mark = strlen(NUM_MARK_JSON);
    for (char *p = text, *hit; p; p = hit) {
        hit = wide_numbers ? strstr(p, NUM_MARK_JSON) : NULL;
        fwrite(p, 1, hit ? (size_t)(hit - p) : strlen(p), stdout);
        if (hit) {
            hit += mark;
            const size_t digits = strcspn(hit, "\"");
            fwrite(hit, 1, digits, stdout);
            hit += digits + 1; /* past the closing quote */
        }
    }
    free(text);
    return fputc('\n', stdout) != EOF;
}

static json_t *jvec(rs_tvec v)
{
    json_t *a = json_array();
    json_array_append_new(a, jnum(v.x));
    json_array_append_new(a, jnum(v.y));
    json_array_append_new(a, jnum(v.z));
    return a;
}

static json_t *jstr(const char *s)
{
    return s ? json_string(s) : json_null();
}

/* The lecture's data and the vectors built from them up to camera step
 * `upto` (step.h's rs_cam_step; RS_CAM_STEPS: all of them); with `size`,
 * the virtual screen's W and H beside RX and RY (trace --camera's keys:
 * a pixel's trace keeps the keys it always had). */
static json_t *json_camera(const rs_trace_report *c, int upto, int size)
{
    json_t *j = json_object();
    json_object_set_new(j, "Po", jvec(c->Po));
    json_object_set_new(j, "Pa", jvec(c->Pa));
    json_object_set_new(j, "alpha", jnum(c->alpha));
    json_object_set_new(j, "Tx", json_integer(c->Tx));
    json_object_set_new(j, "Ty", json_integer(c->Ty));
    json_object_set_new(j, "UP", jvec(c->UP));
    if (upto >= RS_CAM_VV)
        json_object_set_new(j, "VV", jvec(c->VV));
    if (upto >= RS_CAM_DXTV)
        json_object_set_new(j, "DXTV", jvec(c->DXTV));
    if (upto >= RS_CAM_DYTV)
        json_object_set_new(j, "DYTV", jvec(c->DYTV));
    if (upto >= RS_CAM_RX) {
        if (size) {
            json_object_set_new(j, "W", jnum(c->W));
            json_object_set_new(j, "H", jnum(c->H));
        }
        json_object_set_new(j, "RX", jnum(c->RX));
        json_object_set_new(j, "RY", jnum(c->RY));
    }
    if (upto >= RS_CAM_DXTF)
        json_object_set_new(j, "DXTF", jvec(c->DXTF));
    if (upto >= RS_CAM_DYTF)
        json_object_set_new(j, "DYTF", jvec(c->DYTF));
    if (upto >= RS_CAM_VV1)
        json_object_set_new(j, "VV1", jvec(c->VV1));
    if (upto >= RS_CAM_VV0)
        json_object_set_new(j, "VV0", jvec(c->VV0));
    return j;
}

/* One object's derivation record, with the substituted equation written
 * out (with every digit: trace_pixel's eq_digits 0). */
static json_t *json_record(const rs_trace_rec *t)
{
    json_t *terms = json_object();
    for (int i = 0; i < t->nterms; i++) {
        const rs_trace_term *m = &t->terms[i];
        const rs_tvec v = {m->v[0], m->v[1], m->v[2]};
        json_object_set_new(terms, m->name, m->dim == 3 ? jvec(v) : jnum(m->v[0]));
    }
    json_t *roots = json_array();
    for (int i = 0; i < t->nroots; i++)
        json_array_append_new(roots, jnum(t->roots[i]));
    json_t *j = json_object();
    json_object_set_new(j, "index", json_integer(t->object));
    json_object_set_new(j, "kind", jstr(t->kind));
    json_object_set_new(j, "method", jstr(t->method));
    json_object_set_new(j, "equation", jstr(t->equation));
    json_object_set_new(j, "substituted", json_string(t->substituted));
    json_t *derive = json_array();
    for (int i = 0; i < t->nderive; i++)
        json_array_append_new(derive, json_string(t->derive[i]));
    json_object_set_new(j, "derivation", derive);
    json_object_set_new(j, "terms", terms);
    json_object_set_new(j, "roots", roots);
    json_object_set_new(j, "chosen", t->chosen >= 0 ? json_integer(t->chosen) : json_null());
    json_object_set_new(j, "why", jstr(t->why));
    json_object_set_new(j, "hit", json_boolean(t->hit));
    json_object_set_new(j, "s", t->hit ? jnum(t->s) : json_null());
    json_object_set_new(j, "point", t->hit ? jvec(t->point) : json_null());
    json_object_set_new(j, "normal", t->hit ? jvec(t->normal) : json_null());
    return j;
}

/* One secondary ray of the pixel: kind, where it starts and goes, what it
 * met; a shadow ray's light and whether it was blocked; a refracted ray's
 * indices and whether total internal reflection made it. */
static json_t *json_secondary(const rs_trace_sec *r)
{
    json_t *j = json_object();
    json_object_set_new(j, "kind", json_string(rs_ray_kind_name(r->kind)));
    json_object_set_new(j, "depth", json_integer(r->depth));
    json_object_set_new(j, "sample", json_integer(r->sample));
    json_object_set_new(j, "from", json_integer(r->from));
    json_object_set_new(j, "origin", jvec(r->origin));
    json_object_set_new(j, "direction", jvec(r->dir));
    json_object_set_new(j, "hit", r->hit >= 0 ? json_integer(r->hit) : json_null());
    json_object_set_new(j, "s", r->hit >= 0 ? jnum(r->s) : json_null());
    if (r->kind == RS_RAY_SHADOW) {
        json_object_set_new(j, "light", json_integer(r->light));
        json_object_set_new(j, "distance", jnum(r->smax));
        json_object_set_new(j, "blocked", json_boolean(r->hit >= 0));
    }
    if (r->kind == RS_RAY_REFRACTION) {
        json_object_set_new(j, "n1", jnum(r->n1));
        json_object_set_new(j, "n2", jnum(r->n2));
        json_object_set_new(j, "total_internal_reflection", json_boolean(r->tir));
    }
    return j;
}

/* The reading in force, as {"errata": [...], "stepping": "..."}. */
static json_t *json_reading(const rs_trace_report *c)
{
    json_t *errata = json_array();
    for (int i = 0; i < 4; i++)
        if (c->reading.errata & (1u << i))
            json_array_append_new(errata, json_string(rs_slip_names[i]));
    return json_pack("{s:o,s:s}", "errata", errata, "stepping", rs_stepping_name(c->reading.stepping));
}

/* trace --camera NAME --json: the scene, the camera step and the vectors
 * built so far. */
static int emit_camera_json(const char *scene, int step, const rs_trace_report *c)
{
    json_t *root = json_object();
    json_object_set_new(root, "scene", json_string(scene));
    json_object_set_new(root, "camera_step", json_string(rs_cam_step_name(step)));
    json_object_set_new(root, "reading", json_reading(c));
    json_object_set_new(root, "camera", json_camera(c, step, 1));
    const int ok = write_json(root);
    json_decref(root);
    return ok;
}

static int emit_json(const pixel_run *p)
{
    const rs_trace_report *st = p->t, *c = p->t;
    json_t *root = json_object();
    json_object_set_new(root, "scene", json_string(p->scene));
    json_object_set_new(root, "pixel", json_pack("[i,i]", p->x, p->y));
    json_object_set_new(root, "reading", json_reading(c));
    json_object_set_new(root, "camera", json_camera(c, RS_CAM_STEPS, 0));
    json_object_set_new(root, "ray",
                        json_pack("{s:o,s:o}", "origin", jvec(c->Po), "V", jvec(st->V)));

    json_t *objects = json_array();
    for (int k = 0; k < st->nobjects; k++)
        json_array_append_new(objects, json_record(&st->objects[k]));
    json_object_set_new(root, "objects", objects);

    if (st->winner >= 0) {
        const rs_trace_rec *w = &st->objects[st->winner];
        json_object_set_new(root, "hit",
                            json_pack("{s:i,s:o,s:o,s:o}", "object", st->winner, "s", jnum(w->s),
                                      "point", jvec(w->point), "normal", jvec(w->normal)));
    } else {
        json_object_set_new(root, "hit", json_null());
    }

    const unsigned r = st->color >> 16 & 255, g = st->color >> 8 & 255, b = st->color & 255;
    char hex[8];
    snprintf(hex, sizeof hex, "#%02x%02x%02x", r, g, b);
    json_object_set_new(root, "color",
                        json_pack("{s:i,s:i,s:i,s:s}", "r", (int)r, "g", (int)g, "b", (int)b,
                                  "hex", hex));
    json_object_set_new(root, "rays",
                        json_pack("{s:I,s:I,s:I,s:I}", "primary", (json_int_t)st->rays.primary,
                                  "shadow", (json_int_t)st->rays.shadow, "reflection",
                                  (json_int_t)st->rays.reflection, "refraction",
                                  (json_int_t)st->rays.refraction));
    json_t *sec = json_array();
    for (int i = 0; i < st->nsec && i < RS_SECONDARY_MAX; i++)
        json_array_append_new(sec, json_secondary(&st->sec[i]));
    json_object_set_new(root, "secondary", sec);
    if (st->nsec > RS_SECONDARY_MAX)
        json_object_set_new(root, "secondary_not_listed", json_integer(st->nsec - RS_SECONDARY_MAX));
    json_object_set_new(root, "tree", rs_trace_tree_json(st->tree));
    json_object_set_new(root, "colour_sum", rs_trace_tree_sum_json(st->tree));

    const int ok = write_json(root);
    json_decref(root);
    return ok;
}

/* ---- text ---------------------------------------------------------------------- */

/* A number as the readable form shows it: a negative zero, which the cross
 * products produce and which means nothing to a reader, becomes 0 (as
 * v + 0 would make it in the core: a zero's hi is the zero, its lo +0). */
static rs_tnum shown(rs_tnum v)
{
    if (v.hi == 0)
        v.hi = 0;
    return v;
}

/* Prints s left-aligned in `width` columns. printf pads by bytes, which
 * misaligns the lecture's − × · ½ (several UTF-8 bytes, one column each). */
static void put_padded(const char *s, int width)
{
    int cols = 0;
    for (const char *p = s; *p; p++)
        cols += ((unsigned char)*p & 0xC0) != 0x80; /* count lead bytes only */
    printf("%s%*s", s, cols < width ? width - cols : 0, "");
}

/* ---- numbers in the reader's language ---------------------------------------
 * The readable form writes numbers as the window does: in Portuguese with the
 * decimal comma and "; " between a vector's components, (−2,59; −2,486; −10,47).
 * The JSON keeps plain ASCII numbers in every language. */

typedef struct numtext {
    char s[48];
} numtext;

static numtext num_g(rs_tnum v, int digits)
{
    numtext t;
    door->num_format(&v, digits, t.s, sizeof t.s);
    rs_lang_localize_number(rs_lang_current(), t.s, sizeof t.s);
    return t;
}

static numtext num(rs_tnum v) { return num_g(shown(v), TEXT_DIGITS); }

typedef struct vectext {
    char s[160];
} vectext;

static vectext vec_g(rs_tvec v, int digits)
{
    vectext t;
    const char *sep = rs_lang_list_sep(rs_lang_current());
    snprintf(t.s, sizeof t.s, "(%s%s%s%s%s)", num_g(shown(v.x), digits).s, sep,
             num_g(shown(v.y), digits).s, sep, num_g(shown(v.z), digits).s);
    return t;
}

static vectext vec(rs_tvec v) { return vec_g(v, TEXT_DIGITS); }

/* The decimal points of the numbers in a text (an expanded equation) in the
 * reader's language: a point between two digits. */
static void localize_text(char *s, size_t n)
{
    const char *d = rs_lang_decimal(rs_lang_current());
    if (strcmp(d, ".") == 0)
        return;
    for (char *p = s; *p; p++)
        if (*p == '.' && p > s && p[-1] >= '0' && p[-1] <= '9' && p[1] >= '0' && p[1] <= '9') {
            char num[64];
            snprintf(num, sizeof num, "0.%c", p[1]);
            rs_lang_localize_number(rs_lang_current(), num, sizeof num);
            const size_t dl = strlen(num) - 2, tail = strlen(p + 1);
            if ((size_t)(p - s) + dl + tail + 1 > n)
                return;
            memmove(p + dl, p + 1, tail + 1);
            memcpy(p, num + 1, dl);
            p += dl - 1;
        }
}

/* The separators of the vectors in a text (a derivation line, whose vectors
 * the core writes "(x, y, z)") in the reader's language: a ", " between a
 * digit and a number (board_minus has given it its minus sign). Done before
 * localize_text gives the decimal commas. */
static void localize_tuples(char *s, size_t n)
{
    const char *sep = rs_lang_list_sep(rs_lang_current());
    const size_t sl = strlen(sep);
    if (strcmp(sep, ", ") == 0)
        return;
    for (char *p = s; *p; p++)
        if (p > s && p[-1] >= '0' && p[-1] <= '9' && p[0] == ',' && p[1] == ' ' &&
            ((p[2] >= '0' && p[2] <= '9') || strncmp(p + 2, "\xE2\x88\x92", 3) == 0)) {
            const size_t tail = strlen(p + 2);
            if ((size_t)(p - s) + sl + tail + 1 > n)
                return;
            memmove(p + sl, p + 2, tail + 1);
            memcpy(p, sep, sl);
            p += sl - 1;
        }
}

/* One line of a table: "  NAME  = FORMULA  = value". The formula is the
 * lecture's (not translated) or a description (translated by the caller). */
static void put_name(const char *name, const char *formula)
{
    printf("  ");
    put_padded(name, 5);
    printf(" = ");
    put_padded(formula, 32);
    printf(" = ");
}

static void put_vec(const char *name, const char *formula, rs_tvec v)
{
    put_name(name, formula);
    printf("%s\n", vec(v).s);
}

static void put_num(const char *name, const char *formula, rs_tnum v)
{
    put_name(name, formula);
    printf("%s\n", num(v).s);
}

/* "  LABEL        ": a record's label, translated, in 13 columns. */
static void put_label(const char *label)
{
    printf("  ");
    put_padded(label[0] ? _(label) : "", 12);
    printf(" ");
}

/* The lecture's data, and the camera built from them up to step `upto`. */
static void text_camera(const rs_trace_report *c, int upto)
{
    const unsigned slips = c->reading.errata;
    printf("\n%s\n", _("The lecture's data"));
    put_vec("Po", _("observer"), c->Po);
    put_vec("Pa", _("target"), c->Pa);
    put_num("alpha", _("viewing angle, degrees"), c->alpha);
    put_name("Tx×Ty", _("physical screen, pixels"));
    printf("%d × %d\n", c->Tx, c->Ty);
    put_vec("UP", _("up"), c->UP);

    if (upto < RS_CAM_VV)
        return;
    printf("\n%s\n", _("The camera"));
    put_vec("VV", "Pa − Po", c->VV);
    if (upto >= RS_CAM_DXTV)
        put_vec("DXTV", "VV × UP / |VV × UP|", c->DXTV);
    if (upto >= RS_CAM_DYTV)
        put_vec("DYTV",
                slips & RS_SLIP_UPSIDE_DOWN ? "DXTV × VV / |DXTV × VV|" : "VV × DXTV / |VV × DXTV|",
                c->DYTV);
    if (upto >= RS_CAM_RX) {
        put_num("W", "2·|VV|·tan(alpha/2)", c->W);
        put_num("H", slips & RS_SLIP_SQUARE_SCREEN ? _("W (width = height)") : "W·Ty/Tx", c->H);
        put_num("RX", "W / Tx", c->RX);
        put_num("RY", "H / Ty", c->RY);
    }
    if (upto >= RS_CAM_DXTF)
        put_vec("DXTF", "DXTV·RX", c->DXTF);
    if (upto >= RS_CAM_DYTF)
        put_vec("DYTF", "DYTV·RY", c->DYTF);
    if (upto >= RS_CAM_VV1)
        put_vec("VV1", "VV − Tx/2·DXTF", c->VV1);
    if (upto >= RS_CAM_VV0)
        put_vec("VV0", "VV1 − Ty/2·DYTF", c->VV0);
}


/* How V was built for this pixel, in the lecture's terms. */
static const char *ray_formula(const rs_reading *r)
{
    if (r->stepping == RS_STEPPING_INCREMENTAL)
        return _("V + DXTF, along row y");
    if (r->stepping == RS_STEPPING_KAHAN)
        return _("V + DXTF, Kahan-compensated, along row y");
    if (r->errata & RS_SLIP_ROW_RESET)
        return _("the printed loop's V(x, y)");
    if (r->errata & RS_SLIP_CORNER_RAYS)
        return "VV0 + x·DXTF + y·DYTF";
    return "VV0 + (x+½)·DXTF + (y+½)·DYTF";
}

/* The substituted equation as the window writes it, for reading: "+ -240"
 * becomes "− 240" and a negative number's "-" the minus sign U+2212; an
 * exponent's "e-11" stays. The JSON keeps plain ASCII numbers. */
static void board_minus(const char *in, char *out, size_t n)
{
    size_t at = 0;
    for (const char *p = in; *p && at + 4 < n; p++) {
        const int start = p == in || p[-1] == ' ' || p[-1] == '(';
        if (p[0] == '+' && p[1] == ' ' && p[2] == '-' && p[3] >= '0' && p[3] <= '9') {
            memcpy(out + at, "\xE2\x88\x92 ", 4);
            at += 4;
            p += 2;
        } else if (p[0] == '-' && start && p[1] >= '0' && p[1] <= '9') {
            memcpy(out + at, "\xE2\x88\x92", 3);
            at += 3;
        } else {
            out[at++] = *p;
        }
    }
    out[at] = '\0';
}

/* One object's record, its substituted equation written with the readable
 * form's digits (trace_pixel's eq_digits TEXT_DIGITS). */
static void text_record(const rs_trace_rec *t)
{
    char shown_eq[4096 + 1024];
    printf("\n");
    printf(_("Object %d: %s (%s)"), t->object, t->kind ? _(t->kind) : "?",
           t->method ? _(t->method) : "?");
    printf("\n");
    put_label(N_("equation"));
    printf("%s\n", t->equation ? t->equation : "");
    for (int i = 0; i < t->nderive; i++) { /* symbolic form = substitution = value */
        board_minus(t->derive[i], shown_eq, sizeof shown_eq);
        localize_tuples(shown_eq, sizeof shown_eq);
        localize_text(shown_eq, sizeof shown_eq);
        put_label(i == 0 ? N_("derivation") : "");
        printf("%s\n", shown_eq);
        if (t->derive_note[i]) {
            put_label("");
            printf("  %s\n", _(t->derive_note[i]));
        }
    }
    board_minus(t->substituted, shown_eq, sizeof shown_eq);
    localize_text(shown_eq, sizeof shown_eq);
    put_label(N_("substituted"));
    printf("%s\n", shown_eq);
    for (int i = 0; i < t->nterms; i++) {
        const rs_trace_term *m = &t->terms[i];
        put_label(i == 0 ? N_("terms") : "");
        const rs_tvec v = {m->v[0], m->v[1], m->v[2]};
        if (m->dim == 3)
            printf("%s = %s\n", m->name, vec(v).s);
        else
            printf("%s = %s\n", m->name, num(m->v[0]).s);
    }
    put_label(N_("roots"));
    if (t->nroots == 0)
        printf("%s", _("none"));
    for (int i = 0; i < t->nroots; i++)
        printf("%ss = %s", i ? rs_lang_list_sep(rs_lang_current()) : "", num(t->roots[i]).s);
    printf("\n");
    put_label(N_("chosen"));
    if (t->chosen >= 0)
        printf("s = %s", num(t->roots[t->chosen]).s);
    else
        printf("%s", _("none"));
    printf("%s%s\n", t->why && t->why[0] ? ": " : "", t->why && t->why[0] ? _(t->why) : "");
    put_label(N_("hit"));
    if (t->hit)
        printf(_("s = %s, P + s·V = %s, normal %s\n"), num(t->s).s, vec(t->point).s,
               vec(t->normal).s);
    else
        printf("%s\n", _("no"));
}

/* The message ctx_id (an RS_C_ context and msgid), id where it has no
 * translation. */
static const char *tr_ctx(const char *ctx_id, const char *id)
{
    const char *t = _(ctx_id);
    return strcmp(t, ctx_id) == 0 ? id : t;
}

/* The switches of the reading that are on, for the "Reading:" line: in
 * English the words --errata takes ("none", "row-reset,square-screen");
 * translated, the status bar's words, the text's two slips apart from its
 * two readings (docs/lecture.md). */
static void reading_words(unsigned bits, char *buf, size_t n)
{
    static const char *const word[4] = {N_("row-reset"), N_("upside-down"), N_("square-screen"),
                                        N_("corner-rays")};
    /* TRANSLATORS: between the switches of the trace's "Reading:" line */
    const char *sep = tr_ctx(RS_C_("reading switches", ","), ",");
    char group[2][100] = {"", ""};
    for (int i = 0; i < 4; i++)
        if (bits & (1u << i)) {
            char *g = group[i >= 2];
            size_t at = strlen(g);
            snprintf(g + at, sizeof group[0] - at, "%s%s", at ? sep : "", _(word[i]));
        }
    if (!group[0][0] && !group[1][0])
        snprintf(buf, n, "%s", tr_ctx(RS_C_("reading switches", "errata none"), "errata none"));
    else if (!group[1][0])
        snprintf(buf, n, tr_ctx(RS_C_("the text's slips", "errata %s"), "errata %s"), group[0]);
    else if (!group[0][0])
        snprintf(buf, n, tr_ctx(RS_C_("the text's readings", "errata %s"), "errata %s"), group[1]);
    else
        snprintf(buf, n, _("errata %s,%s"), group[0], group[1]);
}

/* trace --camera NAME: the scene, its reading, and the camera built so far. */
static int emit_camera_text(const char *scene, int step, const rs_trace_report *c)
{
    char slips[256];
    reading_words(c->reading.errata, slips, sizeof slips);
    printf(_("Camera of %s, built up to %s\n"), scene, rs_cam_step_name(step));
    printf(_("Reading: %s; stepping %s\n"), slips, _(rs_stepping_name(c->reading.stepping)));
    text_camera(c, step);
    return fflush(stdout) == 0;
}

static int emit_text(const pixel_run *p)
{
    const rs_trace_report *st = p->t, *c = p->t;
    char slips[256];
    reading_words(c->reading.errata, slips, sizeof slips);
    printf(_("Pixel (x, y) = (%d, %d) of %s\n"), p->x, p->y, p->scene);
    printf(_("Reading: %s; stepping %s; formula %s\n"), slips,
           _(rs_stepping_name(c->reading.stepping)), _(rs_formula_name(st->formula)));
    text_camera(c, RS_CAM_STEPS);

    printf("\n%s  P + s·V\n", _("The ray"));
    put_vec("P", "Po", c->Po);
    put_vec("V", ray_formula(&c->reading), st->V);

    for (int k = 0; k < st->nobjects; k++)
        text_record(&st->objects[k]);

    printf("\n%s\n", _("Result"));
    if (st->winner >= 0) {
        const rs_trace_rec *w = &st->objects[st->winner];
        put_label(N_("nearest"));
        printf(_("object %d (%s), s = %s\n"), st->winner, w->kind ? _(w->kind) : "?",
               num(w->s).s);
        put_label(N_("point"));
        printf("%s\n", vec(w->point).s);
        put_label(N_("normal"));
        printf("%s\n", vec(w->normal).s);
    } else {
        put_label(N_("nearest"));
        printf("%s\n", _("none: the background"));
    }
    const unsigned cor = (unsigned)st->color;
    put_label("cor");
    printf("#%06x = (%u%s%u%s%u)\n", cor, cor >> 16 & 255, rs_lang_list_sep(rs_lang_current()),
           cor >> 8 & 255, rs_lang_list_sep(rs_lang_current()), cor & 255);
    put_label(N_("rays"));
    const rs_ray_counts *n = &st->rays;
    printf(rs_ntr("%llu primary", "%llu primary", n->primary), n->primary);
    printf(rs_ntr(", %llu shadow", ", %llu shadow", n->shadow), n->shadow);
    printf(rs_ntr(", %llu reflection", ", %llu reflection", n->reflection), n->reflection);
    printf(rs_ntr(", %llu refraction", ", %llu refraction", n->refraction), n->refraction);
    putchar('\n');
    /* each secondary ray, indented by its depth */
    for (int i = 0; i < st->nsec && i < RS_SECONDARY_MAX; i++) {
        const rs_trace_sec *r = &st->sec[i];
        printf("  %*s", 2 * r->depth, "");
        put_padded(_(rs_ray_kind_name(r->kind)), 10);
        printf(_(" from object %d, direction %s"), r->from, vec_g(r->dir, 6).s);
        if (r->kind == RS_RAY_SHADOW)
            printf(_(" to light %d: %s"), r->light, r->hit >= 0 ? _("blocked") : _("lit"));
        else if (r->hit >= 0)
            printf(_(": hits object %d at s = %s"), r->hit, num_g(shown(r->s), 6).s);
        else
            printf("%s", _(": misses"));
        if (r->kind == RS_RAY_REFRACTION) {
            if (r->tir)
                printf(_(" (total internal reflection, n1 = %s, n2 = %s)"), num_g(shown(r->n1), 4).s,
                       num_g(shown(r->n2), 4).s);
            else
                printf(" (n1 = %s, n2 = %s)", num_g(shown(r->n1), 4).s, num_g(shown(r->n2), 4).s);
        }
        putchar('\n');
    }
    rs_trace_tree_text(st->tree);
    return fflush(stdout) == 0;
}

/* ---- the command ------------------------------------------------------------- */

/* Prints the scene's warnings, as the parser gave them. */
static void report_warnings(const rs_core *core)
{
    const rs_core_state *s = door->state(core);
    for (int i = 0; i < s->nwarnings && i < RS_CORE_WARNINGS; i++) {
        rs_error w;
        door->warning(core, i, &w);
        rs_report_warning(s->file, &w);
    }
    rs_report_more_warnings(s->file, s->nwarnings - RS_CORE_WARNINGS);
}

int rs_cmd_trace(int argc, char **argv)
{
    trace_args a = {rs_options_default(), NULL, NULL, 0, 0, 0, -1};
    if (!parse_args(argc, argv, &a))
        return RS_EXIT_INPUT;

    door = rs_door_for(&a.o);
    if (!door)
        return RS_EXIT_INPUT;
    rs_error e;
    const rs_core_source src = {a.scene, NULL, 0, NULL};
    rs_core *core = door->load(&src, &e);
    if (!core) {
        rs_report_scene_error(&e, a.scene);
        return RS_EXIT_INPUT;
    }
    report_warnings(core);
    rs_status status = door->build(core, a.o.reading, a.o.formula, &e);
    if (status != RS_OK) {
        door->close(core);
        if (status == RS_ERR_NOMEM) {
            rs_report_error(&e);
            return RS_EXIT_IO;
        }
        rs_report_scene_error(&e, a.scene);
        return RS_EXIT_INPUT;
    }
    const int Tx = door->state(core)->Tx, Ty = door->state(core)->Ty;
    if (a.camera < 0 && (a.x < 0 || a.x >= Tx || a.y < 0 || a.y >= Ty)) {
        rs_report("--pixel %s: outside the %d×%d screen of %s (x in 0..%d, y in 0..%d)", a.pixel,
                  Tx, Ty, a.scene, Tx - 1, Ty - 1);
        door->close(core);
        return RS_EXIT_INPUT;
    }

    rs_trace_report t;
    if (door->trace_pixel(core, a.x, a.y, a.json ? FULL_DIGITS : TEXT_DIGITS, &t, &e) != RS_OK) {
        rs_report_error(&e);
        door->close(core);
        return RS_EXIT_IO;
    }
    wide_numbers = t.digits > JSON_DIGITS;
    pixel_run p = {a.scene, a.x, a.y, &t};
    int ok = a.camera >= 0 ? (a.json ? emit_camera_json(a.scene, a.camera, &t)
                                     : emit_camera_text(a.scene, a.camera, &t))
                           : a.json ? emit_json(&p) : emit_text(&p);
    door->trace_free(&t);
    door->close(core);
    if (!ok || fflush(stdout) != 0) {
        rs_report("trace: cannot write the trace to standard output");
        return RS_EXIT_IO;
    }
    return RS_EXIT_OK;
}
