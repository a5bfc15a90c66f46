#!/bin/sh
# tests/app/test_share.sh — a step as a state (docs/share.md): 200 random
# steps of 5 scenes, each written by the window (--save-state) and
# reopened by `raystep open`, give the same window picture (the screenshot,
# byte for byte) and the same state again (so the same scene, reading,
# position, breakpoints and view: the same `trace`); states round-trip
# through an exported PNG, SVG and PDF; a changed scene opens with a
# warning naming both hashes. Under SDL's dummy driver, at 320×180 so that
# the 400 windows take a minute. The steps come from a fixed seed (SEED=N
# chooses others), so a failure can be replayed.
BIN=${RAYSTEP:-build/raystep}
TAP_NAME=share . tests/tap.sh
SDL_VIDEODRIVER=dummy; export SDL_VIDEODRIVER
SEED=${SEED:-26}
SIZE=320x180
COUNT=${COUNT:-40} # steps of each scene
n=0
scenes="scenes/lecture-16x12.scene scenes/lambert.scene scenes/far.scene scenes/telephoto.scene scenes/axis.scene"
bad=0; pics=0
for scene in $scenes; do
  set -- $(sed -n 's/^screen *\([0-9]*\) *\([0-9]*\).*/\1 \2/p' "$scene")
  tx=$1; ty=$2
  # the actions of each step: a few of the view's and the debugger's,
  # then a pixel and sub-steps into it, so that no command's message
  # (which a state does not carry) is on the status bar
  awk -v seed="$SEED$tx" -v tx="$tx" -v ty="$ty" -v count="$COUNT" 'BEGIN {
    srand(seed)
    split("orbit:0.3:-0.2 ] [ Shift+] V T M X font-larger B Shift+Right maximize:2 image-pan:20:10 precision:float S Q 3 L", v, " ")
    for (i = 0; i < count; i++) {
      a = ""
      for (k = int(rand() * 4); k > 0; k--) a = a v[1 + int(rand() * 19)] ","
      if (rand() < 0.1) a = a "camera:" int(rand() * 9)
      else {
        a = a "run-to-pixel:" int(rand() * tx) ":" int(rand() * ty)
        for (k = int(rand() * 4); k > 0; k--) a = a ",F11"
      }
      print a
    }
  }' >"$T/actions"
  i=0
  while read -r acts; do
    i=$((i + 1)); s="$T/s$i"
    if ! "$BIN" "$scene" --size "$SIZE" --actions "$acts" --save-state "$s.raystep" --screenshot "$s.png" >"$s.log" 2>&1 ||
       ! "$BIN" open "$s.raystep" --save-state "$s-again.raystep" --screenshot "$s-again.png" >>"$s.log" 2>&1 ||
       ! cmp -s "$s.raystep" "$s-again.raystep" || ! cmp -s "$s.png" "$s-again.png"; then
      bad=$((bad + 1))
      [ "$bad" -le 3 ] && { echo "# $scene --actions '$acts': reopened otherwise"; sed 's/^/#   /' "$s.log"
        diff "$s.raystep" "$s-again.raystep" | grep -v scene-text | head -n 6 | sed 's/^/#   /'; }
    fi
    pics=$((pics + 1))
  done <"$T/actions"
  rm -f "$T"/s*
done
n=$((n + 1))
if [ "$bad" -eq 0 ] && [ "$pics" -eq $((5 * COUNT)) ]; then
  echo "ok $n - $pics random steps of 5 scenes reopened: the same picture and the same state"
else
  echo "not ok $n - $bad of $pics random steps reopened otherwise"
fi

# A state round-trips through every figure's metadata: the figure reopens
# the step it was drawn from, and the state read back from it is the one
# the window wrote (but for the size: an export is a page of its own).
scene=scenes/lecture-16x12.scene
"$BIN" "$scene" --size 1280x720 --actions "run-to-pixel:5:3,F11,F11,V,T" --save-state "$T/w.raystep" --screenshot "$T/w.png" >/dev/null 2>&1
for f in png svg pdf; do
  check "an exported $f carries the state it was drawn from" sh -c '
    "$1" export "$2" --pixel 6,3 --substep 2 --view side --theme light -o "$3/e.$4" &&
    "$1" open "$3/e.$4" --save-state "$3/e-$4.raystep" --screenshot "$3/e-$4.png" &&
    grep -qx "step=$(sed -n "s/^step=//p" "$3/w.raystep")" "$3/e-$4.raystep" &&
    grep -qx "preset=side" "$3/e-$4.raystep" && cmp "$3/w.png" "$3/e-$4.png"' _ "$BIN" "$scene" "$T" "$f"
done
check "the window's Ctrl+S PNG carries its state: it reopens the same picture" sh -c '
  "$1" "$2" --size 1280x720 --actions "run-to-pixel:5:3,F11,F11,V,T,export-frame" --export-dir "$3" --screenshot "$3/x.png" &&
  f=$(ls "$3"/lecture-16x12-x6-y3-s2.png) && "$1" open "$f" --screenshot "$3/x-again.png" && cmp "$3/w.png" "$3/x-again.png"' _ "$BIN" "$scene" "$T"

# A changed scene still opens, with a warning naming both hashes; a scene
# gone opens from the text the state carries.
mkdir -p "$T/moved"
cp "$scene" "$T/moved/a.scene"
"$BIN" "$T/moved/a.scene" --size 320x180 --actions "run-to-pixel:2:2" --save-state "$T/moved/a.raystep" --screenshot "$T/moved/a.png" >/dev/null 2>&1
check "the state names its scene relative to its own folder" grep -qx "scene=a.scene" "$T/moved/a.raystep"
old=$(sed -n 's/^scene-hash=//p' "$T/moved/a.raystep")
echo "# an edit" >>"$T/moved/a.scene"
new=$(python3 -c 'import sys
h = 14695981039346656037
for b in open(sys.argv[1], "rb").read():
    h = ((h ^ b) * 1099511628211) % 2**64
print("%016x" % h)' "$T/moved/a.scene")
check "a changed scene opens with a warning giving both hashes" sh -c '
  "$1" open "$2/a.raystep" --screenshot "$2/b.png" 2>"$2/warn" && grep -q "$3" "$2/warn" && grep -q "$4" "$2/warn"' _ "$BIN" "$T/moved" "$new" "$old"
rm "$T/moved/a.scene"
check "a scene gone opens from the text the state carries, the same picture" sh -c '
  "$1" open "$2/a.raystep" --screenshot "$2/c.png" 2>"$2/warn2" && grep -q "cannot be read" "$2/warn2" && cmp "$2/a.png" "$2/c.png"' _ "$BIN" "$T/moved"
