#!/bin/sh
# Draws docs/img/slip-corner-rays.png: the 16 × 12 lecture scene, fixed (left)
# and with rays through grid corners (right), each pixel a 16 × 16 block.
# Needs build/raystep and ImageMagick's convert.
set -e
t=$(mktemp -d)
build/raystep render scenes/lecture-16x12.scene -o "$t/fixed.png"
build/raystep render scenes/lecture-16x12.scene --errata corner-rays -o "$t/corner.png"
convert \( "$t/fixed.png" -scale 1600% \) \( "$t/corner.png" -scale 1600% \) -bordercolor white \
  -border 4 +append +repage docs/img/slip-corner-rays.png
rm -rf "$t"
