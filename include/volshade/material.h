/* material.h - materials and the material table (paper eq. 3).
 *
 * A material is Ka, Kd (UQ1.15 in [0, 1]), an RGB colour and an alpha.  The
 * material table maps (material, N.L level) to the shaded RGBA8 word, so a
 * kernel needs no multiplication after N.L:
 *
 *   level i in 0 .. VSH_NL_LEVELS-1 stands for N.L = i / 2^VSH_OPT_NL_BITS;
 *   I = min(1, Ka + Kd * N.L);  channel = round(I * colour);  alpha as given.
 *
 * computed exactly in integers (uint32, no overflow for VSH_OPT_NL_BITS <= 9).
 * A kernel rounds its clamped Q1.14 N.L to the nearest level.
 *
 * The table has R rows of VSH_MATERIAL_ROW_WORDS uint32 words (the
 * VSH_NL_LEVELS levels, then with VSH_OPT_MATERIAL_STRIDE_POW2 = 1 padding
 * words of 0 up to 2^(VSH_OPT_NL_BITS + 1)), R the smallest power of two >=
 * the number of materials, so a kernel masks the voxel's material index
 * instead of checking it: rows past the last material are 0 (transparent
 * black), never a read outside the table.
 */
#ifndef VSH_MATERIAL_H
#define VSH_MATERIAL_H

#include "volshade/options.h"
#include "volshade/types.h"

#ifdef __cplusplus
extern "C" {
#endif

#define VSH_NL_LEVELS ((1u << VSH_OPT_NL_BITS) + 1u)
/* Words per material-table row (the stride): VSH_NL_LEVELS, or 2^(bits + 1)
 * with VSH_OPT_MATERIAL_STRIDE_POW2 = 1. */
#if VSH_OPT_MATERIAL_STRIDE_POW2
#define VSH_MATERIAL_ROW_WORDS (2u << VSH_OPT_NL_BITS)
#else
#define VSH_MATERIAL_ROW_WORDS VSH_NL_LEVELS
#endif
#define VSH_MAX_MATERIALS 256u

typedef struct vsh_material {
    vsh_uq15 ka;     /* ambient coefficient, 0 .. VSH_UQ15_ONE */
    vsh_uq15 kd;     /* diffuse coefficient, 0 .. VSH_UQ15_ONE */
    uint8_t r, g, b; /* colour */
    uint8_t a;       /* alpha, copied to the output word */
} vsh_material;

/* Rows of the material table for n materials (the next power of two >= n)
 * into *rows.  Errors: NULL, RANGE (n is 0 or above 256); *rows is written
 * only on success. */
vsh_status vsh_material_table_rows(uint32_t n_materials, uint32_t *rows);

/* Bytes of the material table for n materials (4-byte aligned buffer).
 * Errors: NULL, RANGE (n is 0 or above 256). */
vsh_status vsh_material_table_size(uint32_t n_materials, size_t *bytes);

/* Fills the table.  Errors: NULL (materials, table), RANGE (n is 0 or > 256,
 * a Ka or Kd above 1), SIZE (bytes below vsh_material_table_size), ALIGN
 * (table not 4-byte aligned).  Nothing is written on an error. */
vsh_status vsh_material_table_build(const vsh_material *materials, uint32_t n_materials,
                                    uint32_t *table, size_t bytes);

/* The RGBA8 word of one material at one N.L level (0 .. VSH_NL_LEVELS-1,
 * a level above is taken as the last), the same arithmetic as the table; 0
 * (transparent black) for a NULL material.  Cannot fail. */
uint32_t vsh_material_shade_level(const vsh_material *m, uint32_t level);

#ifdef __cplusplus
}
#endif

#endif /* VSH_MATERIAL_H */
