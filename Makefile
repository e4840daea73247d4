# Makefile - volshade: the firmware library, its host tools and every test.
#
#   make            host library and tools into build/host/
#   make check      every test (installs missing Debian packages first)
#   make demo       the main job: normalize, shade with every kernel, compare
#   make install    PREFIX=/usr/local DESTDIR= : library, headers, pkg-config
#   make clean
#
# One configuration point: options with -D in VSH_DEFS (see
# include/volshade/options.h); port facts in port/<target>/.

PREFIX  ?= /usr/local
DESTDIR ?=
BUILD   ?= build
HOST    := $(BUILD)/host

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
OPT     ?= -O2
VSH_DEFS ?=
CORE_CFLAGS := -std=c99 $(OPT) $(WARN) -ffreestanding -Iinclude -Iport -Iport/posix $(VSH_DEFS)
HOST_CFLAGS := -std=c99 $(OPT) $(WARN) -Iinclude -Iport -Iport/posix $(VSH_DEFS)
TEST_CFLAGS := -std=c99 $(OPT) -g -Wall -Wextra -Werror -Iinclude -Iport -Iport/posix -Itests $(VSH_DEFS)
CXXFLAGS_TOOL := -std=c++17 $(OPT) -g -Wall -Wextra -Werror -Iinclude -Iport -Iport/posix -Itools/vsh

# The firmware core: freestanding, integer-only.
CORE_SRC := $(wildcard src/*.c)
# Host-only float paths (volshade/host.h) and the mult counter.
HOSTONLY_SRC := $(wildcard src/host/*.c)
# Kernel sources compiled a second time with VSH_COUNT_MULS (volshade/mulcount.h).
COUNTED_SRC := src/kernel_paper768.c src/kernel_paper128.c src/kernel_quarter.c \
               src/kernel_lut.c src/kernel_trad_fixed.c src/host/kernel_trad_float.c

CORE_OBJ     := $(patsubst src/%.c,$(HOST)/obj/%.o,$(CORE_SRC))
HOSTONLY_OBJ := $(patsubst src/host/%.c,$(HOST)/obj/host/%.o,$(HOSTONLY_SRC))
COUNTED_OBJ  := $(patsubst src/%.c,$(HOST)/obj-counted/%.o,$(COUNTED_SRC))
ROM_C        := $(HOST)/gen/vsh_rom_tables.c
ROM_OBJ      := $(HOST)/obj/gen/vsh_rom_tables.o
HOST_LIB     := $(HOST)/libvolshade.a

# The build-time table generator runs the library's own integer builder.
GENTABLES_SRC := tools/gentables/gentables.c src/tables.c src/trig.c src/status.c
GENTABLES     := $(HOST)/gentables

TOOL_SRC := $(wildcard tools/vsh/*.cpp)
TOOL_OBJ := $(patsubst tools/vsh/%.cpp,$(HOST)/obj/vsh/%.o,$(TOOL_SRC))
VSH      := $(HOST)/vsh
OIIO_CFLAGS = $(shell pkg-config --cflags OpenImageIO 2>/dev/null)
OIIO_LIBS   = $(shell pkg-config --libs OpenImageIO 2>/dev/null)

TEST_SRC := $(wildcard tests/test_*.c)
TEST_BIN := $(patsubst tests/%.c,$(HOST)/tests/%,$(TEST_SRC))
TEST_SUPPORT := $(wildcard tests/support/*.c)

.PHONY: all lib tools deps check test demo install clean
.DEFAULT_GOAL := all

all: lib tools

deps:
	@sh tools/install-deps.sh --quiet

lib: $(HOST_LIB)
tools: $(VSH)

# ---- host library -------------------------------------------------------
$(HOST)/obj/%.o: src/%.c
	@mkdir -p $(@D)
	$(CC) $(CORE_CFLAGS) -DVSH_OPT_ROM_TABLES=1 -c $< -o $@

$(HOST)/obj/host/%.o: src/host/%.c
	@mkdir -p $(@D)
	$(CC) $(HOST_CFLAGS) -c $< -o $@

$(HOST)/obj-counted/%.o: src/%.c
	@mkdir -p $(@D)
	$(CC) $(HOST_CFLAGS) -DVSH_COUNT_MULS -c $< -o $@

$(GENTABLES): $(GENTABLES_SRC) $(wildcard include/volshade/*.h) $(wildcard src/*.h)
	@mkdir -p $(@D)
	$(CC) $(HOST_CFLAGS) -DVSH_OPT_ROM_TABLES=0 $(GENTABLES_SRC) -o $@

$(ROM_C): $(GENTABLES)
	@mkdir -p $(@D)
	$(GENTABLES) -o $@

$(ROM_OBJ): $(ROM_C)
	@mkdir -p $(@D)
	$(CC) $(CORE_CFLAGS) -DVSH_OPT_ROM_TABLES=1 -c $< -o $@

$(HOST_LIB): $(CORE_OBJ) $(HOSTONLY_OBJ) $(COUNTED_OBJ) $(ROM_OBJ)
	@rm -f $@
	$(AR) rcs $@ $^

$(CORE_OBJ) $(HOSTONLY_OBJ) $(COUNTED_OBJ): $(wildcard include/volshade/*.h include/*.h src/*.h port/*.h port/posix/*.h)

# ---- host tool ----------------------------------------------------------
$(HOST)/obj/vsh/%.o: tools/vsh/%.cpp $(wildcard tools/vsh/*.hpp) $(wildcard include/volshade/*.h)
	@mkdir -p $(@D)
	$(CXX) $(CXXFLAGS_TOOL) $(OIIO_CFLAGS) -c $< -o $@

$(VSH): $(TOOL_OBJ) $(HOST_LIB)
	$(CXX) $(TOOL_OBJ) $(HOST_LIB) $(OIIO_LIBS) -o $@

# ---- tests --------------------------------------------------------------
$(HOST)/tests/%: tests/%.c $(TEST_SUPPORT) $(HOST_LIB) $(wildcard tests/support/*.h)
	@mkdir -p $(@D)
	$(CC) $(TEST_CFLAGS) $< $(TEST_SUPPORT) $(HOST_LIB) -lcmocka -lm -o $@

test: $(TEST_BIN)
	@failed=0; for t in $(TEST_BIN); do \
	    echo "== $$t"; \
	    VSH_SHARED_DIR=$(CURDIR)/../shared $$t || failed=1; \
	done; \
	if [ $$failed -ne 0 ]; then echo "make check: FAILED"; exit 1; fi

check: deps
	@$(MAKE) --no-print-directory all
	@$(MAKE) --no-print-directory test

demo: deps
	@$(MAKE) --no-print-directory all
	$(VSH) demo --out $(BUILD)/demo

# ---- install ------------------------------------------------------------
install: $(HOST_LIB)
	install -d $(DESTDIR)$(PREFIX)/lib $(DESTDIR)$(PREFIX)/include/volshade $(DESTDIR)$(PREFIX)/lib/pkgconfig
	install -m 644 $(HOST_LIB) $(DESTDIR)$(PREFIX)/lib/libvolshade.a
	install -m 644 include/volshade.h $(DESTDIR)$(PREFIX)/include/volshade.h
	install -m 644 include/volshade/*.h $(DESTDIR)$(PREFIX)/include/volshade/
	sed -e 's|@PREFIX@|$(PREFIX)|g' -e 's|@VERSION@|$(shell sed -n 's/.*VSH_VERSION_STRING "\(.*\)"/\1/p' include/volshade.h)|g' \
	    tools/volshade.pc.in > $(DESTDIR)$(PREFIX)/lib/pkgconfig/volshade.pc

clean:
	rm -rf $(BUILD)
