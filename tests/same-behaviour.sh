#!/bin/sh
# tests/same-behaviour.sh — the same behaviour from two builds of raystep:
#
#   sh tests/same-behaviour.sh OLD_RAYSTEP NEW_RAYSTEP [DIR]
#
# runs every scene (scenes/, tests/bad-input/, the scenes of tests/*/),
# every lesson and lesson fixture (lessons/, tests/lesson/fixtures/,
# tests/bad-input/*.lua, the hostile lessons of tests/lesson/hostile/ that
# end at once) of DIR (default: this checkout) through trace (text and
# --json, at a few pixels and one outside the screen), render, export (SVG
# in every precision, PNG and PDF in double, each panel between the
# sub-steps of a pixel, a range of steps, a lesson as a PDF deck) and lesson
# --check, in the four precisions in English and in double in Portuguese,
# with both binaries, and compares what each wrote byte for byte: standard
# output, standard error, exit status and every file it made. Each
# difference is printed with its command line; the last line counts the
# runs and the differences, and the exit status is 1 when there was any.
#
# A change meant to keep behaviour (a move, a merge of files, a rename) is
# checked by building the program before and after it: copy build/raystep
# and build/locale (the catalogues the program finds beside itself) to
# another folder first, e.g.
#   mkdir -p /tmp/ref && cp -a build/raystep build/locale /tmp/ref/
#   ... change, make build/raystep ...
#   sh tests/same-behaviour.sh /tmp/ref/raystep build/raystep
#
# The two binaries run side by side, each in a folder of its own, with the
# same absolute paths to the scenes and lessons and the same relative output
# names, so the messages are the same. The lessons' time limit (1 s of wall
# time) can make a run on a loaded machine end differently from the run
# before it: a run that differs is run again with both binaries, and when
# they then agree it is counted as unstable, not as a difference.
#
# What keeps it short: a scene that cannot be read gets its messages only;
# the pixels traced are (0, 0), the end of the first row and the centre
# (on a screen of more than 80000 pixels a pixel of the third row), since
# trace and export replay the pixels before the one asked for, and quad's
# software arithmetic does so some 30 times slower than double; the
# benchmark scenes (scenes/bench-*), large on purpose, run in double only;
# a render is of at most 320000 pixels in double, 80000 in the others.
# It takes a few minutes on two idle cores. It is not part of `make test`,
# which tests one build.
set -u
[ $# -ge 2 ] || { echo "usage: sh tests/same-behaviour.sh OLD_RAYSTEP NEW_RAYSTEP [DIR]" >&2; exit 2; }
abs() { case "$1" in /*) echo "$1" ;; *) echo "$PWD/$1" ;; esac; }
OLD=$(abs "$1"); NEW=$(abs "$2"); DIR=$(cd "${3:-.}" && pwd)
for b in "$OLD" "$NEW"; do [ -x "$b" ] || { echo "same-behaviour: $b is not a program" >&2; exit 2; }; done
W=$(mktemp -d /tmp/same-behaviour.XXXXXX); trap 'rm -rf "$W"' EXIT
# One environment for both: the language only from --lang, PDF dates fixed.
unset LANGUAGE LC_ALL LC_MESSAGES LC_CTYPE
export LANG=C.UTF-8 SOURCE_DATE_EPOCH=1700000000 SDL_VIDEODRIVER=dummy
PRECS="float double long quad"
runs=0; diffs=0; unstable=0

# once BINARY SIDE ARGS...: ARGS run by BINARY in $W/SIDE/files, its output
# and status kept in $W/SIDE. (The functions share the shell's variables:
# f is the file of the scene or lesson being run, k the functions' own.)
once() {
  b=$1; s=$2; shift 2
  rm -rf "$W/$s"; mkdir -p "$W/$s/files"
  (cd "$W/$s/files" && "$b" "$@" >"$W/$s/stdout" 2>"$W/$s/stderr"; echo $? >"$W/$s/status")
}
both() { once "$OLD" old "$@" & once "$NEW" new "$@"; wait; }
# differ: what differs between the two sides, one word a line, or nothing.
differ() {
  for k in stdout stderr status; do cmp -s "$W/old/$k" "$W/new/$k" || echo "$k"; done
  (cd "$W/old/files" && find . -type f) >"$W/old.list"
  (cd "$W/new/files" && find . -type f) >"$W/new.list"
  sort -u "$W/old.list" "$W/new.list" | while read -r k; do
    cmp -s "$W/old/files/$k" "$W/new/files/$k" || echo "file ${k#./}"
  done
}
# run ARGS...: one command line with both binaries, compared.
run() {
  runs=$((runs + 1))
  both "$@"
  d=$(differ)
  [ -z "$d" ] && return
  both "$@"
  if [ -z "$(differ)" ]; then
    unstable=$((unstable + 1)); echo "UNSTABLE (agreed when run again): raystep $*"; return
  fi
  diffs=$((diffs + 1))
  echo "DIFFERENT: raystep $*"
  echo "$d" | sed 's/^/  /'
  for k in stdout stderr; do
    echo "$d" | grep -qx "$k" && diff "$W/old/$k" "$W/new/$k" | head -n 8 | sed "s/^/  $k: /"
  done
  echo "$d" | grep -qx status && echo "  status: $(cat "$W/old/status") -> $(cat "$W/new/status")"
}

# Tx and Ty from a scene's screen line ("2 2" when it has none).
size() {
  set -- $(sed -n 's/^screen[[:space:]]\{1,\}\([0-9]\{1,\}\)[[:space:]]\{1,\}\([0-9]\{1,\}\).*/\1 \2/p' "$1" | head -n 1)
  echo "${1:-2} ${2:-2}"
}

scene() { # scene FILE
  f=$1
  set -- $(size "$f"); tx=$1; ty=$2
  if [ $((tx * ty)) -le 80000 ]; then mid="$((tx / 2)),$((ty / 2))"; else mid="$((tx / 2)),2"; fi
  # A scene that cannot be read: its messages, in every precision and both languages.
  if ! (cd "$W" && "$OLD" trace "$f" --pixel 0,0 >/dev/null 2>&1); then
    for p in $PRECS; do
      run --lang en --precision $p trace "$f" --pixel 0,0
      run --lang en --precision $p trace "$f" --pixel 0,0 --json
    done
    for l in en pt; do
      run --lang $l trace "$f" --pixel 0,0
      run --lang $l render "$f" -o out.png
      run --lang $l export "$f" -o out.svg
    done
    return
  fi
  # The benchmark scenes are large on purpose: with effects, reaching any
  # pixel first counts the sub-steps of the whole frame, seconds in double
  # and minutes in quad. They run in double only, and render below 320000 pixels.
  case $(basename "$f") in
    bench-*)
      run trace "$f" --pixel 0,0
      run trace "$f" --pixel 0,0 --json
      run export "$f" --pixel 0,0 -o out.svg
      [ $((tx * ty)) -le 320000 ] && run render "$f" -o out.png
      return ;;
  esac
  # (0, 0), the end of the first row, the centre; in English in every
  # precision, in Portuguese in double (the digits do not depend on the
  # language, nor the words on the precision); the pixel's own sub-steps
  # with each panel; a range of sub-steps.
  for l in en pt; do
    for x in 0,0 "$((tx - 1)),0" "$mid"; do
      run --lang $l trace "$f" --pixel "$x"
      run --lang $l trace "$f" --pixel "$x" --json
    done
    run --lang $l trace "$f" --pixel 100000,0
    [ $((tx * ty)) -le 320000 ] && run --lang $l render "$f" -o out.png
    run --lang $l export "$f" --pixel "$mid" -o out.svg
  done
  run export "$f" --pixel "$mid" -o out.png
  run export "$f" --pixel "$mid" -o out.pdf
  for p in float long quad; do
    for x in 0,0 "$((tx - 1)),0" "$mid"; do run --precision $p trace "$f" --pixel "$x"; done
    run --precision $p trace "$f" --pixel "$mid" --json
    [ $((tx * ty)) -le 80000 ] && run --precision $p render "$f" -o out.png
    run --precision $p export "$f" --pixel "$mid" -o out.svg
  done
  for n in 1 2; do
    for panel in code equations schematic; do
      run --lang pt export "$f" --pixel "$mid" --substep $n --panel $panel -o sub.svg
    done
  done
  run export "$f" --range "0,0..1,0" --every sub --panel code -o step.png
}

lesson() { # lesson FILE
  for p in $PRECS; do run --lang en --precision $p lesson --check "$1"; done
  run --lang pt lesson --check "$1"
}
for f in "$DIR"/lessons/*.lua; do for l in en pt; do run --lang $l export "$f" -o deck.pdf; done; done

for f in "$DIR"/scenes/*.scene "$DIR"/tests/*/*.scene; do [ -f "$f" ] && scene "$f"; done
for f in "$DIR"/lessons/*.lua "$DIR"/tests/lesson/fixtures/*.lua "$DIR"/tests/bad-input/*.lua; do
  [ -f "$f" ] && lesson "$f"
done
# The hostile lessons but the one that runs into the time limit between the
# debugger's actions (a second each, and where it stops depends on the load).
for f in "$DIR"/tests/lesson/hostile/*.lua; do
  case $(basename "$f") in busy-debugger.lua) continue ;; esac
  for l in en pt; do run --lang $l lesson --check "$f"; done
done
echo "$runs runs, $diffs different, $unstable unstable"
[ "$diffs" -eq 0 ]
