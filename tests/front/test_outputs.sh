#!/bin/sh
# tests/front/test_outputs.sh — what a command that writes may replace, and
# what an interrupted one leaves: an output that is the command's own input
# (the same path, a symbolic link, a hard link; a lesson, the scene a lesson
# loads, a window's scene) is refused and the input stays byte for byte; a
# replaced file keeps its permissions; a read-only one is replaced only with
# --force; SIGTERM, SIGINT and SIGHUP during a large render or a range leave
# no hidden temporary and only whole files, and the exit status says the
# signal. Prints TAP lines.
BIN=${RAYSTEP:-build/raystep}
TAP_NAME=outputs . tests/tap.sh # $T, n and check
# fresh: the scene as it should be, with its links (so that one case's
# damage cannot spoil the next)
fresh() {
  rm -f "$T/my.scene" "$T/link.png" "$T/hard.png"
  cp scenes/lecture-16x12.scene "$T/my.scene" && ln -s my.scene "$T/link.png" && ln "$T/my.scene" "$T/hard.png"
}
fresh
sum0=$(cksum <"$T/my.scene")
unchanged() { [ "$(cksum <"$T/my.scene")" = "$sum0" ] || { echo "the scene was changed"; return 1; }; }
temps() { ls -A "$1" | grep -c '^\.'; }
# refused WANT CMD...: exit 1, the message's first line WANT, the scene unchanged, no temporary
refused() {
  want=$1; shift
  fresh
  "$@" >/dev/null 2>"$T/err"; st=$?
  cat "$T/err"
  [ "$st" -eq 1 ] || { echo "exit status $st, not 1"; return 1; }
  [ "$(head -n 1 "$T/err")" = "$want" ] || { echo "wanted: $want"; return 1; }
  [ "$(temps "$T")" -eq 0 ] || { echo "a temporary is left"; ls -A "$T"; return 1; }
  unchanged
}
is_png() { [ "$(head -c 4 "$1" | od -An -c | tr -d ' ')" = "211PNG" ]; }
# a whole PNG ends in its IEND chunk (name and CRC)
whole_png() { [ "$(tail -c 8 "$1" | od -An -tx1 | tr -d ' \n')" = 49454e44ae426082 ]; }
mode() { stat -c %a "$1"; }

input_msg="cannot write: the output would replace the input $T/my.scene"
check "render -o the scene itself is refused" \
  refused "raystep: $T/my.scene: $input_msg" "$BIN" render "$T/my.scene" -o "$T/my.scene"
check "render -o a symbolic link to the scene is refused" \
  refused "raystep: $T/link.png: $input_msg" "$BIN" render "$T/my.scene" -o "$T/link.png"
check "render -o a hard link to the scene is refused" \
  refused "raystep: $T/hard.png: $input_msg" "$BIN" render "$T/my.scene" -o "$T/hard.png"
check "export -o the scene itself is refused" \
  refused "raystep: $T/my.scene: $input_msg" "$BIN" export "$T/my.scene" -o "$T/my.scene" --format png
check "export -o a hard link to the scene is refused (PDF)" \
  refused "raystep: $T/hard.pdf: $input_msg" \
  sh -c 'ln -f "$1/my.scene" "$1/hard.pdf" && exec "$2" export "$1/my.scene" -o "$1/hard.pdf"' sh "$T" "$BIN"
check "the window's --screenshot onto its scene is refused" \
  refused "raystep: $T/link.png: $input_msg" env SDL_VIDEODRIVER=dummy "$BIN" "$T/my.scene" --screenshot "$T/link.png"
check "bench --accuracy --chart onto a link to the scene is refused at once" \
  refused "raystep: $T/link.png: $input_msg" timeout 60 "$BIN" bench --accuracy "$T/my.scene" --chart "$T/link.png"
# a range whose second file would be the scene: refused, and none of the range written
fresh; cp "$T/my.scene" "$T/f-0002.png"
range_into_input() {
  "$BIN" export "$T/f-0002.png" --range 0,0..3,0 --panel image --size 320x240 -o "$T/f.png" 2>"$T/err"; st=$?
  cat "$T/err"
  [ "$st" -eq 1 ] && grep -qF "$T/f-0002.png: cannot write: the output would replace the input $T/f-0002.png" "$T/err" &&
  cmp -s "$T/f-0002.png" "$T/my.scene" && [ ! -e "$T/f-0001.png" ] && [ "$(temps "$T")" -eq 0 ]
}
check "a range with a file that is the scene is refused, no file written" range_into_input
rm -f "$T/f-0002.png"
# lessons: the lesson itself, and a scene the lesson loads
fresh; mkdir "$T/l"
cp "$T/my.scene" "$T/l/s.scene"
lesson() { printf 'title { en = "one slide" }\nscene "s.scene"\nsay { en = "a" }\nslide()\n' >"$T/l/one.lua"; }
lesson; lsum=$(cksum <"$T/l/one.lua"); ssum=$(cksum <"$T/l/s.scene")
lesson_into() { # lesson_into OUT: refused, the lesson and its scene unchanged
  lesson; cp "$T/my.scene" "$T/l/s.scene"
  "$BIN" export "$T/l/one.lua" -o "$1" --format pdf 2>"$T/err"; st=$?
  cat "$T/err"
  [ "$st" -eq 1 ] && grep -qF "$1: cannot write: the output would replace the input" "$T/err" &&
  [ "$(cksum <"$T/l/one.lua")" = "$lsum" ] && [ "$(cksum <"$T/l/s.scene")" = "$ssum" ] &&
  [ "$(temps "$T/l")" -eq 0 ]
}
check "export LESSON -o the lesson itself is refused" lesson_into "$T/l/one.lua"
check "export LESSON -o the scene it loads is refused" lesson_into "$T/l/s.scene"
lesson_elsewhere() { lesson; cp "$T/my.scene" "$T/l/s.scene"; "$BIN" export "$T/l/one.lua" -o "$T/l/deck.pdf"; }
check "the lesson's deck is still written elsewhere" lesson_elsewhere

# ---- permissions ------------------------------------------------------------------
keeps_0600() {
  fresh
  echo old >"$T/p.png" && chmod 600 "$T/p.png" &&
  "$BIN" render "$T/my.scene" -o "$T/p.png" && is_png "$T/p.png" && [ "$(mode "$T/p.png")" = 600 ] &&
  echo old >"$T/p.svg" && chmod 640 "$T/p.svg" &&
  "$BIN" export "$T/my.scene" --panel code -o "$T/p.svg" && grep -q '<svg' "$T/p.svg" && [ "$(mode "$T/p.svg")" = 640 ]
}
check "a replaced file keeps its permissions (0600, 0640)" keeps_0600
read_only() { # read_only CMD...: refused without --force, replaced with it, still 0444
  fresh
  echo old >"$T/ro.png" && chmod 444 "$T/ro.png"
  "$@" -o "$T/ro.png" 2>"$T/err"; st=$?
  cat "$T/err"
  [ "$st" -eq 1 ] || { echo "exit status $st without --force"; return 1; }
  grep -qxF "raystep: $T/ro.png: cannot write: the file is read-only" "$T/err" &&
  grep -qxF "raystep: --force replaces a read-only file (its permissions are kept)" "$T/err" &&
  [ "$(cat "$T/ro.png")" = old ] && [ "$(temps "$T")" -eq 0 ] &&
  "$@" -o "$T/ro.png" --force && is_png "$T/ro.png" && [ "$(mode "$T/ro.png")" = 444 ]
}
check "render: a read-only file is refused, and replaced with --force" read_only "$BIN" render "$T/my.scene"
check "export: a read-only file is refused, and replaced with --force" read_only "$BIN" export "$T/my.scene" --panel image

# ---- signals ----------------------------------------------------------------------
# An 8192 × 8192 render spends seconds writing its PNG (a temporary beside
# the name); a range of 192 frames stages 64 at a time. The signal comes
# once a temporary exists (or, for a range, once its first batch is named);
# env --default-signal undoes the SIGINT that a shell ignores in its
# background jobs. Afterwards: the signal's exit status, no temporary, and
# only whole files.
printf 'observer 0 0 5\ntarget 0 0 0\nangle 60\nscreen 8192 8192\nsphere center 0 0 0 radius 1 color 1 0 0\n' >"$T/big.scene"
# wait_for DIR PATTERN PID: until a name in DIR matches PATTERN (0), or the
# process ends or 150 s pass (1): a sanitizer build renders slowly
wait_for() {
  i=0
  while [ $i -lt 3000 ]; do
    ls -A "$1" | grep -q "$2" && return 0
    kill -0 "$3" 2>/dev/null || return 1
    sleep 0.05; i=$((i + 1))
  done
  return 1
}
signum() { case $1 in HUP) echo 1 ;; INT) echo 2 ;; TERM) echo 15 ;; esac; }
render_killed() { # render_killed SIG
  dir_="$T/r-$1"; mkdir "$dir_"
  env --default-signal=INT "$BIN" render "$T/big.scene" -o "$dir_/big.png" & pid=$!
  wait_for "$dir_" '^\.big\.png\.' $pid || { wait $pid; echo "no temporary was seen"; return 1; }
  kill -"$1" $pid; wait $pid; st=$?
  echo "exit status $st; left: $(ls -A "$dir_" | tr '\n' ' ')"
  [ "$st" -eq $((128 + $(signum "$1"))) ] && [ -z "$(ls -A "$dir_")" ]
}
range_killed() { # range_killed SIG WAIT_PATTERN: whole files only, a multiple of 64
  dir_="$T/q-$1-$(echo "$2" | tr -dc a-z0-9)"; mkdir "$dir_"; fresh
  env --default-signal=INT "$BIN" export "$T/my.scene" --range 0,0..15,11 --panel image --size 160x120 \
    -o "$dir_/f.png" 2>/dev/null & pid=$!
  wait_for "$dir_" "$2" $pid || { wait $pid; echo "$2 was not seen"; return 1; }
  kill -"$1" $pid; wait $pid; st=$?
  files=$(ls "$dir_" | wc -l)
  echo "exit status $st; $(temps "$dir_") temporaries, $files files"
  [ "$st" -eq $((128 + $(signum "$1"))) ] && [ "$(temps "$dir_")" -eq 0 ] && [ $((files % 64)) -eq 0 ] || return 1
  for f in "$dir_"/*; do [ -e "$f" ] || continue; whole_png "$f" || { echo "$f is not whole"; return 1; }; done
}
pdf_killed() { # pdf_killed SIG: a range's PDF is one temporary from the first page to the last
  dir_="$T/p-$1"; mkdir "$dir_"
  env --default-signal=INT "$BIN" export "$T/my.scene" --range 0,0..15,11 --every sub --size 640x360 \
    -o "$dir_/h.pdf" 2>/dev/null & pid=$!
  wait_for "$dir_" '^\.h\.pdf\.' $pid || { wait $pid; echo "no temporary was seen"; return 1; }
  kill -"$1" $pid; wait $pid; st=$?
  echo "exit status $st; left: $(ls -A "$dir_" | tr '\n' ' ')"
  [ "$st" -eq $((128 + $(signum "$1"))) ] && [ -z "$(ls -A "$dir_")" ]
}
for sig in TERM INT HUP; do
  check "SIG$sig during a large render's write leaves no temporary" render_killed $sig
  check "SIG$sig during a range's first batch leaves no temporary and no file" range_killed $sig '^\.f-0001'
  check "SIG$sig during a range's PDF leaves no temporary and no file" pdf_killed $sig
done
check "SIGTERM after a range's first batch leaves whole files only" range_killed TERM '^f-0001.png$'
