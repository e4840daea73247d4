/* malta.ld - memory map of the MIPS32 image on qemu's Malta board (run with -m 64).
 *
 * RAM at kseg0 0x80000000; qemu's boot stub in flash jumps to the ELF entry
 * and keeps its environment near 0x80002000, below the image.  The first
 * part of the image's memory is treated as ROM (code, rodata, the .data
 * image), the rest as RAM.  MIPS32 vectors with Status.BEV = 0: TLB refill
 * 0x80000000, general 0x80000180.
 */
MEMORY
{
    ROM (rx)  : ORIGIN = 0x80100000, LENGTH = 3M
    RAM (rwx) : ORIGIN = 0x80400000, LENGTH = 60M
}
STACK_BYTES = 64K;
__vector_tlb = 0x80000000;
__vector_general = 0x80000180;
INCLUDE sections.ld
