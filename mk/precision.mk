# mk/precision.mk — the four precisions: the core compiled once per
# precision and linked into one program with everything above it, compiled
# once; the core and its hard-case suite in each precision.
#
# Included by the Makefile, which sets every variable used here.

# ---- one binary, every precision -----------------------------------------------
# ALLP_SRC, the core, is compiled once per precision P (build/prec/P/, or
# the objects above for P = PREC), partially linked into one object, and
# every global symbol that object defines is renamed P_name (objcopy
# --redefine-syms, the list from nm), so the four cores link side by side
# with no second copy of any source; what they call of ONCE_SRC, compiled
# once, keeps its name. Each core enrols its door before main
# (core/door.h), and src/one/main.c calls the one program, ONCE_SRC's.
ALLP_SRC  := $(CORE_SRC)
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


$(BIN): $(ONE_OBJ) $(PREC_PARTS) $(ONCE_OBJ) $(TSAN_OBJ)
	$(CC) $(LDFLAGS) -o $@ $(ONE_OBJ) $(PREC_PARTS) $(ONCE_OBJ) $(TSAN_OBJ) $(PC_LIBS) -lquadmath -lm


# The window's reference pictures show double's numbers: whatever PREC is,
# its test draws with double's build, as the binary's tests say --precision double.
ifneq ($(strip $(PREC)),double)
WINDOW_OBJ := $(filter $(BUILD)/prec/double/src/core/%,$(call prec_objs,double)) $(ONCE_OBJ)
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

$(BUILD)/prec/$(1)/libraystep-core.a: $(CORE_SRC:%.c=$(BUILD)/prec/$(1)/%.o) $(NEUTRAL_OBJ) $(TSAN_OBJ)
	@rm -f $$@
	$$(AR) rcs $$@ $$^

$(BUILD)/prec/$(1)/tests/core/test_%: tests/core/test_%.c $(call prec_core,$(1))
	@mkdir -p $$(@D)
	$$(CC) $$(BASE_CFLAGS) $$(PREC_$(1)) $$(CR_CFLAGS) -Itests $$< -o $$@ $$(LDFLAGS) $$(DOOR_LDFLAGS) \
	  $(call prec_core,$(1)) $$(CR_LIBS) $(if $(filter quad,$(1)),-lquadmath) -lm
endef
$(foreach P,$(PRECS),$(eval $(call PREC_RULES,$(P))))
