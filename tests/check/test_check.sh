#!/bin/sh
# tests/check/test_check.sh — `raystep check` (docs/students.md): a worked
# answer passes, each planted mistake is found at its step, quantity and
# pixel, the lecture as printed is recognised, values files are read like a
# C submission, and hostile submissions are stopped within seconds with
# nothing outside their folder touched and no process left. Expected pixels
# come from tests/check/lecture.py, which computes the lecture's numbers
# without raystep. Prints TAP lines.
R=${RAYSTEP:-build/raystep}
D=tests/check
T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
export LANG=C.UTF-8 LC_ALL= LANGUAGE= TMPDIR="$T"
n=0
ok() { n=$((n + 1)); if [ -z "$2" ]; then echo "ok $n - $1"; else echo "not ok $n - $1: $2"; fi; }

# run WANT FILE ARGS...: raystep check, its output in $T/out, $T/err; sets why
run() {
  want=$1; shift
  "$R" check "$@" >"$T/out" 2>"$T/err"
  got=$?
  why=""
  [ "$got" -eq "$want" ] || why="exit $got, expected $want: $(head -c 600 "$T/out" "$T/err")"
}
# has TEXT: the output holds this exact line
has() { grep -qxF -- "$1" "$T/out" || why="$why; no line '$1' in: $(cat "$T/out")"; }

# ---- a worked answer, and the lecture as printed ---------------------------
run 0 "$D/solution.c"
has "$D/solution.c: every quantity agrees with the lecture on scenes/lecture.scene (1901498 quantities, 76800 pixels)"
ok "a worked answer agrees on the lecture's scene" "$why"

run 0 "$D/as-printed.c"
has "  your program follows the lecture as printed (--as-written)"
ok "the lecture as printed is recognised as that reading, and then agrees" "$why"

# 4096 additions a row on wide.scene: the rounding of stepped V is told from direct V's
run 0 "$D/stepped.c" "$D/wide.scene"
has "  your program follows the fixed reading with V stepped by additions (--stepping incremental)"
ok "V stepped by additions is recognised as the incremental stepping" "$why"
run 0 "$D/solution.c" "$D/wide.scene"
[ "$(wc -l <"$T/out")" -eq 1 ] || why="$why; a reading named for direct V: $(cat "$T/out")"
ok "V computed directly is the fixed reading on the same scene" "$why"

run 1 "$D/as-printed-discriminant.c"
has "  your numbers follow the lecture as printed (--as-written); compared on that reading:"
has "  quantity:  Δ of object 1 (sphere) at pixel (0, 0)"
ok "a mistake under the lecture as printed is found on that reading" "$why"

run 1 students/starter.c
has "  quantity:  VV"
ok "the starter file diverges at its first step, VV" "$why"

# ---- one planted mistake each ----------------------------------------------
# mistake FILE STEP QUANTITY: exit 1, the step and the quantity lines
mistake() {
  run 1 "$D/mistake-$1.c"
  has "  step:      $2"
  has "  quantity:  $3"
  ok "planted mistake $1: $2, $3" "$why"
}
mistake cross "the virtual displacements" "DXTV"
mistake dytf-sign "the physical displacements" "DYTF"
# pixel (0, 0)'s ray is the first: the half-pixel offset shows there
mistake half-pixel "the scan loop" "V at pixel (0, 0)"
# the end of row 0 is where the reset is made: its effect shows at (0, 1)
mistake row-reset "the scan loop" "V at pixel (0, 1)"
# Δ is computed for every ray: the first, against the first sphere (object
# 1; the plane is object 0), already differs by 3ac, c = |Po − C|² − r² = 119
mistake discriminant "intersec: the sphere" "Δ of object 1 (sphere) at pixel (0, 0)"
set -- $(python3 "$D/lecture.py" first-hit)
mistake larger-root "intersec: the nearest root" "s of object $3 (sphere) at pixel ($1, $2)"
set -- $(python3 "$D/lecture.py" first-behind)
mistake no-s-test "intersec: the nearest root" "s of object 0 (plane) at pixel ($1, $2)"

run 1 "$D/mistake-short-scan.c"
has "  the scan loop: it stopped before pixel (0, 5); every pixel, row by row, must be cast once"
ok "a scan that stops early: the first pixel it left out" "$why"
run 1 "$D/mistake-columns.c"
has "  the scan loop: pixel (0, 1) came where pixel (1, 0) was due; row by row from the top, each row from the left"
ok "a scan by columns: the first pixel out of the lecture's order" "$why"

# ---- every scene of spheres and planes -------------------------------------
# the bench-* scenes hold the same kinds on larger screens; they take minutes
for s in scenes/*.scene; do
  case "$s" in scenes/bench-*) continue ;; esac
  grep -qE '^[[:space:]]*(disk|triangle|box|cylinder|cone|torus)([[:space:]]|$)' "$s" && continue
  run 0 "$D/solution.c" "$s"
  ok "a worked answer agrees on $s" "$why"
done
run 2 "$D/solution.c" scenes/shapes.scene
grep -q "the student interface has spheres and planes only" "$T/err" || why="$why; message: $(cat "$T/err")"
ok "a scene with other kinds is refused, exit 2" "$why"

# ---- values files ----------------------------------------------------------
python3 "$D/lecture.py" values >"$T/values.txt"
run 0 --values "$T/values.txt"
ok "a values file of the lecture's numbers agrees" "$why"
# the same, printed with 6 significant digits: each number's last digit widens its tolerance
awk '{ for (i = 1; i <= NF; i++) if ($i ~ /^-?[0-9.]+(e-?[0-9]+)?$/ && $i ~ /\./) $i = sprintf("%.6g", $i); print }' \
  "$T/values.txt" >"$T/values6.txt"
run 0 --values "$T/values6.txt"
ok "the values printed with 6 digits agree" "$why"
# b without its factor 2, on line 14
awk 'NR == 14 { $7 = $7 / 2 } { print }' "$T/values.txt" >"$T/planted.txt"
run 1 --values "$T/planted.txt" scenes/lecture.scene
has "  quantity:  b of object 1 (sphere) at pixel (160, 120)"
has "  line:      14"
ok "a values file with a planted mistake: found at its line" "$why"
printf 'VV 1 2\n' >"$T/bad.txt"
run 2 --values "$T/bad.txt"
grep -qF "$T/bad.txt:1: not a line of a values file" "$T/err" || why="$why; message: $(cat "$T/err")"
ok "a malformed values line: file:line, exit 2" "$why"

# ---- a file that does not compile ------------------------------------------
printf '#include <raystep/student.h>\nvec3 calc_VV(vec3 Po, vec3 Pa) { return Po + Pa; }\n' >"$T/broken.c"
run 2 "$T/broken.c"
grep -q "broken.c:2:.*error" "$T/err" || why="$why; no compiler message: $(cat "$T/err")"
ok "a file that does not compile: the compiler's message, exit 2" "$why"

printf '#include "/dev/stdin"\n#include <raystep/student.h>\nvec3 calc_VV(vec3 Po, vec3 Pa) { (void)Pa; return Po; }\n' >"$T/partial.c"
# raystep's standard input a pipe that stays open for 30 s: the compiler must not read it
mkfifo "$T/fifo"; sleep 30 >"$T/fifo" & writer=$!
t0=$(date +%s)
run 2 "$T/partial.c" <"$T/fifo"
secs=$(($(date +%s) - t0)); kill "$writer" 2>/dev/null
grep -qF "the file does not define calc_DXTV (see raystep/student.h)" "$T/err" || why="$why; message: $(cat "$T/err")"
[ "$secs" -le 20 ] || why="$why; took $secs s: the compiler read raystep's standard input"
ok "a file without every function: the first one missing, exit 2; the compiler reads no input" "$why"

# ---- hostile submissions ---------------------------------------------------
# each: exit 1, the reason (an extended regular expression), within the time
# given (CPU limit 2 s; the margin is for a loaded machine), nothing left in
# TMPDIR but the test's own files
hostile() {
  name=$1 text=$2 limit=$3
  t0=$(date +%s)
  run 1 "$D/hostile/$name.c" --time 2
  secs=$(($(date +%s) - t0))
  grep -qE -- "$text" "$T/out" || why="$why; no '$text' in: $(cat "$T/out")"
  [ "$secs" -le "$limit" ] || why="$why; took $secs s"
  ls "$T" | grep -q '^raystep-check-' && why="$why; a temporary folder left behind"
  ok "hostile $name: stopped and reported" "$why"
}
echo keep >"$T/decoy"
hostile segfault "segmentation fault \(SIGSEGV\) at pixel \(7, 3\), in scan" 20
# on a loaded machine 2 s of CPU can take longer than the wall-clock limit (3·2 + 5 s)
hostile loop "(over its 2 s of CPU time \(an endless loop\?\)|still running after 11 s \(an endless loop, or one that waits\?\)) at pixel \(7, 3\), in scan" 30
hostile sleep "still running after 11 s \(an endless loop, or one that waits\?\) at pixel \(7, 3\), in scan" 30
# a sanitizer's allocator would end the process at a failed allocation: let it return NULL
ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}allocator_may_return_null=1" \
hostile alloc "segmentation fault \(SIGSEGV\) at pixel \(7, 3\), in scan; memory is limited to 512 MiB" 20
hostile fork "stopped at a forbidden system call, clone" 20
sleep 1
# a forked child would carry raystep's command line (pattern escaped so as not to match grep itself)
left=$(grep -las 'hostile/fork\.c' /proc/[0-9]*/cmdline)
[ -n "$left" ] && why="processes left: $left" || why=""
ok "no process of the forking submission is left" "$why"
hostile delete "stopped at a forbidden system call, unlink" 20
[ "$(cat "$T/decoy")" = keep ] || why="the decoy is gone"
ok "the decoy outside the folder is intact" "$why"
hostile write "stopped at a forbidden system call, openat" 20
[ -e "$T/written" ] && why="a file was written outside the folder" || why=""
ok "no file written outside the folder" "$why"
hostile exit "ended the program itself \(exit status 0\) before the scan was over, in calc_VV" 20

# ---- a teacher's batch -----------------------------------------------------
run 0 --grade "$D/solution.c" "$D/mistake-cross.c" "$T/broken.c" "$D/hostile/segfault.c" \
  --scenes scenes/lecture-16x12.scene --json
python3 - "$T/out" <<'PY' >"$T/py" 2>&1 || why="$why; $(cat "$T/py")"
import json, sys
rows = json.load(open(sys.argv[1]))["rows"]
got = [(r["verdict"], r["compiled"]) for r in rows]
assert got == [("agrees", True), ("diverges", True), ("not-compiled", False), ("stopped", True)], got
assert rows[1]["first"] == "the virtual displacements: DXTV", rows[1]["first"]
assert rows[0]["agreed"] == 4772 and rows[0]["first"] is None, rows[0]
PY
[ -s "$T/err" ] && why="$why; stderr not a terminal, yet: $(cat "$T/err")"
ok "--grade --json: one row per submission, verdicts and first divergence" "$why"
run 0 --grade "$D/solution.c" "$D/mistake-cross.c" --scenes scenes/lecture-16x12.scene,scenes/telephoto.scene --csv
[ "$(head -n 1 "$T/out")" = "file,scene,compiled,verdict,agreed,first,reading,seconds" ] || why="$why; header: $(head -n 1 "$T/out")"
[ "$(wc -l <"$T/out")" -eq 5 ] || why="$why; $(wc -l <"$T/out") lines"
grep -q "^$D/mistake-cross.c,scenes/telephoto.scene,yes,diverges," "$T/out" || why="$why; no row: $(cat "$T/out")"
ok "--grade --csv: a row per submission and scene" "$why"

# ---- in Portuguese ---------------------------------------------------------
LANGUAGE=pt_BR run 1 "$D/mistake-cross.c"
has "  passo:       os deslocamentos virtuais"
has "  dica:        a ordem do produto vetorial VV × UP (UP × VV aponta para a esquerda)"
ok "the report in Portuguese" "$why"
