#!/bin/sh
# tests/draw/test_extreme.sh — scenes of extreme sizes are drawn, not hung:
# every kind of object huge, tiny, far away, and past the points the
# schematic's view is fitted to (after 40 other objects), exported as PNG,
# SVG and PDF and shown in the window (--screenshot, SDL's dummy driver),
# each within a bound (`timeout`, not a speed measurement: drawing one takes
# well under a second; cairo never returned from a radius of 1e30) with exit
# status 0 and a file written. The values are ones the parser accepts: in
# double, numbers up to 1.8e75 (docs/robustness.md); larger ones are
# refused at once. Prints TAP lines.
R=${RAYSTEP:-build/raystep}
case ${BUILD:-build} in *san*) bound=60 ;; *) bound=20 ;; esac
T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
n=0
head='observer 0 0 10
target 0 0 0
angle 60
screen 8 6'
pad=$(i=0; while [ $i -lt 40 ]; do echo "sphere center $i 0 -5 radius 0.1"; i=$((i + 1)); done)

object() { # object KIND SIZE CENTRE: one object of that kind, SIZE across, at CENTRE
  e=$(awk "BEGIN { printf \"%.17g\", $3 + $2 }")
  case $1 in
    sphere) echo "sphere center $3 0 0 radius $2" ;;
    plane) echo "plane point $3 0 0 normal 0 1 $2" ;;
    box) echo "box min $3 $3 $3 max $e $e $e" ;;
    cylinder) echo "cylinder base $3 0 0 axis 0 1 0 radius $2 height $2" ;;
    cone) echo "cone apex $3 0 0 axis 0 -1 0 radius $2 height $2" ;;
    disk) echo "disk center $3 0 0 normal 0 0 1 radius $2" ;;
    torus) echo "torus center $3 0 0 axis 0 1 0 major $2 minor $2" ;;
    triangle) echo "triangle a $3 0 0 b $e 0 0 c $3 $2 0" ;;
  esac
}

drawn() { # drawn NAME OUT COMMAND...: exit 0 within the bound, OUT written
  n=$((n + 1))
  name=$1 out=$2; shift 2
  rm -f "$out"
  timeout -k 5 "$bound" "$@" >"$T/log" 2>&1 # -k: a hung window ignores SIGTERM
  rc=$?
  if [ "$rc" -eq 0 ] && [ -s "$out" ]; then
    echo "ok $n - $name"
  else
    echo "not ok $n - $name: exit $rc (124: not done in ${bound} s); $(head -c 300 "$T/log")"
  fi
}

# The first report: a sphere of radius 1e308 hung export and the window.
# Double refuses it at once (exit 2, the limit named); long holds it and
# draws it.
printf '%s\nsphere center 0 0 0 radius 1e308\n' "$head" >"$T/huge.scene"
n=$((n + 1))
timeout -k 5 "$bound" "$R" export "$T/huge.scene" -o "$T/o.png" >"$T/log" 2>&1
rc=$?
if [ "$rc" -eq 2 ] && [ ! -e "$T/o.png" ] && grep -q "huge.scene:5:28: .*1e308.*--precision long can hold it" "$T/log"; then
  echo "ok $n - sphere of radius 1e308 in double: refused at once, at its place, nothing written"
else
  echo "not ok $n - sphere of radius 1e308 in double: exit $rc; $(head -c 300 "$T/log")"
fi
for f in png svg pdf; do
  drawn "sphere of radius 1e308 in long: export .$f" "$T/o.$f" "$R" export "$T/huge.scene" -o "$T/o.$f" --precision long
done
drawn "sphere of radius 1e308 in long: the window's --screenshot" "$T/shot.png" \
  env SDL_VIDEODRIVER=dummy "$R" "$T/huge.scene" --size 640x480 --screenshot "$T/shot.png" --precision long

# Beyond double: long and quad hold 1e400 and 1e1200 (their limit is
# 1.6e1231), which the schematic (drawn in double) sees as infinite.
printf '%s\nsphere center 0 0 0 radius 1e400\nplane point 0 0 -1e400 normal 0 1 1\n' "$head" >"$T/long.scene"
printf 'torus center 1e300 0 0 axis 0 1 0 major 1e1200 minor 1\n' >>"$T/long.scene"
for p in long quad; do
  drawn "radius 1e400 and major 1e1200 in $p: export .png" "$T/o.png" \
    "$R" export "$T/long.scene" -o "$T/o.png" --precision $p
done

# Every kind, huge, tiny and far, alone and past the fit.
for k in sphere plane box cylinder cone disk torus triangle; do
  # a triangle's test of its area squares size² (parse_object.c): its
  # sizes stay within 1e±75, where that does not overflow or underflow
  if [ $k = triangle ]; then sizes="1e70 0:1e-70 0:1e60 1e70:1e60 -1e70"
  else sizes="1e70 0:1e75 0:1e-300 0:1e65 1e70:1e65 -1e70"; fi
  echo "$sizes" | tr ':' '\n' >"$T/sizes"
  while read -r size centre; do
    object $k "$size" "$centre" >"$T/o1"
    { echo "$head"; cat "$T/o1"; } >"$T/$k.scene"
    { echo "$head"; echo "$pad"; cat "$T/o1"; } >"$T/$k-past.scene"
    drawn "$k of size $size at $centre: export .png" "$T/o.png" "$R" export "$T/$k.scene" -o "$T/o.png"
    drawn "$k of size $size at $centre past the fit: export .png" "$T/o.png" \
      "$R" export "$T/$k-past.scene" -o "$T/o.png"
  done <"$T/sizes"
  object $k "${sizes%% *}" 0 >"$T/o1"
  { echo "$head"; echo "$pad"; cat "$T/o1"; } >"$T/$k-past.scene"
  for f in svg pdf; do
    drawn "$k of size ${sizes%% *} past the fit: export .$f" "$T/o.$f" "$R" export "$T/$k-past.scene" -o "$T/o.$f"
  done
  drawn "$k of size ${sizes%% *} past the fit: the window's --screenshot" "$T/shot.png" \
    env SDL_VIDEODRIVER=dummy "$R" "$T/$k-past.scene" --size 640x480 --screenshot "$T/shot.png"
done
