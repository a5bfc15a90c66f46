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

# A value with control bytes and a byte that is not UTF-8 is quoted escaped,
# "\xNN" as rs_utf8_escape writes it, in the exact line each option says;
# and a whole number an int cannot hold is refused, not wrapped (4294967360
# is 2^32 + 64, which an int narrows to 64).
says_line() { # says_line STATUS LINE ARGS...: exits with STATUS, stderr is exactly LINE
  want=$1 line=$2; shift 2
  msg=$(SDL_VIDEODRIVER=dummy "$BIN" "$@" 2>&1 >/dev/null); st=$?
  echo "$msg (status $st)"
  [ "$st" -eq "$want" ] && [ "$msg" = "$line" ]
}
hostile=$(printf 'a\033[31mb\377')
check "--theme quotes its value escaped" says_line 2 \
  "raystep: --theme: bad value 'a\\x1B[31mb\\xFF'; valid: dark, light" --theme "$hostile"
check "--size quotes its value escaped" says_line 2 \
  "raystep: --size: bad value 'a\\x1B[31mb\\xFF'; valid: WIDTHxHEIGHT, each 64 to 8192, e.g. 1024x768, 1280x720, 1920x1080" \
  --size "$hostile"
check "--export-format quotes its value escaped" says_line 2 \
  "raystep: --export-format: bad value 'a\\x1B[31mb\\xFF'; valid: png, svg, pdf" --export-format "$hostile"
check "--bench quotes its value escaped" says_line 2 \
  "raystep: --bench: bad value 'a\\x1B[31mb\\xFF'; valid: a number of steps, 1 to 1000000" --bench "$hostile"
check "an unknown option is quoted escaped" says_line 2 \
  "raystep: unknown option '-a\\x1B[31mb\\xFF' for the window" "-$hostile"
check "the lesson window's --theme quotes its value escaped" says_line 2 \
  "raystep: --theme: bad value 'a\\x1B[31mb\\xFF'" lesson --theme "$hostile"
check "--size 4294967360x100 is refused, not read as 64x100" says_line 2 \
  "raystep: --size: bad value '4294967360x100'; valid: WIDTHxHEIGHT, each 64 to 8192, e.g. 1024x768, 1280x720, 1920x1080" \
  --size 4294967360x100
check "--bench 4294967297 is refused, not read as 1" says_line 2 \
  "raystep: --bench: bad value '4294967297'; valid: a number of steps, 1 to 1000000" --bench 4294967297
check "the lesson window's --size 100x4294967360 is refused" says_line 2 \
  "raystep: --size: bad value '100x4294967360'" lesson --size 100x4294967360
check "--actions with an int's overflow is refused" says_line 2 \
  "raystep: --actions: 'run-to-pixel:4294967299:1' is neither a key (F10, Shift+F11, Space...) nor an action (step-into, run-to-pixel:X:Y...)" \
  --size 320x240 --actions "run-to-pixel:4294967299:1"
check "--actions orbit:nan:0 is refused" says_line 2 \
  "raystep: --actions: 'orbit:nan:0' is neither a key (F10, Shift+F11, Space...) nor an action (step-into, run-to-pixel:X:Y...)" \
  --size 320x240 --actions "orbit:nan:0"
check "--actions schematic-zoom:1e308 is drawn at the limit, at once" \
  sh -c 'SDL_VIDEODRIVER=dummy timeout 20 "$0" --size 320x240 --actions "schematic-zoom:1e308" --screenshot "$1" && [ -s "$1" ]' \
  "$BIN" "$OUT/zoomed.png"
