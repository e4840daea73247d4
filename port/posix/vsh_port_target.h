/* vsh_port_target.h - port facts for the host (POSIX, x86-64 or any gcc host). */
#ifndef VSH_PORT_TARGET_H
#define VSH_PORT_TARGET_H

#define VSH_PORT_NAME "posix"

#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__
#define VSH_PORT_BIG_ENDIAN 1
#else
#define VSH_PORT_BIG_ENDIAN 0
#endif

/* A modern L1 data cache: 32 KiB. */
#ifndef VSH_PORT_DCACHE_BYTES
#define VSH_PORT_DCACHE_BYTES 32768u
#endif

/* Tables are budgeted against a modern core's 256 KiB L2 (none fits the
 * 32 KiB L1 with room for the voxel stream). */
#ifndef VSH_PORT_TABLE_BUDGET
#define VSH_PORT_TABLE_BUDGET 262144u
#define VSH_PORT_TABLE_BUDGET_BEYOND_CACHE 1
#endif

/* Invariant failures trap; the core pulls in no stdio even here. */
#define VSH_PORT_ASSERT_FAIL(file, line) __builtin_trap()

#endif /* VSH_PORT_TARGET_H */
