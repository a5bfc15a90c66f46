#!/bin/sh
# tests/check/test_debug.sh — `raystep check --debug` (docs/students.md):
# the window opens at the first divergence, the student's value beside the
# lecture's in the equations panel, and D (next-divergence) goes to the next
# pixel that differs. The window runs through SDL's dummy driver with
# --screenshot; its frames are exported as PDF (--actions export-frame) and
# read back as text with pdftotext. Expected pixels and numbers come from
# tests/check/lecture.py, which computes the lecture's numbers without
# raystep; they are printed as the panel prints them (%.6g). Prints TAP lines.
R=${RAYSTEP:-build/raystep}
D=tests/check
T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
export LANG=C.UTF-8 LC_ALL= LANGUAGE= TMPDIR="$T" SDL_VIDEODRIVER=dummy
n=0
ok() { n=$((n + 1)); if [ -z "$2" ]; then echo "ok $n - $1"; else echo "not ok $n - $1: $2"; fi; }
if ! command -v pdftotext >/dev/null 2>&1; then echo "ok 1 - # SKIP pdftotext is not installed"; exit 0; fi

# window WANT ACTIONS ARGS...: raystep $PRE check ARGS --debug, ACTIONS then the
# frame exported; its text in $T/frame.txt (the last frame written); sets why
window() {
  want=$1; acts=$2; shift 2
  rm -rf "$T/x"; mkdir -p "$T/x"
  "$R" $PRE check "$@" --debug --size 1280x720 --export-dir "$T/x" --export-format pdf \
    --actions "$acts${acts:+,}export-frame" --screenshot "$T/shot.png" >"$T/out" 2>"$T/err"
  got=$?
  why=""
  [ "$got" -eq "$want" ] || why="exit $got, expected $want: $(head -c 600 "$T/err")"
  pdf=$(ls "$T"/x/*.pdf 2>/dev/null | head -n 1)
  if [ -n "$pdf" ] && pdftotext "$pdf" "$T/frame.txt"; then :; else why="$why; no frame exported"; : >"$T/frame.txt"; fi
}
# as_shown NUMBERS: printf's digits as the panel writes them, with the real minus (U+2212)
as_shown() { echo "$1" | sed 's/-/−/g'; }
# shows TEXT: a line of the frame holds this text
shows() { grep -qF -- "$1" "$T/frame.txt" || why="$why; no '$1' in: $(tr '\n' '|' <"$T/frame.txt" | head -c 1500)"; }

# ---- the larger root: wrong only where a sphere is met at two roots --------
set -- $(python3 "$D/lecture.py" first-hit 2)
x1=$1 y1=$2 k1=$3 got1=$4 exp1=$5 x2=$6 y2=$7 k2=$8 got2=$9 exp2=${10}
total=$(python3 "$D/lecture.py" first-hit all | wc -l)
window 1 "" "$D/mistake-larger-root.c"
shows "pixel ($x1, $y1) of 320×240"
shows "your value: s [$k1] = $(as_shown "$got1")"
shows "(expected $(as_shown "$exp1"))"
shows "$total pixels differ (D: the next)"
shows "your X"
grep -qF "your V" "$T/frame.txt" && why="$why; the student's V drawn where it agrees"
ok "the larger root: the window opens at pixel ($x1, $y1), the student's s beside the lecture's" "$why"
[ -s "$T/shot.png" ] || why="$why; no screenshot"
ok "the larger root: the screenshot is written" "$why"

# the window steps in the precision the check ran in
window 1 "" "$D/mistake-larger-root.c" --precision float
shows "stable · float"
ok "check --precision float --debug: the window's core is float's too" "$why"

window 1 "next-divergence" "$D/mistake-larger-root.c"
shows "pixel ($x2, $y2) of 320×240"
shows "your value: s [$k2] = $(as_shown "$got2")"
shows "(expected $(as_shown "$exp2"))"
ok "next-divergence goes on to the next pixel that differs, ($x2, $y2)" "$why"

window 1 "back-pixel" "$D/mistake-larger-root.c"
x0=$((x1 - 1))
shows "pixel ($x0, $y1) of 320×240"
grep -qF "your value:" "$T/frame.txt" && why="$why; a value shown at a pixel that agrees"
ok "a pixel back, where the numbers agree, no value is shown" "$why"

# the same in Portuguese: the numbers with a decimal comma, as the panel's others
PRE="--lang pt" window 1 "" "$D/mistake-larger-root.c"
shows "seu valor: s [$k1] = $(as_shown "$got1" | tr . ,)"
shows "(esperado $(as_shown "$exp1" | tr . ,))"
shows "$total pixels diferem (D: o próximo)"
ok "in Portuguese: the student's value with a decimal comma" "$why"

# ---- the lecture as printed: the window opens on that reading ---------------
window 1 "" "$D/as-printed-discriminant.c"
shows "as written (row-reset, upside-down, square-screen, corner-rays) · incremental · stable"
shows "pixel (0, 0) of 320×240"
shows "your value: Δ [1] = "
ok "a mistake under the lecture as printed: the window is on that reading, at Δ" "$why"

# ---- the camera: DXTV's sign holds at every pixel ---------------------------
set -- $(python3 -c '
import runpy, sys
sys.argv = ["lecture.py", "none"]
m = runpy.run_path("tests/check/lecture.py")
print("(%s)" % ",_".join("%.6g" % (-v + 0.0) for v in m["DXTV"]), "(%s)" % ",_".join("%.6g" % v for v in m["DXTV"]))')
window 1 "" "$D/mistake-cross.c"
shows "pixel (0, 0) of 320×240"
shows "your value: DXTV = $(as_shown "$1" | tr '_' ' ')"
shows "(expected $(as_shown "$2" | tr '_' ' '))"
shows "76800 pixels differ"
shows "your V"
ok "a camera quantity: the window opens at the first pixel with DXTV beside the lecture's" "$why"

# ---- a values file: b without its factor 2 at pixel (160, 120) --------------
python3 "$D/lecture.py" values >"$T/values.txt"
awk 'NR == 14 { $7 = $7 / 2 } { print }' "$T/values.txt" >"$T/planted.txt"
b=$(awk 'NR == 14 { print $7 }' "$T/values.txt")
half=$(python3 -c "print('%.6g' % ($b / 2))") full=$(python3 -c "print('%.6g' % $b)")
window 1 "" --values "$T/planted.txt" scenes/lecture.scene
shows "pixel (160, 120) of 320×240"
shows "your value: b [1] = $(as_shown "$half")"
shows "(expected $(as_shown "$full"))"
shows "1 pixel differs (D: the next)"
ok "a values file: the window opens at its pixel with the student's b" "$why"

# ---- a submission that agrees: the report, no window ------------------------
"$R" check "$D/solution.c" --debug --screenshot "$T/none.png" >"$T/out" 2>"$T/err"
got=$? why=""
[ "$got" -eq 0 ] || why="exit $got: $(cat "$T/err")"
grep -qF "every quantity agrees" "$T/out" || why="$why; report: $(cat "$T/out")"
[ -e "$T/none.png" ] && why="$why; a window opened"
ok "a submission that agrees: exit 0 and no window" "$why"

# ---- the window's options need --debug ---------------------------------------
"$R" check "$D/mistake-cross.c" --screenshot "$T/no.png" >"$T/out" 2>"$T/err"
got=$? why=""
[ "$got" -eq 2 ] || why="exit $got"
grep -qF "check: --screenshot is the window's: it needs --debug" "$T/err" || why="$why; message: $(cat "$T/err")"
[ -e "$T/no.png" ] && why="$why; a screenshot written"
ok "--screenshot without --debug: refused, exit 2" "$why"
echo "1..$n"
