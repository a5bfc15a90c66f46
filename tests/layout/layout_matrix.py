#!/usr/bin/env python3
"""layout_matrix.py — the schematic's labels over a matrix of pictures: every
scene of scenes/ at the four window sizes of a classroom (1024x768, 1280x720,
1366x768, 1920x1080), in English and Portuguese, at a sample of steps
(steps() below, the camera's construction among them), each exported with its layout report
(docs/layout-report.md) and checked by check_layout.py for labels that
intersect, labels over a mark they do not name and text smaller than the
body text (the schematic's labels, object numbers and legend included).

  layout_matrix.py check [--sizes LIST] [--langs LIST] [SCENE...]
      prints one TAP line per scene, size and language ("not ok" with the
      violations when there is one) and exits 1 if any failed;
  layout_matrix.py steady SCENE X Y [LIMIT]
      exports every sub-step of pixel (X, Y) at 1024x768 and prints, for
      each label drawn at two neighbouring sub-steps, how far it moved;
      exits 1 if one moved more than LIMIT pixels (3 by default) while the
      mark it names stayed within LIMIT (X? follows the nearest hit so far
      from one object to the next);
  layout_matrix.py steady-camera SCENE [LIMIT]
      the same through the camera's construction, VV to VV0.

RAYSTEP names the program (build/raystep by default); the pictures and
reports go to a temporary folder, removed at the end.
"""
import concurrent.futures
import json
import os
import re
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import check_layout  # noqa: E402

BIN = os.environ.get("RAYSTEP", "build/raystep")
SIZES = ("1024x768", "1280x720", "1366x768", "1920x1080")
LANGS = ("en", "pt")
RULES = ("labels-intersect", "label-covers-mark", "text-too-small")


def screen(scene):
    """The scene's Tx and Ty, from its trace."""
    out = subprocess.run([BIN, "trace", scene, "--pixel", "0,0", "--json"], capture_output=True, text=True,
                         check=True).stdout
    cam = json.loads(out)["camera"]
    return cam["Tx"], cam["Ty"]


def export(scene, step, size, lang, out, extra=()):
    """Exports one step of scene with its report; the report, or None with
    the program's message."""
    png, rep = out + ".png", out + ".json"
    where = ["--camera", step[len("camera:"):]] if step.startswith("camera:") else ["--pixel", step]
    p = subprocess.run([BIN, "export", scene] + where + ["--size", size, "--lang", lang,
                        "--layout-json", rep, "-o", png] + list(extra), capture_output=True, text=True)
    if p.returncode != 0:
        return None, p.stderr.strip()
    with open(rep, encoding="utf-8") as f:
        return json.load(f), ""


# The camera's steps, taken in turn from one scene to the next (all of
# them with LAYOUT_MATRIX_FULL=1): "camera:NAME" exports --camera NAME.
CAMERA = ("DYTV", "VV1", "DXTF", "VV0", "RX", "DXTV", "DYTF", "VV")


def steps(scene, i=0):
    """The steps sampled: one step of the camera's construction (the i-th
    scene's in turn), the first sub-step of the first pixel (no ray yet),
    the middle pixel's second (its ray built, no object tested) and the
    last pixel written; with LAYOUT_MATRIX_FULL=1 also every camera step,
    the middle pixel's first sub-step and the middle pixel written; with
    LAYOUT_MATRIX_QUICK=1 (a sanitizer's build, which checks memory rather
    than the layout) the middle pixel's second sub-step alone."""
    tx, ty = screen(scene)
    cx, cy = tx // 2, ty // 2
    full = os.environ.get("LAYOUT_MATRIX_FULL") == "1"
    more = ["%d,%d:1" % (cx, cy), "%d,%d" % (cx, cy)] if full else []
    if os.environ.get("LAYOUT_MATRIX_QUICK") == "1":
        return ["%d,%d:2" % (cx, cy)]
    cams = ["camera:" + c for c in (CAMERA if full else (CAMERA[i % len(CAMERA)],))]
    return cams + ["0,0:1", "%d,%d:2" % (cx, cy)] + more + ["%d,%d" % (tx - 1, ty - 1)]


def run_check(args):
    sizes, langs, scenes = SIZES, LANGS, []
    while args:
        a = args.pop(0)
        if a == "--sizes":
            sizes = tuple(args.pop(0).split(","))
        elif a == "--langs":
            langs = tuple(args.pop(0).split(","))
        else:
            scenes.append(a)
    if not scenes:
        scenes = sorted(os.path.join("scenes", s) for s in os.listdir("scenes") if s.endswith(".scene"))
    tmp = tempfile.mkdtemp(prefix="rs-layout-matrix-")
    # Every scene at every size; the languages taken in turn from one scene
    # and size to the next (both where LAYOUT_MATRIX_FULL=1), so that each
    # language meets every size and every scene without make test drawing
    # the whole product three times over (plain and two sanitizers' builds).
    full = os.environ.get("LAYOUT_MATRIX_FULL") == "1"
    jobs = []
    for i, scene in enumerate(scenes):
        for step in steps(scene, i):
            for j, size in enumerate(sizes):
                for lang in langs if full else (langs[(i + j) % len(langs)],):
                    jobs.append((scene, step, size, lang))

    def one(job):
        scene, step, size, lang = job
        name = re.sub(r"[^A-Za-z0-9]+", "-", "%s-%s-%s-%s" % job)
        r, err = export(scene, step, size, lang, os.path.join(tmp, name))
        if r is None:
            return job, ["export failed: " + err]
        found = check_layout.check(r, None, RULES)
        return job, ["%s: %s" % v for v in found]

    with concurrent.futures.ThreadPoolExecutor(max_workers=max(2, os.cpu_count() or 2)) as pool:
        results = list(pool.map(one, jobs))
    subprocess.run(["rm", "-rf", tmp])
    failed, n = 0, 0
    groups, totals = {}, {}
    for (scene, step, size, lang), bad in results:
        groups.setdefault((scene, size, lang), []).extend("%s: %s" % (step, b) for b in bad)
        t = totals.setdefault(size, dict.fromkeys(RULES + ("export failed",), 0))
        for b in bad:
            t[b.split(":")[0]] += 1
    for (scene, size, lang), bad in groups.items():
        n += 1
        if bad:
            failed += 1
            print("not ok %d - %s %s %s: %d violations" % (n, scene, size, lang, len(bad)))
            for b in bad[:20]:
                print("# " + b)
        else:
            print("ok %d - %s %s %s" % (n, scene, size, lang))
    for size in sizes:
        t = totals.get(size, {})
        print("# %s, %d pictures: %s" % (size, sum(1 for j in jobs if j[2] == size),
                                         ", ".join("%s %d" % (k, v) for k, v in t.items())))
    return 1 if failed else 0


def labels(r):
    """The schematic's labels of report r, by text: the centres of their
    boxes and of the mark each names (None if it names none)."""
    named = {}
    for m in r["marks"]:
        if m["label"] is not None and m["label"] not in named:
            b = m["box"]
            named[m["label"]] = (b[0] + b[2] / 2, b[1] + b[3] / 2)
    out = {}
    for i, t in enumerate(r["texts"]):
        if t["role"] == "label" and t["panel"] == "schematic":
            b = t["box"]
            out.setdefault(t["text"], []).append(((b[0] + b[2] / 2, b[1] + b[3] / 2), named.get(i)))
    return out


def dist(a, b):
    return ((a[0] - b[0]) ** 2 + (a[1] - b[1]) ** 2) ** 0.5


def run_steady(args):
    scene, x, y = args[0], int(args[1]), int(args[2])
    limit = float(args[3]) if len(args) > 3 else 3.0
    tmp = tempfile.mkdtemp(prefix="rs-layout-steady-")
    reports, k = [], 1
    while True:
        r, err = export(scene, "%d,%d:%d" % (x, y, k), "1024x768", "en", os.path.join(tmp, "s%d" % k))
        if r is None:
            if k == 1:
                print("export failed: " + err)
                return 2
            break  # past the pixel's last sub-step
        reports.append(r)
        k += 1
    subprocess.run(["rm", "-rf", tmp])
    return moves(scene, reports, limit)


def run_steady_camera(args):
    """The camera's steps, VV to VV0 (entering the scan, DXTF and DYTF
    move to pixel (0, 0) and V's label comes: not compared)."""
    scene = args[0]
    limit = float(args[1]) if len(args) > 1 else 3.0
    tmp = tempfile.mkdtemp(prefix="rs-layout-camera-")
    reports = []
    for k, step in enumerate("camera:" + c for c in ("VV", "DXTV", "DYTV", "RX", "DXTF", "DYTF", "VV1", "VV0")):
        r, err = export(scene, step, "1024x768", "en", os.path.join(tmp, "c%d" % k))
        if r is None:
            print("export failed: " + err)
            return 2
        reports.append(r)
    subprocess.run(["rm", "-rf", tmp])
    return moves(scene, reports, limit)


def moves(scene, reports, limit):
    """Prints how far each label moved between neighbouring reports; 1 if
    one moved more than limit while the mark it names stayed."""
    worst = 0.0
    for k in range(1, len(reports)):
        a, b = labels(reports[k - 1]), labels(reports[k])
        for text in sorted(set(a) & set(b)):
            if len(a[text]) != 1 or len(b[text]) != 1:
                continue  # a text drawn twice cannot be followed
            (pa, ma), (pb, mb) = a[text][0], b[text][0]
            d = dist(pa, pb)
            if ma is not None and mb is not None and dist(ma, mb) > limit:
                # what it names moved (the nearest hit so far is another
                # object's): the label follows it
                print("%s sub-steps %d-%d: %r moved %.1f px with its mark" % (scene, k, k + 1, text, d))
                continue
            worst = max(worst, d)
            print("%s sub-steps %d-%d: %r moved %.1f px" % (scene, k, k + 1, text, d))
    print("%d sub-steps, the largest move %.1f px (limit %.1f)" % (len(reports), worst, limit))
    return 1 if worst > limit or len(reports) < 2 else 0


if __name__ == "__main__":
    if len(sys.argv) > 1 and sys.argv[1] == "check":
        sys.exit(run_check(sys.argv[2:]))
    if len(sys.argv) > 4 and sys.argv[1] == "steady":
        sys.exit(run_steady(sys.argv[2:]))
    if len(sys.argv) > 2 and sys.argv[1] == "steady-camera":
        sys.exit(run_steady_camera(sys.argv[2:]))
    print(__doc__, file=sys.stderr)
    sys.exit(2)
