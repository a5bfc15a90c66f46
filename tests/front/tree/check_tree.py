#!/usr/bin/env python3
"""check_tree.py TRACE.json [TOL] — the "tree" of `raystep trace --json` as
docs/effects.md ("Why this colour") defines it: every node has exactly the
keys kind, object, light, depth, term, share, children; kinds are the four
ray kinds; a child is one deeper than its parent (a primary ray is 0); a
shadow ray names its light; each node's share is its terms' and children's
(to the tenth shown); the primary rays' shares add up to 100.0 %; the
terms not removed add up to the pixel's linear value within 1e-9 a channel
(the rounding of a dozen additions in double); the sRGB encoding of the
clipped value is the IEC 61966-2-1 formula, computed here."""
import json
import sys

KEYS = {"kind", "object", "light", "depth", "term", "share", "children"}
TERM_KEYS = {"name", "light", "linear", "share", "removed"}
KINDS = {"primary", "shadow", "reflection", "refraction"}


def fail(msg):
    print(msg)
    sys.exit(1)


def walk(node, depth, terms):
    if set(node) != KEYS:
        fail("node keys %s, not %s" % (sorted(node), sorted(KEYS)))
    if node["kind"] not in KINDS:
        fail("kind %r" % node["kind"])
    if node["depth"] != depth:
        fail("a %s ray at depth %d under depth %d" % (node["kind"], node["depth"], depth - 1))
    if (node["kind"] == "shadow") != (node["light"] is not None):
        fail("a %s ray with light %r" % (node["kind"], node["light"]))
    tenths = 0
    for t in node["term"]:
        if set(t) != TERM_KEYS:
            fail("term keys %s" % sorted(t))
        terms.append(t)
        if not t["removed"]:
            tenths += round(t["share"] * 10)
    for c in node["children"]:
        walk(c, depth + 1, terms)
        tenths += round(c["share"] * 10)
    if round(node["share"] * 10) != tenths:
        fail("a %s ray's share %.1f is not its terms' and children's %.1f" % (node["kind"], node["share"], tenths / 10))


def encode(v):
    return v * 12.92 if v <= 0.0031308 else 1.055 * v ** (1 / 2.4) - 0.055


def main():
    d = json.load(open(sys.argv[1]))
    tol = float(sys.argv[2]) if len(sys.argv) > 2 else 1e-9
    tree, s = d["tree"], d["colour_sum"]
    terms = []
    for root in tree:
        if root["kind"] != "primary":
            fail("a root of kind %s" % root["kind"])
        walk(root, 0, terms)
    if len(tree) != s["samples"]:
        fail("%d primary rays for %d samples" % (len(tree), s["samples"]))
    total = sum(round(r["share"] * 10) for r in tree)
    if total != 1000:
        fail("the primary rays' shares add up to %.1f %%" % (total / 10))
    for c in range(3):
        lin = sum(t["linear"][c] for t in terms if not t["removed"])
        if abs(lin - s["value"][c]) > tol:
            fail("channel %d: terms %.17g, pixel %.17g" % (c, lin, s["value"][c]))
        want = encode(min(max(s["value"][c], 0), 1))
        if s["linear"] and abs(s["srgb"][c] - want) > tol:
            fail("channel %d encoded %.17g, not %.17g" % (c, s["srgb"][c], want))
    px = [round(v * 255) for v in s["srgb"]]
    if s["hex"] != "#%02x%02x%02x" % tuple(px) or s["hex"] != d["color"]["hex"]:
        fail("hex %s, encoded %s, pixel %s" % (s["hex"], px, d["color"]["hex"]))
    print("ok: %d rays, %d terms" % (sum(1 for _ in terms), len(terms)))


main()
