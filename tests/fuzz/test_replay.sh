#!/bin/sh
# tests/fuzz/test_replay.sh — every fuzz target, built with the test build's
# compiler (gcc; with the sanitizers under SAN=1), replays its saved corpus
# (tests/fuzz/TARGET/) and every input that ever made it fail
# (tests/fuzz/crashes/TARGET/): one TAP line per target and per set.
B=${BUILD:-build}/tests/fuzz
# Under SAN=1, the window libraries' lifetime caches are not leaks (tests/lsan.supp).
LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$(pwd)/tests/lsan.supp:print_suppressions=0}
export LSAN_OPTIONS
n=0
for t in scene options cli lesson state; do
  for set in "tests/fuzz/$t" "tests/fuzz/crashes/$t"; do
    files=$(find "$set" -type f 2>/dev/null | sort)
    [ -z "$files" ] && continue
    n=$((n + 1)); count=$(echo "$files" | wc -l)
    # shellcheck disable=SC2086 # one argument per file; the names have no spaces
    if "$B/fuzz-$t" $files >"$B/replay-$t.log" 2>&1 &&
       [ "$(grep -c '^ok ' "$B/replay-$t.log")" -eq "$count" ]; then
      echo "ok $n - $t: $count inputs of $set replayed"
    else
      echo "not ok $n - $t: $set (log: $B/replay-$t.log)"
      grep -E '^not ok|check failed|runtime error|ERROR' "$B/replay-$t.log" | head -n 5
    fi
  done
done
