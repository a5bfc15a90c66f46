#!/bin/sh
# tests/po/test_portuguese.sh — the window in Portuguese shows no English:
# the whole window is exported as a PDF page (the window's own drawing
# code) in English and in Portuguese at the same step, its text read back
# with pdftotext, and every word of the Portuguese page that the English
# page also has must be one of the lecture's names, a word of the C
# listing, or a word both languages spell alike; the same for every
# lesson's slides, and the lessons' Portuguese vectors are written with ';'
# between their components. TAP output.
BIN=${RAYSTEP:-build/raystep}
OUT=${BUILD:-build}/test-logs/portuguese
mkdir -p "$OUT"
# The lecture's names, the C listing's words, the precisions' names (as
# --precision spells them, in the status bar), and words the same in both.
# (Also Portuguese words spelt as in English: pixels, real, cone; and the
# equations' subscripted names, s_near read back as "snear" or "s near" and
# X_p as "Xp", as the column's width spaces them; the derivations' formulas,
# "4ac" and "sgn(b)"; the keys of the scroll hint; words spelt alike, "as"
# among them; the camera's cross products' components, VV_y read as "VVy";
# the words of "export --panel equations", a command line a note names.)
ALLOWED="Po Pa UP VV DXTV DYTV DXTF DYTF VV0 VV1 RX RY Tx Ty TX TY OBS ALVO
  for if intersec putpixel cor pixel Pixel virtual NaN
  pixels incremental real cone min max snear sfar near far sx sy sz sxmin sxmax symin symax szmin szmax
  Xp Xv Yp Yv Zp Zv ac sgn Ctrl PgDn PgUp perpendicular faces
  float double long quad
  Home as
  VVx VVy VVz UPx UPy UPz DXTVx DXTVy DXTVz
  export panel equations"
if ! command -v pdftotext >/dev/null 2>&1; then echo "ok 1 - # SKIP pdftotext is not installed"; exit 0; fi
n=0
page() { # page NAME LANG ARGS...: the window's text at a step
  name=$1; lang=$2; shift 2
  "$BIN" --lang "$lang" export "$@" -o "$OUT/$name-$lang.pdf" >/dev/null 2>&1 &&
    pdftotext "$OUT/$name-$lang.pdf" "$OUT/$name-$lang.txt"
}
words() { grep -oE '[[:alpha:]]{2,}' "$1" | sort -u; }
check() { # check NAME ARGS...
  name=$1; shift
  n=$((n + 1))
  if ! page "$name" en "$@" || ! page "$name" pt "$@"; then echo "not ok $n - $name: export failed"; return; fi
  words "$OUT/$name-en.txt" >"$OUT/$name-en.words"
  english=$(words "$OUT/$name-pt.txt" | grep -Fx -f "$OUT/$name-en.words" | grep -Fxv "$(echo $ALLOWED | tr ' ' '\n')")
  total=$(words "$OUT/$name-pt.txt" | wc -l)
  if [ -z "$english" ] && [ "$total" -gt 20 ]; then echo "ok $n - $name: $total words, none English"
  else echo "not ok $n - $name: English in the Portuguese window: $(echo $english) ($total words)"; fi
}
check stepping scenes/lecture-16x12.scene --pixel 8,6 --substep 3
check as-written scenes/lecture-16x12.scene --as-written --pixel 3,2
check objects scenes/shapes.scene --pixel 130,130
check frame-end scenes/lecture.scene

# Every lesson's slides in Portuguese (the window's panels, the status bar
# and the narration of each slide, as export draws them): no English word
# that the English deck also has, the options and paths of a command line
# (--precision, scenes/telephoto.scene) set aside. Beside the words above:
# names (Lambert, Blinn, Phong, Kahan, sRGB), the lecture's Portuguese terms
# the English narration quotes (Vetor Inicial, vetores-deslocamento), the
# commands' names, words Portuguese spells alike, the C listing's return and
# a hex colour's letters (upper case, or the tree panel's lower case
# "#ededed"); and the scene's keywords and the English term
# that lesson 9 names as such ("o specular e o shininess da cena",
# "intermediário (halfway)").
DECK="Lambert Blinn Phong Kahan sRGB Vetor Inicial vetores deslocamento raystep bench
  perpendicular horizontal linear normal Pixels zero bits face do no return specular shininess halfway"
prose() { perl -CSD -pe 's{\S*[/|=.]\S*[[:alpha:]]\S*|--\S+}{ }g' "$1" | grep -oE '[[:alpha:]]{2,}' |
  grep -Evx '[0-9A-F]*[A-F][0-9A-F]*|[a-f]{6}' | sort -u; }
for lesson in lessons/*.lua; do
  n=$((n + 1)); d=deck-$(basename "$lesson" .lua)
  if ! page "$d" en "$lesson" || ! page "$d" pt "$lesson"; then
    echo "not ok $n - $lesson: export failed"; continue
  fi
  prose "$OUT/$d-en.txt" >"$OUT/$d-en.words"
  english=$(prose "$OUT/$d-pt.txt" | grep -Fx -f "$OUT/$d-en.words" |
    grep -Fxv "$(echo $ALLOWED $DECK | tr ' ' '\n')")
  total=$(prose "$OUT/$d-pt.txt" | wc -l)
  if [ -z "$english" ] && [ "$total" -gt 50 ]; then echo "ok $n - $lesson in Portuguese: $total words on its slides, none English"
  else echo "not ok $n - $lesson: English on its Portuguese slides: $(echo $english) ($total words)"; fi
done
# A vector in a lesson's Portuguese text separates its components with
# "; ", as the panels and the trace do, the comma being the decimal
# separator: "(0; 0,8; 0,6)", and integer vectors too, "(0; 1; 0)". A
# number, a comma and a space, then a number and another comma or a
# semicolon, inside parentheses, is a vector written the English way.
n=$((n + 1))
num='[−-]?[0-9]+(,[0-9]+)?'
commas=$(grep -noE 'pt = "[^"]*"' lessons/*.lua | grep -E "\\(\s*$num, $num(, $num|;)" )
if [ -z "$commas" ]; then echo "ok $n - the lessons' Portuguese vectors separate their components with ';'"
else echo "not ok $n - a Portuguese vector with ',' between its components: $commas"; fi
# A size in a lesson's text, "320 × 240", is never broken across lines: the
# spaces around its × are non-breaking ones.
n=$((n + 1))
sizes=$(grep -noE '(pt|en) = "[^"]*"' lessons/*.lua | grep -E '[0-9] × ?[0-9]|[0-9] ?× [0-9]')
if [ -z "$sizes" ]; then echo "ok $n - the lessons' sizes keep their numbers together"
else echo "not ok $n - a size with breaking spaces around its ×: $sizes"; fi
# The system's reason that a message carries (strerror's) reads in
# Portuguese too, from the C library's own catalogue where one is installed.
n=$((n + 1))
if [ ! -f /usr/share/locale/pt_BR/LC_MESSAGES/libc.mo ]; then
  echo "ok $n - # SKIP the C library has no Portuguese catalogue here"
else
  msg=$(LANG=pt_BR.UTF-8 LANGUAGE= LC_ALL= "$BIN" render /no-such-folder/none.scene -o "$OUT/none.png" 2>&1)
  if [ "$msg" = "/no-such-folder/none.scene: não foi possível ler: Arquivo ou diretório inexistente" ]; then
    echo "ok $n - LANG=pt_BR.UTF-8: the system's reason in Portuguese"
  else echo "not ok $n - LANG=pt_BR.UTF-8: $msg"; fi
fi
# Where no Portuguese catalogue is found (the program alone in a folder,
# the one named by RAYSTEP_LOCALEDIR empty, nothing installed), --lang pt
# says which catalogue it missed, and the command still does its work, in
# English.
n=$((n + 1))
lone=$(mktemp -d /tmp/rs-lone-XXXXXX)
mkdir "$lone/none"
cp "$BIN" "$lone/raystep"
if [ -f /usr/local/share/locale/pt_BR/LC_MESSAGES/raystep.mo ]; then
  echo "ok $n - # SKIP a catalogue is installed in /usr/local"
elif RAYSTEP_LOCALEDIR="$lone/none" "$lone/raystep" --lang pt render scenes/lecture-16x12.scene \
       -o "$lone/out.png" 2>"$lone/err" && [ -s "$lone/out.png" ] &&
     grep -qF "raystep: --lang pt: no catalogue $lone/none/pt_BR/LC_MESSAGES/raystep.mo; the messages stay in English" "$lone/err"; then
  echo "ok $n - no catalogue: --lang pt says where it looked, and renders in English"
else
  echo "not ok $n - no catalogue: --lang pt: $(cat "$lone/err")"
fi
rm -rf "$lone"
