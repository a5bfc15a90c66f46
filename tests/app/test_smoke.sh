#!/bin/sh
# tests/app/test_smoke.sh — the real raystep binary in a real X11 window on
# Xvfb: it opens, steps, writes what the window shows (read back from the
# renderer before presenting) and closes; the screenshot is compared with the
# checked-in reference. Prints TAP lines ("ok N - ...", "not ok N - ...").
#
# Tolerance: a pixel differs when a channel is off by more than 2% (ImageMagick
# `compare -metric AE -fuzz 2%`); at most 0.1% of the 1280×720 pixels (921)
# may differ, room for glyph anti-aliasing across FreeType versions and no
# more: a pixel of the 16×12 picture alone covers about 550 window pixels.
#
# Regenerate the reference (after a deliberate change to the window) with:
#   xvfb-run -a -s "-screen 0 1280x720x24" env SDL_VIDEODRIVER=x11 build/raystep \
#     scenes/lecture-16x12.scene --size 1280x720 --precision double --actions "$ACTIONS" \
#     --screenshot tests/app/ref/lecture-16x12-step.png
# with ACTIONS as below.
BIN=${RAYSTEP:-build/raystep}
OUT=${BUILD:-build}/test-logs/smoke
REF=tests/app/ref/lecture-16x12-step.png
SCENE=scenes/lecture-16x12.scene
ACTIONS="run-to-pixel:8:5,F11,F11"   # into pixel (9, 5): V built, the ground tested
XVFB='-screen 0 1280x720x24'
MAX_AE=921
mkdir -p "$OUT"
TAP_DIR=$OUT . tests/tap.sh # T = $OUT, n, check, LSAN_OPTIONS, LSAN_X11

if ! command -v xvfb-run >/dev/null 2>&1 || ! command -v compare >/dev/null 2>&1; then
  echo "ok 1 - # SKIP xvfb-run or ImageMagick's compare is not installed"
  exit 0
fi

# The reference shows double's numbers: --precision double is named, since
# `make test PREC=float` builds a program whose default is float.
shot() { # shot DRIVER FILE: the stepped frame through SDL's DRIVER under Xvfb
  rm -f "$2"
  xvfb-run -a -s "$XVFB" env LSAN_OPTIONS="$(if [ "$1" = x11 ]; then echo "$LSAN_X11"; else echo "$LSAN_OPTIONS"; fi)" SDL_VIDEODRIVER="$1" "$BIN" "$SCENE" --size 1280x720 \
    --precision double --actions "$ACTIONS" --screenshot "$2"
}
size_is() { [ "$(identify -format '%wx%h' "$1")" = "$2" ]; }
same() { # same A B: at most MAX_AE pixels differ by more than 2%
  ae=$(compare -metric AE -fuzz 2% "$1" "$2" "$OUT/diff.png" 2>&1 >/dev/null)
  echo "$ae pixels differ (at most $MAX_AE allowed); diff in $OUT/diff.png"
  [ "${ae%%[!0-9]*}" -le "$MAX_AE" ] 2>/dev/null
}
closes_on_term() { # the interactive loop runs, then quits cleanly on SIGTERM (SDL_QUIT)
  xvfb-run -a -s "$XVFB" sh -c '
    LSAN_OPTIONS="$LSAN_X11" SDL_VIDEODRIVER=x11 "$0" "$1" & pid=$!
    sleep 1.5
    kill -0 $pid || exit 3
    kill -TERM $pid
    wait $pid' "$BIN" "$SCENE"
}
no_display() { # exit status 1 and the advice, without a display
  msg=$(env -u DISPLAY -u WAYLAND_DISPLAY -u SDL_VIDEODRIVER "$BIN" "$SCENE" 2>&1)
  st=$?
  echo "$msg (status $st)"
  [ $st -eq 1 ] && echo "$msg" | grep -q 'no display; try: xvfb-run -a'
}
bad_scene() { # exit status 2 and the file named, before any window
  msg=$(xvfb-run -a -s "$XVFB" "$BIN" scenes/no-such.scene 2>&1)
  st=$?
  echo "$msg (status $st)"
  [ $st -eq 2 ] && echo "$msg" | grep -q 'no-such.scene'
}

check "an X11 window opens, steps and writes its screenshot" shot x11 "$OUT/x11.png"
check "the screenshot is the window's 1280x720" size_is "$OUT/x11.png" 1280x720
check "it matches $REF (fuzz 2%, at most $MAX_AE pixels)" same "$REF" "$OUT/x11.png"
check "the dummy driver draws the same frame" shot dummy "$OUT/dummy.png"
check "dummy and X11 frames agree" same "$OUT/x11.png" "$OUT/dummy.png"
check "the interactive loop runs and closes on SIGTERM with status 0" closes_on_term
check "without a display: status 1 and how to run it" no_display
check "a missing scene: status 2, naming the file" bad_scene
