/* exception.c - the bare-metal exception report: cause, EPC and bad address on the console, then a non-zero exit.
 *
 * crt0.S's vector stub lands in bm_exception_entry, which calls this with
 * the CP0 registers Cause (13), EPC (14) and BadVAddr (8).  ExcCode is
 * Cause bits 6..2 on both the R3000 and MIPS32 cores; the names are the
 * MIPS32 ones (codes 0..13 mean the same on the R3000).
 */
#include "bm_runtime.h"

void bm_exception_report(uint32_t cause, uint32_t epc, uint32_t badvaddr) __attribute__((noreturn));

static const char *exception_name(uint32_t code)
{
    static const char *const names[14] = {
        "Int",  "Mod", "TLBL", "TLBS", "AdEL", "AdES", "IBE",
        "DBE",  "Sys", "Bp",   "RI",   "CpU",  "Ov",   "Tr",
    };
    return code < 14u ? names[code] : "other";
}

void bm_exception_report(uint32_t cause, uint32_t epc, uint32_t badvaddr)
{
    const uint32_t code = (cause >> 2) & 31u;
    bm_puts("\nexception ");
    bm_puts(exception_name(code));
    bm_puts(" cause=0x");
    bm_put_hex32(cause);
    bm_puts(" epc=0x");
    bm_put_hex32(epc);
    bm_puts(" badvaddr=0x");
    bm_put_hex32(badvaddr);
    bm_puts("\n");
    bm_exit(BM_EXIT_EXCEPTION);
}
