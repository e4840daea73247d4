/* console_print.c - text on the bare-metal console: strings, decimal and hex numbers, and the final "halt N" line. */
#include "bm_runtime.h"

void bm_puts(const char *s)
{
    for (; *s != '\0'; ++s) {
        if (*s == '\n')
            bm_console_putc('\r');
        bm_console_putc(*s);
    }
}

void bm_put_u32(uint32_t v)
{
    char digits[10];
    unsigned n = 0;
    do {
        digits[n++] = (char)('0' + (char)(v % 10u));
        v /= 10u;
    } while (v != 0u);
    while (n > 0u)
        bm_console_putc(digits[--n]);
}

static char hex_digit(uint32_t nibble)
{
    return "0123456789abcdef"[nibble & 15u];
}

void bm_put_hex32(uint32_t v)
{
    int shift;
    for (shift = 28; shift >= 0; shift -= 4)
        bm_console_putc(hex_digit(v >> shift));
}

void bm_put_hex8(uint8_t v)
{
    bm_console_putc(hex_digit((uint32_t)v >> 4));
    bm_console_putc(hex_digit(v));
}

void bm_exit(int code)
{
    bm_puts("halt ");
    if (code < 0) {
        bm_console_putc('-');
        bm_put_u32(0u - (uint32_t)code);
    } else {
        bm_put_u32((uint32_t)code);
    }
    bm_puts("\n");
    bm_machine_halt();
}
