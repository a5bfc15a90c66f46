#!/bin/sh
# tests/layers/test_check_layers.sh — mk/check-layers.sh (make check-layers)
# passes src/ as it is, and fails, naming the file and line, on each include
# that crosses the layers: one forbidden include at a time, put into a tree
# with one file per layer that passes on its own. TAP output.
n=0
ok() { n=$((n + 1)); echo "ok $n - $1"; }
no() { n=$((n + 1)); echo "not ok $n - $1"; }
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT

if out=$(sh mk/check-layers.sh src); then ok "src/ keeps to the layers"
else no "src/ keeps to the layers: $out"; fi

# A tree that passes: each layer includes what it may.
tree() {
  rm -rf "$tmp/src"
  for l in core base draw lesson app front one; do mkdir -p "$tmp/src/$l"; done
  printf '#include "x.h"\n#include <math.h>\n' >"$tmp/src/core/x.c"
  printf '#include "core/x.h"\n#include <libintl.h>\n' >"$tmp/src/base/x.c"
  printf '#include "base/x.h"\n#include <cairo.h>\n#include <pango/pangocairo.h>\n' >"$tmp/src/draw/x.c"
  printf '#include "draw/x.h"\n#include <lua.h>\n' >"$tmp/src/lesson/x.c"
  printf '#include "lesson/x.h"\n#include <SDL.h>\n' >"$tmp/src/app/x.c"
  printf '#include "app/x.h"\n#include <jansson.h>\n' >"$tmp/src/front/x.c"
  printf '#include "core/precision.h"\n' >"$tmp/src/one/x.c"
}
tree
if out=$(sh mk/check-layers.sh "$tmp/src"); then ok "a tree of allowed includes passes"
else no "a tree of allowed includes passes: $out"; fi

# refused LAYER INCLUDE: that include, added as the last line of LAYER/x.c, fails the check.
refused() {
  tree
  printf '#include %s\n' "$2" >>"$tmp/src/$1/x.c"
  last=$(wc -l <"$tmp/src/$1/x.c" | tr -d ' ')
  out=$(sh mk/check-layers.sh "$tmp/src"); rc=$?
  case "$out" in
    *"$tmp/src/$1/x.c:$last: #include $2: $1 may "*) where=1 ;;
    *) where=0 ;;
  esac
  if [ "$rc" -eq 1 ] && [ "$where" -eq 1 ]; then ok "$1 may not include $2"
  else no "$1 may not include $2: exit $rc (want 1), said: $out"; fi
}
refused core '"base/i18n.h"'
refused core '"draw/view.h"'
refused core '<SDL.h>'
refused core '<cairo.h>'
refused core '<lua.h>'
refused core '<libintl.h>'
refused core '<jansson.h>'
refused base '"draw/file.h"'
refused base '"lesson/lesson.h"'
refused base '"app/app.h"'
refused base '"front/commands.h"'
refused base '<cairo.h>'
refused base '<pango/pangocairo.h>'
refused base '<SDL.h>'
refused base '<lauxlib.h>'
refused draw '"app/window.h"'
refused draw '"lesson/lesson.h"'
refused draw '"front/commands.h"'
refused draw '<SDL.h>'
refused draw '<lualib.h>'
refused lesson '"app/presenter.h"'
refused lesson '"front/deck.h"'
refused lesson '<SDL.h>'
refused app '"front/commands.h"'
refused app '<jansson.h>'
refused one '"draw/view.h"'

# core/fast/ is core: held to core's rules, and its headers are its own.
tree; mkdir -p "$tmp/src/core/fast"; printf '#include "x.h"\n#include "core/fast/x.h"\n#include <SDL.h>\n' >"$tmp/src/core/fast/y.c"
out=$(sh mk/check-layers.sh "$tmp/src"); rc=$?
case "$out" in *"src/core/fast/y.c:3: #include <SDL.h>: core may use only"*) where=1 ;; *) where=0 ;; esac
case "$out" in *"src/core/fast/y.c:2:"*) where=0 ;; esac
if [ "$rc" -eq 1 ] && [ "$where" -eq 1 ]; then ok "core/fast/ keeps to core's rules"
else no "core/fast/ keeps to core's rules: exit $rc (want 1), said: $out"; fi
for who in core draw; do
  tree; printf '#include "core/fast/packet.h"\n' >>"$tmp/src/$who/x.c"
  last=$(wc -l <"$tmp/src/$who/x.c" | tr -d ' ')
  out=$(sh mk/check-layers.sh "$tmp/src"); rc=$?
  case "$out" in *"src/$who/x.c:$last: #include \"core/fast/packet.h\": core/fast/ may be included only from core/fast/"*) where=1 ;; *) where=0 ;; esac
  if [ "$rc" -eq 1 ] && [ "$where" -eq 1 ]; then ok "$who may not include core/fast/'s headers"
  else no "$who may not include core/fast/'s headers: exit $rc (want 1), said: $out"; fi
done

# A folder the rule does not know is a layer nobody placed.
tree; mkdir -p "$tmp/src/extra"; printf '#include "core/x.h"\n' >"$tmp/src/extra/y.c"
out=$(sh mk/check-layers.sh "$tmp/src"); rc=$?
case "$out" in *"src/extra/y.c: no layer"*) where=1 ;; *) where=0 ;; esac
if [ "$rc" -eq 1 ] && [ "$where" -eq 1 ]; then ok "a folder that is no layer fails"
else no "a folder that is no layer fails: exit $rc, said: $out"; fi
