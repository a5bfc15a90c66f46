# tests/tap.sh — sourced by the shell tests that print TAP lines. It gives
#   T      the test's folder: TAP_DIR if the script names one (kept, to be
#          looked at after the run), else a new folder under /tmp, removed
#          when the script ends;
#   n      the count of TAP lines so far;
#   check DESCRIPTION COMMAND...
#          runs the command, its output in $T/N.log, and prints "ok N -
#          DESCRIPTION" or "not ok ..." with that output as TAP comments;
# and the sanitizers' settings: LSAN_OPTIONS with the suppressions of the
# libraries' lifetime caches (tests/lsan.supp), and LSAN_X11 for runs under
# X11, where SDL opens and closes X's extension libraries itself and what
# they keep is reported after they are unloaded, with no name left to
# suppress it by: those runs check memory errors only (the dummy-driver runs
# and make test-valgrind check leaks).
if [ -n "${TAP_DIR:-}" ]; then
  T=$TAP_DIR; mkdir -p "$T"
else
  T=$(mktemp -d "/tmp/rs-${TAP_NAME:-test}-XXXXXX")
  trap 'rm -rf "$T"' EXIT
fi
LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$(pwd)/tests/lsan.supp:print_suppressions=0}
LSAN_X11="$LSAN_OPTIONS:detect_leaks=0"
export LSAN_OPTIONS LSAN_X11
n=0
check() {
  d=$1; shift
  n=$((n + 1))
  if "$@" >"$T/$n.log" 2>&1; then echo "ok $n - $d"; else echo "not ok $n - $d"; sed 's/^/# /' "$T/$n.log"; fi
}
