#!/bin/sh
# tests/front/test_bench.sh — `raystep bench` from the outside: the JSON
# object's keys and their consistency (never their speed: speed is measured by
# `make bench`, not asserted here), the readable layout, --screen, and bad
# options that fail with a message. Prints TAP lines.
BIN=${RAYSTEP:-build/raystep}
SCENE=scenes/lecture-16x12.scene
TAP_NAME=bench-cli . tests/tap.sh # $T, n and check (one TAP line a command)
json_ok() { # one object, the contract's keys, 3 frames on 2 threads, one frame's rays
  "$BIN" bench "$SCENE" --frames 3 --threads 2 --json >"$T/j" || return 1
  python3 - "$T/j" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
for k in ("median_ms", "min_ms", "threads", "frames", "mrays_per_s", "mrays_per_s_by_kind"):
    assert k in j, k
assert j["threads"] == 2 and j["frames"] == 3, j
assert 0 < j["min_ms"] <= j["median_ms"], j
assert j["rays_per_frame"]["primary"] == 16 * 12, j
assert j["Tx"] == 16 and j["Ty"] == 12 and "one_thread" not in j
k = j["mrays_per_s_by_kind"]
assert abs(k["primary"] + k["shadow"] + k["reflection"] + k["refraction"] - j["mrays_per_s"]) < 1e-9 * j["mrays_per_s"] + 1e-12
assert j["ray_sphere_tests_per_s"] > 0, "a flat scene without a hierarchy counts its tests"
PY
}
both_runs() { # without --threads: every core, then one thread, in one object
  "$BIN" bench "$SCENE" --frames 2 --json >"$T/j" || return 1
  python3 -c "import json,sys; j=json.load(open('$T/j')); assert j['one_thread']['threads']==1 and j['threads']>=1, j" 
}
screen() { # --screen replaces the scene's Tx × Ty, and shading casts shadow rays
  "$BIN" bench scenes/shadows.scene --frames 2 --threads 1 --screen 40x30 --json >"$T/j" || return 1
  python3 -c "import json; j=json.load(open('$T/j')); assert j['Tx']==40 and j['Ty']==30 and j['rays_per_frame']['primary']==1200 and j['rays_per_frame']['shadow']>0, j"
}
text() {
  "$BIN" bench "$SCENE" --frames 2 --threads 1 >"$T/t" || return 1
  grep -q "^bench: $SCENE, 16×12, 4 objects" "$T/t" && grep -q "1 thread .*median .* ms .*Mrays/s" "$T/t"
}
refuses() { # refuses WANT ARGS...: exit 2 and the message
  want=$1; shift
  "$BIN" bench "$@" >/dev/null 2>"$T/err"; st=$?
  [ "$st" -eq 2 ] || { echo "exit status $st, not 2"; return 1; }
  grep -qF -e "$want" "$T/err" || { echo "message: $(cat "$T/err"), wanted: $want"; return 1; }
}
check "bench --json: the contract's keys, consistent" json_ok
check "bench without --threads: all cores and one thread" both_runs
check "bench --screen: another screen, shadow rays counted" screen
check "bench: the readable layout" text
check "bench --frames 0 is refused" refuses "--frames needs a whole number" "$SCENE" --frames 0
check "bench --threads x is refused" refuses "--threads needs a whole number" "$SCENE" --threads x
check "bench --screen 0x5 is refused" refuses "--screen needs TxxTy" "$SCENE" --screen 0x5
check "bench without a scene is refused" refuses "no scene given"
check "bench of a missing scene names it" refuses "nope.scene" nope.scene
check "render --threads 0 is refused" sh -c "! '$BIN' render '$SCENE' -o '$T/x.png' --threads 0 2>'$T/e' && grep -q 'threads needs' '$T/e' && [ ! -e '$T/x.png' ]"
check "render --threads 3 writes the one-thread picture" sh -c "'$BIN' render scenes/shadows.scene -o '$T/a.png' --threads 3 && '$BIN' render scenes/shadows.scene -o '$T/b.png' --threads 1 && cmp '$T/a.png' '$T/b.png'"
