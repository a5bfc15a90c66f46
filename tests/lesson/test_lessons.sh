#!/bin/sh
# tests/lesson/test_lessons.sh — every lesson passes `raystep lesson --check`
# (each asserts the values it teaches), in English and in Portuguese; every
# lessons/*.lua is listed in lessons/index and has its screenshot in
# docs/lessons/. TAP output.
BIN=${RAYSTEP:-build/raystep}
# A lesson's wall-time guard is 1 s (docs/lessons.md), room enough in
# double; long double's x87 arithmetic is a few times slower and quad's, done
# in software, 30 to 80 times (docs/accuracy.md), so where make test
# PREC=long or PREC=quad makes them the default the guard grows with them,
# as make test-valgrind raises it for valgrind's slowness.
case ${PREC:-double} in
  long) RAYSTEP_LESSON_SECONDS=${RAYSTEP_LESSON_SECONDS:-10}; export RAYSTEP_LESSON_SECONDS ;;
  quad) RAYSTEP_LESSON_SECONDS=${RAYSTEP_LESSON_SECONDS:-100}; export RAYSTEP_LESSON_SECONDS ;;
esac
n=0
ok() { n=$((n + 1)); echo "ok $n - $1"; }
no() { n=$((n + 1)); echo "not ok $n - $1"; }
for f in lessons/*.lua; do
  base=$(basename "$f" .lua)
  for lang in en pt; do
    if out=$("$BIN" --lang $lang lesson --check "$f" 2>&1); then ok "$f ($lang): $out"
    else no "$f ($lang): $out"; fi
  done
  if grep -qx "$base.lua" lessons/index; then ok "$f is in lessons/index"; else no "$f is not in lessons/index"; fi
  if [ -s "docs/lessons/$base.png" ]; then ok "$f has docs/lessons/$base.png"; else no "$f has no screenshot docs/lessons/$base.png"; fi
done
# precision() names the build --precision chose; a bad one is refused.
P=tests/lesson/fixtures/precision.lua
if out=$("$BIN" lesson --check $P --precision float 2>&1); then ok "lesson --check ... --precision float runs in float: $out"
else no "lesson --check ... --precision float: $out"; fi
out=$("$BIN" lesson --check $P --precision double 2>&1 | head -n 1) # the line above "0 passed, 1 failed"
case "$out" in "$P:1: runs in double") ok "with --precision double it runs in double: $out" ;;
  *) no "with --precision double: $out" ;; esac
# Without it, in the program's default: double, or what `make test PREC=...` built.
DEFAULT=${PREC:-double}
out=$("$BIN" lesson --check $P 2>&1 | head -n 1)
case "$DEFAULT:$out" in "float:$P: 1 step, 0 slides: every expectation holds" | "$DEFAULT:$P:1: runs in $DEFAULT")
  ok "without --precision it runs in $DEFAULT: $out" ;;
  *) no "without --precision (the default is $DEFAULT): $out" ;; esac
if "$BIN" lesson --check $P --precision half >/dev/null 2>&1; then no "--precision half is accepted"
else ok "--precision half is refused"; fi
# expect()'s tolerance: an expectation written to double's digits holds in
# every precision, one off by more than 64ε does not (docs/lessons.md).
T=tests/lesson/fixtures/tolerance.lua
for p in float double long quad; do
  out=$("$BIN" lesson --check $T --precision $p 2>&1); st=$?
  case "$st:$out" in "2:$T:13: expected DXTV.x = 0.92848669"*) ok "in $p the first expectation holds, the second fails: $out" ;;
    *) no "in $p (status $st): $out" ;; esac
done
# What the panels show, by name, in every precision: an object's X, N and
# kind in a flat scene, delta and NdotL for Δ and N·L, whole numbers as Lua
# integers (tests/lesson/fixtures/names.lua works the values out).
for p in float double long quad; do
  out=$("$BIN" lesson --check tests/lesson/fixtures/names.lua --precision $p 2>&1); st=$?
  if [ "$st" = 0 ]; then ok "names.lua holds in $p: $(echo $out)"; else no "names.lua in $p (status $st): $(echo $out)"; fi
done
# A tolerance of 0 asks for every digit, and says so, and in which
# precision: float's nearest to 10/√116 = 0.92847669088525941 (double's, as
# python3 prints '%.17g' % (10 / math.sqrt(116))) is 0.92847669124603271
# (struct.unpack('f', struct.pack('f', x))), which float's DXTV.x is.
X=tests/lesson/fixtures/exact.lua
out=$("$BIN" lesson --check $X --precision float 2>&1 >/dev/null); st=$?
case "$st:$out" in "2:$X:11: expected DXTV.x = 0.92847669088525941 ± 0 in float, got 0.92847669124603271")
  ok "a tolerance of 0 failing in float says ± 0 and in float: $out" ;;
  *) no "a tolerance of 0 in float (status $st): $out" ;; esac
# A lesson deep in a folder is named whole in its messages: Lua cuts a
# chunk's name to its last few dozen bytes behind "...", in its own errors
# and in the runner's (the time limit's "FILE:LINE:").
D=$(mktemp -d "/tmp/rs-a-course-folder-with-a-rather-long-name-XXXXXX")
mkdir -p "$D/lessons/week-03-the-nearest-hit"
L=$D/lessons/week-03-the-nearest-hit/bad.lua
printf 'title{en="t", pt="t"}\nlocal t = nil\nlocal y = t.y\n' >"$L"
out=$("$BIN" lesson --check "$L" 2>&1)
case "$out" in "$L:3: "*) ok "an error of Lua's names the whole path: $out" ;;
  *) no "an error of Lua's names its file: $out" ;; esac
printf 'title{en="t", pt="t"}\nwhile true do end\n' >"$L"
out=$(RAYSTEP_LESSON_SECONDS=0.2 "$BIN" lesson --check "$L" 2>&1)
case "$out" in "$L:2: "*) ok "the time limit names the whole path: $out" ;;
  *) no "the time limit names its file: $out" ;; esac
rm -rf "$D"
# A prediction whose answer the window shows before its reveal fails at the
# predict's line, the answer written as the panels write it in each language
# (docs/lessons.md "Predictions"): the corner ray of pixel (0, 0) is VV0,
# (−10.19, 2.664, −8.455), which the code panel prints.
F=tests/lesson/fixtures/shows-answer.lua
out=$("$BIN" --lang en lesson --check $F 2>&1); st=$?
case "$st:$out" in "2:$F:6: predict: its answer −10.19 is on the screen before the reveal, in code: “VV0"*"−10.19,"*)
  ok "a prediction whose answer is on the screen fails at its line: $out" ;;
  *) no "a prediction whose answer is on the screen (status $st): $out" ;; esac
out=$("$BIN" --lang pt lesson --check $F 2>&1); st=$?
case "$st:$out" in "2:$F:6: "*"−10,19"*"“VV0"*"−10,19;"*"2,664;"*"−8,455)"*) ok "in Portuguese, with its decimal comma: $out" ;;
  *) no "in Portuguese (status $st): $out" ;; esac
W=tests/lesson/fixtures/whole-answer.lua
out=$("$BIN" lesson --check $W 2>&1); st=$?
case "$st:$out" in "2:$W:4: "*"conceal"*) ok "a sign to predict must say what it conceals: $out" ;;
  *) no "a sign with no conceal (status $st): $out" ;; esac
# The same prediction hiding its answer passes, and fails with its conceal taken out.
C=tests/lesson/fixtures/conceal.lua
if out=$("$BIN" lesson --check $C 2>&1); then ok "a prediction that conceals its answer passes: $out"
else no "a prediction that conceals its answer: $out"; fi
D=$(mktemp -d)
mkdir "$D/lessons" && ln -s "$PWD/scenes" "$D/scenes"
sed '/^  conceal = /d' $C >"$D/lessons/c.lua"
out=$("$BIN" lesson --check "$D/lessons/c.lua" 2>&1); st=$?
case "$st:$out" in "2:$D/lessons/c.lua:15: predict: its answer 0.6 is on the screen"*) ok "without its conceal it fails: $out" ;;
  *) no "without its conceal (status $st): $out" ;; esac
# Each lesson's predictions pass only with what they conceal: taken out,
# the first one fails at its line (a sign or an object's number for the
# want of a conceal, a value for being on the screen).
for f in 03-dxtv-dytv 04-physical-screen 05-initial-vector 09-light; do
  sed '/^  conceal = /d' lessons/$f.lua >"$D/lessons/$f.lua"
  line=$(grep -n '^predict' "$D/lessons/$f.lua" | head -n 1 | cut -d: -f1)
  for lang in en pt; do
    out=$("$BIN" --lang $lang lesson --check "$D/lessons/$f.lua" 2>&1); st=$?
    case "$st:$out" in "2:$D/lessons/$f.lua:$line: predict: "*) ok "$f ($lang) without its conceal fails at line $line: $out" ;;
      *) no "$f ($lang) without its conceal (status $st): $out" ;; esac
  done
done
rm -rf "$D"
# A text answer is looked for as a word: "creen" is not in the picture's
# title "Physical screen", "screen" is.
D=$(mktemp -d)
for w in creen screen; do
  printf 'scene_text "observer 0 0 5\\ntarget 0 0 0\\nangle 40\\nscreen 4 4\\n"\npredict { en = "Which word?", answer = "%s", actual = function() return "%s" end }\n' \
    $w $w >"$D/$w.lua"
done
if out=$("$BIN" lesson --check "$D/creen.lua" 2>&1); then ok "a text answer inside a longer word is not found: $out"
else no "\"creen\" inside \"screen\": $out"; fi
out=$("$BIN" lesson --check "$D/screen.lua" 2>&1); st=$?
case "$st:$out" in "2:$D/screen.lua:2: predict: its answer screen is on the screen before the reveal, in image: “Physical screen"*) ok "a text answer the picture's title shows is found: $out" ;;
  *) no "\"screen\" in the picture's title (status $st): $out" ;; esac
rm -rf "$D"
