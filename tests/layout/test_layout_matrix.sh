#!/bin/sh
# tests/layout/test_layout_matrix.sh — the schematic's labels over every
# scene of scenes/ at the four classroom sizes, in English and Portuguese,
# at a sample of steps: no two labels intersect and no label covers a mark
# it does not name (layout_matrix.py check, one TAP line per scene, size
# and language); and, stepping through four pixels of three scenes, no label
# moves more than 3 pixels from one sub-step to the next unless the mark it
# names moved (layout_matrix.py steady), nor from one step of the camera's
# construction to the next (steady-camera). Prints TAP lines.
RAYSTEP=${RAYSTEP:-build/raystep}; export RAYSTEP
# A sanitizer's build draws several times slower and checks memory, not the
# layout, which is the plain build's to check: it draws one step a scene.
case ${BUILD:-build} in *san*) LAYOUT_MATRIX_QUICK=1; export LAYOUT_MATRIX_QUICK ;; esac
TAP_NAME=layout-matrix . tests/tap.sh
python3 tests/layout/layout_matrix.py check >"$T/matrix"
st=$?
cat "$T/matrix"
n=$(grep -c '^\(not \)\?ok ' "$T/matrix")
if [ "$st" -ne 0 ] && ! grep -q '^not ok ' "$T/matrix"; then
  n=$((n + 1)); echo "not ok $n - layout_matrix.py check ran (exit $st)"
fi
steady() { python3 tests/layout/layout_matrix.py steady "$@"; }
check "lecture-16x12, pixel (8, 6): the labels keep their places from sub-step to sub-step" \
  steady scenes/lecture-16x12.scene 8 6
check "lecture-16x12: the labels keep their places through the camera's construction" \
  python3 tests/layout/layout_matrix.py steady-camera scenes/lecture-16x12.scene
if [ -z "$LAYOUT_MATRIX_QUICK" ]; then
  check "lecture, pixel (160, 120): the labels keep their places" steady scenes/lecture.scene 160 120
  check "lecture, pixel (5, 125), a far hit on the ground: the labels keep their places" \
    steady scenes/lecture.scene 5 125
  check "shapes, pixel (5, 5): the labels keep their places" steady scenes/shapes.scene 5 5
  check "shadows: the labels keep their places through the camera's construction" \
    python3 tests/layout/layout_matrix.py steady-camera scenes/shadows.scene
fi
# the legend gives the lecture's words once, in the view's language, each
# name with its symbol and whole (no-break spaces: it wraps between entries)
legend() {
  "$RAYSTEP" export scenes/lecture-16x12.scene --pixel 8,6 --size 1024x768 --lang "$1" -o "$T/l.png" \
    --layout-json "$T/l.json" &&
    python3 -c 'import json, sys
r = json.load(open(sys.argv[1]))
s = [t["text"] for t in r["texts"] if t["panel"] == "schematic" and t["role"] == "label"]
legend = [t for t in s if t.startswith("Po\u00a0OBS")]
print(legend)
whole = sys.argv[2].replace(" ", "\u00a0")
sys.exit(0 if len(legend) == 1 and whole in legend[0] and not any("(" in t for t in s) else 1)' \
      "$T/l.json" "$2"
}
check "the legend under the figure, in English" legend en "VV view vector"
check "the legend under the figure, in Portuguese" legend pt "VV Vetor de Visão"
check "the legend keeps the lecture's names whole, in Portuguese" legend pt "DYTF vetores‑deslocamento"
