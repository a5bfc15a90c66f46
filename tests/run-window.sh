#!/bin/sh
# tests/run-window.sh — what `make run` calls: opens the debugger window on
# SCENE when there is a display; without one, says how to run it and, as a
# courtesy, renders SCENE to a PNG beside the binary instead.
#
# Usage: sh tests/run-window.sh BIN [SCENE]    (SCENE: scenes/lecture.scene)
BIN=${1:?usage: run-window.sh BIN [SCENE]}
SCENE=${2:-scenes/lecture.scene}
if [ -n "$DISPLAY" ] || [ -n "$WAYLAND_DISPLAY" ]; then
  exec "$BIN" "$SCENE"
fi
echo "raystep: no display; try: xvfb-run -a $BIN $SCENE, or the CLI:" \
     "raystep render SCENE -o out.png / raystep trace SCENE --pixel X,Y"
out="$(dirname "$BIN")/$(basename "$SCENE" .scene).png"
if "$BIN" render "$SCENE" -o "$out"; then
  echo "raystep: rendered $SCENE to $out instead"
fi
exit 0
