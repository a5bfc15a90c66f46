# tests/tap.sh — sourced by the shell tests that print TAP lines: a folder of
# their own, $T, removed when the script ends, a counter n, and
#   check DESCRIPTION COMMAND...
# which runs the command, prints "ok N - DESCRIPTION" or "not ok ...", and
# on failure what the command printed, as TAP comments.
T=$(mktemp -d "/tmp/rs-${TAP_NAME:-test}-XXXXXX")
trap 'rm -rf "$T"' EXIT
n=0
check() {
  d=$1; shift
  n=$((n + 1))
  if "$@" >"$T/log" 2>&1; then echo "ok $n - $d"; else echo "not ok $n - $d"; sed 's/^/# /' "$T/log"; fi
}
