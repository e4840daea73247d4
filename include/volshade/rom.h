/* rom.h - the layout tables as const arrays, generated at build time.
 *
 * tools/gentables runs the library's own integer table builder on the host
 * and writes build/<target>/gen/vsh_rom_tables.c; a build that defines
 * VSH_OPT_ROM_TABLES=1 compiles it in, so firmware can shade straight from
 * ROM (flash) with no RAM for tables.  tests/test_tables.c checks the arrays
 * bit for bit against vsh_tables_build.
 */
#ifndef VSH_ROM_H
#define VSH_ROM_H

#include "volshade/tables.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The layout's const tables, or NULL when the library was built without ROM
 * tables or the layout is unknown. */
const vsh_q14 *vsh_rom_tables(vsh_layout layout);

#ifdef __cplusplus
}
#endif

#endif /* VSH_ROM_H */
