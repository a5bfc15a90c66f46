#!/bin/sh
# tests/bench.sh — what `make bench` calls: the cost of one debugger step and
# its redraw (step, draw with cairo and pango, upload the texture, present),
# on the lecture scene at 1024×768 and 1920×1080, twice in the same run: with
# the window drawn whole each step, and as the window draws, only what
# changed (the panels whose inputs changed, a few cells of the picture); then
# the ratio of their CPU times. Prints the mean and the largest time per
# step; the budget is one 60 Hz frame, 16 ms. Nothing is asserted. Then,
# where xvfb-run is installed, the same at 1920×1080 in a real X11 window
# (Xvfb: no GPU, as on a projector's laptop), whose upload and present go
# through the X server (the target there: 8 ms a step).
#
# Then the core's own figures (render against stepper, direct against
# incremental, stable against naive), the draw layer's per-panel times, and
# the effects: one scene's frame under each set of effects, as ratios to flat.
#
# Then the full-speed engine: `raystep bench` on the lecture scene, 1920×1080
# with shading and shadows, 256 spheres, the benchmark scene of
# tests/ref/pov/bench-spheres.pov and 10 000 spheres; POV-Ray 3.7 on the
# benchmark scene in the same run with the ratio of the two; the peak memory
# of a CLI render; time against pixel count at four sizes. FRAMES (50) frames
# each. docs/performance.md reads these figures.
#
# Usage: sh tests/bench.sh [BIN] [STEPS]   (BIN: build/raystep, STEPS: 300)
# SDL_VIDEODRIVER defaults to dummy (SDL's software renderer, no screen), so
# the numbers do not depend on a compositor or on vsync.
BIN=${1:-build/raystep}
STEPS=${2:-300}
SDL_VIDEODRIVER=${SDL_VIDEODRIVER:-dummy} "$BIN" scenes/lecture.scene --bench "$STEPS" || exit 1
echo "budget: 16 ms per step (one frame at 60 Hz)"
if command -v xvfb-run >/dev/null 2>&1; then
  xvfb-run -a -s "-screen 0 1920x1080x24" env SDL_VIDEODRIVER=x11 \
    "$BIN" scenes/lecture.scene --bench "$STEPS" --size 1920x1080 || exit 1
  echo "target under Xvfb: 8 ms per step at 1920x1080"
fi
B=${BUILD:-build}/tests
"$B/core/bench_core" scenes/lecture.scene
"$B/core/bench_core" scenes/shapes.scene
"$B/draw/bench_draw"
"$B/core/bench_effects" scenes/lecture.scene
"$B/core/bench_effects" scenes/effects.scene

# ---- the full-speed engine (docs/performance.md) -----------------------------
# Each scene's render loop: median and least of FRAMES frames, Mrays/s by ray
# kind, on every core and on one thread. The 10 000-sphere scene is written
# here (100 × 100 spheres on a plane) and goes through the hierarchy.
FRAMES=${FRAMES:-50}
T=$(mktemp -d /tmp/rs-bench-XXXXXX)
trap 'rm -rf "$T"' EXIT
awk 'BEGIN {
  print "# 10 000 spheres on a plane, lambert and shadows: the hierarchy at work"
  print "observer 0 30 60\ntarget 0 0 0\nangle 60\nscreen 640 480\nup 0 1 0"
  print "background 0.10 0.10 0.14\neffects lambert shadows\nlight position 20 60 40 color 1 1 1"
  print "plane point 0 0 0 normal 0 1 0 color 0.55 0.55 0.55"
  for (j = 0; j < 100; j++) for (i = 0; i < 100; i++)
    printf "sphere center %g %g %g radius 0.3 color %.3f %.3f %.3f\n", i - 49.5, 0.3 + (i * j % 7) * 0.1, j - 49.5, (i % 10) / 10, (j % 10) / 10, 0.5
}' >"$T/bench-10k.scene"
for s in scenes/lecture.scene scenes/bench-1080.scene scenes/bench-256.scene scenes/bench-spheres.scene "$T/bench-10k.scene"; do
  "$BIN" bench "$s" --frames "$FRAMES" || exit 1
done

# POV-Ray 3.7 on the benchmark scene in the same run: its own "Trace Time"
# (parsing excluded) against raystep's median on every core.
POV=tests/ref/pov/bench-spheres.pov
if command -v povray >/dev/null 2>&1; then
  povray +I"$POV" +O"$T/pov.png" +W640 +H480 -A +FN8 Display=off File_Gamma=sRGB >"$T/pov.log" 2>&1
  pov=$(sed -n 's/.*Trace Time:.*(\([0-9.]*\) seconds).*/\1/p' "$T/pov.log" | head -n 1)
  "$BIN" bench scenes/bench-spheres.scene --frames "$FRAMES" --json >"$T/rs.json"
  python3 - "$pov" "$T/rs.json" <<'PY'
import json, sys
pov = float(sys.argv[1]) * 1e3
j = json.load(open(sys.argv[2]))
print("POV-Ray 3.7 against raystep, bench-spheres 640×480, same run:")
print("  POV-Ray trace time %.1f ms; raystep median %.3f ms on %d threads (%.3f ms on 1)" %
      (pov, j["median_ms"], j["threads"], j["one_thread"]["median_ms"]))
print("  ratio POV-Ray / raystep: %.1f (target: 30 or more; loop target: 1.5 ms)" % (pov / j["median_ms"]))
PY
else
  echo "POV-Ray: not installed (make deps installs povray)"
fi

# Peak memory of a CLI render against the picture's own size (budget: + 32 MB).
/usr/bin/time -f %M -o "$T/rss" "$BIN" render scenes/bench-1080.scene -o "$T/x.png" || exit 1
echo "peak memory of 'raystep render scenes/bench-1080.scene': $(cat "$T/rss") KB;" \
     "the 1920×1080 picture is $((1920 * 1080 * 4 / 1024)) KB; budget $((1920 * 1080 * 4 / 1024 + 32768)) KB"

# Time against pixels: the 1080p scene at four sizes; linear growth keeps ms/Mpixel flat.
echo "time against pixel count (scenes/bench-1080.scene, every core):"
for size in 480x270 960x540 1440x810 1920x1080; do
  "$BIN" bench scenes/bench-1080.scene --screen "$size" --frames "$FRAMES" --json >"$T/s.json" || exit 1
  python3 -c "import json; j=json.load(open('$T/s.json')); p=j['Tx']*j['Ty']; print('  %9s %8d pixels  median %8.3f ms  %7.3f ms per Mpixel' % ('$size', p, j['median_ms'], j['median_ms']/p*1e6))"
done
uptime
