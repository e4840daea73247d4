/* options.h - volshade's compile-time options, each with its documented default.
 *
 * Set an option with -D on the command line, or put the #defines in a header of
 * your own and build with -DVSH_CONFIG_FILE='"my_volshade_config.h"'; it is read
 * first.  Every option is named VSH_OPT_*: `grep VSH_OPT_ include/` lists them.
 * Facts about the platform (byte order, caches, cycle counter, assert hook) are
 * not options: they live in port/<target>/vsh_port_target.h.
 */
#ifndef VSH_OPTIONS_H
#define VSH_OPTIONS_H

#ifdef VSH_CONFIG_FILE
#include VSH_CONFIG_FILE
#endif

/* VSH_OPT_NL_BITS: the material table resolves N.L in [0, 1] into
 * 2^VSH_OPT_NL_BITS + 1 levels (level i means N.L = i / 2^bits).  8 gives 257
 * levels, one per output colour step; the table then holds 257 words (1028
 * bytes) per material.  Range 4..9 (the exact integer shade arithmetic of
 * material.c needs 2^(23 + bits) * 255 < 2^32). */
#ifndef VSH_OPT_NL_BITS
#define VSH_OPT_NL_BITS 8
#endif
#if VSH_OPT_NL_BITS < 4 || VSH_OPT_NL_BITS > 9
#error "VSH_OPT_NL_BITS must be 4..9: set it in your VSH_CONFIG_FILE or with -D"
#endif

/* VSH_OPT_ASSERT: 1 compiles the library's internal invariant checks
 * (VSH_ASSERT, routed to the port's assert hook); 0 (release) removes them. */
#ifndef VSH_OPT_ASSERT
#define VSH_OPT_ASSERT 0
#endif

/* VSH_OPT_ROM_TABLES: 1 links the layout tables as const arrays generated at
 * build time (rom.h), for shading from ROM; 0 leaves them out (vsh_rom_tables
 * returns NULL) and the caller builds tables in RAM with vsh_tables_build. */
#ifndef VSH_OPT_ROM_TABLES
#define VSH_OPT_ROM_TABLES 0
#endif

/* VSH_OPT_PLAN_LAYOUTS: which table layouts the shading plans (plan.h) get
 * specialised kernels for, a bit mask of 1 << layout (paper768 = 2,
 * paper128 = 4, quarter = 8).  Each layout costs 24 kernels (15 to 22 KB of
 * MIPS I code); firmware that uses one layout keeps only that one.  A plan for
 * a layout left out fails with VSH_ERR_LAYOUT. */
#ifndef VSH_OPT_PLAN_LAYOUTS
#define VSH_OPT_PLAN_LAYOUTS 0x0Eu
#endif

/* VSH_OPT_SPEC_BITS: the plans' specular power table resolves N.H into
 * 2^bits + 1 levels.  (N.H)^n changes n times faster than N.H near 1, so it
 * needs finer levels than diffuse: 10 gives steps of 1/1024, at most n/8
 * output levels of error for shininess n (8 KiB per material and light).
 * Range 6..12. */
#ifndef VSH_OPT_SPEC_BITS
#define VSH_OPT_SPEC_BITS 10
#endif
#if VSH_OPT_SPEC_BITS < 6 || VSH_OPT_SPEC_BITS > 12
#error "VSH_OPT_SPEC_BITS must be 6..12: set it in your VSH_CONFIG_FILE or with -D"
#endif

/* VSH_OPT_TUNED: 1 (default) makes vsh_kernel_paper768, _paper128, _quarter
 * and _lut (and so vsh_shade and the plans' one-light kernel) the tuned
 * loops: index arithmetic on byte offsets taken from the voxel word with the
 * 8-bit delta-theta wrap as one mask, the light folded into per-call base
 * pointers, sides, zero-gradient rule and rounding folded branch-free, four
 * voxels per iteration with their loads first (MIPS I load-delay slots), and
 * for the LUT kernel the optional per-light level table
 * (vsh_shader_attach_lut_levels).  0 makes them the reference loops.  Either
 * way the results are the same bits (tests/test_tuned.c), and the reference
 * loops stay callable as vsh_kernel_*_ref (shade.h). */
#ifndef VSH_OPT_TUNED
#define VSH_OPT_TUNED 1
#endif
#if VSH_OPT_TUNED != 0 && VSH_OPT_TUNED != 1
#error "VSH_OPT_TUNED must be 0 or 1: set it in your VSH_CONFIG_FILE or with -D"
#endif

#endif /* VSH_OPTIONS_H */
