# tests/fuzz/fuzz.mk - libFuzzer targets (clang, AddressSanitizer + UndefinedBehaviorSanitizer) for every reader and the C API.
#
#   make fuzz        each target for FUZZ_SECONDS (default 600), one after another; the grown
#                    corpus stays in $(BUILD)/fuzz/corpus/<target>/, crashes in .../artifacts/
#   make fuzz-smoke  (a make check step) every input of tests/fuzz/regressions/<target>/ once,
#                    then each target for a fixed number of runs from a fixed seed (FUZZ_SMOKE_RUNS_*,
#                    about 8 s each here; FUZZ_SMOKE_SECONDS, default 60, only caps a slow machine),
#                    so a clean tree gives the same verdict every time; the hunt is `make fuzz`
#
# The targets call the real readers: clang copies of the library (src/) and of the host-tool
# parts they reach (FUZZ_TOOL_LAYERS), built into $(BUILD)/fuzz/ and archived; the tool's own
# objects stay g++'s.  Seeds: tests/fuzz/corpus/<target>/ (read only; new inputs go to the build folder).

FUZZ_TARGETS       := raw nrrd nvol scene stack api nifti transfer dicom
FUZZ_SECONDS       ?= 600
FUZZ_SMOKE_SECONDS ?= 60
FUZZ_SMOKE_SEED    ?= 1
FUZZ_SMOKE_RUNS_raw   ?= 40000
FUZZ_SMOKE_RUNS_nrrd  ?= 20000
FUZZ_SMOKE_RUNS_nvol  ?= 25000
FUZZ_SMOKE_RUNS_scene ?= 50000
FUZZ_SMOKE_RUNS_stack ?= 600
FUZZ_SMOKE_RUNS_api   ?= 12000
FUZZ_SMOKE_RUNS_nifti ?= 20000
FUZZ_SMOKE_RUNS_transfer ?= 20000
FUZZ_SMOKE_RUNS_dicom ?= 800
FUZZ_OUT           := $(BUILD)/fuzz
FUZZ_CC            ?= clang
FUZZ_CXX           ?= clang++
FUZZ_SAN      := -fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all -fno-omit-frame-pointer -g -O1
FUZZ_INSTR    := $(FUZZ_SAN) -fsanitize=fuzzer-no-link
FUZZ_INC      := -Iinclude -Iport -Iport/posix
FUZZ_LIB_CFLAGS := -std=c99 -Wall -Wextra $(FUZZ_INC) -DVSH_OPT_ROM_TABLES=1 $(VSH_DEFS) $(FUZZ_INSTR)
FUZZ_CXXFLAGS   := -std=c++17 -Wall -Wextra $(FUZZ_INC) -Itools/vsh $(OIIO_CFLAGS) $(NIFTI_CFLAGS) $(VSH_DEFS) $(FUZZ_INSTR)
# libFuzzer's own limits: an input may take 20 s (a hang beyond), 2 GB of memory in all.
FUZZ_RUN_FLAGS := -timeout=20 -rss_limit_mb=2048 -max_len=8192 -print_final_stats=1
# Teem 1.12 leaks on several error paths (its gzip state, airArrays of failed parses); it is
# built without frame pointers, so LeakSanitizer cannot tell its leaks by their stacks: the NRRD
# target runs without leak detection (memory errors and crashes are still findings).
FUZZ_FLAGS_nrrd := -detect_leaks=0 -dict=tests/fuzz/nrrd.dict
FUZZ_ENV_nrrd   := ASAN_OPTIONS=detect_leaks=0
# Dictionaries (issue 21): nesting openers, header field spacings, device paths.
FUZZ_FLAGS_scene := -dict=tests/fuzz/scene.dict
FUZZ_FLAGS_dicom := -dict=tests/fuzz/dicom.dict

FUZZ_LIB_OBJ := $(patsubst src/%.c,$(FUZZ_OUT)/obj/lib/%.o,$(CORE_SRC) $(HOSTONLY_SRC)) \
                $(patsubst src/%.c,$(FUZZ_OUT)/obj/counted/%.o,$(COUNTED_SRC)) \
                $(patsubst src/%.c,$(FUZZ_OUT)/obj/traced/%.o,$(COUNTED_SRC)) \
                $(FUZZ_OUT)/obj/lib/gen/vsh_rom_tables.o
# The tool parts the readers reach: every layer of tools/vsh/LAYERS up to render (the layer
# check keeps those from including anything higher), so a new file there is fuzzed with no list
# to keep.
FUZZ_TOOL_TOP    := render
FUZZ_TOOL_LAYERS := $(shell awk '!/^\#/ && NF { print $$1 } $$1 == "$(FUZZ_TOOL_TOP)" { exit }' tools/vsh/LAYERS)
FUZZ_TOOL_SRC    := $(foreach l,$(FUZZ_TOOL_LAYERS),$(wildcard tools/vsh/$(l)/*.cpp))
FUZZ_TOOL_OBJ := $(patsubst tools/vsh/%.cpp,$(FUZZ_OUT)/obj/vsh/%.o,$(FUZZ_TOOL_SRC))
FUZZ_ARCHIVE  := $(FUZZ_OUT)/libvsh_fuzz.a
FUZZ_BINS     := $(addprefix $(FUZZ_OUT)/fuzz_,$(FUZZ_TARGETS))

.PHONY: fuzz fuzz-smoke fuzz-build
fuzz-build: $(FUZZ_BINS)

$(FUZZ_OUT)/obj/lib/%.o: src/%.c $(wildcard include/volshade/*.h src/*.h port/*.h port/posix/*.h)
	@mkdir -p $(@D)
	$(FUZZ_CC) $(FUZZ_LIB_CFLAGS) -c $< -o $@
$(FUZZ_OUT)/obj/counted/%.o: src/%.c $(wildcard include/volshade/*.h src/*.h)
	@mkdir -p $(@D)
	$(FUZZ_CC) $(FUZZ_LIB_CFLAGS) -DVSH_COUNT_MULS -c $< -o $@
$(FUZZ_OUT)/obj/traced/%.o: src/%.c $(wildcard include/volshade/*.h src/*.h)
	@mkdir -p $(@D)
	$(FUZZ_CC) $(FUZZ_LIB_CFLAGS) -DVSH_TRACE_MEM -c $< -o $@
$(FUZZ_OUT)/obj/lib/gen/vsh_rom_tables.o: $(ROM_C)
	@mkdir -p $(@D)
	$(FUZZ_CC) $(FUZZ_LIB_CFLAGS) -c $< -o $@
$(FUZZ_OUT)/obj/vsh/%.o: tools/vsh/%.cpp $(wildcard tools/vsh/*/*.hpp) $(wildcard include/volshade/*.h)
	@mkdir -p $(@D)
	$(FUZZ_CXX) $(FUZZ_CXXFLAGS) -c $< -o $@

$(FUZZ_ARCHIVE): $(FUZZ_LIB_OBJ) $(FUZZ_TOOL_OBJ)
	@rm -f $@
	$(AR) rcs $@ $^

$(FUZZ_OUT)/fuzz_%: tests/fuzz/fuzz_%.cpp tests/fuzz/fuzz_support.hpp $(FUZZ_ARCHIVE)
	$(FUZZ_CXX) $(FUZZ_CXXFLAGS) -fsanitize=fuzzer $< $(FUZZ_ARCHIVE) $(TOOL_LIBS) -o $@
$(FUZZ_OUT)/fuzz_api: tests/fuzz/fuzz_api.c $(FUZZ_ARCHIVE)
	@mkdir -p $(@D)
	$(FUZZ_CC) -std=c99 -Wall -Wextra $(FUZZ_INC) $(FUZZ_SAN) -fsanitize=fuzzer -c $< -o $(FUZZ_OUT)/fuzz_api.o
	$(FUZZ_CXX) $(FUZZ_SAN) -fsanitize=fuzzer $(FUZZ_OUT)/fuzz_api.o $(FUZZ_ARCHIVE) -o $@

# One target: $(1) name, $(2) seconds.  New inputs land in the build folder's corpus (first
# folder); the committed seeds are read only.
define fuzz_run
	@mkdir -p $(FUZZ_OUT)/corpus/$(1) $(FUZZ_OUT)/artifacts/$(1)
	@echo "== fuzz_$(1): at most $(2) s $(FUZZ_ONE_EXTRA)"
	@$(FUZZ_ENV_$(1)) $(FUZZ_OUT)/fuzz_$(1) $(FUZZ_RUN_FLAGS) $(FUZZ_FLAGS_$(1)) $(FUZZ_ONE_EXTRA) -max_total_time=$(2) -artifact_prefix=$(FUZZ_OUT)/artifacts/$(1)/ \
	    $(FUZZ_OUT)/corpus/$(1) tests/fuzz/corpus/$(1) < /dev/null > $(FUZZ_OUT)/fuzz_$(1).log 2>&1 \
	    || { tail -n 40 $(FUZZ_OUT)/fuzz_$(1).log; echo "fuzz_$(1): FINDING (input in $(FUZZ_OUT)/artifacts/$(1)/)"; exit 1; }
	@grep -E '^stat::number_of_executed_units|^Done ' $(FUZZ_OUT)/fuzz_$(1).log | tr '\n' ' '; echo
endef

# Every committed regression input, once each (a crash fixed must stay fixed).
define fuzz_regress
	@set -e; files=$$(find tests/fuzz/regressions/$(1) -type f ! -name README 2>/dev/null | sort); \
	if [ -n "$$files" ]; then \
	    echo "== fuzz_$(1): $$(echo "$$files" | wc -l) regression inputs"; \
	    $(FUZZ_ENV_$(1)) $(FUZZ_OUT)/fuzz_$(1) $(FUZZ_FLAGS_$(1)) $$files < /dev/null > $(FUZZ_OUT)/regress_$(1).log 2>&1 \
	        || { tail -n 40 $(FUZZ_OUT)/regress_$(1).log; echo "fuzz_$(1): a regression input fails again"; exit 1; }; \
	fi
endef

fuzz: $(FUZZ_BINS)
	@start=$$(date +%s); \
	$(foreach t,$(FUZZ_TARGETS),$(MAKE) --no-print-directory fuzz-one FUZZ_ONE=$(t) FUZZ_ONE_SECONDS=$(FUZZ_SECONDS) || exit 1;) \
	echo "make fuzz: $$(( $$(date +%s) - start )) s in all"

# The targets' smoke runs are independent (each its own corpus, artifact and log folders): the
# sub-make runs as many at once as make's -j allows, each one's lines printed together when it ends.
FUZZ_SMOKE_ONE := $(addprefix fuzz-smoke-,$(FUZZ_TARGETS))
.PHONY: $(FUZZ_SMOKE_ONE)
fuzz-smoke: $(FUZZ_BINS)
	@start=$$(date +%s); \
	$(MAKE) --no-print-directory --output-sync=target $(FUZZ_SMOKE_ONE) || exit 1; \
	echo "fuzz-smoke: every target and regression input clean, $$(( $$(date +%s) - start )) s"

$(FUZZ_SMOKE_ONE): fuzz-smoke-%: $(FUZZ_OUT)/fuzz_%
	@$(MAKE) --no-print-directory fuzz-one FUZZ_ONE=$* FUZZ_ONE_SECONDS=$(FUZZ_SMOKE_SECONDS) FUZZ_ONE_EXTRA='-seed=$(FUZZ_SMOKE_SEED) -runs=$(FUZZ_SMOKE_RUNS_$*)'

.PHONY: fuzz-one
fuzz-one:
	$(call fuzz_regress,$(FUZZ_ONE))
	$(call fuzz_run,$(FUZZ_ONE),$(FUZZ_ONE_SECONDS))

CHECK_STEPS += fuzz-smoke
