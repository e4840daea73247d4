/* vsh_port_target.h - port facts for MIPS32 cores (e.g. a 4Kc), either byte order. */
#ifndef VSH_PORT_TARGET_H
#define VSH_PORT_TARGET_H

#include <stdint.h>

#define VSH_PORT_NAME "mips32"

#if defined(__MIPSEB__)
#define VSH_PORT_BIG_ENDIAN 1
#elif defined(__MIPSEL__)
#define VSH_PORT_BIG_ENDIAN 0
#else
#error "port/mips32: neither __MIPSEB__ nor __MIPSEL__ is defined; build with a MIPS compiler or edit port/mips32/vsh_port_target.h"
#endif

/* A 4Kc-class core: on-chip 16 KiB 4-way data cache, 16-byte lines. */
#ifndef VSH_PORT_DCACHE_BYTES
#define VSH_PORT_DCACHE_BYTES 16384u
#endif
#ifndef VSH_PORT_DCACHE_LINE
#define VSH_PORT_DCACHE_LINE 16u
#endif
#define VSH_PORT_DCACHE_WAYS 4u
#define VSH_PORT_DCACHE_WRITE_THROUGH 0

/* No table layout fits a 16 KiB L1 (budget.h): budget the tables against
 * the 64 KiB of L2 or on-chip SRAM a typical 4Kc board has. */
#ifndef VSH_PORT_TABLE_BUDGET
#define VSH_PORT_TABLE_BUDGET 65536u
#define VSH_PORT_TABLE_BUDGET_BEYOND_CACHE 1
#endif

/* CP0 Count (register 9) counts every other pipeline cycle on most cores.
 * Reading it needs kernel mode: firmware has it, a Linux user process
 * (qemu-user) does not, so the self-test never calls it. */
#define VSH_PORT_HAVE_CYCLES 1
static inline uint32_t vsh_port_cycles(void)
{
    uint32_t count;
    __asm__ volatile("mfc0 %0, $9" : "=r"(count));
    return count;
}

#ifndef VSH_PORT_ASSERT_FAIL
#define VSH_PORT_ASSERT_FAIL(file, line) ((void)(file), (void)(line))
#endif

#endif /* VSH_PORT_TARGET_H */
