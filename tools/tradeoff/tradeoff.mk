# tradeoff.mk - `make tradeoff`: what accuracy costs (vsh tradeoff), and the MIPS runner it traces, included by the Makefile.
#
#   make tradeoff        host tool, variant archive, MIPS runners; then `vsh tradeoff` on the
#                        sphere, the phantom and (when present) the CT head into
#                        $(BUILD)/tradeoff/tradeoff.{txt,json,png}
#   TRADEOFF_ARGS=...    more options for vsh tradeoff (see vsh tradeoff --help)
#   make tradeoff-check  the quick run (`vsh tradeoff --quick`, small volumes, no MIPS), part of make check
#
# The runner is built by a recursive `make TARGET=r3000-be tradeoff-runner` with the firmware's
# flags, linking every variant configuration (tools/variant/variant.mk), the firmware library
# and the cross-check's runner objects (tools/crosscheck/crosscheck.mk).

TRADEOFF_DIR := $(BUILD)/tradeoff

ifeq ($(TARGET),r3000-be)
TRADEOFF_RUNNER := $(TRADEOFF_DIR)/$(TARGET)/variant_runner
TRADEOFF_RUNNER_OBJ := $(TRADEOFF_DIR)/$(TARGET)/variant_runner.o $(XC_FW)/runner_io.o $(XC_FW)/runner_mark.o \
                       $(XC_FW)/sys_linux_mips.o

$(TRADEOFF_DIR)/$(TARGET)/variant_runner.o: tools/tradeoff/variant_runner.c $(XC_HDRS) $(VARIANT_HDRS)
	@mkdir -p $(@D)
	$(FW_CC) $(XC_CFLAGS) -Itools/variant -c $< -o $@

# The link map gives the host each kernel object's .text range (qemu -dfilter).
$(TRADEOFF_RUNNER): $(TRADEOFF_RUNNER_OBJ) $(VARIANT_FW_LIB) $(FW_LIB)
	$(FW_CC) $(XC_CFLAGS) $(XC_LDFLAGS) -Wl,-Map,$@.map $(TRADEOFF_RUNNER_OBJ) $(VARIANT_FW_LIB) $(FW_LIB) -lgcc -o $@

.PHONY: tradeoff-runner
tradeoff-runner: $(TRADEOFF_RUNNER)
endif

ifeq ($(TARGET),host)
TRADEOFF_ARGS ?=
.PHONY: tradeoff tradeoff-build tradeoff-check

tradeoff-build:
	@$(MAKE) --no-print-directory all
	@$(MAKE) --no-print-directory TARGET=r3000-be firmware crosscheck-runners variant-firmware tradeoff-runner

tradeoff: deps
	@$(MAKE) --no-print-directory tradeoff-build
	@mkdir -p $(TRADEOFF_DIR)
	$(VSH) tradeoff --build $(BUILD) --json-file $(TRADEOFF_DIR)/tradeoff.json \
	    --plot $(TRADEOFF_DIR)/tradeoff.png $(TRADEOFF_ARGS) > $(TRADEOFF_DIR)/tradeoff.txt.part
	@mv $(TRADEOFF_DIR)/tradeoff.txt.part $(TRADEOFF_DIR)/tradeoff.txt
	@cat $(TRADEOFF_DIR)/tradeoff.txt

# About 5 s: a 48^3 sphere through all 43 configurations on the host, and their invariants.
tradeoff-check: all
	$(VSH) tradeoff --quick --no-target --check > /dev/null

CHECK_STEPS += tradeoff-check
endif
