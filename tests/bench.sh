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
# tests/ref/pov/bench-spheres.pov, the effects scene of
# tests/ref/pov/effects.pov and 10 000 spheres; small frames (64×48,
# 160×120) on every core and on one; POV-Ray 3.7 on the two
# benchmark scenes in the same run with the ratio of each pair, and the
# effects' rays a second against the Lambert packets'; the peak memory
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
for s in scenes/lecture.scene scenes/bench-1080.scene scenes/bench-256.scene scenes/bench-spheres.scene scenes/effects.scene "$T/bench-10k.scene"; do
  "$BIN" bench "$s" --frames "$FRAMES" || exit 1
done

# Small frames, on every core and on one in the same run: a frame with too
# few pixels to share runs on fewer threads (render.c, RS_SAMPLES_PER_THREAD),
# so that more threads are never slower than one.
for size in 64x48 160x120; do
  for s in scenes/lecture.scene scenes/bench-spheres.scene; do
    "$BIN" bench "$s" --screen "$size" --frames "$FRAMES" || exit 1
  done
done

# POV-Ray 3.7 on the two benchmark scenes in the same run: its own "Trace
# Time" (parsing excluded) against raystep's median on every core. The
# effects scene is 160×120 with 2×2 antialiasing in raystep, so POV-Ray
# draws its twin at 320×240 without: the same primary rays.
# POV-Ray runs POVRUNS (5) times, raystep FRAMES frames; least and median
# of each, and the ratios of the medians and of the least.
# pov_pair NAME POV-FILE SCENE WxH TARGET
POVRUNS=${POVRUNS:-5}
pov_pair() {
  : >"$T/pov.times"
  i=0
  while [ "$i" -lt "$POVRUNS" ]; do
    povray +I"$2" +O"$T/pov.png" +W"${4%x*}" +H"${4#*x}" -A +FN8 Display=off File_Gamma=sRGB >"$T/pov.log" 2>&1
    tr '\r' '\n' <"$T/pov.log" | sed -n 's/.*Trace Time:.*(\([0-9.]*\) seconds).*/\1/p' | head -n 1 >>"$T/pov.times"
    i=$((i + 1))
  done
  "$BIN" bench "$3" --frames "$FRAMES" --json >"$T/rs.json"
  python3 - "$1" "$T/pov.times" "$T/rs.json" "$4" "$5" <<'PY'
import json, statistics, sys
name, times, path, size, target = sys.argv[1:6]
pov = sorted(float(t) * 1e3 for t in open(times).read().split())
j = json.load(open(path))
pm, pl = statistics.median(pov), pov[0]
print("POV-Ray 3.7 against raystep, %s (POV-Ray at %s), same run:" % (name, size))
print("  POV-Ray trace time median %.1f ms, least %.1f ms (%d runs); raystep median %.3f ms, least %.3f ms"
      " on %d threads (%.3f ms on 1)" % (pm, pl, len(pov), j["median_ms"], j["min_ms"], j["threads"],
                                         j["one_thread"]["median_ms"]))
print("  ratio POV-Ray / raystep: %.1f of the medians, %.1f of the least (target: %s or more)" %
      (pm / j["median_ms"], pl / j["min_ms"], target))
PY
}
if command -v povray >/dev/null 2>&1; then
  pov_pair "bench-spheres 640×480" tests/ref/pov/bench-spheres.pov scenes/bench-spheres.scene 640x480 80
  echo "  (loop target for bench-spheres: 0.8 ms on 2 threads)"
  cp "$T/rs.json" "$T/lambert.json"
  pov_pair "effects 160×120, 2×2 samples" tests/ref/pov/effects.pov scenes/effects.scene 320x240 30
  # the full-effects path's rays a second against the Lambert packets' (target: within 3×)
  python3 - "$T/lambert.json" "$T/rs.json" <<'PY'
import json, sys
l, e = (json.load(open(p)) for p in sys.argv[1:3])
print("effects against Lambert packets, Mrays/s on %d threads: %.1f against %.1f, ratio %.2f (target: 3 or less)" %
      (e["threads"], e["mrays_per_s"], l["mrays_per_s"], l["mrays_per_s"] / e["mrays_per_s"]))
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
