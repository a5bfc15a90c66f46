#!/usr/bin/env python3
"""panel_rules.py — the rules of check_layout.py that the text panels keep at
every window size, language and font scale: no text outside its panel, none
smaller than the body text. Only the texts of the named panels are judged
(the schematic's labels are placed by rules of their own); the body size is
the median glyph height of the body texts of the window's five panels, as
check_layout.py takes it but without what is drawn over them (the key
help's own lines would otherwise set the size they are judged by).

Usage: panel_rules.py PANELS REPORT.json...   (PANELS: comma list, e.g.
code,equations,status,image). Prints each violation, prefixed by the
report's name; exit status 1 if there is one, 2 for a report that cannot
be read.
"""
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import check_layout  # noqa: E402

RULES = ("text-outside-panel", "text-too-small")
WINDOW = ("image", "schematic", "code", "equations", "status")


def violations(report, panels):
    """The violations of RULES in report by texts of the given panels."""
    texts = report["texts"]
    body = [t["px"] for t in texts if t["role"] == "body" and t["panel"] in WINDOW]
    body_px = check_layout.statistics.median(body) if body else None
    out = []
    for rule, msg in check_layout.check(report, body_px):
        if rule not in RULES:
            continue
        # check_layout names a text "text N 'string' (role, panel)"
        index = int(msg.split()[1])
        if texts[index]["panel"] in panels:
            out.append("%s: %s" % (rule, msg))
    return out


def main(argv):
    if len(argv) < 3:
        print("usage: panel_rules.py PANELS REPORT.json...", file=sys.stderr)
        return 2
    panels = set(argv[1].split(","))
    found = 0
    for path in argv[2:]:
        try:
            with open(path, encoding="utf-8") as f:
                report = json.load(f)
        except (OSError, ValueError) as e:
            print("panel_rules: %s: %s" % (path, e), file=sys.stderr)
            return 2
        why = check_layout.valid(report)
        if why:
            print("panel_rules: %s: %s" % (path, why), file=sys.stderr)
            return 2
        for v in violations(report, panels):
            print("%s: %s" % (os.path.basename(path), v))
            found += 1
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
