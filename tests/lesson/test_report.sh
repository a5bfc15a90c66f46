#!/bin/sh
# tests/lesson/test_report.sh — `raystep lesson --check` as a course's CI
# runs it: every failure of a lesson is reported, not only the first; the
# TAP 13 stream (--tap) and the JUnit file (--junit FILE) are read back by
# parsers (a TAP reader below, python3's xml.etree), their verdicts counted
# against the fixtures' (tests/lesson/course/: several.lua fails at lines
# 13, 15 and 16 and holds at 12 and 14, holds.lua holds at 11, breaks.lua
# holds at 3 and stops at 5), in the C locale's words whatever --lang; a
# course's index is checked through it; a scene or a folder given by mistake
# is said to be one. TAP output.
BIN=${RAYSTEP:-build/raystep}
C=tests/lesson/course
T=$(mktemp -d /tmp/rs-report-XXXXXX)
trap 'rm -rf "$T"' EXIT
n=0
ok() { n=$((n + 1)); echo "ok $n - $1"; }
no() { n=$((n + 1)); echo "not ok $n - $1"; }
check() { if [ "$1" = 0 ]; then ok "$2"; else no "$2"; fi; }

# The TAP reader: the version line first, test lines numbered from 1 in
# order, a YAML block after each failure with its message, file and line,
# the plan 1..N after them matching their count, then "P passed, F failed".
# Prints "P F line:ok,line:ok,..." of the tests it read, or fails.
cat >"$T/tap.py" <<'PY'
import re, sys
lines = sys.stdin.read().split("\n")
assert lines[0] == "TAP version 13", lines[0]
tests, plan, i, summary = [], None, 1, None
while i < len(lines):
    s = lines[i]
    m = re.match(r"^(not )?ok (\d+) - ([^:]+\.lua|[^:]+):(?:(\d+):)? (.*)$", s)
    if m:
        assert int(m.group(2)) == len(tests) + 1, s
        t = {"ok": m.group(1) is None, "file": m.group(3), "line": int(m.group(4) or 0), "what": m.group(5)}
        if not t["ok"]:
            assert lines[i + 1] == "  ---", lines[i + 1]
            j, y = i + 2, {}
            while lines[j] != "  ...":
                k, v = re.match(r"^  (\w+): (.*)$", lines[j]).groups()
                y[k] = v
                j += 1
            assert y["message"] == '"%s"' % t["what"].replace('"', '\\"'), y
            assert y["file"] == '"%s"' % t["file"], y
            assert int(y.get("line", 0)) == t["line"], y
            i = j
        tests.append(t)
    elif re.match(r"^1\.\.\d+$", s):
        assert plan is None and summary is None
        plan = int(s[3:])
    elif re.match(r"^\d+ passed, \d+ failed$", s):
        summary = s
    elif s.startswith("#") or s == "":
        pass
    else:
        raise AssertionError("not TAP: " + s)
    i += 1
assert plan == len(tests), (plan, len(tests))
p = sum(t["ok"] for t in tests)
assert summary == "%d passed, %d failed" % (p, len(tests) - p), summary
print(p, len(tests) - p, ",".join("%s:%d:%d" % (t["file"].split("/")[-1], t["line"], t["ok"]) for t in tests))
for t in tests:
    if not t["ok"]:
        print(t["what"])
PY

# Every failure of several.lua, in order, and the run going on to the next lesson.
for lang in en pt; do
  "$BIN" --lang $lang lesson --check --tap $C/several.lua $C/breaks.lua >"$T/out.tap" 2>"$T/err"; st=$?
  got=$(python3 "$T/tap.py" <"$T/out.tap" 2>&1)
  want="3 4 several.lua:12:1,several.lua:13:0,several.lua:14:1,several.lua:15:0,several.lua:16:0,breaks.lua:3:1,breaks.lua:5:0
expected Tx = 17, got 16
expected DXTV.x = 0.5 ± 1e-3, got 0.928
the answer key says Tx = 15, got 16
attempt to index a nil value (local 't')"
  [ "$st" = 2 ] && [ "$got" = "$want" ] && [ ! -s "$T/err" ]
  check $? "--tap (--lang $lang): every check in order, failures in the C locale, nothing on stderr, status $st: $got"
done

# The plain report: every failure on stderr at its line, the final count on stdout.
"$BIN" lesson --check $C/several.lua >"$T/out" 2>"$T/err"; st=$?
[ "$st" = 2 ] && [ "$(cat "$T/err")" = "$C/several.lua:13: expected Tx = 17, got 16
$C/several.lua:15: expected DXTV.x = 0.5 ± 1e-3, got 0.928
$C/several.lua:16: the answer key says Tx = 15, got 16" ] && [ "$(cat "$T/out")" = "2 passed, 3 failed" ]
check $? "the plain report names every failure and counts them (status $st): $(cat "$T/err" "$T/out")"

# A course through its index: holds.lua, then several.lua.
"$BIN" lesson --check --tap $C/index >"$T/out.tap" 2>"$T/err"; st=$?
got=$(python3 "$T/tap.py" <"$T/out.tap" 2>&1 | head -n 1)
[ "$st" = 2 ] && [ "$got" = "3 3 holds.lua:11:1,several.lua:12:1,several.lua:13:0,several.lua:14:1,several.lua:15:0,several.lua:16:0" ]
check $? "lesson --check INDEX checks the lessons it lists (status $st): $got"
out=$("$BIN" lesson --check $C/holds.lua 2>&1); st=$?
[ "$st" = 0 ] && [ "$out" = "$C/holds.lua: 1 step, 0 slides: every expectation holds
1 passed, 0 failed" ]
check $? "a lesson that holds: one line, in the singular where it is one, and the count (status $st): $out"

# JUnit: a testsuite per lesson, a testcase per check, failures and errors by kind.
cat >"$T/junit.py" <<'PY'
import sys, xml.etree.ElementTree as ET
root = ET.parse(sys.argv[1]).getroot()
assert root.tag == "testsuites"
out = []
for s in root.findall("testsuite"):
    cases = s.findall("testcase")
    f = sum(1 for c in cases if c.find("failure") is not None)
    e = sum(1 for c in cases if c.find("error") is not None)
    assert (int(s.get("tests")), int(s.get("failures")), int(s.get("errors"))) == (len(cases), f, e)
    out.append("%s %d %d %d" % (s.get("name").split("/")[-1], len(cases), f, e))
    for c in cases:
        bad = c.find("failure") if c.find("failure") is not None else c.find("error")
        if bad is not None:
            out.append("  %s: %s" % (c.get("name").split("/")[-1], bad.get("message")))
tests = sum(int(s.get("tests")) for s in root.findall("testsuite"))
assert int(root.get("tests")) == tests
print("\n".join(out))
PY
"$BIN" --lang pt lesson --check --junit "$T/out.xml" $C/several.lua $C/breaks.lua >"$T/out" 2>"$T/err"; st=$?
got=$(python3 "$T/junit.py" "$T/out.xml" 2>&1)
[ "$st" = 2 ] && [ "$got" = "several.lua 5 3 0
  several.lua:13: expected Tx = 17, got 16
  several.lua:15: expected DXTV.x = 0.5 ± 1e-3, got 0.928
  several.lua:16: the answer key says Tx = 15, got 16
breaks.lua 2 0 1
  breaks.lua:5: attempt to index a nil value (local 't')" ]
check $? "--junit FILE: the file's suites, cases, failures and errors (status $st): $got"
"$BIN" lesson --check --junit "$T/ok.xml" $C/holds.lua >/dev/null 2>&1; st=$?
got=$(python3 "$T/junit.py" "$T/ok.xml" 2>&1)
[ "$st" = 0 ] && [ "$got" = "holds.lua 1 0 0" ]
check $? "--junit of a lesson that holds (status $st): $got"
"$BIN" lesson --check --junit /nonexistent-dir/out.xml $C/holds.lua >/dev/null 2>"$T/err"; st=$?
[ "$st" = 1 ] && [ ! -e /nonexistent-dir/out.xml ] && grep -q "^raystep: /nonexistent-dir/out.xml: cannot write" "$T/err"
check $? "--junit into a folder that does not exist: said, status $st: $(cat "$T/err")"

# Options a CI script may get wrong, and files that are not lessons.
out=$("$BIN" lesson --check --json $C/holds.lua 2>&1); st=$?
[ "$st" = 2 ] && [ "$out" = "raystep: lesson --check: unknown option '--json' (the options are --tap and --junit FILE)" ]
check $? "an unknown option is refused as one (status $st): $out"
out=$("$BIN" lesson --check $C/holds.lua --junit 2>&1); st=$?
[ "$st" = 2 ] && [ "$out" = "raystep: lesson --check: --junit needs the file to write (--junit FILE)" ]
check $? "--junit without its file (status $st): $out"
out=$("$BIN" lesson --check scenes/lecture-16x12.scene 2>&1); st=$?
[ "$st" = 2 ] && [ "$out" = "raystep: scenes/lecture-16x12.scene: a scene, not a lesson: a lesson shows it with scene(\"...\"), and \`raystep FILE.scene\` opens it
0 passed, 1 failed" ]
check $? "a scene given by mistake (status $st): $out"
out=$("$BIN" lesson --check $C 2>&1); st=$?
[ "$st" = 2 ] && [ "$out" = "raystep: $C: a folder, not a lesson: give its lessons (FOLDER/*.lua) or its index (FOLDER/index)
0 passed, 1 failed" ]
check $? "a folder given by mistake (status $st): $out"
echo "1..$n"
