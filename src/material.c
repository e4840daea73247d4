/* material.c - the material table: (material, N.L level) -> RGBA8 (paper eq. 3).
 *
 * Exact integer arithmetic, UQ1.15 coefficients, B = VSH_OPT_NL_BITS:
 *   I = ka * 2^B + kd * level          (1.0 = 2^(15+B); <= 2^(16+B))
 *   I = min(I, 2^(15+B))               (Ka + Kd * N.L above one clamps)
 *   channel = (I * colour + 2^(14+B)) >> (15+B)   (<= 255 * 2^(15+B) < 2^32)
 * so colour 255 at I = 1 gives exactly 255.
 * Rows are VSH_MATERIAL_ROW_WORDS apart (VSH_OPT_MATERIAL_STRIDE_POW2).
 */
#include "volshade/material.h"
#include "internal.h"

#define ONE_I (1u << (15 + VSH_OPT_NL_BITS))
VSH_STATIC_ASSERT(255ull * (1ull << (15 + VSH_OPT_NL_BITS)) + (1ull << (14 + VSH_OPT_NL_BITS)) <= 0xFFFFFFFFull,
                  material_arithmetic_fits_uint32);

vsh_status vsh_material_table_rows(uint32_t n_materials, uint32_t *rows)
{
    uint32_t r = 1;
    if (rows == NULL)
        return VSH_ERR_NULL;
    if (n_materials == 0u || n_materials > VSH_MAX_MATERIALS)
        return VSH_ERR_RANGE;
    while (r < n_materials)
        r <<= 1;
    *rows = r;
    return VSH_OK;
}

vsh_status vshi_rows_size(uint32_t n_materials, size_t row_bytes, size_t *bytes)
{
    uint32_t rows = 0;
    if (bytes == NULL)
        return VSH_ERR_NULL;
    if (vsh_material_table_rows(n_materials, &rows) != VSH_OK)
        return VSH_ERR_RANGE;
    *bytes = (size_t)rows * row_bytes;
    return VSH_OK;
}

vsh_status vsh_material_table_size(uint32_t n_materials, size_t *bytes)
{
    return vshi_rows_size(n_materials, vshi_material_table_bytes(1u), bytes);
}

static uint32_t channel(uint32_t intensity, uint32_t colour)
{
    return (intensity * colour + (ONE_I >> 1)) >> (15 + VSH_OPT_NL_BITS);
}

uint32_t vsh_material_shade_level(const vsh_material *m, uint32_t level)
{
    uint32_t intensity;
    if (m == NULL)
        return 0u; /* transparent black, as a row past the last material */
    if (level >= VSH_NL_LEVELS)
        level = VSH_NL_LEVELS - 1u;
    intensity = ((uint32_t)m->ka << VSH_OPT_NL_BITS) + (uint32_t)m->kd * level;
    if (intensity > ONE_I)
        intensity = ONE_I;
    return (channel(intensity, m->r) | (channel(intensity, m->g) << 8) | (channel(intensity, m->b) << 16)
            | ((uint32_t)m->a << 24));
}

vsh_status vshi_check_materials(const vsh_material *materials, uint32_t n_materials, const void *out,
                                uint32_t *rows)
{
    uint32_t m;
    if (materials == NULL || out == NULL)
        return VSH_ERR_NULL;
    if (vsh_material_table_rows(n_materials, rows) != VSH_OK)
        return VSH_ERR_RANGE;
    for (m = 0; m < n_materials; ++m)
        if (materials[m].ka > VSH_UQ15_ONE || materials[m].kd > VSH_UQ15_ONE)
            return VSH_ERR_RANGE;
    return VSH_OK;
}

vsh_status vsh_material_table_build(const vsh_material *materials, uint32_t n_materials,
                                    uint32_t *table, size_t bytes)
{
    uint32_t rows, m, level;
    vsh_status st = vshi_check_materials(materials, n_materials, table, &rows);
    if (st != VSH_OK)
        return st;
    if (bytes < vshi_material_table_bytes(rows))
        return VSH_ERR_SIZE;
    if (!VSH_IS_ALIGNED(table, 4))
        return VSH_ERR_ALIGN;
    for (m = 0; m < rows; ++m)
        for (level = 0; level < VSH_MATERIAL_ROW_WORDS; ++level) /* words past the top level: padding, 0 */
            *table++ = m < n_materials && level < VSH_NL_LEVELS ? vsh_material_shade_level(&materials[m], level) : 0u;
    return VSH_OK;
}
