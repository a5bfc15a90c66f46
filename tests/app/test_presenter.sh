#!/bin/sh
# tests/app/test_presenter.sh — the lesson presenter in a real X11 window on
# Xvfb, driven by its keys as a presenter's remote sends them: forwards
# (PgDn, Space, Right) and back (PgUp, Left, Backspace) reach the same
# step, pixel for pixel, however they get there; the narration is in the
# screenshot (its band compared with the checked-in reference); I opens the list of
# lessons/index and Enter plays the chosen one; L switches the language.
# TAP output.
#
# The reference is the narration's band only (the bottom 140 of the 720
# rows), so that the panels above may change without touching it. Tolerance
# as tests/app/test_smoke.sh: a channel off by more than 2% makes a pixel
# differ, at most 921 may. Regenerate it (after a deliberate change) with:
#   xvfb-run -a -s "-screen 0 1280x720x24" env SDL_VIDEODRIVER=x11 build/raystep \
#     lesson lessons/01-virtual-screen.lua --size 1280x720 --actions PgDn --screenshot s.png
#   convert s.png -crop 1280x140+0+580 +repage tests/app/ref/lesson-01-step2-narration.png
BIN=${RAYSTEP:-build/raystep}
OUT=${BUILD:-build}/test-logs/presenter
REF=tests/app/ref/lesson-01-step2-narration.png
L1=lessons/01-virtual-screen.lua
MAX_AE=921
mkdir -p "$OUT"
TAP_DIR=$OUT . tests/tap.sh # LSAN_OPTIONS, LSAN_X11
if ! command -v xvfb-run >/dev/null 2>&1 || ! command -v compare >/dev/null 2>&1; then
  echo "ok 1 - # SKIP xvfb-run or ImageMagick's compare is not installed"
  exit 0
fi
# Every screenshot in one X server: NAME LESSON ACTIONS [LANG]
xvfb-run -a -s "-screen 0 1280x720x24" sh -c '
  bin=$1; out=$2; shift 2
  while [ $# -ge 3 ]; do
    LSAN_OPTIONS="$LSAN_X11" SDL_VIDEODRIVER=x11 "$bin" --lang "$4" lesson "$2" --size 1280x720 --actions "$3" \
      --screenshot "$out/$1.png" >"$out/$1.log" 2>&1 || echo "exit $?" >>"$out/$1.log"
    shift 4
  done' sh "$BIN" "$OUT" \
  step0 "$L1" "" en \
  step2 "$L1" "PgDn" en \
  step2-back "$L1" "PgDn,Space,Right,Left,PgUp" en \
  step2-bs "$L1" "next,next,Backspace" en \
  step3 "$L1" "Space,Right" en \
  past-end "$L1" "next,next,next,next,next,next" en \
  last "$L1" "End" en \
  list "$L1" "I,Down" en \
  chosen "$L1" "I,Down,Return" en \
  lesson2 lessons/02-view-vector.lua "" en \
  pt "$L1" "PgDn,L" en \
  pt-direct "$L1" "PgDn" pt
n=0
ae() { compare -metric AE -fuzz 2% "$1" "$2" "$OUT/diff.png" 2>&1 >/dev/null | sed 's/[^0-9].*//'; }
check() { n=$((n + 1)); if eval "$2"; then echo "ok $n - $1"; else echo "not ok $n - $1"; fi; }
same() { [ -s "$OUT/$1.png" ] && [ -s "$OUT/$2.png" ] && [ "$(ae "$OUT/$1.png" "$OUT/$2.png")" = 0 ]; }
differ() { [ -s "$OUT/$1.png" ] && [ -s "$OUT/$2.png" ] && [ "$(ae "$OUT/$1.png" "$OUT/$2.png")" -gt 2000 ]; }
check "every screenshot written" '[ $(ls "$OUT"/*.png | wc -l) -ge 12 ] && ! grep -l exit "$OUT"/*.log'
check "PgDn moves on a step" 'differ step0 step2'
check "PgDn Space Right Left PgUp: back at the same step, pixel for pixel" 'same step2 step2-back'
check "Backspace goes back a step" 'same step2 step2-bs'
check "Space and Right move on too" 'differ step2 step3'
check "past the end the last step stays" 'same past-end last'
check "the list of lessons opens over the window" 'differ step0 list'
check "Enter plays the lesson chosen in the list" 'same chosen lesson2'
check "L switches to Portuguese at the same step" 'differ step2 pt && same pt pt-direct'
n=$((n + 1))
convert "$OUT/step2.png" -crop 1280x140+0+580 +repage "$OUT/step2-narration.png"
a=$(ae "$OUT/step2-narration.png" "$REF")
if [ -n "$a" ] && [ "$a" -le "$MAX_AE" ]; then echo "ok $n - the narration as in the reference ($a pixels differ)"
else echo "not ok $n - step 2's narration differs from $REF in ${a:-?} pixels (at most $MAX_AE): see $OUT/diff.png"; fi
