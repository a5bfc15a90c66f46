#!/bin/sh
# Makes the example exports of docs/export.md, from the top of the tree:
#     sh docs/img/export/make.sh
# Needs build/raystep.
set -e
B=build/raystep
S=scenes/lecture-16x12.scene
D=docs/img/export
# one step of one pixel, the whole window, for a slide (PNG, and the same as PDF)
$B export $S --pixel 5,3 --substep 3 -o $D/step-5-3.png
$B export $S --pixel 5,3 --substep 3 -o $D/step-5-3.pdf
# the 3D figure from the side, as a vector SVG
$B export $S --pixel 5,3 --panel schematic --view side -o $D/schematic-side.svg
# the schematic as a figure for a slide, 9 cm wide at 300 dpi, beside the panel as a page of 800 x 600
$B export $S --pixel 8,6 --panel schematic --figure -o $D/figure-9cm.png
$B export $S --pixel 8,6 --panel schematic -o $D/schematic-800x600.png
# every sub-step of pixel (5, 3): the equations panel, one PDF page each, in Portuguese
$B export $S --range 5,3:1..5,3:7 --every sub --panel equations --lang pt -o $D/pixel-5-3-pt.pdf
# a lesson as a slide deck, in Portuguese
$B export lessons/02-view-vector.lua --lang pt -o $D/lesson-02-pt.pdf
# the picture being built along row 3, one frame per pixel, as a GIF (0.4 s a frame)
$B export $S --range 0,3..15,3 --panel image --size 400x300 --fps 2.5 -o $D/row-3.gif
