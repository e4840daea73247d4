/* variant_shader.c - one configuration's shader binding, single-code N.L, per-voxel N.L and its table of entry points. */
#include "variant_config.h"
#include "variant_index.h"
#include "volshade/material.h"

vsh_status VSHV_NAME(shader_init)(vshv_shader *shader, vshv_layout layout, const void *tables, size_t table_bytes,
                                  const uint32_t *materials, size_t material_bytes, uint32_t n_materials,
                                  vsh_sides sides, uint32_t light_phi, uint32_t light_theta)
{
    uint32_t rows;
    if (shader == NULL || tables == NULL || materials == NULL)
        return VSH_ERR_NULL;
    if (layout < VSHV_LAYOUT_FIRST || layout > VSHV_LAYOUT_LAST)
        return VSH_ERR_LAYOUT;
    if (sides != VSH_ONE_SIDED && sides != VSH_TWO_SIDED)
        return VSH_ERR_RANGE;
    if (light_phi >= VSHV_N || light_theta >= VSHV_N)
        return VSH_ERR_RANGE;
    if (vsh_material_table_rows(n_materials, &rows) != VSH_OK)
        return VSH_ERR_RANGE;
    if (table_bytes < VSHV_NAME(table_bytes)(layout) || material_bytes < (size_t)rows * VSH_MATERIAL_ROW_WORDS * sizeof(uint32_t))
        return VSH_ERR_SIZE;
    if (!VSHV_IS_ALIGNED(tables, sizeof(vshv_entry)) || !VSHV_IS_ALIGNED(materials, 4))
        return VSH_ERR_ALIGN;
    shader->layout = layout;
    shader->sides = sides;
    shader->tables = tables;
    shader->materials = materials;
    shader->material_mask = rows - 1u;
    shader->light_phi = light_phi;
    shader->light_theta = light_theta;
    return VSH_OK;
}

int32_t VSHV_NAME(code_nl)(const vshv_shader *s, uint32_t code)
{
    const vshv_entry *t = (const vshv_entry *)s->tables;
    uint32_t p = (code >> VSHV_PHI_SHIFT) & VSHV_CODE_MASK;
    uint32_t th = code & VSHV_CODE_MASK;
    if (s->layout == VSHV_LAYOUT_LUT)
        return t[code & (VSHV_N * VSHV_N - 1u)];
    return vshv_clamp(vshv_nl_layout(s->layout, t, s->light_phi, s->light_theta, p, th));
}

void VSHV_NAME(shade_nl)(const vshv_shader *s, const uint32_t *voxels, int32_t *nl, size_t n)
{
    size_t i;
    const int two = s->sides == VSH_TWO_SIDED;
    for (i = 0; i < n; ++i)
        nl[i] = (int32_t)vshv_voxel_nl(VSHV_NAME(code_nl)(s, voxels[i]), voxels[i], two);
}

const vshv_ops VSHV_NAME(ops) = {
    VSHV_CONFIG_NAME,
    VSHV_A,
    VSHV_ENTRY_BITS,
    VSHV_Q,
    VSHV_MAG_BITS,
    VSHV_NAME(table_bytes),
    VSHV_NAME(tables_build),
    VSHV_NAME(lut_build),
    VSHV_NAME(entry),
    VSHV_NAME(encode_gradient),
    VSHV_NAME(pack),
    VSHV_NAME(light_from_vector),
    VSHV_NAME(shader_init),
    VSHV_NAME(code_nl),
    VSHV_NAME(shade_nl),
    &VSHV_NAME(kernels),
};
