#!/bin/sh
# tests/layout/test_panels_reflow.sh — the text panels (code, equations,
# status, picture) reflow at every window size, language and font scale: in
# the layout report (docs/layout-report.md) of each, no text leaves its panel
# and none is smaller than the body text (panel_rules.py). The matrix: four
# scenes at a pixel, the four window sizes a class meets, font scales 1, 1.5
# and 2, English and Portuguese, as `export` draws the window; the window
# itself after Ctrl+= four and eight times, with the key help, and with the
# heat map and the side-by-side table of far.scene. Then the numbers those
# panels show: far.scene's points with the digits that tell them apart, the
# Portuguese decimal comma and minus in the legend and the table, powers of
# ten as ×10⁻ⁿ. Prints TAP lines.
BIN=${RAYSTEP:-build/raystep}
TAP_NAME=panels-reflow . tests/tap.sh
PANELS=code,equations,status,image
# A sanitizer's build draws several times slower and checks memory rather
# than the layout: it takes two sizes and two font scales of the matrix.
SIZES="1024x768 1280x720 1366x768 1920x1080" SCALES="1 1.5 2"
case ${BUILD:-build} in *san*) SIZES="1024x768 1280x720" SCALES="1 2" ;; esac
rules() { python3 tests/layout/panel_rules.py "$@"; }

# page NAME ARGS...: an export of the whole window and its report
page() { name=$1; shift; "$BIN" export "$@" -o "$T/$name.png" --layout-json "$T/$name.json" --force; }
# shot NAME SCENE ARGS...: the window (dummy video driver) and its report
shot() {
  name=$1; scene=$2; shift 2
  SDL_VIDEODRIVER=dummy "$BIN" "$scene" "$@" --screenshot "$T/$name.png" --layout-json "$T/$name.json"
}
matrix() { # matrix SCENE PIXEL: every size, scale and language
  scene=$1; px=$2; stem=$(basename "$scene" .scene); set --
  for size in $SIZES; do
    for fs in $SCALES; do
      for lang in en pt; do
        page "$stem-$size-$fs-$lang" "$scene" --pixel "$px" --size "$size" --font-scale "$fs" --lang "$lang" || return 1
        set -- "$@" "$T/$stem-$size-$fs-$lang.json"
      done
    done
  done
  rules $PANELS "$@"
}
check "lecture-16x12.scene at (8, 6): 4 sizes × 3 font scales × 2 languages" matrix scenes/lecture-16x12.scene 8,6
check "far.scene at (80, 60): the same matrix" matrix scenes/far.scene 80,60
check "shapes.scene at (130, 130): the same matrix" matrix scenes/shapes.scene 130,130
check "effects.scene at (60, 40): the same matrix" matrix scenes/effects.scene 60,40

# every panel's title on one line in all the matrix's reports: a title that
# does not fit is set smaller, then ends in an ellipsis, never wrapped (its
# box no taller than 1.6 times its glyph height, one line's)
one_line_titles() {
  python3 - "$T"/*-*-*-*.json <<'PY'
import json, sys
bad = []
for path in sys.argv[1:]:
    for t in json.load(open(path, encoding="utf-8"))["texts"]:
        if t["role"] == "title" and t["box"][3] > 1.6 * t["px"]:
            bad.append("%s: %r in %s is %.1f px tall at %.2f px" % (path, t["text"], t["panel"], t["box"][3], t["px"]))
print("\n".join(bad) if bad else "%d reports, every title on one line" % (len(sys.argv) - 1))
sys.exit(1 if bad or len(sys.argv) < 2 else 0)
PY
}
check "the panels' titles never wrap, at every size, font scale and language" one_line_titles

K4="Ctrl+=,Ctrl+=,Ctrl+=,Ctrl+="
window() { # window NAME SIZE LANG ACTIONS
  shot "$1" scenes/lecture-16x12.scene --size "$2" --lang "$3" --actions "$4" && rules $PANELS "$T/$1.json"
}
check "the window at 1024×768 after Ctrl+= four times" window w4 1024x768 en "run-to-pixel:8:6,$K4"
check "the window at 1024×768 after Ctrl+= eight times, in Portuguese" window w8 1024x768 pt "run-to-pixel:8:6,$K4,$K4"
check "the key help at 1280×720 no smaller than the body" \
  sh -c "SDL_VIDEODRIVER=dummy '$BIN' scenes/lecture-16x12.scene --size 1280x720 --actions '?' \
    --screenshot '$T/help.png' --layout-json '$T/help.json' && python3 tests/layout/panel_rules.py help,$PANELS '$T/help.json'"
# help SIZE LANG: the key help after Ctrl+= eight times (font scale 2.1) fits
# the window, its lines apart, none smaller than the body text at the
# default font (the window's report at font scale 1)
help() {
  shot "help-$1-$2-1" scenes/lecture-16x12.scene --size "$1" --lang "$2" &&
    shot "help-$1-$2" scenes/lecture-16x12.scene --size "$1" --lang "$2" --actions "$K4,$K4,?" &&
    python3 - "$T/help-$1-$2-1.json" "$T/help-$1-$2.json" <<'PY'
import json, statistics, sys
plain, helped = (json.load(open(p, encoding="utf-8")) for p in sys.argv[1:3])
body = statistics.median(t["px"] for t in plain["texts"] if t["role"] == "body")
W, H = helped["size"]
lines = [t for t in helped["texts"] if t["panel"] == "help"]
bad = ["%r at %s leaves the %gx%g window" % (t["text"], t["box"], W, H) for t in lines
       if t["box"][0] < -0.5 or t["box"][1] < -0.5 or t["box"][0] + t["box"][2] > W + 0.5
       or t["box"][1] + t["box"][3] > H + 0.5]
bad += ["%r is %.2f px, under the default body's %.2f" % (t["text"], t["px"], body) for t in lines
        if t["px"] < body - 0.01]
def meet(a, b):
    return (min(a[0] + a[2], b[0] + b[2]) - max(a[0], b[0]) > 0.5 and
            min(a[1] + a[3], b[1] + b[3]) - max(a[1], b[1]) > 0.5)
bad += ["%r and %r overlap" % (a["text"], b["text"]) for i, a in enumerate(lines) for b in lines[i + 1:]
        if meet(a["box"], b["box"])]
print("\n".join(bad) if bad else "%d lines, the smallest %.2f px (body %.2f)" % (
    len(lines), min(t["px"] for t in lines), body))
sys.exit(1 if bad or not lines else 0)
PY
}
for size in 1024x768 1280x720 1366x768 1920x1080; do
  for lang in en pt; do
    check "the key help after Ctrl+= eight times at $size ($lang) fits the window, no smaller than the default body" \
      help "$size" "$lang"
  done
done
heat() { # heat SIZE: far.scene's heat map and table in Portuguese, font scale 1 and after Ctrl+= four times
  for k in "" ",$K4"; do
    shot "far-$1$k" scenes/far.scene --size "$1" --lang pt \
      --actions "run-to-pixel:80:60,error-view,equations-compare$k" && rules $PANELS "$T/far-$1$k.json" || return 1
  done
}
for size in 1024x768 1280x720 1366x768 1920x1080; do
  check "far.scene's heat map and side-by-side table at $size, Portuguese" heat "$size"
done

# text PATTERN REPORT PANEL: a text of the panel matches the (Python) pattern
text() {
  python3 - "$@" <<'PY'
import json, re, sys
pattern, path, panel = sys.argv[1:4]
texts = [t["text"] for t in json.load(open(path, encoding="utf-8"))["texts"] if t["panel"] == panel]
hits = [t for t in texts if re.search(pattern, t)]
print("\n".join(hits) if hits else "no %s text matches %r among:\n%s" % (panel, pattern, "\n".join(texts)))
sys.exit(0 if hits else 1)
PY
}
# none PATTERN REPORT PANELS: no text of the panels matches
none() {
  python3 - "$@" <<'PY'
import json, re, sys
pattern, path, panels = sys.argv[1], sys.argv[2], sys.argv[3].split(",")
hits = [t["text"] for t in json.load(open(path, encoding="utf-8"))["texts"]
        if t["panel"] in panels and re.search(pattern, t["text"])]
print("\n".join(hits))
sys.exit(1 if hits else 0)
PY
}
F=$T/far-1280x720-1-en.json
# scenes/far.scene: observer 1000020 1000015 1000040, sphere 1's centre 1000000 1000001 1000000
# The nearest sphere's derivation fills the panel, which follows it: the
# pixel's own lines (Po, X = Xp + s·Xv) are read scrolled back to the top.
shot far-top scenes/far.scene --size 1280x720 --actions "run-to-pixel:80:60,equations-scroll:-20"
FT=$T/far-top.json
check "far.scene: Po shows 1000020, 1000015, 1000040" text '^Po =.*1000020.*1000015.*1000040' "$FT" equations
check "far.scene: the nearest sphere's C shows 1000000, 1000001, 1000000, not 1×10⁶" \
  text '(^|,\s+)C\S* = \(?\s*1000000\D+1000001\D+1000000\)' "$F" equations # after the equation, on its line
check "far.scene: X = Xp + s·Xv starts from Po's 1000020" text '^X = .*1000020' "$FT" equations
check "no number in the text panels reads 1×10⁶ or 1e+06" none '×10⁶|\de[-+]?\d' "$F" "$PANELS"
H=$T/far-1280x720.json
check "the heat map's legend in Portuguese: máx. with a decimal comma and ×10⁻ⁿ" \
  text '^\|X − X_quad\| / \|VV\|: máx\. \d,\d+×10⁻[⁰¹²³⁴⁵⁶⁷⁸⁹]+$' "$H" image
check "the legend's decades as powers of ten (10⁻ⁿ), not 1e-n" text '^10⁻[⁰¹²³⁴⁵⁶⁷⁸⁹]+$' "$H" image
# V.x at (80, 60) is −19.97 (trace scenes/far.scene --pixel 80,60)
check "the side-by-side table in Portuguese: −19,97… with the real minus and comma" text '^−19,97\d+' "$H" equations
check "no ASCII minus, decimal point or e-notation in the Portuguese table and legend" \
  none '(^|[^A-Za-z])-\d|\d\.\d|\de[-+]?\d' "$H" equations,image
