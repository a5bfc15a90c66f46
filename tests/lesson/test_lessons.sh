#!/bin/sh
# tests/lesson/test_lessons.sh — every lesson passes `raystep lesson --check`
# (each asserts the values it teaches), in English and in Portuguese; every
# lessons/*.lua is listed in lessons/index and has its screenshot in
# docs/lessons/. TAP output.
BIN=${RAYSTEP:-build/raystep}
n=0
ok() { n=$((n + 1)); echo "ok $n - $1"; }
no() { n=$((n + 1)); echo "not ok $n - $1"; }
for f in lessons/*.lua; do
  base=$(basename "$f" .lua)
  for lang in en pt; do
    if out=$("$BIN" --lang $lang lesson --check "$f" 2>&1); then ok "$f ($lang): $out"
    else no "$f ($lang): $out"; fi
  done
  if grep -qx "$base.lua" lessons/index; then ok "$f is in lessons/index"; else no "$f is not in lessons/index"; fi
  if [ -s "docs/lessons/$base.png" ]; then ok "$f has docs/lessons/$base.png"; else no "$f has no screenshot docs/lessons/$base.png"; fi
done
# precision() names the build --precision chose; a bad one is refused.
P=tests/lesson/fixtures/precision.lua
if out=$("$BIN" lesson --check $P --precision float 2>&1); then ok "lesson --check ... --precision float runs in float: $out"
else no "lesson --check ... --precision float: $out"; fi
out=$("$BIN" lesson --check $P --precision double 2>&1)
case "$out" in "$P:1: runs in double") ok "with --precision double it runs in double: $out" ;;
  *) no "with --precision double: $out" ;; esac
# Without it, in the program's default: double, or what `make test PREC=...` built.
DEFAULT=${PREC:-double}
out=$("$BIN" lesson --check $P 2>&1)
case "$DEFAULT:$out" in "float:$P: 1 steps, 0 slides: every expectation holds" | "$DEFAULT:$P:1: runs in $DEFAULT")
  ok "without --precision it runs in $DEFAULT: $out" ;;
  *) no "without --precision (the default is $DEFAULT): $out" ;; esac
if "$BIN" lesson --check $P --precision half >/dev/null 2>&1; then no "--precision half is accepted"
else ok "--precision half is refused"; fi
# expect()'s tolerance: an expectation written to double's digits holds in
# every precision, one off by more than 64ε does not (docs/lessons.md).
T=tests/lesson/fixtures/tolerance.lua
for p in float double long quad; do
  out=$("$BIN" lesson --check $T --precision $p 2>&1); st=$?
  case "$st:$out" in "2:$T:13: expected DXTV.x = 0.92848669"*) ok "in $p the first expectation holds, the second fails: $out" ;;
    *) no "in $p (status $st): $out" ;; esac
done
