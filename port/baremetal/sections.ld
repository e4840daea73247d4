/* sections.ld - the sections of a volshade bare-metal image, included by each machine's linker script.
 *
 * The machine's script defines the MEMORY regions ROM and RAM, and
 * STACK_BYTES, __vector_tlb and __vector_general.  ROM: the start code,
 * .text, .rodata (the ROM tables of volshade/rom.h first, each 64-byte
 * aligned for the cache placement rule), then the load
 * image of .data.  RAM: .data (copied by crt0), .bss (cleared by crt0; the
 * demo's work buffers live here), then the stack, growing down from
 * __stack_top.  Symbols for crt0.S: __data_load, __data_start, __data_end,
 * __bss_start, __bss_end, __stack_bottom, __stack_top, _gp.
 */
ENTRY(_start)

SECTIONS
{
    .text : {
        KEEP(*(.text.start))
        *(.text .text.*)
    } > ROM

    /* The ROM tables of volshade/rom.h each on a 64-byte boundary: the cache
     * placement rule (port/vsh_placement.h) colours in 64-byte units from
     * the tables' address, so lines of up to 64 bytes never straddle the
     * tables and a neighbour (7 B to 62 B of padding). */
    .rodata : ALIGN(64) {
        . = ALIGN(64);
        *(.rodata.vsh_rom_quarter)
        . = ALIGN(64);
        *(.rodata.vsh_rom_paper128)
        . = ALIGN(64);
        *(.rodata.vsh_rom_paper768)
        *(.rodata .rodata.*)
        . = ALIGN(8);
    } > ROM

    .data : ALIGN(8) {
        __data_start = .;
        *(.data .data.* .sdata .sdata.*)
        . = ALIGN(8);
        __data_end = .;
    } > RAM AT > ROM
    __data_load = LOADADDR(.data);

    .bss (NOLOAD) : ALIGN(8) {
        __bss_start = .;
        *(.sbss .sbss.* .bss .bss.* COMMON)
        . = ALIGN(8);
        __bss_end = .;
    } > RAM

    .stack (NOLOAD) : ALIGN(16) {
        __stack_bottom = .;
        . += STACK_BYTES;
        __stack_top = .;
    } > RAM

    _gp = __data_start + 0x7ff0;

    /DISCARD/ : { *(.MIPS.abiflags) *(.reginfo) *(.pdr) *(.comment) *(.note.*) *(.gnu.attributes) }
}
