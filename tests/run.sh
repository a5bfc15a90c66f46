#!/bin/sh
# tests/run.sh — runs every test program and every tests/*/test_*.sh script,
# then prints one closing line for the whole run: "N passed, N failed".
#
# Criterion programs report "Synthesis: Tested: T | Passing: P | Failing: F |
# Crashing: C"; scripts print TAP lines ("ok ..." / "not ok ..."). A program
# that dies without a synthesis line counts as one failure.
passed=0; failed=0
# Libraries below the window keep caches for the life of the process; in a
# sanitizer build these are not raystep's leaks (see tests/lsan.supp).
export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$(pwd)/tests/lsan.supp:print_suppressions=0}"
log=${BUILD:-build}/test-logs; mkdir -p "$log"
for t in "$@" $(ls tests/*/test_*.sh 2>/dev/null); do
  name=$(echo "$t" | sed -E 's|.*/prec/([a-z]+)/tests/(.*)|\2-\1|; s|.*/tests/||; s|^tests/||')
  out="$log/$(echo "$name" | tr '/' '_').log"
  case "$t" in
    *.sh) sh "$t" >"$out" 2>&1 ;;
    *) "$t" --jobs=2 >"$out" 2>&1 ;;
  esac
  syn=$(grep 'Synthesis:' "$out" | tail -n 1)
  if [ -n "$syn" ]; then
    p=$(echo "$syn" | sed -n 's/.*Passing: \([0-9]*\).*/\1/p')
    f=$(echo "$syn" | sed -n 's/.*Failing: \([0-9]*\).*/\1/p')
    c=$(echo "$syn" | sed -n 's/.*Crashing: \([0-9]*\).*/\1/p')
    f=$((f + c))
  else
    p=$(grep -c '^ok ' "$out"); f=$(grep -c '^not ok ' "$out")
    [ "$p" -eq 0 ] && [ "$f" -eq 0 ] && f=1
  fi
  passed=$((passed + p)); failed=$((failed + f))
  if [ "$f" -gt 0 ]; then
    echo "FAIL $name: $p passed, $f failed (log: $out)"
    grep -E '\[(FAIL|----)\]|^not ok|ERROR|runtime error|AddressSanitizer' "$out" | head -n 40
  else
    echo "ok   $name: $p passed"
  fi
done
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
