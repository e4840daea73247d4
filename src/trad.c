/* trad.c - set-up of the traditional fixed-point kernel, and its N.L query. */
#include "volshade/trad.h"
#include "internal.h"

vsh_status vsh_trad_materials_size(uint32_t n_materials, size_t *bytes)
{
    return vshi_rows_size(n_materials, sizeof(vsh_trad_material), bytes);
}

vsh_status vsh_trad_materials_build(const vsh_material *materials, uint32_t n_materials,
                                    vsh_trad_material *out, size_t bytes)
{
    uint32_t rows, m;
    vsh_status st = vshi_check_materials(materials, n_materials, out, &rows);
    if (st != VSH_OK)
        return st;
    if (bytes < (size_t)rows * sizeof(vsh_trad_material))
        return VSH_ERR_SIZE;
    if (!VSH_IS_ALIGNED(out, 4))
        return VSH_ERR_ALIGN;
    for (m = 0; m < rows; ++m) {
        vsh_trad_material *t = &out[m];
        int c;
        if (m >= n_materials) { /* padding rows: transparent black */
            for (c = 0; c < 3; ++c)
                t->ka_col[c] = t->kd_col[c] = t->limit[c] = 0u;
            t->alpha = 0u;
            continue;
        }
        for (c = 0; c < 3; ++c) {
            const vsh_material *src = &materials[m];
            uint32_t col = c == 0 ? src->r : c == 1 ? src->g : src->b;
            t->ka_col[c] = (uint32_t)src->ka * col << 8;          /* Q23 */
            t->kd_col[c] = ((uint32_t)src->kd * col + 64u) >> 7;  /* Q8 */
            t->limit[c] = col << 23;                              /* Q23 */
        }
        t->alpha = (uint32_t)materials[m].a << 24;
    }
    return VSH_OK;
}

vsh_status vsh_trad_shader_init(vsh_trad_shader *shader, const vsh_light *light, vsh_sides sides,
                                const vsh_trad_material *materials, size_t bytes, uint32_t n_materials)
{
    uint32_t rows = 0;
    if (shader == NULL || light == NULL || materials == NULL)
        return VSH_ERR_NULL;
    if (vsh_material_table_rows(n_materials, &rows) != VSH_OK || (sides != VSH_ONE_SIDED && sides != VSH_TWO_SIDED))
        return VSH_ERR_RANGE;
    if (bytes < (size_t)rows * sizeof(vsh_trad_material))
        return VSH_ERR_SIZE;
    if (!VSH_IS_ALIGNED(materials, 4))
        return VSH_ERR_ALIGN;
    (void)vsh_light_vector_q14(light, shader->l);
    shader->sides = sides;
    shader->materials = materials;
    shader->material_mask = rows - 1u;
    return VSH_OK;
}

vsh_status vsh_shade_nl_trad_fixed(const vsh_trad_shader *shader, const vsh_trad_voxel *voxels,
                                   vsh_q14 *nl, size_t n)
{
    size_t i;
    if (shader == NULL || voxels == NULL || nl == NULL)
        return VSH_ERR_NULL;
    if (!VSH_IS_ALIGNED(voxels, 2) || !VSH_IS_ALIGNED(nl, 2))
        return VSH_ERR_ALIGN;
    for (i = 0; i < n; ++i) {
        const vsh_trad_voxel *v = &voxels[i];
        int32_t d = v->n[0] * shader->l[0] + v->n[1] * shader->l[1] + v->n[2] * shader->l[2]; /* Q1.29 */
        if (d < 0)
            d = shader->sides == VSH_TWO_SIDED ? -d : 0;
        if (d > (1 << 29))
            d = 1 << 29;
        nl[i] = (vsh_q14)((d + (1 << 14)) >> 15);
    }
    return VSH_OK;
}
