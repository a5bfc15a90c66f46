/*
 * test_packet.c — the packets (src/core/fast/packet.h) draw the stepper's picture
 * bit for bit: the benchmark scenes at small sizes whose widths the packet
 * width does not divide (rows of one pixel too), in every reading; scenes
 * of ties, tangents, an observer on and inside a sphere, the checker's
 * boundaries and shadow edges; the lane loops against the per-ray engine
 * on random rays; and the 8-bit packing against pow. Built in double (the
 * suite's precision) and in float (Makefile: HARD_BIN).
 */
#include <criterion/criterion.h>
#include <stdio.h>
#include <string.h>

#include "core/fast/packet.h"
#include "core/render.h"
#include "core/shade.h"
#include "core/stepper.h"

static rs_scene scene;

static void unload(void) { rs_scene_free(&scene); }

TestSuite(packet, .fini = unload);

/* The readings a frame is checked in: fixed, each slip, each stepping. */
static rs_reading readings(int i)
{
    static const rs_reading r[] = {
        {0, RS_STEPPING_DIRECT},
        {0, RS_STEPPING_INCREMENTAL},
        {0, RS_STEPPING_KAHAN},
        {RS_SLIP_ROW_RESET, RS_STEPPING_INCREMENTAL},
        {RS_SLIP_ROW_RESET, RS_STEPPING_DIRECT},
        {RS_SLIP_UPSIDE_DOWN, RS_STEPPING_DIRECT},
        {RS_SLIP_SQUARE_SCREEN, RS_STEPPING_DIRECT},
        {RS_SLIP_CORNER_RAYS, RS_STEPPING_KAHAN},
        {RS_SLIP_ALL, RS_STEPPING_INCREMENTAL},
    };
    return r[i];
}
#define NREADINGS 9

/* The scene at Tx × Ty, rendered at full speed on three threads (rows
 * finish out of order) and stepped through, compared pixel by pixel and
 * ray count by ray count. Returns the pixels that differ. */
static int check(int Tx, int Ty, rs_reading r, const char *what)
{
    scene.camera.Tx = Tx;
    scene.camera.Ty = Ty;
    rs_camera c;
    rs_image im;
    rs_error e;
    cr_assert_eq(rs_scene_camera(&scene, r, &c, &e), RS_OK, "%s", e.msg);
#if !defined(RS_REAL_LONG) && !defined(RS_REAL_QUAD)
    cr_assert(rs_packet_serves(&scene, scene.accel, &c, RS_FORMULA_STABLE),
              "%s is drawn in packets", what);
#endif
    cr_assert_eq(rs_image_init(&im, Tx, Ty, &e), RS_OK);
    rs_ray_counts n = {0, 0, 0, 0};
    const rs_render_opts o = {3, NULL, NULL, 1}; /* every thread, however small the frame */
    cr_assert_eq(rs_render_with(&scene, &c, RS_FORMULA_STABLE, &im, &n, &o), RS_OK);
    rs_stepper st;
    cr_assert_eq(rs_stepper_init(&st, &scene, r, RS_FORMULA_STABLE, &e), RS_OK, "%s", e.msg);
    while (rs_stepper_step(&st))
        ;
    int diff = 0, first = -1;
    for (int i = 0; i < Tx * Ty; i++)
        if (im.px[i] != st.image.px[i]) {
            diff++;
            if (first < 0)
                first = i;
        }
    char slips[64];
    rs_errata_format(r.errata, slips, sizeof slips);
    cr_expect_eq(diff, 0, "%s %d×%d, %s, %s: %d pixels differ, first (%d, %d): %06x against %06x",
                 what, Tx, Ty, slips, rs_stepping_name(r.stepping), diff,
                 first < 0 ? 0 : first % Tx, first < 0 ? 0 : first / Tx,
                 first < 0 ? 0 : im.px[first], first < 0 ? 0 : st.image.px[first]);
    cr_expect(n.primary == st.counts.primary && n.shadow == st.counts.shadow,
              "%s %d×%d: rays %llu/%llu primary, %llu/%llu shadow", what, Tx, Ty, n.primary,
              st.counts.primary, n.shadow, st.counts.shadow);
    rs_stepper_free(&st);
    rs_image_free(&im);
    return diff;
}

static void load_file(const char *path)
{
    rs_error e;
    rs_scene_free(&scene);
    memset(&scene, 0, sizeof scene);
    cr_assert_eq(rs_scene_load(&scene, path, &e), RS_OK, "%s:%d: %s", e.file, e.line, e.msg);
}

static void load_text(const char *text)
{
    rs_error e;
    rs_scene_free(&scene);
    memset(&scene, 0, sizeof scene);
    cr_assert_eq(rs_scene_parse(&scene, text, strlen(text), "packet.scene", &e), RS_OK,
                 "%d:%d: %s", e.line, e.col, e.msg);
}

/* Sizes: widths below, at, between and above packet widths, and rows and
 * columns of one pixel. */
static const int sizes[][2] = {{37, 13}, {1, 7}, {9, 1}, {16, 3}, {17, 2}, {33, 9}, {70, 3}};
#define NSIZES 7

static void check_file(const char *path)
{
    load_file(path);
    for (int i = 0; i < NSIZES; i++)
        check(sizes[i][0], sizes[i][1], readings(i % NREADINGS), path);
    for (int i = 0; i < NREADINGS; i++)
        check(29, 11, readings(i), path);
}

Test(packet, benchmark_scene_equals_the_stepper) { check_file("scenes/bench-spheres.scene"); }
Test(packet, lit_lecture_scene_equals_the_stepper) { check_file("scenes/bench-1080.scene"); }
Test(packet, flat_lecture_scene_equals_the_stepper) { check_file("scenes/lecture.scene"); }
Test(packet, wall_of_256_spheres_equals_the_stepper)
{
    load_file("scenes/bench-256.scene");
    check(37, 13, readings(0), "bench-256");
    check(17, 5, readings(8), "bench-256");
}

/* Ties (twin spheres: the lower index wins), the observer on a sphere's
 * surface (it lies behind, its roots 0 and negative), a plane through the observer (every s is 0)
 * and one the rays run along, a checkered floor met at its squares' edges
 * (y = −4, side 2, as the benchmark) and lights whose shadows fall across
 * it, one inside a sphere and one level with the floor. */
#define EDGES                                                                                   \
    "observer 0 1 4\ntarget 0 0 0\nangle 70\nscreen 40 30\nup 0 1 0\n"                         \
    "background 0.2 0.3 0.4\nambient 0.15\n"                                                   \
    "sphere center 0 0 0 radius 1 color 0.9 0.5 0.1\n"                                         \
    "sphere center 0 0 0 radius 1 color 0.1 0.5 0.9\n"                                         \
    "sphere center 0 1 5 radius 1 color 0.3 0.9 0.3\n"                                         \
    "sphere center 1.5 -0.5 0.5 radius 0.5 color 0.6 0.2 0.7\n"                                \
    "sphere center -1.2 0 0 radius 0.2 color 1 1 1\n"                                          \
    "plane point 0 -4 0 normal 0 1 0 color 0.6 0.6 0.6 checker 0.2 0.2 0.2 square 2\n"         \
    "plane point 0 1 4 normal 1 0 0 color 0.5 0.1 0.1\n"                                       \
    "plane point 0 0 -6 normal 0 0 1 color 0.4 0.4 0.6 checker 0.9 0.9 0.9 square 0.3\n"

Test(packet, edge_cases_flat_equal_the_stepper)
{
    load_text(EDGES);
    for (int i = 0; i < NREADINGS; i++)
        check(23, 7, readings(i), "edges, flat");
}

Test(packet, edge_cases_lit_and_shadowed_equal_the_stepper)
{
    load_text(EDGES "effects lambert shadows\n"
                    "light position 3 5 2 color 1 1 1\n"
                    "light position 0 0 0 color 0.5 0.5 0.5\n"
                    "light position 8 -4 1 color 0.3 0.6 0.2\n");
    for (int i = 0; i < NREADINGS; i++)
        check(23, 7, readings(i), "edges, lambert shadows");
    load_text(EDGES "effects lambert\nlight position 3 5 2 color 1 1 1\n");
    check(41, 9, readings(0), "edges, lambert");
}

/* A camera inside the big sphere looking out past the small ones: every
 * ray starts inside one sphere (the far root) and grazes the others. */
Test(packet, from_inside_a_sphere_equals_the_stepper)
{
    load_text("observer 0 0 0\ntarget 0 0 -1\nangle 120\nscreen 30 20\nup 0 1 0\n"
              "effects lambert shadows\nambient 0\n"
              "sphere center 0 0 0 radius 10 color 0.5 0.5 0.5\n"
              "sphere center 0 0 -3 radius 1 color 0.9 0.1 0.1\n"
              "sphere center 2 0 -3 radius 1 color 0.1 0.9 0.1\n"
              "plane point 0 -1 0 normal 0 1 0 color 0.7 0.7 0.7 checker 0.3 0.3 0.3\n"
              "light position 0 5 -3 color 1 1 1\n");
    for (int i = 0; i < NREADINGS; i++)
        check(30, 20, readings(i), "inside");
}

/* ---- the lane loops against the per-ray engine ---------------------------------- */

static unsigned long long seed = 99;
static real uniform(real lo, real hi)
{
    seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
    return lo + (hi - lo) * (real)(seed >> 11) / (real)(1ULL << 53);
}

#if !defined(RS_REAL_LONG) && !defined(RS_REAL_QUAD)
/* Lane l of p: the ray P + s·L. */
static void put_ray(rs_packet *p, int l, vec3 P, vec3 L)
{
    p->px[l] = P.x;
    p->py[l] = P.y;
    p->pz[l] = P.z;
    p->vx[l] = L.x;
    p->vy[l] = L.y;
    p->vz[l] = L.z;
}

/* 120 spheres (twins among them) and two planes; packets of rays from Po
 * in random directions, and shadow packets from random points to random
 * distances, some starting on a sphere's surface. */
Test(packet, lanes_answer_as_the_per_ray_engine)
{
    char text[16384];
    int at = snprintf(text, sizeof text,
                      "observer 0 0 12\ntarget 0 0 0\nangle 60\nscreen 8 8\nup 0 1 0\n");
    for (int i = 0; i < 120; i++) {
        const real x = uniform(-6, 6), y = uniform(-6, 6), z = uniform(-6, 6), r = uniform(0.1, 1.5);
        for (int twin = 0; twin < 1 + (i % 10 == 3); twin++)
            at += snprintf(text + at, sizeof text - (size_t)at,
                           "sphere center %.17g %.17g %.17g radius %.17g color 1 1 1\n",
                           (double)x, (double)y, (double)z, (double)r);
    }
    snprintf(text + at, sizeof text - (size_t)at,
             "plane point 0 -7 0 normal 0 1 0 color 1 1 1\nplane point 0 0 -8 normal 0.1 0.2 1 color 1 1 1\n");
    load_text(text);
    rs_camera c;
    rs_error e;
    cr_assert_eq(rs_scene_camera(&scene, rs_reading_fixed(), &c, &e), RS_OK, "%s", e.msg);
    rs_packet_frame F;
    cr_assert_eq(rs_packet_prepare(&F, &scene, scene.accel, &c), RS_OK);
    int all[RS_BVH_MIN];
    for (int i = 0; i < F.nsph; i++)
        all[i] = i;
    int hits = 0, blocked = 0;
    for (int t = 0; t < 400; t++) {
        rs_packet p;
        real bs[RS_PW], dist[RS_PW];
        int best[RS_PW];
        rs_lane_bool on[RS_PW], bl[RS_PW];
        /* a packet of neighbouring directions, as a row's */
        const real dx = uniform(-1, 1), dy = uniform(-1, 1), step = uniform(0, (real)0.02);
        for (int l = 0; l < RS_PW; l++) {
            p.px[l] = c.d.Po.x;
            p.py[l] = c.d.Po.y;
            p.pz[l] = c.d.Po.z;
            p.vx[l] = dx + step * (real)l;
            p.vy[l] = dy;
            p.vz[l] = -1;
        }
        cr_assert(rs_packet_nearest(&F, &p, all, F.nsph, best, bs));
        for (int l = 0; l < RS_PW; l++) {
            rs_hit h;
            const int k = rs_accel_nearest(scene.accel, &scene, c.d.Po, v3(p.vx[l], p.vy[l], p.vz[l]),
                                           RS_S_EYE, RS_FORMULA_STABLE, &h);
            cr_assert_eq(best[l], k, "packet %d lane %d: object %d, per ray %d", t, l, best[l], k);
            if (k >= 0)
                cr_assert(bs[l] == h.s, "packet %d lane %d: s differs", t, l);
            hits += k >= 0;
        }
        /* shadow rays: from points near and on surfaces, towards random points */
        for (int l = 0; l < RS_PW; l++) {
            const rs_object *o = &scene.objects[(t * RS_PW + l) % 120];
            vec3 P = v3(uniform(-7, 7), uniform(-7, 7), uniform(-7, 7));
            if (l % 3 == 0) /* on the surface, as a hit point is */
                P = v3_add(o->u.sphere.center, v3_scale(v3_norm(v3(uniform(-1, 1), uniform(-1, 1), 1)),
                                                         o->u.sphere.radius));
            const vec3 L = v3_norm(v3(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)));
            put_ray(&p, l, P, L);
            dist[l] = uniform(0, 20);
            on[l] = l % 5 != 4;
        }
        int list[RS_BVH_MIN], nlist = F.nsph;
        memcpy(list, all, sizeof list);
        if (t % 2) {
            /* or, as a row's are, from neighbouring points to one light,
             * which asks only the spheres round their cone */
            const vec3 P0 = v3(uniform(-7, 7), uniform(-7, 7), uniform(-7, 7));
            const vec3 u = v3_scale(v3_norm(v3(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1))),
                                    uniform((real)0.001, (real)0.1));
            const vec3 Q = v3(uniform(-12, 12), uniform(-12, 12), uniform(-12, 12));
            for (int l = 0; l < RS_PW; l++) {
                const vec3 P = v3_add(P0, v3_scale(u, (real)l));
                const vec3 d = v3_sub(Q, P);
                const vec3 L = v3_norm(d);
                put_ray(&p, l, P, L);
                dist[l] = v3_len(d);
            }
            nlist = rs_packet_shadow_spheres(&F, Q, &p, dist, on, list);
        }
        rs_packet_blocked(&F, &p, dist, on, list, nlist, bl);
        for (int l = 0; l < RS_PW; l++) {
            const int want = on[l] && rs_accel_blocked(scene.accel, &scene, v3(p.px[l], p.py[l], p.pz[l]),
                                                       v3(p.vx[l], p.vy[l], p.vz[l]), dist[l],
                                                       RS_FORMULA_STABLE);
            cr_assert_eq(bl[l], (rs_lane_bool)want, "shadow packet %d lane %d: %d, per ray %d", t, l, (int)bl[l], want);
            blocked += want;
        }
    }
    cr_expect_gt(hits, 400, "the rays meet objects (%d hits)", hits);
    cr_expect_gt(blocked, 200, "the shadow rays are blocked often (%d)", blocked);
    rs_packet_release(&F);
}
#endif

/* ---- 8-bit sRGB ---------------------------------------------------------------- */

/* The floating-point number next to t towards `toward`, in any precision
 * (tgmath's nextafter has no __float128): the step that still moves t. */
static real neighbour(real t, real toward)
{
    const real s = toward > t ? 1 : -1;
    real d = r_fabs(t) * RS_REAL_EPS;
    while (t + s * (d / 2) != t)
        d /= 2;
    return t + s * d;
}

Test(packet, packing_is_pow_exactly)
{
    load_text("observer 0 0 1\ntarget 0 0 0\nangle 60\nscreen 4 4\nup 0 1 0\n");
    const rs_accel *A = scene.accel;
    real v[3][RS_PW];
    int n = 0;
    const real specials[] = {0, -0.0, -1, 1, 2, (real)NAN, (real)INFINITY, -(real)INFINITY,
                             RS_REAL_EPS, 1 - RS_REAL_EPS};
    for (int i = 1; i < 256 + 10 + 200; i++) {
        real x;
        if (i < 256) /* each threshold and its neighbours */
            x = (i % 3 == 0 ? A->srgb8[i] : i % 3 == 1 ? neighbour(A->srgb8[i], 0)
                                                       : neighbour(A->srgb8[i], 1));
        else if (i < 266)
            x = specials[i - 256];
        else
            x = uniform(-(real)0.1, (real)1.1);
        v[n % 3][n / 3 % RS_PW] = x;
        if (++n == 3 * RS_PW) {
            uint32_t out[RS_PW];
            rs_packet_pack(A, v[0], v[1], v[2], out);
            for (int l = 0; l < RS_PW; l++) {
                const uint32_t want = rs_color_pack_linear((rs_color){v[0][l], v[1][l], v[2][l]});
                cr_assert_eq(out[l], want, "(%g, %g, %g): %06x, pow %06x", (double)v[0][l],
                             (double)v[1][l], (double)v[2][l], out[l], want);
            }
            n = 0;
        }
    }
}

/* rs_packet_pack trusts its single-precision y ≈ 255·enc(v) + ½ when y is
 * at least 2·10⁻³ from a whole number: that holds only if y is never off by
 * as much. Every 7th float of (0.0031308, 1), about 10 million, against
 * pow in double: the error stays below 4·10⁻⁴, five times inside. */
/* y's error over every 7th float of the power's range, by one way. */
static double srgb_y_worst(int table, float *at)
{
    float x[3 * RS_PW], y[3 * RS_PW];
    for (int l = 0; l < 3 * RS_PW; l++)
        x[l] = 0.5f; /* the lanes past a last, short batch */
    double worst = 0;
    int n = 0;
    for (float f = nextafterf(0.0031308f, 1); f < 1; f = nextafterf(f, 2)) {
        for (int k = 0; k < 6 && f < 1; k++)
            f = nextafterf(f, 2);
        if (!(f < 1))
            break;
        x[n++] = f;
        if (n == 3 * RS_PW || !(nextafterf(f, 2) < 1)) {
            if (!rs_packet_srgb_y(x, y, table))
                return -1;
            for (int l = 0; l < n; l++) {
                const double want = 255 * (1.055 * pow((double)x[l], 1 / 2.4) - 0.055) + 0.5;
                const double err = fabs((double)y[l] - want);
                if (err > worst)
                    worst = err, *at = x[l];
            }
            n = 0;
        }
    }
    return worst;
}

Test(packet, srgb_y_is_within_its_margin)
{
    float at = 0;
    const double poly = srgb_y_worst(0, &at);
    cr_assert_lt(poly, 4e-4, "polynomials: y off by %g at v = %.9g", poly, (double)at);
    const double table = srgb_y_worst(1, &at);
    if (table < 0)
        cr_log_info("no AVX-512 here: the table's y is not checked");
    else
        cr_assert_lt(table, 4e-4, "table: y off by %g at v = %.9g", table, (double)at);
}

/* Dense values across the power's range, a packet at a time, against
 * rs_color_pack_linear: the lanes near a step take the thresholds. */
Test(packet, packing_matches_pow_across_the_range)
{
    load_text("observer 0 0 1\ntarget 0 0 0\nangle 60\nscreen 4 4\nup 0 1 0\n");
    const rs_accel *A = scene.accel;
    real v[3][RS_PW];
    int unequal = 0;
    for (int i = 0; i < 200000; i++) {
        for (int ch = 0; ch < 3; ch++)
            for (int l = 0; l < RS_PW; l++)
                v[ch][l] = (real)pow(10.0, uniform(-3, 0)); /* log-uniform, 0.001 .. 1 */
        uint32_t out[RS_PW];
        rs_packet_pack(A, v[0], v[1], v[2], out);
        for (int l = 0; l < RS_PW; l++)
            unequal += out[l] != rs_color_pack_linear((rs_color){v[0][l], v[1][l], v[2][l]});
    }
    cr_assert_eq(unequal, 0, "%d of 6.4 million pixels differ from pow", unequal);
}

/* 80 spheres of radius 0.1 to 0.5 over a 12-unit field, seen from (0, 0, 12)
 * on a screen of Tx × Ty. */
static void load_field(int Tx, int Ty)
{
    char text[16384];
    int at = snprintf(text, sizeof text,
                      "observer 0 0 12\ntarget 0 0 0\nangle 60\nscreen %d %d\nup 0 1 0\n", Tx, Ty);
    for (int i = 0; i < 80; i++)
        at += snprintf(text + at, sizeof text - (size_t)at,
                       "sphere center %.17g %.17g %.17g radius %.17g color 1 1 1\n",
                       (double)uniform(-6, 6), (double)uniform(-5, 5), (double)uniform(-6, 6),
                       (double)uniform(0.1, 0.5));
    load_text(text);
}

/* A row asks only the spheres its rays can meet: every sphere it leaves
 * out is missed by each of its rays, in every reading, and most are left
 * out (spheres of radius 0.1 to 0.5 over a 12-unit field, 30 rows). */
Test(packet, rows_leave_out_only_spheres_their_rays_miss)
{
    load_field(40, 30);
    long kept = 0, asked = 0;
    for (int i = 0; i < NREADINGS; i++) {
        const rs_reading r = readings(i);
        const int incremental = r.stepping != RS_STEPPING_DIRECT;
        rs_camera c;
        rs_error e;
        cr_assert_eq(rs_scene_camera(&scene, r, &c, &e), RS_OK, "%s", e.msg);
        rs_packet_frame F;
        cr_assert_eq(rs_packet_prepare(&F, &scene, scene.accel, &c), RS_OK);
        for (int y = 0; y < c.d.Ty; y++) {
            const vec3 S = incremental ? rs_camera_ray(&c, 0, y) : rs_camera_row_start(&c, y);
            int list[RS_BVH_MIN], in[RS_BVH_MIN] = {0};
            const int n = rs_packet_row_spheres(&F, S, incremental, list);
            for (int q = 0; q < n; q++)
                in[list[q]] = 1;
            kept += n;
            asked += F.nsph;
            vec3 V = S, comp = {0, 0, 0};
            for (int x = 0; x < c.d.Tx; x++) {
                if (!incremental)
                    V = v3(S.x + c.DXTF.x * (real)x, S.y + c.DXTF.y * (real)x, S.z + c.DXTF.z * (real)x);
                for (int k = 0; k < F.nsph; k++) {
                    rs_hit h;
                    cr_assert(in[k] || !rs_object_intersect(&scene.objects[F.sk[k]], F.sk[k], c.d.Po, V,
                                                            RS_FORMULA_STABLE, &h, NULL),
                              "reading %d row %d: sphere %d left out, but pixel %d meets it", i, y,
                              F.sk[k], x);
                }
                if (incremental)
                    V = rs_camera_step(&c, V, &comp);
            }
        }
        rs_packet_release(&F);
    }
    cr_assert_lt(kept, asked / 4, "rows keep %ld of %ld spheres", kept, asked);
}

/* A shadow packet asks only the spheres round its cone: every sphere it
 * leaves out blocks none of its rays, in this build's precision, and most
 * are left out. Packets of 32 neighbouring points on a floor, on a sphere
 * or anywhere, each moved off its surface as rs_ray_origin does, towards
 * a light; 80 spheres of radius 0.1 to 0.5 over a 12-unit field. */
Test(packet, shadow_packets_leave_out_only_spheres_their_rays_miss)
{
    load_field(8, 8);
    rs_camera c;
    rs_error e;
    cr_assert_eq(rs_scene_camera(&scene, rs_reading_fixed(), &c, &e), RS_OK, "%s", e.msg);
    rs_packet_frame F;
    cr_assert_eq(rs_packet_prepare(&F, &scene, scene.accel, &c), RS_OK);
    long kept = 0, asked = 0, blocked = 0;
    for (int t = 0; t < 3000; t++) {
        const vec3 Q = v3(uniform(-15, 15), uniform(4, 20), uniform(-15, 15));
        /* a row of the floor y = −6, a patch of one sphere, or a line anywhere */
        const int kind = t % 3;
        const vec3 P0 = v3(uniform(-12, 12), kind == 0 ? (real)-6 : uniform(-6, 6), uniform(-12, 12));
        const vec3 u = v3_scale(v3_norm(v3(uniform(-1, 1), kind == 0 ? 0 : uniform(-1, 1), uniform(-1, 1))),
                                uniform((real)0.001, (real)0.2));
        const rs_object *o = &scene.objects[t % scene.nobjects];
        const vec3 n0 = v3_norm(v3(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)));
        const vec3 dn = v3_scale(v3(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)), (real)0.01);
        rs_packet p;
        real dist[RS_PW];
        rs_lane_bool on[RS_PW];
        for (int l = 0; l < RS_PW; l++) {
            vec3 X = v3_add(P0, v3_scale(u, (real)l)), n = v3(0, 1, 0);
            if (kind == 1) {
                n = v3_norm(v3_add(n0, v3_scale(dn, (real)l)));
                X = v3_add(o->u.sphere.center, v3_scale(n, o->u.sphere.radius));
            }
            const vec3 d = v3_sub(Q, X);
            const real len = v3_len(d);
            const vec3 L = v3_scale(d, 1 / len);
            const rs_surface sf = {.X = X, .N = n, .Ngeo = n, .scale = rs_max3(X.x, X.y, X.z)};
            put_ray(&p, l, rs_ray_origin(&sf, L), L);
            dist[l] = len;
            on[l] = v3_dot(n, L) > 0 && l % 7 != 3;
        }
        int list[RS_BVH_MIN];
        const int n = rs_packet_shadow_spheres(&F, Q, &p, dist, on, list);
        asked += F.nsph;
        kept += n;
        for (int i = 0, q = 0; i < F.nsph; i++) {
            if (q < n && list[q] == i) {
                q++;
                continue;
            }
            for (int l = 0; l < RS_PW; l++) {
                const int hit = on[l] && rs_object_any_hit(&scene.objects[F.sk[i]], v3(p.px[l], p.py[l], p.pz[l]),
                                                           v3(p.vx[l], p.vy[l], p.vz[l]), dist[l],
                                                           RS_FORMULA_STABLE);
                cr_assert(!hit, "packet %d lane %d: sphere %d left out, but it blocks the ray", t, l, i);
            }
        }
        for (int q = 0; q < n; q++)
            for (int l = 0; l < RS_PW; l++)
                blocked += on[l] && rs_object_any_hit(&scene.objects[F.sk[list[q]]], v3(p.px[l], p.py[l], p.pz[l]),
                                                      v3(p.vx[l], p.vy[l], p.vz[l]), dist[l],
                                                      RS_FORMULA_STABLE);
    }
    cr_expect_gt(blocked, 2000, "the spheres listed block rays often (%ld)", blocked);
    cr_expect_lt(kept, asked / 5, "the packets keep %ld of %ld spheres", kept, asked);
    rs_packet_release(&F);
}
