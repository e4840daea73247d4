/* budget.h - the table layout chosen for the target's cache budget.
 *
 * The paper's rule: a table pays only while it stays in cache.  Each port
 * states its data cache (port/<target>/vsh_port_target.h) and may set
 * VSH_PORT_TABLE_BUDGET, the bytes the N.L tables may occupy (default: the
 * data-cache size less the material table of VSH_OPT_BUDGET_MATERIALS
 * materials).  At build time the library picks the unfolded-most layout that
 * fits - paper768, else paper128, else quarter (fewest index operations
 * first) - and asserts at compile time that it fits; a budget nothing fits is
 * a build error naming the port file.  R3000 (64 KiB): quarter.  MIPS32
 * 4Kc (16 KiB): none fits, so port/mips32 budgets its tables against the
 * 64 KiB a typical board's L2 or SRAM gives.  The measured trade-off
 * (misses and cycles per voxel by layout and cache) is in
 * docs/cache-budget.md.
 */
#ifndef VSH_BUDGET_H
#define VSH_BUDGET_H

#include "volshade/tables.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The layout the library was built to prefer for this target's cache. */
vsh_layout vsh_budget_layout(void);

/* The bytes the build budgeted for the tables (VSH_PORT_TABLE_BUDGET). */
size_t vsh_budget_bytes(void);

#ifdef __cplusplus
}
#endif

#endif /* VSH_BUDGET_H */
