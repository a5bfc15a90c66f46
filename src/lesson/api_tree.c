/*
 * api_tree.c — lesson: tree(), why this colour: the current pixel's ray
 * tree (core/tree.h) as Lua tables, the nodes as `trace --json` writes its
 * "tree", so that a lesson can check a share it asked the class to
 * predict ("what share of this pixel's light comes from the mirror?").
 */
#include <stdio.h>

#include "core/snap.h"
#include "lesson/api_internal.h"

/* The units of the budget a call spends per object of the scene: as a
 * sample of cost()'s count (api_cost.c), which asks about as much. */
#define OBJECT_WEIGHT 16

static void integer(lua_State *L, const char *k, lua_Integer v)
{
    lua_pushinteger(L, v);
    lua_setfield(L, -2, k);
}

/* The share as shown, a tenth of a percent (the shown shares add up to
 * exactly 100); absent on a black pixel, which has none. */
static void share(lua_State *L, int tenths)
{
    if (tenths < 0)
        return;
    lua_pushnumber(L, tenths / 10.0);
    lua_setfield(L, -2, "share");
}

/* {r, g, b} of a linear colour. */
static void rgb(lua_State *L, const char *k, const double c[3])
{
    lua_createtable(L, 0, 3);
    static const char *const n[] = {"r", "g", "b"};
    for (int i = 0; i < 3; i++) {
        lua_pushnumber(L, c[i]);
        lua_setfield(L, -2, n[i]);
    }
    lua_setfield(L, -2, k);
}

/* Ray i of t and its subtree, pushed. */
static void node(lua_State *L, const rs_tree *t, int i)
{
    luaL_checkstack(L, 8, "tree");
    const rs_tree_node *o = &t->nodes[i];
    lua_createtable(L, 0, 8);
    lua_pushstring(L, rs_ray_kind_name(o->kind));
    lua_setfield(L, -2, "kind");
    integer(L, "object", o->object);
    integer(L, "light", o->light);
    integer(L, "depth", o->depth);
    share(L, o->tenths);
    lua_createtable(L, o->nterms, 0);
    for (int k = 0; k < o->nterms; k++) {
        const rs_tree_term *m = &t->terms[o->first_term + k];
        lua_createtable(L, 0, 5);
        lua_pushstring(L, rs_tree_term_name(m->kind));
        lua_setfield(L, -2, "name");
        integer(L, "light", m->light);
        rgb(L, "linear", m->rgb);
        share(L, m->tenths);
        lua_pushboolean(L, m->removed);
        lua_setfield(L, -2, "removed");
        lua_rawseti(L, -2, k + 1);
    }
    lua_setfield(L, -2, "term");
    lua_createtable(L, 0, 0);
    int n = 0;
    for (int c = i + 1; c < i + o->size; c += t->nodes[c].size) {
        node(L, t, c);
        lua_rawseti(L, -2, ++n);
    }
    lua_setfield(L, -2, "children");
}

/* tree(): the current pixel's rays, a list of its primary rays (one per
 * sample) each {kind, object, light, depth, share, term = {{name, light,
 * linear, share, removed}, ...}, children = {...}}, −1 for no object or
 * light, shares in percent of the pixel's luminance as the panel shows
 * them; the list's x, y, color ("#RRGGBB") and luminance say which pixel
 * and what it came to. Before the first pixel: an empty list, x = −1.
 * The budget is spent first, 16 units per object (and 16 more). */
static int l_tree(lua_State *L)
{
    rs_lesson *l = self(L);
    if (!l->core)
        return luaL_error(L, "%s", tr(L, N_("no scene yet: call scene() or scene_text() first")));
    /* the snapshot copies the scene's objects and traces the pixel again */
    rs_sandbox_spend(L, l, OBJECT_WEIGHT * (1 + (long long)l->door->state(l->core)->nobjects));
    rs_snap s = {0};
    rs_error e;
    if (l->door->fill(&s, l->core, &e) != RS_OK || !s.tree) {
        rs_snap_free(&s);
        return luaL_error(L, "tree: %s", tr(L, N_("out of memory")));
    }
    const rs_tree *t = s.tree;
    lua_createtable(L, t->samples, 4);
    integer(L, "x", t->x);
    integer(L, "y", t->y);
    char hex[8];
    snprintf(hex, sizeof hex, "#%06X", (unsigned)t->color & 0xFFFFFFu);
    lua_pushstring(L, t->x >= 0 ? hex : "");
    lua_setfield(L, -2, "color");
    lua_pushnumber(L, t->Y);
    lua_setfield(L, -2, "luminance");
    int n = 0;
    for (int i = 0; t->x >= 0 && i < t->nnodes; i += t->nodes[i].size) {
        node(L, t, i);
        lua_rawseti(L, -2, ++n);
    }
    rs_snap_free(&s);
    return 1;
}

const luaL_Reg rs_api_tree_fns[] = {
    {"tree", l_tree},
    {NULL, NULL},
};
