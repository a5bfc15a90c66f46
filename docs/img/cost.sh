#!/bin/sh
# Draws docs/img/cost-spheres.png and docs/img/cost-effects.png: the cost maps
# of 600 spheres on a floor under one light with shadows (the hierarchy at
# work), the picture itself beside it, and of scenes/effects.scene (every
# effect, no hierarchy). Needs build/raystep and ImageMagick's convert.
set -e
t=$(mktemp -d)
awk 'BEGIN {
  print "observer 0 12 30\ntarget 0 0 0\nangle 60\nscreen 160 120\nup 0 1 0"
  print "background 0.10 0.10 0.14\neffects lambert shadows\nlight position 10 30 20 color 1 1 1"
  print "plane point 0 0 0 normal 0 1 0 color 0.55 0.55 0.55"
  for (j = 0; j < 20; j++) for (i = 0; i < 30; i++)
    printf "sphere center %g %g %g radius 0.4 color %.3f %.3f 0.5\n", i - 14.5, 0.4 + (i * j % 5) * 0.3, j - 9.5, (i % 10) / 10, (j % 10) / 10
}' >"$t/spheres.scene"
build/raystep render "$t/spheres.scene" -o "$t/spheres.png" --cost-map "$t/cost.png" --stats
convert \( "$t/spheres.png" -scale 400% \) "$t/cost.png" -gravity north -background white \
  +append +repage docs/img/cost-spheres.png
build/raystep render scenes/effects.scene -o "$t/effects.png" --cost-map docs/img/cost-effects.png --stats
rm -rf "$t"
