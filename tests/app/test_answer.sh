#!/bin/sh
# tests/app/test_answer.sh — a prediction in the lesson window: what it
# conceals is in none of the texts drawn before its reveal and is after
# (the layout report's texts, docs/layout-report.md); in student mode
# (--student, or the action "student") a choice given by its key or a
# number typed is said right or wrong before the reveal, and the class mode
# offers nothing; the lessons' list names the keys it has. Headless (SDL's
# dummy driver), TAP output.
BIN=${RAYSTEP:-build/raystep}
OUT=${BUILD:-build}/test-logs/answer
mkdir -p "$OUT"
n=0
ok() { n=$((n + 1)); echo "ok $n - $1"; }
no() { n=$((n + 1)); echo "not ok $n - $1"; }
# shot NAME LESSON ACTIONS [OPTION]: the window's layout report in $OUT/NAME.json
shot() {
  SDL_VIDEODRIVER=dummy "$BIN" --lang en lesson "$2" --size 1280x720 --actions "$3" $4 \
    --screenshot "$OUT/$1.png" --layout-json "$OUT/$1.json" >"$OUT/$1.log" 2>&1
}
has() { grep -q "\"text\": \"$2" "$OUT/$1.json"; }
C=tests/lesson/fixtures/conceal.lua
# N·L = L.z = 3/5 for the light at (0, 4, 4) seen from X = (0, 0, 1).
shot question $C "" && shot reveal $C "next"
if has question "light 0: N·L = ?" && ! grep -q 'N·L = 0.6' "$OUT/question.json"; then
  ok "before the reveal the equations panel draws N·L as ?, and 0.6 nowhere"
else no "before the reveal N·L is hidden (see $OUT/question.json)"; fi
if has reveal "light 0: N·L = 0.6"; then ok "after the reveal it draws N·L = 0.6"
else no "after the reveal N·L = 0.6 is drawn (see $OUT/reveal.json)"; fi
L3=lessons/03-dxtv-dytv.lua # its second step asks whether DYTV points up (it does: DYTV.y = 0.98)
shot up $L3 "next,choose:1" --student; shot down $L3 "next,choose:2" --student
shot class $L3 "next,choose:1"; shot toggled $L3 "student,next,choose:1"; shot offer $L3 "next" --student
if has up "✔ right" && ! has up "✘"; then ok "student mode: choice 1 (up) is right"; else no "choice 1 is right"; fi
if has down "✘ not this one" && ! has down "✔"; then ok "student mode: choice 2 (down) is wrong"
else no "choice 2 is wrong"; fi
if has offer "1  up" && has offer "2  down" && ! has offer "✔" && ! has offer "✘"; then
  ok "the question offers its choices and says nothing before an answer"
else no "the choices are offered"; fi
if ! grep -q '"answer"' "$OUT/class.json" && ! has class "✔"; then ok "class mode offers no choices"
else no "class mode offers nothing"; fi
if has toggled "✔ right"; then ok "the action student turns student mode on"; else no "student toggles"; fi
# lesson 2 asks |VV| = √120 = 10.954: typed to the digits given
L2=lessons/02-view-vector.lua
shot typed $L2 "next,answer:10.95" --student; shot typed-off $L2 "next,answer:10.9" --student
shot typed-bad $L2 "next,answer:-" --student
if has typed "✔ right"; then ok "10.95 answers |VV| = 10.954"
else no "a typed 10.95 is right"; fi
if has typed-off "✘ not this one"; then ok "10.9 does not (10.954 is 11.0 to one decimal)"; else no "10.9 is wrong"; fi
if has typed-bad "not a number"; then ok "a lone minus is not a number"; else no "a lone minus is refused"; fi
# ten lessons in lessons/index: the list says 1–9 and 0, and 0 plays the tenth
shot list $L2 "index"; shot tenth $L2 "index,choose:10"
if has list "Lessons (Up, Down, Enter or 1–9, 0; I closes)"; then ok "the list names keys 1–9 and 0"
else no "the list's keys (see $OUT/list.json)"; fi
if grep -q '"text": "[^"]*10\. [^"]*step 1 of' "$OUT/tenth.json"; then ok "choose:10 plays the tenth lesson"
else no "the tenth lesson is reached"; fi
