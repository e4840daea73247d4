# tools/variant/variant.mk - the accuracy variants (study code, tools/variant/): one build per (angle bits, entry bits), their archive for vsh, and the build matrix in make check-full.
#
#   make variant-matrix   every configuration: host build + tests/variant/test_variant.c,
#                         and the r3000-be build with the integer-only check (part of make check-full)
#   make variant-lib      the host archive of every configuration ($(HOST)/libvshvariant.a)
#
# Each configuration compiles tools/variant/*.c with -DVSHV_ANGLE_BITS=A -DVSHV_ENTRY_BITS=E;
# its symbols carry the prefix vshv_a<A>e<E>_, so all of them link into one program.  The host
# archive also holds the address-traced kernels (VSHV_TRACE_MEM) for the cache simulator.

VARIANT_ANGLES  := 6 7 8 9 10
VARIANT_ENTRIES := 8 16
VARIANT_CONFIGS := $(foreach a,$(VARIANT_ANGLES),$(foreach e,$(VARIANT_ENTRIES),a$(a)e$(e)))
VARIANT_SRC     := $(wildcard tools/variant/*.c)
VARIANT_HDRS    := $(wildcard tools/variant/*.h include/volshade/*.h src/cordic.h port/*.h)
variant_a = $(patsubst a%,%,$(firstword $(subst e, ,$(1))))
variant_e = $(lastword $(subst e, ,$(1)))

ifeq ($(TARGET),host)
VARIANT_HOST     := $(HOST)/variant
VARIANT_HOST_LIB := $(HOST)/libvshvariant.a
VARIANT_HOST_OBJ :=
VARIANT_TESTS    :=

define VARIANT_HOST_RULES
VARIANT_HOST_OBJ += $(patsubst tools/variant/%.c,$(VARIANT_HOST)/$(1)/$(1)_%.o,$(VARIANT_SRC)) $(VARIANT_HOST)/$(1)/$(1)_variant_kernels_traced.o
VARIANT_TESTS += $(VARIANT_HOST)/$(1)/test_variant

$(VARIANT_HOST)/$(1)/$(1)_%.o: tools/variant/%.c $(VARIANT_HDRS)
	@mkdir -p $$(@D)
	$$(CC) $$(CORE_CFLAGS) -DVSHV_ANGLE_BITS=$(call variant_a,$(1)) -DVSHV_ENTRY_BITS=$(call variant_e,$(1)) -c $$< -o $$@

$(VARIANT_HOST)/$(1)/$(1)_variant_kernels_traced.o: tools/variant/variant_kernels.c $(VARIANT_HDRS)
	@mkdir -p $$(@D)
	$$(CC) $$(CORE_CFLAGS) -DVSHV_TRACE_MEM -DVSHV_ANGLE_BITS=$(call variant_a,$(1)) -DVSHV_ENTRY_BITS=$(call variant_e,$(1)) -c $$< -o $$@

$(VARIANT_HOST)/$(1)/test_variant: tests/variant/test_variant.c $(patsubst tools/variant/%.c,$(VARIANT_HOST)/$(1)/$(1)_%.o,$(VARIANT_SRC)) $(HOST_LIB) $(VARIANT_HDRS)
	$$(CC) $$(TEST_CFLAGS) -Itools/variant -DVSHV_ANGLE_BITS=$(call variant_a,$(1)) -DVSHV_ENTRY_BITS=$(call variant_e,$(1)) \
	    $$< $(patsubst tools/variant/%.c,$(VARIANT_HOST)/$(1)/$(1)_%.o,$(VARIANT_SRC)) $$(HOST_LIB) -lcmocka -lm -o $$@
endef
$(foreach c,$(VARIANT_CONFIGS),$(eval $(call VARIANT_HOST_RULES,$(c))))

$(VARIANT_HOST_LIB): $(VARIANT_HOST_OBJ)
	@rm -f $@
	$(AR) rcs $@ $^

# vsh and the C++ tests link every configuration (tools/vsh/tradeoff*.cpp): the archive, then
# the library again for what the variants call in it (vsh_cos_q30, the CORDIC, material sizes).
TOOL_LIBS += $(VARIANT_HOST_LIB) $(HOST_LIB)
$(VSH) $(TEST_CXX_BIN): $(VARIANT_HOST_LIB)

.PHONY: variant-lib variant-matrix variant-host-tests
variant-lib: $(VARIANT_HOST_LIB)

variant-host-tests: $(VARIANT_TESTS)
	@failed=0; for t in $(VARIANT_TESTS); do echo "== $$t"; $$t || failed=1; done; \
	if [ $$failed -ne 0 ]; then echo "variant-matrix: host tests FAILED"; exit 1; fi

variant-matrix:
	@echo "== variant matrix: $(words $(VARIANT_CONFIGS)) configurations ($(VARIANT_CONFIGS))"
	@$(MAKE) --no-print-directory variant-host-tests
	@$(MAKE) --no-print-directory TARGET=r3000-be variant-firmware variant-intcheck
	@echo "variant-matrix: ok"

CHECK_FULL_STEPS += variant-matrix
endif

ifeq ($(TARGET),r3000-be)
VARIANT_FW     := $(FW)/variant
VARIANT_FW_OBJ :=

define VARIANT_FW_RULES
VARIANT_FW_OBJ += $(patsubst tools/variant/%.c,$(VARIANT_FW)/$(1)/$(1)_%.o,$(VARIANT_SRC))

$(VARIANT_FW)/$(1)/$(1)_%.o: tools/variant/%.c $(VARIANT_HDRS) $(wildcard port/$(FW_PORT)/*.h)
	@mkdir -p $$(@D)
	$$(FW_CC) $$(FW_CFLAGS) -DVSHV_ANGLE_BITS=$(call variant_a,$(1)) -DVSHV_ENTRY_BITS=$(call variant_e,$(1)) -c $$< -o $$@
endef
$(foreach c,$(VARIANT_CONFIGS),$(eval $(call VARIANT_FW_RULES,$(c))))

# Every configuration with the firmware library in one archive, so the integer-only check sees
# what the variants call in the library as defined and any other external as a violation.
VARIANT_FW_LIB := $(VARIANT_FW)/libvshvariant.a
VARIANT_FW_CHECK_LIB := $(VARIANT_FW)/libvshvariant-with-volshade.a

$(VARIANT_FW_LIB): $(VARIANT_FW_OBJ)
	@rm -f $@
	$(CROSS_COMPILE)ar rcs $@ $^

$(VARIANT_FW_CHECK_LIB): $(VARIANT_FW_OBJ) $(FW_OBJ)
	@rm -f $@
	$(CROSS_COMPILE)ar rcs $@ $^

.PHONY: variant-firmware variant-intcheck
variant-firmware: $(VARIANT_FW_LIB)

variant-intcheck: $(VARIANT_FW_CHECK_LIB)
	@sh tools/check-integer-only.sh $(VARIANT_FW_CHECK_LIB) $(CROSS_COMPILE)
endif
