#!/bin/sh
# tests/valgrind.sh — `make test-valgrind`: a render, a trace, a lesson check
# and exports (PNG, SVG, PDF) under valgrind's memcheck, each required to
# give no error and to lose no block of raystep's own (definite or indirect
# leaks; the libraries' caches are in tests/valgrind.supp). Prints TAP lines
# and a closing "N passed, N failed".
R=${1:-build/raystep}
T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
S=scenes/lecture-16x12.scene
# memcheck runs the debugger about 20 times slower: a lesson's budget of
# work is the same, but its wall-time safety net (10 s, docs/lessons.md)
# could come first: give each run a minute.
export RAYSTEP_LESSON_SECONDS=60
passed=0; failed=0; n=0
# vg NAME STATUS COMMAND...: COMMAND under memcheck must exit with STATUS
# (99 is memcheck's own: an error or a leak).
vg() {
  name=$1 want=$2; shift 2
  n=$((n + 1))
  valgrind -q --error-exitcode=99 --leak-check=full --show-leak-kinds=definite,indirect \
    --errors-for-leak-kinds=definite,indirect --suppressions=tests/valgrind.supp \
    --log-file="$T/vg-$n.log" "$@" >"$T/out-$n" 2>&1
  got=$?
  if [ "$got" -eq "$want" ] && [ ! -s "$T/vg-$n.log" ]; then
    passed=$((passed + 1)); echo "ok $n - $name"
  else
    failed=$((failed + 1)); echo "not ok $n - $name (exit $got)"; head -n 40 "$T/vg-$n.log"; tail -n 5 "$T/out-$n"
  fi
}
vg "render" 0 "$R" render "$S" -o "$T/r.png"
vg "render with effects" 0 "$R" render scenes/effects.scene -o "$T/fx.png"
vg "trace" 0 "$R" trace "$S" --pixel 7,5
vg "trace --json" 0 "$R" trace "$S" --pixel 7,5 --json
vg "lesson --check" 0 "$R" lesson --check lessons/01-virtual-screen.lua
vg "export PNG" 0 "$R" export "$S" -o "$T/e.png" --pixel 7,5
vg "export SVG" 0 "$R" export "$S" -o "$T/e.svg" --panel schematic
vg "export PDF range" 0 "$R" export "$S" -o "$T/e.pdf" --range 0,0..2,0 --size 640x360
# A page too small for the picture panel's content (it once put cairo in
# an error state, in which cairo 1.16 loses the patterns it is given).
vg "export PDF on a small page" 0 "$R" export "$S" -o "$T/small.pdf" --range 0,0..1,0 --size 200x71
vg "a scene error" 2 "$R" render tests/bad-input/unknown-statement.scene -o "$T/bad.png"
vg "a lesson error" 2 "$R" lesson --check tests/bad-input/narration-not-utf8.lua
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
