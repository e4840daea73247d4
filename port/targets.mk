# targets.mk - the firmware targets: cross compiler, ISA flags, port, emulator.
#
# make TARGET=<name> builds build/<name>/libvolshade.a; the bare-metal targets also
# name the emulated machine their demo firmware boots on (FW_BOARD, FW_BOOT).  CROSS_COMPILE=
# overrides the tool prefix.  Every target is integer-only and freestanding.

FW_COMMON := -msoft-float -ffreestanding -mno-abicalls -fno-pic -G0 -fno-builtin

ifeq ($(TARGET),r3000-be)
CROSS_COMPILE ?= mips-linux-gnu-
FW_ARCH := -EB -march=r3000 -mfp32 $(FW_COMMON)
FW_PORT := r3000
FW_QEMU := qemu-mips -cpu 4Kc
endif

ifeq ($(TARGET),r3000-le)
CROSS_COMPILE ?= mipsel-linux-gnu-
FW_ARCH := -EL -march=r3000 -mfp32 $(FW_COMMON)
FW_PORT := r3000
FW_QEMU := qemu-mipsel -cpu 4Kc
endif

ifeq ($(TARGET),mips32-le)
CROSS_COMPILE ?= mipsel-linux-gnu-
FW_ARCH := -EL -march=mips32 $(FW_COMMON)
FW_PORT := mips32
FW_QEMU := qemu-mipsel -cpu 4Kc
endif

ifeq ($(TARGET),mips32-be)
CROSS_COMPILE ?= mips-linux-gnu-
FW_ARCH := -EB -march=mips32 $(FW_COMMON)
FW_PORT := mips32
FW_QEMU := qemu-mips -cpu 4Kc
endif

# The emulated machine each bare-metal image boots on (tools/firmware/firmware.mk):
# FW_BOARD names its console and halt (port/$(FW_PORT)/$(FW_BOARD).c) and its memory
# map (port/$(FW_PORT)/$(FW_BOARD).ld); FW_BOOT is the emulator's command line, the
# image last (FW_BOOT_FORMAT: bin, the raw ROM image, or elf; FW_BOOT_PREFIX glued
# before its path).  gxemul prints its
# console only to a terminal: tools/firmware/boot.sh runs it under a pty.  gxemul's
# raw-image syntax is ADDRESS:SKIP:ENTRY:FILE; 0x80100000 is the ROM origin of
# port/r3000/gxemul_testmips.ld.  Malta runs with -icount shift=0: one instruction per
# nanosecond of virtual time, so CP0 Count counts instructions (at a fixed ratio the demo
# measures) and every boot executes the same.
ifeq ($(TARGET),r3000-be)
FW_BOARD := gxemul_testmips
FW_BOOT := gxemul -q -E testmips -C R3000 -M 64
FW_BOOT_PREFIX := 0x80100000:0:0x80100000:
FW_BOOT_FORMAT := bin
endif
ifneq ($(filter $(TARGET),mips32-be mips32-le),)
FW_BOARD := malta
FW_BOOT := qemu-system-$(if $(filter %-le,$(TARGET)),mipsel,mips) -M malta -cpu 4Kc -m 64 -nographic -no-reboot \
           -net none -vga none -serial stdio -monitor none -icount shift=0 -kernel
FW_BOOT_PREFIX :=
FW_BOOT_FORMAT := elf
endif

# mips32-be is built for the bare-metal images only (make TARGET=mips32-be firmware-demo).
FW_TARGETS := r3000-be r3000-le mips32-le
