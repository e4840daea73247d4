/* vsh_port.h - the contract between the portable core and a target port.
 *
 * The core includes this file only.  It includes the target's
 * vsh_port_target.h (found through -Iport/<target>) and checks that the port
 * gave every required fact.  A port must define these, and each has a reader:
 *
 *   VSH_PORT_NAME            a string naming the port; the MIPS self-test
 *                            (tests/target/selftest.c) prints it
 *   VSH_PORT_BIG_ENDIAN      1 or 0: the target's byte order; the self-test
 *                            prints it
 *   VSH_PORT_DCACHE_BYTES    the data-cache size; src/budget.c budgets the
 *                            N.L tables against it unless the port sets
 *                            VSH_PORT_TABLE_BUDGET
 *   VSH_PORT_ASSERT_FAIL(file, line)  what VSH_ASSERT (src/internal.h) calls
 *                            when an internal invariant fails (only with
 *                            VSH_OPT_ASSERT=1); may expand to nothing
 *
 * and may define VSH_PORT_TABLE_BUDGET, the bytes the N.L tables may occupy
 * (src/budget.c, volshade/budget.h; with VSH_PORT_TABLE_BUDGET_BEYOND_CACHE 1
 * when that is a level beyond the data cache, e.g. an L2, which budget.c's
 * compile-time check then allows), and VSH_PORT_DCACHE_WAY_BYTES, the bytes
 * of one way of the data cache (size / ways; default VSH_PORT_DCACHE_BYTES,
 * a direct-mapped cache such as the R3000 systems'): the period of its set
 * index, which the placement rule of vsh_placement.h colours buffers by.
 * The core does not read it; the R3000 demo firmware does
 * (tools/firmware/demo_main.c places its buffers by it).
 *
 * Nothing else is asked for, because nothing else is read.  The cache's line
 * size and associativity change no code (`vsh cacheprof` simulates a set of
 * geometries of its own, docs/cache-budget.md).  A cycle counter is a fact
 * of the machine, not of the port (the same R3000 code has none on gxemul
 * and CP0 Count on qemu's Malta): the bare-metal runtime's board file gives
 * it (bm_cycle_counter, port/baremetal/bm_runtime.h).
 */
#ifndef VSH_PORT_H
#define VSH_PORT_H

#include "vsh_port_target.h"

#ifndef VSH_PORT_NAME
#error "VSH_PORT_NAME missing: define it in port/<target>/vsh_port_target.h"
#endif
#ifndef VSH_PORT_BIG_ENDIAN
#error "VSH_PORT_BIG_ENDIAN missing: define it (1 or 0) in port/<target>/vsh_port_target.h"
#endif
#ifndef VSH_PORT_DCACHE_BYTES
#error "VSH_PORT_DCACHE_BYTES missing: define the data-cache size in port/<target>/vsh_port_target.h"
#endif
#ifndef VSH_PORT_ASSERT_FAIL
#error "VSH_PORT_ASSERT_FAIL(file, line) missing: define it (it may expand to nothing) in port/<target>/vsh_port_target.h"
#endif
#ifndef VSH_PORT_TABLE_BUDGET_BEYOND_CACHE
#define VSH_PORT_TABLE_BUDGET_BEYOND_CACHE 0
#endif
#ifndef VSH_PORT_DCACHE_WAY_BYTES
#define VSH_PORT_DCACHE_WAY_BYTES VSH_PORT_DCACHE_BYTES
#endif

#endif /* VSH_PORT_H */
