/* gxemul_testmips.ld - memory map of the R3000 image on gxemul's testmips machine (run with -M 64).
 *
 * The whole machine is RAM at kseg0 0x80000000; the image treats its first
 * part as ROM (the ELF loader writes code, rodata and the .data image there)
 * and the rest as RAM.  Below 0x80100000: the exception vectors (R3000:
 * UTLB miss 0x80000000, general 0x80000080).
 */
MEMORY
{
    ROM (rx)  : ORIGIN = 0x80100000, LENGTH = 3M
    RAM (rwx) : ORIGIN = 0x80400000, LENGTH = 60M
}
STACK_BYTES = 64K;
__vector_tlb = 0x80000000;
__vector_general = 0x80000080;
INCLUDE sections.ld
