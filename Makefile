# raystep — the ray-casting lecture as a step-by-step visual debugger.
#
# Targets: all (default) run test bench install uninstall deb clean check-layers deps pot
#          fuzz fuzz-save
# Settings come first, then the sources and the build; the rules of the four
# precisions, the fuzz targets, installing the packages, and install and the
# Debian package are in mk/*.mk, included where they are needed. Every
# library is found with pkg-config; missing Debian packages are installed by
# `make deps`, which every other target runs first: each rule that compiles has deps as an order-only prerequisite, so that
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
             libjansson-dev libcriterion-dev libgif-dev fonts-dejavu-core gettext
DEB_TEST  := valgrind xvfb xauth poppler-utils librsvg2-bin imagemagick libxml2-utils \
             desktop-file-utils appstream dpkg-dev povray python3 time groff-base
# For `make fuzz` and CC=clang-14: clang, and libFuzzer and the sanitizers' runtimes.
DEB_FUZZ  := clang-14 libclang-rt-14-dev
PKGS      := sdl2 cairo pangocairo lua5.4 jansson libgif

WARN     := -Wall -Wextra -Wpedantic -Wshadow -Wstrict-prototypes
CFLAGS   ?= -O2 -g
# Reproducible arithmetic (docs/accuracy.md): every operation rounds as C says,
# no contraction of a·b + c into an fma the source did not write, and never
# -ffast-math. The compilers' defaults differ (GCC: off in ISO C mode, Clang:
# on), so it is set here.
FPFLAGS  := -ffp-contract=off -fno-fast-math
# The packet lanes vectorise only without errno and traps; no value changes (src/core/fast/packet.h).
# Their loops are short and of one length (RS_PW): -O3 unrolls them whole (docs/performance.md),
# but not in the sanitizers' builds, which check rather than time: there -O3 would only lengthen
# the compiles of their instrumented code.
PACKET_OPT := -O3
%/src/core/fast/packet_hit.o %/src/core/fast/packet_shade.o %/src/core/fast/packet_pack.o %/src/core/fast/packet_fx_hit.o: FPFLAGS += -fno-math-errno -fno-trapping-math $(PACKET_OPT)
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
# clang (CC=clang-14) builds beside gcc in its own folder (build-san-clang for
# SAN=1: clang's sanitizers find what gcc's miss); `make deps` installs it.
ifneq ($(findstring clang,$(CC)),)
BUILD    := $(BUILD)-clang
DEB_EXTRA += $(DEB_FUZZ)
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
BASE_CFLAGS = -std=c11 -D_POSIX_C_SOURCE=200809L $(WARN) $(CFLAGS) $(FPFLAGS) -MMD -MP -Isrc -Iinclude \
             -DRS_VERSION='"$(VERSION)"' -DRS_DATADIR='"$(PREFIX)/share/raystep"' \
             -DRS_LOCALEDIR='"$(PREFIX)/share/locale"'
ALL_CFLAGS = $(BASE_CFLAGS) $(PREC_$(strip $(PREC)))
PC_CFLAGS  = $(shell pkg-config --cflags $(PKGS) 2>/dev/null)
PC_LIBS    = $(shell pkg-config --libs $(PKGS) 2>/dev/null)
CR_CFLAGS  = $(shell pkg-config --cflags criterion 2>/dev/null)
CR_LIBS    = $(shell pkg-config --libs criterion 2>/dev/null)

# ---- sources ----------------------------------------------------------------
# Compiled once for every precision (ONCE_SRC, with RS_NEUTRAL: real.h
# refuses them): the core's precision-neutral files and every layer above
# the core, which reaches it only through its door (core/door.h) and draws
# from its snapshot. The rest of the core is compiled once per precision
# (mk/precision.mk).
NEUTRAL_SRC := src/core/step.c src/core/action.c src/core/options.c src/core/door_of.c src/core/mark.c src/core/snap_free.c src/core/error.c src/core/utf8.c src/core/input.c
CORE_SRC  := $(filter-out $(NEUTRAL_SRC),$(wildcard src/core/*.c src/core/fast/*.c))
BASE_SRC  := $(wildcard src/base/*.c)
DRAW_SRC  := $(wildcard src/draw/*.c)
APP_SRC   := $(wildcard src/app/*.c)
LESSON_SRC := $(wildcard src/lesson/*.c)
FRONT_SRC := $(wildcard src/front/*.c)
ONCE_SRC  := $(NEUTRAL_SRC) $(BASE_SRC) $(DRAW_SRC) $(APP_SRC) $(LESSON_SRC) $(FRONT_SRC)
ONCE_OBJ  := $(ONCE_SRC:%.c=$(BUILD)/%.o)
NEUTRAL_OBJ := $(NEUTRAL_SRC:%.c=$(BUILD)/%.o)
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
             $(BUILD)/prec/float/tests/core/test_packet $(BUILD)/prec/float/tests/core/test_packet_fx
BENCH_SRC := $(wildcard tests/*/bench_*.c)
BENCH_BIN := $(BENCH_SRC:%.c=$(BUILD)/%)
BIN       := $(BUILD)/raystep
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

# Installing what is missing (deps), before anything compiles.
include mk/deps.mk

# ---- build ------------------------------------------------------------------
$(ONCE_OBJ): $(BUILD)/%.o: %.c | deps
	@mkdir -p $(@D)
	$(CC) $(BASE_CFLAGS) -DRS_NEUTRAL $(PC_CFLAGS) -c $< -o $@

$(BUILD)/src/core/%.o: src/core/%.c | deps
	@mkdir -p $(@D)
	$(CC) $(ALL_CFLAGS) -c $< -o $@

$(BUILD)/src/%.o: src/%.c | deps
	@mkdir -p $(@D)
	$(CC) $(ALL_CFLAGS) $(PC_CFLAGS) -c $< -o $@

$(BUILD)/libraystep-core.a: $(CORE_OBJ) $(NEUTRAL_OBJ) $(TSAN_OBJ)
	@rm -f $@
	$(AR) rcs $@ $^

$(BUILD)/tests/tsan/threads.o: tests/tsan/threads.c | deps
	@mkdir -p $(@D)
	$(CC) $(ALL_CFLAGS) -c $< -o $@

$(BUILD)/libraystep-ui.a: $(UI_OBJ)
	@mkdir -p $(@D)
	@rm -f $@
	$(AR) rcs $@ $^

# Tests mirror src/: tests/core/ links the core alone, tests/draw and others the UI too.
# Nothing names the core's door.c, whose constructor enrols its door (core/door.h):
# the linker is told to take it from the archive.
DOOR_LDFLAGS := -Wl,--undefined=rs_door_this
$(BUILD)/tests/core/%: tests/core/%.c $(BUILD)/libraystep-core.a | deps
	@mkdir -p $(@D)
	$(CC) $(ALL_CFLAGS) $(CR_CFLAGS) -Itests $< -o $@ $(LDFLAGS) $(DOOR_LDFLAGS) $(BUILD)/libraystep-core.a $(CR_LIBS) $(LIBQUAD) -lm

$(BUILD)/tests/%: tests/%.c $(BUILD)/libraystep-ui.a $(BUILD)/libraystep-core.a | deps
	@mkdir -p $(@D)
	$(CC) $(ALL_CFLAGS) $(PC_CFLAGS) $(CR_CFLAGS) -Itests $< -o $@ $(LDFLAGS) $(DOOR_LDFLAGS) \
	  $(BUILD)/libraystep-ui.a $(BUILD)/libraystep-core.a $(PC_LIBS) $(CR_LIBS) $(LIBQUAD) -lm

# The window with every precision's core, as the program has them (Shift+P,
# the side-by-side numbers): PREC's from the libraries, the others' whole
# builds beside it, their symbols renamed (mk/precision.mk).
DOORS_OBJ = $(foreach P,$(filter-out $(strip $(PREC)),$(PRECS)),$(BUILD)/prec/$(P)/raystep-$(P).o)
# The compare window's test too: its two columns may be of two precisions.
DOORS_TESTS := $(BUILD)/tests/app/test_doors $(BUILD)/tests/app/test_compare_window
$(DOORS_TESTS): $(BUILD)/tests/app/%: tests/app/%.c $(DOORS_OBJ) $(BUILD)/libraystep-ui.a $(BUILD)/libraystep-core.a | deps
	@mkdir -p $(@D)
	$(CC) $(ALL_CFLAGS) $(PC_CFLAGS) $(CR_CFLAGS) -Itests $< -o $@ $(LDFLAGS) $(DOOR_LDFLAGS) $(DOORS_OBJ) \
	  $(BUILD)/libraystep-ui.a $(BUILD)/libraystep-core.a $(PC_LIBS) $(CR_LIBS) -lquadmath -lm

# The program, every precision in one binary; the fuzz targets.
include mk/precision.mk
include mk/fuzz.mk

# ---- messages ---------------------------------------------------------------
# po/raystep.pot is extracted from the sources (make pot); po/README.md says
# how to write a message and how to add a language.
pot:
	$(XGETTEXT) -o po/raystep.pot $$(ls src/*/*.[ch] src/*/*/*.[ch] | sort)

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

# install, uninstall, deb.
include mk/install.mk

clean:
	rm -rf build build-*

-include $(shell find $(BUILD) -name '*.d' 2>/dev/null)
