/*
 * api_cost.c — lesson: cost(), what the present frame costs (core/cost_map.h),
 * beside what the lecture's loop counts, so that a lesson on the loop's
 * cost can assert both (lesson 13).
 */
#include "lesson/api_internal.h"

/* The units of the budget one sample of the count spends: as one pixel of
 * accuracy{}'s render (api_precision.c), which does about as much. */
#define SAMPLE_WEIGHT 16

static void field(lua_State *L, const char *k, unsigned long long v)
{
    lua_pushinteger(L, (lua_Integer)v);
    lua_setfield(L, -2, k);
}

/* cost(): {tests, boxes, N, rays = {primary, shadow, reflection,
 * refraction}, lecture = {primary, tests}} of the scene's whole frame in
 * the reading and formula in force: the ray–object tests the full-speed
 * engine makes and the hierarchy's boxes it opens (0 without one), against
 * the lecture's Tx·Ty primary rays (times N² samples) and every ray's N
 * tests. The budget is spent before the count, which runs in one call. */
static int l_cost(lua_State *L)
{
    rs_lesson *l = self(L);
    if (!l->core)
        return luaL_error(L, "%s", tr(L, N_("no scene yet: call scene() or scene_text() first")));
    rs_sandbox_spend(L, l, SAMPLE_WEIGHT * l->door->frame_samples(l->core));
    rs_cost_map m;
    rs_error e;
    if (l->door->cost(l->core, &m, &e) != RS_OK)
        return luaL_error(L, "cost: %s", tr(L, N_("out of memory")));
    lua_createtable(L, 0, 5);
    field(L, "tests", m.tests_total);
    field(L, "boxes", m.boxes_total);
    field(L, "N", (unsigned long long)m.N);
    lua_createtable(L, 0, 4);
    field(L, "primary", m.rays_total.primary);
    field(L, "shadow", m.rays_total.shadow);
    field(L, "reflection", m.rays_total.reflection);
    field(L, "refraction", m.rays_total.refraction);
    lua_setfield(L, -2, "rays");
    lua_createtable(L, 0, 2);
    field(L, "primary", m.lecture_primary);
    field(L, "tests", m.lecture_tests);
    lua_setfield(L, -2, "lecture");
    rs_cost_map_free(&m);
    return 1;
}

const luaL_Reg rs_api_cost_fns[] = {
    {"cost", l_cost},
    {NULL, NULL},
};
