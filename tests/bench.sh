#!/bin/sh
# tests/bench.sh — what `make bench` calls: the cost of one debugger step with
# a full redraw of the window (step, draw every panel with cairo and pango,
# upload the texture, present), on the lecture scene at 1024×768 and
# 1920×1080. Prints the mean and the largest time per step; the budget is one
# 60 Hz frame, 16 ms. Nothing is asserted.
#
# Then the core's own figures (render against stepper, direct against
# incremental, stable against naive), the draw layer's per-panel times, and
# the effects: one scene's frame under each set of effects, as ratios to flat.
#
# Usage: sh tests/bench.sh [BIN] [STEPS]   (BIN: build/raystep, STEPS: 300)
# SDL_VIDEODRIVER defaults to dummy (SDL's software renderer, no screen), so
# the numbers do not depend on a compositor or on vsync.
BIN=${1:-build/raystep}
STEPS=${2:-300}
SDL_VIDEODRIVER=${SDL_VIDEODRIVER:-dummy} "$BIN" scenes/lecture.scene --bench "$STEPS" || exit 1
echo "budget: 16 ms per step (one frame at 60 Hz)"
B=${BUILD:-build}/tests
"$B/core/bench_core" scenes/lecture.scene
"$B/core/bench_core" scenes/shapes.scene
"$B/draw/bench_draw"
"$B/core/bench_effects" scenes/lecture.scene
"$B/core/bench_effects" scenes/effects.scene
