#!/bin/sh
# mk/check-layers.sh — `make check-layers`: the includes of src/ keep to the
# layers (docs/architecture.md). Each file's #include lines are the map of
# what it depends on; this script is the rule they are held to:
#
#   core    C11 and libm only: includes nothing outside core/
#   base    core; libintl, no drawing, window or script library
#   draw    base, core; cairo and pango, jansson (the layout report)
#   lesson  draw, base, core; Lua 5.4
#   app     lesson, draw, base, core; SDL2 and cairo
#   front   app, lesson, draw, base, core, raystep (include/raystep/, the
#           students' interface, plain C11); cairo and jansson
#   one     front, core (the entry: the four cores' table, then the one program)
#
# A folder inside a layer's folder is part of that layer (core/fast/, the
# full-speed engine, is core). The headers of core/fast/ are its own: a file
# outside core/fast/ reaches the engine through core/render.h and
# core/accel.h, never by including core/fast/*.h.
#
# An include of another folder's header ("draw/view.h") must name a layer
# the file's own layer may use; an include without a folder ("view.h") is of
# the file's own folder. Of the libraries' headers (<SDL.h>, <cairo.h>,
# <pango/...>, <lua.h>, <lauxlib.h>, <lualib.h>, <jansson.h>, <gif_lib.h>,
# <libintl.h>) only those listed for the layer may be included; the C and
# POSIX headers may be included anywhere. Every include that breaks the
# rule is printed as FILE:LINE with the rule, and the exit status is 1.
#
#   sh mk/check-layers.sh [SRC]     (SRC defaults to src)
SRC=${1:-src}

# layer: the layers it may include (itself first) | the libraries it may include
RULES='
core:   core                          |
base:   base core                     | intl
draw:   draw base core                | cairo pango jansson gif
lesson: lesson draw base core         | lua
app:    app lesson draw base core     | sdl cairo
front:  front app lesson draw base core raystep | cairo jansson
one:    one front core                |
'
# shellcheck disable=SC2046
out=$(for f in "$SRC"/*/*.[ch] "$SRC"/*/*/*.[ch]; do [ -f "$f" ] && printf '%s\n' "$f"; done |
  awk -v rules="$RULES" -v src="$SRC" '
  BEGIN {
    n = split(rules, r, "\n")
    for (i = 1; i <= n; i++) {
      if (r[i] !~ /:/) continue
      split(r[i], half, "|"); split(half[1], head, ":")
      L = head[1]; known[L] = 1; may[L] = trim(head[2]); libs[L] = trim(half[2])
      m = split(head[2], a, " "); for (j = 1; j <= m; j++) layer_ok[L, a[j]] = 1
      m = split(half[2], a, " "); for (j = 1; j <= m; j++) lib_ok[L, a[j]] = 1
    }
  }
  function trim(s) { gsub(/[ \t]+/, " ", s); sub(/^ /, "", s); sub(/ $/, "", s); return s }
  function library(h) {
    if (h ~ /^SDL/) return "sdl"
    if (h ~ /^cairo/) return "cairo"
    if (h ~ /^pango\//) return "pango"
    if (h ~ /^(lua|lauxlib|lualib|luaconf)\.h$/) return "lua"
    if (h ~ /^jansson/) return "jansson"
    if (h == "gif_lib.h") return "gif"
    if (h == "libintl.h") return "intl"
    return ""
  }
  {
    f = $0; split(substr(f, length(src) + 2), p, "/"); L = p[1]
    fast = p[1] "/" p[2] == "core/fast"
    if (!(L in known)) { print f ": no layer of mk/check-layers.sh"; next }
    line = 0
    while ((getline t < f) > 0) {
      line++
      if (t !~ /^[ \t]*#[ \t]*include/) continue
      sub(/^[ \t]*#[ \t]*include[ \t]*/, "", t)
      if (t ~ /^"[^"\/]*\//) {
        to = substr(t, 2); sub(/\/.*/, "", to)
        if (!layer_ok[L, to]) print f ":" line ": #include " t ": " L " may include only " may[L]
        else if (t ~ /^"core\/fast\// && !fast)
          print f ":" line ": #include " t ": core/fast/ may be included only from core/fast/ (core/render.h and core/accel.h are its doors)"
      } else if (t ~ /^</) {
        h = substr(t, 2); sub(/>.*/, "", h); lib = library(h)
        if (lib != "" && !lib_ok[L, lib]) print f ":" line ": #include " t ": " L " may use only these libraries: " (libs[L] != "" ? libs[L] : "none")
      }
    }
    close(f)
  }')
[ -z "$out" ] && exit 0
echo "$out"
echo "check-layers: includes that cross the layers (mk/check-layers.sh, docs/architecture.md)"
exit 1
