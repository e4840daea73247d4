# targets.mk - the firmware targets: cross compiler, ISA flags, port, emulator.
#
# make TARGET=<name> builds build/<name>/libvolshade.a.  CROSS_COMPILE=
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

FW_TARGETS := r3000-be r3000-le mips32-le
