# raystep — the ray-casting lecture as a step-by-step visual debugger.
#
# Targets: all (default) run test bench install uninstall deb clean check-layers deps pot
#          fuzz fuzz-save
# Settings come first; every library is found with pkg-config; missing Debian
# packages are installed by `make deps`, which every other target runs first:
# each rule that compiles has deps as an order-only prerequisite, so that
# `make -j2` never starts a compiler before the packages are in.

# ---- settings ---------------------------------------------------------------
# As many compilers at once as there are cores, unless -j is given.
ifeq ($(filter -j%,$(MAKEFLAGS)),)
MAKEFLAGS += -j$(shell nproc 2>/dev/null || echo 2)
endif
CC       ?= cc
LD       ?= ld
NM       ?= nm
OBJCOPY  ?= objcopy
PREFIX   ?= /usr/local
DESTDIR  ?=
SAN      ?=            # SAN=1: AddressSanitizer + UndefinedBehaviorSanitizer build
TSAN     ?=            # TSAN=1: ThreadSanitizer build (the render threads, the window's worker)
PREC     ?= double     # the precision of `real` in the libraries the tests link: float double long quad
VERSION  := 0.1.0
# The desktop entry's, the icon's and the AppStream id (files in data/).
APP_ID   := io.github.raystep.raystep
SCENE    ?= scenes/lecture.scene

# Debian packages: libraries to build with, then tools the tests use.
DEB_BUILD := pkg-config libsdl2-dev libcairo2-dev libpango1.0-dev liblua5.4-dev \
             libjansson-dev libcriterion-dev fonts-dejavu-core gettext
DEB_TEST  := valgrind xvfb xauth poppler-utils librsvg2-bin imagemagick libxml2-utils \
             desktop-file-utils appstream dpkg-dev povray python3 time groff-base
# Only for `make fuzz`: libFuzzer comes with clang.
DEB_FUZZ  := clang-14 libclang-rt-14-dev
PKGS      := sdl2 cairo pangocairo lua5.4 jansson

WARN     := -Wall -Wextra -Wpedantic -Wshadow -Wstrict-prototypes
CFLAGS   ?= -O2 -g
# Reproducible arithmetic (docs/accuracy.md): every operation rounds as C says,
# no contraction of a·b + c into an fma the source did not write, and never
# -ffast-math. The compilers' defaults differ (GCC: off in ISO C mode, Clang:
# on), so it is set here.
FPFLAGS  := -ffp-contract=off -fno-fast-math
# The packet lanes vectorise only without errno and traps; no value changes (src/core/packet.h).
# Their loops are short and of one length (RS_PW): -O3 unrolls them whole (docs/performance.md),
# but in the sanitizers' builds, which check rather than time and would compile them 3 times slower.
PACKET_OPT := -O3
%/src/core/packet_hit.o %/src/core/packet_shade.o %/src/core/packet_pack.o: FPFLAGS += -fno-math-errno -fno-trapping-math $(PACKET_OPT)
ifeq ($(strip $(SAN)),1)
PACKET_OPT :=
BUILD    := build-san
CFLAGS   += -O1 -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined
LDFLAGS  += -fsanitize=address,undefined
else ifeq ($(strip $(TSAN)),1)
PACKET_OPT :=
BUILD    := build-tsan
# No target_clones (accel.h): their ifunc resolvers run while the program is
# being loaded, before ThreadSanitizer's runtime is up, and crash in its hooks.
CFLAGS   += -O1 -fsanitize=thread -fno-omit-frame-pointer -DRS_NO_CLONES
LDFLAGS  += -fsanitize=thread
else
BUILD    := build
endif
PREC_float  := -DRS_REAL_FLOAT
PREC_double :=
PREC_long   := -DRS_REAL_LONG
PREC_quad   := -DRS_REAL_QUAD
ifneq ($(strip $(PREC)),double)
BUILD    := $(BUILD)-$(strip $(PREC))
endif
ifeq ($(strip $(PREC)),quad)
LIBQUAD  := -lquadmath
endif
# TSAN=1: the C11 thread calls go through the POSIX ones ThreadSanitizer
# intercepts (tests/tsan/threads.c, linked into the program and put into
# every core library).
ifeq ($(strip $(TSAN)),1)
TSAN_WRAP := thrd_create thrd_join thrd_detach call_once mtx_init mtx_lock mtx_trylock mtx_unlock mtx_destroy \
             cnd_init cnd_signal cnd_broadcast cnd_wait cnd_timedwait cnd_destroy
LDFLAGS  += $(TSAN_WRAP:%=-Wl,--wrap=%)
TSAN_OBJ := $(BUILD)/tests/tsan/threads.o
endif
BASE_CFLAGS = -std=c11 -D_POSIX_C_SOURCE=200809L $(WARN) $(CFLAGS) $(FPFLAGS) -MMD -MP -Isrc \
             -DRS_VERSION='"$(VERSION)"' -DRS_DATADIR='"$(PREFIX)/share/raystep"' \
             -DRS_LOCALEDIR='"$(PREFIX)/share/locale"'
ALL_CFLAGS = $(BASE_CFLAGS) $(PREC_$(strip $(PREC)))
PC_CFLAGS  = $(shell pkg-config --cflags $(PKGS) 2>/dev/null)
PC_LIBS    = $(shell pkg-config --libs $(PKGS) 2>/dev/null)
CR_CFLAGS  = $(shell pkg-config --cflags criterion 2>/dev/null)
CR_LIBS    = $(shell pkg-config --libs criterion 2>/dev/null)

# ---- sources ----------------------------------------------------------------
CORE_SRC  := $(wildcard src/core/*.c)
BASE_SRC  := $(wildcard src/base/*.c)
DRAW_SRC  := $(wildcard src/draw/*.c)
APP_SRC   := $(wildcard src/app/*.c)
LESSON_SRC := $(wildcard src/lesson/*.c)
FRONT_SRC := $(wildcard src/front/*.c)
CORE_OBJ  := $(CORE_SRC:%.c=$(BUILD)/%.o)
UI_OBJ    := $(BASE_SRC:%.c=$(BUILD)/%.o) $(DRAW_SRC:%.c=$(BUILD)/%.o) $(APP_SRC:%.c=$(BUILD)/%.o) $(LESSON_SRC:%.c=$(BUILD)/%.o)
FRONT_OBJ := $(FRONT_SRC:%.c=$(BUILD)/%.o)
TEST_SRC  := $(filter-out tests/core/test_hard.c,$(wildcard tests/*/test_*.c))
TEST_BIN  := $(TEST_SRC:%.c=$(BUILD)/%)
# Every precision, whatever PREC is: the core and the hard-case suite are
# built once per precision (build/prec/P/), so `make test` runs the suite in
# float, double, long double and quad.
PRECS     := float double long quad
HARD_BIN  := $(foreach P,$(PRECS),$(BUILD)/prec/$(P)/tests/core/test_hard) \
             $(BUILD)/prec/float/tests/core/test_packet
BENCH_SRC := $(wildcard tests/*/bench_*.c)
BENCH_BIN := $(BENCH_SRC:%.c=$(BUILD)/%)
BIN       := $(BUILD)/raystep
# Fuzz targets (tests/fuzz/fuzz_NAME.c): gcc-built replays of their saved
# inputs run in `make test`; `make fuzz` builds them with libFuzzer (FUZZER=1).
FUZZ_TARGETS := scene options cli lesson
FUZZ_BIN  := $(FUZZ_TARGETS:%=$(BUILD)/tests/fuzz/fuzz-%)
FUZZ_SECONDS ?= 60
FUZZ_CC   ?= clang-14
# Message catalogues: one po/LL.po per language, compiled where the program
# finds them from the build tree (build/locale, beside build/raystep).
PO_SRC    := $(wildcard po/*.po)
MO        := $(PO_SRC:po/%.po=$(BUILD)/locale/%/LC_MESSAGES/raystep.mo)
# xgettext keywords: _ and N_, the view's RS_TR (RS_NTR with a count), a
# message with a context, and the functions whose format argument is a message.
XGETTEXT_KEYS := -k_ -kN_ -kRS_TR:2 -kRS_NTR:2,3 -krs_ntr:1,2 -kRS_C_:1c,2 -krs_error_set:6 -krs_error_setv:6 \
                 -krs_parse_fail:4 -kbad:4 -kwarn:4 -krs_report:1
XGETTEXT  := xgettext --from-code=UTF-8 --language=C --add-comments=TRANSLATORS: --add-location=file \
             --package-name=raystep --package-version=$(VERSION) --sort-by-file \
             --no-wrap $(XGETTEXT_KEYS)

.PHONY: test-valgrind all run test bench install uninstall deb clean check-layers deps pot fuzz fuzz-save
all: deps $(BIN) $(MO)

# ---- set-up -----------------------------------------------------------------
# Installs what is missing, with apt-get as root or through sudo; elsewhere it
# names the packages and stops.
deps:
	@missing=""; for p in $(DEB_BUILD) $(DEB_TEST) $(DEB_EXTRA); do \
	  dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q 'ok installed' || missing="$$missing $$p"; \
	done; \
	if [ -n "$$missing" ]; then \
	  if ! command -v apt-get >/dev/null 2>&1; then \
	    echo "raystep: missing packages:$$missing"; \
	    echo "raystep: this system has no apt-get; install SDL2, cairo, pango, Lua 5.4, jansson, Criterion and pkg-config by hand"; exit 1; \
	  fi; \
	  if [ "$$(id -u)" = 0 ]; then SUDO=""; \
	  elif command -v sudo >/dev/null 2>&1; then SUDO="sudo"; \
	  else echo "raystep: missing packages:$$missing; run as root: apt-get install$$missing"; exit 1; fi; \
	  echo "raystep: installing$$missing"; \
	  $$SUDO apt-get update -qq && \
	  DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -qq --no-install-recommends $$missing >/dev/null || \
	  { echo "raystep: apt-get install$$missing failed"; exit 1; }; \
	fi

# ---- build ------------------------------------------------------------------
$(BUILD)/src/core/%.o: src/core/%.c | deps
	@mkdir -p $(@D)
	$(CC) $(ALL_CFLAGS) -c $< -o $@

$(BUILD)/src/%.o: src/%.c | deps
	@mkdir -p $(@D)
	$(CC) $(ALL_CFLAGS) $(PC_CFLAGS) -c $< -o $@

$(BUILD)/libraystep-core.a: $(CORE_OBJ) $(TSAN_OBJ)
	$(AR) rcs $@ $^

$(BUILD)/tests/tsan/threads.o: tests/tsan/threads.c | deps
	@mkdir -p $(@D)
	$(CC) $(ALL_CFLAGS) -c $< -o $@

$(BUILD)/libraystep-ui.a: $(UI_OBJ)
	@mkdir -p $(@D)
	$(AR) rcs $@ $^

# ---- one binary, every precision -----------------------------------------------
# Everything but src/one/main.c is compiled once per precision P (build/prec/P/,
# or the objects above for P = PREC), partially linked into one object, and
# every global symbol that object defines is renamed P_name (objcopy
# --redefine-syms, the list from nm), so the four builds link side by side
# with no second copy of any source. src/one/main.c picks one by --precision.
ALLP_SRC  := $(CORE_SRC) $(BASE_SRC) $(DRAW_SRC) $(APP_SRC) $(LESSON_SRC) $(FRONT_SRC)
prec_objs  = $(if $(filter $(1),$(strip $(PREC))),$(ALLP_SRC:%.c=$(BUILD)/%.o),$(ALLP_SRC:%.c=$(BUILD)/prec/$(1)/%.o))
PREC_PARTS := $(foreach P,$(PRECS),$(BUILD)/prec/$(P)/raystep-$(P).o)
ONE_OBJ   := $(BUILD)/src/one/main.o
PREC_DEFAULT_float  := RS_PREC_FLOAT
PREC_DEFAULT_double := RS_PREC_DOUBLE
PREC_DEFAULT_long   := RS_PREC_LONG
PREC_DEFAULT_quad   := RS_PREC_QUAD

define PREC_PROGRAM
$(BUILD)/prec/$(1)/src/%.o: src/%.c | deps
	@mkdir -p $$(@D)
	$$(CC) $$(BASE_CFLAGS) $$(PREC_$(1)) $$(PC_CFLAGS) -c $$< -o $$@

$(BUILD)/prec/$(1)/raystep-$(1).o: $(call prec_objs,$(1))
	@mkdir -p $$(@D)
	$$(LD) -r -o $$@.all $$^
	$$(NM) -g --defined-only $$@.all | awk '{ print $$$$3 " $(1)_" $$$$3 }' >$$@.map
	$$(OBJCOPY) --redefine-syms=$$@.map $$@.all $$@
	@rm -f $$@.all
endef
$(foreach P,$(PRECS),$(eval $(call PREC_PROGRAM,$(P))))

$(ONE_OBJ): src/one/main.c | deps
	@mkdir -p $(@D)
	$(CC) $(BASE_CFLAGS) -DRS_DEFAULT_PRECISION=$(PREC_DEFAULT_$(strip $(PREC))) -c $< -o $@

$(BIN): $(ONE_OBJ) $(PREC_PARTS) $(TSAN_OBJ)
	$(CC) $(LDFLAGS) -o $@ $(ONE_OBJ) $(PREC_PARTS) $(TSAN_OBJ) $(PC_LIBS) -lquadmath -lm

# Tests mirror src/: tests/core/ links the core alone, tests/draw and others the UI too.
$(BUILD)/tests/core/%: tests/core/%.c $(BUILD)/libraystep-core.a | deps
	@mkdir -p $(@D)
	$(CC) $(ALL_CFLAGS) $(CR_CFLAGS) -Itests $< -o $@ $(LDFLAGS) $(BUILD)/libraystep-core.a $(CR_LIBS) $(LIBQUAD) -lm

$(BUILD)/tests/%: tests/%.c $(BUILD)/libraystep-ui.a $(BUILD)/libraystep-core.a | deps
	@mkdir -p $(@D)
	$(CC) $(ALL_CFLAGS) $(PC_CFLAGS) $(CR_CFLAGS) -Itests $< -o $@ $(LDFLAGS) \
	  $(BUILD)/libraystep-ui.a $(BUILD)/libraystep-core.a $(PC_LIBS) $(CR_LIBS) $(LIBQUAD) -lm

# The window's reference pictures show double's numbers: whatever PREC is,
# its test draws with double's build, as the binary's tests say --precision double.
ifneq ($(strip $(PREC)),double)
WINDOW_OBJ := $(filter $(BUILD)/prec/double/src/core/% $(BUILD)/prec/double/src/base/% $(BUILD)/prec/double/src/draw/%,$(call prec_objs,double))
$(BUILD)/tests/draw/test_window: tests/draw/test_window.c $(WINDOW_OBJ) | deps
	@mkdir -p $(@D)
	$(CC) $(BASE_CFLAGS) $(PC_CFLAGS) $(CR_CFLAGS) -Itests $< -o $@ $(LDFLAGS) $(WINDOW_OBJ) $(PC_LIBS) $(CR_LIBS) -lm
endif

# The core in precision $(1): objects, library and the hard-case suite; in
# the precision PREC names, the library the other tests link.
prec_core = $(if $(filter $(1),$(strip $(PREC))),$(BUILD)/libraystep-core.a,$(BUILD)/prec/$(1)/libraystep-core.a)
define PREC_RULES
$(BUILD)/prec/$(1)/src/core/%.o: src/core/%.c | deps
	@mkdir -p $$(@D)
	$$(CC) $$(BASE_CFLAGS) $$(PREC_$(1)) -c $$< -o $$@

$(BUILD)/prec/$(1)/libraystep-core.a: $(CORE_SRC:%.c=$(BUILD)/prec/$(1)/%.o) $(TSAN_OBJ)
	$$(AR) rcs $$@ $$^

$(BUILD)/prec/$(1)/tests/core/test_%: tests/core/test_%.c $(call prec_core,$(1))
	@mkdir -p $$(@D)
	$$(CC) $$(BASE_CFLAGS) $$(PREC_$(1)) $$(CR_CFLAGS) -Itests $$< -o $$@ $$(LDFLAGS) \
	  $(call prec_core,$(1)) $$(CR_LIBS) $(if $(filter quad,$(1)),-lquadmath) -lm
endef
$(foreach P,$(PRECS),$(eval $(call PREC_RULES,$(P))))

# A fuzz target with replay.c's main, or with libFuzzer's under FUZZER=1.
ifeq ($(strip $(FUZZER)),1)
FUZZ_MAIN :=
FUZZ_LINK := -fsanitize=fuzzer
else
FUZZ_MAIN := tests/fuzz/replay.c
FUZZ_LINK :=
endif
$(BUILD)/tests/fuzz/fuzz-scene $(BUILD)/tests/fuzz/fuzz-options: $(BUILD)/tests/fuzz/fuzz-%: \
  tests/fuzz/fuzz_%.c $(FUZZ_MAIN) $(BUILD)/libraystep-core.a
	@mkdir -p $(@D)
	$(CC) $(ALL_CFLAGS) -Itests $< $(FUZZ_MAIN) -o $@ $(LDFLAGS) $(FUZZ_LINK) $(BUILD)/libraystep-core.a $(LIBQUAD) -lm

# The command line target runs main() itself, built under another name.
$(BUILD)/tests/fuzz/main.o: src/front/main.c | deps
	@mkdir -p $(@D)
	$(CC) $(ALL_CFLAGS) $(PC_CFLAGS) -c $< -o $@

$(BUILD)/tests/fuzz/fuzz-cli: tests/fuzz/fuzz_cli.c $(FUZZ_MAIN) $(BUILD)/tests/fuzz/main.o \
  $(filter-out %/main.o,$(FRONT_OBJ)) $(BUILD)/libraystep-ui.a $(BUILD)/libraystep-core.a
	$(CC) $(ALL_CFLAGS) $(PC_CFLAGS) -Itests $< $(FUZZ_MAIN) -o $@ $(LDFLAGS) $(FUZZ_LINK) \
	  $(BUILD)/tests/fuzz/main.o $(filter-out %/main.o,$(FRONT_OBJ)) \
	  $(BUILD)/libraystep-ui.a $(BUILD)/libraystep-core.a $(PC_LIBS) $(LIBQUAD) -lm

# The lesson target runs the lesson runner and its sandbox (in the UI library).
$(BUILD)/tests/fuzz/fuzz-lesson: tests/fuzz/fuzz_lesson.c $(FUZZ_MAIN) $(BUILD)/libraystep-ui.a \
  $(BUILD)/libraystep-core.a
	@mkdir -p $(@D)
	$(CC) $(ALL_CFLAGS) $(PC_CFLAGS) -Itests $< $(FUZZ_MAIN) -o $@ $(LDFLAGS) $(FUZZ_LINK) \
	  $(BUILD)/libraystep-ui.a $(BUILD)/libraystep-core.a $(PC_LIBS) $(LIBQUAD) -lm

# make fuzz FUZZ_SECONDS=N: each target for N seconds with libFuzzer, from its
# saved corpus and dictionary; new inputs go to build-fuzz/corpus/, findings
# to build-fuzz/crashes/ (fixed ones are kept in tests/fuzz/crashes/).
# make fuzz-save merges what the runs found into the saved corpus.
FUZZ_MAKE = $(MAKE) --no-print-directory BUILD=build-fuzz FUZZER=1 CC=$(FUZZ_CC) \
            CFLAGS="-O1 -g -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined" \
            LDFLAGS="-fsanitize=address,undefined"
fuzz:
	@$(MAKE) --no-print-directory deps DEB_EXTRA="$(DEB_FUZZ)"
	@$(FUZZ_MAKE) $(FUZZ_TARGETS:%=build-fuzz/tests/fuzz/fuzz-%)
	@mkdir -p build-fuzz/crashes; fail=0; for t in $(FUZZ_TARGETS); do \
	  mkdir -p build-fuzz/corpus/$$t; echo "fuzz $$t: $(FUZZ_SECONDS) s"; \
	  LSAN_OPTIONS=suppressions=$(CURDIR)/tests/lsan.supp:print_suppressions=0 \
	  build-fuzz/tests/fuzz/fuzz-$$t -max_total_time=$(FUZZ_SECONDS) -timeout=10 -rss_limit_mb=1024 \
	    -max_len=4096 -close_fd_mask=3 -print_final_stats=1 -dict=$(CURDIR)/tests/fuzz/$$t.dict \
	    -artifact_prefix=$(CURDIR)/build-fuzz/crashes/$$t- \
	    $(CURDIR)/build-fuzz/corpus/$$t $(CURDIR)/tests/fuzz/$$t \
	    >build-fuzz/fuzz-$$t.log 2>&1 || fail=1; \
	  grep -E '^stat::number_of_executed_units|^stat::new_units_added|^==[0-9]+==ERROR|^SUMMARY' build-fuzz/fuzz-$$t.log; \
	done; ls build-fuzz/crashes; exit $$fail

fuzz-save:
	@for t in $(FUZZ_TARGETS); do \
	  build-fuzz/tests/fuzz/fuzz-$$t -merge=1 -close_fd_mask=3 $(CURDIR)/tests/fuzz/$$t \
	    $(CURDIR)/build-fuzz/corpus/$$t || exit 1; done

# ---- messages ---------------------------------------------------------------
# po/raystep.pot is extracted from the sources (make pot); po/README.md says
# how to write a message and how to add a language.
pot:
	$(XGETTEXT) -o po/raystep.pot $$(ls src/*/*.[ch] | sort)

$(BUILD)/locale/%/LC_MESSAGES/raystep.mo: po/%.po | deps
	@mkdir -p $(@D)
	msgfmt -c -o $@ $<

# ---- use --------------------------------------------------------------------
run: all
	@sh tests/run-window.sh $(BIN) $(SCENE)

ifeq ($(strip $(TSAN)),1)
# Criterion cannot start under ThreadSanitizer: TSAN=1 runs the threaded
# paths through the program itself (tests/tsan/threads.sh).
test: deps $(BIN) $(MO) $(BUILD)/tests/tsan/race $(BUILD)/tests/tsan/window
	@RAYSTEP=$(BIN) BUILD=$(BUILD) sh tests/tsan/threads.sh
else
test: deps $(BIN) $(MO) $(TEST_BIN) $(HARD_BIN) $(FUZZ_BIN) check-layers
	@RAYSTEP=$(BIN) BUILD=$(BUILD) PREC=$(strip $(PREC)) XGETTEXT="$(XGETTEXT)" sh tests/run.sh $(TEST_BIN) $(HARD_BIN)
endif

# A render, a trace, a lesson check and exports under valgrind's memcheck:
# no error and no lost block of raystep's own (tests/valgrind.supp).
test-valgrind: all
	@sh tests/valgrind.sh $(BIN)

bench: all $(BENCH_BIN)
	@BUILD=$(BUILD) sh tests/bench.sh $(BIN)

# The includes keep to the layers: the core C11 + libm only, base no drawing,
# window or script library, draw nothing of app, lesson or front
# (mk/check-layers.sh states the rule; docs/architecture.md the layers).
check-layers:
	@sh mk/check-layers.sh src

install: all
	install -d $(DESTDIR)$(PREFIX)/bin $(DESTDIR)$(PREFIX)/share/man/man1 \
	  $(DESTDIR)$(PREFIX)/share/man/pt_BR/man1 \
	  $(DESTDIR)$(PREFIX)/share/raystep/scenes $(DESTDIR)$(PREFIX)/share/raystep/lessons
	install -m 755 $(BIN) $(DESTDIR)$(PREFIX)/bin/raystep
	install -m 644 docs/raystep.1 $(DESTDIR)$(PREFIX)/share/man/man1/raystep.1
	install -m 644 docs/raystep.pt_BR.1 $(DESTDIR)$(PREFIX)/share/man/pt_BR/man1/raystep.1
	install -m 644 scenes/*.scene $(DESTDIR)$(PREFIX)/share/raystep/scenes/
	install -m 644 lessons/*.lua lessons/index $(DESTDIR)$(PREFIX)/share/raystep/lessons/
	for m in $(MO); do l=$${m#$(BUILD)/locale/}; l=$${l%%/*}; \
	  install -d $(DESTDIR)$(PREFIX)/share/locale/$$l/LC_MESSAGES && \
	  install -m 644 $$m $(DESTDIR)$(PREFIX)/share/locale/$$l/LC_MESSAGES/raystep.mo || exit 1; done
	install -d $(DESTDIR)$(PREFIX)/share/applications $(DESTDIR)$(PREFIX)/share/metainfo \
	  $(DESTDIR)$(PREFIX)/share/icons/hicolor/scalable/apps
	install -m 644 data/$(APP_ID).desktop $(DESTDIR)$(PREFIX)/share/applications/
	install -m 644 data/$(APP_ID).metainfo.xml $(DESTDIR)$(PREFIX)/share/metainfo/
	install -m 644 data/$(APP_ID).svg $(DESTDIR)$(PREFIX)/share/icons/hicolor/scalable/apps/
	install -d $(DESTDIR)$(PREFIX)/share/doc/raystep
	install -m 644 LICENSE $(DESTDIR)$(PREFIX)/share/doc/raystep/copyright

uninstall:
	rm -f $(DESTDIR)$(PREFIX)/bin/raystep $(DESTDIR)$(PREFIX)/share/man/man1/raystep.1 \
	  $(DESTDIR)$(PREFIX)/share/man/pt_BR/man1/raystep.1
	rm -f $(DESTDIR)$(PREFIX)/share/applications/$(APP_ID).desktop \
	  $(DESTDIR)$(PREFIX)/share/metainfo/$(APP_ID).metainfo.xml \
	  $(DESTDIR)$(PREFIX)/share/icons/hicolor/scalable/apps/$(APP_ID).svg
	rm -rf $(DESTDIR)$(PREFIX)/share/raystep $(DESTDIR)$(PREFIX)/share/doc/raystep
	for p in $(PO_SRC); do l=$${p#po/}; rm -f $(DESTDIR)$(PREFIX)/share/locale/$${l%.po}/LC_MESSAGES/raystep.mo; done

# A Debian package for lab machines (`apt install ./raystep_*.deb`): the
# build installed for PREFIX=/usr into a staging tree (the program finds its
# files beside itself, src/base/where.h, so no second build is needed);
# Depends are the libraries the binary links, as dpkg-shlibdeps finds them,
# and the font the panels are set in.
DEB_ARCH  = $(shell dpkg --print-architecture 2>/dev/null)
DEB_FILE  = $(BUILD)/raystep_$(VERSION)_$(DEB_ARCH).deb
deb: deps
	rm -rf $(BUILD)/deb/stage
	$(MAKE) PREFIX=/usr DESTDIR=$(CURDIR)/$(BUILD)/deb/stage install
	mkdir -p $(BUILD)/deb/stage/DEBIAN $(BUILD)/deb/shlibs/debian $(BUILD)
	printf 'Source: raystep\n\nPackage: raystep\nArchitecture: any\n' >$(BUILD)/deb/shlibs/debian/control
	cd $(BUILD)/deb/shlibs && dpkg-shlibdeps -O $(CURDIR)/$(BUILD)/deb/stage/usr/bin/raystep \
	  | sed -n 's/^shlibs:Depends=//p' >../depends
	test -s $(BUILD)/deb/depends
	{ echo "Package: raystep"; echo "Version: $(VERSION)"; echo "Architecture: $(DEB_ARCH)"; \
	  echo "Maintainer: raystep <raystep@localhost>"; \
	  echo "Depends: $$(cat $(BUILD)/deb/depends), fonts-dejavu-core"; \
	  echo "Section: education"; echo "Priority: optional"; \
	  echo "Installed-Size: $$(du -sk $(BUILD)/deb/stage/usr | cut -f1)"; \
	  echo "Description: the ray-casting lecture as a step-by-step visual debugger"; \
	  echo " raystep runs the ray-casting lecture one ray at a time: the picture built"; \
	  echo " pixel by pixel, the lecture's figure in 3D with the current ray, the scan"; \
	  echo " loop and the intersection equations with live numbers."; } >$(BUILD)/deb/stage/DEBIAN/control
	dpkg-deb --root-owner-group --build $(BUILD)/deb/stage $(DEB_FILE)

clean:
	rm -rf build build-*

-include $(shell find $(BUILD) -name '*.d' 2>/dev/null)
