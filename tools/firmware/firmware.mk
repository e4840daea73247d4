# firmware.mk - the bare-metal demo firmware: images per machine, their boot, and `make baremetal-check`; included by the Makefile.
#
#   make TARGET=r3000-be firmware-demo    gxemul testmips R3000 images (big-endian, -march=r3000)
#   make TARGET=mips32-be firmware-demo   qemu Malta 4Kc images (big-endian, -march=mips32); mips32-le too
#   make TARGET=<t> firmware-boot         the above, then boots each image (tools/firmware/boot.sh,
#                                         timeout 60 s each) and checks its console with build/host/fwcheck
#   make TARGET=<t> firmware-stack        the static stack bound of every public entry point and of the demo
#   make TARGET=<t> firmware-map          the ROM/RAM map of both demo images, section by section
#   make TARGET=r3000-be firmware-count   instructions per frame of the R3000 build at 128^3 (Malta, -icount)
#   make baremetal-check                  firmware-boot for every board target (make check: r3000-be; check-full: the others)
#
# Three images per target, in $(BUILD)/<target>/firmware/: demo-rom.elf (the ROM tables of
# volshade/rom.h), demo-ram.elf (tables built into RAM at run time), demo-fault.elf (a bad
# pointer handed to the library, which must end in the exception handler).  The images link
# their own copy of the library's objects, compiled with the firmware's flags plus
# -fcallgraph-info=su (the same code; the .ci files are the call graph with each function's
# stack frame, read by tools/firmware/stack_bound.py), and each function and object in its own
# section, so the link keeps only what the image reaches (--gc-sections).
FWD_TARGETS := r3000-be mips32-be mips32-le

ifneq ($(filter $(TARGET),$(FWD_TARGETS)),)
FWD        := $(FW)/firmware
FWD_CFLAGS := $(FW_CFLAGS) -Iport/baremetal -Itools/firmware -fcallgraph-info=su -ffunction-sections -fdata-sections
# The R3000 images place their buffers by the cache rule of port/vsh_placement.h (64 KiB
# direct-mapped D-cache, VSH_PORT_DCACHE_WAY_BYTES) and fwcheck checks the addresses they report;
# the Malta images keep the linker's .bss placement.
FWD_PLACED := $(if $(filter r3000-%,$(TARGET)),1,0)
FWD_DEMO_CFLAGS := $(FWD_CFLAGS) -DFW_DEMO_PLACED=$(FWD_PLACED)
FWD_PLACEMENT_CHECK := $(if $(filter 1,$(FWD_PLACED)),--placement)
FWD_LDFLAGS := -nostdlib -static -Wl,--build-id=none -Wl,--gc-sections -Lport/baremetal -T port/$(FW_PORT)/$(FW_BOARD).ld
FWD_LIB_OBJ := $(patsubst src/%.c,$(FWD)/lib/%.o,$(CORE_SRC))
FWD_ROM_OBJ := $(FWD)/lib/gen/vsh_rom_tables.o
FWD_RT_OBJ  := $(FWD)/rt/crt0.o $(FWD)/rt/console_print.o $(FWD)/rt/exception.o $(FWD)/rt/stack_paint.o \
               $(FWD)/rt/mem.o $(FWD)/rt/$(FW_BOARD).o
FWD_IMAGES  := $(FWD)/demo-rom.elf $(FWD)/demo-ram.elf $(FWD)/demo-fault.elf
FWD_LD_DEPS := port/$(FW_PORT)/$(FW_BOARD).ld port/baremetal/sections.ld
FWD_HDRS    := $(wildcard include/volshade/*.h src/*.h port/*.h port/$(FW_PORT)/*.h port/baremetal/*.h) \
               tools/firmware/demo_scene.h tools/crosscheck/frame_scene.h

.PHONY: firmware-demo firmware-boot
firmware-demo: $(FWD_IMAGES)
# Kept, not intermediate: the stack analysis reads their .ci files.
.SECONDARY: $(FWD_RT_OBJ) $(FWD)/demo-rom.o $(FWD)/demo-ram.o $(FWD)/demo-fault.o

$(FWD)/lib/%.o: src/%.c $(FWD_HDRS)
	@mkdir -p $(@D)
	$(FW_CC) $(FWD_CFLAGS) -c $< -o $@

$(FWD_ROM_OBJ): $(ROM_C)
	@mkdir -p $(@D)
	$(FW_CC) $(FWD_CFLAGS) -c $< -o $@

$(FWD)/rt/crt0.o: port/baremetal/crt0.S
	@mkdir -p $(@D)
	$(FW_CC) $(FW_ARCH) -c $< -o $@

$(FWD)/rt/%.o: port/baremetal/%.c $(FWD_HDRS)
	@mkdir -p $(@D)
	$(FW_CC) $(FWD_CFLAGS) -c $< -o $@

$(FWD)/rt/$(FW_BOARD).o: port/$(FW_PORT)/$(FW_BOARD).c $(FWD_HDRS)
	@mkdir -p $(@D)
	$(FW_CC) $(FWD_CFLAGS) -c $< -o $@

$(FWD)/demo-rom.o: tools/firmware/demo_main.c $(FWD_HDRS)
	@mkdir -p $(@D)
	$(FW_CC) $(FWD_DEMO_CFLAGS) -DFW_DEMO_ROM_TABLES=1 -c $< -o $@
$(FWD)/demo-ram.o: tools/firmware/demo_main.c $(FWD_HDRS)
	@mkdir -p $(@D)
	$(FW_CC) $(FWD_DEMO_CFLAGS) -DFW_DEMO_ROM_TABLES=0 -c $< -o $@
$(FWD)/demo-fault.o: tools/firmware/demo_main.c $(FWD_HDRS)
	@mkdir -p $(@D)
	$(FW_CC) $(FWD_DEMO_CFLAGS) -DFW_DEMO_ROM_TABLES=1 -DFW_DEMO_BAD_POINTER=1 -c $< -o $@

# The library objects go in as an archive, so an image holds only what it calls (the RAM
# variant links no ROM tables).
$(FWD)/libvolshade-fw.a: $(FWD_LIB_OBJ) $(FWD_ROM_OBJ)
	@rm -f $@
	$(CROSS_COMPILE)ar rcs $@ $^

$(FWD)/demo-%.elf: $(FWD)/demo-%.o $(FWD_RT_OBJ) $(FWD)/libvolshade-fw.a $(FWD_LD_DEPS)
	$(FW_CC) $(FW_CFLAGS) $(FWD_LDFLAGS) -Wl,-Map,$(@:.elf=.map) $(FWD_RT_OBJ) $< $(FWD)/libvolshade-fw.a -lgcc -o $@

# The ROM as a flash image would hold it (objcopy -O binary: .text, .rodata, the .data image;
# from the ROM origin of the linker script).  gxemul boots this (its ELF loader places .data
# at its RAM address, which would leave crt0's copy nothing to do); qemu's Malta loader takes
# the ELF at its load addresses, so there the copy is exercised too.
$(FWD)/demo-%.bin: $(FWD)/demo-%.elf
	$(CROSS_COMPILE)objcopy -O binary $< $@

# The static stack bound of an image (bm_main's reach; the renderer's span callback, called by
# vsh_render_rle_composite, bound to the one the demo passes), and the whole table of public
# entry points.  The bindings are keyed by calling function, not line: edits that move lines
# leave them alone, and firmware-boot first proves that (and that a new indirect call is refused).
FWD_CI = $(FWD_LIB_OBJ:.o=.ci) $(FWD_ROM_OBJ:.o=.ci) $(FWD_RT_OBJ:.o=.ci)
FWD_BIND := --bind vsh_render_rle_composite=tools/firmware/demo_main.c:fw_span

.PHONY: firmware-stack firmware-map
firmware-stack: $(FWD_IMAGES)
	@python3 tools/firmware/stack_bound.py --image-root bm_main $(FWD_BIND) $(filter-out $(FWD)/rt/crt0.ci,$(FWD_CI)) $(FWD)/demo-rom.ci

firmware-map: $(FWD_IMAGES)
	@for v in rom ram; do sh tools/firmware/memory_map.sh $(FWD)/demo-$$v.elf $(CROSS_COMPILE); done

# Instructions per frame of the R3000 build, for the R3000 cycle model's frame (docs/r3000-frame.md):
# the demo at 128^3 (frame 0 is then that frame, light move + vsh_render_rle) compiled for the
# R3000 and booted on Malta (its 4Kc runs MIPS I code) under qemu -icount, counted with CP0 Count
# and the calibration loop.  A measurement, not a check: the host checker knows the 64^3 scene only.
ifeq ($(TARGET),r3000-be)
FWD_COUNT_OBJ := $(FWD)/count/demo-128.o $(FWD)/count/malta.o $(filter-out $(FWD)/rt/$(FW_BOARD).o,$(FWD_RT_OBJ))
$(FWD)/count/demo-128.o: tools/firmware/demo_main.c $(FWD_HDRS)
	@mkdir -p $(@D)
	$(FW_CC) $(FWD_CFLAGS) -DFW_DEMO_ROM_TABLES=1 -DFW_DEMO_N=128u -DFW_DEMO_PLACED=0 -c $< -o $@
$(FWD)/count/malta.o: port/mips32/malta.c $(FWD_HDRS)
	@mkdir -p $(@D)
	$(FW_CC) $(FWD_CFLAGS) -c $< -o $@
$(FWD)/count/demo-128-malta.elf: $(FWD_COUNT_OBJ) $(FWD)/libvolshade-fw.a port/mips32/malta.ld port/baremetal/sections.ld
	$(FW_CC) $(FW_CFLAGS) $(subst $(FW_PORT)/$(FW_BOARD).ld,mips32/malta.ld,$(FWD_LDFLAGS)) $(FWD_COUNT_OBJ) \
	    $(FWD)/libvolshade-fw.a -lgcc -o $@

.PHONY: firmware-count
firmware-count: $(FWD)/count/demo-128-malta.elf
	@sh tools/firmware/boot.sh 60 $(FWD)/count/demo-128-malta.log qemu-system-mips -M malta -cpu 4Kc -m 64 \
	    -nographic -no-reboot -net none -vga none -serial stdio -monitor none -icount shift=0 -kernel $<
	@grep -E '^(volume|frame|count|calibration|stack|demo)' $(FWD)/count/demo-128-malta.log
endif

firmware-boot: $(FWD_IMAGES) $(FWD_IMAGES:.elf=.bin)
	@$(MAKE) --no-print-directory TARGET=host $(FWCHECK)
	@python3 tools/firmware/stack_bound.py --prove-it-fails --cc "$(FW_CC) $(FWD_CFLAGS)" \
	    $(filter-out $(FWD)/rt/crt0.ci,$(FWD_CI)) $(FWD)/demo-rom.ci
	@for v in rom ram; do \
	    bound=$$(python3 tools/firmware/stack_bound.py --image-root bm_main --root-only $(FWD_BIND) \
	             $(filter-out $(FWD)/rt/crt0.ci,$(FWD_CI)) $(FWD)/demo-$$v.ci) || exit 1; \
	    echo "== boot $(TARGET) demo-$$v.elf on $(FW_BOARD) (static stack bound $$bound bytes)"; \
	    sh tools/firmware/boot.sh 60 $(FWD)/demo-$$v.log $(FW_BOOT) $(FW_BOOT_PREFIX)$(FWD)/demo-$$v.$(FW_BOOT_FORMAT); st=$$?; \
	    $(FWCHECK) --log $(FWD)/demo-$$v.log --halt-status $$st --stack-bound $$bound $(FWD_PLACEMENT_CHECK) \
	        --png $(FWD)/demo-$$v.png || exit 1; \
	done
	@echo "== boot $(TARGET) demo-fault.elf on $(FW_BOARD)"; \
	sh tools/firmware/boot.sh 60 $(FWD)/demo-fault.log $(FW_BOOT) $(FW_BOOT_PREFIX)$(FWD)/demo-fault.$(FW_BOOT_FORMAT); st=$$?; \
	$(FWCHECK) --log $(FWD)/demo-fault.log --halt-status $$st --exception-at 0x00400000
endif

# The host checker: a program of its own (not a vsh subcommand, so its headers stay out of the
# tool's), with the tool's PNG writer and the host library.
FWCHECK     := $(BUILD)/host/fwcheck
FWCHECK_SRC := tools/firmware/fwcheck.cpp tools/firmware/fw_console.cpp tools/firmware/fw_placement.cpp
FWCHECK_VSH_OBJ := $(BUILD)/host/libvshtools.a
# TOOL_LINK names the variant archive too (tools/variant/variant.mk, included before this file):
# without it as a prerequisite a fresh tree's first firmware-boot fails to link fwcheck.
FWCHECK_VSH_OBJ += $(VARIANT_HOST_LIB)

ifeq ($(TARGET),host)
$(FWCHECK): $(FWCHECK_SRC) tools/firmware/fw_console.hpp tools/firmware/fw_placement.hpp tools/firmware/demo_scene.h tools/crosscheck/frame_scene.h port/vsh_placement.h \
            $(FWCHECK_VSH_OBJ) $(HOST_LIB)
	$(CXX) $(CXXFLAGS_TOOL) -Itools/firmware $(FWCHECK_SRC) $(TOOL_LINK) -o $@

# fwcheck's console reader and placement rule on made-up logs (one of make test's programs: this
# explicit rule, not the C++ tests' pattern, because it links those two files of fwcheck's).
FW_PLACEMENT_TEST_SRC := tools/firmware/fw_console.cpp tools/firmware/fw_placement.cpp
$(HOST)/tests/test_fw_placement: tests/test_fw_placement.cpp $(FW_PLACEMENT_TEST_SRC) tools/firmware/fw_console.hpp \
                                 tools/firmware/fw_placement.hpp port/vsh_placement.h $(TOOL_ARCHIVE) $(HOST_LIB)
	@mkdir -p $(@D)
	$(CXX) $(CXXFLAGS_TOOL) -Itools/firmware -Itests $< $(FW_PLACEMENT_TEST_SRC) $(TOOL_LINK) -lcmocka -o $@

.PHONY: baremetal-check
baremetal-check: deps
	@$(MAKE) --no-print-directory $(FWCHECK)
	@for t in $(FWD_TARGETS); do $(MAKE) --no-print-directory TARGET=$$t firmware-boot || exit 1; done

CHECK_STEPS += baremetal-check
endif
