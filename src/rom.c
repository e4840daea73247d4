/* rom.c - access to the build-time generated const tables (rom.h). */
#include "volshade/rom.h"
#include "internal.h"

#if VSH_OPT_ROM_TABLES
extern const vsh_q14 vsh_rom_paper768[VSH_PAPER768_ENTRIES];
extern const vsh_q14 vsh_rom_paper128[VSH_PAPER128_ENTRIES];
extern const vsh_q14 vsh_rom_quarter[VSH_QUARTER_ENTRIES];
#endif

const vsh_q14 *vsh_rom_tables(vsh_layout layout)
{
#if VSH_OPT_ROM_TABLES
    switch (layout) {
    case VSH_LAYOUT_PAPER768: return vsh_rom_paper768;
    case VSH_LAYOUT_PAPER128: return vsh_rom_paper128;
    case VSH_LAYOUT_QUARTER: return vsh_rom_quarter;
    }
#else
    (void)layout;
#endif
    return NULL;
}
