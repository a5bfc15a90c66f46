#!/bin/sh
# tests/lesson/test_deck_view.sh — a lesson's deck shows the view the lesson
# set: view{zoom = 4} enlarges the picture panel of its slide (the top-left
# panel of the 1280 × 720 page) and leaves the equations (the right-hand
# column) as they were; highlight = {"shadow"} draws the shadow rays of
# the pixel bolder in the schematic (the middle panel), and nothing else;
# the same lesson exported twice is the same file.
# TAP output. Needs ImageMagick's convert and compare.
BIN=${RAYSTEP:-build/raystep}
n=0
ok() { n=$((n + 1)); echo "ok $n - $1"; }
no() { n=$((n + 1)); echo "not ok $n - $1"; }
if ! command -v compare >/dev/null 2>&1 || ! command -v convert >/dev/null 2>&1; then
  echo "ok 1 - # SKIP ImageMagick's compare is not installed"; exit 0
fi
T=$(mktemp -d /tmp/rs-deck-view-XXXXXX)
trap 'rm -rf "$T"' EXIT
mkdir -p "$T/scenes" && cp scenes/lecture-16x12.scene scenes/shadows.scene "$T/scenes/"
for z in 1 4; do
  printf 'title { en = "Zoom", pt = "Zoom" }\nscene "scenes/lecture-16x12.scene"\nview { zoom = %s }\nrun_to_pixel(8, 6)\nslide()\n' $z >"$T/z$z.lua"
  "$BIN" export "$T/z$z.lua" -o "$T/z$z.png" >/dev/null 2>&1 || no "export of view{zoom = $z}"
done
"$BIN" export "$T/z1.lua" -o "$T/again.png" >/dev/null 2>&1
if cmp -s "$T/z1-0001.png" "$T/again-0001.png"; then ok "the same lesson's deck, twice, is the same file"
else no "the same lesson's deck differs from itself"; fi
# pixels that differ (AE) in region $1 of pages $2 and $3
ae() {
  convert "$T/${2:-z1}-0001.png" -crop "$1" +repage "$T/a.png" && convert "$T/${3:-z4}-0001.png" -crop "$1" +repage "$T/b.png" &&
    compare -metric AE "$T/a.png" "$T/b.png" /dev/null 2>&1 | sed 's/[^0-9].*//'
}
img=$(ae 380x270+4+4); eq=$(ae 390x680+886+4)
if [ "${img:-0}" -gt 10000 ]; then ok "view{zoom = 4} enlarges the slide's picture ($img pixels differ)"
else no "view{zoom = 4} and zoom = 1 give the same picture panel ($img pixels differ)"; fi
if [ "$eq" = 0 ]; then ok "and leaves the equations as they were"
else no "the equations differ with the zoom ($eq pixels)"; fi
# Pixel (80, 61) of the shadow scene, shaded: both lights cast a shadow ray.
for h in plain shadow; do
  w=$([ $h = shadow ] && echo '"V", "shadow"' || echo '"V"')
  printf 'title { en = "Shadow", pt = "Sombra" }\nscene "scenes/shadows.scene"\nview { preset = "side", highlight = { %s } }\nrun_to_pixel(80, 60)\nrun_to_pixel(80, 61)\nback(2)\nslide()\n' "$w" >"$T/$h.lua"
  "$BIN" export "$T/$h.lua" -o "$T/$h.png" >"$T/$h.log" 2>&1 || no "export of highlight {$w}: $(cat "$T/$h.log")"
done
sch=$(ae 480x600+392+30 plain shadow); eq=$(ae 390x680+886+4 plain shadow)
if [ "${sch:-0}" -gt 300 ] && [ "$eq" = 0 ]; then ok "highlight = {\"shadow\"} draws the shadow rays bolder ($sch pixels of the schematic), nothing else"
else no "highlight = {\"shadow\"}: $sch pixels of the schematic, $eq of the equations differ"; fi
echo "1..$n"
