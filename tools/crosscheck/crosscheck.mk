# crosscheck.mk - the cross-check harness: its MIPS trace runners and `make crosscheck`, included by the Makefile.
#
#   make crosscheck            host tool + MIPS runners, then `vsh crosscheck` on the
#                              sphere and (when present) the CT head; JSON beside it
#   make crosscheck-selftest   the harness's own tests (`vsh crosscheck --self-test`)
#   make plan-cost             the shading plans' cost table (`vsh plan-cost`) of the
#                              scenes tools/scenes/cost_*.json; JSON beside it
#   make plan-proof            the proof that a scene pays only for its effects, on
#                              MIPS I instruction counts, and host = qemu bit for bit
#                              (`vsh plan-cost --prove`; part of make check)
#   XC_ARGS=...                more options for vsh crosscheck (see vsh crosscheck --help)
#
# The runners are built by a recursive `make TARGET=r3000-be crosscheck-runners`,
# so they get exactly the firmware's flags (FW_CFLAGS, port/targets.mk) and
# link build/r3000-be/libvolshade.a like tests/target/selftest.

XC_DIR   := $(BUILD)/crosscheck
XC_SRC   := tools/crosscheck
XC_HDRS  := $(wildcard $(XC_SRC)/*.h) tests/target/sys.h

ifeq ($(TARGET),r3000-be)
XC_FW        := $(XC_DIR)/$(TARGET)
XC_CFLAGS    := $(FW_CFLAGS) -Itests/target -I$(XC_SRC)
# trad_float's runner: the same flags, hard-float for the R3010 FPU.
XC_FP_CFLAGS := $(filter-out -msoft-float,$(XC_CFLAGS)) -mhard-float
XC_LDFLAGS   := -nostdlib -static -Wl,-e,vsh_selftest_start

XC_RUNNER_OBJ    := $(XC_FW)/trace_runner.o $(XC_FW)/runner_io.o $(XC_FW)/runner_mark.o \
                    $(XC_FW)/probe_kernel.o $(XC_FW)/sys_linux_mips.o
XC_RUNNER_FP_OBJ := $(XC_FW)/fp/trace_runner_fp.o $(XC_FW)/fp/runner_io.o $(XC_FW)/fp/runner_mark.o \
                    $(XC_FW)/fp/sys_linux_mips.o $(XC_FW)/fp/kernel_trad_float.o

.PHONY: crosscheck-runners
crosscheck-runners: $(XC_FW)/trace_runner $(XC_FW)/trace_runner_fp

$(XC_FW)/%.o: $(XC_SRC)/%.c $(XC_HDRS) $(wildcard include/volshade/*.h)
	@mkdir -p $(@D)
	$(FW_CC) $(XC_CFLAGS) -c $< -o $@

$(XC_FW)/sys_linux_mips.o: tests/target/sys_linux_mips.c tests/target/sys.h
	@mkdir -p $(@D)
	$(FW_CC) $(XC_CFLAGS) -c $< -o $@

$(XC_FW)/fp/%.o: $(XC_SRC)/%.c $(XC_HDRS) $(wildcard include/volshade/*.h)
	@mkdir -p $(@D)
	$(FW_CC) $(XC_FP_CFLAGS) -c $< -o $@

$(XC_FW)/fp/sys_linux_mips.o: tests/target/sys_linux_mips.c tests/target/sys.h
	@mkdir -p $(@D)
	$(FW_CC) $(XC_FP_CFLAGS) -c $< -o $@

$(XC_FW)/fp/kernel_trad_float.o: src/host/kernel_trad_float.c $(wildcard include/volshade/*.h src/*.h port/$(FW_PORT)/*.h)
	@mkdir -p $(@D)
	$(FW_CC) $(XC_FP_CFLAGS) -c $< -o $@

# The link maps give the harness each object's .text range (for qemu -dfilter).
$(XC_FW)/trace_runner: $(XC_RUNNER_OBJ) $(FW_LIB)
	$(FW_CC) $(XC_CFLAGS) $(XC_LDFLAGS) -Wl,-Map,$@.map $(XC_RUNNER_OBJ) $(FW_LIB) -lgcc -o $@

$(XC_FW)/trace_runner_fp: $(XC_RUNNER_FP_OBJ)
	$(FW_CC) $(XC_FP_CFLAGS) $(XC_LDFLAGS) -Wl,-Map,$@.map $(XC_RUNNER_FP_OBJ) -lgcc -o $@
endif

ifeq ($(TARGET),host)
XC_ARGS ?=
.PHONY: crosscheck crosscheck-selftest crosscheck-build

# The host tool includes the runners' job format and the probe kernel.
$(TOOL_OBJ): $(XC_HDRS)

crosscheck-build:
	@$(MAKE) --no-print-directory all
	@$(MAKE) --no-print-directory TARGET=r3000-be firmware crosscheck-runners

crosscheck: deps
	@$(MAKE) --no-print-directory crosscheck-build
	$(VSH) crosscheck --build $(BUILD) --json-file $(XC_DIR)/crosscheck.json $(XC_ARGS)

crosscheck-selftest: deps
	@$(MAKE) --no-print-directory crosscheck-build
	$(VSH) crosscheck --build $(BUILD) --self-test

# The cost table's scenes: ambient; diffuse, 1 and 3 lights; diffuse + specular; everything on.
PLAN_SCENES := $(sort $(wildcard tools/scenes/cost_*.json))
.PHONY: plan-cost plan-proof

plan-cost: deps
	@$(MAKE) --no-print-directory crosscheck-build
	$(VSH) plan-cost --build $(BUILD) --json-file $(XC_DIR)/plan-cost.json $(PLAN_SCENES)

plan-proof: deps
	@$(MAKE) --no-print-directory crosscheck-build
	$(VSH) plan-cost --build $(BUILD) --prove $(PLAN_SCENES)
endif
