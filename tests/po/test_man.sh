#!/bin/sh
# tests/po/test_man.sh — the Portuguese man page (docs/raystep.pt_BR.1):
# groff formats it without a warning; it has every option and every section
# of the English page (so an option added to raystep.1 alone fails here);
# and its prose has no English left: every word of its running text (the
# examples, and the bold and italic words \(em commands, options, the scene
# format's words, the lecture's names \(em set aside) that the English page
# also has is one of the words both languages share. TAP output. Needs groff.
EN=docs/raystep.1
PT=docs/raystep.pt_BR.1
OUT=${BUILD:-build}/test-logs/man
mkdir -p "$OUT"
# Words spelt alike in both languages, and names that stay as they are.
SHARED="RAYSTEP raystep valgrind as no decimal incremental vertical virtual slide slides pixel pixels PNG SVG PDF GIF giflib JSON Ctrl Shift PgDn PgUp Backspace I NaN
  Po Pa UP VV DXTV DYTV DXTF DYTF VV0 VV1 RX RY Tx Ty alpha tan png svg pdf zoom null
  float double long quad
  x y z s V P H W CPU CSV interface stderr terminal
  cm mm pt dpi linear sRGB"
n=0
ok() { n=$((n + 1)); echo "ok $n - $1"; }
no() { n=$((n + 1)); echo "not ok $n - $1"; }
if ! command -v groff >/dev/null 2>&1; then echo "ok 1 - # SKIP groff is not installed"; exit 0; fi

for page in $EN $PT; do
  warnings=$(groff -k -man -Tutf8 -ww -z "$page" 2>&1)
  if [ -z "$warnings" ]; then ok "$page: groff formats it without a warning"
  else no "$page: groff warns: $(echo "$warnings" | head -n 3)"; fi
done

options() { grep -oE '\\-\\-[a-z][a-z\\-]*' "$1" | sed 's/\\//g' | sort -u; }
missing=$(options $EN | grep -Fxv -f "$(options $PT >"$OUT/pt.options"; echo "$OUT/pt.options")")
if [ -z "$missing" ]; then ok "$PT has every option of $EN ($(options $EN | wc -l))"
else no "$PT lacks options of $EN: $(echo $missing)"; fi
if [ "$(grep -c '^\.SH' $PT)" -ge "$(grep -c '^\.SH' $EN)" ]; then ok "$PT has every section of $EN"
else no "$PT has $(grep -c '^\.SH' $PT) sections, $EN $(grep -c '^\.SH' $EN)"; fi

# Running text: the page formatted without hyphenation on long lines, the
# examples (.EX ... .EE) left out, bold and italic (overstruck) letters
# removed, and so the words of paths, options and lists of values
# (docs/effects.md, --stats, sub|pixel|row).
prose() { sed '/^\.EX/,/^\.EE/d' "$1" | groff -k -man -Tutf8 -rHY=0 -rLL=300n -P-c 2>/dev/null |
  perl -CSD -pe 's/.\x08.//g; s{\S*[/|\-=.]\S*[[:alpha:]]\S*}{ }g'; }
words() { grep -oE '[[:alpha:]]{2,}' | sort -u; }
prose $EN | words >"$OUT/en.words"
prose $PT >"$OUT/pt.txt"
english=$(words <"$OUT/pt.txt" | grep -Fx -f "$OUT/en.words" | grep -Fxv "$(echo $SHARED | tr ' ' '\n')")
total=$(words <"$OUT/pt.txt" | wc -l)
if [ -z "$english" ] && [ "$total" -gt 300 ]; then ok "$PT: $total words of running text, none English"
else no "$PT: English in the Portuguese man page: $(echo $english) ($total words)"; fi
