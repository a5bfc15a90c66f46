#!/bin/sh
# tests/run-one.sh — runs one item of the test run (tests/run.sh): a test
# program or script, or several separated by ':' that must not run beside
# each other (the ones that start an X server). For each it writes
# $LOG/NAME.result ("passed failed") and prints one line, with the failures'
# lines from its log below it, in a single write so that the lines of items
# running side by side do not mix.
#
# Criterion programs report "Synthesis: Tested: T | Passing: P | Failing: F |
# Crashing: C"; scripts print TAP lines ("ok ..." / "not ok ..."). A program
# that dies without a synthesis line counts as one failure.
log=${LOG:?}
echo "$1" | tr ':' '\n' | while read -r t; do
  name=$(echo "$t" | sed -E 's|.*/prec/([a-z]+)/tests/(.*)|\2-\1|; s|.*/tests/||; s|^tests/||')
  base="$log/$(echo "$name" | tr '/' '_')"
  t0=$(date +%s)
  case "$t" in
    *.sh) sh "$t" >"$base.log" 2>&1 ;;
    *) "$t" --jobs=2 >"$base.log" 2>&1 ;;
  esac
  secs=$(($(date +%s) - t0))
  syn=$(grep 'Synthesis:' "$base.log" | tail -n 1)
  if [ -n "$syn" ]; then
    p=$(echo "$syn" | sed -n 's/.*Passing: \([0-9]*\).*/\1/p')
    f=$(echo "$syn" | sed -n 's/.*Failing: \([0-9]*\).*/\1/p')
    c=$(echo "$syn" | sed -n 's/.*Crashing: \([0-9]*\).*/\1/p')
    f=$((f + c))
  else
    p=$(grep -c '^ok ' "$base.log"); f=$(grep -c '^not ok ' "$base.log")
    [ "$p" -eq 0 ] && [ "$f" -eq 0 ] && f=1
  fi
  echo "$p $f" >"$base.result"
  if [ "$f" -gt 0 ]; then
    { echo "FAIL $name: $p passed, $f failed, $secs s (log: $base.log)"
      grep -E '\[(FAIL|----)\]|^not ok|ERROR|runtime error|AddressSanitizer' "$base.log" | head -n 40
    } >"$base.line"
  else
    echo "ok   $name: $p passed, $secs s" >"$base.line"
  fi
  cat "$base.line"
done
