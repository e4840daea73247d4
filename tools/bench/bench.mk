# bench.mk - `make bench` (issue 9): every kernel, VolPack and the memory floor under Google Benchmark; included by the Makefile.
#
#   make bench          installs missing packages (tools/install-deps.sh), builds the host library,
#                       the tool objects and build/bench/bench, then runs it on the sphere 128^3 and
#                       the CT head (the phantom when ../shared/data/cthead/ is absent): prints
#                       every table and writes build/bench/results.json
#   make bench-build    only builds build/bench/bench
#   BENCH_ARGS=...      more options for the run (build/bench/bench --help), e.g. BENCH_ARGS=--quick
#                       or BENCH_ARGS=--benchmark_filter=cthead/shade
#   make bench-frames   only the frames (issue 15): build/bench/frames renders the light and the view
#                       orbit of the CT head, the sphere and VolPack's brainsmall.den with volshade's
#                       run-length renderer and with VolPack, interleaved; prints the table, writes
#                       build/bench/frames_<volume>.png and merges frames[] into results.json.
#                       `make bench` runs it after the per-voxel part.  FRAMES_ARGS=... for its options
#                       (build/bench/frames --help), e.g. FRAMES_ARGS="--volumes sphere --rounds 1"
#
# Flags: plain -O2 (BENCH_OPT), no -march.  The library under test is the Makefile's
# build/host/libvolshade.a, built -O2 for generic x86-64; the benchmark's own timed loops (the floor,
# VolPack's lookup) get the same flags so every loop is compiled alike and the figures hold for any
# x86-64 host.  tools/bench/simd-report.sh shows that trad_float is scalar at -O2 and is not
# vectorized even at -O3 -march=native, so -march=native would not change that comparison either.
#
# Linked with the vsh tool archive (build/host/libvshtools.a: the GLM float reference, scenes and
# materials, volumes, the sphere and phantom generators, raw reading, statistics, tables, lights,
# PNG output; the linker takes only the parts used) and with build/host/libvolshade.a, -lvolpack
# -lbenchmark -lpthread.

BENCH_DIR      := $(BUILD)/bench
BENCH_OPT      ?= -O2
FRAMES_SRC     := $(wildcard tools/bench/frames_*.cpp)
BENCH_SRC      := $(filter-out $(FRAMES_SRC),$(wildcard tools/bench/*.cpp))
BENCH_OBJ      := $(patsubst tools/bench/%.cpp,$(BENCH_DIR)/obj/%.o,$(BENCH_SRC))
BENCH_BIN      := $(BENCH_DIR)/bench
# The frames binary: its own sources, the bench's machine description and CT head path, the same tool parts + PNG output.
FRAMES_OBJ     := $(patsubst tools/bench/%.cpp,$(BENCH_DIR)/obj/%.o,$(FRAMES_SRC)) \
                  $(patsubst %,$(BENCH_DIR)/obj/%.o,machine bench_volume json_file)
FRAMES_BIN     := $(BENCH_DIR)/frames
FRAMES_ARGS    ?=
BENCH_SIMD     := $(BENCH_DIR)/trad_float_simd.txt
BENCH_JSON     := $(BENCH_DIR)/results.json
BENCH_CXXFLAGS := -std=c++17 $(BENCH_OPT) -g -Wall -Wextra -Werror -Iinclude -Iport -Iport/posix -Itools/vsh -Itools/bench $(VSH_DEFS)
BENCH_LIBS     := -lvolpack -lbenchmark -lpthread -lm
BENCH_ARGS     ?=
BENCH_BUILD_TEXT = bench: $(CXX) -std=c++17 $(BENCH_OPT) (no -march); library under test: $(HOST_LIB), $(CC) $(OPT) (no -march); VolPack: the distribution's libvolpack (vpNormalIndex, vpShadeTable), its lookup loop compiled with the bench

.PHONY: bench bench-build bench-check bench-frames

bench-build: $(BENCH_BIN) $(FRAMES_BIN)

# The headers and libraries bench needs beyond the library's, each named with its Debian package.
bench-check:
	@missing=""; \
	for p in "volpack.h libvolpack1-dev" "benchmark/benchmark.h libbenchmark-dev" \
	         "nlohmann/json.hpp nlohmann-json3-dev" "CLI/CLI.hpp libcli11-dev" "glm/glm.hpp libglm-dev"; do \
	    set -- $$p; \
	    printf '#include <%s>\n' "$$1" | $(CXX) -x c++ -std=c++17 -E - >/dev/null 2>&1 || missing="$$missing $$2"; \
	done; \
	if [ -n "$$missing" ]; then \
	    echo "make bench: missing Debian packages:$$missing"; \
	    echo "  run: sudo apt-get install -y --no-install-recommends$$missing"; \
	    exit 1; \
	fi

bench: deps bench-check $(BENCH_BIN) $(BENCH_SIMD) $(FRAMES_BIN)
	@mkdir -p $(BENCH_DIR)
	VSH_SHARED_DIR=$${VSH_SHARED_DIR:-$(CURDIR)/../shared} $(BENCH_BIN) --json $(BENCH_JSON) \
	    --simd-report $(BENCH_SIMD) --build "$(BENCH_BUILD_TEXT)" $(BENCH_ARGS)
	VSH_SHARED_DIR=$${VSH_SHARED_DIR:-$(CURDIR)/../shared} $(FRAMES_BIN) --json $(BENCH_JSON) \
	    --png-dir $(BENCH_DIR) $(FRAMES_ARGS)

bench-frames: deps bench-check $(FRAMES_BIN)
	@mkdir -p $(BENCH_DIR)
	VSH_SHARED_DIR=$${VSH_SHARED_DIR:-$(CURDIR)/../shared} $(FRAMES_BIN) --json $(BENCH_JSON) \
	    --png-dir $(BENCH_DIR) $(FRAMES_ARGS)

$(BENCH_DIR)/obj/%.o: tools/bench/%.cpp $(wildcard tools/bench/*.hpp) $(wildcard tools/vsh/*/*.hpp) $(wildcard include/volshade/*.h include/*.h) | bench-check
	@mkdir -p $(@D)
	$(CXX) $(BENCH_CXXFLAGS) -c $< -o $@

$(BENCH_BIN): $(BENCH_OBJ) $(TOOL_ARCHIVE) $(HOST_LIB)
	$(CXX) $(BENCH_OBJ) $(TOOL_LINK) $(BENCH_LIBS) -o $@

$(FRAMES_BIN): $(FRAMES_OBJ) $(TOOL_ARCHIVE) $(HOST_LIB)
	$(CXX) $(FRAMES_OBJ) $(TOOL_LINK) -lvolpack -lm -o $@

$(BENCH_SIMD): $(HOST)/obj/host/kernel_trad_float.o src/host/kernel_trad_float.c tools/bench/simd-report.sh
	@mkdir -p $(@D)
	sh tools/bench/simd-report.sh $(HOST)/obj/host/kernel_trad_float.o src/host/kernel_trad_float.c \
	    $(CC) $(HOST_CFLAGS) > $@
