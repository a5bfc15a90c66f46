#!/bin/sh
# tests/bad-input/test_bad_input.sh — hostile input, one case per kind of it
# (docs/robustness.md): each case runs raystep and expects its exit status,
# the exact first line of its message, a message that is printable UTF-8
# (no raw byte of the input reaches the terminal), and no output file left
# behind. The scenes are beside this script; the huge ones are made here.
# Prints TAP lines.
R=${RAYSTEP:-build/raystep}
D=tests/bad-input
T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
export LANG=C.UTF-8 LC_ALL= LANGUAGE=
n=0

# case NAME STATUS 'EXPECTED FIRST LINE' COMMAND... : runs the command with
# stdout to $T/stdout (or where OUT says), stderr to $T/err.
case_() {
  name=$1 want=$2 line=$3; shift 3
  n=$((n + 1))
  rm -f "$T/out.png" "$T/out.svg" "$T/out.pdf"
  "$@" >"${OUT:-$T/stdout}" 2>"$T/err"
  got=$?
  first=$(head -n 1 "$T/err")
  why=""
  [ "$got" -eq "$want" ] || why="exit $got, expected $want"
  [ "$first" = "$line" ] || why="$why; message: $first"
  # every byte of the message is valid UTF-8, and no control character but the newline
  iconv -f UTF-8 -t UTF-8 "$T/err" >/dev/null 2>&1 || why="$why; the message is not UTF-8"
  tr -d '\n' <"$T/err" | LC_ALL=C grep -q '[[:cntrl:]]' && why="$why; a control byte in the message"
  for f in "$T"/out.*; do [ -e "$f" ] && why="$why; $f left behind"; done
  if [ -z "$why" ]; then echo "ok $n - $name"; else echo "not ok $n - $name: $why"; fi
}
render() { case_ "$1" "$2" "$3" "$R" render "$4" -o "$T/out.png"; }

# ---- malformed numbers ----------------------------------------------------
render "malformed number: two points" 2 \
  "$D/malformed-number.scene:5:28: expected a number after 'radius', found '1.2.5'" "$D/malformed-number.scene"
render "malformed number: a letter for a digit" 2 \
  "$D/malformed-letter.scene:3:7: expected a number after 'angle', found '6O'" "$D/malformed-letter.scene"
render "malformed number: too large for a real" 2 \
  "$D/overflow.scene:5:28: number '1e99999' is beyond ±1.8e+75, the largest a scene's number can be in double (the intersections raise lengths to the fourth power)" \
  "$D/overflow.scene"

# ---- numbers whose powers overflow, or that underflow (precision.h) ----------
# 2^250 ≈ 1.8e75 in double, 2^26 ≈ 6.7e7 in float: the fourth power of a
# length stays finite; long double's 2^4090 holds 1e200, double's 1e20.
render "a sphere at 1e200: its |f|² overflows in double" 2 \
  "$D/huge-sphere.scene:5:19: number '-1e200' is beyond ±1.8e+75, the largest a scene's number can be in double (the intersections raise lengths to the fourth power); --precision long can hold it" \
  "$D/huge-sphere.scene"
render "the camera at 1e160: refused for its size, not called parallel to UP" 2 \
  "$D/far-camera.scene:1:10: number '1e160' is beyond ±1.8e+75, the largest a scene's number can be in double (the intersections raise lengths to the fourth power); --precision long can hold it" \
  "$D/far-camera.scene"
case_ "a sphere at 1e20 in float" 2 \
  "$D/far-sphere-float.scene:7:19: number '-1e20' is beyond ±6.7e+07, the largest a scene's number can be in float (the intersections raise lengths to the fourth power); --precision double can hold it" \
  "$R" render "$D/far-sphere-float.scene" -o "$T/out.png" --precision float
case_ "the same sphere in double: lit, as --precision float says" 0 "" \
  "$R" trace "$D/far-sphere-float.scene" --pixel 0,0
grep -q '^  nearest      object 0 (sphere), s = 9e+19$' "$T/stdout" && n=$((n + 1)) && echo "ok $n - double hits it at s = 9e19" ||
  { n=$((n + 1)); echo "not ok $n - double hits it at s = 9e19: $(grep nearest "$T/stdout")"; }
case_ "a radius that underflows in float says so" 2 \
  "$D/tiny-radius-float.scene:5:28: number '1e-50' underflows in float: its smallest normal number is 1.2e-38; --precision double can hold it" \
  "$R" render "$D/tiny-radius-float.scene" -o "$T/out.png" --precision float
render "rays too long for the formulas at a wide angle" 2 \
  "$D/wide-rays.scene:3: the rays V reach |V| = 1.63053e+77 at the screen's corners, beyond 1.4474e+76, the longest a ray can be in double (8 times its largest number); narrow the angle or bring the target nearer" \
  "$D/wide-rays.scene"

# ---- huge files and lines of megabytes --------------------------------------
head -c 17000000 /dev/zero | tr '\0' '#' >"$T/huge.scene"
render "huge file (17 MB)" 2 "$T/huge.scene: the file is larger than 16 MiB, too large for a scene" "$T/huge.scene"
{ printf 'observer 0 0 5\ntarget 0 0 0\nangle 60\nscreen 4 3\nsphere center 0 0 0 radius 1'
  head -c 3000000 /dev/zero | tr '\0' ' '; printf 'colour 1 0 0\n'; } >"$T/wide.scene"
render "a line of 3 MB" 2 \
  "$T/wide.scene:5:3000029: sphere: unknown attribute 'colour' (did you mean 'color'?)" "$T/wide.scene"
{ printf 'observer 0 0 5\ntarget 0 0 0\nscreen 4 3\nangle '
  head -c 2000000 /dev/zero | tr '\0' '7'; printf '\n'; } >"$T/long-number.scene"
render "a number of 2 MB" 2 "$T/long-number.scene:4:7: number '7777777777777777777777777777777777777777...' has more than 63 characters" \
  "$T/long-number.scene"

# ---- inputs that are not regular files -----------------------------------------
# A named pipe (FIFO) with no writer would block a plain open for ever and a
# device never ends: each is refused before a byte is read, at once
# (timeout's 124 fails the case if it hangs), naming the file and what it is.
mkfifo "$T/pipe.scene" "$T/pipe.lua"
fifo="cannot read: a named pipe (FIFO), not a regular file"
case_ "render: a FIFO as the scene" 2 "$T/pipe.scene: $fifo" timeout 20 "$R" render "$T/pipe.scene" -o "$T/out.png"
case_ "trace: a FIFO as the scene" 2 "$T/pipe.scene: $fifo" timeout 20 "$R" trace "$T/pipe.scene" --pixel 1,1
case_ "export: a FIFO as the scene" 2 "$T/pipe.scene: $fifo" timeout 20 "$R" export "$T/pipe.scene" -o "$T/out.png"
case_ "the window: a FIFO as the scene" 2 "$T/pipe.scene: $fifo" \
  timeout 20 env SDL_VIDEODRIVER=dummy "$R" "$T/pipe.scene" --screenshot "$T/out.png"
case_ "lesson --check: a FIFO as the lesson" 2 "raystep: $T/pipe.lua: $fifo" timeout 20 "$R" lesson --check "$T/pipe.lua"
printf 'title { en = "a FIFO for a scene" }\nscene "pipe.scene"\n' >"$T/fifo-scene.lua"
case_ "lesson --check: scene() naming a FIFO" 2 "$T/fifo-scene.lua:2: $T/pipe.scene: $fifo" \
  timeout 20 "$R" lesson --check "$T/fifo-scene.lua"
case_ "export: a lesson whose scene() names a FIFO" 2 "$T/fifo-scene.lua:2: $T/pipe.scene: $fifo" \
  timeout 20 "$R" export "$T/fifo-scene.lua" -o "$T/out.pdf"
case_ "a device as the scene (/dev/zero)" 2 "/dev/zero: cannot read: a device, not a regular file" \
  timeout 20 "$R" render /dev/zero -o "$T/out.png"
case_ "a directory as the scene" 2 "$D: cannot read: a directory, not a regular file" \
  timeout 20 "$R" render "$D" -o "$T/out.png"

# ---- binary garbage and bytes that are not UTF-8 -----------------------------
render "binary garbage, shown escaped" 2 \
  "$D/binary-garbage.scene:1:1: unknown statement '\\x7FELF\\x02\\x01\\x01\\x00\\xF2\\x89\\xB3I\\xC3\\x05\\xBF\\xF7\\x8C\\xEB...' (the statements are observer, target, angle, screen, up, background, ambient, light, effects, sphere, plane, disk, triangle, box, cylinder, cone, torus)" \
  "$D/binary-garbage.scene"
render "a Latin-1 word, shown escaped" 2 \
  "$D/latin1-word.scene:5:30: sphere: unknown attribute 'c\\xF4r' (the attributes are center, radius, color, diffuse, specular, shininess, reflect, transmit, ior, checker, square)" \
  "$D/latin1-word.scene"
bad=$(printf '%s/\377\001.scene' "$T")
render "a file name that is not UTF-8, shown escaped" 2 \
  "$T/\\xFF\\x01.scene: cannot read: No such file or directory" "$bad"
case_ "an option value that is not UTF-8, shown escaped" 2 \
  "raystep: --formula: unknown formula '\\xFFx' (formulas: stable, naive)" \
  "$R" render "$D/good.scene" -o "$T/out.png" "--formula=$(printf '\377x')"
case_ "a --precision value with control bytes, shown escaped" 2 \
  "raystep: --precision: unknown precision '\\x09=2\\x1B' (precisions: float, double, long, quad)" \
  "$R" render "$D/good.scene" -o "$T/out.png" --precision "$(printf '\t=2\033')"
case_ "a command word that is not UTF-8, shown escaped" 2 \
  "raystep: '\\xE9\\x1B[31m' is neither a command nor a scene file (commands: debug, render, trace, export, bench, lesson, check, compare, open, help; see raystep --help)" \
  "$R" "$(printf '\351\033[31m')"

# ---- missing attributes, unknown statements, NaN and infinity ----------------
render "missing attribute" 2 "$D/missing-attribute.scene:5:1: sphere: missing attribute 'radius'" \
  "$D/missing-attribute.scene"
render "missing statement" 2 \
  "$D/missing-screen.scene: missing 'screen' statement (Tx × Ty, the physical screen in pixels), e.g. screen 320 240" \
  "$D/missing-screen.scene"
render "unknown statement, did you mean" 2 \
  "$D/unknown-statement.scene:5:1: unknown statement 'spehre' (did you mean 'sphere'?)" "$D/unknown-statement.scene"
render "unknown kind, did you mean" 2 \
  "$D/unknown-kind.scene:5:1: unknown statement 'cilinder' (did you mean 'cylinder'?)" "$D/unknown-kind.scene"
# A scene word written in Portuguese, as a student of the lecture may: the
# message names the word to write ('cor' is one edit from 'ior', not a typo of it).
render "a statement in Portuguese names the scene's word" 2 \
  "$D/portuguese-statement.scene:5:1: unknown statement 'esfera' (the scene's words are English: esfera → sphere)" \
  "$D/portuguese-statement.scene"
render "an attribute in Portuguese names the scene's word" 2 \
  "$D/portuguese-attribute.scene:5:30: sphere: unknown attribute 'cor' (the scene's words are English: cor → color)" \
  "$D/portuguese-attribute.scene"
case_ "the same, in Portuguese" 2 \
  "$D/portuguese-attribute.scene:5:30: sphere: atributo desconhecido 'cor' (as palavras da cena são em inglês: cor → color)" \
  "$R" --lang pt render "$D/portuguese-attribute.scene" -o "$T/out.png"
render "NaN" 2 "$D/nan.scene:1:14: non-finite number 'NaN'" "$D/nan.scene"
render "infinity" 2 "$D/infinity.scene:5:18: non-finite number '-inf'" "$D/infinity.scene"
render "VV parallel to UP" 2 \
  "$D/vv-parallel-up.scene:5: VV = Pa - Po = (0, 0, -5) is parallel to UP = (0, 0, 1), so VV × UP = 0 and DXTV is undefined; move the target sideways or choose another 'up'" \
  "$D/vv-parallel-up.scene"
# There is no include statement, so a scene cannot include itself: the word is refused.
render "a scene that includes itself" 2 \
  "$D/self-include.scene:2:1: unknown statement 'include' (the statements are observer, target, angle, screen, up, background, ambient, light, effects, sphere, plane, disk, triangle, box, cylinder, cone, torus)" \
  "$D/self-include.scene"

# ---- Tx × Ty too large for memory --------------------------------------------
# 16384 × 16384 pixels is a valid screen, but 1 GiB of image: with 400 MB of
# address space the render and the export must say so. The sanitizers need
# terabytes of address space, so a sanitizer build skips these.
case "${BUILD:-build}" in
*san*) for i in 1 2 3 4 5; do n=$((n + 1)); echo "ok $n # skip screen too large for memory (sanitizer build)"; done ;;
*)
  case_ "render: Tx × Ty too large for memory" 1 "raystep: out of memory for a 16384×16384 image" \
    sh -c 'ulimit -v 400000; exec "$@"' sh "$R" render "$D/screen-too-large.scene" -o "$T/out.png"
  case_ "export: Tx × Ty too large for memory" 1 \
    "$D/screen-too-large.scene: out of memory for a 16384×16384 screen" \
    sh -c 'ulimit -v 600000; exec "$@"' sh "$R" export "$D/screen-too-large.scene" --panel image -o "$T/out.png"
  case_ "trace: Tx × Ty too large for memory" 1 "raystep: $D/screen-too-large.scene: out of memory for a 16384×16384 screen" \
    sh -c 'ulimit -v 400000; exec "$@"' sh "$R" trace "$D/screen-too-large.scene" --pixel 1,1
  case_ "bench: Tx × Ty too large for memory" 1 "raystep: out of memory for a 16384×16384 image" \
    sh -c 'ulimit -v 400000; exec "$@"' sh "$R" bench "$D/screen-too-large.scene" --frames 1
  case_ "the window: Tx × Ty too large for memory" 1 "$D/screen-too-large.scene: out of memory for a 16384×16384 screen" \
    sh -c 'ulimit -v 400000; exec "$@"' sh env SDL_VIDEODRIVER=dummy "$R" "$D/screen-too-large.scene" \
    --screenshot "$T/out.png" ;;
esac

# ---- unwritable outputs and a full disk ----------------------------------------
case_ "render into a folder that does not exist" 1 "raystep: $T/none/out.png: cannot write: the folder $T/none does not exist" \
  "$R" render "$D/good.scene" -o "$T/none/out.png"
case_ "render into a path under a file" 1 "raystep: $D/good.scene/out.png: cannot write: Not a directory" \
  "$R" render "$D/good.scene" -o "$D/good.scene/out.png"
case_ "render onto a full disk" 1 "raystep: /dev/full: cannot write: No space left on device" \
  "$R" render "$D/good.scene" -o /dev/full
case_ "export onto a full disk" 1 "raystep: /dev/full: cannot write: No space left on device" \
  "$R" export "$D/good.scene" --format svg --panel code -o /dev/full
OUT=/dev/full case_ "trace onto a full standard output" 1 "raystep: trace: cannot write the trace to standard output" \
  "$R" trace "$D/good.scene" --pixel 1,1
OUT=/dev/full case_ "trace --json onto a full standard output" 1 "raystep: trace: cannot write the trace to standard output" \
  "$R" trace "$D/good.scene" --pixel 1,1 --json
OUT=/dev/full case_ "render --stats onto a full standard output" 1 \
  "raystep: render: cannot write the statistics to standard output" \
  "$R" render "$D/good.scene" -o "$T/stats.png" --stats
OUT=/dev/full case_ "bench onto a full standard output" 1 "raystep: bench: cannot write the figures to standard output" \
  "$R" bench "$D/good.scene" --frames 1
OUT=/dev/full case_ "bench --accuracy onto a full standard output" 1 \
  "raystep: bench: cannot write the figures to standard output" "$R" bench --accuracy "$D/good.scene"
OUT=/dev/full case_ "lesson --check onto a full standard output" 1 \
  "raystep: cannot write to standard output: No space left on device" "$R" lesson --check "$D/time-limit.lua"
case_ "the window's screenshot onto a full disk" 1 "raystep: /dev/full: cannot write: No space left on device" \
  env SDL_VIDEODRIVER=dummy "$R" "$D/good.scene" --screenshot /dev/full
case_ "the window's screenshot into a folder that does not exist" 1 \
  "raystep: $T/none/out.png: cannot write: the folder $T/none does not exist" \
  env SDL_VIDEODRIVER=dummy "$R" "$D/good.scene" --screenshot "$T/none/out.png"
# A disk that fills part of the way through a file: a file-size limit of
# 20 KiB (the signal it raises ignored, so write() fails with EFBIG) under a
# 1280 × 720 export of about 140 KB. The old file stays, byte for byte, and
# no temporary file is left in the folder.
mkdir "$T/fill"
"$R" export scenes/lecture.scene -o "$T/fill/page.png" 2>/dev/null; cp "$T/fill/page.png" "$T/page0.png"
for f in png pdf svg; do
  case_ "a disk full part of the way through a $f export" 1 "raystep: $T/fill/page.$f: cannot write: File too large" \
    sh -c 'trap "" XFSZ; ulimit -f 40; exec "$@"' sh "$R" export scenes/lecture.scene --pixel 3,3 -o "$T/fill/page.$f"
done
n=$((n + 1))
if cmp -s "$T/fill/page.png" "$T/page0.png" && [ "$(ls -A "$T/fill")" = page.png ]; then
  echo "ok $n - a disk full part of the way keeps the old file and leaves nothing else"
else echo "not ok $n - after a disk full part of the way: $(ls -A "$T/fill" | tr '\n' ' ')"; fi
OUT=/dev/full case_ "help onto a full standard output" 1 "raystep: cannot write to standard output: No space left on device" \
  "$R" --help
# A failed render leaves the previous picture as it was.
"$R" render "$D/good.scene" -o "$T/keep.png" 2>/dev/null; cp "$T/keep.png" "$T/keep0.png"
"$R" render "$D/nan.scene" -o "$T/keep.png" 2>/dev/null
n=$((n + 1))
if cmp -s "$T/keep.png" "$T/keep0.png"; then echo "ok $n - a failed render keeps the old output"
else echo "not ok $n - a failed render changed the old output"; fi

# ---- lessons -------------------------------------------------------------------
case_ "broken UTF-8 in a narration" 2 \
  "$D/narration-not-utf8.lua:4: say: the text in 'pt' is not UTF-8 (byte 29 is 0xE3); save the lesson as UTF-8" \
  "$R" lesson --check "$D/narration-not-utf8.lua"
case_ "a lesson's own error, shown escaped" 2 "$D/lesson-error-bytes.lua:2: \\xFF\\x1B[31m" \
  "$R" lesson --check "$D/lesson-error-bytes.lua"
case_ "a lesson that names itself as its scene" 2 \
  "$D/lesson-self.lua:2: scene: 'lesson-self.lua' is not a relative path to a .scene file" \
  "$R" lesson --check "$D/lesson-self.lua"
# The wall-time safety net is the environment's RAYSTEP_LESSON_SECONDS when
# set (make test-valgrind raises it): a microsecond stops a lesson that
# passes in the default 10 s, and a value that is not a time is refused.
case_ "the same lesson in the default time" 0 "" "$R" lesson --check "$D/time-limit.lua"
case_ "a lesson past RAYSTEP_LESSON_SECONDS" 2 "$D/time-limit.lua:3: the lesson ran too long (more than 1e-06 s; set RAYSTEP_LESSON_SECONDS for more)" \
  env RAYSTEP_LESSON_SECONDS=0.000001 "$R" lesson --check "$D/time-limit.lua"
case_ "RAYSTEP_LESSON_SECONDS that is not a time" 2 \
  "raystep: $D/time-limit.lua: RAYSTEP_LESSON_SECONDS must be a number of seconds above 0 and at most 3600, not '\\xFFs'" \
  env RAYSTEP_LESSON_SECONDS="$(printf '\377s')" "$R" lesson --check "$D/time-limit.lua"
case_ "RAYSTEP_LESSON_SECONDS of 0" 2 \
  "raystep: $D/time-limit.lua: RAYSTEP_LESSON_SECONDS must be a number of seconds above 0 and at most 3600, not '0'" \
  env RAYSTEP_LESSON_SECONDS=0 "$R" lesson --check "$D/time-limit.lua"
# The budget of units of work is the environment's RAYSTEP_LESSON_BUDGET
# when set: one unit stops the lesson at its first action, and a value that
# is not a whole number of units from 1 to 10^15 is refused.
case_ "a lesson past RAYSTEP_LESSON_BUDGET" 2 "$D/time-limit.lua:3: the lesson's budget of 1 units of work is spent (Lua instructions, the debugger's sub-steps, pixels rendered; set RAYSTEP_LESSON_BUDGET for more)" \
  env RAYSTEP_LESSON_BUDGET=1 "$R" lesson --check "$D/time-limit.lua"
for v in 0 1e9 12x 1000000000000001 ''; do
  case_ "RAYSTEP_LESSON_BUDGET of '$v'" 2 \
    "raystep: $D/time-limit.lua: RAYSTEP_LESSON_BUDGET must be a whole number of units of work from 1 to 1000000000000000, not '$v'" \
    env RAYSTEP_LESSON_BUDGET="$v" "$R" lesson --check "$D/time-limit.lua"
done

# ---- a byte order mark (U+FEFF, EF BB BF) at the start -------------------------
# It is skipped: the scene draws the same picture as without it, an error on
# line 1 counts its column from after it, and a lesson runs.
{ printf '\357\273\277'; cat "$D/good.scene"; } >"$T/bom.scene"
n=$((n + 1))
"$R" render "$D/good.scene" -o "$T/plain.png" 2>/dev/null
"$R" render "$T/bom.scene" -o "$T/bom.png" 2>"$T/err"
st=$?
if [ "$st" -eq 0 ] && [ ! -s "$T/err" ] && cmp -s "$T/plain.png" "$T/bom.png"; then
  echo "ok $n - a scene that starts with a byte order mark draws as without it"
else
  echo "not ok $n - a scene with a byte order mark: exit $st, $(head -n 1 "$T/err")"
fi
rm -f "$T/plain.png" "$T/bom.png"
printf '\357\273\277bogus 1\n' >"$T/bom-bad.scene"
render "after a byte order mark, line 1's columns count from after it" 2 \
  "$T/bom-bad.scene:1:1: unknown statement 'bogus' (did you mean 'torus'?)" "$T/bom-bad.scene"
cp "$D/good.scene" "$T/beside.scene"
printf '\357\273\277scene "beside.scene"\nexpect("Tx", %s)\n' \
  "$(sed -n 's/^screen \([0-9]*\) .*/\1/p' "$D/good.scene")" >"$T/bom.lua"
case_ "a lesson that starts with a byte order mark runs" 0 "" "$R" lesson --check "$T/bom.lua"
