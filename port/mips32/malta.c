/* malta.c - the console (16550 UART) and halt (board reset) of qemu's Malta board, for the MIPS32 bare-metal image.
 *
 * The UART is at ISA I/O 0x3f8, physical 0x180003f8, reached uncached
 * through kseg1 with byte registers: wait for THR empty (line status +5,
 * bit 0x20), then store the byte at +0.  0x42 stored at 0xbf000500 (the
 * board's software reset register) resets it; qemu run with -no-reboot
 * then exits.
 */
#include "../baremetal/bm_runtime.h"

#define MALTA_UART_DATA ((volatile uint8_t *)0xb80003f8u)
#define MALTA_UART_LSR ((volatile uint8_t *)0xb80003fdu)
#define MALTA_UART_THR_EMPTY 0x20u
#define MALTA_SOFTRES ((volatile uint32_t *)0xbf000500u)
#define MALTA_SOFTRES_RESET 0x42u

const char bm_machine_name[] = "qemu Malta MIPS32 4Kc";

const int bm_have_cycle_counter = 1;

/* CP0 register 9, Count. */
uint32_t bm_cycle_counter(void)
{
    uint32_t count;
    __asm__ volatile("mfc0 %0, $9" : "=r"(count));
    return count;
}

void bm_console_putc(char c)
{
    while ((*MALTA_UART_LSR & MALTA_UART_THR_EMPTY) == 0u)
        ;
    *MALTA_UART_DATA = (uint8_t)c;
}

void bm_machine_halt(void)
{
    for (;;)
        *MALTA_SOFTRES = MALTA_SOFTRES_RESET;
}
