#!/bin/sh
# tests/app/test_messages.sh — what the window's command line says when it is
# given a bad value, and that the default scene is found from any folder.
# Prints TAP lines. The window runs on SDL's dummy driver (no display needed).
BIN=${RAYSTEP:-build/raystep}
case "$BIN" in /*) ;; *) BIN=$(pwd)/$BIN ;; esac
OUT=${BUILD:-build}/test-logs/messages
mkdir -p "$OUT"
OUT=$(cd "$OUT" && pwd)
TAP_DIR=$OUT . tests/tap.sh # T = $OUT, n, check, LSAN_OPTIONS, LSAN_X11
says() { # says STATUS TEXT ARGS...: exits with STATUS and prints TEXT on stderr
  want=$1 text=$2; shift 2
  msg=$(SDL_VIDEODRIVER=dummy "$BIN" "$@" 2>&1 >/dev/null); st=$?
  echo "$msg (status $st)"
  [ "$st" -eq "$want" ] && printf '%s\n' "$msg" | grep -qF -- "$text"
}
from_elsewhere() { # the default scene, run from a folder that has no scenes/
  cd /tmp && SDL_VIDEODRIVER=dummy "$BIN" --size 320x240 --actions End --screenshot "$OUT/elsewhere.png" &&
    [ -s "$OUT/elsewhere.png" ]
}

check "a bad --lang lists the valid ones" says 2 "unknown language 'xx' (en or pt)" --lang xx
check "a bad --theme lists the valid ones" says 2 "bad value 'blue'; valid: dark, light" --theme blue
check "a bad --size lists what is valid" says 2 "valid: WIDTHxHEIGHT, each 64 to 8192" --size 3
check "run-to-pixel off the screen exits 2, naming the action" \
  says 2 "run-to-pixel:999:5: pixel (999, 5) is off the 320×240 screen" --actions "run-to-pixel:999:5"
check "the default scene is found from another folder" from_elsewhere
printf 'sphere center 0 1 0 radius 0,5 color 1 1 1\n' >"$OUT/comma.scene"
check "a decimal comma gets a hint to write 0.5" \
  says 2 "comma.scene:1:28: expected a number after 'radius', found '0,5'; write 0.5" "$OUT/comma.scene"
