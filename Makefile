# Makefile - volshade: the firmware library, its host tools and every test.
#
#   make            host library and tools into build/host/
#   make check      every kind of test, once (installs missing Debian packages first)
#   make check-full make check, then every target, option set and variant
#   make demo       the main job: normalize, shade with every kernel, compare,
#                   and the cross-check harness's table
#   make crosscheck every kernel: mults counted/static/dynamic, error vs float,
#                   modelled R3000 cycles, the paper's table 1
#   make cacheprof  every kernel's access stream through simulated caches
#   make bench      every kernel against the floor and VolPack (Google Benchmark)
#   make results    every measurement again, then docs/results.md and the README's figures
#   make plan-cost  the shading plans' cost table (tools/scenes/cost_*.json)
#   make install    PREFIX=/usr/local DESTDIR= : library, headers, pkg-config
#   make clean
#
# One configuration point: options with -D in VSH_DEFS (see
# include/volshade/options.h); port facts in port/<target>/.

TARGET  ?= host
PREFIX  ?= /usr/local
DESTDIR ?=
BUILD   ?= build
# SAN=1: the host library and tests again, under AddressSanitizer and
# UndefinedBehaviorSanitizer with no recovery (a signed overflow, a shift out
# of range, a float-to-int conversion out of range or a read outside a table
# is a failure), into build/host-san/.  At -O0 (OPT below) and -g1 (line tables:
# a report still names function, file and line): the same checks, at about a
# third of the compile time of -O2 -g; the programs run slower, the step is
# shorter (docs/testing.md).
SAN     ?=
HOST    := $(BUILD)/host$(if $(SAN),-san)
SANITIZERS := -fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all -fno-omit-frame-pointer -g1
SAN_FLAGS := $(if $(SAN),$(SANITIZERS))

CC  ?= gcc
CXX ?= g++
AR  ?= ar
ifeq ($(origin CC),default)
CC := gcc
endif
ifeq ($(origin CXX),default)
CXX := g++
endif

WARN    := -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Werror
OPT     ?= $(if $(SAN),-O0,-O2)
VSH_DEFS ?=
# Every object also writes its header dependencies (NAME.d, included below).
DEPFLAGS := -MMD -MP
# Generated at build time (tools/gentables): the ROM tables, and the tuned quarter loop's fold
# table, a header src/kernel_quarter.c includes from here (every build that compiles it: -I$(GEN)).
GEN         := $(HOST)/gen
QFOLD_H     := $(GEN)/vsh_quarter_folds.h
# The instrumented builds' headers (vsh_instrument/mulcount.h, tracemem.h): host tools, tests and
# the bench only; not public API, not installed.
INSTR_INC   := -Isrc/host
CORE_CFLAGS := -std=c99 $(OPT) $(WARN) -ffreestanding -Iinclude -Iport -Iport/posix -I$(GEN) $(VSH_DEFS) $(SAN_FLAGS)
HOST_CFLAGS := -std=c99 $(OPT) $(WARN) -Iinclude -Iport -Iport/posix -I$(GEN) $(INSTR_INC) $(VSH_DEFS) $(SAN_FLAGS)
TEST_CFLAGS := -std=c99 $(OPT) -g -Wall -Wextra -Werror -Iinclude -Iport -Iport/posix -Itests $(INSTR_INC) $(VSH_DEFS) $(SAN_FLAGS)
# nifti2_io.h includes its siblings (znzlib.h) by bare name.
NIFTI_CFLAGS := -isystem /usr/include/nifti
CXXFLAGS_TOOL := -std=c++17 $(OPT) -g -Wall -Wextra -Werror -Iinclude -Iport -Iport/posix -Itools/vsh $(INSTR_INC) $(NIFTI_CFLAGS) $(VSH_DEFS) $(SAN_FLAGS)

# The firmware core: freestanding, integer-only.
CORE_SRC := $(wildcard src/*.c)
# Host-only float paths (volshade/host.h) and the mult counter.
HOSTONLY_SRC := $(wildcard src/host/*.c)
# Kernel sources compiled again with VSH_COUNT_MULS (src/host/vsh_instrument/mulcount.h) and
# with VSH_TRACE_MEM (src/host/vsh_instrument/tracemem.h): the shipped loops, instrumented.
COUNTED_SRC := src/kernel_paper768.c src/kernel_paper128.c src/kernel_quarter.c \
               src/kernel_lut.c src/kernel_trad_fixed.c src/host/kernel_trad_float.c src/plan_kernels.c

CORE_OBJ     := $(patsubst src/%.c,$(HOST)/obj/%.o,$(CORE_SRC))
HOSTONLY_OBJ := $(patsubst src/host/%.c,$(HOST)/obj/host/%.o,$(HOSTONLY_SRC))
COUNTED_OBJ  := $(patsubst src/%.c,$(HOST)/obj-counted/%.o,$(COUNTED_SRC))
TRACED_OBJ   := $(patsubst src/%.c,$(HOST)/obj-traced/%.o,$(COUNTED_SRC))
ROM_C        := $(HOST)/gen/vsh_rom_tables.c
ROM_OBJ      := $(HOST)/obj/gen/vsh_rom_tables.o
HOST_LIB     := $(HOST)/libvolshade.a

# The build-time table generator runs the library's own integer builder (and tuned_index.h's folds).
GENTABLES_SRC := tools/gentables/gentables.c src/tables.c src/trig.c src/status.c
GENTABLES     := $(HOST)/gentables

# The host tool's parts, one folder per layer (tools/vsh/LAYERS gives their order; includes
# point only down it, checked by tools/check-layers.sh).  Every part but the command line's
# main.o goes into one archive that vsh, the C++ tests, the bench and fwcheck all link.
TOOL_SRC      := $(wildcard tools/vsh/*/*.cpp)
TOOL_OBJ      := $(patsubst tools/vsh/%.cpp,$(HOST)/obj/vsh/%.o,$(TOOL_SRC))
TOOL_MAIN_OBJ := $(HOST)/obj/vsh/cli/main.o
TOOL_ARCHIVE  := $(HOST)/libvshtools.a
VSH           := $(HOST)/vsh
OIIO_CFLAGS = $(shell pkg-config --cflags OpenImageIO 2>/dev/null)
OIIO_LIBS   = $(shell pkg-config --libs OpenImageIO 2>/dev/null)
# The window of `vsh view` through SDL2.
SDL_CFLAGS  = $(shell pkg-config --cflags sdl2 2>/dev/null)
SDL_LIBS    = $(shell pkg-config --libs sdl2 2>/dev/null)
# NRRD through Teem, DICOM series through DCMTK (JPEG-LS, JPEG codecs too), NIfTI-1/2 through nifti2_io.
TOOL_LIBS   = $(OIIO_LIBS) $(SDL_LIBS) -lteem -ldcmjpls -ldcmjpeg -ldcmimgle -ldcmdata -loflog -lofstd -lnifti2 -lznz -lz
# What links against the tool archive: one group, since the archives call each other (the tool's
# tradeoff parts call the variant library, whose traced kernels call the tool's trace hook).
TOOL_LINK   = -Wl,--start-group $(TOOL_ARCHIVE) $(HOST_LIB) $(TOOL_LIBS) -Wl,--end-group

TEST_SRC := $(wildcard tests/test_*.c)
TEST_BIN := $(patsubst tests/%.c,$(HOST)/tests/%,$(TEST_SRC))
# C++ tests (tests/test_*.cpp) of the host tool's parts: linked with the tool archive.
TEST_CXX_SRC := $(wildcard tests/test_*.cpp)
TEST_CXX_BIN := $(patsubst tests/%.cpp,$(HOST)/tests/%,$(TEST_CXX_SRC))
TEST_SUPPORT_SRC := $(wildcard tests/support/*.c)
# The test oracles, compiled once and linked into every C test.
TEST_SUPPORT := $(patsubst tests/support/%.c,$(HOST)/obj/support/%.o,$(TEST_SUPPORT_SRC))

.PHONY: all lib tools deps check check-full test c-test demo install clean firmware cross intcheck target-test size layer-check
ifeq ($(TARGET),host)
.DEFAULT_GOAL := all
else
.DEFAULT_GOAL := firmware
endif

all: lib tools

deps:
	@sh tools/install-deps.sh --quiet

lib: $(HOST_LIB)
tools: $(VSH)

# ---- host library -------------------------------------------------------
$(HOST)/obj/%.o: src/%.c
	@mkdir -p $(@D)
	$(CC) $(CORE_CFLAGS) $(DEPFLAGS) -DVSH_OPT_ROM_TABLES=1 -c $< -o $@

$(HOST)/obj/host/%.o: src/host/%.c
	@mkdir -p $(@D)
	$(CC) $(HOST_CFLAGS) $(DEPFLAGS) -c $< -o $@

$(HOST)/obj-counted/%.o: src/%.c
	@mkdir -p $(@D)
	$(CC) $(HOST_CFLAGS) $(DEPFLAGS) -DVSH_COUNT_MULS -c $< -o $@

$(HOST)/obj-traced/%.o: src/%.c
	@mkdir -p $(@D)
	$(CC) $(HOST_CFLAGS) $(DEPFLAGS) -DVSH_TRACE_MEM -c $< -o $@

$(GENTABLES): $(GENTABLES_SRC) $(wildcard include/volshade/*.h) $(wildcard src/*.h)
	@mkdir -p $(@D)
	$(CC) $(HOST_CFLAGS) -Isrc -DVSH_OPT_ROM_TABLES=0 $(GENTABLES_SRC) -o $@

$(ROM_C): $(GENTABLES)
	@mkdir -p $(@D)
	$(GENTABLES) -o $@

$(QFOLD_H): $(GENTABLES)
	@mkdir -p $(@D)
	$(GENTABLES) --quarter-folds -o $@

# Every object of kernel_quarter.c includes the generated fold table: it is made first.
$(HOST)/obj/kernel_quarter.o $(HOST)/obj-counted/kernel_quarter.o $(HOST)/obj-traced/kernel_quarter.o: $(QFOLD_H)

$(ROM_OBJ): $(ROM_C)
	@mkdir -p $(@D)
	$(CC) $(CORE_CFLAGS) $(DEPFLAGS) -DVSH_OPT_ROM_TABLES=1 -c $< -o $@

$(HOST_LIB): $(CORE_OBJ) $(HOSTONLY_OBJ) $(COUNTED_OBJ) $(TRACED_OBJ) $(ROM_OBJ)
	@rm -f $@
	$(AR) rcs $@ $^

# Header dependencies: each object's NAME.d (-MMD -MP).  An object built
# before its .d existed is rebuilt once, so no stale object survives.  Every
# object also depends on $(HOST)/.flags, rewritten only when the compilers or
# flags change (SAN, OPT, VSH_DEFS), so a change of options rebuilds.
HOST_DEP_OBJ := $(CORE_OBJ) $(HOSTONLY_OBJ) $(COUNTED_OBJ) $(TRACED_OBJ) $(ROM_OBJ) $(TOOL_OBJ) $(TEST_SUPPORT)
-include $(HOST_DEP_OBJ:.o=.d) $(addsuffix .d,$(TEST_BIN) $(TEST_CXX_BIN))
$(foreach o,$(HOST_DEP_OBJ),$(if $(wildcard $(o:.o=.d)),,$(eval $(o): FORCE)))
$(HOST_DEP_OBJ): $(HOST)/.flags
HOST_FLAGS_NOW := $(CC) | $(CXX) | $(CORE_CFLAGS) | $(HOST_CFLAGS) | $(TEST_CFLAGS) | $(CXXFLAGS_TOOL)
# (Not under make -n: a dry run must not mark the folder as rebuilt with its flags.)
DRY_RUN := $(findstring n,$(firstword -$(MAKEFLAGS)))
ifneq ($(HOST_FLAGS_NOW),$(file <$(HOST)/.flags))
ifeq ($(DRY_RUN),)
$(shell mkdir -p $(HOST))
$(file >$(HOST)/.flags,$(HOST_FLAGS_NOW))
else
$(HOST_DEP_OBJ): FORCE
endif
endif
.PHONY: FORCE
FORCE:

# ---- host tool ----------------------------------------------------------
$(HOST)/obj/vsh/%.o: tools/vsh/%.cpp
	@mkdir -p $(@D)
	$(CXX) $(CXXFLAGS_TOOL) $(DEPFLAGS) $(OIIO_CFLAGS) $(SDL_CFLAGS) -c $< -o $@

$(TOOL_ARCHIVE): $(filter-out $(TOOL_MAIN_OBJ),$(TOOL_OBJ))
	@rm -f $@
	$(AR) rcs $@ $^

$(VSH): $(TOOL_MAIN_OBJ) $(TOOL_ARCHIVE) $(HOST_LIB)
	$(CXX) $(SAN_FLAGS) $(TOOL_MAIN_OBJ) $(TOOL_LINK) -o $@

# ---- tests --------------------------------------------------------------
$(HOST)/obj/support/%.o: tests/support/%.c
	@mkdir -p $(@D)
	$(CC) $(TEST_CFLAGS) $(DEPFLAGS) -c $< -o $@

$(HOST)/tests/%: tests/%.c $(TEST_SUPPORT) $(HOST_LIB) $(wildcard tests/support/*.h tests/support/*.hpp)
	@mkdir -p $(@D)
	$(CC) $(TEST_CFLAGS) $(DEPFLAGS) -MF $@.d -MT $@ $< $(TEST_SUPPORT) $(HOST_LIB) -lcmocka -lm -o $@

EXAMPLE := $(HOST)/examples/shade_span
$(EXAMPLE): tools/examples/shade_span.c $(HOST_LIB)
	@mkdir -p $(@D)
	$(CC) $(TEST_CFLAGS) $< $(HOST_LIB) -o $@

$(HOST)/tests/%: tests/%.cpp $(TOOL_ARCHIVE) $(HOST_LIB) $(wildcard tests/support/*.h tests/support/*.hpp)
	@mkdir -p $(@D)
	$(CXX) $(CXXFLAGS_TOOL) $(DEPFLAGS) -MF $@.d -MT $@ $(OIIO_CFLAGS) -Itests $< $(TOOL_LINK) -lcmocka -o $@

# The test programs run TEST_JOBS at a time (default: JOBS, every CPU; TEST_JOBS=1 runs them
# one after another), each one's output in $(HOST)/tests/logs/ and printed whole if it fails
# (tests/run_tests.sh).
TEST_JOBS ?= $(JOBS)
TEST_LOGS := $(HOST)/tests/logs

# The library's own C tests alone (the option matrix runs these under other options).
c-test: $(TEST_BIN)
	@sh tests/run_tests.sh $(TEST_JOBS) $(TEST_LOGS) "c-test ($(VSH_DEFS))" $(TEST_BIN)

test: $(TEST_BIN) $(TEST_CXX_BIN) $(EXAMPLE)
	@sh tools/check-readme-example.sh
	@$(EXAMPLE)
	@VSH_SHARED_DIR=$(CURDIR)/../shared sh tests/run_tests.sh $(TEST_JOBS) $(TEST_LOGS) "make test$(if $(SAN), (SAN=1))" \
	    $(TEST_BIN) $(TEST_CXX_BIN)

# make check: every kind of test that proves correctness, once, in one configuration (the
# MIPS self-test, integer-only proof and boot on CHECK_FW_TARGET alone).  make check-full:
# make check (not run again when it passed on this very tree: CHECK_STAMP), then the rest of
# the matrix: the other MIPS targets and boards, and CHECK_FULL_STEPS.  Both build in
# parallel (JOBS, default: every CPU; CHECK_J= for a serial run), run their steps in order,
# name a failing step and print their wall time.  docs/testing.md: which step is where, and why.
JOBS    ?= $(shell nproc 2>/dev/null || echo 2)
CHECK_J ?= -j$(JOBS)
CHECK_FW_TARGET := r3000-be
CHECK_FULL_FW_TARGETS = $(filter-out $(CHECK_FW_TARGET),$(FW_TARGETS))
CHECK_FULL_BOOT_TARGETS = $(filter-out $(CHECK_FW_TARGET),$(FWD_TARGETS))
CHECK_MAKE = $(MAKE) --no-print-directory $(CHECK_J)
CHECK_ONE  = $(CHECK_MAKE) FW_TARGETS=$(CHECK_FW_TARGET) FWD_TARGETS=$(CHECK_FW_TARGET)
CHECK_STAMP  := $(BUILD)/check-passed
CHECK_CONFIG  = $(CC) | $(CXX) | $(OPT) | $(VSH_DEFS)
# The shell functions of both recipes ($(1): the target's name): step runs one command,
# prints its wall time and CPU time (user + sys of everything it ran, from the shell's
# `times`, which must write to a file: a subshell would see none of the children), and on
# failure names it and the time so far.
define CHECK_SHELL
start=$$(date +%s); mkdir -p $(BUILD); cpuf=$(BUILD)/.times-$(1); \
cpu() { awk 'NR == 2 { split($$1, u, /[ms]/); split($$2, s, /[ms]/); \
    printf "%d", u[1] * 60 + u[2] + s[1] * 60 + s[2] + 0.5 }' $$cpuf; }; \
elapsed() { echo "$$(( $$(date +%s) - start )) s (CPU $$(cpu) s)"; }; \
step() { echo "== make $(1): $$*"; t0=$$(date +%s); times > $$cpuf; c0=$$(cpu); \
    "$$@" || { times > $$cpuf; echo "make $(1): FAILED at '$$*' after $$(elapsed)"; exit 1; }; \
    times > $$cpuf; echo "== make $(1): $$* passed in $$(( $$(date +%s) - t0 )) s (CPU $$(( $$(cpu) - c0 )) s)"; }
endef

check: deps
	@$(call CHECK_SHELL,check); \
	id="$$(sh tools/check-tree-id.sh) | $(CHECK_CONFIG)"; rm -f $(CHECK_STAMP); \
	step sh tests/layers/test_check_layers.sh; \
	step sh tests/run_tests_check.sh; \
	step $(CHECK_ONE) all; \
	step $(CHECK_ONE) test; \
	echo "== the same tests under AddressSanitizer + UndefinedBehaviorSanitizer (build/host-san)"; \
	step $(CHECK_ONE) SAN=1 test; \
	step $(CHECK_ONE) intcheck; \
	step sh tools/check-budget.sh; \
	step $(CHECK_ONE) target-test; \
	step $(CHECK_ONE) crosscheck-selftest; \
	step $(CHECK_ONE) plan-proof; \
	for s in $(CHECK_STEPS); do step $(CHECK_ONE) $$s; done; \
	mkdir -p $(BUILD); echo "$$id" > $(CHECK_STAMP); \
	times > $$cpuf; echo "make check: every step passed in $$(elapsed) (JOBS=$(JOBS))"

check-full: deps
	@$(call CHECK_SHELL,check-full); \
	id="$$(sh tools/check-tree-id.sh) | $(CHECK_CONFIG)"; \
	if [ -n "$${id%% *}" ] && [ -f $(CHECK_STAMP) ] && [ "$$(cat $(CHECK_STAMP))" = "$$id" ]; then \
	    echo "== make check-full: make check passed on this tree ($(CHECK_STAMP)), its steps are not run again"; \
	else step $(MAKE) --no-print-directory check; fi; \
	step $(CHECK_MAKE) FW_TARGETS="$(CHECK_FULL_FW_TARGETS)" intcheck; \
	step $(CHECK_MAKE) FW_TARGETS="$(CHECK_FULL_FW_TARGETS)" target-test; \
	step $(CHECK_MAKE) FWD_TARGETS="$(CHECK_FULL_BOOT_TARGETS)" baremetal-check; \
	for s in $(CHECK_FULL_STEPS); do step $(CHECK_MAKE) $$s; done; \
	times > $$cpuf; echo "make check-full: every step passed in $$(elapsed) (JOBS=$(JOBS))"

# The host tool's includes point only down its layers (tools/vsh/LAYERS), and the checker works.
layer-check:
	@sh tests/layers/test_check_layers.sh

demo: deps
	@$(MAKE) --no-print-directory all
	$(VSH) demo --out $(BUILD)/demo
	@$(MAKE) --no-print-directory crosscheck

# ---- firmware targets (port/targets.mk) ---------------------------------
ifneq ($(TARGET),host)
include port/targets.mk
ifeq ($(FW_PORT),)
$(error unknown TARGET=$(TARGET): use host or one of r3000-be r3000-le mips32-le mips32-be (port/targets.mk))
endif
endif
FW_TARGETS ?= r3000-be r3000-le mips32-le
FW        := $(BUILD)/$(TARGET)
FW_CC     := $(CROSS_COMPILE)gcc
FW_CFLAGS := -std=c99 $(OPT) $(WARN) $(FW_ARCH) -Iinclude -Iport -Iport/$(FW_PORT) -I$(GEN) -DVSH_OPT_ROM_TABLES=1 $(VSH_DEFS)
FW_OBJ    := $(patsubst src/%.c,$(FW)/obj/%.o,$(CORE_SRC)) $(FW)/obj/gen/vsh_rom_tables.o
FW_LIB    := $(FW)/libvolshade.a
ifneq ($(TARGET),host)
-include $(FW_OBJ:.o=.d)
$(foreach o,$(FW_OBJ),$(if $(wildcard $(o:.o=.d)),,$(eval $(o): FORCE)))
FW_FLAGS_NOW := $(FW_CC) | $(FW_CFLAGS)
ifneq ($(FW_FLAGS_NOW),$(file <$(FW)/.flags))
ifeq ($(DRY_RUN),)
$(shell mkdir -p $(FW))
$(file >$(FW)/.flags,$(FW_FLAGS_NOW))
else
$(FW_OBJ): FORCE
endif
endif
endif
SELFTEST  := $(FW)/selftest
GOLDEN_C  := $(HOST)/gen/golden_vectors.c
GOLDEN_NVOL := $(HOST)/gen/golden_norm.vshn
GEN_GOLDEN := $(HOST)/gen_golden

ifneq ($(TARGET),host)
firmware: $(FW_LIB)

$(FW)/obj/%.o: src/%.c $(wildcard include/volshade/*.h src/*.h port/*.h port/$(FW_PORT)/*.h) $(FW)/.flags
	@mkdir -p $(@D)
	$(FW_CC) $(FW_CFLAGS) $(DEPFLAGS) -c $< -o $@

$(FW)/obj/kernel_quarter.o: $(QFOLD_H)

$(FW)/obj/gen/vsh_rom_tables.o: $(ROM_C) $(FW)/.flags
	@mkdir -p $(@D)
	$(FW_CC) $(FW_CFLAGS) $(DEPFLAGS) -c $< -o $@

$(FW_LIB): $(FW_OBJ)
	@rm -f $@
	$(CROSS_COMPILE)ar rcs $@ $^

# Golden vectors: computed by the host build, checked bit for bit on target.
$(GEN_GOLDEN): tests/target/gen_golden.c tests/target/golden.h $(HOST_LIB)
	@mkdir -p $(@D)
	$(CC) $(TEST_CFLAGS) -Itests/target $< $(HOST_LIB) -lm -o $@

$(GOLDEN_C): $(GEN_GOLDEN)
	@mkdir -p $(@D)
	$(GEN_GOLDEN) -o $@ --nvol $(GOLDEN_NVOL)

# The self-test runner: no libc, raw Linux syscalls, MIPS I like the library.
SELFTEST_SRC := tests/target/selftest.c tests/target/sys_linux_mips.c
$(SELFTEST): $(SELFTEST_SRC) $(GOLDEN_C) $(FW_LIB) tests/target/golden.h tests/target/sys.h
	$(FW_CC) $(FW_CFLAGS) -Itests/target -nostdlib -static -Wl,-e,vsh_selftest_start \
	    $(SELFTEST_SRC) $(GOLDEN_C) $(FW_LIB) -lgcc -o $@

target-test: $(SELFTEST)
	$(FW_QEMU) $(SELFTEST) $(GOLDEN_NVOL)

intcheck: $(FW_LIB)
	@sh tools/check-integer-only.sh $(FW_LIB) $(CROSS_COMPILE)

size: $(FW_LIB) $(GENTABLES)
	@sh tools/size-report.sh $(TARGET) $(FW_LIB) $(CROSS_COMPILE) $(GENTABLES)
else
# From the host, each of these runs for every firmware target.
cross:
	@for t in $(FW_TARGETS); do $(MAKE) --no-print-directory TARGET=$$t firmware || exit 1; done
target-test: lib
	@for t in $(FW_TARGETS); do echo "== self-test $$t"; $(MAKE) --no-print-directory TARGET=$$t target-test || exit 1; done
intcheck:
	@for t in $(FW_TARGETS); do $(MAKE) --no-print-directory TARGET=$$t intcheck || exit 1; done
	@sh tools/check-integer-only.sh --prove-it-fails
size:
	@for t in $(FW_TARGETS); do $(MAKE) --no-print-directory TARGET=$$t size || exit 1; done
endif

# ---- the cache profiler ---------------------------------------------------
.PHONY: cacheprof
cacheprof: deps
	@$(MAKE) --no-print-directory all
	@mkdir -p $(BUILD)/cacheprof
	$(VSH) cacheprof --plot $(BUILD)/cacheprof/cacheprof.png | tee $(BUILD)/cacheprof/cacheprof.txt

# ---- the cross-check harness (tools/crosscheck/crosscheck.mk) ------------
-include tools/crosscheck/crosscheck.mk
# the R3000 frame (tools/crosscheck/framecost.mk): make framecost
-include tools/crosscheck/framecost.mk
# ---- the benchmark (tools/bench/bench.mk): make bench ----------------------
-include tools/bench/bench.mk

# ---- further check steps, one fragment each: a fragment defines its targets and appends
# them to CHECK_STEPS, which `make check` runs last, in order, or to CHECK_FULL_STEPS, which
# only `make check-full` runs.
CHECK_STEPS :=
CHECK_FULL_STEPS :=
-include tools/variant/variant.mk
-include tools/tradeoff/tradeoff.mk
-include tests/badinput/badinput.mk
-include tests/fuzz/fuzz.mk
-include tests/slab/slab.mk
-include tests/fault/fault.mk
-include tests/options/options.mk
-include tools/firmware/firmware.mk
-include tests/view/view.mk
-include tools/results/results.mk

# The fragments' own copies of the library and tools: the generated fold table and the
# instrumentation headers reach them too.
FUZZ_LIB_CFLAGS += -I$(GEN) $(INSTR_INC)
FUZZ_CXXFLAGS   += $(INSTR_INC)
BENCH_CXXFLAGS  += $(INSTR_INC)
ifneq ($(FUZZ_OUT),)
$(FUZZ_OUT)/obj/lib/kernel_quarter.o $(FUZZ_OUT)/obj/counted/kernel_quarter.o $(FUZZ_OUT)/obj/traced/kernel_quarter.o: $(QFOLD_H)
endif
ifneq ($(FWD),)
$(FWD)/lib/kernel_quarter.o: $(QFOLD_H)
endif

# ---- install ------------------------------------------------------------
install: $(HOST_LIB)
	install -d $(DESTDIR)$(PREFIX)/lib $(DESTDIR)$(PREFIX)/include/volshade $(DESTDIR)$(PREFIX)/lib/pkgconfig
	install -m 644 $(HOST_LIB) $(DESTDIR)$(PREFIX)/lib/libvolshade.a
	install -m 644 include/volshade.h $(DESTDIR)$(PREFIX)/include/volshade.h
	install -m 644 $(filter-out include/volshade/config.h,$(wildcard include/volshade/*.h)) $(DESTDIR)$(PREFIX)/include/volshade/
	VSH_CC="$(CC)" sh tools/gen-config.sh $(DESTDIR)$(PREFIX)/include/volshade/config.h -Iport -Iport/posix $(VSH_DEFS) -DVSH_OPT_ROM_TABLES=1
	sed -e 's|@PREFIX@|$(PREFIX)|g' -e 's|@VERSION@|$(shell sed -n 's/.*VSH_VERSION_STRING "\(.*\)"/\1/p' include/volshade.h)|g' \
	    tools/volshade.pc.in > $(DESTDIR)$(PREFIX)/lib/pkgconfig/volshade.pc

clean:
	rm -rf $(BUILD)
