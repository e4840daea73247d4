/* vsh_port_target.h - port facts for MIPS32 cores (e.g. a 4Kc), either byte order. */
#ifndef VSH_PORT_TARGET_H
#define VSH_PORT_TARGET_H

#define VSH_PORT_NAME "mips32"

#if defined(__MIPSEB__)
#define VSH_PORT_BIG_ENDIAN 1
#elif defined(__MIPSEL__)
#define VSH_PORT_BIG_ENDIAN 0
#else
#error "port/mips32: neither __MIPSEB__ nor __MIPSEL__ is defined; build with a MIPS compiler or edit port/mips32/vsh_port_target.h"
#endif

/* A 4Kc-class core: on-chip 16 KiB data cache (4-way, 16-byte lines, which
 * no code depends on). */
#ifndef VSH_PORT_DCACHE_BYTES
#define VSH_PORT_DCACHE_BYTES 16384u
#endif

/* No table layout fits a 16 KiB L1 (budget.h): budget the tables against
 * the 64 KiB of L2 or on-chip SRAM a typical 4Kc board has. */
#ifndef VSH_PORT_TABLE_BUDGET
#define VSH_PORT_TABLE_BUDGET 65536u
#define VSH_PORT_TABLE_BUDGET_BEYOND_CACHE 1
#endif

#ifndef VSH_PORT_ASSERT_FAIL
#define VSH_PORT_ASSERT_FAIL(file, line) ((void)(file), (void)(line))
#endif

#endif /* VSH_PORT_TARGET_H */
