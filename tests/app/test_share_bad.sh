#!/bin/sh
# tests/app/test_share_bad.sh — hostile states (docs/share.md): a truncated,
# edited or hostile state, or one that names a file outside what the rule
# allows, is refused with the field and its position (file:line:col, or
# state:1:col for a line), exit status 2, no window and no crash; no file
# but the one scene the state names is opened. The expected positions are
# counted by hand from the texts below.
BIN=${RAYSTEP:-build/raystep}
TAP_NAME=share-bad . tests/tap.sh
SDL_VIDEODRIVER=dummy; export SDL_VIDEODRIVER
mkdir -p "$T/d"
cp scenes/lecture-16x12.scene "$T/x.scene"
cp scenes/lecture-16x12.scene "$T/d/ok.scene"
H=0000000000000000

# refused STATE EXPECTED: `raystep open STATE` exits 2 within 10 s, says
# EXPECTED (a fixed string) on stderr, writes no screenshot.
refused() {
  rm -f "$T/shot.png"
  timeout 10 "$BIN" open "$1" --screenshot "$T/shot.png" 2>"$T/err"
  st=$?
  [ "$st" -eq 2 ] && grep -qF -- "$2" "$T/err" && [ ! -e "$T/shot.png" ] && ! grep -q "$(printf '\033')" "$T/err"
}

printf 'raystep=1;scene=d/ok.scene;scene-hash=%s;step=12x\n' $H >"$T/edited.raystep"
# raystep=1; (10) scene=d/ok.scene; (17) scene-hash=H; (28) step= (5): col 61
check "an edited step is refused at its field and column" \
  refused "$T/edited.raystep" "edited.raystep:1:61: field 'step': '12x' is not a position"
printf '# a comment\nraystep=1\nscene=d/ok.scene\nscene-hash=%s\nstep=3\nzoom=100\n' $H >"$T/zoom.raystep"
check "a value out of its range is refused at its line and column" \
  refused "$T/zoom.raystep" "zoom.raystep:6:6: field 'zoom': '100' is not a number from 1 to 64"
check "a truncated line is refused where it stops" \
  refused "raystep=1;scene=d/ok.scene;scene-ha" "state:1:28: 'scene-ha' is not a field KEY=VALUE"
check "a state without its step is refused" \
  refused "raystep=1;scene=d/ok.scene;scene-hash=$H" "field 'step' is missing"
check "a later version is refused" refused "raystep=2;scene=d/ok.scene" "version 2 is not one this raystep reads"
check "a field given twice is refused at the second" \
  refused "raystep=1;step=1;step=2" "state:1:18: field 'step' is given twice"
check "a control byte in a value is refused, and not echoed" \
  refused "$(printf 'raystep=1;scene=a\033b.scene')" "state:1:18: field 'scene': byte 0x1B must be written %1B"
check "a bad percent escape is refused at the '%'" \
  refused "raystep=1;scene=a%4.scene" "state:1:18: field 'scene': '%' is not followed by two hexadecimal digits"
printf 'raystep=1;scene=../x.scene;scene-hash=%s;step=0' $H >"$T/d/up.raystep"
check "a scene out of the state's folder ('..') is refused, though the file is there" \
  refused "$T/d/up.raystep" "up.raystep:1:17: field 'scene': '../x.scene' climbs out of the state's folder"
printf 'raystep=1;scene=/etc/passwd;scene-hash=%s;step=0' $H >"$T/d/etc.raystep"
check "a scene that is not a .scene file is refused" \
  refused "$T/d/etc.raystep" "field 'scene': '/etc/passwd' does not end in .scene"
mkfifo "$T/d/pipe.scene" 2>/dev/null
printf 'raystep=1;scene=pipe.scene;scene-hash=%s;step=0' $H >"$T/d/pipe.raystep"
check "a scene that is a pipe is refused at once, not waited on" \
  refused "$T/d/pipe.raystep" "not a regular file"
check "a word that is neither a state file nor a line is refused" refused "$T/none.raystep" "is neither a state file"
"$BIN" render scenes/lecture-16x12.scene -o "$T/plain.png" >/dev/null 2>&1
check "a PNG that carries no state is refused" refused "$T/plain.png" "carries no state"
head -c 3000 /dev/urandom >"$T/noise.raystep"
check "random bytes are refused, not a crash" sh -c '
  timeout 10 "$1" open "$2" --screenshot "$3/n.png" 2>/dev/null; [ $? -eq 2 ] && [ ! -e "$3/n.png" ]' _ "$BIN" "$T/noise.raystep" "$T"
check "a step past the frame's end opens at its end, with a warning" sh -c '
  h=$(python3 -c "import sys
h = 14695981039346656037
for b in open(sys.argv[1], \"rb\").read():
    h = ((h ^ b) * 1099511628211) % 2**64
print(\"%016x\" % h)" "$2/d/ok.scene")
  "$1" open "raystep=1;scene=$2/d/ok.scene;scene-hash=$h;step=999999" --screenshot "$2/end.png" 2>"$2/w" &&
  grep -q "step 999999 is past the end" "$2/w" && ! grep -q "has changed" "$2/w"' _ "$BIN" "$T"

# A lesson starts from a state: state "FILE.raystep" puts its debugger at
# the state's step, where V is the one `trace` computes for that pixel; a
# state that does not load makes `lesson --check` refuse the lesson with its
# FILE:LINE and the state's field and position.
mkdir -p "$T/les"
cp scenes/lecture-16x12.scene "$T/les/"
"$BIN" "$T/les/lecture-16x12.scene" --size 320x180 --actions "run-to-pixel:4:2,F11" \
  --save-state "$T/les/step.raystep" --screenshot "$T/les/s.png" >/dev/null 2>&1
V=$("$BIN" trace "$T/les/lecture-16x12.scene" --pixel 5,2 --json |
  python3 -c 'import json, sys; print(",".join(repr(c) for c in json.load(sys.stdin)["ray"]["V"]))')
printf 'title{en = "s", pt = "s"}\nstate "step.raystep"\nexpect("V", {%s}, 1e-12)\n' "$V" >"$T/les/good.lua"
check "a lesson's state() starts at the state's step: V is trace's V of pixel (5, 2)" "$BIN" lesson --check "$T/les/good.lua"
printf 'title{en = "s", pt = "s"}\nstate "raystep=1;scene=lecture-16x12.scene;scene-hash=%s;step=x"\n' $H >"$T/les/bad.lua"
check "lesson --check refuses a state that does not load, with file:line and the field's column" sh -c '
  "$1" lesson --check "$2" >"$3" 2>&1; [ $? -eq 2 ] && grep -q "bad.lua:2: state: state:1:" "$3" && grep -q "field .step.: .x. is not a position" "$3"' \
  _ "$BIN" "$T/les/bad.lua" "$T/les/bad.out"
printf 'title{en = "s", pt = "s"}\nstate "../step.raystep"\n' >"$T/les/up.lua"
check "a lesson's state file may not climb out of its folder" sh -c '
  "$1" lesson --check "$2" >"$3" 2>&1; [ $? -eq 2 ] && grep -q "up.lua:2: state:" "$3"' _ "$BIN" "$T/les/up.lua" "$T/les/up.out"
echo "# an edit" >>"$T/les/lecture-16x12.scene"
check "a lesson refuses a state whose scene has changed" sh -c '
  "$1" lesson --check "$2" >"$3" 2>&1; [ $? -eq 2 ] && grep -q "has changed since the state was made" "$3"' _ "$BIN" "$T/les/good.lua" "$T/les/ch.out"
