# options.mk - every shipped compile-time option at a non-default value, and the installed config.h.
#
#   make option-matrix   (a make check-full step) the library and its C tests built and run under each
#                        set of OPTION_SETS, each in its own build folder $(BUILD)/opt-<set>;
#                        VSH_OPT_ASSERT=1 cross-compiled for r3000-be too; then install-check
#   make install-check   installs the opt-nl6 build (VSH_OPT_NL_BITS=6) into $(BUILD)/install-check,
#                        compiles tests/options/installed_config.c against it (must agree with the
#                        archive) and again with -DVSH_OPT_NL_BITS=8 (must stop at config.h's #error)
#
# VSH_OPT_ROM_TABLES=0 is the RAM-table firmware image of make baremetal-check; the defaults are
# every other build's.
OPTION_SETS := nl6 ref fmt
OPTION_DEFS_nl6 := -DVSH_OPT_NL_BITS=6 -DVSH_OPT_SPEC_BITS=8 -DVSH_OPT_ASSERT=1 \
                   -DVSH_OPT_PAPER768_UNROLL=1 -DVSH_OPT_PAPER128_UNROLL=1 -DVSH_OPT_QUARTER_UNROLL=1 -DVSH_OPT_LUT_UNROLL=1 \
                   -DVSH_OPT_ZERO_CODE=0
OPTION_DEFS_ref := -DVSH_OPT_TUNED=0 -DVSH_OPT_PLAN_LAYOUTS=0x8u -DVSH_OPT_BUDGET_MATERIALS=8u
# the unpadded 257-word material rows (the default pads them to 512) with the tuned loops at their
# default blocks (and VSH_OPT_ZERO_CODE's default, 1)
OPTION_DEFS_fmt := -DVSH_OPT_MATERIAL_STRIDE_POW2=0
INSTALL_CHECK := $(BUILD)/install-check

.PHONY: option-matrix install-check
option-matrix:
	@for s in $(OPTION_SETS); do \
	    case $$s in nl6) defs="$(OPTION_DEFS_nl6)" ;; ref) defs="$(OPTION_DEFS_ref)" ;; fmt) defs="$(OPTION_DEFS_fmt)" ;; esac; \
	    echo "== option set $$s: $$defs"; \
	    $(MAKE) --no-print-directory BUILD=$(BUILD)/opt-$$s VSH_DEFS="$$defs" c-test > $(BUILD)/opt-$$s.log 2>&1 \
	        || { tail -40 $(BUILD)/opt-$$s.log; echo "option-matrix: FAILED under $$defs (log: $(BUILD)/opt-$$s.log)"; exit 1; }; \
	    echo "   $$(grep -c '^== ' $(BUILD)/opt-$$s.log) C test programs passed"; \
	done
	@echo "== VSH_OPT_ASSERT=1 cross-compiled for r3000-be"
	@$(MAKE) --no-print-directory TARGET=r3000-be BUILD=$(BUILD)/opt-assert VSH_DEFS=-DVSH_OPT_ASSERT=1 firmware \
	    > $(BUILD)/opt-assert.log 2>&1 || { tail -20 $(BUILD)/opt-assert.log; echo "option-matrix: FAILED (r3000-be, VSH_OPT_ASSERT=1)"; exit 1; }
	@$(MAKE) --no-print-directory install-check
	@echo "option-matrix: every option built and tested at a non-default value"

install-check:
	@$(MAKE) --no-print-directory BUILD=$(BUILD)/opt-nl6 VSH_DEFS="$(OPTION_DEFS_nl6)" \
	    DESTDIR=$(CURDIR)/$(INSTALL_CHECK) PREFIX=/usr install > /dev/null
	@$(CC) -std=c99 -Wall -Werror -DWANT_LEVELS=65 -I$(INSTALL_CHECK)/usr/include tests/options/installed_config.c \
	    $(INSTALL_CHECK)/usr/lib/libvolshade.a -o $(INSTALL_CHECK)/installed_config
	@$(INSTALL_CHECK)/installed_config
	@if $(CC) -std=c99 -DVSH_OPT_NL_BITS=8 -DWANT_LEVELS=257 -I$(INSTALL_CHECK)/usr/include -c tests/options/installed_config.c \
	        -o $(INSTALL_CHECK)/mismatch.o > $(INSTALL_CHECK)/mismatch.log 2>&1; then \
	    echo "install-check: FAILED: a build with VSH_OPT_NL_BITS=8 against the NL_BITS=6 install compiled"; exit 1; \
	fi
	@grep -q 'this volshade was built with VSH_OPT_NL_BITS=6' $(INSTALL_CHECK)/mismatch.log \
	    || { cat $(INSTALL_CHECK)/mismatch.log; echo "install-check: FAILED: no config.h #error"; exit 1; }
	@echo "install-check: the installed config.h records VSH_OPT_NL_BITS=6 and stops a build asking for 8"

CHECK_FULL_STEPS += option-matrix
