/* bm_runtime.h - what the bare-metal runtime (port/baremetal/, one console per machine) offers a firmware image.
 *
 * crt0.S calls bm_main() and passes its result to bm_exit().  The console is
 * a byte sink (gxemul's console device, Malta's 16550 UART); bm_exit prints
 * "halt N" as the image's last line, then stops the machine: neither
 * emulator turns the guest's status into its own exit status, so the host's
 * boot script reads it from that line.
 */
#ifndef VSH_BM_RUNTIME_H
#define VSH_BM_RUNTIME_H

#include <stddef.h>
#include <stdint.h>

/* The image's entry, called by crt0 on a painted stack. */
int bm_main(void);

/* Machine facts, one file per machine (port/r3000/gxemul_*.c, port/mips32/malta_*.c). */
void bm_console_putc(char c);
void bm_machine_halt(void) __attribute__((noreturn));
extern const char bm_machine_name[];
/* A free-running counter (MIPS32: CP0 Count, one tick per two cycles; under
 * qemu -icount shift=0 its rate against instructions is fixed, see
 * docs/firmware-boot.md), or 0 where the core has none (the R3000). */
extern const int bm_have_cycle_counter;
uint32_t bm_cycle_counter(void);
/* Runs exactly 3 n + 2 instructions (crt0.S), n >= 1. */
void bm_calibration_loop(uint32_t n);

/* Console text (console_print.c). */
void bm_puts(const char *s);
void bm_put_u32(uint32_t v);
void bm_put_hex32(uint32_t v); /* eight lower-case hex digits, no prefix */
void bm_put_hex8(uint8_t v);

/* Prints "halt N" and stops the machine. */
void bm_exit(int code) __attribute__((noreturn));

/* Exit code after a CPU exception (exception.c). */
#define BM_EXIT_EXCEPTION 3

/* Stack painting (stack_paint.c): crt0 paints the unused stack with a
 * pattern before bm_main; bm_stack_used() is the deepest the stack has
 * reached since, in bytes below __stack_top; bm_stack_size() its size. */
void bm_stack_paint(void);
uint32_t bm_stack_used(void);
uint32_t bm_stack_size(void);

#endif /* VSH_BM_RUNTIME_H */
