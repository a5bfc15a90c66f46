#!/bin/sh
# tests/lesson/test_current_pixel.sh — a value on screen is the current
# pixel's: under effects, while pixel (10, 10) is being shaded, neither a
# lesson's value("color") nor the equations panel's line of the nearest
# object shows a colour (the snapshot's is not this pixel's yet); once the
# shading is over both show its own, #DADADA (worked out in
# tests/lesson/fixtures/shading-colour.lua). The panel's texts are read from
# the export's --layout-json. TAP output.
BIN=${RAYSTEP:-build/raystep}
n=0
ok() { n=$((n + 1)); echo "ok $n - $1"; }
no() { n=$((n + 1)); echo "not ok $n - $1"; }
T=$(mktemp -d /tmp/rs-current-XXXXXX)
trap 'rm -rf "$T"' EXIT
F=tests/lesson/fixtures/shading-colour.lua
out=$("$BIN" lesson --check $F 2>&1); st=$?
if [ "$st" = 0 ]; then ok "value(\"color\") is refused while shading, then the pixel's own: $(echo $out)"
else no "value(\"color\") while shading (status $st): $(echo $out)"; fi
# The same scene as a file; sub-step 3 of pixel (10, 10) has chosen the ball
# and not shaded it, sub-step 5 has written it.
sed -n '/^scene_text/,/^]]/p' $F | sed '1d;$d' >"$T/ball.scene"
line() { # the equations panel's line of the nearest object at sub-step $1
  "$BIN" export "$T/ball.scene" --pixel 10,10 --substep "$1" --panel equations -o "$T/eq.png" \
    --layout-json "$T/eq.json" >/dev/null 2>&1 &&
    python3 -c '
import json, sys
def walk(x):
    if isinstance(x, dict):
        for v in x.values(): yield from walk(v)
    elif isinstance(x, list):
        for v in x: yield from walk(v)
    elif isinstance(x, str): yield x
print("\n".join(t for t in walk(json.load(open(sys.argv[1]))) if "is nearest" in t))' "$T/eq.json"
}
got=$(line 3)
if [ "$got" = "★ object 0 (sphere) is nearest, at s = 0.8" ]; then ok "while shading the panel names the nearest object and no colour: $got"
else no "while shading the panel says: $got"; fi
got=$(line 5)
if [ "$got" = "★ object 0 (sphere) is nearest, at s = 0.8:  cor = #DADADA" ]; then ok "once shaded, the pixel's own colour: $got"
else no "once shaded the panel says: $got"; fi
echo "1..$n"
