#!/bin/sh
# tests/front/test_export.sh — `raystep export` from the outside: formats,
# ranges, pages, text in the PDF, well-formed SVG, and failures that leave
# nothing behind. Prints TAP lines ("ok N - ...", "not ok N - ...").
#
# The agreement of the PNG, SVG and PDF of one frame, pixel by pixel, is
# tested in tests/draw/test_export.c; here the program's own behaviour is.
# Tests run as root, whom permissions do not stop: unwritable places are a
# path under a regular file, /proc, and /dev/full for a full disk.
BIN=${RAYSTEP:-build/raystep}
SCENE=scenes/lecture-16x12.scene
TAP_NAME=export-cli . tests/tap.sh # $T, n and check (one TAP line a command)
ex() { "$BIN" export "$SCENE" "$@"; }
count() { ls -A "$1" | wc -l; }
fails_cleanly() { # fails_cleanly WANT_MESSAGE DIR_TO_STAY_EMPTY ARGS...: exit 1, the message, nothing left
  want=$1; where=$2; shift 2
  before=$(count "$where")
  ex "$@" 2>"$T/err"; st=$?
  [ "$st" -eq 1 ] || { echo "exit status $st, not 1"; return 1; }
  grep -qF "$want" "$T/err" || { echo "message: $(cat "$T/err"), wanted: $want"; return 1; }
  [ "$(count "$where")" -eq "$before" ] || { echo "left behind in $where:"; ls -A "$where"; return 1; }
}

size() { identify -format '%wx%h' "$1"; }
pages() { pdfinfo "$1" | sed -n 's/^Pages: *//p'; }

pngs() {
  ex --pixel 5,3 --substep 3 -o "$T/one.png" && [ "$(size "$T/one.png")" = 1280x720 ] &&
  ex --panel code --size 640x480 --scale 2 -o "$T/code.png" && [ "$(size "$T/code.png")" = 1280x960 ]
}
# the light theme is the default: the page's background is the light grey
light_default() {
  ex --panel equations -o "$T/eq.png" &&
  [ "$(convert "$T/eq.png" -format '%[hex:p{1,1}]' info:)" = E9E9E9 ] &&
  ex --panel equations --theme dark -o "$T/eqd.png" &&
  [ "$(convert "$T/eqd.png" -format '%[hex:p{1,1}]' info:)" = 121418 ]
}
# SOURCE_DATE_EPOCH dates a PDF, so that the same export twice (a second
# apart) is the same file; without it the PDF says when it was made; a
# value that is no number of seconds is refused, and nothing written
reproducible() {
  SOURCE_DATE_EPOCH=1700000000 ex --pixel 5,3 -o "$T/a.pdf" && sleep 1 &&
  SOURCE_DATE_EPOCH=1700000000 ex --pixel 5,3 -o "$T/b.pdf" && cmp "$T/a.pdf" "$T/b.pdf" &&
  pdfinfo "$T/a.pdf" | grep -q '^CreationDate: *Tue Nov 14 22:13:20 2023' &&
  ex --pixel 5,3 -o "$T/c.pdf" && ! pdfinfo "$T/c.pdf" | grep -q 'Nov 14 22:13:20 2023' &&
  mkdir "$T/soon" && SOURCE_DATE_EPOCH=soon ex --pixel 5,3 -o "$T/soon/d.pdf" 2>"$T/err"; st=$?
  echo "status $st: $(cat "$T/err")"
  [ $st -eq 2 ] && grep -qF "SOURCE_DATE_EPOCH: 'soon' is not a whole number of seconds since 1970" "$T/err" &&
  [ "$(count "$T/soon")" -eq 0 ] && SOURCE_DATE_EPOCH=soon ex --pixel 5,3 -o "$T/soon/e.png"
}
svg_well_formed() {
  ex --pixel 5,3 -o "$T/one.svg" && xmllint --noout "$T/one.svg" &&
  ex --pixel 5,3 -o "$T/one.dat" --format svg && xmllint --noout "$T/one.dat" &&
  grep -q 'width="1280px"' "$T/one.svg"
}
# text stays text: the panels' words and the lecture's numbers can be found
pdf_text() {
  ex --pixel 5,3 -o "$T/one.pdf" && pdftotext "$T/one.pdf" "$T/one.txt" &&
  grep -q 'Pixel (x, y) = (5, 3)' "$T/one.txt" && grep -q 'Physical screen' "$T/one.txt" &&
  grep -q 'Scan loop' "$T/one.txt" &&
  ex --pixel 5,3 --lang pt -o "$T/pt.pdf" && pdftotext "$T/pt.pdf" - | grep -q 'Tela física'
}
# --camera NAME: the camera's step just after NAME is built, worked out in
# the equations panel, the status bar saying which step; the vectors not
# built yet are not on the page
camera_steps() {
  ex --camera DXTV -o "$T/dxtv.pdf" && pdftotext "$T/dxtv.pdf" "$T/dxtv.txt" &&
  grep -q 'The camera, step 2 of 8: DXTV' "$T/dxtv.txt" &&
  grep -q 'camera step 2 of 8: DXTV' "$T/dxtv.txt" &&
  grep -q 'DXTV = (10, 0, −4) / 10.77 = (0.9285, 0, −0.3714)' "$T/dxtv.txt" &&
  ! grep -q 'VV1 =  *(' "$T/dxtv.txt" &&
  ex --camera RY --lang pt -o "$T/ry.pdf" && pdftotext "$T/ry.pdf" - | grep -q 'A câmera, passo 4 de 8: RX' &&
  ex --camera VV0 -o "$T/vv0.png" && [ "$(size "$T/vv0.png")" = 1280x720 ] &&
  # DXTV, a unit vector on a screen 115470 wide (|VV| = 10⁵), drawn 2×10⁴ times as long
  printf 'observer 0 0 100000\ntarget 0 0 0\nangle 60\nscreen 16 12\nup 0 1 0\n' > "$T/big.scene" &&
  "$BIN" export "$T/big.scene" --camera DYTV --panel schematic -o "$T/big.png" --layout-json "$T/big.json" &&
  grep -q '"DXTV ×2×10⁴"' "$T/big.json" && grep -q '"DYTV ×2×10⁴"' "$T/big.json" &&
  # the thinned grid's caption once the screen has its size (RX), not before
  "$BIN" export scenes/shapes.scene --camera DYTV --panel schematic -o "$T/s3.png" --layout-json "$T/s3.json" &&
  ! grep -q 'a grid line every' "$T/s3.json" &&
  "$BIN" export scenes/shapes.scene --camera RX --panel schematic -o "$T/s4.png" --layout-json "$T/s4.json" &&
  grep -q 'a grid line every' "$T/s4.json"
}
# the status bar is on the page, the window's "? keys" hint is not: a page has no keys
no_key_hint() {
  for lang in en pt; do
    ex --pixel 5,3 --lang $lang -o "$T/hint.pdf" && pdftotext "$T/hint.pdf" "$T/hint.txt" || return 1
    grep -q '(5, 3) ' "$T/hint.txt" || { echo "$lang: no status bar"; return 1; }
    if grep -E '\? (keys|teclas)' "$T/hint.txt"; then echo "$lang: the key hint is on the page"; return 1; fi
  done
}
range_files() {
  mkdir "$T/seq" && ex --range 0,0..3,0 -o "$T/seq/frame.png" &&
  [ "$(count "$T/seq")" -eq 4 ] && for i in 1 2 3 4; do [ -s "$T/seq/frame-000$i.png" ] || return 1; done &&
  ! cmp -s "$T/seq/frame-0001.png" "$T/seq/frame-0004.png"
}
range_pages() {
  ex --range 0,0..3,0 -o "$T/r.pdf" && [ "$(pages "$T/r.pdf")" = 4 ] &&
  ex --range 1,0:1..1,0:7 --every sub -o "$T/sub.pdf" && [ "$(pages "$T/sub.pdf")" = 7 ] &&
  ex --range 0,0..15,11 --every row -o "$T/rows.pdf" && [ "$(pages "$T/rows.pdf")" = 13 ]
}
# a later file of a range that cannot be written: no frame of the range appears
range_all_or_nothing() {
  mkdir -p "$T/aon/frame-0003.png" &&
  fails_cleanly "frame-0003.png: cannot write: Is a directory" "$T/aon" --range 0,0..5,0 -o "$T/aon/frame.png"
}
# a shorter range to the same name removes the longer one's later frames
# (f-0006 to f-0016, and f-0018 past a gap), and nothing else: another
# extension, another stem; a read-only stale frame stays without --force and is said
stale_frames() {
  mkdir "$T/st" && ex --range 0,6..15,6 --panel image --size 160x120 -o "$T/st/f.png" &&
  [ "$(count "$T/st")" -eq 16 ] && touch "$T/st/f-0018.png" "$T/st/f-0017.svg" "$T/st/g-0009.png" &&
  ex --range 0,6..4,6 --panel image --size 160x120 -o "$T/st/f.png" || return 1
  echo "left: $(ls "$T/st" | tr '\n' ' ')"
  [ "$(ls "$T/st" | tr '\n' ' ')" = "f-0001.png f-0002.png f-0003.png f-0004.png f-0005.png f-0017.svg g-0009.png " ] &&
  ex --range 0,6..9,6 --panel image --size 160x120 -o "$T/st/f.png" && chmod a-w "$T/st/f-0008.png" &&
  ex --range 0,6..4,6 --panel image --size 160x120 -o "$T/st/f.png" 2>"$T/err" || return 1
  cat "$T/err"
  grep -qF "f-0008.png: left from an earlier, longer range, not removed" "$T/err" && [ -e "$T/st/f-0008.png" ] &&
  [ ! -e "$T/st/f-0006.png" ] && [ ! -e "$T/st/f-0009.png" ] &&
  ex --range 0,6..4,6 --panel image --size 160x120 -o "$T/st/f.png" --force && [ ! -e "$T/st/f-0008.png" ] && [ "$(count "$T/st")" -eq 7 ]
}
usage_errors() {
  for args in "-o $T/x.webp" "-o $T/x.png --panel window" "-o $T/x.png --pixel 16,0" \
              "-o $T/x.png --pixel 5,3 --substep 8" "-o $T/x.png --substep 2" \
              "-o $T/x.png --range 3,0..1,0" "-o $T/x.png --size 10x10" "-o $T/x.png --view front" \
              "-o $T/x.png --errata nope" "--pixel 1,1" "-o $T/x.png --camera DXTX" \
              "-o $T/x.png --camera VV --pixel 1,1" "-o $T/x.png --camera"; do
    # shellcheck disable=SC2086
    ex $args 2>"$T/err"; st=$?
    [ "$st" -eq 2 ] || { echo "'$args': exit $st"; return 1; }
    grep -q '^raystep: ' "$T/err" || { echo "'$args': $(cat "$T/err")"; return 1; }
  done
  [ ! -e "$T/x.png" ] && [ ! -e "$T/x.webp" ]
  ex -o "$T/x.png" --pixel 5,3 --substep 8 2>&1 | grep -q 'pixel (5, 3) has 7 sub-steps, not 8'
}
# options that cannot hold together: exit 2, the reason, nothing written
conflicts() {
  mkdir "$T/cf" || return 1
  for args in "-o $T/cf/a.svg --format pdf" "-o $T/cf/a.png --format svg" "-o $T/cf/s.pdf --scale 2" \
              "-o $T/cf/s.svg --scale 0.5" "-o $T/cf/s.dat --format pdf --scale 2"; do
    # shellcheck disable=SC2086
    ex $args 2>"$T/err"; st=$?
    echo "'$args': exit $st: $(cat "$T/err")"
    [ "$st" -eq 2 ] || return 1
  done
  [ "$(count "$T/cf")" -eq 0 ] &&
  ex -o "$T/cf/a.svg" --format pdf 2>&1 | grep -qF "a.svg: the name says svg but --format says pdf" &&
  ex -o "$T/cf/s.pdf" --scale 2 2>&1 | grep -qF -- "--scale is for PNG and GIF only" &&
  ex -o "$T/cf/a.svg" --format svg && ex -o "$T/cf/s.pdf" --scale 1 && ex -o "$T/cf/b.dat" --format pdf &&
  [ "$(count "$T/cf")" -eq 3 ]
}
# a bad value of a fixed set lists the set; a missing folder is named
messages() {
  ex -o "$T/x.png" --panel schematics 2>&1 |
    grep -qF "export: --panel: bad value 'schematics'; valid: image, schematic, code, equations, tree, all" &&
  ex -o "$T/x.png" --every=col 2>&1 | grep -qF "; valid: sub, pixel, row" &&
  ex -o "$T/x.png" --theme grey 2>&1 | grep -qF "; valid: light, dark" &&
  ex -o "$T/missing/dir/a.png" 2>&1 | grep -qF "missing/dir/a.png: cannot write: the folder $T/missing/dir does not exist" &&
  [ ! -e "$T/missing" ] && [ ! -e "$T/x.png" ]
}
# every command answers --help (and -h) on standard output with its own usage and options
command_help() {
  for c in debug render trace export bench lesson check open; do
    "$BIN" $c --help >"$T/h" 2>"$T/herr"; st=$?
    [ "$st" -eq 0 ] && [ ! -s "$T/herr" ] && grep -q "^raystep $c" "$T/h" && grep -q -- '--precision' "$T/h" ||
      { echo "$c: exit $st: $(cat "$T/h" "$T/herr")"; return 1; }
  done
  "$BIN" export --help | grep -q -- '--panel PANEL' && "$BIN" export "$SCENE" -h | grep -q -- '--range FROM..TO' &&
  "$BIN" render -h | grep -q -- '--stats' && ! "$BIN" render -h | grep -q -- '--panel' &&
  "$BIN" bench --help | grep -q -- '--accuracy' && "$BIN" --lang pt export --help | grep -q 'opções de export'
}
# the PDF's title is the scene file's name, not the folders it was given with
pdf_title() {
  ex -o "$T/t1.pdf" && "$BIN" export "$(pwd)/$SCENE" -o "$T/t2.pdf" &&
  pdfinfo "$T/t1.pdf" | grep -q '^Title: *lecture-16x12.scene$' &&
  pdfinfo "$T/t2.pdf" | grep -q '^Title: *lecture-16x12.scene$'
}
# the equations panel in a file holds the whole derivation: every object's
# discriminant and roots as the trace gives them (rounded to the panel's four
# significant digits, minus as U+2212), the pixel and V, and no scroll note or
# key; --object K keeps that object's lines (and the outcome) alone
sig4() { printf '%.4g' "$1" | sed 's/^-/−/'; }
trace_values() { # trace_values SCENE X,Y: Δ and the roots of every object, one a line
  "$BIN" trace "$1" --pixel "$2" | sed -n 's/^ *Δ = \(.*\)/\1/p; s/^ *roots *\(s = .*\)/\1/p' |
    sed 's/s = //g; s/, /\n/g' | grep -v '^none$'
}
equations_whole() {
  trace_values scenes/lecture.scene 160,120 >"$T/want" && [ "$(wc -l <"$T/want")" -ge 6 ] || return 1
  for args in "" "--size 1280x720" "--size 1280x720 --font-scale 1.6" "--size 640x480"; do
    # shellcheck disable=SC2086
    "$BIN" export scenes/lecture.scene --pixel 160,120 --panel equations $args -o "$T/eqw.pdf" &&
      pdftotext "$T/eqw.pdf" "$T/eqw.txt" || return 1
    while read -r x; do
      grep -qF -- "$(sig4 "$x")" "$T/eqw.txt" || { echo "'$args': no $(sig4 "$x")"; return 1; }
    done <"$T/want"
    for w in 'Pixel (x, y) = (160, 120)' '−3.98' 'object 0' 'object 1' 'object 2' 'object 3' 'is nearest'; do
      grep -qF -- "$w" "$T/eqw.txt" || { echo "'$args': no '$w'"; return 1; }
    done
    if grep -E 'more lines|▲|▼|Ctrl|wheel' "$T/eqw.txt"; then echo "'$args': a scroll note"; return 1; fi
  done
  "$BIN" export scenes/lecture.scene --pixel 160,120 --panel equations --object 2 -o "$T/eq2.pdf" &&
    pdftotext "$T/eq2.pdf" "$T/eq2.txt" && grep -qF '−1284' "$T/eq2.txt" && grep -qF 'object 2' "$T/eq2.txt" &&
    ! grep -qF '479.6' "$T/eq2.txt" && ! grep -qF 'object 3' "$T/eq2.txt" && grep -qF 'is nearest' "$T/eq2.txt" &&
    ! ex --object 1 -o "$T/eq3.pdf" 2>/dev/null && ! ex --panel equations --object 4 -o "$T/eq3.pdf" 2>/dev/null &&
    [ ! -e "$T/eq3.pdf" ] &&
  # a page too small for every line at the smallest type says what it leaves out
  "$BIN" export scenes/lecture.scene --pixel 160,120 --panel equations --size 400x300 -o "$T/eq4.pdf" &&
    pdftotext "$T/eq4.pdf" - | tr '\n' ' ' | grep -qF 'more lines: a larger page (--size) shows them'
}
# SVG keeps pixels sharp: a 400 × 300 picture (past the size drawn cell by
# cell) on a 2400 × 1800 page, rendered by rsvg-convert, shows in the middle
# of every cell exactly the PNG's colour (tests/front/svg_cells.py reads the
# picture's place from the layout report); the schematic's virtual screen
# is drawn with no mask or filter
svg_sharp() {
  command -v rsvg-convert >/dev/null && command -v python3 >/dev/null || return 0
  sed 's/^screen .*/screen 400 300/' scenes/lecture.scene >"$T/big.scene" &&
  "$BIN" export "$T/big.scene" --panel image --size 2400x1800 -o "$T/big.png" --layout-json "$T/big.json" &&
  "$BIN" export "$T/big.scene" --panel image --size 2400x1800 -o "$T/big.svg" &&
  rsvg-convert "$T/big.svg" -o "$T/big-svg.png" &&
  convert "$T/big.png" -depth 8 "rgb:$T/a.rgb" && convert "$T/big-svg.png" -depth 8 "rgb:$T/b.rgb" &&
  python3 tests/front/svg_cells.py "$T/big.json" 400 300 2400 1800 "$T/a.rgb" "$T/b.rgb" || return 1
  ex --pixel 5,3 --panel schematic -o "$T/sch.svg" || return 1
  if grep -E '<mask|<filter|mask="|filter="' "$T/sch.svg"; then echo "the schematic has a mask or a filter"; return 1; fi
}
# a range as one animated GIF: a frame per step of the range (row 3's 16
# pixels; the 12 rows and the first pixel with --every row), each shown
# 100/fps hundredths of a second, looping; --fps for another format and a
# lesson's deck as a GIF are refused with nothing written
gif_animation() {
  mkdir "$T/gif" &&
  ex --range 0,3..15,3 --panel image --size 400x300 --fps 4 -o "$T/gif/scan.gif" &&
  [ "$(identify "$T/gif/scan.gif" | wc -l)" -eq 16 ] &&
  [ "$(identify -format '%T %Wx%H\n' "$T/gif/scan.gif" | sort -u)" = "25 400x300" ] &&
  identify -verbose "$T/gif/scan.gif" | grep -q 'Iterations: 0' || return 1
  # each frame writes only what changed: frames 8 and 16, composed, are the
  # PNGs of pixels (7, 3) and (15, 3) but for the few text pixels that 256
  # colours a frame round (2 % of a channel; counted: 4 of 120000)
  convert "$T/gif/scan.gif" -coalesce "$T/gif/c-%02d.ppm" &&
  for k in 7 15; do
    ex --pixel $k,3 --panel image --size 400x300 -o "$T/p$k.png" || return 1
    d=$(compare -metric AE -fuzz 2% "$T/gif/c-$(printf %02d $k).ppm" "$T/p$k.png" null: 2>&1)
    echo "frame of pixel ($k, 3): $d pixels differ"
    [ "$d" -le 100 ] || return 1
  done
  rm "$T"/gif/c-*.ppm &&
  ex --range 0,0..15,11 --every row -o "$T/gif/rows.gif" &&
  [ "$(identify "$T/gif/rows.gif" | wc -l)" -eq 13 ] &&
  [ "$(identify -format '%T\n' "$T/gif/rows.gif" | sort -u)" = 50 ] &&
  [ "$(count "$T/gif")" -eq 2 ] || return 1
  ex --range 0,3..15,3 --fps 4 -o "$T/gif/x.png" 2>/dev/null; [ $? -eq 2 ] || return 1
  ex --range 0,3..15,3 --fps 100 -o "$T/gif/x.gif" 2>/dev/null; [ $? -eq 2 ] || return 1
  "$BIN" export "$T/deck.lua" -o "$T/gif/deck.gif" 2>/dev/null; [ $? -eq 2 ] || return 1
  [ "$(count "$T/gif")" -eq 2 ]
}
# a symbolic link stays a link to the new file; /dev/stdout, a pipe or a redirected
# file, is written through and stays what it was
links_and_stdout() {
  echo old > "$T/out/real.png" && ln -s real.png "$T/out/link.png" && ex -o "$T/out/link.png" &&
  [ -L "$T/out/link.png" ] && [ "$(size "$T/out/real.png")" = 1280x720 ] &&
  rm "$T/out/link.png" "$T/out/real.png" &&
  ex -o /dev/stdout --format svg | xmllint --noout - &&
  ex -o /dev/stdout --format svg > "$T/redirected.svg" && xmllint --noout "$T/redirected.svg" &&
  [ -L /dev/stdout ] || [ -c /dev/stdout ]
}
# progress on a terminal only: through script(1)'s pseudo-terminal, and not into a pipe
progress() {
  command -v script >/dev/null || return 0
  script -qec "$BIN export $SCENE --range 0,0..15,0 -o $T/p.pdf" /dev/null | tr '\r' '\n' |
    grep -q 'raystep: export: 16/16 ' &&
  [ -z "$(ex --range 0,0..15,0 -o "$T/p.pdf" 2>&1)" ]
}
# a lesson of four steps, three of them marked as slides
cp "$SCENE" "$T/deck.scene"
cat > "$T/deck.lua" <<'LUA'
title { en = "Deck test", pt = "Teste do baralho" }
scene "deck.scene"
say { en = "First slide: before the first pixel.", pt = "Primeiro slide: antes do primeiro pixel." }
slide()
pause()
step_into()
say { en = "Not a slide.", pt = "Nenhum slide." }
pause()
step_over()
say { en = "Second slide: pixel (0, 0) written.", pt = "Segundo slide: pixel (0, 0) escrito." }
slide()
pause()
run_to_pixel(5, 3)
say { en = "Third slide: pixel (5, 3).", pt = "Terceiro slide: pixel (5, 3)." }
expect("Po", { 4, 3, 10 })
slide()
LUA
sed 's/expect("Po", { 4, 3, 10 })/expect("Po", { 4, 3, 11 })/' "$T/deck.lua" > "$T/wrong.lua"
grep -v 'slide()' "$T/deck.lua" > "$T/none.lua"
deck_pages() {
  "$BIN" export "$T/deck.lua" -o "$T/deck.pdf" && [ "$(pages "$T/deck.pdf")" = 3 ] &&
  pdfinfo "$T/deck.pdf" | grep -q 'Title: *Deck test' &&
  pdftotext "$T/deck.pdf" "$T/deck.txt" &&
  grep -q 'First slide: before the first pixel.' "$T/deck.txt" &&
  grep -q 'Second slide: pixel (0, 0) written.' "$T/deck.txt" &&
  grep -q 'Third slide: pixel (5, 3).' "$T/deck.txt" && ! grep -q 'Not a slide' "$T/deck.txt" &&
  ! grep -E 'F11|Ctrl\+' "$T/deck.txt" && grep -q 'The camera is built' "$T/deck.txt" &&
  pdftotext -f 3 -l 3 "$T/deck.pdf" - | grep -q 'Pixel (x, y) = (5, 3)'
}
deck_portuguese() {
  "$BIN" export "$T/deck.lua" --lang pt -o "$T/deck-pt.pdf" && [ "$(pages "$T/deck-pt.pdf")" = 3 ] &&
  pdftotext "$T/deck-pt.pdf" - | grep -q 'Segundo slide: pixel (0, 0) escrito.' &&
  pdftotext "$T/deck-pt.pdf" - | grep -q 'Tela física'
}
deck_files() {
  mkdir "$T/pngdeck" && "$BIN" export "$T/deck.lua" -o "$T/pngdeck/slide.png" &&
  [ "$(count "$T/pngdeck")" -eq 3 ] && [ "$(size "$T/pngdeck/slide-0003.png")" = 1280x720 ]
}
# a lesson of the course: a page for each slide() it calls
deck_of_the_course() {
  want=$(grep -c '^slide()' lessons/02-view-vector.lua) &&
  "$BIN" export lessons/02-view-vector.lua -o "$T/course.pdf" && [ "$(pages "$T/course.pdf")" = "$want" ]
}
# a deck's pages are slides: the lesson's title on each, the panels in one
# place whatever the narration's length (the words of their titles and the
# status bar at the same boxes on every page), no window key
deck_fixed_geometry() {
  "$BIN" export lessons/07-sphere.lua -o "$T/l07.pdf" && np=$(pages "$T/l07.pdf") && [ "$np" -ge 3 ] || return 1
  for i in $(seq 1 "$np"); do
    [ "$(pdftotext -f "$i" -l "$i" "$T/l07.pdf" - | head -n 1)" = "7. The line–sphere intersection" ] ||
      { echo "page $i: no title"; return 1; }
    pdftotext -f "$i" -l "$i" -bbox "$T/l07.pdf" - | grep -E '>(Physical|Scan|Observer|fixed)<' >"$T/boxes-$i"
    [ "$(wc -l <"$T/boxes-$i")" -ge 4 ] || { echo "page $i: panels not found"; return 1; }
    cmp "$T/boxes-1" "$T/boxes-$i" || { echo "page $i: panels moved"; diff "$T/boxes-1" "$T/boxes-$i"; return 1; }
  done
  ! pdftotext "$T/l07.pdf" - | grep -E 'F11|Ctrl\+'
}
# a figure for a slide: one panel, 9 cm wide in points, its text 10 pt at
# least (the layout report's glyph heights, at 300 dpi in the PNG)
figure() {
  ex --pixel 8,6 --panel schematic --figure --width 9cm -o "$T/fig.svg" --layout-json "$T/fig.json" &&
  xmllint --noout "$T/fig.svg" && grep -qE 'width="2[3-5][0-9]pt"' "$T/fig.svg" &&
  python3 tests/layout/check_layout.py --rules text-too-small --body-px 10 "$T/fig.json" >/dev/null &&
  ex --pixel 8,6 --panel schematic --figure --width 3.5in --hide grid,names --line-width 1.5 -o "$T/fig.pdf" &&
  pdfinfo "$T/fig.pdf" | grep -qE 'Page size: *2[2-5][0-9](\.[0-9]+)? x' &&
  ! pdftotext "$T/fig.pdf" - | grep -qx 'VV' &&
  ex --range 8,6:1..8,6:6 --every sub --panel schematic --figure -o "$T/figs.pdf" &&
  [ "$(pdfinfo -f 1 -l 6 "$T/figs.pdf" | grep -c 'size: *255 x ')" -eq 6 ] &&
  [ "$(pdfinfo -f 1 -l 6 "$T/figs.pdf" | sed -n 's/^Page .*size: *//p' | sort -u | wc -l)" -eq 1 ] &&
  ex --pixel 8,6 --panel image --figure --background transparent -o "$T/fig.png" &&
  [ "$(convert "$T/fig.png" -format '%[channels]' info:)" = srgba ] &&
  [ "$(convert "$T/fig.png" -format '%[fx:p{0,0}.a]' info:)" = 0 ]
}
# a figure's options are refused where they mean nothing: exit 2, nothing written
figure_errors() {
  mkdir "$T/fe" || return 1
  for args in "--figure" "--figure --panel all" "--panel schematic --width 9cm" \
              "--panel schematic --figure --width 9furlongs" "--panel schematic --figure --width 0.5cm" \
              "--panel schematic --figure --hide grid,sky" "--panel schematic --figure --background grey" \
              "--panel schematic --figure --line-width 0"; do
    # shellcheck disable=SC2086
    ex --pixel 8,6 $args -o "$T/fe/f.png" 2>"$T/err"; st=$?
    [ "$st" -eq 2 ] || { echo "$args: exit $st"; return 1; }
    [ "$(count "$T/fe")" -eq 0 ] || { echo "$args: wrote"; return 1; }
  done
  ex --pixel 8,6 --panel schematic --figure --hide grid,sky -o "$T/fe/f.png" 2>&1 |
    grep -qF "cannot tell 'sky' (captions, numbers, grid, ground, names)" &&
  "$BIN" export lessons/07-sphere.lua --panel schematic --figure -o "$T/fe/l.pdf" 2>/dev/null; [ $? -eq 2 ] &&
  [ "$(count "$T/fe")" -eq 0 ]
}
deck_failures() {
  mkdir "$T/bad" &&
  "$BIN" export "$T/wrong.lua" -o "$T/bad/x.pdf" 2>"$T/err"; st=$?
  [ "$st" -eq 2 ] && grep -q 'wrong.lua:' "$T/err" && [ "$(count "$T/bad")" -eq 0 ] || { echo "wrong: $st $(cat "$T/err")"; return 1; }
  "$BIN" export "$T/none.lua" -o "$T/bad/x.pdf" 2>"$T/err"; st=$?
  [ "$st" -eq 2 ] && grep -q 'marks no step as a slide' "$T/err" && [ "$(count "$T/bad")" -eq 0 ] || { echo "none: $st $(cat "$T/err")"; return 1; }
  "$BIN" export "$T/deck.lua" --pixel 1,1 -o "$T/bad/x.pdf" 2>/dev/null; [ $? -eq 2 ] || return 1
  "$BIN" export "$T/deck.lua" --as-written -o "$T/bad/x.pdf" 2>/dev/null; [ $? -eq 2 ] || return 1
  "$BIN" export "$T/deck.lua" -o /dev/full --format pdf 2>"$T/err"; st=$?
  [ "$st" -eq 1 ] && grep -q 'No space left on device' "$T/err" || { echo "full: $st $(cat "$T/err")"; return 1; }
  [ "$(count "$T/bad")" -eq 0 ]
}
mkdir "$T/out"
touch "$T/out/regular"
under_a_file() { fails_cleanly "Not a directory" "$T/out" -o "$T/out/regular/x.png"; }
in_proc() { fails_cleanly "/proc/raystep-x.pdf: cannot write: " "$T/out" -o /proc/raystep-x.pdf; }
full_disk() {
  for f in png svg pdf; do
    fails_cleanly "/dev/full: cannot write: No space left on device" "$T/out" -o /dev/full --format $f || return 1
  done
  fails_cleanly "No space left on device" "$T/out" --range 0,0..3,0 -o /dev/full --format pdf &&
  [ -c /dev/full ] && ! ls -A /dev | grep -q '^\.full\.' # written directly: no temporary beside it
}
small_pages() { # pages too small for a panel's content are still drawn: panels too low for a picture leave it out
  for f in png pdf svg; do ex --range 0,0..1,0 --size 200x71 -o "$T/small.$f" || return 1; done
  [ "$(pages "$T/small.pdf")" = 2 ] && pdfinfo "$T/small.pdf" | grep -q 'Page size: *200 x 71 pts' &&
    [ "$(size "$T/small-0001.png")" = 200x71 ] && [ -s "$T/small-0002.svg" ] &&
    for p in image schematic code equations; do ex --pixel 1,0 --panel "$p" --size 200x64 -o "$T/p.png" || return 1; done
}
replaces_whole() { # an existing file is replaced by the new one, whole
  echo old > "$T/out/keep.png" && ex -o "$T/out/keep.png" && [ "$(size "$T/out/keep.png")" = 1280x720 ] &&
  [ "$(count "$T/out")" -eq 2 ]
}

if ! command -v pdftotext >/dev/null || ! command -v xmllint >/dev/null || ! command -v identify >/dev/null; then
  echo "ok 1 - # SKIP pdftotext (poppler-utils), xmllint (libxml2-utils) or ImageMagick missing"
  exit 0
fi
check "PNG at its size, and --scale 2 doubles it" pngs
check "light theme by default, dark on request" light_default
check "SVG is well-formed XML, named or by --format" svg_well_formed
check "PDF dated by SOURCE_DATE_EPOCH: the same export is the same bytes" reproducible
check "PDF text can be extracted, in English and Portuguese" pdf_text
check "--camera NAME: a step of the camera's construction, worked out" camera_steps
check "a page has the status bar but not the window's key hint" no_key_hint
check "a range writes numbered files" range_files
check "a range in PDF is one page per frame, by pixel, sub-step and row" range_pages
check "a range that fails at a later file writes none of it" range_all_or_nothing
check "a shorter range to the same name leaves none of a longer one's frames" stale_frames
check "bad command lines exit 2 and write nothing" usage_errors
check "conflicting options (--format against the name, --scale for SVG or PDF) exit 2, nothing written" conflicts
check "a bad value lists the allowed ones, a missing folder is named" messages
check "every command answers --help" command_help
check "an equations export holds every line of the derivation, or one object's" equations_whole
check "an SVG's cells rendered by rsvg-convert have the PNG's exact colours; no mask in the schematic" svg_sharp
check "the PDF's title is the scene's file name, without its folders" pdf_title
check "a path under a regular file fails cleanly" under_a_file
check "a path in /proc fails cleanly" in_proc
check "a full disk (/dev/full) fails cleanly in every format" full_disk
check "an existing file is replaced whole" replaces_whole
check "a page of 200 × 71, too small for the picture, is drawn in every format" small_pages
check "a symbolic link is followed, /dev/stdout written through" links_and_stdout
check "a lesson deck: a page per slide, its narration as text" deck_pages
check "a range as an animated GIF: its frames, its rate, looping" gif_animation
check "a lesson deck in Portuguese" deck_portuguese
check "a lesson deck as numbered PNG files" deck_files
check "a deck of one of the course's lessons" deck_of_the_course
check "a failing lesson, a lesson without slides, bad options, a full disk: no deck" deck_failures
check "a deck's pages have a title each and their panels in one place" deck_fixed_geometry
check "a figure for a slide: one panel, in points, its text 10 pt at least" figure
check "a figure's options that mean nothing are refused, nothing written" figure_errors
check "a range reports its progress on a terminal, and only there" progress
