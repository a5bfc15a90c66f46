#!/bin/sh
# tests/po/test_catalogue.sh — the message catalogues are complete: every
# message in the sources (extracted afresh, as `make pot` does) has a
# Portuguese translation that is neither missing nor fuzzy, po/raystep.pot
# is current and names only files that exist, and each catalogue compiles
# with msgfmt's format checks.
# TAP output. Needs gettext (xgettext, msgmerge, msgfmt).
XGETTEXT=${XGETTEXT:-xgettext --from-code=UTF-8 --language=C --add-comments=TRANSLATORS: --add-location=file --no-wrap -k_ -kN_ -kRS_TR:2 -kRS_NTR:2,3 -krs_ntr:1,2 -kRS_C_:1c,2 -krs_error_set:6 -krs_error_setv:6 -krs_parse_fail:4 -kbad:4 -kwarn:4 -krs_report:1}
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
n=0
ok() { n=$((n + 1)); echo "ok $n - $1"; }
no() { n=$((n + 1)); echo "not ok $n - $1"; }

# shellcheck disable=SC2086
$XGETTEXT -o "$tmp/fresh.pot" $(ls src/*/*.[ch] src/*/*/*.[ch] | sort) || { no "xgettext runs"; exit 0; }
ids() { msgcat --no-wrap --sort-output "$1" 2>/dev/null | grep -E '^(msgctxt|msgid) ' | grep -v '^msgid ""$'; }
if [ "$(ids "$tmp/fresh.pot")" = "$(ids po/raystep.pot)" ]; then
  ok "po/raystep.pot lists every message of the sources"
else
  no "po/raystep.pot is stale: run make pot (then msgmerge -U po/pt_BR.po po/raystep.pot)"
  diff "$tmp/fresh.pot" po/raystep.pot | grep '^[<>] msgid' | head -n 20
fi

# Locations name the file only (--add-location=file): a line number would
# change with every edit above a message and make every merge conflict.
lined=$(grep -l '^#:.*:[0-9]' po/raystep.pot po/*.po)
if [ -z "$lined" ]; then ok "the catalogues' #: comments name files, not lines"
else no "line numbers in #: comments of $lined: run make pot, then msgmerge -U"; fi

# Every file a #: comment names exists: a catalogue that still names a file
# since split or renamed was not regenerated with the sources.
gone=$(grep -h '^#: ' po/raystep.pot po/*.po | cut -c4- | tr ' ' '\n' | sort -u |
  while read -r f; do [ -n "$f" ] && [ ! -f "$f" ] && echo "$f"; done)
if [ -z "$gone" ]; then ok "the catalogues' #: comments name files that exist"
else no "#: comments name files that do not exist: $(echo $gone): run make pot, then msgmerge -U"; fi

for po in po/*.po; do
  lang=$(basename "$po" .po)
  # Against the fresh extraction: a message added to the code and not yet to
  # the catalogue counts as untranslated; no fuzzy matching may fill it in.
  msgmerge --quiet --no-fuzzy-matching --no-wrap -o "$tmp/$lang.po" "$po" "$tmp/fresh.pot"
  stats=$(LC_ALL=C msgfmt -c --statistics -o /dev/null "$tmp/$lang.po" 2>&1)
  if [ $? -ne 0 ]; then no "$lang: msgfmt -c accepts the catalogue"; echo "# $stats"; continue; fi
  ok "$lang: msgfmt -c accepts the catalogue ($stats)"
  untranslated=$(msgattrib --untranslated --no-obsolete "$tmp/$lang.po" | grep -c '^msgid ' )
  fuzzy=$(msgattrib --only-fuzzy --no-obsolete "$tmp/$lang.po" | grep -c '^msgid ')
  # msgattrib prints the header entry too when there is anything to print.
  [ "$untranslated" -gt 0 ] && untranslated=$((untranslated - 1))
  [ "$fuzzy" -gt 0 ] && fuzzy=$((fuzzy - 1))
  if [ "$untranslated" -eq 0 ]; then ok "$lang: every message is translated"
  else
    no "$lang: $untranslated messages have no translation"
    msgattrib --untranslated --no-obsolete "$tmp/$lang.po" | grep '^msgid ' | tail -n +2 | head -n 20
  fi
  if [ "$fuzzy" -eq 0 ]; then ok "$lang: no translation is fuzzy"
  else
    no "$lang: $fuzzy translations are fuzzy"
    msgattrib --only-fuzzy --no-obsolete "$tmp/$lang.po" | grep '^msgid ' | tail -n +2 | head -n 20
  fi
done
