/* gxemul_testmips.c - the console and halt of gxemul's testmips machine, for the R3000 bare-metal image.
 *
 * Console device at physical 0x10000000, reached uncached through kseg1:
 * a byte stored at +0 is printed; any store to +0x10 halts the emulator.
 */
#include "../baremetal/bm_runtime.h"

#define GXEMUL_CONS_PUTC ((volatile uint8_t *)0xb0000000u)
#define GXEMUL_CONS_HALT ((volatile uint8_t *)0xb0000010u)

const char bm_machine_name[] = "gxemul testmips R3000";

/* The R3000 has no Count register. */
const int bm_have_cycle_counter = 0;

uint32_t bm_cycle_counter(void)
{
    return 0;
}

void bm_console_putc(char c)
{
    *GXEMUL_CONS_PUTC = (uint8_t)c;
}

void bm_machine_halt(void)
{
    for (;;)
        *GXEMUL_CONS_HALT = 0;
}
