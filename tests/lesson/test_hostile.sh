#!/bin/sh
# tests/lesson/test_hostile.sh — lessons that try to escape or to run away
# are refused, with exit status 2, a message
# "tests/lesson/hostile/NAME.lua:LINE: ..." naming the cause, no crash, and
# nothing written. A runaway lesson is stopped by its budget of units of
# work, counted within a long call too (a pattern's backtracking, a table's
# moves, the debugger's run of a heavy frame, an accuracy{} render): the
# same message, at the same count, on an idle machine and beside two busy
# loops. The wall-time safety net is set out of the way here (60 s), so
# that only the budget can stop them; each must still stop within a bound
# (`timeout`, not a speed measurement: 30 s, on a loaded machine too). A
# runaway lesson spends any budget, so they run under 2·10⁷ units (a fifth
# of the default 10⁸, which the lessons of lessons/ are checked under); in
# a sanitizer build, which runs several times slower, and where make test
# PREC=quad makes quad the default, whose software arithmetic makes every
# sub-step slower, under 2·10⁶. A deck of 100 slides, whose drawing is not
# the lesson's work, exports whole. TAP output.
BIN=${RAYSTEP:-build/raystep}
bound=30 budget=20000000
case ${BUILD:-build}:${PREC:-double} in *san*|*:quad) budget=2000000 ;; esac
RAYSTEP_LESSON_SECONDS=60
export RAYSTEP_LESSON_SECONDS
RAYSTEP_LESSON_BUDGET=$budget
export RAYSTEP_LESSON_BUDGET
spent="the lesson's budget of $budget units of work is spent (Lua instructions, the debugger's sub-steps, pixels rendered; set RAYSTEP_LESSON_BUDGET for more)"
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
refused endless-loop "$spent"
refused swallowed-loop "$spent"
refused recursion "runaway recursion"
refused memory "the lesson used more than"
refused big-string "the lesson used more than"
refused scene-outside "is not a relative path to a .scene file"
refused busy-debugger "$spent"
refused bytecode "the file is compiled Lua (bytecode): a lesson is read as text only"
# Work inside one call of a string or table function, which the instruction
# hook never sees: the functions count their work against the budget as they go.
for f in pattern-find pattern-match pattern-gmatch pattern-gsub pattern-pcall plain-find \
         gsub-replacement table-move table-insert table-sort; do
  refused $f "$spent"
done
# One action or one accuracy{} of a heavy frame: the core asks the lesson
# between slices of its work (core/cancel.h), each spent from the budget.
for f in heavy-run heavy-accuracy huge-frame effects-frame; do
  refused $f "$spent"
done
# The runner's own messages in the lesson's language (Lua's parser keeps its English).
refused unknown-call "nome desconhecido 'explode_the_scene'" pt
refused endless-loop "o orçamento de $budget unidades de trabalho da lição se esgotou" pt
refused recursion "recursão descontrolada" pt
refused memory "a lição usou mais de 16 MB de memória" pt
refused scene-outside "não é um caminho relativo para um arquivo .scene" pt
refused bytecode "o arquivo é Lua compilado (bytecode)" pt
# The budget is counted, not timed: a lesson checking a value after each
# pass of known work (tests/lesson/fixtures/budget.lua: 409 600 units a
# pass, a budget of 10.5 passes) passes exactly 10 checks and is stopped in
# the 11th pass; and a lesson running the debugger over and over
# (budget-debugger.lua) passes as many checks. The counts are read from the
# TAP output, idle here and again below beside two busy loops, at nice 19.
counts() { # counts [nice]: "PASSED-BUDGET PASSED-DEBUGGER" of the two lessons
  a=$(RAYSTEP_LESSON_BUDGET=4300800 $1 "$BIN" lesson --check --tap tests/lesson/fixtures/budget.lua 2>/dev/null |
      grep -c '^ok [0-9]* - tests/lesson/fixtures/budget.lua:[0-9]*: expect Tx$')
  b=$(RAYSTEP_LESSON_BUDGET=5000000 $1 "$BIN" lesson --check --tap tests/lesson/fixtures/budget-debugger.lua 2>/dev/null |
      grep -c '^ok [0-9]* - tests/lesson/fixtures/budget-debugger.lua:[0-9]*: expect Tx$')
  echo "$a $b"
}
idle=$(counts)
n=$((n + 1))
case "$idle" in
  "10 "[1-9]*) echo "ok $n - the budget is counted: 10 passes of 409 600 units fit 4 300 800, and ${idle#* } runs of the debugger fit 5 000 000" ;;
  *) echo "not ok $n - the budget's counts: $idle (want 10 and some runs of the debugger)" ;;
esac
# The same lessons beside two busy loops (one per core of a two-core
# machine): the same messages, the same counts.
sh -c 'while :; do :; done' & busy1=$!
sh -c 'while :; do :; done' & busy2=$!
trap 'kill $busy1 $busy2 2>/dev/null; rm -rf "$tmp"' EXIT
for f in swallowed-loop busy-debugger pattern-find pattern-gsub table-move huge-frame heavy-accuracy; do
  refused $f "$spent"
done
busy=$(counts "nice -n 19")
n=$((n + 1))
if [ "$busy" = "$idle" ]; then
  echo "ok $n - beside busy loops at nice 19 the budget stops the lessons at the same counts: $busy"
else
  echo "not ok $n - beside busy loops the counts are $busy, idle $idle"
fi
kill $busy1 $busy2; wait $busy1 $busy2 2>/dev/null
# The limits are the lesson's own work: a deck's pages are drawn and written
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
