/*
 * api_precision.c — lesson: the precision a lesson computes in
 * (precision()) and what the others cost in accuracy (accuracy{}), measured
 * in each precision's own build.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lesson/api_internal.h"

static const rs_prec_build *const *builds; /* every precision's build, from the program's entry */

void rs_lesson_use_builds(const rs_prec_build *const *all) { builds = all; }

/* precision(): the precision the lesson's debugger computes in, as
 * --precision names it ("double"); the command's --precision chooses it. */
static int l_precision(lua_State *L)
{
    lua_pushstring(L, self(L)->door->name);
    return 1;
}

/* The index of word in names[0..n), or the Lua error "what is a, b or c". */
static int choice(lua_State *L, int t, const char *field, const char *const *names, int n,
                  int dflt)
{
    lua_getfield(L, t, field);
    int k = dflt;
    if (!lua_isnil(L, -1)) {
        const char *w = lua_tostring(L, -1);
        for (k = 0; k < n && !(w && strcmp(w, names[k]) == 0); k++)
            ;
        if (k == n) {
            char list[80] = "";
            for (int i = 0; i < n; i++)
                snprintf(list + strlen(list), sizeof list - strlen(list), "%s%s", i ? ", " : "", names[i]);
            luaL_error(L, tr(L, N_("accuracy: %s is one of %s")), field, list);
        }
    }
    lua_pop(L, 1);
    return k;
}

/* The units of the lesson's budget one pixel of accuracy{}'s render in
 * precision p spends: about a flat pixel's sub-steps, and 64 times as many
 * in quad, whose software arithmetic makes a pixel that much slower (a
 * 2048 × 1536 frame: 0.2 s in float, 6 s in quad). */
static long long pixel_weight(int p) { return p == RS_PREC_QUAD ? 1024 : 16; }

/* accuracy{precision = "float", stepping = "incremental", formula = "stable"}:
 * the whole frame of the scene() file rendered so, in that precision's own
 * build, against the reference, quad with direct stepping and the stable
 * formulas, as `raystep bench --accuracy` measures it (docs/accuracy.md):
 * {ray_max_px, ray_mean_px, hit_max_rel, pixels_differ}. Each combination is
 * measured once per lesson and kept. */
static int l_accuracy(lua_State *L)
{
    rs_lesson *l = self(L);
    static const char *const keys[] = {"precision", "stepping", "formula", NULL};
    luaL_checktype(L, 1, LUA_TTABLE);
    rs_api_keys(L, 1, "accuracy", keys, 0);
    static const char *const precs[] = {"float", "double", "long", "quad"};
    static const char *const steps[] = {"direct", "incremental", "kahan"};
    static const char *const forms[] = {"stable", "naive"};
    const int p = choice(L, 1, "precision", precs, 4, RS_PREC_DOUBLE);
    const int st = choice(L, 1, "stepping", steps, 3, RS_STEPPING_DIRECT);
    const int fm = choice(L, 1, "formula", forms, 2, RS_FORMULA_STABLE);
    if (!l->core || !l->scene_path[0])
        return luaL_error(L, "%s", tr(L, N_("accuracy: measures a scene file: call scene(\"...\") first")));
    if (!builds)
        return luaL_error(L, "%s", tr(L, N_("accuracy: this program holds no other precision")));
    l->touched = 1;
    const rs_sample_error *err = NULL;
    for (int i = 0; i < l->nacc && !err; i++)
        if (l->acc[i].prec == p && l->acc[i].stepping == st && l->acc[i].formula == fm &&
            strcmp(l->acc[i].scene, l->scene_path) == 0) {
            /* kept from an earlier run, and spent again: every run of the
             * lesson spends the same */
            rs_sandbox_spend(L, l, l->acc[i].work);
            err = &l->acc[i].err;
        }
    if (!err) {
        if (l->nacc == RS_LESSON_ACCURACY)
            return luaL_error(L, tr(L, N_("accuracy: a lesson measures at most %d combinations")),
                              RS_LESSON_ACCURACY);
        rs_sandbox_spend(L, l, 0);
        const long long work = l->work, Tx = l->door->state(l->core)->Tx;
        struct rs_lesson_accuracy *a = &l->acc[l->nacc];
        char m[400] = "";
        const size_t n = builds[p]->pixels(l->scene_path, m, sizeof m);
        rs_sample *sm = n ? malloc(n * sizeof *sm) : NULL;
        /* the renders ask l->cancel at each row: a row spends its pixels at
         * their weight, quad's software arithmetic being the slowest */
        l->per_ask = Tx * pixel_weight(p);
        int bad = !n || !sm || builds[p]->samples(l->scene_path, 0, st, fm, sm, n, &l->cancel, m, sizeof m);
        l->per_ask = Tx * pixel_weight(RS_PREC_QUAD);
        bad = bad || builds[RS_PREC_QUAD]->compare(l->scene_path, sm, n, &a->err, &l->cancel, m, sizeof m);
        l->per_ask = RS_CANCEL_SLICE;
        free(sm);
        if (bad)
            rs_sandbox_spend(L, l, 0); /* the budget or the time limit stopped a render */
        if (bad)
            return luaL_error(L, "accuracy: %s", m[0] ? m : tr(L, N_("out of memory")));
        snprintf(a->scene, sizeof a->scene, "%s", l->scene_path);
        a->prec = p;
        a->stepping = st;
        a->formula = fm;
        a->work = l->work - work;
        err = &l->acc[l->nacc++].err;
        rs_sandbox_spend(L, l, 0);
    }
    lua_createtable(L, 0, 4);
    lua_pushnumber(L, err->ray_max_px);
    lua_setfield(L, -2, "ray_max_px");
    lua_pushnumber(L, err->ray_mean_px);
    lua_setfield(L, -2, "ray_mean_px");
    lua_pushnumber(L, err->hit_max_rel);
    lua_setfield(L, -2, "hit_max_rel");
    lua_pushinteger(L, (lua_Integer)err->pixels_differ);
    lua_setfield(L, -2, "pixels_differ");
    return 1;
}

const luaL_Reg rs_api_precision_fns[] = {
    {"precision", l_precision},  {"accuracy", l_accuracy},
    {NULL, NULL},
};
