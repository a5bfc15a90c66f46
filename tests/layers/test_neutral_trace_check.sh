#!/bin/sh
# tests/layers/test_neutral_trace_check.sh — `raystep trace` and `raystep
# check` (src/front/cmd_trace.c, cmd_check.c, check_*.c) are compiled once for
# every precision: each compiles with -DRS_NEUTRAL, under which core/real.h is
# an error, so that none of them names `real` or a core header that holds it
# (they reach the core through core/door.h alone). A file that includes a
# header with `real` in it fails the same compile. TAP output.
CC=${CC:-cc}
n=0
ok() { n=$((n + 1)); echo "ok $n - $1"; }
no() { n=$((n + 1)); echo "not ok $n - $1"; }
flags="-std=c11 -D_POSIX_C_SOURCE=200809L -DRS_NEUTRAL -Isrc -Iinclude $(pkg-config --cflags sdl2 cairo pangocairo lua5.4 jansson 2>/dev/null)"
neutral() { $CC $flags -fsyntax-only "$1" 2>&1; }

for f in src/front/cmd_trace.c src/front/cmd_check.c src/front/check_*.c; do
  if out=$(neutral "$f"); then ok "$f compiles with RS_NEUTRAL"
  else no "$f compiles with RS_NEUTRAL: $(echo "$out" | head -n 3)"; fi
done

# The compile can fail: a front file that includes the stepper's header.
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
mkdir -p "$tmp/src/front"
printf '#include "core/stepper.h"\nint rs_x;\n' >"$tmp/src/front/x.c"
if out=$($CC $flags -I"$tmp/src" -fsyntax-only "$tmp/src/front/x.c" 2>&1); then
  no "a front file that includes core/stepper.h fails with RS_NEUTRAL: it compiled"
else
  case "$out" in
    *"real.h in a source compiled once"*) ok "a front file that includes core/stepper.h fails with RS_NEUTRAL" ;;
    *) no "a front file that includes core/stepper.h fails with RS_NEUTRAL, for another reason: $out" ;;
  esac
fi
