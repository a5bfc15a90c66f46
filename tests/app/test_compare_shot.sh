#!/bin/sh
# tests/app/test_compare_shot.sh — the compare window (raystep compare) of
# the real binary with SDL's dummy driver: the lecture as written against
# fixed on scenes/lecture-16x12.scene, stepped into pixel (9, 5), written as
# a screenshot and compared with the checked-in reference; then what it
# refuses. Prints TAP lines.
#
# Tolerance, as tests/app/test_smoke.sh's: a pixel differs when a channel is
# off by more than 2% (ImageMagick `compare -metric AE -fuzz 2%`); at most
# 0.1% of the 1280×720 pixels (921) may differ, room for glyph anti-aliasing
# across FreeType versions: a pixel of either 16×12 picture alone covers
# some 280 window pixels, a difference mark some 40.
#
# Regenerate the reference (after a deliberate change to the window) with:
#   SDL_VIDEODRIVER=dummy build/raystep compare scenes/lecture-16x12.scene \
#     --left="--as-written --precision double" --right="--precision double" \
#     --size=1280x720 --actions="$ACTIONS" --screenshot=tests/app/ref/compare-16x12.png
# with ACTIONS as below.
BIN=${RAYSTEP:-build/raystep}
OUT=${BUILD:-build}/test-logs/compare-shot
REF=tests/app/ref/compare-16x12.png
SCENE=scenes/lecture-16x12.scene
ACTIONS="run-to-pixel:8:5,F11,F11"   # into pixel (9, 5) on both sides
MAX_AE=921
mkdir -p "$OUT"
TAP_DIR=$OUT . tests/tap.sh

if ! command -v compare >/dev/null 2>&1; then
  echo "ok 1 - # SKIP ImageMagick's compare is not installed"
  exit 0
fi

shot() { # shot FILE SIZE: the stepped compare window
  rm -f "$1"
  SDL_VIDEODRIVER=dummy "$BIN" compare "$SCENE" --left="--as-written --precision double" \
    --right="--precision double" --size="$2" --actions="$ACTIONS" --screenshot="$1"
}
size_is() { [ "$(identify -format '%wx%h' "$1")" = "$2" ]; }
same() { # same A B: at most MAX_AE pixels differ by more than 2%
  ae=$(compare -metric AE -fuzz 2% "$1" "$2" "$OUT/diff.png" 2>&1 >/dev/null)
  echo "$ae pixels differ (at most $MAX_AE allowed); diff in $OUT/diff.png"
  [ "${ae%%[!0-9]*}" -le "$MAX_AE" ] 2>/dev/null
}
refuses() { # refuses WORD: a one-column key in --actions: status 2, its reason, no screenshot
  rm -f "$OUT/refused.png"
  msg=$(SDL_VIDEODRIVER=dummy "$BIN" compare "$SCENE" --size=640x360 --actions="F10,$1" \
    --screenshot="$OUT/refused.png" 2>&1)
  st=$?
  echo "$msg (status $st)"
  [ $st -eq 2 ] && echo "$msg" | grep -q 'not in the compare window' && [ ! -e "$OUT/refused.png" ]
}
spaced() { # the window's options with their values in the next word, as the one-column window takes them
  rm -f "$OUT/spaced.png"
  SDL_VIDEODRIVER=dummy "$BIN" compare "$SCENE" --left "--as-written" --right "--precision float" \
    --size 640x360 --actions "F10,G" --screenshot "$OUT/spaced.png" && size_is "$OUT/spaced.png" 640x360
}
no_display() { # without a display: status 1 and how to run it
  msg=$(env -u DISPLAY -u WAYLAND_DISPLAY -u SDL_VIDEODRIVER "$BIN" compare "$SCENE" 2>&1)
  st=$?
  echo "$msg (status $st)"
  [ $st -eq 1 ] && echo "$msg" | grep -q 'no display; try: xvfb-run -a'
}

check "the compare window steps both columns and writes its screenshot" shot "$OUT/compare.png" 1280x720
check "the screenshot is the window's 1280x720" size_is "$OUT/compare.png" 1280x720
check "it matches $REF (fuzz 2%, at most $MAX_AE pixels)" same "$REF" "$OUT/compare.png"
check "at 1920x1080 too" shot "$OUT/compare-1080.png" 1920x1080
check "W (the lecture as printed) is refused: the columns would read alike" refuses W
check "Shift+P is refused" refuses Shift+P
check "--size 640x360 --actions \"F10,G\" --screenshot FILE: values as separate words" spaced
check "without a display: status 1 and how to run it" no_display
