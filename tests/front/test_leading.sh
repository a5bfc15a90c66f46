#!/bin/sh
# tests/front/test_leading.sh — the reading options before the command word
# (`raystep --precision float lesson FILE`): every command and the window
# read them as if they followed the command word, a later option still wins,
# and a bad value is refused with the option, the value and what it may be,
# exit status 2 and no file written. Prints TAP lines.
#
# "The same as" is exact (cmp): the same build given the same options
# computes the same bits.
BIN=${RAYSTEP:-build/raystep}
S=scenes/lecture-16x12.scene
P=tests/lesson/fixtures/precision.lua
TAP_NAME=leading . tests/tap.sh # $T, n and check (one TAP line a command)
refused() { # refused WANT ARGS...: exit status 2, WANT in the message, nothing in $T/out
  want=$1; shift
  rm -rf "$T/out"; mkdir "$T/out"
  "$BIN" "$@" >/dev/null 2>"$T/err"; st=$?
  echo "status $st: $(cat "$T/err")"
  [ "$st" -eq 2 ] && grep -qF -- "$want" "$T/err" && [ -z "$(ls -A "$T/out")" ]
}

# lesson: the fixture fails unless it runs in float
lesson_float() { "$BIN" --precision float lesson --check "$P" && "$BIN" --precision=float lesson --check "$P"; }
lesson_double() { out=$("$BIN" --precision double lesson --check "$P" 2>&1 >/dev/null); echo "$out"; [ "$out" = "$P:1: runs in double" ]; }
lesson_reading() { # a lesson starts in the command line's reading; its own reading{} goes on from there
  "$BIN" --stepping kahan --formula stable lesson --check lessons/06-scan-loop.lua lessons/07-sphere.lua
}
# The formula reaches the lesson: the fixture asks for the naive plane's term d.
lesson_naive() {
  F=tests/lesson/fixtures/formula.lua
  "$BIN" --formula naive lesson --check $F || return 1
  out=$("$BIN" lesson --check $F 2>&1 >/dev/null); st=$?
  echo "status $st: $out"
  [ $st -eq 2 ] && [ "$out" = "$F:14: object 0 has no 'd' for this ray; it has P, V, Q, N, a, b, hit, s, X, roots, kind" ]
}
check "--precision float before lesson runs the lesson in float" lesson_float
check "--precision double before lesson runs it in double" lesson_double
check "--stepping and --formula before lesson are accepted" lesson_reading
check "--formula naive before lesson: the lesson starts with the naive formulas" lesson_naive

# trace: the same numbers as with the options after the command
trace_same() {
  "$BIN" --precision float --stepping incremental trace "$S" --pixel 13,9 --json >"$T/a.json" &&
  "$BIN" trace "$S" --pixel 13,9 --json --precision float --stepping incremental >"$T/b.json" &&
  "$BIN" trace "$S" --pixel 13,9 --json --precision double >"$T/c.json" &&
  cmp "$T/a.json" "$T/b.json" && ! cmp -s "$T/a.json" "$T/c.json" &&
  grep -q '"stepping": "incremental"' "$T/a.json"
}
later_wins() {
  "$BIN" --precision double --stepping incremental trace "$S" --pixel 13,9 --json --stepping direct >"$T/a.json" &&
  grep -q '"stepping": "direct"' "$T/a.json"
}
check "trace after --precision float --stepping incremental: as with them after the command, not double's" trace_same
check "a later --stepping wins over one before the command" later_wins

# render, export: the same files
render_same() {
  "$BIN" --formula naive --precision float render "$S" -o "$T/a.png" &&
  "$BIN" render "$S" -o "$T/b.png" --formula naive --precision float && cmp "$T/a.png" "$T/b.png"
}
export_same() {
  "$BIN" --precision float export "$S" --pixel 13,9 --panel equations -o "$T/a.png" &&
  "$BIN" export "$S" --pixel 13,9 --panel equations -o "$T/b.png" --precision float &&
  "$BIN" export "$S" --pixel 13,9 --panel equations -o "$T/c.png" --precision double &&
  cmp "$T/a.png" "$T/b.png" && ! cmp -s "$T/a.png" "$T/c.png"
}
check "render after --formula naive --precision float: the same PNG" render_same
check "export after --precision float: the same page, float's digits, not double's" export_same

# bench --accuracy: the lists before the command choose the rows
bench_rows() {
  "$BIN" --precision float,double --stepping direct --formula stable bench --accuracy "$S" --reps 1 --json >"$T/b.json" &&
  python3 -c '
import json, sys
rows = json.load(open(sys.argv[1]))["rows"]
got = [(r["precision"], r["stepping"], r["formula"]) for r in rows]
print(got)
assert got == [("float", "direct", "stable"), ("double", "direct", "stable")], got' "$T/b.json"
}
check "bench --accuracy after --precision float,double --stepping direct --formula stable: those two rows" bench_rows

# the window, with or without the debug word: the same frame as with the options after the scene
window_same() {
  export SDL_VIDEODRIVER=dummy
  "$BIN" --precision float --stepping incremental "$S" --size 320x240 --actions End --screenshot "$T/a.png" &&
  "$BIN" --precision float --stepping incremental debug "$S" --size 320x240 --actions End --screenshot "$T/b.png" &&
  "$BIN" "$S" --size 320x240 --actions End --screenshot "$T/c.png" --precision float --stepping incremental &&
  "$BIN" "$S" --size 320x240 --actions End --screenshot "$T/d.png" --precision double --stepping incremental &&
  cmp "$T/a.png" "$T/c.png" && cmp "$T/b.png" "$T/c.png" && ! cmp -s "$T/a.png" "$T/d.png"
}
check "the window after --precision float --stepping incremental: the same frame, float's status bar" window_same

# bad values: the option, the value and the choices; status 2; nothing written
check "--precision half before lesson: refused" \
  refused "--precision: unknown precision 'half' (precisions: float, double, long, quad)" --precision half lesson --check "$P"
check "--stepping sideways before render: refused, no PNG" \
  refused "--stepping: unknown stepping 'sideways' (steppings: direct, incremental, kahan)" \
  --stepping sideways render "$S" -o "$T/out/a.png"
check "--formula quick before export: refused, no file" \
  refused "--formula: unknown formula 'quick' (formulas: stable, naive)" --formula quick export "$S" -o "$T/out/a.png"
check "--precision single before trace: refused" \
  refused "--precision: unknown precision 'single'" --precision single trace "$S" --pixel 1,1
check "--stepping bogus before bench --accuracy: refused" \
  refused "--stepping: unknown value 'bogus'" --stepping bogus bench --accuracy "$S" --reps 1
check "--precision with no value before nothing else: refused" refused "--precision" --precision
