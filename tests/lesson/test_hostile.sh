#!/bin/sh
# tests/lesson/test_hostile.sh — lessons that try to escape or to run away
# are refused: each within 2 seconds (a bound, `timeout 2`, not a speed
# measurement; the wall-time guard is 1 s, and is looked at within a long
# call too, a pattern's backtracking, a table's moves, the debugger's run of
# a heavy frame, an accuracy{} render, every few hundred microseconds; 10 in
# a sanitizer build, which runs several times slower; 5 where make test
# PREC=quad makes quad the default, whose software arithmetic makes every
# slice of work slower), with exit status 2, a message
# "tests/lesson/hostile/NAME.lua:LINE: ..." naming the cause, no crash, and
# nothing written; some of them again beside two busy loops, the limit being
# wall time; and a deck of 100 slides, whose drawing is not the lesson's
# time, exports whole. TAP output.
BIN=${RAYSTEP:-build/raystep}
case ${BUILD:-build}:${PREC:-double} in *san*) bound=10 ;; *:quad) bound=5 ;; *) bound=2 ;; esac
D=tests/lesson/hostile
n=0
refused() { # refused NAME EXPECTED-TEXT [LANGUAGE]
  n=$((n + 1))
  load=${busy1:+ beside busy loops}
  f=$D/$1.lua
  out=$(cd "$tmp" && timeout "$bound" "$OLDPWD/$BIN" --lang "${3:-en}" lesson --check "$OLDPWD/$f" 2>&1 >/dev/null)
  rc=$?
  first=$(echo "$out" | head -n 1)
  case "$first" in
    "$PWD/$f":[0-9]*": "*"$2"*) place=1 ;;
    *) place=0 ;;
  esac
  if [ "$rc" -eq 2 ] && [ "$place" -eq 1 ] && [ -z "$(ls -A "$tmp")" ]; then
    echo "ok $n - $1 refused${3:+ ($3)}$load: ${first#"$PWD/"}"
  else
    echo "not ok $n - $1$load: exit $rc (want 2; 124 is a time-out), message: $first (want FILE:LINE: ...$2...); files left: $(ls -A "$tmp")"
  fi
}
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
refused syntax "unexpected symbol near 'then'"
refused unknown-call "unknown name 'explode_the_scene'"
refused read-file "unknown name 'io'"
refused run-command "unknown name 'os'"
refused load-code "unknown name 'load'"
refused require "unknown name 'require'"
refused endless-loop "the lesson ran too long"
refused swallowed-loop "the lesson ran too long"
refused recursion "runaway recursion"
refused memory "the lesson used more than"
refused big-string "the lesson used more than"
refused scene-outside "is not a relative path to a .scene file"
refused busy-debugger "the lesson ran too long"
refused bytecode "the file is compiled Lua (bytecode): a lesson is read as text only"
# Work inside one call of a string or table function, which the instruction
# hook never sees: the functions look at the clock as they go.
for f in pattern-find pattern-match pattern-gmatch pattern-gsub pattern-pcall plain-find \
         gsub-replacement table-move table-insert table-sort; do
  refused $f "the lesson ran too long (more than 1 s; set RAYSTEP_LESSON_SECONDS for more)"
done
# One action or one accuracy{} of a heavy frame: the core asks the lesson's
# clock between slices of its work (core/cancel.h).
for f in heavy-run heavy-accuracy huge-frame effects-frame; do
  refused $f "the lesson ran too long (more than 1 s; set RAYSTEP_LESSON_SECONDS for more)"
done
# The runner's own messages in the lesson's language (Lua's parser keeps its English).
refused unknown-call "nome desconhecido 'explode_the_scene'" pt
refused endless-loop "a lição rodou por tempo demais" pt
refused recursion "recursão descontrolada" pt
refused memory "a lição usou mais de 16 MB de memória" pt
refused scene-outside "não é um caminho relativo para um arquivo .scene" pt
refused bytecode "o arquivo é Lua compilado (bytecode)" pt
# The limit is wall time, and holds on a loaded machine: the same lessons
# beside two busy loops (one per core of a two-core machine).
sh -c 'while :; do :; done' & busy1=$!
sh -c 'while :; do :; done' & busy2=$!
trap 'kill $busy1 $busy2 2>/dev/null; rm -rf "$tmp"' EXIT
for f in swallowed-loop busy-debugger pattern-find pattern-gsub table-move huge-frame heavy-accuracy; do
  refused $f "the lesson ran too long"
done
kill $busy1 $busy2; wait $busy1 $busy2 2>/dev/null
# The limit is the lesson's own work: a deck's pages are drawn and written
# with the lesson's clock stopped, so a lesson of 100 slides (a few
# milliseconds of its own, seconds of drawing) exports whole.
n=$((n + 1))
deck=tests/lesson/fixtures/many-slides.lua
if out=$("$BIN" export "$deck" -o "$tmp/deck.pdf" 2>&1) &&
   [ "$(pdfinfo "$tmp/deck.pdf" | sed -n 's/^Pages: *//p')" = 100 ]; then
  echo "ok $n - a lesson of 100 slides exports a deck of 100 pages"
else
  echo "not ok $n - a lesson of 100 slides: $(echo "$out" | tail -n 1)"
fi
rm -f "$tmp/deck.pdf"

# View factors far out of range (view-factors.lua) are drawn at their limits:
# its deck is written within the bound, and each odd page is the same image
# as the next, which asks for the limit itself (schematic-zoom:1e308 is
# distance 16, the window's Shift+] limit; 1e-308 is 0.25; pitch 1e300 is 90).
n=$((n + 1))
(cd "$tmp" && timeout "$bound" "$OLDPWD/$BIN" export "$OLDPWD/$D/view-factors.lua" -o deck.png \
  --panel schematic --size 400x300 >/dev/null 2>&1)
rc=$?
pages=$(ls "$tmp" | grep -c '^deck-000[1-7]\.png$')
same=1
for p in 1 3 5; do cmp -s "$tmp/deck-000$p.png" "$tmp/deck-000$((p + 1)).png" || same=0; done
if [ "$rc" -eq 0 ] && [ "$pages" -eq 7 ] && [ "$same" -eq 1 ]; then
  echo "ok $n - view-factors drawn at their limits: 7 pages, 1=2, 3=4, 5=6"
else
  echo "not ok $n - view-factors: exit $rc (124 is a time-out), $pages of 7 pages, pages equal in pairs: $same"
fi
rm -rf "${tmp:?}"/*
