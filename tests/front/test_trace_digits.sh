#!/bin/sh
# tests/front/test_trace_digits.sh — `raystep trace` in long double and quad
# writes the same bytes as it did when the command was compiled in each
# precision: every digit of the JSON's numbers (21 in long, 36 in quad), the
# readable form's six digits with Portuguese's decimal comma, the records of
# a quadric, a torus and a refraction's secondary rays. Prints TAP lines.
#
# The fixtures in tests/front/trace/ are the program's own output, saved
# before the trace's numbers moved behind the core's door: the move must
# change no byte, so the test compares with cmp, and a fixture stands in
# for values worked out independently here only because what it guards is
# that sameness (tests/app/test_precision.sh checks the digits' count and
# their agreement with double's). The trace now ends with the pixel's ray
# tree (docs/effects.md, "Why this colour"; a JSON's "tree" and
# "colour_sum"): the fixtures end with it too, and what comes before it is
# what they held before. Each line of tests/front/trace/cases is
# FIXTURE ARGS...; to regenerate after a change meant to change the trace:
#   while read -r f a; do build/raystep trace $a >tests/front/trace/$f; done <tests/front/trace/cases
BIN=${RAYSTEP:-build/raystep}
TAP_NAME=trace-digits . tests/tap.sh # $T, n and check

same() { # same FIXTURE ARGS...: the trace of ARGS is the fixture, byte for byte
  f=$1; shift
  "$BIN" trace "$@" >"$T/out" || return 1
  cmp "$T/out" "tests/front/trace/$f"
}
while read -r f args; do
  # shellcheck disable=SC2086 # the arguments are words
  check "trace $args: as tests/front/trace/$f" same "$f" $args
done <tests/front/trace/cases
