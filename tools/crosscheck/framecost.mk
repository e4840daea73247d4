# framecost.mk - the R3000 frame (issue 15): the MIPS frame runner in two builds and `make framecost`, included by the Makefile after crosscheck.mk.
#
#   make framecost        host tool + both frame runners, then `vsh framecost`: the
#                         modelled R3000 cycles of one 128^3 sphere frame at 128^2,
#                         split into traversal, shading, compositing and warp;
#                         JSON in build/framecost/frames_r3000.json
#   FC_ARGS=...           more options for vsh framecost (see vsh framecost --help)
#
# frame_runner links the firmware library as it is.  frame_runner_ool links the
# same library with render_rle.c and render_warp.c compiled again so that every
# function stays out of line (always_inline read as noinline, GCC's own inlining
# of small and called-once functions off): the trace then names each part by
# its function.  Both are built by a recursive `make TARGET=r3000-be
# framecost-runners` with the firmware's flags.

FC_DIR := $(BUILD)/framecost

ifeq ($(TARGET),r3000-be)
FC_OOL_FLAGS := -Dalways_inline=noinline -Wno-attributes -fno-inline-small-functions -fno-inline-functions \
                -fno-inline-functions-called-once
FC_RUNNER_OBJ := $(XC_FW)/frame_runner.o $(XC_FW)/runner_io.o $(XC_FW)/runner_mark.o $(XC_FW)/sys_linux_mips.o
FC_OOL_OBJ    := $(XC_FW)/ool/render_rle.o $(XC_FW)/ool/render_warp.o

.PHONY: framecost-runners
framecost-runners: $(XC_FW)/frame_runner $(XC_FW)/frame_runner_ool

$(XC_FW)/ool/%.o: src/%.c $(wildcard include/volshade/*.h src/*.h port/*.h port/$(FW_PORT)/*.h)
	@mkdir -p $(@D)
	$(FW_CC) $(FW_CFLAGS) $(FC_OOL_FLAGS) -c $< -o $@

$(XC_FW)/frame_runner: $(FC_RUNNER_OBJ) $(FW_LIB)
	$(FW_CC) $(XC_CFLAGS) $(XC_LDFLAGS) -Wl,-Map,$@.map $(FC_RUNNER_OBJ) $(FW_LIB) -lgcc -o $@

# The out-of-line objects come before the archive, so its render_rle.o and
# render_warp.o are never pulled in.
$(XC_FW)/frame_runner_ool: $(FC_RUNNER_OBJ) $(FC_OOL_OBJ) $(FW_LIB)
	$(FW_CC) $(XC_CFLAGS) $(XC_LDFLAGS) -Wl,-Map,$@.map $(FC_RUNNER_OBJ) $(FC_OOL_OBJ) $(FW_LIB) -lgcc -o $@
endif

ifeq ($(TARGET),host)
FC_ARGS ?=
.PHONY: framecost

framecost: deps
	@$(MAKE) --no-print-directory all
	@$(MAKE) --no-print-directory TARGET=r3000-be firmware framecost-runners
	$(VSH) framecost --build $(BUILD) --json-file $(FC_DIR)/frames_r3000.json $(FC_ARGS)
endif
