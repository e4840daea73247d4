/* trad_float.c - set-up of the traditional float kernel, and its N.L query (host only). */
#include <math.h>

#include "volshade/host.h"
#include "../internal.h"

#define PI 3.14159265358979323846

vsh_status vsh_trad_float_materials_size(uint32_t n_materials, size_t *bytes)
{
    return vshi_rows_size(n_materials, sizeof(vsh_trad_float_material), bytes);
}

vsh_status vsh_trad_float_materials_build(const vsh_material *materials, uint32_t n_materials,
                                          vsh_trad_float_material *out, size_t bytes)
{
    uint32_t rows, m;
    vsh_status st = vshi_check_materials(materials, n_materials, out, &rows);
    if (st != VSH_OK)
        return st;
    if (bytes < (size_t)rows * sizeof(vsh_trad_float_material))
        return VSH_ERR_SIZE;
    for (m = 0; m < rows; ++m) {
        vsh_trad_float_material *t = &out[m];
        int c;
        for (c = 0; c < 3; ++c) {
            double col = 0.0, ka = 0.0, kd = 0.0;
            if (m < n_materials) {
                const vsh_material *src = &materials[m];
                col = c == 0 ? src->r : c == 1 ? src->g : src->b;
                ka = src->ka / 32768.0;
                kd = src->kd / 32768.0;
            }
            t->ka_col[c] = (float)(ka * col);
            t->kd_col[c] = (float)(kd * col);
            t->limit[c] = (float)col;
        }
        t->alpha = m < n_materials ? (uint32_t)materials[m].a << 24 : 0u;
    }
    return VSH_OK;
}

vsh_status vsh_trad_float_shader_init(vsh_trad_float_shader *shader, const vsh_light *light, vsh_sides sides,
                                      const vsh_trad_float_material *materials, size_t bytes,
                                      uint32_t n_materials)
{
    uint32_t rows = 0;
    double phi, theta;
    if (shader == NULL || light == NULL || materials == NULL)
        return VSH_ERR_NULL;
    if (vsh_material_table_rows(n_materials, &rows) != VSH_OK || (sides != VSH_ONE_SIDED && sides != VSH_TWO_SIDED))
        return VSH_ERR_RANGE;
    if (bytes < (size_t)rows * sizeof(vsh_trad_float_material))
        return VSH_ERR_SIZE;
    phi = (light->phi + 0.5) * PI / 256.0;
    theta = light->theta * 2.0 * PI / 256.0;
    shader->l[0] = (float)(sin(phi) * cos(theta));
    shader->l[1] = (float)(sin(phi) * sin(theta));
    shader->l[2] = (float)cos(phi);
    shader->sides = sides;
    shader->materials = materials;
    shader->material_mask = rows - 1u;
    return VSH_OK;
}

vsh_status vsh_shade_nl_trad_float(const vsh_trad_float_shader *shader, const vsh_float_voxel *voxels,
                                   float *nl, size_t n)
{
    size_t i;
    if (shader == NULL || voxels == NULL || nl == NULL)
        return VSH_ERR_NULL;
    for (i = 0; i < n; ++i) {
        const float *v = voxels[i].n;
        float d = v[0] * shader->l[0] + v[1] * shader->l[1] + v[2] * shader->l[2];
        if (d < 0.0f)
            d = shader->sides == VSH_TWO_SIDED ? -d : 0.0f;
        nl[i] = d > 1.0f ? 1.0f : d;
    }
    return VSH_OK;
}
