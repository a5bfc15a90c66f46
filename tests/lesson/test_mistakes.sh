#!/bin/sh
# tests/lesson/test_mistakes.sh — an author's slips in a lesson fail
# `raystep lesson --check` at the line of the slip, saying what was meant:
# a text without one of the lesson's languages (in every --lang), a misspelt
# key in each of the API's tables, a misspelt function's name, a preset the
# schematic does not have, a scene's path relative to the wrong folder.
# The fixtures are tests/lesson/mistakes/*.lua.
# TAP output.
BIN=${RAYSTEP:-build/raystep}
M=tests/lesson/mistakes
n=0
ok() { n=$((n + 1)); echo "ok $n - $1"; }
no() { n=$((n + 1)); echo "not ok $n - $1"; }
# expect FILE LINE MESSAGE [LANG]: the check fails, status 2, with FILE:LINE: MESSAGE
expect() {
  out=$("$BIN" --lang "${4:-en}" lesson --check "$M/$1" 2>&1 >/dev/null); st=$?
  if [ "$st" = 2 ] && [ "$out" = "$M/$1:$2: $3" ]; then ok "$1 (${4:-en}): $out"
  else no "$1 (${4:-en}, status $st): $out (expected $M/$1:$2: $3)"; fi
}
# The title says en and pt: a say{} without pt, or with pt misspelt, fails
# whichever language the check runs in.
expect missing-language.lua 3 "say: no text in 'pt' (the lesson's languages are en, pt)" en
expect misspelt-language.lua 3 "say: unknown key 'tp' (did you mean 'pt'?)" en
expect missing-language.lua 3 "say: nenhum texto em 'pt' (os idiomas da lição são en, pt)" pt
expect misspelt-language.lua 3 "say: chave desconhecida 'tp' (você quis dizer 'pt'?)" pt
# languages{} declares them when the title is one plain text; the explain
# of a predict{} is a text like the others.
expect declared-languages.lua 5 "predict: no text in 'pt' (the lesson's languages are en, pt)"
# a misspelt key in each table of the API
expect predict-key.lua 11 "predict: unknown key 'revael' (did you mean 'reveal'?)"
expect answer-text-key.lua 3 "predict: unknown key 'answer_txt' (did you mean 'answer_text'?)"
expect view-key.lua 11 "view: unknown key 'highlite' (did you mean 'highlight'?)"
expect view-colour.lua 3 "view: unknown key 'colour' (the keys are preset, highlight, zoom, yaw, pitch, distance, help, hide, show)"
expect effects-key.lua 11 "effects: unknown key 'ambeint' (did you mean 'ambient'?)"
expect reading-key.lua 3 "reading: unknown key 'steping' (did you mean 'stepping'?)"
expect accuracy-key.lua 3 "accuracy: unknown key 'precison' (did you mean 'precision'?)"
expect title-key.lua 2 "title: unknown key 'en_' (did you mean 'en'?)"
# a misspelt function, and one that is nothing like any
expect unknown-name.lua 11 "unknown name 'step_intto' (did you mean 'step_into'?)"
expect unlike-name.lua 2 "unknown name 'teleport_camera' (the lesson API is listed in docs/lessons.md)"
expect bad-preset.lua 3 "view: unknown preset 'sideways' (the presets are behind, side, top)"
expect near-preset.lua 3 "view: unknown preset 'sied' (did you mean 'side'?)"
# a term the record does not have: the ones it has (the stable quadratic's
# inputs P, V, C, r, its f and l, the coefficients, Δ), then what every
# record has (and at a hit its s, X and N)
expect unknown-term.lua 11 "object 0 has no 'discriminant' for this ray; it has P, V, C, r, f, l, a, b, c, Δ, hit, s, X, N, roots, kind"
# a scene's path written from the course's top folder, not the lesson's
expect week-2/wrong-scene.lua 3 "scene: there is no 'scenes/lecture-16x12.scene' in $M/week-2, the lesson's folder, which a scene's path is relative to"
echo "1..$n"
