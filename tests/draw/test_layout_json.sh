#!/bin/sh
# tests/draw/test_layout_json.sh — `--layout-json FILE` from the outside:
# export and the window's --screenshot write the report beside the picture,
# the picture is the same with or without it, and a report that cannot be
# written, or that has no one picture to describe, is refused with a
# message and leaves nothing behind. The report's content is tested in
# tests/draw/test_layout_report.c. Prints TAP lines.
BIN=${RAYSTEP:-build/raystep}
SCENE=scenes/lecture-16x12.scene
TAP_NAME=layout-json . tests/tap.sh
export SDL_VIDEODRIVER=dummy
count() { ls -A "$1" | wc -l; }
# size FILE.json: its "size" as WxH
size() { python3 -c 'import json,sys; w,h=json.load(open(sys.argv[1]))["size"]; print("%dx%d" % (w, h))' "$1"; }
panels() { python3 -c 'import json,sys; print(" ".join(p["name"] for p in json.load(open(sys.argv[1]))["panels"]))' "$1"; }
# refused STATUS MESSAGE DIR COMMAND...: that exit status and message, DIR left as it was
refused() {
  want=$1; msg=$2; dir=$3; shift 3
  before=$(count "$dir")
  "$@" 2>"$T/err"; st=$?
  cat "$T/err"
  [ "$st" -eq "$want" ] && grep -qF -- "$msg" "$T/err" && [ "$(count "$dir")" -eq "$before" ]
}

export_writes_both() {
  "$BIN" export "$SCENE" --pixel 8,6 -o "$T/a.png" --layout-json "$T/a.json" &&
    "$BIN" export "$SCENE" --pixel 8,6 -o "$T/b.png" && cmp "$T/a.png" "$T/b.png" &&
    [ "$(size "$T/a.json")" = 1280x720 ] && [ "$(panels "$T/a.json")" = "image schematic code equations status" ] &&
    "$BIN" export "$SCENE" --pixel 8,6 --panel code --scale 2 -o "$T/c.png" --layout-json="$T/c.json" &&
    [ "$(size "$T/c.json")" = 1600x1200 ] && [ "$(panels "$T/c.json")" = code ] &&
    "$BIN" export "$SCENE" --pixel 8,6 -o "$T/d.svg" --layout-json "$T/d.json" && [ "$(size "$T/d.json")" = 1280x720 ]
}
export_unwritable() {
  mkdir "$T/u" && : >"$T/flat" &&
    refused 1 "cannot write" "$T/u" "$BIN" export "$SCENE" --pixel 8,6 -o "$T/u/a.png" --layout-json "$T/flat/a.json"
}
export_one_picture() {
  mkdir "$T/r" &&
    refused 2 "--layout-json describes one picture" "$T/r" "$BIN" export "$SCENE" --range 0..3 -o "$T/r/a.png" \
      --layout-json "$T/r/a.json" &&
    refused 2 "--layout-json describes one picture" "$T/r" "$BIN" export lessons/01-virtual-screen.lua \
      -o "$T/r/a.pdf" --layout-json "$T/r/a.json" &&
    refused 2 "missing value" "$T/r" "$BIN" export "$SCENE" -o "$T/r/a.png" --layout-json
}
screenshot_writes_both() {
  "$BIN" "$SCENE" --size 1024x768 --actions run-to-pixel:8:6 --screenshot "$T/w.png" --layout-json "$T/w.json" &&
    "$BIN" "$SCENE" --size 1024x768 --actions run-to-pixel:8:6 --screenshot "$T/v.png" && cmp "$T/w.png" "$T/v.png" &&
    [ "$(size "$T/w.json")" = 1024x768 ] && [ "$(panels "$T/w.json")" = "image schematic code equations status" ]
}
screenshot_refused() {
  mkdir "$T/s" && : >"$T/flat2" &&
    refused 1 "cannot write" "$T/s" "$BIN" "$SCENE" --screenshot "$T/s/w.png" --layout-json "$T/flat2/w.json" &&
    refused 2 "--layout-json describes a screenshot" "$T/s" "$BIN" "$SCENE" --layout-json "$T/s/w.json"
}
check "export writes the report beside the picture, the picture unchanged" export_writes_both
check "export: an unwritable report leaves neither file" export_unwritable
check "export: a range, a lesson or no file name is refused" export_one_picture
check "--screenshot writes the report beside it, the screenshot unchanged" screenshot_writes_both
check "--screenshot: an unwritable report leaves no screenshot; no screenshot, no report" screenshot_refused
