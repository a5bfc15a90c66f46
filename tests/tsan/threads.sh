#!/bin/sh
# tests/tsan/threads.sh — `make test TSAN=1`: every threaded path of raystep
# run by the ThreadSanitizer build, which must report nothing, and give the
# very pictures one thread gives. Criterion cannot start under
# ThreadSanitizer (its shared arena collides with the sanitizer's memory
# map), so the threaded code is driven through the program itself:
#   - a race on purpose (race.c) must be reported, or a clean run proves nothing;
#   - render --threads 4 of flat, effects, antialiased and many-sphere (BVH)
#     scenes, in the direct, the printed (incremental) and the compensated
#     steppings and in every precision, equals --threads 1 byte for byte;
#   - bench with two threads and with every core;
#   - the window's render worker (window.c), through SDL's dummy driver;
#   - the debugger window, under Xvfb, running a scan and writing a screenshot.
# Prints TAP lines and a closing "N passed, N failed".
BIN=${RAYSTEP:-build-tsan/raystep}
B=${BUILD:-build-tsan}
T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
# Stop at the first report, with an exit status of its own.
export TSAN_OPTIONS="halt_on_error=1:exitcode=66:suppressions=$(pwd)/tests/tsan/tsan.supp${TSAN_OPTIONS:+:$TSAN_OPTIONS}"
passed=0; failed=0; n=0
check() { # check DESCRIPTION COMMAND...: one TAP line for the command's status
  d=$1; shift
  n=$((n + 1))
  if "$@" >"$T/$n.log" 2>&1; then passed=$((passed + 1)); echo "ok $n - $d"
  else failed=$((failed + 1)); echo "not ok $n - $d"; head -n 60 "$T/$n.log" | sed 's/^/# /'; fi
}
# clean COMMAND...: COMMAND exits 0 and ThreadSanitizer said nothing.
clean() {
  "$@" 2>"$T/err"; st=$?
  cat "$T/err"
  [ "$st" -eq 0 ] && ! grep -q 'ThreadSanitizer' "$T/err"
}
race_seen() {
  "$B/tests/tsan/race" 2>"$T/err"; st=$?
  cat "$T/err"
  [ "$st" -eq 66 ] && grep -q 'WARNING: ThreadSanitizer: data race' "$T/err"
}
same_picture() { # same_picture SCENE [OPTIONS]: 4 threads draw what 1 draws
  s=$1; shift
  clean "$BIN" render "$s" -o "$T/one.png" --threads 1 "$@" &&
    clean "$BIN" render "$s" -o "$T/four.png" --threads 4 "$@" && cmp "$T/one.png" "$T/four.png"
}
check "a data race between C11 threads is reported" race_seen
for s in lecture shadows reflection refraction antialias effects; do
  check "render --threads 4 of $s.scene: no race, the one-thread picture" same_picture scenes/$s.scene
done
check "render --threads 4 --as-written (rows started by the printed additions)" \
  same_picture scenes/lecture.scene --as-written
check "render --threads 4 with Kahan-compensated stepping" same_picture scenes/lecture.scene --stepping kahan
for p in float long quad; do
  check "render --threads 4 in --precision $p" same_picture scenes/shadows.scene --precision $p
done
# 576 spheres in a 24 × 24 grid, lit and shadowed: the scene is searched
# through its bounding volume hierarchy (accel.c builds one from RS_BVH_MIN).
{ echo "observer 0 0 30"; echo "target 0 0 0"; echo "angle 60"; echo "screen 160 120"; echo "up 0 1 0"
  echo "effects lambert shadows"; echo "light position 10 20 40 color 1 1 1"
  awk 'BEGIN { for (i = 0; i < 24; i++) for (j = 0; j < 24; j++)
    printf "sphere center %d %d 0 radius 0.4 color %.2f 0.5 %.2f\n", i - 12, j - 12, i / 24, j / 24 }'
} >"$T/grid.scene"
check "render --threads 4 of 576 spheres through the hierarchy" same_picture "$T/grid.scene"
check "bench --threads 2: no race" clean "$BIN" bench scenes/shadows.scene --frames 2 --threads 2 --screen 80x60
check "bench on every core and on one: no race" clean "$BIN" bench scenes/lecture.scene --frames 2 --screen 80x60
check "the window's render worker (SDL's dummy driver): started, stopped, installed, adopted; no race" \
  clean "$B/tests/tsan/window"
if command -v xvfb-run >/dev/null 2>&1; then
  window() {
    clean xvfb-run -a -s "-screen 0 1280x720x24" env SDL_VIDEODRIVER=x11 "$BIN" scenes/effects.scene \
      --size 1280x720 --actions "run-to-pixel:80:60" --screenshot "$T/w.png" && [ -s "$T/w.png" ]
  }
  check "the window runs a scan and writes its screenshot: no race" window
else
  n=$((n + 1)); passed=$((passed + 1)); echo "ok $n - # SKIP xvfb-run is not installed"
fi
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
