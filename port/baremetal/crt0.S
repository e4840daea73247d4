/* crt0.S - bare-metal start of the volshade MIPS images (gxemul testmips R3000, qemu Malta 4Kc).
 *
 * The loader jumps to _start with no stack.  In order: Status = 0 (kernel
 * mode, interrupts off, BEV clear so exceptions use the RAM vectors; on a
 * MIPS32 core this also clears ERL, so kuseg is mapped through the TLB);
 * $sp and $gp; .data copied from its ROM image; .bss cleared; the exception
 * stub written to the machine's vectors; the stack painted; bm_main(); and
 * bm_exit(its result).  MIPS I code, so one file serves the R3000 and the
 * MIPS32 boards; the machine's linker script gives the addresses (the
 * symbols are listed in port/baremetal/sections.ld).
 */
    .text
    .section .text.start, "ax", @progbits
    .globl _start
    .type _start, @function
    .set reorder
_start:
    mtc0    $zero, $12
    la      $sp, __stack_top
    la      $gp, _gp

    /* .data: word copy from its load address in ROM (both ends 4-aligned). */
    la      $t0, __data_load
    la      $t1, __data_start
    la      $t2, __data_end
1:  beq     $t1, $t2, 2f
    lw      $t3, 0($t0)
    addiu   $t0, $t0, 4
    sw      $t3, 0($t1)
    addiu   $t1, $t1, 4
    b       1b
2:
    /* .bss: zero words. */
    la      $t1, __bss_start
    la      $t2, __bss_end
3:  beq     $t1, $t2, 4f
    sw      $zero, 0($t1)
    addiu   $t1, $t1, 4
    b       3b
4:
    /* The four-word stub at the TLB-miss vector and the general vector. */
    la      $a0, __vector_tlb
    jal     bm_install_vector
    la      $a0, __vector_general
    jal     bm_install_vector

    jal     bm_stack_paint
    jal     bm_main
    move    $a0, $v0
    jal     bm_exit
5:  b       5b
    .size _start, . - _start

/* bm_install_vector(a0 = vector address): copies bm_vector_stub there. */
    .type bm_install_vector, @function
bm_install_vector:
    la      $t0, bm_vector_stub
    li      $t2, 4
6:  lw      $t1, 0($t0)
    addiu   $t0, $t0, 4
    sw      $t1, 0($a0)
    addiu   $a0, $a0, 4
    addiu   $t2, $t2, -1
    bnez    $t2, 6b
    jr      $ra
    .size bm_install_vector, . - bm_install_vector

/* Copied to the vectors: jumps to bm_exception_entry through $k0. */
    .set noreorder
bm_vector_stub:
    lui     $k0, %hi(bm_exception_entry)
    addiu   $k0, $k0, %lo(bm_exception_entry)
    jr      $k0
    nop
    .set reorder

/* Any exception: bm_exception_report(Cause, EPC, BadVAddr) on a fresh
 * stack frame at the top of the stack; it prints them and never returns. */
    .globl bm_exception_entry
    .type bm_exception_entry, @function
bm_exception_entry:
    mfc0    $a0, $13
    mfc0    $a1, $14
    mfc0    $a2, $8
    la      $sp, __stack_top
    addiu   $sp, $sp, -32
    jal     bm_exception_report
7:  b       7b
    .size bm_exception_entry, . - bm_exception_entry

/* bm_calibration_loop(a0 = n >= 1): exactly 3 n + 2 instructions from the first to the return
 * jump's delay slot (n loop passes of three, then jr and its nop), for relating a cycle
 * counter to instructions (docs/firmware-boot.md). */
    .globl bm_calibration_loop
    .type bm_calibration_loop, @function
    .set noreorder
bm_calibration_loop:
8:  addiu   $a0, $a0, -1
    bnez    $a0, 8b
    nop
    jr      $ra
    nop
    .set reorder
    .size bm_calibration_loop, . - bm_calibration_loop
