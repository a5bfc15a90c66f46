#!/bin/sh
# tests/run.sh — runs every test program given and every tests/*/test_*.sh
# script, as many at once as there are cores (tests/run-one.sh runs each and
# says how it went, with the seconds it took), then prints one closing line
# for the whole run: "N passed, N failed".
#
# The scripts that start an X server (xvfb-run -a) run one after another, as
# one item: two of them starting at the same moment could pick the same
# display number.
passed=0; failed=0
# Libraries below the window keep caches for the life of the process; in a
# sanitizer build these are not raystep's leaks (see tests/lsan.supp).
export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$(pwd)/tests/lsan.supp:print_suppressions=0}"
LOG=${BUILD:-build}/test-logs; export LOG
mkdir -p "$LOG"
scripts=$(ls tests/*/test_*.sh 2>/dev/null)
x11=$(for t in $scripts; do grep -q 'xvfb-run' "$t" && echo "$t"; done | tr '\n' ':' | sed 's/:$//')
items=$(printf '%s\n' "$@"; for t in $scripts; do grep -q 'xvfb-run' "$t" || echo "$t"; done)
names() { echo "$1" | tr ':' '\n' | sed -E 's|.*/prec/([a-z]+)/tests/(.*)|\2-\1|; s|.*/tests/||; s|^tests/||' | tr '/' '_'; }
for i in $items $x11; do for n in $(names "$i"); do rm -f "$LOG/$n.result"; done; done
# The X item first: it is the longest, and the others fill the other cores.
printf '%s\n' $x11 $items | xargs -P "$(nproc 2>/dev/null || echo 2)" -n 1 sh tests/run-one.sh
for i in $items $x11; do
  for n in $(names "$i"); do
    if [ -f "$LOG/$n.result" ]; then
      read -r p f <"$LOG/$n.result"
    else
      echo "FAIL $n: gave no result"; p=0; f=1
    fi
    passed=$((passed + p)); failed=$((failed + f))
  done
done
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
