#!/bin/sh
# tests/front/test_compare.sh — `raystep compare`: the pixels it reports as
# differing are those of two independent `raystep render`s (or `trace`s)
# compared pixel by pixel here, with ImageMagick turning each PNG into raw
# RGB bytes and cmp -l listing the bytes that differ; the JSON's keys are
# exactly the documented ones; bad input is refused with a clear message, a
# non-zero status and no file. Prints TAP lines.
BIN=${RAYSTEP:-build/raystep}
TAP_NAME=compare . tests/tap.sh # $T, n and check
LECTURE=scenes/lecture.scene
FAR=scenes/far.scene

if ! command -v convert >/dev/null 2>&1 || ! command -v python3 >/dev/null 2>&1; then
  echo "ok 1 - # SKIP ImageMagick's convert or python3 is not installed"
  exit 0
fi

# differing A.png B.png: the indices y·Tx + x of the pixels whose colours
# differ, one a line in scan order.
differing() {
  convert "$1" -depth 8 "rgb:$T/a.rgb" && convert "$2" -depth 8 "rgb:$T/b.rgb" || return 1
  cmp -l "$T/a.rgb" "$T/b.rgb" | awk '{ print int(($1 - 1) / 3) }' | uniq
}

# field JSON EXPR: a Python expression over the object d, printed.
field() { python3 -c 'import json, sys; d = json.load(open(sys.argv[1])); print(eval(sys.argv[2]))' "$1" "$2"; }

# ---- the lecture as written against the fixed program -------------------------
"$BIN" render "$LECTURE" --as-written -o "$T/written.png" &&
  "$BIN" render "$LECTURE" -o "$T/fixed.png" &&
  differing "$T/written.png" "$T/fixed.png" >"$T/colour.list"
"$BIN" compare "$LECTURE" --json --only colour --first 3 >"$T/default.json"

colour_count() {
  want=$(wc -l <"$T/colour.list") && [ "$want" -gt 0 ] &&
    [ "$(field "$T/default.json" 'd["differ"]["colour"]')" -eq "$want" ]
}
check "as written against fixed: the colours of as many pixels differ as between two renders" colour_count

first_colour() {
  i=$(head -n 1 "$T/colour.list") &&
    [ "$(field "$T/default.json" 'd["first"]')" = "[$((i % 320)), $((i / 320))]" ]
}
check "--only colour: the first pixel in scan order is the renders' first difference" first_colour

# The upside-down slip turns DYTV over (DYTV = VV × DXTV against DXTV × VV),
# and in the lecture's order the camera's data, VV and DXTV come first, the
# same in both readings: DYTV's first component is the camera's first to
# differ, said once.
camera_quantity() {
  [ "$(field "$T/default.json" 'd["camera"]["quantity"]')" = DYTV.x ] &&
    [ "$(field "$T/default.json" 'float(d["camera"]["left"]) == -float(d["camera"]["right"]) != 0')" = True ]
}
check "the camera's first quantity that differs is DYTV.x, turned over, once" camera_quantity

# A pixel's own first difference is its ray: V at (0, 0) is VV0 in both
# readings, and the two traces' V.x are the values the JSON gives.
pixel_quantity() {
  "$BIN" trace "$LECTURE" --pixel 0,0 --json --as-written >"$T/t0w.json" &&
    "$BIN" trace "$LECTURE" --pixel 0,0 --json >"$T/t0f.json" &&
    [ "$(field "$T/default.json" 'd["pixels"][0]["quantity"]')" = V.x ] &&
    [ "$(field "$T/default.json" 'float(d["pixels"][0]["left"])')" = "$(field "$T/t0w.json" 'd["ray"]["V"][0]')" ] &&
    [ "$(field "$T/default.json" 'float(d["pixels"][0]["right"])')" = "$(field "$T/t0f.json" 'd["ray"]["V"][0]')" ]
}
check "a pixel's first quantity that differs is its own (V.x at (0, 0)), as the traces give it" pixel_quantity

# "hit" is hit against miss. Every object white and the background black,
# a render's pixel is white exactly where its ray hits (the scene is flat):
# the pixels whose colours differ between the two renders are those where
# one hits and the other misses; those white in both are both hits.
sed -e 's/color [0-9.]* [0-9.]* [0-9.]*/color 1 1 1/' -e 's/^background .*/background 0 0 0/' \
  "$LECTURE" >"$T/white.scene"
"$BIN" render "$T/white.scene" --as-written -o "$T/ww.png" &&
  "$BIN" render "$T/white.scene" -o "$T/wf.png" &&
  differing "$T/ww.png" "$T/wf.png" >"$T/hit.list"
"$BIN" compare "$T/white.scene" --json --only hit --first 0 >"$T/hit.json"

hit_is_hit_or_miss() {
  want=$(wc -l <"$T/hit.list") && [ "$want" -gt 0 ] && [ "$want" -lt 76800 ] &&
    [ "$(field "$T/hit.json" 'd["differ"]["hit"]')" -eq "$want" ] &&
    i=$(head -n 1 "$T/hit.list") &&
    [ "$(field "$T/hit.json" 'd["first"]')" = "[$((i % 320)), $((i / 320))]" ] &&
    "$BIN" compare "$LECTURE" --json --first 0 >"$T/lh.json" &&
    [ "$(field "$T/lh.json" 'd["differ"]["hit"]')" -eq "$want" ]
}
check "\"hit\": the pixels where one render hits and the other misses" hit_is_hit_or_miss

# Under upside-down no ray is the same (DYTV and VV0 both differ), so every
# pixel both readings hit has its point moved: "point" counts those, the
# pixels white in both renders.
point_is_both_hits_moved() {
  convert "$T/ww.png" -depth 8 "gray:$T/ww.g" && convert "$T/wf.png" -depth 8 "gray:$T/wf.g" &&
    both=$(python3 -c 'import sys; a = open(sys.argv[1], "rb").read(); b = open(sys.argv[2], "rb").read(); print(sum(1 for x, y in zip(a, b) if x and y))' "$T/ww.g" "$T/wf.g") &&
    [ "$both" -gt 0 ] && [ "$(field "$T/hit.json" 'd["point"]')" -eq "$both" ]
}
check "\"point\": the pixels both hit, at points that differ" point_is_both_hits_moved

same_defaults() { # the left's --as-written alone, and the two sides spelt out, are the default
  "$BIN" compare "$LECTURE" --as-written --json --only colour --first 3 >"$T/aw.json" &&
    "$BIN" compare "$LECTURE" --left "--as-written" --right "--errata none --stepping direct" \
      --json --only colour --first 3 >"$T/spelt.json" &&
    cmp "$T/default.json" "$T/aw.json" && cmp "$T/default.json" "$T/spelt.json"
}
check "--as-written, and --left/--right spelt out, give the default comparison" same_defaults

no_difference() { # one reading against itself, in words quoted as a shell quotes them
  "$BIN" compare "$LECTURE" --left "--errata 'row-reset'" --right '--errata "row-reset"' --json >"$T/none.json" &&
    [ "$(field "$T/none.json" 'd')" = "{'differ': {'colour': 0, 'object': 0, 'hit': 0}, 'point': 0, 'camera': None, 'first': None, 'pixels': []}" ]
}
check "a reading against itself: nothing differs, first is null" no_difference

keys_exact() {
  "$BIN" compare "$LECTURE" --json --first 2 >"$T/keys.json" &&
    [ "$(field "$T/keys.json" 'list(d)')" = "['differ', 'point', 'camera', 'first', 'pixels']" ] &&
    [ "$(field "$T/keys.json" 'list(d["camera"])')" = "['quantity', 'left', 'right']" ] &&
    [ "$(field "$T/keys.json" 'list(d["differ"])')" = "['colour', 'object', 'hit']" ] &&
    [ "$(field "$T/keys.json" '[list(p) for p in d["pixels"]]')" = \
      "[['pixel', 'quantity', 'left', 'right'], ['pixel', 'quantity', 'left', 'right']]" ] &&
    [ "$(wc -l <"$T/keys.json")" -eq 1 ]
}
check "--json: one object, its keys exactly differ, point, camera, first, pixels" keys_exact

# ---- float against quad on the far scene ------------------------------------------
# far.scene's objects and background have colours of their own and it has
# no effects: a pixel's colour differs exactly where its nearest object does.
"$BIN" render "$FAR" --precision float -o "$T/float.png" &&
  "$BIN" render "$FAR" --precision quad -o "$T/quad.png" &&
  differing "$T/float.png" "$T/quad.png" >"$T/object.list"
"$BIN" compare "$FAR" --left "--precision float" --right "--precision quad" --json --only object \
  --first 100000 >"$T/far.json"

object_pixels() {
  [ -s "$T/object.list" ] &&
    field "$T/far.json" '"\n".join(str(p["pixel"][1] * 160 + p["pixel"][0]) for p in d["pixels"])' >"$T/got.list" &&
    cmp "$T/object.list" "$T/got.list" &&
    [ "$(field "$T/far.json" 'd["differ"]["object"]')" -eq "$(wc -l <"$T/object.list")" ]
}
check "float against quad on far.scene: the pixels whose object differs are the renders'" object_pixels

line_words_for_both() { # the line's --precision is both sides', before the right's own
  "$BIN" compare "$FAR" --precision float --right "--precision quad" --json --only object \
    --first 100000 >"$T/line.json" && cmp "$T/far.json" "$T/line.json" &&
    "$BIN" --precision float compare "$FAR" --right "--precision quad" --json --only object \
      --first 100000 >"$T/before.json" && cmp "$T/far.json" "$T/before.json"
}
check "reading options on the line itself are both sides', after the command word or before it" line_words_for_both

traced_winners() { # the first of them, traced in each precision, hits two objects
  i=$(head -n 1 "$T/object.list") && x=$((i % 160)) && y=$((i / 160)) &&
    "$BIN" trace "$FAR" --pixel "$x,$y" --json --precision float >"$T/tf.json" &&
    "$BIN" trace "$FAR" --pixel "$x,$y" --json --precision quad >"$T/tq.json" &&
    [ "$(field "$T/tf.json" 'd["hit"]["object"] if d["hit"] else -1')" != \
      "$(field "$T/tq.json" 'd["hit"]["object"] if d["hit"] else -1')" ] &&
    [ "$(field "$T/far.json" 'd["first"]')" = "[$x, $y]" ]
}
check "the first of them: trace --precision float and quad name two objects" traced_winners

# ---- --effects: a side's effects in place of the scene's ---------------------------------
# The lecture scene has no effects statement: with "effects lambert shadows"
# appended, a render of it is the right side's picture. The rays and
# objects are the same, so only colours differ.
{ cat "$LECTURE"; echo "effects lambert shadows"; } >"$T/lit.scene"
"$BIN" render "$T/lit.scene" -o "$T/lit.png" && differing "$T/fixed.png" "$T/lit.png" >"$T/lit.list"

effects_right() {
  "$BIN" compare "$LECTURE" --left "" --right "--effects 'lambert shadows'" --json --first 1 >"$T/lit.json" &&
    want=$(wc -l <"$T/lit.list") && [ "$want" -gt 0 ] &&
    [ "$(field "$T/lit.json" 'd["differ"]["colour"]')" -eq "$want" ] &&
    [ "$(field "$T/lit.json" '(d["differ"]["object"], d["differ"]["hit"], d["point"], d["camera"])')" = "(0, 0, 0, None)" ] &&
    i=$(head -n 1 "$T/lit.list") && [ "$(field "$T/lit.json" 'd["first"]')" = "[$((i % 320)), $((i / 320))]" ] &&
    [ "$(field "$T/lit.json" 'd["pixels"][0]["quantity"]')" = color ]
}
check "--right \"--effects 'lambert shadows'\": the colours of the pixels a render of the lit scene changes" effects_right

# --effects none is the lecture's flat colour: shadows.scene without its
# effects statement.
SHADOWS=scenes/shadows.scene
grep -v '^effects' "$SHADOWS" >"$T/flat.scene"
"$BIN" render "$SHADOWS" -o "$T/sh.png" && "$BIN" render "$T/flat.scene" -o "$T/flat.png" 2>/dev/null &&
  differing "$T/flat.png" "$T/sh.png" >"$T/flat.list"

effects_none() {
  "$BIN" compare "$SHADOWS" --left "--effects none" --right "" --json --first 0 >"$T/flat.json" &&
    want=$(wc -l <"$T/flat.list") && [ "$want" -gt 0 ] &&
    [ "$(field "$T/flat.json" 'd["differ"]["colour"]')" -eq "$want" ] &&
    "$BIN" compare "$SHADOWS" --effects=none --right "" --json --first 0 >"$T/flat2.json" &&
    [ "$(field "$T/flat2.json" 'd["differ"]["colour"]')" -eq 0 ]
}
check "--effects none: the flat colours of the scene without its effects; on the line, both sides'" effects_none

effects_export() { # the line's --effects is both sides', as a side's own: the same page
  "$BIN" export scenes/lecture-16x12.scene --left "--effects lambert" --right "--precision float --effects lambert" \
    --panel image -o "$T/fx.png" &&
    "$BIN" export scenes/lecture-16x12.scene --effects lambert --left "" --right "--precision float" \
      --panel image -o "$T/fx2.png" &&
    [ "$(identify -format %m "$T/fx.png")" = PNG ] && cmp "$T/fx.png" "$T/fx2.png" &&
    "$BIN" export scenes/lecture-16x12.scene --left "" --right "--precision float" --panel image -o "$T/fx3.png" &&
    ! cmp -s "$T/fx.png" "$T/fx3.png"
}
check "export --left/--right with --effects, a side's or the line's, draws the lit pair" effects_export

# Shift+K in the compare window: each column shows its own core's cost map.
# The ground plane alone, lit by one light, has no pixel in shadow: with
# and without shadows the pictures are the same (nothing differs), but a
# shadow ray adds a ray–object test to every lit pixel, so the two columns'
# cost maps differ. B's picture is 643 px right of A's in a 1280×720
# window (the two columns of draw/layout_compare.c, each titled alike).
grep -v '^sphere' scenes/lecture-16x12.scene >"$T/plane.scene"
cost_map_per_column() {
  "$BIN" compare "$T/plane.scene" --left "--effects lambert" --right "--effects 'lambert shadows'" \
    --json --first 0 >"$T/plane.json" &&
    [ "$(field "$T/plane.json" 'd["differ"]["colour"]')" -eq 0 ] &&
    crop() { convert "$T/$1.png" -crop "268x200+$2+70" -depth 8 "rgb:$T/$1-$2.rgb"; } &&
    SDL_VIDEODRIVER=dummy "$BIN" compare "$T/plane.scene" --left "--effects lambert" \
      --right "--effects 'lambert shadows'" --size 1280x720 --screenshot "$T/pic.png" --actions "end" &&
    SDL_VIDEODRIVER=dummy "$BIN" compare "$T/plane.scene" --left "--effects lambert" \
      --right "--effects 'lambert shadows'" --size 1280x720 --screenshot "$T/cost.png" --actions "end,cost-view" &&
    crop pic 36 && crop pic 679 && crop cost 36 && crop cost 679 &&
    cmp -s "$T/pic-36.rgb" "$T/pic-679.rgb" && ! cmp -s "$T/cost-36.rgb" "$T/cost-679.rgb" &&
    ! cmp -s "$T/pic-36.rgb" "$T/cost-36.rgb"
}
check "Shift+K in the compare window: each column's own cost map" cost_map_per_column

# Y in the compare window: the ray tree takes the equations' place in both
# columns (each its own pixel's tree), not in the left one alone. The
# equations' place is the bottom right of each column, B's 643 px right of A's.
tree_both_columns() {
  for k in "" ",ray-tree"; do
    SDL_VIDEODRIVER=dummy "$BIN" compare "$T/plane.scene" --left "--effects lambert" \
      --right "--effects 'lambert shadows'" --size 1280x720 --screenshot "$T/tree$k.png" \
      --actions "run-to-pixel:9:5$k" || return 1
  done
  for x in 330 973; do
    convert "$T/tree.png" -crop "290x300+$x+380" -depth 8 "rgb:$T/eq-$x.rgb" &&
      convert "$T/tree,ray-tree.png" -crop "290x300+$x+380" -depth 8 "rgb:$T/tr-$x.rgb" &&
      ! cmp -s "$T/eq-$x.rgb" "$T/tr-$x.rgb" || return 1
  done
  ! cmp -s "$T/tr-330.rgb" "$T/tr-973.rgb" # the right's tree has its shadow ray
}
check "Y in the compare window: each column's own ray tree" tree_both_columns

# ---- the difference map ------------------------------------------------------------
map_written() {
  "$BIN" compare "$LECTURE" -o "$T/map.png" && [ "$(identify -format %m "$T/map.png")" = PNG ]
}
check "-o MAP.png writes a PNG" map_written

# ---- bad input ----------------------------------------------------------------------
refused() { # refused STATUS PATTERN ARGS...: that status, a message matching, no output
  want=$1 pat=$2; shift 2
  "$BIN" compare "$@" >"$T/out" 2>"$T/err"
  got=$?
  cat "$T/err"
  [ "$got" -eq "$want" ] && grep -q -- "$pat" "$T/err" && [ ! -s "$T/out" ] && [ ! -e "$T/bad.png" ]
}
check "an unknown word in --left" refused 2 "compare: --left: '--precisio' is not a reading option" \
  "$LECTURE" --left "--precisio float" --json -o "$T/bad.png"
check "a bad value in --right" refused 2 "compare: --right: .*unknown precision 'half'" \
  "$LECTURE" --right "--precision half" --json
check "an unclosed quote" refused 2 "a quote is not closed" "$LECTURE" --left "--errata 'row-reset" --json
check "--left with nothing after it" refused 2 "--left needs" "$LECTURE" --json --left
check "an unknown option beside --json" refused 2 "unknown option '--frobnicate'" "$LECTURE" --json --frobnicate
check "a scene that fails" refused 2 "malformed-number.scene:[0-9]*:[0-9]*:" \
  tests/bad-input/malformed-number.scene --json -o "$T/bad.png"
check "a map that cannot be written" refused 1 "cannot write" "$LECTURE" -o "$T/no/such/dir/map.png"
check "a map over the scene" refused 1 "would replace the input" "$LECTURE" -o "$LECTURE"

check "bad effects words in --right" refused 2 "compare: --right: --effects \"glow\": unknown effect 'glow'" \
  "$LECTURE" --right "--effects glow" --json -o "$T/bad.png"
check "effects words that do not go together, on the line" refused 2 "compare: --left: --effects \"flat lambert\": 'lambert' shades" \
  "$LECTURE" --effects "flat lambert" --json
check "--effects with no words" refused 2 "compare: --right: --effects needs the words" "$LECTURE" --right "--effects" --json

window_effects_refused() { # before the window opens: no display needed
  SDL_VIDEODRIVER=dummy "$BIN" compare scenes/lecture-16x12.scene --left "--effects 'lambert shdows'" \
    --screenshot "$T/bad.png" 2>"$T/err"
  [ $? -eq 2 ] && grep -q -- "compare: --left: --effects \"lambert shdows\": unknown effect 'shdows'" "$T/err" &&
    [ ! -e "$T/bad.png" ]
}
check "the window refuses bad effects words, naming the side" window_effects_refused

read_only_kept() {
  printf 'kept\n' >"$T/ro.png" && chmod 444 "$T/ro.png" &&
    ! "$BIN" compare "$LECTURE" -o "$T/ro.png" 2>"$T/err" && grep -q "read-only" "$T/err" &&
    [ "$(cat "$T/ro.png")" = kept ]
}
check "a read-only map is refused and kept" read_only_kept

portuguese() {
  "$BIN" compare "$LECTURE" --lang pt --left "--precisio float" --json 2>"$T/err"
  [ $? -eq 2 ] && grep -q "não é uma opção de leitura" "$T/err"
}
check "the messages in Portuguese" portuguese

# ---- export --left … --right … ---------------------------------------------------------
side_by_side() { # one page twice a window's width, in every format
  "$BIN" export scenes/lecture-16x12.scene --left "--as-written" --right "" --pixel 8,6 -o "$T/side.png" &&
    [ "$(identify -format %wx%h "$T/side.png")" = 2560x720 ] &&
    "$BIN" export scenes/lecture-16x12.scene --left "--as-written" --right "" --camera DXTV -o "$T/side.pdf" &&
    [ "$(pdfinfo "$T/side.pdf" 2>/dev/null | sed -n 's/^Pages: *//p')" = 1 ] &&
    "$BIN" export "$FAR" --left "--precision float" --right "--precision quad" --panel image -o "$T/side.svg" &&
    grep -q '<svg' "$T/side.svg" && grep -q 'width="1600' "$T/side.svg"
}
check "export --left --right: the two readings on one page" side_by_side
# the left's settings, the longest a side has, keep to its half of the title
# band: the 12 pixels about the middle of the band hold no ink (one colour)
titles_apart() {
  "$BIN" export scenes/lecture-16x12.scene --left "--as-written --stepping incremental" --right "" \
    --pixel 8,6 -o "$T/apart.png" &&
    [ "$(convert "$T/apart.png" -crop 12x40+1274+0 +repage -format %k info:)" = 1 ]
}
check "export --left --right: a long title keeps to its half" titles_apart

# A pair of figures: each side's figure as `export --figure` draws it
# alone (its own fit, in whole points), side by side under a band of two
# lines of the figure's 10 pt text (3 × 10 pt): the page's width is the
# two figures' and its height the taller one's plus 30 pt.
svg_size() { sed -n 's/.*<svg[^>]* width="\([0-9.]*\)pt" height="\([0-9.]*\)pt".*/\1 \2/p' "$1" | head -n 1; }
figure_pair() {
  for p in schematic equations; do
    "$BIN" export scenes/lecture-16x12.scene --as-written --pixel 8,6 --figure --panel $p -o "$T/fl.svg" &&
      "$BIN" export scenes/lecture-16x12.scene --pixel 8,6 --figure --panel $p -o "$T/fr.svg" &&
      "$BIN" export scenes/lecture-16x12.scene --left "--as-written" --right "" --pixel 8,6 --figure \
        --panel $p -o "$T/fp.svg" || return 1
    set -- $(svg_size "$T/fl.svg") $(svg_size "$T/fr.svg") $(svg_size "$T/fp.svg")
    [ "$#" -eq 6 ] && [ "$5" = "$(($1 + $3))" ] && [ "$6" = "$(($2 > $4 ? $2 + 30 : $4 + 30))" ] || return 1
  done
  "$BIN" export scenes/lecture-16x12.scene --left "--as-written" --right "" --pixel 8,6 --figure \
    --panel schematic -o "$T/fp.pdf" && [ "$(pdfinfo "$T/fp.pdf" | sed -n 's/^Pages: *//p')" = 1 ]
}
check "export --left --right --figure: the two sides' figures side by side, each titled" figure_pair

export_refused() { # refused STATUS PATTERN ARGS...: for export
  want=$1 pat=$2; shift 2
  "$BIN" export "$@" >"$T/out" 2>"$T/err"
  got=$?
  cat "$T/err"
  [ "$got" -eq "$want" ] && grep -q -- "$pat" "$T/err" && [ ! -e "$T/bad.png" ]
}
check "export: an unknown word in --right" export_refused 2 "export: --right: '--frob' is not a reading option" \
  "$LECTURE" --left "" --right "--frob" -o "$T/bad.png"
check "export: bad effects words in --left" export_refused 2 "export: --left: --effects \"phong glow\": unknown effect 'glow'" \
  scenes/lecture-16x12.scene --left "--effects 'phong glow'" --right "" -o "$T/bad.png"
check "export: --effects without --left and --right" export_refused 2 "export: --effects sets a side's effects" \
  scenes/lecture-16x12.scene --effects lambert --pixel 1,1 -o "$T/bad.png"
check "export: --left with --range" export_refused 2 "side by side" \
  scenes/lecture-16x12.scene --left "--as-written" --range 0,0..3,0 -o "$T/bad.png"
