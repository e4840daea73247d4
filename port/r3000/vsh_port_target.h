/* vsh_port_target.h - port facts for the MIPS R3000 (MIPS I), either byte order. */
#ifndef VSH_PORT_TARGET_H
#define VSH_PORT_TARGET_H

#define VSH_PORT_NAME "r3000"

#if defined(__MIPSEB__)
#define VSH_PORT_BIG_ENDIAN 1
#elif defined(__MIPSEL__)
#define VSH_PORT_BIG_ENDIAN 0
#else
#error "port/r3000: neither __MIPSEB__ nor __MIPSEL__ is defined; build with a MIPS compiler or edit port/r3000/vsh_port_target.h"
#endif

/* The R3000 has no on-chip cache: systems put external direct-mapped,
 * write-through caches beside it (DECstation 3100: 64 KiB data cache with
 * one-word lines and a 4-entry write buffer; `vsh cacheprof` simulates that
 * geometry).  Override the size for your board with -D or in your
 * VSH_CONFIG_FILE. */
#ifndef VSH_PORT_DCACHE_BYTES
#define VSH_PORT_DCACHE_BYTES 65536u
#endif

/* Diagnostics default to nothing (no stdio in firmware); define your own
 * VSH_PORT_ASSERT_FAIL(file, line) with -D to route them. */
#ifndef VSH_PORT_ASSERT_FAIL
#define VSH_PORT_ASSERT_FAIL(file, line) ((void)(file), (void)(line))
#endif

#endif /* VSH_PORT_TARGET_H */
