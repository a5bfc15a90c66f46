#!/bin/sh
# tests/app/test_precision.sh — the one program's precisions from the
# outside: the window handed from build to build by Shift+P (the same frame
# as a window opened in that precision, the status bar naming it), the error
# view (Shift+H) and the numbers side by side (C) under Xvfb, and `trace --json`
# with every digit of long and quad. Prints TAP lines.
#
# Screenshots are compared exactly (ImageMagick `compare -metric AE`, no
# fuzz): the same build drawing the same state draws the same pixels.
BIN=${RAYSTEP:-build/raystep}
OUT=${BUILD:-build}/test-logs/precision
SCENE=scenes/lecture-16x12.scene
XVFB='-screen 0 1280x720x24'
mkdir -p "$OUT"
TAP_DIR=$OUT . tests/tap.sh # T = $OUT, n, check, LSAN_OPTIONS, LSAN_X11

# ---- trace --json: every digit ------------------------------------------------
digits() { # digits PRECISION: significant digits of V's x in trace --json
  "$BIN" trace "$SCENE" --pixel 14,8 --json --precision "$1" | python3 -c '
import re, sys
t = sys.stdin.read()
x = re.search(r"\"V\": \[\s*(-?[0-9.]+(?:e[-+]?[0-9]+)?)", t).group(1)
print(len(re.sub(r"^[-0.]*", "", x.split("e")[0].replace(".", ""))))'
}
full_digits() { # float and double as a double round-trips (17), long 21, quad 36
  for p in double:17 long:21 quad:36; do
    got=$(digits "${p%:*}") || return 1
    echo "${p%:*}: $got digits"
    [ "$got" -eq "${p#*:}" ] || return 1
  done
}
same_numbers() { # quad's V and s are double's within double's rounding, and parse as JSON
  "$BIN" trace "$SCENE" --pixel 14,8 --json --precision double >"$OUT/d.json" &&
  "$BIN" trace "$SCENE" --pixel 14,8 --json --precision quad >"$OUT/q.json" &&
  python3 - "$OUT/d.json" "$OUT/q.json" <<'PY'
import json, sys
d, q = (json.load(open(f)) for f in sys.argv[1:])
# V = VV0 + (x+1/2)DXTF + (y+1/2)DYTF in double: a few roundings of terms as
# large as VV0, so within 8 epsilon of |VV0| (2^-52 each); s = -b/a likewise
# within 8 epsilon of itself over |a|'s cancellation, taken as 1e-14.
tol = 8 * 2.0**-52 * max(abs(c) for c in q["camera"]["VV0"])
for a, b in zip(d["ray"]["V"], q["ray"]["V"]):
    assert abs(a - b) <= tol, (a, b, tol)
assert abs(d["hit"]["s"] - q["hit"]["s"]) <= 1e-14 * abs(q["hit"]["s"]), (d["hit"], q["hit"])
print("double and quad agree: V within %.3g, s within 1e-14 of s" % tol)
PY
}
check "trace --json prints every digit: 17 in double, 21 in long, 36 in quad" full_digits
check "trace --json in quad agrees with double within double's rounding" same_numbers

if ! command -v xvfb-run >/dev/null 2>&1 || ! command -v compare >/dev/null 2>&1; then
  echo "ok $((n + 1)) - # SKIP xvfb-run or ImageMagick's compare is not installed"
  exit 0
fi

# ---- the window --------------------------------------------------------------
shot() { # shot FILE ARGS...: the window after ARGS under Xvfb
  f=$1; shift
  rm -f "$f"
  xvfb-run -a -s "$XVFB" env LSAN_OPTIONS="$LSAN_X11" SDL_VIDEODRIVER=x11 "$BIN" "$SCENE" --size 1280x720 "$@" --screenshot "$f"
}
ae() { compare -metric AE "$1" "$2" "$OUT/diff.png" 2>&1 >/dev/null; }
same() { a=$(ae "$1" "$2"); echo "$a pixels differ"; [ "$a" = 0 ]; }
top() { convert "$1" -crop 1280x680+0+0 +repage "$2"; } # all but the status bar
colour_count() { # colour_count FILE #RRGGBB: pixels of that colour in the picture panel
  convert "$1" -crop 430x340+0+0 +repage -fill black +opaque "$2" -fill white -opaque "$2" \
    -format '%[fx:round(mean*w*h)]' info:
}
A="run-to-pixel:8:5,F11"
D="--precision double" # named: make test PREC=float builds a program whose default is float
hand_over() { # Shift+P from double: the frame of a window opened in long
  shot "$OUT/p.png" $D --actions "$A,Shift+P" && shot "$OUT/long.png" --precision long --actions "$A" &&
  same "$OUT/p.png" "$OUT/long.png"
}
status_bar_only() { # double and long differ in the status bar alone (it names the precision)
  shot "$OUT/double.png" $D --actions "$A" || return 1
  diff_px=$(ae "$OUT/double.png" "$OUT/long.png"); echo "whole window: $diff_px pixels differ"
  [ "$diff_px" -gt 0 ] || return 1
  top "$OUT/double.png" "$OUT/dt.png" && top "$OUT/long.png" "$OUT/lt.png" && same "$OUT/dt.png" "$OUT/lt.png"
}
round_trip() { # four presses go float, double... back to double, at the same step
  shot "$OUT/p4.png" $D --actions "$A,Shift+P,Shift+P,Shift+P,Shift+P" && same "$OUT/p4.png" "$OUT/double.png"
}
by_name() { # precision:quad, and the keys after it pressed in quad
  shot "$OUT/q1.png" --actions "run-to-pixel:8:5,precision:quad,F11" &&
  shot "$OUT/q2.png" --precision quad --actions "$A" && same "$OUT/q1.png" "$OUT/q2.png"
}
error_view() { # Shift+H: quad against itself is all the scale's bottom; float is not
  shot "$OUT/hq.png" --precision quad --actions "$A,Shift+H" && shot "$OUT/hf.png" --precision float --actions "$A,Shift+H" || return 1
  q=$(colour_count "$OUT/hq.png" '#440154'); f=$(colour_count "$OUT/hf.png" '#440154')
  echo "pixels at the scale's bottom (#440154): quad $q, float $f"
  # the picture panel is the top-left 379 × 271 at 1280 × 720 (layout.c):
  # quad fills its cells, over 17000 pixels, with the scale's bottom colour
  [ "$q" -gt 10000 ] && [ "$f" -lt "$((q / 4))" ] && ! same "$OUT/hq.png" "$OUT/q2.png" >/dev/null
}
compare_view() { # C: the equations panel changes, the picture does not
  shot "$OUT/c.png" $D --actions "$A,C" || return 1
  convert "$OUT/c.png" -crop 430x340+0+0 +repage "$OUT/ci.png" &&
  convert "$OUT/double.png" -crop 430x340+0+0 +repage "$OUT/di.png" && same "$OUT/ci.png" "$OUT/di.png" || return 1
  convert "$OUT/c.png" -crop 440x660+830+30 +repage "$OUT/ce.png" &&
  convert "$OUT/double.png" -crop 440x660+830+30 +repage "$OUT/de.png" && ! same "$OUT/ce.png" "$OUT/de.png"
}
check "Shift+P hands the window to the next precision at the same step" hand_over
check "the status bar names the precision, nothing else changes" status_bar_only
check "four Shift+P come back to double at the same step" round_trip
check "precision:quad names the precision; later keys act in quad" by_name
check "Shift+H: the error map, exact in quad, not in float" error_view
check "C: the numbers side by side in the equations panel" compare_view
