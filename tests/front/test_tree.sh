#!/bin/sh
# tests/front/test_tree.sh — why this colour in `raystep trace` and
# `raystep export`: the JSON's "tree" of pixels with a blocked shadow ray
# and two mirror bounces (tests/front/tree/why.scene), a glass ball's
# refractions, antialiasing's samples and a flat pixel, checked by
# tests/front/tree/check_tree.py against the definition in docs/effects.md;
# the readable form names a blocked light's removed term, in both languages;
# export --panel tree writes a picture, figure mode and PDF included, and
# its layout, and the window's with Y, hold the layout rules (check_layout.py).
# Prints TAP lines.
BIN=${RAYSTEP:-build/raystep}
TAP_NAME=tree . tests/tap.sh # $T, n and check

json() { # json SCENE PIXEL [ARGS...]: the tree of the trace checks
  s=$1; p=$2; shift 2
  "$BIN" trace "$s" --pixel "$p" --json "$@" >"$T/t.json" && python3 tests/front/tree/check_tree.py "$T/t.json"
}
check "why.scene 14,16: a blocked shadow ray, two mirror bounces" json tests/front/tree/why.scene 14,16
check "why.scene 12,14: both lights blocked" json tests/front/tree/why.scene 12,14
check "why.scene 14,16 in float and quad" sh -c "$(printf '%s' "
  $BIN trace tests/front/tree/why.scene --pixel 14,16 --json --precision float >$T/f.json &&
  python3 tests/front/tree/check_tree.py $T/f.json 1e-6 &&
  $BIN trace tests/front/tree/why.scene --pixel 14,16 --json --precision quad >$T/q.json &&
  python3 tests/front/tree/check_tree.py $T/q.json")"
check "refraction.scene 80,60: a glass ball's refracted rays" json scenes/refraction.scene 80,60
check "effects.scene 90,70: four samples averaged" json scenes/effects.scene 90,70
check "lecture-16x12.scene 8,6: a flat pixel, as written" json scenes/lecture-16x12.scene 8,6

removed() { # the readable form: the blocked light, its removed term
  "$BIN" trace tests/front/tree/why.scene --pixel 14,16 --lang "$1" >"$T/t.txt" &&
  grep -q "$2" "$T/t.txt" && grep -q "$3" "$T/t.txt"
}
check "trace: a blocked shadow ray and its removed term" removed en \
  "shadow ray to light 0: blocked by object 1" "removed 7.5 %"
check "trace --lang pt: the same in Portuguese" removed pt \
  "raio de sombra para a luz 0: bloqueado pelo objeto 1" "removido 7,5 %"

picture() { # export --panel tree ARGS... -o OUT: a file, whole
  out=$1; shift
  "$BIN" export tests/front/tree/why.scene --pixel 14,16 --panel tree "$@" -o "$T/$out" && test -s "$T/$out"
}
check "export --panel tree: a PNG" picture tree.png
check "export --panel tree --figure: a PDF figure" picture tree.pdf --figure --width 9cm
check "export --panel trees: refused" sh -c "! $BIN export tests/front/tree/why.scene --panel trees -o $T/x.png 2>/dev/null && ! test -e $T/x.png"
layout() { # the panel's texts: none over another, outside the panel or below the body size
  "$BIN" export tests/front/tree/why.scene --pixel 14,16 --panel tree "$@" -o "$T/l.png" --layout-json "$T/l.json" &&
  python3 tests/layout/check_layout.py "$T/l.json"
}
check "export --panel tree: its layout holds (800 × 600)" layout
check "export --panel tree: its layout holds (900 × 820, Portuguese)" layout --size 900x820 --lang pt
window() { # the window with Y: the tree's panel and the figure's tree rays keep the layout rules
  SDL_VIDEODRIVER=dummy "$BIN" tests/front/tree/why.scene --actions "run-to-pixel:14:16,ray-tree" \
    --theme "$1" --size 1280x720 --screenshot "$T/w.png" --layout-json "$T/w.json" &&
  python3 tests/layout/check_layout.py "$T/w.json"
}
check "the window with Y: its layout holds (dark)" window dark
check "the window with Y: its layout holds (light)" window light
