#!/usr/bin/env python3
"""svg_cells.py — the picture's cells in two renderings of one export agree.

usage: svg_cells.py LAYOUT.json TX TY W H A.rgb B.rgb

A.rgb and B.rgb are raw 8-bit RGB dumps (ImageMagick's `rgb:`) of W × H
pictures: the PNG export and rsvg-convert's rendering of the SVG export of
the same page. The picture panel's grid mark in the layout report gives the
picture's rectangle, so the middle of cell (x, y) is known; the two must
show exactly the same colour there, in every cell. Prints the first cells
that differ and exits 1 if any does.
"""
import json
import sys


def main():
    report, tx, ty, w, h, a, b = sys.argv[1:8]
    tx, ty, w, h = int(tx), int(ty), int(w), int(h)
    grid = [m for m in json.load(open(report))["marks"] if m["panel"] == "image" and m["kind"] == "grid"]
    x0, y0, gw, gh = grid[0]["box"]
    a, b = open(a, "rb").read(), open(b, "rb").read()
    assert len(a) == len(b) == w * h * 3, "the dumps are not W × H RGB"
    bad = 0
    for y in range(ty):
        for x in range(tx):
            px = int(x0 + (x + 0.5) * gw / tx)
            py = int(y0 + (y + 0.5) * gh / ty)
            i = (py * w + px) * 3
            if a[i:i + 3] != b[i:i + 3]:
                if bad < 5:
                    print("cell (%d, %d) at (%d, %d): PNG %s, SVG %s" % (x, y, px, py, tuple(a[i:i + 3]), tuple(b[i:i + 3])))
                bad += 1
    print("%d of %d cells differ" % (bad, tx * ty))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
