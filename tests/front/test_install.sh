#!/bin/sh
# tests/front/test_install.sh — raystep installed as a desktop application:
# `make install` into a DESTDIR puts the program, its man page, scenes,
# lessons, translations, desktop entry, icon, AppStream metadata and licence
# in place, each valid for its validator; the installed program finds its
# default scene from any folder; `make deb` builds a package that declares its
# dependencies and holds the same files. Prints TAP lines.
BIN=${RAYSTEP:-build/raystep}
OUT=${BUILD:-build}/test-logs/install
ID=io.github.raystep.raystep
rm -rf "$OUT"; mkdir -p "$OUT"
OUT=$(cd "$OUT" && pwd)
DEST=$OUT/dest
TAP_DIR=$OUT . tests/tap.sh # T = $OUT, n, check, LSAN_OPTIONS, LSAN_X11
for tool in desktop-file-validate appstreamcli dpkg-deb dpkg-shlibdeps xmllint; do
  command -v $tool >/dev/null 2>&1 || { echo "not ok 1 - $tool is not installed (make deps installs it)"; exit 0; }
done

install_it() { make -s --no-print-directory install DESTDIR="$DEST" PREFIX=/usr/local BUILD="${BUILD:-build}"; }
has_files() { # the files a desktop installs, under the prefix $1
  for f in bin/raystep share/man/man1/raystep.1 share/man/pt_BR/man1/raystep.1 \
           share/raystep/scenes/lecture.scene \
           share/raystep/scenes/lecture-16x12.scene share/applications/$ID.desktop \
           share/metainfo/$ID.metainfo.xml share/icons/hicolor/scalable/apps/$ID.svg \
           share/locale/pt_BR/LC_MESSAGES/raystep.mo share/doc/raystep/copyright \
           include/raystep/student.h share/raystep/students/starter.c; do
    [ -f "$1/$f" ] || { echo "missing $1/$f"; return 1; }
  done
  for l in lessons/*.lua; do
    [ -e "$l" ] || continue
    [ -f "$1/share/raystep/$l" ] || { echo "missing lesson $l"; return 1; }
  done
  find "$1" -type f | sed "s|^$1/||" | sort
}
desktop_ok() { out=$(desktop-file-validate "$1" 2>&1); echo "$out"; [ -z "$out" ]; }
appstream_ok() { # valid with no pedantic note, the licence the one LICENSE grants
  out=$(appstreamcli validate --pedantic --no-net "$1" 2>&1); st=$?; echo "$out"
  [ $st -eq 0 ] && ! echo "$out" | grep -q '^[EWIP]:' &&
  grep -q '<metadata_license>CC0-1.0</metadata_license>' "$1" &&
  grep -q '<project_license>MIT</project_license>' "$1" && head -n 1 LICENSE | grep -qx 'MIT License'
}
icon_ok() { xmllint --noout "$1" && { ! command -v rsvg-convert >/dev/null || rsvg-convert -w 64 "$1" -o "$OUT/icon.png"; }; }
runs_from_elsewhere() { # the installed program, from /tmp, opens the installed default scene
  (cd /tmp && SDL_VIDEODRIVER=dummy "$1/bin/raystep" --size 320x240 --actions End --screenshot "$OUT/installed.png") &&
    [ -s "$OUT/installed.png" ]
}
speaks_portuguese() { # the unpacked program finds its catalogue in share/locale beside its bin/
  msg=$(cd /tmp && "$1/bin/raystep" --lang pt render /no-such.scene -o /tmp/no-such.png 2>&1); echo "$msg"
  echo "$msg" | grep -q 'não foi possível ler'
}
checks_a_student() { # the installed check compiles the installed starter with the installed header
  out=$(cd /tmp && "$1/bin/raystep" check "$1/share/raystep/students/starter.c" 2>&1); st=$?; echo "$out"
  [ $st -eq 1 ] && echo "$out" | grep -qx '  quantity:  VV'
}
# The lesson list (I) shows the index beside the lesson played, then the
# installed one: the same picture as with that --index given.
list_shot() { (cd /tmp && SDL_VIDEODRIVER=dummy "$@" --size 320x240 --actions index --screenshot "$shot") && [ -s "$shot" ]; }
lists_beside_the_lesson() { # a course folder of its own, one lesson in its index
  c=$OUT/course; rm -rf "$c"; mkdir -p "$c/lessons" "$c/scenes"
  cp lessons/02-view-vector.lua lessons/03-dxtv-dytv.lua "$c/lessons/" && cp scenes/lecture-16x12.scene "$c/scenes/"
  echo 03-dxtv-dytv.lua >"$c/lessons/index"
  shot=$OUT/list-found.png list_shot "$1/bin/raystep" lesson "$c/lessons/02-view-vector.lua" &&
    shot=$OUT/list-given.png list_shot "$1/bin/raystep" lesson "$c/lessons/02-view-vector.lua" --index "$c/lessons/index" &&
    cmp "$OUT/list-found.png" "$OUT/list-given.png" &&
    shot=$OUT/list-other.png list_shot "$1/bin/raystep" lesson "$c/lessons/02-view-vector.lua" \
      --index "$1/share/raystep/lessons/index" && ! cmp -s "$OUT/list-found.png" "$OUT/list-other.png"
}
lists_the_installed_lessons() { # plain `raystep lesson` from /tmp: the installed index's first lesson and list
  shot=$OUT/plain-found.png list_shot "$1/bin/raystep" lesson &&
    shot=$OUT/plain-given.png list_shot "$1/bin/raystep" lesson --index "$1/share/raystep/lessons/index" &&
    cmp "$OUT/plain-found.png" "$OUT/plain-given.png"
}
build_deb() { make -s --no-print-directory deb BUILD="${BUILD:-build}" && ls "${BUILD:-build}"/raystep_*.deb; }
deb_depends() { # Depends names the libraries the window links and the font it is set in
  dep=$(dpkg-deb -f "${BUILD:-build}"/raystep_*.deb Depends); echo "Depends: $dep"
  for p in libc6 libsdl2-2.0-0 libcairo2 libpango-1.0-0 libpangocairo-1.0-0 libjansson4 fonts-dejavu-core; do
    echo "$dep" | grep -q "$p" || { echo "no $p"; return 1; }
  done
}
deb_files() { # the package unpacked in a clean folder holds the same tree under /usr, and runs
  rm -rf "$OUT/deb"; dpkg-deb -x "${BUILD:-build}"/raystep_*.deb "$OUT/deb" && has_files "$OUT/deb/usr" &&
    runs_from_elsewhere "$OUT/deb/usr"
}

check "make install into a DESTDIR" install_it
check "it installs the program, man page, scenes, lessons, translation, desktop entry, icon and metainfo" has_files "$DEST/usr/local"
check "the desktop entry is valid for desktop-file-validate, with no hint" desktop_ok "$DEST/usr/local/share/applications/$ID.desktop"
check "the AppStream metadata is valid for appstreamcli --pedantic and declares its licences" appstream_ok "$DEST/usr/local/share/metainfo/$ID.metainfo.xml"
check "the icon is a well-formed SVG that renders" icon_ok "$DEST/usr/local/share/icons/hicolor/scalable/apps/$ID.svg"
check "the installed program finds its default scene from another folder" runs_from_elsewhere "$DEST/usr/local"
check "the installed raystep check compiles the starter file against the installed header" checks_a_student "$DEST/usr/local"
check "the installed lesson window lists the index beside the lesson it plays" lists_beside_the_lesson "$DEST/usr/local"
check "plain raystep lesson, from another folder, plays and lists the installed lessons" lists_the_installed_lessons "$DEST/usr/local"
check "make deb builds a Debian package" build_deb
check "the package declares its dependencies" deb_depends
check "the package holds every file, and runs from where it unpacks" deb_files
check "the unpacked package speaks Portuguese, its catalogue found beside it" speaks_portuguese "$OUT/deb/usr"
