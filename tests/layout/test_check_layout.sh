#!/bin/sh
# tests/layout/test_check_layout.sh — the layout checker (check_layout.py)
# on hand-written reports: one that keeps every rule, one that breaks each
# rule once, one without the report's keys; and on a report the program
# writes, which it reads (the figure's violations are asserted over every
# scene by test_layout_matrix.sh). Prints TAP lines.
BIN=${RAYSTEP:-build/raystep}
FIX=tests/layout/fixtures
TAP_NAME=check-layout . tests/tap.sh
chk() { python3 tests/layout/check_layout.py "$@"; }
# breaks RULE FIXTURE: exit 1, one line of that rule, and the summary counts it alone
breaks() {
  chk "$FIX/$2" >"$T/out"; st=$?
  cat "$T/out"
  [ "$st" -eq 1 ] && [ "$(grep -c "^$1: " "$T/out")" -eq 1 ] && [ "$(wc -l <"$T/out")" -eq 2 ] &&
    tail -n 1 "$T/out" | grep -q "^1 violations: .*$1 1"
}
passes() {
  chk "$FIX/pass.json" >"$T/out"; st=$?
  cat "$T/out"
  [ "$st" -eq 0 ] && [ "$(cat "$T/out")" = "0 violations: labels-intersect 0, label-covers-mark 0, text-outside-panel 0, text-too-small 0" ]
}
# the body size given: the same 12 px texts are now all too small
body_given() {
  chk --body-px 13 "$FIX/pass.json" >"$T/out"; st=$?
  cat "$T/out"
  [ "$st" -eq 1 ] && tail -n 1 "$T/out" | grep -q "text-too-small 4$"
}
malformed() {
  chk "$FIX/no_marks_key.json" 2>"$T/err"; st=$?
  cat "$T/err"
  [ "$st" -eq 2 ] && grep -q "keys are not size, panels, texts, marks" "$T/err" &&
    chk "$T/none.json" 2>/dev/null; [ $? -eq 2 ]
}
program_report() {
  "$BIN" export scenes/lecture-16x12.scene --pixel 8,6 --size 1024x768 -o "$T/p.png" --layout-json "$T/p.json" &&
    { chk "$T/p.json" >"$T/out"; st=$?; [ "$st" -le 1 ]; } && tail -n 1 "$T/out" | grep -q " violations: labels-intersect "
}
check "a report that keeps every rule passes" passes
check "two labels that intersect" breaks labels-intersect labels_intersect.json
check "a label over a mark it does not name" breaks label-covers-mark label_covers_mark.json
check "a text outside its panel" breaks text-outside-panel text_outside_panel.json
check "a text smaller than the body" breaks text-too-small text_too_small.json
check "--body-px sets the body size" body_given
check "a report without the report's keys, or no report, is exit 2" malformed
# a mark's parts: the label inside the disc's box but off its two parts
# (70..74 × 20..24 and 86..90 × 36..40 against the label's 72..88 × 25..35)
# covers nothing; a part at 80..84 × 28..32 lies under it
parts_clear() {
  chk "$FIX/parts_clear.json" >"$T/out"; st=$?
  cat "$T/out"
  [ "$st" -eq 0 ]
}
check "a label off a mark's parts, inside its box, covers nothing" parts_clear
check "a label over one of a mark's parts" breaks label-covers-mark parts_covered.json
# --rules: the text too small is not asked about
rules_only() {
  chk --rules labels-intersect,label-covers-mark "$FIX/text_too_small.json" >"$T/out"; st=$?
  cat "$T/out"
  [ "$st" -eq 0 ] && chk --rules text-too-small "$FIX/text_too_small.json" >/dev/null; [ $? -eq 1 ] &&
    { chk --rules nonsense "$FIX/pass.json" 2>/dev/null; [ $? -eq 2 ]; }
}
check "--rules checks only the rules named" rules_only
check "reads the report the program writes" program_report
