#!/usr/bin/env python3
"""check_layout.py — reads a layout report (docs/layout-report.md) and prints
every place it breaks the rules a legible figure keeps, with a summary:

  labels-intersect    two labels' boxes overlap
  label-covers-mark   a label's box overlaps a mark it does not name
  text-outside-panel  a text's box leaves its panel's box (or it has no panel)
  text-too-small      a text's glyph height is under the body text's

Boxes are [x, y, w, h] in device pixels; two boxes overlap when they share
an area wider and taller than TOLERANCE (a shared edge is not an overlap).
The body size is the median glyph height of the texts whose role is body,
or --body-px. A mark's box bounds what it draws, so a long diagonal arrow
covers more than its ink; a mark that lists its parts (small boxes that
hold its ink, a diagonal arrow as a staircase) covers only what they do.

--rules R1,R2 checks only those rules (the summary still names all four).

Usage: check_layout.py [--body-px PX] [--rules LIST] REPORT.json
Exit status: 0 no violation, 1 some, 2 a report that cannot be read or does
not keep the report's keys.
"""
import json
import statistics
import sys

TOLERANCE = 0.5  # device pixels: the rasteriser's rounding of an edge
RULES = ("labels-intersect", "label-covers-mark", "text-outside-panel", "text-too-small")


def overlap(a, b):
    """1 if boxes a and b share an area larger than TOLERANCE each way."""
    w = min(a[0] + a[2], b[0] + b[2]) - max(a[0], b[0])
    h = min(a[1] + a[3], b[1] + b[3]) - max(a[1], b[1])
    return w > TOLERANCE and h > TOLERANCE


def inside(a, b):
    """1 if box a lies in box b, within TOLERANCE."""
    return (a[0] >= b[0] - TOLERANCE and a[1] >= b[1] - TOLERANCE and
            a[0] + a[2] <= b[0] + b[2] + TOLERANCE and a[1] + a[3] <= b[1] + b[3] + TOLERANCE)


def valid(r):
    """The first way r breaks the report's keys and types, or None."""
    def box(b):
        return isinstance(b, list) and len(b) == 4 and all(isinstance(v, (int, float)) for v in b)
    if not isinstance(r, dict) or set(r) != {"size", "panels", "texts", "marks"}:
        return "the object's keys are not size, panels, texts, marks"
    for p in r["panels"]:
        if not isinstance(p, dict) or set(p) != {"name", "box"} or not box(p["box"]):
            return "a panel is not {name, box}"
    for t in r["texts"]:
        if (not isinstance(t, dict) or set(t) != {"panel", "text", "box", "px", "role"} or
                not box(t["box"]) or not isinstance(t["px"], (int, float))):
            return "a text is not {panel, text, box, px, role}"
    for m in r["marks"]:
        if (not isinstance(m, dict) or set(m) - {"parts"} != {"panel", "kind", "box", "label"} or
                not box(m["box"])):
            return "a mark is not {panel, kind, box, label} (and parts)"
        if "parts" in m and not (isinstance(m["parts"], list) and all(box(b) for b in m["parts"])):
            return "a mark's parts are not a list of boxes"
        if m["label"] is not None and not (isinstance(m["label"], int) and 0 <= m["label"] < len(r["texts"])):
            return "a mark's label is not the index of a text"
    return None


def describe(t, i):
    return "text %d %r (%s, %s)" % (i, t["text"], t["role"], t["panel"])


def check(r, body_px=None, rules=RULES):
    """Every violation of r of the given rules, as (rule, message) pairs."""
    out = []
    texts, marks = r["texts"], r["marks"]
    panels = {p["name"]: p["box"] for p in r["panels"]}
    labels = [i for i, t in enumerate(texts) if t["role"] == "label"]
    for k, i in enumerate(labels):
        for j in labels[k + 1:]:
            if overlap(texts[i]["box"], texts[j]["box"]):
                out.append(("labels-intersect", "%s and %s" % (describe(texts[i], i), describe(texts[j], j))))
    for i in labels:
        for n, m in enumerate(marks):
            if m["label"] != i and overlap(texts[i]["box"], m["box"]) and (
                    "parts" not in m or any(overlap(texts[i]["box"], b) for b in m["parts"])):
                named = ("names text %d" % m["label"]) if m["label"] is not None else "named by no text"
                out.append(("label-covers-mark", "%s covers mark %d (%s, %s, %s)" %
                            (describe(texts[i], i), n, m["kind"], m["panel"], named)))
    for i, t in enumerate(texts):
        box = panels.get(t["panel"])
        if box is None:
            out.append(("text-outside-panel", "%s: no panel of that name" % describe(t, i)))
        elif not inside(t["box"], box):
            out.append(("text-outside-panel", "%s at %s leaves its panel %s" % (describe(t, i), t["box"], box)))
    if body_px is None:
        body = [t["px"] for t in texts if t["role"] == "body"]
        body_px = statistics.median(body) if body else None
    if body_px is not None:
        for i, t in enumerate(texts):
            if t["px"] < body_px - 0.01:
                out.append(("text-too-small", "%s is %.2f px, the body %.2f px" % (describe(t, i), t["px"], body_px)))
    return [v for v in out if v[0] in rules]


def main(argv):
    args, body_px, rules = argv[1:], None, RULES
    while len(args) > 1 and args[0] in ("--body-px", "--rules"):
        if args[0] == "--body-px":
            try:
                body_px = float(args[1])
            except ValueError:
                args = []
                break
        else:
            rules = tuple(args[1].split(","))
            if not rules or any(x not in RULES for x in rules):
                args = []
                break
        args = args[2:]
    if len(args) != 1:
        print("usage: check_layout.py [--body-px PX] [--rules LIST] REPORT.json", file=sys.stderr)
        return 2
    try:
        with open(args[0], encoding="utf-8") as f:
            r = json.load(f)
    except (OSError, ValueError) as e:
        print("check_layout: %s: %s" % (args[0], e), file=sys.stderr)
        return 2
    why = valid(r)
    if why:
        print("check_layout: %s: %s" % (args[0], why), file=sys.stderr)
        return 2
    found = check(r, body_px, rules)
    for rule, msg in found:
        print("%s: %s" % (rule, msg))
    counts = {rule: sum(1 for f in found if f[0] == rule) for rule in RULES}
    print("%d violations: %s" % (len(found), ", ".join("%s %d" % (k, counts[k]) for k in RULES)))
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
