/*
 * test_state.c — a state's text (base/state.h) and its place in a figure
 * (base/state_embed.h): random states read back exactly from both forms;
 * the defaults are the window's view's; the hash is FNV-1a's published
 * values; the PNG chunk's CRC is the one zlib computes; the scene path
 * rule.
 */
#include <criterion/criterion.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/state.h"
#include "base/state_embed.h"
#include "draw/view.h"

static rs_state a, b;
static char text[3 * RS_STATE_MAX];

/* A random state, every field within its range. */
static void random_state(rs_state *s, unsigned seed)
{
    srand(seed);
    rs_state_init(s);
    snprintf(s->scene, sizeof s->scene, "dir %u/é;=%%.scene", seed);
    s->hash = ((uint64_t)rand() << 33) ^ (uint64_t)rand();
    s->errata = (unsigned)rand() % 16;
    s->stepping = rand() % 3;
    s->formula = rand() % 2;
    s->precision = rand() % 4;
    s->step = rand();
    s->stop = rand() % 8;
    s->mark = rand() % 2 ? -1 : rand();
    s->settings.npixel = rand() % 5;
    for (int i = 0; i < s->settings.npixel; i++)
        s->settings.pixel[i].x = rand() % 640, s->settings.pixel[i].y = rand() % 480;
    s->settings.hit_mask = (unsigned long long)rand() << 20;
    s->settings.on_nan = rand() % 2;
    s->settings.speed = 1 + rand() % 1000 / 7.0;
    s->width = 64 + rand() % 2000;
    s->theme = rand() % 2;
    s->lang = rand() % 2;
    s->font_scale = 0.5 + rand() / (double)RAND_MAX * 2.5;
    s->zoom = 1 + rand() / (double)RAND_MAX * 63;
    s->yaw = (rand() / (double)RAND_MAX - 0.5) * 12;
    s->pitch = (rand() / (double)RAND_MAX - 0.5) * 3;
    s->distance = 0.25 + rand() / (double)RAND_MAX * 15;
    s->pan_x = rand() % 3 ? -1 : rand() / (double)RAND_MAX * 640;
    s->maximized = rand() % 5 - 1;
    s->preset = rand() % 3;
    s->eq_scroll = rand() % 200 - 100.25;
    s->show_boxes = rand() % 2;
    s->has_text = rand() % 2;
    s->text_len = s->has_text ? (size_t)snprintf(s->text, sizeof s->text, "screen 4 3\n# %u ; = %% \"x\"\n", seed) : 0;
}

/* Equal in every field the text holds. */
static int same(const rs_state *x, const rs_state *y, int with_text)
{
    const rs_dbg_settings *p = &x->settings, *q = &y->settings;
    return strcmp(x->scene, y->scene) == 0 && x->hash == y->hash && x->errata == y->errata &&
           x->stepping == y->stepping && x->formula == y->formula && x->precision == y->precision &&
           x->step == y->step && x->camera == y->camera && x->stop == y->stop && x->mark == y->mark &&
           p->npixel == q->npixel && memcmp(p->pixel, q->pixel, sizeof p->pixel[0] * (size_t)p->npixel) == 0 &&
           p->hit_mask == q->hit_mask && p->on_nan == q->on_nan && p->on_edge == q->on_edge &&
           p->speed == q->speed && p->animate == q->animate && x->width == y->width && x->height == y->height &&
           x->theme == y->theme && x->lang == y->lang && x->font_scale == y->font_scale && x->zoom == y->zoom &&
           x->pan_x == y->pan_x && x->pan_y == y->pan_y && x->yaw == y->yaw && x->pitch == y->pitch &&
           x->distance == y->distance && x->preset == y->preset && x->maximized == y->maximized &&
           x->eq_scroll == y->eq_scroll && x->show_boxes == y->show_boxes &&
           (!with_text || (x->has_text == y->has_text && x->text_len == y->text_len &&
                           memcmp(x->text, y->text, x->text_len) == 0));
}

Test(state, random_states_read_back_exactly_from_every_form)
{
    for (unsigned seed = 1; seed <= 500; seed++) {
        random_state(&a, seed);
        for (int f = RS_STATE_LINE; f <= RS_STATE_FILE; f++) {
            rs_error e;
            const size_t n = rs_state_write(&a, (rs_state_form)f, text, sizeof text);
            cr_assert_lt(n, sizeof text);
            cr_assert_eq(rs_state_parse(&b, text, n, "t.raystep", &e), RS_OK, "seed %u form %d: %s\n%s", seed, f,
                         e.msg, text);
            cr_assert(same(&a, &b, f != RS_STATE_LINE), "seed %u form %d:\n%s", seed, f, text);
            /* the line form is one line, plain ASCII, with no character a PNG, SVG or PDF escapes */
            if (f != RS_STATE_FILE)
                for (size_t i = 0; i < n; i++)
                    cr_assert(text[i] > 0x20 && text[i] < 0x7F && !strchr("<>&()\\\"' ", text[i]),
                              "seed %u: byte %zu is %#x", seed, i, (unsigned)(unsigned char)text[i]);
        }
    }
}

Test(state, defaults_are_the_window_views)
{
    rs_view v;
    rs_view_init(&v);
    rs_state_init(&a);
    cr_assert(a.yaw == v.yaw && a.pitch == v.pitch && a.distance == v.distance && a.zoom == v.zoom &&
              a.font_scale == v.font_scale && a.maximized == v.maximized && a.theme == (int)v.theme &&
              a.pan_x == v.pan_x && a.preset == (int)v.preset);
}

/* FNV-1a 64's test vectors (Fowler, Noll, Vo: "" and "a", "foobar"). */
Test(state, hash_is_fnv1a_64)
{
    cr_assert_eq(rs_state_hash("", 0), 0xcbf29ce484222325ull);
    cr_assert_eq(rs_state_hash("a", 1), 0xaf63dc4c8601ec8cull);
    cr_assert_eq(rs_state_hash("foobar", 6), 0x85944171f73967e8ull);
}

/* The CRC of the chunk type "IEND" with no data is 0xAE426082, as every
 * PNG file's last eight bytes show. */
Test(state, png_chunk_crc_and_round_trip)
{
    cr_assert_eq(rs_state_crc32((const unsigned char *)"IEND", 4), 0xAE426082u);
    static const unsigned char png[] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n', 0, 0, 0, 13, 'I', 'H', 'D', 'R',
                                        0, 0, 0, 1, 0, 0, 0, 1, 8, 2, 0, 0, 0, 0x90, 0x77, 0x53, 0xDE,
                                        0, 0, 0, 0, 'I', 'E', 'N', 'D', 0xAE, 0x42, 0x60, 0x82};
    size_t n;
    unsigned char *with = rs_state_png_insert(png, sizeof png, "raystep=1;step=4", &n);
    cr_assert_not_null(with);
    cr_assert_eq(n, sizeof png + 12 + sizeof "raystep-state" + 16);
    char out[64];
    cr_assert_eq(rs_state_find(with, n, out, sizeof out), 16);
    cr_assert_str_eq(out, "raystep=1;step=4");
    /* the chunk's CRC covers its type and data */
    const unsigned char *c = with + 33;
    const size_t len = (size_t)c[3];
    const uint32_t crc = (uint32_t)c[8 + len] << 24 | (uint32_t)c[9 + len] << 16 | (uint32_t)c[10 + len] << 8 | c[11 + len];
    cr_assert_eq(crc, rs_state_crc32(c + 4, 4 + len));
    /* cut short, the chunk that runs past the end is not read */
    cr_assert_eq(rs_state_find(with, 50, out, sizeof out), 0);
    cr_assert_eq(rs_state_find(with, n, out, 8), -1);
    free(with);
}

Test(state, svg_metadata_round_trip)
{
    const char *svg = "<?xml version=\"1.0\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"4\">\n<g/></svg>\n";
    size_t n;
    unsigned char *with = rs_state_svg_insert((const unsigned char *)svg, strlen(svg), "raystep=1;step=9", &n);
    cr_assert_not_null(with);
    char out[64];
    cr_assert_eq(rs_state_find(with, n, out, sizeof out), 16);
    cr_assert_str_eq(out, "raystep=1;step=9");
    free(with);
}

static rs_status path_of(const char *scene, const char *dir, char *out)
{
    rs_state_init(&a);
    snprintf(a.scene, sizeof a.scene, "%s", scene);
    rs_error e;
    return rs_state_scene_path(&a, "s.raystep", dir, out, 4096, &e);
}

Test(state, scene_path_rule)
{
    char out[4096];
    cr_assert_eq(path_of("a/b.scene", "x/", out), RS_OK);
    cr_assert_str_eq(out, "x/a/b.scene");
    cr_assert_eq(path_of("/abs/b.scene", "x/", out), RS_OK);
    cr_assert_str_eq(out, "/abs/b.scene");
    cr_assert_eq(path_of("a/../b.scene", "x/", out), RS_ERR_PARSE);
    cr_assert_eq(path_of("../b.scene", "", out), RS_ERR_PARSE);
    cr_assert_eq(path_of("a/..b.scene", "x/", out), RS_OK); /* a name that begins with two dots is a name */
    cr_assert_eq(path_of("a/b.txt", "x/", out), RS_ERR_PARSE);
    cr_assert_eq(path_of(".scene", "x/", out), RS_ERR_PARSE);
}
