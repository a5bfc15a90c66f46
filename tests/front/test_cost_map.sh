#!/bin/sh
# tests/front/test_cost_map.sh — render --cost-map and the counts of --stats:
# a flat scene without a hierarchy tests Tx·Ty·N objects, N counted here
# from the scene's own lines; a scene of 600 spheres, written here, goes
# through the hierarchy, which reports its boxes and tests fewer than the
# lecture's loop; the JSON's keys; the cost map of scenes/effects.scene
# against tests/ref/cost/effects.png; and bad input: no file name, one
# folder missing, both outputs one file — a message, a non-zero exit, no
# file of either. Prints TAP lines.
#
# The reference was made with
#   raystep render scenes/effects.scene -o /dev/null --cost-map tests/ref/cost/effects.png
# and is compared channel by channel within 1 % (2.55 of 255): the map
# itself, its top 640 × 480, exactly; the whole image with at most 400
# pixels off, the allowance for the legend's glyph edges, which freetype
# and pango versions rasterise a little differently.
BIN=${RAYSTEP:-build/raystep}
TAP_NAME=cost-map . tests/tap.sh
key() { python3 -c 'import json, sys
v = json.load(open(sys.argv[1]))
for k in sys.argv[2].split("."):
    v = v[k]
print(v)' "$1" "$2"; }
keys() { python3 -c 'import json, sys; print(" ".join(json.load(open(sys.argv[1]))))' "$1"; }

L=scenes/lecture-16x12.scene
flat_counts() {
  "$BIN" render "$L" -o "$T/l.png" --stats >"$T/l.json" || return 1
  # N: the scene's objects, one statement each (a light is no object)
  N=$(grep -cE '^[[:space:]]*(sphere|plane|box|disk|cylinder|cone|torus|triangle)[[:space:]]' "$L")
  set -- $(awk '$1 == "screen" { print $2, $3 }' "$L")
  want=$(($1 * $2 * N))
  echo "Tx·Ty·N = $1 × $2 × $N = $want; tests $(key "$T/l.json" tests)"
  [ "$N" -eq 4 ] && [ "$(key "$T/l.json" tests)" -eq "$want" ] &&
  [ "$(key "$T/l.json" lecture.tests)" -eq "$want" ] && [ "$(key "$T/l.json" lecture.N)" -eq "$N" ] &&
  [ "$(key "$T/l.json" lecture.primary)" -eq $(($1 * $2)) ]
}
check "a flat scene without a hierarchy: --stats tests = Tx·Ty·N" flat_counts

json_keys() {
  k=$(keys "$T/l.json"); echo "$k"
  [ "$k" = "scene Tx Ty rays time_ms tests lecture" ] || return 1
  "$BIN" render scenes/effects.scene -o "$T/e.png" --stats >"$T/e.json" || return 1
  # with effects, the lecture's count is every ray's N tests
  rays=$(python3 -c 'import json, sys; print(sum(json.load(open(sys.argv[1]))["rays"].values()))' "$T/e.json")
  [ "$(key "$T/e.json" lecture.tests)" -eq $((rays * 5)) ] &&
  [ "$(key "$T/e.json" tests)" -le $((rays * 5)) ]
}
check "--stats keys: tests and lecture after the render's, no boxes without a hierarchy" json_keys

awk 'BEGIN {
  print "observer 0 12 30\ntarget 0 0 0\nangle 60\nscreen 160 120\nup 0 1 0"
  print "plane point 0 0 0 normal 0 1 0 color 0.5 0.5 0.5"
  for (j = 0; j < 20; j++) for (i = 0; i < 30; i++)
    printf "sphere center %g 0.4 %g radius 0.4 color 0.9 0.6 0\n", i - 14.5, j - 9.5
}' >"$T/many.scene"
hierarchy() {
  "$BIN" render "$T/many.scene" -o "$T/m.png" --stats --cost-map "$T/m-cost.png" >"$T/m.json" || return 1
  k=$(keys "$T/m.json"); echo "$k"
  [ "$k" = "scene Tx Ty rays time_ms tests boxes lecture" ] || return 1
  t=$(key "$T/m.json" tests); lec=$(key "$T/m.json" lecture.tests)
  echo "tests $t, boxes $(key "$T/m.json" boxes), the lecture's $lec"
  # 601 objects, one ray a pixel: the lecture's loop asks 160·120·601
  [ "$lec" -eq $((160 * 120 * 601)) ] && [ "$t" -gt 0 ] && [ $((t * 20)) -lt "$lec" ] &&
  [ "$(key "$T/m.json" boxes)" -gt 0 ] && [ -s "$T/m-cost.png" ]
}
check "600 spheres: the hierarchy's boxes, and under 5 % of the lecture's tests" hierarchy

reference() {
  "$BIN" render scenes/effects.scene -o "$T/e.png" --cost-map "$T/e-cost.png" || return 1
  [ "$(identify -format '%wx%h' "$T/e-cost.png")" = "$(identify -format '%wx%h' tests/ref/cost/effects.png)" ] || return 1
  map=$(compare -metric AE -fuzz 1% "$T/e-cost.png[640x480+0+0]" "tests/ref/cost/effects.png[640x480+0+0]" null: 2>&1)
  all=$(compare -metric AE -fuzz 1% "$T/e-cost.png" tests/ref/cost/effects.png null: 2>&1)
  echo "pixels off: $map in the map, $all in all"
  [ "$map" -eq 0 ] && [ "$all" -le 400 ]
}
if command -v compare >/dev/null 2>&1; then
  check "the cost map of effects.scene is its reference" reference
else
  echo "ok $((n = n + 1)) - # SKIP the reference needs ImageMagick's compare"
fi

# refused ARGS...: exit status non-zero, a message, neither output made
refused() {
  rm -f "$T/x.png" "$T/c.png"
  "$BIN" render "$L" "$@" >/dev/null 2>"$T/err"; st=$?
  cat "$T/err"
  [ "$st" -ne 0 ] && [ -s "$T/err" ] && [ ! -e "$T/x.png" ] && [ ! -e "$T/c.png" ] &&
  [ "$(ls -A "$T" | grep -c '^\.')" -eq 0 ]
}
says() { grep -qF -- "$1" "$T/err" || { echo "wanted: $1"; return 1; }; }
no_path() { refused -o "$T/x.png" --cost-map && says "render: --cost-map: missing file name (use --cost-map OUT.png)"; }
check "--cost-map without a path is refused" no_path
empty_path() { refused -o "$T/x.png" --cost-map= && says "--cost-map: missing file name"; }
check "--cost-map= with an empty path is refused" empty_path
option_path() { refused --cost-map -o "$T/x.png" && says "--cost-map: missing file name"; }
check "--cost-map followed by an option is refused, not taken as its path" option_path
bad_out() { refused -o "$T/none/x.png" --cost-map "$T/c.png" && says "$T/none/x.png: cannot write: the folder"; }
check "-o into a missing folder: neither the picture nor the cost map" bad_out
bad_map() { refused -o "$T/x.png" --cost-map "$T/none/c.png" && says "$T/none/c.png: cannot write: the folder"; }
check "--cost-map into a missing folder: neither file" bad_map
same() { refused -o "$T/x.png" --cost-map "$T/x.png" && says "the picture and the cost map cannot both be"; }
check "the picture and the cost map as one file is refused" same
pt() {
  LANG=C.UTF-8 LANGUAGE=pt_BR "$BIN" render "$L" -o "$T/x.png" --cost-map 2>"$T/err"
  cat "$T/err"; says "--cost-map: falta o nome do arquivo"
}
check "the message in Portuguese" pt
echo "1..$n"
