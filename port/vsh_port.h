/* vsh_port.h - the contract between the portable core and a target port.
 *
 * The core includes this file only.  It includes the target's
 * vsh_port_target.h (found through -Iport/<target>) and checks that the port
 * gave every required fact.  A port must define:
 *
 *   VSH_PORT_NAME            a string naming the port
 *   VSH_PORT_BIG_ENDIAN      1 or 0: the target's byte order
 *   VSH_PORT_DCACHE_BYTES    data-cache size the table layouts are sized against
 *   VSH_PORT_DCACHE_LINE     its line size in bytes
 *   VSH_PORT_ASSERT_FAIL(file, line)  called when an internal invariant fails
 *                            (only with VSH_OPT_ASSERT=1); may expand to nothing
 *
 * and may define VSH_PORT_HAVE_CYCLES 1 with uint32_t vsh_port_cycles(void),
 * and VSH_PORT_TABLE_BUDGET, the bytes the N.L tables may occupy (budget.h;
 * with VSH_PORT_TABLE_BUDGET_BEYOND_CACHE 1 when that is a level beyond the
 * data cache, e.g. an L2).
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
#ifndef VSH_PORT_DCACHE_LINE
#error "VSH_PORT_DCACHE_LINE missing: define the data-cache line size in port/<target>/vsh_port_target.h"
#endif
#ifndef VSH_PORT_ASSERT_FAIL
#error "VSH_PORT_ASSERT_FAIL(file, line) missing: define it (it may expand to nothing) in port/<target>/vsh_port_target.h"
#endif
#ifndef VSH_PORT_HAVE_CYCLES
#define VSH_PORT_HAVE_CYCLES 0
#endif
#ifndef VSH_PORT_TABLE_BUDGET_BEYOND_CACHE
#define VSH_PORT_TABLE_BUDGET_BEYOND_CACHE 0
#endif

#endif /* VSH_PORT_H */
