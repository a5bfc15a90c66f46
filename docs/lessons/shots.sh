#!/bin/sh
# docs/lessons/shots.sh — the lessons' screenshots: each lesson in the
# presenter window at the step that shows its idea, 1280 × 720, dark theme.
# Run from the repository's root after `make`: sh docs/lessons/shots.sh
# (SDL's dummy driver: no display needed).
BIN=${RAYSTEP:-build/raystep}
shot() { # shot LESSON ACTIONS [LANG]
  SDL_VIDEODRIVER=dummy "$BIN" --lang "${3:-en}" lesson "lessons/$1.lua" --size 1280x720 \
    --actions "$2" --screenshot "docs/lessons/$1${3:+-$3}.png" || exit 1
}
shot 01-virtual-screen next
shot 02-view-vector last
shot 03-dxtv-dytv next,next
shot 04-physical-screen next
shot 05-initial-vector next,next,next
shot 06-scan-loop next,next,next
shot 07-sphere next
shot 08-planes-objects next,next
shot 09-light next,next,next,next,next
shot 10-accuracy next,next
shot 11-nearest-hit next
shot 12-behind-and-screen next,next,next,next
shot 13-loop-cost next,next,next
shot 14-why-this-colour next,next,next
shot 07-sphere next pt
