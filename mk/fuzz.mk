# mk/fuzz.mk — the fuzz targets: gcc-built replays of the saved inputs,
# which make test runs, and libFuzzer runs (make fuzz, make fuzz-save).
#
# Included by the Makefile, which sets every variable used here.

# Fuzz targets (tests/fuzz/fuzz_NAME.c): gcc-built replays of their saved
# inputs run in `make test`; `make fuzz` builds them with libFuzzer (FUZZER=1).
FUZZ_TARGETS := scene options cli lesson state
FUZZ_BIN  := $(FUZZ_TARGETS:%=$(BUILD)/tests/fuzz/fuzz-%)
FUZZ_SECONDS ?= 60
FUZZ_CC   ?= clang-14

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
	$(CC) $(ALL_CFLAGS) $(PC_CFLAGS) -Itests $< $(FUZZ_MAIN) -o $@ $(LDFLAGS) $(FUZZ_LINK) $(DOOR_LDFLAGS) \
	  $(BUILD)/tests/fuzz/main.o $(filter-out %/main.o,$(FRONT_OBJ)) \
	  $(BUILD)/libraystep-ui.a $(BUILD)/libraystep-core.a $(PC_LIBS) $(LIBQUAD) -lm

# The lesson target runs the lesson runner and its sandbox (in the UI library).
$(BUILD)/tests/fuzz/fuzz-lesson: tests/fuzz/fuzz_lesson.c $(FUZZ_MAIN) $(BUILD)/libraystep-ui.a \
  $(BUILD)/libraystep-core.a
	@mkdir -p $(@D)
	$(CC) $(ALL_CFLAGS) $(PC_CFLAGS) -Itests $< $(FUZZ_MAIN) -o $@ $(LDFLAGS) $(FUZZ_LINK) $(DOOR_LDFLAGS) \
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
	+@$(FUZZ_MAKE) $(FUZZ_TARGETS:%=build-fuzz/tests/fuzz/fuzz-%)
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

# The state target reads states and figures (base/, in the UI library).
$(BUILD)/tests/fuzz/fuzz-state: tests/fuzz/fuzz_state.c $(FUZZ_MAIN) $(BUILD)/libraystep-ui.a \
  $(BUILD)/libraystep-core.a
	@mkdir -p $(@D)
	$(CC) $(ALL_CFLAGS) -Itests $< $(FUZZ_MAIN) -o $@ $(LDFLAGS) $(FUZZ_LINK) \
	  $(BUILD)/libraystep-ui.a $(BUILD)/libraystep-core.a $(PC_LIBS) $(LIBQUAD) -lm
